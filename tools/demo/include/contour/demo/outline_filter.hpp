// Which georeferenced lines are geological contacts: the vectorizer does not
// know what a line is, but the drift's outline runs through the surveyed pegs
// at the window's corners, so a line that stays on that polygon is outline.
#pragma once

#include "contour/georef/georeference.hpp"
#include "contour/polyline.hpp"

#include <span>
#include <vector>

namespace contour::demo {

struct OutlineFilterOptions {
    // A point this close to the pegs' polygon lies on the outline. Measured per sketch: twice the
    // farthest vertex of the lines at least min_outline_sample_m long that follow the polygon within
    // max_tolerance_m all along, kept within these bounds (max_tolerance_m when no line does).
    // A loose tolerance takes a contact running along a window's edge for outline.
    double min_tolerance_m = 0.04;
    double max_tolerance_m = 0.12;
    double min_outline_sample_m = 1.0;
    double outline_share = 0.7;         // lines with at least this share of their length on it are outline
    double max_hook_m = 0.12;           // a contact's end segment shorter than this is its junction's hook
    double min_contact_length_m = 0.4;  // shorter remnants (a corner's stub) are dropped as well
};

struct FilteredLines {
    std::vector<Polyline3> contacts;  // kind set to contact; an open line back at its start becomes closed
    int32_t outline = 0;              // lines dropped as outline
    int32_t stubs = 0;                // dropped as too short
    double tolerance_m = 0.0;         // the one measured and used
};

// `lines` are the sketch's georeferenced lines, `placement` its place_sketch
// result with the pegs as control points.
FilteredLines keep_contacts(std::span<const Polyline3> lines, const georef::SketchDescription& sketch,
                            const georef::GeorefResult& placement, const OutlineFilterOptions& options = {});

}  // namespace contour::demo
