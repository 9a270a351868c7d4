// Runs ct_model_update off the UI thread on one ct_model kept for the
// project's life: each update brings the model's sketches and pins up to a
// snapshot of the project (only what changed is replaced), so that the C ABI
// re-solves only where the constraints changed. Only the worker's thread
// touches the model while an update runs (one thread at a time, as the C ABI
// asks); the UI reads it once the thread has ended. Progress goes through
// atomics the UI reads every frame.
#pragma once

#include "contour.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace contour::tablet {

// Model polyline ids: sketch_id * kLineIdsPerSketch + line id within the sketch.
inline constexpr int64_t kLineIdsPerSketch = 10000;

struct SketchInput {
    int64_t sketch_id = 0;
    std::string description;  // SKETCH.json text (docs/GEOREF.md)
    std::vector<int64_t> line_ids;
    std::vector<std::vector<double>> line_xy;
    friend bool operator==(const SketchInput&, const SketchInput&) = default;
};

struct PinInput {
    int64_t polyline_id = 0;
    int32_t segment = 0;
    double nx = 0, ny = 0, nz = 0;
};

struct ModelInput {
    std::vector<SketchInput> sketches;
    std::vector<PinInput> pins;
};

// How the last update solved the implicit function (ct_model_stats).
struct UpdateStats {
    bool incremental = false;  // the kept solution was updated in place
    int32_t cells = 0;         // local systems of the partition of unity (0: one dense system)
    int32_t cells_solved = 0;  // of those, solved again by this update
    int32_t constraints_added = 0, constraints_removed = 0;
};

struct ModelDeleter {
    void operator()(ct_model* model) const { ct_model_free(model); }
};
using ModelHandle = std::unique_ptr<ct_model, ModelDeleter>;

// How an update shares the machine with the UI. Every hardware thread by default: leaving
// one core to the UI on a 2-core machine made the update up to twice as long and the frames
// no faster (docs/TABLET_APP.md); the lower priority is what keeps the UI's core free.
struct UpdateSettings {
    int32_t threads = 0;  // ct_model_options.threads; 0: every hardware thread
    int nice = 10;        // added to the worker's nice value (and its threads'); 0: the UI's priority
};

class ModelWorker {
public:
    enum class State { idle, running, succeeded, failed, cancelled };

    ModelWorker() = default;
    ModelWorker(const ModelWorker&) = delete;
    ModelWorker& operator=(const ModelWorker&) = delete;
    ~ModelWorker();  // cancels and joins

    // Applies to the next start().
    void set_settings(const UpdateSettings& settings) { settings_ = settings; }
    const UpdateSettings& settings() const { return settings_; }
    // The last update's thread count (hardware threads for 0) and the nice value it ran at (once it has started).
    int32_t threads_used() const { return threads_used_.load(); }
    int nice_used() const { return nice_used_.load(); }

    // false if an update is already running.
    bool start(ModelInput input);
    void cancel() { cancel_requested_ = true; }
    // Cancels at the first progress report (scripted tests of the cancel path).
    void cancel_at_first_progress() { cancel_at_first_ = true; }

    State state() const { return state_.load(); }
    double fraction() const { return fraction_.load(); }
    std::string stage() const;
    // The failure's message once state() is failed.
    std::string error() const;
    // Ends a finished update: the worker is idle again. The kept model if the update succeeded, else null.
    const ct_model* finish();
    // The kept model while no update runs (null before the first, or after one that could not
    // bring it up to date); valid until the next start().
    const ct_model* model() const;
    // The last successful update's stats.
    UpdateStats stats() const;
    // Blocks until the running update ends.
    void wait();

private:
    void run(ModelInput input);
    // Brings the kept model's sketches and pins to `input`; a failure leaves no model (the next start builds anew).
    bool sync(const ModelInput& input);
    void fail(const std::string& what);
    static int progress(void* user, const char* stage, double fraction);

    std::thread thread_;
    std::atomic<State> state_{State::idle};
    std::atomic<double> fraction_{0.0};
    std::atomic<bool> cancel_requested_{false};
    std::atomic<bool> cancel_at_first_{false};
    std::atomic<int32_t> threads_used_{0};
    std::atomic<int> nice_used_{0};
    UpdateSettings settings_;  // read by run() on the worker; only changed while no update runs
    mutable std::mutex mutex_;  // guards stage_, error_, stats_
    std::string stage_;
    std::string error_;
    UpdateStats stats_;
    // Touched only by the worker's thread while an update runs, else only by the UI's.
    ModelHandle model_;
    int32_t model_threads_ = 0;                         // the ct_model_options.threads it was made with
    std::map<int64_t, SketchInput> applied_sketches_;   // by sketch id, as last given to the model
    std::map<std::pair<int64_t, int32_t>, std::array<double, 3>> applied_pins_;  // (polyline, segment)
};

}  // namespace contour::tablet
