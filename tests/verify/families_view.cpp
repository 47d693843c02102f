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
        // R(q) R_V: the factors' own orthogonality (to_mat3(q) 56 u and look_at 24 u, both checked in
        // their families) plus the product's rounding, 2 gamma_3 = 6 u: 86 u.
        c.error("rotate_view_about", "u (|R^T R - I|)", orthogonality_error(rota::linear_part(v2)) / u<T>, 86.0L, pin);
    });
}
const registrar view_rotation{"view.view_rotation", "view_rotation_to_world, rotate_view_about",
                              run_view_rotation<float>, run_view_rotation<double>};

}  // namespace
}  // namespace rota_verify

namespace rota_verify {
namespace {

// ---- camera.hpp ------------------------------------------------------------------------------------------

// The depth convention of a projection variant, for the reference.
rota_ref::depth_range range_of(int k) {
    return k == 0 ? rota_ref::depth_range::minus_one_to_one
                  : (k == 1 ? rota_ref::depth_range::zero_to_one : rota_ref::depth_range::reverse_z);
}

template <class T>
void run_look_at(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const double scale = i % 5 == 0 ? decade(g, -30, std::is_same_v<T, float> ? 37 : 300) : 10;
        const rota::vec3<T> eye = random_vector<T>(g, scale);
        rota::vec3<T> center = random_vector<T>(g, scale);
        if (i % 11 == 0) center = eye;  // no direction
        const rota::vec3<T> f = rota::normalize(center - eye);
        rota::vec3<T> up = random_unit_vector<T>(g);
        if (i % 3 == 0 && f != rota::vec3<T>{}) {  // up nearly (anti)parallel to the view direction
            up = rota::normalize(f * to<T>(g.sign()) + rota::any_perpendicular(f) * to<T>(g.log_uniform(1e-16, 1e-6)));
        }
        if (i % 13 == 0) up = {};
        const bool lh = g.coin();
        const rota::handedness hand = lh ? rota::handedness::left : rota::handedness::right;
        const auto in = [&] { return call("rota::look_at", eye, center, up) + (lh ? " with handedness::left" : ""); };
        const rota::checked<rota::mat4<T>> v = rota::look_at_checked(eye, center, up, hand);
        if (!rota::is_finite(center - eye)) {  // the difference overflows: rota halves it
            c.finite(v.value, "look_at", in);
            return;
        }
        // The header: for every finite input a finite rigid view (the rows' normalisations, 4.5 u each,
        // and s re-orthogonalised against f: 24 u for R^T R - I), looking at the centre (the centre's
        // view-space x and y within gamma_4 of |eye| + |center|), and the reference's matrix where up
        // is well away from f (the rows to 16 u, the translation to 16 u (|eye| + 1)).
        c.finite(v.value, "look_at", in);
        const rota::mat3<T> r = rota::linear_part(v.value);
        c.error("look_at", "u (|R^T R - I|)", orthogonality_error(r) / u<T>, 24.0L, in);
        c.error("look_at", "u (|det R - 1|)", determinant_error(r) / u<T>, 24.0L, in);
        const R size = rota_ref::norm(ref(eye)) + rota_ref::norm(ref(center));
        if (center != eye) {
            const rota_ref::v3<R> cv = rota_ref::transform_point(ref(v.value), ref(center));
            c.error("look_at", "u (|eye| + |center|) (centre off the axis)",
                    in_u<T>(rota_ref::max(rota_ref::abs(cv.x), rota_ref::abs(cv.y)), size), 24.0L, in);
            c.check(lh ? cv.z > R(0) : cv.z < R(0), "look_at: the centre is behind the camera", in);
        }
        const R sin_up = rota_ref::norm(rota_ref::cross(rota_ref::normalize(ref(up)), ref(f)));
        if (center != eye && rota_ref::norm(ref(up)) > R(0) && sin_up > R(1e-3)) {
            c.check(!v.degenerate, "look_at_checked: degenerate for a regular camera", in);
            const rota_ref::m4<R> e = lh ? rota_ref::look_at_lh(ref(eye), ref(center), ref(up))
                                         : rota_ref::look_at(ref(eye), ref(center), ref(up));
            // The rows: f to 4.5 u, s = normalize(f x up) to 4.5 u / sin(up, f) + 4.5 u, u = s x f.
            c.error("look_at", "u / sin(up, f) (rotation rows)",
                    rota_ref::max_abs(rota_ref::upper3(ref(v.value)) - rota_ref::upper3(e)) * sin_up / u<T>, 24.0L, in);
        }
        if (center == eye || rota_ref::norm(ref(up)) == R(0))
            c.check(v.degenerate, "look_at_checked: not degenerate", in);
        // camera_position / camera_to_world of the rigid view: the eye, to 16 u (|eye| + |t|).
        const R tsize = rota_ref::norm(ref(eye)) + rota_ref::norm(ref(rota::translation_part(v.value))) + R(1e-300);
        c.error("camera_position", "u (|eye| + |t|)",
                in_u<T>(max_diff(ref(rota::camera_position(v.value)), ref(eye)), tsize), 16.0L, in);
        c.error("camera_to_world", "u (|eye| + |t|)",
                in_u<T>(max_diff(ref(rota::translation_part(rota::camera_to_world(v.value))), ref(eye)), tsize), 16.0L,
                in);
        c.check(rota::camera_forward(v.value) == -rota::camera_back(v.value) &&
                    rota::camera_right(v.value).x == v.value(0, 0),
                "camera axes", in);
    });
}
const registrar look_at{"view.look_at",
                        "look_at, look_at_checked (both handedness), camera_position, camera_to_world, camera axes: up "
                        "nearly parallel (1e-16 .. 1e-6), eye == center, up = 0, coordinates 1e-30 .. max",
                        run_look_at<float>, run_look_at<double>};

// ---- projection.hpp --------------------------------------------------------------------------------------

template <class T>
rota::mat4<T> projection_of(int kind, int range, bool lh, T a, T b, T c, T d, T n, T f) {
    using namespace rota;
    const clip_depth depth =
        range == 0 ? clip_depth::minus_one_to_one : (range == 1 ? clip_depth::zero_to_one : clip_depth::one_to_zero);
    const handedness hand = lh ? handedness::left : handedness::right;
    switch (kind) {
        case 0:  // perspective (fovy, aspect, near, far)
            return perspective(a, b, n, f, depth, hand);
        case 1:
            return frustum(a, b, c, d, n, f, depth, hand);
        default:
            return ortho(a, b, c, d, n, f, depth, hand);
    }
}

template <class T>
void run_projection(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const int kind = static_cast<int>(i % 3), range = static_cast<int>((i / 3) % 3);
        const bool lh = (i / 9) % 2 == 1;
        const T fovy = to<T>(g.uniform(0.01, 3.1)), aspect = to<T>(g.log_uniform(0.1, 10));
        const T l = to<T>(g.uniform(-2, 0.5)), r = l + to<T>(g.log_uniform(1e-3, 4)), b = to<T>(g.uniform(-2, 0.5)),
                t = b + to<T>(g.log_uniform(1e-3, 4));
        const T n = to<T>(g.log_uniform(1e-4, 10));
        T f = n * to<T>(g.log_uniform(1.001, 1e6));
        if (i % 7 == 0 && kind != 2) f = std::numeric_limits<T>::infinity();
        const T a0 = kind == 0 ? fovy : l, a1 = kind == 0 ? aspect : r;
        const auto in = [&] {
            return std::string("projection kind ") + lit(kind) + " range " + lit(range) + (lh ? " lh: " : ": ") +
                   call("", a0, a1, b, t, n, f);
        };
        const rota::mat4<T> p = projection_of<T>(kind, range, lh, a0, a1, b, t, n, f);
        const rota_ref::handedness h = lh ? rota_ref::handedness::left : rota_ref::handedness::right;
        const rota_ref::m4<R> e = kind == 0 ? rota_ref::perspective(R(fovy), R(aspect), R(n), R(f), range_of(range), h)
                                  : kind == 1
                                      ? rota_ref::frustum(R(l), R(r), R(b), R(t), R(n), R(f), range_of(range), h)
                                      : rota_ref::ortho(R(l), R(r), R(b), R(t), R(n), R(f), range_of(range), h);
        // Each element within a few roundings of the formula (tan: 2 u; the quotients and
        // differences: 1 u each, up to 5 in a row): 8 u relative per element.
        c.finite(p, "projection", in);
        R worst = 0;
        for (std::size_t row = 0; row < 4; ++row)
            for (std::size_t col = 0; col < 4; ++col) worst = rota_ref::max(worst, rel_err(p(row, col), e(row, col)));
        c.error("perspective / frustum / ortho (all variants)", "u (relative, per element)", worst / u<T>, 8.0L, in);
        // Invalid parameters give the all-NaN matrix.
        const T bad = i % 4 == 0 ? T(0) : (i % 4 == 1 ? -n : std::numeric_limits<T>::quiet_NaN());
        const rota::mat4<T> pb =
            kind == 0 ? projection_of<T>(0, range, lh, g.coin() ? bad : fovy, g.coin() ? bad : aspect, b, t, bad, f)
                      : projection_of<T>(kind, range, lh, l, l, b, t, n, f);  // l == r
        c.nan_result(pb, "projection (invalid parameters)", in);
    });
}
const registrar projection{
    "view.projection",
    "perspective, frustum, ortho in every depth range and handedness (18 variants), infinite far "
    "planes; invalid parameters give all-NaN",
    run_projection<float>, run_projection<double>};

// ---- picking.hpp -----------------------------------------------------------------------------------------

template <class T>
void run_picking(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::vec3<T> eye = random_vector<T>(g, 10), center = random_vector<T>(g, 10);
        const rota::mat4<T> view = rota::look_at(eye, center, random_unit_vector<T>(g));
        const T n = to<T>(g.log_uniform(0.01, 1)), f = n * to<T>(g.log_uniform(10, 1e4));
        const bool ortho = i % 3 == 2;
        const rota::mat4<T> proj = ortho ? rota::ortho(T(-2), T(2), T(-1.5), T(1.5), n, f)
                                         : rota::perspective(to<T>(g.uniform(0.3, 2)), to<T>(g.uniform(0.5, 2)), n, f);
        rota::vec4<T> viewport{to<T>(g.uniform(0, 100)), to<T>(g.uniform(0, 100)), to<T>(g.uniform(100, 2000)),
                               to<T>(g.uniform(100, 2000))};
        // A point in front of the camera, between the planes.
        const rota::vec3<T> fwd = rota::camera_forward(view);
        const T depth = to<T>(g.uniform(static_cast<double>(n) * 2, static_cast<double>(f) / 2));
        const rota::vec3<T> obj = eye + fwd * depth + random_vector<T>(g, 0.2 * static_cast<double>(depth) * 0.2);
        const auto in = [&] { return call("rota::project", obj, view, proj, viewport); };
        // project vs the reference (gluProject): the matrix products and the divide, relative to the
        // window size: 32 u (1 + |obj| / depth), the window z to 64 u (f / n) (the depth's own
        // conditioning near the far plane).
        const rota::vec3<T> w = rota::project(obj, view, proj, viewport);
        const rota_ref::v3<R> wr = rota_ref::project(ref(obj), ref(view), ref(proj), ref(viewport));
        c.finite(w, "project", in);
        const R wsize = R(viewport.z) + R(viewport.w) + R(viewport.x) + R(viewport.y);
        // (the view-space coordinates, up to |obj| + |eye|, rounded to u of that, reach the window
        // scaled by 1 / depth (perspective) or 1 / 2 (the ortho box's half width here))
        const R cond = R(1) + (rota_ref::norm(ref(obj)) + rota_ref::norm(ref(eye))) / (ortho ? R(2) : R(depth));
        c.error("project", "u (window size) (1 + |obj| / depth)",
                rota_ref::max(rota_ref::abs(R(w.x) - wr.x), rota_ref::abs(R(w.y) - wr.y)) / (wsize * cond) / u<T>,
                32.0L, in);
        // unproject(project(p)) = p: inverse(proj * view) (kappa ~ f / n) times the window's rounding:
        // 64 u (f / n) (|obj| + depth).
        const rota::vec3<T> back = rota::unproject(w, view, proj, viewport);
        const R kappa = ortho ? R(f) : R(f) / R(n);
        c.error("unproject(project(p))", "u (f / n) (|obj| + depth)",
                max_diff(ref(back), ref(obj)) / (kappa * (rota_ref::norm(ref(obj)) + R(depth))) / u<T>, 64.0L, in);
        // pixel_to_ndc / ndc_to_pixel: inverses to 8 u of |pixel| + the viewport's size (three roundings
        // each way, on values no larger than that).
        const rota::vec2<T> px{to<T>(g.uniform(0, 2000)), to<T>(g.uniform(0, 2000))};
        const rota::vec2<T> rt = rota::ndc_to_pixel(viewport, rota::pixel_to_ndc(viewport, px));
        c.error("pixel_to_ndc / ndc_to_pixel", "u (|pixel| + viewport size)",
                rota_ref::max(rota_ref::abs(R(rt.x) - R(px.x)), rota_ref::abs(R(rt.y) - R(px.y))) /
                    (wsize + rota_ref::abs(R(px.x)) + rota_ref::abs(R(px.y))) / u<T>,
                8.0L, [&] { return call("rota::pixel_to_ndc", viewport, px); });
        // screen_ray: unit direction, into the scene; the point at the pixel's depth lies on it (the
        // ray's distance to unproject(pixel, depth) within 64 u (f / n) (|p| + depth)).
        const rota::ray<T> ray = rota::screen_ray(view, proj, viewport, px);
        const auto rin = [&] { return call("rota::screen_ray", view, proj, viewport, px); };
        c.finite(ray.direction, "screen_ray", rin);
        c.error("screen_ray", "u (| |d| - 1 |)", unit_error(ray.direction) / u<T>, 8.0L, rin);
        const rota::vec3<T> onray = rota::unproject(
            rota::vec3<T>{px.x, viewport.w - (px.y - viewport.y) + viewport.y, T(0.5)}, view, proj, viewport);
        const rota_ref::v3<R> d = ref(onray) - ref(ray.origin);
        const R dist = rota_ref::norm(rota_ref::cross(d, rota_ref::normalize(ref(ray.direction))));
        c.error("screen_ray", "u (f / n) (|p| + |d|) (distance to the pixel's points)",
                dist / (kappa * (rota_ref::norm(ref(onray)) + rota_ref::norm(d) + R(1))) / u<T>, 256.0L, rin);
        // drag_to_world: anchor + t projects to the anchor's pixel moved by the drag (16 u of the
        // window size, times the condition 1 + |anchor| / depth), in the anchor's view plane.
        const rota::vec2<T> from{to<T>(g.uniform(0, 1000)), to<T>(g.uniform(0, 1000))},
            to_px{to<T>(g.uniform(0, 1000)), to<T>(g.uniform(0, 1000))};
        const rota::vec3<T> t = rota::drag_to_world(view, proj, viewport, obj, from, to_px);
        const auto din = [&] { return call("rota::drag_to_world", view, proj, viewport, obj, from, to_px); };
        c.finite(t, "drag_to_world", din);
        const rota_ref::v3<R> w0 = rota_ref::project(ref(obj), ref(view), ref(proj), ref(viewport));
        const rota_ref::v3<R> w1 = rota_ref::project(ref(obj) + ref(t), ref(view), ref(proj), ref(viewport));
        const R moved = rota_ref::max(rota_ref::abs((w1.x - w0.x) - (R(to_px.x) - R(from.x))),
                                      rota_ref::abs((w1.y - w0.y) + (R(to_px.y) - R(from.y))));
        c.error("drag_to_world", "u (window size) (1 + |anchor| / depth)", moved / (wsize * cond) / u<T>, 64.0L, din);
        // Degenerate cameras: an empty viewport or a singular projection give all-NaN.
        const rota::vec4<T> empty{viewport.x, viewport.y, i % 2 ? T(0) : std::numeric_limits<T>::quiet_NaN(),
                                  viewport.w};
        c.nan_result(rota::project(obj, view, proj, empty), "project (empty viewport)", in);
        c.nan_result(rota::unproject(w, view, proj, empty), "unproject (empty viewport)", in);
        c.nan_result(rota::pixel_to_ndc(empty, px), "pixel_to_ndc (empty viewport)", in);
        c.nan_result(rota::drag_to_world(view, proj, empty, obj, from, to_px), "drag_to_world (empty viewport)", in);
        c.nan_result(rota::unproject(w, view, rota::mat4<T>::zero(), viewport), "unproject (singular projection)", in);
    });
}
const registrar picking{"view.picking",
                        "project, unproject, pixel_to_ndc, ndc_to_pixel, screen_ray, drag_to_world (perspective and "
                        "ortho); empty viewports and singular projections",
                        run_picking<float>, run_picking<double>};

}  // namespace
}  // namespace rota_verify
