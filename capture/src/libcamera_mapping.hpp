// Between our capture types and libcamera's: roles, pixel formats, offered
// formats, the granted configuration and a finished buffer's planes. Pure
// functions, so the tests check them without a camera.
#pragma once

#include "contour/capture/frame_source.hpp"

#include <libcamera/camera.h>
#include <libcamera/pixel_format.h>
#include <libcamera/stream.h>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace contour::capture {

libcamera::StreamRole libcamera_role(StreamRole role) noexcept;

// libcamera's RGB888 is DRM's: B, G, R in memory, our bgr8.
std::optional<FrameFormat> frame_format_of(const libcamera::PixelFormat& format) noexcept;
libcamera::PixelFormat libcamera_format_of(FrameFormat format) noexcept;

// The formats we convert, each with its sizes (discrete, or a range's ends), smallest first.
std::vector<FormatDescription> describe_formats(const libcamera::StreamFormats& formats);

// Our request into a generated StreamConfiguration.
void apply_config(const CaptureConfig& wanted, libcamera::StreamConfiguration& stream);

// What validate() left: Invalid, or a pixel format other than the one asked
// for, is Errc::unsupported; an adjusted size is granted.
Result<CaptureConfig> granted_config(const CaptureConfig& wanted, libcamera::CameraConfiguration::Status status,
                                     const libcamera::StreamConfiguration& stream);

// A finished buffer's planes (mapped, bytesused long) into one owned frame,
// planes back to back as V4L2 lays them out.
Result<Frame> assemble_frame(const CaptureConfig& config, int32_t stride,
                             const std::vector<std::span<const uint8_t>>& planes, uint64_t sequence,
                             uint64_t timestamp_ns);

}  // namespace contour::capture
