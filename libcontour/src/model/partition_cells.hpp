// The cells of the partition of unity: an octree over a fixed lattice, each
// leaf with a support sphere around its cube and the constraints its local
// interpolant uses (all those in the support, and more where that is too little).
//
// A leaf is a function of its lattice position and of the constraint
// positions alone (not of the order in which data arrived), so an updated
// model and a rebuild produce the same cells and may share their solutions.
#pragma once

#include "contour/model/rbf_options.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "kd_tree.hpp"

#include <Eigen/Geometry>

#include <compare>
#include <span>
#include <vector>

namespace contour::model_detail {

struct CellKey {
    int32_t level = 0;  // side = coarsest / 2^level
    int64_t i = 0, j = 0, k = 0;

    auto operator<=>(const CellKey&) const = default;
};

struct PartitionCell {
    CellKey key;
    Vec3 centre = Vec3::Zero();
    double support = 0;             // radius of the sphere where the local interpolant has weight
    double reach = 0;               // >= support: distance of the farthest member from centre
    std::vector<uint32_t> members;  // constraint indices, ascending: all within support, more if needed
};

Status validate_partition_options(const PartitionOptions& options);

// Leaves covering `domain` (local coordinates) on the lattice of cubes of side `coarsest` anchored
// at the local origin, in CellKey order. Errc::numerical if a leaf cannot find non-flat data.
Result<std::vector<PartitionCell>> partition_cells(std::span<const Vec3> points, const KdTree& tree,
                                                   const Eigen::AlignedBox3d& domain, double coarsest,
                                                   const PartitionOptions& options);

// The spread of points across their best-fit plane and along their main direction: square roots of
// the covariance's smallest and largest eigenvalues.
struct Flatness {
    double thickness = 0;
    double extent = 0;
};
Flatness flatness(std::span<const Vec3> points, std::span<const uint32_t> members);

}  // namespace contour::model_detail
