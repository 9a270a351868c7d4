#include "contour/mesh/vertex_normals.hpp"

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include "contour/mesh/mesh_checks.hpp"

#include <vector>

namespace contour {

Status compute_vertex_normals(Mesh& mesh)
{
    mesh.normals.clear();
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    // The unnormalised cross product weighs each triangle by its area.
    std::vector<Vec3> sums(mesh.vertices.size(), Vec3::Zero());
    for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.vertices[t[0]];
        const Vec3 n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
        for (uint32_t v : t) sums[v] += n;
    }
    mesh.normals.resize(mesh.vertices.size());
    for (size_t v = 0; v < sums.size(); ++v) {
        const double length = sums[v].norm();
        mesh.normals[v] = length > 0 ? Eigen::Vector3f((sums[v] / length).cast<float>()) : Eigen::Vector3f::UnitZ();
    }
    return Status::success();
}

}  // namespace contour
