#include "normals/network.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour::normals {
namespace {

Polyline3 line(int64_t id, std::vector<Vec3> points, bool closed = false)
{
    Polyline3 l;
    l.id = id;
    l.points = std::move(points);
    l.closed = closed;
    return l;
}

TEST(Network, TwoCrossingPolylinesMakeOneNodeAndFourPieces)
{
    // On different planes, passing 0.05 apart: digitised lines rarely meet exactly.
    const std::vector<Polyline3> lines = {line(1, {{-10, 0, 0}, {10, 0, 0}}), line(2, {{0, -10, 0.05}, {0, 10, 0.05}})};
    Result<Network> net = build_network(lines, {0.2, 0.0});
    ASSERT_TRUE(net.ok()) << net.status().to_string();
    ASSERT_EQ(net->nodes.size(), 1u);
    EXPECT_EQ(net->pieces.size(), 4u);
    EXPECT_EQ(net->nodes[0].ends.size(), 4u);
    EXPECT_NEAR((net->nodes[0].position + net->origin).z(), 0.025, 1e-9);
    EXPECT_EQ(net->component_count, 1);
    // Every input vertex still maps to a working vertex, and pieces cover every segment.
    for (const WorkingPolyline& w : net->polylines) {
        EXPECT_EQ(w.vertex_of_input.size(), 2u);
        for (int32_t piece : w.piece_of_segment) EXPECT_GE(piece, 0);
    }
}

TEST(Network, LinesBeyondTheToleranceDoNotCross)
{
    const std::vector<Polyline3> lines = {line(1, {{-10, 0, 0}, {10, 0, 0}}), line(2, {{0, -10, 0.5}, {0, 10, 0.5}})};
    Result<Network> net = build_network(lines, {0.2, 0.0});
    ASSERT_TRUE(net.ok());
    EXPECT_TRUE(net->nodes.empty());
    EXPECT_EQ(net->pieces.size(), 2u);
    EXPECT_EQ(net->component_count, 2);  // each touches nothing: a component of its own
}

TEST(Network, CrossingsNearAVertexMergeIntoOneNode)
{
    // Line 2 passes right through vertex (0,0,0) of line 1: both adjacent
    // segments of line 1 report the crossing.
    const std::vector<Polyline3> lines = {line(1, {{-10, 0, 0}, {0, 0, 0}, {10, 1, 0}}),
                                          line(2, {{0, -10, 0.01}, {0, 10, 0.01}})};
    Result<Network> net = build_network(lines, {0.2, 0.0});
    ASSERT_TRUE(net.ok());
    ASSERT_EQ(net->nodes.size(), 1u);
    EXPECT_EQ(net->nodes[0].ends.size(), 4u);
}

TEST(Network, EndpointsThatMeetFormADegreeTwoNode)
{
    // A rib arc ending where a back arc starts, on perpendicular planes.
    const std::vector<Polyline3> lines = {line(1, {{0, 0, 0}, {0, 3, 2}, {0, 5, 5}}),
                                          line(2, {{0.02, 5, 5}, {2, 6, 5}, {5, 8, 5}})};
    Result<Network> net = build_network(lines, {0.1, 0.0});
    ASSERT_TRUE(net.ok());
    ASSERT_EQ(net->nodes.size(), 1u);
    EXPECT_EQ(net->nodes[0].ends.size(), 2u);
    EXPECT_EQ(net->pieces.size(), 2u);
}

// A level loop and a longitudinal section that both lie along a steep plate's face: for 20 m
// they run within the tolerance of each other. That is a contact along a line, which fixes
// nothing about the surface's dip: no nodes there. The loop's seam lies inside the run, and a
// cross-cut crossing the level further on still makes its node.
TEST(Network, TwoPolylinesRunningAlongEachOtherMakeNoNodesAlongTheRun)
{
    std::vector<Vec3> level;  // closed, z = 0, starting in the middle of the shared edge
    for (int x = 0; x <= 20; ++x) level.emplace_back(x, 0.03 * std::sin(x), 0);
    level.emplace_back(20, 10, 0);
    level.emplace_back(-20, 10, 0);
    for (int x = -20; x < 0; ++x) level.emplace_back(x, 0.03 * std::sin(x), 0);
    std::vector<Vec3> section{{-10, 0, 8}};  // in the plane y = 0: down, along the level's edge, up
    for (int x = -10; x <= 10; ++x) section.emplace_back(x, 0.0, 0.05 * std::cos(x));
    section.emplace_back(10, 0, 8);
    const std::vector<Polyline3> lines = {line(1, level, true), line(2, section),
                                          line(3, {{15, -5, 0.05}, {15, 5, 0.05}})};
    Result<Network> net = build_network(lines, {0.2, 0.0});
    ASSERT_TRUE(net.ok()) << net.status().to_string();
    ASSERT_EQ(net->nodes.size(), 1u);
    EXPECT_NEAR((net->nodes[0].position + net->origin).x(), 15.0, 1e-9);
    EXPECT_EQ(net->nodes[0].ends.size(), 4u);
    EXPECT_EQ(net->component_count, 2);  // the section meets nothing else
}

// A shallow crossing (20 degrees) on finely spaced vertices meets over several segment pairs, a
// run of about 1.2 m: short against a tangential run, so it still makes its node(s), all at the
// crossing.
TEST(Network, AShallowCrossingIsNotTakenForARun)
{
    std::vector<Vec3> a, b;
    const double angle = 20.0 * std::acos(-1.0) / 180.0;
    for (int i = -40; i <= 40; ++i) {
        a.emplace_back(0.25 * i, 0, 0);
        b.emplace_back(0.25 * i * std::cos(angle), 0.25 * i * std::sin(angle), 0.05);
    }
    Result<Network> net = build_network({line(1, a), line(2, b)}, {0.2, 0.0});
    ASSERT_TRUE(net.ok()) << net.status().to_string();
    ASSERT_FALSE(net->nodes.empty());
    for (const Node& node : net->nodes) EXPECT_LT((node.position + net->origin).norm(), 0.2 / std::sin(angle / 2));
    EXPECT_EQ(net->component_count, 1);
}

TEST(Network, DuplicatesAndRepeatedClosingVertexAreCleaned)
{
    const std::vector<Polyline3> lines = {
        line(7, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}}, true)};
    Result<Network> net = build_network(lines, {0.01, 10.0});
    ASSERT_TRUE(net.ok()) << net.status().to_string();
    const WorkingPolyline& w = net->polylines[0];
    EXPECT_EQ(w.points.size(), 4u);
    EXPECT_EQ(w.segment_count(), 4);
    EXPECT_EQ(w.vertex_of_input.front(), 0);
    EXPECT_EQ(w.vertex_of_input.back(), 0);  // the repeat maps onto the first vertex
    // Working segments lie on input segments 1 (0,0)->(1,0), 2, 3 and 4 (the closing one).
    EXPECT_EQ(w.segment_original, (std::vector<int32_t>{1, 2, 3, 4}));
    EXPECT_TRUE(w.planar);
    EXPECT_NEAR(std::abs(w.plane_normal.z()), 1.0, 1e-12);
}

TEST(Network, LongSegmentsAreSubdividedAndMappedBack)
{
    const std::vector<Polyline3> lines = {line(1, {{0, 0, 0}, {10, 0, 0}, {10, 1, 0}})};
    Result<Network> net = build_network(lines, {0.01, 2.5});
    ASSERT_TRUE(net.ok());
    const WorkingPolyline& w = net->polylines[0];
    EXPECT_EQ(w.segment_count(), 5);  // 10 m in four parts of 2.5 m, then 1 m
    EXPECT_EQ(w.segment_original, (std::vector<int32_t>{0, 0, 0, 0, 1}));
    EXPECT_EQ(w.vertex_of_input, (std::vector<int32_t>{0, 4, 5}));
}

TEST(Network, BadInputIsNamed)
{
    Result<Network> nan = build_network({line(3, {{0, 0, 0}, {1, NAN, 0}})}, {});
    ASSERT_FALSE(nan.ok());
    EXPECT_EQ(nan.status().code(), Errc::invalid_argument);
    EXPECT_EQ(nan.status().message(), "polyline 3 vertex 1 has a non-finite coordinate or one beyond 1e12");

    // Finite, but their sum overflows: the box centre would be infinite.
    Result<Network> huge = build_network({line(7, {{1.5e308, 0, 0}, {1.6e308, 1, 0}})}, {});
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.status().message(), "polyline 7 vertex 0 has a non-finite coordinate or one beyond 1e12");

    Result<Network> single = build_network({line(4, {{0, 0, 0}}), line(5, {{0, 0, 0}, {1, 0, 0}})}, {});
    ASSERT_FALSE(single.ok());
    EXPECT_EQ(single.status().message(), "polyline 4 has 1 vertex; at least two are needed");

    Result<Network> twice = build_network({line(6, {{0, 0, 0}, {1, 0, 0}}), line(6, {{0, 1, 0}, {1, 1, 0}})}, {});
    ASSERT_FALSE(twice.ok());
    EXPECT_EQ(twice.status().message(), "polyline id 6 is used twice");

    Result<Network> collapsed = build_network({line(8, {{1, 1, 1}, {1, 1, 1}}), line(9, {{0, 0, 0}, {1, 0, 0}})}, {});
    ASSERT_FALSE(collapsed.ok());
    EXPECT_EQ(collapsed.status().code(), Errc::degenerate);

    EXPECT_EQ(build_network({}, {}).status().code(), Errc::invalid_argument);
    EXPECT_EQ(build_network({line(1, {{0, 0, 0}, {1, 0, 0}})}, {-1.0, 0.0}).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour::normals
