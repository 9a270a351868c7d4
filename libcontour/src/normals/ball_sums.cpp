#include "ball_sums.hpp"

#include "spatial_grid.hpp"

#include <algorithm>

namespace contour::normals {

namespace {

// A box counts as wholly inside only with this much to spare, so that
// rounding can never admit a point that the exact per-point test refuses.
constexpr double kInsideMargin = 1.0 - 1e-12;
constexpr int32_t kRunLength = 16;
// Up to this many runs the tree keeps them in polyline order: sorting would
// cost more than it saves on the handful of balls a small network asks for.
constexpr size_t kPolylineOrderLimit = 256;

// Spreads the low 8 bits of v to every third bit, for a Morton code: 24-bit
// codes, sorted in two passes; runs in one cell (1/256 of the data's extent)
// keep polyline order.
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
    size_t count = 0;
    for (const WorkingPolyline& w : polylines) count += w.points.size();
    if (count == 0) return;
    points_.reserve(count);
    for (const WorkingPolyline& w : polylines) {
        const auto first = static_cast<int32_t>(points_.size());
        points_.insert(points_.end(), w.points.begin(), w.points.end());
        const auto end = static_cast<int32_t>(points_.size());
        for (int32_t begin = first; begin < end; begin += kRunLength) runs_.push_back({begin, std::min(end, begin + kRunLength)});
    }
    Eigen::AlignedBox3d all;
    for (const Vec3& q : points_) all.extend(q);
    origin_ = all.center();
    std::vector<uint64_t> codes;
    if (runs_.size() > kPolylineOrderLimit) {
        // Runs in Morton order of their centres (a radix sort, linear), so that
        // splitting a range splits space as a median split would.
        const Vec3 scale = Vec3::Constant(255.0).cwiseQuotient(all.diagonal().cwiseMax(1e-300));
        std::vector<std::pair<uint64_t, int32_t>> order(runs_.size());
        for (size_t r = 0; r < runs_.size(); ++r) {
            const Vec3 middle = points_[static_cast<size_t>(runs_[r].begin + runs_[r].end) / 2];
            const Vec3 q = (middle - all.min()).cwiseProduct(scale);
            const uint64_t code = spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.x()))) |
                                  (spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.y()))) << 1) |
                                  (spread_bits(static_cast<uint32_t>(static_cast<int32_t>(q.z()))) << 2);
            order[r] = {code, static_cast<int32_t>(r)};
        }
        radix_sort_by_key(order, uint64_t{1} << 24);
        std::vector<Run> sorted(runs_.size());
        codes.resize(runs_.size());
        for (size_t r = 0; r < order.size(); ++r) {
            sorted[r] = runs_[static_cast<size_t>(order[r].second)];
            codes[r] = order[r].first;
        }
        runs_ = std::move(sorted);
    }
    nodes_.reserve(2 * runs_.size());
    build(codes, 0, static_cast<int32_t>(runs_.size()));
}

// Splits a Morton-ordered range of runs where its highest differing code bit
// turns on: the halves are the two octree cells it spans. Equal codes, and
// runs in polyline order (no codes), are halved. Children are built first,
// so a node's box and sum are merged from theirs; only leaves read points.
int32_t BallSums::build(const std::vector<uint64_t>& codes, int32_t begin, int32_t end)
{
    const auto index = static_cast<int32_t>(nodes_.size());
    nodes_.emplace_back();
    Node node;
    if (end - begin == 1) {
        const Run& run = runs_[static_cast<size_t>(begin)];
        node.run = begin;
        node.count = run.end - run.begin;
        for (int32_t i = run.begin; i < run.end; ++i) {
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
        build(codes, begin, middle);  // at index + 1
        node.right = build(codes, middle, end);
        const Node& l = nodes_[static_cast<size_t>(index) + 1];
        const Node& r = nodes_[static_cast<size_t>(node.right)];
        node.box = l.box.merged(r.box);
        node.sum = l.sum + r.sum;
        node.count = l.count + r.count;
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
    int32_t stack[128];  // the tree is at most 24 octree levels plus halvings of equal codes deep
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int32_t index = stack[--top];
        const Node& n = nodes_[static_cast<size_t>(index)];
        if (n.box.squaredExteriorDistance(centre) > r2) continue;
        if (farthest_squared(n.box, centre) <= r2 * kInsideMargin) {
            out.sum += n.sum;
            out.count += n.count;
        } else if (n.run >= 0) {
            const Run& run = runs_[static_cast<size_t>(n.run)];
            for (int32_t i = run.begin; i < run.end; ++i) {
                const Vec3& q = points_[static_cast<size_t>(i)];
                if ((q - centre).squaredNorm() <= r2) {
                    out.sum += q - origin_;
                    ++out.count;
                }
            }
        } else {
            stack[top++] = n.right;
            stack[top++] = index + 1;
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
