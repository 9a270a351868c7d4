// The least-squares affine map from image pixels to sketch metres.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Core>

#include <span>

namespace contour::georef::detail {

// Requires >= 3 pixels not on a line (checked by the caller); Errc::numerical
// when the normalised system is still rank deficient.
Result<Eigen::Matrix3d> fit_affine(std::span<const Vec2> pixels, std::span<const Vec2> st);

}  // namespace contour::georef::detail
