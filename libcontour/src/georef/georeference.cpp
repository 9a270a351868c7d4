#include "contour/georef/georeference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace contour::georef {
namespace {

std::string point_label(const SurveyedPoint& p, size_t index)
{
    return "control point " + std::to_string(index + 1) + (p.name.empty() ? "" : " '" + p.name + "'");
}

Status check_on_plane(const SketchFrame& frame, const Vec3& grid, double max_off_plane, const std::string& label)
{
    if (!grid.allFinite() || grid.cwiseAbs().maxCoeff() > kMaxGridCoordinate)
        return Status::error(Errc::invalid_argument, label + " is not finite or beyond 1e9 m");
    const double off = frame.off_plane(grid);
    if (std::abs(off) > max_off_plane) {
        char text[160];
        std::snprintf(text, sizeof text,
                      " lies %.3f m off the sketch plane (limit %.3f m): a typo, or the wrong plane?", off,
                      max_off_plane);
        return Status::error(Errc::invalid_argument, label + text);
    }
    return Status::success();
}

struct Placement {
    ImageToSketch transform;
    std::vector<PointResidual> residuals;
    double rms = 0.0;
    int redundancy = 0;
};

Result<Placement> place(const SketchDescription& sketch, const SketchFrame& frame)
{
    Placement out;
    if (sketch.scale) {
        const ScalePlacement& scale = *sketch.scale;
        Vec2 st = scale.reference_st;
        if (scale.reference_grid) {
            CT_RETURN_IF_ERROR(
                check_on_plane(frame, *scale.reference_grid, sketch.max_off_plane, "the scale's reference point"));
            st = frame.to_sketch(*scale.reference_grid);
            out.residuals.push_back({"reference", 0.0, frame.off_plane(*scale.reference_grid)});
        }
        CT_ASSIGN_OR_RETURN(out.transform, scale_transform(scale.metres_per_pixel, scale.reference_pixel, st));
        return out;
    }
    std::vector<ControlPoint> points;
    for (size_t i = 0; i < sketch.control_points.size(); ++i) {
        const SurveyedPoint& p = sketch.control_points[i];
        CT_RETURN_IF_ERROR(check_on_plane(frame, p.grid, sketch.max_off_plane, point_label(p, i)));
        points.push_back({p.pixel, frame.to_sketch(p.grid)});
    }
    CT_ASSIGN_OR_RETURN(ImageFit fit, fit_image_to_sketch(points, sketch.fit));
    for (size_t i = 0; i < points.size(); ++i)
        out.residuals.push_back(
            {sketch.control_points[i].name, fit.residuals[i], frame.off_plane(sketch.control_points[i].grid)});
    out.transform = fit.transform;
    out.rms = fit.rms;
    out.redundancy = fit.redundancy;
    return out;
}

}  // namespace

Result<SketchFrame> sketch_frame(const SketchDescription& sketch)
{
    if (sketch.kind == SketchKind::plane)
        return plane_sketch_frame(sketch.plane_points[0], sketch.plane_points[1], sketch.plane_points[2]);
    return drift_sketch_frame(sketch.drift, sketch.kind, sketch.view);
}

Result<GeorefResult> place_sketch(const SketchDescription& sketch)
{
    if (sketch.scale.has_value() == !sketch.control_points.empty())
        return Status::error(Errc::invalid_argument, "a sketch is placed by either a scale or control points, not " +
                                                         std::string(sketch.scale ? "both" : "neither"));
    if (!std::isfinite(sketch.max_off_plane) || sketch.max_off_plane < 0.0)
        return Status::error(Errc::invalid_argument, "max_off_plane must be a non-negative number of metres");
    CT_ASSIGN_OR_RETURN(const SketchFrame frame, sketch_frame(sketch));
    CT_ASSIGN_OR_RETURN(Placement placement, place(sketch, frame));
    GeorefResult result;
    result.frame = frame;
    result.transform = placement.transform;
    result.residuals = std::move(placement.residuals);
    result.rms = placement.rms;
    result.redundancy = placement.redundancy;
    return result;
}

Result<std::vector<Polyline3>> map_lines(const SketchDescription& sketch, const GeorefResult& placement,
                                         std::span<const Polyline2> lines)
{
    std::vector<Polyline3> result;
    result.reserve(lines.size());
    const int64_t offset = sketch.polyline_id_offset;
    for (const Polyline2& line : lines) {
        if ((offset > 0 && line.id > std::numeric_limits<int64_t>::max() - offset) ||
            (offset < 0 && line.id < std::numeric_limits<int64_t>::min() - offset))
            return Status::error(Errc::invalid_argument, "polyline " + std::to_string(line.id) +
                                                             ": the id overflows with polyline_id_offset " +
                                                             std::to_string(offset));
        Polyline3 out;
        out.id = line.id + offset;
        out.closed = line.closed;
        out.kind = line.kind;
        out.provenance = {sketch.sketch_id, static_cast<int32_t>(sketch.kind), sketch.station};
        out.points.reserve(line.points.size());
        for (size_t i = 0; i < line.points.size(); ++i) {
            const Vec2& pixel = line.points[i];
            const std::string where = "polyline " + std::to_string(line.id) + " vertex " + std::to_string(i);
            if (!pixel.allFinite()) return Status::error(Errc::invalid_argument, where + " is not finite");
            Result<Vec2> st = placement.transform.apply(pixel);
            if (!st.ok()) return st.status().with_context(where);
            const Vec3 point = placement.frame.to_grid(*st);
            if (!point.allFinite())
                return Status::error(Errc::invalid_argument, where + " maps beyond the range of a double");
            out.points.push_back(point);
        }
        result.push_back(std::move(out));
    }
    return result;
}

Result<GeorefResult> georeference(const SketchDescription& sketch, std::span<const Polyline2> lines)
{
    CT_ASSIGN_OR_RETURN(GeorefResult result, place_sketch(sketch));
    CT_ASSIGN_OR_RETURN(result.polylines, map_lines(sketch, result, lines));
    return result;
}

size_t replace_sketch_lines(std::vector<Polyline3>& lines, int64_t sketch_id, std::span<const Polyline3> replacement)
{
    const auto removed = std::erase_if(lines, [&](const Polyline3& l) { return l.provenance.sketch_id == sketch_id; });
    lines.insert(lines.end(), replacement.begin(), replacement.end());
    return removed;
}

}  // namespace contour::georef
