// Bad input is answered with a clear error, before anything large is allocated.
#include "contour/image_io.hpp"
#include "contour/vectorize/vectorize.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <string>
#include <vector>

namespace contour {
namespace {

std::vector<uint8_t> jpeg_of_a_sketch(int width, int height)
{
    cv::Mat page(height, width, CV_8UC3, cv::Scalar(230, 235, 240));
    cv::line(page, {10, 10}, {width - 10, height - 10}, cv::Scalar(30, 30, 30), 3);
    std::vector<uint8_t> bytes;
    cv::imencode(".jpg", page, bytes);
    return bytes;
}

// decode + vectorize, as the command does.
Status vectorize_bytes(const std::vector<uint8_t>& bytes)
{
    Result<Image> image = decode_image(bytes);
    if (!image.ok()) return image.status();
    return vectorize_image(image->view()).status();
}

TEST(BadInput, NotAnImage)
{
    const std::string text = "polyline_id,x,y\n0,1,2\n";
    const Status s = vectorize_bytes(std::vector<uint8_t>(text.begin(), text.end()));
    EXPECT_EQ(s.code(), Errc::parse) << s.to_string();
}

TEST(BadInput, EmptyFileAndEmptyView)
{
    EXPECT_EQ(vectorize_bytes({}).code(), Errc::parse);
    EXPECT_EQ(vectorize_image(ImageView{}).status().code(), Errc::invalid_argument);
}

TEST(BadInput, OnePixelImage)
{
    cv::Mat one(1, 1, CV_8UC3, cv::Scalar(0, 0, 0));
    std::vector<uint8_t> png;
    cv::imencode(".png", one, png);
    const Status s = vectorize_bytes(png);
    EXPECT_EQ(s.code(), Errc::invalid_argument);
    EXPECT_NE(s.message().find("1 x 1 pixels, too small"), std::string::npos) << s.message();
}

TEST(BadInput, TruncatedJpeg)
{
    std::vector<uint8_t> bytes = jpeg_of_a_sketch(640, 480);
    bytes.resize(bytes.size() / 2);
    const Status s = vectorize_bytes(bytes);
    EXPECT_EQ(s.code(), Errc::parse);
    EXPECT_NE(s.message().find("truncated"), std::string::npos) << s.message();
}

// A PNG whose header claims 100 000 x 100 000 pixels (40 GB decoded), and a
// JPEG claiming its format's largest size: refused from the header alone.
TEST(BadInput, HugeClaimedSizeIsRefusedWithoutAllocating)
{
    cv::Mat small(48, 64, CV_8UC3, cv::Scalar(200, 200, 200));
    std::vector<uint8_t> png;
    cv::imencode(".png", small, png);
    auto put32 = [&](size_t at, uint32_t v) {
        for (int k = 0; k < 4; ++k) png[at + static_cast<size_t>(k)] = static_cast<uint8_t>(v >> (24 - 8 * k));
    };
    put32(16, 100000);  // IHDR width
    put32(20, 100000);  // IHDR height
    const Status s = vectorize_bytes(png);
    EXPECT_EQ(s.code(), Errc::out_of_memory) << s.to_string();
    EXPECT_NE(s.message().find("100000 x 100000"), std::string::npos) << s.message();

    std::vector<uint8_t> jpeg = jpeg_of_a_sketch(64, 48);
    bool patched = false;
    for (size_t i = 0; i + 8 < jpeg.size() && !patched; ++i)
        if (jpeg[i] == 0xFF && (jpeg[i + 1] == 0xC0 || jpeg[i + 1] == 0xC2)) {
            for (const size_t k : {i + 5, i + 6, i + 7, i + 8}) jpeg[k] = 0xFF;  // 65535 x 65535
            patched = true;
        }
    ASSERT_TRUE(patched);
    EXPECT_EQ(vectorize_bytes(jpeg).code(), Errc::out_of_memory);
}

TEST(BadInput, OptionsOutOfRange)
{
    cv::Mat page(200, 200, CV_8UC1, cv::Scalar(230));
    const ImageView view{page.data, 200, 200, 200, PixelFormat::gray8};
    VectorizeOptions o = default_vectorize_options(200, 200);
    o.simplify_tolerance = -1;
    EXPECT_EQ(vectorize_image(view, CropRegion::whole_image(), o).status().code(), Errc::invalid_argument);
    o = default_vectorize_options(200, 200);
    o.bilateral_sigma_color = std::nan("");
    EXPECT_EQ(vectorize_image(view, CropRegion::whole_image(), o).status().code(), Errc::invalid_argument);
}

TEST(BadInput, BlankPageGivesNoLines)
{
    cv::Mat page(300, 400, CV_8UC1);
    cv::randn(page, 225, 6);
    const ImageView view{page.data, 400, 300, 400, PixelFormat::gray8};
    Result<VectorizeResult> result = vectorize_image(view);
    ASSERT_TRUE(result.ok());
    EXPECT_TRUE(result->polylines.empty());
}

}  // namespace
}  // namespace contour
