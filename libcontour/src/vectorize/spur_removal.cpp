#include "spur_removal.hpp"

namespace contour::detail {

double chain_length(const std::vector<Vec2>& points, bool closed)
{
    double length = 0.0;
    for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 2) length += (points.front() - points.back()).norm();
    return length;
}

namespace {

struct Incidence {
    std::vector<std::vector<int32_t>> edges_at;  // per node, alive incident edges (a self-loop twice)
};

Incidence incidence_of(const SkeletonGraph& g, const std::vector<uint8_t>& alive)
{
    Incidence inc;
    inc.edges_at.resize(g.nodes.size());
    for (size_t e = 0; e < g.edges.size(); ++e) {
        if (!alive[e] || g.edges[e].from < 0) continue;
        inc.edges_at[static_cast<size_t>(g.edges[e].from)].push_back(static_cast<int32_t>(e));
        inc.edges_at[static_cast<size_t>(g.edges[e].to)].push_back(static_cast<int32_t>(e));
    }
    return inc;
}

// Appends `edge` to `chain` starting at `node` (reversing it when it ends there).
int32_t append_from(std::vector<Vec2>& chain, const SkeletonGraph::Edge& edge, int32_t node)
{
    const bool forward = edge.from == node;
    if (forward)
        chain.insert(chain.end(), edge.points.begin() + 1, edge.points.end());
    else
        chain.insert(chain.end(), edge.points.rbegin() + 1, edge.points.rend());
    return forward ? edge.to : edge.from;
}

}  // namespace

std::vector<Chain> prune_spurs_and_join(SkeletonGraph g, double spur_length, double min_length)
{
    std::vector<uint8_t> alive(g.edges.size(), 1);
    std::vector<double> length(g.edges.size());
    for (size_t e = 0; e < g.edges.size(); ++e) length[e] = chain_length(g.edges[e].points, g.edges[e].from < 0);

    // A ring shorter than a line is a speck (or the eye of a crossing).
    for (size_t e = 0; e < g.edges.size(); ++e)
        if (g.edges[e].from < 0 && length[e] < min_length) alive[e] = 0;
    // Two rounds: removing a spur can leave a short stub that is now a spur.
    for (int round = 0; round < 2; ++round) {
        const Incidence inc = incidence_of(g, alive);
        auto degree = [&](int32_t n) { return inc.edges_at[static_cast<size_t>(n)].size(); };
        for (size_t e = 0; e < g.edges.size(); ++e) {
            const SkeletonGraph::Edge& edge = g.edges[e];
            if (!alive[e] || edge.from < 0) continue;
            const size_t a = degree(edge.from), b = degree(edge.to);
            const bool spur = (a == 1 && b >= 3) || (b == 1 && a >= 3) || (edge.from == edge.to && a >= 3);
            const bool speck = a == 1 && b == 1;
            if ((spur && length[e] < spur_length) || (speck && length[e] < min_length)) alive[e] = 0;
        }
    }

    // Join through nodes of degree two.
    const Incidence inc = incidence_of(g, alive);
    std::vector<uint8_t> used(g.edges.size(), 0);
    std::vector<Chain> chains;
    auto passes_through = [&](int32_t node) { return inc.edges_at[static_cast<size_t>(node)].size() == 2; };
    auto other_edge = [&](int32_t node, int32_t edge) {
        const auto& at = inc.edges_at[static_cast<size_t>(node)];
        return at[0] == edge ? at[1] : at[0];
    };
    for (size_t e0 = 0; e0 < g.edges.size(); ++e0) {
        if (!alive[e0] || used[e0]) continue;
        const SkeletonGraph::Edge& first = g.edges[e0];
        Chain chain;
        if (first.from < 0) {
            used[e0] = 1;
            chain.points = first.points;
            chain.closed = true;
        } else {
            // Walk back to where the chain begins: a node not of two, or e0
            // again round a ring. Nothing is marked used yet, so that the walk
            // forward takes every edge it passes (an outline parallel to a
            // crossing's link is met again from the other side).
            int32_t edge = static_cast<int32_t>(e0), node = first.from;
            while (passes_through(node)) {
                const int32_t next = other_edge(node, edge);
                if (next == static_cast<int32_t>(e0)) break;  // a ring of nodes of two
                const SkeletonGraph::Edge& n = g.edges[static_cast<size_t>(next)];
                node = n.from == node ? n.to : n.from;
                edge = next;
            }
            const int32_t start_edge = edge;
            const int32_t start_node = node;
            chain.points.push_back(g.nodes[static_cast<size_t>(start_node)]);
            while (true) {
                used[static_cast<size_t>(edge)] = 1;
                node = append_from(chain.points, g.edges[static_cast<size_t>(edge)], node);
                if (!passes_through(node)) break;
                const int32_t next = other_edge(node, edge);
                if (next == start_edge) break;  // round the ring, back at its start
                edge = next;
            }
            // Back where it began (round a ring, or out of a junction and into
            // it again): a closed curve through that node, stored once.
            if (node == start_node) {
                chain.closed = true;
                chain.points.pop_back();
                // A ring shorter than a line is a speck (or the eye of a crossing).
                if (chain_length(chain.points, true) < min_length) continue;
            }
        }
        if (chain.points.size() >= (chain.closed ? 3u : 2u)) chains.push_back(std::move(chain));
    }
    return chains;
}

}  // namespace contour::detail
