#include "contour/synth/bodies.hpp"
#include "implicit_body.hpp"
#include "placement_check.hpp"

namespace contour::synth {
namespace {

using detail::Jet;
using detail::JetPoint;

// G = |p / semi_axes| - 1; G / |grad G| is then Quilez' ellipsoid distance.
struct EllipsoidShape {
    Vec3 semi_axes;

    template <int O>
    Jet<O> implicit(const JetPoint<O>& p) const
    {
        return detail::norm(p[0] / semi_axes.x(), p[1] / semi_axes.y(), p[2] / semi_axes.z()) - 1.0;
    }
    Eigen::AlignedBox3d local_bounds() const
    {
        const Vec3 extent = semi_axes + Vec3::Constant(1.0);
        return {-extent, extent};
    }
    double centre_depth() const { return semi_axes.minCoeff(); }
};

}  // namespace

Result<std::unique_ptr<Body>> make_ellipsoidal_lens(const EllipsoidLensOptions& options)
{
    CT_RETURN_IF_ERROR(detail::check_placement(options.placement));
    for (int axis = 0; axis < 3; ++axis)
        CT_RETURN_IF_ERROR(detail::require_positive(options.semi_axes[axis], "semi_axes"));
    return detail::make_implicit_body(EllipsoidShape{options.semi_axes}, options.placement, "ellipsoidal_lens");
}

}  // namespace contour::synth
