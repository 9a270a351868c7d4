#include "contour/testdata/csl.hpp"

#include "contour/atomic_file.hpp"
#include "plane_geometry.hpp"
#include "text_tokens.hpp"

#include <filesystem>

namespace contour::testdata {
namespace {

constexpr int64_t kMaxPlanes = 100000;

struct LoopHeader {
    int64_t vertex_count = 0;
    int64_t parent = -1;  // the loop a hole lies in; -1 for an outer loop
};

// "27" for a loop of 27 vertices, "10h1" for a hole of 10 inside loop 1.
bool parse_loop_header(std::string_view token, LoopHeader& header)
{
    const size_t h = token.find('h');
    if (!detail::parse_whole_integer(token.substr(0, h), header.vertex_count)) return false;
    header.parent = -1;
    return h == std::string_view::npos ||
           (detail::parse_whole_integer(token.substr(h + 1), header.parent) && header.parent >= 0);
}

}  // namespace

Result<ReferenceSet> parse_csl(std::string_view text, std::string_view name)
{
    detail::TextTokens tokens(text, name);
    ReferenceSet set;
    set.name = std::filesystem::path(name).stem().string();

    CT_ASSIGN_OR_RETURN(const std::string_view magic, tokens.word("'CSLC'"));
    if (magic != "CSLC") return tokens.error("expected 'CSLC'");
    CT_ASSIGN_OR_RETURN(const int64_t plane_count, tokens.integer("the number of planes", 1, kMaxPlanes));
    CT_RETURN_IF_ERROR(tokens.integer("the number of labels", 0, kMaxPlanes).status());

    for (int64_t plane = 0; plane < plane_count; ++plane) {
        CT_ASSIGN_OR_RETURN(const int64_t plane_id, tokens.integer("a plane id", 0, kMaxPlanes));
        CT_ASSIGN_OR_RETURN(const int64_t vertex_count,
                            tokens.integer("the vertex count", 0, tokens.remaining_bytes()));
        CT_ASSIGN_OR_RETURN(const int64_t loop_count, tokens.integer("the loop count", 0, tokens.remaining_bytes()));
        Vec3 normal;
        for (int axis = 0; axis < 3; ++axis) {
            CT_ASSIGN_OR_RETURN(normal[axis], tokens.number("a plane coefficient"));
        }
        CT_RETURN_IF_ERROR(tokens.number("a plane coefficient").status());  // D: the vertices locate the plane
        if (normal.norm() == 0.0) return tokens.error("plane normal is zero");
        normal.normalize();

        std::vector<Vec3> vertices;
        for (int64_t v = 0; v < vertex_count; ++v) {
            Vec3& vertex = vertices.emplace_back();
            for (int axis = 0; axis < 3; ++axis) {
                CT_ASSIGN_OR_RETURN(vertex[axis], tokens.number("a vertex coordinate"));
            }
        }

        for (int64_t loop = 0; loop < loop_count; ++loop) {
            CT_ASSIGN_OR_RETURN(const std::string_view header_token, tokens.word("a loop header"));
            LoopHeader header;
            if (!parse_loop_header(header_token, header) || header.vertex_count < 3 || header.parent >= loop_count) {
                return tokens.error(
                    "loop header must be <vertices>[h<parent>] with at least 3 vertices and a parent "
                    "among the plane's loops: '" +
                    std::string(header_token.substr(0, 40)) + "'");
            }
            CT_RETURN_IF_ERROR(tokens.integer("a loop label", 0, kMaxPlanes).status());  // not needed: holes say h
            Polyline3 polyline;
            polyline.id = static_cast<int64_t>(set.polylines.size());
            polyline.closed = true;
            for (int64_t i = 0; i < header.vertex_count; ++i) {
                CT_ASSIGN_OR_RETURN(const int64_t index, tokens.integer("a loop's vertex", 0, vertex_count - 1));
                polyline.points.push_back(vertices[index]);
            }
            const double area = detail::signed_area(polyline.points, normal);
            if (area == 0.0) return tokens.error("loop has zero area");
            // The material is inside an outer loop and outside a hole.
            const bool outside_on_left = (area > 0.0) == (header.parent >= 0);

            std::vector<Vec3> outward;
            const size_t n = polyline.points.size();
            for (size_t j = 0; j < n; ++j) {
                const Vec3 left = detail::left_perpendicular(normal, polyline.points[j], polyline.points[(j + 1) % n]);
                if (left.isZero()) return tokens.error("loop has a zero-length segment at vertex " + std::to_string(j));
                outward.push_back(outside_on_left ? left : Vec3(-left));
            }
            std::string description = set.name + " plane " + std::to_string(plane_id) + " loop " + std::to_string(loop);
            if (header.parent >= 0) description += " (hole in loop " + std::to_string(header.parent) + ")";

            set.polylines.push_back(std::move(polyline));
            set.outward_in_plane.push_back(std::move(outward));
            set.plane_normal.push_back(normal);
            set.plane_index.push_back(static_cast<int32_t>(plane));
            set.description.push_back(std::move(description));
        }
    }
    if (!tokens.at_end()) return tokens.error("unexpected text after the last plane");
    if (set.polylines.empty()) return Status::error(Errc::parse, std::string(name) + ": no loops");
    return set;
}

Result<ReferenceSet> load_csl(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path));
    return parse_csl(text, path);
}

}  // namespace contour::testdata
