// The Capture screen's camera: any capture/ FrameSource ("/dev/videoN",
// "libcamera:ID", "sim:DIR"), opened in its best format and largest size and
// run on capture/'s CaptureThread, which feeds a FrameQueue that a
// PreviewConverter thread turns into RGBA; off the Capture screen the capture
// thread is paused. The UI thread only takes the newest
// converted frame (never waiting on the device or converting), shows it, and
// encodes it as PNG when snapped.
#pragma once

#include "preview_converter.hpp"

#include "contour/capture/capture_thread.hpp"
#include "contour/capture/frame_queue.hpp"
#include "contour/status.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace contour::tablet {

class CameraFeed {
public:
    // `on_frame`, if set, is called on the converter's thread whenever a frame is ready (to wake the UI).
    static Result<CameraFeed> open(const std::string& spec, std::function<void()> on_frame = {});
    CameraFeed(CameraFeed&&) = default;
    // Not assignable: a moved-in queue would go while the old thread still fed it.
    CameraFeed& operator=(CameraFeed&&) = delete;
    ~CameraFeed() = default;  // the capture thread stops before its queue goes

    const std::string& name() const { return name_; }
    // Shows the newest converted frame, waiting up to `timeout` for one (the UI
    // passes 0); true when the preview changed. A failed camera is its error.
    Result<bool> poll(std::chrono::milliseconds timeout);
    // Asks the capture thread for a still (never dropped by the queue) and
    // shows it; Errc::device when none arrived within `timeout`.
    Status take_still(std::chrono::milliseconds timeout);
    bool has_frame() const { return shown_.width > 0; }
    // False while the preview is off screen: the capture thread pauses (the device stops
    // streaming) and previews still queued are dropped unconverted; a still still comes.
    void set_previews_wanted(bool wanted)
    {
        converter_->set_previews_wanted(wanted);
        thread_->set_paused(!wanted);
    }
    // The device streams: false once a paused capture thread has stopped it.
    bool streaming() const { return thread_->streaming(); }
    int width() const { return shown_.width; }
    int height() const { return shown_.height; }
    const std::vector<uint8_t>& rgba() const { return shown_.rgba; }
    // Frames shown so far, and previews dropped unshown (by the queue, or converted and
    // replaced by a newer one before the UI took it).
    uint64_t sequence() const { return sequence_; }
    uint64_t dropped_previews() const { return queue_->dropped_previews() + converter_->superseded(); }
    // The frame on the preview as a PNG file's bytes, exactly the camera's pixels.
    Result<std::vector<uint8_t>> latest_png() const;

private:
    CameraFeed(std::string name, std::unique_ptr<capture::FrameQueue> queue)
        : name_(std::move(name)), queue_(std::move(queue))
    {
    }
    void show(ConvertedFrame frame);
    // The capture thread's error once it has ended (the device failed).
    Status ended();

    std::string name_;
    std::unique_ptr<capture::FrameQueue> queue_;
    std::unique_ptr<PreviewConverter> converter_;     // after the queue: destroyed before it
    std::unique_ptr<capture::CaptureThread> thread_;  // last: stops first, then nothing feeds the queue
    ConvertedFrame shown_;
    uint64_t sequence_ = 0;
};

}  // namespace contour::tablet
