#include "ball_sums.hpp"

#include <algorithm>

namespace contour::normals {

namespace {

// A box counts as wholly inside only with this much to spare, so that
// rounding can never admit a point that the exact per-point test refuses.
constexpr double kInsideMargin = 1.0 - 1e-12;
constexpr int32_t kLeafSize = 8;

double farthest_squared(const Eigen::AlignedBox3d& box, const Vec3& p)
{
    return (box.min() - p).cwiseAbs().cwiseMax((box.max() - p).cwiseAbs()).squaredNorm();
}

}  // namespace

BallSums::BallSums(const std::vector<WorkingPolyline>& polylines)
{
    for (const WorkingPolyline& w : polylines) points_.insert(points_.end(), w.points.begin(), w.points.end());
    if (points_.empty()) return;
    Eigen::AlignedBox3d all;
    for (const Vec3& q : points_) all.extend(q);
    origin_ = all.center();
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    build(0, static_cast<int32_t>(points_.size()));
}

// Splits at the median of the longest side; children are built before their
// sums are read, so a node's sum is the sum of its two children.
int32_t BallSums::build(int32_t begin, int32_t end)
{
    const auto index = static_cast<int32_t>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box;
    for (int32_t i = begin; i < end; ++i) box.extend(points_[static_cast<size_t>(i)]);
    Node node;
    node.box = box;
    node.begin = begin;
    node.end = end;
    if (end - begin <= kLeafSize) {
        for (int32_t i = begin; i < end; ++i) node.sum += points_[static_cast<size_t>(i)] - origin_;
    } else {
        int axis = 0;
        box.diagonal().maxCoeff(&axis);
        const int32_t middle = begin + (end - begin) / 2;
        std::nth_element(points_.begin() + begin, points_.begin() + middle, points_.begin() + end,
                         [axis](const Vec3& a, const Vec3& b) { return a[axis] < b[axis]; });
        node.left = build(begin, middle);
        node.right = build(middle, end);
        node.sum = nodes_[static_cast<size_t>(node.left)].sum + nodes_[static_cast<size_t>(node.right)].sum;
    }
    nodes_[static_cast<size_t>(index)] = node;
    return index;
}

BallSum BallSums::within(const Vec3& centre, double radius) const
{
    BallSum out;
    if (nodes_.empty() || !(radius >= 0.0)) return out;
    const double r2 = radius * radius;
    int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[static_cast<size_t>(stack[--top])];
        if (n.box.squaredExteriorDistance(centre) > r2) continue;
        if (farthest_squared(n.box, centre) <= r2 * kInsideMargin) {
            out.sum += n.sum;
            out.count += n.end - n.begin;
        } else if (n.left < 0) {
            for (int32_t i = n.begin; i < n.end; ++i) {
                const Vec3& q = points_[static_cast<size_t>(i)];
                if ((q - centre).squaredNorm() <= r2) {
                    out.sum += q - origin_;
                    ++out.count;
                }
            }
        } else {
            stack[top++] = n.left;
            stack[top++] = n.right;
        }
    }
    out.sum += static_cast<double>(out.count) * origin_;
    return out;
}

Vec3 BallMeans::mean_within(const BallSums& sums, const Vec3& centre, double radius, const Vec3& empty)
{
    const Key key{centre.x(), centre.y(), centre.z(), radius};
    const auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    const BallSum near = sums.within(centre, radius);
    const Vec3 mean = near.count > 0 ? Vec3(near.sum / static_cast<double>(near.count)) : empty;
    memo_.emplace(key, mean);
    return mean;
}

}  // namespace contour::normals
