// The software picture of a mesh: both views drawn, nothing drawn for nothing.
#include "contour/demo/mesh_render.hpp"
#include "contour/polyline.hpp"

#include <gtest/gtest.h>

#include "../core/test_support.hpp"

namespace contour {
namespace {

// An octahedron at mine-grid magnitudes, faces outward.
Mesh octahedron()
{
    Mesh m;
    m.origin = Vec3(520000.0, 6700000.0, 1000.0);
    m.vertices = {{10, 0, 0}, {-10, 0, 0}, {0, 10, 0}, {0, -10, 0}, {0, 0, 10}, {0, 0, -10}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

int64_t lit_pixels(const Image& image, int32_t x_from, int32_t x_to)
{
    int64_t count = 0;
    for (int32_t y = 0; y < image.height(); ++y)
        for (int32_t x = x_from; x < x_to; ++x)
            if (image.data()[static_cast<size_t>(y) * static_cast<size_t>(image.stride()) + 3 * static_cast<size_t>(x) +
                             2] > 45)
                ++count;
    return count;
}

TEST(MeshRender, BothViewsShowTheMesh)
{
    const auto image = demo::render_mesh(octahedron(), 400, 200);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    EXPECT_EQ(image->format(), PixelFormat::bgr8);
    const int64_t plan = lit_pixels(*image, 0, 200), oblique = lit_pixels(*image, 200, 400);
    // The plan of the octahedron is a square of diagonal 0.9 * 200 px: about half of it.
    EXPECT_NEAR(static_cast<double>(plan), 0.5 * 180 * 180, 0.1 * 0.5 * 180 * 180);
    EXPECT_GT(oblique, 5000);
}

TEST(MeshRender, RefusesEmptyOrFlatMeshesAndOddSizes)
{
    EXPECT_EQ(demo::render_mesh(Mesh{}).status().code(), Errc::invalid_argument);
    Mesh point = octahedron();
    for (Vec3& v : point.vertices) v.setZero();
    EXPECT_EQ(demo::render_mesh(point).status().code(), Errc::invalid_argument);
    EXPECT_EQ(demo::render_mesh(octahedron(), 10, 10).status().code(), Errc::invalid_argument);
    Mesh broken = octahedron();
    broken.triangles.push_back({0, 1, 99});
    EXPECT_EQ(demo::render_mesh(broken).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
