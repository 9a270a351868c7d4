#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/mesh/remesh.hpp"
#include "contour/mesh/simplify.hpp"
#include "contour/mesh/vertex_normals.hpp"
#include "contour/mesh/weld.hpp"

#include "../core/test_support.hpp"
#include "analytic_fields.hpp"
#include "mesh_test_shapes.hpp"

#include <gtest/gtest.h>

namespace contour {
namespace {

Mesh lens_mesh(double cells_per_diagonal)
{
    static const testing::EllipsoidField lens(testing::mine_centre, Vec3(75, 25, 12));
    MarchingCubesOptions options;
    options.cell_size = lens.bounds().diagonal().norm() / cells_per_diagonal;
    Result<Mesh> mesh = marching_cubes(lens, options);
    EXPECT_TRUE(mesh.ok());
    return std::move(mesh).value();
}

// The cube as a triangle soup: every triangle with its own three vertices.
Mesh soup_of(const Mesh& mesh)
{
    Mesh soup;
    soup.origin = mesh.origin;
    for (const auto& t : mesh.triangles) {
        const uint32_t first = static_cast<uint32_t>(soup.vertices.size());
        for (uint32_t v : t) soup.vertices.push_back(mesh.vertices[v]);
        soup.triangles.push_back({first, first + 1, first + 2});
    }
    return soup;
}

TEST(PointTriangleDistance, RegionsOfTheTriangle)
{
    const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
    EXPECT_DOUBLE_EQ(point_triangle_distance(Vec3(0.5, 0.5, 3), a, b, c), 3);     // above the face
    EXPECT_DOUBLE_EQ(point_triangle_distance(Vec3(-1, -1, 0), a, b, c), std::sqrt(2.0));  // vertex a
    EXPECT_DOUBLE_EQ(point_triangle_distance(Vec3(1, -2, 0), a, b, c), 2);        // edge ab
    EXPECT_NEAR(point_triangle_distance(Vec3(2, 2, 0), a, b, c), std::sqrt(2.0), 1e-15);  // edge bc
    EXPECT_DOUBLE_EQ(point_triangle_distance(Vec3(4, 0, 0), a, b, a), 2);          // degenerate: a segment
}

TEST(SurfaceDistance, OffsetCubesAreTheirOffsetApart)
{
    const Mesh small = testing::cube_mesh(Vec3(520000, 6700000, 1000), 1.0);
    Mesh large = testing::cube_mesh(Vec3(520000, 6700000, 1000) - Vec3::Constant(0.25), 1.5);
    const Result<SurfaceDistance> d = hausdorff_distance(small, large);
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    // Every point of the small cube is 0.25 from the large one; the large cube's corners are
    // 0.25 * sqrt(3) from the small one.
    EXPECT_NEAR(d->max, 0.25 * std::sqrt(3.0), 1e-9);
    const Result<SurfaceDistance> inward = surface_distance(small, large);
    ASSERT_TRUE(inward.ok());
    EXPECT_NEAR(inward->max, 0.25, 1e-9);
    EXPECT_NEAR(inward->mean, 0.25, 1e-9);
    EXPECT_EQ(hausdorff_distance(small, Mesh{}).status().code(), Errc::invalid_argument);
}

// The early-break maximum is the exhaustive one, bit for bit, both ways between a dense mesh and
// a coarse one, and between meshes with different origins.
TEST(SurfaceDistance, MaxOnlyEqualsTheExhaustiveMaximum)
{
    const Mesh full = lens_mesh(70);
    SimplifyOptions options;
    options.target_triangles = 800;
    const Result<Mesh> coarse = simplify_mesh(full, options);
    ASSERT_TRUE(coarse.ok());
    Mesh shifted = *coarse;
    shifted.origin += Vec3(0.3, -0.2, 0.1);
    for (const DistanceOptions sampling : {DistanceOptions{1, 0}, DistanceOptions{2, 0}, DistanceOptions{2, 1.0}}) {
        for (const auto& [from, to] : {std::pair<const Mesh*, const Mesh*>{&full, &*coarse}, {&*coarse, &full},
                                       {&shifted, &full}, {&full, &shifted}}) {
            const Result<SurfaceDistance> exhaustive = surface_distance(*from, *to, sampling);
            const Result<double> fast = max_surface_distance(*from, *to, sampling);
            ASSERT_TRUE(exhaustive.ok() && fast.ok());
            EXPECT_EQ(*fast, exhaustive->max) << "subdivisions " << sampling.subdivisions << ", spacing " << sampling.spacing;
            // Asked to stop above half the maximum, it returns a distance above that, at most the maximum.
            const Result<double> stopped = max_surface_distance(*from, *to, sampling, exhaustive->max / 2);
            ASSERT_TRUE(stopped.ok());
            if (exhaustive->max > 0) {
                EXPECT_GT(*stopped, exhaustive->max / 2);
            }
            EXPECT_LE(*stopped, exhaustive->max);
        }
    }
    EXPECT_GT(*max_surface_distance(full, *coarse, DistanceOptions{2, 0}), 0.01);
    EXPECT_EQ(max_surface_distance(full, Mesh{}).status().code(), Errc::invalid_argument);
}

TEST(Weld, SoupBecomesAClosedMeshAgain)
{
    const Mesh cube = testing::cube_mesh(Vec3(520000, 6700000, 1000));
    const Mesh soup = soup_of(cube);
    EXPECT_FALSE(is_watertight(soup));
    WeldStats stats;
    const Result<Mesh> welded = weld_vertices(soup, 0, &stats);
    ASSERT_TRUE(welded.ok());
    EXPECT_EQ(welded->vertices.size(), 8u);
    EXPECT_EQ(stats.merged_vertices, 36u - 8u);
    EXPECT_TRUE(is_outward(*welded));
}

TEST(Weld, ToleranceMergesNearbyVerticesAndDropsCollapsedTriangles)
{
    Mesh mesh = testing::cube_mesh();
    mesh.vertices.push_back(mesh.vertices[0] + Vec3(1e-4, 0, 0));  // a near-duplicate of vertex 0
    mesh.triangles.push_back({0, 8, 1});                           // a sliver that collapses
    WeldStats stats;
    const Result<Mesh> exact = weld_vertices(mesh, 0);
    ASSERT_TRUE(exact.ok());
    EXPECT_EQ(exact->vertices.size(), 9u);
    const Result<Mesh> welded = weld_vertices(mesh, 1e-3, &stats);
    ASSERT_TRUE(welded.ok());
    EXPECT_EQ(welded->vertices.size(), 8u);
    EXPECT_EQ(stats.removed_triangles, 1u);
    EXPECT_TRUE(is_outward(*welded));
    EXPECT_EQ(weld_vertices(mesh, -1).status().code(), Errc::invalid_argument);
}

TEST(VertexNormals, PointOutOfASphere)
{
    const testing::SphereField sphere(testing::mine_centre, 10);
    MarchingCubesOptions options;
    options.cell_size = 0.5;
    options.vertex_normals = false;
    Result<Mesh> mesh = marching_cubes(sphere, options);
    ASSERT_TRUE(mesh.ok());
    ASSERT_TRUE(mesh->normals.empty());
    ASSERT_TRUE(compute_vertex_normals(*mesh).ok());
    ASSERT_EQ(mesh->normals.size(), mesh->vertices.size());
    for (size_t v = 0; v < mesh->vertices.size(); ++v) {
        EXPECT_NEAR(mesh->normals[v].norm(), 1.0f, 1e-5f);
        EXPECT_GT(mesh->normals[v].cast<double>().dot((mesh->absolute(v) - testing::mine_centre).normalized()), 0.98);
    }
}

// The simplified lens stays within the error asked for, measured as a Hausdorff distance, and
// stays closed and manifold.
TEST(Simplify, StaysWithinTheStatedErrorAndClosed)
{
    const Mesh full = lens_mesh(70);
    for (double error : {0.15, 0.5}) {
        SimplifyOptions options;
        options.max_error = error;
        SimplifyStats stats;
        const Result<Mesh> simple = simplify_mesh(full, options, &stats);
        ASSERT_TRUE(simple.ok()) << simple.status().to_string();
        EXPECT_LT(simple->triangles.size() * 4, full.triangles.size()) << "error " << error;
        // Measured here independently, with samples every 2 m on the large simplified triangles (cells are 2.4 m).
        const Result<SurfaceDistance> d = hausdorff_distance(full, *simple, DistanceOptions{2, 2.0});
        ASSERT_TRUE(d.ok());
        EXPECT_LE(d->max, error) << "error " << error;
        EXPECT_GT(d->max, error / 10) << "error " << error;  // it did use the freedom given
        EXPECT_LE(stats.measured_error, error);
        EXPECT_TRUE(stats.topology_kept);
        const Result<MeshReport> r = check_mesh(*simple);
        ASSERT_TRUE(r.ok());
        EXPECT_TRUE(r->outward()) << "error " << error;
        EXPECT_EQ(r->euler_characteristic, 2);
        EXPECT_EQ(simple->origin, full.origin);
        EXPECT_EQ(simple->normals.size(), simple->vertices.size());
    }
}

TEST(Simplify, TriangleBudgetIsMet)
{
    const Mesh full = lens_mesh(70);
    SimplifyOptions options;
    options.target_triangles = 1500;
    SimplifyStats stats;
    const Result<Mesh> simple = simplify_mesh(full, options, &stats);
    ASSERT_TRUE(simple.ok());
    EXPECT_LE(simple->triangles.size(), 1500u);
    EXPECT_GT(simple->triangles.size(), 1000u);
    EXPECT_TRUE(is_outward(*simple));
    EXPECT_EQ(stats.triangles_before, full.triangles.size());
    EXPECT_EQ(stats.triangles_after, simple->triangles.size());
    EXPECT_GT(stats.measured_error, 0);

    options.target_triangles = 0;
    EXPECT_EQ(simplify_mesh(full, options).status().code(), Errc::invalid_argument);
}

// meshoptimizer 0.18 leaves non-manifold edges on this gyroid at some budgets (on x86-64: 10 of
// 18 budgets from 90 % down to 50 triangles; on arm64 its collapses differ). Whatever it does,
// simplify_mesh returns a closed mesh of the input's topology, even short of the budget. That
// the retries work is tested with a simplifier that misbehaves on demand (simplify_retry_test.cpp).
TEST(Simplify, NeverReturnsABrokenClosedMesh)
{
    const testing::GyroidField gyroid(Vec3(0, 0, 0), Vec3(20, 20, 20), 0.5);
    MarchingCubesOptions mc;
    mc.cell_size = gyroid.bounds().diagonal().norm() / 40;
    const Mesh full = marching_cubes(gyroid, mc).value();
    const int64_t euler = check_mesh(full)->euler_characteristic;
    for (size_t budget : {4500u, 2000u, 500u}) {
        SimplifyOptions options;
        options.target_triangles = budget;
        SimplifyStats stats;
        const Result<Mesh> simple = simplify_mesh(full, options, &stats);
        ASSERT_TRUE(simple.ok());
        const Result<MeshReport> r = check_mesh(*simple);
        ASSERT_TRUE(r.ok());
        EXPECT_TRUE(r->outward()) << "budget " << budget << ", " << stats.attempts << " runs";
        EXPECT_EQ(r->euler_characteristic, euler) << "budget " << budget;
        EXPECT_LT(simple->triangles.size(), full.triangles.size()) << "budget " << budget;
        EXPECT_TRUE(stats.topology_kept) << "budget " << budget;
    }
}

TEST(Remesh, WeldsSimplifiesAndSmoothsASoup)
{
    const Mesh full = lens_mesh(70);
    RemeshOptions options;
    options.simplify.max_error = 0.2;
    SimplifyStats stats;
    const Result<Mesh> out = remesh(soup_of(full), options, &stats);
    ASSERT_TRUE(out.ok()) << out.status().to_string();
    EXPECT_TRUE(is_outward(*out));
    EXPECT_LT(out->triangles.size(), full.triangles.size());
    EXPECT_EQ(out->normals.size(), out->vertices.size());
    const Result<SurfaceDistance> d = hausdorff_distance(full, *out, DistanceOptions{2, 2.0});
    ASSERT_TRUE(d.ok());
    EXPECT_LE(d->max, 0.2);
}

}  // namespace
}  // namespace contour
