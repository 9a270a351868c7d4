// The Capture screen's camera: any capture/ FrameSource ("/dev/videoN",
// "libcamera:ID", "sim:DIR"), opened in its best format and largest size and
// run on capture/'s CaptureThread, which feeds a FrameQueue. The UI thread only
// takes the newest queued frame (never waiting on the device), keeps it as RGBA
// for the preview, and encodes it as PNG when snapped.
#pragma once

#include "contour/capture/capture_thread.hpp"
#include "contour/capture/frame_queue.hpp"
#include "contour/status.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace contour::tablet {

class CameraFeed {
public:
    static Result<CameraFeed> open(const std::string& spec);
    CameraFeed(CameraFeed&&) = default;
    // Not assignable: a moved-in queue would go while the old thread still fed it.
    CameraFeed& operator=(CameraFeed&&) = delete;
    ~CameraFeed() = default;  // the capture thread stops before its queue goes

    const std::string& name() const { return name_; }
    // Shows the newest queued frame, waiting up to `timeout` for one (the UI
    // passes 0); true when the preview changed. A failed camera is its error.
    Result<bool> poll(std::chrono::milliseconds timeout);
    // Asks the capture thread for a still (never dropped by the queue) and
    // shows it; Errc::device when none arrived within `timeout`.
    Status take_still(std::chrono::milliseconds timeout);
    bool has_frame() const { return width_ > 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<uint8_t>& rgba() const { return rgba_; }
    // Frames shown so far, and previews the queue dropped because the UI took newer ones.
    uint64_t sequence() const { return sequence_; }
    uint64_t dropped_previews() const { return queue_->dropped_previews(); }
    // The frame on the preview as a PNG file's bytes, exactly the camera's pixels.
    Result<std::vector<uint8_t>> latest_png() const;

private:
    CameraFeed(std::string name, std::unique_ptr<capture::FrameQueue> queue)
        : name_(std::move(name)), queue_(std::move(queue))
    {
    }
    Status show(const capture::Frame& frame);
    // The capture thread's error once it has ended (the device failed).
    Status ended();

    std::string name_;
    std::unique_ptr<capture::FrameQueue> queue_;
    std::unique_ptr<capture::CaptureThread> thread_;  // declared after the queue: destroyed first
    int width_ = 0, height_ = 0;
    std::vector<uint8_t> rgb_, rgba_;
    uint64_t sequence_ = 0;
};

}  // namespace contour::tablet
