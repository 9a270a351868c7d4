// Polylines to an orebody mesh in one call: normals (with pins), the RBF
// model, near-surface marching cubes, remeshing. What `contour model`, the
// C ABI, the demo and the tablet app run.
#pragma once

#include "contour/mesh.hpp"
#include "contour/mesh/marching_cubes.hpp"
#include "contour/mesh/remesh.hpp"
#include "contour/model/rbf_model.hpp"
#include "contour/normals/normal_estimator.hpp"
#include "contour/status.hpp"

#include <functional>
#include <string>
#include <vector>

namespace contour {

struct ModelPipelineOptions {
    NormalOptions normals;
    ModelOptions model;
    // Marching-cubes cell, metres. 0: cell_fraction of the polylines' bounding-box diagonal.
    double cell_size = 0.0;
    double cell_fraction = 1.0 / 150.0;
    // Remeshing: simplify to this fraction of the cell (0: keep the marching-cubes mesh).
    double simplify_error_fraction = 0.25;
    // Called with the stage ("normals", "solve", "mesh", "remesh") and its fraction done;
    // returning false cancels (Errc::cancelled).
    std::function<bool(const char* stage, double fraction)> progress;
};

struct StageSeconds {
    double normals = 0.0;
    double solve = 0.0;
    double mesh = 0.0;
    double remesh = 0.0;
    double total() const { return normals + solve + mesh + remesh; }
};

struct ModelPipelineResult {
    NormalResult normals;        // per input polyline and vertex, outward
    Mesh mesh;                   // remeshed, outward, with vertex normals
    ModelStats model;
    MarchingCubesStats isosurface;
    SimplifyStats simplify;
    double cell_size = 0.0;      // the one used
    StageSeconds seconds;
    // The process's resident-set high-water mark when the run ended (getrusage), bytes: an
    // upper bound of the run's peak memory, 0 where the system does not report it.
    double peak_resident_bytes = 0.0;
};

// Pins are checked against the polylines (not_found / invalid_argument name them).
Result<ModelPipelineResult> run_model_pipeline(const std::vector<Polyline3>& polylines,
                                               const std::vector<SegmentPin>& pins,
                                               const ModelPipelineOptions& options = {});

// The polylines with their vertex normals, as the model takes them.
std::vector<OrientedPolyline> oriented_polylines(const std::vector<Polyline3>& polylines, const NormalResult& normals);

}  // namespace contour
