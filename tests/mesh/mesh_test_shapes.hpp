// Small closed meshes with known topology for the mesh tests.
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"

namespace contour::testing {

// A unit cube of 12 triangles, outward, at `origin` (+ relative offset).
inline Mesh cube_mesh(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero(), double size = 1)
{
    Mesh m;
    m.origin = origin;
    for (int c = 0; c < 8; ++c) m.vertices.push_back(size * Eigen::Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1));
    // Two triangles per face, counter-clockwise seen from outside.
    m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                   {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    return m;
}

inline Mesh tetrahedron_mesh()
{
    Mesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

}  // namespace contour::testing
