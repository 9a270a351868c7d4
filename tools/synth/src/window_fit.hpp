// Section windows that cover a box: the shared geometry of mine sections and
// drift layouts.
#pragma once

#include "contour/synth/section.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>

namespace contour::synth::detail {

// Half the extent of the box along a unit direction.
inline double half_extent(const Eigen::AlignedBox3d& box, const Vec3& direction)
{
    return 0.5 * direction.cwiseAbs().dot(box.sizes());
}

// The window in the plane through `through` spanned by u, v that covers the
// box's projection plus a margin, centred on the projected box centre.
inline SectionPlane covering_window(const Eigen::AlignedBox3d& box, const Vec3& through, const Vec3& u, const Vec3& v,
                                    double margin, std::string name)
{
    const Vec3 normal = u.cross(v);
    const Vec3 centre = box.center();
    SectionPlane plane;
    plane.origin = centre + (through - centre).dot(normal) * normal;
    plane.u = u;
    plane.v = v;
    plane.half_u = half_extent(box, u) + margin;
    plane.half_v = half_extent(box, v) + margin;
    plane.name = std::move(name);
    return plane;
}

// Whole multiples k * spacing strictly between low and high: k runs from
// first_multiple() for multiple_count() values (a double, for the size check).
inline double first_multiple(double low, double spacing)
{
    return std::floor(low / spacing) + 1.0;
}
inline double multiple_count(double low, double high, double spacing)
{
    return std::max(0.0, std::ceil(high / spacing) - first_multiple(low, spacing));
}

// Unit horizontal directions of an azimuth (clockwise from grid north): along it,
// and across it to the left, so that along x across = up.
inline Vec3 horizontal_direction(double azimuth_deg)
{
    const double azimuth = azimuth_deg * std::numbers::pi / 180.0;
    return {std::sin(azimuth), std::cos(azimuth), 0.0};
}
inline Vec3 left_of(const Vec3& along)
{
    return Vec3::UnitZ().cross(along);
}

}  // namespace contour::synth::detail
