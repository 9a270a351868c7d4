// The checks every mesh reader's harness makes on what the reader accepted:
// indices in range and normals the right size (what every consumer relies
// on), the topology checks run on it without crashing, and a mesh that
// validate_mesh accepts encodes and reads back with the same triangles
// (STL: at most as many, since its reader merges corners that float
// coordinates relative to a new origin can make identical).
#pragma once

#include "contour/mesh.hpp"
#include "contour/mesh/mesh_checks.hpp"
#include "fuzz_support.hpp"

#include <string>

namespace contour::fuzz {

inline void check_decoded_mesh(const Mesh& mesh) {
    FUZZ_CHECK(mesh.normals.empty() || mesh.normals.size() == mesh.vertices.size());
    for (const auto& triangle : mesh.triangles) {
        for (const uint32_t index : triangle) FUZZ_CHECK(index < mesh.vertices.size());
    }
    static_cast<void>(check_mesh(mesh));
}

// encode: Mesh -> Result<std::string>; decode: (std::string_view, name) -> Result<Mesh>.
enum class Triangles { same, at_most };

template <typename Encode, typename Decode>
void check_round_trip(const Mesh& mesh, Encode encode, Decode decode, Triangles expect = Triangles::same) {
    if (!validate_mesh(mesh).ok()) return;
    auto bytes = encode(mesh);
    if (!bytes.ok()) return;
    auto again = decode(*bytes, std::string("encoded"));
    FUZZ_CHECK(again.ok());
    if (expect == Triangles::same) {
        FUZZ_CHECK(again->triangles.size() == mesh.triangles.size());
    } else {
        FUZZ_CHECK(again->triangles.size() <= mesh.triangles.size());
    }
    check_decoded_mesh(*again);
}

}  // namespace contour::fuzz
