// The 3D screens: Normals (lines with their normals; tap a segment to pin or
// flip it; doubtful nodes and suggested pins highlighted), Model (the mesh,
// update with progress and cancel) and Export.
#include "screens.hpp"
#include "theme.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace contour::tablet {

namespace {

struct Viewport {
    float left, top, width, height;
};

ScreenPoint project(const Ui& ui, const Viewport& v, const double* p)
{
    return ui.view.project(p[0], p[1], p[2], v.left, v.top, v.width, v.height, ui.session.scene().radius);
}

// The model polyline segment nearest a screen point, within a touch target.
std::pair<int64_t, int32_t> pick_segment(const Ui& ui, const Viewport& v, ImVec2 tap)
{
    std::pair<int64_t, int32_t> best{-1, -1};
    float best_distance = dp(kTouchTargetDp) / 2;
    for (const SceneLine& line : ui.session.scene().lines)
        for (size_t i = 0; i + 5 < line.xyz.size(); i += 3) {
            const ScreenPoint a = project(ui, v, &line.xyz[i]), b = project(ui, v, &line.xyz[i + 3]);
            const float dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
            const float f = l2 > 0 ? std::clamp(((tap.x - a.x) * dx + (tap.y - a.y) * dy) / l2, 0.0f, 1.0f) : 0.0f;
            const float d = std::hypot(tap.x - a.x - f * dx, tap.y - a.y - f * dy);
            if (d < best_distance) {
                best_distance = d;
                best = {line.polyline_id, static_cast<int32_t>(i / 3)};
            }
        }
    return best;
}

void progress_bar(Ui& ui)
{
    ModelWorker& worker = ui.session.worker();
    if (worker.state() == ModelWorker::State::running) {
        char label[64];
        std::snprintf(label, sizeof label, "%s %.0f%%", worker.stage().c_str(), 100 * worker.fraction());
        // Each on its own row: side by side they would not fit the tool panel.
        ImGui::ProgressBar(static_cast<float>(worker.fraction()), ImVec2(-1, dp(kTouchTargetDp)), label);
        if (touch_button("Cancel the update", -1)) worker.cancel();
    } else if (touch_button("Update model", -1)) {
        report(ui, ui.session.start_update());
    }
}

}  // namespace

std::optional<ImVec2> segment_centre(const Ui& ui, int64_t polyline_id, int32_t segment)
{
    if (!(ui.scene_rect[2] > 0) || segment < 0) return std::nullopt;
    const Viewport v{ui.scene_rect[0], ui.scene_rect[1], ui.scene_rect[2], ui.scene_rect[3]};
    for (const SceneLine& line : ui.session.scene().lines) {
        const size_t i = 3 * static_cast<size_t>(segment);
        if (line.polyline_id != polyline_id || i + 5 >= line.xyz.size()) continue;
        const ScreenPoint a = project(ui, v, &line.xyz[i]), b = project(ui, v, &line.xyz[i + 3]);
        const ImVec2 middle(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
        if (middle.x < v.left || middle.y < v.top || middle.x >= v.left + v.width || middle.y >= v.top + v.height)
            return std::nullopt;  // out of the view: a tap there would hit something else
        return middle;
    }
    return std::nullopt;
}

void draw_scene(Ui& ui, ImVec2 size, bool mesh, bool normals)
{
    const ImVec2 top_left = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("scene", ImVec2(std::max(size.x, 1.0f), std::max(size.y, 1.0f)));
    const Viewport v{top_left.x, top_left.y, size.x, size.y};
    ui.scene_rect = {v.left, v.top, v.width, v.height};
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) ui.view.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsItemHovered() || ui.gesture.zoom != 1.0f) {
        ui.view.pinch(ui.gesture.zoom);
        ui.view.pan_x += ui.gesture.pan_x;
        ui.view.pan_y += ui.gesture.pan_y;
    }
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->PushClipRect(top_left, ImVec2(top_left.x + size.x, top_left.y + size.y), true);
    draw->AddRectFilled(top_left, ImVec2(top_left.x + size.x, top_left.y + size.y), IM_COL32(12, 12, 24, 255));
    const Scene& scene = ui.session.scene();
    if (mesh) {
        ui.mesh.draw(draw, scene, ui.view, {v.left, v.top, v.width, v.height});
        if (!ui.mesh.error().empty()) ui.session.message = ui.mesh.error();
    }
    const double tick = 0.06 * scene.radius;
    for (const SceneLine& line : scene.lines) {
        std::vector<ImVec2> points;
        for (size_t i = 0; i + 2 < line.xyz.size(); i += 3) {
            const ScreenPoint p = project(ui, v, &line.xyz[i]);
            points.push_back({p.x, p.y});
            if (normals && line.normals.size() == line.xyz.size()) {
                double tip[3];
                for (size_t k = 0; k < 3; ++k) tip[k] = line.xyz[i + k] + tick * line.normals[i + k];
                const ScreenPoint q = project(ui, v, tip);
                draw->AddLine({p.x, p.y}, {q.x, q.y}, IM_COL32(255, 255, 255, 200), dp(1.5f));
            }
        }
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), kContactColour, ImDrawFlags_None, dp(mesh ? 2 : 3));
    }
    if (normals) {
        for (const ct_node& node : scene.nodes) {
            const double p[3] = {node.x, node.y, node.z};
            const ScreenPoint s = project(ui, v, p);
            // Doubtful nodes (a poor plane fit) in red: where a pin helps.
            draw->AddCircleFilled({s.x, s.y}, dp(node.reliability < 0.5 ? 10 : 6),
                                  node.reliability < 0.5 ? kDoubtfulColour : kNodeColour);
        }
        for (const ct_pin_suggestion& suggestion : scene.suggestions)
            for (const SceneLine& line : scene.lines) {
                const size_t i = 3 * static_cast<size_t>(suggestion.segment);
                if (line.polyline_id != suggestion.polyline_id || i + 5 >= line.xyz.size()) continue;
                const ScreenPoint a = project(ui, v, &line.xyz[i]), b = project(ui, v, &line.xyz[i + 3]);
                draw->AddLine({a.x, a.y}, {b.x, b.y}, kSuggestedColour, dp(8));
                // A segment is a few pixels long: a ring, a touch target across, shows where to tap.
                draw->AddCircle({0.5f * (a.x + b.x), 0.5f * (a.y + b.y)}, dp(kTouchTargetDp) / 2, kSuggestedColour, 0, dp(4));
            }
        // The tapped segment in white, under its pin: a pinned one shows green in a white border.
        if (ui.picked_polyline >= 0)
            for (const SceneLine& line : scene.lines) {
                const size_t i = 3 * static_cast<size_t>(ui.picked_segment);
                if (line.polyline_id != ui.picked_polyline || i + 5 >= line.xyz.size()) continue;
                const ScreenPoint a = project(ui, v, &line.xyz[i]), b = project(ui, v, &line.xyz[i + 3]);
                draw->AddLine({a.x, a.y}, {b.x, b.y}, IM_COL32_WHITE, dp(14));
            }
        // Pins saved in the project, in green (a handful of rows: read each frame).
        if (auto pins = ui.session.store().pins(); pins.ok())
            for (const Pin& pin : *pins)
                for (const SceneLine& line : scene.lines) {
                    const size_t i = 3 * static_cast<size_t>(pin.segment);
                    if (line.polyline_id != pin.sketch_id * kLineIdsPerSketch + pin.line_id || i + 5 >= line.xyz.size())
                        continue;
                    const ScreenPoint a = project(ui, v, &line.xyz[i]), b = project(ui, v, &line.xyz[i + 3]);
                    draw->AddLine({a.x, a.y}, {b.x, b.y}, kPinnedColour, dp(8));
                }
        // A tap, not an orbit drag, picks a segment.
        if (ImGui::IsItemDeactivated() && io.MouseDragMaxDistanceSqr[0] < dp(10) * dp(10)) {
            const auto [polyline, segment] = pick_segment(ui, v, io.MousePos);
            ui.picked_polyline = polyline;
            ui.picked_segment = segment;
        }
    }
    if (scene.vertices.empty() && scene.lines.empty())
        draw->AddText(ImVec2(top_left.x + dp(20), top_left.y + dp(20)), IM_COL32_WHITE, "No model yet: Update model");
    draw->PopClipRect();
}

void draw_normals(Ui& ui)
{
    Session& session = ui.session;
    const float side = dp(340);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    draw_scene(ui, ImVec2(avail.x - side - ImGui::GetStyle().ItemSpacing.x, avail.y), false, true);
    ImGui::SameLine();
    ImGui::BeginChild("normal_tools", ImVec2(0, 0), true);
    progress_bar(ui);
    ImGui::Text("%zu nodes, %zu suggested pins", session.scene().nodes.size(), session.scene().suggestions.size());
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kNodeColour), "blue: node, planes agree");
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kDoubtfulColour), "red: doubtful node");
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kSuggestedColour), "magenta: suggested pin");
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kPinnedColour), "green: pinned segment");
    ImGui::Separator();
    if (ui.picked_polyline >= 0) {
        ImGui::Text("Polyline %lld, segment %d", static_cast<long long>(ui.picked_polyline), ui.picked_segment);
        if (touch_button("Pin as shown", -1)) report(ui, session.pin_segment(ui.picked_polyline, ui.picked_segment, false));
        if (touch_button("Flip and pin", -1)) report(ui, session.pin_segment(ui.picked_polyline, ui.picked_segment, true));
    } else {
        ImGui::TextWrapped("Tap a segment to pin or flip its normal.");
    }
    if (touch_button("Pin the best suggestion", -1)) report(ui, session.pin_suggested());
    auto pins = session.store().pins();
    ImGui::Text("%zu pins saved", pins.ok() ? pins->size() : 0);
    ImGui::EndChild();
}

void draw_model(Ui& ui)
{
    Session& session = ui.session;
    const float side = dp(340);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    draw_scene(ui, ImVec2(avail.x - side - ImGui::GetStyle().ItemSpacing.x, avail.y), true, false);
    ImGui::SameLine();
    ImGui::BeginChild("model_tools", ImVec2(0, 0), true);
    progress_bar(ui);
    if (session.scene().version > 0)
        ImGui::Text("Version %lld: %zu triangles", static_cast<long long>(session.scene().version),
                    session.scene().triangles.size() / 3);
    if (touch_button("Reset view", -1)) ui.view = OrbitView{};
    ImGui::Separator();
    ImGui::TextUnformatted("History: tap a version to go back");
    ImGui::BeginChild("history");
    auto versions = session.store().model_versions();
    if (versions.ok())
        for (auto it = versions->rbegin(); it != versions->rend(); ++it) {
            // "v3  12-13 10:21  94k tri" over "re-solved 44 of 135 cells": month, day and minute fit the
            // panel, and how the update solved it; the shown one is lit.
            char label[160];
            const std::string& at = it->created_at;
            const std::string solved = solved_text(it->incremental, it->cells_solved, it->cells);
            std::snprintf(label, sizeof label, "v%lld  %.5s %.5s  %lldk tri%s%s###v%lld", static_cast<long long>(it->id),
                          at.size() > 5 ? at.c_str() + 5 : "", at.size() > 11 ? at.c_str() + 11 : "",
                          static_cast<long long>((it->triangles + 500) / 1000), solved.empty() ? "" : "\n",
                          solved.c_str(), static_cast<long long>(it->id));
            const bool shown = it->id == session.scene().version;
            if (shown) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::ColorConvertU32ToFloat4(kAccentColour));
            if (shown) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0, 0, 0, 1));
            // Two lines of text: taller than the 48 dp minimum.
            if (ImGui::Button(label, ImVec2(-1, dp(solved.empty() ? kTouchTargetDp : 64)))) report(ui, session.restore_version(it->id));
            if (shown) ImGui::PopStyleColor(2);
        }
    ImGui::EndChild();
    ImGui::EndChild();
}

void draw_export(Ui& ui)
{
    Session& session = ui.session;
    ImGui::Text("Model version %lld: %zu triangles", static_cast<long long>(session.scene().version),
                session.scene().triangles.size() / 3);
    ImGui::PushItemWidth(dp(700));
    ImGui::InputText("File", ui.export_path, sizeof ui.export_path);
    ImGui::PopItemWidth();
    static const char* const formats[] = {".ply", ".obj", ".stl", ".dxf", ".dtm"};
    for (const char* format : formats) {
        ImGui::SameLine();
        if (touch_button(format, dp(90))) {
            std::string path = ui.export_path;
            const size_t dot = path.find_last_of('.');
            path = (dot == std::string::npos ? path : path.substr(0, dot)) + format;
            std::snprintf(ui.export_path, sizeof ui.export_path, "%s", path.c_str());
        }
    }
    if (touch_button("Export", dp(300))) report(ui, session.export_mesh(ui.export_path));
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    draw_scene(ui, avail, true, false);
}

}  // namespace contour::tablet
