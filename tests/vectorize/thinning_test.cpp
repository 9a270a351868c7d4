// The lookup-table thinning against OpenCV's cv::ximgproc::thinning: the same
// skeleton, pixel for pixel, for both rules; and the staircase post-processing
// keeps every skeleton's connectivity.
#include "contour/vectorize/thinning.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <cstring>
#include <random>

namespace contour {
namespace {

// Strokes of every width and direction, rings, filled blobs, lettering and
// salt noise: what a thresholded sketch holds.
cv::Mat sketch_like_binary(int width, int height, uint32_t seed)
{
    std::mt19937 rng(seed);
    auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    cv::Mat m = cv::Mat::zeros(height, width, CV_8U);
    for (int k = 0; k < 25; ++k)
        cv::line(m, {uni(-20, width + 20), uni(-20, height + 20)}, {uni(0, width), uni(0, height)}, 255, uni(1, 9),
                 cv::LINE_AA);
    for (int k = 0; k < 6; ++k) cv::circle(m, {uni(0, width), uni(0, height)}, uni(5, 40), 255, uni(1, 6), cv::LINE_AA);
    for (int k = 0; k < 4; ++k)
        cv::ellipse(m, {uni(0, width), uni(0, height)}, {uni(3, 30), uni(3, 20)}, uni(0, 180), 0, 360, 255, cv::FILLED);
    cv::putText(m, "HW 35/047 Qtz-Py", {uni(0, width / 2), uni(20, height)}, cv::FONT_HERSHEY_SIMPLEX, 0.9, 255, 2);
    for (int k = 0; k < 300; ++k) m.at<uint8_t>(uni(0, height - 1), uni(0, width - 1)) = 255;
    cv::threshold(m, m, 127, 255, cv::THRESH_BINARY);
    return m;
}

Image to_binary_image(const cv::Mat& m)
{
    Image image = *Image::allocate(m.cols, m.rows, PixelFormat::gray8);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) image.row(y)[x] = m.at<uint8_t>(y, x) ? 1 : 0;
    return image;
}

cv::Mat as_mat(const Image& image)
{
    cv::Mat m(image.height(), image.width(), CV_8U);
    for (int y = 0; y < m.rows; ++y)
        std::memcpy(m.ptr(y), image.data() + y * image.stride(), static_cast<size_t>(m.cols));
    return m * 255;
}

struct Case {
    ThinningRule rule;
    int width, height;
    uint32_t seed;
};

class ThinningMatchesXimgproc : public ::testing::TestWithParam<Case> {};

TEST_P(ThinningMatchesXimgproc, PixelForPixel)
{
    const Case c = GetParam();
    const cv::Mat input = sketch_like_binary(c.width, c.height, c.seed);
    cv::Mat expected;
    cv::ximgproc::thinning(
        input, expected,
        c.rule == ThinningRule::zhang_suen ? cv::ximgproc::THINNING_ZHANGSUEN : cv::ximgproc::THINNING_GUOHALL);
    Image ours = to_binary_image(input);
    ASSERT_TRUE(thin(ours, c.rule).ok());
    cv::Mat diff;
    cv::compare(as_mat(ours), expected, diff, cv::CMP_NE);
    EXPECT_EQ(cv::countNonZero(diff), 0) << "of " << cv::countNonZero(expected) << " skeleton pixels";
    EXPECT_GT(cv::countNonZero(expected), 100);  // the case has something to thin
}

INSTANTIATE_TEST_SUITE_P(
    Sketches, ThinningMatchesXimgproc,
    ::testing::Values(Case{ThinningRule::zhang_suen, 320, 240, 1}, Case{ThinningRule::zhang_suen, 401, 157, 2},
                      Case{ThinningRule::guo_hall, 320, 240, 3}, Case{ThinningRule::guo_hall, 157, 401, 4},
                      Case{ThinningRule::zhang_suen, 640, 480, 5}, Case{ThinningRule::guo_hall, 640, 480, 6}),
    [](const ::testing::TestParamInfo<Case>& param) {
        return std::string(param.param.rule == ThinningRule::zhang_suen ? "ZhangSuen" : "GuoHall") + "_" +
               std::to_string(param.param.width) + "x" + std::to_string(param.param.height);
    });

TEST(Thinning, TinyAndDegenerateImages)
{
    Image one = *Image::allocate(1, 1, PixelFormat::gray8);
    one.data()[0] = 1;
    EXPECT_TRUE(thin(one, ThinningRule::guo_hall).ok());
    EXPECT_EQ(one.data()[0], 1);  // the border is never changed
    Image colour = *Image::allocate(4, 4, PixelFormat::bgr8);
    EXPECT_EQ(thin(colour, ThinningRule::guo_hall).code(), Errc::invalid_argument);
    Image empty;
    EXPECT_EQ(thin(empty, ThinningRule::zhang_suen).code(), Errc::invalid_argument);
    EXPECT_EQ(remove_staircase_pixels(empty).code(), Errc::invalid_argument);
}

int components_of(const cv::Mat& m)
{
    cv::Mat labels;
    return cv::connectedComponents(m, labels, 8);
}

TEST(StaircaseRemoval, KeepsConnectivityAndLeavesNoStep)
{
    for (const ThinningRule rule : {ThinningRule::zhang_suen, ThinningRule::guo_hall}) {
        Image skeleton = to_binary_image(sketch_like_binary(320, 240, 11));
        ASSERT_TRUE(thin(skeleton, rule).ok());
        const cv::Mat before = as_mat(skeleton);
        ASSERT_TRUE(remove_staircase_pixels(skeleton).ok());
        const cv::Mat after = as_mat(skeleton);
        EXPECT_EQ(components_of(after), components_of(before));
        cv::Mat added;
        cv::compare(after, before, added, cv::CMP_GT);
        EXPECT_EQ(cv::countNonZero(added), 0);
        EXPECT_LT(cv::countNonZero(after), cv::countNonZero(before));  // there were steps to remove
        // No pixel is left that only joins two 4-neighbours touching diagonally
        // while it has no other neighbour (the plain stair step).
        int steps = 0;
        for (int y = 1; y + 1 < after.rows; ++y)
            for (int x = 1; x + 1 < after.cols; ++x) {
                if (!after.at<uint8_t>(y, x)) continue;
                int neighbours = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) neighbours += (dx || dy) && after.at<uint8_t>(y + dy, x + dx);
                const bool n = after.at<uint8_t>(y - 1, x), e = after.at<uint8_t>(y, x + 1),
                           s = after.at<uint8_t>(y + 1, x), w = after.at<uint8_t>(y, x - 1);
                steps += neighbours == 2 && ((n && e) || (e && s) || (s && w) || (w && n));
            }
        EXPECT_EQ(steps, 0);
    }
}

}  // namespace
}  // namespace contour
