// SPDX-License-Identifier: MIT
// rota/dual_quat.hpp: unit dual quaternions for rigid motions, and their two interpolators:
// sclerp (screw linear interpolation) and dlb (dual-quaternion linear blending).
//
// A dual quaternion is q = r + e d with e^2 = 0 (Clifford 1873; Kavan, Collins, Zara, O'Sullivan,
// "Geometric Skinning with Approximate Dual Quaternion Blending", ACM TOG 27(4), 2008). The rigid
// motion "rotate by the unit quaternion r, then translate by t" (the matrix T(t) R(r), as
// rotation.hpp's to_mat4(r, t)) is
//     real = r,   dual = 1/2 (t, 0) r,
// so that t = 2 d r*. Unit dual quaternions have |r| = 1 and r . d = 0; q and -q are the same
// motion. The product is the composition: a * b applies b first, then a (as for quat and mat4).
// Conventions otherwise as in quat.hpp ({x, y, z, w}, Hamilton product) and GLM's
// glm::dualquat, whose (orientation, translation) constructor builds the same value.
//
// The lecture's rigid-motion interpolation (interpolate.hpp's interpolate_rigid) moves the
// object's origin on a straight line while it turns. sclerp instead follows the screw motion
// (Chasles: every rigid motion is a rotation about an axis plus a slide along it), the rigid-body
// analogue of slerp: constant velocity along that screw, every point on a helix.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/matrix.hpp"

namespace rota {

/// A dual quaternion real + e dual (e^2 = 0); unit ones are rigid motions. The default is the identity.
template <class T>
struct dual_quat {
    /// The scalar type T.
    using value_type = T;
    quat<T> real{};            ///< the rotation (identity by default)
    quat<T> dual{0, 0, 0, 0};  ///< 1/2 (t, 0) real, for the translation t (zero by default)

    /// The identity motion (1 + e 0).
    [[nodiscard]] static ROTA_FUNC constexpr dual_quat identity() noexcept { return {}; }
};

/// \name Dual quaternion aliases
///@{

/// dual_quat of float (f) and double (d).
using dual_quatf = dual_quat<float>;
using dual_quatd = dual_quat<double>;
///@}

// ---- building and reading ------------------------------------------------------------------------

/// The motion T(translation) R(rotation): rotate first, then translate. Precondition: unit
/// `rotation` (ROTA_ASSERT); with assertions off the value is built as given (not a unit dual
/// quaternion).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> to_dual_quat(const quat<T>& rotation,
                                                            const vec3<T>& translation = {}) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(rotation), "rota::to_dual_quat(q, t): q is not unit");
    return {rotation, (pure_quat(translation) * rotation) * T(0.5)};
}

/// The dual quaternion of a rigid transform [R t; 0 1]: to_quat(R) and t. Precondition: R is a
/// rotation (ROTA_ASSERT); with assertions off another R gives to_quat's quaternion of it (the
/// rotation of its normalised Shepperd quaternion). The last row is not read.
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> to_dual_quat(const mat4<T>& m) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(linear_part(m)), "rota::to_dual_quat(M): M is not rigid");
    return to_dual_quat(to_quat(linear_part(m)), translation_part(m));
}

/// The rotation r (unit for a unit dual quaternion).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> rotation_part(const dual_quat<T>& q) noexcept {
    return q.real;
}
/// The translation t = 2 d r* / |r|^2 (exact inverse of to_dual_quat for any non-zero r).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> translation_part(const dual_quat<T>& q) noexcept {
    const T n2 = dot(q.real, q.real);
    return vector_part(q.dual * conjugate(q.real)) * (n2 > T(0) ? T(2) / n2 : T(0));
}

/// The 4x4 matrix T(t) R(r) of a dual quaternion (its rotation normalised, as to_mat3(q) does).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> to_mat4(const dual_quat<T>& q) noexcept {
    return to_mat4(q.real, translation_part(q));
}

// ---- algebra ----------------------------------------------------------------------------------------

/// Composition: (a * b) applies b first, then a: (ra + e da)(rb + e db) = ra rb + e (ra db + da rb).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator*(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}
/// \name Vector-space arithmetic
///@{

/// Component-wise vector-space operations (for blending).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator+(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real + b.real, a.dual + b.dual};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator-(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return {a.real - b.real, a.dual - b.dual};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator-(const dual_quat<T>& a) noexcept {
    return {-a.real, -a.dual};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator*(const dual_quat<T>& a, T s) noexcept {
    return {a.real * s, a.dual * s};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> operator*(T s, const dual_quat<T>& a) noexcept {
    return {s * a.real, s * a.dual};
}
///@}
/// \name Comparison
///@{

/// Exact component-wise equality of real and dual parts, and its negation (q and -q, the same motion,
/// compare unequal; NaN is unequal to everything).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool operator==(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool operator!=(const dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return !(a == b);
}
///@}
/// True when every component of both parts differs by at most `tolerance` (false if any is NaN).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool approx_equal(const dual_quat<T>& a, const dual_quat<T>& b,
                                                    T tolerance) noexcept {
    return approx_equal(a.real, b.real, tolerance) && approx_equal(a.dual, b.dual, tolerance);
}
/// True when no component of either part is NaN or infinite.
template <class T>
[[nodiscard]] ROTA_FUNC bool is_finite(const dual_quat<T>& a) noexcept {
    return is_finite(a.real) && is_finite(a.dual);
}

/// \name Conjugates
///@{

/// The three conjugates of a dual quaternion (Kenwright, "A Beginners Guide to Dual-Quaternions",
/// WSCG 2012):
///   conjugate(q)          = r* + e d*    (quaternion conjugate; the inverse of a unit q);
///   dual_conjugate(q)     = r  - e d     (e -> -e);
///   combined_conjugate(q) = r* - e d*    (both; q (1 + e p) combined_conjugate(q) moves the point p).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> conjugate(const dual_quat<T>& q) noexcept {
    return {conjugate(q.real), conjugate(q.dual)};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> dual_conjugate(const dual_quat<T>& q) noexcept {
    return {q.real, -q.dual};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr dual_quat<T> combined_conjugate(const dual_quat<T>& q) noexcept {
    return {conjugate(q.real), -conjugate(q.dual)};
}
///@}

/// The inverse motion: q^-1 = r^-1 - e r^-1 d r^-1 (any non-zero r; conjugate(q) for unit q).
/// A zero real part has no inverse and gives the zero dual quaternion (as quat's inverse).
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> inverse(const dual_quat<T>& q) noexcept {
    const quat<T> ri = inverse(q.real);
    return {ri, -(ri * q.dual * ri)};
}

/// The unit dual quaternion of the same motion: q / |q| with the dual norm |q| = |r| + e (r . d) / |r|,
///   r' = r / |r|,   d' = d / |r| - r' (r' . d / |r|),
/// which also removes the part of d along r that rounding or blending leaves (r' . d' = 0). Unlike
/// glm::normalize (which only divides by |r|), the result is a rigid motion again. A zero real
/// part gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> normalize(const dual_quat<T>& q) noexcept {
    const T n2 = dot(q.real, q.real);
    if (!(n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>)) {
        // Zero, tiny, huge or non-finite: rescale by the largest component first (or give up).
        const quat<T> r = normalize(q.real);  // zero -> zero, NaN/Inf -> NaN
        if (!is_finite(r) || !is_finite(q.dual)) return {detail::all_nan<quat<T>>(), detail::all_nan<quat<T>>()};
        if (q.real == quat<T>{0, 0, 0, 0}) return {};
        const T scale = dot(r, q.real);  // |r| computed without squaring it
        const quat<T> d = q.dual / scale;
        return {r, d - r * dot(r, d)};
    }
    const T n = std::sqrt(n2);
    const quat<T> r = q.real / n, d = q.dual / n;
    return {r, d - r * dot(r, d)};
}

/// p moved by the unit dual quaternion q: rotate(r, p) + t (the same as q (1 + e p) q-bar*).
/// Precondition: |r| = 1 (checked by ROTA_ASSERT through rotate); normalise first otherwise.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> transform_point(const dual_quat<T>& q, const vec3<T>& p) noexcept {
    return rotate(q.real, p) + T(2) * vector_part(q.dual * conjugate(q.real));
}
/// v turned by q's rotation (directions ignore the translation).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> transform_vector(const dual_quat<T>& q, const vec3<T>& v) noexcept {
    return rotate(q.real, v);
}

namespace detail {

/// (cos x - sinc x) / x^2, -> -1/3 at 0. The direct form cancels for small x, but its absolute
/// error (about 2 epsilon / x^2) only ever multiplies x^2 in the callers; the series avoids 0/0.
template <class T>
[[nodiscard]] ROTA_FUNC T cos_minus_sinc_over_square(T x) noexcept {
    const T x2 = x * x;
    if (x2 < std::sqrt(epsilon<T>)) return T(-1) / T(3) + x2 / T(30) - x2 * x2 / T(840);
    return (std::cos(x) - sinc(x)) / x2;
}

/// log of a unit dual quaternion with real.w >= 0 as the dual vector a + e b, such that
/// exp(a + e b) = q: a = log(r) (half the rotation vector) and b from d. With phi = |a|:
///   exp(a + e b) = (sinc(phi) a, cos phi) + e (sinc(phi) b + c(phi) (a . b) a, -sinc(phi) (a . b)),
///   c(phi) = (cos phi - sinc phi) / phi^2   (the derivative of exp at a in the direction b),
/// which inverts without dividing by anything small: phi <= pi/2, so sinc(phi) >= 2/pi.
template <class T>
struct dual_vector {
    vec3<T> a, b;
};
template <class T>
[[nodiscard]] ROTA_FUNC dual_vector<T> log_unit(const dual_quat<T>& q) noexcept {
    const vec3<T> rv = vector_part(q.real);
    const T phi = std::atan2(length(rv), q.real.w);
    const T s = sinc(phi);
    const vec3<T> a = rv / s;
    const T ab = -q.dual.w / s;
    const vec3<T> b = (vector_part(q.dual) - (cos_minus_sinc_over_square(phi) * ab) * a) / s;
    return {a, b};
}
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> exp_dual(const dual_vector<T>& v) noexcept {
    const T phi = length(v.a);
    const T s = sinc(phi), ab = dot(v.a, v.b);
    return {quat<T>::from_parts(s * v.a, std::cos(phi)),
            quat<T>::from_parts(s * v.b + (cos_minus_sinc_over_square(phi) * ab) * v.a, -s * ab)};
}

}  // namespace detail

// ---- interpolation -----------------------------------------------------------------------------------

/// Screw linear interpolation (Kavan et al. 2008, section 3): a (a^-1 b')^t, b' = +-b on a's side,
/// the motion along the screw that takes a to b at constant linear and angular velocity.
///   - exactly a at t = 0 and b' (b or -b, the same motion) at t = 1;
///   - pure translations (equal rotations) interpolate the translation linearly; equal inputs give
///     that input; the identity stays the identity; no division by a small angle anywhere;
///   - t outside [0, 1] continues along the same screw;
///   - inputs should be unit (a^-1 b is renormalised, so rounding drift does not accumulate);
///     NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> sclerp(const dual_quat<T>& a, const dual_quat<T>& b, T t) noexcept {
    const dual_quat<T> b_short = dot(a.real, b.real) < T(0) ? -b : b;
    if (detail::exactly_equal(t, T(1))) return b_short;
    const dual_quat<T> relative = normalize(conjugate(a) * b_short);
    detail::dual_vector<T> v = detail::log_unit(relative.real.w < T(0) ? -relative : relative);
    v.a *= t;
    v.b *= t;
    return a * detail::exp_dual(v);
}

/// Dual-quaternion linear blending (Kavan et al. 2008): normalize(sum w_i q_i), each q_i first
/// sign-aligned with the input of largest |weight| (the hemisphere check that makes q and -q blend
/// the same way). Not a constant-speed interpolation, but smooth, always a rigid motion, and the
/// standard for skinning. n = 0 or all weights zero gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> dlb(const dual_quat<T>* q, const T* weights, std::size_t n) noexcept {
    if (n == 0) return {};
    std::size_t pivot = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (detail::abs(weights[i]) > detail::abs(weights[pivot])) pivot = i;
    dual_quat<T> sum{{0, 0, 0, 0}, {0, 0, 0, 0}};
    for (std::size_t i = 0; i < n; ++i) {
        const T w = dot(q[i].real, q[pivot].real) < T(0) ? -weights[i] : weights[i];
        sum = sum + w * q[i];
    }
    return normalize(sum);
}

/// Two-key blending: normalize((1 - t) a + t b') with b' = +-b on a's side. glm::lerp on
/// dualquat computes the same sum but does not normalise it (its result is not a rigid motion).
/// normalize(a) at t = 0 and normalize(b') at t = 1; t outside [0, 1] extrapolates.
template <class T>
[[nodiscard]] ROTA_FUNC dual_quat<T> dlb(const dual_quat<T>& a, const dual_quat<T>& b, T t) noexcept {
    const T tb = dot(a.real, b.real) < T(0) ? -t : t;
    return normalize((T(1) - t) * a + tb * b);
}

}  // namespace rota
