// Configurations that leave a fit under-determined: points in one spot, on a
// line, or three of four on a line. Used before any solve, so that the user
// reads what is wrong with the points rather than "singular matrix".
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <span>

namespace contour::georef::detail {

// Spread of the points along and across their main direction (standard deviations).
struct Spread {
    double along = 0.0;
    double across = 0.0;
};
Spread point_spread(std::span<const Vec2> points);

// what = "pixels" or "surveyed points", for the message.
Status check_not_one_spot(std::span<const Vec2> points, const char* what);
Status check_not_on_a_line(std::span<const Vec2> points, const char* what);
// For the 4-point homography: each triple must span a triangle.
Status check_no_three_on_a_line(std::span<const Vec2> points, const char* what);

}  // namespace contour::georef::detail
