#include "narrow_band_sampler.hpp"

#include "cube_polygonizer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace contour::detail {
namespace {

// Sample the coarsest octree level on at least this many cells along the longest axis.
constexpr int64_t min_root_cells = 8;

struct Cell {
    int64_t i, j, k;
};

uint64_t key_of(const Cell& c) { return IsosurfaceGrid::node_key(c.i, c.j, c.k); }

// Node values by key, evaluated on demand in batches.
class NodeStore {
public:
    NodeStore(NodeEvaluator& evaluator, int64_t max_nodes) : evaluator_(evaluator), max_nodes_(max_nodes) {}

    void request(int64_t i, int64_t j, int64_t k)
    {
        const uint64_t key = IsosurfaceGrid::node_key(i, j, k);
        if (values_.try_emplace(key, 0.0).second) pending_.push_back(key);
    }
    // The nodes of `cell` (corner spacing `step`).
    void request_cell(const Cell& cell, int64_t step)
    {
        for (int c = 0; c < 8; ++c) request(cell.i + step * (c & 1), cell.j + step * ((c >> 1) & 1), cell.k + step * ((c >> 2) & 1));
    }

    Status evaluate_pending()
    {
        if (static_cast<int64_t>(values_.size()) > max_nodes_)
            return Status::error(Errc::out_of_memory, "marching cubes needs more than " + std::to_string(max_nodes_) +
                                                          " node values: use a larger cell size");
        std::vector<double> out(pending_.size());
        CT_RETURN_IF_ERROR(evaluator_.evaluate(pending_, out));
        for (size_t n = 0; n < pending_.size(); ++n) values_[pending_[n]] = out[n];
        pending_.clear();
        return Status::success();
    }

    // Whether the node was requested; its value is valid once evaluate_pending() has run.
    bool has(int64_t i, int64_t j, int64_t k) const { return values_.count(IsosurfaceGrid::node_key(i, j, k)) != 0; }
    double at(int64_t i, int64_t j, int64_t k) const
    {
        const auto found = values_.find(IsosurfaceGrid::node_key(i, j, k));
        assert(found != values_.end() && "a node was read before it was requested");
        return found->second;
    }

    std::array<double, 8> corners(const Cell& cell, int64_t step) const
    {
        return cell_corner_values(cell.i, cell.j, cell.k, step,
                                  [this](int64_t i, int64_t j, int64_t k) { return at(i, j, k); });
    }

private:
    NodeEvaluator& evaluator_;
    int64_t max_nodes_;
    std::unordered_map<uint64_t, double> values_;
    std::vector<uint64_t> pending_;
};

bool may_contain_surface(const std::array<double, 8>& corners, double radius_bound)
{
    if (has_sign_change(corners)) return true;
    double nearest = std::abs(corners[0]);
    for (double v : corners) nearest = std::min(nearest, std::abs(v));
    return nearest <= radius_bound;
}

bool inside_grid(const IsosurfaceGrid& grid, const Cell& cell)
{
    return cell.i >= 0 && cell.j >= 0 && cell.k >= 0 && cell.i < grid.cells[0] && cell.j < grid.cells[1] &&
           cell.k < grid.cells[2];
}

// The 27 nodes of a cell two fine cells wide, at offsets (x, y, z) in {0, 1, 2}^3.
struct Offset {
    int x, y, z;
};
bool is_corner(const Offset& o) { return o.x != 1 && o.y != 1 && o.z != 1; }
int corner_index(const Offset& o) { return o.x / 2 + 2 * (o.y / 2) + 4 * (o.z / 2); }

// The sign of an inner node of a double cell proven from its corners: a corner c with
// |f(c)| > L |x - c| forces x to c's side. 0: not proven.
int proven_sign(const Offset& x, const std::array<double, 8>& corners, double lipschitz, double cell_size)
{
    for (int c = 0; c < 8; ++c) {
        const double dx = x.x - 2 * (c & 1), dy = x.y - 2 * ((c >> 1) & 1), dz = x.z - 2 * ((c >> 2) & 1);
        const double value = corners[static_cast<size_t>(c)];
        if (std::abs(value) > lipschitz * std::sqrt(dx * dx + dy * dy + dz * dz) * cell_size) return is_inside(value) ? -1 : 1;
    }
    return 0;
}

// Is some inner node of the double cell not proven to lie on the corners' (common) side?
bool inner_node_may_flip(const std::array<double, 8>& corners, double lipschitz, double cell_size)
{
    const int side = is_inside(corners[0]) ? -1 : 1;
    for (int z = 0; z <= 2; ++z)
        for (int y = 0; y <= 2; ++y)
            for (int x = 0; x <= 2; ++x) {
                const Offset o{x, y, z};
                if (!is_corner(o) && proven_sign(o, corners, lipschitz, cell_size) != side) return true;
            }
    return false;
}

// The largest difference quotient along the coarsest level's edges between nodes where the
// field was evaluated: a lower bound of the true Lipschitz constant.
double estimate_lipschitz(const IsosurfaceGrid& grid, const NodeStore& store, const std::array<int64_t, 3>& nodes,
                          int64_t step)
{
    double largest = 0;
    const double length = static_cast<double>(step) * grid.cell_size;
    const auto evaluated = [&](int64_t i, int64_t j, int64_t k) {
        return grid.region_distance(grid.node_position(i, j, k)) <= 0;
    };
    for (int64_t k = 0; k < nodes[2]; ++k)
        for (int64_t j = 0; j < nodes[1]; ++j)
            for (int64_t i = 0; i < nodes[0]; ++i) {
                const int64_t a[3] = {i * step, j * step, k * step};
                if (!evaluated(a[0], a[1], a[2])) continue;
                const double here = store.at(a[0], a[1], a[2]);
                for (int axis = 0; axis < 3; ++axis) {
                    int64_t b[3] = {a[0], a[1], a[2]};
                    b[axis] += step;
                    if (b[axis] / step >= nodes[static_cast<size_t>(axis)] || !evaluated(b[0], b[1], b[2])) continue;
                    largest = std::max(largest, std::abs(store.at(b[0], b[1], b[2]) - here) / length);
                }
            }
    return largest;
}

// Step 2 above: from double cells to the fine crossing cells inside them.
Result<std::vector<Cell>> crossing_cells_of_double_cells(const IsosurfaceGrid& grid, const std::vector<Cell>& doubles,
                                                          double lipschitz, NodeStore& store, ProgressReporter& progress,
                                                          double begin, double end)
{
    const double middle = (begin + end) / 2;
    progress.begin_phase(begin, middle);
    const auto each_inner = [](auto&& visit) {
        for (int z = 0; z <= 2; ++z)
            for (int y = 0; y <= 2; ++y)
                for (int x = 0; x <= 2; ++x)
                    if (!is_corner({x, y, z})) visit(Offset{x, y, z});
    };
    for (const Cell& d : doubles) {
        const std::array<double, 8> corners = store.corners(d, 2);
        each_inner([&](const Offset& o) {
            if (proven_sign(o, corners, lipschitz, grid.cell_size) == 0) store.request(d.i + o.x, d.j + o.y, d.k + o.z);
        });
    }
    CT_RETURN_IF_ERROR(store.evaluate_pending());

    std::vector<Cell> crossing;
    for (const Cell& d : doubles) {
        const std::array<double, 8> corners = store.corners(d, 2);
        // Node signs: evaluated where known, else proven.
        int sign[3][3][3];
        for (int z = 0; z <= 2; ++z)
            for (int y = 0; y <= 2; ++y)
                for (int x = 0; x <= 2; ++x) {
                    const Offset o{x, y, z};
                    if (is_corner(o)) {
                        sign[z][y][x] = is_inside(corners[static_cast<size_t>(corner_index(o))]) ? -1 : 1;
                    } else if (store.has(d.i + x, d.j + y, d.k + z)) {
                        sign[z][y][x] = is_inside(store.at(d.i + x, d.j + y, d.k + z)) ? -1 : 1;
                    } else {
                        sign[z][y][x] = proven_sign(o, corners, lipschitz, grid.cell_size);
                    }
                }
        for (int c = 0; c < 8; ++c) {
            const int ox = c & 1, oy = (c >> 1) & 1, oz = (c >> 2) & 1;
            const Cell fine{d.i + ox, d.j + oy, d.k + oz};
            if (!inside_grid(grid, fine)) continue;
            bool negative = false, positive = false;
            for (int n = 0; n < 8; ++n) {
                const int s = sign[oz + ((n >> 2) & 1)][oy + ((n >> 1) & 1)][ox + (n & 1)];
                (s < 0 ? negative : positive) = true;
            }
            if (negative && positive) crossing.push_back(fine);
        }
    }
    // Requested only now: a requested node reads as known before it is evaluated.
    progress.begin_phase(middle, end);
    for (const Cell& fine : crossing) store.request_cell(fine, 1);
    CT_RETURN_IF_ERROR(store.evaluate_pending());
    // A proven sign the evaluation contradicts (L too small) is caught by the walk.
    std::erase_if(crossing, [&](const Cell& c) { return !has_sign_change(store.corners(c, 1)); });
    return crossing;
}

// Step 3 above. Returns how many cells the walk added to `crossing`.
Result<int64_t> follow_surface(const IsosurfaceGrid& grid, NodeStore& store, std::vector<Cell>& crossing)
{
    std::unordered_set<uint64_t> known;
    known.reserve(crossing.size() * 2);
    for (const Cell& cell : crossing) known.insert(key_of(cell));
    std::vector<Cell> frontier = crossing;
    int64_t added = 0;
    while (!frontier.empty()) {
        std::vector<Cell> found;
        for (const Cell& cell : frontier) {
            const std::array<double, 8> v = store.corners(cell, 1);
            for (int axis = 0; axis < 3; ++axis)
                for (int side = 0; side < 2; ++side) {
                    bool any_inside = false, any_outside = false;
                    for (int c = 0; c < 8; ++c)
                        if (((c >> axis) & 1) == side) (is_inside(v[static_cast<size_t>(c)]) ? any_inside : any_outside) = true;
                    if (!any_inside || !any_outside) continue;
                    Cell next = cell;
                    (axis == 0 ? next.i : axis == 1 ? next.j : next.k) += side == 1 ? 1 : -1;
                    if (!inside_grid(grid, next) || !known.insert(key_of(next)).second) continue;
                    store.request_cell(next, 1);
                    found.push_back(next);
                }
        }
        CT_RETURN_IF_ERROR(store.evaluate_pending());
        added += static_cast<int64_t>(found.size());
        crossing.insert(crossing.end(), found.begin(), found.end());
        frontier = std::move(found);
    }
    return added;
}

}  // namespace

Result<NarrowBandResult> sample_narrow_band(const IsosurfaceGrid& grid, const NarrowBandSettings& settings,
                                            NodeEvaluator& evaluator, ProgressReporter& progress,
                                            IsosurfaceBuilder& builder)
{
    NodeStore store(evaluator, settings.max_nodes);
    const int64_t longest = std::max({grid.cells[0], grid.cells[1], grid.cells[2]});
    int levels = 0;
    while ((longest >> (levels + 1)) >= min_root_cells) ++levels;
    const int64_t root_step = int64_t{1} << levels;
    const double phases = levels + 3.0;  // the root, each refinement, the walk, polygonizing
    const auto begin_phase = [&](double index) { progress.begin_phase(index / phases, (index + 1) / phases); };

    // The coarsest level, sampled everywhere.
    begin_phase(0);
    std::array<int64_t, 3> root_nodes{};
    for (size_t a = 0; a < 3; ++a) root_nodes[a] = (grid.cells[a] + root_step - 1) / root_step + 1;
    for (int64_t k = 0; k < root_nodes[2]; ++k)
        for (int64_t j = 0; j < root_nodes[1]; ++j)
            for (int64_t i = 0; i < root_nodes[0]; ++i) store.request(i * root_step, j * root_step, k * root_step);
    CT_RETURN_IF_ERROR(store.evaluate_pending());

    NarrowBandResult result;
    const double estimated = estimate_lipschitz(grid, store, root_nodes, root_step) * settings.lipschitz_safety;
    // Clipping to the region takes the max with a 1-Lipschitz distance.
    result.lipschitz = std::max(1.0, settings.lipschitz > 0 ? settings.lipschitz : estimated);
    const double half_diagonal = std::sqrt(3.0) / 2 * grid.cell_size;
    // Whether a cell of `step` fine cells whose corners are known needs refining.
    const auto keep = [&](const Cell& cell, int64_t step) {
        const std::array<double, 8> corners = store.corners(cell, step);
        if (step == 1) return has_sign_change(corners);
        if (step == 2) return has_sign_change(corners) || inner_node_may_flip(corners, result.lipschitz, grid.cell_size);
        return may_contain_surface(corners, result.lipschitz * half_diagonal * static_cast<double>(step));
    };

    std::vector<Cell> candidates;
    for (int64_t k = 0; k + 1 < root_nodes[2]; ++k)
        for (int64_t j = 0; j + 1 < root_nodes[1]; ++j)
            for (int64_t i = 0; i + 1 < root_nodes[0]; ++i) {
                const Cell cell{i * root_step, j * root_step, k * root_step};
                if ((root_step > 1 || inside_grid(grid, cell)) && keep(cell, root_step)) candidates.push_back(cell);
            }

    // Step 1: halve the cells down to double cells, one batch of field values per level.
    for (int64_t step = root_step / 2; step >= 2; step /= 2) {
        begin_phase(static_cast<double>(levels) - std::log2(static_cast<double>(step)));
        std::vector<Cell> children;
        children.reserve(candidates.size() * 4);
        for (const Cell& parent : candidates)
            for (int c = 0; c < 8; ++c) {
                const Cell child{parent.i + step * (c & 1), parent.j + step * ((c >> 1) & 1), parent.k + step * ((c >> 2) & 1)};
                if (!inside_grid(grid, child)) continue;
                store.request_cell(child, step);
                children.push_back(child);
            }
        CT_RETURN_IF_ERROR(store.evaluate_pending());
        candidates.clear();
        for (const Cell& child : children)
            if (keep(child, step)) candidates.push_back(child);
    }
    // Step 2 (a grid too small for an octree starts at the fine cells).
    if (levels > 0) {
        CT_ASSIGN_OR_RETURN(candidates, crossing_cells_of_double_cells(grid, candidates, result.lipschitz, store, progress,
                                                                       levels / phases, (levels + 1) / phases));
    }

    begin_phase(levels + 1);
    CT_ASSIGN_OR_RETURN(result.followed_cells, follow_surface(grid, store, candidates));

    begin_phase(levels + 2);
    std::sort(candidates.begin(), candidates.end(), [](const Cell& a, const Cell& b) { return key_of(a) < key_of(b); });
    for (const Cell& cell : candidates) builder.add_cell(cell.i, cell.j, cell.k, store.corners(cell, 1));
    result.crossing_cells = static_cast<int64_t>(candidates.size());
    CT_RETURN_IF_ERROR(progress.report(1.0));
    return result;
}

}  // namespace contour::detail
