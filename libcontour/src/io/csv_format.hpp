// Number formatting for the CSV writers: shortest text that reads back to the
// identical double (std::to_chars), so mine-grid coordinates round-trip exactly.
#pragma once

#include <cstdint>
#include <string>

namespace contour::io::detail {

void append_number(std::string& out, double value);
void append_integer(std::string& out, int64_t value);

}  // namespace contour::io::detail
