// SPDX-License-Identifier: MIT
// tests/reference/deform.hpp: Barr's global deformers (twist, taper, bend) and the Gaussian local
// translation in precision R, with analytic Jacobians and a generic finite-difference Jacobian as
// the independent check (A. H. Barr, "Global and Local Deformations of Solid Primitives", SIGGRAPH
// 1984). Independent of rota.
//
// Conventions (rota's): the deformers act along a world axis (0 = x, 1 = y, 2 = z) through `origin`;
// the coordinate s = (p - origin)[axis] is clamped to [lo, hi] before it enters the profile, so
// outside the bounds the profile is frozen and the shape continues rigidly. Twist and taper use the
// right-handed cross-section frame (u, v, s) = cyclic (axis + 1, axis + 2, axis): for z, (x, y, z).
// Twist turns (u, v) actively by theta = rate * clamp(s) (x toward y for axis z). Taper scales
// (u, v) by 1 + rate * clamp(s). Bend: Barr's coordinates (x_b, y_b, z_b) = (e_l x e_t, e_l, e_t)
// for the length axis e_l and the axis e_t it bends toward; the neutral line z_b = 0 becomes a
// circle of radius 1 / rate about the centre of curvature (y_b, z_b) = (0, 1 / rate).
#pragma once

#include <array>
#include <cstddef>

#include "linalg.hpp"

namespace rota_ref {

template <class R>
struct twist_def {
    R rate;  // radians per unit length along the axis
    std::size_t axis = 2;
    v3<R> origin{R(0), R(0), R(0)};
    R lo = -infinity<R>();
    R hi = infinity<R>();
};
template <class R>
struct taper_def {
    R rate;  // scale 1 + rate * s
    std::size_t axis = 2;
    v3<R> origin{R(0), R(0), R(0)};
    R lo = -infinity<R>();
    R hi = infinity<R>();
};
template <class R>
struct bend_def {
    R rate;                       // curvature of the neutral line (1 / radius), radians per unit length
    std::size_t length_axis = 1;  // Barr's y
    std::size_t toward_axis = 2;  // Barr's z; equal to length_axis means the next axis (length + 1) % 3
    v3<R> origin{R(0), R(0), R(0)};
    R lo = -infinity<R>();
    R hi = infinity<R>();
};
template <class R>
struct gaussian_translate_def {
    v3<R> center;
    v3<R> translation;
    R sigma;
};

namespace detail {

// The world indices of the cross-section frame (u, v, s) of an axis: a cyclic, right-handed
// relabelling, so J_world(idx[r], idx[c]) = J_local(r, c).
inline std::array<std::size_t, 3> section_indices(std::size_t axis) {
    return {(axis + 1) % 3, (axis + 2) % 3, axis};
}
template <class R>
inline v3<R> to_section(const v3<R>& d, std::size_t axis) {
    const auto i = section_indices(axis);
    return {get(d, i[0]), get(d, i[1]), get(d, i[2])};
}
template <class R>
inline v3<R> from_section(const v3<R>& l, std::size_t axis) {
    const auto i = section_indices(axis);
    v3<R> w{R(0), R(0), R(0)};
    set(w, i[0], l.x);
    set(w, i[1], l.y);
    set(w, i[2], l.z);
    return w;
}
template <class R>
inline m3<R> from_section(const m3<R>& j, std::size_t axis) {
    const auto i = section_indices(axis);
    m3<R> w{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) w(i[r], i[c]) = j(r, c);
    return w;
}
// Inside the bounds the profile varies; outside it is frozen (derivative 0).
template <class R>
inline bool inside(R s, R lo, R hi) {
    return lo <= s && s <= hi;
}

// The bend's frame as a rotation B = [e_x e_l e_t] (columns), e_x = e_l x e_t.
template <class R>
inline m3<R> bend_basis(const bend_def<R>& b) {
    const std::size_t l = b.length_axis;
    const std::size_t t = b.toward_axis == l ? (l + 1) % 3 : b.toward_axis;
    const v3<R> el = basis<R>(l), et = basis<R>(t);
    return from_columns(cross(el, et), el, et);
}

}  // namespace detail

// ---- twist -------------------------------------------------------------------------------------------

// (u, v, s) -> (u cos th - v sin th, u sin th + v cos th, s), th = rate * clamp(s, lo, hi)
// (Barr 1984, "twisting", written in the active sense).
template <class R>
inline v3<R> apply(const twist_def<R>& d, const v3<R>& p) {
    const v3<R> l = detail::to_section(p - d.origin, d.axis);
    const R th = d.rate * clamp(l.z, d.lo, d.hi);
    const R c = cos(th), s = sin(th);
    return d.origin + detail::from_section(v3<R>{l.x * c - l.y * s, l.x * s + l.y * c, l.z}, d.axis);
}
// J = [[C, -S, -(u S + v C) th'], [S, C, (u C - v S) th'], [0, 0, 1]], th' = rate inside the bounds,
// 0 outside (Barr 1984, "twisting", differentiated).
template <class R>
inline m3<R> jacobian(const twist_def<R>& d, const v3<R>& p) {
    const v3<R> l = detail::to_section(p - d.origin, d.axis);
    const R th = d.rate * clamp(l.z, d.lo, d.hi);
    const R c = cos(th), s = sin(th);
    const R k = detail::inside(l.z, d.lo, d.hi) ? d.rate : R(0);
    return detail::from_section(
        from_rows<R>({c, -s, -(l.x * s + l.y * c) * k}, {s, c, (l.x * c - l.y * s) * k}, {R(0), R(0), R(1)}), d.axis);
}

// ---- taper -------------------------------------------------------------------------------------------

// (u, v, s) -> (r u, r v, s), r = 1 + rate * clamp(s, lo, hi) (Barr 1984, "tapering").
template <class R>
inline v3<R> apply(const taper_def<R>& d, const v3<R>& p) {
    const v3<R> l = detail::to_section(p - d.origin, d.axis);
    const R r = R(1) + d.rate * clamp(l.z, d.lo, d.hi);
    return d.origin + detail::from_section(v3<R>{r * l.x, r * l.y, l.z}, d.axis);
}
// J = [[r, 0, r' u], [0, r, r' v], [0, 0, 1]], r' = rate inside the bounds, 0 outside (Barr 1984,
// "tapering").
template <class R>
inline m3<R> jacobian(const taper_def<R>& d, const v3<R>& p) {
    const v3<R> l = detail::to_section(p - d.origin, d.axis);
    const R r = R(1) + d.rate * clamp(l.z, d.lo, d.hi);
    const R k = detail::inside(l.z, d.lo, d.hi) ? d.rate : R(0);
    return detail::from_section(from_rows<R>({r, R(0), k * l.x}, {R(0), r, k * l.y}, {R(0), R(0), R(1)}), d.axis);
}

// ---- bend --------------------------------------------------------------------------------------------

// Barr's bend in its own coordinates (x, y, z) = (x_b, y_b, z_b), derived from the geometry (Barr
// 1984, "bending"): the centre of curvature is C = (y, z) = (0, 1/k); a point at y^ = clamp(y, lo, hi)
// lies at angle th = k y^ around C and keeps its distance 1/k - z to C, so it goes to
// C + (1/k - z)(sin th, -cos th) = (-sin th (z - 1/k), cos th (z - 1/k) + 1/k); past the bounds the
// rest e = y - y^ continues along the tangent (cos th, sin th). k = 0 is the identity.
// (Absolute rounding error ~ eps (|z| + 1/|k|): fine in binary128 for |k| >= 1e-12 or so.)
template <class R>
inline v3<R> bend_local(R k, R lo, R hi, const v3<R>& p) {
    if (k == R(0)) return p;
    const R yc = clamp(p.y, lo, hi), e = p.y - yc;
    const R th = k * yc, c = cos(th), s = sin(th);
    const R r = p.z - R(1) / k;
    return {p.x, -s * r + c * e, c * r + R(1) / k + s * e};
}
// Its Jacobian: [[1, 0, 0], [0, C (1 - k z), -S], [0, S (1 - k z), C]] inside the bounds and
// [[1, 0, 0], [0, C, -S], [0, S, C]] outside (the formulas above, differentiated).
template <class R>
inline m3<R> bend_local_jacobian(R k, R lo, R hi, const v3<R>& p) {
    const R th = k * clamp(p.y, lo, hi), c = cos(th), s = sin(th);
    const R f = detail::inside(p.y, lo, hi) ? R(1) - k * p.z : R(1);
    return from_rows<R>({R(1), R(0), R(0)}, {R(0), c * f, -s}, {R(0), s * f, c});
}
// The bend in world coordinates: local = B^T (p - origin), world = origin + B local, J = B J_b B^T.
template <class R>
inline v3<R> apply(const bend_def<R>& d, const v3<R>& p) {
    const m3<R> b = detail::bend_basis(d);
    return d.origin + mul(b, bend_local(d.rate, d.lo, d.hi, mul(transpose(b), p - d.origin)));
}
template <class R>
inline m3<R> jacobian(const bend_def<R>& d, const v3<R>& p) {
    const m3<R> b = detail::bend_basis(d);
    return mul(mul(b, bend_local_jacobian(d.rate, d.lo, d.hi, mul(transpose(b), p - d.origin))), transpose(b));
}
// The centre of curvature in world coordinates (infinite for rate 0).
template <class R>
inline v3<R> bend_center(const bend_def<R>& d) {
    return d.origin + (R(1) / d.rate) * column(detail::bend_basis(d), 2);
}

// ---- Gaussian local translation ----------------------------------------------------------------------

// w(p) = exp(-|p - c|^2 / sigma^2) (the lecture's local deformer, in the spirit of Barr 1984's
// local deformations).
template <class R>
inline R weight(const gaussian_translate_def<R>& d, const v3<R>& p) {
    const v3<R> r = p - d.center;
    return exp(-dot(r, r) / (d.sigma * d.sigma));
}
// q = p + w(p) t.
template <class R>
inline v3<R> apply(const gaussian_translate_def<R>& d, const v3<R>& p) {
    return p + weight(d, p) * d.translation;
}
// J = I + t grad(w)^T, grad w = -2 w (p - c) / sigma^2.
template <class R>
inline m3<R> jacobian(const gaussian_translate_def<R>& d, const v3<R>& p) {
    const v3<R> g = (-R(2) * weight(d, p) / (d.sigma * d.sigma)) * (p - d.center);
    return identity3<R>() + outer(d.translation, g);
}

// ---- generic -----------------------------------------------------------------------------------------

// The Jacobian of any map f: v3<R> -> v3<R> by the five-point central difference
// (-f(x + 2h) + 8 f(x + h) - 8 f(x - h) + f(x - 2h)) / (12 h), error O(h^4) (Fornberg, "Generation of
// Finite Difference Formulas on Arbitrarily Spaced Grids", Math. Comp. 51, 1988).
// h defaults to eps^(1/5) max(1, |p|), balancing truncation and rounding: error ~ eps^(4/5)
// (~1e-27 in binary128, ~1e-15 in x87 long double) for smooth f. Wrong across a kink (the bounds).
template <class R, class F>
inline m3<R> jacobian_fd(const F& f, const v3<R>& p, R h = R(0)) {
    if (h == R(0)) h = exp(log(epsilon<R>()) / R(5)) * max(R(1), norm(p));
    m3<R> j{};
    for (std::size_t c = 0; c < 3; ++c) {
        const v3<R> step = h * basis<R>(c);
        const v3<R> d = (R(8) * (f(p + step) - f(p - step)) - (f(p + R(2) * step) - f(p - R(2) * step))) / (R(12) * h);
        j(0, c) = d.x;
        j(1, c) = d.y;
        j(2, c) = d.z;
    }
    return j;
}
// The finite-difference Jacobian of a deformer definition (twist_def, taper_def, bend_def,
// gaussian_translate_def).
template <class D, class R>
inline m3<R> jacobian_fd_of(const D& d, const v3<R>& p, R h = R(0)) {
    return jacobian_fd([&d](const v3<R>& q) { return apply(d, q); }, p, h);
}

// Barr's normal rule n' = cof(J) n = det(J) J^-T n, normalised (Barr 1984, transformation of normal vectors).
template <class R>
inline v3<R> deform_normal(const m3<R>& j, const v3<R>& n) {
    return normalize(mul(cofactor(j), n));
}

}  // namespace rota_ref
