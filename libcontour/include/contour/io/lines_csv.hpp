// LINES.csv: the 2D polylines `contour vectorize` writes, in input-image pixels
// (x right, y down).
//
//   polyline_id,x,y
//
// The same rules as P.csv (contiguous ids, a polyline whose last row equals its
// first is closed and stored once). kind and touches_border are not part of the
// file. docs/FILE_FORMATS.md has the contract and the errors.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contour::io {

Result<std::vector<Polyline2>> read_lines_csv(const std::string& path);
Result<std::vector<Polyline2>> parse_lines_csv(std::string_view text, std::string_view display_name);

Result<std::string> format_lines_csv(std::span<const Polyline2> polylines);
Status write_lines_csv(const std::string& path, std::span<const Polyline2> polylines);  // atomically

}  // namespace contour::io
