// A bounded queue between the capture thread and the consumer (the app's
// main loop). When it is full a new preview frame pushes out the oldest
// preview, so the consumer always sees recent frames; a still is never
// dropped: it takes a preview's place, or waits for room and fails after a
// timeout. Safe for any number of producer and consumer threads.
#pragma once

#include "contour/capture/frame.hpp"
#include "contour/status.hpp"

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace contour::capture {

class FrameQueue {
public:
    explicit FrameQueue(size_t capacity);  // at least 1

    // Never blocks. False only when the queue is closed.
    bool push_preview(Frame frame);
    // Errc::out_of_memory when no room appeared within `timeout` (only stills
    // queued and nobody taking them), Errc::cancelled when the queue was closed.
    Status push_still(Frame frame, std::chrono::milliseconds timeout);

    // The oldest frame; nullopt after `timeout`, or at once when closed and empty.
    std::optional<Frame> pop(std::chrono::milliseconds timeout);

    // Wakes every waiter; later pushes fail, pops drain what is left.
    void close();

    bool closed() const;
    size_t size() const;
    size_t capacity() const { return capacity_; }
    uint64_t dropped_previews() const;

private:
    bool evict_oldest_preview();  // with the lock held

    const size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Frame> frames_;
    uint64_t dropped_ = 0;
    bool closed_ = false;
};

}  // namespace contour::capture
