// Capture (live preview of the still source, snap) and Crop (drag four corners).
#include "screens.hpp"
#include "theme.hpp"

#include <stb_image.h>

#include <algorithm>

#include <cmath>

namespace contour::tablet {

namespace {

struct Preview {
    std::string path;
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    uint64_t generation = 0;
};

// The preview is decoded once per file, not every frame.
const Preview& preview_of(const std::string& path)
{
    static Preview cached;
    if (cached.path == path) return cached;
    cached.path = path;
    cached.rgba.clear();
    int channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &cached.width, &cached.height, &channels, 4);
    if (pixels != nullptr) {
        cached.rgba.assign(pixels, pixels + static_cast<size_t>(cached.width) * static_cast<size_t>(cached.height) * 4);
        stbi_image_free(pixels);
    }
    ++cached.generation;
    return cached;
}

}  // namespace

void draw_capture(Ui& ui)
{
    Session& session = ui.session;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float side = dp(320);
    ImGui::BeginChild("preview", ImVec2(avail.x - side, 0));
    const StillSource* camera = session.camera();
    if (camera == nullptr || camera->files().empty()) {
        ImGui::TextWrapped("No camera. Start with --camera DIR (photos in DIR stand in for the camera).");
    } else {
        ui.preview %= camera->files().size();
        const std::string& name = camera->files()[ui.preview];
        const Preview& preview = preview_of(*camera->path_of(name));
        ImGui::Text("Live preview: %s (%zu of %zu)", name.c_str(), ui.preview + 1, camera->files().size());
        if (!preview.rgba.empty()) {
            const ImVec2 region = ImGui::GetContentRegionAvail();
            const float scale = std::min(region.x / static_cast<float>(preview.width),
                                         (region.y - dp(60)) / static_cast<float>(preview.height));
            ImGui::Image(ui.textures.get("preview", preview.generation, preview.width, preview.height, preview.rgba),
                         ImVec2(scale * static_cast<float>(preview.width), scale * static_cast<float>(preview.height)));
        }
        if (touch_button("< Previous", dp(160))) ui.preview = (ui.preview + camera->files().size() - 1) % camera->files().size();
        ImGui::SameLine();
        if (touch_button("Next >", dp(160))) ui.preview = (ui.preview + 1) % camera->files().size();
        ImGui::SameLine();
        if (touch_button("SNAP", dp(240))) {
            report(ui, session.snap(name));
            if (session.message.rfind("saved", 0) == 0) report(ui, session.set_screen("Crop"));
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
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const PhotoFrame frame = draw_photo(ui, ImVec2(avail.x, avail.y - dp(70)), 0.8f, "crop_photo");
    if (!frame.valid) return;
    // While a corner moves only the draft changes; the store gets it when the finger lifts.
    std::array<double, 8>& corners = ui.crop_draft;
    if (ui.dragged_corner < 0) corners = session.corners();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float handle = dp(kTouchTargetDp) / 2;
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActivated()) {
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
    if (ImGui::IsItemActive() && ui.dragged_corner >= 0) {
        const ImVec2 p = frame.to_photo(io.MousePos);
        const Photo& photo = session.photo();
        corners[2 * static_cast<size_t>(ui.dragged_corner)] = std::clamp(static_cast<double>(p.x), 0.0, photo.width - 1.0);
        corners[2 * static_cast<size_t>(ui.dragged_corner) + 1] = std::clamp(static_cast<double>(p.y), 0.0, photo.height - 1.0);
    }
    if (ImGui::IsItemDeactivated() && ui.dragged_corner >= 0) {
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
