// SPDX-License-Identifier: MIT
// rota/detail/jacobi_svd.hpp: one-sided (Hestenes) Jacobi for 3x3 matrices, the core of rota::svd
// (polar.hpp).
//
// W <- W J_pq, V <- V J_pq with plane rotations J_pq chosen so that columns p and q of W become
// orthogonal (M. R. Hestenes 1958; the rotation formulas of J. Demmel and K. Veselic, "Jacobi's
// method is more accurate than QR", SIAM J. Matrix Anal. Appl. 13, 1992, Algorithm 4.1). On exit
// W = M V with V orthogonal (det +1: a product of rotations) and the columns of W orthogonal to
// |w_p . w_q| <= 4 eps |w_p| |w_q|: then the singular values are the column norms and U the
// normalised columns. Unlike an eigen-decomposition of M^T M it never squares the condition number.
#pragma once

#include <cmath>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota::detail {

// Cyclic sweeps over the pairs (0,1), (0,2), (1,2) until a sweep rotates nothing. 3x3 takes 3 to 6
// sweeps; the cap only guarantees termination (it is not reached for finite input).
inline constexpr int jacobi_max_sweeps = 32;

template <class T>
ROTA_FUNC void rotate_columns(vec3<T>& a, vec3<T>& b, T c, T s) noexcept {
    const vec3<T> a0 = a;
    a = a0 * c - b * s;
    b = a0 * s + b * c;
}

// Orthogonalises the columns of w in place and accumulates the rotations into v.
template <class T>
ROTA_FUNC void one_sided_jacobi(mat3<T>& w, mat3<T>& v) noexcept {
    constexpr T tol = T(4) * epsilon<T>;
    constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int sweep = 0; sweep < jacobi_max_sweeps; ++sweep) {
        bool rotated = false;
        for (const auto& pq : pairs) {
            vec3<T>& wp = w.col[pq[0]];
            vec3<T>& wq = w.col[pq[1]];
            const T alpha = dot(wp, wp), beta = dot(wq, wq), gamma = dot(wp, wq);
            if (!(gamma * gamma > (tol * tol) * (alpha * beta))) continue;  // orthogonal enough (or NaN)
            // tan of the angle that zeroes the new w_p . w_q, the smaller root (|angle| <= pi/4).
            const T zeta = (beta - alpha) / (T(2) * gamma);
            const T t = (zeta >= T(0) ? T(1) : T(-1)) / (detail::abs(zeta) + std::sqrt(T(1) + zeta * zeta));
            if (exactly_equal(t, T(0))) continue;  // zeta^2 overflowed: the rotation is below rounding
            const T c = T(1) / std::sqrt(T(1) + t * t), s = c * t;
            rotate_columns(wp, wq, c, s);
            rotate_columns(v.col[pq[0]], v.col[pq[1]], c, s);
            rotated = true;
        }
        if (!rotated) break;
    }
}

// One step of the Bjorck-Bowie iteration V <- V + V (I - V^T V) / 2 toward the nearest orthogonal
// matrix (A. Bjorck and C. Bowie, "An iterative algorithm for computing the best estimate of an
// orthogonal matrix", SIAM J. Numer. Anal. 8, 1971): an error e = |V^T V - I| becomes ~3 e^2 / 4 plus
// the step's own rounding, a few u. For a V that is orthogonal to ~1e-6 or better.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> orthogonality_step(const mat3<T>& v) noexcept {
    const mat3<T> e = mat3<T>::identity() - transpose(v) * v;
    return v + (v * e) * T(0.5);
}

}  // namespace rota::detail
