#include "theme.hpp"

#include <SDL.h>

#include <algorithm>

namespace contour::tablet {

namespace {
float g_scale = 1.0f;
}

float display_scale(int display_index, float override_scale)
{
    if (override_scale > 0) return override_scale;
    float ddpi = 0, hdpi = 0, vdpi = 0;
    // X servers without density information report 96 or nothing: treat that as a desktop (1.0).
    if (SDL_GetDisplayDPI(display_index, &ddpi, &hdpi, &vdpi) != 0 || !(ddpi > 0)) return 1.0f;
    return std::clamp(ddpi / 160.0f, 1.0f, 4.0f);
}

float dp(float value) { return value * g_scale; }

void apply_theme(float scale)
{
    g_scale = scale;
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    ImGui::StyleColorsDark(&style);
    ImVec4* c = style.Colors;
    const ImVec4 black(0, 0, 0, 1), white(1, 1, 1, 1), amber(1.0f, 0.55f, 0.0f, 1), grey(0.22f, 0.22f, 0.22f, 1);
    c[ImGuiCol_WindowBg] = black;
    c[ImGuiCol_ChildBg] = black;
    c[ImGuiCol_PopupBg] = black;
    c[ImGuiCol_Text] = white;
    c[ImGuiCol_Border] = white;
    c[ImGuiCol_FrameBg] = grey;
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.35f, 0.35f, 0.35f, 1);
    c[ImGuiCol_FrameBgActive] = amber;
    c[ImGuiCol_Button] = grey;
    c[ImGuiCol_ButtonHovered] = ImVec4(0.4f, 0.4f, 0.4f, 1);
    c[ImGuiCol_ButtonActive] = amber;
    c[ImGuiCol_Header] = grey;
    c[ImGuiCol_HeaderHovered] = ImVec4(0.4f, 0.4f, 0.4f, 1);
    c[ImGuiCol_HeaderActive] = amber;
    c[ImGuiCol_PlotHistogram] = amber;
    c[ImGuiCol_CheckMark] = amber;
    c[ImGuiCol_SliderGrab] = amber;
    c[ImGuiCol_SliderGrabActive] = white;
    // Frames as tall as a touch target: font 18 dp + 2 x 15 dp padding = 48 dp.
    style.FramePadding = ImVec2(dp(16), dp(15));
    style.ItemSpacing = ImVec2(dp(10), dp(10));
    style.ItemInnerSpacing = ImVec2(dp(10), dp(8));
    style.WindowPadding = ImVec2(dp(10), dp(10));
    style.ScrollbarSize = dp(40);
    style.GrabMinSize = dp(40);
    style.FrameBorderSize = 1.0f;
    style.WindowBorderSize = 0.0f;
    style.TouchExtraPadding = ImVec2(dp(4), dp(4));
    style.FrameRounding = dp(4);

    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    ImFontConfig font;
    font.SizePixels = dp(18);
    io.Fonts->AddFontDefault(&font);
}

}  // namespace contour::tablet
