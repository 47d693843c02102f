// SPDX-License-Identifier: MIT
// Tests of rota/view/trackball.hpp: the lecture's trackball projection and rotation, Shoemake's
// arcball (rim projection, double angle, constraint axes), ball coordinates, and the frames (objects,
// cameras about a pivot). Tolerances are first-order rounding-error bounds (gamma_n) written next to
// each check.
#include <cmath>
#include <cstddef>
#include <limits>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::gamma;
using rota_test::ld;
using rota_test::orthonormality_error;
using rota_test::rng;
using rota_test::rotate_ld;
using LD = long double;

static_assert(pixel_to_ball(vec4d{0, 0, 800, 600}, vec2d{400, 300}) == vec2d{0, 0});
static_assert(pixel_to_ball(vec4d{0, 0, 800, 600}, vec2d{700, 0}) == vec2d{1, 1});

// ---- projections onto the ball -----------------------------------------------------------------------

TEST_CASE_TEMPLATE("trackball_point is the lecture's ArcBallProjection (sphere, then hyperbola 1/(2d))", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab1);
    for (int i = 0; i < 10000; ++i) {
        const T r = i % 2 ? T(1) : g.uniform(T(0.2), T(3));
        const vec2<T> p = vec2<T>{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))} * r;
        const vec3<T> q = i % 2 ? trackball_point(p) : trackball_point(p, r);
        CHECK(xy(q) == p);  // the lecture's q = (p, z)
        const LD d = std::hypot(ld(p.x), ld(p.y)), rl = ld(r);
        const LD z = d < rl / std::sqrt(2.0L) ? std::sqrt(rl * rl - d * d) : rl * rl / (2 * d);
        // sqrt(r^2 - d^2) with r^2 - d^2 >= r^2 / 2: 5 roundings, relative; r^2 / (2 sqrt(d^2)): 4.
        // (At d within rounding of r / sqrt 2 the branch may differ from the exact one: both pieces
        // agree there to first order, C^1.)
        CHECK(rota_test::abs_diff(q.z, z) <= gamma<T>(6) * z);
        CHECK(q.z > T(0));
    }
    // The two pieces meet at d = 1/sqrt 2 with value 1/sqrt 2 and slope -1.
    const LD s = 1 / std::sqrt(2.0L), h = 1e-3L;
    const auto z_at = [](LD d) { return ld(trackball_point(vec2<T>{static_cast<T>(d), T(0)}).z); };
    CHECK(std::fabs(z_at(s) - s) <= 4 * rota_test::eps<T>);
    CHECK(std::fabs((z_at(s + h) - z_at(s - h)) / (2 * h) + 1) <= 2 * h + 1e4L * rota_test::eps<T>);
    // Degenerate input: the centre, far outside, bad radii, NaN.
    CHECK(trackball_point(vec2<T>{}) == vec3<T>{0, 0, 1});
    CHECK(trackball_point(vec2<T>{}, T(0.8)) == vec3<T>{0, 0, T(0.8)});
    CHECK(trackball_point(vec2<T>{T(1e6), 0}).z > T(0));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const T bad : {T(0), T(-1), nan, std::numeric_limits<T>::infinity()})
        CHECK(all_nan(trackball_point(vec2<T>{T(0.1), T(0.2)}, bad)));
    CHECK(std::isnan(trackball_point(vec2<T>{nan, 0}).z));
}

TEST_CASE_TEMPLATE("arcball_point is Shoemake's: the sphere inside, the rim outside", T, ROTA_TEST_SCALARS) {
    rng g(0xab2);
    for (int i = 0; i < 10000; ++i) {
        const T r = g.uniform(T(0.2), T(3));
        const vec2<T> p = vec2<T>{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))} * r;
        const vec3<T> q = arcball_point(p, r);
        // On the sphere of radius r (a few roundings: dot, subtraction, sqrt / scale).
        CHECK(rota_test::abs_diff(length(cast<LD>(q)), r) <= gamma<T>(8) * ld(r));
        CHECK(q.z >= T(0));
        if (length_squared(p) > r * r) {
            CHECK(q.z == T(0));  // outside: on the rim, in the direction of p
            CHECK(std::fabs(ld(cross(xy(q), p))) <= gamma<T>(4) * ld(length(p)) * ld(r));
        } else {
            CHECK(xy(q) == p);
        }
    }
    CHECK(arcball_point(vec2<T>{}) == vec3<T>{0, 0, 1});
    CHECK(arcball_point(vec2<T>{2, 0}) == vec3<T>{1, 0, 0});
    CHECK(all_nan(arcball_point(vec2<T>{1, 1}, T(0))));
    CHECK(all_nan(arcball_point(vec2<T>{std::numeric_limits<T>::quiet_NaN(), 1})));
    CHECK(all_nan(arcball_point(vec2<T>{std::numeric_limits<T>::infinity(), 1})));
    CHECK(all_nan(trackball_point(vec2<T>{std::numeric_limits<T>::quiet_NaN(), 1})));
}

TEST_CASE_TEMPLATE("arcball_rotation maps the press point to the current point by the arc angle", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab3);
    for (int i = 0; i < 10000; ++i) {
        const vec2<T> p1{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
            p2{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))};
        const quat<T> q = arcball_rotation(p1, p2);
        CHECK(q == rotation_between(trackball_point(p1), trackball_point(p2)));  // docs/lecture.md, section 9
        const vec3<LD> a = normalize(cast<LD>(trackball_point(p1))), b = normalize(cast<LD>(trackball_point(p2)));
        // rotation_between maps dir(a) onto dir(b) to a few ulps (test_axis_angle.cpp), plus the
        // rounding of the ball points (gamma_6 each).
        CHECK(length(rotate_ld(q, a) - b) <= gamma<T>(32));
        CHECK(rota_test::abs_diff(angle(q), std::atan2(length(cross(a, b)), dot(a, b))) <= gamma<T>(32));
    }
    // Identical press and drag points: exactly no rotation. NaN: NaN.
    const vec2<T> p{T(0.3), T(-0.4)};
    CHECK(arcball_rotation(p, p) == quat<T>{});
    CHECK(arcball_rotation(vec2<T>{T(3), T(1)}, vec2<T>{T(3), T(1)}) == quat<T>{});
    CHECK(all_nan(arcball_rotation(p, vec2<T>{std::numeric_limits<T>::quiet_NaN(), 0})));
    // A radius scales the ball: the same rotation for p / r on the unit ball.
    const vec2<T> a{T(0.3), T(0.1)}, b{T(-0.2), T(0.5)};
    CHECK(angle_between(arcball_rotation(a * T(2), b * T(2), T(2)), arcball_rotation(a, b)) <= T(64) * epsilon<T>);
}

TEST_CASE_TEMPLATE("shoemake_rotation turns by twice the arc angle: the square of the single-angle rotation", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab4);
    for (int i = 0; i < 10000; ++i) {
        const vec2<T> p1{g.uniform(T(-1.5), T(1.5)), g.uniform(T(-1.5), T(1.5))};
        const vec2<T> p2{g.uniform(T(-1.5), T(1.5)), g.uniform(T(-1.5), T(1.5))};
        const quat<T> q = shoemake_rotation(p1, p2);
        const vec3<LD> v1 = cast<LD>(arcball_point(p1)), v2 = cast<LD>(arcball_point(p2));
        // [v1 x v2, v1 . v2] rotates v1 by 2 theta: onto 2 (v1 . v2) v2 - v1, past v2.
        CHECK(length(rotate_ld(q, v1) - (2 * dot(v1, v2) * v2 - v1)) <= gamma<T>(32));
        const quat<T> single = rotation_between(arcball_point(p1), arcball_point(p2));
        CHECK(angle_between(q, single * single) <= T(64) * epsilon<T>);
    }
    const vec2<T> p{T(0.3), T(-0.4)};
    CHECK(shoemake_rotation(p, p) == quat<T>{});
    // Opposite rim points: a full turn, (0, 0, 0, -1), the identity rotation.
    const quat<T> full = shoemake_rotation(vec2<T>{2, 0}, vec2<T>{-2, 0});
    CHECK(full == quat<T>{0, 0, 0, -1});
    // Both points outside the ball: a pure roll about the view axis (Shoemake's rim behaviour).
    const quat<T> roll = shoemake_rotation(vec2<T>{2, 0}, vec2<T>{0, 3});
    CHECK(approx_equal(axis(roll), vec3<T>{0, 0, 1}, T(4) * epsilon<T>));
    CHECK(std::fabs(angle(roll) - pi<T>) <= T(8) * epsilon<T>);  // a quarter of the rim: twice 90 degrees
}

TEST_CASE_TEMPLATE("constrain_to_axis and pixel_to_ball", T, ROTA_TEST_SCALARS) {
    rng g(0xab5);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> v = g.vec3_in(T(-1), T(1)), axis = g.unit_vec3<T>();
        const vec3<T> c = constrain_to_axis(v, axis);
        // Unit, perpendicular to the axis, on the near half, and nearest to v on that circle.
        CHECK(std::fabs(ld(length(c)) - 1) <= gamma<T>(8));
        const LD lv = length(cast<LD>(v) - cast<LD>(axis) * dot(cast<LD>(axis), cast<LD>(v)));
        CHECK(std::fabs(ld(dot(c, axis))) <= gamma<T>(16) * (1 + 1 / lv));
        CHECK(c.z >= T(0));
    }
    CHECK(constrain_to_axis(vec3<T>{0, 0, 1}, vec3<T>{0, 0, 1}) == vec3<T>{1, 0, 0});   // v || axis = z
    CHECK(constrain_to_axis(vec3<T>{0, 2, 0}, vec3<T>{0, -1, 0}) == vec3<T>{1, 0, 0});  // -axis.y, axis.x
    CHECK(constrain_to_axis(vec3<T>{0, 0, 2}, vec3<T>{}) == vec3<T>{0, 0, 1});          // no axis
    CHECK(constrain_to_axis(vec3<T>{1, 0, -1}, vec3<T>{1, 0, 0}) == vec3<T>{0, 0, 1});  // flipped to z >= 0
    // Ball coordinates: one scale (half the shorter side), y up.
    const vec4<T> vp{100, 50, 800, 600};
    CHECK(pixel_to_ball(vp, vec2<T>{500, 350}) == vec2<T>{0, 0});             // centre
    CHECK(pixel_to_ball(vp, vec2<T>{500, 50}) == vec2<T>{0, 1});              // top edge: +1
    CHECK(pixel_to_ball(vp, vec2<T>{800, 350}) == vec2<T>{1, 0});             // 300 px right: +1 as well
    CHECK(pixel_to_ball(vp, vec2<T>{100, 350}) == vec2<T>{T(-4) / T(3), 0});  // the wide side reaches past 1
    CHECK(all_nan(pixel_to_ball(vec4<T>{0, 0, 0, 600}, vec2<T>{1, 1})));
    CHECK(all_nan(pixel_to_ball(vec4<T>{0, 0, 800, 0}, vec2<T>{1, 1})));
}

// ---- frames ----------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("view_rotation_to_world turns objects on screen by q; rotate_view_about keeps the pivot", T, float,
                   double) {
    rng g(0xab7);
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> eye = g.vec3_in(T(-10), T(10)), pivot = g.vec3_in(T(-3), T(3));
        const mat4<T> view = look_at(eye, pivot + g.vec3_in(T(-1), T(1)), g.unit_vec3<T>());
        const quat<T> q = g.unit_quat<T>(), obj = g.unit_quat<T>();
        // The object's camera-space orientation R_V R_m turns by R(q): R_V (R_w R_m) = R(q) R_V R_m.
        const quat<T> w = view_rotation_to_world(q, view);
        const mat3<LD> rv = linear_part(cast<LD>(view));
        const mat3<LD> lhs = rv * to_mat3(cast<LD>(w)) * to_mat3(cast<LD>(obj));
        const mat3<LD> rhs = to_mat3(cast<LD>(q)) * rv * to_mat3(cast<LD>(obj));
        CHECK(approx_equal(lhs, rhs, static_cast<LD>(gamma<T>(48) + 2 * orthonormality_error(view))));
        // The camera turned about the pivot: the scene turns by q about the pivot's view position.
        const mat4<T> v2 = rotate_view_about(view, pivot, q);
        const vec3<LD> c = transform_point(cast<LD>(view), cast<LD>(pivot));
        const LD scale = length(cast<LD>(eye)) + length(cast<LD>(pivot)) + 10;
        CHECK(length(transform_point(cast<LD>(v2), cast<LD>(pivot)) - c) <= gamma<T>(32) * scale);
        CHECK(rota_test::abs_diff(length(camera_position(v2) - pivot), length(camera_position(view) - pivot)) <=
              gamma<T>(32) * scale);
        const vec3<T> x = g.vec3_in(T(-5), T(5));
        const vec3<LD> expected = rotate_ld(q, transform_point(cast<LD>(view), cast<LD>(x)) - c) + c;
        CHECK(length(transform_point(cast<LD>(v2), cast<LD>(x)) - expected) <= gamma<T>(32) * (scale + 5));
        CHECK(orthonormality_error(v2) <= gamma<T>(32));
    }
}
