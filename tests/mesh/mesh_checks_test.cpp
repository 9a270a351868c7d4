#include "contour/mesh/mesh_checks.hpp"

#include "../core/test_support.hpp"
#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace contour {
namespace {

MeshReport report(const Mesh& mesh)
{
    Result<MeshReport> r = check_mesh(mesh);
    EXPECT_TRUE(r.ok()) << r.status().to_string();
    return r.ok() ? *r : MeshReport{};
}

TEST(MeshChecks, ClosedCubeAndTetrahedron)
{
    for (const Mesh& mesh : {testing::cube_mesh(Vec3(520000, 6700000, 1000), 2.0), testing::tetrahedron_mesh()}) {
        const MeshReport r = report(mesh);
        EXPECT_TRUE(r.watertight());
        EXPECT_TRUE(r.manifold());
        EXPECT_TRUE(r.outward());
        EXPECT_EQ(r.euler_characteristic, 2);
        EXPECT_EQ(r.components, 1);
        EXPECT_TRUE(is_watertight(mesh));
        EXPECT_TRUE(is_manifold(mesh));
        EXPECT_TRUE(is_outward(mesh));
        EXPECT_EQ(*euler_characteristic(mesh), 2);
    }
    EXPECT_NEAR(report(testing::cube_mesh(Vec3::Zero(), 2.0)).signed_volume, 8.0, 1e-12);
    EXPECT_NEAR(report(testing::cube_mesh(Vec3::Zero(), 2.0)).area, 24.0, 1e-12);
}

TEST(MeshChecks, InwardFacingMeshIsNotOutward)
{
    Mesh mesh = testing::cube_mesh();
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    const MeshReport r = report(mesh);
    EXPECT_TRUE(r.watertight());
    EXPECT_TRUE(r.manifold());
    EXPECT_LT(r.signed_volume, 0);
    EXPECT_FALSE(r.outward());
}

TEST(MeshChecks, MissingTriangleLeavesABoundary)
{
    Mesh mesh = testing::cube_mesh();
    mesh.triangles.pop_back();
    const MeshReport r = report(mesh);
    EXPECT_FALSE(r.watertight());
    EXPECT_EQ(r.boundary_edges, 3);
    EXPECT_FALSE(r.outward());
    EXPECT_EQ(r.euler_characteristic, 1);  // a disc
}

TEST(MeshChecks, OneFlippedTriangleIsMisoriented)
{
    Mesh mesh = testing::cube_mesh();
    std::swap(mesh.triangles[0][1], mesh.triangles[0][2]);
    const MeshReport r = report(mesh);
    EXPECT_TRUE(r.watertight());
    EXPECT_EQ(r.misoriented_edges, 3);
    EXPECT_FALSE(r.manifold());
}

TEST(MeshChecks, ThirdTriangleOnAnEdgeIsNonManifold)
{
    Mesh mesh = testing::cube_mesh();
    mesh.vertices.push_back(Vec3(0.5, 0.5, 3));
    mesh.triangles.push_back({0, 2, 8});  // on the edge 0-2 shared by two cube faces
    const MeshReport r = report(mesh);
    EXPECT_EQ(r.non_manifold_edges, 1);
    EXPECT_FALSE(r.watertight());
    EXPECT_FALSE(r.manifold());
}

TEST(MeshChecks, TwoCubesTouchingAtOneVertexAreNotVertexManifold)
{
    Mesh a = testing::cube_mesh();
    const Mesh b = testing::cube_mesh(Vec3::Zero(), 1);
    // b shifted so that its corner 0 is a's corner 7, sharing that vertex.
    const uint32_t offset = static_cast<uint32_t>(a.vertices.size());
    for (const Vec3& v : b.vertices) a.vertices.push_back(v + Vec3(1, 1, 1));
    for (auto t : b.triangles) {
        for (uint32_t& i : t) i = (i == 0) ? 7 : i + offset;
        a.triangles.push_back(t);
    }
    const MeshReport r = report(a);
    EXPECT_TRUE(r.watertight());
    EXPECT_EQ(r.non_manifold_vertices, 1);
    EXPECT_FALSE(r.manifold());
    EXPECT_EQ(r.components, 1);
}

TEST(MeshChecks, DegenerateTrianglesAreCounted)
{
    Mesh mesh = testing::cube_mesh();
    mesh.triangles.push_back({1, 1, 2});
    EXPECT_EQ(report(mesh).degenerate_triangles, 1);
    EXPECT_FALSE(report(mesh).manifold());
}

TEST(MeshChecks, InvalidMeshesAreRefused)
{
    Mesh mesh = testing::cube_mesh();
    mesh.triangles.push_back({0, 1, 8});
    EXPECT_EQ(check_mesh(mesh).status().code(), Errc::invalid_argument);
    EXPECT_FALSE(is_watertight(mesh));
    mesh = testing::cube_mesh();
    mesh.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(validate_mesh(mesh).code(), Errc::invalid_argument);
    mesh = testing::cube_mesh();
    mesh.normals.resize(3, Eigen::Vector3f::UnitZ());
    EXPECT_EQ(validate_mesh(mesh).code(), Errc::invalid_argument);
    EXPECT_FALSE(report(Mesh{}).watertight());  // empty: nothing to be watertight
}

}  // namespace
}  // namespace contour
