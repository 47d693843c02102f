// SPDX-License-Identifier: MIT
// Shared test support: doctest printing of rota's types, error bounds, a seeded generator and the
// elementary rotations (comparators: compare.hpp; cameras: view_cases.hpp).
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <rota/io.hpp>
#include <rota/rota.hpp>
#include <sstream>
#include <string>

#include "compare.hpp"

namespace rota_test {

// Every value printed with enough digits to round-trip.
template <class X>
std::string to_string(const X& x) {
    std::ostringstream out;
    out.precision(std::numeric_limits<long double>::max_digits10);
    out << x;
    return out.str();
}

// Machine epsilon of T as a long double, for bounds computed in long double.
template <class T>
constexpr long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());

// Unit roundoff u = epsilon / 2 and Higham's gamma_n = n u / (1 - n u), the bound on the relative
// error of n floating-point operations in sequence (Higham, "Accuracy and Stability of Numerical
// Algorithms", 2nd ed., Lemma 3.1).
template <class T>
constexpr long double unit_roundoff = static_cast<long double>(std::numeric_limits<T>::epsilon()) / 2;

template <class T>
constexpr long double u = unit_roundoff<T>;

// The quiet NaN of T.
template <class T>
T nan_v() {
    return std::numeric_limits<T>::quiet_NaN();
}

template <class T>
constexpr long double gamma(int n) {
    return n * unit_roundoff<T> / (1 - n * unit_roundoff<T>);
}

// The active elementary rotation matrices from cos and sin, as the lecture writes them (the
// reference for rota's rotation_x/y/z, which are quaternions).
template <class T>
rota::mat3<T> rx(T a) {
    const T c = std::cos(a), s = std::sin(a);
    return rota::mat3<T>::from_rows({1, 0, 0}, {0, c, -s}, {0, s, c});
}
template <class T>
rota::mat3<T> ry(T a) {
    const T c = std::cos(a), s = std::sin(a);
    return rota::mat3<T>::from_rows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
}
template <class T>
rota::mat3<T> rz(T a) {
    const T c = std::cos(a), s = std::sin(a);
    return rota::mat3<T>::from_rows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}

// The value of a `_checked` result, with its flag copied to `degenerate`.
template <class V>
V take(const rota::checked<V>& c, bool& degenerate) {
    degenerate = c.degenerate;
    return c.value;
}

// splitmix64 (Steele, Lea, Flood 2014): deterministic on every platform, unlike the standard
// distributions, so the same seed gives the same cases everywhere.
class rng {
public:
    explicit rng(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    // Uniform in [lo, hi), computed in long double then rounded to T.
    template <class T>
    T uniform(T lo, T hi) {
        const long double u = static_cast<long double>(next() >> 11) * 0x1.0p-53L;
        return static_cast<T>(ld(lo) + (ld(hi) - ld(lo)) * u);
    }

    template <class T>
    rota::vec3<T> vec3_in(T lo, T hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    template <class T>
    rota::vec4<T> vec4_in(T lo, T hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    template <class T>
    rota::quat<T> quat_in(T lo, T hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    template <class T>
    rota::mat3<T> mat3_in(T lo, T hi) {
        return rota::mat3<T>::from_cols(vec3_in(lo, hi), vec3_in(lo, hi), vec3_in(lo, hi));
    }
    template <class T>
    rota::mat4<T> mat4_in(T lo, T hi) {
        return rota::mat4<T>::from_cols(vec4_in(lo, hi), vec4_in(lo, hi), vec4_in(lo, hi), vec4_in(lo, hi));
    }

    // A uniformly distributed unit quaternion (Shoemake, "Uniform random rotations", Graphics Gems
    // III), computed in long double and rounded to T.
    template <class T>
    rota::quat<T> unit_quat() {
        const long double u1 = uniform(0.0L, 1.0L), u2 = uniform(0.0L, 1.0L), u3 = uniform(0.0L, 1.0L);
        const long double a = std::sqrt(1 - u1), b = std::sqrt(u1), two_pi = 6.283185307179586476925286766559L;
        return {static_cast<T>(a * std::sin(two_pi * u2)), static_cast<T>(a * std::cos(two_pi * u2)),
                static_cast<T>(b * std::sin(two_pi * u3)), static_cast<T>(b * std::cos(two_pi * u3))};
    }

    // A uniformly distributed unit vector (normalised in long double).
    template <class T>
    rota::vec3<T> unit_vec3() {
        for (;;) {
            const rota::vec3<long double> v = vec3_in(-1.0L, 1.0L);
            const long double n2 = rota::dot(v, v);
            if (n2 > 1e-4L && n2 <= 1) return rota::cast<T>(v / std::sqrt(n2));
        }
    }

private:
    std::uint64_t state_;
};

}  // namespace rota_test

namespace doctest {
template <class T>
struct StringMaker<rota::vec2<T>> {
    static String convert(const rota::vec2<T>& v) { return rota_test::to_string(v).c_str(); }
};
template <class T>
struct StringMaker<rota::vec3<T>> {
    static String convert(const rota::vec3<T>& v) { return rota_test::to_string(v).c_str(); }
};
template <class T>
struct StringMaker<rota::vec4<T>> {
    static String convert(const rota::vec4<T>& v) { return rota_test::to_string(v).c_str(); }
};
template <class T>
struct StringMaker<rota::quat<T>> {
    static String convert(const rota::quat<T>& q) { return rota_test::to_string(q).c_str(); }
};
template <class T>
struct StringMaker<rota::mat3<T>> {
    static String convert(const rota::mat3<T>& m) { return rota_test::to_string(m).c_str(); }
};
template <class T>
struct StringMaker<rota::mat4<T>> {
    static String convert(const rota::mat4<T>& m) { return rota_test::to_string(m).c_str(); }
};
}  // namespace doctest

// The floating-point types every templated test runs with.
#define ROTA_TEST_SCALARS float, double, long double
