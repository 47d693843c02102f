// SPDX-License-Identifier: MIT
// Tests of rota/arcball.hpp: the lecture's trackball projection and rotation, Shoemake's arcball
// (rim projection, double angle, constraint axes), the controller's path independence against the
// incremental mode's twist drift (measured against the Gauss-Bonnet area it must equal), the frames
// (objects, cameras about a pivot), and the orbit and fly cameras against look_at.
//
// Tolerances are first-order rounding-error bounds (gamma_n) written next to each check.
#include <cmath>
#include <cstddef>
#include <limits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using LD = long double;

static_assert(pixel_to_ball(vec4d{0, 0, 800, 600}, vec2d{400, 300}) == vec2d{0, 0});
static_assert(pixel_to_ball(vec4d{0, 0, 800, 600}, vec2d{700, 0}) == vec2d{1, 1});

namespace {
template <class V>
bool all_nan_v(const V& v) {
    for (std::size_t i = 0; i < V::dimension; ++i)
        if (!std::isnan(v[i])) return false;
    return true;
}
template <class T>
bool all_nan_q(const quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}
template <class T>
vec3<LD> rotate_ld(const quat<T>& q, const vec3<LD>& v) {
    return rotate(normalize(cast<LD>(q)), v);
}
template <class T>
LD max_diff(const mat4<T>& a, const mat4<LD>& b) {
    LD d = 0;
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) d = std::fmax(d, rota_test::abs_diff(a(r, c), b(r, c)));
    return d;
}
template <class T>
LD orthonormality_error(const mat4<T>& view) {
    const mat3<LD> r = linear_part(cast<LD>(view));
    const mat3<LD> e = r * transpose(r) - mat3<LD>::identity();
    LD m = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t i = 0; i < 3; ++i) m = std::fmax(m, std::fabs(e(i, c)));
    return m;
}
}  // namespace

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
        CHECK(all_nan_v(trackball_point(vec2<T>{T(0.1), T(0.2)}, bad)));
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
    CHECK(all_nan_v(arcball_point(vec2<T>{1, 1}, T(0))));
    CHECK(all_nan_v(arcball_point(vec2<T>{std::numeric_limits<T>::quiet_NaN(), 1})));
    CHECK(all_nan_v(arcball_point(vec2<T>{std::numeric_limits<T>::infinity(), 1})));
    CHECK(all_nan_v(trackball_point(vec2<T>{std::numeric_limits<T>::quiet_NaN(), 1})));
}

TEST_CASE_TEMPLATE("arcball_rotation maps the press point to the current point by the arc angle", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xab3);
    for (int i = 0; i < 10000; ++i) {
        const vec2<T> p1{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))},
            p2{g.uniform(T(-2), T(2)), g.uniform(T(-2), T(2))};
        const quat<T> q = arcball_rotation(p1, p2);
        CHECK(q == rotation_between(trackball_point(p1), trackball_point(p2)));  // DESIGN.md's definition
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
    CHECK(all_nan_q(arcball_rotation(p, vec2<T>{std::numeric_limits<T>::quiet_NaN(), 0})));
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
    CHECK(all_nan_v(pixel_to_ball(vec4<T>{0, 0, 0, 600}, vec2<T>{1, 1})));
    CHECK(all_nan_v(pixel_to_ball(vec4<T>{0, 0, 800, 0}, vec2<T>{1, 1})));
}

// ---- the controller ------------------------------------------------------------------------------------

namespace {
// The solid angle of the spherical polygon v[0..n) (unit vectors, a closed loop around `pole`), by a
// fan of triangles (Van Oosterom and Strackee 1983: tan(E / 2) = |a . (b x c)| / (1 + a.b + b.c + c.a)).
LD polygon_area(const vec3<LD>* v, std::size_t n, const vec3<LD>& pole) {
    LD area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const vec3<LD>& a = v[i];
        const vec3<LD>& b = v[(i + 1) % n];
        area += 2 * std::atan2(dot(pole, cross(a, b)), 1 + dot(pole, a) + dot(a, b) + dot(b, pole));
    }
    return std::fabs(area);
}
}  // namespace

TEST_CASE_TEMPLATE("the arcball controller is path independent; its incremental mode drifts by the enclosed area", T,
                   float, double) {
    constexpr std::size_t n = 720;
    for (const arcball_style style : {arcball_style::trackball, arcball_style::shoemake}) {
        arcball<T> ball;
        ball.style = style;
        arcball<T> inc = ball;
        inc.incremental = true;
        // A closed loop: a circle of radius 0.5 about (0.1, 0), starting and ending at (0.6, 0).
        const vec2<T> start{T(0.6), T(0)};
        ball.begin(start);
        inc.begin(start);
        vec3<LD> path[n];
        LD worst_map = 0;
        for (std::size_t i = 1; i <= n; ++i) {
            const LD a = 2 * 3.14159265358979323846264L * ld(i) / ld(n);
            const vec2<T> p{static_cast<T>(0.1L + 0.5L * std::cos(a)), static_cast<T>(0.5L * std::sin(a))};
            if (i < n) path[i] = normalize(cast<LD>(ball.ball_point(p)));
            const quat<T> now = ball.drag(p);
            (void)inc.drag(i == n ? start : p);
            if (style == arcball_style::trackball) {
                // The press point is carried onto the current point (the DESIGN.md rotation).
                worst_map = std::fmax(worst_map, length(rotate_ld(now, normalize(cast<LD>(ball.ball_point(start)))) -
                                                        normalize(cast<LD>(ball.ball_point(p)))));
            }
        }
        path[0] = normalize(cast<LD>(ball.ball_point(start)));
        CHECK(worst_map <= gamma<T>(32));
        // Back at the press point: exactly where it started.
        CHECK(ball.drag(start) == quat<T>{});
        CHECK(ball.current() == quat<T>{});
        inc.end();
        const quat<T> drift = inc.orientation;
        if (style == arcball_style::shoemake) {
            // Shoemake's double-angle steps telescope (v3 v2* v2 v1* = v3 v1*): even incrementally
            // the loop closes, up to the rounding of n products (gamma_32 each).
            CHECK(ld(angle(drift)) <= ld(n) * gamma<T>(32));
        } else {
            // The incremental trackball does not return: a net rotation about the start point.
            CHECK(angle(drift) > T(0.5));
            CHECK(length(rotate_ld(drift, path[0]) - path[0]) <= ld(n) * gamma<T>(32));
            // Minimal rotations along the samples parallel-transport the ball: by Gauss-Bonnet the net
            // rotation is the area of the spherical polygon of the samples (its holonomy). n steps,
            // each within gamma_32 of exact.
            const vec3<LD> pole = normalize(cast<LD>(trackball_point(vec2<T>{T(0.1), T(0)})));
            const LD area = polygon_area(path, n, pole);
            CHECK(std::fabs(ld(angle(drift)) - area) <= ld(n) * gamma<T>(32));
            MESSAGE("incremental trackball drift after one loop: " << static_cast<double>(ld(angle(drift)))
                                                                   << " rad (enclosed area "
                                                                   << static_cast<double>(area) << ")");
        }
    }
}

TEST_CASE_TEMPLATE("arcball controller: end() commits, the next drag composes, bad input is ignored", T,
                   ROTA_TEST_SCALARS) {
    arcball<T> ball;
    const vec2<T> a{T(0.1), T(0.2)}, b{T(-0.3), T(0.4)}, c{T(0.5), T(-0.1)};
    CHECK(ball.drag(a) == quat<T>{});  // no begin: nothing
    ball.end();
    CHECK_FALSE(ball.dragging);
    ball.begin(a);
    const quat<T> first = ball.drag(b);
    CHECK(first == arcball_rotation(a, b));
    ball.end();
    CHECK(ball.orientation == first);
    CHECK(ball.drag_rotation == quat<T>{});
    ball.begin(b);
    const quat<T> second = ball.drag(c);
    CHECK(approx_equal(second, normalize(arcball_rotation(b, c) * first), T(0)));  // qNow = qDrag qDown
    // A NaN sample is ignored; so is a NaN press.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(ball.drag(vec2<T>{nan, 0}) == second);
    ball.end();
    arcball<T> other;
    other.begin(vec2<T>{nan, nan});
    CHECK_FALSE(other.dragging);
    // Press and drag at the same point: no rotation.
    ball.begin(c);
    CHECK(ball.drag(c) == ball.orientation);
    ball.end();
    // Shoemake style: the controller's drag is shoemake_rotation.
    arcball<T> sh;
    sh.style = arcball_style::shoemake;
    sh.begin(a);
    CHECK(angle_between(sh.drag(vec2<T>{2, 1}), shoemake_rotation(a, vec2<T>{2, 1})) <= T(8) * epsilon<T>);
}

TEST_CASE_TEMPLATE("arcball constraints: the drag turns about the nearest axis only", T, float, double) {
    rng g(0xab6);
    for (const arcball_constraint set :
         {arcball_constraint::camera_axes, arcball_constraint::body_axes, arcball_constraint::custom_axes}) {
        for (int i = 0; i < 2000; ++i) {
            arcball<T> ball;
            ball.constraint = set;
            ball.style = i % 2 ? arcball_style::shoemake : arcball_style::trackball;
            ball.orientation = g.unit_quat<T>();
            ball.custom_axes[0] = g.unit_vec3<T>();
            ball.custom_axes[1] = g.unit_vec3<T>();
            ball.custom_axis_count = 2;
            const vec2<T> p1{g.uniform(T(-0.9), T(0.9)), g.uniform(T(-0.9), T(0.9))};
            const vec2<T> p2{g.uniform(T(-0.9), T(0.9)), g.uniform(T(-0.9), T(0.9))};
            ball.begin(p1);
            const vec3<T> axis_used = ball.axis;
            // The axis is one of the set, and the nearest: no other gives a closer constrained point.
            const mat3<T> body = to_mat3(ball.orientation);
            const vec3<T> candidates[3] = {
                set == arcball_constraint::camera_axes
                    ? vec3<T>{1, 0, 0}
                    : (set == arcball_constraint::body_axes ? body.col[0] : ball.custom_axes[0]),
                set == arcball_constraint::camera_axes
                    ? vec3<T>{0, 1, 0}
                    : (set == arcball_constraint::body_axes ? body.col[1] : ball.custom_axes[1]),
                set == arcball_constraint::camera_axes ? vec3<T>{0, 0, 1} : body.col[2]};
            const std::size_t count = set == arcball_constraint::custom_axes ? 2 : 3;
            const vec3<T> v = normalize(ball.ball_point(p1));
            bool found = false;
            for (std::size_t k = 0; k < count; ++k) {
                if (approx_equal(axis_used, normalize(candidates[k]), T(0))) found = true;
                // (up to the rounding of normalising the axis once more: gamma_16)
                CHECK(dot(constrain_to_axis(v, candidates[k]), v) <=
                      dot(constrain_to_axis(v, axis_used), v) + T(16) * epsilon<T>);
            }
            CHECK(found);
            (void)ball.drag(p2);
            const quat<T> q = ball.drag_rotation;
            // A rotation about the axis: it fixes the axis. The constrained points are perpendicular
            // to the axis only up to gamma_16 / (their distance from it), which tilts the rotation's
            // axis; the fixed axis moves by at most twice that (four times for the double angle).
            const auto distance_from_axis = [&](const vec2<T>& p) {
                const vec3<LD> w = normalize(cast<LD>(ball.ball_point(p))), ax = cast<LD>(axis_used);
                return length(w - ax * dot(ax, w));
            };
            const LD tilt = gamma<T>(16) * (2 + 1 / distance_from_axis(p1) + 1 / distance_from_axis(p2));
            CHECK(length(rotate_ld(q, cast<LD>(axis_used)) - cast<LD>(axis_used)) <= 4 * tilt + gamma<T>(16));
        }
    }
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

// ---- orbit and fly cameras --------------------------------------------------------------------------

TEST_CASE_TEMPLATE("orbit_camera: three.js spherical coordinates, the eye at the distance, the view = look_at", T,
                   float, double) {
    rng g(0xab8);
    for (int i = 0; i < 10000; ++i) {
        orbit_camera<T> cam;
        cam.target = g.vec3_in(T(-10), T(10));
        cam.distance = g.uniform(T(0.5), T(50));
        cam.theta = g.uniform(-pi<T>, pi<T>);
        cam.phi = g.uniform(T(0.01), pi<T> - T(0.01));
        cam.up = i % 3 == 0 ? g.unit_vec3<T>() : vec3<T>{0, 1, 0};
        const vec3<T> eye = cam.eye();
        // |eye - target| = distance: the frame's back column is unit to gamma_16; the subtraction
        // adds the rounding of eye (u |eye|).
        const LD d = ld(cam.distance), lt = length(cast<LD>(cam.target));
        CHECK(rota_test::abs_diff(length(cast<LD>(eye) - cast<LD>(cam.target)), d) <=
              gamma<T>(16) * d + gamma<T>(2) * (lt + d));
        if (cam.up == vec3<T>{0, 1, 0}) {
            // three.js Spherical: offset = r (sin phi sin theta, cos phi, sin phi cos theta).
            const LD sp = std::sin(ld(cam.phi)), cp = std::cos(ld(cam.phi));
            const vec3<LD> offset = vec3<LD>{sp * std::sin(ld(cam.theta)), cp, sp * std::cos(ld(cam.theta))} * d;
            CHECK(length(cast<LD>(eye) - cast<LD>(cam.target) - offset) <= gamma<T>(8) * d + gamma<T>(2) * (lt + d));
        }
        // view() = look_at(eye(), target, up). look_at's axes are conditioned by 1 / sin(phi) (the angle
        // between up and the view direction) and take the direction from eye - target, rounded
        // relative to |eye| + |target|: gamma_64 (1 + (|eye| + |target|) / d) / sin(phi) bounds both.
        const mat4<T> v = cam.view();
        bool degenerate = true;
        const mat4<T> la = rota_test::take(look_at_checked(eye, cam.target, cam.up), degenerate);
        CHECK_FALSE(degenerate);
        const LD axes = gamma<T>(64) * (1 + (2 * lt + d) / d) / std::sin(ld(cam.phi));
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t r = 0; r < 3; ++r) CHECK(rota_test::abs_diff(v(r, c), la(r, c)) <= axes);
        for (std::size_t r = 0; r < 3; ++r)
            CHECK(rota_test::abs_diff(v(r, 3), la(r, 3)) <= axes * (lt + d) + gamma<T>(8) * (lt + d));
        CHECK(orthonormality_error(v) <= gamma<T>(24));
        // look_from inverts eye().
        orbit_camera<T> again = cam;
        again.theta = 0;
        again.phi = half_pi<T>;
        again.distance = 1;
        again.look_from(eye);
        CHECK(length(cast<LD>(again.eye()) - cast<LD>(eye)) <= gamma<T>(32) * (lt + d) / std::sin(ld(cam.phi)));
    }
}

TEST_CASE_TEMPLATE("orbit_camera: pole clamp, limits, mouse mapping, pan, degenerate members", T, float, double) {
    orbit_camera<T> cam;
    cam.target = {1, 2, 3};
    cam.distance = 5;
    // At and past the poles: clamped, and look_at stays regular there.
    for (const T phi : {T(0), T(-1), pi<T>, T(4)}) {
        cam.phi = phi;
        const T clamped = cam.clamped_phi();
        CHECK(clamped >= detail::pole_margin<T>());
        CHECK(clamped <= pi<T> - detail::pole_margin<T>());
        bool degenerate = true;
        (void)rota_test::take(look_at_checked(cam.eye(), cam.target, cam.up), degenerate);
        CHECK_FALSE(degenerate);
        CHECK(is_finite(cam.view()));
    }
    CHECK(detail::pole_margin<double>() == 1e-6);  // three.js Spherical.makeSafe
    // User limits.
    cam.phi = half_pi<T>;
    cam.min_phi = T(0.5);
    cam.max_phi = T(2);
    cam.rotate(0, T(-3));
    CHECK(cam.phi == T(0.5));
    cam.rotate(0, T(5));
    CHECK(cam.phi == T(2));
    cam.min_distance = 1;
    cam.max_distance = 10;
    cam.dolly(T(100));
    CHECK(cam.distance == T(10));
    cam.dolly(T(0.001));
    CHECK(cam.distance == T(1));
    cam.dolly(T(0.95));
    CHECK(cam.distance == T(1));
    // rotate_pixels: a quarter of the viewport height turns by pi/2; dragging right decreases theta.
    orbit_camera<T> m;
    m.rotate_pixels(vec2<T>{250, 0}, T(1000));
    CHECK(std::fabs(m.theta + half_pi<T>) <= T(4) * epsilon<T>);
    m.rotate_pixels(vec2<T>{0, 1}, T(0));  // no viewport: nothing
    CHECK(std::fabs(m.theta + half_pi<T>) <= T(4) * epsilon<T>);
    // up = +z: theta = 0 sits on the -y side (Blender's front view), phi from +z.
    orbit_camera<T> z_up;
    z_up.up = {0, 0, 1};
    z_up.distance = 2;
    z_up.phi = T(1);
    CHECK(approx_equal(z_up.eye(), vec3<T>{0, -2 * std::sin(T(1)), 2 * std::cos(T(1))}, T(8) * epsilon<T>));
    // Pan: the scene follows the mouse, the old target moves on screen by the pixel delta.
    orbit_camera<T> p;
    p.target = {1, 0, 0};
    p.distance = 4;
    p.theta = T(0.3);
    p.phi = T(1.1);
    const mat4<T> proj = perspective(T(1), T(1.5), T(0.1), T(100));
    const vec4<T> vp{0, 0, 900, 600};
    const vec3<T> old_target = p.target;
    const vec3<T> before = project(old_target, p.view(), proj, vp);
    p.pan(proj, vp, vec2<T>{100, 100}, vec2<T>{160, 130});
    const vec3<T> after = project(old_target, p.view(), proj, vp);
    // In window coordinates (y up): +60 in x, -30 in y; ~20 roundings on pixel values < 1000.
    CHECK(std::fabs(after.x - before.x - T(60)) <= T(1000) * T(20) * epsilon<T>);
    CHECK(std::fabs(after.y - before.y + T(30)) <= T(1000) * T(20) * epsilon<T>);
    // Distance 0: the eye on the target, a valid view oriented by the angles; NaN: NaN.
    orbit_camera<T> zero;
    zero.distance = 0;
    CHECK(zero.eye() == zero.target);
    CHECK(orthonormality_error(zero.view()) <= gamma<T>(24));
    zero.distance = -3;
    CHECK(zero.clamped_distance() == T(0));
    zero.theta = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(is_finite(zero.view()));
    orbit_camera<T> no_up;
    no_up.up = {};
    CHECK(no_up.view() == orbit_camera<T>{}.view());
    // look_from the target itself keeps the angles.
    orbit_camera<T> lf;
    lf.theta = T(0.7);
    lf.look_from(lf.target);
    CHECK(lf.theta == T(0.7));
    CHECK(lf.distance == T(0));
}

TEST_CASE_TEMPLATE("fly_camera: roll-pitch-yaw views equal look_at", T, float, double) {
    rng g(0xab9);
    for (int i = 0; i < 10000; ++i) {
        fly_camera<T> cam;
        cam.position = g.vec3_in(T(-10), T(10));
        cam.yaw = g.uniform(-pi<T>, pi<T>);
        cam.pitch = g.uniform(T(-1.5), T(1.5));
        cam.roll = i % 2 ? g.uniform(-pi<T>, pi<T>) : T(0);
        const mat4<T> v = cam.view();
        CHECK(orthonormality_error(v) <= gamma<T>(24));
        const LD lp = length(cast<LD>(cam.position));
        // Against look_at(position, position + forward, up()): up is perpendicular to forward, so
        // look_at is well conditioned; the only loss is the rounding of position + forward
        // (u (|position| + 1)).
        const mat4<T> la = look_at(cam.position, cam.position + cam.forward(), cam.up());
        const LD axes = gamma<T>(64) * (lp + 2);
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t r = 0; r < 3; ++r) CHECK(rota_test::abs_diff(v(r, c), la(r, c)) <= axes);
        for (std::size_t r = 0; r < 3; ++r) CHECK(rota_test::abs_diff(v(r, 3), la(r, 3)) <= axes * (lp + 1));
        if (cam.roll == T(0)) {
            // No roll: world +y is up; look_at is conditioned by 1 / cos(pitch).
            const mat4<T> ly = look_at(cam.position, cam.position + cam.forward(), vec3<T>{0, 1, 0});
            const LD axes_y = axes / std::cos(ld(cam.pitch));
            for (std::size_t c = 0; c < 3; ++c)
                for (std::size_t r = 0; r < 3; ++r) CHECK(rota_test::abs_diff(v(r, c), ly(r, c)) <= axes_y);
        }
        CHECK(length(cast<LD>(camera_position(v)) - cast<LD>(cam.position)) <= gamma<T>(24) * (lp + 1));
    }
    // Conventions: all zero looks down -z with +y up; positive yaw turns left, positive pitch up.
    fly_camera<T> c;
    CHECK(c.view() == mat4<T>{});
    c.turn(half_pi<T>, 0, 0);
    CHECK(approx_equal(c.forward(), vec3<T>{-1, 0, 0}, T(4) * epsilon<T>));
    c.turn(-half_pi<T>, T(0.5), 0);
    CHECK(c.forward().y > T(0));
    // Pitch is clamped to +-pi/2; straight up is still a valid view.
    c.turn(0, T(10), 0);
    CHECK(c.pitch == half_pi<T>);
    CHECK(approx_equal(c.forward(), vec3<T>{0, 1, 0}, T(4) * epsilon<T>));
    CHECK(orthonormality_error(c.view()) <= gamma<T>(24));
    // move: camera coordinates (x right, y up, z back).
    fly_camera<T> m;
    m.move(vec3<T>{0, 0, -2});
    CHECK(m.position == vec3<T>{0, 0, -2});
    // NaN: a NaN view.
    m.yaw = std::numeric_limits<T>::quiet_NaN();
    CHECK_FALSE(is_finite(m.view()));
}
