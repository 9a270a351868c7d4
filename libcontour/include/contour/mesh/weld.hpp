// Merging duplicate vertices, so that a triangle soup (STL, DXF) or a mesh assembled from
// pieces shares its vertices again and its topology can be checked and simplified.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

namespace contour {

struct WeldStats {
    size_t merged_vertices = 0;        // vertices folded into another
    size_t removed_triangles = 0;      // triangles that lost an edge to the merge
    size_t removed_unused_vertices = 0;
};

// Vertices closer than `tolerance` metres (0: identical coordinates) become one, the first in
// index order; triangles left with a repeated vertex are dropped, and so are vertices no
// triangle uses. Normals, when present, follow their vertex. Errors: invalid_argument.
Result<Mesh> weld_vertices(const Mesh& mesh, double tolerance = 0, WeldStats* stats = nullptr);

}  // namespace contour
