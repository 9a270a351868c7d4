// Georeference: station, drift azimuth and plunge, sketch kind; tap control
// points on the photo and type their mine-grid coordinates; the fit's residual
// per point, the worst one highlighted. The form is saved as it is typed.
#include "screens.hpp"
#include "theme.hpp"

#include <chrono>
#include <cstdio>

namespace contour::tablet {

namespace {

// The applied fit's residual of control point i, if the form still shows what was fitted.
const ct_georef_residual* residual_of(const Session& session, size_t i)
{
    if (!session.georef_draft_applied()) return nullptr;
    for (const ct_georef_residual& r : session.georef_residuals())
        if (r.index == static_cast<int32_t>(i)) return &r;
    return nullptr;
}

// Below half a millimetre every point fits as typed: nothing to single out.
constexpr double kWorthCheckingMetres = 0.0005;

// Three coordinate fields, each wide enough for a northing to the millimetre (7 digits, 3 decimals).
constexpr float kCoordinatesWidthDp = 390;

// The control point with the largest in-plane residual, or -1.
int32_t worst_point(const Session& session)
{
    if (!session.georef_draft_applied()) return -1;
    const ct_georef_residual* worst = nullptr;
    for (const ct_georef_residual& r : session.georef_residuals())
        if (r.index >= 0 && (worst == nullptr || r.in_plane > worst->in_plane)) worst = &r;
    return worst != nullptr && worst->in_plane >= kWorthCheckingMetres ? worst->index : -1;
}

}  // namespace

void draw_georeference(Ui& ui)
{
    Session& session = ui.session;
    Georef& g = session.georef_draft();
    std::vector<ControlPoint>& points = session.points_draft();
    bool edited = false;
    const int32_t worst = worst_point(session);
    const float side = dp(560);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    ImGui::BeginChild("georef_photo", ImVec2(avail.x - side, 0));
    const PhotoFrame frame = draw_photo(ui, ImGui::GetContentRegionAvail(), 0.7f, "georef_photo");
    if (frame.valid) {
        if (ui.adding_points && ImGui::IsItemClicked()) {
            const ImVec2 p = frame.to_photo(ImGui::GetIO().MousePos);
            points.push_back({p.x, p.y, 0, 0, 0});
            ui.adding_points = false;
            edited = true;
            session.message = "control point added: type its coordinates";
        }
        ImDrawList* draw = ImGui::GetWindowDrawList();
        for (const StoredLine& line : session.lines()) {
            std::vector<ImVec2> pts;
            for (size_t i = 0; i + 1 < line.xy.size(); i += 2) pts.push_back(frame.to_screen(line.xy[i], line.xy[i + 1]));
            draw->AddPolyline(pts.data(), static_cast<int>(pts.size()),
                              line.kind == LineKind::contact ? kContactColour : kOutlineColour, ImDrawFlags_None, dp(2));
        }
        for (size_t i = 0; i < points.size(); ++i) {
            const ImVec2 p = frame.to_screen(points[i].px, points[i].py);
            // The worst-fitting point gets a wide magenta ring: the peg to check first.
            if (static_cast<int32_t>(i) == worst) draw->AddCircle(p, dp(30), kWorstPointColour, 0, dp(6));
            draw->AddCircle(p, dp(16), kDoubtfulColour, 0, dp(3));
            draw->AddLine(ImVec2(p.x - dp(22), p.y), ImVec2(p.x + dp(22), p.y), kDoubtfulColour, dp(2));
            draw->AddLine(ImVec2(p.x, p.y - dp(22)), ImVec2(p.x, p.y + dp(22)), kDoubtfulColour, dp(2));
            char label[48];
            if (const ct_georef_residual* r = residual_of(session, i))
                std::snprintf(label, sizeof label, "%zu: %.3f m", i + 1, r->in_plane);
            else
                std::snprintf(label, sizeof label, "%zu", i + 1);
            // Labels point inwards, so those of pegs near the photo's right edge stay in view.
            const float width = ImGui::CalcTextSize(label).x;
            const bool right_half = p.x > frame.to_screen(session.photo().width / 2.0, 0).x;
            const float gap = dp(static_cast<int32_t>(i) == worst ? 36 : 18);  // clear of the marker (and the worst one's ring)
            draw->AddText(ImVec2(right_half ? p.x - gap - width : p.x + gap, p.y - dp(26)),
                          static_cast<int32_t>(i) == worst ? kWorstPointColour : IM_COL32_WHITE, label);
        }
    }
    ImGui::EndChild();
    ImGui::SameLine();
    // The form scrolls; Apply and what it reports stay below it, always in reach.
    const float footer = dp(kTouchTargetDp) + 3 * ImGui::GetTextLineHeightWithSpacing() + 4 * ImGui::GetStyle().ItemSpacing.y;
    ImGui::BeginChild("georef_panel", ImVec2(0, 0), true);
    ImGui::BeginChild("georef_form", ImVec2(0, -footer));
    ImGui::PushItemWidth(dp(260));
    auto stations = session.store().stations();
    std::string current = "(none)";
    if (stations.ok())
        for (const Station& s : *stations)
            if (s.id == g.station_id) current = s.name;
    if (ImGui::BeginCombo("Station", current.c_str())) {
        if (stations.ok())
            for (const Station& s : *stations)
                if (ImGui::Selectable(s.name.c_str(), s.id == g.station_id, 0, ImVec2(0, dp(kTouchTargetDp)))) {
                    g.station_id = s.id;
                    edited = true;
                }
        ImGui::EndCombo();
    }
    if (ImGui::CollapsingHeader("New station")) {
        ImGui::InputText("Name", ui.station_name, sizeof ui.station_name);
        ImGui::SetNextItemWidth(dp(kCoordinatesWidthDp));
        ImGui::InputScalarN("E N RL", ImGuiDataType_Double, ui.station_xyz, 3, nullptr, nullptr, "%.3f");
        if (touch_button("Save station", -1) && ui.station_name[0] != '\0')
            report(ui, session.save_station({0, ui.station_name, ui.station_xyz[0], ui.station_xyz[1], ui.station_xyz[2]}));
    }
    static const char* const kinds[] = {"face", "left_rib", "right_rib", "back", "floor"};
    if (ImGui::BeginCombo("Sketch kind", g.kind.c_str())) {
        for (const char* kind : kinds)
            if (ImGui::Selectable(kind, g.kind == kind, 0, ImVec2(0, dp(kTouchTargetDp)))) {
                g.kind = kind;
                edited = true;
            }
        ImGui::EndCombo();
    }
    edited |= ImGui::InputDouble("Azimuth (deg)", &g.azimuth_deg, 1.0, 10.0, "%.2f");
    edited |= ImGui::InputDouble("Plunge (deg)", &g.plunge_deg, 1.0, 5.0, "%.2f");
    edited |= ImGui::InputDouble("Face distance (m)", &g.face_distance, 0.5, 5.0, "%.2f");
    edited |= ImGui::InputDouble("Width (m)", &g.width, 0.1, 1.0, "%.2f");
    edited |= ImGui::InputDouble("Height (m)", &g.height, 0.1, 1.0, "%.2f");
    ImGui::PopItemWidth();
    ImGui::Separator();
    ImGui::Text("Control points (%zu): E N RL, residual", points.size());
    ImGui::PushItemWidth(dp(kCoordinatesWidthDp));
    for (size_t i = 0; i < points.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        double xyz[3] = {points[i].easting, points[i].northing, points[i].rl};
        char label[64];
        std::snprintf(label, sizeof label, "%zu", i + 1);
        if (ImGui::InputScalarN(label, ImGuiDataType_Double, xyz, 3, nullptr, nullptr, "%.3f")) {
            points[i].easting = xyz[0];
            points[i].northing = xyz[1];
            points[i].rl = xyz[2];
            edited = true;
        }
        if (const ct_georef_residual* r = residual_of(session, i)) {
            ImGui::SameLine();
            if (static_cast<int32_t>(i) == worst)
                ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kWorstPointColour), "%.3f m", r->in_plane);
            else
                ImGui::Text("%.3f m", r->in_plane);
        }
        ImGui::PopID();
    }
    ImGui::PopItemWidth();
    if (touch_button(ui.adding_points ? "Tap the photo..." : "Add control point", dp(260))) ui.adding_points = true;
    ImGui::SameLine();
    if (touch_button("Remove last", -1) && !points.empty()) {
        points.pop_back();
        edited = true;
    }
    if (edited) session.georef_edited(std::chrono::steady_clock::now());
    ImGui::EndChild();
    ImGui::Separator();
    if (touch_button("Apply and save", -1)) report(ui, session.apply_georef());
    // Only what the store holds is called saved.
    if (session.georef_draft_saved())
        ImGui::TextUnformatted("Form saved");
    else
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kAccentColour), "Saving...");
    if (const auto& result = session.georef_result(); result && session.georef_draft_applied()) {
        ImGui::Text("Placed: RMS %.4f m, %lld redundant", result->rms, static_cast<long long>(result->redundancy));
        if (worst >= 0)
            ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kWorstPointColour), "Worst fit: point %d, check its peg",
                               worst + 1);
    } else if (result)
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kDoubtfulColour), "Edited since placed: Apply again");
    else
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kDoubtfulColour), "Not placed yet");
    ImGui::EndChild();
}

}  // namespace contour::tablet
