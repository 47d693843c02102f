// SPDX-License-Identifier: MIT
// rota/rotation/rotation2d.hpp: rotations of the plane: the rotation matrix of an angle, the angle of
// a matrix (of its nearest rotation), rotating a vec2, and the angle between two 2-D rotations.
//
// Conventions: active rotations of column vectors (v' = R v), counter-clockwise for a positive
// angle in a y-up plane (x turns toward y), radians; R(a) = ((cos a, -sin a), (sin a, cos a)), the
// 2-D block of to_mat3(rotation_z(a)) and the matrix of glm::rotate(mat3, a) in GLM's
// gtx/matrix_transform_2d (which works on homogeneous mat3: here to_mat3(to_mat2(a)), core/mat2.hpp).
// A 2-D rotation is its angle (there is no quaternion of the plane): to_mat2(angle) converts, and
// composing rotations adds angles (wrap_angle, core/scalar.hpp, brings a sum back to (-pi, pi]).
#pragma once

#include <cmath>

#include "../core/mat.hpp"
#include "../core/mat2.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

/// The rotation matrix by `angle`: ((cos a, -sin a), (sin a, cos a)). NaN or infinite angles give NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat2<T> to_mat2(T angle) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    return mat2<T>::from_rows({c, -s}, {s, c});
}

/// The angle in (-pi, pi] of the rotation nearest to m (in the Frobenius norm, among det +1
/// rotations): atan2(m10 - m01, m00 + m11). For a rotation matrix R(a) it is a (wrapped), to a few
/// ulps at every angle; for any other m it is the angle of m's polar rotation factor when det m > 0
/// (the 2-D polar decomposition in closed form: maximising trace(R^T m) = cos a (m00 + m11) +
/// sin a (m10 - m01) over a, Shoemake and Duff, "Matrix Animation and Polar Decomposition", 1992,
/// restricted to the plane), and of the nearest rotation of det +1 also when det m <= 0. When
/// m00 + m11 = m10 - m01 = 0 every rotation is equally near (the zero matrix, every reflection
/// ((a, b), (b, -a))): the result is 0. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T angle(const mat2<T>& m) noexcept {
    return std::atan2(m(1, 0) - m(0, 1), m(0, 0) + m(1, 1));
}

/// The rotation nearest to m: to_mat2(angle(m)) (see angle(mat2)); a drifted 2-D rotation comes back
/// to an exact one without favouring either column. The 2-D twin of orthonormalize(mat3)
/// (transform/polar.hpp). NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat2<T> orthonormalize(const mat2<T>& m) noexcept {
    return to_mat2(angle(m));
}

/// v rotated by `angle`: (cos a v.x - sin a v.y, sin a v.x + cos a v.y). Each component is within
/// 2 epsilon |v| of the exact value. NaN or infinite angles give NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec2<T> rotate(T angle, const vec2<T>& v) noexcept {
    const T c = std::cos(angle), s = std::sin(angle);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
}

namespace detail {
// is_rotation and rotation_or_not_finite (core/mat.hpp) accept 2-D rotations too.
template <class T>
struct is_rotation_matrix<mat2<T>> : std::true_type {};
}  // namespace detail

/// The angle in [0, pi] of the rotation taking R1 to R2: |angle(R1^T R2)|, accurate at every angle
/// (atan2 of the sine and cosine parts of R1^T R2). Symmetric in R1, R2. Precondition: R1 and R2 are
/// rotations (ROTA_ASSERT, 2 sqrt(epsilon)); with assertions off other matrices give
/// |angle(R1^T R2)| as computed. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T angle_between(const mat2<T>& r1, const mat2<T>& r2) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(r1) && detail::rotation_or_not_finite(r2),
                "rota::angle_between(R1, R2): R1 or R2 is not a 2-D rotation");
    return detail::abs(angle(transpose(r1) * r2));
}

}  // namespace rota
