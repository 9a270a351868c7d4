#include "contour/mesh/remesh.hpp"

#include "contour/mesh/vertex_normals.hpp"
#include "contour/mesh/weld.hpp"

namespace contour {

Result<Mesh> remesh(const Mesh& mesh, const RemeshOptions& options, SimplifyStats* stats)
{
    CT_ASSIGN_OR_RETURN(Mesh welded, weld_vertices(mesh, options.weld_tolerance));
    welded.normals.clear();
    if (options.simplify.max_error > 0 || options.simplify.target_triangles > 0) {
        CT_ASSIGN_OR_RETURN(welded, simplify_mesh(welded, options.simplify, stats));
    }
    if (options.vertex_normals) CT_RETURN_IF_ERROR(compute_vertex_normals(welded));
    return welded;
}

}  // namespace contour
