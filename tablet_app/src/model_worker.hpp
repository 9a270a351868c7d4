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

class ModelWorker {
public:
    enum class State { idle, running, succeeded, failed, cancelled };

    ModelWorker() = default;
    ModelWorker(const ModelWorker&) = delete;
    ModelWorker& operator=(const ModelWorker&) = delete;
    ~ModelWorker();  // cancels and joins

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
    mutable std::mutex mutex_;  // guards stage_, error_, result_
    std::string stage_;
    std::string error_;
    ModelHandle result_;
};

}  // namespace contour::tablet
