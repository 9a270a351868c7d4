#include "screens.hpp"
#include "elide_text.hpp"
#include "theme.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace contour::tablet {

namespace {

struct DrawnButton {
    std::string label;
    ImVec2 centre;
};
// The touch buttons of the frame being drawn and of the last one (ImGui keeps no list of its items).
std::vector<DrawnButton> drawing_buttons, drawn_buttons;

}  // namespace

bool touch_button(const char* label, float width)
{
    const bool pressed = ImGui::Button(label, ImVec2(width, dp(kTouchTargetDp)));
    const ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
    std::string text = label;
    text = text.substr(0, text.find("##"));
    drawing_buttons.push_back({std::move(text), ImVec2(0.5f * (low.x + high.x), 0.5f * (low.y + high.y))});
    return pressed;
}

std::optional<ImVec2> button_centre(const std::string& label)
{
    for (const DrawnButton& button : drawn_buttons)
        if (button.label == label) return button.centre;
    return std::nullopt;
}

void report(Ui& ui, const Status& status)
{
    if (!status.ok()) ui.session.message = status.to_string();
}

PhotoFrame draw_photo(Ui& ui, ImVec2 size, float brightness, const char* id)
{
    PhotoFrame frame;
    const ImVec2 top_left = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton(id, ImVec2(std::max(size.x, 1.0f), std::max(size.y, 1.0f)));
    const Photo& photo = ui.session.photo();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    if (photo.width == 0) {
        draw->AddText(ImVec2(top_left.x + dp(20), top_left.y + dp(20)), IM_COL32_WHITE, "No sketch yet: snap one on Capture");
        return frame;
    }
    frame.scale = std::min(size.x / static_cast<float>(photo.width), size.y / static_cast<float>(photo.height));
    frame.origin = ImVec2(top_left.x + 0.5f * (size.x - frame.scale * static_cast<float>(photo.width)),
                          top_left.y + 0.5f * (size.y - frame.scale * static_cast<float>(photo.height)));
    frame.valid = true;
    const ImTextureID texture = ui.textures.get("sketch", photo.generation, photo.width, photo.height, photo.rgba);
    const auto level = static_cast<int>(255 * brightness);
    draw->AddImage(texture, frame.origin, frame.to_screen(photo.width, photo.height), ImVec2(0, 0), ImVec2(1, 1),
                   IM_COL32(level, level, level, 255));
    return frame;
}

void draw_ui(Ui& ui)
{
    drawn_buttons.swap(drawing_buttons);
    drawing_buttons.clear();
    ui.scene_rect = {};
    Session& session = ui.session;
    if (ui.poll_in_draw) report(ui, session.poll_update());
    report(ui, session.save_georef_draft_if_due(std::chrono::steady_clock::now()));
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin("contour", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings);
    const auto& names = Session::screen_names();
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float tab_width = (ImGui::GetContentRegionAvail().x - spacing * static_cast<float>(names.size() - 1)) /
                            static_cast<float>(names.size());
    for (size_t i = 0; i < names.size(); ++i) {
        if (i > 0) ImGui::SameLine();
        const bool current = names[i] == session.screen();
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::ColorConvertU32ToFloat4(kAccentColour));
        if (current) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0, 0, 0, 1));
        if (ImGui::Button(names[i].c_str(), ImVec2(tab_width, dp(56)))) report(ui, session.set_screen(names[i]));
        if (current) ImGui::PopStyleColor(2);
    }
    const float status_height = dp(40);
    ImGui::BeginChild("screen", ImVec2(0, -status_height), false, ImGuiWindowFlags_NoScrollbar);
    const std::string& screen = session.screen();
    if (screen == "Capture") draw_capture(ui);
    else if (screen == "Crop") draw_crop(ui);
    else if (screen == "Vectorize") draw_vectorize(ui);
    else if (screen == "Georeference") draw_georeference(ui);
    else if (screen == "Normals") draw_normals(ui);
    else if (screen == "Model") draw_model(ui);
    else draw_export(ui);
    ImGui::EndChild();
    ImGui::Separator();
    // The file's name, not its path: the whole line must fit 1280 px with the message after it.
    const std::string project = "Project " + std::filesystem::path(session.store().path()).filename().string() +
                                "  |  sketch " + std::to_string(session.sketch_id());
    ImGui::TextUnformatted(project.c_str());
    ImGui::SameLine();
    // One line at the bottom: a long message (a path) loses its middle, not its end.
    const auto measure = [](std::string_view s) { return ImGui::CalcTextSize(s.data(), s.data() + s.size()).x; };
    const std::string message = elide_middle("|  " + session.message, ImGui::GetContentRegionAvail().x, measure);
    ImGui::TextUnformatted(message.c_str());
    ImGui::End();
}

}  // namespace contour::tablet
