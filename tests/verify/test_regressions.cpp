// SPDX-License-Identifier: MIT
// Regression tests of the bugs found by the verification harness (tests/verify) and listed in
// issue 13, one test case each, with the failing input as the harness printed it (hex floats). The
// bounds are those the headers state (each test says which).
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <rota/rota.hpp>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::ld;

namespace {
template <class T>
constexpr long double u = static_cast<long double>(std::numeric_limits<T>::epsilon()) / 2;

// The angle between the rotations of two quaternions, in long double (any lengths).
template <class T>
long double angle_ld(const quat<T>& a, const quat<T>& b) {
    return angle_between(normalize(cast<long double>(a)), normalize(cast<long double>(b)));
}
// |x - y| <= tol |y|, in long double.
bool close(long double x, long double y, long double tol) {
    return std::fabs(x - y) <= tol * std::fabs(y);
}
template <class V>
bool all_nan(const V& v) {
    for (std::size_t i = 0; i < V::dimension; ++i)
        if (!std::isnan(v[i])) return false;
    return true;
}
}  // namespace

// ---- the list ----------------------------------------------------------------------------------

TEST_CASE("#1 nlerp keeps the sign of t below 0: nlerp(I, Rz(1), -1) = normalize(2 I - Rz(1))") {
    const quatd q1{}, q2 = rotation_z(1.0);
    const quatd n = nlerp(q1, q2, -1.0);
    CHECK(close(ld(angle(n)), 2 * std::atan2(std::sin(0.5L), 2 - std::cos(0.5L)), 1e-14L));
    CHECK(n.z < 0);  // -0.81 rad about z, not +0.33 rad
    CHECK(approx_equal(n, normalize(2.0 * q1 - q2), 4 * std::numeric_limits<double>::epsilon()));
    // Keys on opposite sides: t < 0 flips q2, not t.
    CHECK(approx_equal(nlerp(q1, -q2, -1.0), n, 4 * std::numeric_limits<double>::epsilon()));
}

TEST_CASE_TEMPLATE("#2 #3 rotation_spline: no NaN between its keys, and C2 at the knots", T, float, double) {
    // I, Rx(1), Rx(1) Ry(1) at 0, 0.01, 1 (the fixed-point iteration diverged).
    const T times[] = {T(0), T(0.01), T(1)};
    const quat<T> keys[] = {quat<T>{}, rotation_x(T(1)), rotation_x(T(1)) * rotation_y(T(1))};
    const rotation_spline<T> s(times, keys, 3);
    CHECK(s.valid());
    CHECK(s.is_c2());
    for (const T t : {T(0.005), T(0.5), T(0.9)}) {
        CHECK(is_finite(s(t)));
        CHECK(is_finite(s.angular_velocity(t)));
        CHECK(is_finite(s.angular_acceleration(t)));
    }
    // At times 0, 0.02, 1 the unconverged iteration left the acceleration jumping at the knot.
    const T times2[] = {T(0), T(0.02), T(1)};
    const rotation_spline<T> s2(times2, keys, 3);
    CHECK(s2.is_c2());
    const T before = std::nextafter(times2[1], T(0));
    const vec3<T> a0 = s2.angular_acceleration(before), a1 = s2.angular_acceleration(times2[1]);
    // The jump is rounding (tests/verify's bound: (128 scale + 128 W) u / D_min + 16 u theta W^2, with
    // scale = max |theta_i| / D_i, W the largest speed at the knots), plus the motion over one ulp
    // of t, |jerk| dt (the jerk estimated over 1e-5).
    long double w = 0;
    for (const T t : times2) w = std::max(w, ld(length(s2.angular_velocity(t))));
    const long double scale = ld(length(to_rotvec(keys[1]))) / ld(times2[1]), theta = 3;
    const long double jerk = ld(length(s2.angular_acceleration(before - T(1e-5)) - a0)) / 1e-5L;
    const long double bound =
        (128 * scale + 128 * w) * u<T> / ld(times2[1]) + 16 * u<T> * theta * w * w + 2 * jerk * ld(times2[1] - before);
    CHECK(ld(length(a0 - a1)) <= bound);
    CHECK(ld(length(a0 - a1)) <= 1e-6L * ld(length(a1)) + bound);  // not the 196 % of the issue
}

TEST_CASE("#4 slerp_no_flip takes the arc as given when q1 . q2 ~ 0 (one dot product decides)") {
    const quatf q1{0.59056878f, -0.78541142f, 0.18526433f, -0.0058723981f};
    const quatf q2{0.71654326f, 0.60325778f, 0.27999327f, 0.21035601f};
    const quatf s = slerp_no_flip(q1, q2, 0.5f);
    // Half-way along the arc as given is normalize(q1 + q2), not pi away from it.
    CHECK(angle_ld(s, normalize(q1 + q2)) < 1e-6L);
}

TEST_CASE_TEMPLATE("#5 trackball_point is finite when r^2 under- or overflows", T, float, double) {
    const T tiny = std::is_same_v<T, float> ? T(1e-25f) : T(1e-170);
    const vec3<T> p = trackball_point(vec2<T>{0, 0}, tiny);
    CHECK(p == vec3<T>{0, 0, tiny});
    // Inside and outside, at tiny and huge radii: z to 8 u of its exact value (trackball.hpp).
    for (const T r : {tiny, T(1) / tiny, std::numeric_limits<T>::max() / 2}) {
        const vec3<T> a = trackball_point(vec2<T>{T(0.5) * r, 0}, r), b = trackball_point(vec2<T>{2 * r, 0}, r);
        CHECK(close(ld(a.z), std::sqrt(0.75L) * ld(r), 8 * u<T>));
        CHECK(close(ld(b.z), ld(r) / 4, 8 * u<T>));
    }
    // |p| beyond max (the harness's case).
    const vec3<float> far = trackball_point(vec2<float>{-0xc.651f9p+124f, -0xe.dc07fp+124f}, 0xb.ff5b3p+117f);
    CHECK(is_finite(far));
    CHECK(far.z > 0);
}

TEST_CASE("#6 arcball_point stays on the sphere for huge and tiny points and radii") {
    const vec3d a = arcball_point(vec2d{1e155, 0}, 1.0);
    CHECK(a == vec3d{1, 0, 0});
    const vec3d b = arcball_point(vec2d{1e-164, 0}, 1e-170);
    CHECK(b == vec3d{1e-170, 0, 0});
    const vec3d c = arcball_point(vec2d{0.6e-170, 0}, 1e-170);  // inside: on the sphere
    CHECK(close(length(cast<long double>(c)), ld(1e-170), 6 * u<double>));
}

TEST_CASE_TEMPLATE("#7 constrain_to_axis(v, axis) with v parallel to the axis is perpendicular to it", T, float,
                   double) {
    const vec3<T> v{T(0.3), T(0.5), T(-0.7)};
    const vec3<T> p = constrain_to_axis(v, v);
    CHECK(std::fabs(dot(p, normalize(v))) <= 16 * std::numeric_limits<T>::epsilon());
    CHECK(std::fabs(length(p) - 1) <= 4 * std::numeric_limits<T>::epsilon());
    // Nearly parallel (1e-9 off): still perpendicular to a few ulps.
    const vec3<T> w = normalize(v + any_perpendicular(normalize(v)) * T(1e-9) * length(v));
    CHECK(std::fabs(dot(constrain_to_axis(w, v), normalize(v))) <= 16 * std::numeric_limits<T>::epsilon());
}

TEST_CASE_TEMPLATE("#8 from_rotvec and exp are finite for finite vectors whose length overflows", T, float, double) {
    const T big = std::numeric_limits<T>::max();
    const quat<T> q = from_rotvec(vec3<T>{big, big, 0});
    CHECK(is_finite(q));
    CHECK(std::fabs(length(q) - 1) <= 8 * std::numeric_limits<T>::epsilon());
    CHECK(q.x == q.y);
    const quat<T> e = exp(quat<T>{big, big, big, T(-3.75)});
    CHECK(is_finite(e));
    CHECK(close(ld(length(e)), std::exp(-3.75L), 1e-5L));
}

TEST_CASE("#9 decompose_affine: subnormal w and overflowing M / w") {
    mat4d m = to_mat4(mat3d::diagonal({1e-310, 2e-310, 3e-310}), vec3d{1e-310, 0, 0});
    m(3, 3) = 1e-320;
    const affine_parts<double> parts = decompose_affine(m);
    // M / w = diag(1e10, 2e10, 3e10) with translation (1e10, 0, 0), to the rounding of subnormals.
    REQUIRE(parts.valid);
    CHECK(is_finite(parts.scale));
    CHECK(is_finite(parts.translation));
    CHECK(close(ld(parts.scale.x), 1e-310L / 1e-320L, 1e-3L));
    CHECK(close(ld(parts.translation.x), 1e-310L / 1e-320L, 1e-3L));
    // A unit linear part over a subnormal w overflows: refused, all NaN.
    mat4d big = mat4d::identity();
    big(3, 3) = 1e-320;
    const affine_parts<double> refused = decompose_affine(big);
    CHECK(!refused.valid);
    CHECK(all_nan(refused.scale));
    // Elements below max whose singular values overflow: refused too.
    mat4d near = to_mat4(mat3d::from_rows({1.5e308, 1.5e308, 0}, {1.5e308, -1.5e308, 0}, {0, 0, 1}));
    CHECK(!decompose_affine(near).valid);
}

TEST_CASE_TEMPLATE("#10 local deformers with a tiny or huge sigma: weight 1 at the centre, no NaN", T, float, double) {
    const T tiny = std::is_same_v<T, float> ? T(1e-30f) : T(1e-200);
    const auto d = gaussian_translate(vec3<T>{}, vec3<T>{1, 0, 0}, tiny);
    CHECK(d.apply(vec3<T>{}) == vec3<T>{1, 0, 0});
    CHECK(d.jacobian(vec3<T>{}) == mat3<T>::identity());
    CHECK(d.apply(vec3<T>{1, 0, 0}) == vec3<T>{1, 0, 0});  // far away: weight 0
    CHECK(is_finite(d.jacobian(vec3<T>{tiny, 0, 0})));
    for (const falloff f : {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant}) {
        const local_translate<T> l{{}, vec3<T>{tiny, 0, 0}, tiny, f};
        CHECK(l.weight(vec3<T>{}) == T(1));
        CHECK(is_finite(l.jacobian(vec3<T>{T(0.5) * tiny, 0, 0})));
        const local_translate<T> h{{}, vec3<T>{1, 0, 0}, std::numeric_limits<T>::max() / 2, f};
        CHECK(h.weight(vec3<T>{1, 2, 3}) == T(1));  // sigma^2 overflowed: NaN before
    }
    // The linear falloff's gradient at a tiny offset has size 1 / sigma (it was 0: d^2 underflowed).
    const local_translate<T> lin{{}, vec3<T>{tiny, 0, 0}, tiny * 4, falloff::linear};
    CHECK(close(ld(lin.jacobian(vec3<T>{tiny, 0, 0})(0, 0)), 0.75L, 1e-6L));
    // clamp_fold_free of a huge translation keeps its direction (|t| overflowed to inf: t became 0).
    const T big = std::numeric_limits<T>::max() / 2;
    const local_translate<T> c = clamp_fold_free(local_translate<T>{{}, vec3<T>{big, big, 0}, T(1)});
    CHECK(c.translation.x > T(0));
    CHECK(c.translation.x == c.translation.y);
}

TEST_CASE_TEMPLATE("#11 svd within its bounds (24 u backward, 12 u orthogonality) on random matrices", T, float,
                   double) {
    rota_test::rng g(0x5d);
    long double worst_back = 0, worst_orth = 0;
    for (int i = 0; i < 20000; ++i) {
        const mat3<T> m = g.mat3_in(T(-1), T(1));
        const svd_result<T> d = svd(m);
        const mat3<long double> ml = cast<long double>(m), ul = cast<long double>(d.u), vl = cast<long double>(d.v);
        const mat3<long double> back =
            ml - ul * mat3<long double>::diagonal(cast<long double>(d.singular_values)) * transpose(vl);
        worst_back = std::max(worst_back, frobenius_norm(back) / frobenius_norm(ml) / u<T>);
        worst_orth = std::max(worst_orth, frobenius_norm(transpose(ul) * ul - mat3<long double>::identity()) / u<T>);
        worst_orth = std::max(worst_orth, frobenius_norm(transpose(vl) * vl - mat3<long double>::identity()) / u<T>);
    }
    CHECK(worst_back <= 24);
    CHECK(worst_orth <= 12);
}

TEST_CASE_TEMPLATE("#12 polar, svd and orthonormalize of exactly rank-1 input give rotations", T, float, double) {
    const T big = std::is_same_v<T, float> ? T(1e6f) : T(1e13);
    const mat3<T> m = mat3<T>::from_rows({big, 1, 2 * big}, {big, 1, 2 * big}, {big, 1, 2 * big});
    rota_test::rng g(0x12);
    for (int i = 0; i < 2000; ++i) {
        const mat3<T> x = i == 0 ? m : outer(vec3<T>{1, 1, 1}, g.vec3_in(T(-1), T(1)));
        const polar_result<T> p = polar(x);
        CHECK(is_rotation(p.rotation, T(64) * std::numeric_limits<T>::epsilon()));
        const svd_result<T> d = svd(x);
        CHECK(is_rotation(d.u, T(16) * std::numeric_limits<T>::epsilon()));
        CHECK(is_rotation(orthonormalize(x), T(64) * std::numeric_limits<T>::epsilon()));
    }
}

// ---- found by the harness beyond the list -------------------------------------------------------

TEST_CASE_TEMPLATE("global deformers: NaN parameters and coordinates give all-NaN points (the bad-input policy)", T,
                   float, double) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const vec3<T> p{T(1.5), T(-2), T(3)};
    CHECK(all_nan(twist<T>{{T(0), nan}}.apply(p)));
    CHECK(all_nan(taper<T>{{T(1), nan}}.apply(p)));
    CHECK(all_nan(bend<T>{nan}.apply(p)));
    CHECK(all_nan(twist<T>{{T(0), T(1)}}.apply(vec3<T>{nan, 0, 0})));  // the axis coordinate stayed finite
    CHECK(all_nan(twist<T>{{T(0), nan}}.jacobian(p).col[2]));
}

TEST_CASE(
    "orthonormalize (gram_schmidt) of a subnormal matrix is a rotation (it was 1e4 u off in float, 62 u in double)") {
    const mat3f f = mat3f::from_rows({0xb.fp-145f, -0xe.4p-146f, 0xd.1p-145f}, {-0x8.cp-146f, 0x8p-150f, 0x8p-146f},
                                     {0xe.ep-146f, -0xf.5p-145f, 0xc.3p-145f});
    const mat3d d = mat3d::from_rows({-0xa.89d26577118p-1031, -0x8.9d7c4d9f67p-1034, 0x9.2e29b0b041cp-1031},
                                     {0x9.33de2c40c14p-1031, -0x8.c01a35ee58cp-1031, -0xf.9ab33e049e4p-1032},
                                     {0xe.7ca389c014p-1036, -0xe.5f7a64992b6p-1031, 0x8.9fda0599d44p-1032});
    // The bound of tests/verify: 16 u (two normalisations, the double projection, a cross product).
    CHECK(is_rotation(orthonormalize(f, orthonormalize_method::gram_schmidt), 16 * FLT_EPSILON / 2));
    CHECK(is_rotation(orthonormalize(d, orthonormalize_method::gram_schmidt), 16 * DBL_EPSILON / 2));
}

TEST_CASE("decompose_affine: near-equal tiny factors are not snuggled past the round-trip bound (128 u)") {
    const mat4d m =
        mat4d::from_rows({0x8.717d4acc13aa8p-5, -0x9.2b81120d653cp-6, -0xf.89ff6fe65c128p-6, 0},
                         {-0x8.27340448c1c38p-7, 0x8.dad331e6b773p-8, 0xf.01481b9f128fp-8, 0},
                         {-0xa.089a324546818p-4, 0xa.e5a714803e7fp-5, 0x9.3b9f9e29e48d8p-4, 0}, {0, 0, 0, 1});
    const mat4d back = compose_affine(decompose_affine(m));
    const long double err = rota_test::frobenius_ld(linear_part(back) - linear_part(m));
    // Its singular values are 1, 1.2e-14 and 6.5e-18: 16 u apart no longer counts as equal, and the
    // round trip is back to the rounding of the parts (it was 93.9 u, past the 64 u then stated).
    CHECK(err <= 16 * u<double> * rota_test::frobenius_ld(linear_part(m)));
}

TEST_CASE(
    "rotation_spline: the velocity one ulp before a knot matches the knot's (the cubic evaluated from its nearer "
    "end)") {
    const double times[] = {0xc.5996976b767ep-3,  0xc.2baa9994b45d8p-2, 0xc.a2f1c423e561p-2, 0x8.b884ad70a63f8p-1,
                            0x8.bdc4c72343748p-1, 0xc.0c454c3c3914p+0,  0xc.18b636f543318p+0};
    const quatd keys[] = {
        quatd{-0x9.56c311c6366cp-6, -0x8.a7d8e91ef514p-5, -0xb.990afcdd144b8p-4, -0x9.dd53746857238p-4},
        quatd{0xc.1ddf19d9812p-5, -0xa.d095810915078p-7, -0xd.b88851703b84p-10, -0xe.beca1b5ab53p-4},
        quatd{0xd.42d3d0962afbp-6, -0xb.754331e5b69fp-4, 0x9.47a4c18c38ad8p-5, -0x9.9a0a60e7f6b4p-4},
        quatd{0xb.0dd4ebc3d1ap-4, -0xd.389dfe0c48a38p-5, -0x9.61e91766d70ap-4, -0xb.884553076d8d8p-7},
        quatd{0xd.899038880d2cp-5, 0xc.6f9078ffa6e88p-5, -0x9.928083e969f1p-4, -0x8.f038727fa6c48p-4},
        quatd{0xa.b1120a4d7631p-4, 0xf.7dac69d6a583p-6, -0xb.4b3265e5b36ep-5, -0x9.bc96956fd40fp-4},
        quatd{-0xd.5a888e82827e8p-6, 0xd.ac8b409be8be8p-4, 0xc.42b9708332f3p-5, -0x9.029c1aebb35bp-5}};
    const rotation_spline<double> s(times, keys, 7);
    REQUIRE(s.is_c2());
    const double before = std::nextafter(times[5], 0.0);
    const vec3d v0 = s.angular_velocity(before), v1 = s.angular_velocity(times[5]);
    // (It was 1.0e-11 off, 1557 u of |omega| = 59: the cubic's terms of size |w| D = 450 cancelled.)
    CHECK(ld(length(v0 - v1)) <= 200 * u<double> * ld(length(v1)));
}

// ---- found by the fuzz targets (tests/fuzz) ---------------------------------------------------------------

TEST_CASE("pow(q, t) with t phi beyond max: |q|^t on the identity, not NaN (fuzz_rotations)") {
    // |q| = 0.5: q^t underflows to 0 (its angle t phi overflowed to inf, and exp gave NaN).
    const quatf p{0xb.4b499p-41f, -0xb.5939ap-15f, 0.0f, -0.5f};
    CHECK(pow(p, 0xd.fffffp+123f) == quatf{0, 0, 0, 0});
    // |q| = 1 exactly, t phi = DBL_MAX pi / 2 overflows: |q|^t = 1 and the angle undetermined: the identity.
    const quatd r = pow(quatd{0, 0, 1, 0}, DBL_MAX);
    CHECK(is_finite(r));
    CHECK(r == quatd{});
}

TEST_CASE("arcball_point's rim point for a subnormal radius and a huge p (fuzz_view)") {
    const vec3f a = arcball_point(vec2f{0xb.fffffp+123f, 0x8p-129f}, 0xf.9bdp-137f);
    CHECK(a.x == 0xf.9bdp-137f);  // it was (0, 0, 0): r / |p| underflowed
    CHECK(a.z == 0);
}

TEST_CASE("constrain_to_axis of a subnormal v is perpendicular to the axis (fuzz_view)") {
    const vec3f axis{0x8p-129f, 0x8p-129f, 0x8p-129f};
    const vec3f p = constrain_to_axis(vec3f{0xd.7p-145f, 0, 0}, axis);
    CHECK(std::fabs(dot(p, normalize(axis))) <= 16 * FLT_EPSILON);
}

TEST_CASE("orthonormalize (gram_schmidt) with a column far smaller than the others (fuzz_polar)") {
    const mat3f m = mat3f::from_cols(vec3f{0.5f, -0.5f, -0.5f}, vec3f{0xa.3p-145f, 0, 0}, vec3f{0, 0, 0});
    CHECK(is_rotation(orthonormalize(m, orthonormalize_method::gram_schmidt), 16 * FLT_EPSILON / 2));
}

TEST_CASE("the linear falloff's Jacobian for a huge sigma and a tiny offset (fuzz_deform)") {
    // x = |v| / sigma is subnormal: the gradient's -q / x was formed as q * (-1 / x), and 1 / x overflowed.
    const local_translate<float> d{vec3f{0xfp-26f, 0xep-27f, 0xep-27f}, vec3f{0xep-27f, 0xep-27f, 0xap-26f},
                                   0xd.fffffp+123f, falloff::linear};
    CHECK(is_finite(d.jacobian(vec3f{0xep-27f, 0xep-27f, 0xep-27f})));
}
