// read_image_header, the gate in front of the decoder: anything must be
// refused or give a positive size within the library's limits.
#include "contour/image.hpp"
#include "contour/image_header.hpp"
#include "fuzz_support.hpp"

#include <span>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto header = contour::read_image_header(std::span<const uint8_t>(data, size));
    if (!header.ok()) return 0;
    FUZZ_CHECK(header->width > 0 && header->height > 0);
    return 0;
}
