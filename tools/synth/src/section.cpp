#include "contour/synth/section.hpp"

#include "bracketed_root.hpp"
#include "marching_squares.hpp"
#include "validation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace contour::synth {
namespace {

constexpr double kMaxGridNodes = 16777216.0;  // 2^24: about 130 MB of values and edges
constexpr double kOrthonormalTolerance = 1e-9;

Status check_plane(const SectionPlane& plane)
{
    const std::string context = "section plane '" + plane.name + "': ";
    if (!plane.origin.allFinite() || !plane.u.allFinite() || !plane.v.allFinite()) {
        return Status::error(Errc::invalid_argument, context + "origin, u and v must be finite");
    }
    if (std::abs(plane.u.norm() - 1.0) > kOrthonormalTolerance ||
        std::abs(plane.v.norm() - 1.0) > kOrthonormalTolerance ||
        std::abs(plane.u.dot(plane.v)) > kOrthonormalTolerance) {
        return Status::error(Errc::invalid_argument, context + "u and v must be orthonormal");
    }
    CT_RETURN_IF_ERROR(detail::require_positive(plane.half_u, "half_u").with_context(context));
    return detail::require_positive(plane.half_v, "half_v").with_context(context);
}

// Puts a chord point back on the zero set, searching across the chord within
// the grid step; keeps the nearer chain vertex if no sign change is found.
class ChainResampler {
public:
    ChainResampler(const detail::PlaneField& field, const detail::WindowGrid& grid, double grid_step,
                   double value_tolerance)
        : field_(field), grid_(grid), step_(grid_step), tolerance_(value_tolerance)
    {
    }

    std::vector<Vec2> resample(const detail::Chain& chain, double spacing) const
    {
        const std::vector<Vec2>& points = chain.points;
        const size_t segments = chain.closed ? points.size() : points.size() - 1;
        std::vector<double> arc(segments + 1, 0.0);
        for (size_t k = 0; k < segments; ++k) arc[k + 1] = arc[k] + (point(chain, k + 1) - points[k]).norm();
        const double length = arc.back();
        if (!(length > 0.0)) return {};

        const long pieces = std::max(chain.closed ? 3L : 1L, std::lround(length / spacing));
        const long count = chain.closed ? pieces : pieces + 1;
        std::vector<Vec2> out;
        out.reserve(static_cast<size_t>(count));
        size_t segment = 0;
        for (long k = 0; k < count; ++k) {
            if (k == 0 || (!chain.closed && k == pieces)) {
                out.push_back(k == 0 ? points.front() : points.back());  // exact crossings, on the border when open
                continue;
            }
            const double target = length * static_cast<double>(k) / static_cast<double>(pieces);
            while (segment + 1 < segments && arc[segment + 1] < target) ++segment;
            const Vec2 a = points[segment];
            const Vec2 b = point(chain, segment + 1);
            const double piece = arc[segment + 1] - arc[segment];
            const double fraction = piece > 0.0 ? std::clamp((target - arc[segment]) / piece, 0.0, 1.0) : 0.0;
            const Vec2 snapped = onto_zero_set(a + fraction * (b - a), b - a, fraction < 0.5 ? a : b);
            if ((snapped - out.back()).norm() > 0.0) out.push_back(snapped);
        }
        if (chain.closed && out.size() > 1 && out.back() == out.front()) out.pop_back();
        return out;
    }

private:
    static Vec2 point(const detail::Chain& chain, size_t k) { return chain.points[k % chain.points.size()]; }

    bool in_window(const Vec2& p) const { return std::abs(p.x()) <= grid_.half_u && std::abs(p.y()) <= grid_.half_v; }

    Vec2 onto_zero_set(const Vec2& chord_point, const Vec2& chord, const Vec2& fallback) const
    {
        const double value = field_(chord_point);
        if (std::abs(value) <= tolerance_) return chord_point;
        const double chord_length = chord.norm();
        if (!(chord_length > 0.0)) return fallback;
        const Vec2 across(-chord.y() / chord_length, chord.x() / chord_length);
        for (const double reach : {0.25 * step_, step_}) {
            for (const double side : {1.0, -1.0}) {
                const Vec2 far = chord_point + side * reach * across;
                const double far_value = field_(far);
                if ((far_value < 0.0) == (value < 0.0)) continue;
                const auto along = [&](double lambda) { return field_(chord_point + lambda * (far - chord_point)); };
                const double lambda = detail::illinois_root(along, value, far_value, tolerance_);
                Vec2 root = chord_point + lambda * (far - chord_point);
                if (in_window(root)) return root;
            }
        }
        return fallback;
    }

    const detail::PlaneField& field_;
    detail::WindowGrid grid_;
    double step_;
    double tolerance_;
};

}  // namespace

Result<std::vector<SampledPolyline>> slice_body(const Body& body, const SectionPlane& plane,
                                                const SliceOptions& options)
{
    CT_RETURN_IF_ERROR(check_plane(plane));
    CT_RETURN_IF_ERROR(detail::require_positive(options.spacing, "spacing"));

    // The grid resolves features down to the spacing; resampling then puts the
    // chords' points back on the surface, so a finer grid buys little.
    const double grid_step = options.spacing;
    const double cells_u = std::max(1.0, std::ceil(2.0 * plane.half_u / grid_step));
    const double cells_v = std::max(1.0, std::ceil(2.0 * plane.half_v / grid_step));
    if ((cells_u + 1.0) * (cells_v + 1.0) > kMaxGridNodes) {
        return Status::error(Errc::out_of_memory, "section plane '" + plane.name + "': a " +
                                                      std::to_string(2.0 * plane.half_u) + " x " +
                                                      std::to_string(2.0 * plane.half_v) + " m window at spacing " +
                                                      std::to_string(options.spacing) + " m exceeds 2^24 grid nodes");
    }
    const detail::WindowGrid grid{plane.half_u, plane.half_v, static_cast<int>(cells_u), static_cast<int>(cells_v)};
    const detail::PlaneField field = [&](const Vec2& st) { return body.value(plane.at(st.x(), st.y())); };
    const double tolerance = 1e-10 * body.bounds().diagonal().norm();

    const ChainResampler resampler(field, grid, std::min(2.0 * plane.half_u / cells_u, 2.0 * plane.half_v / cells_v),
                                   tolerance);
    std::vector<SampledPolyline> lines;
    int64_t next_id = options.first_id;
    for (const detail::Chain& chain : detail::trace_zero_set(field, grid, tolerance)) {
        const std::vector<Vec2> vertices = resampler.resample(chain, options.spacing);
        if (vertices.size() < (chain.closed ? 3u : 2u)) continue;
        SampledPolyline sampled;
        sampled.plane = plane;
        sampled.line.id = next_id++;
        sampled.line.closed = chain.closed;
        sampled.line.kind = LineKind::contact;
        sampled.line.provenance.sketch_id = options.sketch_id;
        sampled.line.provenance.station = options.station;
        sampled.line.points.reserve(vertices.size());
        sampled.true_normals.reserve(vertices.size());
        for (const Vec2& st : vertices) {
            const Vec3 point = plane.at(st.x(), st.y());
            sampled.line.points.push_back(point);
            sampled.true_normals.push_back(body.gradient(point).normalized());
        }
        lines.push_back(std::move(sampled));
    }
    return lines;
}

Result<std::vector<SampledPolyline>> slice_planes(const Body& body, std::span<const SectionPlane> planes,
                                                  const SliceOptions& options)
{
    std::vector<SampledPolyline> all;
    SliceOptions plane_options = options;
    for (size_t index = 0; index < planes.size(); ++index) {
        plane_options.sketch_id = static_cast<int64_t>(index);
        plane_options.station = planes[index].name;
        CT_ASSIGN_OR_RETURN(std::vector<SampledPolyline> lines, slice_body(body, planes[index], plane_options));
        plane_options.first_id += static_cast<int64_t>(lines.size());
        for (SampledPolyline& line : lines) all.push_back(std::move(line));
    }
    return all;
}

}  // namespace contour::synth
