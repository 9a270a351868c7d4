// A static k-d tree over 3D points for radius and nearest-k queries (merging,
// eps checks, partition cells). Built once per constraint set, or per part of
// one; queries are const and thread-safe.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace contour::model_detail {

class KdTree {
public:
    // threads: for the build (0: every hardware thread); the tree is the same on any number.
    explicit KdTree(std::span<const Vec3> points, unsigned threads = 1);
    // A tree of some points of a larger set: it answers indices[i] for points[i].
    KdTree(std::span<const Vec3> points, std::span<const uint32_t> indices);

    size_t size() const { return points_.size(); }

    // Appends to `out` the indices of the points p with |p - centre| <= radius, in no particular order.
    void within(const Vec3& centre, double radius, std::vector<uint32_t>& out) const;

    // Whether more than `limit` points lie within radius of centre; stops counting early.
    bool more_than(const Vec3& centre, double radius, size_t limit) const;

    // Appends to `out` the indices of the `count` points nearest to centre among those that
    // accept(index, squared distance) takes, nearest first, ties by index (fewer if fewer are
    // taken). Searches the nodes nearest first and stops at the first farther than the count-th.
    template <class Accept>
    void nearest(const Vec3& centre, size_t count, Accept&& accept, std::vector<uint32_t>& out) const;

private:
    struct Node {
        Eigen::AlignedBox3d box;
        uint32_t begin = 0, end = 0;   // range in points_ / index_
        uint32_t left = 0, right = 0;  // children; 0 for a leaf (the root is never a child)
    };

    struct Entry {
        Vec3 point;
        uint32_t index;
    };
    // Fills node `id` with the range's box and, unless it is a leaf, splits the range at its middle
    // along the box's longest axis: returns the middle, or `end` for a leaf.
    uint32_t split(std::vector<Entry>& entries, uint32_t begin, uint32_t end, uint32_t id);
    // Builds the subtree of [begin, end) at node `id`; returns the node after the subtree.
    uint32_t build(std::vector<Entry>& entries, uint32_t begin, uint32_t end, uint32_t id);
    void build_from(std::vector<Entry>& entries, unsigned threads);
    template <class Visit>
    void visit_within(const Vec3& centre, double radius, Visit&& visit) const;

    std::vector<Vec3> points_;     // in tree order
    std::vector<uint32_t> index_;  // tree order -> caller's index
    std::vector<Node> nodes_;
};

// A tree of the points that take(i) takes, answering their indices in `points`.
template <class Take>
KdTree tree_of_some(std::span<const Vec3> points, Take&& take)
{
    std::vector<Vec3> some;
    std::vector<uint32_t> indices;
    for (size_t i = 0; i < points.size(); ++i)
        if (take(i)) some.push_back(points[i]), indices.push_back(static_cast<uint32_t>(i));
    return KdTree(some, indices);
}

template <class Accept>
void KdTree::nearest(const Vec3& centre, size_t count, Accept&& accept, std::vector<uint32_t>& out) const
{
    if (nodes_.empty() || count == 0) return;
    using Found = std::pair<double, uint32_t>;  // squared distance, index: ordered as the result is
    std::vector<Found> found;                   // a max-heap of the best so far
    found.reserve(count + 1);
    using Pending = std::pair<double, uint32_t>;  // a node's squared distance from centre, its id
    std::vector<Pending> pending{{nodes_[0].box.squaredExteriorDistance(centre), 0u}};
    const auto nearer_first = [](const Pending& a, const Pending& b) { return a.first > b.first; };
    // A node no nearer than the count-th point found may still hold a tie with a smaller index.
    const auto beyond = [&](double d2) { return found.size() == count && d2 > found.front().first; };
    while (!pending.empty()) {
        std::pop_heap(pending.begin(), pending.end(), nearer_first);
        const auto [node_d2, id] = pending.back();
        pending.pop_back();
        if (beyond(node_d2)) break;
        const Node& node = nodes_[id];
        if (node.left != 0) {
            for (uint32_t child : {node.left, node.right}) {
                const double d2 = nodes_[child].box.squaredExteriorDistance(centre);
                if (beyond(d2)) continue;
                pending.emplace_back(d2, child);
                std::push_heap(pending.begin(), pending.end(), nearer_first);
            }
            continue;
        }
        for (uint32_t i = node.begin; i < node.end; ++i) {
            const Found candidate{(points_[i] - centre).squaredNorm(), index_[i]};
            if (found.size() == count && !(candidate < found.front())) continue;
            if (!accept(candidate.second, candidate.first)) continue;
            found.push_back(candidate);
            std::push_heap(found.begin(), found.end());
            if (found.size() > count) {
                std::pop_heap(found.begin(), found.end());
                found.pop_back();
            }
        }
    }
    std::sort_heap(found.begin(), found.end());
    for (const Found& f : found) out.push_back(f.second);
}

}  // namespace contour::model_detail
