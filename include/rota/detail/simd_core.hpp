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

#include "../core/scalar.hpp"

namespace rota::detail::simd4 {

typedef float f4 __attribute__((vector_size(16)));
typedef std::int32_t i4 __attribute__((vector_size(16)));

// The 16 bytes at p (a vec4<float> or quat<float>), and back.
[[nodiscard]] ROTA_KERNEL f4 load(const void* p) noexcept {
    f4 r;
    __builtin_memcpy(&r, p, sizeof(r));
    return r;
}
ROTA_KERNEL void store(void* p, f4 v) noexcept {
    __builtin_memcpy(p, &v, sizeof(v));
}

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
// Where 32-byte vectors are native (AVX: ROTA_SIMD_PACKED4_DOUBLE), two columns of the product per
// register: half the shuffles and multiply-adds of the 16-byte form, the same sums.
ROTA_KERNEL void mat4_product(const void* a, const void* b, void* out) noexcept {
    const char* pa = static_cast<const char*>(a);
    const char* pb = static_cast<const char*>(b);
    char* po = static_cast<char*>(out);
#if ROTA_SIMD_PACKED4_DOUBLE
    typedef float f8 __attribute__((vector_size(32)));
    const auto twice = [](f4 x) ROTA_KERNEL_LAMBDA { return __builtin_shufflevector(x, x, 0, 1, 2, 3, 0, 1, 2, 3); };
    const f8 a0 = twice(load(pa)), a1 = twice(load(pa + 16)), a2 = twice(load(pa + 32)), a3 = twice(load(pa + 48));
    const auto two_columns = [&](int j) ROTA_KERNEL_LAMBDA {
        f8 bj;
        __builtin_memcpy(&bj, pb + j, sizeof(bj));
        const f8 r = ((a0 * __builtin_shufflevector(bj, bj, 0, 0, 0, 0, 4, 4, 4, 4) +
                       a1 * __builtin_shufflevector(bj, bj, 1, 1, 1, 1, 5, 5, 5, 5)) +
                      a2 * __builtin_shufflevector(bj, bj, 2, 2, 2, 2, 6, 6, 6, 6)) +
                     a3 * __builtin_shufflevector(bj, bj, 3, 3, 3, 3, 7, 7, 7, 7);
        __builtin_memcpy(po + j, &r, sizeof(r));
    };
    two_columns(0);  // written twice, not looped: g++ -O2 kept the loop and the result on the stack
    two_columns(32);
    return;
#endif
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

// The lanes I, J, K, L of v. Without AVX's three-operand shuffles, as an integer shuffle (pshufd:
// it does not overwrite its source, so no register copy precedes each permute as with shufps;
// the quaternion product took 7 % less time at -O2 with g++).
template <int I, int J, int K, int L>
[[nodiscard]] ROTA_KERNEL f4 permute(f4 v) noexcept {
#if defined(__SSE2__) && !defined(__AVX__)
    const i4 b = (i4)v;
    return (f4)__builtin_shufflevector(b, b, I, J, K, L);
#else
    return __builtin_shufflevector(v, v, I, J, K, L);
#endif
}

// The Hamilton product a b of two quaternions (x, y, z, w), in the scalar form's order
// (core/quat.hpp, GLM's): ((a b.w + (a.w, a.w, a.w, -a.x) (b.x, b.y, b.z, b.x))
//                  + (a.y, a.z, a.x, -a.y) (b.z, b.x, b.y, b.y)) - (a.z, a.x, a.y, a.z) (b.y, b.z, b.x, b.z).
ROTA_KERNEL void quat_product(const void* pa, const void* pb, void* out) noexcept {
    const f4 a = load(pa), b = load(pb);
    const f4 t1 = a * permute<3, 3, 3, 3>(b);
    const f4 t2 = negate_w(permute<3, 3, 3, 0>(a)) * permute<0, 1, 2, 0>(b);
    const f4 t3 = negate_w(permute<1, 2, 0, 1>(a)) * permute<2, 0, 1, 1>(b);
    const f4 t4 = permute<2, 0, 1, 2>(a) * permute<1, 2, 0, 2>(b);
    store(out, ((t1 + t2) + t3) - t4);
}

// A vec3<float> as (x, y, z, 0) (from its members: a 12-byte memcpy into a register went through
// the stack and stalled the store forwarding), and back.
template <class V3>
[[nodiscard]] ROTA_KERNEL f4 load3(const V3& v) noexcept {
    return f4{v.x, v.y, v.z, 0.0f};
}
ROTA_KERNEL void store3(void* p, f4 v) noexcept {
    __builtin_memcpy(p, &v, 12);
}

// a x b in lanes 0-2 (a.yzx b.zxy - a.zxy b.yzx, the scalar form's order); lane 3 is a.w b.w - a.w b.w.
[[nodiscard]] ROTA_KERNEL f4 cross(f4 a, f4 b) noexcept {
    return __builtin_shufflevector(a, a, 1, 2, 0, 3) * __builtin_shufflevector(b, b, 2, 0, 1, 3) -
           __builtin_shufflevector(a, a, 2, 0, 1, 3) * __builtin_shufflevector(b, b, 1, 2, 0, 3);
}

[[nodiscard]] ROTA_KERNEL f4 splat(float x) noexcept {
    return f4{x, x, x, x};
}

// A mat3<float> (9 floats, 36 bytes) as three column registers, lane 3 unused, read as the 16 bytes
// at 0 and 16 and the float at 32: the pattern store_mat3 writes (so a matrix just stored is
// forwarded to the loads), never past the matrix.
struct m3 {
    f4 c0, c1, c2;
};
[[nodiscard]] ROTA_KERNEL m3 load_mat3(const void* m) noexcept {
    const char* p = static_cast<const char*>(m);
    const f4 l0 = load(p), l1 = load(p + 16);
    float z;
    __builtin_memcpy(&z, p + 32, sizeof(z));
    const f4 l2 = f4{z, z, z, z};
    return {l0, __builtin_shufflevector(l0, l1, 3, 4, 5, 5), __builtin_shufflevector(l1, l2, 2, 3, 4, 4)};
}
ROTA_KERNEL void store_mat3(void* m, f4 c0, f4 c1, f4 c2) noexcept {
    char* p = static_cast<char*>(m);
    store(p, __builtin_shufflevector(c0, c1, 0, 1, 2, 4));
    store(p + 16, __builtin_shufflevector(c1, c2, 1, 2, 4, 5));
    const float last = c2[2];
    __builtin_memcpy(p + 32, &last, sizeof(float));
}
[[nodiscard]] ROTA_KERNEL f4 column_sum3(const m3& a, float x, float y, float z) noexcept {
    return (a.c0 * splat(x) + a.c1 * splat(y)) + a.c2 * splat(z);
}
// out = m v for a mat3<float> and v, out vec3<float>.
template <class V3>
ROTA_KERNEL void mat3_times(const void* m, const V3& v, void* out) noexcept {
    store3(out, column_sum3(load_mat3(m), v.x, v.y, v.z));
}
// out = a b for mat3<float> (out may alias neither).
template <class M3>
ROTA_KERNEL void mat3_product(const void* a, const M3& b, void* out) noexcept {
    const m3 c = load_mat3(a);
    store_mat3(out, column_sum3(c, b.col[0].x, b.col[0].y, b.col[0].z),
               column_sum3(c, b.col[1].x, b.col[1].y, b.col[1].z), column_sum3(c, b.col[2].x, b.col[2].y, b.col[2].z));
}
// out = ((c0 p.x + c1 p.y) + c2 p.z) + c3, the first three lanes (transform_point of a mat4<float>).
template <class V3>
ROTA_KERNEL void mat4_transform_point(const void* m, const V3& p, void* out) noexcept {
    const char* pm = static_cast<const char*>(m);
    store3(out, ((load(pm) * splat(p.x) + load(pm + 16) * splat(p.y)) + load(pm + 32) * splat(p.z)) + load(pm + 48));
}

// rotate(q, v) = v + w t + s x t with t = 2 (s x v) (core/quat.hpp's form and order).
template <class V3>
ROTA_KERNEL void quat_rotate(const void* q, const V3& v, void* out) noexcept {
    const f4 s = load(q), x = load3(v);
    const f4 t = 2.0f * cross(s, x);
    store3(out, (x + splat<3>(s) * t) + cross(s, t));
}

// The rotation matrix of a quaternion from its diagonal d = (d0, d1, d2, -) and off-diagonal sums
// plus = (xy + wz, xz + wy, yz + wx, -), minus = (xy - wz, xz - wy, yz - wx, -) (times the scale):
// the columns (d0, p0, m1), (m0, d1, p2), (p1, m2, d2). store_rotation_mat3 writes them as a mat3
// (store_mat3's pattern), rotation_columns returns them as registers with lane 3 = 0.
ROTA_KERNEL void store_rotation_mat3(void* out, f4 d, f4 plus, f4 minus) noexcept {
    const f4 d0p0 = __builtin_shufflevector(d, plus, 0, 4, 1, 6);  // d0, p0, d1, p2
    char* po = static_cast<char*>(out);
    store(po, __builtin_shufflevector(d0p0, minus, 0, 1, 5, 4));
    store(po + 16, __builtin_shufflevector(d0p0, __builtin_shufflevector(plus, minus, 1, 6, 1, 6), 2, 3, 4, 5));
    const float last = d[2];
    __builtin_memcpy(po + 32, &last, sizeof(float));
}
[[nodiscard]] ROTA_KERNEL m3 rotation_columns(f4 d, f4 plus, f4 minus) noexcept {
    const f4 m = __builtin_shufflevector(minus, f4{}, 0, 1, 2, 4);  // lane 3: 0, which every column's lane 3 takes
    return {__builtin_shufflevector(__builtin_shufflevector(d, plus, 0, 4, 0, 4), m, 0, 1, 5, 7),   // d0 p0 m1 0
            __builtin_shufflevector(__builtin_shufflevector(m, d, 0, 5, 3, 3), plus, 0, 1, 6, 2),   // m0 d1 p2 0
            __builtin_shufflevector(__builtin_shufflevector(plus, m, 1, 6, 7, 7), d, 0, 1, 6, 2)};  // p1 m2 d2 0
}

// The matrix of q with its factor 2 replaced by f (rotation/matrix.hpp's scaled_rotation_matrix,
// the same products and sums): out is a mat3<float>, stored as 4 + 4 + 1 floats.
ROTA_KERNEL void quat_to_mat3(const void* pq, float f, void* out) noexcept {
    const f4 q = load(pq);
    const f4 qs = q * splat(f);  // xs, ys, zs, ws
    const f4 a = q * qs;         // xx, yy, zz, -
    const f4 b = __builtin_shufflevector(q, q, 0, 0, 1, 3) * __builtin_shufflevector(qs, qs, 1, 2, 2, 3);  // xy, xz, yz
    const f4 c = splat<3>(q) * __builtin_shufflevector(qs, qs, 2, 1, 0, 3);                                // wz, wy, wx
    const f4 d = splat(1.0f) - (__builtin_shufflevector(a, a, 1, 0, 0, 3) + __builtin_shufflevector(a, a, 2, 2, 1, 3));
    store_rotation_mat3(out, d, b + c, b - c);  // xy + wz, xz + wy, yz + wx; xy - wz, xz - wy, yz - wx
}

// (a0 + a1) + (a2 + a3) in every lane, without leaving the register (the division that follows
// is on the critical path; the sum is the same in each lane: + commutes exactly).
[[nodiscard]] ROTA_KERNEL f4 pair_sum(f4 a) noexcept {
    const f4 p = a + __builtin_shufflevector(a, a, 1, 0, 3, 2);
    return p + __builtin_shufflevector(p, p, 2, 3, 0, 1);
}

// Whether n (lane 0, a sum of squares: +0, positive or NaN) is a normal number, min_normal <= n
// <= max_finite, in one unsigned comparison of its bits (NaN and +inf are above max_finite's bits).
[[nodiscard]] ROTA_KERNEL bool normal_square(f4 n) noexcept {
    std::uint32_t bits;
    const float n0 = n[0];
    __builtin_memcpy(&bits, &n0, sizeof(bits));
    return bits - 0x00800000u <= 0x7f7fffffu - 0x00800000u;
}

// A mat3<float> as the registers of its 16 + 16 + 4 bytes (store_mat3's pattern): lo = (m00, m10,
// m20, m01), hi = (m11, m21, m02, m12), last = m22.
struct m3_packed {
    f4 lo, hi;
    float last;
};
[[nodiscard]] ROTA_KERNEL m3_packed load_packed(const void* m) noexcept {
    const char* p = static_cast<const char*>(m);
    m3_packed r{load(p), load(p + 16), 0.0f};
    __builtin_memcpy(&r.last, p + 32, sizeof(float));
    return r;
}
ROTA_KERNEL void store_packed(void* m, const m3_packed& r) noexcept {
    char* p = static_cast<char*>(m);
    store(p, r.lo);
    store(p + 16, r.hi);
    __builtin_memcpy(p + 32, &r.last, sizeof(float));
}
// x with the sign bits of mask flipped (exact).
[[nodiscard]] ROTA_KERNEL f4 flip_signs(f4 x, i4 mask) noexcept {
    return (f4)((i4)x ^ mask);
}

// to_mat3(q) for any q whose |q|^2 is a normal number, in memory order (false otherwise): s =
// 2 / |q|^2 (|q|^2 summed as (x^2 + y^2) + (z^2 + w^2)) applied last, so that the division overlaps
// the products instead of heading the chain: 1 - s (yy + zz), s (xy + wz), ... Each register is
// built in the layout it is stored in, lo = (1, 0, 0, 0) + s (-yy - zz, xy + wz, xz - wy, xy - wz)
// and hi = (1, 0, 0, 0) + s (-xx - zz, yz + wx, xz + wy, yz - wx) as sums of two lane products
// (seven permutes of q, no shuffle of the results). Within to_mat3's bound (one rounding more than
// the factor-2 form at most per element: s is rounded once).
[[nodiscard]] ROTA_KERNEL bool quat_to_mat3_packed(const void* pq, m3_packed& r) noexcept {
    const f4 q = load(pq);
    const f4 a = q * q;  // xx, yy, zz, ww
    const f4 n2 = pair_sum(a);
    if (!normal_square(n2)) return false;
    const f4 s = f4{2.0f, 2.0f, 2.0f, 2.0f} / n2;
    const f4 zwww = permute<2, 3, 3, 3>(q), e0{1.0f, 0.0f, 0.0f, 0.0f};
    const i4 first{INT32_MIN, 0, 0, 0};
    const f4 lo = flip_signs(permute<1, 0, 0, 0>(q), first) * permute<1, 1, 2, 1>(q) +
                  flip_signs(zwww, i4{INT32_MIN, 0, INT32_MIN, INT32_MIN}) * permute<2, 2, 1, 2>(q);
    const f4 hi = flip_signs(permute<0, 1, 0, 1>(q), first) * permute<0, 2, 2, 2>(q) +
                  flip_signs(zwww, i4{INT32_MIN, 0, 0, INT32_MIN}) * permute<2, 0, 1, 0>(q);
    r.lo = s * lo + e0;
    r.hi = s * hi + e0;
    r.last = 1.0f - s[0] * (a[0] + a[1]);
    return true;
}

// Whether the compiler may contract a * b + c into a fused multiply-add here (the target has one,
// and g++ contracts by default in GNU mode). Where it may, to_mat3 and to_mat3_unit evaluate each
// element as the columns below do (which to_mat4 and trs use), so that they agree bit for bit under
// contraction too; where it may not, the packed forms above give the same bits in fewer shuffles.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
inline constexpr bool may_contract = true;
#else
inline constexpr bool may_contract = false;
#endif

// The matrix of q from the cross-product pattern of its products. With the splats X, Y, Z of a's
// components (broadcasts from memory where AVX has them: no shuffle) and v0 = (-z, w, x),
// v1 = (y, -x, w), v2 = (w, z, -y) of q, the columns of the rotation matrix are e_k + f d_k,
// d0 = Z v0 - Y v1 = (-yy - zz, xy + wz, xz - wy), d1 = X v1 - Z v2 = (xy - wz, -xx - zz, yz + wx),
// d2 = Y v2 - X v0 = (xz + wy, yz - wx, -xx - yy): a = q and f = 2 / |q|^2 for to_mat3, a = 2q and
// no f for the _unit forms (the scalar form's products x (2y), w (2z), ...; 2x y in place of
// x (2y) differs only where 2x overflows). Without contraction, the same bits as the scalar and
// the packed forms.
struct cross_terms {
    f4 d0, d1, d2;  // lane 3: finite where a and q are
};
[[nodiscard]] ROTA_KERNEL cross_terms cross_columns(f4 x, f4 y, f4 z, f4 q) noexcept {
    const f4 v0 = flip_signs(permute<2, 3, 0, 3>(q), i4{INT32_MIN, 0, 0, 0});  // -z, w, x, w
    const f4 v1 = flip_signs(permute<1, 0, 3, 3>(q), i4{0, INT32_MIN, 0, 0});  // y, -x, w, w
    const f4 v2 = flip_signs(permute<3, 2, 1, 3>(q), i4{0, 0, INT32_MIN, 0});  // w, z, -y, w
    return {z * v0 - y * v1, x * v1 - z * v2, y * v2 - x * v0};
}
// Lane K of v = the K-th float at p, in every lane: with AVX a broadcast from memory (a load, no
// shuffle), without it the permute of v (a broadcast is a load and a shuffle there).
template <int K>
[[nodiscard]] ROTA_KERNEL f4 broadcast(const void* p, f4 v) noexcept {
#if defined(__AVX__)
    (void)v;
    float k;
    __builtin_memcpy(&k, static_cast<const char*>(p) + 4 * K, sizeof(k));
    return splat(k);
#else
    (void)p;
    return permute<K, K, K, K>(v);
#endif
}
// The same d_k in mat3 memory order (eight permutes, no shuffle of the results; where
// may_contract, to_mat3 and to_mat3_unit: the columns' lanes, each the same two products of the
// same operands): lo = d0 of column 0 and column 1's d0, hi = d1 and d2 of column 1, d0 and d1 of
// column 2, last = d2 of column 2 (ya = a.y, yq = q.y in every lane).
[[nodiscard]] ROTA_KERNEL m3_packed cross_packed(f4 a, f4 ya, f4 yq, f4 q) noexcept {
    const f4 lo = permute<2, 2, 2, 0>(a) * flip_signs(permute<2, 3, 0, 1>(q), i4{INT32_MIN, 0, 0, 0}) -
                  permute<1, 1, 1, 2>(a) * flip_signs(permute<1, 0, 3, 3>(q), i4{0, INT32_MIN, 0, 0});
    const f4 hi = permute<0, 0, 1, 1>(a) * flip_signs(permute<0, 3, 3, 2>(q), i4{INT32_MIN, 0, 0, 0}) -
                  permute<2, 2, 0, 0>(a) * flip_signs(permute<2, 1, 2, 3>(q), i4{0, INT32_MIN, INT32_MIN, 0});
    const i4 sign{INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN};
    const f4 last = ya * flip_signs(yq, sign) - a * q;  // lane 0: y (-y) - x x
    return {lo, hi, last[0]};
}
// to_mat3(q) from cross_packed where may_contract (quat_to_mat3_packed's contract).
[[nodiscard]] ROTA_KERNEL bool quat_to_mat3_cross(const void* pq, m3_packed& r) noexcept {
    const f4 q = load(pq);
    const f4 n2 = pair_sum(q * q);
    if (!normal_square(n2)) return false;
    const f4 s = f4{2.0f, 2.0f, 2.0f, 2.0f} / n2, e0{1.0f, 0.0f, 0.0f, 0.0f};
    const f4 y = broadcast<1>(pq, q);
    const m3_packed d = cross_packed(q, y, y, q);
    r.lo = s * d.lo + e0;
    r.hi = s * d.hi + e0;
    r.last = s[0] * d.last + 1.0f;
    return true;
}
// to_mat3_unit's matrix from cross_packed where may_contract: 1 + d on the diagonal, -0 + d off it.
ROTA_KERNEL void quat_to_mat3_unit_cross(const void* pq, void* out) noexcept {
    const f4 q = load(pq), two{2.0f, 2.0f, 2.0f, 2.0f};
    const f4 y = broadcast<1>(pq, q);
    const m3_packed d = cross_packed(q * two, y * two, y, q);
    const f4 e{1.0f, -0.0f, -0.0f, -0.0f};
    store_packed(out, m3_packed{d.lo + e, d.hi + e, d.last + 1.0f});
}

// The columns of to_mat3(q) as 4-lane registers with lane 3 = +0 (to_mat4, trs), each built in its
// own layout (issue 19: three permutes and three splats, against the packed form's seven permutes
// and 5-7 shuffles of its registers into columns); false where |q|^2 is not a normal number. Lane 3
// of s is 0 / |q|^2 = +0 and lane 3 of d_k is finite, so each column's lane 3 is +0 with no mask.
[[nodiscard]] ROTA_KERNEL bool quat_to_columns(const void* pq, m3& col) noexcept {
    const f4 q = load(pq);
    const f4 n2 = pair_sum(q * q);
    if (!normal_square(n2)) return false;
    const f4 s = f4{2.0f, 2.0f, 2.0f, 0.0f} / n2;
    const cross_terms d = cross_columns(broadcast<0>(pq, q), broadcast<1>(pq, q), broadcast<2>(pq, q), q);
    col.c0 = s * d.d0 + f4{1.0f, 0.0f, 0.0f, 0.0f};
    col.c1 = s * d.d1 + f4{0.0f, 1.0f, 0.0f, 0.0f};
    col.c2 = s * d.d2 + f4{0.0f, 0.0f, 1.0f, 0.0f};
    return true;
}
// The rotation matrix of q with the factor 2 as it stands, as columns with lane 3 = 0
// (to_mat4_unit, trs_unit; to_mat3_unit where may_contract): 1 + d on the diagonal, -0 + d off
// it (a -0 stays -0, as in the scalar form), lane 3 cleared by a mask (there is no range test
// here, and lane 3 of d_k is not 0 for every input).
[[nodiscard]] ROTA_KERNEL m3 quat_to_columns_unit(const void* pq) noexcept {
    const f4 q = load(pq), two{2.0f, 2.0f, 2.0f, 2.0f};
#if defined(__AVX__)
    const cross_terms d =
        cross_columns(broadcast<0>(pq, q) * two, broadcast<1>(pq, q) * two, broadcast<2>(pq, q) * two, q);
#else
    const f4 qs = q * two;  // one product, then the permutes
    const cross_terms d = cross_columns(permute<0, 0, 0, 0>(qs), permute<1, 1, 1, 1>(qs), permute<2, 2, 2, 2>(qs), q);
#endif
    const i4 xyz{-1, -1, -1, 0};
    return {(f4)((i4)(d.d0 + f4{1.0f, -0.0f, -0.0f, -0.0f}) & xyz),
            (f4)((i4)(d.d1 + f4{-0.0f, 1.0f, -0.0f, -0.0f}) & xyz),
            (f4)((i4)(d.d2 + f4{-0.0f, -0.0f, 1.0f, -0.0f}) & xyz)};
}
// The columns of a mat3<float> in memory with lane 3 = 0.
[[nodiscard]] ROTA_KERNEL m3 load_mat3_columns(const void* m) noexcept {
    const m3 c = load_mat3(m);
    const f4 zero{};
    return {__builtin_shufflevector(c.c0, zero, 0, 1, 2, 4), __builtin_shufflevector(c.c1, zero, 0, 1, 2, 4),
            __builtin_shufflevector(c.c2, zero, 0, 1, 2, 4)};
}
// [R diag(s) t; 0 1] from the columns of R (lane 3 = 0): trs and to_mat4(q, t). Lane 3 of each
// scaled column is cleared by a mask, so that it stays 0 for any scale (one logic operation; the
// shuffle with a zero register it replaces was two shuffles with g++ at -O2).
template <class V3>
ROTA_KERNEL void store_affine(void* out, const m3& col, const V3& scale, const V3& t) noexcept {
    char* p = static_cast<char*>(out);
    const auto scaled = [](f4 c, float k) ROTA_KERNEL_LAMBDA { return (f4)((i4)(c * splat(k)) & i4{-1, -1, -1, 0}); };
    store(p, scaled(col.c0, scale.x));
    store(p + 16, scaled(col.c1, scale.y));
    store(p + 32, scaled(col.c2, scale.z));
    store(p + 48, f4{t.x, t.y, t.z, 1.0f});
}
template <class V3>
ROTA_KERNEL void store_rigid(void* out, const m3& col, const V3& t) noexcept {
    char* p = static_cast<char*>(out);
    store(p, col.c0);
    store(p + 16, col.c1);
    store(p + 32, col.c2);
    store(p + 48, f4{t.x, t.y, t.z, 1.0f});
}

// q^-1 = conj(q) / |q|^2 in r where |q|^2 is a normal number, else false. |q|^2 is summed as
// (x^2 + y^2) + (z^2 + w^2) (core/quat.hpp's scalar form, the same order) in every lane, without
// leaving the register: the dot order's three dependent lane sums cost 30-40 % of the call.
[[nodiscard]] ROTA_KERNEL bool quat_inverse(f4 q, f4& r) noexcept {
    const f4 n2 = pair_sum(q * q);
    if (!normal_square(n2)) return false;
    r = (f4)((i4)q ^ i4{INT32_MIN, INT32_MIN, INT32_MIN, 0}) / n2;
    return true;
}

// The inverse of the 3x3 matrix with rows r0, r1, r2 (lane 3 ignored) as columns: the adjugate's
// columns r1 x r2, r2 x r0, r0 x r1 (the same products as core/mat.hpp's rows c1 x c2, c2 x c0,
// c0 x c1 of the columns: the adjugate needs no transposition) times 1 / det, det =
// (r0.x a0.x + r1.x a1.x) + r2.x a2.x = c0 . (c1 x c2) in dot's order; lane 3 of the columns is 0
// or NaN. False where det is 0 or not finite.
[[nodiscard]] ROTA_KERNEL bool inverse3_rows(f4 r0, f4 r1, f4 r2, m3& col) noexcept {
    const f4 a0 = cross(r1, r2), a1 = cross(r2, r0), a2 = cross(r0, r1);
    const float det = (r0[0] * a0[0] + r1[0] * a1[0]) + r2[0] * a2[0];
    const bool ok = !(exactly_equal(det, 0.0f) || !is_finite(det));
    // The all-NaN result otherwise, selected after the products (not branched): under -ffast-math a
    // product with a NaN operand may be assumed away, a select of the NaN constant may not.
    const f4 inv = splat(1.0f / det), nan4 = splat(nan<float>);
    col.c0 = ok ? a0 * inv : nan4;
    col.c1 = ok ? a1 * inv : nan4;
    col.c2 = ok ? a2 * inv : nan4;
    return ok;
}
// inverse(mat3f): all-NaN where det is 0 or not finite. The rows read from the 16 + 16 + 4 bytes
// of load_mat3: (m0, m3, m6), (m1, m4, m7), (m2, m5, m8).
ROTA_KERNEL void mat3_inverse(const void* m, void* out) noexcept {
    const char* p = static_cast<const char*>(m);
    const f4 l0 = load(p), l1 = load(p + 16);
    float last;
    __builtin_memcpy(&last, p + 32, sizeof(last));
    const f4 r0 = __builtin_shufflevector(l0, l1, 0, 3, 6, 6), r1 = __builtin_shufflevector(l0, l1, 1, 4, 7, 7);
    const f4 r2 = __builtin_shufflevector(__builtin_shufflevector(l0, l1, 2, 5, 2, 5), splat(last), 0, 1, 4, 4);
    m3 col;
    (void)inverse3_rows(r0, r1, r2, col);
    store_mat3(out, col.c0, col.c1, col.c2);
}
// [L^-1, -(L^-1 t); 0 1] of a mat4<float> [L t; * *] (core/mat.hpp's affine_inverse, the same
// products: L^-1 t summed as ((c0 t.x + c1 t.y) + c2 t.z)); where det L is 0 or not finite, the
// all-NaN [L^-1, t'] with the last row (0, 0, 0, 1).
ROTA_KERNEL void affine_inverse(const void* m, void* out) noexcept {
    const char* pm = static_cast<const char*>(m);
    const f4 c0 = load(pm), c1 = load(pm + 16), c2 = load(pm + 32), t = load(pm + 48);
    const f4 lo = __builtin_shufflevector(c0, c1, 0, 4, 1, 5), hi = __builtin_shufflevector(c0, c1, 2, 6, 2, 6);
    m3 col;
    const bool ok =
        inverse3_rows(__builtin_shufflevector(lo, c2, 0, 1, 4, 4), __builtin_shufflevector(lo, c2, 2, 3, 5, 5),
                      __builtin_shufflevector(hi, c2, 0, 1, 6, 6), col);
    const f4 u = (col.c0 * splat<0>(t) + col.c1 * splat<1>(t)) + col.c2 * splat<2>(t);
    const f4 zero{};
    char* po = static_cast<char*>(out);
    // lane 3 of the columns (0 or NaN) set to 0; singular: col and u are all-NaN (selected)
    store(po, __builtin_shufflevector(col.c0, zero, 0, 1, 2, 4));
    store(po + 16, __builtin_shufflevector(col.c1, zero, 0, 1, 2, 4));
    store(po + 32, __builtin_shufflevector(col.c2, zero, 0, 1, 2, 4));
    store(po + 48, __builtin_shufflevector(ok ? -u : splat(nan<float>), splat(1.0f), 0, 1, 2, 4));
}

// The 2x2 minors of columns 1-3 that inverse4 needs, four per register (GLM's SSE inverse, its
// Fac0-Fac5): lanes (c2[I] c3[J] - c3[I] c2[J], the same, c1[I] c3[J] - c3[I] c1[J],
// c1[I] c2[J] - c2[I] c1[J]).
template <int I, int J>
[[nodiscard]] ROTA_KERNEL f4 minors4(f4 c1, f4 c2, f4 c3) noexcept {
    return __builtin_shufflevector(c2, c1, I, I, 4 + I, 4 + I) * __builtin_shufflevector(c3, c2, J, J, J, 4 + J) -
           __builtin_shufflevector(c3, c2, I, I, I, 4 + I) * __builtin_shufflevector(c2, c1, J, J, 4 + J, 4 + J);
}
// inverse(mat4f) by cofactors in registers (the cofactor form of GLM's SSE path and DirectXMath):
// six registers of 2x2 minors, the adjugate's columns from them, det = column 0 . row 0 of the
// adjugate, one division 1 / det and sixteen products. Where det is 0 or not finite, all-NaN
// (selected after the products, as inverse3).
ROTA_KERNEL void mat4_inverse(const void* m, void* out) noexcept {
    const char* pm = static_cast<const char*>(m);
    const f4 c0 = load(pm), c1 = load(pm + 16), c2 = load(pm + 32), c3 = load(pm + 48);
    const f4 f0 = minors4<2, 3>(c1, c2, c3), f1 = minors4<1, 3>(c1, c2, c3), f2 = minors4<1, 2>(c1, c2, c3);
    const f4 f3 = minors4<0, 3>(c1, c2, c3), f4_ = minors4<0, 2>(c1, c2, c3), f5 = minors4<0, 1>(c1, c2, c3);
    // (c1[k], c0[k], c0[k], c0[k])
    const f4 v0 = __builtin_shufflevector(c1, c0, 0, 4, 4, 4), v1 = __builtin_shufflevector(c1, c0, 1, 5, 5, 5);
    const f4 v2 = __builtin_shufflevector(c1, c0, 2, 6, 6, 6), v3 = __builtin_shufflevector(c1, c0, 3, 7, 7, 7);
    const i4 sign_b{0, INT32_MIN, 0, INT32_MIN}, sign_a{INT32_MIN, 0, INT32_MIN, 0};  // * (+-1): exact
    const f4 a0 = (f4)((i4)((v1 * f0 - v2 * f1) + v3 * f2) ^ sign_b);
    const f4 a1 = (f4)((i4)((v0 * f0 - v2 * f3) + v3 * f4_) ^ sign_a);
    const f4 a2 = (f4)((i4)((v0 * f1 - v1 * f3) + v3 * f5) ^ sign_b);
    const f4 a3 = (f4)((i4)((v0 * f2 - v1 * f4_) + v2 * f5) ^ sign_a);
    const f4 row0 = __builtin_shufflevector(__builtin_shufflevector(a0, a1, 0, 4, 0, 4),
                                            __builtin_shufflevector(a2, a3, 0, 4, 0, 4), 0, 1, 4, 5);
    const f4 det = pair_sum(c0 * row0);
    const bool ok = !(exactly_equal(float(det[0]), 0.0f) || !is_finite(det[0]));
    const f4 r = splat(1.0f) / det, nan4 = splat(nan<float>);
    char* po = static_cast<char*>(out);
    store(po, ok ? a0 * r : nan4);
    store(po + 16, ok ? a1 * r : nan4);
    store(po + 32, ok ? a2 * r : nan4);
    store(po + 48, ok ? a3 * r : nan4);
}

// nlerp's combination (1 - t) a + (+-t) b, the sign that of a . b summed as pair_sum's
// (a.x b.x + a.y b.y) + (a.z b.z + a.w b.w) (core/quat.hpp's scalar form, the same order): (-t) b
// as the sign-flipped t b (exact), so the products do not wait for the dot product.
[[nodiscard]] ROTA_KERNEL f4 nlerp_combination(const void* pa, const void* pb, float t) noexcept {
    const f4 a = load(pa), b = load(pb);
    const i4 flip = (pair_sum(a * b) < splat(0.0f)) & INT32_MIN;  // NaN: no flip, as the scalar form
    return splat(1.0f - t) * a + (f4)((i4)(splat(t) * b) ^ flip);
}

// sqrt(n) in every lane of n = (n, n, n, n), correctly rounded (std::sqrt's bits): the square
// root of lane 0 and a splat, or with Wide (x86) the four lanes' roots, one instruction less on the
// dependency chain but four roots of divider time: nlerp's choice (a longer chain), not
// normalize's (the divider's throughput is its bound; both measured, issue 19).
template <bool Wide>
[[nodiscard]] ROTA_KERNEL f4 sqrt_splat(f4 n) noexcept {
#if defined(__SSE__)
    if (Wide) return __builtin_ia32_sqrtps(n);
#endif
#if defined(__SSE__)
    return splat<0>(__builtin_ia32_sqrtss(n));  // no errno test: n is a normal number here
#else
    return splat(__builtin_sqrtf(n[0]));
#endif
}

// normalize(q) in r for a quaternion q whose |q|^2 is a normal number (false otherwise): q /
// sqrt(|q|^2) with |q|^2 = (x^2 + y^2) + (z^2 + w^2) in every lane (core/vec.hpp's scalar form for
// quaternions, the same order), the square root and the division without leaving the register.
template <bool Wide = false>
[[nodiscard]] ROTA_KERNEL bool normalize_quat(f4 q, f4& r) noexcept {
    const f4 n2 = pair_sum(q * q);
    if (!normal_square(n2)) return false;
    r = q / sqrt_splat<Wide>(n2);
    return true;
}

// q * s for each lane (nlerp's and normalize's final scaling), q / s when Divide.
template <bool Divide>
ROTA_KERNEL void scale(const void* q, float s, void* out) noexcept {
    const f4 v = load(q);
    store(out, Divide ? v / splat(s) : v * splat(s));
}

}  // namespace rota::detail::simd4

#endif  // ROTA_SIMD_PACKED4_FLOAT
