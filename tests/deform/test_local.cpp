// SPDX-License-Identifier: MIT
// Tests of rota/deform/local.hpp: the local deformers' Jacobians against central differences for
// every falloff, the tight fold-over bound of the local translation, and the lecture's formula bit for
// bit.
#include <rota/rota.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "support/deform_cases.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using namespace rota_test::deform_cases;

TEST_CASE_TEMPLATE("local deformers: Jacobians against central differences, every falloff", T, float, double) {
    rng g(0xd4);
    const T h = fd_step<T>;
    fd_stats stats[4], rotation, scaling;
    const falloff shapes[4] = {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant};
    for (int set = 0; set < 48; ++set) {
        const vec3<T> c = g.vec3_in(T(-0.5), T(0.5));
        const T sigma = g.uniform(T(0.5), T(1.5));
        const vec3<T> t = g.vec3_in(T(-1), T(1));
        const falloff shape = shapes[set % 4];
        const local_translate<T> tr{c, t, sigma, shape};
        const long double tn = norm_ld(t), s = ld(sigma);
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const long double dist = norm_ld(p - c);
            if (shape == falloff::linear && (dist < 4 * ld(h) || std::fabs(dist - s) < 2 * ld(h))) continue;
            if (shape == falloff::constant && std::fabs(dist - s) < 2 * ld(h)) continue;
            // F''' = t d^3 w: Gaussian G3 / sigma^3; smooth 48 / sigma^3 (it is C^2 at d = sigma, so the
            // bound holds across it); linear 1 - d/sigma: |d^3 d / d tau^3| <= 3 / d^2 on the segment;
            // constant: 0 away from the sphere.
            check_fd(
                tr, p, c,
                [&](const vec3<T>&) {
                    switch (shape) {
                        case falloff::gaussian:
                            return tn * g3_max / (s * s * s);
                        case falloff::smooth:
                            return tn * s3_max / (s * s * s);
                        case falloff::linear:
                            return tn * 3 / (s * (dist - ld(h)) * (dist - ld(h)));
                        default:
                            return 0.0L;
                    }
                },
                stats[set % 4]);
        }
        // Gaussian rotation and scale. With phi = angle w: d^3/dtau^3 [R(phi) v] = R''' v + 3 R'' e, and
        // |R'''| <= |phi'|^3 + 3 |phi'| |phi''| + |phi'''|, |R''| <= |phi'|^2 + |phi''|.
        const T angle = g.uniform(T(-2), T(2));
        const local_rotate<T> rot{c, g.vec3_in(T(-1), T(1)), angle, sigma};
        const long double p1 = std::fabs(ld(angle)) * g1_max / s, p2 = std::fabs(ld(angle)) * g2_max / (s * s),
                          p3 = std::fabs(ld(angle)) * g3_max / (s * s * s);
        const local_scale<T> sc{c, g.vec3_in(T(0.3), T(2)), sigma};
        const long double s1 = std::fmax(std::fabs(ld(sc.scale.x) - 1),
                                         std::fmax(std::fabs(ld(sc.scale.y) - 1), std::fabs(ld(sc.scale.z) - 1)));
        for (int i = 0; i < 50; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const long double v = norm_ld(p - c) + ld(h);
            check_fd(
                rot, p, c, [&](const vec3<T>&) { return v * (p1 * p1 * p1 + 3 * p1 * p2 + p3) + 3 * (p1 * p1 + p2); },
                rotation);
            // ((s - 1) * v w)''' = (s - 1) * (w''' v + 3 w'' e).
            check_fd(
                sc, p, c, [&](const vec3<T>&) { return s1 * (g3_max * v / (s * s * s) + 3 * g2_max / (s * s)); },
                scaling);
        }
    }
    const char* names[4] = {"local_translate gaussian", "local_translate smooth", "local_translate linear",
                            "local_translate constant"};
    for (int i = 0; i < 4; ++i) {
        CHECK(stats[i].points >= 1000);
        report<T>(names[i], stats[i]);
    }
    CHECK(rotation.points >= 1000);
    CHECK(scaling.points >= 1000);
    report<T>("local_rotate", rotation);
    report<T>("local_scale", scaling);
}

// ---- the local translation's fold-over bound -------------------------------------------------------------

TEST_CASE_TEMPLATE("fold-over bound of the local translation is tight: det J crosses 0 exactly there", T, float, double,
                   long double) {
    rng g(0xdd);
    struct shape_case {
        falloff shape;
        long double worst_distance;  // where |grad w| is largest, in units of sigma
    };
    const shape_case cases[] = {
        {falloff::gaussian, 1 / std::sqrt(2.0L)}, {falloff::smooth, 1 / std::sqrt(5.0L)}, {falloff::linear, 0.5L}};
    CHECK(std::fabs(ld(fold_free_limit(falloff::gaussian, T(1))) - std::sqrt(std::exp(1.0L) / 2)) <=
          4 * rota_test::eps<T>);
    CHECK(std::fabs(ld(fold_free_limit(falloff::smooth, T(1))) - 25 * std::sqrt(5.0L) / 96) <= 4 * rota_test::eps<T>);
    CHECK(fold_free_limit(falloff::linear, T(2)) == T(2));
    for (const auto& sc : cases)
        for (int i = 0; i < 200; ++i) {
            const vec3<T> c = g.vec3_in(T(-1), T(1));
            const T sigma = g.uniform(T(0.2), T(3));
            const vec3<T> dir = g.unit_vec3<T>();
            const T limit = fold_free_limit(sc.shape, sigma);
            const vec3<T> worst = cast<T>(to_ld(c) + to_ld(dir) * (sc.worst_distance * ld(sigma)));
            // det J = 1 + grad w . t; at the worst point, grad w = -|grad w|max dir. At |t| = limit it is 0
            // up to rounding: |t| has ~3 ulps, w and grad w ~8, the sum 1 + ... one more.
            const long double tol = gamma<T>(16);
            auto det_at = [&](long double scale_t) {
                const local_translate<T> d{c, cast<T>(to_ld(dir) * (ld(limit) * scale_t)), sigma, sc.shape};
                return ld(determinant(d.jacobian(worst)));
            };
            CHECK(std::fabs(det_at(1)) <= tol * 8);
            const long double eta = 1e3L * ld(epsilon<T>) + 1e-6L;
            CHECK(det_at(1 - eta) > 0);
            CHECK(det_at(1 + eta) < 0);
            // is_fold_free agrees, and below the limit no sampled point has det J <= 0.
            const local_translate<T> below{c, cast<T>(to_ld(dir) * (ld(limit) * (1 - eta))), sigma, sc.shape};
            const local_translate<T> above{c, cast<T>(to_ld(dir) * (ld(limit) * (1 + eta))), sigma, sc.shape};
            CHECK(is_fold_free(below));
            CHECK(!is_fold_free(above));
            for (int j = 0; j < 50; ++j) {
                const vec3<T> p = c + g.vec3_in(-2 * sigma, 2 * sigma);
                CHECK(determinant(below.jacobian(p)) > T(0));
            }
        }
    // The constant falloff never folds (det J = 1) but tears; sigma <= 0 is the identity; NaN is NaN.
    CHECK(fold_free_limit(falloff::constant, T(1)) == std::numeric_limits<T>::infinity());
    CHECK(fold_free_limit(falloff::gaussian, T(0)) == std::numeric_limits<T>::infinity());
    CHECK(fold_free_limit(falloff::smooth, T(-1)) == std::numeric_limits<T>::infinity());
    CHECK(std::isnan(fold_free_limit(falloff::gaussian, std::numeric_limits<T>::quiet_NaN())));
    CHECK(!is_fold_free(local_translate<T>{{}, {std::numeric_limits<T>::quiet_NaN(), 0, 0}, T(1)}));
}

// ---- the formulas users know -------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("the lecture's local translation q = p + exp(-|p - c|^2 / sigma^2) t, bit for bit", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xde);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> c = g.vec3_in(T(-1), T(1)), t = g.vec3_in(T(-1), T(1)), p = g.vec3_in(T(-3), T(3));
        const T sigma = g.uniform(T(0.1), T(2));
        const vec3<T> d = p - c;
        const T w = std::exp(-(dot(d, d) / (sigma * sigma)));
        const vec3<T> lecture = p + t * w;
        // The same expression, bit for bit unless contracted. Then x = |d|^2 / sigma^2 differs by
        // 2 gamma_4 x between the two, the weight by that times w plus exp's two roundings (of at most
        // an ulp each, which is the subnormal spacing for the tiny weights): k = 2 gamma_6, scale =
        // (1 + x) w, plus 2 denorm_min; the point by |t| times that plus the sum's rounding, 2 u (|p| + |t|).
        const long double x = rota_test::ld(dot(d, d) / (sigma * sigma));
        const long double w_bound = 2 * gamma<T>(6) * (1 + x) * ld(w) + 2 * ld(std::numeric_limits<T>::denorm_min());
        const long double p_bound = ld(length(t)) * w_bound + 2 * rota_test::u<T> * ld(length(p) + length(t));
        if (!rota_test::same_unless_contracted(gaussian_translate(c, t, sigma).apply(p), lecture, p_bound) ||
            !rota_test::same_unless_contracted(gaussian_translate(c, t, sigma).weight(p), w, w_bound)) {
            CHECK(gaussian_translate(c, t, sigma).apply(p) == lecture);  // the first failing case only
            CHECK(gaussian_translate(c, t, sigma).weight(p) == w);
            break;
        }
    }
}
