// SPDX-License-Identifier: MIT
// Tests of rota/interpolate/spline.hpp: rotation_spline interpolates its keys, is C2 (where squad
// is only C1), has the right angular velocity and acceleration (finite differences), is invariant
// under rotating all keys, and has defined results for degenerate input.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <glm/gtx/quaternion.hpp>
#include <limits>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>
#include <rota/transform/affine.hpp>
#include <vector>

#include "support/slerp_cases.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::nan_v;
using rota_test::rng;
using rota_test::rotation_angle_between;
using ldouble = long double;
using namespace rota_test::slerp_cases;

// ---- the C2 rotation spline ------------------------------------------------------------------------------

namespace {
// phi_t(s) = log(R(t)^-1 R(t + s)) in long double from the curve's values in T.
template <class T, class F>
vec3<ldouble> offset_rotvec(const F& curve, ldouble t, ldouble s) {
    const quat<ldouble> base = cast<ldouble>(curve(static_cast<T>(t)));
    return to_rotvec(conjugate(base) * cast<ldouble>(curve(static_cast<T>(t + s))));
}
// An estimate of max |phi_t^(k)| (k = 3 or 4) on one side of t (direction +1 or -1) over
// [0, kH]: the one-sided k-th difference at a coarse step H (where rounding is negligible),
// doubled since the maximum may fall between the samples.
template <class T, class F>
ldouble derivative_scale(const F& curve, ldouble t, ldouble big_h, ldouble direction, int order) {
    static const ldouble binomial[2][5] = {{-1, 3, -3, 1, 0}, {1, -4, 6, -4, 1}};
    vec3<ldouble> sum{};
    for (int k = 0; k <= order; ++k) sum += binomial[order - 3][k] * offset_rotvec<T>(curve, t, direction * k * big_h);
    return 2 * length(sum) / std::pow(big_h, ld(order));
}
template <class T, class F>
ldouble fourth_derivative_scale(const F& curve, ldouble t, ldouble big_h, ldouble direction) {
    return derivative_scale<T>(curve, t, big_h, direction, 4);
}
}  // namespace

namespace {
template <class T>
struct spline_case {
    std::vector<T> times;
    std::vector<quat<T>> keys;
    ldouble min_duration = 1e30L, max_angle = 0;
};
template <class T>
spline_case<T> random_spline_case(rng& g, std::size_t n, ldouble max_step) {
    spline_case<T> c;
    T t = g.uniform(T(-2), T(2));
    quat<T> q = g.unit_quat<T>();
    for (std::size_t i = 0; i < n; ++i) {
        c.times.push_back(t);
        c.keys.push_back(g.uniform(0.0L, 1.0L) < 0.5L ? -q : q);
        const T step = g.uniform(T(0.2), T(1.5));
        c.min_duration = std::fmin(c.min_duration, ld(step));
        t += step;
        const ldouble angle = g.uniform(0.05L, max_step);
        c.max_angle = std::fmax(c.max_angle, angle);
        q = near_quat(g, q, angle);
    }
    return c;
}
}  // namespace

TEST_CASE_TEMPLATE("rotation_spline interpolates its keys exactly and has slerp as its two-key case", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x9e1);
    for (int n = 0; n < 1000; ++n) {
        const spline_case<T> c = random_spline_case<T>(g, 2 + static_cast<std::size_t>(n % 7), 2.5L);
        const rotation_spline<T> s(c.times.data(), c.keys.data(), c.keys.size());
        REQUIRE(s.valid());
        for (std::size_t i = 0; i < c.keys.size(); ++i) {
            const quat<T> at_key = s(c.times[i]);
            CHECK((at_key == normalize(c.keys[i]) || at_key == -normalize(c.keys[i])));
        }
        // Two keys: the natural spline of a straight line is the line: slerp at constant speed.
        const rotation_spline<T> two(c.times.data(), c.keys.data(), 2);
        for (int k = 1; k < 8; ++k) {
            const T t = c.times[0] + (c.times[1] - c.times[0]) * T(k) / T(8);
            const T fraction = (t - c.times[0]) / (c.times[1] - c.times[0]);
            // The spline applies from_rotvec(fraction * theta) to the first key: within a few ulps of
            // slerp's own error (both 16u-class per component).
            CHECK(rotation_angle_between(two(t), slerp(c.keys[0], c.keys[1], fraction)) <= 128 * u<T>);
        }
    }
}

TEST_CASE_TEMPLATE("rotation_spline: keys on one geodesic at uneven times give a constant angular velocity", T, float,
                   double) {
    rng g(0x9e2);
    for (int n = 0; n < 1000; ++n) {
        const vec3<T> omega = g.unit_vec3<T>() * g.uniform(T(0.1), T(1.5));
        const quat<T> start = g.unit_quat<T>();
        std::vector<T> times;
        std::vector<quat<T>> keys;
        T t = 0;
        for (int i = 0; i < 6; ++i) {
            times.push_back(t);
            keys.push_back(start * from_rotvec(omega * t));
            t += g.uniform(T(0.2), T(1.5));
        }
        const rotation_spline<T> s(times.data(), keys.data(), keys.size());
        for (int k = 0; k < 20; ++k) {
            const T x = g.uniform(times.front() - T(1), times.back() + T(1));
            // The exact curve is start exp(omega t); each key carries ~4u of rounding and the solve
            // reproduces the line to a few ulps per unit of angle.
            CHECK(rotation_angle_between(s(x), start * from_rotvec(omega * x)) <= 256 * u<T> * (1 + std::fabs(ld(x))));
            CHECK(length(cast<ldouble>(s.angular_velocity(x)) - cast<ldouble>(rotate(start, omega))) <= 512 * u<T> * 2);
        }
    }
}

TEST_CASE_TEMPLATE("rotation_spline is C2: one-sided second differences agree at every key; squad's do not", T, float,
                   double) {
    rng g(0x9e3);
    ldouble worst = 0;
    int squad_cases = 0, squad_detected = 0;
    for (int n = 0; n < 200; ++n) {
        const spline_case<T> c = random_spline_case<T>(g, 6, 1.5L);
        const rotation_spline<T> s(c.times.data(), c.keys.data(), c.keys.size());
        const auto spline_curve = [&](T t) { return s(t); };
        // squad through the same keys (parameter 0..1 per segment, rescaled to the key times).
        std::vector<quat<T>> keys = s.keys(), controls(keys.size());
        for (std::size_t i = 1; i + 1 < keys.size(); ++i)
            controls[i] = squad_control(keys[i - 1], keys[i], keys[i + 1]);
        const auto squad_curve = [&](T t) {
            std::size_t i = 1;
            while (i + 2 < keys.size() - 1 && t >= c.times[i + 1]) ++i;
            return squad(keys[i], keys[i + 1], controls[i], controls[i + 1],
                         (t - c.times[i]) / (c.times[i + 1] - c.times[i]));
        };
        // A C2 curve has phi''(0-) = phi''(0+) for phi(h) = log(R(t_i)^-1 R(t_i + h)). The
        // second-order one-sided difference (2 phi(0) - 5 phi(h) + 4 phi(2h) - phi(3h)) / h^2 has
        // truncation error (11/12) h^2 |phi^(4)| and rounding error 12 (12u) / h^2 (each rotation
        // within ~12u in T: the cubic 3u, from_rotvec 4u, the product with the key 4u);
        // h = (157u / M4)^(1/4) balances them, M4 estimated per side.
        const auto check_key = [&](const auto& curve, ldouble ti, ldouble m4) {
            const ldouble h = std::pow(157 * u<T> / m4, 0.25L);
            const auto second = [&](ldouble step) {
                vec3<ldouble> p[4];
                for (int k = 0; k < 4; ++k) p[k] = offset_rotvec<T>(curve, ti, k * step);
                return (2 * p[0] - 5 * p[1] + 4 * p[2] - p[3]) / (step * step);
            };
            const ldouble tolerance = 2 * ((11.0L / 12) * h * h * m4 + 144 * u<T> / (h * h));
            return length(second(h) - second(-h)) / tolerance;
        };
        const ldouble big_h = c.min_duration / 8;
        for (std::size_t i = 1; i + 1 < c.keys.size(); ++i) {
            const ldouble ti = ld(c.times[i]);
            const ldouble m4 = std::fmax(fourth_derivative_scale<T>(spline_curve, ti, big_h, 1),
                                         fourth_derivative_scale<T>(spline_curve, ti, big_h, -1));
            const ldouble ratio = check_key(spline_curve, ti, m4);
            worst = std::fmax(worst, ratio);
            CHECK(ratio <= 1);
        }
        // The same check at squad's second key finds its jump in angular acceleration.
        const ldouble t2 = ld(c.times[2]);
        const ldouble m4_squad = std::fmax(fourth_derivative_scale<T>(squad_curve, t2, big_h, 1),
                                           fourth_derivative_scale<T>(squad_curve, t2, big_h, -1));
        ++squad_cases;
        if (check_key(squad_curve, t2, m4_squad) > 1) ++squad_detected;
    }
    MESSAGE("rotation_spline<", sizeof(T), ">: worst C2 jump / estimate ", static_cast<double>(worst),
            "; squad's jump detected in ", squad_detected, " of ", squad_cases, " cases");
    // double resolves every squad jump; float (u = 6e-8) most of them.
    CHECK(squad_detected >= (std::is_same_v<T, double> ? squad_cases : squad_cases / 2));
}

TEST_CASE_TEMPLATE("rotation_spline: angular velocity and acceleration match finite differences of the rotation", T,
                   float, double) {
    rng g(0x9e4);
    for (int n = 0; n < 500; ++n) {
        const spline_case<T> c = random_spline_case<T>(g, 5, 2.0L);
        const rotation_spline<T> s(c.times.data(), c.keys.data(), c.keys.size());
        const auto curve = [&](T x) { return s(x); };
        const auto velocity = [&](ldouble x) { return cast<ldouble>(s.angular_velocity(static_cast<T>(x))); };
        const ldouble big_h = c.min_duration / 8;
        for (int k = 0; k < 20; ++k) {
            // Inside a segment, away from the keys: there the angular jerk jumps, and a difference
            // stencil across a key would be only first-order accurate (the C2 test covers the keys).
            const std::size_t i = static_cast<std::size_t>(k) % (c.keys.size() - 1);
            const ldouble t = ld(c.times[i] + (c.times[i + 1] - c.times[i]) * g.uniform(T(0.3), T(0.7)));
            // The velocity against central differences of the rotation: truncation h^2 |f'''| / 6
            // with f''' the third derivative of the rotation, M3 estimated by coarse differences
            // around t; rounding 2 (12u) / 2h (each rotation within 12u, as above);
            // h = (36u / M3)^(1/3) balances them.
            const auto scale = [&](int order) {
                return std::fmax(derivative_scale<T>(curve, t - 2 * big_h, big_h, 1, order),
                                 derivative_scale<T>(curve, t + 2 * big_h, big_h, -1, order)) +
                       1;
            };
            const ldouble m3 = scale(3);
            const ldouble h = std::cbrt(36 * u<T> / m3);
            const vec3<ldouble> w = velocity(t);
            const vec3<ldouble> w_fd = angular_velocity_fd<T>(curve, t, h);
            CHECK(length(w - w_fd) <= 2 * (h * h * m3 / 6 + 12 * u<T> / h) + 16 * u<T> * length(w));
            // The acceleration against central differences of the (just checked) velocity, with its
            // own step: truncation h^2 |omega'''| / 6, |omega'''| estimated (doubled) by the third
            // difference of the velocity at the coarse step D / 16, rounding 2 (64u (|omega| + 1)) / 2h
            // (each velocity within ~64u of its size: the cubic's terms, each up to a few |omega|,
            // cancel in its derivative); h = (192u (|omega| + 1) / M)^(1/3).
            const ldouble hh = c.min_duration / 16;
            const ldouble jerk = 2 *
                                     length(velocity(t + 1.5L * hh) - 3 * velocity(t + 0.5L * hh) +
                                            3 * velocity(t - 0.5L * hh) - velocity(t - 1.5L * hh)) /
                                     (hh * hh * hh) +
                                 1;
            const ldouble ha = std::cbrt(192 * u<T> * (length(w) + 1) / jerk);
            const ldouble after = ld(static_cast<T>(t + ha)), before = ld(static_cast<T>(t - ha));
            const vec3<ldouble> a_fd = (velocity(after) - velocity(before)) / (after - before);
            const vec3<ldouble> a = cast<ldouble>(s.angular_acceleration(static_cast<T>(t)));
            CHECK(length(a - a_fd) <=
                  2 * (ha * ha * jerk / 6 + 64 * u<T> * (length(w) + 1) / ha) + 16 * u<T> * length(a));
        }
        // Natural ends: zero angular acceleration at the first and last key, and a constant
        // angular velocity beyond them.
        CHECK(length(cast<ldouble>(s.angular_acceleration(c.times.front()))) == 0);
        const T after = c.times.back() + T(2);
        CHECK(length(cast<ldouble>(s.angular_velocity(after)) - cast<ldouble>(s.angular_velocity(c.times.back()))) <=
              64 * u<T> * (1 + length(cast<ldouble>(s.angular_velocity(after)))));
    }
}

TEST_CASE_TEMPLATE("rotation_spline is invariant under rotating all keys, and defined for degenerate input", T, float,
                   double) {
    rng g(0x9e5);
    for (int n = 0; n < 1000; ++n) {
        const spline_case<T> c = random_spline_case<T>(g, 5, 2.0L);
        const quat<T> r = g.unit_quat<T>();
        std::vector<quat<T>> left(c.keys.size()), right(c.keys.size());
        for (std::size_t i = 0; i < c.keys.size(); ++i) left[i] = r * c.keys[i], right[i] = c.keys[i] * r;
        const rotation_spline<T> s(c.times.data(), c.keys.data(), c.keys.size()),
            sl(c.times.data(), left.data(), left.size()), sr(c.times.data(), right.data(), right.size());
        const T t = g.uniform(c.times.front(), c.times.back());
        // The products add ~4u to each key; the solve carries it over with a factor of order one.
        CHECK(rotation_angle_between(sl(t), r * s(t)) <= 1024 * u<T>);
        CHECK(rotation_angle_between(sr(t), s(t) * r) <= 1024 * u<T>);
    }
    const rotation_spline<T> empty;
    CHECK(empty(T(1)) == quat<T>::identity());
    CHECK(empty.valid());
    const T t1[1] = {T(3)};
    const quat<T> k1[1] = {quat<T>{0, 0, 0, 2}};
    const rotation_spline<T> single(t1, k1, 1);
    CHECK(single(T(-5)) == quat<T>::identity());
    CHECK(single.angular_velocity(T(0)) == vec3<T>{});
    const T bad_times[3] = {0, 1, 1};
    const quat<T> keys[3] = {quat<T>{}, normalize(quat<T>{1, 0, 0, 1}), normalize(quat<T>{0, 1, 0, 1})};
    const rotation_spline<T> bad(bad_times, keys, 3);
    CHECK_FALSE(bad.valid());
    CHECK(std::isnan(bad(T(0.5)).w));
    const T nan_times[2] = {0, nan_v<T>()};
    CHECK_FALSE(rotation_spline<T>(nan_times, keys, 2).valid());
    const T good_times[3] = {0, 1, 2};
    const quat<T> nan_keys[3] = {quat<T>{}, quat<T>{nan_v<T>(), 0, 0, 1}, quat<T>{}};
    CHECK(std::isnan(rotation_spline<T>(good_times, nan_keys, 3)(T(0.5)).w));
    CHECK(std::isnan(rotation_spline<T>(good_times, keys, 3)(nan_v<T>()).w));
}
