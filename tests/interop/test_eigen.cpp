// SPDX-License-Identifier: MIT
// Tests of rota/interop/eigen.hpp: exact round trips, Eigen's (w, x, y, z) constructor trap, and
// converted values meaning the same transform.
#include <Eigen/Geometry>
#include <rota/interop/eigen.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::rng;

static_assert(std::is_same_v<decltype(to_eigen(vec3d{})), Eigen::Vector3d>);
static_assert(std::is_same_v<decltype(to_eigen(quatf{})), Eigen::Quaternionf>);
static_assert(std::is_same_v<decltype(to_eigen(mat4d{})), Eigen::Matrix4d>);
static_assert(std::is_same_v<decltype(from_eigen(Eigen::Matrix3f{})), mat3f>);

TEST_CASE_TEMPLATE("to_eigen and from_eigen round-trip every type exactly", T, float, double) {
    rng g(0xe16);
    for (int n = 0; n < 1000; ++n) {
        const vec2<T> v2{g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1))};
        const vec3<T> v3 = g.vec3_in(T(-1), T(1));
        const vec4<T> v4 = g.vec4_in(T(-1), T(1));
        const quat<T> q = g.quat_in(T(-1), T(1));
        const mat3<T> m3 = g.mat3_in(T(-1), T(1));
        const mat4<T> m4 = g.mat4_in(T(-1), T(1));
        CHECK(from_eigen(to_eigen(v2)) == v2);
        CHECK(from_eigen(to_eigen(v3)) == v3);
        CHECK(from_eigen(to_eigen(v4)) == v4);
        CHECK(from_eigen(to_eigen(q)) == q);
        CHECK(from_eigen(to_eigen(m3)) == m3);
        CHECK(from_eigen(to_eigen(m4)) == m4);
        // A row-major Eigen matrix converts by element, not by memory.
        const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> row_major = to_eigen(m3);
        CHECK(from_eigen(row_major) == m3);
    }
}

TEST_CASE("Eigen's quaternion constructor takes w first; its coefficients are stored x, y, z, w") {
    const Eigen::Quaterniond e(1, 0, 0, 0);  // (w, x, y, z): the identity
    CHECK(from_eigen(e) == quatd::identity());
    CHECK(from_eigen(e) != quatd{1, 0, 0, 0});
    const quatd q{0.1, 0.2, 0.3, 0.9};
    const Eigen::Quaterniond converted = to_eigen(q);
    CHECK(converted.coeffs()(0) == 0.1);  // coeffs() is x, y, z, w like rota's storage
    CHECK(converted.coeffs()(3) == 0.9);
    CHECK(converted.w() == 0.9);
    CHECK(converted.x() == 0.1);
}

TEST_CASE_TEMPLATE("converted values mean the same transform", T, float, double) {
    rng g(0xe17);
    for (int n = 0; n < 1000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        CHECK(approx_equal(from_eigen(to_eigen(a) * to_eigen(b)), a * b, 8 * epsilon<T>));
        const mat3<T> m = g.mat3_in(T(-1), T(1));
        const vec3<T> v = g.vec3_in(T(-1), T(1));
        const Eigen::Matrix<T, 3, 1> mv = to_eigen(m) * to_eigen(v);
        CHECK(approx_equal(from_eigen(mv), m * v, 8 * epsilon<T>));
    }
    Eigen::Transform<T, 3, Eigen::Affine> t = Eigen::Transform<T, 3, Eigen::Affine>::Identity();
    t.translate(Eigen::Matrix<T, 3, 1>(1, 2, 3));
    const mat4<T> m = from_eigen(t);
    CHECK(m.col[3] == vec4<T>{1, 2, 3, 1});
    Eigen::Transform<T, 3, Eigen::AffineCompact> compact(t);
    CHECK(from_eigen(compact) == m);
    Eigen::Transform<T, 3, Eigen::Isometry> iso = Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
    iso.translate(Eigen::Matrix<T, 3, 1>(1, 2, 3));
    CHECK(from_eigen(iso) == m);
}

static_assert(std::is_same_v<decltype(from_eigen(Eigen::Matrix4d{}.block<3, 3>(0, 0))), mat3d>);
static_assert(std::is_same_v<decltype(from_eigen(Eigen::Matrix4f{}.col(3).head<3>())), vec3f>);
static_assert(std::is_same_v<decltype(from_eigen(Eigen::Vector3d{}.transpose())), vec3d>);
static_assert(std::is_same_v<decltype(from_eigen(Eigen::Vector2f{} + Eigen::Vector2f{})), vec2f>);
static_assert(std::is_same_v<decltype(from_eigen(Eigen::Matrix4d{} * Eigen::Matrix4d{})), mat4d>);

TEST_CASE_TEMPLATE("from_eigen takes blocks, maps, transposes and expressions, element by element", T, float, double) {
    using M4 = Eigen::Matrix<T, 4, 4>;
    using V3 = Eigen::Matrix<T, 3, 1>;
    rng g(0xe18);
    for (int n = 0; n < 1000; ++n) {
        const mat4<T> m4 = g.mat4_in(T(-1), T(1));
        const M4 e = to_eigen(m4);
        // The upper-left 3x3 block is the linear part, the last column's head the translation.
        CHECK(from_eigen(e.template block<3, 3>(0, 0)) == linear_part(m4));
        CHECK(from_eigen(e.template topLeftCorner<3, 3>()) == linear_part(m4));
        CHECK(from_eigen(e.col(3).template head<3>()) == translation_part(m4));
        CHECK(from_eigen(e.col(2)) == m4.col[2]);
        CHECK(from_eigen(e.row(1)) == vec4<T>{m4(1, 0), m4(1, 1), m4(1, 2), m4(1, 3)});
        CHECK(from_eigen(e.transpose()) == transpose(m4));
        // A block of a row-major matrix, and a Map of column-major memory.
        const Eigen::Matrix<T, 4, 4, Eigen::RowMajor> row_major = e;
        CHECK(from_eigen(row_major.template block<3, 3>(1, 1)) ==
              from_eigen(Eigen::Matrix<T, 3, 3>(e.template block<3, 3>(1, 1))));
        T memory[16];
        for (int i = 0; i < 16; ++i) memory[i] = e(i % 4, i / 4);
        CHECK(from_eigen(Eigen::Map<const M4>(memory)) == m4);
        // Expressions are evaluated (once) as Eigen would evaluate them.
        const vec3<T> a = g.vec3_in(T(-1), T(1)), b = g.vec3_in(T(-1), T(1));
        const V3 sum = to_eigen(a) + to_eigen(b), scaled = T(2) * to_eigen(a);
        CHECK(from_eigen(to_eigen(a) + to_eigen(b)) == from_eigen(sum));
        CHECK(from_eigen(T(2) * to_eigen(a)) == from_eigen(scaled));
        const M4 product = e * e;
        CHECK(from_eigen(e * e) == from_eigen(product));
        CHECK(approx_equal(from_eigen(e * e), m4 * m4, 16 * epsilon<T>));
    }
}
