#include "contour/io/normals_csv.hpp"

#include "contour/atomic_file.hpp"
#include "contour/io/csv_limits.hpp"
#include "csv_format.hpp"
#include "csv_scanner.hpp"

#include <unordered_set>

namespace contour::io {
namespace {

constexpr std::string_view kHeader = "polyline_id,vertex,x,y,z,nx,ny,nz";
constexpr std::string_view kFieldNames[] = {"x", "y", "z", "nx", "ny", "nz"};

}  // namespace

Result<std::string> format_normals_csv(std::span<const Polyline3> polylines, std::span<const std::vector<Vec3>> normals)
{
    const auto refuse = [](const std::string& problem) { return Status::error(Errc::invalid_argument, problem); };
    if (normals.size() != polylines.size()) {
        return refuse(std::to_string(normals.size()) + " normal lists for " + std::to_string(polylines.size()) +
                      " polylines");
    }
    std::string out(kHeader);
    out += '\n';
    for (size_t i = 0; i < polylines.size(); ++i) {
        const Polyline3& polyline = polylines[i];
        const std::string which = "polyline " + std::to_string(polyline.id);
        if (normals[i].size() != polyline.points.size()) {
            return refuse(which + ": " + std::to_string(normals[i].size()) + " normals for " +
                          std::to_string(polyline.points.size()) + " vertices");
        }
        for (size_t vertex = 0; vertex < polyline.points.size(); ++vertex) {
            const Vec3& position = polyline.points[vertex];
            const Vec3& normal = normals[i][vertex];
            if (!position.allFinite() || !normal.allFinite()) {
                return refuse(which + " vertex " + std::to_string(vertex) + ": a value is not finite");
            }
            detail::append_integer(out, polyline.id);
            out += ',';
            detail::append_integer(out, static_cast<int64_t>(vertex));
            for (const Vec3* vector : {&position, &normal}) {
                for (int axis = 0; axis < 3; ++axis) {
                    out += ',';
                    detail::append_number(out, (*vector)[axis]);
                }
            }
            out += '\n';
        }
    }
    return out;
}

Status write_normals_csv(const std::string& path, std::span<const Polyline3> polylines,
                         std::span<const std::vector<Vec3>> normals)
{
    CT_ASSIGN_OR_RETURN(const std::string text, format_normals_csv(polylines, normals));
    return write_file_atomically(path, std::string_view(text));
}

Result<std::vector<VertexNormal>> read_normals_csv(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path, kMaxCsvBytes));
    return parse_normals_csv(text, path);
}

Result<std::vector<VertexNormal>> parse_normals_csv(std::string_view text, std::string_view display_name)
{
    CT_RETURN_IF_ERROR(detail::check_csv_size(text, display_name));
    detail::CsvScanner scanner(text, display_name);
    CT_RETURN_IF_ERROR(scanner.expect_header(kHeader));

    std::vector<VertexNormal> rows;
    std::unordered_set<int64_t> finished_ids;
    while (true) {
        CT_ASSIGN_OR_RETURN(const bool has_row, scanner.next_row(8));
        if (!has_row) break;
        VertexNormal row;
        CT_ASSIGN_OR_RETURN(row.polyline_id, scanner.integer(0, "polyline_id"));
        CT_ASSIGN_OR_RETURN(row.vertex, scanner.integer(1, "vertex"));
        for (int axis = 0; axis < 3; ++axis) {
            CT_ASSIGN_OR_RETURN(row.position[axis], scanner.number(2 + axis, kFieldNames[axis]));
            CT_ASSIGN_OR_RETURN(row.normal[axis], scanner.number(5 + axis, kFieldNames[3 + axis]));
        }
        if (!row.position.allFinite()) return scanner.error("coordinate is not finite");
        if (!row.normal.allFinite()) return scanner.error("normal is not finite");

        const bool continues = !rows.empty() && rows.back().polyline_id == row.polyline_id;
        if (!continues) {
            if (!rows.empty()) finished_ids.insert(rows.back().polyline_id);
            if (finished_ids.contains(row.polyline_id)) {
                return scanner.error("polyline " + std::to_string(row.polyline_id) +
                                     " appears again after other polylines");
            }
        }
        const int64_t expected_vertex = continues ? rows.back().vertex + 1 : 0;
        if (row.vertex != expected_vertex) {
            return scanner.error("expected vertex " + std::to_string(expected_vertex) + " of polyline " +
                                 std::to_string(row.polyline_id) + ", got " + std::to_string(row.vertex));
        }
        rows.push_back(row);
    }
    return rows;
}

}  // namespace contour::io
