// The plane a logging sketch is drawn on, as an orthonormal frame in the mine
// grid: a sketch point (s metres right, t metres up) lies at origin + s right + t up.
//
// Drift sketches follow the geologist who stands in the drift facing the face
// (docs/GEOREF.md has the pictures in words):
//   face       vertical plane across the drift at the face; right = the
//              geologist's right, up = vertical. Origin: the face's floor centre.
//   left_rib   vertical plane along the drift at half the width to the left, seen
//              from the drift: right = towards the face (horizontal), up = vertical.
//   right_rib  the same on the right: right = back towards the station.
//   back       the plane of the back (roof), a plan seen from above: up = towards
//              the face, right = the right rib. BackView::from_below mirrors it to
//              what the geologist sees looking up (right = the left rib).
//   floor      the floor plane seen from above: up = towards the face, right = the right rib.
// A general plane through three surveyed points a, b, c: right = a->b, up
// towards c, seen from the side where a, b, c run anticlockwise.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Geometry>  // cross()

#include <cstdint>
#include <optional>
#include <string_view>

namespace contour::georef {

// Values are stable: they are stored in Provenance::sketch_kind.
enum class SketchKind : int32_t { unknown = 0, face = 1, left_rib = 2, right_rib = 3, back = 4, floor = 5, plane = 6 };

const char* sketch_kind_name(SketchKind kind);  // "face", "left_rib", ...
std::optional<SketchKind> sketch_kind_from_name(std::string_view name);

enum class BackView : int32_t { plan = 0, from_below = 1 };

// A drift from its survey station. The station is a point of the drift's floor
// centre line; the drift runs from it along azimuth and plunge.
struct Drift {
    Vec3 station = Vec3::Zero();  // Easting, Northing, RL
    double azimuth_deg = 0.0;     // direction of advance, clockwise from grid north, [0, 360]
    double plunge_deg = 0.0;      // positive up, |plunge| <= kMaxPlungeDeg
    double face_distance = 0.0;   // station to the face along the drift axis (face sketches)
    double width = 0.0;           // rib to rib (rib sketches)
    double height = 0.0;          // floor to back (back sketches)
};

// Steeper openings (raises, shafts) have no across-the-drift vertical face: use a plane sketch.
inline constexpr double kMaxPlungeDeg = 60.0;

// Three surveyed points whose triangle is flatter than this (its height over
// its longest side) span no plane to trust.
inline constexpr double kMinPlaneFlatness = 1e-3;

// Mine-grid coordinates beyond this (metres) are refused: every grid on Earth
// fits, and differences of such numbers keep micrometres.
inline constexpr double kMaxGridCoordinate = 1e9;

struct SketchFrame {
    Vec3 origin = Vec3::Zero();  // absolute mine grid; all arithmetic below is relative to it
    Vec3 right = Vec3::UnitX();
    Vec3 up = Vec3::UnitY();

    Vec3 normal() const { return right.cross(up); }  // towards the viewer
    Vec3 to_grid(const Vec2& st) const { return origin + (st.x() * right + st.y() * up); }
    Vec2 to_sketch(const Vec3& p) const
    {
        const Vec3 d = p - origin;
        return {d.dot(right), d.dot(up)};
    }
    double off_plane(const Vec3& p) const { return (p - origin).dot(normal()); }
};

// Errc::invalid_argument for non-finite values or a station beyond
// kMaxGridCoordinate, an azimuth outside [0, 360],
// a negative or (where the kind needs it) zero size, a kind that is not a drift
// surface; Errc::unsupported for |plunge| > kMaxPlungeDeg.
Result<SketchFrame> drift_sketch_frame(const Drift& drift, SketchKind kind, BackView view = BackView::plan);

// Errc::invalid_argument for non-finite points or beyond kMaxGridCoordinate, Errc::degenerate when they
// coincide or lie on a line (flatter than kMinPlaneFlatness).
Result<SketchFrame> plane_sketch_frame(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace contour::georef
