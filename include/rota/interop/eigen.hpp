// SPDX-License-Identifier: MIT
// rota/interop/eigen.hpp: conversions between rota and Eigen (opt-in; needs Eigen 3.3 or later).
//
//   Eigen::Vector3d e = rota::to_eigen(v);        rota::vec3d v = rota::from_eigen(e);
//   Eigen::Quaterniond e = rota::to_eigen(q);     rota::quatd q = rota::from_eigen(e);
// Values are copied by named coefficient. Mind Eigen's quaternion constructor, which takes
// (w, x, y, z) while it stores (x, y, z, w): Eigen::Quaterniond(1, 0, 0, 0) is the identity,
// rota::quatd{1, 0, 0, 0} is a half-turn about x. These functions never use that constructor.
// Both libraries use column vectors and the Hamilton product, so a converted value means the same
// transform. Any Eigen storage order is accepted (coefficients are read with operator()), and
// from_eigen takes blocks, maps and expressions as well as matrices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <type_traits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"

namespace rota {

/// \name rota vectors and quaternions to Eigen
///@{

/// The same value as an Eigen column vector (Matrix<T, N, 1>) or Eigen::Quaternion<T>, copied field
/// by field (quaternion x, y, z, w by name).
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 2, 1> to_eigen(const vec2<T>& v) noexcept {
    return Eigen::Matrix<T, 2, 1>(v.x, v.y);
}
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 3, 1> to_eigen(const vec3<T>& v) noexcept {
    return Eigen::Matrix<T, 3, 1>(v.x, v.y, v.z);
}
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 4, 1> to_eigen(const vec4<T>& v) noexcept {
    return Eigen::Matrix<T, 4, 1>(v.x, v.y, v.z, v.w);
}
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Quaternion<T> to_eigen(const quat<T>& q) noexcept {
    Eigen::Quaternion<T> e;
    e.x() = q.x;
    e.y() = q.y;
    e.z() = q.z;
    e.w() = q.w;
    return e;
}
///@}
namespace detail {
/// The N x N Eigen matrix of a mat3 or mat4, element by element.
template <int N, class M>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<typename M::value_type, N, N> to_eigen_square(const M& m) noexcept {
    Eigen::Matrix<typename M::value_type, N, N> e;
    for (Eigen::Index c = 0; c < N; ++c)
        for (Eigen::Index r = 0; r < N; ++r) e(r, c) = m(std::size_t(r), std::size_t(c));
    return e;
}
}  // namespace detail
/// \name rota matrices to Eigen
///@{

/// The same matrix as an Eigen::Matrix<T, N, N> (column-major), element by element.
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 3, 3> to_eigen(const mat3<T>& m) noexcept {
    return detail::to_eigen_square<3>(m);
}
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 4, 4> to_eigen(const mat4<T>& m) noexcept {
    return detail::to_eigen_square<4>(m);
}
///@}

/// The same rotation as a rota quat, copied field by field (x, y, z, w by name).
template <class Derived>
[[nodiscard]] ROTA_FUNC quat<typename Derived::Scalar> from_eigen(const Eigen::QuaternionBase<Derived>& e) noexcept {
    return {e.x(), e.y(), e.z(), e.w()};
}
/// Any fixed-size Eigen vector or matrix expression: a Matrix, a Map, a block (m.block<3, 3>(0, 0),
/// m.col(3).head<3>(), v.transpose()) or an expression (a + b, 2 * v, A * B), evaluated once. A 2-,
/// 3- or 4-vector (column or row) gives vec2/3/4, a 3x3 or 4x4 matrix mat3/mat4, element by element
/// (any storage order). Other sizes, and sizes known only at run time (VectorXd, MatrixXd, a
/// block(i, j, 3, 3)), do not compile: give the block its size as template arguments.
template <class Derived>
[[nodiscard]] ROTA_FUNC auto from_eigen(const Eigen::MatrixBase<Derived>& e) noexcept {
    using T = typename Derived::Scalar;
    constexpr int rows = Derived::RowsAtCompileTime, cols = Derived::ColsAtCompileTime;
    constexpr bool vector = (rows == 1 || cols == 1) && rows * cols >= 2 && rows * cols <= 4;
    static_assert(rows != Eigen::Dynamic && cols != Eigen::Dynamic,
                  "rota::from_eigen: the size must be known at compile time (block<3, 3>(i, j), head<3>())");
    static_assert(vector || (rows == cols && (rows == 3 || rows == 4)),
                  "rota::from_eigen: a 2-, 3- or 4-vector, or a 3x3 or 4x4 matrix");
    const typename Derived::PlainObject p = e;  // evaluates an expression once; copies a block
    if constexpr (vector && rows * cols == 2) {
        return vec2<T>{p(0), p(1)};
    } else if constexpr (vector && rows * cols == 3) {
        return vec3<T>{p(0), p(1), p(2)};
    } else if constexpr (vector) {
        return vec4<T>{p(0), p(1), p(2), p(3)};
    } else {
        std::conditional_t<rows == 3, mat3<T>, mat4<T>> m;
        for (Eigen::Index c = 0; c < cols; ++c)
            for (Eigen::Index r = 0; r < rows; ++r) m(std::size_t(r), std::size_t(c)) = p(r, c);
        return m;
    }
}
/// Any Eigen::Transform (Isometry, Affine, AffineCompact, Projective) as its 4x4 matrix.
template <class T, int Mode, int Options>
[[nodiscard]] ROTA_FUNC mat4<T> from_eigen(const Eigen::Transform<T, 3, Mode, Options>& e) noexcept {
    const Eigen::Matrix<T, 4, 4> m = Eigen::Transform<T, 3, Eigen::Projective>(e).matrix();
    return from_eigen(m);
}

}  // namespace rota
