#include "contour/image.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace contour {
namespace {

TEST(Image, ValidateRefusesBadViews)
{
    uint8_t pixels[16] = {};
    EXPECT_TRUE(validate_image({pixels, 4, 4, 4, PixelFormat::gray8}).ok());
    EXPECT_EQ(validate_image({nullptr, 4, 4, 4, PixelFormat::gray8}).code(), Errc::invalid_argument);
    EXPECT_EQ(validate_image({pixels, 0, 4, 4, PixelFormat::gray8}).code(), Errc::invalid_argument);
    EXPECT_EQ(validate_image({pixels, 4, -1, 4, PixelFormat::gray8}).code(), Errc::invalid_argument);
    EXPECT_EQ(validate_image({pixels, 4, 4, 3, PixelFormat::gray8}).code(), Errc::invalid_argument);
    EXPECT_EQ(validate_image({pixels, 4, 4, 4, static_cast<PixelFormat>(99)}).code(), Errc::invalid_argument);
    EXPECT_EQ(validate_image({pixels, 100000, 100000, 100000, PixelFormat::gray8}).code(), Errc::out_of_memory);
}

TEST(Image, CopyOfHonoursStride)
{
    // 2 x 2 BGR with 2 bytes of padding per row.
    const uint8_t padded[16] = {1, 2, 3, 4, 5, 6, 99, 99, 7, 8, 9, 10, 11, 12, 99, 99};
    Result<Image> copy = Image::copy_of({padded, 2, 2, 8, PixelFormat::bgr8});
    ASSERT_TRUE(copy.ok()) << copy.status().to_string();
    EXPECT_EQ(copy->stride(), 6);
    EXPECT_EQ(copy->row(1)[0], 7);
    EXPECT_EQ(copy->row(1)[5], 12);
}

TEST(Image, AllocateRefusesHugeSizesWithoutAllocating)
{
    Result<Image> huge = Image::allocate(1 << 16, 1 << 16, PixelFormat::bgr8);
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(huge.status().code(), Errc::out_of_memory);
}

}  // namespace
}  // namespace contour
