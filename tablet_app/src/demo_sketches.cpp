#include "demo_sketches.hpp"

#include "contour/atomic_file.hpp"

#include <stb_image_write.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

namespace contour::tablet {

namespace {

constexpr int kWidth = 1200, kHeight = 900;
constexpr double kPixelsPerMetre = 120.0;
constexpr double kFloorRow = 780.0;  // the drift floor's image row (t = 0)
constexpr double kStation[3] = {520012.4, 6700031.8, 1000.0};
constexpr double kOreCentre[3] = {0.0, 12.0, 2.5};  // metres from the station: E, N, RL
constexpr double kOreSemi[3] = {3.0, 6.0, 2.0};
constexpr double kPeg3Error = 0.015;  // metres

// How the contact is drawn: the whole outline; with a kink where the middle face crosses it
// (a small fault offset: the neighbourhood there fits no plane); or only its upper arc.
enum class Drawing { outline, kinked, upper_arc };

struct DemoSketch {
    const char* name;
    const char* kind;  // face, left_rib, right_rib
    double face_distance;
    Drawing drawing = Drawing::outline;
};

constexpr DemoSketch kSketches[] = {
    {"face_1", "face", 9.5}, {"face_2", "face", 12.0}, {"face_3", "face", 14.5},
    {"left_rib", "left_rib", 0.0}, {"right_rib", "right_rib", 0.0},
};

// The doubtful demo: the left rib drawn kinked at the middle face, and a face near the
// body's end whose contact was only traced over the top, on no other sketch: nothing
// decides which side of that arc is ore.
constexpr DemoSketch kDoubtfulSketches[] = {
    {"face_1", "face", 9.5},
    {"face_2", "face", 12.0},
    {"face_3", "face", 14.5},
    {"left_rib_kinked", "left_rib", 0.0, Drawing::kinked},
    {"right_rib", "right_rib", 0.0},
    {"face_4_arc", "face", 16.5, Drawing::upper_arc},
};
constexpr double kKinkHalfWidth = 0.5;  // metres along the rib, each side of the middle face
constexpr double kKinkHeight = 1.2;     // the kink's offset is kKinkHeight * s * (1 - s), s in 0..1

// Azimuth 0, plunge 0, width 5: the sketch frame's origin and right axis relative to the station (docs/GEOREF.md).
void frame(const DemoSketch& sketch, double origin[3], double right[3])
{
    const std::string kind = sketch.kind;
    origin[0] = kind == "left_rib" ? -2.5 : kind == "right_rib" ? 2.5 : 0.0;
    origin[1] = kind == "face" ? sketch.face_distance : 0.0;
    origin[2] = 0.0;
    right[0] = kind == "face" ? 1.0 : 0.0;
    right[1] = kind == "left_rib" ? 1.0 : kind == "right_rib" ? -1.0 : 0.0;
    right[2] = 0.0;
}

// The image column of the sketch's s = 0: the ore is drawn in the middle of the page.
double origin_column(const DemoSketch& sketch)
{
    const std::string kind = sketch.kind;
    const double centre_s = kind == "face" ? 0.0 : kind == "left_rib" ? kOreCentre[1] : -kOreCentre[1];
    return kWidth / 2.0 - centre_s * kPixelsPerMetre;
}

void to_grid(const DemoSketch& sketch, double px, double py, double out[3])
{
    double origin[3], right[3];
    frame(sketch, origin, right);
    const double s = (px - origin_column(sketch)) / kPixelsPerMetre, t = (kFloorRow - py) / kPixelsPerMetre;
    for (int k = 0; k < 3; ++k) out[k] = kStation[k] + origin[k] + s * right[k] + (k == 2 ? t : 0.0);
}

class Page {
public:
    Page() : rgb_(static_cast<size_t>(kWidth) * kHeight * 3)
    {
        for (size_t i = 0; i < rgb_.size(); i += 3) {
            rgb_[i] = 236;
            rgb_[i + 1] = 232;
            rgb_[i + 2] = 220;
        }
    }
    void dot(double x, double y, double radius)
    {
        for (int py = static_cast<int>(y - radius); py <= static_cast<int>(y + radius) + 1; ++py)
            for (int px = static_cast<int>(x - radius); px <= static_cast<int>(x + radius) + 1; ++px) {
                if (px < 0 || py < 0 || px >= kWidth || py >= kHeight) continue;
                if (std::hypot(px - x, py - y) > radius) continue;
                const size_t i = (static_cast<size_t>(py) * kWidth + static_cast<size_t>(px)) * 3;
                rgb_[i] = 30;
                rgb_[i + 1] = 30;
                rgb_[i + 2] = 40;
            }
    }
    void segment(double x0, double y0, double x1, double y1)
    {
        const int steps = static_cast<int>(std::hypot(x1 - x0, y1 - y0)) + 1;
        for (int i = 0; i <= steps; ++i) {
            const double f = static_cast<double>(i) / steps;
            dot(x0 + f * (x1 - x0), y0 + f * (y1 - y0), 3.0);
        }
    }
    Status write_png(const std::string& path) const
    {
        std::vector<uint8_t> bytes;
        const auto sink = [](void* context, void* data, int size) {
            auto* out = static_cast<std::vector<uint8_t>*>(context);
            const auto* first = static_cast<const uint8_t*>(data);
            out->insert(out->end(), first, first + size);
        };
        if (stbi_write_png_to_func(sink, &bytes, kWidth, kHeight, 3, rgb_.data(), kWidth * 3) == 0)
            return Status::error(Errc::internal, "encoding " + path);
        return write_file_atomically(path, bytes);
    }

private:
    std::vector<uint8_t> rgb_;
};

// The ore outline where the sketch's plane cuts the ellipsoid, as photo pixels.
std::vector<std::array<double, 2>> ore_outline(const DemoSketch& sketch)
{
    const std::string kind = sketch.kind;
    const int across = kind == "face" ? 1 : 0;  // the axis the plane cuts
    const double offset = kind == "face" ? sketch.face_distance : kind == "left_rib" ? -2.5 : 2.5;
    const double ratio = (offset - kOreCentre[across]) / kOreSemi[across];
    const double shrink = std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
    const int along = 1 - across;
    std::vector<std::array<double, 2>> out;
    const double x0 = origin_column(sketch);
    const double sign = kind == "right_rib" ? -1.0 : 1.0;
    // The upper arc stops short of the ends (a pencil line is not traced to where it turns).
    const bool arc = sketch.drawing == Drawing::upper_arc;
    const int points = arc ? 180 : 400;
    for (int i = 0; i < points; ++i) {
        const double angle = arc ? std::numbers::pi * (0.1 + 0.8 * i / (points - 1.0)) : 2.0 * std::numbers::pi * i / 400.0;
        const double a = kOreCentre[along] + kOreSemi[along] * shrink * std::cos(angle);
        double t = kOreCentre[2] + kOreSemi[2] * shrink * std::sin(angle);
        if (sketch.drawing == Drawing::kinked) {
            // Still through the crossing with the middle face, but leaving it steeply up or down.
            const double s = std::abs(a - kSketches[1].face_distance) / kKinkHalfWidth;
            if (s < 1.0) t += (t > kOreCentre[2] ? 1.0 : -1.0) * kKinkHeight * s * (1.0 - s);
        }
        out.push_back({x0 + sign * a * kPixelsPerMetre, kFloorRow - t * kPixelsPerMetre});
    }
    return out;
}

std::string number(double value)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

// Draws the sketch's photo into views/NAME/ (the camera held over that one sketch, so that a
// session snaps it whenever its capture thread's frame comes) and, when `photos`, into photos/.
Result<std::filesystem::path> write_photo(const std::filesystem::path& dir, const DemoSketch& sketch, bool photos)
{
    Page page;
    const auto outline = ore_outline(sketch);
    const size_t segments = sketch.drawing == Drawing::upper_arc ? outline.size() - 1 : outline.size();
    for (size_t i = 0; i < segments; ++i) {
        const auto& p = outline[i];
        const auto& q = outline[(i + 1) % outline.size()];
        page.segment(p[0], p[1], q[0], q[1]);
    }
    // The drift floor, drawn as a line under the ore: the geologist marks it as an outline.
    page.segment(250, kFloorRow + 40, 950, kFloorRow + 40);
    const std::string photo = std::string(sketch.name) + ".png";
    if (photos) CT_RETURN_IF_ERROR(page.write_png((dir / "photos" / photo).string()));
    const std::filesystem::path view = dir / "views" / sketch.name;
    std::error_code ec;
    std::filesystem::create_directories(view, ec);
    if (ec) return Status::error(Errc::io, "creating " + view.string() + ": " + ec.message());
    CT_RETURN_IF_ERROR(page.write_png((view / photo).string()));
    return view;
}

// The script lines that snap, crop, vectorize and place one sketch; `screenshots` shows each screen.
std::string sketch_steps(const DemoSketch& sketch, const std::filesystem::path& view, bool screenshots)
{
    std::string script;
    if (screenshots) script += "screen Capture\n";
    script += "camera sim:" + view.string() + "\nsnap\n";
    if (screenshots) script += "screenshot\nscreen Crop\n";
    script += "crop 10 10 1190 10 1190 890 10 890\n";
    if (screenshots) script += "screenshot\nscreen Vectorize\n";
    script += "vectorize\ntap_line 600 " + number(kFloorRow + 40) + " drift_outline\n";
    if (screenshots) script += "screenshot\nscreen Georeference\n";
    script += std::string("georef L1000-XC03 ") + sketch.kind + " 0 0 " + number(sketch.face_distance) + " 5 5\n";
    const double pegs[4][2] = {{150, 120}, {1050, 120}, {1050, 860}, {150, 860}};
    for (size_t k = 0; k < 4; ++k) {
        const auto& peg = pegs[k];
        double grid[3];
        to_grid(sketch, peg[0], peg[1], grid);
        // Peg 3's RL is read 15 mm high, as a tape in a dark drift gives: the residuals point at it.
        if (k == 2) grid[2] += kPeg3Error;
        script += "control_point " + number(peg[0]) + " " + number(peg[1]) + " " + number(grid[0]) + " " +
                  number(grid[1]) + " " + number(grid[2]) + "\n";
    }
    script += "apply_georef\n";
    if (screenshots) script += "screenshot\n";
    return script;
}

std::string station_line()
{
    return "station L1000-XC03 " + number(kStation[0]) + " " + number(kStation[1]) + " " + number(kStation[2]) + "\n";
}

}  // namespace

Status write_demo(const std::string& dir_name)
{
    const std::filesystem::path dir(dir_name);
    std::error_code ec;
    std::filesystem::create_directories(dir / "photos", ec);
    if (ec) return Status::error(Errc::io, "creating " + dir_name + "/photos: " + ec.message());
    // photos/ plays all five in turn (the interactive demo).
    std::string script = "# A whole field session over the demo photos (contour_tablet --script).\n" + station_line();
    bool first = true;
    for (const DemoSketch& sketch : kSketches) {
        CT_ASSIGN_OR_RETURN(const std::filesystem::path view, write_photo(dir, sketch, true));
        script += sketch_steps(sketch, view, first);
        first = false;
    }
    script += "screen Model\nupdate_cancel\nupdate\norbit 35 25 1\nscreenshot\n";
    // Polyline 10001: line 1 of sketch 1, the first face's ore outline.
    script += "screen Normals\npin_segment 10001 5\nscreenshot\n";
    // The second update is timed: the view draws the first model's mesh meanwhile.
    script += "screen Model\nupdate_timed " + (dir / "update_frames.json").string() + "\n";
    script += "screen Export\nexport " + (dir / "orebody.ply").string() + "\nscreenshot\n";
    CT_RETURN_IF_ERROR(write_file_atomically((dir / "session.script").string(), script));

    std::string doubtful = "# The doubtful demo (a project of its own): a kinked rib and an arc nothing orients.\n" +
                           station_line();
    for (const DemoSketch& sketch : kDoubtfulSketches) {
        CT_ASSIGN_OR_RETURN(const std::filesystem::path view, write_photo(dir, sketch, false));
        doubtful += sketch_steps(sketch, view, false);
    }
    // The Normals screen with its red nodes and magenta suggestions; then the best suggestion tapped and
    // flipped with its button (the update turns that line's normals over), and flipped back, as a
    // geologist undoes a wrong flip.
    const auto normals = [&dir](const char* name) { return "normals " + (dir / name).string() + "\n"; };
    doubtful += "screen Normals\nupdate\nscreenshot\n" + normals("normals_before.csv") +
                "tap_suggested\ntap_button Flip_and_pin\nscreenshot\nupdate\n" + normals("normals_flipped.csv") +
                "tap_button Flip_and_pin\nupdate\n" + normals("normals_restored.csv") + "screenshot\n";
    return write_file_atomically((dir / "doubtful.script").string(), doubtful);
}

}  // namespace contour::tablet
