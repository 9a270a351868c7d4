// Georeferencing a sketch (paper, section 2.1 step 4): its 2D polylines, in
// image pixels, to mine-grid 3D polylines on the sketch's plane, each with its
// provenance (sketch id, kind, station).
//
//   pixel --(scale or control-point fit)--> sketch metres (s, t) --(SketchFrame)--> Easting, Northing, RL
//
// Sketch metres are relative to the frame's origin near the station, so every
// step works on numbers of tens of metres and the mine-grid magnitudes are
// added back once, at the end.
#pragma once

#include "contour/georef/image_fit.hpp"
#include "contour/georef/sketch_frame.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace contour::georef {

// A reference point for a scale: the pixel where either a surveyed mine-grid
// point or a point given in sketch metres is drawn.
struct ScalePlacement {
    double metres_per_pixel = 0.0;
    Vec2 reference_pixel = Vec2::Zero();
    std::optional<Vec3> reference_grid;  // set: a surveyed point (projected onto the plane)
    Vec2 reference_st = Vec2::Zero();    // otherwise: sketch metres from the frame's origin
};

struct SurveyedPoint {
    std::string name;  // for the report; may be empty
    Vec2 pixel = Vec2::Zero();
    Vec3 grid = Vec3::Zero();  // Easting, Northing, RL: on the sketch plane within max_off_plane
};

struct SketchDescription {
    int64_t sketch_id = -1;
    std::string station;  // survey station name, kept in the provenance
    SketchKind kind = SketchKind::unknown;
    BackView view = BackView::plan;      // back sketches only
    Drift drift;                         // drift kinds
    std::array<Vec3, 3> plane_points{};  // SketchKind::plane
    // Exactly one of the two placements.
    std::optional<ScalePlacement> scale;
    std::vector<SurveyedPoint> control_points;
    FitModel fit = FitModel::similarity;
    double max_off_plane = 0.5;      // metres: a surveyed point farther from the plane is refused as a typo
    int64_t polyline_id_offset = 0;  // added to every LINES.csv id, so several sketches share one P.csv
};

struct PointResidual {
    std::string name;
    double in_plane = 0.0;   // metres between the fitted and the surveyed point, in the plane
    double off_plane = 0.0;  // signed distance of the surveyed point from the plane
};

struct GeorefResult {
    std::vector<Polyline3> polylines;  // the input's order, ids + polyline_id_offset, provenance set
    SketchFrame frame;
    ImageToSketch transform;
    std::vector<PointResidual> residuals;  // one per control point (or the scale's surveyed reference)
    double rms = 0.0;                      // of the in-plane residuals of control points
    int redundancy = 0;                    // see ImageFit
};

// The frame of the description's kind: drift_sketch_frame or plane_sketch_frame.
Result<SketchFrame> sketch_frame(const SketchDescription& sketch);

// The two halves of georeference(), for callers that report placement errors
// against SKETCH.json and line errors against LINES.csv.
// place_sketch: the frame, the pixel map and its residuals (no polylines).
// Errors: as sketch_frame and fit_image_to_sketch; Errc::invalid_argument for
// both or neither placement, a surveyed point farther than max_off_plane from
// the plane (naming it).
Result<GeorefResult> place_sketch(const SketchDescription& sketch);
// map_lines: Errc::invalid_argument for an id that overflows with the offset or
// a non-finite pixel, Errc::degenerate for a vertex beyond a projective fit's
// horizon, each naming the polyline and vertex.
Result<std::vector<Polyline3>> map_lines(const SketchDescription& sketch, const GeorefResult& placement,
                                         std::span<const Polyline2> lines);

// place_sketch, then map_lines.
Result<GeorefResult> georeference(const SketchDescription& sketch, std::span<const Polyline2> lines);

// A corrected sketch replaces its lines: every line whose provenance names
// sketch_id is removed, then `replacement` is appended. Returns how many were removed.
size_t replace_sketch_lines(std::vector<Polyline3>& lines, int64_t sketch_id, std::span<const Polyline3> replacement);

}  // namespace contour::georef
