#include "contour/demo/drift_sketch.hpp"

#include "contour/georef/sketch_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace contour::demo {
namespace {

georef::SketchKind sketch_kind_of(synth::DriftSurface surface)
{
    switch (surface) {
        case synth::DriftSurface::left_rib:
            return georef::SketchKind::left_rib;
        case synth::DriftSurface::right_rib:
            return georef::SketchKind::right_rib;
        case synth::DriftSurface::back:
            return georef::SketchKind::back;
        case synth::DriftSurface::face:
            return georef::SketchKind::face;
    }
    return georef::SketchKind::unknown;
}

// The drift's direction of advance: along the window for ribs and back, the
// plane's normal for a face (u = left, v = up, so u x v points ahead).
Vec3 advance_direction(const synth::DriftWindow& window)
{
    if (window.surface == synth::DriftSurface::face) return window.plane.normal();
    return window.plane.u;
}

// The floor centre-line point the window hangs from (synth::drift_windows places
// ribs at half the width and half the height, the back at the height, the face
// at half the height in front of this point by `face_distance`).
Vec3 station_point(const synth::DriftWindow& window, const synth::DriftLayout& layout, double face_distance)
{
    const Vec3 up = Vec3::UnitZ();
    const Vec3 along = advance_direction(window);
    const Vec3 left = up.cross(along);
    const Vec3& o = window.plane.origin;
    const double half_width = 0.5 * layout.drift_width, half_height = 0.5 * layout.drift_height;
    switch (window.surface) {
        case synth::DriftSurface::left_rib:
            return o - half_width * left - half_height * up;
        case synth::DriftSurface::right_rib:
            return o + half_width * left - half_height * up;
        case synth::DriftSurface::back:
            return o - layout.drift_height * up;
        case synth::DriftSurface::face:
            return o - half_height * up - face_distance * along;
    }
    return o;
}

}  // namespace

Result<DriftSketch> drift_sketch(const synth::DriftWindow& window, std::span<const synth::SampledPolyline> arcs,
                                 int64_t sketch_id, const DriftSketchOptions& options)
{
    const Vec3 along = advance_direction(window);
    if (std::abs(along.z()) > 1e-9 || std::abs(along.norm() - 1.0) > 1e-9)
        return Status::error(Errc::invalid_argument, "window '" + window.plane.name + "' is not a level drift's");
    DriftSketch sketch;
    georef::SketchDescription& d = sketch.description;
    d.sketch_id = sketch_id;
    d.station = window.station;
    d.kind = sketch_kind_of(window.surface);
    d.drift.azimuth_deg = std::fmod(std::atan2(along.x(), along.y()) * 180.0 / std::numbers::pi + 360.0, 360.0);
    d.drift.width = options.layout.drift_width;
    d.drift.height = options.layout.drift_height;
    d.drift.face_distance = 0.5 * options.layout.advance;
    d.drift.station = station_point(window, options.layout, d.drift.face_distance);
    d.fit = georef::FitModel::projective;
    d.polyline_id_offset = 1000 * sketch_id;  // each sketch's ids stay recognisable in the merged P.csv
    CT_ASSIGN_OR_RETURN(const georef::SketchFrame frame, georef::sketch_frame(d));

    // Page scale: the window, centred, spanning `fill` of the page.
    const synth::SectionPlane& plane = window.plane;
    std::vector<Vec3> corners = {plane.at(-plane.half_u, -plane.half_v), plane.at(plane.half_u, -plane.half_v),
                                 plane.at(plane.half_u, plane.half_v), plane.at(-plane.half_u, plane.half_v)};
    Vec2 low = Vec2::Constant(INFINITY), high = Vec2::Constant(-INFINITY);
    for (const Vec3& c : corners) {
        const Vec2 st = frame.to_sketch(c);
        low = low.cwiseMin(st);
        high = high.cwiseMax(st);
    }
    const Vec2 centre = 0.5 * (low + high);
    const double metres_per_pixel = std::max((high.x() - low.x()) / (options.fill * options.width),
                                             (high.y() - low.y()) / (options.fill * options.height));
    const auto to_page = [&](const Vec3& p) {
        const Vec2 st = frame.to_sketch(p) - centre;
        return Vec2(0.5 * (options.width - 1) + st.x() / metres_per_pixel,
                    0.5 * (options.height - 1) - st.y() / metres_per_pixel);
    };

    Polyline2 outline;
    outline.id = 0;
    outline.closed = true;
    outline.kind = LineKind::drift_outline;
    for (const Vec3& c : corners) {
        outline.points.push_back(to_page(c));
        sketch.pegs.push_back({to_page(c), c});
    }
    sketch.page_lines.push_back(std::move(outline));
    for (const synth::SampledPolyline& arc : arcs) {
        Polyline2 line;
        line.id = static_cast<int64_t>(sketch.page_lines.size());
        line.closed = arc.line.closed;
        line.kind = LineKind::contact;
        for (const Vec3& p : arc.line.points) line.points.push_back(to_page(p));
        if (line.points.size() >= 2) sketch.page_lines.push_back(std::move(line));
    }
    return sketch;
}

void place_pegs_in_photo(DriftSketch& sketch, const Eigen::Matrix3d& page_to_photo)
{
    sketch.description.control_points.clear();
    for (size_t k = 0; k < sketch.pegs.size(); ++k) {
        const Eigen::Vector3d q = page_to_photo * sketch.pegs[k].page_pixel.homogeneous();
        sketch.description.control_points.push_back(
            {"peg-" + std::to_string(k + 1), Vec2(q.x() / q.z(), q.y() / q.z()), sketch.pegs[k].grid});
    }
}

}  // namespace contour::demo
