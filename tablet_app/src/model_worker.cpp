#include "model_worker.hpp"

#include "worker_priority.hpp"

#include <algorithm>
#include <set>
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

const ct_model* ModelWorker::finish()
{
    wait();
    std::lock_guard lock(mutex_);
    const bool succeeded = state_ == State::succeeded;
    if (state_ != State::running) state_ = State::idle;
    return succeeded ? model_.get() : nullptr;
}

const ct_model* ModelWorker::model() const { return state_ == State::running ? nullptr : model_.get(); }

UpdateStats ModelWorker::stats() const
{
    std::lock_guard lock(mutex_);
    return stats_;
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

void ModelWorker::fail(const std::string& what)
{
    std::lock_guard lock(mutex_);
    error_ = what + ": " + ct_last_error();
    state_ = ct_last_error_code() == CT_ECANCELLED ? State::cancelled : State::failed;
}

bool ModelWorker::sync(const ModelInput& input)
{
    const auto give_up = [this](const std::string& what) {
        const std::string reason = what + ": " + ct_last_error();
        const int code = ct_last_error_code();
        // Half brought up to date: the next update starts from nothing. Dropped before the state
        // says failed, after which the UI may look at the model.
        model_.reset();
        applied_sketches_.clear();
        applied_pins_.clear();
        std::lock_guard lock(mutex_);
        error_ = reason;
        state_ = code == CT_ECANCELLED ? State::cancelled : State::failed;
        return false;
    };
    // The thread count is fixed when a model is made: another one makes a new model.
    if (!model_ || model_threads_ != settings_.threads) {
        ct_model_options options = CT_MODEL_OPTIONS_INIT;
        options.threads = settings_.threads;
        ct_model* raw = nullptr;
        if (ct_model_create(&options, &raw) != CT_OK) return give_up("creating the model");
        model_.reset(raw);
        model_threads_ = settings_.threads;
        applied_sketches_.clear();
        applied_pins_.clear();
    }
    std::map<int64_t, const SketchInput*> wanted;
    for (const SketchInput& sketch : input.sketches) wanted[sketch.sketch_id] = &sketch;
    // Sketches whose polylines were replaced or removed: their pins went with them.
    std::set<int64_t> renewed;
    for (auto it = applied_sketches_.begin(); it != applied_sketches_.end();) {
        if (wanted.count(it->first) != 0) {
            ++it;
            continue;
        }
        for (const int64_t line : it->second.line_ids)
            if (const int64_t id = it->first * kLineIdsPerSketch + line; ct_model_remove_polyline(model_.get(), id) != CT_OK)
                return give_up("removing polyline " + std::to_string(id));
        renewed.insert(it->first);
        it = applied_sketches_.erase(it);
    }
    for (const auto& [id, sketch] : wanted) {
        const auto applied = applied_sketches_.find(id);
        if (applied != applied_sketches_.end() && applied->second == *sketch) continue;
        ct_sketch* lines = nullptr;
        if (ct_sketch_create(&lines) != CT_OK) return give_up("creating a sketch");
        std::unique_ptr<ct_sketch, void (*)(ct_sketch*)> owner(lines, ct_sketch_free);
        for (size_t i = 0; i < sketch->line_ids.size(); ++i)
            if (ct_sketch_add_line(lines, sketch->line_ids[i], sketch->line_xy[i].data(), sketch->line_xy[i].size() / 2,
                                   0) != CT_OK)
                return give_up("adding line " + std::to_string(sketch->line_ids[i]));
        // Replaces the sketch's earlier lines, with their pins.
        if (ct_model_add_sketch(model_.get(), lines, sketch->description.c_str(), nullptr) != CT_OK)
            return give_up("georeferencing sketch " + std::to_string(id));
        applied_sketches_[id] = *sketch;
        renewed.insert(id);
    }
    std::map<std::pair<int64_t, int32_t>, std::array<double, 3>> pins;
    for (const PinInput& pin : input.pins) pins[{pin.polyline_id, pin.segment}] = {pin.nx, pin.ny, pin.nz};
    const auto renewed_line = [&renewed](int64_t polyline_id) { return renewed.count(polyline_id / kLineIdsPerSketch) != 0; };
    for (const auto& [key, normal] : applied_pins_)
        if (pins.count(key) == 0 && !renewed_line(key.first) &&
            ct_model_unpin(model_.get(), key.first, key.second) != CT_OK)
            return give_up("unpinning polyline " + std::to_string(key.first));
    for (const auto& [key, normal] : pins) {
        const auto applied = applied_pins_.find(key);
        if (applied != applied_pins_.end() && applied->second == normal && !renewed_line(key.first)) continue;
        if (ct_model_pin(model_.get(), key.first, key.second, normal[0], normal[1], normal[2]) != CT_OK)
            return give_up("pinning polyline " + std::to_string(key.first));
    }
    applied_pins_ = std::move(pins);
    return true;
}

void ModelWorker::run(ModelInput input)
{
    // Below the UI before anything heavy; the core's threads start from this one and inherit it.
    if (settings_.nice != 0) lower_this_thread_priority(settings_.nice);
    nice_used_ = this_thread_nice();
    threads_used_ = settings_.threads > 0 ? settings_.threads
                                          : static_cast<int32_t>(std::max(1u, std::thread::hardware_concurrency()));
    if (!sync(input)) return;
    // A failed or cancelled update keeps the previous result; the inputs stay, for the next one.
    if (ct_model_update(model_.get(), &ModelWorker::progress, this) != CT_OK) return fail("updating the model");
    ct_model_stats raw = CT_MODEL_STATS_INIT;
    if (ct_model_stats_get(model_.get(), &raw) != CT_OK) return fail("reading the update's stats");
    std::lock_guard lock(mutex_);
    stats_ = {raw.update_incremental != 0, raw.cells, raw.cells_solved, raw.constraints_added, raw.constraints_removed};
    state_ = State::succeeded;
}

}  // namespace contour::tablet
