// SPDX-License-Identifier: MIT
// Tests of rota/view/projection.hpp against GLM (perspective*, infinitePerspective*, frustum*, ortho*)
// and long double recomputation, for every clip-space convention, and the degenerate parameters.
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

static_assert(ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)(2, 2) == -1.0);
static_assert(ortho_zo(-2.0, 2.0, -1.0, 1.0, 0.0, 4.0)(2, 3) == 0.0);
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
// The exact (long double) entries of a symmetric perspective from the same T parameters.
template <class T>
mat4<LD> perspective_exact(const lens<T>& p, int depth, bool lh, bool infinite) {
    const LD t = std::tan(ld(p.fovy) / 2), n = ld(p.n), f = ld(p.f);
    LD a = 0, b = 0;
    if (depth == 0) {
        a = infinite ? -1 : -(f + n) / (f - n);
        b = infinite ? -2 * n : -2 * f * n / (f - n);
    } else if (depth == 1) {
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
}  // namespace

TEST_CASE_TEMPLATE("perspective, _zo, _lh, _lh_zo and infinite_perspective match GLM on 10^4 random lenses", T, float,
                   double) {
    rng g(0xca4);
    using gm = glm::mat<4, 4, T>;
    // Each entry is at most 3 roundings from tan(fovy/2) (itself within 2 ulps) and the depth
    // parameters: within gamma_6 of the exact value, relative; GLM's infinite form takes a few more
    // steps (range = tan n, 2n / (right - left)): gamma_8.
    const LD tol = gamma<T>(6), tol_glm_inf = gamma<T>(8);
    for (int i = 0; i < 10000; ++i) {
        const lens<T> p = random_lens<T>(g);
        const gm gl[4] = {
            glm::perspective(p.fovy, p.aspect, p.n, p.f), glm::perspectiveRH_ZO(p.fovy, p.aspect, p.n, p.f),
            glm::perspectiveLH_NO(p.fovy, p.aspect, p.n, p.f), glm::perspectiveLH_ZO(p.fovy, p.aspect, p.n, p.f)};
        const mat4<T> r[4] = {perspective(p.fovy, p.aspect, p.n, p.f), perspective_zo(p.fovy, p.aspect, p.n, p.f),
                              perspective_lh(p.fovy, p.aspect, p.n, p.f),
                              perspective_lh_zo(p.fovy, p.aspect, p.n, p.f)};
        for (int k = 0; k < 4; ++k) {
            const mat4<LD> exact = perspective_exact(p, k % 2, k >= 2, false);
            CHECK(rel_close(r[k], exact, tol));
            CHECK(rel_close(from_glm(gl[k]), exact, tol));
        }
        CHECK(rel_close(perspective_reverse_z(p.fovy, p.aspect, p.n, p.f), perspective_exact(p, 2, false, false), tol));
        CHECK(
            rel_close(perspective_lh_reverse_z(p.fovy, p.aspect, p.n, p.f), perspective_exact(p, 2, true, false), tol));
        // Infinite far plane: GLM has the [-1, 1] forms only.
        CHECK(rel_close(infinite_perspective(p.fovy, p.aspect, p.n), perspective_exact(p, 0, false, true), tol));
        CHECK(rel_close(from_glm(glm::infinitePerspective(p.fovy, p.aspect, p.n)), perspective_exact(p, 0, false, true),
                        tol_glm_inf));
        CHECK(rel_close(infinite_perspective_lh(p.fovy, p.aspect, p.n), perspective_exact(p, 0, true, true), tol));
        CHECK(rel_close(from_glm(glm::infinitePerspectiveLH(p.fovy, p.aspect, p.n)),
                        perspective_exact(p, 0, true, true), tol_glm_inf));
        CHECK(rel_close(infinite_perspective_zo(p.fovy, p.aspect, p.n), perspective_exact(p, 1, false, true), tol));
        CHECK(rel_close(infinite_perspective_lh_zo(p.fovy, p.aspect, p.n), perspective_exact(p, 1, true, true), tol));
        CHECK(rel_close(infinite_perspective_reverse_z(p.fovy, p.aspect, p.n), perspective_exact(p, 2, false, true),
                        tol));
        CHECK(rel_close(infinite_perspective_lh_reverse_z(p.fovy, p.aspect, p.n), perspective_exact(p, 2, true, true),
                        tol));
        // Reverse-Z is the near/far swap of the [0, 1] matrix, bit for bit (GLM users' trick, glm#298).
        CHECK(perspective_reverse_z(p.fovy, p.aspect, p.n, p.f) == perspective_zo(p.fovy, p.aspect, p.f, p.n));
        CHECK(perspective_reverse_z(p.fovy, p.aspect, p.n, p.f) ==
              from_glm(glm::perspectiveRH_ZO(p.fovy, p.aspect, p.f, p.n)));
        // z_far = infinity is the infinite matrix.
        CHECK(perspective(p.fovy, p.aspect, p.n, std::numeric_limits<T>::infinity()) ==
              infinite_perspective(p.fovy, p.aspect, p.n));
    }
}

TEST_CASE_TEMPLATE("frustum and ortho variants match GLM on 10^4 random boxes", T, float, double) {
    rng g(0xca5);
    using gm = glm::mat<4, 4, T>;
    // Entries such as (r + l) / (r - l) or 2n / (r - l) are at most 3 roundings from the inputs.
    const LD tol = gamma<T>(3);
    for (int i = 0; i < 10000; ++i) {
        const T l = g.uniform(T(-4), T(1)), r = l + g.uniform(T(0.1), T(5));
        const T b = g.uniform(T(-4), T(1)), t = b + g.uniform(T(0.1), T(5));
        const T n = g.uniform(T(0.01), T(2)), f = n + g.uniform(T(0.5), T(1000));
        const gm gl[8] = {glm::frustum(l, r, b, t, n, f),
                          glm::frustumRH_ZO(l, r, b, t, n, f),
                          glm::ortho(l, r, b, t, n, f),
                          glm::orthoRH_ZO(l, r, b, t, n, f),
                          glm::orthoLH_NO(l, r, b, t, n, f),
                          glm::orthoLH_ZO(l, r, b, t, n, f),
                          glm::ortho(l, r, b, t),
                          glm::orthoRH_NO(l, r, b, t, -n, f)};
        const mat4<T> ours[8] = {frustum(l, r, b, t, n, f),  frustum_zo(l, r, b, t, n, f),
                                 ortho(l, r, b, t, n, f),    ortho_zo(l, r, b, t, n, f),
                                 ortho_lh(l, r, b, t, n, f), ortho_lh_zo(l, r, b, t, n, f),
                                 ortho(l, r, b, t),          ortho(l, r, b, t, -n, f)};
        for (int k = 0; k < 8; ++k) CHECK(rel_close(ours[k], from_glm(gl[k]), 2 * tol));
        // Left-handed frusta agree with GLM when centred (GLM's off-centre LH terms are wrong, below).
        const T w = g.uniform(T(0.1), T(3)), h = g.uniform(T(0.1), T(3));
        CHECK(rel_close(frustum_lh(-w, w, -h, h, n, f), from_glm(glm::frustumLH_NO(-w, w, -h, h, n, f)), 2 * tol));
        CHECK(rel_close(frustum_lh_zo(-w, w, -h, h, n, f), from_glm(glm::frustumLH_ZO(-w, w, -h, h, n, f)), 2 * tol));
        // The depth rows of the reverse-Z frustum are those of frustum_zo with near and far swapped,
        // bit for bit (rows 0 and 1 scale with the near plane and stay); ortho_reverse_z maps the near
        // plane to 1 and the far plane to 0.
        const mat4<T> fr = frustum_reverse_z(l, r, b, t, n, f), fz = frustum_zo(l, r, b, t, n, f),
                      fs = frustum_zo(l, r, b, t, f, n);
        CHECK((row(fr, 0) == row(fz, 0) && row(fr, 1) == row(fz, 1)));
        CHECK((row(fr, 2) == row(fs, 2) && row(fr, 3) == row(fs, 3)));
        const mat4<T> rev = ortho_reverse_z(l, r, b, t, n, f);
        CHECK(rota_test::abs_diff((rev * vec4<T>{0, 0, -n, 1}).z, 1) <=
              gamma<T>(4) * (ld(n) + ld(f)) / (ld(f) - ld(n)));
        CHECK(rota_test::abs_diff((rev * vec4<T>{0, 0, -f, 1}).z, 0) <= gamma<T>(4) * 2 * ld(f) / (ld(f) - ld(n)));
    }
}

TEST_CASE_TEMPLATE("glm::frustumLH (before GLM 1.0) misplaces off-centre frusta; frustum_lh maps the corners to +-1", T,
                   float, double) {
    const T l = -1, r = 3, b = -2, t = 1, n = 2, f = 50;
    // The near-plane corners (l, b, n) and (r, t, n) in left-handed view space (z forward).
    const vec4<T> lo{l, b, n, 1}, hi{r, t, n, 1};
    for (const bool zo : {false, true}) {
        const mat4<T> ours = zo ? frustum_lh_zo(l, r, b, t, n, f) : frustum_lh(l, r, b, t, n, f);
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
        const variant vs[] = {
            {perspective(p.fovy, p.aspect, p.n, p.f), -1, 1, false},
            {perspective_zo(p.fovy, p.aspect, p.n, p.f), 0, 1, false},
            {perspective_reverse_z(p.fovy, p.aspect, p.n, p.f), 1, 0, false},
            {perspective_lh(p.fovy, p.aspect, p.n, p.f), -1, 1, true},
            {perspective_lh_zo(p.fovy, p.aspect, p.n, p.f), 0, 1, true},
            {perspective_lh_reverse_z(p.fovy, p.aspect, p.n, p.f), 1, 0, true},
            {frustum(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), -1, 1, false},
            {frustum_zo(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), 0, 1, false},
            {frustum_reverse_z(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), 1, 0, false},
            {frustum_lh(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), -1, 1, true},
            {frustum_lh_zo(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), 0, 1, true},
            {frustum_lh_reverse_z(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), 1, 0, true},
        };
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
        const mat4<T> inf_rev = infinite_perspective_reverse_z(p.fovy, p.aspect, p.n);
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
        CHECK(all_nan(perspective_zo(fovy, a, n, f)));
        CHECK(all_nan(infinite_perspective_reverse_z(fovy, a, n)));
    }
    // fovy 0, negative, pi or more, NaN
    for (const T fv : {T(0), T(-0.5), pi<T>, T(3.5), T(7), nan}) {
        CHECK(all_nan(perspective(fv, aspect, n, f)));
        CHECK(all_nan(perspective_lh_zo(fv, aspect, n, f)));
        CHECK(all_nan(infinite_perspective(fv, aspect, n)));
    }
    // near <= 0, near == far, far <= 0, NaN
    for (const T bad_near : {T(0), T(-1), nan, inf}) {
        CHECK(all_nan(perspective(fovy, aspect, bad_near, f)));
        CHECK(all_nan(perspective_reverse_z(fovy, aspect, bad_near, f)));
        CHECK(all_nan(infinite_perspective_zo(fovy, aspect, bad_near)));
        CHECK(all_nan(frustum(T(-1), T(1), T(-1), T(1), bad_near, f)));
    }
    CHECK(all_nan(perspective(fovy, aspect, n, n)));
    CHECK(all_nan(perspective_zo(fovy, aspect, n, T(0))));
    CHECK(all_nan(perspective_zo(fovy, aspect, n, -f)));
    CHECK(all_nan(perspective_zo(fovy, aspect, n, nan)));
    CHECK(all_nan(frustum_zo(T(-1), T(1), T(-1), T(1), n, n)));
    // Zero-size frusta and boxes.
    CHECK(all_nan(frustum(T(1), T(1), T(-1), T(1), n, f)));
    CHECK(all_nan(frustum_lh(T(-1), T(1), T(2), T(2), n, f)));
    CHECK(all_nan(ortho(T(1), T(1), T(-1), T(1), n, f)));
    CHECK(all_nan(ortho_zo(T(-1), T(1), T(0), T(0), n, f)));
    CHECK(all_nan(ortho_reverse_z(T(-1), T(1), T(-1), T(1), n, n)));
    CHECK(all_nan(ortho(T(-1), T(1), T(-1), nan, n, f)));
    CHECK(all_nan(ortho(T(-1), inf, T(-1), T(1), n, f)));
    // Accepted on purpose: far < near (reversed depth), ortho with near <= 0, mirrored boxes.
    CHECK(is_finite(perspective(fovy, aspect, f, n)));
    CHECK(is_finite(ortho(T(-1), T(1), T(-1), T(1), T(-5), T(5))));
    CHECK(is_finite(ortho(T(1), T(-1), T(-1), T(1), T(0), T(5))));
    // A fovy just below pi is a valid (very wide) lens.
    CHECK(is_finite(perspective(pi<T> - T(1e-3), aspect, n, f)));
}

TEST_CASE("flip_clip_y gives Vulkan's y-down clip space") {
    const mat4d p = perspective_zo(1.0, 1.5, 0.1, 100.0);
    const mat4d vk = flip_clip_y(p);
    CHECK(vk(1, 1) == -p(1, 1));
    CHECK(flip_clip_y(vk) == p);
    // A point at the top of the view: NDC y = +1 in GL/D3D/WebGPU/Metal, -1 (the top row) in Vulkan.
    const vec4d top{0, std::tan(0.5) * 2, -2, 1};
    CHECK(std::fabs((p * top).y / (p * top).w - 1) <= 8 * epsilon<double>);
    CHECK(std::fabs((vk * top).y / (vk * top).w + 1) <= 8 * epsilon<double>);
    CHECK((vk * top).z == (p * top).z);
}
