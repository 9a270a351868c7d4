#include "edge_chains.hpp"

#include <map>

namespace contour::testdata::detail {

std::vector<EdgeChain> chain_edges(std::span<const std::array<int64_t, 2>> edges)
{
    // std::map: chains come out in the same order on every platform.
    std::map<int64_t, std::vector<size_t>> incident;
    for (size_t e = 0; e < edges.size(); ++e) {
        incident[edges[e][0]].push_back(e);
        incident[edges[e][1]].push_back(e);
    }
    std::vector<bool> used(edges.size(), false);
    const auto other_end = [&](size_t edge, int64_t vertex) {
        return edges[edge][0] == vertex ? edges[edge][1] : edges[edge][0];
    };
    // Walks from `start` along `edge` until a vertex that is not a plain pass-through.
    const auto walk = [&](int64_t start, size_t edge) {
        EdgeChain chain;
        chain.vertices.push_back(start);
        int64_t vertex = start;
        while (true) {
            used[edge] = true;
            chain.edges.push_back(edge);
            vertex = other_end(edge, vertex);
            if (vertex == start) {
                chain.closed = true;
                break;
            }
            chain.vertices.push_back(vertex);
            const std::vector<size_t>& around = incident[vertex];
            if (around.size() != 2) break;
            edge = around[0] == edge ? around[1] : around[0];
            if (used[edge]) break;
        }
        return chain;
    };

    std::vector<EdgeChain> chains;
    for (const auto& [vertex, around] : incident) {
        if (around.size() == 2) continue;
        for (const size_t edge : around) {
            if (!used[edge]) chains.push_back(walk(vertex, edge));
        }
    }
    // What is left are cycles through pass-through vertices only.
    for (size_t edge = 0; edge < edges.size(); ++edge) {
        if (!used[edge]) chains.push_back(walk(edges[edge][0], edge));
    }
    return chains;
}

}  // namespace contour::testdata::detail
