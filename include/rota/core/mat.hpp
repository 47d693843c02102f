// SPDX-License-Identifier: MIT
// rota/core/mat.hpp: mat3 and mat4, column-major, for column vectors (v' = M * v).
//
// Storage is the same as glm::mat3 / glm::mat4 and OpenGL uniforms: `m.col[c]` is column c and
// `m(r, c)` is the element in row r, column c. Matrices start as the identity:
//   mat3f m;                                        // identity
//   auto r = mat3f::from_rows({0, -1, 0}, {1, 0, 0}, {0, 0, 1});   // written as on paper
//   auto s = mat3f::from_cols(x_axis, y_axis, z_axis);
// Brace-initialising the columns directly needs two levels: mat3f{{c0, c1, c2}}.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "../detail/simd_core.hpp"
#include "vec.hpp"

namespace rota {

/// A 3x3 matrix of float, double or long double, stored as three columns; the identity by default.
template <class T>
struct mat3 {
    static_assert(std::is_floating_point_v<T>, "rota::mat3<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The type of a column (and of a row), vec3<T>.
    using column_type = vec3<T>;
    /// The number of rows and of columns, 3.
    static constexpr std::size_t dimension = 3;

    /// The columns: col[c] is column c, col[c][r] the element in row r (the identity by default).
    vec3<T> col[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};

    /// Element in row r, column c (both < 3).
    [[nodiscard]] ROTA_FUNC constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return col[c][r]; }
    /// \copydoc operator()(std::size_t, std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept {
        return col[c][r];
    }

    /// The identity matrix (the same as mat3{}).
    [[nodiscard]] static ROTA_FUNC constexpr mat3 identity() noexcept { return {}; }
    /// The matrix with all elements 0.
    [[nodiscard]] static ROTA_FUNC constexpr mat3 zero() noexcept { return diagonal({}); }
    /// The diagonal matrix with d.x, d.y, d.z on the diagonal and 0 elsewhere.
    [[nodiscard]] static ROTA_FUNC constexpr mat3 diagonal(const vec3<T>& d) noexcept {
        return {{{d.x, T(0), T(0)}, {T(0), d.y, T(0)}, {T(0), T(0), d.z}}};
    }
    /// The matrix with columns c0, c1, c2.
    [[nodiscard]] static ROTA_FUNC constexpr mat3 from_cols(const vec3<T>& c0, const vec3<T>& c1,
                                                            const vec3<T>& c2) noexcept {
        return {{c0, c1, c2}};
    }
    /// The matrix with rows r0, r1, r2 (as written on paper).
    [[nodiscard]] static ROTA_FUNC constexpr mat3 from_rows(const vec3<T>& r0, const vec3<T>& r1,
                                                            const vec3<T>& r2) noexcept {
        return {{{r0.x, r1.x, r2.x}, {r0.y, r1.y, r2.y}, {r0.z, r1.z, r2.z}}};
    }
};

/// A 4x4 matrix of float, double or long double, stored as four columns; the identity by default.
template <class T>
struct mat4 {
    static_assert(std::is_floating_point_v<T>, "rota::mat4<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The type of a column (and of a row), vec4<T>.
    using column_type = vec4<T>;
    /// The number of rows and of columns, 4.
    static constexpr std::size_t dimension = 4;

    /// The columns: col[c] is column c, col[c][r] the element in row r (the identity by default).
    vec4<T> col[4]{
        {T(1), T(0), T(0), T(0)}, {T(0), T(1), T(0), T(0)}, {T(0), T(0), T(1), T(0)}, {T(0), T(0), T(0), T(1)}};

    /// Element in row r, column c (both < 4).
    [[nodiscard]] ROTA_FUNC constexpr T& operator()(std::size_t r, std::size_t c) noexcept { return col[c][r]; }
    /// \copydoc operator()(std::size_t, std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator()(std::size_t r, std::size_t c) const noexcept {
        return col[c][r];
    }

    /// The identity matrix (the same as mat4{}).
    [[nodiscard]] static ROTA_FUNC constexpr mat4 identity() noexcept { return {}; }
    /// The matrix with all elements 0.
    [[nodiscard]] static ROTA_FUNC constexpr mat4 zero() noexcept { return diagonal({}); }
    /// The diagonal matrix with d.x, d.y, d.z, d.w on the diagonal and 0 elsewhere.
    [[nodiscard]] static ROTA_FUNC constexpr mat4 diagonal(const vec4<T>& d) noexcept {
        return {{{d.x, T(0), T(0), T(0)}, {T(0), d.y, T(0), T(0)}, {T(0), T(0), d.z, T(0)}, {T(0), T(0), T(0), d.w}}};
    }
    /// The matrix with columns c0, c1, c2, c3.
    [[nodiscard]] static ROTA_FUNC constexpr mat4 from_cols(const vec4<T>& c0, const vec4<T>& c1, const vec4<T>& c2,
                                                            const vec4<T>& c3) noexcept {
        return {{c0, c1, c2, c3}};
    }
    /// The matrix with rows r0, r1, r2, r3 (as written on paper).
    [[nodiscard]] static ROTA_FUNC constexpr mat4 from_rows(const vec4<T>& r0, const vec4<T>& r1, const vec4<T>& r2,
                                                            const vec4<T>& r3) noexcept {
        return {
            {{r0.x, r1.x, r2.x, r3.x}, {r0.y, r1.y, r2.y, r3.y}, {r0.z, r1.z, r2.z, r3.z}, {r0.w, r1.w, r2.w, r3.w}}};
    }
};

/// \name Matrix aliases
///@{

/// mat3 and mat4 of float (f) and double (d).
using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat4f = mat4<float>;
using mat4d = mat4<double>;
///@}

namespace detail {

template <class M>
struct is_matrix : std::false_type {};
template <class T>
struct is_matrix<mat3<T>> : std::true_type {};
template <class T>
struct is_matrix<mat4<T>> : std::true_type {};
template <class M>
using enable_if_matrix = std::enable_if_t<is_matrix<M>::value, int>;

template <class M, class F, std::size_t... C>
[[nodiscard]] ROTA_FUNC constexpr M map_columns(const M& a, F f, std::index_sequence<C...>) noexcept {
    return M{{f(a.col[C])...}};
}
template <class M, class F, std::size_t... C>
[[nodiscard]] ROTA_FUNC constexpr M zip_columns(const M& a, const M& b, F f, std::index_sequence<C...>) noexcept {
    return M{{f(a.col[C], b.col[C])...}};
}
template <class M, class F>
[[nodiscard]] ROTA_FUNC constexpr M map_columns(const M& a, F f) noexcept {
    return map_columns(a, f, indices<M>{});
}
template <class M, class F>
[[nodiscard]] ROTA_FUNC constexpr M zip_columns(const M& a, const M& b, F f) noexcept {
    return zip_columns(a, b, f, indices<M>{});
}
template <class U, class M, std::size_t... C>
[[nodiscard]] ROTA_FUNC constexpr typename rebind<M, U>::type cast_columns(const M& a,
                                                                           std::index_sequence<C...>) noexcept {
    return {{rota::cast<U>(a.col[C])...}};
}

/// The all-NaN matrix (vec.hpp's all_nan for vectors and quaternions).
template <class M, enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M all_nan() noexcept {
    return map_columns(M{}, [](const auto&) { return all_nan<typename M::column_type>(); });
}

}  // namespace detail

// ---- matrix algebra (mat3 and mat4) --------------------------------------------------------------

/// \name Matrix-space arithmetic
///@{

/// Element-wise sum, difference, negation, product with a scalar and division by a scalar (s = 0 gives
/// infinite or NaN elements), for mat3 and mat4.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator+(const M& a, const M& b) noexcept {
    return detail::zip_columns(a, b, [](const auto& p, const auto& q) { return p + q; });
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator-(const M& a, const M& b) noexcept {
    return detail::zip_columns(a, b, [](const auto& p, const auto& q) { return p - q; });
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator-(const M& a) noexcept {
    return detail::map_columns(a, [](const auto& p) { return -p; });
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator*(const M& a, typename M::value_type s) noexcept {
    return detail::map_columns(a, [s](const auto& p) { return p * s; });
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator*(typename M::value_type s, const M& a) noexcept {
    return detail::map_columns(a, [s](const auto& p) { return s * p; });
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M operator/(const M& a, typename M::value_type s) noexcept {
    return detail::map_columns(a, [s](const auto& p) { return p / s; });
}
///@}

namespace detail {
/// The products written out component by component, always inline (ROTA_KERNEL): g++ -O2 left the
/// generic column loops above as calls, several per mat4 product (issue 19). Each component is the
/// column sum col[0] v.x + col[1] v.y + ... evaluated left to right, GLM's order, in every form:
/// mat3f and mat4f go through one 16-byte register per column where the build has vector
/// extensions (detail/simd_core.hpp), with the same bits.
/// Component R of m v, for mat3 and mat4.
template <std::size_t R, class M, std::size_t... C>
[[nodiscard]] ROTA_KERNEL constexpr typename M::value_type row_times(const M& m, const typename M::column_type& v,
                                                                     std::index_sequence<C...>) noexcept {
    return (... + (component<R>(m.col[C]) * component<C>(v)));
}
template <class M, std::size_t... R>
[[nodiscard]] ROTA_KERNEL constexpr typename M::column_type times(const M& m, const typename M::column_type& v,
                                                                  std::index_sequence<R...>) noexcept {
    return {row_times<R>(m, v, indices<M>{})...};
}
/// Any other matrix type (mat2): the column sum as a fold of column operations, in the same order,
/// and the product column by column through it. Not written out: clang contracts a written-out sum
/// into FMAs and the fold not, so mat2's results would change (and through g++'s inlining, others).
template <class M, std::size_t... C>
[[nodiscard]] ROTA_KERNEL constexpr typename M::column_type column_times(const M& m, const typename M::column_type& v,
                                                                         std::index_sequence<C...>) noexcept {
    return (... + (m.col[C] * get<C>(v)));
}
/// The scalar form, also for a matrix just computed in registers (the register form reads memory).
template <class M>
[[nodiscard]] ROTA_KERNEL constexpr typename M::column_type mat_times_scalar(
    const M& m, const typename M::column_type& v) noexcept {
    if constexpr (M::dimension == 3 || M::dimension == 4)
        return times(m, v, indices<M>{});
    else
        return column_times(m, v, indices<M>{});
}
template <class M, std::size_t... C>
[[nodiscard]] ROTA_KERNEL constexpr M mat_product_scalar(const M& a, const M& b, std::index_sequence<C...>) noexcept {
    return {{mat_times_scalar(a, b.col[C])...}};
}
/// True for the float mat3 and mat4 of a build with the register forms (ROTA_SIMD_PACKED4_FLOAT).
template <class M>
inline constexpr bool has_register_form = ROTA_SIMD_PACKED4_FLOAT != 0 &&
                                          std::is_same_v<typename M::value_type, float> &&
                                          (M::dimension == 3 || M::dimension == 4);
/// r = a * b, b a column or a matrix, through the register form, outside constant evaluation;
/// false, with r untouched, where M has none.
template <class M, class B, class R>
[[nodiscard]] ROTA_KERNEL constexpr bool register_product(const M& a, const B& b, R& r) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (has_register_form<M>) {
        if (!__builtin_is_constant_evaluated()) {
            if constexpr (std::is_same_v<B, M> && M::dimension == 3)
                simd4::mat3_product(&a, b, &r);
            else if constexpr (std::is_same_v<B, M>)
                simd4::mat4_product(&a, &b, &r);
            else if constexpr (M::dimension == 3)
                simd4::mat3_times(&a, b, &r);
            else
                simd4::mat4_times(&a, &b, &r);
            return true;
        }
    }
#else
    static_cast<void>(a), static_cast<void>(b), static_cast<void>(r);
#endif
    return false;
}

template <class M>
[[nodiscard]] ROTA_KERNEL constexpr typename M::column_type mat_times(const M& m,
                                                                      const typename M::column_type& v) noexcept {
    if constexpr (has_register_form<M>) {
        typename M::column_type r;
        if (register_product(m, v, r)) return r;
    }
    return mat_times_scalar(m, v);
}
template <class M>
[[nodiscard]] ROTA_KERNEL constexpr M mat_product(const M& a, const M& b) noexcept {
    if constexpr (has_register_form<M>) {
        M r;
        if (register_product(a, b, r)) return r;
    }
    if constexpr (M::dimension == 3 || M::dimension == 4)
        return mat_product_scalar(a, b, indices<M>{});
    else
        return map_columns(b, [&a](const auto& column) { return mat_times(a, column); });
}
}  // namespace detail

/// Matrix times column vector.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_KERNEL constexpr typename M::column_type operator*(const M& m,
                                                                      const typename M::column_type& v) noexcept {
    return detail::mat_times(m, v);
}
/// Matrix product: (a * b) * v == a * (b * v); b is applied first.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_KERNEL constexpr M operator*(const M& a, const M& b) noexcept {
    return detail::mat_product(a, b);
}

/// \name Compound assignment (element-wise)
///@{

/// a = a + b, a = a - b, a = a * s; returns a.
template <class M, detail::enable_if_matrix<M> = 0>
ROTA_FUNC constexpr M& operator+=(M& a, const M& b) noexcept {
    return a = a + b;
}
template <class M, detail::enable_if_matrix<M> = 0>
ROTA_FUNC constexpr M& operator-=(M& a, const M& b) noexcept {
    return a = a - b;
}
template <class M, detail::enable_if_matrix<M> = 0>
ROTA_FUNC constexpr M& operator*=(M& a, typename M::value_type s) noexcept {
    return a = a * s;
}
///@}
/// a *= b is a = a * b (b applied first, as for GLM).
template <class M, detail::enable_if_matrix<M> = 0>
ROTA_FUNC constexpr M& operator*=(M& a, const M& b) noexcept {
    return a = a * b;
}

/// \name Exact comparison
///@{

/// Exact element-wise equality and its negation (NaN is unequal to everything). For a tolerance, see
/// approx_equal.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool operator==(const M& a, const M& b) noexcept {
    for (std::size_t c = 0; c < M::dimension; ++c)
        if (a.col[c] != b.col[c]) return false;
    return true;
}
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool operator!=(const M& a, const M& b) noexcept {
    return !(a == b);
}
///@}
/// True when every element differs by at most `tolerance` (false if any is NaN).
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool approx_equal(const M& a, const M& b, typename M::value_type tolerance) noexcept {
    for (std::size_t c = 0; c < M::dimension; ++c)
        if (!approx_equal(a.col[c], b.col[c], tolerance)) return false;
    return true;
}
/// True when no element is NaN or infinite.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_finite(const M& a) noexcept {
    for (std::size_t c = 0; c < M::dimension; ++c)
        if (!is_finite(a.col[c])) return false;
    return true;
}

/// The same matrix with scalar type U: cast<double>(mat3f{...}) is a mat3d.
template <class U, class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename detail::rebind<M, U>::type cast(const M& a) noexcept {
    return detail::cast_columns<U>(a, detail::indices<M>{});
}

/// Row r as a vector.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename M::column_type row(const M& m, std::size_t r) noexcept {
    typename M::column_type result{};
    for (std::size_t c = 0; c < M::dimension; ++c) result[c] = m(r, c);
    return result;
}

/// M^T: row r of M becomes column r.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M transpose(const M& m) noexcept {
    M result{};
    for (std::size_t c = 0; c < M::dimension; ++c) result.col[c] = row(m, c);
    return result;
}

/// The sum of the diagonal elements.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename M::value_type trace(const M& m) noexcept {
    typename M::value_type sum = m(0, 0);
    for (std::size_t i = 1; i < M::dimension; ++i) sum += m(i, i);
    return sum;
}

/// sqrt of the sum of squared elements.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC typename M::value_type frobenius_norm(const M& m) noexcept {
    typename M::value_type sum = 0;
    for (std::size_t c = 0; c < M::dimension; ++c) sum += length_squared(m.col[c]);
    return std::sqrt(sum);
}

/// (1 - t) M1 + t M2, component-wise. Exactly M1 at t = 0 and M2 at t = 1. Between two rotations
/// the result is NOT a rotation: it shrinks and shears (det = cos^2(a/2) half-way between two
/// rotations a apart, so half-way between R and R followed by any half-turn it is singular). Use
/// slerp on quaternions for rotations and interpolate_affine (interpolate/rigid.hpp) for general
/// transforms.
template <class M, detail::enable_if_matrix<M> = 0>
[[nodiscard]] ROTA_FUNC constexpr M lerp(const M& m1, const M& m2, typename M::value_type t) noexcept {
    using T = typename M::value_type;
    return (T(1) - t) * m1 + t * m2;
}

// ---- 3x3 specifics ------------------------------------------------------------------------------------

/// det = c0 . (c1 x c2), the scalar triple product of the columns.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T determinant(const mat3<T>& m) noexcept {
    return dot(m.col[0], cross(m.col[1], m.col[2]));
}

/// The cofactor matrix det(M) M^-T, columns c1 x c2, c2 x c0, c0 x c1. Defined for singular M too:
/// it is how normals follow a deformation with Jacobian M (Barr 1984) and the step of polar Newton.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> cofactor(const mat3<T>& m) noexcept {
    return mat3<T>::from_cols(cross(m.col[1], m.col[2]), cross(m.col[2], m.col[0]), cross(m.col[0], m.col[1]));
}

/// The adjugate det(M) M^-1 = transpose(cofactor(M)).
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat3<T> adjugate(const mat3<T>& m) noexcept {
    return mat3<T>::from_rows(cross(m.col[1], m.col[2]), cross(m.col[2], m.col[0]), cross(m.col[0], m.col[1]));
}

/// M^-1 = adjugate(M) / det(M). A singular matrix (det = 0) or one with non-finite elements gives
/// all-NaN elements, never a mix of huge and infinite values.
/// One division, 1 / det, and nine products (GLM's and Eigen's form; nine divisions cost 3x the
/// whole product, issue 19): each element is rounded once more, within the accuracy bound of
/// docs/accuracy.md. In registers where ROTA_SIMD_MAT3_INVERSE (clang++; config.hpp says why).
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat3<T> inverse(const mat3<T>& m) noexcept {
#if ROTA_SIMD_MAT3_INVERSE
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            mat3<T> r;
            detail::simd4::mat3_inverse(&m, &r);
            return r;
        }
    }
#endif
    const mat3<T> adj = adjugate(m);
    const T det = dot(m.col[0], vec3<T>{adj.col[0].x, adj.col[1].x, adj.col[2].x});  // row 0 of adj
    if (detail::exactly_equal(det, T(0)) || !detail::is_finite(det)) return detail::all_nan<mat3<T>>();
    const T r = T(1) / det;
    return {{adj.col[0] * r, adj.col[1] * r, adj.col[2] * r}};
}

/// The outer product a b^T.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> outer(const vec3<T>& a, const vec3<T>& b) noexcept {
    return mat3<T>::from_cols(a * b.x, a * b.y, a * b.z);
}

// ---- 4x4 specifics ------------------------------------------------------------------------------------

namespace detail {
/// The 2x2 minors of rows 0-1 (s) and rows 2-3 (c) used by the Laplace expansion of a 4x4 matrix
/// (D. Eberly, "The Laplace Expansion Theorem: Computing the Determinants and Inverses of Matrices").
template <class T>
struct laplace_minors {
    T s0, s1, s2, s3, s4, s5, c0, c1, c2, c3, c4, c5;
};
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr laplace_minors<T> minors(const mat4<T>& a) noexcept {
    return {a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1), a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2),
            a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3), a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2),
            a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3), a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3),
            a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1), a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2),
            a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3), a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2),
            a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3), a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3)};
}
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr T determinant(const laplace_minors<T>& k) noexcept {
    return k.s0 * k.c5 - k.s1 * k.c4 + k.s2 * k.c3 + k.s3 * k.c2 - k.s4 * k.c1 + k.s5 * k.c0;
}
}  // namespace detail

/// det(M) by Laplace expansion in the 2x2 minors of rows 0-1 and rows 2-3.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T determinant(const mat4<T>& m) noexcept {
    return detail::determinant(detail::minors(m));
}

/// M^-1 by cofactors from 2x2 minors (GLM's form, in its SSE path's grouping). Singular or
/// non-finite input gives all-NaN elements. For transforms whose last row is (0, 0, 0, 1) prefer
/// affine_inverse / rigid_inverse. In registers where ROTA_SIMD_MAT4_INVERSE (float): the same
/// products and sums in the same order (detail/simd_core.hpp's mat4_inverse), so both give the
/// same bits.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat4<T> inverse(const mat4<T>& a) noexcept {
#if ROTA_SIMD_MAT4_INVERSE
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            mat4<T> r;
            detail::simd4::mat4_inverse(&a, &r);
            return r;
        }
    }
#endif
    const vec4<T>&c0 = a.col[0], &c1 = a.col[1], &c2 = a.col[2], &c3 = a.col[3];
    // the four lanes of simd4::minors4<I, J>
    const auto minors = [&](std::size_t i, std::size_t j) ROTA_KERNEL_LAMBDA {
        const T m23 = c2[i] * c3[j] - c3[i] * c2[j];
        return vec4<T>{m23, m23, c1[i] * c3[j] - c3[i] * c1[j], c1[i] * c2[j] - c2[i] * c1[j]};
    };
    const vec4<T> f0 = minors(2, 3), f1 = minors(1, 3), f2 = minors(1, 2), f3 = minors(0, 3), f4 = minors(0, 2),
                  f5 = minors(0, 1);
    const auto v = [&](std::size_t k) ROTA_KERNEL_LAMBDA { return vec4<T>{c1[k], c0[k], c0[k], c0[k]}; };
    const vec4<T> v0 = v(0), v1 = v(1), v2 = v(2), v3 = v(3);
    const auto column = [](const vec4<T>& p, const vec4<T>& q, const vec4<T>& r, const vec4<T>& fp, const vec4<T>& fq,
                           const vec4<T>& fr, bool even) ROTA_KERNEL_LAMBDA {
        vec4<T> c;
        for (std::size_t l = 0; l < 4; ++l) {
            const T x = (p[l] * fp[l] - q[l] * fq[l]) + r[l] * fr[l];
            c[l] = ((l % 2 == 0) == even) ? x : -x;
        }
        return c;
    };
    const vec4<T> a0 = column(v1, v2, v3, f0, f1, f2, true), a1 = column(v0, v2, v3, f0, f3, f4, false);
    const vec4<T> a2 = column(v0, v1, v3, f1, f3, f5, true), a3 = column(v0, v1, v2, f2, f4, f5, false);
    const T det = (c0.x * a0.x + c0.y * a1.x) + (c0.z * a2.x + c0.w * a3.x);
    if (detail::exactly_equal(det, T(0)) || !detail::is_finite(det)) return detail::all_nan<mat4<T>>();
    const T r = T(1) / det;  // one division (as GLM): within the bound of docs/accuracy.md
    return {{a0 * r, a1 * r, a2 * r, a3 * r}};
}

/// The upper-left 3x3 block: the linear part L of an affine transform [L t; 0 1].
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat3<T> linear_part(const mat4<T>& m) noexcept {
    return mat3<T>::from_cols(xyz(m.col[0]), xyz(m.col[1]), xyz(m.col[2]));
}
/// The last column's x, y, z: the translation t of an affine transform [L t; 0 1].
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> translation_part(const mat4<T>& m) noexcept {
    return xyz(m.col[3]);
}

/// The affine transform with linear part `linear` and translation `translation`.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat4<T> to_mat4(const mat3<T>& linear, const vec3<T>& translation = {}) noexcept {
    return mat4<T>::from_cols(to_vec4(linear.col[0], T(0)), to_vec4(linear.col[1], T(0)), to_vec4(linear.col[2], T(0)),
                              to_vec4(translation, T(1)));
}

/// M * (p, 1) without the last row: a point moved by an affine transform.
/// Written out and always inline (issue 19), in the same order: ((c0 p.x + c1 p.y) + c2 p.z) + c3.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr vec3<T> transform_point(const mat4<T>& m, const vec3<T>& p) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            vec3<T> r;
            detail::simd4::mat4_transform_point(&m, p, &r);
            return r;
        }
    }
#endif
    return {((m.col[0].x * p.x + m.col[1].x * p.y) + m.col[2].x * p.z) + m.col[3].x,
            ((m.col[0].y * p.x + m.col[1].y * p.y) + m.col[2].y * p.z) + m.col[3].y,
            ((m.col[0].z * p.x + m.col[1].z * p.y) + m.col[2].z * p.z) + m.col[3].z};
}
/// M * (v, 0): a direction, which translation does not move.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr vec3<T> transform_vector(const mat4<T>& m, const vec3<T>& v) noexcept {
    return {(m.col[0].x * v.x + m.col[1].x * v.y) + m.col[2].x * v.z,
            (m.col[0].y * v.x + m.col[1].y * v.y) + m.col[2].y * v.z,
            (m.col[0].z * v.x + m.col[1].z * v.y) + m.col[2].z * v.z};
}

/// Inverse of an affine transform [L t; 0 1] as [L^-1, -L^-1 t; 0 1]. The last row of `m` is
/// assumed to be (0, 0, 0, 1) and is not read. Singular L gives all-NaN elements.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat4<T> affine_inverse(const mat4<T>& m) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float>) {
        if (!__builtin_is_constant_evaluated()) {
            mat4<T> r;
            detail::simd4::affine_inverse(&m, &r);
            return r;
        }
    }
#endif
    const mat3<T> linear_inverse = inverse(linear_part(m));
    return to_mat4(linear_inverse, -detail::mat_times_scalar(linear_inverse, xyz(m.col[3])));
}

namespace detail {
/// The matrix types that is_rotation accepts: mat3 here, mat2 in rotation/rotation2d.hpp.
template <class M>
struct is_rotation_matrix : std::false_type {};
template <class T>
struct is_rotation_matrix<mat3<T>> : std::true_type {};
}  // namespace detail

/// True when R^T R = I and det R = 1 within `tolerance` (each element of R^T R - I and det - 1), for
/// mat3 and (with rotation/rotation2d.hpp) mat2. The default, 128 epsilon, accepts the rounding of
/// any rota-built rotation and rejects anything visibly scaled, sheared or mirrored. A NaN or
/// infinite element gives false.
template <class M, std::enable_if_t<detail::is_rotation_matrix<M>::value, int> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_rotation(
    const M& r,
    typename M::value_type tolerance = typename M::value_type(128) * epsilon<typename M::value_type>) noexcept {
    using T = typename M::value_type;
    return approx_equal(transpose(r) * r, M::identity(), tolerance) && detail::abs(determinant(r) - T(1)) <= tolerance;
}

namespace detail {
/// The "rotation matrix" precondition of rota's functions (docs/design.md, bad-input policy): a
/// rotation to 2 sqrt(epsilon), or not finite (which has its own documented result, NaN); for the
/// matrices of is_rotation.
template <class M, std::enable_if_t<is_rotation_matrix<M>::value, int> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool rotation_or_not_finite(const M& r) noexcept {
    using T = typename M::value_type;
    return !is_finite(r) || is_rotation(r, T(2) * sqrt_epsilon<T>);
}
/// The same for functions that accept any positive multiple c R of a rotation (every formula of
/// theirs is a ratio): R^T R = c^2 I to 2 sqrt(epsilon) relative, and det > 0.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool scaled_rotation_or_not_finite(const mat3<T>& r) noexcept {
    if (!is_finite(r)) return true;
    const mat3<T> g = transpose(r) * r;
    const T c2 = trace(g) / T(3);
    if (detail::exactly_equal(c2, T(0))) return true;  // the zero matrix: no rotation, a documented input
    return c2 > T(0) && determinant(r) > T(0) &&
           approx_equal(g, mat3<T>::diagonal({c2, c2, c2}), T(2) * sqrt_epsilon<T> * c2);
}
}  // namespace detail

/// Inverse of a rigid transform [R t; 0 1] (R a rotation) as [R^T, -R^T t; 0 1]: no division.
/// Precondition: R is a rotation (is_rotation with a tolerance of 2 sqrt(epsilon), checked by
/// ROTA_ASSERT); with assertions off any other R gives [R^T, -R^T t; 0 1] as computed.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> rigid_inverse(const mat4<T>& m) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(linear_part(m)),
                "rota::rigid_inverse: the linear part is not a rotation");
    const mat3<T> rotation_inverse = transpose(linear_part(m));
    return to_mat4(rotation_inverse, -(rotation_inverse * xyz(m.col[3])));
}

}  // namespace rota
