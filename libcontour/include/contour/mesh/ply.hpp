// Binary little-endian PLY: float x y z relative to the origin in the `comment contour_origin`
// line (whole metres), float nx ny nz when the mesh has normals, faces as uchar-counted uint lists.
// The reader takes any scalar property types, skips other elements and properties, fans faces of
// more than three vertices, and uses the origin comment when present (else zero).
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <string>
#include <string_view>

namespace contour {

// The file's bytes. Errors: invalid_argument (validate_mesh).
Result<std::string> encode_ply(const Mesh& mesh);
// `name` is what error messages call the file.
Result<Mesh> decode_ply(std::string_view bytes, const std::string& name);

Status write_ply(const std::string& path, const Mesh& mesh);
Result<Mesh> read_ply(const std::string& path);

}  // namespace contour
