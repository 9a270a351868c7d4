#include "contour/vectorize/vectorize_options.hpp"

#include <algorithm>

namespace contour {

// Sizes scale with the drawing's shorter side s: a logging sheet is drawn at
// about the same proportions whatever the camera's resolution. Lettering is
// written 1-3 % of s high; a line shorter than 2.5 % of s is not worth a
// polyline.
VectorizeOptions default_vectorize_options(int32_t width, int32_t height)
{
    const double s = std::max(1, std::min(width, height));
    VectorizeOptions o;
    o.background_cell = std::clamp(static_cast<int32_t>(s / 24.0), 8, 128);
    o.text_max_size = std::max(8.0, 0.045 * s);
    o.min_line_length = std::max(6.0, 0.025 * s);
    return o;
}

}  // namespace contour
