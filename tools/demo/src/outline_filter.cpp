#include "contour/demo/outline_filter.hpp"

#include "contour/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace contour::demo {
namespace {

double distance_to_polygon(const Vec2& p, const std::vector<Vec2>& polygon)
{
    double best = INFINITY;
    for (size_t k = 0; k < polygon.size(); ++k)
        best = std::min(best, distance_to_segment(p, polygon[k], polygon[(k + 1) % polygon.size()]));
    return best;
}

// The length of the segment a-b (sketch metres) that lies within `tolerance`
// of the polygon, measured on pieces of half the tolerance: a chord across a
// corner has both ends on the outline but its middle is off it.
double length_on_polygon(const Vec2& a, const Vec2& b, const std::vector<Vec2>& polygon, double tolerance)
{
    const double length = (b - a).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / (0.5 * tolerance))));
    double on = 0.0;
    for (int k = 0; k < pieces; ++k) {
        const Vec2 middle = a + ((k + 0.5) / pieces) * (b - a);
        if (distance_to_polygon(middle, polygon) <= tolerance) on += length / pieces;
    }
    return on;
}

// A contact traced on past its junction with the outline carries a piece of
// outline at its end: cut it back to the junction, the last vertex on the outline.
// Then an end segment shorter than `hook` goes too: where the stroke merged with
// the outline's it bends along it, and that hook would turn the end's normal.
void trim_outline_ends(Polyline3& line, const georef::SketchFrame& frame, const std::vector<Vec2>& pegs,
                       double tolerance, double hook)
{
    if (pegs.size() < 2) return;
    const auto off_outline = [&](const Vec3& p) { return distance_to_polygon(frame.to_sketch(p), pegs) > tolerance; };
    auto from = line.points.begin(), to = line.points.end();
    const auto first_off = std::find_if(line.points.begin(), line.points.end(), off_outline);
    if (first_off != line.points.end()) {  // else every vertex is near it: an arc across a corner
        from = first_off == line.points.begin() ? first_off : first_off - 1;
        const auto after_last_off = std::find_if(line.points.rbegin(), line.points.rend(), off_outline).base();
        to = after_last_off == line.points.end() ? after_last_off : after_last_off + 1;
    }
    if (to - from > 2 && (from[1] - from[0]).norm() < hook) ++from;
    if (to - from > 2 && (to[-1] - to[-2]).norm() < hook) --to;
    line.points = std::vector<Vec3>(from, to);
}

double length_on_outline(const Polyline3& line, const georef::SketchFrame& frame, const std::vector<Vec2>& pegs,
                         double tolerance)
{
    double on = 0.0;
    const size_t n = line.points.size();
    for (size_t k = 0; pegs.size() >= 2 && k < line.segment_count(); ++k)
        on += length_on_polygon(frame.to_sketch(line.points[k]), frame.to_sketch(line.points[(k + 1) % n]), pegs,
                                tolerance);
    return on;
}

// Twice the farthest vertex from the pegs' polygon of the lines that follow it
// all along at the loosest tolerance: the drawn and traced outline's own scatter.
double measured_tolerance(std::span<const Polyline3> lines, const georef::SketchFrame& frame,
                          const std::vector<Vec2>& pegs, const OutlineFilterOptions& options)
{
    double deviation = -1.0;
    for (const Polyline3& line : lines) {
        const double length = line.length();
        if (length < options.min_outline_sample_m ||
            length_on_outline(line, frame, pegs, options.max_tolerance_m) < 0.99 * length)
            continue;
        for (const Vec3& p : line.points)
            deviation = std::max(deviation, distance_to_polygon(frame.to_sketch(p), pegs));
    }
    if (deviation < 0.0) return options.max_tolerance_m;
    return std::clamp(2.0 * deviation, options.min_tolerance_m, options.max_tolerance_m);
}

}  // namespace

FilteredLines keep_contacts(std::span<const Polyline3> lines, const georef::SketchDescription& sketch,
                            const georef::GeorefResult& placement, const OutlineFilterOptions& options)
{
    std::vector<Vec2> pegs;
    for (const georef::SurveyedPoint& p : sketch.control_points) pegs.push_back(placement.frame.to_sketch(p.grid));
    FilteredLines out;
    out.tolerance_m = measured_tolerance(lines, placement.frame, pegs, options);
    for (const Polyline3& line : lines) {
        const double length = line.length();
        if (length < options.min_contact_length_m) {
            ++out.stubs;
            continue;
        }
        if (length_on_outline(line, placement.frame, pegs, out.tolerance_m) >= options.outline_share * length) {
            ++out.outline;
            continue;
        }
        Polyline3 contact = line;
        contact.kind = LineKind::contact;
        if (!contact.closed) trim_outline_ends(contact, placement.frame, pegs, out.tolerance_m, options.max_hook_m);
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
