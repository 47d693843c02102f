// SPDX-License-Identifier: MIT
// tests/reference/precision.hpp: the precision types of rota's independent reference (rota_ref) and
// overloaded math functions for them. Nothing here (or anywhere in tests/reference) includes rota.
//
// R is `long double` (x87 80-bit on x86-64: 64-bit mantissa, eps = 1.08e-19) or `__float128`
// (IEEE binary128 through libquadmath: 113-bit mantissa, eps = 1.93e-34). `rota_ref::hp` is the
// highest precision available:
//   - __float128 when the compiler has it (__SIZEOF_FLOAT128__, g++ and clang++ on x86-64) and GNU
//     extensions are on (-std=gnu++17; link with -lquadmath). quadmath.h is used when the compiler
//     finds it (g++); otherwise (clang++) the libquadmath functions are declared here;
//   - long double otherwise: strict -std=c++17 (__STRICT_ANSI__; g++ rejects the Q literals and
//     quadmath.h there), targets without __float128 (aarch64, where long double already is
//     binary128), or when ROTA_REF_NO_FLOAT128 is defined.
// ROTA_REF_HAS_FLOAT128 says which (1 or 0). The wrappers rota_ref::sin, cos, ... take exactly
// long double or __float128: pass an R, never a double or an int (that call would be ambiguous).
#pragma once

#include <cfloat>
#include <cmath>

#if !defined(ROTA_REF_NO_FLOAT128) && defined(__SIZEOF_FLOAT128__) && !defined(__STRICT_ANSI__) && \
    (defined(__x86_64__) || defined(__i386__))
#define ROTA_REF_HAS_FLOAT128 1
#if __has_include(<quadmath.h>)
#include <quadmath.h>
#else
// clang++ does not search GCC's private include directory, where quadmath.h lives: declare the few
// libquadmath functions used here (the same declarations as quadmath.h's; link with -lquadmath).
extern "C" {
__float128 sinq(__float128) noexcept;
__float128 cosq(__float128) noexcept;
__float128 tanq(__float128) noexcept;
__float128 asinq(__float128) noexcept;
__float128 acosq(__float128) noexcept;
__float128 atanq(__float128) noexcept;
__float128 atan2q(__float128, __float128) noexcept;
__float128 sqrtq(__float128) noexcept;
__float128 cbrtq(__float128) noexcept;
__float128 expq(__float128) noexcept;
__float128 logq(__float128) noexcept;
__float128 fabsq(__float128) noexcept;
__float128 hypotq(__float128, __float128) noexcept;
__float128 fmodq(__float128, __float128) noexcept;
__float128 copysignq(__float128, __float128) noexcept;
__float128 scalbnq(__float128, int) noexcept;
__float128 nanq(const char*) noexcept;
int isnanq(__float128) noexcept;
int isinfq(__float128) noexcept;
int finiteq(__float128) noexcept;
}
#endif
#else
#define ROTA_REF_HAS_FLOAT128 0
#endif

namespace rota_ref {

#if ROTA_REF_HAS_FLOAT128
using hp = __float128;
#else
using hp = long double;
#endif

// ---- math functions, long double ------------------------------------------------------------------

inline long double sin(long double x) {
    return std::sin(x);
}
inline long double cos(long double x) {
    return std::cos(x);
}
inline long double tan(long double x) {
    return std::tan(x);
}
inline long double asin(long double x) {
    return std::asin(x);
}
inline long double acos(long double x) {
    return std::acos(x);
}
inline long double atan(long double x) {
    return std::atan(x);
}
inline long double atan2(long double y, long double x) {
    return std::atan2(y, x);
}
inline long double sqrt(long double x) {
    return std::sqrt(x);
}
inline long double cbrt(long double x) {
    return std::cbrt(x);
}
inline long double exp(long double x) {
    return std::exp(x);
}
inline long double log(long double x) {
    return std::log(x);
}
inline long double abs(long double x) {
    return std::fabs(x);
}
inline long double hypot(long double x, long double y) {
    return std::hypot(x, y);
}
inline long double fmod(long double x, long double y) {
    return std::fmod(x, y);
}
inline long double copysign(long double x, long double y) {
    return std::copysign(x, y);
}
inline bool isnan(long double x) {
    return std::isnan(x);
}
inline bool isinf(long double x) {
    return std::isinf(x);
}
inline bool isfinite(long double x) {
    return std::isfinite(x);
}

// ---- math functions, __float128 (libquadmath) -----------------------------------------------------

#if ROTA_REF_HAS_FLOAT128
inline __float128 sin(__float128 x) {
    return sinq(x);
}
inline __float128 cos(__float128 x) {
    return cosq(x);
}
inline __float128 tan(__float128 x) {
    return tanq(x);
}
inline __float128 asin(__float128 x) {
    return asinq(x);
}
inline __float128 acos(__float128 x) {
    return acosq(x);
}
inline __float128 atan(__float128 x) {
    return atanq(x);
}
inline __float128 atan2(__float128 y, __float128 x) {
    return atan2q(y, x);
}
inline __float128 sqrt(__float128 x) {
    return sqrtq(x);
}
inline __float128 cbrt(__float128 x) {
    return cbrtq(x);
}
inline __float128 exp(__float128 x) {
    return expq(x);
}
inline __float128 log(__float128 x) {
    return logq(x);
}
inline __float128 abs(__float128 x) {
    return fabsq(x);
}
inline __float128 hypot(__float128 x, __float128 y) {
    return hypotq(x, y);
}
inline __float128 fmod(__float128 x, __float128 y) {
    return fmodq(x, y);
}
inline __float128 copysign(__float128 x, __float128 y) {
    return copysignq(x, y);
}
inline bool isnan(__float128 x) {
    return isnanq(x) != 0;
}
inline bool isinf(__float128 x) {
    return isinfq(x) != 0;
}
inline bool isfinite(__float128 x) {
    return finiteq(x) != 0;
}
#endif

// ---- constants ------------------------------------------------------------------------------------

template <class R>
struct constants;

template <>
struct constants<long double> {
    static long double epsilon() { return LDBL_EPSILON; }
    static long double min_normal() { return LDBL_MIN; }
    static long double max() { return LDBL_MAX; }
    static long double infinity() { return HUGE_VALL; }
    static long double quiet_nan() { return std::nanl(""); }
    static long double pi() { return 3.141592653589793238462643383279502884L; }
};

#if ROTA_REF_HAS_FLOAT128
// Built without quadmath.h's Q-suffixed macros (a GNU extension that -Wpedantic reports, and absent
// when quadmath.h is not found): 2^-112, 2^-16382, (2 - 2^-112) 2^16383, and acosq(-1), which
// libquadmath returns as pi correctly rounded.
template <>
struct constants<__float128> {
    static __float128 epsilon() { return scalbnq(1, -112); }
    static __float128 min_normal() { return scalbnq(1, -16382); }
    static __float128 max() { return scalbnq(2 - scalbnq(1, -112), 16383); }
    static __float128 infinity() { return static_cast<__float128>(HUGE_VALL); }
    static __float128 quiet_nan() { return nanq(""); }
    static __float128 pi() { return acosq(-1); }
};
#endif

// The distance from 1 to the next R (2^-63 for x87 long double, 2^-112 for binary128).
template <class R>
inline R epsilon() {
    return constants<R>::epsilon();
}
template <class R>
inline R min_normal() {
    return constants<R>::min_normal();
}
template <class R>
inline R infinity() {
    return constants<R>::infinity();
}
template <class R>
inline R quiet_nan() {
    return constants<R>::quiet_nan();
}
// pi correctly rounded to R.
template <class R>
inline R pi() {
    return constants<R>::pi();
}

template <class R>
inline R sqr(R x) {
    return x * x;
}
template <class R>
inline R min(R a, R b) {
    return b < a ? b : a;
}
template <class R>
inline R max(R a, R b) {
    return a < b ? b : a;
}
template <class R>
inline R clamp(R x, R lo, R hi) {
    return x < lo ? lo : (hi < x ? hi : x);
}

}  // namespace rota_ref
