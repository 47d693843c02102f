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
// How. Two paths, chosen at compile time, both running the per-element kernels of
// rota/detail/slerp_kernel.hpp and rota/detail/polar_newton.hpp -- the very code behind the
// scalar functions -- per SIMD lane, without -ffast-math or -fno-math-errno
// (rota/detail/batch_slerp.hpp and batch_polar.hpp; the ISA-specific parts behind
// rota/detail/simd.hpp):
//   - x86-64-v3 (config.hpp's ROTA_SIMD_AVX2: g++ or clang++ targeting AVX2 + FMA): batch::slerp
//     runs the kernel on AVX registers (8 floats or 4 doubles), 8 (4) quaternions transposed in
//     registers per load, in four short passes over up to 16 registers; batch::polar moves float
//     records in and out of its structure-of-arrays blocks by 8 x 8 transposes;
//   - otherwise (and for whatever the first path hands back), blocks of 32 (float) or 16 (double)
//     elements are copied into structure-of-arrays form (one array per component), the kernels
//     run over the block's lanes in plain loops with fixed trip counts, which GCC and clang
//     vectorise at -O2, and the results are copied back. ROTA_NO_SIMD keeps this path only.
// Lanes the fast path does not cover are redone one by one with the scalar function: slerp lanes
// whose t is outside [0, 1] or NaN (the scalar slerp's libm path), polar lanes whose matrix is
// singular, numerically singular, zero or not finite (polar_svd, as polar() does). So the results
// are the scalar function's, to within its documented error bound (they are not always
// bit-identical: the vectorised code may contract a * b + c into a fused multiply-add where the
// scalar code does not, the SIMD slerp evaluates one polynomial by Horner's rule where the scalar
// one uses Estrin's, and the batch polar takes its square roots by arithmetic,
// detail::newton_sqrt, because std::sqrt does not vectorise under strict IEEE flags; the roots
// only set the Newton scaling, see polar_newton.hpp). Not included by rota.hpp (the SIMD path
// brings in <immintrin.h>).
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
        constexpr std::size_t lanes = detail::batch_lanes<T>;
        for (std::size_t base = 0; base < n; base += lanes)
            detail::batch_polar_run_block(m + base, out + base, n - base < lanes ? n - base : lanes);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = rota::polar(m[i]);
    }
}

}  // namespace batch

}  // namespace rota
