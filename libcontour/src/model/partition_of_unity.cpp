#include "partition_of_unity.hpp"

#include "../parallel_jobs.hpp"
#include "dense_rbf.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <string>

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

// Bordering k rows onto a kept factor of n costs n^2 k + n k^2 + k^3 / 3 flops, deleting its row p
// about 2 (n - p)^2 (rotations), against n^3 / 3 for a fresh solve. Each kernel entry costs about
// this many flops to compute (measured with callgrind): the fresh solve needs n^2 / 2 of them, the
// border n k. The factor copy and the condition estimate cost O(n^2) either way.
constexpr double kKernelEntryWork = 45;
double fresh_work(size_t members)
{
    const auto n = static_cast<double>(members);
    return n * n * n / 3 + kKernelEntryWork * n * n / 2;
}

// How a changed leaf gets from its kept factor to its new members.
struct BorderPlan {
    bool worth_it = false;
    std::vector<size_t> removed;  // positions in the kept factor, ascending
    std::vector<size_t> added;    // positions in the leaf's members
    double work = 0;              // estimated flops
};

// The cell's members ordered by distance from its centre (ties by index).
std::vector<uint32_t> nearest_first(std::span<const Vec3> points, const PartitionCell& cell)
{
    std::vector<std::pair<double, uint32_t>> keyed;
    keyed.reserve(cell.members.size());
    for (uint32_t m : cell.members) keyed.emplace_back((points[m] - cell.centre).squaredNorm(), m);
    std::sort(keyed.begin(), keyed.end());
    std::vector<uint32_t> order;
    order.reserve(keyed.size());
    for (const auto& entry : keyed) order.push_back(entry.second);
    return order;
}

BorderPlan plan_border(const PartitionOfUnity::KeptFactor& kept, const std::vector<uint64_t>& members)
{
    BorderPlan plan;
    std::vector<uint64_t> now(members), before(kept.ids);
    std::sort(now.begin(), now.end());
    std::sort(before.begin(), before.end());
    for (size_t i = 0; i < kept.ids.size(); ++i)
        if (!std::binary_search(now.begin(), now.end(), kept.ids[i])) {
            if (kept.rbf.is_anchor(i)) return plan;  // the projection is built on it: solve afresh
            plan.removed.push_back(i);
        }
    for (size_t i = 0; i < members.size(); ++i)
        if (!std::binary_search(before.begin(), before.end(), members[i])) plan.added.push_back(i);
    // Deleting row p of a factor of n rotates the n - p rows below it.
    double removal = 0;
    for (size_t p : plan.removed) {
        const auto below = static_cast<double>(kept.ids.size() - p);
        removal += 2 * below * below;
    }
    const auto k = static_cast<double>(plan.added.size());
    const double n = static_cast<double>(kept.ids.size() - plan.removed.size()), fresh = static_cast<double>(members.size());
    plan.work = removal + n * n * k + n * k * k + k * k * k / 3 + kKernelEntryWork * fresh * k;
    plan.worth_it = plan.work < fresh_work(members.size());
    return plan;
}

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
        // Sorted (id, index) pairs: a merge of the two lists instead of hashing every id.
        const auto by_id = [](std::span<const uint64_t> list) {
            std::vector<std::pair<uint64_t, int64_t>> sorted(list.size());
            for (size_t i = 0; i < list.size(); ++i) sorted[i] = {list[i], static_cast<int64_t>(i)};
            // Appended data keeps the ids ascending: nothing to sort then.
            if (!std::is_sorted(list.begin(), list.end())) std::sort(sorted.begin(), sorted.end());
            return sorted;
        };
        const auto now = by_id(ids), before = by_id(previous->ids_);
        index_now.assign(before.size(), -1);
        std::vector<uint8_t> is_new(ids.size(), 1);
        for (size_t a = 0, b = 0; b < before.size(); ++b) {
            while (a < now.size() && now[a].first < before[b].first) ++a;
            if (a < now.size() && now[a].first == before[b].first) {
                index_now[static_cast<size_t>(before[b].second)] = now[a].second;
                is_new[static_cast<size_t>(now[a].second)] = 0;
            }
        }
        for (size_t i = 0; i < index_now.size(); ++i)
            if (index_now[i] < 0) changed.push_back(previous->points_[i]);
        for (size_t i = 0; i < ids.size(); ++i)
            if (is_new[i]) changed.push_back(points[i]);
    }
    const KdTree changes(changed);
    const PartitionHistory history{previous != nullptr ? &previous->partition_ : nullptr, index_now, &changes};
    CT_ASSIGN_OR_RETURN(Partition partition, partition_cells(points, tree, domain, coarsest, options.partition,
                                                             previous != nullptr ? &history : nullptr, options.threads));
    const std::vector<PartitionCell>& cells = partition.leaves;

    PartitionOfUnity pu;
    pu.leaves_.reserve(cells.size());
    FitStats counts;
    size_t previous_at = 0;  // both leaf lists are in CellKey order: walk them together
    std::vector<size_t> to_solve;
    std::vector<const KeptFactor*> kept_before;  // per job: the leaf's factor from `previous`, if any
    for (size_t c = 0; c < cells.size(); ++c) {
        const PartitionCell& cell = cells[c];
        Leaf leaf;
        leaf.key = cell.key;
        leaf.centre = cell.centre;
        leaf.radius = cell.support;
        leaf.reach = cell.reach;
        leaf.members.reserve(cell.members.size());
        for (uint32_t m : cell.members) leaf.members.push_back(ids[m]);

        const KeptFactor* kept = nullptr;
        if (previous != nullptr) {
            const auto& old = previous->leaves_;
            while (previous_at < old.size() && old[previous_at].key < cell.key) ++previous_at;
            if (previous_at < old.size() && old[previous_at].key == cell.key &&
                old[previous_at].radius == cell.support) {
                const Leaf& before = old[previous_at];
                if (before.reach == cell.reach && before.members == leaf.members) {
                    leaf.fit = before.fit;
                    leaf.factor = before.factor;
                    leaf.rcond = before.rcond;
                } else {
                    kept = before.factor.get();
                }
            }
        }
        if (leaf.fit) {
            ++counts.reused;
        } else {
            to_solve.push_back(c);
            kept_before.push_back(kept);
        }
        pu.leaves_.push_back(std::move(leaf));
    }

    // Which leaves keep a factor: the largest first (a refit costs n^3, a factor holds n^2), until
    // the budget is spent. Decided before solving, so that the peak stays within it too.
    std::vector<uint8_t> keep_factor(cells.size(), 0);
    {
        std::vector<size_t> by_size(cells.size());
        for (size_t c = 0; c < cells.size(); ++c) by_size[c] = c;
        std::stable_sort(by_size.begin(), by_size.end(), [&](size_t a, size_t b) {
            return cells[a].members.size() > cells[b].members.size();
        });
        size_t spent = 0;
        for (size_t c : by_size) {
            const Leaf& leaf = pu.leaves_[c];
            const size_t bytes = leaf.fit ? (leaf.factor ? leaf.factor->memory_bytes() : 0)
                                          : DenseRbf::memory_bytes_of_fit(cells[c].members.size()) +
                                                cells[c].members.size() * sizeof(uint64_t);
            if (bytes == 0 || spent + bytes > options.partition.factor_budget) continue;
            spent += bytes;
            keep_factor[c] = 1;
        }
        for (size_t c = 0; c < cells.size(); ++c)
            if (!keep_factor[c]) pu.leaves_[c].factor.reset();
    }

    // The local solves are independent: spread them over the threads. Each leaf's result does not
    // depend on which thread solved it.
    DenseRbf::Options dense;
    dense.kernel = options.kernel;
    dense.max_points = options.dense_limit;
    dense.min_rcond = options.min_rcond;
    std::vector<BorderPlan> plans(to_solve.size());
    std::vector<double> job_work(to_solve.size());
    double total_work = 0;
    detail::run_parallel_jobs(to_solve.size(), options.threads, [&](size_t job) {
        if (kept_before[job] != nullptr) plans[job] = plan_border(*kept_before[job], pu.leaves_[to_solve[job]].members);
        job_work[job] = plans[job].worth_it ? plans[job].work : fresh_work(cells[to_solve[job]].members.size());
        return true;
    });
    for (double w : job_work) total_work += w;
    std::vector<Status> failures(to_solve.size());
    std::vector<uint8_t> bordered(to_solve.size(), 0);
    std::atomic<double> work{0.0};
    // Largest first, so that no thread is left with a big solve at the end.
    std::vector<size_t> hand_out(to_solve.size());
    for (size_t job = 0; job < hand_out.size(); ++job) hand_out[job] = job;
    std::stable_sort(hand_out.begin(), hand_out.end(), [&](size_t a, size_t b) { return job_work[a] > job_work[b]; });
    const auto solve_leaf = [&](size_t position) {
        const size_t job = hand_out[position];
        const size_t c = to_solve[job];
        const PartitionCell& cell = cells[c];
        Leaf& leaf = pu.leaves_[c];
        const auto to_cell = [&](uint32_t m) { return Vec3((points[m] - cell.centre) / cell.support); };
        std::optional<KeptFactor> solved;
        if (plans[job].worth_it) {
            // Bordering the kept factor; should it fail, the fresh solve below has the last word.
            const KeptFactor& before = *kept_before[job];
            std::vector<Vec3> new_points;
            std::vector<double> new_values;
            KeptFactor next;
            next.ids.reserve(leaf.members.size());
            for (size_t i = 0, r = 0; i < before.ids.size(); ++i) {
                if (r < plans[job].removed.size() && plans[job].removed[r] == i)
                    ++r;
                else
                    next.ids.push_back(before.ids[i]);
            }
            for (size_t a : plans[job].added) {
                const uint32_t m = cell.members[a];
                new_points.push_back(to_cell(m));
                new_values.push_back(values[m]);
                next.ids.push_back(ids[m]);
            }
            auto updated = before.rbf.updated(plans[job].removed, new_points, new_values, dense);
            if (updated.ok()) {
                next.rbf = std::move(updated).value();
                solved = std::move(next);
                bordered[job] = 1;
            }
        }
        if (!solved) {
            // Nearest first, anchors among the nearer half: the members a later update displaces are
            // the farthest (a nearer section takes their place), so deleting them from the end of the
            // factor costs little, and never touches an anchor. Anchors on the surface (value 0:
            // off-surface values are +-eps, never 0), which re-estimated normals do not move.
            const std::vector<uint32_t> by_distance = nearest_first(points, cell);
            std::vector<Vec3> local_points;
            std::vector<double> local_values;
            std::vector<uint8_t> near_on_surface(by_distance.size(), 0);
            std::vector<uint64_t> order;
            local_points.reserve(by_distance.size());
            local_values.reserve(by_distance.size());
            order.reserve(by_distance.size());
            for (size_t i = 0; i < by_distance.size(); ++i) {
                const uint32_t m = by_distance[i];
                local_points.push_back(to_cell(m));
                local_values.push_back(values[m]);
                order.push_back(ids[m]);
                near_on_surface[i] = 2 * i < by_distance.size() && values[m] == 0;
            }
            auto fitted = DenseRbf::fit(local_points, local_values, near_on_surface, dense);
            if (!fitted.ok()) {
                // The other jobs go on, so that the failure reported (the first in leaf order) does
                // not depend on the order in which the threads took them.
                failures[job] = fitted.status().with_context(describe(cell));
                return true;
            }
            solved = KeptFactor{std::move(fitted).value(), std::move(order)};
        }
        leaf.rcond = solved->rbf.rcond();
        leaf.fit = std::make_shared<const RbfTerms>(solved->rbf.terms());
        if (keep_factor[c]) leaf.factor = std::make_shared<const KeptFactor>(std::move(*solved));
        work.fetch_add(job_work[job]);
        return true;
    };
    bool cancelled = false;
    const auto report_progress = [&] {
        if (progress == nullptr || !*progress || (*progress)(work.load() / total_work)) return true;
        cancelled = true;
        return false;
    };
    detail::run_parallel_jobs(to_solve.size(), options.threads, solve_leaf, report_progress);
    if (cancelled) return Status::error(Errc::cancelled, "RBF solve cancelled");
    for (const Status& failure : failures)
        if (!failure.ok()) return failure;
    // The caller reports only after its own jobs: the others' last ones complete the work.
    if (!to_solve.empty() && !report_progress()) return Status::error(Errc::cancelled, "RBF solve cancelled");
    counts.solved = to_solve.size();
    counts.bordered = static_cast<size_t>(std::count(bordered.begin(), bordered.end(), uint8_t{1}));
    for (const Leaf& leaf : pu.leaves_)
        if (leaf.factor) counts.factor_bytes += leaf.factor->memory_bytes();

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
