// Per-polyline attributes (issue 5, Deliver 3): length, closed, touches the
// crop border, kind; in input-image pixels whatever the crop.
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace contour {
namespace {

// A closed drift outline in the middle, a contact inside the page and one
// running off its right edge.
cv::Mat page_with_ring_and_contacts()
{
    cv::Mat page(600, 800, CV_8UC1, cv::Scalar(232));
    cv::ellipse(page, {300, 300}, {150, 110}, 0, 0, 360, cv::Scalar(40), 3, cv::LINE_AA);
    cv::line(page, {520, 120}, {700, 180}, cv::Scalar(40), 3, cv::LINE_AA);
    cv::line(page, {520, 450}, {799, 520}, cv::Scalar(40), 3, cv::LINE_AA);
    return page;
}

double distance(const Polyline2& line, const Vec2& p)
{
    double best = 1e300;
    const size_t n = line.points.size();
    for (size_t i = 0; i + 1 < n + (line.closed ? 1 : 0); ++i) {
        const Vec2 a = line.points[i], b = line.points[(i + 1) % n];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (a + t * (b - a))).norm());
    }
    return best;
}

// The polyline passing within 3 pixels of p.
const Polyline2* through(const std::vector<Polyline2>& lines, const Vec2& p)
{
    for (const Polyline2& line : lines)
        if (distance(line, p) < 3.0) return &line;
    return nullptr;
}

TEST(Attributes, LengthClosedTouchesBorderAndKind)
{
    const cv::Mat page = page_with_ring_and_contacts();
    const ImageView view{page.data, page.cols, page.rows, static_cast<ptrdiff_t>(page.step), PixelFormat::gray8};
    for (const CropRegion& crop : {CropRegion::whole_image(), CropRegion::rectangle_of(100, 50, 700, 550)}) {
        Result<VectorizeResult> result = vectorize_image(view, crop);
        ASSERT_TRUE(result.ok()) << result.status().to_string();
        ASSERT_EQ(result->polylines.size(), 3u);
        const Polyline2* ring = through(result->polylines, {450, 300});
        const Polyline2* inner = through(result->polylines, {700, 180});
        const Polyline2* cut = through(result->polylines, {780, 515});
        ASSERT_TRUE(ring && inner && cut);
        EXPECT_TRUE(ring->closed);
        EXPECT_FALSE(ring->touches_border);
        // Ramanujan's perimeter of the 150 x 110 ellipse.
        const double a = 150, b = 110, h = (a - b) * (a - b) / ((a + b) * (a + b));
        EXPECT_NEAR(ring->length(), M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))), 8.0);
        EXPECT_FALSE(inner->closed);
        EXPECT_FALSE(inner->touches_border);
        EXPECT_NEAR(inner->length(), std::hypot(180.0, 60.0), 6.0);
        EXPECT_FALSE(cut->closed);
        EXPECT_TRUE(cut->touches_border);
        for (const Polyline2& line : result->polylines) EXPECT_EQ(line.kind, LineKind::unknown);
    }
}

}  // namespace
}  // namespace contour
