#include "segment_distance.hpp"

#include <algorithm>
#include <cmath>

namespace contour::normals {

SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0;
    const Vec3 d2 = q1 - q0;
    const Vec3 r = p0 - q0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double f = d2.dot(r);
    const double tiny = 1e-30;
    double s = 0.0;
    double t = 0.0;

    if (a <= tiny && e <= tiny) {
        s = t = 0.0;
    } else if (a <= tiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= tiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            if (denom > 1e-12 * a * e) {
                s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
            } else {
                // Parallel: every point of the overlap is closest; take the
                // middle of the overlap so that the answer is symmetric.
                const double lo = std::clamp(-c / a, 0.0, 1.0);
                const double hi = std::clamp((b - c) / a, 0.0, 1.0);
                s = 0.5 * (std::min(lo, hi) + std::max(lo, hi));
            }
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    const Vec3 cp = p0 + s * d1;
    const Vec3 cq = q0 + t * d2;
    return {s, t, (cp - cq).norm()};
}

}  // namespace contour::normals
