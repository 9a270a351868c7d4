// Triangle meshes with double-precision vertices relative to a stored origin.
//
// Mine-grid coordinates reach 7e6 m, where float32 spacing is 0.5 m. Keeping
// the origin apart lets exporters and GPU buffers use float for the small
// relative part without losing centimetres.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace contour {

struct Mesh {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> vertices;            // relative to origin
    std::vector<std::array<uint32_t, 3>> triangles;   // counter-clockwise seen from outside
    std::vector<Eigen::Vector3f> normals;             // per vertex, unit; empty or vertices.size()

    Eigen::Vector3d absolute(size_t vertex) const { return origin + vertices[vertex]; }
    bool empty() const { return triangles.empty(); }
};

}  // namespace contour
