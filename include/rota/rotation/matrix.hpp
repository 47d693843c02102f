// SPDX-License-Identifier: MIT
// rota/rotation/matrix.hpp: rotation matrices and the quaternion <-> matrix correspondence, the
// rotations about the coordinate axes, and the angle between two rotation matrices.
//
// Rotations are active: rotation_x(a) turns vectors counter-clockwise about +x by a (looking down
// the axis toward the origin), the form of the lecture's gimbal-lock slide; to_mat3(rotation_x(a))
// is ((1, 0, 0), (0, cos a, -sin a), (0, sin a, cos a)). The lecture's first R_x and R_z slides,
// ((1, 0, 0), (0, cos a, sin a), (0, -sin a, cos a)) and its R_z twin, are the passive forms: they
// change the coordinates of a fixed vector into a frame turned by a, and equal the transposes;
// its R_y slide is active (docs/lecture.md). Like every rotation builder of rota these return a
// quaternion; to_mat3 gives the matrix. Column vectors, column-major storage (core/mat.hpp);
// quaternions as in core/quat.hpp.
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

/// The active rotation by `angle` about +x (y goes toward z): (sin(angle/2), 0, 0, cos(angle/2)).
/// NaN or infinite angles give NaN.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotation_x(T angle) noexcept {
    return {std::sin(angle / T(2)), T(0), T(0), std::cos(angle / T(2))};
}
/// The active rotation by `angle` about +y (z goes toward x).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotation_y(T angle) noexcept {
    return {T(0), std::sin(angle / T(2)), T(0), std::cos(angle / T(2))};
}
/// The active rotation by `angle` about +z (x goes toward y).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> rotation_z(T angle) noexcept {
    return {T(0), T(0), std::sin(angle / T(2)), std::cos(angle / T(2))};
}

namespace detail {
/// The lecture's matrix of q ("Correspondance quaternion to rotation matrix") with its factor 2
/// replaced by s: 2 for a unit q, 2 / |q|^2 (Shoemake) for any other.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat3<T> scaled_rotation_matrix(const quat<T>& q, T s) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            mat3<T> m;
            if (simd4::may_contract && exactly_equal(s, T(2))) {  // the unit forms (s is a constant after inlining)
                simd4::quat_to_mat3_unit_cross(&q, &m);           // to_mat4_unit's products
            } else {
                simd4::quat_to_mat3(&q, s, &m);  // the same products and sums in registers (issue 19)
            }
            return m;
        }
    }
#endif
    const T xs = q.x * s, ys = q.y * s, zs = q.z * s;
    const T wx = q.w * xs, wy = q.w * ys, wz = q.w * zs;
    const T xx = q.x * xs, xy = q.x * ys, xz = q.x * zs;
    const T yy = q.y * ys, yz = q.y * zs, zz = q.z * zs;
    return mat3<T>::from_rows({T(1) - (yy + zz), xy - wz, xz + wy},  //
                              {xy + wz, T(1) - (xx + zz), yz - wx},  //
                              {xz - wy, yz + wx, T(1) - (xx + yy)});
}
}  // namespace detail

// to_mat3 is always inline, with the rare cases out of line: one division, no call (issue 19).
namespace detail {
/// zero, tiny, huge or non-finite: normalize() handles each (zero stays zero: the identity)
template <class T>
[[nodiscard]] ROTA_NOINLINE mat3<T> to_mat3_rare(const quat<T>& q) noexcept {
    return scaled_rotation_matrix(normalize(q), T(2));
}
}  // namespace detail
#if ROTA_SIMD_PACKED4_FLOAT
namespace detail {
/// The columns of to_mat3(q) in registers, lane 3 = 0 (to_mat4, trs): both cases end in the same
/// registers, so the caller has one store path (two stores merged through general registers cost
/// 2x in g++).
[[nodiscard]] ROTA_KERNEL simd4::m3 rotation_columns(const quat<float>& q) noexcept {
    simd4::m3 c;
    if (simd4::quat_to_columns(&q, c)) return c;
    const mat3<float> r = to_mat3_rare(q);
    return simd4::load_mat3_columns(&r);
}
}  // namespace detail
#endif

/// The rotation matrix of q (docs/lecture.md, section 4, "The matrix of a unit quaternion"), with
/// the factor 2 replaced by 2 / |q|^2 (Shoemake) so that any non-zero q gives the rotation of q / |q|
/// and the result is orthonormal even when q has drifted off the unit sphere. The zero quaternion
/// gives the identity; NaN gives NaN. Tiny or huge q (|q|^2 below the smallest normal or above the
/// largest finite value) is normalized first.
template <class T>
[[nodiscard]] ROTA_KERNEL mat3<T> to_mat3(const quat<T>& q) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        // both cases end in the same registers, one store path (two made clang++ join them through
        // the stack, and a 32-byte load of two 16-byte stores is not forwarded: 2.4x slower)
        detail::simd4::m3_packed r;
        // where may_contract, to_mat4's products (the same bits under contraction)
        if (!(detail::simd4::may_contract ? detail::simd4::quat_to_mat3_cross(&q, r)
                                          : detail::simd4::quat_to_mat3_packed(&q, r))) {
            const mat3<T> rare = detail::to_mat3_rare(q);
            r = detail::simd4::load_packed(&rare);
        }
        mat3<T> m;
        detail::simd4::store_packed(&m, r);
        return m;
    }
#endif
    const T n2 = dot(q, q);
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>) return detail::scaled_rotation_matrix(q, T(2) / n2);
    return detail::to_mat3_rare(q);
}

/// to_mat3 for a quaternion that is already unit: the lecture's matrix with the factor 2 as it
/// stands, without to_mat3's division by |q|^2. Precondition: |q| = 1 (ROTA_ASSERT, within
/// 2 sqrt(epsilon)); with assertions off, another q gives the lecture's formula evaluated on it,
/// which is not orthonormal (its error grows like | |q|^2 - 1 |). NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> to_mat3_unit(const quat<T>& q) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q), "rota::to_mat3_unit: q is not unit");
    return detail::scaled_rotation_matrix(q, T(2));
}

/// The rigid transform that rotates by q, then translates by t: [R(q) t; 0 1].
template <class T>
[[nodiscard]] ROTA_KERNEL mat4<T> to_mat4(const quat<T>& q, const vec3<T>& translation = {}) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        mat4<T> m;
        detail::simd4::store_rigid(&m, detail::rotation_columns(q), translation);  // one store path (issue 19)
        return m;
    }
#endif
    return to_mat4(to_mat3(q), translation);
}

/// to_mat4 for a quaternion that is already unit: [to_mat3_unit(q) t; 0 1], without to_mat3's
/// division by |q|^2. Precondition: |q| = 1 (ROTA_ASSERT, as to_mat3_unit); with assertions off,
/// another q gives the lecture's formula evaluated on it, which is not orthonormal. A NaN
/// component gives NaN in the elements that involve it.
template <class T>
[[nodiscard]] ROTA_KERNEL mat4<T> to_mat4_unit(const quat<T>& q, const vec3<T>& translation = {}) noexcept {
    ROTA_ASSERT(detail::unit_or_not_finite(q), "rota::to_mat4_unit: q is not unit");
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        mat4<T> m;
        detail::simd4::store_rigid(&m, detail::simd4::quat_to_columns_unit(&q), translation);
        return m;
    }
#endif
    return to_mat4(detail::scaled_rotation_matrix(q, T(2)), translation);
}

// to_quat is branch-free (issue 19: the four-way branch mispredicted on random rotations): the case is chosen
// by selects, and the chosen case's 4 r^2 q' = (r^2, the three sums or differences) (r = 2 |the
// largest component|, q' = 2r q) is normalised by one square root and one division, with the sign
// that makes w >= 0. The rare inputs (non-finite, |q'|^2 out of range, w = 0) take the case-by-case
// form out of line, which gives the documented results.
namespace detail {
template <class T>
[[nodiscard]] ROTA_NOINLINE quat<T> to_quat_rare(const mat3<T>& m) noexcept {
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T trace = m00 + m11 + m22;
    quat<T> q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const T r = std::sqrt(T(1) + trace);  // 2|w|
        const T s = T(0.5) / r;
        q = {(m(2, 1) - m(1, 2)) * s, (m(0, 2) - m(2, 0)) * s, (m(1, 0) - m(0, 1)) * s, T(0.5) * r};
    } else if (m00 >= m11 && m00 >= m22) {
        const T r = std::sqrt(T(1) + m00 - m11 - m22);  // 2|x|
        const T s = T(0.5) / r;
        q = {T(0.5) * r, (m(0, 1) + m(1, 0)) * s, (m(0, 2) + m(2, 0)) * s, (m(2, 1) - m(1, 2)) * s};
    } else if (m11 >= m22) {
        const T r = std::sqrt(T(1) - m00 + m11 - m22);  // 2|y|
        const T s = T(0.5) / r;
        q = {(m(0, 1) + m(1, 0)) * s, T(0.5) * r, (m(1, 2) + m(2, 1)) * s, (m(0, 2) - m(2, 0)) * s};
    } else {
        const T r = std::sqrt(T(1) - m00 - m11 + m22);  // 2|z|
        const T s = T(0.5) / r;
        q = {(m(0, 2) + m(2, 0)) * s, (m(1, 2) + m(2, 1)) * s, T(0.5) * r, (m(1, 0) - m(0, 1)) * s};
    }
    return canonical(normalize(q));
}
}  // namespace detail

/// The unit quaternion of a rotation matrix, with w >= 0 (canonical). Shepperd's method
/// (J. Guidance and Control 1(3), 1978): the largest of 4w^2, 4x^2, 4y^2, 4z^2 is taken from the
/// trace or a diagonal element and the other three components from sums and differences of
/// off-diagonal pairs, so no case divides by a small number. (r = sqrt(1 + trace) alone loses all
/// precision near half-turns, where 1 + trace -> 0.) Precondition: R is a rotation, or a rotation
/// times a positive uniform scale (R^T R = c^2 I and det R > 0 to 2 sqrt(epsilon), checked by
/// ROTA_ASSERT); a slightly drifted one gives the quaternion of a nearby rotation (the result is
/// normalised). For a matrix with non-uniform scale or shear, take to_quat of its polar rotation
/// (polar.hpp). The zero matrix gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_KERNEL quat<T> to_quat(const mat3<T>& m) noexcept {
    ROTA_ASSERT(detail::scaled_rotation_or_not_finite(m), "rota::to_quat(R): R is not a rotation");
    const T m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2);
    const T trace = m00 + m11 + m22;
    const T d21 = m(2, 1) - m(1, 2), d02 = m(0, 2) - m(2, 0), d10 = m(1, 0) - m(0, 1);
    const T s01 = m(0, 1) + m(1, 0), s02 = m(0, 2) + m(2, 0), s12 = m(1, 2) + m(2, 1);
    // The same case tests as to_quat_rare, as selects: w, else x, else y, else z.
    const bool case_w = trace >= m00 && trace >= m11 && trace >= m22;
    const bool case_x = m00 >= m11 && m00 >= m22;
    const bool case_y = m11 >= m22;
    const T rw = T(1) + trace, rx = T(1) + m00 - m11 - m22, ry = T(1) - m00 + m11 - m22, rz = T(1) - m00 - m11 + m22;
    // q' per case: w (d21, d02, d10, rw), x (rx, s01, s02, d21), y (s01, ry, s12, d02), z (s02, s12, rz, d10).
    const quat<T> qz{s02, s12, rz, d10};
    const quat<T> qy{s01, ry, s12, d02};
    const quat<T> qx{rx, s01, s02, d21};
    const quat<T> qw{d21, d02, d10, rw};
    const quat<T> yz{case_y ? qy.x : qz.x, case_y ? qy.y : qz.y, case_y ? qy.z : qz.z, case_y ? qy.w : qz.w};
    const quat<T> xyz{case_x ? qx.x : yz.x, case_x ? qx.y : yz.y, case_x ? qx.z : yz.z, case_x ? qx.w : yz.w};
    const quat<T> q{case_w ? qw.x : xyz.x, case_w ? qw.y : xyz.y, case_w ? qw.z : xyz.z, case_w ? qw.w : xyz.w};
    const T n2 = dot(q, q);
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T> && !detail::exactly_equal(q.w, T(0))) {
        const T n = std::sqrt(n2);
        return detail::divide(q, q.w < T(0) ? -n : n);
    }
    return detail::to_quat_rare(m);
}

/// The angle in [0, pi] of the rotation taking R1 to R2 (geodesic distance on SO(3)):
/// for M = R1^T R2, atan2(|v|, trace M - 1) with v = (M21 - M12, M02 - M20, M10 - M01), since
/// |v| = 2 sin(theta) and trace - 1 = 2 cos(theta): accurate at every angle, unlike acos (the error
/// is a few epsilon, absolute, relative at small angles). Symmetric in R1, R2. R1 and R2 should be
/// rotations; for drifted ones the result is the angle of the nearby rotation M's antisymmetric
/// and trace parts describe. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T angle_between(const mat3<T>& r1, const mat3<T>& r2) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(r1) && detail::rotation_or_not_finite(r2),
                "rota::angle_between(R1, R2): R1 or R2 is not a rotation");
    const mat3<T> m = transpose(r1) * r2;
    const vec3<T> v{m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)};
    return std::atan2(length(v), trace(m) - T(1));
}

}  // namespace rota
