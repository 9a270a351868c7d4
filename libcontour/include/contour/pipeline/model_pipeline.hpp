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
    // The normals' tolerances left at 0 are resolved from the rounded diagonal (stable_diagonal),
    // as the model's frame is: see pipeline_normal_options.
    NormalOptions normals;
    // In the stable frame (ConstraintOptions::stable_frame): the C ABI keeps its model and updates
    // it, and `contour model` then gets the model a ct_model of the same data holds.
    ModelOptions model = [] {
        ModelOptions options;
        options.constraints.stable_frame = true;
        return options;
    }();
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

// The stages around the field, for a caller that keeps its model between runs (the C ABI): the
// normals with pins into out.normals, and marching cubes of the solved field at the pipeline's cell
// with remeshing into out.mesh (with their stats and seconds). run_model_pipeline is these two
// around RbfModel::build.
Status run_normals_stage(const std::vector<Polyline3>& polylines, const std::vector<SegmentPin>& pins,
                         const ModelPipelineOptions& options, ModelPipelineResult& out);
Status run_mesh_stages(const ScalarField& field, const std::vector<Polyline3>& polylines,
                       const ModelPipelineOptions& options, ModelPipelineResult& out);

// options.normals with the estimator's data-relative tolerances resolved from the rounded diagonal
// of `polylines` (where they are 0): a section that stretches the box a little then leaves the
// normals far from it as they were, so a kept model solves only near the section.
NormalOptions pipeline_normal_options(const std::vector<Polyline3>& polylines, const ModelPipelineOptions& options);

// The polylines with their vertex normals, as the model takes them.
std::vector<OrientedPolyline> oriented_polylines(const std::vector<Polyline3>& polylines, const NormalResult& normals);

}  // namespace contour
