// Small plane geometry on the shared value types, header-only: the core's
// simplification and the tools that classify traced lines measure alike.
#pragma once

#include "contour/polyline.hpp"

#include <algorithm>

namespace contour {

// Distance from p to the segment a-b (to a itself when a == b).
inline double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

}  // namespace contour
