// Collects the polygons of crossing cells and turns them into one indexed mesh.
//
// Cells must be added in increasing key order, and every cell around a crossed edge must be
// added (the surface must be closed); vertices are numbered in increasing edge-key order, so
// the mesh depends only on which cells were added and their corner values.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"
#include "isosurface_grid.hpp"

#include <array>
#include <utility>
#include <vector>

namespace contour::detail {

class IsosurfaceBuilder {
public:
    IsosurfaceBuilder(const IsosurfaceGrid& grid, const Vec3& origin);

    // Adds the surface inside cell (i, j, k) given its corner values; cells without a sign
    // change add nothing.
    void add_cell(int64_t i, int64_t j, int64_t k, const std::array<double, 8>& corner_values);

    int64_t cell_count() const { return cells_; }
    int64_t centre_vertex_count() const { return centre_vertices_; }

    Result<Mesh> finish();

private:
    const IsosurfaceGrid& grid_;
    Vec3 origin_;
    Vec3 first_node_relative_;
    int64_t cells_ = 0;
    int64_t centre_vertices_ = 0;
    std::vector<std::pair<uint64_t, Vec3>> edge_vertices_;  // by edge key (or cell key for centres), relative to origin_
    std::vector<std::array<uint64_t, 3>> triangles_;        // edge keys
};

bool has_sign_change(const std::array<double, 8>& corner_values);

}  // namespace contour::detail
