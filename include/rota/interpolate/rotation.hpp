// SPDX-License-Identifier: MIT
// rota/interpolate/rotation.hpp: interpolating between rotations (lecture, "Interpolation":
// "Interpolating rotation", "Interpolation of Quaternion - LERP / SLERP"), and what the lecture
// leaves out ("SLERP cannot interpolate between more than two quaternions"): squad segments and
// averaging many rotations. Rigid motions and affine matrices are in rigid.hpp, the C2 spline
// through many keys in spline.hpp.
//
// Which to use (docs/interpolation.md has the details, errors and speeds):
//   slerp(q1, q2, t)          constant angular speed along the shortest arc; exact endpoints; the
//                             default. float error ~2.7e-7 rad (GLM/Eigen level), double <= 1e-15.
//   slerp_fast(q1, q2, t)     the same path, t clamped to [0, 1], no branch (loops vectorise),
//                             endpoints a few ulps off.
//   slerp_no_flip(q1, q2, t)  the arc from q1 to q2 as given, even the long way (glm::mix).
//   nlerp(q1, q2, t)          normalised lerp: same path and endpoints, speed not constant
//                             (the lecture's "LERP"); cheapest; fine for nearby keys and blending.
//   lerp(q1, q2, t)           component-wise (core/vec.hpp): not unit, not shortest: a counter-example.
//   lerp(M1, M2, t)           component-wise on matrices (core/mat.hpp): NOT a rotation (lecture:
//                             "t R1 + (1 - t) R2 is not a rotation: introduce scaling/shearing").
//   squad(q1, q2, s1, s2, t)  Shoemake's C1 quaternion spline segment; squad_control gives s_i.
//   mean(q, n)                the chordal L2 mean of n rotations (Markley et al. 2007).
//
// Conventions (for every function here): quaternions as in core/quat.hpp ({x, y, z, w}, Hamilton
// product, q and -q the same rotation); t = 0 gives the first argument and t = 1 the second;
// t outside [0, 1] extrapolates along the same curve (clamp t yourself to hold the ends), except
// in slerp_fast, which clamps t; NaN in any argument gives NaN components, and nothing here
// loops without a bound or divides by zero. The interpolators require unit quaternions (checked by
// ROTA_ASSERT, within 2 sqrt(epsilon) of unit length squared) and do not renormalise them (neither
// do GLM and Eigen); with assertions off other inputs give the formula's finite result, which
// drifts from unit length by about as much as the inputs do.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../detail/slerp_kernel.hpp"
#include "../detail/sym_eigen4.hpp"

namespace rota {

// ---- two-key quaternion interpolation -------------------------------------------------------------

/// Normalised lerp on the shortest path: normalize((1 - t) q1 + t q2'), q2' = +-q2 on q1's side
/// (-q2 where q1 . q2, summed as (x1 x2 + y1 y2) + (z1 z2 + w1 w2), is negative) (lecture,
/// "Interpolation of Quaternion - LERP"). The path is the same great arc as slerp's but
/// the angular speed is not constant (up to 8 degrees off at the worst t between opposite
/// rotations); it is exact to rounding for nearby keys. The result is unit (all-zero input gives
/// the zero quaternion, as normalize does); normalize(q1) at t = 0 and normalize(+-q2) at t = 1 (to
/// the bit, or within 1 u per component where the compiler contracts multiply-adds); t
/// outside [0, 1] extrapolates along the same great circle (t keeps its sign: q2' is flipped, not
/// t). glm::fastMix has no shortest-path flip; Unity's Quaternion.Lerp is this function with t
/// clamped.
template <class T>
[[nodiscard]] ROTA_KERNEL quat<T> nlerp(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        // normalize's register form on the combination, the same bits (issue 19)
        const detail::simd4::f4 c = detail::simd4::nlerp_combination(&q1, &q2, t);
        detail::simd4::f4 r;
        if (!detail::simd4::normalize_quat<true>(c, r)) {
            quat<T> raw;
            detail::simd4::store(&raw, c);
            r = detail::normalize_rare4(raw);
        }
        quat<T> out;
        detail::simd4::store(&out, r);
        return out;
    }
#endif
    const T d = detail::pairwise_dot(q1, q2);  // the register form's order
    return normalize((T(1) - t) * q1 + (d < T(0) ? -t : t) * q2);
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
//   - NaN in q1, q2 or t gives NaN. Precondition: unit q1 and q2 (ROTA_ASSERT); with assertions
//     off, finite non-unit inputs give finite results that drift from unit length by about as
//     much as the inputs do.
// float and double use the polynomial kernel of detail/slerp_kernel.hpp (per call 2.2x
// glm::slerp's speed in float and 2.4x in double at -O2 -march=x86-64-v3, docs/interpolation.md);
// long double uses atan2/sin from libm.
namespace detail {
/// slerp without its precondition check (batch.hpp's lanes: the batch functions check nothing
/// per element).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_unchecked(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    const T d = dot4(q1, q2);
    if constexpr (has_slerp_kernel<T>::value) {
        if (t >= T(0) && t <= T(1)) return slerp_kernel(q1, q2, d, t);
    }
    return slerp_arc(q1, flip4(q2, d), t);
}
}  // namespace detail

/// Spherical linear interpolation on the shortest path: q1 (q1^-1 q2')^t, q2' = +-q2 on q1's side, at
/// constant angular speed. Exactly q1 at t = 0 and q2' at t = 1; no NaN or division blow-up for
/// q2 = +-q1, tiny or 180-degree angles; t outside [0, 1] extrapolates along the same great circle;
/// NaN in q1, q2 or t gives NaN. Precondition: unit q1 and q2 (ROTA_ASSERT); with assertions off,
/// finite non-unit inputs give finite results about as far from unit length as the inputs.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q1) && detail::unit_or_not_finite(q2), "rota::slerp: q1 or q2 is not unit");
    return detail::slerp_unchecked(q1, q2, t);
}

/// slerp for t in [0, 1] without a branch: t is clamped to [0, 1] (no extrapolation; NaN or
/// infinite t gives NaN), the angle comes from 1 - |q1 . q2| (which changes the result only at
/// second order), the polynomials are shorter and one reciprocal replaces two divisions. The same
/// shortest path at the same constant speed. Per call about as fast as slerp (measured 0.91-1.13x
/// slerp's speed in float, g++ and clang++ at -O2 and -O2 -march=x86-64-v3, docs/bench.md); its use
/// is in loops: because it has no branch at all, a loop calling it vectorises (GCC -O3 on AVX2: 2.3 ns per float slerp
/// and 6.4 ns per double one, against glm::slerp's 19 and 33 ns, docs/interpolation.md). Maximum error on unit inputs
/// (checked by the tests): float 5e-7 per component, double 2e-15 per component; t = 0 and t = 1 give q1 and +-q2 to
/// within that error, not exactly. long double: slerp with t clamped.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_fast(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q1) && detail::unit_or_not_finite(q2),
                "rota::slerp_fast: q1 or q2 is not unit");
    if constexpr (detail::has_slerp_kernel<T>::value) {
        return detail::slerp_fast_kernel(q1, q2, detail::clamp_unit_interval(t));
    } else {
        return detail::is_finite(t) ? detail::slerp_unchecked(q1, q2, clamp(t, T(0), T(1)))
                                    : detail::all_nan<quat<T>>();
    }
}

/// Spherical interpolation along the great arc from q1 to q2 exactly as given, without the
/// shortest-path flip: when q1 . q2 < 0 this turns the long way round (more than 180 degrees of
/// rotation). It is what glm::mix(q1, q2, t) computes (and Magnum's slerp); use it only when the
/// long way is intended (for instance keys already made hemisphere-consistent, or spins).
/// Exactly q1 at t = 0 and q2 at t = 1; t outside [0, 1] extrapolates. When q2 = -q1 (up to
/// rounding) the great circle is not unique; rota turns about q1's own z axis:
/// q(t) = cos(pi t) q1 + sin(pi t) q1 k (glm::mix returns garbage there, GLM issue #901).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_no_flip(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q1) && detail::unit_or_not_finite(q2),
                "rota::slerp_no_flip: q1 or q2 is not unit");
    // (a test, not left to the arithmetic: under -ffast-math slerp_arc's antipodal test can take NaN
    // input to the finite z-axis arc)
    if (!is_finite(q1) || !is_finite(q2) || detail::is_nan(t)) return detail::all_nan<quat<T>>();
    if constexpr (detail::has_slerp_kernel<T>::value) {
        // On q1's side (d > 0, the same d the kernel's flip reads, so it cannot flip) the kernel's
        // short arc is this arc; d <= 0 is left to the arc.
        const T d = detail::dot4(q1, q2);
        if (t >= T(0) && t <= T(1) && d > T(0)) return detail::slerp_kernel(q1, q2, d, t);
    }
    return detail::slerp_arc(q1, q2, t);
}

// ---- means of many rotations ----------------------------------------------------------------------

/// The weighted chordal L2 mean of n rotations (Markley, Cheng, Crassidis, Oshman, "Averaging
/// Quaternions", J. Guidance, Control, and Dynamics 30(4), 2007): the unit quaternion m maximising
/// sum w_i (q_i . m)^2, i.e. the eigenvector of the largest eigenvalue of M = sum w_i q_i q_i^T.
///   - invariant to each input's sign (q_i and -q_i give the same M, bit for bit);
///   - the result is canonical (w >= 0) and unit;
///   - n = 0 or all weights zero: the identity;
///   - ties have no unique mean (two rotations 180 degrees apart, or a symmetric set): the result is
///     one of the maximisers, deterministic for given inputs;
///   - a non-unit q_i counts with weight w_i |q_i|^2; negative weights are accepted (they push the
///     mean away); NaN or infinite input gives NaN.
/// Accuracy: about epsilon / (relative gap between the two largest eigenvalues), excellent for any
/// cluster of keys; unlike normalize(sum q_i), it does not depend on the inputs' signs or order.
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
            finite = finite && detail::is_finite(m[r][s]);
        }
    if (!finite) return detail::all_nan<quat<T>>();
    if (detail::exactly_equal(size, T(0))) return quat<T>{};
    const detail::sym4_eigen<T> e = detail::symmetric_eigen4(m);
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (e.values[i] > e.values[best]) best = i;
    const T* v = e.vectors[best];
    return canonical(normalize(quat<T>{v[0], v[1], v[2], v[3]}));
}

/// The unweighted chordal L2 mean (every weight 1).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> mean(const quat<T>* q, std::size_t n) noexcept {
    return mean(q, static_cast<const T*>(nullptr), n);
}

// ---- beyond two keys: squad -----------------------------------------------------------------------------

/// Shoemake's intermediate control point of key q between its neighbours ("Animating rotation with
/// quaternion curves", SIGGRAPH 1985; "Quaternion calculus and fast animation", 1987):
///   s = q exp(-(log(q^-1 next) + log(q^-1 prev)) / 4),
/// with prev and next first brought to q's side (q . x >= 0), so that each log is the short
/// rotation between neighbours; without that step (glm::intermediate) a key whose neighbour has the
/// opposite sign gets a control point on the long way round. The result is on q's side. With these
/// points squad is C1 at the keys for evenly spaced keys. Keys should be unit.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> squad_control(const quat<T>& prev, const quat<T>& q, const quat<T>& next) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(prev) && detail::unit_or_not_finite(q) && detail::unit_or_not_finite(next),
                "rota::squad_control: a key is not unit");
    const quat<T> q_inv = conjugate(q);
    const quat<T> p = dot(q, prev) < T(0) ? -prev : prev, n = dot(q, next) < T(0) ? -next : next;
    // log of a unit quaternion is pure (its real part ln|.| is rounding noise: dropped).
    const vec3<T> tangent = vector_part(log(q_inv * n)) + vector_part(log(q_inv * p));
    return q * exp(pure_quat(tangent * T(-0.25)));
}

/// Spherical quadrangle interpolation between keys q1 and q2 with control points s1 and s2
/// (Shoemake 1987; GLM's argument order):
///   squad(q1, q2, s1, s2, t) = slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2 t (1 - t)),
/// the inner and outer slerps without the shortest-path flip, as Shoemake defines it; if
/// q1 . q2 < 0, q2 and s2 are negated together first, so the segment takes the short way.
/// Exactly q1 at t = 0 and (+-)q2 at t = 1; t outside [0, 1] extrapolates the formula. With
/// s_i = squad_control(q_{i-1}, q_i, q_{i+1}) consecutive segments join with a continuous angular
/// velocity (C1) for evenly spaced keys; the angular acceleration jumps at the keys (use
/// rotation_spline for C2 and uneven key times).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> squad(const quat<T>& q1, const quat<T>& q2, const quat<T>& s1, const quat<T>& s2,
                                      T t) noexcept {
    const bool flip = dot(q1, q2) < T(0);
    const quat<T> b = flip ? -q2 : q2, sb = flip ? -s2 : s2;
    return slerp_no_flip(slerp_no_flip(q1, b, t), slerp_no_flip(s1, sb, t), T(2) * t * (T(1) - t));
}

}  // namespace rota
