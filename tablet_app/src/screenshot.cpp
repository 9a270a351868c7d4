#include "screenshot.hpp"

#include "contour/atomic_file.hpp"

#include <GL/gl.h>
#include <stb_image_write.h>

#include <cstdint>
#include <vector>

namespace contour::tablet {

Status write_screenshot(const std::string& path, int width, int height)
{
    const size_t row = static_cast<size_t>(width) * 4;
    std::vector<uint8_t> pixels(row * static_cast<size_t>(height));
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    if (glGetError() != GL_NO_ERROR) return Status::error(Errc::device, "glReadPixels failed");
    // OpenGL's rows run bottom up; PNG's top down. The window has no alpha to keep.
    std::vector<uint8_t> flipped(pixels.size());
    for (int y = 0; y < height; ++y)
        for (size_t x = 0; x < row; ++x)
            flipped[static_cast<size_t>(y) * row + x] =
                (x % 4 == 3) ? 255 : pixels[static_cast<size_t>(height - 1 - y) * row + x];
    std::vector<uint8_t> png;
    const auto sink = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
    };
    if (stbi_write_png_to_func(sink, &png, width, height, 4, flipped.data(), static_cast<int>(row)) == 0)
        return Status::error(Errc::internal, "encoding " + path);
    return write_file_atomically(path, png);
}

}  // namespace contour::tablet
