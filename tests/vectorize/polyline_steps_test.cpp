// Douglas-Peucker and the split at sharp turns.
#include "vectorize/douglas_peucker.hpp"
#include "vectorize/sharp_turn_split.hpp"

#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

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
    const auto pieces = detail::split_at_sharp_turns(joined, 110.0, 8.0);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_EQ(pieces[0].points.back(), pieces[1].points.front());  // the break point is shared
    EXPECT_EQ(pieces[0].points.size(), 3u);
    // A right angle (a drift's corner) is not broken.
    const detail::Chain corner{{{0, 0}, {100, 0}, {100, 100}}, false};
    EXPECT_EQ(detail::split_at_sharp_turns(corner, 110.0, 8.0).size(), 1u);
}

TEST(SharpTurnSplit, ATipThinningRoundedIntoTwoVerticesIsOneCut)
{
    // A contact leaving the outline at 140 degrees, the tip cut off by the
    // thinning: two vertices 4 px apart turn by 70 degrees each.
    const double a = 140.0 * M_PI / 180.0;
    const Vec2 tip_in(100, 0), tip_out = tip_in + 4.0 * Vec2(std::cos(a / 2), std::sin(a / 2));
    const detail::Chain rounded{{{0, 0}, tip_in, tip_out, tip_out + 80.0 * Vec2(std::cos(a), std::sin(a))}, false};
    const auto pieces = detail::split_at_sharp_turns(rounded, 110.0, 10.0);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_EQ(pieces[0].points.back(), pieces[1].points.front());
    EXPECT_NEAR(detail::chain_length(pieces[0].points, false) + detail::chain_length(pieces[1].points, false),
                detail::chain_length(rounded.points, false), 1e-9);
    // Measured vertex by vertex (a window shorter than the tip) neither turn is sharp.
    EXPECT_EQ(detail::split_at_sharp_turns(rounded, 110.0, 1.0).size(), 1u);
    // A drift's corner rounded the same way stays.
    const double r = 90.0 * M_PI / 180.0;
    const Vec2 corner_out = tip_in + 4.0 * Vec2(std::cos(r / 2), std::sin(r / 2));
    const detail::Chain corner{{{0, 0}, tip_in, corner_out, corner_out + Vec2(0, 80)}, false};
    EXPECT_EQ(detail::split_at_sharp_turns(corner, 110.0, 10.0).size(), 1u);
}

TEST(SharpTurnSplit, AClosedChainOpensAtItsSharpVertex)
{
    // A sliver: only the tip at (100, 0) turns by more than 110 degrees.
    const detail::Chain sliver{{{0, 0}, {100, 0}, {0, 10}}, true};
    const auto pieces = detail::split_at_sharp_turns(sliver, 110.0, 8.0);
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_FALSE(pieces[0].closed);
    EXPECT_EQ(pieces[0].points.front(), Vec2(100, 0));
    EXPECT_EQ(pieces[0].points.back(), Vec2(100, 0));
    EXPECT_NEAR(detail::chain_length(pieces[0].points, false), detail::chain_length(sliver.points, true), 1e-9);
    // Two sharp tips: two pieces sharing them.
    const detail::Chain lens{{{0, 0}, {50, 4}, {100, 0}, {50, -4}}, true};
    const auto halves = detail::split_at_sharp_turns(lens, 110.0, 8.0);
    ASSERT_EQ(halves.size(), 2u);
    EXPECT_EQ(halves[0].points.back(), halves[1].points.front());
    EXPECT_EQ(halves[1].points.back(), halves[0].points.front());
    const detail::Chain square{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true};
    EXPECT_EQ(detail::split_at_sharp_turns(square, 110.0, 8.0).size(), 1u);
}

// Through the whole pipeline: a drift's wall and back drawn in one stroke that
// runs on into a contact without lifting the pen thins to one curve with no
// junction; the sharp turn where the contact leaves the outline breaks it.
TEST(SharpTurnSplit, PipelineSeparatesAContactDrawnOnFromTheOutline)
{
    cv::Mat page(600, 800, CV_8UC1, cv::Scalar(232));
    const std::vector<cv::Point> outline_then_contact = {{150, 520}, {150, 220}, {250, 140}, {400, 110},
                                                         {550, 140}, {650, 220}, {420, 260}};
    cv::polylines(page, outline_then_contact, false, cv::Scalar(40), 3, cv::LINE_AA);
    const ImageView view{page.data, page.cols, page.rows, static_cast<ptrdiff_t>(page.step), PixelFormat::gray8};
    VectorizeOptions o = default_vectorize_options(page.cols, page.rows);
    Result<VectorizeResult> result = vectorize_image(view, CropRegion::whole_image(), o);
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->polylines.size(), 2u);
    const Polyline2& outline =
        result->polylines[0].length() > result->polylines[1].length() ? result->polylines[0] : result->polylines[1];
    const Polyline2& contact = &outline == &result->polylines[0] ? result->polylines[1] : result->polylines[0];
    // The drift's corners (turns under 110 degrees) stay in the outline.
    EXPECT_NEAR(outline.length(), 300 + 128 + 153 + 153 + 128, 10.0);
    EXPECT_NEAR(contact.length(), std::hypot(230.0, 40.0), 10.0);
    // The break point, where the contact leaves the arch, is an end both share.
    const bool shared =
        outline.points.front() == contact.points.front() || outline.points.front() == contact.points.back() ||
        outline.points.back() == contact.points.front() || outline.points.back() == contact.points.back();
    EXPECT_TRUE(shared);
    // With the split switched off (no turn is sharper than 180 degrees) the two are one line.
    o.split_angle_degrees = 180.0;
    Result<VectorizeResult> joined = vectorize_image(view, CropRegion::whole_image(), o);
    ASSERT_TRUE(joined.ok()) << joined.status().to_string();
    EXPECT_EQ(joined->polylines.size(), 1u);
}

}  // namespace
}  // namespace contour
