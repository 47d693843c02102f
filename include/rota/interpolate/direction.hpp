// SPDX-License-Identifier: MIT
// rota/interpolate/direction.hpp: interpolating and stepping unit directions on the sphere (slerp of
// vec3, rotate_towards of vec3), and the same bounded step for orientations (rotate_towards of
// quaternions: Unity's Quaternion.RotateTowards, in radians).
//
// Conventions: directions are unit vec3 (checked by ROTA_ASSERT within 2 sqrt(epsilon) of unit
// length squared, like the quaternion interpolators of rotation.hpp); angles in radians; t = 0 gives
// the first argument, t = 1 the second, t outside [0, 1] extrapolates along the same great circle at
// the same angular speed. The arc is the short one (the great circle through both, the way that is
// less than pi long). Exactly antiparallel directions have no unique short arc: every function here
// then turns about the axis p = any_perpendicular(from) (core/vec.hpp), through p x from: the path of
// rotation_between(from, -from) (rotation/axis_angle.hpp). NaN in any argument gives NaN components.
//   slerp(u, v, t)                     SLERP (Shoemake 1985; docs/lecture.md) on the unit sphere S^2
//                                      instead of S^3: constant angular speed, exact ends.
//   rotate_towards(from, to, step)     from turned toward `to` by at most `step` radians along the
//                                      short arc, exactly `to` when it is closer (Unity's
//                                      Vector3.RotateTowards without its magnitude part).
//   rotate_towards(q_from, q_to, step) the same on orientations: at most `step` radians of rotation.
#pragma once

#include <cmath>
#include <limits>

#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "rotation.hpp"

namespace rota {

namespace detail {
/// The angle in [0, pi] between unit vectors u and v, 2 atan2(|u - v|, |u + v|) (Kahan, "How Futile
/// are Mindless Assessments of Roundoff in Floating-Point Computation?", 2006: accurate at every
/// angle, where acos(u . v) loses half the digits near 0 and pi), and the unit e perpendicular to u
/// in the plane of the arc from u toward v: e = n x u with n the direction of u x v, computed as
/// u x (v - u) when |v - u| < |v + u| and as u x (u + v) otherwise (both equal u x v; the difference
/// and the sum are exact where they are small, so neither form cancels, where u x v itself loses
/// every digit for nearly parallel or antiparallel inputs); n = any_perpendicular(u) when u and v
/// are exactly (anti)parallel.
template <class T>
struct arc {
    T angle;
    vec3<T> e;
};
template <class T>
[[nodiscard]] ROTA_FUNC arc<T> arc_between(const vec3<T>& u, const vec3<T>& v) noexcept {
    const vec3<T> sum = u + v, difference = v - u;
    const T ls = length(sum), ld = length(difference);
    const T angle = T(2) * std::atan2(ld, ls);
    vec3<T> n = normalize(cross(u, ld < ls ? difference : sum));
    if (n == vec3<T>{}) n = any_perpendicular(u);
    return {angle, cross(n, u)};
}
/// The point at `angle` along the great circle from u in the direction e: cos(angle) u + sin(angle) e.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> along(const vec3<T>& u, const vec3<T>& e, T angle) noexcept {
    return std::cos(angle) * u + std::sin(angle) * e;
}
}  // namespace detail

/// Spherical linear interpolation of unit directions: the point at the fraction t of the short great
/// arc from u to v, moving at constant angular speed (Shoemake, "Animating Rotation with Quaternion
/// Curves", SIGGRAPH 1985, on S^2; the SLERP of docs/lecture.md): cos(t theta) u + sin(t theta) e, theta the
/// angle between u and v and e the unit tangent at u toward v (detail::arc_between), equal to
/// sin((1 - t) theta) / sin(theta) u + sin(t theta) / sin(theta) v without the division.
///   - exactly u at t = 0 and exactly v at t = 1; the angle from u is t theta to a few ulps;
///   - u = v gives u for every t; u = -v (antiparallel) turns about any_perpendicular(u), and a
///     nearly antiparallel pair turns in the plane u and v define, however close to pi (the plane
///     is then ill-conditioned: it moves by ~|dv| / sin(theta) when v moves by dv);
///   - t outside [0, 1] extrapolates along the same great circle (t = 2 turns u by 2 theta);
///   - error: within (12 + |t| (6 + theta)) u per component of Shoemake's formula evaluated exactly
///     on the given inputs (u = epsilon / 2; theta within 6u, e within 6u, the rest rounding;
///     tests/interpolate/test_direction.cpp measures it against long double);
///   - NaN or infinite components or t give NaN. Precondition: unit u and v (ROTA_ASSERT); with
///     assertions off other lengths give the formula's value (|result| ~ |u|, not unit).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> slerp(const vec3<T>& u, const vec3<T>& v, T t) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(u) && detail::unit_or_not_finite(v),
                "rota::slerp(u, v, t): u or v is not a unit vector");
    if (!is_finite(u) || !is_finite(v) || !detail::is_finite(t)) return detail::all_nan<vec3<T>>();
    if (detail::exactly_equal(t, T(1))) return v;
    const detail::arc<T> a = detail::arc_between(u, v);
    return detail::along(u, a.e, t * a.angle);
}

/// The direction `from` turned toward `to` along the short great arc by `max_angle` radians, or
/// exactly `to` when the angle between them is at most max_angle (Unity's Vector3.RotateTowards for
/// unit vectors; three.js#14444 and godot#82926 ask for it):
///   - max_angle >= angle(from, to): `to`, exactly (also for from = to);
///   - 0 <= max_angle < angle: cos(max_angle) from + sin(max_angle) e (e as in slerp), whose angle to
///     `to` is angle - max_angle;
///   - max_angle < 0 turns away from `to`, and stops at -to, exactly, once the angle reaches pi (as
///     Unity does); from = to turns away about any_perpendicular(from);
///   - max_angle = +infinity is "no limit" (`to`), -infinity "all the way back" (-to); NaN in any
///     argument gives NaN; antiparallel inputs turn about any_perpendicular(from).
/// Precondition: unit from and to (ROTA_ASSERT); with assertions off other lengths give the formula's
/// value. Error: within (12 + 2 |max_angle|) u per component (slerp's, with the exact step).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> rotate_towards(const vec3<T>& from, const vec3<T>& to, T max_angle) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(from) && detail::unit_or_not_finite(to),
                "rota::rotate_towards(from, to, max_angle): from or to is not a unit vector");
    if (!is_finite(from) || !is_finite(to) || detail::is_nan(max_angle)) return detail::all_nan<vec3<T>>();
    const detail::arc<T> a = detail::arc_between(from, to);
    if (max_angle >= a.angle) return to;
    if (max_angle <= a.angle - pi<T>) return -to;
    return detail::along(from, a.e, max_angle);
}

/// The orientation `from` turned toward `to` by at most `max_angle` radians of rotation along the
/// shortest path, or exactly `to` when angle_between(from, to) <= max_angle (Unity's
/// Quaternion.RotateTowards, which takes degrees): slerp(from, to, max_angle / theta) with theta =
/// angle_between(from, to) (interpolate/rotation.hpp), so the step keeps slerp's constant angular
/// speed, its error (float ~3e-7 rad, double ~5e-16) and its shortest-path choice (to and -to give the
/// same result up to sign).
///   - max_angle >= theta: `to`, exactly (also for from = +-to);
///   - max_angle < 0 turns away from `to` along the same great circle, and stops at the rotation a
///     half-turn from `to` (slerp at t = (theta - pi) / theta), as Unity does; from = +-to has no
///     direction to turn away in and gives `to`;
///   - max_angle = +infinity is "no limit" (`to`), -infinity "all the way back"; NaN in any argument
///     gives NaN.
/// Precondition: unit from and to (slerp's ROTA_ASSERT).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotate_towards(const quat<T>& from, const quat<T>& to, T max_angle) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(from) && detail::unit_or_not_finite(to),
                "rota::rotate_towards(from, to, max_angle): from or to is not a unit quaternion");
    if (!is_finite(from) || !is_finite(to) || detail::is_nan(max_angle)) return detail::all_nan<quat<T>>();
    const T theta = angle_between(from, to);
    if (max_angle >= theta || detail::exactly_equal(theta, T(0))) return to;
    const T step = max_angle > theta - pi<T> ? max_angle : theta - pi<T>;
    return detail::slerp_unchecked(from, to, step / theta);
}

}  // namespace rota
