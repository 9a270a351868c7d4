#include "segment_pairs.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace contour::normals {
namespace {

// Segments per leaf: fewer levels to build and walk against a few more
// segment tests at the leaves (8 measured best of 4, 8 and 16 on 100 000 nodes).
constexpr int32_t kLeafSegments = 8;
// Up to this many points in a pair of polylines, one pass over each beats
// building and walking their trees (instruction counts on crossing sections:
// ahead at the paper's size, far behind for 2000-point sections)...
constexpr size_t kScanPoints = 256;
// ...unless more candidate pairs than this remain to be tested one by one.
constexpr size_t kScanPairs = 256;

struct TreeNode {
    Eigen::AlignedBox3d box;
    int32_t begin = 0, end = 0;  // global segment numbers
    int32_t right = -1;          // -1 for a leaf; the left child is the next node
};

// The points within half_width of the plane normal . x = offset.
struct Slab {
    Vec3 normal = Vec3::UnitZ();
    Vec3 normal_abs = Vec3::UnitZ();
    double offset = 0.0;
    double half_width = 0.0;
};

// Whether a box (or its projection onto the slab's normal) meets the slab.
bool meets(const Eigen::AlignedBox3d& box, const Slab& slab)
{
    const Vec3 centre = box.center();
    const Vec3 half = 0.5 * box.sizes();
    return std::abs(slab.normal.dot(centre) - slab.offset) <= half.dot(slab.normal_abs) + slab.half_width;
}

// What the pair search keeps of a polyline: its box, its slab, and its
// longest segment a hair longer (no two consecutive heights above any plane
// differ by more, rounding included). One pass over the points for all three.
struct PolylineBounds {
    Eigen::AlignedBox3d box;
    Slab slab;
    double step = 0.0;
};

PolylineBounds bounds_of(const WorkingPolyline& w, double tolerance)
{
    PolylineBounds b;
    Slab& slab = b.slab;
    slab.normal = w.plane_normal;
    slab.normal_abs = w.plane_normal.cwiseAbs();
    double sum = 0.0;
    double lowest = std::numeric_limits<double>::infinity();
    double highest = -lowest;
    double longest = 0.0;
    const Vec3* previous = &w.points.back();
    for (const Vec3& p : w.points) {
        b.box.extend(p);
        const double h = slab.normal.dot(p);
        sum += h;
        lowest = std::min(lowest, h);
        highest = std::max(highest, h);
        longest = std::max(longest, (p - *previous).squaredNorm());
        previous = &p;
    }
    const double largest = std::max(std::abs(lowest), std::abs(highest));
    if (!w.closed) {  // the wrap from the last point to the first is no segment
        longest = 0.0;
        for (size_t v = 1; v < w.points.size(); ++v)
            longest = std::max(longest, (w.points[v] - w.points[v - 1]).squaredNorm());
    }
    slab.offset = sum / static_cast<double>(w.points.size());
    // Rounded subtraction is monotonic: the extreme heights give the largest
    // |h - offset| that a second pass over the points would find.
    const double spread = std::max(highest - slab.offset, slab.offset - lowest);
    // A point of the polyline lies within `spread` of the plane, so a segment
    // within the tolerance of it lies within spread + tolerance; the slack
    // covers the rounding of the projections (points are near the origin).
    slab.half_width = spread + tolerance + 1e-9 * (largest + tolerance);
    const double scale = std::max(b.box.min().cwiseAbs().maxCoeff(), b.box.max().cwiseAbs().maxCoeff());
    b.step = std::sqrt(longest) * (1.0 + 1e-9) + 1e-9 * scale;
    return b;
}

class SegmentForest {
public:
    SegmentForest(const std::vector<WorkingPolyline>& lines, double tolerance)
        : lines_(lines), first_(first_segments(lines)), pad_(0.5 * tolerance), roots_(lines.size(), -1)
    {
        polyline_boxes_.reserve(lines.size());
        slabs_.reserve(lines.size());
        steps_.reserve(lines.size());
        // The scans' lists hold at most one polyline's segments: sized once.
        size_t most = 0;
        for (size_t l = 0; l < lines.size(); ++l) most = std::max(most, static_cast<size_t>(first_[l + 1] - first_[l]));
        near_a_.reserve(most);
        near_b_.reserve(most);
        boxes_b_.reserve(most);
        for (const WorkingPolyline& w : lines) {
            PolylineBounds b = bounds_of(w, tolerance);
            b.box.min().array() -= pad_;
            b.box.max().array() += pad_;
            polyline_boxes_.push_back(b.box);
            slabs_.push_back(b.slab);
            steps_.push_back(b.step);
        }
    }

    const Eigen::AlignedBox3d& box_of_polyline(size_t l) const { return polyline_boxes_[l]; }

    // Appends the candidate pairs between polylines a < b: the segments of
    // each in the other's slab (a section crosses another's plane in a few
    // places), those few tested against each other. When the slabs keep too
    // many, as coplanar or curved lines make them, the two trees are walked
    // together instead.
    void pair_up(size_t a, size_t b, std::vector<std::pair<int32_t, int32_t>>& out)
    {
        if (lines_[a].points.size() + lines_[b].points.size() <= kScanPoints) {
            near_slab(b, a, near_a_);
            near_slab(a, b, near_b_);
        } else {
            near_slab_in_tree(b, a, near_a_);
            near_slab_in_tree(a, b, near_b_);
        }
        if (near_a_.size() * near_b_.size() <= kScanPairs) pair_near(a, b, out);
        else walk(a, b, out);
    }

private:
    void pair_near(size_t a, size_t b, std::vector<std::pair<int32_t, int32_t>>& out)
    {
        boxes_b_.clear();
        for (int32_t j : near_b_) boxes_b_.push_back(segment_box(b, j));
        for (int32_t i : near_a_) {
            const Eigen::AlignedBox3d bi = segment_box(a, i);
            for (size_t k = 0; k < near_b_.size(); ++k)
                if (bi.intersects(boxes_b_[k])) out.emplace_back(i, near_b_[k]);
        }
    }

    // The segments of polyline `line` (global numbers) that come within the
    // slab of polyline `other`.
    void near_slab(size_t other, size_t line, std::vector<int32_t>& near) const
    {
        const Slab& slab = slabs_[other];
        const WorkingPolyline& w = lines_[line];
        near.clear();
        // Heights above the other's plane, each point's once: a segment is
        // near when its two heights straddle or touch the slab.
        const double nx = slab.normal.x(), ny = slab.normal.y(), nz = slab.normal.z();
        const double offset = slab.offset, half = slab.half_width;
        auto height = [&](const Vec3& p) { return nx * p.x() + ny * p.y() + nz * p.z() - offset; };
        const Vec3* points = w.points.data();
        const size_t n = w.points.size();
        const size_t segments = w.closed ? n : n - 1;
        const int32_t first = first_[line];
        // Heights change by at most one step a segment, so from a point
        // well outside the slab the next segments that could reach it are
        // skipped unread: sections cross a plane in a few places.
        const double steps_per_metre = 1.0 / steps_[line];
        size_t s = 0;
        double previous = height(points[0]);
        while (s < segments) {
            const double outside = std::abs(previous) - half;
            if (outside > 0.0) {
                const auto skip = static_cast<size_t>(outside * steps_per_metre);
                if (skip > 0) {  // segments s .. s + skip - 1 end outside too
                    s += skip;
                    if (s >= segments) break;
                    previous = height(points[s]);
                    continue;
                }
            }
            const double next = height(points[s + 1 < n ? s + 1 : 0]);
            if (std::min(previous, next) <= half && std::max(previous, next) >= -half)
                near.push_back(first + static_cast<int32_t>(s));
            previous = next;
            ++s;
        }
    }

    // The same for a long polyline, from its tree: only the parts of it in
    // the other's box and slab are visited.
    void near_slab_in_tree(size_t other, size_t line, std::vector<int32_t>& near)
    {
        const Slab& slab = slabs_[other];
        const Eigen::AlignedBox3d& box = polyline_boxes_[other];
        near.clear();
        single_.clear();
        single_.push_back(root(line));
        while (!single_.empty()) {
            const int32_t index = single_.back();
            single_.pop_back();
            const TreeNode& node = nodes_[static_cast<size_t>(index)];
            if (!node.box.intersects(box) || !meets(node.box, slab)) continue;
            if (node.right >= 0) {
                single_.push_back(node.right);
                single_.push_back(index + 1);
                continue;
            }
            for (int32_t i = node.begin; i < node.end; ++i) {
                const Eigen::AlignedBox3d bi = segment_box(line, i);
                if (bi.intersects(box) && meets(bi, slab)) near.push_back(i);
            }
        }
    }

    // Many segments in each other's slab: the two box trees walked together.
    void walk(size_t a, size_t b, std::vector<std::pair<int32_t, int32_t>>& out)
    {
        const Slab& slab_a = slabs_[a];
        const Slab& slab_b = slabs_[b];
        stack_.clear();
        stack_.emplace_back(root(a), root(b));
        while (!stack_.empty()) {
            const auto [na, nb] = stack_.back();
            stack_.pop_back();
            const TreeNode& x = nodes_[static_cast<size_t>(na)];
            const TreeNode& y = nodes_[static_cast<size_t>(nb)];
            if (!x.box.intersects(y.box) || !meets(x.box, slab_b) || !meets(y.box, slab_a)) continue;
            const bool x_leaf = x.right < 0;
            const bool y_leaf = y.right < 0;
            if (x_leaf && y_leaf) {
                for (int32_t i = x.begin; i < x.end; ++i) {
                    const Eigen::AlignedBox3d bi = segment_box(a, i);
                    if (!meets(bi, slab_b)) continue;
                    for (int32_t j = y.begin; j < y.end; ++j) {
                        const Eigen::AlignedBox3d bj = segment_box(b, j);
                        if (bi.intersects(bj) && meets(bj, slab_a)) out.emplace_back(i, j);
                    }
                }
            } else if (y_leaf || (!x_leaf && x.end - x.begin >= y.end - y.begin)) {
                stack_.emplace_back(na + 1, nb);
                stack_.emplace_back(x.right, nb);
            } else {
                stack_.emplace_back(na, nb + 1);
                stack_.emplace_back(na, y.right);
            }
        }
    }

    // The box of a segment (global number) of polyline l, grown by half the tolerance.
    Eigen::AlignedBox3d segment_box(size_t l, int32_t global) const
    {
        const WorkingPolyline& w = lines_[l];
        const int32_t s = global - first_[l];
        Eigen::AlignedBox3d box(w.segment_start(s));
        box.extend(w.segment_end(s));
        box.min().array() -= pad_;
        box.max().array() += pad_;
        return box;
    }

    // The box tree of a polyline, built when a walk first needs it.
    int32_t root(size_t l)
    {
        if (roots_[l] < 0) roots_[l] = build(lines_[l], first_[l], first_[l], first_[l + 1]);
        return roots_[l];
    }

    // Halves the range: consecutive segments of a polyline stay together, so
    // the boxes are tight without any sorting. A leaf's box is that of its
    // segments' end points, grown by half the tolerance. Returns the node's index.
    int32_t build(const WorkingPolyline& w, int32_t first, int32_t begin, int32_t end)
    {
        const auto index = static_cast<int32_t>(nodes_.size());
        nodes_.emplace_back();
        TreeNode node;
        node.begin = begin;
        node.end = end;
        if (end - begin <= kLeafSegments) {
            node.box.extend(w.segment_start(begin - first));
            for (int32_t i = begin; i < end; ++i) node.box.extend(w.segment_end(i - first));
            node.box.min().array() -= pad_;
            node.box.max().array() += pad_;
        } else {
            const int32_t middle = begin + (end - begin) / 2;
            build(w, first, begin, middle);  // at index + 1
            node.right = build(w, first, middle, end);
            node.box = nodes_[static_cast<size_t>(index) + 1].box.merged(nodes_[static_cast<size_t>(node.right)].box);
        }
        nodes_[static_cast<size_t>(index)] = node;
        return index;
    }

    const std::vector<WorkingPolyline>& lines_;
    std::vector<int32_t> first_;
    double pad_;
    std::vector<Eigen::AlignedBox3d> boxes_b_;
    std::vector<Eigen::AlignedBox3d> polyline_boxes_;
    std::vector<Slab> slabs_;
    std::vector<double> steps_;  // per polyline: PolylineBounds::step
    std::vector<int32_t> roots_;  // -1 until built
    std::vector<TreeNode> nodes_;
    std::vector<std::pair<int32_t, int32_t>> stack_;
    std::vector<int32_t> single_;
    std::vector<int32_t> near_a_, near_b_;
};

}  // namespace

std::vector<int32_t> first_segments(const std::vector<WorkingPolyline>& lines)
{
    std::vector<int32_t> first(lines.size() + 1, 0);
    for (size_t l = 0; l < lines.size(); ++l) first[l + 1] = first[l] + lines[l].segment_count();
    return first;
}

std::vector<std::pair<int32_t, int32_t>> candidate_segment_pairs(const std::vector<WorkingPolyline>& lines,
                                                                 double tolerance)
{
    std::vector<std::pair<int32_t, int32_t>> out;
    if (lines.size() < 2) return out;
    SegmentForest forest(lines, tolerance);
    // Polylines whose boxes overlap, by a sweep along x: a mine's many short
    // arcs in far-apart clusters never meet most of the others.
    std::vector<int32_t> by_x(lines.size());
    std::iota(by_x.begin(), by_x.end(), 0);
    std::sort(by_x.begin(), by_x.end(), [&](int32_t a, int32_t b) {
        const double xa = forest.box_of_polyline(static_cast<size_t>(a)).min().x();
        const double xb = forest.box_of_polyline(static_cast<size_t>(b)).min().x();
        return xa < xb || (xa == xb && a < b);
    });
    for (size_t k = 0; k < by_x.size(); ++k) {
        const auto a = static_cast<size_t>(by_x[k]);
        const Eigen::AlignedBox3d& box_a = forest.box_of_polyline(a);
        for (size_t m = k + 1; m < by_x.size(); ++m) {
            const auto b = static_cast<size_t>(by_x[m]);
            const Eigen::AlignedBox3d& box_b = forest.box_of_polyline(b);
            if (box_b.min().x() > box_a.max().x()) break;
            if (!box_a.intersects(box_b)) continue;
            forest.pair_up(std::min(a, b), std::max(a, b), out);
        }
    }
    return out;
}

}  // namespace contour::normals
