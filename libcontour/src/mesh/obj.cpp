#include "contour/mesh/obj.hpp"

#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "mesh_frame.hpp"
#include "text_scan.hpp"

#include <limits>
#include <vector>

namespace contour {
namespace {

using detail::parse_error;
using detail::quoted;

// An OBJ index: 1-based, or negative counting back from the last element read so far.
bool resolve_index(std::string_view token, size_t count, uint32_t& out)
{
    int64_t index = 0;
    if (!detail::parse_int64(token, index) || index == 0) return false;
    const int64_t resolved = index > 0 ? index - 1 : static_cast<int64_t>(count) + index;
    if (resolved < 0 || resolved >= static_cast<int64_t>(count)) return false;
    out = static_cast<uint32_t>(resolved);
    return true;
}

}  // namespace

Result<std::string> encode_obj(const Mesh& mesh)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    std::string out = "# written by libcontour\n# contour_origin ";
    for (int a = 0; a < 3; ++a) {
        detail::append_number(out, mesh.origin[a]);
        out += a < 2 ? " " : "\n";
    }
    out.reserve(out.size() + mesh.vertices.size() * 64 + mesh.triangles.size() * 40);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = mesh.absolute(v);
        out += "v";
        for (int a = 0; a < 3; ++a) {
            out += ' ';
            detail::append_number(out, p[a]);
        }
        out += '\n';
    }
    for (const Eigen::Vector3f& n : mesh.normals) {
        out += "vn";
        for (int a = 0; a < 3; ++a) {
            out += ' ';
            detail::append_number(out, n[a]);
        }
        out += '\n';
    }
    const bool normals = !mesh.normals.empty();
    for (const auto& t : mesh.triangles) {
        out += "f";
        for (uint32_t index : t) {
            const std::string i = std::to_string(index + 1);
            out += ' ' + i;
            if (normals) out += "//" + i;
        }
        out += '\n';
    }
    return out;
}

Result<Mesh> decode_obj(std::string_view bytes, const std::string& name)
{
    Mesh mesh;
    std::vector<Vec3> absolute;
    std::vector<Eigen::Vector3f> normals;
    std::vector<uint32_t> normal_of;  // per vertex, from the faces
    bool origin_given = false;
    detail::TextLines lines(bytes);
    std::string_view line;
    std::vector<std::string_view> words, parts;
    std::vector<uint32_t> polygon;
    constexpr uint32_t none = std::numeric_limits<uint32_t>::max();
    while (lines.next(line)) {
        const size_t number = lines.line_number();
        detail::split_whitespace(line, words);
        if (words.empty()) continue;
        if (words[0] == "#") {
            if (words.size() == 5 && words[1] == "contour_origin") {
                for (int a = 0; a < 3; ++a)
                    if (!detail::parse_double(words[static_cast<size_t>(a) + 2], mesh.origin[a]))
                        return parse_error(name, number, "contour_origin coordinate is not a number: " +
                                                             quoted(words[static_cast<size_t>(a) + 2]));
                origin_given = true;
            }
        } else if (words[0] == "v" || words[0] == "vn") {
            if (words.size() < 4) return parse_error(name, number, "expected 3 coordinates, got " + std::to_string(words.size() - 1));
            Vec3 p;
            for (int a = 0; a < 3; ++a)
                if (!detail::parse_double(words[static_cast<size_t>(a) + 1], p[a]))
                    return parse_error(name, number, "not a finite number: " + quoted(words[static_cast<size_t>(a) + 1]));
            if (words[0] == "vn") {
                normals.push_back(p.cast<float>());
            } else {
                if (absolute.size() == std::numeric_limits<uint32_t>::max() - 1)
                    return parse_error(name, number, "more than 2^32 - 2 vertices");
                absolute.push_back(p);
                normal_of.push_back(none);
            }
        } else if (words[0] == "f") {
            if (words.size() < 4) return parse_error(name, number, "a face needs at least 3 vertices");
            polygon.clear();
            for (size_t k = 1; k < words.size(); ++k) {
                detail::split(words[k], '/', parts);
                uint32_t v = 0;
                if (parts.size() > 3 || !resolve_index(parts[0], absolute.size(), v))
                    return parse_error(name, number, "bad vertex reference " + quoted(words[k]));
                if (parts.size() == 3 && !parts[2].empty()) {
                    uint32_t n = 0;
                    if (!resolve_index(parts[2], normals.size(), n))
                        return parse_error(name, number, "bad normal reference " + quoted(words[k]));
                    normal_of[v] = n;
                }
                polygon.push_back(v);
            }
            for (size_t k = 1; k + 1 < polygon.size(); ++k) mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
        }
        // Everything else (vt, g, o, s, usemtl, mtllib, l, ...) carries nothing a Mesh holds.
    }
    if (!origin_given && !absolute.empty()) mesh.origin = detail::origin_near(absolute.front());
    mesh.vertices.reserve(absolute.size());
    for (const Vec3& p : absolute) mesh.vertices.push_back(p - mesh.origin);
    // Normals only when every vertex got one.
    bool complete = !absolute.empty();
    for (uint32_t n : normal_of) complete = complete && n != none;
    if (complete)
        for (uint32_t n : normal_of) mesh.normals.push_back(normals[n]);
    return mesh;
}

Status write_obj(const std::string& path, const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, encode_obj(mesh));
    return write_file_atomically(path, std::string_view(bytes));
}

Result<Mesh> read_obj(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, read_file(path, max_mesh_file_bytes));
    return decode_obj(bytes, path);
}

}  // namespace contour
