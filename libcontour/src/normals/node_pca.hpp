// The improved PCA of paper section 5.1: the normal at an intersection node
// from the directions of the pieces that meet there (unoriented neighbourhood
// points x0 + l_i) and from pinned pieces, which enter as vectors orthogonal
// to their normals (oriented neighbourhood points).
#pragma once

#include "network.hpp"

#include <functional>
#include <vector>

namespace contour::normals {

struct NodeEstimate {
    Vec3 normal = Vec3::UnitZ();  // unit; its sign is arbitrary until reorientation
    double reliability = 0.0;     // 0..1
    bool has_pin = false;
    // Every piece here lies in one plane: the crossing says nothing about the
    // surface's dip, so pieces ignore this node's normal (docs/NORMALS.md).
    bool coplanar = false;
};

// Returns the pinned normal of a working segment of a polyline, or nullptr.
using PinLookup = std::function<const Vec3*(int32_t polyline, int32_t working_segment)>;

struct NodePcaSettings {
    double radius = 0.0;      // chord length for the directions; 0: the adjacent segment only
    bool honour_pins = true;  // false: standard PCA (the paper's baseline)
};

// Unit direction leaving the node along one piece end, as a chord of length
// up to `radius` (or the adjacent segment when radius is 0).
Vec3 direction_from_node(const Network& net, const PieceEnd& end, double radius);

// The working segment of a piece that touches the node at this end.
int32_t segment_at_end(const Network& net, const PieceEnd& end);

NodeEstimate estimate_node(const Network& net, int32_t node, const NodePcaSettings& settings, const PinLookup& pins);

}  // namespace contour::normals
