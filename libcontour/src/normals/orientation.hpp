// Reorientation over the whole graph (paper section 5.3).
//
// Every node, and every piece that meets no node, has an unknown sign. Each
// pair of neighbouring controls along a piece relates two signs: equal when
// their tangent codes point the same way, opposite otherwise, with a
// confidence. Pins relate to a fixed anchor with a confidence above any
// estimate, so user pins > propagated > PCA.
//
// The improved traversal visits relations in order of confidence, seeded at
// the pins: that is Prim's maximum spanning tree grown from the anchor, here
// computed by Kruskal (the same tree when ties are broken by id), which makes
// the result independent of where a traversal starts, so that re-solving one
// component after a pin gives exactly the full result. The paper's baseline
// is a plain breadth-first traversal in input order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace contour::normals {

struct Relation {
    int32_t a = 0;  // variables
    int32_t b = 0;
    int8_t sign = 1;        // +1: same sign, -1: opposite
    double confidence = 0;  // 0..1 for estimates; > 2 for pins
    int32_t piece = 0;      // where it comes from, for ties and reports
    int32_t order = 0;      // index of the control pair within the piece
};

// Orders relations for the improved traversal: confidence, then piece, then
// order. Inline: the sorts of every estimate call it a thousand times.
inline bool stronger(const Relation& x, const Relation& y)
{
    if (-x.confidence < -y.confidence) return true;
    if (-y.confidence < -x.confidence) return false;
    if (x.piece != y.piece) return x.piece < y.piece;
    return x.order < y.order;
}

// The relations the final signs contradict are found afterwards, against the
// signs as the global rule and the weak clusters leave them (find_frustrated).
struct OrientationOutcome {
    std::vector<int8_t> sign;  // per variable (only those of the component are written)
};

// Kruskal with signed union-find over `variables` (indices into the global
// variable numbering) and their relations, already sorted by stronger().
// Signs come out relative to each tree's root (+1); anchors are not forced
// here: the caller decides each tree's final sign.
void orient_by_confidence(const std::vector<int32_t>& variables, const std::vector<Relation>& sorted,
                          std::vector<int32_t>& parent, std::vector<int8_t>& parity, OrientationOutcome& out);

// The paper's baseline: breadth-first from the lowest variable, relations in
// the given order, first reach decides.
void orient_breadth_first(const std::vector<int32_t>& variables, const std::vector<Relation>& relations,
                          size_t variable_count, OrientationOutcome& out);

}  // namespace contour::normals
