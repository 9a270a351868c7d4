// The demo's field input: for every mapped drift window of a synthetic body,
// a photographed sketch of its contact arcs and outline (sketch_NNN.jpg) and
// its survey description (sketch_NNN.json) and the page's corners in the photo
// (sketch_NNN.corners.csv), deterministic from a seed.
#pragma once

#include "contour/demo/drift_sketch.hpp"
#include "contour/status.hpp"
#include "contour/synth/body.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace contour::demo {

struct SketchPhotoOptions {
    DriftSketchOptions sketch;
    int32_t max_drifts = 0;  // 0: every drift of the layout; else the first this many (by station) that hold arcs
    double noise_m = 0.05;   // the hand's wobble: in-plane digitising noise of the true arcs, metres
    uint64_t seed = 1;
};

struct SketchPhotoSet {
    std::vector<std::string> stations;  // the drifts photographed
    int32_t sketches = 0;               // windows with at least one contact arc
    int32_t contact_arcs = 0;           // drawn, in all sketches
    double contact_length_m = 0.0;      // their length in the mine grid
};

// The page's corners in the photo (top-left, top-right, bottom-right,
// bottom-left), as the tablet's crop step marks them: sketch_NNN.corners.csv,
// the format of sketchsim_write ("x1,y1,...,x4,y4" header, one row of 8 numbers).
std::string format_page_corners(const std::array<Vec2, 4>& corners);
// Errc::parse for any other content.
Result<std::array<Vec2, 4>> parse_page_corners(std::string_view text, std::string_view display_name);

// Writes sketch_NNN.jpg, .json and .corners.csv into `dir` (created). Windows without a contact are not sketched.
// Errors: those of the synth layout, the renderer and the file writes.
Result<SketchPhotoSet> write_sketch_photos(const synth::Body& body, const std::string& dir,
                                           const SketchPhotoOptions& options = {});

}  // namespace contour::demo
