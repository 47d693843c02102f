// SPDX-License-Identifier: MIT
// Tests of rota/rotation/axis_angle.hpp and the quaternion angle/axis functions of core/quat.hpp,
// against GLM, Eigen, closed forms and long double recomputation: axis-angle <-> matrix / quaternion,
// Rodrigues, rotation_between (with and without a secondary pair), look_rotation, swing_twist, with
// the degenerate cases (zero axis, (anti)parallel, half-turns, NaN/Inf) and the known GLM failures
// in this area.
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
using rota_test::rotate_ld;

namespace {

using rota_test::asserts_during;

using vld = vec3<long double>;

// The lecture's explicit Rodrigues matrix, in long double.
mat3<long double> axis_angle_matrix_ld(const vld& n, long double a) {
    const long double c = std::cos(a), s = std::sin(a), t = 1 - c;
    return mat3<long double>::from_rows({c + n.x * n.x * t, n.x * n.y * t - n.z * s, n.x * n.z * t + n.y * s},
                                        {n.x * n.y * t + n.z * s, c + n.y * n.y * t, n.y * n.z * t - n.x * s},
                                        {n.x * n.z * t - n.y * s, n.y * n.z * t + n.x * s, c + n.z * n.z * t});
}

// The angle between two vectors, in long double, accurate at every angle.
long double angle_ld(const vld& a, const vld& b) {
    return std::atan2(length(cross(a, b)), dot(a, b));
}

// An angle in [-2pi, 2pi], half of the time tiny (10^-12 .. 1) to exercise the small-angle forms.
template <class T>
T random_angle(rng& g) {
    if (g.uniform(0.0, 1.0) < 0.5) return g.uniform(-two_pi<T>, two_pi<T>);
    const long double a = std::pow(10.0L, g.uniform(-12.0L, 0.0L));
    return static_cast<T>(g.uniform(0.0, 1.0) < 0.5 ? -a : a);
}
}  // namespace

TEST_CASE_TEMPLATE("from_axis_angle matches glm::angleAxis and Eigen::AngleAxis", T, float, double) {
    rng g(0xaa1);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> n = g.unit_vec3<T>();
        const T a = g.uniform(-two_pi<T>, two_pi<T>);
        const quat<T> q = from_axis_angle(n, a);
        CHECK(approx_equal(q, from_glm(glm::angleAxis(a, to_glm(n))), 2 * epsilon<T>));
        const Eigen::Quaternion<T> e(Eigen::AngleAxis<T>(a, to_eigen(n)));
        CHECK(approx_equal(q, from_eigen(e), 2 * epsilon<T>));
        CHECK(std::abs(ld(length(q)) - 1) <= gamma<T>(6));
    }
    CHECK(from_axis_angle(vec3<T>{}, T(1)) == quat<T>::identity());
}

TEST_CASE_TEMPLATE("to_axis_angle is accurate at 1e-8, 1e-4, pi - 1e-9 and pi", T, float, double) {
    rng g(0xaa2);
    for (const long double theta : {1e-8L, 1e-4L, 0.7L, 3.141592652589793L, 3.141592653589793238L}) {
        for (int i = 0; i < 1000; ++i) {
            const vec3<long double> n = cast<long double>(g.unit_vec3<T>());
            // q built in long double and rounded once: the best a T quaternion can be.
            const quat<T> q = cast<T>(quat<long double>::from_parts(n * std::sin(theta / 2), std::cos(theta / 2)));
            const axis_angle<T> aa = to_axis_angle(q);
            // 2 atan2(|s|, w): relative accuracy of a few ulps at every angle.
            CHECK(rota_test::abs_diff(aa.angle, std::fmin(theta, 3.141592653589793238L)) <=
                  8 * rota_test::eps<T> * theta + 4 * rota_test::eps<T>);
            // The axis is as good as the vector part allows: |s| ~ sin(theta/2) carries ~u |s|.
            CHECK(length(cast<long double>(aa.axis) - n) <= 16 * rota_test::eps<T>);
        }
    }
    // The identity has no axis: (0, 0, 1) by convention; its angle is 0.
    const axis_angle<T> id = to_axis_angle(quat<T>::identity());
    CHECK(id.angle == T(0));
    CHECK(id.axis == vec3<T>{0, 0, 1});
    // q and -q give the same axis and angle.
    const quat<T> q = from_axis_angle(normalize(vec3<T>{1, 2, 3}), T(2));
    CHECK(approx_equal(to_axis_angle(-q).axis, to_axis_angle(q).axis, T(0)));
}

TEST_CASE("glm::angle and glm::axis agree with rota at moderate angles; rota stays accurate at 1e-8") {
    const vec3f n = normalize(vec3f{1, 2, 2});
    const quatf q = from_axis_angle(n, 0.5f);
    CHECK(std::abs(glm::angle(to_glm(q)) - angle(q)) <= 1e-6f);
    CHECK(approx_equal(from_glm(glm::axis(to_glm(q))), axis(q), 1e-6f));
    const quatf tiny = from_axis_angle(n, 1e-8f);
    CHECK(std::abs(angle(tiny) - 1e-8f) <= 1e-14f);
}

TEST_CASE_TEMPLATE("angular_distance is the rotation angle between q1 and q2, sign-blind", T, ROTA_TEST_SCALARS) {
    rng g(0xaa3);
    for (const long double theta : {1e-9L, 1e-5L, 1.0L, 3.1L, 3.141592653589793L}) {
        for (int i = 0; i < 200; ++i) {
            const quat<T> a = g.unit_quat<T>();
            const quat<T> b = a * from_axis_angle(g.unit_vec3<T>(), static_cast<T>(theta));
            CHECK(rota_test::abs_diff(angle_between(a, b), theta) <= 16 * rota_test::eps<T>);
            CHECK(rota_test::abs_diff(angle_between(a, -b), theta) <= 16 * rota_test::eps<T>);
        }
    }
}

TEST_CASE_TEMPLATE("rotation_between maps dir(u) to dir(v) for any lengths, on 10^4 random pairs", T, float, double) {
    rng g(0xaa4);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> u = g.vec3_in(T(-10), T(10)), v = g.vec3_in(T(-10), T(10));
        const quat<T> q = rotation_between(u, v);
        CHECK(std::abs(ld(length(q)) - 1) <= gamma<T>(8));
        const vec3<long double> image = rotate_ld(q, u);
        CHECK(length(image / length(image) - normalize(cast<long double>(v))) <= 16 * rota_test::eps<T>);
        // Minimal: the angle is the angle between u and v, and the axis is perpendicular to both.
        const long double expected = std::atan2(length(cross(cast<long double>(u), cast<long double>(v))),
                                                dot(cast<long double>(u), cast<long double>(v)));
        CHECK(rota_test::abs_diff(angle(q), expected) <= 16 * rota_test::eps<T>);
        // Eigen's setFromTwoVectors is the reference for the same rotation, away from antiparallel
        // where its half-angle formula (1 + a.b) loses ~epsilon / (pi - angle).
        if (expected < 2.5L) {
            Eigen::Quaternion<T> e;
            e.setFromTwoVectors(to_eigen(u), to_eigen(v));
            CHECK(angle_between(q, from_eigen(e)) <= T(64) * epsilon<T>);
        }
    }
}

TEST_CASE_TEMPLATE("rotation_between stays exact near antiparallel, where glm::rotation fails", T, float, double) {
    rng g(0xaa5);
    for (const long double offset : {0.0L, 1e-16L, 1e-12L, 1e-9L, 1e-6L, 1e-3L}) {
        for (int i = 0; i < 500; ++i) {
            const vec3<long double> a = cast<long double>(g.unit_vec3<T>());
            const vec3<long double> p = any_perpendicular(a);
            // v is `offset` radians away from -a, computed in long double and rounded once.
            const vec3<T> u = cast<T>(a);
            const vec3<T> v = cast<T>(-a * std::cos(offset) + p * std::sin(offset));
            const quat<T> q = rotation_between(u, v);
            const vec3<long double> image = rotate_ld(q, u);
            CHECK(length(image - normalize(cast<long double>(v))) <= 16 * rota_test::eps<T>);
        }
    }
    if constexpr (std::is_same_v<T, double>) {
        // glm::rotation (half-angle formula), 2.2e-16 rad from antiparallel: it sends z to +z.
        const glm::dvec3 z(0, 0, 1), almost(0, 2.2e-16, -0.9999999999999996);
        CHECK((glm::rotation(z, almost) * z).z > 0.5);  // GLM's failure (refs: peers-features-and-bugs.md)
        CHECK(rotate(rotation_between(from_glm(z), from_glm(almost)), vec3d{0, 0, 1}).z < -0.999999);
    } else {
        // In float, 1e-3 rad from antiparallel, glm::rotation is 0.097 off; rota is exact to rounding.
        const glm::vec3 z(0, 0, 1), b(0, std::sin(1e-3f), -std::cos(1e-3f));
        CHECK(glm::length(glm::rotation(z, b) * z - b) > 0.05f);
        CHECK(length(rotate(rotation_between(from_glm(z), from_glm(b)), vec3f{0, 0, 1}) - from_glm(b)) < 1e-6f);
    }
}

TEST_CASE_TEMPLATE("rotation_between degenerate inputs: parallel, opposite, zero, NaN", T, ROTA_TEST_SCALARS) {
    const vec3<T> z{0, 0, 1};
    CHECK(rotation_between(z, z * T(3)) == quat<T>::identity());
    // Exactly opposite: the half-turn about any_perpendicular(u) (here y for u = z).
    const quat<T> flip = rotation_between(z, -z);
    CHECK(approx_equal(flip, quat<T>{0, 1, 0, 0}, 4 * epsilon<T>));
    CHECK(approx_equal(rotate(flip, z), -z, 4 * epsilon<T>));
    CHECK(rotation_between(vec3<T>{}, z) == quat<T>::identity());
    CHECK(rotation_between(z, vec3<T>{}) == quat<T>::identity());
    const quat<T> bad = rotation_between(vec3<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0}, z);
    CHECK(std::isnan(bad.w));
}

TEST_CASE_TEMPLATE("any_perpendicular is a unit vector perpendicular to its input", T, ROTA_TEST_SCALARS) {
    rng g(0xaa6);
    for (int i = 0; i < 1000; ++i) {
        const vec3<T> v = g.vec3_in(T(-5), T(5));
        const vec3<T> p = any_perpendicular(v);
        CHECK(std::abs(ld(length(p)) - 1) <= gamma<T>(8));
        CHECK(std::abs(ld(dot(p, v))) <= gamma<T>(8) * ld(length(v)));
    }
    CHECK(any_perpendicular(vec3<T>{0, 0, 1}) == vec3<T>{0, 1, 0});
    CHECK(any_perpendicular(vec3<T>{1, 0, 0}) == vec3<T>{0, 0, 1});
    CHECK(any_perpendicular(vec3<T>{}) == vec3<T>{1, 0, 0});
}

// ---- axis-angle -> matrix, Rodrigues ---------------------------------------------------------------

TEST_CASE_TEMPLATE("to_mat3(axis, angle) is the lecture's closed form: long double, GLM, Eigen, to_mat3(q); 10^4", T,
                   float, double) {
    rng g(0xab1);
    const long double eps = rota_test::eps<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> n = g.unit_vec3<T>();
        const T a = random_angle<T>(g);
        const mat3<T> r = to_mat3(n, a);
        // Per element: sin and 2 sin^2(a/2) within ~2u and ~5u, products and sums of terms <= 2 in
        // size add ~4u: < 15u; the rounded axis is unit within ~2u, which the formulas (I + sK + vK^2
        // with K^2's diagonal -(n_j^2 + n_k^2), or the lecture's c + n_i^2 v) read differently by
        // v (|n|^2 - 1) <= 4u: 10 eps = 20u.
        const long double err = max_error(r, axis_angle_matrix_ld(cast<long double>(n), ld(a)));
        worst = std::fmax(worst, err / (10 * eps));
        CHECK(err <= 10 * eps);
        CHECK(is_rotation(r));
        // GLM and Eigen use 1 - cos and normalise the axis again: ~8u more, so 16 eps apart.
        CHECK(max_error(r, linear_part(from_glm(glm::axisAngleMatrix(to_glm(n), a)))) <= 16 * eps);
        CHECK(max_error(r, linear_part(from_glm(glm::rotate(glm::mat<4, 4, T>(1), a, to_glm(n))))) <= 16 * eps);
        const Eigen::Matrix<T, 3, 3> e = Eigen::AngleAxis<T>(a, to_eigen(n)).toRotationMatrix();
        CHECK(max_error(r, from_eigen(e)) <= 16 * eps);
        // Through the quaternion: from_axis_angle (~3u) then to_mat3(q) (2 gamma_6).
        CHECK(max_error(r, to_mat3(from_axis_angle(n, a))) <= 16 * eps);
        CHECK(to_mat3(axis_angle<T>{n, a}) == r);
    }
    MESSAGE("to_mat3(axis, angle): worst error / (10 eps) = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("rotate(axis, angle, v) is Rodrigues' formula: long double, glm::rotate(v, angle, axis), R v", T,
                   float, double) {
    rng g(0xab2);
    const long double eps = rota_test::eps<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> n = g.unit_vec3<T>(), v = g.vec3_in(T(-10), T(10));
        const T a = random_angle<T>(g);
        const vec3<T> out = rotate(n, a, v);
        const long double scale = ld(length(v));
        // cos v (~2.5u), sin (n x v) (~4.5u), 2 sin^2(a/2) (n . v) n (~9.5u), two sums: < 20u |v|.
        const vld ref = cast<long double>(axis_angle_matrix_ld(cast<long double>(n), ld(a)) * cast<long double>(v));
        const long double err = max_error(out, ref);
        worst = std::fmax(worst, err / (10 * eps * scale));
        CHECK(err <= 10 * eps * scale);
        // GLM takes (v, angle, axis), builds the matrix and multiplies: ~12u more.
        CHECK(max_error(out, from_glm(glm::rotate(to_glm(v), a, to_glm(n)))) <= 16 * eps * scale);
        CHECK(max_error(out, to_mat3(n, a) * v) <= 16 * eps * scale);
        CHECK(max_error(out, rotate(from_axis_angle(n, a), v)) <= 16 * eps * scale);
    }
    MESSAGE("rotate(axis, angle, v): worst error / (10 eps |v|) = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("to_mat3(axis, angle) and rotate(axis, angle, v) in long double agree with the quaternion path", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab3);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> n = g.unit_vec3<T>(), v = g.vec3_in(T(-1), T(1));
        const T a = random_angle<T>(g);
        // Each route within ~20u of the exact matrix (see above): 20 eps apart.
        CHECK(max_error(to_mat3(n, a), to_mat3(from_axis_angle(n, a))) <= 20 * rota_test::eps<T>);
        CHECK(max_error(rotate(n, a, v), rotate(from_axis_angle(n, a), v)) <= 20 * rota_test::eps<T>);
    }
}

// ---- matrix / quaternion -> axis-angle --------------------------------------------------------------

TEST_CASE_TEMPLATE("to_axis_angle(R) is accurate at 1e-8, 1e-4, pi - 1e-9 and pi, in float and double; like Eigen", T,
                   float, double) {
    rng g(0xab4);
    const long double eps = rota_test::eps<T>, pi_ld = 3.141592653589793238462643383279502884L;
    for (const long double theta : {1e-8L, 1e-4L, 0.7L, 2.5L, pi_ld - 1e-9L, pi_ld}) {
        long double worst_angle = 0, worst_axis = 0;
        for (int i = 0; i < 2000; ++i) {
            const vld n = cast<long double>(g.unit_vec3<T>());
            // The exact rotation, rounded once to T: the best matrix a T program can hold.
            const mat3<T> r = cast<T>(axis_angle_matrix_ld(n, theta));
            const axis_angle<T> aa = to_axis_angle(r);
            // Each element carries <= u: at small angles the antisymmetric part keeps its relative
            // accuracy (the angle is relative to a few u), near pi the trace and symmetric part give an
            // absolute few u; Shepperd's arithmetic adds ~8u: 8 eps min(theta, 1).
            CHECK(rota_test::abs_diff(aa.angle, theta) <= 8 * eps * std::fmin(theta, 1.0L));
            worst_angle = std::fmax(worst_angle, rota_test::abs_diff(aa.angle, theta) / (eps * std::fmin(theta, 1.0L)));
            // The axis: from the antisymmetric part (relative) or the symmetric part near pi
            // (absolute), a few u either way. Within ~u of pi the sign is not in the matrix.
            const vld a = cast<long double>(aa.axis);
            const bool sign_free = pi_ld - theta < 16 * eps;
            CHECK(std::fmin(length(a - n), sign_free ? length(a + n) : 1.0L) <= 8 * eps);
            worst_axis = std::fmax(worst_axis, std::fmin(length(a - n), sign_free ? length(a + n) : 1.0L) / eps);
            // Eigen's AngleAxis from a matrix (through its quaternion, Shoemake's variant): the same.
            const Eigen::AngleAxis<T> e(to_eigen(r));
            CHECK(rota_test::abs_diff(e.angle(), theta) <= 8 * eps * std::fmin(theta, 1.0L));
        }
        MESSAGE("to_axis_angle(R) at " << static_cast<double>(theta) << ": worst angle error "
                                       << static_cast<double>(worst_angle) << " eps min(theta, 1), axis "
                                       << static_cast<double>(worst_axis) << " eps");
    }
}

TEST_CASE("glm::axisAngle is acos-based with 0.01 thresholds: 0 below ~5e-3 rad, pi/4 in GLM 0.9.9.8 elsewhere") {
    // The refs measured GLM HEAD 2.3% off at 1e-3 rad in float. The installed 0.9.9.8 is worse: its
    // test `angleCos - 1 < epsilon` is always true, so every angle outside its near-0 / near-pi
    // branch comes out as pi/4.
    for (const float theta : {1e-3f, 3e-4f, 1e-4f}) {
        const mat3f r = rota_test::rx(theta);
        glm::vec3 axis_glm;
        float angle_glm = -1;
        glm::axisAngle(to_glm(to_mat4(r)), axis_glm, angle_glm);
        CHECK(std::abs(angle_glm - theta) > 0.02f * theta);  // at least the 2% of the refs: GLM says 0
        const axis_angle<float> ours = to_axis_angle(r);
        CHECK(std::abs(ours.angle - theta) <= 8 * epsilon<float> * theta);
        CHECK(approx_equal(ours.axis, vec3f{1, 0, 0}, 4 * epsilon<float>));
    }
    for (const double theta : {0.1, 0.5, 2.0}) {
        const mat3d r = to_mat3(normalize(vec3d{1, 2, 3}), theta);
        glm::dvec3 axis_glm;
        double angle_glm = -1;
        glm::axisAngle(to_glm(to_mat4(r)), axis_glm, angle_glm);
        CHECK(std::abs(angle_glm - theta) > 0.05);
        CHECK(std::abs(to_axis_angle(r).angle - theta) <= 8 * epsilon<double>);
        // GLM's axis is right there: (R21 - R12, ...) / |...|.
        CHECK(approx_equal(from_glm(axis_glm), to_axis_angle(r).axis, 8 * epsilon<double>));
    }
}

TEST_CASE_TEMPLATE("to_axis_angle(q) and to_axis_angle(R) agree with Eigen::AngleAxis on 10^4 random rotations", T,
                   float, double) {
    rng g(0xab5);
    const long double eps = rota_test::eps<T>;
    for (int i = 0; i < 10000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const axis_angle<T> ours = to_axis_angle(q);
        // Eigen: 2 atan2(|s|, |w|) and s / |s| with the sign of w: the same formulas, 2 ulps apart.
        const Eigen::AngleAxis<T> e(to_eigen(q));
        CHECK(rota_test::abs_diff(ours.angle, e.angle()) <= 4 * eps);
        CHECK(max_error(ours.axis, from_eigen(Eigen::Matrix<T, 3, 1>(e.axis()))) <= 4 * eps);
        // From the matrix: to_mat3 rounds each element within ~6u, which moves the angle by a few times
        // that; Shepperd adds ~8u: 32 eps, absolute (for the axis, relative to sin(angle)).
        const mat3<T> r = to_mat3(q);
        const axis_angle<T> from_r = to_axis_angle(r);
        CHECK(rota_test::abs_diff(from_r.angle, ours.angle) <= 32 * eps);
        const long double s = std::sin(ld(ours.angle));
        if (s > 1e-2L) CHECK(max_error(from_r.axis, ours.axis) <= 32 * eps / s);
        const Eigen::AngleAxis<T> er(to_eigen(r));
        CHECK(rota_test::abs_diff(from_r.angle, er.angle()) <= 32 * eps);
        CHECK(to_quat(ours) == from_axis_angle(ours.axis, ours.angle));
        CHECK(angle_between(to_quat(ours), q) <= T(8) * epsilon<T>);
    }
}

TEST_CASE_TEMPLATE("to_axis_angle: identity, zero, non-unit, NaN (quaternion and matrix)", T, ROTA_TEST_SCALARS) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(to_axis_angle(mat3<T>::identity()).angle == T(0));
    CHECK(to_axis_angle(mat3<T>::identity()).axis == vec3<T>{0, 0, 1});
    const axis_angle<T> zero = to_axis_angle(quat<T>{0, 0, 0, 0});
    CHECK(zero.angle == T(0));
    CHECK(zero.axis == vec3<T>{0, 0, 1});
    const quat<T> q = from_axis_angle(normalize(vec3<T>{1, -2, 2}), T(1.2));
    CHECK(approx_equal(to_axis_angle(q * T(7)).axis, to_axis_angle(q).axis, 2 * epsilon<T>));
    CHECK(rota_test::abs_diff(to_axis_angle(q * T(7)).angle, to_axis_angle(q).angle) <= 4 * rota_test::eps<T>);
    CHECK(std::isnan(to_axis_angle(quat<T>{nan, 0, 0, 1}).angle));
    CHECK(std::isnan(to_axis_angle(quat<T>{nan, 0, 0, 1}).axis.x));
    mat3<T> bad = rota_test::rz(T(0.5));
    bad(0, 1) = nan;
    CHECK(std::isnan(to_axis_angle(bad).angle));
    // Exact half-turns about the basis axes.
    const axis_angle<T> half = to_axis_angle(mat3<T>::diagonal({-1, 1, -1}));
    CHECK(half.angle == pi<T>);
    CHECK(half.axis == vec3<T>{0, 1, 0});
}

// ---- rotation_between with a secondary pair, look_rotation ---------------------------------------------

TEST_CASE_TEMPLATE("rotation_between(u1, v1, u2, v2): u1 -> v1 exactly, u2 as close to v2 as possible; 10^4", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab8);
    const long double eps = rota_test::eps<T>;
    long double worst_primary = 0, worst_twist = 0;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> u1 = g.unit_vec3<T>() * g.uniform(T(0.1), T(10)),
                      v1 = g.unit_vec3<T>() * g.uniform(T(0.1), T(10));
        const vec3<T> u2 = g.unit_vec3<T>() * g.uniform(T(0.1), T(10)),
                      v2 = g.unit_vec3<T>() * g.uniform(T(0.1), T(10));
        const quat<T> q = rotation_between(u1, v1, u2, v2);
        CHECK(std::abs(ld(length(q)) - 1) <= gamma<T>(8));
        // Primary: rotation_between's 16 eps, then the twist about dir(v1) itself (~4u) and the product.
        const vld b = normalize(cast<long double>(v1));
        const vld image1 = rotate_ld(q, u1);
        const long double e1 = length(image1 / length(image1) - b);
        worst_primary = std::fmax(worst_primary, e1 / (24 * eps));
        CHECK(e1 <= 24 * eps);
        // Secondary: the closest R u2 can get to v2 is the difference of their angles to the primaries.
        const vld a2 = cast<long double>(u2), b2 = cast<long double>(v2), image2 = rotate_ld(q, u2);
        const long double alpha_u = angle_ld(cast<long double>(u1), a2), alpha_v = angle_ld(b, b2);
        CHECK(rota_test::abs_diff(angle_ld(image2, b2), std::abs(alpha_u - alpha_v)) <= 64 * eps);
        // ... reached when both lie on the same side of b: their azimuths about b agree. The azimuth
        // of a direction at angle alpha from b is known to ~u / sin(alpha).
        const long double sin_min = std::fmin(std::sin(alpha_u), std::sin(alpha_v));
        if (sin_min > 1e-3L) {
            const vld p = cross(b, image2), r = cross(b, b2);
            const long double azimuth = std::atan2(dot(b, cross(p, r)), dot(p, r));
            worst_twist = std::fmax(worst_twist, std::abs(azimuth) * sin_min / (32 * eps));
            CHECK(std::abs(azimuth) * sin_min <= 32 * eps);
        }
    }
    MESSAGE("rotation_between(4): worst primary error / 24 eps = "
            << static_cast<double>(worst_primary) << ", worst twist / bound = " << static_cast<double>(worst_twist));
}

TEST_CASE_TEMPLATE("rotation_between(u1, v1, u2, v2) with perpendicular pairs maps the frame onto the frame", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab9);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> u1 = g.unit_vec3<T>(), v1 = g.unit_vec3<T>();
        // Secondary directions perpendicular to the primaries (any lengths).
        const vec3<T> u2 = normalize(cross(u1, g.unit_vec3<T>())) * T(3), v2 = normalize(cross(v1, g.unit_vec3<T>()));
        if (u2 == vec3<T>{} || v2 == vec3<T>{}) continue;
        const quat<T> q = rotation_between(u1, v1, u2, v2);
        // Both directions land: 24 eps for the primary; the secondary adds the twist's few u over
        // sin(90 degrees) = 1.
        const vld image2 = rotate_ld(q, u2);
        CHECK(length(image2 / length(image2) - normalize(cast<long double>(v2))) <= 32 * rota_test::eps<T>);
        // The result is the frame rotation [v1 v2 v1xv2][u1 u2 u1xu2]^T.
        const vld w1 = cross(cast<long double>(v1), normalize(cast<long double>(v2)));
        const vld image3 = rotate_ld(q, cross(u1, normalize(u2)));
        CHECK(length(image3 - w1) <= 48 * rota_test::eps<T>);
    }
}

TEST_CASE_TEMPLATE("rotation_between(u1, v1, u2, v2) degenerate inputs: parallel, zero, opposite, NaN, Inf", T,
                   ROTA_TEST_SCALARS) {
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, o{};
    const vec3<T> u1 = normalize(vec3<T>{1, 2, 3}), v1 = normalize(vec3<T>{-2, 1, 1});
    const quat<T> primary = rotation_between(u1, v1);
    // No usable secondary: the minimal rotation.
    CHECK(rotation_between(u1, v1, u1 * T(2), y) == primary);   // u2 parallel to u1
    CHECK(rotation_between(u1, v1, -u1, y) == primary);         // ... or opposite
    CHECK(rotation_between(u1, v1, x, v1 * T(-3)) == primary);  // v2 parallel to v1
    CHECK(rotation_between(u1, v1, o, y) == primary);           // u2 zero
    CHECK(rotation_between(u1, v1, x, o) == primary);           // v2 zero
    // Parallel within rounding (sin < 16 eps) counts as parallel.
    CHECK(rotation_between(z, x, z + x * (4 * epsilon<T>), y) == rotation_between(z, x));
    // No primary: the secondary pair alone.
    CHECK(rotation_between(o, v1, x, y) == rotation_between(x, y));
    CHECK(rotation_between(u1, o, x, y) == rotation_between(x, y));
    CHECK(rotation_between(o, o, o, o) == quat<T>::identity());
    // A twist of exactly 180 degrees: z stays, x goes to -x.
    const quat<T> flip = rotation_between(z, z, x, -x);
    CHECK(approx_equal(rotate(flip, x), -x, 4 * epsilon<T>));
    CHECK(approx_equal(rotate(flip, z), z, 4 * epsilon<T>));
    // Antiparallel primary plus a secondary: the secondary picks the half-turn's axis.
    const quat<T> turn = rotation_between(z, -z, x, x);
    CHECK(approx_equal(rotate(turn, z), -z, 8 * epsilon<T>));
    CHECK(approx_equal(rotate(turn, x), x, 8 * epsilon<T>));
    // NaN or Inf anywhere.
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    CHECK(all_nan(rotation_between(vec3<T>{nan, 0, 0}, y, x, y)));
    CHECK(all_nan(rotation_between(x, y, x, vec3<T>{0, inf, 0})));
    CHECK(all_nan(rotation_between(x, y, vec3<T>{0, 0, nan}, o)));
}

TEST_CASE_TEMPLATE("look_rotation: -z to forward, +y toward up; matches glm::quatLookAt and glm::lookAt; 10^4", T,
                   float, double) {
    rng g(0xaba);
    const long double eps = rota_test::eps<T>;
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> f = g.unit_vec3<T>() * g.uniform(T(0.1), T(10)), up = g.unit_vec3<T>() * g.uniform(T(0.1), T(10));
        const long double sin_fu = std::sin(angle_ld(cast<long double>(f), cast<long double>(up)));
        if (sin_fu < 1e-2L) continue;  // GLM needs |f x up|^2 > 1e-5
        const quat<T> q = look_rotation(f, up);
        const mat3<T> m = to_mat3(q);
        // Columns: right = dir(f x up), the true up, -forward. The twist's direction is known to
        // ~u / sin(f, up); to_mat3 adds 2 gamma_6.
        const vld fd = normalize(cast<long double>(f)), right = normalize(cross(fd, cast<long double>(up)));
        CHECK(max_error(m.col[2], -fd) <= 32 * eps);
        CHECK(max_error(m.col[0], right) <= 32 * eps / sin_fu);
        CHECK(max_error(m.col[1], cross(right, fd)) <= 32 * eps / sin_fu);
        // GLM's quatLookAt (RH) wants a unit direction; with one, it is the same rotation.
        const quat<T> glm_q = from_glm(glm::quatLookAt(to_glm(normalize(f)), to_glm(up)));
        CHECK(angle_between(q, glm_q) <= T(64 * eps / sin_fu));
        // A view matrix's rotation is the inverse (transpose) of the camera's orientation.
        const mat3<T> view = linear_part(from_glm(glm::lookAt(glm::vec<3, T>(0), to_glm(f), to_glm(up))));
        CHECK(max_error(transpose(view), m) <= 64 * eps / sin_fu);
        // Models facing +z (glTF, Unity, three.js non-camera lookAt): half a turn about y apart.
        const quat<T> plus_z = rotation_between(vec3<T>{0, 0, 1}, f, vec3<T>{0, 1, 0}, up);
        CHECK(angle_between(plus_z, q * quat<T>{0, 1, 0, 0}) <= T(64 * eps / sin_fu));
    }
}

TEST_CASE_TEMPLATE("look_rotation degenerate inputs: up parallel to forward, zero forward or up, NaN", T,
                   ROTA_TEST_SCALARS) {
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, o{};
    const T tol = 8 * epsilon<T>;
    CHECK(approx_equal(look_rotation(vec3<T>{0, 0, -2}), quat<T>::identity(), tol));  // the default view
    // Looking straight up with up = +y: the camera's up becomes +z (tilting the default view up).
    const mat3<T> up_view = to_mat3(look_rotation(y * T(5), y));
    CHECK(approx_equal(up_view.col[2], -y, tol));
    CHECK(approx_equal(up_view.col[1], z, tol));
    CHECK(approx_equal(up_view.col[0], x, tol));
    // ... and that is the limit of tilting it up: 1e-3 rad short of vertical, up is (0, ~1e-3, ~1).
    const T d = T(1e-3);
    const mat3<T> almost = to_mat3(look_rotation(vec3<T>{0, std::cos(d), -std::sin(d)}, y));
    CHECK(approx_equal(almost.col[1], z, T(2e-3)));
    // Looking straight down: the camera's up becomes -z.
    const mat3<T> down_view = to_mat3(look_rotation(-y, y));
    CHECK(approx_equal(down_view.col[2], y, tol));
    CHECK(approx_equal(down_view.col[1], -z, tol));
    CHECK(look_rotation(-y, -y * T(3)) == look_rotation(-y, y));  // up opposite is parallel too
    // Zero up: no twist information: the minimal turn from -z.
    const vec3<T> f = normalize(vec3<T>{1, 2, -3});
    CHECK(look_rotation(f, o) == rotation_between(-z, f));
    // Zero forward: only up is used; the default up gives the identity.
    CHECK(look_rotation(o) == quat<T>::identity());
    CHECK(look_rotation(o, x) == rotation_between(y, x));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(all_nan(look_rotation(vec3<T>{nan, 0, -1})));
    CHECK(all_nan(look_rotation(z, vec3<T>{0, nan, 0})));
}

TEST_CASE("glm::quatLookAt returns a non-unit quaternion when up is parallel to the direction, or not unit") {
    // The refs' reproduction: quatLookAt({0, -1, 0}, {0, 1, 0}) = (0.5, -0.5, 0, 0), |q| = 0.71.
    const glm::quat g = glm::quatLookAt(glm::vec3(0, -1, 0), glm::vec3(0, 1, 0));
    CHECK(std::abs(glm::length(g) - 1) > 0.2f);
    const quatf ours = look_rotation(vec3f{0, -1, 0}, vec3f{0, 1, 0});
    CHECK(std::abs(length(ours) - 1) <= 4 * epsilon<float>);
    CHECK(approx_equal(rotate(ours, vec3f{0, 0, -1}), vec3f{0, -1, 0}, 4 * epsilon<float>));
    // A non-unit direction: GLM puts it into the matrix unscaled, so quat_cast sees a non-rotation.
    const glm::quat scaled = glm::quatLookAt(glm::vec3(0, 0, -3), glm::vec3(0, 1, 0));
    CHECK(std::abs(glm::length(scaled) - 1) > 0.2f);
    CHECK(approx_equal(look_rotation(vec3f{0, 0, -3}), quatf::identity(), 4 * epsilon<float>));
}

// ---- swing-twist ------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("swing_twist: q = swing twist, twist about the axis, swing perpendicular and minimal; 10^4", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xabb);
    const long double eps = rota_test::eps<T>;
    for (int i = 0; i < 10000; ++i) {
        const quat<T> q = g.unit_quat<T>() * (i % 2 ? T(1) : g.uniform(T(0.01), T(100)));
        const vec3<T> axis_ = g.unit_vec3<T>() * g.uniform(T(0.1), T(10));
        const swing_twist_result<T> st = swing_twist(q, axis_);
        const long double scale = ld(length(q));
        // conjugate(t) t = |t|^2 for any t: the product is q |t|^2 with |t| unit within ~3u, plus
        // the two products' 2 gamma_4: 8 eps |q|.
        CHECK(max_error(vector_part(st.swing * st.twist), vector_part(q)) <= 8 * eps * scale);
        CHECK(rota_test::abs_diff((st.swing * st.twist).w, q.w) <= 8 * eps * scale);
        CHECK(std::abs(ld(length(st.twist)) - 1) <= gamma<T>(8));
        CHECK(rota_test::abs_diff(length(st.swing), scale) <= 8 * eps * scale);
        CHECK(st.swing.w >= -4 * epsilon<T> * length(q));
        // The twist is about the axis: its vector part is a scalar times dir(axis) (~4u per component).
        const vld a = normalize(cast<long double>(axis_));
        CHECK(length(cross(vector_part(cast<long double>(st.twist)), a)) <= 8 * eps);
        // The swing is perpendicular to the axis. How well depends on p = |(s . a, w)| / |q|: the
        // twist's half-angle is known to ~3u / p, and its error goes into the swing (about the axis).
        const quat<long double> ql = cast<long double>(q) / scale;
        const long double p = std::hypot(dot(vector_part(ql), a), ql.w);
        CHECK(std::abs(dot(vector_part(cast<long double>(st.swing)), a)) <= 8 * eps * scale * (1 + 1 / p));
        // The swing is the minimal rotation taking the axis where q takes it.
        const quat<T> unit = normalize(q);
        const quat<T> minimal = rotation_between(axis_, rotate(unit, axis_));
        CHECK(angle_between(normalize(st.swing), minimal) <= T(32 * eps * (1 + 1 / p)));
    }
}

TEST_CASE_TEMPLATE("swing_twist degenerate inputs: the axis turned by 180 degrees, zero axis, zero q, NaN", T,
                   ROTA_TEST_SCALARS) {
    const vec3<T> x{1, 0, 0}, z{0, 0, 1}, o{};
    const T tol = 4 * epsilon<T>;
    // A half-turn about x sends z to -z: every twist about z fits; twist = identity, swing = q.
    const quat<T> half_x{1, 0, 0, 0};
    CHECK(swing_twist(half_x, z).twist == quat<T>::identity());
    CHECK(swing_twist(half_x, z).swing == half_x);
    // Any q with rotate(q, z) = -z: a half-turn about x after a twist of 0.7 about z.
    const quat<T> flipped = half_x * from_axis_angle(z, T(0.7));
    CHECK(swing_twist(flipped, z).twist == quat<T>::identity());
    CHECK(swing_twist(flipped, z).swing == flipped);
    // Within 8 eps of that: still degenerate; at 1e-3 rad away the twist is defined again.
    const quat<T> nearly = normalize(quat<T>{1, 0, 3 * epsilon<T>, 0});
    CHECK(swing_twist(nearly, z).twist == quat<T>::identity());
    const quat<T> near_flip = normalize(quat<T>{1, 0, T(1e-3), 0});
    CHECK(approx_equal(swing_twist(near_flip, z).twist, quat<T>{0, 0, 1, 0}, tol));  // twist of pi
    // Pure twist, pure swing.
    const quat<T> pure_twist = from_axis_angle(z, T(1.1));
    CHECK(approx_equal(swing_twist(pure_twist, z * T(3)).twist, pure_twist, tol));
    CHECK(approx_equal(swing_twist(pure_twist, z).swing, quat<T>::identity(), tol));
    const quat<T> pure_swing = from_axis_angle(x, T(1.1));
    CHECK(approx_equal(swing_twist(pure_swing, z).twist, quat<T>::identity(), tol));
    CHECK(approx_equal(swing_twist(pure_swing, z).swing, pure_swing, tol));
    // The sign of q goes to the twist; the swing keeps w >= 0.
    const swing_twist_result<T> negated = swing_twist(-pure_twist, z);
    CHECK(approx_equal(negated.twist, -pure_twist, tol));
    CHECK(approx_equal(negated.swing, quat<T>::identity(), tol));
    // Zero axis, zero q.
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    CHECK(swing_twist(q, o).swing == q);
    CHECK(swing_twist(q, o).twist == quat<T>::identity());
    CHECK(swing_twist(quat<T>{0, 0, 0, 0}, z).swing == quat<T>{0, 0, 0, 0});
    CHECK(swing_twist(quat<T>{0, 0, 0, 0}, z).twist == quat<T>::identity());
    // NaN.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(all_nan(swing_twist(quat<T>{nan, 0, 0, 1}, z).twist));
    CHECK(all_nan(swing_twist(quat<T>{nan, 0, 0, 1}, z).swing));
    CHECK(all_nan(swing_twist(q, vec3<T>{0, nan, 0}).twist));
}

// ---- preconditions and bad input --------------------------------------------------------------------

TEST_CASE_TEMPLATE("unit-axis preconditions are asserted; zero axis, NaN and Inf have defined results", T,
                   ROTA_TEST_SCALARS) {
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const vec3<T> v{1, 2, 3}, o{};
    // A non-unit axis trips the check (with assertions off the functions evaluate their formula).
    quat<T> q;
    mat3<T> m;
    vec3<T> r;
    CHECK(asserts_during([&] { q = from_axis_angle(vec3<T>{2, 0, 0}, T(1)); }) == 1);
    CHECK(asserts_during([&] { m = to_mat3(vec3<T>{0, T(0.5), 0}, T(1)); }) == 1);
    CHECK(asserts_during([&] { r = rotate(vec3<T>{1, 1, 0}, T(1), v); }) == 1);
    CHECK(is_finite(q));
    CHECK(is_finite(m));
    CHECK(is_finite(r));
    // A unit axis within the tolerance (2 sqrt(eps) on |n|^2) does not.
    const vec3<T> drifted{1 + std::sqrt(epsilon<T>) / 2, 0, 0};
    CHECK(asserts_during([&] { q = from_axis_angle(drifted, T(1)); }) == 0);
    CHECK(asserts_during([&] { m = to_mat3(drifted, T(1)); }) == 0);
    CHECK(asserts_during([&] { r = rotate(drifted, T(1), v); }) == 0);
    // The zero axis: no rotation, no assertion.
    CHECK(asserts_during([&] { q = from_axis_angle(o, T(1)); }) == 0);
    CHECK(q == quat<T>::identity());
    CHECK(to_mat3(o, T(1)) == mat3<T>::identity());
    CHECK(rotate(o, T(1), v) == v);
    // NaN or Inf in the axis is not a misuse but bad input with its own result (the bad-input
    // policy): no assertion, and the result is NaN.
    CHECK(asserts_during([&] { q = from_axis_angle(vec3<T>{nan, 0, 0}, T(1)); }) == 0);
    CHECK(std::isnan(q.x));
    CHECK(asserts_during([&] { m = to_mat3(vec3<T>{0, inf, 0}, T(1)); }) == 0);
    CHECK(std::isnan(m(0, 0)));
    CHECK(asserts_during([&] { r = rotate(vec3<T>{0, 0, nan}, T(1), v); }) == 0);
    CHECK(all_nan(r));
    // A NaN or infinite angle with a unit axis: NaN, no assertion.
    const vec3<T> z{0, 0, 1};
    CHECK(asserts_during([&] { q = from_axis_angle(z, nan); }) == 0);
    CHECK(std::isnan(q.w));
    CHECK(std::isnan(to_mat3(z, inf)(0, 0)));
    CHECK(std::isnan(rotate(z, inf, v).x));
}

TEST_CASE("glm::rotation returns non-unit quaternions for non-unit inputs, glm::orientation NaN for opposite ones") {
    // refs: rotation((2, 0, 0), (0, 2, 0)) has w = 0.707, z = 2.83.
    const glm::quat g = glm::rotation(glm::vec3(2, 0, 0), glm::vec3(0, 2, 0));
    CHECK(glm::length(g) > 2);
    const quatf ours = rotation_between(vec3f{2, 0, 0}, vec3f{0, 2, 0});
    CHECK(approx_equal(ours, quatf{0, 0, inv_sqrt2<float>, inv_sqrt2<float>}, 2 * epsilon<float>));
    // orientation(normal, up) rotates up onto normal; for opposite vectors its axis is zero: NaN.
    const glm::mat4 o = glm::orientation(glm::vec3(0, 0, -1), glm::vec3(0, 0, 1));
    CHECK(std::isnan(o[0][0]));
    const quatf flip = rotation_between(vec3f{0, 0, 1}, vec3f{0, 0, -1});
    CHECK(approx_equal(rotate(flip, vec3f{0, 0, 1}), vec3f{0, 0, -1}, 4 * epsilon<float>));
}
