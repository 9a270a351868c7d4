// Scoring vectorized polylines against a simulated sketch (see score.hpp).
#include "contour/sketchsim/score.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace contour::sketchsim {
namespace {

struct Segment {
    Vec2 a, b;
    int32_t line;
};

// Segments bucketed on a square grid, for exact nearest distances.
class SegmentGrid {
public:
    SegmentGrid(const std::vector<Polyline2>& lines, double cell) : cell_(cell)
    {
        for (size_t l = 0; l < lines.size(); ++l) {
            const auto& p = lines[l].points;
            const size_t n = p.size();
            for (size_t i = 0; i + 1 < n + (lines[l].closed ? 1 : 0); ++i)
                add({p[i], p[(i + 1) % n], static_cast<int32_t>(l)});
            if (n == 1) add({p[0], p[0], static_cast<int32_t>(l)});
        }
    }

    // Distance to the nearest segment, searched up to `radius` (beyond: radius).
    double distance(const Vec2& q, double radius) const
    {
        double best = radius;
        const int r = static_cast<int>(std::ceil(radius / cell_));
        const int cx = key_of(q.x()), cy = key_of(q.y());
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                const auto it = cells_.find(pack(cx + dx, cy + dy));
                if (it == cells_.end()) continue;
                for (const size_t s : it->second) best = std::min(best, to_segment(q, segments_[s]));
            }
        return best;
    }

private:
    static double to_segment(const Vec2& p, const Segment& s)
    {
        const Vec2 ab = s.b - s.a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        return (p - (s.a + t * ab)).norm();
    }
    int key_of(double v) const { return static_cast<int>(std::floor(v / cell_)); }
    static int64_t pack(int x, int y) { return (static_cast<int64_t>(x) << 32) ^ static_cast<uint32_t>(y); }
    void add(const Segment& s)
    {
        const size_t index = segments_.size();
        segments_.push_back(s);
        const int x0 = key_of(std::min(s.a.x(), s.b.x())), x1 = key_of(std::max(s.a.x(), s.b.x()));
        const int y0 = key_of(std::min(s.a.y(), s.b.y())), y1 = key_of(std::max(s.a.y(), s.b.y()));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) cells_[pack(x, y)].push_back(index);
    }

    double cell_;
    std::vector<Segment> segments_;
    std::unordered_map<int64_t, std::vector<size_t>> cells_;
};

template <class Visit>
void sample(const Polyline2& line, double step, Visit&& visit)
{
    const auto& p = line.points;
    const size_t n = p.size();
    if (n == 1) visit(p[0]);
    for (size_t i = 0; i + 1 < n + (line.closed ? 1 : 0); ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % n];
        const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
        for (int j = 0; j < k; ++j) visit(a + (b - a) * (static_cast<double>(j) / k));
    }
    if (!line.closed && n > 1) visit(p.back());
}

struct LineMatch {
    double within = 0, total = 0, hausdorff = 0;
};

LineMatch match(const Polyline2& line, const SegmentGrid& other, double tolerance)
{
    constexpr double kCap = 50.0;
    LineMatch m;
    sample(line, 0.5, [&](const Vec2& q) {
        const double d = other.distance(q, kCap);
        m.total += 1;
        m.within += d <= tolerance;
        m.hausdorff = std::max(m.hausdorff, d);
    });
    return m;
}

bool inside(const std::array<Vec2, 4>& quad, const Vec2& p)
{
    for (size_t k = 0; k < 4; ++k) {
        const Vec2 a = quad[k], b = quad[(k + 1) % 4];
        if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() < 0) return false;
    }
    return true;
}

}  // namespace

SketchScore score_sketch(const SimulatedSketch& truth, const std::vector<Polyline2>& found,
                         const std::vector<TextRegion>& text, double tolerance)
{
    const SegmentGrid truth_grid(truth.lines, 16.0), found_grid(found, 16.0);
    SketchScore s;
    s.true_lines = static_cast<int32_t>(truth.lines.size());
    s.found_lines = static_cast<int32_t>(found.size());
    double true_within = 0, true_total = 0, found_within = 0, found_total = 0;
    std::vector<double> hausdorff;
    for (const Polyline2& line : truth.lines) {
        const LineMatch m = match(line, found_grid, tolerance);
        true_within += m.within;
        true_total += m.total;
        s.matched_true += m.within >= 0.95 * m.total;
        hausdorff.push_back(m.hausdorff);
    }
    for (const Polyline2& line : found) {
        const LineMatch m = match(line, truth_grid, tolerance);
        found_within += m.within;
        found_total += m.total;
        s.matched_found += m.within >= 0.95 * m.total;
    }
    s.true_length = true_total * 0.5;
    s.found_length = found_total * 0.5;
    s.recall = true_total > 0 ? true_within / true_total : 1.0;
    s.precision = found_total > 0 ? found_within / found_total : 1.0;
    if (!hausdorff.empty()) {
        std::sort(hausdorff.begin(), hausdorff.end());
        s.hausdorff_median = hausdorff[hausdorff.size() / 2];
        s.hausdorff_max = hausdorff.back();
    }
    s.labels = static_cast<int32_t>(truth.labels.size());
    for (const LabelBox& label : truth.labels) {
        const Vec2 centre = 0.25 * (label.corners[0] + label.corners[1] + label.corners[2] + label.corners[3]);
        s.labels_flagged +=
            std::any_of(text.begin(), text.end(), [&](const TextRegion& r) { return inside(r.corners, centre); });
    }
    return s;
}

std::string to_string(const SketchScore& s)
{
    char buffer[320];
    std::snprintf(buffer, sizeof buffer,
                  "precision %.4f recall %.4f | lines true %d found %d, matched true %d found %d | "
                  "hausdorff median %.2f max %.2f px | labels flagged %d/%d",
                  s.precision, s.recall, s.true_lines, s.found_lines, s.matched_true, s.matched_found,
                  s.hausdorff_median, s.hausdorff_max, s.labels_flagged, s.labels);
    return buffer;
}

}  // namespace contour::sketchsim
