// SPDX-License-Identifier: MIT
// rota-viewer's camera, without any OpenGL: rota's arcball controller and orbit camera sharing one
// target and distance, and the distance that frames a bounding sphere.
#pragma once

#include <algorithm>
#include <cmath>

#include <rota/rota.hpp>

#include "mesh.hpp"

namespace rota_viewer {

// ---- camera ----------------------------------------------------------------------------------------

// Two ways of turning the view with the mouse, sharing the target and the distance:
//  - arcball (default): view = Tr(0, 0, -distance) R(ball.current()) Tr(-target). The ball's
//    rotation is the scene's orientation in camera space, so the trackball of docs/lecture.md (or Shoemake's
//    arcball, or a drag constrained to an axis) turns the scene under the mouse, with roll;
//  - orbit: the "spherical camera" of docs/lecture.md (theta, phi about the world's z axis, no roll).
// Switching keeps the eye: orbit -> arcball exactly; arcball -> orbit drops the roll.
struct camera {
    bool orbit_mode = false;
    rota::arcball<double> ball{};
    rota::orbit_camera<double> orbit{};
    double fovy = rota::radians(40.0);

    camera() { orbit.up = {0, 0, 1}; }

    [[nodiscard]] mat4d view() const {
        if (orbit_mode) return orbit.view();
        const mat3d r = rota::to_mat3(ball.current());
        return rota::to_mat4(r, vec3d{0, 0, -orbit.clamped_distance()} - r * orbit.target);
    }
    [[nodiscard]] mat4d projection(double aspect) const {
        const double d = orbit.clamped_distance();
        return rota::perspective(fovy, aspect, 0.02 * d, 50.0 * d + 10.0);
    }
    // The orbit angles (radians) and distance; the arcball takes the same view.
    void set(double theta, double phi, double distance) {
        orbit.theta = theta;
        orbit.phi = phi;
        orbit.distance = distance;
        ball = rota::arcball<double>{ball.style, ball.radius, ball.incremental, ball.constraint};
        ball.orientation = rota::to_quat(rota::linear_part(orbit.view()));
    }
    void set_orbit_mode(bool on) {
        if (on == orbit_mode) return;
        ball.end();
        if (on)
            orbit.look_from(rota::camera_position(view()));
        else
            ball.orientation = rota::to_quat(rota::linear_part(orbit.view()));
        orbit_mode = on;
    }
    // Pan: the target follows the mouse exactly (drag_to_world at the target's depth).
    void pan(const vec4d& viewport, const vec2d& from, const vec2d& to, double aspect) {
        const vec3d t = rota::drag_to_world(view(), projection(aspect), viewport, orbit.target, from, to);
        if (rota::is_finite(t)) orbit.target -= t;
    }
};

// The distance from which a sphere of `radius` fills the view of `fovy` (radians) and `aspect`
// without touching its edges: the sphere lies inside the cone of the narrower half-angle a when
// distance >= radius / sin(a); 5 % of margin.
inline double framing_distance(double radius, double fovy, double aspect) {
    const double half_height = fovy / 2, half_width = std::atan(std::tan(fovy / 2) * aspect);
    return 1.05 * radius / std::sin(std::min(half_height, half_width));
}

}  // namespace rota_viewer
