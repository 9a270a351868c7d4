// Where mesh files put their origin.
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"

#include <Eigen/Geometry>

namespace contour::detail {

// For the float formats: a shift from mesh.origin, in whole metres, to the middle of the
// vertices' box, so the stored floats stay small even for a mesh whose origin is zero and
// whose vertices are absolute mine-grid coordinates.
inline Vec3 float_frame_shift(const Mesh& mesh)
{
    Eigen::AlignedBox3d box;
    for (const Vec3& v : mesh.vertices) box.extend(v);
    return box.isEmpty() ? Vec3::Zero() : Vec3(box.center().array().round());
}

// For files that record no origin: the first vertex, rounded to whole metres.
inline Vec3 origin_near(const Vec3& absolute) { return absolute.array().round(); }

}  // namespace contour::detail
