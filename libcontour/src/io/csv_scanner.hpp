// Row-by-row reading of the program's CSV formats, with one-line error
// messages "<file>:<line>: <problem>".
//
// Accepted: a UTF-8 byte-order mark, CRLF or LF line ends, spaces or tabs
// around fields, trailing blank lines. Not accepted: quoting, blank lines
// between rows, comments. Numbers are read with std::from_chars (no locale).
#pragma once

#include "contour/status.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace contour::io::detail {

// Refuses buffers beyond kMaxCsvBytes (Errc::out_of_memory).
Status check_csv_size(std::string_view text, std::string_view name);

// A field as it may appear inside a message: control and non-ASCII bytes
// escaped as \xNN, long fields cut.
std::string quote_field(std::string_view field);

// Errc::parse with "<file>:<line>: <problem>", or "<file>: <problem>" when line is 0.
Status csv_error(std::string_view name, int64_t line, const std::string& problem);

class CsvScanner {
public:
    static constexpr size_t kMaxFields = 8;  // N.csv has the most

    CsvScanner(std::string_view text, std::string_view name);

    // Line 1 must be `header`; fields are compared after trimming.
    Status expect_header(std::string_view header);

    // Advances to the next data row, which must have exactly `field_count`
    // fields. false at the end of the data.
    Result<bool> next_row(size_t field_count);

    std::string_view field(size_t index) const { return fields_[index]; }
    int64_t line() const { return line_; }

    // The field as a number; NaN and infinities are returned as parsed, for the
    // caller to refuse with the message that fits the field.
    Result<double> number(size_t index, std::string_view what) const;
    Result<int64_t> integer(size_t index, std::string_view what) const;

    Status error(const std::string& problem) const { return error_at(line_, problem); }
    Status error_at(int64_t line, const std::string& problem) const { return csv_error(name_, line, problem); }
    Status file_error(const std::string& problem) const { return csv_error(name_, 0, problem); }

private:
    bool next_line();

    std::string_view rest_;
    std::string_view name_;
    std::string_view current_;
    int64_t line_ = 0;
    std::array<std::string_view, kMaxFields> fields_{};
};

}  // namespace contour::io::detail
