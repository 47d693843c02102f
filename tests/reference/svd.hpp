// SPDX-License-Identifier: MIT
// tests/reference/svd.hpp: the 3x3 singular value decomposition in precision R by one-sided
// (Hestenes) Jacobi, and what rests on it: the polar decomposition M = sign * R * S, the nearest
// rotation, singular values. Plus the Newton polar iteration as an independent second method.
//
// svd(M) = {U, sigma, V} with M = U diag(sigma) V^T, U and V proper rotations (det +1), sigma sorted
// by |.| decreasing, sigma[0] >= sigma[1] >= |sigma[2]|, sigma[2] carrying the sign of det M (the
// "signed" or "rotation" SVD). Accuracy: the columns of M V are orthogonal to 4 eps of their norms
// when the sweeps stop, so |M - U S V^T| <= c eps |M| with c ~ 10 and singular values with absolute
// errors ~ eps sigma[0] (Demmel & Veselic, "Jacobi's Method is More Accurate than QR", SIAM J.
// Matrix Anal. Appl. 13(4), 1992).
#pragma once

#include <cstddef>
#include <utility>

#include "linalg.hpp"

namespace rota_ref {

template <class R>
struct svd_result {
    m3<R> u;
    v3<R> sigma;  // sigma.x >= sigma.y >= |sigma.z|, sigma.z < 0 iff det M < 0
    m3<R> v;
    int sweeps;  // Jacobi sweeps used (<= 100)
};

namespace detail {

// A unit vector perpendicular to the unit vector a: Gram-Schmidt on the basis vector least aligned
// with a (Golub & Van Loan, "Matrix Computations", 4th ed., 2013, sec. 5.2).
template <class R>
inline v3<R> any_perpendicular(const v3<R>& a) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < 3; ++i)
        if (abs(get(a, i)) < abs(get(a, k))) k = i;
    const v3<R> e = basis<R>(k);
    return normalize(e - dot(e, a) * a);
}

}  // namespace detail

// One-sided Jacobi SVD (M. R. Hestenes, "Inversion of Matrices by Biorthogonalization", J. SIAM
// 6(1), 1958; the rotation and stopping rule of Demmel & Veselic 1992): rotate pairs of
// columns of A = M V until every pair satisfies |a_p . a_q| <= tol |a_p| |a_q|, tol = 4 eps (cap 100
// sweeps); then sigma_i = |a_i|, u_i = a_i / sigma_i, exactly zero columns completed to an
// orthonormal U, and the signs fixed so that det U = det V = +1.
template <class R>
inline svd_result<R> svd(const m3<R>& m) {
    v3<R> a[3] = {column(m, 0), column(m, 1), column(m, 2)};
    v3<R> v[3] = {basis<R>(0), basis<R>(1), basis<R>(2)};
    const R tol = R(4) * epsilon<R>();
    const std::size_t pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    int sweeps = 0;
    for (; sweeps < 100; ++sweeps) {
        bool rotated = false;
        for (const auto& pq : pairs) {
            v3<R>& ap = a[pq[0]];
            v3<R>& aq = a[pq[1]];
            const R alpha = dot(ap, ap), beta = dot(aq, aq), gamma = dot(ap, aq);
            if (gamma == R(0) || abs(gamma) <= tol * norm(ap) * norm(aq)) continue;
            rotated = true;
            // The angle with cot(2 theta) = (beta - alpha) / (2 gamma) makes the new pair orthogonal;
            // t = tan(theta) is the smaller root of t^2 + 2 zeta t - 1 = 0 (Demmel & Veselic 1992).
            const R zeta = (beta - alpha) / (R(2) * gamma);
            const R t = (zeta < R(0) ? R(-1) : R(1)) / (abs(zeta) + hypot(R(1), zeta));
            const R c = R(1) / hypot(R(1), t), s = c * t;
            const v3<R> ap2 = c * ap - s * aq, aq2 = s * ap + c * aq;
            ap = ap2;
            aq = aq2;
            v3<R>& vp = v[pq[0]];
            v3<R>& vq = v[pq[1]];
            const v3<R> vp2 = c * vp - s * vq, vq2 = s * vp + c * vq;
            vp = vp2;
            vq = vq2;
        }
        if (!rotated) break;
    }
    // Sort by decreasing norm (a selection sort of three), carrying the columns of V along.
    R sig[3] = {norm(a[0]), norm(a[1]), norm(a[2])};
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = i + 1; j < 3; ++j)
            if (sig[j] > sig[i]) {
                std::swap(sig[i], sig[j]);
                std::swap(a[i], a[j]);
                std::swap(v[i], v[j]);
            }
    v3<R> u[3] = {};
    std::size_t nonzero = 0;
    for (std::size_t i = 0; i < 3; ++i)
        if (sig[i] > R(0)) {
            u[i] = a[i] / sig[i];
            ++nonzero;
        }
    if (nonzero == 0) u[0] = basis<R>(0);
    if (nonzero <= 1) u[1] = detail::any_perpendicular(u[0]);
    if (nonzero <= 2) u[2] = normalize(cross(u[0], u[1]));
    // Proper rotations: negating u2 and v2 together leaves M unchanged; negating u2 alone moves the
    // sign into sigma2.
    if (det(from_columns(v[0], v[1], v[2])) < R(0)) {
        v[2] = -v[2];
        u[2] = -u[2];
    }
    if (det(from_columns(u[0], u[1], u[2])) < R(0)) {
        u[2] = -u[2];
        sig[2] = -sig[2];
    }
    return {from_columns(u[0], u[1], u[2]), {sig[0], sig[1], sig[2]}, from_columns(v[0], v[1], v[2]), sweeps};
}

// U diag(sigma) V^T.
template <class R>
inline m3<R> reconstruct(const svd_result<R>& s) {
    return mul(mul(s.u, diagonal(s.sigma)), transpose(s.v));
}

// The singular values sigma0 >= sigma1 >= sigma2 >= 0.
template <class R>
inline v3<R> singular_values(const m3<R>& m) {
    const v3<R> s = svd(m).sigma;
    return {s.x, s.y, abs(s.z)};
}

// The rotation maximising trace(R^T M) over SO(3): U V^T of the signed SVD, which is
// U diag(1, 1, sign det(U V^T)) V^T of the ordinary one (Umeyama, "Least-Squares Estimation of
// Transformation Parameters Between Two Point Patterns", IEEE PAMI 13(4), 1991; Kabsch, Acta Cryst. A32, 1976).
template <class R>
inline m3<R> nearest_rotation(const m3<R>& m) {
    const svd_result<R> s = svd(m);
    return mul(s.u, transpose(s.v));
}

template <class R>
struct polar_result {
    m3<R> rotation;  // in SO(3)
    m3<R> stretch;   // symmetric positive semi-definite
    R sign;          // -1 iff det M < 0, else +1
};

// M = sign * R * S: with N = sign M (det N >= 0) and N = U Sigma V^T, R = U V^T and S = V Sigma V^T
// (Shoemake & Duff, "Matrix Animation and Polar Decomposition", Graphics Interface 1992;
// Higham, "Functions of Matrices", SIAM 2008, ch. 8). S is symmetrised exactly. For numerically
// singular M, where det M and the SVD disagree on the sign of the last singular value (both are
// then at rounding level), that value is taken as 0.
template <class R>
inline polar_result<R> polar(const m3<R>& m) {
    const R sign = det(m) < R(0) ? R(-1) : R(1);
    svd_result<R> s = svd(sign * m);
    if (s.sigma.z < R(0)) s.sigma.z = R(0);
    const m3<R> rot = mul(s.u, transpose(s.v));
    const m3<R> st = mul(mul(s.v, diagonal(s.sigma)), transpose(s.v));
    return {rot, R(0.5) * (st + transpose(st)), sign};
}

// The rotation factor of polar(M) by the scaled Newton iteration X <- (g X + (g X)^-T) / 2 with
// Frobenius-norm scaling g = sqrt(|X^-1| / |X|) (Higham, "Computing the Polar Decomposition - with
// Applications", SIAM J. Sci. Stat. Comput. 7(4), 1986), from X0 = sign * M, until one step after
// |step| <= sqrt(eps) |X| (cap 100). An independent second method for nonsingular M.
template <class R>
inline m3<R> polar_rotation_newton(const m3<R>& m) {
    const R sign = det(m) < R(0) ? R(-1) : R(1);
    m3<R> x = sign * m;
    bool scaled = true;  // scaling is switched off once the steps are small (Higham 1986)
    bool last = false;   // quadratic convergence: one more step after |step| <= sqrt(eps) |X|
    for (int k = 0; k < 100; ++k) {
        const m3<R> inv_t = transpose(inverse(x));
        const R g = scaled ? sqrt(frobenius(inv_t) / frobenius(x)) : R(1);
        const m3<R> next = R(0.5) * (g * x + (R(1) / g) * inv_t);
        const R step = frobenius(next - x);
        x = next;
        if (last) break;
        if (step < R(0.01) * frobenius(x)) scaled = false;
        if (step <= sqrt(epsilon<R>()) * frobenius(x)) last = true;
    }
    return x;
}

}  // namespace rota_ref
