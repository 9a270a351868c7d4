// The model's mesh drawn by the GPU with a depth buffer, inside ImGui's draw
// lists. Sorting and projecting every triangle on the UI thread cost it 90 ms a
// frame for a 93 000-triangle body; the GPU keeps the mesh in a buffer,
// uploaded once per model version, and shades each face from its screen-space
// slope, so a frame costs the UI thread one draw call whatever the mesh's size.
#pragma once

#include "orbit_view.hpp"
#include "session.hpp"

#include <imgui.h>

#include <deque>
#include <string>

namespace contour::tablet {

struct MeshViewport {
    float left, top, width, height;  // ImGui's coordinates
};

class MeshRenderer {
public:
    MeshRenderer() = default;
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;
    ~MeshRenderer();  // needs the GL context still current

    // Before ImGui::NewFrame: forgets the last frame's draws.
    void begin_frame() { draws_.clear(); }
    // Adds the scene's mesh to `list` as seen through `view` in `viewport` (uploading it if it changed).
    // Empty when the GPU program could not be built (error() says why).
    void draw(ImDrawList* list, const Scene& scene, const OrbitView& view, const MeshViewport& viewport);
    const std::string& error() const { return error_; }

private:
    struct Draw {
        MeshRenderer* renderer;
        float rows[9];      // world (relative to the scene's origin) to right, up, depth
        float scale[2];     // to normalised device coordinates
        float offset[2];    // the pan, in normalised device coordinates
        float depth_scale;  // depth to -1..1
        MeshViewport viewport;
        int count;
    };
    static void render(const ImDrawList* list, const ImDrawCmd* command);
    bool ready();
    void upload(const Scene& scene);

    std::deque<Draw> draws_;  // stable addresses: ImGui keeps pointers to them until the frame is rendered
    unsigned program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0;
    int rows_location_ = -1, scale_location_ = -1, offset_location_ = -1, depth_location_ = -1;
    uint64_t uploaded_generation_ = 0;
    int index_count_ = 0;
    bool tried_ = false;
    std::string error_;
};

}  // namespace contour::tablet
