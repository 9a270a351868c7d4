// The bounded queue and the capture thread: previews give way, stills never do.
#include "contour/capture/capture_thread.hpp"
#include "contour/capture/frame_queue.hpp"
#include "contour/capture/v4l2_source.hpp"

#include "../core/test_support.hpp"
#include "fake_v4l2_device.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace contour::capture {
namespace {

using namespace std::chrono_literals;

Frame numbered(uint64_t sequence)
{
    Frame frame;
    frame.sequence = sequence;
    frame.data.assign(16, static_cast<uint8_t>(sequence));
    return frame;
}

TEST(FrameQueue, FullQueueDropsTheOldestPreview)
{
    FrameQueue queue(3);
    for (uint64_t i = 0; i < 5; ++i) ASSERT_TRUE(queue.push_preview(numbered(i)));
    EXPECT_EQ(queue.size(), 3u);
    EXPECT_EQ(queue.dropped_previews(), 2u);
    for (uint64_t want = 2; want < 5; ++want) {
        const std::optional<Frame> frame = queue.pop(0ms);
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->sequence, want);
    }
    EXPECT_FALSE(queue.pop(1ms).has_value());
}

TEST(FrameQueue, StillIsNeverDroppedByPreviews)
{
    FrameQueue queue(3);
    ASSERT_TRUE(queue.push_preview(numbered(0)));
    ASSERT_TRUE(queue.push_still(numbered(1), 0ms).ok());
    for (uint64_t i = 2; i < 10; ++i) ASSERT_TRUE(queue.push_preview(numbered(i)));
    std::vector<std::pair<uint64_t, StreamRole>> got;
    while (std::optional<Frame> frame = queue.pop(0ms)) got.emplace_back(frame->sequence, frame->role);
    const std::vector<std::pair<uint64_t, StreamRole>> want{
        {1, StreamRole::still}, {8, StreamRole::viewfinder}, {9, StreamRole::viewfinder}};
    EXPECT_EQ(got, want);
}

TEST(FrameQueue, StillTakesAPreviewsPlace)
{
    FrameQueue queue(2);
    ASSERT_TRUE(queue.push_preview(numbered(0)));
    ASSERT_TRUE(queue.push_preview(numbered(1)));
    ASSERT_TRUE(queue.push_still(numbered(2), 0ms).ok());
    EXPECT_EQ(queue.pop(0ms)->sequence, 1u);
    EXPECT_EQ(queue.pop(0ms)->sequence, 2u);
}

TEST(FrameQueue, PreviewGivesWayWhenOnlyStillsWait)
{
    FrameQueue queue(1);
    ASSERT_TRUE(queue.push_still(numbered(0), 0ms).ok());
    ASSERT_TRUE(queue.push_preview(numbered(1)));
    EXPECT_EQ(queue.dropped_previews(), 1u);
    const std::optional<Frame> frame = queue.pop(0ms);
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->role, StreamRole::still);
}

TEST(FrameQueue, StillWithoutRoomTimesOut)
{
    FrameQueue queue(1);
    ASSERT_TRUE(queue.push_still(numbered(0), 0ms).ok());
    const Status status = queue.push_still(numbered(1), 20ms);
    EXPECT_EQ(status.code(), Errc::out_of_memory);
    EXPECT_NE(status.message().find("no room for a still"), std::string::npos) << status.message();
    EXPECT_EQ(queue.pop(0ms)->sequence, 0u);
}

TEST(FrameQueue, StillWaitsUntilTheConsumerMakesRoom)
{
    FrameQueue queue(1);
    ASSERT_TRUE(queue.push_still(numbered(0), 0ms).ok());
    Status pushed = Status::error(Errc::internal, "not run");
    std::thread producer([&] { pushed = queue.push_still(numbered(1), 60s); });
    const std::optional<Frame> first = queue.pop(60s);
    producer.join();
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->sequence, 0u);
    EXPECT_TRUE(pushed.ok()) << pushed.to_string();
    EXPECT_EQ(queue.pop(0ms)->sequence, 1u);
}

TEST(FrameQueue, CloseWakesWaitersAndDrains)
{
    FrameQueue queue(1);
    ASSERT_TRUE(queue.push_still(numbered(0), 0ms).ok());
    Status pushed;
    std::thread producer([&] { pushed = queue.push_still(numbered(1), 60s); });
    queue.close();
    producer.join();
    EXPECT_EQ(pushed.code(), Errc::cancelled);
    EXPECT_FALSE(queue.push_preview(numbered(2)));
    EXPECT_EQ(queue.pop(60s)->sequence, 0u);
    EXPECT_FALSE(queue.pop(60s).has_value());  // closed and empty: at once
}

TEST(FrameQueue, ThreadedProducerKeepsEveryStillAndTheOrder)
{
    FrameQueue queue(4);
    constexpr uint64_t kFrames = 2000;
    std::thread producer([&] {
        for (uint64_t i = 0; i < kFrames; ++i) {
            if (i % 100 == 0) {
                ASSERT_TRUE(queue.push_still(numbered(i), 60s).ok());
            } else {
                queue.push_preview(numbered(i));
            }
        }
        queue.close();
    });
    std::vector<uint64_t> stills;
    uint64_t received = 0, last = 0;
    bool first = true;
    while (std::optional<Frame> frame = queue.pop(60s)) {
        if (!first) {
            EXPECT_GT(frame->sequence, last);
        }
        first = false;
        last = frame->sequence;
        ++received;
        if (frame->role == StreamRole::still) stills.push_back(frame->sequence);
        if (received % 7 == 0) std::this_thread::yield();  // a consumer slower than the camera
    }
    producer.join();
    ASSERT_EQ(stills.size(), kFrames / 100);
    for (size_t i = 0; i < stills.size(); ++i) EXPECT_EQ(stills[i], 100 * i);
    EXPECT_EQ(received + queue.dropped_previews(), kFrames);
}

TEST(CaptureThread, DeliversPreviewsAndARequestedStill)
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
        std::optional<Frame> frame = queue.pop(60s);
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->role, StreamRole::viewfinder);
        thread.request_still();
        bool still = false;
        for (int i = 0; i < 1000 && !still; ++i) {
            frame = queue.pop(60s);
            ASSERT_TRUE(frame.has_value());
            still = frame->role == StreamRole::still;
        }
        EXPECT_TRUE(still);
        EXPECT_TRUE(thread.stop().ok());
        EXPECT_TRUE(thread.take_still_error().ok());
    }
    EXPECT_EQ(device.maps, device.unmaps);
    EXPECT_EQ(device.opens, device.closes);
}

TEST(CaptureThread, UnplugEndsTheThreadAndClosesTheQueue)
{
    testing::FakeFaults faults;
    faults.unplug_after = 5;
    testing::FakeV4l2Device device(testing::FakeV4l2Device::webcam_formats(), faults);
    {
        std::unique_ptr<FrameSource> source = make_v4l2_source("/dev/video0", device.seam());
        ASSERT_TRUE(source->open().ok());
        CaptureConfig config;
        config.size = {320, 240};
        ASSERT_TRUE(source->configure(config).ok());
        ASSERT_TRUE(source->start().ok());
        FrameQueue queue(16);
        CaptureThread thread(std::move(source), queue);
        int frames = 0;
        while (queue.pop(60s)) ++frames;  // ends when the thread closes the queue
        EXPECT_EQ(frames, 5);
        EXPECT_FALSE(thread.running());
        const Status ended = thread.stop();
        EXPECT_EQ(ended.code(), Errc::device);
        EXPECT_NE(ended.message().find("unplugged"), std::string::npos) << ended.message();
    }
    EXPECT_EQ(device.maps, device.unmaps);
    EXPECT_EQ(device.opens, device.closes);
}

}  // namespace
}  // namespace contour::capture
