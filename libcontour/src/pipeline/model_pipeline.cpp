#include "contour/pipeline/model_pipeline.hpp"

#include "contour/normals/network_bounds.hpp"

#include <sys/resource.h>

#include <chrono>

namespace contour {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Adapts the pipeline's progress callback to one stage's.
std::function<bool(double)> stage_progress(const ModelPipelineOptions& options, const char* stage)
{
    if (!options.progress) return {};
    return [&options, stage](double fraction) { return options.progress(stage, fraction); };
}

bool report(const ModelPipelineOptions& options, const char* stage, double fraction)
{
    return !options.progress || options.progress(stage, fraction);
}

Status cancelled(const char* stage) { return Status::error(Errc::cancelled, std::string("cancelled during ") + stage); }

double peak_resident_bytes()
{
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
    return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux reports kilobytes
}

}  // namespace

std::vector<OrientedPolyline> oriented_polylines(const std::vector<Polyline3>& polylines, const NormalResult& normals)
{
    std::vector<OrientedPolyline> oriented;
    oriented.reserve(polylines.size());
    for (size_t l = 0; l < polylines.size(); ++l) oriented.push_back({polylines[l], normals.vertex_normals[l]});
    return oriented;
}

NormalOptions pipeline_normal_options(const std::vector<Polyline3>& polylines, const ModelPipelineOptions& options)
{
    return with_default_scales(options.normals, stable_diagonal(polyline_diagonal(polylines)));
}

Status run_normals_stage(const std::vector<Polyline3>& polylines, const std::vector<SegmentPin>& pins,
                         const ModelPipelineOptions& options, ModelPipelineResult& out)
{
    const auto start = std::chrono::steady_clock::now();
    if (!report(options, "normals", 0.0)) return cancelled("normals");
    CT_ASSIGN_OR_RETURN(NormalEstimator estimator,
                        NormalEstimator::create(polylines, pipeline_normal_options(polylines, options)));
    for (const SegmentPin& pin : pins) CT_RETURN_IF_ERROR(estimator.pin(pin));
    out.normals = estimator.result();
    out.seconds.normals = seconds_since(start);
    if (!report(options, "normals", 1.0)) return cancelled("normals");
    return Status::success();
}

Status run_mesh_stages(const ScalarField& field, const std::vector<Polyline3>& polylines,
                       const ModelPipelineOptions& options, ModelPipelineResult& out)
{
    auto start = std::chrono::steady_clock::now();
    out.cell_size = options.cell_size > 0.0 ? options.cell_size : options.cell_fraction * polyline_diagonal(polylines);
    MarchingCubesOptions mc;
    mc.cell_size = out.cell_size;
    mc.progress = stage_progress(options, "mesh");
    CT_ASSIGN_OR_RETURN(Mesh raw, marching_cubes(field, mc, &out.isosurface));
    out.seconds.mesh = seconds_since(start);
    if (raw.empty()) return Status::error(Errc::degenerate, "the model encloses no volume inside its bounds");

    start = std::chrono::steady_clock::now();
    if (!report(options, "remesh", 0.0)) return cancelled("remesh");
    if (options.simplify_error_fraction > 0.0) {
        RemeshOptions remesh_options;
        remesh_options.simplify.max_error = options.simplify_error_fraction * out.cell_size;
        remesh_options.simplify.threads = options.model.solve.threads;
        CT_ASSIGN_OR_RETURN(out.mesh, remesh(raw, remesh_options, &out.simplify));
    } else {
        out.mesh = std::move(raw);
    }
    out.seconds.remesh = seconds_since(start);
    if (!report(options, "remesh", 1.0)) return cancelled("remesh");
    return Status::success();
}

Result<ModelPipelineResult> run_model_pipeline(const std::vector<Polyline3>& polylines,
                                               const std::vector<SegmentPin>& pins,
                                               const ModelPipelineOptions& options)
{
    if (!(options.cell_size >= 0.0) || !(options.cell_fraction > 0.0) || !(options.simplify_error_fraction >= 0.0))
        return Status::error(Errc::invalid_argument, "cell size and fractions must be positive");
    ModelPipelineResult out;
    CT_RETURN_IF_ERROR(run_normals_stage(polylines, pins, options, out));

    const auto start = std::chrono::steady_clock::now();
    ModelOptions model_options = options.model;
    if (options.progress) model_options.solve.progress = stage_progress(options, "solve");
    // This model is meshed and dropped, never updated: factors kept for updates
    // would only cost memory (about 80 MB on a paper-sized body) and page faults.
    model_options.solve.partition.factor_budget = 0;
    CT_ASSIGN_OR_RETURN(RbfModel model, RbfModel::build(oriented_polylines(polylines, out.normals), model_options));
    out.model = model.stats();
    out.seconds.solve = seconds_since(start);

    CT_RETURN_IF_ERROR(run_mesh_stages(model, polylines, options, out));
    out.peak_resident_bytes = peak_resident_bytes();
    return out;
}

}  // namespace contour
