// SKETCH.json: how one sketch sits in the mine grid, read by `contour georef --sketch`.
// The format, every key and the errors: docs/GEOREF.md and docs/FILE_FORMATS.md.
//
//   {"sketch_id": 12, "station": "L1000-XC03", "kind": "face",
//    "drift": {"station_point": [520000, 6700000, 1000], "azimuth_deg": 30, "face_distance": 12.5},
//    "scale": {"metres_per_pixel": 0.005, "reference": {"pixel": [812, 1500], "sketch": [0, 0]}}}
//
// Strict JSON: unknown or misplaced keys, duplicate keys, wrong types, missing
// required keys and trailing text are refused, each error one line
// "<file>:<line>:<column>: <problem>" (Errc::parse); a file over
// kMaxSketchJsonBytes is refused before parsing (Errc::out_of_memory).
#pragma once

#include "contour/georef/georeference.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace contour::georef {

inline constexpr int64_t kMaxSketchJsonBytes = int64_t{1} << 20;  // 1 MiB: a sketch description is a few hundred bytes

Result<SketchDescription> read_sketch_json(const std::string& path);
Result<SketchDescription> parse_sketch_json(std::string_view text, std::string_view display_name);

}  // namespace contour::georef
