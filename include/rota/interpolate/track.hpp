// SPDX-License-Identifier: MIT
// rota/interpolate/track.hpp: keyframe tracks (the animation curves of glTF, FBX and game engines):
// a sampler over the caller's arrays of key times and values (step, linear or slerp, cubic Hermite in
// glTF's CUBICSPLINE layout), and the tangents that turn plain keys into smooth cubic keys:
// Catmull-Rom and Kochanek-Bartels (tension, continuity, bias), for vectors and for rotations.
// Nothing here allocates: a track is a view of arrays the caller owns (glTF#2008 and godot#53692 ask
// for exactly this).
//
// Conventions (glTF 2.0 specification, "Animations" and appendix C "Interpolation"):
//   - key times are strictly increasing (t_0 < t_1 < ...; in seconds or any unit); a track of count
//     keys has count values (step, linear) or 3 count values (cubic_spline: for key k the in-tangent
//     a_k, the value v_k and the out-tangent b_k, in that order: glTF's CUBICSPLINE output layout);
//   - at time t in [t_k, t_{k+1}), with t_d = t_{k+1} - t_k and s = (t - t_k) / t_d:
//       step          v_k;
//       linear        (1 - s) v_k + s v_{k+1} for vectors and scalars; slerp(v_k, v_{k+1}, s) for
//                     rotations (shortest path, as glTF's reference slerp);
//       cubic_spline  (2s^3 - 3s^2 + 1) v_k + t_d (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_{k+1}
//                     + t_d (s^3 - s^2) a_{k+1}, component-wise also for quaternions, which are then
//                     normalised (glTF: "the resulting quaternion must be normalized"); tangents are
//                     derivatives per unit of time;
//   - outside [t_0, t_{n-1}] the end values are held (rota's choice for tracks, unlike the
//     two-key interpolators that extrapolate; loop or ping-pong by mapping t yourself).
// Tangents (per unit time, ready for cubic_spline): Kochanek and Bartels, "Interpolating Splines with
// Local Tension, Continuity, and Bias Control", SIGGRAPH 1984, with their adjustment for uneven key
// spacing. With d0 = v_k - v_{k-1}, d1 = v_{k+1} - v_k, h0, h1 the two intervals and (tau, c, beta):
//   in-tangent  a_k = 2 / (h0 + h1) ((1 - tau)(1 + beta)(1 - c) / 2 d0 + (1 - tau)(1 - beta)(1 + c) / 2 d1)
//   out-tangent b_k = 2 / (h0 + h1) ((1 - tau)(1 + beta)(1 + c) / 2 d0 + (1 - tau)(1 - beta)(1 - c) / 2 d1)
// (their "destination" and "source" tangents); tau = c = beta = 0 is Catmull-Rom, (v_{k+1} -
// v_{k-1}) / (t_{k+1} - t_{k-1}). The end keys, which lack a neighbour, reuse their one interval
// (d0 = d1): Catmull-Rom's end tangent is the chord's slope. For rotations the differences are the
// world-frame rotation vectors d0 = to_rotvec(q_k q_{k-1}*), d1 = to_rotvec(q_{k+1} q_k*) (the short
// way; the log map of rotation/so3.hpp, as squad takes its differences in the log space), the
// formulas above give angular velocities w, and the quaternion tangents are dq/dt = 1/2 (w, 0) q_k
// (rotation/kinematics.hpp): tangent to the unit sphere, so glTF's component-wise Hermite leaves it
// only to second order. Keys of a rotation track are made hemisphere-consistent (each on the side of
// the one before) by cubic_spline_keys.
#pragma once

#include <cstddef>
#include <type_traits>

#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/so3.hpp"
#include "rotation.hpp"

namespace rota {

/// How a track interpolates between keys: glTF's STEP, LINEAR and CUBICSPLINE.
enum class track_interpolation { step, linear, cubic_spline };

namespace detail {
template <class V, class = void>
struct track_scalar {
    using type = typename V::value_type;
};
template <class V>
struct track_scalar<V, std::enable_if_t<std::is_floating_point_v<V>>> {
    using type = V;
};
}  // namespace detail

/// A keyframe track over arrays the caller owns (nothing is copied): `count` key times and count
/// values, or 3 count values for cubic_spline (see the header comment). V is a scalar (T), a vector
/// (vec2, vec3, vec4) or a rotation (quat).
template <class V>
struct track {
    /// The scalar type of the key times: V itself for a scalar track, else V::value_type.
    using scalar_type = typename detail::track_scalar<V>::type;
    /// The `count` key times, strictly increasing (seconds or any unit).
    const scalar_type* times = nullptr;
    /// The key values: `count` of them, or 3 count (in-tangent, value, out-tangent per key) for cubic_spline.
    const V* values = nullptr;
    /// The number of keys.
    std::size_t count = 0;
    /// How the track interpolates between keys (linear by default).
    track_interpolation interpolation = track_interpolation::linear;
};

/// Kochanek-Bartels parameters: tension (1 tightens to zero tangents, -1 loosens), continuity (-1
/// makes a corner, +1 an overshoot), bias (-1 leans toward the next key, +1 toward the previous one);
/// all zero is Catmull-Rom.
template <class T>
struct tcb_parameters {
    /// \name Parameters
    ///@{

    /// Tension, continuity and bias, usually in [-1, 1] (0 by default).
    T tension{0}, continuity{0}, bias{0};
    ///@}
};

/// The in- and out-tangents of one key, per unit time (glTF's a_k and b_k).
template <class V>
struct hermite_tangents {
    /// \name Tangents
    ///@{

    /// The in-tangent a_k (arriving at the key) and the out-tangent b_k (leaving it), per unit time.
    V in{}, out{};
    ///@}
};

namespace detail {

template <class T>
[[nodiscard]] ROTA_FUNC constexpr T mix(T a, T b, T s) noexcept {
    return (T(1) - s) * a + s * b;
}
template <class V, enable_if_vector<V> = 0>
[[nodiscard]] ROTA_FUNC constexpr V mix(const V& a, const V& b, typename V::value_type s) noexcept {
    return lerp(a, b, s);
}
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> mix(const quat<T>& a, const quat<T>& b, T s) noexcept {
    return slerp(a, b, s);
}

/// The value a cubic segment ends with: vectors as they are, quaternions normalised (zero: identity).
template <class V>
[[nodiscard]] ROTA_FUNC constexpr V finish(const V& v) noexcept {
    return v;
}
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> finish(const quat<T>& q) noexcept {
    const quat<T> n = normalize(q);
    return n == zero<quat<T>>() ? quat<T>{} : n;
}

template <class V>
[[nodiscard]] ROTA_FUNC V nan_value() noexcept {
    if constexpr (std::is_floating_point_v<V>)
        return nan<V>;
    else
        return all_nan<V>();
}

}  // namespace detail

/// The value of the track at time t (see the header comment for the three interpolations and the held
/// ends). Degenerate input: an empty track (count 0) or NaN t has no answer: all-NaN; one key gives
/// its value at every t; equal consecutive times make a jump (the later key from that time on).
/// Preconditions (ROTA_ASSERT; with assertions off the results below): non-null arrays when count >
/// 0 (all-NaN), times non-decreasing around t (the binary search finds some interval, and a
/// decreasing one gives its first key's value), unit quaternion keys for linear (slerp's check).
/// O(log count), no allocation.
template <class V>
[[nodiscard]] ROTA_FUNC V sample(const track<V>& tr, typename track<V>::scalar_type t) noexcept {
    using T = typename track<V>::scalar_type;
    ROTA_ASSERT(tr.count == 0 || (tr.times != nullptr && tr.values != nullptr), "rota::sample: null track arrays");
    if (tr.count == 0 || tr.times == nullptr || tr.values == nullptr || detail::is_nan(t))
        return detail::nan_value<V>();
    const bool cubic = tr.interpolation == track_interpolation::cubic_spline;
    const auto value = [&](std::size_t k) { return cubic ? tr.values[3 * k + 1] : tr.values[k]; };
    const std::size_t n = tr.count;
    if (!(t > tr.times[0])) return cubic ? detail::finish(value(0)) : value(0);
    if (!(t < tr.times[n - 1])) return cubic ? detail::finish(value(n - 1)) : value(n - 1);
    // The last key at or before t: t_k <= t < t_{k+1}, by bisection on [0, n - 1) (t_0 < t < t_{n-1}
    // here; written out rather than std::upper_bound so that device code can call it).
    std::size_t k = 0, past = n - 1;  // t_k <= t < t_past
    while (past - k > 1) {
        const std::size_t mid = k + (past - k) / 2;
        if (tr.times[mid] <= t)
            k = mid;
        else
            past = mid;
    }
    const T t0 = tr.times[k], t1 = tr.times[k + 1], duration = t1 - t0;
    ROTA_ASSERT(t0 <= t1, "rota::sample: key times decrease or are NaN");
    if (!(duration > T(0))) return value(k);  // only for decreasing or NaN times
    const T s = (t - t0) / duration;
    switch (tr.interpolation) {
        case track_interpolation::step:
            return value(k);
        case track_interpolation::cubic_spline: {
            // glTF 2.0, appendix C: the cubic Hermite basis h00, h10, h01, h11 of s.
            const T s2 = s * s, s3 = s2 * s;
            const T h00 = T(2) * s3 - T(3) * s2 + T(1), h10 = s3 - T(2) * s2 + s;
            const T h01 = T(3) * s2 - T(2) * s3, h11 = s3 - s2;
            const V& v0 = tr.values[3 * k + 1];
            const V& b0 = tr.values[3 * k + 2];
            const V& a1 = tr.values[3 * k + 3];
            const V& v1 = tr.values[3 * k + 4];
            return detail::finish(h00 * v0 + (duration * h10) * b0 + h01 * v1 + (duration * h11) * a1);
        }
        case track_interpolation::linear:
        default:
            return detail::mix(value(k), value(k + 1), s);
    }
}

/// The Kochanek-Bartels tangents of key k of n keys (vectors or scalars), per unit time (see the
/// header comment; the end keys reuse their one interval). One key, or a zero total interval, gives
/// zero tangents. Precondition: k < n and non-null arrays (ROTA_ASSERT; with assertions off, zero
/// tangents).
template <class V, class T>
[[nodiscard]] ROTA_FUNC constexpr hermite_tangents<V> kochanek_bartels_tangents(const T* times, const V* values,
                                                                                std::size_t n, std::size_t k,
                                                                                tcb_parameters<T> p = {}) noexcept {
    ROTA_ASSERT(k < n && times != nullptr && values != nullptr, "rota::kochanek_bartels_tangents: no key k");
    if (!(k < n) || times == nullptr || values == nullptr || n < 2) return {};
    const std::size_t first = k > 0 ? k - 1 : k, last = k + 1 < n ? k + 1 : k;
    // d0, h0 end at key k and d1, h1 start there; an end key has one interval, used for both.
    const V d0 = values[first + 1] - values[first], d1 = values[last] - values[last - 1];
    const T h0 = times[first + 1] - times[first], h1 = times[last] - times[last - 1];
    if (!(h0 + h1 > T(0))) return {};
    const T scale = T(2) / (h0 + h1), one_t = T(1) - p.tension;
    const T in0 = scale * one_t * (T(1) + p.bias) * (T(1) - p.continuity) / T(2);
    const T in1 = scale * one_t * (T(1) - p.bias) * (T(1) + p.continuity) / T(2);
    const T out0 = scale * one_t * (T(1) + p.bias) * (T(1) + p.continuity) / T(2);
    const T out1 = scale * one_t * (T(1) - p.bias) * (T(1) - p.continuity) / T(2);
    return {in0 * d0 + in1 * d1, out0 * d0 + out1 * d1};
}

/// The same for rotations: the differences are rotation vectors (the short way, world frame), the
/// formulas give angular velocities w_in, w_out, and the tangents are 1/2 (w, 0) q_k for q_k as given
/// (see the header comment). Keys need not be unit; their signs do not matter.
template <class T>
[[nodiscard]] ROTA_FUNC hermite_tangents<quat<T>> kochanek_bartels_tangents(const T* times, const quat<T>* values,
                                                                            std::size_t n, std::size_t k,
                                                                            tcb_parameters<T> p = {}) noexcept {
    ROTA_ASSERT(k < n && times != nullptr && values != nullptr, "rota::kochanek_bartels_tangents: no key k");
    if (!(k < n) || times == nullptr || values == nullptr || n < 2) return {quat<T>{0, 0, 0, 0}, quat<T>{0, 0, 0, 0}};
    // The rotation vectors of the one or two intervals around k, as the running sums of a vector
    // track (0, d0, d0 + d1), whose differences the vector formula takes: the same d0 and d1.
    const std::size_t first = k > 0 ? k - 1 : k, last = k + 1 < n ? k + 1 : k;
    vec3<T> sums[3] = {};
    T window_times[3] = {};
    for (std::size_t i = first; i <= last; ++i) {
        window_times[i - first] = times[i];
        if (i > first) sums[i - first] = sums[i - first - 1] + to_rotvec(values[i] * conjugate(values[i - 1]));
    }
    const hermite_tangents<vec3<T>> w = kochanek_bartels_tangents(window_times, sums, last - first + 1, k - first, p);
    return {pure_quat(w.in * T(0.5)) * values[k], pure_quat(w.out * T(0.5)) * values[k]};
}

/// Catmull-Rom tangents: kochanek_bartels_tangents with tension = continuity = bias = 0, i.e.
/// (v_{k+1} - v_{k-1}) / (t_{k+1} - t_{k-1}) (for rotations: the angular velocity of the two
/// intervals' rotation vectors over their total time, as a quaternion derivative).
template <class V, class T>
[[nodiscard]] ROTA_FUNC hermite_tangents<V> catmull_rom_tangents(const T* times, const V* values, std::size_t n,
                                                                 std::size_t k) noexcept {
    return kochanek_bartels_tangents(times, values, n, k, tcb_parameters<T>{});
}

/// The glTF CUBICSPLINE values of a whole track: out[3k] = a_k, out[3k + 1] = v_k, out[3k + 2] = b_k
/// with Kochanek-Bartels tangents (Catmull-Rom by default), so that track{times, out, n,
/// cubic_spline} interpolates the keys smoothly. Rotation keys are first made hemisphere-consistent
/// (v_k = +-values[k], on the side of v_{k-1}), so that the component-wise Hermite takes the short way.
/// `out` holds 3 n values and must not overlap `values`. No allocation. Precondition: non-null arrays
/// when n > 0 (ROTA_ASSERT; with assertions off nothing is written).
template <class V, class T>
ROTA_FUNC void cubic_spline_keys(const T* times, const V* values, std::size_t n, V* out,
                                 tcb_parameters<T> p = {}) noexcept {
    ROTA_ASSERT(n == 0 || (times != nullptr && values != nullptr && out != nullptr),
                "rota::cubic_spline_keys: null array");
    if (n == 0 || times == nullptr || values == nullptr || out == nullptr) return;
    for (std::size_t k = 0; k < n; ++k) {
        V v = values[k];
        if constexpr (std::is_same_v<V, quat<T>>) {
            if (k > 0 && dot(out[3 * k - 2], v) < T(0)) v = -v;
        }
        out[3 * k + 1] = v;
    }
    // Tangents from the aligned values (those just written), three keys at a time.
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t first = k > 0 ? k - 1 : 0, last = k + 1 < n ? k + 1 : k;
        V window[3];
        T window_times[3];
        for (std::size_t i = first; i <= last; ++i) {
            window[i - first] = out[3 * i + 1];
            window_times[i - first] = times[i];
        }
        const hermite_tangents<V> h = kochanek_bartels_tangents(window_times, window, last - first + 1, k - first, p);
        out[3 * k] = h.in;
        out[3 * k + 2] = h.out;
    }
}

}  // namespace rota
