// sketchsim_write --out DIR [--count N] [--seed S] [--width W] [--height H]
//
// Writes a varied set of simulated sketches with their ground truth:
//   page_NNN.jpg (or .png)   the photo
//   page_NNN.lines.csv       true centre lines, LINES.csv format (photo pixels)
//   page_NNN.kinds.csv       polyline_id,kind (LineKind values)
//   page_NNN.labels.csv      text,x1,y1,x2,y2,x3,y3,x4,y4 (label boxes, TL TR BR BL)
//   page_NNN.corners.csv     x1,y1,...,x4,y4 (the page in the photo, for --corners)
#include "contour/io/lines_csv.hpp"
#include "contour/sketchsim/sketch.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

int usage()
{
    std::fputs("usage: sketchsim_write --out DIR [--count N] [--seed S] [--width W] [--height H]\n", stderr);
    return 2;
}

}  // namespace

int main(int argc, char** argv)
{
    std::string out;
    long count = 20, seed = 1, width = 1600, height = 1200;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string name = argv[i];
        char* end = nullptr;
        const long value = std::strtol(argv[i + 1], &end, 10);
        if (name == "--out")
            out = argv[i + 1];
        else if (*end != '\0' || value <= 0)
            return usage();
        else if (name == "--count")
            count = value;
        else if (name == "--seed")
            seed = value;
        else if (name == "--width")
            width = value;
        else if (name == "--height")
            height = value;
        else
            return usage();
    }
    if (out.empty() || argc % 2 == 0) return usage();
    std::filesystem::create_directories(out);
    for (long k = 0; k < count; ++k) {
        const auto options = contour::sketchsim::varied_sketch_options(
            static_cast<uint64_t>(seed + k), static_cast<int32_t>(width), static_cast<int32_t>(height));
        const contour::sketchsim::SimulatedSketch sketch = contour::sketchsim::generate_sketch(options);
        char name[32];
        std::snprintf(name, sizeof name, "page_%03ld", k);
        const std::string base = (std::filesystem::path(out) / name).string();
        std::ofstream(base + (options.jpeg_quality > 0 ? ".jpg" : ".png"), std::ios::binary)
            .write(reinterpret_cast<const char*>(sketch.encoded.data()),
                   static_cast<std::streamsize>(sketch.encoded.size()));
        const contour::Status written = contour::io::write_lines_csv(base + ".lines.csv", sketch.lines);
        if (!written.ok()) {
            std::fprintf(stderr, "sketchsim_write: %s\n", written.to_string().c_str());
            return 1;
        }
        std::ofstream kinds(base + ".kinds.csv");
        kinds << "polyline_id,kind\n";
        for (const auto& line : sketch.lines) kinds << line.id << ',' << static_cast<int>(line.kind) << '\n';
        std::ofstream labels(base + ".labels.csv");
        labels << "text,x1,y1,x2,y2,x3,y3,x4,y4\n";
        for (const auto& label : sketch.labels) {
            labels << label.text;
            for (const auto& c : label.corners) labels << ',' << c.x() << ',' << c.y();
            labels << '\n';
        }
        std::ofstream corners(base + ".corners.csv");
        corners << "x1,y1,x2,y2,x3,y3,x4,y4\n";
        for (size_t c = 0; c < 4; ++c)
            corners << (c ? "," : "") << sketch.page_corners[c].x() << ',' << sketch.page_corners[c].y();
        corners << '\n';
        std::printf("%s: %zu lines, %zu labels\n", base.c_str(), sketch.lines.size(), sketch.labels.size());
    }
    return 0;
}
