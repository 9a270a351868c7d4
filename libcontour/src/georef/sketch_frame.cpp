#include "contour/georef/sketch_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace contour::georef {
namespace {

constexpr std::array<const char*, 7> kKindNames = {"unknown", "face",  "left_rib", "right_rib",
                                                   "back",    "floor", "plane"};

bool finite(const Vec3& v)
{
    return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxGridCoordinate;
}

Status check_size(const char* name, double value, bool needed)
{
    if (!std::isfinite(value) || value < 0.0 || (needed && value == 0.0))
        return Status::error(Errc::invalid_argument, std::string("drift ") + name + " must be a " +
                                                         (needed ? "positive" : "non-negative") +
                                                         " number of metres, not " + std::to_string(value));
    return Status::success();
}

}  // namespace

const char* sketch_kind_name(SketchKind kind)
{
    const auto index = static_cast<size_t>(kind);
    return index < kKindNames.size() ? kKindNames[index] : "unknown";
}

std::optional<SketchKind> sketch_kind_from_name(std::string_view name)
{
    for (size_t i = 1; i < kKindNames.size(); ++i)
        if (name == kKindNames[i]) return static_cast<SketchKind>(i);
    return std::nullopt;
}

Result<SketchFrame> drift_sketch_frame(const Drift& drift, SketchKind kind, BackView view)
{
    if (!finite(drift.station))
        return Status::error(Errc::invalid_argument, "drift station is not finite or beyond 1e9 m");
    if (!std::isfinite(drift.azimuth_deg) || drift.azimuth_deg < 0.0 || drift.azimuth_deg > 360.0)
        return Status::error(Errc::invalid_argument, "drift azimuth must lie in [0, 360] degrees");
    if (!std::isfinite(drift.plunge_deg)) return Status::error(Errc::invalid_argument, "drift plunge is not finite");
    if (std::abs(drift.plunge_deg) > kMaxPlungeDeg)
        return Status::error(Errc::unsupported,
                             "drift plunge beyond +-60 degrees (a raise or shaft): "
                             "describe the sketch as a plane through three surveyed points");
    CT_RETURN_IF_ERROR(check_size("face_distance", drift.face_distance, false));
    CT_RETURN_IF_ERROR(check_size("width", drift.width, kind == SketchKind::left_rib || kind == SketchKind::right_rib));
    CT_RETURN_IF_ERROR(check_size("height", drift.height, kind == SketchKind::back));

    const double azimuth = drift.azimuth_deg * std::numbers::pi / 180.0;
    const double plunge = drift.plunge_deg * std::numbers::pi / 180.0;
    // Local axes: ahead along the ground, left of the geologist facing the face, vertical up.
    const Vec3 ahead(std::sin(azimuth), std::cos(azimuth), 0.0);
    const Vec3 left(-std::cos(azimuth), std::sin(azimuth), 0.0);
    const Vec3 vertical = Vec3::UnitZ();
    const Vec3 axis = std::cos(plunge) * ahead + std::sin(plunge) * vertical;  // the drift's direction of advance

    SketchFrame frame;
    switch (kind) {
        case SketchKind::face:
            frame = {drift.station + drift.face_distance * axis, -left, vertical};
            break;
        case SketchKind::left_rib:
            frame = {drift.station + 0.5 * drift.width * left, ahead, vertical};
            break;
        case SketchKind::right_rib:
            frame = {drift.station - 0.5 * drift.width * left, -ahead, vertical};
            break;
        case SketchKind::back:
            frame = {drift.station + drift.height * vertical, view == BackView::plan ? Vec3(-left) : left, axis};
            break;
        case SketchKind::floor:
            frame = {drift.station, -left, axis};
            break;
        default:
            return Status::error(Errc::invalid_argument,
                                 std::string("sketch kind '") + sketch_kind_name(kind) + "' is not a drift surface");
    }
    return frame;
}

Result<SketchFrame> plane_sketch_frame(const Vec3& a, const Vec3& b, const Vec3& c)
{
    if (!finite(a) || !finite(b) || !finite(c))
        return Status::error(Errc::invalid_argument, "plane point is not finite or beyond 1e9 m");
    // Relative to a, so that mine-grid magnitudes never enter the cross products.
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    if (ab.norm() == 0.0 || ac.norm() == 0.0 || (c - b).norm() == 0.0)
        return Status::error(Errc::degenerate, "the three plane points must be distinct");
    const Vec3 n = ab.cross(ac);
    const double longest = std::max({ab.norm(), ac.norm(), (c - b).norm()});
    if (n.norm() < kMinPlaneFlatness * longest * longest)
        return Status::error(Errc::degenerate, "the three plane points lie on a line: they span no plane");
    SketchFrame frame;
    frame.origin = a;
    frame.right = ab.normalized();
    frame.up = n.normalized().cross(frame.right);
    return frame;
}

}  // namespace contour::georef
