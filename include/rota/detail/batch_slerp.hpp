// SPDX-License-Identifier: MIT
// rota/detail/batch_slerp.hpp: the machinery behind batch::slerp (batch.hpp). Two paths, both
// running slerp_kernel.hpp's exact kernel -- the code behind rota::slerp -- per lane:
//   - the register path, at the levels where simd.hpp has registers for T (AVX-512: 16 floats / 8
//     doubles; AVX2: 8 / 4; SSE2 and NEON: 4 floats): quaternions transposed into one register per
//     component, the kernel's steps in four short passes over up to 16 registers;
//   - the portable path: blocks of batch_lanes<T> elements copied into structure-of-arrays form,
//     the kernel over the block's lanes in plain loops with fixed trip counts, which GCC and clang
//     vectorise at -O2, and copied back.
// Lanes whose t is outside [0, 1] or NaN take the scalar slerp's libm path, one by one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "../config.hpp"
#include "../core/quat.hpp"
#include "../interpolate/rotation.hpp"
#include "batch_block.hpp"
#include "lanes.hpp"
#include "simd.hpp"
#include "slerp_kernel.hpp"

namespace rota::detail {

// Where the t values come from: one per pair, or one for all. at(i) is element i's t; lanes<S>(i),
// for the register path, t for the register starting at element i.
template <class T>
struct batch_t_per_pair {
    const T* t;
    [[nodiscard]] ROTA_FUNC T at(std::size_t i) const noexcept { return t[i]; }
    template <class S>
    [[nodiscard]] ROTA_KERNEL typename S::type lanes(std::size_t i) const noexcept {
        return S::load_lanes(t + i);
    }
};
template <class T>
struct batch_t_shared {
    T t;
    [[nodiscard]] ROTA_FUNC T at(std::size_t) const noexcept { return t; }
    template <class S>
    [[nodiscard]] ROTA_KERNEL typename S::type lanes(std::size_t) const noexcept {
        return typename S::type(t);
    }
};

// ---- the portable path --------------------------------------------------------------------------

// One block of slerp inputs and results in structure-of-arrays form.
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

// The scalar slerp for the lanes whose t is outside [0, 1] or NaN, out of line (see ROTA_NOINLINE).
template <class T>
ROTA_NOINLINE quat<T> batch_slerp_fallback(const quat<T>& a, const quat<T>& b, T t) noexcept {
    return slerp_unchecked(a, b, t);
}

// out[0..count) for one block whose count (<= lanes) elements start at a, b, t_at(0).
template <class T, class TAt>
ROTA_FUNC void batch_slerp_run_block(const quat<T>* a, const quat<T>* b, TAt t_at, quat<T>* out,
                                     std::size_t count) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    batch_slerp_block<T> s;
    for (std::size_t i = 0; i < lanes; ++i) {
        const std::size_t j = i < count ? i : 0;  // a partial block repeats element 0 in its missing lanes
        s.load(i, a[j], b[j], t_at(j));
    }
    // The exact kernel for every lane, t taken as it is (lanes outside [0, 1] are redone below).
    T rx[lanes], ry[lanes], rz[lanes], rw[lanes];
    int outside = 0;
    for (std::size_t i = 0; i < lanes; ++i) {
        const quat<T> ai{s.ax[i], s.ay[i], s.az[i], s.aw[i]}, bi{s.bx[i], s.by[i], s.bz[i], s.bw[i]};
        const quat<T> r = slerp_lanes<true>(ai, bi, dot4(ai, bi), s.t[i]);
        rx[i] = r.x, ry[i] = r.y, rz[i] = r.z, rw[i] = r.w;
        outside |= static_cast<int>(!(s.t[i] >= T(0))) | static_cast<int>(!(s.t[i] <= T(1)));
    }
    for (std::size_t i = 0; i < count; ++i) out[i] = {rx[i], ry[i], rz[i], rw[i]};
    if (outside != 0) {  // t outside [0, 1] or NaN: the scalar slerp's libm path (from the copies: out may be a or b)
        for (std::size_t i = 0; i < count; ++i)
            if (!(s.t[i] >= T(0) && s.t[i] <= T(1)))
                out[i] = batch_slerp_fallback(quat<T>{s.ax[i], s.ay[i], s.az[i], s.aw[i]},
                                              quat<T>{s.bx[i], s.by[i], s.bz[i], s.bw[i]}, s.t[i]);
    }
}

// Elements [first, last) through the portable blocks.
template <class T, class TSource>
ROTA_FUNC void batch_slerp_portable(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                                    std::size_t first, std::size_t last) noexcept {
    constexpr std::size_t lanes = batch_lanes<T>;
    for (std::size_t base = first; base < last; base += lanes) {
        const std::size_t count = last - base < lanes ? last - base : lanes;
        batch_slerp_run_block(
            a + base, b + base, [&t, base](std::size_t i) ROTA_KERNEL_LAMBDA { return t.at(base + i); }, out + base,
            count);
    }
}

// ---- the register path ----------------------------------------------------------------------------------

// Up to 16 registers of lanes per call (128 floats or 64 doubles with AVX2; more measured no
// faster, 4 measured 7% slower), `registers` of them here, t_lanes(i) giving t for the register
// starting at element i. S is the register interface (simd_lanes.hpp's vector_path). Four passes,
// each a short chain of dependent instructions that the processor overlaps across the registers
// (the whole kernel in one pass, a chain of ~100 cycles per register, measured 35% slower: it
// fills the out-of-order window; three passes, the first two fused, 7% slower): (1) load and
// transpose a and b, turn b to a's side, the chord |a - b'|^2; (2) W^2 from the chord; (3) the
// weights; (4) wa a + wb b', transposed back and stored: slerp_lanes's steps, one at a time.
// Returns false, having written nothing, when a lane's t is outside [0, 1] or NaN: the caller then
// takes the portable blocks, which route those lanes to the scalar slerp.
inline constexpr std::size_t batch_simd_registers = 16;

template <class S, class T, class TLanes>
ROTA_KERNEL bool batch_slerp_registers(const quat<T>* a, const quat<T>* b, TLanes t_lanes, quat<T>* out,
                                       std::size_t registers) noexcept {
    using V = typename S::type;
    constexpr std::size_t width = S::lanes;
    V t[batch_simd_registers];
    unsigned outside = 0;
    for (std::size_t g = 0; g < registers; ++g) {
        t[g] = t_lanes(g * width);
        outside |= S::outside_unit_interval(t[g]);
    }
    if (outside != 0) return false;
    alignas(64) T ab[batch_simd_registers][8][width], w2[batch_simd_registers][width];
    for (std::size_t g = 0; g < registers; ++g) {
        const lanes4<V> qa = S::load_quats(a + g * width), qb = S::load_quats(b + g * width);
        const lanes4<V> near = flip4(qb, dot4(qa, qb));
        S::store_aligned(w2[g], chord4(qa, near));  // the chord, for now
        // One store per register (an array of the eight, stored in a loop, became a block copy
        // through the stack with g++).
        S::store_aligned(ab[g][0], qa.x), S::store_aligned(ab[g][1], qa.y);
        S::store_aligned(ab[g][2], qa.z), S::store_aligned(ab[g][3], qa.w);
        S::store_aligned(ab[g][4], near.x), S::store_aligned(ab[g][5], near.y);
        S::store_aligned(ab[g][6], near.z), S::store_aligned(ab[g][7], near.w);
    }
    for (std::size_t g = 0; g < registers; ++g)
        S::store_aligned(w2[g], slerp_angle_squared(S::load_aligned(w2[g]), t[g]));
    alignas(64) T wa[batch_simd_registers][width], wb[batch_simd_registers][width];
    for (std::size_t g = 0; g < registers; ++g) {
        V weight_a, weight_b;
        slerp_weights(S::load_aligned(w2[g]), t[g], weight_a, weight_b);
        slerp_exact_ends(t[g], weight_a, weight_b);
        S::store_aligned(wa[g], weight_a);
        S::store_aligned(wb[g], weight_b);
    }
    for (std::size_t g = 0; g < registers; ++g) {
        const auto q = [&](std::size_t c) ROTA_KERNEL_LAMBDA {
            return lanes4<V>{S::load_aligned(ab[g][c]), S::load_aligned(ab[g][c + 1]), S::load_aligned(ab[g][c + 2]),
                             S::load_aligned(ab[g][c + 3])};
        };
        S::store_quats(out + g * width, combine4(S::load_aligned(wa[g]), q(0), S::load_aligned(wb[g]), q(4)));
    }
    return true;
}

// Elements [base, base + count), count <= one register, through one padded register of the
// register path (the same code as the others, so that every element's result is the same wherever
// the register boundaries fall). False, having written nothing, if a t is outside [0, 1] or NaN.
template <class S, class T, class TSource>
ROTA_KERNEL bool batch_slerp_register_partial(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                                              std::size_t base, std::size_t count) noexcept {
    constexpr std::size_t width = S::lanes;
    quat<T> in_a[width], in_b[width], result[width];
    T in_t[width];
    for (std::size_t i = 0; i < width; ++i) {
        const std::size_t j = base + (i < count ? i : 0);  // the missing lanes repeat the first
        in_a[i] = a[j], in_b[i] = b[j], in_t[i] = t.at(j);
    }
    if (!batch_slerp_registers<S>(
            in_a, in_b, [&in_t](std::size_t i) ROTA_KERNEL_LAMBDA { return S::load_lanes(in_t + i); }, result, 1))
        return false;
    for (std::size_t i = 0; i < count; ++i) out[base + i] = result[i];
    return true;
}

// The register path over [0, n). Loads and stores that straddle two cache lines cost about two: for
// arrays beyond the first-level cache whose pointers share an offset from the register size
// (malloc's 16-byte alignment against 32- or 64-byte registers), the first elements go on their
// own and the registers start on the boundary (1.9x faster on 16 Mi float pairs with AVX2; in
// cache it measured no gain: the extra partial register eats it).
template <class S, class T, class TSource>
ROTA_KERNEL void batch_slerp_run_registers(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                                           std::size_t n) noexcept {
    constexpr std::size_t width = S::lanes;
    constexpr std::size_t register_bytes = width * sizeof(T);
    std::size_t base = 0;
    const auto offset = [](const void* p) { return reinterpret_cast<std::uintptr_t>(p) % register_bytes; };
    const std::size_t peel = (register_bytes - offset(a)) % register_bytes;
    if (n >= 4096 && peel % sizeof(quat<T>) == 0 && offset(b) == offset(a) && offset(out) == offset(a) &&
        batch_slerp_register_partial<S>(a, b, t, out, 0, peel / sizeof(quat<T>)))
        base = peel / sizeof(quat<T>);
    while (n - base >= width) {
        const std::size_t left = (n - base) / width;
        const std::size_t registers = left < batch_simd_registers ? left : batch_simd_registers;
        const std::size_t end = base + registers * width;
        if (!batch_slerp_registers<S>(
                a + base, b + base,
                [&t, base](std::size_t i) ROTA_KERNEL_LAMBDA { return t.template lanes<S>(base + i); }, out + base,
                registers))
            batch_slerp_portable(a, b, t, out, base, end);
        base = end;
    }
    if (base < n && !batch_slerp_register_partial<S>(a, b, t, out, base, n - base))
        batch_slerp_portable(a, b, t, out, base, n);
}

// out[i] = slerp(a[i], b[i], t.at(i)) for i < n with level L's kernels: its registers where it
// has them for T, the portable blocks otherwise.
template <batch_level L, class T, class TSource>
ROTA_KERNEL void batch_slerp_at(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                                std::size_t n) noexcept {
    constexpr std::size_t width = register_width<L, T>;
    if constexpr (width >= 2 && ROTA_SIMD_VECTORS) {
        batch_slerp_run_registers<vector_path<T, width>>(a, b, t, out, n);
    } else {
        batch_slerp_portable(a, b, t, out, 0, n);
    }
}

// out[i] = slerp(a[i], b[i], t.at(i)) for i < n, on the active level (batch.hpp).
template <class T, class TSource>
inline void batch_slerp_run(const quat<T>* a, const quat<T>* b, const TSource& t, quat<T>* out,
                            std::size_t n) noexcept {
    run_at_level([&](auto level) ROTA_KERNEL_LAMBDA { batch_slerp_at<decltype(level)::value>(a, b, t, out, n); });
}

}  // namespace rota::detail
