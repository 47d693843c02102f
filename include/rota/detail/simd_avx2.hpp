// SPDX-License-Identifier: MIT
// rota/detail/simd_avx2.hpp: the explicit SIMD types behind batch.hpp's x86-64-v3 path, included
// only through simd.hpp when config.hpp's ROTA_SIMD_AVX2 is 1 (g++ or clang++ targeting AVX2 and
// FMA: -march=x86-64-v3, haswell, znver1 or later, or -mavx2 -mfma; ROTA_NO_SIMD not defined);
// otherwise batch.hpp uses its portable loops alone.
//
//   f32x8, f64x4    8 floats / 4 doubles in one AVX register, with + - * / and the lane helpers
//                   of lanes.hpp (min_of, mul_add, snap_where, opaque_constant,
//                   flip_sign_where_negative), so that the very kernels written for scalars run on
//                   them; lanes4<f32x8> is a quaternion per lane.
//   load_quats / store_quats   8 float (4 double) quaternions, x y z w each, to and from one
//                   register per component (a 4 x 4 transpose in registers; float lanes come out
//                   in the order 0 2 4 6 1 3 5 7, and load_lanes puts t in the same order).
//   flip_sign_where_negative(x, d)   x with its sign flipped in the lanes where d < 0.
//   load_records / store_records     8 records of n floats (a mat3, a polar_result) to and from one
//                   8-lane row per field, by 8 x 8 transposes.
//
// Not public API: the types carry no guarantees beyond what batch.hpp needs.
#pragma once

#include "simd.hpp"  // declares what this header specialises; includes it only where it applies

#if ROTA_SIMD_AVX2
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "../config.hpp"
#include "../core/quat.hpp"
#include "lanes.hpp"

namespace rota::detail {

// The AVX register of T, and a broadcast into it.
template <class T>
struct avx_register;
template <>
struct avx_register<float> {
    using type = __m256;
    [[nodiscard]] static ROTA_KERNEL type broadcast(float s) noexcept { return _mm256_set1_ps(s); }
};
template <>
struct avx_register<double> {
    using type = __m256d;
    [[nodiscard]] static ROTA_KERNEL type broadcast(double s) noexcept { return _mm256_set1_pd(s); }
};

// T's lanes in one AVX register (8 floats, 4 doubles), with + - * / through the compilers' vector
// extensions (the __m256 types are GCC/clang vectors).
template <class T>
struct avx_lanes {
    using register_type = typename avx_register<T>::type;
    static constexpr std::size_t count = 32 / sizeof(T);
    register_type v;
    avx_lanes() = default;
    ROTA_KERNEL avx_lanes(T s) noexcept : v(avx_register<T>::broadcast(s)) {}  // NOLINT: scalars broadcast
    ROTA_KERNEL explicit avx_lanes(register_type x) noexcept : v(x) {}
};
// A lane mask (all ones or all zeros per lane), the result of a comparison.
template <class T>
struct avx_mask {
    typename avx_register<T>::type v;
};
using f32x8 = avx_lanes<float>;
using f64x4 = avx_lanes<double>;
using f32x8_mask = avx_mask<float>;
using f64x4_mask = avx_mask<double>;

template <class T>
struct lane_scalar<avx_lanes<T>> {
    using type = T;
};

template <class T>
ROTA_KERNEL avx_lanes<T> operator+(avx_lanes<T> a, avx_lanes<T> b) noexcept {
    return avx_lanes<T>(a.v + b.v);
}
template <class T>
ROTA_KERNEL avx_lanes<T> operator-(avx_lanes<T> a, avx_lanes<T> b) noexcept {
    return avx_lanes<T>(a.v - b.v);
}
template <class T>
ROTA_KERNEL avx_lanes<T> operator*(avx_lanes<T> a, avx_lanes<T> b) noexcept {
    return avx_lanes<T>(a.v * b.v);
}
template <class T>
ROTA_KERNEL avx_lanes<T> operator/(avx_lanes<T> a, avx_lanes<T> b) noexcept {
    return avx_lanes<T>(a.v / b.v);
}
// No folding to guard against in explicit SIMD code (lanes.hpp: opaque_constant).
template <class T>
ROTA_KERNEL avx_lanes<T> opaque_constant(avx_lanes<T> c, avx_lanes<T>) noexcept {
    return c;
}
// value where the mask is set, x elsewhere (lanes.hpp: snap_where).
ROTA_KERNEL f32x8 snap_where(f32x8_mask m, f32x8 value, f32x8 x) noexcept {
    return f32x8(_mm256_blendv_ps(x.v, value.v, m.v));
}
ROTA_KERNEL f64x4 snap_where(f64x4_mask m, f64x4 value, f64x4 x) noexcept {
    return f64x4(_mm256_blendv_pd(x.v, value.v, m.v));
}

ROTA_KERNEL f32x8_mask operator==(f32x8 a, f32x8 b) noexcept {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)};
}
ROTA_KERNEL f64x4_mask operator==(f64x4 a, f64x4 b) noexcept {
    return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)};
}
// a < b ? a : b per lane (vminps returns its second operand when either is NaN, as the scalar form).
ROTA_KERNEL f32x8 min_of(f32x8 a, f32x8 b) noexcept {
    return f32x8(_mm256_min_ps(a.v, b.v));
}
ROTA_KERNEL f64x4 min_of(f64x4 a, f64x4 b) noexcept {
    return f64x4(_mm256_min_pd(a.v, b.v));
}
ROTA_KERNEL f32x8 mul_add(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return f32x8(_mm256_fmadd_ps(a.v, b.v, c.v));
}
ROTA_KERNEL f64x4 mul_add(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return f64x4(_mm256_fmadd_pd(a.v, b.v, c.v));
}
// -x where d < 0, x elsewhere (lanes.hpp: flip_sign_where_negative; -0 and NaN do not flip).
ROTA_KERNEL f32x8 flip_sign_where_negative(f32x8 x, f32x8 d) noexcept {
    const __m256 negative = _mm256_cmp_ps(d.v, _mm256_setzero_ps(), _CMP_LT_OQ);
    return f32x8(_mm256_xor_ps(x.v, _mm256_and_ps(negative, _mm256_set1_ps(-0.0f))));
}
ROTA_KERNEL f64x4 flip_sign_where_negative(f64x4 x, f64x4 d) noexcept {
    const __m256d negative = _mm256_cmp_pd(d.v, _mm256_setzero_pd(), _CMP_LT_OQ);
    return f64x4(_mm256_xor_pd(x.v, _mm256_and_pd(negative, _mm256_set1_pd(-0.0))));
}
// Lanes where !(0 <= t <= 1) (t outside [0, 1] or NaN), as a bit per lane.
ROTA_KERNEL int lanes_outside_unit_interval(f32x8 t) noexcept {
    const __m256 inside = _mm256_and_ps(_mm256_cmp_ps(t.v, _mm256_setzero_ps(), _CMP_GE_OQ),
                                        _mm256_cmp_ps(t.v, _mm256_set1_ps(1.0f), _CMP_LE_OQ));
    return _mm256_movemask_ps(inside) ^ 0xff;
}
ROTA_KERNEL int lanes_outside_unit_interval(f64x4 t) noexcept {
    const __m256d inside = _mm256_and_pd(_mm256_cmp_pd(t.v, _mm256_setzero_pd(), _CMP_GE_OQ),
                                         _mm256_cmp_pd(t.v, _mm256_set1_pd(1.0), _CMP_LE_OQ));
    return _mm256_movemask_pd(inside) ^ 0xf;
}

// 8 float quaternions q[0..8) -> one register per component, lanes in the order 0 2 4 6 1 3 5 7
// (two unpack stages, no cross-lane shuffle; store_quats undoes it).
ROTA_KERNEL void load_quats(const quat<float>* q, f32x8& x, f32x8& y, f32x8& z, f32x8& w) noexcept {
    const float* p = &q->x;
    const __m256 r0 = _mm256_loadu_ps(p), r1 = _mm256_loadu_ps(p + 8);
    const __m256 r2 = _mm256_loadu_ps(p + 16), r3 = _mm256_loadu_ps(p + 24);
    const __m256d xy02 = _mm256_castps_pd(_mm256_unpacklo_ps(r0, r1)),
                  zw02 = _mm256_castps_pd(_mm256_unpackhi_ps(r0, r1));
    const __m256d xy46 = _mm256_castps_pd(_mm256_unpacklo_ps(r2, r3)),
                  zw46 = _mm256_castps_pd(_mm256_unpackhi_ps(r2, r3));
    x.v = _mm256_castpd_ps(_mm256_unpacklo_pd(xy02, xy46));
    y.v = _mm256_castpd_ps(_mm256_unpackhi_pd(xy02, xy46));
    z.v = _mm256_castpd_ps(_mm256_unpacklo_pd(zw02, zw46));
    w.v = _mm256_castpd_ps(_mm256_unpackhi_pd(zw02, zw46));
}
ROTA_KERNEL void store_quats(quat<float>* q, f32x8 x, f32x8 y, f32x8 z, f32x8 w) noexcept {
    float* p = &q->x;
    const __m256d xy0 = _mm256_castps_pd(_mm256_unpacklo_ps(x.v, y.v)),
                  xy1 = _mm256_castps_pd(_mm256_unpackhi_ps(x.v, y.v));
    const __m256d zw0 = _mm256_castps_pd(_mm256_unpacklo_ps(z.v, w.v)),
                  zw1 = _mm256_castps_pd(_mm256_unpackhi_ps(z.v, w.v));
    _mm256_storeu_ps(p, _mm256_castpd_ps(_mm256_unpacklo_pd(xy0, zw0)));
    _mm256_storeu_ps(p + 8, _mm256_castpd_ps(_mm256_unpackhi_pd(xy0, zw0)));
    _mm256_storeu_ps(p + 16, _mm256_castpd_ps(_mm256_unpacklo_pd(xy1, zw1)));
    _mm256_storeu_ps(p + 24, _mm256_castpd_ps(_mm256_unpackhi_pd(xy1, zw1)));
}
// 8 consecutive floats in load_quats' lane order.
ROTA_KERNEL f32x8 load_lanes(const float* t) noexcept {
    return f32x8(_mm256_permutevar8x32_ps(_mm256_loadu_ps(t), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

// 4 double quaternions -> one register per component, lanes in order.
ROTA_KERNEL void load_quats(const quat<double>* q, f64x4& x, f64x4& y, f64x4& z, f64x4& w) noexcept {
    const double* p = &q->x;
    const __m256d r0 = _mm256_loadu_pd(p), r1 = _mm256_loadu_pd(p + 4);
    const __m256d r2 = _mm256_loadu_pd(p + 8), r3 = _mm256_loadu_pd(p + 12);
    const __m256d xz01 = _mm256_unpacklo_pd(r0, r1), yw01 = _mm256_unpackhi_pd(r0, r1);
    const __m256d xz23 = _mm256_unpacklo_pd(r2, r3), yw23 = _mm256_unpackhi_pd(r2, r3);
    x.v = _mm256_permute2f128_pd(xz01, xz23, 0x20);
    z.v = _mm256_permute2f128_pd(xz01, xz23, 0x31);
    y.v = _mm256_permute2f128_pd(yw01, yw23, 0x20);
    w.v = _mm256_permute2f128_pd(yw01, yw23, 0x31);
}
ROTA_KERNEL void store_quats(quat<double>* q, f64x4 x, f64x4 y, f64x4 z, f64x4 w) noexcept {
    double* p = &q->x;
    const __m256d xz01 = _mm256_permute2f128_pd(x.v, z.v, 0x20), xz23 = _mm256_permute2f128_pd(x.v, z.v, 0x31);
    const __m256d yw01 = _mm256_permute2f128_pd(y.v, w.v, 0x20), yw23 = _mm256_permute2f128_pd(y.v, w.v, 0x31);
    _mm256_storeu_pd(p, _mm256_unpacklo_pd(xz01, yw01));
    _mm256_storeu_pd(p + 4, _mm256_unpackhi_pd(xz01, yw01));
    _mm256_storeu_pd(p + 8, _mm256_unpacklo_pd(xz23, yw23));
    _mm256_storeu_pd(p + 12, _mm256_unpackhi_pd(xz23, yw23));
}
ROTA_KERNEL f64x4 load_lanes(const double* t) noexcept {
    return f64x4(_mm256_loadu_pd(t));
}

// The 8 x 8 transpose of r[0..8) in place (r[i] lane j <-> r[j] lane i).
ROTA_KERNEL void transpose8(__m256 (&r)[8]) noexcept {
    __m256 t[8], u[8];
    ROTA_UNROLL for (int i = 0; i < 8; i += 2) {
        t[i] = _mm256_unpacklo_ps(r[i], r[i + 1]);
        t[i + 1] = _mm256_unpackhi_ps(r[i], r[i + 1]);
    }
    ROTA_UNROLL for (int i = 0; i < 8; i += 4) {
        u[i] = _mm256_shuffle_ps(t[i], t[i + 2], 0x44);
        u[i + 1] = _mm256_shuffle_ps(t[i], t[i + 2], 0xee);
        u[i + 2] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0x44);
        u[i + 3] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0xee);
    }
    ROTA_UNROLL for (int i = 0; i < 4; ++i) {
        r[i] = _mm256_permute2f128_ps(u[i], u[i + 4], 0x20);
        r[i + 4] = _mm256_permute2f128_ps(u[i], u[i + 4], 0x31);
    }
}

// Records of `Fields` floats (9 for a mat3, 19 for a polar_result), 8 of them from `records`, to
// one 8-lane row per field (rows[k][j] = field k of record j), and back. The loads and stores are
// 32 bytes wide, 8 fields at a time (masked for the last fields), and never touch memory outside
// the 8 records.
template <std::size_t Fields>
ROTA_KERNEL __m256i first_lanes_mask(std::size_t k0) noexcept {
    alignas(32) std::int32_t mask[8];
    ROTA_UNROLL for (std::size_t k = 0; k < 8; ++k) mask[k] = k0 + k < Fields ? -1 : 0;
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(mask));
}
template <std::size_t Fields>
ROTA_KERNEL void load_records(const float* records, float* const (&rows)[Fields]) noexcept {
    ROTA_UNROLL for (std::size_t k0 = 0; k0 < Fields; k0 += 8) {
        __m256 r[8];
        if (k0 + 8 <= Fields) {
            ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) r[j] = _mm256_loadu_ps(records + j * Fields + k0);
        } else {
            const __m256i m = first_lanes_mask<Fields>(k0);
            ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) r[j] = _mm256_maskload_ps(records + j * Fields + k0, m);
        }
        transpose8(r);
        ROTA_UNROLL for (std::size_t k = 0; k < 8; ++k) {
            if (k0 + k < Fields) _mm256_storeu_ps(rows[k0 + k], r[k]);
        }
    }
}
template <std::size_t Fields>
ROTA_KERNEL void store_records(const float* const (&rows)[Fields], float* records) noexcept {
    ROTA_UNROLL for (std::size_t k0 = 0; k0 < Fields; k0 += 8) {
        __m256 r[8];
        ROTA_UNROLL for (std::size_t k = 0; k < 8; ++k) r[k] =
            k0 + k < Fields ? _mm256_loadu_ps(rows[k0 + k]) : _mm256_setzero_ps();
        transpose8(r);
        if (k0 + 8 <= Fields) {
            ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) _mm256_storeu_ps(records + j * Fields + k0, r[j]);
        } else {
            const __m256i m = first_lanes_mask<Fields>(k0);
            ROTA_UNROLL for (std::size_t j = 0; j < 8; ++j) _mm256_maskstore_ps(records + j * Fields + k0, m, r[j]);
        }
    }
}

// Aligned spill slots for the batch passes.
ROTA_KERNEL void store_lanes(float* p, f32x8 x) noexcept {
    _mm256_store_ps(p, x.v);
}
ROTA_KERNEL void store_lanes(double* p, f64x4 x) noexcept {
    _mm256_store_pd(p, x.v);
}
ROTA_KERNEL f32x8 load_aligned(const float* p) noexcept {
    return f32x8(_mm256_load_ps(p));
}
ROTA_KERNEL f64x4 load_aligned(const double* p) noexcept {
    return f64x4(_mm256_load_pd(p));
}

// The interface batch.hpp's register-level drivers use (detail/batch_slerp.hpp): the register
// type, its lane count, and the loads and stores, for T = float or double.
template <class T>
struct simd_of {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>, "rota::detail::simd_of: float or double");
    using type = avx_lanes<T>;
    static constexpr std::size_t lanes = avx_lanes<T>::count;
    // `lanes` quaternions from q to one register per component, and back (lanes in the order
    // load_lanes gives t).
    static ROTA_KERNEL lanes4<type> load_quats(const quat<T>* q) noexcept {
        lanes4<type> r;
        detail::load_quats(q, r.x, r.y, r.z, r.w);
        return r;
    }
    static ROTA_KERNEL void store_quats(quat<T>* q, const lanes4<type>& r) noexcept {
        detail::store_quats(q, r.x, r.y, r.z, r.w);
    }
    // `lanes` consecutive values in load_quats' lane order.
    static ROTA_KERNEL type load_lanes(const T* p) noexcept { return detail::load_lanes(p); }
    // Aligned spill slots.
    static ROTA_KERNEL void store_aligned(T* p, type x) noexcept { detail::store_lanes(p, x); }
    static ROTA_KERNEL type load_aligned(const T* p) noexcept { return detail::load_aligned(p); }
    // A bit per lane where !(0 <= t <= 1).
    static ROTA_KERNEL int outside_unit_interval(type t) noexcept { return lanes_outside_unit_interval(t); }
    // float only: 8 records of Fields floats to one 8-lane row per field and back (8 x 8 transposes).
    static constexpr bool has_record_transposes = std::is_same_v<T, float>;
    template <std::size_t Fields>
    static ROTA_KERNEL void load_records(const float* records, float* const (&rows)[Fields]) noexcept {
        detail::load_records<Fields>(records, rows);
    }
    template <std::size_t Fields>
    static ROTA_KERNEL void store_records(const float* const (&rows)[Fields], float* records) noexcept {
        detail::store_records<Fields>(rows, records);
    }
};

}  // namespace rota::detail

#endif  // ROTA_SIMD_AVX2
