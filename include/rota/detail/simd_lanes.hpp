// SPDX-License-Identifier: MIT
// rota/detail/simd_lanes.hpp: vlanes<T, N>, N lanes of T in one vector register of the compilers'
// vector extensions (g++ >= 12, clang++), with the lane operations of lanes.hpp, so that the very
// kernels written for scalars run on N elements at once; and the loads and stores batch.hpp's
// register paths need (quaternions transposed into one register per component, t in the same
// lane order, records of floats transposed into rows). No intrinsics: the same code becomes SSE2,
// AVX2, AVX-512 or NEON instructions depending on the target the function it is inlined into is
// compiled for (batch.hpp's entry points carry the target attributes; see simd.hpp). Included only
// through simd.hpp.
#pragma once

#include "simd.hpp"  // declares what this header defines; includes it only where it applies

#if ROTA_SIMD_VECTORS

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "../config.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "lanes.hpp"

// Passing 32- and 64-byte vectors between functions that are always inlined changes no ABI; g++
// warns anyway (-Wpsabi) when the translation unit itself does not target AVX, and reports it where
// the templates are instantiated, at the end of the translation unit: so the warning stays off for
// the rest of a translation unit that includes batch.hpp (it concerns nothing else).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rota::detail {

template <class T, std::size_t N>
struct vector_register {
    typedef T type __attribute__((vector_size(N * sizeof(T))));
};

// A comparison's lanes, kept as the pair compared and evaluated only inside the select that uses
// it (snap_where). g++ lowers a mask that is stored, combined or passed on as a value of its own
// in the helpers' baseline code, before they are inlined into the AVX-512 functions: one
// comparison per lane. Every comparison below therefore sits directly in a select (a ? b : c).
template <class T, std::size_t N>
struct vequal;
template <class T, std::size_t N>
struct vlanes {
    using register_type = typename vector_register<T, N>::type;
    static constexpr std::size_t count = N;
    register_type v;
    vlanes() = default;
    // Scalars broadcast, as in the kernels. s - 0 is s for every s (-0 included) and compiles to one
    // broadcast; 0 + s is an addition (+0 + -0 = +0), and a braced list of N copies went through
    // the stack.
    ROTA_KERNEL vlanes(T s) noexcept : v(register_type{} + s) {}  // NOLINT: implicit, as for scalars
    ROTA_KERNEL explicit vlanes(const register_type& x) noexcept : v(x) {}
};

// A run-time scalar in every lane: s - 0 is s for every s (-0 included) and compiles to one
// broadcast (the constructor's 0 + s is an addition first; kept there: the slerp kernel's
// constants measured 2x slower with s - 0, for reasons of g++'s own).
template <class V, class T, std::size_t N = V::count>
ROTA_KERNEL V splat(T s) noexcept {
    return V(s - typename V::register_type{});
}

template <class T, std::size_t N>
struct lane_scalar<vlanes<T, N>> {
    using type = T;
};

template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> operator+(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(a.v + b.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> operator-(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(a.v - b.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> operator-(const vlanes<T, N>& a) noexcept {
    return vlanes<T, N>(-a.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> operator*(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(a.v * b.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> operator/(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(a.v / b.v);
}
template <class T, std::size_t N>
struct vequal {
    const vlanes<T, N>& a;
    const vlanes<T, N>& b;
};
// a == b lane by lane on raw vector registers: exactly_equal's lane form (an exact comparison is
// meant), without the -Wfloat-equal warning a consumer may have enabled.
template <class R>
ROTA_KERNEL auto equal_mask(const R& a, const R& b) noexcept {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
    return a == b;
#pragma GCC diagnostic pop
}
template <class T, std::size_t N>
ROTA_KERNEL vequal<T, N> operator==(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return {a, b};
}
// exactly_equal (core/scalar.hpp) of lanes: the lane-wise comparison, for snap_where.
template <class T, std::size_t N>
ROTA_KERNEL vequal<T, N> exactly_equal(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return {a, b};
}
// The lane helpers of lanes.hpp. No folding to guard against in explicit vector code
// (opaque_constant); a < b ? a : b keeps the scalar form's NaN rule (the second argument wins).
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> opaque_constant(const vlanes<T, N>& c, const vlanes<T, N>&) noexcept {
    return c;
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> min_of(const vlanes<T, N>& a, const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(a.v < b.v ? a.v : b.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> mul_add(const vlanes<T, N>& a, const vlanes<T, N>& b, const vlanes<T, N>& c) noexcept {
    return vlanes<T, N>(a.v * b.v + c.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> snap_where(const vequal<T, N>& replace, const vlanes<T, N>& value,
                                    const vlanes<T, N>& x) noexcept {
    return vlanes<T, N>(equal_mask(replace.a.v, replace.b.v) ? value.v : x.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> select_less(const vlanes<T, N>& x, const vlanes<T, N>& y, const vlanes<T, N>& a,
                                     const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>(x.v < y.v ? a.v : b.v);
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> flip_sign_where_negative(const vlanes<T, N>& x, const vlanes<T, N>& d) noexcept {
    return vlanes<T, N>(d.v < T(0) ? -x.v : x.v);
}
// lane_math.hpp's bit helpers on registers: the lanes' bits as unsigned integers of their width,
// and a select on one of those bits (the comparison inside the select: see vequal).
template <class T>
using lane_bits_of = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
template <class T, std::size_t N>
using bits_register = typename vector_register<lane_bits_of<T>, N>::type;
template <class T, std::size_t N>
ROTA_KERNEL bits_register<T, N> rounded_bits(const vlanes<T, N>& y) noexcept {
    bits_register<T, N> bits;
    std::memcpy(&bits, &y.v, sizeof bits);
    return bits;
}
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> select_bit(const bits_register<T, N>& bits, unsigned bit, const vlanes<T, N>& a,
                                    const vlanes<T, N>& b) noexcept {
    return vlanes<T, N>((bits & static_cast<lane_bits_of<T>>(bit)) != 0 ? a.v : b.v);
}

// Nonzero if a lane has !(lo <= x <= hi) (outside, or NaN): x clamped to [lo, hi] differs from x
// (NaN differs from everything) in those lanes, flagged 1, summed over the lanes by rotations of
// N/2, N/4, ... 1 lanes, and lane 0 read. (Selects only: see vequal.)
template <std::size_t Shift, class V, std::size_t... I>
ROTA_KERNEL V rotate_lanes(const V& v, std::index_sequence<I...>) noexcept {
    return __builtin_shufflevector(v, v, ((I + Shift) % sizeof...(I))...);
}
template <std::size_t Shift, std::size_t N, class V>
ROTA_KERNEL V sum_fold(const V& v) noexcept {
    if constexpr (Shift == 0)
        return v;
    else
        return sum_fold<Shift / 2, N>(v + rotate_lanes<Shift>(v, std::make_index_sequence<N>{}));
}
template <class T, std::size_t N>
ROTA_KERNEL unsigned lanes_outside(const vlanes<T, N>& x, T lo, T hi) noexcept {
    using R = typename vlanes<T, N>::register_type;
    const R low = lo - R{}, high = hi - R{}, zero = R{}, one = T(1) - R{};
    R clamped = x.v < low ? low : x.v;
    clamped = clamped > high ? high : clamped;
    const R flags = equal_mask(clamped, x.v) ? zero : one;
    return exactly_equal(sum_fold<N / 2, N>(flags)[0], T(0)) ? 0u : 1u;
}
template <class T, std::size_t N>
ROTA_KERNEL unsigned lanes_outside_unit_interval(const vlanes<T, N>& t) noexcept {
    using R = typename vlanes<T, N>::register_type;
    const R zero = R{}, one = T(1) - R{};
    R clamped = t.v < zero ? zero : t.v;
    clamped = clamped > one ? one : clamped;
    const R flags = equal_mask(clamped, t.v) ? zero : one;
    return exactly_equal(sum_fold<N / 2, N>(flags)[0], T(0)) ? 0u : 1u;
}

// 1 / sqrt(x) for x > 0 (normal, finite), to ~3 u: the bit-pattern seed and Newton steps of
// polar_newton.hpp's newton_sqrt (compilers vectorise no std::sqrt: it may set errno).
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> reciprocal_sqrt(const vlanes<T, N>& x) noexcept {
    using B = bits_register<T, N>;
    using R = typename vlanes<T, N>::register_type;
    constexpr lane_bits_of<T> magic =
        sizeof(T) == 4 ? lane_bits_of<T>(0x5f375a86u) : lane_bits_of<T>(0x5fe6eb50c7b537a9ull);
    B bits;
    std::memcpy(&bits, &x.v, sizeof bits);
    bits = magic - (bits >> 1);
    R y;
    std::memcpy(&y, &bits, sizeof y);
    const R half_x = x.v * T(0.5);
    ROTA_UNROLL for (int i = 0; i < (sizeof(T) == 4 ? 3 : 4); ++i) y = y * (T(1.5) - half_x * y * y);
    return vlanes<T, N>(y);
}

// ---- loads and stores ---------------------------------------------------------------------------

template <class T, std::size_t N>
[[nodiscard]] ROTA_KERNEL vlanes<T, N> load_unaligned(const T* p) noexcept {
    vlanes<T, N> r;
    std::memcpy(&r.v, p, sizeof r.v);
    return r;
}
template <class T, std::size_t N>
ROTA_KERNEL void store_unaligned(T* p, const vlanes<T, N>& x) noexcept {
    std::memcpy(p, &x.v, sizeof x.v);
}

// Quaternions <-> one register per component. N quaternions x y z w (4 N values, four registers)
// go through two stages of interleaves within 128-bit lanes (the unpack instructions of SSE, AVX,
// AVX-512; NEON's zips), which leave the lanes in the order
//   lane i holds quaternion (i % 4) (N / 4) + i / 4
// (0 2 4 6 1 3 5 7 for 8 floats): every lane is independent, so t is loaded in the same order
// (load_in_lane_order) and store_quats undoes it. Floats: N = 4, 8, 16; doubles: N = 2 (one
// unpack stage, lanes in order), 4, 8.
template <std::size_t N>
struct quat_shuffles {
    static_assert(N % 4 == 0, "rota::detail::quat_shuffles: a multiple of 4 lanes");
    // The element of the source for result lane i, as __builtin_shufflevector's index (b's
    // elements follow a's).
    // unpack (float): per 128-bit lane k, (a, b) elements lo: 0 0 1 1, hi: 2 2 3 3 of that lane.
    static constexpr std::size_t unpack_float(bool hi, std::size_t i) {
        return (i / 4) * 4 + (hi ? 2 : 0) + (i % 4) / 2 + (i % 2) * N;
    }
    // unpack of pairs (float) / of single doubles (double): per 128-bit lane, a's pair then b's.
    static constexpr std::size_t unpack_pairs(bool hi, std::size_t i) {
        return (i / 4) * 4 + (hi ? 2 : 0) + (i % 2) + ((i % 4) / 2) * N;
    }
    static constexpr std::size_t unpack_double(bool hi, std::size_t i) {
        return (i / 2) * 2 + (hi ? 1 : 0) + (i % 2) * N;
    }
    // 128-bit halves within 256-bit groups (double): lo: a's low half then b's; hi: the high halves.
    static constexpr std::size_t halves(bool hi, std::size_t i) {
        return (i / 4) * 4 + (hi ? 2 : 0) + (i % 2) + ((i % 4) / 2) * N;
    }
    static constexpr std::size_t lane_order(std::size_t i) { return (i % 4) * (N / 4) + i / 4; }
};

template <class T, std::size_t N, class F, std::size_t... I>
ROTA_KERNEL vlanes<T, N> shuffle(const vlanes<T, N>& a, const vlanes<T, N>& b, std::index_sequence<I...>) noexcept {
    return vlanes<T, N>(__builtin_shufflevector(a.v, b.v, F::index(I)...));
}
// One interleave stage as shuffle's index map: result lane i takes element Stage(Hi, i), Stage one
// of quat_shuffles' unpack_float, unpack_pairs, unpack_double and halves.
template <std::size_t (*Stage)(bool, std::size_t), bool Hi>
struct stage_of {
    static constexpr std::size_t index(std::size_t i) { return Stage(Hi, i); }
};
template <class S, std::size_t N>
struct lane_order_of {
    static constexpr std::size_t index(std::size_t i) { return S::lane_order(i); }
};

// Both stages of the transposes (load_quats, store_quats, transpose8): First interleaves (a, b) and
// (c, d), low and high halves; Second the two low results, then the two high ones.
template <class T, std::size_t N, std::size_t (*First)(bool, std::size_t), std::size_t (*Second)(bool, std::size_t)>
ROTA_KERNEL lanes4<vlanes<T, N>> interleave_twice(const vlanes<T, N>& a, const vlanes<T, N>& b, const vlanes<T, N>& c,
                                                  const vlanes<T, N>& d) noexcept {
    using I = std::make_index_sequence<N>;
    const auto ab_lo = shuffle<T, N, stage_of<First, false>>(a, b, I{});
    const auto ab_hi = shuffle<T, N, stage_of<First, true>>(a, b, I{});
    const auto cd_lo = shuffle<T, N, stage_of<First, false>>(c, d, I{});
    const auto cd_hi = shuffle<T, N, stage_of<First, true>>(c, d, I{});
    return {shuffle<T, N, stage_of<Second, false>>(ab_lo, cd_lo, I{}),
            shuffle<T, N, stage_of<Second, true>>(ab_lo, cd_lo, I{}),
            shuffle<T, N, stage_of<Second, false>>(ab_hi, cd_hi, I{}),
            shuffle<T, N, stage_of<Second, true>>(ab_hi, cd_hi, I{})};
}

// Two doubles per register (SSE2, NEON): q0 = (x y | z w), q1 likewise, to x = (q0.x q1.x), ...
template <std::size_t Hi>
struct unpack2_of {
    static constexpr std::size_t index(std::size_t i) { return Hi + i * 2; }
};

template <class T, std::size_t N>
ROTA_KERNEL lanes4<vlanes<T, N>> load_quats(const quat<T>* q) noexcept {
    using I = std::make_index_sequence<N>;
    const T* p = &q->x;
    const vlanes<T, N> r0 = load_unaligned<T, N>(p), r1 = load_unaligned<T, N>(p + N);
    const vlanes<T, N> r2 = load_unaligned<T, N>(p + 2 * N), r3 = load_unaligned<T, N>(p + 3 * N);
    if constexpr (N == 2) {  // r0 = q0.xy, r1 = q0.zw, r2 = q1.xy, r3 = q1.zw
        return {shuffle<T, N, unpack2_of<0>>(r0, r2, I{}), shuffle<T, N, unpack2_of<1>>(r0, r2, I{}),
                shuffle<T, N, unpack2_of<0>>(r1, r3, I{}), shuffle<T, N, unpack2_of<1>>(r1, r3, I{})};
    } else if constexpr (std::is_same_v<T, float>) {
        using S = quat_shuffles<N>;
        return interleave_twice<T, N, S::unpack_float, S::unpack_pairs>(r0, r1, r2, r3);
    } else {
        // Per 256-bit group: (x z) and (y w) pairs of two quaternions, then the 128-bit halves,
        // which come out as x, z, y, w.
        using S = quat_shuffles<N>;
        const lanes4<vlanes<T, N>> xzyw = interleave_twice<T, N, S::unpack_double, S::halves>(r0, r1, r2, r3);
        return {xzyw.x, xzyw.z, xzyw.y, xzyw.w};
    }
}
template <class T, std::size_t N>
ROTA_KERNEL void store_quats(quat<T>* q, const lanes4<vlanes<T, N>>& c) noexcept {
    using I = std::make_index_sequence<N>;
    T* p = &q->x;
    lanes4<vlanes<T, N>> r;
    if constexpr (N == 2) {
        r.x = shuffle<T, N, unpack2_of<0>>(c.x, c.y, I{}), r.y = shuffle<T, N, unpack2_of<0>>(c.z, c.w, I{});
        r.z = shuffle<T, N, unpack2_of<1>>(c.x, c.y, I{}), r.w = shuffle<T, N, unpack2_of<1>>(c.z, c.w, I{});
    } else if constexpr (std::is_same_v<T, float>) {
        using S = quat_shuffles<N>;
        r = interleave_twice<T, N, S::unpack_float, S::unpack_pairs>(c.x, c.y, c.z, c.w);
    } else {
        // load_quats' stages undone: the halves of (x z) and of (y w) first, then single doubles.
        using S = quat_shuffles<N>;
        r = interleave_twice<T, N, S::halves, S::unpack_double>(c.x, c.z, c.y, c.w);
    }
    store_unaligned(p, r.x);
    store_unaligned(p + N, r.y);
    store_unaligned(p + 2 * N, r.z);
    store_unaligned(p + 3 * N, r.w);
}
// N consecutive values (one per quaternion) in load_quats' lane order.
template <class T, std::size_t N>
ROTA_KERNEL vlanes<T, N> load_in_lane_order(const T* p) noexcept {
    const vlanes<T, N> r = load_unaligned<T, N>(p);
    if constexpr (N == 2)
        return r;  // in order
    else
        return shuffle<T, N, lane_order_of<quat_shuffles<N>, N>>(r, r, std::make_index_sequence<N>{});
}

// ---- records of K values <-> K registers (batch_ops.hpp) --------------------------------------------

// N records of K values each (K N consecutive values) to one register per field (field j, lane i =
// value i K + j), and back. Shuffles that cross 128-bit lanes cost three times the others (and
// their index vectors a load each), so the records go in groups of G = 16 bytes / sizeof(T) (4
// floats, 2 doubles), one group per 128-bit lane: register c takes chunk c (16 bytes) of every
// group, one load and N / G - 1 inserts; then within every 128-bit lane a chain of two-input
// shuffles brings field j's values together (the same pattern in every lane: unpack, shufps and
// blend instructions, no index vectors), one shuffle per chunk after the first. store_fields does
// the reverse. Lane l of a 128-bit lane, field j: value l K + j of the group, in chunk (l K + j) / G.
// vec3 and quaternions of floats at 8 and 16 lanes take whole-register loads and stores instead
// (load_vec3_fields, load_quat_fields below: fewer instructions, the same lanes).
template <std::size_t K, std::size_t N, std::size_t G, std::size_t J, std::size_t C>
struct field_gather {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t base = i - i % G, e = (i % G) * K + J;
        return e / G == C ? N + base + e % G : i;
    }
};
template <std::size_t K, std::size_t N, std::size_t G, std::size_t J>
struct field_first {  // the first chunk's lanes
    static constexpr std::size_t index(std::size_t i) { return i - i % G + ((i % G) * K + J) % G; }
};
template <class T, std::size_t N, std::size_t K, std::size_t J, std::size_t... C>
ROTA_KERNEL vlanes<T, N> gather_field(const vlanes<T, N>* chunks, std::index_sequence<C...>) noexcept {
    using I = std::make_index_sequence<N>;
    constexpr std::size_t g = 16 / sizeof(T), first = J / g, last = ((g - 1) * K + J) / g;
    vlanes<T, N> acc = shuffle<T, N, field_first<K, N, g, J>>(chunks[first], chunks[first], I{});
    ((C > first && C <= last ? (void)(acc = shuffle<T, N, field_gather<K, N, g, J, C>>(acc, chunks[C], I{})) : (void)0),
     ...);
    return acc;
}
// Two registers of M lanes side by side, and the halves of one (the 128-bit inserts and extracts;
// memcpy into part of a register went through the stack).
template <std::size_t... I, class T, std::size_t M>
ROTA_KERNEL vlanes<T, 2 * M> concat(const vlanes<T, M>& lo, const vlanes<T, M>& hi,
                                    std::index_sequence<I...>) noexcept {
    return vlanes<T, 2 * M>(__builtin_shufflevector(lo.v, hi.v, I...));
}
template <std::size_t Offset, class T, std::size_t N, std::size_t... I>
ROTA_KERNEL vlanes<T, N / 2> half(const vlanes<T, N>& r, std::index_sequence<I...>) noexcept {
    return vlanes<T, N / 2>(__builtin_shufflevector(r.v, r.v, (Offset + I)...));
}
// Chunk c (16 bytes) of groups [first, first + N / G) into one register.
template <class T, std::size_t N, std::size_t K>
ROTA_KERNEL vlanes<T, N> load_chunks(const T* records, std::size_t c, std::size_t first = 0) noexcept {
    constexpr std::size_t g = 16 / sizeof(T);
    if constexpr (N == g) {
        return load_unaligned<T, N>(records + first * g * K + c * g);
    } else {
        return concat(load_chunks<T, N / 2, K>(records, c, first),
                      load_chunks<T, N / 2, K>(records, c, first + N / 2 / g), std::make_index_sequence<N>{});
    }
}
// Four floats per record (quaternions): the 4 x 4 transpose within every 128-bit lane, two stages of
// unpacks (the chain above would take 16 shuffles for what this does in 8). Its own inverse.
template <std::size_t Stage, bool Hi>
struct in_lane_unpack {
    static constexpr std::size_t index4(std::size_t l, std::size_t n) {
        // stage 0: unpcklps / unpckhps (a0 b0 a1 b1 | a2 b2 a3 b3); stage 1: the 64-bit halves
        return Stage == 0 ? (Hi ? 2 : 0) + l / 2 + (l % 2) * n : (Hi ? 2 : 0) + l % 2 + (l / 2) * n;
    }
};
template <std::size_t N, std::size_t Stage, bool Hi>
struct in_lane_unpack_of {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t base = i - i % 4, k = in_lane_unpack<Stage, Hi>::index4(i % 4, N);
        return k >= N ? N + base + (k - N) : base + k;
    }
};
template <std::size_t N>
ROTA_KERNEL void transpose4_in_lanes(vlanes<float, N>* r) noexcept {
    using I = std::make_index_sequence<N>;
    const vlanes<float, N> t0 = shuffle<float, N, in_lane_unpack_of<N, 0, false>>(r[0], r[1], I{});
    const vlanes<float, N> t1 = shuffle<float, N, in_lane_unpack_of<N, 0, true>>(r[0], r[1], I{});
    const vlanes<float, N> t2 = shuffle<float, N, in_lane_unpack_of<N, 0, false>>(r[2], r[3], I{});
    const vlanes<float, N> t3 = shuffle<float, N, in_lane_unpack_of<N, 0, true>>(r[2], r[3], I{});
    r[0] = shuffle<float, N, in_lane_unpack_of<N, 1, false>>(t0, t2, I{});
    r[1] = shuffle<float, N, in_lane_unpack_of<N, 1, true>>(t0, t2, I{});
    r[2] = shuffle<float, N, in_lane_unpack_of<N, 1, false>>(t1, t3, I{});
    r[3] = shuffle<float, N, in_lane_unpack_of<N, 1, true>>(t1, t3, I{});
}

// Three floats per record (vec3), 8 or 16 records: whole-register loads and stores instead of the
// 16-byte chunks above (their inserts and extracts and the per-field chains were most of
// batch::rotate's and transform_points' instructions: callgrind at AVX2, 11.5 -> 7.8 and 7.8 -> 5.1
// per element with the quaternions' loads below).
//   8 (AVX2): the three 32-byte registers are regrouped into the chunks (two blends and one
//   128-bit permute), then five shufps within the 128-bit lanes give x, y and z (the classic 8 x
//   float3 transpose); the store is six shufps, then the same regrouping.
//   16 (AVX-512): each field from the three 64-byte registers by two two-input permutes
//   (vpermt2ps; the index vectors stay in registers across the loop), and back.
// Lane order is the records' order either way. shufps_of: per 128-bit lane, lanes 0 and 1 from a's
// elements S0, S1 of that lane, lanes 2 and 3 from b's S2, S3 (the shufps instruction).
template <std::size_t N, std::size_t S0, std::size_t S1, std::size_t S2, std::size_t S3>
struct shufps_of {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t l = i % 4, s = l == 0 ? S0 : l == 1 ? S1 : l == 2 ? S2 : S3;
        return i - l + s + (l >= 2 ? N : 0);
    }
};
// 8 lanes: lanes [0, 4) from a's elements [A, A + 4), lanes [4, 8) from b's [B, B + 4).
template <std::size_t A, std::size_t B>
struct halves_of {
    static constexpr std::size_t index(std::size_t i) { return i < 4 ? A + i : 8 + B + i - 4; }
};
// 16 lanes, the AVX-512 load's permutes: lane i of field J is value 3 i + J of the 48, in register
// (3 i + J) / 16. R = 1 (a = register 0, b = register 1) takes the values of those two; R = 2
// (a = that result, b = register 2) keeps a's lane unless the value is in register 2.
template <std::size_t J, std::size_t R>
struct field_from_register {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t e = 3 * i + J;
        return e / 16 == R ? 16 + e % 16 : R == 1 && e / 16 == 0 ? e : i;
    }
};
// The store's permutes: lane i of register R is value e = 16 R + i of the 48, lane e / 3 of field
// e % 3; the first permute (a = field 0, b = field 1) takes fields 0 and 1, the second (a = that
// result, b = field 2) field 2.
template <std::size_t R, bool Second>
struct register_from_fields {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t e = 16 * R + i, j = e % 3, lane = e / 3;
        return Second ? (j == 2 ? 16 + lane : i) : (j == 2 ? i : j * 16 + lane);
    }
};
template <std::size_t N>
ROTA_KERNEL void load_vec3_fields(const float* p, vlanes<float, N>* f) noexcept {
    using V = vlanes<float, N>;
    using I = std::make_index_sequence<N>;
    const V r0 = load_unaligned<float, N>(p), r1 = load_unaligned<float, N>(p + N),
            r2 = load_unaligned<float, N>(p + 2 * N);
    if constexpr (N == 8) {
        // m03 = x0 y0 z0 x1 | x4 y4 z4 x5, m14 = y1 z1 x2 y2 | y5 .., m25 = z2 x3 y3 z3 | z6 ..
        const V m03 = shuffle<float, N, halves_of<0, 4>>(r0, r1, I{});
        const V m14 = shuffle<float, N, halves_of<4, 0>>(r0, r2, I{});
        const V m25 = shuffle<float, N, halves_of<0, 4>>(r1, r2, I{});
        const V xy = shuffle<float, N, shufps_of<N, 2, 3, 1, 2>>(m14, m25, I{});  // x2 y2 x3 y3
        const V yz = shuffle<float, N, shufps_of<N, 1, 2, 0, 1>>(m03, m14, I{});  // y0 z0 y1 z1
        f[0] = shuffle<float, N, shufps_of<N, 0, 3, 0, 2>>(m03, xy, I{});
        f[1] = shuffle<float, N, shufps_of<N, 0, 2, 1, 3>>(yz, xy, I{});
        f[2] = shuffle<float, N, shufps_of<N, 1, 3, 0, 3>>(yz, m25, I{});
    } else {
        const V x = shuffle<float, N, field_from_register<0, 1>>(r0, r1, I{});
        const V y = shuffle<float, N, field_from_register<1, 1>>(r0, r1, I{});
        const V z = shuffle<float, N, field_from_register<2, 1>>(r0, r1, I{});
        f[0] = shuffle<float, N, field_from_register<0, 2>>(x, r2, I{});
        f[1] = shuffle<float, N, field_from_register<1, 2>>(y, r2, I{});
        f[2] = shuffle<float, N, field_from_register<2, 2>>(z, r2, I{});
    }
}
template <std::size_t N>
ROTA_KERNEL void store_vec3_fields(const vlanes<float, N>* f, float* p) noexcept {
    using V = vlanes<float, N>;
    using I = std::make_index_sequence<N>;
    V r0, r1, r2;
    if constexpr (N == 8) {
        const V t0 = shuffle<float, N, shufps_of<N, 0, 2, 0, 2>>(f[0], f[1], I{});  // x0 x2 y0 y2
        const V t1 = shuffle<float, N, shufps_of<N, 1, 3, 1, 3>>(f[1], f[2], I{});  // y1 y3 z1 z3
        const V t2 = shuffle<float, N, shufps_of<N, 0, 2, 1, 3>>(f[2], f[0], I{});  // z0 z2 x1 x3
        const V m03 = shuffle<float, N, shufps_of<N, 0, 2, 0, 2>>(t0, t2, I{});
        const V m14 = shuffle<float, N, shufps_of<N, 0, 2, 1, 3>>(t1, t0, I{});
        const V m25 = shuffle<float, N, shufps_of<N, 1, 3, 1, 3>>(t2, t1, I{});
        r0 = shuffle<float, N, halves_of<0, 0>>(m03, m14, I{});
        r1 = shuffle<float, N, halves_of<0, 4>>(m25, m03, I{});
        r2 = shuffle<float, N, halves_of<4, 4>>(m14, m25, I{});
    } else {
        r0 = shuffle<float, N, register_from_fields<0, true>>(
            shuffle<float, N, register_from_fields<0, false>>(f[0], f[1], I{}), f[2], I{});
        r1 = shuffle<float, N, register_from_fields<1, true>>(
            shuffle<float, N, register_from_fields<1, false>>(f[0], f[1], I{}), f[2], I{});
        r2 = shuffle<float, N, register_from_fields<2, true>>(
            shuffle<float, N, register_from_fields<2, false>>(f[0], f[1], I{}), f[2], I{});
    }
    store_unaligned(p, r0);
    store_unaligned(p + N, r1);
    store_unaligned(p + 2 * N, r2);
}
// Four floats per record (quaternions), 8 or 16 records, through whole-register loads and stores
// as well (the 16-byte chunks took an insert each, and at AVX-512 two more moves).
//   8 (AVX2): 128-bit permutes regroup the four 32-byte registers into the chunks of
//   transpose4_in_lanes (quaternions c and c + 4 in register c), and back.
//   16 (AVX-512): two fields of eight quaternions per register from each pair of 64-byte registers
//   (vpermt2ps: x y, then z w), then each field's two halves side by side (vshuff32x4), and back.
// The 16-lane stages as interleave_twice's index maps (b's elements follow a's at 16):
//   pairs     field i / 8 + 2 Hi of quaternion i % 8 of a and b (value 4 (i % 8) + field);
//   half256   lanes [0, 8) from a's 256-bit half Hi, lanes [8, 16) from b's;
//   quats     the inverse of pairs: quaternion 4 Hi + i / 4, field i % 4, from a (x y) or b (z w).
struct quat16_shuffles {
    static constexpr std::size_t pairs(bool hi, std::size_t i) { return 4 * (i % 8) + i / 8 + (hi ? 2 : 0); }
    static constexpr std::size_t half256(bool hi, std::size_t i) { return (i < 8 ? 0 : 8) + (hi ? 8 : 0) + i; }
    static constexpr std::size_t quats(bool hi, std::size_t i) {
        const std::size_t q = (hi ? 4 : 0) + i / 4, j = i % 4;
        return j < 2 ? 8 * j + q : 16 + 8 * (j - 2) + q;
    }
};
template <std::size_t N>
ROTA_KERNEL void load_quat_fields(const float* p, vlanes<float, N>* f) noexcept {
    using V = vlanes<float, N>;
    using I = std::make_index_sequence<N>;
    V r[4];
    ROTA_UNROLL for (std::size_t k = 0; k < 4; ++k) r[k] = load_unaligned<float, N>(p + k * N);
    if constexpr (N == 8) {
        f[0] = shuffle<float, N, halves_of<0, 0>>(r[0], r[2], I{});
        f[1] = shuffle<float, N, halves_of<4, 4>>(r[0], r[2], I{});
        f[2] = shuffle<float, N, halves_of<0, 0>>(r[1], r[3], I{});
        f[3] = shuffle<float, N, halves_of<4, 4>>(r[1], r[3], I{});
        transpose4_in_lanes(f);
    } else {
        using S = quat16_shuffles;
        const lanes4<V> g = interleave_twice<float, N, S::pairs, S::half256>(r[0], r[1], r[2], r[3]);
        f[0] = g.x, f[1] = g.y, f[2] = g.z, f[3] = g.w;
    }
}
template <std::size_t N>
ROTA_KERNEL void store_quat_fields(const vlanes<float, N>* f, float* p) noexcept {
    using V = vlanes<float, N>;
    using I = std::make_index_sequence<N>;
    V r[4];
    if constexpr (N == 8) {
        V c[4] = {f[0], f[1], f[2], f[3]};
        transpose4_in_lanes(c);
        r[0] = shuffle<float, N, halves_of<0, 0>>(c[0], c[1], I{});
        r[1] = shuffle<float, N, halves_of<0, 0>>(c[2], c[3], I{});
        r[2] = shuffle<float, N, halves_of<4, 4>>(c[0], c[1], I{});
        r[3] = shuffle<float, N, halves_of<4, 4>>(c[2], c[3], I{});
    } else {
        using S = quat16_shuffles;
        const lanes4<V> g = interleave_twice<float, N, S::half256, S::quats>(f[0], f[1], f[2], f[3]);
        r[0] = g.x, r[1] = g.y, r[2] = g.z, r[3] = g.w;
    }
    ROTA_UNROLL for (std::size_t k = 0; k < 4; ++k) store_unaligned(p + k * N, r[k]);
}
template <std::size_t K, class T, std::size_t N>
inline constexpr bool whole_register_vec3 = K == 3 && std::is_same_v<T, float> && (N == 8 || N == 16);
template <std::size_t K, class T, std::size_t N>
inline constexpr bool whole_register_quat = K == 4 && std::is_same_v<T, float> && (N == 8 || N == 16);

template <std::size_t K, class T, std::size_t N, std::size_t... J>
ROTA_KERNEL void load_fields(const T* records, vlanes<T, N>* fields, std::index_sequence<J...>) noexcept {
    vlanes<T, N> chunks[K];
    ROTA_UNROLL for (std::size_t c = 0; c < K; ++c) chunks[c] = load_chunks<T, N, K>(records, c);
    if constexpr (K == 4 && std::is_same_v<T, float>) {
        transpose4_in_lanes(chunks);
        ROTA_UNROLL for (std::size_t j = 0; j < 4; ++j) fields[j] = chunks[j];
    } else {
        ((fields[J] = gather_field<T, N, K, J>(chunks, std::make_index_sequence<K>{})), ...);
    }
}
template <std::size_t K, class T, std::size_t N>
ROTA_KERNEL void load_fields(const T* records, vlanes<T, N>* fields) noexcept {
    if constexpr (K == 1)
        fields[0] = load_unaligned<T, N>(records);
    else if constexpr (whole_register_vec3<K, T, N>)
        load_vec3_fields<N>(records, fields);
    else if constexpr (whole_register_quat<K, T, N>)
        load_quat_fields<N>(records, fields);
    else
        load_fields<K>(records, fields, std::make_index_sequence<K>{});
}
// Chunk c of every group: lane l of a 128-bit lane holds value c G + l of its group, which is
// field (c G + l) % K of record (c G + l) / K.
template <std::size_t K, std::size_t N, std::size_t G, std::size_t C, std::size_t F>
struct chunk_from_field {
    static constexpr std::size_t index(std::size_t i) {
        const std::size_t base = i - i % G, e = C * G + i % G;
        return e % K == F ? N + base + e / K : i;
    }
};
template <class T, std::size_t N, std::size_t K, std::size_t C, std::size_t... F>
ROTA_KERNEL vlanes<T, N> scatter_chunk(const vlanes<T, N>* fields, std::index_sequence<F...>) noexcept {
    using I = std::make_index_sequence<N>;
    constexpr std::size_t g = 16 / sizeof(T);
    vlanes<T, N> acc = fields[(C * g) % K];
    ((acc = shuffle<T, N, chunk_from_field<K, N, g, C, F>>(acc, fields[F], I{})), ...);
    return acc;
}
template <class T, std::size_t N, std::size_t K>
ROTA_KERNEL void store_chunks(T* records, std::size_t c, const vlanes<T, N>& r, std::size_t first = 0) noexcept {
    constexpr std::size_t g = 16 / sizeof(T);
    if constexpr (N == g) {
        store_unaligned(records + first * g * K + c * g, r);
    } else {
        store_chunks<T, N / 2, K>(records, c, half<0>(r, std::make_index_sequence<N / 2>{}), first);
        store_chunks<T, N / 2, K>(records, c, half<N / 2>(r, std::make_index_sequence<N / 2>{}), first + N / 2 / g);
    }
}
template <std::size_t K, class T, std::size_t N, std::size_t... C>
ROTA_KERNEL void store_fields(const vlanes<T, N>* fields, T* records, std::index_sequence<C...>) noexcept {
    if constexpr (K == 4 && std::is_same_v<T, float>) {
        vlanes<T, N> chunks[4] = {fields[0], fields[1], fields[2], fields[3]};
        transpose4_in_lanes(chunks);
        ROTA_UNROLL for (std::size_t c = 0; c < 4; ++c) store_chunks<T, N, K>(records, c, chunks[c]);
    } else {
        (store_chunks<T, N, K>(records, C, scatter_chunk<T, N, K, C>(fields, std::make_index_sequence<K>{})), ...);
    }
}
template <std::size_t K, class T, std::size_t N>
ROTA_KERNEL void store_fields(const vlanes<T, N>* fields, T* records) noexcept {
    if constexpr (K == 1)
        store_unaligned(records, fields[0]);
    else if constexpr (whole_register_vec3<K, T, N>)
        store_vec3_fields<N>(fields, records);
    else if constexpr (whole_register_quat<K, T, N>)
        store_quat_fields<N>(fields, records);
    else
        store_fields<K>(fields, records, std::make_index_sequence<K>{});
}

// ---- records of floats <-> rows (batch_polar.hpp) ---------------------------------------------------

// 128-bit halves of 8 floats: lo: a's low half then b's; hi: the high halves.
struct halves8_lo {
    static constexpr std::size_t index(std::size_t i) { return (i % 4) + (i / 4) * 8; }
};
struct halves8_hi {
    static constexpr std::size_t index(std::size_t i) { return (i % 4) + 4 + (i / 4) * 8; }
};

// The 8 x 8 transpose of r[0..8) in place (r[i] lane j <-> r[j] lane i): interleaves, then pairs,
// then 128-bit halves (the unpack / shuffle / permute2f128 sequence of AVX).
ROTA_KERNEL void transpose8(vlanes<float, 8> (&r)[8]) noexcept {
    using S = quat_shuffles<8>;
    using I = std::make_index_sequence<8>;
    vlanes<float, 8> u[8];
    ROTA_UNROLL for (int i = 0; i < 8; i += 4) {
        const lanes4<vlanes<float, 8>> g =
            interleave_twice<float, 8, S::unpack_float, S::unpack_pairs>(r[i], r[i + 1], r[i + 2], r[i + 3]);
        u[i] = g.x, u[i + 1] = g.y, u[i + 2] = g.z, u[i + 3] = g.w;
    }
    ROTA_UNROLL for (int i = 0; i < 4; ++i) {
        r[i] = shuffle<float, 8, halves8_lo>(u[i], u[i + 4], I{});
        r[i + 4] = shuffle<float, 8, halves8_hi>(u[i], u[i + 4], I{});
    }
}

// Records of `Fields` floats (9 for a mat3, 19 for a polar_result), 8 of them from `records`, to
// one 8-lane row per field (rows[k][j] = field k of record j), and back, 8 fields at a time by
// transposes; the fields after the last whole 8 one value at a time (a transpose for one field
// costs more than its 8 copies, and the buffered partial loads it took stalled g++'s code on
// store-to-load forwarding: batch::polar at AVX-512 10.3 -> 6.8 ns per matrix). Never touches
// memory outside the 8 records.
template <std::size_t Fields>
ROTA_KERNEL void load_records(const float* records, float* const (&rows)[Fields]) noexcept {
    constexpr std::size_t whole = Fields / 8 * 8;
    ROTA_UNROLL for (std::size_t k0 = 0; k0 < whole; k0 += 8) {
        vlanes<float, 8> r[8];
        ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) r[j] = load_unaligned<float, 8>(records + j * Fields + k0);
        transpose8(r);
        ROTA_UNROLL for (std::size_t k = 0; k < 8; ++k) store_unaligned(rows[k0 + k], r[k]);
    }
    ROTA_UNROLL for (std::size_t k = whole; k < Fields; ++k) {
        ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) rows[k][j] = records[j * Fields + k];
    }
}
template <std::size_t Fields>
ROTA_KERNEL void store_records(const float* const (&rows)[Fields], float* records) noexcept {
    constexpr std::size_t whole = Fields / 8 * 8;
    ROTA_UNROLL for (std::size_t k0 = 0; k0 < whole; k0 += 8) {
        vlanes<float, 8> r[8];
        ROTA_UNROLL for (std::size_t k = 0; k < 8; ++k) r[k] = load_unaligned<float, 8>(rows[k0 + k]);
        transpose8(r);
        ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) store_unaligned(records + j * Fields + k0, r[j]);
    }
    ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) {
        ROTA_UNROLL for (std::size_t k = whole; k < Fields; ++k) records[j * Fields + k] = rows[k][j];
    }
}

// ---- the register path's interface (batch_slerp.hpp) --------------------------------------------

// The registers of N lanes of T that batch.hpp's register paths run on, and their loads and stores.
template <class T, std::size_t N>
struct vector_path {
    using type = vlanes<T, N>;
    static constexpr std::size_t lanes = N;
    static ROTA_KERNEL lanes4<type> load_quats(const quat<T>* q) noexcept { return detail::load_quats<T, N>(q); }
    static ROTA_KERNEL void store_quats(quat<T>* q, const lanes4<type>& r) noexcept { detail::store_quats(q, r); }
    static ROTA_KERNEL type load_lanes(const T* p) noexcept { return load_in_lane_order<T, N>(p); }
    static ROTA_KERNEL void store_aligned(T* p, const type& x) noexcept { store_unaligned(p, x); }
    static ROTA_KERNEL type load_aligned(const T* p) noexcept { return load_unaligned<T, N>(p); }
    static ROTA_KERNEL unsigned outside_unit_interval(const type& t) noexcept { return lanes_outside_unit_interval(t); }
};

}  // namespace rota::detail

#endif  // ROTA_SIMD_VECTORS
