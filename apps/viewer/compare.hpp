// SPDX-License-Identifier: MIT
// The viewer's comparison of interpolations (docs/lecture.md, "Interpolating rigid motion"): the same
// two key poses interpolated by matrix lerp, Euler-angle lerp, quaternion slerp, and a general
// affine pair through interpolate_affine. No OpenGL; render.cpp draws it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>

#include <rota/rota.hpp>
#include <rota/rotation/euler.hpp>
#include <rota/transform/affine.hpp>

#include "mesh.hpp"

namespace rota_viewer {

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
        case method::matrix_lerp:  // the classic counter-example: (1 - t) M1 + t M2
            return rota::lerp(rota::to_mat4(k.q1, k.p1), rota::to_mat4(k.q2, k.p2), t);
        case method::euler_lerp: {  // lerp of the three angles, rebuilt
            const vec3d a1 = rota::to_euler(rota::to_mat3(k.q1), compare_order).angles;
            const vec3d a2 = rota::to_euler(rota::to_mat3(k.q2), compare_order).angles;
            return rota::to_mat4(rota::to_mat3(rota::lerp(a1, a2, t), compare_order), rota::lerp(k.p1, k.p2, t));
        }
        case method::slerp:  // the rigid in-between: lerp of p, slerp of q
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
