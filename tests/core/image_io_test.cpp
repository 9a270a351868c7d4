#include "contour/image_io.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

// The encoded bytes of `image` saved with `extension`.
std::string encoded(const Image& image, const std::string& extension, const char* name)
{
    const auto dir = testing::scratch_dir(name);
    const std::string path = (dir / ("image" + extension)).string();
    EXPECT_TRUE(save_image(path, image.view()).ok());
    return read_all(path);
}

void put_be16(std::string& bytes, size_t at, uint32_t v)
{
    bytes[at] = static_cast<char>(v >> 8);
    bytes[at + 1] = static_cast<char>(v);
}

Image uniform_image(int width, int height)
{
    Image image = Image::allocate(width, height, PixelFormat::gray8).value();
    std::fill(image.data(), image.data() + static_cast<size_t>(width) * height, uint8_t{140});
    return image;
}

TEST(ImageIo, AFileTooShortForTheSizeItsHeaderClaimsIsRefusedBeforeDecoding)
{
    // Small, whole files (each with its end marker) whose headers are rewritten to
    // claim 16384 x 16384 pixels: within the size limit, but the decoder would pad
    // the missing data out to gigabytes.
    std::string jpeg = encoded(gradient_image(64, 48), ".jpg", "image_io_short_jpeg");
    const size_t sof = jpeg.find("\xFF\xC0");
    ASSERT_NE(sof, std::string::npos);
    put_be16(jpeg, sof + 5, 16384);
    put_be16(jpeg, sof + 7, 16384);

    std::string png = encoded(gradient_image(8, 8), ".png", "image_io_short_png");
    for (size_t field : {16u, 20u}) {
        put_be16(png, field, 0);
        put_be16(png, field + 2, 16384);
    }

    std::string bmp = encoded(gradient_image(8, 8), ".bmp", "image_io_short_bmp");
    bmp[2] = bmp[3] = bmp[4] = bmp[5] = 0;  // no declared file size to give it away
    for (size_t field : {18u, 22u}) {
        bmp[field] = 0;
        bmp[field + 1] = 0x40;  // 16384, little-endian
        bmp[field + 2] = bmp[field + 3] = 0;
    }

    for (const std::string* bytes : {&jpeg, &png, &bmp}) {
        Result<Image> result = decode_image(as_bytes(*bytes));
        ASSERT_FALSE(result.ok());
        EXPECT_EQ(result.status().code(), Errc::parse);
        EXPECT_NE(result.status().message().find("cannot hold 16384 x 16384 pixels"), std::string::npos)
            << result.status().message();
    }
}

TEST(ImageIo, TheMostCompressibleWholeImagesStillDecode)
{
    // One grey level over 2048 x 2048 pixels is as small as these encoders make a
    // file of that size: the bound on the bytes must stay below it.
    const Image flat = uniform_image(2048, 2048);
    for (const char* extension : {".jpg", ".png", ".bmp"}) {
        const std::string bytes = encoded(flat, extension, "image_io_flat");
        Result<Image> decoded = decode_image(as_bytes(bytes));
        ASSERT_TRUE(decoded.ok()) << extension << ": " << decoded.status().to_string();
        EXPECT_EQ(decoded->width(), 2048);
        EXPECT_EQ(decoded->height(), 2048);
    }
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
