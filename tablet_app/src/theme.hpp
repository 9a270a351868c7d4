// Made for a gloved hand in a dark drift: a high-contrast theme, every touch
// target at least 48 dp, sizes scaled by the display's density (1 dp = 1 px at 160 dpi).
#pragma once

#include <imgui.h>

namespace contour::tablet {

inline constexpr float kTouchTargetDp = 48.0f;

// The colours the screens draw with; the scripted-mode test looks for them in the screenshots.
inline constexpr ImU32 kContactColour = IM_COL32(255, 220, 0, 255);   // geological contacts: yellow
inline constexpr ImU32 kOutlineColour = IM_COL32(0, 200, 255, 255);   // drift outlines: cyan
inline constexpr ImU32 kAccentColour = IM_COL32(255, 140, 0, 255);    // the current screen's tab
inline constexpr ImU32 kDoubtfulColour = IM_COL32(255, 40, 40, 255);  // doubtful nodes, warnings
inline constexpr ImU32 kSuggestedColour = IM_COL32(255, 0, 255, 255); // suggested pins: magenta
inline constexpr ImU32 kPinnedColour = IM_COL32(0, 255, 90, 255);     // pins: green
inline constexpr ImU32 kNodeColour = IM_COL32(90, 160, 255, 255);     // nodes whose planes agree: blue
inline constexpr ImU32 kWorstPointColour = IM_COL32(255, 0, 255, 255); // the worst-fitting control point: magenta

// Density of the window's display / 160, or `override_scale` when > 0.
float display_scale(int display_index, float override_scale);

// Applies the theme and the sizes for `scale`; loads the default font at 18 dp.
void apply_theme(float scale);

// dp to pixels at the scale applied last.
float dp(float value);

}  // namespace contour::tablet
