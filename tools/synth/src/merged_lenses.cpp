#include "contour/synth/bodies.hpp"
#include "implicit_body.hpp"
#include "placement_check.hpp"

#include <cmath>
#include <numbers>

namespace contour::synth {
namespace {

using detail::Jet;
using detail::JetPoint;

// Quilez' ellipsoid distance k0 (k0 - 1) / k1: in metres, so that the blend
// width of the union is a length.
template <int O>
Jet<O> ellipsoid_distance(const Jet<O>& x, const Jet<O>& y, const Jet<O>& z, const Vec3& semi)
{
    const Jet<O> k0 = detail::norm(x / semi.x(), y / semi.y(), z / semi.z());
    const Jet<O> k1 = detail::norm(x / (semi.x() * semi.x()), y / (semi.y() * semi.y()), z / (semi.z() * semi.z()));
    return k0 * (k0 - 1.0) / k1;
}

// The box of an ellipsoid turned by `yaw` about z.
Vec3 yawed_extent(const Vec3& semi, double yaw)
{
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    return {std::hypot(semi.x() * c, semi.y() * s), std::hypot(semi.x() * s, semi.y() * c), semi.z()};
}

struct MergedLensesShape {
    Vec3 first_semi;
    Vec3 second_semi;
    Vec3 first_centre;
    Vec3 second_centre;
    double cos_yaw;
    double sin_yaw;
    double yaw;
    double blend;

    template <int O>
    Jet<O> implicit(const JetPoint<O>& p) const
    {
        const Jet<O> first =
            ellipsoid_distance(p[0] - first_centre.x(), p[1] - first_centre.y(), p[2] - first_centre.z(), first_semi);
        const Jet<O> dx = p[0] - second_centre.x();
        const Jet<O> dy = p[1] - second_centre.y();
        const Jet<O> second = ellipsoid_distance(cos_yaw * dx + sin_yaw * dy, cos_yaw * dy - sin_yaw * dx,
                                                 p[2] - second_centre.z(), second_semi);
        return detail::smooth_min(first, second, blend);
    }
    Eigen::AlignedBox3d local_bounds() const
    {
        // The smooth union bulges by at most blend / 6 beyond the plain union.
        const Vec3 pad = Vec3::Constant(blend + 1.0);
        const Vec3 second_extent = yawed_extent(second_semi, yaw) + pad;
        Eigen::AlignedBox3d box(first_centre - first_semi - pad, first_centre + first_semi + pad);
        box.extend(Eigen::AlignedBox3d(second_centre - second_extent, second_centre + second_extent));
        return box;
    }
    double centre_depth() const { return std::min(first_semi.minCoeff(), second_semi.minCoeff()); }
};

}  // namespace

Result<std::unique_ptr<Body>> make_merged_lenses(const MergedLensesOptions& options)
{
    CT_RETURN_IF_ERROR(detail::check_placement(options.placement));
    for (int axis = 0; axis < 3; ++axis) {
        CT_RETURN_IF_ERROR(detail::require_positive(options.first_semi_axes[axis], "first_semi_axes"));
        CT_RETURN_IF_ERROR(detail::require_positive(options.second_semi_axes[axis], "second_semi_axes"));
    }
    CT_RETURN_IF_ERROR(detail::require_finite(options.offset, "offset"));
    CT_RETURN_IF_ERROR(detail::require_finite(options.second_yaw_deg, "second_yaw_deg"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.blend, "blend"));
    const double yaw = options.second_yaw_deg * std::numbers::pi / 180.0;
    const MergedLensesShape shape{options.first_semi_axes,
                                  options.second_semi_axes,
                                  -0.5 * options.offset,
                                  0.5 * options.offset,
                                  std::cos(yaw),
                                  std::sin(yaw),
                                  yaw,
                                  options.blend};
    return detail::make_implicit_body(shape, options.placement, "merged_lenses");
}

}  // namespace contour::synth
