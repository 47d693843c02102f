// SPDX-License-Identifier: MIT
// rota/deform/global.hpp: Barr's global deformers, twist, taper and bend (and the bend's inverse),
// the lecture's bend about a fixed axis (pivot_bend) beside them,
// with exact Jacobians (lecture, "Shape Deformation": parametric deformation q = f(p) after A. H.
// Barr, "Global and Local Deformations of Solid Primitives", SIGGRAPH 1984). docs/deformers.md has
// every formula and the parameters of Blender's Simple Deform and Maya's nonlinear deformers side
// by side. What deformers share (normals, composition) is in deformer.hpp.
//
// Global deformers (twist, taper, bend) act along `axis` (x, y or z) through `origin`. Their
// parameters are Barr's: rates per unit length along the axis, the angle/scale profile evaluated
// at s = (p - origin) . axis, so it is 0 (twist, bend) or 1 (taper) at the origin. Blender's
// Simple Deform and Maya give the total angle (or factor) over the bounds instead:
// rate_from_total(total, lo, hi) converts, total_from_rate goes back, and ramp(s0, v0, s1, v1)
// builds the profile Maya's twist uses (startAngle at the low bound, endAngle at the high one).
// [lo, hi] limits the deformation along the axis, in the same coordinate s (relative to the
// origin, as Blender's limits, Maya's bounds and 3ds Max's limits are): outside it the profile
// is frozen at its end value and the rest of the shape continues rigidly (Barr's bend, Blender's
// limits). The default bounds are infinite.
//
// The axis frames are right-handed: twisting about z is an active rotation by +theta(s) about +z
// (x goes toward y), the transpose of the lecture's twist slide, which is written in the passive
// form (theta -> -theta). For axis x the cross-section is (y, z), for axis y it is (z, x).
//
// Degenerate parameters (each has a test):
//   - rate 0 (twist, bend), constant profile 0 / 1: exactly the identity, bit for bit.
//   - lo > hi: the bounds are swapped. lo == hi: the profile is frozen everywhere at its value at lo,
//     so the deformer is a rigid motion (twist, bend) or a uniform cross-section scale (taper).
//   - taper scale 0 at some s: the cross-section collapses onto the axis; det J = 0 and cof(J) = 0
//     there, so deform_normal gives the zero vector (the collapsed surface has no normal). A
//     negative scale mirrors the cross-section through the axis (det J = r^2 stays > 0).
//   - bend: material with 1 - rate * z_b <= 0 (at or beyond the centre of curvature, z_b the
//     coordinate toward the bend) folds through it; det J <= 0 there and deform_normal flips, as
//     the cofactor rule does wherever det J < 0. bend_radius(b) = 1 / rate tells where.
//   - NaN in any parameter or coordinate, an infinite coordinate, or an angle or scale factor that
//     is not finite gives all-NaN points and Jacobians (docs/design.md's bad-input policy: never a
//     silent partial result).
//   - an axis value outside x, y, z is treated as z.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "deformer.hpp"

namespace rota {

/// The axis a global deformer acts along (twist, taper) or bends (bend, pivot_bend); a value other
/// than x, y, z is treated as z.
enum class deform_axis : unsigned char { x = 0, y = 1, z = 2 };

// ---- profiles ---------------------------------------------------------------------------------------

/// f(s) = at_origin + slope * s, Barr's linear profile a0 + a1 z. The default profile of twist
/// (angle, {0, rate}) and taper (scale, {1, rate}).
template <class T>
struct linear_profile {
    /// The scalar type T.
    using value_type = T;
    /// f(0), the value at the origin (radians for an angle, a factor for a scale).
    T at_origin{0};
    /// df/ds, per unit length along the axis.
    T slope{0};

    /// at_origin + slope * s.
    [[nodiscard]] ROTA_FUNC constexpr T operator()(T s) const noexcept { return at_origin + slope * s; }
    /// slope, the same for every s.
    [[nodiscard]] ROTA_FUNC constexpr T derivative(T) const noexcept { return slope; }
};

/// Any profile from two callables: value(s) and its derivative(s) (used by the Jacobian; it is the
/// caller's job that it is the derivative). make_profile([](double s) { return s * s; },
///                                                      [](double s) { return 2 * s; }).
template <class Value, class Derivative>
struct function_profile {
    /// The value callable, f(s).
    Value f;
    /// The derivative callable, f'(s).
    Derivative df;

    ROTA_EXEC_CHECK_DISABLE
    template <class T>
    /// f(s), converted to T.
    [[nodiscard]] ROTA_FUNC constexpr T operator()(T s) const noexcept {
        return static_cast<T>(f(s));
    }
    ROTA_EXEC_CHECK_DISABLE
    template <class T>
    /// f'(s) (df(s)), converted to T.
    [[nodiscard]] ROTA_FUNC constexpr T derivative(T s) const noexcept {
        return static_cast<T>(df(s));
    }
};

/// A function_profile from a value callable and its derivative (the derivative is not checked).
template <class Value, class Derivative>
[[nodiscard]] ROTA_FUNC constexpr function_profile<Value, Derivative> make_profile(Value value,
                                                                                   Derivative derivative) noexcept {
    return {value, derivative};
}

/// The linear profile through (s0, v0) and (s1, v1): Maya's twist (startAngle at lowBound, endAngle
/// at highBound) and flare, and rota-deform's --twist / --taper (0 or 1 at the lower bound).
/// s0 == s1 gives the constant v0; a non-finite s0 or s1 gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr linear_profile<T> ramp(T s0, T v0, T s1, T v1) noexcept {
    const T slope = detail::exactly_equal(s1, s0) ? T(0) : (v1 - v0) / (s1 - s0);
    return {v0 - slope * s0, slope};
}

/// Blender-style total (angle or factor over [lo, hi]) to Barr-style rate per unit length:
/// total / (hi - lo) (MOD_simpledeform.cc: factor / (hi - lo)). An empty or unbounded range gives 0.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T rate_from_total(T total, T lo, T hi) noexcept {
    const T length = hi > lo ? hi - lo : lo - hi;
    return detail::exactly_equal(length, T(0)) ? T(0) * total : total / length;
}
/// The inverse: rate * |hi - lo|.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T total_from_rate(T rate, T lo, T hi) noexcept {
    return rate * (hi > lo ? hi - lo : lo - hi);
}

namespace detail {

[[nodiscard]] ROTA_FUNC constexpr std::size_t deform_axis_index(deform_axis a) noexcept {
    return a == deform_axis::x ? 0 : (a == deform_axis::y ? 1 : 2);
}

/// A signed permutation of the coordinates: local[k] = sign[k] * world[index[k]]. Exact (no
/// products with 0, so infinities do not turn into NaN in other coordinates).
template <class T>
struct deform_frame {
    std::size_t index[3];
    T sign[3];

    [[nodiscard]] ROTA_FUNC constexpr vec3<T> to_local(const vec3<T>& w) const noexcept {
        return {sign[0] * w[index[0]], sign[1] * w[index[1]], sign[2] * w[index[2]]};
    }
    [[nodiscard]] ROTA_FUNC constexpr vec3<T> to_world(const vec3<T>& l) const noexcept {
        vec3<T> w{};
        for (std::size_t k = 0; k < 3; ++k) w[index[k]] = sign[k] * l[k];
        return w;
    }
    /// Q^T J Q for the permutation matrix Q of this frame.
    [[nodiscard]] ROTA_FUNC constexpr mat3<T> to_world(const mat3<T>& j) const noexcept {
        mat3<T> w{};
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 3; ++c) w(index[r], index[c]) = sign[r] * sign[c] * j(r, c);
        return w;
    }
};

/// (u, v, s): s along the axis, (u, v, s) right-handed: z -> (x, y, z), x -> (y, z, x), y -> (z, x, y).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_frame<T> cross_section_frame(deform_axis a) noexcept {
    const std::size_t s = deform_axis_index(a);
    return {{(s + 1) % 3, (s + 2) % 3, s}, {T(1), T(1), T(1)}};
}

/// Barr's bend coordinates (x_b, y_b, z_b) = (rotation axis, length axis, toward axis): the bend
/// turns y_b toward z_b about x_b = y_b x z_b. `toward` equal to `length` means the next axis.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_frame<T> bend_frame(deform_axis length, deform_axis toward) noexcept {
    const std::size_t l = deform_axis_index(length);
    std::size_t b = deform_axis_index(toward);
    if (b == l) b = (l + 1) % 3;
    if (b == (l + 1) % 3) return {{(l + 2) % 3, l, b}, {T(1), T(1), T(1)}};  // e_l x e_(l+1) = +e_(l+2)
    return {{(l + 1) % 3, l, b}, {T(-1), T(1), T(1)}};                       // e_l x e_(l+2) = -e_(l+1)
}

/// The bounds [lo, hi] in order; NaN in either makes both NaN.
template <class T>
struct deform_span {
    T lo, hi;

    [[nodiscard]] ROTA_FUNC constexpr T clamp(T s) const noexcept { return is_nan(lo) ? lo : rota::clamp(s, lo, hi); }
    /// True where the profile varies (the derivative counts): inside a non-empty range, ends included.
    [[nodiscard]] ROTA_FUNC constexpr bool inside(T s) const noexcept { return lo < hi && lo <= s && s <= hi; }
};
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_span<T> make_deform_span(T lo, T hi) noexcept {
    if (is_nan(lo) || is_nan(hi)) return {nan<T>, nan<T>};
    return lo > hi ? deform_span<T>{hi, lo} : deform_span<T>{lo, hi};
}

/// atan(x) / x, 1 at 0 (the series 1 - x^2/3 where its next term x^4/5 is below an ulp).
template <class T>
[[nodiscard]] ROTA_FUNC T deform_atanc(T x) noexcept {
    const T x2 = x * x;
    if (x2 < epsilon<T>) return T(1) - x2 / T(3);
    return std::atan(x) / x;
}

}  // namespace detail

// ---- Barr's global deformers --------------------------------------------------------------------------

/// Twist about the axis: the cross-section at s turns by theta(s) (Barr 1984, section 3.2):
///   (u, v) -> (u cos t - v sin t, u sin t + v cos t),  t = angle(clamp(s, lo, hi)),  s unchanged.
/// J = [[C, -S, -(u S + v C) t'], [S, C, (u C - v S) t'], [0, 0, 1]] with t' = angle.derivative(s)
/// inside the bounds and 0 outside; det J = 1 (volume preserving). The axis coordinate is kept
/// exactly and the distance to the axis up to rounding.
template <class T, class Profile = linear_profile<T>>
struct twist {
    /// The scalar type T.
    using value_type = T;
    Profile angle = Profile{T(0), T(0)};  ///< radians, as a function of s; linear: {0, rate}
    /// The twist axis (x, y or z), through `origin`.
    deform_axis axis = deform_axis::z;
    /// A point on the axis; s = (p - origin) . axis is measured from it.
    vec3<T> origin{};
    /// \name Bounds
    ///@{

    /// [lo, hi] along the axis, in s (swapped if lo > hi); outside, the angle is frozen at its end value.
    T lo = -detail::infinity<T>;
    T hi = detail::infinity<T>;
    ///@}

    /// The twisted point p (all-NaN for a non-finite coordinate or angle).
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const vec3<T> l = frame.to_local(p - origin);
        const T theta = static_cast<T>(angle(detail::make_deform_span(lo, hi).clamp(l.z)));
        if (!is_finite(l) || !detail::is_finite(theta)) return detail::all_nan<vec3<T>>();
        const T sh = std::sin(theta / 2), s = std::sin(theta);
        const T c1 = -2 * sh * sh;  // cos - 1 without cancellation
        return p + frame.to_world(vec3<T>{l.x * c1 - l.y * s, l.x * s + l.y * c1, T(0)});
    }

    /// The Jacobian of apply at p (all-NaN where apply gives NaN); det J = 1.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const auto range = detail::make_deform_span(lo, hi);
        const vec3<T> l = frame.to_local(p - origin);
        const T s_hat = range.clamp(l.z);
        const T theta = static_cast<T>(angle(s_hat));
        if (!is_finite(l) || !detail::is_finite(theta)) return detail::all_nan<mat3<T>>();
        const T rate = range.inside(l.z) ? static_cast<T>(angle.derivative(s_hat)) : T(0);
        const T c = std::cos(theta), s = std::sin(theta);
        return frame.to_world(mat3<T>::from_rows({c, -s, -(l.x * s + l.y * c) * rate},
                                                 {s, c, (l.x * c - l.y * s) * rate}, {T(0), T(0), T(1)}));
    }
};

/// Taper: the cross-section at s is scaled by r(s) about the axis (Barr 1984, section 3.1):
///   (u, v) -> r (u, v),  r = scale(clamp(s, lo, hi)),  s unchanged.
/// J = [[r, 0, r' u], [0, r, r' v], [0, 0, 1]], det J = r^2. The axis coordinate is kept exactly and
/// the angle around the axis up to rounding (for r > 0).
template <class T, class Profile = linear_profile<T>>
struct taper {
    /// The scalar type T.
    using value_type = T;
    Profile scale = Profile{T(1), T(0)};  ///< a factor, as a function of s; linear: {1, rate}
    /// The taper axis (x, y or z), through `origin`.
    deform_axis axis = deform_axis::z;
    /// A point on the axis; s = (p - origin) . axis is measured from it.
    vec3<T> origin{};
    /// \name Bounds
    ///@{

    /// [lo, hi] along the axis, in s (swapped if lo > hi); outside, the scale is frozen at its end value.
    T lo = -detail::infinity<T>;
    T hi = detail::infinity<T>;
    ///@}

    /// The tapered point p (all-NaN for a non-finite coordinate or a NaN scale).
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const vec3<T> l = frame.to_local(p - origin);
        const T r1 = static_cast<T>(scale(detail::make_deform_span(lo, hi).clamp(l.z))) - T(1);
        if (!is_finite(l) || detail::is_nan(r1)) return detail::all_nan<vec3<T>>();
        return p + frame.to_world(vec3<T>{l.x * r1, l.y * r1, T(0)});
    }

    /// The Jacobian of apply at p (all-NaN where apply gives NaN); det J = r^2.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const auto range = detail::make_deform_span(lo, hi);
        const vec3<T> l = frame.to_local(p - origin);
        const T s_hat = range.clamp(l.z);
        const T r = static_cast<T>(scale(s_hat));
        if (!is_finite(l) || detail::is_nan(r)) return detail::all_nan<mat3<T>>();
        const T rate = range.inside(l.z) ? static_cast<T>(scale.derivative(s_hat)) : T(0);
        return frame.to_world(mat3<T>::from_rows({r, T(0), rate * l.x}, {T(0), r, rate * l.y}, {T(0), T(0), T(1)}));
    }
};

namespace detail {
/// A point p in the bend coordinates of d, a bend or a pivot_bend (both have axis, toward, origin,
/// lo and hi): the frame, the bounds in order, the local point l and its clamped length coordinate;
/// for their Jacobians. Always inline: as a call, g++ -march=x86-64-v3 fused other products into
/// FMAs (other last bits), as it does for apply even inline.
template <class T>
struct bend_local {
    deform_frame<T> frame;
    deform_span<T> range;
    vec3<T> l;
    T y_hat;  ///< range.clamp(l.y)

    /// False where the deformers give all-NaN: a non-finite coordinate or bend angle theta.
    [[nodiscard]] ROTA_KERNEL bool finite(T theta) const noexcept { return is_finite(l) && is_finite(theta); }
};
template <class T, class D>
[[nodiscard]] ROTA_KERNEL bend_local<T> to_bend_local(const D& d, const vec3<T>& p) noexcept {
    const deform_frame<T> frame = bend_frame<T>(d.axis, d.toward);
    const deform_span<T> range = make_deform_span(d.lo, d.hi);
    const vec3<T> l = frame.to_local(p - d.origin);
    return {frame, range, l, range.clamp(l.y)};
}

}  // namespace detail

/// Barr's global linear bend (Barr 1984, section 3.3), with the length axis `axis`, bending toward
/// `toward` (the bend turns the axis toward it about axis x toward; `toward` == `axis` means the
/// next axis: z -> x, x -> y, y -> z). In Barr's coordinates (x_b, y_b, z_b) = (rotation axis,
/// length, toward), relative to the origin (Barr's bend centre y0 and the neutral line z_b = 0):
///   y^ = clamp(y_b, lo, hi), theta = rate y^, C = cos theta, S = sin theta, e = y_b - y^
///   Y = y^ sinc(theta) - S z_b + C e                     (= -S (z_b - 1/rate) + C e)
///   Z = y^ sin(theta/2) sinc(theta/2) + C z_b + S e     (= C (z_b - 1/rate) + 1/rate + S e)
///   x_b unchanged.
/// The sinc form has no 1/rate: it keeps full precision as rate -> 0 and is the identity at 0
/// (Barr's form loses ~|z|/rate ulps; Blender fixed the same in MOD_simpledeform.cc, #85470).
/// J = [[1, 0, 0], [0, C f, -S], [0, S f, C]] with f = 1 - rate z_b inside the bounds and 1 outside;
/// det J = f. The centre of curvature is at z_b = 1 / rate (bend_radius); material beyond it folds.
template <class T>
struct bend {
    /// The scalar type T.
    using value_type = T;
    T rate{0};  ///< radians per unit length along the axis (the curvature of the neutral line)
    /// The length axis y_b (x, y or z).
    deform_axis axis = deform_axis::z;
    /// The axis z_b the length axis bends toward; equal to `axis` means the next axis (z -> x, x -> y, y -> z).
    deform_axis toward = deform_axis::x;
    /// The bend centre: s = 0 of the length axis and the neutral line z_b = 0 pass through it.
    vec3<T> origin{};
    /// \name Bounds
    ///@{

    /// [lo, hi] along the length axis, in y_b (swapped if lo > hi); beyond, the shape continues rigidly.
    T lo = -detail::infinity<T>;
    T hi = detail::infinity<T>;
    ///@}

    /// The bent point p (all-NaN for a non-finite coordinate or angle rate * y^).
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        // Not through to_bend_local: g++ -march=x86-64-v3 then fuses other products into FMAs.
        const auto frame = detail::bend_frame<T>(axis, toward);
        const vec3<T> l = frame.to_local(p - origin);
        const T y_hat = detail::make_deform_span(lo, hi).clamp(l.y);
        const T e = l.y - y_hat;
        const T theta = rate * y_hat;
        if (!is_finite(l) || !detail::is_finite(theta)) return detail::all_nan<vec3<T>>();
        const T sh = std::sin(theta / 2), s = std::sin(theta);
        const T c1 = -2 * sh * sh;  // cos - 1 without cancellation
        const T dy = y_hat * (sinc(theta) - T(1)) - s * l.z + c1 * e;
        const T dz = y_hat * sh * sinc(theta / 2) + c1 * l.z + s * e;
        return p + frame.to_world(vec3<T>{T(0), dy, dz});
    }

    /// The Jacobian of apply at p (all-NaN where apply gives NaN); det J = f = 1 - rate z_b inside the bounds.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const detail::bend_local<T> b = detail::to_bend_local(*this, p);
        const T theta = rate * b.y_hat;
        if (!b.finite(theta)) return detail::all_nan<mat3<T>>();
        const T c = std::cos(theta), s = std::sin(theta);
        const T f = b.range.inside(b.l.y) ? T(1) - rate * b.l.z : T(1);
        return b.frame.to_world(mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), c * f, -s}, {T(0), s * f, c}));
    }
};

/// The radius of curvature 1 / rate of a bend's neutral line (+-infinity at rate 0): det J = 0 at
/// z_b = 1 / rate, and the material beyond folds.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T bend_radius(const bend<T>& b) noexcept {
    return detail::exactly_equal(b.rate, T(0)) ? detail::infinity<T> : T(1) / b.rate;
}

/// The inverse of a bend (Barr 1984, solved for the undeformed point, in a form without 1/rate): with a = rate Y,
/// b = 1 - rate Z, the angle about the centre of curvature is atan2(a, b); inside the bend
///   y_b = (Y / b) deform_atanc(a / b)   (= atan2(a, b) / rate when b <= 0)
///   z_b = (2 Z - rate (Y^2 + Z^2)) / (1 + hypot(a, b))     (= (1 - hypot(a, b)) / rate)
/// and beyond the ends the rigid continuation is undone. Exact (to rounding) on the image of the
/// fold-free part (1 - rate z_b > 0) when the bend angles rate*lo, rate*hi lie in (-pi, pi] and the
/// straight continuations do not overlap the bent part, i.e. where the bend is one-to-one;
/// elsewhere it returns one of the preimages. Its Jacobian is J(preimage)^-1 (infinite at the
/// centre of curvature). rate 0: exactly the identity.
template <class T>
struct bend_inverse {
    /// The scalar type T.
    using value_type = T;
    /// The bend this inverts.
    bend<T> forward{};

    /// The preimage of q under `forward` (one of the preimages where the bend is not one-to-one);
    /// q itself, exactly, at rate 0.
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& q) const noexcept {
        if (detail::exactly_equal(forward.rate, T(0))) return q;
        const auto frame = detail::bend_frame<T>(forward.axis, forward.toward);
        const vec3<T> l = frame.to_local(q - forward.origin);
        const vec3<T> local = unbend(l);
        return q + frame.to_world(vec3<T>{T(0), local.y - l.y, local.z - l.z});
    }

    /// The Jacobian of apply at q, J(preimage)^-1 of the forward bend (infinite at the centre of curvature).
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& q) const noexcept {
        const auto frame = detail::bend_frame<T>(forward.axis, forward.toward);
        const auto range = detail::make_deform_span(forward.lo, forward.hi);
        const T k = forward.rate;
        const vec3<T> l = detail::exactly_equal(k, T(0)) ? frame.to_local(q - forward.origin)
                                                         : unbend(frame.to_local(q - forward.origin));
        const T theta = k * range.clamp(l.y);
        const T c = std::cos(theta), s = std::sin(theta);
        const T f = range.inside(l.y) ? T(1) - k * l.z : T(1);
        return frame.to_world(mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), c / f, s / f}, {T(0), -s, c}));
    }

private:
    // The preimage in Barr's local coordinates (rate != 0).
    [[nodiscard]] ROTA_FUNC vec3<T> unbend(const vec3<T>& l) const noexcept {
        const T k = forward.rate;
        const auto range = detail::make_deform_span(forward.lo, forward.hi);
        const T a = k * l.y, b = T(1) - k * l.z;
        const T theta = std::atan2(a, b);
        const T t_lo = k * range.lo, t_hi = k * range.hi;
        const T t_min = t_lo < t_hi ? t_lo : t_hi, t_max = t_lo < t_hi ? t_hi : t_lo;
        if (detail::is_nan(range.lo)) return {detail::nan<T>, detail::nan<T>, detail::nan<T>};
        if (t_min <= theta && theta <= t_max) {
            const T y = b > T(0) ? (l.y / b) * detail::deform_atanc(a / b) : theta / k;
            const T z = (2 * l.z - k * (l.y * l.y + l.z * l.z)) / (T(1) + std::hypot(a, b));
            return {l.x, y, z};
        }
        // Beyond an end: undo the rigid continuation from the end point y_end (its image is
        // (y_end sinc t, y_end sin(t/2) sinc(t/2)), its tangent (cos t, sin t)).
        const T y_end = (theta > t_max) == (k > T(0)) ? range.hi : range.lo;
        const T t = k * y_end;
        const T c = std::cos(t), s = std::sin(t);
        const T dy = l.y - y_end * sinc(t), dz = l.z - y_end * std::sin(t / 2) * sinc(t / 2);
        return {l.x, y_end + (c * dy + s * dz), -s * dy + c * dz};
    }
};

/// The inverse of a bend, a bend_inverse holding it.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bend_inverse<T> inverse(const bend<T>& b) noexcept {
    return {b};
}
/// The inverse of a bend_inverse: the bend it holds.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bend<T> inverse(const bend_inverse<T>& b) noexcept {
    return b.forward;
}

/// The lecture's bend (docs/lecture.md, section 10; docs/deformers.md, "pivot_bend"): every point
/// turns about one fixed line, the rotation axis x_b through the origin, by theta(y_b), the angle
/// profile at its coordinate along the length axis. In the bend coordinates of `bend`
/// (x_b, y_b, z_b) = (rotation axis, length, toward), relative to the origin:
///   y^ = clamp(y_b, lo, hi), theta = angle(y^), C = cos theta, S = sin theta
///   Y = C y_b - S z_b,   Z = S y_b + C z_b,   x_b unchanged.
/// J = [[1, 0, 0], [0, C - Z t', -S], [0, S + Y t', C]] with t' = angle.derivative(y^) inside the
/// bounds and 0 outside; det J = 1 - t' z_b. Unlike Barr's bend it does not keep lengths along the
/// neutral line z_b = 0: with theta = k y_b that line becomes the spiral (y cos ky, y sin ky), not a
/// circle of radius 1/k (docs/deformers.md compares the two).
/// Outside the bounds the angle is frozen: the rest of the shape turns rigidly about the axis.
/// rate 0 (a zero profile) is exactly the identity; det J <= 0 where t' z_b >= 1 (the material
/// folds, deform_normal flips); NaN in or out as for the other global deformers.
template <class T, class Profile = linear_profile<T>>
struct pivot_bend {
    /// The scalar type T.
    using value_type = T;
    Profile angle = Profile{T(0), T(0)};  ///< radians, as a function of y_b; linear: {0, rate}
    /// The length axis y_b (x, y or z).
    deform_axis axis = deform_axis::z;
    /// The axis z_b the length axis turns toward; equal to `axis` means the next axis (z -> x, x -> y, y -> z).
    deform_axis toward = deform_axis::x;
    /// The origin of the bend coordinates (x_b, y_b, z_b); the rotation axis x_b passes through it.
    vec3<T> origin{};
    /// \name Bounds
    ///@{

    /// [lo, hi] along the length axis, in y_b (swapped if lo > hi); beyond, the angle is frozen.
    T lo = -detail::infinity<T>;
    T hi = detail::infinity<T>;
    ///@}

    /// The bent point p (all-NaN for a non-finite coordinate or angle).
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        // Not through to_bend_local: g++ -march=x86-64-v3 then fuses other products into FMAs.
        const auto frame = detail::bend_frame<T>(axis, toward);
        const vec3<T> l = frame.to_local(p - origin);
        const T theta = static_cast<T>(angle(detail::make_deform_span(lo, hi).clamp(l.y)));
        if (!is_finite(l) || !detail::is_finite(theta)) return detail::all_nan<vec3<T>>();
        const T sh = std::sin(theta / 2), s = std::sin(theta);
        const T c1 = -2 * sh * sh;  // cos - 1 without cancellation
        return p + frame.to_world(vec3<T>{T(0), c1 * l.y - s * l.z, s * l.y + c1 * l.z});
    }

    /// The Jacobian of apply at p (all-NaN where apply gives NaN); det J = 1 - t' z_b.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const detail::bend_local<T> b = detail::to_bend_local(*this, p);
        const T theta = static_cast<T>(angle(b.y_hat));
        if (!b.finite(theta)) return detail::all_nan<mat3<T>>();
        const T rate = b.range.inside(b.l.y) ? static_cast<T>(angle.derivative(b.y_hat)) : T(0);
        const T c = std::cos(theta), s = std::sin(theta);
        const T y = c * b.l.y - s * b.l.z, z = s * b.l.y + c * b.l.z;
        return b.frame.to_world(
            mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), c - z * rate, -s}, {T(0), s + y * rate, c}));
    }
};

}  // namespace rota
