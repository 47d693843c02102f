// SPDX-License-Identifier: MIT
// Tests of rota/core/mat2.hpp: the mat2 layout and algebra against GLM and long double, the inverse
// within its first-order error bound, singular and non-finite input, and the 2-D homogeneous
// transforms (to_mat3, transform_point, transform_vector) against GLM's gtx/matrix_transform_2d.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <cstddef>
#include <glm/gtx/matrix_transform_2d.hpp>
#include <glm/mat2x2.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <rota/core/mat2.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::ld;
using rota_test::rng;

static_assert(std::is_trivially_copyable_v<mat2f> && std::is_standard_layout_v<mat2d>);
static_assert(sizeof(mat2f) == 16);
static_assert(mat2d{} == mat2d::identity());
static_assert(mat2d::from_rows({1, 2}, {3, 4})(0, 1) == 2 && mat2d::from_rows({1, 2}, {3, 4}).col[0] == vec2d{1, 3});
static_assert(transpose(mat2d::from_rows({1, 2}, {3, 4})) == mat2d::from_cols({1, 2}, {3, 4}));
static_assert(determinant(mat2d::from_rows({1, 2}, {3, 4})) == -2);
static_assert(inverse(mat2d::diagonal({2, 4})) == mat2d::diagonal({0.5, 0.25}));
static_assert(mat2d::from_rows({1, 2}, {3, 4}) * vec2d{1, 1} == vec2d{3, 7});
static_assert(trace(mat2d::from_rows({1, 2}, {3, 4})) == 5);
static_assert(linear_part(to_mat3(mat2d::diagonal({2, 3}), {4, 5})) == mat2d::diagonal({2, 3}));
static_assert(translation_part(to_mat3(mat2d::diagonal({2, 3}), {4, 5})) == vec2d{4, 5});
static_assert(transform_point(to_mat3(mat2d::identity(), {1, 2}), vec2d{1, 1}) == vec2d{2, 3});
static_assert(transform_vector(to_mat3(mat2d::identity(), {1, 2}), vec2d{1, 1}) == vec2d{1, 1});
static_assert(std::is_same_v<decltype(cast<double>(mat2f{})), mat2d>);

namespace {
template <class T>
glm::mat<2, 2, T> to_glm2(const mat2<T>& m) {
    glm::mat<2, 2, T> g;
    for (int c = 0; c < 2; ++c)
        for (int r = 0; r < 2; ++r) g[c][r] = m(std::size_t(r), std::size_t(c));
    return g;
}
template <class T>
mat3<T> from_glm3(const glm::mat<3, 3, T>& g) {
    mat3<T> m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m(std::size_t(r), std::size_t(c)) = g[c][r];
    return m;
}
}  // namespace

TEST_CASE_TEMPLATE("mat2 storage and products match GLM's mat2 on 10^4 random inputs", T, float, double) {
    rng g(0x2d01);
    for (int i = 0; i < 10000; ++i) {
        const mat2<T> a = mat2<T>::from_cols({g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
                                             {g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))});
        const mat2<T> b = mat2<T>::from_cols({g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
                                             {g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))});
        const vec2<T> v{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))};
        // The same operations in the same order as GLM: equal to the last bit.
        const glm::mat<2, 2, T> ga = to_glm2(a), gb = to_glm2(b);
        const glm::mat<2, 2, T> gab = ga * gb;
        const glm::vec<2, T> gv = ga * glm::vec<2, T>(v.x, v.y);
        const mat2<T> ab = a * b;
        const vec2<T> av = a * v;
        for (int c = 0; c < 2; ++c)
            for (int r = 0; r < 2; ++r) {
                CHECK(ab(std::size_t(r), std::size_t(c)) == gab[c][r]);
                CHECK(transpose(a)(std::size_t(r), std::size_t(c)) == glm::transpose(ga)[c][r]);
            }
        CHECK(av.x == gv.x);
        CHECK(av.y == gv.y);
        CHECK(determinant(a) == glm::determinant(ga));
    }
}

TEST_CASE_TEMPLATE("mat2 inverse: within its first-order bound of long double on 10^4 inputs; singular is NaN", T,
                   float, double) {
    rng g(0x2d02);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const mat2<T> m = mat2<T>::from_cols({g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
                                             {g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))});
        const long double a = ld(m(0, 0)), b = ld(m(0, 1)), c = ld(m(1, 0)), d = ld(m(1, 1));
        const long double det = a * d - b * c;
        if (std::fabs(det) < 1e-3L) continue;
        // fl(det) = (fl(ad) - fl(bc))(1 + d3): |fl(det) - det| <= u (|ad| + |bc|) + u |det| (to first
        // order), so det is off by the relative rho = u (|ad| + |bc|) / |det| + u; the adjugate is exact
        // and the division adds u: each element of the inverse is within |inv| (rho + u) (1 + 4u).
        const long double rho = u * (std::fabs(a * d) + std::fabs(b * c)) / std::fabs(det) + u;
        const long double ref[2][2] = {{d / det, -b / det}, {-c / det, a / det}};
        const mat2<T> inv = inverse(m);
        for (std::size_t r = 0; r < 2; ++r)
            for (std::size_t col = 0; col < 2; ++col) {
                const long double e = std::fabs(ld(inv(r, col)) - ref[r][col]);
                const long double bound = std::fabs(ref[r][col]) * (rho + u) * (1 + 4 * u) + 1e-30L;
                worst = std::fmax(worst, e / bound);
                CHECK(e <= bound);
            }
    }
    MESSAGE("mat2 inverse: worst error / bound = " << double(worst));
    CHECK(all_nan(inverse(mat2<T>::from_rows({1, 2}, {2, 4}))));
    CHECK(all_nan(inverse(mat2<T>::zero())));
    CHECK(all_nan(inverse(mat2<T>::from_rows({rota_test::nan_v<T>(), 0}, {0, 1}))));
    CHECK(all_nan(inverse(mat2<T>::diagonal({std::numeric_limits<T>::infinity(), 1}))));
    CHECK(adjugate(mat2<T>::from_rows({1, 2}, {2, 4})) == mat2<T>::from_rows({4, -2}, {-2, 1}));
    CHECK(outer(vec2<T>{1, 2}, vec2<T>{3, 4}) == mat2<T>::from_rows({3, 4}, {6, 8}));
}

TEST_CASE_TEMPLATE("2-D homogeneous transforms: GLM's gtx/matrix_transform_2d, exactly", T, float, double) {
    rng g(0x2d03);
    using gm3 = glm::mat<3, 3, T>;
    for (int i = 0; i < 1000; ++i) {
        const gm3 base(1);
        const vec2<T> t{g.uniform(T(-5), T(5)), g.uniform(T(-5), T(5))};
        const vec2<T> s{g.uniform(T(-5), T(5)), g.uniform(T(-5), T(5))};
        const T f = g.uniform(T(-3), T(3));
        // translate, scale and the shears multiply the identity by exact values: equal to the bit.
        CHECK(from_glm3(glm::translate(base, glm::vec<2, T>(t.x, t.y))) == to_mat3(mat2<T>::identity(), t));
        CHECK(from_glm3(glm::scale(base, glm::vec<2, T>(s.x, s.y))) == to_mat3(mat2<T>::diagonal(s)));
        // glm::shearX(m, f) adds f x to y; glm::shearY(m, f) adds f y to x (GLM's naming).
        CHECK(from_glm3(glm::shearX(base, f)) == to_mat3(mat2<T>::from_rows({1, 0}, {f, 1})));
        CHECK(from_glm3(glm::shearY(base, f)) == to_mat3(mat2<T>::from_rows({1, f}, {0, 1})));
        const vec2<T> p{g.uniform(T(-5), T(5)), g.uniform(T(-5), T(5))};
        const mat3<T> m = to_mat3(mat2<T>::from_rows({s.x, f}, {-f, s.y}), t);
        const glm::vec<3, T> gp = [&] {
            gm3 gmat;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) gmat[c][r] = m(std::size_t(r), std::size_t(c));
            return gmat * glm::vec<3, T>(p.x, p.y, T(1));
        }();
        // Each coordinate is a sum of three products (two for the vector): gamma_3 sum |terms|.
        const long double bound = rota_test::gamma<T>(3) * (std::fabs(ld(s.x) * ld(p.x)) + std::fabs(ld(f) * ld(p.y)) +
                                                            std::fabs(ld(f) * ld(p.x)) + std::fabs(ld(s.y) * ld(p.y)) +
                                                            std::fabs(ld(t.x)) + std::fabs(ld(t.y)));
        const vec2<T> q = transform_point(m, p);
        CHECK(std::fabs(ld(q.x) - ld(gp.x)) <= 2 * bound);
        CHECK(std::fabs(ld(q.y) - ld(gp.y)) <= 2 * bound);
        const vec2<T> v = transform_vector(m, p);
        CHECK(std::fabs(ld(v.x) - (ld(s.x) * ld(p.x) + ld(f) * ld(p.y))) <= bound);
        CHECK(std::fabs(ld(v.y) - (-ld(f) * ld(p.x) + ld(s.y) * ld(p.y))) <= bound);
        CHECK(linear_part(m) == mat2<T>::from_rows({s.x, f}, {-f, s.y}));
        CHECK(translation_part(m) == t);
    }
}
