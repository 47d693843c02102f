// SPDX-License-Identifier: MIT
// rota/rotation/random.hpp: uniformly distributed random rotations (the Haar measure on SO(3)) and
// random unit vectors (uniform on the sphere), from any C++ uniform random bit generator.
//
// random_rotation<T>(g) is Shoemake's method (K. Shoemake, "Uniform Random Rotations", Graphics
// Gems III, 1992): three uniform numbers u1, u2, u3 in [0, 1) give the unit quaternion
//   (sqrt(1 - u1) sin(2 pi u2), sqrt(1 - u1) cos(2 pi u2), sqrt(u1) sin(2 pi u3), sqrt(u1) cos(2 pi u3)),
// uniform on the 3-sphere, hence (q and -q being one rotation) uniform on SO(3). Its rotation angle
// theta has the density (1 - cos theta) / pi on [0, pi] and the CDF (theta - sin theta) / pi; its
// axis is uniform on the sphere. The naive ways are not uniform (drake#10319): three uniform Euler
// angles crowd the rotations near the poles of the middle axis, a uniform axis with a uniform angle
// over-weights small angles, and normalising a random matrix or a box-uniform 4-vector is biased.
// random_unit_vector<T>(g) uses Archimedes' hat-box theorem: z uniform in [-1, 1] and an azimuth
// uniform in [0, 2 pi) give a uniform point of the sphere (E. W. Weisstein, "Sphere Point Picking",
// MathWorld; G. Marsaglia, Ann. Math. Statist. 43(2), 1972, for the rejection alternative).
//
// The generator: any type meeting std::uniform_random_bit_generator's requirements (std::mt19937,
// std::mt19937_64, std::minstd_rand, PCG, ...). rota does not use std::uniform_real_distribution,
// whose output differs between standard libraries: the uniform numbers are made here from the raw
// bits (detail::uniform_unit_interval), so a given generator and seed give the same rotations on
// every platform, to the rounding of sin and cos. The generator's call must not throw (these
// functions are noexcept). Quaternions are {x, y, z, w} (core/quat.hpp); rotations are active.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

namespace detail {

// The number of random bits a draw of g carries when g's range is a power of two (0 otherwise).
ROTA_EXEC_CHECK_DISABLE
template <class URBG>
[[nodiscard]] ROTA_FUNC constexpr int power_of_two_bits() noexcept {
    const unsigned long long span = static_cast<unsigned long long>(URBG::max() - URBG::min());
    if ((span & (span + 1)) != 0) return 0;  // span + 1 is not a power of two
    int bits = 0;
    for (unsigned long long s = span; s != 0; s >>= 1) ++bits;
    return bits;
}

// A uniform number in [0, 1), a multiple of 2^-d with d = min(digits of T, 64): every multiple in
// [0, 1) has the same probability 2^-d when g's range is a power of two (the bits of
// ceil(d / bits) draws, concatenated; exact), and within a relative 2^-64 of it otherwise (the draws
// as digits base (max - min + 1), enough of them for 64 bits, in long double; no rejection loop, so
// the number of draws is fixed).
ROTA_EXEC_CHECK_DISABLE
template <class T, class URBG>
[[nodiscard]] ROTA_FUNC T uniform_unit_interval(URBG& g) noexcept {
    static_assert(URBG::max() > URBG::min(), "rota: the random bit generator must have more than one value");
    constexpr int d = std::numeric_limits<T>::digits < 64 ? std::numeric_limits<T>::digits : 64;
    using bits_t = unsigned long long;
    constexpr bits_t mask = d == 64 ? ~bits_t(0) : (bits_t(1) << d) - 1;
    constexpr int b = power_of_two_bits<URBG>();
    bits_t bits = 0;
    if constexpr (b >= 64) {
        bits = static_cast<bits_t>(g() - URBG::min());
    } else if constexpr (b > 0) {
        for (int have = 0; have < d; have += b) bits = (bits << b) | static_cast<bits_t>(g() - URBG::min());
    } else {
        using wide = widest_float;  // long double (double in device code: 53 bits of the 64 exact)
        const wide base = static_cast<wide>(URBG::max() - URBG::min()) + wide(1);
        const wide two_to_64 = wide(0x1p64);
        wide x = 0, scale = 1;
        while (scale < two_to_64) {  // at most 64 draws (base >= 2)
            x = x * base + static_cast<wide>(g() - URBG::min());
            scale *= base;
        }
        const wide f = std::floor(x / scale * two_to_64);  // in [0, 2^64]
        bits = f >= two_to_64 ? ~bits_t(0) : static_cast<bits_t>(f);
        bits >>= 64 - d;
    }
    // (bits & mask) < 2^d converts to T exactly (d <= digits of T); dividing by 2^d is exact too.
    constexpr widest_float two_to_d = d == 64 ? widest_float(0x1p64) : static_cast<widest_float>(bits_t(1) << d);
    return static_cast<T>(bits & mask) / static_cast<T>(two_to_d);
}

}  // namespace detail

/// A uniformly distributed random rotation (the Haar measure on SO(3)) by Shoemake's method (see the
/// header comment): three uniform numbers from g, two sin/cos pairs and two square roots; the result
/// is unit to within 4 u (u = epsilon / 2) and covers both signs q, -q. Call it as
/// random_rotation<float>(g). Reproducible for a given generator and seed (see the header comment).
ROTA_EXEC_CHECK_DISABLE
template <class T, class URBG>
[[nodiscard]] ROTA_FUNC quat<T> random_rotation(URBG& g) noexcept {
    const T u1 = detail::uniform_unit_interval<T>(g);
    const T u2 = detail::uniform_unit_interval<T>(g);
    const T u3 = detail::uniform_unit_interval<T>(g);
    // 1 - u1 is exact: u1 is a multiple of 2^-d in [0, 1).
    const T a = std::sqrt(T(1) - u1), b = std::sqrt(u1);
    const T t2 = two_pi<T> * u2, t3 = two_pi<T> * u3;
    return {a * std::sin(t2), a * std::cos(t2), b * std::sin(t3), b * std::cos(t3)};
}

/// A uniformly distributed random unit vector, by Archimedes' hat-box theorem (see the header
/// comment): z = 1 - 2 u1 uniform in (-1, 1], r = sqrt(1 - z^2) computed as 2 sqrt(u1 (1 - u1))
/// (no cancellation near the poles), azimuth 2 pi u2: (r cos, r sin, z), unit to within 4 u. Call it
/// as random_unit_vector<double>(g).
ROTA_EXEC_CHECK_DISABLE
template <class T, class URBG>
[[nodiscard]] ROTA_FUNC vec3<T> random_unit_vector(URBG& g) noexcept {
    const T u1 = detail::uniform_unit_interval<T>(g);
    const T u2 = detail::uniform_unit_interval<T>(g);
    const T z = T(1) - T(2) * u1;  // exact (u1 is a multiple of 2^-d)
    const T r = T(2) * std::sqrt(u1 * (T(1) - u1));
    const T phi = two_pi<T> * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace rota
