#include "normals/segment_pairs.hpp"

#include "normals/segment_distance.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace contour::normals {
namespace {

// A working polyline as build_network leaves it before the splits: points,
// best-fit plane (here: the plane the generator drew on, or any normal for
// the non-planar ones; the search must not rely on it being right).
WorkingPolyline working(std::vector<Vec3> points, bool closed, const Vec3& normal)
{
    WorkingPolyline w;
    w.points = std::move(points);
    w.closed = closed;
    w.plane_normal = normal.normalized();
    return w;
}

// A noisy closed section of a sphere of radius r by the plane normal . x = offset.
WorkingPolyline section(const Vec3& normal, double offset, double r, int vertices, double noise, std::mt19937& rng)
{
    const Vec3 n = normal.normalized();
    const Vec3 u = n.unitOrthogonal();
    const Vec3 v = n.cross(u);
    const double radius = std::sqrt(std::max(0.0, r * r - offset * offset));
    std::normal_distribution<double> jitter(0.0, noise);
    std::vector<Vec3> points;
    for (int i = 0; i < vertices; ++i) {
        const double a = 2.0 * M_PI * i / vertices;
        points.push_back(offset * n + radius * (std::cos(a) * u + std::sin(a) * v) +
                         Vec3(jitter(rng), jitter(rng), jitter(rng)));
    }
    return working(std::move(points), true, n);
}

// Every pair of segments of different polylines within the tolerance, by brute force.
std::set<std::pair<int32_t, int32_t>> close_pairs(const std::vector<WorkingPolyline>& lines, double tolerance)
{
    const std::vector<int32_t> first = first_segments(lines);
    std::set<std::pair<int32_t, int32_t>> out;
    for (size_t a = 0; a < lines.size(); ++a)
        for (size_t b = a + 1; b < lines.size(); ++b)
            for (int32_t i = 0; i < lines[a].segment_count(); ++i)
                for (int32_t j = 0; j < lines[b].segment_count(); ++j) {
                    const SegmentClosest c = closest_points(lines[a].segment_start(i), lines[a].segment_end(i),
                                                            lines[b].segment_start(j), lines[b].segment_end(j));
                    if (c.distance <= tolerance) out.emplace(first[a] + i, first[b] + j);
                }
    return out;
}

void expect_superset_once(const std::vector<WorkingPolyline>& lines, double tolerance)
{
    const std::vector<int32_t> first = first_segments(lines);
    const auto candidates = candidate_segment_pairs(lines, tolerance);
    std::set<std::pair<int32_t, int32_t>> seen;
    for (const auto& [i, j] : candidates) {
        EXPECT_LT(i, j);
        const auto line_of = [&](int32_t g) { return std::upper_bound(first.begin(), first.end(), g) - first.begin(); };
        EXPECT_NE(line_of(i), line_of(j)) << "a polyline is never paired with itself";
        EXPECT_TRUE(seen.emplace(i, j).second) << "pair " << i << "," << j << " reported twice";
    }
    const auto truth = close_pairs(lines, tolerance);
    for (const auto& pair : truth)
        EXPECT_TRUE(seen.count(pair) == 1) << "missed close pair " << pair.first << "," << pair.second;
    // And it prunes: crossing sections meet in a few places, not everywhere.
    EXPECT_LE(candidates.size(), 4 * truth.size() + 16 * lines.size());
}

// Short sections are paired by one pass over each, long ones by walking
// their box trees: both must find every close pair.
class SegmentPairsOfSections : public ::testing::TestWithParam<int> {};

TEST_P(SegmentPairsOfSections, FindEveryClosePairOfNoisyCrossingSections)
{
    const int vertices = GetParam();
    std::mt19937 rng(7);
    std::vector<WorkingPolyline> lines;
    for (int k = 0; k < 4; ++k) lines.push_back(section(Vec3::UnitX(), -6.0 + 4.0 * k, 10.0, vertices, 0.03, rng));
    for (int k = 0; k < 4; ++k) lines.push_back(section(Vec3::UnitZ(), -6.0 + 4.0 * k, 10.0, vertices, 0.03, rng));
    lines.push_back(section(Vec3(1, 0, 1), 1.0, 10.0, vertices, 0.03, rng));  // an inclined raise
    expect_superset_once(lines, 0.2);
    expect_superset_once(lines, 1.5);  // a tolerance of several segment lengths
}

INSTANTIATE_TEST_SUITE_P(ShortAndLong, SegmentPairsOfSections, ::testing::Values(60, 400));

TEST(SegmentPairs, AWrongPlaneNormalOrANonPlanarLineOnlyCostsPruning)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> step(-1.0, 1.0);
    std::vector<WorkingPolyline> lines;
    for (int k = 0; k < 5; ++k) {
        std::vector<Vec3> walk{Vec3(step(rng), step(rng), step(rng)) * 3.0};
        for (int i = 0; i < 80; ++i) walk.push_back(walk.back() + Vec3(step(rng), step(rng), step(rng)));
        lines.push_back(working(std::move(walk), k % 2 == 0, Vec3(0.3, -0.5, 0.8)));
    }
    lines.push_back(section(Vec3::UnitY(), 0.5, 6.0, 40, 0.0, rng));
    lines.back().plane_normal = Vec3::UnitX();  // wrong on purpose
    const auto truth = close_pairs(lines, 0.4);
    ASSERT_GT(truth.size(), 5u) << "the walks should meet";
    const std::vector<int32_t> first = first_segments(lines);
    const auto candidates = candidate_segment_pairs(lines, 0.4);
    const std::set<std::pair<int32_t, int32_t>> seen(candidates.begin(), candidates.end());
    EXPECT_EQ(seen.size(), candidates.size());
    for (const auto& pair : truth) EXPECT_EQ(seen.count(pair), 1u) << pair.first << "," << pair.second;
}

TEST(SegmentPairs, CoplanarAndParallelSectionsAtMineGridOffsets)
{
    // Working points are relative to the data's centre, but a large common
    // offset must still not lose a pair to rounding.
    std::mt19937 rng(3);
    std::vector<WorkingPolyline> lines;
    for (int k = 0; k < 3; ++k) lines.push_back(section(Vec3::UnitZ(), 0.0, 5.0 + k * 0.1, 50, 0.0, rng));
    for (int k = 0; k < 3; ++k) lines.push_back(section(Vec3::UnitZ(), 0.15 * k + 1.0, 8.0, 50, 0.0, rng));
    for (WorkingPolyline& w : lines)
        for (Vec3& p : w.points) p += Vec3(2500.0, -4000.0, 300.0);
    expect_superset_once(lines, 0.12);
}

TEST(SegmentPairs, FewerThanTwoPolylinesHaveNoPairs)
{
    std::mt19937 rng(5);
    EXPECT_TRUE(candidate_segment_pairs({}, 0.1).empty());
    EXPECT_TRUE(candidate_segment_pairs({section(Vec3::UnitX(), 0.0, 3.0, 20, 0.0, rng)}, 0.1).empty());
}

}  // namespace
}  // namespace contour::normals
