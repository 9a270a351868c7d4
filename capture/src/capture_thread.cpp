#include "contour/capture/capture_thread.hpp"

namespace contour::capture {

CaptureThread::CaptureThread(std::unique_ptr<FrameSource> source, FrameQueue& queue, CaptureThreadOptions options)
    : source_(std::move(source)), queue_(queue), options_(options), thread_([this] { run(); })
{
}

CaptureThread::~CaptureThread() { (void)stop(); }

void CaptureThread::request_still()
{
    {
        std::lock_guard lock(wake_mutex_);
        stills_wanted_.fetch_add(1);
    }
    wake_.notify_all();
}

void CaptureThread::set_paused(bool paused)
{
    {
        std::lock_guard lock(wake_mutex_);
        paused_.store(paused);
    }
    wake_.notify_all();
}

void CaptureThread::run()
{
    Status ended;
    while (!stop_requested_.load()) {
        if (paused_.load() && stills_wanted_.load() == 0) {
            // Nobody looks: the device stops streaming instead of filling buffers for nothing.
            if (streaming_.load()) {
                ended = source_->stop();
                streaming_.store(false);  // after the stop: who sees false sees the source stopped
                if (!ended.ok()) break;
            }
            std::unique_lock lock(wake_mutex_);
            wake_.wait(lock, [this] { return stop_requested_.load() || !paused_.load() || stills_wanted_.load() > 0; });
            continue;
        }
        if (!streaming_.load()) {
            ended = source_->start();
            if (!ended.ok()) break;
            streaming_.store(true);
        }
        Result<std::optional<Frame>> frame = source_->next_frame(options_.frame_wait);
        if (!frame.ok()) {
            ended = frame.status();
            break;
        }
        if (!frame->has_value()) continue;
        int wanted = stills_wanted_.load();
        if (wanted > 0 && stills_wanted_.compare_exchange_strong(wanted, wanted - 1)) {
            const Status queued = queue_.push_still(std::move(**frame), options_.still_timeout);
            if (!queued.ok()) {
                std::lock_guard lock(status_mutex_);
                still_error_ = queued;
            }
            continue;
        }
        queue_.push_preview(std::move(**frame));
    }
    const Status stopped = streaming_.exchange(false) ? source_->stop() : Status();
    if (ended.ok()) ended = stopped;
    {
        std::lock_guard lock(status_mutex_);
        status_ = ended;
    }
    running_.store(false);
    // The consumer blocked in pop() learns at once that no more frames come.
    if (!ended.ok()) queue_.close();
}

Status CaptureThread::stop()
{
    {
        std::lock_guard lock(wake_mutex_);
        stop_requested_.store(true);
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    std::lock_guard lock(status_mutex_);
    return status_;
}

Status CaptureThread::take_still_error()
{
    std::lock_guard lock(status_mutex_);
    Status error = still_error_;
    still_error_ = Status();
    return error;
}

}  // namespace contour::capture
