// ct_model_*: polylines, pins and the orebody built from them.
#include "capi_errors.hpp"
#include "capi_handles.hpp"
#include "capi_structs.hpp"

#include "contour/io/normals_csv.hpp"
#include "contour/io/pins_csv.hpp"
#include "contour/io/polyline_csv.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <string>

using contour::Errc;
using contour::Status;
using contour::capi::report;

namespace {

// Bounds that keep every allocation a caller can cause modest: beyond them
// the call is refused before anything is allocated.
constexpr size_t kMaxVertices = size_t{1} << 24;  // per polyline
constexpr size_t kMaxPolylines = size_t{1} << 20;

Status invalid(const std::string& message) { return Status::error(Errc::invalid_argument, message); }

Status to_pipeline_options(const ct_model_options& in, contour::ModelPipelineOptions& out)
{
    if (in.normal_method != CT_NORMALS_IMPROVED && in.normal_method != CT_NORMALS_STANDARD_PCA)
        return invalid("normal_method must be CT_NORMALS_IMPROVED or CT_NORMALS_STANDARD_PCA");
    if (in.surface != CT_SURFACE_CLOSED_BODY && in.surface != CT_SURFACE_OPEN)
        return invalid("surface must be CT_SURFACE_CLOSED_BODY or CT_SURFACE_OPEN");
    auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!non_negative(in.crossing_tolerance)) return invalid("crossing_tolerance must be finite and >= 0");
    if (!non_negative(in.cell_size)) return invalid("cell_size must be finite and >= 0");
    if (!(std::isfinite(in.cell_fraction) && in.cell_fraction > 0.0 && in.cell_fraction <= 1.0))
        return invalid("cell_fraction must be in (0, 1]");
    if (!non_negative(in.simplify_error_fraction)) return invalid("simplify_error_fraction must be finite and >= 0");
    if (in.threads < 0 || in.threads > 1024) return invalid("threads must be in [0, 1024] (0: every hardware thread)");
    out.normals.method = static_cast<contour::NormalMethod>(in.normal_method);
    out.normals.surface = static_cast<contour::SurfaceKind>(in.surface);
    out.normals.crossing_tolerance = in.crossing_tolerance;
    out.cell_size = in.cell_size;
    out.cell_fraction = in.cell_fraction;
    out.simplify_error_fraction = in.simplify_error_fraction;
    out.model.solve.threads = static_cast<unsigned>(in.threads);
    return Status::success();
}

const contour::Polyline3* find_polyline(const std::vector<contour::Polyline3>& lines, int64_t id, size_t* index = nullptr)
{
    for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i].id == id) {
            if (index != nullptr) *index = i;
            return &lines[i];
        }
    return nullptr;
}

Status not_found(int64_t id) { return Status::error(Errc::not_found, "no polyline with id " + std::to_string(id)); }

Status check_pin(const ct_model& m, int64_t id, int32_t segment)
{
    const contour::Polyline3* line = find_polyline(m.polylines, id);
    if (line == nullptr) return not_found(id);
    const auto vertices = static_cast<int64_t>(line->points.size());
    const int64_t segments = line->closed ? vertices : vertices - 1;
    if (segment < 0 || segment >= segments)
        return invalid("polyline " + std::to_string(id) + " has " + std::to_string(segments) + " segments; segment " +
                       std::to_string(segment) + " does not exist");
    return Status::success();
}

Status set_pin(ct_model& m, int64_t id, int32_t segment, const contour::Vec3& normal)
{
    if (!normal.allFinite() || normal.norm() < 1e-12) return invalid("a pin's normal must be finite and non-zero");
    CT_RETURN_IF_ERROR(check_pin(m, id, segment));
    for (contour::SegmentPin& p : m.pins)
        if (p.polyline_id == id && p.segment == segment) {
            p.normal = normal;
            return Status::success();
        }
    m.pins.push_back({id, segment, normal});
    return Status::success();
}

Status need_result(const ct_model* model)
{
    if (model == nullptr) return invalid("model is NULL");
    if (!model->result) return invalid("the model has not been updated yet: call ct_model_update first");
    return Status::success();
}

using StageProgress = std::function<bool(const char* stage, double fraction)>;

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool same_frame(const contour::ModelFrame& a, const contour::ModelFrame& b)
{
    return a.origin == b.origin && a.scale == b.scale && a.spacing == b.spacing && a.offset == b.offset &&
           a.merge_radius == b.merge_radius && a.coarsest_cell == b.coarsest_cell;
}

// In place while the data gives the kept field's frame (only the changed constraints are solved
// again), else afresh in the new frame: either way what a new model of this data would solve.
Status solve_field(ct_model& m, const std::vector<contour::OrientedPolyline>& oriented,
                   const contour::ProgressFn& progress)
{
    contour::ModelOptions options = m.options.model;
    CT_ASSIGN_OR_RETURN(contour::ModelFrame frame, contour::make_model_frame(oriented, options.constraints));
    if (m.field && same_frame(m.field->frame(), frame)) {
        CT_RETURN_IF_ERROR(m.field->replace_polylines(oriented, progress));
        m.field_is_result = false;
        return Status::success();
    }
    options.frame = frame;
    options.solve.progress = progress;
    CT_ASSIGN_OR_RETURN(contour::RbfModel fresh, contour::RbfModel::build(oriented, options));
    m.field = std::move(fresh);
    m.field_is_result = false;
    return Status::success();
}

// The stages of run_model_pipeline, with the field kept in `m` instead of built and dropped.
contour::Result<contour::ModelPipelineResult> update_model(ct_model& m, const StageProgress& progress)
{
    contour::ModelPipelineOptions options = m.options;
    options.progress = progress;
    contour::ModelPipelineResult out;
    CT_RETURN_IF_ERROR(contour::run_normals_stage(m.polylines, m.pins, options, out));

    const auto start = std::chrono::steady_clock::now();
    const contour::ProgressFn solve_progress =
        progress ? contour::ProgressFn([&progress](double f) { return progress("solve", f); }) : contour::ProgressFn();
    CT_RETURN_IF_ERROR(solve_field(m, contour::oriented_polylines(m.polylines, out.normals), solve_progress));
    out.model = m.field->stats();
    out.seconds.solve = seconds_since(start);

    CT_RETURN_IF_ERROR(contour::run_mesh_stages(*m.field, m.polylines, options, out));
    return out;
}

int32_t clamp_count(size_t n) { return static_cast<int32_t>(std::min<size_t>(n, INT32_MAX)); }

// Copies `n` items into a caller's buffer of `capacity`, always telling the count.
template <class Fill>
Status fill_buffer(size_t n, void* buffer, size_t capacity, size_t* count, const char* what, Fill&& fill)
{
    if (count == nullptr) return invalid("count is NULL");
    *count = n;
    if (buffer == nullptr && capacity != 0) return invalid(std::string(what) + " is NULL but capacity is not 0");
    if (buffer == nullptr) return Status::success();  // asking for the count
    if (capacity < n)
        return invalid(std::string(what) + " holds " + std::to_string(capacity) + " but " + std::to_string(n) +
                       " are needed");
    fill();
    return Status::success();
}

}  // namespace

extern "C" {

int ct_model_options_init(ct_model_options* options)
{
    if (options == nullptr) return report(invalid("options is NULL"));
    const ct_model_options defaults = CT_MODEL_OPTIONS_INIT;
    *options = defaults;
    return report(Status::success());
}

int ct_model_create(const ct_model_options* options, ct_model** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = nullptr;
    ct_model_options in = CT_MODEL_OPTIONS_INIT;
    Status status = contour::capi::read_versioned(options, in, "options");
    contour::ModelPipelineOptions pipeline;
    if (status.ok()) status = to_pipeline_options(in, pipeline);
    if (!status.ok()) return report(status);
    auto* model = new (std::nothrow) ct_model;
    if (model == nullptr) return report(Status::error(Errc::out_of_memory, "no memory for a model"));
    model->options = pipeline;
    *out = model;
    return report(Status::success());
}

void ct_model_free(ct_model* model) { delete model; }

int ct_model_add_polyline(ct_model* model, int64_t id, const double* xyz, size_t count, size_t stride, int closed)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    if (xyz == nullptr) return report(invalid("xyz is NULL"));
    if (stride == 0) stride = 3;
    if (stride < 3) return report(invalid("stride must be 0 or at least 3 doubles"));
    if (count < 2) return report(invalid("a polyline needs at least 2 vertices"));
    if (count > kMaxVertices || stride > std::numeric_limits<size_t>::max() / count)
        return report(Status::error(Errc::out_of_memory, "polyline " + std::to_string(id) + " is larger than " +
                                                             std::to_string(kMaxVertices) + " vertices"));
    if (model->polylines.size() >= kMaxPolylines)
        return report(Status::error(Errc::out_of_memory, "the model holds the most polylines it can"));
    if (find_polyline(model->polylines, id) != nullptr)
        return report(invalid("polyline id " + std::to_string(id) + " is already in the model"));
    contour::Polyline3 line;
    line.id = id;
    line.closed = closed != 0;
    line.points.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const double* v = xyz + i * stride;
        const contour::Vec3 p(v[0], v[1], v[2]);
        if (!contour::is_usable_point(p))
            return report(invalid("polyline " + std::to_string(id) + " vertex " + std::to_string(i) +
                                  " has a non-finite coordinate or one beyond 1e12"));
        line.points.push_back(p);
    }
    model->polylines.push_back(std::move(line));
    return report(Status::success());
}

int ct_model_remove_polyline(ct_model* model, int64_t id)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    size_t index = 0;
    if (find_polyline(model->polylines, id, &index) == nullptr) return report(not_found(id));
    model->polylines.erase(model->polylines.begin() + static_cast<std::ptrdiff_t>(index));
    std::erase_if(model->pins, [id](const contour::SegmentPin& p) { return p.polyline_id == id; });
    return report(Status::success());
}

int ct_model_polyline_count(const ct_model* model, size_t* count)
{
    if (model == nullptr || count == nullptr) return report(invalid("model and count must not be NULL"));
    *count = model->polylines.size();
    return report(Status::success());
}

int ct_model_polyline(const ct_model* model, size_t index, int64_t* id, int* closed, double* xyz, size_t capacity,
                      size_t* count)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    if (index >= model->polylines.size())
        return report(invalid("polyline index " + std::to_string(index) + " is past the model's " +
                              std::to_string(model->polylines.size()) + " polylines"));
    const contour::Polyline3& line = model->polylines[index];
    if (id != nullptr) *id = line.id;
    if (closed != nullptr) *closed = line.closed ? 1 : 0;
    return report(fill_buffer(line.points.size(), xyz, capacity, count, "xyz", [&] {
        for (size_t i = 0; i < line.points.size(); ++i)
            for (int k = 0; k < 3; ++k) xyz[3 * i + static_cast<size_t>(k)] = line.points[i][k];
    }));
}

int ct_model_add_polylines_csv(ct_model* model, const char* path)
{
    if (model == nullptr || path == nullptr) return report(invalid("model and path must not be NULL"));
    auto lines = contour::io::read_polylines_csv(path);
    if (!lines.ok()) return report(lines.status());
    for (const contour::Polyline3& line : *lines)
        if (find_polyline(model->polylines, line.id) != nullptr)
            return report(invalid(std::string(path) + ": polyline id " + std::to_string(line.id) +
                                  " is already in the model"));
    if (model->polylines.size() + lines->size() > kMaxPolylines)
        return report(Status::error(Errc::out_of_memory, std::string(path) + ": too many polylines"));
    for (contour::Polyline3& line : *lines) model->polylines.push_back(std::move(line));
    return report(Status::success());
}

int ct_model_pin(ct_model* model, int64_t id, int32_t segment, double nx, double ny, double nz)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    return report(set_pin(*model, id, segment, contour::Vec3(nx, ny, nz)));
}

int ct_model_unpin(ct_model* model, int64_t id, int32_t segment)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    const Status known = check_pin(*model, id, segment);
    if (!known.ok()) return report(known);
    const auto before = model->pins.size();
    std::erase_if(model->pins, [&](const contour::SegmentPin& p) { return p.polyline_id == id && p.segment == segment; });
    if (model->pins.size() == before)
        return report(Status::error(Errc::not_found, "segment " + std::to_string(segment) + " of polyline " +
                                                         std::to_string(id) + " is not pinned"));
    return report(Status::success());
}

int ct_model_add_pins_csv(ct_model* model, const char* path)
{
    if (model == nullptr || path == nullptr) return report(invalid("model and path must not be NULL"));
    auto records = contour::io::read_pins_csv(path);
    if (!records.ok()) return report(records.status());
    const Status valid = contour::io::validate_pins(*records, model->polylines, path);
    if (!valid.ok()) return report(valid);
    for (const contour::io::PinRecord& r : *records) {
        const Status s = set_pin(*model, r.polyline_id, static_cast<int32_t>(r.vertex), r.normal);
        if (!s.ok()) return report(Status::error(s.code(), std::string(path) + ":" + std::to_string(r.line) + ": " + s.message()));
    }
    return report(Status::success());
}

int ct_model_update(ct_model* model, ct_progress_fn progress, void* user)
{
    if (model == nullptr) return report(invalid("model is NULL"));
    if (model->polylines.empty()) return report(invalid("the model has no polylines"));
    StageProgress stages;
    if (progress != nullptr)
        stages = [progress, user](const char* stage, double fraction) { return progress(user, stage, fraction) != 0; };
    auto result = update_model(*model, stages);
    if (!result.ok()) return report(result.status());
    model->result = std::move(result).value();
    model->result_polylines = model->polylines;
    model->field_is_result = true;
    return report(Status::success());
}

int ct_model_stats_get(const ct_model* model, ct_model_stats* stats)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    const contour::ModelPipelineResult& r = *model->result;
    ct_model_stats s = CT_MODEL_STATS_INIT;
    s.polylines = r.normals.stats.polylines;
    s.nodes = r.normals.stats.nodes;
    s.pieces = r.normals.stats.pieces;
    s.components = r.normals.stats.components;
    s.pinned_segments = r.normals.stats.pinned_segments;
    s.constraints = clamp_count(r.model.constraints);
    s.cell_size = r.cell_size;
    s.seconds_normals = r.seconds.normals;
    s.seconds_solve = r.seconds.solve;
    s.seconds_mesh = r.seconds.mesh;
    s.seconds_remesh = r.seconds.remesh;
    const contour::UpdateStats& u = r.model.last_update;
    s.update_incremental = u.incremental ? 1 : 0;
    s.constraints_added = clamp_count(u.constraints_added);
    s.constraints_removed = clamp_count(u.constraints_removed);
    s.cells = clamp_count(r.model.cells);
    s.cells_solved = clamp_count(u.cells_solved);
    s.cells_bordered = clamp_count(u.cells_bordered);
    s.cells_reused = clamp_count(u.cells_reused);
    s.cells_moved = clamp_count(u.cells_moved);
    s.moved_iterations = clamp_count(u.moved_iterations);
    return report(contour::capi::write_versioned(s, stats, "stats"));
}

int ct_model_vertex_normals(const ct_model* model, int64_t id, double* normals, size_t capacity, size_t* count)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    size_t index = 0;
    if (find_polyline(model->result_polylines, id, &index) == nullptr) return report(not_found(id));
    const std::vector<contour::Vec3>& n = model->result->normals.vertex_normals[index];
    return report(fill_buffer(n.size(), normals, capacity, count, "normals", [&] {
        for (size_t i = 0; i < n.size(); ++i)
            for (int k = 0; k < 3; ++k) normals[3 * i + static_cast<size_t>(k)] = n[i][k];
    }));
}

int ct_model_write_normals_csv(const ct_model* model, const char* path)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    if (path == nullptr) return report(invalid("path is NULL"));
    return report(contour::io::write_normals_csv(path, model->result_polylines, model->result->normals.vertex_normals));
}

int ct_model_nodes(const ct_model* model, ct_node* nodes, size_t capacity, size_t* count)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    const auto& reports = model->result->normals.nodes;
    return report(fill_buffer(reports.size(), nodes, capacity, count, "nodes", [&] {
        for (size_t i = 0; i < reports.size(); ++i) {
            const contour::NodeReport& r = reports[i];
            nodes[i] = ct_node{r.position.x(), r.position.y(), r.position.z(), r.normal.x(), r.normal.y(), r.normal.z(),
                               r.reliability, r.degree, r.has_pinned_neighbour ? 1 : 0};
        }
    }));
}

int ct_model_suggested_pins(const ct_model* model, ct_pin_suggestion* suggestions, size_t capacity, size_t* count)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    const auto& list = model->result->normals.suggestions;
    return report(fill_buffer(list.size(), suggestions, capacity, count, "suggestions", [&] {
        for (size_t i = 0; i < list.size(); ++i) {
            const contour::PinSuggestion& p = list[i];
            suggestions[i] = ct_pin_suggestion{p.polyline_id, p.segment, p.current_normal.x(), p.current_normal.y(),
                                               p.current_normal.z(), p.settled_length, p.score};
        }
    }));
}

int ct_model_mesh(const ct_model* model, ct_mesh** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = nullptr;
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    auto* mesh = new (std::nothrow) ct_mesh;
    if (mesh == nullptr) return report(Status::error(Errc::out_of_memory, "no memory for a mesh"));
    mesh->mesh = model->result->mesh;
    *out = mesh;
    return report(Status::success());
}

int ct_model_values(const ct_model* model, const double* xyz, size_t count, size_t stride, double* values)
{
    const Status ready = need_result(model);
    if (!ready.ok()) return report(ready);
    if (!model->field_is_result)
        return report(invalid("the last update failed after its solve: call ct_model_update again"));
    if (count == 0) return report(Status::success());
    if (xyz == nullptr || values == nullptr) return report(invalid("xyz and values must not be NULL"));
    if (stride == 0) stride = 3;
    if (stride < 3) return report(invalid("stride must be 0 or at least 3 doubles"));
    if (stride > std::numeric_limits<size_t>::max() / count)
        return report(invalid("count * stride overflows"));
    for (size_t i = 0; i < count; ++i)
        for (size_t k = 0; k < 3; ++k)
            if (!std::isfinite(xyz[i * stride + k]))
                return report(invalid("point " + std::to_string(i) + " has a non-finite coordinate"));
    // In chunks: a caller's count never decides how much is allocated.
    constexpr size_t kChunk = size_t{1} << 14;
    std::vector<contour::Vec3> points;
    points.reserve(std::min(count, kChunk));
    for (size_t start = 0; start < count; start += kChunk) {
        const size_t n = std::min(kChunk, count - start);
        points.clear();
        for (size_t i = start; i < start + n; ++i)
            points.emplace_back(xyz[i * stride], xyz[i * stride + 1], xyz[i * stride + 2]);
        model->field->values(points, std::span<double>(values + start, n));
    }
    return report(Status::success());
}

}  // extern "C"
