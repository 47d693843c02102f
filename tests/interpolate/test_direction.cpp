// SPDX-License-Identifier: MIT
// Tests of rota/interpolate/direction.hpp against closed forms in long double: slerp of unit vectors
// against Shoemake's sin((1 - t) theta) / sin theta u + sin(t theta) / sin theta v, its exact ends,
// constant angular speed, extrapolation and (nearly) antiparallel inputs; rotate_towards of vectors
// and of quaternions against the step they must take (angle from `from` = the step, angle to `to` =
// theta - step; Unity's slerp(from, to, step / theta) for quaternions), exact `to`, negative steps
// that stop at the antipode, infinities, NaN and the unit preconditions.
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/interpolate/direction.hpp>

#include "support/slerp_cases.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::asserts_during;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;

namespace {
using vld = vec3<long double>;
constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

// The angle between two vectors in long double, accurate at every angle (atan2 of |a x b| and a . b).
long double angle_ld(const vld& a, const vld& b) {
    return std::atan2(length(cross(a, b)), dot(a, b));
}

// A unit v at a random angle from u: uniform in (0, pi - 0.01) or tiny (1e-9 .. 1e-2).
template <class T>
vec3<T> unit_at_random_angle(rng& g, const vec3<T>& u, long double& theta) {
    theta = g.uniform(0.0, 1.0) < 0.7 ? g.uniform(0.0L, pi_ld - 0.01L) : std::pow(10.0L, g.uniform(-9.0L, -2.0L));
    const vld a = cast<long double>(u);
    const vld e = normalize(cross(a, cast<long double>(g.unit_vec3<T>())));
    return cast<T>(a * std::cos(theta) + e * std::sin(theta));
}
}  // namespace

TEST_CASE_TEMPLATE("slerp(u, v, t) of directions: Shoemake's formula in long double; 10^4 pairs, t in [-0.5, 1.5]", T,
                   float, double) {
    rng g(0x5e01);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.unit_vec3<T>();
        long double ignored;
        const vec3<T> b = unit_at_random_angle(g, a, ignored);
        const T t = g.uniform(T(-0.5), T(1.5));
        // The reference on the inputs' directions: the weights reach 1 / sin(theta) ~ 100 when
        // extrapolating near pi, and would amplify the inputs' distance from unit length (<= 2u).
        const vld al = normalize(cast<long double>(a)), bl = normalize(cast<long double>(b));
        const long double theta = angle_ld(al, bl);
        const vld ref = theta == 0 ? al
                                   : al * (std::sin((1 - ld(t)) * theta) / std::sin(theta)) +
                                         bl * (std::sin(ld(t) * theta) / std::sin(theta));
        // theta within 6u absolute (|u - v| and |u + v| within 2u relative each, atan2's argument 4u,
        // damped by r / (1 + r^2) <= 1/2, atan2's own u, doubled); e within 6u (a normalised cross
        // product, and one more); t theta within |t| (6 + theta) u, its cos and sin 2u more; the
        // combination 2u; the inputs' distance from unit length (<= 2u) enters the reference, not e:
        // (12 + |t| (6 + theta)) u per component.
        const long double bound = (12 + std::fabs(ld(t)) * (6 + theta)) * u;
        const long double err = max_error(slerp(a, b, t), ref);
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
    }
    MESSAGE("slerp(vec3): worst error / bound = " << double(worst));
}

TEST_CASE_TEMPLATE("slerp(u, v, t): exact ends, constant angular speed, extrapolation, antiparallel inputs", T, float,
                   double) {
    rng g(0x5e02);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 5000; ++i) {
        const vec3<T> a = g.unit_vec3<T>();
        long double theta;
        const vec3<T> b = unit_at_random_angle(g, a, theta);
        CHECK(slerp(a, b, T(0)) == a);
        CHECK(slerp(a, b, T(1)) == b);
        const T t = g.uniform(T(0), T(1));
        const vld m = cast<long double>(slerp(a, b, t)), al = cast<long double>(a), bl = cast<long double>(b);
        const long double th = angle_ld(al, bl);
        // The angle from a is t theta and the angle to b (1 - t) theta, to the bound above (t <= 1).
        CHECK(std::fabs(angle_ld(al, m) - ld(t) * th) <= (18 + th) * u);
        CHECK(std::fabs(angle_ld(m, bl) - (1 - ld(t)) * th) <= (18 + th) * u);
        CHECK(std::fabs(length(m) - 1) <= 8 * u);
    }
    // Extrapolation: t = 2 turns u by twice the angle; t = -1 the other way.
    const vec3<T> x{1, 0, 0}, y{0, 1, 0};
    CHECK(max_error(slerp(x, y, T(2)), vec3<T>{-1, 0, 0}) <= 8 * u);
    CHECK(max_error(slerp(x, y, T(-1)), vec3<T>{0, -1, 0}) <= 8 * u);
    CHECK(slerp(x, x, T(0.3)) == x);
    // Exactly antiparallel: the half-turn about any_perpendicular(u), as rotation_between(u, -u),
    // whose path passes through any_perpendicular(u) x u.
    const vec3<T> z{0, 0, 1};
    CHECK(max_error(slerp(z, -z, T(0.5)), cross(any_perpendicular(z), z)) <= 4 * u);
    CHECK(max_error(slerp(x, -x, T(0.5)), cross(any_perpendicular(x), x)) <= 4 * u);
    CHECK(max_error(slerp(x, -x, T(0.5)), rotate(slerp(quat<T>{}, rotation_between(x, -x), T(0.5)), x)) <= 8 * u);
    // Nearly antiparallel (1e-6 .. 1e-3 rad from pi): still in the plane of u and v, at t theta.
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> a = g.unit_vec3<T>();
        const vld al = cast<long double>(a);
        const vld e = normalize(cross(al, cast<long double>(g.unit_vec3<T>())));
        const long double gap = std::pow(10.0L, g.uniform(-6.0L, -3.0L));
        const vec3<T> b = cast<T>(al * std::cos(pi_ld - gap) + e * std::sin(pi_ld - gap));
        const vld bl = cast<long double>(b);
        const long double th = angle_ld(al, bl);
        const T t = g.uniform(T(0), T(1));
        const vld m = cast<long double>(slerp(a, b, t));
        CHECK(std::fabs(angle_ld(al, m) - ld(t) * th) <= 20 * u);
        // The plane of the rounded a and b, normal to a x b = a x (a + b): the second form in long
        // double (a + b is exact there and a x (a + b) does not cancel; a x b would, to ~1e-19 / gap).
        const vld normal = normalize(cross(al, al + bl));
        CHECK(std::fabs(dot(m, normal)) <= 20 * u);
    }
}

TEST_CASE_TEMPLATE("slerp(u, v, t): NaN and infinity give NaN; non-unit directions trip the precondition", T, float,
                   double) {
    const T nan = rota_test::nan_v<T>(), inf = std::numeric_limits<T>::infinity();
    const vec3<T> x{1, 0, 0}, y{0, 1, 0};
    CHECK(all_nan(slerp(vec3<T>{nan, 0, 0}, y, T(0.5))));
    CHECK(all_nan(slerp(x, vec3<T>{0, inf, 0}, T(0.5))));
    CHECK(all_nan(slerp(x, y, nan)));
    CHECK(all_nan(slerp(x, y, inf)));
    CHECK(all_nan(slerp(vec3<T>{nan, 0, 0}, y, T(1))));  // NaN in, NaN out: also at the exact end
    vec3<T> r;
    CHECK(asserts_during([&] { r = slerp(vec3<T>{2, 0, 0}, y, T(0.5)); }) == 1);
    CHECK(asserts_during([&] { r = slerp(vec3<T>{}, y, T(0.5)); }) == 1);
    CHECK(asserts_during([&] { r = slerp(vec3<T>{nan, 0, 0}, y, T(0.5)); }) == 0);
}

TEST_CASE_TEMPLATE("rotate_towards(from, to, max_angle) of directions: the step, exact `to`, negative steps", T, float,
                   double) {
    rng g(0x5e03);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.unit_vec3<T>();
        long double ignored;
        const vec3<T> b = unit_at_random_angle(g, a, ignored);
        const vld al = normalize(cast<long double>(a)), bl = normalize(cast<long double>(b));
        const long double theta = angle_ld(al, bl);
        const T step = g.uniform(T(-3.5), T(3.5));
        const vec3<T> r = rotate_towards(a, b, step);
        if (ld(step) >= theta + 8 * u) {
            CHECK(r == b);
        } else if (ld(step) <= theta - pi_ld - 8 * u) {
            CHECK(r == -b);
        } else if (std::fabs(ld(step)) > 8 * u && std::fabs(ld(step) - theta) > 8 * u &&
                   std::fabs(ld(step) - theta + pi_ld) > 8 * u) {
            // The exact step: Shoemake's formula at t = step / theta (for theta > 0), on the great circle.
            const vld ref =
                al * (std::sin(theta - ld(step)) / std::sin(theta)) + bl * (std::sin(ld(step)) / std::sin(theta));
            // slerp's bound with the exact step in place of t theta: (12 + 2 |step|) u.
            if (theta > 1e-3L) CHECK(max_error(r, ref) <= (12 + 2 * std::fabs(ld(step))) * u);
            const vld rl = cast<long double>(r);
            CHECK(std::fabs(angle_ld(al, rl) - std::fabs(ld(step))) <= (12 + 2 * std::fabs(ld(step))) * u);
            CHECK(std::fabs(angle_ld(rl, bl) - (theta - ld(step))) <= (18 + 2 * (theta + std::fabs(ld(step)))) * u);
        }
    }
    const T inf = std::numeric_limits<T>::infinity(), nan = rota_test::nan_v<T>();
    const vec3<T> x{1, 0, 0}, y{0, 1, 0};
    CHECK(rotate_towards(x, y, inf) == y);
    CHECK(rotate_towards(x, y, -inf) == -y);
    CHECK(rotate_towards(x, x, T(0)) == x);
    CHECK(rotate_towards(x, y, T(0)) == x);  // cos(0) x + sin(0) e
    CHECK(all_nan(rotate_towards(x, y, nan)));
    CHECK(all_nan(rotate_towards(vec3<T>{nan, 0, 0}, y, T(1))));
    // from = to with a negative step: away about any_perpendicular(from), through -(p x from).
    CHECK(max_error(rotate_towards(x, x, -half_pi<T>), -cross(any_perpendicular(x), x)) <= 4 * u);
    // Antiparallel with a positive step: about any_perpendicular(from) as well, through p x from.
    CHECK(max_error(rotate_towards(x, -x, half_pi<T>), cross(any_perpendicular(x), x)) <= 4 * u);
    vec3<T> r;
    CHECK(asserts_during([&] { r = rotate_towards(vec3<T>{0, 0, 3}, y, T(0.1)); }) == 1);
}

TEST_CASE_TEMPLATE("rotate_towards(q_from, q_to, max_angle) of orientations: Unity's definition, exact `to`", T, float,
                   double) {
    rng g(0x5e04);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const long double theta = rota_test::rotation_angle_between(a, b);
        const T step = g.uniform(T(-3.5), T(3.5));
        const quat<T> r = rotate_towards(a, b, step);
        if (ld(step) >= theta + 16 * u) {
            CHECK(r == b);
            continue;
        }
        if (std::fabs(ld(step) - theta) <= 16 * u) continue;  // which branch is taken is rounding
        // Unity: SlerpUnclamped(from, to, step / theta), stopping at a half-turn from `to`.
        const long double s = std::fmax(ld(step), theta - pi_ld);
        const auto ref = rota_test::slerp_cases::reference_slerp(a, b, s / theta);
        const long double angle_from = rota_test::rotation_angle_between(a, r);
        const long double angle_to = rota_test::rotation_angle_between(r, b);
        // slerp's error (18u per weighted component, float ~3e-7 rad) amplified by |t| <= 1 / theta
        // for extrapolation (the libm path's weights sin(t W) / sin W); the rounded step / theta: u.
        const long double bound = 40 * u * (1 + std::fabs(s / theta));
        const long double err = std::fmin(max_error(r, ref.q), max_error(-r, ref.q));
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        CHECK(std::fabs(angle_from - std::fabs(s)) <= 4 * bound);
        CHECK(std::fabs(angle_to - (theta - s)) <= 4 * bound);
    }
    MESSAGE("rotate_towards(quat): worst error / bound = " << double(worst));
    const T inf = std::numeric_limits<T>::infinity(), nan = rota_test::nan_v<T>();
    const quat<T> a = rotation_x(T(0.5)), b = rotation_y(T(1));
    CHECK(rotate_towards(a, b, inf) == b);
    CHECK(rotate_towards(a, -b, inf) == -b);
    CHECK(rotate_towards(a, a, T(-1)) == a);
    CHECK(rotate_towards(a, -a, T(-1)) == -a);
    CHECK(std::fabs(rota_test::rotation_angle_between(rotate_towards(a, b, -inf), b) - pi_ld) <= 64 * u);
    CHECK(all_nan(rotate_towards(a, b, nan)));
    CHECK(all_nan(rotate_towards(quat<T>{nan, 0, 0, 1}, b, T(1))));
    // The shortest path does not depend on the sign of `to`.
    CHECK(rota_test::rotation_angle_between(rotate_towards(a, b, T(0.2)), rotate_towards(a, -b, T(0.2))) <= 64 * u);
    quat<T> r;
    CHECK(asserts_during([&] { r = rotate_towards(quat<T>{0, 0, 0, 2}, b, T(0.1)); }) == 1);
}
