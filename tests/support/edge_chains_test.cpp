#include "edge_chains.hpp"

#include <gtest/gtest.h>

namespace contour::testdata::detail {
namespace {

using Edges = std::vector<std::array<int64_t, 2>>;

TEST(EdgeChains, CyclesCloseAndJunctionsEndChains)
{
    // A triangle 0-1-2 (edges given in mixed directions), and a "T": 10-11-12 with 11-13.
    const Edges edges = {{0, 1}, {2, 1}, {2, 0}, {10, 11}, {11, 12}, {13, 11}};
    const auto chains = chain_edges(edges);
    ASSERT_EQ(chains.size(), 4u);
    size_t closed = 0;
    size_t edge_total = 0;
    for (const EdgeChain& chain : chains) {
        edge_total += chain.edges.size();
        if (chain.closed) {
            ++closed;
            EXPECT_EQ(chain.vertices.size(), 3u);
            EXPECT_EQ(chain.edges.size(), 3u);
        } else {
            EXPECT_EQ(chain.vertices.size(), chain.edges.size() + 1);
            EXPECT_TRUE(chain.vertices.front() == 11 || chain.vertices.back() == 11) << "ends at the junction";
        }
        // edges[j] joins vertices[j] and the next vertex.
        for (size_t j = 0; j < chain.edges.size(); ++j) {
            const auto& e = edges[chain.edges[j]];
            const int64_t a = chain.vertices[j];
            const int64_t b = chain.vertices[(j + 1) % chain.vertices.size()];
            EXPECT_TRUE((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a));
        }
    }
    EXPECT_EQ(closed, 1u);
    EXPECT_EQ(edge_total, edges.size());
}

TEST(EdgeChains, OpenPathRunsEndToEnd)
{
    const Edges edges = {{3, 4}, {1, 2}, {2, 3}};
    const auto chains = chain_edges(edges);
    ASSERT_EQ(chains.size(), 1u);
    EXPECT_FALSE(chains[0].closed);
    EXPECT_EQ(chains[0].vertices, (std::vector<int64_t>{1, 2, 3, 4}));
}

}  // namespace
}  // namespace contour::testdata::detail
