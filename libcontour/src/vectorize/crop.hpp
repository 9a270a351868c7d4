// Step 1: the drawing cut out of the photo (a rectangle, or four corners
// rectified by a perspective warp) and turned to gray, with the map back to
// input-image pixels.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <Eigen/Core>

namespace contour::detail {

struct Drawing {
    Image gray;                // the working image
    Eigen::Matrix3d to_input;  // homogeneous map from working to input pixels
};

Result<Drawing> crop_to_gray(const ImageView& image, const CropRegion& crop);

// A working-image point in input-image pixels.
Vec2 to_input_pixels(const Eigen::Matrix3d& to_input, const Vec2& p);

}  // namespace contour::detail
