#include "ball_sums.hpp"

#include <algorithm>

namespace contour::normals {

namespace {

// A box counts as wholly inside only with this much to spare, so that
// rounding can never admit a point that the exact per-point test refuses.
constexpr double kInsideMargin = 1.0 - 1e-12;
constexpr int32_t kLeafSize = 16;
// Up to this many points a scan per query costs less than building the tree
// (a network asks a handful of balls per hundred nodes).
constexpr size_t kScanLimit = 4096;

double farthest_squared(const Eigen::AlignedBox3d& box, const Vec3& p)
{
    return (box.min() - p).cwiseAbs().cwiseMax((box.max() - p).cwiseAbs()).squaredNorm();
}

}  // namespace

BallSums::BallSums(const std::vector<WorkingPolyline>& polylines)
{
    for (const WorkingPolyline& w : polylines) points_.insert(points_.end(), w.points.begin(), w.points.end());
    if (points_.size() <= kScanLimit) return;
    Eigen::AlignedBox3d all;
    for (const Vec3& q : points_) all.extend(q);
    origin_ = all.center();
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    build(0, static_cast<int32_t>(points_.size()), all);
}

// Splits at the median along the longest side of `bounds` (the parent's
// bounds cut at its median: loose, but free). Children are built first, so a
// node's exact box and sum are merged from theirs; only leaves read points.
int32_t BallSums::build(int32_t begin, int32_t end, const Eigen::AlignedBox3d& bounds)
{
    const auto index = static_cast<int32_t>(nodes_.size());
    nodes_.emplace_back();
    Node node;
    node.begin = begin;
    node.end = end;
    if (end - begin <= kLeafSize) {
        for (int32_t i = begin; i < end; ++i) {
            node.box.extend(points_[static_cast<size_t>(i)]);
            node.sum += points_[static_cast<size_t>(i)] - origin_;
        }
    } else {
        int axis = 0;
        bounds.diagonal().maxCoeff(&axis);
        const int32_t middle = begin + (end - begin) / 2;
        std::nth_element(points_.begin() + begin, points_.begin() + middle, points_.begin() + end,
                         [axis](const Vec3& a, const Vec3& b) { return a[axis] < b[axis]; });
        const double cut = points_[static_cast<size_t>(middle)][axis];
        Eigen::AlignedBox3d low = bounds;
        Eigen::AlignedBox3d high = bounds;
        low.max()[axis] = cut;
        high.min()[axis] = cut;
        node.left = build(begin, middle, low);
        node.right = build(middle, end, high);
        const Node& l = nodes_[static_cast<size_t>(node.left)];
        const Node& r = nodes_[static_cast<size_t>(node.right)];
        node.box = l.box.merged(r.box);
        node.sum = l.sum + r.sum;
    }
    nodes_[static_cast<size_t>(index)] = node;
    return index;
}

BallSum BallSums::within(const Vec3& centre, double radius) const
{
    BallSum out;
    if (!(radius >= 0.0)) return out;
    const double r2 = radius * radius;
    if (nodes_.empty()) {
        for (const Vec3& q : points_)
            if ((q - centre).squaredNorm() <= r2) {
                out.sum += q;
                ++out.count;
            }
        return out;
    }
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
