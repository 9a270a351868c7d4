#include "contour/synth/bodies.hpp"
#include "implicit_body.hpp"
#include "placement_check.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace contour::synth {
namespace {

using detail::Jet;
using detail::JetPoint;

// An ellipsoid in bent coordinates: arc length s = R theta and radial offset
// n = R - r about the bend axis (0, y, R). Smooth except on that axis, which
// lies bend_radius - semi_thickness outside the lens.
struct BentLensShape {
    double semi_arc;
    double semi_width;
    double semi_thickness;
    double radius;

    template <int O>
    Jet<O> implicit(const JetPoint<O>& p) const
    {
        const Jet<O> to_axis = radius - p[2];
        if (p[0].v == 0.0 && to_axis.v == 0.0) return Jet<O>::constant(radius / semi_thickness);  // on the axis
        const Jet<O> arc = radius * detail::atan2(p[0], to_axis);
        const Jet<O> offset = radius - detail::sqrt(p[0] * p[0] + to_axis * to_axis);
        return detail::norm(arc / semi_arc, p[1] / semi_width, offset / semi_thickness) - 1.0;
    }
    Eigen::AlignedBox3d local_bounds() const
    {
        const double angle = semi_arc / radius;
        const double outer = radius + semi_thickness;
        const double inner = radius - semi_thickness;
        return {Vec3(-outer * std::sin(angle) - 1.0, -semi_width - 1.0, -semi_thickness - 1.0),
                Vec3(outer * std::sin(angle) + 1.0, semi_width + 1.0, radius - inner * std::cos(angle) + 1.0)};
    }
    double centre_depth() const { return semi_thickness; }
};

}  // namespace

Result<std::unique_ptr<Body>> make_bent_lens(const BentLensOptions& options)
{
    CT_RETURN_IF_ERROR(detail::check_placement(options.placement));
    CT_RETURN_IF_ERROR(detail::require_positive(options.semi_arc_length, "semi_arc_length"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.semi_width, "semi_width"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.semi_thickness, "semi_thickness"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.bend_radius, "bend_radius"));
    if (!(options.bend_radius > options.semi_thickness)) {
        return Status::error(Errc::invalid_argument, "bend_radius must exceed semi_thickness");
    }
    // The arc stays within a half circle, so the angle never meets atan2's cut.
    if (!(options.semi_arc_length < 0.5 * std::numbers::pi * options.bend_radius)) {
        return Status::error(Errc::invalid_argument, "semi_arc_length must be below pi/2 * bend_radius = " +
                                                         std::to_string(0.5 * std::numbers::pi * options.bend_radius));
    }
    const BentLensShape shape{options.semi_arc_length, options.semi_width, options.semi_thickness, options.bend_radius};
    return detail::make_implicit_body(shape, options.placement, "bent_lens");
}

}  // namespace contour::synth
