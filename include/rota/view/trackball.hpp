// SPDX-License-Identifier: MIT
// rota/view/trackball.hpp: turning things with the mouse, as pure functions (lecture, "Interacting
// with camera"): the lecture's trackball (ArcBallProjection), Shoemake's arcball, constraint axes,
// ball coordinates of a mouse position, and camera-space rotations carried to the world. The
// stateful controllers built on them are in rota/interact/.
//
// Frames. Ball coordinates p = (x, y) are camera-space x (right) and y (up), scaled so that the ball
// has radius 1 (pixel_to_ball does it for a viewport, y flipped); points on the ball get z >= 0,
// toward the viewer (view space +z, the camera looks down -z). Every rotation here is therefore a
// camera-space rotation:
//   - to turn an object drawn with view V and model rotation R_m: R_m <- R_w R_m with
//     R_w = R_V^T R(q) R_V (view_rotation_to_world(q, V));
//   - to turn the camera about a pivot instead (the scene appears to turn by q):
//     V <- rotate_view_about(V, pivot, q).
// Quaternions follow rota/core/quat.hpp (Hamilton, q1 * q2 applies q2 first).
//
// Two rotation rules, both path independent when taken from the press point:
//   arcball_rotation (the lecture's algorithm): rotation_between(trackball_point(p1),
//     trackball_point(p2)), the minimal rotation by the arc angle between the two ball points;
//   shoemake_rotation (Shoemake, "ARCBALL", Graphics Interface 1992; Graphics Gems IV): the
//     quaternion [v1 x v2, v1 . v2] of the rim-clamped arcball points, which rotates by TWICE the arc
//     angle (a drag across the whole ball is a full turn).
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/axis_angle.hpp"
#include "../rotation/matrix.hpp"

namespace rota {

// ---- ball points and rotations ----------------------------------------------------------------------

namespace detail {
/// |p| / r and r / |p| for r > 0 finite, without forming |p| (which overflows for |p| > max even when
/// both ratios are representable): with m = max |p_i| and k = |p / m| in [1, sqrt 2],
/// |p| / r = k (m / r) and r / |p| = (r / m) / k. p = 0 gives (0, +inf).
template <class T>
struct ball_ratios {
    T to_radius, from_radius;
    T largest, k;  // m and k, for the rim point (p / m) (r / k)
};
template <class T>
[[nodiscard]] ROTA_FUNC ball_ratios<T> ball_ratios_of(const vec2<T>& p, T radius) noexcept {
    const T ax = abs(p.x), ay = abs(p.y);
    const T m = ax > ay ? ax : ay;
    if (detail::exactly_equal(m, T(0))) return {T(0), detail::infinity<T>, T(0), T(1)};
    const T k = std::sqrt(square(ax / m) + square(ay / m));
    return {k * (m / radius), (radius / m) / k, m, k};
}
}  // namespace detail

/// The lecture's ArcBallProjection, with a radius r (default 1; SGI's trackball.c uses 0.8):
///   d = |p|;  d < r / sqrt 2:  (p, sqrt(r^2 - d^2))   (the sphere)
///             otherwise:       (p, r^2 / (2 d))        (the hyperbola; 1/(2d) for r = 1)
/// The two pieces meet at d = r / sqrt 2 with the same value and slope (C^1), so the rotation has no
/// jump at the rim and the whole screen is usable (G. Bell's virtual trackball, 1993). The result is
/// not unit: arcball_rotation only uses its direction. p = 0 gives (0, 0, r); points far outside
/// give z -> 0+. Computed from s = |p| / r as r sqrt((1 - s)(1 + s)) and r (r / |p|) / 2, the ratios
/// without forming |p| or a square: every finite p and positive finite radius give a finite point,
/// z within 8 u of the exact value (relative; it underflows to 0 only where the exact z does). A radius <= 0, infinite
/// or NaN, or a NaN or infinite p, gives all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> trackball_point(const vec2<T>& p, detail::non_deduced_t<T> radius = T(1)) noexcept {
    if (!(radius > T(0) && detail::is_finite(radius) && is_finite(p))) return detail::all_nan<vec3<T>>();
    const detail::ball_ratios<T> k = detail::ball_ratios_of(p, T(radius));
    if (k.to_radius < inv_sqrt2<T>) return {p.x, p.y, radius * std::sqrt((T(1) - k.to_radius) * (T(1) + k.to_radius))};
    return {p.x, p.y, radius * (k.from_radius / T(2))};
}

/// Shoemake's arcball projection (MouseOnSphere): the sphere of radius r (default 1) for |p| <= r,
/// and outside it the nearest point of the rim, (r p / |p|, 0): dragging outside the ball rolls about
/// the view axis. The result lies on the sphere of radius r (within 6 u r, with no square under- or
/// overflowing, as trackball_point). A radius <= 0, infinite or NaN, or a NaN or infinite p, gives
/// all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> arcball_point(const vec2<T>& p, detail::non_deduced_t<T> radius = T(1)) noexcept {
    if (!(radius > T(0) && detail::is_finite(radius) && is_finite(p))) return detail::all_nan<vec3<T>>();
    const detail::ball_ratios<T> k = detail::ball_ratios_of(p, T(radius));
    if (k.to_radius > T(1)) {
        // r p / |p| as (p / m) (r / k): no factor underflows unless the exact component does.
        const T s = radius / k.k;
        return {(p.x / k.largest) * s, (p.y / k.largest) * s, T(0)};
    }
    return {p.x, p.y, radius * std::sqrt((T(1) - k.to_radius) * (T(1) + k.to_radius))};
}

/// The rotation of a drag from ball point p1 to p2 (lecture, "Algorithm": q_i = ArcBallProjection(p_i),
/// R = rotation between q1 and q2; docs/lecture.md): rotation_between(trackball_point(p1), trackball_point(p2)),
/// the minimal rotation taking the direction of the first onto the second, by the arc angle between
/// them (the angle of the rotation is the angle seen at the ball's centre). p1 == p2 gives the
/// identity exactly; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> arcball_rotation(const vec2<T>& p1, const vec2<T>& p2,
                                                 detail::non_deduced_t<T> radius = T(1)) noexcept {
    return rotation_between(trackball_point(p1, radius), trackball_point(p2, radius));
}

/// Shoemake's arcball rotation (Qt_FromBallPoints): with v1, v2 the unit arcball points of p1 and p2,
/// q = [v1 x v2, v1 . v2], the rotation about v1 x v2 by TWICE the angle between v1 and v2. As
/// quaternions of unit pure quaternions q = v2 v1*, so successive drags telescope exactly:
/// q(v2 -> v3) q(v1 -> v2) = v3 v2* v2 v1* = q(v1 -> v3), Shoemake's reason for the double angle (a
/// drag across the full diameter is then 360 degrees).
/// p1 == p2 gives the identity; two opposite rim points give q = (0, 0, 0, -1), a full turn, i.e. the
/// identity rotation; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> shoemake_rotation(const vec2<T>& p1, const vec2<T>& p2,
                                                  detail::non_deduced_t<T> radius = T(1)) noexcept {
    const vec3<T> v1 = arcball_point(p1, radius) / radius, v2 = arcball_point(p2, radius) / radius;
    return normalize(quat<T>::from_parts(cross(v1, v2), dot(v1, v2)));
}

/// Shoemake's ConstrainToAxis: the unit point nearest to v on the great circle perpendicular to
/// `axis`, taken on the near half of the ball (z >= 0), so that rotations between two constrained
/// points turn about the axis only. The part of v perpendicular to the axis is projected twice
/// ("twice is enough", Parlett; Giraud et al., Numer. Math. 101, 2005), so the result is
/// perpendicular to the axis to a few ulps. v parallel to the axis (no nearest point: that part is
/// within 16 epsilon |v| of zero, rounding noise) gives a fixed perpendicular: (1, 0, 0) for
/// axis = +-z, else normalize(-axis.y, axis.x, 0). A zero axis constrains nothing: normalize(v).
/// NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> constrain_to_axis(const vec3<T>& v, const vec3<T>& axis) noexcept {
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return normalize(v);
    if (!is_finite(v)) return detail::all_nan<vec3<T>>();
    // On v / max|v_i| (the same direction): no product below is subnormal.
    const T largest = detail::max_abs_component(v, detail::indices<vec3<T>>{});
    const vec3<T> u = largest > T(0) ? v / largest : v;
    vec3<T> r = u - a * dot(a, u);
    r = r - a * dot(a, r);
    if (!(detail::length_robust(r) > T(16) * epsilon<T> * detail::length_robust(u))) {
        const vec3<T> p = normalize(vec3<T>{-a.y, a.x, T(0)});
        return p == vec3<T>{} ? vec3<T>{T(1), T(0), T(0)} : p;
    }
    const vec3<T> p = normalize(r);
    return p.z < T(0) ? -p : p;
}

/// Ball coordinates of a mouse position (y down, as pixel_to_ndc): the ball of radius 1 is the
/// largest circle centred in the viewport, so both axes use ONE scale, half the shorter side, and the
/// ball stays round on non-square viewports (per-axis scaling, as in Shoemake's square demo window,
/// would make it an ellipse); y is flipped to point up. For a ball centred elsewhere (on the object
/// under the mouse) pass the square (cx - r, cy - r, 2r, 2r). A viewport with a zero (or negative, or
/// NaN) side gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> pixel_to_ball(const vec4<T>& viewport, const vec2<T>& pixel) noexcept {
    const T half = (viewport.z < viewport.w ? viewport.z : viewport.w) / T(2);
    if (!(half > T(0))) return detail::all_nan<vec2<T>>();
    return {(pixel.x - (viewport.x + viewport.z / T(2))) / half, ((viewport.y + viewport.w / T(2)) - pixel.y) / half};
}

/// The world-space rotation that equals the camera-space rotation q under the rigid view V:
/// R_V^T R(q) R_V (the rotation q conjugated by the view's rotation R_V). Apply it to an object's world orientation
/// (before it: R_m <- R_w R_m) to make the object turn on screen by q.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> view_rotation_to_world(const quat<T>& q, const mat4<T>& view) noexcept {
    const quat<T> v = to_quat(linear_part(view));
    return normalize(conjugate(v) * q * v);
}

/// The view after turning the camera about the world point `pivot` so that the scene appears to turn
/// by the camera-space rotation q about the pivot: V' = Tr(c) R(q) Tr(-c) V with c = V pivot (the
/// pivot in view space). The pivot stays at the same place on screen and at the same distance from
/// the eye. For a drag, start each update from the view at the press (path independent).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> rotate_view_about(const mat4<T>& view, const vec3<T>& pivot,
                                                  const quat<T>& q) noexcept {
    const mat3<T> r = to_mat3(q);
    const vec3<T> c = transform_point(view, pivot);
    return to_mat4(r * linear_part(view), r * (translation_part(view) - c) + c);
}

}  // namespace rota
