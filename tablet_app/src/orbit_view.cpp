#include "orbit_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace contour::tablet {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

std::array<double, 9> OrbitView::rows() const
{
    // Yaw turns the grid about RL; then the camera tilts down by pitch.
    const double cy = std::cos(yaw_deg * kDegree), sy = std::sin(yaw_deg * kDegree);
    const double cp = std::cos(pitch_deg * kDegree), sp = std::sin(pitch_deg * kDegree);
    return {cy, -sy, 0, -sy * sp, -cy * sp, cp, sy * cp, cy * cp, sp};
}

double OrbitView::pixels_per_unit(float width, float height, double radius) const
{
    return zoom * 0.45 * std::min(width, height) / std::max(radius, 1e-9);
}

ScreenPoint OrbitView::project(double x, double y, double z, float left, float top, float width, float height,
                               double radius) const
{
    const std::array<double, 9> r = rows();
    const double right = r[0] * x + r[1] * y + r[2] * z;
    const double up = r[3] * x + r[4] * y + r[5] * z;
    const double depth = r[6] * x + r[7] * y + r[8] * z;
    const double scale = pixels_per_unit(width, height, radius);
    return {static_cast<float>(left + 0.5 * width + pan_x + right * scale),
            static_cast<float>(top + 0.5 * height + pan_y - up * scale), static_cast<float>(depth)};
}

void OrbitView::orbit(double dx_pixels, double dy_pixels)
{
    yaw_deg = std::fmod(yaw_deg - 0.4 * dx_pixels, 360.0);
    pitch_deg = std::clamp(pitch_deg + 0.4 * dy_pixels, -89.0, 89.0);
}

void OrbitView::pinch(double factor)
{
    if (factor > 0 && std::isfinite(factor)) zoom = std::clamp(zoom * factor, 0.1, 50.0);
}

}  // namespace contour::tablet
