// Whitespace-separated tokens with line numbers, for the .contour and .csl
// formats (where line breaks carry no meaning). Numbers via std::from_chars.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace contour::testdata::detail {

class TextTokens {
public:
    TextTokens(std::string_view text, std::string_view name) : rest_(text), name_(name) {}

    bool at_end();
    Result<std::string_view> word(std::string_view what);
    Result<int64_t> integer(std::string_view what, int64_t min, int64_t max);
    Result<double> number(std::string_view what);  // finite only

    // An upper bound on how many more tokens there can be: counts read from a
    // file are checked against it before anything is sized by them.
    int64_t remaining_bytes() const { return static_cast<int64_t>(rest_.size()); }

    Status error(const std::string& problem) const;  // "<name>:<line>: <problem>", Errc::parse

private:
    void skip_space();

    std::string_view rest_;
    std::string name_;
    int64_t line_ = 1;
};

// Parses all of `text` as a decimal integer; false when it is not one.
bool parse_whole_integer(std::string_view text, int64_t& value);

}  // namespace contour::testdata::detail
