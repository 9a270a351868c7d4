// A paused CaptureThread stops its source and takes no frames; a still asked
// for meanwhile starts the source for that frame only; resuming starts it again.
// On the simulated camera, behind a wrapper that counts the calls it gets, and
// on the fake V4L2 driver: paused, the stream is off and its buffers unmapped.
#include "contour/capture/capture_thread.hpp"
#include "contour/capture/sim_source.hpp"
#include "contour/capture/v4l2_source.hpp"

#include "fake_v4l2_device.hpp"

#include "../core/test_support.hpp"

#include "contour/image_io.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

namespace contour::capture {
namespace {

using namespace std::chrono_literals;

struct Calls {
    std::atomic<int> starts{0}, stops{0}, next_frames{0};
};

class CountingSource : public FrameSource {
public:
    CountingSource(std::unique_ptr<FrameSource> inner, Calls& calls) : inner_(std::move(inner)), calls_(calls) {}
    const std::string& name() const override { return inner_->name(); }
    Status open() override { return inner_->open(); }
    Result<std::vector<FormatDescription>> list_formats() override { return inner_->list_formats(); }
    Result<CaptureConfig> configure(const CaptureConfig& wanted) override { return inner_->configure(wanted); }
    Status start() override
    {
        ++calls_.starts;
        return inner_->start();
    }
    Result<std::optional<Frame>> next_frame(std::chrono::milliseconds timeout) override
    {
        ++calls_.next_frames;
        return inner_->next_frame(timeout);
    }
    Status stop() override
    {
        ++calls_.stops;
        return inner_->stop();
    }

private:
    std::unique_ptr<FrameSource> inner_;
    Calls& calls_;
};

// Waits (up to a minute, for a loaded machine) until the thread's source is in the state asked for.
bool wait_streaming(const CaptureThread& thread, bool streaming)
{
    for (int i = 0; i < 6000 && thread.streaming() != streaming; ++i) std::this_thread::sleep_for(10ms);
    return thread.streaming() == streaming;
}

void drain(FrameQueue& queue)
{
    while (queue.pop(0ms)) {
    }
}

TEST(CaptureThread, APausedThreadStopsTheSourceAndTakesNoFramesUntilResumedOrAskedForAStill)
{
    const std::filesystem::path dir = testing::scratch_dir("capture_pause");
    Image image = Image::allocate(32, 24, PixelFormat::bgr8).value();
    ASSERT_TRUE(save_image((dir / "a.png").string(), image.view()).ok());
    SimOptions options;
    options.frame_interval = 5ms;
    Calls calls;
    auto source = std::make_unique<CountingSource>(make_sim_source(dir.string(), options), calls);
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::bgr8;
    ASSERT_TRUE(source->configure(config).ok());
    ASSERT_TRUE(source->start().ok());
    FrameQueue queue(3);
    CaptureThread thread(std::move(source), queue);
    ASSERT_TRUE(queue.pop(60s).has_value());

    thread.set_paused(true);
    EXPECT_TRUE(thread.paused());
    ASSERT_TRUE(wait_streaming(thread, false));
    EXPECT_EQ(calls.stops.load(), 1);
    drain(queue);
    // Stopped, the thread asks the source for nothing: twenty frame intervals pass without a frame.
    const int asked = calls.next_frames.load();
    std::this_thread::sleep_for(100ms);
    EXPECT_EQ(calls.next_frames.load(), asked);
    EXPECT_EQ(queue.size(), 0u);

    // A still while paused: the source starts for it, then stops again.
    thread.request_still();
    std::optional<Frame> still = queue.pop(60s);
    ASSERT_TRUE(still.has_value());
    EXPECT_EQ(still->role, StreamRole::still);
    ASSERT_TRUE(wait_streaming(thread, false));
    EXPECT_EQ(calls.starts.load(), 2);  // the first start was the test's own
    EXPECT_EQ(calls.stops.load(), 2);
    drain(queue);

    thread.set_paused(false);
    std::optional<Frame> preview = queue.pop(60s);
    ASSERT_TRUE(preview.has_value());
    EXPECT_NE(preview->role, StreamRole::still);
    EXPECT_TRUE(thread.streaming());
    EXPECT_EQ(calls.starts.load(), 3);
    EXPECT_TRUE(thread.stop().ok());
    EXPECT_EQ(calls.stops.load(), 3);
    EXPECT_FALSE(thread.streaming());
}

TEST(CaptureThread, StoppingAPausedThreadDoesNotStopItsSourceTwice)
{
    const std::filesystem::path dir = testing::scratch_dir("capture_pause_stop");
    Image image = Image::allocate(32, 24, PixelFormat::bgr8).value();
    ASSERT_TRUE(save_image((dir / "a.png").string(), image.view()).ok());
    Calls calls;
    auto source = std::make_unique<CountingSource>(make_sim_source(dir.string()), calls);
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::bgr8;
    ASSERT_TRUE(source->configure(config).ok());
    ASSERT_TRUE(source->start().ok());
    FrameQueue queue(3);
    CaptureThread thread(std::move(source), queue);
    thread.set_paused(true);
    ASSERT_TRUE(wait_streaming(thread, false));
    // stop() wakes the sleeping thread at once and the source is not stopped again.
    EXPECT_TRUE(thread.stop().ok());
    EXPECT_EQ(calls.stops.load(), 1);
    EXPECT_FALSE(thread.running());
}

TEST(CaptureThread, APausedV4l2DeviceStreamsOffAndReleasesItsBuffersThenStreamsAgain)
{
    testing::FakeV4l2Device device(testing::FakeV4l2Device::webcam_formats());
    {
        std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
        ASSERT_TRUE(source->open().ok());
        CaptureConfig config;
        config.size = {320, 240};
        ASSERT_TRUE(source->configure(config).ok());
        ASSERT_TRUE(source->start().ok());
        FrameQueue queue(3);
        CaptureThread thread(std::move(source), queue);
        ASSERT_TRUE(queue.pop(60s).has_value());
        thread.set_paused(true);
        ASSERT_TRUE(wait_streaming(thread, false));
        // The thread sleeps now: the device is the test's to look at.
        EXPECT_FALSE(device.streaming());
        EXPECT_EQ(device.maps, device.unmaps);
        EXPECT_GT(device.maps, 0);
        drain(queue);
        thread.set_paused(false);
        ASSERT_TRUE(queue.pop(60s).has_value());
        EXPECT_TRUE(thread.stop().ok());
    }
    EXPECT_EQ(device.maps, device.unmaps);
    EXPECT_EQ(device.opens, device.closes);
}

}  // namespace
}  // namespace contour::capture
