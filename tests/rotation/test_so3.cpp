// SPDX-License-Identifier: MIT
// Tests of rota/rotation/so3.hpp: rotation vectors (from_rotvec, to_rotvec: the exponential and
// logarithm maps) against long double, Eigen and GLM, with their series, half-turns, huge, tiny and
// non-finite inputs; hat and vee; the Jacobians of the exponential map against finite differences.
#include <cstdio>
#include <cstdlib>

#define GLM_ENABLE_EXPERIMENTAL
#include <Eigen/Geometry>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <limits>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::gamma;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;

namespace {

using rota_test::asserts_during;

using vld = vec3<long double>;

// An angle in [-2pi, 2pi], half of the time tiny (10^-12 .. 1) to exercise the small-angle forms.
template <class T>
T random_angle(rng& g) {
    if (g.uniform(0.0, 1.0) < 0.5) return g.uniform(-two_pi<T>, two_pi<T>);
    const long double a = std::pow(10.0L, g.uniform(-12.0L, 0.0L));
    return static_cast<T>(g.uniform(0.0, 1.0) < 0.5 ? -a : a);
}
}  // namespace

// ---- rotation vectors --------------------------------------------------------------------------------

namespace {
// A rotation vector: a random direction times an angle that is tiny, moderate, or beyond pi.
template <class T>
vec3<T> random_rotvec(rng& g) {
    const vld n = cast<long double>(g.unit_vec3<T>());
    const double pick = g.uniform(0.0, 1.0);
    const long double theta = pick < 0.3   ? std::pow(10.0L, g.uniform(-30.0L, -2.0L))
                              : pick < 0.8 ? g.uniform(0.0L, 3.14159265358979323846L)
                                           : g.uniform(3.14159265358979323846L, 12.566370614359172954L);
    return cast<T>(n * theta);
}

// The short representative of r's rotation, in long double: wrap |r| to (-pi, pi] along r's direction.
template <class T>
vld short_rotvec_ld(const vec3<T>& r) {
    const vld v = cast<long double>(r);
    const long double theta = length(v);
    if (theta == 0) return v;
    return v * (rota::wrap_angle(theta) / theta);
}
}  // namespace

TEST_CASE_TEMPLATE("from_rotvec is exp(r / 2): long double, Eigen, glm::angleAxis; 10^4 rotation vectors", T, float,
                   double) {
    rng g(0xab6);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> r = random_rotvec<T>(g);
        const quat<T> q = from_rotvec(r);
        const vld rl = cast<long double>(r);
        const long double theta = length(rl);
        const long double k = theta == 0 ? 0.5L : std::sin(theta / 2) / theta;
        const quat<long double> ref = quat<long double>::from_parts(rl * k, std::cos(theta / 2));
        // exp's bound for the pure quaternion r / 2: (6 + 3 |r| / 2) u per component.
        const long double bound = (6 + 1.5L * theta) * u;
        const long double err = std::fmax(max_error(vector_part(q), vector_part(ref)), rota_test::abs_diff(q.w, ref.w));
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        // The vector part keeps its relative precision at every size (the series below 1e-4 rad).
        CHECK(length(vector_part(cast<long double>(q)) - vector_part(ref)) <= 8 * u * length(vector_part(ref)) + bound);
        if (theta > 1e-6L) {
            const vec3<T> n = normalize(r);
            const T a = length(r);
            // Eigen and GLM: (n sin(a/2), cos(a/2)) with n = r / |r| rounded: ~4u more.
            const Eigen::Quaternion<T> e(Eigen::AngleAxis<T>(a, to_eigen(n)));
            CHECK(max_error(vector_part(q), vector_part(from_eigen(e))) <= 2 * bound + 8 * u);
            CHECK(max_error(vector_part(q), vector_part(from_glm(glm::angleAxis(a, to_glm(n))))) <= 2 * bound + 8 * u);
        }
    }
    MESSAGE("from_rotvec: worst error / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("to_rotvec is the short logarithm: round trips, long double, Eigen; 10^4 rotation vectors", T, float,
                   double) {
    rng g(0xab7);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> r = random_rotvec<T>(g);
        const long double theta = length(cast<long double>(r));
        // from_rotvec's error ((6 + 1.5 |r|) u, relative on the vector part) through to_rotvec (the
        // log bound 16 u phi, twice for the full angle, plus 2x the quaternion error in the angle and
        // |r| times it in the direction): < 40 u |r| at every size, absolute beyond pi.
        const vec3<T> back = to_rotvec(from_rotvec(r));
        const long double err = max_error(back, short_rotvec_ld(r));
        const long double bound = 40 * u * theta;
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        CHECK(length(cast<long double>(back)) <= 3.14159265358979323846L + 4 * u);
    }
    for (int i = 0; i < 10000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const vec3<T> r = to_rotvec(q);
        // Reference: 2 atan2(|s|, |w|) s / |s| with the sign of w, in long double.
        const quat<long double> c = canonical(cast<long double>(q));
        const long double s = length(vector_part(c)), phi = std::atan2(s, c.w);
        const vld ref = vector_part(c) * (2 * phi / s);
        // The log bound, 16 u phi per component, for the full angle 2 phi.
        CHECK(max_error(r, ref) <= 16 * u * 2 * phi);
        CHECK(to_rotvec(-q) == r);  // the double cover: -q is the same rotation
        const Eigen::AngleAxis<T> e(to_eigen(q));
        CHECK(max_error(r, from_eigen(Eigen::Matrix<T, 3, 1>(e.axis() * e.angle()))) <=
              16 * u * 2 * phi + 8 * u * 2 * phi);
        // From the matrix: to_axis_angle(R)'s 32 eps on the angle and 32 eps / sin on the axis.
        const long double sin_a = std::sin(2 * phi);
        if (sin_a > 1e-2L) CHECK(max_error(to_rotvec(to_mat3(q)), ref) <= 64 * u * (1 + 2 * phi / sin_a));
    }
    MESSAGE("to_rotvec(from_rotvec(r)): worst error / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("rotation vectors: series, near and at pi, beyond pi, zero, denormal, huge, NaN, Inf", T,
                   ROTA_TEST_SCALARS) {
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T eps = epsilon<T>;
    // Tiny: exact in both directions (sin(t)/t = 1 - t^2/6 rounds to 1; atan(r)/r likewise).
    const vec3<T> tiny{T(1e-30), 0, 0};
    CHECK(from_rotvec(tiny) == quat<T>{T(1e-30) / 2, 0, 0, 1});
    CHECK(to_rotvec(from_rotvec(tiny)) == tiny);
    const T denormal = std::numeric_limits<T>::denorm_min() * 8;
    CHECK(from_rotvec(vec3<T>{0, denormal, 0}) == quat<T>{0, denormal / 2, 0, 1});
    CHECK(to_rotvec(quat<T>{0, denormal / 2, 0, 1}) == vec3<T>{0, denormal, 0});
    // Zero.
    CHECK(from_rotvec(vec3<T>{}) == quat<T>::identity());
    CHECK(to_rotvec(quat<T>::identity()) == vec3<T>{});
    CHECK(to_rotvec(quat<T>{0, 0, 0, 0}) == vec3<T>{});
    // Near pi the angle stays within a few eps (it comes from atan2, not acos).
    for (const T delta : {T(1e-3), T(1e-5), T(64) * eps}) {
        const vec3<T> r = normalize(vec3<T>{1, 2, 3}) * (pi<T> - delta);
        CHECK(rota_test::abs_diff(length(to_rotvec(from_rotvec(r))), ld(length(r))) <= 16 * rota_test::eps<T>);
    }
    // At pi: w = cos(pi/2) rounds to +-a few eps; either sign, the short vector is +-pi n.
    const vec3<T> n = normalize(vec3<T>{1, 2, 3});
    const vec3<T> at_pi = to_rotvec(from_rotvec(n * pi<T>));
    CHECK(rota_test::abs_diff(length(at_pi), pi<T>) <= 8 * rota_test::eps<T>);
    CHECK(std::abs(std::abs(ld(dot(normalize(at_pi), n))) - 1) <= 8 * rota_test::eps<T>);
    // The exact half-turn (w = 0): r and -r are the same rotation; the first non-zero component wins.
    CHECK(approx_equal(to_rotvec(quat<T>{0, -1, 0, 0}), vec3<T>{0, pi<T>, 0}, 2 * eps));
    CHECK(approx_equal(to_rotvec(quat<T>{0, 1, 0, 0}), vec3<T>{0, pi<T>, 0}, 2 * eps));
    // Beyond pi: 3pi/2 about z is -pi/2 about z.
    CHECK(approx_equal(to_rotvec(from_rotvec(vec3<T>{0, 0, 3 * half_pi<T>})), vec3<T>{0, 0, -half_pi<T>}, 8 * eps));
    CHECK(from_rotvec(vec3<T>{0, 0, 3 * half_pi<T>}).w < 0);
    // A non-unit quaternion is normalised first.
    const quat<T> q = from_rotvec(vec3<T>{T(0.3), T(-0.2), T(0.1)});
    CHECK(approx_equal(to_rotvec(q * T(5)), to_rotvec(q), 4 * eps));
    // From a matrix.
    CHECK(approx_equal(to_rotvec(rota_test::rx(T(0.25))), vec3<T>{T(0.25), 0, 0}, 8 * eps));
    CHECK(approx_equal(to_rotvec(rota_test::ry(T(1e-6))), vec3<T>{0, T(1e-6), 0}, T(8e-6) * eps));
    // Huge but finite: the rescaled length keeps the result finite; NaN and Inf give NaN.
    CHECK(is_finite(from_rotvec(vec3<T>{std::numeric_limits<T>::max() / 4, 0, 0})));
    CHECK(all_nan(from_rotvec(vec3<T>{nan, 0, 0})));
    CHECK(all_nan(from_rotvec(vec3<T>{0, inf, 0})));
    CHECK(all_nan(to_rotvec(quat<T>{nan, 0, 0, 1})));
    CHECK(all_nan(to_rotvec(quat<T>{0, 0, 0, inf})));
}

// ---- hat and vee -------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("hat(v) u = v x u; vee(hat(v)) = v; vee takes the skew-symmetric part", T, ROTA_TEST_SCALARS) {
    rng g(0x503);
    for (int i = 0; i < 1000; ++i) {
        const vec3<T> v = g.vec3_in(T(-2), T(2)), u = g.vec3_in(T(-2), T(2));
        // Each component of hat(v) u is two products and a difference: the same roundings as cross
        // (bit for bit unless contracted; then each side within gamma_2 |v||u|: k = 2 gamma_2, scale
        // = |v||u|).
        REQUIRE(rota_test::same_unless_contracted(hat(v) * u, cross(v, u),
                                                  2 * rota_test::gamma<T>(2) * rota_test::ld(length(v) * length(u))));
        REQUIRE(vee(hat(v)) == v);
        REQUIRE(transpose(hat(v)) == -hat(v));
        const mat3<T> m = g.mat3_in(T(-1), T(1));
        // vee(m) = vee((m - m^T) / 2): the symmetric part contributes nothing.
        REQUIRE(max_error(vee(m), vee((m - transpose(m)) * T(0.5))) <= 2 * rota_test::eps<T>);
    }
    static_assert(vee(hat(vec3d{1, 2, 3})) == vec3d{1, 2, 3});
}

// ---- the Jacobians of the exponential map -------------------------------------------------------------

TEST_CASE("the Jacobians' formulas: exp(theta + d) = exp(theta) exp(J_r d) = exp(J_l d) exp(theta)") {
    rng g(0x504);
    // Central differences in long double on the exact maps, against rota's Jacobians in long
    // double: truncation h^2 / 6 times the third derivative (measured ~2e-8 at h = 1e-3 for
    // |theta| <= 3, so that derivative is below 0.2), rounding ~1e-19 / h. With h = 1e-4: below
    // 1e-9 + 1e-15; a wrong coefficient would be off by far more (its terms are ~|theta|^2 / 6).
    const long double h = 1e-4L;
    const auto exp_m = [](const vec3<long double>& v) { return to_mat3(from_rotvec(v)); };
    for (int i = 0; i < 500; ++i) {
        const vec3<long double> theta = g.unit_vec3<long double>() * g.uniform(0.0L, 3.0L);
        const mat3<long double> r = exp_m(theta), rt = transpose(r);
        const mat3<long double> jr = right_jacobian(theta), jl = left_jacobian(theta);
        for (std::size_t k = 0; k < 3; ++k) {
            vec3<long double> e{};
            e[k] = h;
            const vec3<long double> right =
                (to_rotvec(rt * exp_m(theta + e)) - to_rotvec(rt * exp_m(theta - e))) / (2 * h);
            const vec3<long double> left =
                (to_rotvec(exp_m(theta + e) * rt) - to_rotvec(exp_m(theta - e) * rt)) / (2 * h);
            REQUIRE(max_error(jr.col[k], right) <= 1e-9L);
            REQUIRE(max_error(jl.col[k], left) <= 1e-9L);
        }
        REQUIRE(max_error(jl, r * jr) <= 1e-17L);  // J_l = R J_r
    }
}

TEST_CASE_TEMPLATE("right and left Jacobians and their inverses are accurate in float and double", T, float, double) {
    rng g(0x505);
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> theta = g.unit_vec3<T>() * g.uniform(T(0), T(3));
        const long double phi2 = rota_test::ld(dot(theta, theta));
        // J = I - alpha [theta]x + beta [theta]x^2: the coefficients carry a few u (beta's closed form
        // loses ~6u / phi^2 to phi - sin phi just above the series' range, times |[theta]x^2| ~ phi^2),
        // the products and sums a few u times |theta|^2: below 16 u (1 + |theta|^2).
        const long double tol = 16 * rota_test::u<T> * (1 + phi2);
        const vec3<long double> tl = cast<long double>(theta);
        REQUIRE(max_error(right_jacobian(theta), right_jacobian(tl)) <= tol);
        REQUIRE(max_error(left_jacobian(theta), left_jacobian(tl)) <= tol);
        // The inverses grow toward |theta| = 2 pi (|J^-1| <= ~3 here): the same bound times 3.
        REQUIRE(max_error(right_jacobian_inverse(theta), right_jacobian_inverse(tl)) <= 3 * tol);
        REQUIRE(max_error(left_jacobian_inverse(theta), left_jacobian_inverse(tl)) <= 3 * tol);
        REQUIRE(max_error(right_jacobian_inverse(tl) * right_jacobian(tl), mat3<long double>::identity()) <= 1e-17L);
        REQUIRE(max_error(left_jacobian(theta), transpose(right_jacobian(theta))) <= tol);
    }

    // At zero all four are the identity exactly; NaN gives NaN.
    CHECK(right_jacobian(vec3<T>{}) == mat3<T>::identity());
    CHECK(left_jacobian_inverse(vec3<T>{}) == mat3<T>::identity());
    CHECK(all_nan(right_jacobian(vec3<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0})));
}
