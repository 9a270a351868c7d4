// `contour vectorize` as a user runs it: a photo file in, LINES.csv out, exit
// codes and one-line errors as its --help promises.
#include "contour/io/lines_csv.hpp"
#include "contour/sketchsim/score.hpp"
#include "contour/sketchsim/sketch.hpp"

#include "../core/test_support.hpp"
#include "run_contour.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace contour {
namespace {

using testing::CliRun;
using testing::run_contour;
using testing::slurp;

void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes)
{
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

sketchsim::SimulatedSketch photographed_page()
{
    sketchsim::SketchOptions o = sketchsim::varied_sketch_options(42, 1000, 750);
    o.perspective = 0.05;
    o.jpeg_quality = 85;
    return sketchsim::generate_sketch(o);
}

std::string corners_argument(const std::array<Vec2, 4>& c)
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f", c[0].x(), c[0].y(), c[1].x(),
                  c[1].y(), c[2].x(), c[2].y(), c[3].x(), c[3].y());
    return buffer;
}

size_t lines_in(const std::string& text)
{
    return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(VectorizeCommand, PhotoWithCornersToLinesInPhotoPixels)
{
    const auto dir = testing::scratch_dir("cli_vectorize_ok");
    const sketchsim::SimulatedSketch sketch = photographed_page();
    write_bytes(dir / "page.jpg", sketch.encoded);
    const CliRun run =
        run_contour("vectorize --image " + (dir / "page.jpg").string() + " --out " + (dir / "LINES.csv").string() +
                        " --corners " + corners_argument(sketch.page_corners),
                    dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("wrote"), std::string::npos);
    EXPECT_NE(run.out.find("text region:"), std::string::npos);
    EXPECT_EQ(slurp(dir / "LINES.csv").rfind("polyline_id,x,y\n", 0), 0u);
    Result<std::vector<Polyline2>> lines = io::read_lines_csv((dir / "LINES.csv").string());
    ASSERT_TRUE(lines.ok()) << lines.status().to_string();
    const sketchsim::SketchScore s = sketchsim::score_sketch(sketch, *lines, {});
    EXPECT_GE(s.precision, 0.97) << sketchsim::to_string(s);
    EXPECT_GE(s.recall, 0.97) << sketchsim::to_string(s);
}

TEST(VectorizeCommand, CropRectangle)
{
    const auto dir = testing::scratch_dir("cli_vectorize_crop");
    const sketchsim::SimulatedSketch sketch = photographed_page();
    write_bytes(dir / "page.jpg", sketch.encoded);
    const CliRun run = run_contour("vectorize --image " + (dir / "page.jpg").string() + " --out " +
                                       (dir / "LINES.csv").string() + " --crop 100,80,800,590",
                                   dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    Result<std::vector<Polyline2>> lines = io::read_lines_csv((dir / "LINES.csv").string());
    ASSERT_TRUE(lines.ok());
    for (const Polyline2& line : *lines)
        for (const Vec2& p : line.points) {
            EXPECT_GE(p.x(), 100.0);
            EXPECT_LE(p.y(), 80.0 + 590.0);
        }
}

TEST(VectorizeCommand, HelpAndUsageErrors)
{
    const auto dir = testing::scratch_dir("cli_vectorize_usage");
    const CliRun help = run_contour("vectorize --help", dir);
    EXPECT_EQ(help.exit_code, 0);
    for (const char* word : {"--image IMG", "--out LINES.csv", "--crop x,y,w,h", "--corners x1,y1,x2,y2,x3,y3,x4,y4",
                             "top-left, top-right", "polyline_id,x,y", "Exit status"})
        EXPECT_NE(help.out.find(word), std::string::npos) << word;
    EXPECT_EQ(run_contour("vectorize --out x.csv", dir).exit_code, 2);
    EXPECT_EQ(run_contour("vectorize --image a.jpg --out x.csv --crop 1,2,3", dir).exit_code, 2);
    EXPECT_EQ(
        run_contour("vectorize --image a.jpg --out x.csv --crop 1,2,3,4 --corners 1,2,3,4,5,6,7,8", dir).exit_code, 2);
    EXPECT_EQ(run_contour("vectorize --image a.jpg --out x.csv --corners 1,2,3,4,5,6,7,nan", dir).exit_code, 2);
    EXPECT_EQ(run_contour("vectorize --image a.jpg --out x.csv --crop 1.5,2,3,4", dir).exit_code, 2);
    EXPECT_EQ(run_contour("vectorize --image a.jpg --out x.csv --bogus 1", dir).exit_code, 2);
}

// Bad input: exit 1, one line naming the file and the problem, no LINES.csv.
TEST(VectorizeCommand, BadImagesGiveOneLineAndNoOutput)
{
    const auto dir = testing::scratch_dir("cli_vectorize_bad");
    const sketchsim::SimulatedSketch sketch = photographed_page();
    std::vector<uint8_t> truncated = sketch.encoded;
    truncated.resize(truncated.size() / 3);
    write_bytes(dir / "truncated.jpg", truncated);
    write_bytes(dir / "empty.png", {});
    std::ofstream(dir / "notes.jpg") << "polyline_id,x,y\n";
    std::vector<uint8_t> huge = {
        0x89, 'P',  'N',  'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0,
        1,    0x86, 0xA0, 0,   1,    0x86, 0xA0, 8,    2, 0, 0, 0,  0,   0,   0,   0};  // 100000 x 100000
    write_bytes(dir / "huge.png", huge);
    struct Case {
        std::string file, says;
    };
    for (const Case& c :
         {Case{"truncated.jpg", "truncated"}, Case{"empty.png", "empty.png"}, Case{"notes.jpg", "notes.jpg"},
          Case{"huge.png", "100000 x 100000"}, Case{"missing.jpg", "missing.jpg"}}) {
        const CliRun run =
            run_contour("vectorize --image " + (dir / c.file).string() + " --out " + (dir / "LINES.csv").string(), dir);
        EXPECT_EQ(run.exit_code, 1) << c.file << ": " << run.err;
        EXPECT_EQ(lines_in(run.err), 1u) << run.err;
        EXPECT_NE(run.err.find(c.says), std::string::npos) << run.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "LINES.csv")) << c.file;
    }
    // A good photo with corners outside it.
    write_bytes(dir / "page.jpg", sketch.encoded);
    const CliRun off = run_contour("vectorize --image " + (dir / "page.jpg").string() + " --out " +
                                       (dir / "LINES.csv").string() + " --corners 0,0,5000,0,5000,5000,0,5000",
                                   dir);
    EXPECT_EQ(off.exit_code, 1);
    EXPECT_NE(off.err.find("page.jpg"), std::string::npos) << off.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "LINES.csv"));
}

}  // namespace
}  // namespace contour
