// In-plane directions and areas for curves on a cutting plane.
#pragma once

#include "contour/polyline.hpp"

#include <span>

namespace contour::testdata::detail {

// Unit n x (b - a): in the plane of unit_normal, perpendicular to the segment,
// on its left seen from the tip of the normal. Zero for a zero-length segment.
Vec3 left_perpendicular(const Vec3& unit_normal, const Vec3& a, const Vec3& b);

// Signed area of the closed loop seen from the tip of unit_normal:
// positive when it runs counter-clockwise (its interior on the left).
double signed_area(std::span<const Vec3> loop, const Vec3& unit_normal);

}  // namespace contour::testdata::detail
