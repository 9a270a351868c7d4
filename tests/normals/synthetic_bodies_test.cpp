// The normals against analytic orebodies (tools/synth) sliced the way a mine
// samples them, with digitisation noise, against the true outward normals.
#include "contour/normals/normal_estimator.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/drift_windows.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace contour {
namespace {

struct Score {
    double within_15 = 0.0;  // fraction of vertices within 15 degrees of the truth
    double outward = 0.0;    // fraction on the right side (positive dot with the truth)
};

Score score(const std::vector<synth::SampledPolyline>& lines, const NormalResult& result)
{
    const double min_cos = std::cos(15.0 * M_PI / 180.0);
    size_t within = 0;
    size_t outward = 0;
    size_t total = 0;
    for (size_t l = 0; l < lines.size(); ++l)
        for (size_t i = 0; i < lines[l].line.points.size(); ++i) {
            const double c = result.vertex_normals[l][i].dot(lines[l].true_normals[i]);
            within += c >= min_cos ? 1 : 0;
            outward += c > 0.0 ? 1 : 0;
            ++total;
        }
    return {static_cast<double>(within) / static_cast<double>(total), static_cast<double>(outward) / static_cast<double>(total)};
}

std::vector<Polyline3> polylines_of(const std::vector<synth::SampledPolyline>& sampled)
{
    std::vector<Polyline3> lines;
    for (const auto& s : sampled) lines.push_back(s.line);
    return lines;
}

std::unique_ptr<synth::Body> body_named(const std::string& name)
{
    for (auto& body : synth::standard_bodies())
        if (name == body->name()) return std::move(body);
    return nullptr;
}

// Smooth bodies, densely sampled (levels 6 m, cross-cuts 7.5 m apart, a
// longitudinal section and a raise; vertices every metre; 2 cm digitising noise).
struct DenseCase {
    const char* body;
    double within_15;
};

void PrintTo(const DenseCase& c, std::ostream* out) { *out << c.body; }

class SmoothDense : public ::testing::TestWithParam<DenseCase> {};

TEST_P(SmoothDense, NinetyNinePercentWithinFifteenDegreesWithoutPins)
{
    const auto body = body_named(GetParam().body);
    ASSERT_NE(body, nullptr);
    synth::MineSectionOptions sections;
    sections.level_spacing = 6.0;
    sections.cross_cut_spacing = 7.5;
    Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body, sections);
    ASSERT_TRUE(sampled.ok()) << sampled.status().to_string();
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.02, 7).ok());
    Result<NormalResult> result = estimate_normals(polylines_of(*sampled), {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const Score s = score(*sampled, *result);
    std::printf("%s dense: %.4f within 15 degrees, %.4f outward, %d nodes\n", GetParam().body, s.within_15, s.outward,
                result->stats.nodes);
    EXPECT_GE(s.within_15, GetParam().within_15);
    EXPECT_GE(s.outward, 0.999);
}

// The merged lenses curve sharply along the seam where they join, which
// costs the last percent there (measured 0.990).
INSTANTIATE_TEST_SUITE_P(Bodies, SmoothDense,
                         ::testing::Values(DenseCase{"ellipsoidal_lens", 0.99}, DenseCase{"merged_lenses", 0.985}));

struct Floor {
    const char* body;
    double within_15;  // measured with this library (docs/NORMALS.md); a change must not fall below
    double outward;
};

// Every body at a mine's usual spacing (levels 12 m, cross-cuts 15 m; 5 cm noise).
void PrintTo(const Floor& f, std::ostream* out) { *out << f.body; }

class MineSpacing : public ::testing::TestWithParam<Floor> {};

TEST_P(MineSpacing, OrientationHoldsAndAccuracyDoesNotRegress)
{
    const auto body = body_named(GetParam().body);
    ASSERT_NE(body, nullptr);
    Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body);
    ASSERT_TRUE(sampled.ok());
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
    Result<NormalResult> result = estimate_normals(polylines_of(*sampled), {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const Score s = score(*sampled, *result);
    std::printf("%s mine spacing: %.4f within 15 degrees, %.4f outward\n", GetParam().body, s.within_15, s.outward);
    EXPECT_GE(s.within_15, GetParam().within_15);
    EXPECT_GE(s.outward, GetParam().outward);
}

INSTANTIATE_TEST_SUITE_P(Bodies, MineSpacing,
                         ::testing::Values(Floor{"ellipsoidal_lens", 0.97, 0.999}, Floor{"folded_vein", 0.94, 0.999},
                                           Floor{"merged_lenses", 0.98, 0.999}, Floor{"thin_steep_tabular", 0.91, 0.99},
                                           Floor{"bent_lens", 0.92, 0.999}));

// The real shape of logging data: short open arcs on the ribs, backs and
// faces of drifts, in clusters far apart (many components).
class DriftWindows : public ::testing::TestWithParam<const char*> {};

TEST_P(DriftWindows, ClustersFarApartStillPointOut)
{
    const auto body = body_named(GetParam());
    ASSERT_NE(body, nullptr);
    Result<std::vector<synth::DriftWindow>> windows = synth::drift_windows(*body);
    ASSERT_TRUE(windows.ok());
    synth::SliceOptions slice;
    slice.spacing = 0.5;
    Result<std::vector<synth::SampledPolyline>> sampled = synth::slice_drift_windows(*body, *windows, slice);
    ASSERT_TRUE(sampled.ok());
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
    Result<NormalResult> result = estimate_normals(polylines_of(*sampled), {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const Score s = score(*sampled, *result);
    std::printf("%s drift windows: %zu arcs, %d components: %.4f outward, %.4f within 15 degrees\n", GetParam(),
                sampled->size(), result->stats.components, s.outward, s.within_15);
    EXPECT_GT(result->stats.components, 1);
    EXPECT_GE(s.outward, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Bodies, DriftWindows,
                         ::testing::Values("ellipsoidal_lens", "folded_vein", "merged_lenses", "thin_steep_tabular",
                                           "bent_lens"));

// A sparse layout (levels 25 m apart, cross-cuts every 10 m) on the bent lens:
// without pins part of it comes out inward. The geologist takes the top
// suggestion, confirms it or pins its opposite, at most three times.
TEST(SuggestedPins, SettleAFlippedPartWithAtMostThreePins)
{
    const auto body = body_named("bent_lens");
    synth::DriftLayout layout;
    layout.level_spacing = 25.0;
    layout.cross_cut_spacing = 10.0;
    Result<std::vector<synth::DriftWindow>> windows = synth::drift_windows(*body, layout);
    ASSERT_TRUE(windows.ok());
    synth::SliceOptions slice;
    slice.spacing = 0.5;
    Result<std::vector<synth::SampledPolyline>> sampled = synth::slice_drift_windows(*body, *windows, slice);
    ASSERT_TRUE(sampled.ok());
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 11).ok());
    const std::vector<Polyline3> lines = polylines_of(*sampled);
    Result<NormalEstimator> estimator = NormalEstimator::create(lines);
    ASSERT_TRUE(estimator.ok());
    const double before = score(*sampled, estimator->result()).outward;
    ASSERT_LT(before, 0.99) << "the case must start with a flipped part";
    int pins = 0;
    while (pins < 3 && score(*sampled, estimator->result()).outward < 0.99) {
        const auto& suggestions = estimator->result().suggestions;
        ASSERT_FALSE(suggestions.empty());
        const PinSuggestion pick = suggestions.front();
        size_t l = 0;
        while (lines[l].id != pick.polyline_id) ++l;
        const auto& truth = (*sampled)[l].true_normals;
        const Vec3 t = truth[static_cast<size_t>(pick.segment)] + truth[(static_cast<size_t>(pick.segment) + 1) % truth.size()];
        const Vec3 normal = pick.current_normal.dot(t) >= 0.0 ? pick.current_normal : Vec3(-pick.current_normal);
        ASSERT_TRUE(estimator->pin({pick.polyline_id, pick.segment, normal}).ok());
        ++pins;
    }
    const double after = score(*sampled, estimator->result()).outward;
    std::printf("bent lens, sparse drifts: %.4f outward, %.4f after %d suggested pins\n", before, after, pins);
    EXPECT_GE(after, 0.99);
}

// The paper's baseline on the same data, for the comparison of its Table 1.
TEST(StandardPcaBaseline, IsWorseThanTheImprovedMethodOnALens)
{
    const auto body = body_named("ellipsoidal_lens");
    Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body);
    ASSERT_TRUE(sampled.ok());
    ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
    NormalOptions baseline;
    baseline.method = NormalMethod::standard_pca;
    Result<NormalResult> improved = estimate_normals(polylines_of(*sampled), {});
    Result<NormalResult> standard = estimate_normals(polylines_of(*sampled), {}, baseline);
    ASSERT_TRUE(improved.ok() && standard.ok());
    EXPECT_GT(score(*sampled, *improved).within_15, score(*sampled, *standard).within_15 + 0.05);
}

}  // namespace
}  // namespace contour
