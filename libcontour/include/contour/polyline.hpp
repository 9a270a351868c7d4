// Polylines in sketch (2D pixel) and mine-grid (3D) space.
//
// A closed polyline stores each vertex once: the closing segment from the last
// vertex back to the first is implied by `closed`. Files that repeat the first
// vertex at the end are translated at the parser.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace contour {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// The largest coordinate magnitude the geometry accepts, in model units. A
// million kilometres is far beyond any mine grid, yet small enough that sums,
// differences and cubed distances of such coordinates cannot overflow a double.
inline constexpr double max_coordinate_magnitude = 1e12;

// Finite and within max_coordinate_magnitude on every axis. Three comparisons, combined without
// branches: each fails for NaN (every comparison with it is false) and for an infinity.
inline bool is_usable_point(const Vec3& p)
{
    const int x = std::abs(p.x()) <= max_coordinate_magnitude;
    const int y = std::abs(p.y()) <= max_coordinate_magnitude;
    const int z = std::abs(p.z()) <= max_coordinate_magnitude;
    return (x & y & z) != 0;
}

// What a traced line is, when known. Values are stable (they cross the C ABI).
enum class LineKind : int32_t {
    unknown = 0,
    contact = 1,        // a geological contact: what the model interpolates
    drift_outline = 2,  // the outline of the drift, face or back
    text = 3,           // flagged as lettering, kept out of the model
    hatching = 4,
    scale_bar = 5,
};

struct Polyline2 {
    int64_t id = 0;
    std::vector<Vec2> points;  // image pixels, x right, y down
    bool closed = false;
    LineKind kind = LineKind::unknown;
    bool touches_border = false;  // an end lies on the crop border: the line was cut there

    size_t segment_count() const { return closed ? points.size() : (points.empty() ? 0 : points.size() - 1); }
    double length() const;
};

// Where a 3D polyline came from, so that correcting a sketch later can update
// exactly the lines it produced.
struct Provenance {
    int64_t sketch_id = -1;  // -1: not from a sketch (typed in, imported)
    int32_t sketch_kind = 0; // SketchKind of the georeferencing layer; 0 = unknown
    std::string station;     // survey station name
};

struct Polyline3 {
    int64_t id = 0;
    std::vector<Vec3> points;  // mine grid: x = Easting, y = Northing, z = RL
    bool closed = false;
    LineKind kind = LineKind::unknown;
    Provenance provenance;

    size_t segment_count() const { return closed ? points.size() : (points.empty() ? 0 : points.size() - 1); }
    double length() const;
};

}  // namespace contour
