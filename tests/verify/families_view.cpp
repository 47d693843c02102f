// SPDX-License-Identifier: MIT
// tests/verify/families_view.cpp: rota/view (camera.hpp, projection.hpp, picking.hpp, trackball.hpp)
// against the reference (rota_ref's camera.hpp: the gluLookAt / gluPerspective / glFrustum / glOrtho
// / gluProject formulas) and against the geometric properties the headers promise.
#include "harness.hpp"

namespace rota_verify {
namespace {

// A radius for the ball functions: 1, or any decade T can square-root without trouble and beyond.
template <class T>
T random_radius(rng& g, std::uint64_t i) {
    const double e = std::is_same_v<T, float> ? 37 : 300;
    return i % 3 == 0 ? T(1) : to<T>(decade(g, -e, e));
}

// ---- trackball.hpp ------------------------------------------------------------------------------------

template <class T>
void run_trackball(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const T r = random_radius<T>(g, i);
        // A point inside, near the rim, outside (up to 1e3 radii), or very far out.
        const double k = i % 4 == 0   ? g.uniform(0, 0.7)
                         : i % 4 == 1 ? g.uniform(0.69, 1.01)
                         : i % 4 == 2 ? g.uniform(1, 1e3)
                                      : decade(g, 3, std::is_same_v<T, float> ? 20 : 150);
        const double a = g.uniform(0, 6.283185307179586);
        rota::vec2<T> p{to<T>(k * std::cos(a)) * r, to<T>(k * std::sin(a)) * r};
        if (!rota::is_finite(p)) return;
        const auto in = [&] { return call("rota::trackball_point", p, r); };
        const R pr = rota_ref::hypot(R(p.x), R(p.y)), rr = R(r);
        // trackball_point: (p, sqrt(r^2 - d^2)) inside r / sqrt 2, (p, r^2 / (2 d)) outside; z >= 0.
        // z to 8 u relative: |p| (2.5 u) and its ratio to r, (1 - s)(1 + s) without cancellation
        // (s <= 1/sqrt 2), the root, the product, each propagated with a factor <= 1.
        const rota::vec3<T> t = rota::trackball_point(p, r);
        c.finite(t, "trackball_point", in);
        const R z = pr < rr / rota_ref::sqrt(R(2)) ? rota_ref::sqrt(rr * rr - pr * pr) : rr * rr / (2 * pr);
        c.check(t.x == p.x && t.y == p.y && t.z >= T(0), "trackball_point: x, y not kept or z < 0", in);
        c.error("trackball_point", "u (z, relative)", rel_err(t.z, z) / u<T>, 8.0L, in);
        // arcball_point: on the sphere of radius r (| |a| - r | <= 6 u r: the same steps), the rim
        // point r p / |p| outside.
        const rota::vec3<T> b = rota::arcball_point(p, r);
        const auto bin = [&] { return call("rota::arcball_point", p, r); };
        c.finite(b, "arcball_point", bin);
        c.error("arcball_point", "u r (| |a| - r |)", rota_ref::abs(rota_ref::norm(ref(b)) - rr) / rr / u<T>, 6.0L,
                bin);
        c.check(b.z >= T(0), "arcball_point: z < 0", bin);
        // shoemake_rotation / arcball_rotation between two points: unit, and the arcball one takes
        // dir(a) onto dir(b) (rotation_between's accuracy, 16 u).
        const rota::vec2<T> p2{to<T>(g.uniform(-1.5, 1.5)) * r, to<T>(g.uniform(-1.5, 1.5)) * r};
        const auto rin = [&] { return call("rota::arcball_rotation", p, p2, r); };
        const rota::quat<T> q = rota::arcball_rotation(p, p2, r);
        c.finite(q, "arcball_rotation", rin);
        c.error("arcball_rotation", "u (| |q| - 1 |)", unit_error(q) / u<T>, 8.0L, rin);
        const rota_ref::v3<R> ta = rota_ref::normalize(ref(t)),
                              tb = rota_ref::normalize(ref(rota::trackball_point(p2, r)));
        c.error("arcball_rotation", "u (|R a - b|)", max_diff(rota_ref::rotate(ref(q), ta), tb) / u<T>, 24.0L, rin);
        const rota::quat<T> s = rota::shoemake_rotation(p, p2, r);
        const auto sin_ = [&] { return call("rota::shoemake_rotation", p, p2, r); };
        c.finite(s, "shoemake_rotation", sin_);
        c.error("shoemake_rotation", "u (| |q| - 1 |)", unit_error(s) / u<T>, 8.0L, sin_);
    });
}
const registrar trackball{"view.trackball",
                          "trackball_point, arcball_point, arcball_rotation, shoemake_rotation: radii 1e-300 .. 1e300, "
                          "points inside, at the rim and far outside",
                          run_trackball<float>, run_trackball<double>};

template <class T>
void run_constrain(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::vec3<T> axis = random_unit_vector<T>(g) * to<T>(decade(g, -20, 20));
        rota::vec3<T> v = random_unit_vector<T>(g);
        // v parallel to the axis (exactly, or 1e-16 .. 1e-6 off), or anywhere.
        if (i % 3 == 0) v = rota::normalize(axis) * to<T>(g.sign());
        if (i % 3 == 1) {
            const rota::vec3<T> n = rota::normalize(axis);
            v = rota::normalize(n + rota::any_perpendicular(n) * to<T>(g.log_uniform(1e-16, 1e-6)));
        }
        if (i % 5 == 0) v = axis;  // the case: v == axis
        const auto in = [&] { return call("rota::constrain_to_axis", v, axis); };
        const rota::vec3<T> p = rota::constrain_to_axis(v, axis);
        c.finite(p, "constrain_to_axis", in);
        // Unit, and perpendicular to the axis: 16 u (the axis's own normalisation 4.5 u, the
        // twice-projected residual 4 u, its normalisation 4.5 u, with a margin for |v| != 1).
        const rota_ref::v3<R> ar = rota_ref::normalize(ref(axis));
        c.error("constrain_to_axis", "u (|p . axis|)", rota_ref::abs(rota_ref::dot(ref(p), ar)) / u<T>, 16.0L, in);
        c.error("constrain_to_axis", "u (| |p| - 1 |)", unit_error(p) / u<T>, 4.5L, in);
    });
}
const registrar constrain{"view.constrain_to_axis",
                          "constrain_to_axis with v parallel, nearly parallel (1e-16 .. 1e-6) and anywhere",
                          run_constrain<float>, run_constrain<double>};

template <class T>
void run_view_rotation(context& c) {
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        const rota::quat<T> q = random_unit_quat<T>(g);
        const rota::vec3<T> eye = random_vector<T>(g, 100), center = random_vector<T>(g, 100);
        const rota::mat4<T> view = rota::look_at(eye, center, random_unit_vector<T>(g));
        const auto in = [&] { return call("rota::view_rotation_to_world", q, view); };
        // R_V^T R(q) R_V, compared as rotations: to_quat's and two products' rounding, 16 u.
        const rota_ref::m3<R> rv = rota_ref::upper3(ref(view));
        const rota_ref::m3<R> w =
            rota_ref::mul(rota_ref::mul(rota_ref::transpose(rv), rota_ref::to_matrix(ref(q))), rv);
        const rota::quat<T> qw = rota::view_rotation_to_world(q, view);
        c.finite(qw, "view_rotation_to_world", in);
        c.error("view_rotation_to_world", "u (rad)", rotation_angle_between(qw, rota_ref::from_matrix(w)) / u<T>, 32.0L,
                in);
        // rotate_view_about: the pivot stays where it is in view space (to the rounding of two
        // rigid transforms of points of size |pivot| + |eye|: 16 u), the view stays rigid.
        const rota::vec3<T> pivot = random_vector<T>(g, 100);
        const rota::mat4<T> v2 = rota::rotate_view_about(view, pivot, q);
        const auto pin = [&] { return call("rota::rotate_view_about", view, pivot, q); };
        const R size = rota_ref::norm(ref(pivot)) + rota_ref::norm(ref(eye)) + 1;
        c.error("rotate_view_about", "u (|pivot| + |eye|)",
                max_diff(ref(rota::transform_point(v2, pivot)), ref(rota::transform_point(view, pivot))) / size / u<T>,
                16.0L, pin);
        // R(q) R_V: the factors' own orthogonality (to_mat3(q) 8 u and look_at 8 u, both checked in
        // their families) plus the product's rounding, 2 gamma_3 = 6 u: 22 u.
        c.error("rotate_view_about", "u (|R^T R - I|)", orthogonality_error(rota::linear_part(v2)) / u<T>, 22.0L, pin);
    });
}
const registrar view_rotation{"view.view_rotation", "view_rotation_to_world, rotate_view_about",
                              run_view_rotation<float>, run_view_rotation<double>};

}  // namespace
}  // namespace rota_verify
