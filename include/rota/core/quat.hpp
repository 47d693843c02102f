// SPDX-License-Identifier: MIT
// rota/core/quat.hpp: quaternions q = x i + y j + z k + w (w real), the lecture's q = (x, y, z, w).
//
// "Quaternion order" is three separate choices, and libraries disagree on each:
//   storage      x, y, z, w (w last), like GLM's and Eigen's storage;
//   aggregate    quatf q{x, y, z, w}. GLM's and Eigen's constructors take (w, x, y, z) instead:
//                glm::quat(1, 0, 0, 0) is the identity, rota's quatf{1, 0, 0, 0} is a half-turn
//                about x. quat<T>::from_wxyz(w, x, y, z) exists for the other habit;
//   product      Hamilton (i j = k), and q1 * q2 applies q2 first, then q1: R(q1 q2) = R(q1) R(q2),
//                as in the lecture, GLM and Eigen (the JPL convention used in some aerospace code
//                has i j = -k and reverses the order).
// Quaternions start as the identity (0, 0, 0, 1). q and -q are the same rotation; canonical(q)
// picks the one with w >= 0. They share +, -, scalar *, /, dot, lerp, approx_equal with vectors.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "../detail/simd_core.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

/// A quaternion q = (s, w) with vector part s = (x, y, z) and scalar part w, of float, double or
/// long double; the identity (0, 0, 0, 1) by default. Stored x, y, z, w (GLM's and Eigen's order).
template <class T>
struct quat {
    static_assert(std::is_floating_point_v<T>, "rota::quat<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The number of components, 4.
    static constexpr std::size_t dimension = 4;

    /// \name Components
    ///@{

    /// The vector part x, y, z (0 by default) and the scalar part w (1 by default).
    T x{0}, y{0}, z{0}, w{1};
    ///@}

    /// The identity quaternion (0, 0, 0, 1), the same as quat{}.
    [[nodiscard]] static ROTA_FUNC constexpr quat identity() noexcept { return {}; }
    /// For code written against GLM's or Eigen's (w, x, y, z) constructors.
    [[nodiscard]] static ROTA_FUNC constexpr quat from_wxyz(T w_, T x_, T y_, T z_) noexcept {
        return {x_, y_, z_, w_};
    }
    /// The lecture's vector form q = (s, w).
    [[nodiscard]] static ROTA_FUNC constexpr quat from_parts(const vec3<T>& s, T w_) noexcept {
        return {s.x, s.y, s.z, w_};
    }
};

/// \name Quaternion aliases
///@{

/// quat of float (f) and double (d).
using quatf = quat<float>;
using quatd = quat<double>;
///@}

namespace detail {
template <class T>
struct is_linear<quat<T>> : std::true_type {};
template <class T>
struct pairwise_norm<quat<T>> : std::true_type {};
}  // namespace detail

/// The vector (imaginary) part s = (x, y, z) of q = (s, w).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> vector_part(const quat<T>& q) noexcept {
    return {q.x, q.y, q.z};
}

/// The pure quaternion (v, 0) that stands for the vector v in q v q* (the lecture's q_v).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> pure_quat(const vec3<T>& v) noexcept {
    return {v.x, v.y, v.z, T(0)};
}

/// Hamilton product (lecture, "Quaternion product"):
///   q1 q2 = (s1 w2 + s2 w1 + s1 x s2,  w1 w2 - s1 . s2).
/// Always inline; quatf in one 16-byte register with shuffles where the build has vector extensions
/// (detail/simd_core.hpp: the same products summed in the same order, the same bits; issue 19).
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr quat<T> operator*(const quat<T>& a, const quat<T>& b) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            quat<T> r;
            detail::simd4::quat_product(&a, &b, &r);
            return r;
        }
    }
#endif
    return {a.x * b.w + a.w * b.x + a.y * b.z - a.z * b.y, a.y * b.w + a.w * b.y + a.z * b.x - a.x * b.z,
            a.z * b.w + a.w * b.z + a.x * b.y - a.y * b.x, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
/// a *= b is a = a * b (b applied first).
template <class T>
ROTA_FUNC constexpr quat<T>& operator*=(quat<T>& a, const quat<T>& b) noexcept {
    return a = a * b;
}

/// q* = (-s, w). For a unit quaternion it is the inverse rotation.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> conjugate(const quat<T>& q) noexcept {
    return {-q.x, -q.y, -q.z, q.w};
}

// |q| = sqrt(q q*) is length(q), |q|^2 is length_squared(q), and q / |q| is normalize(q) (vec.hpp:
// the zero quaternion gives the zero quaternion, tiny and huge ones are rescaled, NaN gives NaN).

namespace detail {
/// Zero, |q|^2 out of range, or non-finite: q^-1 = conj(u) / |q| with u = q / |q| found robustly
/// (out of line: the common case inlines).
template <class T>
[[nodiscard]] ROTA_NOINLINE quat<T> inverse_rare(const quat<T>& q) noexcept {
    const quat<T> unit = normalize(q);
    if (unit == detail::zero<quat<T>>()) return unit;
    return conjugate(unit) / dot(unit, q);
}
#if ROTA_SIMD_PACKED4_FLOAT
/// inverse_rare(q) of a quatf in one register (normalize_rare4's reason).
[[nodiscard]] ROTA_NOINLINE simd4::f4 inverse_rare4(const quat<float>& q) noexcept {
    const quat<float> r = inverse_rare(q);
    return simd4::load(&r);
}
#endif
}  // namespace detail

/// q^-1 = q* / |q|^2, so q q^-1 = 1 for any non-zero q (unit or not). The zero quaternion has no
/// inverse and gives the zero quaternion (its pseudo-inverse), never NaN; NaN or infinite input
/// gives NaN. Tiny or huge q (|q|^2 below the smallest normal or above the largest finite value) goes
/// through u = q / |q| found robustly, q^-1 = conj(u) / |q|, without forming |q|^2.
template <class T>
[[nodiscard]] ROTA_KERNEL quat<T> inverse(const quat<T>& q) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        detail::simd4::f4 r;
        if (!detail::simd4::quat_inverse(detail::simd4::load(&q), r)) r = detail::inverse_rare4(q);
        quat<T> out;
        detail::simd4::store(&out, r);
        return out;
    }
#endif
    const T n2 = detail::pairwise_dot(q, q);  // the register form's order
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>) return detail::divide(conjugate(q), n2);
    return detail::inverse_rare(q);
}

/// The representative of q's rotation with w >= 0 (and, when w = 0, with the first non-zero of
/// x, y, z positive), so that equal rotations get equal components. NaN stays NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> canonical(const quat<T>& q) noexcept {
    if (q.w > T(0)) return q;
    if (q.w < T(0)) return -q;
    if (detail::is_nan(q.w)) return q;
    // w is +0 or -0: the sign of the vector part decides; w comes out as +0.
    const bool flip =
        !detail::exactly_equal(q.x, T(0)) ? q.x < T(0) : (!detail::exactly_equal(q.y, T(0)) ? q.y < T(0) : q.z < T(0));
    return flip ? quat<T>{-q.x, -q.y, -q.z, T(0)} : quat<T>{q.x, q.y, q.z, T(0)};
}

/// v rotated by the unit quaternion q: q (v, 0) q* in the fast form v + 2w (s x v) + 2 s x (s x v)
/// (lecture, "Relation between quaternion and rotation": ((w^2 - s^2) v + 2 (s . v) s + 2w (s x v))).
/// Precondition: |q| = 1 (checked by ROTA_ASSERT); for any other q use rotate(normalize(q), v).
template <class T>
[[nodiscard]] ROTA_KERNEL vec3<T> rotate(const quat<T>& q, const vec3<T>& v) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q), "rota::rotate(q, v): q is not a unit quaternion");
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        vec3<T> r;
        detail::simd4::quat_rotate(&q, v, &r);  // the same products and sums in one register (issue 19)
        return r;
    }
#endif
    const vec3<T> s{q.x, q.y, q.z};
    const vec3<T> t = T(2) * cross(s, v);
    return v + q.w * t + cross(s, t);
}

/// The rotation angle of q in [0, pi]: 2 atan2(|s|, |w|), accurate for tiny and near-half-turn
/// angles alike (acos(w) is not). q need not be unit; the zero quaternion gives 0.
template <class T>
[[nodiscard]] ROTA_FUNC T angle(const quat<T>& q) noexcept {
    return T(2) * std::atan2(length(vector_part(q)), detail::abs(q.w));
}

/// The rotation axis of q, a unit vector, oriented so that the angle is angle(q) in [0, pi]
/// (the axis of canonical(q)). Without rotation (s = 0) there is no axis: the result is (0, 0, 1),
/// as in GLM.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> axis(const quat<T>& q) noexcept {
    const vec3<T> s = vector_part(q.w < T(0) ? -q : q);
    const vec3<T> n = normalize(s);
    return n == vec3<T>{} ? vec3<T>{0, 0, 1} : n;
}

/// The angle in [0, pi] of the rotation taking q1 to q2 (the geodesic distance on SO(3)), taking
/// the double cover into account. For unit quaternions 4D-apart by phi, |q1 - q2| = 2 sin(phi/2)
/// and |q1 + q2| = 2 cos(phi/2), and the rotation angle is 2 min(phi, pi - phi):
/// 4 atan2(min(|q1 - q2|, |q1 + q2|), max(...)), accurate at every distance (2 acos|q1 . q2| is not).
template <class T>
[[nodiscard]] ROTA_FUNC T angle_between(const quat<T>& q1, const quat<T>& q2) noexcept {
    const T minus = length(q1 - q2), plus = length(q1 + q2);
    return T(4) * std::atan2(minus < plus ? minus : plus, minus < plus ? plus : minus);
}

// ---- exponential, logarithm and power -------------------------------------------------------------
//
// For q = (v, w) with theta = |v| (any quaternion, unit or not):
//   exp(q)    = e^w (v sin(theta) / theta, cos(theta)),                   exp((0, w)) = (0, e^w);
//   log(q)    = (v / theta * atan2(theta, w), ln |q|),                     the principal logarithm;
//   pow(q, t) = exp(t log(q)).
// For a unit q = (n sin(phi), cos(phi)), log(q) = (n phi, 0) and exp of the pure quaternion (n phi, 0)
// is q again: exp and log map between rotations and their half rotation vectors (from_rotvec(r)
// = exp(pure_quat(r / 2)), axis_angle.hpp), which is what squad and quaternion splines build on.
//
// Accuracy: near and at a zero vector part the series sin(theta)/theta = 1 - theta^2/6 and
// atan(r)/r = 1 - r^2/3 (r = theta / w) take over where the closed forms would divide 0 by 0, so
// small angles keep their full relative precision. Each function states a worst-case bound in
// u = epsilon / 2, derived from the rounding of its steps; tests/test_quat.cpp checks it against
// long double on 10^4 inputs per type, and the measured worst case is 17-45% of it. Inputs too
// small or too large to square are rescaled, never flushed to zero or overflowed.

namespace detail {

/// ln |q| for finite q, rescaled when |q|^2 is not a normal number; ln 0 = -inf. For |q| near 1 the
/// error is absolute: <= 2.5 u (the rounding of |q|^2) plus the rounding of the logarithm.
template <class T>
[[nodiscard]] ROTA_FUNC T log_norm(const quat<T>& q) noexcept {
    const T n2 = dot(q, q);
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>) return T(0.5) * std::log(n2);
    const T largest = max_abs_component(q, indices<quat<T>>{});
    if (detail::exactly_equal(largest, T(0))) return -detail::infinity<T>;
    const quat<T> scaled = q / largest;
    return std::log(largest) + T(0.5) * std::log(dot(scaled, scaled));
}

/// The vector part of log(u) for a unit quaternion u = (v, w): v / |v| * atan2(|v|, w), the axis
/// times the half angle in [0, pi]. When r = |v| / w is small (w > 0, r^2 < epsilon),
/// atan2(|v|, w) / |v| = (1 - r^2/3 + r^4/5 - ...) / w, whose first dropped term is far below an
/// ulp; that branch also keeps a v whose square underflows. The negative real u = -1 has every
/// pure unit vector times pi as a logarithm: the result is (pi, 0, 0), the choice GLM makes too.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> log_unit_vector(const quat<T>& u) noexcept {
    const vec3<T> v = vector_part(u);
    const T v2 = dot(v, v);
    if (u.w > T(0) && v2 < epsilon<T> * (u.w * u.w)) return v * ((T(1) - v2 / (T(3) * (u.w * u.w))) / u.w);
    const vec3<T> n = normalize(v);
    if (n == vec3<T>{}) return {pi<T>, T(0), T(0)};
    return n * std::atan2(std::sqrt(v2), u.w);
}

/// x * s, except that a zero x stays zero when s is infinite (exp((0, +inf)) is (0, 0, 0, +inf)).
template <class T>
[[nodiscard]] ROTA_FUNC T scale_keeping_zero(T x, T s) noexcept {
    return detail::exactly_equal(x, T(0)) ? x : x * s;
}

}  // namespace detail

/// The quaternion exponential e^w (v sin|v| / |v|, cos|v|) of q = (v, w), for any q.
///   - A zero vector part gives the real e^w: exp((0, 0, 0, 0)) is the identity, exp((0, 0, 0, 1)) is
///     (0, 0, 0, e). (glm::exp returns the zero quaternion there, and drops e^w for every q.)
///   - Small |v| uses sin(t)/t = 1 - t^2/6 (scalar.hpp's sinc): no 0/0, no precision loss.
///   - Accuracy: within (6 + 3|v|) u e^w of the exact value in every component (the |v| term is the
///     rounding of the angle |v| itself, inherent to the problem: a few ulps for rotation use).
///   - A finite v whose length overflows (components beyond max / sqrt 3) is taken through its half
///     length h = |v / 2|: sin|v| = 2 sin h cos h, cos|v| = 1 - 2 sin^2 h (the double-angle
///     formulas), never NaN.
///   - w = -inf gives the zero quaternion, w = +inf infinite components (zeros stay zero), a finite w
///     beyond ln(max T) overflows in the same way; a NaN component or an infinite vector part
///     gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> exp(const quat<T>& q) noexcept {
    if (detail::is_nan(q.w)) return detail::all_nan<quat<T>>();
    const vec3<T> v = vector_part(q);
    const T theta = detail::length_robust(v);
    vec3<T> s;
    T c;
    if (detail::is_finite(theta) || !is_finite(v)) {
        s = v * sinc(theta);
        c = std::cos(theta);
    } else {
        const T h = detail::length_robust(v * T(0.5));
        const T sh = std::sin(h), ch = std::cos(h);
        s = normalize(v) * (T(2) * sh * ch);
        c = T(1) - T(2) * (sh * sh);
    }
    const T e = std::exp(q.w);
    return {detail::scale_keeping_zero(s.x, e), detail::scale_keeping_zero(s.y, e), detail::scale_keeping_zero(s.z, e),
            detail::scale_keeping_zero(c, e)};
}

/// The principal logarithm (v / |v| atan2(|v|, w), ln |q|) of q = (v, w) != 0, for any q (the
/// inverse of exp for |v| < pi). For a unit q it is the pure quaternion (n phi, 0): the rotation's
/// axis n times half its angle, phi in [0, pi] (it is not canonicalised: log(-q) != log(q)).
///   - Small |v| relative to w uses atan(r)/r = 1 - r^2/3: no 0/0, no precision loss; a positive
///     real gives (0, 0, 0, ln w).
///   - A negative real w < 0 (the rotation by 2 pi) has every (n pi, ln|w|) as a logarithm: the
///     result is (pi, 0, 0, ln|w|), with the x axis, as in GLM.
///   - The zero quaternion gives (0, 0, 0, -inf) (ln 0 = -inf, so exp(log(0)) = 0); NaN or infinite
///     components give NaN. (glm::log returns all-infinite components for zero.)
///   - Accuracy: each vector component within 16 u phi (phi = atan2(|v|, w), the vector part's
///     length: a relative bound, so tiny angles stay exact), the real part within (3 + 2 |ln|q||) u.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> log(const quat<T>& q) noexcept {
    if (!is_finite(q)) return detail::all_nan<quat<T>>();
    if (q == quat<T>{0, 0, 0, 0}) return {T(0), T(0), T(0), -detail::infinity<T>};
    return quat<T>::from_parts(detail::log_unit_vector(normalize(q)), detail::log_norm(q));
}

/// The power q^t = exp(t log(q)) for any q and real t. For a unit q = (n sin(phi), cos(phi)) it is
/// (n sin(t phi), cos(t phi)): the rotation by t times q's angle about q's axis, with phi in
/// [0, pi] taken from q as given, so it does not take the short way for w < 0; use
/// pow(canonical(q), t) for "the fraction t of the rotation q" (or slerp from the identity).
///   - pow(q, 0) is the identity for every finite q (also q = 0); pow(0, t) is 0 for t > 0 and
///     (0, 0, 0, +inf) for t < 0; a negative real -a gives a^t (sin(t pi), 0, 0, cos(t pi)), so
///     pow(-1, 0.5) = i (GLM gives NaN); NaN or infinite q or t gives NaN.
///   - Small angles keep their precision (glm::pow drops angles below sqrt(epsilon) entirely).
///   - Accuracy: within (6 + |t| (33 phi + 4 + 3 |ln|q||)) u |q|^t of the exact value in every
///     component (phi = atan2(|v|, w)): log's error scaled by t, the product's rounding, then exp's.
///   - |t| so large that t phi overflows (beyond max / pi) leaves the angle undetermined (its ulp
///     exceeds 2 pi): the result is |q|^t on the identity, (0, 0, 0, |q|^t), never NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> pow(const quat<T>& q, T t) noexcept {
    if (!is_finite(q) || !detail::is_finite(t)) return detail::all_nan<quat<T>>();
    if (detail::exactly_equal(t, T(0))) return {};
    const quat<T> lt = log(q) * t;
    if (is_finite(vector_part(lt))) return exp(lt);
    return exp(quat<T>{T(0), T(0), T(0), lt.w});
}

}  // namespace rota
