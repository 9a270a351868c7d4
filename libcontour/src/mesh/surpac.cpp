#include "contour/mesh/surpac.hpp"

#include "contour/atomic_file.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "contour/mesh/mesh_file.hpp"
#include "mesh_frame.hpp"
#include "text_scan.hpp"

#include <array>
#include <cstdio>
#include <ctime>
#include <limits>
#include <vector>

namespace contour {
namespace {

using detail::parse_error;
using detail::quoted;

// "dd-Mmm-yy", the date field Surpac writes in headers.
std::string today()
{
    static const char* months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%02d-%s-%02d", utc.tm_mday, months[utc.tm_mon % 12], utc.tm_year % 100);
    return buffer;
}

std::string stem_of(const std::string& file_name)
{
    const size_t dot = file_name.rfind('.');
    return dot == std::string::npos ? file_name : file_name.substr(0, dot);
}

bool is_end_record(const std::vector<std::string_view>& fields)
{
    for (std::string_view f : fields)
        if (detail::trim(f) == "END") return true;
    return false;
}

Result<std::vector<Vec3>> parse_points(std::string_view text, const std::string& name)
{
    detail::TextLines lines(text);
    std::string_view line;
    std::vector<std::string_view> fields;
    std::vector<Vec3> points;
    bool ended = false;
    if (!lines.next(line)) return Status::error(Errc::parse, name + ": empty string file");
    while (lines.next(line)) {
        const size_t number = lines.line_number();
        if (detail::trim(line).empty()) continue;
        detail::split(line, ',', fields);
        if (fields.size() < 4) return parse_error(name, number, "expected 'string, Y, X, Z', got " + std::to_string(fields.size()) + " fields");
        int64_t string_number = 0;
        if (!detail::parse_int64(fields[0], string_number) || string_number < 0)
            return parse_error(name, number, "string number is not a non-negative integer: " + quoted(fields[0]));
        if (string_number == 0) {
            if (is_end_record(fields)) {
                ended = true;
                break;
            }
            continue;  // the axis record, or a null record ending a string
        }
        Vec3 p;  // Y (northing), X (easting), Z
        double y = 0, x = 0, z = 0;
        if (!detail::parse_double(fields[1], y) || !detail::parse_double(fields[2], x) || !detail::parse_double(fields[3], z))
            return parse_error(name, number, "coordinate is not a finite number");
        if (points.size() == std::numeric_limits<uint32_t>::max()) return parse_error(name, number, "more than 2^32 - 1 points");
        points.emplace_back(x, y, z);
    }
    if (!ended) return Status::error(Errc::parse, name + ": no end record '0, 0.000, 0.000, 0.000, END' (truncated?)");
    return points;
}

}  // namespace

Result<SurpacFiles> encode_surpac(const Mesh& mesh, const std::string& str_file_name)
{
    CT_RETURN_IF_ERROR(validate_mesh(mesh));
    if (str_file_name.empty() || str_file_name.find_first_of("/,\n\r") != std::string::npos)
        return Status::error(Errc::invalid_argument, "Surpac string file name must be a plain file name");
    const std::string date = today();
    SurpacFiles files;
    std::string& str = files.str;
    str.reserve(128 + mesh.vertices.size() * 56);
    str += stem_of(str_file_name) + "," + date + ",,libcontour mesh points\n";
    str += "0, 0.000, 0.000, 0.000, 0.000, 0.000, 0.000\n";
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 p = mesh.absolute(v);
        str += "1, ";
        detail::append_number(str, p.y());
        str += ", ";
        detail::append_number(str, p.x());
        str += ", ";
        detail::append_number(str, p.z());
        str += ",\n";
    }
    str += "0, 0.000, 0.000, 0.000,\n0, 0.000, 0.000, 0.000, END\n";

    std::string& dtm = files.dtm;
    dtm.reserve(128 + mesh.triangles.size() * 32);
    dtm += str_file_name + "," + date + ",,libcontour mesh triangles\n";
    dtm += "0, 0.000, 0.000, 0.000, END\nOBJECT, 1,\nTRISOLATION, 1, neighbours=no,validated=true,closed=yes\n";
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        dtm += std::to_string(t + 1);
        for (uint32_t index : mesh.triangles[t]) dtm += ", " + std::to_string(index + 1);
        dtm += ",\n";
    }
    dtm += "END\n";
    return files;
}

Result<Mesh> decode_surpac(std::string_view str_text, const std::string& str_name, std::string_view dtm_text,
                           const std::string& dtm_name)
{
    CT_ASSIGN_OR_RETURN(const std::vector<Vec3> points, parse_points(str_text, str_name));
    Mesh mesh;
    if (!points.empty()) mesh.origin = detail::origin_near(points.front());
    mesh.vertices.reserve(points.size());
    for (const Vec3& p : points) mesh.vertices.push_back(p - mesh.origin);

    detail::TextLines lines(dtm_text);
    std::string_view line;
    std::vector<std::string_view> fields;
    bool in_triangles = false;
    bool ended = false;
    if (!lines.next(line)) return Status::error(Errc::parse, dtm_name + ": empty DTM file");
    while (lines.next(line)) {
        const size_t number = lines.line_number();
        const std::string_view trimmed = detail::trim(line);
        if (trimmed.empty()) continue;
        detail::split(trimmed, ',', fields);
        const std::string_view first = detail::trim(fields[0]);
        if (first == "END") {
            ended = true;
            break;
        }
        if (first == "OBJECT") {
            in_triangles = false;
            continue;
        }
        if (first == "TRISOLATION") {
            in_triangles = true;
            continue;
        }
        if (!in_triangles) continue;  // the axis record
        // id, a, b, c and optionally three neighbours; a trailing comma leaves an empty field.
        size_t count = fields.size();
        if (count > 0 && detail::trim(fields[count - 1]).empty()) --count;
        if (count != 4 && count != 7)
            return parse_error(dtm_name, number, "expected 'id, a, b, c' (and 3 neighbours), got " + std::to_string(count) + " fields");
        std::array<uint32_t, 3> triangle{};
        for (size_t k = 0; k < 3; ++k) {
            int64_t index = 0;
            if (!detail::parse_int64(fields[k + 1], index) || index < 1 || index > static_cast<int64_t>(points.size()))
                return parse_error(dtm_name, number, "point " + quoted(detail::trim(fields[k + 1])) + " is not in 1.." +
                                                         std::to_string(points.size()));
            triangle[k] = static_cast<uint32_t>(index - 1);
        }
        mesh.triangles.push_back(triangle);
    }
    if (!ended) return Status::error(Errc::parse, dtm_name + ": no END line (truncated?)");
    return mesh;
}

Status write_surpac_dtm(const std::string& dtm_path, const Mesh& mesh)
{
    if (dtm_path.size() < 4 || (dtm_path.substr(dtm_path.size() - 4) != ".dtm" && dtm_path.substr(dtm_path.size() - 4) != ".DTM"))
        return Status::error(Errc::invalid_argument, "a Surpac DTM path must end in .dtm: " + dtm_path);
    const std::string str_path = dtm_path.substr(0, dtm_path.size() - 4) + ".str";
    const size_t slash = str_path.rfind('/');
    const std::string str_name = slash == std::string::npos ? str_path : str_path.substr(slash + 1);
    CT_ASSIGN_OR_RETURN(const SurpacFiles files, encode_surpac(mesh, str_name));
    CT_RETURN_IF_ERROR(write_file_atomically(str_path, std::string_view(files.str)));
    return write_file_atomically(dtm_path, std::string_view(files.dtm));
}

Result<Mesh> read_surpac_dtm(const std::string& dtm_path)
{
    CT_ASSIGN_OR_RETURN(const std::string dtm, read_file(dtm_path, max_mesh_file_bytes));
    detail::TextLines lines(dtm);
    std::string_view header;
    if (!lines.next(header)) return Status::error(Errc::parse, dtm_path + ": empty DTM file");
    std::vector<std::string_view> fields;
    detail::split(header, ',', fields);
    const std::string str_name(detail::trim(fields[0]));
    // Only a file beside the .dtm: a header is data, not a path to follow anywhere.
    if (str_name.empty() || str_name.find('/') != std::string::npos || str_name == "." || str_name == "..")
        return parse_error(dtm_path, 1, "the header does not name a string file beside the DTM: " + quoted(str_name));
    const size_t slash = dtm_path.rfind('/');
    const std::string str_path = (slash == std::string::npos ? std::string() : dtm_path.substr(0, slash + 1)) + str_name;
    CT_ASSIGN_OR_RETURN(const std::string str, read_file(str_path, max_mesh_file_bytes));
    return decode_surpac(str, str_path, dtm, dtm_path);
}

}  // namespace contour
