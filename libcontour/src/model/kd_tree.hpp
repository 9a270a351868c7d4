// A static k-d tree over 3D points for radius queries (merging, eps checks,
// partition cells). Built once per constraint set; queries are const and
// thread-safe.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace contour::model_detail {

class KdTree {
public:
    // threads: for the build (0: every hardware thread); the tree is the same on any number.
    explicit KdTree(std::span<const Vec3> points, unsigned threads = 1);

    size_t size() const { return points_.size(); }

    // Appends to `out` the indices of the points p with |p - centre| <= radius, in no particular order.
    void within(const Vec3& centre, double radius, std::vector<uint32_t>& out) const;

    // Whether more than `limit` points lie within radius of centre; stops counting early.
    bool more_than(const Vec3& centre, double radius, size_t limit) const;

private:
    struct Node {
        Eigen::AlignedBox3d box;
        uint32_t begin = 0, end = 0;   // range in points_ / index_
        uint32_t left = 0, right = 0;  // children; 0 for a leaf (the root is never a child)
    };

    // Fills node `id` with the range's box and, unless it is a leaf, splits the range at its middle
    // along the box's longest axis: returns the middle, or `end` for a leaf.
    uint32_t split(uint32_t begin, uint32_t end, uint32_t id);
    // Builds the subtree of [begin, end) at node `id`; returns the node after the subtree.
    uint32_t build(uint32_t begin, uint32_t end, uint32_t id);
    template <class Visit>
    void visit_within(const Vec3& centre, double radius, Visit&& visit) const;

    std::vector<Vec3> points_;     // in tree order
    std::vector<uint32_t> index_;  // tree order -> caller's index
    std::vector<Node> nodes_;
};

}  // namespace contour::model_detail
