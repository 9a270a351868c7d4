#include "contour/capture/frame_queue.hpp"

#include <algorithm>
#include <string>

namespace contour::capture {

FrameQueue::FrameQueue(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {}

bool FrameQueue::evict_oldest_preview()
{
    const auto preview = std::find_if(frames_.begin(), frames_.end(),
                                      [](const Frame& f) { return f.role == StreamRole::viewfinder; });
    if (preview == frames_.end()) return false;
    frames_.erase(preview);
    ++dropped_;
    return true;
}

bool FrameQueue::push_preview(Frame frame)
{
    {
        std::lock_guard lock(mutex_);
        if (closed_) return false;
        frame.role = StreamRole::viewfinder;
        if (frames_.size() >= capacity_ && !evict_oldest_preview()) {
            ++dropped_;  // only stills queued: this preview is the one to go
            return true;
        }
        frames_.push_back(std::move(frame));
    }
    changed_.notify_all();
    return true;
}

Status FrameQueue::push_still(Frame frame, std::chrono::milliseconds timeout)
{
    {
        std::unique_lock lock(mutex_);
        const bool room = changed_.wait_for(lock, timeout, [&] {
            return closed_ || frames_.size() < capacity_ || evict_oldest_preview();
        });
        if (closed_) return Status::error(Errc::cancelled, "the frame queue was closed before the still was queued");
        if (!room)
            return Status::error(Errc::out_of_memory, "no room for a still within " + std::to_string(timeout.count()) +
                                                          " ms: " + std::to_string(capacity_) +
                                                          " stills wait for the consumer");
        frame.role = StreamRole::still;
        frames_.push_back(std::move(frame));
    }
    changed_.notify_all();
    return Status::success();
}

std::optional<Frame> FrameQueue::pop(std::chrono::milliseconds timeout)
{
    std::optional<Frame> frame;
    {
        std::unique_lock lock(mutex_);
        if (!changed_.wait_for(lock, timeout, [&] { return closed_ || !frames_.empty(); })) return frame;
        if (frames_.empty()) return frame;
        frame = std::move(frames_.front());
        frames_.pop_front();
    }
    changed_.notify_all();  // a still may be waiting for this room
    return frame;
}

void FrameQueue::close()
{
    {
        std::lock_guard lock(mutex_);
        closed_ = true;
    }
    changed_.notify_all();
}

bool FrameQueue::closed() const
{
    std::lock_guard lock(mutex_);
    return closed_;
}

size_t FrameQueue::size() const
{
    std::lock_guard lock(mutex_);
    return frames_.size();
}

uint64_t FrameQueue::dropped_previews() const
{
    std::lock_guard lock(mutex_);
    return dropped_;
}

}  // namespace contour::capture
