// SPDX-License-Identifier: MIT
// rota/interpolate.hpp: interpolating rotations and rigid motions (lecture, "Interpolation":
// "Interpolating rotation", "Interpolation of Quaternion - LERP / SLERP", "Interpolating rigid
// motion"), and what the lecture leaves out ("SLERP cannot interpolate between more than two
// quaternions"): averaging many rotations.
//
// Which to use (docs/interpolation.md has the details, errors and speeds):
//   slerp(q1, q2, t)          constant angular speed along the shortest arc; exact endpoints; the
//                             default. float error ~2.5e-7 rad (GLM/Eigen level), double <= 1e-15.
//   slerp_fast(q1, q2, t)     the same path, t clamped to [0, 1], no branch (loops vectorise),
//                             endpoints a few ulps off.
//   slerp_no_flip(q1, q2, t)  the arc from q1 to q2 as given, even the long way (glm::mix).
//   nlerp(q1, q2, t)          normalised lerp: same path and endpoints, speed not constant
//                             (the lecture's "LERP"); cheapest; fine for nearby keys and blending.
//   lerp(q1, q2, t)           component-wise (vec.hpp): not unit, not shortest: a counter-example.
//   lerp(M1, M2, t)           component-wise on matrices: NOT a rotation (lecture: "t R1 + (1 - t) R2
//                             is not a rotation: introduce scaling/shearing").
//   interpolate_rigid(...)    lerp of positions + slerp of orientations (the lecture's rigid motion);
//                             dual_quat.hpp's sclerp follows the screw motion instead.
//   squad(q1, q2, s1, s2, t)  Shoemake's C1 quaternion spline segment; squad_control gives s_i.
//   rotation_spline           a C2 spline through n keys at given times (angular velocity and
//                             acceleration continuous), interpolating the keys.
//   mean(q, n)                the chordal L2 mean of n rotations (Markley et al. 2007).
//
// Conventions (for every function here): quaternions as in quat.hpp ({x, y, z, w}, Hamilton
// product, q and -q the same rotation); t = 0 gives the first argument and t = 1 the second;
// t outside [0, 1] extrapolates along the same curve (clamp t yourself to hold the ends), except
// in slerp_fast, which clamps t; NaN in any argument gives NaN components, and nothing here
// loops without a bound or divides by zero. The interpolators expect unit quaternions and do not
// renormalise them (neither do GLM and Eigen); inputs within a few ulps of unit length give
// results within a few ulps of unit length.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "axis_angle.hpp"
#include "detail/slerp_kernel.hpp"
#include "detail/sym_eigen4.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

// ---- lerp on matrices: the lecture's counter-example ----------------------------------------------

// (1 - t) M1 + t M2, component-wise. Exactly M1 at t = 0 and M2 at t = 1. Between two rotations
// the result is NOT a rotation: it shrinks and shears (det = cos^2(a/2) half-way between two
// rotations a apart, so half-way between R and R followed by any half-turn it is singular). Use
// slerp on quaternions for rotations and interpolate_affine (affine.hpp) for general transforms.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M lerp(const M& m1, const M& m2, typename M::value_type t) noexcept {
    using T = typename M::value_type;
    return (T(1) - t) * m1 + t * m2;
}

// ---- two-key quaternion interpolation -------------------------------------------------------------

// Normalised lerp on the shortest path: normalize((1 - t) q1 + t q2'), q2' = +-q2 on q1's side
// (lecture, "Interpolation of Quaternion - LERP"). The path is the same great arc as slerp's but
// the angular speed is not constant (up to 8 degrees off at the worst t between opposite
// rotations); it is exact to rounding for nearby keys. The result is always unit (all-zero input
// gives the identity); normalize(q1) at t = 0 and normalize(+-q2) at t = 1. glm::fastMix has no
// shortest-path flip; Unity's Quaternion.Lerp is this function with t clamped.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> nlerp(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    return normalize((T(1) - t) * q1 + std::copysign(t, dot(q1, q2)) * q2);
}

// Spherical linear interpolation on the shortest path (lecture, "Interpolation of Quaternion -
// SLERP", with the "check for the shorter path" step): the rotation q1 (q1^-1 q2')^t, q2' = +-q2
// on q1's side, at constant angular speed.
//   - exactly q1 at t = 0 and exactly q2' (q2 or -q2, the same rotation) at t = 1;
//   - q2 = q1, q2 = -q1, tiny and 180-degree angles: no NaN, no division blow-up, no branch;
//     tiny angles keep their relative accuracy (the angle comes from the chord |q1 - q2'|, not
//     from acos of the dot product);
//   - t outside [0, 1] extrapolates along the same great circle at the same angular speed
//     (through the libm path below, as accurate);
//   - error (unit inputs, against a long double reference, measured on 10^6 cases; the angle
//     between the rotations, and the length error apart): float 2.7e-7 rad of rotation, 2.5e-7
//     per component, 2.8e-7 off unit length (GLM 2.6e-7 rad, Eigen 2.7e-7), double 5.1e-16 rad
//     and 5.2e-16 per component (the tests check <= 1e-15);
//   - NaN in q1, q2 or t gives NaN; finite non-unit inputs give finite results that drift from
//     unit length by about as much as the inputs do.
// float and double use the polynomial kernel of detail/slerp_kernel.hpp (per call 2.2x
// glm::slerp's speed in float and 2.4x in double at -O2 -march=x86-64-v3, docs/interpolation.md);
// long double uses atan2/sin from libm.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    if constexpr (detail::has_slerp_kernel<T>::value) {
        if (t >= T(0) && t <= T(1)) return detail::slerp_kernel(q1, q2, t);
    }
    return detail::slerp_arc(q1, dot(q1, q2) < T(0) ? -q2 : q2, t);
}

// slerp for t in [0, 1] without a branch: t is clamped to [0, 1] (no extrapolation; NaN or
// infinite t gives NaN), the angle comes from 1 - |q1 . q2| (which changes the result only at
// second order), the polynomials are shorter and one reciprocal replaces two divisions. The same
// shortest path at the same constant speed. Per call 5-20% faster than slerp; and because it has
// no branch at all, a loop calling it vectorises (GCC -O3 on AVX2: 2.3 ns per float slerp and
// 6.4 ns per double one, against glm::slerp's 19 and 33 ns, docs/interpolation.md). Maximum
// error on unit inputs (checked by the tests): float 5e-7 per component, double 2e-15 per
// component; t = 0 and t = 1 give q1 and +-q2 to within that error, not exactly. long double:
// slerp with t clamped.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_fast(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    if constexpr (detail::has_slerp_kernel<T>::value) {
        return detail::slerp_fast_kernel(q1, q2, detail::clamp_unit_interval(t));
    } else {
        return std::isfinite(t) ? slerp(q1, q2, clamp(t, T(0), T(1)))
                                : quat<T>{std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN(),
                                          std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
    }
}

// Spherical interpolation along the great arc from q1 to q2 exactly as given, without the
// shortest-path flip: when q1 . q2 < 0 this turns the long way round (more than 180 degrees of
// rotation). It is what glm::mix(q1, q2, t) computes (and Magnum's slerp); use it only when the
// long way is intended (for instance keys already made hemisphere-consistent, or spins).
// Exactly q1 at t = 0 and q2 at t = 1; t outside [0, 1] extrapolates. When q2 = -q1 (up to
// rounding) the great circle is not unique; rota turns about q1's own z axis:
// q(t) = cos(pi t) q1 + sin(pi t) q1 k (glm::mix returns garbage there, GLM issue #901).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_no_flip(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    if constexpr (detail::has_slerp_kernel<T>::value) {
        // On q1's side the kernel does not flip; d = +-0 is left to the arc (no sign to copy).
        if (t >= T(0) && t <= T(1) && detail::dot_pairwise(q1, q2) > T(0)) return detail::slerp_kernel(q1, q2, t);
    }
    return detail::slerp_arc(q1, q2, t);
}

// ---- rigid motion ---------------------------------------------------------------------------------

// A position and an orientation (lecture, "Interpolating rigid motion": "3D objects have
// orientation r and position p"); to_mat4(pose) is the transform T(position) R(orientation),
// which rotates about the object's origin first, then moves it.
template <class T>
struct rigid_pose {
    vec3<T> position{};
    quat<T> orientation{};
};

using rigid_posef = rigid_pose<float>;
using rigid_posed = rigid_pose<double>;

template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> to_mat4(const rigid_pose<T>& pose) noexcept {
    return to_mat4(pose.orientation, pose.position);
}

// The lecture's in-between of two key poses: p(t) = (1 - t) p1 + t p2 and q(t) = slerp(q1, q2, t),
// handled separately. The origin of the object moves on a straight line while it turns at
// constant speed; dual_quat.hpp's sclerp instead moves every point along the screw motion.
// Endpoints exact; t outside [0, 1] extrapolates both parts.
template <class T>
[[nodiscard]] ROTA_FUNC rigid_pose<T> interpolate_rigid(const vec3<T>& p1, const quat<T>& q1, const vec3<T>& p2,
                                                        const quat<T>& q2, T t) noexcept {
    return {lerp(p1, p2, t), slerp(q1, q2, t)};
}
template <class T>
[[nodiscard]] ROTA_FUNC rigid_pose<T> interpolate_rigid(const rigid_pose<T>& a, const rigid_pose<T>& b, T t) noexcept {
    return interpolate_rigid(a.position, a.orientation, b.position, b.orientation, t);
}

// ---- means of many rotations ----------------------------------------------------------------------

// The weighted chordal L2 mean of n rotations (Markley, Cheng, Crassidis, Oshman, "Averaging
// Quaternions", J. Guidance, Control, and Dynamics 30(4), 2007): the unit quaternion m maximising
// sum w_i (q_i . m)^2, i.e. the eigenvector of the largest eigenvalue of M = sum w_i q_i q_i^T.
//   - invariant to each input's sign (q_i and -q_i give the same M, bit for bit);
//   - the result is canonical (w >= 0) and unit;
//   - n = 0 or all weights zero: the identity;
//   - ties have no unique mean (two rotations 180 degrees apart, or a symmetric set): the result is
//     one of the maximisers, deterministic for given inputs;
//   - a non-unit q_i counts with weight w_i |q_i|^2; negative weights are accepted (they push the
//     mean away); NaN or infinite input gives NaN.
// Accuracy: about epsilon / (relative gap between the two largest eigenvalues), excellent for any
// cluster of keys; unlike normalize(sum q_i), it does not depend on the inputs' signs or order.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> mean(const quat<T>* q, const T* weights, std::size_t n) noexcept {
    T m[4][4] = {};
    for (std::size_t i = 0; i < n; ++i) {
        const T w = weights ? weights[i] : T(1);
        const T c[4] = {q[i].x, q[i].y, q[i].z, q[i].w};
        for (std::size_t r = 0; r < 4; ++r)
            for (std::size_t s = r; s < 4; ++s) m[r][s] += w * (c[r] * c[s]);
    }
    T size = 0;
    bool finite = true;
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t s = r; s < 4; ++s) {
            size += detail::abs(m[r][s]);
            finite = finite && std::isfinite(m[r][s]);
        }
    if (!finite)
        return quat<T>{std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN(),
                       std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
    if (size == T(0)) return quat<T>{};
    const detail::sym4_eigen<T> e = detail::symmetric_eigen4(m);
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (e.values[i] > e.values[best]) best = i;
    const T* v = e.vectors[best];
    return canonical(normalize(quat<T>{v[0], v[1], v[2], v[3]}));
}

// The unweighted chordal L2 mean (every weight 1).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> mean(const quat<T>* q, std::size_t n) noexcept {
    return mean(q, static_cast<const T*>(nullptr), n);
}

// ---- beyond two keys: squad -----------------------------------------------------------------------------

// Shoemake's intermediate control point of key q between its neighbours ("Animating rotation with
// quaternion curves", SIGGRAPH 1985; "Quaternion calculus and fast animation", 1987):
//   s = q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4),
// with prev and next first brought to q's side (q . x >= 0), so that each log is the short
// rotation between neighbours; without that step (glm::intermediate) a key whose neighbour has the
// opposite sign gets a control point on the long way round. The result is on q's side. With these
// points squad is C1 at the keys for evenly spaced keys. Keys should be unit.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> squad_control(const quat<T>& prev, const quat<T>& q, const quat<T>& next) noexcept {
    const quat<T> q_inv = conjugate(q);
    const quat<T> p = dot(q, prev) < T(0) ? -prev : prev, n = dot(q, next) < T(0) ? -next : next;
    // log of a unit quaternion is pure (its real part ln|.| is rounding noise: dropped).
    const vec3<T> tangent = vector_part(log(q_inv * n)) + vector_part(log(q_inv * p));
    return q * exp(pure_quat(tangent * T(-0.25)));
}

// Spherical quadrangle interpolation between keys q1 and q2 with control points s1 and s2
// (Shoemake 1987; GLM's argument order):
//   squad(q1, q2, s1, s2, t) = slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2 t (1 - t)),
// the inner and outer slerps without the shortest-path flip, as Shoemake defines it; if
// q1 . q2 < 0, q2 and s2 are negated together first, so the segment takes the short way.
// Exactly q1 at t = 0 and (+-)q2 at t = 1; t outside [0, 1] extrapolates the formula. With
// s_i = squad_control(q_{i-1}, q_i, q_{i+1}) consecutive segments join with a continuous angular
// velocity (C1) for evenly spaced keys; the angular acceleration jumps at the keys (use
// rotation_spline for C2 and uneven key times).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> squad(const quat<T>& q1, const quat<T>& q2, const quat<T>& s1, const quat<T>& s2,
                                      T t) noexcept {
    const bool flip = dot(q1, q2) < T(0);
    const quat<T> b = flip ? -q2 : q2, sb = flip ? -s2 : s2;
    return slerp_no_flip(slerp_no_flip(q1, b, t), slerp_no_flip(s1, sb, t), T(2) * t * (T(1) - t));
}

// ---- beyond two keys: a C2 rotation spline through keys at given times -----------------------------

namespace detail {

// The coefficients of SO(3)'s right Jacobian and its derivatives at angle phi = |theta|:
//   J_r(theta)      = I - alpha [theta]x + beta [theta]x^2,      alpha = (1 - cos phi) / phi^2,
//                                                               beta  = (phi - sin phi) / phi^3,
//   J_r(theta)^-1   = I + 1/2 [theta]x + gamma [theta]x^2,       gamma = (1 - (phi/2) cot(phi/2)) / phi^2,
//   k1 = -alpha'(phi) / phi,   k2 = beta'(phi) / phi            (for the derivative of J_r).
// Series below phi = 0.1 (5 terms: truncation below 1e-20); the closed forms above cancel for
// small phi, but their absolute error (~epsilon / phi^2) only ever multiplies phi^2 or more.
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

// J_r(theta) v, J_r(theta)^-1 v and the derivative term (d/dt J_r(theta(t))) theta' of the angular
// acceleration, for theta(t) with theta' = rate:
//   N = (theta . rate) (k1 theta x rate + k2 theta x (theta x rate)) + beta rate x (theta x rate).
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
    const mat3<T> x = cross_matrix(theta);
    return mat3<T>::identity() - k.alpha * x + k.beta * (x * x);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> right_jacobian_inverse(const vec3<T>& theta,
                                                       const so3_jacobian_coefficients<T>& k) noexcept {
    const mat3<T> x = cross_matrix(theta);
    return mat3<T>::identity() + T(0.5) * x + k.gamma * (x * x);
}

}  // namespace detail

// A C2-continuous rotation spline through keys q_i at strictly increasing times t_i: between
// consecutive keys the rotation is
//     R(t) = R_i exp(theta_i(t - t_i)),    theta_i a cubic polynomial of the rotation vector,
// with theta_i(0) = 0 and theta_i(t_{i+1} - t_i) = log(R_i^-1 R_{i+1}) (the short rotation), and
// the angular velocities at the keys solved for so that the angular velocity and the angular
// acceleration are continuous everywhere (the construction of SciPy's RotationSpline: a cubic
// spline in each segment's rotation vector, C2 on SO(3); the end conditions are "natural": zero
// angular acceleration at the first and last key). So the spline
//   - interpolates its keys: at t = t_i it returns q_i exactly (up to the sign, chosen so that the
//     quaternion is continuous: +-q_i);
//   - is C2: rotation, angular velocity and angular acceleration are continuous, at the keys too;
//   - with two keys, or keys on one great circle at even steps, is slerp at constant speed;
//   - is invariant: rotating every key by the same rotation (left or right) rotates the spline;
//   - handles uneven times, and any angle below 180 degrees between neighbours (a pair exactly
//     180 degrees apart has no unique short rotation: one of the two is taken).
// The angular-rate equations are a block-tridiagonal linear system with a term quadratic in the
// rates; it is solved by fixed-point iteration on that term (each step a block Thomas solve,
// diagonally dominant since |J_r| <= 1 and |J_r^-1| <= pi/2), to full precision in a handful of
// steps, at most 64.
// Outside [t_0, t_{n-1}] the spline continues at the end's angular velocity (a constant-speed
// rotation, which keeps it C2 there: the acceleration is zero at both ends). Clamp t to hold the
// end keys instead. With one key it is that key; with none, the identity.
// Bad input: keys are normalised (a zero key is the identity); times that are not finite and
// strictly increasing make the spline invalid (valid() is false) and every evaluation NaN; NaN
// keys give NaN. Building allocates (std::vector) and may throw std::bad_alloc; evaluating does
// not allocate and is noexcept.
template <class T>
class rotation_spline {
public:
    rotation_spline() = default;

    rotation_spline(const T* times, const quat<T>* keys, std::size_t n) {
        if (n == 0) return;
        times_.assign(times, times + n);
        keys_.resize(n);
        rates_.assign(n, vec3<T>{});
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(times[i]) || (i > 0 && !(times[i] > times[i - 1]))) valid_ = false;
            keys_[i] = normalize(keys[i]);
            if (i > 0 && dot(keys_[i - 1], keys_[i]) < T(0)) keys_[i] = -keys_[i];
        }
        if (n < 2 || !valid_) return;
        solve();
    }

    [[nodiscard]] bool valid() const noexcept { return valid_; }
    [[nodiscard]] std::size_t size() const noexcept { return keys_.size(); }
    [[nodiscard]] const std::vector<T>& times() const noexcept { return times_; }
    // The keys as the spline passes through them (normalised, signs made continuous).
    [[nodiscard]] const std::vector<quat<T>>& keys() const noexcept { return keys_; }

    // The rotation at time t.
    [[nodiscard]] quat<T> operator()(T t) const noexcept {
        if (keys_.empty()) return valid_ ? quat<T>{} : nan_quat();
        const point p = locate(t);
        if (p.nan) return nan_quat();
        if (p.theta_is_zero) return keys_[p.key];
        return keys_[p.key] * from_rotvec(p.theta);
    }

    // The angular velocity at time t, in the fixed (world) frame: dR/dt R^T = [omega]x.
    [[nodiscard]] vec3<T> angular_velocity(T t) const noexcept {
        if (keys_.empty()) return valid_ ? vec3<T>{} : nan_vec();
        const point p = locate(t);
        if (p.nan) return nan_vec();
        const detail::so3_jacobian_coefficients<T> k = detail::so3_coefficients(length(p.theta));
        return rotate((*this)(t), detail::right_jacobian_times(p.theta, k, p.rate));
    }

    // The angular acceleration at time t, in the fixed frame (the derivative of angular_velocity).
    [[nodiscard]] vec3<T> angular_acceleration(T t) const noexcept {
        if (keys_.empty()) return valid_ ? vec3<T>{} : nan_vec();
        const point p = locate(t);
        if (p.nan) return nan_vec();
        const detail::so3_jacobian_coefficients<T> k = detail::so3_coefficients(length(p.theta));
        const vec3<T> body =
            detail::right_jacobian_times(p.theta, k, p.acceleration) + detail::jacobian_rate_term(p.theta, k, p.rate);
        return rotate((*this)(t), body);
    }

private:
    // theta(tau) = rates_[i] tau + c2 tau^2 + c3 tau^3 on segment i.
    struct segment {
        vec3<T> c2, c3;
    };
    // Where t falls: the key to start from and the rotation vector (and its derivatives) to apply.
    struct point {
        std::size_t key = 0;
        vec3<T> theta{}, rate{}, acceleration{};
        bool theta_is_zero = false, nan = false;
    };

    static quat<T> nan_quat() noexcept {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan, nan, nan};
    }
    static vec3<T> nan_vec() noexcept {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan, nan};
    }

    point locate(T t) const noexcept {
        point p;
        const std::size_t n = keys_.size();
        if (!valid_ || t != t) {
            p.nan = true;
            return p;
        }
        if (n == 1) {
            p.theta_is_zero = true;
            return p;
        }
        if (t <= times_.front() || t >= times_.back()) {
            // Before the first or after the last key: constant angular velocity.
            p.key = t <= times_.front() ? 0 : n - 1;
            const T tau = t - times_[p.key];
            p.theta_is_zero = tau == T(0);
            p.rate = rates_[p.key];
            p.theta = p.rate * tau;
            return p;
        }
        // The segment [t_i, t_{i+1}) containing t.
        std::size_t lo = 0, hi = n - 1;
        while (hi - lo > 1) {
            const std::size_t mid = lo + (hi - lo) / 2;
            (times_[mid] <= t ? lo : hi) = mid;
        }
        const T tau = t - times_[lo];
        const segment& s = segments_[lo];
        const vec3<T>& c1 = rates_[lo];
        p.key = lo;
        p.theta_is_zero = tau == T(0);
        p.theta = ((s.c3 * tau + s.c2) * tau + c1) * tau;
        p.rate = (T(3) * s.c3 * tau + T(2) * s.c2) * tau + c1;
        p.acceleration = T(6) * s.c3 * tau + T(2) * s.c2;
        return p;
    }

    // Solves the knot rates w_i (body frame, the derivative of theta at the start of each segment)
    // from the acceleration continuity at interior knots and zero acceleration at the ends. With
    // D_i = t_{i+1} - t_i, theta_i the segment's rotation vector, J_i = J_r(theta_i), the cubic of
    // segment i has theta(0) = 0, theta'(0) = w_i, theta(D_i) = theta_i, theta'(D_i) = J_i^-1 w_{i+1},
    // and continuity of J_r(theta) theta'' + N(theta, theta') at knot i gives
    //   (2/D_{i-1}) J_{i-1} w_{i-1} + 4 (1/D_{i-1} + 1/D_i) w_i + (2/D_i) J_i^-1 w_{i+1}
    //       = 6 theta_{i-1} / D_{i-1}^2 + 6 theta_i / D_i^2 - N(theta_{i-1}, J_{i-1}^-1 w_i),
    // (J theta = theta), the ends dropping the missing side. N is lagged by one iteration.
    void solve() {
        const std::size_t n = keys_.size(), m = n - 1;
        std::vector<vec3<T>> theta(m);
        std::vector<detail::so3_jacobian_coefficients<T>> k(m);
        std::vector<mat3<T>> lower(n), upper(n), c_prime(n);
        std::vector<vec3<T>> rhs(n), d_prime(n);
        std::vector<T> duration(m);
        for (std::size_t i = 0; i < m; ++i) {
            duration[i] = times_[i + 1] - times_[i];
            theta[i] = to_rotvec(conjugate(keys_[i]) * keys_[i + 1]);
            k[i] = detail::so3_coefficients(length(theta[i]));
        }
        for (std::size_t i = 0; i < n; ++i) {
            lower[i] =
                i > 0 ? (T(2) / duration[i - 1]) * detail::right_jacobian(theta[i - 1], k[i - 1]) : mat3<T>::zero();
            upper[i] = i < m ? (T(2) / duration[i]) * detail::right_jacobian_inverse(theta[i], k[i]) : mat3<T>::zero();
        }
        T scale = 0;  // the size of the rates, for the convergence test
        for (std::size_t i = 0; i < m; ++i) scale = std::fmax(scale, length(theta[i]) / duration[i]);
        for (int iteration = 0; iteration < 64; ++iteration) {
            for (std::size_t i = 0; i < n; ++i) {
                vec3<T> r{};
                if (i > 0) {
                    const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i - 1], k[i - 1], rates_[i]);
                    r += (T(6) / (duration[i - 1] * duration[i - 1])) * theta[i - 1] -
                         detail::jacobian_rate_term(theta[i - 1], k[i - 1], end_rate);
                }
                if (i < m) r += (T(6) / (duration[i] * duration[i])) * theta[i];
                rhs[i] = r;
            }
            // Block Thomas: the diagonal blocks are multiples of the identity.
            for (std::size_t i = 0; i < n; ++i) {
                const T diagonal = (i > 0 ? T(4) / duration[i - 1] : T(0)) + (i < m ? T(4) / duration[i] : T(0));
                mat3<T> pivot = mat3<T>::diagonal({diagonal, diagonal, diagonal});
                vec3<T> r = rhs[i];
                if (i > 0) {
                    pivot -= lower[i] * c_prime[i - 1];
                    r -= lower[i] * d_prime[i - 1];
                }
                const mat3<T> pivot_inverse = inverse(pivot);
                c_prime[i] = pivot_inverse * upper[i];
                d_prime[i] = pivot_inverse * r;
            }
            T change = 0;
            for (std::size_t j = n; j-- > 0;) {
                const vec3<T> w = j + 1 < n ? d_prime[j] - c_prime[j] * rates_[j + 1] : d_prime[j];
                change = std::fmax(change, detail::max_abs_component(w - rates_[j], detail::indices<vec3<T>>{}));
                rates_[j] = w;
            }
            if (!(change > T(4) * epsilon<T> * scale)) break;  // converged (or NaN: stop)
        }
        segments_.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const T d = duration[i];
            const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i], k[i], rates_[i + 1]);
            segments_[i].c2 = ((T(3) / d) * theta[i] - T(2) * rates_[i] - end_rate) / d;
            segments_[i].c3 = ((T(-2) / d) * theta[i] + rates_[i] + end_rate) / (d * d);
        }
    }

    std::vector<T> times_;
    std::vector<quat<T>> keys_;
    std::vector<vec3<T>> rates_;  // body-frame angular velocity at each key
    std::vector<segment> segments_;
    bool valid_ = true;
};

}  // namespace rota
