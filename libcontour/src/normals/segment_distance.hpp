// Closest points between two 3D segments (after Ericson, Real-Time Collision
// Detection, 5.1.9), with a defined answer for parallel and degenerate ones.
#pragma once

#include "contour/polyline.hpp"

namespace contour::normals {

struct SegmentClosest {
    double s = 0.0;  // parameter on the first segment, 0..1
    double t = 0.0;  // parameter on the second segment, 0..1
    double distance = 0.0;
};

SegmentClosest closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace contour::normals
