#include "csv_scanner.hpp"

#include "contour/io/csv_limits.hpp"

#include <charconv>
#include <system_error>
#include <utility>

namespace contour::io::detail {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr size_t kMaxQuotedBytes = 40;

std::string_view trim(std::string_view text)
{
    const size_t first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const size_t last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

// from_chars refuses a leading '+', which spreadsheets sometimes write.
std::string_view without_plus(std::string_view text)
{
    if (text.size() >= 2 && text[0] == '+' && text[1] != '+' && text[1] != '-') text.remove_prefix(1);
    return text;
}

// Control bytes become \xNN so that messages stay one line; fields (numbers and
// ids, where any non-ASCII byte is an error) escape bytes >= 0x80 as well.
std::string escape_bytes(std::string_view text, bool escape_non_ascii)
{
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f || (escape_non_ascii && byte >= 0x80)) {
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 0xf];
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace

Status check_csv_size(std::string_view text, std::string_view name)
{
    if (static_cast<int64_t>(text.size()) > kMaxCsvBytes) {
        return Status::error(Errc::out_of_memory, escape_bytes(name, false) + ": larger than the limit of " +
                                                      std::to_string(kMaxCsvBytes) + " bytes");
    }
    return Status::success();
}

std::string quote_field(std::string_view field)
{
    std::string out(1, '\'');
    out += escape_bytes(field.substr(0, kMaxQuotedBytes), true);
    if (field.size() > kMaxQuotedBytes) out += "...";
    out += '\'';
    return out;
}

CsvScanner::CsvScanner(std::string_view text, std::string_view name) : rest_(text), name_(name)
{
    if (rest_.starts_with(kByteOrderMark)) rest_.remove_prefix(kByteOrderMark.size());
}

bool CsvScanner::next_line()
{
    if (rest_.empty()) return false;
    const size_t end = rest_.find('\n');
    current_ = rest_.substr(0, end);
    rest_ = end == std::string_view::npos ? std::string_view() : rest_.substr(end + 1);
    if (current_.ends_with('\r')) current_.remove_suffix(1);
    ++line_;
    return true;
}

Status CsvScanner::expect_header(std::string_view header)
{
    const bool present = next_line();
    if (!present || trim(current_).empty()) {
        if (rest_.find_first_not_of(" \t\r\n") == std::string_view::npos) {
            return file_error("empty file, expected the header '" + std::string(header) + "'");
        }
    }
    std::string_view expected = header;
    std::string_view actual = current_;
    bool matches = true;
    while (matches) {
        const size_t expected_comma = expected.find(',');
        const size_t actual_comma = actual.find(',');
        matches = trim(actual.substr(0, actual_comma)) == expected.substr(0, expected_comma);
        if (expected_comma == std::string_view::npos || actual_comma == std::string_view::npos) {
            matches = matches && expected_comma == actual_comma;
            break;
        }
        expected.remove_prefix(expected_comma + 1);
        actual.remove_prefix(actual_comma + 1);
    }
    if (!matches) return error("header must be '" + std::string(header) + "'");
    return Status::success();
}

Result<bool> CsvScanner::next_row(size_t field_count)
{
    const bool present = next_line();
    if (!present) return false;
    if (trim(current_).empty()) {
        if (rest_.find_first_not_of(" \t\r\n") == std::string_view::npos) {
            rest_ = {};
            return false;
        }
        return error("empty line");
    }
    size_t count = 0;
    std::string_view remaining = current_;
    while (true) {
        const size_t comma = remaining.find(',');
        if (count < fields_.size()) fields_[count] = trim(remaining.substr(0, comma));
        ++count;
        if (comma == std::string_view::npos) break;
        remaining.remove_prefix(comma + 1);
    }
    if (count != field_count) {
        return error("expected " + std::to_string(field_count) + " fields, got " + std::to_string(count));
    }
    return true;
}

Result<double> CsvScanner::number(size_t index, std::string_view what) const
{
    const std::string_view text = without_plus(fields_[index]);
    if (text.empty()) return error(std::string(what) + " is empty");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) {
        return error(std::string(what) + " is out of range: " + quote_field(fields_[index]));
    }
    if (ec != std::errc() || end != text.data() + text.size()) {
        return error(std::string(what) + " is not a number: " + quote_field(fields_[index]));
    }
    return value;
}

Result<int64_t> CsvScanner::integer(size_t index, std::string_view what) const
{
    const std::string_view text = without_plus(fields_[index]);
    if (text.empty()) return error(std::string(what) + " is empty");
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) {
        return error(std::string(what) + " is out of range: " + quote_field(fields_[index]));
    }
    if (ec != std::errc() || end != text.data() + text.size()) {
        return error(std::string(what) + " is not an integer: " + quote_field(fields_[index]));
    }
    return value;
}

Status csv_error(std::string_view name, int64_t line, const std::string& problem)
{
    std::string message = escape_bytes(name, false);
    if (line > 0) {
        message += ':';
        message += std::to_string(line);
    }
    message += ": ";
    message += problem;
    return Status::error(Errc::parse, std::move(message));
}

}  // namespace contour::io::detail
