#include "contour/mesh/mesh_checks.hpp"

#include "contour/polyline.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace contour {
namespace {

struct DirectedEdge {
    uint32_t low, high;  // the undirected edge
    bool forward;        // traversed low -> high
};

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t v)
{
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

// The triangles around a vertex form one fan (or one closed cycle) iff the links b -> c of
// its triangles (a, b, c) chain into a single path or cycle. Sorting keeps this O(k log k)
// even for a hostile file with one vertex in every triangle.
bool vertex_is_manifold(std::vector<std::array<uint32_t, 2>>& links, std::vector<uint32_t>& heads)
{
    if (links.size() <= 1) return true;
    std::sort(links.begin(), links.end());
    heads.clear();
    for (const auto& link : links) heads.push_back(link[1]);
    std::sort(heads.begin(), heads.end());
    for (size_t a = 1; a < links.size(); ++a)
        if (links[a][0] == links[a - 1][0] || heads[a] == heads[a - 1]) return false;  // branching
    const auto link_from = [&links](uint32_t v) {
        const auto found = std::lower_bound(links.begin(), links.end(), std::array<uint32_t, 2>{v, 0});
        return found != links.end() && (*found)[0] == v ? static_cast<size_t>(found - links.begin()) : links.size();
    };
    // Start where no link arrives (an open fan), else anywhere (a closed cycle).
    size_t start = 0;
    for (size_t a = 0; a < links.size(); ++a)
        if (!std::binary_search(heads.begin(), heads.end(), links[a][0])) {
            start = a;
            break;
        }
    size_t reached = 1;
    for (size_t at = link_from(links[start][1]); at != links.size() && at != start; at = link_from(links[at][1]))
        ++reached;
    return reached == links.size();
}

}  // namespace

Status validate_mesh(const Mesh& mesh)
{
    if (!mesh.origin.allFinite()) return Status::error(Errc::invalid_argument, "mesh origin is not finite");
    if (mesh.vertices.size() > std::numeric_limits<uint32_t>::max())
        return Status::error(Errc::invalid_argument, "mesh has more than 2^32 - 1 vertices");
    for (size_t v = 0; v < mesh.vertices.size(); ++v)
        if (!mesh.vertices[v].allFinite())
            return Status::error(Errc::invalid_argument, "mesh vertex " + std::to_string(v) + " is not finite");
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (uint32_t index : mesh.triangles[t])
            if (index >= mesh.vertices.size())
                return Status::error(Errc::invalid_argument, "mesh triangle " + std::to_string(t) + " refers to vertex " +
                                                                 std::to_string(index) + " of " +
                                                                 std::to_string(mesh.vertices.size()));
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size())
        return Status::error(Errc::invalid_argument, "mesh has " + std::to_string(mesh.normals.size()) +
                                                         " normals for " + std::to_string(mesh.vertices.size()) +
                                                         " vertices");
    for (size_t v = 0; v < mesh.normals.size(); ++v)
        if (!mesh.normals[v].allFinite())
            return Status::error(Errc::invalid_argument, "mesh normal " + std::to_string(v) + " is not finite");
    return Status::success();
}

Result<MeshReport> check_mesh(const Mesh& mesh)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    MeshReport report;
    report.triangles = static_cast<int64_t>(mesh.triangles.size());
    const size_t vertex_count = mesh.vertices.size();

    // Relative to the centroid, so that the volume does not cancel large terms.
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& v : mesh.vertices) centroid += v;
    if (vertex_count > 0) centroid /= static_cast<double>(vertex_count);

    std::vector<DirectedEdge> edges;
    edges.reserve(mesh.triangles.size() * 3);
    std::vector<uint32_t> parent(vertex_count);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<size_t> offsets(vertex_count + 1, 0);  // counts, then offsets into `around`
    for (const auto& t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++report.degenerate_triangles;
            continue;
        }
        const Vec3 a = mesh.vertices[t[0]] - centroid;
        const Vec3 b = mesh.vertices[t[1]] - centroid;
        const Vec3 c = mesh.vertices[t[2]] - centroid;
        report.signed_volume += a.dot(b.cross(c)) / 6;
        report.area += (b - a).cross(c - a).norm() / 2;
        for (int k = 0; k < 3; ++k) {
            const uint32_t from = t[static_cast<size_t>(k)];
            const uint32_t to = t[static_cast<size_t>((k + 1) % 3)];
            edges.push_back({std::min(from, to), std::max(from, to), from < to});
            ++offsets[from + 1];
            parent[find_root(parent, from)] = find_root(parent, to);
        }
    }

    // Grouped by their lower vertex with a counting sort, then by the upper one within each group
    // (a few edges each): the groups a sort of all edges gives, without its n log n on large meshes.
    {
        std::vector<size_t> low_start(vertex_count + 1, 0);
        for (const DirectedEdge& e : edges) ++low_start[e.low + 1];
        for (size_t v = 0; v < vertex_count; ++v) low_start[v + 1] += low_start[v];
        std::vector<size_t> fill(low_start.begin(), low_start.end() - 1);
        std::vector<DirectedEdge> grouped(edges.size());
        for (const DirectedEdge& e : edges) grouped[fill[e.low]++] = e;
        for (size_t v = 0; v < vertex_count; ++v)
            std::sort(grouped.begin() + static_cast<std::ptrdiff_t>(low_start[v]),
                      grouped.begin() + static_cast<std::ptrdiff_t>(low_start[v + 1]),
                      [](const DirectedEdge& x, const DirectedEdge& y) { return x.high < y.high; });
        edges.swap(grouped);
    }
    for (size_t first = 0; first < edges.size();) {
        size_t last = first;
        int forward = 0;
        while (last < edges.size() && edges[last].low == edges[first].low && edges[last].high == edges[first].high) {
            forward += edges[last].forward ? 1 : 0;
            ++last;
        }
        const size_t count = last - first;
        ++report.edges;
        if (count == 1) ++report.boundary_edges;
        if (count > 2) ++report.non_manifold_edges;
        if (count == 2 && forward != 1) ++report.misoriented_edges;
        first = last;
    }

    // Triangles around each vertex, as links (b, c) of triangles (a, b, c) seen from a.
    for (size_t v = 0; v < vertex_count; ++v) offsets[v + 1] += offsets[v];
    std::vector<std::array<uint32_t, 2>> around(offsets[vertex_count]);
    std::vector<size_t> filled(offsets.begin(), offsets.end() - 1);
    for (const auto& t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        for (size_t k = 0; k < 3; ++k) around[filled[t[k]]++] = {t[(k + 1) % 3], t[(k + 2) % 3]};
    }
    std::vector<std::array<uint32_t, 2>> links;
    std::vector<uint32_t> heads;
    for (size_t v = 0; v < vertex_count; ++v) {
        links.assign(around.begin() + static_cast<std::ptrdiff_t>(offsets[v]),
                     around.begin() + static_cast<std::ptrdiff_t>(offsets[v + 1]));
        if (links.empty()) continue;
        ++report.vertices;
        if (find_root(parent, static_cast<uint32_t>(v)) == v) ++report.components;
        if (!vertex_is_manifold(links, heads)) ++report.non_manifold_vertices;
    }
    report.euler_characteristic =
        report.vertices - report.edges + (report.triangles - report.degenerate_triangles);
    return report;
}

bool is_watertight(const Mesh& mesh)
{
    const Result<MeshReport> report = check_mesh(mesh);
    return report.ok() && report->watertight();
}

bool is_manifold(const Mesh& mesh)
{
    const Result<MeshReport> report = check_mesh(mesh);
    return report.ok() && report->manifold();
}

bool is_outward(const Mesh& mesh)
{
    const Result<MeshReport> report = check_mesh(mesh);
    return report.ok() && report->outward();
}

Result<int64_t> euler_characteristic(const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const MeshReport report, check_mesh(mesh));
    return report.euler_characteristic;
}

}  // namespace contour
