#include "json_value.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <unordered_map>

namespace contour::georef::json {
namespace {

class Parser {
public:
    Parser(std::string_view text, std::string_view name) : text_(text), name_(name) {}

    Result<Value> document()
    {
        // A UTF-8 byte-order mark, as some editors write one.
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") advance(3);
        skip_space();
        Value root;
        CT_RETURN_IF_ERROR(value(root, 0));
        skip_space();
        if (!at_end()) return error("unexpected text after the end of the document");
        return root;
    }

private:
    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return at_end() ? '\0' : text_[pos_]; }

    void advance(size_t n = 1)
    {
        for (size_t i = 0; i < n && !at_end(); ++i) {
            // Columns count bytes; a line feed starts a new line.
            if (text_[pos_] == '\n') {
                ++where_.line;
                where_.column = 1;
            } else {
                ++where_.column;
            }
            ++pos_;
        }
    }

    Status error(const std::string& problem) const { return error_at(where_, problem); }
    Status error_at(Position at, const std::string& problem) const
    {
        return Status::error(Errc::parse, std::string(name_) + ":" + std::to_string(at.line) + ":" +
                                              std::to_string(at.column) + ": " + problem);
    }

    static std::string shown(char c)
    {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x21 && byte < 0x7F) return std::string("'") + c + "'";
        static const char digits[] = "0123456789ABCDEF";
        return std::string("byte \\x") + digits[byte >> 4] + digits[byte & 15];
    }

    void skip_space()
    {
        while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) advance();
    }

    Status value(Value& out, int depth)
    {
        out.position = where_;
        if (at_end()) return error("unexpected end of the document, expected a value");
        const char c = peek();
        if (c == '{' || c == '[') {
            if (depth >= kMaxJsonDepth) return error("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
            return c == '{' ? object(out, depth + 1) : array(out, depth + 1);
        }
        if (c == '"') {
            out.type = Type::string;
            return string(out.text);
        }
        if (c == '-' || (c >= '0' && c <= '9')) return number(out);
        if (literal("true")) {
            out.type = Type::boolean;
            out.boolean = true;
            return Status::success();
        }
        if (literal("false")) {
            out.type = Type::boolean;
            return Status::success();
        }
        if (literal("null")) return Status::success();
        return error("unexpected " + shown(c) + ", expected a value");
    }

    bool literal(std::string_view word)
    {
        if (text_.substr(pos_, word.size()) != word) return false;
        advance(word.size());
        return true;
    }

    Status object(Value& out, int depth)
    {
        out.type = Type::object;
        advance();  // {
        skip_space();
        if (peek() == '}') {
            advance();
            return Status::success();
        }
        // Keys seen so far, hashed: a hostile object of 10^5 keys must not cost 10^10 comparisons.
        std::unordered_map<std::string, int64_t> first_line;
        while (true) {
            skip_space();
            if (peek() != '"')
                return at_end() ? error("unexpected end of the document inside an object")
                                : error("unexpected " + shown(peek()) + ", expected a key in quotes");
            Member member;
            member.position = where_;
            CT_RETURN_IF_ERROR(string(member.key));
            if (const auto [at, inserted] = first_line.emplace(member.key, member.position.line); !inserted)
                return error_at(member.position, "duplicate key '" + member.key + "' (first on line " +
                                                     std::to_string(at->second) + ")");
            skip_space();
            if (peek() != ':') return error("expected ':' after the key '" + member.key + "'");
            advance();
            skip_space();
            CT_RETURN_IF_ERROR(value(member.value, depth));
            out.members.push_back(std::move(member));
            skip_space();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == '}') {
                advance();
                return Status::success();
            }
            return at_end() ? error("unexpected end of the document inside an object")
                            : error("unexpected " + shown(peek()) + ", expected ',' or '}'");
        }
    }

    Status array(Value& out, int depth)
    {
        out.type = Type::array;
        advance();  // [
        skip_space();
        if (peek() == ']') {
            advance();
            return Status::success();
        }
        while (true) {
            skip_space();
            Value item;
            CT_RETURN_IF_ERROR(value(item, depth));
            out.items.push_back(std::move(item));
            skip_space();
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == ']') {
                advance();
                return Status::success();
            }
            return at_end() ? error("unexpected end of the document inside an array")
                            : error("unexpected " + shown(peek()) + ", expected ',' or ']'");
        }
    }

    static int hex_digit(char c)
    {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    }

    Status hex4(uint32_t& code)
    {
        code = 0;
        for (int i = 0; i < 4; ++i) {
            const int digit = hex_digit(peek());
            if (digit < 0) return error("\\u must be followed by 4 hexadecimal digits");
            code = code * 16 + static_cast<uint32_t>(digit);
            advance();
        }
        return Status::success();
    }

    static void append_utf8(std::string& out, uint32_t code)
    {
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        }
    }

    Status escape(std::string& out)
    {
        advance();  // backslash
        const char c = peek();
        const char* simple = nullptr;
        switch (c) {
            case '"':
                simple = "\"";
                break;
            case '\\':
                simple = "\\";
                break;
            case '/':
                simple = "/";
                break;
            case 'b':
                simple = "\b";
                break;
            case 'f':
                simple = "\f";
                break;
            case 'n':
                simple = "\n";
                break;
            case 'r':
                simple = "\r";
                break;
            case 't':
                simple = "\t";
                break;
            default:
                break;
        }
        if (simple != nullptr) {
            out += simple;
            advance();
            return Status::success();
        }
        if (c != 'u')
            return at_end() ? error("unexpected end of the document in a string")
                            : error("unknown escape \\" + std::string(1, c));
        advance();
        uint32_t code = 0;
        CT_RETURN_IF_ERROR(hex4(code));
        if (code >= 0xDC00 && code <= 0xDFFF) return error("a low surrogate \\u escape without its high surrogate");
        if (code >= 0xD800 && code <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u") return error("a high surrogate \\u escape without its low surrogate");
            advance(2);
            uint32_t low = 0;
            CT_RETURN_IF_ERROR(hex4(low));
            if (low < 0xDC00 || low > 0xDFFF) return error("a high surrogate \\u escape without its low surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
        }
        append_utf8(out, code);
        return Status::success();
    }

    // One UTF-8 sequence, checked for overlong forms, surrogates and the range.
    Status utf8(std::string& out)
    {
        const auto lead = static_cast<unsigned char>(peek());
        int length = 0;
        uint32_t code = 0;
        uint32_t minimum = 0;
        if (lead >= 0xC2 && lead <= 0xDF) {
            length = 2;
            code = lead & 0x1F;
            minimum = 0x80;
        } else if (lead >= 0xE0 && lead <= 0xEF) {
            length = 3;
            code = lead & 0x0F;
            minimum = 0x800;
        } else if (lead >= 0xF0 && lead <= 0xF4) {
            length = 4;
            code = lead & 0x07;
            minimum = 0x10000;
        } else
            return error("invalid UTF-8 " + shown(peek()));
        for (int i = 1; i < length; ++i) {
            if (pos_ + static_cast<size_t>(i) >= text_.size()) return error("truncated UTF-8 sequence");
            const auto next = static_cast<unsigned char>(text_[pos_ + static_cast<size_t>(i)]);
            if ((next & 0xC0) != 0x80) return error("invalid UTF-8 sequence");
            code = (code << 6) | (next & 0x3F);
        }
        if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
            return error("invalid UTF-8 sequence");
        out.append(text_.substr(pos_, static_cast<size_t>(length)));
        advance(static_cast<size_t>(length));
        return Status::success();
    }

    Status string(std::string& out)
    {
        advance();  // opening quote
        while (true) {
            if (at_end()) return error("unexpected end of the document in a string");
            const char c = peek();
            if (c == '"') {
                advance();
                return Status::success();
            }
            if (c == '\\') {
                CT_RETURN_IF_ERROR(escape(out));
            } else if (static_cast<unsigned char>(c) < 0x20) {
                return error("control character " + shown(c) + " in a string (write it as an escape)");
            } else if (static_cast<unsigned char>(c) >= 0x80) {
                CT_RETURN_IF_ERROR(utf8(out));
            } else {
                out += c;
                advance();
            }
        }
    }

    static bool digit(char c) { return c >= '0' && c <= '9'; }

    Status number(Value& out)
    {
        const Position start = where_;
        const size_t first = pos_;
        if (peek() == '-') advance();
        if (peek() == '0') {
            advance();
            if (digit(peek())) return error("a number may not start with 0");
        } else if (digit(peek())) {
            while (digit(peek())) advance();
        } else {
            return error("a '-' must be followed by digits");
        }
        if (peek() == '.') {
            advance();
            if (!digit(peek())) return error("a decimal point must be followed by digits");
            while (digit(peek())) advance();
        }
        if (peek() == 'e' || peek() == 'E') {
            advance();
            if (peek() == '+' || peek() == '-') advance();
            if (!digit(peek())) return error("an exponent must have digits");
            while (digit(peek())) advance();
        }
        const std::string_view token = text_.substr(first, pos_ - first);
        if (token.size() > kMaxNumberChars)
            return error_at(start, "number longer than " + std::to_string(kMaxNumberChars) + " characters");
        double parsed = 0.0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), parsed);
        if (ec == std::errc::result_out_of_range || !std::isfinite(parsed))
            return error_at(start, "number out of range: " + std::string(token));
        if (ec != std::errc() || end != token.data() + token.size()) return error_at(start, "malformed number");
        out.type = Type::number;
        out.number = parsed;
        out.text = std::string(token);
        return Status::success();
    }

    std::string_view text_;
    std::string_view name_;
    size_t pos_ = 0;
    Position where_;
};

}  // namespace

const char* type_name(Type type)
{
    switch (type) {
        case Type::null:
            return "null";
        case Type::boolean:
            return "a boolean";
        case Type::number:
            return "a number";
        case Type::string:
            return "a string";
        case Type::array:
            return "an array";
        case Type::object:
            return "an object";
    }
    return "?";
}

Result<Value> parse(std::string_view text, std::string_view display_name)
{
    return Parser(text, display_name).document();
}

}  // namespace contour::georef::json
