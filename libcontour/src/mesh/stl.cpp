#include "contour/mesh/stl.hpp"

#include "binary_io.hpp"
#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "contour/mesh/weld.hpp"
#include "mesh_frame.hpp"
#include "text_scan.hpp"

#include <Eigen/Geometry>

#include <cstdio>
#include <vector>

namespace contour {
namespace {

constexpr size_t header_bytes = 80;
constexpr size_t triangle_bytes = 50;

Status stl_error(const std::string& name, size_t offset, const std::string& problem)
{
    return Status::error(Errc::parse, name + ": byte " + std::to_string(offset) + ": " + problem);
}

}  // namespace

Result<std::string> encode_stl(const Mesh& mesh)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    if (mesh.triangles.size() > 0xFFFFFFFFu)
        return Status::error(Errc::invalid_argument, "STL holds at most 2^32 - 1 triangles");
    const Vec3 shift = detail::float_frame_shift(mesh);
    // Whole metres, so the origin fits the header in full.
    const Vec3 origin = (mesh.origin + shift).array().round();
    const Vec3 to_file = mesh.origin - origin;
    CT_RETURN_IF_ERROR(detail::check_float_coordinates(mesh, to_file, "STL"));
    std::string header = "contour_origin";
    for (int a = 0; a < 3; ++a) {
        header += ' ';
        detail::append_number(header, origin[a]);
    }
    if (header.size() > header_bytes) return Status::error(Errc::invalid_argument, "STL: the origin does not fit the header");
    header.resize(header_bytes, ' ');
    std::string out = header;
    out.reserve(header_bytes + 4 + mesh.triangles.size() * triangle_bytes);
    detail::put_u32(out, static_cast<uint32_t>(mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[t[0]] + to_file, b = mesh.vertices[t[1]] + to_file, c = mesh.vertices[t[2]] + to_file;
        const Vec3 n = (b - a).cross(c - a).normalized();
        for (int k = 0; k < 3; ++k) detail::put_f32(out, n.allFinite() ? static_cast<float>(n[k]) : 0.0f);
        for (const Vec3* p : {&a, &b, &c})
            for (int k = 0; k < 3; ++k) detail::put_f32(out, static_cast<float>((*p)[k]));
        detail::put_u16(out, 0);
    }
    return out;
}

Result<Mesh> decode_stl(std::string_view bytes, const std::string& name)
{
    if (bytes.size() < header_bytes + 4) {
        if (bytes.substr(0, 5) == "solid") return Status::error(Errc::unsupported, name + ": ASCII STL is not supported");
        return Status::error(Errc::parse, name + ": shorter than an STL header (84 bytes)");
    }
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const uint64_t count = detail::get_uint(data + header_bytes, 4);
    if ((bytes.size() - header_bytes - 4) / triangle_bytes < count) {
        if (bytes.substr(0, 5) == "solid") return Status::error(Errc::unsupported, name + ": ASCII STL is not supported");
        return stl_error(name, header_bytes, "claims " + std::to_string(count) + " triangles, the file holds " +
                                                 std::to_string((bytes.size() - header_bytes - 4) / triangle_bytes));
    }

    Mesh soup;
    // The header's origin, when this library wrote the file.
    const std::string_view header = bytes.substr(0, header_bytes);
    if (header.substr(0, 15) == "contour_origin ") {
        std::vector<std::string_view> words;
        detail::split_whitespace(header, words);
        if (words.size() < 4) return stl_error(name, 0, "contour_origin needs three coordinates");
        for (int a = 0; a < 3; ++a)
            if (!detail::parse_double(words[static_cast<size_t>(a) + 1], soup.origin[a]))
                return stl_error(name, 0, "contour_origin coordinate is not a number: " +
                                              detail::quoted(words[static_cast<size_t>(a) + 1]));
    }
    soup.vertices.reserve(static_cast<size_t>(count) * 3);
    soup.triangles.reserve(static_cast<size_t>(count));
    for (uint64_t t = 0; t < count; ++t) {
        const size_t at = header_bytes + 4 + static_cast<size_t>(t) * triangle_bytes;
        const uint32_t first = static_cast<uint32_t>(soup.vertices.size());
        for (int corner = 0; corner < 3; ++corner) {
            const unsigned char* p = data + at + 12 + 12 * static_cast<size_t>(corner);
            const Vec3 v(detail::get_f32(p), detail::get_f32(p + 4), detail::get_f32(p + 8));
            if (!v.allFinite()) return stl_error(name, at, "triangle " + std::to_string(t) + " has a non-finite corner");
            soup.vertices.push_back(v);
        }
        soup.triangles.push_back({first, first + 1, first + 2});
    }
    // Identical floats were one vertex before they were written.
    return weld_vertices(soup, 0);
}

Status write_stl(const std::string& path, const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, encode_stl(mesh));
    return write_file_atomically(path, std::string_view(bytes));
}

Result<Mesh> read_stl(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, read_file(path, max_mesh_file_bytes));
    return decode_stl(bytes, path);
}

}  // namespace contour
