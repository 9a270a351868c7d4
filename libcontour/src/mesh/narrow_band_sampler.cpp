#include "narrow_band_sampler.hpp"

#include "cube_polygonizer.hpp"
#include "node_table.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <vector>

namespace contour::detail {
namespace {

// Sample the coarsest octree level on at least this many cells along the longest axis.
constexpr int64_t min_root_cells = 8;

struct Cell {
    int64_t i, j, k;
};

uint64_t key_of(const Cell& c) { return IsosurfaceGrid::node_key(c.i, c.j, c.k); }

// Node values by grid index, evaluated on demand in batches. Nodes on the lattice of every
// fourth node (all the octree's coarse levels use) sit in a flat table, the others in bricks:
// a brick for one coarse node would be mostly empty.
class NodeStore {
public:
    NodeStore(NodeEvaluator& evaluator, int64_t max_nodes, size_t max_bytes)
        : evaluator_(evaluator), max_nodes_(max_nodes), max_bytes_(max_bytes)
    {
    }

    void request(int64_t i, int64_t j, int64_t k)
    {
        if (bytes() > max_bytes_) return;  // evaluate_pending() reports it
        const bool inserted = coarse(i, j, k) ? coarse_.insert(IsosurfaceGrid::node_key(i, j, k), 0.0).second
                                              : fine_.insert(i, j, k);
        if (inserted) pending_.push_back(IsosurfaceGrid::node_key(i, j, k));
    }
    // The nodes of `cell` (corner spacing `step`).
    void request_cell(const Cell& cell, int64_t step)
    {
        for (int c = 0; c < 8; ++c) request(cell.i + step * (c & 1), cell.j + step * ((c >> 1) & 1), cell.k + step * ((c >> 2) & 1));
    }

    Status evaluate_pending()
    {
        if (static_cast<int64_t>(coarse_.size() + fine_.size()) > max_nodes_ || bytes() > max_bytes_)
            return Status::error(Errc::out_of_memory, "marching cubes needs more than " + std::to_string(max_nodes_) +
                                                          " node values or " + std::to_string(max_bytes_ >> 20) +
                                                          " MiB: use a larger cell size");
        std::vector<double> out(pending_.size());
        CT_RETURN_IF_ERROR(evaluator_.evaluate(pending_, out));
        for (size_t n = 0; n < pending_.size(); ++n) {
            const std::array<int64_t, 3> index = IsosurfaceGrid::node_index(pending_[n]);
            *find(index[0], index[1], index[2]) = out[n];
        }
        pending_.clear();
        return Status::success();
    }

    // The value of a requested node (valid once evaluate_pending() has run), or nullptr.
    double* find(int64_t i, int64_t j, int64_t k)
    {
        return coarse(i, j, k) ? coarse_.find(IsosurfaceGrid::node_key(i, j, k)) : fine_.find(i, j, k);
    }
    double at(int64_t i, int64_t j, int64_t k)
    {
        const double* found = find(i, j, k);
        assert(found != nullptr && "a node was read before it was requested");
        return *found;
    }

    std::array<double, 8> corners(const Cell& cell, int64_t step)
    {
        return cell_corner_values(cell.i, cell.j, cell.k, step,
                                  [this](int64_t i, int64_t j, int64_t k) { return at(i, j, k); });
    }

private:
    static bool coarse(int64_t i, int64_t j, int64_t k) { return ((i | j | k) & 3) == 0; }
    size_t bytes() const { return coarse_.bytes() + fine_.bytes() + pending_.capacity() * sizeof(uint64_t); }

    NodeEvaluator& evaluator_;
    int64_t max_nodes_;
    size_t max_bytes_;
    FlatTable<double> coarse_;
    NodeBricks fine_;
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

// The 19 nodes inside a cell two fine cells wide that are not its corners, at offsets in
// {0, 1, 2}^3, with their distances (in fine cells) to the 8 corners, computed once.
struct InnerNodes {
    std::array<std::array<int, 3>, 19> offset{};
    std::array<std::array<double, 8>, 19> distance{};
};

const InnerNodes& inner_nodes()
{
    static const InnerNodes nodes = [] {
        InnerNodes n;
        size_t at = 0;
        for (int z = 0; z <= 2; ++z)
            for (int y = 0; y <= 2; ++y)
                for (int x = 0; x <= 2; ++x) {
                    if (x != 1 && y != 1 && z != 1) continue;  // a corner
                    n.offset[at] = {x, y, z};
                    for (int c = 0; c < 8; ++c) {
                        const double dx = x - 2 * (c & 1), dy = y - 2 * ((c >> 1) & 1), dz = z - 2 * ((c >> 2) & 1);
                        n.distance[at][static_cast<size_t>(c)] = std::sqrt(dx * dx + dy * dy + dz * dz);
                    }
                    ++at;
                }
        return n;
    }();
    return nodes;
}

// The sign of inner node `n` proven from the corners: a corner c with |f(c)| > L |x - c|
// forces x to c's side. 0: not proven. `reach` is L times the fine cell size.
int proven_sign(size_t n, const std::array<double, 8>& corners, double reach)
{
    const std::array<double, 8>& distance = inner_nodes().distance[n];
    for (size_t c = 0; c < 8; ++c)
        if (std::abs(corners[c]) > reach * distance[c]) return is_inside(corners[c]) ? -1 : 1;
    return 0;
}

// Is some inner node of the double cell not proven to lie on the corners' (common) side?
bool inner_node_may_flip(const std::array<double, 8>& corners, double reach)
{
    const int side = is_inside(corners[0]) ? -1 : 1;
    for (size_t n = 0; n < 19; ++n)
        if (proven_sign(n, corners, reach) != side) return true;
    return false;
}

// The 27 nodes of a cell's 3 x 3 x 3 lattice (its children's corners), index x + 3 y + 9 z,
// with their distances to the cell's 8 corners in units of the lattice step.
using LatticeDistances = std::array<std::array<double, 8>, 27>;

size_t lattice_index(int x, int y, int z) { return static_cast<size_t>(x + 3 * y + 9 * z); }

const LatticeDistances& lattice_distances()
{
    static const LatticeDistances distances = [] {
        LatticeDistances d{};
        for (int z = 0; z <= 2; ++z)
            for (int y = 0; y <= 2; ++y)
                for (int x = 0; x <= 2; ++x)
                    for (int c = 0; c < 8; ++c) {
                        const double dx = x - 2 * (c & 1), dy = y - 2 * ((c >> 1) & 1), dz = z - 2 * ((c >> 2) & 1);
                        d[lattice_index(x, y, z)][static_cast<size_t>(c)] = std::sqrt(dx * dx + dy * dy + dz * dz);
                    }
        return d;
    }();
    return distances;
}

// A stand-in for f at a lattice node: the corner bound max_c |f(c)| - reach * distance, with
// c's sign; 0 when no corner proves a sign. |stand-in| <= |f| and the signs agree, so a cell
// the keep test rejects on stand-ins it rejects on values (with a true Lipschitz bound).
double lattice_bound(const std::array<double, 8>& corners, const std::array<double, 8>& distance, double reach)
{
    double best = 0;
    for (size_t c = 0; c < 8; ++c) {
        const double margin = std::abs(corners[c]) - reach * distance[c];
        if (margin > std::abs(best)) best = is_inside(corners[c]) ? -margin : margin;
    }
    return best;
}

// The largest difference quotient along the coarsest level's edges between nodes where the
// field was evaluated: a lower bound of the true Lipschitz constant.
double estimate_lipschitz(const IsosurfaceGrid& grid, NodeStore& store, const std::array<int64_t, 3>& nodes,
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
    const double reach = lipschitz * grid.cell_size;
    const InnerNodes& inner = inner_nodes();
    progress.begin_phase(begin, middle);
    for (const Cell& d : doubles) {
        const std::array<double, 8> corners = store.corners(d, 2);
        for (size_t n = 0; n < 19; ++n)
            if (proven_sign(n, corners, reach) == 0)
                store.request(d.i + inner.offset[n][0], d.j + inner.offset[n][1], d.k + inner.offset[n][2]);
    }
    CT_RETURN_IF_ERROR(store.evaluate_pending());

    std::vector<Cell> crossing;
    for (const Cell& d : doubles) {
        const std::array<double, 8> corners = store.corners(d, 2);
        // Node signs on the 3 x 3 x 3 lattice: evaluated where known, else proven.
        int sign[3][3][3];
        for (size_t c = 0; c < 8; ++c)
            sign[2 * ((c >> 2) & 1)][2 * ((c >> 1) & 1)][2 * (c & 1)] = is_inside(corners[c]) ? -1 : 1;
        for (size_t n = 0; n < 19; ++n) {
            const auto& o = inner.offset[n];
            const double* value = store.find(d.i + o[0], d.j + o[1], d.k + o[2]);
            sign[o[2]][o[1]][o[0]] = value != nullptr ? (is_inside(*value) ? -1 : 1) : proven_sign(n, corners, reach);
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
    NodeBricks known;  // crossing cells, by their lower corner; the values are unused
    for (const Cell& cell : crossing) known.insert(cell.i, cell.j, cell.k);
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
                    if (!inside_grid(grid, next) || !known.insert(next.i, next.j, next.k)) continue;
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
    NodeStore store(evaluator, settings.max_nodes, settings.max_bytes);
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
    // Whether a cell of `step` fine cells with these corner values needs refining.
    const auto keep = [&](const std::array<double, 8>& corners, int64_t step) {
        if (step == 1) return has_sign_change(corners);
        if (step == 2) return has_sign_change(corners) || inner_node_may_flip(corners, result.lipschitz * grid.cell_size);
        return may_contain_surface(corners, result.lipschitz * half_diagonal * static_cast<double>(step));
    };

    std::vector<Cell> candidates;
    for (int64_t k = 0; k + 1 < root_nodes[2]; ++k)
        for (int64_t j = 0; j + 1 < root_nodes[1]; ++j)
            for (int64_t i = 0; i + 1 < root_nodes[0]; ++i) {
                const Cell cell{i * root_step, j * root_step, k * root_step};
                if ((root_step > 1 || inside_grid(grid, cell)) && keep(store.corners(cell, root_step), root_step))
                    candidates.push_back(cell);
            }

    // Step 1: halve the cells down to double cells, one batch of field values per level. A child
    // is first tested on bounds from its parent's corners (|f| >= |f(c)| - L |x - c|, with c's
    // sign): a child those reject would be rejected on its values too, so its corners are
    // evaluated only if the bounds keep it.
    const LatticeDistances& lattice_distance = lattice_distances();
    for (int64_t step = root_step / 2; step >= 2; step /= 2) {
        begin_phase(static_cast<double>(levels) - std::log2(static_cast<double>(step)));
        const double reach = result.lipschitz * grid.cell_size * static_cast<double>(step);
        std::vector<Cell> tentative;
        tentative.reserve(candidates.size() * 4);
        for (const Cell& parent : candidates) {
            const std::array<double, 8> corners = store.corners(parent, 2 * step);
            std::array<double, 27> bound{};
            for (size_t n = 0; n < 27; ++n) bound[n] = lattice_bound(corners, lattice_distance[n], reach);
            for (int c = 0; c < 8; ++c) {
                const int ox = c & 1, oy = (c >> 1) & 1, oz = (c >> 2) & 1;
                const Cell child{parent.i + step * ox, parent.j + step * oy, parent.k + step * oz};
                if (!inside_grid(grid, child)) continue;
                std::array<double, 8> bounds{};
                for (int n = 0; n < 8; ++n)
                    bounds[static_cast<size_t>(n)] = bound[lattice_index(ox + (n & 1), oy + ((n >> 1) & 1), oz + ((n >> 2) & 1))];
                if (std::any_of(bounds.begin(), bounds.end(), [](double b) { return b == 0; }) || keep(bounds, step)) {
                    tentative.push_back(child);
                    store.request_cell(child, step);
                }
            }
        }
        CT_RETURN_IF_ERROR(store.evaluate_pending());
        std::erase_if(tentative, [&](const Cell& child) { return !keep(store.corners(child, step), step); });
        candidates = std::move(tentative);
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
