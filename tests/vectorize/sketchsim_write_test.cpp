// sketchsim_write writes a generated set with its ground truth.
#include "contour/io/lines_csv.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace contour {
namespace {

TEST(SketchsimWrite, WritesPhotosAndGroundTruth)
{
    const auto dir = testing::scratch_dir("sketchsim_write");
    const std::string command = std::string(SKETCHSIM_WRITE) + " --out " + dir.string() +
                                " --count 2 --seed 3 --width 400 --height 300 > " + (dir / "log.txt").string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    for (const char* page : {"page_000", "page_001"}) {
        const bool jpeg = std::filesystem::exists(dir / (std::string(page) + ".jpg"));
        EXPECT_TRUE(jpeg || std::filesystem::exists(dir / (std::string(page) + ".png"))) << page;
        Result<std::vector<Polyline2>> lines = io::read_lines_csv((dir / (std::string(page) + ".lines.csv")).string());
        ASSERT_TRUE(lines.ok()) << lines.status().to_string();
        EXPECT_FALSE(lines->empty());
        for (const char* suffix : {".kinds.csv", ".labels.csv", ".corners.csv"}) {
            std::ifstream in(dir / (std::string(page) + suffix));
            std::string header;
            EXPECT_TRUE(std::getline(in, header)) << page << suffix;
        }
    }
    EXPECT_NE(std::system((std::string(SKETCHSIM_WRITE) + " --count 2 2>/dev/null").c_str()), 0);  // --out is required
}

}  // namespace
}  // namespace contour
