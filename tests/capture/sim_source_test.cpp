// sim:DIR plays the folder's images in name order, looping, as bgr8 frames.
#include "contour/capture/sim_source.hpp"

#include "../core/test_support.hpp"

#include "contour/capture/frame_conversion.hpp"
#include "contour/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace contour::capture {
namespace {

using namespace std::chrono_literals;

// A flat image whose every pixel is (b, g, r).
Image flat(int32_t width, int32_t height, uint8_t b, uint8_t g, uint8_t r)
{
    Image image = Image::allocate(width, height, PixelFormat::bgr8).value();
    for (int32_t y = 0; y < height; ++y)
        for (int32_t x = 0; x < width; ++x) {
            image.row(y)[3 * x] = b;
            image.row(y)[3 * x + 1] = g;
            image.row(y)[3 * x + 2] = r;
        }
    return image;
}

std::unique_ptr<FrameSource> started_sim(const std::filesystem::path& dir)
{
    SimOptions options;
    options.frame_interval = 1ms;
    std::unique_ptr<FrameSource> source = make_sim_source(dir.string(), options);
    const Status opened = source->open();
    EXPECT_TRUE(opened.ok()) << opened.to_string();
    CaptureConfig config;
    config.format = FrameFormat::bgr8;
    const Result<CaptureConfig> granted = source->configure(config);
    EXPECT_TRUE(granted.ok()) << granted.status().to_string();
    EXPECT_TRUE(source->start().ok());
    return source;
}

TEST(Sim, PlaysFilesInNameOrderAndLoops)
{
    const std::filesystem::path dir = testing::scratch_dir("capture_sim_order");
    ASSERT_TRUE(save_image((dir / "b.png").string(), flat(64, 48, 0, 0, 255).view()).ok());
    ASSERT_TRUE(save_image((dir / "a.png").string(), flat(64, 48, 255, 0, 0).view()).ok());
    std::ofstream(dir / "notes.txt") << "not an image\n";
    std::unique_ptr<FrameSource> source = started_sim(dir);
    const Result<std::vector<FormatDescription>> formats = source->list_formats();
    ASSERT_TRUE(formats.ok());
    ASSERT_EQ(formats->size(), 1u);
    EXPECT_EQ((*formats)[0].sizes[0], (FrameSize{64, 48}));
    const uint8_t expected_blue[] = {255, 0, 255, 0};  // a.png (blue), b.png (red), a.png, b.png
    for (uint64_t i = 0; i < 4; ++i) {
        Result<std::optional<Frame>> frame = source->next_frame(60s);
        ASSERT_TRUE(frame.ok()) << frame.status().to_string();
        ASSERT_TRUE(frame->has_value());
        EXPECT_EQ((*frame)->sequence, i);
        const Result<Image> bgr = frame_to_bgr(**frame);
        ASSERT_TRUE(bgr.ok()) << bgr.status().to_string();
        EXPECT_EQ(bgr->view().row(10)[30], expected_blue[i]);
    }
}

TEST(Sim, FrameNotDueWithinTheTimeoutIsNoFrame)
{
    const std::filesystem::path dir = testing::scratch_dir("capture_sim_rate");
    ASSERT_TRUE(save_image((dir / "a.png").string(), flat(64, 48, 1, 2, 3).view()).ok());
    SimOptions options;
    options.frame_interval = 3600s;
    std::unique_ptr<FrameSource> source = make_sim_source(dir.string(), options);
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::bgr8;
    ASSERT_TRUE(source->configure(config).ok());
    ASSERT_TRUE(source->start().ok());
    ASSERT_TRUE(source->next_frame(0ms)->has_value());  // the first frame is due at once
    Result<std::optional<Frame>> second = source->next_frame(1ms);
    ASSERT_TRUE(second.ok());
    EXPECT_FALSE(second->has_value());
}

TEST(Sim, EmptyOrMissingFolderAndOtherFormatsAreErrors)
{
    const std::filesystem::path dir = testing::scratch_dir("capture_sim_empty");
    std::unique_ptr<FrameSource> empty = make_sim_source(dir.string());
    EXPECT_EQ(empty->open().code(), Errc::not_found);
    std::unique_ptr<FrameSource> missing = make_sim_source((dir / "nope").string());
    const Status status = missing->open();
    EXPECT_EQ(status.code(), Errc::device);
    EXPECT_NE(status.message().find("nope"), std::string::npos) << status.message();

    ASSERT_TRUE(save_image((dir / "a.png").string(), flat(64, 48, 1, 2, 3).view()).ok());
    std::unique_ptr<FrameSource> source = make_sim_source(dir.string());
    ASSERT_TRUE(source->open().ok());
    CaptureConfig config;
    config.format = FrameFormat::yuyv;
    EXPECT_EQ(source->configure(config).status().code(), Errc::unsupported);
    EXPECT_EQ(source->next_frame(0ms).status().code(), Errc::invalid_argument);
}

TEST(Sim, SpecsPickTheSource)
{
    Result<std::unique_ptr<FrameSource>> sim = make_frame_source("sim:/tmp/x");
    ASSERT_TRUE(sim.ok());
    EXPECT_EQ((*sim)->name(), "sim:/tmp/x");
    Result<std::unique_ptr<FrameSource>> v4l2 = make_frame_source("/dev/video7");
    ASSERT_TRUE(v4l2.ok());
    EXPECT_EQ((*v4l2)->name(), "/dev/video7");
    EXPECT_EQ(make_frame_source("").status().code(), Errc::invalid_argument);
    EXPECT_EQ(make_frame_source("sim:").status().code(), Errc::invalid_argument);
}

}  // namespace
}  // namespace contour::capture
