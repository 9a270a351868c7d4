// The STL reader: decode anything, check what it accepts (mesh_fuzz.hpp).
#include "contour/mesh/stl.hpp"
#include "mesh_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    auto mesh = contour::decode_stl(contour::fuzz::as_text(data, size), "fuzz.stl");
    if (!mesh.ok()) return 0;
    contour::fuzz::check_decoded_mesh(*mesh);
    contour::fuzz::check_round_trip(*mesh, [](const contour::Mesh& m) { return contour::encode_stl(m); },
                                    [](std::string_view bytes, const std::string& name) { return contour::decode_stl(bytes, name); },
                                    contour::fuzz::Triangles::at_most);
    return 0;
}
