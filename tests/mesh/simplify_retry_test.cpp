// simplify_mesh's own guarantee, whatever the simplifier under it does: a run that opens a
// closed mesh, changes its topology or strays beyond the error is redone tighter, and when no
// run is acceptable the input comes back. The simplifier here is meshoptimizer made to
// misbehave on demand, so these tests do not depend on how meshoptimizer collapses edges on the
// platform at hand (it collapses differently on arm64).
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/mesh/simplify.hpp"

#include "mesh/simplify_runs.hpp"

#include "../core/test_support.hpp"
#include "analytic_fields.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace contour {
namespace {

Mesh sphere_mesh()
{
    const testing::SphereField sphere(testing::mine_centre, 10);
    MarchingCubesOptions options;
    options.cell_size = 1.0;
    return marching_cubes(sphere, options).value();
}

// meshoptimizer, then `spoil` applied to the indices of the runs it names (1-based); every
// target error asked for, and the error each run reports, is kept.
struct SpoiledSimplifier {
    enum class Spoil { open_the_mesh, keep_negative_x_only, aim_far_too_coarse, aim_too_coarse, add_a_fin };
    Spoil spoil;
    std::vector<int> spoiled_runs;  // empty: every run
    std::vector<float> target_errors;
    std::vector<float> result_errors;
    std::vector<std::vector<unsigned int>> runs;  // each run's indices, as returned

    detail::IndexSimplifier simplifier()
    {
        return [this](unsigned int* destination, const unsigned int* indices, size_t index_count,
                      const float* positions, size_t vertex_count, size_t target_index_count, float target_error,
                      unsigned int options, float* result_error) {
            target_errors.push_back(target_error);
            const int run = static_cast<int>(target_errors.size());
            const bool spoiled =
                spoiled_runs.empty() || std::find(spoiled_runs.begin(), spoiled_runs.end(), run) != spoiled_runs.end();
            const detail::IndexSimplifier real = detail::meshoptimizer_simplifier();
            const float coarser = !spoiled                            ? 1.0f
                                  : spoil == Spoil::aim_far_too_coarse ? 100.0f
                                  : spoil == Spoil::aim_too_coarse     ? 2.0f
                                                                       : 1.0f;
            size_t count = real(destination, indices, index_count, positions, vertex_count, target_index_count,
                                coarser * target_error, options, result_error);
            result_errors.push_back(*result_error);
            runs.emplace_back(destination, destination + count);
            if (!spoiled || spoil == Spoil::aim_far_too_coarse || spoil == Spoil::aim_too_coarse) return count;
            if (spoil == Spoil::open_the_mesh) return count - 3;  // one triangle less: a hole
            if (spoil == Spoil::add_a_fin) {
                // What meshoptimizer 0.18 leaves on some runs: on the edge of the first triangle,
                // a fin out to a vertex no other triangle of the run uses, once each way round.
                const std::vector<unsigned int> kept_run(destination, destination + count);
                unsigned int free_vertex = 0;
                while (std::find(kept_run.begin(), kept_run.end(), free_vertex) != kept_run.end()) ++free_vertex;
                const unsigned int a = destination[0], b = destination[1];
                for (unsigned int v : {a, b, free_vertex, b, a, free_vertex}) destination[count++] = v;
                return count;
            }
            // Keep the triangles on the negative-x side of the centroid: one of two components.
            size_t kept = 0;
            for (size_t n = 0; n < count; n += 3) {
                if (positions[3 * destination[n]] >= 0) continue;
                for (size_t k = 0; k < 3; ++k) destination[kept + k] = destination[n + k];
                kept += 3;
            }
            return kept;
        };
    }
};

TEST(SimplifyRuns, ARunThatOpensTheMeshIsRedoneTighter)
{
    const Mesh full = sphere_mesh();
    SimplifyOptions options;
    options.max_error = 0.2;
    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::open_the_mesh, {1}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    // Run 1 was refused; later runs are meshoptimizer's own, and checked as well.
    EXPECT_GE(stats.attempts, 2);
    ASSERT_GE(spoiled.target_errors.size(), 2u);
    // A broken topology aims 10 % below the error aimed at (or what the run achieved, if less):
    // it is broken at a spot, and a slightly tighter run collapses differently there.
    EXPECT_FLOAT_EQ(spoiled.target_errors[1], 0.9f * std::min(spoiled.target_errors[0], spoiled.result_errors[0]));
    EXPECT_TRUE(stats.topology_kept);
    EXPECT_TRUE(is_outward(*simple));
    EXPECT_EQ(*euler_characteristic(*simple), 2);
    EXPECT_LT(simple->triangles.size(), full.triangles.size());
    EXPECT_LE(stats.measured_error, options.max_error);
}

TEST(SimplifyRuns, ARunThatDropsAComponentIsRedone)
{
    // Two spheres, and only a budget: the run that keeps one sphere is closed and manifold, and
    // within no error limit, but it is not the input's topology.
    const testing::TwoSpheresField field(testing::mine_centre - Vec3(15, 0, 0), 8,
                                         testing::mine_centre + Vec3(15, 0, 0), 8);
    MarchingCubesOptions mc;
    mc.cell_size = 1.0;
    const Mesh full = marching_cubes(field, mc).value();
    ASSERT_EQ(*euler_characteristic(full), 4);
    SimplifyOptions options;
    options.target_triangles = full.triangles.size() / 4;
    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::keep_negative_x_only, {1}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    EXPECT_GE(stats.attempts, 2);
    const Result<MeshReport> report = check_mesh(*simple);
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->outward());
    EXPECT_EQ(report->components, 2);
    EXPECT_EQ(report->euler_characteristic, 4);
    // Redone 10 % tighter than the refused run, so short of the budget but simpler.
    EXPECT_LT(simple->triangles.size(), full.triangles.size());
}

TEST(SimplifyRuns, ARunBeyondTheErrorIsRedoneTighter)
{
    const Mesh full = sphere_mesh();
    SimplifyOptions options;
    options.max_error = 0.1;
    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::aim_far_too_coarse, {1}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    EXPECT_GE(stats.attempts, 2);
    // Lower by the overshoot: at least 10 % and at most half below what run 1 aimed at or
    // achieved, whichever is less.
    const float reached = std::min(spoiled.target_errors[0], spoiled.result_errors[0]);
    EXPECT_LE(spoiled.target_errors[1], 0.9f * reached);
    EXPECT_GE(spoiled.target_errors[1], 0.5f * reached);
    EXPECT_LE(stats.measured_error, options.max_error);
    // Measured here independently, with samples every 0.5 m on the simplified triangles.
    const Result<SurfaceDistance> d = hausdorff_distance(full, *simple, DistanceOptions{2, 0.5});
    ASSERT_TRUE(d.ok());
    EXPECT_LE(d->max, options.max_error);
    EXPECT_TRUE(is_outward(*simple));
    EXPECT_LT(simple->triangles.size(), full.triangles.size());
}

// The overshoot that sets the next run is the refused run's whole distance, not the first sample
// found beyond the limit (a lower bound of it, which lowered the paper-size vein's runs too little).
TEST(SimplifyRuns, ARefusedRunIsRedoneLowerByItsWholeOvershoot)
{
    const Mesh full = sphere_mesh();
    SimplifyOptions options;
    options.max_error = 0.1;
    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::aim_too_coarse, {1}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    ASSERT_GE(stats.attempts, 2);
    // Run 1 measured as simplify_mesh measures it: the input's vertices and edge midpoints against
    // the run, the run sampled at the input's mean edge length against the input.
    Mesh first;
    first.origin = full.origin;
    first.vertices = full.vertices;
    const std::vector<unsigned int>& run = spoiled.runs[0];
    for (size_t n = 0; n + 2 < run.size(); n += 3) first.triangles.push_back({run[n], run[n + 1], run[n + 2]});
    double edge_sum = 0;
    for (const auto& t : full.triangles)
        for (size_t k = 0; k < 3; ++k) edge_sum += (full.vertices[t[(k + 1) % 3]] - full.vertices[t[k]]).norm();
    const double edge = edge_sum / static_cast<double>(3 * full.triangles.size());
    const double overshoot = std::max(*max_surface_distance(full, first, DistanceOptions{2, 0}),
                                      *max_surface_distance(first, full, DistanceOptions{2, edge}));
    const double factor = 0.95 * options.max_error / overshoot;
    // Within the clamp, where the whole distance and a lower bound of it give different runs.
    ASSERT_GT(factor, 0.5);
    ASSERT_LT(factor, 0.9);
    const float reached = std::min(spoiled.target_errors[0], spoiled.result_errors[0]);
    EXPECT_FLOAT_EQ(spoiled.target_errors[1], reached * static_cast<float>(factor));
    EXPECT_LE(stats.measured_error, options.max_error);
}

// The refused runs of the pipeline's meshes were of this shape (docs/MODEL.md, remeshing):
// meshoptimizer's run plus a fin. Without the fin it is the run meshoptimizer returns alone,
// closed and within the error, so it is taken at once, not redone tighter.
TEST(SimplifyRuns, ARunWithAFinIsTakenWithoutTheFin)
{
    const Mesh full = sphere_mesh();
    SimplifyOptions options;
    options.max_error = 0.3;
    SimplifyStats plain_stats;
    const Result<Mesh> plain = simplify_mesh(full, options, &plain_stats);
    ASSERT_TRUE(plain.ok()) << plain.status().to_string();
    ASSERT_EQ(plain_stats.attempts, 1);
    EXPECT_EQ(plain_stats.fins_removed, 0u);

    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::add_a_fin, {1}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    EXPECT_EQ(stats.attempts, 1);
    EXPECT_EQ(stats.fins_removed, 1u);
    EXPECT_TRUE(stats.topology_kept);
    EXPECT_EQ(simple->vertices, plain->vertices);
    EXPECT_EQ(simple->triangles, plain->triangles);
    EXPECT_TRUE(is_outward(*simple));
    EXPECT_EQ(*euler_characteristic(*simple), 2);
}

TEST(SimplifyRuns, WhenNoRunKeepsTheMeshClosedTheInputComesBack)
{
    const Mesh full = sphere_mesh();
    SimplifyOptions options;
    options.target_triangles = full.triangles.size() / 2;
    SpoiledSimplifier spoiled{SpoiledSimplifier::Spoil::open_the_mesh, {}, {}, {}, {}};
    SimplifyStats stats;
    const Result<Mesh> simple = detail::simplify_mesh_with(full, options, &stats, spoiled.simplifier());
    ASSERT_TRUE(simple.ok()) << simple.status().to_string();
    EXPECT_EQ(stats.attempts, 8);
    EXPECT_EQ(spoiled.target_errors.size(), 8u);
    EXPECT_EQ(simple->vertices, full.vertices);
    EXPECT_EQ(simple->triangles, full.triangles);
    EXPECT_EQ(stats.triangles_after, stats.triangles_before);
    EXPECT_TRUE(stats.topology_kept);
    EXPECT_EQ(stats.measured_error, 0);
}

}  // namespace
}  // namespace contour
