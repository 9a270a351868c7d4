// The Capture screen's camera: any capture/ FrameSource ("/dev/videoN",
// "libcamera:ID", "sim:DIR"), opened in its best format and largest size, its
// latest frame kept as RGBA for the preview and encoded as PNG when snapped.
#pragma once

#include "contour/capture/frame_source.hpp"
#include "contour/status.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace contour::tablet {

struct Photo;

class CameraFeed {
public:
    static Result<CameraFeed> open(const std::string& spec);
    CameraFeed(CameraFeed&&) = default;
    CameraFeed& operator=(CameraFeed&&) = default;
    ~CameraFeed();

    const std::string& name() const { return source_->name(); }
    // Takes a frame if one arrives within `timeout`; true when the preview changed.
    Result<bool> poll(std::chrono::milliseconds timeout);
    bool has_frame() const { return width_ > 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<uint8_t>& rgba() const { return rgba_; }
    uint64_t sequence() const { return sequence_; }
    // The latest frame as a PNG file's bytes, exactly the camera's pixels.
    Result<std::vector<uint8_t>> latest_png() const;

private:
    explicit CameraFeed(std::unique_ptr<capture::FrameSource> source) : source_(std::move(source)) {}
    std::unique_ptr<capture::FrameSource> source_;
    int width_ = 0, height_ = 0;
    std::vector<uint8_t> rgb_, rgba_;
    uint64_t sequence_ = 0;
};

}  // namespace contour::tablet
