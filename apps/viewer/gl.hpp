// SPDX-License-Identifier: MIT
// rota-viewer's OpenGL plumbing, kept small: two shader programs (lit meshes, coloured lines and 2-D
// text), one vertex array for the mesh and one for everything drawn as lines or flat triangles, and
// an offscreen framebuffer for --screenshot. OpenGL 3.3 core; functions come from libepoxy. Matrices
// are rota's (column-major, as GL expects), converted to float when uploaded.
#pragma once

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <rota/core/mat.hpp>
#include <rota/core/vec.hpp>

namespace rota_viewer {

// A vertex of the mesh (position, normal) or of a line / text batch (position, colour).
struct gl_vertex {
    float x, y, z;
    float a, b, c;
};

inline std::array<float, 16> to_gl(const rota::mat4d& m) {
    std::array<float, 16> out{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            out[static_cast<std::size_t>(4 * c + r)] =
                static_cast<float>(m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
    return out;
}
inline std::array<float, 9> to_gl(const rota::mat3d& m) {
    std::array<float, 9> out{};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out[static_cast<std::size_t>(3 * c + r)] =
                static_cast<float>(m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)));
    return out;
}

// Lit meshes, in view space: a key light above and right of the camera, a weaker fill light from the
// left, and a sky-and-ground ambient term (brighter on faces turned up on screen), so that the sides
// a key light grazes stay readable; a small specular highlight. Both faces are lit (the back face
// with the flipped normal, so a shape turned inside out by a deformer stays readable).
// normal_matrix is cof(MV) = det(MV) MV^-T (rota::cofactor): defined for singular matrices, which the
// matrix-lerp copies of the compare mode come close to.
constexpr const char* mesh_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model_view;
uniform mat4 projection;
uniform mat3 normal_matrix;
out vec3 v_position;
out vec3 v_normal;
void main() {
    vec4 p = model_view * vec4(position, 1.0);
    v_position = p.xyz;
    v_normal = normal_matrix * normal;
    gl_Position = projection * p;
}
)";
constexpr const char* mesh_fragment_shader = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
uniform vec3 color;
out vec4 frag_color;
void main() {
    float len = length(v_normal);
    vec3 n = len > 1e-20 ? v_normal / len : vec3(0.0, 0.0, 1.0);
    if (!gl_FrontFacing) n = -n;
    vec3 key = normalize(vec3(0.35, 0.6, 1.0));
    vec3 fill = normalize(vec3(-0.8, -0.1, 0.45));
    vec3 v = normalize(-v_position);
    float ambient = mix(0.18, 0.32, 0.5 + 0.5 * n.y);
    float diffuse = 0.55 * max(dot(n, key), 0.0) + 0.28 * max(dot(n, fill), 0.0);
    float specular = 0.12 * pow(max(dot(n, normalize(key + v)), 0.0), 48.0);
    frag_color = vec4(min(color * (ambient + diffuse) + vec3(specular), vec3(1.0)), 1.0);
}
)";
// Lines and flat triangles (grid, axes, trails, text): position and colour.
constexpr const char* line_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 mvp;
out vec3 v_color;
void main() {
    v_color = color;
    gl_Position = mvp * vec4(position, 1.0);
}
)";
constexpr const char* line_fragment_shader = R"(#version 330 core
in vec3 v_color;
out vec4 frag_color;
void main() { frag_color = vec4(v_color, 1.0); }
)";

// A compiled and linked program, or the compiler's log in `error`.
inline GLuint make_program(const char* vertex, const char* fragment, std::string& error) {
    auto compile = [&](GLenum kind, const char* source) -> GLuint {
        const GLuint s = glCreateShader(kind);
        glShaderSource(s, 1, &source, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[1024] = {};
            glGetShaderInfoLog(s, sizeof log, nullptr, log);
            error = std::string("shader compilation failed: ") + log;
        }
        return s;
    };
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok && error.empty()) {
        char log[1024] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        error = std::string("shader linking failed: ") + log;
    }
    return p;
}

// One vertex array with one buffer of gl_vertex: attribute 0 = (x, y, z), attribute 1 = (a, b, c).
struct vertex_array {
    GLuint vao = 0, vbo = 0;
    GLsizei count = 0;

    void create() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(gl_vertex), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(gl_vertex),
                              reinterpret_cast<const void*>(3 * sizeof(float)));
        glBindVertexArray(0);
    }
    void upload(const std::vector<gl_vertex>& vertices) {
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(gl_vertex)), vertices.data(),
                     GL_DYNAMIC_DRAW);
        count = static_cast<GLsizei>(vertices.size());
    }
    void draw(GLenum mode) const {
        glBindVertexArray(vao);
        glDrawArrays(mode, 0, count);
    }
    void destroy() {
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
    }
};

// The pixels of the bound read framebuffer as RGB rows, top row first (GL gives them bottom-up).
inline std::vector<unsigned char> read_pixels(int width, int height) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
    std::vector<unsigned char> rgb(w * h * 3), flipped(w * h * 3);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    for (std::size_t y = 0; y < h; ++y)
        std::copy_n(rgb.data() + (h - 1 - y) * w * 3, w * 3, flipped.data() + y * w * 3);
    return flipped;
}

// The offscreen target of --screenshot: a multisampled colour + depth framebuffer that is resolved
// into a plain one and read back (rows bottom-up, as glReadPixels gives them).
struct offscreen_target {
    GLuint msaa_fbo = 0, resolve_fbo = 0;
    GLuint buffers[3] = {};
    int width = 0, height = 0;

    bool create(int w, int h) {
        width = w;
        height = h;
        GLint max_samples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        const GLsizei samples = max_samples < 4 ? max_samples : 4;
        glGenRenderbuffers(3, buffers);
        glGenFramebuffers(1, &msaa_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
        glBindRenderbuffer(GL_RENDERBUFFER, buffers[0]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[0]);
        glBindRenderbuffer(GL_RENDERBUFFER, buffers[1]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers[1]);
        const bool msaa_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        glGenFramebuffers(1, &resolve_fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
        glBindRenderbuffer(GL_RENDERBUFFER, buffers[2]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[2]);
        const bool resolve_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
        return msaa_ok && resolve_ok;
    }
    // RGB rows, top row first.
    [[nodiscard]] std::vector<unsigned char> read() const {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
        return read_pixels(width, height);
    }
};

}  // namespace rota_viewer
