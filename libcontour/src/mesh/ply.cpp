#include "contour/mesh/ply.hpp"

#include "binary_io.hpp"
#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "mesh_frame.hpp"
#include "text_scan.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace contour {
namespace {

using detail::parse_error;
using detail::quoted;

constexpr size_t max_header_bytes = 65536;

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool scalar_type(std::string_view name, Scalar& type)
{
    static const struct {
        const char* name;
        Scalar type;
    } names[] = {{"char", Scalar::int8},     {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
                 {"uint8", Scalar::uint8},   {"short", Scalar::int16},     {"int16", Scalar::int16},
                 {"ushort", Scalar::uint16}, {"uint16", Scalar::uint16},   {"int", Scalar::int32},
                 {"int32", Scalar::int32},   {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
                 {"float", Scalar::float32}, {"float32", Scalar::float32}, {"double", Scalar::float64},
                 {"float64", Scalar::float64}};
    for (const auto& n : names)
        if (name == n.name) {
            type = n.type;
            return true;
        }
    return false;
}

int scalar_size(Scalar t)
{
    switch (t) {
        case Scalar::int8:
        case Scalar::uint8: return 1;
        case Scalar::int16:
        case Scalar::uint16: return 2;
        case Scalar::int32:
        case Scalar::uint32:
        case Scalar::float32: return 4;
        case Scalar::float64: return 8;
    }
    return 8;
}

double scalar_value(Scalar t, const unsigned char* p)
{
    const auto sign_extend = [](uint64_t v, int bits) {
        const uint64_t sign = uint64_t{1} << (bits - 1);
        return static_cast<double>(static_cast<int64_t>((v ^ sign) - sign));
    };
    switch (t) {
        case Scalar::int8: return sign_extend(p[0], 8);
        case Scalar::uint8: return p[0];
        case Scalar::int16: return sign_extend(detail::get_uint(p, 2), 16);
        case Scalar::uint16: return static_cast<double>(detail::get_uint(p, 2));
        case Scalar::int32: return sign_extend(detail::get_uint(p, 4), 32);
        case Scalar::uint32: return static_cast<double>(detail::get_uint(p, 4));
        case Scalar::float32: return detail::get_f32(p);
        case Scalar::float64: return detail::get_f64(p);
    }
    return 0;
}

struct Property {
    std::string name;
    bool list = false;
    Scalar count_type = Scalar::uint8;  // lists
    Scalar type = Scalar::float32;      // scalars, or list items
};

struct Element {
    std::string name;
    uint64_t count = 0;
    std::vector<Property> properties;
    size_t header_line = 0;
    // Bytes one instance needs at least (a list counts its count only).
    uint64_t min_bytes() const
    {
        uint64_t bytes = 0;
        for (const Property& p : properties) bytes += static_cast<uint64_t>(scalar_size(p.list ? p.count_type : p.type));
        return bytes;
    }
};

struct Header {
    std::vector<Element> elements;
    Vec3 origin = Vec3::Zero();
    size_t body_offset = 0;
};

Result<Header> parse_header(std::string_view bytes, const std::string& name)
{
    const size_t end = bytes.substr(0, max_header_bytes).find("end_header");
    if (bytes.substr(0, 3) != "ply") return Status::error(Errc::parse, name + ":1: not a PLY file (no 'ply' line)");
    if (end == std::string_view::npos)
        return Status::error(Errc::parse, name + ": no 'end_header' in the first " + std::to_string(max_header_bytes) + " bytes");
    size_t body = end + 10;
    if (body < bytes.size() && bytes[body] == '\r') ++body;
    if (body >= bytes.size() || bytes[body] != '\n') {
        if (body != bytes.size()) return Status::error(Errc::parse, name + ": 'end_header' is not followed by a line end");
    } else {
        ++body;
    }

    Header header;
    header.body_offset = body;
    detail::TextLines lines(bytes.substr(0, end));
    std::string_view line;
    std::vector<std::string_view> words;
    bool format_seen = false;
    while (lines.next(line)) {
        const size_t number = lines.line_number();
        detail::split_whitespace(line, words);
        if (words.empty()) continue;
        if (number == 1) {
            if (words.size() != 1 || words[0] != "ply") return parse_error(name, 1, "not a PLY file (no 'ply' line)");
        } else if (words[0] == "format") {
            if (words.size() != 3) return parse_error(name, number, "expected 'format <type> 1.0'");
            if (words[1] != "binary_little_endian")
                return Status::error(Errc::unsupported, name + ":" + std::to_string(number) + ": PLY format " +
                                                            quoted(words[1]) + " is not supported (binary_little_endian only)");
            format_seen = true;
        } else if (words[0] == "comment") {
            if (words.size() == 5 && words[1] == "contour_origin") {
                for (int a = 0; a < 3; ++a)
                    if (!detail::parse_double(words[static_cast<size_t>(a) + 2], header.origin[a]))
                        return parse_error(name, number, "contour_origin coordinate is not a number: " +
                                                             quoted(words[static_cast<size_t>(a) + 2]));
            }
        } else if (words[0] == "obj_info") {
            continue;
        } else if (words[0] == "element") {
            int64_t count = 0;
            if (words.size() != 3 || !detail::parse_int64(words[2], count) || count < 0)
                return parse_error(name, number, "expected 'element <name> <count>'");
            for (const Element& earlier : header.elements)
                if (earlier.name == words[1])
                    return parse_error(name, number, "element " + quoted(words[1]) + " declared twice");
            header.elements.push_back({std::string(words[1]), static_cast<uint64_t>(count), {}, number});
        } else if (words[0] == "property") {
            if (header.elements.empty()) return parse_error(name, number, "property before any element");
            Property p;
            if (words.size() == 5 && words[1] == "list") {
                p.list = true;
                if (!scalar_type(words[2], p.count_type) || !scalar_type(words[3], p.type) ||
                    p.count_type == Scalar::float32 || p.count_type == Scalar::float64)
                    return parse_error(name, number, "bad list property types");
                p.name = std::string(words[4]);
            } else if (words.size() == 3) {
                if (!scalar_type(words[1], p.type)) return parse_error(name, number, "unknown property type " + quoted(words[1]));
                p.name = std::string(words[2]);
            } else {
                return parse_error(name, number, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
            }
            header.elements.back().properties.push_back(p);
        } else {
            return parse_error(name, number, "unknown header keyword " + quoted(words[0]));
        }
    }
    if (!format_seen) return Status::error(Errc::parse, name + ": no 'format' line");
    return header;
}

Status body_error(const std::string& name, size_t offset, const std::string& problem)
{
    return Status::error(Errc::parse, name + ": byte " + std::to_string(offset) + ": " + problem);
}

}  // namespace

Result<std::string> encode_ply(const Mesh& mesh)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    const Vec3 shift = detail::float_frame_shift(mesh);
    CT_RETURN_IF_ERROR(detail::check_float_coordinates(mesh, -shift, "PLY"));
    const Vec3 origin = mesh.origin + shift;
    const bool normals = !mesh.normals.empty();
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by libcontour\ncomment contour_origin ";
    for (int a = 0; a < 3; ++a) {
        detail::append_number(out, origin[a]);
        out += a < 2 ? " " : "\n";
    }
    out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
    out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
    out += "property list uchar uint vertex_indices\nend_header\n";
    out.reserve(out.size() + mesh.vertices.size() * (normals ? 24 : 12) + mesh.triangles.size() * 13);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = mesh.vertices[v] - shift;
        for (int a = 0; a < 3; ++a) detail::put_f32(out, static_cast<float>(p[a]));
        if (normals)
            for (int a = 0; a < 3; ++a) detail::put_f32(out, mesh.normals[v][a]);
    }
    for (const auto& t : mesh.triangles) {
        out.push_back(3);
        for (uint32_t index : t) detail::put_u32(out, index);
    }
    return out;
}

Result<Mesh> decode_ply(std::string_view bytes, const std::string& name)
{
    CT_ASSIGN_OR_RETURN(const Header header, parse_header(bytes, name));
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    size_t at = header.body_offset;
    Mesh mesh;
    mesh.origin = header.origin;
    bool vertices_seen = false;
    bool has_normals = false;

    for (const Element& element : header.elements) {
        // Refuse counts the remaining bytes cannot hold, before reserving anything.
        const uint64_t remaining = bytes.size() - at;
        const uint64_t need = element.min_bytes();
        if (need > 0 && element.count > remaining / need)
            return parse_error(name, element.header_line,
                               "element " + quoted(element.name) + " claims " + std::to_string(element.count) +
                                   " entries, more than the file holds");
        const bool is_vertex = element.name == "vertex";
        const bool is_face = element.name == "face";
        int xyz[3] = {-1, -1, -1}, nxyz[3] = {-1, -1, -1}, indices = -1;
        for (size_t p = 0; p < element.properties.size(); ++p) {
            const std::string& n = element.properties[p].name;
            const bool list = element.properties[p].list;
            for (int a = 0; a < 3; ++a) {
                if (!list && n == std::string(1, static_cast<char>('x' + a))) xyz[a] = static_cast<int>(p);
                if (!list && n == std::string("n") + static_cast<char>('x' + a)) nxyz[a] = static_cast<int>(p);
            }
            if (list && (n == "vertex_indices" || n == "vertex_index")) indices = static_cast<int>(p);
        }
        if (is_vertex) {
            if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
                return parse_error(name, element.header_line, "vertex element without x, y and z");
            if (element.count > std::numeric_limits<uint32_t>::max())
                return parse_error(name, element.header_line, "more than 2^32 - 1 vertices");
            has_normals = nxyz[0] >= 0 && nxyz[1] >= 0 && nxyz[2] >= 0;
            mesh.vertices.reserve(static_cast<size_t>(element.count));
            if (has_normals) mesh.normals.reserve(static_cast<size_t>(element.count));
            vertices_seen = true;
        }
        if (is_face) {
            if (indices < 0) return parse_error(name, element.header_line, "face element without vertex_indices");
            if (!vertices_seen) return parse_error(name, element.header_line, "faces before vertices");
            mesh.triangles.reserve(static_cast<size_t>(element.count));
        }

        // Instances of an element without properties hold no bytes: nothing to read, however many it claims.
        if (element.properties.empty()) continue;
        std::vector<double> scalars(element.properties.size());
        std::vector<uint32_t> polygon;
        for (uint64_t instance = 0; instance < element.count; ++instance) {
            for (size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (!property.list) {
                    const size_t size = static_cast<size_t>(scalar_size(property.type));
                    if (bytes.size() - at < size) return body_error(name, at, "file ends inside " + quoted(element.name));
                    scalars[p] = scalar_value(property.type, data + at);
                    at += size;
                    continue;
                }
                const size_t count_size = static_cast<size_t>(scalar_size(property.count_type));
                if (bytes.size() - at < count_size) return body_error(name, at, "file ends inside " + quoted(element.name));
                const double count = scalar_value(property.count_type, data + at);
                at += count_size;
                const size_t item_size = static_cast<size_t>(scalar_size(property.type));
                const size_t room = (bytes.size() - at) / item_size;  // whole items left
                if (count < 0 || count > static_cast<double>(room))
                    return body_error(name, at, "list of " + std::to_string(static_cast<int64_t>(count)) + " items runs past the end");
                const size_t items = static_cast<size_t>(count);
                if (is_face && static_cast<int>(p) == indices) {
                    if (items < 3) return body_error(name, at, "face " + std::to_string(instance) + " has fewer than 3 vertices");
                    polygon.clear();
                    for (size_t k = 0; k < items; ++k) {
                        const double index = scalar_value(property.type, data + at + k * item_size);
                        if (!(index >= 0 && index < static_cast<double>(mesh.vertices.size())))
                            return body_error(name, at, "face " + std::to_string(instance) + " refers to vertex " +
                                                            std::to_string(static_cast<int64_t>(index)) + " of " +
                                                            std::to_string(mesh.vertices.size()));
                        polygon.push_back(static_cast<uint32_t>(index));
                    }
                    for (size_t k = 1; k + 1 < items; ++k) mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
                }
                at += items * item_size;
            }
            if (is_vertex) {
                const Vec3 p(scalars[static_cast<size_t>(xyz[0])], scalars[static_cast<size_t>(xyz[1])],
                             scalars[static_cast<size_t>(xyz[2])]);
                if (!p.allFinite()) return body_error(name, at, "vertex " + std::to_string(instance) + " is not finite");
                mesh.vertices.push_back(p);
                if (has_normals) {
                    const Eigen::Vector3f n(static_cast<float>(scalars[static_cast<size_t>(nxyz[0])]),
                                            static_cast<float>(scalars[static_cast<size_t>(nxyz[1])]),
                                            static_cast<float>(scalars[static_cast<size_t>(nxyz[2])]));
                    if (!n.allFinite()) return body_error(name, at, "normal " + std::to_string(instance) + " is not finite");
                    mesh.normals.push_back(n);
                }
            }
        }
    }
    if (!vertices_seen) return Status::error(Errc::parse, name + ": no vertex element");
    return mesh;
}

Status write_ply(const std::string& path, const Mesh& mesh)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, encode_ply(mesh));
    return write_file_atomically(path, std::string_view(bytes));
}

Result<Mesh> read_ply(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string bytes, read_file(path, max_mesh_file_bytes));
    return decode_ply(bytes, path);
}

}  // namespace contour
