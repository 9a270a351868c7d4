#include "mesh/cube_polygonizer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <set>

namespace contour::detail {
namespace {

Eigen::Vector3d corner_point(int c) { return {static_cast<double>(c & 1), static_cast<double>((c >> 1) & 1), static_cast<double>((c >> 2) & 1)}; }

// Where the surface crosses edge `e` under linear interpolation.
Eigen::Vector3d crossing(int e, const std::array<double, 8>& v)
{
    const auto ends = cell_edge_corners(e);
    const double a = v[static_cast<size_t>(ends[0])], b = v[static_cast<size_t>(ends[1])];
    return corner_point(ends[0]) + a / (a - b) * (corner_point(ends[1]) - corner_point(ends[0]));
}

std::array<double, 8> random_values(int signs, std::mt19937& rng)
{
    std::uniform_real_distribution<double> magnitude(0.05, 1.0);
    std::array<double, 8> v{};
    for (int c = 0; c < 8; ++c) v[static_cast<size_t>(c)] = ((signs >> c) & 1) ? -magnitude(rng) : magnitude(rng);
    return v;
}

TEST(CubePolygonizer, EveryCrossedEdgeLiesOnExactlyOneLoop)
{
    std::mt19937 rng(7);
    for (int signs = 0; signs < 256; ++signs)
        for (int trial = 0; trial < 20; ++trial) {
            const auto v = random_values(signs, rng);
            const CellPolygons loops = polygonize_cell(v);
            std::multiset<int> on_loops;
            size_t total = 0;
            for (int l = 0; l < loops.loop_count; ++l) {
                EXPECT_GE(loops.loop_length[static_cast<size_t>(l)], 3);
                total += loops.loop_length[static_cast<size_t>(l)];
            }
            for (size_t n = 0; n < total; ++n) on_loops.insert(loops.edges[n]);
            std::multiset<int> crossed;
            for (int e = 0; e < 12; ++e) {
                const auto ends = cell_edge_corners(e);
                if (is_inside(v[static_cast<size_t>(ends[0])]) != is_inside(v[static_cast<size_t>(ends[1])])) crossed.insert(e);
            }
            EXPECT_EQ(on_loops, crossed) << "sign pattern " << signs;
        }
}

// A triangle side joining two vertices of one cube face must be a loop side (a segment that
// the neighbour across the face draws too), never a diagonal: else that side would belong to
// four triangles. A loop of n vertices gives n - 2 triangles, or n around a centre vertex.
TEST(CubePolygonizer, TrianglesDrawNoDiagonalOnACubeFace)
{
    std::mt19937 rng(11);
    int centred = 0;
    size_t shortest_centred = 12;
    for (int signs = 0; signs < 256; ++signs)
        for (int trial = 0; trial < 50; ++trial) {
            const auto v = random_values(signs, rng);
            const CellPolygons p = polygonize_cell(v);
            std::set<std::pair<int, int>> sides;
            size_t at = 0;
            int expected_triangles = 0;
            for (int l = 0; l < p.loop_count; ++l) {
                const size_t n = p.loop_length[static_cast<size_t>(l)];
                for (size_t k = 0; k < n; ++k) {
                    const int a = p.edges[at + k], b = p.edges[at + (k + 1) % n];
                    sides.insert({std::min(a, b), std::max(a, b)});
                }
                at += n;
                expected_triangles += static_cast<int>(n) - (l == p.centre_loop ? 0 : 2);
                if (l == p.centre_loop) shortest_centred = std::min(shortest_centred, n);
            }
            centred += p.centre_loop >= 0 ? 1 : 0;
            ASSERT_EQ(p.triangle_count, expected_triangles) << "signs " << signs;
            for (int t = 0; t < p.triangle_count; ++t)
                for (int k = 0; k < 3; ++k) {
                    const int a = p.triangles[static_cast<size_t>(t)][static_cast<size_t>(k)];
                    const int b = p.triangles[static_cast<size_t>(t)][static_cast<size_t>((k + 1) % 3)];
                    if (a == centre_vertex || b == centre_vertex) continue;
                    if (edges_share_face(a, b)) {
                        EXPECT_TRUE(sides.count({std::min(a, b), std::max(a, b)}))
                            << "signs " << signs << " edges " << a << "-" << b;
                    }
                }
        }
    // Rare, and only for long loops (the comment in cube_polygonizer.cpp relies on it).
    EXPECT_GT(centred, 0);
    EXPECT_LT(centred, 256 * 50 / 20);
    EXPECT_GE(shortest_centred, 7u);
}

TEST(CubePolygonizer, EdgeNumberingMatchesTheDocumentedLayout)
{
    for (int e = 0; e < 12; ++e) {
        const auto ends = cell_edge_corners(e);
        const int axis = e / 4;
        EXPECT_EQ(ends[1] - ends[0], 1 << axis);
        EXPECT_EQ((ends[0] >> ((axis + 1) % 3)) & 1, (e % 4) & 1);
        EXPECT_EQ((ends[0] >> ((axis + 2) % 3)) & 1, (e % 4) >> 1);
    }
}

// With one corner inside, the single triangle faces away from that corner.
TEST(CubePolygonizer, LoopsTurnCounterClockwiseSeenFromOutside)
{
    for (int corner = 0; corner < 8; ++corner) {
        std::array<double, 8> v{};
        v.fill(1.0);
        v[static_cast<size_t>(corner)] = -1.0;
        const CellPolygons loops = polygonize_cell(v);
        ASSERT_EQ(loops.loop_count, 1);
        ASSERT_EQ(loops.loop_length[0], 3);
        const Eigen::Vector3d a = crossing(loops.edges[0], v), b = crossing(loops.edges[1], v), c = crossing(loops.edges[2], v);
        const Eigen::Vector3d normal = (b - a).cross(c - a);
        EXPECT_GT(normal.dot(a - corner_point(corner)), 0) << "corner " << corner;
    }
    // And with one corner outside, toward that corner.
    for (int corner = 0; corner < 8; ++corner) {
        std::array<double, 8> v{};
        v.fill(-1.0);
        v[static_cast<size_t>(corner)] = 1.0;
        const CellPolygons loops = polygonize_cell(v);
        ASSERT_EQ(loops.loop_count, 1);
        const Eigen::Vector3d a = crossing(loops.edges[0], v), b = crossing(loops.edges[1], v), c = crossing(loops.edges[2], v);
        EXPECT_LT((b - a).cross(c - a).dot(a - corner_point(corner)), 0) << "corner " << corner;
    }
}

// Face corners 0, 3 (on z = 0) inside, 1, 2 outside: ambiguous. The decider joins whichever
// diagonal the bilinear saddle favours.
TEST(CubePolygonizer, AsymptoticDeciderFollowsTheSaddleValue)
{
    // Corners 0 and 3 inside on face z = 0, the rest of the cube outside.
    std::array<double, 8> strong_inside = {-1.0, 0.2, 0.2, -1.0, 1, 1, 1, 1};
    std::array<double, 8> strong_outside = {-0.2, 1.0, 1.0, -0.2, 1, 1, 1, 1};
    // Inside diagonal dominates: the two inside corners connect, one loop of six.
    EXPECT_EQ(polygonize_cell(strong_inside).loop_count, 1);
    // Outside dominates: the inside corners are cut off separately, two triangles.
    EXPECT_EQ(polygonize_cell(strong_outside).loop_count, 2);
}

}  // namespace
}  // namespace contour::detail
