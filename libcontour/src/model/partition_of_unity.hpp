// The partition-of-unity RBF (Wendland 2002; Ohtake et al. 2003's MPU
// blending): local dense interpolants on the overlapping leaf spheres of
// partition_cells, blended as f(x) = sum_i w_i(x) f_i(x) / sum_i w_i(x) with
// Wendland's C2 weight w_i(x) = psi(|x - c_i| / R_i). Cost grows linearly
// with the data instead of cubically, and evaluation touches only the few
// spheres that contain the point.
#pragma once

#include "contour/model/rbf_options.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "dense_rbf.hpp"
#include "partition_cells.hpp"
#include "rbf_terms.hpp"
#include "sphere_tree.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <span>
#include <vector>

namespace contour::model_detail {

class PartitionOfUnity {
public:
    // A leaf's solver kept for the next update, so that a changed leaf borders its Cholesky factor
    // instead of solving again: the dense interpolant and the identity of each of its points
    // (bordering appends, so their order is not the leaf's canonical one).
    // After re-estimated normals moved some of its points, the factor stays that of the points
    // before the move (ids and pair keys say which): a later update moves them again from there.
    struct KeptFactor {
        DenseRbf rbf;
        std::vector<uint64_t> ids;
        std::vector<uint64_t> pair_keys;  // empty when fit() had none
        size_t memory_bytes() const
        {
            return rbf.memory_bytes() + (ids.capacity() + pair_keys.capacity()) * sizeof(uint64_t);
        }
    };

    struct Leaf {
        CellKey key;
        Vec3 centre = Vec3::Zero();
        double radius = 0;                    // support
        double reach = 0;                     // see PartitionCell
        size_t member_count = 0;              // its constraints (which: the partition's cell)
        std::shared_ptr<const RbfTerms> fit;  // in (x - centre) / radius coordinates; shared when reused
        std::shared_ptr<const KeptFactor> factor;  // null where the memory budget left none
        double rcond = 1;
    };

    struct FitStats {
        size_t solved = 0, reused = 0;
        size_t bordered = 0;      // of the solved: updated from a kept factor
        size_t moved = 0;         // of the bordered: with moved constraints solved iteratively on it
        size_t iterations = 0;    // conjugate-gradient iterations of those, in all
        size_t factor_bytes = 0;  // held by the kept factors
    };

    // points/values: the constraints in local coordinates; ids: each constraint's identity, equal
    // only for identical constraints. A leaf of `previous` with the same cell, radius and ids is
    // reused instead of solved again; one whose ids changed a little borders its kept factor.
    // Factors are kept for the largest leaves, within options.partition.factor_budget bytes.
    // pair_keys (empty, or one per constraint): a constraint that left a leaf and one that came with
    // the same key are one constraint moved (an off-surface point whose normal turned); the leaf
    // then keeps its factor and solves the moved system by preconditioned conjugate gradients.
    static Result<PartitionOfUnity> fit(std::span<const Vec3> points, std::span<const double> values,
                                        std::span<const uint64_t> ids, const Eigen::AlignedBox3d& domain,
                                        double coarsest, const SolveOptions& options, const PartitionOfUnity* previous,
                                        const ProgressFn* progress, FitStats* stats,
                                        std::span<const uint64_t> pair_keys = {});

    double value(const Vec3& local) const;
    void values(std::span<const Vec3> local, std::span<double> out) const;

    const std::vector<Leaf>& leaves() const { return leaves_; }

private:
    double fallback_value(const Vec3& local) const;

    std::vector<Leaf> leaves_;
    SphereTree tree_;
    // For the next update: the partition (members as indices into points_) and the constraints.
    Partition partition_;
    std::vector<Vec3> points_;
    std::vector<uint64_t> ids_;
};

}  // namespace contour::model_detail
