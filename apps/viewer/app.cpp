// SPDX-License-Identifier: MIT
// rota-viewer: rota in a real window. A GLFW window with an OpenGL 3.3 core context draws an OpenMesh
// mesh (any file OpenMesh reads, or the deformers' built-in bar or cylinder) with a camera driven
// only by rota (the lecture's trackball, Shoemake's arcball, axis-constrained drags, the spherical
// orbit camera, pan and zoom; look_at / perspective), live deformers (twist, taper, bend and the
// lecture's interactive Gaussian drag, picked through screen_ray and moved through drag_to_world) and
// the lecture's comparison of interpolations (matrix lerp, Euler lerp, slerp; interpolate_affine).
//
//   rota-viewer [MESH] [options]             interactive (keys: H shows them)
//   rota-viewer [MESH] [options] --screenshot FILE.png    one frame, then exit (runs under xvfb-run)
//
// docs/viewer.md lists the controls and options. Errors print one line to stderr and exit with 1 (a
// file cannot be read or written), 2 (a bad command line) or 3 (no display, or no OpenGL 3.3).
#include <GLFW/glfw3.h>
#include <stb_easy_font.h>
#include <stb_image_write.h>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../common/cli.hpp"
#include "../common/mesh_io.hpp"
#include "../common/meshes.hpp"
#include "gl.hpp"
#include "scene.hpp"

namespace {

using namespace rota_viewer;
using rota_apps::usage_error;

constexpr const char* usage_text =
    "usage: rota-viewer [MESH] [options]\n"
    "\n"
    "Shows MESH (.off .obj .ply .stl .om; default: the built-in bar) with rota's cameras and\n"
    "deformers, or the lecture's comparison of interpolations (--mode compare). Press H in the\n"
    "window for the keys.\n"
    "\n"
    "options:\n"
    "  --shape bar|cylinder     the built-in mesh when no MESH is given (default bar)\n"
    "  --mode view|compare      what to show (default view)\n"
    "  --camera THETA,PHI,DIST  orbit angles in degrees about the world's z axis (theta = 0 looks\n"
    "                           from -y, phi = 0 from above) and the distance to the target\n"
    "  --orbit                  start with the orbit (spherical) camera instead of the arcball\n"
    "  --tilt DEG               turn the model by DEG about (1, 1, 0): a badly oriented shape\n"
    "  --twist DEG, --taper S, --bend DEG   the deformers, as rota-deform's (0 at the lower bound,\n"
    "                           DEG or S at the upper one)\n"
    "  --axis x|y|z             their axis (default z)\n"
    "  --bounds LO,HI           where along the axis they act (default: the mesh's extent)\n"
    "  --gaussian CX,CY,CZ:TX,TY,TZ:SIGMA   a Gaussian drag q = p + exp(-|p-c|^2/sigma^2) t\n"
    "  --size WxH               window or picture size in pixels (default 960x640)\n"
    "  --no-text                no labels or help on screen\n"
    "  --screenshot FILE.png    render one frame to FILE.png and exit\n"
    "exit status: 0 success, 1 a file could not be read or written, 2 a bad command line,\n"
    "3 no display or no OpenGL 3.3\n";

constexpr const char* help_text =
    "left drag: rotate   right drag or shift+left: pan   wheel: zoom   Home: reset camera\n"
    "A: trackball / Shoemake arcball   C: constraint axes (none, camera, body)   I: incremental\n"
    "O: orbit camera (theta, phi; no roll)   K: tilt the model (a badly oriented shape)\n"
    "ctrl+left drag on the surface: Gaussian drag   ctrl+wheel: its radius   L: fold-free drags\n"
    "T / shift+T: twist +-15   P / shift+P: taper -+0.1   B / shift+B: bend +-15   X: axis\n"
    "[ ]: move the lower bound   shift+[ ]: the upper bound   R: reset the deformers\n"
    "M: view / compare mode   space: animate the comparison   S: save a PNG   H: this help   Esc: quit";

using rota_apps::failure;
[[noreturn]] void fail(int status, const std::string& message) {
    throw failure{status, message};
}

enum class view_mode { view, compare };

struct options {
    std::string mesh_path, screenshot, shape = "bar";
    view_mode mode = view_mode::view;
    std::optional<vec3d> camera;
    bool orbit = false, text = true;
    double tilt_deg = 0;
    deformers deform{};
    std::optional<std::pair<double, double>> bounds;  // absolute, along the axis
    int width = 960, height = 640;
};

options parse_options(const std::vector<std::string>& args) {
    options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) usage_error(arg + " needs a value");
            return args[++i];
        };
        if (arg == "--help" || arg == "-h") {
            std::cout << usage_text;
            std::exit(0);
        } else if (arg == "--shape") {
            o.shape = value();
            if (o.shape != "bar" && o.shape != "cylinder")
                usage_error("--shape: expected bar or cylinder, got '" + o.shape + "'");
        } else if (arg == "--mode") {
            const std::string& v = value();
            if (v != "view" && v != "compare") usage_error("--mode: expected view or compare, got '" + v + "'");
            o.mode = v == "view" ? view_mode::view : view_mode::compare;
        } else if (arg == "--camera") {
            const vec3d c = rota_apps::parse_vec3(value(), "--camera");
            if (!(c.z > 0)) usage_error("--camera: the distance must be > 0, got " + args[i]);
            o.camera = c;
        } else if (arg == "--orbit") {
            o.orbit = true;
        } else if (arg == "--no-text") {
            o.text = false;
        } else if (arg == "--tilt") {
            o.tilt_deg = rota_apps::parse_number(value(), arg);
        } else if (arg == "--twist") {
            o.deform.twist_deg = rota_apps::parse_number(value(), arg);
        } else if (arg == "--taper") {
            o.deform.taper = rota_apps::parse_number(value(), arg);
        } else if (arg == "--bend") {
            o.deform.bend_deg = rota_apps::parse_number(value(), arg);
        } else if (arg == "--axis") {
            o.deform.axis = rota_apps::parse_axis(value(), arg);
        } else if (arg == "--bounds") {
            const std::vector<double> b = rota_apps::parse_list(value(), 2, arg);
            if (!(b[0] < b[1])) usage_error("--bounds: LO must be less than HI, got " + args[i]);
            o.bounds = std::make_pair(b[0], b[1]);
        } else if (arg == "--gaussian") {
            o.deform.drags.push_back(rota_apps::parse_gaussian(value(), arg));
        } else if (arg == "--size") {
            const std::string& v = value();
            int w = 0, h = 0;
            char x = 0, extra = 0;
            std::istringstream in(v);
            if (!(in >> w >> x >> h) || x != 'x' || in >> extra || w < 16 || h < 16 || w > 8192 || h > 8192)
                usage_error("--size: expected WxH with 16 <= W, H <= 8192, got '" + v + "'");
            o.width = w;
            o.height = h;
        } else if (arg == "--screenshot") {
            o.screenshot = value();
            if (rota_apps::extension_of(o.screenshot) != ".png")
                usage_error("--screenshot: the file must end in .png, got '" + o.screenshot + "'");
        } else if (arg.size() > 1 && arg[0] == '-') {
            usage_error("unknown option '" + arg + "' (rota-viewer --help lists the options)");
        } else if (o.mesh_path.empty()) {
            o.mesh_path = arg;
        } else {
            usage_error("unexpected argument '" + arg + "' (only one MESH)");
        }
    }
    return o;
}

// ---- the mesh ----------------------------------------------------------------------------------------

// Per-corner normals: a file's vertex normals when it has them, otherwise the face normals averaged
// around each vertex within 44 degrees (so the bar keeps its edges and a twisted surface stays smooth).
mesh_t load_mesh(const options& o) {
    mesh_t m;
    bool file_normals = false;
    if (o.mesh_path.empty()) {
        m = o.shape == "bar" ? rota_apps::make_bar<mesh_t>(12) : rota_apps::make_cylinder<mesh_t>(48);
    } else {
        m.request_vertex_normals();
        m.request_face_normals();
        OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
        if (const auto problem = rota_apps::read_mesh(m, o.mesh_path, opt))
            fail(1, "cannot read '" + o.mesh_path + "': " + *problem);
        if (m.n_faces() == 0) fail(1, "cannot read '" + o.mesh_path + "': the mesh has no faces");
        if (!(bounding_box(m).radius() > 0))
            fail(1, "cannot read '" + o.mesh_path + "': all its vertices are at the same point");
        file_normals = opt.check(OpenMesh::IO::Options::VertexNormal) && rota_apps::extension_of(o.mesh_path) != ".stl";
        m.update_face_normals();
        if (!file_normals) m.update_vertex_normals();
    }
    m.request_halfedge_normals();
    if (file_normals)
        for (auto h : m.halfedges()) m.set_normal(h, m.normal(h.to()));
    else
        m.update_halfedge_normals(rota::radians(44.0));
    return m;
}

// The triangles of the mesh with their corner normals, for the one mesh vertex array.
std::vector<gl_vertex> mesh_vertices(const mesh_t& m) {
    std::vector<gl_vertex> out;
    out.reserve(m.n_faces() * 3);
    for (auto f : m.faces())
        for (auto h : f.halfedges()) {
            const auto p = m.point(h.to());
            const auto n = m.normal(h);
            out.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]),
                           static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])});
        }
    return out;
}

// ---- drawing helpers -------------------------------------------------------------------------------------

struct line_batch {
    std::vector<gl_vertex> v;
    void add(const vec3d& a, const vec3d& b, const vec3d& c) {
        v.push_back({static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z), static_cast<float>(c.x),
                     static_cast<float>(c.y), static_cast<float>(c.z)});
        v.push_back({static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z), static_cast<float>(c.x),
                     static_cast<float>(c.y), static_cast<float>(c.z)});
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
                out.push_back({static_cast<float>(x + shadow + scale * double(corner[k][0])),
                               static_cast<float>(y + shadow + scale * double(corner[k][1])), 0.0f,
                               static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z)});
        }
    }
}
double text_width(const std::string& text, double scale) {
    std::vector<char> copy(text.begin(), text.end());
    copy.push_back('\0');
    return scale * stb_easy_font_width(copy.data());
}

// ---- the viewer ------------------------------------------------------------------------------------------

struct viewer {
    options opt;
    view_mode mode = view_mode::view;
    mesh_t rest, mesh;
    box rest_box{};
    deformers deform{};
    camera cam{};
    quatd tilt{};
    bool text = true, help = false, animate = true, dirty = true, save_requested = false;
    int saved = 0;
    double anim_t = 0.5;

    // input state
    int width = 1, height = 1;  // framebuffer pixels
    enum class drag_kind { none, rotate, pan, deform } dragging = drag_kind::none;
    vec2d last_mouse{}, mouse{};
    std::optional<rota::drag_deformer<double>> drag;  // the Gaussian drag in progress
    std::optional<rota::local_translate<double>> live;
    std::optional<vec3d> hover;  // the surface point under the cursor while ctrl is held

    // GL
    GLuint mesh_program = 0, line_program = 0;
    vertex_array mesh_vao{}, line_vao{};

    [[nodiscard]] double aspect() const { return static_cast<double>(width) / static_cast<double>(height); }
    [[nodiscard]] vec4d viewport() const { return {0, 0, static_cast<double>(width), static_cast<double>(height)}; }
    [[nodiscard]] mat4d model() const { return rota::rotation_about(tilt, rest_box.center()); }
    [[nodiscard]] mat4d view() const { return cam.view(); }
    [[nodiscard]] mat4d projection() const { return cam.projection(aspect()); }

    // The distance at which the comparison's four columns (x in [-8.8, 8.8], z in [-3.7, 4] with the
    // labels) fill the view.
    [[nodiscard]] double compare_distance() const {
        const double t = std::tan(cam.fovy / 2);
        return 1.05 * std::max(8.8 / (t * aspect()), 4.1 / t);
    }

    // A new window shape: the projection follows the aspect every frame; the comparison is refitted.
    void resize(int w, int h) {
        if (w == width && h == height) return;
        width = w;
        height = h;
        if (mode == view_mode::compare && !opt.camera) cam.orbit.distance = compare_distance();
    }

    void reset_camera() {
        if (mode == view_mode::view) {
            // The bounding sphere fills the shorter side of the view.
            cam.orbit.target = rest_box.center();
            cam.set(rota::radians(35.0), rota::radians(68.0),
                    1.1 * rest_box.radius() / std::sin(cam.fovy / 2) / std::min(1.0, aspect()));
        } else {
            cam.orbit.target = {0, 0, 0.2};
            cam.set(0.0, rota::radians(82.0), compare_distance());
        }
        if (opt.camera) {
            const vec3d c = *opt.camera;
            cam.set(rota::radians(c.x), rota::radians(c.y), c.z);
        }
    }

    void set_mode(view_mode m) {
        mode = m;
        cancel_drags();
        reset_camera();
    }

    void cancel_drags() {
        if (dragging == drag_kind::rotate) cam.ball.end();
        if (dragging == drag_kind::deform && live) {
            deform.drags.push_back(*live);
        }
        dragging = drag_kind::none;
        drag.reset();
        live.reset();
    }

    void update_mesh() {
        if (!dirty) return;
        apply_deformers(deform, rest, mesh, live);
        mesh_vao.upload(mesh_vertices(mesh));
        dirty = false;
    }

    // ---- input ----

    void press(int button, int mods, const vec2d& p) {
        if (dragging != drag_kind::none) return;
        last_mouse = mouse = p;
        const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
        if (button == GLFW_MOUSE_BUTTON_LEFT && ctrl && mode == view_mode::view) {
            const mat4d mv = view() * model();
            const auto hit = pick(mesh, rota::screen_ray(mv, projection(), viewport(), p));
            if (!hit) return;
            drag = rota::begin_drag(*hit, deform.radius, mv, projection(), viewport(), p);
            drag->fold_free = deform.fold_free;
            dragging = drag_kind::deform;
        } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE ||
                   (button == GLFW_MOUSE_BUTTON_LEFT && shift)) {
            dragging = drag_kind::pan;
        } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
            dragging = drag_kind::rotate;
            if (!cam.orbit_mode) cam.ball.begin(rota::pixel_to_ball(viewport(), p));
        }
    }

    void move(const vec2d& p, bool ctrl) {
        mouse = p;
        switch (dragging) {
            case drag_kind::rotate:
                if (cam.orbit_mode)
                    cam.orbit.rotate_pixels(p - last_mouse, static_cast<double>(height));
                else
                    (void)cam.ball.drag(rota::pixel_to_ball(viewport(), p));
                break;
            case drag_kind::pan:
                cam.pan(viewport(), last_mouse, p, aspect());
                break;
            case drag_kind::deform:
                live = drag->at(p);
                dirty = true;
                break;
            default:
                break;
        }
        last_mouse = p;
        hover.reset();
        if (ctrl && dragging == drag_kind::none && mode == view_mode::view)
            hover = pick(mesh, rota::screen_ray(view() * model(), projection(), viewport(), p));
    }

    void release() {
        if (dragging == drag_kind::rotate && !cam.orbit_mode) cam.ball.end();
        if (dragging == drag_kind::deform) {
            if (live) deform.drags.push_back(*live);
            live.reset();
            drag.reset();
            dirty = true;  // the same shape, now from the committed list
        }
        dragging = drag_kind::none;
    }

    void scroll(double dy, bool ctrl) {
        if (ctrl || dragging == drag_kind::deform) {
            deform.radius *= std::pow(1.1, dy);
            if (drag) {
                drag->radius = deform.radius;
                live = drag->at(mouse);
                dirty = true;
            }
        } else {
            cam.orbit.dolly(std::pow(0.9, dy));
        }
    }

    void key(int k, int mods) {
        const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
        const double sign = shift ? -1.0 : 1.0;
        auto deformed = [&] { dirty = true; };
        switch (k) {
            case GLFW_KEY_A:
                cam.ball.style = cam.ball.style == rota::arcball_style::trackball ? rota::arcball_style::shoemake
                                                                                  : rota::arcball_style::trackball;
                break;
            case GLFW_KEY_C:
                cam.ball.constraint = cam.ball.constraint == rota::arcball_constraint::none
                                          ? rota::arcball_constraint::camera_axes
                                          : (cam.ball.constraint == rota::arcball_constraint::camera_axes
                                                 ? rota::arcball_constraint::body_axes
                                                 : rota::arcball_constraint::none);
                break;
            case GLFW_KEY_I:
                cam.ball.incremental = !cam.ball.incremental;
                break;
            case GLFW_KEY_O:
                cancel_drags();
                cam.set_orbit_mode(!cam.orbit_mode);
                break;
            case GLFW_KEY_K:
                tilt = rota::angle(tilt) > 0
                           ? quatd{}
                           : rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), rota::radians(55.0));
                break;
            case GLFW_KEY_HOME:
                reset_camera();
                break;
            case GLFW_KEY_T:
                deform.twist_deg += 15 * sign;
                deformed();
                break;
            case GLFW_KEY_P:
                deform.taper -= 0.1 * sign;
                deformed();
                break;
            case GLFW_KEY_B:
                deform.bend_deg += 15 * sign;
                deformed();
                break;
            case GLFW_KEY_X:
                deform.axis = deform.axis == rota::deform_axis::x
                                  ? rota::deform_axis::y
                                  : (deform.axis == rota::deform_axis::y ? rota::deform_axis::z : rota::deform_axis::x);
                deformed();
                break;
            case GLFW_KEY_LEFT_BRACKET:
            case GLFW_KEY_RIGHT_BRACKET: {
                double& b = shift ? deform.hi : deform.lo;
                b = rota::clamp(b + (k == GLFW_KEY_RIGHT_BRACKET ? 0.05 : -0.05), 0.0, 1.0);
                deformed();
                break;
            }
            case GLFW_KEY_L:
                deform.fold_free = !deform.fold_free;
                break;
            case GLFW_KEY_R: {
                cancel_drags();
                const double radius = deform.radius;
                deform = deformers{};
                deform.radius = radius;
                deformed();
                break;
            }
            case GLFW_KEY_M:
                set_mode(mode == view_mode::view ? view_mode::compare : view_mode::view);
                break;
            case GLFW_KEY_SPACE:
                animate = !animate;
                break;
            case GLFW_KEY_H:
            case GLFW_KEY_F1:
                help = !help;
                break;
            case GLFW_KEY_S:
            case GLFW_KEY_F12:
                save_requested = true;
                break;
            default:
                break;
        }
    }

    // ---- drawing ----

    void draw_mesh(const mat4d& model_matrix, const vec3d& color) {
        const mat4d mv = view() * model_matrix;
        glUseProgram(mesh_program);
        glUniformMatrix4fv(glGetUniformLocation(mesh_program, "model_view"), 1, GL_FALSE, to_gl(mv).data());
        glUniformMatrix4fv(glGetUniformLocation(mesh_program, "projection"), 1, GL_FALSE, to_gl(projection()).data());
        glUniformMatrix3fv(glGetUniformLocation(mesh_program, "normal_matrix"), 1, GL_FALSE,
                           to_gl(rota::cofactor(rota::linear_part(mv))).data());
        glUniform3f(glGetUniformLocation(mesh_program, "color"), static_cast<float>(color.x),
                    static_cast<float>(color.y), static_cast<float>(color.z));
        mesh_vao.draw(GL_TRIANGLES);
    }

    void draw_batch(const std::vector<gl_vertex>& v, const mat4d& mvp, GLenum primitive) {
        if (v.empty()) return;
        glUseProgram(line_program);
        glUniformMatrix4fv(glGetUniformLocation(line_program, "mvp"), 1, GL_FALSE, to_gl(mvp).data());
        line_vao.upload(v);
        line_vao.draw(primitive);
    }

    // The ground grid: `n` lines each way, `step` apart, centred under `center` at height z.
    static void add_grid(line_batch& lines, const vec3d& center, double z, double step, int n) {
        const vec3d c{0.32, 0.33, 0.36};
        const double half = step * n / 2;
        for (int i = 0; i <= n; ++i) {
            const double s = -half + step * i;
            lines.add({center.x + s, center.y - half, z}, {center.x + s, center.y + half, z}, c);
            lines.add({center.x - half, center.y + s, z}, {center.x + half, center.y + s, z}, c);
        }
    }

    // A circle of radius r around p, in the plane parallel to the screen.
    void add_circle(line_batch& lines, const vec3d& p, double r, const vec3d& color) const {
        const mat4d cam_to_world = rota::camera_to_world(view() * model());
        const vec3d right = rota::xyz(cam_to_world.col[0]), up = rota::xyz(cam_to_world.col[1]);
        const int n = 48;
        for (int i = 0; i < n; ++i) {
            const double a0 = rota::two_pi<double> * i / n, a1 = rota::two_pi<double> * (i + 1) / n;
            lines.add(p + (right * std::cos(a0) + up * std::sin(a0)) * r,
                      p + (right * std::cos(a1) + up * std::sin(a1)) * r, color);
        }
    }

    void draw_view_mode(std::vector<gl_vertex>& text_out) {
        const double r = rest_box.radius();
        draw_mesh(model(), {0.74, 0.76, 0.8});
        // Grid and axes in world space.
        line_batch world;
        const double step = std::pow(10.0, std::floor(std::log10(r))) / 2;
        add_grid(world, {rest_box.center().x, rest_box.center().y, 0}, rest_box.lo.z - 0.02 * r, step,
                 2 * static_cast<int>(std::ceil(2.2 * r / step)));
        world.add({0, 0, 0}, {0.6 * r, 0, 0}, {0.9, 0.25, 0.2});
        world.add({0, 0, 0}, {0, 0.6 * r, 0}, {0.3, 0.8, 0.3});
        world.add({0, 0, 0}, {0, 0, 0.6 * r}, {0.3, 0.45, 1.0});
        if (!cam.orbit_mode && cam.ball.axis != vec3d{} && cam.ball.dragging) {
            // The constraint axis (camera space) through the target.
            const vec3d a = rota::transform_vector(rota::camera_to_world(view()), cam.ball.axis);
            world.add(cam.orbit.target - a * r, cam.orbit.target + a * r, {1.0, 0.55, 0.1});
        }
        glEnable(GL_DEPTH_TEST);
        draw_batch(world.v, projection() * view(), GL_LINES);
        // The drag: its circle and displacement (model space).
        line_batch local;
        if (drag) {
            add_circle(local, drag->center, drag->radius, {1.0, 0.85, 0.2});
            if (live) local.add(drag->center, drag->center + live->translation, {1.0, 0.85, 0.2});
        } else if (hover) {
            add_circle(local, *hover, deform.radius, {0.9, 0.8, 0.4});
        }
        glDisable(GL_DEPTH_TEST);
        draw_batch(local.v, projection() * view() * model(), GL_LINES);
        glEnable(GL_DEPTH_TEST);
        if (!text) return;
        std::ostringstream s;
        s.precision(3);
        s << (cam.orbit_mode ? "orbit camera"
                             : (cam.ball.style == rota::arcball_style::trackball ? "arcball: trackball (lecture)"
                                                                                 : "arcball: Shoemake rim"));
        if (!cam.orbit_mode) {
            const auto c = cam.ball.constraint;
            s << (c == rota::arcball_constraint::none
                      ? ""
                      : (c == rota::arcball_constraint::camera_axes ? ", camera axes" : ", body axes"))
              << (cam.ball.incremental ? ", incremental" : "");
        }
        s << "   H: help\ntwist " << deform.twist_deg << "  taper " << deform.taper << "  bend " << deform.bend_deg
          << "  axis " << axis_name(deform.axis) << " [" << std::min(deform.lo, deform.hi) << ", "
          << std::max(deform.lo, deform.hi) << "]   drags " << deform.drags.size() << "  radius " << deform.radius
          << (deform.fold_free ? " (fold-free)" : "");
        const double scale = width < 800 ? 1.0 : 1.5;
        add_text(text_out, s.str(), 10, height - 26 * scale, scale, {0.85, 0.87, 0.9});
    }

    void draw_compare_mode(std::vector<gl_vertex>& text_out) {
        const mat4d shape = normalising_transform(bounding_box(mesh), 1.25);
        const mat4d vp = projection() * view();
        line_batch lines;
        add_grid(lines, {0, 0, 0}, -3.7, 1.0, 20);
        const int copies = 7, samples = 64;
        const vec3d e = bounding_box(mesh).hi - bounding_box(mesh).lo;
        const std::size_t longest = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
        vec3d tip{};
        tip[longest] = 0.625;
        for (const method m : methods) {
            const vec3d color = method_color(m);
            for (int i = 0; i < copies; ++i) draw_mesh(interpolated(m, i / double(copies - 1)) * shape, color * 0.85);
            if (animate && opt.screenshot.empty()) draw_mesh(interpolated(m, anim_t) * shape, {0.95, 0.95, 0.95});
            // The paths of both ends of the shape's long axis.
            for (const double end : {1.0, -1.0})
                for (int i = 0; i < samples; ++i) {
                    const double t0 = i / double(samples), t1 = (i + 1) / double(samples);
                    lines.add(rota::transform_point(interpolated(m, t0), tip * end),
                              rota::transform_point(interpolated(m, t1), tip * end), color);
                }
        }
        draw_batch(lines.v, vp, GL_LINES);
        if (!text) return;
        for (std::size_t k = 0; k < 4; ++k) {
            const vec3d w = rota::project(vec3d{column_x(k), 0, 3.6}, view(), projection(), viewport());
            const std::string label = method_label(methods[k]);
            const double scale = std::max(1.0, std::min(2.5, width / 480.0));
            if (w.z > 0 && w.z < 1)
                add_text(text_out, label, w.x - text_width(label, scale) / 2, height - w.y - 8 * scale, scale,
                         method_color(methods[k]) * 0.6 + vec3d{0.4, 0.4, 0.4});
        }
        const double scale = width < 800 ? 1.0 : 1.5;
        add_text(text_out, "the same two key poses; interpolate_affine: a pair with scale and shear", 10,
                 height - 16 * scale, scale, {0.85, 0.87, 0.9});
    }

    void draw() {
        update_mesh();
        glViewport(0, 0, width, height);
        glClearColor(0.11f, 0.12f, 0.14f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        std::vector<gl_vertex> text_out;
        if (mode == view_mode::view)
            draw_view_mode(text_out);
        else
            draw_compare_mode(text_out);
        if (text && help) {
            std::istringstream lines(help_text);
            const double scale = width < 800 ? 1.0 : 1.5;
            double y = 8 * scale;
            for (std::string line; std::getline(lines, line); y += 12 * scale)
                add_text(text_out, line, 10, y, scale, {1, 1, 0.8});
        }
        glDisable(GL_DEPTH_TEST);
        draw_batch(text_out, rota::ortho(0.0, double(width), double(height), 0.0, -1.0, 1.0), GL_TRIANGLES);
    }
};

// ---- GLFW --------------------------------------------------------------------------------------------------

std::string glfw_error;
void on_glfw_error(int, const char* description) {
    glfw_error = description ? description : "unknown error";
}

viewer* from(GLFWwindow* w) {
    return static_cast<viewer*>(glfwGetWindowUserPointer(w));
}

// Mouse positions in framebuffer pixels (y down), which differ from window units on HiDPI screens.
vec2d cursor(GLFWwindow* w) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    int ww = 1, wh = 1, fw = 1, fh = 1;
    glfwGetWindowSize(w, &ww, &wh);
    glfwGetFramebufferSize(w, &fw, &fh);
    return {x * fw / std::max(ww, 1), y * fh / std::max(wh, 1)};
}

void install_callbacks(GLFWwindow* window) {
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        if (action == GLFW_PRESS)
            from(w)->press(button, mods, cursor(w));
        else
            from(w)->release();
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) {
        const bool ctrl =
            glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
        from(w)->move(cursor(w), ctrl);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
        const bool ctrl =
            glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
        from(w)->scroll(dy, ctrl);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (action == GLFW_RELEASE) return;
        if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(w, GLFW_TRUE);
        from(w)->key(key, mods);
    });
}

class glfw_session {
public:
    glfw_session() {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit())
            fail(3, "cannot open a window: " + glfw_error +
                        " (no display? for --screenshot without one, run: xvfb-run -a rota-viewer ...)");
    }
    ~glfw_session() { glfwTerminate(); }
    glfw_session(const glfw_session&) = delete;
    glfw_session& operator=(const glfw_session&) = delete;
};

int run(const std::vector<std::string>& args) {
    viewer v;
    v.opt = parse_options(args);
    const options& o = v.opt;
    if (!o.screenshot.empty()) {
        const std::filesystem::path dir = std::filesystem::path(o.screenshot).parent_path();
        std::error_code ec;
        if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
            fail(1, "cannot write '" + o.screenshot + "': no such directory '" + dir.string() + "'");
    }
    // Everything that can fail without a display is checked before opening one.
    v.rest = load_mesh(o);
    v.rest_box = bounding_box(v.rest);
    v.mesh = v.rest;
    v.deform = o.deform;
    if (o.bounds) {
        const std::size_t s = static_cast<std::size_t>(o.deform.axis);
        const double extent = v.rest_box.hi[s] - v.rest_box.lo[s];
        if (!(extent > 0)) usage_error(std::string("the mesh has no extent along ") + axis_name(o.deform.axis));
        v.deform.lo = (o.bounds->first - v.rest_box.lo[s]) / extent;
        v.deform.hi = (o.bounds->second - v.rest_box.lo[s]) / extent;
    }
    v.deform.radius = 0.15 * v.rest_box.radius();
    if (o.tilt_deg != 0) v.tilt = rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), rota::radians(o.tilt_deg));
    v.text = o.text;
    v.mode = o.mode;
    const bool shot = !o.screenshot.empty();

    glfw_session session;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    if (shot) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(shot ? 64 : o.width, shot ? 64 : o.height, "rota-viewer", nullptr, nullptr);
    if (!window)
        fail(3, "no OpenGL 3.3 core context: " + glfw_error +
                    " (rota-viewer needs OpenGL 3.3; Mesa's software driver has it: apt-get install libgl1-mesa-dri)");
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    std::string error;
    v.mesh_program = make_program(mesh_vertex_shader, mesh_fragment_shader, error);
    v.line_program = make_program(line_vertex_shader, line_fragment_shader, error);
    if (!error.empty()) fail(3, error);
    v.mesh_vao.create();
    v.line_vao.create();
    glEnable(GL_MULTISAMPLE);

    if (shot) {
        offscreen_target target;
        if (!target.create(o.width, o.height)) fail(3, "cannot create an offscreen framebuffer");
        v.width = o.width;
        v.height = o.height;
        v.reset_camera();
        if (o.orbit) v.cam.set_orbit_mode(true);
        v.draw();
        const std::vector<unsigned char> rgb = target.read();
        if (!stbi_write_png(o.screenshot.c_str(), o.width, o.height, 3, rgb.data(), o.width * 3))
            fail(1, "cannot write '" + o.screenshot + "'");
        std::cout << "rota-viewer: wrote " << o.screenshot << " (" << o.width << "x" << o.height << ")\n";
        glfwDestroyWindow(window);
        return 0;
    }

    glfwSetWindowUserPointer(window, &v);
    install_callbacks(window);
    glfwGetFramebufferSize(window, &v.width, &v.height);
    v.width = std::max(v.width, 1);
    v.height = std::max(v.height, 1);
    v.reset_camera();
    if (o.orbit) v.cam.set_orbit_mode(true);
    std::cout << "rota-viewer: press H in the window for the keys\n";
    const double start = glfwGetTime();
    while (!glfwWindowShouldClose(window)) {
        const bool animating = v.mode == view_mode::compare && v.animate;
        if (animating)
            glfwPollEvents();
        else
            glfwWaitEventsTimeout(0.25);
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        if (w == 0 || h == 0) continue;  // minimised: nothing to draw, and no aspect
        v.resize(w, h);
        v.anim_t = 0.5 - 0.5 * std::cos(0.8 * (glfwGetTime() - start));
        v.draw();
        if (v.save_requested) {  // S or F12: the frame just drawn, before it is shown
            v.save_requested = false;
            const std::string path = "rota-viewer-" + std::to_string(++v.saved) + ".png";
            glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
            glReadBuffer(GL_BACK);
            const std::vector<unsigned char> rgb = read_pixels(w, h);
            const bool ok = stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3) != 0;
            std::cout << (ok ? "rota-viewer: wrote " : "rota-viewer: cannot write ") << path << std::endl;
        }
        glfwSwapBuffers(window);
    }
    glfwDestroyWindow(window);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    omerr().disable();
    omout().disable();
    omlog().disable();
    return rota_apps::run_reporting_errors("rota-viewer",
                                           [&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
}
