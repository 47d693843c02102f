// SPDX-License-Identifier: MIT
// Tests of rota/affine.hpp: the builders against GLM, the lecture's order cautions (T R vs R T),
// its exercises (rotate_about, rotation about a barycenter, trs_inverse), and decompose_affine /
// compose_affine: round trips for random affine maps, negative scales (-1, 1, 1), (-1, -1, -1),
// zero scale (0, 1, 1), shear, w != 1 and projective refusal, against glm::decompose where GLM
// has the feature (TRS without negative scale) and where its convention differs.
#define GLM_ENABLE_EXPERIMENTAL
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <rota/transform/affine.hpp>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::frobenius_ld;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;
using L = long double;

namespace {

template <class M>
L max_error(const M& a, const M& b) {
    L e = 0;
    for (std::size_t c = 0; c < M::dimension; ++c)
        for (std::size_t r = 0; r < M::dimension; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
// The top three rows all NaN and the last (0, 0, 0, 1): affine_inverse's "not invertible".
template <class T>
bool nan_affine(const mat4<T>& a) {
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 3; ++r)
            if (!std::isnan(a(r, c))) return false;
    return row(a, 3) == vec4<T>{0, 0, 0, 1};
}
template <class T>
vec3<T> random_scale(rng& g, T lo, T hi) {
    // log-uniform in [lo, hi]
    return {std::exp(g.uniform(std::log(lo), std::log(hi))), std::exp(g.uniform(std::log(lo), std::log(hi))),
            std::exp(g.uniform(std::log(lo), std::log(hi)))};
}
// GLM's decompose, or false.
template <class T>
struct glm_parts {
    bool ok;
    glm::vec<3, T> scale, translation, skew;
    glm::qua<T> orientation;
    glm::vec<4, T> perspective;
};
template <class T>
glm_parts<T> glm_decompose(const mat4<T>& m) {
    glm_parts<T> p{};
    p.ok = glm::decompose(to_glm(m), p.scale, p.orientation, p.translation, p.skew, p.perspective);
    return p;
}

// The documented round-trip bound of compose(decompose(M)) (affine.hpp): 64 u |L|_F -- the SVD's
// backward error (measured <= 29 u), the quaternion round trips of R and U (~6 u each) and the
// products (~6 u). Measured: 12.5 u on random affine maps.
template <class T>
L round_trip_bound(const mat3<T>& linear) {
    return 64 * rota_test::unit_roundoff<T> * frobenius_ld(linear);
}

// The builders without a square root or a trigonometric function are constexpr.
static_assert(translation(vec3d{1, 2, 3})(1, 3) == 2);
static_assert(scaling(vec3d{1, 2, 3})(2, 2) == 3 && scaling(2.0)(0, 0) == 2);
static_assert(to_mat4(mat3d::diagonal({1, -1, -1}))(1, 1) == -1);
static_assert(trs(vec3d{1, 2, 3}, mat3d::identity(), vec3d{4, 5, 6})(1, 1) == 5);
static_assert(trs_inverse(vec3d{1, 2, 3}, mat3d::identity(), vec3d{2, 4, 8})(2, 3) == -3.0 / 8);
static_assert(rotation_about(mat3d::diagonal({-1, -1, 1}), vec3d{1, 0, 0})(0, 3) == 2);
constexpr vec3d three_points[] = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}};
static_assert(barycenter(three_points, 3) == vec3d{1, 1, 0});

}  // namespace

TEST_CASE_TEMPLATE("builders: translation, scaling, rotation, trs match GLM", T, float, double) {
    rng g(0xaff1);
    const glm::mat<4, 4, T> id(1);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> t = g.vec3_in(T(-10), T(10)), s = g.vec3_in(T(-3), T(3));
        const quat<T> q = g.unit_quat<T>();
        CHECK(translation(t) == from_glm(glm::translate(id, to_glm(t))));
        CHECK(scaling(s) == from_glm(glm::scale(id, to_glm(s))));
        CHECK(scaling(s.x) == scaling(vec3<T>{s.x, s.x, s.x}));
        CHECK(to_mat4(q) == to_mat4(to_mat3(q)));
        // GLM's rotate builds the matrix from the axis and angle directly: a few ulps apart
        const axis_angle<T> aa{g.unit_vec3<T>(), g.uniform(-pi<T>, pi<T>)};
        CHECK(max_error(to_mat4(to_mat3(aa)), from_glm(glm::rotate(id, aa.angle, to_glm(aa.axis)))) <= 8 * epsilon<T>);
        // T R S: each element of R S is one product, then the translation is added: GLM's
        // product of three 4x4 matrices rounds a few times more.
        const mat4<T> m = trs(t, q, s);
        const mat4<T> expected =
            from_glm(glm::translate(id, to_glm(t)) * glm::mat4_cast(to_glm(q)) * glm::scale(id, to_glm(s)));
        CHECK(max_error(m, expected) <= 8 * epsilon<T> * 3);
        CHECK(m == translation(t) * to_mat4(q) * scaling(s));  // the products are exact here
        CHECK(trs(t, q, s.x) == trs(t, q, vec3<T>{s.x, s.x, s.x}));
        // trs_unit: the columns of to_mat3_unit(q) times s, whichever form the build uses
        CHECK(trs_unit(t, q, s) == trs(t, to_mat3_unit(q), s));
        CHECK(trs_unit(t, q, s.x) == trs_unit(t, q, vec3<T>{s.x, s.x, s.x}));
        CHECK(max_error(trs_unit(t, q, s), m) <= 3 * 4 * rota_test::gamma<T>(6));
    }
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(std::isnan(trs_unit(vec3<T>{}, quat<T>{nan, 0, 0, 1}, vec3<T>{1, 1, 1})(1, 0)));
    // A non-unit r is a precondition failure; unchecked, the formula is evaluated on r as it stands.
    const quat<T> r{T(0), T(0), T(0.5), T(1)};  // |r|^2 = 1.25: to_mat3_unit(r) has exact elements
    mat4<T> m;
    CHECK(rota_test::asserts_during([&] {
              m = trs_unit(vec3<T>{1, 2, 3}, r, vec3<T>{2, 2, 2});
          }) == (ROTA_ASSERTS_ENABLED ? 1 : 0));
    CHECK(m == mat4<T>::from_rows({T(1), T(-2), T(0), T(1)}, {T(2), T(1), T(0), T(2)}, {T(0), T(0), T(2), T(3)},
                                  {T(0), T(0), T(0), T(1)}));
}

TEST_CASE_TEMPLATE("order cautions: T R rotates then translates, R T translates then rotates", T, ROTA_TEST_SCALARS) {
    rng g(0xaff2);
    const L tol_base = 8 * rota_test::eps<T>;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> t = g.vec3_in(T(-10), T(10)), p = g.vec3_in(T(-10), T(10));
        const quat<T> q = g.unit_quat<T>();
        const mat3<T> r = to_mat3(q);
        const mat4<T> tr = translation(t) * to_mat4(q), rt = to_mat4(q) * translation(t);
        // M1 = T R = [R t; 0 1]  and  M2 = R T = [R R t; 0 1]  (lecture, exactly)
        CHECK(tr == to_mat4(r, t));
        CHECK(tr == to_mat4(q, t));
        CHECK(linear_part(rt) == r);
        // R t either way (bit for bit unless contracted): each side within gamma_4 sum_j |r_ij t_j|
        // <= gamma_4 |t| (rows of R unit to rounding): k = 2 gamma_4, scale = |t|.
        if (!rota_test::same_unless_contracted(xyz(rt.col[3]), r * t, 2 * rota_test::gamma<T>(4) * ld(length(t)))) {
            CHECK(xyz(rt.col[3]) == r * t);  // the first failing case only
            break;
        }
        // applied to a point: R p + t versus R (p + t); 20 is the scale of |R p| + |t|
        CHECK(approx_equal(transform_point(tr, p), r * p + t, T(ld(tol_base) * 20)));
        CHECK(approx_equal(transform_point(rt, p), r * (p + t), T(ld(tol_base) * 40)));
        // they differ by R t - t, unless t is on the axis: rotation always happens about the origin
        CHECK(approx_equal(transform_point(rt, p) - transform_point(tr, p), r * t - t, T(ld(tol_base) * 80)));
        CHECK(transform_point(to_mat4(q), vec3<T>{}) == vec3<T>{});
    }
}

TEST_CASE_TEMPLATE("rotation_about(R, p0) = T(p0) R T(-p0): p0 stays, the rest turns about it", T, ROTA_TEST_SCALARS) {
    rng g(0xaff3);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> p0 = g.vec3_in(T(-10), T(10)), p = g.vec3_in(T(-10), T(10));
        const quat<T> q = g.unit_quat<T>();
        const mat3<T> r = to_mat3(q);
        const mat4<T> m = rotation_about(r, p0);
        // the composition rounds its translation column differently: |p0| + |R p0| ~ 35 at most
        CHECK(max_error(m, translation(p0) * to_mat4(r) * translation(-p0)) <= 8 * rota_test::eps<T> * 35);
        CHECK(m == rotation_about(q, p0));
        CHECK(approx_equal(transform_point(m, p0), p0, T(8) * epsilon<T> * T(35)));
        CHECK(approx_equal(transform_point(m, p), p0 + r * (p - p0), T(8) * epsilon<T> * T(70)));
    }
}

TEST_CASE_TEMPLATE("rotating a point set about its barycenter keeps the barycenter and the shape", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xaff4);
    for (int i = 0; i < 1000; ++i) {
        std::vector<vec3<T>> points(1 + static_cast<std::size_t>(i % 50));
        const vec3<T> offset = g.vec3_in(T(-100), T(100));
        for (auto& p : points) p = offset + g.vec3_in(T(-1), T(1));
        const vec3<T> center = barycenter(points.data(), points.size());
        // against the long double mean: n additions of spreads <= 2, one division, one addition
        vec3<L> exact{};
        for (const auto& p : points) exact += cast<L>(p);
        exact = exact / ld(points.size());
        const L n = ld(points.size());
        CHECK(std::fabs(ld(center.x) - exact.x) <= (n + 2) * rota_test::eps<T> * 2 + rota_test::eps<T> * 200);
        const quat<T> q = g.unit_quat<T>();
        const mat4<T> m = rotation_about(q, barycenter(points.data(), points.size()));
        CHECK(m == rotation_about(to_mat3(q), center));
        std::vector<vec3<T>> moved(points.size());
        transform_points(m, points.data(), moved.data(), points.size());
        // The barycenter is fixed and every distance to it kept, to the rounding of |p| ~ 175
        const vec3<T> moved_center = barycenter(moved.data(), moved.size());
        const T tol = T(8) * epsilon<T> * T(175) * T(4);
        CHECK(approx_equal(moved_center, center, tol));
        for (std::size_t k = 0; k < points.size(); ++k) {
            CHECK(moved[k] == transform_point(m, points[k]));
            CHECK(std::fabs(distance(moved[k], center) - distance(points[k], center)) <= tol);
        }
        // in place
        transform_points(m, points.data(), points.data(), points.size());
        CHECK(points == moved);
    }
    // No points: the barycenter is the origin, the transform the plain rotation.
    CHECK(barycenter(static_cast<const vec3<T>*>(nullptr), 0) == vec3<T>{});
    const quat<T> q = from_axis_angle(vec3<T>{0, 0, 1}, T(0.5));
    CHECK(rotation_about(q, barycenter(static_cast<const vec3<T>*>(nullptr), 0)) == to_mat4(q));
}

TEST_CASE("the barycenter keeps the precision of a cloud far from the origin") {
    // float points at 1e4 + [0, 1): summing the raw coordinates loses ~n u 1e4; summing relative to
    // the first point loses ~n u 1.
    std::vector<vec3f> points;
    rng g(0xaff5);
    for (int i = 0; i < 10000; ++i) points.push_back(vec3f{1e4f, 1e4f, 1e4f} + g.vec3_in(0.0f, 1.0f));
    vec3<L> exact{};
    for (const auto& p : points) exact += cast<L>(p);
    exact = exact / ld(points.size());
    const vec3f c = barycenter(points.data(), points.size());
    CHECK(rota_test::abs_diff(c.x, exact.x) <= 1e4L * rota_test::eps<float> + 1e4L * rota_test::eps<float>);
}

TEST_CASE_TEMPLATE("trs_inverse is the closed-form inverse of trs", T, ROTA_TEST_SCALARS) {
    rng g(0xaff6);
    const L u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> t = g.vec3_in(T(-10), T(10));
        vec3<T> s = random_scale(g, T(0.1), T(10));
        if (i % 2) s.y = -s.y;  // a mirror is invertible too
        const quat<T> q = g.unit_quat<T>();
        const mat3<T> r = to_mat3(q);
        const mat4<T> inv = trs_inverse(t, r, s);
        CHECK(inv == trs_inverse(t, q, s));
        // against the exact inverse of the same [R S t] in long double; R is orthogonal to ~3 u
        // only, which trs_inverse's R^T assumes: elementwise ~(3 + 2) u |entry| plus the
        // translation's sum of three products, scaled by 1 / s_min.
        const mat4<T> m = trs(t, r, s);
        const mat4<L> exact = affine_inverse(cast<L>(m));
        const L s_min = std::fmin(std::fabs(ld(s.x)), std::fmin(std::fabs(ld(s.y)), std::fabs(ld(s.z))));
        L worst = 0;
        for (std::size_t c = 0; c < 4; ++c)
            for (std::size_t row = 0; row < 3; ++row) {
                const L scale = c < 3 ? 1 / s_min : (ld(length(t)) + 1) / s_min;
                worst = std::fmax(worst, rota_test::abs_diff(inv(row, c), exact(row, c)) / (16 * u * scale));
            }
        CHECK(worst <= 1);
        CHECK(inv.col[0].w == T(0));
        CHECK(inv.col[3].w == T(1));
    }
    // A zero, non-finite or subnormal scale factor: not invertible, the same NaN as affine_inverse.
    const vec3<T> t{1, 2, 3};
    CHECK(nan_affine(trs_inverse(t, quat<T>{}, vec3<T>{1, 0, 1})));
    CHECK(nan_affine(trs_inverse(t, quat<T>{}, vec3<T>{1, std::numeric_limits<T>::infinity(), 1})));
    CHECK(nan_affine(trs_inverse(t, quat<T>{}, vec3<T>{1, std::numeric_limits<T>::quiet_NaN(), 1})));
    CHECK(nan_affine(trs_inverse(t, quat<T>{}, vec3<T>{1, std::numeric_limits<T>::denorm_min(), 1})));
    CHECK(nan_affine(affine_inverse(trs(t, quat<T>{}, vec3<T>{1, 0, 1}))));
}

TEST_CASE_TEMPLATE("compose_affine(decompose_affine(M)) rebuilds random affine maps", T, ROTA_TEST_SCALARS) {
    rng g(0xaff7);
    for (int i = 0; i < 10000; ++i) {
        mat4<T> m = to_mat4(g.mat3_in(T(-2), T(2)), g.vec3_in(T(-10), T(10)));
        const affine_parts<T> p = decompose_affine(m);
        REQUIRE(p.valid);
        const mat4<T> back = compose_affine(p);
        CHECK(frobenius_ld(linear_part(back) - linear_part(m)) <= round_trip_bound(linear_part(m)));
        CHECK(xyz(back.col[3]) == xyz(m.col[3]));
        CHECK(row(back, 3) == vec4<T>{0, 0, 0, 1});
        // the parts are what they say: unit quaternions with w >= 0, scale >= 0, sign +-1 by det
        CHECK(detail::abs(length(p.rotation) - T(1)) <= T(4) * epsilon<T>);
        CHECK(detail::abs(length(p.stretch_rotation) - T(1)) <= T(4) * epsilon<T>);
        CHECK(p.rotation.w >= T(0));
        CHECK(p.stretch_rotation.w >= T(0));
        CHECK((p.scale.x >= T(0) && p.scale.y >= T(0) && p.scale.z >= T(0)));
        if (std::fabs(ld(determinant(linear_part(m)))) > 64 * rota_test::eps<T> * 64)
            CHECK(p.sign == (determinant(linear_part(m)) < T(0) ? T(-1) : T(1)));
        // the rotation is polar's (to the quaternion round trip and the two methods' bounds)
        const polar_result<T> pr = polar(linear_part(m));
        if (pr.sign == p.sign) {
            const svd_result<L> d = svd(cast<L>(linear_part(m)));
            const L kappa_r = 2 * d.singular_values.x / (d.singular_values.y + std::fabs(d.singular_values.z));
            CHECK(frobenius_ld(cast<L>(to_mat3(p.rotation)) - cast<L>(pr.rotation)) <=
                  (16 + 64 + 16) * rota_test::unit_roundoff<T> * kappa_r);
        }
        // w != 1 is the affine map M / w: the same parts when w is a power of two
        m = m * T(2);
        const affine_parts<T> p2 = decompose_affine(m);
        CHECK(p2.rotation == p.rotation);
        CHECK(p2.scale == p.scale);
        CHECK(p2.translation == p.translation);
    }
}

TEST_CASE_TEMPLATE("decompose_affine of T R S with positive scales matches glm::decompose", T, float, double) {
    rng g(0xaff8);
    const L u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> t = g.vec3_in(T(-10), T(10)), s = random_scale(g, T(0.1), T(10));
        const quat<T> q = g.unit_quat<T>();
        const mat4<T> m = trs(t, q, s);
        const affine_parts<T> p = decompose_affine(m);
        const glm_parts<T> e = glm_decompose(m);
        REQUIRE(e.ok);
        REQUIRE(p.valid);
        CHECK(p.translation == from_glm(e.translation));
        CHECK(p.sign == T(1));
        // The polar rotation of R S (S diagonal) is R: forward bound 64 u kappa_R, kappa_R <= 2 s_max / s_min
        // (plus GLM's Gram-Schmidt error of the same order, and the input's rounding).
        const L s_max = std::fmax(ld(s.x), std::fmax(ld(s.y), ld(s.z))),
                s_min = std::fmin(ld(s.x), std::fmin(ld(s.y), ld(s.z)));
        const L kappa_r = 2 * s_max / s_min;
        CHECK(ld(angle_between(p.rotation, from_glm(e.orientation))) <= 2 * 64 * u * kappa_r);
        CHECK(ld(angle_between(p.rotation, q)) <= 2 * 64 * u * kappa_r);
        // Scale factors along x, y, z (the snuggled frame is the identity), to 64 u s_max
        CHECK(rota_test::abs_diff(p.scale.x, e.scale.x) <= 2 * 64 * u * s_max);
        CHECK(rota_test::abs_diff(p.scale.y, e.scale.y) <= 2 * 64 * u * s_max);
        CHECK(rota_test::abs_diff(p.scale.z, e.scale.z) <= 2 * 64 * u * s_max);
        CHECK(ld(angle(p.stretch_rotation)) <= 2 * 64 * u * kappa_r);
        CHECK(frobenius_ld(linear_part(compose_affine(p)) - linear_part(m)) <= round_trip_bound(linear_part(m)));
    }
}

TEST_CASE_TEMPLATE("negative scales: the reflection is sign = -1; GLM's 'negate all three' is the same matrix", T,
                   float, double) {
    rng g(0xaff9);
    const L u = rota_test::unit_roundoff<T>;
    for (const vec3<T> s :
         {vec3<T>{-1, 1, 1}, vec3<T>{-1, -1, -1}, vec3<T>{-1, 2, 3}, vec3<T>{2, -3, 0.5}, vec3<T>{1, 1, -1}}) {
        for (int i = 0; i < 2000; ++i) {
            const vec3<T> t = g.vec3_in(T(-10), T(10));
            const quat<T> q = i == 0 ? quat<T>{} : g.unit_quat<T>();
            const mat4<T> m = trs(t, q, s);
            const affine_parts<T> p = decompose_affine(m);
            REQUIRE(p.valid);
            const T det_sign = s.x * s.y * s.z < T(0) ? T(-1) : T(1);
            CHECK(p.sign == det_sign);
            CHECK(frobenius_ld(linear_part(compose_affine(p)) - linear_part(m)) <= round_trip_bound(linear_part(m)));
            // |s| as the scale factors, each along its own axis (the frame snuggles to a signed
            // permutation, and to the identity for distinct or equal factors)
            CHECK(rota_test::abs_diff(p.scale.x, std::fabs(s.x)) <= 128 * u * 3);
            CHECK(rota_test::abs_diff(p.scale.y, std::fabs(s.y)) <= 128 * u * 3);
            CHECK(rota_test::abs_diff(p.scale.z, std::fabs(s.z)) <= 128 * u * 3);
            // GLM (same input): scale = sign * our scale, same orientation
            const glm_parts<T> e = glm_decompose(m);
            REQUIRE(e.ok);
            if (det_sign < 0) {
                CHECK(rota_test::abs_diff(e.scale.x, p.sign * p.scale.x) <= 128 * u * 3);
                CHECK(rota_test::abs_diff(e.scale.y, p.sign * p.scale.y) <= 128 * u * 3);
                CHECK(rota_test::abs_diff(e.scale.z, p.sign * p.scale.z) <= 128 * u * 3);
                CHECK(ld(angle_between(p.rotation, from_glm(e.orientation))) <= 128 * u * 6);
            }
        }
    }
    // The exact cases of the lecture's "take care" list
    const affine_parts<T> mirror_x = decompose_affine(scaling(vec3<T>{-1, 1, 1}));
    CHECK(mirror_x.sign == T(-1));
    CHECK(ld(angle_between(mirror_x.rotation, quat<T>{1, 0, 0, 0})) <= 64 * u);  // half-turn about x
    CHECK(approx_equal(mirror_x.scale, vec3<T>{1, 1, 1}, T(64) * epsilon<T>));
    const affine_parts<T> inversion = decompose_affine(scaling(T(-1)));
    CHECK(inversion.sign == T(-1));
    CHECK(ld(angle(inversion.rotation)) <= 64 * u);
    CHECK(approx_equal(inversion.scale, vec3<T>{1, 1, 1}, T(64) * epsilon<T>));
}

TEST_CASE_TEMPLATE("zero scale: rota decomposes it, glm::decompose refuses", T, float, double) {
    rng g(0xaffa);
    const L u = rota_test::unit_roundoff<T>;
    for (const vec3<T> s : {vec3<T>{0, 1, 1}, vec3<T>{2, 0, 3}, vec3<T>{0, 0, 2}, vec3<T>{0, 0, 0}}) {
        for (int i = 0; i < 2000; ++i) {
            const vec3<T> t = g.vec3_in(T(-10), T(10));
            const quat<T> q = g.unit_quat<T>();
            const mat4<T> m = trs(t, q, s);
            const affine_parts<T> p = decompose_affine(m);
            REQUIRE(p.valid);
            CHECK(!glm_decompose(m).ok);
            CHECK(frobenius_ld(linear_part(compose_affine(p)) - linear_part(m)) <=
                  round_trip_bound(linear_part(m)) + 8 * u);
            CHECK(rota_test::abs_diff(p.scale.x, s.x) <= 128 * u * 3);
            CHECK(rota_test::abs_diff(p.scale.y, s.y) <= 128 * u * 3);
            CHECK(rota_test::abs_diff(p.scale.z, s.z) <= 128 * u * 3);
            CHECK(p.sign == T(1));
            // With one zero factor the rotation is still unique: it is q (kappa_R = 2 s_max / s_mid)
            if (s.y * s.z + s.x * s.z + s.x * s.y != T(0))
                CHECK(ld(angle_between(p.rotation, q)) <= 2 * (64 + 16) * u * 2 * 3);
        }
    }
}

TEST_CASE_TEMPLATE("shear: a round trip, and a rotation nearer to M than GLM's Gram-Schmidt one", T, float, double) {
    rng g(0xaffb);
    const L u = rota_test::unit_roundoff<T>;
    int glm_less_near = 0;
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(T(-1), T(1)), b = g.uniform(T(-1), T(1));
        const mat3<T> shear = mat3<T>::from_rows({1, a, b}, {0, 1, 0}, {0, 0, 1});
        const quat<T> q = g.unit_quat<T>();
        const mat4<T> m =
            to_mat4(to_mat3(q) * shear * mat3<T>::diagonal(random_scale(g, T(0.5), T(2))), g.vec3_in(T(-10), T(10)));
        const affine_parts<T> p = decompose_affine(m);
        REQUIRE(p.valid);
        CHECK(frobenius_ld(linear_part(compose_affine(p)) - linear_part(m)) <= round_trip_bound(linear_part(m)));
        // The stretch S = U diag(k) U^T carries the shear: it is not diagonal in x, y, z
        const glm_parts<T> e = glm_decompose(m);
        REQUIRE(e.ok);
        // Polar's rotation maximises trace(R^T L) over all rotations; GLM's depends on the axis order
        const mat3<L> linear = cast<L>(linear_part(m));
        const L ours = trace(transpose(cast<L>(to_mat3(p.rotation))) * linear);
        const L theirs = trace(transpose(cast<L>(to_mat3(from_glm(e.orientation)))) * linear);
        CHECK(ours >= theirs - 64 * u * frobenius_ld(linear));
        glm_less_near += theirs < ours - L(1e-3);
    }
    CHECK(glm_less_near > 5000);
}

TEST_CASE_TEMPLATE("pure and equal scales give the identity stretch frame", T, ROTA_TEST_SCALARS) {
    const L u = rota_test::unit_roundoff<T>;
    const affine_parts<T> p = decompose_affine(scaling(vec3<T>{2, 3, 4}));
    CHECK(approx_equal(p.scale, vec3<T>{2, 3, 4}, T(4) * T(64) * epsilon<T>));
    CHECK(ld(angle(p.stretch_rotation)) <= 64 * u);
    CHECK(ld(angle(p.rotation)) <= 64 * u);
    rng g(0xaffc);
    for (const vec3<T> s : {vec3<T>{2, 2, 3}, vec3<T>{1, 3, 1}, vec3<T>{5, 5, 5}}) {
        for (int i = 0; i < 1000; ++i) {
            const quat<T> q = g.unit_quat<T>();
            const affine_parts<T> d = decompose_affine(trs(vec3<T>{}, q, s));
            CHECK(approx_equal(d.scale, s, T(2) * T(128) * epsilon<T> * T(5)));
            // equal factors: the free rotation in their plane is the smallest one
            CHECK(ld(angle(d.stretch_rotation)) <= 2 * 64 * u * 5);
            CHECK(ld(angle_between(d.rotation, q)) <= 2 * (64 + 16) * u * 5);
        }
    }
    const affine_parts<T> zero = decompose_affine(to_mat4(mat3<T>::zero(), vec3<T>{1, 2, 3}));
    CHECK(zero.valid);
    CHECK(zero.scale == vec3<T>{});
    CHECK(zero.rotation == quat<T>{});
    CHECK(compose_affine(zero) == to_mat4(mat3<T>::zero(), vec3<T>{1, 2, 3}));
}

TEST_CASE_TEMPLATE("projective, w = 0 and non-finite matrices are refused with NaN parts", T, ROTA_TEST_SCALARS) {
    const auto refused = [](const mat4<T>& m) {
        const affine_parts<T> p = decompose_affine(m);
        CHECK(!p.valid);
        CHECK(std::isnan(p.translation.x));
        CHECK(std::isnan(p.rotation.w));
        CHECK(std::isnan(p.stretch_rotation.w));
        CHECK(std::isnan(p.scale.y));
        CHECK(std::isnan(p.sign));
        CHECK(all_nan(compose_affine(p)));
    };
    mat4<T> m = trs(vec3<T>{1, 2, 3}, from_axis_angle(vec3<T>{0, 1, 0}, T(0.3)), vec3<T>{1, 2, 3});
    for (const std::size_t c : {0u, 1u, 2u}) {
        mat4<T> projective = m;
        projective(3, c) = T(0.1);
        refused(projective);
    }
    mat4<T> w0 = m;
    w0(3, 3) = T(0);
    refused(w0);
    mat4<T> bad = m;
    bad(1, 1) = std::numeric_limits<T>::quiet_NaN();
    refused(bad);
    bad(1, 1) = std::numeric_limits<T>::infinity();
    refused(bad);
    // w = 3: the affine map M / 3
    mat4<T> w3 = m;
    w3(3, 3) = T(3);
    const mat4<T> back = compose_affine(decompose_affine(w3));
    CHECK(max_error(back, m * (T(1) / T(3)) + mat4<T>::diagonal({0, 0, 0, T(1) - T(1) / T(3)})) <=
          rota_test::eps<T> * 128 * 4);
    // The default parts are the identity transform.
    CHECK(compose_affine(affine_parts<T>{}) == mat4<T>::identity());
}

TEST_CASE("glm::decompose refuses small but regular scales (its det test is absolute); rota does not") {
    // GLM 0.9.9.8 compares det of the linear part with epsilon: scale 1e-3 (det 1e-9) is "singular".
    const mat4f m = trs(vec3f{1, 2, 3}, from_axis_angle(vec3f{0, 0, 1}, 0.5f), vec3f{1e-3f, 1e-3f, 1e-3f});
    CHECK(!glm_decompose(m).ok);
    const affine_parts<float> p = decompose_affine(m);
    REQUIRE(p.valid);
    CHECK(approx_equal(p.scale, vec3f{1e-3f, 1e-3f, 1e-3f}, 1e-3f * 1e-5f));
    CHECK(angle_between(p.rotation, from_axis_angle(vec3f{0, 0, 1}, 0.5f)) <= 1e-5f);
}
