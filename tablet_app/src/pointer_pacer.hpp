// Feeds Dear ImGui 1.86 one pointer change per frame. 1.86 reads the mouse as
// a per-frame state, so a touch whose press and release arrive in one frame is
// lost (the "tap twice" bug) and a press at a new position lands before the
// widget under it is hovered. The pacer moves the pointer first, presses in a
// later frame, and releases in the frame after that.
#pragma once

#include <cstddef>
#include <deque>

namespace contour::tablet {

struct PointerEvent {
    enum class Kind { move, press, release };
    Kind kind = Kind::move;
    float x = 0, y = 0;
};

struct PointerState {
    float x = -1, y = -1;
    bool down = false;
};

class PointerPacer {
public:
    void push(const PointerEvent& event);
    // The state for the next frame: at most one button change, never at an unseen position.
    PointerState next_frame();
    bool idle() const { return queue_.empty(); }

private:
    std::deque<PointerEvent> queue_;
    PointerState state_;
};

}  // namespace contour::tablet
