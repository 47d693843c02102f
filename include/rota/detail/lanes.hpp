// SPDX-License-Identifier: MIT
// rota/detail/lanes.hpp: the few operations rota's per-element kernels (slerp_kernel.hpp) use
// besides + - * /, as functions of a "lane type" T, so that one kernel serves every width: T is
// float or double (the scalar functions, and batch.hpp's portable loops, which compilers
// vectorise) or one of rota/detail/simd.hpp's SIMD types, which overload these helpers.
#pragma once

#include "../config.hpp"

namespace rota::detail {

// The element type of the lane type T.
template <class T>
struct lane_scalar {
    using type = T;
};

// a < b ? a : b: one minss-style instruction, a lane-wise select when vectorised; if either
// argument is NaN the result is b.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T min_of(T a, T b) noexcept {
    return a < b ? a : b;
}

// a * b + c in one expression (which compilers contract into a fused multiply-add where they
// may; the SIMD overloads always fuse).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T mul_add(T a, T b, T c) noexcept {
    return a * b + c;
}

// value where `replace` holds, x elsewhere, written as arithmetic: a loop over lanes stays free
// of branches (see opaque_constant). Exact when x is within a factor of two of value (value - x
// and the sum are then exact, Sterbenz), which is how the kernels use it.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T snap_where(bool replace, T value, T x) noexcept {
    return x + (replace ? T(1) : T(0)) * (value - x);  // GCC does not vectorise T(bool)
}

// The constant c, computed as c + 0 * x so that compilers cannot treat it as a constant: for
// finite x it is exactly c (and NaN for NaN x, which propagates anyway). A clamp against a true
// constant right before arithmetic lets GCC fold that arithmetic on the clamped branch, and then,
// under the default -ftrapping-math, it cannot if-convert the branch: a loop calling the kernel
// would not vectorise.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T opaque_constant(T c, T x) noexcept {
    return c + T(0) * x;
}

}  // namespace rota::detail
