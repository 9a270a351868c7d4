// The remeshing step after marching cubes: weld, simplify, smooth vertex normals.
#pragma once

#include "contour/mesh.hpp"
#include "contour/mesh/simplify.hpp"
#include "contour/status.hpp"

namespace contour {

struct RemeshOptions {
    double weld_tolerance = 0;  // metres; 0 merges identical vertices only
    SimplifyOptions simplify;   // neither max_error nor target_triangles set: no simplification
    bool vertex_normals = true;
};

Result<Mesh> remesh(const Mesh& mesh, const RemeshOptions& options, SimplifyStats* stats = nullptr);

}  // namespace contour
