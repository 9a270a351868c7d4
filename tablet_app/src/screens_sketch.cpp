// Vectorize: the lines over the photo; tap a line to delete, split, join or
// mark it as a drift outline or a geological contact.
#include "screens.hpp"
#include "theme.hpp"

namespace contour::tablet {

void draw_vectorize(Ui& ui)
{
    Session& session = ui.session;
    const float side = dp(300);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    ImGui::BeginChild("lines_photo", ImVec2(avail.x - side, 0));
    const PhotoFrame frame = draw_photo(ui, ImGui::GetContentRegionAvail(), 0.45f, "vector_photo");
    if (frame.valid) {
        if (ImGui::IsItemClicked()) {
            const ImVec2 p = frame.to_photo(ImGui::GetIO().MousePos);
            if (ui.line_action.empty()) {
                session.message = "pick what a tap does first (Delete, Mark contact, ...)";
            } else if (ui.line_action != "join") {
                report(ui, session.tap_line(p.x, p.y, ui.line_action));
            } else if (!ui.join_first) {
                ui.join_first = p;
                session.message = "join: now tap the second line";
            } else {
                report(ui, session.join_near(ui.join_first->x, ui.join_first->y, p.x, p.y));
                ui.join_first.reset();
            }
        }
        ImDrawList* draw = ImGui::GetWindowDrawList();
        for (const StoredLine& line : session.lines()) {
            std::vector<ImVec2> points;
            for (size_t i = 0; i + 1 < line.xy.size(); i += 2) points.push_back(frame.to_screen(line.xy[i], line.xy[i + 1]));
            const ImU32 colour = line.kind == LineKind::contact ? kContactColour : kOutlineColour;
            draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, dp(4));
            if (!points.empty()) {
                const std::string label = std::to_string(line.line_id);
                draw->AddText(ImVec2(points[0].x + dp(6), points[0].y), colour, label.c_str());
            }
        }
        // The first line of a join, until the second is tapped.
        if (ui.join_first) {
            const ImVec2 p = frame.to_screen(ui.join_first->x, ui.join_first->y);
            draw->AddCircle(p, dp(kTouchTargetDp) / 2, kAccentColour, 0, dp(4));
        }
    }
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("line_tools", ImVec2(0, 0), true);
    if (touch_button("Vectorize", -1)) report(ui, session.vectorize());
    ImGui::Text("%zu lines", session.lines().size());
    ImGui::Separator();
    ImGui::TextUnformatted(ui.line_action.empty() ? "Pick a tool, tap a line:" : "Tap a line to:");
    static const char* const actions[][2] = {{"delete", "Delete"},         {"contact", "Mark contact"},
                                             {"drift_outline", "Mark drift outline"},
                                             {"split", "Split here"},      {"join", "Join two lines"}};
    for (const auto& action : actions) {
        const bool current = ui.line_action == action[0];
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::ColorConvertU32ToFloat4(kAccentColour));
        if (current) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0, 0, 0, 1));  // as the lit tab: black on amber
        if (touch_button(action[1], -1)) {
            // Tapping the lit tool again puts it down.
            ui.line_action = current ? "" : action[0];
            ui.join_first.reset();
        }
        if (current) ImGui::PopStyleColor(2);
    }
    ImGui::Separator();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kContactColour), "contact");
    ImGui::SameLine();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kOutlineColour), "drift outline");
    if (touch_button("Georeference >", -1)) report(ui, session.set_screen("Georeference"));
    ImGui::EndChild();
}

}  // namespace contour::tablet
