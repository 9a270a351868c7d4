#include "text_tokens.hpp"

#include <charconv>
#include <cmath>

namespace contour::testdata::detail {

bool parse_whole_integer(std::string_view text, int64_t& value)
{
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

void TextTokens::skip_space()
{
    size_t i = 0;
    while (i < rest_.size() && (rest_[i] == ' ' || rest_[i] == '\t' || rest_[i] == '\r' || rest_[i] == '\n')) {
        if (rest_[i] == '\n') ++line_;
        ++i;
    }
    rest_.remove_prefix(i);
}

bool TextTokens::at_end()
{
    skip_space();
    return rest_.empty();
}

Result<std::string_view> TextTokens::word(std::string_view what)
{
    skip_space();
    if (rest_.empty()) return error("expected " + std::string(what) + ", got the end of the file");
    const size_t end = std::min(rest_.find_first_of(" \t\r\n"), rest_.size());
    const std::string_view token = rest_.substr(0, end);
    rest_.remove_prefix(end);
    return token;
}

Result<int64_t> TextTokens::integer(std::string_view what, int64_t min, int64_t max)
{
    CT_ASSIGN_OR_RETURN(const std::string_view token, word(what));
    int64_t value = 0;
    if (!parse_whole_integer(token, value)) {
        return error(std::string(what) + " is not an integer: '" + std::string(token.substr(0, 40)) + "'");
    }
    if (value < min || value > max) {
        return error(std::string(what) + " " + std::to_string(value) + " is outside [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
    }
    return value;
}

Result<double> TextTokens::number(std::string_view what)
{
    CT_ASSIGN_OR_RETURN(const std::string_view token, word(what));
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
        return error(std::string(what) + " is not a finite number: '" + std::string(token.substr(0, 40)) + "'");
    }
    return value;
}

Status TextTokens::error(const std::string& problem) const
{
    std::string message = name_;
    message += ':';
    message += std::to_string(line_);
    message += ": ";
    message += problem;
    return Status::error(Errc::parse, std::move(message));
}

}  // namespace contour::testdata::detail
