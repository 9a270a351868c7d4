// Binary STL: float coordinates relative to the origin (whole metres) written as the text
// `contour_origin E N RL` at the start of the 80-byte header; other programs show the mesh near
// 0,0,0 and need that shift. STL repeats vertices per triangle: the reader merges identical ones,
// so a closed mesh reads back closed. ASCII STL is refused as unsupported.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <string>
#include <string_view>

namespace contour {

// The file's bytes. Errors: invalid_argument (validate_mesh).
Result<std::string> encode_stl(const Mesh& mesh);
// `name` is what error messages call the file.
Result<Mesh> decode_stl(std::string_view bytes, const std::string& name);

Status write_stl(const std::string& path, const Mesh& mesh);
Result<Mesh> read_stl(const std::string& path);

}  // namespace contour
