// Shared helpers of the synth tests: points on and near a body's surface.
#pragma once

#include "contour/synth/body.hpp"

#include <random>
#include <vector>

namespace contour::synth::testing {

// Random points of the bounds projected onto the surface (kept only where the
// projection landed on it).
inline std::vector<Vec3> surface_points(const Body& body, int count, uint64_t seed)
{
    std::mt19937_64 engine(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::AlignedBox3d box = body.bounds();
    const double tolerance = 1e-9 * box.diagonal().norm();
    std::vector<Vec3> points;
    for (int attempt = 0; attempt < 20 * count && static_cast<int>(points.size()) < count; ++attempt) {
        const Vec3 fraction(unit(engine), unit(engine), unit(engine));
        const Vec3 start = box.min() + fraction.cwiseProduct(box.sizes());
        const Vec3 foot = project_to_surface(body, start);
        if (std::abs(body.value(foot)) <= tolerance) points.push_back(foot);
    }
    return points;
}

// The central difference of value() with a fixed step in metres.
inline Vec3 central_difference(const Body& body, const Vec3& point, double step)
{
    Vec3 gradient;
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 forward = point, backward = point;
        forward[axis] += step;
        backward[axis] -= step;
        gradient[axis] = (body.value(forward) - body.value(backward)) / (forward[axis] - backward[axis]);
    }
    return gradient;
}

}  // namespace contour::synth::testing
