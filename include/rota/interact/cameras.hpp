// SPDX-License-Identifier: MIT
// rota/interact/cameras.hpp: the lecture's "spherical camera" (an orbit camera, three.js's
// OrbitControls) and a roll-pitch-yaw fly camera, as value types whose view() is a look_at view.
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/axis_angle.hpp"
#include "../rotation/matrix.hpp"
#include "../view/camera.hpp"
#include "../view/picking.hpp"

namespace rota {

// ---- orbit and fly cameras -----------------------------------------------------------------------------

namespace detail {
/// How close the orbit camera's polar angle may come to the poles: 1e-6 rad (three.js's
/// Spherical.makeSafe EPS) for double and long double; sqrt(epsilon) ~ 3.5e-4 rad for float, where
/// 1e-6 would leave sin(phi) at ~8 epsilon, look_at's limit of "parallel".
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T pole_margin() noexcept {
    return epsilon<T> <= T(1e-12) ? T(1e-6) : T(3.4526698e-4);
}
}  // namespace detail

/// The lecture's "spherical camera" (three.js OrbitControls + Spherical): the eye on a sphere of radius
/// `distance` around `target`, at polar angle phi from `up` and azimuth theta about it, theta = 0 on
/// the +z side and growing toward +x (for up = +y: offset = distance (sin phi sin theta, cos phi,
/// sin phi cos theta)). Another up turns that frame by rotation_between(+y, up) (so for up = +z,
/// theta = 0 is on the -y side, Blender's front view).
/// view() is computed in closed form from the angles and equals look_at(eye(), target, up) to
/// rounding. phi is clamped to [max(min_phi, margin), min(max_phi, pi - margin)] with margin 1e-6 rad
/// (three.js's makeSafe; sqrt(epsilon) for float), so look_at never meets up parallel to the view
/// direction; distance is clamped to [min_distance, max_distance]. Defaults as three.js's
/// OrbitControls: polar limits [0, pi], distance limits [0, inf), rotate_pixels turns 2 pi per
/// viewport height (rotateSpeed 1), dolly by 0.95 per wheel step (zoomSpeed 1).
/// Degenerate input: phi at or past a pole is clamped; distance <= min_distance (0 by default) puts the
/// eye on the target, where the view keeps the orientation of the angles; up = 0 is taken as +y; NaN
/// members give a NaN view.
template <class T>
struct orbit_camera {
    /// The point the camera orbits and looks at.
    vec3<T> target{};
    /// The eye's distance from the target (clamped to [min_distance, max_distance] when used).
    T distance{1};
    /// The azimuth about `up`, in radians: 0 on the +z side (for up = +y), growing toward +x.
    T theta{0};
    /// The polar angle from `up`, in radians (clamped away from the poles when used); pi/2 is level.
    T phi{half_pi<T>};
    /// The world up direction the angles are measured from (any length; zero is taken as +y).
    vec3<T> up{T(0), T(1), T(0)};
    /// \name Limits
    ///@{

    /// The limits of phi (radians, [0, pi] by default) and of the distance ([0, inf) by default).
    T min_phi{0}, max_phi{pi<T>};
    T min_distance{0}, max_distance{detail::infinity<T>};
    ///@}

    /// phi clamped to [max(min_phi, margin), min(max_phi, pi - margin)], margin 1e-6 rad (float: sqrt(epsilon)).
    [[nodiscard]] ROTA_FUNC constexpr T clamped_phi() const noexcept {
        const T lo = min_phi > detail::pole_margin<T>() ? min_phi : detail::pole_margin<T>();
        const T hi = max_phi < pi<T> - detail::pole_margin<T>() ? max_phi : pi<T> - detail::pole_margin<T>();
        return rota::clamp(phi, lo, hi);
    }
    /// distance clamped to [max(min_distance, 0), max_distance].
    [[nodiscard]] ROTA_FUNC constexpr T clamped_distance() const noexcept {
        return rota::clamp(distance, min_distance > T(0) ? min_distance : T(0), max_distance);
    }
    /// The rotation from the y-up frame to the `up` frame.
    [[nodiscard]] ROTA_FUNC quat<T> up_frame() const noexcept {
        return up == vec3<T>{} ? quat<T>{} : rotation_between(vec3<T>{T(0), T(1), T(0)}, up);
    }
    /// The camera's axes in world space as the columns right, up, back (= the direction from the
    /// target to the eye): the rotation of camera_to_world(view()).
    [[nodiscard]] ROTA_FUNC mat3<T> frame() const noexcept {
        const T p = clamped_phi();
        const T sp = std::sin(p), cp = std::cos(p), st = std::sin(theta), ct = std::cos(theta);
        // Spherical (three.js): back = (sp st, cp, sp ct); right = d back / d theta normalised;
        // camera up = -d back / d phi.
        const mat3<T> local = mat3<T>::from_cols({ct, T(0), -st}, {-cp * st, sp, -cp * ct}, {sp * st, cp, sp * ct});
        return to_mat3(up_frame()) * local;
    }
    /// The eye position: target + clamped_distance() times the back axis (column 2 of frame()).
    [[nodiscard]] ROTA_FUNC vec3<T> eye() const noexcept { return target + frame().col[2] * clamped_distance(); }
    /// The world-to-camera view matrix, look_at(eye(), target, up) to rounding.
    [[nodiscard]] ROTA_FUNC mat4<T> view() const noexcept {
        const mat3<T> f = frame();
        const vec3<T> e = target + f.col[2] * clamped_distance();
        const mat3<T> r = transpose(f);
        return to_mat4(r, -(r * e));
    }

    /// Turns by (d_theta, d_phi) and applies the limits (three.js rotateLeft(a) is rotate(-a, 0),
    /// rotateUp(a) is rotate(0, -a)).
    ROTA_FUNC void rotate(T d_theta, T d_phi) noexcept {
        theta = wrap_angle(theta + d_theta);
        phi += d_phi;
        phi = clamped_phi();
    }
    /// A mouse drag of `delta` pixels (y down): 2 pi per viewport height on both axes, as
    /// OrbitControls (dragging right turns the scene right, dragging down tilts it toward the viewer).
    ROTA_FUNC void rotate_pixels(const vec2<T>& delta, T viewport_height) noexcept {
        if (!(viewport_height > T(0))) return;
        rotate(-two_pi<T> * delta.x / viewport_height, -two_pi<T> * delta.y / viewport_height);
    }
    /// Multiplies the distance by `factor` (< 1 moves in) and applies the limits. OrbitControls'
    /// wheel step is 0.95 (in) or 1 / 0.95 (out).
    ROTA_FUNC void dolly(T factor) noexcept {
        distance *= factor;
        distance = clamped_distance();
    }
    /// Pans so that the target follows the mouse from `from` to `to` (pixels, y down) in the plane
    /// through the target parallel to the screen (drag_to_world): the scene moves with the mouse.
    ROTA_FUNC void pan(const mat4<T>& proj, const vec4<T>& viewport, const vec2<T>& from, const vec2<T>& to) noexcept {
        const vec3<T> t = drag_to_world(view(), proj, viewport, target, from, to);
        if (is_finite(t)) target -= t;
    }
    /// Sets theta, phi and distance so that the eye is at `position` (phi and distance then clamped).
    /// position == target keeps the angles and sets the distance to 0.
    ROTA_FUNC void look_from(const vec3<T>& position) noexcept {
        const vec3<T> v = rota::rotate(conjugate(up_frame()), position - target);
        distance = length(v);
        if (distance > T(0)) {
            theta = std::atan2(v.x, v.z);
            phi = std::atan2(std::sqrt(v.x * v.x + v.z * v.z), v.y);
        }
        phi = clamped_phi();
        distance = clamped_distance();
    }
};

/// A roll-pitch-yaw ("fly" / first-person) camera: orientation R = Ry(yaw) Rx(pitch) Rz(roll)
/// (camera to world, active rotations), so yaw turns about world +y (positive: to the left), pitch
/// about the camera's right axis (positive: looking up) and roll about the viewing direction. All
/// zero looks down world -z with +y up, as look_at's identity. view() equals
/// look_at(position, position + forward(), up()) to rounding, and with roll = 0 and |pitch| < pi/2
/// also look_at(position, position + forward(), +y). pitch is clamped to [-pitch_limit,
/// pitch_limit] (pi/2 by default: straight up and down are allowed and still give a valid view;
/// set infinity for a free flight camera that can loop).
/// Degenerate input: none beyond NaN members, which give a NaN view.
template <class T>
struct fly_camera {
    /// The eye position in world space.
    vec3<T> position{};
    /// \name Angles
    ///@{

    /// Yaw about world +y, pitch about the camera's right axis, roll about the viewing direction, in radians.
    T yaw{0}, pitch{0}, roll{0};
    ///@}
    /// The largest |pitch|, in radians (pi/2 by default; infinity for no limit).
    T pitch_limit{half_pi<T>};

    /// pitch clamped to [-pitch_limit, pitch_limit].
    [[nodiscard]] ROTA_FUNC constexpr T clamped_pitch() const noexcept {
        return rota::clamp(pitch, -pitch_limit, pitch_limit);
    }
    /// Camera to world: the columns are right, up and back.
    [[nodiscard]] ROTA_FUNC mat3<T> orientation() const noexcept {
        return to_mat3(rotation_y(yaw) * rotation_x(clamped_pitch()) * rotation_z(roll));
    }
    /// The camera's right axis in world space (column 0 of orientation()).
    [[nodiscard]] ROTA_FUNC vec3<T> right() const noexcept { return orientation().col[0]; }
    /// The camera's up axis in world space (column 1 of orientation()).
    [[nodiscard]] ROTA_FUNC vec3<T> up() const noexcept { return orientation().col[1]; }
    /// The viewing direction in world space (minus column 2 of orientation()).
    [[nodiscard]] ROTA_FUNC vec3<T> forward() const noexcept { return -orientation().col[2]; }
    /// The world-to-camera view matrix, look_at(position, position + forward(), up()) to rounding.
    [[nodiscard]] ROTA_FUNC mat4<T> view() const noexcept {
        const mat3<T> r = transpose(orientation());
        return to_mat4(r, -(r * position));
    }
    /// Adds to the angles (yaw and roll wrapped to (-pi, pi], pitch clamped).
    ROTA_FUNC void turn(T d_yaw, T d_pitch, T d_roll) noexcept {
        yaw = wrap_angle(yaw + d_yaw);
        pitch += d_pitch;
        pitch = clamped_pitch();
        roll = wrap_angle(roll + d_roll);
    }
    /// Moves by `local` in camera coordinates: x right, y up, z back (move({0, 0, -s}) flies s forward).
    ROTA_FUNC void move(const vec3<T>& local) noexcept { position += orientation() * local; }
};

}  // namespace rota
