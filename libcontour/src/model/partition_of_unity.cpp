#include "partition_of_unity.hpp"

#include "../parallel_jobs.hpp"
#include "dense_rbf.hpp"
#include "id_table.hpp"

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
// border n k. The condition estimate and the residual check cost O(n^2) either way (a bordered
// factor shares its kept rows instead of copying them).
constexpr double kKernelEntryWork = 45;
double fresh_work(size_t members)
{
    const auto n = static_cast<double>(members);
    return n * n * n / 3 + kKernelEntryWork * n * n / 2;
}

// How a changed leaf gets from its kept factor to its new members.
struct BorderPlan {
    bool worth_it = false;
    std::vector<size_t> removed;     // positions in the kept factor, ascending
    std::vector<size_t> added;       // positions in the leaf's members
    std::vector<size_t> moved_from;  // positions in the kept factor, ascending: constraints moved...
    std::vector<size_t> moved_to;    // ...to these positions in the leaf's members
    size_t max_iterations = 0;       // of the moved system's conjugate gradients, within the fresh solve's work
    double work = 0;                 // estimated flops
};

// Conjugate gradients on moved constraints: an iteration solves with the factor and its transpose
// (2 n^2 flops) and applies the change (4 n k); setting up computes 2 n k kernel entries, the final
// check multiplies by both (2 n^2). The iterations planned for (the bench's moves take 3-16).
constexpr double kPlannedIterations = 12;
constexpr size_t kFewestIterations = 8;
// Anchor candidates this much thinner than the cell's points (the dense solver refuses candidates
// whose tetrahedron is ten times flatter than the points') are too flat to be offered alone.
constexpr double kFlatAnchors = 0.2;
// The moved system's largest residual, relative to the largest |value|: a fresh solve's rounding
// leaves about this much too, far below the 1e-6 an update must match a rebuild to.
constexpr double kMovedTolerance = 1e-9;

// Bordering k rows onto a factor of n, for a leaf of `fresh` constraints: the triangular solve,
// the Schur complement, its factor, and the new rows' kernel entries.
double border_work(double n, double k, double fresh)
{
    return n * n * k + n * k * k + k * k * k / 3 + kKernelEntryWork * fresh * k;
}

// An update's cell with a kept factor of `kept` rows, now of `members`, before its plan is made
// (by the solve itself, which knows what left and what moved): bordering on the rows beyond
// `kept`, and the iterations of moved constraints, which re-estimated normals bring to most.
double estimated_border_work(size_t kept, size_t members)
{
    const auto n = static_cast<double>(std::min(kept, members));
    const auto fresh = static_cast<double>(members);
    return border_work(n, fresh - n, fresh) + (2 * kPlannedIterations + 4) * fresh * fresh;
}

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

// cell: the leaf's constraints now (indices, ascending); members: their ids; index_of: id -> index.
BorderPlan plan_border(const PartitionOfUnity::KeptFactor& kept, const PartitionCell& cell,
                       const std::vector<uint64_t>& members, const IdTable& index_of,
                       std::span<const uint64_t> member_keys)
{
    BorderPlan plan;
    std::vector<size_t> gone, arrived;
    std::vector<uint8_t> stayed(members.size(), 0);  // per member: in the kept factor
    for (size_t i = 0; i < kept.ids.size(); ++i) {
        const int64_t index = index_of.find(kept.ids[i]);
        const auto at = index < 0 ? cell.members.end()
                                  : std::lower_bound(cell.members.begin(), cell.members.end(), static_cast<uint32_t>(index));
        if (at != cell.members.end() && *at == static_cast<uint32_t>(index)) {
            stayed[static_cast<size_t>(at - cell.members.begin())] = 1;
            continue;
        }
        if (kept.rbf.is_anchor(i)) return plan;  // the projection is built on it: solve afresh
        gone.push_back(i);
    }
    for (size_t i = 0; i < members.size(); ++i)
        if (!stayed[i]) arrived.push_back(i);
    // Pairs of a gone and an arrived constraint with the same key, unique on both sides, are moves.
    std::vector<std::pair<uint64_t, size_t>> gone_keys, arrived_keys;
    if (!kept.pair_keys.empty() && !member_keys.empty()) {
        for (size_t i : gone) gone_keys.emplace_back(kept.pair_keys[i], i);
        for (size_t i : arrived) arrived_keys.emplace_back(member_keys[i], i);
        std::sort(gone_keys.begin(), gone_keys.end());
        std::sort(arrived_keys.begin(), arrived_keys.end());
    }
    const auto unique_at = [](const std::vector<std::pair<uint64_t, size_t>>& list, size_t at) {
        return (at == 0 || list[at - 1].first != list[at].first) &&
               (at + 1 == list.size() || list[at + 1].first != list[at].first);
    };
    std::vector<uint8_t> moved_gone(kept.ids.size(), 0), moved_arrived(members.size(), 0);
    std::vector<std::pair<size_t, size_t>> moves;
    for (size_t a = 0, b = 0; a < gone_keys.size() && b < arrived_keys.size();) {
        if (gone_keys[a].first < arrived_keys[b].first) {
            ++a;
        } else if (arrived_keys[b].first < gone_keys[a].first) {
            ++b;
        } else {
            if (unique_at(gone_keys, a) && unique_at(arrived_keys, b)) {
                moves.emplace_back(gone_keys[a].second, arrived_keys[b].second);
                moved_gone[gone_keys[a].second] = 1;
                moved_arrived[arrived_keys[b].second] = 1;
            }
            ++a, ++b;
        }
    }
    std::sort(moves.begin(), moves.end());
    for (const auto& [from, to] : moves) plan.moved_from.push_back(from), plan.moved_to.push_back(to);
    for (size_t i : gone)
        if (!moved_gone[i]) plan.removed.push_back(i);
    for (size_t i : arrived)
        if (!moved_arrived[i]) plan.added.push_back(i);

    // Deleting row p of a factor of n rotates the n - p rows below it.
    double removal = 0;
    for (size_t p : plan.removed) {
        const auto below = static_cast<double>(kept.ids.size() - p);
        removal += 2 * below * below;
    }
    const auto k = static_cast<double>(plan.added.size());
    const double n = static_cast<double>(kept.ids.size() - plan.removed.size()), fresh = static_cast<double>(members.size());
    plan.work = removal + border_work(n, k, fresh);
    if (!plan.moved_from.empty()) {
        const auto m = static_cast<double>(plan.moved_from.size());
        const double setup = 2 * kKernelEntryWork * fresh * m + 4 * fresh * fresh;
        const double iteration = 2 * fresh * fresh + 4 * fresh * m;
        const double room = fresh_work(members.size()) - plan.work - setup;
        plan.max_iterations = room > 0 ? static_cast<size_t>(room / iteration) : 0;
        // Fewer than the moves usually take: the iterations would most likely be wasted.
        if (plan.max_iterations < kFewestIterations) return plan;
        plan.work += setup + iteration * std::min(kPlannedIterations, static_cast<double>(plan.max_iterations));
        // Once the leaf is bordered that is spent either way: iterating on stays cheaper than the fresh
        // solve that giving up falls back on until the iterations alone cost as much.
        plan.max_iterations = std::max(plan.max_iterations, static_cast<size_t>(fresh_work(members.size()) / iteration));
    }
    plan.worth_it = plan.work < fresh_work(members.size());
    return plan;
}

}  // namespace

Result<PartitionOfUnity> PartitionOfUnity::fit(std::span<const Vec3> points, std::span<const double> values,
                                               std::span<const uint64_t> ids, const Eigen::AlignedBox3d& domain,
                                               double coarsest, const SolveOptions& options,
                                               const PartitionOfUnity* previous, const ProgressFn* progress,
                                               FitStats* stats, std::span<const uint64_t> pair_keys)
{
    if (!pair_keys.empty() && pair_keys.size() != ids.size())
        return Status::error(Errc::internal, "pair keys and ids differ in number");
    const KdTree tree(points, options.threads);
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
    std::vector<std::shared_ptr<const KeptFactor>> kept_before;  // per job: the leaf's factor from `previous`, if any
    for (size_t c = 0; c < cells.size(); ++c) {
        const PartitionCell& cell = cells[c];
        Leaf leaf;
        leaf.key = cell.key;
        leaf.centre = cell.centre;
        leaf.radius = cell.support;
        leaf.reach = cell.reach;
        leaf.member_count = cell.members.size();

        std::shared_ptr<const KeptFactor> kept;
        if (previous != nullptr) {
            const auto& old = previous->leaves_;
            while (previous_at < old.size() && old[previous_at].key < cell.key) ++previous_at;
            if (previous_at < old.size() && old[previous_at].key == cell.key &&
                old[previous_at].radius == cell.support) {
                const Leaf& before = old[previous_at];
                const std::vector<uint32_t>& before_members = previous->partition_.leaves[previous_at].members;
                const auto same_id = [&](uint32_t a, uint32_t b) { return previous->ids_[a] == ids[b]; };
                if (before.reach == cell.reach && std::equal(before_members.begin(), before_members.end(),
                                                             cell.members.begin(), cell.members.end(), same_id)) {
                    leaf.fit = before.fit;
                    leaf.factor = before.factor;
                    leaf.rcond = before.rcond;
                } else {
                    kept = before.factor;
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
    const bool any_kept = std::any_of(kept_before.begin(), kept_before.end(), [](const auto& k) { return k != nullptr; });
    const IdTable index_of = any_kept ? IdTable(ids) : IdTable();
    // Each job plans its border itself, so that the plans need no parallel pass of their own; the
    // hand-out order and the progress go by an estimate: the border of the kept factor if its
    // constraints stayed and the rest came new, the fresh solve where that would cost less.
    std::vector<BorderPlan> plans(to_solve.size());
    std::vector<double> job_work(to_solve.size());
    double total_work = 0;
    for (size_t job = 0; job < to_solve.size(); ++job) {
        const size_t members = cells[to_solve[job]].members.size();
        job_work[job] = kept_before[job] != nullptr ? std::min(fresh_work(members),
                                                                 estimated_border_work(kept_before[job]->ids.size(), members))
                                                    : fresh_work(members);
        total_work += job_work[job];
    }
    std::vector<Status> failures(to_solve.size());
    std::vector<uint8_t> bordered(to_solve.size(), 0);
    std::vector<size_t> iterations(to_solve.size(), 0);  // of a moved solve; 0 for none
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
        std::shared_ptr<const KeptFactor> shared;  // the kept factor itself, when only moves changed the leaf
        std::optional<RbfTerms> moved_terms;
        if (kept_before[job] != nullptr) {
            std::vector<uint64_t> member_ids, member_keys;
            member_ids.reserve(cell.members.size());
            for (uint32_t m : cell.members) member_ids.push_back(ids[m]);
            if (!pair_keys.empty())
                for (uint32_t m : cell.members) member_keys.push_back(pair_keys[m]);
            plans[job] = plan_border(*kept_before[job], cell, member_ids, index_of, member_keys);
        }
        if (plans[job].worth_it) {
            // Bordering the kept factor, then solving the moved constraints on it; should either fail,
            // the fresh solve below has the last word.
            const BorderPlan& plan = plans[job];
            const KeptFactor& before = *kept_before[job];
            bool ok = true;
            if (plan.removed.empty() && plan.added.empty()) {
                shared = kept_before[job];
                // Nothing moved either (members the same, but not reused): the solve below gives the
                // leaf terms, which the kept factor no longer holds.
                ok = !plan.moved_from.empty();
            } else {
                std::vector<Vec3> new_points;
                std::vector<double> new_values;
                KeptFactor next;
                next.ids.reserve(cell.members.size());
                const bool keyed = !before.pair_keys.empty() && !pair_keys.empty();
                for (size_t i = 0, r = 0; i < before.ids.size(); ++i) {
                    if (r < plan.removed.size() && plan.removed[r] == i) {
                        ++r;
                    } else {
                        next.ids.push_back(before.ids[i]);
                        if (keyed) next.pair_keys.push_back(before.pair_keys[i]);
                    }
                }
                for (size_t a : plan.added) {
                    const uint32_t m = cell.members[a];
                    new_points.push_back(to_cell(m));
                    new_values.push_back(values[m]);
                    next.ids.push_back(ids[m]);
                    if (keyed) next.pair_keys.push_back(pair_keys[m]);
                }
                auto updated = before.rbf.updated(plan.removed, new_points, new_values, dense);
                if (updated.ok()) {
                    next.rbf = std::move(updated).value();
                    solved = std::move(next);
                } else {
                    ok = false;
                }
            }
            if (ok && !plan.moved_from.empty()) {
                // The moved constraints' positions in the bordered factor: removals close the gaps.
                std::vector<size_t> moved_at;
                std::vector<Vec3> moved_points;
                std::vector<double> moved_values;
                for (size_t q = 0, r = 0; q < plan.moved_from.size(); ++q) {
                    while (r < plan.removed.size() && plan.removed[r] < plan.moved_from[q]) ++r;
                    moved_at.push_back(plan.moved_from[q] - r);
                    const uint32_t m = cell.members[plan.moved_to[q]];
                    moved_points.push_back(to_cell(m));
                    moved_values.push_back(values[m]);
                }
                const DenseRbf& base = solved ? solved->rbf : before.rbf;
                DenseRbf::MovedOptions moved_options;
                moved_options.max_iterations = plan.max_iterations;
                moved_options.tolerance = kMovedTolerance;
                auto moved = base.solve_moved(moved_at, moved_points, moved_values, moved_options);
                if (moved.ok()) {
                    iterations[job] = moved->iterations;
                    moved_terms = std::move(moved->terms);
                } else {
                    ok = false;
                }
            }
            if (ok) {
                bordered[job] = 1;
            } else {
                solved.reset();
                shared.reset();
            }
        }
        if (!solved && !shared) {
            // Nearest first, anchors among the nearer half: the members a later update displaces are
            // the farthest (a nearer section takes their place), so deleting them from the end of the
            // factor costs little, and never touches an anchor. Anchors on the surface (value 0:
            // off-surface values are +-eps, never 0), which re-estimated normals do not move.
            const std::vector<uint32_t> by_distance = nearest_first(points, cell);
            // Where the nearer half's surface points are flat (one level's loop) the solver would take
            // its anchors among all points, off-surface ones included, and the next re-estimated
            // normals would move them: offer it the surface points of the nearer three quarters.
            std::vector<uint32_t> near_surface;
            for (size_t i = 0; 2 * i < by_distance.size(); ++i)
                if (values[by_distance[i]] == 0) near_surface.push_back(by_distance[i]);
            const double near_thickness = flatness(points, near_surface).thickness;
            const bool widen = near_thickness < kFlatAnchors * flatness(points, cell.members).thickness;
            std::vector<Vec3> local_points;
            std::vector<double> local_values;
            std::vector<uint8_t> near_on_surface(by_distance.size(), 0);
            std::vector<uint64_t> order, order_keys;
            local_points.reserve(by_distance.size());
            local_values.reserve(by_distance.size());
            order.reserve(by_distance.size());
            for (size_t i = 0; i < by_distance.size(); ++i) {
                const uint32_t m = by_distance[i];
                local_points.push_back(to_cell(m));
                local_values.push_back(values[m]);
                order.push_back(ids[m]);
                if (!pair_keys.empty()) order_keys.push_back(pair_keys[m]);
                near_on_surface[i] = (widen ? 4 * i < 3 * by_distance.size() : 2 * i < by_distance.size()) && values[m] == 0;
            }
            auto fitted = DenseRbf::fit(local_points, local_values, near_on_surface, dense);
            if (!fitted.ok()) {
                // The other jobs go on, so that the failure reported (the first in leaf order) does
                // not depend on the order in which the threads took them.
                failures[job] = fitted.status().with_context(describe(cell));
                return true;
            }
            solved = KeptFactor{std::move(fitted).value(), std::move(order), std::move(order_keys)};
        }
        // A moved solve's condition is its factor's (a nearby system): far worse would not have converged.
        leaf.rcond = solved ? solved->rbf.rcond() : shared->rbf.rcond();
        // The leaf holds the terms; the factor kept for the next update needs none (a bordered
        // factor's, where moves followed, are of the points before the move).
        RbfTerms terms = solved ? solved->rbf.take_terms() : RbfTerms{};
        leaf.fit = std::make_shared<const RbfTerms>(moved_terms ? std::move(*moved_terms) : std::move(terms));
        if (keep_factor[c])
            leaf.factor = solved ? std::make_shared<const KeptFactor>(std::move(*solved)) : std::move(shared);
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
    for (size_t job = 0; job < to_solve.size(); ++job)
        if (bordered[job] && !plans[job].moved_from.empty()) ++counts.moved, counts.iterations += iterations[job];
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
    std::vector<Pair> pairs, by_leaf;
    std::vector<uint32_t> leaf_start(leaves_.size() + 1), leaf_fill(leaves_.size());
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
        // Grouped by leaf with a counting sort: pairs arrive in point order and the sort is stable,
        // so each leaf's points stay ascending (the order, and so the rounding, a full sort gives).
        std::fill(leaf_start.begin(), leaf_start.end(), 0u);
        for (const Pair& pair : pairs) ++leaf_start[pair.leaf + 1];
        for (size_t l = 0; l < leaves_.size(); ++l) leaf_start[l + 1] += leaf_start[l];
        std::copy_n(leaf_start.begin(), leaves_.size(), leaf_fill.begin());
        by_leaf.resize(pairs.size());
        for (const Pair& pair : pairs) by_leaf[leaf_fill[pair.leaf]++] = pair;

        std::fill_n(sum.begin(), count, 0.0);
        std::fill_n(weight_sum.begin(), count, 0.0);
        for (size_t l = 0; l < leaves_.size(); ++l) {
            const size_t run = leaf_start[l], m = leaf_start[l + 1] - run;
            if (m == 0) continue;
            const Leaf& leaf = leaves_[l];
            x.resize(m), y.resize(m), z.resize(m), f.resize(m);
            for (size_t q = 0; q < m; ++q) {
                const Vec3 v = to_leaf(leaf, local[start + by_leaf[run + q].point]);
                x[q] = v.x(), y[q] = v.y(), z[q] = v.z();
            }
            evaluate_terms(*leaf.fit, x.data(), y.data(), z.data(), m, f.data());
            for (size_t q = 0; q < m; ++q) {
                const Pair& pair = by_leaf[run + q];
                sum[pair.point] += pair.weight * f[q];
                weight_sum[pair.point] += pair.weight;
            }
        }
        for (size_t p = 0; p < count; ++p)
            out[start + p] = weight_sum[p] > 0 ? sum[p] / weight_sum[p] : fallback_value(local[start + p]);
    }
}

}  // namespace contour::model_detail
