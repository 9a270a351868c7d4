// `contour vectorize` on the bad inputs the CLI tests in tests/cli do not
// cover (a 1 x 1 image), and the --help text the issue prescribes.
#include "../cli/run_contour.hpp"
#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace contour {
namespace {

using testing::CliRun;
using testing::run_contour;

TEST(VectorizeCommand, OnePixelImageIsOneLineAndNoOutput)
{
    const auto dir = testing::scratch_dir("cli_vectorize_one_pixel");
    const cv::Mat one(1, 1, CV_8UC3, cv::Scalar(20, 20, 20));
    ASSERT_TRUE(cv::imwrite((dir / "dot.png").string(), one));
    const CliRun run =
        run_contour("vectorize --image " + (dir / "dot.png").string() + " --out " + (dir / "LINES.csv").string(), dir);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find("dot.png"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("1 x 1 pixels, too small"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "LINES.csv"));
}

// Issue 5, Deliver 4: --crop is left, top, width, height in pixels; --corners
// go top-left, top-right, bottom-right, bottom-left of the drawing; the output
// is in input-image pixels, x right and y down, also when rectified.
TEST(VectorizeCommand, HelpSaysWhatCropCornersAndOutputMean)
{
    const auto dir = testing::scratch_dir("cli_vectorize_help");
    const CliRun help = run_contour("vectorize --help", dir);
    ASSERT_EQ(help.exit_code, 0);
    EXPECT_EQ(help.out.rfind("usage: contour vectorize --image IMG --out LINES.csv [--crop x,y,w,h | --corners "
                             "x1,y1,x2,y2,x3,y3,x4,y4]\n",
                             0),
              0u)
        << help.out;
    std::string text = help.out;
    std::replace(text.begin(), text.end(), '\n', ' ');
    text.erase(std::unique(text.begin(), text.end(), [](char a, char b) { return a == ' ' && b == ' '; }), text.end());
    for (const char* words : {"left x, top y, width w and height h (pixels)",
                              "top-left, top-right, bottom-right, bottom-left of the drawing",
                              "header 'polyline_id,x,y'", "pixel coordinates of the input image (x right, y down",
                              "also when the drawing was rectified", "at most 65536 pixels a side and 2^28 pixels"})
        EXPECT_NE(text.find(words), std::string::npos) << words << "\nin: " << text;
}

}  // namespace
}  // namespace contour
