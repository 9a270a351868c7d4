#include "contour/synth/body.hpp"

namespace contour::synth {

Body::~Body() = default;

Vec3 Body::gradient(const Vec3& point) const
{
    // Relative to the body's size: well above the 1e-9 m spacing of doubles at
    // northing 7e6, well below any curvature radius.
    const double step = 1e-5 * bounds().diagonal().norm();
    Vec3 gradient;
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 forward = point;
        Vec3 backward = point;
        forward[axis] += step;
        backward[axis] -= step;
        gradient[axis] = (value(forward) - value(backward)) / (forward[axis] - backward[axis]);
    }
    return gradient;
}

}  // namespace contour::synth
