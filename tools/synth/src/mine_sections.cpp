#include "contour/synth/mine_sections.hpp"

#include "validation.hpp"
#include "window_fit.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace contour::synth {
namespace {

Status check_options(const Eigen::AlignedBox3d& bounds, const MineSectionOptions& options)
{
    if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite()) {
        return Status::error(Errc::invalid_argument, "mine sections: the bounds must be finite and non-empty");
    }
    CT_RETURN_IF_ERROR(detail::require_finite(options.strike_azimuth_deg, "strike_azimuth_deg"));
    if (options.levels) CT_RETURN_IF_ERROR(detail::require_positive(options.level_spacing, "level_spacing"));
    if (options.cross_cuts)
        CT_RETURN_IF_ERROR(detail::require_positive(options.cross_cut_spacing, "cross_cut_spacing"));
    if (options.raise && !(options.raise_dip_deg > 0.0 && options.raise_dip_deg <= 90.0)) {
        return Status::error(Errc::invalid_argument, "raise_dip_deg must lie in (0, 90]");
    }
    if (!(std::isfinite(options.margin) && options.margin >= 0.0)) {
        return Status::error(Errc::invalid_argument, "margin must be finite and not negative");
    }
    return Status::success();
}

std::string level_name(double rl)
{
    char name[32];
    std::snprintf(name, sizeof name, rl == std::round(rl) ? "L%.0f" : "L%.2f", rl);
    return name;
}

std::string numbered(const char* prefix, int number)
{
    char name[32];
    std::snprintf(name, sizeof name, "%s%02d", prefix, number);
    return name;
}

}  // namespace

Result<std::vector<SectionPlane>> mine_sections(const Eigen::AlignedBox3d& bounds, const MineSectionOptions& options)
{
    CT_RETURN_IF_ERROR(check_options(bounds, options));
    const Vec3 strike = detail::horizontal_direction(options.strike_azimuth_deg);
    const Vec3 across = detail::left_of(strike);
    const Vec3 up = Vec3::UnitZ();
    const Vec3 centre = bounds.center();
    std::vector<SectionPlane> planes;

    if (options.levels) {
        const double spacing = options.level_spacing;
        for (double k = std::floor(bounds.min().z() / spacing) + 1.0; k * spacing < bounds.max().z(); k += 1.0) {
            const double rl = k * spacing;
            planes.push_back(detail::covering_window(bounds, Vec3(centre.x(), centre.y(), rl), strike, across,
                                                     options.margin, level_name(rl)));
        }
    }
    if (options.cross_cuts) {
        const double spacing = options.cross_cut_spacing;
        const double reach = std::ceil(detail::half_extent(bounds, strike) / spacing) - 1.0;
        int number = 1;
        for (double k = -reach; k <= reach; k += 1.0) {
            planes.push_back(detail::covering_window(bounds, centre + k * spacing * strike, across, up, options.margin,
                                                     numbered("XC", number++)));
        }
    }
    if (options.longitudinal) {
        planes.push_back(detail::covering_window(bounds, centre, strike, up, options.margin, "LONG"));
    }
    if (options.raise) {
        const double dip = options.raise_dip_deg * std::numbers::pi / 180.0;
        const Vec3 incline = std::cos(dip) * strike + std::sin(dip) * up;
        char name[32];
        std::snprintf(name, sizeof name, "RAISE%.0f", options.raise_dip_deg);
        planes.push_back(detail::covering_window(bounds, centre, across, incline, options.margin, name));
    }
    return planes;
}

Result<std::vector<SampledPolyline>> mine_sections_of(const Body& body, const MineSectionOptions& options,
                                                      const SliceOptions& slice)
{
    CT_ASSIGN_OR_RETURN(const std::vector<SectionPlane> planes, mine_sections(body.bounds(), options));
    return slice_planes(body, planes, slice);
}

}  // namespace contour::synth
