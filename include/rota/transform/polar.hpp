// SPDX-License-Identifier: MIT
// rota/transform/polar.hpp: polar decomposition M = sign * R * S of a 3x3 matrix, the 3x3 SVD it rests on,
// and orthonormalize (the nearest rotation).
//
// The lecture, "Handling affine transformation: Polar Decomposition": M = R D with R a rotation
// and D positive semi-definite (K. Shoemake and T. Duff, "Matrix Animation and Polar
// Decomposition", Graphics Interface 92), obtained from the SVD M = W Sigma V^T as R = W V^T,
// D = V Sigma V^T, or numerically by R_0 = M, R_{i+1} = (R_i + R_i^-T) / 2.
//
// Conventions. Column vectors, column-major storage (mat.hpp). polar(M) returns
//   M = sign * rotation * stretch,
// rotation in SO(3) (det +1, never a reflection), stretch = stretch^T positive semi-definite, and
// sign = -1 exactly when det M < 0, else +1. So for det M < 0, rotation * stretch = -M: the
// reflection is the central inversion -I, kept apart in `sign` (Shoemake and Duff's F), which
// commutes with everything. For det M != 0 the factors are unique. Eigen's computeRotationScaling
// puts the reflection into S instead (then not positive semi-definite); GLM has no polar
// decomposition (glm::decompose is a Gram-Schmidt / QR split, see affine.hpp).
//
// Methods (polar(M, method); polar(M) is polar(M, polar_method::newton)):
//   newton                 the default: Higham's scaled Newton iteration (3 steps, the first with
//                          exactly rounded 2x2 minors), then the lecture's unscaled step (2 / 3 / 4
//                          for float / double / long double); branch-free with fixed trip counts
//                          (rota/detail/polar_newton.hpp, shared with the batch kernels).
//                          Numerically singular M goes to the SVD instead (below). Several
//                          times faster than a polar from Eigen's JacobiSVD (docs/bench.md).
//   svd                    from svd(M), rota's own one-sided Jacobi SVD: the reference, slower.
//   unscaled_newton        the lecture's unscaled R_{i+1} = (R_i + R_i^-T) / 2, run to convergence:
//                          ~log2(kappa) + 5 steps, and less accurate for ill-conditioned M (below).
//                          For teaching and comparison; use polar().
//
// Error bounds (u = eps / 2, |.| the Frobenius norm, s1 >= s2 >= |s3| the singular values of M,
// kappa_R = 2 s1 / (s2 + |s3|) the condition number of the polar factor, Higham, "Functions of
// Matrices", 2008, Thm 8.9). With b = 16 for polar() on its Newton path (|det M| > 32 u |M| |cof M|,
// see polar_newton.hpp) and b = 64 for polar_svd() and polar()'s SVD path:
//   - |R^T R - I| <= b u and |det R - 1| <= b u;
//   - stretch is exactly symmetric, with eigenvalues >= -b u |M| (positive semi-definite to
//     rounding);
//   - backward error |M - sign R S| <= b u |M|, for every kappa, also 1e8 and beyond;
//   - forward errors |S - S_exact| <= b u |M| and |R - R_exact| <= b u kappa_R: R loses accuracy
//     only when s2 and s3 are both small, where it is undetermined in their plane.
// (Measured maxima over 2 10^4 cases per family, docs/polar-affine.md: 7.2 u, 6.0 u, 5.2 u, 3.0 u
// and 4.9 u kappa_R on the Newton path; <= 29 u on the SVD path.) unscaled_newton has the
// same orthogonality bound but a backward error up to ~(b + kappa) u |M|, kappa = s1 / |s3|.
//
// Degenerate input (every method):
//   - det M = 0, rank 2: rotation is still unique (the one with det +1), stretch has a zero
//     eigenvalue, sign = +1. Rank 1: stretch = s1 v1 v1^T is unique, rotation is one of the
//     rotations taking v1 to u1 (not unique). Zero matrix: rotation = I, stretch = 0, sign = +1.
//   - Numerically singular M (|det M| <= 32 u |M| |cof M|, i.e. a Frobenius condition number above
//     ~2.8e14 for double, ~5e5 for float), whose computed det has no reliable sign, is decomposed
//     by the SVD; sign is then that of the computed s3, and either sign satisfies the bounds.
//   - NaN or infinite elements: every element of rotation and stretch, and sign, are NaN. Nothing
//     loops: every iteration has a fixed or capped trip count.
//   - Elements beyond ~max/3 (~6e307 for double) can overflow in stretch.
// orthonormalize(M) (the nearest rotation; or Gram-Schmidt, orthonormalize_method::gram_schmidt)
// lives here rather than in rotation/matrix.hpp because it needs the polar decomposition.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../detail/jacobi_svd.hpp"
#include "../detail/polar_newton.hpp"

namespace rota {

/// M = sign * rotation * stretch (see the header comment).
template <class T>
struct polar_result {
    mat3<T> rotation{};  ///< in SO(3)
    mat3<T> stretch{};   ///< symmetric positive semi-definite
    T sign = T(1);       ///< -1 if det M < 0, else +1
};

/// M = u * diag(singular_values) * v^T with u, v rotations (det +1) and
/// singular_values = (s1, s2, s3), s1 >= s2 >= |s3|, s3 < 0 exactly when det M < 0: the "rotation
/// SVD" that geometry code wants (the sign of det M sits in s3 instead of in a reflected u or v).
template <class T>
struct svd_result {
    mat3<T> u{};                ///< a rotation (det +1): the left singular vectors as columns
    vec3<T> singular_values{};  ///< (s1, s2, s3), s1 >= s2 >= |s3|; s3 < 0 exactly when det M < 0
    mat3<T> v{};                ///< a rotation (det +1): the right singular vectors as columns
};

/// How polar(M, method) computes the factors (see the header comment).
enum class polar_method {
    newton,           // Higham's scaled Newton iteration, the SVD for numerically singular M (default)
    svd,              // from svd(M): the reference
    unscaled_newton,  // the lecture's R <- (R + R^-T) / 2 to convergence: for teaching and comparison
};

namespace detail {

template <class T>
[[nodiscard]] ROTA_FUNC polar_result<T> nan_polar() noexcept {
    return {all_nan<mat3<T>>(), all_nan<mat3<T>>(), nan<T>};
}

/// V diag(d) V^T, computed for the upper triangle and mirrored (exactly symmetric).
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> symmetric_from_eigen(const mat3<T>& v, const vec3<T>& d) noexcept {
    mat3<T> s;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = i; j < 3; ++j) {
            const T e = d.x * v(i, 0) * v(j, 0) + d.y * v(i, 1) * v(j, 1) + d.z * v(i, 2) * v(j, 2);
            s(i, j) = e;
            s(j, i) = e;
        }
    return s;
}

}  // namespace detail

/// The SVD M = U diag(s) V^T with U, V in SO(3) and s3 carrying the sign of det M (svd_result), by
/// one-sided Jacobi (rota/detail/jacobi_svd.hpp) on M / max|m_ij|. Error bounds (Frobenius, u =
/// eps / 2), from the steps' rounding: W = M V (gamma_3 sqrt 3 |M|, 5.2 u), the columns of W
/// orthogonal to 4 eps (the sweep's stopping rule: 11 u |M| for the dropped off-diagonal parts), the
/// unit columns of U and V (5 u and 1.5 u): backward error |M - U diag(s) V^T| <= 24 u |M|; each
/// singular value within 24 u |M| of the exact one (Weyl); |U^T U - I|, |V^T V - I| <= 12 u
/// (the diagonal's 5 u, the cross product's 3 u). tests/verify measures them (docs/accuracy.md).
/// Rank-deficient M: the left singular vectors of zero singular values complete U to a rotation
/// (u2 = any vector perpendicular to u1, u3 = u1 x u2). Zero M: U = V = I, s = 0. NaN or infinite
/// elements: all NaN.
template <class T>
[[nodiscard]] ROTA_FUNC svd_result<T> svd(const mat3<T>& m) noexcept {
    if (!is_finite(m)) return {detail::all_nan<mat3<T>>(), detail::all_nan<vec3<T>>(), detail::all_nan<mat3<T>>()};
    T scale = detail::max_abs_element(m);
    if (detail::exactly_equal(scale, T(0))) return {};
    mat3<T> w = m;
    T unscale = scale;
    if (scale < detail::min_normal<T>) {                    // subnormal: 1 / scale would overflow
        constexpr T up = T(1) / (epsilon<T> * epsilon<T>);  // an exact power of two
        w = w * up;
        scale = detail::max_abs_element(w);
        unscale = scale / up;
    }
    w = w * (T(1) / scale);  // elements in [-1, 1]: no square below over- or underflows
    const mat3<T> w0 = w;
    mat3<T> v;
    detail::one_sided_jacobi(w, v);
    // V is a product of up to a few dozen rounded plane rotations, each of which adds ~3 u to
    // |V^T V - I|: one Bjorck-Bowie step brings it back to ~2 u, and W = M V is formed again for
    // that V (its columns stay orthogonal to rounding: V moved by ~u only).
    v = detail::orthogonality_step(v);
    w = w0 * v;

    // Sort the columns by decreasing norm; each swap negates one column of W and V (W = M V still
    // holds and det V stays +1).
    const auto swap_columns = [&w, &v](int p, int q) {
        const vec3<T> wp = w.col[p], vp = v.col[p];
        w.col[p] = w.col[q];
        v.col[p] = v.col[q];
        w.col[q] = -wp;
        v.col[q] = -vp;
    };
    if (length_squared(w.col[0]) < length_squared(w.col[1])) swap_columns(0, 1);
    if (length_squared(w.col[0]) < length_squared(w.col[2])) swap_columns(0, 2);
    if (length_squared(w.col[1]) < length_squared(w.col[2])) swap_columns(1, 2);

    // U from the columns: u1 = w1 / |w1| (|w1| >= 1/sqrt(3): some element of w is +-1), u2 from w2
    // with its u1 component removed twice ("twice is enough", Parlett; Giraud et al., Numer. Math.
    // 101, 2005), u3 = u1 x u2, so det U = +1 and s3 = u3 . w3 is signed. Where the remainder is
    // within 16 epsilon of |w2| -- w2 is then rounding noise along u1 (rank 1: the sweep leaves the
    // orthogonal columns and W = M V makes the others noise of size ~u |M|), and its "perpendicular"
    // part has no direction -- or too small to normalise accurately (below min / epsilon), u2 is any
    // perpendicular to u1; what is dropped is below 32 u |w2|.
    const vec3<T> u0 = normalize(w.col[0]);
    vec3<T> r = w.col[1] - u0 * dot(u0, w.col[1]);
    r = r - u0 * dot(u0, r);
    const T lr = detail::length_robust(r);
    vec3<T> u1 = lr > T(16) * epsilon<T> * detail::length_robust(w.col[1]) && lr >= detail::min_normal<T> / epsilon<T>
                     ? normalize(r)
                     : any_perpendicular(u0);
    vec3<T> u2 = normalize(cross(u0, u1));  // unit to rounding, not to |u0| |u1| sin
    vec3<T> s{dot(u0, w.col[0]), dot(u1, w.col[1]), dot(u2, w.col[2])};
    if (s.y < T(0)) {  // any_perpendicular's orientation: negate u2, u3 with s2, s3 (U S V^T, det U kept)
        u1 = -u1;
        u2 = -u2;
        s.y = -s.y;
        s.z = -s.z;
    }
    // Equal singular values can come out in the wrong order by a rounding error: restore the
    // order (a change far below the backward error).
    s.y = s.y > s.x ? s.x : s.y;
    s.z = detail::abs(s.z) > s.y ? (s.z < T(0) ? -s.y : s.y) : s.z;
    return {mat3<T>::from_cols(u0, u1, u2), s * unscale, v};
}

namespace detail {
/// polar(M) from svd(M): for det M >= 0, R = U V^T and S = V diag(s) V^T (the lecture's formulas);
/// for det M < 0 (s3 < 0), R = U diag(-1, -1, 1) V^T and S = V diag(s1, s2, |s3|) V^T, so that
/// -M = R S. The reference implementation; same contract and bounds as polar().
template <class T>
[[nodiscard]] ROTA_FUNC polar_result<T> polar_svd(const mat3<T>& m) noexcept {
    const svd_result<T> d = svd(m);
    if (!is_finite(d.singular_values)) return detail::nan_polar<T>();
    const T sign = d.singular_values.z < T(0) ? T(-1) : T(1);
    const mat3<T> us = mat3<T>::from_cols(d.u.col[0] * sign, d.u.col[1] * sign, d.u.col[2]);
    const vec3<T> k{d.singular_values.x, d.singular_values.y, detail::abs(d.singular_values.z)};
    return {us * transpose(d.v), detail::symmetric_from_eigen(d.v, k), sign};
}
}  // namespace detail

/// M = sign * rotation * stretch by the scaled Newton iteration (see the header comment for the
/// contract, the bounds and degenerate input).
template <class T>
[[nodiscard]] ROTA_FUNC polar_result<T> polar(const mat3<T>& m) noexcept {
    mat3<T> x0, c0;
    T det;
    if (!detail::polar_newton_prepare(m, x0, c0, det)) return detail::polar_svd(m);
    polar_result<T> r;
    r.sign = detail::sign_of(det);
    detail::polar_newton_finish(m, detail::polar_newton_orthogonal(x0, c0, r.sign), r.sign, r.rotation, r.stretch);
    return r;
}

// The lecture's iteration R_0 = M, R_{i+1} = (R_i + R_i^-T) / 2 (R^-T = cof(R) / det R), without
// scaling, on M / max|m_ij|: linear convergence (each large singular value halves per step) until
// the singular values near 1, then quadratic. It stops one step after the change |R_{i+1} - R_i|_F
// falls below sqrt(eps) (the next error is then ~eps / 2), after at most 128 steps. Same contract
// as polar() and the same SVD fallback for numerically singular M, but not its accuracy: an
// iterate with singular values (s1 / (2 s3), ~1, ~1) stores its two small directions with an
// absolute error ~u s1 / s3, so the error grows like u kappa (measured backward error up to
// ~0.3 u kappa |M|, kappa = s1 / s3). For teaching and comparison; use polar().
namespace detail {
template <class T>
[[nodiscard]] ROTA_FUNC polar_result<T> polar_unscaled_newton(const mat3<T>& m) noexcept {
    mat3<T> x, c;
    T det;
    if (!detail::polar_newton_prepare(m, x, c, det)) return polar_svd(m);
    polar_result<T> r;
    r.sign = detail::sign_of(det);
    const auto step = [](const mat3<T>& a, const mat3<T>& cof_a) {
        const T h = T(0.5) / dot(a.col[0], cof_a.col[0]);
        return mat3<T>::from_cols(a.col[0] * T(0.5) + cof_a.col[0] * h, a.col[1] * T(0.5) + cof_a.col[1] * h,
                                  a.col[2] * T(0.5) + cof_a.col[2] * h);
    };
    for (int i = 0; i < 128; ++i) {
        const mat3<T> next = step(x, c);
        const T change = detail::squared_norm(next - x);
        x = next;
        // Unscaled, the iterates stay as ill-conditioned as M for many steps: every cofactor is the
        // accurate one, or det would lose its sign (polar_newton.hpp).
        c = detail::accurate_cofactor(x);
        if (change <= epsilon<T>) break;
    }
    detail::polar_newton_finish(m, step(x, c), r.sign, r.rotation, r.stretch);
    return r;
}
}  // namespace detail

/// polar(M) by the chosen method (see the header comment); polar(M, polar_method::newton) is polar(M).
template <class T>
[[nodiscard]] ROTA_FUNC polar_result<T> polar(const mat3<T>& m, polar_method method) noexcept {
    switch (method) {
        case polar_method::svd:
            return detail::polar_svd(m);
        case polar_method::unscaled_newton:
            return detail::polar_unscaled_newton(m);
        case polar_method::newton:
        default:
            return polar(m);
    }
}

/// How orthonormalize(M, method) turns M into a rotation.
enum class orthonormalize_method {
    nearest,       // the rotation nearest to M (the polar factor; default)
    gram_schmidt,  // Gram-Schmidt in column order: keeps column 0's direction
};

namespace detail {
/// The rotation obtained from R by Gram-Schmidt, in column order (the "re-orthonormalise a drifted
/// rotation" step; the nearest rotation, the polar factor, is orthonormalize(R) in polar.hpp):
///   x = normalize(col 0);  y = normalize(col 1 - (x . col 1) x);  z = x cross y.
/// The projection is applied twice ("twice is enough", Parlett; Giraud et al., Numer. Math. 101,
/// 2005), so x and y are orthogonal to rounding even when col 1 is nearly parallel to col 0. The
/// result is always a rotation (det +1): z comes from the cross product, so a mirrored input gets
/// its third column flipped where glm::orthonormalize keeps det = -1. Column 0 keeps its direction
/// (to rounding); the result is O(drift) away from R for a drifted rotation, but it is not the nearest
/// rotation (it favours column 0).
/// Degenerate input: a zero column 0 is taken as (1, 0, 0). When column 1 has no part
/// perpendicular to x (zero, or parallel within 16 epsilon of its length), column 2 gives the
/// frame instead: z = normalize(col 2 - (x . col 2) x), y = z cross x; when that is degenerate
/// too, the identity's columns (0, 1, 0), then (0, 0, 1), take their place. So the zero matrix
/// gives the identity, and so does diag(1, 0, 0). NaN or Inf gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> gram_schmidt(const mat3<T>& m_in) noexcept {
    // On M / max|m_ij|: the same directions, and no product below is subnormal (whose rounding,
    // absolute, would undo the orthogonality of tiny columns).
    const T largest = detail::max_abs_element(m_in);
    const mat3<T> m = largest > T(0) && detail::is_finite(largest) ? m_in / largest : m_in;
    vec3<T> x = normalize(m.col[0]);
    if (x == vec3<T>{}) x = {T(1), T(0), T(0)};
    // The part of c perpendicular to x, projected twice (on c / max|c_i|, so that a column far smaller
    // than the others is not projected among subnormal products); zero when c is in span(x) within
    // rounding.
    const auto perpendicular = [&x](const vec3<T>& c_in) {
        const T c_largest = detail::max_abs_component(c_in, detail::indices<vec3<T>>{});
        if (!(c_largest > T(0))) return vec3<T>{};
        const vec3<T> c = c_in / c_largest;
        vec3<T> r = c - dot(x, c) * x;
        r = r - dot(x, r) * x;
        return detail::length_robust(r) <= T(16) * epsilon<T> * detail::length_robust(c) ? vec3<T>{} : normalize(r);
    };
    vec3<T> y = perpendicular(m.col[1]);
    if (y == vec3<T>{}) {
        vec3<T> z = perpendicular(m.col[2]);
        if (z == vec3<T>{}) {  // no usable column left: continue with the identity's
            y = perpendicular(vec3<T>{0, 1, 0});
            if (y == vec3<T>{}) z = perpendicular(vec3<T>{0, 0, 1});  // x = +-(0, 1, 0)
        }
        if (y == vec3<T>{}) y = cross(z, x);
    }
    return mat3<T>::from_cols(x, y, cross(x, y));
}
}  // namespace detail

/// orthonormalize(M) is the rotation nearest to M in the Frobenius norm, argmax of trace(R^T M) over SO(3) (the
/// orthogonal Procrustes / Kabsch solution): re-orthonormalises a rotation matrix that has drifted,
/// without favouring any axis (unlike Gram-Schmidt, glm::orthonormalize). For det M > 0 it is
/// polar(M).rotation. For det M < 0 it is U V^T from svd(M) (its s3 < 0), which differs from
/// polar(M).rotation (the rotation nearest -M). It is unique when s2 + s3 > 0; otherwise one of the
/// nearest rotations is returned (zero M: the identity). NaN or infinite elements: all NaN.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> orthonormalize(const mat3<T>& m,
                                               orthonormalize_method method = orthonormalize_method::nearest) noexcept {
    if (method == orthonormalize_method::gram_schmidt) return detail::gram_schmidt(m);
    mat3<T> x0, c0;
    T det;
    if (detail::polar_newton_prepare(m, x0, c0, det) && det > T(0))
        return detail::polar_newton_orthogonal(x0, c0, T(1));
    const svd_result<T> d = svd(m);
    return d.u * transpose(d.v);
}

}  // namespace rota
