#include "contour/image_header.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace contour {
namespace {

std::vector<uint8_t> png_header(uint32_t width, uint32_t height)
{
    std::vector<uint8_t> b = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    for (uint32_t v : {width, height})
        for (int shift = 24; shift >= 0; shift -= 8) b.push_back(static_cast<uint8_t>(v >> shift));
    b.insert(b.end(), {8, 2, 0, 0, 0, 0, 0, 0, 0});
    return b;
}

TEST(ImageHeader, ReadsPngSizeAndNoticesMissingEnd)
{
    Result<ImageHeader> header = read_image_header(png_header(100000, 100000));
    ASSERT_TRUE(header.ok()) << header.status().to_string();
    EXPECT_EQ(header->type, ImageFileType::png);
    EXPECT_EQ(header->width, 100000);
    EXPECT_EQ(header->height, 100000);
    EXPECT_FALSE(header->complete);
}

TEST(ImageHeader, ReadsJpegFrameHeaderPastOtherSegments)
{
    // SOI, APP0 of length 4, SOF0 (height 480, width 640), EOI.
    const std::vector<uint8_t> jpeg = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x04, 0xAA, 0xBB, 0xFF, 0xC0, 0x00, 0x11,
                                       0x08, 0x01, 0xE0, 0x02, 0x80, 0x03, 0x00, 0x00, 0xFF, 0xD9};
    Result<ImageHeader> header = read_image_header(jpeg);
    ASSERT_TRUE(header.ok()) << header.status().to_string();
    EXPECT_EQ(header->type, ImageFileType::jpeg);
    EXPECT_EQ(header->width, 640);
    EXPECT_EQ(header->height, 480);
    EXPECT_TRUE(header->complete);
}

TEST(ImageHeader, RefusesWhatIsNotAnImage)
{
    EXPECT_EQ(read_image_header({}).status().code(), Errc::parse);
    const std::vector<uint8_t> text = {'p', 'o', 'l', 'y', 'l', 'i', 'n', 'e', '_', 'i', 'd'};
    EXPECT_EQ(read_image_header(text).status().code(), Errc::parse);
    std::vector<uint8_t> cut = png_header(10, 10);
    cut.resize(20);
    EXPECT_EQ(read_image_header(cut).status().code(), Errc::parse);
    EXPECT_EQ(read_image_header(png_header(0, 10)).status().code(), Errc::parse);
}

}  // namespace
}  // namespace contour
