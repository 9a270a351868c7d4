// Runs ct_model_update off the UI thread. The worker builds its own ct_model
// from a snapshot of the project (one handle per thread, as the C ABI asks),
// reports progress through atomics the UI reads every frame, and hands the
// finished model over once its thread has ended.
#pragma once

#include "contour.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace contour::tablet {

struct SketchInput {
    std::string description;  // SKETCH.json text (docs/GEOREF.md)
    std::vector<int64_t> line_ids;
    std::vector<std::vector<double>> line_xy;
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
    // The updated model once state() is succeeded (else null); the worker is idle again afterwards.
    ModelHandle take_result();
    // Blocks until the running update ends.
    void wait();

private:
    void run(ModelInput input);
    static int progress(void* user, const char* stage, double fraction);

    std::thread thread_;
    std::atomic<State> state_{State::idle};
    std::atomic<double> fraction_{0.0};
    std::atomic<bool> cancel_requested_{false};
    std::atomic<bool> cancel_at_first_{false};
    std::atomic<int32_t> threads_used_{0};
    std::atomic<int> nice_used_{0};
    UpdateSettings settings_;  // read by run() on the worker; only changed while no update runs
    mutable std::mutex mutex_;  // guards stage_, error_, result_
    std::string stage_;
    std::string error_;
    ModelHandle result_;
};

}  // namespace contour::tablet
