// Flattens uneven light (a cap-lamp spot, a hand's shadow): the paper's
// brightness is estimated on a coarse grid, where the local maximum ignores
// strokes, and divided out, so one global threshold fits the whole page.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour::detail {

// gray: gray8, flattened in place (paper near 255). cell: grid step in pixels.
Status flatten_illumination(Image& gray, int32_t cell);

}  // namespace contour::detail
