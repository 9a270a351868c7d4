// Thinning a binary image (values 0 and 1) to a one-pixel skeleton.
//
// zhang_suen_thin gives exactly the skeleton of OpenCV's
// cv::ximgproc::thinning(THINNING_ZHANGSUEN) (it never changes the outermost
// rows and columns either), but visits only the pixels on the current outline
// through a 256-entry lookup table, so its cost follows the ink, not the page.
// remove_staircase_pixels is the Rosenfeld-style post-processing: it deletes the
// corner pixels Zhang-Suen leaves on diagonal runs, so that every line pixel has
// exactly two neighbours and tracing needs no special cases.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour {

// image: gray8, each pixel 0 or 1; thinned in place.
Status zhang_suen_thin(Image& image);
Status remove_staircase_pixels(Image& image);

}  // namespace contour
