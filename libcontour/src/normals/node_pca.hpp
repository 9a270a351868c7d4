// The improved PCA of paper section 5.1: the normal at an intersection node
// from the directions of the pieces that meet there (unoriented neighbourhood
// points x0 + l_i) and from pinned pieces, which enter as vectors orthogonal
// to their normals (oriented neighbourhood points).
#pragma once

#include "network.hpp"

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

// The pinned normals, by polyline and input segment, looked up by working
// segment. Inline and allocation-free: it is asked for every segment of every
// piece. A default-constructed lookup (the baseline ignores pins) finds none.
class PinLookup {
public:
    PinLookup() = default;
    // flags[l][j] != 0: input segment j of polyline l is pinned, to normals[l][j]
    // (inner vectors empty for polylines without pins).
    PinLookup(const Network& net, const std::vector<std::vector<char>>& flags, const std::vector<std::vector<Vec3>>& normals)
        : net_(&net), flags_(&flags), normals_(&normals)
    {
    }

    // Whether any segment of the polyline is pinned.
    bool any_on(int32_t polyline) const { return flags_ != nullptr && !(*flags_)[static_cast<size_t>(polyline)].empty(); }

    // The pinned normal of a working segment of a polyline, or nullptr.
    const Vec3* operator()(int32_t polyline, int32_t working_segment) const
    {
        if (!any_on(polyline)) return nullptr;
        const auto l = static_cast<size_t>(polyline);
        const auto input = static_cast<size_t>(net_->polylines[l].segment_original[static_cast<size_t>(working_segment)]);
        return (*flags_)[l][input] ? &(*normals_)[l][input] : nullptr;
    }

private:
    const Network* net_ = nullptr;
    const std::vector<std::vector<char>>* flags_ = nullptr;
    const std::vector<std::vector<Vec3>>* normals_ = nullptr;
};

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
