#include "contour/capture/capture_thread.hpp"

namespace contour::capture {

CaptureThread::CaptureThread(std::unique_ptr<FrameSource> source, FrameQueue& queue, CaptureThreadOptions options)
    : source_(std::move(source)), queue_(queue), options_(options), thread_([this] { run(); })
{
}

CaptureThread::~CaptureThread() { (void)stop(); }

void CaptureThread::request_still() { stills_wanted_.fetch_add(1); }

void CaptureThread::run()
{
    Status ended;
    while (!stop_requested_.load()) {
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
    const Status stopped = source_->stop();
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
    stop_requested_.store(true);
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
