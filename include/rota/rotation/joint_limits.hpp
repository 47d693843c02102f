// SPDX-License-Identifier: MIT
// rota/rotation/joint_limits.hpp: joint limits on top of the swing-twist decomposition
// (rotation/axis_angle.hpp): the twist angle about an axis, the swing angle of the axis, a clamp of
// the twist to a range, and a clamp of the swing to a circular or elliptical cone, the limits of
// ball-and-socket and twist joints (PhysX's and Jolt's swing-twist joints; JoltPhysics#805).
//
// Conventions. q = swing * twist (swing_twist(q, axis)): first the twist about the joint's twist axis
// a (any non-zero length; it is normalised), then the swing, a rotation about an axis perpendicular
// to a, which tilts a to rotate(q, a). Angles in radians; the twist angle is signed, right-handed
// about a, in (-pi, pi]; the swing (tilt) angle is in [0, pi]. The elliptical cone is described by
// where a may tilt: e1 = the part of `reference` perpendicular to a (normalised) and e2 = a x e1; a
// swing that tilts a by theta toward the unit direction d (perpendicular to a) has the tilt
// coordinates (theta d . e1, theta d . e2), the swing's rotation vector turned by a quarter turn
// about a; the cone admits the tilt coordinates inside the ellipse (x1 / limit1)^2 + (x2 / limit2)^2
// <= 1 (for limit1 = limit2 the circular cone of that half-angle). Engines differ in the coordinates
// their elliptical limit is drawn in (the shapes agree along e1, e2 and for circular cones); rota
// draws it in these exponential coordinates, where angles along every direction are true angles.
//
// What a clamp does (results are unit quaternions, chosen to be continuous in q):
//   clamp_twist   keeps the swing and replaces the twist angle by the nearer end of the range,
//                 nearer around the circle (a range wider than 2 pi leaves q as it is);
//   clamp_swing   keeps the twist and replaces a swing outside the cone by the nearest one on the
//                 cone's boundary: for a circular cone the same tilt direction at the cone's angle;
//                 for an elliptical cone the nearest point of the ellipse in tilt coordinates
//                 (D. Eberly, "Distance from a Point to an Ellipse, an Ellipsoid, or a
//                 Hyperellipsoid", Geometric Tools, 2013: the bisection of the root of his F(t)).
// Inputs that are inside their limits come back unchanged (q normalised, bit for bit), and the two
// clamps commute. Degenerate input: q need not be unit (normalised; the zero quaternion is the
// identity); a zero axis has no twist: twist_angle is 0, swing_angle is angle(q), and the clamps
// return q (normalised); where swing_twist has no unique twist (a swing of exactly pi), the twist is
// the identity, as there. Limits: NaN, a negative cone limit or a twist range with min > max has no
// answer and gives all-NaN (NaN for the angles); infinite twist limits admit every angle; cone limits
// above pi are taken as pi. NaN in q or the axis gives NaN.
#pragma once

#include <cmath>
#include <limits>

#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "axis_angle.hpp"
#include "so3.hpp"

namespace rota {

namespace detail {

/// q / |q|, with the zero quaternion read as the identity.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> unit_rotation(const quat<T>& q) noexcept {
    return q == quat<T>{0, 0, 0, 0} ? quat<T>{} : normalize(q);
}

/// The signed angle in (-pi, pi] of a rotation about a whose projection on a is (p, w) (p = s . a):
/// 2 atan2(p, w) on the representative with w >= 0 (w = 0: p >= 0).
template <class T>
[[nodiscard]] ROTA_FUNC T signed_twist_angle(T p, T w) noexcept {
    if (w < T(0) || (detail::exactly_equal(w, T(0)) && p < T(0))) {
        p = -p;
        w = -w;
    }
    return T(2) * std::atan2(p, w);
}

/// The point of the ellipse (x / e0)^2 + (y / e1)^2 <= 1 (e0 >= e1 >= 0) nearest to (y0, y1), y0 and
/// y1 >= 0: the point itself when inside, else the nearest boundary point, by Eberly's bisection on
/// s in F(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1 (r0 = (e0 / e1)^2, z = y / e), which stops
/// when the midpoint repeats an end (at most a few hundred halvings, capped). A flat ellipse
/// (e1 <= epsilon e0) is the segment [-e0, e0] x {0}.
template <class T>
[[nodiscard]] ROTA_FUNC vec2<T> nearest_in_ellipse_quadrant(T e0, T e1, T y0, T y1) noexcept {
    if (e1 <= epsilon<T> * e0) return {y0 < e0 ? y0 : e0, T(0)};
    const T z0 = y0 / e0, z1 = y1 / e1;
    T g = z0 * z0 + z1 * z1 - T(1);
    if (!(g > T(0))) return {y0, y1};  // inside (or NaN)
    if (detail::exactly_equal(y1, T(0))) return {e0, T(0)};
    if (detail::exactly_equal(y0, T(0))) return {T(0), e1};
    const T r0 = (e0 / e1) * (e0 / e1), n0 = r0 * z0;
    T s0 = z1 - T(1), s1 = std::hypot(n0, z1) - T(1), s = s0;
    constexpr int cap = 2 * (std::numeric_limits<T>::max_exponent + std::numeric_limits<T>::digits);
    for (int i = 0; i < cap; ++i) {
        s = (s0 + s1) / T(2);
        if (detail::exactly_equal(s, s0) || detail::exactly_equal(s, s1)) break;
        const T ratio0 = n0 / (s + r0), ratio1 = z1 / (s + T(1));
        g = ratio0 * ratio0 + ratio1 * ratio1 - T(1);
        if (g > T(0))
            s0 = s;
        else if (g < T(0))
            s1 = s;
        else
            break;
    }
    return {r0 * y0 / (s + r0), y1 / (s + T(1))};
}

/// The same for any (y0, y1) and any semi-axes l0, l1 >= 0: by symmetry in the first quadrant, with
/// the longer semi-axis first.
template <class T>
[[nodiscard]] ROTA_FUNC vec2<T> nearest_in_ellipse(T l0, T l1, T y0, T y1) noexcept {
    const T a0 = detail::abs(y0), a1 = detail::abs(y1);
    vec2<T> p;
    if (l0 >= l1) {
        p = nearest_in_ellipse_quadrant(l0, l1, a0, a1);
    } else {
        const vec2<T> swapped = nearest_in_ellipse_quadrant(l1, l0, a1, a0);
        p = {swapped.y, swapped.x};
    }
    return {y0 < T(0) ? -p.x : p.x, y1 < T(0) ? -p.y : p.y};
}

}  // namespace detail

/// The signed twist angle of q about `axis`, in (-pi, pi]: the angle of swing_twist(q, axis).twist,
/// 2 atan2(s . a, w) on its representative with w >= 0 (q = (s, w) normalised, a = dir(axis)).
/// Accurate to ~epsilon / cos(swing / 2): the twist is ill-conditioned as the swing nears a half-turn,
/// where it stops being defined. A zero axis, or a swing of pi (swing_twist's degenerate case), gives
/// 0; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T twist_angle(const quat<T>& q, const vec3<T>& axis) noexcept {
    const vec3<T> a = normalize(axis);
    const quat<T> u = detail::unit_rotation(q);
    if (a == vec3<T>{}) return is_finite(u) ? T(0) : detail::nan<T>;
    const T p = dot(vector_part(u), a);
    if (std::sqrt(p * p + u.w * u.w) <= T(8) * epsilon<T>) return T(0);  // as swing_twist
    return detail::signed_twist_angle(p, u.w);
}

/// The swing angle of q about `axis`, in [0, pi]: the angle between the axis and rotate(q, axis),
/// which is angle(swing_twist(q, axis).swing), computed as 2 atan2(|s - (s . a) a|, |(s . a, w)|)
/// (accurate at every angle, to a few ulps). A zero axis gives angle(q); NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T swing_angle(const quat<T>& q, const vec3<T>& axis) noexcept {
    const vec3<T> a = normalize(axis);
    const quat<T> u = detail::unit_rotation(q);
    if (a == vec3<T>{}) return angle(u);
    const vec3<T> s = vector_part(u);
    const T p = dot(s, a);
    return T(2) * std::atan2(length(s - p * a), std::sqrt(p * p + u.w * u.w));
}

/// q with its twist about `axis` clamped to [min_angle, max_angle] (radians; the twist angle as
/// twist_angle gives it, the range taken modulo 2 pi, so [pi/2, 3pi/2] is the range through pi): q
/// itself (normalised) when the twist is in the range, otherwise swing * (the rotation about the axis
/// by the end of the range nearer around the circle; ties go to min_angle). A range of 2 pi or more,
/// or with an infinite end, admits every twist. min_angle > max_angle or a NaN limit gives all-NaN;
/// see the header comment for the other degenerate input.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> clamp_twist(const quat<T>& q, const vec3<T>& axis, T min_angle, T max_angle) noexcept {
    if (detail::is_nan(min_angle) || detail::is_nan(max_angle) || min_angle > max_angle)
        return detail::all_nan<quat<T>>();
    const quat<T> u = detail::unit_rotation(q);
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{} || !(max_angle - min_angle < two_pi<T>)) return is_finite(a) ? u : detail::all_nan<quat<T>>();
    const swing_twist_result<T> st = swing_twist(u, a);
    const T angle = detail::signed_twist_angle(dot(vector_part(st.twist), a), st.twist.w);
    T past_min = std::remainder(angle - min_angle, two_pi<T>);  // the twist's offset from min, in [0, 2 pi)
    if (past_min < T(0)) past_min += two_pi<T>;
    const T width = max_angle - min_angle;
    if (!(past_min > width)) return is_finite(st.twist) ? u : detail::all_nan<quat<T>>();
    const T target = past_min - width < two_pi<T> - past_min ? max_angle : min_angle;
    return normalize(st.swing * from_axis_angle(a, target));
}

/// q with its swing about `axis` clamped to the circular cone of half-angle max_angle about the axis:
/// q itself (normalised) when the swing angle is at most max_angle, otherwise swing' * twist, with
/// q's twist and swing' the rotation by max_angle about the swing's own axis (the same tilt
/// direction). max_angle >= pi admits every swing; a negative or NaN max_angle gives all-NaN; see the
/// header comment for the other degenerate input.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> clamp_swing(const quat<T>& q, const vec3<T>& axis, T max_angle) noexcept {
    if (!(max_angle >= T(0))) return detail::all_nan<quat<T>>();
    const quat<T> u = detail::unit_rotation(q);
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return u;
    const swing_twist_result<T> st = swing_twist(u, a);
    if (!(angle(st.swing) > max_angle)) return is_finite(st.swing) ? u : detail::all_nan<quat<T>>();
    const vec3<T> n = normalize(vector_part(st.swing));
    return normalize(from_axis_angle(n, max_angle) * st.twist);
}

/// q with its swing about `axis` clamped to the elliptical cone that lets the axis tilt by at most
/// max_toward_reference toward e1 (the part of `reference` perpendicular to the axis) and by at most
/// max_toward_other toward e2 = axis x e1 (see the header comment for the tilt coordinates): q itself
/// (normalised) inside the cone, otherwise the swing whose tilt coordinates are the nearest point of
/// the ellipse (Eberly's bisection), followed by q's twist. Equal limits give clamp_swing(q, axis,
/// limit); a zero limit flattens the ellipse to a segment (the axis may then tilt only toward the
/// other direction). A reference parallel to the axis (or zero) has no perpendicular part: e1 is then
/// any_perpendicular(axis). Limits above pi are taken as pi; negative or NaN limits give all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> clamp_swing(const quat<T>& q, const vec3<T>& axis, const vec3<T>& reference,
                                            T max_toward_reference, T max_toward_other) noexcept {
    if (!(max_toward_reference >= T(0)) || !(max_toward_other >= T(0))) return detail::all_nan<quat<T>>();
    const T l1 = max_toward_reference < pi<T> ? max_toward_reference : pi<T>;
    const T l2 = max_toward_other < pi<T> ? max_toward_other : pi<T>;
    const quat<T> u = detail::unit_rotation(q);
    const vec3<T> a = normalize(axis);
    if (a == vec3<T>{}) return u;
    if (!is_finite(reference)) return detail::all_nan<quat<T>>();
    vec3<T> e1 = normalize(reference - dot(reference, a) * a);
    if (e1 == vec3<T>{}) e1 = any_perpendicular(a);
    const vec3<T> e2 = cross(a, e1);
    const swing_twist_result<T> st = swing_twist(u, a);
    // The swing's rotation vector r = theta (a x d) for the tilt direction d: x1 = r . e2, x2 = -r . e1.
    const vec3<T> r = to_rotvec(st.swing);
    const T x1 = dot(r, e2), x2 = -dot(r, e1);
    const vec2<T> y = detail::nearest_in_ellipse(l1, l2, x1, x2);
    if (detail::exactly_equal(y.x, x1) && detail::exactly_equal(y.y, x2))
        return is_finite(st.swing) ? u : detail::all_nan<quat<T>>();
    return normalize(from_rotvec(y.x * e2 - y.y * e1) * st.twist);
}

}  // namespace rota
