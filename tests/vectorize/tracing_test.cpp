// Tracing a skeleton into a graph: junctions are shared end points, loops
// close, spurs go, and pieces left at a node of two are joined again.
#include "vectorize/skeleton_graph.hpp"
#include "vectorize/spur_removal.hpp"

#include "contour/vectorize/thinning.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <map>

namespace contour {
namespace {

Image skeleton_of(const cv::Mat& drawing)
{
    Image image = *Image::allocate(drawing.cols, drawing.rows, PixelFormat::gray8);
    for (int y = 0; y < drawing.rows; ++y)
        for (int x = 0; x < drawing.cols; ++x) image.row(y)[x] = drawing.at<uint8_t>(y, x) > 127 ? 1 : 0;
    EXPECT_TRUE(thin(image, ThinningRule::guo_hall).ok());
    EXPECT_TRUE(remove_staircase_pixels(image).ok());
    return image;
}

TEST(Tracing, ATJunctionIsOneSharedEndPointOfThreeLines)
{
    cv::Mat m = cv::Mat::zeros(120, 160, CV_8U);
    cv::line(m, {20, 30}, {140, 30}, 255, 4);
    cv::line(m, {80, 30}, {80, 100}, 255, 4);
    Image skeleton = skeleton_of(m);
    const detail::SkeletonGraph graph = detail::trace_skeleton(skeleton);
    ASSERT_EQ(graph.edges.size(), 3u);
    // One node is shared by all three edges, at the crossing.
    std::vector<int> uses(graph.nodes.size(), 0);
    for (const auto& e : graph.edges) {
        ++uses[static_cast<size_t>(e.from)];
        ++uses[static_cast<size_t>(e.to)];
        EXPECT_EQ(e.points.front(), graph.nodes[static_cast<size_t>(e.from)]);
        EXPECT_EQ(e.points.back(), graph.nodes[static_cast<size_t>(e.to)]);
    }
    const auto junction = std::max_element(uses.begin(), uses.end()) - uses.begin();
    EXPECT_EQ(uses[static_cast<size_t>(junction)], 3);
    EXPECT_NEAR(graph.nodes[static_cast<size_t>(junction)].x(), 80, 2.0);
    EXPECT_NEAR(graph.nodes[static_cast<size_t>(junction)].y(), 30, 2.0);
}

TEST(Tracing, ARingIsOneClosedLine)
{
    cv::Mat m = cv::Mat::zeros(100, 100, CV_8U);
    cv::circle(m, {50, 50}, 30, 255, 3);
    Image skeleton = skeleton_of(m);
    const auto chains = detail::prune_spurs_and_join(detail::trace_skeleton(skeleton), 6.0, 10.0);
    ASSERT_EQ(chains.size(), 1u);
    EXPECT_TRUE(chains[0].closed);
    for (const Vec2& p : chains[0].points) EXPECT_NEAR((p - Vec2(50, 50)).norm(), 30.0, 1.5);
    EXPECT_NEAR(detail::chain_length(chains[0].points, true), 2 * M_PI * 30, 15.0);
}

TEST(SpurRemoval, ShortSpurGoesAndTheLineIsJoinedAgain)
{
    cv::Mat m = cv::Mat::zeros(100, 200, CV_8U);
    cv::line(m, {10, 50}, {190, 50}, 255, 3);
    cv::line(m, {100, 50}, {100, 44}, 255, 3);  // a 6-pixel stub, as a pen's blot leaves
    Image skeleton = skeleton_of(m);
    const detail::SkeletonGraph graph = detail::trace_skeleton(skeleton);
    EXPECT_EQ(graph.edges.size(), 3u);
    const auto chains = detail::prune_spurs_and_join(graph, 8.0, 10.0);
    ASSERT_EQ(chains.size(), 1u);
    EXPECT_FALSE(chains[0].closed);
    EXPECT_NEAR(detail::chain_length(chains[0].points, false), 180.0, 4.0);
    // A long branch stays: three lines meeting at one point.
    cv::line(m, {100, 50}, {100, 10}, 255, 3);
    Image branched = skeleton_of(m);
    EXPECT_EQ(detail::prune_spurs_and_join(detail::trace_skeleton(branched), 8.0, 10.0).size(), 3u);
}

TEST(SpurRemoval, IsolatedShortPiecesAreSpecks)
{
    cv::Mat m = cv::Mat::zeros(60, 60, CV_8U);
    cv::line(m, {10, 10}, {16, 10}, 255, 2);
    cv::line(m, {10, 40}, {50, 40}, 255, 2);
    Image skeleton = skeleton_of(m);
    const auto chains = detail::prune_spurs_and_join(detail::trace_skeleton(skeleton), 4.0, 12.0);
    ASSERT_EQ(chains.size(), 1u);
    EXPECT_NEAR(chains[0].points.front().y(), 40, 1.0);
}

// Through the whole pipeline: a contact ending on a drift wall and crossing
// another gives lines whose ends at the junctions are the same doubles.
TEST(Tracing, PipelineLinesShareTheirJunctionPointsExactly)
{
    cv::Mat page(600, 800, CV_8UC1, cv::Scalar(235));
    cv::line(page, {100, 100}, {100, 500}, 40, 3, cv::LINE_AA);  // the wall
    cv::line(page, {100, 300}, {700, 250}, 40, 3, cv::LINE_AA);  // a contact ending on it
    cv::line(page, {400, 80}, {450, 520}, 40, 3, cv::LINE_AA);   // crossing the contact
    const ImageView view{page.data, page.cols, page.rows, static_cast<ptrdiff_t>(page.step), PixelFormat::gray8};
    Result<VectorizeResult> result = vectorize_image(view);
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->polylines.size(), 6u);  // the wall and the crossing line in two, the contact in two
    std::map<std::pair<double, double>, int> ends;
    for (const Polyline2& line : result->polylines) {
        ++ends[{line.points.front().x(), line.points.front().y()}];
        ++ends[{line.points.back().x(), line.points.back().y()}];
    }
    std::vector<int> shared;
    for (const auto& [point, count] : ends)
        if (count > 1) shared.push_back(count);
    EXPECT_EQ(shared, (std::vector<int>{3, 4}));  // the T (wall left) and the X, in x order
}

}  // namespace
}  // namespace contour
