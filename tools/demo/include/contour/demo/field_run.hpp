// The field pipeline on a folder of photographed sketches, as the tablet runs
// it: every photo vectorized, georeferenced by its SKETCH.json, the drift
// outline set aside, all sketches' contacts merged (isolated short ones set
// aside), normals estimated, the suggested pins answered, the model built,
// meshed, written and pictured.
// It reads only the photos, their SKETCH.json and page corners.
#pragma once

#include "contour/normals/normal_types.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace contour::demo {

// The geologist's answer to a suggested pin: true when `normal`, at `point` on
// a contact, points out of the ore (she sees which side is ore in the drift).
using OreSideAnswer = std::function<bool(const Vec3& point, const Vec3& normal)>;

struct FieldRunOptions {
    std::string photos_dir;   // sketch_NNN.jpg, .json (SKETCH.json) and .corners.csv (the page in the photo)
    std::string out_dir;      // P.csv, PINS.csv, N.csv, orebody.ply, orebody.obj, orebody.png
    int32_t max_pins = 4;     // suggestions answered, best first (the paper pins 2-4 segments)
    OreSideAnswer geologist;  // empty: no pins
    ModelPipelineOptions model;
};

struct StageTimes {
    double vectorize = 0, georef = 0, pins = 0, normals = 0, solve = 0, mesh = 0, remesh = 0, write = 0, render = 0;
};

struct FieldRunResult {
    int32_t sketches = 0;
    int32_t traced_lines = 0;    // polylines out of the vectorizer
    int32_t outline_lines = 0;   // set aside as drift outline
    int32_t stub_lines = 0;      // set aside as too short
    int32_t isolated_lines = 0;  // short contacts meeting no other, set aside (isolated_contacts.hpp)
    int32_t text_regions = 0;
    std::vector<Polyline3> contacts;  // merged, mine grid (what P.csv holds)
    int64_t contact_vertices = 0;
    NormalStats normal_stats;  // of the final, pinned estimate
    std::vector<SegmentPin> pins;
    int32_t pins_flipped = 0;  // answers that reversed the estimate
    Mesh mesh;
    double cell_size = 0.0;
    StageTimes seconds;
    std::vector<std::string> files;  // written, full paths
};

// Errors: a sketch that fails to read, vectorize or georeference (naming the
// file), no contact at all (Errc::degenerate), and those of the model and writes.
Result<FieldRunResult> run_field_pipeline(const FieldRunOptions& options);

}  // namespace contour::demo
