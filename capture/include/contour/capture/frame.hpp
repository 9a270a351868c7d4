// Camera frames as they leave a FrameSource: owned bytes in the camera's own
// format, with the size, stride, sequence number and capture time the driver
// reported. Conversion to the core's bgr8 Image is in frame_conversion.hpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace contour::capture {

enum class FrameFormat : int32_t {
    yuyv = 1,   // packed 4:2:2, Y0 U Y1 V
    nv12 = 2,   // Y plane, then an interleaved U V plane at half resolution
    mjpeg = 3,  // one JPEG per frame; stride is 0
    bgr8 = 4,   // 8-bit B G R (the simulated source's frames)
};

const char* frame_format_name(FrameFormat format) noexcept;   // "yuyv", "nv12", "mjpeg", "bgr8"
bool parse_frame_format(const std::string& text, FrameFormat& format);  // the names above

// What the stream is for: previews may be dropped when the consumer is slow,
// stills never are (frame_queue.hpp).
enum class StreamRole : int32_t { viewfinder = 1, still = 2 };

struct FrameSize {
    int32_t width = 0;
    int32_t height = 0;
    friend bool operator==(const FrameSize&, const FrameSize&) = default;
};

struct Frame {
    FrameFormat format = FrameFormat::bgr8;
    StreamRole role = StreamRole::viewfinder;
    int32_t width = 0;
    int32_t height = 0;
    int32_t stride = 0;                  // bytes per row of the first plane; 0 for mjpeg
    uint64_t sequence = 0;               // the driver's frame counter; gaps mean dropped frames
    std::chrono::nanoseconds timestamp{};  // CLOCK_MONOTONIC when the frame was captured
    std::vector<uint8_t> data;           // exactly the bytes the driver filled (bytesused)
};

}  // namespace contour::capture
