// Whole sketches to the mine grid: 3D -> sketch pixels -> 3D round trips at a
// real mine-grid location for every kind and placement, provenance, and the
// refusals that protect the model from a mistyped survey point.
#include "contour/georef/georeference.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace contour::georef {
namespace {

const Vec3 kStation(520000.0, 6700000.0, 1000.0);

SketchDescription drift_sketch(SketchKind kind)
{
    SketchDescription s;
    s.sketch_id = 42;
    s.station = "L1000-XC03";
    s.kind = kind;
    s.drift.station = kStation;
    s.drift.azimuth_deg = 33.7;
    s.drift.plunge_deg = 4.0;
    s.drift.face_distance = 17.25;
    s.drift.width = 5.2;
    s.drift.height = 4.8;
    return s;
}

SketchDescription plane_sketch()
{
    SketchDescription s;
    s.sketch_id = 7;
    s.station = "L1020-RAISE1";
    s.kind = SketchKind::plane;
    s.plane_points = {kStation + Vec3(1.5, 2.0, 0.25), kStation + Vec3(4.0, -1.0, 0.75),
                      kStation + Vec3(2.0, 1.0, 5.0)};
    return s;
}

// "S1", "P0": built by append, as GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string point_name(const char* prefix, int number)
{
    std::string name = prefix;
    name += std::to_string(number);
    return name;
}

// Points of the sketch plane, as surveyed points at the mine-grid location.
std::vector<Vec3> points_on(const SketchFrame& frame, int n, uint32_t seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(-3.0, 3.0);
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i) out.push_back(frame.to_grid(Vec2(uniform(random), uniform(random) + 2.5)));
    return out;
}

// How the photo was taken: sketch metres to pixels (tilted camera, y down).
Eigen::Matrix3d photo_matrix()
{
    Eigen::Matrix3d h;
    h << 190.0, 30.0, 1500.0, 10.0, -175.0, 1100.0, 0.006, -0.012, 1.0;
    return h;
}

Vec2 photo_pixel(const Vec2& st)
{
    const Eigen::Vector3d q = photo_matrix() * Eigen::Vector3d(st.x(), st.y(), 1.0);
    return q.head<2>() / q.z();
}

// The 3D points drawn as one polyline of the sketch, through the given pixel map.
template <class PixelOf>
Polyline2 drawn(const SketchFrame& frame, const std::vector<Vec3>& points, PixelOf pixel_of)
{
    Polyline2 line;
    line.id = 3;
    for (const Vec3& p : points) line.points.push_back(pixel_of(frame.to_sketch(p)));
    return line;
}

void expect_round_trip(const SketchDescription& description, const std::vector<Vec3>& truth, const Polyline2& line)
{
    Result<GeorefResult> result = georeference(description, std::span(&line, 1));
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    ASSERT_EQ(result->polylines.size(), 1u);
    const Polyline3& out = result->polylines[0];
    ASSERT_EQ(out.points.size(), truth.size());
    double worst = 0.0;
    for (size_t i = 0; i < truth.size(); ++i) worst = std::max(worst, (out.points[i] - truth[i]).norm());
    EXPECT_LE(worst, 1e-9) << sketch_kind_name(description.kind);
    EXPECT_EQ(out.provenance.sketch_id, description.sketch_id);
    EXPECT_EQ(out.provenance.sketch_kind, static_cast<int32_t>(description.kind));
    EXPECT_EQ(out.provenance.station, description.station);
}

std::vector<SketchDescription> every_kind()
{
    std::vector<SketchDescription> out;
    for (SketchKind kind :
         {SketchKind::face, SketchKind::left_rib, SketchKind::right_rib, SketchKind::back, SketchKind::floor})
        out.push_back(drift_sketch(kind));
    out.push_back(drift_sketch(SketchKind::back));
    out.back().view = BackView::from_below;
    out.push_back(plane_sketch());
    return out;
}

TEST(Georeference, ScaledSketchRoundTripsToTheNanometreAtMineGridCoordinates)
{
    for (SketchDescription d : every_kind()) {
        const SketchFrame frame = *sketch_frame(d);
        const std::vector<Vec3> truth = points_on(frame, 40, 1);
        // A surveyed point of the plane is drawn at pixel (1200, 1800), 4 mm per pixel.
        const Vec2 reference_st(0.7, 1.3);
        ScalePlacement scale;
        scale.metres_per_pixel = 0.004;
        scale.reference_pixel = {1200, 1800};
        scale.reference_grid = frame.to_grid(reference_st);
        d.scale = scale;
        const Polyline2 line = drawn(frame, truth, [&](const Vec2& st) {
            return Vec2(1200 + (st.x() - reference_st.x()) / 0.004, 1800 - (st.y() - reference_st.y()) / 0.004);
        });
        expect_round_trip(d, truth, line);
    }
}

TEST(Georeference, ControlPointFitsRoundTripToTheNanometreForEveryModel)
{
    for (FitModel model : {FitModel::similarity, FitModel::affine, FitModel::projective}) {
        for (SketchDescription d : every_kind()) {
            const SketchFrame frame = *sketch_frame(d);
            const std::vector<Vec3> truth = points_on(frame, 30, 2);
            d.fit = model;
            // Similarity and affine sketches are drawn to scale; the projective one is an oblique photo.
            auto pixel_of = [&](const Vec2& st) {
                return model == FitModel::projective ? photo_pixel(st) : Vec2(1000 + 250 * st.x(), 2000 - 250 * st.y());
            };
            int k = 0;
            for (const Vec3& p : points_on(frame, 6, 3))
                d.control_points.push_back({point_name("S", ++k), pixel_of(frame.to_sketch(p)), p});
            SCOPED_TRACE(fit_model_name(model));
            expect_round_trip(d, truth, drawn(frame, truth, pixel_of));
        }
    }
}

TEST(Georeference, ResidualsNameEachControlPointWithItsDistanceOffThePlane)
{
    SketchDescription d = drift_sketch(SketchKind::left_rib);
    const SketchFrame frame = *sketch_frame(d);
    const std::vector<Vec3> surveyed = points_on(frame, 6, 5);
    for (size_t i = 0; i < surveyed.size(); ++i) {
        const Vec2 st = frame.to_sketch(surveyed[i]);
        d.control_points.push_back({point_name("P", static_cast<int>(i)), Vec2(100 * st.x(), -100 * st.y()),
                                    surveyed[i] + 0.02 * frame.normal()});  // 2 cm off the rib
    }
    d.control_points[1].grid += 0.2 * frame.right;  // 20 cm survey error along the rib
    Result<GeorefResult> r = georeference(d, {});
    ASSERT_TRUE(r.ok()) << r.status().to_string();
    ASSERT_EQ(r->residuals.size(), 6u);
    EXPECT_EQ(r->residuals[1].name, "P1");
    for (size_t i = 0; i < r->residuals.size(); ++i) {
        EXPECT_NEAR(r->residuals[i].off_plane, 0.02, 1e-9);
        if (i != 1) {
            EXPECT_GT(r->residuals[1].in_plane, 2.0 * r->residuals[i].in_plane);  // the bad point stands out
        }
    }
    EXPECT_GT(r->rms, 0.02);
    EXPECT_LT(r->rms, 0.2);
    EXPECT_EQ(r->redundancy, 8);
}

TEST(Georeference, ASurveyedPointOffThePlaneIsRefusedByName)
{
    SketchDescription d = drift_sketch(SketchKind::face);
    const SketchFrame frame = *sketch_frame(d);
    for (const Vec3& p : points_on(frame, 3, 6)) {
        const Vec2 st = frame.to_sketch(p);
        d.control_points.push_back({"", Vec2(100 * st.x(), -100 * st.y()), p});
    }
    d.control_points[2].name = "FACE-3";
    d.control_points[2].grid.y() += 3.0;  // a mistyped Northing puts it 2.5 m in front of the face
    const Status s = georeference(d, {}).status();
    EXPECT_EQ(s.code(), Errc::invalid_argument);
    EXPECT_NE(s.message().find("control point 3 'FACE-3'"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("off the sketch plane"), std::string::npos) << s.message();
}

TEST(Georeference, ABackDrawnFromBelowButDescribedAsAPlanIsCaughtByTheSimilarity)
{
    SketchDescription drawn_from_below = drift_sketch(SketchKind::back);
    drawn_from_below.view = BackView::from_below;
    const SketchFrame seen = *sketch_frame(drawn_from_below);
    SketchDescription described = drawn_from_below;
    described.view = BackView::plan;
    for (const Vec3& p : points_on(seen, 5, 9)) {
        const Vec2 st = seen.to_sketch(p);
        described.control_points.push_back({"", Vec2(1000 + 200 * st.x(), 2000 - 200 * st.y()), p});
    }
    const Status wrong = georeference(described, {}).status();
    EXPECT_EQ(wrong.code(), Errc::degenerate);
    EXPECT_NE(wrong.message().find("mirrored sketch: check the sketch kind and view"), std::string::npos)
        << wrong.message();
    drawn_from_below.control_points = described.control_points;
    Result<GeorefResult> right = georeference(drawn_from_below, {});
    ASSERT_TRUE(right.ok()) << right.status().to_string();
    EXPECT_LT(right->rms, 1e-9);
}

TEST(Georeference, EitherAScaleOrControlPoints)
{
    SketchDescription d = drift_sketch(SketchKind::face);
    EXPECT_EQ(georeference(d, {}).status().code(), Errc::invalid_argument);
    d.scale = ScalePlacement{0.01, {0, 0}, std::nullopt, {0, 0}};
    EXPECT_TRUE(georeference(d, {}).ok());
    d.control_points.push_back({"", {0, 0}, kStation});
    const Status both = georeference(d, {}).status();
    EXPECT_EQ(both.code(), Errc::invalid_argument);
    EXPECT_NE(both.message().find("both"), std::string::npos);
}

TEST(Georeference, IdsAreOffsetAndClosedLinesStayClosed)
{
    SketchDescription d = drift_sketch(SketchKind::back);
    d.scale = ScalePlacement{0.01, {0, 0}, std::nullopt, {0, 0}};
    d.polyline_id_offset = 42000;
    std::vector<Polyline2> lines(2);
    lines[0].id = 0;
    lines[0].points = {{0, 0}, {100, 0}, {100, 100}};
    lines[0].closed = true;
    lines[1].id = 1;
    lines[1].points = {{5, 5}, {6, 7}};
    Result<GeorefResult> r = georeference(d, lines);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->polylines[0].id, 42000);
    EXPECT_EQ(r->polylines[1].id, 42001);
    EXPECT_TRUE(r->polylines[0].closed);
    EXPECT_FALSE(r->polylines[1].closed);
    // 100 px right at 1 cm per pixel: 1 m towards the right rib, on the back.
    const SketchFrame frame = *sketch_frame(d);
    EXPECT_NEAR((r->polylines[0].points[1] - (frame.origin + frame.right)).norm(), 0.0, 1e-9);

    d.polyline_id_offset = std::numeric_limits<int64_t>::max();
    const Status overflow = georeference(d, lines).status();
    EXPECT_EQ(overflow.code(), Errc::invalid_argument);
    EXPECT_NE(overflow.message().find("overflows"), std::string::npos);
}

TEST(Georeference, APixelTooLargeToMapIsNamed)
{
    SketchDescription d = drift_sketch(SketchKind::floor);
    d.scale = ScalePlacement{1.0, {0, 0}, std::nullopt, {0, 0}};
    Polyline2 line;
    line.id = 4;
    line.points = {{0, 0}, {1.7e308, -1.7e308}};  // finite pixels, metres beyond a double
    const Status s = georeference(d, std::span(&line, 1)).status();
    EXPECT_EQ(s.code(), Errc::invalid_argument);
    EXPECT_NE(s.message().find("polyline 4 vertex 1"), std::string::npos) << s.message();
}

TEST(Georeference, AVertexBeyondTheHorizonOfAPhotoIsNamed)
{
    SketchDescription d = drift_sketch(SketchKind::face);
    const SketchFrame frame = *sketch_frame(d);
    d.fit = FitModel::projective;
    for (const Vec2& st : {Vec2(-2, 0), Vec2(2, 0), Vec2(2, 4), Vec2(-2, 4), Vec2(0, 2)})
        d.control_points.push_back({"", photo_pixel(st), frame.to_grid(st)});
    Polyline2 line;
    line.id = 9;
    // Straight up the face, the photo's pixels run towards the vanishing point of the sketch's
    // up direction; a pixel past it lies beyond the horizon.
    const Eigen::Vector3d at_infinity = photo_matrix() * Eigen::Vector3d(0.0, 1.0, 0.0);
    const Vec2 vanishing = at_infinity.head<2>() / at_infinity.z();
    const Vec2 start = photo_pixel({0, 1});
    line.points = {start, photo_pixel({0, 2}), photo_pixel({0, 3}), vanishing + 0.5 * (vanishing - start)};
    const Status s = georeference(d, std::span(&line, 1)).status();
    EXPECT_EQ(s.code(), Errc::degenerate) << s.to_string();
    EXPECT_NE(s.message().find("polyline 9 vertex 3"), std::string::npos) << s.message();
}

TEST(Georeference, ACorrectedSketchReplacesExactlyItsOwnLines)
{
    SketchDescription first = drift_sketch(SketchKind::face);
    first.scale = ScalePlacement{0.01, {0, 0}, std::nullopt, {0, 0}};
    SketchDescription second = first;
    second.sketch_id = 43;
    second.kind = SketchKind::left_rib;
    Polyline2 line;
    line.points = {{0, 0}, {10, 10}};
    std::vector<Polyline3> model = georeference(first, std::span(&line, 1))->polylines;
    const std::vector<Polyline3> rib = georeference(second, std::span(&line, 1))->polylines;
    model.insert(model.end(), rib.begin(), rib.end());

    line.points = {{0, 0}, {20, 10}, {30, 0}};
    const std::vector<Polyline3> corrected = georeference(first, std::span(&line, 1))->polylines;
    EXPECT_EQ(replace_sketch_lines(model, 42, corrected), 1u);
    ASSERT_EQ(model.size(), 2u);
    EXPECT_EQ(model[0].provenance.sketch_id, 43);
    EXPECT_EQ(model[1].provenance.sketch_id, 42);
    EXPECT_EQ(model[1].points.size(), 3u);
}

}  // namespace
}  // namespace contour::georef
