// VectorizeOptions: the defaults follow the drawing's size, and the steps'
// parameters that are not sizes on the sheet (the closing's square, the
// thinning rule) reach their steps.
#include "contour/vectorize/vectorize.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace contour {
namespace {

ImageView view_of(const cv::Mat& page)
{
    return {page.data, page.cols, page.rows, static_cast<ptrdiff_t>(page.step), PixelFormat::gray8};
}

TEST(VectorizeOptions, SheetSizesScaleWithTheShorterSide)
{
    const VectorizeOptions small = default_vectorize_options(960, 720);
    const VectorizeOptions large = default_vectorize_options(2880, 2160);  // 3 x as large
    EXPECT_EQ(large.background_cell, 3 * small.background_cell);
    EXPECT_DOUBLE_EQ(large.text_max_size, 3 * small.text_max_size);
    EXPECT_DOUBLE_EQ(large.min_line_length, 3 * small.min_line_length);
    // Camera-pixel sizes, angles and stroke-width ratios stay.
    EXPECT_EQ(large.bilateral_diameter, small.bilateral_diameter);
    EXPECT_EQ(large.morphology_size, small.morphology_size);
    EXPECT_DOUBLE_EQ(large.simplify_tolerance, small.simplify_tolerance);
    EXPECT_DOUBLE_EQ(large.split_angle_degrees, small.split_angle_degrees);
    EXPECT_DOUBLE_EQ(large.spur_width_ratio, small.spur_width_ratio);
}

// A label "Qtz-Py" about 2.5 % of the sheet high and a dash 2 % of it long
// beside a contact: at every resolution the label is text and the dash a
// speck, because the limits grow with the sheet (VectorizeOptions{}'s fixed
// ones take letters and the dash for lines on the larger photos).
cv::Mat labelled_contact(double scale)
{
    const int w = static_cast<int>(400 * scale), h = static_cast<int>(300 * scale);
    cv::Mat page(h, w, CV_8UC1, cv::Scalar(230));
    const auto at = [&](double x, double y) {
        return cv::Point(static_cast<int>(x * scale), static_cast<int>(y * scale));
    };
    const int stroke = std::max(2, static_cast<int>(std::lround(1.2 * scale)));
    cv::line(page, at(30, 240), at(370, 200), cv::Scalar(40), stroke, cv::LINE_AA);
    cv::putText(page, "Qtz-Py", at(60, 120), cv::FONT_HERSHEY_SIMPLEX, 0.3 * scale, cv::Scalar(40), stroke,
                cv::LINE_AA);
    cv::line(page, at(300, 80), at(306, 80), cv::Scalar(40), stroke, cv::LINE_AA);
    return page;
}

TEST(VectorizeOptions, TheSameSheetPhotographedLargerGivesTheSameResult)
{
    for (const double scale : {1.5, 4.5, 6.0}) {
        const cv::Mat page = labelled_contact(scale);
        Result<VectorizeResult> result = vectorize_image(view_of(page));
        ASSERT_TRUE(result.ok()) << result.status().to_string();
        ASSERT_EQ(result->polylines.size(), 1u) << "scale " << scale;
        EXPECT_NEAR(result->polylines[0].length(), 341.0 * scale, 12.0 * scale) << "scale " << scale;
        EXPECT_EQ(result->text_regions.size(), 1u) << "scale " << scale;
        EXPECT_GE(result->stats.specks, 1) << "scale " << scale;
    }
}

TEST(VectorizeOptions, MorphologySizeIsTheLargestGapClosedInsideAStroke)
{
    // A 6-pixel-thick contact with a 4-pixel break where the pen skipped.
    cv::Mat page(300, 400, CV_8UC1, cv::Scalar(230));
    cv::rectangle(page, cv::Point(30, 147), cv::Point(197, 152), cv::Scalar(40), cv::FILLED);
    cv::rectangle(page, cv::Point(202, 147), cv::Point(370, 152), cv::Scalar(40), cv::FILLED);
    VectorizeOptions o = default_vectorize_options(page.cols, page.rows);
    Result<VectorizeResult> kept_apart = vectorize_image(view_of(page), CropRegion::whole_image(), o);
    ASSERT_TRUE(kept_apart.ok()) << kept_apart.status().to_string();
    EXPECT_EQ(kept_apart->polylines.size(), 2u);
    o.morphology_size = 7;
    Result<VectorizeResult> closed = vectorize_image(view_of(page), CropRegion::whole_image(), o);
    ASSERT_TRUE(closed.ok()) << closed.status().to_string();
    ASSERT_EQ(closed->polylines.size(), 1u);
    EXPECT_NEAR(closed->polylines[0].length(), 340.0, 8.0);
    o.morphology_size = 4;
    EXPECT_EQ(vectorize_image(view_of(page), CropRegion::whole_image(), o).status().code(), Errc::invalid_argument);
}

TEST(VectorizeOptions, ThinningRuleReachesTheThinning)
{
    // Hatching drawn at 45 degrees, two pixels thick: Guo-Hall keeps it,
    // Zhang-Suen erases such strokes to a few pixels.
    cv::Mat page(300, 400, CV_8UC1, cv::Scalar(230));
    for (int k = 0; k < 5; ++k)
        for (int i = 0; i < 150; ++i)
            for (int t = 0; t < 2; ++t) page.at<uint8_t>(60 + i, 40 + 60 * k + i + t) = 40;
    VectorizeOptions o = default_vectorize_options(page.cols, page.rows);
    o.morphology_size = 1;  // the strokes as drawn, not thickened by the closing
    Result<VectorizeResult> guo_hall = vectorize_image(view_of(page), CropRegion::whole_image(), o);
    ASSERT_TRUE(guo_hall.ok()) << guo_hall.status().to_string();
    o.thinning_rule = ThinningRule::zhang_suen;
    Result<VectorizeResult> zhang_suen = vectorize_image(view_of(page), CropRegion::whole_image(), o);
    ASSERT_TRUE(zhang_suen.ok()) << zhang_suen.status().to_string();
    double kept = 0, erased = 0;
    for (const Polyline2& line : guo_hall->polylines) kept += line.length();
    for (const Polyline2& line : zhang_suen->polylines) erased += line.length();
    EXPECT_NEAR(kept, 5 * 149 * std::sqrt(2.0), 5 * 8.0);
    EXPECT_LT(erased, 0.5 * kept);
    o.thinning_rule = static_cast<ThinningRule>(7);
    EXPECT_EQ(vectorize_image(view_of(page), CropRegion::whole_image(), o).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
