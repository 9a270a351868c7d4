// The homography from image pixels to sketch metres: the normalised direct
// linear transform (Hartley and Zisserman, algorithm 4.2), then Levenberg-
// Marquardt on the distances in the sketch plane, so that the fit is least
// squares in metres and not only in the DLT's algebraic error.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Core>

#include <span>

namespace contour::georef::detail {

// Requires >= 4 points in a configuration the caller has checked. The result
// is scaled so that w > 0 at every control point. Errc::numerical when the DLT
// system has a null space of more than one dimension; Errc::degenerate when
// the fitted horizon separates the control points.
Result<Eigen::Matrix3d> fit_projective(std::span<const Vec2> pixels, std::span<const Vec2> st);

}  // namespace contour::georef::detail
