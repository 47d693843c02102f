// SPDX-License-Identifier: MIT
// rota/detail/simd_packed.hpp: packed4<T>, one quaternion (x, y, z, w) in one 4-lane vector of the
// compilers' vector extensions (g++ and clang++; no intrinsics header, so including it costs no
// compile time), with the four quaternion operations of the slerp kernel (lanes.hpp: dot4, flip4,
// chord4, combine4). A single slerp call on packed4 does its dot product, chord and combination
// in a few vector instructions instead of sixteen scalar ones: 12-15% faster per call. Included
// only through simd.hpp, where config.hpp's ROTA_SIMD_PACKED4_* say the vectors are native: float
// with SSE2 or NEON (16 bytes), double with AVX (32 bytes; passed without AVX, g++ warns about the
// ABI, and split in two they gain nothing).
#pragma once

#include "simd.hpp"  // declares what this header specialises; includes it only where it applies

#if ROTA_SIMD_PACKED4_FLOAT
#include <type_traits>

#include "../config.hpp"
#include "../core/quat.hpp"

namespace rota::detail {

template <class T>
struct packed4_register;
template <>
struct packed4_register<float> {
    typedef float type __attribute__((vector_size(16)));
};
template <>
struct packed4_register<double> {
    typedef double type __attribute__((vector_size(32)));
};

template <>
struct has_packed4<float> : std::true_type {};
#if ROTA_SIMD_PACKED4_DOUBLE
template <>
struct has_packed4<double> : std::true_type {};
#endif

template <class T>
struct packed4 {
    using register_type = typename packed4_register<T>::type;
    register_type v;
    ROTA_KERNEL explicit packed4(register_type x) noexcept : v(x) {}
    ROTA_KERNEL explicit packed4(const quat<T>& q) noexcept : v{q.x, q.y, q.z, q.w} {}
    [[nodiscard]] ROTA_KERNEL quat<T> to_quat() const noexcept { return {v[0], v[1], v[2], v[3]}; }
};

template <class T>
[[nodiscard]] ROTA_KERNEL T dot4(packed4<T> a, packed4<T> b) noexcept {
    const typename packed4<T>::register_type p = a.v * b.v;
    return (p[0] + p[1]) + (p[2] + p[3]);
}
template <class T>
[[nodiscard]] ROTA_KERNEL packed4<T> flip4(packed4<T> b, T d) noexcept {
    return packed4<T>(d < T(0) ? -b.v : b.v);
}
template <class T>
[[nodiscard]] ROTA_KERNEL T chord4(packed4<T> a, packed4<T> b) noexcept {
    const typename packed4<T>::register_type m = a.v - b.v, p = m * m;
    return (p[0] + p[1]) + (p[2] + p[3]);
}
template <class T>
[[nodiscard]] ROTA_KERNEL packed4<T> combine4(T wa, packed4<T> a, T wb, packed4<T> b) noexcept {
    return packed4<T>(wa * a.v + wb * b.v);
}

}  // namespace rota::detail

#endif  // ROTA_SIMD_PACKED4_FLOAT
