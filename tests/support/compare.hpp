// SPDX-License-Identifier: MIT
// Comparators shared by every test: each value of rota (vectors, quaternions, matrices, any scalar
// type) as a flat array of long doubles, the largest component difference, all-NaN checks, and
// the distances between rotations, all computed in long double.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <rota/core/mat.hpp>
#include <rota/core/quat.hpp>
#include <rota/core/vec.hpp>
#include <type_traits>

namespace rota_test {

// x in long double, explicitly (clang's -Wdouble-promotion flags the implicit widening).
template <class X>
constexpr long double ld(X x) {
    return static_cast<long double>(x);
}

// |a - b| computed in long double.
template <class A, class B>
constexpr long double abs_diff(A a, B b) {
    const long double d = ld(a) - ld(b);
    return d < 0 ? -d : d;
}

// The components of a value in long double: vectors and quaternions in x, y, z, w order, matrices
// column by column.
template <class T>
std::array<long double, 2> flat(const rota::vec2<T>& v) {
    return {ld(v.x), ld(v.y)};
}
template <class T>
std::array<long double, 3> flat(const rota::vec3<T>& v) {
    return {ld(v.x), ld(v.y), ld(v.z)};
}
template <class T>
std::array<long double, 4> flat(const rota::vec4<T>& v) {
    return {ld(v.x), ld(v.y), ld(v.z), ld(v.w)};
}
template <class T>
std::array<long double, 4> flat(const rota::quat<T>& q) {
    return {ld(q.x), ld(q.y), ld(q.z), ld(q.w)};
}
template <class M, rota::detail::enable_if_matrix<M> = 0>
std::array<long double, M::dimension * M::dimension> flat(const M& m) {
    std::array<long double, M::dimension * M::dimension> a{};
    for (std::size_t c = 0; c < M::dimension; ++c)
        for (std::size_t r = 0; r < M::dimension; ++r) a[c * M::dimension + r] = ld(m(r, c));
    return a;
}

// The largest |a_i - b_i| over the components (NaN if either has a NaN where the other does not
// equal it... any NaN component makes the result NaN, so that a bound check on it fails).
template <class A, class B>
long double max_error(const A& a, const B& b) {
    const auto x = flat(a);
    const auto y = flat(b);
    static_assert(x.size() == y.size(), "rota_test::max_error: values of different sizes");
    long double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const long double d = abs_diff(x[i], y[i]);
        if (std::isnan(d)) return d;
        e = d > e ? d : e;
    }
    return e;
}

// Whether this build may contract a * b + c into one fused multiply-add (x86 with FMA enabled,
// -march=x86-64-v3 or native; every aarch64 build; g++ contracts by default and ROTA_NO_SIMD does
// not stop it). Only host code is tested here (the CUDA tests keep their own checks). x86's long
// double is x87 arithmetic, which has no fused operation, so it never contracts.
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__aarch64__)
inline constexpr bool build_may_contract = true;
#else
inline constexpr bool build_may_contract = false;
#endif

// The scalar type of a value of rota (its value_type) or of a scalar.
template <class X, class = void>
struct component_type {
    using type = X;
};
template <class X>
struct component_type<X, std::void_t<typename X::value_type>> {
    using type = typename X::value_type;
};

// Whether arithmetic in T may be contracted in this build.
template <class T>
inline constexpr bool may_contract = build_may_contract &&
#if defined(__x86_64__) || defined(__i386__)
                                     !std::is_same<T, long double>::value;
#else
                                     true;
#endif

// Two formulations of the same arithmetic: a == b exactly (same bits) where the build cannot
// contract; where it can, each component within `bound` of the other (in long double), the bound
// coming from the extra rounding each fused product saves or adds (k u times the size of the
// products, stated at each use). NaN fails either way.
template <class A, class B>
bool same_unless_contracted(const A& a, const B& b, long double bound) {
    if constexpr (may_contract<typename component_type<A>::type>) {
        if constexpr (std::is_arithmetic<A>::value)
            return abs_diff(a, b) <= bound;
        else
            return max_error(a, b) <= bound;
    } else {
        (void)bound;
        return a == b;
    }
}

// True when every component is NaN (the documented "no answer" of inverse, polar, projections...).
template <class X>
bool all_nan(const X& v) {
    for (const long double c : flat(v))
        if (!std::isnan(c)) return false;
    return true;
}

// The Frobenius norm of a matrix, computed in long double.
template <class M, rota::detail::enable_if_matrix<M> = 0>
long double frobenius_ld(const M& m) {
    long double s = 0;
    for (const long double c : flat(m)) s += c * c;
    return std::sqrt(s);
}

// The angle between the rotations two quaternions stand for, in long double, whatever their lengths:
// 2 atan2(|v|, |w|) of a* b = (v, w).
template <class A, class B>
long double rotation_angle_between(const rota::quat<A>& a, const rota::quat<B>& b) {
    const rota::quat<long double> d = rota::conjugate(rota::cast<long double>(a)) * rota::cast<long double>(b);
    return 2 * std::atan2(rota::length(rota::vector_part(d)), std::fabs(d.w));
}

// v rotated by q / |q|, in long double (how well q maps a direction, independent of how q was
// computed).
template <class T, class U>
rota::vec3<long double> rotate_ld(const rota::quat<T>& q, const rota::vec3<U>& v) {
    return rota::rotate(rota::normalize(rota::cast<long double>(q)), rota::cast<long double>(v));
}

// max |R R^T - I| of a matrix's (or an affine transform's linear part's) rotation, in long double.
template <class T>
long double orthonormality_error(const rota::mat3<T>& m) {
    const rota::mat3<long double> r = rota::cast<long double>(m);
    return max_error(r * rota::transpose(r), rota::mat3<long double>::identity());
}
template <class T>
long double orthonormality_error(const rota::mat4<T>& m) {
    return orthonormality_error(rota::linear_part(m));
}

}  // namespace rota_test
