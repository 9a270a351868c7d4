#include "csv_format.hpp"

#include <charconv>

namespace contour::io::detail {

void append_number(std::string& out, double value)
{
    char buffer[32];  // the shortest round-trip form of any double fits in 24 characters
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
}

void append_integer(std::string& out, int64_t value)
{
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
}

}  // namespace contour::io::detail
