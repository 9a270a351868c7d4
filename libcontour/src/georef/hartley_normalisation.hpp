// Hartley's normalisation: move the points' centroid to the origin and scale
// their mean distance from it to sqrt(2), so that a least-squares system mixes
// pixel coordinates in the thousands with metres without losing digits.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace contour::georef::detail {

struct Normalised {
    Eigen::Matrix3d transform = Eigen::Matrix3d::Identity();  // homogeneous: normalised = T p
    std::vector<Vec2> points;
};

// Requires points that are not all in one spot (checked by the caller).
Normalised hartley_normalise(std::span<const Vec2> points);

}  // namespace contour::georef::detail
