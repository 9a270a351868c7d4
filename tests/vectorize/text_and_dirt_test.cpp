// Labels, specks and smudges alone: no polyline comes out, the labels come
// back as text regions.
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace contour {
namespace {

TEST(TextAndDirt, GiveTextRegionsAndNoPolylines)
{
    cv::Mat page(900, 1200, CV_8UC1, cv::Scalar(232));
    const char* labels[] = {"Qtz-Py", "HW 35/047", "Po+Cpy", "FW 40/052"};
    const int fonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                         cv::FONT_HERSHEY_PLAIN};
    for (int k = 0; k < 4; ++k)
        cv::putText(page, labels[k], {150 + 250 * (k % 2) * 2, 200 + 300 * (k / 2)}, fonts[k], 0.8 + 0.2 * (k == 3), 40,
                    2, cv::LINE_AA);
    for (int k = 0; k < 30; ++k)
        cv::circle(page, {40 + 37 * k, 80 + (k * 131) % 700}, 1 + k % 3, 60, cv::FILLED, cv::LINE_AA);
    cv::Mat smudge(page.size(), CV_8UC1, cv::Scalar(0));
    cv::ellipse(smudge, {600, 700}, {45, 28}, 30, 0, 360, 130, cv::FILLED);
    cv::GaussianBlur(smudge, smudge, {}, 12);
    page -= smudge;
    const ImageView view{page.data, page.cols, page.rows, static_cast<ptrdiff_t>(page.step), PixelFormat::gray8};
    Result<VectorizeResult> result = vectorize_image(view);
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    EXPECT_TRUE(result->polylines.empty()) << result->polylines.size() << " polylines";
    EXPECT_EQ(result->text_regions.size(), 4u);
    EXPECT_GE(result->stats.specks, 20);
    EXPECT_EQ(result->stats.smudges, 1);
    for (const TextRegion& region : result->text_regions) {
        EXPECT_GE(region.components, 1);
        EXPECT_GE(region.corners[1].x() - region.corners[0].x(), 50.0);  // a whole label, not one glyph
    }
}

}  // namespace
}  // namespace contour
