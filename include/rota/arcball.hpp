// SPDX-License-Identifier: MIT
// rota/arcball.hpp: turning things with the mouse (lecture, "Interacting with camera"): the
// lecture's trackball (ArcBallProjection), Shoemake's arcball, a small arcball controller with
// Shoemake's constraint axes, and orbit ("spherical") and roll-pitch-yaw fly cameras.
//
// Frames. Ball coordinates p = (x, y) are camera-space x (right) and y (up), scaled so that the ball
// has radius 1 (pixel_to_ball does it for a viewport, y flipped); points on the ball get z >= 0,
// toward the viewer (view space +z, the camera looks down -z). Every rotation here is therefore a
// camera-space rotation:
//   - to turn an object drawn with view V and model rotation R_m: R_m <- R_w R_m with
//     R_w = R_V^T R(q) R_V (view_rotation_to_world(q, V));
//   - to turn the camera about a pivot instead (the scene appears to turn by q):
//     V <- rotate_view_about(V, pivot, q).
// Quaternions follow quat.hpp (Hamilton, q1 * q2 applies q2 first).
//
// Two rotation rules, both path independent when taken from the press point:
//   arcball_rotation (DESIGN.md, the lecture): rotation_between(trackball_point(p1),
//     trackball_point(p2)), i.e. the minimal rotation by the arc angle between the two ball points;
//   shoemake_rotation (Shoemake, "ARCBALL", Graphics Interface 1992; Graphics Gems IV): the
//     quaternion [v1 x v2, v1 . v2] of the rim-clamped arcball points, which rotates by TWICE the arc
//     angle (a drag across the whole ball is a full turn).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "axis_angle.hpp"
#include "camera.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

namespace detail {
// A parameter type that does not take part in template argument deduction, so that
// trackball_point(vec2f{...}, 0.8) takes the 0.8 as a float.
template <class T>
struct non_deduced {
    using type = T;
};
template <class T>
using non_deduced_t = typename non_deduced<T>::type;
}  // namespace detail

// ---- ball points and rotations ----------------------------------------------------------------------

// The lecture's ArcBallProjection, with a radius r (default 1; SGI's trackball.c uses 0.8):
//   d = |p|;  d < r / sqrt 2:  (p, sqrt(r^2 - d^2))   (the sphere)
//             otherwise:       (p, r^2 / (2 d))        (the hyperbola; 1/(2d) for r = 1)
// The two pieces meet at d = r / sqrt 2 with the same value and slope (C^1), so the rotation has no
// jump at the rim and the whole screen is usable (G. Bell's virtual trackball, 1993). The result is
// not unit: arcball_rotation only uses its direction. p = 0 gives (0, 0, r); points far outside
// give z -> 0+. A radius <= 0, infinite or NaN, or a NaN or infinite p, gives all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> trackball_point(const vec2<T>& p, detail::non_deduced_t<T> radius = T(1)) noexcept {
    if (!(radius > T(0) && detail::finite(radius) && is_finite(p))) return detail::nan_vec3<T>();
    const T d2 = dot(p, p), r2 = radius * radius;
    if (d2 < r2 / T(2)) return {p.x, p.y, std::sqrt(r2 - d2)};
    return {p.x, p.y, r2 / (T(2) * std::sqrt(d2))};
}

// Shoemake's arcball projection (MouseOnSphere): the sphere of radius r (default 1) for |p| <= r,
// and outside it the nearest point of the rim, (r p / |p|, 0): dragging outside the ball rolls about
// the view axis. The result lies on the sphere of radius r. A radius <= 0, infinite or NaN, or a
// NaN or infinite p, gives all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> arcball_point(const vec2<T>& p, detail::non_deduced_t<T> radius = T(1)) noexcept {
    if (!(radius > T(0) && detail::finite(radius) && is_finite(p))) return detail::nan_vec3<T>();
    const T d2 = dot(p, p), r2 = radius * radius;
    if (d2 > r2) {
        const T s = radius / std::sqrt(d2);
        return {p.x * s, p.y * s, T(0)};
    }
    return {p.x, p.y, std::sqrt(r2 - d2)};
}

// The rotation of a drag from ball point p1 to p2 (lecture, "Algorithm": q_i = ArcBallProjection(p_i),
// R = rotation between q1 and q2; DESIGN.md): rotation_between(trackball_point(p1), trackball_point(p2)),
// the minimal rotation taking the direction of the first onto the second, by the arc angle between
// them (the angle of the rotation is the angle seen at the ball's centre). p1 == p2 gives the
// identity exactly; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> arcball_rotation(const vec2<T>& p1, const vec2<T>& p2,
                                                 detail::non_deduced_t<T> radius = T(1)) noexcept {
    return rotation_between(trackball_point(p1, radius), trackball_point(p2, radius));
}

// Shoemake's arcball rotation (Qt_FromBallPoints): with v1, v2 the unit arcball points of p1 and p2,
// q = [v1 x v2, v1 . v2], the rotation about v1 x v2 by TWICE the angle between v1 and v2. As
// quaternions of unit pure quaternions q = v2 v1*, so successive drags telescope exactly:
// q(v2 -> v3) q(v1 -> v2) = v3 v2* v2 v1* = q(v1 -> v3), Shoemake's reason for the double angle (a
// drag across the full diameter is then 360 degrees).
// p1 == p2 gives the identity; two opposite rim points give q = (0, 0, 0, -1), a full turn, i.e. the
// identity rotation; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> shoemake_rotation(const vec2<T>& p1, const vec2<T>& p2,
                                                  detail::non_deduced_t<T> radius = T(1)) noexcept {
    const vec3<T> v1 = arcball_point(p1, radius) / radius, v2 = arcball_point(p2, radius) / radius;
    return normalize(quat<T>::from_parts(cross(v1, v2), dot(v1, v2)));
}

// Shoemake's ConstrainToAxis: the unit point nearest to v on the great circle perpendicular to
// `axis`, taken on the near half of the ball (z >= 0), so that rotations between two constrained
// points turn about the axis only. v parallel to the axis (no nearest point) gives a fixed
// perpendicular: (1, 0, 0) for axis = +-z, else normalize(-axis.y, axis.x, 0). A zero axis
// constrains nothing: normalize(v). NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> constrain_to_axis(const vec3<T>& v, const vec3<T>& axis) noexcept {
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return normalize(v);
    vec3<T> p = normalize(v - a * dot(a, v));
    if (p == vec3<T>{}) {
        p = normalize(vec3<T>{-a.y, a.x, T(0)});
        return p == vec3<T>{} ? vec3<T>{T(1), T(0), T(0)} : p;
    }
    return p.z < T(0) ? -p : p;
}

// Ball coordinates of a mouse position (y down, as pixel_to_ndc): the ball of radius 1 is the
// largest circle centred in the viewport, so both axes use ONE scale, half the shorter side, and the
// ball stays round on non-square viewports (per-axis scaling, as in Shoemake's square demo window,
// would make it an ellipse); y is flipped to point up. For a ball centred elsewhere (on the object
// under the mouse) pass the square (cx - r, cy - r, 2r, 2r). A viewport with a zero (or negative, or
// NaN) side gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> pixel_to_ball(const vec4<T>& viewport, const vec2<T>& pixel) noexcept {
    const T half = (viewport.z < viewport.w ? viewport.z : viewport.w) / T(2);
    if (!(half > T(0))) {
        constexpr T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan};
    }
    return {(pixel.x - (viewport.x + viewport.z / T(2))) / half, ((viewport.y + viewport.w / T(2)) - pixel.y) / half};
}

// The world-space rotation that equals the camera-space rotation q under the rigid view V:
// R_V^T R(q) R_V (geometry-formulas.md §4.6). Apply it to an object's world orientation (before it:
// R_m <- R_w R_m) to make the object turn on screen by q.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> view_rotation_to_world(const quat<T>& q, const mat4<T>& view) noexcept {
    const quat<T> v = to_quat(to_mat3(view));
    return normalize(conjugate(v) * q * v);
}

// The view after turning the camera about the world point `pivot` so that the scene appears to turn
// by the camera-space rotation q about the pivot: V' = Tr(c) R(q) Tr(-c) V with c = V pivot (the
// pivot in view space). The pivot stays at the same place on screen and at the same distance from
// the eye. For a drag, start each update from the view at the press (path independent).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> rotate_view_about(const mat4<T>& view, const vec3<T>& pivot,
                                                  const quat<T>& q) noexcept {
    const mat3<T> r = to_mat3(q);
    const vec3<T> c = transform_point(view, pivot);
    return to_mat4(r * to_mat3(view), r * (xyz(view.col[3]) - c) + c);
}

// ---- the arcball controller ---------------------------------------------------------------------------

// Which projection and rotation rule the controller uses.
enum class arcball_style {
    trackball,  // the lecture's ArcBallProjection and arcball_rotation (rotation by the arc angle)
    shoemake,   // Shoemake's rim-clamped arcball_point and shoemake_rotation (twice the arc angle)
};

// Shoemake's constraint sets: the drag turns about the axis of the set nearest to the press point.
enum class arcball_constraint {
    none,
    camera_axes,  // view x, y, z
    body_axes,    // the object's own axes in camera space: the columns of R(orientation)
    custom_axes,  // custom_axes[0 .. custom_axis_count)
};

// A value-type arcball (Shoemake's Ball_*): begin(p) at the press, drag(p) at every mouse move,
// end() at the release; p in ball coordinates (pixel_to_ball). The rotation is camera-space (see the
// header comment for objects and cameras) and is current() = drag_rotation * orientation, where
// orientation is the rotation committed by the previous end() (Shoemake's qDown) and drag_rotation
// the rotation from the press point to the current point (qDrag).
//
// Path independence: drag_rotation depends only on the press point and the current point, so a
// closed mouse loop returns exactly to the orientation at the press. With incremental = true the
// controller instead composes the rotations between successive mouse samples (the lecture's "works
// in incrementing rotations", Bell's and three.js TrackballControls' way). With the trackball style
// that is path dependent: a mouse loop (going out and back by different ways) leaves a net rotation
// about the start point equal to the area the loop encloses on the ball (Gauss-Bonnet; a circle of
// radius 0.5 leaves 0.85 rad), the lecture's "drift of twist". With the Shoemake style the steps
// telescope (see shoemake_rotation) and only rounding accumulates. The mode is here to show the
// effect (tests/test_arcball.cpp measures it); prefer the default.
//
// Degenerate input: a NaN or infinite p is ignored (begin does nothing; drag returns current()
// unchanged); drag or end without begin do nothing; press point == current point gives the identity
// drag; a constraint axis parallel to the press point is handled by constrain_to_axis.
template <class T>
struct arcball {
    // settings
    arcball_style style{arcball_style::trackball};
    T radius{1};
    bool incremental{false};
    arcball_constraint constraint{arcball_constraint::none};
    vec3<T> custom_axes[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
    std::size_t custom_axis_count{0};
    // state
    quat<T> orientation{};    // committed by the last end()
    quat<T> drag_rotation{};  // of the current drag; identity when not dragging
    vec2<T> press{}, last{};  // the press point and the last sample
    vec3<T> axis{};           // the constraint axis of the current drag (zero: unconstrained)
    bool dragging{false};

    // The ball point of p for this style (on the sphere of radius `radius` or its hyperbola).
    [[nodiscard]] ROTA_FUNC vec3<T> ball_point(const vec2<T>& p) const noexcept {
        return style == arcball_style::shoemake ? arcball_point(p, radius) : trackball_point(p, radius);
    }

    // The rotation of this style from p1 to p2, constrained to `axis` when it is set.
    [[nodiscard]] ROTA_FUNC quat<T> rotation_from(const vec2<T>& p1, const vec2<T>& p2) const noexcept {
        vec3<T> a = ball_point(p1), b = ball_point(p2);
        if (axis != vec3<T>{}) {
            a = constrain_to_axis(a, axis);
            b = constrain_to_axis(b, axis);
        }
        if (style == arcball_style::shoemake) {
            a = normalize(a);
            b = normalize(b);
            return normalize(quat<T>::from_parts(cross(a, b), dot(a, b)));
        }
        return rotation_between(a, b);
    }

    ROTA_FUNC void begin(const vec2<T>& p) noexcept {
        if (!is_finite(p)) return;
        press = last = p;
        drag_rotation = quat<T>{};
        dragging = true;
        axis = {};
        if (constraint == arcball_constraint::none) return;
        // Shoemake's NearestConstraintAxis: the axis whose constrained point is nearest to the press.
        vec3<T> candidates[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
        std::size_t count = 3;
        if (constraint == arcball_constraint::body_axes) {
            const mat3<T> r = to_mat3(orientation);
            for (std::size_t i = 0; i < 3; ++i) candidates[i] = r.col[i];
        } else if (constraint == arcball_constraint::custom_axes) {
            count = custom_axis_count < 3 ? custom_axis_count : 3;
            for (std::size_t i = 0; i < count; ++i) candidates[i] = custom_axes[i];
        }
        const vec3<T> v = normalize(ball_point(p));
        T best = -std::numeric_limits<T>::infinity();
        for (std::size_t i = 0; i < count; ++i) {
            if (normalize(candidates[i]) == vec3<T>{}) continue;
            const T closeness = dot(constrain_to_axis(v, candidates[i]), v);
            if (closeness > best) {
                best = closeness;
                axis = normalize(candidates[i]);
            }
        }
    }

    // Moves the drag to p and returns current().
    ROTA_FUNC quat<T> drag(const vec2<T>& p) noexcept {
        if (!dragging || !is_finite(p)) return current();
        if (incremental) {
            drag_rotation = normalize(rotation_from(last, p) * drag_rotation);
            last = p;
        } else {
            drag_rotation = rotation_from(press, p);
        }
        return current();
    }

    ROTA_FUNC void end() noexcept {
        if (!dragging) return;
        orientation = current();
        drag_rotation = quat<T>{};
        dragging = false;
    }

    // The rotation to show now: drag_rotation * orientation (Shoemake's qNow = qDrag qDown).
    [[nodiscard]] ROTA_FUNC quat<T> current() const noexcept { return normalize(drag_rotation * orientation); }
};

// ---- orbit and fly cameras -----------------------------------------------------------------------------

namespace detail {
// How close the orbit camera's polar angle may come to the poles: 1e-6 rad (three.js's
// Spherical.makeSafe EPS) for double and long double; sqrt(epsilon) ~ 3.5e-4 rad for float, where
// 1e-6 would leave sin(phi) at ~8 epsilon, look_at's limit of "parallel".
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T pole_margin() noexcept {
    return epsilon<T> <= T(1e-12) ? T(1e-6) : T(3.4526698e-4);
}
}  // namespace detail

// The lecture's "spherical camera" (three.js OrbitControls + Spherical): the eye on a sphere of radius
// `distance` around `target`, at polar angle phi from `up` and azimuth theta about it, theta = 0 on
// the +z side and growing toward +x (for up = +y: offset = distance (sin phi sin theta, cos phi,
// sin phi cos theta)). Another up turns that frame by rotation_between(+y, up) (so for up = +z,
// theta = 0 is on the -y side, Blender's front view).
// view() is computed in closed form from the angles and equals look_at(eye(), target, up) to
// rounding. phi is clamped to [max(min_phi, margin), min(max_phi, pi - margin)] with margin 1e-6 rad
// (three.js's makeSafe; sqrt(epsilon) for float), so look_at never meets up parallel to the view
// direction; distance is clamped to [min_distance, max_distance]. Defaults as three.js's
// OrbitControls: polar limits [0, pi], distance limits [0, inf), rotate_pixels turns 2 pi per
// viewport height (rotateSpeed 1), dolly by 0.95 per wheel step (zoomSpeed 1).
// Degenerate input: phi at or past a pole is clamped; distance <= min_distance (0 by default) puts the
// eye on the target, where the view keeps the orientation of the angles; up = 0 is taken as +y; NaN
// members give a NaN view.
template <class T>
struct orbit_camera {
    vec3<T> target{};
    T distance{1};
    T theta{0};
    T phi{half_pi<T>};
    vec3<T> up{T(0), T(1), T(0)};
    T min_phi{0}, max_phi{pi<T>};
    T min_distance{0}, max_distance{std::numeric_limits<T>::infinity()};

    [[nodiscard]] ROTA_FUNC constexpr T clamped_phi() const noexcept {
        const T lo = min_phi > detail::pole_margin<T>() ? min_phi : detail::pole_margin<T>();
        const T hi = max_phi < pi<T> - detail::pole_margin<T>() ? max_phi : pi<T> - detail::pole_margin<T>();
        return rota::clamp(phi, lo, hi);
    }
    [[nodiscard]] ROTA_FUNC constexpr T clamped_distance() const noexcept {
        return rota::clamp(distance, min_distance > T(0) ? min_distance : T(0), max_distance);
    }
    // The rotation from the y-up frame to the `up` frame.
    [[nodiscard]] ROTA_FUNC quat<T> up_frame() const noexcept {
        return up == vec3<T>{} ? quat<T>{} : rotation_between(vec3<T>{T(0), T(1), T(0)}, up);
    }
    // The camera's axes in world space as the columns right, up, back (= the direction from the
    // target to the eye): the rotation of camera_to_world(view()).
    [[nodiscard]] ROTA_FUNC mat3<T> frame() const noexcept {
        const T p = clamped_phi();
        const T sp = std::sin(p), cp = std::cos(p), st = std::sin(theta), ct = std::cos(theta);
        // Spherical (three.js): back = (sp st, cp, sp ct); right = d back / d theta normalised;
        // camera up = -d back / d phi.
        const mat3<T> local = mat3<T>::from_cols({ct, T(0), -st}, {-cp * st, sp, -cp * ct}, {sp * st, cp, sp * ct});
        return to_mat3(up_frame()) * local;
    }
    [[nodiscard]] ROTA_FUNC vec3<T> eye() const noexcept { return target + frame().col[2] * clamped_distance(); }
    [[nodiscard]] ROTA_FUNC mat4<T> view() const noexcept {
        const mat3<T> f = frame();
        const vec3<T> e = target + f.col[2] * clamped_distance();
        const mat3<T> r = transpose(f);
        return to_mat4(r, -(r * e));
    }

    // Turns by (d_theta, d_phi) and applies the limits (three.js rotateLeft(a) is rotate(-a, 0),
    // rotateUp(a) is rotate(0, -a)).
    ROTA_FUNC void rotate(T d_theta, T d_phi) noexcept {
        theta = wrap_angle(theta + d_theta);
        phi += d_phi;
        phi = clamped_phi();
    }
    // A mouse drag of `delta` pixels (y down): 2 pi per viewport height on both axes, as
    // OrbitControls (dragging right turns the scene right, dragging down tilts it toward the viewer).
    ROTA_FUNC void rotate_pixels(const vec2<T>& delta, T viewport_height) noexcept {
        if (!(viewport_height > T(0))) return;
        rotate(-two_pi<T> * delta.x / viewport_height, -two_pi<T> * delta.y / viewport_height);
    }
    // Multiplies the distance by `factor` (< 1 moves in) and applies the limits. OrbitControls'
    // wheel step is 0.95 (in) or 1 / 0.95 (out).
    ROTA_FUNC void dolly(T factor) noexcept {
        distance *= factor;
        distance = clamped_distance();
    }
    // Pans so that the target follows the mouse from `from` to `to` (pixels, y down) in the plane
    // through the target parallel to the screen (drag_to_world): the scene moves with the mouse.
    ROTA_FUNC void pan(const mat4<T>& proj, const vec4<T>& viewport, const vec2<T>& from, const vec2<T>& to) noexcept {
        const vec3<T> t = drag_to_world(view(), proj, viewport, target, from, to);
        if (is_finite(t)) target -= t;
    }
    // Sets theta, phi and distance so that the eye is at `position` (phi and distance then clamped).
    // position == target keeps the angles and sets the distance to 0.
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

// A roll-pitch-yaw ("fly" / first-person) camera: orientation R = Ry(yaw) Rx(pitch) Rz(roll)
// (camera to world, active rotations), so yaw turns about world +y (positive: to the left), pitch
// about the camera's right axis (positive: looking up) and roll about the viewing direction. All
// zero looks down world -z with +y up, as look_at's identity. view() equals
// look_at(position, position + forward(), up()) to rounding, and with roll = 0 and |pitch| < pi/2
// also look_at(position, position + forward(), +y). pitch is clamped to [-pitch_limit,
// pitch_limit] (pi/2 by default: straight up and down are allowed and still give a valid view;
// set infinity for a free flight camera that can loop).
// Degenerate input: none beyond NaN members, which give a NaN view.
template <class T>
struct fly_camera {
    vec3<T> position{};
    T yaw{0}, pitch{0}, roll{0};
    T pitch_limit{half_pi<T>};

    [[nodiscard]] ROTA_FUNC constexpr T clamped_pitch() const noexcept {
        return rota::clamp(pitch, -pitch_limit, pitch_limit);
    }
    // Camera to world: the columns are right, up and back.
    [[nodiscard]] ROTA_FUNC mat3<T> orientation() const noexcept {
        return rotation_y(yaw) * rotation_x(clamped_pitch()) * rotation_z(roll);
    }
    [[nodiscard]] ROTA_FUNC vec3<T> right() const noexcept { return orientation().col[0]; }
    [[nodiscard]] ROTA_FUNC vec3<T> up() const noexcept { return orientation().col[1]; }
    [[nodiscard]] ROTA_FUNC vec3<T> forward() const noexcept { return -orientation().col[2]; }
    [[nodiscard]] ROTA_FUNC mat4<T> view() const noexcept {
        const mat3<T> r = transpose(orientation());
        return to_mat4(r, -(r * position));
    }
    // Adds to the angles (yaw and roll wrapped to (-pi, pi], pitch clamped).
    ROTA_FUNC void turn(T d_yaw, T d_pitch, T d_roll) noexcept {
        yaw = wrap_angle(yaw + d_yaw);
        pitch += d_pitch;
        pitch = clamped_pitch();
        roll = wrap_angle(roll + d_roll);
    }
    // Moves by `local` in camera coordinates: x right, y up, z back (move({0, 0, -s}) flies s forward).
    ROTA_FUNC void move(const vec3<T>& local) noexcept { position += orientation() * local; }
};

}  // namespace rota
