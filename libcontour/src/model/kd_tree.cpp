#include "kd_tree.hpp"

#include "../parallel_jobs.hpp"

#include <algorithm>

namespace contour::model_detail {
namespace {

constexpr uint32_t kLeafSize = 8;
// Fewer points than this build faster on one thread than the second one takes to start.
constexpr uint32_t kParallelBuild = 4096;

// The nodes build() makes for `count` points: the tree's shape depends on the count alone, so
// each subtree's place in the node array is known before it is built.
uint32_t subtree_nodes(uint32_t count)
{
    return count <= kLeafSize ? 1 : 1 + subtree_nodes(count / 2) + subtree_nodes(count - count / 2);
}

}  // namespace

KdTree::KdTree(std::span<const Vec3> points, unsigned threads)
{
    // The build moves the points themselves, with their indices, rather than indices into them:
    // the boxes and partial sorts then read memory in order.
    std::vector<Entry> entries(points.size());
    for (size_t i = 0; i < points.size(); ++i) entries[i] = {points[i], static_cast<uint32_t>(i)};
    build_from(entries, threads);
}

KdTree::KdTree(std::span<const Vec3> points, std::span<const uint32_t> indices)
{
    std::vector<Entry> entries(std::min(points.size(), indices.size()));
    for (size_t i = 0; i < entries.size(); ++i) entries[i] = {points[i], indices[i]};
    build_from(entries, 1);
}

void KdTree::build_from(std::vector<Entry>& entries, unsigned threads)
{
    if (entries.empty()) return;
    const auto count = static_cast<uint32_t>(entries.size());
    nodes_.resize(subtree_nodes(count));
    if (threads != 1 && count >= kParallelBuild) {
        // The root's split here, its two halves on two threads: they write disjoint node ranges
        // and entry ranges, and the same nodes as one thread would.
        const uint32_t mid = split(entries, 0, count, 0);
        const uint32_t right = 1 + subtree_nodes(mid);
        nodes_[0].left = 1;
        nodes_[0].right = right;
        detail::run_parallel_jobs(2, threads, [&](size_t half) {
            if (half == 0)
                build(entries, 0, mid, 1);
            else
                build(entries, mid, count, right);
            return true;
        });
    } else {
        build(entries, 0, count, 0);
    }
    points_.resize(entries.size());
    index_.resize(entries.size());
    for (size_t i = 0; i < entries.size(); ++i) points_[i] = entries[i].point, index_[i] = entries[i].index;
}

uint32_t KdTree::split(std::vector<Entry>& entries, uint32_t begin, uint32_t end, uint32_t id)
{
    Eigen::AlignedBox3d box;
    for (uint32_t i = begin; i < end; ++i) box.extend(entries[i].point);
    Node& node = nodes_[id];
    node.box = box;
    node.begin = begin;
    node.end = end;
    if (end - begin <= kLeafSize) return end;

    Eigen::Index axis = 0;
    box.sizes().maxCoeff(&axis);
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(entries.begin() + begin, entries.begin() + mid, entries.begin() + end,
                     [axis](const Entry& a, const Entry& b) { return a.point[axis] < b.point[axis]; });
    return mid;
}

uint32_t KdTree::build(std::vector<Entry>& entries, uint32_t begin, uint32_t end, uint32_t id)
{
    const uint32_t mid = split(entries, begin, end, id);
    if (mid == end) return id + 1;
    // Preorder: the left subtree right after its parent, the right one after that.
    const uint32_t right = build(entries, begin, mid, id + 1);
    nodes_[id].left = id + 1;
    nodes_[id].right = right;
    return build(entries, mid, end, right);
}

template <class Visit>
void KdTree::visit_within(const Vec3& centre, double radius, Visit&& visit) const
{
    if (nodes_.empty()) return;
    const double r2 = radius * radius;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.box.squaredExteriorDistance(centre) > r2) continue;
        if (node.left == 0) {
            for (uint32_t i = node.begin; i < node.end; ++i)
                if ((points_[i] - centre).squaredNorm() <= r2 && !visit(index_[i])) return;
            continue;
        }
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
}

void KdTree::within(const Vec3& centre, double radius, std::vector<uint32_t>& out) const
{
    visit_within(centre, radius, [&](uint32_t index) {
        out.push_back(index);
        return true;
    });
}

bool KdTree::more_than(const Vec3& centre, double radius, size_t limit) const
{
    size_t count = 0;
    visit_within(centre, radius, [&](uint32_t) { return ++count <= limit; });
    return count > limit;
}

}  // namespace contour::model_detail
