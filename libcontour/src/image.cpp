#include "contour/image.hpp"

#include <cstring>
#include <string>

namespace contour {

int channel_count(PixelFormat format) noexcept
{
    switch (format) {
    case PixelFormat::gray8: return 1;
    case PixelFormat::bgr8:
    case PixelFormat::rgb8: return 3;
    case PixelFormat::bgra8: return 4;
    }
    return 0;
}

Status validate_image(const ImageView& view)
{
    const int channels = channel_count(view.format);
    if (channels == 0)
        return Status::error(Errc::invalid_argument,
                             "unknown pixel format " + std::to_string(static_cast<int32_t>(view.format)));
    if (view.width <= 0 || view.height <= 0)
        return Status::error(Errc::invalid_argument, "image size " + std::to_string(view.width) + " x " +
                                                         std::to_string(view.height) + " is empty");
    if (view.width > kMaxImageSide || view.height > kMaxImageSide ||
        int64_t{view.width} * view.height > kMaxImagePixels)
        return Status::error(Errc::out_of_memory, "image of " + std::to_string(view.width) + " x " +
                                                      std::to_string(view.height) + " pixels is larger than supported");
    if (view.data == nullptr) return Status::error(Errc::invalid_argument, "image data is NULL");
    if (view.stride < static_cast<ptrdiff_t>(view.width) * channels)
        return Status::error(Errc::invalid_argument, "image stride " + std::to_string(view.stride) +
                                                         " is shorter than a row of " +
                                                         std::to_string(view.width * channels) + " bytes");
    return Status::success();
}

Result<Image> Image::allocate(int32_t width, int32_t height, PixelFormat format)
{
    const int channels = channel_count(format);
    // Validate through a view with a dummy pointer: same limits everywhere.
    static const uint8_t dummy = 0;
    CT_RETURN_IF_ERROR(validate_image({&dummy, width, height, static_cast<ptrdiff_t>(width) * channels, format}));
    Image image;
    image.pixels_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels), 0);
    image.width_ = width;
    image.height_ = height;
    image.format_ = format;
    return image;
}

Result<Image> Image::copy_of(const ImageView& view)
{
    CT_RETURN_IF_ERROR(validate_image(view));
    CT_ASSIGN_OR_RETURN(Image image, allocate(view.width, view.height, view.format));
    const size_t row_bytes = static_cast<size_t>(image.stride());
    for (int32_t y = 0; y < view.height; ++y) std::memcpy(image.row(y), view.row(y), row_bytes);
    return image;
}

}  // namespace contour
