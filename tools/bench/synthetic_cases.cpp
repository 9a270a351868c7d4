#include "synthetic_cases.hpp"

#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/normals/network_bounds.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/drift_windows.hpp"
#include "contour/synth/mesh_clip.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace contour::bench {
namespace {

constexpr double noise_sigma_m = 0.05;
constexpr uint64_t noise_seed = 7;

std::unique_ptr<synth::Body> body_named(const std::string& name)
{
    for (auto& body : synth::standard_bodies())
        if (name == body->name()) return std::move(body);
    return nullptr;
}

enum class Sampling { sections, mine_spacing, drift_windows };

struct CaseRecipe {
    const char* name;
    const char* body;
    Sampling sampling;
    double level_spacing = 0;  // sections: levels and cross-cuts only, no longitudinal section or raise
    double cross_cut_spacing = 0;
};

// The paper-size cases: spacings chosen per body for 38-76 nodes and 63-123 pieces, the range
// of the paper's Table 1. Then the folded vein at a mine's usual spacing, and as drift windows.
constexpr std::array<CaseRecipe, 7> recipes = {{
    {"paper_bent_lens", "bent_lens", Sampling::sections, 10.0, 15.0},
    {"paper_merged_lenses", "merged_lenses", Sampling::sections, 12.0, 18.0},
    {"paper_ellipsoidal_lens", "ellipsoidal_lens", Sampling::sections, 12.0, 15.0},
    {"paper_folded_vein", "folded_vein", Sampling::sections, 18.0, 22.0},
    {"paper_thin_steep_tabular", "thin_steep_tabular", Sampling::sections, 14.0, 15.0},
    {"mine_folded_vein", "folded_vein", Sampling::mine_spacing},
    {"drifts_folded_vein", "folded_vein", Sampling::drift_windows},
}};

std::string spacing_text(double metres)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g m", metres);
    return buffer;
}

Result<std::vector<synth::SampledPolyline>> sample(const synth::Body& body, const CaseRecipe& recipe,
                                                   std::string& layout)
{
    switch (recipe.sampling) {
    case Sampling::sections: {
        synth::MineSectionOptions sections;
        sections.level_spacing = recipe.level_spacing;
        sections.cross_cut_spacing = recipe.cross_cut_spacing;
        sections.longitudinal = false;
        sections.raise = false;
        layout = "levels " + spacing_text(recipe.level_spacing) + ", cross-cuts " +
                 spacing_text(recipe.cross_cut_spacing);
        return synth::mine_sections_of(body, sections);
    }
    case Sampling::mine_spacing: {
        const synth::MineSectionOptions sections;
        layout = "levels " + spacing_text(sections.level_spacing) + ", cross-cuts " +
                 spacing_text(sections.cross_cut_spacing) + ", a longitudinal section, a raise";
        return synth::mine_sections_of(body, sections);
    }
    case Sampling::drift_windows: {
        layout = "drift windows: ribs, backs and faces of every mapped round, a vertex every 0.5 m";
        CT_ASSIGN_OR_RETURN(const std::vector<synth::DriftWindow> windows, synth::drift_windows(body));
        synth::SliceOptions slice;
        slice.spacing = 0.5;
        return synth::slice_drift_windows(body, windows, slice);
    }
    }
    return Status::error(Errc::internal, "unknown sampling");
}

// Mine grid to the drives' frame: x along strike, y across it (horizontal), z up.
Eigen::Matrix3d drive_frame(double strike_azimuth_deg)
{
    const double a = strike_azimuth_deg * std::numbers::pi / 180.0;
    const Vec3 along(std::sin(a), std::cos(a), 0.0);  // azimuth clockwise from grid north (y)
    Eigen::Matrix3d rotation;
    rotation.row(0) = along.transpose();
    rotation.row(1) = Vec3::UnitZ().cross(along).transpose();
    rotation.row(2) = Vec3::UnitZ().transpose();
    return rotation;
}

}  // namespace

std::vector<std::string> synthetic_case_names()
{
    std::vector<std::string> names;
    for (const CaseRecipe& r : recipes) names.emplace_back(r.name);
    return names;
}

Result<SyntheticCase> make_synthetic_case(const std::string& name)
{
    const auto recipe = std::find_if(recipes.begin(), recipes.end(), [&](const CaseRecipe& r) { return name == r.name; });
    if (recipe == recipes.end()) return Status::error(Errc::not_found, "no synthetic case named " + name);
    SyntheticCase c;
    c.name = recipe->name;
    c.body = body_named(recipe->body);
    if (!c.body) return Status::error(Errc::internal, std::string("tools/synth has no body named ") + recipe->body);
    CT_ASSIGN_OR_RETURN(c.sampled, sample(*c.body, *recipe, c.layout));
    CT_RETURN_IF_ERROR(synth::add_digitisation_noise(c.sampled, noise_sigma_m, noise_seed));
    for (const auto& s : c.sampled) c.lines.push_back(s.line);
    return c;
}

Result<TruthReference> TruthReference::create(const SyntheticCase& c)
{
    TruthReference r;
    r.diagonal_ = polyline_diagonal(c.lines);
    if (!(r.diagonal_ > 0)) return Status::error(Errc::degenerate, c.name + ": the data have no extent");
    MarchingCubesOptions fine;
    fine.cell_size = r.diagonal_ / 200.0;
    fine.region = c.body->bounds();
    fine.lipschitz = 1.5;  // the bodies' value() is close to a signed distance
    CT_ASSIGN_OR_RETURN(r.truth_, marching_cubes(*c.body, fine));
    r.to_drive_frame_ = drive_frame(c.strike_azimuth_deg);
    for (const Polyline3& line : c.lines)
        for (const Vec3& p : line.points) r.covered_.extend(r.to_drive_frame_ * p);
    r.truth_part_ = synth::clip_to_box(r.truth_, r.to_drive_frame_, r.covered_);
    if (r.truth_part_.empty()) return Status::error(Errc::degenerate, c.name + ": the true surface misses the data's box");
    return r;
}

Result<TruthError> TruthReference::error_of(const Mesh& model) const
{
    const Mesh model_part = synth::clip_to_box(model, to_drive_frame_, covered_);
    if (model_part.empty()) return Status::error(Errc::degenerate, "the model has no triangle where the data reach");
    DistanceOptions sampling;
    sampling.spacing = distance_sampling_fraction * diagonal_;
    CT_ASSIGN_OR_RETURN(const SurfaceDistance from_model, surface_distance(model_part, truth_, sampling));
    CT_ASSIGN_OR_RETURN(const SurfaceDistance from_truth, surface_distance(truth_part_, model, sampling));
    const double n_model = static_cast<double>(from_model.samples);
    const double n_truth = static_cast<double>(from_truth.samples);
    const double mean_square =
        (n_model * from_model.rms * from_model.rms + n_truth * from_truth.rms * from_truth.rms) / (n_model + n_truth);
    TruthError e;
    e.rms_percent = 100.0 * std::sqrt(mean_square) / diagonal_;
    e.hausdorff_percent = 100.0 * std::max(from_model.max, from_truth.max) / diagonal_;
    return e;
}

double share_within(const SyntheticCase& c, const std::vector<std::vector<Vec3>>& normals, double degrees)
{
    const double min_cos = std::cos(degrees * std::numbers::pi / 180.0);
    size_t within = 0;
    size_t total = 0;
    for (size_t l = 0; l < c.sampled.size() && l < normals.size(); ++l)
        for (size_t i = 0; i < c.sampled[l].true_normals.size() && i < normals[l].size(); ++i) {
            within += normals[l][i].normalized().dot(c.sampled[l].true_normals[i]) >= min_cos ? 1 : 0;
            ++total;
        }
    return total == 0 ? 0.0 : static_cast<double>(within) / static_cast<double>(total);
}

std::string json_number(double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::vector<std::string> split_case_list(const std::string& list)
{
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t end = std::min(list.find(',', start), list.size());
        if (end > start) out.push_back(list.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

Result<std::string> cases_json(const std::vector<std::string>& names, const char* program,
                               const std::function<Result<std::string>(const std::string&)>& run_one)
{
    std::string json = "[";
    for (size_t i = 0; i < names.size(); ++i) {
        std::fprintf(stderr, "%s: %s\n", program, names[i].c_str());
        CT_ASSIGN_OR_RETURN(const std::string one, run_one(names[i]));
        json += (i == 0 ? "\n  " : ",\n  ") + one;
    }
    return json + "]";
}

}  // namespace contour::bench
