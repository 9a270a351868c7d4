// ct_mesh_*: reading, saving and loading surfaces.
#include "capi_errors.hpp"
#include "capi_handles.hpp"

#include "contour/mesh/mesh_file.hpp"

#include <new>
#include <string>

using contour::Errc;
using contour::Status;
using contour::capi::report;

namespace {

Status invalid(const std::string& message) { return Status::error(Errc::invalid_argument, message); }

Status check_capacity(size_t needed, size_t capacity, const char* what)
{
    if (capacity < needed)
        return invalid(std::string(what) + " holds " + std::to_string(capacity) + " but the mesh has " +
                       std::to_string(needed));
    return Status::success();
}

}  // namespace

extern "C" {

void ct_mesh_free(ct_mesh* mesh) { delete mesh; }

int ct_mesh_counts(const ct_mesh* mesh, size_t* vertices, size_t* triangles)
{
    if (mesh == nullptr || vertices == nullptr || triangles == nullptr)
        return report(invalid("mesh, vertices and triangles must not be NULL"));
    *vertices = mesh->mesh.vertices.size();
    *triangles = mesh->mesh.triangles.size();
    return report(Status::success());
}

int ct_mesh_vertices(const ct_mesh* mesh, double* xyz, size_t capacity)
{
    if (mesh == nullptr || xyz == nullptr) return report(invalid("mesh and xyz must not be NULL"));
    const Status room = check_capacity(mesh->mesh.vertices.size(), capacity, "xyz");
    if (!room.ok()) return report(room);
    for (size_t i = 0; i < mesh->mesh.vertices.size(); ++i) {
        const Eigen::Vector3d p = mesh->mesh.absolute(i);
        xyz[3 * i] = p.x();
        xyz[3 * i + 1] = p.y();
        xyz[3 * i + 2] = p.z();
    }
    return report(Status::success());
}

int ct_mesh_triangles(const ct_mesh* mesh, uint32_t* indices, size_t capacity)
{
    if (mesh == nullptr || indices == nullptr) return report(invalid("mesh and indices must not be NULL"));
    const Status room = check_capacity(mesh->mesh.triangles.size(), capacity, "indices");
    if (!room.ok()) return report(room);
    for (size_t t = 0; t < mesh->mesh.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k) indices[3 * t + k] = mesh->mesh.triangles[t][k];
    return report(Status::success());
}

int ct_mesh_save(const ct_mesh* mesh, const char* path)
{
    if (mesh == nullptr || path == nullptr) return report(invalid("mesh and path must not be NULL"));
    return report(contour::save_mesh(path, mesh->mesh));
}

int ct_mesh_load(const char* path, ct_mesh** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = nullptr;
    if (path == nullptr) return report(invalid("path is NULL"));
    auto loaded = contour::load_mesh(path);
    if (!loaded.ok()) return report(loaded.status());
    auto* mesh = new (std::nothrow) ct_mesh;
    if (mesh == nullptr) return report(Status::error(Errc::out_of_memory, "no memory for a mesh"));
    mesh->mesh = std::move(loaded).value();
    *out = mesh;
    return report(Status::success());
}

}  // extern "C"
