// SPDX-License-Identifier: MIT
// rota/detail/lanes.hpp: the few operations rota's per-element kernels (slerp_kernel.hpp,
// polar_newton.hpp) use besides + - * /, as functions of a "lane type" T, so that one kernel serves
// every width: T is float or double (the scalar functions, and batch.hpp's portable loops, which
// compilers vectorise) or one of the SIMD types behind rota/detail/simd.hpp, which overload these
// helpers. Quaternions of lanes (four lanes x, y, z, w: quat<T> for scalars, lanes4<L> for SIMD
// registers) get the four operations the slerp kernel needs: dot4, flip4, chord4 and combine4.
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

// -x where d is negative, x elsewhere (d's sign decides; -0 and NaN do not flip).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T flip_sign_where_negative(T x, T d) noexcept {
    return d < T(0) ? -x : x;
}

// A quaternion whose components are lanes of L (a SIMD register each: structure of arrays).
template <class L>
struct lanes4 {
    L x, y, z, w;
};

// The quaternion operations of the slerp kernel, for any Q with lane fields x, y, z, w (quat<T>,
// lanes4<L>); simd.hpp's packed4 overloads them for one quaternion in one register.
//   dot4(a, b)          a . b, summed pairwise (a shorter dependency chain than left to right);
//   flip4(b, d)         b with every component's sign flipped where d < 0 (b onto a's side);
//   chord4(a, b)        |a - b|^2;
//   combine4(wa, a, wb, b)   wa a + wb b.
template <class Q>
[[nodiscard]] ROTA_FUNC constexpr auto dot4(const Q& a, const Q& b) noexcept {
    return mul_add(a.x, b.x, a.y * b.y) + mul_add(a.z, b.z, a.w * b.w);
}
template <class Q, class L>
[[nodiscard]] ROTA_FUNC constexpr Q flip4(const Q& b, const L& d) noexcept {
    return {flip_sign_where_negative(b.x, d), flip_sign_where_negative(b.y, d), flip_sign_where_negative(b.z, d),
            flip_sign_where_negative(b.w, d)};
}
template <class Q>
[[nodiscard]] ROTA_FUNC constexpr auto chord4(const Q& a, const Q& b) noexcept {
    const auto mx = a.x - b.x, my = a.y - b.y, mz = a.z - b.z, mw = a.w - b.w;
    return mul_add(mx, mx, my * my) + mul_add(mz, mz, mw * mw);
}
template <class Q, class L>
[[nodiscard]] ROTA_FUNC constexpr Q combine4(const L& wa, const Q& a, const L& wb, const Q& b) noexcept {
    return {mul_add(wa, a.x, wb * b.x), mul_add(wa, a.y, wb * b.y), mul_add(wa, a.z, wb * b.z),
            mul_add(wa, a.w, wb * b.w)};
}

}  // namespace rota::detail
