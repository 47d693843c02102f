// SPDX-License-Identifier: MIT
// Tests of rota/view/projection.hpp against GLM (perspective*, infinitePerspective*, frustum*, ortho*)
// and long double recomputation, for every clip-space convention (clip_depth x handedness), the
// defaulted arguments, and the degenerate parameters.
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
#include <utility>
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

static_assert(ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)(2, 2) == -1.0);
static_assert(ortho(-2.0, 2.0, -1.0, 1.0, 0.0, 4.0, clip_depth::zero_to_one)(2, 3) == 0.0);
static_assert(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)(3, 2) == -1.0);
static_assert(flip_clip_y(mat4d{})(1, 1) == -1.0);

namespace {
// Entry-wise relative comparison: |a - b| <= tol |b| for every element (exact zeros must match).
template <class A, class B>
bool rel_close(const mat4<A>& a, const mat4<B>& b, LD tol) {
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r)
            if (rota_test::abs_diff(a(r, c), b(r, c)) > tol * std::fabs(ld(b(r, c)))) return false;
    return true;
}
}  // namespace

// ---- projections against GLM ------------------------------------------------------------------------

namespace {
// Every convention: 3 depth ranges x 2 handednesses.
constexpr clip_depth depths[3] = {clip_depth::minus_one_to_one, clip_depth::zero_to_one, clip_depth::one_to_zero};
constexpr handedness hands[2] = {handedness::right, handedness::left};
const char* name_of(clip_depth d, handedness h) {
    static const char* const names[3][2] = {{"minus_one_to_one, right", "minus_one_to_one, left"},
                                            {"zero_to_one, right", "zero_to_one, left"},
                                            {"one_to_zero, right", "one_to_zero, left"}};
    return names[static_cast<int>(d)][h == handedness::left ? 1 : 0];
}

// The exact (long double) entries of a symmetric perspective from the same T parameters.
template <class T>
mat4<LD> perspective_exact(const lens<T>& p, clip_depth depth, handedness hand, bool infinite) {
    const LD t = std::tan(ld(p.fovy) / 2), n = ld(p.n), f = ld(p.f);
    const bool lh = hand == handedness::left;
    LD a = 0, b = 0;
    if (depth == clip_depth::minus_one_to_one) {
        a = infinite ? -1 : -(f + n) / (f - n);
        b = infinite ? -2 * n : -2 * f * n / (f - n);
    } else if (depth == clip_depth::zero_to_one) {
        a = infinite ? -1 : f / (n - f);
        b = infinite ? -n : -f * n / (f - n);
    } else {
        a = infinite ? 0 : n / (f - n);
        b = infinite ? n : f * n / (f - n);
    }
    if (lh) a = -a;
    return mat4<LD>::from_rows({1 / (ld(p.aspect) * t), 0, 0, 0}, {0, 1 / t, 0, 0}, {0, 0, a, b},
                               {0, 0, lh ? 1.0L : -1.0L, 0});
}

// GLM's matrix of the same convention: glm::perspective{RH,LH}_{NO,ZO}; GLM has no reverse-Z
// builder, its users swap near and far in the [0, 1] one (glm#298), which is what one_to_zero is.
template <class T>
glm::mat<4, 4, T> glm_perspective(const lens<T>& p, clip_depth d, handedness h) {
    const bool lh = h == handedness::left, rev = d == clip_depth::one_to_zero;
    const T n = rev ? p.f : p.n, f = rev ? p.n : p.f;
    if (d == clip_depth::minus_one_to_one)
        return lh ? glm::perspectiveLH_NO(p.fovy, p.aspect, n, f) : glm::perspectiveRH_NO(p.fovy, p.aspect, n, f);
    return lh ? glm::perspectiveLH_ZO(p.fovy, p.aspect, n, f) : glm::perspectiveRH_ZO(p.fovy, p.aspect, n, f);
}
template <class T>
glm::mat<4, 4, T> glm_frustum(T l, T r, T b, T t, T n, T f, clip_depth d, handedness h) {
    const bool lh = h == handedness::left;
    if (d == clip_depth::minus_one_to_one)
        return lh ? glm::frustumLH_NO(l, r, b, t, n, f) : glm::frustumRH_NO(l, r, b, t, n, f);
    if (d == clip_depth::zero_to_one)
        return lh ? glm::frustumLH_ZO(l, r, b, t, n, f) : glm::frustumRH_ZO(l, r, b, t, n, f);
    // Reverse-Z: rows 0 and 1 scale with the near plane and stay, the depth rows are those of the
    // [0, 1] frustum with near and far swapped.
    glm::mat<4, 4, T> m = glm_frustum(l, r, b, t, n, f, clip_depth::zero_to_one, h);
    const glm::mat<4, 4, T> s = glm_frustum(l, r, b, t, f, n, clip_depth::zero_to_one, h);
    for (int c = 0; c < 4; ++c) {
        m[c][2] = s[c][2];
        m[c][3] = s[c][3];
    }
    return m;
}
template <class T>
glm::mat<4, 4, T> glm_ortho(T l, T r, T b, T t, T n, T f, clip_depth d, handedness h) {
    const bool lh = h == handedness::left, rev = d == clip_depth::one_to_zero;
    if (rev) std::swap(n, f);
    if (d == clip_depth::minus_one_to_one)
        return lh ? glm::orthoLH_NO(l, r, b, t, n, f) : glm::orthoRH_NO(l, r, b, t, n, f);
    return lh ? glm::orthoLH_ZO(l, r, b, t, n, f) : glm::orthoRH_ZO(l, r, b, t, n, f);
}
}  // namespace

TEST_CASE_TEMPLATE("perspective and infinite_perspective match GLM in every convention on 10^4 random lenses", T, float,
                   double) {
    rng g(0xca4);
    // Each entry is at most 3 roundings from tan(fovy/2) (itself within 2 ulps) and the depth
    // parameters: within gamma_6 of the exact value, relative; GLM's infinite form takes a few more
    // steps (range = tan n, 2n / (right - left)): gamma_8.
    const LD tol = gamma<T>(6), tol_glm_inf = gamma<T>(8);
    for (int i = 0; i < 10000; ++i) {
        const lens<T> p = random_lens<T>(g);
        for (const clip_depth d : depths)
            for (const handedness h : hands) {
                CAPTURE(name_of(d, h));
                const mat4<T> ours = perspective(p.fovy, p.aspect, p.n, p.f, d, h);
                const mat4<LD> exact = perspective_exact(p, d, h, false);
                CHECK(rel_close(ours, exact, tol));
                CHECK(rel_close(from_glm(glm_perspective(p, d, h)), exact, tol));
                // Infinite far plane: GLM has the [-1, 1] forms only.
                const mat4<LD> exact_inf = perspective_exact(p, d, h, true);
                CHECK(rel_close(infinite_perspective(p.fovy, p.aspect, p.n, d, h), exact_inf, tol));
                // z_far = infinity is the infinite matrix.
                CHECK(perspective(p.fovy, p.aspect, p.n, std::numeric_limits<T>::infinity(), d, h) ==
                      infinite_perspective(p.fovy, p.aspect, p.n, d, h));
                if (d == clip_depth::one_to_zero) {
                    // Reverse-Z is the near/far swap of the [0, 1] matrix, bit for bit (GLM users' trick).
                    CHECK(ours == perspective(p.fovy, p.aspect, p.f, p.n, clip_depth::zero_to_one, h));
                    CHECK(ours == from_glm(glm_perspective(p, d, h)));
                }
            }
        CHECK(rel_close(from_glm(glm::infinitePerspective(p.fovy, p.aspect, p.n)),
                        perspective_exact(p, clip_depth::minus_one_to_one, handedness::right, true), tol_glm_inf));
        CHECK(rel_close(from_glm(glm::infinitePerspectiveLH(p.fovy, p.aspect, p.n)),
                        perspective_exact(p, clip_depth::minus_one_to_one, handedness::left, true), tol_glm_inf));
        // The defaults are GLM's defaults: glm::perspective is perspectiveRH_NO.
        CHECK(rel_close(perspective(p.fovy, p.aspect, p.n, p.f), from_glm(glm::perspective(p.fovy, p.aspect, p.n, p.f)),
                        2 * tol));
    }
}

TEST_CASE_TEMPLATE("frustum and ortho match GLM in every convention on 10^4 random boxes", T, float, double) {
    rng g(0xca5);
    // Entries such as (r + l) / (r - l) or 2n / (r - l) are at most 3 roundings from the inputs.
    const LD tol = gamma<T>(3);
    for (int i = 0; i < 10000; ++i) {
        const T l = g.uniform(T(-4), T(1)), r = l + g.uniform(T(0.1), T(5));
        const T b = g.uniform(T(-4), T(1)), t = b + g.uniform(T(0.1), T(5));
        const T n = g.uniform(T(0.01), T(2)), f = n + g.uniform(T(0.5), T(1000));
        // Left-handed frusta are compared with GLM centred (GLM's off-centre LH terms are wrong, below).
        const T w = g.uniform(T(0.1), T(3)), h = g.uniform(T(0.1), T(3));
        for (const clip_depth d : depths)
            for (const handedness hand : hands) {
                CAPTURE(name_of(d, hand));
                const bool lh = hand == handedness::left;
                const T fl = lh ? -w : l, fr = lh ? w : r, fb = lh ? -h : b, ft = lh ? h : t;
                const mat4<T> fm = frustum(fl, fr, fb, ft, n, f, d, hand);
                CHECK(rel_close(fm, from_glm(glm_frustum(fl, fr, fb, ft, n, f, d, hand)), 2 * tol));
                CHECK(rel_close(ortho(l, r, b, t, n, f, d, hand), from_glm(glm_ortho(l, r, b, t, n, f, d, hand)),
                                2 * tol));
                if (d == clip_depth::one_to_zero) {
                    // The depth rows of the reverse-Z frustum are those of the [0, 1] frustum with near
                    // and far swapped, bit for bit (rows 0 and 1 scale with the near plane and stay);
                    // the reverse-Z box is the [0, 1] box with near and far swapped.
                    const mat4<T> fz = frustum(fl, fr, fb, ft, n, f, clip_depth::zero_to_one, hand),
                                  fs = frustum(fl, fr, fb, ft, f, n, clip_depth::zero_to_one, hand);
                    CHECK((row(fm, 0) == row(fz, 0) && row(fm, 1) == row(fz, 1)));
                    CHECK((row(fm, 2) == row(fs, 2) && row(fm, 3) == row(fs, 3)));
                    CHECK(ortho(l, r, b, t, n, f, d, hand) == ortho(l, r, b, t, f, n, clip_depth::zero_to_one, hand));
                    // ... which maps the near plane to 1 and the far plane to 0.
                    const mat4<T> rev = ortho(l, r, b, t, n, f, d, hand);
                    const T zs = lh ? T(1) : T(-1);
                    CHECK(rota_test::abs_diff((rev * vec4<T>{0, 0, zs * n, 1}).z, 1) <=
                          gamma<T>(4) * (ld(n) + ld(f)) / (ld(f) - ld(n)));
                    CHECK(rota_test::abs_diff((rev * vec4<T>{0, 0, zs * f, 1}).z, 0) <=
                          gamma<T>(4) * 2 * ld(f) / (ld(f) - ld(n)));
                }
            }
        // The defaults are GLM's: glm::frustum, glm::ortho (RH, [-1, 1]); the 2-D ortho; a box around
        // the camera.
        CHECK(rel_close(frustum(l, r, b, t, n, f), from_glm(glm::frustum(l, r, b, t, n, f)), 2 * tol));
        CHECK(rel_close(ortho(l, r, b, t, n, f), from_glm(glm::ortho(l, r, b, t, n, f)), 2 * tol));
        CHECK(rel_close(ortho(l, r, b, t), from_glm(glm::ortho(l, r, b, t)), 2 * tol));
        CHECK(rel_close(ortho(l, r, b, t, -n, f), from_glm(glm::orthoRH_NO(l, r, b, t, -n, f)), 2 * tol));
    }
}

TEST_CASE_TEMPLATE("the defaulted projection and look-at calls are the explicit right-handed [-1, 1] ones", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xca9);
    for (int i = 0; i < 100; ++i) {
        const lens<T> p = random_lens<T>(g);
        const T l = g.uniform(T(-2), T(0.5)), r = l + g.uniform(T(0.2), T(3));
        const T b = g.uniform(T(-2), T(0.5)), t = b + g.uniform(T(0.2), T(3));
        constexpr clip_depth gl = clip_depth::minus_one_to_one;
        constexpr handedness rh = handedness::right;
        CHECK(perspective(p.fovy, p.aspect, p.n, p.f) == perspective(p.fovy, p.aspect, p.n, p.f, gl, rh));
        CHECK(perspective(p.fovy, p.aspect, p.n, p.f, gl) == perspective(p.fovy, p.aspect, p.n, p.f, gl, rh));
        CHECK(infinite_perspective(p.fovy, p.aspect, p.n) == infinite_perspective(p.fovy, p.aspect, p.n, gl, rh));
        CHECK(frustum(l, r, b, t, p.n, p.f) == frustum(l, r, b, t, p.n, p.f, gl, rh));
        CHECK(ortho(l, r, b, t, p.n, p.f) == ortho(l, r, b, t, p.n, p.f, gl, rh));
        CHECK(ortho(l, r, b, t) == ortho(l, r, b, t, T(-1), T(1), gl, rh));
        // A depth option alone keeps the right-handed view space.
        CHECK(perspective(p.fovy, p.aspect, p.n, p.f, clip_depth::zero_to_one) ==
              perspective(p.fovy, p.aspect, p.n, p.f, clip_depth::zero_to_one, rh));
        const rota_test::camera_input<T> c = random_camera<T>(g);
        CHECK(look_at(c.eye, c.center, c.up) == look_at(c.eye, c.center, c.up, rh));
        CHECK(look_at_checked(c.eye, c.center, c.up).value == look_at(c.eye, c.center, c.up, rh));
        const mat4<T> v = look_at(c.eye, c.center, c.up), proj = perspective(p.fovy, p.aspect, p.n, p.f);
        const vec4<T> vp{0, 0, 640, 480};
        const vec3<T> obj = c.center;
        CHECK(project(obj, v, proj, vp) == project(obj, v, proj, vp, gl));
        const vec3<T> win{100, 200, T(0.5)};
        CHECK(unproject(win, v, proj, vp) == unproject(win, v, proj, vp, gl));
        const ray<T> a = screen_ray(v, proj, vp, vec2<T>{100, 200}), e = screen_ray(v, proj, vp, vec2<T>{100, 200}, rh);
        CHECK((a.origin == e.origin && a.direction == e.direction));
    }
    // A value outside the enums has no matrix: all-NaN, as for the other invalid parameters.
    const clip_depth bad_depth = static_cast<clip_depth>(7);
    const handedness bad_hand = static_cast<handedness>(7);
    CHECK(all_nan(perspective(T(1), T(1), T(0.1), T(10), bad_depth)));
    CHECK(all_nan(perspective(T(1), T(1), T(0.1), T(10), clip_depth::zero_to_one, bad_hand)));
    CHECK(all_nan(infinite_perspective(T(1), T(1), T(0.1), bad_depth)));
    CHECK(all_nan(frustum(T(-1), T(1), T(-1), T(1), T(0.1), T(10), bad_depth)));
    CHECK(all_nan(ortho(T(-1), T(1), T(-1), T(1), T(0.1), T(10), clip_depth::one_to_zero, bad_hand)));
    const vec3<T> eye{1, 2, 3}, center{0, 0, 0}, up{0, 1, 0};
    CHECK(all_nan(look_at(eye, center, up, bad_hand)));
    CHECK(look_at_checked(eye, center, up, bad_hand).degenerate);
    const mat4<T> proj = perspective(T(1), T(1), T(0.1), T(10)), v = look_at(eye, center, up);
    const vec4<T> vp{0, 0, 640, 480};
    CHECK(all_nan(project(center, v, proj, vp, bad_depth)));
    CHECK(all_nan(unproject(vec3<T>{1, 1, T(0.5)}, v, proj, vp, bad_depth)));
    CHECK(all_nan(screen_ray(v, proj, vp, vec2<T>{1, 1}, bad_hand).direction));
}

TEST_CASE_TEMPLATE(
    "glm::frustumLH (before GLM 1.0) misplaces off-centre frusta; the left-handed frustum maps the corners to +-1", T,
    float, double) {
    const T l = -1, r = 3, b = -2, t = 1, n = 2, f = 50;
    // The near-plane corners (l, b, n) and (r, t, n) in left-handed view space (z forward).
    const vec4<T> lo{l, b, n, 1}, hi{r, t, n, 1};
    for (const bool zo : {false, true}) {
        const mat4<T> ours = zo ? frustum(l, r, b, t, n, f, clip_depth::zero_to_one, handedness::left)
                                : frustum(l, r, b, t, n, f, clip_depth::minus_one_to_one, handedness::left);
        const mat4<T> gl = from_glm(zo ? glm::frustumLH_ZO(l, r, b, t, n, f) : glm::frustumLH_NO(l, r, b, t, n, f));
        const vec4<T> a = ours * lo, c = ours * hi;
        CHECK(approx_equal(vec2<T>{a.x / a.w, a.y / a.w}, vec2<T>{-1, -1}, T(8) * epsilon<T>));
        CHECK(approx_equal(vec2<T>{c.x / c.w, c.y / c.w}, vec2<T>{1, 1}, T(8) * epsilon<T>));
        const vec4<T> ga = gl * lo;
#if GLM_VERSION < 1000
        // GLM before 1.0 keeps the right-handed sign of (r + l) / (r - l) (g-truc/glm#982, fixed by
        // PR #1080): the left edge lands at 0, not -1.
        CHECK(std::fabs(ga.x / ga.w - T(-1)) > T(0.5));
        CHECK(std::fabs(ga.x / ga.w) <= T(8) * epsilon<T>);
#else
        CHECK(approx_equal(vec2<T>{ga.x / ga.w, ga.y / ga.w}, vec2<T>{-1, -1}, T(8) * epsilon<T>));
        CHECK(approx_equal(ours, gl, T(4) * epsilon<T> * T(8)));
#endif
    }
    // The right-handed frustum is right in GLM too: (l, b, -n) -> (-1, -1).
    const vec4<T> a = from_glm(glm::frustum(l, r, b, t, n, f)) * vec4<T>{l, b, -n, 1};
    CHECK(approx_equal(vec2<T>{a.x / a.w, a.y / a.w}, vec2<T>{-1, -1}, T(8) * epsilon<T>));
}

TEST_CASE_TEMPLATE("every projection maps the near and far planes and the frustum edges where documented", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xca6);
    struct variant {
        mat4<T> m;
        LD near_depth, far_depth;
        bool lh;
    };
    for (int i = 0; i < 1000; ++i) {
        const lens<T> p = random_lens<T>(g);
        const T l = g.uniform(T(-2), T(0.5)), r = l + g.uniform(T(0.2), T(3));
        const T b = g.uniform(T(-2), T(0.5)), t = b + g.uniform(T(0.2), T(3));
        std::vector<variant> vs;
        for (const clip_depth d : depths)
            for (const handedness h : hands) {
                const LD near_depth = d == clip_depth::minus_one_to_one ? -1 : (d == clip_depth::zero_to_one ? 0 : 1);
                const LD far_depth = d == clip_depth::one_to_zero ? 0 : 1;
                const bool lh = h == handedness::left;
                vs.push_back({perspective(p.fovy, p.aspect, p.n, p.f, d, h), near_depth, far_depth, lh});
                vs.push_back({frustum(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f, d, h), near_depth, far_depth, lh});
            }
        for (const variant& v : vs) {
            const bool symmetric = v.m(0, 2) == T(0);
            // The near-plane corner (x0, y0, -+n) maps to (-1, -1, near_depth), the far corner
            // (x1, y1, -+f) to (1, 1, far_depth). Each NDC value is a ratio of two sums of at most 2
            // products, near +-1: within gamma_6 (|A z| + |B|) / w of the documented value.
            const LD tn = std::tan(ld(p.fovy) / 2);
            const LD x0 = symmetric ? -tn * ld(p.aspect) : ld(l), x1 = symmetric ? tn * ld(p.aspect) : ld(r);
            const LD y0 = symmetric ? -tn : ld(b), y1 = symmetric ? tn : ld(t);
            const LD zs = v.lh ? 1 : -1;
            for (const bool at_far : {false, true}) {
                const LD z = at_far ? ld(p.f) : ld(p.n);
                const bool upper = at_far;
                // The corner in T (rounded once), then the exact NDC of the rounded corner vs documented.
                const vec4<T> corner = cast<T>(vec4<LD>{(upper ? x1 : x0) * z, (upper ? y1 : y0) * z, zs * z, 1});
                const vec4<T> c = v.m * corner;
                const LD w = ld(c.w);
                CHECK(rota_test::abs_diff(w, z) <= gamma<T>(2) * z);
                const LD depth_scale = (std::fabs(ld(v.m(2, 2))) * z + std::fabs(ld(v.m(2, 3)))) / z;
                CHECK(rota_test::abs_diff(ld(c.z) / w, at_far ? v.far_depth : v.near_depth) <=
                      gamma<T>(6) * depth_scale);
                // x, y: the corner's own rounding (u relative) and 2 products: gamma_8 (1 + |offset|).
                const LD offset = std::fabs(ld(v.m(0, 2))) + std::fabs(ld(v.m(1, 2)));
                CHECK(rota_test::abs_diff(ld(c.x) / w, upper ? 1 : -1) <= gamma<T>(8) * (1 + offset));
                CHECK(rota_test::abs_diff(ld(c.y) / w, upper ? 1 : -1) <= gamma<T>(8) * (1 + offset));
            }
        }
        // Infinite far plane: the depth tends to the far value as the distance grows.
        const mat4<T> inf_rev = infinite_perspective(p.fovy, p.aspect, p.n, clip_depth::one_to_zero);
        const vec4<T> c = inf_rev * vec4<T>{0, 0, -p.n * T(1e6), 1};
        // depth = near / distance: 3 roundings (the distance, the product, the division).
        CHECK(rota_test::abs_diff(c.z / c.w, 1e-6L) <= gamma<T>(3) * 1e-6L);
        const vec4<T> at_near = inf_rev * vec4<T>{0, 0, -p.n, 1};
        CHECK(at_near.z / at_near.w == T(1));
    }
}

TEST_CASE_TEMPLATE("degenerate projections give the all-NaN matrix, as documented", T, ROTA_TEST_SCALARS) {
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T fovy = T(1), aspect = T(1.5), n = T(0.1), f = T(100);
    // aspect 0, negative, infinite or NaN
    for (const T a : {T(0), T(-1), inf, nan}) {
        CHECK(all_nan(perspective(fovy, a, n, f)));
        CHECK(all_nan(perspective(fovy, a, n, f, clip_depth::zero_to_one)));
        CHECK(all_nan(infinite_perspective(fovy, a, n, clip_depth::one_to_zero)));
    }
    // fovy 0, negative, pi or more, NaN
    for (const T fv : {T(0), T(-0.5), pi<T>, T(3.5), T(7), nan}) {
        CHECK(all_nan(perspective(fv, aspect, n, f)));
        CHECK(all_nan(perspective(fv, aspect, n, f, clip_depth::zero_to_one, handedness::left)));
        CHECK(all_nan(infinite_perspective(fv, aspect, n)));
    }
    // near <= 0, near == far, far <= 0, NaN
    for (const T bad_near : {T(0), T(-1), nan, inf}) {
        CHECK(all_nan(perspective(fovy, aspect, bad_near, f)));
        CHECK(all_nan(perspective(fovy, aspect, bad_near, f, clip_depth::one_to_zero)));
        CHECK(all_nan(infinite_perspective(fovy, aspect, bad_near, clip_depth::zero_to_one)));
        CHECK(all_nan(frustum(T(-1), T(1), T(-1), T(1), bad_near, f)));
    }
    CHECK(all_nan(perspective(fovy, aspect, n, n)));
    CHECK(all_nan(perspective(fovy, aspect, n, T(0), clip_depth::zero_to_one)));
    CHECK(all_nan(perspective(fovy, aspect, n, -f, clip_depth::zero_to_one)));
    CHECK(all_nan(perspective(fovy, aspect, n, nan, clip_depth::zero_to_one)));
    CHECK(all_nan(frustum(T(-1), T(1), T(-1), T(1), n, n, clip_depth::zero_to_one)));
    // Zero-size frusta and boxes.
    CHECK(all_nan(frustum(T(1), T(1), T(-1), T(1), n, f)));
    CHECK(all_nan(frustum(T(-1), T(1), T(2), T(2), n, f, clip_depth::minus_one_to_one, handedness::left)));
    CHECK(all_nan(ortho(T(1), T(1), T(-1), T(1), n, f)));
    CHECK(all_nan(ortho(T(-1), T(1), T(0), T(0), n, f, clip_depth::zero_to_one)));
    CHECK(all_nan(ortho(T(-1), T(1), T(-1), T(1), n, n, clip_depth::one_to_zero)));
    CHECK(all_nan(ortho(T(-1), T(1), T(-1), nan, n, f)));
    CHECK(all_nan(ortho(T(-1), inf, T(-1), T(1), n, f)));
    // Accepted on purpose: far < near (reversed depth), ortho with near <= 0, mirrored boxes.
    CHECK(is_finite(perspective(fovy, aspect, f, n)));
    CHECK(is_finite(ortho(T(-1), T(1), T(-1), T(1), T(-5), T(5))));
    CHECK(is_finite(ortho(T(1), T(-1), T(-1), T(1), T(0), T(5))));
    // A fovy just below pi is a valid (very wide) lens.
    CHECK(is_finite(perspective(pi<T> - T(1e-3), aspect, n, f)));
    // The same in every convention.
    for (const clip_depth d : depths)
        for (const handedness h : hands) {
            CAPTURE(name_of(d, h));
            CHECK(all_nan(perspective(fovy, T(0), n, f, d, h)));
            CHECK(all_nan(perspective(pi<T>, aspect, n, f, d, h)));
            CHECK(all_nan(perspective(fovy, aspect, n, n, d, h)));
            CHECK(all_nan(infinite_perspective(fovy, aspect, T(0), d, h)));
            CHECK(all_nan(frustum(T(1), T(1), T(-1), T(1), n, f, d, h)));
            CHECK(all_nan(frustum(T(-1), T(1), T(-1), T(1), nan, f, d, h)));
            CHECK(all_nan(ortho(T(-1), T(1), T(-1), T(1), n, n, d, h)));
            CHECK(all_nan(ortho(T(-1), inf, T(-1), T(1), n, f, d, h)));
            CHECK(is_finite(perspective(fovy, aspect, f, n, d, h)));
        }
}

TEST_CASE("flip_clip_y gives Vulkan's y-down clip space") {
    const mat4d p = perspective(1.0, 1.5, 0.1, 100.0, clip_depth::zero_to_one);
    const mat4d vk = flip_clip_y(p);
    CHECK(vk(1, 1) == -p(1, 1));
    CHECK(flip_clip_y(vk) == p);
    // A point at the top of the view: NDC y = +1 in GL/D3D/WebGPU/Metal, -1 (the top row) in Vulkan.
    const vec4d top{0, std::tan(0.5) * 2, -2, 1};
    CHECK(std::fabs((p * top).y / (p * top).w - 1) <= 8 * epsilon<double>);
    CHECK(std::fabs((vk * top).y / (vk * top).w + 1) <= 8 * epsilon<double>);
    CHECK((vk * top).z == (p * top).z);
}
