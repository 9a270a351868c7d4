#include "contour/demo/outline_filter.hpp"

#include <algorithm>
#include <cmath>

namespace contour::demo {
namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * d)).norm();
}

double distance_to_polygon(const Vec2& p, const std::vector<Vec2>& polygon)
{
    double best = INFINITY;
    for (size_t k = 0; k < polygon.size(); ++k)
        best = std::min(best, distance_to_segment(p, polygon[k], polygon[(k + 1) % polygon.size()]));
    return best;
}

// A contact traced on past its junction with the outline carries a piece of
// outline at its end: cut it back to the junction, the last vertex on the outline.
void trim_outline_ends(Polyline3& line, const georef::SketchFrame& frame, const std::vector<Vec2>& pegs,
                       double tolerance)
{
    if (pegs.size() < 2) return;
    const auto off_outline = [&](const Vec3& p) { return distance_to_polygon(frame.to_sketch(p), pegs) > tolerance; };
    const auto first = std::find_if(line.points.begin(), line.points.end(), off_outline);
    if (first == line.points.end()) return;
    const auto last = std::find_if(line.points.rbegin(), line.points.rend(), off_outline).base();
    const auto from = first == line.points.begin() ? first : first - 1;
    const auto to = last == line.points.end() ? last : last + 1;
    line.points = std::vector<Vec3>(from, to);
}

}  // namespace

FilteredLines keep_contacts(std::span<const Polyline3> lines, const georef::SketchDescription& sketch,
                            const georef::GeorefResult& placement, const OutlineFilterOptions& options)
{
    std::vector<Vec2> pegs;
    for (const georef::SurveyedPoint& p : sketch.control_points) pegs.push_back(placement.frame.to_sketch(p.grid));
    FilteredLines out;
    for (const Polyline3& line : lines) {
        const double length = line.length();
        if (length < options.min_contact_length_m) {
            ++out.stubs;
            continue;
        }
        // Length-weighted: each segment counts as on the outline when both ends are.
        double on_outline = 0.0;
        const size_t n = line.points.size();
        for (size_t k = 0; k < line.segment_count(); ++k) {
            const Vec3& a = line.points[k];
            const Vec3& b = line.points[(k + 1) % n];
            if (pegs.size() >= 2 && distance_to_polygon(placement.frame.to_sketch(a), pegs) <= options.tolerance_m &&
                distance_to_polygon(placement.frame.to_sketch(b), pegs) <= options.tolerance_m)
                on_outline += (b - a).norm();
        }
        if (on_outline >= options.outline_share * length) {
            ++out.outline;
            continue;
        }
        Polyline3 contact = line;
        contact.kind = LineKind::contact;
        if (!contact.closed) trim_outline_ends(contact, placement.frame, pegs, options.tolerance_m);
        // A loop traced from a junction back to it: closed, each vertex once (as P.csv requires).
        if (!contact.closed && contact.points.size() >= 4 && contact.points.front() == contact.points.back()) {
            contact.points.pop_back();
            contact.closed = true;
        }
        if (contact.length() < options.min_contact_length_m ||
            (!contact.closed && contact.points.front() == contact.points.back())) {
            ++out.stubs;
            continue;
        }
        out.contacts.push_back(std::move(contact));
    }
    return out;
}

}  // namespace contour::demo
