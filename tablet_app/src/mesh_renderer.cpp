#include "mesh_renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <vector>

namespace contour::tablet {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform vec3 rows[3];
uniform vec2 scale;
uniform vec2 offset;
uniform float depth_scale;
out vec3 view_position;
void main()
{
    view_position = vec3(dot(rows[0], position), dot(rows[1], position), dot(rows[2], position));
    gl_Position = vec4(view_position.xy * scale + offset, view_position.z * depth_scale, 1.0);
}
)";

// Flat shading from the face's slope on screen; two-sided, so an open or inside-out surface still reads.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 view_position;
out vec4 colour;
void main()
{
    vec3 n = normalize(cross(dFdx(view_position), dFdy(view_position)));
    float light = 0.25 + 0.75 * abs(n.z);
    colour = vec4(vec3(230.0, 120.0, 40.0) / 255.0 * light, 1.0);
}
)";

unsigned compile(unsigned kind, const char* source, std::string& error)
{
    const unsigned shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    char log[512] = "";
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string("the mesh shader does not compile: ") + log;
    glDeleteShader(shader);
    return 0;
}

}  // namespace

MeshRenderer::~MeshRenderer()
{
    if (program_ != 0) glDeleteProgram(program_);
    if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
    if (ebo_ != 0) glDeleteBuffers(1, &ebo_);
    if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
}

bool MeshRenderer::ready()
{
    if (tried_) return program_ != 0;
    tried_ = true;
    const unsigned vertex = compile(GL_VERTEX_SHADER, kVertexShader, error_);
    const unsigned fragment = vertex != 0 ? compile(GL_FRAGMENT_SHADER, kFragmentShader, error_) : 0;
    if (fragment == 0) {
        if (vertex != 0) glDeleteShader(vertex);
        return false;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        error_ = "the mesh shader does not link";
        glDeleteProgram(program_);
        program_ = 0;
        return false;
    }
    rows_location_ = glGetUniformLocation(program_, "rows");
    scale_location_ = glGetUniformLocation(program_, "scale");
    offset_location_ = glGetUniformLocation(program_, "offset");
    depth_location_ = glGetUniformLocation(program_, "depth_scale");
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
    return true;
}

void MeshRenderer::upload(const Scene& scene)
{
    // Floats are safe here: the vertices are relative to the scene's origin, not mine-grid coordinates.
    std::vector<float> positions(scene.vertices.begin(), scene.vertices.end());
    GLint vao = 0, array_buffer = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.triangles.size() * sizeof(uint32_t)),
                 scene.triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(static_cast<GLuint>(vao));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(array_buffer));
    index_count_ = static_cast<int>(scene.triangles.size());
    uploaded_generation_ = scene.mesh_generation;
}

void MeshRenderer::draw(ImDrawList* list, const Scene& scene, const OrbitView& view, const MeshViewport& viewport)
{
    if (scene.triangles.empty() || !ready()) return;
    if (uploaded_generation_ != scene.mesh_generation) upload(scene);
    // OrbitView::project on the GPU: its rotation, then its scale and pan in normalised coordinates.
    const std::array<double, 9> rows = view.rows();
    const double scale = view.pixels_per_unit(viewport.width, viewport.height, scene.radius);
    Draw& d = draws_.emplace_back();
    d.renderer = this;
    for (int i = 0; i < 9; ++i) d.rows[i] = static_cast<float>(rows[i]);
    d.scale[0] = static_cast<float>(scale / (0.5 * viewport.width));
    d.scale[1] = static_cast<float>(scale / (0.5 * viewport.height));
    d.offset[0] = static_cast<float>(view.pan_x / (0.5 * viewport.width));
    d.offset[1] = static_cast<float>(-view.pan_y / (0.5 * viewport.height));
    d.depth_scale = static_cast<float>(1.0 / (1.5 * std::max(scene.radius, 1e-9)));  // the whole sphere, with room
    d.viewport = viewport;
    d.count = index_count_;
    list->AddCallback(&MeshRenderer::render, &d);
    list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void MeshRenderer::render(const ImDrawList*, const ImDrawCmd* command)
{
    const Draw& d = *static_cast<const Draw*>(command->UserCallbackData);
    const MeshRenderer& r = *d.renderer;
    const ImGuiIO& io = ImGui::GetIO();
    const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
    const float height = io.DisplaySize.y;
    // GL counts rows from the bottom.
    glViewport(static_cast<GLint>(d.viewport.left * sx),
               static_cast<GLint>((height - d.viewport.top - d.viewport.height) * sy),
               static_cast<GLsizei>(d.viewport.width * sx), static_cast<GLsizei>(d.viewport.height * sy));
    const ImVec4& clip = command->ClipRect;
    glEnable(GL_SCISSOR_TEST);
    glScissor(static_cast<GLint>(clip.x * sx), static_cast<GLint>((height - clip.w) * sy),
              static_cast<GLsizei>((clip.z - clip.x) * sx), static_cast<GLsizei>((clip.w - clip.y) * sy));
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(r.program_);
    glUniform3fv(r.rows_location_, 3, d.rows);
    glUniform2fv(r.scale_location_, 1, d.scale);
    glUniform2fv(r.offset_location_, 1, d.offset);
    glUniform1f(r.depth_location_, d.depth_scale);
    glBindVertexArray(r.vao_);
    glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_DEPTH_TEST);
    // ImGui's backend sets its own state again (ImDrawCallback_ResetRenderState follows).
}

}  // namespace contour::tablet
