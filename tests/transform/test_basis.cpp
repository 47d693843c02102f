// SPDX-License-Identifier: MIT
// Tests of rota/transform/basis.hpp against the published axis conventions of each tool, written
// here as data (glTF 2.0 section 3.4; Unity's Vector3.right/up/forward; Unreal's FVector::
// ForwardVector/RightVector/UpVector and centimeters; Blender's Z up and -Y front; ROS REP 103's x
// forward, y left, z up), and against published conversions (Blender's glTF exporter writes
// (x, z, -y); Unity's ROS-TCP-Connector converts FLU to RUF as (-y, z, x)): every named direction
// lands on the same name, rotations commute with the conversion (C R C^T in long double), transforms
// and units, exact round trips, invalid systems and the orthogonality precondition.
#include <cmath>
#include <cstddef>
#include <rota/transform/basis.hpp>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;

namespace {
// A tool's convention as its documentation states it.
struct published {
    const char* name;
    coordinate_system system;
    vec3d right, up, forward;
    double meters_per_unit;
    handedness hand;
};
const published tools[] = {
    {"glTF", coordinate_systems::gltf, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 1.0, handedness::right},
    {"Unity", coordinate_systems::unity, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 1.0, handedness::left},
    {"Unreal", coordinate_systems::unreal, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, 0.01, handedness::left},
    {"Blender", coordinate_systems::blender, {-1, 0, 0}, {0, 0, 1}, {0, -1, 0}, 1.0, handedness::right},
    {"ROS", coordinate_systems::ros, {0, -1, 0}, {0, 0, 1}, {1, 0, 0}, 1.0, handedness::right},
};
}  // namespace

TEST_CASE_TEMPLATE("presets: every named direction of one tool lands on the same name in every other, exactly", T,
                   float, double) {
    for (const published& a : tools) {
        CHECK(is_valid(a.system));
        CHECK(handedness_of(a.system) == a.hand);
        CHECK(a.system.meters_per_unit == a.meters_per_unit);
        for (const published& b : tools) {
            CAPTURE(a.name);
            CAPTURE(b.name);
            CHECK(convert_direction(cast<T>(a.right), a.system, b.system) == cast<T>(b.right));
            CHECK(convert_direction(cast<T>(a.up), a.system, b.system) == cast<T>(b.up));
            CHECK(convert_direction(cast<T>(a.forward), a.system, b.system) == cast<T>(b.forward));
            const mat3<T> c = change_of_basis<T>(a.system, b.system);
            CHECK(determinant(c) == (a.hand == b.hand ? T(1) : T(-1)));
            CHECK(transpose(c) * c == mat3<T>::identity());
            CHECK(unit_scale<T>(a.system, b.system) == static_cast<T>(a.meters_per_unit / b.meters_per_unit));
        }
    }
}

TEST_CASE_TEMPLATE("published conversions: Blender's glTF exporter, ROS-TCP-Connector, Unity to Unreal", T, float,
                   double) {
    rng g(0xba51);
    for (int i = 0; i < 100; ++i) {
        const vec3<T> p = g.vec3_in(T(-10), T(10));
        // glTF-Blender-IO, "+Y Up": (x, y, z) -> (x, z, -y), for positions and quaternion vector parts.
        CHECK(convert_point(p, coordinate_systems::blender, coordinate_systems::gltf) == vec3<T>{p.x, p.z, -p.y});
        const quat<T> q = g.unit_quat<T>();
        CHECK(convert_rotation(q, coordinate_systems::blender, coordinate_systems::gltf) ==
              quat<T>{q.x, q.z, -q.y, q.w});
        // Unity's ROS-TCP-Connector: FLU (ROS) to RUF (Unity) is (-y, z, x).
        CHECK(convert_point(p, coordinate_systems::ros, coordinate_systems::unity) == vec3<T>{-p.y, p.z, p.x});
        // Unity (right, up, forward in meters) to Unreal (forward, right, up in centimeters).
        const vec3<T> ue = convert_point(p, coordinate_systems::unity, coordinate_systems::unreal);
        CHECK(ue == vec3<T>{p.z, p.x, p.y} * T(100));
        // glTF to Unity keeps the asset's front at +Z: x is mirrored.
        CHECK(convert_point(p, coordinate_systems::gltf, coordinate_systems::unity) == vec3<T>{-p.x, p.y, p.z});
        CHECK(convert_rotation(q, coordinate_systems::gltf, coordinate_systems::unity) ==
              quat<T>{q.x, -q.y, -q.z, q.w});
    }
}

TEST_CASE_TEMPLATE("rotations commute with the conversion: C R C^T in long double, rotate(q', C v) = C rotate(q, v)", T,
                   float, double) {
    rng g(0xba52);
    const long double u = rota_test::unit_roundoff<T>;
    for (const published& a : tools)
        for (const published& b : tools)
            for (int i = 0; i < 200; ++i) {
                const quat<T> q = g.unit_quat<T>();
                const vec3<T> v = g.vec3_in(T(-3), T(3));
                const quat<T> qb = convert_rotation(q, a.system, b.system);
                const vec3<T> vb = convert_direction(v, a.system, b.system);
                // rotate's error on each side (about 6u |v| per component), the conversions exact.
                const long double scale = length(cast<long double>(v));
                CHECK(max_error(rotate(qb, vb), convert_direction(rotate(q, v), a.system, b.system)) <= 12 * u * scale);
                // The matrix of the converted quaternion is C R C^T of the original's, in long double.
                const mat3<long double> c = change_of_basis<long double>(a.system, b.system);
                const mat3<long double> r = to_mat3(cast<long double>(q));
                CHECK(max_error(to_mat3(qb), c * r * transpose(c)) <= 8 * u);
                CHECK(max_error(convert_rotation(to_mat3(q), a.system, b.system), c * r * transpose(c)) <= 8 * u);
                // Round trips are exact.
                CHECK(convert_rotation(qb, b.system, a.system) == q);
                CHECK(convert_direction(vb, b.system, a.system) == v);
            }
}

TEST_CASE_TEMPLATE("transforms and units: S M S^-1 moves converted points as M moves the originals", T, float, double) {
    rng g(0xba53);
    const long double u = rota_test::unit_roundoff<T>;
    for (const published& a : tools)
        for (const published& b : tools)
            for (int i = 0; i < 100; ++i) {
                const mat3<T> linear = to_mat3(g.unit_quat<T>()) * mat3<T>::diagonal(g.vec3_in(T(0.5), T(2)));
                const mat4<T> m = to_mat4(linear, g.vec3_in(T(-5), T(5)));
                const vec3<T> p = g.vec3_in(T(-5), T(5));
                const mat4<T> mb = convert_transform(m, a.system, b.system);
                const vec3<T> lhs = transform_point(mb, convert_point(p, a.system, b.system));
                const vec3<T> rhs = convert_point(transform_point(m, p), a.system, b.system);
                // Both sides: a transform_point (gamma_4 of |M| |p| + |t|, ~20 in these units) and the unit
                // scale (one rounding each, for 100 and 0.01): within 32u of the converted size.
                const long double size = ld(unit_scale<T>(a.system, b.system)) * 40;
                CHECK(max_error(lhs, rhs) <= 32 * u * size);
                CHECK(mb(3, 3) == T(1));
            }
    CHECK(all_nan(convert_transform(mat3<T>::identity(), mat4<T>{}, T(0))));
}

TEST_CASE_TEMPLATE("invalid systems, units and bases", T, float, double) {
    const coordinate_system broken{signed_axis::pos_x, signed_axis::neg_x, signed_axis::pos_z, 1.0};
    CHECK_FALSE(is_valid(broken));
    CHECK(all_nan(change_of_basis<T>(broken, coordinate_systems::unity)));
    CHECK(all_nan(convert_point(vec3<T>{1, 2, 3}, coordinate_systems::unity, broken)));
    const coordinate_system no_unit{signed_axis::pos_x, signed_axis::pos_y, signed_axis::pos_z, 0.0};
    CHECK(std::isnan(unit_scale<T>(no_unit, coordinate_systems::unity)));
    CHECK(all_nan(convert_point(vec3<T>{1, 2, 3}, no_unit, coordinate_systems::unity)));
    CHECK(convert_direction(vec3<T>{1, 2, 3}, no_unit, coordinate_systems::unity) == vec3<T>{1, 2, 3});
    CHECK(is_valid(coordinate_system{}));
    CHECK(handedness_of(coordinate_system{}) == handedness::right);
    // Custom bases: any orthogonal matrix; others trip the precondition.
    const mat3<T> mirror = mat3<T>::diagonal({1, -1, 1});
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    CHECK(convert_rotation(mirror, q) == quat<T>{-q.x, q.y, -q.z, q.w});
    quat<T> r;
    CHECK(rota_test::asserts_during([&] { r = convert_rotation(mat3<T>::diagonal({2, 1, 1}), q); }) == 1);
    CHECK(all_nan(convert_rotation(mirror, quat<T>{rota_test::nan_v<T>(), 0, 0, 1})));
}
