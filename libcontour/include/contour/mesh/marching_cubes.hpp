// Marching cubes over a ScalarField, evaluating the field only near its zero set.
//
// The grid covers `region` (default: the field's bounds) with cubic cells of `cell_size`, plus
// one ring of nodes outside it. The surface extracted is that of {f < 0} clipped to the region
// (node value max(f, signed distance to the region)), so the mesh is closed even where the body
// leaves the region. Ambiguous faces are resolved with the asymptotic decider, which depends
// only on the face's four values, so neighbouring cells always agree: the result is watertight,
// edge- and vertex-manifold, oriented outward (counter-clockwise seen from f > 0), with one
// vertex per crossed grid edge; a cell whose polygon cannot be triangulated without a diagonal
// on an ambiguous face (rare: two or more ambiguous faces) gets one more vertex inside it.
// Output is deterministic: cells in grid order, vertices in key order, so two runs that find
// the same cells with the same values give identical meshes.
#pragma once

#include "contour/mesh.hpp"
#include "contour/model/scalar_field.hpp"
#include "contour/status.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>

namespace contour {

enum class IsosurfaceSampling : int32_t {
    // Coarse to fine: an octree over the grid refines only the cells whose corner values, with a
    // Lipschitz bound on f, allow the surface to pass; at the last level the bound proves most
    // node signs without evaluating them; then the surface is followed across cell faces until
    // it closes. With a true bound it finds exactly the full grid's cells (and mesh).
    narrow_band = 0,
    // Every node of the grid, slab by slab: the reference the narrow band is tested against.
    full_grid = 1,
};

struct MarchingCubesOptions {
    double cell_size = 0;                          // metres, > 0 (e.g. diagonal / 150)
    std::optional<Eigen::AlignedBox3d> region;     // absolute mine-grid box; default field.bounds()
    IsosurfaceSampling sampling = IsosurfaceSampling::narrow_band;

    // |f(p) - f(q)| <= lipschitz * |p - q|. 0: estimated from the octree's coarsest level
    // (largest difference quotient there) times lipschitz_safety. A signed distance has 1.
    double lipschitz = 0;
    double lipschitz_safety = 2.0;

    size_t batch_size = 4096;       // points per ScalarField::values() call
    bool vertex_normals = true;     // area-weighted smooth normals on the output

    // Called between batches with the fraction done in [0, 1]; returning false cancels
    // (Errc::cancelled). Empty: no reporting.
    std::function<bool(double fraction)> progress;
};

struct MarchingCubesStats {
    std::array<int64_t, 3> cells = {0, 0, 0};  // grid cells per axis, ring included
    int64_t field_evaluations = 0;             // points passed to the field
    int64_t value_batches = 0;                 // ScalarField::values() calls
    int64_t crossing_cells = 0;                // cells the surface passes through
    int64_t followed_cells = 0;                // crossing cells the octree missed and the surface walk found
    int64_t centre_vertices = 0;               // vertices inside a cell rather than on an edge
    double lipschitz = 0;                      // the bound used (narrow band)
};

// Errors: invalid_argument (cell size, region, more than max_cells_per_axis cells on an axis,
// a full grid of more than 4e9 nodes), out_of_memory (the narrow band would hold more than
// 2^25 node values or 1 GiB), numerical (the field returned NaN or infinity), cancelled.
Result<Mesh> marching_cubes(const ScalarField& field, const MarchingCubesOptions& options,
                            MarchingCubesStats* stats = nullptr);

inline constexpr int64_t max_cells_per_axis = 65536;

}  // namespace contour
