// The V4L2 source against the fake driver: negotiation, the buffer queue,
// sequence numbers and timestamps, frames that show the simulated sketch, and
// every fault answered with a clear Status and nothing left mapped or open.
#include "contour/capture/v4l2_source.hpp"

#include "../core/test_support.hpp"
#include "fake_v4l2_device.hpp"

#include "contour/capture/frame_conversion.hpp"

#include <linux/videodev2.h>

#include <gtest/gtest.h>

#include <cstdlib>

namespace contour::capture {
namespace {

using testing::FakeFaults;
using testing::FakeV4l2Device;
using namespace std::chrono_literals;

void expect_nothing_leaked(const FakeV4l2Device& device)
{
    EXPECT_EQ(device.opens, device.closes) << "file descriptors left open";
    EXPECT_EQ(device.maps, device.unmaps) << "buffers left mapped";
}

std::unique_ptr<FrameSource> started(FakeV4l2Device& device, FrameFormat format, FrameSize size = {640, 480})
{
    std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
    EXPECT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = format;
    config.size = size;
    const Result<CaptureConfig> granted = source->configure(config);
    EXPECT_TRUE(granted.ok()) << granted.status().to_string();
    const Status status = source->start();
    EXPECT_TRUE(status.ok()) << status.to_string();
    return source;
}

double mean_difference(const Image& a, const Image& b)
{
    double diff = 0;
    for (int32_t y = 0; y < a.height(); ++y)
        for (int32_t x = 0; x < 3 * a.width(); ++x) diff += std::abs(a.view().row(y)[x] - b.view().row(y)[x]);
    return diff / (3.0 * a.width() * a.height());
}

TEST(V4l2, ListsFormatsAndSizes)
{
    FakeV4l2Device device(FakeV4l2Device::webcam_formats());
    {
        std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
        ASSERT_TRUE(source->open().ok());
        const Result<std::vector<FormatDescription>> formats = source->list_formats();
        ASSERT_TRUE(formats.ok()) << formats.status().to_string();
        ASSERT_EQ(formats->size(), 3u);
        EXPECT_EQ((*formats)[0].format, FrameFormat::yuyv);
        EXPECT_EQ((*formats)[0].fourcc, V4L2_PIX_FMT_YUYV);
        EXPECT_EQ((*formats)[1].format, FrameFormat::nv12);
        EXPECT_EQ((*formats)[2].format, FrameFormat::mjpeg);
        EXPECT_EQ((*formats)[2].sizes.size(), 3u);
        EXPECT_EQ((*formats)[2].sizes.back(), (FrameSize{1280, 720}));
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, NegotiatesTheNearestSize)
{
    FakeV4l2Device device(FakeV4l2Device::webcam_formats());
    std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::nv12;
    config.size = {700, 500};
    const Result<CaptureConfig> granted = source->configure(config);
    ASSERT_TRUE(granted.ok()) << granted.status().to_string();
    EXPECT_EQ(granted->size, (FrameSize{640, 480}));
    EXPECT_EQ(granted->format, FrameFormat::nv12);
}

class V4l2Formats : public ::testing::TestWithParam<FrameFormat> {};

TEST_P(V4l2Formats, FramesShowTheSketchInOrder)
{
    FakeV4l2Device device(FakeV4l2Device::webcam_formats());
    {
        std::unique_ptr<FrameSource> source = started(device, GetParam(), {320, 240});
        ASSERT_TRUE(device.streaming());
        std::chrono::nanoseconds last{-1};
        for (uint64_t i = 0; i < 10; ++i) {  // more frames than buffers: the queue must cycle
            Result<std::optional<Frame>> frame = source->next_frame(1000ms);
            ASSERT_TRUE(frame.ok()) << frame.status().to_string();
            ASSERT_TRUE(frame->has_value());
            const Frame& f = **frame;
            EXPECT_EQ(f.sequence, i);
            EXPECT_GT(f.timestamp, last);
            last = f.timestamp;
            EXPECT_EQ(f.format, GetParam());
            EXPECT_EQ(f.width, 320);
            if (i == 0 || i == 9) {
                const Result<Image> bgr = frame_to_bgr(f);
                ASSERT_TRUE(bgr.ok()) << bgr.status().to_string();
                EXPECT_LT(mean_difference(*bgr, device.picture(320, 240)), 4.0);
            }
        }
        EXPECT_TRUE(source->stop().ok());
        EXPECT_FALSE(device.streaming());
    }
    expect_nothing_leaked(device);
}

INSTANTIATE_TEST_SUITE_P(Capture, V4l2Formats,
                         ::testing::Values(FrameFormat::yuyv, FrameFormat::nv12, FrameFormat::mjpeg),
                         [](const auto& test_info) { return std::string(frame_format_name(test_info.param)); });

TEST(V4l2, PaddedRowsKeepTheirStride)
{
    FakeFaults faults;
    faults.row_padding = 64;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
    Result<std::optional<Frame>> frame = source->next_frame(1000ms);
    ASSERT_TRUE(frame.ok() && frame->has_value());
    EXPECT_EQ((*frame)->stride, 2 * 320 + 64);
    const Result<Image> bgr = frame_to_bgr(**frame);
    ASSERT_TRUE(bgr.ok()) << bgr.status().to_string();
    EXPECT_LT(mean_difference(*bgr, device.picture(320, 240)), 4.0);
}

TEST(V4l2, UnofferedFormatIsUnsupported)
{
    FakeV4l2Device device({{V4L2_PIX_FMT_MJPEG, {{640, 480}}}});
    {
        std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
        ASSERT_TRUE(source->open().ok());
        CaptureConfig config;
        config.format = FrameFormat::yuyv;
        const Result<CaptureConfig> granted = source->configure(config);
        ASSERT_FALSE(granted.ok());
        EXPECT_EQ(granted.status().code(), Errc::unsupported);
        EXPECT_NE(granted.status().message().find("MJPG"), std::string::npos) << granted.status().message();
        EXPECT_EQ(source->start().code(), Errc::invalid_argument);
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, DriverSubstitutingTheFormatIsUnsupported)
{
    FakeFaults faults;
    faults.substitute_format = true;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::mjpeg;
    const Result<CaptureConfig> granted = source->configure(config);
    ASSERT_FALSE(granted.ok());
    EXPECT_EQ(granted.status().code(), Errc::unsupported);
    EXPECT_NE(granted.status().message().find("the driver set YUYV"), std::string::npos) << granted.status().message();
}

TEST(V4l2, SpuriousEagainIsWaitedOut)
{
    FakeFaults faults;
    faults.eagain_before_frame = 3;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
    for (uint64_t i = 0; i < 3; ++i) {
        Result<std::optional<Frame>> frame = source->next_frame(5000ms);
        ASSERT_TRUE(frame.ok()) << frame.status().to_string();
        ASSERT_TRUE(frame->has_value());
        EXPECT_EQ((*frame)->sequence, i);
    }
}

TEST(V4l2, PollTimeoutIsNoFrameNotAnError)
{
    FakeFaults faults;
    faults.never_ready = true;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    {
        std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
        Result<std::optional<Frame>> frame = source->next_frame(10ms);
        ASSERT_TRUE(frame.ok()) << frame.status().to_string();
        EXPECT_FALSE(frame->has_value());
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, UnplugMidStreamIsADeviceErrorAndLeaksNothing)
{
    FakeFaults faults;
    faults.unplug_after = 2;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    {
        std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
        ASSERT_TRUE(source->next_frame(1000ms).ok());
        ASSERT_TRUE(source->next_frame(1000ms).ok());
        Result<std::optional<Frame>> frame = source->next_frame(1000ms);
        ASSERT_FALSE(frame.ok());
        EXPECT_EQ(frame.status().code(), Errc::device);
        EXPECT_NE(frame.status().message().find("unplugged"), std::string::npos) << frame.status().message();
        EXPECT_TRUE(source->stop().ok());  // the buffers are released even though the device is gone
        EXPECT_EQ(device.maps, device.unmaps);
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, UnplugWhileWaitingIsReportedFromDqbuf)
{
    FakeFaults faults;
    faults.unplug_in_poll = 1;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    {
        std::unique_ptr<FrameSource> source = started(device, FrameFormat::nv12, {320, 240});
        ASSERT_TRUE(source->next_frame(1000ms).ok());
        Result<std::optional<Frame>> frame = source->next_frame(1000ms);
        ASSERT_FALSE(frame.ok());
        EXPECT_EQ(frame.status().code(), Errc::device);
        EXPECT_NE(frame.status().message().find("unplugged"), std::string::npos) << frame.status().message();
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, ShortFrameIsAnErrorAndTheStreamGoesOn)
{
    FakeFaults faults;
    faults.short_frame = 1;
    FakeV4l2Device device(FakeV4l2Device::webcam_formats(), faults);
    {
        std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
        ASSERT_TRUE(source->next_frame(1000ms).ok());
        Result<std::optional<Frame>> frame = source->next_frame(1000ms);
        ASSERT_FALSE(frame.ok());
        EXPECT_EQ(frame.status().code(), Errc::device);
        EXPECT_NE(frame.status().message().find("short frame 1"), std::string::npos) << frame.status().message();
        frame = source->next_frame(1000ms);
        ASSERT_TRUE(frame.ok() && frame->has_value()) << frame.status().to_string();
        EXPECT_EQ((*frame)->sequence, 2u);
    }
    expect_nothing_leaked(device);
}

TEST(V4l2, MissingDeviceAndMisuseAreClearErrors)
{
    FakeV4l2Device device(FakeV4l2Device::webcam_formats());
    std::unique_ptr<FrameSource> missing = make_v4l2_source("/nonexistent/video9", device.seam());
    const Status opened = missing->open();
    EXPECT_EQ(opened.code(), Errc::device);
    EXPECT_NE(opened.message().find("/nonexistent/video9: cannot open"), std::string::npos) << opened.message();

    std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
    EXPECT_EQ(source->list_formats().status().code(), Errc::invalid_argument);
    EXPECT_EQ(source->next_frame(1ms).status().code(), Errc::invalid_argument);
    ASSERT_TRUE(source->open().ok());
    EXPECT_EQ(source->open().code(), Errc::invalid_argument);
    EXPECT_EQ(source->start().code(), Errc::invalid_argument);
    CaptureConfig config;
    config.buffer_count = 0;
    EXPECT_EQ(source->configure(config).status().code(), Errc::invalid_argument);
}

TEST(V4l2, RestartAfterStopReusesTheDevice)
{
    FakeV4l2Device device(FakeV4l2Device::webcam_formats());
    {
        std::unique_ptr<FrameSource> source = started(device, FrameFormat::yuyv, {320, 240});
        ASSERT_TRUE(source->next_frame(1000ms).ok());
        ASSERT_TRUE(source->stop().ok());
        CaptureConfig config;
        config.format = FrameFormat::mjpeg;
        config.size = {320, 240};
        ASSERT_TRUE(source->configure(config).ok());
        ASSERT_TRUE(source->start().ok());
        Result<std::optional<Frame>> frame = source->next_frame(1000ms);
        ASSERT_TRUE(frame.ok() && frame->has_value());
        EXPECT_EQ((*frame)->format, FrameFormat::mjpeg);
        EXPECT_EQ((*frame)->sequence, 0u);
    }
    expect_nothing_leaked(device);
}

}  // namespace
}  // namespace contour::capture
