// SPDX-License-Identifier: MIT
// Tests of rota/vec.hpp against GLM (the reference) and long double recomputation.
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::rng;

// ---- compile-time facts: layout, defaults, constexpr ------------------------------------------------
static_assert(std::is_trivially_copyable_v<vec3f> && std::is_standard_layout_v<vec3f>);
static_assert(std::is_trivially_copyable_v<vec4d> && std::is_standard_layout_v<vec4d>);
static_assert(sizeof(vec2f) == 8 && sizeof(vec3f) == 12 && sizeof(vec4f) == 16 && sizeof(vec3d) == 24);
static_assert(offsetof(vec4f, x) == 0 && offsetof(vec4f, y) == 4 && offsetof(vec4f, z) == 8 &&
              offsetof(vec4f, w) == 12);
static_assert(vec3f{} == vec3f{0, 0, 0});
static_assert(vec3d{1, 2, 3}[0] == 1 && vec3d{1, 2, 3}[2] == 3);
static_assert(dot(vec3f{1, 2, 3}, vec3f{4, 5, 6}) == 32.0f);
static_assert(cross(vec3d{1, 0, 0}, vec3d{0, 1, 0}) == vec3d{0, 0, 1});
static_assert(cross(vec2d{1, 0}, vec2d{0, 1}) == 1.0);
static_assert(vec3f{1, 2, 3} * 2.0f == vec3f{2, 4, 6} && 2.0f * vec3f{1, 2, 3} == vec3f{2, 4, 6});
static_assert(vec3f{2, 4, 6} / 2.0f == vec3f{1, 2, 3});
static_assert(vec3f{1, 2, 3} * vec3f{2, 3, 4} == vec3f{2, 6, 12});
static_assert(vec3f{1, 2, 3} + vec3f{1, 1, 1} - vec3f{2, 3, 4} == vec3f{});
static_assert(-vec2d{1, -2} == vec2d{-1, 2});
static_assert(lerp(vec2d{0, 0}, vec2d{2, 4}, 0.5) == vec2d{1, 2});
static_assert(length_squared(vec4d{1, 2, 2, 4}) == 25.0);
static_assert(min(vec3f{1, 5, 3}, vec3f{2, 4, 3}) == vec3f{1, 4, 3});
static_assert(max(vec3f{1, 5, 3}, vec3f{2, 4, 3}) == vec3f{2, 5, 3});
static_assert(abs(vec3f{-1, 2, -0.5f}) == vec3f{1, 2, 0.5f});
static_assert(approx_equal(vec3d{1, 2, 3}, vec3d{1.05, 2, 3}, 0.1) &&
              !approx_equal(vec3d{1, 2, 3}, vec3d{1.2, 2, 3}, 0.1));
static_assert(xyz(vec4f{1, 2, 3, 4}) == vec3f{1, 2, 3} && to_vec4(vec3f{1, 2, 3}, 1.0f) == vec4f{1, 2, 3, 1});
static_assert(xy(vec3f{1, 2, 3}) == vec2f{1, 2});
static_assert(std::is_same_v<decltype(cast<double>(vec3f{})), vec3d>);
static_assert(cast<double>(vec3f{0.5f, 1, 2}) == vec3d{0.5, 1, 2});
static_assert([] {
    vec3f v{1, 2, 3};
    v += vec3f{1, 1, 1};
    v *= 2.0f;
    v -= vec3f{4, 6, 8};
    v[1] = 5;
    return v == vec3f{0, 5, 0};
}());

TEST_CASE_TEMPLATE("vectors start at zero and keep the aggregate order x, y, z, w", T, ROTA_TEST_SCALARS) {
    vec4<T> v;
    CHECK(v == vec4<T>{0, 0, 0, 0});
    const vec4<T> u{1, 2, 3, 4};
    CHECK(u.x == 1);
    CHECK(u.y == 2);
    CHECK(u.z == 3);
    CHECK(u.w == 4);
    for (std::size_t i = 0; i < 4; ++i) CHECK(u[i] == T(i + 1));
}

namespace {
template <class T>
long double error(const vec3<T>& a, const glm::vec<3, T>& b) {
    long double e = 0;
    for (int i = 0; i < 3; ++i) e = std::fmax(e, rota_test::abs_diff(a[std::size_t(i)], b[i]));
    return e;
}
}  // namespace

TEST_CASE_TEMPLATE("vec3 algebra matches GLM on 10^4 random inputs", T, float, double) {
    rng g(0x7ec3);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.vec3_in(T(-10), T(10)), b = g.vec3_in(T(-10), T(10));
        const T s = g.uniform(T(0.1), T(4));
        const auto ga = to_glm(a), gb = to_glm(b);
        // One rounding per component, the same in both libraries: bit-identical.
        CHECK(to_glm(a + b) == ga + gb);
        CHECK(to_glm(a - b) == ga - gb);
        CHECK(to_glm(a * s) == ga * s);
        CHECK(to_glm(a / s) == ga / s);
        CHECK(to_glm(a * b) == ga * gb);
        CHECK(to_glm(-a) == -ga);
        // Sums of products: each within gamma_n |terms| of the exact value (n = 3 for dot, 2 for
        // cross), so the two libraries are within twice that of each other.
        const long double dot_scale = rota_test::ld(std::abs(a.x * b.x) + std::abs(a.y * b.y) + std::abs(a.z * b.z));
        CHECK(rota_test::abs_diff(dot(a, b), glm::dot(ga, gb)) <= 2 * gamma<T>(3) * dot_scale);
        // |a_i b_j| + |a_j b_i| <= |a|^2 + |b|^2.
        const long double cross_scale = 2 * gamma<T>(2) * rota_test::ld(length_squared(a) + length_squared(b));
        CHECK(error(cross(a, b), glm::cross(ga, gb)) <= cross_scale);
        // length = sqrt(dot): gamma_3 from the dot and half an ulp per sqrt.
        CHECK(rota_test::abs_diff(length(a), glm::length(ga)) <= 2 * gamma<T>(4) * rota_test::ld(length(a)));
        CHECK(rota_test::abs_diff(distance(a, b), glm::distance(ga, gb)) <=
              2 * gamma<T>(5) * rota_test::ld(distance(a, b)));
        // normalize: rota divides, GLM multiplies by inversesqrt: both within a few ulps of unit.
        CHECK(error(normalize(a), glm::normalize(ga)) <= 2 * gamma<T>(6));
    }
}

TEST_CASE_TEMPLATE("normalize gives unit length within gamma_8 and a defined result everywhere", T, ROTA_TEST_SCALARS) {
    rng g(11);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.vec3_in(T(-1e3), T(1e3));
        // |a| carries ~3u, each quotient 1u more, and measuring the length again ~3u.
        CHECK(std::abs(static_cast<long double>(length(normalize(a))) - 1) <= gamma<T>(8));
    }
    constexpr T inf = std::numeric_limits<T>::infinity();
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    SUBCASE("zero gives zero, not NaN") {
        CHECK(normalize(vec3<T>{}) == vec3<T>{});
    }
    SUBCASE("tiny and huge vectors still give unit vectors") {
        const T tiny = std::numeric_limits<T>::denorm_min();
        CHECK(normalize(vec3<T>{tiny, 0, 0}) == vec3<T>{1, 0, 0});
        CHECK(approx_equal(normalize(vec3<T>{3 * tiny, 4 * tiny, 0}), vec3<T>{T(3) / T(5), T(4) / T(5), 0},
                           4 * epsilon<T>));
        const T huge = std::numeric_limits<T>::max() / 2;
        CHECK(
            approx_equal(normalize(vec3<T>{huge, -huge, 0}), vec3<T>{inv_sqrt2<T>, -inv_sqrt2<T>, 0}, 4 * epsilon<T>));
        CHECK(
            approx_equal(normalize(vec2<T>{T(1e-30), T(1e-30)}), vec2<T>{inv_sqrt2<T>, inv_sqrt2<T>}, 4 * epsilon<T>));
    }
    SUBCASE("NaN or infinite components give all-NaN") {
        for (const vec3<T>& bad : {vec3<T>{nan, 1, 0}, vec3<T>{inf, 0, 0}, vec3<T>{1, -inf, 2}}) {
            const vec3<T> n = normalize(bad);
            CHECK(std::isnan(n.x));
            CHECK(std::isnan(n.y));
            CHECK(std::isnan(n.z));
            CHECK_FALSE(is_finite(n));
        }
    }
}

TEST_CASE_TEMPLATE("lerp is exact at both ends and extrapolates outside [0, 1]", T, ROTA_TEST_SCALARS) {
    rng g(5);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.vec3_in(T(-5), T(5)), b = g.vec3_in(T(-5), T(5));
        CHECK(lerp(a, b, T(0)) == a);
        CHECK(lerp(a, b, T(1)) == b);
    }
    CHECK(lerp(vec2<T>{0, 0}, vec2<T>{1, 2}, T(2)) == vec2<T>{2, 4});
    CHECK(lerp(vec2<T>{0, 0}, vec2<T>{1, 2}, T(-1)) == vec2<T>{-1, -2});
}

TEST_CASE_TEMPLATE("cross is anti-commutative and orthogonal to its arguments", T, ROTA_TEST_SCALARS) {
    rng g(6);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> a = g.unit_vec3<T>(), b = g.unit_vec3<T>();
        CHECK(cross(a, b) == -cross(b, a));
        // a . (a x b) = 0 up to gamma_5 (two products in the cross, three in the dot), for unit a, b.
        CHECK(std::abs(dot(a, cross(a, b))) <= 2 * gamma<T>(5));
    }
    CHECK(cross(vec3<T>{0, 1, 0}, vec3<T>{0, 0, 1}) == vec3<T>{1, 0, 0});
    CHECK(cross(vec3<T>{0, 0, 1}, vec3<T>{1, 0, 0}) == vec3<T>{0, 1, 0});
}

TEST_CASE_TEMPLATE("approx_equal and equality treat NaN as unequal", T, ROTA_TEST_SCALARS) {
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    const vec2<T> a{nan, 0};
    CHECK_FALSE(a == a);
    CHECK(a != a);
    CHECK_FALSE(approx_equal(a, a, T(1)));
    CHECK_FALSE(is_finite(a));
    CHECK(is_finite(vec2<T>{1, 2}));
}
