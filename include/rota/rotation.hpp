// SPDX-License-Identifier: MIT
// rota/rotation.hpp: rotation matrices and the quaternion <-> matrix correspondence.
//
// Rotations are active: rotation_x(a) turns vectors counter-clockwise about +x by a (looking down
// the axis toward the origin), the form of the lecture's gimbal-lock slide. The lecture's first
// R_x slide, ((1, 0, 0), (0, cos a, sin a), (0, -sin a, cos a)), is the passive form: it changes
// the coordinates of a fixed vector into a frame turned by a, and equals transpose(rotation_x(a)).
// Column vectors, column-major storage (see mat.hpp); quaternions as in quat.hpp.
#pragma once

#include <cmath>
#include <limits>

#include "mat.hpp"
#include "quat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

// The active rotation by `angle` about +x: y goes toward z.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> rotation_x(T angle) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    return mat3<T>::from_rows({1, 0, 0}, {0, c, -s}, {0, s, c});
}
// The active rotation by `angle` about +y: z goes toward x.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> rotation_y(T angle) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    return mat3<T>::from_rows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
}
// The active rotation by `angle` about +z: x goes toward y.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> rotation_z(T angle) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    return mat3<T>::from_rows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}

// The rotation matrix of q (lecture, "Correspondance quaternion to rotation matrix"), with the
// factor 2 replaced by 2 / |q|^2 (Shoemake) so that any non-zero q gives the rotation of q / |q|
// and the result is orthonormal even when q has drifted off the unit sphere. The zero quaternion
// gives the identity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> to_mat3(const quat<T>& q_in) noexcept {
    T n2 = dot(q_in, q_in);
    quat<T> q = q_in;
    if (!(n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max())) {
        q = normalize(q_in);  // zero, tiny, huge or non-finite: normalize() handles each
        n2 = T(1);
    }
    const T s = T(2) / n2;
    const T xs = q.x * s, ys = q.y * s, zs = q.z * s;
    const T wx = q.w * xs, wy = q.w * ys, wz = q.w * zs;
    const T xx = q.x * xs, xy = q.x * ys, xz = q.x * zs;
    const T yy = q.y * ys, yz = q.y * zs, zz = q.z * zs;
    return mat3<T>::from_rows({T(1) - (yy + zz), xy - wz, xz + wy},  //
                              {xy + wz, T(1) - (xx + zz), yz - wx},  //
                              {xz - wy, yz + wx, T(1) - (xx + yy)});
}

// The rigid transform that rotates by q, then translates by t: [R(q) t; 0 1].
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> to_mat4(const quat<T>& q, const vec3<T>& translation = {}) noexcept {
    return to_mat4(to_mat3(q), translation);
}

// The unit quaternion of a rotation matrix, with w >= 0 (canonical). Shepperd's method
// (J. Guidance and Control 1(3), 1978): the largest of 4w^2, 4x^2, 4y^2, 4z^2 is taken from the
// trace or a diagonal element and the other three components from sums and differences of
// off-diagonal pairs, so no branch divides by a small number. (The lecture's r = sqrt(1 + trace)
// alone loses all precision near half-turns, where 1 + trace -> 0.) R should be a rotation; a
// slightly drifted one gives the quaternion of a nearby rotation (the result is normalised). For
// a matrix with scale or shear, take to_quat of its polar rotation (polar.hpp).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> to_quat(const mat3<T>& m) noexcept {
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

// True when R^T R = I and det R = 1 within `tolerance` (each element of R^T R - I and det - 1).
// The default, 128 epsilon, accepts the rounding of any rota-built rotation and rejects anything
// visibly scaled, sheared or mirrored. A NaN or infinite element gives false.
template <class T>
[[nodiscard]] ROTA_FUNC bool is_rotation(const mat3<T>& r, T tolerance = T(128) * epsilon<T>) noexcept {
    return approx_equal(transpose(r) * r, mat3<T>::identity(), tolerance) &&
           detail::abs(determinant(r) - T(1)) <= tolerance;
}

// The angle in [0, pi] of the rotation taking R1 to R2 (geodesic distance on SO(3)):
// for M = R1^T R2, atan2(|v|, trace M - 1) with v = (M21 - M12, M02 - M20, M10 - M01), since
// |v| = 2 sin(theta) and trace - 1 = 2 cos(theta): accurate at every angle, unlike acos (the error
// is a few epsilon, absolute, relative at small angles). Symmetric in R1, R2. R1 and R2 should be
// rotations; for drifted ones the result is the angle of the nearby rotation M's antisymmetric
// and trace parts describe. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T angle_between(const mat3<T>& r1, const mat3<T>& r2) noexcept {
    const mat3<T> m = transpose(r1) * r2;
    const vec3<T> v{m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)};
    return std::atan2(length(v), trace(m) - T(1));
}

// The rotation obtained from R by Gram-Schmidt, in column order (the "re-orthonormalise a drifted
// rotation" step; the nearest rotation, the polar factor, is orthonormalize(R) in polar.hpp):
//   x = normalize(col 0);  y = normalize(col 1 - (x . col 1) x);  z = x cross y.
// The projection is applied twice ("twice is enough", Parlett; Giraud et al., Numer. Math. 101,
// 2005), so x and y are orthogonal to rounding even when col 1 is nearly parallel to col 0. The
// result is always a rotation (det +1): z comes from the cross product, so a mirrored input gets
// its third column flipped where glm::orthonormalize keeps det = -1. Column 0 keeps its direction
// (to rounding); the result is O(drift) away from R for a drifted rotation, but it is not the nearest
// rotation (it favours column 0).
// Degenerate input: a zero column 0 is taken as (1, 0, 0). When column 1 has no part
// perpendicular to x (zero, or parallel within 16 epsilon of its length), column 2 gives the
// frame instead: z = normalize(col 2 - (x . col 2) x), y = z cross x; when that is degenerate
// too, the identity's columns (0, 1, 0), then (0, 0, 1), take their place. So the zero matrix
// gives the identity, and so does diag(1, 0, 0). NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> orthonormalize_gram_schmidt(const mat3<T>& m) noexcept {
    vec3<T> x = normalize(m.col[0]);
    if (x == vec3<T>{}) x = {T(1), T(0), T(0)};
    // The part of c perpendicular to x, projected twice; zero when c is in span(x) within rounding.
    const auto perpendicular = [&x](const vec3<T>& c) {
        vec3<T> r = c - dot(x, c) * x;
        r = r - dot(x, r) * x;
        return detail::length_robust(r) <= T(16) * epsilon<T> * detail::length_robust(c) ? vec3<T>{} : normalize(r);
    };
    vec3<T> y = perpendicular(m.col[1]);
    if (y == vec3<T>{}) {
        vec3<T> z = perpendicular(m.col[2]);
        if (z == vec3<T>{}) {  // no usable column left: continue with the identity's
            y = perpendicular(vec3<T>{0, 1, 0});
            if (y == vec3<T>{}) z = perpendicular(vec3<T>{0, 0, 1});  // x = +-(0, 1, 0)
        }
        if (y == vec3<T>{}) y = cross(z, x);
    }
    return mat3<T>::from_cols(x, y, cross(x, y));
}

}  // namespace rota
