// Smooth per-vertex normals: the area-weighted mean of the normals of the triangles around a
// vertex (the cross products summed), unit length, pointing to the side the triangles face.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

namespace contour {

// Fills mesh.normals (one per vertex). A vertex without a triangle of non-zero area gets
// (0, 0, 1), so every normal is a unit vector. Errors: invalid_argument (validate_mesh).
Status compute_vertex_normals(Mesh& mesh);

}  // namespace contour
