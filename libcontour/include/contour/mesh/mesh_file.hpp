// Mesh files, the format chosen by the extension: .ply (binary), .obj, .stl (binary), .dxf
// (3DFACE), .dtm (Surpac: writes NAME.dtm and the points it refers to, NAME.str).
//
// Mine-grid coordinates survive every format to well under a centimetre: the text formats
// (OBJ, DXF, Surpac) hold absolute coordinates in shortest round-trip decimal; the float
// formats (PLY, STL) hold coordinates relative to an origin in whole metres near the mesh's
// middle and record that origin (PLY: a `comment contour_origin E N RL` header line; STL: the
// same text in the 80-byte header). Every file is written through write_file_atomically, so no
// partial file is ever left under the final name. Each format's header (ply.hpp, obj.hpp,
// stl.hpp, dxf.hpp, surpac.hpp) describes its layout.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <cstdint>
#include <string>

namespace contour {

enum class MeshFormat : int32_t { ply = 0, obj = 1, stl = 2, dxf = 3, surpac_dtm = 4 };

// From the extension, case-insensitive. Errors: invalid_argument naming the extension.
Result<MeshFormat> mesh_format_from_path(const std::string& path);

// Errors: invalid_argument (extension, a mesh validate_mesh refuses), io.
Status save_mesh(const std::string& path, const Mesh& mesh);

// For tests, round trips and importing. Errors: io, parse (one line: "file:line: problem", or
// "file: byte N: problem" for binary files), out_of_memory (beyond max_mesh_file_bytes),
// unsupported (a valid variant not handled: ASCII or big-endian PLY, ASCII STL).
Result<Mesh> load_mesh(const std::string& path);

// Readers refuse larger files before reading them.
inline constexpr int64_t max_mesh_file_bytes = int64_t{1} << 30;

}  // namespace contour
