#include "touch_input.hpp"

#include <imgui.h>

#include <cmath>

namespace contour::tablet {

bool TouchInput::handle(const SDL_Event& event, int window_width, int window_height)
{
    using Kind = PointerEvent::Kind;
    switch (event.type) {
    case SDL_MOUSEMOTION:
        if (event.motion.which == SDL_TOUCH_MOUSEID) return true;
        pacer_.push({Kind::move, static_cast<float>(event.motion.x), static_cast<float>(event.motion.y)});
        return true;
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP:
        if (event.button.which == SDL_TOUCH_MOUSEID) return true;
        if (event.button.button != SDL_BUTTON_LEFT) return true;
        touch_pointer_ = false;
        pacer_.push({event.type == SDL_MOUSEBUTTONDOWN ? Kind::press : Kind::release,
                     static_cast<float>(event.button.x), static_cast<float>(event.button.y)});
        return true;
    case SDL_FINGERDOWN:
    case SDL_FINGERMOTION:
    case SDL_FINGERUP: {
        const float x = event.tfinger.x * static_cast<float>(window_width);
        const float y = event.tfinger.y * static_cast<float>(window_height);
        const size_t before = fingers_.size();
        if (event.type == SDL_FINGERUP)
            fingers_.erase(event.tfinger.fingerId);
        else
            fingers_[event.tfinger.fingerId] = {x, y};
        touch_pointer_ = true;
        if (fingers_.size() >= 2) {
            // A second finger turns the tap or drag into a gesture: release the pointer.
            if (before < 2) {
                pacer_.push({Kind::release, x, y});
                last_distance_ = 0;
            }
            update_gesture();
        } else if (before < 2) {
            pacer_.push({event.type == SDL_FINGERDOWN ? Kind::press
                         : event.type == SDL_FINGERUP ? Kind::release
                                                      : Kind::move,
                         x, y});
        }
        return true;
    }
    case SDL_MOUSEWHEEL:
        if (event.wheel.which == SDL_TOUCH_MOUSEID) return true;
        gesture_.zoom *= std::pow(1.1f, static_cast<float>(event.wheel.y));
        return false;  // the backend scrolls lists with it too
    default:
        return false;
    }
}

void TouchInput::update_gesture()
{
    auto it = fingers_.begin();
    const Point a = it->second, b = (++it)->second;
    const float distance = std::hypot(a.x - b.x, a.y - b.y);
    const float cx = 0.5f * (a.x + b.x), cy = 0.5f * (a.y + b.y);
    if (last_distance_ > 0 && distance > 0) {
        gesture_.zoom *= distance / last_distance_;
        gesture_.pan_x += cx - last_cx;
        gesture_.pan_y += cy - last_cy;
    }
    last_distance_ = distance;
    last_cx = cx;
    last_cy = cy;
}

void TouchInput::apply_to_imgui()
{
    const PointerState state = pacer_.next_frame();
    ImGuiIO& io = ImGui::GetIO();
    if (state.x >= 0) io.MousePos = ImVec2(state.x, state.y);
    io.MouseDown[0] = state.down;
    io.MouseDown[1] = io.MouseDown[2] = false;
    // The backend captures the mouse while a button is down; under X11 that grab eats touch events.
    if (touch_pointer_) SDL_CaptureMouse(SDL_FALSE);
}

Gesture TouchInput::take_gesture()
{
    const Gesture out = gesture_;
    gesture_ = Gesture{};
    return out;
}

}  // namespace contour::tablet
