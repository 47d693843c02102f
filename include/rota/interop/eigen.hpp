// SPDX-License-Identifier: MIT
// rota/interop/eigen.hpp: conversions between rota and Eigen (opt-in; needs Eigen 3.3 or later).
//
//   Eigen::Vector3d e = rota::to_eigen(v);        rota::vec3d v = rota::from_eigen(e);
//   Eigen::Quaterniond e = rota::to_eigen(q);     rota::quatd q = rota::from_eigen(e);
// Values are copied by named coefficient. Mind Eigen's quaternion constructor, which takes
// (w, x, y, z) while it stores (x, y, z, w): Eigen::Quaterniond(1, 0, 0, 0) is the identity,
// rota::quatd{1, 0, 0, 0} is a half-turn about x. These functions never use that constructor.
// Both libraries use column vectors and the Hamilton product, so a converted value means the same
// transform. Any Eigen storage order is accepted (coefficients are read with operator()).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"

namespace rota {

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
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 3, 3> to_eigen(const mat3<T>& m) noexcept {
    Eigen::Matrix<T, 3, 3> e;
    for (Eigen::Index c = 0; c < 3; ++c)
        for (Eigen::Index r = 0; r < 3; ++r) e(r, c) = m(std::size_t(r), std::size_t(c));
    return e;
}
template <class T>
[[nodiscard]] ROTA_FUNC Eigen::Matrix<T, 4, 4> to_eigen(const mat4<T>& m) noexcept {
    Eigen::Matrix<T, 4, 4> e;
    for (Eigen::Index c = 0; c < 4; ++c)
        for (Eigen::Index r = 0; r < 4; ++r) e(r, c) = m(std::size_t(r), std::size_t(c));
    return e;
}

template <class T, int Options, int MaxRows, int MaxCols>
[[nodiscard]] ROTA_FUNC vec2<T> from_eigen(const Eigen::Matrix<T, 2, 1, Options, MaxRows, MaxCols>& e) noexcept {
    return {e(0), e(1)};
}
template <class T, int Options, int MaxRows, int MaxCols>
[[nodiscard]] ROTA_FUNC vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1, Options, MaxRows, MaxCols>& e) noexcept {
    return {e(0), e(1), e(2)};
}
template <class T, int Options, int MaxRows, int MaxCols>
[[nodiscard]] ROTA_FUNC vec4<T> from_eigen(const Eigen::Matrix<T, 4, 1, Options, MaxRows, MaxCols>& e) noexcept {
    return {e(0), e(1), e(2), e(3)};
}
template <class Derived>
[[nodiscard]] ROTA_FUNC quat<typename Derived::Scalar> from_eigen(const Eigen::QuaternionBase<Derived>& e) noexcept {
    return {e.x(), e.y(), e.z(), e.w()};
}
template <class T, int Options, int MaxRows, int MaxCols>
[[nodiscard]] ROTA_FUNC mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3, Options, MaxRows, MaxCols>& e) noexcept {
    mat3<T> m;
    for (Eigen::Index c = 0; c < 3; ++c)
        for (Eigen::Index r = 0; r < 3; ++r) m(std::size_t(r), std::size_t(c)) = e(r, c);
    return m;
}
template <class T, int Options, int MaxRows, int MaxCols>
[[nodiscard]] ROTA_FUNC mat4<T> from_eigen(const Eigen::Matrix<T, 4, 4, Options, MaxRows, MaxCols>& e) noexcept {
    mat4<T> m;
    for (Eigen::Index c = 0; c < 4; ++c)
        for (Eigen::Index r = 0; r < 4; ++r) m(std::size_t(r), std::size_t(c)) = e(r, c);
    return m;
}
// Any Eigen::Transform (Isometry, Affine, AffineCompact, Projective) as its 4x4 matrix.
template <class T, int Mode, int Options>
[[nodiscard]] ROTA_FUNC mat4<T> from_eigen(const Eigen::Transform<T, 3, Mode, Options>& e) noexcept {
    const Eigen::Matrix<T, 4, 4> m = Eigen::Transform<T, 3, Eigen::Projective>(e).matrix();
    return from_eigen(m);
}

}  // namespace rota
