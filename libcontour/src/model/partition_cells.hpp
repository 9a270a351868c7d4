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
    double searched = 0;            // the members depend on the constraints this close, no farther
    std::vector<uint32_t> members;  // constraint indices, ascending: all within support, more if needed
};

struct Partition {
    std::vector<PartitionCell> leaves;  // in CellKey order
    std::vector<CellKey> splits;        // the cells that were split, in CellKey order
    size_t leaves_kept = 0;             // taken over from a history instead of recomputed
};

// What an earlier partition tells the next one. A cell's split and a leaf's members depend only on
// the constraints within its support or search radius: where none of those changed, the earlier
// answer stands, which makes an update cost what changed rather than everything.
struct PartitionHistory {
    const Partition* earlier = nullptr;
    std::span<const int64_t> index_now;  // earlier constraint index -> index now, -1 if gone or changed
    const KdTree* changes = nullptr;     // positions of the constraints that appeared or disappeared
};

Status validate_partition_options(const PartitionOptions& options);

// Leaves covering `domain` (local coordinates) on the lattice of cubes of side `coarsest` anchored
// at the local origin. The same constraints give the same partition, with or without a history,
// on any number of threads (0: every hardware thread). Errc::numerical if all constraints lie in one plane.
Result<Partition> partition_cells(std::span<const Vec3> points, const KdTree& tree, const Eigen::AlignedBox3d& domain,
                                  double coarsest, const PartitionOptions& options,
                                  const PartitionHistory* history = nullptr, unsigned threads = 1);

// The spread of points across their best-fit plane and along their main direction: square roots of
// the covariance's smallest and largest eigenvalues; and that plane.
struct Flatness {
    double thickness = 0;
    double extent = 0;
    Vec3 mean = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();  // of the best-fit plane
};
Flatness flatness(std::span<const Vec3> points, std::span<const uint32_t> members);

}  // namespace contour::model_detail
