// Step 8: spurs and specks out of the skeleton graph, then the pieces that
// met only at a node of two (left where a spur was removed) joined again.
#pragma once

#include "skeleton_graph.hpp"

#include <vector>

namespace contour::detail {

struct Chain {
    std::vector<Vec2> points;
    bool closed = false;  // the last point joins the first; stored once
};

double chain_length(const std::vector<Vec2>& points, bool closed);

// spur_length: a free end joined to a junction by less than this is a
// thinning artefact. min_length: a piece with two free ends shorter than this
// is a speck.
std::vector<Chain> prune_spurs_and_join(SkeletonGraph graph, double spur_length, double min_length);

}  // namespace contour::detail
