// SPDX-License-Identifier: MIT
// rota/rotation/axis_angle.hpp: axis-angle rotations, Rodrigues' formula, rotation vectors (the exp/log map
// of SO(3)), the rotation between two directions (with or without a secondary direction),
// look_rotation, and the swing-twist decomposition.
//
// A rotation by `angle` (radians, counter-clockwise looking down the axis toward the origin, i.e.
// right-handed about the axis) about a unit axis n is the quaternion (n sin(angle/2), cos(angle/2))
// (lecture, "Rotation to Quaternion") and the matrix R = I + sin(angle) K + (1 - cos(angle)) K^2
// with K = hat(n) (lecture, "Rotation: Focus Axis Angle - Summary"). A rotation vector
// r = angle n packs both in three numbers; from_rotvec / to_rotvec convert it. Rotations are
// active, vectors are columns, quaternions are {x, y, z, w} with the Hamilton product (quat.hpp).
// Lecture sections: "Rotation: Focus Axis Angle" (Rodrigues), "Rotation between u1 and u2" (the
// twist around u2 that "can be arbitrarily chosen" is what the four-argument rotation_between and
// look_rotation fix). docs/rotations.md has the conversions, their precision and every degenerate
// case in one table.
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "matrix.hpp"

namespace rota {

/// A rotation as a unit axis and an angle about it (right-handed); the identity by default.
template <class T>
struct axis_angle {
    vec3<T> axis{0, 0, 1};  ///< unit
    T angle{0};             ///< radians
};

namespace detail {
/// 1 - cos(angle) as 2 sin^2(angle/2): full relative precision at small angles, where 1 - cos loses
/// every digit (1 - cos(1e-4) keeps 8 of double's 16).
template <class T>
[[nodiscard]] ROTA_FUNC T versine(T angle) noexcept {
    const T s = std::sin(angle / T(2));
    return T(2) * (s * s);
}

}  // namespace detail

// ---- axis-angle --------------------------------------------------------------------------------------

/// The unit quaternion of the rotation by `angle` about `unit_axis`.
/// Precondition: |unit_axis| = 1 (checked by ROTA_ASSERT; NaN and Inf trip it too, and give NaN
/// with assertions off). The zero axis gives the identity.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> from_axis_angle(const vec3<T>& unit_axis, T angle) noexcept {
    if (!is_finite(unit_axis)) return detail::all_nan<quat<T>>();
    if (unit_axis == vec3<T>{}) return {};
    ROTA_ASSERT(detail::unit_or_not_finite(unit_axis), "rota::from_axis_angle: the axis is not a unit vector");
    const T half = angle / T(2);
    return quat<T>::from_parts(unit_axis * std::sin(half), std::cos(half));
}

/// The quaternion of an axis_angle value (to_quat(to_axis_angle(q)) is q or -q).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> to_quat(const axis_angle<T>& a) noexcept {
    return from_axis_angle(a.axis, a.angle);
}

/// The rotation matrix by `angle` about `unit_axis`, by the lecture's closed form
/// R = I + sin(angle) K + (1 - cos(angle)) K^2, K = hat(n), K^2 = n n^T - I. Computed with
/// 1 - cos = 2 sin^2(angle/2) and the diagonal of K^2 as -(n_j^2 + n_k^2): every element is within
/// 10 epsilon of the exact matrix at every angle (measured: 3.3), tiny ones included. The same
/// matrix as glm::axisAngleMatrix, Eigen's AngleAxis::toRotationMatrix and
/// to_mat3(from_axis_angle(n, angle)), to rounding.
/// Precondition: |unit_axis| = 1 (ROTA_ASSERT; with assertions off a non-unit axis gives the formula's
/// value, which is not a rotation). The zero axis gives the identity; NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> to_mat3(const vec3<T>& unit_axis, T angle) noexcept {
    if (!is_finite(unit_axis)) return detail::all_nan<mat3<T>>();
    if (unit_axis == vec3<T>{}) return {};
    ROTA_ASSERT(detail::unit_or_not_finite(unit_axis), "rota::to_mat3(axis, angle): the axis is not a unit vector");
    const vec3<T> n = unit_axis;
    const T s = std::sin(angle), v = detail::versine(angle);
    const vec3<T> sn = n * s;
    const T xy = v * (n.x * n.y), xz = v * (n.x * n.z), yz = v * (n.y * n.z);
    return mat3<T>::from_rows({T(1) - v * (n.y * n.y + n.z * n.z), xy - sn.z, xz + sn.y},
                              {xy + sn.z, T(1) - v * (n.x * n.x + n.z * n.z), yz - sn.x},
                              {xz - sn.y, yz + sn.x, T(1) - v * (n.x * n.x + n.y * n.y)});
}

/// The rotation matrix of an axis_angle value: to_mat3(a.axis, a.angle), with its precondition and results.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> to_mat3(const axis_angle<T>& a) noexcept {
    return to_mat3(a.axis, a.angle);
}

/// v rotated by `angle` about `unit_axis`, by Rodrigues' formula (lecture, "Rotation: Focus Axis
/// Angle - Rodrigues"): v' = cos(angle) v + sin(angle) (n x v) + (1 - cos(angle)) (n . v) n, with
/// 1 - cos as 2 sin^2(angle/2). Each component is within 10 epsilon |v| (measured: 3.1).
/// Note the argument order: (axis, angle, v), like from_axis_angle; glm::rotate(v, angle, axis)
/// (gtx/rotate_vector.hpp) takes the vector first.
/// Precondition: |unit_axis| = 1 (ROTA_ASSERT). The zero axis leaves v as it is; NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> rotate(const vec3<T>& unit_axis, T angle, const vec3<T>& v) noexcept {
    if (!is_finite(unit_axis)) return detail::all_nan<vec3<T>>();
    if (unit_axis == vec3<T>{}) return v;
    ROTA_ASSERT(detail::unit_or_not_finite(unit_axis), "rota::rotate(axis, angle, v): the axis is not a unit vector");
    return std::cos(angle) * v + std::sin(angle) * cross(unit_axis, v) +
           (detail::versine(angle) * dot(unit_axis, v)) * unit_axis;
}

/// The axis and angle of q, with the angle in [0, pi] (angle(q)) and the matching unit axis
/// (axis(q)); accurate for tiny angles and near half-turns. q need not be unit. The identity (and
/// the zero quaternion) gives axis (0, 0, 1), angle 0; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC axis_angle<T> to_axis_angle(const quat<T>& q) noexcept {
    return {axis(q), angle(q)};
}

/// The axis and angle, angle in [0, pi], of a rotation matrix: to_axis_angle(to_quat(R)). Shepperd's
/// method (rotation.hpp) takes the axis from the antisymmetric part R - R^T at small and moderate
/// angles and from the symmetric part R + R^T near pi, where the antisymmetric part vanishes, and
/// the angle comes from 2 atan2(|s|, w): the angle is accurate to a few epsilon relative at tiny
/// angles (1e-8) and a few epsilon absolute near and at pi, in float and double. (glm::axisAngle is
/// acos-based with 0.01 thresholds: it returns 0 below ~5e-3 rad, and GLM 0.9.9.8 returns pi/4 for
/// every angle outside its near-0 and near-pi branches; see tests/test_axis_angle.cpp.) Within a few epsilon of pi the
/// sign of the axis is not determined by the matrix (n and -n give the same half-turn) and either may come out. R
/// should be a rotation; a drifted one gives the axis-angle of a nearby rotation. For a matrix with scale or shear, use
/// its polar rotation (polar.hpp). Identity: axis (0, 0, 1), angle 0. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC axis_angle<T> to_axis_angle(const mat3<T>& r) noexcept {
    return to_axis_angle(to_quat(r));
}

// ---- the rotation between directions --------------------------------------------------------------------

/// The minimal rotation taking the direction of u to the direction of v (any non-zero lengths).
///
/// With a = u/|u|, b = v/|v| and the half-angle theta/2 between them, the quaternion is
/// (n sin(theta/2), cos(theta/2)) with cos(theta/2) = |a + b| / 2, sin(theta/2) = |a - b| / 2 and
/// n = normalize(a x (a + b)). Both half-angle terms come from vector sums and differences, which
/// keep their relative accuracy, so the result maps a onto b to a few ulps even 1e-9 rad from
/// antiparallel, where the usual normalize(a x b, 1 + a . b) loses everything to cancellation.
/// Degenerate input: exactly opposite directions give the half-turn about any_perpendicular(a);
/// a zero u or v gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotation_between(const vec3<T>& u, const vec3<T>& v) noexcept {
    const vec3<T> a = normalize(u), b = normalize(v);
    if (a == vec3<T>{} || b == vec3<T>{}) return {};
    const vec3<T> sum = a + b;
    vec3<T> n = normalize(cross(a, sum));
    if (n == vec3<T>{}) n = any_perpendicular(a);  // a, b exactly (anti)parallel
    return normalize(quat<T>::from_parts(n * (length(a - b) / T(2)), length(sum) / T(2)));
}

/// The rotation taking dir(u1) to dir(v1) exactly (to rounding) and, among those, turning u2 as
/// close to v2 as possible: the lecture's "twist around u2 can be arbitrarily chosen", fixed by a
/// secondary pair. It is rotation_between(u1, v1) followed by the twist about b = dir(v1) that
/// brings the part of the turned u2 perpendicular to b onto the part of v2 perpendicular to b. The
/// twist half-angle comes from |p + q| / 2 and |p - q| / 2 of those unit perpendicular parts, as
/// in rotation_between, so it is accurate at every twist angle. When u2 and v2 make the same angle
/// with u1 and v1 (e.g. both pairs perpendicular), u2 lands exactly on dir(v2): this is the rotation
/// of the frame (u1, u2) onto the frame (v1, v2), what look-at and "align two vectors" need.
/// Degenerate input, each with a defined result:
///   - u2 or v2 zero, or parallel to its primary within 16 epsilon (sin of the angle between the
///     directions): no twist is defined; the result is rotation_between(u1, v1);
///   - u1 or v1 zero: the primary pair has no direction and is ignored; the result is
///     rotation_between(u2, v2) (so all four zero give the identity);
///   - a NaN or infinite component gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotation_between(const vec3<T>& u1, const vec3<T>& v1, const vec3<T>& u2,
                                                 const vec3<T>& v2) noexcept {
    if (!(is_finite(u1) && is_finite(v1) && is_finite(u2) && is_finite(v2))) return detail::all_nan<quat<T>>();
    const vec3<T> b = normalize(v1);
    if (normalize(u1) == vec3<T>{} || b == vec3<T>{}) return rotation_between(u2, v2);
    const quat<T> primary = rotation_between(u1, v1);
    // The secondary directions as seen around b: b x d is d's perpendicular part turned by 90
    // degrees about b, the same turn for both, so the angle from p to q is the twist needed.
    const vec3<T> p = cross(b, rotate(primary, normalize(u2)));
    const vec3<T> q = cross(b, normalize(v2));
    const T lp = length(p), lq = length(q), tiny = T(16) * epsilon<T>;
    if (lp <= tiny || lq <= tiny) return primary;
    const vec3<T> pn = p / lp, qn = q / lq;
    const T sin_half = length(pn - qn) / T(2), cos_half = length(pn + qn) / T(2);
    const T side = dot(b, cross(pn, qn)) < T(0) ? T(-1) : T(1);  // which way round b
    const quat<T> twist = quat<T>::from_parts(b * (side * sin_half), cos_half);
    return normalize(twist * primary);
}

/// The orientation of a camera (or any object whose local forward is -z and local up +y, rota's
/// right-handed convention) that looks along `forward` with its up as close to `up` as possible:
/// the rotation taking -z to dir(forward) exactly and +y toward up, i.e.
/// rotation_between({0, 0, -1}, forward, {0, 1, 0}, up). Its matrix has columns
/// (right, true up, -forward) with right = normalize(forward x up): the camera-to-world rotation,
/// the transpose of the rotation part of look_at(eye, eye + forward, up) (a view matrix), and the
/// same rotation as glm::quatLookAt(forward, up) (RH; GLM needs a unit forward) and three.js's
/// Object3D.lookAt for cameras.
/// For models whose front faces +z (glTF assets; three.js's lookAt for non-camera objects; Unity's
/// Quaternion.LookRotation, in its left-handed frame) use
/// rotation_between(vec3{0, 0, 1}, forward, vec3{0, 1, 0}, up): it differs by a half-turn about y.
/// Degenerate input (glm::quatLookAt returns a non-unit quaternion or NaN for these):
///   - up zero or parallel to forward (looking straight up or down with up = +y): the twist is free;
///     the result is rotation_between({0, 0, -1}, forward), the limit of tilting the default view up
///     or down (looking up along +y, the camera's up becomes +z; looking down, -z);
///   - forward zero: no direction to look at; the result is rotation_between({0, 1, 0}, up), the
///     identity for the default up;
///   - any lengths are fine; NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> look_rotation(const vec3<T>& forward, const vec3<T>& up = {0, 1, 0}) noexcept {
    return rotation_between(vec3<T>{0, 0, -1}, forward, vec3<T>{0, 1, 0}, up);
}

// ---- swing-twist decomposition ------------------------------------------------------------------

/// A rotation split as swing * twist: the twist about a given axis, then the swing about an axis
/// perpendicular to it.
template <class T>
struct swing_twist_result {
    quat<T> swing{};  ///< a rotation about an axis perpendicular to the twist axis (w >= 0)
    quat<T> twist{};  ///< a unit rotation about the twist axis
};

/// Splits q into q = swing * twist: first the twist about `axis`, then the swing about an axis
/// perpendicular to it (the decomposition behind joint limits and twist-free bones; the same
/// q = swing * twist order and projection as PhysX's separate-swing-twist helper).
/// With q = (s, w) and a = dir(axis): twist = normalize((s . a) a, w), the projection of q onto the
/// quaternions of rotations about a, and swing = q * conjugate(twist). The swing is the minimal
/// rotation taking a to rotate(q, a), i.e. rotation_between(a, rotate(q, a)); its w is >= 0. q
/// need not be unit: the twist is always unit and the swing carries |q|, so swing * twist = q to
/// rounding for every q. The twist's signed angle about a is 2 atan2(dot(vector_part(twist), a),
/// twist.w) (to wrap to (-pi, pi], negate the twist when its w < 0).
/// Degenerate input:
///   - q turns the axis by 180 degrees (rotate(q, a) = -a, which for unit q is exactly
///     (s . a, w) = 0; tested within 8 epsilon |q|): every twist fits, a swing of 180 degrees about
///     any perpendicular axis can follow it; the result is twist = identity, swing = q (a half-turn
///     about an axis perpendicular to a, as a swing should be);
///   - a zero axis: no twist axis; twist = identity, swing = q. The zero q gives swing = 0,
///     twist = identity;
///   - NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC swing_twist_result<T> swing_twist(const quat<T>& q, const vec3<T>& axis) noexcept {
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return {q, quat<T>{}};
    const quat<T> u = normalize(q);  // for the degeneracy test only, at unit scale
    const quat<T> projection = quat<T>::from_parts(a * dot(vector_part(u), a), u.w);
    if (length(projection) <= T(8) * epsilon<T>) return {q, quat<T>{}};
    const quat<T> twist = normalize(projection);
    return {q * conjugate(twist), twist};
}

}  // namespace rota
