#include "contour/synth/drift_windows.hpp"

#include "validation.hpp"
#include "window_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace contour::synth {
namespace {

constexpr double kOreSearchAlongStep = 2.0;  // metres between samples when looking for the ore on a level
constexpr double kOreSearchAcrossStep = 1.0;
constexpr double kMaxRounds = 1e6;

Status check_layout(const DriftLayout& layout)
{
    CT_RETURN_IF_ERROR(detail::require_finite(layout.drift_azimuth_deg, "drift_azimuth_deg"));
    CT_RETURN_IF_ERROR(detail::require_positive(layout.level_spacing, "level_spacing"));
    CT_RETURN_IF_ERROR(detail::require_positive(layout.drift_width, "drift_width"));
    CT_RETURN_IF_ERROR(detail::require_positive(layout.drift_height, "drift_height"));
    CT_RETURN_IF_ERROR(detail::require_positive(layout.advance, "advance"));
    CT_RETURN_IF_ERROR(detail::require_positive(layout.cross_cut_spacing, "cross_cut_spacing"));
    if (!(std::isfinite(layout.ore_margin) && layout.ore_margin >= 0.0)) {
        return Status::error(Errc::invalid_argument, "ore_margin must be finite and not negative");
    }
    return Status::success();
}

// A straight drift: its centreline starts at `start` (on the floor) and runs
// `length` metres along `along`.
struct Drift {
    Vec3 start;
    Vec3 along;
    double length;
    std::string station;
    std::optional<double> junction;  // distance along the drift of the ore drive it crosses
};

class DriftMapper {
public:
    DriftMapper(const Body& body, const DriftLayout& layout) : body_(body), layout_(layout) {}

    // The across-strike offset (from the bounds' centre) where the level at
    // height z holds the most ore, if it holds any.
    std::optional<double> richest_offset(const Vec3& centre, const Vec3& strike, const Vec3& across, double half_along,
                                         double half_across, double z) const
    {
        std::optional<double> best;
        double best_score = 0.0;
        const auto across_samples = static_cast<int64_t>(std::floor(2.0 * half_across / kOreSearchAcrossStep)) + 1;
        const auto along_samples = static_cast<int64_t>(std::floor(2.0 * half_along / kOreSearchAlongStep)) + 1;
        for (int64_t i = 0; i < across_samples; ++i) {
            const double b = -half_across + static_cast<double>(i) * kOreSearchAcrossStep;
            double score = 0.0;
            for (int64_t j = 0; j < along_samples; ++j) {
                const Vec3 p =
                    centre + (-half_along + static_cast<double>(j) * kOreSearchAlongStep) * strike + b * across;
                score += std::max(0.0, -body_.value(Vec3(p.x(), p.y(), z)));
            }
            if (score > best_score) {
                best_score = score;
                best = b;
            }
        }
        return best;
    }

    void map(const Drift& drift, std::vector<DriftWindow>& out) const
    {
        const double advance = layout_.advance;
        const double half_width = 0.5 * layout_.drift_width;
        const auto rounds = static_cast<int>(std::ceil(drift.length / advance));
        for (int round = 0; round < rounds; ++round) {
            const double from = round * advance;
            const double to = from + advance;
            // The junction with the ore drive has no ribs, back or face of its own.
            if (drift.junction && to > *drift.junction - half_width && from < *drift.junction + half_width) continue;
            if (!near_ore(drift, from, to)) continue;
            add_round(drift, round, from, to, out);
        }
    }

private:
    // The round's box sampled at its corners, edge midpoints and centre:
    // no point of the box is 2 m from a sample, and the value is a distance.
    bool near_ore(const Drift& drift, double from, double to) const
    {
        const Vec3 left = detail::left_of(drift.along);
        double nearest = INFINITY;
        for (const double fa : {0.0, 0.5, 1.0}) {
            for (const double fl : {-0.5, 0.0, 0.5}) {
                for (const double fz : {0.0, 0.5, 1.0}) {
                    const Vec3 p = drift.start + (from + fa * (to - from)) * drift.along +
                                   fl * layout_.drift_width * left + fz * layout_.drift_height * Vec3::UnitZ();
                    nearest = std::min(nearest, body_.value(p));
                }
            }
        }
        return nearest < layout_.ore_margin;
    }

    void add_round(const Drift& drift, int round, double from, double to, std::vector<DriftWindow>& out) const
    {
        const Vec3 up = Vec3::UnitZ();
        const Vec3 left = detail::left_of(drift.along);
        const double half_width = 0.5 * layout_.drift_width;
        const double half_height = 0.5 * layout_.drift_height;
        const double half_round = 0.5 * (to - from);
        const Vec3 middle = drift.start + 0.5 * (from + to) * drift.along;
        const Vec3 end = drift.start + to * drift.along;
        char round_name[16];
        std::snprintf(round_name, sizeof round_name, " R%02d ", round + 1);
        const auto add = [&](DriftSurface surface, const Vec3& origin, const Vec3& u, const Vec3& v, double half_u,
                             double half_v, const char* what) {
            DriftWindow window;
            window.surface = surface;
            window.station = drift.station;
            window.plane = SectionPlane{origin, u, v, half_u, half_v, drift.station + round_name + what};
            out.push_back(std::move(window));
        };
        add(DriftSurface::left_rib, middle + half_width * left + half_height * up, drift.along, up, half_round,
            half_height, "rib-left");
        add(DriftSurface::right_rib, middle - half_width * left + half_height * up, drift.along, up, half_round,
            half_height, "rib-right");
        add(DriftSurface::back, middle + layout_.drift_height * up, drift.along, left, half_round, half_width, "back");
        add(DriftSurface::face, end + half_height * up, left, up, half_width, half_height, "face");
    }

    const Body& body_;
    const DriftLayout& layout_;
};

std::string level_station(double floor_rl, const char* drift)
{
    char name[48];
    std::snprintf(name, sizeof name, floor_rl == std::round(floor_rl) ? "L%.0f-%s" : "L%.2f-%s", floor_rl, drift);
    return name;
}

}  // namespace

Result<std::vector<DriftWindow>> drift_windows(const Body& body, const DriftLayout& layout)
{
    CT_RETURN_IF_ERROR(check_layout(layout));
    const Eigen::AlignedBox3d bounds = body.bounds();
    const Vec3 strike = detail::horizontal_direction(layout.drift_azimuth_deg);
    const Vec3 across = detail::left_of(strike);
    const double half_along = detail::half_extent(bounds, strike);
    const double half_across = detail::half_extent(bounds, across);
    const Vec3 centre = bounds.center();
    const DriftMapper mapper(body, layout);

    // Bound the work before doing it: levels x drifts x rounds.
    const double levels =
        detail::multiple_count(bounds.min().z() - layout.drift_height, bounds.max().z(), layout.level_spacing);
    const double cross_cuts = detail::multiple_count(-half_along, half_along, layout.cross_cut_spacing);
    const double rounds = std::ceil(2.0 * std::max(half_along, half_across) / layout.advance);
    if (levels * (1.0 + cross_cuts) * rounds > kMaxRounds) {
        return Status::error(Errc::out_of_memory, "drift layout: the spacings and advance ask for more than " +
                                                      std::to_string(static_cast<int>(kMaxRounds)) + " rounds");
    }

    std::vector<DriftWindow> windows;
    const double first_level = detail::first_multiple(bounds.min().z() - layout.drift_height, layout.level_spacing);
    const double first_cut = detail::first_multiple(-half_along, layout.cross_cut_spacing);
    for (int64_t level = 0; level < static_cast<int64_t>(levels); ++level) {
        const double floor_rl = (first_level + static_cast<double>(level)) * layout.level_spacing;
        const Vec3 level_centre(centre.x(), centre.y(), floor_rl);
        std::optional<double> ore_offset;
        if (layout.ore_drives) {
            ore_offset = mapper.richest_offset(level_centre, strike, across, half_along, half_across,
                                               floor_rl + 0.5 * layout.drift_height);
        }
        if (ore_offset) {
            const Drift ore_drive{level_centre + *ore_offset * across - half_along * strike, strike, 2.0 * half_along,
                                  level_station(floor_rl, "OD"), std::nullopt};
            mapper.map(ore_drive, windows);
        }
        if (!layout.cross_cuts) continue;
        for (int64_t cut = 0; cut < static_cast<int64_t>(cross_cuts); ++cut) {
            char name[16];
            std::snprintf(name, sizeof name, "XC%02d", static_cast<int>(cut) + 1);
            std::optional<double> junction;
            if (ore_offset) junction = *ore_offset + half_across;
            const double along = (first_cut + static_cast<double>(cut)) * layout.cross_cut_spacing;
            const Drift cross_cut{level_centre + along * strike - half_across * across, across, 2.0 * half_across,
                                  level_station(floor_rl, name), junction};
            mapper.map(cross_cut, windows);
        }
    }
    return windows;
}

Result<std::vector<SampledPolyline>> slice_drift_windows(const Body& body, std::span<const DriftWindow> windows,
                                                         const SliceOptions& options)
{
    std::vector<SampledPolyline> all;
    SliceOptions window_options = options;
    for (size_t index = 0; index < windows.size(); ++index) {
        window_options.sketch_id = static_cast<int64_t>(index);
        window_options.station = windows[index].station;
        CT_ASSIGN_OR_RETURN(std::vector<SampledPolyline> lines, slice_body(body, windows[index].plane, window_options));
        window_options.first_id += static_cast<int64_t>(lines.size());
        for (SampledPolyline& line : lines) all.push_back(std::move(line));
    }
    return all;
}

}  // namespace contour::synth
