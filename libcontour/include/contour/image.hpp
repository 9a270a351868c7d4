// Images: a non-owning view over caller pixels and an owning buffer.
//
// Views let the core read camera frames and C-ABI buffers without copying;
// rows may be padded (stride >= width * channels).
#pragma once

#include "contour/status.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace contour {

// Stable values (they cross the C ABI).
enum class PixelFormat : int32_t {
    gray8 = 1,
    bgr8 = 2,
    rgb8 = 3,
    bgra8 = 4,
};

int channel_count(PixelFormat format) noexcept;  // 0 for an unknown value

struct ImageView {
    const uint8_t* data = nullptr;
    int32_t width = 0;
    int32_t height = 0;
    ptrdiff_t stride = 0;  // bytes from one row to the next
    PixelFormat format = PixelFormat::gray8;

    const uint8_t* row(int32_t y) const { return data + static_cast<ptrdiff_t>(y) * stride; }
};

// Checks pointer, size, format and stride; the one gate every image entry point uses.
Status validate_image(const ImageView& view);

class Image {
public:
    Image() = default;
    static Result<Image> allocate(int32_t width, int32_t height, PixelFormat format);
    static Result<Image> copy_of(const ImageView& view);

    int32_t width() const { return width_; }
    int32_t height() const { return height_; }
    PixelFormat format() const { return format_; }
    ptrdiff_t stride() const { return static_cast<ptrdiff_t>(width_) * channel_count(format_); }
    bool empty() const { return pixels_.empty(); }

    uint8_t* data() { return pixels_.data(); }
    const uint8_t* data() const { return pixels_.data(); }
    uint8_t* row(int32_t y) { return pixels_.data() + y * stride(); }
    ImageView view() const { return {pixels_.data(), width_, height_, stride(), format_}; }

private:
    std::vector<uint8_t> pixels_;
    int32_t width_ = 0;
    int32_t height_ = 0;
    PixelFormat format_ = PixelFormat::gray8;
};

// Largest image the core accepts: 2^28 pixels (a 16k x 16k page), so a forged
// header cannot make it allocate gigabytes.
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 28;
inline constexpr int32_t kMaxImageSide = 1 << 16;

}  // namespace contour
