// Step 4: one erosion and one dilation of the white page (3 x 3), which for
// dark ink on light paper is a closing of the strokes: pinholes and one-pixel
// gaps inside a stroke are filled, so thinning does not make loops of them.
// Thin pencil strokes survive, as they would not survive an opening.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour::detail {

// ink: gray8 0/1, ink = 1; changed in place.
Status erode_and_dilate_page(Image& ink);

}  // namespace contour::detail
