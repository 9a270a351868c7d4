#include "contour/testdata/multitopo.hpp"

#include "contour/atomic_file.hpp"
#include "edge_chains.hpp"
#include "plane_geometry.hpp"
#include "text_tokens.hpp"

#include <filesystem>

namespace contour::testdata {
namespace {

constexpr int64_t kMaxPlanes = 100000;
constexpr int64_t kMaxLabel = 1000000;

}  // namespace

Result<ReferenceSet> parse_multitopo(std::string_view text, std::string_view name, int32_t material)
{
    detail::TextTokens tokens(text, name);
    const auto in_body = [material](int64_t label) {
        return material == kAllMaterials ? label != 0 : label == material;
    };

    ReferenceSet set;
    set.name = std::filesystem::path(name).stem().string();
    CT_ASSIGN_OR_RETURN(const int64_t plane_count, tokens.integer("the number of planes", 1, kMaxPlanes));
    for (int64_t plane = 0; plane < plane_count; ++plane) {
        Vec3 normal;
        for (int axis = 0; axis < 3; ++axis) {
            CT_ASSIGN_OR_RETURN(normal[axis], tokens.number("a plane coefficient"));
        }
        // d's sign convention differs between the files (liver: n.x + d = 0, ringc: n.x = d): unused.
        CT_RETURN_IF_ERROR(tokens.number("a plane coefficient").status());
        if (normal.norm() == 0.0) return tokens.error("plane normal is zero");
        normal.normalize();

        CT_ASSIGN_OR_RETURN(const int64_t vertex_count,
                            tokens.integer("the vertex count", 0, tokens.remaining_bytes()));
        CT_ASSIGN_OR_RETURN(const int64_t edge_count, tokens.integer("the edge count", 0, tokens.remaining_bytes()));
        std::vector<Vec3> vertices;
        for (int64_t v = 0; v < vertex_count; ++v) {
            Vec3& vertex = vertices.emplace_back();
            for (int axis = 0; axis < 3; ++axis) {
                CT_ASSIGN_OR_RETURN(vertex[axis], tokens.number("a vertex coordinate"));
            }
        }

        std::vector<std::array<int64_t, 2>> boundary;
        std::vector<Vec3> boundary_outward;
        for (int64_t e = 0; e < edge_count; ++e) {
            CT_ASSIGN_OR_RETURN(const int64_t from, tokens.integer("an edge's vertex", 0, vertex_count - 1));
            CT_ASSIGN_OR_RETURN(const int64_t to, tokens.integer("an edge's vertex", 0, vertex_count - 1));
            CT_ASSIGN_OR_RETURN(const int64_t label_a, tokens.integer("a material label", 0, kMaxLabel));
            CT_ASSIGN_OR_RETURN(const int64_t label_b, tokens.integer("a material label", 0, kMaxLabel));
            if (from == to) return tokens.error("edge joins vertex " + std::to_string(from) + " to itself");
            if (label_a == label_b)
                return tokens.error("edge has material " + std::to_string(label_a) + " on both sides");
            if (in_body(label_a) == in_body(label_b)) continue;  // inside the body, or outside it
            const Vec3 left = detail::left_perpendicular(normal, vertices[from], vertices[to]);
            if (left.isZero()) return tokens.error("edge has zero length");
            // labelA is on the left: when it is the body, the outside is on the right.
            boundary.push_back({from, to});
            boundary_outward.push_back(in_body(label_a) ? Vec3(-left) : left);
        }

        for (const detail::EdgeChain& chain : detail::chain_edges(boundary)) {
            Polyline3& polyline = set.polylines.emplace_back();
            polyline.id = static_cast<int64_t>(set.polylines.size()) - 1;
            polyline.closed = chain.closed;
            std::vector<Vec3>& outward = set.outward_in_plane.emplace_back();
            for (const int64_t vertex : chain.vertices) polyline.points.push_back(vertices[vertex]);
            for (const size_t edge : chain.edges) outward.push_back(boundary_outward[edge]);
            set.plane_normal.push_back(normal);
            set.plane_index.push_back(static_cast<int32_t>(plane));
            set.description.push_back(set.name + " plane " + std::to_string(plane));
        }
    }
    if (!tokens.at_end()) return tokens.error("unexpected text after the last plane");
    if (set.polylines.empty()) {
        return Status::error(Errc::parse, std::string(name) + ": no boundary of material " + std::to_string(material));
    }
    return set;
}

Result<ReferenceSet> load_multitopo(const std::string& path, int32_t material)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path));
    return parse_multitopo(text, path, material);
}

}  // namespace contour::testdata
