#include "script_runner.hpp"

#include "frame_times.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace contour::tablet {

namespace {

Status need_numbers(const ScriptCommand& command, size_t count)
{
    if (command.numbers.size() != count)
        return Status::error(Errc::parse, "line " + std::to_string(command.line) + ": '" + command.name + "' takes " +
                                              std::to_string(count) + " numbers");
    return Status::success();
}

// A timed update draws at the display's refresh, as the app does while a finger
// moves the view the whole time (the worst case for the update); the others as the
// untouched app does, which redraws only for the progress bar (main.cpp, wait_if_idle).
constexpr std::chrono::microseconds kFrameBudget{16667};
constexpr std::chrono::microseconds kProgressBudget{100000};

// Waits for the worker, drawing frames so the progress shows (timed into
// `times` when given, at the display's rate); then adopts the result.
Status finish_update(Session& session, ScriptHooks& hooks, FrameTimes* times = nullptr)
{
    using Clock = FrameTimes::Clock;
    const Clock::time_point started = Clock::now();
    const auto budget = times != nullptr ? kFrameBudget : kProgressBudget;
    Clock::time_point next = started;
    while (session.worker().state() == ModelWorker::State::running) {
        if (times != nullptr) times->begin_frame();
        hooks.frame();
        if (times != nullptr) times->end_frame();
        next = std::max(next + budget, Clock::now());
        std::this_thread::sleep_until(next);
    }
    if (times != nullptr)
        times->set_update(started, Clock::now(), session.worker().threads_used(), session.worker().nice_used());
    const Status status = session.poll_update();
    hooks.frame();
    return status;
}

Status tap_at(ScriptHooks& hooks, const Result<std::array<double, 2>>& where)
{
    CT_RETURN_IF_ERROR(where.status());
    return hooks.tap((*where)[0], (*where)[1]);
}

Status run(Session& session, const ScriptCommand& c, ScriptHooks& hooks)
{
    const std::string& name = c.name;
    const auto& n = c.numbers;
    if (name == "camera") return session.set_camera(c.words[0]);
    if (name == "screen") return session.set_screen(c.words[0]);
    if (name == "screenshot") return hooks.screenshot(session.screen());
    if (name == "snap") return session.snap(true);
    if (name == "select_sketch") {
        CT_RETURN_IF_ERROR(need_numbers(c, 1));
        return session.select_sketch(static_cast<int64_t>(n[0]));
    }
    if (name == "crop") {
        CT_RETURN_IF_ERROR(need_numbers(c, 8));
        std::array<double, 8> corners{};
        for (size_t i = 0; i < 8; ++i) corners[i] = n[i];
        return session.set_corners(corners);
    }
    if (name == "vectorize") return session.vectorize();
    if (name == "tap_line") {
        CT_RETURN_IF_ERROR(need_numbers(c, 2));
        return session.tap_line(n[0], n[1], c.words[2]);
    }
    if (name == "join") {
        CT_RETURN_IF_ERROR(need_numbers(c, 4));
        return session.join_near(n[0], n[1], n[2], n[3]);
    }
    if (name == "station") {
        CT_RETURN_IF_ERROR(need_numbers(c, 3));
        return session.save_station({0, c.words[0], n[0], n[1], n[2]});
    }
    if (name == "georef") {
        CT_RETURN_IF_ERROR(need_numbers(c, 5));
        CT_ASSIGN_OR_RETURN(const int64_t station, session.station_id(c.words[0]));
        Georef& g = session.georef_draft();
        g.station_id = station;
        g.kind = c.words[1];
        g.azimuth_deg = n[0];
        g.plunge_deg = n[1];
        g.face_distance = n[2];
        g.width = n[3];
        g.height = n[4];
        session.points_draft().clear();
        // Typed, then a pause: the form is saved as the debounce would.
        session.georef_edited(std::chrono::steady_clock::now());
        return session.save_georef_draft();
    }
    if (name == "control_point") {
        CT_RETURN_IF_ERROR(need_numbers(c, 5));
        session.points_draft().push_back({n[0], n[1], n[2], n[3], n[4]});
        session.georef_edited(std::chrono::steady_clock::now());
        return session.save_georef_draft();
    }
    if (name == "apply_georef") return session.apply_georef();
    if (name == "update") {
        CT_RETURN_IF_ERROR(session.start_update());
        return finish_update(session, hooks);
    }
    if (name == "update_timed") {
        FrameTimes times;
        CT_RETURN_IF_ERROR(session.start_update());
        CT_RETURN_IF_ERROR(finish_update(session, hooks, &times));
        return times.write(c.words[0]);
    }
    if (name == "update_cancel") {
        session.worker().cancel_at_first_progress();
        CT_RETURN_IF_ERROR(session.start_update());
        CT_RETURN_IF_ERROR(finish_update(session, hooks));
        if (session.message.find("cancelled") == std::string::npos)
            return Status::error(Errc::internal, "the update was not cancelled: " + session.message);
        return Status::success();
    }
    if (name == "pin_suggested") return session.pin_suggested();
    if (name == "pin_segment" || name == "flip_segment") {
        CT_RETURN_IF_ERROR(need_numbers(c, 2));
        return session.pin_segment(static_cast<int64_t>(n[0]), static_cast<int32_t>(n[1]), name == "flip_segment");
    }
    if (name == "orbit") {
        CT_RETURN_IF_ERROR(need_numbers(c, 3));
        hooks.orbit(n[0], n[1], n[2]);
        return Status::success();
    }
    if (name == "restore_model") {
        CT_RETURN_IF_ERROR(need_numbers(c, 1));
        return session.restore_version(static_cast<int64_t>(n[0]));
    }
    if (name == "export") return session.export_mesh(c.words[0]);
    if (name == "normals") return session.write_normals(c.words[0]);
    if (name == "tap") {
        CT_RETURN_IF_ERROR(need_numbers(c, 2));
        return hooks.tap(n[0], n[1]);
    }
    if (name == "tap_button") {
        std::string label = c.words[0];
        std::replace(label.begin(), label.end(), '_', ' ');
        return tap_at(hooks, hooks.button_position(label));
    }
    if (name == "tap_segment") {
        CT_RETURN_IF_ERROR(need_numbers(c, 2));
        return tap_at(hooks, hooks.segment_position(static_cast<int64_t>(n[0]), static_cast<int32_t>(n[1])));
    }
    if (name == "tap_suggested") {
        if (session.scene().suggestions.empty()) return Status::error(Errc::not_found, "no suggested pin to tap");
        const ct_pin_suggestion& best = session.scene().suggestions.front();
        return tap_at(hooks, hooks.segment_position(best.polyline_id, best.segment));
    }
    return Status::error(Errc::internal, "no handler for '" + name + "'");
}

}  // namespace

Status ScriptHooks::tap(double, double) { return Status::error(Errc::unsupported, "taps need the app's window"); }

Result<std::array<double, 2>> ScriptHooks::button_position(const std::string&)
{
    return Status::error(Errc::unsupported, "buttons need the app's window");
}

Result<std::array<double, 2>> ScriptHooks::segment_position(int64_t, int32_t)
{
    return Status::error(Errc::unsupported, "the 3D view needs the app's window");
}

Status run_script_command(Session& session, const ScriptCommand& command, ScriptHooks& hooks)
{
    const Status status = run(session, command, hooks);
    if (status.ok()) return status;
    return status.with_context("script line " + std::to_string(command.line) + " (" + command.name + ")");
}

}  // namespace contour::tablet
