// contour vectorize --image IMG --out LINES.csv [--crop x,y,w,h | --corners x1,y1,x2,y2,x3,y3,x4,y4]
//
// A public contract (issue 5): keep the options, formats and exit codes as documented in kHelp.
#include "vectorize_command.hpp"

#include "command_line.hpp"

#include "contour/image_io.hpp"
#include "contour/io/lines_csv.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace contour::cli {
namespace {

const char kHelp[] =
    "usage: contour vectorize --image IMG --out LINES.csv [--crop x,y,w,h | --corners x1,y1,x2,y2,x3,y3,x4,y4]\n"
    "\n"
    "Turns a photographed geological logging sketch into polylines: grayscale, illumination\n"
    "flattening, bilateral filter, Otsu threshold, one erosion and one dilation, thinning to a\n"
    "one-pixel skeleton, tracing (lines that meet share the junction point), spur and speck removal,\n"
    "Douglas-Peucker simplification, and splitting where a line turns sharply. Lettering, specks and\n"
    "smudges are not traced; lettering is reported as text regions.\n"
    "\n"
    "  --image IMG       the photo: PNG, JPEG or BMP, at most 65536 pixels a side and 2^28 pixels\n"
    "                    in all (16384 x 16384).\n"
    "  --out LINES.csv   header 'polyline_id,x,y': pixel coordinates of the input image (x right,\n"
    "                    y down, a pixel's centre at its integer coordinates), also when the drawing\n"
    "                    was rectified. A closed polyline repeats its first vertex at the end.\n"
    "  --crop x,y,w,h    only the rectangle with left x, top y, width w and height h (pixels).\n"
    "  --corners x1,y1,x2,y2,x3,y3,x4,y4\n"
    "                    the drawing's four corners in the photo, in the order top-left, top-right,\n"
    "                    bottom-right, bottom-left of the drawing; the drawing is rectified (perspective)\n"
    "                    before it is traced.\n"
    "\n"
    "A summary (lines, text regions, time) goes to standard output.\n"
    "Exit status: 0 success; 1 bad input or a failed step (one line on standard error naming the\n"
    "file and the problem; no output file is left behind); 2 a usage error.\n";

int fail(const std::string& message)
{
    std::fprintf(stderr, "contour vectorize: %s\n", message.c_str());
    return 1;
}

int usage(const std::string& message)
{
    std::fprintf(stderr, "contour vectorize: %s\n\n%s", message.c_str(), kHelp);
    return 2;
}

// "a,b,c" -> exactly `count` finite numbers.
bool parse_numbers(const std::string& text, size_t count, std::vector<double>& out)
{
    out.clear();
    const char* p = text.data();
    const char* end = p + text.size();
    while (true) {
        double v = 0;
        const auto [next, ec] = std::from_chars(p, end, v);
        if (ec != std::errc() || !std::isfinite(v)) return false;
        out.push_back(v);
        if (next == end) break;
        if (*next != ',') return false;
        p = next + 1;
    }
    return out.size() == count;
}

}  // namespace

int run_vectorize_command(const std::vector<std::string>& args)
{
    const ParsedOptions options =
        parse_options(args, {"--image", "--out", "--crop", "--corners"}, {"--image", "--out"});
    if (options.help) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (!options.error.empty()) return usage(options.error);
    if (options.has("--crop") && options.has("--corners")) return usage("give --crop or --corners, not both");

    CropRegion crop;
    std::vector<double> v;
    if (options.has("--crop")) {
        if (!parse_numbers(options.get("--crop"), 4, v))
            return usage("--crop must be four numbers x,y,w,h, not '" + options.get("--crop") + "'");
        for (const double d : v)
            if (d != std::floor(d) || std::abs(d) > 1e9)
                return usage("--crop takes whole pixels, not '" + options.get("--crop") + "'");
        crop = CropRegion::rectangle_of(static_cast<int32_t>(v[0]), static_cast<int32_t>(v[1]),
                                        static_cast<int32_t>(v[2]), static_cast<int32_t>(v[3]));
    }
    if (options.has("--corners")) {
        if (!parse_numbers(options.get("--corners"), 8, v))
            return usage("--corners must be eight numbers x1,y1,...,x4,y4, not '" + options.get("--corners") + "'");
        crop = CropRegion::corners_of({Vec2(v[0], v[1]), Vec2(v[2], v[3]), Vec2(v[4], v[5]), Vec2(v[6], v[7])});
    }

    const std::string image_path = options.get("--image");
    const std::string out = options.get("--out");
    const auto start = std::chrono::steady_clock::now();
    Result<Image> image = load_image(image_path);
    if (!image.ok()) return fail(image.status().message());
    Result<VectorizeResult> result = vectorize_image(image->view(), crop);
    if (!result.ok()) return fail(image_path + ": " + result.status().message());
    if (result->polylines.empty()) return fail(image_path + ": no lines found");
    const Status written = io::write_lines_csv(out, result->polylines);
    if (!written.ok()) return fail(written.message());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    int closed = 0, cut = 0;
    for (const Polyline2& line : result->polylines) {
        closed += line.closed;
        cut += line.touches_border;
    }
    const VectorizeStats& s = result->stats;
    std::printf(
        "vectorize: %zu polylines (%d closed, %d cut by the border); %zu text regions; "
        "%d specks and %d smudges left out; stroke width %.1f px\n",
        result->polylines.size(), closed, cut, result->text_regions.size(), s.specks, s.smudges, s.stroke_width);
    for (const TextRegion& t : result->text_regions)
        std::printf("text region: %.0f,%.0f %.0f,%.0f %.0f,%.0f %.0f,%.0f\n", t.corners[0].x(), t.corners[0].y(),
                    t.corners[1].x(), t.corners[1].y(), t.corners[2].x(), t.corners[2].y(), t.corners[3].x(),
                    t.corners[3].y());
    std::printf("time: %.3f s\nwrote %s\n", seconds, out.c_str());
    return 0;
}

}  // namespace contour::cli
