// SPDX-License-Identifier: MIT
// Tests of rota/view/camera.hpp against GLM (lookAt, lookAtLH) and long double recomputation: the view
// matrix, the camera frame (View Cam = I, camera position), the fallbacks and every degenerate input.
// Tolerances are first-order rounding-error bounds (Higham's gamma_n = n u / (1 - n u) for n roundings
// in sequence), computed per case in long double from the inputs; near up || forward the bound carries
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

// constexpr where C++17 allows it.
static_assert(camera_position(mat4d::from_rows({1, 0, 0, -1}, {0, 1, 0, -2}, {0, 0, 1, -3}, {0, 0, 0, 1})) ==
              vec3d{1, 2, 3});
static_assert(camera_forward(mat4d{}) == vec3d{0, 0, -1} && camera_back(mat4d{}) == vec3d{0, 0, 1});
static_assert(camera_right(mat4d{}) == vec3d{1, 0, 0} && camera_up(mat4d{}) == vec3d{0, 1, 0});
static_assert(camera_to_world(mat4d{}) == mat4d{});

namespace {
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
}  // namespace

// ---- look_at ----------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("look_at matches glm::lookAt and, with handedness::left, glm::lookAtLH on 10^4 random cameras", T,
                   float, double) {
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
            const mat4<T> r = look_at(c.eye, c.center, c.up, lh ? handedness::left : handedness::right);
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
            const mat4<T> flagged = rota_test::take(
                look_at_checked(c.eye, c.center, c.up, lh ? handedness::left : handedness::right), degenerate);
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
        // -R^T t both ways (bit for bit unless contracted): each a dot of a unit column with t, within
        // gamma_3 |t|: k = 2 gamma_3, scale = |t|.
        const LD t_length = length(xyz(cast<LD>(view).col[3]));
        if (!rota_test::same_unless_contracted(xyz(cam.col[3]), camera_position(view), 2 * gamma<T>(3) * t_length)) {
            CHECK(xyz(cam.col[3]) == camera_position(view));  // the first failing case only
            break;
        }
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
    CHECK(max_error(near_pole, down) <= 2e-3L);  // the view turns by the 1e-3 rad left to the pole
    // Left-handed: looking down with up = +y gives right = +x, screen up = +z (Unity's top view).
    const mat4<T> down_lh = rota_test::take(
        look_at_checked(vec3<T>{0, 5, 0}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0}, handedness::left), degenerate);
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
                const mat4<T> v = rota_test::take(
                    look_at_checked(eye, center, up, lh ? handedness::left : handedness::right), degenerate);
                CHECK(degenerate);
                CHECK(is_finite(v));
                CHECK(orthonormality_error(v) <= gamma<T>(16));
                const vec3<LD> f = normalize(cast<LD>(center) - cast<LD>(eye));
                const vec3<LD> looks = cast<LD>(lh ? camera_back(v) : camera_forward(v));
                CHECK(length(looks - f) <= gamma<T>(16));
                // The target is straight ahead: view-space (0, 0, -+distance).
                const vec3<LD> t = transform_point(cast<LD>(v), cast<LD>(center));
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
    CHECK(rota_test::take(look_at_checked(eye, eye, vec3<T>{0, 1, 0}, handedness::left), degenerate) ==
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
        CHECK(all_nan(look_at(eye, center, bad, handedness::left)));
    }
    // Huge coordinates whose difference overflows still give the right direction.
    const T big = std::numeric_limits<T>::max() / T(2) * T(1.5);
    const mat4<T> far_apart =
        rota_test::take(look_at_checked(vec3<T>{-big, 0, 0}, vec3<T>{big, 0, 0}, vec3<T>{0, 1, 0}), degenerate);
    CHECK_FALSE(degenerate);
    CHECK(camera_forward(far_apart) == vec3<T>{1, 0, 0});
}
