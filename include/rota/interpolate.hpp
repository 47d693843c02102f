// SPDX-License-Identifier: MIT
// rota/interpolate.hpp: interpolating rotations and rigid motions (lecture, "Interpolation":
// "Interpolating rotation", "Interpolation of Quaternion - LERP / SLERP", "Interpolating rigid
// motion"), and what the lecture leaves out ("SLERP cannot interpolate between more than two
// quaternions"): averaging many rotations.
//
// Which to use (docs/interpolation.md has the details, errors and speeds):
//   slerp(q1, q2, t)          constant angular speed along the shortest arc; exact endpoints; the
//                             default. float error ~2.5e-7 rad (GLM/Eigen level), double <= 1e-15.
//   slerp_fast(q1, q2, t)     the same path a little faster, endpoints a few ulps off.
//   slerp_no_flip(q1, q2, t)  the arc from q1 to q2 as given, even the long way (glm::mix).
//   nlerp(q1, q2, t)          normalised lerp: same path and endpoints, speed not constant
//                             (the lecture's "LERP"); cheapest; fine for nearby keys and blending.
//   lerp(q1, q2, t)           component-wise (vec.hpp): not unit, not shortest: a counter-example.
//   lerp(M1, M2, t)           component-wise on matrices: NOT a rotation (lecture: "t R1 + (1 - t) R2
//                             is not a rotation: introduce scaling/shearing").
//   interpolate_rigid(...)    lerp of positions + slerp of orientations (the lecture's rigid motion);
//                             dual_quat.hpp's sclerp follows the screw motion instead.
//   mean(q, n)                the chordal L2 mean of n rotations (Markley et al. 2007).
//
// Conventions (for every function here): quaternions as in quat.hpp ({x, y, z, w}, Hamilton
// product, q and -q the same rotation); t = 0 gives the first argument and t = 1 the second;
// t outside [0, 1] extrapolates along the same curve (clamp t yourself to hold the ends);
// NaN in any argument gives NaN components, and nothing here loops or divides by zero.
// The interpolators expect unit quaternions and do not renormalise them (neither do GLM and
// Eigen); inputs within a few ulps of unit length give results within a few ulps of unit length.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "detail/slerp_kernel.hpp"
#include "detail/sym_eigen4.hpp"
#include "mat.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

// ---- lerp on matrices: the lecture's counter-example ----------------------------------------------

// (1 - t) M1 + t M2, component-wise (like glm::mix on matrices). Exactly M1 at t = 0 and M2 at
// t = 1. Between two rotations the result is NOT a rotation: it shrinks and shears (half-way
// between R and a half-turn about any axis of R it is singular). Use slerp on quaternions for
// rotations and interpolate_affine (affine.hpp) for general transforms.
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
//   - error (unit inputs, against a long double reference): float <= 3.2e-7 rad of rotation
//     (GLM and Eigen: 2.9e-7), double <= 6e-16 rad and <= 5e-16 per component;
//   - NaN in q1, q2 or t gives NaN; finite non-unit inputs give finite results that drift from
//     unit length by about as much as the inputs do.
// float and double use the branch-free polynomial kernel of detail/slerp_kernel.hpp (about 2x
// glm::slerp's speed, docs/interpolation.md); long double uses atan2/sin from libm.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    if constexpr (detail::has_slerp_kernel<T>::value) {
        if (t >= T(0) && t <= T(1)) return detail::slerp_kernel(q1, q2, t);
    }
    return detail::slerp_arc(q1, dot(q1, q2) < T(0) ? -q2 : q2, t);
}

// slerp with cheaper polynomials and one reciprocal: the same shortest path at the same constant
// speed, about 15-25% faster than slerp. Maximum error on unit inputs for t in [0, 1] (checked by
// the tests): float 5e-7 per component, double 2e-15 per component; t = 0 and t = 1 give q1 and
// +-q2 to within that error, not exactly. Outside [0, 1], and for long double, it is slerp.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_fast(const quat<T>& q1, const quat<T>& q2, T t) noexcept {
    if constexpr (detail::has_slerp_kernel<T>::value) {
        if (t >= T(0) && t <= T(1)) return detail::slerp_fast_kernel(q1, q2, t);
    }
    return slerp(q1, q2, t);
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

}  // namespace rota
