#include "contour/normals/normal_estimator.hpp"

#include "../core/test_support.hpp"
#include "ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour {
namespace {

using testing::Ellipsoid;

std::vector<Polyline3> three_families(const Ellipsoid& e, int vertices = 120)
{
    return testing::ellipsoid_sections(e, {-20, 0, 20}, {-10, 0, 10}, {-6, 0, 6}, vertices);
}

void expect_identical(const NormalResult& a, const NormalResult& b)
{
    ASSERT_EQ(a.vertex_normals.size(), b.vertex_normals.size());
    for (size_t l = 0; l < a.vertex_normals.size(); ++l) {
        ASSERT_EQ(a.vertex_normals[l].size(), b.vertex_normals[l].size());
        for (size_t i = 0; i < a.vertex_normals[l].size(); ++i)
            ASSERT_EQ(a.vertex_normals[l][i], b.vertex_normals[l][i]) << "polyline " << l << " vertex " << i;
        for (size_t j = 0; j < a.segment_normals[l].size(); ++j)
            ASSERT_EQ(a.segment_normals[l][j], b.segment_normals[l][j]) << "polyline " << l << " segment " << j;
    }
}

TEST(NormalEstimator, CrossingSectionsOfALensGetOutwardNormalsWithoutPins)
{
    const Ellipsoid lens;
    const std::vector<Polyline3> lines = three_families(lens);
    Result<NormalResult> result = estimate_normals(lines, {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    EXPECT_GE(testing::fraction_within(lens, lines, result->vertex_normals, 15.0), 0.99);
    EXPECT_EQ(result->stats.components, 1);
    // 9 loops of three families: each pair of loops of different families crosses twice.
    EXPECT_GT(result->stats.nodes, 40);
    for (const auto& normals : result->vertex_normals)
        for (const Vec3& n : normals) EXPECT_NEAR(n.norm(), 1.0, 1e-9);
}

TEST(NormalEstimator, MineGridCoordinatesGiveTheSameNormals)
{
    Ellipsoid local;
    Ellipsoid far;
    far.centre = {520000.0, 6700000.0, 1000.0};
    const auto near_lines = three_families(local);
    const auto far_lines = three_families(far);
    Result<NormalResult> a = estimate_normals(near_lines, {});
    Result<NormalResult> b = estimate_normals(far_lines, {});
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_GE(testing::fraction_within(far, far_lines, b->vertex_normals, 15.0), 0.99);
    // The network is built in coordinates relative to the data, so nothing is
    // lost at 7e6 m. Rounding at 7e6 m (1e-9 m) can still tip a pair of
    // segments that sit right at the tolerance, which moves where a crossing
    // splits a polyline and nudges the normals nearby by a degree or so:
    // most normals are identical, and none moves much.
    size_t differing = 0;
    size_t total = 0;
    double worst = 0.0;
    for (size_t l = 0; l < near_lines.size(); ++l)
        for (size_t i = 0; i < near_lines[l].points.size(); ++i) {
            const double d = (a->vertex_normals[l][i] - b->vertex_normals[l][i]).norm();
            worst = std::max(worst, d);
            differing += d > 1e-6 ? 1 : 0;
            ++total;
        }
    EXPECT_LE(differing, total / 5);
    EXPECT_LT(worst, 0.05);
}

TEST(NormalEstimator, APinnedNormalNeverFlips)
{
    const Ellipsoid lens;
    const auto lines = three_families(lens);
    Result<NormalEstimator> estimator = NormalEstimator::create(lines);
    ASSERT_TRUE(estimator.ok());
    // A pin that contradicts the body: the pinned segment keeps it exactly.
    const Vec3 truth = lens.outward_normal(lines[4].points[10]);
    const Vec3 wrong = -truth;
    ASSERT_TRUE(estimator->pin({lines[4].id, 10, wrong}).ok());
    const NormalResult& r = estimator->result();
    EXPECT_EQ(r.segment_normals[4][10], wrong.normalized());
    EXPECT_EQ(r.stats.pinned_segments, 1);
}

TEST(NormalEstimator, IncrementalPinsEqualAFullRecompute)
{
    const Ellipsoid lens;
    const auto lines = three_families(lens);
    Result<NormalEstimator> incremental = NormalEstimator::create(lines);
    Result<NormalEstimator> full = NormalEstimator::create(lines);
    ASSERT_TRUE(incremental.ok() && full.ok());
    const std::vector<SegmentPin> pins = {{lines[0].id, 3, lens.outward_normal(lines[0].points[3])},
                                          {lines[5].id, 60, lens.outward_normal(lines[5].points[60])},
                                          {lines[8].id, 0, -lens.outward_normal(lines[8].points[0])}};
    for (const SegmentPin& pin : pins) {
        ASSERT_TRUE(incremental->pin(pin).ok());
        (void)incremental->result();  // interleave queries with pins, as the app does
    }
    for (const SegmentPin& pin : pins) ASSERT_TRUE(full->pin(pin).ok());
    full->recompute();
    expect_identical(incremental->result(), full->result());

    // Unpinning everything returns exactly to the unpinned estimate.
    Result<NormalEstimator> plain = NormalEstimator::create(lines);
    ASSERT_TRUE(plain.ok());
    for (const SegmentPin& pin : pins) ASSERT_TRUE(incremental->unpin(pin.polyline_id, pin.segment).ok());
    expect_identical(incremental->result(), plain->result());
}

TEST(NormalEstimator, FreezingKeepsAPolylineAsItIs)
{
    const Ellipsoid lens;
    const auto lines = three_families(lens);
    Result<NormalEstimator> estimator = NormalEstimator::create(lines);
    ASSERT_TRUE(estimator.ok());
    const std::vector<Vec3> before = estimator->result().segment_normals[2];
    ASSERT_TRUE(estimator->freeze(lines[2].id).ok());
    // A wrong pin elsewhere in the same component cannot turn the frozen polyline.
    ASSERT_TRUE(estimator->pin({lines[6].id, 5, -lens.outward_normal(lines[6].points[5])}).ok());
    const std::vector<Vec3>& after = estimator->result().segment_normals[2];
    for (size_t j = 0; j < before.size(); ++j) EXPECT_EQ(after[j], before[j].normalized()) << j;
    ASSERT_TRUE(estimator->unfreeze(lines[2].id).ok());
    EXPECT_EQ(estimator->pins().size(), 1u);
}

TEST(NormalEstimator, PinsAreValidated)
{
    const Ellipsoid lens;
    const auto lines = three_families(lens, 40);
    Result<NormalEstimator> estimator = NormalEstimator::create(lines);
    ASSERT_TRUE(estimator.ok());
    EXPECT_EQ(estimator->pin({999, 0, Vec3::UnitX()}).code(), Errc::not_found);
    EXPECT_EQ(estimator->pin({lines[0].id, 40, Vec3::UnitX()}).code(), Errc::invalid_argument);
    EXPECT_EQ(estimator->pin({lines[0].id, -1, Vec3::UnitX()}).code(), Errc::invalid_argument);
    EXPECT_EQ(estimator->pin({lines[0].id, 0, Vec3::Zero()}).code(), Errc::invalid_argument);
    EXPECT_EQ(estimator->pin({lines[0].id, 0, Vec3(NAN, 0, 0)}).code(), Errc::invalid_argument);
    EXPECT_EQ(estimator->unpin(lines[0].id, 0).code(), Errc::not_found);
    const Status s = estimator->pin({lines[0].id, 40, Vec3::UnitX()});
    EXPECT_EQ(s.message(), "polyline 1 has 40 segments; segment 40 does not exist");
}

TEST(NormalEstimator, StandardPcaBaselineIgnoresPins)
{
    const Ellipsoid lens;
    const auto lines = three_families(lens);
    NormalOptions baseline;
    baseline.method = NormalMethod::standard_pca;
    Result<NormalResult> plain = estimate_normals(lines, {}, baseline);
    Result<NormalResult> pinned = estimate_normals(lines, {{lines[0].id, 3, -Vec3::UnitX()}}, baseline);
    ASSERT_TRUE(plain.ok() && pinned.ok());
    expect_identical(*plain, *pinned);
    // On this easy body the baseline still orients outward, if less precisely.
    EXPECT_GE(testing::fraction_within(lens, lines, plain->vertex_normals, 45.0), 0.9);
}

TEST(NormalEstimator, ParallelSectionsThatNeverCrossGetInSectionOutwardNormals)
{
    const Ellipsoid lens;
    const auto lines = testing::ellipsoid_sections(lens, {}, {}, {-6, 0, 6}, 60);
    Result<NormalResult> result = estimate_normals(lines, {});
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result->stats.nodes, 0);
    EXPECT_EQ(result->stats.components, 3);
    for (size_t l = 0; l < lines.size(); ++l)
        for (size_t i = 0; i < lines[l].points.size(); ++i) {
            const Vec3& n = result->vertex_normals[l][i];
            EXPECT_NEAR(n.z(), 0.0, 1e-9);  // documented: in the section's plane
            EXPECT_GT(n.dot(lens.outward_normal(lines[l].points[i])), 0.3);
        }
}

// A loop met by one arc has one node, so its one piece starts mid-loop and
// wraps past its last segment to the first: every vertex still gets its own
// piece's normal.
TEST(NormalEstimator, ALoopWithOneNodeIsOnePieceAllRound)
{
    const Ellipsoid lens;
    std::vector<Polyline3> lines{lens.section(2, 0.0, 80, 1)};
    const Polyline3 across = lens.section(0, 0.0, 80, 2);
    Polyline3 arc;  // the y > 0 half of the x = 0 section: it meets the loop once, at (0, b, 0)
    arc.id = 2;
    for (const Vec3& p : across.points)
        if (p.y() - lens.centre.y() > 1.0) arc.points.push_back(p);
    lines.push_back(arc);
    Result<NormalResult> result = estimate_normals(lines, {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->stats.nodes, 1);
    for (size_t i = 0; i < lines[0].points.size(); ++i) {
        const Vec3& n = result->vertex_normals[0][i];
        EXPECT_NEAR(n.norm(), 1.0, 1e-9) << "vertex " << i;
        EXPECT_GT(n.dot(lens.outward_normal(lines[0].points[i])), 0.9) << "vertex " << i;
    }
}

TEST(NormalEstimator, ASinglePolylineAndACoplanarSetGiveDocumentedResults)
{
    const Ellipsoid lens;
    const auto one = testing::ellipsoid_sections(lens, {}, {}, {0}, 50);
    Result<NormalResult> single = estimate_normals(one, {});
    ASSERT_TRUE(single.ok());
    for (size_t i = 0; i < one[0].points.size(); ++i)
        EXPECT_GT(single->vertex_normals[0][i].dot(lens.outward_normal(one[0].points[i])), 0.9);

    // Two loops in one plane that cross: no 3D information at the crossings.
    Ellipsoid shifted = lens;
    shifted.centre.x() += 30.0;
    std::vector<Polyline3> coplanar = one;
    coplanar.push_back(shifted.section(2, 0.0, 50, 2));
    Result<NormalResult> flat = estimate_normals(coplanar, {});
    ASSERT_TRUE(flat.ok()) << flat.status().to_string();
    EXPECT_GT(flat->stats.nodes, 0);
    for (const auto& normals : flat->vertex_normals)
        for (const Vec3& n : normals) EXPECT_NEAR(n.z(), 0.0, 1e-9);
    bool flagged = false;
    for (const Doubt& d : flat->doubts) flagged |= d.reason == DoubtReason::low_reliability;
    EXPECT_TRUE(flagged);

    Polyline3 straight;
    straight.id = 9;
    straight.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    Result<NormalResult> line = estimate_normals({straight}, {});
    ASSERT_TRUE(line.ok()) << line.status().to_string();
    for (const Vec3& n : line->vertex_normals[0]) {
        EXPECT_NEAR(n.norm(), 1.0, 1e-9);
        EXPECT_NEAR(n.x(), 0.0, 1e-9);  // perpendicular to the line, whatever else
    }
}

}  // namespace
}  // namespace contour
