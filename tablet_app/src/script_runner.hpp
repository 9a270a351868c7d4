// Runs parsed script commands against a Session, as taps on the screens would.
// The window (or a test) supplies the hooks: drawing frames while an update
// runs, screenshots, the 3D view's angles.
#pragma once

#include "script.hpp"
#include "session.hpp"

#include <array>

namespace contour::tablet {

class ScriptHooks {
public:
    virtual ~ScriptHooks() = default;
    // Draws one frame of the UI (the update runs meanwhile on its worker thread).
    virtual void frame() = 0;
    virtual Status screenshot(const std::string& screen) = 0;
    virtual void orbit(double yaw_deg, double pitch_deg, double zoom) = 0;
    // A finger's tap at window pixel (x, y), through SDL's finger events as a touch screen sends them.
    virtual Status tap(double x, double y);
    // Where the last frame drew the button labelled `label`, and the middle of a model polyline's segment.
    virtual Result<std::array<double, 2>> button_position(const std::string& label);
    virtual Result<std::array<double, 2>> segment_position(int64_t polyline_id, int32_t segment);
};

Status run_script_command(Session& session, const ScriptCommand& command, ScriptHooks& hooks);

}  // namespace contour::tablet
