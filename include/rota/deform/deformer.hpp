// SPDX-License-Identifier: MIT
// rota/deform/deformer.hpp: what every deformer shares: a deformer is a small aggregate with
//   apply(p)      the deformed point q = f(p);
//   jacobian(p)   J = df/dp (a mat3, column-major like everything in rota);
//   value_type    its scalar type.
// Tangent vectors follow J; normals follow Barr's rule n' = cof(J) n = det(J) J^-T n (deform_normal;
// A. H. Barr, "Global and Local Deformations of Solid Primitives", SIGGRAPH 1984), which needs no
// inverse and stays defined where det J = 0. then(a, b) and chain(a, b, ...) compose deformers (a
// first): points go through each, Jacobians multiply. affine_deformer turns an affine matrix into
// one. The global deformers are in global.hpp, the local ones in local.hpp; docs/deformers.md has
// every formula.
#pragma once

#include "../core/mat.hpp"
#include "../core/vec.hpp"

namespace rota {

/// A point and the Jacobian of the deformation there (apply_with_jacobian).
template <class T>
struct deformed_point {
    /// The deformed point q = f(p).
    vec3<T> point{};
    /// The Jacobian J = df/dp at p.
    mat3<T> jacobian{};
};

/// Barr's normal rule: n' = cof(J) n, normalised (cof(J) = det(J) J^-T; Barr 1984, section 2).
/// Defined through det J = 0 while J has rank 2; where det J < 0 the normal flips with the
/// orientation. Rank < 2 (a collapsed surface) gives the zero vector; NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> deform_normal(const mat3<T>& jacobian, const vec3<T>& normal) noexcept {
    return normalize(cofactor(jacobian) * normal);
}

/// The same for a deformer d at the undeformed point p with normal n: deform_normal(d.jacobian(p), n).
ROTA_EXEC_CHECK_DISABLE
template <class D, class T>
[[nodiscard]] ROTA_FUNC vec3<T> deform_normal(const D& d, const vec3<T>& p, const vec3<T>& n) noexcept {
    return deform_normal(d.jacobian(p), n);
}

/// An affine matrix as a deformer: q = M p (the last row is not read), J = the linear part of M everywhere.
template <class T>
struct affine_deformer {
    /// The scalar type T.
    using value_type = T;
    /// The affine matrix M (identity by default).
    mat4<T> matrix{};

    /// M p as a point: the linear part times p plus the translation.
    [[nodiscard]] ROTA_FUNC constexpr vec3<T> apply(const vec3<T>& p) const noexcept {
        return transform_point(matrix, p);
    }
    /// The linear part of M (the same at every point).
    [[nodiscard]] ROTA_FUNC constexpr mat3<T> jacobian(const vec3<T>&) const noexcept { return linear_part(matrix); }
};

// ---- composition ------------------------------------------------------------------------------------

/// `first`, then `second`: q = second(first(p)), J = J_second(first(p)) J_first(p) (the chain rule;
/// normals: cof(J2 J1) = cof(J2) cof(J1), Barr's "one more matrix multiply per level").
template <class First, class Second>
struct composed {
    static_assert(std::is_same_v<typename First::value_type, typename Second::value_type>,
                  "rota::then: both deformers need the same scalar type");
    /// The scalar type of both deformers.
    using value_type = typename First::value_type;
    /// The deformer applied first.
    First first;
    /// The deformer applied second, to first's result.
    Second second;

    ROTA_EXEC_CHECK_DISABLE
    /// second.apply(first.apply(p)).
    [[nodiscard]] ROTA_FUNC constexpr vec3<value_type> apply(const vec3<value_type>& p) const noexcept {
        return second.apply(first.apply(p));
    }
    ROTA_EXEC_CHECK_DISABLE
    /// J_second(first(p)) J_first(p), by the chain rule.
    [[nodiscard]] ROTA_FUNC constexpr mat3<value_type> jacobian(const vec3<value_type>& p) const noexcept {
        return second.jacobian(first.apply(p)) * first.jacobian(p);
    }
};

/// The composed deformer `first`, then `second` (a composed<First, Second>).
template <class First, class Second>
[[nodiscard]] ROTA_FUNC constexpr composed<First, Second> then(const First& first, const Second& second) noexcept {
    return {first, second};
}

/// chain(a, b, c) = then(then(a, b), c): a first. chain(a) is a.
template <class D>
[[nodiscard]] ROTA_FUNC constexpr D chain(const D& d) noexcept {
    return d;
}
/// Two or more deformers, left first: chain(then(a, b), rest...).
template <class A, class B, class... Rest>
[[nodiscard]] ROTA_FUNC constexpr auto chain(const A& a, const B& b, const Rest&... rest) noexcept {
    return chain(then(a, b), rest...);
}

/// The point and the Jacobian together, {d.apply(p), d.jacobian(p)}.
ROTA_EXEC_CHECK_DISABLE
template <class D>
[[nodiscard]] ROTA_FUNC deformed_point<typename D::value_type> apply_with_jacobian(
    const D& d, const vec3<typename D::value_type>& p) noexcept {
    return {d.apply(p), d.jacobian(p)};
}
/// The same for a composed deformer: each intermediate point is evaluated once, Jacobians multiplied.
ROTA_EXEC_CHECK_DISABLE
template <class First, class Second>
[[nodiscard]] ROTA_FUNC deformed_point<typename First::value_type> apply_with_jacobian(
    const composed<First, Second>& d, const vec3<typename First::value_type>& p) noexcept {
    const auto a = apply_with_jacobian(d.first, p);
    const auto b = apply_with_jacobian(d.second, a.point);
    return {b.point, b.jacobian * a.jacobian};
}

}  // namespace rota
