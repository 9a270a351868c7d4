// meshoptimizer 0.18's collapses sometimes leave a fin: two triangles on the same three
// vertices, wound opposite ways, hanging off an edge of the surface (measured on the pipeline's
// marching-cubes meshes: every non-manifold edge its runs left was one). As oriented faces the
// two cancel, so dropping both changes nothing the surface encloses; it restores the manifold.
#pragma once

#include <cstddef>
#include <vector>

namespace contour::detail {

// Removes from a triangle index buffer (3 indices a triangle) every pair of triangles on the
// same three vertices in opposite orientation; the others keep their order. Returns the
// number of pairs removed.
size_t remove_back_to_back_triangles(std::vector<unsigned int>& indices);

}  // namespace contour::detail
