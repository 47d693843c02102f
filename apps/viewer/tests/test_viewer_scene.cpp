// SPDX-License-Identifier: MIT
// The viewer's scene without OpenGL (apps/viewer/scene.hpp): the camera modes, the deformers
// recomputed from the rest mesh, picking, and the comparison's interpolations.
#include <doctest/doctest.h>

#include "common/meshes.hpp"
#include "common/up_axis.hpp"
#include "viewer/input.hpp"
#include "viewer/scene.hpp"

using namespace rota_viewer;

namespace {

mesh_t bar() {
    mesh_t m = rota_apps::make_bar<mesh_t>(4);
    m.request_halfedge_normals();
    m.update_halfedge_normals(rota::radians(44.0));
    return m;
}

double max_point_distance(const mesh_t& a, const mesh_t& b) {
    double d = 0;
    for (auto v : a.vertices()) d = std::max(d, (a.point(v) - b.point(v)).norm());
    return d;
}

}  // namespace

TEST_CASE("camera: arcball and orbit views, switching keeps the eye") {
    camera c;
    c.orbit.target = {1, 2, 3};
    c.set(rota::radians(30.0), rota::radians(60.0), 7.0);
    // The arcball starts from the orbit's view: the same matrix. Tolerance: the to_quat / to_mat3 round
    // trip costs a few ulps (~1e-15) per rotation entry, times |target| + distance ~ 10 in the translation.
    const mat4d orbit_view = c.orbit.view();
    CHECK(rota::approx_equal(c.view(), orbit_view, 1e-14));
    CHECK(rota::approx_equal(rota::camera_position(c.view()), c.orbit.eye(), 1e-13));
    // Orbit -> arcball keeps the matrix, arcball -> orbit keeps the eye (the roll is dropped); look_from's
    // atan2 / sqrt and the frame's sin / cos: ~10 ulps of coordinates ~10.
    c.ball.orientation = rota::from_axis_angle(rota::normalize(vec3d{1, 2, 0.5}), 1.0) * c.ball.orientation;
    const vec3d eye = rota::camera_position(c.view());
    c.set_orbit_mode(true);
    CHECK(rota::approx_equal(rota::camera_position(c.view()), eye, 1e-12));
    const mat4d v = c.view();
    c.set_orbit_mode(false);
    CHECK(rota::approx_equal(c.view(), v, 1e-14));
    // The orbit camera never rolls: the world's z axis stays in the screen's vertical plane (the right
    // axis is (cos theta, -sin theta, 0) turned by rotation_between(+y, +z): its z is a rounding of 0).
    c.set_orbit_mode(true);
    c.orbit.rotate(0.7, -0.3);
    CHECK(std::abs(rota::dot(rota::camera_right(c.view()), vec3d{0, 0, 1})) < 1e-15);
}

TEST_CASE("camera: pan keeps the target under the mouse, the projection follows the aspect") {
    camera c;
    c.set(0.4, 1.1, 5.0);
    const vec4d viewport{0, 0, 400, 300};
    const double aspect = 400.0 / 300.0;
    const vec3d before = rota::project(c.orbit.target, c.view(), c.projection(aspect), viewport);
    const vec3d target = c.orbit.target;
    c.pan(viewport, {200, 150}, {260, 110}, aspect);
    // The old target point moved with the mouse: 60 px right, 40 px up (window y up). drag_to_world is
    // exact to rounding (docs/camera.md: 0.27 of a gamma bound); 1e-9 px is ~1e4 ulps of 200 px.
    const vec3d after = rota::project(target, c.view(), c.projection(aspect), viewport);
    CHECK(std::abs(after.x - before.x - 60) < 1e-9);
    CHECK(std::abs(after.y - before.y - 40) < 1e-9);
    // perspective(fovy, aspect): x scale = y scale / aspect.
    const mat4d p = c.projection(2.0);
    CHECK(std::abs(p(0, 0) * 2.0 - p(1, 1)) < 1e-15);
}

TEST_CASE("deformers: recomputed from the rest mesh, equal to the library's chain") {
    const mesh_t rest = bar();
    mesh_t mesh = rest;
    deformers d;
    d.twist_deg = 90;
    d.taper = 0.5;
    d.bend_deg = 45;
    apply_deformers(d, rest, mesh, std::nullopt);
    // The same chain built by hand (the bar's box is [-0.5, 0.5]^2 x [-2, 2], centred at 0).
    const rota::twist<double> tw{rota::ramp(-2.0, 0.0, 2.0, rota::radians(90.0)), rota::deform_axis::z, {}, -2, 2};
    const rota::taper<double> tp{rota::ramp(-2.0, 1.0, 2.0, 0.5), rota::deform_axis::z, {}, -2, 2};
    const rota::bend<double> bn{
        rota::rate_from_total(rota::radians(45.0), -2.0, 2.0), rota::deform_axis::z, rota::deform_axis::z, {}, -2, 2};
    const mesh_t expected = rota::deformed(rest, rota::chain(tw, tp, bn));
    CHECK(max_point_distance(mesh, expected) == 0.0);  // the same operations in the same order: bit for bit
    // Applying again gives the same mesh (never deformed twice), and the identity gives the rest.
    apply_deformers(d, rest, mesh, std::nullopt);
    CHECK(max_point_distance(mesh, expected) == 0.0);
    apply_deformers(deformers{}, rest, mesh, std::nullopt);
    CHECK(max_point_distance(mesh, rest) == 0.0);
    // Normals follow cof(J): per-corner normals stay unit and on the outside for a fold-free twist.
    d = deformers{};
    d.twist_deg = 60;
    apply_deformers(d, rest, mesh, std::nullopt);
    for (auto h : mesh.halfedges()) {
        if (!h.face().is_valid()) continue;
        const auto n = mesh.normal(h);
        CHECK(std::abs(n.norm() - 1) < 1e-12);  // deform_normal normalises: a few ulps
        const auto p = mesh.point(h.to());
        CHECK(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] > 0);  // outward (the bar is convex about 0)
    }
}

TEST_CASE("deformers: a drag only depends on the current mouse position, not on the path") {
    const mesh_t rest = bar();
    mesh_t a = rest, b = rest;
    camera c;
    c.set(0.3, 1.2, 8.0);
    const vec4d viewport{0, 0, 320, 240};
    const mat4d proj = c.projection(320.0 / 240.0);
    const auto hit = pick(rest, rota::screen_ray(c.view(), proj, viewport, {160, 120}));
    REQUIRE(hit);
    const auto drag = rota::begin_drag(*hit, 0.5, c.view(), proj, viewport, {160, 120});
    deformers d;
    for (const vec2d m : {vec2d{170, 110}, vec2d{200, 90}, vec2d{150, 140}, vec2d{190, 100}})
        apply_deformers(d, rest, a, drag.at(m));
    apply_deformers(d, rest, b, drag.at({190, 100}));
    CHECK(max_point_distance(a, b) == 0.0);
    // The picked point moved with the mouse (drag_to_world keeps it under the cursor; w(c) = 1); as the pan.
    const vec3d moved = *hit + drag.at({190, 100}).translation;
    const vec3d w = rota::project(moved, c.view(), proj, viewport);
    CHECK(std::abs(w.x - 190) < 1e-9);
    CHECK(std::abs((240 - w.y) - 100) < 1e-9);
}

TEST_CASE("pick: the nearest hit along the ray, nothing when it misses") {
    const mesh_t rest = bar();
    // From +x toward the bar's face x = 0.5.
    const auto hit = pick(rest, rota::ray<double>{{5, 0.1, 0.3}, {-1, 0, 0}});
    REQUIRE(hit);
    CHECK(rota::approx_equal(*hit, vec3d{0.5, 0.1, 0.3}, 1e-14));  // Moller-Trumbore: a few ulps of 5
    CHECK_FALSE(pick(rest, rota::ray<double>{{5, 3, 0}, {-1, 0, 0}}));
    CHECK_FALSE(pick(rest, rota::ray<double>{{5, 0, 0}, {1, 0, 0}}));  // pointing away
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(pick(rest, rota::ray<double>{{nan, 0, 0}, {-1, 0, 0}}));
}

TEST_CASE("comparison: the keys are shared, matrix lerp shrinks, Euler and slerp stay rigid") {
    for (std::size_t k = 0; k < 3; ++k) {
        const method m = methods[k];
        const key_poses keys = compare_keys(k);
        // The keys at t = 0 and 1 for every method: lerp and slerp exactly, Euler through to_euler /
        // to_mat3 (a few ulps of each entry, the translation exact).
        CHECK(rota::approx_equal(interpolated(m, 0.0), rota::to_mat4(keys.q1, keys.p1), 1e-14));
        CHECK(rota::approx_equal(interpolated(m, 1.0), rota::to_mat4(keys.q2, keys.p2), 1e-14));
    }
    // Half-way, the lerp of two rotations 150 degrees apart has det = cos^2(75 deg) (interpolate.hpp;
    // a 3x3 determinant of entries <= 1: gamma_3-sized rounding, well below 1e-14).
    const double det = rota::determinant(rota::linear_part(interpolated(method::matrix_lerp, 0.5)));
    CHECK(std::abs(det - std::pow(std::cos(rota::radians(75.0)), 2)) < 1e-14);
    for (const double t : {0.25, 0.5, 0.75}) {
        CHECK(rota::is_rotation(rota::linear_part(interpolated(method::euler_lerp, t)), 1e-12));  // products of
        // three rotation matrices: ~10 ulps
        CHECK(rota::is_rotation(rota::linear_part(interpolated(method::slerp, t)), 1e-12));
    }
    // The Euler path leaves the slerp's: tens of degrees half-way (the picture's point).
    const double off = rota::angle_between(rota::linear_part(interpolated(method::euler_lerp, 0.5)),
                                           rota::linear_part(interpolated(method::slerp, 0.5)));
    CHECK(off > rota::radians(20.0));
    // The slerp turns at constant speed: 75 degrees from each key half-way.
    const key_poses keys = compare_keys(2);
    CHECK(std::abs(rota::angle_between(rota::linear_part(interpolated(method::slerp, 0.5)), rota::to_mat3(keys.q1)) -
                   rota::radians(75.0)) < 1e-12);
    // interpolate_affine: the keys (two polar decompositions, converged to ~1e-15 relative, of entries
    // up to 2.7), and it never collapses: det D(t) of a convex combination of positive definite D1, D2
    // is at least det(D1)^(1-t) det(D2)^t >= min (log-concavity), and det R(t) = 1.
    const auto [a1, a2] = compare_affine_keys(3);
    CHECK(rota::approx_equal(interpolated(method::affine, 0.0), a1, 1e-12));
    CHECK(rota::approx_equal(interpolated(method::affine, 1.0), a2, 1e-12));
    const double d1 = rota::determinant(rota::linear_part(a1)), d2 = rota::determinant(rota::linear_part(a2));
    for (int i = 0; i <= 10; ++i) {
        const double d = rota::determinant(rota::linear_part(interpolated(method::affine, i / 10.0)));
        CHECK(d >= std::min(d1, d2) * (1 - 1e-12));
    }
}

TEST_CASE("up axis: the guess from the box, and the turn that stands the mesh up") {
    using rota::deform_axis;
    using rota_apps::guess_up;
    CHECK(guess_up({10, 0.5, 8}, ".obj").axis == deform_axis::y);   // flat: a terrain in y-up
    CHECK(guess_up({10, 8, 0.5}, ".obj").axis == deform_axis::z);   // flat in z
    CHECK(guess_up({1, 1, 4}, ".obj").axis == deform_axis::z);      // Barr's bar stands
    CHECK(guess_up({0.6, 3, 0.6}, ".ply").axis == deform_axis::y);  // a column, a figure
    CHECK(guess_up({2, 1, 1.2}, ".obj").axis == deform_axis::y);    // long in x: lies (a table)
    CHECK(guess_up({1, 1, 1}, ".off").axis == deform_axis::y);      // no shape: the format's habit
    CHECK(guess_up({1, 1, 1}, ".stl").axis == deform_axis::z);
    CHECK(guess_up({1, 1, 1}, ".stl").reason.find("STL") != std::string::npos);
    // to_z_up takes the up axis to +z (exact: quarter turns have entries 0 and +-1 up to rounding of
    // cos(pi/2) ~ 6e-17), and a y-up model's front (+z) to -y, where theta = 0 looks from.
    for (const deform_axis a : {deform_axis::x, deform_axis::y, deform_axis::z}) {
        vec3d e{};
        e[static_cast<std::size_t>(a)] = 1;
        CHECK(rota::approx_equal(rota::rotate(rota_apps::to_z_up(a), e), vec3d{0, 0, 1}, 1e-15));
    }
    CHECK(rota::approx_equal(rota::rotate(rota_apps::to_z_up(deform_axis::y), vec3d{0, 0, 1}), vec3d{0, -1, 0}, 1e-15));
}

TEST_CASE("framing: the whole displayed mesh in view, deformed, tilted and stood up") {
    scene s;
    s.rest = bar();
    s.rest_box = bounding_box(s.rest);
    s.mesh = s.rest;
    s.width = 320;
    s.height = 200;
    s.deform.bend_deg = 120;  // moves the mesh away from the rest box's centre
    s.up = rota_apps::to_z_up(rota::deform_axis::y);
    s.tilt = rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), 0.7);
    for (const double theta : {0.0, 60.0, 200.0})
        for (const double phi : {10.0, 68.0, 150.0}) {
            CAPTURE(theta);
            CAPTURE(phi);
            s.pose = camera_pose{theta, phi, {}};
            s.reset_camera();
            for (auto v : s.mesh.vertices()) {
                const vec3d w = rota::transform_point(s.model(), rota::from_openmesh(s.mesh.point(v)));
                const vec3d p = rota::project(w, s.view(), s.projection(), s.viewport());
                REQUIRE(p.x >= 0);
                REQUIRE(p.x <= s.width);
                REQUIRE(p.y >= 0);
                REQUIRE(p.y <= s.height);
            }
        }
    // A given distance is kept; the target is still the mesh's centre.
    s.pose = camera_pose{30, 60, 2.5};
    s.reset_camera();
    CHECK(s.cam.orbit.distance == 2.5);
    CHECK(rota::approx_equal(s.cam.orbit.target, bounding_sphere(s.mesh, s.model()).center, 1e-12));
}

TEST_CASE("input: the keys change the scene as docs/viewer.md says (no window needed)") {
    scene s;
    s.rest = bar();
    s.rest_box = bounding_box(s.rest);
    s.mesh = s.rest;
    s.update_mesh();
    key(s, GLFW_KEY_T, 0);
    CHECK(s.deform.twist_deg == 15);
    CHECK(s.dirty);
    key(s, GLFW_KEY_T, GLFW_MOD_SHIFT);
    key(s, GLFW_KEY_T, GLFW_MOD_SHIFT);
    CHECK(s.deform.twist_deg == -15);
    key(s, GLFW_KEY_P, 0);
    CHECK(std::abs(s.deform.taper - 0.9) < 1e-15);
    key(s, GLFW_KEY_X, 0);
    CHECK(s.deform.axis == rota::deform_axis::x);
    key(s, GLFW_KEY_RIGHT_BRACKET, GLFW_MOD_SHIFT);
    CHECK(s.deform.hi == 1.0);  // clamped to the extent
    key(s, GLFW_KEY_LEFT_BRACKET, GLFW_MOD_SHIFT);
    CHECK(std::abs(s.deform.hi - 0.95) < 1e-15);
    key(s, GLFW_KEY_K, 0);
    CHECK(std::abs(rota::angle(s.tilt) - rota::radians(55.0)) < 1e-12);
    key(s, GLFW_KEY_K, 0);
    CHECK(rota::angle(s.tilt) == 0);
    key(s, GLFW_KEY_A, 0);
    CHECK(s.cam.ball.style == rota::arcball_style::shoemake);
    key(s, GLFW_KEY_C, 0);
    CHECK(s.cam.ball.constraint == rota::arcball_constraint::camera_axes);
    key(s, GLFW_KEY_O, 0);
    CHECK(s.cam.orbit_mode);
    key(s, GLFW_KEY_M, 0);
    CHECK(s.mode == view_mode::compare);
    const double radius = s.deform.radius;
    key(s, GLFW_KEY_R, 0);
    CHECK(s.deform.twist_deg == 0);
    CHECK(s.deform.axis == rota::deform_axis::z);
    CHECK(s.deform.radius == radius);
    // A rotate drag with the arcball: press, move, release commits the orientation.
    key(s, GLFW_KEY_O, 0);
    s.width = 200;
    s.height = 100;
    const quatd before = s.cam.ball.orientation;
    press(s, GLFW_MOUSE_BUTTON_LEFT, 0, {100, 50});
    move(s, {130, 40}, false);
    release(s);
    CHECK(s.dragging == drag_kind::none);
    CHECK(rota::angle_between(s.cam.ball.orientation, before) > 0.1);
}
