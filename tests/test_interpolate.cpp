// SPDX-License-Identifier: MIT
// Tests of rota/interpolate.hpp, and of affine.hpp's interpolate_affine (the same family): lerp
// (the lecture's counter-examples), nlerp, slerp, slerp_fast, slerp_no_flip against a long
// double reference, glm::slerp / glm::mix / glm::lerp / glm::fastMix and Eigen's
// Quaternion::slerp; constant angular speed; every degenerate input; rigid motion; Markley's
// mean against Eigen's eigen-solver; squad; the C2 spline; interpolate_affine against GLM's TRS.
//
// GLM_FORCE_CTOR_INIT is NOT defined here: test_interpolate_glm_init.cpp holds the comparisons
// that need it (squad, intermediate) and this file shows what GLM does without it.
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

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using ldouble = long double;

namespace {

template <class T>
constexpr ldouble u = rota_test::unit_roundoff<T>;

template <class T>
T nan_v() {
    return std::numeric_limits<T>::quiet_NaN();
}

template <class Q>
ldouble max_abs(const Q& q) {
    return std::fmax(std::fmax(std::fabs(ld(q.x)), std::fabs(ld(q.y))),
                     std::fmax(std::fabs(ld(q.z)), std::fabs(ld(q.w))));
}

// The exact slerp of the given (rounded) inputs, in long double, with its weights:
// q = f1 a + f2 b' (b' = b, or -b on the short side), W = 2 atan2(|a - b'|, |a + b'|).
struct slerp_reference {
    quat<ldouble> q, a, b;  // result and the inputs actually combined (b possibly negated)
    ldouble f1 = 0, f2 = 0, w = 0;
};
template <class T>
slerp_reference reference_slerp(const quat<T>& a_in, const quat<T>& b_in, ldouble t, bool shortest = true) {
    slerp_reference r;
    r.a = cast<ldouble>(a_in);
    r.b = cast<ldouble>(b_in);
    if (shortest && dot(r.a, r.b) < 0) r.b = -r.b;
    const ldouble w = 2 * std::atan2(length(r.a - r.b), length(r.a + r.b));
    r.w = w;
    if (w == 0) {
        r.f1 = 1 - t;
        r.f2 = t;
    } else {
        r.f1 = std::sin((1 - t) * w) / std::sin(w);
        r.f2 = std::sin(t * w) / std::sin(w);
    }
    r.q = r.f1 * r.a + r.f2 * r.b;
    return r;
}

// Error estimate for rota's slerp kernel, per component i (first order in the unit roundoff u):
//   - the combination f1 a_i + f2 b_i rounds both products and the sum: 2u (|f1 a_i| + |f2 b_i|);
//   - each weight f = s S(s^2 W^2) (1 / S(W^2)) carries the rounding of two S values, a
//     reciprocal and two products; S = 1 + z P(z) with |z P(z)| / S <= 0.6 on the fitted range,
//     so each S is within (1 + 0.6 * 5) u = 4u (z = s^2 W^2 and the sum of P contribute about 5u
//     before the damping), and f within 4u + 4u + 3u = 11u;
//   - W^2's own error (chord, A polynomial: about 10u relative) moves f by
//     |d ln f / d W^2| <= 0.2 times it (S'/S <= 0.2 on the range), i.e. 2u W^2 <= 5u;
//   - inputs off unit length by delta move the result by about delta.
// Hence |q_i - q_ref,i| <= (2 + 11 + 5) u (|f1 a_i| + |f2 b_i|) + u + delta: about 13 eps in the
// worst component of the worst case; the measured maximum is 2.5 eps (docs/interpolation.md).
template <class T>
ldouble slerp_tolerance(const slerp_reference& r, ldouble component_a, ldouble component_b, ldouble drift) {
    return 18 * u<T> * (std::fabs(r.f1 * component_a) + std::fabs(r.f2 * component_b)) + u<T> + drift;
}
template <class T>
ldouble input_drift(const quat<T>& a, const quat<T>& b) {
    return std::fmax(std::fabs(length(cast<ldouble>(a)) - 1), std::fabs(length(cast<ldouble>(b)) - 1));
}

// Largest componentwise |q - r.q| / tolerance: <= 1 passes.
template <class T>
ldouble worst_ratio(const quat<T>& q, const slerp_reference& r, ldouble drift, ldouble scale = 1) {
    const quat<ldouble> e = cast<ldouble>(q) - r.q;
    const ldouble ea[4] = {e.x, e.y, e.z, e.w}, aa[4] = {r.a.x, r.a.y, r.a.z, r.a.w},
                  ba[4] = {r.b.x, r.b.y, r.b.z, r.b.w};
    ldouble worst = 0;
    for (int i = 0; i < 4; ++i)
        worst = std::fmax(worst, std::fabs(ea[i]) / (scale * slerp_tolerance<T>(r, aa[i], ba[i], drift)));
    return worst;
}

// The rotation angle between two quaternions, in long double (ignores their lengths).
template <class A, class B>
ldouble rotation_angle_between(const A& a, const B& b) {
    const quat<ldouble> d = conjugate(cast<ldouble>(a)) * cast<ldouble>(b);
    return 2 * std::atan2(length(vector_part(d)), std::fabs(d.w));
}

// A unit quaternion at rotation angle `angle` from q (about a random axis), with a random sign.
template <class T>
quat<T> near_quat(rng& g, const quat<T>& q, ldouble angle) {
    const vec3<ldouble> axis = g.unit_vec3<ldouble>();
    const quat<ldouble> r = quat<ldouble>::from_parts(std::sin(angle / 2) * axis, std::cos(angle / 2));
    const quat<ldouble> p = cast<ldouble>(q) * r;
    return cast<T>(g.uniform(0.0L, 1.0L) < 0.5L ? -p : p);
}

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
static_assert(detail::polynomial(detail::slerp_coefficients<double>::sinc, 0.0) ==
              detail::slerp_coefficients<double>::sinc[0]);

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
        CHECK(nlerp(a, b, T(0)) == normalize(a));
        CHECK(nlerp(a, b, T(1)) == normalize(dot(a, b) < 0 ? -b : b));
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
    // The issue's targets: GLM/Eigen level in float (2.9e-7 rad measured for both), 1e-15 in double.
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
        // The issue's requirement for float.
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

// ---- rigid motion ------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("interpolate_rigid: lerp of positions, slerp of orientations, to_mat4 is T * R", T, float, double) {
    rng g(0x6e1);
    for (int n = 0; n < 10000; ++n) {
        const rigid_pose<T> a{g.vec3_in(T(-5), T(5)), g.unit_quat<T>()}, b{g.vec3_in(T(-5), T(5)), g.unit_quat<T>()};
        const T t = g.uniform(T(0), T(1));
        const rigid_pose<T> p = interpolate_rigid(a, b, t);
        CHECK(p.position == lerp(a.position, b.position, t));
        CHECK(p.orientation == slerp(a.orientation, b.orientation, t));
        const rigid_pose<T> e0 = interpolate_rigid(a.position, a.orientation, b.position, b.orientation, T(0));
        CHECK(e0.position == a.position);
        CHECK(e0.orientation == a.orientation);
        // to_mat4(pose) = glm::translate(position) * glm::mat4_cast(orientation).
        const glm::mat<4, 4, T> expected =
            glm::translate(glm::mat<4, 4, T>(1), to_glm(p.position)) * glm::mat4_cast(glm_q(p.orientation));
        CHECK(approx_equal(to_mat4(p), from_glm(expected), T(8 * gamma<T>(8))));
    }
    // The lecture's point: an object turning while it moves keeps its origin on the straight line.
    const rigid_pose<T> a{{0, 0, 0}, {}}, b{{2, 0, 0}, from_axis_angle(vec3<T>{0, 0, 1}, half_pi<T>)};
    CHECK(approx_equal(interpolate_rigid(a, b, T(0.5)).position, vec3<T>{1, 0, 0}, epsilon<T>));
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

namespace {
// The world angular velocity of a curve from its rotations: to_rotvec(q(t + h) q(t - h)^*) / 2h,
// computed in long double from values in T. Central difference: truncation h^2 |omega''| / 6,
// rounding (a few u in each quaternion) 4u / 2h.
template <class T, class F>
vec3<ldouble> angular_velocity_fd(F curve, ldouble t, ldouble h) {
    const quat<ldouble> a = cast<ldouble>(curve(static_cast<T>(t - h))),
                        b = cast<ldouble>(curve(static_cast<T>(t + h)));
    const quat<ldouble> d = b * conjugate(a);
    return to_rotvec(d) / (ld(static_cast<T>(t + h)) - ld(static_cast<T>(t - h)));  // the steps actually taken
}
}  // namespace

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

// ---- interpolate_affine (affine.hpp) ----------------------------------------------------------------

namespace {
template <class T>
ldouble max_error(const mat4<T>& a, const mat4<T>& b) {
    ldouble e = 0;
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
template <class T>
ldouble max_error3(const mat3<T>& a, const mat3<T>& b) {
    ldouble e = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
// An affine transform with a well-conditioned linear part R V diag(s) V^T (shear included), s in
// [0.5, 2], mirrored when `mirror`.
template <class T>
mat4<T> random_affine(rng& g, bool mirror) {
    const mat3<T> r = to_mat3(g.unit_quat<T>()), v = to_mat3(g.unit_quat<T>());
    const vec3<T> s = g.vec3_in(T(0.5), T(2));
    mat3<T> linear = r * v * mat3<T>::diagonal(s) * transpose(v);
    if (mirror) linear = -linear;
    return to_mat4(linear, g.vec3_in(T(-5), T(5)));
}
}  // namespace

TEST_CASE_TEMPLATE("interpolate_affine: exact ends, and trs(lerp, slerp, lerp) for TRS inputs (against GLM)", T, float,
                   double) {
    rng g(0xb01);
    for (int n = 0; n < 10000; ++n) {
        const mat4<T> m1 = random_affine<T>(g, n % 4 == 1), m2 = random_affine<T>(g, n % 4 == 2);
        CHECK(interpolate_affine(m1, m2, T(0)) == m1);
        CHECK(interpolate_affine(m1, m2, T(1)) == m2);
        // TRS without shear: M = T R diag(s), whose polar factors are R and diag(s) exactly.
        const vec3<T> t1 = g.vec3_in(T(-5), T(5)), t2 = g.vec3_in(T(-5), T(5));
        const quat<T> q1 = g.unit_quat<T>(), q2 = g.unit_quat<T>();
        const vec3<T> s1 = g.vec3_in(T(0.5), T(2)), s2 = g.vec3_in(T(0.5), T(2));
        const T t = g.uniform(T(0), T(1));
        const mat4<T> m = interpolate_affine(trs(t1, q1, s1), trs(t2, q2, s2), t);
        const mat4<T> expected = trs(lerp(t1, t2, t), slerp(q1, q2, t), lerp(s1, s2, t));
        // The polar factors of R diag(s) are within polar's bound (16u |M| on the Newton path,
        // forward errors up to 16u kappa_R with kappa_R <= 8 here) of R and diag(s); to_quat and
        // slerp add a few ulps; the product R(t) D(t) sums 3 terms of size <= 2.
        const ldouble tolerance = 512 * u<T> * 4;
        CHECK(max_error(m, expected) <= tolerance);
        glm::mat<4, 4, T> glm_expected = glm::translate(glm::mat<4, 4, T>(1), to_glm(lerp(t1, t2, t))) *
                                         glm::mat4_cast(glm::slerp(to_glm(q1), to_glm(q2), t));
        glm_expected = glm::scale(glm_expected, to_glm(lerp(s1, s2, t)));
        CHECK(max_error(m, from_glm(glm_expected)) <= 2 * tolerance);
    }
}

TEST_CASE_TEMPLATE("interpolate_affine: rigid inputs give interpolate_rigid; rotations do not shrink (lerp does)", T,
                   float, double) {
    rng g(0xb02);
    for (int n = 0; n < 10000; ++n) {
        const rigid_pose<T> a{g.vec3_in(T(-5), T(5)), g.unit_quat<T>()}, b{g.vec3_in(T(-5), T(5)), g.unit_quat<T>()};
        const T t = g.uniform(T(0), T(1));
        const mat4<T> m = interpolate_affine(to_mat4(a), to_mat4(b), t);
        // Polar of a rotation is (R, I) to ~16u; the rest as above.
        CHECK(max_error(m, to_mat4(interpolate_rigid(a, b, t))) <= 512 * u<T> * 4);
        CHECK(std::abs(determinant(linear_part(m)) - 1) <= T(256 * u<T>));
        // The lecture's point: the component-wise lerp of the same matrices is not a rotation.
        if (rotation_angle_between(a.orientation, b.orientation) > 1)
            CHECK(determinant(linear_part(lerp(to_mat4(a), to_mat4(b), T(0.5)))) < T(0.8));
    }
}

TEST_CASE_TEMPLATE("interpolate_affine: the factors at t are slerp and lerp of the inputs' polar factors", T, float,
                   double) {
    rng g(0xb03);
    for (int n = 0; n < 10000; ++n) {
        const mat4<T> m1 = random_affine<T>(g, false), m2 = random_affine<T>(g, false);
        const T t = g.uniform(T(0), T(1));
        const mat4<T> m = interpolate_affine(m1, m2, t);
        const polar_result<T> p1 = polar(linear_part(m1)), p2 = polar(linear_part(m2)), p = polar(linear_part(m));
        // Both inputs proper: D(t) = lerp of two positive definite stretches is positive definite,
        // so polar(M(t)) gives back R(t) = slerp of the rotations and D(t) = lerp of the stretches,
        // each within polar's forward bound (16u kappa_R, kappa_R <= 8 for s in [0.5, 2]).
        const mat3<T> r = to_mat3(slerp(to_quat(p1.rotation), to_quat(p2.rotation), t));
        CHECK(p.sign == T(1));
        CHECK(max_error3(p.rotation, r) <= 1024 * u<T>);
        CHECK(max_error3(p.stretch, lerp(p1.stretch, p2.stretch, t)) <= 1024 * u<T>);
        CHECK(xyz(m.col[3]) == lerp(xyz(m1.col[3]), xyz(m2.col[3]), t));
        CHECK(row(m, 3) == vec4<T>{0, 0, 0, 1});
    }
}

TEST_CASE_TEMPLATE("interpolate_affine: reflections, singular and NaN input, t outside [0, 1]", T, float, double) {
    rng g(0xb04);
    for (int n = 0; n < 10000; ++n) {
        // Two mirrored inputs stay mirrored: D(t) = -lerp(S1, S2), negative definite.
        const mat4<T> a = random_affine<T>(g, true), b = random_affine<T>(g, true);
        const T t = g.uniform(T(0), T(1));
        CHECK(determinant(linear_part(interpolate_affine(a, b, t))) < 0);
        // A mirrored and a proper input: continuous in t (the determinant crosses zero on the way).
        const mat4<T> c = random_affine<T>(g, false);
        const T h = T(1) / T(1024);
        const T t0 = g.uniform(T(0), T(1) - h);
        // |dM/dt| <= |dR/dt| |D| + |dD/dt| with |D| <= 2 and |dR/dt| <= pi: h (2 pi + 4) + rounding.
        CHECK(max_error(interpolate_affine(a, c, t0), interpolate_affine(a, c, t0 + h)) <= ld(h) * 11 + 4096 * u<T>);
    }
    // Singular linear parts interpolate to finite matrices.
    const mat4<T> zero = to_mat4(mat3<T>::zero(), vec3<T>{1, 2, 3});
    const mat4<T> flat = to_mat4(mat3<T>::diagonal({1, 2, 0}), vec3<T>{});
    const mat4<T> m = interpolate_affine(zero, flat, T(0.5));
    CHECK(is_finite(m));
    CHECK(approx_equal(linear_part(m), mat3<T>::diagonal({T(0.5), 1, 0}), T(64 * u<T>)));
    // NaN propagates; t outside [0, 1] extrapolates the translation linearly.
    CHECK_FALSE(is_finite(interpolate_affine(zero, flat, std::numeric_limits<T>::quiet_NaN())));
    mat4<T> bad = flat;
    bad(0, 0) = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(is_finite(interpolate_affine(bad, flat, T(0.5))));
    const mat4<T> p = translation(vec3<T>{1, 0, 0}), q = translation(vec3<T>{3, 0, 0});
    CHECK(approx_equal(xyz(interpolate_affine(p, q, T(2)).col[3]), vec3<T>{5, 0, 0}, T(8 * u<T>)));
}

TEST_CASE_TEMPLATE("glm::interpolate treats the linear parts as rotations and loses the scale", T, float, double) {
    // Both keys scale by 2 (one also turns by 90 degrees about z): every in-between scales by 2.
    const mat4<T> m1 = scaling(vec3<T>{2, 2, 2});
    const mat4<T> m2 = to_mat4(from_axis_angle(vec3<T>{0, 0, 1}, half_pi<T>)) * scaling(vec3<T>{2, 2, 2});
    const mat4<T> mine = interpolate_affine(m1, m2, T(0.5));
    const mat4<T> expected = to_mat4(from_axis_angle(vec3<T>{0, 0, 1}, half_pi<T> / 2)) * scaling(vec3<T>{2, 2, 2});
    CHECK(max_error(mine, expected) <= 64 * u<T>);
    // GLM factors m2 m1^T as if it were a rotation (axisAngle of a scaled matrix): its angle comes
    // out NaN here, and for the milder 1.1x scales below too.
    const mat4<T> theirs = from_glm(glm::interpolate(to_glm(m1), to_glm(m2), T(0.5)));
    CHECK_FALSE(approx_equal(theirs, expected, T(0.01)));
    const mat4<T> mild1 = scaling(vec3<T>{T(1.1), T(1.1), T(1.1)}),
                  mild2 = to_mat4(from_axis_angle(vec3<T>{0, 0, 1}, T(0.5))) * mild1;
    const mat4<T> mild = from_glm(glm::interpolate(to_glm(mild1), to_glm(mild2), T(0.5)));
    MESSAGE("glm::interpolate of two 1.1x scales: det of the in-between ",
            static_cast<double>(determinant(linear_part(mild))),
            " (rota: ", static_cast<double>(determinant(linear_part(interpolate_affine(mild1, mild2, T(0.5))))), ")");
    CHECK(std::abs(determinant(linear_part(interpolate_affine(mild1, mild2, T(0.5)))) - T(1.331)) <= T(64 * u<T>));
    CHECK_FALSE(std::abs(determinant(linear_part(mild)) - T(1.331)) <= T(0.01));
}
