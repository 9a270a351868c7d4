#include "ball_sums.hpp"

#include "spatial_grid.hpp"

#include <algorithm>

namespace contour::normals {

namespace {

// A box counts as wholly inside only with this much to spare, so that
// rounding can never admit a point that the exact per-point test refuses.
constexpr double kInsideMargin = 1.0 - 1e-12;
constexpr int32_t kLeafSize = 16;
// Up to this many points the tree keeps them in polyline order: runs of
// consecutive vertices have tight boxes, and sorting would cost more than it
// saves on the handful of balls a small network asks for.
constexpr size_t kPolylineOrderLimit = 4096;

// Spreads the low 8 bits of v to every third bit, for a Morton code. Eight
// bits an axis make 24-bit codes, sorted in two passes; below that cell size
// (1/256 of the data's extent) points stay in polyline order, where runs of
// consecutive vertices are tight anyway.
uint32_t spread_bits(uint32_t v)
{
    v &= 0xFF;
    v = (v | (v << 8)) & 0x0000F00F;
    v = (v | (v << 4)) & 0x000C30C3;
    v = (v | (v << 2)) & 0x00249249;
    return v;
}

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
    std::vector<uint64_t> codes;
    if (points_.size() > kPolylineOrderLimit) {
        // Points in Morton order (a radix sort, linear), so that splitting a
        // range splits space as a median split would, without a selection per node.
        const Vec3 scale = Vec3::Constant(255.0).cwiseQuotient(all.diagonal().cwiseMax(1e-300));
        std::vector<std::pair<uint64_t, int32_t>> order(points_.size());
        for (size_t i = 0; i < points_.size(); ++i) {
            const Vec3 q = (points_[i] - all.min()).cwiseProduct(scale);
            const uint64_t code = spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.x()))) |
                                  (spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.y()))) << 1) |
                                  (spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.z()))) << 2);
            order[i] = {code, static_cast<int32_t>(i)};
        }
        radix_sort_by_key(order, uint64_t{1} << 24);
        std::vector<Vec3> sorted(points_.size());
        codes.resize(points_.size());
        for (size_t i = 0; i < order.size(); ++i) {
            sorted[i] = points_[static_cast<size_t>(order[i].second)];
            codes[i] = order[i].first;
        }
        points_ = std::move(sorted);
    }
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    build(codes, 0, static_cast<int32_t>(points_.size()));
}

// Splits a Morton-ordered range where its highest differing code bit turns
// on: the halves are the two octree cells it spans, with tight, disjoint
// boxes. Equal codes, and points in polyline order (no codes), are halved. Children are built first, so a node's
// exact box and sum are merged from theirs; only leaves read points.
int32_t BallSums::build(const std::vector<uint64_t>& codes, int32_t begin, int32_t end)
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
        const uint64_t first = codes.empty() ? 0 : codes[static_cast<size_t>(begin)];
        const uint64_t last = codes.empty() ? 0 : codes[static_cast<size_t>(end) - 1];
        int32_t middle = begin + (end - begin) / 2;
        if (!codes.empty() && first != last) {
            const uint64_t bit = uint64_t{1} << (63 - __builtin_clzll(first ^ last));
            middle = static_cast<int32_t>(std::partition_point(codes.begin() + begin, codes.begin() + end,
                                                               [&](uint64_t c) { return (c & bit) == 0; }) -
                                          codes.begin());
        }
        node.left = build(codes, begin, middle);
        node.right = build(codes, middle, end);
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
    if (nodes_.empty()) return out;  // no points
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
