#include "partition_cells.hpp"

#include "../parallel_jobs.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace contour::model_detail {
namespace {

// Cells never get smaller than this fraction of the coarsest (depth 14): a pile of identical points
// cannot split forever.
constexpr int kMaxLevel = 14;

struct Builder {
    std::span<const Vec3> points;
    const KdTree& tree;
    double coarsest;
    const PartitionOptions& options;
    const PartitionHistory* history;
    Partition result;
    // Leaves to compute afresh, after the traversal and in parallel: key, centre, support.
    struct Pending {
        CellKey key;
        Vec3 centre;
        double support;
    };
    std::vector<Pending> pending;

    double side(int level) const { return std::ldexp(coarsest, -level); }

    Status visit(const CellKey& key)
    {
        const double s = side(key.level);
        const Vec3 centre =
            s * (Vec3(static_cast<double>(key.i), static_cast<double>(key.j), static_cast<double>(key.k)) +
                 Vec3::Constant(0.5));
        const double radius = options.overlap * s * std::sqrt(3.0) / 2;
        if (key.level < kMaxLevel && split(key, centre, radius)) {
            result.splits.push_back(key);
            for (int child = 0; child < 8; ++child)
                CT_RETURN_IF_ERROR(visit({key.level + 1, 2 * key.i + (child & 1), 2 * key.j + ((child >> 1) & 1),
                                          2 * key.k + ((child >> 2) & 1)}));
            return Status::success();
        }
        if (keep_earlier_leaf(key)) return Status::success();
        pending.push_back({key, centre, radius});
        return Status::success();
    }

    bool changed_within(const Vec3& centre, double radius) const
    {
        return history->changes->more_than(centre, radius, 0);
    }

    bool split(const CellKey& key, const Vec3& centre, double support) const
    {
        if (history != nullptr && !changed_within(centre, support)) {
            const auto& earlier = history->earlier->splits;
            if (std::binary_search(earlier.begin(), earlier.end(), key)) return true;
            const auto& leaves = history->earlier->leaves;
            const auto leaf = std::lower_bound(leaves.begin(), leaves.end(), key,
                                               [](const PartitionCell& c, const CellKey& k) { return c.key < k; });
            if (leaf != leaves.end() && leaf->key == key) return false;
        }
        return tree.more_than(centre, support, options.max_points);
    }

    // The earlier leaf at key, if nothing changed within its search radius: its members, renumbered.
    bool keep_earlier_leaf(const CellKey& key)
    {
        if (history == nullptr) return false;
        const auto& leaves = history->earlier->leaves;
        const auto leaf = std::lower_bound(leaves.begin(), leaves.end(), key,
                                           [](const PartitionCell& c, const CellKey& k) { return c.key < k; });
        if (leaf == leaves.end() || leaf->key != key || changed_within(leaf->centre, leaf->searched)) return false;
        PartitionCell kept = *leaf;
        for (uint32_t& m : kept.members) m = static_cast<uint32_t>(history->index_now[m]);
        result.leaves.push_back(std::move(kept));
        ++result.leaves_kept;
        return true;
    }

    // Thread-safe: reads only the points and the tree.
    PartitionCell make_leaf(const CellKey& key, const Vec3& centre, double support,
                            std::vector<uint32_t>& scratch) const
    {
        // The local interpolant uses every constraint in its support (so that it interpolates all the
        // constraints where it has weight), topped up with the nearest ones to min_points. Where those
        // are flat (one section alone leaves the linear polynomial undetermined across its plane), it
        // adds the nearest constraints off that plane, not merely the next nearest, which may all lie
        // on the same section. The support stays small, so evaluation touches few spheres.
        scratch.clear();
        tree.within(centre, support, scratch);
        const size_t wanted = std::max(scratch.size(), std::min(options.min_points, points.size()));
        const size_t extra_wanted = (wanted + 3) / 4;  // where flat: off the plane, beyond those
        std::vector<uint32_t> members;
        members.reserve(wanted + extra_wanted);
        // The last of the nearest `wanted` in the order of squared distance, then index.
        uint32_t last = 0;
        double last_d2 = -1;
        if (scratch.size() == wanted) {
            members.assign(scratch.begin(), scratch.end());
            for (uint32_t i : members) {
                const double d2 = (points[i] - centre).squaredNorm();
                if (d2 > last_d2 || (d2 == last_d2 && i > last)) last = i, last_d2 = d2;
            }
        } else {
            tree.nearest(centre, wanted, [](uint32_t, double) { return true; }, members);
            last = members.back();
            last_d2 = (points[last] - centre).squaredNorm();
        }
        std::sort(members.begin(), members.end());
        const Flatness shape = flatness(points, members);
        const double required = options.min_thickness * std::min(support, shape.extent);
        double farthest_d2 = last_d2;
        bool all_off_plane = false;  // the extras are every constraint off the plane there is
        if (!(shape.thickness >= required)) {
            // Off the plane by enough that a quarter as many points give the required spread, and
            // beyond the nearest `wanted`.
            const size_t base = members.size();
            tree.nearest(
                centre, extra_wanted,
                [&](uint32_t i, double d2) {
                    return (d2 > last_d2 || (d2 == last_d2 && i > last)) &&
                           std::abs((points[i] - shape.mean).dot(shape.normal)) >= 2.5 * required;
                },
                members);
            // All of them and still flat: the dense solver decides whether it is flat beyond use.
            all_off_plane = members.size() - base < extra_wanted;
            if (members.size() > base) farthest_d2 = (points[members.back()] - centre).squaredNorm();
            const auto extras = members.begin() + static_cast<std::ptrdiff_t>(base);
            std::sort(extras, members.end());
            std::inplace_merge(members.begin(), extras, members.end());
        }
        const double farthest = std::max(support, std::sqrt(farthest_d2));
        // What the members depend on: the constraints out to the farthest of them (one farther
        // cannot displace the nearest `wanted`, nor, while those stay, the plane and the nearest
        // off it; one within the support would be a member). Where every constraint was wanted, or
        // every one off the plane, they depend on how many there are anywhere.
        const double depends_on = wanted == points.size() || all_off_plane ? INFINITY : farthest;
        return PartitionCell{key, centre, support, farthest, depends_on, std::move(members)};
    }
};

}  // namespace

Flatness flatness(std::span<const Vec3> points, std::span<const uint32_t> members)
{
    if (members.size() < 4) return {};
    Vec3 mean = Vec3::Zero();
    for (uint32_t i : members) mean += points[i];
    mean /= static_cast<double>(members.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (uint32_t i : members) {
        const Vec3 d = points[i] - mean;
        covariance += d * d.transpose();
    }
    covariance /= static_cast<double>(members.size());
    // The closed form: the iterative solver costs several times more, and only the flat-or-not
    // judgement (at a few per cent of the extent) and the plane depend on it.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);
    return {std::sqrt(std::max(0.0, eigen.eigenvalues()[0])), std::sqrt(std::max(0.0, eigen.eigenvalues()[2])), mean,
            eigen.eigenvectors().col(0)};
}

Status validate_partition_options(const PartitionOptions& options)
{
    if (!(options.overlap > 1 && options.overlap <= 4) || options.max_points < 8 || options.min_points < 8 ||
        options.min_points > options.max_points || !(options.min_thickness >= 0 && options.min_thickness < 1))
        return Status::error(Errc::invalid_argument,
                             "partition options out of range (1 < overlap <= 4, "
                             "8 <= min_points <= max_points, 0 <= min_thickness < 1)");
    return Status::success();
}

Result<Partition> partition_cells(std::span<const Vec3> points, const KdTree& tree, const Eigen::AlignedBox3d& domain,
                                  double coarsest, const PartitionOptions& options, const PartitionHistory* history,
                                  unsigned threads)
{
    if (points.empty()) return Status::error(Errc::degenerate, "no constraints to partition");
    if (!(coarsest > 0) || domain.isEmpty()) return Status::error(Errc::internal, "empty partition domain");
    CT_RETURN_IF_ERROR(validate_partition_options(options));
    std::vector<uint32_t> all(points.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    const Flatness whole = flatness(points, all);
    // The same judgement as the dense solver's, made once here instead of in every grown cell.
    if (!(whole.thickness > 1e-6 * whole.extent))
        return Status::error(Errc::numerical,
                             "the constraints lie in one plane: the linear polynomial is "
                             "undetermined across it (add data off that plane)");
    Builder builder{points, tree, coarsest, options, history, {}, {}};
    const Eigen::Array3d low = (domain.min().array() / coarsest).floor();
    const Eigen::Array3d high = (domain.max().array() / coarsest).floor();
    for (auto i = static_cast<int64_t>(low.x()); i <= static_cast<int64_t>(high.x()); ++i)
        for (auto j = static_cast<int64_t>(low.y()); j <= static_cast<int64_t>(high.y()); ++j)
            for (auto k = static_cast<int64_t>(low.z()); k <= static_cast<int64_t>(high.z()); ++k)
                CT_RETURN_IF_ERROR(builder.visit({0, i, j, k}));
    // The new leaves are independent of each other: their member searches spread over the threads.
    const size_t first_new = builder.result.leaves.size();
    builder.result.leaves.resize(first_new + builder.pending.size());
    detail::run_parallel_jobs(builder.pending.size(), threads, [&](size_t job) {
        std::vector<uint32_t> scratch;
        const auto& cell = builder.pending[job];
        builder.result.leaves[first_new + job] = builder.make_leaf(cell.key, cell.centre, cell.support, scratch);
        return true;
    });
    std::sort(builder.result.leaves.begin(), builder.result.leaves.end(),
              [](const PartitionCell& a, const PartitionCell& b) { return a.key < b.key; });
    std::sort(builder.result.splits.begin(), builder.result.splits.end());
    return std::move(builder.result);
}

}  // namespace contour::model_detail
