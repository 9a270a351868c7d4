// decode_image from memory: anything must be refused or decoded, and a decoded
// image must have the size its header announces. The pixel limit is lowered
// to 4 MP so that a small compressed input cannot make one run take seconds;
// the limit itself is the same code path at any value.
#include "contour/image_header.hpp"
#include "contour/image_io.hpp"
#include "fuzz_support.hpp"

#include <span>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    const std::span<const uint8_t> bytes(data, size);
    auto image = contour::decode_image(bytes, int64_t{1} << 22);
    if (!image.ok()) return 0;
    auto header = contour::read_image_header(bytes);
    FUZZ_CHECK(header.ok());
    FUZZ_CHECK(header->width == image->width() && header->height == image->height());
    FUZZ_CHECK(contour::validate_image(image->view()).ok());
    static_cast<void>(contour::to_gray(image->view()));
    return 0;
}
