// Step 9: Douglas-Peucker simplification (Douglas and Peucker 1973): the
// fewest vertices that keep every traced pixel within `tolerance`.
#pragma once

#include "contour/polyline.hpp"

#include <vector>

namespace contour::detail {

std::vector<Vec2> douglas_peucker(const std::vector<Vec2>& points, bool closed, double tolerance);

}  // namespace contour::detail
