// Step 2: the bilateral filter smooths paper texture, sensor noise and JPEG
// blocks while keeping the edges of strokes.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour::detail {

Result<Image> bilateral_filter(const Image& gray, int32_t diameter, double sigma_color, double sigma_space);

}  // namespace contour::detail
