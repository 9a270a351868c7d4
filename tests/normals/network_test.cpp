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
