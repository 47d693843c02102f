// SPDX-License-Identifier: MIT
// rota/detail/simd_core.hpp: the part of the SIMD door (simd.hpp) that core/ itself uses: one
// quaternion, or one column of a mat4f, in one 16-byte vector of the compilers' vector extensions
// (g++ >= 12, clang++; no intrinsics header), for the single-call products of core/mat.hpp and
// core/quat.hpp. Exists only where config.hpp's ROTA_SIMD_PACKED4_FLOAT is 1 (SSE2 or NEON, never
// in a CUDA / HIP pass nor with ROTA_NO_SIMD); the callers keep a scalar form beside it that
// evaluates every component in the same order, so both give the same bits (without contraction).
// It includes nothing of core (core includes it), so it works on the bytes of rota's plain
// aggregates through memcpy: a vec4<float> or quat<float> is four floats in x, y, z, w order.
// Not public API.
#pragma once

#include "../config.hpp"

#if ROTA_SIMD_PACKED4_FLOAT
#include <cstdint>

namespace rota::detail::simd4 {

typedef float f4 __attribute__((vector_size(16)));
typedef std::int32_t i4 __attribute__((vector_size(16)));

// The 16 bytes at p (a vec4<float> or quat<float>), and back.
[[nodiscard]] ROTA_KERNEL f4 load(const void* p) noexcept {
    f4 r;
    __builtin_memcpy(&r, p, sizeof(r));
    return r;
}
ROTA_KERNEL void store(void* p, f4 v) noexcept { __builtin_memcpy(p, &v, sizeof(v)); }

template <int I>
[[nodiscard]] ROTA_KERNEL f4 splat(f4 v) noexcept {
    return __builtin_shufflevector(v, v, I, I, I, I);
}
// x with the sign of lane 3 flipped (exact, as the scalar form's a - b = a + (-b)).
[[nodiscard]] ROTA_KERNEL f4 negate_w(f4 v) noexcept {
    return (f4)((i4)v ^ i4{0, 0, 0, INT32_MIN});
}

// Column sums c0 v.x + c1 v.y + c2 v.z + c3 v.w, left to right (mat4 * vec4, GLM's order).
[[nodiscard]] ROTA_KERNEL f4 column_sum(const f4 (&c)[4], f4 v) noexcept {
    return ((c[0] * splat<0>(v) + c[1] * splat<1>(v)) + c[2] * splat<2>(v)) + c[3] * splat<3>(v);
}

// out = a * b for 4x4 column-major float matrices (16 contiguous floats each; out may alias neither).
ROTA_KERNEL void mat4_product(const void* a, const void* b, void* out) noexcept {
    const char* pa = static_cast<const char*>(a);
    const char* pb = static_cast<const char*>(b);
    char* po = static_cast<char*>(out);
    const f4 c[4] = {load(pa), load(pa + 16), load(pa + 32), load(pa + 48)};
    store(po, column_sum(c, load(pb)));
    store(po + 16, column_sum(c, load(pb + 16)));
    store(po + 32, column_sum(c, load(pb + 32)));
    store(po + 48, column_sum(c, load(pb + 48)));
}
// out = m * v (m: 16 floats, v and out: 4).
ROTA_KERNEL void mat4_times(const void* m, const void* v, void* out) noexcept {
    const char* pm = static_cast<const char*>(m);
    const f4 c[4] = {load(pm), load(pm + 16), load(pm + 32), load(pm + 48)};
    store(out, column_sum(c, load(v)));
}

// The Hamilton product a b of two quaternions (x, y, z, w), in the scalar form's order
// (core/quat.hpp): ((a b.w + (a.w, a.w, a.w, -a.x) (b.x, b.y, b.z, b.x))
//                  + (a.y, a.z, a.x, -a.y) (b.z, b.x, b.y, b.y)) - (a.z, a.x, a.y, a.z) (b.y, b.z, b.x, b.z).
ROTA_KERNEL void quat_product(const void* pa, const void* pb, void* out) noexcept {
    const f4 a = load(pa), b = load(pb);
    const f4 t1 = a * splat<3>(b);
    const f4 t2 = negate_w(__builtin_shufflevector(a, a, 3, 3, 3, 0)) * __builtin_shufflevector(b, b, 0, 1, 2, 0);
    const f4 t3 = negate_w(__builtin_shufflevector(a, a, 1, 2, 0, 1)) * __builtin_shufflevector(b, b, 2, 0, 1, 1);
    const f4 t4 = __builtin_shufflevector(a, a, 2, 0, 1, 2) * __builtin_shufflevector(b, b, 1, 2, 0, 2);
    store(out, ((t1 + t2) + t3) - t4);
}

// q * s for each lane (nlerp's and normalize's final scaling), q / s when Divide.
template <bool Divide>
ROTA_KERNEL void scale(const void* q, float s, void* out) noexcept {
    const f4 v = load(q);
    store(out, Divide ? v / (f4{} + s) : v * (f4{} + s));
}

}  // namespace rota::detail::simd4

#endif  // ROTA_SIMD_PACKED4_FLOAT
