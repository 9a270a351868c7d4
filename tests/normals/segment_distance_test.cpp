#include "normals/segment_distance.hpp"

#include <gtest/gtest.h>

namespace contour::normals {
namespace {

TEST(SegmentDistance, CrossingSegmentsMeetAtTheirMiddles)
{
    const SegmentClosest c = closest_points({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.3}, {0, 1, 0.3});
    EXPECT_NEAR(c.s, 0.5, 1e-12);
    EXPECT_NEAR(c.t, 0.5, 1e-12);
    EXPECT_NEAR(c.distance, 0.3, 1e-12);
}

TEST(SegmentDistance, EndpointsAreClampedAndParallelOverlapIsCentred)
{
    const SegmentClosest apart = closest_points({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0});
    EXPECT_NEAR(apart.s, 1.0, 1e-12);
    EXPECT_NEAR(apart.t, 0.0, 1e-12);
    EXPECT_NEAR(apart.distance, std::sqrt(2.0), 1e-12);

    const SegmentClosest parallel = closest_points({0, 0, 0}, {4, 0, 0}, {1, 0.1, 0}, {3, 0.1, 0});
    EXPECT_NEAR(parallel.distance, 0.1, 1e-12);
    EXPECT_NEAR(parallel.s, 0.5, 1e-12);
}

TEST(SegmentDistance, DegenerateSegmentsArePoints)
{
    const SegmentClosest points = closest_points({1, 1, 1}, {1, 1, 1}, {1, 1, 3}, {1, 1, 3});
    EXPECT_NEAR(points.distance, 2.0, 1e-12);
    const SegmentClosest one = closest_points({0, 0, 0}, {0, 0, 0}, {-1, 1, 0}, {1, 1, 0});
    EXPECT_NEAR(one.t, 0.5, 1e-12);
    EXPECT_NEAR(one.distance, 1.0, 1e-12);
}

}  // namespace
}  // namespace contour::normals
