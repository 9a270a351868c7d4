#include "douglas_peucker.hpp"

#include "contour/geometry.hpp"

#include <cstdint>
#include <utility>

namespace contour::detail {
namespace {

// Marks the vertices to keep between first and last (both kept), iteratively
// so that a long traced curve cannot overflow the stack.
void mark(const std::vector<Vec2>& pts, size_t first, size_t last, double tolerance, std::vector<uint8_t>& keep)
{
    std::vector<std::pair<size_t, size_t>> todo = {{first, last}};
    while (!todo.empty()) {
        const auto [a, b] = todo.back();
        todo.pop_back();
        double worst = -1.0;
        size_t at = a;
        for (size_t i = a + 1; i < b; ++i) {
            const double d = distance_to_segment(pts[i], pts[a], pts[b]);
            if (d > worst) {
                worst = d;
                at = i;
            }
        }
        if (worst > tolerance) {
            keep[at] = 1;
            todo.push_back({a, at});
            todo.push_back({at, b});
        }
    }
}

}  // namespace

std::vector<Vec2> douglas_peucker(const std::vector<Vec2>& points, bool closed, double tolerance)
{
    if (points.size() < 3) return points;
    std::vector<uint8_t> keep(points.size(), 0);
    keep.front() = 1;
    if (!closed) {
        keep.back() = 1;
        mark(points, 0, points.size() - 1, tolerance, keep);
    } else {
        // A ring is split at its first point and the point farthest from it.
        size_t far = 0;
        for (size_t i = 1; i < points.size(); ++i)
            if ((points[i] - points[0]).squaredNorm() > (points[far] - points[0]).squaredNorm()) far = i;
        keep[far] = 1;
        mark(points, 0, far, tolerance, keep);
        std::vector<Vec2> tail(points.begin() + static_cast<ptrdiff_t>(far), points.end());
        tail.push_back(points.front());
        std::vector<uint8_t> keep_tail(tail.size(), 0);
        mark(tail, 0, tail.size() - 1, tolerance, keep_tail);
        for (size_t i = 1; i + 1 < tail.size(); ++i)
            if (keep_tail[i]) keep[far + i] = 1;
    }
    std::vector<Vec2> out;
    for (size_t i = 0; i < points.size(); ++i)
        if (keep[i]) out.push_back(points[i]);
    return out;
}

}  // namespace contour::detail
