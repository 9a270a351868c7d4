// The least-squares similarity (rotation, uniform scale, translation) from
// image pixels to sketch metres, by Umeyama's method.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Core>

#include <span>

namespace contour::georef::detail {

// The pixels' y axis points down and the sketch's t up, so the fit runs on
// (x, -y): a proper rotation there is a sketch that is not mirrored.
// Errc::degenerate when the best orthogonal map of a clearly two-dimensional
// point set would be a reflection (the sketch kind or view is wrong).
Result<Eigen::Matrix3d> fit_similarity(std::span<const Vec2> pixels, std::span<const Vec2> st);

// A mirror is reported only when the points' second spread is at least this
// fraction of the first: nearly collinear sets carry no trustworthy handedness.
inline constexpr double kMirrorCheckSpread = 0.1;

}  // namespace contour::georef::detail
