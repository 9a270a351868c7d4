#include "contour/mesh/marching_cubes.hpp"

#include "contour/mesh/mesh_checks.hpp"
#include "contour/model/rbf_model.hpp"
#include "../core/test_support.hpp"
#include "analytic_fields.hpp"
#include "mesh_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace contour {
namespace {

using testing::meshes_identical;

double diagonal(const ScalarField& field) { return field.bounds().diagonal().norm(); }

Mesh extract(const ScalarField& field, double cell, IsosurfaceSampling sampling, MarchingCubesStats* stats = nullptr,
             double lipschitz = 0)
{
    MarchingCubesOptions options;
    options.cell_size = cell;
    options.sampling = sampling;
    options.lipschitz = lipschitz;
    Result<Mesh> mesh = marching_cubes(field, options, stats);
    EXPECT_TRUE(mesh.ok()) << mesh.status().to_string();
    return mesh.ok() ? std::move(mesh).value() : Mesh{};
}

MeshReport report_of(const Mesh& mesh)
{
    Result<MeshReport> report = check_mesh(mesh);
    EXPECT_TRUE(report.ok()) << report.status().to_string();
    return report.ok() ? *report : MeshReport{};
}

void expect_closed_outward(const Mesh& mesh, int64_t euler, int64_t components)
{
    const MeshReport r = report_of(mesh);
    EXPECT_TRUE(r.watertight()) << r.boundary_edges << " boundary, " << r.non_manifold_edges << " non-manifold edges";
    EXPECT_TRUE(r.manifold()) << r.non_manifold_vertices << " non-manifold vertices, " << r.misoriented_edges
                              << " misoriented edges, " << r.degenerate_triangles << " degenerate";
    EXPECT_TRUE(r.outward()) << "volume " << r.signed_volume;
    EXPECT_EQ(r.euler_characteristic, euler);
    EXPECT_EQ(r.components, components);
}

TEST(MarchingCubes, SphereIsClosedOutwardAndOnTheSurface)
{
    const testing::SphereField sphere(Vec3(1, 2, 3), 10);
    const double cell = diagonal(sphere) / 100;
    MarchingCubesStats stats;
    const Mesh mesh = extract(sphere, cell, IsosurfaceSampling::narrow_band, &stats);
    expect_closed_outward(mesh, 2, 1);
    double worst = 0;
    for (size_t v = 0; v < mesh.vertices.size(); ++v) worst = std::max(worst, std::abs(sphere.value(mesh.absolute(v))));
    // Linear interpolation of a distance along an edge: error of order cell^2 / radius.
    EXPECT_LT(worst, 0.02 * cell);
    const double volume = report_of(mesh).signed_volume;
    EXPECT_NEAR(volume, 4.0 / 3 * M_PI * 1000, 0.01 * 4.0 / 3 * M_PI * 1000);
    ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 radial = (mesh.absolute(v) - Vec3(1, 2, 3)).normalized();
        EXPECT_GT(mesh.normals[v].cast<double>().dot(radial), 0.95);
    }
    EXPECT_EQ(stats.followed_cells, 0);
}

TEST(MarchingCubes, OneVertexPerCrossedEdge)
{
    const testing::SphereField sphere(Vec3::Zero(), 7.3);
    const Mesh mesh = extract(sphere, 0.61, IsosurfaceSampling::narrow_band);
    std::set<std::array<double, 3>> distinct;
    for (const Vec3& v : mesh.vertices) distinct.insert({v.x(), v.y(), v.z()});
    EXPECT_EQ(distinct.size(), mesh.vertices.size());
    // Euler's formula for a closed triangulated sphere: V = T / 2 + 2, so no vertex is unshared.
    EXPECT_EQ(static_cast<int64_t>(mesh.vertices.size()), static_cast<int64_t>(mesh.triangles.size()) / 2 + 2);
}

TEST(MarchingCubes, TorusHasGenusOneAndTwoSpheresTwoComponents)
{
    const testing::TorusField torus(Vec3(0, 0, 0), 12, 4);
    expect_closed_outward(extract(torus, diagonal(torus) / 100, IsosurfaceSampling::narrow_band), 0, 1);
    const testing::TwoSpheresField two(Vec3(-10, 0, 0), 6, Vec3(10, 3, 0), 5);
    expect_closed_outward(extract(two, diagonal(two) / 100, IsosurfaceSampling::narrow_band), 4, 2);
}

struct IdentityCase {
    const char* name;
    const ScalarField* field;
    double cells_per_diagonal;
    double lipschitz;  // 0: estimated
};

// The narrow band finds exactly the cells a full grid finds, and polygonizes them alike.
TEST(MarchingCubes, NarrowBandEqualsFullGrid)
{
    const testing::SphereField sphere(Vec3(0.3, -0.2, 0.1), 10);
    const testing::EllipsoidField ellipsoid(Vec3(5, 5, 5), Vec3(30, 12, 5));
    const testing::TorusField torus(Vec3(1, 1, 1), 12, 3);
    const testing::TwoSpheresField two(Vec3(-10, 0, 0), 6, Vec3(10, 3, 0), 5);
    const testing::SphereField far_away(testing::mine_centre, 25);
    const testing::GyroidField gyroid(Vec3(0, 0, 0), Vec3(20, 20, 20), 0.5);
    const IdentityCase cases[] = {
        {"sphere", &sphere, 100, 0},       {"sphere L=1", &sphere, 150, 1}, {"ellipsoid", &ellipsoid, 120, 0},
        {"torus", &torus, 120, 1},         {"two spheres", &two, 100, 0},   {"mine grid", &far_away, 100, 0},
        {"gyroid", &gyroid, 40, gyroid.lipschitz()},
    };
    for (const IdentityCase& c : cases) {
        const double cell = diagonal(*c.field) / c.cells_per_diagonal;
        MarchingCubesStats band_stats, full_stats;
        const Mesh band = extract(*c.field, cell, IsosurfaceSampling::narrow_band, &band_stats, c.lipschitz);
        const Mesh full = extract(*c.field, cell, IsosurfaceSampling::full_grid, &full_stats);
        EXPECT_TRUE(meshes_identical(band, full)) << c.name;
        EXPECT_FALSE(band.empty()) << c.name;
        EXPECT_EQ(band_stats.crossing_cells, full_stats.crossing_cells) << c.name;
        EXPECT_LE(band_stats.field_evaluations, full_stats.field_evaluations) << c.name;  // the gyroid fills the box
    }
}

// The field the pipeline really meshes: the RBF model of a lens's mine-like sections (two
// levels, cross-cuts every 15 m, exact normals). Its Lipschitz bound is only estimated, and
// its batched values() must give every point the same value whatever batch it is in.
TEST(MarchingCubes, RbfModelNarrowBandEqualsFullGrid)
{
    const Vec3 semi(75, 25, 12);
    std::vector<OrientedPolyline> sections;
    const auto add_section = [&](int axis, double at) {
        const double s = 1 - (at / semi[axis]) * (at / semi[axis]);
        const int u = axis == 2 ? 0 : 1, v = axis == 2 ? 1 : 2;
        const double a = semi[u] * std::sqrt(s), b = semi[v] * std::sqrt(s);
        OrientedPolyline p;
        p.line.id = static_cast<int64_t>(sections.size()) + 1;
        p.line.closed = true;
        const int n = static_cast<int>(2 * M_PI * std::max(a, b));
        for (int k = 0; k < n; ++k) {
            Vec3 q = Vec3::Zero();
            q[axis] = at;
            q[u] = a * std::cos(2 * M_PI * k / n);
            q[v] = b * std::sin(2 * M_PI * k / n);
            p.line.points.push_back(testing::mine_centre + q);
            p.normals.push_back((q.array() / semi.array().square()).matrix().normalized());
        }
        sections.push_back(std::move(p));
    };
    add_section(2, -6);
    add_section(2, 6);
    for (int cut = -4; cut <= 4; ++cut) add_section(0, 15.0 * cut);
    Result<RbfModel> model = RbfModel::build(sections);
    ASSERT_TRUE(model.ok()) << model.status().to_string();

    const double cell = diagonal(*model) / 60;
    MarchingCubesStats band_stats, full_stats;
    const Mesh band = extract(*model, cell, IsosurfaceSampling::narrow_band, &band_stats);
    const Mesh full = extract(*model, cell, IsosurfaceSampling::full_grid, &full_stats);
    EXPECT_TRUE(meshes_identical(band, full));
    expect_closed_outward(band, 2, 1);
    EXPECT_LT(band_stats.field_evaluations * 2, full_stats.field_evaluations);
}

TEST(MarchingCubes, NarrowBandEvaluatesAFractionOfTheGrid)
{
    const testing::EllipsoidField lens(testing::mine_centre, Vec3(75, 25, 12));
    MarchingCubesStats band, full;
    const double cell = diagonal(lens) / 150;
    const Mesh a = extract(lens, cell, IsosurfaceSampling::narrow_band, &band);
    const Mesh b = extract(lens, cell, IsosurfaceSampling::full_grid, &full);
    EXPECT_TRUE(meshes_identical(a, b));
    EXPECT_LT(band.field_evaluations * 3, full.field_evaluations)
        << band.field_evaluations << " vs " << full.field_evaluations;
}

// A plate thinner than the coarse levels' spacing: no coarse node sees a sign change, the
// Lipschitz bound still sends the octree down to it.
TEST(MarchingCubes, ThinBodyBetweenCoarseNodesIsFound)
{
    const testing::EllipsoidField plate(Vec3(0, 0, 0), Vec3(15, 15, 0.8));
    const double cell = 0.4;
    MarchingCubesStats stats;
    const Mesh band = extract(plate, cell, IsosurfaceSampling::narrow_band, &stats, 1);
    const Mesh full = extract(plate, cell, IsosurfaceSampling::full_grid);
    ASSERT_FALSE(full.empty());
    EXPECT_TRUE(meshes_identical(band, full));
    expect_closed_outward(band, 2, 1);
}

// With a bound far too small the octree misses cells; following the surface across faces
// still closes every component it found, identical to the full grid there.
TEST(MarchingCubes, SurfaceWalkClosesWhatAnUnderestimatedBoundMisses)
{
    class Steep : public ScalarField {
    public:
        double value(const Vec3& p) const override { return 20 * (p.norm() - 10); }
        Eigen::AlignedBox3d bounds() const override { return {Vec3::Constant(-12), Vec3::Constant(12)}; }
    } steep;
    MarchingCubesStats stats;
    const Mesh band = extract(steep, 0.3, IsosurfaceSampling::narrow_band, &stats, 1);
    const Mesh full = extract(steep, 0.3, IsosurfaceSampling::full_grid);
    EXPECT_GT(stats.followed_cells, 0);
    EXPECT_TRUE(meshes_identical(band, full));
}

TEST(MarchingCubes, AmbiguousFacesStayWatertightAndManifold)
{
    const testing::GyroidField gyroid(Vec3(0, 0, 0), Vec3(20, 20, 20), 1.3);
    const Mesh mesh = extract(gyroid, 0.9, IsosurfaceSampling::full_grid);
    const MeshReport r = report_of(mesh);
    EXPECT_TRUE(r.watertight());
    EXPECT_TRUE(r.manifold());
    EXPECT_GT(r.signed_volume, 0);

    // Independent random node values: ambiguous faces and cells everywhere.
    const testing::NoiseField noise({Vec3::Zero(), Vec3::Constant(9)});
    const Mesh noisy = extract(noise, 1.0, IsosurfaceSampling::full_grid);
    const MeshReport n = report_of(noisy);
    EXPECT_TRUE(n.watertight());
    EXPECT_TRUE(n.manifold()) << n.non_manifold_vertices << " non-manifold vertices, " << n.misoriented_edges
                              << " misoriented edges";
    EXPECT_GT(n.signed_volume, 0);
    EXPECT_GT(n.components, 3);
    // A bound large enough to refine everywhere: the narrow band matches even noise.
    EXPECT_TRUE(meshes_identical(extract(noise, 1.0, IsosurfaceSampling::narrow_band, nullptr, 1e9), noisy));
}

// A body larger than the region is capped at the region's faces and stays closed.
TEST(MarchingCubes, BodyLeavingTheRegionIsCapped)
{
    const testing::SphereField sphere(Vec3::Zero(), 10);
    MarchingCubesOptions options;
    options.cell_size = 0.5;
    options.region = Eigen::AlignedBox3d(Vec3(-6, -6, -6), Vec3(6, 6, 6));
    Result<Mesh> mesh = marching_cubes(sphere, options);
    ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
    const MeshReport r = report_of(*mesh);
    EXPECT_TRUE(r.outward());
    EXPECT_NEAR(r.signed_volume, 12.0 * 12 * 12, 0.03 * 12 * 12 * 12);  // the whole cube is inside
}

TEST(MarchingCubes, MineGridCoordinatesKeepTheirPrecision)
{
    const testing::SphereField sphere(testing::mine_centre + Vec3(0.123, 0.456, 0.789), 20);
    const double cell = 0.5;
    const Mesh mesh = extract(sphere, cell, IsosurfaceSampling::narrow_band);
    EXPECT_EQ(mesh.origin, (testing::mine_centre + Vec3(0.123, 0.456, 0.789)).array().round().matrix());
    double worst = 0;
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        EXPECT_LT(mesh.vertices[v].norm(), 25);  // small numbers relative to the origin
        worst = std::max(worst, std::abs(sphere.value(mesh.absolute(v))));
    }
    EXPECT_LT(worst, 0.02 * cell);
    expect_closed_outward(mesh, 2, 1);
}

TEST(MarchingCubes, EvaluatesTheFieldInBatches)
{
    const testing::SphereField sphere(Vec3::Zero(), 10);
    const testing::CountingField counting(sphere);
    MarchingCubesOptions options;
    options.cell_size = 0.25;
    options.batch_size = 1000;
    MarchingCubesStats stats;
    ASSERT_TRUE(marching_cubes(counting, options, &stats).ok());
    EXPECT_EQ(counting.single_calls, 0);
    EXPECT_EQ(counting.points_seen, stats.field_evaluations);
    EXPECT_EQ(counting.batch_calls, stats.value_batches);
    EXPECT_LE(counting.largest_batch, 1000u);
    EXPECT_GT(stats.field_evaluations / stats.value_batches, 200);
}

TEST(MarchingCubes, ProgressRisesToOneAndCancelStops)
{
    const testing::SphereField sphere(Vec3::Zero(), 10);
    for (IsosurfaceSampling sampling : {IsosurfaceSampling::narrow_band, IsosurfaceSampling::full_grid}) {
        std::vector<double> seen;
        MarchingCubesOptions options;
        options.cell_size = 0.3;
        options.batch_size = 512;
        options.sampling = sampling;
        options.progress = [&seen](double f) {
            seen.push_back(f);
            return true;
        };
        ASSERT_TRUE(marching_cubes(sphere, options).ok());
        ASSERT_GT(seen.size(), 3u);
        for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
        EXPECT_GE(seen.front(), 0.0);
        EXPECT_DOUBLE_EQ(seen.back(), 1.0);

        int calls = 0;
        options.progress = [&calls](double) { return ++calls < 3; };
        const Result<Mesh> cancelled = marching_cubes(sphere, options);
        EXPECT_EQ(cancelled.status().code(), Errc::cancelled);
        EXPECT_EQ(calls, 3);
    }
}

TEST(MarchingCubes, RefusesBadOptionsAndNonFiniteFields)
{
    const testing::SphereField sphere(Vec3::Zero(), 10);
    MarchingCubesOptions options;
    for (double cell : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        options.cell_size = cell;
        EXPECT_EQ(marching_cubes(sphere, options).status().code(), Errc::invalid_argument) << cell;
    }
    options.cell_size = 1e-4;  // 240000 cells along each axis
    EXPECT_EQ(marching_cubes(sphere, options).status().code(), Errc::invalid_argument);
    options.cell_size = 1;
    options.region = Eigen::AlignedBox3d();  // empty
    EXPECT_EQ(marching_cubes(sphere, options).status().code(), Errc::invalid_argument);
    options.region.reset();
    options.lipschitz_safety = 0.5;
    EXPECT_EQ(marching_cubes(sphere, options).status().code(), Errc::invalid_argument);
    options.lipschitz_safety = 2;
    options.batch_size = 0;
    EXPECT_EQ(marching_cubes(sphere, options).status().code(), Errc::invalid_argument);
    options.batch_size = 64;

    const testing::NanField nan_field;
    const Result<Mesh> nan_mesh = marching_cubes(nan_field, options);
    EXPECT_EQ(nan_mesh.status().code(), Errc::numerical);
    EXPECT_NE(nan_mesh.status().message().find("not finite"), std::string::npos);
}

TEST(MarchingCubes, SameInputSameMesh)
{
    const testing::TorusField torus(Vec3(3, 2, 1), 10, 3);
    EXPECT_TRUE(meshes_identical(extract(torus, 0.7, IsosurfaceSampling::narrow_band),
                                 extract(torus, 0.7, IsosurfaceSampling::narrow_band)));
}

}  // namespace
}  // namespace contour
