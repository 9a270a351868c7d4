#include "contour/synth/bodies.hpp"
#include "implicit_body.hpp"
#include "placement_check.hpp"

#include <algorithm>

namespace contour::synth {
namespace {

using detail::Jet;
using detail::JetPoint;

// Points within half_thickness of a rounded rectangle in the mid-plane:
// G = sqrt(d^2 + z^2) - half_thickness with d the plan distance outside the
// rectangle, so G is the exact signed distance; its gradient vanishes only on
// the rectangle itself.
struct RoundedPlateShape {
    double core_half_length;  // the rounded rectangle's inner box, before the corner radius
    double core_half_height;
    double corner_radius;
    double half_thickness;

    template <int O>
    static Jet<O> excess(const Jet<O>& coordinate, double half)
    {
        if (coordinate.v > half) return coordinate - half;
        if (coordinate.v < -half) return -coordinate - half;
        return Jet<O>::constant(0.0);
    }

    template <int O>
    Jet<O> implicit(const JetPoint<O>& p) const
    {
        const Jet<O> ex = excess(p[0], core_half_length);
        const Jet<O> ey = excess(p[1], core_half_height);
        const Jet<O> squared = ex * ex + ey * ey;
        Jet<O> beyond_outline = Jet<O>::constant(0.0);
        if (squared.v > corner_radius * corner_radius) {
            beyond_outline = detail::positive_part_squared(detail::sqrt(squared) - corner_radius);
        }
        return detail::sqrt(beyond_outline + p[2] * p[2]) - half_thickness;
    }
    Eigen::AlignedBox3d local_bounds() const
    {
        const double pad = corner_radius + half_thickness + 1.0;
        const Vec3 extent(core_half_length + pad, core_half_height + pad, half_thickness + 1.0);
        return {-extent, extent};
    }
    double centre_depth() const { return half_thickness; }
};

}  // namespace

Result<std::unique_ptr<Body>> make_thin_steep_tabular(const TabularBodyOptions& options)
{
    CT_RETURN_IF_ERROR(detail::check_placement(options.placement));
    CT_RETURN_IF_ERROR(detail::require_positive(options.length, "length"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.height, "height"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.thickness, "thickness"));
    const double half_thickness = 0.5 * options.thickness;
    const double outline_half_length = 0.5 * options.length - half_thickness;
    const double outline_half_height = 0.5 * options.height - half_thickness;
    if (!(std::min(outline_half_length, outline_half_height) > 0.0)) {
        return Status::error(Errc::invalid_argument, "length and height must exceed the thickness");
    }
    if (!(options.corner_radius >= 0.0 &&
          options.corner_radius <= std::min(outline_half_length, outline_half_height))) {
        return Status::error(Errc::invalid_argument,
                             "corner_radius must lie in [0, (min(length, height) - thickness) / 2]");
    }
    const RoundedPlateShape shape{outline_half_length - options.corner_radius,
                                  outline_half_height - options.corner_radius, options.corner_radius, half_thickness};
    return detail::make_implicit_body(shape, options.placement, "thin_steep_tabular");
}

}  // namespace contour::synth
