#include "contour/synth/bodies.hpp"
#include "implicit_body.hpp"
#include "placement_check.hpp"

#include <numbers>

namespace contour::synth {
namespace {

using detail::Jet;
using detail::JetPoint;

// Points within half_thickness of the folded mid-surface's elliptical patch:
// G = sqrt(max(outline, 0)^2 + w^2) - half_thickness, with w = z - fold(x) and
// `outline` Quilez' distance to the ellipse in plan. Flat faces, a round rim
// of radius half_thickness; the medial patch (G = -half_thickness) is the only
// place where the gradient vanishes.
struct FoldedVeinShape {
    double half_strike;
    double half_dip;
    double half_thickness;
    double amplitude;
    double wavenumber;

    template <int O>
    Jet<O> implicit(const JetPoint<O>& p) const
    {
        const Jet<O> along = p[0] / half_strike;
        const Jet<O> down = p[1] / half_dip;
        const Jet<O> k0 = detail::sqrt(along * along + down * down);
        Jet<O> beyond_outline = Jet<O>::constant(0.0);
        if (k0.v > 1.0) {
            const Jet<O> k1 = detail::sqrt(detail::square(along / half_strike) + detail::square(down / half_dip));
            beyond_outline = detail::positive_part_squared(k0 * (k0 - 1.0) / k1);
        }
        const Jet<O> across = p[2] - amplitude * detail::sin(p[0] * wavenumber);
        return detail::sqrt(beyond_outline + across * across) - half_thickness;
    }
    Eigen::AlignedBox3d local_bounds() const
    {
        const double pad = half_thickness + 1.0;
        const Vec3 extent(half_strike + pad, half_dip + pad, std::abs(amplitude) + pad);
        return {-extent, extent};
    }
    double centre_depth() const { return half_thickness; }
};

}  // namespace

Result<std::unique_ptr<Body>> make_folded_vein(const FoldedVeinOptions& options)
{
    CT_RETURN_IF_ERROR(detail::check_placement(options.placement));
    CT_RETURN_IF_ERROR(detail::require_positive(options.half_strike, "half_strike"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.half_dip, "half_dip"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.thickness, "thickness"));
    CT_RETURN_IF_ERROR(detail::require_finite(options.fold_amplitude, "fold_amplitude"));
    CT_RETURN_IF_ERROR(detail::require_positive(options.fold_wavelength, "fold_wavelength"));
    const FoldedVeinShape shape{options.half_strike, options.half_dip, 0.5 * options.thickness, options.fold_amplitude,
                                2.0 * std::numbers::pi / options.fold_wavelength};
    return detail::make_implicit_body(shape, options.placement, "folded_vein");
}

}  // namespace contour::synth
