#pragma once

#include "contour/polyline.hpp"

#include <vector>

namespace contour {

// Bounding-box diagonal of all vertices (0 for none): the data's scale, from
// which default tolerances and cell sizes are derived.
double polyline_diagonal(const std::vector<Polyline3>& polylines);

}  // namespace contour
