// SPDX-License-Identifier: MIT
// rota/batch.hpp: slerp and polar decomposition over arrays, the same results as the scalar
// functions (interpolate.hpp, polar.hpp) at a fraction of their cost per element.
//
//   batch::slerp(a, b, t, out, n)    out[i] = slerp(a[i], b[i], t[i]) for i < n
//   batch::slerp(a, b, t, out, n)    the same with one t for every pair (t a scalar)
//   batch::polar(m, out, n)          out[i] = polar(m[i]) for i < n
//
// Conventions: those of the scalar functions (quaternions {x, y, z, w}, column-major mat3,
// M = sign * rotation * stretch); the lecture sections are theirs ("Interpolation of Quaternion -
// SLERP", "Handling affine transformation: Polar Decomposition").
//
// How. The per-element kernels of rota/detail/slerp_kernel.hpp and rota/detail/polar_newton.hpp --
// the very code behind the scalar functions -- run per SIMD lane, without -ffast-math or
// -fno-math-errno (rota/detail/batch_slerp.hpp and batch_polar.hpp; the ISA-specific parts behind
// rota/detail/simd.hpp), at the level the CPU supports (see `level` below: on x86-64 the kernels
// are compiled for AVX2 and AVX-512 by target attributes and picked at run time):
//   - batch::slerp on registers (AVX-512: 16 floats or 8 doubles; AVX2: 8 or 4; SSE2, NEON: 4
//     floats), the quaternions transposed in registers per load, in four short passes over up to 16
//     registers; batch::polar's float records move in and out of its structure-of-arrays blocks by
//     8 x 8 transposes at AVX2 and AVX-512;
//   - otherwise (and for whatever the first path hands back), blocks of 32 (float) or 16 (double)
//     elements are copied into structure-of-arrays form (one array per component), the kernels
//     run over the block's lanes in plain loops with fixed trip counts, which GCC and clang
//     vectorise at -O2 for the level's instruction set, and the results are copied back.
//     ROTA_NO_SIMD keeps this path only, compiled for the build's own target.
// Lanes the fast path does not cover are redone one by one with the scalar function: slerp lanes
// whose t is outside [0, 1] or NaN (the scalar slerp's libm path), polar lanes whose matrix is
// singular, numerically singular, zero or not finite (polar_svd, as polar() does). So the results
// are the scalar function's, to within its documented error bound (they are not always
// bit-identical: the vectorised code may contract a * b + c into a fused multiply-add where the
// scalar code does not, the SIMD slerp evaluates one polynomial by Horner's rule where the scalar
// one uses Estrin's, and the batch polar takes its square roots by arithmetic,
// detail::newton_sqrt, because std::sqrt does not vectorise under strict IEEE flags; the roots
// only set the Newton scaling, see polar_newton.hpp). Not included by rota.hpp (the SIMD path
// brings in the SIMD machinery and <atomic>).
//
// Arrays: any n (0 does nothing; a partial last block is padded internally), any alignment (the
// pointers need only the alignment of their element type), results hold under strict IEEE
// arithmetic. Memory: each call uses a fixed few KiB of stack, nothing on the heap.
// Aliasing: batch::slerp may run in place, out == a or out == b (exactly the same pointer; a
// block is read completely before it is written). Any other overlap between out and a or b gives
// unspecified values; out must not overlap t. batch::polar's out must not overlap m.
// Degenerate input: element by element that of the scalar function (NaN in, NaN out; slerp's t
// outside [0, 1] extrapolates; singular matrices are decomposed as polar() decomposes them). The
// batch functions check no precondition per element (that would cost a pass over the data): a
// non-unit quaternion gives the scalar function's result with assertions off.
// long double has no vectorised kernel here: the batch functions then loop over the scalar ones.
#pragma once

#include <atomic>
#include <cstddef>

#include "config.hpp"
#include "core/mat.hpp"
#include "core/quat.hpp"
#include "detail/batch_polar.hpp"
#include "detail/batch_slerp.hpp"
#include "interpolate/rotation.hpp"
#include "transform/polar.hpp"

namespace rota {

namespace batch {

// ---- the instruction set ----------------------------------------------------------------------------

// The instruction sets the batch functions have kernels for, in increasing order (docs/bench.md).
//   portable  plain loops, vectorised by the compiler for the translation unit's own target
//   sse2      4 floats per register (every x86-64); doubles run the portable loops
//   neon      4 floats per register (aarch64); doubles run the portable loops
//   avx2      8 floats or 4 doubles, with FMA (x86-64-v3)
//   avx512    16 floats or 8 doubles (AVX-512 F, DQ, VL, BW: x86-64-v4)
using level = detail::batch_level;

// The best level the running CPU supports, checked once (on x86-64 with g++ or clang++ the batch
// functions are compiled for AVX2 and AVX-512 as well, whatever the build's flags, and run the best
// one; elsewhere the level the build targets).
[[nodiscard]] inline level supported_level() noexcept {
    return detail::cpu_level();
}
// The level the batch functions run at now: supported_level(), lowered by the environment variable
// ROTA_BATCH_LEVEL (portable, sse2, neon, avx2 or avx512; read at the first call) or by force_level.
[[nodiscard]] inline level active_level() noexcept {
    return detail::active_batch_level();
}
// Runs the batch functions at `l` (at most supported_level(): a higher request is lowered), for
// tests and benchmarks of each level on one machine. Thread-safe; affects every thread.
inline void force_level(level l) noexcept {
    const level best = supported_level();
    detail::forced_batch_level().store(static_cast<int>(l < best ? l : best), std::memory_order_relaxed);
}
// Back to the default (ROTA_BATCH_LEVEL or supported_level()).
inline void reset_level() noexcept {
    detail::forced_batch_level().store(-1, std::memory_order_relaxed);
}
// "portable", "sse2", "neon", "avx2" or "avx512".
[[nodiscard]] inline const char* level_name(level l) noexcept {
    return detail::batch_level_name(l);
}

// ---- the operations -----------------------------------------------------------------------------------

// out[i] = slerp(a[i], b[i], t[i]) for i < n (interpolate.hpp: shortest path, exact ends, t outside
// [0, 1] extrapolates, NaN in gives NaN out; the same error bounds). In place: out may be a or b.
template <class T>
ROTA_FUNC void slerp(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        detail::batch_slerp_run(a, b, detail::batch_t_per_pair<T>{t}, out, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = detail::slerp_unchecked(a[i], b[i], t[i]);
    }
}

// out[i] = slerp(a[i], b[i], t) for i < n: one t for every pair (e.g. sampling two poses at one
// time). In place: out may be a or b.
template <class T>
ROTA_FUNC void slerp(const quat<T>* a, const quat<T>* b, T t, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        if (t >= T(0) && t <= T(1)) {
            detail::batch_slerp_run(a, b, detail::batch_t_shared<T>{t}, out, n);
            return;
        }
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = detail::slerp_unchecked(a[i], b[i], t);
}

// out[i] = polar(m[i]) for i < n (polar.hpp: M = sign * rotation * stretch, the same error bounds
// and degenerate cases). out must not overlap m.
template <class T>
ROTA_FUNC void polar(const mat3<T>* m, polar_result<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        detail::batch_polar_run(m, out, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = rota::polar(m[i]);
    }
}

}  // namespace batch

}  // namespace rota
