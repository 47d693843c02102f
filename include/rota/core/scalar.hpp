// SPDX-License-Identifier: MIT
// rota/core/scalar.hpp: constants and scalar helpers shared by every other header.
//
// Angles are in radians everywhere in rota; radians() and degrees() convert. The safe inverse
// trigonometric functions clamp their argument, because a dot product of unit vectors may come
// out as 1 + 1 ulp, and std::acos(1 + 1 ulp) is NaN.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../config.hpp"

namespace rota {

namespace detail {
template <class T>
inline constexpr bool is_scalar_v = std::is_floating_point_v<T>;

// x is NaN / x is neither NaN nor infinite: the only two tests rota makes on a scalar's class, in
// one place so that they stay right under every compiler flag. Where the compiler has
// __builtin_bit_cast (config.hpp's ROTA_HAS_BIT_CAST) they read the IEEE 754 bits (IEEE 754-2008,
// section 3.4: the exponent field all ones is infinity or NaN, NaN with a non-zero fraction), an
// integer test that -ffast-math (-ffinite-math-only) cannot fold to false the way it folds x != x;
// constexpr either way (std::isnan is not constexpr in C++17). Formats without a bit test here
// (long double as binary128 or double-double) and compilers without the builtin compare values.
namespace float_bits {
/// The x87 80-bit format: 64-bit significand with an explicit integer bit, then sign and exponent.
struct x87_extended {
    std::uint64_t significand;
    std::uint16_t sign_exponent;
};
template <class T>
inline constexpr bool bit_testable = ROTA_HAS_BIT_CAST&& std::numeric_limits<T>::is_iec559 &&
                                     ((std::numeric_limits<T>::digits == 24 && sizeof(T) == 4) ||
                                      (std::numeric_limits<T>::digits == 53 && sizeof(T) == 8) ||
                                      (std::numeric_limits<T>::digits == 64 && sizeof(T) == sizeof(x87_extended)));
/// 0: finite, 1: infinite, 2: NaN (only where bit_testable<T>).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr int classify(T x) noexcept {
#if ROTA_HAS_BIT_CAST
    if constexpr (std::numeric_limits<T>::digits == 24) {
        const std::uint32_t b = __builtin_bit_cast(std::uint32_t, x) & 0x7fffffffu;
        return b < 0x7f800000u ? 0 : (b == 0x7f800000u ? 1 : 2);
    } else if constexpr (std::numeric_limits<T>::digits == 53) {
        const std::uint64_t b = __builtin_bit_cast(std::uint64_t, x) & 0x7fffffffffffffffull;
        return b < 0x7ff0000000000000ull ? 0 : (b == 0x7ff0000000000000ull ? 1 : 2);
    } else {
        const x87_extended b = __builtin_bit_cast(x87_extended, x);
        if ((b.sign_exponent & 0x7fffu) != 0x7fffu) return 0;
        return (b.significand << 1) == 0 ? 1 : 2;  // the integer bit does not count
    }
#else
    return x != x ? 2 : (x - x == T(0) ? 0 : 1);
#endif
}
}  // namespace float_bits

/// a == b, where an exact comparison is meant (a sentinel such as 0 or 1, a result compared with an
/// input it may have passed through unchanged): the same result as ==, without the -Wfloat-equal
/// warning a consumer may have enabled (rota's headers are clean under it). Every exact comparison
/// of floating-point values in the headers goes through it.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool exactly_equal(T a, T b) noexcept {
#if defined(__GNUC__) && !defined(__CUDACC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
    return a == b;
#if defined(__GNUC__) && !defined(__CUDACC__)
#pragma GCC diagnostic pop
#endif
}

template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_nan(T x) noexcept {
    if constexpr (float_bits::bit_testable<T>)
        return float_bits::classify(x) == 2;
    else
        return !exactly_equal(x, x);
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] ROTA_FUNC constexpr bool is_finite(T x) noexcept {
    if constexpr (float_bits::bit_testable<T>)
        return float_bits::classify(x) == 0;
    else
        return exactly_equal(x - x, T(0));
}

/// sqrt(epsilon<T>) as a constant: the scale of rota's precondition tolerances (2 sqrt(epsilon) on
/// |q|^2 - 1 for "unit" inputs, about 7e-4 in float and 3e-8 in double).
template <class T>
inline constexpr T sqrt_epsilon = std::numeric_limits<T>::digits <= 24   ? T(3.4526698300124390840e-4L)
                                  : std::numeric_limits<T>::digits <= 53 ? T(1.4901161193847656250e-8L)
                                  : std::numeric_limits<T>::digits <= 64 ? T(3.2927225399135962334e-10L)
                                                                         : T(1.3877787807814456755e-17L);

/// The quiet NaN of T: every "no answer" result of rota is made of it (all_nan in vec.hpp, mat.hpp).
template <class T>
inline constexpr T nan = std::numeric_limits<T>::quiet_NaN();

/// numeric_limits<T>'s infinity(), max() and min() as constants: device code (CUDA, HIP) reads a
/// constant but cannot call those constexpr host functions (docs/cuda.md).
template <class T>
inline constexpr T infinity = std::numeric_limits<T>::infinity();
template <class T>
inline constexpr T max_finite = std::numeric_limits<T>::max();
template <class T>
inline constexpr T min_normal = std::numeric_limits<T>::min();

/// A parameter type that does not take part in template argument deduction, so that
/// f(vec2f{...}, 0.8) takes the 0.8 as a float.
template <class T>
struct non_deduced {
    using type = T;
};
template <class T>
using non_deduced_t = typename non_deduced<T>::type;
}  // namespace detail

/// The result of a `_checked` function (docs/design.md, bad-input policy): the plain function's
/// value, and whether a documented fallback had to be used for degenerate input.
template <class V>
struct checked {
    /// The plain function's result (with the fallback applied where `degenerate`).
    V value{};
    /// True when the input was degenerate and `value` is the documented fallback.
    bool degenerate{false};
};

/// \name Constants
///@{

/// pi, pi/2, 2 pi, sqrt(2) and 1/sqrt(2) in T (from 36-digit long double literals).
template <class T>
inline constexpr T pi = T(3.141592653589793238462643383279502884L);
template <class T>
inline constexpr T half_pi = T(1.570796326794896619231321691639751442L);
template <class T>
inline constexpr T two_pi = T(6.283185307179586476925286766559005768L);
template <class T>
inline constexpr T sqrt2 = T(1.414213562373095048801688724209698079L);
template <class T>
inline constexpr T inv_sqrt2 = T(0.707106781186547524400844362104849039L);
///@}

/// Machine epsilon: the distance from 1 to the next larger T.
template <class T>
inline constexpr T epsilon = std::numeric_limits<T>::epsilon();

/// An angle in degrees converted to radians: degrees * (pi / 180).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T radians(T degrees) noexcept {
    static_assert(detail::is_scalar_v<T>, "rota: radians() takes a floating-point angle");
    return degrees * (pi<T> / T(180));
}

/// An angle in radians converted to degrees: radians * (180 / pi).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T degrees(T radians) noexcept {
    static_assert(detail::is_scalar_v<T>, "rota: degrees() takes a floating-point angle");
    return radians * (T(180) / pi<T>);
}

/// x * x.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T square(T x) noexcept {
    return x * x;
}

/// clamp(x, lo, hi); NaN stays NaN (both comparisons are false), unlike std::clamp's contract.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T clamp(T x, T lo, T hi) noexcept {
    return x < lo ? lo : (x > hi ? hi : x);
}

/// \name Clamped inverse cosine and sine
///@{

/// acos and asin with the argument clamped to [-1, 1]: rounding never turns them into NaN.
/// They lose precision near |x| = 1 (acos(1 - e) ~ sqrt(2e)); rota's own code uses atan2 there.
template <class T>
[[nodiscard]] ROTA_FUNC T safe_acos(T x) noexcept {
    return std::acos(clamp(x, T(-1), T(1)));
}

template <class T>
[[nodiscard]] ROTA_FUNC T safe_asin(T x) noexcept {
    return std::asin(clamp(x, T(-1), T(1)));
}
///@}

/// sqrt of max(x, 0): for quantities that are >= 0 in exact arithmetic but may round below.
template <class T>
[[nodiscard]] ROTA_FUNC T safe_sqrt(T x) noexcept {
    return std::sqrt(x > T(0) ? x : T(0));
}

/// sin(x) / x, equal to 1 at 0. sin(x) / x is accurate for every x != 0; for x^2 < epsilon the
/// series 1 - x^2/6 is used instead, whose first dropped term x^4/120 is far below an ulp.
template <class T>
[[nodiscard]] ROTA_FUNC T sinc(T x) noexcept {
    const T x2 = x * x;
    if (x2 < epsilon<T>) return T(1) - x2 / T(6);
    return std::sin(x) / x;
}

/// The angle in (-pi, pi] equal to `angle` modulo 2 pi.
template <class T>
[[nodiscard]] ROTA_FUNC T wrap_angle(T angle) noexcept {
    const T wrapped = std::remainder(angle, two_pi<T>);
    return wrapped <= -pi<T> ? wrapped + two_pi<T> : wrapped;
}

}  // namespace rota
