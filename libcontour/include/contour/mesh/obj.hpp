// Wavefront OBJ: absolute coordinates in shortest round-trip decimal, `vn` normals when the mesh has
// them, a `# contour_origin` comment. The reader takes v, vn and f (v, v/t, v//n, v/t/n, negative
// indices), fans polygons, ignores everything else; without the comment the origin is the first
// vertex rounded to whole metres.
#pragma once

#include "contour/mesh.hpp"
#include "contour/status.hpp"

#include <string>
#include <string_view>

namespace contour {

// The file's bytes. Errors: invalid_argument (validate_mesh).
Result<std::string> encode_obj(const Mesh& mesh);
// `name` is what error messages call the file.
Result<Mesh> decode_obj(std::string_view bytes, const std::string& name);

Status write_obj(const std::string& path, const Mesh& mesh);
Result<Mesh> read_obj(const std::string& path);

}  // namespace contour
