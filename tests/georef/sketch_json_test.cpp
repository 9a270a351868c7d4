// SKETCH.json: complete descriptions of every kind and placement, and the
// errors a user meets, each naming the line and column.
#include "contour/georef/sketch_json.hpp"

#include "contour/atomic_file.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace contour::georef {
namespace {

const char kFace[] = R"({
  "sketch_id": 12,
  "station": "L1000-XC03",
  "kind": "face",
  "drift": {"station_point": [520000.0, 6700000.0, 1000.0], "azimuth_deg": 30, "plunge_deg": -2.5,
            "face_distance": 12.5, "width": 5, "height": 5},
  "scale": {"metres_per_pixel": 0.005, "reference": {"pixel": [812, 1500], "sketch": [0, 0]}},
  "polyline_id_offset": 12000
})";

Result<SketchDescription> parse(const std::string& text)
{
    return parse_sketch_json(text, "SKETCH.json");
}

std::string error_of(const std::string& text)
{
    Result<SketchDescription> d = parse(text);
    EXPECT_FALSE(d.ok()) << text;
    return d.ok() ? std::string() : d.status().message();
}

// kFace with one substring replaced.
std::string face_with(const std::string& from, const std::string& to)
{
    std::string text = kFace;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(SketchJson, AFaceWithAScale)
{
    Result<SketchDescription> d = parse(kFace);
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    EXPECT_EQ(d->sketch_id, 12);
    EXPECT_EQ(d->station, "L1000-XC03");
    EXPECT_EQ(d->kind, SketchKind::face);
    EXPECT_EQ(d->drift.station, Vec3(520000.0, 6700000.0, 1000.0));
    EXPECT_EQ(d->drift.azimuth_deg, 30.0);
    EXPECT_EQ(d->drift.plunge_deg, -2.5);
    EXPECT_EQ(d->drift.face_distance, 12.5);
    ASSERT_TRUE(d->scale.has_value());
    EXPECT_EQ(d->scale->metres_per_pixel, 0.005);
    EXPECT_EQ(d->scale->reference_pixel, Vec2(812, 1500));
    EXPECT_FALSE(d->scale->reference_grid.has_value());
    EXPECT_TRUE(d->control_points.empty());
    EXPECT_EQ(d->polyline_id_offset, 12000);
}

TEST(SketchJson, ARibWithAScaleBarAndASurveyedReference)
{
    Result<SketchDescription> d = parse(R"({"sketch_id": 3, "station": "L1000-OD", "kind": "left_rib",
      "drift": {"station_point": [520000, 6700000, 1000], "azimuth_deg": 120, "width": 4.5},
      "scale": {"bar": {"from": [100, 2000], "to": [600, 2000], "metres": 2},
                "reference": {"pixel": [150, 1900], "point": [519997.5, 6699998.7, 1001.2]}}})");
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    EXPECT_EQ(d->kind, SketchKind::left_rib);
    EXPECT_EQ(d->drift.width, 4.5);
    EXPECT_DOUBLE_EQ(d->scale->metres_per_pixel, 0.004);
    ASSERT_TRUE(d->scale->reference_grid.has_value());
    EXPECT_EQ(d->scale->reference_grid->z(), 1001.2);
}

TEST(SketchJson, AnObliquePhotoOfABackWithControlPoints)
{
    Result<SketchDescription> d =
        parse(R"({"sketch_id": 4, "station": "L1000-XC03", "kind": "back", "view": "from_below",
      "drift": {"station_point": [520000, 6700000, 1000], "azimuth_deg": 30, "height": 4.8},
      "fit": "projective", "max_off_plane": 0.2,
      "control_points": [
        {"name": "A", "pixel": [100, 100], "point": [520001, 6700001, 1004.8]},
        {"pixel": [900, 120], "point": [520003, 6700001, 1004.8]},
        {"pixel": [880, 950], "point": [520003, 6700004, 1004.8]},
        {"pixel": [90, 990], "point": [520001, 6700004, 1004.8]}]})");
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    EXPECT_EQ(d->view, BackView::from_below);
    EXPECT_EQ(d->fit, FitModel::projective);
    EXPECT_EQ(d->max_off_plane, 0.2);
    ASSERT_EQ(d->control_points.size(), 4u);
    EXPECT_EQ(d->control_points[0].name, "A");
    EXPECT_EQ(d->control_points[3].pixel, Vec2(90, 990));
    EXPECT_FALSE(d->scale.has_value());
}

TEST(SketchJson, APlaneThroughThreeSurveyedPoints)
{
    Result<SketchDescription> d = parse(R"({"sketch_id": 5, "station": "RAISE-2", "kind": "plane",
      "plane": [[520000, 6700000, 1000], [520004, 6700000, 1000], [520000, 6700000, 1006]],
      "control_points": [{"pixel": [0, 0], "point": [520000, 6700000, 1006]},
                         {"pixel": [400, 600], "point": [520004, 6700000, 1000]}]})");
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    EXPECT_EQ(d->kind, SketchKind::plane);
    EXPECT_EQ(d->plane_points[1], Vec3(520004, 6700000, 1000));
    EXPECT_EQ(d->fit, FitModel::similarity);
}

TEST(SketchJson, AMisspeltKeyIsAnErrorNotIgnored)
{
    EXPECT_EQ(error_of(face_with("\"width\"", "\"widht\"")),
              "SKETCH.json:6:36: unknown key 'widht' in drift (known: station_point, azimuth_deg, plunge_deg, "
              "face_distance, width, height)");
    EXPECT_NE(
        error_of(face_with("\"polyline_id_offset\"", "\"polyline_offset\"")).find("unknown key 'polyline_offset'"),
        std::string::npos);
    EXPECT_NE(error_of(face_with("\"sketch\": [0, 0]", "\"sketch\": [0, 0], \"rotation\": 3"))
                  .find("unknown key 'rotation' in reference"),
              std::string::npos);
}

TEST(SketchJson, KeysThatDoNotBelongToTheKindAreRefused)
{
    EXPECT_NE(error_of(face_with("\"kind\": \"face\"", "\"kind\": \"face\", \"view\": \"plan\""))
                  .find("key 'view' is for back sketches only"),
              std::string::npos);
    EXPECT_NE(error_of(face_with("\"polyline_id_offset\": 12000", "\"fit\": \"affine\""))
                  .find("key 'fit' is for control_points only"),
              std::string::npos);
    EXPECT_NE(
        error_of(face_with("\"kind\": \"face\"", "\"kind\": \"plane\"")).find("key 'drift' is for drift sketches"),
        std::string::npos);
}

TEST(SketchJson, MissingAndWrongValuesAreNamed)
{
    EXPECT_EQ(error_of(face_with("\"face_distance\": 12.5, ", "")),
              "SKETCH.json:5:12: missing key 'face_distance' in drift");
    EXPECT_EQ(error_of(face_with("\"sketch_id\": 12", "\"sketch_id\": 12.5")),
              "SKETCH.json:2:16: sketch_id must be an integer, not 12.5");
    EXPECT_EQ(error_of(face_with("\"sketch_id\": 12", "\"sketch_id\": \"12\"")),
              "SKETCH.json:2:16: sketch_id must be a number, not a string");
    EXPECT_EQ(error_of(face_with("\"kind\": \"face\"", "\"kind\": \"roof\"")),
              "SKETCH.json:4:11: unknown kind 'roof' (face, left_rib, right_rib, back, floor, plane)");
    EXPECT_NE(error_of(face_with("[520000.0, 6700000.0, 1000.0]", "[520000.0, 6700000.0]"))
                  .find("drift station_point must have 3 numbers, not 2"),
              std::string::npos);
    EXPECT_NE(error_of(face_with("\"azimuth_deg\": 30", "\"azimuth_deg\": 390")).find("azimuth must lie in [0, 360]"),
              std::string::npos);
    EXPECT_NE(error_of(face_with("\"metres_per_pixel\": 0.005", "\"metres_per_pixel\": 0")).find("must be positive"),
              std::string::npos);
    EXPECT_NE(error_of(face_with("\"sketch_id\": 12", "\"sketch_id\": 99999999999999999999")).find("out of range"),
              std::string::npos);
}

TEST(SketchJson, ExactlyOnePlacement)
{
    const std::string neither = face_with(
        "  \"scale\": {\"metres_per_pixel\": 0.005, \"reference\": {\"pixel\": [812, 1500], \"sketch\": [0, 0]}},\n",
        "");
    EXPECT_EQ(error_of(neither), "SKETCH.json:1:1: the sketch needs exactly one of 'scale' and 'control_points'");
    EXPECT_NE(error_of(face_with("\"polyline_id_offset\": 12000",
                                 "\"control_points\": [{\"pixel\": [0, 0], \"point\": [520000, 6700000, 1000]}]"))
                  .find("exactly one of 'scale' and 'control_points'"),
              std::string::npos);
    EXPECT_NE(
        error_of(face_with("\"metres_per_pixel\": 0.005",
                           "\"metres_per_pixel\": 0.005, \"bar\": {\"from\": [0, 0], \"to\": [9, 0], \"metres\": 1}"))
            .find("exactly one of 'metres_per_pixel' and 'bar'"),
        std::string::npos);
}

TEST(SketchJson, BadPlanesAndBarsCarryTheirPosition)
{
    EXPECT_NE(error_of(R"({"sketch_id": 5, "station": "R", "kind": "plane",
      "plane": [[0, 0, 0], [1, 1, 1], [2, 2, 2]],
      "scale": {"metres_per_pixel": 0.01, "reference": {"pixel": [0, 0], "sketch": [0, 0]}}})")
                  .find("SKETCH.json:2:16: the three plane points lie on a line"),
              std::string::npos);
    EXPECT_NE(error_of(face_with("\"metres_per_pixel\": 0.005",
                                 "\"bar\": {\"from\": [10, 10], \"to\": [10, 10], \"metres\": 2}"))
                  .find("less than a pixel apart"),
              std::string::npos);
}

TEST(SketchJson, NotAnObjectEmptyOrTooLarge)
{
    EXPECT_EQ(error_of("[1, 2]"), "SKETCH.json:1:1: the document must be an object, not an array");
    EXPECT_EQ(error_of(""), "SKETCH.json: empty file, expected a JSON object");
    const std::string huge(static_cast<size_t>(kMaxSketchJsonBytes) + 1, ' ');
    Result<SketchDescription> d = parse(huge);
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.status().code(), Errc::out_of_memory);
}

TEST(SketchJson, ReadsFromAFile)
{
    const auto dir = testing::scratch_dir("georef_sketch_json");
    const std::string path = (dir / "SKETCH.json").string();
    ASSERT_TRUE(write_file_atomically(path, std::string_view(kFace)).ok());
    Result<SketchDescription> d = read_sketch_json(path);
    ASSERT_TRUE(d.ok()) << d.status().to_string();
    EXPECT_EQ(d->sketch_id, 12);
    ASSERT_TRUE(write_file_atomically(path, std::string_view("{\"sketch_id\": 1,}")).ok());
    EXPECT_EQ(read_sketch_json(path).status().message(), path + ":1:17: unexpected '}', expected a key in quotes");
    EXPECT_EQ(read_sketch_json((dir / "missing.json").string()).status().code(), Errc::io);
}

}  // namespace
}  // namespace contour::georef
