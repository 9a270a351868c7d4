#include "contour/image_io.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace contour {
namespace {

Image gradient_image(int width, int height)
{
    Image image = Image::allocate(width, height, PixelFormat::bgr8).value();
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            image.row(y)[3 * x + 0] = static_cast<uint8_t>(x * 7);
            image.row(y)[3 * x + 1] = static_cast<uint8_t>(y * 5);
            image.row(y)[3 * x + 2] = static_cast<uint8_t>(x + y);
        }
    return image;
}

std::string read_all(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::span<const uint8_t> as_bytes(const std::string& s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

TEST(ImageIo, PngRoundTripIsExact)
{
    const auto dir = testing::scratch_dir("image_io_png");
    const Image original = gradient_image(37, 21);
    const std::string path = (dir / "page.png").string();
    ASSERT_TRUE(save_image(path, original.view()).ok());

    Result<Image> loaded = load_image(path);
    ASSERT_TRUE(loaded.ok()) << loaded.status().to_string();
    ASSERT_EQ(loaded->width(), 37);
    ASSERT_EQ(loaded->height(), 21);
    ASSERT_EQ(loaded->format(), PixelFormat::bgr8);
    EXPECT_TRUE(std::equal(original.data(), original.data() + 37 * 21 * 3, loaded->data()));
}

TEST(ImageIo, TruncatedJpegIsAClearError)
{
    const auto dir = testing::scratch_dir("image_io_jpeg");
    const std::string path = (dir / "page.jpg").string();
    ASSERT_TRUE(save_image(path, gradient_image(64, 48).view()).ok());
    const std::string whole = read_all(path);
    ASSERT_TRUE(decode_image(as_bytes(whole)).ok());

    const std::string cut = whole.substr(0, whole.size() / 2);
    Result<Image> result = decode_image(as_bytes(cut));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.status().code(), Errc::parse);
    EXPECT_NE(result.status().message().find("truncated"), std::string::npos) << result.status().message();
}

TEST(ImageIo, ForgedHugeHeaderIsRefusedBeforeDecoding)
{
    // A valid PNG whose IHDR is rewritten to claim 100 000 x 100 000 pixels.
    const auto dir = testing::scratch_dir("image_io_forged");
    const std::string path = (dir / "small.png").string();
    ASSERT_TRUE(save_image(path, gradient_image(8, 8).view()).ok());
    std::string bytes = read_all(path);
    for (int field = 0; field < 2; ++field) {
        const uint32_t claim = 100000;
        for (int i = 0; i < 4; ++i) bytes[16 + 4 * field + i] = static_cast<char>(claim >> (24 - 8 * i));
    }
    Result<Image> result = decode_image(as_bytes(bytes));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.status().code(), Errc::out_of_memory);
    EXPECT_NE(result.status().message().find("100000 x 100000"), std::string::npos) << result.status().message();
}

TEST(ImageIo, NotAnImageAndMissingFile)
{
    const std::string text = "polyline_id,x,y\n1,2,3\n";
    EXPECT_EQ(decode_image(as_bytes(text)).status().code(), Errc::parse);
    EXPECT_EQ(decode_image({}).status().code(), Errc::parse);
    Result<Image> missing = load_image("/nonexistent/dir/page.png");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.status().code(), Errc::io);
}

TEST(ImageIo, OpenCvErrorBecomesStatusInsteadOfTerminating)
{
    // imencode throws cv::Exception for an extension it has no encoder for;
    // the core must hand that back as a Status, and write nothing.
    const auto dir = testing::scratch_dir("image_io_bad_ext");
    const std::string path = (dir / "page.unknownformat").string();
    const Status status = save_image(path, gradient_image(4, 4).view());
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find("OpenCV"), std::string::npos) << status.message();
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(ImageIo, ToGrayConvertsEveryFormat)
{
    const Image bgr = gradient_image(5, 3);
    Result<Image> gray = to_gray(bgr.view());
    ASSERT_TRUE(gray.ok());
    EXPECT_EQ(gray->format(), PixelFormat::gray8);
    // BT.601 weights on (B, G, R) = (14, 5, 3) at x = 2, y = 1.
    EXPECT_NEAR(gray->row(1)[2], 0.114 * 14 + 0.587 * 5 + 0.299 * 3, 1.0);

    ImageView rgb_view = bgr.view();
    rgb_view.format = PixelFormat::rgb8;
    ASSERT_TRUE(to_gray(rgb_view).ok());
    EXPECT_EQ(to_gray({nullptr, 5, 3, 15, PixelFormat::bgr8}).status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour
