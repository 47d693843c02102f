// SPDX-License-Identifier: MIT
// rota-viewer's mesh, without any OpenGL: the mesh type, bounding boxes and spheres, the live
// deformers (Barr's twist, taper and bend, the Gaussian drags of docs/lecture.md) recomputed from
// the rest mesh, and picking.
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

// The bounding box of the mesh's points moved by `m` (the world box of a model matrix).
inline box bounding_box(const mesh_t& mesh, const mat4d& m) {
    box b{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    for (auto v : mesh.vertices()) {
        const vec3d p = rota::transform_point(m, rota::from_openmesh(mesh.point(v)));
        b.lo = rota::min(b.lo, p);
        b.hi = rota::max(b.hi, p);
    }
    return b;
}

struct sphere {
    vec3d center{};
    double radius = 0;
};

// A sphere around the mesh's points moved by `m`: the centre of their box, the radius to the
// farthest point (at most the box's half diagonal, often much less).
inline sphere bounding_sphere(const mesh_t& mesh, const mat4d& m) {
    const vec3d c = bounding_box(mesh, m).center();
    double r = 0;
    for (auto v : mesh.vertices())
        r = std::max(r, rota::length(rota::transform_point(m, rota::from_openmesh(mesh.point(v))) - c));
    return {c, r};
}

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

}  // namespace rota_viewer
