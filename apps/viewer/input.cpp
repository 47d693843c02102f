// SPDX-License-Identifier: MIT
// rota-viewer's input (input.hpp): the arcball and orbit drags, pan, zoom, the Gaussian drag picked
// on the surface, and the keys.
#include "input.hpp"

#include <algorithm>
#include <cmath>

namespace rota_viewer {

namespace {

void begin_deform_drag(scene& s, const vec2d& p) {
    const mat4d mv = s.view() * s.model();
    const auto hit = pick(s.mesh, rota::screen_ray(mv, s.projection(), s.viewport(), p));
    if (!hit) return;
    s.drag = rota::begin_drag(*hit, s.deform.radius, mv, s.projection(), s.viewport(), p);
    s.drag->fold_free = s.deform.fold_free;
    s.dragging = drag_kind::deform;
}

template <class E>
E next_of(E value, E first, E second, E third) {
    return value == first ? second : (value == second ? third : first);
}

// The camera and display keys; false for any other key.
bool view_key(scene& s, int k) {
    rota::arcball<double>& ball = s.cam.ball;
    switch (k) {
        case GLFW_KEY_A:
            ball.style = next_of(ball.style, rota::arcball_style::trackball, rota::arcball_style::shoemake,
                                 rota::arcball_style::trackball);
            return true;
        case GLFW_KEY_C:
            ball.constraint = next_of(ball.constraint, rota::arcball_constraint::none,
                                      rota::arcball_constraint::camera_axes, rota::arcball_constraint::body_axes);
            return true;
        case GLFW_KEY_I:
            ball.incremental = !ball.incremental;
            return true;
        case GLFW_KEY_O:
            s.cancel_drags();
            s.cam.set_orbit_mode(!s.cam.orbit_mode);
            return true;
        case GLFW_KEY_K:
            s.tilt = rota::angle(s.tilt) > 0
                         ? quatd{}
                         : rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), rota::radians(55.0));
            return true;
        case GLFW_KEY_HOME:
            s.reset_camera();
            return true;
        case GLFW_KEY_M:
            s.set_mode(s.mode == view_mode::view ? view_mode::compare : view_mode::view);
            return true;
        case GLFW_KEY_SPACE:
            s.animate = !s.animate;
            return true;
        case GLFW_KEY_H:
        case GLFW_KEY_F1:
            s.help = !s.help;
            return true;
        case GLFW_KEY_S:
        case GLFW_KEY_F12:
            s.save_requested = true;
            return true;
        default:
            return false;
    }
}

void reset_deformers(scene& s) {
    s.cancel_drags();
    const double radius = s.deform.radius;
    s.deform = deformers{};
    s.deform.radius = radius;
}

// The deformer keys (shift reverses the step); false for any other key.
bool deformer_key(scene& s, int k, bool shift) {
    deformers& d = s.deform;
    const double sign = shift ? -1.0 : 1.0;
    switch (k) {
        case GLFW_KEY_T:
            d.twist_deg += 15 * sign;
            break;
        case GLFW_KEY_P:
            d.taper -= 0.1 * sign;
            break;
        case GLFW_KEY_B:
            d.bend_deg += 15 * sign;
            break;
        case GLFW_KEY_X:
            d.axis = next_of(d.axis, rota::deform_axis::x, rota::deform_axis::y, rota::deform_axis::z);
            break;
        case GLFW_KEY_LEFT_BRACKET:
        case GLFW_KEY_RIGHT_BRACKET: {
            double& b = shift ? d.hi : d.lo;
            b = rota::clamp(b + (k == GLFW_KEY_RIGHT_BRACKET ? 0.05 : -0.05), 0.0, 1.0);
            break;
        }
        case GLFW_KEY_L:
            d.fold_free = !d.fold_free;
            return true;  // for the next drags: the mesh stays
        case GLFW_KEY_R:
            reset_deformers(s);
            break;
        default:
            return false;
    }
    s.dirty = true;
    return true;
}

bool ctrl_held(GLFWwindow* w) {
    return glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
}

scene& scene_of(GLFWwindow* w) {
    return *static_cast<scene*>(glfwGetWindowUserPointer(w));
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

}  // namespace

void press(scene& s, int button, int mods, const vec2d& p) {
    if (s.dragging != drag_kind::none) return;
    s.last_mouse = s.mouse = p;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (button == GLFW_MOUSE_BUTTON_LEFT && ctrl && s.mode == view_mode::view) {
        begin_deform_drag(s, p);
    } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE ||
               (button == GLFW_MOUSE_BUTTON_LEFT && shift)) {
        s.dragging = drag_kind::pan;
    } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
        s.dragging = drag_kind::rotate;
        if (!s.cam.orbit_mode) s.cam.ball.begin(rota::pixel_to_ball(s.viewport(), p));
    }
}

void move(scene& s, const vec2d& p, bool ctrl) {
    s.mouse = p;
    if (s.dragging == drag_kind::rotate) {
        if (s.cam.orbit_mode)
            s.cam.orbit.rotate_pixels(p - s.last_mouse, static_cast<double>(s.height));
        else
            (void)s.cam.ball.drag(rota::pixel_to_ball(s.viewport(), p));
    } else if (s.dragging == drag_kind::pan) {
        s.cam.pan(s.viewport(), s.last_mouse, p, s.aspect());
    } else if (s.dragging == drag_kind::deform) {
        s.live = s.drag->at(p);
        s.dirty = true;
    }
    s.last_mouse = p;
    s.hover.reset();
    if (ctrl && s.dragging == drag_kind::none && s.mode == view_mode::view)
        s.hover = pick(s.mesh, rota::screen_ray(s.view() * s.model(), s.projection(), s.viewport(), p));
}

void release(scene& s) {
    if (s.dragging == drag_kind::rotate && !s.cam.orbit_mode) s.cam.ball.end();
    if (s.dragging == drag_kind::deform) {
        if (s.live) s.deform.drags.push_back(*s.live);
        s.live.reset();
        s.drag.reset();
        s.dirty = true;  // the same shape, now from the committed list
    }
    s.dragging = drag_kind::none;
}

void scroll(scene& s, double dy, bool ctrl) {
    if (!ctrl && s.dragging != drag_kind::deform) {
        s.cam.orbit.dolly(std::pow(0.9, dy));
        return;
    }
    s.deform.radius *= std::pow(1.1, dy);
    if (s.drag) {
        s.drag->radius = s.deform.radius;
        s.live = s.drag->at(s.mouse);
        s.dirty = true;
    }
}

void key(scene& s, int k, int mods) {
    if (!view_key(s, k)) deformer_key(s, k, (mods & GLFW_MOD_SHIFT) != 0);
}

void install_callbacks(GLFWwindow* window) {
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        if (action == GLFW_PRESS)
            press(scene_of(w), button, mods, cursor(w));
        else
            release(scene_of(w));
    });
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { move(scene_of(w), cursor(w), ctrl_held(w)); });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { scroll(scene_of(w), dy, ctrl_held(w)); });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int k, int, int action, int mods) {
        if (action == GLFW_RELEASE) return;
        if (k == GLFW_KEY_ESCAPE || k == GLFW_KEY_Q) glfwSetWindowShouldClose(w, GLFW_TRUE);
        key(scene_of(w), k, mods);
    });
}

}  // namespace rota_viewer
