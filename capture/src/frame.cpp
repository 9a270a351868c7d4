#include "contour/capture/frame.hpp"

namespace contour::capture {

const char* frame_format_name(FrameFormat format) noexcept
{
    switch (format) {
    case FrameFormat::yuyv: return "yuyv";
    case FrameFormat::nv12: return "nv12";
    case FrameFormat::mjpeg: return "mjpeg";
    case FrameFormat::bgr8: return "bgr8";
    }
    return "unknown";
}

bool parse_frame_format(const std::string& text, FrameFormat& format)
{
    for (const FrameFormat f : {FrameFormat::yuyv, FrameFormat::nv12, FrameFormat::mjpeg, FrameFormat::bgr8}) {
        if (text == frame_format_name(f)) {
            format = f;
            return true;
        }
    }
    return false;
}

}  // namespace contour::capture
