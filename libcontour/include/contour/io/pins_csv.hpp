// PINS.csv: a-priori normals, read by `contour model --pins`.
//
//   polyline_id,vertex,nx,ny,nz
//
// vertex is the 0-based index of a vertex within its polyline (as stored: a
// closed polyline's repeated last row of P.csv is not a vertex of its own); the
// normal is given to the segment that starts at that vertex. A file with only
// the header pins nothing. docs/FILE_FORMATS.md has the contract and the errors.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contour::io {

struct PinRecord {
    int64_t polyline_id = 0;
    int64_t vertex = 0;          // the pinned segment starts here
    Vec3 normal = Vec3::Zero();  // as written, not normalised
    int64_t line = 0;            // in the file, for messages; 0 when not from a file
};

// Checks the file on its own: header, fields, numbers, finite normals, vertex
// >= 0, no segment pinned twice.
Result<std::vector<PinRecord>> read_pins_csv(const std::string& path);
Result<std::vector<PinRecord>> parse_pins_csv(std::string_view text, std::string_view display_name);

// Checks pins against the polylines they pin: unknown id, vertex out of range,
// a vertex that starts no segment (the last of an open polyline), a zero or
// non-finite normal. Errors name display_name and each record's line.
Status validate_pins(std::span<const PinRecord> pins, std::span<const Polyline3> polylines,
                     std::string_view display_name);

Result<std::string> format_pins_csv(std::span<const PinRecord> pins);
Status write_pins_csv(const std::string& path, std::span<const PinRecord> pins);  // atomically

}  // namespace contour::io
