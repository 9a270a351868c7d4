// Step 3: the bimodal (Otsu) threshold; ink becomes 1, paper 0.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

namespace contour::detail {

struct Binarized {
    Image ink;  // gray8, 0 or 1
    double threshold = 0.0;
};

// max_threshold caps Otsu's choice: on a nearly blank page the histogram is
// not bimodal and Otsu would split the paper's own noise.
Result<Binarized> otsu_threshold(const Image& gray, double max_threshold);

}  // namespace contour::detail
