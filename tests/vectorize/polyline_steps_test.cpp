// Douglas-Peucker and the split at sharp turns.
#include "vectorize/douglas_peucker.hpp"
#include "vectorize/sharp_turn_split.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour {
namespace {

double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& line, bool closed)
{
    double best = 1e300;
    const size_t n = line.size();
    for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
        const Vec2 a = line[i], b = line[(i + 1) % n];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + t * (b - a))).norm());
    }
    return best;
}

TEST(DouglasPeucker, KeepsEveryPointWithinToleranceWithFewVertices)
{
    std::vector<Vec2> arc;
    for (int i = 0; i <= 400; ++i) arc.emplace_back(i, 40.0 * std::sin(i / 60.0));
    for (const double tolerance : {0.5, 1.0, 3.0}) {
        const std::vector<Vec2> simple = detail::douglas_peucker(arc, false, tolerance);
        EXPECT_EQ(simple.front(), arc.front());
        EXPECT_EQ(simple.back(), arc.back());
        EXPECT_LT(simple.size(), 40u);
        for (const Vec2& p : arc) EXPECT_LE(distance_to_polyline(p, simple, false), tolerance + 1e-9);
    }
    // A straight run of pixels becomes its two ends.
    std::vector<Vec2> straight;
    for (int i = 0; i < 50; ++i) straight.emplace_back(i, 2 * i);
    EXPECT_EQ(detail::douglas_peucker(straight, false, 0.5).size(), 2u);
}

TEST(DouglasPeucker, ClosedRingKeepsItsShape)
{
    std::vector<Vec2> ring;
    for (int i = 0; i < 360; ++i)
        ring.emplace_back(100 + 50 * std::cos(i * M_PI / 180), 100 + 50 * std::sin(i * M_PI / 180));
    const std::vector<Vec2> simple = detail::douglas_peucker(ring, true, 0.8);
    EXPECT_GE(simple.size(), 8u);
    EXPECT_LT(simple.size(), 40u);
    for (const Vec2& p : ring) EXPECT_LE(distance_to_polyline(p, simple, true), 0.8 + 1e-9);
}

TEST(SharpTurnSplit, BreaksAContactThatRunsIntoTheOutline)
{
    // A gentle contact, then a turn back of 150 degrees along the outline.
    const detail::Chain joined{{{0, 0}, {50, 5}, {100, 0}, {100 - 60 * std::cos(M_PI / 6), 60 * std::sin(M_PI / 6)}},
                               false};
    const auto pieces = detail::split_at_sharp_turns(joined, 110.0);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_EQ(pieces[0].points.back(), pieces[1].points.front());  // the break point is shared
    EXPECT_EQ(pieces[0].points.size(), 3u);
    // A right angle (a drift's corner) is not broken.
    const detail::Chain corner{{{0, 0}, {100, 0}, {100, 100}}, false};
    EXPECT_EQ(detail::split_at_sharp_turns(corner, 110.0).size(), 1u);
}

TEST(SharpTurnSplit, AClosedChainOpensAtItsSharpVertex)
{
    // A sliver: only the tip at (100, 0) turns by more than 110 degrees.
    const detail::Chain sliver{{{0, 0}, {100, 0}, {0, 10}}, true};
    const auto pieces = detail::split_at_sharp_turns(sliver, 110.0);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_FALSE(pieces[0].closed);
    EXPECT_EQ(pieces[0].points.front(), Vec2(100, 0));
    EXPECT_EQ(pieces[0].points.back(), Vec2(100, 0));
    EXPECT_NEAR(detail::chain_length(pieces[0].points, false), detail::chain_length(sliver.points, true), 1e-9);
    // Two sharp tips: two pieces sharing them.
    const detail::Chain lens{{{0, 0}, {50, 4}, {100, 0}, {50, -4}}, true};
    const auto halves = detail::split_at_sharp_turns(lens, 110.0);
    ASSERT_EQ(halves.size(), 2u);
    EXPECT_EQ(halves[0].points.back(), halves[1].points.front());
    EXPECT_EQ(halves[1].points.back(), halves[0].points.front());
    const detail::Chain square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true};
    EXPECT_EQ(detail::split_at_sharp_turns(square, 110.0).size(), 1u);
}

}  // namespace
}  // namespace contour
