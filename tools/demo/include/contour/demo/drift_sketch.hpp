// One drift window as the geologist draws it: the survey description of its
// sketch (SKETCH.json) and the contact arcs and drift outline in the page's
// pixels. The true 3D arcs are only drawn here; nothing downstream sees them.
#pragma once

#include "contour/georef/georeference.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "contour/synth/drift_windows.hpp"
#include "contour/synth/section.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace contour::demo {

struct DriftSketchOptions {
    synth::DriftLayout layout;  // the drift sizes the windows were cut with
    int32_t width = 1000;       // page pixels
    int32_t height = 800;
    double fill = 0.8;  // share of the page's shorter fit the window spans
};

// A surveyed peg at a corner of the window: where it is drawn and where it is.
struct Peg {
    Vec2 page_pixel = Vec2::Zero();
    Vec3 grid = Vec3::Zero();
};

struct DriftSketch {
    // Kind, station, drift, polyline_id_offset; no placement yet: the pegs'
    // photo pixels become its control points once the page is photographed.
    georef::SketchDescription description;
    std::vector<Polyline2> page_lines;  // contacts (kind contact) and the window outline (drift_outline)
    std::vector<Peg> pegs;              // the window's four corners, in outline order
};

// The georef drift of the window (station on the floor centre line, azimuth,
// sizes) and the arcs projected through the sketch frame into page pixels.
// Errors: invalid_argument for a window whose plane does not match its
// surface kind, or errors of the georef frame.
Result<DriftSketch> drift_sketch(const synth::DriftWindow& window, std::span<const synth::SampledPolyline> arcs,
                                 int64_t sketch_id, const DriftSketchOptions& options = {});

// Sets the sketch's placement: a projective fit to the pegs at their photo
// pixels (page pixel through the homography H, page to photo).
void place_pegs_in_photo(DriftSketch& sketch, const Eigen::Matrix3d& page_to_photo);

}  // namespace contour::demo
