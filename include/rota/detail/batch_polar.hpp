// SPDX-License-Identifier: MIT
// rota/detail/batch_polar.hpp: the machinery behind batch::polar (batch.hpp): blocks of
// batch_lanes<T> matrices in structure-of-arrays form, polar_newton.hpp's kernel -- the code behind
// rota::polar -- stage by stage over the block's lanes in loops without branches, which GCC and
// clang vectorise at -O2, with the square roots taken by arithmetic (newton_sqrt: std::sqrt does
// not vectorise under strict IEEE flags; the roots only set the Newton scaling). Where simd.hpp
// provides record transposes (AVX2 and AVX-512, float), whole blocks move in and out by 8 x 8
// transposes (element copies cost a quarter of the block's time). Lanes whose matrix is singular,
// numerically singular, zero or not finite are redone with the SVD, as polar() does.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../transform/polar.hpp"
#include "batch_block.hpp"
#include "polar_newton.hpp"
#include "simd.hpp"

namespace rota::detail {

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

// Whether whole blocks of T move by record transposes at level L (8-lane float registers: AVX2
// and AVX-512).
template <batch_level L, class T>
[[nodiscard]] ROTA_FUNC constexpr bool batch_polar_transposes() noexcept {
    return ROTA_SIMD_VECTORS && L >= batch_level::avx2 && std::is_same_v<T, float> &&
           sizeof(mat3<T>) == 9 * sizeof(T) && sizeof(polar_result<T>) == 19 * sizeof(T);
}

template <batch_level L, class T>
ROTA_KERNEL void batch_polar_load(const mat3<T>* m, batch_mat3_block<T>& in, std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    if constexpr (batch_polar_transposes<L, T>()) {
        if (count == lanes) {
            for (std::size_t c = 0; c < lanes; c += 8) {
                T* const rows[9] = {in.e[0] + c, in.e[1] + c, in.e[2] + c, in.e[3] + c, in.e[4] + c,
                                    in.e[5] + c, in.e[6] + c, in.e[7] + c, in.e[8] + c};
                load_records<9>(&m[c].col[0].x, rows);
            }
            return;
        }
    }
    for (std::size_t i = 0; i < lanes; ++i) in.set(i, m[i < count ? i : 0]);  // a partial block repeats m[0]
}

template <batch_level L, class T>
ROTA_KERNEL void batch_polar_store(const batch_mat3_block<T>& rotation, const batch_mat3_block<T>& stretch,
                                   const T* sign, polar_result<T>* out, std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    if constexpr (batch_polar_transposes<L, T>()) {
        if (count == lanes) {
            for (std::size_t c = 0; c < lanes; c += 8) {
                const T* const rows[19] = {rotation.e[0] + c, rotation.e[1] + c, rotation.e[2] + c, rotation.e[3] + c,
                                           rotation.e[4] + c, rotation.e[5] + c, rotation.e[6] + c, rotation.e[7] + c,
                                           rotation.e[8] + c, stretch.e[0] + c,  stretch.e[1] + c,  stretch.e[2] + c,
                                           stretch.e[3] + c,  stretch.e[4] + c,  stretch.e[5] + c,  stretch.e[6] + c,
                                           stretch.e[7] + c,  stretch.e[8] + c,  sign + c};
                store_records<19>(rows, &out[c].rotation.col[0].x);
            }
            return;
        }
    }
    for (std::size_t i = 0; i < count; ++i) out[i] = {rotation.get(i), stretch.get(i), sign[i]};
}

// polar()'s SVD path for the lanes that cannot take Newton's, out of line (see ROTA_NOINLINE).
template <class T>
ROTA_NOINLINE polar_result<T> batch_polar_fallback(const mat3<T>& m) noexcept {
    return polar_svd(m);
}

template <batch_level L, class T>
ROTA_KERNEL void batch_polar_run_block(const mat3<T>* m, polar_result<T>* out, std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    batch_mat3_block<T> in, y, stretch;
    alignas(32) T sign[lanes];
    int fast[lanes];
    batch_polar_load<L>(m, in, count);
    // Step 0 and stage 0 (polar_newton.hpp), then every further stage over all the lanes, then the
    // factors: loops without branches over the lanes, which compilers vectorise.
    int all_fast = 1;
    for (std::size_t i = 0; i < lanes; ++i) {
        mat3<T> x0, c0;
        T det;
        // (Kahan's minors where the level has FMA: see fast_fma.)
        fast[i] =
            static_cast<int>(polar_newton_prepare < T, fast_fma<T> || level_has_fma < L >> (in.get(i), x0, c0, det));
        // = sign_of(det) on the lanes that take this path (det neither 0 nor NaN), but without a
        // select between two constants, which GCC would fold into the arithmetic below and then
        // not if-convert (the other lanes get their sign from polar_svd).
        sign[i] = std::copysign(T(1), det);
        y.set(i, polar_newton_step<newton_sqrt>(x0, c0, sign[i]));
    }
    for (std::size_t i = 0; i < lanes; ++i) all_fast &= fast[i];
    polar_newton_for_stages<T>([&y, &sign](auto stage) ROTA_KERNEL_LAMBDA {
        for (std::size_t i = 0; i < lanes; ++i)
            y.set(i, polar_newton_stage<newton_sqrt, decltype(stage)::value>(y.get(i), sign[i]));
    });
    for (std::size_t i = 0; i < lanes; ++i) {
        mat3<T> r, s;
        polar_newton_finish(in.get(i), y.get(i), sign[i], r, s);
        y.set(i, r);
        stretch.set(i, s);
    }
    batch_polar_store<L>(y, stretch, sign, out, count);
    if (all_fast == 0) {  // singular, numerically singular, zero or non-finite: the SVD, as polar() does
        for (std::size_t i = 0; i < count; ++i)
            if (fast[i] == 0) out[i] = batch_polar_fallback(in.get(i));
    }
}

// out[i] = polar(m[i]) for i < n, on the active level (batch.hpp): the same loops, compiled for the
// level's instruction set.
template <class T>
inline void batch_polar_run(const mat3<T>* m, polar_result<T>* out, std::size_t n) noexcept {
    run_at_level([&](auto level) ROTA_KERNEL_LAMBDA {
        constexpr std::size_t lanes = batch_lanes<T>;
        for (std::size_t base = 0; base < n; base += lanes)
            batch_polar_run_block<decltype(level)::value>(m + base, out + base, n - base < lanes ? n - base : lanes);
    });
}

}  // namespace rota::detail
