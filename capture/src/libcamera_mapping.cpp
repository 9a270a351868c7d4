#include "libcamera_mapping.hpp"

#include "contour/capture/frame_conversion.hpp"

#include <libcamera/formats.h>

#include <algorithm>
#include <string>

namespace contour::capture {

libcamera::StreamRole libcamera_role(StreamRole role) noexcept
{
    return role == StreamRole::still ? libcamera::StreamRole::StillCapture : libcamera::StreamRole::Viewfinder;
}

std::optional<FrameFormat> frame_format_of(const libcamera::PixelFormat& format) noexcept
{
    if (format == libcamera::formats::YUYV) return FrameFormat::yuyv;
    if (format == libcamera::formats::NV12) return FrameFormat::nv12;
    if (format == libcamera::formats::MJPEG) return FrameFormat::mjpeg;
    if (format == libcamera::formats::RGB888) return FrameFormat::bgr8;
    return std::nullopt;
}

libcamera::PixelFormat libcamera_format_of(FrameFormat format) noexcept
{
    switch (format) {
    case FrameFormat::yuyv: return libcamera::formats::YUYV;
    case FrameFormat::nv12: return libcamera::formats::NV12;
    case FrameFormat::mjpeg: return libcamera::formats::MJPEG;
    case FrameFormat::bgr8: return libcamera::formats::RGB888;
    }
    return {};
}

std::vector<FormatDescription> describe_formats(const libcamera::StreamFormats& formats)
{
    std::vector<FormatDescription> described;
    for (const libcamera::PixelFormat& pixel_format : formats.pixelformats()) {
        const std::optional<FrameFormat> format = frame_format_of(pixel_format);
        if (!format) continue;
        FormatDescription d;
        d.format = *format;
        d.fourcc = pixel_format.fourcc();
        d.description = pixel_format.toString();
        for (const libcamera::Size& s : formats.sizes(pixel_format))
            d.sizes.push_back({static_cast<int32_t>(s.width), static_cast<int32_t>(s.height)});
        if (d.sizes.empty()) {  // a continuous range: its ends stand for it
            const libcamera::SizeRange range = formats.range(pixel_format);
            d.sizes.push_back({static_cast<int32_t>(range.min.width), static_cast<int32_t>(range.min.height)});
            d.sizes.push_back({static_cast<int32_t>(range.max.width), static_cast<int32_t>(range.max.height)});
        }
        std::sort(d.sizes.begin(), d.sizes.end(), [](const FrameSize& a, const FrameSize& b) {
            return int64_t{a.width} * a.height < int64_t{b.width} * b.height;
        });
        described.push_back(std::move(d));
    }
    return described;
}

void apply_config(const CaptureConfig& wanted, libcamera::StreamConfiguration& stream)
{
    stream.pixelFormat = libcamera_format_of(wanted.format);
    stream.size = libcamera::Size(static_cast<unsigned int>(wanted.size.width),
                                  static_cast<unsigned int>(wanted.size.height));
    stream.bufferCount = static_cast<unsigned int>(wanted.buffer_count);
}

Result<CaptureConfig> granted_config(const CaptureConfig& wanted, libcamera::CameraConfiguration::Status status,
                                     const libcamera::StreamConfiguration& stream)
{
    if (status == libcamera::CameraConfiguration::Invalid)
        return Status::error(Errc::unsupported, std::string("the camera cannot produce ") +
                                                    frame_format_name(wanted.format) + " at any size");
    const std::optional<FrameFormat> format = frame_format_of(stream.pixelFormat);
    if (!format || *format != wanted.format)
        return Status::error(Errc::unsupported, std::string("asked for ") + frame_format_name(wanted.format) +
                                                    ", the camera offers " + stream.pixelFormat.toString());
    if (stream.size.width == 0 || stream.size.height == 0 || stream.size.width > kMaxImageSide ||
        stream.size.height > kMaxImageSide || stream.bufferCount == 0)
        return Status::error(Errc::device, "the camera granted an impossible stream " + stream.toString());
    CaptureConfig granted = wanted;
    granted.size = {static_cast<int32_t>(stream.size.width), static_cast<int32_t>(stream.size.height)};
    granted.buffer_count = static_cast<int32_t>(stream.bufferCount);
    return granted;
}

Result<Frame> assemble_frame(const CaptureConfig& config, int32_t stride,
                             const std::vector<std::span<const uint8_t>>& planes, uint64_t sequence,
                             uint64_t timestamp_ns)
{
    Frame frame;
    frame.format = config.format;
    frame.role = config.role;
    frame.width = config.size.width;
    frame.height = config.size.height;
    frame.stride = config.format == FrameFormat::mjpeg ? 0 : stride;
    frame.sequence = sequence;
    frame.timestamp = std::chrono::nanoseconds(static_cast<int64_t>(timestamp_ns));
    for (const std::span<const uint8_t>& plane : planes) frame.data.insert(frame.data.end(), plane.begin(), plane.end());
    const int64_t needed = required_frame_bytes(config.format, config.size.height, frame.stride);
    if (frame.data.empty() || static_cast<int64_t>(frame.data.size()) < needed)
        return Status::error(Errc::device, "short frame " + std::to_string(sequence) + ": " +
                                               std::to_string(frame.data.size()) + " bytes, " + std::to_string(needed) +
                                               " expected");
    return frame;
}

}  // namespace contour::capture
