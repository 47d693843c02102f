// SPDX-License-Identifier: MIT
// Tests of rota/view/picking.hpp against GLM (project*, unProject*) and long double recomputation:
// window and pixel coordinates, picking rays, exact drags, and every degenerate input (empty
// viewports, anchors in the eye plane or behind the camera).
#include <cmath>
#include <cstddef>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_projection.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <vector>

#include "support/reference.hpp"
#include "support/test.hpp"
#include "support/view_cases.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using LD = long double;
using rota_test::all_nan;
using rota_test::camera_input;
using rota_test::lens;
using rota_test::max_error;
using rota_test::orthonormality_error;
using rota_test::random_camera;
using rota_test::random_lens;

static_assert(pixel_to_ndc(vec4d{0, 0, 200, 100}, vec2d{0, 0}) == vec2d{-1, 1});
static_assert(ndc_to_pixel(vec4d{0, 0, 200, 100}, vec2d{1, -1}) == vec2d{200, 100});
static_assert(project(vec3d{0, 0, -2}, mat4d{}, frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0), vec4d{0, 0, 2, 2}).x == 1.0);
static_assert(drag_to_world(mat4d{}, ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0), vec4d{0, 0, 2, 2}, vec3d{0, 0, -2},
                            vec2d{0, 0}, vec2d{1, 1}) == vec3d{1, -1, 0});

// ---- project / unproject against GLM -------------------------------------------------------------------

namespace {

// A random scene: a look-at view and a projection (zo: depth [0, 1]) over a random viewport.
template <class T>
struct scene {
    mat4<T> view, proj;
    vec4<T> viewport;
    lens<T> lens_;
};
template <class T>
scene<T> random_scene(rng& g, bool zo) {
    const camera_input<T> c = random_camera<T>(g);
    const lens<T> p = random_lens<T>(g);
    const vec4<T> vp{g.uniform(T(-100), T(100)), g.uniform(T(-100), T(100)), g.uniform(T(100), T(4000)),
                     g.uniform(T(100), T(4000))};
    return {look_at(c.eye, c.center, c.up),
            perspective(p.fovy, p.aspect, p.n, p.f, zo ? clip_depth::zero_to_one : clip_depth::minus_one_to_one), vp,
            p};
}
// A random point inside the view frustum of `s`, at view depth in [near, far].
template <class T>
vec3<T> point_in_frustum(rng& g, const scene<T>& s) {
    const LD d = ld(s.lens_.n) + (ld(s.lens_.f) - ld(s.lens_.n)) * ld(g.uniform(0.0, 1.0));
    const LD th = std::tan(ld(s.lens_.fovy) / 2);
    const vec3<LD> v{ld(g.uniform(T(-1), T(1))) * th * ld(s.lens_.aspect) * d, ld(g.uniform(T(-1), T(1))) * th * d, -d};
    return cast<T>(transform_point(inverse(cast<LD>(s.view)), v));
}

// Exact window coordinates of p (long double, same T inputs) and a first-order bound on any
// evaluation in T of clip = P (M (p, 1)) (two 4-term products: gamma_8 |P| |M| |p|), the division
// by w and the viewport map (gamma_3 each).
template <class T>
struct projected {
    vec3<LD> win, bound;
};
template <class T>
projected<T> project_exact(const vec3<T>& p, const mat4<T>& m, const mat4<T>& proj, const vec4<T>& vp, bool zo) {
    const vec4<LD> p4 = to_vec4(cast<LD>(p), 1.0L);
    const vec4<LD> c = cast<LD>(proj) * (cast<LD>(m) * p4);
    const vec4<LD> dc = gamma<T>(8) * (rota_test::abs_ld(proj) * (rota_test::abs_ld(m) * abs(p4)));
    const vec4<LD> ndc = c / c.w;
    const auto dndc = [&](LD x, LD dx) {
        return (dx + std::fabs(x) * dc.w) / std::fabs(c.w) + rota_test::unit_roundoff<T> * std::fabs(x);
    };
    const vec4<LD> v = cast<LD>(vp);
    projected<T> r;
    r.win = {(ndc.x / 2 + 0.5L) * v.z + v.x, (ndc.y / 2 + 0.5L) * v.w + v.y, zo ? ndc.z : ndc.z / 2 + 0.5L};
    r.bound = {dndc(ndc.x, dc.x) * v.z / 2 + gamma<T>(3) * (std::fabs(ndc.x / 2 + 0.5L) * v.z + std::fabs(r.win.x)),
               dndc(ndc.y, dc.y) * v.w / 2 + gamma<T>(3) * (std::fabs(ndc.y / 2 + 0.5L) * v.w + std::fabs(r.win.y)),
               zo ? dndc(ndc.z, dc.z) : dndc(ndc.z, dc.z) / 2 + gamma<T>(2) * (std::fabs(ndc.z) / 2 + 0.5L)};
    return r;
}

// Exact unprojection of win (long double, same T inputs) and a first-order bound for computing it
// in T by inverse(P M) (rota and GLM): the product P M (gamma_4 |P| |M|) propagated through the
// inverse, the cofactor inverse itself (every cofactor and the determinant within gamma_12 of
// their permanents, reference.hpp), the NDC of the window point (gamma_3) and the final product
// (gamma_4); then the division by w, which is where the far plane's conditioning shows: y.w -> 0.
template <class T>
struct unprojected {
    vec3<LD> point, bound;
    mat3<LD> jacobian;  // d point / d win
};
template <class T>
unprojected<T> unproject_exact(const vec3<T>& win, const mat4<T>& m, const mat4<T>& proj, const vec4<T>& vp, bool zo) {
    const vec4<LD> v = cast<LD>(vp);
    const LD cx = 2 * (ld(win.x) - v.x) / v.z - 1, cy = 2 * (ld(win.y) - v.y) / v.w - 1;
    const LD cz = zo ? ld(win.z) : 2 * ld(win.z) - 1;
    const vec4<LD> c{cx, cy, cz, 1};
    const vec4<LD> dc{gamma<T>(3) * (std::fabs(cx) + 1), gamma<T>(3) * (std::fabs(cy) + 1),
                      zo ? 0.0L : gamma<T>(1) * (std::fabs(cz) + 1), 0};
    const mat4<LD> a = cast<LD>(proj) * cast<LD>(m);
    const rota_test::inverse_ld<4> exact = rota_test::invert_ld(rota_test::to_ld(a));
    mat4<LD> inv{}, inv_err{};
    const mat4<LD> s = rota_test::abs_ld(proj) * rota_test::abs_ld(m);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            inv(i, j) = exact.inverse[i][j];
            inv_err(i, j) = gamma<T>(12) *
                            (exact.adjugate_scale[i][j] + std::fabs(exact.inverse[i][j]) * exact.det_scale) /
                            std::fabs(exact.det);
        }
    const mat4<LD> abs_inv = rota_test::abs_ld(inv);
    inv_err = inv_err + gamma<T>(4) * (abs_inv * s * abs_inv);
    const vec4<LD> y = inv * c;
    const vec4<LD> dy = inv_err * abs(c) + abs_inv * dc + gamma<T>(4) * (abs_inv * abs(c));
    unprojected<T> r;
    r.point = xyz(y) / y.w;
    for (std::size_t i = 0; i < 3; ++i)
        r.bound[i] = (dy[i] + std::fabs(r.point[i]) * dy.w) / std::fabs(y.w) +
                     rota_test::unit_roundoff<T> * std::fabs(r.point[i]);
    const LD scale[3] = {2 / v.z, 2 / v.w, zo ? 1.0L : 2.0L};
    for (std::size_t j = 0; j < 3; ++j) {
        const vec4<LD> dyj = inv.col[j] * scale[j];
        for (std::size_t i = 0; i < 3; ++i) r.jacobian(i, j) = (dyj[i] - r.point[i] * dyj.w) / y.w;
    }
    return r;
}

}  // namespace

TEST_CASE_TEMPLATE("project matches glm::projectNO / projectZO (clip_depth::zero_to_one) on 10^4 random points", T,
                   float, double) {
    rng g(0xca7);
    for (int i = 0; i < 10000; ++i) {
        for (const bool zo : {false, true}) {
            const scene<T> s = random_scene<T>(g, zo);
            const vec3<T> p = point_in_frustum(g, s);
            const vec3<T> ours =
                project(p, s.view, s.proj, s.viewport, zo ? clip_depth::zero_to_one : clip_depth::minus_one_to_one);
            const vec3<T> gl =
                from_glm(zo ? glm::projectZO(to_glm(p), to_glm(s.view), to_glm(s.proj), to_glm(s.viewport))
                            : glm::projectNO(to_glm(p), to_glm(s.view), to_glm(s.proj), to_glm(s.viewport)));
            const projected<T> ex = project_exact(p, s.view, s.proj, s.viewport, zo);
            for (std::size_t k = 0; k < 3; ++k) {
                CHECK(rota_test::abs_diff(ours[k], ex.win[k]) <= ex.bound[k]);
                CHECK(rota_test::abs_diff(gl[k], ex.win[k]) <= ex.bound[k]);
            }
            CHECK(ours.z >= T(0));
            CHECK(ours.z <= T(1));
        }
    }
}

TEST_CASE_TEMPLATE(
    "unproject matches glm::unProjectNO / unProjectZO (clip_depth::zero_to_one) on 10^4 random window points", T, float,
    double) {
    rng g(0xca8);
    LD worst_ratio = 0;
    for (int i = 0; i < 10000; ++i) {
        for (const bool zo : {false, true}) {
            const scene<T> s = random_scene<T>(g, zo);
            // Anywhere in the viewport, at any depth, including within 1e-4 of the far plane.
            const T z = i % 4 == 0 ? T(1) - g.uniform(T(0), T(1e-4)) : g.uniform(T(0), T(1));
            const vec3<T> win{s.viewport.x + g.uniform(T(0), T(1)) * s.viewport.z,
                              s.viewport.y + g.uniform(T(0), T(1)) * s.viewport.w, z};
            const vec3<T> ours =
                unproject(win, s.view, s.proj, s.viewport, zo ? clip_depth::zero_to_one : clip_depth::minus_one_to_one);
            const vec3<T> gl =
                from_glm(zo ? glm::unProjectZO(to_glm(win), to_glm(s.view), to_glm(s.proj), to_glm(s.viewport))
                            : glm::unProjectNO(to_glm(win), to_glm(s.view), to_glm(s.proj), to_glm(s.viewport)));
            const unprojected<T> ex = unproject_exact(win, s.view, s.proj, s.viewport, zo);
            for (std::size_t k = 0; k < 3; ++k) {
                CHECK(rota_test::abs_diff(ours[k], ex.point[k]) <= ex.bound[k]);
                CHECK(rota_test::abs_diff(gl[k], ex.point[k]) <= ex.bound[k]);
                worst_ratio = std::fmax(worst_ratio, rota_test::abs_diff(ours[k], ex.point[k]) / ex.bound[k]);
            }
        }
    }
    MESSAGE("unproject: worst error / bound = " << static_cast<double>(worst_ratio));
}

TEST_CASE_TEMPLATE("unproject(project(p)) = p for both depth ranges, within the conditioning of the depth", T, float,
                   double) {
    rng g(0xca9);
    for (int i = 0; i < 10000; ++i) {
        for (const bool zo : {false, true}) {
            const scene<T> s = random_scene<T>(g, zo);
            const vec3<T> p = point_in_frustum(g, s);
            const vec3<T> win =
                project(p, s.view, s.proj, s.viewport, zo ? clip_depth::zero_to_one : clip_depth::minus_one_to_one);
            const vec3<T> back =
                unproject(win, s.view, s.proj, s.viewport, zo ? clip_depth::zero_to_one : clip_depth::minus_one_to_one);
            // The window point is off by at most project's bound; unproject maps that error through
            // its Jacobian, and adds its own.
            const projected<T> pe = project_exact(p, s.view, s.proj, s.viewport, zo);
            const unprojected<T> ue = unproject_exact(win, s.view, s.proj, s.viewport, zo);
            const vec4<LD> propagated = rota_test::abs_ld(to_mat4(ue.jacobian)) * to_vec4(pe.bound, 0.0L);
            for (std::size_t k = 0; k < 3; ++k)
                CHECK(rota_test::abs_diff(back[k], p[k]) <= propagated[k] + ue.bound[k]);
        }
    }
}

// ---- pixels, rays and drags -----------------------------------------------------------------------------

TEST_CASE_TEMPLATE("pixel_to_ndc and ndc_to_pixel: y down, corners, round trip, zero-size viewport", T,
                   ROTA_TEST_SCALARS) {
    const vec4<T> vp{10, 20, 640, 480};
    CHECK(pixel_to_ndc(vp, vec2<T>{10, 20}) == vec2<T>{-1, 1});    // top-left
    CHECK(pixel_to_ndc(vp, vec2<T>{650, 500}) == vec2<T>{1, -1});  // bottom-right
    CHECK(pixel_to_ndc(vp, vec2<T>{330, 260}) == vec2<T>{0, 0});   // centre
    CHECK(pixel_to_ndc(vp, vec2<T>{330, 30}).y > T(0));            // upper half: NDC y > 0
    CHECK(ndc_to_pixel(vp, vec2<T>{-1, 1}) == vec2<T>{10, 20});
    CHECK(ndc_to_pixel(vp, vec2<T>{1, -1}) == vec2<T>{650, 500});
    rng g(0xcaa);
    for (int i = 0; i < 10000; ++i) {
        const vec4<T> v{g.uniform(T(-50), T(50)), g.uniform(T(-50), T(50)), g.uniform(T(1), T(5000)),
                        g.uniform(T(1), T(5000))};
        const vec2<T> px{v.x + g.uniform(T(-0.5), T(1.5)) * v.z, v.y + g.uniform(T(-0.5), T(1.5)) * v.w};
        const vec2<T> back = ndc_to_pixel(v, pixel_to_ndc(v, px));
        // 4 roundings each way, relative to the magnitudes involved (|x| + |w|).
        CHECK(rota_test::abs_diff(back.x, px.x) <= gamma<T>(8) * (std::fabs(ld(px.x)) + std::fabs(ld(v.x)) + ld(v.z)));
        CHECK(rota_test::abs_diff(back.y, px.y) <= gamma<T>(8) * (std::fabs(ld(px.y)) + std::fabs(ld(v.y)) + ld(v.w)));
    }
    // An empty viewport has no coordinates: NaN both ways (the bad-input policy).
    CHECK(all_nan(pixel_to_ndc(vec4<T>{0, 0, 0, 480}, vec2<T>{1, 1})));
    CHECK(all_nan(pixel_to_ndc(vec4<T>{0, 0, 640, 0}, vec2<T>{1, 1})));
    CHECK(all_nan(ndc_to_pixel(vec4<T>{5, 6, 0, 0}, vec2<T>{T(0.5), T(0.5)})));
    CHECK(all_nan(ndc_to_pixel(vec4<T>{5, 6, 10, std::numeric_limits<T>::quiet_NaN()}, vec2<T>{T(0.5), T(0.5)})));
    const mat4<T> p = perspective(T(1), T(1), T(0.1), T(10));
    CHECK(all_nan(unproject(vec3<T>{1, 1, T(0.5)}, mat4<T>{}, p, vec4<T>{0, 0, 0, 0})));
    CHECK(all_nan(unproject(vec3<T>{1, 1, T(0.5)}, mat4<T>{}, p, vec4<T>{0, 0, 100, 0}, clip_depth::zero_to_one)));
    CHECK(all_nan(project(vec3<T>{0, 0, -1}, mat4<T>{}, p, vec4<T>{7, 8, 0, 0})));
    CHECK(all_nan(project(vec3<T>{0, 0, -1}, mat4<T>{}, p, vec4<T>{7, 8, 10, 0}, clip_depth::zero_to_one)));
    CHECK(all_nan(screen_ray(mat4<T>{}, p, vec4<T>{0, 0, 0, 0}, vec2<T>{0, 0}).direction));
    CHECK(all_nan(drag_to_world(mat4<T>{}, p, vec4<T>{0, 0, 100, 0}, vec3<T>{0, 0, -1}, vec2<T>{0, 0}, vec2<T>{1, 1})));
}

namespace {
// The projections screen_ray and drag_to_world are tested with, each with the NDC depth of its
// near plane and of a far point (for an infinite far plane: the depth of view distance 100 near).
enum class kind { perspective, parallel };
template <class T>
struct projection_case {
    mat4<T> proj;
    LD near_ndc, far_ndc;
    kind k;
    bool lh;
};
template <class T>
std::vector<projection_case<T>> projection_cases(rng& g) {
    const lens<T> p = random_lens<T>(g);
    const T l = g.uniform(T(-2), T(0.5)), r = l + g.uniform(T(0.2), T(3));
    const T b = g.uniform(T(-2), T(0.5)), t = b + g.uniform(T(0.2), T(3));
    const T half = g.uniform(T(0.5), T(20));
    // NDC depth of view distance 100 near under an infinite far plane: [-1, 1]: 1 - 2/100,
    // [0, 1]: 1 - 1/100, reversed: 1/100.
    return {
        {perspective(p.fovy, p.aspect, p.n, p.f), -1, 1, kind::perspective, false},
        {perspective(p.fovy, p.aspect, p.n, p.f, clip_depth::zero_to_one), 0, 1, kind::perspective, false},
        {perspective(p.fovy, p.aspect, p.n, p.f, clip_depth::one_to_zero), 1, 0, kind::perspective, false},
        {infinite_perspective(p.fovy, p.aspect, p.n), -1, 0.98L, kind::perspective, false},
        {infinite_perspective(p.fovy, p.aspect, p.n, clip_depth::zero_to_one), 0, 0.99L, kind::perspective, false},
        {infinite_perspective(p.fovy, p.aspect, p.n, clip_depth::one_to_zero), 1, 0.01L, kind::perspective, false},
        {frustum(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), -1, 1, kind::perspective, false},
        {ortho(-half * p.aspect, half * p.aspect, -half, half, p.n, p.f), -1, 1, kind::parallel, false},
        {ortho(l * half, r * half, b * half, t * half, p.n, p.f, clip_depth::zero_to_one), 0, 1, kind::parallel, false},
        {ortho(-half, half, -half, half, p.n, p.f, clip_depth::one_to_zero), 1, 0, kind::parallel, false},
        {perspective(p.fovy, p.aspect, p.n, p.f, clip_depth::zero_to_one, handedness::left), 0, 1, kind::perspective,
         true},
        {infinite_perspective(p.fovy, p.aspect, p.n, clip_depth::one_to_zero, handedness::left), 1, 0.01L,
         kind::perspective, true},
        {ortho(-half, half, -half * p.aspect, half * p.aspect, p.n, p.f, clip_depth::minus_one_to_one,
               handedness::left),
         -1, 1, kind::parallel, true},
    };
}
// The exact world point of NDC (x, y, z) under view V and projection P (long double, general inverses).
template <class T>
vec3<LD> world_of_ndc(const mat4<T>& view, const mat4<T>& proj, const vec2<LD>& ndc, LD z) {
    const vec4<LD> v = inverse(cast<LD>(proj)) * vec4<LD>{ndc.x, ndc.y, z, 1};
    return transform_point(inverse(cast<LD>(view)), xyz(v) / v.w);
}
// Exact pixel position (y down) of a world point.
template <class T>
vec2<LD> pixel_of(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& vp, const vec3<LD>& x) {
    const vec4<LD> c = cast<LD>(proj) * (cast<LD>(view) * to_vec4(x, 1.0L));
    return ndc_to_pixel(cast<LD>(vp), vec2<LD>{c.x / c.w, c.y / c.w});
}
}  // namespace

// The references below are long double computations of the same size as the function's own: they
// are only a reference for float and double.
TEST_CASE_TEMPLATE("screen_ray contains the pixel's points at the near and far planes, for every projection", T, float,
                   double) {
    rng g(0xcab);
    LD worst = 0;
    bool origin_reported = false;  // the first failing case of the eye check only
    for (int i = 0; i < 1000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const vec4<T> vp{g.uniform(T(-50), T(50)), g.uniform(T(-50), T(50)), g.uniform(T(100), T(4000)),
                         g.uniform(T(100), T(4000))};
        const vec2<T> px{vp.x + g.uniform(T(0), T(1)) * vp.z, vp.y + g.uniform(T(0), T(1)) * vp.w};
        const vec2<LD> ndc = pixel_to_ndc(cast<LD>(vp), cast<LD>(px));
        for (const projection_case<T>& pc : projection_cases<T>(g)) {
            const mat4<T> view = look_at(c.eye, c.center, c.up, pc.lh ? handedness::left : handedness::right);
            const ray<T> r = screen_ray(view, pc.proj, vp, px, pc.lh ? handedness::left : handedness::right);
            CHECK(std::fabs(ld(length(r.direction)) - 1) <= gamma<T>(8));
            // Into the scene: along the camera's viewing direction.
            CHECK(dot(r.direction, pc.lh ? camera_back(view) : camera_forward(view)) > T(0));
            const vec3<LD> o = cast<LD>(r.origin), d = normalize(cast<LD>(r.direction));
            // Error budget (first order): the origin is off by the view's non-orthonormality times
            // |t| plus a few roundings; the direction by the rounding of the pixel's NDC (gamma_3 (|ndc|
            // + 1) <= 3 gamma_4, scaled by the half-extents 1 / P00, 1 / P11), of proj^-1 and of the
            // products (gamma_24), and by the non-orthonormality of the view.
            const LD rigid = orthonormality_error(view);
            const LD t_view = length(xyz(cast<LD>(view).col[3]));
            const LD spread = 3 * gamma<T>(4) * (1 / std::fabs(ld(pc.proj(0, 0))) + 1 / std::fabs(ld(pc.proj(1, 1))));
            const vec3<LD> o_view = transform_point(cast<LD>(view), o);
            const LD origin_error = pc.k == kind::perspective
                                        ? (2 * rigid + gamma<T>(8)) * 2 * t_view
                                        : (2 * rigid + gamma<T>(16)) * 2 * (t_view + length(o_view)) + spread;
            const LD direction_error = pc.k == kind::perspective ? spread + gamma<T>(24) + rigid : gamma<T>(16) + rigid;
            for (const LD z : {pc.near_ndc, pc.far_ndc}) {
                const vec3<LD> x = world_of_ndc(view, pc.proj, ndc, z);
                const vec3<LD> rel = x - o;
                const LD along = dot(rel, d);
                const LD off_line = length(rel - along * d);
                const LD bound = origin_error + length(rel) * direction_error;
                CHECK(off_line <= bound);
                worst = std::fmax(worst, off_line / bound);
                CHECK(along >= -bound);  // in front of the origin
            }
            if (pc.k == kind::perspective) {
                // Rays from the eye: -R^T t both ways, bit for bit unless contracted; then each side a dot of
                // a unit column with t within gamma_3 |t|, the centre of projection 0 to rounding: k = 2
                // gamma_3, scale = |t| + 1.
                if (!origin_reported && !rota_test::same_unless_contracted(r.origin, camera_position(view),
                                                                           2 * gamma<T>(3) * (t_view + 1))) {
                    CHECK(r.origin == camera_position(view));
                    origin_reported = true;
                }
            } else {
                // Parallel rays: start in the camera's plane, run along the viewing direction.
                CHECK(std::fabs(o_view.z) <= origin_error);
                CHECK(length(d - cast<LD>(pc.lh ? camera_back(view) : camera_forward(view))) <=
                      direction_error + gamma<T>(8));
            }
        }
    }
    MESSAGE("screen_ray: worst distance / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("drag_to_world moves the anchor's projection by exactly the pixel delta, in the screen plane", T,
                   float, double) {
    rng g(0xcac);
    LD worst = 0, max_pixel_error = 0;
    for (int i = 0; i < 1000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const vec4<T> vp{g.uniform(T(-50), T(50)), g.uniform(T(-50), T(50)), g.uniform(T(100), T(4000)),
                         g.uniform(T(100), T(4000))};
        const vec2<T> from{vp.x + g.uniform(T(0), T(1)) * vp.z, vp.y + g.uniform(T(0), T(1)) * vp.w};
        const vec2<T> to{vp.x + g.uniform(T(0), T(1)) * vp.z, vp.y + g.uniform(T(0), T(1)) * vp.w};
        const vec2<LD> delta = cast<LD>(to) - cast<LD>(from);
        for (const projection_case<T>& pc : projection_cases<T>(g)) {
            const mat4<T> view = look_at(c.eye, c.center, c.up, pc.lh ? handedness::left : handedness::right);
            // An anchor on the pixel line of a random pixel, between the near plane and the far point.
            const vec2<LD> ndc{ld(g.uniform(T(-1), T(1))), ld(g.uniform(T(-1), T(1)))};
            const LD z = pc.near_ndc + (pc.far_ndc - pc.near_ndc) * ld(g.uniform(T(0), T(1)));
            const vec3<T> anchor = cast<T>(world_of_ndc(view, pc.proj, ndc, z));
            const vec3<T> t = drag_to_world(view, pc.proj, vp, anchor, from, to);
            // In the plane parallel to the screen: t_view.z = 0 exactly, so only R R^T - I shows.
            const LD rigid = orthonormality_error(view);
            const vec3<LD> tl = cast<LD>(t);
            CHECK(std::fabs(dot(tl, cast<LD>(camera_back(view)))) <= (gamma<T>(8) + 2 * rigid) * length(tl));
            // The measured pixel motion of anchor + t (exact, long double) against the mouse's.
            // t carries the relative error of the anchor's clip w (gamma_8 |P||V||anchor| / |w|), of the
            // 2x2 solve and NDC delta (gamma_16) and of the rigid rotation back to world (rigid): the
            // pixel error is that times the pixel Jacobian at the anchor.
            const vec3<LD> a = cast<LD>(anchor);
            const vec2<LD> moved = pixel_of(view, pc.proj, vp, a + tl) - pixel_of(view, pc.proj, vp, a);
            const vec4<LD> clip = cast<LD>(pc.proj) * (cast<LD>(view) * to_vec4(a, 1.0L));
            const vec4<LD> clip_scale = rota_test::abs_ld(pc.proj) * (rota_test::abs_ld(view) * to_vec4(abs(a), 1.0L));
            const LD rel_t = gamma<T>(8) * clip_scale.w / std::fabs(clip.w) + gamma<T>(16) + 2 * rigid;
            // Jacobian of the pixel position: d pixel / d x = (vp / 2) (P V)_xy - ndc (P V)_w) / w.
            const mat4<LD> pv = cast<LD>(pc.proj) * cast<LD>(view);
            LD jac = 0;
            for (std::size_t k = 0; k < 3; ++k) {
                const LD jx = (pv(0, k) - clip.x / clip.w * pv(3, k)) / clip.w * ld(vp.z) / 2;
                const LD jy = (pv(1, k) - clip.y / clip.w * pv(3, k)) / clip.w * ld(vp.w) / 2;
                jac += jx * jx + jy * jy;
            }
            const LD bound = std::sqrt(jac) * rel_t * length(tl) + gamma<T>(4) * length(delta);
            CHECK(length(moved - delta) <= bound);
            worst = std::fmax(worst, length(moved - delta) / bound);
            max_pixel_error = std::fmax(max_pixel_error, length(moved - delta));
            if (pc.k == kind::perspective && pc.proj(0, 2) == T(0)) {
                // OrbitControls' closed form: the vertical motion is 2 d tan(fovy / 2) |dy| / vh at view
                // depth d, whatever the aspect.
                const LD tan_half = 1 / ld(pc.proj(1, 1));
                const LD along_y = std::fabs(delta.y) * 2 * std::fabs(clip.w) * tan_half / ld(vp.w);
                CHECK(rota_test::abs_diff(std::fabs(dot(tl, cast<LD>(camera_up(view)))), along_y) <=
                      (rel_t + gamma<T>(8)) * along_y + (2 * rigid + gamma<T>(4)) * length(tl));
            }
            // No motion, no displacement.
            CHECK(drag_to_world(view, pc.proj, vp, anchor, from, from) == vec3<T>{});
        }
    }
    MESSAGE("drag_to_world: worst error / bound = " << static_cast<double>(worst) << ", max pixel error "
                                                    << static_cast<double>(max_pixel_error));
}

TEST_CASE_TEMPLATE("drag_to_world is exact for a general projective matrix too (the homography path)", T, float,
                   double) {
    rng g(0xcad);
    LD worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const mat4<T> view = look_at(c.eye, c.center, c.up);
        const lens<T> p = random_lens<T>(g);
        // A projection whose clip w depends on view y: a perspective of a tilted camera.
        const mat4<T> proj =
            perspective(p.fovy, p.aspect, p.n, p.f) * to_mat4(rota_test::rx(g.uniform(T(-0.3), T(0.3))));
        REQUIRE(proj(3, 1) != T(0));
        const vec4<T> vp{0, 0, g.uniform(T(100), T(4000)), g.uniform(T(100), T(4000))};
        const vec2<T> from{g.uniform(T(0), vp.z), g.uniform(T(0), vp.w)},
            to{g.uniform(T(0), vp.z), g.uniform(T(0), vp.w)};
        const vec3<T> anchor = cast<T>(world_of_ndc(view, proj, vec2<LD>{ld(g.uniform(T(-0.5), T(0.5))), 0}, 0.5L));
        const vec3<T> t = drag_to_world(view, proj, vp, anchor, from, to);
        const vec3<LD> a = cast<LD>(anchor), tl = cast<LD>(t);
        const vec2<LD> moved = pixel_of(view, proj, vp, a + tl) - pixel_of(view, proj, vp, a);
        const vec2<LD> delta = cast<LD>(to) - cast<LD>(from);
        // Through the homography H of the plane the target is found absolutely, not relative to |t|.
        // Error sources, in pixels: (a) the anchor's own NDC (clip = P V anchor: gamma_8 of |P||V||anchor|,
        // divided by w) and the target NDC sum, which the inverse homography maps back to the plane
        // and the projection forward again one to one: (vp / 2) |d ndc|; (b) the plane point from H^-1
        // (adjugate and product, gamma_16 relative, amplified by cond_inf(H)) and the subtraction of the
        // anchor (gamma_2), times the pixel Jacobian; (c) the rotation back to world (gamma_3 and the
        // view's non-orthonormality) on |t|.
        const vec3<LD> a_view = transform_point(cast<LD>(view), a);
        const mat4<LD> pl = cast<LD>(proj);
        const mat3<LD> h = mat3<LD>::from_rows({pl(0, 0), pl(0, 1), pl(0, 2) * a_view.z + pl(0, 3)},
                                               {pl(1, 0), pl(1, 1), pl(1, 2) * a_view.z + pl(1, 3)},
                                               {pl(3, 0), pl(3, 1), pl(3, 2) * a_view.z + pl(3, 3)});
        const auto norm_inf = [](const mat3<LD>& m) {
            LD n = 0;
            for (std::size_t r = 0; r < 3; ++r)
                n = std::fmax(n, std::fabs(m(r, 0)) + std::fabs(m(r, 1)) + std::fabs(m(r, 2)));
            return n;
        };
        const LD cond = norm_inf(h) * norm_inf(inverse(h));
        const vec4<LD> clip = pl * to_vec4(a_view, 1.0L);
        const vec4<LD> clip_scale = rota_test::abs_ld(proj) * (rota_test::abs_ld(view) * to_vec4(abs(a), 1.0L));
        const vec2<LD> ndc{clip.x / clip.w, clip.y / clip.w};
        const vec2<LD> dn{2 * delta.x / ld(vp.z), 2 * delta.y / ld(vp.w)};
        const LD ndc_error = gamma<T>(8) *
                                 (clip_scale.x + clip_scale.y + (std::fabs(ndc.x) + std::fabs(ndc.y)) * clip_scale.w) /
                                 std::fabs(clip.w) +
                             gamma<T>(2) * (std::fabs(ndc.x) + std::fabs(ndc.y) + std::fabs(dn.x) + std::fabs(dn.y));
        LD jac = 0;  // the pixel Jacobian with respect to the view-space point (Frobenius)
        for (std::size_t k = 0; k < 3; ++k) {
            const LD jx = (pl(0, k) - ndc.x * pl(3, k)) / clip.w * ld(vp.z) / 2;
            const LD jy = (pl(1, k) - ndc.y * pl(3, k)) / clip.w * ld(vp.w) / 2;
            jac += jx * jx + jy * jy;
        }
        const LD plane = length(a_view) + length(tl);
        const LD bound = ndc_error * std::fmax(ld(vp.z), ld(vp.w)) / 2 +
                         std::sqrt(jac) * ((gamma<T>(16) * cond + gamma<T>(2)) * plane +
                                           (gamma<T>(3) + 2 * orthonormality_error(view)) * length(tl));
        CHECK(length(moved - delta) <= bound);
        worst = std::fmax(worst, length(moved - delta) / bound);
        CHECK(std::fabs(dot(tl, cast<LD>(camera_back(view)))) <=
              (gamma<T>(8) + 2 * orthonormality_error(view)) * length(tl));
    }
    MESSAGE("drag_to_world (homography): worst error / bound = " << static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("drag_to_world degenerate anchors: in the eye plane, behind the camera", T, ROTA_TEST_SCALARS) {
    const mat4<T> view{};
    const mat4<T> proj = perspective(T(1), T(1), T(0.1), T(100));
    const vec4<T> vp{0, 0, 100, 100};
    const vec2<T> from{10, 10}, to{30, 50};
    // In the eye's plane (clip w = 0): a pixel delta is no motion at all.
    CHECK(drag_to_world(view, proj, vp, vec3<T>{1, 2, 0}, from, to) == vec3<T>{});
    // Behind the camera: the formula's mirrored motion.
    const vec3<T> front = drag_to_world(view, proj, vp, vec3<T>{0, 0, -2}, from, to);
    CHECK(drag_to_world(view, proj, vp, vec3<T>{0, 0, 2}, from, to) == -front);
    // A singular projection (zero box) gives NaN; so does NaN input.
    CHECK(all_nan(drag_to_world(view, mat4<T>::zero(), vp, vec3<T>{0, 0, -2}, from, to)));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(drag_to_world(view, proj, vp, vec3<T>{nan, 0, -2}, from, to)));
    CHECK(!is_finite(screen_ray(view, mat4<T>::zero(), vp, from).direction));
    CHECK(!is_finite(screen_ray(view, proj, vp, vec2<T>{nan, 1}).direction));
    // Points at infinite depth have no finite unprojection; the ray still exists.
    const mat4<T> inf_rev = infinite_perspective(T(1), T(1), T(0.1), clip_depth::one_to_zero);
    CHECK(!is_finite(unproject(vec3<T>{50, 50, 0}, view, inf_rev, vp, clip_depth::one_to_zero)));
    CHECK(is_finite(screen_ray(view, inf_rev, vp, vec2<T>{50, 50}).direction));
    CHECK(approx_equal(screen_ray(view, inf_rev, vp, vec2<T>{50, 50}).direction, vec3<T>{0, 0, -1}, T(4) * epsilon<T>));
    // project of a point behind the eye: mirrored, as GLM.
    const vec3<T> behind = project(vec3<T>{1, 0, 2}, view, proj, vp);
    CHECK(behind.x < T(50));
}
