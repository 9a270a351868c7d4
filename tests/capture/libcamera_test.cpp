// The libcamera source's mapping and conversion logic (no camera needed), and
// a real enumeration that runs where cameras exist and skips elsewhere.
#include "libcamera_mapping.hpp"

#include "contour/capture/frame_conversion.hpp"
#include "contour/capture/libcamera_source.hpp"

#include "../core/test_support.hpp"

#include <libcamera/formats.h>

#include <gtest/gtest.h>

#include <map>

namespace contour::capture {
namespace {

using namespace std::chrono_literals;

TEST(Libcamera, RolesAndFormatsMapBothWays)
{
    EXPECT_EQ(libcamera_role(StreamRole::still), libcamera::StreamRole::StillCapture);
    EXPECT_EQ(libcamera_role(StreamRole::viewfinder), libcamera::StreamRole::Viewfinder);
    for (const FrameFormat f : {FrameFormat::yuyv, FrameFormat::nv12, FrameFormat::mjpeg, FrameFormat::bgr8}) {
        const std::optional<FrameFormat> back = frame_format_of(libcamera_format_of(f));
        ASSERT_TRUE(back.has_value()) << frame_format_name(f);
        EXPECT_EQ(*back, f);
    }
    EXPECT_EQ(libcamera_format_of(FrameFormat::bgr8), libcamera::formats::RGB888);  // DRM order: B G R in memory
    EXPECT_FALSE(frame_format_of(libcamera::formats::SRGGB10).has_value());
}

TEST(Libcamera, OfferedFormatsAreDescribedSmallestFirst)
{
    const std::map<libcamera::PixelFormat, std::vector<libcamera::SizeRange>> offered{
        {libcamera::formats::NV12, {libcamera::SizeRange({1920, 1080}), libcamera::SizeRange({640, 480})}},
        {libcamera::formats::SRGGB10, {libcamera::SizeRange({4056, 3040})}},
        {libcamera::formats::YUYV, {libcamera::SizeRange({320, 240}, {2592, 1944})}},
    };
    const std::vector<FormatDescription> described = describe_formats(libcamera::StreamFormats(offered));
    ASSERT_EQ(described.size(), 2u);  // the raw Bayer format has no converter
    const auto nv12 = std::find_if(described.begin(), described.end(),
                                   [](const FormatDescription& d) { return d.format == FrameFormat::nv12; });
    ASSERT_NE(nv12, described.end());
    EXPECT_EQ(nv12->fourcc, libcamera::formats::NV12.fourcc());
    ASSERT_EQ(nv12->sizes.size(), 2u);
    EXPECT_EQ(nv12->sizes[0], (FrameSize{640, 480}));
    EXPECT_EQ(nv12->sizes[1], (FrameSize{1920, 1080}));
    const auto yuyv = std::find_if(described.begin(), described.end(),
                                   [](const FormatDescription& d) { return d.format == FrameFormat::yuyv; });
    ASSERT_NE(yuyv, described.end());
    // A range is offered as the standard sizes inside it (libcamera's StreamFormats::sizes).
    ASSERT_FALSE(yuyv->sizes.empty());
    EXPECT_NE(std::find(yuyv->sizes.begin(), yuyv->sizes.end(), FrameSize{640, 480}), yuyv->sizes.end());
    for (const FrameSize& s : yuyv->sizes) {
        EXPECT_TRUE(s.width >= 320 && s.width <= 2592 && s.height >= 240 && s.height <= 1944)
            << s.width << "x" << s.height;
    }
}

TEST(Libcamera, ConfigurationIsAppliedAndTheGrantChecked)
{
    CaptureConfig wanted;
    wanted.format = FrameFormat::nv12;
    wanted.size = {1000, 700};
    wanted.role = StreamRole::still;
    wanted.buffer_count = 3;
    libcamera::StreamConfiguration stream;
    apply_config(wanted, stream);
    EXPECT_EQ(stream.pixelFormat, libcamera::formats::NV12);
    EXPECT_EQ(stream.size, libcamera::Size(1000, 700));
    EXPECT_EQ(stream.bufferCount, 3u);

    stream.size = libcamera::Size(1280, 720);  // what validate() adjusts to
    Result<CaptureConfig> granted = granted_config(wanted, libcamera::CameraConfiguration::Adjusted, stream);
    ASSERT_TRUE(granted.ok()) << granted.status().to_string();
    EXPECT_EQ(granted->size, (FrameSize{1280, 720}));
    EXPECT_EQ(granted->role, StreamRole::still);

    stream.pixelFormat = libcamera::formats::XRGB8888;
    granted = granted_config(wanted, libcamera::CameraConfiguration::Adjusted, stream);
    ASSERT_FALSE(granted.ok());
    EXPECT_EQ(granted.status().code(), Errc::unsupported);
    EXPECT_NE(granted.status().message().find("XRGB8888"), std::string::npos) << granted.status().message();

    stream.pixelFormat = libcamera::formats::NV12;
    EXPECT_EQ(granted_config(wanted, libcamera::CameraConfiguration::Invalid, stream).status().code(),
              Errc::unsupported);
}

TEST(Libcamera, TwoPlaneNv12BufferBecomesOneFrame)
{
    CaptureConfig config;
    config.format = FrameFormat::nv12;
    config.size = {4, 2};
    // Luma mid-grey, chroma neutral: every pixel decodes to grey.
    const std::vector<uint8_t> luma(8 * 2, 126), chroma(8 * 1, 128);
    Result<Frame> frame = assemble_frame(config, 8, {luma, chroma}, 41, 123'456'789);
    ASSERT_TRUE(frame.ok()) << frame.status().to_string();
    EXPECT_EQ(frame->sequence, 41u);
    EXPECT_EQ(frame->timestamp, std::chrono::nanoseconds(123'456'789));
    EXPECT_EQ(frame->data.size(), 24u);
    const Result<Image> bgr = frame_to_bgr(*frame);
    ASSERT_TRUE(bgr.ok()) << bgr.status().to_string();
    for (int32_t x = 0; x < 3 * 4; ++x) EXPECT_NEAR(bgr->view().row(1)[x], 128, 2);

    const std::vector<uint8_t> short_chroma(4, 128);
    const Result<Frame> short_frame = assemble_frame(config, 8, {luma, short_chroma}, 42, 0);
    ASSERT_FALSE(short_frame.ok());
    EXPECT_EQ(short_frame.status().code(), Errc::device);
}

TEST(Libcamera, RealCamerasWhenThereAreAny)
{
    const Result<std::vector<std::string>> cameras = list_libcamera_cameras();
    if (!cameras.ok() || cameras->empty()) GTEST_SKIP() << "no libcamera camera on this machine";
    std::unique_ptr<FrameSource> source = make_libcamera_source(cameras->front());
    ASSERT_TRUE(source->open().ok());
    const Result<std::vector<FormatDescription>> formats = source->list_formats();
    ASSERT_TRUE(formats.ok()) << formats.status().to_string();
    if (formats->empty()) GTEST_SKIP() << "the camera offers no format we convert";
    CaptureConfig config;
    config.format = formats->front().format;
    config.size = formats->front().sizes.front();
    ASSERT_TRUE(source->configure(config).ok());
    ASSERT_TRUE(source->start().ok());
    Result<std::optional<Frame>> frame = source->next_frame(5000ms);
    ASSERT_TRUE(frame.ok()) << frame.status().to_string();
    EXPECT_TRUE(source->stop().ok());
}

TEST(Libcamera, UnknownCameraIsNotFound)
{
    std::unique_ptr<FrameSource> source = make_libcamera_source("/no/such/camera");
    const Status opened = source->open();
    ASSERT_FALSE(opened.ok());
    // Without a working camera manager the failure is the manager's, not the id's.
    EXPECT_TRUE(opened.code() == Errc::not_found || opened.code() == Errc::device) << opened.to_string();
    EXPECT_NE(opened.message().find("libcamera:/no/such/camera"), std::string::npos) << opened.message();
}

}  // namespace
}  // namespace contour::capture
