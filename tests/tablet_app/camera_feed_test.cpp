// The Capture screen's camera through capture/'s CaptureThread and FrameQueue,
// on the simulated source: frames arrive without the UI asking the device, the
// UI shows only the newest, a still is never dropped (also while the camera
// is paused off the Capture screen), and a snapped PNG holds exactly the camera's pixels.
#include "camera_feed.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

using namespace contour::tablet;

namespace {

// A 64 x 48 photo of one flat colour.
void write_flat_png(const std::filesystem::path& path, uint8_t r, uint8_t g, uint8_t b)
{
    std::vector<uint8_t> rgb(64 * 48 * 3);
    for (size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = r;
        rgb[i + 1] = g;
        rgb[i + 2] = b;
    }
    ASSERT_NE(stbi_write_png(path.c_str(), 64, 48, 3, rgb.data(), 64 * 3), 0);
}

std::filesystem::path two_photos(const std::string& name)
{
    const auto dir = contour::testing::scratch_dir(name);
    write_flat_png(dir / "a.png", 200, 30, 30);
    write_flat_png(dir / "b.png", 30, 30, 200);
    return dir;
}

}  // namespace

TEST(CameraFeedTest, TheCaptureThreadKeepsTheCameraRunningAndTheUiShowsTheNewestFrame)
{
    auto feed = CameraFeed::open("sim:" + two_photos("camera_feed_live").string());
    ASSERT_TRUE(feed.ok()) << feed.status().to_string();
    EXPECT_FALSE(feed->has_frame());
    auto shown = feed->poll(std::chrono::milliseconds(3000));
    ASSERT_TRUE(shown.ok()) << shown.status().to_string();
    ASSERT_TRUE(*shown);
    EXPECT_EQ(feed->width(), 64);
    EXPECT_EQ(feed->height(), 48);
    const uint8_t red = feed->rgba()[0];
    EXPECT_TRUE(red == 200 || red == 30) << int{red};
    EXPECT_EQ(feed->rgba()[3], 255);
    // Nobody polls: the threads go on taking and converting frames, and drop the previews nobody took.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (feed->dropped_previews() == 0 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_GT(feed->dropped_previews(), 0u);
    // One poll shows one frame, the newest of those queued.
    const uint64_t before = feed->sequence();
    ASSERT_TRUE(feed->poll(std::chrono::milliseconds(0)).ok());
    EXPECT_EQ(feed->sequence(), before + 1);
}

TEST(CameraFeedTest, FramesAreConvertedOffTheUiThreadWhichIsWokenForEach)
{
    std::atomic<int> ready{0};
    std::atomic<bool> on_ui_thread{false};
    const std::thread::id ui = std::this_thread::get_id();
    auto feed = CameraFeed::open("sim:" + two_photos("camera_feed_converted").string(), [&] {
        on_ui_thread = on_ui_thread || std::this_thread::get_id() == ui;
        ++ready;
    });
    ASSERT_TRUE(feed.ok()) << feed.status().to_string();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (ready < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_GE(ready.load(), 2);
    EXPECT_FALSE(on_ui_thread.load());
    // The frame is ready as RGBA before the UI asks: a poll that does not wait shows it.
    auto shown = feed->poll(std::chrono::milliseconds(0));
    ASSERT_TRUE(shown.ok()) << shown.status().to_string();
    EXPECT_TRUE(*shown);
    ASSERT_EQ(feed->rgba().size(), 64u * 48u * 4u);
    EXPECT_EQ(feed->rgba()[3], 255);
}

TEST(CameraFeedTest, OffTheCaptureScreenTheCameraPausesButAStillComes)
{
    std::atomic<int> ready{0};
    auto feed = CameraFeed::open("sim:" + two_photos("camera_feed_unwanted").string(), [&] { ++ready; });
    ASSERT_TRUE(feed.ok()) << feed.status().to_string();
    ASSERT_TRUE(*feed->poll(std::chrono::milliseconds(3000)));
    feed->set_previews_wanted(false);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (feed->streaming() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_FALSE(feed->streaming());
    // Paused: over three of the camera's frame intervals nothing is converted, nobody is woken.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const int woken = ready.load();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_EQ(ready.load(), woken);
    // A snap while paused still gets its frame.
    ASSERT_TRUE(feed->take_still(std::chrono::milliseconds(3000)).ok());
    EXPECT_TRUE(feed->has_frame());
    // Back on the Capture screen the camera streams again.
    feed->set_previews_wanted(true);
    auto shown = feed->poll(std::chrono::milliseconds(3000));
    ASSERT_TRUE(shown.ok()) << shown.status().to_string();
    EXPECT_TRUE(*shown);
    EXPECT_TRUE(feed->streaming());
}

TEST(CameraFeedTest, AStillIsTakenAndSnappedAsTheCamerasPixels)
{
    auto feed = CameraFeed::open("sim:" + two_photos("camera_feed_still").string());
    ASSERT_TRUE(feed.ok()) << feed.status().to_string();
    for (int i = 0; i < 3; ++i) {
        const uint64_t before = feed->sequence();
        ASSERT_TRUE(feed->take_still(std::chrono::milliseconds(3000)).ok());
        EXPECT_EQ(feed->sequence(), before + 1);
        const uint8_t red = feed->rgba()[0];
        EXPECT_TRUE(red == 200 || red == 30) << int{red};  // a frame of the live stream
        auto png = feed->latest_png();
        ASSERT_TRUE(png.ok());
        int w = 0, h = 0, channels = 0;
        stbi_uc* pixels = stbi_load_from_memory(png->data(), static_cast<int>(png->size()), &w, &h, &channels, 4);
        ASSERT_NE(pixels, nullptr);
        EXPECT_EQ(channels, 3);  // the camera has no alpha: RGB, made from the shown RGBA at the snap
        EXPECT_EQ(std::vector<uint8_t>(pixels, pixels + w * h * 4), feed->rgba());
        stbi_image_free(pixels);
    }
}

TEST(CameraFeedTest, ACameraThatCannotOpenSaysWhy)
{
    const auto empty = contour::testing::scratch_dir("camera_feed_empty");
    auto feed = CameraFeed::open("sim:" + empty.string());
    ASSERT_FALSE(feed.ok());
    EXPECT_NE(feed.status().message().find("no PNG or JPEG"), std::string::npos) << feed.status().to_string();
}
