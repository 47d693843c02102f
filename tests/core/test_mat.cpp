// SPDX-License-Identifier: MIT
// Tests of rota/mat.hpp against GLM (the reference) and long double recomputation. Tolerances
// are first-order rounding-error bounds: a sum of n products is within gamma_n sum|terms| of the
// exact value, a determinant within gamma_k perm(|M|) (k the depth of its expansion).
#include <cmath>
#include <cstddef>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <type_traits>

#include "support/reference.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::gamma;
using rota_test::rng;

static_assert(std::is_trivially_copyable_v<mat3f> && std::is_standard_layout_v<mat4d>);
static_assert(sizeof(mat3f) == 36 && sizeof(mat4f) == 64);
static_assert(mat3f{} == mat3f::identity());
static_assert(mat3d::identity()(1, 1) == 1 && mat3d::identity()(0, 1) == 0);
static_assert(mat3d::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9})(0, 2) == 3);
static_assert(mat3d::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9}).col[0] == vec3d{1, 4, 7});
static_assert(transpose(mat3d::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9})) ==
              mat3d::from_cols({1, 2, 3}, {4, 5, 6}, {7, 8, 9}));
static_assert(determinant(mat3d::from_rows({2, 0, 0}, {0, 3, 0}, {0, 0, 4})) == 24);
static_assert(determinant(mat4d::diagonal({1, 2, 3, 4})) == 24);
static_assert(trace(mat4d::diagonal({1, 2, 3, 4})) == 10);
static_assert(inverse(mat3d::diagonal({2, 4, 8})) == mat3d::diagonal({0.5, 0.25, 0.125}));
static_assert(inverse(mat4d::diagonal({2, 4, 8, 1})) == mat4d::diagonal({0.5, 0.25, 0.125, 1}));
static_assert(mat3d::diagonal({1, 2, 3}) * vec3d{1, 1, 1} == vec3d{1, 2, 3});
static_assert(mat3d::zero() + mat3d::identity() == mat3d::identity());
static_assert(hat(vec3d{1, 2, 3}) * vec3d{4, 5, 6} == cross(vec3d{1, 2, 3}, vec3d{4, 5, 6}));
static_assert(linear_part(to_mat4(mat3d::diagonal({1, 2, 3}), {4, 5, 6})) == mat3d::diagonal({1, 2, 3}));
static_assert(transform_point(to_mat4(mat3d::identity(), {1, 2, 3}), vec3d{1, 1, 1}) == vec3d{2, 3, 4});
static_assert(transform_vector(to_mat4(mat3d::identity(), {1, 2, 3}), vec3d{1, 1, 1}) == vec3d{1, 1, 1});
static_assert(std::is_same_v<decltype(cast<double>(mat4f{})), mat4d>);

namespace {

// max over elements of |a - b| / bound, with the bound given per element.
template <class M, class G, class Bound>
long double worst_ratio(const M& a, const G& b, Bound bound) {
    long double worst = 0;
    for (std::size_t c = 0; c < M::dimension; ++c)
        for (std::size_t r = 0; r < M::dimension; ++r) {
            const long double e = rota_test::abs_diff(a(r, c), b[glm::length_t(c)][glm::length_t(r)]);
            const long double allowed = bound(r, c);
            worst = std::fmax(worst, e == 0 ? 0 : e / allowed);
        }
    return worst;
}

// (|A| |B|)_rc, the scale of the rounding error of (A B)_rc.
template <class M>
long double abs_product(const M& a, const M& b, std::size_t r, std::size_t c) {
    long double s = 0;
    for (std::size_t k = 0; k < M::dimension; ++k) s += std::abs(rota_test::ld(a(r, k)) * rota_test::ld(b(k, c)));
    return s;
}

// The first-order error bound of an adjugate / determinant inverse whose adjugate entries carry
// gamma_a and whose determinant carries gamma_d, plus `divisions` roundings of the result.
template <std::size_t N>
long double inverse_bound(const rota_test::inverse_ld<N>& ref, std::size_t r, std::size_t c, long double gamma_a,
                          long double gamma_d, long double u, int divisions) {
    const long double x = std::abs(ref.inverse[r][c]);
    return (gamma_a * ref.adjugate_scale[r][c] + x * gamma_d * ref.det_scale) / std::abs(ref.det) * 2 +
           divisions * u * x;
}

}  // namespace

TEST_CASE_TEMPLATE("matrices start as the identity; m(r, c) is row r, column c", T, ROTA_TEST_SCALARS) {
    mat3<T> m;
    CHECK(m == mat3<T>::from_rows({1, 0, 0}, {0, 1, 0}, {0, 0, 1}));
    mat4<T> n;
    CHECK(n == mat4<T>::diagonal({1, 1, 1, 1}));
    const mat3<T> a = mat3<T>::from_rows({1, 2, 3}, {4, 5, 6}, {7, 8, 9});
    CHECK(a(0, 1) == 2);
    CHECK(a(1, 0) == 4);
    CHECK(a.col[1] == vec3<T>{2, 5, 8});
    CHECK(row(a, 2) == vec3<T>{7, 8, 9});
    CHECK(a * vec3<T>{1, 0, 0} == vec3<T>{1, 4, 7});  // M e_c is column c
    m(2, 0) = 5;
    CHECK(m.col[0].z == 5);
}

TEST_CASE_TEMPLATE("storage matches GLM: converted element (r, c) is glm's [c][r]", T, float, double) {
    rng g(21);
    const mat4<T> m = g.mat4_in(T(-1), T(1));
    const auto gm = to_glm(m);
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) CHECK(gm[glm::length_t(c)][glm::length_t(r)] == m(r, c));
    CHECK(from_glm(gm) == m);
}

TEST_CASE_TEMPLATE("mat3 and mat4 products, transpose and trace match GLM on 10^4 random inputs", T, float, double) {
    rng g(0xa11);
    long double worst3 = 0, worst4 = 0, worst_mv = 0;
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> a = g.mat3_in(T(-2), T(2)), b = g.mat3_in(T(-2), T(2));
        const mat4<T> c = g.mat4_in(T(-2), T(2)), d = g.mat4_in(T(-2), T(2));
        const vec4<T> v = g.vec4_in(T(-2), T(2));
        // Each element of a product is a sum of n products: within gamma_n (|A||B|)_rc of exact,
        // so the two libraries are within 2 gamma_n of each other.
        worst3 = std::fmax(worst3, worst_ratio(a * b, to_glm(a) * to_glm(b), [&](std::size_t r, std::size_t k) {
                               return 2 * gamma<T>(3) * abs_product(a, b, r, k);
                           }));
        worst4 = std::fmax(worst4, worst_ratio(c * d, to_glm(c) * to_glm(d), [&](std::size_t r, std::size_t k) {
                               return 2 * gamma<T>(4) * abs_product(c, d, r, k);
                           }));
        const vec4<T> mv = c * v;
        const auto gmv = to_glm(c) * to_glm(v);
        for (std::size_t r = 0; r < 4; ++r) {
            long double scale = 0;
            for (std::size_t k = 0; k < 4; ++k) scale += std::abs(rota_test::ld(c(r, k)) * rota_test::ld(v[k]));
            const long double e = rota_test::abs_diff(mv[r], gmv[glm::length_t(r)]);
            worst_mv = std::fmax(worst_mv, e == 0 ? 0 : e / (2 * gamma<T>(4) * scale));
        }
        CHECK(to_glm(transpose(a)) == glm::transpose(to_glm(a)));
        CHECK(to_glm(transpose(c)) == glm::transpose(to_glm(c)));
        CHECK(to_glm(a + b) == to_glm(a) + to_glm(b));
        CHECK(to_glm(c - d) == to_glm(c) - to_glm(d));
        CHECK(to_glm(a * T(3)) == to_glm(a) * T(3));
        CHECK(trace(a) == a(0, 0) + a(1, 1) + a(2, 2));
    }
    CHECK(worst3 <= 1);
    CHECK(worst4 <= 1);
    CHECK(worst_mv <= 1);
}

TEST_CASE_TEMPLATE("determinants match long double and GLM within gamma_k perm(|M|)", T, float, double) {
    rng g(0xde7);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> a = g.mat3_in(T(-2), T(2));
        const mat4<T> b = g.mat4_in(T(-2), T(2));
        const auto a_ld = rota_test::to_ld(a);
        const auto b_ld = rota_test::to_ld(b);
        // 3x3: cross products (gamma_2) then a dot (gamma_3): gamma_5. 4x4: 2x2 minors (gamma_2),
        // their products (gamma_1) and a sum of six (gamma_5): gamma_10 (GLM's order: gamma_9).
        const long double bound3 = gamma<T>(5) * rota_test::permanent_abs(a_ld);
        const long double bound4 = gamma<T>(10) * rota_test::permanent_abs(b_ld);
        CHECK(rota_test::abs_diff(determinant(a), rota_test::determinant_ld(a_ld)) <= bound3);
        CHECK(rota_test::abs_diff(determinant(b), rota_test::determinant_ld(b_ld)) <= bound4);
        CHECK(rota_test::abs_diff(determinant(a), glm::determinant(to_glm(a))) <= 2 * bound3);
        CHECK(rota_test::abs_diff(determinant(b), glm::determinant(to_glm(b))) <= 2 * bound4);
    }
}

TEST_CASE_TEMPLATE("inverses match long double within their first-order error bound, and GLM", T, float, double) {
    rng g(0x1e5);
    constexpr long double u = rota_test::unit_roundoff<T>;
    int compared = 0;
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> a = g.mat3_in(T(-2), T(2));
        const mat4<T> b = g.mat4_in(T(-2), T(2));
        const auto ra = rota_test::invert_ld(rota_test::to_ld(a));
        const auto rb = rota_test::invert_ld(rota_test::to_ld(b));
        // The first-order bound holds while the determinant's error is small against it.
        if (gamma<T>(10) * rb.det_scale > std::abs(rb.det) / 4 || gamma<T>(5) * ra.det_scale > std::abs(ra.det) / 4)
            continue;
        ++compared;
        const mat3<T> ia = inverse(a);
        const mat4<T> ib = inverse(b);
        const auto ga = glm::inverse(to_glm(a));
        const auto gb = glm::inverse(to_glm(b));
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 3; ++c) {
                // rota: adjugate gamma_2, determinant gamma_5, one division. GLM: the same plus
                // a reciprocal and a product.
                const long double bound = inverse_bound(ra, r, c, gamma<T>(2), gamma<T>(5), u, 1);
                CHECK(rota_test::abs_diff(ia(r, c), ra.inverse[r][c]) <= bound);
                CHECK(rota_test::abs_diff(ia(r, c), ga[glm::length_t(c)][glm::length_t(r)]) <=
                      bound + inverse_bound(ra, r, c, gamma<T>(2), gamma<T>(5), u, 2));
            }
        for (std::size_t r = 0; r < 4; ++r)
            for (std::size_t c = 0; c < 4; ++c) {
                const long double bound = inverse_bound(rb, r, c, gamma<T>(5), gamma<T>(10), u, 1);
                CHECK(rota_test::abs_diff(ib(r, c), rb.inverse[r][c]) <= bound);
                CHECK(rota_test::abs_diff(ib(r, c), gb[glm::length_t(c)][glm::length_t(r)]) <=
                      bound + inverse_bound(rb, r, c, gamma<T>(5), gamma<T>(10), u, 2));
            }
    }
    CHECK(compared > 9000);
}

TEST_CASE_TEMPLATE("affine_inverse matches glm::affineInverse; rigid_inverse is exact transposition", T, float,
                   double) {
    rng g(0xaff);
    constexpr long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> linear = g.mat3_in(T(-2), T(2));
        const vec3<T> t = g.vec3_in(T(-5), T(5));
        const mat4<T> m = to_mat4(linear, t);
        const auto ref = rota_test::invert_ld(rota_test::to_ld(linear));
        if (gamma<T>(5) * ref.det_scale > std::abs(ref.det) / 4) continue;
        const mat4<T> inv = affine_inverse(m);
        const auto glm_inv = glm::affineInverse(to_glm(m));
        for (std::size_t r = 0; r < 3; ++r) {
            long double t_ref = 0, t_bound = 0;
            for (std::size_t c = 0; c < 3; ++c) {
                const long double bound = inverse_bound(ref, r, c, gamma<T>(2), gamma<T>(5), u, 1);
                CHECK(rota_test::abs_diff(inv(r, c), ref.inverse[r][c]) <= bound);
                t_ref -= ref.inverse[r][c] * rota_test::ld(t[c]);
                t_bound += (bound + gamma<T>(3) * std::abs(ref.inverse[r][c])) * rota_test::ld(std::abs(t[c]));
            }
            CHECK(rota_test::abs_diff(inv(r, 3), t_ref) <= t_bound);
            CHECK(rota_test::abs_diff(inv(r, 3), glm_inv[3][glm::length_t(r)]) <= 3 * t_bound);
        }
        CHECK(row(inv, 3) == vec4<T>{0, 0, 0, 1});
    }
    // A rotation about z by 90 degrees and a translation: the inverse undoes both, exactly.
    const mat4<T> rigid = to_mat4(mat3<T>::from_rows({0, -1, 0}, {1, 0, 0}, {0, 0, 1}), {1, 2, 3});
    const mat4<T> inv = rigid_inverse(rigid);
    CHECK(linear_part(inv) == transpose(linear_part(rigid)));
    CHECK(transform_point(inv, transform_point(rigid, vec3<T>{4, 5, 6})) == vec3<T>{4, 5, 6});
    CHECK(inv * rigid == mat4<T>::identity());
}

TEST_CASE_TEMPLATE("singular or non-finite matrices invert to all-NaN, never a mix of infinities", T,
                   ROTA_TEST_SCALARS) {
    CHECK(all_nan(inverse(mat3<T>::from_rows({1, 2, 3}, {2, 4, 6}, {0, 1, 1}))));
    CHECK(all_nan(inverse(mat3<T>::zero())));
    CHECK(all_nan(inverse(mat4<T>::from_rows({1, 2, 3, 4}, {2, 4, 6, 8}, {0, 1, 0, 0}, {0, 0, 1, 0}))));
    CHECK(all_nan(inverse(mat4<T>::zero())));
    // affine_inverse: NaN in the linear part and the translation; the last row stays (0, 0, 0, 1).
    const mat4<T> singular_affine = affine_inverse(to_mat4(mat3<T>::diagonal({1, 0, 1}), {1, 2, 3}));
    CHECK(all_nan(linear_part(singular_affine)));
    CHECK(std::isnan(singular_affine(0, 3)));
    CHECK(row(singular_affine, 3) == vec4<T>{0, 0, 0, 1});
    mat3<T> bad;
    bad(1, 2) = std::numeric_limits<T>::quiet_NaN();
    CHECK(all_nan(inverse(bad)));
    mat4<T> infinite;
    infinite(0, 0) = std::numeric_limits<T>::infinity();
    CHECK(all_nan(inverse(infinite)));
}

TEST_CASE_TEMPLATE("cofactor and adjugate: M adj(M) = det(M) I, cof(M) = det(M) M^-T", T, float, double) {
    rng g(0xc0f);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> m = g.mat3_in(T(-2), T(2));
        CHECK(cofactor(m) == transpose(adjugate(m)));
        const mat3<T> p = m * adjugate(m);
        const auto m_ld = rota_test::to_ld(m);
        const auto ref = rota_test::invert_ld(m_ld);
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 3; ++c) {
                // (M adj M)_rc = sum_k M_rk adj_kc: adj_kc carries gamma_2 perm|minor|, the sum of
                // three products gamma_3 more: gamma_5 sum_k |M_rk| perm|minor(c, k)|.
                long double scale = 0;
                for (std::size_t k = 0; k < 3; ++k) scale += std::abs(m_ld[r][k]) * ref.adjugate_scale[k][c];
                CHECK(rota_test::abs_diff(p(r, c), r == c ? ref.det : 0) <= gamma<T>(5) * scale);
            }
    }
}

TEST_CASE_TEMPLATE("outer, cross_matrix, transform_point and transform_vector", T, ROTA_TEST_SCALARS) {
    rng g(0x0e7);
    for (int i = 0; i < 1000; ++i) {
        const vec3<T> a = g.vec3_in(T(-1), T(1)), b = g.vec3_in(T(-1), T(1)), c = g.vec3_in(T(-1), T(1));
        // Two products and a difference per component (bit for bit unless contracted): each side within
        // gamma_2 |a||b|: k = 2 gamma_2, scale = |a||b|.
        if (!rota_test::same_unless_contracted(hat(a) * b, cross(a, b),
                                               2 * gamma<T>(2) * rota_test::ld(length(a) * length(b)))) {
            CHECK(hat(a) * b == cross(a, b));  // the first failing case only
            break;
        }
        // (a b^T) c = a (b . c): three products per element on one side, the dot on the other.
        CHECK(approx_equal(outer(a, b) * c, a * dot(b, c), T(4 * gamma<T>(4))));
        const mat4<T> m = to_mat4(g.mat3_in(T(-1), T(1)), c);
        CHECK(transform_point(m, a) == xyz(m * to_vec4(a, T(1))));
        // Three products per component plus an exact zero (bit for bit unless contracted): each side
        // within gamma_4 sum_j |m_ij a_j| <= gamma_4 (|a.x| + |a.y| + |a.z|) (|m_ij| <= 1): k = 2 gamma_4.
        const long double a_sum =
            std::fabs(rota_test::ld(a.x)) + std::fabs(rota_test::ld(a.y)) + std::fabs(rota_test::ld(a.z));
        if (!rota_test::same_unless_contracted(transform_vector(m, a), xyz(m * to_vec4(a, T(0))),
                                               2 * gamma<T>(4) * a_sum)) {
            CHECK(transform_vector(m, a) == xyz(m * to_vec4(a, T(0))));  // the first failing case only
            break;
        }
    }
}
