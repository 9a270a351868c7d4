// A mesh's triangles binned in a uniform grid, for nearest-surface queries: what the distance
// functions of mesh_distance.hpp build for their `to` mesh, and what simplify_mesh keeps across its
// runs (every run is measured against the same input).
#pragma once

#include "contour/mesh.hpp"
#include "contour/mesh/mesh_distance.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace contour::detail {

class TriangleGrid {
public:
    // Borrows `mesh` (valid, with at least one triangle): keep it alive and unchanged.
    explicit TriangleGrid(const Mesh& mesh);

    struct Nearest {
        double distance = std::numeric_limits<double>::infinity();
        uint32_t triangle = 0;
    };

    // The nearest triangle to p (in the mesh's frame). With `enough`, the search may stop at
    // the first triangle within that distance (the caller only needs to know one exists).
    Nearest nearest(const Vec3& p, double enough = -1) const;

    double distance_to(const Vec3& p, uint32_t triangle) const
    {
        const auto& tri = mesh_.triangles[triangle];
        return point_triangle_distance(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
    }

    const Mesh& mesh() const { return mesh_; }

private:
    std::array<int64_t, 3> cell_of(const Vec3& p) const;
    size_t linear(int64_t i, int64_t j, int64_t k) const { return static_cast<size_t>(i + dims_[0] * (j + dims_[1] * k)); }

    const Mesh& mesh_;
    Eigen::AlignedBox3d box_;
    double cell_ = 1;
    std::array<int64_t, 3> dims_{};
    std::vector<size_t> cells_;  // offsets into ids_
    std::vector<size_t> fill_;
    std::vector<uint32_t> ids_;
};

// max_surface_distance(from, to.mesh(), options, stop_above) on a grid built before; `from` valid,
// options checked by the caller. An empty `from` gives 0.
double max_surface_distance_to(const Mesh& from, const TriangleGrid& to, const DistanceOptions& options,
                               double stop_above = std::numeric_limits<double>::infinity());

}  // namespace contour::detail
