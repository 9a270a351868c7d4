#include "contour/synth/mine_sections.hpp"

#include "validation.hpp"
#include "window_fit.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace contour::synth {
namespace {

constexpr double kMaxPlanes = 100000.0;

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

    const double half_along = detail::half_extent(bounds, strike);
    const double levels =
        options.levels ? detail::multiple_count(bounds.min().z(), bounds.max().z(), options.level_spacing) : 0.0;
    const double cross_cuts =
        options.cross_cuts ? detail::multiple_count(-half_along, half_along, options.cross_cut_spacing) : 0.0;
    if (levels + cross_cuts > kMaxPlanes) {
        return Status::error(Errc::out_of_memory, "mine sections: the spacings ask for more than " +
                                                      std::to_string(static_cast<int>(kMaxPlanes)) + " planes");
    }
    const double first_level = detail::first_multiple(bounds.min().z(), options.level_spacing);
    for (int64_t k = 0; k < static_cast<int64_t>(levels); ++k) {
        const double rl = (first_level + static_cast<double>(k)) * options.level_spacing;
        planes.push_back(detail::covering_window(bounds, Vec3(centre.x(), centre.y(), rl), strike, across,
                                                 options.margin, level_name(rl)));
    }
    const double first_cut = detail::first_multiple(-half_along, options.cross_cut_spacing);
    for (int64_t k = 0; k < static_cast<int64_t>(cross_cuts); ++k) {
        const double along = (first_cut + static_cast<double>(k)) * options.cross_cut_spacing;
        planes.push_back(detail::covering_window(bounds, centre + along * strike, across, up, options.margin,
                                                 numbered("XC", static_cast<int>(k) + 1)));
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
