#include "contour/mesh/marching_cubes.hpp"

#include "contour/mesh/vertex_normals.hpp"
#include "full_grid_sampler.hpp"
#include "isosurface_builder.hpp"
#include "narrow_band_sampler.hpp"
#include "node_evaluator.hpp"

#include <cmath>
#include <string>

namespace contour {
namespace {

// Node values the narrow band may hold, and nodes the full grid may visit: beyond these the
// cell size is too small for the region (memory, or hours of evaluation).
constexpr int64_t max_stored_nodes = int64_t{1} << 25;
constexpr size_t max_stored_bytes = size_t{1} << 30;
constexpr double max_full_grid_nodes = 4.0e9;

Status invalid(const std::string& message) { return Status::error(Errc::invalid_argument, message); }

Result<detail::IsosurfaceGrid> make_grid(const Eigen::AlignedBox3d& region, double cell_size)
{
    if (!region.min().allFinite() || !region.max().allFinite() || region.isEmpty())
        return invalid("marching cubes: the region is empty or not finite");
    detail::IsosurfaceGrid grid;
    grid.region = region;
    grid.cell_size = cell_size;
    const Vec3 centre = region.center();
    for (int a = 0; a < 3; ++a) {
        const double across = std::ceil(region.sizes()[a] / cell_size);
        // Cells inside the region, plus one ring of nodes outside it on each side.
        if (!(across + 1 <= static_cast<double>(max_cells_per_axis)))
            return invalid("marching cubes: more than " + std::to_string(max_cells_per_axis) +
                           " cells along an axis: use a larger cell size");
        const int64_t inside = std::max<int64_t>(1, static_cast<int64_t>(across));
        grid.cells[static_cast<size_t>(a)] = inside + 1;
        // Centred, so that nodes 0 and inside + 1 lie at least half a cell outside the region.
        grid.first_node[a] = centre[a] - static_cast<double>(inside + 1) / 2 * cell_size;
    }
    return grid;
}

}  // namespace

Result<Mesh> marching_cubes(const ScalarField& field, const MarchingCubesOptions& options, MarchingCubesStats* stats)
{
    if (!std::isfinite(options.cell_size) || options.cell_size <= 0)
        return invalid("marching cubes: cell size must be a positive number");
    if (!std::isfinite(options.lipschitz) || options.lipschitz < 0)
        return invalid("marching cubes: lipschitz must be 0 (estimate) or a positive bound");
    if (!std::isfinite(options.lipschitz_safety) || options.lipschitz_safety < 1)
        return invalid("marching cubes: lipschitz_safety must be at least 1");
    if (options.batch_size == 0) return invalid("marching cubes: batch size must be at least 1");
    if (options.sampling != IsosurfaceSampling::narrow_band && options.sampling != IsosurfaceSampling::full_grid)
        return invalid("marching cubes: unknown sampling");

    CT_ASSIGN_OR_RETURN(const detail::IsosurfaceGrid grid, make_grid(options.region.value_or(field.bounds()), options.cell_size));
    // Whole metres near the middle: small relative coordinates, and an origin a person can read.
    const Vec3 origin = grid.region.center().array().round();
    detail::IsosurfaceBuilder builder(grid, origin);
    detail::ProgressReporter progress(options.progress);
    detail::NodeEvaluator evaluator(field, grid, options.batch_size, progress);

    MarchingCubesStats local;
    local.cells = grid.cells;
    if (options.sampling == IsosurfaceSampling::full_grid) {
        const double nodes = static_cast<double>(grid.cells[0] + 1) * static_cast<double>(grid.cells[1] + 1) *
                             static_cast<double>(grid.cells[2] + 1);
        if (nodes > max_full_grid_nodes) return invalid("marching cubes: a full grid of this many nodes is refused");
        CT_RETURN_IF_ERROR(detail::sample_full_grid(grid, evaluator, progress, builder));
        local.crossing_cells = builder.cell_count();
    } else {
        detail::NarrowBandSettings settings;
        settings.lipschitz = options.lipschitz;
        settings.lipschitz_safety = options.lipschitz_safety;
        settings.max_nodes = max_stored_nodes;
        settings.max_bytes = max_stored_bytes;
        CT_ASSIGN_OR_RETURN(const detail::NarrowBandResult band,
                            detail::sample_narrow_band(grid, settings, evaluator, progress, builder));
        local.crossing_cells = band.crossing_cells;
        local.followed_cells = band.followed_cells;
        local.lipschitz = band.lipschitz;
    }
    local.centre_vertices = builder.centre_vertex_count();
    local.field_evaluations = evaluator.evaluations();
    local.value_batches = evaluator.batches();

    CT_ASSIGN_OR_RETURN(Mesh mesh, builder.finish());
    if (options.vertex_normals) CT_RETURN_IF_ERROR(compute_vertex_normals(mesh));
    if (stats != nullptr) *stats = local;
    return mesh;
}

}  // namespace contour
