#include "contour/mesh/simplify.hpp"

#include "back_to_back_triangles.hpp"
#include "simplify_runs.hpp"
#include "triangle_grid.hpp"

#include "contour/polyline.hpp"

#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/mesh/vertex_normals.hpp"

#include "../parallel_jobs.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

namespace contour {
namespace {

// Runs before giving up and returning the input.
constexpr int max_attempts = 8;

// meshoptimizer's quadric error runs below the Hausdorff distance, 2 to 2.75 times on the
// pipeline's marching-cubes meshes, so the first run aims that much below the error allowed.
// Aiming at half (the low end) had most first runs refused: over the paper-size vein and the five
// pipeline bodies 2.4 takes 7 runs where 2 took 10 (docs/REMESHING.md).
constexpr double quadric_to_hausdorff = 2.4;

// How much lower the next run aims after a refused one. A run that strays beyond max_error
// (found: the distance measured, beyond it) aims lower by its overshoot; one that breaks
// the topology breaks it at a spot or two, and a slightly tighter run collapses differently
// there. At least 10 % lower, so that the runs always move, and at most half.
float next_error_factor(bool topology_kept, double max_error, double found)
{
    if (!topology_kept || !(found > 0)) return 0.9f;
    return static_cast<float>(std::clamp(0.95 * max_error / found, 0.5, 0.9));
}

// Keeps the vertices the simplified index buffer uses, in order of first use. meshopt_simplify
// never moves a vertex, so the doubles are the original ones.
Mesh compact(const Mesh& mesh, const std::vector<unsigned int>& indices)
{
    Mesh out;
    out.origin = mesh.origin;
    std::vector<uint32_t> remap(mesh.vertices.size(), std::numeric_limits<uint32_t>::max());
    for (size_t n = 0; n + 2 < indices.size(); n += 3) {
        std::array<uint32_t, 3> t{};
        for (size_t k = 0; k < 3; ++k) {
            uint32_t& r = remap[indices[n + k]];
            if (r == std::numeric_limits<uint32_t>::max()) {
                r = static_cast<uint32_t>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[indices[n + k]]);
            }
            t[k] = r;
        }
        out.triangles.push_back(t);
    }
    return out;
}

// The symmetric distance between the input and a simplification of it. The input is dense, so
// its vertices and edge midpoints sample it; the simplified triangles are large, so they are
// sampled as densely as the input's edges. The whole maximum, also when it is beyond the limit:
// a refused run's overshoot sets the next run's error, and the first distance found beyond the
// limit is only a lower bound of it (one run more on the paper-size vein). `original_grid`
// indexes the input's triangles, built once for every run. The two directions are independent
// and measured side by side.
Result<double> measured_distance(const detail::TriangleGrid& original_grid, const Mesh& simplified,
                                 double original_edge, unsigned threads)
{
    std::array<Result<double>, 2> directions{0.0, 0.0};
    detail::run_parallel_jobs(2, threads, [&](size_t direction) {
        directions[direction] =
            direction == 0 ? max_surface_distance(original_grid.mesh(), simplified, DistanceOptions{2, 0})
                           : detail::max_surface_distance_to(simplified, original_grid, DistanceOptions{2, original_edge});
        return true;
    });
    CT_ASSIGN_OR_RETURN(const double forward, std::move(directions[0]));
    CT_ASSIGN_OR_RETURN(const double backward, std::move(directions[1]));
    return std::max(forward, backward);
}

double mean_edge_length(const Mesh& mesh)
{
    double sum = 0;
    for (const auto& t : mesh.triangles)
        for (size_t k = 0; k < 3; ++k) sum += (mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]).norm();
    return sum / static_cast<double>(3 * mesh.triangles.size());
}

}  // namespace

namespace detail {

IndexSimplifier meshoptimizer_simplifier()
{
    return [](unsigned int* destination, const unsigned int* indices, size_t index_count, const float* positions,
              size_t vertex_count, size_t target_index_count, float target_error, unsigned int options,
              float* result_error) {
        return meshopt_simplify(destination, indices, index_count, positions, vertex_count, 3 * sizeof(float),
                                target_index_count, target_error, options, result_error);
    };
}

Result<Mesh> simplify_mesh_with(const Mesh& mesh, const SimplifyOptions& options, SimplifyStats* stats,
                                const IndexSimplifier& simplifier)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    if (!std::isfinite(options.max_error) || options.max_error < 0)
        return Status::error(Errc::invalid_argument, "simplify: max_error must be a non-negative number");
    if (options.max_error == 0 && options.target_triangles == 0)
        return Status::error(Errc::invalid_argument, "simplify: give a max_error, a target_triangles, or both");

    SimplifyStats local;
    local.triangles_before = mesh.triangles.size();
    const auto finish = [&](Mesh out) -> Result<Mesh> {
        if (!mesh.normals.empty()) CT_RETURN_IF_ERROR(compute_vertex_normals(out));
        local.triangles_after = out.triangles.size();
        if (stats != nullptr) *stats = local;
        return out;
    };
    if (mesh.triangles.empty()) return finish(mesh);

    CT_ASSIGN_OR_RETURN(const MeshReport before, check_mesh(mesh));
    const bool closed_manifold = before.watertight() && before.manifold();

    // Float positions relative to the centroid: meshoptimizer works in float, and the offsets
    // from the origin may still be large.
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& v : mesh.vertices) centroid += v;
    centroid /= static_cast<double>(mesh.vertices.size());
    std::vector<float> positions;
    positions.reserve(mesh.vertices.size() * 3);
    for (const Vec3& v : mesh.vertices)
        for (int a = 0; a < 3; ++a) positions.push_back(static_cast<float>(v[a] - centroid[a]));
    std::vector<unsigned int> indices;
    indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());

    const float scale = meshopt_simplifyScale(positions.data(), mesh.vertices.size(), 3 * sizeof(float));
    const size_t target_indices = options.target_triangles * 3;
    float relative_error =
        options.max_error > 0 ? static_cast<float>(options.max_error / quadric_to_hausdorff / scale) : FLT_MAX;
    const double edge = std::max(mean_edge_length(mesh), 1e-9);
    const unsigned int flags = options.lock_border ? static_cast<unsigned int>(meshopt_SimplifyLockBorder) : 0u;

    // Every run is checked, not only trusted: meshoptimizer's collapses differ between platforms
    // (its float arithmetic is compiled with fused multiply-add on arm64); what is returned must not.
    const detail::TriangleGrid original_grid(mesh);
    std::vector<unsigned int> simplified(indices.size());
    std::vector<unsigned int> run;
    for (int attempt = 1; attempt <= max_attempts; ++attempt) {
        local.attempts = attempt;
        float achieved = 0;
        const size_t count = simplifier(simplified.data(), indices.data(), indices.size(), positions.data(),
                                        mesh.vertices.size(), target_indices, relative_error, flags, &achieved);
        run.assign(simplified.begin(), simplified.begin() + static_cast<std::ptrdiff_t>(count));
        // Only on a closed input, where a back-to-back pair cannot belong to the surface (an open
        // one may be a two-sided sheet on purpose).
        local.fins_removed = closed_manifold ? detail::remove_back_to_back_triangles(run) : 0;
        Mesh out = compact(mesh, run);
        local.estimated_error = static_cast<double>(achieved) * scale;

        bool acceptable = true;
        if (closed_manifold) {
            CT_ASSIGN_OR_RETURN(const MeshReport after, check_mesh(out));
            acceptable =
                after.watertight() && after.manifold() && after.euler_characteristic == before.euler_characteristic;
            local.topology_kept = acceptable;
        }
        local.measured_error = 0;
        if (acceptable) {
            CT_ASSIGN_OR_RETURN(local.measured_error,
                                measured_distance(original_grid, out, edge, options.threads));
            acceptable = options.max_error == 0 || local.measured_error <= options.max_error;
        }
        if (acceptable) return finish(std::move(out));
        relative_error = std::min(relative_error, achieved) *
                         next_error_factor(local.topology_kept, options.max_error, local.measured_error);
    }
    // Nothing acceptable: the input itself is within any error of itself.
    local.estimated_error = 0;
    local.measured_error = 0;
    local.fins_removed = 0;
    local.topology_kept = true;
    return finish(mesh);
}

}  // namespace detail

Result<Mesh> simplify_mesh(const Mesh& mesh, const SimplifyOptions& options, SimplifyStats* stats)
{
    return detail::simplify_mesh_with(mesh, options, stats, detail::meshoptimizer_simplifier());
}

}  // namespace contour
