#include "contour/mesh/dxf.hpp"

#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "contour/mesh/weld.hpp"
#include "mesh_frame.hpp"
#include "text_scan.hpp"

#include <array>
#include <vector>

namespace contour {
namespace {

using detail::parse_error;
using detail::quoted;

void append_pair(std::string& out, int code, std::string_view value)
{
    out += std::to_string(code);
    out += '\n';
    out += value;
    out += '\n';
}

void append_point(std::string& out, int corner, const Vec3& p)
{
    for (int a = 0; a < 3; ++a) {
        out += std::to_string(10 * (a + 1) + corner);
        out += '\n';
        detail::append_number(out, p[a]);
        out += '\n';
    }
}

// A 3DFACE being read: corners 0..3, each coordinate seen or not.
struct Face {
    std::array<Vec3, 4> corners;
    std::array<std::array<bool, 3>, 4> seen{};
    size_t line = 0;
};

}  // namespace

Result<std::string> encode_dxf(const Mesh& mesh)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    std::string out;
    out.reserve(256 + mesh.triangles.size() * 400);
    append_pair(out, 0, "SECTION");
    append_pair(out, 2, "HEADER");
    append_pair(out, 9, "$ACADVER");
    append_pair(out, 1, "AC1009");
    append_pair(out, 0, "ENDSEC");
    append_pair(out, 0, "SECTION");
    append_pair(out, 2, "ENTITIES");
    for (const auto& t : mesh.triangles) {
        append_pair(out, 0, "3DFACE");
        append_pair(out, 8, "OREBODY");
        for (int corner = 0; corner < 4; ++corner) append_point(out, corner, mesh.absolute(t[static_cast<size_t>(std::min(corner, 2))]));
    }
    append_pair(out, 0, "ENDSEC");
    append_pair(out, 0, "EOF");
    return out;
}

Result<Mesh> decode_dxf(std::string_view bytes, const std::string& name)
{
    detail::TextLines lines(bytes);
    std::string_view code_line, value_line;
    Mesh soup;
    bool in_entities = false;
    bool expect_section_name = false;
    bool ended = false;
    bool in_face = false;
    Face face;
    const auto finish_face = [&]() -> Status {
        if (!in_face) return Status::success();
        in_face = false;
        for (int c = 0; c < 4; ++c)
            for (int a = 0; a < 3; ++a)
                if (!face.seen[static_cast<size_t>(c)][static_cast<size_t>(a)] && !(c == 3))
                    return parse_error(name, face.line, "3DFACE without corner " + std::to_string(c + 1));
        // A missing fourth corner means a triangle, like a fourth equal to the third.
        if (!face.seen[3][0] || !face.seen[3][1] || !face.seen[3][2]) face.corners[3] = face.corners[2];
        if (soup.vertices.size() > 0xFFFFFFFFu - 8) return parse_error(name, face.line, "too many vertices");
        const uint32_t first = static_cast<uint32_t>(soup.vertices.size());
        for (const Vec3& c : face.corners) soup.vertices.push_back(c);
        soup.triangles.push_back({first, first + 1, first + 2});
        if (face.corners[3] != face.corners[2]) soup.triangles.push_back({first, first + 2, first + 3});
        return Status::success();
    };

    while (lines.next(code_line)) {
        const size_t line = lines.line_number();
        int64_t code = 0;
        if (!detail::parse_int64(code_line, code)) return parse_error(name, line, "group code is not an integer: " + quoted(code_line));
        if (!lines.next(value_line)) return parse_error(name, line, "group code without a value");
        const std::string_view value = detail::trim(value_line);
        if (code == 0) {
            CT_RETURN_IF_ERROR(finish_face());
            if (value == "EOF") {
                ended = true;
                break;
            }
            if (value == "SECTION") expect_section_name = true;
            if (value == "ENDSEC") in_entities = false;
            if (in_entities && value == "3DFACE") {
                in_face = true;
                face = Face{};
                face.line = line;
            }
            continue;
        }
        if (code == 2 && expect_section_name) {
            in_entities = value == "ENTITIES";
            expect_section_name = false;
            continue;
        }
        if (!in_face) continue;
        // Coordinates: 10-13 x, 20-23 y, 30-33 z of corners 1-4.
        if (code >= 10 && code <= 33 && code % 10 <= 3) {
            const size_t axis = static_cast<size_t>(code / 10 - 1);
            const size_t corner = static_cast<size_t>(code % 10);
            double v = 0;
            if (!detail::parse_double(value, v)) return parse_error(name, lines.line_number(), "coordinate is not a finite number: " + quoted(value));
            face.corners[corner][static_cast<Eigen::Index>(axis)] = v;
            face.seen[corner][axis] = true;
        }
    }
    if (!ended) return Status::error(Errc::parse, name + ": ends without '0 EOF' (truncated?)");
    if (!soup.vertices.empty()) {
        soup.origin = detail::origin_near(soup.vertices.front());
        for (Vec3& v : soup.vertices) v -= soup.origin;
    }
    // Corners written from one vertex are identical text, hence identical doubles.
    return weld_vertices(soup, 0);
}

Status write_dxf(const std::string& path, const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, encode_dxf(mesh));
    return write_file_atomically(path, std::string_view(bytes));
}

Result<Mesh> read_dxf(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, read_file(path, max_mesh_file_bytes));
    return decode_dxf(bytes, path);
}

}  // namespace contour
