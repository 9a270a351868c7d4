#include "contour/mesh.hpp"
#include "contour/polyline.hpp"

#include <gtest/gtest.h>

namespace contour {
namespace {

TEST(Polyline, OpenAndClosedLengthsAndSegments)
{
    Polyline3 square;
    square.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    EXPECT_EQ(square.segment_count(), 3u);
    EXPECT_DOUBLE_EQ(square.length(), 3.0);
    square.closed = true;
    EXPECT_EQ(square.segment_count(), 4u);
    EXPECT_DOUBLE_EQ(square.length(), 4.0);

    Polyline2 empty;
    EXPECT_EQ(empty.segment_count(), 0u);
    EXPECT_DOUBLE_EQ(empty.length(), 0.0);
}

TEST(Mesh, AbsoluteCoordinatesKeepCentimetresAtMineGridScale)
{
    Mesh mesh;
    mesh.origin = {520000.0, 6700000.0, 1000.0};
    mesh.vertices = {{0.013, -0.027, 0.005}};
    const Eigen::Vector3d absolute = mesh.absolute(0);
    EXPECT_NEAR(absolute.x() - 520000.0, 0.013, 1e-9);
    EXPECT_NEAR(absolute.y() - 6700000.0, -0.027, 1e-9);
    // The relative part fits a float without losing the centimetre.
    EXPECT_NEAR(static_cast<float>(mesh.vertices[0].y()), -0.027, 1e-6);
}

}  // namespace
}  // namespace contour
