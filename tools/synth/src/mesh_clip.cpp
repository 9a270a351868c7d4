#include "contour/synth/mesh_clip.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace contour::synth {

Mesh clip_to_box(const Mesh& mesh, const Eigen::Matrix3d& to_frame, const Eigen::AlignedBox3d& box)
{
    Mesh out;
    out.origin = mesh.origin;
    std::vector<int64_t> remap(mesh.vertices.size(), -1);
    for (const auto& t : mesh.triangles) {
        if (!std::all_of(t.begin(), t.end(), [&](uint32_t v) { return box.contains(to_frame * mesh.absolute(v)); }))
            continue;
        std::array<uint32_t, 3> kept{};
        for (size_t c = 0; c < 3; ++c) {
            if (remap[t[c]] < 0) {
                remap[t[c]] = static_cast<int64_t>(out.vertices.size());
                out.vertices.push_back(mesh.vertices[t[c]]);
            }
            kept[c] = static_cast<uint32_t>(remap[t[c]]);
        }
        out.triangles.push_back(kept);
    }
    return out;
}

}  // namespace contour::synth
