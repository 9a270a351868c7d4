// Small pieces shared by the text mesh formats (OBJ, DXF, Surpac): line iteration with line
// numbers, strict number parsing (std::from_chars: no locale, no exceptions), shortest
// round-trip number formatting, and one-line parse errors "file:line: problem".
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace contour::detail {

// Lines of a text without their terminator (LF or CRLF); a UTF-8 byte order mark is skipped.
class TextLines {
public:
    explicit TextLines(std::string_view text);
    bool next(std::string_view& line);
    size_t line_number() const { return number_; }  // of the line last returned, from 1

private:
    std::string_view rest_;
    size_t number_ = 0;
};

std::string_view trim(std::string_view text);
// A finite number filling the whole (trimmed) token; a leading '+' is accepted.
bool parse_double(std::string_view token, double& out);
bool parse_int64(std::string_view token, int64_t& out);
void split(std::string_view text, char separator, std::vector<std::string_view>& out);
void split_whitespace(std::string_view text, std::vector<std::string_view>& out);

// The shortest decimal text that reads back as the same double (or float).
void append_number(std::string& out, double value);
void append_number(std::string& out, float value);

// 'token', at most 24 characters, anything unprintable as '?': safe inside a one-line message.
std::string quoted(std::string_view token);
Status parse_error(const std::string& name, size_t line, const std::string& problem);

}  // namespace contour::detail
