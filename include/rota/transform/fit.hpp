// SPDX-License-Identifier: MIT
// rota/transform/fit.hpp: the rotation (and translation and scale) that best fits corresponding data:
// align_vectors (a rotation between two sets of weighted direction vectors, scipy's
// Rotation.align_vectors convention, with an exactly aligned primary pair) and umeyama (a rigid or
// similarity transform between two point sets, Eigen::umeyama's problem). Both rest on rota's polar
// decomposition: the rotation R maximising trace(R^T H) over SO(3) is the nearest rotation to H,
// orthonormalize(H) (transform/polar.hpp), with the singular values of svd(H) deciding degeneracy.
// Reflections are never returned (det R = +1 always, also when the data are mirrored).
//
// Conventions: column vectors; R acts actively (rotate(R, v)); quaternions {x, y, z, w}.
//   align_vectors(a, b, w, n)   R minimising sum w_i |a_i - R b_i|^2: R maps the b set onto the a set
//                               (scipy's argument order: Rotation.align_vectors(a, b) "rotates b to
//                               a"). H = sum w_i a_i b_i^T (the Kabsch / Wahba problem: G. Wahba,
//                               SIAM Review 7(3), 1965; W. Kabsch, Acta Cryst. A32, 1976).
//   umeyama(src, dst, n, scale) scale c, R, t minimising sum |dst_i - (c R src_i + t)|^2 (S. Umeyama,
//                               "Least-Squares Estimation of Transformation Parameters Between Two
//                               Point Patterns", IEEE PAMI 13(4), 1991): with the centred covariance
//                               Sigma = 1/n sum (dst_i - mean dst)(src_i - mean src)^T, R is the
//                               nearest rotation to Sigma, c = trace(R^T Sigma) / sigma_src^2 (Umeyama's
//                               trace(D S) / sigma_x^2: s1 + s2 +- s3), t = mean dst - c R mean src.
//                               with_scale = false fixes c = 1 (the rigid fit, Kabsch).
// Degenerate data (the `_checked` variants report it, docs/design.md's bad-input policy): the optimal
// rotation is unique when s2 + s3 > 0 (s1 >= s2 >= |s3| the singular values of H, s3 < 0 for
// mirrored data); the result is flagged degenerate when s2 + s3 <= 2 sqrt(epsilon) s1 (not unique, or
// determined to worse than ~sqrt(epsilon) radians: collinear points, parallel vectors, one pair,
// mirrored symmetric sets) or when H has rank <= 1 to rounding. That is s2 <= the rounding bound of
// H, N = 3 (n + 8) epsilon sum w_i |a_i| |b_i| (umeyama: the same over the centred points, / n):
// then the second direction of the data is noise, and the result is the minimal rotation taking the
// dominant b direction v1 to the dominant a direction u1, rotation_between(v1, u1) (its loss is
// within 4 N of the minimum), or the identity when there are no data at all (n = 0, all weights
// zero, H = 0: s1 <= N). Otherwise R = orthonormalize(H), one of the optimal rotations (every digit
// the data determine is kept, however close to rank 1).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/axis_angle.hpp"
#include "../rotation/matrix.hpp"
#include "polar.hpp"

namespace rota {

/// The result of a fit: dst ~ scale * rotate(rotation, src) + translation, and the root-mean-square
/// residual sqrt(mean |dst_i - (scale R src_i + translation)|^2) (for align_vectors_checked: the
/// weighted RMSD sqrt(sum w_i |a_i - R b_i|^2 / sum w_i), translation 0, scale 1).
template <class T>
struct rigid_fit {
    quat<T> rotation{};     ///< the rotation R (unit)
    vec3<T> translation{};  ///< the translation, in dst's units
    T scale{1};             ///< the uniform scale (1 for a rigid fit)
    T rms{0};               ///< the root-mean-square residual, in dst's units
};

namespace detail {

template <class T>
[[nodiscard]] ROTA_FUNC rigid_fit<T> nan_fit() noexcept {
    return {all_nan<quat<T>>(), all_nan<vec3<T>>(), nan<T>, nan<T>};
}

/// The rotation maximising trace(R^T H) and whether it is degenerate, for H known to within `noise`
/// (see the header comment).
template <class T>
[[nodiscard]] ROTA_FUNC checked<quat<T>> best_rotation(const mat3<T>& h, T noise) noexcept {
    const svd_result<T> d = svd(h);
    if (!is_finite(d.singular_values) || !is_finite(noise)) return {all_nan<quat<T>>(), false};
    const vec3<T> s = d.singular_values;
    if (!(s.y > noise)) {  // rank <= 1 to rounding (s1 <= noise: no data)
        if (!(s.x > noise)) return {quat<T>{}, true};
        return {rotation_between(d.v.col[0], d.u.col[0]), true};
    }
    return {to_quat(orthonormalize(h)), !(s.y + s.z > T(2) * sqrt_epsilon<T> * s.x)};
}

/// The weight of pair i (1 without weights).
template <class T>
[[nodiscard]] ROTA_FUNC T weight_of(const T* weights, std::size_t i) noexcept {
    return weights == nullptr ? T(1) : weights[i];
}

}  // namespace detail

/// The rotation R minimising sum w_i |a_i - R b_i|^2 (scipy's Rotation.align_vectors convention), as
/// a rigid_fit: rotation R, translation 0, scale 1, rms the weighted RMSD sqrt(sum w_i |a_i -
/// R b_i|^2 / sum w_i) over the pairs of finite weight (0 when their total weight is 0; scipy's rssd
/// is rms * sqrt(sum w_i)), and `degenerate` as in the header comment.
///   - weights == nullptr: every weight is 1. Weights must be >= 0; a negative or NaN weight has no
///     answer: all-NaN, degenerate = false;
///   - one infinite weight makes its pair primary (scipy's convention): R maps dir(b_p) onto dir(a_p)
///     exactly (to a few ulps: rotation_between(b_p, a_p)), and among those rotations (the twists phi
///     about a_p) the other pairs' loss is minimal, at phi = atan2(B, A) with A = sum w (a_perp .
///     c_perp), B = sum w a_p^ . (c_perp x a_perp), c = R0 b (the closed-form maximum of A cos + B sin);
///     when the others do not fix the twist (sqrt(A^2 + B^2) <= 2 sqrt(epsilon) sum w |a| |b|) it is 0
///     and the result degenerate. A zero primary vector has no direction: the primary pair is ignored
///     (degenerate). More than one infinite weight: all-NaN (scipy refuses them too);
///   - the vectors need not be unit (their lengths weigh in, as in scipy); zero vectors contribute
///     nothing; n = 0 gives the identity, degenerate; NaN or infinite components give all-NaN.
/// Precondition: a and b are non-null when n > 0 (ROTA_ASSERT; with assertions off: all-NaN).
/// Accuracy: the rotation within ~(n + 8) u s1 / (s2 + s3) radians (the rounding of H, amplified by the
/// conditioning of the fit), plus polar's 16 u; measured against Davenport's q-method in long double in
/// tests/transform/test_fit.cpp.
template <class T>
[[nodiscard]] ROTA_FUNC checked<rigid_fit<T>> align_vectors_checked(const vec3<T>* a, const vec3<T>* b,
                                                                    const T* weights, std::size_t n) noexcept {
    ROTA_ASSERT(n == 0 || (a != nullptr && b != nullptr), "rota::align_vectors: null array");
    if (n > 0 && (a == nullptr || b == nullptr)) return {detail::nan_fit<T>(), false};
    std::size_t primary = n, infinite = 0;
    mat3<T> h = mat3<T>::zero();
    T total = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const T w = detail::weight_of(weights, i);
        if (!(w >= T(0))) return {detail::nan_fit<T>(), false};
        if (w > detail::max_finite<T>) {
            primary = i;
            ++infinite;
            continue;
        }
        h += outer(a[i] * w, b[i]);
        total += w;
        scale += w * length(a[i]) * length(b[i]);
    }
    if (infinite > 1) return {detail::nan_fit<T>(), false};
    checked<quat<T>> r{};
    const bool usable_primary =
        infinite == 1 && normalize(a[primary]) != vec3<T>{} && normalize(b[primary]) != vec3<T>{};
    if (usable_primary) {
        const vec3<T> ap = normalize(a[primary]);
        const quat<T> r0 = rotation_between(b[primary], a[primary]);
        T along = 0, across = 0;  // A and B of the comment
        for (std::size_t i = 0; i < n; ++i) {
            if (i == primary) continue;
            const T w = detail::weight_of(weights, i);
            const vec3<T> c = rotate(r0, b[i]);
            const vec3<T> a_perp = a[i] - dot(a[i], ap) * ap, c_perp = c - dot(c, ap) * ap;
            along += w * dot(a_perp, c_perp);
            across += w * dot(ap, cross(c_perp, a_perp));
        }
        if (!detail::is_finite(along) || !detail::is_finite(across) || !is_finite(r0))
            return {detail::nan_fit<T>(), false};
        if (std::hypot(along, across) <= T(2) * detail::sqrt_epsilon<T> * scale) {
            r = {r0, true};
        } else {
            r = {normalize(from_axis_angle(ap, std::atan2(across, along)) * r0), false};
        }
    } else {
        r = detail::best_rotation(h, T(3) * (static_cast<T>(n) + T(8)) * epsilon<T> * scale);
        if (infinite == 1) r.degenerate = true;
        if (!is_finite(r.value)) return {detail::nan_fit<T>(), false};
    }
    T sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i == primary) continue;
        sum += detail::weight_of(weights, i) * length_squared(a[i] - rotate(r.value, b[i]));
    }
    const T rms = total > T(0) ? std::sqrt(sum / total) : T(0);
    return {{r.value, vec3<T>{}, T(1), rms}, r.degenerate};
}

/// The rotation R minimising sum w_i |a_i - R b_i|^2: align_vectors_checked(a, b, weights,
/// n).value.rotation (see there for weights, the primary pair and degenerate input).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> align_vectors(const vec3<T>* a, const vec3<T>* b, const T* weights,
                                              std::size_t n) noexcept {
    return align_vectors_checked(a, b, weights, n).value.rotation;
}

/// The similarity (with_scale) or rigid transform dst ~ scale R src + translation with the least sum
/// of squared residuals, by Umeyama's method (see the header comment), and whether it is degenerate.
///   - n = 0: the identity (rotation identity, translation 0, scale 1, rms 0), degenerate; n = 1: the
///     translation dst - src, degenerate; collinear or coincident source points: degenerate, with the
///     rotation of the header comment; all source points equal (sigma_src = 0) with with_scale: scale 1;
///   - mirrored data give the best proper rotation (Umeyama's S = diag(1, 1, -1)), never a
///     reflection; scale is >= 0;
///   - NaN or infinite coordinates give all-NaN (rms and scale too), degenerate = false.
/// Precondition: src and dst are non-null when n > 0 (ROTA_ASSERT; with assertions off: all-NaN).
/// Two passes over the points (means, then covariance) and a third for rms; no allocation. Accuracy:
/// within the rounding of the centred sums (~n u |points|) amplified by the fit's conditioning (see
/// align_vectors); tests/transform/test_fit.cpp measures it against Eigen::umeyama in long double.
template <class T>
[[nodiscard]] ROTA_FUNC checked<rigid_fit<T>> umeyama_checked(const vec3<T>* src, const vec3<T>* dst, std::size_t n,
                                                              bool with_scale = false) noexcept {
    ROTA_ASSERT(n == 0 || (src != nullptr && dst != nullptr), "rota::umeyama: null array");
    if (n > 0 && (src == nullptr || dst == nullptr)) return {detail::nan_fit<T>(), false};
    if (n == 0) return {rigid_fit<T>{}, true};
    const T count = static_cast<T>(n);
    vec3<T> mean_src{}, mean_dst{};
    for (std::size_t i = 0; i < n; ++i) {
        mean_src += src[i];
        mean_dst += dst[i];
    }
    mean_src = mean_src / count;
    mean_dst = mean_dst / count;
    mat3<T> sigma = mat3<T>::zero();
    T variance = 0, magnitude = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const vec3<T> x = src[i] - mean_src, y = dst[i] - mean_dst;
        sigma += outer(y, x);
        variance += length_squared(x);
        magnitude += length(x) * length(y);
    }
    sigma = sigma / count;
    variance = variance / count;
    const checked<quat<T>> r = detail::best_rotation(sigma, T(3) * (count + T(8)) * epsilon<T> * (magnitude / count));
    if (!is_finite(r.value) || !detail::is_finite(variance)) return {detail::nan_fit<T>(), false};
    const mat3<T> rm = to_mat3(r.value);
    bool degenerate = r.degenerate || n == 1;
    T scale = T(1);
    if (with_scale) {
        if (variance > T(0)) {
            T trace_rs = 0;  // trace(R^T Sigma)
            for (std::size_t c = 0; c < 3; ++c) trace_rs += dot(rm.col[c], sigma.col[c]);
            scale = trace_rs / variance;
        } else {
            degenerate = true;
        }
    }
    const vec3<T> translation = mean_dst - scale * (rm * mean_src);
    T sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += length_squared(dst[i] - (scale * (rm * src[i]) + translation));
    return {{r.value, translation, scale, std::sqrt(sum / count)}, degenerate};
}

/// The transform of umeyama_checked without the flag: dst ~ scale R src + translation (with_scale =
/// false: scale 1, the rigid Kabsch fit); see umeyama_checked for degenerate input.
template <class T>
[[nodiscard]] ROTA_FUNC rigid_fit<T> umeyama(const vec3<T>* src, const vec3<T>* dst, std::size_t n,
                                             bool with_scale = false) noexcept {
    return umeyama_checked(src, dst, n, with_scale).value;
}

}  // namespace rota
