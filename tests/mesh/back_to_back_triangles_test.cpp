// The fins meshoptimizer leaves (two triangles on the same vertices, wound opposite ways) are
// removed in pairs; nothing else is.
#include "contour/mesh/mesh_checks.hpp"

#include "mesh/back_to_back_triangles.hpp"

#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace contour {
namespace {

std::vector<unsigned int> indices_of(const Mesh& mesh)
{
    std::vector<unsigned int> indices;
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    return indices;
}

Mesh with_indices(Mesh mesh, const std::vector<unsigned int>& indices)
{
    mesh.triangles.clear();
    for (size_t n = 0; n + 2 < indices.size(); n += 3)
        mesh.triangles.push_back({indices[n], indices[n + 1], indices[n + 2]});
    return mesh;
}

TEST(BackToBackTriangles, AFinOnAnEdgeOfACubeIsRemoved)
{
    Mesh cube = testing::cube_mesh();
    const std::vector<unsigned int> closed = indices_of(cube);
    // The shape the simplifier leaves: on the cube's edge 0-3, a fin out to a ninth vertex,
    // once each way round (the second written from another starting vertex).
    cube.vertices.push_back(Vec3(0.5, 1.5, 0.5));
    std::vector<unsigned int> finned = closed;
    finned.insert(finned.begin() + 9, {0, 3, 8});
    finned.insert(finned.end(), {8, 3, 0});
    const Result<MeshReport> broken = check_mesh(with_indices(cube, finned));
    ASSERT_TRUE(broken.ok());
    EXPECT_EQ(broken->non_manifold_edges, 1);
    EXPECT_EQ(broken->euler_characteristic, 3);

    EXPECT_EQ(detail::remove_back_to_back_triangles(finned), 1u);
    EXPECT_EQ(finned, closed);  // the others in their order
    EXPECT_TRUE(is_outward(with_indices(cube, finned)));
}

TEST(BackToBackTriangles, OnlyOppositeWindingsCancelOneForOne)
{
    // (0 1 2) three times as (0 1 2), (1 2 0), (2 0 1), twice the other way as (0 2 1), (2 1 0),
    // and a triangle of its own.
    std::vector<unsigned int> indices{0, 1, 2, 1, 2, 0, 0, 2, 1, 3, 4, 5, 2, 0, 1, 2, 1, 0};
    EXPECT_EQ(detail::remove_back_to_back_triangles(indices), 2u);
    // The earliest of each winding pair off; the last same-way copy and the lone triangle stay,
    // in their order.
    EXPECT_EQ(indices, (std::vector<unsigned int>{3, 4, 5, 2, 0, 1}));

    std::vector<unsigned int> same_way{0, 1, 2, 1, 2, 0};
    EXPECT_EQ(detail::remove_back_to_back_triangles(same_way), 0u);
    EXPECT_EQ(same_way.size(), 6u);
    std::vector<unsigned int> none;
    EXPECT_EQ(detail::remove_back_to_back_triangles(none), 0u);
}

}  // namespace
}  // namespace contour
