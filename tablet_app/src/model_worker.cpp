#include "model_worker.hpp"

#include "worker_priority.hpp"

#include <algorithm>
#include <thread>

namespace contour::tablet {


ModelWorker::~ModelWorker()
{
    cancel();
    wait();
}

bool ModelWorker::start(ModelInput input)
{
    if (state_ == State::running) return false;
    wait();
    {
        std::lock_guard lock(mutex_);
        stage_ = "preparing";
        error_.clear();
        result_.reset();
    }
    fraction_ = 0.0;
    cancel_requested_ = false;
    state_ = State::running;
    thread_ = std::thread(&ModelWorker::run, this, std::move(input));
    return true;
}

void ModelWorker::wait()
{
    if (thread_.joinable()) thread_.join();
}

std::string ModelWorker::stage() const
{
    std::lock_guard lock(mutex_);
    return stage_;
}

std::string ModelWorker::error() const
{
    std::lock_guard lock(mutex_);
    return error_;
}

ModelHandle ModelWorker::take_result()
{
    wait();
    std::lock_guard lock(mutex_);
    if (state_ != State::running) state_ = State::idle;
    return std::move(result_);
}

int ModelWorker::progress(void* user, const char* stage, double fraction)
{
    auto* self = static_cast<ModelWorker*>(user);
    {
        std::lock_guard lock(self->mutex_);
        self->stage_ = stage;
    }
    self->fraction_ = fraction;
    if (self->cancel_at_first_.exchange(false)) self->cancel_requested_ = true;
    return self->cancel_requested_ ? 0 : 1;
}

void ModelWorker::run(ModelInput input)
{
    const auto fail = [this](const std::string& what) {
        std::lock_guard lock(mutex_);
        error_ = what + ": " + ct_last_error();
        state_ = ct_last_error_code() == CT_ECANCELLED ? State::cancelled : State::failed;
    };
    // Below the UI before anything heavy; the core's threads start from this one and inherit it.
    if (settings_.nice != 0) lower_this_thread_priority(settings_.nice);
    nice_used_ = this_thread_nice();
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.threads = settings_.threads;
    threads_used_ = options.threads > 0 ? options.threads
                                        : static_cast<int32_t>(std::max(1u, std::thread::hardware_concurrency()));
    ct_model* raw = nullptr;
    if (ct_model_create(&options, &raw) != CT_OK) return fail("creating the model");
    ModelHandle model(raw);
    for (const SketchInput& sketch : input.sketches) {
        ct_sketch* lines = nullptr;
        if (ct_sketch_create(&lines) != CT_OK) return fail("creating a sketch");
        std::unique_ptr<ct_sketch, void (*)(ct_sketch*)> owner(lines, ct_sketch_free);
        for (size_t i = 0; i < sketch.line_ids.size(); ++i)
            if (ct_sketch_add_line(lines, sketch.line_ids[i], sketch.line_xy[i].data(), sketch.line_xy[i].size() / 2,
                                   0) != CT_OK)
                return fail("adding line " + std::to_string(sketch.line_ids[i]));
        if (ct_model_add_sketch(model.get(), lines, sketch.description.c_str(), nullptr) != CT_OK)
            return fail("georeferencing a sketch");
    }
    for (const PinInput& pin : input.pins)
        if (ct_model_pin(model.get(), pin.polyline_id, pin.segment, pin.nx, pin.ny, pin.nz) != CT_OK)
            return fail("pinning polyline " + std::to_string(pin.polyline_id));
    if (ct_model_update(model.get(), &ModelWorker::progress, this) != CT_OK) return fail("updating the model");
    std::lock_guard lock(mutex_);
    result_ = std::move(model);
    state_ = State::succeeded;
}

}  // namespace contour::tablet
