// SPDX-License-Identifier: MIT
// Tests of rota/camera.hpp against GLM (lookAt, lookAtLH, perspective*, infinitePerspective*,
// frustum*, ortho*, project*, unProject*) and long double recomputation, the camera properties
// (View Cam = I, camera position, screen rays, exact drags) and every degenerate input.
//
// Tolerances are first-order rounding-error bounds (Higham's gamma_n = n u / (1 - n u) for n
// roundings in sequence), computed per case in long double from the inputs; where a result is
// ill-conditioned (look_at's roll near up || forward, unproject near the far plane) the bound carries
// the condition number of that case.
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

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using LD = long double;

// constexpr where C++17 allows it.
static_assert(camera_position(mat4d::from_rows({1, 0, 0, -1}, {0, 1, 0, -2}, {0, 0, 1, -3}, {0, 0, 0, 1})) ==
              vec3d{1, 2, 3});
static_assert(camera_forward(mat4d{}) == vec3d{0, 0, -1} && camera_back(mat4d{}) == vec3d{0, 0, 1});
static_assert(camera_right(mat4d{}) == vec3d{1, 0, 0} && camera_up(mat4d{}) == vec3d{0, 1, 0});
static_assert(camera_to_world(mat4d{}) == mat4d{});
static_assert(ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)(2, 2) == -1.0);
static_assert(ortho_zo(-2.0, 2.0, -1.0, 1.0, 0.0, 4.0)(2, 3) == 0.0);
static_assert(frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0)(3, 2) == -1.0);
static_assert(flip_clip_y(mat4d{})(1, 1) == -1.0);
static_assert(pixel_to_ndc(vec4d{0, 0, 200, 100}, vec2d{0, 0}) == vec2d{-1, 1});
static_assert(ndc_to_pixel(vec4d{0, 0, 200, 100}, vec2d{1, -1}) == vec2d{200, 100});
static_assert(project(vec3d{0, 0, -2}, mat4d{}, frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0), vec4d{0, 0, 2, 2}).x == 1.0);
static_assert(drag_to_world(mat4d{}, ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 3.0), vec4d{0, 0, 2, 2}, vec3d{0, 0, -2},
                            vec2d{0, 0}, vec2d{1, 1}) == vec3d{1, -1, 0});

namespace {

template <class T>
mat4<LD> ldm(const mat4<T>& m) {
    return cast<LD>(m);
}
template <class T>
mat4<LD> absm(const mat4<T>& m) {
    mat4<LD> r = cast<LD>(m);
    for (auto& c : r.col) c = abs(c);
    return r;
}
template <class V>
auto absv(const V& v) {
    return abs(cast<LD>(v));
}
bool all_nan(const mat4<float>& m) {
    for (const auto& c : m.col)
        if (!(std::isnan(c.x) && std::isnan(c.y) && std::isnan(c.z) && std::isnan(c.w))) return false;
    return true;
}
template <class T>
bool all_nan(const mat4<T>& m) {
    return all_nan(cast<float>(m));
}
template <class V>
bool all_nan_v(const V& v) {
    for (std::size_t i = 0; i < V::dimension; ++i)
        if (!std::isnan(v[i])) return false;
    return true;
}
// The largest |element| difference.
template <class A, class B>
LD max_diff(const mat4<A>& a, const mat4<B>& b) {
    LD d = 0;
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) d = std::fmax(d, rota_test::abs_diff(a(r, c), b(r, c)));
    return d;
}
// max |R R^T - I| of the rotation block, in long double: how far from rigid a view is.
template <class T>
LD orthonormality_error(const mat4<T>& view) {
    const mat3<LD> r = linear_part(ldm(view));
    const mat3<LD> e = r * transpose(r) - mat3<LD>::identity();
    LD m = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t i = 0; i < 3; ++i) m = std::fmax(m, std::fabs(e(i, c)));
    return m;
}

// A random look-at camera: eye in [-10, 10]^3, target 0.5 to 10 away, up a random direction.
template <class T>
struct camera_input {
    vec3<T> eye, center, up;
};
template <class T>
camera_input<T> random_camera(rng& g) {
    const vec3<T> eye = g.vec3_in(T(-10), T(10));
    const vec3<T> center = eye + g.unit_vec3<T>() * g.uniform(T(0.5), T(10));
    return {eye, center, g.unit_vec3<T>() * g.uniform(T(0.1), T(3))};
}
// The rigid view matrix of look_at in long double from the same inputs (GLM's formula, exact).
template <class T>
mat4<LD> look_at_exact(const camera_input<T>& c, bool lh) {
    const vec3<LD> eye = cast<LD>(c.eye), up = cast<LD>(c.up);
    const vec3<LD> f = normalize(cast<LD>(c.center) - eye);
    const vec3<LD> s = normalize(lh ? cross(up, f) : cross(f, up));
    const vec3<LD> u = lh ? cross(f, s) : cross(s, f);
    const vec3<LD> b = lh ? f : -f;
    return mat4<LD>::from_rows(to_vec4(s, -dot(s, eye)), to_vec4(u, -dot(u, eye)), to_vec4(b, -dot(b, eye)),
                               {0, 0, 0, 1});
}
template <class T>
LD sin_angle(const vec3<T>& a, const vec3<T>& b) {
    const vec3<LD> x = cast<LD>(a), y = cast<LD>(b);
    return length(cross(x, y)) / (length(x) * length(y));
}

// Random projection parameters: fovy in [0.2, 2.8] rad, aspect in [0.3, 3], near in [0.01, 1],
// far 2 to 10^4 times near.
template <class T>
struct lens {
    T fovy, aspect, n, f;
};
template <class T>
lens<T> random_lens(rng& g) {
    const T n = g.uniform(T(0.01), T(1));
    return {g.uniform(T(0.2), T(2.8)), g.uniform(T(0.3), T(3)), n, n * T(std::pow(10.0L, ld(g.uniform(T(0.3), T(4)))))};
}

// Entry-wise relative comparison: |a - b| <= tol |b| for every element (exact zeros must match).
template <class A, class B>
bool rel_close(const mat4<A>& a, const mat4<B>& b, LD tol) {
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r)
            if (rota_test::abs_diff(a(r, c), b(r, c)) > tol * std::fabs(ld(b(r, c)))) return false;
    return true;
}

}  // namespace

// ---- look_at ----------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("look_at and look_at_lh match glm::lookAt and glm::lookAtLH on 10^4 random cameras", T, float,
                   double) {
    rng g(0xca1);
    LD worst_rota = 0, worst_glm = 0;
    for (int i = 0; i < 10000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const LD sin_theta = sin_angle(c.center - c.eye, c.up);
        // The right axis normalize(f x up) carries ~gamma_8 |up| of rounding against |f x up| =
        // |up| sin(theta) (GLM); rota's normalised up and re-orthogonalisation at most double it, so
        // both are within gamma_64 / sin(theta) + gamma_24 of the exact axes (norm); a translation
        // entry -s.eye adds gamma_3 |eye|.
        const LD axes = gamma<T>(64) / sin_theta + gamma<T>(24);
        const LD translation = (axes + gamma<T>(3)) * length(cast<LD>(c.eye));
        for (const bool lh : {false, true}) {
            const mat4<T> r = lh ? look_at_lh(c.eye, c.center, c.up) : look_at(c.eye, c.center, c.up);
            const mat4<T> gl = lh ? from_glm(glm::lookAtLH(to_glm(c.eye), to_glm(c.center), to_glm(c.up)))
                                  : from_glm(glm::lookAt(to_glm(c.eye), to_glm(c.center), to_glm(c.up)));
            const mat4<LD> exact = look_at_exact(c, lh);
            for (std::size_t col = 0; col < 3; ++col)
                for (std::size_t row = 0; row < 3; ++row) {
                    CHECK(rota_test::abs_diff(r(row, col), exact(row, col)) <= axes);
                    CHECK(rota_test::abs_diff(gl(row, col), exact(row, col)) <= axes);
                    worst_rota = std::fmax(worst_rota, rota_test::abs_diff(r(row, col), exact(row, col)) / axes);
                    worst_glm = std::fmax(worst_glm, rota_test::abs_diff(gl(row, col), exact(row, col)) / axes);
                }
            for (std::size_t row = 0; row < 3; ++row) {
                CHECK(rota_test::abs_diff(r(row, 3), exact(row, 3)) <= translation);
                CHECK(rota_test::abs_diff(gl(row, 3), exact(row, 3)) <= translation);
            }
            CHECK(row(r, 3) == vec4<T>{0, 0, 0, 1});
            bool degenerate = true;
            const mat4<T> flagged = lh ? rota_test::take(look_at_lh_checked(c.eye, c.center, c.up), degenerate)
                                       : rota_test::take(look_at_checked(c.eye, c.center, c.up), degenerate);
            CHECK(flagged == r);
            CHECK(degenerate == (sin_theta <= 8 * rota_test::eps<T>));
        }
    }
    MESSAGE("look_at axes: worst error / bound: rota " << static_cast<double>(worst_rota) << ", GLM "
                                                       << static_cast<double>(worst_glm));
}

TEST_CASE_TEMPLATE("View * Cam = I, camera_position = eye, and the camera axes of the lecture", T, ROTA_TEST_SCALARS) {
    rng g(0xca2);
    for (int i = 0; i < 5000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const mat4<T> view = look_at(c.eye, c.center, c.up);
        const mat4<T> cam = camera_to_world(view);
        // look_at's rows are unit and orthogonal to ~gamma_16 (normalize, cross products); a product
        // entry adds gamma_4; the translation column scales with |t| = |eye|.
        const LD e = length(cast<LD>(c.eye));
        const mat4<T> id = view * cam;
        for (std::size_t col = 0; col < 4; ++col)
            for (std::size_t r = 0; r < 4; ++r)
                CHECK(rota_test::abs_diff(id(r, col), r == col ? 1 : 0) <= gamma<T>(24) * (col == 3 ? e + 1 : 1));
        CHECK(orthonormality_error(view) <= gamma<T>(16));
        // -R^T t with t = -R eye: (R^T R - I) eye plus two rounded products.
        CHECK(length(cast<LD>(camera_position(view)) - cast<LD>(c.eye)) <= gamma<T>(24) * e);
        // The lecture's Cam columns: right, up, back, eye; forward is the unit direction to the target.
        const vec3<LD> f = normalize(cast<LD>(c.center) - cast<LD>(c.eye));
        CHECK(length(cast<LD>(camera_forward(view)) - f) <= gamma<T>(8));
        CHECK(camera_back(view) == -camera_forward(view));
        CHECK(xyz(cam.col[0]) == camera_right(view));
        CHECK(xyz(cam.col[1]) == camera_up(view));
        CHECK(xyz(cam.col[2]) == camera_back(view));
        CHECK(xyz(cam.col[3]) == camera_position(view));
        // The right axis is horizontal with respect to up, and up lies in the (up, forward) plane.
        CHECK(std::fabs(ld(dot(camera_right(view), normalize(c.up)))) <= gamma<T>(16));
        CHECK(dot(camera_up(view), c.up) > T(0));
    }
}

TEST_CASE_TEMPLATE("look_at's rotation is the transpose of look_rotation's (axis_angle.hpp), fallbacks included", T,
                   float, double) {
    rng g(0xcae);
    for (int i = 0; i < 10000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const mat3<T> from_view = transpose(linear_part(look_at(c.eye, c.center, c.up)));
        const mat3<T> from_quat = to_mat3(look_rotation(c.center - c.eye, c.up));
        // Two computations of the same frame, each within gamma_64 / sin(theta) of the exact one
        // (the roll's conditioning, see the GLM comparison above).
        const LD tol = 2 * (gamma<T>(64) / sin_angle(c.center - c.eye, c.up) + gamma<T>(24));
        for (std::size_t col = 0; col < 3; ++col)
            for (std::size_t r = 0; r < 3; ++r) CHECK(rota_test::abs_diff(from_view(r, col), from_quat(r, col)) <= tol);
    }
    // Straight down and straight up with up = +y: both pick screen-up -z and +z (right = +x).
    for (const T s : {T(-1), T(1)}) {
        const mat3<T> v = transpose(linear_part(look_at(vec3<T>{}, vec3<T>{0, s, 0}, vec3<T>{0, 1, 0})));
        const mat3<T> q = to_mat3(look_rotation(vec3<T>{0, s, 0}, vec3<T>{0, 1, 0}));
        CHECK(approx_equal(v, q, T(4) * epsilon<T>));
    }
}

TEST_CASE_TEMPLATE("look_at with up parallel to forward: GLM gives NaN, rota the documented top views", T, float,
                   double) {
    bool degenerate = false;
    // Looking straight down with up = +y: right = +x, screen up = -z (the top view of modelling tools).
    const mat4<T> down =
        rota_test::take(look_at_checked(vec3<T>{0, 5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK(degenerate);
    CHECK(approx_equal(down, mat4<T>::from_rows({1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, -5}, {0, 0, 0, 1}), T(0)));
    const mat4<T> gl_down = from_glm(glm::lookAt(glm::vec<3, T>(0, 5, 0), glm::vec<3, T>(0), glm::vec<3, T>(0, 1, 0)));
    CHECK(std::isnan(gl_down(0, 0)));  // glm#881: normalize(f x up) = normalize(0)
    // Looking straight up: right = +x, screen up = +z; up = -y gives the same views.
    const mat4<T> upward =
        rota_test::take(look_at_checked(vec3<T>{0, -5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK(degenerate);
    CHECK(approx_equal(upward, mat4<T>::from_rows({1, 0, 0, 0}, {0, 0, 1, 0}, {0, -1, 0, -5}, {0, 0, 0, 1}), T(0)));
    CHECK(look_at(vec3<T>{0, 5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, -3, 0}) == down);
    CHECK(look_at(vec3<T>{0, -5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, -1, 0}) == upward);
    // The fallback is the limit of the regular matrix as the camera comes over the pole from +z.
    const mat4<T> near_pole =
        rota_test::take(look_at_checked(vec3<T>{0, 5, T(5e-3)}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK_FALSE(degenerate);
    CHECK(max_diff(near_pole, down) <= 2e-3L);  // the view turns by the 1e-3 rad left to the pole
    // Left-handed: looking down with up = +y gives right = +x, screen up = +z (Unity's top view).
    const mat4<T> down_lh =
        rota_test::take(look_at_lh_checked(vec3<T>{0, 5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK(degenerate);
    CHECK(approx_equal(down_lh, mat4<T>::from_rows({1, 0, 0, 0}, {0, 0, 1, 0}, {0, -1, 0, 5}, {0, 0, 0, 1}), T(0)));
    // Any direction, up exactly or nearly (anti)parallel: a finite rigid view that looks at the target.
    rng g(0xca3);
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> eye = g.vec3_in(T(-10), T(10));
        const vec3<T> dir = g.unit_vec3<T>();
        const vec3<T> center = eye + dir * g.uniform(T(0.5), T(5));
        // up = +-k (center - eye), plus a perpendicular wobble of 2 epsilon: with the rounding of the
        // products, still below the 8 epsilon threshold.
        const vec3<T> wobble = any_perpendicular(dir) * (T(2) * epsilon<T>);
        for (const T k : {T(1), T(-1), T(4), T(-0.25)}) {
            const vec3<T> up = (center - eye) * k + wobble * (std::fabs(k) * length(center - eye));
            for (const bool lh : {false, true}) {
                degenerate = false;
                const mat4<T> v = lh ? rota_test::take(look_at_lh_checked(eye, center, up), degenerate)
                                     : rota_test::take(look_at_checked(eye, center, up), degenerate);
                CHECK(degenerate);
                CHECK(is_finite(v));
                CHECK(orthonormality_error(v) <= gamma<T>(16));
                const vec3<LD> f = normalize(cast<LD>(center) - cast<LD>(eye));
                const vec3<LD> looks = cast<LD>(lh ? camera_back(v) : camera_forward(v));
                CHECK(length(looks - f) <= gamma<T>(16));
                // The target is straight ahead: view-space (0, 0, -+distance).
                const vec3<LD> t = transform_point(ldm(v), cast<LD>(center));
                CHECK(std::fabs(t.x) + std::fabs(t.y) <= gamma<T>(32) * (length(cast<LD>(eye)) + 10));
            }
        }
    }
}

TEST_CASE_TEMPLATE("look_at just above the parallel threshold stays regular and rigid", T, float, double) {
    // sin(angle) = 1e-3 and 100 epsilon: no fallback, and the re-orthogonalised view is still rigid
    // to a few ulps (GLM's is off perpendicular by ~epsilon / sin(angle)).
    for (const T s : {T(1e-3), T(100) * epsilon<T>}) {
        const vec3<T> up{s, T(1), T(0)};
        bool degenerate = true;
        const mat4<T> v = rota_test::take(look_at_checked(vec3<T>{0, 5, 0}, vec3<T>{0, 0, 0}, up), degenerate);
        CHECK_FALSE(degenerate);
        CHECK(orthonormality_error(v) <= gamma<T>(16));
        // The right axis is f x up: (0, -1, 0) x (s, 1, 0) = (0, 0, s) -> +z.
        CHECK(approx_equal(camera_right(v), vec3<T>{0, 0, 1}, T(4) * epsilon<T>));
    }
}

TEST_CASE_TEMPLATE("look_at with eye == center, zero up, NaN and infinite input", T, ROTA_TEST_SCALARS) {
    bool degenerate = false;
    // eye == center: the camera looks down world -z (the identity orientation); the view is a translation.
    const vec3<T> eye{1, 2, 3};
    CHECK(rota_test::take(look_at_checked(eye, eye, vec3<T>{0, 1, 0}), degenerate) ==
          mat4<T>::from_rows({1, 0, 0, -1}, {0, 1, 0, -2}, {0, 0, 1, -3}, {0, 0, 0, 1}));
    CHECK(degenerate);
    // ... and with up = +z (parallel to that default direction) the fallback gives the same identity.
    CHECK(look_at(eye, eye, vec3<T>{0, 0, 1}) == look_at(eye, eye, vec3<T>{0, 1, 0}));
    // Left-handed: the default direction is +z, again the identity rotation.
    CHECK(rota_test::take(look_at_lh_checked(eye, eye, vec3<T>{0, 1, 0}), degenerate) ==
          mat4<T>::from_rows({1, 0, 0, -1}, {0, 1, 0, -2}, {0, 0, 1, -3}, {0, 0, 0, 1}));
    CHECK(degenerate);
    // up = 0 is taken as +y, and reported.
    const vec3<T> center{4, 0, -1};
    CHECK(rota_test::take(look_at_checked(eye, center, vec3<T>{}), degenerate) ==
          look_at(eye, center, vec3<T>{0, 1, 0}));
    CHECK(degenerate);
    (void)rota_test::take(look_at_checked(eye, center, vec3<T>{0, 1, 0}), degenerate);
    CHECK_FALSE(degenerate);
    // NaN or infinity anywhere: the all-NaN matrix, reported.
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (const vec3<T>& bad : {vec3<T>{nan, 0, 0}, vec3<T>{0, inf, 0}, vec3<T>{0, 0, -inf}}) {
        CHECK(all_nan(rota_test::take(look_at_checked(bad, center, vec3<T>{0, 1, 0}), degenerate)));
        CHECK(degenerate);
        CHECK(all_nan(look_at(eye, bad, vec3<T>{0, 1, 0})));
        CHECK(all_nan(look_at_lh(eye, center, bad)));
    }
    // Huge coordinates whose difference overflows still give the right direction.
    const T big = std::numeric_limits<T>::max() / T(2) * T(1.5);
    const mat4<T> far_apart =
        rota_test::take(look_at_checked(vec3<T>{-big, 0, 0}, vec3<T>{big, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK_FALSE(degenerate);
    CHECK(camera_forward(far_apart) == vec3<T>{1, 0, 0});
}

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
            zo ? perspective_zo(p.fovy, p.aspect, p.n, p.f) : perspective(p.fovy, p.aspect, p.n, p.f), vp, p};
}
// A random point inside the view frustum of `s`, at view depth in [near, far].
template <class T>
vec3<T> point_in_frustum(rng& g, const scene<T>& s) {
    const LD d = ld(s.lens_.n) + (ld(s.lens_.f) - ld(s.lens_.n)) * ld(g.uniform(0.0, 1.0));
    const LD th = std::tan(ld(s.lens_.fovy) / 2);
    const vec3<LD> v{ld(g.uniform(T(-1), T(1))) * th * ld(s.lens_.aspect) * d, ld(g.uniform(T(-1), T(1))) * th * d, -d};
    return cast<T>(transform_point(inverse(ldm(s.view)), v));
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
    const vec4<LD> c = ldm(proj) * (ldm(m) * p4);
    const vec4<LD> dc = gamma<T>(8) * (absm(proj) * (absm(m) * abs(p4)));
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
    const mat4<LD> a = ldm(proj) * ldm(m);
    const rota_test::inverse_ld<4> exact = rota_test::invert_ld(rota_test::to_ld(a));
    mat4<LD> inv{}, inv_err{};
    const mat4<LD> s = absm(proj) * absm(m);
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            inv(i, j) = exact.inverse[i][j];
            inv_err(i, j) = gamma<T>(12) *
                            (exact.adjugate_scale[i][j] + std::fabs(exact.inverse[i][j]) * exact.det_scale) /
                            std::fabs(exact.det);
        }
    const mat4<LD> abs_inv = absm(inv);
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

TEST_CASE_TEMPLATE("project and project_zo match glm::projectNO / projectZO on 10^4 random points", T, float, double) {
    rng g(0xca7);
    for (int i = 0; i < 10000; ++i) {
        for (const bool zo : {false, true}) {
            const scene<T> s = random_scene<T>(g, zo);
            const vec3<T> p = point_in_frustum(g, s);
            const vec3<T> ours =
                zo ? project_zo(p, s.view, s.proj, s.viewport) : project(p, s.view, s.proj, s.viewport);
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

TEST_CASE_TEMPLATE("unproject and unproject_zo match glm::unProjectNO / unProjectZO on 10^4 random window points", T,
                   float, double) {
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
                zo ? unproject_zo(win, s.view, s.proj, s.viewport) : unproject(win, s.view, s.proj, s.viewport);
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
            const vec3<T> win = zo ? project_zo(p, s.view, s.proj, s.viewport) : project(p, s.view, s.proj, s.viewport);
            const vec3<T> back =
                zo ? unproject_zo(win, s.view, s.proj, s.viewport) : unproject(win, s.view, s.proj, s.viewport);
            // The window point is off by at most project's bound; unproject maps that error through
            // its Jacobian, and adds its own.
            const projected<T> pe = project_exact(p, s.view, s.proj, s.viewport, zo);
            const unprojected<T> ue = unproject_exact(win, s.view, s.proj, s.viewport, zo);
            const vec4<LD> propagated = absm(to_mat4(ue.jacobian)) * to_vec4(pe.bound, 0.0L);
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
    CHECK(all_nan_v(pixel_to_ndc(vec4<T>{0, 0, 0, 480}, vec2<T>{1, 1})));
    CHECK(all_nan_v(pixel_to_ndc(vec4<T>{0, 0, 640, 0}, vec2<T>{1, 1})));
    CHECK(all_nan_v(ndc_to_pixel(vec4<T>{5, 6, 0, 0}, vec2<T>{T(0.5), T(0.5)})));
    CHECK(all_nan_v(ndc_to_pixel(vec4<T>{5, 6, 10, std::numeric_limits<T>::quiet_NaN()}, vec2<T>{T(0.5), T(0.5)})));
    const mat4<T> p = perspective(T(1), T(1), T(0.1), T(10));
    CHECK(all_nan_v(unproject(vec3<T>{1, 1, T(0.5)}, mat4<T>{}, p, vec4<T>{0, 0, 0, 0})));
    CHECK(all_nan_v(unproject_zo(vec3<T>{1, 1, T(0.5)}, mat4<T>{}, p, vec4<T>{0, 0, 100, 0})));
    CHECK(all_nan_v(project(vec3<T>{0, 0, -1}, mat4<T>{}, p, vec4<T>{7, 8, 0, 0})));
    CHECK(all_nan_v(project_zo(vec3<T>{0, 0, -1}, mat4<T>{}, p, vec4<T>{7, 8, 10, 0})));
    CHECK(all_nan_v(screen_ray(mat4<T>{}, p, vec4<T>{0, 0, 0, 0}, vec2<T>{0, 0}).direction));
    CHECK(
        all_nan_v(drag_to_world(mat4<T>{}, p, vec4<T>{0, 0, 100, 0}, vec3<T>{0, 0, -1}, vec2<T>{0, 0}, vec2<T>{1, 1})));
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
        {perspective_zo(p.fovy, p.aspect, p.n, p.f), 0, 1, kind::perspective, false},
        {perspective_reverse_z(p.fovy, p.aspect, p.n, p.f), 1, 0, kind::perspective, false},
        {infinite_perspective(p.fovy, p.aspect, p.n), -1, 0.98L, kind::perspective, false},
        {infinite_perspective_zo(p.fovy, p.aspect, p.n), 0, 0.99L, kind::perspective, false},
        {infinite_perspective_reverse_z(p.fovy, p.aspect, p.n), 1, 0.01L, kind::perspective, false},
        {frustum(l * p.n, r * p.n, b * p.n, t * p.n, p.n, p.f), -1, 1, kind::perspective, false},
        {ortho(-half * p.aspect, half * p.aspect, -half, half, p.n, p.f), -1, 1, kind::parallel, false},
        {ortho_zo(l * half, r * half, b * half, t * half, p.n, p.f), 0, 1, kind::parallel, false},
        {ortho_reverse_z(-half, half, -half, half, p.n, p.f), 1, 0, kind::parallel, false},
        {perspective_lh_zo(p.fovy, p.aspect, p.n, p.f), 0, 1, kind::perspective, true},
        {infinite_perspective_lh_reverse_z(p.fovy, p.aspect, p.n), 1, 0.01L, kind::perspective, true},
        {ortho_lh(-half, half, -half * p.aspect, half * p.aspect, p.n, p.f), -1, 1, kind::parallel, true},
    };
}
// The exact world point of NDC (x, y, z) under view V and projection P (long double, general inverses).
template <class T>
vec3<LD> world_of_ndc(const mat4<T>& view, const mat4<T>& proj, const vec2<LD>& ndc, LD z) {
    const vec4<LD> v = inverse(ldm(proj)) * vec4<LD>{ndc.x, ndc.y, z, 1};
    return transform_point(inverse(ldm(view)), xyz(v) / v.w);
}
// Exact pixel position (y down) of a world point.
template <class T>
vec2<LD> pixel_of(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& vp, const vec3<LD>& x) {
    const vec4<LD> c = ldm(proj) * (ldm(view) * to_vec4(x, 1.0L));
    return ndc_to_pixel(cast<LD>(vp), vec2<LD>{c.x / c.w, c.y / c.w});
}
}  // namespace

// The references below are long double computations of the same size as the function's own: they
// are only a reference for float and double.
TEST_CASE_TEMPLATE("screen_ray contains the pixel's points at the near and far planes, for every projection", T, float,
                   double) {
    rng g(0xcab);
    LD worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const camera_input<T> c = random_camera<T>(g);
        const vec4<T> vp{g.uniform(T(-50), T(50)), g.uniform(T(-50), T(50)), g.uniform(T(100), T(4000)),
                         g.uniform(T(100), T(4000))};
        const vec2<T> px{vp.x + g.uniform(T(0), T(1)) * vp.z, vp.y + g.uniform(T(0), T(1)) * vp.w};
        const vec2<LD> ndc = pixel_to_ndc(cast<LD>(vp), cast<LD>(px));
        for (const projection_case<T>& pc : projection_cases<T>(g)) {
            const mat4<T> view = pc.lh ? look_at_lh(c.eye, c.center, c.up) : look_at(c.eye, c.center, c.up);
            const ray<T> r = pc.lh ? screen_ray_lh(view, pc.proj, vp, px) : screen_ray(view, pc.proj, vp, px);
            CHECK(std::fabs(ld(length(r.direction)) - 1) <= gamma<T>(8));
            // Into the scene: along the camera's viewing direction.
            CHECK(dot(r.direction, pc.lh ? camera_back(view) : camera_forward(view)) > T(0));
            const vec3<LD> o = cast<LD>(r.origin), d = normalize(cast<LD>(r.direction));
            // Error budget (first order): the origin is off by the view's non-orthonormality times
            // |t| plus a few roundings; the direction by the rounding of the pixel's NDC (gamma_3 (|ndc|
            // + 1) <= 3 gamma_4, scaled by the half-extents 1 / P00, 1 / P11), of proj^-1 and of the
            // products (gamma_24), and by the non-orthonormality of the view.
            const LD rigid = orthonormality_error(view);
            const LD t_view = length(xyz(ldm(view).col[3]));
            const LD spread = 3 * gamma<T>(4) * (1 / std::fabs(ld(pc.proj(0, 0))) + 1 / std::fabs(ld(pc.proj(1, 1))));
            const vec3<LD> o_view = transform_point(ldm(view), o);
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
                CHECK(r.origin == camera_position(view));  // rays from the eye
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
            const mat4<T> view = pc.lh ? look_at_lh(c.eye, c.center, c.up) : look_at(c.eye, c.center, c.up);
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
            const vec4<LD> clip = ldm(pc.proj) * (ldm(view) * to_vec4(a, 1.0L));
            const vec4<LD> clip_scale = absm(pc.proj) * (absm(view) * to_vec4(abs(a), 1.0L));
            const LD rel_t = gamma<T>(8) * clip_scale.w / std::fabs(clip.w) + gamma<T>(16) + 2 * rigid;
            // Jacobian of the pixel position: d pixel / d x = (vp / 2) (P V)_xy - ndc (P V)_w) / w.
            const mat4<LD> pv = ldm(pc.proj) * ldm(view);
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
        const vec3<LD> a_view = transform_point(ldm(view), a);
        const mat4<LD> pl = ldm(proj);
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
        const vec4<LD> clip_scale = absm(proj) * (absm(view) * to_vec4(abs(a), 1.0L));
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
    CHECK(all_nan_v(drag_to_world(view, mat4<T>::zero(), vp, vec3<T>{0, 0, -2}, from, to)));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(drag_to_world(view, proj, vp, vec3<T>{nan, 0, -2}, from, to)));
    CHECK(!is_finite(screen_ray(view, mat4<T>::zero(), vp, from).direction));
    CHECK(!is_finite(screen_ray(view, proj, vp, vec2<T>{nan, 1}).direction));
    // Points at infinite depth have no finite unprojection; the ray still exists.
    const mat4<T> inf_rev = infinite_perspective_reverse_z(T(1), T(1), T(0.1));
    CHECK(!is_finite(unproject_zo(vec3<T>{50, 50, 0}, view, inf_rev, vp)));
    CHECK(is_finite(screen_ray(view, inf_rev, vp, vec2<T>{50, 50}).direction));
    CHECK(approx_equal(screen_ray(view, inf_rev, vp, vec2<T>{50, 50}).direction, vec3<T>{0, 0, -1}, T(4) * epsilon<T>));
    // project of a point behind the eye: mirrored, as GLM.
    const vec3<T> behind = project(vec3<T>{1, 0, 2}, view, proj, vp);
    CHECK(behind.x < T(50));
}
