// `contour georef` as a user runs it: sketches of a lens drawn on faces, ribs
// and backs of drifts at a real mine-grid location go in as LINES.csv and
// SKETCH.json, come out as P.csv to the nanometre, and feed `contour model`.
#include "contour/georef/sketch_frame.hpp"
#include "contour/io/lines_csv.hpp"
#include "contour/io/polyline_csv.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"

#include "../core/test_support.hpp"
#include "run_contour.hpp"
#include "../normals/ellipsoid_sections.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>

namespace contour {
namespace {

using testing::CliRun;
using testing::run_contour;

void write(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path) << text;
}

size_t files_in(const std::filesystem::path& dir)
{
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

// Shortest round-trip form, so the JSON carries every double exactly.
std::string num(double v)
{
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}

// Joins pieces by append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string cat(std::initializer_list<std::string_view> pieces)
{
    std::string out;
    for (std::string_view p : pieces) out.append(p);
    return out;
}

std::string grid(const Vec3& p)
{
    return cat({"[", num(p.x()), ", ", num(p.y()), ", ", num(p.z()), "]"});
}
std::string pixel_text(const Vec2& p)
{
    return cat({"[", num(p.x()), ", ", num(p.y()), "]"});
}

const Vec3 kLensCentre(520000.0, 6700000.0, 1000.0);

// One sketch of the lens: the true 3D section, its kind and drift, and how its pixels were made.
struct DrawnSketch {
    Polyline3 truth;
    std::string json;
    Polyline2 pixels;
};

// A drift heading north from 60 m south of the lens; its rib, face or back cuts the lens.
georef::Drift drift_through(const Vec3& station)
{
    georef::Drift d;
    d.station = station;
    d.azimuth_deg = 0.0;
    d.width = 5.0;
    d.height = 4.5;
    return d;
}

std::string drift_json(const georef::Drift& d, const char* size_key, double size)
{
    return cat({"\"drift\": {\"station_point\": ", grid(d.station), ", \"azimuth_deg\": 0, \"", size_key,
                "\": ", num(size), "}"});
}

// Sketch metres to pixels: drawn to scale (10 mm per pixel), or photographed at an angle.
Vec2 to_scale(const Vec2& st)
{
    return {500.0 + st.x() / 0.01, 4000.0 - st.y() / 0.01};
}
Vec2 oblique_photo(const Vec2& st)
{
    Eigen::Matrix3d h;
    h << 60.0, 8.0, 2000.0, 4.0, -55.0, 1800.0, 0.002, -0.004, 1.0;
    const Eigen::Vector3d q = h * Eigen::Vector3d(st.x(), st.y(), 1.0);
    return q.head<2>() / q.z();
}

std::vector<DrawnSketch> lens_sketches()
{
    testing::Ellipsoid lens;
    lens.centre = kLensCentre;
    std::vector<DrawnSketch> out;
    int64_t sketch_id = 0;
    auto add = [&](const Polyline3& section, georef::SketchKind kind, const georef::Drift& drift,
                   const std::string& body, Vec2 (*pixel_of)(const Vec2&)) {
        const georef::SketchFrame frame = *georef::drift_sketch_frame(drift, kind);
        DrawnSketch s;
        s.truth = section;
        s.pixels.id = 0;
        s.pixels.closed = section.closed;
        for (const Vec3& p : section.points) s.pixels.points.push_back(pixel_of(frame.to_sketch(p)));
        s.json = cat({"{\"sketch_id\": ", std::to_string(sketch_id), ", \"station\": \"L0980-N",
                      std::to_string(sketch_id), "\", \"kind\": \"", georef::sketch_kind_name(kind), "\",\n", body,
                      ",\n\"polyline_id_offset\": ", std::to_string(1000 * sketch_id), "}\n"});
        ++sketch_id;
        out.push_back(std::move(s));
    };
    for (double x : {-20.0, 0.0, 20.0}) {  // the west rib of a drift whose centre line is 2.5 m east
        const georef::Drift d = drift_through(kLensCentre + Vec3(x + 2.5, -60.0, -30.0));
        add(lens.section(0, x, 60, 1), georef::SketchKind::left_rib, d,
            cat({drift_json(d, "width", 5.0),
                 ",\n\"scale\": {\"metres_per_pixel\": 0.01, \"reference\": {\"pixel\": [500, 4000], \"sketch\": [0, "
                 "0]}}"}),
            to_scale);
    }
    for (double y : {-10.0, 0.0, 10.0}) {  // faces, placed by three surveyed points each (similarity)
        georef::Drift d = drift_through(kLensCentre + Vec3(3.0, -60.0, -15.0));
        d.face_distance = 60.0 + y;
        const georef::SketchFrame frame = *georef::drift_sketch_frame(d, georef::SketchKind::face);
        std::string points;
        for (const Vec2& st : {Vec2(-30, 2), Vec2(35, 5), Vec2(0, 28)}) {
            points += cat({points.empty() ? "" : ", ", "{\"pixel\": ", pixel_text(to_scale(st)),
                           ", \"point\": ", grid(frame.to_grid(st)), "}"});
        }
        add(lens.section(1, y, 60, 1), georef::SketchKind::face, d,
            cat({drift_json(d, "face_distance", d.face_distance), ",\n\"control_points\": [", points, "]"}), to_scale);
    }
    for (double z : {-6.0, 0.0, 6.0}) {  // backs photographed at an angle, five surveyed points (projective)
        const georef::Drift d = drift_through(kLensCentre + Vec3(-4.0, -60.0, z - 4.5));
        const georef::SketchFrame frame = *georef::drift_sketch_frame(d, georef::SketchKind::back);
        std::string points;
        int k = 0;
        for (const Vec2& st : {Vec2(-45, 35), Vec2(50, 40), Vec2(45, 85), Vec2(-40, 80), Vec2(5, 60)}) {
            points +=
                cat({points.empty() ? "" : ", ", "{\"name\": \"B", std::to_string(++k),
                     "\", \"pixel\": ", pixel_text(oblique_photo(st)), ", \"point\": ", grid(frame.to_grid(st)), "}"});
        }
        add(lens.section(2, z, 60, 1), georef::SketchKind::back, d,
            cat({drift_json(d, "height", 4.5), ",\n\"fit\": \"projective\",\n\"control_points\": [", points, "]"}),
            oblique_photo);
    }
    return out;
}

TEST(GeorefCommand, SketchesOfFacesRibsAndBacksComeBackToTheNanometreAndFeedContourModel)
{
    const auto dir = testing::scratch_dir("cli_georef_lens");
    std::vector<Polyline3> all;
    for (const DrawnSketch& s : lens_sketches()) {
        const auto lines = dir / "LINES.csv";
        const auto sketch = dir / "SKETCH.json";
        const auto out = dir / "P.csv";
        ASSERT_TRUE(io::write_lines_csv(lines.string(), std::span(&s.pixels, 1)).ok());
        write(sketch, s.json);
        const CliRun run = run_contour(
            "georef --lines " + lines.string() + " --sketch " + sketch.string() + " --out " + out.string(), dir);
        ASSERT_EQ(run.exit_code, 0) << run.err << "\n" << s.json;
        EXPECT_NE(run.out.find("wrote"), std::string::npos);
        Result<std::vector<Polyline3>> placed = io::read_polylines_csv(out.string());
        ASSERT_TRUE(placed.ok()) << placed.status().to_string();
        ASSERT_EQ(placed->size(), 1u);
        const Polyline3& line = (*placed)[0];
        EXPECT_TRUE(line.closed);
        ASSERT_EQ(line.points.size(), s.truth.points.size());
        double worst = 0.0;
        for (size_t i = 0; i < line.points.size(); ++i)
            worst = std::max(worst, (line.points[i] - s.truth.points[i]).norm());
        EXPECT_LE(worst, 1e-9) << s.json;
        all.push_back(line);
    }
    // The residuals are reported for the surveyed points of the last (projective) sketch.
    ASSERT_EQ(all.size(), 9u);
    EXPECT_EQ(all[8].id, 8000);

    const auto combined = dir / "ALL.csv";
    ASSERT_TRUE(io::write_polylines_csv(combined.string(), all).ok());
    const CliRun model =
        run_contour("model --polylines " + combined.string() + " --out " + (dir / "lens.ply").string(), dir);
    ASSERT_EQ(model.exit_code, 0) << model.err;
    Result<Mesh> mesh = load_mesh((dir / "lens.ply").string());
    ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
    Result<MeshReport> report = check_mesh(*mesh);
    ASSERT_TRUE(report.ok());
    EXPECT_TRUE(report->outward());
    for (size_t v = 0; v < mesh->vertices.size(); v += 97) {
        const Eigen::Vector3d p = mesh->absolute(v) - kLensCentre;
        EXPECT_NEAR(std::sqrt(p.x() * p.x() / 1600 + p.y() * p.y() / 400 + p.z() * p.z() / 144), 1.0, 0.15);
    }
}

TEST(GeorefCommand, ReportsEachControlPointsResidual)
{
    const auto dir = testing::scratch_dir("cli_georef_report");
    const DrawnSketch s = lens_sketches()[8];
    ASSERT_TRUE(io::write_lines_csv((dir / "LINES.csv").string(), std::span(&s.pixels, 1)).ok());
    write(dir / "SKETCH.json", s.json);
    const CliRun run = run_contour("georef --lines " + (dir / "LINES.csv").string() + " --sketch " +
                                       (dir / "SKETCH.json").string() + " --out " + (dir / "P.csv").string(),
                                   dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("projective fit to 5 control points"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("B5"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("sketch 8 (back, station L0980-N8)"), std::string::npos) << run.out;
}

struct BadCase {
    const char* name;
    std::string sketch_json;
    std::string lines_csv;
    std::string expected;  // in the one line on standard error
};

std::string face_json(const std::string& placement)
{
    return cat(
        {"{\"sketch_id\": 1, \"station\": \"S1\", \"kind\": \"face\",\n"
         "\"drift\": {\"station_point\": [520000, 6700000, 1000], \"azimuth_deg\": 90, \"face_distance\": 8},\n",
         placement, "}\n"});
}

TEST(GeorefCommand, BadInputIsOneLineNamingTheFileAndLeavesNothing)
{
    const std::string good_lines = "polyline_id,x,y\n0,10,10\n0,20,30\n";
    const std::string scale =
        "\"scale\": {\"metres_per_pixel\": 0.01, \"reference\": {\"pixel\": [0, 0], \"sketch\": [0, 0]}}";
    const BadCase cases[] = {
        {"typo", face_json("\"scael\": {}"), good_lines, "SKETCH.json:3:1: unknown key 'scael' in the sketch"},
        {"json", face_json(scale + ",,"), good_lines, "SKETCH.json:3:"},
        {"off plane",
         face_json("\"control_points\": [{\"pixel\": [0, 0], \"point\": [520008, 6700000, 1000]},"
                   " {\"pixel\": [100, 0], \"point\": [520011, 6700001, 1000]}]"),
         good_lines, "SKETCH.json: control point 2 lies"},
        {"too few",
         face_json(
             "\"fit\": \"projective\", \"control_points\": [{\"pixel\": [0, 0], \"point\": [520008, 6700000, 1000]}]"),
         good_lines, "SKETCH.json: a projective fit needs at least 4 control points, got 1"},
        {"collinear",
         face_json("\"fit\": \"affine\", \"control_points\": [{\"pixel\": [0, 0], \"point\": [520008, 6700000, 1000]},"
                   " {\"pixel\": [10, 10], \"point\": [520008, 6699999, 1001]},"
                   " {\"pixel\": [20, 20], \"point\": [520008, 6699998, 1002]}]"),
         good_lines, "lie on a line"},
        {"lines", face_json(scale), "polyline_id,x,y\n0,10,10\n0,20\n", "LINES.csv:3: expected 3 fields, got 2"},
    };
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.name);
        const auto dir = testing::scratch_dir("cli_georef_bad");
        write(dir / "SKETCH.json", c.sketch_json);
        write(dir / "LINES.csv", c.lines_csv);
        const CliRun run = run_contour("georef --lines " + (dir / "LINES.csv").string() + " --sketch " +
                                           (dir / "SKETCH.json").string() + " --out " + (dir / "P.csv").string(),
                                       dir);
        EXPECT_EQ(run.exit_code, 1) << run.err;
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_EQ(files_in(dir), 2u);  // only the inputs
    }
}

TEST(GeorefCommand, UsageErrorsExitTwoAndHelpDocumentsTheContract)
{
    const auto dir = testing::scratch_dir("cli_georef_usage");
    EXPECT_EQ(run_contour("georef --lines L.csv --sketch S.json", dir).exit_code, 2);
    EXPECT_EQ(run_contour("georef --lines L.csv --sketch S.json --out P.csv --fit affine", dir).exit_code, 2);
    const CliRun missing = run_contour("georef --lines L.csv --sketch S.json --out P.csv", dir);
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("S.json"), std::string::npos) << missing.err;

    const CliRun help = run_contour("georef --help", dir);
    EXPECT_EQ(help.exit_code, 0);
    for (const char* text : {"contour georef --lines LINES.csv --sketch SKETCH.json --out P.csv", "polyline_id,x,y,z",
                             "polyline_id,x,y"})
        EXPECT_NE(help.out.find(text), std::string::npos) << text;
    // Every key of SKETCH.json (docs/GEOREF.md's table) is in the help, as a key ...
    const auto shows = [&](const std::string& form) { return help.out.find(form) != std::string::npos; };
    const char* const keys[] = {"sketch_id", "station", "kind", "drift", "station_point", "azimuth_deg", "plunge_deg",
                                "face_distance", "width", "height", "plane", "view", "scale", "metres_per_pixel", "bar",
                                "from", "to", "metres", "reference", "pixel", "point", "sketch", "control_points",
                                "name", "fit", "max_off_plane", "polyline_id_offset"};
    for (const std::string key : keys)
        EXPECT_TRUE(shows("\n  " + key + " ") || shows(key + ":") || shows(key + " (")) << key;
    // ... and every value a key takes, as a choice.
    const char* const values[] = {"face", "left_rib", "right_rib", "back", "floor", "plane", "plan", "from_below",
                                  "similarity", "affine", "projective"};
    for (const std::string value : values)
        EXPECT_TRUE(shows("| " + value) || shows(value + " |") || shows(value + " (default")) << value;
    EXPECT_NE(run_contour("--help", dir).out.find("georef"), std::string::npos);
    EXPECT_EQ(files_in(dir), 0u);
}

}  // namespace
}  // namespace contour
