// What the opaque handles of contour.h hold.
#pragma once

#include "contour.h"
#include "contour/mesh.hpp"
#include "contour/pipeline/model_pipeline.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <optional>
#include <vector>

struct ct_model {
    contour::ModelPipelineOptions options;
    std::vector<contour::Polyline3> polylines;  // in the order they were added
    std::vector<contour::SegmentPin> pins;
    // The last successful update, and the polylines it was built from (the
    // queries describe these, whatever was edited since).
    std::optional<contour::ModelPipelineResult> result;
    std::vector<contour::Polyline3> result_polylines;
    // The implicit function, kept so that the next update solves only what changed.
    std::optional<contour::RbfModel> field;
    // false once an update has changed the field but failed before it committed (while meshing):
    // the field is then newer than `result`.
    bool field_is_result = false;
};

struct ct_mesh {
    contour::Mesh mesh;
};

struct ct_sketch {
    std::vector<contour::Polyline2> lines;
    std::vector<contour::TextRegion> text_regions;
};
