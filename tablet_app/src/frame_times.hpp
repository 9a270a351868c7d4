// The UI's frame times while a model update runs on the worker (issue 10,
// item 4: the UI keeps an interactive frame rate). The scripted mode records
// each frame it draws while it waits for an update and writes them as JSON.
#pragma once

#include "contour/status.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace contour::tablet {

class FrameTimes {
public:
    using Clock = std::chrono::steady_clock;

    // Around drawing and swapping one frame, on the UI thread.
    void begin_frame();
    void end_frame();
    // The update ran from `start` to `end` (the worker's wall time) on `threads` threads at nice `nice`.
    void set_update(Clock::time_point start, Clock::time_point end, int threads, int nice);

    size_t frames() const { return frame_ms_.size(); }
    // {"frames", "update_seconds", "update_threads", "worker_nice", and "frame_ms", "ui_cpu_ms", "interval_ms" as {median, p95, max, each: [...]}}
    std::string json() const;
    Status write(const std::string& path) const;

private:
    std::vector<double> frame_ms_;  // drawing one frame, wall time
    std::vector<double> cpu_ms_;    // of that, the UI thread's own CPU time (the rest: waiting for a core or the GPU)
    std::vector<double> interval_ms_;  // from one frame's start to the next's
    Clock::time_point start_{};
    double start_cpu_ms_ = 0;
    double update_seconds_ = 0;
    int update_threads_ = 0;
    int worker_nice_ = 0;
};

}  // namespace contour::tablet
