// The one interface in front of every camera: V4L2 devices, libcamera cameras
// and the simulated source. A source is used from one thread at a time:
//   open -> list_formats -> configure -> start -> next_frame ... -> stop.
// Every step returns a Status; nothing throws. Destroying a source stops it
// and releases its buffers and file descriptors.
#pragma once

#include "contour/capture/frame.hpp"
#include "contour/status.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace contour::capture {

struct FormatDescription {
    FrameFormat format = FrameFormat::bgr8;
    uint32_t fourcc = 0;             // V4L2 / DRM four-character code ('YUYV', 'NV12', 'MJPG', ...)
    std::string description;         // the driver's name for it
    std::vector<FrameSize> sizes;    // the discrete sizes offered, largest last
};

struct CaptureConfig {
    FrameFormat format = FrameFormat::yuyv;
    FrameSize size{1280, 720};
    StreamRole role = StreamRole::viewfinder;
    int32_t buffer_count = 4;  // driver buffers to request; the driver may grant more or fewer
};

class FrameSource {
public:
    virtual ~FrameSource() = default;

    // "/dev/video0", "libcamera:<id>" or "sim:<dir>", for messages.
    virtual const std::string& name() const = 0;

    virtual Status open() = 0;
    virtual Result<std::vector<FormatDescription>> list_formats() = 0;
    // Asks for a format and size; returns what the device granted (the nearest
    // size it offers). An unsupported format is Errc::unsupported.
    virtual Result<CaptureConfig> configure(const CaptureConfig& wanted) = 0;
    virtual Status start() = 0;
    // The next frame, or std::nullopt when none arrived within `timeout` (not an
    // error: the caller decides whether to wait again). A device that failed or
    // vanished is Errc::device.
    virtual Result<std::optional<Frame>> next_frame(std::chrono::milliseconds timeout) = 0;
    virtual Status stop() = 0;
};

// "/dev/videoN" (or any path) -> V4L2, "libcamera:ID" -> libcamera (when built
// with it), "sim:DIR" -> the images in DIR. The source is not yet opened.
Result<std::unique_ptr<FrameSource>> make_frame_source(const std::string& spec);

}  // namespace contour::capture
