// The app's state between the screens and the store: the current sketch, its
// photo and lines, the georeferencing being entered, the model update on its
// worker thread and the 3D scene to draw. Every edit goes to the store first
// and is shown only once the store has committed it.
#pragma once

#include "contour.h"
#include "contour/status.hpp"
#include "model_worker.hpp"
#include "project_store.hpp"
#include "camera_feed.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace contour::tablet {

// A Georeference edit is saved once the form has rested this long: one commit per pause, not per key.
inline constexpr std::chrono::milliseconds kGeorefSaveDelay{400};

struct Photo {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    uint64_t generation = 0;  // changes whenever the pixels do, for the GL texture
};

struct SceneLine {
    int64_t polyline_id = 0;
    std::vector<double> xyz;      // relative to Scene::origin
    std::vector<double> normals;  // per vertex, empty if the model was not updated with it
};

struct Scene {
    std::array<double, 3> origin{};  // mine grid; everything below is relative to it (floats would lose cm)
    std::vector<double> vertices;
    std::vector<uint32_t> triangles;
    std::vector<SceneLine> lines;
    std::vector<ct_node> nodes;
    std::vector<ct_pin_suggestion> suggestions;
    int64_t version = 0;  // the model version shown, 0 for none
    uint64_t mesh_generation = 0;  // changes whenever vertices or triangles do, for the GPU's copy
    double radius = 1.0;  // of the bounding sphere, for the view
};

class Session {
public:
    static Result<std::unique_ptr<Session>> open(const std::string& project_path);

    ProjectStore& store() { return store_; }
    const std::string& screen() const { return screen_; }
    Status set_screen(const std::string& name);
    static const std::vector<std::string>& screen_names();

    // Capture
    // "/dev/videoN", "libcamera:ID" or "sim:DIR".
    Status set_camera(const std::string& spec);
    // Called on the camera's converter thread whenever a preview frame is ready (the
    // window wakes its event loop with it); applies to cameras set afterwards.
    void set_frame_listener(std::function<void()> listener) { frame_listener_ = std::move(listener); }
    CameraFeed* camera() { return camera_ ? &*camera_ : nullptr; }
    void close_camera() { camera_.reset(); }
    // Saves the frame on the preview as a new sketch; wait_for_next: a still taken after the call.
    Status snap(bool wait_for_next);
    Status select_sketch(int64_t sketch_id);
    int64_t sketch_id() const { return sketch_id_; }
    const Photo& photo() const { return photo_; }
    Result<std::vector<StoredSketch>> sketches() { return store_.sketches(); }

    // Crop
    const std::array<double, 8>& corners() const { return corners_; }
    Status set_corners(const std::array<double, 8>& corners);

    // Vectorize
    Status vectorize();
    const std::vector<StoredLine>& lines() const { return lines_; }
    std::optional<int64_t> line_near(double x, double y, double max_distance) const;
    // action: delete, contact, drift_outline, split
    Status tap_line(double x, double y, const std::string& action);
    Status join_near(double x1, double y1, double x2, double y2);

    // Georeference. The form is a draft: edit it, call georef_edited(), and it is
    // saved once typing pauses for kGeorefSaveDelay; Apply saves it at once and fits.
    Georef& georef_draft() { return draft_.georef; }
    std::vector<ControlPoint>& points_draft() { return draft_.points; }
    void georef_edited(std::chrono::steady_clock::time_point now);
    // Saves an edited draft once it has rested kGeorefSaveDelay (the UI calls it every frame).
    Status save_georef_draft_if_due(std::chrono::steady_clock::time_point now);
    // Saves an edited draft now (before Apply, another sketch, another screen, quitting).
    Status save_georef_draft();
    // False while an edit is not in the store yet: the form says so.
    bool georef_draft_saved() const { return !draft_edited_; }
    // The draft is what the shown placement (result and residuals) was fitted to.
    bool georef_draft_applied() const { return applied_ && *applied_ == draft_; }
    Status save_station(const Station& station);
    Result<int64_t> station_id(const std::string& name);
    Status apply_georef();
    const std::optional<GeorefResult>& georef_result() const { return georef_result_; }
    // Each control point's residual in the last applied placement, in order (ct_georef_residuals).
    const std::vector<ct_georef_residual>& georef_residuals() const { return residuals_; }

    // Model and normals
    Status start_update();
    ModelWorker& worker() { return worker_; }
    const ModelWorker& worker() const { return worker_; }
    // Called every frame: adopts a finished update (saves its mesh as a new version).
    Status poll_update();
    const Scene& scene() const { return scene_; }
    Status pin_suggested();
    // Pins segment `segment` of a model polyline with its estimate (flip: the opposite).
    Status pin_segment(int64_t polyline_id, int32_t segment, bool flip);
    Status restore_version(int64_t version);
    Status export_mesh(const std::string& path);
    // The last update's vertex normals as an N.csv file.
    Status write_normals(const std::string& path);

    // The last message for the status bar.
    std::string message;

private:
    explicit Session(ProjectStore store) : store_(std::move(store)) {}
    Status load_sketch();
    Result<std::string> description(int64_t sketch_id);
    // The residuals of the sketch's applied placement.
    Status fit_residuals();
    Result<ModelInput> model_input();
    Status adopt(const ct_model* model);
    Status load_mesh(const std::string& path, int64_t version);

    ProjectStore store_;
    std::string screen_ = "Capture";
    std::function<void()> frame_listener_;
    std::optional<CameraFeed> camera_;
    int64_t sketch_id_ = 0;
    Photo photo_;
    std::array<double, 8> corners_{};
    std::vector<StoredLine> lines_;
    GeorefDraft draft_;
    bool draft_edited_ = false;  // changed since it was last saved
    std::chrono::steady_clock::time_point draft_edited_at_;
    std::optional<GeorefDraft> applied_;  // what georefs and control_points hold
    std::optional<GeorefResult> georef_result_;
    std::vector<ct_georef_residual> residuals_;
    ModelWorker worker_;
    Scene scene_;
};

}  // namespace contour::tablet
