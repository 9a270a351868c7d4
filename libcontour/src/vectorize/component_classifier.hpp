// Step 6: which pieces of ink are lines. Lettering, specks and smudges are
// told apart by size, stroke width (area per skeleton pixel), the number of
// ends and junctions, and grouping: glyphs stand in rows next to each other.
#pragma once

#include "ink_components.hpp"

#include "contour/image.hpp"
#include "contour/vectorize/vectorize.hpp"

#include <vector>

namespace contour::detail {

enum class InkClass : uint8_t { paper, line, text, speck, smudge };

struct SkeletonCounts {
    int64_t pixels = 0;
    int32_t ends = 0;       // skeleton pixels with one neighbour
    int32_t junctions = 0;  // skeleton pixels with three or more
};

// skeleton: gray8 0/1 with a zero outermost ring, inside the ink of `components`.
std::vector<SkeletonCounts> count_skeleton(const Image& skeleton, const InkComponents& components);

struct InkBox {  // a text region in working-image pixels
    double left = 0, top = 0, right = 0, bottom = 0;
    int32_t components = 0;
};

struct Classification {
    std::vector<InkClass> classes;  // per component, [0] is the paper
    std::vector<InkBox> text;
    double stroke_width = 1.0;  // median over line-sized components
};

Classification classify_components(const InkComponents& components, const std::vector<SkeletonCounts>& skeleton,
                                   const VectorizeOptions& options);

}  // namespace contour::detail
