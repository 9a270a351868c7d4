// Thinning a binary image (values 0 and 1) to a one-pixel skeleton.
//
// thin() gives exactly the skeleton of OpenCV's cv::ximgproc::thinning with
// the same rule (it never changes the outermost rows and columns either), but
// visits only the pixels on the current outline through a 256-entry lookup
// table, so its cost follows the ink, not the page. The pipeline uses Guo-Hall:
// Zhang-Suen erases diagonal strokes two pixels thick, such as hatching.
// remove_staircase_pixels is the Rosenfeld-style post-processing: it deletes the
// corner pixels thinning leaves on diagonal runs, so that every line pixel has
// exactly two neighbours and tracing needs no special cases.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour {

// Values as cv::ximgproc::ThinningTypes.
enum class ThinningRule : int32_t { zhang_suen = 0, guo_hall = 1 };

// image: gray8, each pixel 0 or 1; thinned in place.
Status thin(Image& image, ThinningRule rule);
Status remove_staircase_pixels(Image& image);

}  // namespace contour
