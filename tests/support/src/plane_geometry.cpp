#include "plane_geometry.hpp"

#include <Eigen/Geometry>

namespace contour::testdata::detail {

Vec3 left_perpendicular(const Vec3& unit_normal, const Vec3& a, const Vec3& b)
{
    const Vec3 left = unit_normal.cross(b - a);
    const double length = left.norm();
    return length > 0.0 ? Vec3(left / length) : Vec3::Zero();
}

double signed_area(std::span<const Vec3> loop, const Vec3& unit_normal)
{
    // Relative to the first vertex: mine-grid-sized coordinates keep their digits.
    double twice_area = 0.0;
    for (size_t i = 1; i + 1 < loop.size(); ++i) {
        twice_area += unit_normal.dot((loop[i] - loop[0]).cross(loop[i + 1] - loop[0]));
    }
    return 0.5 * twice_area;
}

}  // namespace contour::testdata::detail
