// SPDX-License-Identifier: MIT
// Tests of rota/interact/cameras.hpp: the orbit and fly cameras against look_at, their limits,
// mouse mappings and degenerate members.
#include <cmath>
#include <cstddef>
#include <limits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::orthonormality_error;
using rota_test::rng;
using LD = long double;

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
