// SPDX-License-Identifier: MIT
// rota/detail/lane_math.hpp: sine and cosine over a lane type (lanes.hpp: float, double, or the
// SIMD lanes of simd_lanes.hpp), for the batch operations that need them on every element
// (batch::to_quat of Euler angles, the deformers). Compilers do not vectorise std::sin / std::cos
// (without -ffast-math and a vector math library), so these are written out:
//   - Cody-Waite reduction: k = nearest integer to x 2/pi, r = x - k pi/2 with pi/2 in three parts
//     (c1 + c2 + c3, c1 and c2 short enough that k c1 and k c2 are exact within the range), so
//     |r| <= pi/4 (a hair more when x 2/pi rounds), r off by < 5e-11 (float) / 1e-25 (double);
//   - the Taylor series of sin r and cos r on |r| <= pi/4, cut where the remainder is below
//     1/50 of an ulp (sin: r^11/11! = 1.8e-9 relative for float, r^19/19! = 8e-20 for double;
//     cos: r^12/12! = 1.2e-10, r^18/18! = 2e-18), by Horner's rule in r^2;
//   - the quadrant k mod 4 from the low bits of the rounded x 2/pi (the magic-number rounding
//     leaves k in the low mantissa bits), which swaps sin and cos and sets their signs.
// Error: at most ~2 ulps of 1 (absolute) against the exact values, relative ~2 ulps away from the
// zeros. Valid for |x| <= sincos_limit<T> (float 8192, double 2^20); the callers route other
// lanes (and NaN, infinity) to std::sin / std::cos. Not public API.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "../config.hpp"
#include "lanes.hpp"

#if ROTA_SIMD_VECTORS
// These templates take simd_lanes.hpp's registers too: see the note on -Wpsabi there.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace rota::detail {

// pi/2 = c1 + c2 + c3 (split from the 40-digit value 1.570796326794896619231321691639751442; c1 and
// c2 short enough that k c1 and k c2 are exact within the range), the rounding constant
// 1.5 2^(p-1) (x 2/pi + it rounds to an integer, the integer in its low bits) and the range.
template <class S>
struct sincos_constants;
template <>
struct sincos_constants<float> {
    static constexpr float c1 = 0x1.92p0f;        // pi/2 to 11 bits (8 of them significant)
    static constexpr float c2 = 0x1.fb4p-12f;     // the next 11 bits
    static constexpr float c3 = 0x1.4442d2p-24f;  // the rest, rounded: c1 + c2 + c3 - pi/2 = -1.7e-15
    static constexpr float round = 0x1.8p23f;     // 1.5 2^23
    static constexpr float limit = 8192.0f;       // |k| <= 5216 < 2^13: k c1, k c2 exact
};
template <>
struct sincos_constants<double> {
    static constexpr double c1 = 0x1.921fb544p0;         // pi/2 to 33 bits
    static constexpr double c2 = 0x1.0b4611a6p-34;       // the next 33 bits
    static constexpr double c3 = 0x1.3198a2e037073p-69;  // the rest, rounded: sum - pi/2 = 1e-37
    static constexpr double round = 0x1.8p52;            // 1.5 2^52
    static constexpr double limit = 1048576.0;           // |k| <= 667544 < 2^20: k c1, k c2 exact
};

template <class S>
inline constexpr S sincos_limit = sincos_constants<S>::limit;

// The low bits of the rounded value y = k + 1.5 2^(p-1), as an integer of the same width (scalar
// overload; simd_lanes.hpp overloads it for registers): bit 0 = k odd, bit 1 = k mod 4 >= 2.
[[nodiscard]] ROTA_FUNC std::uint32_t rounded_bits(float y) noexcept {
    std::uint32_t b;
    std::memcpy(&b, &y, sizeof b);
    return b;
}
[[nodiscard]] ROTA_FUNC std::uint64_t rounded_bits(double y) noexcept {
    std::uint64_t b;
    std::memcpy(&b, &y, sizeof b);
    return b;
}
// a where bit `bit` of `bits` is set, b elsewhere (scalars; simd_lanes.hpp has the register form).
[[nodiscard]] ROTA_FUNC float select_bit(std::uint32_t bits, unsigned bit, float a, float b) noexcept {
    return (bits & bit) != 0 ? a : b;
}
[[nodiscard]] ROTA_FUNC double select_bit(std::uint64_t bits, unsigned bit, double a, double b) noexcept {
    return (bits & bit) != 0 ? a : b;
}

// A run-time scalar in every lane (simd_lanes.hpp's registers overload it).
template <class V, class T>
[[nodiscard]] ROTA_FUNC std::enable_if_t<std::is_same_v<V, T>, V> splat(T s) noexcept {
    return s;
}

// Taylor coefficients (-1)^n / (2n+1)! and (-1)^n / (2n)!, highest first, of sin r / r - 1 and
// cos r - 1 in r^2, as many as the header comment's cut-off needs.
template <class S>
struct sincos_series;
template <>
struct sincos_series<float> {
    static constexpr float sin[4] = {1.0f / 362880, -1.0f / 5040, 1.0f / 120, -1.0f / 6};
    static constexpr float cos[5] = {-1.0f / 3628800, 1.0f / 40320, -1.0f / 720, 1.0f / 24, -0.5f};
};
template <>
struct sincos_series<double> {
    static constexpr double sin[8] = {
        1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0,
        1.0 / 362880.0,          -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0};
    static constexpr double cos[8] = {1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0,
                                      1.0 / 40320.0,          -1.0 / 720.0,         1.0 / 24.0,        -0.5};
};

template <class L, class S, std::size_t M>
[[nodiscard]] ROTA_KERNEL L horner_high_first(const S (&c)[M], const L& z) noexcept {
    L p = L(c[0]);
    ROTA_UNROLL for (std::size_t i = 1; i < M; ++i) p = mul_add(p, z, L(c[i]));
    return p;
}

// s = sin x, c = cos x for |x| <= sincos_limit (see the header comment); other x: unspecified.
template <class L>
ROTA_KERNEL void sincos_lanes(const L& x, L& s, L& c) noexcept {
    using S = typename lane_scalar<L>::type;
    using k = sincos_constants<S>;
    using series = sincos_series<S>;
    const L y = mul_add(x, L(S(0.636619772367581343075535053490057448L)), L(k::round));  // k + 1.5 2^(p-1)
    const auto bits = rounded_bits(y);
    const L n = y - L(k::round);  // k, exactly
    const L r = ((x - n * L(k::c1)) - n * L(k::c2)) - n * L(k::c3);
    const L z = r * r;
    const L sin_r = mul_add(r * z, horner_high_first(series::sin, z), r);
    const L cos_r = mul_add(z, horner_high_first(series::cos, z), L(S(1)));
    // quadrant k mod 4: 0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s)
    const L sin_x = select_bit(bits, 1u, cos_r, sin_r), cos_x = select_bit(bits, 1u, sin_r, cos_r);
    s = select_bit(bits, 2u, -sin_x, sin_x);
    c = select_bit(bits + 1u, 2u, -cos_x, cos_x);
}

}  // namespace rota::detail
