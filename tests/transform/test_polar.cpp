// SPDX-License-Identifier: MIT
// Tests of rota/polar.hpp: the contract M = sign R S on 4000 cases per family and sign (random,
// rotation x stretch with kappa 2, 1e3, 1e8, near-singular, rank 2, rank 1, zero, det < 0,
// near-rotations) against the documented bounds, polar_svd in long double and Eigen's JacobiSVD as
// oracles, the SVD itself, orthonormalize against Eigen (Kabsch) and glm::orthonormalize, the
// lecture's plain iteration, degenerate and non-finite input, and the accurate 2x2 minors of the
// Newton kernel.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/gtx/orthonormalize.hpp>
#include <limits>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/transform/polar.hpp>
#include <string>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::frobenius_ld;
using rota_test::ld;
using rota_test::rng;
using L = long double;

namespace {

using matL = Eigen::Matrix<L, 3, 3>;

template <class T>
L distance(const mat3<T>& a, const mat3<T>& b) {
    return frobenius_ld(cast<L>(a) - cast<L>(b));
}

// The documented bound factor b of polar.hpp: 16 on the Newton path, 64 on the SVD path.
template <class T>
L bound_factor(const mat3<T>& m) {
    mat3<T> x0, c0;
    T det;
    return detail::polar_newton_prepare(m, x0, c0, det) ? 16 : 64;
}

// The polar factors of -M's Eigen JacobiSVD (long double): R = U diag(1, 1, det U V^T) V^T is the
// rotation nearest to its argument, so for det M < 0 we hand it sign M.
struct eigen_polar {
    matL rotation, stretch;
};
eigen_polar eigen_polar_of(const matL& a) {
    Eigen::JacobiSVD<matL> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    matL u = svd.matrixU();
    const matL v = svd.matrixV();
    Eigen::Matrix<L, 3, 1> s = svd.singularValues();
    if ((u * v.transpose()).determinant() < 0) {
        u.col(2) = -u.col(2);
        s(2) = -s(2);
    }
    return {u * v.transpose(), v * s.asDiagonal() * v.transpose()};
}
mat3<L> from_eigen_L(const matL& e) {
    mat3<L> m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = e(r, c);
    return m;
}
matL to_eigen_L(const mat3<L>& m) {
    matL e;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e(r, c) = m(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
    return e;
}

// True when the symmetric a is positive definite (Cholesky in long double succeeds with positive
// pivots): for a = S + t I it says that every eigenvalue of S is > -t.
bool positive_definite(const mat3<L>& a) {
    const L l00 = a(0, 0);
    if (!(l00 > 0)) return false;
    const L l10 = a(1, 0) / std::sqrt(l00), l20 = a(2, 0) / std::sqrt(l00);
    const L p1 = a(1, 1) - l10 * l10;
    if (!(p1 > 0)) return false;
    const L l21 = (a(2, 1) - l20 * l10) / std::sqrt(p1);
    return a(2, 2) - l20 * l20 - l21 * l21 > 0;
}

// The worst ratio error / bound of each property over a family (<= 1 passes).
struct worst {
    L orthogonality = 0, determinant = 0, symmetry = 0, eigenvalue = 0, backward = 0, sign = 0, rotation = 0,
      stretch = 0;
    std::string where;
};

// Checks one decomposition p of m against the contract and the long double oracle; b = the
// documented bound factor for m (or the plain iteration's own).
template <class T>
void measure(const mat3<T>& m, const polar_result<T>& p, L b, worst& w, L backward_extra = 0) {
    const L u = rota_test::unit_roundoff<T>, u_ref = rota_test::unit_roundoff<L>;
    const mat3<L> M = cast<L>(m), R = cast<L>(p.rotation), S = cast<L>(p.stretch);
    const L norm = frobenius_ld(M);
    const svd_result<L> d = svd(M);  // the oracle's singular values (64 u_L |M|, negligible here)
    const L s1 = d.singular_values.x, s2 = d.singular_values.y, s3 = std::fabs(d.singular_values.z);
    const auto keep = [&w, &m](L& slot, L ratio) {
        if (!(ratio <= slot)) {
            slot = ratio;
            if (ratio > 1) w.where = rota_test::to_string(m);
        }
    };
    // |R^T R - I| <= b u and |det R - 1| <= b u (polar.hpp)
    keep(w.orthogonality, frobenius_ld(transpose(R) * R - mat3<L>::identity()) / (b * u));
    keep(w.determinant, std::fabs(determinant(R) - 1) / (b * u));
    // stretch exactly symmetric; eigenvalues >= -b u |M|
    keep(w.symmetry, p.stretch == transpose(p.stretch) ? L(0) : L(2));
    keep(w.eigenvalue,
         positive_definite(S + mat3<L>::identity() * ((b + backward_extra) * u * norm + 1e-4900L)) ? L(0) : L(2));
    // |M - sign R S| <= b u |M|, computed in long double (its own error is ~1e-19 |M|)
    keep(w.backward,
         norm == 0 ? frobenius_ld(R * S) : frobenius_ld(M - R * S * ld(p.sign)) / ((b + backward_extra) * u * norm));
    // sign = -1 iff det M < 0: decidable when |s3| is above the rounding level of M (b u s1)
    const bool decidable = s3 > 2 * b * u * s1;
    const L det_sign = d.singular_values.z < 0 ? -1 : 1;
    if (decidable) keep(w.sign, ld(p.sign) == det_sign ? L(0) : L(2));
    // Forward errors against polar_svd<long double> (from d, as polar_svd forms it), whose own
    // bound is 64 u_L (kappa_R, |M|)
    if (ld(p.sign) == det_sign || !decidable) {
        const mat3<L> us = mat3<L>::from_cols(d.u.col[0] * det_sign, d.u.col[1] * det_sign, d.u.col[2]);
        const mat3<L> ref_rotation = us * transpose(d.v);
        const mat3<L> ref_stretch = d.v * mat3<L>::diagonal({s1, s2, s3}) * transpose(d.v);
        if (det_sign == ld(p.sign)) {
            const L kappa_r = s1 == 0 ? L(1) : 2 * s1 / (s2 + s3);
            keep(w.rotation, s2 + s3 == 0 ? L(0) : frobenius_ld(R - ref_rotation) / ((b * u + 64 * u_ref) * kappa_r));
            keep(w.stretch,
                 norm == 0 ? frobenius_ld(S) : frobenius_ld(S - ref_stretch) / ((b * u + 64 * u_ref) * norm));
        }
    }
}

void require(const worst& w, const std::string& family) {
    INFO(family);
    INFO("worst case: ", w.where);
    CHECK(w.orthogonality <= 1);
    CHECK(w.determinant <= 1);
    CHECK(w.symmetry <= 1);
    CHECK(w.eigenvalue <= 1);
    CHECK(w.backward <= 1);
    CHECK(w.sign <= 1);
    CHECK(w.rotation <= 1);
    CHECK(w.stretch <= 1);
}

// M = Q V diag(s) V^T with random rotations Q, V, built in long double and rounded once to T.
template <class T>
mat3<T> rotation_times_stretch(rng& g, const vec3<L>& s) {
    const mat3<L> q = to_mat3(g.unit_quat<L>()), v = to_mat3(g.unit_quat<L>());
    return cast<T>(q * v * mat3<L>::diagonal(s) * transpose(v));
}

template <class T>
using family_generator = std::function<mat3<T>(rng&)>;

template <class T>
std::vector<std::pair<std::string, family_generator<T>>> families() {
    std::vector<std::pair<std::string, family_generator<T>>> f;
    f.emplace_back("random in [-1, 1]", [](rng& g) { return g.mat3_in(T(-1), T(1)); });
    for (const L kappa : {L(2), L(1e3), L(1e8)}) {
        const std::string k = rota_test::to_string(static_cast<double>(kappa));
        f.emplace_back("kappa " + k + ", s2 log-uniform", [kappa](rng& g) {
            return rotation_times_stretch<T>(g, {1, std::pow(kappa, -g.uniform(L(0), L(1))), 1 / kappa});
        });
        f.emplace_back("kappa " + k + ", s2 = s3", [kappa](rng& g) {
            return rotation_times_stretch<T>(g, {1, 1 / kappa, 1 / kappa});
        });
        f.emplace_back("kappa " + k + ", s2 = s1", [kappa](rng& g) {
            return rotation_times_stretch<T>(g, {1, 1, 1 / kappa});
        });
    }
    // s3 / s1 from 1 to 1000 eps: both sides of the Newton / SVD threshold and of sign decidability
    f.emplace_back("near-singular", [](rng& g) {
        const L e = rota_test::eps<T> * std::pow(L(1000), g.uniform(L(0), L(1)));
        return rotation_times_stretch<T>(g, {1, g.uniform(L(0.1), L(1)), e});
    });
    f.emplace_back("rank 2, exact (c2 = 2 c0)", [](rng& g) {
        mat3<T> m = g.mat3_in(T(-1), T(1));
        m.col[2] = m.col[0] * T(2);
        return m;
    });
    f.emplace_back("rank 2, exact (zero row)", [](rng& g) {
        mat3<T> m = g.mat3_in(T(-1), T(1));
        m(1, 0) = m(1, 1) = m(1, 2) = T(0);
        return m;
    });
    f.emplace_back("rank 2, rounded", [](rng& g) {
        return rotation_times_stretch<T>(g, {1, g.uniform(L(0), L(1)), 0});
    });
    f.emplace_back("rank 1, exact", [](rng& g) {
        const vec3<T> a = g.vec3_in(T(-1), T(1));
        return mat3<T>::from_cols(a, a * T(-2), a * T(0.5));
    });
    f.emplace_back("rank 1, rounded", [](rng& g) { return outer(g.vec3_in(T(-1), T(1)), g.vec3_in(T(-1), T(1))); });
    f.emplace_back("near rotation (drift 1e-3)",
                   [](rng& g) { return to_mat3(g.unit_quat<T>()) + g.mat3_in(T(-1e-3), T(1e-3)); });
    return f;
}

// 4000 random cases per family (and per sign of det M); 1000 for long double, whose x87
// arithmetic is slow and whose oracle has no more precision than it. The verify harness
// (tests/verify, scripts/verify) runs polar's contract on 10^6 cases per family. ROTA_TEST_CASE_DIVISOR
// divides both for slow runs (scripts/test-aarch64 under qemu: 10).
#ifndef ROTA_TEST_CASE_DIVISOR
#define ROTA_TEST_CASE_DIVISOR 1
#endif
template <class T>
constexpr int cases_per_family = (std::numeric_limits<T>::digits > 53 ? 1000 : 4000) / ROTA_TEST_CASE_DIVISOR;

}  // namespace

TEST_CASE_TEMPLATE("polar meets its contract and bounds on every family, det > 0 and det < 0", T, ROTA_TEST_SCALARS) {
    for (const auto& [name, generate] : families<T>()) {
        for (const T flip : {T(1), T(-1)}) {
            rng g(0x9017);
            worst w;
            for (int i = 0; i < cases_per_family<T>; ++i) {
                const mat3<T> m = generate(g) * flip;
                measure(m, polar(m), bound_factor(m), w);
            }
            require(w, name + (flip < 0 ? ", negated" : ""));
        }
    }
    worst w;
    measure(mat3<T>::zero(), polar(mat3<T>::zero()), 64, w);
    require(w, "zero");
}

TEST_CASE_TEMPLATE("polar_svd meets the same contract with the SVD bound", T, ROTA_TEST_SCALARS) {
    for (const auto& [name, generate] : families<T>()) {
        rng g(0x9018);
        worst w;
        for (int i = 0; i < cases_per_family<T> / 4; ++i) {
            const mat3<T> m = generate(g) * (i % 2 ? T(-1) : T(1));
            measure(m, polar(m, polar_method::svd), 64, w);
        }
        require(w, name);
    }
}

TEST_CASE_TEMPLATE("the Newton path takes all but numerically singular input", T, float, double) {
    // polar_newton_applies: a Frobenius condition number below 1 / (32 u) (polar_newton.hpp).
    rng g(0x9019);
    int newton = 0;
    for (int i = 0; i < 1000; ++i) newton += bound_factor(rotation_times_stretch<T>(g, {1, 0.5L, 1e-3L})) == 16;
    CHECK(newton == 1000);  // kappa 1e3: always Newton (float too)
    CHECK(bound_factor(mat3<T>::diagonal({1, 1, T(0)})) == 64);
    CHECK(bound_factor(mat3<T>::zero()) == 64);
    CHECK(bound_factor(mat3<T>::diagonal({1, 1, T(1e-3) * epsilon<T>})) == 64);
}

TEST_CASE_TEMPLATE("polar agrees with Eigen's JacobiSVD polar, and polar_svd<long double> with Eigen's", T, float,
                   double) {
    const L u = rota_test::unit_roundoff<T>, u_ref = rota_test::unit_roundoff<L>;
    for (const auto& [name, generate] : families<T>()) {
        rng g(0x901a);
        L worst_rota = 0, worst_oracle = 0;
        for (int i = 0; i < cases_per_family<T> / 4; ++i) {
            const mat3<T> m = generate(g) * (i % 2 ? T(-1) : T(1));
            const polar_result<T> p = polar(m);
            const mat3<L> M = cast<L>(m);
            const svd_result<L> d = svd(M);
            const L s1 = d.singular_values.x, s23 = d.singular_values.y + std::fabs(d.singular_values.z);
            if (s23 <= 2 * 64 * u * s1) continue;  // R is not determined by M in T
            // sign decidable here (|s3| or s2 well above rounding): Eigen on sign M
            const eigen_polar e = eigen_polar_of(to_eigen_L(M * ld(p.sign)));
            const L kappa_r = 2 * s1 / s23;
            // rota within b u kappa_R of the exact factor, Eigen's long double SVD within 64 u_L kappa_R
            worst_rota = std::max(worst_rota, frobenius_ld(cast<L>(p.rotation) - from_eigen_L(e.rotation)) /
                                                  ((bound_factor(m) * u + 64 * u_ref) * kappa_r));
            const polar_result<L> ref = polar(M, polar_method::svd);
            const eigen_polar e_ref = eigen_polar_of(to_eigen_L(M * ref.sign));
            worst_oracle = std::max(worst_oracle,
                                    distance(ref.rotation, from_eigen_L(e_ref.rotation)) / (2 * 64 * u_ref * kappa_r));
        }
        const std::string& family_name = name;  // (a structured binding cannot be captured)
        INFO(family_name);
        CHECK(worst_rota <= 1);
        CHECK(worst_oracle <= 1);
    }
    // Eigen in T itself (double): both are backward stable, so they agree to their two bounds.
    if constexpr (std::is_same_v<T, double>) {
        rng g(0x901b);
        L worst_eigen_double = 0;
        for (int i = 0; i < cases_per_family<T>; ++i) {
            const mat3<T> m = rotation_times_stretch<T>(g, {1, std::pow(L(1e3), -g.uniform(L(0), L(1))), L(1e-3)});
            const Eigen::JacobiSVD<Eigen::Matrix3d> jacobi(to_eigen(m), Eigen::ComputeFullU | Eigen::ComputeFullV);
            const mat3d r = from_eigen(Eigen::Matrix3d(jacobi.matrixU() * jacobi.matrixV().transpose()));
            const svd_result<L> d = svd(cast<L>(m));
            const L kappa_r = 2 * d.singular_values.x / (d.singular_values.y + std::fabs(d.singular_values.z));
            worst_eigen_double =
                std::max(worst_eigen_double, distance(polar(m).rotation, r) / ((16 + 64) * u * kappa_r));
        }
        CHECK(worst_eigen_double <= 1);
    }
}

TEST_CASE_TEMPLATE("exact cases: diagonal, reflections, rank 2, rank 1, zero", T, ROTA_TEST_SCALARS) {
    using M3 = mat3<T>;
    const T tol = T(64) * epsilon<T>;  // the SVD path's bound, 64 u, with margin: 128 u
    {
        const polar_result<T> p = polar(M3::diagonal({2, 3, 4}));
        CHECK(approx_equal(p.rotation, M3::identity(), tol));
        CHECK(approx_equal(p.stretch, M3::diagonal({2, 3, 4}), tol * 4));
        CHECK(p.sign == T(1));
    }
    {  // diag(-1, 1, 1): -M = diag(1, -1, -1) is the half-turn about x, S = I
        const polar_result<T> p = polar(M3::diagonal({-1, 1, 1}));
        CHECK(p.sign == T(-1));
        CHECK(approx_equal(p.rotation, M3::diagonal({1, -1, -1}), tol));
        CHECK(approx_equal(p.stretch, M3::identity(), tol));
    }
    {  // -I: the central inversion is all in sign
        const polar_result<T> p = polar(M3::diagonal({-1, -1, -1}));
        CHECK(p.sign == T(-1));
        CHECK(approx_equal(p.rotation, M3::identity(), tol));
        CHECK(approx_equal(p.stretch, M3::identity(), tol));
    }
    {  // rank 2: the rotation is unique (det +1)
        const M3 r = rota_test::rz(T(0.3));
        const polar_result<T> p = polar(r * M3::diagonal({2, 1, 0}));
        CHECK(p.sign == T(1));
        CHECK(approx_equal(p.rotation, r, tol));
        CHECK(approx_equal(p.stretch, M3::diagonal({2, 1, 0}), tol * 2));
    }
    {  // rank 1: S = s1 v1 v1^T, R maps v1 to u1
        const polar_result<T> p = polar(outer(vec3<T>{0, 2, 0}, vec3<T>{1, 0, 0}));
        CHECK(approx_equal(p.stretch, M3::diagonal({2, 0, 0}), tol * 2));
        CHECK(approx_equal(p.rotation * vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}, tol));
        CHECK(is_rotation(p.rotation, tol));
    }
    {
        const polar_result<T> p = polar(M3::zero());
        CHECK(p.rotation == M3::identity());
        CHECK(p.stretch == M3::zero());
        CHECK(p.sign == T(1));
    }
}

TEST_CASE_TEMPLATE("polar is exactly invariant under power-of-two scaling, down to subnormal and up to huge", T, float,
                   double) {
    rng g(0x901c);
    constexpr int max_exponent = std::numeric_limits<T>::max_exponent;
    for (int i = 0; i < 1000; ++i) {
        const mat3<T> m = g.mat3_in(T(-1), T(1));
        const polar_result<T> p = polar(m);
        for (const int e : {-(max_exponent + 10), -max_exponent / 2, max_exponent / 2, max_exponent - 4}) {
            const T scale = std::ldexp(T(1), e);
            const polar_result<T> q = polar(m * scale);
            if (e > -max_exponent) {
                // x0 = M / max|m_ij| is bit-identical, so is the rotation; the stretch scales exactly
                CHECK(q.rotation == p.rotation);
                CHECK(q.stretch == p.stretch * scale);
            } else {  // subnormal elements: a rotation still, and M = R S to the subnormal spacing
                const mat3<T> ms = m * scale;
                worst w;
                measure(ms, q, bound_factor(ms), w);
                CHECK(w.orthogonality <= 1);
                const L spacing = ld(std::numeric_limits<T>::denorm_min());
                CHECK(frobenius_ld(cast<L>(ms) - cast<L>(q.rotation) * cast<L>(q.stretch) * ld(q.sign)) <=
                      64 * rota_test::unit_roundoff<T> * frobenius_ld(ms) + 64 * spacing);
            }
        }
    }
}

TEST_CASE_TEMPLATE("NaN and infinite elements give all-NaN results, and every method returns", T, ROTA_TEST_SCALARS) {
    for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                        -std::numeric_limits<T>::infinity()}) {
        mat3<T> m = mat3<T>::identity();
        m(1, 2) = bad;
        for (const polar_result<T>& p :
             {polar(m), polar(m, polar_method::svd), polar(m, polar_method::unscaled_newton)}) {
            CHECK(all_nan(p.rotation));
            CHECK(all_nan(p.stretch));
            CHECK(std::isnan(p.sign));
        }
        CHECK(all_nan(orthonormalize(m)));
        const svd_result<T> d = svd(m);
        CHECK(all_nan(d.u));
        CHECK(all_nan(d.v));
        CHECK(std::isnan(d.singular_values.x));
    }
}

TEST_CASE_TEMPLATE("svd: M = U diag(s) V^T with U, V rotations, s sorted, s3 signed like det M", T, ROTA_TEST_SCALARS) {
    const L u = rota_test::unit_roundoff<T>, u_ref = rota_test::unit_roundoff<L>;
    for (const auto& [name, generate] : families<T>()) {
        rng g(0x901d);
        L backward = 0, orthogonality = 0, order = 0, values = 0, sign = 0;
        for (int i = 0; i < cases_per_family<T> / 4; ++i) {
            const mat3<T> m = generate(g) * (i % 2 ? T(-1) : T(1));
            const svd_result<T> d = svd(m);
            const mat3<L> M = cast<L>(m), U = cast<L>(d.u), V = cast<L>(d.v);
            const vec3<L> s = cast<L>(d.singular_values);
            const L norm = frobenius_ld(M);
            // 64 u bounds (polar.hpp)
            backward = std::max(backward, frobenius_ld(M - U * mat3<L>::diagonal(s) * transpose(V)) / (64 * u * norm));
            orthogonality =
                std::max({orthogonality, frobenius_ld(transpose(U) * U - mat3<L>::identity()) / (64 * u),
                          frobenius_ld(transpose(V) * V - mat3<L>::identity()) / (64 * u),
                          std::fabs(determinant(U) - 1) / (64 * u), std::fabs(determinant(V) - 1) / (64 * u)});
            order = std::max(order, (s.x >= s.y && s.y >= std::fabs(s.z)) ? L(0) : L(2));
            // singular values within 64 u |M| of Eigen's long double JacobiSVD (Weyl: backward error bounds them)
            const Eigen::JacobiSVD<matL> e(to_eigen_L(M));
            const auto ev = e.singularValues();
            values = std::max({values, std::fabs(s.x - ev(0)) / (64 * u * norm + 64 * u_ref * norm),
                               std::fabs(s.y - ev(1)) / (64 * u * norm + 64 * u_ref * norm),
                               std::fabs(std::fabs(s.z) - ev(2)) / (64 * u * norm + 64 * u_ref * norm)});
            const L det = determinant(M);
            if (ev(2) > 128 * u * ev(0)) sign = std::max(sign, (s.z < 0) == (det < 0) ? L(0) : L(2));
        }
        const std::string& family_name = name;  // (a structured binding cannot be captured)
        INFO(family_name);
        CHECK(backward <= 1);
        CHECK(orthogonality <= 1);
        CHECK(order <= 1);
        CHECK(values <= 1);
        CHECK(sign <= 1);
    }
    const svd_result<T> z = svd(mat3<T>::zero());
    CHECK(z.u == mat3<T>::identity());
    CHECK(z.v == mat3<T>::identity());
    CHECK(z.singular_values == vec3<T>{});
    const svd_result<T> p = svd(mat3<T>::diagonal({3, -1, 2}));  // det < 0: s = (3, 2, -1)
    CHECK(approx_equal(p.singular_values, vec3<T>{3, 2, -1}, T(64) * epsilon<T>));
}

TEST_CASE_TEMPLATE("orthonormalize: the nearest rotation; equal to polar's for det > 0, Kabsch for det < 0", T, float,
                   double) {
    const L u = rota_test::unit_roundoff<T>;
    rng g(0x901e);
    for (int i = 0; i < cases_per_family<T>; ++i) {
        const mat3<T> m = g.mat3_in(T(-1), T(1));
        const mat3<T> r = orthonormalize(m);
        const L b = bound_factor(m) == 16 && polar(m).sign > 0 ? 16 : 64;  // Newton path, else the SVD's
        CHECK(frobenius_ld(transpose(cast<L>(r)) * cast<L>(r) - mat3<L>::identity()) <= b * u);
        CHECK(std::fabs(determinant(cast<L>(r)) - 1) <= b * u);
        if (b == 16) {
            CHECK(r == polar(m).rotation);  // the same code path, bit for bit
        }
        // Optimality: trace(R^T M) is the maximum over SO(3), given by Eigen's Kabsch in long double:
        // U diag(1, 1, det(U V^T)) V^T. An error e in R costs O(e^2) in the trace, plus rounding.
        const Eigen::JacobiSVD<matL> jacobi(to_eigen_L(cast<L>(m)), Eigen::ComputeFullU | Eigen::ComputeFullV);
        matL uk = jacobi.matrixU();
        if ((uk * jacobi.matrixV().transpose()).determinant() < 0) uk.col(2) = -uk.col(2);
        const mat3<L> kabsch = from_eigen_L(uk * jacobi.matrixV().transpose());
        const L best = trace(transpose(kabsch) * cast<L>(m)), ours = trace(transpose(cast<L>(r)) * cast<L>(m));
        CHECK(ours >= best - 4 * b * u * frobenius_ld(m));
    }
}

TEST_CASE_TEMPLATE("orthonormalize re-orthonormalises drifted rotations without favouring an axis, unlike glm's", T,
                   float, double) {
    const L u = rota_test::unit_roundoff<T>;
    rng g(0x901f);
    const mat3<T> cycle = mat3<T>::from_cols({0, 1, 0}, {0, 0, 1}, {1, 0, 0});  // x -> y -> z -> x
    int glm_farther = 0;
    for (int i = 0; i < cases_per_family<T>; ++i) {
        const mat3<T> exact = to_mat3(g.unit_quat<T>());
        const mat3<T> drifted = exact + g.mat3_in(T(-1e-3), T(1e-3));
        const mat3<T> r = orthonormalize(drifted);
        const mat3<T> r_glm = from_glm(glm::orthonormalize(to_glm(drifted)));
        // Nearest: never farther from the input than glm's Gram-Schmidt result, or rota's own
        // orthonormalize_gram_schmidt (rotation.hpp), up to rounding
        CHECK(distance(drifted, r) <= distance(drifted, r_glm) + 32 * u);
        CHECK(distance(drifted, r) <=
              distance(drifted, orthonormalize(drifted, orthonormalize_method::gram_schmidt)) + 32 * u);
        glm_farther += distance(drifted, r) + 32 * u < distance(drifted, r_glm);
        // Axis-neutral: relabelling the axes commutes with it (P M P^T -> P R P^T), to rounding
        const mat3<T> relabelled = orthonormalize(cycle * drifted * transpose(cycle));
        CHECK(distance(relabelled, cycle * r * transpose(cycle)) <= 32 * u);
        // A rotation is (nearly) a fixed point
        CHECK(distance(orthonormalize(exact), exact) <= 32 * u);
    }
    CHECK(glm_farther > cases_per_family<T> / 2);  // Gram-Schmidt keeps column 0 and pays for it elsewhere
}

TEST_CASE_TEMPLATE("polar_newton_plain: the lecture's iteration, bound (b + kappa) u", T, ROTA_TEST_SCALARS) {
    const L u = rota_test::unit_roundoff<T>;
    for (const auto& [name, generate] : families<T>()) {
        rng g(0x9020);
        worst w;
        for (int i = 0; i < cases_per_family<T> / 4; ++i) {
            const mat3<T> m = generate(g) * (i % 2 ? T(-1) : T(1));
            const svd_result<L> d = svd(cast<L>(m));
            const L kappa = d.singular_values.z == 0 ? L(0) : d.singular_values.x / std::fabs(d.singular_values.z);
            const polar_result<T> p = polar(m, polar_method::unscaled_newton);
            const L b = bound_factor(m);
            worst one;
            measure(m, p, b, one, b == 16 ? kappa : L(0));
            // its forward errors are not the documented ones: only the contract and backward error
            w.orthogonality = std::max(w.orthogonality, one.orthogonality);
            w.determinant = std::max(w.determinant, one.determinant);
            w.symmetry = std::max(w.symmetry, one.symmetry);
            w.backward = std::max(w.backward, one.backward);
            w.sign = std::max(w.sign, one.sign);
            if (b == 16) w.eigenvalue = std::max(w.eigenvalue, one.eigenvalue * b * u / ((b + kappa) * u));
        }
        require(w, name);
    }
    // On a well-conditioned matrix it converges to the same factor as polar()
    rng g(0x9021);
    for (int i = 0; i < 1000; ++i) {
        const mat3<T> m = rotation_times_stretch<T>(g, {1, 0.7L, 0.5L});
        CHECK(distance(polar(m, polar_method::unscaled_newton).rotation, polar(m).rotation) <=
              2 * 16 * u * 4);  // kappa_R <= 4
    }
}

TEST_CASE("Eigen's computeDirect polar fails for kappa ~1e3 in float; rota's does not") {
    // The refs' known limitation: S from the eigen-decomposition of M^T M squares kappa.
    rng g(0x9022);
    int eigen_bad = 0;
    L worst_rota = 0;
    const L kappa_r = 2 / (2e-3L + 1e-3L);
    for (int i = 0; i < 1000; ++i) {
        const mat3f m = rotation_times_stretch<float>(g, {1, 2e-3L, 1e-3L});
        const Eigen::Matrix3f a = to_eigen(m);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es;
        es.computeDirect(Eigen::Matrix3f(a.transpose() * a));
        const Eigen::Matrix3f s =
            es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
        const mat3f r_eigen = from_eigen(Eigen::Matrix3f(a * s.inverse()));
        const mat3<L> exact = polar(cast<L>(m), polar_method::svd).rotation;
        eigen_bad += !(frobenius_ld(cast<L>(r_eigen) - exact) <= 1e-2L);  // NaN counts as bad
        worst_rota = std::max(worst_rota, frobenius_ld(cast<L>(polar(m).rotation) - exact));
    }
    CHECK(eigen_bad > 100);
    // b u kappa_R (polar.hpp) plus the oracle's 64 u_L kappa_R
    CHECK(worst_rota <= (16 * rota_test::unit_roundoff<float> + 64 * rota_test::unit_roundoff<L>)*kappa_r);
}

TEST_CASE("Eigen's computeRotationScaling puts a reflection into S; rota keeps S positive semi-definite") {
    const Eigen::Matrix3d a = Eigen::Vector3d(-1, 2, 3).asDiagonal();
    Eigen::Matrix3d r, s;
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.linear() = a;
    t.computeRotationScaling(&r, &s);
    CHECK(r.determinant() == doctest::Approx(1));
    CHECK(s(0, 0) == doctest::Approx(-1));  // S = diag(-1, 2, 3): not positive semi-definite
    const polar_result<double> p = polar(from_eigen(a));
    CHECK(p.sign == -1.0);
    CHECK(approx_equal(p.stretch, mat3d::diagonal({1, 2, 3}), 1e-15));
    CHECK(approx_equal(p.rotation, mat3d::diagonal({1, -1, -1}), 1e-15));
}

TEST_CASE_TEMPLATE("accurate 2x2 minors: Kahan's and Dekker's a d - b c to a few ulps under cancellation", T, float,
                   double, long double) {
    const L u = rota_test::unit_roundoff<T>;
    rng g(0x9023);
    L kahan = 0, dekker = 0, dispatch = 0, between = 0;
    for (int i = 0; i < 100000; ++i) {
        const T a = g.uniform(T(-1), T(1)), d = g.uniform(T(-1), T(1)), c = g.uniform(T(0.5), T(1));
        // b c = a d (1 + delta), delta down to ~u: heavy cancellation
        const T b = static_cast<T>(ld(a) * ld(d) / ld(c) * (1 + g.uniform(L(-256), L(256)) * u));
        const T k = detail::minor_kahan(a, d, b, c), e = detail::minor_dekker(a, d, b, c),
                x = detail::accurate_minor(a, d, b, c);
        between = std::max(between, rota_test::abs_diff(k, e) / (4 * u * std::fabs(ld(k)) + L(1e-300)));
        // A reference: the long double products carry 64 bits, exact enough for float inputs
        // (48-bit products) and to 2^-64 |a d| for double, which is below u |a d - b c| while the
        // cancellation is milder than 2^9; for long double only Kahan vs Dekker is checked.
        const L exact = ld(a) * ld(d) - ld(b) * ld(c);
        const bool reference_ok =
            std::numeric_limits<T>::digits <= 24 ||
            (std::numeric_limits<T>::digits <= 53 && std::fabs(exact) * 512 >= std::fabs(ld(a) * ld(d)));
        if (!reference_ok || exact == 0) continue;
        kahan = std::max(kahan, rota_test::abs_diff(k, exact) / (2 * u * std::fabs(exact)));
        dekker = std::max(dekker, rota_test::abs_diff(e, exact) / (2 * u * std::fabs(exact)));
        dispatch = std::max(dispatch, rota_test::abs_diff(x, exact) / (2 * u * std::fabs(exact)));
    }
    CHECK(kahan <= 1);  // <= 2u (Jeannerod, Louvet and Muller 2013)
    CHECK(dispatch <= 1);
    // Dekker's products assume no FP contraction, which an FMA target in GNU mode applies; rota
    // only uses them on targets without fast FMA (accurate_minor), so they are checked there.
    if (!(detail::fast_fma<float> || detail::fast_fma<double> || detail::fast_fma<long double>)) {
        CHECK(dekker <= 1);
        CHECK(between <= 1);
    }
}
