// SPDX-License-Identifier: MIT
// Tests of rota/scalar.hpp: constants, angle conversion and the safe scalar functions.
#include <cmath>
#include <limits>

#include "support/test.hpp"

using namespace rota;
using rota_test::rng;

static_assert(radians(180.0) == pi<double>);
static_assert(degrees(pi<double>) == 180.0);
static_assert(square(3.0f) == 9.0f);
static_assert(clamp(2.0, -1.0, 1.0) == 1.0 && clamp(-2.0, -1.0, 1.0) == -1.0 && clamp(0.5, -1.0, 1.0) == 0.5);
static_assert(pi<float> == 3.14159265358979323846f);

TEST_CASE_TEMPLATE("constants are the correctly rounded values", T, ROTA_TEST_SCALARS) {
    const long double pi_ld = 3.141592653589793238462643383279502884L;
    CHECK(pi<T> == static_cast<T>(pi_ld));
    CHECK(half_pi<T> == static_cast<T>(pi_ld / 2));
    CHECK(two_pi<T> == static_cast<T>(pi_ld * 2));
    CHECK(sqrt2<T> == static_cast<T>(std::sqrt(2.0L)));
    CHECK(inv_sqrt2<T> == static_cast<T>(std::sqrt(0.5L)));
    CHECK(epsilon<T> == std::numeric_limits<T>::epsilon());
}

TEST_CASE_TEMPLATE("radians and degrees are inverse to within two roundings", T, ROTA_TEST_SCALARS) {
    rng g(1);
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(T(-720), T(720));
        const T back = degrees(radians(a));
        // radians() rounds twice (pi/180 and the product), degrees() twice more: 4u relative.
        CHECK(std::abs(back - a) <= T(4) * std::abs(a) * epsilon<T> / 2 + std::numeric_limits<T>::denorm_min());
    }
    CHECK(radians(T(90)) == half_pi<T>);
}

TEST_CASE_TEMPLATE("safe_acos and safe_asin clamp instead of returning NaN", T, ROTA_TEST_SCALARS) {
    const T above = std::nextafter(T(1), T(2));
    CHECK(std::isnan(std::acos(above)));
    CHECK(safe_acos(above) == T(0));
    CHECK(safe_acos(-above) == pi<T>);
    CHECK(safe_asin(above) == half_pi<T>);
    CHECK(safe_asin(-above) == -half_pi<T>);
    CHECK(safe_sqrt(-epsilon<T>) == T(0));
    CHECK(safe_sqrt(T(4)) == T(2));
    CHECK(std::isnan(safe_acos(std::numeric_limits<T>::quiet_NaN())));
    CHECK(std::isnan(clamp(std::numeric_limits<T>::quiet_NaN(), T(-1), T(1))));
}

TEST_CASE_TEMPLATE("sinc is 1 at 0 and accurate near 0", T, ROTA_TEST_SCALARS) {
    CHECK(sinc(T(0)) == T(1));
    CHECK(sinc(-T(0)) == T(1));
    for (T x : {T(1e-30), T(1e-12), T(1e-6), T(1e-4), T(0.1), T(1), T(3), T(-2.5)}) {
        const long double exact = std::sin(static_cast<long double>(x)) / static_cast<long double>(x);
        // sin and the division each round once; 2 ulps is the bound with a correctly rounded sin,
        // 4 allows libm's documented 1-ulp sin.
        CHECK(rota_test::abs_diff(sinc(x), exact) <= 4 * rota_test::ld(epsilon<T>) * std::abs(exact));
    }
}

TEST_CASE_TEMPLATE("wrap_angle maps into (-pi, pi]", T, ROTA_TEST_SCALARS) {
    CHECK(wrap_angle(T(0)) == T(0));
    CHECK(wrap_angle(pi<T>) == pi<T>);
    CHECK(wrap_angle(-pi<T>) == pi<T>);
    // 3 pi rounds to either side of the odd multiple: the result is pi or just above -pi.
    CHECK(std::abs(std::abs(wrap_angle(T(3) * pi<T>)) - pi<T>) <= 8 * epsilon<T>);
    rng g(2);
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(T(-100), T(100));
        const T w = wrap_angle(a);
        CHECK(w > -pi<T>);
        CHECK(w <= pi<T>);
        // a - w is a whole number of turns (remainder is exact, the rounded 2 pi is not).
        const long double turns = (rota_test::ld(a) - rota_test::ld(w)) / (2 * 3.141592653589793238462643383279502884L);
        CHECK(std::abs(turns - std::round(turns)) <= 32 * epsilon<T>);
    }
}
