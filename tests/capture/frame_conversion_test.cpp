// YUYV, NV12 and MJPEG to BGR against patterns whose colours are known.
#include "contour/capture/frame_conversion.hpp"

#include "../core/test_support.hpp"
#include "fake_v4l2_device.hpp"

#include "contour/image_io.hpp"
#include "contour/sketchsim/sketch.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace contour::capture {
namespace {

// BT.601 limited-range codes of the primaries and the grey ends (ITU-R BT.601 tables).
struct KnownColour {
    uint8_t y, u, v;
    Bgr bgr;
};
const KnownColour kColours[] = {
    {16, 128, 128, {0, 0, 0}},       {235, 128, 128, {255, 255, 255}}, {81, 90, 240, {0, 0, 255}},
    {145, 54, 34, {0, 255, 0}},      {41, 240, 110, {255, 0, 0}},      {126, 128, 128, {128, 128, 128}},
};

void expect_near(Bgr got, Bgr want, int tolerance)
{
    EXPECT_LE(std::abs(got.b - want.b), tolerance) << int{got.b} << " vs " << int{want.b};
    EXPECT_LE(std::abs(got.g - want.g), tolerance) << int{got.g} << " vs " << int{want.g};
    EXPECT_LE(std::abs(got.r - want.r), tolerance) << int{got.r} << " vs " << int{want.r};
}

Bgr pixel(const Image& image, int32_t x, int32_t y)
{
    const uint8_t* p = image.view().row(y) + 3 * x;
    return {p[0], p[1], p[2]};
}

TEST(Conversion, KnownYuvColours)
{
    for (const KnownColour& c : kColours) expect_near(yuv_to_bgr(c.y, c.u, c.v), c.bgr, 3);
}

// Six colour bars, two pixels each, on two rows; rows padded past the pixels.
Frame yuyv_bars(int32_t padding)
{
    Frame frame;
    frame.format = FrameFormat::yuyv;
    frame.width = 12;
    frame.height = 2;
    frame.stride = 2 * frame.width + padding;
    frame.data.assign(static_cast<size_t>(frame.stride) * frame.height, 0xee);
    for (int32_t y = 0; y < frame.height; ++y)
        for (int32_t bar = 0; bar < 6; ++bar) {
            uint8_t* p = frame.data.data() + y * frame.stride + 4 * bar;
            const KnownColour& c = kColours[bar];
            p[0] = c.y, p[1] = c.u, p[2] = c.y, p[3] = c.v;
        }
    return frame;
}

TEST(Conversion, YuyvBarsWithPaddedRows)
{
    const Result<Image> image = frame_to_bgr(yuyv_bars(8));
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    ASSERT_EQ(image->format(), PixelFormat::bgr8);
    for (int32_t y = 0; y < 2; ++y)
        for (int32_t x = 0; x < 12; ++x) expect_near(pixel(*image, x, y), kColours[x / 2].bgr, 3);
}

TEST(Conversion, Nv12QuadrantsWithPaddedRows)
{
    // Four 2x2 blocks, one colour each: the chroma plane holds one U V pair per block.
    Frame frame;
    frame.format = FrameFormat::nv12;
    frame.width = 4;
    frame.height = 4;
    frame.stride = 6;
    frame.data.assign(static_cast<size_t>(frame.stride) * 6, 0xee);
    const int colour_of_block[2][2] = {{2, 3}, {4, 1}};
    for (int32_t y = 0; y < 4; ++y)
        for (int32_t x = 0; x < 4; ++x) frame.data[y * frame.stride + x] = kColours[colour_of_block[y / 2][x / 2]].y;
    for (int32_t by = 0; by < 2; ++by)
        for (int32_t bx = 0; bx < 2; ++bx) {
            uint8_t* uv = frame.data.data() + 4 * frame.stride + by * frame.stride + 2 * bx;
            uv[0] = kColours[colour_of_block[by][bx]].u;
            uv[1] = kColours[colour_of_block[by][bx]].v;
        }
    const Result<Image> image = frame_to_bgr(frame);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    for (int32_t y = 0; y < 4; ++y)
        for (int32_t x = 0; x < 4; ++x) expect_near(pixel(*image, x, y), kColours[colour_of_block[y / 2][x / 2]].bgr, 3);
}

TEST(Conversion, MjpegDecodesTheSketchPhoto)
{
    sketchsim::SketchOptions options = sketchsim::varied_sketch_options(3, 320, 240);
    options.jpeg_quality = 90;
    const sketchsim::SimulatedSketch sketch = sketchsim::generate_sketch(options);
    Frame frame;
    frame.format = FrameFormat::mjpeg;
    frame.width = 320;
    frame.height = 240;
    frame.data = sketch.encoded;
    const Result<Image> image = frame_to_bgr(frame);
    ASSERT_TRUE(image.ok()) << image.status().to_string();
    ASSERT_EQ(image->width(), 320);
    ASSERT_EQ(image->height(), 240);
    // The photo is the decoded JPEG itself, so the two agree to decoder rounding.
    double diff = 0;
    for (int32_t y = 0; y < 240; ++y)
        for (int32_t x = 0; x < 3 * 320; ++x) diff += std::abs(image->view().row(y)[x] - sketch.photo.view().row(y)[x]);
    EXPECT_LT(diff / (320.0 * 240 * 3), 1.0);
}

TEST(Conversion, SketchSurvivesYuyvAndNv12)
{
    testing::FakeV4l2Device device(testing::FakeV4l2Device::webcam_formats());
    const Image& photo = device.picture(320, 240);
    for (const FrameFormat format : {FrameFormat::yuyv, FrameFormat::nv12}) {
        Frame frame;
        frame.format = format;
        frame.width = 320;
        frame.height = 240;
        frame.stride = minimum_stride(format, 320);
        frame.data = format == FrameFormat::yuyv ? testing::bgr_to_yuyv(photo, frame.stride)
                                                 : testing::bgr_to_nv12(photo, frame.stride);
        const Result<Image> image = frame_to_bgr(frame);
        ASSERT_TRUE(image.ok()) << image.status().to_string();
        double diff = 0;
        for (int32_t y = 0; y < 240; ++y)
            for (int32_t x = 0; x < 3 * 320; ++x) diff += std::abs(image->view().row(y)[x] - photo.view().row(y)[x]);
        // Chroma subsampling blurs colour edges only; ink on paper is nearly grey.
        EXPECT_LT(diff / (320.0 * 240 * 3), 4.0) << frame_format_name(format);
    }
}

TEST(Conversion, ShortAndMalformedFramesAreRefused)
{
    Frame frame = yuyv_bars(0);
    frame.data.resize(frame.data.size() - 1);
    Result<Image> image = frame_to_bgr(frame);
    ASSERT_FALSE(image.ok());
    EXPECT_EQ(image.status().code(), Errc::parse);
    EXPECT_NE(image.status().message().find("short frame"), std::string::npos) << image.status().message();

    frame = yuyv_bars(0);
    frame.stride = 10;
    EXPECT_EQ(frame_to_bgr(frame).status().code(), Errc::parse);

    frame = yuyv_bars(0);
    frame.width = 11;
    EXPECT_EQ(frame_to_bgr(frame).status().code(), Errc::parse);

    Frame jpeg;
    jpeg.format = FrameFormat::mjpeg;
    jpeg.data = {0xff, 0xd8, 0xff, 0xe0, 0x00};
    EXPECT_FALSE(frame_to_bgr(jpeg).ok());
    jpeg.data.clear();
    EXPECT_EQ(frame_to_bgr(jpeg).status().code(), Errc::parse);
}

TEST(Conversion, FormatNamesRoundTrip)
{
    for (const FrameFormat f : {FrameFormat::yuyv, FrameFormat::nv12, FrameFormat::mjpeg, FrameFormat::bgr8}) {
        FrameFormat parsed = FrameFormat::bgr8;
        ASSERT_TRUE(parse_frame_format(frame_format_name(f), parsed));
        EXPECT_EQ(parsed, f);
    }
    FrameFormat unused = FrameFormat::bgr8;
    EXPECT_FALSE(parse_frame_format("h264", unused));
}

}  // namespace
}  // namespace contour::capture
