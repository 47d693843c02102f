// SPDX-License-Identifier: MIT
// tests/reference/linalg.hpp: rota_ref's own small value types in precision R and their algebra,
// plus converters from and to any other library's types (rota's included) by named fields.
//
//   v3<R> {x, y, z}, v4<R> {x, y, z, w}, q4<R> {x, y, z, w} (w real), m3<R>, m4<R> (row-major
//   std::array<std::array<R, N>, N> in member `a`, element m(r, c) = row r, column c).
// Column vectors: mul(M, v) is M v. The converters (from_vec3, from_vec4, from_quat, from_mat3,
// from_mat4; to_vec3<V>, to_vec4<V>, to_quat<Q>, to_mat3<M>, to_mat4<M>) read/write fields x, y, z,
// w and elements through operator()(row, column), so the harness can move rota values in and out
// without this folder including rota.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "precision.hpp"

namespace rota_ref {

template <class R>
struct v3 {
    R x, y, z;
};
template <class R>
struct v4 {
    R x, y, z, w;
};
template <class R>
struct q4 {
    R x, y, z, w;  // x i + y j + z k + w
};

template <class R, std::size_t N>
struct matn {
    std::array<std::array<R, N>, N> a;  // a[row][column]

    R& operator()(std::size_t r, std::size_t c) { return a[r][c]; }
    const R& operator()(std::size_t r, std::size_t c) const { return a[r][c]; }
};
template <class R>
using m3 = matn<R, 3>;
template <class R>
using m4 = matn<R, 4>;

// ---- v3 -------------------------------------------------------------------------------------------

template <class R>
inline v3<R> operator+(const v3<R>& a, const v3<R>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class R>
inline v3<R> operator-(const v3<R>& a, const v3<R>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class R>
inline v3<R> operator-(const v3<R>& a) {
    return {-a.x, -a.y, -a.z};
}
template <class R>
inline v3<R> operator*(R s, const v3<R>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
template <class R>
inline v3<R> operator*(const v3<R>& a, R s) {
    return s * a;
}
template <class R>
inline v3<R> operator/(const v3<R>& a, R s) {
    return {a.x / s, a.y / s, a.z / s};
}
template <class R>
inline R dot(const v3<R>& a, const v3<R>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
// The right-handed cross product (e_x x e_y = e_z).
template <class R>
inline v3<R> cross(const v3<R>& a, const v3<R>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R>
inline R norm(const v3<R>& a) {
    return hypot(hypot(a.x, a.y), a.z);
}
template <class R>
inline v3<R> normalize(const v3<R>& a) {
    return a / norm(a);
}
template <class R>
inline R get(const v3<R>& a, std::size_t i) {
    return i == 0 ? a.x : (i == 1 ? a.y : a.z);
}
template <class R>
inline void set(v3<R>& a, std::size_t i, R value) {
    (i == 0 ? a.x : (i == 1 ? a.y : a.z)) = value;
}
// The unit basis vector e_i (i = 0, 1, 2).
template <class R>
inline v3<R> basis(std::size_t i) {
    v3<R> e{R(0), R(0), R(0)};
    set(e, i, R(1));
    return e;
}

// ---- v4 -------------------------------------------------------------------------------------------

template <class R>
inline v4<R> operator+(const v4<R>& a, const v4<R>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
template <class R>
inline v4<R> operator-(const v4<R>& a, const v4<R>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
template <class R>
inline v4<R> operator*(R s, const v4<R>& a) {
    return {s * a.x, s * a.y, s * a.z, s * a.w};
}
template <class R>
inline R dot(const v4<R>& a, const v4<R>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
template <class R>
inline R norm(const v4<R>& a) {
    return hypot(hypot(a.x, a.y), hypot(a.z, a.w));
}
template <class R>
inline R get(const v4<R>& a, std::size_t i) {
    return i == 0 ? a.x : (i == 1 ? a.y : (i == 2 ? a.z : a.w));
}
template <class R>
inline void set(v4<R>& a, std::size_t i, R value) {
    (i == 0 ? a.x : (i == 1 ? a.y : (i == 2 ? a.z : a.w))) = value;
}

// ---- matrices -------------------------------------------------------------------------------------

template <class R, std::size_t N>
inline matn<R, N> zero_matrix() {
    matn<R, N> m{};
    for (auto& row : m.a)
        for (auto& e : row) e = R(0);
    return m;
}
template <class R, std::size_t N>
inline matn<R, N> identity() {
    matn<R, N> m = zero_matrix<R, N>();
    for (std::size_t i = 0; i < N; ++i) m(i, i) = R(1);
    return m;
}
template <class R>
inline m3<R> identity3() {
    return identity<R, 3>();
}
template <class R>
inline m4<R> identity4() {
    return identity<R, 4>();
}
// The matrix with rows r0, r1, r2.
template <class R>
inline m3<R> from_rows(const v3<R>& r0, const v3<R>& r1, const v3<R>& r2) {
    return {{{{r0.x, r0.y, r0.z}, {r1.x, r1.y, r1.z}, {r2.x, r2.y, r2.z}}}};
}
// The matrix with columns c0, c1, c2.
template <class R>
inline m3<R> from_columns(const v3<R>& c0, const v3<R>& c1, const v3<R>& c2) {
    return {{{{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}}}};
}
template <class R>
inline v3<R> column(const m3<R>& m, std::size_t c) {
    return {m(0, c), m(1, c), m(2, c)};
}
template <class R>
inline v3<R> row(const m3<R>& m, std::size_t r) {
    return {m(r, 0), m(r, 1), m(r, 2)};
}
template <class R>
inline m3<R> diagonal(const v3<R>& d) {
    m3<R> m = zero_matrix<R, 3>();
    m(0, 0) = d.x;
    m(1, 1) = d.y;
    m(2, 2) = d.z;
    return m;
}

template <class R, std::size_t N>
inline matn<R, N> mul(const matn<R, N>& a, const matn<R, N>& b) {
    matn<R, N> m = zero_matrix<R, N>();
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c)
            for (std::size_t k = 0; k < N; ++k) m(r, c) += a(r, k) * b(k, c);
    return m;
}
template <class R>
inline v3<R> mul(const m3<R>& m, const v3<R>& v) {
    return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
            m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}
template <class R>
inline v4<R> mul(const m4<R>& m, const v4<R>& v) {
    v4<R> out{R(0), R(0), R(0), R(0)};
    for (std::size_t r = 0; r < 4; ++r) {
        R s = R(0);
        for (std::size_t c = 0; c < 4; ++c) s += m(r, c) * get(v, c);
        set(out, r, s);
    }
    return out;
}
template <class R, std::size_t N>
inline matn<R, N> operator+(const matn<R, N>& a, const matn<R, N>& b) {
    matn<R, N> m = a;
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c) m(r, c) += b(r, c);
    return m;
}
template <class R, std::size_t N>
inline matn<R, N> operator-(const matn<R, N>& a, const matn<R, N>& b) {
    matn<R, N> m = a;
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c) m(r, c) -= b(r, c);
    return m;
}
template <class R, std::size_t N>
inline matn<R, N> operator*(R s, const matn<R, N>& a) {
    matn<R, N> m = a;
    for (auto& row_ : m.a)
        for (auto& e : row_) e *= s;
    return m;
}
template <class R, std::size_t N>
inline matn<R, N> transpose(const matn<R, N>& a) {
    matn<R, N> m = a;
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c) m(r, c) = a(c, r);
    return m;
}
template <class R, std::size_t N>
inline R trace(const matn<R, N>& a) {
    R s = R(0);
    for (std::size_t i = 0; i < N; ++i) s += a(i, i);
    return s;
}
// The Frobenius norm sqrt(sum m_rc^2).
template <class R, std::size_t N>
inline R frobenius(const matn<R, N>& a) {
    R s = R(0);
    for (const auto& row_ : a.a)
        for (const auto& e : row_) s += e * e;
    return sqrt(s);
}
// The largest |m_rc|.
template <class R, std::size_t N>
inline R max_abs(const matn<R, N>& a) {
    R s = R(0);
    for (const auto& row_ : a.a)
        for (const auto& e : row_) s = max(s, abs(e));
    return s;
}

// The matrix without row skip_r and column skip_c.
template <class R, std::size_t N>
inline matn<R, N - 1> minor_matrix(const matn<R, N>& a, std::size_t skip_r, std::size_t skip_c) {
    matn<R, N - 1> m{};
    for (std::size_t r = 0, i = 0; r < N; ++r) {
        if (r == skip_r) continue;
        for (std::size_t c = 0, j = 0; c < N; ++c) {
            if (c == skip_c) continue;
            m(i, j++) = a(r, c);
        }
        ++i;
    }
    return m;
}

// Determinant by Laplace (cofactor) expansion along row 0 (any linear-algebra text, e.g. Strang,
// "Introduction to Linear Algebra", ch. 5.2).
template <class R>
inline R det(const matn<R, 1>& a) {
    return a(0, 0);
}
template <class R, std::size_t N>
inline R det(const matn<R, N>& a) {
    R s = R(0);
    for (std::size_t c = 0; c < N; ++c) {
        const R term = a(0, c) * det(minor_matrix(a, 0, c));
        s += (c % 2 == 0) ? term : -term;
    }
    return s;
}

// The cofactor matrix C_rc = (-1)^(r+c) det(minor(r, c)) (Strang, ch. 5.3).
template <class R, std::size_t N>
inline matn<R, N> cofactor(const matn<R, N>& a) {
    matn<R, N> m{};
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c) {
            const R d = det(minor_matrix(a, r, c));
            m(r, c) = ((r + c) % 2 == 0) ? d : -d;
        }
    return m;
}

// The inverse by cofactors, A^-1 = C^T / det A (Cramer's rule; Strang, ch. 5.3). Singular: inf/NaN.
template <class R, std::size_t N>
inline matn<R, N> inverse(const matn<R, N>& a) {
    return (R(1) / det(a)) * transpose(cofactor(a));
}

// The skew matrix [v]x with [v]x w = v x w.
template <class R>
inline m3<R> skew(const v3<R>& v) {
    return from_rows<R>({R(0), -v.z, v.y}, {v.z, R(0), -v.x}, {-v.y, v.x, R(0)});
}
// The outer product a b^T.
template <class R>
inline m3<R> outer(const v3<R>& a, const v3<R>& b) {
    return from_rows<R>(a.x * b, a.y * b, a.z * b);
}
// The 3x3 block of a 4x4 matrix.
template <class R>
inline m3<R> upper3(const m4<R>& m) {
    m3<R> out{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) out(r, c) = m(r, c);
    return out;
}

// ---- converters (by named fields and operator()(row, column); no layout assumptions) --------------

template <class R, class V>
inline v3<R> from_vec3(const V& v) {
    return {R(v.x), R(v.y), R(v.z)};
}
template <class R, class V>
inline v4<R> from_vec4(const V& v) {
    return {R(v.x), R(v.y), R(v.z), R(v.w)};
}
template <class R, class Q>
inline q4<R> from_quat(const Q& q) {
    return {R(q.x), R(q.y), R(q.z), R(q.w)};
}
template <class R, class M>
inline m3<R> from_mat3(const M& m) {
    m3<R> out{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) out(r, c) = R(m(r, c));
    return out;
}
template <class R, class M>
inline m4<R> from_mat4(const M& m) {
    m4<R> out{};
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 4; ++c) out(r, c) = R(m(r, c));
    return out;
}

namespace detail {
template <class V>
using field_t = std::decay_t<decltype(V{}.x)>;
template <class M>
using element_t = std::decay_t<decltype(M{}(0, 0))>;
}  // namespace detail

// Rounded to the field type of V (value-initialised V, then its fields assigned).
template <class V, class R>
inline V to_vec3(const v3<R>& v) {
    using T = detail::field_t<V>;
    V out{};
    out.x = static_cast<T>(v.x);
    out.y = static_cast<T>(v.y);
    out.z = static_cast<T>(v.z);
    return out;
}
template <class V, class R>
inline V to_vec4(const v4<R>& v) {
    using T = detail::field_t<V>;
    V out{};
    out.x = static_cast<T>(v.x);
    out.y = static_cast<T>(v.y);
    out.z = static_cast<T>(v.z);
    out.w = static_cast<T>(v.w);
    return out;
}
template <class Q, class R>
inline Q to_quat(const q4<R>& q) {
    using T = detail::field_t<Q>;
    Q out{};
    out.x = static_cast<T>(q.x);
    out.y = static_cast<T>(q.y);
    out.z = static_cast<T>(q.z);
    out.w = static_cast<T>(q.w);
    return out;
}
template <class M, class R>
inline M to_mat3(const m3<R>& m) {
    using T = detail::element_t<M>;
    M out{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) out(r, c) = static_cast<T>(m(r, c));
    return out;
}
template <class M, class R>
inline M to_mat4(const m4<R>& m) {
    using T = detail::element_t<M>;
    M out{};
    for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 4; ++c) out(r, c) = static_cast<T>(m(r, c));
    return out;
}

// Conversions between rota_ref's own precisions.
template <class S, class R>
inline v3<S> convert(const v3<R>& v) {
    return {S(v.x), S(v.y), S(v.z)};
}
template <class S, class R>
inline q4<S> convert(const q4<R>& q) {
    return {S(q.x), S(q.y), S(q.z), S(q.w)};
}
template <class S, class R, std::size_t N>
inline matn<S, N> convert(const matn<R, N>& m) {
    matn<S, N> out{};
    for (std::size_t r = 0; r < N; ++r)
        for (std::size_t c = 0; c < N; ++c) out(r, c) = S(m(r, c));
    return out;
}

}  // namespace rota_ref
