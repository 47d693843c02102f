// SPDX-License-Identifier: MIT
// rota/rotation/so3.hpp: the calculus of the rotation group SO(3): the hat and vee maps between
// vectors and skew-symmetric matrices, the exponential and logarithm maps between rotation vectors
// and rotations (from_rotvec / to_rotvec), and the left and right Jacobians of the exponential map
// with their inverses, the pieces that splines, filters and optimisers on rotations are built from.
//
// Notation (J. Sola, J. Deray, D. Atchuthan, "A micro Lie theory for state estimation in
// robotics", arXiv:1812.01537, 2018, section 4 and appendix B; the same as Sophus and GTSAM): for a
// rotation vector theta with angle phi = |theta|,
//   hat(theta) = [theta]x, the matrix with hat(theta) v = theta x v (the lecture's K for a unit axis);
//   exp(theta) = I + sin(phi)/phi [theta]x + (1 - cos phi)/phi^2 [theta]x^2 (Rodrigues);
//   J_r(theta) = I - (1 - cos phi)/phi^2 [theta]x + (phi - sin phi)/phi^3 [theta]x^2, the right
//     Jacobian: exp(theta + d) = exp(theta) exp(J_r(theta) d) to first order in d;
//   J_l(theta) = J_r(-theta) = J_r(theta)^T, the left Jacobian: exp(theta + d) = exp(J_l d) exp(theta).
// Rotation vectors are active, right-handed (rotate by |theta| about theta / |theta|); quaternions
// are rota's {x, y, z, w} with the Hamilton product.
#pragma once

#include <cmath>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "matrix.hpp"

namespace rota {

// ---- hat and vee ----------------------------------------------------------------------------------

/// The skew-symmetric matrix [v]x of v: hat(v) u = v x u (the cross-product matrix; the lecture's K
/// in Rodrigues' formula for a unit axis).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> hat(const vec3<T>& v) noexcept {
    return mat3<T>::from_rows({T(0), -v.z, v.y}, {v.z, T(0), -v.x}, {-v.y, v.x, T(0)});
}

/// The vector of the skew-symmetric part of m: vee(hat(v)) = v, and for any m
/// vee(m) = ((m21 - m12) / 2, (m02 - m20) / 2, (m10 - m01) / 2), the v whose hat is (m - m^T) / 2.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> vee(const mat3<T>& m) noexcept {
    return {T(0.5) * (m(2, 1) - m(1, 2)), T(0.5) * (m(0, 2) - m(2, 0)), T(0.5) * (m(1, 0) - m(0, 1))};
}

// ---- rotation vectors: the exponential and logarithm maps --------------------------------------------

/// The unit quaternion of the rotation vector r (the rotation by |r| about r / |r|): the exponential
/// map, from_rotvec(r) = exp(pure_quat(r / 2)) = (r sin(|r|/2) / |r|, cos(|r|/2)). Small |r| uses the
/// series sin(t)/t = 1 - t^2/6 (sinc, scalar.hpp): no 0/0 and no precision loss, so from_rotvec of
/// 1e-30 * x is (5e-31, 0, 0, 1) to the last bit. Every component is within a few ulps. Any
/// length works: |r| > pi gives a quaternion with w < 0 (the same rotation as the short rotation
/// vector; to_rotvec returns that one). A finite r whose length overflows (components beyond
/// max / sqrt 3) takes its half angle as |r / 2|, which does not. Zero gives the identity; NaN or
/// Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> from_rotvec(const vec3<T>& r) noexcept {
    const T length = detail::length_robust(r);
    if (detail::is_finite(length) || !is_finite(r)) {
        const T half = length / T(2);
        return quat<T>::from_parts(r * (sinc(half) / T(2)), std::cos(half));
    }
    const T half = detail::length_robust(r * T(0.5));
    return quat<T>::from_parts(normalize(r) * std::sin(half), std::cos(half));
}

/// The rotation vector of q: the logarithm map, axis(q) * angle(q) with the angle in [0, pi], i.e.
/// the short representative (q and -q give the same vector; the double cover is resolved by
/// canonical(q)). Equals 2 vector_part(log(canonical(q))) for unit q. q need not be unit (it is
/// normalised; zero gives the zero vector). Small angles use atan(r)/r = 1 - r^2/3, so the vector
/// keeps full relative precision down to the smallest q; near pi the length is within a few
/// epsilon of the true angle. At exactly pi (w = 0) both r and -r are the rotation: the one whose
/// first non-zero component is positive is returned (canonical's tie-break). NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> to_rotvec(const quat<T>& q) noexcept {
    if (!is_finite(q)) return detail::all_nan<vec3<T>>();
    const quat<T> u = normalize(canonical(q));
    if (u == detail::zero<quat<T>>()) return {};  // the zero quaternion: no rotation
    return detail::log_unit_vector(u) * T(2);
}

/// The rotation vector of a rotation matrix: to_rotvec(to_quat(R)), with the same precision as
/// to_axis_angle(R). R should be a rotation (see to_axis_angle(R)). The matrix exponential of a
/// rotation vector is to_mat3(from_rotvec(r)).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> to_rotvec(const mat3<T>& r) noexcept {
    return to_rotvec(to_quat(r));
}
// ---- the Jacobians of the exponential map --------------------------------------------------------

namespace detail {

/// The coefficients of SO(3)'s right Jacobian and its derivatives at angle phi = |theta|:
///   J_r(theta)      = I - alpha [theta]x + beta [theta]x^2,      alpha = (1 - cos phi) / phi^2,
///                                                               beta  = (phi - sin phi) / phi^3,
///   J_r(theta)^-1   = I + 1/2 [theta]x + gamma [theta]x^2,       gamma = (1 - (phi/2) cot(phi/2)) / phi^2,
///   k1 = -alpha'(phi) / phi,   k2 = beta'(phi) / phi            (for the derivative of J_r).
/// Series below phi = 0.1 (5 terms: truncation below 1e-20); the closed forms above cancel for
/// small phi, but their absolute error (~epsilon / phi^2) only ever multiplies phi^2 or more.
template <class T>
struct so3_jacobian_coefficients {
    T alpha, beta, gamma, k1, k2;
};
template <class T>
[[nodiscard]] ROTA_FUNC so3_jacobian_coefficients<T> so3_coefficients(T phi) noexcept {
    const T p2 = phi * phi;
    if (phi < T(0.1)) {
        const auto series = [p2](T c0, T c1, T c2, T c3, T c4) {
            return c0 + p2 * (c1 + p2 * (c2 + p2 * (c3 + p2 * c4)));
        };
        return {series(T(1) / T(2), T(-1) / T(24), T(1) / T(720), T(-1) / T(40320), T(1) / T(3628800)),
                series(T(1) / T(6), T(-1) / T(120), T(1) / T(5040), T(-1) / T(362880), T(1) / T(39916800)),
                series(T(1) / T(12), T(1) / T(720), T(1) / T(30240), T(1) / T(1209600), T(1) / T(47900160)),
                series(T(1) / T(12), T(-1) / T(180), T(1) / T(6720), T(-1) / T(453600), T(1) / T(47900160)),
                series(T(-1) / T(60), T(1) / T(1260), T(-1) / T(60480), T(1) / T(4989600), T(-1) / T(622702080))};
    }
    const T s = std::sin(phi), half = phi / T(2);
    const T one_minus_cos = T(2) * std::sin(half) * std::sin(half);
    const T p3 = p2 * phi, p4 = p2 * p2;
    return {one_minus_cos / p2, (phi - s) / p3, (T(1) - std::cos(half) / sinc(half)) / p2,
            (T(2) * one_minus_cos - phi * s) / p4, (phi * one_minus_cos - T(3) * (phi - s)) / (p4 * phi)};
}

/// J_r(theta) v, J_r(theta)^-1 v and the derivative term (d/dt J_r(theta(t))) theta' of the angular
/// acceleration, for theta(t) with theta' = rate:
///   N = (theta . rate) (k1 theta x rate + k2 theta x (theta x rate)) + beta rate x (theta x rate).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> right_jacobian_times(const vec3<T>& theta, const so3_jacobian_coefficients<T>& k,
                                                     const vec3<T>& v) noexcept {
    const vec3<T> c = cross(theta, v);
    return v - k.alpha * c + k.beta * cross(theta, c);
}
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> right_jacobian_inverse_times(const vec3<T>& theta,
                                                             const so3_jacobian_coefficients<T>& k,
                                                             const vec3<T>& v) noexcept {
    const vec3<T> c = cross(theta, v);
    return v + T(0.5) * c + k.gamma * cross(theta, c);
}
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> jacobian_rate_term(const vec3<T>& theta, const so3_jacobian_coefficients<T>& k,
                                                   const vec3<T>& rate) noexcept {
    const vec3<T> c = cross(theta, rate);
    return dot(theta, rate) * (k.k1 * c + k.k2 * cross(theta, c)) + k.beta * cross(rate, c);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> right_jacobian(const vec3<T>& theta, const so3_jacobian_coefficients<T>& k) noexcept {
    const mat3<T> x = hat(theta);
    return mat3<T>::identity() - k.alpha * x + k.beta * (x * x);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> right_jacobian_inverse(const vec3<T>& theta,
                                                       const so3_jacobian_coefficients<T>& k) noexcept {
    const mat3<T> x = hat(theta);
    return mat3<T>::identity() + T(0.5) * x + k.gamma * (x * x);
}

}  // namespace detail

/// The right Jacobian J_r(theta) of the exponential map (see the header comment): the identity at
/// theta = 0, |J_r| <= 1. Accurate at every angle (series below phi = 0.1). NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> right_jacobian(const vec3<T>& theta) noexcept {
    return detail::right_jacobian(theta, detail::so3_coefficients(length(theta)));
}
/// J_r(theta)^-1 = I + 1/2 [theta]x + (1/phi^2 - (1 + cos phi) / (2 phi sin phi)) [theta]x^2: finite
/// for phi < 2 pi (it grows without bound as phi -> 2 pi, where exp stops being invertible).
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> right_jacobian_inverse(const vec3<T>& theta) noexcept {
    return detail::right_jacobian_inverse(theta, detail::so3_coefficients(length(theta)));
}
/// The left Jacobian J_l(theta) = J_r(-theta) = J_r(theta)^T.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> left_jacobian(const vec3<T>& theta) noexcept {
    return right_jacobian(-theta);
}
/// J_l(theta)^-1 = J_r(-theta)^-1.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> left_jacobian_inverse(const vec3<T>& theta) noexcept {
    return right_jacobian_inverse(-theta);
}

}  // namespace rota
