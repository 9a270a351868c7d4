#include "contour/capture/frame_conversion.hpp"

#include "contour/image_io.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace contour::capture {
namespace {

uint8_t clamp_byte(int32_t v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); }

Status check_raw_frame(const Frame& frame)
{
    if (frame.width <= 0 || frame.height <= 0 || frame.width > kMaxImageSide || frame.height > kMaxImageSide ||
        int64_t{frame.width} * frame.height > kMaxImagePixels)
        return Status::error(Errc::parse, "frame size " + std::to_string(frame.width) + "x" +
                                              std::to_string(frame.height) + " is out of range");
    if (frame.stride < minimum_stride(frame.format, frame.width))
        return Status::error(Errc::parse, "frame stride " + std::to_string(frame.stride) + " is below the " +
                                              std::to_string(minimum_stride(frame.format, frame.width)) +
                                              " bytes a row needs");
    if ((frame.format == FrameFormat::yuyv || frame.format == FrameFormat::nv12) && frame.width % 2 != 0)
        return Status::error(Errc::parse, std::string(frame_format_name(frame.format)) + " needs an even width");
    if (frame.format == FrameFormat::nv12 && frame.height % 2 != 0)
        return Status::error(Errc::parse, "nv12 needs an even height");
    const int64_t needed = required_frame_bytes(frame.format, frame.height, frame.stride);
    if (static_cast<int64_t>(frame.data.size()) < needed)
        return Status::error(Errc::parse, "short frame: " + std::to_string(frame.data.size()) + " bytes, " +
                                              std::string(frame_format_name(frame.format)) + " " +
                                              std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                              " needs " + std::to_string(needed));
    return Status::success();
}

void put(uint8_t* out, Bgr p)
{
    out[0] = p.b;
    out[1] = p.g;
    out[2] = p.r;
}

void yuyv_to_bgr(const Frame& frame, Image& image)
{
    for (int32_t y = 0; y < frame.height; ++y) {
        const uint8_t* in = frame.data.data() + static_cast<ptrdiff_t>(y) * frame.stride;
        uint8_t* out = image.row(y);
        for (int32_t x = 0; x < frame.width; x += 2, in += 4, out += 6) {
            put(out, yuv_to_bgr(in[0], in[1], in[3]));
            put(out + 3, yuv_to_bgr(in[2], in[1], in[3]));
        }
    }
}

void nv12_to_bgr(const Frame& frame, Image& image)
{
    const uint8_t* chroma = frame.data.data() + static_cast<ptrdiff_t>(frame.height) * frame.stride;
    for (int32_t y = 0; y < frame.height; ++y) {
        const uint8_t* luma = frame.data.data() + static_cast<ptrdiff_t>(y) * frame.stride;
        const uint8_t* uv = chroma + static_cast<ptrdiff_t>(y / 2) * frame.stride;
        uint8_t* out = image.row(y);
        for (int32_t x = 0; x < frame.width; ++x)
            put(out + 3 * x, yuv_to_bgr(luma[x], uv[x & ~1], uv[(x & ~1) + 1]));
    }
}

void copy_bgr(const Frame& frame, Image& image)
{
    for (int32_t y = 0; y < frame.height; ++y)
        std::memcpy(image.row(y), frame.data.data() + static_cast<ptrdiff_t>(y) * frame.stride,
                    static_cast<size_t>(frame.width) * 3);
}

// A gray JPEG decodes to one channel: widen it so every frame leaves as bgr8.
Result<Image> gray_to_bgr(const Image& gray)
{
    CT_ASSIGN_OR_RETURN(Image bgr, Image::allocate(gray.width(), gray.height(), PixelFormat::bgr8));
    for (int32_t y = 0; y < gray.height(); ++y) {
        const uint8_t* in = gray.view().row(y);
        uint8_t* out = bgr.row(y);
        for (int32_t x = 0; x < gray.width(); ++x) out[3 * x] = out[3 * x + 1] = out[3 * x + 2] = in[x];
    }
    return bgr;
}

Result<Image> mjpeg_to_bgr(const Frame& frame)
{
    Result<Image> decoded = decode_image(frame.data);
    if (!decoded.ok()) return decoded.status().with_context("mjpeg frame " + std::to_string(frame.sequence));
    if (decoded->format() == PixelFormat::gray8) return gray_to_bgr(*decoded);
    return decoded;
}

}  // namespace

int32_t minimum_stride(FrameFormat format, int32_t width) noexcept
{
    switch (format) {
    case FrameFormat::yuyv: return 2 * width;
    case FrameFormat::nv12: return width;
    case FrameFormat::bgr8: return 3 * width;
    case FrameFormat::mjpeg: return 0;
    }
    return 0;
}

int64_t required_frame_bytes(FrameFormat format, int32_t height, int32_t stride) noexcept
{
    switch (format) {
    case FrameFormat::yuyv:
    case FrameFormat::bgr8: return int64_t{stride} * height;
    case FrameFormat::nv12: return int64_t{stride} * height + int64_t{stride} * (height / 2);
    case FrameFormat::mjpeg: return 0;
    }
    return 0;
}

Bgr yuv_to_bgr(uint8_t y, uint8_t u, uint8_t v) noexcept
{
    // BT.601 limited range in 8.8 fixed point: 1.164, 1.596, 0.392, 0.813, 2.017.
    const int32_t c = 298 * (int32_t{y} - 16);
    const int32_t d = int32_t{u} - 128;
    const int32_t e = int32_t{v} - 128;
    return {clamp_byte((c + 516 * d + 128) >> 8), clamp_byte((c - 100 * d - 208 * e + 128) >> 8),
            clamp_byte((c + 409 * e + 128) >> 8)};
}

Result<Image> frame_to_bgr(const Frame& frame)
{
    if (frame.format == FrameFormat::mjpeg) {
        if (frame.data.empty()) return Status::error(Errc::parse, "empty mjpeg frame");
        return mjpeg_to_bgr(frame);
    }
    CT_RETURN_IF_ERROR(check_raw_frame(frame));
    CT_ASSIGN_OR_RETURN(Image image, Image::allocate(frame.width, frame.height, PixelFormat::bgr8));
    switch (frame.format) {
    case FrameFormat::yuyv: yuyv_to_bgr(frame, image); break;
    case FrameFormat::nv12: nv12_to_bgr(frame, image); break;
    case FrameFormat::bgr8: copy_bgr(frame, image); break;
    case FrameFormat::mjpeg: break;
    }
    return image;
}

}  // namespace contour::capture
