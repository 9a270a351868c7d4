// `contour capture` as a user runs it, on the simulated source.
#include "../cli/run_contour.hpp"
#include "../core/test_support.hpp"

#include "contour/image_io.hpp"
#include "contour/sketchsim/sketch.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace contour::testing {
namespace {

// Two simulated sketch photos; the first in name order is the one captured.
std::filesystem::path sketch_folder(const std::filesystem::path& dir)
{
    const std::filesystem::path frames = dir / "frames";
    std::filesystem::create_directories(frames);
    for (const uint64_t seed : {1u, 2u}) {
        const sketchsim::SimulatedSketch sketch = sketchsim::generate_sketch(sketchsim::varied_sketch_options(seed, 320, 240));
        const Status saved = save_image((frames / ("page" + std::to_string(seed) + ".png")).string(), sketch.photo.view());
        EXPECT_TRUE(saved.ok()) << saved.to_string();
    }
    return frames;
}

TEST(CaptureCommand, WritesTheFirstSimulatedFrame)
{
    const std::filesystem::path dir = scratch_dir("capture_cli_sim");
    const std::filesystem::path frames = sketch_folder(dir);
    const std::filesystem::path out = dir / "frame.png";
    const CliRun run = run_contour("capture --source sim:" + frames.string() + " --out " + out.string() +
                                       " --timeout-ms 10000", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("bgr8 320x240 frame 0"), std::string::npos) << run.out;
    const Result<Image> written = load_image(out.string());
    const Result<Image> first = load_image((frames / "page1.png").string());
    ASSERT_TRUE(written.ok() && first.ok());
    ASSERT_EQ(written->width(), 320);
    ASSERT_EQ(written->height(), 240);
    for (int32_t y = 0; y < 240; y += 7)
        for (int32_t x = 0; x < 3 * 320; x += 5) ASSERT_EQ(written->view().row(y)[x], first->view().row(y)[x]);
}

TEST(CaptureCommand, ErrorsAndUsage)
{
    const std::filesystem::path dir = scratch_dir("capture_cli_errors");
    const std::filesystem::path frames = sketch_folder(dir);
    const std::string out = (dir / "frame.png").string();

    CliRun run = run_contour("capture --help", dir);
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_NE(run.out.find("--source /dev/videoN | libcamera:ID | sim:DIR"), std::string::npos);

    run = run_contour("capture --out " + out, dir);
    EXPECT_EQ(run.exit_code, 2);
    run = run_contour("capture --source sim:" + frames.string() + " --out " + out + " --format h264", dir);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--format must be yuyv, mjpeg or nv12"), std::string::npos) << run.err;
    run = run_contour("capture --source sim:" + frames.string() + " --out " + out + " --size 640by480", dir);
    EXPECT_EQ(run.exit_code, 2);
    run = run_contour("capture --source sim:" + frames.string() + " --out " + out + " --timeout-ms 0", dir);
    EXPECT_EQ(run.exit_code, 2);

    run = run_contour("capture --source sim:" + frames.string() + " --out " + out + " --format yuyv", dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("plays bgr8 frames, not yuyv"), std::string::npos) << run.err;
    run = run_contour("capture --source sim:" + (dir / "nothing").string() + " --out " + out, dir);
    EXPECT_EQ(run.exit_code, 1);
    run = run_contour("capture --source /dev/video-that-does-not-exist --out " + out, dir);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.err.find("cannot open"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace contour::testing
