#include "triangle_grid.hpp"

#include <algorithm>
#include <cmath>

namespace contour::detail {

TriangleGrid::TriangleGrid(const Mesh& mesh) : mesh_(mesh)
{
    Eigen::AlignedBox3d box;
    double edge_sum = 0;
    for (const auto& t : mesh.triangles) {
        for (uint32_t v : t) box.extend(mesh.vertices[v]);
        edge_sum += (mesh.vertices[t[1]] - mesh.vertices[t[0]]).norm();
    }
    box_ = box;
    // About two mean edge lengths per cell, doubled until the cells are not many more
    // than the triangles (a flat or needle-like mesh would otherwise ask for billions).
    const double mean_edge = edge_sum / static_cast<double>(mesh.triangles.size());
    cell_ = std::max(2 * mean_edge, 1e-9 * (1 + box.sizes().maxCoeff()));
    const double max_cells = std::clamp(4.0 * static_cast<double>(mesh.triangles.size()), 32768.0, 16777216.0);
    for (;;) {
        double total = 1;
        for (int a = 0; a < 3; ++a) total *= std::max(1.0, std::ceil(box.sizes()[a] / cell_));
        if (total <= max_cells) break;
        cell_ *= 2;
    }
    for (int a = 0; a < 3; ++a) dims_[static_cast<size_t>(a)] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(box.sizes()[a] / cell_)));
    cells_.assign(static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
    // Counting sort of triangle ids into cells overlapped by their bounding boxes.
    for (int pass = 0; pass < 2; ++pass) {
        for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& tri = mesh.triangles[t];
            Eigen::AlignedBox3d tb(mesh.vertices[tri[0]]);
            tb.extend(mesh.vertices[tri[1]]);
            tb.extend(mesh.vertices[tri[2]]);
            const auto lo = cell_of(tb.min());
            const auto hi = cell_of(tb.max());
            for (int64_t k = lo[2]; k <= hi[2]; ++k)
                for (int64_t j = lo[1]; j <= hi[1]; ++j)
                    for (int64_t i = lo[0]; i <= hi[0]; ++i) {
                        const size_t c = linear(i, j, k);
                        if (pass == 0)
                            ++cells_[c + 1];
                        else
                            ids_[fill_[c]++] = t;
                    }
        }
        if (pass == 0) {
            for (size_t c = 1; c < cells_.size(); ++c) cells_[c] += cells_[c - 1];
            ids_.resize(cells_.back());
            fill_.assign(cells_.begin(), cells_.end() - 1);
        }
    }
}

TriangleGrid::Nearest TriangleGrid::nearest(const Vec3& p, double enough) const
{
    // Rings of cells around the clamped point, until the best distance found is below the
    // distance to any cell not yet visited (measured from the clamped point: a point of the
    // box is no closer to it than to p, by the projection onto a convex set).
    const Vec3 clamped = p.cwiseMax(box_.min()).cwiseMin(box_.max());
    const auto centre = cell_of(clamped);
    const int64_t max_ring = std::max({dims_[0], dims_[1], dims_[2]});
    Nearest best;
    for (int64_t ring = 0; ring <= max_ring; ++ring) {
        for (int64_t k = centre[2] - ring; k <= centre[2] + ring; ++k)
            for (int64_t j = centre[1] - ring; j <= centre[1] + ring; ++j)
                for (int64_t i = centre[0] - ring; i <= centre[0] + ring; ++i) {
                    const bool on_ring = std::max({std::abs(i - centre[0]), std::abs(j - centre[1]), std::abs(k - centre[2])}) == ring;
                    if (!on_ring || i < 0 || j < 0 || k < 0 || i >= dims_[0] || j >= dims_[1] || k >= dims_[2]) continue;
                    const size_t c = linear(i, j, k);
                    for (size_t n = cells_[c]; n < cells_[c + 1]; ++n) {
                        const double d = distance_to(p, ids_[n]);
                        if (d < best.distance) best = {d, ids_[n]};
                        if (best.distance <= enough) return best;
                    }
                }
        // Cells beyond this ring lie outside the block of cells visited so far.
        double beyond = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
            const size_t axis = static_cast<size_t>(a);
            const double low = box_.min()[a] + static_cast<double>(centre[axis] - ring) * cell_;
            const double high = box_.min()[a] + static_cast<double>(centre[axis] + ring + 1) * cell_;
            if (centre[axis] - ring > 0) beyond = std::min(beyond, clamped[a] - low);
            if (centre[axis] + ring + 1 < dims_[axis]) beyond = std::min(beyond, high - clamped[a]);
        }
        if (best.distance <= beyond) break;
    }
    return best;
}

std::array<int64_t, 3> TriangleGrid::cell_of(const Vec3& p) const
{
    std::array<int64_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
        const double f = std::floor((p[a] - box_.min()[a]) / cell_);
        c[static_cast<size_t>(a)] = std::clamp<int64_t>(static_cast<int64_t>(f), 0, dims_[static_cast<size_t>(a)] - 1);
    }
    return c;
}

}  // namespace contour::detail
