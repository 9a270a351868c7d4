// The connected pieces of ink (8-connected), with their boxes and areas: the
// units that are classified as lines, lettering, specks or smudges.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

#include <vector>

namespace contour::detail {

struct ComponentBox {
    int32_t x = 0, y = 0, width = 0, height = 0;
    int64_t area = 0;  // ink pixels
};

struct InkComponents {
    std::vector<int32_t> labels;       // per pixel, row-major; 0 = paper, i = boxes[i]
    std::vector<ComponentBox> boxes;   // boxes[0] is the paper
};

Result<InkComponents> label_ink_components(const Image& ink);

}  // namespace contour::detail
