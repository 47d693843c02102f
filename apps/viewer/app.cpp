// SPDX-License-Identifier: MIT
// rota-viewer: rota in a real window. A GLFW window with an OpenGL 3.3 core context draws an OpenMesh
// mesh (any file OpenMesh reads, or the deformers' built-in bar or cylinder) with a camera driven
// only by rota (the trackball and spherical camera of docs/lecture.md, Shoemake's arcball,
// axis-constrained drags, pan and zoom; look_at / perspective), live deformers (twist, taper, bend
// and the interactive Gaussian drag, picked through screen_ray and moved through drag_to_world) and
// the comparison of interpolations (matrix lerp, Euler lerp, slerp; interpolate_affine).
//
//   rota-viewer [MESH] [options]             interactive (keys: H shows them)
//   rota-viewer [MESH] [options] --screenshot FILE.png    one frame, then exit (runs under xvfb-run)
//
// The parts: options.cpp (command line), scene.hpp (what is shown, the camera; no OpenGL),
// input.cpp (mouse and keys), render.cpp (drawing), this file (setting up, the window, the loop).
// docs/viewer.md lists the controls and options. Errors print one line to stderr and exit with 1 (a
// file cannot be read or written), 2 (a bad command line) or 3 (no display, or no OpenGL 3.3).
#include <GLFW/glfw3.h>
#include <stb_image_write.h>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/mesh_io.hpp"
#include "common/meshes.hpp"
#include "common/up_axis.hpp"
#include "input.hpp"
#include "options.hpp"
#include "render.hpp"

namespace rota_viewer {

namespace {

using rota_apps::usage_error;

[[noreturn]] void fail(int status, const std::string& message) {
    throw rota_apps::failure{status, message};
}

void read_mesh_file(mesh_t& m, const std::string& path, bool& file_normals) {
    m.request_vertex_normals();
    m.request_face_normals();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (const auto problem = rota_apps::read_mesh(m, path, opt)) fail(1, "cannot read '" + path + "': " + *problem);
    if (m.n_faces() == 0) fail(1, "cannot read '" + path + "': the mesh has no faces");
    if (!(bounding_box(m).radius() > 0)) fail(1, "cannot read '" + path + "': all its vertices are at the same point");
    file_normals = opt.check(OpenMesh::IO::Options::VertexNormal) && rota_apps::extension_of(path) != ".stl";
    m.update_face_normals();
    if (!file_normals) m.update_vertex_normals();
}

// Per-corner normals: a file's vertex normals when it has them, otherwise the face normals averaged
// around each vertex within 44 degrees (so the bar keeps its edges and a twisted surface stays smooth).
mesh_t load_mesh(const options& o) {
    mesh_t m;
    bool file_normals = false;
    if (o.mesh_path.empty())
        m = o.shape == "bar" ? rota_apps::make_bar<mesh_t>(12) : rota_apps::make_cylinder<mesh_t>(48);
    else
        read_mesh_file(m, o.mesh_path, file_normals);
    m.request_halfedge_normals();
    if (file_normals)
        for (auto h : m.halfedges()) m.set_normal(h, m.normal(h.to()));
    else
        m.update_halfedge_normals(rota::radians(44.0));
    return m;
}

// --up, or the guess from the mesh's box (the built-in meshes are z-up), said on stdout.
rota::deform_axis up_axis_of(const options& o, const box& b) {
    if (o.up) return *o.up;
    if (o.mesh_path.empty()) return rota::deform_axis::z;
    const rota_apps::up_guess g = rota_apps::guess_up(b.hi - b.lo, rota_apps::extension_of(o.mesh_path));
    std::cout << "rota-viewer: up axis " << rota_apps::axis_name(g.axis) << " (a guess, " << g.reason
              << "; --up x|y|z sets it)\n";
    return g.axis;
}

void set_bounds(scene& s, const options& o) {
    if (!o.bounds) return;
    const std::size_t a = static_cast<std::size_t>(o.deform.axis);
    const double extent = s.rest_box.hi[a] - s.rest_box.lo[a];
    if (!(extent > 0)) usage_error(std::string("the mesh has no extent along ") + axis_name(o.deform.axis));
    s.deform.lo = (o.bounds->first - s.rest_box.lo[a]) / extent;
    s.deform.hi = (o.bounds->second - s.rest_box.lo[a]) / extent;
}

// Everything that can fail without a display, checked before opening one.
void prepare(scene& s, const options& o) {
    if (!o.screenshot.empty()) {
        const std::filesystem::path dir = std::filesystem::path(o.screenshot).parent_path();
        std::error_code ec;
        if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
            fail(1, "cannot write '" + o.screenshot + "': no such directory '" + dir.string() + "'");
    }
    s.rest = load_mesh(o);
    s.rest_box = bounding_box(s.rest);
    s.mesh = s.rest;
    s.deform = o.deform;
    set_bounds(s, o);
    s.deform.radius = 0.15 * s.rest_box.radius();
    s.up_axis = up_axis_of(o, s.rest_box);
    s.up = rota_apps::to_z_up(s.up_axis);
    if (o.tilt_deg != 0) s.tilt = rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), rota::radians(o.tilt_deg));
    s.text = o.text;
    s.mode = o.mode;
    s.pose = o.camera;
}

std::string glfw_error;

class glfw_session {
public:
    glfw_session() {
        glfwSetErrorCallback([](int, const char* d) { glfw_error = d ? d : "unknown error"; });
        if (!glfwInit())
            fail(3, "cannot open a window: " + glfw_error +
                        " (no display? for --screenshot without one, run: xvfb-run -a rota-viewer ...)");
    }
    ~glfw_session() { glfwTerminate(); }
    glfw_session(const glfw_session&) = delete;
    glfw_session& operator=(const glfw_session&) = delete;
};

GLFWwindow* open_window(const options& o, bool hidden) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    if (hidden) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* window =
        glfwCreateWindow(hidden ? 64 : o.width, hidden ? 64 : o.height, "rota-viewer", nullptr, nullptr);
    if (!window)
        fail(3, "no OpenGL 3.3 core context: " + glfw_error +
                    " (rota-viewer needs OpenGL 3.3; Mesa's software driver has it: apt-get install libgl1-mesa-dri)");
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    return window;
}

// The camera at the start: framed (or --camera), and the orbit camera when asked; a --camera
// distance too short for the whole mesh is honoured, with a note.
void start_camera(scene& s, const options& o) {
    s.reset_camera();
    if (o.orbit) s.cam.set_orbit_mode(true);
    if (s.mode == view_mode::view && s.pose && s.pose->distance && *s.pose->distance < s.framing())
        std::cout << "rota-viewer: note: --camera distance " << *s.pose->distance << " is inside " << s.framing()
                  << ", which frames the whole mesh: parts of it may be cut off\n";
}

void save_screenshot(scene& s, renderer& r, const options& o) {
    offscreen_target target;
    if (!target.create(o.width, o.height)) fail(3, "cannot create an offscreen framebuffer");
    s.width = o.width;
    s.height = o.height;
    s.animate = false;  // no moving copy in a still picture
    start_camera(s, o);
    r.draw(s);
    const std::vector<unsigned char> rgb = target.read();
    if (!stbi_write_png(o.screenshot.c_str(), o.width, o.height, 3, rgb.data(), o.width * 3))
        fail(1, "cannot write '" + o.screenshot + "'");
    std::cout << "rota-viewer: wrote " << o.screenshot << " (" << o.width << "x" << o.height << ")\n";
}

// S or F12: the frame just drawn, before it is shown.
void save_window(scene& s, int w, int h) {
    s.save_requested = false;
    const std::string path = "rota-viewer-" + std::to_string(++s.saved) + ".png";
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    const std::vector<unsigned char> rgb = read_pixels(w, h);
    const bool ok = stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3) != 0;
    std::cout << (ok ? "rota-viewer: wrote " : "rota-viewer: cannot write ") << path << std::endl;
}

void interactive_loop(GLFWwindow* window, scene& s, renderer& r, const options& o) {
    glfwSetWindowUserPointer(window, &s);
    install_callbacks(window);
    glfwGetFramebufferSize(window, &s.width, &s.height);
    s.width = std::max(s.width, 1);
    s.height = std::max(s.height, 1);
    start_camera(s, o);
    std::cout << "rota-viewer: press H in the window for the keys\n";
    const double start = glfwGetTime();
    while (!glfwWindowShouldClose(window)) {
        if (s.mode == view_mode::compare && s.animate)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(0.25);
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        if (w == 0 || h == 0) continue;  // minimised: nothing to draw, and no aspect
        s.resize(w, h);
        s.anim_t = 0.5 - 0.5 * std::cos(0.8 * (glfwGetTime() - start));
        r.draw(s);
        if (s.save_requested) save_window(s, w, h);
        glfwSwapBuffers(window);
    }
}

int run(const std::vector<std::string>& args) {
    const options o = parse_options(args);
    scene s;
    prepare(s, o);
    glfw_session session;
    GLFWwindow* window = open_window(o, !o.screenshot.empty());
    renderer r;
    std::string error;
    if (!r.create(error)) fail(3, error);
    if (o.screenshot.empty())
        interactive_loop(window, s, r, o);
    else
        save_screenshot(s, r, o);
    glfwDestroyWindow(window);
    return 0;
}

}  // namespace

}  // namespace rota_viewer

int main(int argc, char** argv) {
    omerr().disable();
    omout().disable();
    omlog().disable();
    return rota_apps::run_reporting_errors(
        "rota-viewer", [&] { return rota_viewer::run(std::vector<std::string>(argv + 1, argv + argc)); });
}
