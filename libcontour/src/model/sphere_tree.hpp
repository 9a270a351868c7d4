// Which spheres contain a point: a bounding-volume hierarchy over the
// partition's leaf spheres, so that evaluating the partition of unity touches
// only the few local interpolants whose support covers the point.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace contour::model_detail {

class SphereTree {
public:
    SphereTree() = default;
    SphereTree(std::span<const Vec3> centres, std::span<const double> radii);

    // Calls visit(index, squared distance) for every sphere with |point - centre| < radius.
    template <class Visit>
    void containing(const Vec3& point, Visit&& visit) const
    {
        if (nodes_.empty()) return;
        uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            if (!node.box.contains(point)) continue;
            if (node.left == 0) {
                for (uint32_t s = node.begin; s < node.end; ++s) {
                    const uint32_t sphere = order_[s];
                    const double d2 = (point - centres_[sphere]).squaredNorm();
                    if (d2 < radii2_[sphere]) visit(sphere, d2);
                }
                continue;
            }
            stack[top++] = node.left;
            stack[top++] = node.right;
        }
    }

private:
    struct Node {
        Eigen::AlignedBox3d box;       // encloses the spheres below
        uint32_t begin = 0, end = 0;   // range in order_
        uint32_t left = 0, right = 0;  // 0 for a leaf
    };

    uint32_t build(uint32_t begin, uint32_t end);

    std::vector<Vec3> centres_;
    std::vector<double> radii_, radii2_;
    std::vector<uint32_t> order_;
    std::vector<Node> nodes_;
};

}  // namespace contour::model_detail
