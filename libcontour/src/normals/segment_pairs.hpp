// Which segments of different polylines may pass within the crossing
// tolerance of each other: the candidate pairs of network construction.
//
// Sections are drawn on planes, so two polylines can only meet where each
// comes near the other's plane. Every polyline gets a box tree over its
// segments in polyline order (consecutive segments have tight boxes) and a
// slab: its best-fit plane, thickened by its own largest distance from that
// plane plus the tolerance. Two trees are walked together, and a pair of
// subtrees is dropped when their boxes are apart or when either misses the
// other's slab. Crossing sections then cost a few tree levels per crossing,
// not a pass over their segments; a polyline far from planar simply has a
// thick slab, and the walk is a plain box-tree overlap test. Pairs of short
// polylines (a mine's arcs, the paper's sections) skip the trees: one pass
// over each finds its few segments in the other's slab.
#pragma once

#include "network.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace contour::normals {

// Segments are numbered polyline by polyline: segment s of polyline l is
// first_segment[l] + s.
std::vector<int32_t> first_segments(const std::vector<WorkingPolyline>& lines);

// Every pair (i, j), i < j, of segments of different polylines whose boxes,
// each grown by half the tolerance, overlap and which each come within the
// tolerance of the other polyline's slab, in no particular order. A
// superset of the pairs within `tolerance` of each other; each pair once.
std::vector<std::pair<int32_t, int32_t>> candidate_segment_pairs(const std::vector<WorkingPolyline>& lines,
                                                                 double tolerance);

}  // namespace contour::normals
