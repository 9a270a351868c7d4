// SDL input for ImGui 1.86 on a touch screen (../shared/NOTES.md): finger
// events drive the pointer through a PointerPacer (one change per frame, so a
// quick tap is never lost), SDL's mouse events synthesised from touch are
// dropped (they would double every tap), the mouse is never captured while a
// finger is down (capture swallows touch under X11), and two fingers make a
// pinch-and-pan gesture for the 3D view instead of a pointer.
#pragma once

#include "pointer_pacer.hpp"

#include <SDL.h>

#include <map>

namespace contour::tablet {

struct Gesture {
    float pan_x = 0, pan_y = 0;  // pixels since the last frame
    float zoom = 1.0f;           // factor since the last frame
};

class TouchInput {
public:
    // true when the event was taken here (the ImGui backend must not see it).
    bool handle(const SDL_Event& event, int window_width, int window_height);
    // After ImGui_ImplSDL2_NewFrame(): the pointer state of this frame.
    void apply_to_imgui();
    Gesture take_gesture();
    bool two_fingers() const { return fingers_.size() >= 2; }
    // No pointer change is waiting for a frame.
    bool idle() const { return pacer_.idle(); }

private:
    struct Point {
        float x, y;
    };
    void update_gesture();

    PointerPacer pacer_;
    std::map<SDL_FingerID, Point> fingers_;
    bool touch_pointer_ = false;
    float last_distance_ = 0, last_cx = 0, last_cy = 0;
    Gesture gesture_;
};

}  // namespace contour::tablet
