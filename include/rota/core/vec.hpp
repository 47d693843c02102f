// SPDX-License-Identifier: MIT
// rota/core/vec.hpp: vec2, vec3, vec4 and their algebra.
//
// Vectors are column vectors (v' = M * v), plain aggregates that start at zero:
//   vec3f v;               // (0, 0, 0)
//   vec3f u{1, 2, 3};      // x, y, z
// `a * b` and `a / b` between two vectors are component-wise (as in GLSL and GLM); the dot product
// is dot(a, b). The same +, -, scalar *, /, dot, lerp, length, normalize and approx_equal also
// serve quaternions (quat.hpp), which are vectors of R^4 for these purposes.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "../detail/simd_core.hpp"
#include "scalar.hpp"

namespace rota {

/// A 2-D vector (x, y) of float, double or long double; zero by default.
template <class T>
struct vec2 {
    static_assert(std::is_floating_point_v<T>, "rota::vec2<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The number of components, 2.
    static constexpr std::size_t dimension = 2;

    /// \name Components
    ///@{

    /// The components, 0 by default.
    T x{0}, y{0};
    ///@}

    /// Component by index: 0 -> x, 1 -> y (i must be < 2; checked by ROTA_ASSERT).
    [[nodiscard]] ROTA_FUNC constexpr T& operator[](std::size_t i) noexcept {
        ROTA_ASSERT(i < 2, "rota::vec2::operator[]: index out of range");
        return i == 0 ? x : y;
    }
    /// \copydoc operator[](std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator[](std::size_t i) const noexcept {
        ROTA_ASSERT(i < 2, "rota::vec2::operator[]: index out of range");
        return i == 0 ? x : y;
    }
};

/// A 3-D vector (x, y, z) of float, double or long double; zero by default.
template <class T>
struct vec3 {
    static_assert(std::is_floating_point_v<T>, "rota::vec3<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The number of components, 3.
    static constexpr std::size_t dimension = 3;

    /// \name Components
    ///@{

    /// The components, 0 by default.
    T x{0}, y{0}, z{0};
    ///@}
    /// Component by index: 0 -> x, 1 -> y, 2 -> z (i must be < 3; checked by ROTA_ASSERT).

    [[nodiscard]] ROTA_FUNC constexpr T& operator[](std::size_t i) noexcept {
        ROTA_ASSERT(i < 3, "rota::vec3::operator[]: index out of range");
        return i == 0 ? x : (i == 1 ? y : z);
    }
    /// \copydoc operator[](std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator[](std::size_t i) const noexcept {
        ROTA_ASSERT(i < 3, "rota::vec3::operator[]: index out of range");
        return i == 0 ? x : (i == 1 ? y : z);
    }
};

/// A 4-D vector (x, y, z, w) of float, double or long double (w is the homogeneous coordinate of a
/// point or direction); zero by default.
template <class T>
struct vec4 {
    static_assert(std::is_floating_point_v<T>, "rota::vec4<T>: T must be float, double or long double");
    /// The scalar type T.
    using value_type = T;
    /// The number of components, 4.
    static constexpr std::size_t dimension = 4;

    /// \name Components
    ///@{

    /// The components, 0 by default.
    T x{0}, y{0}, z{0}, w{0};
    ///@}
    /// Component by index: 0 -> x, 1 -> y, 2 -> z, 3 -> w (i must be < 4; checked by ROTA_ASSERT).

    [[nodiscard]] ROTA_FUNC constexpr T& operator[](std::size_t i) noexcept {
        ROTA_ASSERT(i < 4, "rota::vec4::operator[]: index out of range");
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    /// \copydoc operator[](std::size_t)
    [[nodiscard]] ROTA_FUNC constexpr const T& operator[](std::size_t i) const noexcept {
        ROTA_ASSERT(i < 4, "rota::vec4::operator[]: index out of range");
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
};

/// \name Vector aliases
///@{

/// vec2, vec3, vec4 of float (f) and double (d).
using vec2f = vec2<float>;
using vec2d = vec2<double>;
using vec3f = vec3<float>;
using vec3d = vec3<double>;
using vec4f = vec4<float>;
using vec4d = vec4<double>;
///@}

namespace detail {

/// Vectors get the component-wise algebra; "linear" types (vectors and quaternions) share the
/// vector-space operations. quat.hpp adds quat<T> to is_linear.
template <class V>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<vec2<T>> : std::true_type {};
template <class T>
struct is_vector<vec3<T>> : std::true_type {};
template <class T>
struct is_vector<vec4<T>> : std::true_type {};

template <class V>
struct is_linear : is_vector<V> {};

template <class V>
using enable_if_vector = std::enable_if_t<is_vector<V>::value, int>;

/// The same kind of value with another scalar type: rebind<vec3<float>, double>::type is vec3<double>.
template <class V, class U>
struct rebind;
template <template <class> class Kind, class T, class U>
struct rebind<Kind<T>, U> {
    using type = Kind<U>;
};
template <class V>
using enable_if_linear = std::enable_if_t<is_linear<V>::value, int>;

/// Component I of a vector or quaternion, known at compile time; always inline, for the written-out
/// matrix products of mat.hpp (through get, g++ -march=x86-64-v3 fused other products there into
/// FMAs: other last bits).
template <std::size_t I, class V>
[[nodiscard]] ROTA_KERNEL constexpr auto& component(V& v) noexcept {
    static_assert(I < 4, "rota: component index out of range");
    if constexpr (I == 0)
        return v.x;
    else if constexpr (I == 1)
        return v.y;
    else if constexpr (I == 2)
        return v.z;
    else
        return v.w;
}
/// Component I of a vector or quaternion, known at compile time.
template <std::size_t I, class V>
[[nodiscard]] ROTA_FUNC constexpr auto& get(V& v) noexcept {
    return component<I>(v);
}

template <class V, class F, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr V map(const V& a, F f, std::index_sequence<I...>) noexcept {
    return V{f(get<I>(a))...};
}
template <class V, class F, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr V zip(const V& a, const V& b, F f, std::index_sequence<I...>) noexcept {
    return V{f(get<I>(a), get<I>(b))...};
}
template <class V, class F, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr bool all_of(const V& a, F f, std::index_sequence<I...>) noexcept {
    return (f(get<I>(a)) && ...);
}
template <class V, class F, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr bool all_of(const V& a, const V& b, F f, std::index_sequence<I...>) noexcept {
    return (f(get<I>(a), get<I>(b)) && ...);
}
/// Left-to-right sum of f(a_i, b_i): the same evaluation order as GLM's dot product.
template <class V, class F, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr auto sum(const V& a, const V& b, F f, std::index_sequence<I...>) noexcept {
    return (... + f(get<I>(a), get<I>(b)));
}

template <class V>
using indices = std::make_index_sequence<V::dimension>;

template <class U, class V, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr typename rebind<V, U>::type cast_components(const V& a,
                                                                              std::index_sequence<I...>) noexcept {
    return {U(get<I>(a))...};
}

template <class V, class F>
[[nodiscard]] ROTA_FUNC constexpr V map(const V& a, F f) noexcept {
    return map(a, f, indices<V>{});
}
template <class V, class F>
[[nodiscard]] ROTA_FUNC constexpr V zip(const V& a, const V& b, F f) noexcept {
    return zip(a, b, f, indices<V>{});
}

/// The all-NaN value: the documented result of every function whose input has no answer
/// (docs/design.md, bad-input policy). all_nan<vec3<T>>() is (NaN, NaN, NaN); mat.hpp adds matrices.
template <class V, enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V all_nan() noexcept {
    return map(V{}, [](auto) { return nan<typename V::value_type>; });
}
/// The zero value (a quaternion's default is the identity, not zero).
template <class V, enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V zero() noexcept {
    return map(V{}, [](auto) { return typename V::value_type(0); });
}

template <class T>
[[nodiscard]] ROTA_FUNC constexpr T abs(T x) noexcept {
    return x < T(0) ? -x : x;
}

/// The largest |component| (for inputs without NaN).
template <class V, std::size_t... I>
[[nodiscard]] ROTA_FUNC constexpr typename V::value_type max_abs_component(const V& a,
                                                                           std::index_sequence<I...>) noexcept {
    typename V::value_type largest{0};
    ((largest = abs(get<I>(a)) > largest ? abs(get<I>(a)) : largest), ...);
    return largest;
}

}  // namespace detail

// ---- vector-space operations (vectors and quaternions) -------------------------------------------

/// \name Vector-space arithmetic
///@{

/// Component-wise sum, difference, negation and product with a scalar, for vectors and quaternions.
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator+(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p + q; });
}
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator-(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p - q; });
}
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator-(const V& a) noexcept {
    return detail::map(a, [](auto p) { return -p; });
}
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator*(const V& a, typename V::value_type s) noexcept {
    return detail::map(a, [s](auto p) { return p * s; });
}
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator*(typename V::value_type s, const V& a) noexcept {
    return detail::map(a, [s](auto p) { return s * p; });
}
///@}
/// Division by a scalar divides each component (not a multiplication by 1/s: that rounds twice).
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator/(const V& a, typename V::value_type s) noexcept {
    return detail::map(a, [s](auto p) { return p / s; });
}

/// \name Compound assignment
///@{

/// a = a + b, a = a - b, a = a * s, a = a / s; returns a.
template <class V, detail::enable_if_linear<V> = 0>
ROTA_FUNC constexpr V& operator+=(V& a, const V& b) noexcept {
    return a = a + b;
}
template <class V, detail::enable_if_linear<V> = 0>
ROTA_FUNC constexpr V& operator-=(V& a, const V& b) noexcept {
    return a = a - b;
}
template <class V, detail::enable_if_linear<V> = 0>
ROTA_FUNC constexpr V& operator*=(V& a, typename V::value_type s) noexcept {
    return a = a * s;
}
template <class V, detail::enable_if_linear<V> = 0>
ROTA_FUNC constexpr V& operator/=(V& a, typename V::value_type s) noexcept {
    return a = a / s;
}
///@}

/// \name Comparison
///@{

/// Exact component-wise equality and its negation (NaN is unequal to everything). For a tolerance, see
/// approx_equal.
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool operator==(const V& a, const V& b) noexcept {
    return detail::all_of(
        a, b, [](auto p, auto q) { return detail::exactly_equal(p, q); }, detail::indices<V>{});
}
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool operator!=(const V& a, const V& b) noexcept {
    return !(a == b);
}
///@}

/// True when every component differs by at most `tolerance` (false if any is NaN).
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool approx_equal(const V& a, const V& b, typename V::value_type tolerance) noexcept {
    return detail::all_of(
        a, b, [tolerance](auto p, auto q) { return detail::abs(p - q) <= tolerance; }, detail::indices<V>{});
}

/// True when no component is NaN or infinite.
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_finite(const V& a) noexcept {
    return detail::all_of(
        a, [](auto p) { return detail::is_finite(p); }, detail::indices<V>{});
}

/// The dot product sum_i a_i b_i, summed left to right (x first); for quaternions, the 4-D dot product.
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename V::value_type dot(const V& a, const V& b) noexcept {
    return detail::sum(
        a, b, [](auto p, auto q) { return p * q; }, detail::indices<V>{});
}

/// The same value with scalar type U: cast<double>(vec3f{...}) is a vec3d.
template <class U, class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename detail::rebind<V, U>::type cast(const V& a) noexcept {
    return detail::cast_components<U>(a, detail::indices<V>{});
}

/// (1 - t) a + t b: exactly a at t = 0 and exactly b at t = 1; t outside [0, 1] extrapolates.
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V lerp(const V& a, const V& b, typename V::value_type t) noexcept {
    using T = typename V::value_type;
    return (T(1) - t) * a + t * b;
}

// ---- component-wise operations (vectors only) -----------------------------------------------------

/// \name Component-wise product and quotient
///@{

/// a * b and a / b component by component (the Hadamard product; not a dot or cross product), and
/// their compound assignments.
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator*(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p * q; });
}
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V operator/(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p / q; });
}
template <class V, detail::enable_if_vector<V> = 0>
ROTA_FUNC constexpr V& operator*=(V& a, const V& b) noexcept {
    return a = a * b;
}
template <class V, detail::enable_if_vector<V> = 0>
ROTA_FUNC constexpr V& operator/=(V& a, const V& b) noexcept {
    return a = a / b;
}
///@}

/// The component-wise absolute value.
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V abs(const V& a) noexcept {
    return detail::map(a, [](auto p) { return detail::abs(p); });
}
/// \name Component-wise min and max
///@{

/// Component-wise min / max (the second argument wins a NaN comparison).
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V min(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p < q ? p : q; });
}
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V max(const V& a, const V& b) noexcept {
    return detail::zip(a, b, [](auto p, auto q) { return p > q ? p : q; });
}
///@}

/// The squared Euclidean length dot(a, a) of a vector or quaternion (|q|^2 = q q*).
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr typename V::value_type length_squared(const V& a) noexcept {
    return dot(a, a);
}
/// sqrt(dot(a, a)), the Euclidean length of a vector or quaternion (|q| = sqrt(q q*)): fast;
/// overflows for components beyond ~1e19 (float) / 1e154 (double) (detail::length_robust does not).
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC typename V::value_type length(const V& a) noexcept {
    return std::sqrt(dot(a, a));
}
/// The Euclidean distance |a - b| (with length's range: overflows beyond ~1e19 (float) / 1e154 (double)).
template <class V, detail::enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC typename V::value_type distance(const V& a, const V& b) noexcept {
    return length(a - b);
}

namespace detail {
/// |a| without overflow or underflow of the squares: sqrt(dot(a, a)) when that is a normal number,
/// otherwise the rescaled form. Zero gives 0, an infinite component +inf, NaN gives NaN.
template <class V>
[[nodiscard]] ROTA_FUNC typename V::value_type length_robust(const V& a) noexcept {
    using T = typename V::value_type;
    const T n2 = dot(a, a);
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>) return std::sqrt(n2);
    if (is_nan(n2)) return n2;
    const T largest = max_abs_component(a, indices<V>{});
    if (detail::exactly_equal(largest, T(0)) || largest > detail::max_finite<T>) return largest;
    const V scaled = a / largest;
    return largest * std::sqrt(dot(scaled, scaled));
}
}  // namespace detail

namespace detail {
/// How far |v|^2 may be from 1 for a vector or quaternion a function requires to be unit (checked
/// by ROTA_ASSERT): 2 sqrt(epsilon), about 7e-4 for float and 3e-8 for double, well above the drift
/// of a normalised quaternion carried through a few hundred products. NaN and Inf are not unit.
template <class V, enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_unit(const V& v) noexcept {
    using T = typename V::value_type;
    return detail::abs(dot(v, v) - T(1)) <= T(2) * sqrt_epsilon<T>;
}
/// The "unit input" precondition of rota's functions (docs/design.md, bad-input policy): unit to
/// 2 sqrt(epsilon), or not finite, which is not a misuse but has its own documented result (NaN).
template <class V, enable_if_linear<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool unit_or_not_finite(const V& v) noexcept {
    return is_unit(v) || !is_finite(v);
}
}  // namespace detail

// a / length(a), for vectors and quaternions. Defined for every input:
//   - zero gives zero (it has no direction; no NaN): the zero vector, the zero quaternion;
//   - values too small or too large to square (1e-30f, 1e30f) are rescaled first, so they still
//     give a unit result;
//   - a NaN or infinite component gives all-NaN components.
namespace detail {
/// normalize's rare cases: zero, squares that underflow or overflow, and non-finite input. Out of
/// line (ROTA_NOINLINE), so that the common case inlines into the caller's loop as a few
/// instructions (issue 19: the whole function out of line cost more than the arithmetic).
template <class V>
[[nodiscard]] ROTA_NOINLINE V normalize_rare(const V& a) noexcept {
    using T = typename V::value_type;
    if (detail::is_nan(dot(a, a))) return detail::all_nan<V>();
    const T largest = detail::max_abs_component(a, detail::indices<V>{});
    if (detail::exactly_equal(largest, T(0))) return detail::zero<V>();
    if (largest > detail::max_finite<T>) return detail::all_nan<V>();
    const V scaled = a / largest;  // the largest component is now +-1: its square neither under- nor overflows
    return scaled / std::sqrt(dot(scaled, scaled));
}
#if ROTA_SIMD_PACKED4_FLOAT
/// normalize_rare(a) of a 16-byte V (quatf) in one register: the common case's register, so that
/// the two paths join without moving the result (returned as a V, two halves, clang joined them
/// with two shuffles on the common path).
template <class V>
[[nodiscard]] ROTA_NOINLINE simd4::f4 normalize_rare4(const V& a) noexcept {
    const V r = normalize_rare(a);
    return simd4::load(&r);
}
#endif
/// a / s component by component; four floats (vec4f, quatf) in one register where the build has
/// vector extensions (the same bits: each lane is one IEEE division).
template <class V>
[[nodiscard]] ROTA_KERNEL V divide(const V& a, typename V::value_type s) noexcept {
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<typename V::value_type, float> && V::dimension == 4 && sizeof(V) == 16) {
        V r;
        simd4::scale<true>(&a, s, &r);
        return r;
    }
#endif
    return a / s;
}

/// True for the types whose normalize sums |a|^2 pairwise, (x^2 + y^2) + (z^2 + w^2), instead of
/// dot's left-to-right order: quaternions (core/quat.hpp), whose register form sums that way.
template <class V>
struct pairwise_norm : std::false_type {};
/// a . b of four-component values summed pairwise, (x x' + y y') + (z z' + w w'): the order of
/// the quaternion register forms (normalize, inverse, nlerp's shortest-path test).
template <class V>
[[nodiscard]] ROTA_KERNEL constexpr typename V::value_type pairwise_dot(const V& a, const V& b) noexcept {
    return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}
/// |a|^2 in normalize's order: pairwise where pairwise_norm<V>, else dot(a, a).
template <class V>
[[nodiscard]] ROTA_FUNC constexpr typename V::value_type normalize_norm2(const V& a) noexcept {
    if constexpr (pairwise_norm<V>::value) {
        return pairwise_dot(a, a);
    } else {
        return dot(a, a);
    }
}
}  // namespace detail

/// a / length(a), for vectors and quaternions. Defined for every input: zero gives zero (it has no
/// direction; no NaN); values too small or too large to square (1e-30f, 1e30f) are rescaled first, so
/// they still give a unit result; a NaN or infinite component gives all-NaN components. A
/// quaternion's |q|^2 is summed as (x^2 + y^2) + (z^2 + w^2) (one 16-byte register for quatf).
template <class V, detail::enable_if_linear<V> = 0>
[[nodiscard]] ROTA_KERNEL V normalize(const V& a) noexcept {
    using T = typename V::value_type;
#if ROTA_SIMD_PACKED4_FLOAT
    if constexpr (std::is_same_v<T, float> && detail::pairwise_norm<V>::value) {
        detail::simd4::f4 r;
        if (!detail::simd4::normalize_quat(detail::simd4::load(&a), r)) r = detail::normalize_rare4(a);
        V out;
        detail::simd4::store(&out, r);
        return out;
    }
#endif
    const T n2 = detail::normalize_norm2(a);
    if (n2 >= detail::min_normal<T> && n2 <= detail::max_finite<T>) return detail::divide(a, std::sqrt(n2));
    return detail::normalize_rare(a);
}

/// The cross product a x b (right-handed: cross(x, y) = z).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// The 2-D cross product a.x b.y - a.y b.x (the z of the 3-D cross product of (a, 0) and (b, 0)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T cross(const vec2<T>& a, const vec2<T>& b) noexcept {
    return a.x * b.y - a.y * b.x;
}

/// A unit vector perpendicular to v: normalize(v x e) with e the basis axis along which v has its
/// smallest |component| (x on ties, then y), so the cross product is never small relative to |v|.
/// Examples: z -> (0, 1, 0), x -> (0, 0, 1), y -> (0, 0, -1). Every direction is perpendicular to
/// the zero vector: it gives (1, 0, 0). NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> any_perpendicular(const vec3<T>& v) noexcept {
    const vec3<T> a = abs(v);
    const vec3<T> e =
        (a.x <= a.y && a.x <= a.z) ? vec3<T>{1, 0, 0} : (a.y <= a.z ? vec3<T>{0, 1, 0} : vec3<T>{0, 0, 1});
    const vec3<T> p = normalize(cross(v, e));
    return p == vec3<T>{} ? vec3<T>{1, 0, 0} : p;
}

/// \name Swizzles
///@{

/// Swizzles and homogeneous coordinates: xy(a) = (a.x, a.y), xyz(a) = (a.x, a.y, a.z) (the w of a
/// vec4 dropped, no division by it), to_vec4(a, w) = (a.x, a.y, a.z, w).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> xy(const vec3<T>& a) noexcept {
    return {a.x, a.y};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> xyz(const vec4<T>& a) noexcept {
    return {a.x, a.y, a.z};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec4<T> to_vec4(const vec3<T>& a, T w) noexcept {
    return {a.x, a.y, a.z, w};
}
///@}

}  // namespace rota
