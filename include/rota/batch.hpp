// SPDX-License-Identifier: MIT
// rota/batch.hpp: rota's per-element functions over arrays, the same results as the scalar
// functions at a fraction of their cost per element.
//
//   batch::slerp(a, b, t, out, n)              out[i] = slerp(a[i], b[i], t[i]) for i < n
//   batch::slerp(a, b, t, out, n)              the same with one t for every pair (t a scalar)
//   batch::polar(m, out, n)                    out[i] = polar(m[i])
//   batch::rotate(q, v, out, n)                out[i] = rotate(q[i], v[i]), or rotate(q, v[i])
//   batch::transform_points(m, p, out, n)      out[i] = transform_point(m, p[i])
//   batch::transform_normals(m, nrm, out, n)   out[i] = transform_normal(m, nrm[i])
//   batch::to_mat3(q, out, n)                  out[i] = to_mat3(q[i])
//   batch::to_quat(angles, order, out, n)      out[i] = to_quat(angles[i], order)
//   batch::deform(d, p, nrm, out_p, out_nrm, n)  out_p[i] = d.apply(p[i]), out_nrm[i] = deform_normal(d, p[i], nrm[i])
//   batch::deform(d, p, out_p, n)              points only
//   batch::deform_normals(d, p, nrm, out, n)   out[i] = deform_normal(d, p[i], nrm[i]) (points unchanged)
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
#include "detail/batch_deform.hpp"
#include "detail/batch_ops.hpp"
#include "detail/batch_polar.hpp"
#include "detail/batch_slerp.hpp"
#include "interpolate/rotation.hpp"
#include "transform/affine.hpp"
#include "transform/polar.hpp"

namespace rota {

namespace batch {

// ---- the instruction set ----------------------------------------------------------------------------

/// The instruction sets the batch functions have kernels for, in increasing order (docs/bench.md).
///   portable  plain loops, vectorised by the compiler for the translation unit's own target
///   sse2      4 floats or 2 doubles per register (every x86-64)
///   neon      4 floats or 2 doubles per register (aarch64)
///   avx2      8 floats or 4 doubles, with FMA (x86-64-v3)
///   avx512    16 floats or 8 doubles (AVX-512 F, DQ, VL, BW: x86-64-v4)
using level = detail::batch_level;

/// The best level the running CPU supports, checked once (on x86-64 with g++ or clang++ the batch
/// functions are compiled for AVX2 and AVX-512 as well, whatever the build's flags, and run the best
/// one; elsewhere, and in unoptimised -O0 builds, the level the build targets).
[[nodiscard]] inline level supported_level() noexcept {
    return detail::cpu_level();
}
/// The level the batch functions run at now: supported_level(), lowered by the environment variable
/// ROTA_BATCH_LEVEL (portable, sse2, neon, avx2 or avx512, read at the first call, lowered as by
/// force_level) or by force_level.
[[nodiscard]] inline level active_level() noexcept {
    return detail::active_batch_level();
}
/// Runs the batch functions at `l`, for tests and benchmarks of each level on one machine: at the
/// best level at most `l` that this machine has (a level above supported_level() is lowered; neon
/// on x86-64 runs sse2, sse2 or avx2 on ARM run the level below). Thread-safe; affects every thread.
inline void force_level(level l) noexcept {
    detail::forced_batch_level().store(static_cast<int>(detail::usable_batch_level(l)), std::memory_order_relaxed);
}
/// Back to the default (ROTA_BATCH_LEVEL or supported_level()).
inline void reset_level() noexcept {
    detail::forced_batch_level().store(-1, std::memory_order_relaxed);
}
/// "portable", "sse2", "neon", "avx2" or "avx512".
[[nodiscard]] inline const char* level_name(level l) noexcept {
    return detail::batch_level_name(l);
}

// ---- the operations -----------------------------------------------------------------------------------

/// out[i] = slerp(a[i], b[i], t[i]) for i < n (interpolate.hpp: shortest path, exact ends, t outside
/// [0, 1] extrapolates, NaN in gives NaN out; the same error bounds). In place: out may be a or b.
template <class T>
inline void slerp(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        detail::batch_slerp_run(a, b, detail::batch_t_per_pair<T>{t}, out, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = detail::slerp_unchecked(a[i], b[i], t[i]);
    }
}

/// out[i] = slerp(a[i], b[i], t) for i < n: one t for every pair (e.g. sampling two poses at one
/// time). In place: out may be a or b.
template <class T>
inline void slerp(const quat<T>* a, const quat<T>* b, T t, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        if (t >= T(0) && t <= T(1)) {
            detail::batch_slerp_run(a, b, detail::batch_t_shared<T>{t}, out, n);
            return;
        }
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = detail::slerp_unchecked(a[i], b[i], t);
}

/// out[i] = polar(m[i]) for i < n (polar.hpp: M = sign * rotation * stretch, the same error bounds
/// and degenerate cases). out must not overlap m.
template <class T>
inline void polar(const mat3<T>* m, polar_result<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        detail::batch_polar_run(m, out, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = rota::polar(m[i]);
    }
}

// ---- element-wise transforms and conversions ------------------------------------------------------
// Each is the scalar function element by element, to within its error bound (detail/batch_ops.hpp:
// one register per field at the active level, the scalar function where the fast form does not
// hold); NaN in gives NaN out. In place: out may be the input array (exactly the same pointer).

/// out[i] = rotate(q[i], v[i]) for i < n (quat.hpp's v + 2w (s x v) + 2 s x (s x v)); q[i] should
/// be unit (not checked: another q gives that formula evaluated on it, as rotate with assertions off).
template <class T>
inline void rotate(const quat<T>* q, const vec3<T>* v, vec3<T>* out, std::size_t n) noexcept {
    detail::batch_ops_run(detail::batch_rotate_each<T>{}, detail::values<T>(q), detail::values<T>(v),
                          detail::values<T>(out), static_cast<T*>(nullptr), n);
}

/// out[i] = rotate(q, v[i]) for i < n: one quaternion for every vector, through its matrix (the
/// same polynomial in q: to_mat3_unit(q) v, to within rotate's bound).
template <class T>
inline void rotate(const quat<T>& q, const vec3<T>* v, vec3<T>* out, std::size_t n) noexcept {
    const auto op = detail::make_batch_matrix_times<T, false>(detail::scaled_rotation_matrix(q, T(2)), vec3<T>{});
    detail::batch_ops_run(op, detail::values<T>(v), static_cast<const T*>(nullptr), detail::values<T>(out),
                          static_cast<T*>(nullptr), n);
}

/// out[i] = transform_point(m, p[i]) for i < n: m (p, 1) without the last row (mat.hpp).
template <class T>
inline void transform_points(const mat4<T>& m, const vec3<T>* p, vec3<T>* out, std::size_t n) noexcept {
    const auto op = detail::make_batch_matrix_times<T, true>(linear_part(m), translation_part(m));
    detail::batch_ops_run(op, detail::values<T>(p), static_cast<const T*>(nullptr), detail::values<T>(out),
                          static_cast<T*>(nullptr), n);
}

/// out[i] = transform_normal(m, normal[i]) for i < n: normalize(cof(L) n) with L m's linear part
/// (affine.hpp: the normals of the surface m maps, unit, flipped with the orientation when
/// det L < 0; a zero normal, or one that L collapses, gives the zero vector).
template <class T>
inline void transform_normals(const mat4<T>& m, const vec3<T>* normal, vec3<T>* out, std::size_t n) noexcept {
    const detail::batch_normal_transform<T> op{
        detail::make_batch_matrix_times<T, false>(cofactor(linear_part(m)), vec3<T>{})};
    detail::batch_ops_run(op, detail::values<T>(normal), static_cast<const T*>(nullptr), detail::values<T>(out),
                          static_cast<T*>(nullptr), n);
}

/// out[i] = to_mat3(q[i]) for i < n (matrix.hpp: any non-zero q gives the rotation of q / |q|, zero
/// the identity). out must not overlap q.
template <class T>
inline void to_mat3(const quat<T>* q, mat3<T>* out, std::size_t n) noexcept {
    detail::batch_ops_run(detail::batch_quat_to_mat3<T>{}, detail::values<T>(q), static_cast<const T*>(nullptr),
                          detail::values(out), static_cast<T*>(nullptr), n);
}

/// out[i] = to_quat(angles[i], order) for i < n (euler.hpp: any of the 24 orders, the product of
/// the three elementary quaternions as it comes; a non-finite angle gives NaN). out must not
/// overlap angles.
template <class T>
inline void to_quat(const vec3<T>* angles, euler_order order, quat<T>* out, std::size_t n) noexcept {
    const detail::batch_euler_to_quat<T> op{detail::euler_frame_of(order), order};
    detail::batch_ops_run(op, detail::values<T>(angles), static_cast<const T*>(nullptr), detail::values<T>(out),
                          static_cast<T*>(nullptr), n);
}

// ---- deformers ------------------------------------------------------------------------------------
// Barr's twist and taper (linear profiles) and bend run register kernels (detail/batch_deform.hpp:
// the deformer's formulas with the vectorised sine and cosine, to within a few u of its scalar
// apply and deform_normal); any other deformer (function profiles, local deformers, affine) its own
// apply and jacobian element by element; a composition (then, chain) part by part, each part its
// own way. NaN in gives NaN out, as the scalar deformer documents.

/// out_points[i] = d.apply(points[i]) and out_normals[i] = deform_normal(d, points[i], normals[i])
/// (Barr's normalize(cof(J) n)) for i < n. In place: out_points may be points, out_normals normals.
template <class D, class T>
inline void deform(const D& d, const vec3<T>* points, const vec3<T>* normals, vec3<T>* out_points, vec3<T>* out_normals,
                   std::size_t n) noexcept {
    static_assert(std::is_same_v<typename D::value_type, T>, "rota::batch::deform: the deformer's scalar type");
    detail::batch_deform_run(d, detail::values<T>(points), detail::values<T>(normals), detail::values<T>(out_points),
                             detail::values<T>(out_normals), n);
}
/// Points only.
template <class D, class T>
inline void deform(const D& d, const vec3<T>* points, vec3<T>* out_points, std::size_t n) noexcept {
    static_assert(std::is_same_v<typename D::value_type, T>, "rota::batch::deform: the deformer's scalar type");
    detail::batch_deform_run(d, detail::values<T>(points), static_cast<const T*>(nullptr),
                             detail::values<T>(out_points), static_cast<T*>(nullptr), n);
}
/// out[i] = deform_normal(d, points[i], normals[i]) for i < n: the normals of a surface at points
/// that do not move here (face normals at face centroids, corner normals at their vertices). In
/// place: out may be normals.
template <class D, class T>
inline void deform_normals(const D& d, const vec3<T>* points, const vec3<T>* normals, vec3<T>* out,
                           std::size_t n) noexcept {
    static_assert(std::is_same_v<typename D::value_type, T>, "rota::batch::deform_normals: the deformer's scalar type");
    detail::batch_deform_run(d, detail::values<T>(points), detail::values<T>(normals), static_cast<T*>(nullptr),
                             detail::values<T>(out), n);
}

}  // namespace batch

}  // namespace rota
