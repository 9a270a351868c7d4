#include "kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace contour::model_detail {
namespace {

constexpr uint32_t kLeafSize = 8;

}  // namespace

KdTree::KdTree(std::span<const Vec3> points) : points_(points.begin(), points.end()), index_(points.size())
{
    std::iota(index_.begin(), index_.end(), 0u);
    if (points_.empty()) return;
    nodes_.reserve(2 * (points_.size() / kLeafSize + 1));
    build(0, static_cast<uint32_t>(points_.size()));
    // build() sorted index_ only; put the points in the same order for cache-friendly leaves.
    std::vector<Vec3> ordered(points_.size());
    for (size_t i = 0; i < index_.size(); ++i) ordered[i] = points[index_[i]];
    points_ = std::move(ordered);
}

uint32_t KdTree::build(uint32_t begin, uint32_t end)
{
    const auto id = static_cast<uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box;
    for (uint32_t i = begin; i < end; ++i) box.extend(points_[index_[i]]);
    nodes_[id].box = box;
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    if (end - begin <= kLeafSize) return id;

    Eigen::Index axis = 0;
    box.sizes().maxCoeff(&axis);
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(index_.begin() + begin, index_.begin() + mid, index_.begin() + end,
                     [&](uint32_t a, uint32_t b) { return points_[a][axis] < points_[b][axis]; });
    const uint32_t left = build(begin, mid);
    const uint32_t right = build(mid, end);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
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
