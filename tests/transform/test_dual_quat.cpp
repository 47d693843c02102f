// SPDX-License-Identifier: MIT
// Tests of rota/dual_quat.hpp: construction and the motion it stands for against glm::dualquat
// and 4x4 matrices, composition, conjugates and inverse, normalisation, sclerp (screw motion:
// exact ends, pure translation, one-parameter subgroup, the screw's closed form) and dlb
// (against glm::lerp, which forgets to normalise).
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <limits>
#include <rota/interop/glm.hpp>
#include <rota/transform/dual_quat.hpp>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;
using ldouble = long double;

namespace {

template <class T>
constexpr ldouble u = rota_test::unit_roundoff<T>;

template <class T>
dual_quat<T> random_motion(rng& g, T reach = T(10)) {
    return to_dual_quat(g.unit_quat<T>(), g.vec3_in(-reach, reach));
}

template <class T>
ldouble max_error(const mat4<T>& a, const mat4<T>& b) {
    ldouble e = 0;
    for (std::size_t c = 0; c < 4; ++c)
        for (std::size_t r = 0; r < 4; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
template <class T>
ldouble max_error(const vec3<T>& a, const vec3<T>& b) {
    return std::fmax(std::fmax(rota_test::abs_diff(a.x, b.x), rota_test::abs_diff(a.y, b.y)),
                     rota_test::abs_diff(a.z, b.z));
}
template <class T>
ldouble max_error(const quat<T>& a, const quat<T>& b) {
    return std::fmax(std::fmax(rota_test::abs_diff(a.x, b.x), rota_test::abs_diff(a.y, b.y)),
                     std::fmax(rota_test::abs_diff(a.z, b.z), rota_test::abs_diff(a.w, b.w)));
}
// The same motion: equal up to the sign of the whole dual quaternion.
template <class T>
ldouble motion_error(const dual_quat<T>& a, const dual_quat<T>& b) {
    const dual_quat<T> bb = dot(a.real, b.real) < 0 ? -b : b;
    return std::fmax(max_error(a.real, bb.real), max_error(a.dual, bb.dual));
}

template <class T>
glm::tdualquat<T, glm::defaultp> to_glm_dq(const dual_quat<T>& q) {
    return glm::tdualquat<T, glm::defaultp>(to_glm(q.real), to_glm(q.dual));
}
template <class T>
dual_quat<T> from_glm_dq(const glm::tdualquat<T, glm::defaultp>& q) {
    return {from_glm(q.real), from_glm(q.dual)};
}

// The screw motion: rotation by `angle` about the unit axis through `point`, plus a slide of
// `slide` along the axis (Chasles), as a 4x4 matrix in long double.
mat4<ldouble> screw_matrix(const vec3<ldouble>& axis, const vec3<ldouble>& point, ldouble angle, ldouble slide) {
    const quat<ldouble> r = quat<ldouble>::from_parts(std::sin(angle / 2) * axis, std::cos(angle / 2));
    const mat3<ldouble> rm = to_mat3(r);
    return to_mat4(rm, point - rm * point + slide * axis);
}

}  // namespace

// The constexpr functions are usable in constant expressions.
static_assert(dual_quatf{}.real == quatf{} && dual_quatf{}.dual == quatf{0, 0, 0, 0});
static_assert(to_dual_quat(quatf{}, vec3f{2, 0, 0}).dual == quatf{1, 0, 0, 0});
static_assert((dual_quatf{} * to_dual_quat(quatf{}, vec3f{0, 4, 0})).dual.y == 2.0f);
static_assert(conjugate(dual_quatd{}) == dual_quatd{} && dual_conjugate(dual_quatd{}) == dual_quatd{});
static_assert(combined_conjugate(dual_quatd{{1, 2, 3, 4}, {5, 6, 7, 8}}).dual == quatd{5, 6, 7, -8});
static_assert((dual_quatf{} + dual_quatf{}).real.w == 2.0f && (2.0f * dual_quatf{}).real.w == 2.0f);

TEST_CASE_TEMPLATE("dual_quat starts as the identity and is built like glm::dualquat(orientation, translation)", T,
                   float, double) {
    const dual_quat<T> id;
    CHECK(id.real == quat<T>::identity());
    CHECK(id.dual == quat<T>{0, 0, 0, 0});
    CHECK(dual_quat<T>::identity() == id);
    rng g(0xd01);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> r = g.unit_quat<T>();
        const vec3<T> t = g.vec3_in(T(-10), T(10));
        const dual_quat<T> q = to_dual_quat(r, t);
        const glm::tdualquat<T, glm::defaultp> expected(to_glm(r), to_glm(t));
        // The same products, summed in another order: within 2 gamma_3 |t| per component.
        CHECK(approx_equal(q, from_glm_dq(expected), T(2 * gamma<T>(3) * ld(length(t)))));
        CHECK(rotation_part(q) == r);
        // t = 2 d r* / |r|^2: the products round within gamma_4 |t| per component, twice.
        CHECK(max_error(translation_part(q), t) <= 4 * gamma<T>(6) * ld(length(t) + 1));
        // to_mat4 is T(t) R(r), the matrix of the same motion as rotation.hpp's to_mat4(r, t).
        CHECK(max_error(to_mat4(q), to_mat4(r, t)) <= 4 * gamma<T>(6) * ld(length(t) + 1));
        // From the matrix back (Shepperd's conversion: within a few ulps, up to sign).
        CHECK(motion_error(to_dual_quat(to_mat4(r, t)), q) <= 64 * u<T> * ld(length(t) + 1));
    }
}

TEST_CASE_TEMPLATE("the product composes motions (b first) like mat4 products and glm::dualquat", T, float, double) {
    rng g(0xd02);
    for (int n = 0; n < 10000; ++n) {
        const dual_quat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        const dual_quat<T> ab = a * b;
        const dual_quat<T> glm_ab = from_glm_dq(to_glm_dq(a) * to_glm_dq(b));
        // The same sums of products (bit for bit unless contracted): each side within gamma_8 of
        // sum |products| <= |a||b| terms, k = 2 gamma_8, scale = 1 + |a.dual| + |b.dual| (unit reals).
        const ldouble ab_bound = 2 * gamma<T>(8) * (1 + ld(length(a.dual)) + ld(length(b.dual)));
        if (!rota_test::same_unless_contracted(ab.real, glm_ab.real, ab_bound) ||
            !rota_test::same_unless_contracted(ab.dual, glm_ab.dual, ab_bound)) {
            CHECK(ab == glm_ab);  // the first failing case only
            break;
        }
        CHECK(max_error(to_mat4(ab), to_mat4(a) * to_mat4(b)) <= 256 * u<T> * 20);
        const vec3<T> p = g.vec3_in(T(-5), T(5));
        const vec3<T> moved = transform_point(ab, p);
        // Each transform_point is within ~16u |image| + 16u |t|; composing doubles it.
        const ldouble scale = 16 * u<T> * (ld(length(p)) + 40);
        CHECK(max_error(moved, transform_point(a, transform_point(b, p))) <= 4 * scale);
        CHECK(max_error(moved, transform_point(to_mat4(a) * to_mat4(b), p)) <= 4 * scale);
        // glm's dq * v and the lecture-style sandwich q (1 + e p) combined_conjugate(q).
        CHECK(max_error(transform_point(a, p), from_glm(to_glm_dq(a) * to_glm(p))) <= 2 * scale);
        const dual_quat<T> point{quat<T>::identity(), pure_quat(p)};
        const dual_quat<T> sandwich = a * point * combined_conjugate(a);
        CHECK(max_error(vector_part(sandwich.dual), transform_point(a, p)) <= 2 * scale);
        CHECK(transform_vector(a, p) == rotate(a.real, p));
    }
}

TEST_CASE_TEMPLATE("conjugates, inverse and normalize", T, float, double) {
    rng g(0xd03);
    for (int n = 0; n < 10000; ++n) {
        const dual_quat<T> q = random_motion<T>(g);
        const dual_quat<T> x{quat<T>{1, 2, 3, 4}, quat<T>{5, 6, 7, 8}};
        CHECK(conjugate(x) == dual_quat<T>{{-1, -2, -3, 4}, {-5, -6, -7, 8}});
        CHECK(dual_conjugate(x) == dual_quat<T>{{1, 2, 3, 4}, {-5, -6, -7, -8}});
        CHECK(combined_conjugate(x) == dual_quat<T>{{-1, -2, -3, 4}, {5, 6, 7, -8}});
        // For a unit dual quaternion the conjugate is the inverse motion.
        const ldouble scale = 64 * u<T> * 20;
        CHECK(motion_error(q * conjugate(q), dual_quat<T>{}) <= scale);
        CHECK(motion_error(inverse(q), conjugate(q)) <= scale);
        CHECK(motion_error(inverse(q), from_glm_dq(glm::inverse(to_glm_dq(q)))) <= scale);
        // A scaled, drifted dual quaternion normalises back to the motion; glm::normalize only
        // divides by |r| and leaves the r . d != 0 drift in.
        const T s = g.uniform(T(0.5), T(2));
        const dual_quat<T> drifted{q.real * s, q.dual * s + q.real * (n % 2 ? T(0.01) : T(-0.01))};
        const dual_quat<T> fixed = normalize(drifted);
        CHECK(rota_test::abs_diff(length(fixed.real), 1) <= gamma<T>(8));
        CHECK(std::abs(dot(fixed.real, fixed.dual)) <= 16 * u<T> * 20);
        CHECK(motion_error(fixed, q) <= scale);
        const dual_quat<T> glm_fixed = from_glm_dq(glm::normalize(to_glm_dq(drifted)));
        CHECK(std::abs(dot(glm_fixed.real, glm_fixed.dual)) > T(1e-4));
    }
    // Degenerate input: zero real part gives the identity; NaN gives NaN; tiny and huge rescale.
    CHECK(normalize(dual_quat<T>{{0, 0, 0, 0}, {1, 2, 3, 4}}) == dual_quat<T>{});
    CHECK(std::isnan(normalize(dual_quat<T>{{std::numeric_limits<T>::quiet_NaN(), 0, 0, 1}, {}}).real.w));
    const T tiny = std::numeric_limits<T>::min();
    const dual_quat<T> small = normalize(dual_quat<T>{{0, 0, 0, tiny}, {tiny, 0, 0, 0}});
    CHECK(small.real == quat<T>::identity());
    CHECK(small.dual == quat<T>{1, 0, 0, 0});
    CHECK(inverse(dual_quat<T>{{0, 0, 0, 0}, {1, 0, 0, 0}}).real == quat<T>{0, 0, 0, 0});
}

TEST_CASE_TEMPLATE("sclerp: exact ends, unit, the real part is slerp, and constant velocity along the screw", T, float,
                   double) {
    rng g(0xd04);
    for (int n = 0; n < 10000; ++n) {
        const dual_quat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        const dual_quat<T> b_short = dot(a.real, b.real) < 0 ? -b : b;
        CHECK(sclerp(a, b, T(0)) == a);
        CHECK(sclerp(a, b, T(1)) == b_short);
        const T t = g.uniform(T(0), T(1));
        const dual_quat<T> q = sclerp(a, b, t);
        // a (a* b)^t: log, exp and three products, each a few ulps of the translation's size.
        const ldouble scale = 64 * u<T> * 40;
        CHECK(rota_test::abs_diff(length(q.real), 1) <= scale);
        CHECK(std::abs(dot(q.real, q.dual)) <= scale);
        // The rotation part is the quaternion slerp.
        CHECK(max_error(q.real, slerp(a.real, b.real, t)) <= scale);
        // One-parameter subgroup: sclerp(I, d, s) sclerp(I, d, t) = sclerp(I, d, s + t).
        const dual_quat<T> d = conjugate(a) * b_short;
        const T s = g.uniform(T(0), T(0.5)), r = g.uniform(T(0), T(0.5));
        CHECK(motion_error(sclerp(dual_quat<T>{}, d, s) * sclerp(dual_quat<T>{}, d, r),
                           sclerp(dual_quat<T>{}, d, s + r)) <= 2 * scale);
        // Left invariance: sclerp(a, b, t) = a sclerp(I, a^-1 b, t).
        CHECK(motion_error(q, a * sclerp(dual_quat<T>{}, d, t)) <= 2 * scale);
    }
}

TEST_CASE_TEMPLATE("sclerp follows the screw: the closed form for an axis through a point with a slide", T, float,
                   double) {
    rng g(0xd05);
    for (int n = 0; n < 10000; ++n) {
        const vec3<ldouble> axis = g.unit_vec3<ldouble>(), point = g.vec3_in(-5.0L, 5.0L);
        const ldouble angle = g.uniform(-3.0L, 3.0L), slide = g.uniform(-4.0L, 4.0L);
        const mat4<ldouble> m = screw_matrix(axis, point, angle, slide);
        const dual_quat<T> d = to_dual_quat(cast<T>(to_quat(linear_part(m))), cast<T>(xyz(m.col[3])));
        const T t = g.uniform(T(0), T(1));
        // Halfway along the screw: rotation by t angle about the same axis, slide t slide.
        const mat4<ldouble> expected = screw_matrix(axis, point, ld(t) * angle, ld(t) * slide);
        const mat4<T> got = to_mat4(sclerp(dual_quat<T>{}, d, t));
        ldouble e = 0;
        for (std::size_t c = 0; c < 4; ++c)
            for (std::size_t r = 0; r < 4; ++r) e = std::fmax(e, std::fabs(ld(got(r, c)) - expected(r, c)));
        // The input's rounding (about 4u relative of |point| + |slide|) carried through log/exp.
        CHECK(e <= 256 * u<T> * (length(point) + std::fabs(slide) + 1));
    }
    // Pure translation: the translation moves linearly; the identity stays the identity.
    const dual_quat<T> from = to_dual_quat(quat<T>::identity(), vec3<T>{1, 2, 3});
    const dual_quat<T> to = to_dual_quat(quat<T>::identity(), vec3<T>{5, -2, 7});
    for (T t : {T(0.25), T(0.5), T(0.75), T(-1), T(2)}) {
        const dual_quat<T> q = sclerp(from, to, t);
        CHECK(q.real == quat<T>::identity());
        CHECK(max_error(translation_part(q), lerp(vec3<T>{1, 2, 3}, vec3<T>{5, -2, 7}, t)) <= 64 * u<T> * 10);
        CHECK(sclerp(dual_quat<T>{}, dual_quat<T>{}, t) == dual_quat<T>{});
    }
    // A pure rotation about the origin: the slerp of the rotations and no translation.
    const quat<T> r1 = normalize(quat<T>{1, 2, 3, 4}), r2 = normalize(quat<T>{-1, 0, 2, 1});
    const dual_quat<T> q = sclerp(to_dual_quat(r1), to_dual_quat(r2), T(0.3));
    CHECK(max_error(translation_part(q), vec3<T>{}) <= 64 * u<T>);
    CHECK(max_error(q.real, slerp(r1, r2, T(0.3))) <= 64 * u<T>);
    // NaN propagates.
    CHECK(std::isnan(sclerp(from, to, std::numeric_limits<T>::quiet_NaN()).real.w));
    CHECK(std::isnan(sclerp(dual_quat<T>{{std::numeric_limits<T>::quiet_NaN(), 0, 0, 1}, {}}, to, T(0.5)).dual.x));
}

TEST_CASE_TEMPLATE("dlb is glm::lerp normalised (GLM forgets to), hemisphere-safe and weighted", T, float, double) {
    rng g(0xd06);
    ldouble smallest_glm_norm = 1;
    for (int n = 0; n < 10000; ++n) {
        const dual_quat<T> a = random_motion<T>(g), b = random_motion<T>(g);
        const T t = g.uniform(T(0), T(1));
        const dual_quat<T> q = dlb(a, b, t);
        CHECK(rota_test::abs_diff(length(q.real), 1) <= gamma<T>(8));
        CHECK(std::abs(dot(q.real, q.dual)) <= 64 * u<T> * 20);
        // glm::lerp (DLB with the same hemisphere flip) without the normalisation: its real part is
        // shorter than 1 between the keys, so it is not a rigid motion.
        const dual_quat<T> glm_sum = from_glm_dq(glm::lerp(to_glm_dq(a), to_glm_dq(b), t));
        smallest_glm_norm = std::fmin(smallest_glm_norm, ld(length(glm_sum.real)));
        CHECK(motion_error(q, normalize(glm_sum)) <= 64 * u<T> * 20);
        // Flipping the sign of a key changes nothing (the same motion).
        CHECK(motion_error(dlb(a, -b, t), q) <= 64 * u<T> * 20);
        // The weighted form with (1 - t, t) is the two-key form.
        const dual_quat<T> keys[2] = {a, b};
        const T w[2] = {1 - t, t};
        CHECK(motion_error(dlb(keys, w, 2), q) <= 64 * u<T> * 20);
    }
    MESSAGE("smallest |real| of glm::lerp(dualquat): ", static_cast<double>(smallest_glm_norm));
    CHECK(smallest_glm_norm < 0.75L);
    // Many keys, signs flipped at random: the same motion.
    for (int n = 0; n < 1000; ++n) {
        std::vector<dual_quat<T>> keys, flipped;
        std::vector<T> w;
        for (int i = 0; i < 5; ++i) {
            keys.push_back(random_motion<T>(g));
            flipped.push_back(g.uniform(0.0L, 1.0L) < 0.5L ? -keys.back() : keys.back());
            w.push_back(g.uniform(T(0), T(1)));
        }
        CHECK(motion_error(dlb(keys.data(), w.data(), 5), dlb(flipped.data(), w.data(), 5)) <= 64 * u<T> * 20);
    }
    // No keys or no weight: the identity. NaN: NaN.
    CHECK(dlb(static_cast<const dual_quat<T>*>(nullptr), static_cast<const T*>(nullptr), 0) == dual_quat<T>{});
    const dual_quat<T> one[1] = {to_dual_quat(quat<T>{1, 0, 0, 0}, vec3<T>{1, 1, 1})};
    const T zero[1] = {0};
    CHECK(dlb(one, zero, 1) == dual_quat<T>{});
    CHECK(std::isnan(dlb(one[0], one[0], std::numeric_limits<T>::quiet_NaN()).real.x));
}
