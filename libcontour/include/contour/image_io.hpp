// Reading and writing image files (PNG, JPEG, ...), backed by OpenCV.
//
// The header is read before any pixels are decoded, so a file that claims
// 100 000 x 100 000 pixels is refused without allocating for it.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace contour {

// Decodes an encoded image (PNG, JPEG, BMP, ...) into 8-bit BGR, or gray if
// the file is gray. Refuses more than max_pixels.
Result<Image> decode_image(std::span<const uint8_t> bytes, int64_t max_pixels = kMaxImagePixels);
Result<Image> load_image(const std::string& path, int64_t max_pixels = kMaxImagePixels);

// Writes by extension (.png, .jpg); via a temporary file and rename, so a
// crash never leaves a half-written image under the final name.
Status save_image(const std::string& path, const ImageView& image);

// Any supported format to 8-bit gray.
Result<Image> to_gray(const ImageView& image);

}  // namespace contour
