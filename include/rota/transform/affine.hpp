// SPDX-License-Identifier: MIT
// rota/transform/affine.hpp: 4x4 affine transforms. Builders (translation, scaling, trs,
// rotation_about), the lecture's cautions on the order of transformations and its exercises
// (rotation about a point, about a point set's barycenter, trs_inverse), and the decomposition of
// an affine matrix into meaningful factors (decompose_affine / compose_affine, after Shoemake and
// Duff). Interpolating two affine matrices is interpolate_affine (rota/interpolate/rigid.hpp).
//
// Conventions. Column vectors: M p transforms the point p, and in a product the matrix on the
// right is applied first (lecture, "Cautions with transformations order": "transformation
// matrices applied to coordinates from right to left"). So
//   translation(t) * to_mat4(q) = [R t; 0 1]     rotates first, then translates (= to_mat4(q, t)),
//   to_mat4(q) * translation(t) = [R R t; 0 1]   translates first, then rotates (about the origin),
// and trs(t, q, s) = translation(t) * to_mat4(q) * scaling(s) scales first. The builders of this
// layer are nouns that return a mat4 (docs/design.md, naming rule); the verb rotate(q, v)
// (core/quat.hpp) applies a rotation to a vector, transform_point / transform_vector
// (core/mat.hpp) apply a mat4.
// Storage is column-major with the translation in col[3] (mat.hpp), as GLM and OpenGL.
//
// decompose_affine(M) factors an affine M = [L t; 0 1] as
//   M = T(t) * (sign I) * R(rotation) * R(stretch_rotation) * diag(scale) * R(stretch_rotation)^T
// (Shoemake and Duff, "Matrix Animation and Polar Decomposition", Graphics Interface 92; Shoemake,
// "Polar Matrix Decomposition", Graphics Gems IV): t is the translation, L = sign R S the polar
// decomposition (polar.hpp, here through svd()), and S = U K U^T the stretch's eigen-decomposition.
// Where the reflection goes: a linear part with det L < 0 gets sign = -1, which is the central
// inversion -I (it commutes with everything) and leaves a proper rotation and non-negative scale
// factors. GLM's decompose negates all three scales instead (the same matrix: sign * scale), three.js
// negates sx, DirectXMath the largest axis, Eigen's computeRotationScaling puts it in S. The
// guarantee that matters is the round trip: compose_affine(decompose_affine(M)) == M to rounding.
// Shear is not a separate factor: it is the off-diagonal part of S, carried by stretch_rotation.
// Among the 24 equivalent (stretch_rotation, scale) pairs -- permutations and sign changes of the
// principal axes -- the one whose rotation is smallest is chosen (Shoemake's "snuggle"), so a pure
// scale gives stretch_rotation = identity and scale = the per-axis factors in x, y, z order; when
// two or three factors are equal (to 16 u of the largest), the free rotation within their eigenspace is chosen
// the same way.
//
// interpolate_affine(M1, M2, t) is the lecture's algorithm for the in-between of two affine
// transforms (translation lerp, polar split, stretch lerp, rotation slerp, rebuild; see its
// comment and docs/interpolation.md).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/matrix.hpp"
#include "polar.hpp"

namespace rota {

// ---- builders ------------------------------------------------------------------------------------

/// [I t; 0 1]: moves every point by t (directions are unchanged).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> translation(const vec3<T>& t) noexcept {
    return to_mat4(mat3<T>::identity(), t);
}

/// [diag(s) 0; 0 1]: scales x, y, z by s.x, s.y, s.z about the origin (negative factors mirror).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> scaling(const vec3<T>& s) noexcept {
    return to_mat4(mat3<T>::diagonal(s));
}
/// Uniform scaling by s.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> scaling(T s) noexcept {
    return scaling(vec3<T>{s, s, s});
}

/// T * R * S = translation(t) * to_mat4(r) * scaling(s): scale first, then rotate, then translate
/// (the usual "TRS" of scene graphs, glTF and Unity). Built directly: [R diag(s) t; 0 1].
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat4<T> trs(const vec3<T>& t, const mat3<T>& r, const vec3<T>& s) noexcept {
    return to_mat4(mat3<T>::from_cols(r.col[0] * s.x, r.col[1] * s.y, r.col[2] * s.z), t);
}
/// trs(t, to_mat3(r), s): any non-zero r stands for the rotation of r / |r|.
template <class T>
[[nodiscard]] ROTA_KERNEL mat4<T> trs(const vec3<T>& t, const quat<T>& r, const vec3<T>& s) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        mat4<T> m;
        detail::simd4::store_affine(&m, detail::rotation_columns(r), s, t);  // to_mat3(r)'s columns times s
        return m;
    }
#endif
    return trs(t, to_mat3(r), s);
}
/// trs(t, to_mat3(r), vec3{s, s, s}): uniform scale s.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> trs(const vec3<T>& t, const quat<T>& r, T s) noexcept {
    return trs(t, to_mat3(r), vec3<T>{s, s, s});
}
/// trs for a rotation quaternion that is already unit: trs(t, to_mat3_unit(r), s), without
/// to_mat3's division by |r|^2. Precondition: |r| = 1 (ROTA_ASSERT, as to_mat3_unit); with
/// assertions off, another r gives the lecture's formula evaluated on it. A NaN component
/// gives NaN in the elements that involve it.
template <class T>
[[nodiscard]] ROTA_KERNEL mat4<T> trs_unit(const vec3<T>& t, const quat<T>& r, const vec3<T>& s) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(r), "rota::trs_unit: r is not unit");
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        mat4<T> m;
        detail::simd4::store_affine(&m, detail::simd4::quat_to_columns_unit(&r), s, t);
        return m;
    }
#endif
    return trs(t, detail::scaled_rotation_matrix(r, T(2)), s);
}
/// trs_unit(t, r, vec3{s, s, s}): uniform scale s (|r| = 1, as trs_unit).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> trs_unit(const vec3<T>& t, const quat<T>& r, T s) noexcept {
    return trs_unit(t, r, vec3<T>{s, s, s});
}

// ---- the lecture's exercises ------------------------------------------------------------------------

/// (T R S)^-1 = S^-1 R^T T(-t) = [diag(1/s) R^T, -diag(1/s) R^T t; 0 1] in closed form (the
/// lecture's exercise: "express M^-1 with respect to s, R and t"), with the same arguments as trs.
/// R must be a rotation (not checked). A zero, non-finite or subnormal (1/s overflows) scale factor
/// makes the transform not invertible: the linear part and the translation are then all NaN and
/// the last row stays (0, 0, 0, 1), as affine_inverse (mat.hpp) does for any singular affine map.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> trs_inverse(const vec3<T>& t, const mat3<T>& r, const vec3<T>& s) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(r), "rota::trs_inverse: r is not a rotation");
    const vec3<T> inv{T(1) / s.x, T(1) / s.y, T(1) / s.z};
    const bool invertible = !detail::exactly_equal(s.x, T(0)) && !detail::exactly_equal(s.y, T(0)) &&
                            !detail::exactly_equal(s.z, T(0)) && detail::is_finite(s.x) && detail::is_finite(s.y) &&
                            detail::is_finite(s.z) && detail::is_finite(inv.x) && detail::is_finite(inv.y) &&
                            detail::is_finite(inv.z);
    if (!invertible) return to_mat4(detail::all_nan<mat3<T>>(), detail::all_nan<vec3<T>>());
    const mat3<T> linear = mat3<T>::from_rows(r.col[0] * inv.x, r.col[1] * inv.y, r.col[2] * inv.z);
    return to_mat4(linear, -(linear * t));
}
/// trs_inverse(t, to_mat3(r), s): the inverse of trs(t, r, s).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> trs_inverse(const vec3<T>& t, const quat<T>& r, const vec3<T>& s) noexcept {
    return trs_inverse(t, to_mat3(r), s);
}

/// T(p0) R T(-p0) = [R, p0 - R p0; 0 1]: the rotation R about the point p0 instead of the origin
/// (the lecture's exercise: "a rotation R applied around an arbitrary position p0"). p0 is fixed,
/// every other point turns around it. About a point set's barycenter (the lecture's mesh exercise):
/// rotation_about(r, barycenter(points, n)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> rotation_about(const mat3<T>& r, const vec3<T>& p0) noexcept {
    return to_mat4(r, p0 - r * p0);
}
/// rotation_about(to_mat3(q), p0).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> rotation_about(const quat<T>& q, const vec3<T>& p0) noexcept {
    return rotation_about(to_mat3(q), p0);
}

/// The normal, after the affine transform m, of a surface whose normal was n: normalize(cof(L) n)
/// with L = linear_part(m) (cof L = det(L) L^-T, columns l1 x l2, l2 x l0, l0 x l1: the transpose
/// of the inverse without the division, so it holds for a singular L of rank 2 too, and it flips
/// with the orientation where det L < 0, as the surface's winding does). A zero n, or one that L
/// collapses, gives the zero vector; NaN gives NaN. (GLM users write normalize(transpose(inverse(
/// mat3(m))) * n), which differs by the sign of det L and fails for singular L.)
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> transform_normal(const mat3<T>& linear, const vec3<T>& n) noexcept {
    return normalize(cofactor(linear) * n);
}
/// transform_normal(linear_part(m), n).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> transform_normal(const mat4<T>& m, const vec3<T>& n) noexcept {
    return transform_normal(linear_part(m), n);
}

/// The barycenter (1/n) sum p_i of n points; n = 0 gives the zero vector. Summed relative to the
/// first point, so a cloud far from the origin keeps the precision of its spread, not of its offset.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> barycenter(const vec3<T>* points, std::size_t n) noexcept {
    if (n == 0) return {};
    const vec3<T> origin = points[0];
    vec3<T> sum{};
    for (std::size_t i = 1; i < n; ++i) sum += points[i] - origin;
    return origin + sum / static_cast<T>(n);
}

/// out[i] = transform_point(m, in[i]) for i < n; `out` may be `in` (in place), other overlaps are
/// not allowed.
template <class T>
ROTA_FUNC constexpr void transform_points(const mat4<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) out[i] = transform_point(m, in[i]);
}

// ---- decomposition (Shoemake and Duff) ---------------------------------------------------------------

/// M = T(translation) * (sign I) * R(rotation) * R(stretch_rotation) * diag(scale) * R(stretch_rotation)^T
/// (see the header comment). rotation and stretch_rotation are unit quaternions with w >= 0, scale
/// is >= 0, sign is +-1. valid = false (and every other field NaN) when the input was refused.
template <class T>
struct affine_parts {
    vec3<T> translation{};            ///< t, the translation column of M / w (w = m(3, 3)).
    quat<T> rotation{};               ///< R, the rotation of the polar decomposition L = sign R S (unit, w >= 0).
    quat<T> stretch_rotation{};       ///< U, the principal axes of the stretch S = U K U^T (unit, w >= 0).
    vec3<T> scale{T(1), T(1), T(1)};  ///< K, the stretch factors along those axes (>= 0).
    T sign = T(1);                    ///< +1, or -1 when det L < 0 (sign I is then the central inversion -I).
    bool valid = true;                ///< False when the input was refused (every other field NaN).
};

namespace detail {

template <class T>
[[nodiscard]] ROTA_FUNC affine_parts<T> invalid_affine_parts() noexcept {
    return {all_nan<vec3<T>>(), all_nan<quat<T>>(), all_nan<quat<T>>(), all_nan<vec3<T>>(), nan<T>, false};
}

/// Shoemake's snuggle: among the signed permutations P (det +1) of the principal axes, the one that
/// makes V P the smallest rotation (largest trace); V' = V P, k' = P^T k. Column j of V P is
/// s_j v_{pi(j)}, so trace(V P) = sum_j s_j V(j, pi(j)).
template <class T>
ROTA_FUNC void snuggle_axes(mat3<T>& v, vec3<T>& k) noexcept {
    constexpr std::size_t perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
    std::size_t best = 0;
    T best_trace = -detail::infinity<T>;
    vec3<T> best_signs{T(1), T(1), T(1)};
    for (std::size_t p = 0; p < 6; ++p) {
        const T parity = p < 3 ? T(1) : T(-1);  // the first three are even permutations
        vec3<T> s{};
        T trace = T(0), product = parity;
        std::size_t weakest = 0;
        for (std::size_t j = 0; j < 3; ++j) {
            const T e = v(j, perms[p][j]);
            s[j] = e < T(0) ? T(-1) : T(1);
            trace += detail::abs(e);
            product *= s[j];
            if (detail::abs(e) < detail::abs(v(weakest, perms[p][weakest]))) weakest = j;
        }
        if (product < T(0)) {  // det P must be +1: flip the sign that costs least
            s[weakest] = -s[weakest];
            trace -= T(2) * detail::abs(v(weakest, perms[p][weakest]));
        }
        if (trace > best_trace) {
            best_trace = trace;
            best = p;
            best_signs = s;
        }
    }
    const mat3<T> v0 = v;
    const vec3<T> k0 = k;
    for (std::size_t j = 0; j < 3; ++j) {
        v.col[j] = v0.col[perms[best][j]] * best_signs[j];
        k[j] = k0[perms[best][j]];
    }
}

/// For equal factors k_i = k_j the stretch is the same for any rotation of columns i, j of V in
/// their plane: take the one that maximises trace(V), i.e. the smallest rotation.
template <class T>
ROTA_FUNC void snuggle_plane(mat3<T>& v, std::size_t i, std::size_t j) noexcept {
    const T a = v(i, i) + v(j, j), b = v(i, j) - v(j, i);
    const T r = std::sqrt(a * a + b * b);
    if (!(r > T(0))) return;
    const T c = a / r, s = b / r;
    const vec3<T> vi = v.col[i], vj = v.col[j];
    v.col[i] = vi * c + vj * s;
    v.col[j] = vj * c - vi * s;
}

}  // namespace detail

/// The Shoemake-Duff factors of an affine matrix (see the header comment and affine_parts).
/// Accepted input: a last row (0, 0, 0, w) with w finite and non-zero (w != 1 means the affine map
/// M / w, as in GLM; subnormal w included). Refused (valid = false, every other field NaN): a
/// projective last row (any of m(3, 0..2) non-zero), w = 0, NaN or infinite elements, and an M / w
/// whose elements or scale factors (singular values, up to 3 max|l_ij|) overflow. Every accepted
/// input gives finite parts. Singular linear parts are fine:
/// a zero scale factor gives scale 0 along that axis (GLM's decompose returns false there).
template <class T>
[[nodiscard]] ROTA_FUNC affine_parts<T> decompose_affine(const mat4<T>& m) noexcept {
    const T w = m(3, 3);
    if (!is_finite(m) || !detail::exactly_equal(m(3, 0), T(0)) || !detail::exactly_equal(m(3, 1), T(0)) ||
        !detail::exactly_equal(m(3, 2), T(0)) || detail::exactly_equal(w, T(0)))
        return detail::invalid_affine_parts<T>();
    // M / w element by element: one rounding each, and an overflow only where the map M / w itself
    // has no finite representation (M * (1 / w) overflows for every subnormal w).
    const mat4<T> a = detail::exactly_equal(w, T(1)) ? m : m / w;
    if (!is_finite(a)) return detail::invalid_affine_parts<T>();
    affine_parts<T> parts;
    parts.translation = translation_part(a);

    // L = U diag(s) V^T with U, V rotations and s3 carrying the sign of det L (polar.hpp): then
    // L = sign R S with R = U diag(sign, sign, 1) V^T and S = V diag(s1, s2, |s3|) V^T.
    const svd_result<T> d = svd(linear_part(a));
    parts.sign = d.singular_values.z < T(0) ? T(-1) : T(1);
    const mat3<T> r = mat3<T>::from_cols(d.u.col[0] * parts.sign, d.u.col[1] * parts.sign, d.u.col[2]) * transpose(d.v);
    parts.rotation = to_quat(r);

    mat3<T> v = d.v;
    vec3<T> k{d.singular_values.x, d.singular_values.y, detail::abs(d.singular_values.z)};
    detail::snuggle_axes(v, k);
    // Factors within 16 u of the largest count as equal (below the SVD's own error on them, 24 u):
    // snuggling such a pair rotates S by up to their difference, 16 u |L|.
    const T tol = T(8) * epsilon<T> * (k[0] > k[1] ? (k[0] > k[2] ? k[0] : k[2]) : (k[1] > k[2] ? k[1] : k[2]));
    const bool e01 = detail::abs(k[0] - k[1]) <= tol, e02 = detail::abs(k[0] - k[2]) <= tol,
               e12 = detail::abs(k[1] - k[2]) <= tol;
    if (e01 && e02 && e12) {
        v = mat3<T>::identity();  // S = k I: any frame; the identity
    } else if (e01) {
        detail::snuggle_plane(v, 0, 1);
    } else if (e02) {
        detail::snuggle_plane(v, 0, 2);
    } else if (e12) {
        detail::snuggle_plane(v, 1, 2);
    }
    parts.stretch_rotation = to_quat(v);
    parts.scale = k;
    if (!is_finite(k)) return detail::invalid_affine_parts<T>();  // a singular value beyond max
    return parts;
}

/// The matrix of the parts: T(translation) * (sign I) * R(rotation) * U diag(scale) U^T with
/// U = R(stretch_rotation), last row (0, 0, 0, 1). compose_affine(decompose_affine(M)) = M / w with
/// the translation exact (M / w rounded once) and the linear part L within 128 u |L|_F: the SVD's
/// backward error (24 u), the snuggling of near-equal factors (16 u), and the rotations' quaternion
/// round trips (to_quat and to_mat3, 8 u per element each: 28 u in the Frobenius norm), which enter
/// R once and S twice, plus the products (tests/verify measures it: docs/accuracy.md). Invalid parts
/// give all-NaN elements.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> compose_affine(const affine_parts<T>& parts) noexcept {
    if (!parts.valid) return detail::all_nan<mat4<T>>();
    const mat3<T> s = detail::symmetric_from_eigen(to_mat3(parts.stretch_rotation), parts.scale);
    return to_mat4(to_mat3(parts.rotation) * s * parts.sign, parts.translation);
}

}  // namespace rota
