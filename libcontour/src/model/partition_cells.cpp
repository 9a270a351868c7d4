#include "partition_cells.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace contour::model_detail {
namespace {

// Cells never get smaller than this fraction of the coarsest (depth 14): a pile of identical points
// cannot split forever.
constexpr int kMaxLevel = 14;
// The search radius for a leaf's nearest constraints grows by this factor per step.
constexpr double kGrowth = 1.25;

struct Builder {
    std::span<const Vec3> points;
    const KdTree& tree;
    double coarsest;
    const PartitionOptions& options;
    double domain_diagonal;
    std::vector<PartitionCell> leaves;
    std::vector<uint32_t> scratch;

    double side(int level) const { return std::ldexp(coarsest, -level); }

    Status visit(const CellKey& key)
    {
        const double s = side(key.level);
        const Vec3 centre = s * (Vec3(static_cast<double>(key.i), static_cast<double>(key.j),
                                      static_cast<double>(key.k)) +
                                 Vec3::Constant(0.5));
        const double radius = options.overlap * s * std::sqrt(3.0) / 2;
        if (key.level < kMaxLevel && tree.more_than(centre, radius, options.max_points)) {
            for (int child = 0; child < 8; ++child)
                CT_RETURN_IF_ERROR(visit({key.level + 1, 2 * key.i + (child & 1), 2 * key.j + ((child >> 1) & 1),
                                          2 * key.k + ((child >> 2) & 1)}));
            return Status::success();
        }
        return make_leaf(key, centre, radius);
    }

    Status make_leaf(const CellKey& key, const Vec3& centre, double support)
    {
        // The local interpolant uses every constraint in its support (so that it interpolates all the
        // constraints where it has weight) and, where those are too few or flat (one section alone
        // leaves the linear polynomial undetermined across its plane), the nearest ones beyond. The
        // support stays small, so evaluation touches few spheres.
        scratch.clear();
        tree.within(centre, support, scratch);
        size_t wanted = std::max(scratch.size(), std::min(options.min_points, points.size()));
        double reach = support;
        for (;;) {
            scratch.clear();
            tree.within(centre, reach, scratch);
            if (scratch.size() < wanted) {
                if (reach > 4 * domain_diagonal)
                    return Status::error(Errc::internal, "a partition cell found no data within its reach");
                reach *= kGrowth;
                continue;
            }
            nearest_first(centre, wanted);
            const Flatness shape = flatness(points, std::span(scratch).first(wanted));
            // All the data and still flat: the dense solver decides whether it is flat beyond use.
            if (shape.thickness >= options.min_thickness * std::min(support, shape.extent) ||
                wanted == points.size())
                break;
            wanted = std::min(points.size(), wanted + (wanted + 3) / 4);
        }
        scratch.resize(wanted);
        const double farthest = (points[scratch.back()] - centre).norm();
        std::sort(scratch.begin(), scratch.end());
        leaves.push_back({key, centre, support, std::max(support, farthest), scratch});
        return Status::success();
    }

    // Moves the `count` constraints nearest to centre to the front of scratch, nearest first (ties by
    // index, so that the choice does not depend on the tree's order).
    void nearest_first(const Vec3& centre, size_t count)
    {
        auto closer = [&](uint32_t a, uint32_t b) {
            const double da = (points[a] - centre).squaredNorm(), db = (points[b] - centre).squaredNorm();
            return da != db ? da < db : a < b;
        };
        std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(count), scratch.end(),
                          closer);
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
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance, Eigen::EigenvaluesOnly);
    return {std::sqrt(std::max(0.0, eigen.eigenvalues()[0])), std::sqrt(std::max(0.0, eigen.eigenvalues()[2]))};
}

Status validate_partition_options(const PartitionOptions& options)
{
    if (!(options.overlap > 1 && options.overlap <= 4) || options.max_points < 8 || options.min_points < 8 ||
        options.min_points > options.max_points || !(options.min_thickness >= 0 && options.min_thickness < 1))
        return Status::error(Errc::invalid_argument, "partition options out of range (1 < overlap <= 4, "
                                                     "8 <= min_points <= max_points, 0 <= min_thickness < 1)");
    return Status::success();
}

Result<std::vector<PartitionCell>> partition_cells(std::span<const Vec3> points, const KdTree& tree,
                                                   const Eigen::AlignedBox3d& domain, double coarsest,
                                                   const PartitionOptions& options)
{
    if (points.empty()) return Status::error(Errc::degenerate, "no constraints to partition");
    if (!(coarsest > 0) || domain.isEmpty()) return Status::error(Errc::internal, "empty partition domain");
    CT_RETURN_IF_ERROR(validate_partition_options(options));
    Builder builder{points, tree, coarsest, options, domain.diagonal().norm(), {}, {}};
    const Eigen::Array3d low = (domain.min().array() / coarsest).floor();
    const Eigen::Array3d high = (domain.max().array() / coarsest).floor();
    for (auto i = static_cast<int64_t>(low.x()); i <= static_cast<int64_t>(high.x()); ++i)
        for (auto j = static_cast<int64_t>(low.y()); j <= static_cast<int64_t>(high.y()); ++j)
            for (auto k = static_cast<int64_t>(low.z()); k <= static_cast<int64_t>(high.z()); ++k)
                CT_RETURN_IF_ERROR(builder.visit({0, i, j, k}));
    std::sort(builder.leaves.begin(), builder.leaves.end(),
              [](const PartitionCell& a, const PartitionCell& b) { return a.key < b.key; });
    return std::move(builder.leaves);
}

}  // namespace contour::model_detail
