// The seven screens of the field workflow. Each draws the session's state and
// turns taps into Session calls; nothing here stores anything itself.
#pragma once

#include "gl_texture.hpp"
#include "mesh_renderer.hpp"
#include "orbit_view.hpp"
#include "session.hpp"
#include "touch_input.hpp"

#include <imgui.h>

#include <array>
#include <optional>
#include <string>

namespace contour::tablet {

struct Ui {
    Ui(Session& s, TextureCache& t, MeshRenderer& m) : session(s), textures(t), mesh(m) {}
    Session& session;
    TextureCache& textures;
    MeshRenderer& mesh;
    OrbitView view;
    Gesture gesture;        // this frame's two-finger pinch and pan
    bool poll_in_draw = true;  // the scripted mode polls the worker itself
    // Screen-local state that is not worth saving.
    int dragged_corner = -1;
    std::array<double, 8> crop_draft{};
    std::string line_action;  // none until the geologist picks one: a stray tap deletes nothing
    std::optional<ImVec2> join_first;
    bool adding_points = false;
    char station_name[64] = "";
    double station_xyz[3] = {0, 0, 0};
    // The 3D view's rectangle (left, top, width, height) in the last frame it was drawn, for scripted taps.
    std::array<float, 4> scene_rect{};
    int64_t picked_polyline = -1;
    int32_t picked_segment = -1;
    char export_path[512] = "orebody.ply";
};

// The whole window: tab bar, the current screen, the status line.
void draw_ui(Ui& ui);

void draw_capture(Ui& ui);
void draw_crop(Ui& ui);
void draw_vectorize(Ui& ui);
void draw_georeference(Ui& ui);
void draw_normals(Ui& ui);
void draw_model(Ui& ui);
void draw_export(Ui& ui);

// Shared pieces.
bool touch_button(const char* label, float width = 0.0f);

// Where the scripted mode's taps land: the centre of the touch_button labelled `label` (its
// text before any "##") in the last frame drawn, and the middle of a model polyline's segment in
// the last 3D view drawn.
std::optional<ImVec2> button_centre(const std::string& label);
std::optional<ImVec2> segment_centre(const Ui& ui, int64_t polyline_id, int32_t segment);
void report(Ui& ui, const Status& status);

// The current photo fitted into the region at the cursor; maps photo pixels to screen and back.
struct PhotoFrame {
    ImVec2 origin;
    float scale = 1;
    bool valid = false;
    ImVec2 to_screen(double x, double y) const
    {
        return ImVec2(origin.x + static_cast<float>(x) * scale, origin.y + static_cast<float>(y) * scale);
    }
    ImVec2 to_photo(ImVec2 p) const { return ImVec2((p.x - origin.x) / scale, (p.y - origin.y) / scale); }
};
// Draws the photo (brightness 0..1) in a region of `size`; the region is an invisible button.
PhotoFrame draw_photo(Ui& ui, ImVec2 size, float brightness, const char* id);

// The 3D view: orbit with one finger, pinch and pan with two; mesh and/or lines with normals.
void draw_scene(Ui& ui, ImVec2 size, bool mesh, bool normals);

}  // namespace contour::tablet
