// Reads an encoded image's dimensions from its header, without decoding.
//
// This is the gate in front of the decoder: a forged header that claims a
// huge image is refused here, before anything is allocated for it.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <span>

namespace contour {

enum class ImageFileType : int32_t { png = 1, jpeg = 2, bmp = 3 };

struct ImageHeader {
    ImageFileType type = ImageFileType::png;
    int64_t width = 0;
    int64_t height = 0;
    bool complete = true;  // false: the data ends before the image does (truncated)
    // The fewest bytes this format's coding can hold the claimed pixels in (0: no
    // bound, as for arithmetic-coded JPEG and run-length BMP). A file shorter than
    // this was cut short or forged: the decoder would pad it out to the full size.
    int64_t min_encoded_bytes = 0;
};

Result<ImageHeader> read_image_header(std::span<const uint8_t> bytes);

}  // namespace contour
