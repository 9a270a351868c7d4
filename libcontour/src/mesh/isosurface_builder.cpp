#include "isosurface_builder.hpp"

#include "cube_polygonizer.hpp"

#include <algorithm>
#include <limits>

namespace contour::detail {
namespace {

// Keeps vertices off the grid nodes: a node value of exactly zero would otherwise put up to six
// edge vertices on one point and give zero-area triangles.
constexpr double min_edge_fraction = 1e-6;

}  // namespace

bool has_sign_change(const std::array<double, 8>& corner_values)
{
    const bool first = is_inside(corner_values[0]);
    for (size_t c = 1; c < 8; ++c)
        if (is_inside(corner_values[c]) != first) return true;
    return false;
}

IsosurfaceBuilder::IsosurfaceBuilder(const IsosurfaceGrid& grid, const Vec3& origin)
    : grid_(grid), origin_(origin), first_node_relative_(grid.first_node - origin)
{
}

void IsosurfaceBuilder::add_cell(int64_t i, int64_t j, int64_t k, const std::array<double, 8>& corner_values)
{
    if (!has_sign_change(corner_values)) return;
    const CellPolygons polygons = polygonize_cell(corner_values);
    ++cells_;

    std::array<uint64_t, 13> keys{};
    std::array<Vec3, 12> positions;
    for (int edge = 0; edge < 12; ++edge) {
        const std::array<int, 2> ends = cell_edge_corners(edge);
        const double v0 = corner_values[static_cast<size_t>(ends[0])];
        const double v1 = corner_values[static_cast<size_t>(ends[1])];
        if (is_inside(v0) == is_inside(v1)) continue;
        const int64_t ni = i + (ends[0] & 1);
        const int64_t nj = j + ((ends[0] >> 1) & 1);
        const int64_t nk = k + ((ends[0] >> 2) & 1);
        const int axis = edge / 4;
        keys[static_cast<size_t>(edge)] = IsosurfaceGrid::edge_key(IsosurfaceGrid::node_key(ni, nj, nk), axis);
        // The edge's lower node is this cell's corner ends[0] whichever cell computes it, so
        // every cell sharing the edge computes the same vertex, bit for bit.
        const double t = std::clamp(v0 / (v0 - v1), min_edge_fraction, 1 - min_edge_fraction);
        Vec3& position = positions[static_cast<size_t>(edge)];
        position = first_node_relative_ + grid_.cell_size * Vec3(static_cast<double>(ni), static_cast<double>(nj),
                                                                  static_cast<double>(nk));
        position[axis] += t * grid_.cell_size;
        // All four cells around a crossed edge cross the surface; the one whose lower corner is
        // the edge's lower node records its vertex, so each vertex is stored once.
        if (edge % 4 == 0) edge_vertices_.emplace_back(keys[static_cast<size_t>(edge)], position);
    }
    if (polygons.centre_loop >= 0) {
        // The cell's own vertex: the mean of its loop, keyed apart from every edge (axis slot 3).
        size_t at = 0;
        for (int l = 0; l < polygons.centre_loop; ++l) at += polygons.loop_length[static_cast<size_t>(l)];
        const size_t length = polygons.loop_length[static_cast<size_t>(polygons.centre_loop)];
        Vec3 mean = Vec3::Zero();
        for (size_t n = 0; n < length; ++n) mean += positions[polygons.edges[at + n]];
        keys[centre_vertex] = (IsosurfaceGrid::node_key(i, j, k) << 2) | 3;
        edge_vertices_.emplace_back(keys[centre_vertex], mean / static_cast<double>(length));
        ++centre_vertices_;
    }

    for (int t = 0; t < polygons.triangle_count; ++t) {
        const auto& local = polygons.triangles[static_cast<size_t>(t)];
        triangles_.push_back({keys[local[0]], keys[local[1]], keys[local[2]]});
    }
}

Result<Mesh> IsosurfaceBuilder::finish()
{
    if (edge_vertices_.size() > std::numeric_limits<uint32_t>::max())
        return Status::error(Errc::out_of_memory, "the surface has more than 2^32 vertices: use a larger cell size");
    std::sort(edge_vertices_.begin(), edge_vertices_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    Mesh mesh;
    mesh.origin = origin_;
    mesh.vertices.reserve(edge_vertices_.size());
    for (const auto& entry : edge_vertices_) mesh.vertices.push_back(entry.second);
    mesh.triangles.reserve(triangles_.size());
    bool complete = true;
    const auto index_of = [this, &complete](uint64_t key) {
        const auto found = std::lower_bound(edge_vertices_.begin(), edge_vertices_.end(), key,
                                            [](const auto& entry, uint64_t k) { return entry.first < k; });
        if (found == edge_vertices_.end() || found->first != key) {
            complete = false;
            return uint32_t{0};
        }
        return static_cast<uint32_t>(found - edge_vertices_.begin());
    };
    for (const auto& triangle : triangles_)
        mesh.triangles.push_back({index_of(triangle[0]), index_of(triangle[1]), index_of(triangle[2])});
    // A missing vertex means a crossing cell was never added: the sampler did not close the surface.
    if (!complete) return Status::error(Errc::internal, "marching cubes: a crossed edge lost its owning cell");
    edge_vertices_.clear();
    triangles_.clear();
    return mesh;
}

}  // namespace contour::detail
