// SPDX-License-Identifier: MIT
// Tests of rota/rotation/rotation2d.hpp: to_mat2 and rotate(angle, v) against long double cos/sin,
// angle(R) as the inverse of to_mat2, angle(M) and orthonormalize(M) certified optimal by the
// first- and second-order conditions of max trace(R^T M), GLM's 2-D rotate, is_rotation,
// angle_between and its precondition.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <cstddef>
#include <glm/gtx/matrix_transform_2d.hpp>
#include <glm/mat3x3.hpp>
#include <rota/rotation/rotation2d.hpp>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::asserts_during;
using rota_test::ld;
using rota_test::rng;

TEST_CASE_TEMPLATE("to_mat2 and rotate(angle, v): long double cos and sin; GLM's 2-D rotate; 10^4 angles", T, float,
                   double) {
    rng g(0x2d11);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_m = 0, worst_v = 0;
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(T(-10), T(10));
        const long double c = std::cos(ld(a)), s = std::sin(ld(a));
        const mat2<T> r = to_mat2(a);
        // libm's cos and sin are within 1 ulp (<= 2u for values of magnitude <= 1).
        const long double em = std::fmax(std::fmax(std::fabs(ld(r(0, 0)) - c), std::fabs(ld(r(0, 1)) + s)),
                                         std::fmax(std::fabs(ld(r(1, 0)) - s), std::fabs(ld(r(1, 1)) - c)));
        worst_m = std::fmax(worst_m, em / (2 * u));
        CHECK(em <= 2 * u);
        CHECK(r(0, 1) == -r(1, 0));
        CHECK(r(0, 0) == r(1, 1));
        const vec2<T> v{g.uniform(T(-3), T(3)), g.uniform(T(-3), T(3))};
        const vec2<T> w = rotate(a, v);
        // cos, sin within 2u each, two products and a sum: (2u + 3u) (|x| + |y|) per component.
        const long double scale = std::fabs(ld(v.x)) + std::fabs(ld(v.y));
        const long double ev = std::fmax(std::fabs(ld(w.x) - (c * ld(v.x) - s * ld(v.y))),
                                         std::fabs(ld(w.y) - (s * ld(v.x) + c * ld(v.y))));
        worst_v = std::fmax(worst_v, ev / (5 * u * scale));
        CHECK(ev <= 5 * u * scale);
        CHECK(w == to_mat2(a) * v);
        // GLM's rotate(mat3(1), a) is to_mat3(to_mat2(a)) (the same cos and sin).
        const glm::mat<3, 3, T> gr = glm::rotate(glm::mat<3, 3, T>(1), a);
        for (int col = 0; col < 3; ++col)
            for (int row = 0; row < 3; ++row) CHECK(gr[col][row] == to_mat3(r)(std::size_t(row), std::size_t(col)));
    }
    MESSAGE("to_mat2: worst error / 2u = " << double(worst_m) << "; rotate: worst error / bound = " << double(worst_v));
    CHECK(all_nan(to_mat2(rota_test::nan_v<T>())));
    CHECK(all_nan(to_mat2(std::numeric_limits<T>::infinity())));
    CHECK(all_nan(rotate(rota_test::nan_v<T>(), vec2<T>{1, 0})));
    CHECK(to_mat2(T(0)) == mat2<T>::identity());
}

TEST_CASE_TEMPLATE("angle(to_mat2(a)) is wrap_angle(a) to a few ulps; composition adds angles", T, float, double) {
    rng g(0x2d12);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(T(-3.14159), T(3.14159));
        // The matrix entries are within 2u of cos a, sin a: m10 - m01 = 2 sin a + e, m00 + m11 = 2 cos a + e'
        // with |e|, |e'| <= 4u + 2u (the sum's rounding); atan2 moves by |e| / 2 plus its own 2u: <= 6u rad.
        const long double err = std::fabs(ld(angle(to_mat2(a))) - ld(a));
        worst = std::fmax(worst, err / (6 * u));
        CHECK(err <= 6 * u);
        // The product's entries: two products of entries within 2u each, and a sum: within 6u; so the
        // atan2 arguments are within 2 * 6u + 2u, which moves the angle by 7u, plus atan2's 2u and the
        // remainder's exact reduction: 9u. Checked with 24u (the rounded a + b is not exact either: 2u).
        const T b = g.uniform(T(-3), T(3));
        CHECK(std::fabs(std::remainder(ld(angle(to_mat2(a) * to_mat2(b))) - ld(a) - ld(b), 6.283185307179586477L)) <=
              24 * u);
    }
    MESSAGE("angle(to_mat2(a)): worst error / 6u = " << double(worst));
    CHECK(angle(to_mat2(T(3.2))) < 0);  // wrapped into (-pi, pi]
    CHECK(angle(mat2<T>::zero()) == 0);
    CHECK(angle(mat2<T>::from_rows({1, 0}, {0, -1})) == 0);  // a reflection: every rotation is as near
    CHECK(std::isnan(angle(mat2<T>::from_rows({rota_test::nan_v<T>(), 0}, {0, 1}))));
}

TEST_CASE_TEMPLATE("angle(M) and orthonormalize(M): the nearest rotation, certified by max trace(R^T M); 10^4 M", T,
                   float, double) {
    rng g(0x2d13);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const mat2<T> m = mat2<T>::from_cols({g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
                                             {g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))});
        const long double p = ld(m(0, 0)) + ld(m(1, 1)), q = ld(m(1, 0)) - ld(m(0, 1));
        if (std::hypot(p, q) < 1e-3L) continue;
        const long double a = ld(angle(m));
        // f(a) = cos a p + sin a q is maximal at the angle: f'(a) = 0 and f(a) = |(p, q)| > 0. The
        // computed p and q are within 2u |.| each; atan2 adds 2u: |f'(a)| <= (4u + 2u) |(p, q)|.
        const long double slope = -std::sin(a) * p + std::cos(a) * q;
        worst = std::fmax(worst, std::fabs(slope) / (6 * u * std::hypot(p, q)));
        CHECK(std::fabs(slope) <= 6 * u * std::hypot(p, q));
        CHECK(std::cos(a) * p + std::sin(a) * q > 0);
        const mat2<T> r = orthonormalize(m);
        CHECK(is_rotation(r));
        CHECK(r == to_mat2(angle(m)));
    }
    MESSAGE("angle(M): worst |f'(a)| / bound = " << double(worst));
    CHECK(orthonormalize(mat2<T>::zero()) == mat2<T>::identity());
    CHECK(all_nan(orthonormalize(mat2<T>::from_rows({rota_test::nan_v<T>(), 0}, {0, 1}))));
}

TEST_CASE_TEMPLATE("is_rotation and angle_between of 2-D rotations; the rotation precondition", T, float, double) {
    rng g(0x2d14);
    for (int i = 0; i < 1000; ++i) {
        const T a = g.uniform(T(-3), T(3)), b = g.uniform(T(-3), T(3));
        CHECK(is_rotation(to_mat2(a)));
        const long double expected = std::fabs(std::remainder(ld(b) - ld(a), 6.283185307179586477L));
        const T d = angle_between(to_mat2(a), to_mat2(b));
        CHECK(std::fabs(ld(d) - expected) <= 32 * rota_test::unit_roundoff<T>);
        CHECK(d == angle_between(to_mat2(b), to_mat2(a)));
        CHECK(d >= 0);
    }
    CHECK_FALSE(is_rotation(mat2<T>::from_rows({1, 0}, {0, -1})));
    CHECK_FALSE(is_rotation(mat2<T>::diagonal({T(1.01), T(1.01)})));
    CHECK_FALSE(is_rotation(mat2<T>::from_rows({rota_test::nan_v<T>(), 0}, {0, 1})));
    T d = 0;
    CHECK(asserts_during([&] { d = angle_between(mat2<T>::diagonal({2, 2}), mat2<T>::identity()); }) == 1);
    CHECK(d == 0);  // with the check reported, |angle(R1^T R2)| as computed
    CHECK(asserts_during([&] {
              d = angle_between(mat2<T>::from_rows({rota_test::nan_v<T>(), 0}, {0, 1}), mat2<T>::identity());
          }) == 0);
    CHECK(std::isnan(d));
}
