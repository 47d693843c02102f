// SPDX-License-Identifier: MIT
// Tests of rota/interpolate/rotation.hpp against GLM, Eigen and a long double reference: lerp (the
// lecture's counter-examples), nlerp, slerp (exact ends, constant speed, error bounds, extrapolation,
// bad input), slerp_fast's stated error, slerp_no_flip against glm::mix, the chordal mean, and squad
// with Shoemake's control points. Error estimates: tests/support/slerp_cases.hpp.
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
using rota_test::all_nan;
using rota_test::gamma;
using rota_test::ld;
using rota_test::max_error;
using rota_test::nan_v;
using rota_test::rng;
using rota_test::rotation_angle_between;
using ldouble = long double;
using namespace rota_test::slerp_cases;

namespace {
template <class T>
glm::qua<T> glm_q(const quat<T>& q) {
    return to_glm(q);
}
}  // namespace

// The constexpr helpers are usable in constant expressions.
static_assert(lerp(mat3f::identity(), mat3f::zero(), 0.25f)(1, 1) == 0.75f);
static_assert(lerp(mat4d::identity(), mat4d::zero(), 1.0)(3, 3) == 0.0);
namespace {
constexpr double test_coefficients[5] = {1, 2, 3, 4, 5};
}
// Estrin's scheme is exact on small integers: 1 + 2x + 3x^2 + 4x^3 + 5x^4 at x = 2 is 129.
static_assert(detail::polynomial(test_coefficients, 2.0) == 129.0);
static_assert(detail::polynomial(detail::slerp_coefficients<double>::sinc().c, 0.0) ==
              detail::slerp_coefficients<double>::sinc().c[0]);

// ---- lerp: the lecture's counter-examples -----------------------------------------------------------

TEST_CASE_TEMPLATE("lerp of rotation matrices is exact at the ends but is not a rotation in between", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x1e1);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> qa = g.unit_quat<T>(), qb = g.unit_quat<T>();
        const mat3<T> r1 = to_mat3(qa), r2 = to_mat3(qb);
        CHECK(lerp(r1, r2, T(0)) == r1);
        CHECK(lerp(r1, r2, T(1)) == r2);
        // det((R1 + R2) / 2) = det(R1) det((I + R) / 2) with R = R1^T R2 a rotation by a: the
        // eigenvalues of (I + R) / 2 are 1 and (1 + e^(+-ia)) / 2, so the determinant is
        // cos^2(a / 2) < 1 unless R1 = R2: the midpoint shrinks; it is not a rotation.
        const mat3<T> mid = lerp(r1, r2, T(0.5));
        const ldouble expected = std::pow(std::cos(rotation_angle_between(qa, qb) / 2), 2.0L);
        // Entries of to_mat3(q) are within ~8u of the exact rotation's, the lerp adds 2u, and the
        // determinant's 6 triple products (each |.| <= 1) add 3u each: 6 * (3 * 10u + 3u) < 256u.
        CHECK(rota_test::abs_diff(determinant(mid), expected) <= 256 * u<T>);
    }
    // The lecture's extreme case: half-way to a half-turn is singular.
    const mat3<T> half_turn = rota_test::rz(pi<T>);
    CHECK(std::abs(determinant(lerp(mat3<T>::identity(), half_turn, T(0.5)))) <= 4 * epsilon<T>);
    // mat4 too, component-wise.
    const mat4<T> m1 = to_mat4(mat3<T>::identity(), vec3<T>{1, 2, 3}), m2 = to_mat4(half_turn, vec3<T>{3, 2, 1});
    CHECK(lerp(m1, m2, T(0.25)).col[3] == vec4<T>{T(1.5), 2, T(2.5), 1});
}

TEST_CASE_TEMPLATE("lerp of quaternions: matches glm::lerp, leaves the unit sphere, ignores the short way", T, float,
                   double) {
    rng g(0x1e2);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const T t = g.uniform(T(0), T(1));
        // glm::lerp is x (1 - a) + y a: the same products and sum, so identical.
        CHECK(lerp(a, b, t) == from_glm(glm::lerp(glm_q(a), glm_q(b), t)));
        // |lerp(a, b, 1/2)| = cos(W / 2) < 1 for a != b: not a unit quaternion.
        const ldouble w = 2 * std::atan2(length(cast<ldouble>(a - b)), length(cast<ldouble>(a + b)));
        CHECK(rota_test::abs_diff(length(lerp(a, b, T(0.5))), std::cos(w / 2)) <= 4 * u<T>);
    }
    // No shortest-path flip: between q and -q (the same rotation) lerp passes through zero.
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    CHECK(lerp(q, -q, T(0.5)) == quat<T>{0, 0, 0, 0});
}

// ---- nlerp ----------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("nlerp: unit, shortest arc, the ends are the normalised keys", T, ROTA_TEST_SCALARS) {
    rng g(0x2e1);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const T t = g.uniform(T(0), T(1));
        const quat<T> q = nlerp(a, b, t);
        // normalize() is within gamma_8 of unit (test_quat.cpp).
        CHECK(rota_test::abs_diff(length(q), 1) <= gamma<T>(8));
        // The ends: normalize's bits where multiply-adds are not contracted (x86-64 at -O2); where
        // the compiler contracts them (aarch64, -march=x86-64-v3) |q|^2 may round differently in
        // the two functions: within 1 u per component.
        REQUIRE(max_error(nlerp(a, b, T(0)), normalize(a)) <= 2 * u<T>);
        REQUIRE(max_error(nlerp(a, b, T(1)), normalize(dot(a, b) < 0 ? -b : b)) <= 2 * u<T>);
#if !defined(__FP_FAST_FMA) && !defined(__FP_FAST_FMAF) && !defined(__aarch64__)
        REQUIRE(nlerp(a, b, T(0)) == normalize(a));
        REQUIRE(nlerp(a, b, T(1)) == normalize(dot(a, b) < 0 ? -b : b));
#endif
        // On the short arc: the same great circle as slerp, and within the angle of the keys.
        const ldouble total = rotation_angle_between(a, b);
        CHECK(rotation_angle_between(a, q) + rotation_angle_between(q, b) <= total + 64 * u<T>);
        // Invariant to the sign of either key (as a rotation).
        CHECK(rotation_angle_between(nlerp(a, -b, t), q) <= 16 * u<T>);
    }
    CHECK(nlerp(quat<T>{0, 0, 0, 0}, quat<T>{0, 0, 0, 0}, T(0.5)) == quat<T>{0, 0, 0, 0});  // normalize(0)
}

TEST_CASE_TEMPLATE("nlerp against glm::fastMix (which does not flip) and the constant-speed defect", T, float, double) {
    rng g(0x2e2);
    for (int n = 0; n < 10000; ++n) {
        quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        if (dot(a, b) < 0) b = -b;
        const T t = g.uniform(T(0), T(1));
        // On the same side both normalise (1 - t) a + t b: a few roundings apart.
        CHECK(approx_equal(nlerp(a, b, t), from_glm(glm::fastMix(glm_q(a), glm_q(b), t)), T(2 * gamma<T>(10))));
        // glm::fastMix takes the long way when the dot product is negative.
        const quat<T> long_way = from_glm(glm::fastMix(glm_q(a), glm_q(-b), T(0.5)));
        const ldouble expected_long = 2 * pi<ldouble> - rotation_angle_between(a, b);
        if (rotation_angle_between(a, b) > 0.1L)
            CHECK(rotation_angle_between(a, long_way) + rotation_angle_between(long_way, b) >= expected_long - 1e-3L);
    }
    // The lecture's "angular speed is not constant": at t = 1/4 between the identity and a half-turn
    // nlerp has turned atan(1/3) * 2 = 36.87 degrees instead of 45.
    const quat<T> half_turn{1, 0, 0, 0};
    CHECK(rota_test::abs_diff(angle(nlerp(quat<T>::identity(), half_turn, T(0.25))), 2 * std::atan(1.0L / 3)) <=
          16 * u<T>);
}

// ---- slerp ------------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("slerp matches the long double reference on 10^5 random pairs, close pairs and tiny angles", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x3e1);
    ldouble worst = 0, worst_rotation = 0;
    for (int n = 0; n < 100000; ++n) {
        const quat<T> a = g.unit_quat<T>();
        quat<T> b;
        switch (n % 4) {
            case 0:
                b = g.unit_quat<T>();
                break;  // anywhere
            case 1:
                b = near_quat(g, a, std::pow(10.0L, g.uniform(-4.0L, -0.5L)));
                break;  // close keys
            case 2:
                b = near_quat(g, a, std::pow(10.0L, g.uniform(-12.0L, -4.0L)));
                break;  // tiny angles
            default:
                b = near_quat(g, a, pi<ldouble> - std::pow(10.0L, g.uniform(-6.0L, 0.0L)));  // near 180 deg
        }
        const T t = g.uniform(T(0), T(1));
        const slerp_reference r = reference_slerp(a, b, ld(t));
        const quat<T> q = slerp(a, b, t);
        const ldouble ratio = worst_ratio(q, r, input_drift(a, b));
        worst = std::fmax(worst, ratio);
        CHECK(ratio <= 1);
        worst_rotation = std::fmax(worst_rotation, rotation_angle_between(q, r.q));
    }
    MESSAGE("slerp<", sizeof(T), ">: worst error / estimate ", static_cast<double>(worst), ", worst rotation error ",
            static_cast<double>(worst_rotation), " rad");
    // The targets: GLM/Eigen level in float (2.9e-7 rad measured for both), 1e-15 in double.
    if constexpr (std::is_same_v<T, float>) CHECK(worst_rotation <= 3.6e-7L);
    if constexpr (std::is_same_v<T, double>) CHECK(worst_rotation <= 1e-15L);
}

TEST_CASE_TEMPLATE("slerp: exact endpoints, unit norm, constant angular speed", T, ROTA_TEST_SCALARS) {
    rng g(0x3e2);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = n % 2 ? g.unit_quat<T>() : near_quat(g, a, g.uniform(0.0L, 0.1L));
        const quat<T> b_short = dot(a, b) < 0 ? -b : b;
        CHECK(slerp(a, b, T(0)) == a);
        const quat<T> end = slerp(a, b, T(1));
        CHECK((end == b || end == -b));
        // Equal steps give equal angles: 8 steps of total / 8. Each sample is within the estimate
        // e (rotation error <= 2 |dq| <= 4 max_i e_i) of the exact point, so each step within twice that.
        const ldouble total = rotation_angle_between(a, b_short);
        quat<T> previous = a;
        for (int k = 1; k <= 8; ++k) {
            const T t = T(k) / T(8);
            const quat<T> q = slerp(a, b, t);
            const slerp_reference r = reference_slerp(a, b, ld(t));
            const ldouble e = 2 * slerp_tolerance<T>(r, 1, 1, input_drift(a, b));
            CHECK(rota_test::abs_diff(length(q), 1) <= e);
            CHECK(std::fabs(rotation_angle_between(previous, q) - total / 8) <= 8 * e);
            previous = q;
        }
    }
}

TEST_CASE_TEMPLATE("slerp agrees with glm::slerp and Eigen's Quaternion::slerp within both error estimates", T, float,
                   double) {
    rng g(0x3e3);
    for (int n = 0; n < 20000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = n % 2 ? g.unit_quat<T>() : near_quat(g, a, g.uniform(0.0L, 0.2L));
        const T t = g.uniform(T(0), T(1));
        const slerp_reference r = reference_slerp(a, b, ld(t));
        const quat<T> q = slerp(a, b, t);
        // GLM and Eigen: acos of the clamped dot, three libm sines (1 ulp each) and a division or
        // two: weights within about 6u, the same combination error: the same form of estimate.
        // Their lerp fallback at cos > 1 - epsilon is off slerp by at most W^2 / 8 < epsilon / 4.
        const quat<T> glm_result = from_glm(glm::slerp(glm_q(a), glm_q(b), t));
        const quat<T> eigen_result = from_eigen(to_eigen(a).slerp(t, to_eigen(b)));
        const ldouble drift = input_drift(a, b);
        CHECK(worst_ratio(glm_result, r, drift) <= 1);
        CHECK(worst_ratio(eigen_result, r, drift) <= 1);
        CHECK(worst_ratio(q, r, drift) <= 1);
    }
}

TEST_CASE_TEMPLATE("slerp at dot = +-1, q against -q, and the sign symmetries", T, ROTA_TEST_SCALARS) {
    rng g(0x3e4);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const T t = g.uniform(T(-0.5), T(1.5));
        // Equal keys (dot = 1) and opposite keys (dot = -1, the same rotation): the key, no NaN.
        // (1 - t) a + t a rounds to within 2u |a| (3u outside [0, 1], where |1 - t| + |t| <= 2).
        CHECK(approx_equal(slerp(a, a, t), a, T(6 * u<T>)));
        CHECK(approx_equal(slerp(a, -a, t), a, T(6 * u<T>)));
        // q2 and -q2 are the same rotation: the same result, bit for bit (the kernel uses |a . b|
        // and the shorter chord, and flips the weight's sign with the dot product's).
        if (t >= 0 && t <= 1) {
            CHECK(slerp(a, -b, t) == slerp(a, b, t));
            CHECK(slerp(-a, b, t) == -slerp(a, b, t));
        } else {
            CHECK(rotation_angle_between(slerp(a, -b, t), slerp(a, b, t)) <= 64 * u<T>);
        }
    }
    // The smallest non-zero angles keep their relative accuracy: from the identity to a rotation by
    // theta about x, slerp at t turns by t theta to a few ulps (acos of the dot would give 0 or
    // a value off by far more than theta below 1e-4 in float).
    for (ldouble theta = 1e-30L; theta < 1; theta *= 7) {
        const quat<T> r = cast<T>(quat<ldouble>{std::sin(theta / 2), 0, 0, std::cos(theta / 2)});
        const ldouble exact_theta = 2 * std::atan2(ld(r.x), ld(r.w));
        for (T t : {T(0.125), T(0.5), T(0.9)}) {
            const quat<T> q = slerp(quat<T>::identity(), r, t);
            // The angle 2 atan2(|s|, w) (in long double: |s|^2 underflows in T) with |s| = f2 r.x:
            // the relative error of f2 (18u, as above) and of the product.
            CHECK(rota_test::abs_diff(rotation_angle_between(quat<T>::identity(), q), ld(t) * exact_theta) <=
                  18 * u<T> * ld(t) * exact_theta);
        }
    }
}

TEST_CASE_TEMPLATE("slerp extrapolates outside [0, 1] on the same great circle, like glm::slerp", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x3e5);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = n % 2 ? g.unit_quat<T>() : near_quat(g, a, g.uniform(0.01L, 0.5L));
        const T t = n % 4 < 2 ? g.uniform(T(-3), T(0)) : g.uniform(T(1), T(4));
        const slerp_reference r = reference_slerp(a, b, ld(t));
        const quat<T> q = slerp(a, b, t);
        // The libm path: W = 2 atan2(...) within 2u relative, each sinc within 2u. An error dW
        // moves the weights by |df / dW| dW <= (1 + |t|) / sin(W) * W * 2u (|t cos(tW)| / sin W and
        // |f cot W| are both below that), on top of the 18u (|f1| + |f2|) of the interpolation case.
        const ldouble sensitivity = (1 + std::fabs(ld(t))) * r.w / std::sin(r.w) * 2 * u<T>;
        const ldouble tolerance = 18 * u<T> * (std::fabs(r.f1) + std::fabs(r.f2)) + 4 * sensitivity +
                                  input_drift(a, b) * (1 + std::fabs(ld(t)));
        CHECK(max_abs(cast<ldouble>(q) - r.q) <= tolerance);
        CHECK(rota_test::abs_diff(length(q), 1) <= 2 * tolerance);
        if constexpr (!std::is_same_v<T, long double>) {
            // GLM uses the same weights with acos(dot): its W is within u / sin W, the same bound.
            const quat<T> glm_result = from_glm(glm::slerp(glm_q(a), glm_q(b), t));
            CHECK(max_abs(cast<ldouble>(glm_result) - r.q) <=
                  tolerance + 4 * (1 + std::fabs(ld(t))) * u<T> / std::sin(r.w));
        }
    }
}

TEST_CASE_TEMPLATE("slerp: NaN propagates, infinities give non-finite results, non-unit inputs stay finite", T,
                   ROTA_TEST_SCALARS) {
    const quat<T> a = normalize(quat<T>{1, 2, 3, 4}), b = normalize(quat<T>{-2, 1, 0, 3});
    const T nan = nan_v<T>(), inf = std::numeric_limits<T>::infinity();
    const auto all_nan = [](const quat<T>& q) {
        return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
    };
    CHECK(all_nan(slerp(a, b, nan)));
    CHECK(all_nan(slerp(quat<T>{nan, 0, 0, 1}, b, T(0.5))));
    CHECK(all_nan(slerp(a, quat<T>{0, 0, nan, 1}, T(0.5))));
    CHECK(all_nan(slerp(quat<T>{nan, 0, 0, 1}, b, T(3))));
    CHECK_FALSE(is_finite(slerp(quat<T>{inf, 0, 0, 1}, b, T(0.5))));
    CHECK_FALSE(is_finite(slerp(a, b, inf)));
    // Drifted keys (|q| = 1 +- 1e-3) break the unit precondition (asserted); with assertions off
    // the result is finite, has exact ends, and is within ~2 drift of the normalised slerp.
    rng g(0x3e6);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> p = g.unit_quat<T>() * g.uniform(T(0.999), T(1.001)),
                      q = g.unit_quat<T>() * g.uniform(T(0.999), T(1.001));
        const T t = g.uniform(T(0), T(1));
        quat<T> s, s0;
        rota_test::asserts_during([&] {
            s = slerp(p, q, t);
            s0 = slerp(p, q, T(0));
        });
        REQUIRE(is_finite(s));
        REQUIRE(s0 == p);
        REQUIRE(rotation_angle_between(s, slerp(normalize(p), normalize(q), t)) <= T(8e-3));
        REQUIRE(std::abs(length(s) - 1) <= T(3e-3));
    }
    // Far from unit length and the zero quaternion: asserted, and finite with assertions off.
    quat<T> zero, hundred, mixed, fast;
    CHECK(rota_test::asserts_during([&] {
              zero = slerp(quat<T>{0, 0, 0, 0}, b, T(0.5));
              hundred = slerp(a * T(100), b, T(0.5));
              mixed = slerp(a * T(1e6), b * T(1e-6), T(0.5));
              fast = slerp_fast(a * T(100), b, T(0.5));
          }) == 4);
    CHECK(is_finite(zero));
    CHECK(is_finite(hundred));
    CHECK(is_finite(mixed));
    CHECK(is_finite(fast));
}

// ---- slerp_fast -------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("slerp_fast stays within its stated maximum error", T, ROTA_TEST_SCALARS) {
    // The bound stated in interpolate.hpp: 5e-7 (float) and 2e-15 (double) per component on unit
    // inputs for t in [0, 1] (slerp's estimate, about 12 eps, plus the shorter polynomials' fit
    // errors: 9e-8 of the angle in float, 4e-15 in double, of which the weights see at most 0.35).
    const ldouble stated = std::is_same_v<T, float> ? 5e-7L : std::is_same_v<T, double> ? 2e-15L : 0;
    rng g(0x4e1);
    ldouble worst = 0;
    const int cases = std::is_same_v<T, long double> ? 10000 : 100000;  // long double: slerp itself
    for (int n = 0; n < cases; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = n % 3 ? g.unit_quat<T>() : near_quat(g, a, g.uniform(0.0L, 0.3L));
        const T t = g.uniform(T(0), T(1));
        const slerp_reference r = reference_slerp(a, b, ld(t));
        const quat<T> q = slerp_fast(a, b, t);
        if constexpr (std::is_same_v<T, long double>) {
            CHECK(q == slerp(a, b, t));  // long double: slerp itself (t is in [0, 1])
        } else {
            worst = std::fmax(worst, max_abs(cast<ldouble>(q) - r.q));
        }
    }
    if constexpr (!std::is_same_v<T, long double>) {
        MESSAGE("slerp_fast<", sizeof(T), ">: worst component error ", static_cast<double>(worst));
        CHECK(worst <= stated);
        // The requirement for float.
        CHECK(worst <= 2e-6L);
    }
    // t is clamped to [0, 1]; NaN and infinite t give NaN.
    const quat<T> a = normalize(quat<T>{1, 2, 3, 4}), b = normalize(quat<T>{-2, 1, 0, 3});
    CHECK(slerp_fast(a, b, T(1.5)) == slerp_fast(a, b, T(1)));
    CHECK(slerp_fast(a, b, T(-7)) == slerp_fast(a, b, T(0)));
    CHECK(std::isnan(slerp_fast(a, b, nan_v<T>()).w));
    CHECK_FALSE(is_finite(slerp_fast(a, b, std::numeric_limits<T>::infinity())));
}

// ---- slerp_no_flip and glm::mix ------------------------------------------------------------------------

TEST_CASE_TEMPLATE("slerp_no_flip takes the long way like glm::mix, and is robust where glm::mix is not", T, float,
                   double) {
    rng g(0x5e1);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const T t = g.uniform(T(0), T(1));
        const slerp_reference r = reference_slerp(a, b, ld(t), false);
        const quat<T> q = slerp_no_flip(a, b, t);
        CHECK(slerp_no_flip(a, b, T(0)) == a);
        CHECK(slerp_no_flip(a, b, T(1)) == b);
        // Near the antipode (W near pi) the weights grow like 1 / sin W and their sensitivity to W
        // (|d ln f / dW| <= |cot W| + ...) too: the estimate is scaled by 1 + 1 / sin W.
        const ldouble scale = 2 * (1 + 1 / std::sin(r.w));
        CHECK(worst_ratio(q, r, input_drift(a, b), scale) <= 1);
        if (dot(a, b) > T(-0.999)) {
            // glm::mix is the same formula with acos: the same accuracy away from the antipode.
            const quat<T> m = from_glm(glm::mix(glm_q(a), glm_q(b), t));
            CHECK(worst_ratio(m, r, input_drift(a, b), 4 * scale) <= 1);
        }
        if (dot(a, b) < T(-0.1)) {
            // The long way: q is at 4-D angle t W from a along the arc to b itself (W > pi/2),
            // not along the short one to -b (the reference check above already pins it down).
            CHECK(std::fabs(dot(cast<ldouble>(q), cast<ldouble>(a)) - std::cos(ld(t) * r.w)) <= 1e-4L);
            CHECK(std::fabs(dot(cast<ldouble>(slerp(a, b, t)), cast<ldouble>(a)) -
                            std::cos(ld(t) * (pi<ldouble> - r.w))) <= 1e-4L);
        } else if (dot(a, b) > 0) {
            CHECK(q == slerp(a, b, t));
        }
    }
    // The peers-features report's measurement: mix(p, -q) turns 2.99 rad where slerp turns 0.15.
    const quat<T> p = normalize(quat<T>{0, 0, 0, 1}), q = from_axis_angle(vec3<T>{0, 0, 1}, T(0.15));
    CHECK(rota_test::abs_diff(rotation_angle_between(p, from_glm(glm::mix(glm_q(p), glm_q(-q), T(1)))), 0.15L) <=
          1e-5L);
    const quat<T> mid_mix = from_glm(glm::mix(glm_q(p), glm_q(-q), T(0.5)));
    CHECK(rota_test::abs_diff(rotation_angle_between(p, mid_mix), (2 * pi<ldouble> - 0.15L) / 2) <= 1e-5L);
    CHECK(rota_test::abs_diff(rotation_angle_between(p, slerp(p, -q, T(0.5))), 0.075L) <= 1e-5L);
    // q2 = -q1: glm::mix divides by sin(pi) ~ 1e-16 (GLM issue #901); rota turns about q1's z axis.
    const quat<T> key = normalize(quat<T>{1, 2, 3, 4});
    const quat<T> bad = from_glm(glm::mix(glm_q(key), glm_q(-key), T(0.5)));
    CHECK((!is_finite(bad) || std::abs(length(bad) - 1) > T(0.5)));
    for (T t : {T(0.25), T(0.5), T(0.75)}) {
        const quat<T> s = slerp_no_flip(key, -key, t);
        CHECK(std::abs(length(s) - 1) <= 8 * epsilon<T>);
        const quat<T> expected = std::cos(pi<T> * t) * key + std::sin(pi<T> * t) * (key * quat<T>{0, 0, 1, 0});
        CHECK(approx_equal(s, expected, 8 * epsilon<T>));
    }
    CHECK(slerp_no_flip(key, -key, T(1)) == -key);
    CHECK(std::isnan(slerp_no_flip(key, -key, nan_v<T>()).x));
}

// ---- mean ----------------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("mean: empty, single, q and -q, and NaN", T, ROTA_TEST_SCALARS) {
    CHECK(mean(static_cast<const quat<T>*>(nullptr), 0) == quat<T>::identity());
    const quat<T> q = normalize(quat<T>{1, -2, 3, -4});
    const quat<T> one[1] = {q};
    CHECK(approx_equal(mean(one, 1), canonical(q), 8 * epsilon<T>));
    const quat<T> pair[2] = {q, -q};
    CHECK(approx_equal(mean(pair, 2), canonical(q), 8 * epsilon<T>));
    const T zero_weights[2] = {0, 0};
    CHECK(mean(pair, zero_weights, 2) == quat<T>::identity());
    const quat<T> with_nan[2] = {q, quat<T>{nan_v<T>(), 0, 0, 1}};
    CHECK(std::isnan(mean(with_nan, 2).w));
    const quat<T> with_inf[2] = {q, quat<T>{std::numeric_limits<T>::infinity(), 0, 0, 1}};
    CHECK(std::isnan(mean(with_inf, 2).w));
}

TEST_CASE_TEMPLATE("mean is invariant to each input's sign, bit for bit; canonical and unit", T, ROTA_TEST_SCALARS) {
    rng g(0x7e1);
    for (int n = 0; n < 10000; ++n) {
        const std::size_t count = 1 + static_cast<std::size_t>(n % 9);
        std::vector<quat<T>> q(count), flipped(count);
        std::vector<T> w(count);
        const quat<T> center = g.unit_quat<T>();
        for (std::size_t i = 0; i < count; ++i) {
            q[i] = n % 2 ? g.unit_quat<T>() : near_quat(g, center, g.uniform(0.0L, 1.0L));
            flipped[i] = g.uniform(0.0L, 1.0L) < 0.5L ? -q[i] : q[i];
            w[i] = g.uniform(T(0.1), T(2));
        }
        // (-a)(-b) = ab exactly, so M and everything after it are identical.
        CHECK(mean(q.data(), count) == mean(flipped.data(), count));
        CHECK(mean(q.data(), w.data(), count) == mean(flipped.data(), w.data(), count));
        const quat<T> m = mean(q.data(), count);
        CHECK(m.w >= 0);
        CHECK(rota_test::abs_diff(length(m), 1) <= gamma<T>(8));
    }
}

TEST_CASE_TEMPLATE("mean is the top eigenvector of sum q q^T (against Eigen) and left/right invariant", T, float,
                   double) {
    rng g(0x7e2);
    for (int n = 0; n < 3000; ++n) {  // (Eigen's long double solver is slow in Debug builds)
        const std::size_t count = 2 + static_cast<std::size_t>(n % 7);
        const quat<T> center = g.unit_quat<T>();
        const ldouble spread = n % 2 ? 0.5L : 2.0L;
        std::vector<quat<T>> q(count);
        std::vector<T> w(count);
        Eigen::Matrix<ldouble, 4, 4> m = Eigen::Matrix<ldouble, 4, 4>::Zero();
        for (std::size_t i = 0; i < count; ++i) {
            q[i] = near_quat(g, center, g.uniform(0.0L, spread));
            w[i] = g.uniform(T(0.1), T(2));
            const Eigen::Matrix<ldouble, 4, 1> v(ld(q[i].x), ld(q[i].y), ld(q[i].z), ld(q[i].w));
            m += ld(w[i]) * v * v.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<ldouble, 4, 4>> solver(m);
        const auto& values = solver.eigenvalues();  // ascending
        const ldouble gap = values(3) - values(2);
        const quat<T> result = mean(q.data(), w.data(), count);
        const Eigen::Matrix<ldouble, 4, 1> v = solver.eigenvectors().col(3);
        const quat<ldouble> expected{v(0), v(1), v(2), v(3)};
        // Eigenvector perturbation (Davis-Kahan): |dv| <= |dM| / gap with |dM| <= gamma_3 |M| from
        // forming M in T plus Jacobi's backward error of about 8 u |M| (a few sweeps of rotations).
        const ldouble bound = (gamma<T>(3) + 8 * u<T>)*values(3) / gap + 4 * u<T>;
        CHECK(rotation_angle_between(result, expected) <= 2 * bound);
        // Rotating every input by g on the left (or right) rotates the mean the same way.
        const quat<T> r = g.unit_quat<T>();
        std::vector<quat<T>> left(count), right(count);
        for (std::size_t i = 0; i < count; ++i) left[i] = r * q[i], right[i] = q[i] * r;
        // The products add gamma_4 to each input: another bound's worth.
        CHECK(rotation_angle_between(mean(left.data(), w.data(), count), r * result) <= 4 * bound + 16 * u<T>);
        CHECK(rotation_angle_between(mean(right.data(), w.data(), count), result * r) <= 4 * bound + 16 * u<T>);
    }
}

TEST_CASE_TEMPLATE("mean of two rotations has the closed form of the 2x2 problem", T, ROTA_TEST_SCALARS) {
    rng g(0x7e3);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b0 = g.unit_quat<T>();
        const quat<T> b = dot(a, b0) < 0 ? -b0 : b0;
        const quat<T> keys[2] = {a, b};
        // M = w1 a a^T + w2 b b^T acts on span(a, b); with W the angle between a and b its
        // maximiser is at angle x from a along the arc, tan(2x) = w2 sin(2W) / (w1 + w2 cos(2W)),
        // and its two eigenvalues are (w1 + w2 +- sqrt((w1 - w2)^2 + 4 w1 w2 cos^2 W)) / 2.
        const T weights[2] = {g.uniform(T(0.1), T(1)), g.uniform(T(0.1), T(1))};
        const ldouble w = 2 * std::atan2(length(cast<ldouble>(a - b)), length(cast<ldouble>(a + b)));
        const ldouble w1 = ld(weights[0]), w2 = ld(weights[1]);
        const ldouble x = std::atan2(w2 * std::sin(2 * w), w1 + w2 * std::cos(2 * w)) / 2;
        const slerp_reference r = reference_slerp(a, b, w > 0 ? x / w : 0.5L);
        const ldouble gap = std::sqrt((w1 - w2) * (w1 - w2) + 4 * w1 * w2 * std::cos(w) * std::cos(w));
        // Davis-Kahan as in the previous test: |dv| <= (gamma_3 + 8u) lambda_max / gap.
        const ldouble bound = (gamma<T>(3) + 8 * u<T>)*(w1 + w2) / std::fmax(gap, 1e-30L) + 4 * u<T>;
        CHECK(rotation_angle_between(mean(keys, weights, 2), r.q) <= 2 * bound);
        // Equal weights: the midpoint of the short arc, slerp(a, b, 1/2) (itself within 16u).
        const ldouble bound_equal = (gamma<T>(3) + 8 * u<T>)*2 / std::fmax(2 * std::cos(w), 1e-30L) + 4 * u<T>;
        CHECK(rotation_angle_between(mean(keys, 2), slerp(a, b, T(0.5))) <= 2 * bound_equal + 64 * u<T>);
    }
    // Two rotations 180 degrees apart (orthogonal quaternions): the top eigenvalue is double and
    // every point of the arc between them is a mean; rota returns one of them.
    const quat<T> ties[2] = {quat<T>::identity(), quat<T>{1, 0, 0, 0}};
    const quat<T> m = mean(ties, 2);
    CHECK(std::abs(dot(m, ties[0]) * dot(m, ties[0]) + dot(m, ties[1]) * dot(m, ties[1]) - 1) <= 16 * epsilon<T>);
}

// ---- squad -----------------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("squad: exact ends, unit, and the control point of a key between equal neighbours", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x8e1);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q0 = g.unit_quat<T>();
        const quat<T> q1 = near_quat(g, q0, g.uniform(0.1L, 1.5L)), q2 = near_quat(g, q1, g.uniform(0.1L, 1.5L)),
                      q3 = near_quat(g, q2, g.uniform(0.1L, 1.5L));
        const quat<T> s1 = squad_control(q0, q1, q2), s2 = squad_control(q1, q2, q3);
        CHECK(squad(q1, q2, s1, s2, T(0)) == q1);
        const quat<T> end = squad(q1, q2, s1, s2, T(1));
        CHECK((end == q2 || end == -q2));
        const T t = g.uniform(T(0), T(1));
        // Three slerps, each within slerp's estimate (about 12 eps of its inputs, which are unit
        // to the same order): 3 * 16u per component and the log/exp of the control points.
        CHECK(rota_test::abs_diff(length(squad(q1, q2, s1, s2, t)), 1) <= 96 * u<T>);
        // The control point is on its key's side and does not depend on the neighbours' signs.
        CHECK(dot(s1, q1) > 0);
        CHECK(rotation_angle_between(squad_control(-q0, q1, -q2), s1) <= 64 * u<T>);
        // Flipping q2 (and with it s2) gives the same rotations.
        CHECK(rotation_angle_between(squad(q1, -q2, s1, -s2, t), squad(q1, q2, s1, s2, t)) <= 64 * u<T>);
    }
    // A key between two equal neighbours (or all three equal) is its own control point.
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    CHECK(approx_equal(squad_control(q, q, q), q, 8 * epsilon<T>));
    CHECK(approx_equal(squad(q, q, q, q, T(0.3)), q, 8 * epsilon<T>));
    CHECK(std::isnan(squad(q, q, q, q, nan_v<T>()).w));
}

TEST_CASE_TEMPLATE("squad with Shoemake's control points is C1 at the keys (angular velocity continuous)", T, float,
                   double) {
    rng g(0x8e2);
    for (int n = 0; n < 1000; ++n) {
        quat<T> keys[5];
        keys[0] = g.unit_quat<T>();
        for (int i = 1; i < 5; ++i) keys[i] = near_quat(g, keys[i - 1], g.uniform(0.2L, 1.2L));
        quat<T> controls[5];
        for (int i = 1; i < 4; ++i) controls[i] = squad_control(keys[i - 1], keys[i], keys[i + 1]);
        // Segment i on t in [i, i + 1].
        const auto curve = [&](T t) {
            const int i = t < T(2) ? 1 : 2;
            return squad(keys[i], keys[i + 1], controls[i], controls[i + 1], t - T(i));
        };
        // One-sided first differences at the key t = 2 from each side: truncation h |omega'| / 2
        // (|omega'| <= 64 for these angles), rounding 4u / h in long double of T values; h balances them.
        const ldouble h = std::sqrt(8 * u<T> / 64);
        const auto one_sided = [&](ldouble from, ldouble to) {
            const quat<ldouble> a = cast<ldouble>(curve(static_cast<T>(from))),
                                b = cast<ldouble>(curve(static_cast<T>(to)));
            return to_rotvec(b * conjugate(a)) / (to - from);
        };
        const vec3<ldouble> left = one_sided(2 - h, 2), right = one_sided(2, 2 + h);
        CHECK(length(left - right) <= 2 * (h * 64 / 2 + 8 * u<T> / h));
    }
}

TEST_CASE_TEMPLATE("without GLM_FORCE_CTOR_INIT glm::intermediate and glm::squad return zero or non-unit results", T,
                   float, double) {
    // glm::exp of a quaternion with a (near) zero vector part returns a value-initialised qua(),
    // which is (0, 0, 0, 0) unless GLM_FORCE_CTOR_INIT is defined (peers-features report: "exp(log
    // (identity)) = 0, intermediate(q, q, q) = 0, squad returns non-unit quaternions").
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    const glm::qua<T> gq = to_glm(q);
    CHECK(from_glm(glm::intermediate(gq, gq, gq)) == quat<T>{0, 0, 0, 0});
    const quat<T> glm_squad =
        from_glm(glm::squad(gq, gq, glm::intermediate(gq, gq, gq), glm::intermediate(gq, gq, gq), T(0.5)));
    CHECK(std::abs(length(glm_squad) - 1) > T(0.1));
    // rota: the key is its own control point and squad stays on it.
    CHECK(approx_equal(squad_control(q, q, q), q, 8 * epsilon<T>));
    CHECK(approx_equal(squad(q, q, squad_control(q, q, q), squad_control(q, q, q), T(0.5)), q, 8 * epsilon<T>));
}
