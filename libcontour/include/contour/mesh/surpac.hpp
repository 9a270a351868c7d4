// Surpac DTM: a .str string file holding the points and a .dtm file holding triangles that
// refer to those points by their 1-based position in the .str.
//
// .str: a header record `name,dd-Mmm-yy,,description`, an axis record `0, 0.000, ...`, one
// record `1, Y, X, Z,` per vertex (northing before easting), a null record `0, 0.000, 0.000,
// 0.000,` ending the string and `0, 0.000, 0.000, 0.000, END`. .dtm: a header whose first
// field names the .str, the record `0, 0.000, 0.000, 0.000, END`, `OBJECT, 1,`,
// `TRISOLATION, 1, neighbours=no,validated=true,closed=yes`, one record `id, a, b, c,` per
// triangle, `END`. Triangles keep the mesh's order (counter-clockwise seen from outside).
// Coordinates are absolute, in shortest round-trip decimal.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <string>
#include <string_view>

namespace contour {

struct SurpacFiles {
    std::string str;
    std::string dtm;
};

// `str_file_name` is the name the .dtm refers to (no directory). Errors: invalid_argument.
Result<SurpacFiles> encode_surpac(const Mesh& mesh, const std::string& str_file_name);
// The reader takes every string record with a non-zero string number as a point (extra fields
// ignored) and every TRISOLATION's triangles (3 or 6 neighbour fields after the id); the
// origin is the first point rounded to whole metres.
Result<Mesh> decode_surpac(std::string_view str_text, const std::string& str_name, std::string_view dtm_text,
                           const std::string& dtm_name);

// Writes STEM.str, then STEM.dtm (each atomically; a failure on the second leaves a complete
// but unreferenced .str). `dtm_path` must end in .dtm.
Status write_surpac_dtm(const std::string& dtm_path, const Mesh& mesh);
// Reads the .dtm and the .str its header names, from the same directory.
Result<Mesh> read_surpac_dtm(const std::string& dtm_path);

}  // namespace contour
