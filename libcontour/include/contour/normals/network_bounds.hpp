#pragma once

#include "contour/normals/normal_types.hpp"
#include "contour/polyline.hpp"

#include <vector>

namespace contour {

// Bounding-box diagonal of all vertices (0 for none): the data's scale, from
// which default tolerances and cell sizes are derived.
double polyline_diagonal(const std::vector<Polyline3>& polylines);

// The options with the data-relative defaults the estimator applies (crossing tolerance 0.5 %,
// longest segment 5 % of `diagonal`) filled in where they are 0. The estimator uses the data's own
// diagonal; a caller that keeps a model across updates passes a rounded one, so that data added
// within the body leaves the normals far from it as they were. A diagonal that is not positive
// leaves the options as they are (the estimator reports the degenerate data).
NormalOptions with_default_scales(NormalOptions options, double diagonal);

}  // namespace contour
