// Camera formats to the core's 8-bit BGR image (what vectorization reads).
// YUYV and NV12 use BT.601 limited range (Y 16..235, U/V 16..240), which UVC
// webcams and most CSI sensors deliver; MJPEG goes through the core's decoder.
#pragma once

#include "contour/capture/frame.hpp"
#include "contour/image.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <span>

namespace contour::capture {

// Bytes a raw frame needs: stride * rows of every plane (0 for mjpeg, whose
// size varies). A driver buffer shorter than this is a short frame.
int64_t required_frame_bytes(FrameFormat format, int32_t height, int32_t stride) noexcept;

// Minimum stride for a format and width (bytes per row of the first plane).
int32_t minimum_stride(FrameFormat format, int32_t width) noexcept;

// Any frame to bgr8; a short or malformed frame is Errc::parse.
Result<Image> frame_to_bgr(const Frame& frame);

// One BT.601 limited-range pixel, for the converters and their tests.
struct Bgr {
    uint8_t b = 0, g = 0, r = 0;
};
Bgr yuv_to_bgr(uint8_t y, uint8_t u, uint8_t v) noexcept;

}  // namespace contour::capture
