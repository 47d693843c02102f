// SPDX-License-Identifier: MIT
// Tests of rota/view/frustum.hpp for every clip convention rota's projections build (perspective,
// infinite, off-centre frustum and orthographic; [-1, 1], [0, 1] and reverse-Z; right- and left-handed
// views): random points classified in clip space (M (p, 1) against -w <= x, y <= w and the depth
// range, in long double) against is_inside; the planes against the frustum's geometric planes
// derived from the projection's parameters (glFrustum / glOrtho semantics); spheres against those
// geometric planes; boxes against their eight corners in clip space; the wrong depth convention
// misclassifying (glm#716); infinite far planes; NaN and bad input.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/view/camera.hpp>
#include <rota/view/frustum.hpp>
#include <rota/view/projection.hpp>
#include <string>
#include <vector>

#include "support/test.hpp"
#include "support/view_cases.hpp"

using namespace rota;
using rota_test::ld;
using rota_test::rng;

namespace {
using vld = vec3<long double>;
using v4ld = vec4<long double>;

enum class kind { perspective, infinite, frustum, ortho };

// One projection family and convention: its builder, clip depth and view handedness.
struct convention {
    std::string name;
    kind shape;
    clip_depth depth;
    bool lh;
};
// Every family in every convention: 4 x 3 x 2.
std::vector<convention> all_conventions() {
    std::vector<convention> v;
    const char* const shapes[] = {"perspective", "infinite_perspective", "frustum", "ortho"};
    const char* const depth_names[] = {"minus_one_to_one", "zero_to_one", "one_to_zero"};
    for (int k = 0; k < 4; ++k)
        for (int d = 0; d < 3; ++d)
            for (const bool lh : {false, true})
                v.push_back({std::string(shapes[k]) + "(..., " + depth_names[d] + (lh ? ", left)" : ", right)"),
                             static_cast<kind>(k), static_cast<clip_depth>(d), lh});
    return v;
}
const std::vector<convention> conventions = all_conventions();

// A camera and a lens: the box l, r, b, t (on the near plane, or the orthographic box), near, far.
template <class T>
struct setup {
    mat4<T> view, projection;
    T l, r, b, t, n, f;
};

template <class T>
setup<T> make(const convention& c, rng& g) {
    setup<T> s;
    const rota_test::camera_input<T> cam = rota_test::random_camera<T>(g);
    s.view = look_at(cam.eye, cam.center, cam.up, c.lh ? handedness::left : handedness::right);
    const rota_test::lens<T> lens = rota_test::random_lens<T>(g);
    s.n = lens.n;
    s.f = c.shape == kind::infinite ? std::numeric_limits<T>::infinity() : (c.shape == kind::ortho ? T(20) : lens.f);
    const T ty = std::tan(lens.fovy / 2);
    s.t = c.shape == kind::ortho ? T(3) * ty : s.n * ty;
    s.b = -s.t;
    s.r = s.t * lens.aspect;
    s.l = -s.r;
    if (c.shape == kind::frustum) {  // off-centre
        s.l = s.n * g.uniform(T(-1.5), T(0.2));
        s.r = s.l + s.n * g.uniform(T(0.3), T(2));
        s.b = s.n * g.uniform(T(-1.5), T(0.2));
        s.t = s.b + s.n * g.uniform(T(0.3), T(2));
    }
    const clip_depth d = c.depth;
    const handedness h = c.lh ? handedness::left : handedness::right;
    switch (c.shape) {
        case kind::perspective:
            s.projection = perspective(lens.fovy, lens.aspect, s.n, s.f, d, h);
            break;
        case kind::infinite:
            s.projection = infinite_perspective(lens.fovy, lens.aspect, s.n, d, h);
            break;
        case kind::frustum:
            s.projection = frustum(s.l, s.r, s.b, s.t, s.n, s.f, d, h);
            break;
        case kind::ortho:
            s.projection = ortho(s.l, s.r, s.b, s.t, s.n, s.f, d, h);
            break;
    }
    return s;
}

// The six combinations of the rows r_i of M whose products with (p, 1) must be >= 0, in
// frustum_planes' order (left, right, bottom, top, near, far), from the clip-space inequalities; with
// `absolute` the same sums of |rows| (every difference becomes a sum), the scale of their rounding.
std::array<v4ld, 6> plane_rows(const v4ld* r, clip_depth depth, bool absolute) {
    const long double s = absolute ? 1 : -1;
    const v4ld sum = r[3] + r[2], difference = r[3] + s * r[2];
    v4ld near_k = sum, far_k = difference;
    if (depth == clip_depth::zero_to_one) near_k = r[2];
    if (depth == clip_depth::one_to_zero) near_k = difference, far_k = r[2];
    return {r[3] + r[0], r[3] + s * r[0], r[3] + r[1], r[3] + s * r[1], near_k, far_k};
}
template <class M>
std::array<v4ld, 4> rows_of(const M& m) {
    const mat4<long double> ml = cast<long double>(m);
    return {row(ml, 0), row(ml, 1), row(ml, 2), row(ml, 3)};
}

// The six clip-space inequalities of M (p, 1) in long double: the values that must be >= 0, and the
// scale of their rounding in rota's planes: the combination of two rows (u each), the normalisation
// (a few u) and the evaluation in T (gamma_4 of |n| |p| + |d|), all within 32u times |r3| + |r_k|
// against (|p|, 1).
struct clip_values {
    long double value[6], scale[6];
};
template <class T>
clip_values clip_of(const mat4<T>& m, const vec3<T>& p, clip_depth depth) {
    const v4ld q{ld(p.x), ld(p.y), ld(p.z), 1}, qa{std::fabs(ld(p.x)), std::fabs(ld(p.y)), std::fabs(ld(p.z)), 1};
    const std::array<v4ld, 4> r = rows_of(m);
    std::array<v4ld, 4> ra;
    for (std::size_t i = 0; i < 4; ++i) ra[i] = abs(r[i]);
    const std::array<v4ld, 6> k = plane_rows(r.data(), depth, false), ka = plane_rows(ra.data(), depth, true);
    clip_values c;
    for (std::size_t i = 0; i < 6; ++i) {
        c.value[i] = dot(k[i], q);
        c.scale[i] = dot(ka[i], qa);
    }
    return c;
}

// The frustum's planes from the lens and the view, in long double: in view space x >= l (-z) / n and
// friends for a perspective (glFrustum), x >= l for an orthographic box (glOrtho); then to the world
// by the view's rigid inverse. Normalised.
template <class T>
std::array<plane<long double>, 6> geometric_planes(const setup<T>& s, const convention& c) {
    const long double l = ld(s.l), r = ld(s.r), b = ld(s.b), t = ld(s.t), n = ld(s.n), f = ld(s.f);
    const long double z = c.lh ? 1 : -1;  // the view-space direction of sight along z
    std::array<v4ld, 6> v;
    if (c.shape == kind::ortho) {
        v = {v4ld{1, 0, 0, -l}, v4ld{-1, 0, 0, r}, v4ld{0, 1, 0, -b},
             v4ld{0, -1, 0, t}, v4ld{0, 0, z, -n}, v4ld{0, 0, -z, f}};
    } else {
        // x >= l (z_sight) / n with z_sight = z * z_view: x - (l / n) z z_view >= 0.
        v = {v4ld{1, 0, -z * l / n, 0}, v4ld{-1, 0, z * r / n, 0},
             v4ld{0, 1, -z * b / n, 0}, v4ld{0, -1, z * t / n, 0},
             v4ld{0, 0, z, -n},         c.shape == kind::infinite ? v4ld{0, 0, 0, 1} : v4ld{0, 0, -z, f}};
    }
    const mat4<long double> view = cast<long double>(s.view);
    const mat3<long double> rot = linear_part(view);
    const vld trans = translation_part(view);
    std::array<plane<long double>, 6> out;
    for (std::size_t i = 0; i < 6; ++i) {
        const vld nv = xyz(v[i]);
        const long double len = length(nv);
        if (len == 0) {
            out[i] = {vld{0, 0, 0}, 1};
            continue;
        }
        out[i] = {transpose(rot) * nv / len, (v[i].w + dot(nv, trans)) / len};
    }
    return out;
}
}  // namespace

TEST_CASE_TEMPLATE("is_inside(f, p) agrees with the clip-space classification, every convention; 24 x 20 x 500 points",
                   T, float, double) {
    rng g(0xf701);
    const long double u = rota_test::unit_roundoff<T>;
    for (const convention& c : conventions) {
        long double agree = 0, skipped = 0, wrong_convention = 0;
        for (int camera = 0; camera < 20; ++camera) {
            const setup<T> s = make<T>(c, g);
            const mat4<T> m = s.projection * s.view;
            const view_frustum<T> f = frustum_planes(m, c.depth, c.lh ? handedness::left : handedness::right);
            // The handedness does not change the planes.
            const view_frustum<T> other = frustum_planes(m, c.depth, c.lh ? handedness::right : handedness::left);
            for (int k = 0; k < 6; ++k) {
                CHECK(f.planes[k].normal == other.planes[k].normal);
                CHECK(f.planes[k].d == other.planes[k].d);
            }
            const clip_depth wrong =
                c.depth == clip_depth::minus_one_to_one ? clip_depth::zero_to_one : clip_depth::minus_one_to_one;
            const view_frustum<T> f_wrong = frustum_planes(m, wrong);
            const vec3<T> eye = camera_position(s.view);
            const T reach = c.shape == kind::ortho ? T(25) : (std::fmin(s.f, T(50)) + s.n);
            for (int i = 0; i < 500; ++i) {
                const vec3<T> p = eye + g.vec3_in(-reach, reach) * (i % 4 == 0 ? T(0.05) : T(1));
                const clip_values cv = clip_of(m, p, c.depth);
                bool inside = true, near_boundary = false;
                for (int k = 0; k < 6; ++k) {
                    inside = inside && cv.value[k] >= 0;
                    near_boundary = near_boundary || std::fabs(cv.value[k]) <= 32 * u * cv.scale[k];
                }
                if (near_boundary) {
                    ++skipped;
                    continue;
                }
                CHECK_MESSAGE(is_inside(f, p) == inside, c.name, " at ", p);
                agree += is_inside(f, p) == inside;
                wrong_convention += is_inside(f_wrong, p) != inside;
            }
        }
        MESSAGE(std::string(c.name) << ": " << double(agree) << " points agree, " << double(skipped)
                                    << " on a boundary skipped; the wrong depth convention misclassifies "
                                    << double(wrong_convention));
        // The glm#716 bug is visible, except for infinite reverse-Z, where [-1, 1]'s near plane r3 + r2
        // (z_view <= n) and far plane r3 - r2 (the true near plane) happen to bound the same region.
        if (!(c.shape == kind::infinite && c.depth == clip_depth::one_to_zero)) CHECK(wrong_convention > 0);
    }
}

TEST_CASE_TEMPLATE("the planes are the frustum's geometric planes (glFrustum / glOrtho semantics), every convention", T,
                   float, double) {
    rng g(0xf702);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (const convention& c : conventions) {
        for (int camera = 0; camera < 50; ++camera) {
            const setup<T> s = make<T>(c, g);
            const mat4<T> m = s.projection * s.view;
            const view_frustum<T> f = frustum_planes(m, c.depth);
            const std::array<plane<long double>, 6> ref = geometric_planes(s, c);
            // Cancellation: kappa = |(|r3| + |r_k|)| / |r3 +- r_k| over the normal part, with |M| bounded
            // by |P| |V| (the product's rounding): the normal is within (16 kappa + 8) u, d within that
            // times |d| plus the rounding of the w part, 16u (|r3| + |r_k|)_w / |r3 +- r_k|.
            const std::array<v4ld, 4> r = rows_of(m),
                                      ra = rows_of(rota_test::abs_ld(s.projection) * rota_test::abs_ld(s.view));
            const std::array<v4ld, 6> comb = plane_rows(r.data(), c.depth, false),
                                      scale = plane_rows(ra.data(), c.depth, true);
            for (std::size_t k = 0; k < 6; ++k) {
                if (ref[k].normal == vld{0, 0, 0}) {  // the infinite far plane: every point passes
                    CHECK(length(cast<long double>(f.planes[k].normal)) <= 1);
                    CHECK(f.planes[k].d > 0);
                    continue;
                }
                const long double size = length(xyz(comb[k]));
                const long double kappa = length(xyz(scale[k])) / size;
                const long double nb = (16 * kappa + 8) * u;
                const long double db = nb * std::fabs(ref[k].d) + 16 * u * scale[k].w / size + 8 * u;
                const long double en = rota_test::max_error(f.planes[k].normal, ref[k].normal);
                const long double ed = std::fabs(ld(f.planes[k].d) - ref[k].d);
                worst = std::fmax(worst, en / nb);
                CHECK_MESSAGE(en <= nb, c.name, " plane ", k);
                CHECK_MESSAGE(ed <= db, c.name, " plane ", k);
            }
        }
    }
    MESSAGE("planes vs geometry: worst normal error / bound = " << double(worst));
}

TEST_CASE_TEMPLATE("spheres against the geometric planes; boxes against their corners in clip space", T, float,
                   double) {
    rng g(0xf703);
    const long double u = rota_test::unit_roundoff<T>;
    long double spheres = 0, boxes = 0, culled = 0;
    for (const convention& c : conventions) {
        for (int camera = 0; camera < 10; ++camera) {
            const setup<T> s = make<T>(c, g);
            const mat4<T> m = s.projection * s.view;
            const view_frustum<T> f = frustum_planes(m, c.depth);
            const std::array<plane<long double>, 6> ref = geometric_planes(s, c);
            const vec3<T> eye = camera_position(s.view);
            const T reach = c.shape == kind::ortho ? T(25) : (std::fmin(s.f, T(50)) + s.n);
            for (int i = 0; i < 300; ++i) {
                const vec3<T> center = eye + g.vec3_in(-reach, reach);
                const T radius = g.uniform(T(0), reach / T(4));
                bool outside = false, inside = true, unsure = false;
                for (std::size_t k = 0; k < 6; ++k) {
                    const long double dist = dot(ref[k].normal, cast<long double>(center)) + ref[k].d;
                    const long double tol = 1e-3L * (length(cast<long double>(center)) + std::fabs(ref[k].d) + 1);
                    outside = outside || dist < -ld(radius);
                    inside = inside && dist >= ld(radius);
                    unsure = unsure || std::fabs(dist + ld(radius)) <= tol || std::fabs(dist - ld(radius)) <= tol;
                }
                if (unsure) continue;
                ++spheres;
                culled += outside;
                CHECK(is_outside(f, center, radius) == outside);
                CHECK(is_inside(f, center, radius) == inside);
            }
            for (int i = 0; i < 300; ++i) {
                const vec3<T> lo = eye + g.vec3_in(-reach, reach), hi = lo + g.vec3_in(T(0), reach / T(3));
                bool inside = true, outside = false, unsure = false;
                bool out_of_plane[6] = {true, true, true, true, true, true};
                for (int corner = 0; corner < 8; ++corner) {
                    const vec3<T> p{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
                    const clip_values cv = clip_of(m, p, c.depth);
                    for (int k = 0; k < 6; ++k) {
                        inside = inside && cv.value[k] >= 0;
                        out_of_plane[k] = out_of_plane[k] && cv.value[k] < 0;
                        unsure = unsure || std::fabs(cv.value[k]) <= 64 * u * cv.scale[k];
                    }
                }
                for (const bool o : out_of_plane) outside = outside || o;
                if (unsure) continue;
                ++boxes;
                CHECK(is_outside(f, lo, hi) == outside);
                CHECK(is_inside(f, lo, hi) == inside);
            }
        }
    }
    MESSAGE(double(spheres) << " spheres (" << double(culled) << " culled), " << double(boxes) << " boxes checked");
}

TEST_CASE_TEMPLATE("frustum: infinite far planes, NaN, bad spheres and boxes", T, float, double) {
    const mat4<T> view = look_at(vec3<T>{0, 0, 5}, vec3<T>{0, 0, 0}, vec3<T>{0, 1, 0});
    for (const clip_depth d : {clip_depth::minus_one_to_one, clip_depth::zero_to_one, clip_depth::one_to_zero}) {
        const mat4<T> p = d == clip_depth::minus_one_to_one ? infinite_perspective(T(1), T(1.5), T(0.1))
                          : d == clip_depth::zero_to_one
                              ? infinite_perspective(T(1), T(1.5), T(0.1), clip_depth::zero_to_one)
                              : infinite_perspective(T(1), T(1.5), T(0.1), clip_depth::one_to_zero);
        const view_frustum<T> f = frustum_planes(p * view, d);
        // Far along the view: inside however far; behind the camera: outside.
        CHECK(is_inside(f, vec3<T>{0, 0, T(-1e6)}));
        CHECK_FALSE(is_inside(f, vec3<T>{0, 0, T(6)}));
        // The far plane has a zero normal and d = 1: every point passes it.
        CHECK(f.planes[5].normal == vec3<T>{0, 0, 0});
        CHECK(f.planes[5].d == T(1));
    }
    const T nan = rota_test::nan_v<T>();
    const view_frustum<T> f = frustum_planes(perspective(T(1), T(1), T(0.1), T(10)) * view);
    const view_frustum<T> f_nan = frustum_planes(detail::all_nan<mat4<T>>());
    CHECK_FALSE(is_inside(f_nan, vec3<T>{0, 0, 0}));
    CHECK_FALSE(is_inside(f_nan, vec3<T>{0, 0, 0}, T(1)));
    CHECK_FALSE(is_outside(f_nan, vec3<T>{0, 0, 0}, T(1)));
    CHECK_FALSE(is_inside(f_nan, vec3<T>{0, 0, 0}, vec3<T>{1, 1, 1}));
    CHECK_FALSE(is_outside(f_nan, vec3<T>{0, 0, 0}, vec3<T>{1, 1, 1}));
    CHECK(is_inside(f, vec3<T>{0, 0, 0}));
    CHECK_FALSE(is_inside(f, vec3<T>{nan, 0, 0}));
    CHECK_FALSE(is_inside(f, vec3<T>{0, 0, 0}, T(-1)));
    CHECK_FALSE(is_outside(f, vec3<T>{0, 0, 100}, T(-1)));
    CHECK_FALSE(is_outside(f, vec3<T>{0, 0, 100}, nan));
    CHECK(is_outside(f, vec3<T>{0, 0, 100}, T(1)));
    CHECK_FALSE(is_outside(f, vec3<T>{1, 1, 100}, vec3<T>{0, 0, 101}));  // lo > hi: no answer
    CHECK(is_outside(f, vec3<T>{0, 0, 100}, vec3<T>{1, 1, 101}));
    CHECK(is_inside(f, vec3<T>{-T(0.1), -T(0.1), -T(0.1)}, vec3<T>{T(0.1), T(0.1), T(0.1)}));
    CHECK(signed_distance(f.planes[4], vec3<T>{0, 0, T(4.9)}) == doctest::Approx(0).epsilon(1e-5));
}
