// SPDX-License-Identifier: MIT
// rota/detail/batch_deform.hpp: Barr's global deformers over arrays of points and normals, the
// operations batch::deform and batch::deform_normals run through batch_ops.hpp's runner. Twist and
// taper with linear profiles and the bend get register kernels: the formulas of deform/global.hpp
// in the deformer's local frame (a signed permutation of the coordinates), with lane_math.hpp's
// sine and cosine, and the normal by Barr's rule normalize(cof(J) n) (cof(Q^T J Q) = Q^T cof(J) Q
// for the frame's Q). A block whose coordinates or angles are not finite, or whose angles exceed
// the sine's range, or whose normals would need normalize's rescaling, is redone by the scalar
// deformer (its documented NaN results included). Every other deformer runs its own apply and
// jacobian element by element (compositions part by part, over blocks of the arrays). Not public API.
#pragma once

#include <cstddef>
#include <limits>

#include "../config.hpp"
#include "../deform/deformer.hpp"
#include "../deform/global.hpp"
#include "batch_ops.hpp"
#include "lane_math.hpp"
#include "simd.hpp"

namespace rota::detail {

// x < y ? a : b for lanes (the comparison inside the select, see simd_lanes.hpp's vequal) and
// for scalars.
template <class T>
[[nodiscard]] ROTA_FUNC std::enable_if_t<std::is_floating_point_v<T>, T> select_less(T x, T y, T a, T b) noexcept {
    return x < y ? a : b;
}

// sin(x) / x from s = sin x, 1 - x^2 / 6 where x^2 < epsilon (deform/global.hpp's sinc).
template <class V>
ROTA_KERNEL V sinc_from(const V& s, const V& x) noexcept {
    using T = typename lane_scalar<V>::type;
    const V x2 = x * x;
    return select_less(x2, V(std::numeric_limits<T>::epsilon()), V(T(1)) - x2 / V(T(6)), s / x);
}

// x clamped to [lo, hi] (deform_span's clamp; lo and hi are not NaN here).
template <class V, class T>
ROTA_KERNEL V clamp_lanes(const V& x, T lo, T hi) noexcept {
    return select_less(x, V(lo), V(lo), select_less(V(hi), x, V(hi), x));
}

// The clamp's chain-rule factor: `inside` in [lo, hi] (ends included, lo < hi), `outside` elsewhere.
template <class V, class T>
ROTA_KERNEL V in_span_lanes(const V& x, T lo, T hi, const V& inside, const V& outside) noexcept {
    return lo < hi ? select_less(x, V(lo), outside, select_less(V(hi), x, outside, inside)) : outside;
}

// 1 in the lanes where x is outside [lo, hi] or NaN, 0 elsewhere: lanes_outside's test, kept in a
// register so that a block's tests are summed and reduced across the lanes once (lanes_outside on
// the sum, which is 0 exactly where every test passed).
template <class V, class T>
ROTA_KERNEL V outside_flags(const V& x, T lo, T hi) noexcept {
    return snap_where(exactly_equal(clamp_lanes(x, lo, hi), x), V(T(0)), V(T(1)));
}

// sin theta = 2 sh ch and cos theta - 1 = -2 sh^2 from sh, ch of theta / 2 (no cancellation near 0).
template <class V>
ROTA_KERNEL void sincos_from_half(const V& half, V& sh, V& s, V& c1) noexcept {
    using T = typename lane_scalar<V>::type;
    V ch;
    sincos_lanes(half, sh, ch);
    s = V(T(2)) * sh * ch, c1 = V(T(-2)) * sh * sh;
}

// Twist's angle and taper's scale: a0 + slope s of the clamped axial coordinate (and flags where a
// lane's value is beyond +-limit or NaN), and its derivative.
template <class T>
struct linear_profile_lanes {
    T a0, slope, lo, hi;
    template <class V>
    ROTA_KERNEL V value(const V& s, T limit, V& flags) const noexcept {
        const V v = V(a0) + V(slope) * clamp_lanes(s, lo, hi);
        flags = outside_flags(v, -limit, limit);
        return v;
    }
    template <class V>
    ROTA_KERNEL V rate(const V& s) const noexcept {
        return in_span_lanes(s, lo, hi, V(slope), V(T(0)));
    }
};

// The local part of one deformer: delta (in local coordinates) and J (rows) at local point l, and
// flags: nonzero in the lanes that must go to the scalar deformer (then the block does); and
// cof(J) n, written out for the entries of J that are 0 and 1 (the columns' cross products
// (c1 x c2) n0 + (c2 x c0) n1 + (c0 x c1) n2, c_k J's columns, without the terms that vanish).
template <class T>
struct twist_lanes_kernel {
    linear_profile_lanes<T> angle;
    template <class V>
    ROTA_KERNEL void operator()(const V* l, V* delta, V (&j)[9], V& flags) const noexcept {
        const V theta = angle.value(l[2], sincos_limit<T>, flags);
        V sh, s, c1;
        sincos_from_half(theta * V(T(0.5)), sh, s, c1);
        const V c = V(T(1)) + c1;
        delta[0] = l[0] * c1 - l[1] * s, delta[1] = l[0] * s + l[1] * c1, delta[2] = V(T(0));
        const V rate = angle.rate(l[2]);
        j[0] = c, j[1] = -s, j[2] = -(l[0] * s + l[1] * c) * rate;
        j[3] = s, j[4] = c, j[5] = (l[0] * c - l[1] * s) * rate;
        j[6] = V(T(0)), j[7] = V(T(0)), j[8] = V(T(1));
    }
    // J = [[c, -s, j2], [s, c, j5], [0, 0, 1]]
    template <class V>
    ROTA_KERNEL void normal(const V (&j)[9], const V* n, V* m) const noexcept {
        const V &c = j[0], &s = j[3];
        m[0] = c * n[0] - s * n[1];
        m[1] = s * n[0] + c * n[1];
        m[2] = (-s * j[5] - c * j[2]) * n[0] + (j[2] * s - j[5] * c) * n[1] + (c * c + s * s) * n[2];
    }
};
template <class T>
struct taper_lanes_kernel {
    linear_profile_lanes<T> scale;
    template <class V>
    ROTA_KERNEL void operator()(const V* l, V* delta, V (&j)[9], V& flags) const noexcept {
        const V r = scale.value(l[2], std::numeric_limits<T>::max(), flags);
        const V r1 = r - V(T(1));
        delta[0] = l[0] * r1, delta[1] = l[1] * r1, delta[2] = V(T(0));
        const V rate = scale.rate(l[2]);
        j[0] = r, j[1] = V(T(0)), j[2] = rate * l[0];
        j[3] = V(T(0)), j[4] = r, j[5] = rate * l[1];
        j[6] = V(T(0)), j[7] = V(T(0)), j[8] = V(T(1));
    }
    // J = [[r, 0, j2], [0, r, j5], [0, 0, 1]]
    template <class V>
    ROTA_KERNEL void normal(const V (&j)[9], const V* n, V* m) const noexcept {
        const V& r = j[0];
        m[0] = r * n[0];
        m[1] = r * n[1];
        m[2] = -(r * j[2]) * n[0] - (j[5] * r) * n[1] + (r * r) * n[2];
    }
};
template <class T>
struct bend_lanes_kernel {
    T rate, lo, hi;
    template <class V>
    ROTA_KERNEL void operator()(const V* l, V* delta, V (&j)[9], V& flags) const noexcept {
        const V y_hat = clamp_lanes(l[1], lo, hi);
        const V e = l[1] - y_hat, theta = V(rate) * y_hat;
        const T limit = sincos_limit<T>;
        flags = outside_flags(theta, -limit, limit);
        const V half = theta * V(T(0.5));
        V sh, s, c1;
        sincos_from_half(half, sh, s, c1);
        const V c = V(T(1)) + c1;
        const V dy = y_hat * (sinc_from(s, theta) - V(T(1))) - s * l[2] + c1 * e;
        const V dz = y_hat * sh * sinc_from(sh, half) + c1 * l[2] + s * e;
        delta[0] = V(T(0)), delta[1] = dy, delta[2] = dz;
        const V f = in_span_lanes(l[1], lo, hi, V(T(1)) - V(rate) * l[2], V(T(1)));
        j[0] = V(T(1)), j[1] = V(T(0)), j[2] = V(T(0));
        j[3] = V(T(0)), j[4] = c * f, j[5] = -s;
        j[6] = V(T(0)), j[7] = s * f, j[8] = c;
    }
    // J = [[1, 0, 0], [0, c f, -s], [0, s f, c]]
    template <class V>
    ROTA_KERNEL void normal(const V (&j)[9], const V* n, V* m) const noexcept {
        const V &cf = j[4], &sf = j[7], &c = j[8], s = -j[5];
        m[0] = (cf * c + sf * s) * n[0];
        m[1] = c * n[1] - sf * n[2];
        m[2] = s * n[1] + cf * n[2];
    }
};

// A deformer's frame (global.hpp's deform_frame: local coordinate k is sign[k] times world
// coordinate index[k]) fixed at compile time, so that the permutation moves registers instead of
// going through memory: index = (First, First + 1, First + 2) mod 3 with signs +1 (an even
// permutation: every cross_section_frame and the bend frames toward the next axis), or, Odd,
// (First, First + 2, First + 1) with the first coordinate negated (the other bend frames).
template <std::size_t First, bool Odd>
struct fixed_frame {
    static constexpr std::size_t index[3] = {First, (First + (Odd ? 2 : 1)) % 3, (First + (Odd ? 1 : 2)) % 3};
    template <class T>
    static ROTA_FUNC constexpr T sign(std::size_t k) noexcept {
        return k == 0 && Odd ? T(-1) : T(1);
    }
    template <class T>
    static ROTA_FUNC constexpr bool matches(const deform_frame<T>& f) noexcept {
        for (std::size_t k = 0; k < 3; ++k)
            if (f.index[k] != index[k] || !exactly_equal(f.sign[k], sign<T>(k))) return false;
        return true;
    }
};

// One of the kernels above in its frame, over arrays: points (a) and normals (b) in, deformed
// points (x) and normals (y) out; without Normals only points; without Points only normals (at the
// points given). D is the deformer, for the scalar path. The block's tests (coordinates not finite,
// the kernel's, |cof(J) n|^2 outside normalize's plain range) are summed into one register and
// reduced once at the end; a block with any lane flagged goes to the scalar deformer.
template <class D, class Kernel, bool Points, bool Normals, class Frame>
struct batch_deform_op {
    using T = typename D::value_type;
    static constexpr std::size_t a_values = 3, b_values = Normals ? 3 : 0, x_values = 3,
                                 y_values = Points && Normals ? 3 : 0;
    D d;
    Kernel kernel;
    vec3<T> origin;
    // Normals only: the normals go to x (the only output).
    template <class V>
    ROTA_KERNEL bool lanes(const V* p, const V* n, V* x, V* y) const noexcept {
        constexpr const std::size_t(&index)[3] = Frame::index;
        V l[3], delta[3], j[9], flags;
        ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) l[k] =
            V(Frame::template sign<T>(k)) * (p[index[k]] - V(origin[index[k]]));
        kernel(l, delta, j, flags);
        // the coordinates' finiteness (lanes_outside's +-max test) in one sum: quarters, so that finite
        // coordinates never overflow it, while an infinite or NaN one makes it so
        const V quarter(T(0.25));
        flags = flags + outside_flags((l[0] * quarter + l[1] * quarter) + l[2] * quarter,
                                      -std::numeric_limits<T>::max(), std::numeric_limits<T>::max());
        if constexpr (Normals) {
            V nl[3], m[3];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) nl[k] = V(Frame::template sign<T>(k)) * n[index[k]];
            kernel.normal(j, nl, m);
            // normalize_lanes, with its range test among the block's
            const V n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
            flags = flags + outside_flags(n2, std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
            const V inv = reciprocal_sqrt(n2);
            V* normals_out = Points ? y : x;
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) normals_out[index[k]] =
                V(Frame::template sign<T>(k)) * (m[k] * inv);
        }
        if constexpr (Points) {
            V world[3];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) world[index[k]] = V(Frame::template sign<T>(k)) * delta[k];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) x[k] = p[k] + world[k];
        }
        return lanes_outside(flags, T(0), T(0)) == 0;
    }
    ROTA_NOINLINE void scalar(const T* p, const T* n, T* x, T* y) const noexcept {
        const vec3<T> point{p[0], p[1], p[2]};
        vec3<T> normal{};
        if constexpr (Normals) normal = deform_normal(d, point, vec3<T>{n[0], n[1], n[2]});
        if constexpr (Points) {
            const vec3<T> moved = d.apply(point);
            x[0] = moved.x, x[1] = moved.y, x[2] = moved.z;
        }
        if constexpr (Normals) {
            T* out = Points ? y : x;
            out[0] = normal.x, out[1] = normal.y, out[2] = normal.z;
        }
    }
};

// The register kernel of a deformer, where it has one (has_deform_kernel), and its frame.
template <class D>
struct deform_kernel_of {
    static constexpr bool exists = false, odd_frames = false;
};
// Twist and taper: the linear profile d.*Profile over the span, in the axis's cross-section frame.
template <class D, class Kernel, linear_profile<typename D::value_type> D::*Profile>
struct linear_profile_kernel_of {
    using T = typename D::value_type;
    static constexpr bool exists = true, odd_frames = false;  // cross_section_frame: even permutations
    static ROTA_FUNC Kernel kernel(const D& d) noexcept {
        const deform_span<T> span = make_deform_span(d.lo, d.hi);
        return {{(d.*Profile).at_origin, (d.*Profile).slope, span.lo, span.hi}};
    }
    static ROTA_FUNC deform_frame<T> frame(const D& d) noexcept { return cross_section_frame<T>(d.axis); }
};
template <class T>
struct deform_kernel_of<twist<T, linear_profile<T>>>
    : linear_profile_kernel_of<twist<T, linear_profile<T>>, twist_lanes_kernel<T>,
                               &twist<T, linear_profile<T>>::angle> {};
template <class T>
struct deform_kernel_of<taper<T, linear_profile<T>>>
    : linear_profile_kernel_of<taper<T, linear_profile<T>>, taper_lanes_kernel<T>,
                               &taper<T, linear_profile<T>>::scale> {};
template <class T>
struct deform_kernel_of<bend<T>> {
    static constexpr bool exists = true, odd_frames = true;
    static ROTA_FUNC bend_lanes_kernel<T> kernel(const bend<T>& d) noexcept {
        const deform_span<T> span = make_deform_span(d.lo, d.hi);
        return {d.rate, span.lo, span.hi};
    }
    static ROTA_FUNC deform_frame<T> frame(const bend<T>& d) noexcept { return bend_frame<T>(d.axis, d.toward); }
};

// The operation of batch_deform_op in the fixed frame that equals `frame`, where one does
// (always, for the frames global.hpp builds; false otherwise, and nothing ran).
template <class D, class Kernel, bool Points, bool Normals, class T>
inline bool batch_deform_in_frame(const D& d, const Kernel& kernel, const deform_frame<T>& frame, const T* points,
                                  const T* normals, T* x, T* y, std::size_t n) noexcept {
    bool ran = false;
    const auto try_frame = [&](auto fixed) {
        using Frame = decltype(fixed);
        if (ran || !Frame::matches(frame)) return;
        const batch_deform_op<D, Kernel, Points, Normals, Frame> op{d, kernel, d.origin};
        batch_ops_run(op, points, normals, x, y, n);
        ran = true;
    };
    try_frame(fixed_frame<0, false>{});
    try_frame(fixed_frame<1, false>{});
    try_frame(fixed_frame<2, false>{});
    if constexpr (deform_kernel_of<D>::odd_frames) {
        try_frame(fixed_frame<0, true>{});
        try_frame(fixed_frame<1, true>{});
        try_frame(fixed_frame<2, true>{});
    }
    return ran;
}

// Points (and normals, where not null) of n elements through d; in place allowed (out == in).
template <class D, class T>
inline void batch_deform_run(const D& d, const T* points, const T* normals, T* out_points, T* out_normals,
                             std::size_t n) noexcept {
    using K = deform_kernel_of<D>;
    bool ran = false;
    if constexpr (K::exists) {
        if (!is_nan(d.lo) && !is_nan(d.hi)) {  // NaN bounds: all NaN, by the scalar path
            const auto kernel = K::kernel(d);
            const deform_frame<T> frame = K::frame(d);
            if (normals != nullptr && out_points != nullptr)
                ran = batch_deform_in_frame<D, decltype(kernel), true, true>(d, kernel, frame, points, normals,
                                                                             out_points, out_normals, n);
            else if (normals != nullptr)
                ran = batch_deform_in_frame<D, decltype(kernel), false, true>(d, kernel, frame, points, normals,
                                                                              out_normals, static_cast<T*>(nullptr), n);
            else
                ran = batch_deform_in_frame<D, decltype(kernel), true, false>(
                    d, kernel, frame, points, static_cast<const T*>(nullptr), out_points, static_cast<T*>(nullptr), n);
        }
    }
    if (!ran) {
        for (std::size_t i = 0; i < n; ++i) {
            const vec3<T> p{points[3 * i], points[3 * i + 1], points[3 * i + 2]};
            vec3<T> normal{};
            if (normals != nullptr)
                normal = deform_normal(d, p, vec3<T>{normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]});
            if (out_points != nullptr) {
                const vec3<T> q = d.apply(p);
                out_points[3 * i] = q.x, out_points[3 * i + 1] = q.y, out_points[3 * i + 2] = q.z;
            }
            if (normals != nullptr)
                out_normals[3 * i] = normal.x, out_normals[3 * i + 1] = normal.y, out_normals[3 * i + 2] = normal.z;
        }
    }
}

// A composition part by part: the first deformer's output is the second's input (cof(J2 J1) =
// cof(J2) cof(J1); normalising in between changes no direction). With points out, over blocks of
// 1024 elements that stay in the first- or second-level cache, the second part in place on the
// first's output (out may be in), so that the arrays are read and written once, not once per part.
// A block is a multiple of every register width (16 floats at AVX-512): the register blocks and the
// padded last block are the ones of a pass over the whole arrays, so every element gets the bits of
// running the parts one after the other over the whole arrays. Normals only: the intermediate
// points go through a buffer, in blocks of 256.
template <class First, class Second, class T>
inline void batch_deform_run(const composed<First, Second>& d, const T* points, const T* normals, T* out_points,
                             T* out_normals, std::size_t n) noexcept {
    if (out_points != nullptr) {
        constexpr std::size_t block = 1024;
        static_assert(block % 16 == 0, "a block boundary must be a register boundary at every level");
        for (std::size_t base = 0; base < n; base += block) {
            const std::size_t count = n - base < block ? n - base : block;
            T* const p = out_points + 3 * base;
            T* const m = normals != nullptr ? out_normals + 3 * base : nullptr;
            batch_deform_run(d.first, points + 3 * base, normals != nullptr ? normals + 3 * base : nullptr, p, m,
                             count);
            batch_deform_run(d.second, p, m, p, m, count);
        }
        return;
    }
    constexpr std::size_t chunk = 256;
    T moved[3 * chunk];
    for (std::size_t base = 0; base < n; base += chunk) {
        const std::size_t count = n - base < chunk ? n - base : chunk;
        batch_deform_run(d.first, points + 3 * base, normals + 3 * base, moved, out_normals + 3 * base, count);
        batch_deform_run(d.second, moved, out_normals + 3 * base, static_cast<T*>(nullptr), out_normals + 3 * base,
                         count);
    }
}

}  // namespace rota::detail
