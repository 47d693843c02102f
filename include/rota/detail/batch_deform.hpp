// SPDX-License-Identifier: MIT
// rota/detail/batch_deform.hpp: Barr's global deformers over arrays of points and normals, the
// operations batch::deform and batch::deform_normals run through batch_ops.hpp's runner. Twist and
// taper with linear profiles and the bend get register kernels: the formulas of deform/global.hpp
// in the deformer's local frame (a signed permutation of the coordinates), with lane_math.hpp's
// sine and cosine, and the normal by Barr's rule normalize(cof(J) n) (cof(Q^T J Q) = Q^T cof(J) Q
// for the frame's Q). A block whose coordinates or angles are not finite, or whose angles exceed
// the sine's range, or whose normals would need normalize's rescaling, is redone by the scalar
// deformer (its documented NaN results included). Every other deformer runs its own apply and
// jacobian element by element (compositions part by part). Not public API.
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

// cof(J) n for J given by rows: (c1 x c2) n0 + (c2 x c0) n1 + (c0 x c1) n2, c_k J's columns.
template <class V>
ROTA_KERNEL void cofactor_times(const V (&j)[9], const V* n, V* out) noexcept {
    const V c0[3] = {j[0], j[3], j[6]}, c1[3] = {j[1], j[4], j[7]}, c2[3] = {j[2], j[5], j[8]};
    const auto cross = [](const V* a, const V* b, std::size_t k) ROTA_KERNEL_LAMBDA {
        const std::size_t k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        return a[k1] * b[k2] - a[k2] * b[k1];
    };
    ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) out[k] =
        cross(c1, c2, k) * n[0] + cross(c2, c0, k) * n[1] + cross(c0, c1, k) * n[2];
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

// sin theta = 2 sh ch and cos theta - 1 = -2 sh^2 from sh, ch of theta / 2 (no cancellation near 0).
template <class V>
ROTA_KERNEL void sincos_from_half(const V& half, V& sh, V& s, V& c1) noexcept {
    using T = typename lane_scalar<V>::type;
    V ch;
    sincos_lanes(half, sh, ch);
    s = V(T(2)) * sh * ch, c1 = V(T(-2)) * sh * sh;
}

// Twist's angle and taper's scale: a0 + slope s of the clamped axial coordinate (false where a
// lane's value is beyond +-limit), and its derivative.
template <class T>
struct linear_profile_lanes {
    T a0, slope, lo, hi;
    template <class V>
    ROTA_KERNEL bool value(const V& s, T limit, V& v) const noexcept {
        v = V(a0) + V(slope) * clamp_lanes(s, lo, hi);
        return lanes_outside(v, -limit, limit) == 0;
    }
    template <class V>
    ROTA_KERNEL V rate(const V& s) const noexcept {
        return in_span_lanes(s, lo, hi, V(slope), V(T(0)));
    }
};

// The local part of one deformer: delta (in local coordinates) and J (rows) at local point l;
// false where the block must go to the scalar deformer.
template <class T>
struct twist_lanes_kernel {
    linear_profile_lanes<T> angle;
    template <class V>
    ROTA_KERNEL bool operator()(const V* l, V* delta, V (&j)[9]) const noexcept {
        V theta;
        if (!angle.value(l[2], sincos_limit<T>, theta)) return false;
        V sh, s, c1;
        sincos_from_half(theta * V(T(0.5)), sh, s, c1);
        const V c = V(T(1)) + c1;
        delta[0] = l[0] * c1 - l[1] * s, delta[1] = l[0] * s + l[1] * c1, delta[2] = V(T(0));
        const V rate = angle.rate(l[2]);
        j[0] = c, j[1] = -s, j[2] = -(l[0] * s + l[1] * c) * rate;
        j[3] = s, j[4] = c, j[5] = (l[0] * c - l[1] * s) * rate;
        j[6] = V(T(0)), j[7] = V(T(0)), j[8] = V(T(1));
        return true;
    }
};
template <class T>
struct taper_lanes_kernel {
    linear_profile_lanes<T> scale;
    template <class V>
    ROTA_KERNEL bool operator()(const V* l, V* delta, V (&j)[9]) const noexcept {
        V r;
        if (!scale.value(l[2], std::numeric_limits<T>::max(), r)) return false;
        const V r1 = r - V(T(1));
        delta[0] = l[0] * r1, delta[1] = l[1] * r1, delta[2] = V(T(0));
        const V rate = scale.rate(l[2]);
        j[0] = r, j[1] = V(T(0)), j[2] = rate * l[0];
        j[3] = V(T(0)), j[4] = r, j[5] = rate * l[1];
        j[6] = V(T(0)), j[7] = V(T(0)), j[8] = V(T(1));
        return true;
    }
};
template <class T>
struct bend_lanes_kernel {
    T rate, lo, hi;
    template <class V>
    ROTA_KERNEL bool operator()(const V* l, V* delta, V (&j)[9]) const noexcept {
        const V y_hat = clamp_lanes(l[1], lo, hi);
        const V e = l[1] - y_hat, theta = V(rate) * y_hat;
        const T limit = sincos_limit<T>;
        if (lanes_outside(theta, -limit, limit) != 0) return false;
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
        return true;
    }
};

// One of the kernels above in its frame, over arrays: points (a) and normals (b) in, deformed
// points (x) and normals (y) out; without Normals only points; without Points only normals (at the
// points given). D is the deformer, for the scalar path.
template <class D, class Kernel, bool Points, bool Normals>
struct batch_deform_op {
    using T = typename D::value_type;
    static constexpr std::size_t a_values = 3, b_values = Normals ? 3 : 0, x_values = 3,
                                 y_values = Points && Normals ? 3 : 0;
    D d;
    Kernel kernel;
    deform_frame<T> frame;
    vec3<T> origin;
    // Normals only: the normals go to x (the only output).
    template <class V>
    ROTA_KERNEL bool lanes(const V* p, const V* n, V* x, V* y) const noexcept {
        V l[3], delta[3], j[9];
        ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) l[k] =
            V(frame.sign[k]) * (p[frame.index[k]] - V(origin[frame.index[k]]));
        if ((lanes_outside(l[0], -std::numeric_limits<T>::max(), std::numeric_limits<T>::max()) |
             lanes_outside(l[1], -std::numeric_limits<T>::max(), std::numeric_limits<T>::max()) |
             lanes_outside(l[2], -std::numeric_limits<T>::max(), std::numeric_limits<T>::max())) != 0)
            return false;
        if (!kernel(l, delta, j)) return false;
        if constexpr (Normals) {
            V nl[3], m[3], unit[3];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) nl[k] = V(frame.sign[k]) * n[frame.index[k]];
            cofactor_times(j, nl, m);
            if (!normalize_lanes(m, unit)) return false;
            V* normals_out = Points ? y : x;
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) normals_out[frame.index[k]] = V(frame.sign[k]) * unit[k];
        }
        if constexpr (Points) {
            V world[3];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) world[frame.index[k]] = V(frame.sign[k]) * delta[k];
            ROTA_UNROLL for (std::size_t k = 0; k < 3; ++k) x[k] = p[k] + world[k];
        }
        return true;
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
    static constexpr bool exists = false;
};
// Twist and taper: the linear profile d.*Profile over the span, in the axis's cross-section frame.
template <class D, class Kernel, linear_profile<typename D::value_type> D::*Profile>
struct linear_profile_kernel_of {
    using T = typename D::value_type;
    static constexpr bool exists = true;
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
    static constexpr bool exists = true;
    static ROTA_FUNC bend_lanes_kernel<T> kernel(const bend<T>& d) noexcept {
        const deform_span<T> span = make_deform_span(d.lo, d.hi);
        return {d.rate, span.lo, span.hi};
    }
    static ROTA_FUNC deform_frame<T> frame(const bend<T>& d) noexcept { return bend_frame<T>(d.axis, d.toward); }
};

// Points (and normals, where not null) of n elements through d; in place allowed (out == in).
template <class D, class T>
inline void batch_deform_run(const D& d, const T* points, const T* normals, T* out_points, T* out_normals,
                             std::size_t n) noexcept {
    using K = deform_kernel_of<D>;
    bool kernel_applies = K::exists;
    if constexpr (K::exists)
        kernel_applies = !is_nan(d.lo) && !is_nan(d.hi);  // NaN bounds: all NaN, by the scalar path
    if constexpr (K::exists) {
        using Kernel = decltype(K::kernel(d));
        if (!kernel_applies) {
        } else if (normals != nullptr && out_points != nullptr) {
            const batch_deform_op<D, Kernel, true, true> op{d, K::kernel(d), K::frame(d), d.origin};
            batch_ops_run(op, points, normals, out_points, out_normals, n);
        } else if (normals != nullptr) {
            const batch_deform_op<D, Kernel, false, true> op{d, K::kernel(d), K::frame(d), d.origin};
            batch_ops_run(op, points, normals, out_normals, static_cast<T*>(nullptr), n);
        } else {
            const batch_deform_op<D, Kernel, true, false> op{d, K::kernel(d), K::frame(d), d.origin};
            batch_ops_run(op, points, static_cast<const T*>(nullptr), out_points, static_cast<T*>(nullptr), n);
        }
    }
    if (!kernel_applies) {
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
// cof(J2) cof(J1); normalising in between changes no direction). Normals only: the intermediate
// points are needed, so they go through a buffer in blocks.
template <class First, class Second, class T>
inline void batch_deform_run(const composed<First, Second>& d, const T* points, const T* normals, T* out_points,
                             T* out_normals, std::size_t n) noexcept {
    if (out_points != nullptr) {
        batch_deform_run(d.first, points, normals, out_points, out_normals, n);
        batch_deform_run(d.second, out_points, normals != nullptr ? out_normals : nullptr, out_points, out_normals, n);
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
