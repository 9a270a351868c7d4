// The table shared by P.csv (3D) and LINES.csv (2D): `polyline_id` and the
// coordinates; consecutive rows with one id form a polyline, ids are contiguous,
// and a polyline whose last row equals its first is closed (stored once).
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contour::io::detail {

// Instantiated for Polyline2 and Polyline3.
template <class Polyline>
Result<std::vector<Polyline>> parse_polyline_table(std::string_view text, std::string_view name);

// Refuses (Errc::invalid_argument) what the parser would refuse or read back
// differently: no polylines, repeated ids, too few vertices, non-finite
// coordinates, an open polyline that ends where it starts.
template <class Polyline>
Result<std::string> format_polyline_table(std::span<const Polyline> polylines);

}  // namespace contour::io::detail
