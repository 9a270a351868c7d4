// Where mesh files put their origin.
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <Eigen/Geometry>

#include <string>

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

// Whether every vertex less `to_file` is a finite float: a mesh spread wider than a float's
// range (about 3.4e38 m from its middle) cannot be written in float coordinates, and a file that
// could not be read back must not be written. The error names the first vertex that does not fit.
inline Status check_float_coordinates(const Mesh& mesh, const Vec3& to_file, const char* format)
{
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = mesh.vertices[v] + to_file;
        if (!p.cast<float>().allFinite())
            return Status::error(Errc::invalid_argument, std::string(format) + ": vertex " + std::to_string(v) +
                                                             " lies beyond the range of the format's float coordinates");
    }
    return Status::success();
}

// For files that record no origin: the first vertex, rounded to whole metres.
inline Vec3 origin_near(const Vec3& absolute) { return absolute.array().round(); }

}  // namespace contour::detail
