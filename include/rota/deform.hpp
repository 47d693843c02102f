// SPDX-License-Identifier: MIT
// rota/deform.hpp: space deformations with exact Jacobians: Barr's taper, twist and bend (global),
// Gaussian-weighted translation, rotation and scale (local), their chains, and the lecture's
// interactive drag deformer (a mouse drag turned into the local translation through camera.hpp).
//
// The lecture's "Shape Deformation" slides: parametric deformation q = f(p) after A. H. Barr,
// "Global and Local Deformations of Solid Primitives", SIGGRAPH 1984, and the local deformer
// q = p + w(p) t, w(p) = exp(-|p - c|^2 / sigma^2). docs/deformers.md has every formula, the
// parameters of Blender's Simple Deform and Maya's nonlinear deformers side by side, and the CLI.
//
// Every deformer is a small aggregate with three members:
//   apply(p)      the deformed point q = f(p);
//   jacobian(p)   J = df/dp (a mat3, column-major like everything in rota);
//   value_type    its scalar type.
// Tangent vectors follow J; normals follow Barr's rule n' = cof(J) n = det(J) J^-T n
// (deform_normal), which needs no inverse and stays defined where det J = 0. `then(a, b)` and
// `chain(a, b, ...)` compose deformers (a first): points go through each, Jacobians multiply.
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
//   - local deformers: sigma <= 0 gives weight 0 (the identity); sigma = +inf gives weight 1
//     (a rigid translation / rotation / scale); a zero rotation axis gives the identity.
//   - NaN in any parameter or coordinate gives NaN points and Jacobians (never a silent partial
//     result); infinite coordinates give non-finite results.
//   - an axis value outside x, y, z is treated as z.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "camera.hpp"
#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

// The axis a global deformer acts along.
enum class deform_axis : unsigned char { x = 0, y = 1, z = 2 };

// A point and the Jacobian of the deformation there (apply_with_jacobian).
template <class T>
struct deformed_point {
    vec3<T> point{};
    mat3<T> jacobian{};
};

// Barr's normal rule: n' = cof(J) n, normalised (cof(J) = det(J) J^-T; Barr 1984, section 2).
// Defined through det J = 0 while J has rank 2; where det J < 0 the normal flips with the
// orientation. Rank < 2 (a collapsed surface) gives the zero vector; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> deform_normal(const mat3<T>& jacobian, const vec3<T>& normal) noexcept {
    return normalize(cofactor(jacobian) * normal);
}

// The same for a deformer d at the undeformed point p with normal n.
template <class D, class T>
[[nodiscard]] ROTA_FUNC vec3<T> deform_normal(const D& d, const vec3<T>& p, const vec3<T>& n) noexcept {
    return deform_normal(d.jacobian(p), n);
}

// ---- profiles ---------------------------------------------------------------------------------------

// f(s) = at_origin + slope * s, Barr's linear profile a0 + a1 z. The default profile of twist
// (angle, {0, rate}) and taper (scale, {1, rate}).
template <class T>
struct linear_profile {
    using value_type = T;
    T at_origin{0};
    T slope{0};

    [[nodiscard]] ROTA_FUNC constexpr T operator()(T s) const noexcept { return at_origin + slope * s; }
    [[nodiscard]] ROTA_FUNC constexpr T derivative(T) const noexcept { return slope; }
};

// Any profile from two callables: value(s) and its derivative(s) (used by the Jacobian; it is the
// caller's job that it is the derivative). make_profile([](double s) { return s * s; },
//                                                      [](double s) { return 2 * s; }).
template <class Value, class Derivative>
struct function_profile {
    Value f;
    Derivative df;

    template <class T>
    [[nodiscard]] ROTA_FUNC constexpr T operator()(T s) const noexcept {
        return static_cast<T>(f(s));
    }
    template <class T>
    [[nodiscard]] ROTA_FUNC constexpr T derivative(T s) const noexcept {
        return static_cast<T>(df(s));
    }
};

template <class Value, class Derivative>
[[nodiscard]] ROTA_FUNC constexpr function_profile<Value, Derivative> make_profile(Value value,
                                                                                   Derivative derivative) noexcept {
    return {value, derivative};
}

// The linear profile through (s0, v0) and (s1, v1): Maya's twist (startAngle at lowBound, endAngle
// at highBound) and flare, and rota-deform's --twist / --taper (0 or 1 at the lower bound).
// s0 == s1 gives the constant v0; a non-finite s0 or s1 gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr linear_profile<T> ramp(T s0, T v0, T s1, T v1) noexcept {
    const T slope = s1 == s0 ? T(0) : (v1 - v0) / (s1 - s0);
    return {v0 - slope * s0, slope};
}

// Blender-style total (angle or factor over [lo, hi]) to Barr-style rate per unit length:
// total / (hi - lo) (MOD_simpledeform.cc: factor / (hi - lo)). An empty or unbounded range gives 0.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T rate_from_total(T total, T lo, T hi) noexcept {
    const T length = hi > lo ? hi - lo : lo - hi;
    return length == T(0) ? T(0) * total : total / length;
}
// The inverse: rate * |hi - lo|.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T total_from_rate(T rate, T lo, T hi) noexcept {
    return rate * (hi > lo ? hi - lo : lo - hi);
}

namespace detail {

template <class T>
inline constexpr T deform_nan = std::numeric_limits<T>::quiet_NaN();

[[nodiscard]] ROTA_FUNC constexpr std::size_t deform_axis_index(deform_axis a) noexcept {
    return a == deform_axis::x ? 0 : (a == deform_axis::y ? 1 : 2);
}

// A signed permutation of the coordinates: local[k] = sign[k] * world[index[k]]. Exact (no
// products with 0, so infinities do not turn into NaN in other coordinates).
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
    // Q^T J Q for the permutation matrix Q of this frame.
    [[nodiscard]] ROTA_FUNC constexpr mat3<T> to_world(const mat3<T>& j) const noexcept {
        mat3<T> w{};
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 3; ++c) w(index[r], index[c]) = sign[r] * sign[c] * j(r, c);
        return w;
    }
};

// (u, v, s): s along the axis, (u, v, s) right-handed: z -> (x, y, z), x -> (y, z, x), y -> (z, x, y).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_frame<T> cross_section_frame(deform_axis a) noexcept {
    const std::size_t s = deform_axis_index(a);
    return {{(s + 1) % 3, (s + 2) % 3, s}, {T(1), T(1), T(1)}};
}

// Barr's bend coordinates (x_b, y_b, z_b) = (rotation axis, length axis, toward axis): the bend
// turns y_b toward z_b about x_b = y_b x z_b. `toward` equal to `length` means the next axis.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_frame<T> bend_frame(deform_axis length, deform_axis toward) noexcept {
    const std::size_t l = deform_axis_index(length);
    std::size_t b = deform_axis_index(toward);
    if (b == l) b = (l + 1) % 3;
    if (b == (l + 1) % 3) return {{(l + 2) % 3, l, b}, {T(1), T(1), T(1)}};  // e_l x e_(l+1) = +e_(l+2)
    return {{(l + 1) % 3, l, b}, {T(-1), T(1), T(1)}};                       // e_l x e_(l+2) = -e_(l+1)
}

// The bounds [lo, hi] in order; NaN in either makes both NaN.
template <class T>
struct deform_span {
    T lo, hi;

    [[nodiscard]] ROTA_FUNC constexpr T clamp(T s) const noexcept { return lo != lo ? lo : rota::clamp(s, lo, hi); }
    // True where the profile varies (the derivative counts): inside a non-empty range, ends included.
    [[nodiscard]] ROTA_FUNC constexpr bool inside(T s) const noexcept { return lo < hi && lo <= s && s <= hi; }
};
template <class T>
[[nodiscard]] ROTA_FUNC constexpr deform_span<T> make_deform_span(T lo, T hi) noexcept {
    if (lo != lo || hi != hi) return {deform_nan<T>, deform_nan<T>};
    return lo > hi ? deform_span<T>{hi, lo} : deform_span<T>{lo, hi};
}

// atan(x) / x, 1 at 0 (the series 1 - x^2/3 where its next term x^4/5 is below an ulp).
template <class T>
[[nodiscard]] ROTA_FUNC T deform_atanc(T x) noexcept {
    const T x2 = x * x;
    if (x2 < epsilon<T>) return T(1) - x2 / T(3);
    return std::atan(x) / x;
}

}  // namespace detail

// ---- Barr's global deformers --------------------------------------------------------------------------

// Twist about the axis: the cross-section at s turns by theta(s) (Barr 1984, section 3.2):
//   (u, v) -> (u cos t - v sin t, u sin t + v cos t),  t = angle(clamp(s, lo, hi)),  s unchanged.
// J = [[C, -S, -(u S + v C) t'], [S, C, (u C - v S) t'], [0, 0, 1]] with t' = angle.derivative(s)
// inside the bounds and 0 outside; det J = 1 (volume preserving). The axis coordinate is kept
// exactly and the distance to the axis up to rounding.
template <class T, class Profile = linear_profile<T>>
struct twist {
    using value_type = T;
    Profile angle = Profile{T(0), T(0)};  // radians, as a function of s; linear: {0, rate}
    deform_axis axis = deform_axis::z;
    vec3<T> origin{};
    T lo = -std::numeric_limits<T>::infinity();
    T hi = std::numeric_limits<T>::infinity();

    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const vec3<T> l = frame.to_local(p - origin);
        const T theta = static_cast<T>(angle(detail::make_deform_span(lo, hi).clamp(l.z)));
        const T sh = std::sin(theta / 2), s = std::sin(theta);
        const T c1 = -2 * sh * sh;  // cos - 1 without cancellation
        return p + frame.to_world(vec3<T>{l.x * c1 - l.y * s, l.x * s + l.y * c1, T(0)});
    }

    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const auto range = detail::make_deform_span(lo, hi);
        const vec3<T> l = frame.to_local(p - origin);
        const T s_hat = range.clamp(l.z);
        const T theta = static_cast<T>(angle(s_hat));
        const T rate = range.inside(l.z) ? static_cast<T>(angle.derivative(s_hat)) : T(0);
        const T c = std::cos(theta), s = std::sin(theta);
        return frame.to_world(mat3<T>::from_rows({c, -s, -(l.x * s + l.y * c) * rate},
                                                 {s, c, (l.x * c - l.y * s) * rate}, {T(0), T(0), T(1)}));
    }
};

// Taper: the cross-section at s is scaled by r(s) about the axis (Barr 1984, section 3.1):
//   (u, v) -> r (u, v),  r = scale(clamp(s, lo, hi)),  s unchanged.
// J = [[r, 0, r' u], [0, r, r' v], [0, 0, 1]], det J = r^2. The axis coordinate is kept exactly and
// the angle around the axis up to rounding (for r > 0).
template <class T, class Profile = linear_profile<T>>
struct taper {
    using value_type = T;
    Profile scale = Profile{T(1), T(0)};  // a factor, as a function of s; linear: {1, rate}
    deform_axis axis = deform_axis::z;
    vec3<T> origin{};
    T lo = -std::numeric_limits<T>::infinity();
    T hi = std::numeric_limits<T>::infinity();

    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const vec3<T> l = frame.to_local(p - origin);
        const T r1 = static_cast<T>(scale(detail::make_deform_span(lo, hi).clamp(l.z))) - T(1);
        return p + frame.to_world(vec3<T>{l.x * r1, l.y * r1, T(0)});
    }

    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const auto frame = detail::cross_section_frame<T>(axis);
        const auto range = detail::make_deform_span(lo, hi);
        const vec3<T> l = frame.to_local(p - origin);
        const T s_hat = range.clamp(l.z);
        const T r = static_cast<T>(scale(s_hat));
        const T rate = range.inside(l.z) ? static_cast<T>(scale.derivative(s_hat)) : T(0);
        return frame.to_world(mat3<T>::from_rows({r, T(0), rate * l.x}, {T(0), r, rate * l.y}, {T(0), T(0), T(1)}));
    }
};

// Barr's global linear bend (Barr 1984, section 3.3), with the length axis `axis`, bending toward
// `toward` (the bend turns the axis toward it about axis x toward; `toward` == `axis` means the
// next axis: z -> x, x -> y, y -> z). In Barr's coordinates (x_b, y_b, z_b) = (rotation axis,
// length, toward), relative to the origin (Barr's bend centre y0 and the neutral line z_b = 0):
//   y^ = clamp(y_b, lo, hi), theta = rate y^, C = cos theta, S = sin theta, e = y_b - y^
//   Y = y^ sinc(theta) - S z_b + C e                     (= -S (z_b - 1/rate) + C e)
//   Z = y^ sin(theta/2) sinc(theta/2) + C z_b + S e     (= C (z_b - 1/rate) + 1/rate + S e)
//   x_b unchanged.
// The sinc form has no 1/rate: it keeps full precision as rate -> 0 and is the identity at 0
// (Barr's form loses ~|z|/rate ulps; Blender fixed the same in MOD_simpledeform.cc, #85470).
// J = [[1, 0, 0], [0, C f, -S], [0, S f, C]] with f = 1 - rate z_b inside the bounds and 1 outside;
// det J = f. The centre of curvature is at z_b = 1 / rate (bend_radius); material beyond it folds.
template <class T>
struct bend {
    using value_type = T;
    T rate{0};  // radians per unit length along the axis (the curvature of the neutral line)
    deform_axis axis = deform_axis::z;
    deform_axis toward = deform_axis::x;
    vec3<T> origin{};
    T lo = -std::numeric_limits<T>::infinity();
    T hi = std::numeric_limits<T>::infinity();

    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const auto frame = detail::bend_frame<T>(axis, toward);
        const vec3<T> l = frame.to_local(p - origin);
        const T y_hat = detail::make_deform_span(lo, hi).clamp(l.y);
        const T e = l.y - y_hat;
        const T theta = rate * y_hat;
        const T sh = std::sin(theta / 2), s = std::sin(theta);
        const T c1 = -2 * sh * sh;  // cos - 1 without cancellation
        const T dy = y_hat * (sinc(theta) - T(1)) - s * l.z + c1 * e;
        const T dz = y_hat * sh * sinc(theta / 2) + c1 * l.z + s * e;
        return p + frame.to_world(vec3<T>{l.x - l.x, dy, dz});  // l.x - l.x: 0, or NaN for a NaN origin
    }

    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const auto frame = detail::bend_frame<T>(axis, toward);
        const auto range = detail::make_deform_span(lo, hi);
        const vec3<T> l = frame.to_local(p - origin);
        const T theta = rate * range.clamp(l.y);
        const T c = std::cos(theta), s = std::sin(theta);
        const T f = range.inside(l.y) ? T(1) - rate * l.z : T(1);
        return frame.to_world(mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), c * f, -s}, {T(0), s * f, c}));
    }
};

// The radius of curvature 1 / rate of a bend's neutral line (+-infinity at rate 0): det J = 0 at
// z_b = 1 / rate, and the material beyond folds.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T bend_radius(const bend<T>& b) noexcept {
    return b.rate == T(0) ? std::numeric_limits<T>::infinity() : T(1) / b.rate;
}

// The inverse of a bend (geometry-formulas.md 1.3, in a form without 1/rate): with a = rate Y,
// b = 1 - rate Z, the angle about the centre of curvature is atan2(a, b); inside the bend
//   y_b = (Y / b) deform_atanc(a / b)   (= atan2(a, b) / rate when b <= 0)
//   z_b = (2 Z - rate (Y^2 + Z^2)) / (1 + hypot(a, b))     (= (1 - hypot(a, b)) / rate)
// and beyond the ends the rigid continuation is undone. Exact (to rounding) on the image of the
// fold-free part (1 - rate z_b > 0) when the bend angles rate*lo, rate*hi lie in (-pi, pi] and the
// straight continuations do not overlap the bent part, i.e. where the bend is one-to-one;
// elsewhere it returns one of the preimages. Its Jacobian is J(preimage)^-1 (infinite at the
// centre of curvature). rate 0: exactly the identity.
template <class T>
struct bend_inverse {
    using value_type = T;
    bend<T> forward{};

    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& q) const noexcept {
        if (forward.rate == T(0)) return q;
        const auto frame = detail::bend_frame<T>(forward.axis, forward.toward);
        const vec3<T> l = frame.to_local(q - forward.origin);
        const vec3<T> local = unbend(l);
        return q + frame.to_world(vec3<T>{T(0), local.y - l.y, local.z - l.z});
    }

    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& q) const noexcept {
        const auto frame = detail::bend_frame<T>(forward.axis, forward.toward);
        const auto range = detail::make_deform_span(forward.lo, forward.hi);
        const T k = forward.rate;
        const vec3<T> l = k == T(0) ? frame.to_local(q - forward.origin) : unbend(frame.to_local(q - forward.origin));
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
        if (range.lo != range.lo) return {detail::deform_nan<T>, detail::deform_nan<T>, detail::deform_nan<T>};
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

template <class T>
[[nodiscard]] ROTA_FUNC constexpr bend_inverse<T> inverse(const bend<T>& b) noexcept {
    return {b};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bend<T> inverse(const bend_inverse<T>& b) noexcept {
    return b.forward;
}

// An affine map M (last row ignored, as transform_point does) as a deformer: J = the 3x3 block.
template <class T>
struct affine_deformer {
    using value_type = T;
    mat4<T> matrix{};

    [[nodiscard]] ROTA_FUNC constexpr vec3<T> apply(const vec3<T>& p) const noexcept {
        return transform_point(matrix, p);
    }
    [[nodiscard]] ROTA_FUNC constexpr mat3<T> jacobian(const vec3<T>&) const noexcept { return to_mat3(matrix); }
};

// ---- local deformers ------------------------------------------------------------------------------------

// The weight w(p) of a local deformer as a function of d = |p - c| and its size sigma:
//   gaussian  exp(-d^2 / sigma^2)                      the lecture's formula; never exactly 0
//   smooth    (1 - d^2/sigma^2)^3 for d < sigma, else 0   C^2, exactly 0 outside the radius sigma
//   linear    1 - d/sigma for d < sigma, else 0          a cone; its gradient at d = 0 is taken as 0
//   constant  1 for d < sigma, else 0                    moves a ball rigidly: the surface tears at d = sigma
// (Blender's proportional-editing falloffs Smooth, Linear and Constant are the same shapes.)
enum class falloff : unsigned char { gaussian, smooth, linear, constant };

namespace detail {

template <class T>
struct weight_gradient {
    T w;
    vec3<T> grad;
};

// w(p) and its gradient for the offset v = p - c (sigma <= 0: 0; NaN sigma or offset: NaN).
template <class T>
[[nodiscard]] ROTA_FUNC weight_gradient<T> falloff_weight(falloff shape, T sigma, const vec3<T>& v) noexcept {
    const T d2 = dot(v, v);
    if (sigma != sigma || d2 != d2) return {deform_nan<T>, {deform_nan<T>, deform_nan<T>, deform_nan<T>}};
    if (sigma <= T(0)) return {T(0), {}};
    const T x2 = d2 / (sigma * sigma);
    switch (shape) {
        case falloff::smooth: {
            if (!(x2 < T(1))) return {T(0), {}};
            const T a = T(1) - x2;
            return {a * a * a, v * (T(-6) * a * a / (sigma * sigma))};
        }
        case falloff::linear: {
            const T d = std::sqrt(d2);
            if (!(d < sigma)) return {T(0), {}};
            return {T(1) - d / sigma, d > T(0) ? v * (T(-1) / (d * sigma)) : vec3<T>{}};
        }
        case falloff::constant:
            return {d2 < sigma * sigma ? T(1) : T(0), {}};
        case falloff::gaussian:
        default: {
            const T w = std::exp(-x2);
            return {w, v * (T(-2) * w / (sigma * sigma))};
        }
    }
}

}  // namespace detail

// The lecture's local translation q = p + w(p) t around `center` (w from `shape` and `sigma`).
// J = I + t grad(w)^T, det J = 1 + grad(w) . t; normals by cof(J) n = (1 + grad w . t) n - grad w (t . n).
// It folds over (det J <= 0 somewhere) unless |t| < fold_free_limit(*this).
template <class T>
struct local_translate {
    using value_type = T;
    vec3<T> center{};
    vec3<T> translation{};
    T sigma{1};
    falloff shape = falloff::gaussian;

    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept { return p + translation * weight(p); }
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        return mat3<T>::identity() + outer(translation, detail::falloff_weight(shape, sigma, p - center).grad);
    }
};

// The lecture's formula: q = p + exp(-|p - c|^2 / sigma^2) t.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr local_translate<T> gaussian_translate(const vec3<T>& center, const vec3<T>& t,
                                                                        T sigma) noexcept {
    return {center, t, sigma, falloff::gaussian};
}

// The supremum of |t| for which a local translation does not fold over: det J > 0 everywhere iff
// |t| max|grad w| < 1 (geometry-formulas.md 2.1). The map is then also one-to-one, because every
// point moves along the same direction t.
//   gaussian  sigma sqrt(e/2) ~ 1.1658 sigma   (max |grad w| = sqrt(2/e) / sigma at d = sigma/sqrt2)
//   smooth    sigma 25 sqrt5 / 96 ~ 0.5823 sigma (max |grad w| = 96 / (25 sqrt5 sigma) at d = sigma/sqrt5)
//   linear    sigma                          (|grad w| = 1/sigma inside the radius)
//   constant  +infinity: det J = 1 wherever J exists, but the map is discontinuous at d = sigma.
// sigma <= 0 (the identity) gives +infinity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T fold_free_limit(falloff shape, T sigma) noexcept {
    if (sigma != sigma) return sigma;
    if (sigma <= T(0) || shape == falloff::constant) return std::numeric_limits<T>::infinity();
    switch (shape) {
        case falloff::smooth:
            return sigma * (T(25) * std::sqrt(T(5)) / T(96));
        case falloff::linear:
            return sigma;
        case falloff::gaussian:
        default:
            return sigma * std::sqrt(T(0.5) * std::exp(T(1)));
    }
}
template <class T>
[[nodiscard]] ROTA_FUNC T fold_free_limit(const local_translate<T>& d) noexcept {
    return fold_free_limit(d.shape, d.sigma);
}
// |t| < fold_free_limit: det J > 0 everywhere (false for NaN).
template <class T>
[[nodiscard]] ROTA_FUNC bool is_fold_free(const local_translate<T>& d) noexcept {
    return length(d.translation) < fold_free_limit(d);
}

// The same deformer with |t| limited to `fraction` of the fold-free limit (0.99 by default): a drag
// never folds the surface over. Directions are kept; a NaN t or sigma is returned unchanged.
template <class T>
[[nodiscard]] ROTA_FUNC local_translate<T> clamp_fold_free(const local_translate<T>& d, T fraction = T(0.99)) noexcept {
    const T limit = fold_free_limit(d) * fraction;
    const T n = length(d.translation);
    local_translate<T> r = d;
    if (n > limit) r.translation = d.translation * (limit / n);
    return r;
}

// Local rotation: q = c + R(w(p) angle) (p - c), R about the unit direction of `axis` through
// `center` (right-handed; a zero axis gives the identity). With v = p - c, phi = w angle:
// J = R(phi) + angle (a x R(phi) v) grad(w)^T.
template <class T>
struct local_rotate {
    using value_type = T;
    vec3<T> center{};
    vec3<T> axis{T(0), T(0), T(1)};
    T angle{0};
    T sigma{1};
    falloff shape = falloff::gaussian;

    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> a = normalize(axis);
        const T phi = angle * weight(p);
        const T sh = std::sin(phi / 2);
        const vec3<T> av = cross(a, v);
        // (R - I) v = sin(phi) a x v + (1 - cos phi) a x (a x v)   (Rodrigues)
        return p + (av * std::sin(phi) + cross(a, av) * (2 * sh * sh));
    }
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> a = normalize(axis);
        const auto wg = detail::falloff_weight(shape, sigma, v);
        const T phi = angle * wg.w;
        const mat3<T> k = cross_matrix(a);
        const T sh = std::sin(phi / 2);
        const mat3<T> r = mat3<T>::identity() + k * std::sin(phi) + (k * k) * (2 * sh * sh);
        return r + outer(cross(a, r * v) * angle, wg.grad);
    }
};

// Local scale: q = c + (1 + w(p) (s - 1)) * (p - c), per axis. With v = p - c:
// J = diag(1 + w (s - 1)) + ((s - 1) * v) grad(w)^T.
template <class T>
struct local_scale {
    using value_type = T;
    vec3<T> center{};
    vec3<T> scale{T(1), T(1), T(1)};
    T sigma{1};
    falloff shape = falloff::gaussian;

    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        return p + (scale - vec3<T>{T(1), T(1), T(1)}) * (p - center) * weight(p);
    }
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> s1 = scale - vec3<T>{T(1), T(1), T(1)};
        const auto wg = detail::falloff_weight(shape, sigma, v);
        return mat3<T>::diagonal(vec3<T>{T(1), T(1), T(1)} + s1 * wg.w) + outer(s1 * v, wg.grad);
    }
};

// ---- the interactive drag deformer ---------------------------------------------------------------------

// The lecture's interactive deformer ("Deformers example cases": c a selected surface position,
// t_2D the mouse displacement while dragging, r the circle radius; for all positions p of the
// surface, q = p + w(p) t). It holds the rest state of one drag: the picked point, the radius, the
// camera and the pixel where the button went down. Every mouse move recomputes
//   t = drag_to_world(view, projection, viewport, center, pressed, mouse)
// (camera.hpp: the displacement in the plane through c parallel to the screen that keeps c under the
// cursor) and the deformer to apply to the REST positions, so the shape depends only on the current
// mouse position, never on the path the mouse took (applying increments would drift):
//   const auto drag = begin_drag(c, r, view, proj, viewport, mouse_down);
//   on every move:  deform_from(rest_mesh, mesh, drag.at(mouse));   // interop/openmesh.hpp
// radius is sigma of the falloff, in world units (drag_radius_from_pixels converts a circle drawn on
// the screen); fold_free limits |t| with clamp_fold_free. A degenerate camera (zero-size viewport,
// singular projection, NaN) makes drag_to_world NaN: displacement() returns it, and at() returns the
// identity (t = 0) instead, so one bad frame never destroys a mesh.
template <class T>
struct drag_deformer {
    using value_type = T;
    vec3<T> center{};
    T radius{1};
    falloff shape = falloff::gaussian;
    mat4<T> view{};
    mat4<T> projection{};
    vec4<T> viewport{T(0), T(0), T(1), T(1)};  // (x, y, w, h), pixels, y down (camera.hpp)
    vec2<T> pressed{};
    bool fold_free = false;

    // The world displacement for the mouse at `mouse` (y down).
    [[nodiscard]] ROTA_FUNC vec3<T> displacement(const vec2<T>& mouse) const noexcept {
        return drag_to_world(view, projection, viewport, center, pressed, mouse);
    }
    // The deformer for the mouse at `mouse`, to be applied to the rest positions.
    [[nodiscard]] ROTA_FUNC local_translate<T> at(const vec2<T>& mouse) const noexcept {
        const vec3<T> t = displacement(mouse);
        const local_translate<T> d{center, is_finite(t) ? t : vec3<T>{}, radius, shape};
        return fold_free ? clamp_fold_free(d) : d;
    }
};

template <class T>
[[nodiscard]] ROTA_FUNC constexpr drag_deformer<T> begin_drag(const vec3<T>& center, T radius, const mat4<T>& view,
                                                              const mat4<T>& projection, const vec4<T>& viewport,
                                                              const vec2<T>& pressed,
                                                              falloff shape = falloff::gaussian) noexcept {
    return {center, radius, shape, view, projection, viewport, pressed, false};
}

// The world length at `anchor`'s depth of `pixels` pixels on the screen (for a radius drawn as a
// circle around the picked point): |drag_to_world| of a horizontal drag of that many pixels. For a
// perspective it is 2 d tan(fovy/2) pixels / viewport height at view depth d. NaN for a degenerate
// camera.
template <class T>
[[nodiscard]] ROTA_FUNC T drag_radius_from_pixels(const mat4<T>& view, const mat4<T>& projection,
                                                  const vec4<T>& viewport, const vec3<T>& anchor, T pixels) noexcept {
    return length(drag_to_world(view, projection, viewport, anchor, vec2<T>{}, vec2<T>{pixels, T(0)}));
}

// ---- composition ------------------------------------------------------------------------------------

// `first`, then `second`: q = second(first(p)), J = J_second(first(p)) J_first(p) (the chain rule;
// normals: cof(J2 J1) = cof(J2) cof(J1), Barr's "one more matrix multiply per level").
template <class First, class Second>
struct composed {
    static_assert(std::is_same_v<typename First::value_type, typename Second::value_type>,
                  "rota::then: both deformers need the same scalar type");
    using value_type = typename First::value_type;
    First first;
    Second second;

    [[nodiscard]] ROTA_FUNC constexpr vec3<value_type> apply(const vec3<value_type>& p) const noexcept {
        return second.apply(first.apply(p));
    }
    [[nodiscard]] ROTA_FUNC constexpr mat3<value_type> jacobian(const vec3<value_type>& p) const noexcept {
        return second.jacobian(first.apply(p)) * first.jacobian(p);
    }
};

template <class First, class Second>
[[nodiscard]] ROTA_FUNC constexpr composed<First, Second> then(const First& first, const Second& second) noexcept {
    return {first, second};
}

// chain(a, b, c) = then(then(a, b), c): a first. chain(a) is a.
template <class D>
[[nodiscard]] ROTA_FUNC constexpr D chain(const D& d) noexcept {
    return d;
}
template <class A, class B, class... Rest>
[[nodiscard]] ROTA_FUNC constexpr auto chain(const A& a, const B& b, const Rest&... rest) noexcept {
    return chain(then(a, b), rest...);
}

// The point and the Jacobian together (a chain evaluates each intermediate point once).
template <class D>
[[nodiscard]] ROTA_FUNC deformed_point<typename D::value_type> apply_with_jacobian(
    const D& d, const vec3<typename D::value_type>& p) noexcept {
    return {d.apply(p), d.jacobian(p)};
}
template <class First, class Second>
[[nodiscard]] ROTA_FUNC deformed_point<typename First::value_type> apply_with_jacobian(
    const composed<First, Second>& d, const vec3<typename First::value_type>& p) noexcept {
    const auto a = apply_with_jacobian(d.first, p);
    const auto b = apply_with_jacobian(d.second, a.point);
    return {b.point, b.jacobian * a.jacobian};
}

}  // namespace rota
