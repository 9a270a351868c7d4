#include "contour/mesh/weld.hpp"

#include "contour/polyline.hpp"

#include "contour/mesh/mesh_checks.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace contour {
namespace {

struct CellHash {
    size_t operator()(const std::array<int64_t, 3>& c) const
    {
        uint64_t h = static_cast<uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<uint64_t>(c[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<size_t>(h);
    }
};

struct ExactHash {
    size_t operator()(const Vec3& p) const
    {
        // +0.0 and -0.0 compare equal, so they must hash alike.
        const std::hash<double> hash;
        return hash(p.x() + 0.0) ^ (hash(p.y() + 0.0) * 31) ^ (hash(p.z() + 0.0) * 1009);
    }
};

// For each vertex, the vertex it merges into (itself when it is the first of its cluster).
std::vector<uint32_t> merge_targets_exact(const Mesh& mesh)
{
    std::unordered_map<Vec3, uint32_t, ExactHash> first;
    first.reserve(mesh.vertices.size());
    std::vector<uint32_t> target(mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v)
        target[v] = first.try_emplace(mesh.vertices[v], static_cast<uint32_t>(v)).first->second;
    return target;
}

// Vertices are binned in cubes of the tolerance; a vertex merges into the first earlier
// representative within tolerance among the 27 cubes around it.
std::vector<uint32_t> merge_targets_within(const Mesh& mesh, double tolerance)
{
    std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, CellHash> bins;
    bins.reserve(mesh.vertices.size());
    std::vector<uint32_t> target(mesh.vertices.size());
    const Vec3 base = mesh.vertices.empty() ? Vec3::Zero() : mesh.vertices.front();
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = mesh.vertices[v];
        const Vec3 scaled = (p - base) / tolerance;
        const std::array<int64_t, 3> cell = {static_cast<int64_t>(std::floor(scaled.x())),
                                             static_cast<int64_t>(std::floor(scaled.y())),
                                             static_cast<int64_t>(std::floor(scaled.z()))};
        uint32_t found = static_cast<uint32_t>(v);
        for (int64_t dz = -1; dz <= 1 && found == v; ++dz)
            for (int64_t dy = -1; dy <= 1 && found == v; ++dy)
                for (int64_t dx = -1; dx <= 1 && found == v; ++dx) {
                    const auto bin = bins.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
                    if (bin == bins.end()) continue;
                    for (uint32_t r : bin->second)
                        if ((mesh.vertices[r] - p).norm() <= tolerance) {
                            found = r;
                            break;
                        }
                }
        target[v] = found;
        if (found == v) bins[cell].push_back(static_cast<uint32_t>(v));
    }
    return target;
}

}  // namespace

Result<Mesh> weld_vertices(const Mesh& mesh, double tolerance, WeldStats* stats)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    if (!std::isfinite(tolerance) || tolerance < 0)
        return Status::error(Errc::invalid_argument, "weld tolerance must be a non-negative number");
    // Beyond this ratio the bins' integer coordinates would overflow.
    double extent = 0;
    for (const Vec3& v : mesh.vertices) extent = std::max(extent, (v - mesh.vertices.front()).cwiseAbs().maxCoeff());
    if (tolerance > 0 && extent / tolerance > 1e15)
        return Status::error(Errc::invalid_argument, "weld tolerance is too small for the mesh's extent");

    const std::vector<uint32_t> target = tolerance > 0 ? merge_targets_within(mesh, tolerance) : merge_targets_exact(mesh);
    WeldStats local;
    for (size_t v = 0; v < target.size(); ++v) local.merged_vertices += target[v] != v ? 1 : 0;

    Mesh out;
    out.origin = mesh.origin;
    std::vector<uint32_t> new_index(mesh.vertices.size(), std::numeric_limits<uint32_t>::max());
    for (const auto& t : mesh.triangles) {
        const std::array<uint32_t, 3> merged = {target[t[0]], target[t[1]], target[t[2]]};
        if (merged[0] == merged[1] || merged[1] == merged[2] || merged[0] == merged[2]) {
            ++local.removed_triangles;
            continue;
        }
        std::array<uint32_t, 3> renumbered{};
        for (size_t k = 0; k < 3; ++k) {
            uint32_t& index = new_index[merged[k]];
            if (index == std::numeric_limits<uint32_t>::max()) {
                index = static_cast<uint32_t>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[merged[k]]);
                if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[merged[k]]);
            }
            renumbered[k] = index;
        }
        out.triangles.push_back(renumbered);
    }
    local.removed_unused_vertices = mesh.vertices.size() - local.merged_vertices - out.vertices.size();
    if (stats != nullptr) *stats = local;
    return out;
}

}  // namespace contour
