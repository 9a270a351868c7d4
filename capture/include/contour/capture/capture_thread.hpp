// Runs a started FrameSource on its own thread and feeds a FrameQueue, so a
// slow consumer (the UI, a vectorization) never stalls the camera. The
// consumer asks for a still; the next frame then travels as one. A paused
// thread stops the source (its stream off, its buffers released) and takes
// no frames until it is resumed, or until a still is asked for.
#pragma once

#include "contour/capture/frame_queue.hpp"
#include "contour/capture/frame_source.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace contour::capture {

struct CaptureThreadOptions {
    std::chrono::milliseconds frame_wait{100};     // one next_frame call; bounds how long stop() waits
    std::chrono::milliseconds still_timeout{2000}; // how long a still may wait for room in the queue
};

class CaptureThread {
public:
    // `source` must be started. The queue must outlive the thread.
    CaptureThread(std::unique_ptr<FrameSource> source, FrameQueue& queue, CaptureThreadOptions options = {});
    ~CaptureThread();  // stops
    CaptureThread(const CaptureThread&) = delete;
    CaptureThread& operator=(const CaptureThread&) = delete;

    // A still asked for while paused starts the source for that one frame.
    void request_still();
    bool running() const { return running_.load(); }

    // Paused: the thread stops the source at its next turn and waits; resumed, it starts it
    // again (a source that fails to restart ends the thread, as a failed frame does).
    void set_paused(bool paused);
    bool paused() const { return paused_.load(); }
    // The source is started: false once a paused thread has stopped it.
    bool streaming() const { return streaming_.load(); }

    // Ends the thread (when the source failed, it has ended already and closed
    // the queue) and returns what ended it: the source's error, or ok.
    Status stop();
    // A still that could not be queued (its error), then ok again.
    Status take_still_error();

private:
    void run();

    std::unique_ptr<FrameSource> source_;
    FrameQueue& queue_;
    CaptureThreadOptions options_;
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> running_{true};
    std::atomic<int> stills_wanted_{0};
    std::atomic<bool> paused_{false};
    std::atomic<bool> streaming_{true};  // the source comes started
    std::mutex wake_mutex_;  // with wake_: a paused thread sleeps until resumed, a still or stop
    std::condition_variable wake_;
    std::mutex status_mutex_;
    Status status_;
    Status still_error_;
    std::thread thread_;
};

}  // namespace contour::capture
