// SPDX-License-Identifier: MIT
// Tests of rota/interpolate/rigid.hpp: interpolate_rigid (lerp of positions, slerp of
// orientations) and interpolate_affine, the lecture's 7 steps, against GLM and the polar factors, with
// reflections, singular and NaN input, and t outside [0, 1].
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
using rota_test::max_error;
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
ldouble max_error(const mat3<T>& a, const mat3<T>& b) {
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
        CHECK(max_error(p.rotation, r) <= 1024 * u<T>);
        CHECK(max_error(p.stretch, lerp(p1.stretch, p2.stretch, t)) <= 1024 * u<T>);
        // The same lerp, rounded alike or, where the compiler contracts it into FMAs differently in
        // the two places (aarch64, -march=x86-64-v3), within 2 u of the larger end per component.
        const vec3<T> a1 = xyz(m1.col[3]), a2 = xyz(m2.col[3]);
        const T scale = std::fmax(length(a1), length(a2));
        REQUIRE(approx_equal(xyz(m.col[3]), lerp(a1, a2, t), T(4 * u<T>) * scale));
        REQUIRE(row(m, 3) == vec4<T>{0, 0, 0, 1});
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
