// Chains an edge list into maximal paths: a chain runs through vertices where
// exactly two edges meet and stops at any other vertex (an end or a junction).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace contour::testdata::detail {

struct EdgeChain {
    std::vector<int64_t> vertices;  // in walking order; a closed chain does not repeat its first
    std::vector<size_t> edges;      // edges[j] joins vertices[j] to the next vertex
    bool closed = false;
};

// Every edge ends up in exactly one chain. Edges must not join a vertex to itself.
std::vector<EdgeChain> chain_edges(std::span<const std::array<int64_t, 2>> edges);

}  // namespace contour::testdata::detail
