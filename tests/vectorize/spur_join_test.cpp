// Joining the skeleton graph's edges through nodes of two, at the shape a
// contact crossing a drift outline thins to: two junctions joined by a short
// link, the outline a second edge between them, the contact's arms outside.
#include "vectorize/spur_removal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace contour {
namespace {

constexpr double kSpurLength = 8.0;
constexpr double kMinLength = 10.0;

enum Node : int32_t { kJ1, kJ2, kEnd1, kEnd2 };
enum Arm { kLong, kSpur };

struct ShapeEdge {
    int32_t from, to;
    std::vector<Vec2> points;
    Vec2 marker;  // an inner vertex no other edge has
};

// J1 = (60, 50), J2 = (68, 50). The outline leaves J2, goes round the drift
// and comes back to J1; the link is the 8 pixels between them.
std::array<ShapeEdge, 4> crossing(Arm arm2)
{
    const Vec2 j1(60, 50), j2(68, 50);
    ShapeEdge outline{kJ2, kJ1, {j2, {120, 50}, {120, 110}, {20, 110}, {20, 50}, j1}, {120, 110}};
    ShapeEdge link{kJ1, kJ2, {j1, {64, 50.5}, j2}, {64, 50.5}};
    ShapeEdge arm_1{kJ1, kEnd1, {j1, {55, 35}, {50, 10}}, {55, 35}};
    ShapeEdge arm_2 = arm2 == kLong ? ShapeEdge{kJ2, kEnd2, {j2, {73, 65}, {78, 90}}, {73, 65}}
                                    : ShapeEdge{kJ2, kEnd2, {j2, {69, 51}, {70, 53}}, {69, 51}};  // 3.6 px
    return {outline, link, arm_1, arm_2};
}

detail::SkeletonGraph graph_of(const std::array<ShapeEdge, 4>& shape, const std::array<size_t, 4>& order,
                               unsigned flips)
{
    detail::SkeletonGraph g;
    g.nodes = {shape[0].points.back(), shape[0].points.front(), shape[2].points.back(), shape[3].points.back()};
    for (size_t k = 0; k < order.size(); ++k) {
        const ShapeEdge& s = shape[order[k]];
        detail::SkeletonGraph::Edge e{s.from, s.to, s.points};
        if ((flips >> k) & 1u) {
            std::swap(e.from, e.to);
            std::reverse(e.points.begin(), e.points.end());
        }
        g.edges.push_back(std::move(e));
    }
    return g;
}

size_t occurrences(const std::vector<detail::Chain>& chains, const Vec2& p)
{
    size_t n = 0;
    for (const detail::Chain& c : chains) n += static_cast<size_t>(std::count(c.points.begin(), c.points.end(), p));
    return n;
}

const detail::Chain* chain_with(const std::vector<detail::Chain>& chains, const Vec2& p)
{
    for (const detail::Chain& c : chains)
        if (std::find(c.points.begin(), c.points.end(), p) != c.points.end()) return &c;
    return nullptr;
}

// sketch_001 of the demo photos: the contact's short overhang inside the
// outline is a spur, so J2 is left a node of two between the link and the
// outline. Starting from the outline's edge used to give the link alone.
TEST(SpurJoin, OutlineThroughTwoJunctionCrossingComesOutWithTheLink)
{
    const auto shape = crossing(kSpur);
    const auto chains = detail::prune_spurs_and_join(graph_of(shape, {0, 1, 2, 3}, 0), kSpurLength, kMinLength);
    ASSERT_EQ(chains.size(), 2u);
    const detail::Chain* ring = chain_with(chains, shape[0].marker);
    ASSERT_NE(ring, nullptr);
    // Outline and link are one ring through J1, where the contact's arm ends.
    EXPECT_TRUE(ring->closed);
    EXPECT_EQ(occurrences({*ring}, shape[1].marker), 1u);
    EXPECT_NEAR(detail::chain_length(ring->points, true),
                detail::chain_length(shape[0].points, false) + detail::chain_length(shape[1].points, false), 1e-9);
    EXPECT_EQ(std::count(ring->points.begin(), ring->points.end(), shape[0].points.back()), 1);
    const detail::Chain* arm = chain_with(chains, shape[2].marker);
    ASSERT_NE(arm, nullptr);
    EXPECT_FALSE(arm->closed);
    EXPECT_EQ(arm->points.front(), shape[2].points.front());
}

// Whatever order the tracer found the edges in and whichever way it walked
// them, every edge that is not a spur comes out exactly once.
TEST(SpurJoin, EveryEdgeComesOutOnceInAnyOrderAndDirection)
{
    struct Case {
        Arm arm2;
        size_t chains;  // expected
        bool ring;      // outline and link joined into one closed ring
    };
    for (const Case c : {Case{kSpur, 2, true}, Case{kLong, 4, false}}) {
        const auto shape = crossing(c.arm2);
        std::array<size_t, 4> order{0, 1, 2, 3};
        do {
            for (unsigned flips = 0; flips < 16; ++flips) {
                SCOPED_TRACE(::testing::Message() << "arm2 " << c.arm2 << " order " << order[0] << order[1] << order[2]
                                                  << order[3] << " flips " << flips);
                const auto chains =
                    detail::prune_spurs_and_join(graph_of(shape, order, flips), kSpurLength, kMinLength);
                EXPECT_EQ(chains.size(), c.chains);
                for (size_t e = 0; e < 3; ++e) EXPECT_EQ(occurrences(chains, shape[e].marker), 1u) << "edge " << e;
                EXPECT_EQ(occurrences(chains, shape[3].marker), c.arm2 == kLong ? 1u : 0u);
                const detail::Chain* ring = chain_with(chains, shape[0].marker);
                ASSERT_NE(ring, nullptr);
                EXPECT_EQ(ring->closed, c.ring);
                EXPECT_EQ(occurrences({*ring}, shape[1].marker), c.ring ? 1u : 0u);
            }
        } while (std::next_permutation(order.begin(), order.end()));
    }
}

// Both of the contact's arms spurs: the link and the outline are a ring of
// two nodes of two, one closed chain.
TEST(SpurJoin, LinkAndOutlineAloneAreOneRing)
{
    const auto shape = crossing(kSpur);
    for (unsigned flips = 0; flips < 4; ++flips) {  // the outline and the link either way
        detail::SkeletonGraph g = graph_of(shape, {0, 1, 2, 3}, flips);
        g.edges[2].points = {shape[2].points.front(), {59, 48}, {58, 46}};  // arm 1 a 4.5-pixel spur too
        g.nodes[kEnd1] = g.edges[2].points.back();
        const auto chains = detail::prune_spurs_and_join(g, kSpurLength, kMinLength);
        ASSERT_EQ(chains.size(), 1u) << "flips " << flips;
        EXPECT_TRUE(chains[0].closed);
        EXPECT_EQ(occurrences(chains, shape[0].marker), 1u);
        EXPECT_EQ(occurrences(chains, shape[1].marker), 1u);
        EXPECT_NEAR(detail::chain_length(chains[0].points, true),
                    detail::chain_length(shape[0].points, false) + detail::chain_length(shape[1].points, false), 1e-9);
    }
}

// A loop leaving a junction and coming back to it is a closed ring through
// the junction; one shorter than a line is a speck, as a ring without nodes is.
TEST(SpurJoin, ALoopAtAJunctionIsARingOrASpeck)
{
    for (const double side : {2.25, 10.0}) {  // a 9-pixel eye, a 40-pixel loop
        const Vec2 j(50, 50);
        detail::SkeletonGraph g;
        g.nodes = {j, {0, 50}, {100, 50}};
        g.edges.push_back({0, 1, {j, {25, 50}, {0, 50}}});
        g.edges.push_back({0, 0, {j, {50 + side, 50}, {50 + side, 50 + side}, {50, 50 + side}, j}});
        g.edges.push_back({0, 2, {j, {75, 50}, {100, 50}}});
        const auto chains = detail::prune_spurs_and_join(g, kSpurLength, kMinLength);
        const bool speck = 4 * side < kMinLength;
        ASSERT_EQ(chains.size(), speck ? 2u : 3u) << "side " << side;
        EXPECT_EQ(occurrences(chains, j), speck ? 2u : 3u);  // each line's end, once on the ring
        if (speck) continue;
        const detail::Chain* ring = chain_with(chains, {50 + side, 50 + side});
        ASSERT_NE(ring, nullptr);
        EXPECT_TRUE(ring->closed);
        EXPECT_EQ(ring->points.size(), 4u);
    }
}

}  // namespace
}  // namespace contour
