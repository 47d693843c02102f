// SPDX-License-Identifier: MIT
// Tests of rota/quat.hpp: the Hamilton product and its identities, conjugate, inverse, norm,
// normalize and canonical, against glm::quat and long double recomputation.
#include <cmath>
#include <cstddef>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::max_error;
using rota_test::rng;

static_assert(std::is_trivially_copyable_v<quatf> && std::is_standard_layout_v<quatd>);
static_assert(sizeof(quatf) == 16 && offsetof(quatf, x) == 0 && offsetof(quatf, w) == 12);
static_assert(quatf{} == quatf{0, 0, 0, 1});
static_assert(quatd::identity() == quatd{0, 0, 0, 1});
static_assert(quatd::from_wxyz(1, 2, 3, 4) == quatd{2, 3, 4, 1});
static_assert(quatd::from_parts({1, 2, 3}, 4) == quatd{1, 2, 3, 4});
static_assert(vector_part(quatd{1, 2, 3, 4}) == vec3d{1, 2, 3});
static_assert(pure_quat(vec3d{1, 2, 3}) == quatd{1, 2, 3, 0});
// i j = k, j k = i, k i = j, i^2 = -1 (lecture, "Properties of imaginary basis vectors").
static_assert(quatd{1, 0, 0, 0} * quatd{0, 1, 0, 0} == quatd{0, 0, 1, 0});
static_assert(quatd{0, 1, 0, 0} * quatd{0, 0, 1, 0} == quatd{1, 0, 0, 0});
static_assert(quatd{0, 0, 1, 0} * quatd{1, 0, 0, 0} == quatd{0, 1, 0, 0});
static_assert(quatd{1, 0, 0, 0} * quatd{1, 0, 0, 0} == quatd{0, 0, 0, -1});
static_assert(conjugate(quatd{1, 2, 3, 4}) == quatd{-1, -2, -3, 4});
static_assert(length_squared(quatd{1, 2, 3, 4}) == 30);
static_assert(canonical(quatd{1, 2, 3, -4}) == quatd{-1, -2, -3, 4});
static_assert(dot(quatd{1, 2, 3, 4}, quatd{1, 1, 1, 1}) == 10);
static_assert(quatd{1, 2, 3, 4} * 2.0 == quatd{2, 4, 6, 8});

namespace {
const auto i_ = [](auto s) { return quat<decltype(s)>{1, 0, 0, 0}; };
const auto j_ = [](auto s) { return quat<decltype(s)>{0, 1, 0, 0}; };
const auto k_ = [](auto s) { return quat<decltype(s)>{0, 0, 1, 0}; };
const auto one_ = [](auto s) { return quat<decltype(s)>{0, 0, 0, 1}; };

template <class T>
long double max_error(const quat<T>& a, const quat<T>& b) {
    long double e = 0;
    for (const auto d : {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}) e = std::fmax(e, std::abs(d));
    return e;
}
}  // namespace

TEST_CASE_TEMPLATE("the quaternion units multiply as the lecture states", T, ROTA_TEST_SCALARS) {
    const T s{};
    const quat<T> i = i_(s), j = j_(s), k = k_(s), one = one_(s);
    CHECK(i * i == -one);
    CHECK(j * j == -one);
    CHECK(k * k == -one);
    CHECK(i * j == k);
    CHECK(j * i == -k);  // non-commutative
    CHECK(j * k == i);
    CHECK(k * j == -i);
    CHECK(k * i == j);
    CHECK(i * k == -j);
    CHECK(i * j * k == -one);
    CHECK(one * i == i);
    CHECK(i * one == i);
}

TEST_CASE_TEMPLATE("the product matches glm::quat on 10^4 random inputs", T, float, double) {
    rng g(0x9a7);
    long double worst = 0;
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.quat_in(T(-2), T(2)), b = g.quat_in(T(-2), T(2));
        const quat<T> p = a * b;
        const quat<T> gp = from_glm(to_glm(a) * to_glm(b));
        // Each component is a sum of four products: within gamma_4 sum|terms| <= gamma_4 |a||b|
        // (Cauchy-Schwarz), so the libraries agree within 2 gamma_4 |a||b|.
        const long double bound = 2 * gamma<T>(4) * rota_test::ld(length(a) * length(b));
        worst = std::fmax(worst, max_error(p, gp) / bound);
        CHECK(from_glm(glm::conjugate(to_glm(a))) == conjugate(a));
        // inverse = conj / |q|^2 in both; the dot products are summed in different orders.
        CHECK(max_error(inverse(a), from_glm(glm::inverse(to_glm(a)))) <= 2 * gamma<T>(5) / rota_test::ld(length(a)));
        CHECK(max_error(normalize(a), from_glm(glm::normalize(to_glm(a)))) <= 2 * gamma<T>(7));
        CHECK(rota_test::abs_diff(length(a), glm::length(to_glm(a))) <= 2 * gamma<T>(4) * rota_test::ld(length(a)));
        CHECK(rota_test::abs_diff(dot(a, b), glm::dot(to_glm(a), to_glm(b))) <=
              2 * gamma<T>(4) * rota_test::ld(length(a) * length(b)));
    }
    CHECK(worst <= 1);
}

TEST_CASE_TEMPLATE("product identities: conjugate of a product, associativity, norm", T, ROTA_TEST_SCALARS) {
    rng g(0x1d);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>(), c = g.unit_quat<T>();
        // (a b)* = b* a*: the same products, summed in another order: 2 gamma_4 apart.
        CHECK(max_error(conjugate(a * b), conjugate(b) * conjugate(a)) <= 2 * gamma<T>(4));
        // Associative up to rounding: each side is within ~2 gamma_4 of the exact product of unit
        // quaternions, so the sides are within 4 gamma_4.
        CHECK(max_error((a * b) * c, a * (b * c)) <= 4 * gamma<T>(4));
        // |a b| = |a| |b|.
        CHECK(std::abs(length(a * b) - 1) <= 4 * gamma<T>(4));
    }
    // Non-commutative in general: a fixed pair whose products differ.
    const quat<T> a = normalize(quat<T>{1, 0, 0, 1}), b = normalize(quat<T>{0, 1, 0, 1});
    CHECK_FALSE(approx_equal(a * b, b * a, T(0.1)));
}

TEST_CASE_TEMPLATE("q v q* rotates v: a quarter turn about z takes x to y", T, ROTA_TEST_SCALARS) {
    const T h = inv_sqrt2<T>;
    const quat<T> q{0, 0, h, h};  // (n sin(theta/2), cos(theta/2)) with n = z, theta = 90 degrees
    const quat<T> rotated = q * pure_quat(vec3<T>{1, 0, 0}) * conjugate(q);
    CHECK(approx_equal(rotated, quat<T>{0, 1, 0, 0}, 4 * epsilon<T>));
    // Composition: q1 q2 applies q2 first (lecture, "Composition of rotations").
    const quat<T> qx{h, 0, 0, h};  // quarter turn about x
    const quat<T> composed = q * qx;
    const quat<T> y_then = composed * pure_quat(vec3<T>{0, 1, 0}) * conjugate(composed);
    // qx takes y to z, then q (about z) leaves z where it is.
    CHECK(approx_equal(y_then, quat<T>{0, 0, 1, 0}, 8 * epsilon<T>));
}

TEST_CASE_TEMPLATE("inverse: q q^-1 = 1 for any non-zero q; zero gives zero; NaN propagates", T, ROTA_TEST_SCALARS) {
    rng g(0x1ff);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = g.quat_in(T(-3), T(3));
        if (length(q) < T(0.1)) continue;
        CHECK(approx_equal(q * inverse(q), quat<T>::identity(), T(2 * gamma<T>(8))));
    }
    CHECK(inverse(quat<T>{0, 0, 0, 0}) == quat<T>{0, 0, 0, 0});
    const T tiny = std::numeric_limits<T>::min() * 4;  // |q|^2 underflows to zero
    const quat<T> small{tiny, 0, 0, tiny};
    CHECK(approx_equal(inverse(small) * tiny * tiny * 2, conjugate(small), 4 * epsilon<T> * tiny));
    const T huge = std::numeric_limits<T>::max() / 4;  // |q|^2 overflows
    const quat<T> big{0, huge, 0, 0};
    CHECK(approx_equal(inverse(big) * huge, quat<T>{0, -1, 0, 0}, 4 * epsilon<T>));
    const quat<T> bad = inverse(quat<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 1});
    CHECK(std::isnan(bad.x));
    CHECK(std::isnan(bad.w));
}

TEST_CASE_TEMPLATE("normalize: unit within gamma_8; zero gives the identity; tiny and huge rescale", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x404);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = g.quat_in(T(-100), T(100));
        CHECK(std::abs(static_cast<long double>(length(normalize(q))) - 1) <= gamma<T>(8));
    }
    CHECK(normalize(quat<T>{0, 0, 0, 0}) == quat<T>{0, 0, 0, 0});  // no direction: zero, as for vectors
    const T d = std::numeric_limits<T>::denorm_min();
    CHECK(normalize(quat<T>{0, 0, d, 0}) == quat<T>{0, 0, 1, 0});
    const T huge = std::numeric_limits<T>::max();
    CHECK(approx_equal(normalize(quat<T>{huge, huge, huge, huge}), quat<T>{T(0.5), T(0.5), T(0.5), T(0.5)},
                       4 * epsilon<T>));
    const quat<T> bad = normalize(quat<T>{0, std::numeric_limits<T>::infinity(), 0, 1});
    CHECK(std::isnan(bad.y));
    CHECK(std::isnan(bad.w));
}

TEST_CASE_TEMPLATE("canonical picks w >= 0 and breaks the w = 0 tie on the vector part", T, ROTA_TEST_SCALARS) {
    CHECK(canonical(quat<T>{1, 2, 3, 4}) == quat<T>{1, 2, 3, 4});
    CHECK(canonical(quat<T>{1, 2, 3, -4}) == quat<T>{-1, -2, -3, 4});
    CHECK(canonical(quat<T>{-1, 2, 3, 0}) == quat<T>{1, -2, -3, 0});
    CHECK(canonical(quat<T>{0, -1, 3, 0}) == quat<T>{0, 1, -3, 0});
    CHECK(canonical(quat<T>{0, 0, -1, 0}) == quat<T>{0, 0, 1, 0});
    const quat<T> negative_zero_w = canonical(quat<T>{0, 1, 0, -T(0)});
    CHECK(negative_zero_w == quat<T>{0, 1, 0, 0});
    CHECK_FALSE(std::signbit(negative_zero_w.w));
    rng g(0xca);
    for (int n = 0; n < 1000; ++n) {
        const quat<T> q = g.unit_quat<T>();
        CHECK(canonical(q) == canonical(-q));
        CHECK(canonical(q).w >= 0);
    }
    CHECK(std::isnan(canonical(quat<T>{0, 0, 0, std::numeric_limits<T>::quiet_NaN()}).w));
}

TEST_CASE_TEMPLATE("lerp of quaternions is component-wise and leaves the unit sphere", T, ROTA_TEST_SCALARS) {
    const quat<T> a = quat<T>::identity(), b{1, 0, 0, 0};
    const quat<T> mid = lerp(a, b, T(0.5));
    CHECK(mid == quat<T>{T(0.5), 0, 0, T(0.5)});
    CHECK(length(mid) < T(0.75));  // not a unit quaternion: normalise it (nlerp) to get a rotation
}

// ---- exp, log, pow ---------------------------------------------------------------------------------

namespace {
using qld = quat<long double>;

long double vector_length(const qld& q) {
    return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
}

// The textbook closed forms, evaluated in long double (independent of rota's series branches).
qld exp_ref(const qld& q) {
    const long double theta = vector_length(q), e = std::exp(q.w);
    const long double k = theta == 0 ? 1 : std::sin(theta) / theta;
    return {e * k * q.x, e * k * q.y, e * k * q.z, e * std::cos(theta)};
}
qld log_ref(const qld& q) {
    const long double s = vector_length(q), k = std::atan2(s, q.w) / s;
    return {k * q.x, k * q.y, k * q.z, std::log(std::sqrt(s * s + q.w * q.w))};
}
qld pow_ref(const qld& q, long double t) {
    const long double s = vector_length(q), phi = std::atan2(s, q.w);
    const long double m = std::pow(std::sqrt(s * s + q.w * q.w), t), k = m * std::sin(t * phi) / s;
    return {k * q.x, k * q.y, k * q.z, m * std::cos(t * phi)};
}

// A quaternion whose vector part has length 10^e, e uniform in [lo, hi], and w in [-2, 2].
template <class T>
quat<T> random_quat(rng& g, T lo, T hi) {
    const vec3<T> n = g.unit_vec3<T>();
    const long double len = std::pow(10.0L, rota_test::ld(g.uniform(lo, hi)));
    return quat<T>::from_parts(cast<T>(cast<long double>(n) * len), g.uniform(T(-2), T(2)));
}

template <class T>
long double max_error_ld(const quat<T>& a, const qld& b) {
    return std::fmax(std::fmax(rota_test::abs_diff(a.x, b.x), rota_test::abs_diff(a.y, b.y)),
                     std::fmax(rota_test::abs_diff(a.z, b.z), rota_test::abs_diff(a.w, b.w)));
}
}  // namespace

TEST_CASE_TEMPLATE("exp is e^w (v sin|v| / |v|, cos|v|) within (6 + 3|v|) u e^w on 10^4 quaternions", T, float,
                   double) {
    rng g(0xe4a);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int n = 0; n < 10000; ++n) {
        // |v| from 1e-30 (float: 1e-30 squared underflows) to 10: the series, the closed form, beyond pi.
        const quat<T> q = random_quat(g, T(-30), T(1));
        const quat<T> e = exp(q);
        const long double theta = vector_length(cast<long double>(q));
        // sin, cos, exp within 1 ulp (2u); the angle |v| carries 2u relative, which moves sin|v|/|v|
        // by at most 1.2 * 2u absolute and cos|v| by |v| 2u; products and the division add 1.5u.
        const long double bound = (6 + 3 * theta) * u * std::exp(rota_test::ld(q.w));
        const long double err = max_error_ld(e, exp_ref(cast<long double>(q)));
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
    }
    MESSAGE("exp: worst error / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("exp agrees with glm::exp on pure quaternions with |v| >= epsilon, where GLM is right", T, float,
                   double) {
    rng g(0xe4b);
    for (int n = 0; n < 10000; ++n) {
        quat<T> q = random_quat(g, T(-6), T(1));
        q.w = 0;
        const long double theta = vector_length(cast<long double>(q));
        // GLM: cos|v| and sin|v| * v / |v|; both within (6 + 3|v|) u of exact.
        CHECK(max_error(exp(q), from_glm(glm::exp(to_glm(q)))) <= 2 * (6 + 3 * theta) * rota_test::unit_roundoff<T>);
    }
}

TEST_CASE("glm::exp fails at a zero vector part and drops e^w; rota's exp does not (GLM_FORCE_CTOR_INIT off)") {
    // Without GLM_FORCE_CTOR_INIT (this file), GLM returns a value-initialised quaternion, all zeros,
    // whenever |v| < epsilon: exp(log(identity)) is 0, and squad built on it returns non-unit results.
    const glm::quat g0 = glm::exp(glm::quat(0, 0, 0, 0));
    CHECK((g0.w == 0 && g0.x == 0 && g0.y == 0 && g0.z == 0));
    CHECK(exp(quatf{0, 0, 0, 0}) == quatf::identity());
    const glm::quat g_tiny = glm::exp(glm::quat(0, 1e-9f, 0, 0));
    CHECK(g_tiny.w == 0);
    CHECK(exp(quatf{1e-9f, 0, 0, 0}) == quatf{1e-9f, 0, 0, 1});  // sin(t)/t = 1 - t^2/6 rounds to 1
    const glm::quat g_id = glm::exp(glm::log(glm::quat(1, 0, 0, 0)));
    CHECK(g_id.w == 0);
    CHECK(exp(log(quatf::identity())) == quatf::identity());
    // The real part: exp((0, 0, 0, 1)) = e. GLM returns 0 here, and ignores w everywhere.
    CHECK(glm::exp(glm::quat(1, 0, 0, 0)).w == 0);
    CHECK(std::abs(exp(quatd{0, 0, 0, 1}).w - 2.718281828459045) <= 4e-16);
    const glm::dquat g_general = glm::exp(glm::dquat(0.5, 0.3, 0.2, 0.1));
    const quatd general = exp(quatd{0.3, 0.2, 0.1, 0.5});
    CHECK(std::abs(length(general) - std::exp(0.5)) <= 8 * epsilon<double>);  // |exp(q)| = e^w
    CHECK(std::abs(glm::length(g_general) - 1) <= 8 * epsilon<double>);       // GLM: |exp(q)| = 1
}

TEST_CASE_TEMPLATE("log's vector part is within 16 u phi and its real part within (3 + 2|ln|q||) u, 10^4 cases", T,
                   float, double) {
    rng g(0xe4c);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_v = 0, worst_w = 0;
    for (int n = 0; n < 10000; ++n) {
        // |v| / |w| from 1e-30 to 1e3 and |q| over six decades: small angles, half-turns, w < 0.
        quat<T> q = random_quat(g, T(-30), T(3));
        q = q * static_cast<T>(std::pow(10.0L, rota_test::ld(g.uniform(T(-3), T(3)))));
        const quat<T> l = log(q);
        const qld ref = log_ref(cast<long double>(q));
        const long double phi = vector_length(ref);
        // Vector part: two normalisations (3u each on the direction) and atan2 of (|v|, w), each
        // carrying ~3u relative, with sensitivity <= 1, plus atan2's own ulp: 14u phi.
        const long double ev = std::fmax(std::fmax(rota_test::abs_diff(l.x, ref.x), rota_test::abs_diff(l.y, ref.y)),
                                         rota_test::abs_diff(l.z, ref.z));
        CHECK(ev <= 16 * u * phi);
        worst_v = std::fmax(worst_v, ev / (16 * u * phi));
        // Real part: 0.5 ln(|q|^2) with |q|^2 within 4u (relative), so 2u absolute, plus log's ulp.
        const long double ew = rota_test::abs_diff(l.w, ref.w);
        CHECK(ew <= (3 + 2 * std::abs(ref.w)) * u);
        worst_w = std::fmax(worst_w, ew / ((3 + 2 * std::abs(ref.w)) * u));
    }
    MESSAGE("log: worst error / bound: vector " << static_cast<double>(worst_v) << ", real "
                                                << static_cast<double>(worst_w));
}

TEST_CASE_TEMPLATE("log agrees with glm::log where |v| >= epsilon; GLM drops a smaller vector part", T, float, double) {
    rng g(0xe4d);
    const long double u = rota_test::unit_roundoff<T>;
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = random_quat(g, T(-3), T(1));
        const qld ref = log_ref(cast<long double>(q));
        // GLM: atan(|v|, w) / |v| * v and 0.5 log(|q|^2), the same closed form: both within the bounds above.
        CHECK(max_error(log(q), from_glm(glm::log(to_glm(q)))) <=
              2 * (16 * u * vector_length(ref) + (3 + 2 * std::abs(ref.w)) * u));
    }
    // A rotation by epsilon rad: GLM's log sees |v| < epsilon and returns (0, 0, 0, ln w), so the
    // rotation is lost (squad/intermediate then see no rotation at all). rota keeps v / w.
    const quat<T> small = from_axis_angle(vec3<T>{0, 0, 1}, epsilon<T>);
    CHECK(glm::log(to_glm(small)).z == 0);
    const long double half = rota_test::eps<T> / 2;
    CHECK(rota_test::abs_diff(log(small).z, half) <= 4 * u * half);
}

TEST_CASE_TEMPLATE("exp(log(q)) = q and log(exp(q)) = q for |v| < pi", T, ROTA_TEST_SCALARS) {
    rng g(0xe4e);
    const long double u = rota_test::unit_roundoff<T>;
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = random_quat(g, T(-20), T(0.4));  // |v| up to 2.5 < pi
        // log's error (16 u phi on v, (3 + 2|ln|q||) u on w) moved through exp (Lipschitz e^w on
        // the real part, e^w on the vector part), plus exp's own (6 + 3 phi) u e^w.
        const qld ref = log_ref(cast<long double>(q));
        const long double phi = vector_length(ref), scale = rota_test::ld(length(q));
        const long double bound = scale * u * (6 + 3 * phi + 28 * phi + 3 + 2 * std::abs(ref.w));
        CHECK(max_error_ld(exp(log(q)), cast<long double>(q)) <= bound);
        // Back: |v| < pi, so log(exp(q)) is q again, within exp's error divided by |exp(q)| = e^w
        // (log is 1-Lipschitz in the relative sense for |v| <= 2.5 < pi: 1/sin(|v|) <= 1.7).
        // exp's error, (6 + 3|v|) u e^w per component (twice that in norm), relative to |exp(q)| = e^w,
        // is amplified at most phi / sin(phi) <= 4.2 by log for phi <= 2.5; then log's own error.
        const long double theta = vector_length(cast<long double>(q));
        const long double back = 9 * (6 + 3 * theta) * u + 16 * u * theta + (3 + 2 * std::abs(rota_test::ld(q.w))) * u;
        CHECK(max_error_ld(log(exp(q)), cast<long double>(q)) <= back);
    }
}

TEST_CASE_TEMPLATE("pow(q, t) = exp(t log q) within its error bound; agrees with glm::pow at moderate angles", T, float,
                   double) {
    rng g(0xe4f);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = random_quat(g, T(-20), T(1)) * g.uniform(T(0.5), T(2));
        const T t = g.uniform(T(-3), T(3));
        const qld ref = pow_ref(cast<long double>(q), rota_test::ld(t));
        const qld lq = log_ref(cast<long double>(q));
        const long double phi = vector_length(lq), mag = std::pow(rota_test::ld(length(q)), rota_test::ld(t));
        // log's error (16 u phi, (3 + 2|ln|q||) u) times |t|, plus the rounding of t * log, moved through
        // exp (|d exp| <= e^w' |d|, components counted once each: sqrt(3) on the vector part), plus exp's
        // (6 + 3 |t| phi) u e^w'.
        const long double at = std::abs(rota_test::ld(t));
        const long double bound =
            mag * u * (6 + 3 * at * phi + at * (28 * phi + 4 + 3 * std::abs(lq.w)) + 2 * at * phi);
        const long double err = max_error_ld(pow(q, t), ref);
        CHECK(err <= bound);
        worst = std::fmax(worst, err / bound);
        // GLM's pow is right where its angle is not small (its branch drops |v|^2 < epsilon, an
        // absolute threshold, so small |q| lose larger angles), t is not within epsilon of 0, and not
        // w < -cos(1/2) |q| (its asin branch loses the sign of w).
        const long double w_rel = rota_test::ld(q.w) / rota_test::ld(length(q)),
                          s = vector_length(cast<long double>(q));
        if (s > 1e-2L * rota_test::ld(length(q)) && s * s > 4 * rota_test::eps<T> && at > 1e-3L && w_rel > -0.87L) {
            CHECK(max_error(pow(q, t), from_glm(glm::pow(to_glm(q), t))) <= 4 * bound + 64 * u * mag);
        }
    }
    MESSAGE("pow: worst error / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("pow identities: q^1 = q, q^2 = q q, q^-1 = inverse, (q^(1/2))^2 = q", T, ROTA_TEST_SCALARS) {
    rng g(0xe50);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q = g.unit_quat<T>();
        // The pow bound with |t| <= 2, phi <= pi, |q| = 1 is (6 + 6 pi + 2 (30 pi + 4)) u < 240 u;
        // the products on the right add 2 gamma_4.
        const T tol = T(128) * epsilon<T>;
        CHECK(approx_equal(pow(q, T(1)), q, tol));
        CHECK(approx_equal(pow(q, T(2)), q * q, tol));
        CHECK(approx_equal(pow(q, T(-1)), inverse(q), tol));
        const quat<T> root = pow(q, T(0.5));
        CHECK(approx_equal(root * root, q, tol));
        CHECK(root.w >= -tol);  // the principal root: angle phi / 2 in [0, pi / 2]
    }
}

TEST_CASE_TEMPLATE("glm::pow loses the sign of w when w < -cos(1/2) |q|: glm::pow(q, 2) != q q; rota's is q q", T,
                   float, double) {
    // GLM takes the angle from asin(|v| / |q|) whenever |w| / |q| > cos(1/2), which is pi minus the
    // true angle when w < 0: it returns the power of (v, -w) instead.
    const T w = T(-0.95), x = T(0.1), y = T(0.2);
    const quat<T> q{x, y, std::sqrt(1 - w * w - x * x - y * y), w};
    const quat<T> theirs = from_glm(glm::pow(to_glm(q), T(2)));
    CHECK(length(theirs - q * q) > T(0.5));
    CHECK(approx_equal(pow(q, T(2)), q * q, T(128) * epsilon<T>));  // the identities test's bound
    const quat<T> mirrored{x, y, q.z, -w};
    CHECK(approx_equal(theirs, mirrored * mirrored, T(1e-4)));  // what GLM computed
}

TEST_CASE_TEMPLATE("pow keeps small angles (glm::pow drops them) and defines the negative reals", T, float, double) {
    // A rotation by sqrt(epsilon) rad (3e-4 in float, 1.5e-8 in double): GLM's pow sees
    // |v|^2 < epsilon and returns the real power w^t, without rotation.
    const T theta = std::sqrt(epsilon<T>);
    const quat<T> small = from_axis_angle(vec3<T>{0, 0, 1}, theta);
    const quat<T> half = pow(small, T(0.5));
    const long double quarter = rota_test::ld(theta) / 4;  // pow(q, 1/2) turns by theta / 2
    CHECK(rota_test::abs_diff(half.z, std::sin(quarter)) <= 4 * rota_test::eps<T> * quarter);
    CHECK(glm::pow(to_glm(small), T(0.5)).z == 0);
    // sqrt(-1): GLM computes acos(-1) then divides by sin(pi) ~ 0 and returns NaN. rota uses the x
    // axis for the logarithm of a negative real, so pow(-1, 0.5) = i.
    CHECK(std::isnan(glm::pow(glm::qua<T>(-1, 0, 0, 0), T(0.5)).w));
    CHECK(approx_equal(pow(quat<T>{0, 0, 0, -1}, T(0.5)), quat<T>{1, 0, 0, 0}, 2 * epsilon<T>));
}

TEST_CASE_TEMPLATE("exp, log and pow: zero, negative reals, overflow, NaN and Inf have defined results", T,
                   ROTA_TEST_SCALARS) {
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const quat<T> zero{0, 0, 0, 0};
    // exp
    CHECK(exp(zero) == quat<T>::identity());
    CHECK(exp(quat<T>{0, 0, 0, -inf}) == zero);
    CHECK(exp(quat<T>{0, 0, 0, inf}) == quat<T>{0, 0, 0, inf});
    const T too_big = std::log(std::numeric_limits<T>::max()) * 2;  // e^w overflows: zeros stay zero
    CHECK(exp(quat<T>{0, 0, 0, too_big}) == quat<T>{0, 0, 0, inf});
    CHECK(std::isnan(exp(quat<T>{nan, 0, 0, 0}).w));
    CHECK(std::isnan(exp(quat<T>{0, 0, 0, nan}).x));
    CHECK(std::isnan(exp(quat<T>{inf, 0, 0, 0}).y));
    // |v| whose square overflows: the rescaled length keeps the angle finite.
    const T huge = std::numeric_limits<T>::max() / 4;
    CHECK(is_finite(exp(quat<T>{huge, 0, 0, 0})));
    // log
    const quat<T> log0 = log(zero);
    CHECK((log0.x == 0 && log0.y == 0 && log0.z == 0 && log0.w == -inf));
    CHECK(exp(log0) == zero);
    CHECK(approx_equal(log(quat<T>{0, 0, 0, -2}), quat<T>{pi<T>, 0, 0, std::log(T(2))}, 2 * epsilon<T>));
    CHECK(log(quat<T>{0, 0, 0, 1}) == zero);
    CHECK(approx_equal(log(quat<T>{0, 0, 0, 3}), quat<T>{0, 0, 0, std::log(T(3))}, 2 * epsilon<T>));
    for (const quat<T>& bad : {quat<T>{nan, 0, 0, 1}, quat<T>{0, 0, 0, inf}, quat<T>{0, -inf, 0, 1}}) {
        const quat<T> l = log(bad);
        CHECK((std::isnan(l.x) && std::isnan(l.y) && std::isnan(l.z) && std::isnan(l.w)));
    }
    // A vector part whose square underflows is kept exactly (w > 0), or gives the right axis (w < 0).
    const T tiny = std::numeric_limits<T>::denorm_min() * 8;
    CHECK(log(quat<T>{0, tiny, 0, 1}) == quat<T>{0, tiny, 0, 0});
    CHECK(approx_equal(log(quat<T>{0, tiny, 0, -1}), quat<T>{0, pi<T>, 0, 0}, 2 * epsilon<T>));
    // |q|^2 out of range: ln|q| from the rescaled norm.
    CHECK(
        rota_test::abs_diff(log(quat<T>{0, 0, huge, huge}).w, std::log(rota_test::ld(huge)) + 0.5L * std::log(2.0L)) <=
        4 * rota_test::eps<T> * std::log(rota_test::ld(huge)));
    // pow
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    CHECK(pow(q, T(0)) == quat<T>::identity());
    CHECK(pow(zero, T(0)) == quat<T>::identity());
    CHECK(pow(zero, T(2)) == zero);
    CHECK(pow(zero, T(-1)) == quat<T>{0, 0, 0, inf});
    CHECK(std::isnan(pow(q, nan).w));
    CHECK(std::isnan(pow(q, inf).x));
    CHECK(std::isnan(pow(quat<T>{nan, 0, 0, 1}, T(2)).w));
    CHECK(approx_equal(pow(quat<T>{0, 0, 0, -4}, T(0.5)), quat<T>{2, 0, 0, 0}, 8 * epsilon<T>));
}

TEST_CASE_TEMPLATE("pow(canonical(q), t) is the fraction t of q's rotation; pow(q, t) alone keeps q's hemisphere", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xe51);
    for (int n = 0; n < 1000; ++n) {
        const vec3<T> axis_ = g.unit_vec3<T>();
        const T theta = g.uniform(T(0.1), T(3)), t = g.uniform(T(0), T(1));
        const quat<T> q = -from_axis_angle(axis_, theta);  // w < 0: the same rotation, the long way in 4D
        const quat<T> part = pow(canonical(q), t);
        // pow's bound for |t| <= 1, phi <= 1.5: ~60 u per component; angular_distance ~ 2 |q1 - q2|.
        CHECK(angle_between(part, from_axis_angle(axis_, t * theta)) <= T(128) * epsilon<T>);
    }
}
