#include "pointer_pacer.hpp"

namespace contour::tablet {

void PointerPacer::push(const PointerEvent& event)
{
    // Consecutive moves collapse: only the latest position matters.
    if (event.kind == PointerEvent::Kind::move && !queue_.empty() && queue_.back().kind == PointerEvent::Kind::move)
        queue_.back() = event;
    else
        queue_.push_back(event);
}

PointerState PointerPacer::next_frame()
{
    while (!queue_.empty()) {
        PointerEvent& event = queue_.front();
        const bool moved = event.x != state_.x || event.y != state_.y;
        if (event.kind == PointerEvent::Kind::move) {
            state_.x = event.x;
            state_.y = event.y;
            queue_.pop_front();
            // A move followed by a button change is shown alone first.
            return state_;
        }
        if (moved) {
            // Hover the target one frame before the button changes there.
            state_.x = event.x;
            state_.y = event.y;
            return state_;
        }
        const bool down = event.kind == PointerEvent::Kind::press;
        queue_.pop_front();
        if (down != state_.down) {
            state_.down = down;
            return state_;
        }
    }
    return state_;
}

}  // namespace contour::tablet
