// DXF R12 (AC1009), hand-written: one 3DFACE entity per triangle on layer OREBODY, absolute
// coordinates in shortest round-trip decimal, the fourth corner repeating the third. The reader
// takes 3DFACE entities of the ENTITIES section (a quad becomes two triangles), merges identical
// corners, ignores other entities; the origin is the first corner rounded to whole metres.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <string>
#include <string_view>

namespace contour {

// The file's bytes. Errors: invalid_argument (validate_mesh).
Result<std::string> encode_dxf(const Mesh& mesh);
// `name` is what error messages call the file.
Result<Mesh> decode_dxf(std::string_view bytes, const std::string& name);

Status write_dxf(const std::string& path, const Mesh& mesh);
Result<Mesh> read_dxf(const std::string& path);

}  // namespace contour
