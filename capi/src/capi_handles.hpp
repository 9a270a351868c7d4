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
};

struct ct_mesh {
    contour::Mesh mesh;
};

struct ct_sketch {
    std::vector<contour::Polyline2> lines;
    std::vector<contour::TextRegion> text_regions;
};
