// SPDX-License-Identifier: MIT
// rota/core/mat2.hpp: mat2, the 2x2 matrix of 2-D linear maps, and 2-D homogeneous transforms as
// mat3 (the 2-D counterparts of mat3 and of mat4's affine transforms, for vec2).
//
// The same conventions as mat3 and mat4 (mat.hpp): column vectors (v' = M v), column-major storage
// (`m.col[c]`, element `m(r, c)` = row r, column c, the layout of glm::mat2), the identity by
// default, and the shared algebra of mat.hpp (+, -, scalar and matrix products, M * v, transpose,
// trace, frobenius_norm, lerp, approx_equal, is_finite, cast, row). A 2-D affine transform is the
// mat3 [L t; 0 0 1]: to_mat3(L, t) builds it, transform_point / transform_vector apply it (the
// matrices GLM's gtx/matrix_transform_2d builds; docs/engine.md, "2-D"). 2-D rotations
// (to_mat2(angle), angle(R), rotate(angle, v)) are in rotation/rotation2d.hpp.
#pragma once

#include <cstddef>
#include <type_traits>

#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

/// A 2x2 matrix of float, double or long double, column-major like mat3 and mat4 (col[c][r]); the
/// identity by default.
template <class T>
struct mat2 {
    static_assert(std::is_floating_point_v<T>, "rota::mat2<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The column type vec2<T>.
    using column_type = vec2<T>;
    /// The number of rows and columns, 2.
    static constexpr std::size_t dimension = 2;

    /// The two columns (identity by default).
    vec2<T> col[2]{{T(1), T(0)}, {T(0), T(1)}};

    /// Element in row r, column c (both < 2).
    [[nodiscard]] ROTA_FUNC constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return col[c][r]; }
    /// \copydoc operator()(std::size_t, std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept {
        return col[c][r];
    }

    /// The identity matrix.
    [[nodiscard]] static ROTA_FUNC constexpr mat2 identity() noexcept { return {}; }
    /// The zero matrix.
    [[nodiscard]] static ROTA_FUNC constexpr mat2 zero() noexcept { return diagonal({}); }
    /// The diagonal matrix diag(d.x, d.y).
    [[nodiscard]] static ROTA_FUNC constexpr mat2 diagonal(const vec2<T>& d) noexcept {
        return {{{d.x, T(0)}, {T(0), d.y}}};
    }
    /// The matrix with columns c0, c1.
    [[nodiscard]] static ROTA_FUNC constexpr mat2 from_cols(const vec2<T>& c0, const vec2<T>& c1) noexcept {
        return {{c0, c1}};
    }
    /// The matrix with rows r0, r1.
    [[nodiscard]] static ROTA_FUNC constexpr mat2 from_rows(const vec2<T>& r0, const vec2<T>& r1) noexcept {
        return {{{r0.x, r1.x}, {r0.y, r1.y}}};
    }
};

/// \name 2x2 matrix aliases
///@{

/// mat2 of float (f) and double (d).
using mat2f = mat2<float>;
using mat2d = mat2<double>;
///@}

namespace detail {
/// mat2 takes part in mat.hpp's matrix algebra.
template <class T>
struct is_matrix<mat2<T>> : std::true_type {};
}  // namespace detail

/// det = m00 m11 - m01 m10. Within 2u (|m00 m11| + |m01 m10|) of the exact value (u = epsilon / 2):
/// absolute, so it cancels for nearly singular matrices, as every 2x2 determinant without FMA does.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T determinant(const mat2<T>& m) noexcept {
    return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
}

/// The adjugate det(M) M^-1 = ((m11, -m01), (-m10, m00)), defined for singular M too.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat2<T> adjugate(const mat2<T>& m) noexcept {
    return mat2<T>::from_rows({m(1, 1), -m(0, 1)}, {-m(1, 0), m(0, 0)});
}

/// M^-1 = adjugate(M) / det(M) (Cramer's rule). A singular matrix (det = 0) or one with non-finite
/// elements gives all-NaN elements, as inverse(mat3) does.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat2<T> inverse(const mat2<T>& m) noexcept {
    const T det = determinant(m);
    if (detail::exactly_equal(det, T(0)) || !detail::is_finite(det)) return detail::all_nan<mat2<T>>();
    return adjugate(m) / det;
}

/// The outer product a b^T.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat2<T> outer(const vec2<T>& a, const vec2<T>& b) noexcept {
    return mat2<T>::from_cols(a * b.x, a * b.y);
}

// ---- 2-D homogeneous transforms (mat3) -------------------------------------------------------------

/// The 2-D affine transform [L t; 0 0 1] with linear part `linear` and translation `translation`
/// (the 2-D twin of to_mat4(mat3, vec3)). glm::translate(m, t) of gtx/matrix_transform_2d is
/// m * to_mat3(mat2<T>::identity(), t), glm::scale(m, s) is m * to_mat3(mat2<T>::diagonal(s)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> to_mat3(const mat2<T>& linear, const vec2<T>& translation = {}) noexcept {
    return mat3<T>::from_cols({linear.col[0].x, linear.col[0].y, T(0)}, {linear.col[1].x, linear.col[1].y, T(0)},
                              {translation.x, translation.y, T(1)});
}

/// The upper-left 2x2 block of a 2-D homogeneous transform [L t; 0 0 1]: its linear part L (the 2-D
/// twin of linear_part(mat4)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat2<T> linear_part(const mat3<T>& m) noexcept {
    return mat2<T>::from_cols({m(0, 0), m(1, 0)}, {m(0, 1), m(1, 1)});
}
/// The last column's x, y: the translation t of a 2-D homogeneous transform [L t; 0 0 1].
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> translation_part(const mat3<T>& m) noexcept {
    return {m(0, 2), m(1, 2)};
}

/// M * (p, 1) without the last row: a 2-D point moved by a 2-D affine transform (the last row of M
/// is assumed to be (0, 0, 1) and is not read).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> transform_point(const mat3<T>& m, const vec2<T>& p) noexcept {
    return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2)};
}
/// M * (v, 0): a 2-D direction, which the translation does not move.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> transform_vector(const mat3<T>& m, const vec2<T>& v) noexcept {
    return {m(0, 0) * v.x + m(0, 1) * v.y, m(1, 0) * v.x + m(1, 1) * v.y};
}

}  // namespace rota
