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
    if (sigma != sigma || d2 != d2) return {nan<T>, {nan<T>, nan<T>, nan<T>}};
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
        const mat3<T> k = hat(a);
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

}  // namespace rota
