#include "marching_squares.hpp"

#include "bracketed_root.hpp"

#include <array>
#include <cstdint>

namespace contour::synth::detail {
namespace {

class ZeroSetTracer {
public:
    ZeroSetTracer(const PlaneField& field, const WindowGrid& grid, double value_tolerance)
        : field_(field),
          grid_(grid),
          tolerance_(value_tolerance),
          du_(2.0 * grid.half_u / grid.cells_u),
          dv_(2.0 * grid.half_v / grid.cells_v),
          nodes_u_(grid.cells_u + 1),
          horizontal_edges_(static_cast<size_t>(grid.cells_u) * static_cast<size_t>(grid.cells_v + 1))
    {
    }

    std::vector<Chain> trace()
    {
        sample_nodes();
        const size_t edges = horizontal_edges_ + static_cast<size_t>(nodes_u_) * static_cast<size_t>(grid_.cells_v);
        crossing_of_edge_.assign(edges, -1);
        for (int j = 0; j < grid_.cells_v; ++j) {
            for (int i = 0; i < grid_.cells_u; ++i) link_cell(i, j);
        }
        return assemble_chains();
    }

private:
    // The last node lands exactly on the border, so open chains end on it.
    double s_of(int i) const { return i == grid_.cells_u ? grid_.half_u : -grid_.half_u + i * du_; }
    double t_of(int j) const { return j == grid_.cells_v ? grid_.half_v : -grid_.half_v + j * dv_; }
    size_t node(int i, int j) const { return static_cast<size_t>(j) * nodes_u_ + static_cast<size_t>(i); }
    Vec2 position(int i, int j) const { return {s_of(i), t_of(j)}; }

    void sample_nodes()
    {
        values_.resize(static_cast<size_t>(nodes_u_) * static_cast<size_t>(grid_.cells_v + 1));
        for (int j = 0; j <= grid_.cells_v; ++j) {
            for (int i = 0; i <= grid_.cells_u; ++i) values_[node(i, j)] = field_(position(i, j));
        }
    }
    bool inside(int i, int j) const { return values_[node(i, j)] < 0.0; }

    // Edge ids: horizontal edges (i, j)-(i+1, j) first, then vertical (i, j)-(i, j+1).
    size_t horizontal_edge(int i, int j) const { return static_cast<size_t>(j) * grid_.cells_u + i; }
    size_t vertical_edge(int i, int j) const { return horizontal_edges_ + node(i, j); }

    int crossing(size_t edge, int i0, int j0, int i1, int j1)
    {
        int& index = crossing_of_edge_[edge];
        if (index >= 0) return index;
        const Vec2 a = position(i0, j0);
        const Vec2 b = position(i1, j1);
        const auto along = [&](double lambda) { return field_(a + lambda * (b - a)); };
        const double lambda = illinois_root(along, values_[node(i0, j0)], values_[node(i1, j1)], tolerance_);
        index = static_cast<int>(points_.size());
        points_.push_back(a + lambda * (b - a));
        next_.push_back(-1);
        has_previous_.push_back(false);
        return index;
    }

    void link(int from, int to)
    {
        next_[static_cast<size_t>(from)] = to;
        has_previous_[static_cast<size_t>(to)] = true;
    }

    // Walking the cell's corners counter-clockwise, a segment runs from a
    // crossing where the walk leaves the inside to one where it re-enters, so
    // the inside is on its left. With four crossings (a saddle) it joins the
    // next crossing if the centre is inside, the previous one otherwise.
    void link_cell(int i, int j)
    {
        const std::array<std::array<int, 2>, 4> corner{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
        std::array<bool, 4> in{};
        for (int k = 0; k < 4; ++k) in[k] = inside(corner[k][0], corner[k][1]);
        if (in[0] == in[1] && in[1] == in[2] && in[2] == in[3]) return;

        struct Crossing {
            int index;
            bool leaves_inside;
        };
        std::array<Crossing, 4> crossings{};
        int count = 0;
        for (int k = 0; k < 4; ++k) {
            const int l = (k + 1) % 4;
            if (in[k] == in[l]) continue;
            const size_t edge = k == 0   ? horizontal_edge(i, j)
                                : k == 1 ? vertical_edge(i + 1, j)
                                : k == 2 ? horizontal_edge(i, j + 1)
                                         : vertical_edge(i, j);
            crossings[count++] = {crossing(edge, corner[k][0], corner[k][1], corner[l][0], corner[l][1]), in[k]};
        }
        const bool centre_inside =
            count == 4 && field_(Vec2(0.5 * (s_of(i) + s_of(i + 1)), 0.5 * (t_of(j) + t_of(j + 1)))) < 0.0;
        for (int k = 0; k < count; ++k) {
            if (!crossings[k].leaves_inside) continue;
            const int partner = count == 2 ? 1 - k : (centre_inside ? (k + 1) % 4 : (k + 3) % 4);
            link(crossings[k].index, crossings[partner].index);
        }
    }

    std::vector<Chain> assemble_chains()
    {
        std::vector<Chain> chains;
        std::vector<bool> used(points_.size(), false);
        const auto follow = [&](int start, bool closed) {
            Chain chain;
            chain.closed = closed;
            for (int at = start; at >= 0 && !used[static_cast<size_t>(at)]; at = next_[static_cast<size_t>(at)]) {
                used[static_cast<size_t>(at)] = true;
                chain.points.push_back(points_[static_cast<size_t>(at)]);
            }
            chains.push_back(std::move(chain));
        };
        // Chains that start on the border first, then the loops that remain.
        for (size_t at = 0; at < points_.size(); ++at) {
            if (!has_previous_[at]) follow(static_cast<int>(at), false);
        }
        for (size_t at = 0; at < points_.size(); ++at) {
            if (!used[at]) follow(static_cast<int>(at), true);
        }
        return chains;
    }

    const PlaneField& field_;
    WindowGrid grid_;
    double tolerance_;
    double du_;
    double dv_;
    int nodes_u_;
    size_t horizontal_edges_;
    std::vector<double> values_;
    std::vector<int> crossing_of_edge_;
    std::vector<Vec2> points_;
    std::vector<int> next_;
    std::vector<bool> has_previous_;
};

}  // namespace

std::vector<Chain> trace_zero_set(const PlaneField& field, const WindowGrid& grid, double value_tolerance)
{
    return ZeroSetTracer(field, grid, value_tolerance).trace();
}

}  // namespace contour::synth::detail
