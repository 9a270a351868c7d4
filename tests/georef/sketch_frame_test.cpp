// Which way each sketch kind faces in the mine grid: the conventions of
// docs/GEOREF.md, checked on drifts heading north and east.
#include "contour/georef/sketch_frame.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour::georef {
namespace {

const Vec3 kStation(520000.0, 6700000.0, 1000.0);
const Vec3 kEast = Vec3::UnitX();
const Vec3 kNorth = Vec3::UnitY();
const Vec3 kUp = Vec3::UnitZ();

Drift drift_heading(double azimuth_deg)
{
    Drift d;
    d.station = kStation;
    d.azimuth_deg = azimuth_deg;
    d.face_distance = 12.0;
    d.width = 5.0;
    d.height = 4.0;
    return d;
}

void expect_vec(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12)
{
    EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance) << actual.transpose() << " vs " << expected.transpose();
}

SketchFrame frame_of(const Drift& d, SketchKind kind, BackView view = BackView::plan)
{
    Result<SketchFrame> f = drift_sketch_frame(d, kind, view);
    EXPECT_TRUE(f.ok()) << f.status().to_string();
    return f.ok() ? *f : SketchFrame{};
}

TEST(SketchFrame, FaceOfANorthDriftSeenFromTheDrift)
{
    const SketchFrame f = frame_of(drift_heading(0.0), SketchKind::face);
    expect_vec(f.origin, kStation + Vec3(0, 12, 0));  // the face's floor centre
    expect_vec(f.right, kEast);                       // the geologist's right
    expect_vec(f.up, kUp);
    expect_vec(f.normal(), -kNorth);  // towards the geologist
}

TEST(SketchFrame, RibsOfANorthDriftSeenFromInside)
{
    const SketchFrame left = frame_of(drift_heading(0.0), SketchKind::left_rib);
    expect_vec(left.origin, kStation - 2.5 * kEast);
    expect_vec(left.right, kNorth);  // towards the face
    expect_vec(left.up, kUp);
    expect_vec(left.normal(), kEast);  // from the west rib into the drift

    const SketchFrame right = frame_of(drift_heading(0.0), SketchKind::right_rib);
    expect_vec(right.origin, kStation + 2.5 * kEast);
    expect_vec(right.right, -kNorth);  // back towards the station
    expect_vec(right.normal(), -kEast);
}

TEST(SketchFrame, BackIsAPlanUnlessDrawnFromBelow)
{
    const SketchFrame plan = frame_of(drift_heading(90.0), SketchKind::back);  // heading east
    expect_vec(plan.origin, kStation + 4.0 * kUp);
    expect_vec(plan.up, kEast);       // towards the face
    expect_vec(plan.right, -kNorth);  // the right rib of an east drift is south
    expect_vec(plan.normal(), kUp);   // seen from above

    const SketchFrame below = frame_of(drift_heading(90.0), SketchKind::back, BackView::from_below);
    expect_vec(below.up, kEast);
    expect_vec(below.right, kNorth);  // looking up, the left rib is on the right
    expect_vec(below.normal(), -kUp);
}

TEST(SketchFrame, FloorIsAPlanAtTheStation)
{
    const SketchFrame f = frame_of(drift_heading(90.0), SketchKind::floor);
    expect_vec(f.origin, kStation);
    expect_vec(f.up, kEast);
    expect_vec(f.right, -kNorth);
}

TEST(SketchFrame, PlungeTiltsTheBackAndMovesTheFaceButRibsAndFaceStayVertical)
{
    Drift d = drift_heading(0.0);
    d.plunge_deg = -15.0;  // a decline
    const double c = std::cos(15.0 * M_PI / 180.0);
    const double s = std::sin(15.0 * M_PI / 180.0);
    expect_vec(frame_of(d, SketchKind::face).origin, kStation + Vec3(0, 12 * c, -12 * s), 1e-9);
    expect_vec(frame_of(d, SketchKind::face).up, kUp);
    expect_vec(frame_of(d, SketchKind::left_rib).up, kUp);
    expect_vec(frame_of(d, SketchKind::back).up, Vec3(0, c, -s));
    EXPECT_NEAR(frame_of(d, SketchKind::back).normal().dot(Vec3(0, c, -s)), 0.0, 1e-15);
}

TEST(SketchFrame, FramesAreOrthonormalAtAnyAzimuth)
{
    for (double azimuth : {0.0, 37.5, 145.0, 270.0, 359.9}) {
        Drift d = drift_heading(azimuth);
        d.plunge_deg = 7.0;
        for (SketchKind kind :
             {SketchKind::face, SketchKind::left_rib, SketchKind::right_rib, SketchKind::back, SketchKind::floor}) {
            const SketchFrame f = frame_of(d, kind);
            EXPECT_NEAR(f.right.norm(), 1.0, 1e-15);
            EXPECT_NEAR(f.up.norm(), 1.0, 1e-15);
            EXPECT_NEAR(f.right.dot(f.up), 0.0, 1e-15);
        }
    }
}

TEST(SketchFrame, BadDriftsAreRefused)
{
    Drift d = drift_heading(400.0);
    EXPECT_EQ(drift_sketch_frame(d, SketchKind::face).status().code(), Errc::invalid_argument);
    d = drift_heading(10.0);
    d.width = 0.0;
    EXPECT_EQ(drift_sketch_frame(d, SketchKind::left_rib).status().code(), Errc::invalid_argument);
    EXPECT_TRUE(drift_sketch_frame(d, SketchKind::face).ok());  // a face does not need the width
    d.height = -1.0;
    EXPECT_EQ(drift_sketch_frame(d, SketchKind::back).status().code(), Errc::invalid_argument);
    d = drift_heading(10.0);
    d.plunge_deg = 75.0;
    const Status raise = drift_sketch_frame(d, SketchKind::face).status();
    EXPECT_EQ(raise.code(), Errc::unsupported);
    EXPECT_NE(raise.message().find("plane"), std::string::npos) << raise.message();
    d = drift_heading(10.0);
    d.station.y() = NAN;
    EXPECT_EQ(drift_sketch_frame(d, SketchKind::face).status().code(), Errc::invalid_argument);
    d.station.y() = 1e300;
    EXPECT_EQ(drift_sketch_frame(d, SketchKind::face).status().code(), Errc::invalid_argument);
    EXPECT_EQ(drift_sketch_frame(drift_heading(0.0), SketchKind::plane).status().code(), Errc::invalid_argument);
}

TEST(SketchFrame, PlaneThroughThreeSurveyedPoints)
{
    const Vec3 a = kStation;
    const Vec3 b = kStation + Vec3(3, 4, 0);
    const Vec3 c = kStation + Vec3(0, 0, 6);
    Result<SketchFrame> f = plane_sketch_frame(a, b, c);
    ASSERT_TRUE(f.ok()) << f.status().to_string();
    expect_vec(f->origin, a);
    expect_vec(f->right, Vec3(0.6, 0.8, 0));
    expect_vec(f->up, kUp);
    EXPECT_NEAR(f->off_plane(c), 0.0, 1e-9);
    EXPECT_NEAR(f->to_sketch(b).x(), 5.0, 1e-9);
}

TEST(SketchFrame, CollinearOrRepeatedPlanePointsAreRefused)
{
    const Vec3 a = kStation;
    const Status line = plane_sketch_frame(a, a + Vec3(1, 1, 1), a + Vec3(2, 2, 2.001)).status();
    EXPECT_EQ(line.code(), Errc::degenerate);
    EXPECT_NE(line.message().find("line"), std::string::npos) << line.message();
    EXPECT_EQ(plane_sketch_frame(a, a, a + Vec3(0, 0, 1)).status().code(), Errc::degenerate);
    // Nearly on a line, but 1 cm off over 10 m: still a plane.
    EXPECT_TRUE(plane_sketch_frame(a, a + Vec3(10, 0, 0), a + Vec3(5, 0, 0.1)).ok());
}

TEST(SketchFrame, KindNamesRoundTrip)
{
    for (SketchKind kind : {SketchKind::face, SketchKind::left_rib, SketchKind::right_rib, SketchKind::back,
                            SketchKind::floor, SketchKind::plane})
        EXPECT_EQ(sketch_kind_from_name(sketch_kind_name(kind)), kind);
    EXPECT_FALSE(sketch_kind_from_name("roof").has_value());
    EXPECT_FALSE(sketch_kind_from_name("unknown").has_value());
}

}  // namespace
}  // namespace contour::georef
