#include "session.hpp"

#include <stb_image.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace contour::tablet {

namespace {

Status capi_error(const std::string& what)
{
    return Status::error(static_cast<Errc>(ct_last_error_code()), what + ": " + ct_last_error());
}

struct MeshDeleter {
    void operator()(ct_mesh* mesh) const { ct_mesh_free(mesh); }
};
using MeshHandle = std::unique_ptr<ct_mesh, MeshDeleter>;

std::string json_number(double value)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// Names in the store come from the geologist's keyboard: escape them for JSON.
std::string json_string(const std::string& text)
{
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
            out += escaped;
            continue;
        }
        out += c;
    }
    return out + "\"";
}

std::optional<int64_t> parse_id(const std::string& text)
{
    int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

double point_segment_distance(double x, double y, const double* a, const double* b)
{
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double length2 = dx * dx + dy * dy;
    const double f = length2 > 0 ? std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / length2, 0.0, 1.0) : 0.0;
    return std::hypot(x - a[0] - f * dx, y - a[1] - f * dy);
}

}  // namespace

const std::vector<std::string>& Session::screen_names()
{
    static const std::vector<std::string> names = {"Capture", "Crop",   "Vectorize", "Georeference",
                                                   "Normals", "Model", "Export"};
    return names;
}

Result<std::unique_ptr<Session>> Session::open(const std::string& project_path)
{
    CT_ASSIGN_OR_RETURN(ProjectStore store, ProjectStore::open(project_path));
    std::unique_ptr<Session> session(new Session(std::move(store)));
    // Reopen where the geologist was.
    CT_ASSIGN_OR_RETURN(const std::string screen, session->store_.state("screen"));
    const auto& names = screen_names();
    if (std::find(names.begin(), names.end(), screen) != names.end()) session->screen_ = screen;
    CT_ASSIGN_OR_RETURN(const std::string sketch, session->store_.state("sketch"));
    if (const std::optional<int64_t> id = parse_id(sketch)) CT_RETURN_IF_ERROR(session->select_sketch(*id));
    CT_ASSIGN_OR_RETURN(const std::string version, session->store_.state("model_version"));
    // A missing mesh file costs the 3D view, not the project: say so and open.
    if (const std::optional<int64_t> id = parse_id(version))
        if (const Status shown = session->restore_version(*id); !shown.ok()) session->message = shown.to_string();
    return session;
}

Status Session::set_screen(const std::string& name)
{
    const auto& names = screen_names();
    if (std::find(names.begin(), names.end(), name) == names.end())
        return Status::error(Errc::invalid_argument, "no screen named '" + name + "'");
    CT_RETURN_IF_ERROR(save_georef_draft());
    CT_RETURN_IF_ERROR(store_.set_state("screen", name));
    screen_ = name;
    return Status::success();
}

Status Session::set_camera(const std::string& spec)
{
    camera_.reset();  // one camera at a time: the old one is closed before the new one opens
    CT_ASSIGN_OR_RETURN(CameraFeed feed, CameraFeed::open(spec, frame_listener_));
    camera_.emplace(std::move(feed));
    return Status::success();
}

Status Session::snap(bool wait_for_next)
{
    if (!camera_) return Status::error(Errc::invalid_argument, "no camera: start with --camera");
    if (wait_for_next || !camera_->has_frame()) CT_RETURN_IF_ERROR(camera_->take_still(std::chrono::milliseconds(3000)));
    CT_ASSIGN_OR_RETURN(const std::vector<uint8_t> png, camera_->latest_png());
    CT_ASSIGN_OR_RETURN(const int64_t id, store_.add_sketch(png, ".png"));
    CT_RETURN_IF_ERROR(select_sketch(id));
    message = "saved sketch " + std::to_string(id) + " (frame " + std::to_string(camera_->sequence()) + " of " +
              camera_->name() + ")";
    return Status::success();
}

Status Session::select_sketch(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(const std::vector<StoredSketch> all, store_.sketches());
    for (const StoredSketch& sketch : all) {
        if (sketch.id != sketch_id) continue;
        CT_RETURN_IF_ERROR(save_georef_draft());  // the form of the sketch being left
        sketch_id_ = sketch_id;
        CT_RETURN_IF_ERROR(store_.set_state("sketch", std::to_string(sketch_id)));
        CT_RETURN_IF_ERROR(load_sketch());
        return Status::success();
    }
    return Status::error(Errc::not_found, "no sketch " + std::to_string(sketch_id) + " in the project");
}

Status Session::load_sketch()
{
    CT_ASSIGN_OR_RETURN(const std::vector<StoredSketch> all, store_.sketches());
    const StoredSketch* sketch = nullptr;
    for (const StoredSketch& s : all)
        if (s.id == sketch_id_) sketch = &s;
    if (sketch == nullptr) return Status::error(Errc::not_found, "no sketch " + std::to_string(sketch_id_));
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load(sketch->image_path.c_str(), &width, &height, &channels, 4);
    if (pixels == nullptr)
        return Status::error(Errc::parse, "reading the photo " + sketch->image_path + ": " + stbi_failure_reason());
    photo_.width = width;
    photo_.height = height;
    photo_.rgba.assign(pixels, pixels + static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    ++photo_.generation;
    stbi_image_free(pixels);
    const double w = width - 1.0, h = height - 1.0;
    corners_ = sketch->corners.value_or(std::array<double, 8>{0, 0, w, 0, w, h, 0, h});
    CT_ASSIGN_OR_RETURN(lines_, store_.lines(sketch_id_));
    CT_ASSIGN_OR_RETURN(const std::optional<Georef> georef, store_.georef(sketch_id_));
    applied_.reset();
    if (georef) {
        CT_ASSIGN_OR_RETURN(std::vector<ControlPoint> points, store_.control_points(sketch_id_));
        applied_ = GeorefDraft{*georef, std::move(points)};
    }
    // The form as last typed, else as last applied.
    CT_ASSIGN_OR_RETURN(const std::optional<GeorefDraft> draft, store_.georef_draft(sketch_id_));
    draft_ = draft ? *draft : applied_.value_or(GeorefDraft{});
    draft_edited_ = false;
    CT_ASSIGN_OR_RETURN(georef_result_, store_.georef_result(sketch_id_));
    residuals_.clear();
    // Residuals are refitted, not stored: a fit that no longer holds costs the list, not the sketch.
    if (georef_result_)
        if (const Status fitted = fit_residuals(); !fitted.ok()) message = fitted.to_string();
    return Status::success();
}

Status Session::fit_residuals()
{
    residuals_.clear();
    CT_ASSIGN_OR_RETURN(const std::string json, description(sketch_id_));
    size_t count = 0;
    if (ct_georef_residuals(json.c_str(), nullptr, 0, &count) != CT_OK) return capi_error("fitting the control points");
    std::vector<ct_georef_residual> residuals(count);
    if (ct_georef_residuals(json.c_str(), residuals.data(), residuals.size(), &count) != CT_OK)
        return capi_error("fitting the control points");
    residuals_ = std::move(residuals);
    return Status::success();
}

void Session::georef_edited(std::chrono::steady_clock::time_point now)
{
    draft_edited_ = true;
    draft_edited_at_ = now;
}

Status Session::save_georef_draft_if_due(std::chrono::steady_clock::time_point now)
{
    if (!draft_edited_ || now - draft_edited_at_ < kGeorefSaveDelay) return Status::success();
    return save_georef_draft();
}

Status Session::save_georef_draft()
{
    if (!draft_edited_ || sketch_id_ == 0) return Status::success();
    CT_RETURN_IF_ERROR(store_.save_georef_draft(sketch_id_, draft_));
    draft_edited_ = false;
    return Status::success();
}

Status Session::set_corners(const std::array<double, 8>& corners)
{
    if (sketch_id_ == 0) return Status::error(Errc::invalid_argument, "no sketch: snap a photo first");
    CT_RETURN_IF_ERROR(store_.set_crop(sketch_id_, corners));
    corners_ = corners;
    return Status::success();
}

Status Session::vectorize()
{
    if (sketch_id_ == 0) return Status::error(Errc::invalid_argument, "no sketch: snap a photo first");
    CT_ASSIGN_OR_RETURN(const std::vector<StoredSketch> all, store_.sketches());
    std::string path;
    for (const StoredSketch& s : all)
        if (s.id == sketch_id_) path = s.image_path;
    ct_vectorize_options options = CT_VECTORIZE_OPTIONS_INIT;
    options.crop = CT_CROP_CORNERS;
    std::copy(corners_.begin(), corners_.end(), options.corners);
    ct_sketch* raw = nullptr;
    if (ct_vectorize_file(path.c_str(), &options, &raw) != CT_OK) return capi_error("vectorizing " + path);
    std::unique_ptr<ct_sketch, void (*)(ct_sketch*)> sketch(raw, ct_sketch_free);
    size_t count = 0;
    if (ct_sketch_line_count(sketch.get(), &count) != CT_OK) return capi_error("reading the lines");
    std::vector<StoredLine> lines;
    for (size_t i = 0; i < count; ++i) {
        StoredLine line;
        size_t vertices = 0;
        (void)ct_sketch_line(sketch.get(), i, &line.line_id, nullptr, 0, &vertices);
        line.xy.resize(2 * vertices);
        if (ct_sketch_line(sketch.get(), i, &line.line_id, line.xy.data(), vertices, &vertices) != CT_OK)
            return capi_error("reading line " + std::to_string(i));
        if (line.line_id < 0 || line.line_id >= kLineIdsPerSketch)
            return Status::error(Errc::unsupported, "line id " + std::to_string(line.line_id) + " out of range");
        lines.push_back(std::move(line));
    }
    CT_RETURN_IF_ERROR(store_.replace_lines(sketch_id_, lines));
    lines_ = std::move(lines);
    message = "vectorized: " + std::to_string(lines_.size()) + " lines saved";
    return Status::success();
}

std::optional<int64_t> Session::line_near(double x, double y, double max_distance) const
{
    std::optional<int64_t> best;
    double best_distance = max_distance;
    for (const StoredLine& line : lines_)
        for (size_t i = 0; i + 3 < line.xy.size(); i += 2) {
            const double d = point_segment_distance(x, y, &line.xy[i], &line.xy[i + 2]);
            if (d <= best_distance) {
                best_distance = d;
                best = line.line_id;
            }
        }
    return best;
}

Status Session::tap_line(double x, double y, const std::string& action)
{
    const std::optional<int64_t> id = line_near(x, y, 30.0);
    if (!id) return Status::error(Errc::not_found, "no line near the tap");
    if (action == "delete") {
        CT_RETURN_IF_ERROR(store_.delete_line(sketch_id_, *id));
    } else if (action == "contact" || action == "drift_outline") {
        CT_RETURN_IF_ERROR(
            store_.set_line_kind(sketch_id_, *id, action == "contact" ? LineKind::contact : LineKind::drift_outline));
    } else if (action == "split") {
        // Split at the vertex nearest the tap.
        const auto it = std::find_if(lines_.begin(), lines_.end(), [&](const StoredLine& l) { return l.line_id == *id; });
        size_t nearest = 0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < it->xy.size() / 2; ++i) {
            const double d = std::hypot(it->xy[2 * i] - x, it->xy[2 * i + 1] - y);
            if (d < best) {
                best = d;
                nearest = i;
            }
        }
        CT_RETURN_IF_ERROR(store_.split_line(sketch_id_, *id, nearest).status());
    } else {
        return Status::error(Errc::invalid_argument, "unknown line action '" + action + "'");
    }
    CT_ASSIGN_OR_RETURN(lines_, store_.lines(sketch_id_));
    message = "line " + std::to_string(*id) + ": " + action + " saved";
    return Status::success();
}

Status Session::join_near(double x1, double y1, double x2, double y2)
{
    const std::optional<int64_t> a = line_near(x1, y1, 30.0), b = line_near(x2, y2, 30.0);
    if (!a || !b) return Status::error(Errc::not_found, "no line near one of the taps");
    CT_RETURN_IF_ERROR(store_.join_lines(sketch_id_, *a, *b));
    CT_ASSIGN_OR_RETURN(lines_, store_.lines(sketch_id_));
    message = "joined lines " + std::to_string(*a) + " and " + std::to_string(*b);
    return Status::success();
}

Status Session::save_station(const Station& station)
{
    CT_ASSIGN_OR_RETURN(const int64_t id, store_.add_station(station));
    draft_.georef.station_id = id;
    draft_edited_ = true;
    return save_georef_draft();
}

Result<int64_t> Session::station_id(const std::string& name)
{
    CT_ASSIGN_OR_RETURN(const std::vector<Station> stations, store_.stations());
    for (const Station& s : stations)
        if (s.name == name) return s.id;
    return Status::error(Errc::not_found, "no station named '" + name + "'");
}

Result<std::string> Session::description(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(const std::optional<Georef> georef, store_.georef(sketch_id));
    if (!georef) return Status::error(Errc::not_found, "sketch " + std::to_string(sketch_id) + " is not georeferenced");
    CT_ASSIGN_OR_RETURN(const std::vector<Station> stations, store_.stations());
    const Station* station = nullptr;
    for (const Station& s : stations)
        if (s.id == georef->station_id) station = &s;
    if (station == nullptr) return Status::error(Errc::not_found, "the sketch's station is missing");
    CT_ASSIGN_OR_RETURN(const std::vector<ControlPoint> points, store_.control_points(sketch_id));
    const auto triple = [](double a, double b, double c) {
        return "[" + json_number(a) + ", " + json_number(b) + ", " + json_number(c) + "]";
    };
    std::string json = "{\"sketch_id\": " + std::to_string(sketch_id) + ", \"station\": " + json_string(station->name) +
                       ", \"kind\": " + json_string(georef->kind) + ", \"drift\": {\"station_point\": " +
                       triple(station->easting, station->northing, station->rl) +
                       ", \"azimuth_deg\": " + json_number(georef->azimuth_deg) +
                       ", \"plunge_deg\": " + json_number(georef->plunge_deg) +
                       ", \"face_distance\": " + json_number(georef->face_distance) +
                       ", \"width\": " + json_number(georef->width) + ", \"height\": " + json_number(georef->height) +
                       "}, \"fit\": " + json_string(georef->fit) + ", \"control_points\": [";
    for (size_t i = 0; i < points.size(); ++i) {
        const ControlPoint& p = points[i];
        json += (i ? ", " : "") + std::string("{\"pixel\": [") + json_number(p.px) + ", " + json_number(p.py) +
                "], \"point\": " + triple(p.easting, p.northing, p.rl) + "}";
    }
    return json + "], \"polyline_id_offset\": " + std::to_string(sketch_id * kLineIdsPerSketch) + "}";
}

Status Session::apply_georef()
{
    if (sketch_id_ == 0) return Status::error(Errc::invalid_argument, "no sketch: snap a photo first");
    CT_RETURN_IF_ERROR(save_georef_draft());
    CT_RETURN_IF_ERROR(store_.save_georef(sketch_id_, draft_.georef, draft_.points));
    // The stored placement is now the draft, unplaced until the fit below holds.
    applied_ = draft_;
    georef_result_.reset();
    residuals_.clear();
    CT_ASSIGN_OR_RETURN(const std::string json, description(sketch_id_));
    // A scratch model tells whether the placement holds and what its residual is.
    ct_model* raw_model = nullptr;
    ct_sketch* raw_sketch = nullptr;
    if (ct_model_create(nullptr, &raw_model) != CT_OK || ct_sketch_create(&raw_sketch) != CT_OK) {
        ct_model_free(raw_model);
        return capi_error("creating a scratch model");
    }
    ModelHandle model(raw_model);
    std::unique_ptr<ct_sketch, void (*)(ct_sketch*)> sketch(raw_sketch, ct_sketch_free);
    for (const StoredLine& line : lines_)
        if (line.kind == LineKind::contact)
            (void)ct_sketch_add_line(sketch.get(), line.line_id, line.xy.data(), line.xy.size() / 2, 0);
    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    if (ct_model_add_sketch(model.get(), sketch.get(), json.c_str(), &report) != CT_OK) {
        Status failure = capi_error("georeferencing sketch " + std::to_string(sketch_id_));
        message = failure.message();
        return failure;
    }
    CT_RETURN_IF_ERROR(fit_residuals());
    CT_RETURN_IF_ERROR(store_.set_georef_result(sketch_id_, GeorefResult{report.rms, report.redundancy}));
    georef_result_ = GeorefResult{report.rms, report.redundancy};
    char text[200];
    const auto worst = std::max_element(residuals_.begin(), residuals_.end(), [](const auto& a, const auto& b) {
        return a.in_plane < b.in_plane;
    });
    std::snprintf(text, sizeof text, "georeferenced: %d polylines, RMS %.4f m, %d redundant; worst point %d: %.4f m",
                  report.polylines_added, report.rms, report.redundancy,
                  worst != residuals_.end() ? worst->index + 1 : 0, worst != residuals_.end() ? worst->in_plane : 0.0);
    message = text;
    return Status::success();
}

Result<ModelInput> Session::model_input()
{
    ModelInput input;
    CT_ASSIGN_OR_RETURN(const std::vector<StoredSketch> sketches, store_.sketches());
    std::vector<std::pair<int64_t, int64_t>> included;
    for (const StoredSketch& sketch : sketches) {
        CT_ASSIGN_OR_RETURN(const std::optional<GeorefResult> placed, store_.georef_result(sketch.id));
        if (!placed) continue;
        SketchInput one;
        one.sketch_id = sketch.id;
        CT_ASSIGN_OR_RETURN(one.description, description(sketch.id));
        CT_ASSIGN_OR_RETURN(const std::vector<StoredLine> lines, store_.lines(sketch.id));
        for (const StoredLine& line : lines) {
            if (line.kind != LineKind::contact) continue;
            one.line_ids.push_back(line.line_id);
            one.line_xy.push_back(line.xy);
            included.emplace_back(sketch.id, line.line_id);
        }
        input.sketches.push_back(std::move(one));
    }
    if (input.sketches.empty()) return Status::error(Errc::invalid_argument, "no georeferenced sketch yet");
    CT_ASSIGN_OR_RETURN(const std::vector<Pin> pins, store_.pins());
    for (const Pin& pin : pins)
        if (std::find(included.begin(), included.end(), std::pair(pin.sketch_id, pin.line_id)) != included.end())
            input.pins.push_back({pin.sketch_id * kLineIdsPerSketch + pin.line_id, pin.segment, pin.nx, pin.ny, pin.nz});
    return input;
}

Status Session::start_update()
{
    CT_ASSIGN_OR_RETURN(ModelInput input, model_input());
    if (!worker_.start(std::move(input))) return Status::error(Errc::invalid_argument, "an update is already running");
    message = "updating the model";
    return Status::success();
}

Status Session::poll_update()
{
    switch (worker_.state()) {
    case ModelWorker::State::succeeded:
        return adopt(worker_.finish());
    case ModelWorker::State::failed:
    case ModelWorker::State::cancelled: {
        worker_.wait();
        const bool cancelled = worker_.state() == ModelWorker::State::cancelled;
        message = cancelled ? "update cancelled: the previous model stays" : worker_.error();
        (void)worker_.finish();
        // Back to idle so the next poll does not report it again.
        return cancelled ? Status::success() : Status::error(Errc::numerical, message);
    }
    default:
        return Status::success();
    }
}

Status Session::adopt(const ct_model* model)
{
    ct_mesh* raw_mesh = nullptr;
    if (ct_model_mesh(model, &raw_mesh) != CT_OK) return capi_error("reading the mesh");
    MeshHandle mesh(raw_mesh);
    CT_ASSIGN_OR_RETURN(const std::vector<ModelVersion> versions, store_.model_versions());
    const std::string path = store_.files_dir() + "/model_" + std::to_string(versions.size() + 1) + ".ply";
    if (ct_mesh_save(mesh.get(), path.c_str()) != CT_OK) return capi_error("saving " + path);
    size_t vertices = 0, triangles = 0, polylines = 0;
    (void)ct_mesh_counts(mesh.get(), &vertices, &triangles);
    (void)ct_model_polyline_count(model, &polylines);
    const UpdateStats stats = worker_.stats();
    CT_ASSIGN_OR_RETURN(const int64_t version,
                        store_.add_model_version({0, "", path, static_cast<int64_t>(polylines),
                                                  static_cast<int64_t>(triangles), "update", stats.incremental,
                                                  stats.cells_solved, stats.cells}));
    CT_RETURN_IF_ERROR(load_mesh(path, version));
    // Lines, normals, nodes and suggestions of the update, relative to the mesh's origin.
    scene_.lines.clear();
    for (size_t i = 0; i < polylines; ++i) {
        SceneLine line;
        size_t count = 0;
        (void)ct_model_polyline(model, i, &line.polyline_id, nullptr, nullptr, 0, &count);
        line.xyz.resize(3 * count);
        (void)ct_model_polyline(model, i, &line.polyline_id, nullptr, line.xyz.data(), count, &count);
        line.normals.resize(3 * count);
        if (ct_model_vertex_normals(model, line.polyline_id, line.normals.data(), count, &count) != CT_OK)
            line.normals.clear();
        for (size_t k = 0; k < line.xyz.size(); ++k) line.xyz[k] -= scene_.origin[k % 3];
        scene_.lines.push_back(std::move(line));
    }
    size_t count = 0;
    (void)ct_model_nodes(model, nullptr, 0, &count);
    scene_.nodes.resize(count);
    (void)ct_model_nodes(model, scene_.nodes.data(), count, &count);
    for (ct_node& node : scene_.nodes) {
        node.x -= scene_.origin[0];
        node.y -= scene_.origin[1];
        node.z -= scene_.origin[2];
    }
    (void)ct_model_suggested_pins(model, nullptr, 0, &count);
    scene_.suggestions.resize(count);
    (void)ct_model_suggested_pins(model, scene_.suggestions.data(), count, &count);
    message = "model version " + std::to_string(version) + " saved: " + std::to_string(triangles) + " triangles, " +
              solved_text(stats.incremental, stats.cells_solved, stats.cells);
    return Status::success();
}

Status Session::load_mesh(const std::string& path, int64_t version)
{
    ct_mesh* raw = nullptr;
    if (ct_mesh_load(path.c_str(), &raw) != CT_OK) return capi_error("loading " + path);
    MeshHandle mesh(raw);
    size_t vertices = 0, triangles = 0;
    (void)ct_mesh_counts(mesh.get(), &vertices, &triangles);
    std::vector<double> xyz(3 * vertices);
    scene_.triangles.resize(3 * triangles);
    (void)ct_mesh_vertices(mesh.get(), xyz.data(), vertices);
    (void)ct_mesh_triangles(mesh.get(), scene_.triangles.data(), triangles);
    if (vertices > 0) {
        std::array<double, 3> low{xyz[0], xyz[1], xyz[2]}, high = low;
        for (size_t i = 0; i < xyz.size(); ++i) {
            low[i % 3] = std::min(low[i % 3], xyz[i]);
            high[i % 3] = std::max(high[i % 3], xyz[i]);
        }
        for (int k = 0; k < 3; ++k) scene_.origin[k] = 0.5 * (low[k] + high[k]);
        scene_.radius = 0.5 * std::hypot(high[0] - low[0], high[1] - low[1], high[2] - low[2]);
    }
    for (size_t i = 0; i < xyz.size(); ++i) xyz[i] -= scene_.origin[i % 3];
    scene_.vertices = std::move(xyz);
    scene_.version = version;
    ++scene_.mesh_generation;
    return Status::success();
}

Status Session::restore_version(int64_t version)
{
    CT_ASSIGN_OR_RETURN(const std::vector<ModelVersion> versions, store_.model_versions());
    for (const ModelVersion& v : versions) {
        if (v.id != version) continue;
        CT_RETURN_IF_ERROR(load_mesh(v.mesh_path, v.id));
        CT_RETURN_IF_ERROR(store_.set_state("model_version", std::to_string(v.id)));
        message = "showing model version " + std::to_string(v.id) + " of " + v.created_at;
        return Status::success();
    }
    return Status::error(Errc::not_found, "no model version " + std::to_string(version));
}

Status Session::pin_segment(int64_t polyline_id, int32_t segment, bool flip)
{
    for (const SceneLine& line : scene_.lines) {
        if (line.polyline_id != polyline_id) continue;
        const size_t vertices = line.normals.size() / 3;
        if (segment < 0 || static_cast<size_t>(segment) + 1 >= vertices + (vertices > 1 ? 1 : 0))
            return Status::error(Errc::invalid_argument, "no segment " + std::to_string(segment));
        const size_t a = static_cast<size_t>(segment), b = std::min(a + 1, vertices - 1);
        double n[3];
        for (int k = 0; k < 3; ++k) n[k] = line.normals[3 * a + static_cast<size_t>(k)] + line.normals[3 * b + static_cast<size_t>(k)];
        const double length = std::hypot(n[0], n[1], n[2]);
        if (!(length > 0)) return Status::error(Errc::degenerate, "the segment has no normal estimate");
        const double sign = flip ? -1.0 : 1.0;
        CT_RETURN_IF_ERROR(store_.set_pin({polyline_id / kLineIdsPerSketch, polyline_id % kLineIdsPerSketch, segment,
                                           sign * n[0] / length, sign * n[1] / length, sign * n[2] / length}));
        message = std::string(flip ? "flipped" : "pinned") + " polyline " + std::to_string(polyline_id) + " segment " +
                  std::to_string(segment) + ": update the model to apply";
        return Status::success();
    }
    return Status::error(Errc::not_found, "polyline " + std::to_string(polyline_id) + " is not in the model");
}

Status Session::pin_suggested()
{
    if (scene_.suggestions.empty()) return Status::error(Errc::not_found, "no suggested pin: update the model first");
    const ct_pin_suggestion& best = scene_.suggestions.front();
    CT_RETURN_IF_ERROR(store_.set_pin({best.polyline_id / kLineIdsPerSketch, best.polyline_id % kLineIdsPerSketch,
                                       best.segment, best.nx, best.ny, best.nz}));
    message = "pinned the suggested segment " + std::to_string(best.segment) + " of polyline " +
              std::to_string(best.polyline_id);
    return Status::success();
}

Status Session::write_normals(const std::string& path)
{
    const ct_model* model = worker_.model();
    if (model == nullptr) return Status::error(Errc::invalid_argument, "no model to read normals from: update the model first");
    if (ct_model_write_normals_csv(model, path.c_str()) != CT_OK) return capi_error("writing " + path);
    message = "wrote the normals to " + path;
    return Status::success();
}

Status Session::export_mesh(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::vector<ModelVersion> versions, store_.model_versions());
    for (const ModelVersion& v : versions) {
        if (v.id != scene_.version) continue;
        ct_mesh* raw = nullptr;
        if (ct_mesh_load(v.mesh_path.c_str(), &raw) != CT_OK) return capi_error("loading " + v.mesh_path);
        MeshHandle mesh(raw);
        if (ct_mesh_save(mesh.get(), path.c_str()) != CT_OK) return capi_error("exporting " + path);
        message = "exported model version " + std::to_string(v.id) + " to " + path;
        return Status::success();
    }
    return Status::error(Errc::invalid_argument, "no model to export: update the model first");
}

}  // namespace contour::tablet
