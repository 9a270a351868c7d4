#include "contour/model/rbf_model.hpp"

#include "../parallel_jobs.hpp"
#include "constraint_sampling.hpp"
#include "dense_rbf.hpp"
#include "partition_of_unity.hpp"
#include "rbf_terms.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>

namespace contour {

using model_detail::DenseRbf;
using model_detail::PartitionOfUnity;

struct RbfModel::State {
    ModelOptions options;  // without the progress callback: that belongs to one call
    ModelFrame frame;
    std::vector<OrientedPolyline> polylines;
    ConstraintSet constraints;
    // How they were made: polylines appended later need only their own samples (append_constraints).
    std::optional<model_detail::SampledConstraints> sampled;
    std::vector<uint64_t> ids;  // per constraint; equal ids mean the same constraint across updates
    uint64_t next_id = 1;
    Eigen::AlignedBox3d local_bounds, world_bounds;
    std::optional<DenseRbf> dense;
    std::vector<uint64_t> dense_order;  // the id of each of dense's points
    std::optional<PartitionOfUnity> partition;
    ModelStats stats;
};

namespace {

// Evaluation converts to local coordinates in chunks of this many points.
constexpr size_t kChunk = 1024;

Status validate_options(const ModelOptions& options)
{
    if (!std::isfinite(options.bounds_padding) || options.bounds_padding < 0)
        return Status::error(Errc::invalid_argument, "bounds_padding must be finite and >= 0");
    const SolveOptions& solve = options.solve;
    if (solve.kernel != RbfKernel::cubic && solve.kernel != RbfKernel::linear)
        return Status::error(Errc::invalid_argument, "unknown RBF kernel");
    if (solve.solver != RbfSolver::automatic && solve.solver != RbfSolver::dense &&
        solve.solver != RbfSolver::partition_of_unity)
        return Status::error(Errc::invalid_argument, "unknown RBF solver");
    if (solve.dense_limit < 4) return Status::error(Errc::invalid_argument, "dense_limit must be at least 4");
    if (!(solve.min_rcond >= 0 && solve.min_rcond < 1))
        return Status::error(Errc::invalid_argument, "min_rcond must lie in [0, 1)");
    CT_RETURN_IF_ERROR(model_detail::validate_partition_options(solve.partition));
    if (options.frame) {
        const ModelFrame& f = *options.frame;
        if (!(f.coarsest_cell > 0) || !std::isfinite(f.coarsest_cell))
            return Status::error(Errc::invalid_argument, "model frame has a non-positive coarsest cell");
    }
    return Status::success();
}

RbfSolver choose_solver(const SolveOptions& options, size_t constraints)
{
    if (options.solver != RbfSolver::automatic) return options.solver;
    return constraints <= std::min(options.automatic_dense_max, options.dense_limit) ? RbfSolver::dense
                                                                                     : RbfSolver::partition_of_unity;
}

// Constraints this close count as the same. Re-estimated normals come back rounded differently
// where nothing changed (another origin, another order of sums); keeping the solved constraint
// then moves the field by about this much, far below the 1e-6 an update must match a rebuild to.
struct MatchTolerance {
    double position = 0;  // local units
    double value = 0;     // metres
};

MatchTolerance match_tolerance(const ModelFrame& frame)
{
    constexpr double kRelative = 1e-12;  // of the model's size (its coarsest cell)
    return {kRelative * frame.coarsest_cell * frame.scale, kRelative * frame.coarsest_cell};
}

bool same_constraint(const Constraint& a, const Constraint& b, const MatchTolerance& tolerance)
{
    return a.key == b.key && std::abs(a.value - b.value) <= tolerance.value &&
           (a.position - b.position).cwiseAbs().maxCoeff() <= tolerance.position;
}

// Ids for the new constraints: an unchanged constraint keeps its id, and its solved position and
// value replace the new ones (so that rounding never accumulates); anything else gets a fresh id.
std::vector<uint64_t> assign_ids(std::vector<Constraint>& next, const std::vector<Constraint>& previous,
                                 const std::vector<uint64_t>& previous_ids, const MatchTolerance& tolerance,
                                 uint64_t& next_id)
{
    std::vector<size_t> by_key(previous.size());
    for (size_t i = 0; i < by_key.size(); ++i) by_key[i] = i;
    const auto by_key_order = [&](size_t a, size_t b) { return previous[a].key < previous[b].key; };
    // Polylines with ascending ids give constraints in key order already.
    if (!std::is_sorted(by_key.begin(), by_key.end(), by_key_order)) std::sort(by_key.begin(), by_key.end(), by_key_order);
    std::vector<uint64_t> ids(next.size());
    // The constraints of the polylines kept come in the order they had: the one after the last
    // match is tried before a search.
    auto hint = by_key.begin();
    for (size_t i = 0; i < next.size(); ++i) {
        auto it = hint;
        if (it == by_key.end() || !(previous[*it].key == next[i].key))
            it = std::lower_bound(by_key.begin(), by_key.end(), next[i].key,
                                  [&](size_t p, const ConstraintKey& key) { return previous[p].key < key; });
        const bool kept = it != by_key.end() && same_constraint(previous[*it], next[i], tolerance);
        if (kept) next[i] = previous[*it], hint = it + 1;
        ids[i] = kept ? previous_ids[*it] : next_id++;
    }
    return ids;
}

Eigen::AlignedBox3d padded_box(const std::vector<Constraint>& constraints, double padding)
{
    Eigen::AlignedBox3d box;
    for (const Constraint& c : constraints) box.extend(c.position);
    const double margin = padding * box.diagonal().norm();
    box.min().array() -= margin;
    box.max().array() += margin;
    return box;
}

// Whether `next` is `before` with polylines appended and, perhaps, new normals (the vertices the
// same): what append_constraints makes constraints for at the cost of what changed. `renormalled`
// gets a flag per earlier polyline whose normals differ.
bool appended_or_renormalled(const std::vector<OrientedPolyline>& before, const std::vector<OrientedPolyline>& next,
                   std::vector<uint8_t>& renormalled)
{
    if (next.size() < before.size()) return false;
    renormalled.assign(before.size(), 0);
    for (size_t i = 0; i < before.size(); ++i) {
        const Polyline3 &a = before[i].line, &b = next[i].line;
        if (a.id != b.id || a.closed != b.closed || a.points != b.points) return false;
        renormalled[i] = before[i].normals != next[i].normals;
    }
    return true;
}

DenseRbf::Options dense_options(const SolveOptions& solve, const ProgressFn* progress)
{
    DenseRbf::Options options;
    options.kernel = solve.kernel;
    options.max_points = solve.dense_limit;
    options.min_rcond = solve.min_rcond;
    options.progress = progress;
    return options;
}

}  // namespace

Status RbfModel::solve(std::vector<OrientedPolyline> polylines, bool incremental, const ProgressFn* progress)
{
    State& state = *state_;
    std::vector<uint8_t> renormalled;
    CT_ASSIGN_OR_RETURN(model_detail::SampledConstraints sampled,
                        incremental && state.sampled && appended_or_renormalled(state.polylines, polylines, renormalled)
                            ? model_detail::append_constraints(*state.sampled, polylines, state.frame, renormalled)
                            : model_detail::sample_constraints(polylines, state.frame));
    ConstraintSet set = sampled.set;
    uint64_t next_id = state.next_id;
    const MatchTolerance tolerance = match_tolerance(state.frame);
    std::vector<uint64_t> ids =
        incremental ? assign_ids(set.constraints, state.constraints.constraints, state.ids, tolerance, next_id)
                    : assign_ids(set.constraints, {}, {}, tolerance, next_id);
    const std::vector<Constraint>& constraints = set.constraints;
    const Eigen::AlignedBox3d local_bounds = padded_box(constraints, state.options.bounds_padding);
    const SolveOptions& solve = state.options.solve;
    const RbfSolver solver = choose_solver(solve, constraints.size());

    UpdateStats update;
    size_t factor_bytes = 0;
    std::vector<Vec3> points(constraints.size());
    std::vector<double> values(constraints.size());
    for (size_t i = 0; i < constraints.size(); ++i)
        points[i] = constraints[i].position, values[i] = constraints[i].value;

    std::optional<DenseRbf> dense;
    std::vector<uint64_t> dense_order;
    std::optional<PartitionOfUnity> partition;
    if (solver == RbfSolver::dense) {
        const DenseRbf::Options options = dense_options(solve, progress);
        bool bordered = incremental && state.dense.has_value();
        std::vector<size_t> removed, added;
        if (bordered) {
            const std::unordered_set<uint64_t> now(ids.begin(), ids.end());
            const std::unordered_set<uint64_t> before(state.dense_order.begin(), state.dense_order.end());
            for (size_t i = 0; i < state.dense_order.size(); ++i)
                if (!now.count(state.dense_order[i])) removed.push_back(i);
            for (size_t i = 0; i < ids.size(); ++i)
                if (!before.count(ids[i])) added.push_back(i);
            // Past half the system a fresh factorisation is cheaper than rank updates and bordering.
            bordered =
                2 * (removed.size() + added.size()) <= constraints.size() &&
                std::none_of(removed.begin(), removed.end(), [&](size_t i) { return state.dense->is_anchor(i); });
        }
        if (bordered) {
            std::vector<Vec3> new_points;
            std::vector<double> new_values;
            for (size_t i : added) new_points.push_back(points[i]), new_values.push_back(values[i]);
            dense_order = state.dense_order;
            if (!removed.empty()) {
                // Rank updates change the factor in place: updated() works on a copy, so that failure
                // leaves the model as it was.
                CT_ASSIGN_OR_RETURN(DenseRbf next, state.dense->updated(removed, new_points, new_values, options));
                dense = std::move(next);
                for (auto it = removed.rbegin(); it != removed.rend(); ++it)
                    dense_order.erase(dense_order.begin() + static_cast<std::ptrdiff_t>(*it));
            } else {
                // Bordering rolls itself back on failure: no copy needed.
                CT_RETURN_IF_ERROR(state.dense->append(new_points, new_values, options));
                dense = std::move(state.dense);
                state.dense.reset();
            }
            for (size_t i : added) dense_order.push_back(ids[i]);
            update.incremental = true;
            update.constraints_added = added.size();
            update.constraints_removed = removed.size();
        } else {
            std::vector<uint8_t> on_surface(constraints.size());
            for (size_t i = 0; i < constraints.size(); ++i)
                on_surface[i] = constraints[i].key.kind == ConstraintKind::on_surface;
            CT_ASSIGN_OR_RETURN(DenseRbf fitted, DenseRbf::fit(points, values, on_surface, options));
            dense = std::move(fitted);
            dense_order = ids;
            update.constraints_added = constraints.size();
            update.constraints_removed = state.constraints.constraints.size();
        }
    } else {
        const PartitionOfUnity* previous = incremental && state.partition ? &*state.partition : nullptr;
        PartitionOfUnity::FitStats fit_stats;
        // A constraint's key says which sample it belongs to: an off-surface point whose normal
        // turned keeps its key and gets a new id, so a cell may solve it as moved.
        std::vector<uint64_t> pair_keys(constraints.size());
        for (size_t i = 0; i < constraints.size(); ++i) {
            const ConstraintKey& key = constraints[i].key;
            pair_keys[i] = static_cast<uint64_t>(key.polyline_id) * 0x9E3779B97F4A7C15ull ^
                           (static_cast<uint64_t>(key.sample) << 2 | static_cast<uint64_t>(key.kind));
        }
        CT_ASSIGN_OR_RETURN(
            PartitionOfUnity fitted,
            PartitionOfUnity::fit(points, values, ids, local_bounds, state.frame.coarsest_cell * state.frame.scale,
                                  solve, previous, progress, &fit_stats, pair_keys));
        partition = std::move(fitted);
        update.incremental = fit_stats.reused > 0;
        update.cells_solved = fit_stats.solved;
        update.cells_reused = fit_stats.reused;
        update.cells_bordered = fit_stats.bordered;
        update.cells_moved = fit_stats.moved;
        update.moved_iterations = fit_stats.iterations;
        factor_bytes = fit_stats.factor_bytes;
        // An id below state.next_id is one the model held (assign_ids numbers new constraints from it).
        const uint64_t first_new = incremental ? state.next_id : 0;
        update.constraints_added =
            static_cast<size_t>(std::count_if(ids.begin(), ids.end(), [&](uint64_t id) { return id >= first_new; }));
        update.constraints_removed = state.ids.size() - (ids.size() - update.constraints_added);
    }

    // Everything succeeded: commit.
    ModelStats stats;
    stats.solver = solver;
    stats.polylines = polylines.size();
    stats.constraints = constraints.size();
    stats.on_surface =
        static_cast<size_t>(std::count_if(constraints.begin(), constraints.end(), [](const Constraint& c) {
            return c.key.kind == ConstraintKind::on_surface;
        }));
    stats.constraint_stats = set.stats;
    if (dense) {
        stats.rcond = dense->rcond();
        stats.largest_cell = constraints.size();
        stats.mean_cell = static_cast<double>(constraints.size());
    } else {
        stats.rcond = 1;
        stats.cells = partition->leaves().size();
        double total = 0;
        for (const auto& leaf : partition->leaves()) {
            stats.largest_cell = std::max(stats.largest_cell, leaf.member_count);
            stats.rcond = std::min(stats.rcond, leaf.rcond);
            total += static_cast<double>(leaf.member_count);
        }
        stats.mean_cell = total / static_cast<double>(std::max<size_t>(1, stats.cells));
    }
    stats.last_update = update;
    stats.factor_bytes = dense ? dense->memory_bytes() : factor_bytes;

    state.polylines = std::move(polylines);
    state.constraints = std::move(set);
    state.sampled = std::move(sampled);
    state.ids = std::move(ids);
    state.next_id = next_id;
    state.local_bounds = local_bounds;
    state.world_bounds =
        Eigen::AlignedBox3d(state.frame.to_world(local_bounds.min()), state.frame.to_world(local_bounds.max()));
    state.dense = std::move(dense);
    state.dense_order = std::move(dense_order);
    state.partition = std::move(partition);
    state.stats = stats;
    return Status::success();
}

RbfModel::RbfModel(std::unique_ptr<State> state) : state_(std::move(state)) {}
RbfModel::RbfModel(RbfModel&&) noexcept = default;
RbfModel& RbfModel::operator=(RbfModel&&) noexcept = default;
RbfModel::~RbfModel() = default;

Result<RbfModel> RbfModel::build(std::span<const OrientedPolyline> polylines, const ModelOptions& options)
{
    CT_RETURN_IF_ERROR(validate_options(options));
    auto state = std::make_unique<State>();
    state->options = options;
    state->options.solve.progress = nullptr;
    if (options.frame) {
        state->frame = *options.frame;
    } else {
        CT_ASSIGN_OR_RETURN(state->frame, make_model_frame(polylines, options.constraints));
    }
    const ProgressFn* progress = options.solve.progress ? &options.solve.progress : nullptr;
    RbfModel model(std::move(state));
    CT_RETURN_IF_ERROR(model.solve({polylines.begin(), polylines.end()}, false, progress));
    return model;
}

Status RbfModel::add_polylines(std::span<const OrientedPolyline> polylines, const ProgressFn& progress)
{
    std::unordered_set<int64_t> ids;
    for (const OrientedPolyline& p : state_->polylines) ids.insert(p.line.id);
    for (const OrientedPolyline& p : polylines)
        if (ids.count(p.line.id))
            return Status::error(Errc::invalid_argument,
                                 "polyline id " + std::to_string(p.line.id) + " is already in the model");
    std::vector<OrientedPolyline> next = state_->polylines;
    next.insert(next.end(), polylines.begin(), polylines.end());
    return solve(std::move(next), true, progress ? &progress : nullptr);
}

Status RbfModel::set_normals(int64_t polyline_id, std::span<const Vec3> normals, const ProgressFn& progress)
{
    std::vector<OrientedPolyline> next = state_->polylines;
    const auto it =
        std::find_if(next.begin(), next.end(), [&](const OrientedPolyline& p) { return p.line.id == polyline_id; });
    if (it == next.end())
        return Status::error(Errc::not_found, "polyline " + std::to_string(polyline_id) + " is not in the model");
    if (normals.size() != it->line.points.size())
        return Status::error(Errc::invalid_argument, "polyline " + std::to_string(polyline_id) + " has " +
                                                         std::to_string(it->line.points.size()) + " vertices but " +
                                                         std::to_string(normals.size()) + " normals were given");
    it->normals.assign(normals.begin(), normals.end());
    return solve(std::move(next), true, progress ? &progress : nullptr);
}

Status RbfModel::remove_polyline(int64_t polyline_id, const ProgressFn& progress)
{
    std::vector<OrientedPolyline> next = state_->polylines;
    const auto it =
        std::find_if(next.begin(), next.end(), [&](const OrientedPolyline& p) { return p.line.id == polyline_id; });
    if (it == next.end())
        return Status::error(Errc::not_found, "polyline " + std::to_string(polyline_id) + " is not in the model");
    next.erase(it);
    return solve(std::move(next), true, progress ? &progress : nullptr);
}

Status RbfModel::replace_polylines(std::span<const OrientedPolyline> polylines, const ProgressFn& progress)
{
    return solve({polylines.begin(), polylines.end()}, true, progress ? &progress : nullptr);
}

double RbfModel::value(const Vec3& point) const
{
    const Vec3 local = state_->frame.to_local(point);
    if (state_->dense) return model_detail::evaluate_terms(state_->dense->terms(), local);
    return state_->partition->value(local);
}

void RbfModel::values(std::span<const Vec3> points, std::span<double> out) const
{
    assert(points.size() == out.size());
    const size_t count = std::min(points.size(), out.size());
    // Each chunk of points is independent of the others and of the split: the same values come
    // out bit for bit whatever the thread count.
    const size_t chunks = (count + kChunk - 1) / kChunk;
    detail::run_parallel_jobs(chunks, state_->options.solve.threads, [&](size_t chunk) {
        const size_t start = chunk * kChunk;
        const size_t m = std::min(kChunk, count - start);
        std::vector<Vec3> local;
        std::vector<double> x, y, z;
        if (state_->dense) {
            x.resize(m), y.resize(m), z.resize(m);
            for (size_t i = 0; i < m; ++i) {
                const Vec3 p = state_->frame.to_local(points[start + i]);
                x[i] = p.x(), y[i] = p.y(), z[i] = p.z();
            }
            model_detail::evaluate_terms(state_->dense->terms(), x.data(), y.data(), z.data(), m, out.data() + start);
        } else {
            local.resize(m);
            for (size_t i = 0; i < m; ++i) local[i] = state_->frame.to_local(points[start + i]);
            state_->partition->values(local, out.subspan(start, m));
        }
        return true;
    });
}

Eigen::AlignedBox3d RbfModel::bounds() const
{
    return state_->world_bounds;
}
const ModelFrame& RbfModel::frame() const
{
    return state_->frame;
}
std::span<const OrientedPolyline> RbfModel::polylines() const
{
    return state_->polylines;
}
std::span<const Constraint> RbfModel::constraints() const
{
    return state_->constraints.constraints;
}
const ModelStats& RbfModel::stats() const
{
    return state_->stats;
}

}  // namespace contour
