// SPDX-License-Identifier: MIT
// rota-viewer's scene, without any OpenGL: the camera (rota's arcball controller and orbit camera),
// the live deformers (Barr's twist, taper and bend, the lecture's Gaussian drags) recomputed from the
// rest mesh, picking, and the lecture's comparison of interpolations ("Interpolating rigid motion -
// Comparison": matrix lerp, Euler-angle lerp, quaternion slerp, and a general affine pair through
// interpolate_affine). main.cpp turns it into lines and triangles.
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rota/interop/openmesh.hpp>
#include <rota/rota.hpp>
#include <rota/rotation/euler.hpp>
#include <rota/transform/affine.hpp>

namespace rota_viewer {

using rota::mat3d;
using rota::mat4d;
using rota::quatd;
using rota::vec2d;
using rota::vec3d;
using rota::vec4d;

struct mesh_traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using mesh_t = OpenMesh::TriMesh_ArrayKernelT<mesh_traits>;

struct box {
    vec3d lo{}, hi{};
    [[nodiscard]] vec3d center() const { return (lo + hi) * 0.5; }
    [[nodiscard]] double radius() const { return 0.5 * rota::length(hi - lo); }
};

inline box bounding_box(const mesh_t& m) {
    box b{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    for (auto v : m.vertices()) {
        const vec3d p = rota::from_openmesh(m.point(v));
        b.lo = rota::min(b.lo, p);
        b.hi = rota::max(b.hi, p);
    }
    return b;
}

// ---- camera ----------------------------------------------------------------------------------------

// Two ways of turning the view with the mouse, sharing the target and the distance:
//  - arcball (default): view = Tr(0, 0, -distance) R(ball.current()) Tr(-target). The ball's
//    rotation is the scene's orientation in camera space, so the lecture's trackball (or Shoemake's
//    arcball, or a drag constrained to an axis) turns the scene under the mouse, with roll;
//  - orbit: the lecture's "spherical camera" (theta, phi about the world's z axis, no roll).
// Switching keeps the eye: orbit -> arcball exactly; arcball -> orbit drops the roll.
struct camera {
    bool orbit_mode = false;
    rota::arcball<double> ball{};
    rota::orbit_camera<double> orbit{};
    double fovy = rota::radians(40.0);

    camera() { orbit.up = {0, 0, 1}; }

    [[nodiscard]] mat4d view() const {
        if (orbit_mode) return orbit.view();
        const mat3d r = rota::to_mat3(ball.current());
        return rota::to_mat4(r, vec3d{0, 0, -orbit.clamped_distance()} - r * orbit.target);
    }
    [[nodiscard]] mat4d projection(double aspect) const {
        const double d = orbit.clamped_distance();
        return rota::perspective(fovy, aspect, 0.02 * d, 50.0 * d + 10.0);
    }
    // The orbit angles (radians) and distance; the arcball takes the same view.
    void set(double theta, double phi, double distance) {
        orbit.theta = theta;
        orbit.phi = phi;
        orbit.distance = distance;
        ball = rota::arcball<double>{ball.style, ball.radius, ball.incremental, ball.constraint};
        ball.orientation = rota::to_quat(rota::linear_part(orbit.view()));
    }
    void set_orbit_mode(bool on) {
        if (on == orbit_mode) return;
        ball.end();
        if (on)
            orbit.look_from(rota::camera_position(view()));
        else
            ball.orientation = rota::to_quat(rota::linear_part(orbit.view()));
        orbit_mode = on;
    }
    // Pan: the target follows the mouse exactly (drag_to_world at the target's depth).
    void pan(const vec4d& viewport, const vec2d& from, const vec2d& to, double aspect) {
        const vec3d t = rota::drag_to_world(view(), projection(aspect), viewport, orbit.target, from, to);
        if (rota::is_finite(t)) orbit.target -= t;
    }
};

// ---- deformers -------------------------------------------------------------------------------------

// The live deformation of the rest mesh, in model coordinates: twist, then taper, then bend (the
// order of rota-deform's options), all along `axis` through the centre of the rest mesh's bounding
// box, between the bounds lo, hi (fractions of the rest extent along the axis); then the committed
// Gaussian drags in the order they were made, then the one being dragged.
struct deformers {
    double twist_deg = 0, taper = 1, bend_deg = 0;
    rota::deform_axis axis = rota::deform_axis::z;
    double lo = 0, hi = 1;
    std::vector<rota::local_translate<double>> drags;
    double radius = 0.5;     // sigma of the next drag, world = model units
    bool fold_free = false;  // limit drags to 99 % of the fold-free bound (deform.hpp)
};

inline const char* axis_name(rota::deform_axis a) {
    return a == rota::deform_axis::x ? "x" : (a == rota::deform_axis::y ? "y" : "z");
}

// Recomputes `mesh` from `rest` (never from the previous frame): points by the deformers, normals
// (vertex, face and per-corner) by Barr's rule cof(J) n (interop/openmesh.hpp).
inline void apply_deformers(const deformers& d, const mesh_t& rest, mesh_t& mesh,
                            const std::optional<rota::local_translate<double>>& live) {
    const box b = bounding_box(rest);
    const std::size_t s = static_cast<std::size_t>(d.axis);
    const vec3d origin = b.center();
    const double extent = b.hi[s] - b.lo[s];
    const double lo = b.lo[s] + std::min(d.lo, d.hi) * extent - origin[s];
    const double hi = b.lo[s] + std::max(d.lo, d.hi) * extent - origin[s];
    const rota::twist<double> tw{rota::ramp(lo, 0.0, hi, rota::radians(d.twist_deg)), d.axis, origin, lo, hi};
    const rota::taper<double> tp{rota::ramp(lo, 1.0, hi, d.taper), d.axis, origin, lo, hi};
    const rota::bend<double> bn{
        rota::rate_from_total(rota::radians(d.bend_deg), lo, hi), d.axis, d.axis, origin, lo, hi};
    rota::deform_from(rest, mesh, rota::chain(tw, tp, bn));
    for (const auto& drag : d.drags) rota::deform(mesh, drag);
    if (live) rota::deform(mesh, *live);
}

// The nearest intersection of the ray with the mesh's triangles (Moller-Trumbore), model space.
inline std::optional<vec3d> pick(const mesh_t& m, const rota::ray<double>& r) {
    if (!rota::is_finite(r.origin) || !rota::is_finite(r.direction)) return std::nullopt;
    double best = std::numeric_limits<double>::infinity();
    for (auto f : m.faces()) {
        vec3d p[3];
        int i = 0;
        for (auto v : f.vertices())
            if (i < 3) p[i++] = rota::from_openmesh(m.point(v));
        const vec3d e1 = p[1] - p[0], e2 = p[2] - p[0];
        const vec3d q = rota::cross(r.direction, e2);
        const double det = rota::dot(e1, q);
        if (std::abs(det) < 1e-14) continue;
        const vec3d s = r.origin - p[0];
        const double u = rota::dot(s, q) / det;
        if (u < 0 || u > 1) continue;
        const vec3d w = rota::cross(s, e1);
        const double v = rota::dot(r.direction, w) / det;
        if (v < 0 || u + v > 1) continue;
        const double t = rota::dot(e2, w) / det;
        if (t > 0 && t < best) best = t;
    }
    if (!(best < std::numeric_limits<double>::infinity())) return std::nullopt;
    return r.origin + r.direction * best;
}

// ---- the comparison of interpolations ----------------------------------------------------------------

enum class method { matrix_lerp, euler_lerp, slerp, affine };
constexpr method methods[] = {method::matrix_lerp, method::euler_lerp, method::slerp, method::affine};
constexpr rota::euler_order compare_order = rota::euler_order::extrinsic_xyz;

inline const char* method_label(method m) {
    switch (m) {
        case method::matrix_lerp:
            return "matrix lerp";
        case method::euler_lerp:
            return "Euler lerp (xyz)";
        case method::slerp:
            return "quaternion slerp";
        default:
            return "interpolate_affine";
    }
}
// Pure, well separated hues (the tests look for them in each column).
inline vec3d method_color(method m) {
    switch (m) {
        case method::matrix_lerp:
            return {0.9, 0.18, 0.15};
        case method::euler_lerp:
            return {0.2, 0.8, 0.25};
        case method::slerp:
            return {0.25, 0.45, 1.0};
        default:
            return {0.95, 0.72, 0.1};
    }
}

// The column of each method: x of its centre (world, z up; the compare camera looks along +y).
inline double column_x(std::size_t k) {
    return (static_cast<double>(k) - 1.5) * 4.2;
}

// The two key poses, shared by the three rigid methods: 150 degrees apart about an oblique axis, so
// that the matrix lerp visibly shrinks (det of the in-between 3x3 drops to cos^2(75 deg) = 0.07) and
// the Euler-angle path leaves the slerp's great circle (by up to ~35 degrees).
struct key_poses {
    vec3d p1, p2;
    quatd q1, q2;
};
inline key_poses compare_keys(std::size_t column) {
    const double x = column_x(column);
    const quatd q1 = rota::from_axis_angle(vec3d{1, 0, 0}, rota::radians(-20.0));
    const quatd q2 = rota::from_axis_angle(rota::normalize(vec3d{1, 1, 0}), rota::radians(150.0)) * q1;
    return {{x - 0.7, 0, -2.7}, {x + 0.7, 0, 2.7}, q1, q2};
}

// The general affine pair: the same rotations and positions, with scale and shear on the second key
// (and a non-uniform scale on the first), so the polar decomposition has work to do.
inline std::pair<mat4d, mat4d> compare_affine_keys(std::size_t column) {
    const key_poses k = compare_keys(column);
    const mat4d shear = mat4d::from_rows({1.5, 0.6, 0, 0}, {0, 0.65, 0, 0}, {0, 0.3, 1.2, 0}, {0, 0, 0, 1});
    return {rota::translation(k.p1) * rota::to_mat4(k.q1) * rota::scaling(vec3d{0.8, 1.25, 1.0}),
            rota::translation(k.p2) * rota::to_mat4(k.q2) * shear};
}

// The in-between transform of `m` at t (world from the normalised shape).
inline mat4d interpolated(method m, double t) {
    const std::size_t column = static_cast<std::size_t>(m);
    const key_poses k = compare_keys(column);
    switch (m) {
        case method::matrix_lerp:  // the lecture's counter-example: (1 - t) M1 + t M2
            return rota::lerp(rota::to_mat4(k.q1, k.p1), rota::to_mat4(k.q2, k.p2), t);
        case method::euler_lerp: {  // lerp of the three angles, rebuilt
            const vec3d a1 = rota::to_euler(rota::to_mat3(k.q1), compare_order).angles;
            const vec3d a2 = rota::to_euler(rota::to_mat3(k.q2), compare_order).angles;
            return rota::to_mat4(rota::to_mat3(rota::lerp(a1, a2, t), compare_order), rota::lerp(k.p1, k.p2, t));
        }
        case method::slerp:  // the lecture's rigid in-between: lerp of p, slerp of q
            return rota::to_mat4(rota::interpolate_rigid(k.p1, k.q1, k.p2, k.q2, t));
        default: {
            const auto [a, b] = compare_affine_keys(column);
            return rota::interpolate_affine(a, b, t);
        }
    }
}

// Scales and centres a mesh so that its largest extent is `size`: the compare mode's shape.
inline mat4d normalising_transform(const box& b, double size) {
    const vec3d e = b.hi - b.lo;
    const double largest = std::max({e.x, e.y, e.z});
    const double s = largest > 0 ? size / largest : 1.0;
    return rota::scaling(s) * rota::translation(-b.center());
}

}  // namespace rota_viewer
