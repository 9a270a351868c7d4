#include "orbit_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace contour::tablet {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

ScreenPoint OrbitView::project(double x, double y, double z, float left, float top, float width, float height,
                               double radius) const
{
    const double yaw = yaw_deg * kDegree, pitch = pitch_deg * kDegree;
    // Yaw turns the grid about RL; then the camera tilts down by pitch.
    const double right = x * std::cos(yaw) - y * std::sin(yaw);
    const double ahead = x * std::sin(yaw) + y * std::cos(yaw);
    const double up = z * std::cos(pitch) - ahead * std::sin(pitch);
    const double depth = ahead * std::cos(pitch) + z * std::sin(pitch);
    const double scale = zoom * 0.45 * std::min(width, height) / std::max(radius, 1e-9);
    return {static_cast<float>(left + 0.5 * width + pan_x + right * scale),
            static_cast<float>(top + 0.5 * height + pan_y - up * scale), static_cast<float>(depth)};
}

double OrbitView::towards_viewer(double nx, double ny, double nz) const
{
    const double yaw = yaw_deg * kDegree, pitch = pitch_deg * kDegree;
    const double ahead = nx * std::sin(yaw) + ny * std::cos(yaw);
    return -(ahead * std::cos(pitch) + nz * std::sin(pitch));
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
