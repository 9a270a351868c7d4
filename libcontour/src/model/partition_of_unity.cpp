#include "partition_of_unity.hpp"

#include "../parallel_jobs.hpp"
#include "dense_rbf.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace contour::model_detail {
namespace {

// Wendland's compactly supported C2 function psi(t) = (1 - t)^4 (4t + 1) on [0, 1).
double wendland(double t)
{
    if (t >= 1) return 0;
    const double u = 1 - t;
    const double u2 = u * u;
    return u2 * u2 * (4 * t + 1);
}

Vec3 to_leaf(const PartitionOfUnity::Leaf& leaf, const Vec3& local)
{
    return (local - leaf.centre) / leaf.radius;
}

std::string describe(const PartitionCell& cell)
{
    return "partition cell " + std::to_string(cell.key.level) + "/" + std::to_string(cell.key.i) + "," +
           std::to_string(cell.key.j) + "," + std::to_string(cell.key.k) + " (" + std::to_string(cell.members.size()) +
           " constraints)";
}

// Evaluation works in chunks so that the (leaf, point) pairs stay small whatever the caller's batch.
constexpr size_t kChunk = 2048;

}  // namespace

Result<PartitionOfUnity> PartitionOfUnity::fit(std::span<const Vec3> points, std::span<const double> values,
                                               std::span<const uint64_t> ids, const Eigen::AlignedBox3d& domain,
                                               double coarsest, const SolveOptions& options,
                                               const PartitionOfUnity* previous, const ProgressFn* progress,
                                               FitStats* stats)
{
    const KdTree tree(points);
    // Where the constraints changed since `previous`: only cells that can see those are recomputed.
    std::vector<int64_t> index_now;
    std::vector<Vec3> changed;
    if (previous != nullptr) {
        std::unordered_map<uint64_t, int64_t> now;
        now.reserve(ids.size());
        for (size_t i = 0; i < ids.size(); ++i) now.emplace(ids[i], static_cast<int64_t>(i));
        std::unordered_set<uint64_t> before(previous->ids_.begin(), previous->ids_.end());
        index_now.resize(previous->ids_.size());
        for (size_t i = 0; i < previous->ids_.size(); ++i) {
            const auto it = now.find(previous->ids_[i]);
            index_now[i] = it == now.end() ? -1 : it->second;
            if (it == now.end()) changed.push_back(previous->points_[i]);
        }
        for (size_t i = 0; i < ids.size(); ++i)
            if (!before.count(ids[i])) changed.push_back(points[i]);
    }
    const KdTree changes(changed);
    const PartitionHistory history{previous != nullptr ? &previous->partition_ : nullptr, index_now, &changes};
    CT_ASSIGN_OR_RETURN(Partition partition, partition_cells(points, tree, domain, coarsest, options.partition,
                                                             previous != nullptr ? &history : nullptr));
    const std::vector<PartitionCell>& cells = partition.leaves;

    PartitionOfUnity pu;
    pu.leaves_.reserve(cells.size());
    FitStats counts;
    size_t previous_at = 0;  // both leaf lists are in CellKey order: walk them together
    std::vector<size_t> to_solve;
    for (size_t c = 0; c < cells.size(); ++c) {
        const PartitionCell& cell = cells[c];
        Leaf leaf;
        leaf.key = cell.key;
        leaf.centre = cell.centre;
        leaf.radius = cell.support;
        leaf.reach = cell.reach;
        leaf.members.reserve(cell.members.size());
        for (uint32_t m : cell.members) leaf.members.push_back(ids[m]);

        if (previous != nullptr) {
            const auto& old = previous->leaves_;
            while (previous_at < old.size() && old[previous_at].key < cell.key) ++previous_at;
            if (previous_at < old.size() && old[previous_at].key == cell.key &&
                old[previous_at].radius == cell.support && old[previous_at].reach == cell.reach &&
                old[previous_at].members == leaf.members) {
                leaf.fit = old[previous_at].fit;
                leaf.rcond = old[previous_at].rcond;
            }
        }
        if (leaf.fit)
            ++counts.reused;
        else
            to_solve.push_back(c);
        pu.leaves_.push_back(std::move(leaf));
    }

    // The local solves are independent: spread them over the threads. Each leaf's result does not
    // depend on which thread solved it.
    DenseRbf::Options dense;
    dense.kernel = options.kernel;
    dense.max_points = options.dense_limit;
    dense.min_rcond = options.min_rcond;
    const auto cube = [](size_t n) { return static_cast<double>(n) * static_cast<double>(n) * static_cast<double>(n); };
    double total_work = 0;
    for (size_t c : to_solve) total_work += cube(cells[c].members.size());
    std::vector<Status> failures(to_solve.size());
    std::atomic<double> work{0.0};
    const auto solve_leaf = [&](size_t job) {
        const PartitionCell& cell = cells[to_solve[job]];
        std::vector<Vec3> local_points;
        std::vector<double> local_values;
        local_points.reserve(cell.members.size());
        local_values.reserve(cell.members.size());
        for (uint32_t m : cell.members) {
            local_points.push_back((points[m] - cell.centre) / cell.support);
            local_values.push_back(values[m]);
        }
        auto fitted = DenseRbf::fit(local_points, local_values, {}, dense);
        if (!fitted.ok()) {
            failures[job] = fitted.status().with_context(describe(cell));
            return false;
        }
        Leaf& leaf = pu.leaves_[to_solve[job]];
        leaf.rcond = fitted->rcond();
        leaf.fit = std::make_shared<const RbfTerms>(fitted->terms());
        // fetch_add on atomic<double> is C++20; a CAS loop keeps older standard libraries happy.
        double seen = work.load();
        while (!work.compare_exchange_weak(seen, seen + cube(cell.members.size()))) {
        }
        return true;
    };
    bool cancelled = false;
    const auto report_progress = [&] {
        if (progress == nullptr || !*progress || (*progress)(work.load() / total_work)) return true;
        cancelled = true;
        return false;
    };
    detail::run_parallel_jobs(to_solve.size(), options.threads, solve_leaf, report_progress);
    // The first failure in leaf order: every job before it ran, so the report does not depend on timing.
    for (const Status& failure : failures)
        if (!failure.ok()) return failure;
    // The caller reports only after its own jobs: the others' last ones complete the work.
    if (!cancelled && !to_solve.empty()) report_progress();
    if (cancelled) return Status::error(Errc::cancelled, "RBF solve cancelled");
    counts.solved = to_solve.size();

    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (const Leaf& leaf : pu.leaves_) {
        centres.push_back(leaf.centre);
        radii.push_back(leaf.radius);
    }
    pu.tree_ = SphereTree(centres, radii);
    pu.partition_ = std::move(partition);
    pu.points_.assign(points.begin(), points.end());
    pu.ids_.assign(ids.begin(), ids.end());
    if (stats != nullptr) *stats = counts;
    return pu;
}

double PartitionOfUnity::fallback_value(const Vec3& local) const
{
    // Outside every sphere (beyond the domain): continue the interpolant of the relatively nearest one.
    size_t best = 0;
    double best_ratio = INFINITY;
    for (size_t i = 0; i < leaves_.size(); ++i) {
        const double ratio = (local - leaves_[i].centre).norm() / leaves_[i].radius;
        if (ratio < best_ratio) best = i, best_ratio = ratio;
    }
    return evaluate_terms(*leaves_[best].fit, to_leaf(leaves_[best], local));
}

double PartitionOfUnity::value(const Vec3& local) const
{
    double sum = 0, weight_sum = 0;
    tree_.containing(local, [&](uint32_t i, double d2) {
        const Leaf& leaf = leaves_[i];
        const double w = wendland(std::sqrt(d2) / leaf.radius);
        if (w <= 0) return;
        sum += w * evaluate_terms(*leaf.fit, to_leaf(leaf, local));
        weight_sum += w;
    });
    return weight_sum > 0 ? sum / weight_sum : fallback_value(local);
}

void PartitionOfUnity::values(std::span<const Vec3> local, std::span<double> out) const
{
    struct Pair {
        uint32_t leaf;
        uint32_t point;
        double weight;
    };
    std::vector<Pair> pairs;
    std::vector<double> sum(kChunk), weight_sum(kChunk);
    std::vector<double> x, y, z, f;
    for (size_t start = 0; start < local.size(); start += kChunk) {
        const size_t count = std::min(kChunk, local.size() - start);
        pairs.clear();
        for (size_t p = 0; p < count; ++p) {
            tree_.containing(local[start + p], [&](uint32_t i, double d2) {
                const double w = wendland(std::sqrt(d2) / leaves_[i].radius);
                if (w > 0) pairs.push_back({i, static_cast<uint32_t>(p), w});
            });
        }
        std::sort(pairs.begin(), pairs.end(),
                  [](const Pair& a, const Pair& b) { return a.leaf != b.leaf ? a.leaf < b.leaf : a.point < b.point; });
        std::fill_n(sum.begin(), count, 0.0);
        std::fill_n(weight_sum.begin(), count, 0.0);
        for (size_t run = 0; run < pairs.size();) {
            size_t end = run;
            while (end < pairs.size() && pairs[end].leaf == pairs[run].leaf) ++end;
            const Leaf& leaf = leaves_[pairs[run].leaf];
            const size_t m = end - run;
            x.resize(m), y.resize(m), z.resize(m), f.resize(m);
            for (size_t q = 0; q < m; ++q) {
                const Vec3 v = to_leaf(leaf, local[start + pairs[run + q].point]);
                x[q] = v.x(), y[q] = v.y(), z[q] = v.z();
            }
            evaluate_terms(*leaf.fit, x.data(), y.data(), z.data(), m, f.data());
            for (size_t q = 0; q < m; ++q) {
                const Pair& pair = pairs[run + q];
                sum[pair.point] += pair.weight * f[q];
                weight_sum[pair.point] += pair.weight;
            }
            run = end;
        }
        for (size_t p = 0; p < count; ++p)
            out[start + p] = weight_sum[p] > 0 ? sum[p] / weight_sum[p] : fallback_value(local[start + p]);
    }
}

}  // namespace contour::model_detail
