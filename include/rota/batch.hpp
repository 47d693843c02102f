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
// scalar functions -- per SIMD lane, without -ffast-math or -fno-math-errno:
//   - x86-64-v3 (config.hpp's ROTA_SIMD_AVX2: g++ or clang++ targeting AVX2 + FMA): batch::slerp
//     runs the kernel on AVX registers (rota/detail/simd.hpp: 8 floats or 4 doubles), 8 (4)
//     quaternions transposed in registers per load, in four short passes over up to 16 registers;
//     batch::polar moves float records in and out of its structure-of-arrays blocks by 8 x 8
//     transposes;
//   - otherwise (and for whatever the first path hands back), blocks of 32 (float) or 16 (double)
//     elements are copied into structure-of-arrays form (one array per component), the kernels
//     run over the block's lanes in plain loops with fixed trip counts, which GCC and clang
//     vectorise at -O2, and the results are copied back.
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
// outside [0, 1] extrapolates; singular matrices are decomposed as polar() decomposes them).
// long double has no vectorised kernel here: the batch functions then loop over the scalar ones.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "config.hpp"
#include "detail/polar_newton.hpp"
#include "detail/simd.hpp"
#include "detail/slerp_kernel.hpp"
#include "interpolate.hpp"
#include "mat.hpp"
#include "polar.hpp"
#include "quat.hpp"

namespace rota {

namespace detail {

// Lanes per block: 128 bytes of each component (32 floats, 16 doubles: four AVX2 registers), which
// measured faster than 64 and 32 bytes (more independent work per loop, fewer loop overheads).
template <class T>
inline constexpr std::size_t batch_lanes = 128 / sizeof(T);

template <class T>
inline constexpr bool batch_vectorised = std::is_same_v<T, float> || std::is_same_v<T, double>;

// One block of slerp inputs in structure-of-arrays form.
template <class T>
struct batch_slerp_block {
    static constexpr std::size_t lanes = batch_lanes<T>;
    T ax[lanes], ay[lanes], az[lanes], aw[lanes], bx[lanes], by[lanes], bz[lanes], bw[lanes], t[lanes];

    ROTA_FUNC void load(std::size_t i, const quat<T>& a, const quat<T>& b, T ti) noexcept {
        ax[i] = a.x, ay[i] = a.y, az[i] = a.z, aw[i] = a.w;
        bx[i] = b.x, by[i] = b.y, bz[i] = b.z, bw[i] = b.w;
        t[i] = ti;
    }
};

// out[0..count) for one block whose count (<= lanes) elements start at a, b, t_at(0).
template <class T, class TAt>
ROTA_FUNC void batch_slerp_run_block(const quat<T>* a, const quat<T>* b, TAt t_at, quat<T>* out,
                                     std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    batch_slerp_block<T> s;
    if (count == lanes) {
        for (std::size_t i = 0; i < lanes; ++i) s.load(i, a[i], b[i], t_at(i));
    } else {  // a partial block: the missing lanes repeat element 0 and are not stored
        for (std::size_t i = 0; i < lanes; ++i) {
            const std::size_t j = i < count ? i : 0;
            s.load(i, a[j], b[j], t_at(j));
        }
    }
    T wa[lanes], wb[lanes];
    // The exact kernel's weights for every lane (t taken as it is: lanes outside [0, 1] are redone).
    for (std::size_t i = 0; i < lanes; ++i)
        slerp_weights_signed<true>(s.ax[i], s.ay[i], s.az[i], s.aw[i], s.bx[i], s.by[i], s.bz[i], s.bw[i], s.t[i],
                                   wa[i], wb[i]);
    int outside = 0;  // some lane has t outside [0, 1] or NaN: the scalar slerp's libm path
    for (std::size_t i = 0; i < lanes; ++i)
        outside |= static_cast<int>(!(s.t[i] >= T(0))) | static_cast<int>(!(s.t[i] <= T(1)));
    const auto result = [&s, &wa, &wb](std::size_t i) {
        return quat<T>{wa[i] * s.ax[i] + wb[i] * s.bx[i], wa[i] * s.ay[i] + wb[i] * s.by[i],
                       wa[i] * s.az[i] + wb[i] * s.bz[i], wa[i] * s.aw[i] + wb[i] * s.bw[i]};
    };
    if (count == lanes) {
        for (std::size_t i = 0; i < lanes; ++i) out[i] = result(i);
    } else {
        for (std::size_t i = 0; i < count; ++i) out[i] = result(i);
    }
    if (outside != 0) {
        for (std::size_t i = 0; i < count; ++i)
            if (!(s.t[i] >= T(0) && s.t[i] <= T(1)))
                out[i] = rota::slerp(quat<T>{s.ax[i], s.ay[i], s.az[i], s.aw[i]},
                                     quat<T>{s.bx[i], s.by[i], s.bz[i], s.bw[i]}, s.t[i]);
    }
}

#if ROTA_SIMD_AVX2
// The x86-64-v3 path: up to 16 registers of lanes per call (128 floats or 64 doubles; more
// measured no faster, 4 measured 7% slower), `registers` of them here, t_lanes(i) giving t for the
// register starting at element i. Four passes, each a short chain of dependent instructions
// that the processor overlaps across the registers (the whole kernel in one pass, a chain of ~100
// cycles per register, measured 35% slower: it fills the out-of-order window; three passes, the
// first two here fused, 7% slower): (1) load and transpose a and b, turn b to a's side (b' = -b
// where a . b < 0, one xor per component), the chord |a - b'|^2; (2) W^2 from the chord; (3) the
// weights; (4) wa a + wb b', transposed back and stored. Returns
// false, having written nothing, when a lane's t is outside [0, 1] or NaN: the caller then takes
// the portable blocks, which route those lanes to the scalar slerp.
inline constexpr std::size_t batch_simd_registers = 16;

template <class T, class TLanes>
ROTA_FUNC bool batch_slerp_simd(const quat<T>* a, const quat<T>* b, TLanes t_lanes, quat<T>* out,
                                std::size_t registers) noexcept {
    using V = typename simd_of<T>::type;
    constexpr std::size_t width = simd_of<T>::lanes;
    V t[batch_simd_registers];
    int outside = 0;
    for (std::size_t g = 0; g < registers; ++g) {
        t[g] = t_lanes(g * width);
        outside |= lanes_outside_unit_interval(t[g]);
    }
    if (outside != 0) return false;
    alignas(32) T ab[batch_simd_registers][8][width], w2[batch_simd_registers][width];
    for (std::size_t g = 0; g < registers; ++g) {
        V ax, ay, az, aw, bx, by, bz, bw;
        load_quats(a + g * width, ax, ay, az, aw);
        load_quats(b + g * width, bx, by, bz, bw);
        const V d = mul_add(ax, bx, ay * by) + mul_add(az, bz, aw * bw);
        bx = flip_sign_where_negative(bx, d), by = flip_sign_where_negative(by, d);
        bz = flip_sign_where_negative(bz, d), bw = flip_sign_where_negative(bw, d);
        const V mx = ax - bx, my = ay - by, mz = az - bz, mw = aw - bw;
        store_lanes(w2[g], mul_add(mx, mx, my * my) + mul_add(mz, mz, mw * mw));  // the chord, for now
        store_lanes(ab[g][0], ax), store_lanes(ab[g][1], ay), store_lanes(ab[g][2], az), store_lanes(ab[g][3], aw);
        store_lanes(ab[g][4], bx), store_lanes(ab[g][5], by), store_lanes(ab[g][6], bz), store_lanes(ab[g][7], bw);
    }
    for (std::size_t g = 0; g < registers; ++g) store_lanes(w2[g], slerp_angle_squared(load_aligned(w2[g]), t[g]));
    alignas(32) T wa[batch_simd_registers][width], wb[batch_simd_registers][width];
    for (std::size_t g = 0; g < registers; ++g) {
        V weight_a, weight_b;
        slerp_weights(load_aligned(w2[g]), t[g], weight_a, weight_b);
        slerp_exact_ends(t[g], weight_a, weight_b);
        store_lanes(wa[g], weight_a);
        store_lanes(wb[g], weight_b);
    }
    for (std::size_t g = 0; g < registers; ++g) {
        const V weight_a = load_aligned(wa[g]), weight_b = load_aligned(wb[g]);
        const auto component = [&](std::size_t c) {
            return mul_add(weight_a, load_aligned(ab[g][c]), weight_b * load_aligned(ab[g][c + 4]));
        };
        store_quats(out + g * width, component(0), component(1), component(2), component(3));
    }
    return true;
}
#endif

// Where the t values come from: one per pair, or one for all. at(i) is element i's t; lanes(i),
// for the SIMD path, t for the register starting at element i.
template <class T>
struct batch_t_per_pair {
    const T* t;
    [[nodiscard]] ROTA_FUNC T at(std::size_t i) const noexcept { return t[i]; }
#if ROTA_SIMD_AVX2
    [[nodiscard]] ROTA_KERNEL typename simd_of<T>::type lanes(std::size_t i) const noexcept {
        return load_lanes(t + i);
    }
#endif
};
template <class T>
struct batch_t_shared {
    T t;
    [[nodiscard]] ROTA_FUNC T at(std::size_t) const noexcept { return t; }
#if ROTA_SIMD_AVX2
    [[nodiscard]] ROTA_KERNEL typename simd_of<T>::type lanes(std::size_t) const noexcept {
        return t;
    }
#endif
};

// Elements [first, last) through the portable blocks.
template <class T, class TSource>
ROTA_FUNC void batch_slerp_portable(const quat<T>* a, const quat<T>* b, TSource t, quat<T>* out, std::size_t first,
                                    std::size_t last) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    for (std::size_t base = first; base < last; base += lanes) {
        const std::size_t count = last - base < lanes ? last - base : lanes;
        batch_slerp_run_block(
            a + base, b + base, [&t, base](std::size_t i) { return t.at(base + i); }, out + base, count);
    }
}

#if ROTA_SIMD_AVX2
// Elements [base, base + count), count <= one register, through one padded register of the SIMD
// path (the same code as the others, so that every element's result is the same wherever the
// register boundaries fall). False, having written nothing, if a t is outside [0, 1] or NaN.
template <class T, class TSource>
ROTA_FUNC bool batch_slerp_simd_partial(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                                        std::size_t base, std::size_t count) noexcept {
    constexpr std::size_t width = simd_of<T>::lanes;
    quat<T> in_a[width], in_b[width], result[width];
    T in_t[width];
    for (std::size_t i = 0; i < width; ++i) {
        const std::size_t j = base + (i < count ? i : 0);  // the missing lanes repeat the first
        in_a[i] = a[j], in_b[i] = b[j], in_t[i] = t.at(j);
    }
    if (!batch_slerp_simd(
            in_a, in_b, [&in_t](std::size_t i) { return load_lanes(in_t + i); }, result, 1))
        return false;
    for (std::size_t i = 0; i < count; ++i) out[base + i] = result[i];
    return true;
}
#endif

template <class T, class TSource>
ROTA_FUNC void batch_slerp_run(const quat<T>* a, const quat<T>* b, TSource t, quat<T>* out, std::size_t n) noexcept {
#if ROTA_SIMD_AVX2
    constexpr std::size_t width = simd_of<T>::lanes;
    std::size_t base = 0;
    // A load or store that straddles two cache lines costs about two, and half of the 32-byte ones
    // into a 16-byte-aligned array of float quaternions (malloc's usual alignment) do. For arrays
    // beyond the first-level cache, when most of a, b and out sit 16 bytes off a 32-byte boundary,
    // element 0 goes first on its own and the registers start on the boundary: 1.9x faster on
    // 16 Mi pairs (in cache it measured no gain: the extra partial registers eat it).
    const auto off_boundary = [](const void* p) { return int(reinterpret_cast<std::uintptr_t>(p) % 32 == 16); };
    if (sizeof(quat<T>) == 16 && n >= 4096 && off_boundary(a) + off_boundary(b) + off_boundary(out) >= 2 &&
        batch_slerp_simd_partial(a, b, t, out, 0, 1))
        base = 1;
    while (n - base >= width) {
        const std::size_t left = (n - base) / width;
        const std::size_t registers = left < batch_simd_registers ? left : batch_simd_registers;
        const std::size_t end = base + registers * width;
        if (!batch_slerp_simd(
                a + base, b + base, [&t, base](std::size_t i) { return t.lanes(base + i); }, out + base, registers))
            batch_slerp_portable(a, b, t, out, base, end);
        base = end;
    }
    if (base < n && !batch_slerp_simd_partial(a, b, t, out, base, n - base))
        batch_slerp_portable(a, b, t, out, base, n);
#else
    batch_slerp_portable(a, b, t, out, 0, n);
#endif
}

// One block of 3x3 matrices in structure-of-arrays form: e[3 c + r][i] is element (r, c) of lane i.
template <class T>
struct batch_mat3_block {
    static constexpr std::size_t lanes = batch_lanes<T>;
    alignas(32) T e[9][lanes];

    [[nodiscard]] ROTA_FUNC mat3<T> get(std::size_t i) const noexcept {
        return mat3<T>::from_cols({e[0][i], e[1][i], e[2][i]}, {e[3][i], e[4][i], e[5][i]},
                                  {e[6][i], e[7][i], e[8][i]});
    }
    ROTA_FUNC void set(std::size_t i, const mat3<T>& m) noexcept {
        e[0][i] = m.col[0].x, e[1][i] = m.col[0].y, e[2][i] = m.col[0].z;
        e[3][i] = m.col[1].x, e[4][i] = m.col[1].y, e[5][i] = m.col[1].z;
        e[6][i] = m.col[2].x, e[7][i] = m.col[2].y, e[8][i] = m.col[2].z;
    }
};

template <class T>
ROTA_FUNC void batch_polar_run_block(const mat3<T>* m, polar_result<T>* out, std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    batch_mat3_block<T> in, y, stretch;
    alignas(32) T sign[lanes];
    int fast[lanes];
    // float records in and out by 8 x 8 transposes (element-wise copies cost a quarter of the
    // block's time), for whole blocks; a partial block repeats m[0] in its missing lanes.
    bool transposed = false;
#if ROTA_SIMD_AVX2
    if constexpr (std::is_same_v<T, float> && sizeof(mat3<T>) == 9 * sizeof(T) &&
                  sizeof(polar_result<T>) == 19 * sizeof(T)) {
        if (count == lanes) {
            for (std::size_t c = 0; c < lanes; c += 8) {
                float* const rows[9] = {in.e[0] + c, in.e[1] + c, in.e[2] + c, in.e[3] + c, in.e[4] + c,
                                        in.e[5] + c, in.e[6] + c, in.e[7] + c, in.e[8] + c};
                load_records<9>(&m[c].col[0].x, rows);
            }
            transposed = true;
        }
    }
#endif
    if (!transposed)
        for (std::size_t i = 0; i < lanes; ++i) in.set(i, m[i < count ? i : 0]);
    // Step 0 and stage 0 (polar_newton.hpp), then every further stage over all the lanes, then the
    // factors: loops without branches over the lanes, which compilers vectorise.
    int all_fast = 1;
    for (std::size_t i = 0; i < lanes; ++i) {
        mat3<T> x0, c0;
        T det;
        fast[i] = static_cast<int>(polar_newton_prepare(in.get(i), x0, c0, det));
        // = sign_of(det) on the lanes that take this path (det neither 0 nor NaN), but without a
        // select between two constants, which GCC would fold into the arithmetic below and then
        // not if-convert (the other lanes get their sign from polar_svd).
        sign[i] = std::copysign(T(1), det);
        y.set(i, polar_newton_step<newton_sqrt>(x0, c0, sign[i]));
    }
    for (std::size_t i = 0; i < lanes; ++i) all_fast &= fast[i];
    polar_newton_for_stages<T>([&y, &sign](auto stage) {
        for (std::size_t i = 0; i < lanes; ++i)
            y.set(i, polar_newton_stage<newton_sqrt, decltype(stage)::value>(y.get(i), sign[i]));
    });
    for (std::size_t i = 0; i < lanes; ++i) {
        mat3<T> r, s;
        polar_newton_finish(in.get(i), y.get(i), sign[i], r, s);
        y.set(i, r);
        stretch.set(i, s);
    }
#if ROTA_SIMD_AVX2
    if constexpr (std::is_same_v<T, float>) {
        if (transposed) {
            for (std::size_t c = 0; c < lanes; c += 8) {
                const float* const rows[19] = {y.e[0] + c,       y.e[1] + c,       y.e[2] + c,       y.e[3] + c,
                                               y.e[4] + c,       y.e[5] + c,       y.e[6] + c,       y.e[7] + c,
                                               y.e[8] + c,       stretch.e[0] + c, stretch.e[1] + c, stretch.e[2] + c,
                                               stretch.e[3] + c, stretch.e[4] + c, stretch.e[5] + c, stretch.e[6] + c,
                                               stretch.e[7] + c, stretch.e[8] + c, sign + c};
                store_records<19>(rows, &out[c].rotation.col[0].x);
            }
        }
    }
#endif
    if (!transposed)
        for (std::size_t i = 0; i < count; ++i) out[i] = {y.get(i), stretch.get(i), sign[i]};
    if (all_fast == 0) {  // singular, numerically singular, zero or non-finite: the SVD, as polar() does
        for (std::size_t i = 0; i < count; ++i)
            if (fast[i] == 0) out[i] = polar_svd(in.get(i));
    }
}

}  // namespace detail

namespace batch {

// out[i] = slerp(a[i], b[i], t[i]) for i < n (interpolate.hpp: shortest path, exact ends, t outside
// [0, 1] extrapolates, NaN in gives NaN out; the same error bounds). In place: out may be a or b.
template <class T>
ROTA_FUNC void slerp(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n) noexcept {
    if constexpr (detail::batch_vectorised<T>) {
        detail::batch_slerp_run(a, b, detail::batch_t_per_pair<T>{t}, out, n);
    } else {
        for (std::size_t i = 0; i < n; ++i) out[i] = rota::slerp(a[i], b[i], t[i]);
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
    for (std::size_t i = 0; i < n; ++i) out[i] = rota::slerp(a[i], b[i], t);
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
