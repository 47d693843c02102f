// SPDX-License-Identifier: MIT
// rota/deform/local.hpp: local deformers: a translation, rotation or scale weighted by a falloff
// around a centre (lecture, "Local deformers": q = p + w(p) t, w(p) = exp(-|p - c|^2 / sigma^2)),
// with exact Jacobians, and the limit below which a local translation cannot fold the surface over.
//
// Degenerate parameters: sigma <= 0 gives weight 0 (the identity); sigma = +inf gives weight 1 (a
// rigid translation / rotation / scale); a zero rotation axis gives the identity; NaN in any
// parameter or coordinate gives NaN points and Jacobians.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/so3.hpp"
#include "deformer.hpp"

namespace rota {

// ---- local deformers ------------------------------------------------------------------------------------

/// The weight w(p) of a local deformer as a function of d = |p - c| and its size sigma:
///   gaussian  exp(-d^2 / sigma^2)                      the lecture's formula; never exactly 0
///   smooth    (1 - d^2/sigma^2)^3 for d < sigma, else 0   C^2, exactly 0 outside the radius sigma
///   linear    1 - d/sigma for d < sigma, else 0          a cone; its gradient at d = 0 is taken as 0
///   constant  1 for d < sigma, else 0                    moves a ball rigidly: the surface tears at d = sigma
/// (Blender's proportional-editing falloffs Smooth, Linear and Constant are the same shapes.)
enum class falloff : unsigned char { gaussian, smooth, linear, constant };

namespace detail {

/// w(p) and sigma grad w(p): the gradient times sigma, a quantity of size ~1 (the gradient itself is
/// ~1 / sigma and overflows for subnormal sigma even where the Jacobians it enters do not).
template <class T>
struct weight_gradient {
    T w;
    vec3<T> sigma_grad;
};

/// w(p) and sigma grad w for the offset v = p - c (sigma <= 0: 0; NaN sigma, NaN or infinite offset:
/// NaN). x^2 = |v|^2 / sigma^2 is the lecture's quotient where both squares are normal numbers (the
/// weight is then the lecture's formula bit for bit), else dot(q, q) with q = v / sigma; the gradient
/// is always written in q, sigma grad w = (d w / d x) q / x. So no square under- or overflows for any
/// sigma > 0: the weight at the centre is exactly 1, far away exactly 0, and sigma grad w is 0
/// wherever w is 0. ("Bit for bit" where a * b + c is not contracted into fused multiply-adds; where
/// it is, the two evaluations of |v|^2 may fuse differently and differ by a few u.)
template <class T>
[[nodiscard]] ROTA_FUNC weight_gradient<T> falloff_weight(falloff shape, T sigma, const vec3<T>& v) noexcept {
    if (is_nan(sigma) || !is_finite(v)) return {nan<T>, {nan<T>, nan<T>, nan<T>}};
    if (sigma <= T(0)) return {T(0), {}};
    const vec3<T> q = v / sigma;  // components overflow to infinity only far outside any falloff
    const T d2 = dot(v, v), s2 = sigma * sigma;
    constexpr T lo = detail::min_normal<T>, hi = detail::max_finite<T>;
    const bool normal = s2 >= lo && s2 <= hi && (detail::exactly_equal(d2, T(0)) || (d2 >= lo && d2 <= hi));
    const T x2 = normal ? d2 / s2 : dot(q, q);  // +inf far outside, which every shape maps to weight 0
    switch (shape) {
        case falloff::smooth: {
            if (!(x2 < T(1))) return {T(0), {}};
            const T a = T(1) - x2;
            return {a * a * a, q * (T(-6) * a * a)};
        }
        case falloff::linear: {
            const T x = length_robust(q);
            if (!(x < T(1))) return {T(0), {}};
            return {T(1) - x, x > T(0) ? q / (-x) : vec3<T>{}};  // (q * (-1 / x) overflows for subnormal x)
        }
        case falloff::constant:
            return {length_robust(q) < T(1) ? T(1) : T(0), {}};
        case falloff::gaussian:
        default: {
            const T w = std::exp(-x2);
            if (detail::exactly_equal(w, T(0))) return {T(0), {}};
            return {w, q * (T(-2) * w)};
        }
    }
}

/// a (sigma grad w)^T / sigma = a grad(w)^T, element by element as (a_i / sigma) g_j (two roundings,
/// and no subnormal intermediate when a and sigma are both tiny), or (a_i g_j) / sigma where
/// a_i / sigma overflows; 0 wherever a_i or g_j is 0. It overflows only where the exact element does.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> outer_gradient(const vec3<T>& a, const weight_gradient<T>& wg, T sigma) noexcept {
    mat3<T> m = mat3<T>::zero();
    for (std::size_t r = 0; r < 3; ++r) {
        const T ratio = a[r] / sigma;
        for (std::size_t c = 0; c < 3; ++c) {
            const T g = wg.sigma_grad[c];
            m(r, c) = detail::exactly_equal(a[r], T(0)) || detail::exactly_equal(g, T(0))
                          ? T(0)
                          : (is_finite(ratio) ? ratio * g : (a[r] * g) / sigma);
        }
    }
    return m;
}

}  // namespace detail

/// The lecture's local translation q = p + w(p) t around `center` (w from `shape` and `sigma`).
/// J = I + t grad(w)^T, det J = 1 + grad(w) . t; normals by cof(J) n = (1 + grad w . t) n - grad w (t . n).
/// It folds over (det J <= 0 somewhere) unless |t| < fold_free_limit(*this).
template <class T>
struct local_translate {
    /// The scalar type T.
    using value_type = T;
    /// The centre c of the falloff.
    vec3<T> center{};
    /// The translation t at the centre (weight 1).
    vec3<T> translation{};
    /// The falloff size, in the unit of the coordinates (gaussian: the 1/e distance; the others: the radius).
    T sigma{1};
    /// The falloff shape.
    falloff shape = falloff::gaussian;

    /// w(p), in [0, 1]: 0 for sigma <= 0, NaN for a NaN sigma or a non-finite p - c.
    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    /// p + w(p) t.
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept { return p + translation * weight(p); }
    /// The Jacobian I + t grad(w)^T at p.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        return mat3<T>::identity() +
               detail::outer_gradient(translation, detail::falloff_weight(shape, sigma, p - center), sigma);
    }
};

/// The lecture's formula: q = p + exp(-|p - c|^2 / sigma^2) t.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr local_translate<T> gaussian_translate(const vec3<T>& center, const vec3<T>& t,
                                                                        T sigma) noexcept {
    return {center, t, sigma, falloff::gaussian};
}

/// The supremum of |t| for which a local translation does not fold over: det J > 0 everywhere iff
/// |t| max|grad w| < 1 (det J = 1 + t . grad w > 0 then). The map is then also one-to-one, because every
/// point moves along the same direction t.
///   gaussian  sigma sqrt(e/2) ~ 1.1658 sigma   (max |grad w| = sqrt(2/e) / sigma at d = sigma/sqrt2)
///   smooth    sigma 25 sqrt5 / 96 ~ 0.5823 sigma (max |grad w| = 96 / (25 sqrt5 sigma) at d = sigma/sqrt5)
///   linear    sigma                          (|grad w| = 1/sigma inside the radius)
///   constant  +infinity: det J = 1 wherever J exists, but the map is discontinuous at d = sigma.
/// sigma <= 0 (the identity) gives +infinity; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC T fold_free_limit(falloff shape, T sigma) noexcept {
    if (detail::is_nan(sigma)) return sigma;
    if (sigma <= T(0) || shape == falloff::constant) return detail::infinity<T>;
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
/// fold_free_limit(d.shape, d.sigma).
template <class T>
[[nodiscard]] ROTA_FUNC T fold_free_limit(const local_translate<T>& d) noexcept {
    return fold_free_limit(d.shape, d.sigma);
}
/// |t| < fold_free_limit: det J > 0 everywhere (false for NaN).
template <class T>
[[nodiscard]] ROTA_FUNC bool is_fold_free(const local_translate<T>& d) noexcept {
    return detail::length_robust(d.translation) < fold_free_limit(d);
}

/// The same deformer with |t| limited to `fraction` of the fold-free limit (0.99 by default): a drag
/// never folds the surface over. Directions are kept; a NaN t or sigma is returned unchanged.
template <class T>
[[nodiscard]] ROTA_FUNC local_translate<T> clamp_fold_free(const local_translate<T>& d, T fraction = T(0.99)) noexcept {
    const T limit = fold_free_limit(d) * fraction;
    const T n = detail::length_robust(d.translation);  // |t| without over- or underflow
    local_translate<T> r = d;
    if (n > limit) r.translation = d.translation * (limit / n);
    return r;
}

/// Local rotation: q = c + R(w(p) angle) (p - c), R about the unit direction of `axis` through
/// `center` (right-handed; a zero axis gives the identity). With v = p - c, phi = w angle:
/// J = R(phi) + angle (a x R(phi) v) grad(w)^T.
template <class T>
struct local_rotate {
    /// The scalar type T.
    using value_type = T;
    /// The centre c, a point on the rotation axis and the centre of the falloff.
    vec3<T> center{};
    /// The rotation axis direction (any length; normalised when used; zero gives the identity).
    vec3<T> axis{T(0), T(0), T(1)};
    /// The rotation angle at the centre (weight 1), in radians, right-handed about `axis`.
    T angle{0};
    /// The falloff size, in the unit of the coordinates (gaussian: the 1/e distance; the others: the radius).
    T sigma{1};
    /// The falloff shape.
    falloff shape = falloff::gaussian;

    /// w(p), in [0, 1]: 0 for sigma <= 0, NaN for a NaN sigma or a non-finite p - c.
    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    /// c + R(w(p) angle) (p - c); exactly p where w(p) angle is 0.
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> a = normalize(axis);
        const T phi = angle * weight(p);
        if (detail::exactly_equal(phi, T(0)))
            return p;  // outside the support (or angle 0): exactly p, even where |v| overflows
        const T sh = std::sin(phi / 2);
        const vec3<T> av = cross(a, v);
        // (R - I) v = sin(phi) a x v + (1 - cos phi) a x (a x v)   (Rodrigues)
        return p + (av * std::sin(phi) + cross(a, av) * (2 * sh * sh));
    }
    /// The Jacobian R(phi) + angle (a x R(phi) v) grad(w)^T at p.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> a = normalize(axis);
        const auto wg = detail::falloff_weight(shape, sigma, v);
        const T phi = angle * wg.w;
        const mat3<T> k = hat(a);
        const T sh = std::sin(phi / 2);
        const mat3<T> r = mat3<T>::identity() + k * std::sin(phi) + (k * k) * (2 * sh * sh);
        return r + detail::outer_gradient(cross(a, r * v) * angle, wg, sigma);
    }
};

/// Local scale: q = c + (1 + w(p) (s - 1)) * (p - c), per axis. With v = p - c:
/// J = diag(1 + w (s - 1)) + ((s - 1) * v) grad(w)^T.
template <class T>
struct local_scale {
    /// The scalar type T.
    using value_type = T;
    /// The centre c of the scale and of the falloff.
    vec3<T> center{};
    /// The scale factors per axis at the centre (weight 1); (1, 1, 1) is the identity.
    vec3<T> scale{T(1), T(1), T(1)};
    /// The falloff size, in the unit of the coordinates (gaussian: the 1/e distance; the others: the radius).
    T sigma{1};
    /// The falloff shape.
    falloff shape = falloff::gaussian;

    /// w(p), in [0, 1]: 0 for sigma <= 0, NaN for a NaN sigma or a non-finite p - c.
    [[nodiscard]] ROTA_FUNC T weight(const vec3<T>& p) const noexcept {
        return detail::falloff_weight(shape, sigma, p - center).w;
    }
    /// p + w(p) (s - 1) * (p - c), component-wise.
    [[nodiscard]] ROTA_FUNC vec3<T> apply(const vec3<T>& p) const noexcept {
        return p + (scale - vec3<T>{T(1), T(1), T(1)}) * (p - center) * weight(p);
    }
    /// The Jacobian diag(1 + w (s - 1)) + ((s - 1) * v) grad(w)^T at p.
    [[nodiscard]] ROTA_FUNC mat3<T> jacobian(const vec3<T>& p) const noexcept {
        const vec3<T> v = p - center;
        const vec3<T> s1 = scale - vec3<T>{T(1), T(1), T(1)};
        const auto wg = detail::falloff_weight(shape, sigma, v);
        return mat3<T>::diagonal(vec3<T>{T(1), T(1), T(1)} + s1 * wg.w) + detail::outer_gradient(s1 * v, wg, sigma);
    }
};

}  // namespace rota
