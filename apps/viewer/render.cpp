// SPDX-License-Identifier: MIT
// rota-viewer's drawing (render.hpp).
#include "render.hpp"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "common/up_axis.hpp"
#include "options.hpp"

namespace rota_viewer {

namespace {

gl_vertex vertex(const vec3d& p, const vec3d& c) {
    return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
            static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z)};
}

// The triangles of the mesh with their corner normals, for the one mesh vertex array.
std::vector<gl_vertex> mesh_vertices(const mesh_t& m) {
    std::vector<gl_vertex> out;
    out.reserve(m.n_faces() * 3);
    for (auto f : m.faces())
        for (auto h : f.halfedges())
            out.push_back(vertex(rota::from_openmesh(m.point(h.to())), rota::from_openmesh(m.normal(h))));
    return out;
}

struct line_batch {
    std::vector<gl_vertex> v;
    void add(const vec3d& a, const vec3d& b, const vec3d& c) {
        v.push_back(vertex(a, c));
        v.push_back(vertex(b, c));
    }
};

// Text as flat triangles in pixel coordinates (y down), from stb_easy_font's quads, `scale` pixels
// per font unit, with a dark shadow one pixel down and right.
void add_text(std::vector<gl_vertex>& out, const std::string& text, double x, double y, double scale,
              const vec3d& color) {
    std::vector<char> copy(text.begin(), text.end());
    copy.push_back('\0');
    std::vector<char> buffer(copy.size() * 300 + 1024);
    unsigned char rgba[4] = {255, 255, 255, 255};
    const int quads = stb_easy_font_print(0, 0, copy.data(), rgba, buffer.data(), static_cast<int>(buffer.size()));
    for (const double shadow : {1.0, 0.0}) {
        const vec3d c = shadow > 0 ? vec3d{0.05, 0.05, 0.06} : color;
        for (int q = 0; q < quads; ++q) {
            float corner[4][2];
            for (int k = 0; k < 4; ++k) std::memcpy(corner[k], buffer.data() + (q * 4 + k) * 16, sizeof corner[k]);
            for (const int k : {0, 1, 2, 0, 2, 3})
                out.push_back(vertex(
                    {x + shadow + scale * double(corner[k][0]), y + shadow + scale * double(corner[k][1]), 0.0}, c));
        }
    }
}

double text_width(const std::string& text, double scale) {
    std::vector<char> copy(text.begin(), text.end());
    copy.push_back('\0');
    return scale * stb_easy_font_width(copy.data());
}

double text_scale(const scene& s) {
    return s.width < 800 ? 1.0 : 1.5;
}

// The floor grid: `n` lines each way, `step` apart, centred under `center` at height z.
void add_grid(line_batch& lines, const vec3d& center, double z, double step, int n) {
    const vec3d c{0.32, 0.33, 0.36};
    const double half = step * n / 2;
    for (int i = 0; i <= n; ++i) {
        const double d = -half + step * i;
        lines.add({center.x + d, center.y - half, z}, {center.x + d, center.y + half, z}, c);
        lines.add({center.x - half, center.y + d, z}, {center.x + half, center.y + d, z}, c);
    }
}

// A circle of radius r around p (model space), in the plane parallel to the screen.
void add_circle(line_batch& lines, const scene& s, const vec3d& p, double r, const vec3d& color) {
    const mat4d cam_to_model = rota::camera_to_world(s.view() * s.model());
    const vec3d right = rota::xyz(cam_to_model.col[0]), up = rota::xyz(cam_to_model.col[1]);
    const int n = 48;
    for (int i = 0; i < n; ++i) {
        const double a0 = rota::two_pi<double> * i / n, a1 = rota::two_pi<double> * (i + 1) / n;
        lines.add(p + (right * std::cos(a0) + up * std::sin(a0)) * r,
                  p + (right * std::cos(a1) + up * std::sin(a1)) * r, color);
    }
}

// World-space lines of the view mode: the floor under the displayed mesh (below its lowest point,
// so it never cuts through it), the mesh's own axes, and the constraint axis of an arcball drag.
line_batch world_lines(const scene& s) {
    line_batch world;
    const double r = s.rest_box.radius();
    const box b = bounding_box(s.mesh, s.model());
    const double step = std::pow(10.0, std::floor(std::log10(r))) / 2;
    add_grid(world, {b.center().x, b.center().y, 0}, b.lo.z - 0.02 * r, step,
             2 * static_cast<int>(std::ceil(2.2 * r / step)));
    const vec3d colors[3] = {{0.9, 0.25, 0.2}, {0.3, 0.8, 0.3}, {0.3, 0.45, 1.0}};
    for (std::size_t k = 0; k < 3; ++k) {
        vec3d e{};
        e[k] = 0.6 * r;
        world.add({0, 0, 0}, rota::rotate(s.up, e), colors[k]);
    }
    if (!s.cam.orbit_mode && s.cam.ball.axis != vec3d{} && s.cam.ball.dragging) {
        const vec3d a = rota::transform_vector(rota::camera_to_world(s.view()), s.cam.ball.axis);
        world.add(s.cam.orbit.target - a * r, s.cam.orbit.target + a * r, {1.0, 0.55, 0.1});
    }
    return world;
}

// Model-space lines: the drag's circle and displacement, or the circle under the cursor.
line_batch drag_lines(const scene& s) {
    line_batch local;
    if (s.drag) {
        add_circle(local, s, s.drag->center, s.drag->radius, {1.0, 0.85, 0.2});
        if (s.live) local.add(s.drag->center, s.drag->center + s.live->translation, {1.0, 0.85, 0.2});
    } else if (s.hover) {
        add_circle(local, s, *s.hover, s.deform.radius, {0.9, 0.8, 0.4});
    }
    return local;
}

std::string camera_status(const scene& s) {
    if (s.cam.orbit_mode) return "orbit camera";
    const rota::arcball<double>& ball = s.cam.ball;
    std::string text = ball.style == rota::arcball_style::trackball ? "arcball: trackball" : "arcball: Shoemake rim";
    if (ball.constraint == rota::arcball_constraint::camera_axes) text += ", camera axes";
    if (ball.constraint == rota::arcball_constraint::body_axes) text += ", body axes";
    return text + (ball.incremental ? ", incremental" : "");
}

std::string status_text(const scene& s) {
    const deformers& d = s.deform;
    std::ostringstream out;
    out.precision(3);
    out << camera_status(s) << "   up " << rota_apps::axis_name(s.up_axis) << "   H: help\ntwist " << d.twist_deg
        << "  taper " << d.taper << "  bend " << d.bend_deg << "  axis " << axis_name(d.axis) << " ["
        << std::min(d.lo, d.hi) << ", " << std::max(d.lo, d.hi) << "]   drags " << d.drags.size() << "  radius "
        << d.radius << (d.fold_free ? " (fold-free)" : "");
    return out.str();
}

// The comparison's shape: the mesh stood up, centred and scaled to a largest extent of 1.25.
mat4d compare_shape(const scene& s, vec3d& tip) {
    const mat4d up = rota::to_mat4(s.up);
    const box b = bounding_box(s.mesh, up);
    const vec3d e = b.hi - b.lo;
    const std::size_t longest = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    tip = {};
    tip[longest] = 0.625;  // an end of the long axis, in the normalised shape
    return normalising_transform(b, 1.25) * up;
}

// The paths of both ends of the shape's long axis under method m.
void add_trails(line_batch& lines, method m, const vec3d& tip) {
    const int samples = 64;
    for (const double end : {1.0, -1.0})
        for (int i = 0; i < samples; ++i) {
            const double t0 = i / double(samples), t1 = (i + 1) / double(samples);
            lines.add(rota::transform_point(interpolated(m, t0), tip * end),
                      rota::transform_point(interpolated(m, t1), tip * end), method_color(m));
        }
}

void add_compare_labels(const scene& s, std::vector<gl_vertex>& text) {
    for (std::size_t k = 0; k < 4; ++k) {
        const vec3d w = rota::project(vec3d{column_x(k), 0, 3.6}, s.view(), s.projection(), s.viewport());
        const std::string label = method_label(methods[k]);
        const double scale = std::max(1.0, std::min(2.5, s.width / 480.0));
        if (w.z > 0 && w.z < 1)
            add_text(text, label, w.x - text_width(label, scale) / 2, s.height - w.y - 8 * scale, scale,
                     method_color(methods[k]) * 0.6 + vec3d{0.4, 0.4, 0.4});
    }
    const double scale = text_scale(s);
    add_text(text, "the same two key poses; interpolate_affine: a pair with scale and shear", 10, s.height - 16 * scale,
             scale, {0.85, 0.87, 0.9});
}

void add_help(const scene& s, std::vector<gl_vertex>& text) {
    std::istringstream lines(help_text);
    const double scale = text_scale(s);
    double y = 8 * scale;
    for (std::string line; std::getline(lines, line); y += 12 * scale) add_text(text, line, 10, y, scale, {1, 1, 0.8});
}

}  // namespace

bool renderer::create(std::string& error) {
    mesh_program_ = make_program(mesh_vertex_shader, mesh_fragment_shader, error);
    line_program_ = make_program(line_vertex_shader, line_fragment_shader, error);
    if (!error.empty()) return false;
    mesh_vao_.create();
    line_vao_.create();
    glEnable(GL_MULTISAMPLE);
    return true;
}

void renderer::upload_mesh(scene& s) {
    s.update_mesh();
    if (uploaded_version_ == s.version) return;
    mesh_vao_.upload(mesh_vertices(s.mesh));
    uploaded_version_ = s.version;
}

void renderer::draw_mesh(const scene& s, const mat4d& model, const vec3d& color) {
    const mat4d mv = s.view() * model;
    glUseProgram(mesh_program_);
    glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "model_view"), 1, GL_FALSE, to_gl(mv).data());
    glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "projection"), 1, GL_FALSE, to_gl(s.projection()).data());
    glUniformMatrix3fv(glGetUniformLocation(mesh_program_, "normal_matrix"), 1, GL_FALSE,
                       to_gl(rota::cofactor(rota::linear_part(mv))).data());
    glUniform3f(glGetUniformLocation(mesh_program_, "color"), static_cast<float>(color.x), static_cast<float>(color.y),
                static_cast<float>(color.z));
    mesh_vao_.draw(GL_TRIANGLES);
}

void renderer::draw_batch(const std::vector<gl_vertex>& v, const mat4d& mvp, GLenum primitive) {
    if (v.empty()) return;
    glUseProgram(line_program_);
    glUniformMatrix4fv(glGetUniformLocation(line_program_, "mvp"), 1, GL_FALSE, to_gl(mvp).data());
    line_vao_.upload(v);
    line_vao_.draw(primitive);
}

void renderer::draw_view_mode(const scene& s, std::vector<gl_vertex>& text) {
    draw_mesh(s, s.model(), {0.74, 0.76, 0.8});
    glEnable(GL_DEPTH_TEST);
    draw_batch(world_lines(s).v, s.projection() * s.view(), GL_LINES);
    glDisable(GL_DEPTH_TEST);
    draw_batch(drag_lines(s).v, s.projection() * s.view() * s.model(), GL_LINES);
    glEnable(GL_DEPTH_TEST);
    if (s.text) add_text(text, status_text(s), 10, s.height - 26 * text_scale(s), text_scale(s), {0.85, 0.87, 0.9});
}

void renderer::draw_compare_mode(const scene& s, std::vector<gl_vertex>& text) {
    vec3d tip{};
    const mat4d shape = compare_shape(s, tip);
    line_batch lines;
    add_grid(lines, {0, 0, 0}, -3.7, 1.0, 20);
    for (const method m : methods) {
        const vec3d color = method_color(m);
        for (int i = 0; i < 7; ++i) draw_mesh(s, interpolated(m, i / 6.0) * shape, color * 0.85);
        if (s.animate) draw_mesh(s, interpolated(m, s.anim_t) * shape, {0.95, 0.95, 0.95});
        add_trails(lines, m, tip);
    }
    draw_batch(lines.v, s.projection() * s.view(), GL_LINES);
    if (s.text) add_compare_labels(s, text);
}

void renderer::draw(scene& s) {
    upload_mesh(s);
    glViewport(0, 0, s.width, s.height);
    glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    std::vector<gl_vertex> text;
    if (s.mode == view_mode::view)
        draw_view_mode(s, text);
    else
        draw_compare_mode(s, text);
    if (s.text && s.help) add_help(s, text);
    glDisable(GL_DEPTH_TEST);
    draw_batch(text, rota::ortho(0.0, double(s.width), double(s.height), 0.0, -1.0, 1.0), GL_TRIANGLES);
}

}  // namespace rota_viewer
