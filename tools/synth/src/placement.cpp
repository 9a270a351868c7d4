#include "contour/synth/body.hpp"

#include <cmath>
#include <numbers>

namespace contour::synth {

Eigen::Matrix3d placement_rotation(const Placement& placement)
{
    const double azimuth = placement.strike_azimuth_deg * std::numbers::pi / 180.0;
    const double dip = placement.dip_deg * std::numbers::pi / 180.0;
    const Vec3 strike(std::sin(azimuth), std::cos(azimuth), 0.0);
    const Vec3 dip_direction(std::cos(azimuth), -std::sin(azimuth), 0.0);  // strike turned 90 deg clockwise
    const Vec3 up = Vec3::UnitZ();
    Eigen::Matrix3d rotation;
    rotation.col(0) = strike;
    rotation.col(1) = -std::cos(dip) * dip_direction + std::sin(dip) * up;  // up dip
    rotation.col(2) = std::sin(dip) * dip_direction + std::cos(dip) * up;   // hanging-wall normal
    return rotation;
}

Vec3 to_grid(const Placement& placement, const Vec3& local)
{
    return placement.origin + placement_rotation(placement) * local;
}

Vec3 to_local(const Placement& placement, const Vec3& grid)
{
    return placement_rotation(placement).transpose() * (grid - placement.origin);
}

}  // namespace contour::synth
