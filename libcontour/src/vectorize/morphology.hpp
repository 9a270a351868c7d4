// Step 4: one erosion and one dilation of the white page (a square of odd side
// `size`, 3 by default), which for dark ink on light paper is a closing of the
// strokes: pinholes and gaps narrower than the square inside a stroke are
// filled, so thinning does not make loops of them.
// Thin pencil strokes survive, as they would not survive an opening.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour::detail {

// ink: gray8 0/1, ink = 1; changed in place. size: odd, 1 to 31.
Status erode_and_dilate_page(Image& ink, int32_t size);

}  // namespace contour::detail
