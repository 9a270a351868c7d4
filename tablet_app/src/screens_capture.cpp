// Capture (live preview of the camera, snap) and Crop (drag four corners).
#include "screens.hpp"
#include "theme.hpp"

#include <algorithm>
#include <chrono>

#include <cmath>

namespace contour::tablet {

void draw_capture(Ui& ui)
{
    Session& session = ui.session;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float side = dp(320);
    ImGui::BeginChild("preview", ImVec2(avail.x - side, 0));
    CameraFeed* camera = session.camera();
    if (camera == nullptr) {
        ImGui::TextWrapped("No camera. Start with --camera /dev/videoN, libcamera:ID or sim:DIR.");
    } else {
        // Live: the newest frame the capture thread queued, if any; the UI never waits for the camera.
        report(ui, camera->poll(std::chrono::milliseconds(0)).status());
        ImGui::Text("Live: %s, frame %llu", camera->name().c_str(), static_cast<unsigned long long>(camera->sequence()));
        if (camera->has_frame()) {
            const ImVec2 region = ImGui::GetContentRegionAvail();
            const float scale = std::min(region.x / static_cast<float>(camera->width()),
                                         (region.y - dp(70)) / static_cast<float>(camera->height()));
            ImGui::Image(ui.textures.get("preview", camera->sequence(), camera->width(), camera->height(), camera->rgba()),
                         ImVec2(scale * static_cast<float>(camera->width()), scale * static_cast<float>(camera->height())));
        }
        if (touch_button("SNAP", dp(320))) {
            const Status status = session.snap(false);
            report(ui, status);
            if (status.ok()) report(ui, session.set_screen("Crop"));
        }
    }
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("sketches", ImVec2(0, 0), true);
    ImGui::TextUnformatted("Sketches in the project");
    auto sketches = session.sketches();
    if (sketches.ok())
        for (const StoredSketch& s : *sketches) {
            const std::string label = "Sketch " + std::to_string(s.id) + (s.id == session.sketch_id() ? "  (open)" : "");
            if (touch_button(label.c_str(), -1)) report(ui, session.select_sketch(s.id));
        }
    ImGui::EndChild();
}

void draw_crop(Ui& ui)
{
    Session& session = ui.session;
    ImGui::TextUnformatted("Drag the four corners onto the drawing's corners.");
    // Half a handle of room around the photo, so that a handle at its edge covers neither the text nor the button.
    const float handle = dp(kTouchTargetDp) / 2;
    ImGui::Dummy(ImVec2(0, handle));
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const PhotoFrame frame = draw_photo(ui, ImVec2(avail.x, avail.y - dp(70) - handle), 0.8f, "crop_photo");
    if (!frame.valid) return;
    const bool photo_activated = ImGui::IsItemActivated(), photo_active = ImGui::IsItemActive(),
               photo_deactivated = ImGui::IsItemDeactivated();
    ImGui::Dummy(ImVec2(0, handle - ImGui::GetStyle().ItemSpacing.y));
    // While a corner moves only the draft changes; the store gets it when the finger lifts.
    std::array<double, 8>& corners = ui.crop_draft;
    if (ui.dragged_corner < 0) corners = session.corners();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImGuiIO& io = ImGui::GetIO();
    if (photo_activated) {
        // The nearest handle within a touch target's reach is grabbed.
        float best = handle * 1.5f;
        ui.dragged_corner = -1;
        for (int i = 0; i < 4; ++i) {
            const ImVec2 p = frame.to_screen(corners[2 * static_cast<size_t>(i)], corners[2 * static_cast<size_t>(i) + 1]);
            const float d = std::hypot(p.x - io.MousePos.x, p.y - io.MousePos.y);
            if (d < best) {
                best = d;
                ui.dragged_corner = i;
            }
        }
    }
    if (photo_active && ui.dragged_corner >= 0) {
        const ImVec2 p = frame.to_photo(io.MousePos);
        const Photo& photo = session.photo();
        corners[2 * static_cast<size_t>(ui.dragged_corner)] = std::clamp(static_cast<double>(p.x), 0.0, photo.width - 1.0);
        corners[2 * static_cast<size_t>(ui.dragged_corner) + 1] = std::clamp(static_cast<double>(p.y), 0.0, photo.height - 1.0);
    }
    if (photo_deactivated && ui.dragged_corner >= 0) {
        report(ui, session.set_corners(corners));
        ui.dragged_corner = -1;
    }
    ImVec2 points[4];
    for (size_t i = 0; i < 4; ++i) points[i] = frame.to_screen(corners[2 * i], corners[2 * i + 1]);
    draw->AddPolyline(points, 4, kAccentColour, ImDrawFlags_Closed, dp(3));
    for (size_t i = 0; i < 4; ++i) {
        draw->AddCircleFilled(points[i], handle, IM_COL32(255, 140, 0, 160));
        draw->AddCircle(points[i], handle, IM_COL32_WHITE, 0, dp(2));
    }
    if (touch_button("Vectorize this crop >", dp(320))) report(ui, session.set_screen("Vectorize"));
}

}  // namespace contour::tablet
