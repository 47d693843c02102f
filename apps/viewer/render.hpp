// SPDX-License-Identifier: MIT
// rota-viewer's drawing: the scene through OpenGL 3.3 core (gl.hpp) into the current framebuffer. The
// lit mesh, the floor grid under it, the axes, the drag's circle, the comparison's copies and trails,
// and text (stb_easy_font).
#pragma once

#include <string>

#include "gl.hpp"
#include "scene.hpp"

namespace rota_viewer {

class renderer {
public:
    // Compiles the shaders and creates the vertex arrays; false with the reason in `error`.
    bool create(std::string& error);
    // Draws one frame of `s` (recomputing its mesh first when it changed).
    void draw(scene& s);

private:
    GLuint mesh_program_ = 0, line_program_ = 0;
    vertex_array mesh_vao_{}, line_vao_{};
    int uploaded_version_ = -1;

    void upload_mesh(scene& s);
    void draw_mesh(const scene& s, const mat4d& model, const vec3d& color);
    void draw_batch(const std::vector<gl_vertex>& v, const mat4d& mvp, GLenum primitive);
    void draw_view_mode(const scene& s, std::vector<gl_vertex>& text);
    void draw_compare_mode(const scene& s, std::vector<gl_vertex>& text);
};

}  // namespace rota_viewer
