// SPDX-License-Identifier: MIT
// Tests of rota/interact/arcball.hpp: the controller's path independence against the incremental
// mode's twist drift (measured against the Gauss-Bonnet area it must equal), commits, constraints and
// bad input.
#include <cmath>
#include <cstddef>
#include <limits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using rota_test::rotate_ld;
using LD = long double;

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
                // The press point is carried onto the current point (docs/lecture.md, section 9).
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
