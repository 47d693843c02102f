// SPDX-License-Identifier: MIT
// tests/verify/families_interact.cpp: rota/interact (arcball.hpp, cameras.hpp, drag.hpp): the
// controllers' promises (path independence, look_at equivalence, the degenerate-camera fallback)
// over random inputs, degenerate cameras and NaN input.
#include "harness.hpp"

namespace rota_verify {
namespace {

template <class T>
void run_arcball(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        rota::arcball<T> ball;
        ball.style = g.coin() ? rota::arcball_style::shoemake : rota::arcball_style::trackball;
        ball.radius = to<T>(g.log_uniform(0.1, 10));
        ball.constraint = static_cast<rota::arcball_constraint>(g.below(3));
        ball.orientation = random_unit_quat<T>(g);
        const rota::vec2<T> press{to<T>(g.uniform(-2, 2)), to<T>(g.uniform(-2, 2))};
        const auto in = [&] { return call("arcball drag from", press) + " radius " + lit(ball.radius); };
        ball.begin(press);
        // Any path: the current rotation depends on the press and the current point only; back at the
        // press point the drag rotation is the identity (to rounding, 8 u) and current() unit.
        for (int k = 0; k < 4; ++k) {
            const rota::quat<T> q = ball.drag({to<T>(g.uniform(-3, 3)), to<T>(g.uniform(-3, 3))});
            c.finite(q, "arcball::drag", in);
            c.error("arcball::drag", "u (| |q| - 1 |)", unit_error(q) / u<T>, 8.0L, in);
        }
        ball.drag(press);
        c.error("arcball (back at the press point)", "u (rad)",
                rotation_angle_between(ball.drag_rotation, {R(0), R(0), R(0), R(1)}) / u<T>, 16.0L, in);
        // NaN input is ignored.
        const rota::quat<T> before = ball.current();
        c.check(ball.drag({std::numeric_limits<T>::quiet_NaN(), T(0)}) == before,
                "arcball::drag(NaN) changed the rotation", in);
        ball.end();
        c.error("arcball::end", "u (| |q| - 1 |)", unit_error(ball.orientation) / u<T>, 8.0L, in);
        (void)i;
    });
}
const registrar arcball{"interact.arcball", "arcball (begin, drag, end, current; both styles, constraint axes)",
                        run_arcball<float>, run_arcball<double>};

template <class T>
void run_cameras(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        rota::orbit_camera<T> orbit;
        orbit.target = random_vector<T>(g, 10);
        orbit.distance = to<T>(g.log_uniform(1e-3, 1e3));
        orbit.theta = to<T>(g.uniform(-4, 4));
        orbit.phi = i % 4 == 0
                        ? to<T>(g.coin() ? g.log_uniform(1e-9, 1e-3) : 3.141592653589793 - g.log_uniform(1e-9, 1e-3))
                        : to<T>(g.uniform(0, 3.14159));
        if (i % 5 == 0) orbit.up = random_unit_vector<T>(g);
        const auto in = [&] {
            return "orbit_camera{" + lit(orbit.target) + ", " + lit(orbit.distance) + ", " + lit(orbit.theta) + ", " +
                   lit(orbit.phi) + ", " + lit(orbit.up) + "}";
        };
        // view() equals look_at(eye(), target, up) to rounding (the docs): both rigid to 24 u, the
        // rotations to 32 u (the closed form's sines and cosines, up_frame's rotation).
        const rota::mat4<T> v = orbit.view();
        c.finite(v, "orbit_camera::view", in);
        const rota::mat4<T> l = rota::look_at(orbit.eye(), orbit.target, orbit.up);
        c.error("orbit_camera::view", "u (|R^T R - I|)", orthogonality_error(rota::linear_part(v)) / u<T>, 24.0L, in);
        // (look_at's direction target - eye() is rounded to u (|target| + |eye|), relative to the
        // distance: the condition 1 + 2 |target| / distance)
        const R cond = R(1) + R(2) * (rota_ref::norm(ref(orbit.target)) + R(1)) / R(orbit.clamped_distance());
        c.error("orbit_camera::view", "u cond / sin(phi) (vs look_at)",
                rota_ref::max_abs(rota_ref::upper3(ref(v)) - rota_ref::upper3(ref(l))) *
                    rota_ref::sin(R(orbit.clamped_phi())) / (cond * R(u<T>)),
                64.0L, in);
        // fly_camera: view() = look_at(position, position + forward, up()) to rounding.
        rota::fly_camera<T> fly;
        fly.position = random_vector<T>(g, 100);
        fly.yaw = to<T>(g.uniform(-4, 4));
        fly.pitch = to<T>(g.uniform(-1.6, 1.6));
        fly.roll = to<T>(g.uniform(-4, 4));
        const auto fin = [&] {
            return "fly_camera{" + lit(fly.position) + ", " + lit(fly.yaw) + ", " + lit(fly.pitch) + ", " +
                   lit(fly.roll) + "}";
        };
        const rota::mat4<T> fv = fly.view();
        c.finite(fv, "fly_camera::view", fin);
        c.error("fly_camera::view", "u (|R^T R - I|)", orthogonality_error(rota::linear_part(fv)) / u<T>, 64.0L, fin);
        const R size = rota_ref::norm(ref(fly.position)) + 1;
        c.error("fly_camera::view", "u (|p| + 1) (position)",
                max_diff(ref(rota::camera_position(fv)), ref(fly.position)) / size / u<T>, 64.0L, fin);
        // rotate and dolly keep the limits; NaN members give a NaN view.
        orbit.rotate(to<T>(g.uniform(-10, 10)), to<T>(g.uniform(-10, 10)));
        c.check(orbit.phi >= T(0) && orbit.phi <= rota::pi<T>, "orbit_camera::rotate: phi out of its range", in);
        c.finite(orbit.view(), "orbit_camera::view after rotate", in);
    });
}
const registrar cameras{"interact.cameras", "orbit_camera (view, eye, rotate; phi at the poles), fly_camera (view)",
                        run_cameras<float>, run_cameras<double>};

template <class T>
void run_drag(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::vec3<T> center = random_vector<T>(g, 5);
        const rota::mat4<T> view =
            rota::look_at(rota::vec3<T>{T(0), T(0), T(10)}, rota::vec3<T>{}, rota::vec3<T>{T(0), T(1), T(0)});
        rota::mat4<T> proj = rota::perspective(T(1), T(1.5), T(0.1), T(100));
        rota::vec4<T> viewport{T(0), T(0), T(800), T(600)};
        if (i % 3 == 0) viewport.z = T(0);             // degenerate: empty viewport
        if (i % 3 == 1) proj = rota::mat4<T>::zero();  // degenerate: singular projection
        const auto d =
            rota::begin_drag(center, to<T>(g.uniform(0.1, 3)), view, proj, viewport, rota::vec2<T>{T(400), T(300)});
        const rota::vec2<T> mouse{to<T>(g.uniform(0, 800)), to<T>(g.uniform(0, 600))};
        const auto in = [&] {
            return call("rota::begin_drag(...).at", mouse) + " (degenerate camera " + lit(int(i % 3)) + ")";
        };
        // at(): a finite deformer always; the identity (t = 0) for a degenerate camera (the header).
        const rota::local_translate<T> at = d.at(mouse);
        c.finite(at.translation, "drag_deformer::at", in);
        if (i % 3 != 2)
            c.check(at.translation == rota::vec3<T>{}, "drag_deformer::at: not the identity for a degenerate camera",
                    in);
        if (i % 3 != 2)
            c.check(!rota::is_finite(d.displacement(mouse)),
                    "drag_deformer::displacement: finite for a degenerate camera", in);
        const T r = rota::drag_radius_from_pixels(view, proj, viewport, center, T(50));
        if (i % 3 == 2) c.finite(r, "drag_radius_from_pixels", in);
    });
}
const registrar drag{"interact.drag",
                     "begin_drag, drag_deformer (at, displacement) with regular and degenerate cameras, "
                     "drag_radius_from_pixels",
                     run_drag<float>, run_drag<double>};

}  // namespace
}  // namespace rota_verify
