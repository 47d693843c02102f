// SPDX-License-Identifier: MIT
// rota/detail/batch_ops.hpp: the machinery behind batch.hpp's element-wise operations (rotate,
// transform_points, transform_normals, to_mat3, to_quat of Euler angles). One runner for all:
//   - an operation reads up to two arrays of records (quaternions, vectors: A and B values per
//     element) and writes up to two (X and Y values); `lanes` computes a register's worth of
//     elements from one register per field (on `prepare<V>()`'s copy of the operation, its
//     constants broadcast into registers once per call, where it has a prepare), `scalar` one
//     element with the scalar function;
//   - at a level with registers for T (simd.hpp), N records per register are transposed into
//     fields (simd_lanes.hpp's load_fields), computed, and transposed back; a partial last block
//     goes through padded copies, so every element is computed by the same code wherever it sits;
//     `lanes` returns false for a block it cannot do to the scalar function's bound (an angle
//     beyond the sine's reduction range, a quaternion whose |q|^2 over- or underflows, NaN where
//     the scalar function has a rule for it), and the block is redone element by element with
//     `scalar`, out of line (ROTA_NOINLINE: the scalar function's own bits);
//   - at the portable level, `scalar` for every element.
// Not public API.
#pragma once

#include <cstddef>
#include <cstring>
#include <limits>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../rotation/euler.hpp"
#include "../rotation/matrix.hpp"
#include "lane_math.hpp"
#include "simd.hpp"

namespace rota::detail {

// The values per element of a record type: vec3 3, quat 4, mat3 9 (column-major: element (r, c) is
// value 3 c + r), all without padding.
template <class R, class T>
inline constexpr std::size_t values_of = sizeof(R) / sizeof(T);

// ---- the runner ----------------------------------------------------------------------------------

// N elements starting at element `base` of each stream (a, b read; x, y written; null streams have
// 0 values per element), through one register per field.
template <class Op, class V, class P, class T>
ROTA_KERNEL void batch_ops_block(const Op& op, const P& prepared, const T* a, const T* b, T* x, T* y) noexcept {
    constexpr std::size_t A = Op::a_values, B = Op::b_values, X = Op::x_values, Y = Op::y_values, N = V::count;
    V fa[A > 0 ? A : 1], fb[B > 0 ? B : 1], fx[X > 0 ? X : 1], fy[Y > 0 ? Y : 1];
    if constexpr (A > 0) load_fields<A>(a, fa);
    if constexpr (B > 0) load_fields<B>(b, fb);
    if (prepared.lanes(fa, fb, fx, fy)) {
        if constexpr (X > 0) store_fields<X>(fx, x);
        if constexpr (Y > 0) store_fields<Y>(fy, y);
    } else {
        for (std::size_t i = 0; i < N; ++i) op.scalar(a + i * A, b + i * B, x + i * X, y + i * Y);
    }
}

// op.prepare<V>() where the operation has constants to broadcast, else the operation itself.
template <class V, class Op>
ROTA_KERNEL auto prepared_for(const Op& op, int) noexcept -> decltype(op.template prepare<V>()) {
    return op.template prepare<V>();
}
template <class V, class Op>
ROTA_KERNEL const Op& prepared_for(const Op& op, long) noexcept {
    return op;
}

template <batch_level L, class Op, class T>
ROTA_KERNEL void batch_ops_at(const Op& op, const T* a, const T* b, T* x, T* y, std::size_t n) noexcept {
    constexpr std::size_t A = Op::a_values, B = Op::b_values, X = Op::x_values, Y = Op::y_values;
    constexpr std::size_t N = register_width<L, T>;
    std::size_t i = 0;
    if constexpr (N >= 2 && ROTA_SIMD_VECTORS) {
        using V = vlanes<T, N>;
        // The operation's constants broadcast into registers once, in a local (out cannot alias it).
        const auto prepared = prepared_for<V>(op, 0);
        for (; i + N <= n; i += N) batch_ops_block<Op, V>(op, prepared, a + i * A, b + i * B, x + i * X, y + i * Y);
        if (i < n) {  // the last elements through padded copies (the missing ones repeat element i)
            const std::size_t count = n - i;
            T pa[A * N + 1] = {}, pb[B * N + 1] = {}, px[X * N + 1] = {}, py[Y * N + 1] = {};
            for (std::size_t k = 0; k < N; ++k) {
                const std::size_t from = i + (k < count ? k : 0);
                if constexpr (A > 0) std::memcpy(pa + k * A, a + from * A, A * sizeof(T));
                if constexpr (B > 0) std::memcpy(pb + k * B, b + from * B, B * sizeof(T));
            }
            batch_ops_block<Op, V>(op, prepared, pa, pb, px, py);
            if constexpr (X > 0) std::memcpy(x + i * X, px, count * X * sizeof(T));
            if constexpr (Y > 0) std::memcpy(y + i * Y, py, count * Y * sizeof(T));
        }
    } else {
        for (; i < n; ++i) op.scalar(a + i * A, b + i * B, x + i * X, y + i * Y);
    }
}

// op over n elements at the active level. Null streams (0 values per element) may be null pointers.
template <class Op, class T>
inline void batch_ops_run(const Op& op, const T* a, const T* b, T* x, T* y, std::size_t n) noexcept {
    run_at_level([&](auto level) ROTA_KERNEL_LAMBDA { batch_ops_at<decltype(level)::value>(op, a, b, x, y, n); });
}

// Record pointers as arrays of their values.
template <class T, class R>
ROTA_FUNC const T* values(const R* r) noexcept {
    return r == nullptr ? nullptr : &r->x;
}
template <class T, class R>
ROTA_FUNC T* values(R* r) noexcept {
    return r == nullptr ? nullptr : &r->x;
}
template <class T>
ROTA_FUNC const T* values(const mat3<T>* m) noexcept {
    return m == nullptr ? nullptr : &m->col[0].x;
}
template <class T>
ROTA_FUNC T* values(mat3<T>* m) noexcept {
    return m == nullptr ? nullptr : &m->col[0].x;
}

// ---- the operations -------------------------------------------------------------------------------

// v rotated by q, per element: rotate()'s fast form v + w t + s x t, t = 2 s x v, unchecked.
template <class T>
struct batch_rotate_each {
    static constexpr std::size_t a_values = 4, b_values = 3, x_values = 3, y_values = 0;
    template <class V>
    ROTA_KERNEL bool lanes(const V* q, const V* v, V* r, V*) const noexcept {
        const V tx = V(T(2)) * (q[1] * v[2] - q[2] * v[1]);
        const V ty = V(T(2)) * (q[2] * v[0] - q[0] * v[2]);
        const V tz = V(T(2)) * (q[0] * v[1] - q[1] * v[0]);
        r[0] = v[0] + q[3] * tx + (q[1] * tz - q[2] * ty);
        r[1] = v[1] + q[3] * ty + (q[2] * tx - q[0] * tz);
        r[2] = v[2] + q[3] * tz + (q[0] * ty - q[1] * tx);
        return true;
    }
    ROTA_FUNC void scalar(const T* q, const T* v, T* r, T*) const noexcept {
        const T in[3] = {v[0], v[1], v[2]};  // r may be v
        lanes(q, in, r, static_cast<T*>(nullptr));
    }
};

// M v (rotate by one quaternion through its matrix, transform_points, transform_normals' first
// step): three fields in, three out; with Translate, plus the fourth column.
template <class V, bool Translate>
struct batch_matrix_lanes {
    V m[12];
    ROTA_KERNEL bool lanes(const V* v, const V*, V* r, V*) const noexcept {
        ROTA_UNROLL for (std::size_t row = 0; row < 3; ++row) {
            V s = m[row] * v[0] + m[3 + row] * v[1] + m[6 + row] * v[2];
            if constexpr (Translate) s = s + m[9 + row];
            r[row] = s;
        }
        return true;
    }
};
template <class T, bool Translate>
struct batch_matrix_times {
    static constexpr std::size_t a_values = 3, b_values = 0, x_values = 3, y_values = 0;
    T m[12];  // column-major 3 x 4
    template <class V>
    ROTA_FUNC batch_matrix_lanes<V, Translate> prepare() const noexcept {
        batch_matrix_lanes<V, Translate> p;
        for (std::size_t k = 0; k < 12; ++k) p.m[k] = V(m[k]);
        return p;
    }
    ROTA_FUNC void scalar(const T* v, const T*, T* r, T*) const noexcept {
        const T in[3] = {v[0], v[1], v[2]};  // r may be v
        prepare<T>().lanes(in, static_cast<const T*>(nullptr), r, static_cast<T*>(nullptr));
    }
};
template <class T, bool Translate>
ROTA_FUNC batch_matrix_times<T, Translate> make_batch_matrix_times(const mat3<T>& m, const vec3<T>& t) noexcept {
    return {{m.col[0].x, m.col[0].y, m.col[0].z, m.col[1].x, m.col[1].y, m.col[1].z, m.col[2].x, m.col[2].y, m.col[2].z,
             t.x, t.y, t.z}};
}

// normalize(C n) for one matrix C (the cofactor of transform_normals' linear part).
// r = m / |m| where every lane's |m|^2 is normal and finite; false otherwise (zero, which
// normalize maps to zero, NaN, overflow, underflow: normalize's rescaling, by the scalar path).
template <class V>
ROTA_KERNEL bool normalize_lanes(const V* m, V* r) noexcept {
    using T = typename lane_scalar<V>::type;
    const V n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
    if (lanes_outside(n2, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()) != 0) return false;
    const V inv = reciprocal_sqrt(n2);
    ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) r[k] = m[k] * inv;
    return true;
}

template <class V>
struct batch_normal_lanes {
    batch_matrix_lanes<V, false> c;
    ROTA_KERNEL bool lanes(const V* n, const V*, V* r, V*) const noexcept {
        V m[3];
        c.lanes(n, n, m, m);
        return normalize_lanes(m, r);
    }
};
template <class T>
struct batch_normal_transform {
    static constexpr std::size_t a_values = 3, b_values = 0, x_values = 3, y_values = 0;
    batch_matrix_times<T, false> c;
    template <class V>
    ROTA_FUNC batch_normal_lanes<V> prepare() const noexcept {
        return {c.template prepare<V>()};
    }
    ROTA_NOINLINE void scalar(const T* n, const T*, T* r, T*) const noexcept {
        const mat3<T> cm =
            mat3<T>::from_cols({c.m[0], c.m[1], c.m[2]}, {c.m[3], c.m[4], c.m[5]}, {c.m[6], c.m[7], c.m[8]});
        const vec3<T> out = normalize(cm * vec3<T>{n[0], n[1], n[2]});
        r[0] = out.x, r[1] = out.y, r[2] = out.z;
    }
};

// to_mat3(q) per element: the matrix with factor 2 / |q|^2 (Shoemake), lanes whose |q|^2 is zero,
// subnormal, huge or NaN by the scalar function.
template <class T>
struct batch_quat_to_mat3 {
    static constexpr std::size_t a_values = 4, b_values = 0, x_values = 9, y_values = 0;
    template <class V>
    ROTA_KERNEL bool lanes(const V* q, const V*, V* e, V*) const noexcept {
        const V n2 = q[0] * q[0] + q[1] * q[1] + (q[2] * q[2] + q[3] * q[3]);
        if (lanes_outside(n2, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()) != 0) return false;
        const V s = V(T(2)) / n2;
        const V xs = q[0] * s, ys = q[1] * s, zs = q[2] * s;
        const V wx = q[3] * xs, wy = q[3] * ys, wz = q[3] * zs;
        const V xx = q[0] * xs, xy = q[0] * ys, xz = q[0] * zs;
        const V yy = q[1] * ys, yz = q[1] * zs, zz = q[2] * zs;
        const V one = V(T(1));
        e[0] = one - (yy + zz), e[1] = xy + wz, e[2] = xz - wy;  // column 0
        e[3] = xy - wz, e[4] = one - (xx + zz), e[5] = yz + wx;  // column 1
        e[6] = xz + wy, e[7] = yz - wx, e[8] = one - (xx + yy);  // column 2
        return true;
    }
    ROTA_NOINLINE void scalar(const T* q, const T*, T* e, T*) const noexcept {
        const mat3<T> m = to_mat3(quat<T>{q[0], q[1], q[2], q[3]});
        std::memcpy(e, &m.col[0].x, 9 * sizeof(T));
    }
};

// to_quat(angles, order) per element (euler.hpp's closed form from the half angles), with
// lane_math.hpp's sine and cosine; lanes with an angle beyond sincos_limit or not finite by the
// scalar function.
template <class T>
struct batch_euler_to_quat {
    static constexpr std::size_t a_values = 3, b_values = 0, x_values = 4, y_values = 0;
    euler_frame f;
    euler_order order;
    template <class V>
    ROTA_KERNEL bool lanes(const V* angles, const V*, V* q, V*) const noexcept {
        const T limit = sincos_limit<T>;
        if ((lanes_outside(angles[0], -limit, limit) | lanes_outside(angles[1], -limit, limit) |
             lanes_outside(angles[2], -limit, limit)) != 0)
            return false;
        V alpha, beta, gamma;  // the half angles, as in to_quat
        euler_to_product(f, angles[0], angles[1], angles[2], V(T(0.5)), alpha, beta, gamma);
        V ca, sa, cb, sb, cc, sc;
        sincos_lanes(alpha, sa, ca);
        sincos_lanes(beta, sb, cb);
        sincos_lanes(gamma, sc, cc);
        V v[3], w;
        euler_product_quat(f, ca, sa, cb, sb, cc, sc, v, w);
        ROTA_UNROLL for (std::size_t n = 0; n < 3; ++n) q[static_cast<std::size_t>(f.axis[n])] = v[n];
        q[3] = w;
        return true;
    }
    ROTA_NOINLINE void scalar(const T* a, const T*, T* q, T*) const noexcept {
        const quat<T> r = to_quat(vec3<T>{a[0], a[1], a[2]}, order);
        q[0] = r.x, q[1] = r.y, q[2] = r.z, q[3] = r.w;
    }
};

}  // namespace rota::detail
