// Converts the camera's frames for the preview off the UI thread: a thread
// takes each frame from the capture queue, converts it to RGBA (for the
// texture; a snapped PNG drops the alpha once) and keeps only the newest, so the UI thread
// only swaps in a ready frame. For a large MJPEG stream that is a JPEG decode
// per frame the UI no longer pays for.
#pragma once

#include "contour/capture/frame_queue.hpp"
#include "contour/status.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace contour::tablet {

struct ConvertedFrame {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top down, no padding
};

class PreviewConverter {
public:
    // Takes frames from `queue` (which must outlive it) until the queue is closed and
    // drained, or until destruction. `on_frame`, if set, is called on the converter's
    // thread after each converted frame (to wake a waiting UI loop); it must not block.
    PreviewConverter(capture::FrameQueue& queue, std::function<void()> on_frame);
    ~PreviewConverter();  // closes the queue and joins
    PreviewConverter(const PreviewConverter&) = delete;
    PreviewConverter& operator=(const PreviewConverter&) = delete;

    // The newest converted preview not taken yet, waiting up to `timeout` for one.
    std::optional<ConvertedFrame> take_preview(std::chrono::milliseconds timeout);
    // Forgets a still converted earlier (one asked for and then given up on).
    void discard_still();
    // The next converted still, waiting up to `timeout`; a still that failed to convert is its error.
    std::optional<Result<ConvertedFrame>> take_still(std::chrono::milliseconds timeout);
    // The error of a preview that failed to convert since the last call, else ok.
    Status take_preview_error();
    // The queue was closed and everything in it converted (the camera ended).
    bool ended() const;
    // Previews converted but replaced by a newer one before anybody took them, or skipped unconverted.
    uint64_t superseded() const;
    // While no preview shows (another screen), previews are dropped unconverted: a JPEG decode per
    // frame would take a core from the model update for nothing. Stills are always converted.
    void set_previews_wanted(bool wanted) { previews_wanted_ = wanted; }

private:
    void run();

    capture::FrameQueue& queue_;
    std::function<void()> on_frame_;
    mutable std::mutex mutex_;  // guards everything below but thread_
    std::condition_variable changed_;
    std::optional<ConvertedFrame> preview_;
    std::optional<Result<ConvertedFrame>> still_;
    Status preview_error_;
    bool ended_ = false;
    uint64_t superseded_ = 0;
    std::atomic<bool> previews_wanted_{true};
    std::thread thread_;  // last: starts once the members it uses exist
};

}  // namespace contour::tablet
