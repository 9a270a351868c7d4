// Step 7: tracing a one-pixel skeleton into a graph. Ends and junctions are
// nodes; touching junction pixels are one node at their centre, so every line
// that meets there ends on exactly the same point.
#pragma once

#include "contour/image.hpp"
#include "contour/polyline.hpp"

#include <vector>

namespace contour::detail {

struct SkeletonGraph {
    struct Edge {
        int32_t from = -1, to = -1;  // node indices; both -1 for a closed loop without nodes
        std::vector<Vec2> points;    // from's position ... to's position (a loop: its pixels once)
    };
    std::vector<Vec2> nodes;
    std::vector<Edge> edges;
};

// skeleton: gray8 0/1 with a zero outermost ring; bit 1 is used as a mark and
// cleared again.
SkeletonGraph trace_skeleton(Image& skeleton);

}  // namespace contour::detail
