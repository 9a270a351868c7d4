// The connected pieces of ink (8-connected), with their boxes and areas: the
// units that are classified as lines, lettering, specks or smudges.
//
// Labelled by runs (horizontal stretches of ink), not per pixel: ink covers a
// few per cent of a page, so a 12 MP photo needs a few hundred thousand runs
// instead of a 48 MB label image.
#pragma once

#include "contour/image.hpp"
#include "contour/status.hpp"

#include <vector>

namespace contour::detail {

struct ComponentBox {
    int32_t x = 0, y = 0, width = 0, height = 0;
    int64_t area = 0;  // ink pixels
};

struct InkRun {
    int32_t begin = 0, end = 0;  // columns [begin, end)
    int32_t component = 0;       // index into boxes (from 1)
};

struct InkComponents {
    std::vector<size_t> row_start;  // runs of row y: runs[row_start[y] .. row_start[y + 1])
    std::vector<InkRun> runs;
    std::vector<ComponentBox> boxes;  // boxes[0] is the paper

    // The component of ink pixel (x, y); 0 when (x, y) is paper.
    int32_t component_at(int32_t x, int32_t y) const;
};

// ink: gray8, ink = 1.
Result<InkComponents> label_ink_components(const Image& ink);

}  // namespace contour::detail
