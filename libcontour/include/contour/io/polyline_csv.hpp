// P.csv: the polylines `contour model --polylines` reads and `contour georef` writes.
//
//   polyline_id,x,y,z
//
// Consecutive rows with the same id form one polyline, in order; ids are
// contiguous. A polyline whose last row equals its first (exactly, as doubles)
// is closed: it is stored once, Polyline3::closed = true, and written back with
// the first vertex repeated. kind and provenance are not part of the file.
// The full contract and every error: docs/FILE_FORMATS.md.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contour::io {

// Errors are one line, "<file>:<line>: <problem>": Errc::parse for content,
// Errc::io for the file, Errc::out_of_memory beyond kMaxCsvBytes.
Result<std::vector<Polyline3>> read_polylines_csv(const std::string& path);
Result<std::vector<Polyline3>> parse_polylines_csv(std::string_view text, std::string_view display_name);

// Shortest round-trip numbers, so every double reads back identical.
// Errc::invalid_argument for what the reader would refuse or read differently.
Result<std::string> format_polylines_csv(std::span<const Polyline3> polylines);
Status write_polylines_csv(const std::string& path, std::span<const Polyline3> polylines);  // atomically

}  // namespace contour::io
