// SPDX-License-Identifier: MIT
// Tests of rota/rotation.hpp: elementary rotations (active, and the lecture's passive form),
// quaternion <-> matrix against GLM, Shepperd's method at half-turns, is_rotation, angle_between,
// orthonormalize_gram_schmidt against glm::orthonormalize.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/orthonormalize.hpp>
#include <limits>
#include <rota/interop/glm.hpp>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::max_error;
using rota_test::rng;

namespace {
template <class T>
long double max_error(const mat3<T>& a, const mat3<T>& b) {
    long double e = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
}  // namespace

TEST_CASE_TEMPLATE("elementary rotations are active: x goes to y about z, y to z about x, z to x about y", T,
                   ROTA_TEST_SCALARS) {
    const T quarter = half_pi<T>;
    const T tol = 4 * epsilon<T>;
    CHECK(approx_equal(rotate(rotation_z(quarter), vec3<T>{1, 0, 0}), vec3<T>{0, 1, 0}, tol));
    CHECK(approx_equal(rotate(rotation_x(quarter), vec3<T>{0, 1, 0}), vec3<T>{0, 0, 1}, tol));
    CHECK(approx_equal(rotate(rotation_y(quarter), vec3<T>{0, 0, 1}), vec3<T>{1, 0, 0}, tol));
    // The quaternions are the half-angle forms, exactly.
    const T a = T(0.7);
    CHECK(rotation_x(a) == quat<T>{std::sin(a / 2), 0, 0, std::cos(a / 2)});
    CHECK(rotation_y(a) == quat<T>{0, std::sin(a / 2), 0, std::cos(a / 2)});
    CHECK(rotation_z(a) == quat<T>{0, 0, std::sin(a / 2), std::cos(a / 2)});
    CHECK(rotation_x(a) == from_axis_angle(vec3<T>{1, 0, 0}, a));
}

TEST_CASE_TEMPLATE("the lecture's first R_x slide is the passive form, transpose(rotation_x)", T, ROTA_TEST_SCALARS) {
    rng g(0x5a5);
    // to_mat3 of the half-angle quaternion: cos a = 1 - 2 sin^2(a/2) and sin a = 2 sin(a/2) cos(a/2)
    // with sin, cos of a/2 rounded (u each), their products (u) and the factor 2 / |q|^2 (2u): an
    // absolute error below 6 u = 3 epsilon per element, against the slide's cos a and sin a (u).
    const long double tol = 4 * rota_test::eps<T>;
    for (int i = 0; i < 100; ++i) {
        const T a = g.uniform(-pi<T>, pi<T>);
        const T c = std::cos(a), s = std::sin(a);
        // Written exactly as on the slide: ((1, 0, 0), (0, cos a, sin a), (0, -sin a, cos a)).
        const mat3<T> slide_x = mat3<T>::from_rows({1, 0, 0}, {0, c, s}, {0, -s, c});
        const mat3<T> slide_y = mat3<T>::from_rows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
        const mat3<T> slide_z = mat3<T>::from_rows({c, s, 0}, {-s, c, 0}, {0, 0, 1});
        CHECK(max_error(slide_x, transpose(to_mat3(rotation_x(a)))) <= tol);
        CHECK(max_error(slide_z, transpose(to_mat3(rotation_z(a)))) <= tol);
        // The slide's R_y happens to be written in the active form.
        CHECK(max_error(slide_y, to_mat3(rotation_y(a))) <= tol);
        // The gimbal-lock slide multiplies active matrices: R_x(a) R_y(pi/2) R_z(c) depends on a + c.
        const T b = g.uniform(-pi<T>, pi<T>);
        const mat3<T> lock = to_mat3(rotation_x(a) * rotation_y(half_pi<T>) * rotation_z(b));
        const mat3<T> expected = mat3<T>::from_rows({0, 0, 1}, {std::sin(a + b), std::cos(a + b), 0},
                                                    {-std::cos(a + b), std::sin(a + b), 0});
        CHECK(max_error(lock, expected) <= 16 * epsilon<T>);
    }
}

TEST_CASE_TEMPLATE("rotation_x/y/z match glm::rotate and glm::eulerAngleX/Y/Z", T, float, double) {
    rng g(0x5a6);
    // Both within ~3 epsilon of the exact matrix (above; glm: the same cos and sin plus products
    // with the normalised axis).
    const long double tol = 8 * rota_test::eps<T>;
    for (int i = 0; i < 10000; ++i) {
        const T a = g.uniform(-two_pi<T>, two_pi<T>);
        const glm::mat<4, 4, T> id(1);
        CHECK(max_error(to_mat3(rotation_x(a)), linear_part(from_glm(glm::rotate(id, a, glm::vec<3, T>(1, 0, 0))))) <=
              tol);
        CHECK(max_error(to_mat3(rotation_y(a)), linear_part(from_glm(glm::rotate(id, a, glm::vec<3, T>(0, 1, 0))))) <=
              tol);
        CHECK(max_error(to_mat3(rotation_z(a)), linear_part(from_glm(glm::rotate(id, a, glm::vec<3, T>(0, 0, 1))))) <=
              tol);
        CHECK(max_error(to_mat3(rotation_x(a)), linear_part(from_glm(glm::eulerAngleX(a)))) <= tol);
        CHECK(max_error(to_mat3(rotation_y(a)), linear_part(from_glm(glm::eulerAngleY(a)))) <= tol);
        CHECK(max_error(to_mat3(rotation_z(a)), linear_part(from_glm(glm::eulerAngleZ(a)))) <= tol);
    }
}

TEST_CASE_TEMPLATE("to_mat3(q) matches glm::mat3_cast and rotates like q v q*", T, float, double) {
    rng g(0x5a7);
    for (int i = 0; i < 10000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const mat3<T> r = to_mat3(q);
        // Each element is 1 - 2(..) or 2(.. +- ..): gamma_4 plus the 2/|q|^2 factor's gamma_5.
        CHECK(max_error(r, from_glm(glm::mat3_cast(to_glm(q)))) <= 2 * gamma<T>(6));
        const vec3<T> v = g.vec3_in(T(-1), T(1));
        const vec3<T> by_product = vector_part(q * pure_quat(v) * conjugate(q));
        CHECK(approx_equal(r * v, by_product, T(8 * gamma<T>(6))));
        CHECK(approx_equal(rotate(q, v), by_product, T(8 * gamma<T>(6))));
        CHECK(approx_equal(rotate(q, v), from_glm(to_glm(q) * to_glm(v)), T(8 * gamma<T>(6))));
        CHECK(is_rotation(r));
    }
}

TEST_CASE_TEMPLATE("to_mat3 composes like the quaternion product: R(q1 q2) = R(q1) R(q2)", T, ROTA_TEST_SCALARS) {
    rng g(0x5a8);
    for (int i = 0; i < 10000; ++i) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        CHECK(max_error(to_mat3(a * b), to_mat3(a) * to_mat3(b)) <= 8 * gamma<T>(6));
    }
}

TEST_CASE_TEMPLATE("to_mat3 of a non-unit quaternion is the rotation of q/|q|; zero gives the identity", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x5a9);
    for (int i = 0; i < 1000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const T scale = g.uniform(T(0.01), T(100));
        CHECK(max_error(to_mat3(q * scale), to_mat3(q)) <= 4 * gamma<T>(6));
    }
    CHECK(to_mat3(quat<T>{0, 0, 0, 0}) == mat3<T>::identity());
    const T tiny = std::numeric_limits<T>::denorm_min();
    CHECK(max_error(to_mat3(quat<T>{0, 0, tiny, tiny}), rota_test::rz(half_pi<T>)) <= 4 * epsilon<T>);
    CHECK(std::isnan(to_mat3(quat<T>{std::numeric_limits<T>::quiet_NaN(), 0, 0, 1})(0, 0)));
}

TEST_CASE_TEMPLATE("to_mat3_unit and to_mat4_unit: the lecture's formula on unit q, to_mat3's result; NaN gives NaN", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x51b);
    for (int i = 0; i < 1000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const vec3<T> t{g.uniform(T(-10), T(10)), g.uniform(T(-10), T(10)), g.uniform(T(-10), T(10))};
        const mat3<T> r = to_mat3_unit(q);
        CHECK(max_error(r, to_mat3(q)) <= 4 * gamma<T>(6));
        const mat4<T> m = to_mat4_unit(q, t);
        CHECK(linear_part(m) == r);  // the same products and sums, whichever form the build uses
        CHECK(m.col[3] == vec4<T>{t.x, t.y, t.z, T(1)});
        CHECK((m(3, 0) == T(0) && m(3, 1) == T(0) && m(3, 2) == T(0)));
        CHECK(to_mat4_unit(q) == to_mat4(r));
        CHECK(max_error(to_mat4_unit(q, t), to_mat4(q, t)) <= 4 * gamma<T>(6));
    }
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(std::isnan(to_mat3_unit(quat<T>{nan, 0, 0, 1})(1, 0)));  // x y + w z
    CHECK(std::isnan(to_mat4_unit(quat<T>{nan, 0, 0, 1})(1, 0)));
}

TEST_CASE_TEMPLATE("to_mat3_unit and to_mat4_unit check that q is unit; unchecked, they evaluate the formula on q", T,
                   float, double) {
    // |q|^2 = 1.25; the formula's elements are exact here: 1 - 2 z^2 = 0.5, 2 w z = 1, 1 - 2 (x^2 + y^2) = 1.
    const quat<T> q{T(0), T(0), T(0.5), T(1)};
    mat3<T> r;
    mat4<T> m;
    CHECK(rota_test::asserts_during([&] {
              r = to_mat3_unit(q);
              m = to_mat4_unit(q);
          }) == (ROTA_ASSERTS_ENABLED ? 2 : 0));
    CHECK(r == mat3<T>::from_rows({T(0.5), T(-1), T(0)}, {T(1), T(0.5), T(0)}, {T(0), T(0), T(1)}));
    CHECK(linear_part(m) == r);
    CHECK(rota_test::asserts_during([&] { r = to_mat3_unit(quat<T>{T(0), T(0), T(0.6), T(0.8)}); }) == 0);
}

TEST_CASE_TEMPLATE("to_quat inverts to_mat3 for every trace, including 64 half-turns", T, ROTA_TEST_SCALARS) {
    rng g(0x5aa);
    for (int i = 0; i < 10000; ++i) {
        const quat<T> q = canonical(g.unit_quat<T>());
        // Shepperd: the pivot component has relative error ~gamma_8; the others inherit it.
        CHECK(approx_equal(to_quat(to_mat3(q)), q, T(16 * gamma<T>(8))));
    }
    // Half-turns: 1 + trace = 0, where the lecture's sqrt(1 + trace) formula divides by ~0.
    for (int i = 0; i < 64; ++i) {
        const vec3<T> n = g.unit_vec3<T>();
        const quat<T> half_turn = canonical(quat<T>{n.x, n.y, n.z, 0});
        const quat<T> back = to_quat(to_mat3(half_turn));
        CHECK(angle_between(back, half_turn) <= T(32 * gamma<T>(8)));
        CHECK(back.w >= T(0));
    }
    // Exactly representable half-turns about the axes.
    CHECK(to_quat(mat3<T>::diagonal({1, -1, -1})) == quat<T>{1, 0, 0, 0});
    CHECK(to_quat(mat3<T>::diagonal({-1, 1, -1})) == quat<T>{0, 1, 0, 0});
    CHECK(to_quat(mat3<T>::diagonal({-1, -1, 1})) == quat<T>{0, 0, 1, 0});
    CHECK(to_quat(mat3<T>::identity()) == quat<T>::identity());
}

TEST_CASE_TEMPLATE("to_quat matches glm::quat_cast up to sign", T, float, double) {
    rng g(0x5ab);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> r = to_mat3(g.unit_quat<T>());
        const quat<T> ours = to_quat(r), theirs = canonical(from_glm(glm::quat_cast(to_glm(r))));
        CHECK(approx_equal(ours, theirs, T(8 * gamma<T>(8))));
    }
}

TEST_CASE_TEMPLATE("is_rotation accepts rotations and rejects scale, shear and mirrors", T, ROTA_TEST_SCALARS) {
    rng g(0x5ac);
    for (int i = 0; i < 1000; ++i) {
        const mat3<T> r = to_mat3(g.unit_quat<T>());
        CHECK(is_rotation(r));
        CHECK_FALSE(is_rotation(r * T(1.001)));
        CHECK_FALSE(is_rotation(r * mat3<T>::diagonal({1, 1, -1})));
        CHECK_FALSE(is_rotation(r * mat3<T>::from_rows({1, T(0.01), 0}, {0, 1, 0}, {0, 0, 1})));
    }
    CHECK(is_rotation(mat3<T>::identity(), T(0)));
    CHECK(is_rotation(rota_test::rz(T(0.3)) * T(1.0001), T(1e-3)));  // a looser tolerance accepts drift
}

TEST_CASE_TEMPLATE("angle_between is the geodesic distance, accurate at tiny angles and near pi", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x5ad);
    for (const long double theta : {1e-7L, 1e-4L, 0.5L, 2.0L, 3.14159L, 3.141592653589793L}) {
        for (int i = 0; i < 100; ++i) {
            const mat3<T> r1 = to_mat3(g.unit_quat<T>());
            const vec3<T> n = g.unit_vec3<T>();
            const mat3<T> r2 = r1 * to_mat3(from_axis_angle(n, static_cast<T>(theta)));
            // The matrices carry ~gamma_6 per element; atan2 of (|v|, trace - 1) turns that into an
            // absolute angle error of the same order at every angle.
            CHECK(rota_test::abs_diff(angle_between(r1, r2), static_cast<T>(theta)) <= 64 * gamma<T>(6));
        }
    }
    CHECK(angle_between(mat3<T>::identity(), mat3<T>::identity()) == T(0));
}

TEST_CASE_TEMPLATE("is_rotation and angle_between: NaN and Inf", T, ROTA_TEST_SCALARS) {
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    mat3<T> bad = mat3<T>::identity();
    bad(1, 2) = nan;
    CHECK_FALSE(is_rotation(bad));
    CHECK_FALSE(is_rotation(bad, inf));  // even with an infinite tolerance: NaN compares false
    bad(1, 2) = inf;
    CHECK_FALSE(is_rotation(bad));
    CHECK(std::isnan(angle_between(mat3<T>::identity(), mat3<T>::from_rows({nan, 0, 0}, {0, 1, 0}, {0, 0, 1}))));
}

TEST_CASE_TEMPLATE("angle_between is symmetric and equals angular_distance of the quaternions", T, ROTA_TEST_SCALARS) {
    rng g(0x5ae);
    for (int i = 0; i < 10000; ++i) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        const mat3<T> ra = to_mat3(a), rb = to_mat3(b);
        // The same angle from two routes; each within a few gamma_6 (the matrices' rounding), absolute.
        CHECK(rota_test::abs_diff(angle_between(ra, rb), angle_between(rb, ra)) <= 16 * gamma<T>(6));
        CHECK(rota_test::abs_diff(angle_between(ra, rb), angle_between(a, b)) <= 64 * gamma<T>(6));
    }
}

namespace {
template <class T>
long double max_abs_cross(const vec3<T>& a, const vec3<T>& b) {
    const vec3<long double> c = cross(normalize(cast<long double>(a)), normalize(cast<long double>(b)));
    return std::fmax(std::fmax(std::abs(c.x), std::abs(c.y)), std::abs(c.z));
}
}  // namespace

TEST_CASE_TEMPLATE("orthonormalize_gram_schmidt: a rotation, column 0's direction, O(drift) from R; 10^4 each", T,
                   ROTA_TEST_SCALARS) {
    rng g(0x5b0);
    for (const long double drift : {1e-6L, 1e-3L, 1e-1L}) {
        long double worst = 0;
        for (int i = 0; i < 10000; ++i) {
            const mat3<T> r = to_mat3(g.unit_quat<T>());
            const T d = static_cast<T>(drift);
            const mat3<T> m = r + g.mat3_in(-d, d);
            const mat3<T> o = orthonormalize(m, orthonormalize_method::gram_schmidt);
            // Unit columns within ~3u each, x . y within ~4u after the second projection, z = x cross y:
            // R^T R - I and det - 1 within ~16u.
            CHECK(is_rotation(o, T(16) * epsilon<T>));
            CHECK(max_abs_cross(o.col[0], m.col[0]) <= 4 * rota_test::eps<T>);
            // Each element moves by <= drift; normalising and projecting each amplify a column's
            // perturbation (<= sqrt(3) drift) at most twice: 4 sqrt(3) drift < 8 drift.
            worst = std::fmax(worst, max_error(o, r) / drift);
            CHECK(max_error(o, r) <= 8 * drift + 16 * rota_test::eps<T>);
        }
        MESSAGE("gram-schmidt: drift " << static_cast<double>(drift)
                                       << ", max |O - R| / drift = " << static_cast<double>(worst));
    }
}

TEST_CASE_TEMPLATE("orthonormalize_gram_schmidt matches glm::orthonormalize on drifted rotations; mirrors differ", T,
                   float, double) {
    rng g(0x5b1);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> r = to_mat3(g.unit_quat<T>());
        const mat3<T> m = r + g.mat3_in(T(-0.05), T(0.05));
        // GLM's third column is col 2 projected and normalised, which is x cross y in exact arithmetic:
        // the results agree to the rounding of two Gram-Schmidt steps (a few u per element, amplified by
        // 1 / |projection| <= ~1.2).
        CHECK(max_error(orthonormalize(m, orthonormalize_method::gram_schmidt),
                        from_glm(glm::orthonormalize(to_glm(m)))) <= 16 * rota_test::eps<T>);
        // A mirrored input: GLM keeps det = -1; rota flips the third column and returns a rotation.
        const mat3<T> mirrored = m * mat3<T>::diagonal({1, 1, -1});
        const mat3<T> ours = orthonormalize(mirrored, orthonormalize_method::gram_schmidt);
        const mat3<T> theirs = from_glm(glm::orthonormalize(to_glm(mirrored)));
        CHECK(is_rotation(ours, T(16) * epsilon<T>));
        CHECK(rota_test::abs_diff(determinant(theirs), -1) <= 16 * rota_test::eps<T>);
        CHECK(approx_equal(ours.col[2], -theirs.col[2], T(16) * epsilon<T>));
    }
}

TEST_CASE("orthonormalize_gram_schmidt projects twice: glm::orthonormalize's single pass loses orthogonality") {
    // Column 1 is 1e-10 rad from column 0: one projection leaves x . y ~ epsilon / 1e-10.
    const vec3d x = normalize(vec3d{1, 2, 3}), p = any_perpendicular(x);
    const mat3d m = mat3d::from_cols(x, x + 1e-10 * p, cross(x, p));
    const mat3d theirs = from_glm(glm::orthonormalize(to_glm(m)));
    CHECK(std::abs(dot(theirs.col[0], theirs.col[1])) > 1e-8);
    CHECK_FALSE(is_rotation(theirs));
    const mat3d ours = orthonormalize(m, orthonormalize_method::gram_schmidt);
    CHECK(std::abs(dot(ours.col[0], ours.col[1])) <= 4 * epsilon<double>);
    CHECK(is_rotation(ours, 16 * epsilon<double>));
    // The direction of y is as good as the data allow: col 1 carries ~epsilon absolute rounding, so
    // its 1e-10 perpendicular part is known to ~2e-6 relative.
    CHECK(length(ours.col[1] - p) <= 1e-5);
}

TEST_CASE_TEMPLATE("orthonormalize_gram_schmidt degenerate inputs: zero, parallel, zero columns, NaN, Inf, huge", T,
                   ROTA_TEST_SCALARS) {
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, o{};
    const T tol = 4 * epsilon<T>;
    CHECK(orthonormalize(mat3<T>::zero(), orthonormalize_method::gram_schmidt) == mat3<T>::identity());
    // Column 0 zero: it is taken as x.
    CHECK(approx_equal(orthonormalize(mat3<T>::from_cols(o, y * T(2), z), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    // Column 1 parallel to column 0 (exactly, or within rounding), or zero: column 2 gives the frame.
    CHECK(approx_equal(orthonormalize(mat3<T>::from_cols(x, x * T(2), z * T(3)), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    CHECK(approx_equal(
        orthonormalize(mat3<T>::from_cols(x, x + y * (epsilon<T> / 2), z), orthonormalize_method::gram_schmidt),
        mat3<T>::identity(), tol));
    CHECK(approx_equal(orthonormalize(mat3<T>::from_cols(x, o, z), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    // Columns 1 and 2 both in span(x): the identity's columns continue the frame.
    CHECK(approx_equal(orthonormalize(mat3<T>::from_cols(x, o, x * T(5)), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    CHECK(approx_equal(orthonormalize(mat3<T>::diagonal({1, 0, 0}), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    // ... and when column 0 is along y, (0, 1, 0) is used up: (0, 0, 1) gives z, then y = z cross x.
    const mat3<T> along_y = orthonormalize(mat3<T>::from_cols(y, o, o), orthonormalize_method::gram_schmidt);
    CHECK(approx_equal(along_y, mat3<T>::from_cols(y, -x, z), tol));
    CHECK(is_rotation(along_y));
    // Scale does not matter, however large or small.
    const T big = std::numeric_limits<T>::max() / 8, small = std::numeric_limits<T>::min();
    CHECK(
        approx_equal(orthonormalize(mat3<T>::from_cols(x * big, y * big, z * big), orthonormalize_method::gram_schmidt),
                     mat3<T>::identity(), tol));
    CHECK(approx_equal(orthonormalize(mat3<T>::from_cols(x * small, y * small, z), orthonormalize_method::gram_schmidt),
                       mat3<T>::identity(), tol));
    // NaN or Inf anywhere in the used columns gives NaN.
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    CHECK(std::isnan(orthonormalize(mat3<T>::from_cols({nan, 0, 0}, y, z), orthonormalize_method::gram_schmidt)(0, 0)));
    CHECK(std::isnan(orthonormalize(mat3<T>::from_cols(x, {0, inf, 0}, z), orthonormalize_method::gram_schmidt)(1, 1)));
}
