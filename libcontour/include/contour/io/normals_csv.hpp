// N.csv: the normals `contour model --normals-out` writes.
//
//   polyline_id,vertex,x,y,z,nx,ny,nz
//
// One row for every vertex of every polyline, in order (vertex = 0-based index
// as in PINS.csv; a closed polyline's repeated P.csv row is not a vertex), with
// the vertex position and its final unit normal, pointing out of the body.
// docs/FILE_FORMATS.md has the contract and the errors.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contour::io {

struct VertexNormal {
    int64_t polyline_id = 0;
    int64_t vertex = 0;
    Vec3 position = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
};

// normals[i][j] belongs to polylines[i].points[j]. Errc::invalid_argument when
// the counts differ or a value is not finite.
Result<std::string> format_normals_csv(std::span<const Polyline3> polylines,
                                       std::span<const std::vector<Vec3>> normals);
Status write_normals_csv(const std::string& path, std::span<const Polyline3> polylines,
                         std::span<const std::vector<Vec3>> normals);  // atomically

// For tests and round trips: rows must come polyline by polyline (contiguous
// ids) with vertex 0, 1, 2, ... in order, and finite values.
Result<std::vector<VertexNormal>> read_normals_csv(const std::string& path);
Result<std::vector<VertexNormal>> parse_normals_csv(std::string_view text, std::string_view display_name);

}  // namespace contour::io
