// SPDX-License-Identifier: MIT
// Tests of rota/rotation/kinematics.hpp against closed forms computed in long double: a rotation at a
// constant rate about a fixed axis, q1 = exp(omega dt) q0 (world) and q0 exp(omega dt) (body) for
// random omega, the quaternion derivative 1/2 omega q, the frame relation omega_world =
// rotate(q, omega_body); integrate against exp(omega dt) q and against many small steps; the
// documented results for dt = 0, NaN, infinity, the zero quaternion and non-unit input.
#include <cmath>
#include <cstddef>
#include <rota/rotation/kinematics.hpp>
#include <string>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::asserts_during;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;
using rota_test::rotate_ld;

namespace {
using qld = quat<long double>;
using vld = vec3<long double>;

// exp(r) = (r / |r| sin(|r| / 2), cos(|r| / 2)) in long double: the closed form of the rotation by
// |r| about r / |r|.
qld exp_ld(const vld& r) {
    const long double a = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    if (a == 0) return {};
    const long double s = std::sin(a / 2) / a;
    return {r.x * s, r.y * s, r.z * s, std::cos(a / 2)};
}

template <class T>
struct motion {
    quat<T> q0, q1;
    vec3<T> omega;
    T dt;
    long double angle;  // |omega dt|
};

// A unit q0, an omega with |omega dt| in (0, pi - 0.01) (tiny half of the time) and q1 =
// exp(omega dt) q0 (world) or q0 exp(omega dt) (body), computed in long double and rounded.
template <class T>
motion<T> random_motion(rng& g, velocity_frame frame) {
    motion<T> m;
    m.q0 = g.unit_quat<T>();
    m.dt = g.uniform(T(0.001), T(0.1));
    const long double angle =
        g.uniform(0.0, 1.0) < 0.5 ? g.uniform(0.0L, 3.13L) : std::pow(10.0L, g.uniform(-7.0L, -1.0L));
    m.omega = cast<T>(cast<long double>(g.unit_vec3<T>()) * (angle / ld(m.dt)));
    const vld r = cast<long double>(m.omega) * ld(m.dt);
    m.angle = length(r);
    const qld e = exp_ld(r), q0 = cast<long double>(m.q0);
    m.q1 = cast<T>(frame == velocity_frame::world ? e * q0 : q0 * e);
    return m;
}
}  // namespace

TEST_CASE_TEMPLATE("angular_velocity: constant rate about a fixed axis gives rate * axis (both frames)", T, float,
                   double) {
    rng g(0x4b01);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 2000; ++i) {
        const vld n = cast<long double>(g.unit_vec3<T>());
        const long double a0 = g.uniform(-3.0L, 3.0L), rate = g.uniform(-20.0L, 20.0L);
        const T dt = T(1) / T(60);
        const long double a1 = a0 + rate * ld(dt);
        const auto about = [&](long double a) {
            return cast<T>(qld::from_parts(n * std::sin(a / 2), std::cos(a / 2)));
        };
        const quat<T> q0 = about(a0), q1 = about(a1);
        // q0 and q1 rounded to T: each rotation is within 4u rad of the exact one; the product and
        // to_rotvec add <= 16u + 32u |rate dt|; divided by dt.
        const long double bound = (8 + 16 + 32 * std::fabs(rate * ld(dt))) * u / ld(dt);
        CHECK(max_error(angular_velocity(q0, q1, dt), n * rate) <= bound);
        CHECK(max_error(angular_velocity(q0, q1, dt, velocity_frame::body), n * rate) <= bound);
    }
}

TEST_CASE_TEMPLATE("angular_velocity inverts q1 = exp(omega dt) q0 (world) and q0 exp(omega dt) (body); 10^4 cases", T,
                   float, double) {
    rng g(0x4b02);
    const long double u = rota_test::unit_roundoff<T>;
    for (const velocity_frame frame : {velocity_frame::world, velocity_frame::body}) {
        long double worst = 0;
        for (int i = 0; i < 10000; ++i) {
            const motion<T> m = random_motion<T>(g, frame);
            const vec3<T> omega = angular_velocity(m.q0, m.q1, m.dt, frame);
            // Rounding q1 to T moves it by <= 4u rad (q0 is exact input); the product q1 q0* is within
            // gamma_4 per component (8u rad); to_rotvec adds <= 16u absolute + 32u |omega dt| relative;
            // the division u relative. In omega dt units: (4 + 8 + 16 + 33 |omega dt|) u, relative to
            // |omega dt| where that is larger: checked as (28 + 33 |omega dt|) u / dt per component.
            const long double bound = (28 + 33 * m.angle) * u / ld(m.dt);
            const long double err = max_error(omega, m.omega);
            worst = std::fmax(worst, err / bound);
            CHECK(err <= bound);
            // The signs of q0 and q1 do not matter (the relative rotation is canonicalised).
            CHECK(angular_velocity(-m.q0, m.q1, m.dt, frame) == omega);
            CHECK(angular_velocity(m.q0, -m.q1, m.dt, frame) == omega);
        }
        MESSAGE(std::string(frame == velocity_frame::world ? "world" : "body")
                << ": worst error / bound = " << double(worst));
    }
}

TEST_CASE_TEMPLATE("the two frames: omega_world = rotate(q0, omega_body); not the same vector unless q0 fixes it", T,
                   float, double) {
    rng g(0x4b03);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 5000; ++i) {
        const motion<T> m = random_motion<T>(g, velocity_frame::world);
        const vec3<T> world = angular_velocity(m.q0, m.q1, m.dt);
        const vec3<T> body = angular_velocity(m.q0, m.q1, m.dt, velocity_frame::body);
        // Two results within (28 + 33 |omega dt|) u / dt each, and one rotation (a few u |omega|).
        const long double bound = 2 * (28 + 33 * m.angle) * u / ld(m.dt) + 8 * u * length(cast<long double>(world));
        CHECK(max_error(rotate_ld(m.q0, body), world) <= bound);
    }
    // The frame mistake of moble/quaternion#164: for q0 = a quarter turn about z and a world spin about
    // x, the body frame sees the spin about -y.
    const quat<T> q0 = rotation_z(half_pi<T>);
    const quat<T> q1 = rotation_x(T(0.1)) * q0;
    CHECK(max_error(angular_velocity(q0, q1, T(1)), vec3<T>{T(0.1), 0, 0}) <= 16 * u);
    CHECK(max_error(angular_velocity(q0, q1, T(1), velocity_frame::body), vec3<T>{0, T(-0.1), 0}) <= 16 * u);
}

TEST_CASE_TEMPLATE("derivative: 1/2 omega q and 1/2 q omega, orthogonal to q, and omega comes back", T, float, double) {
    rng g(0x4b04);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 5000; ++i) {
        const quat<T> q = g.unit_quat<T>();
        const vec3<T> omega = g.vec3_in(T(-10), T(10));
        const qld w = qld::from_parts(cast<long double>(omega) * 0.5L, 0), ql = cast<long double>(q);
        const qld world = w * ql, body = ql * w;
        // Each component: three products of exact halves with q's components, two sums: gamma_3 times
        // sum |terms| <= |omega| / 2 |q| (Cauchy-Schwarz).
        const long double bound = rota_test::gamma<T>(3) * length(cast<long double>(omega)) / 2;
        const quat<T> dw = derivative(q, omega), db = derivative(q, omega, velocity_frame::body);
        CHECK(max_error(dw, world) <= bound);
        CHECK(max_error(db, body) <= bound);
        CHECK(std::fabs(ld(dot(cast<long double>(q), cast<long double>(dw)))) <= 4 * bound);
        // omega = 2 vector_part(dq/dt q*) (world) = 2 vector_part(q* dq/dt) (body), for unit q.
        const vld back_w = 2.0L * vector_part(cast<long double>(dw) * conjugate(ql));
        const vld back_b = 2.0L * vector_part(conjugate(ql) * cast<long double>(db));
        const long double scale = length(cast<long double>(omega));
        CHECK(max_error(back_w, omega) <= 8 * bound + 4 * u * scale);
        CHECK(max_error(back_b, omega) <= 8 * bound + 4 * u * scale);
    }
    static_assert(derivative(quatd{}, vec3d{2, 0, 0}) == quatd{1, 0, 0, 0});
    CHECK(all_nan(derivative(quat<T>{}, vec3<T>{rota_test::nan_v<T>(), 0, 0})));
}

TEST_CASE_TEMPLATE("integrate: exp(omega dt) q and q exp(omega dt) in long double; unit; steps add up", T, float,
                   double) {
    rng g(0x4b05);
    const long double u = rota_test::unit_roundoff<T>;
    for (const velocity_frame frame : {velocity_frame::world, velocity_frame::body}) {
        long double worst = 0;
        for (int i = 0; i < 10000; ++i) {
            const quat<T> q = g.unit_quat<T>();
            const vec3<T> omega = g.vec3_in(T(-30), T(30));
            const T dt = g.uniform(T(0), T(0.2));
            const vld r = cast<long double>(omega) * ld(dt);
            const qld e = exp_ld(r), ql = cast<long double>(q);
            const qld ref = frame == velocity_frame::world ? e * ql : ql * e;
            // from_rotvec of the rounded omega dt: (6 + 1.5 |r|) u plus |r| u for the rounding of
            // omega * dt; the product gamma_4 (4u per component of unit factors); the normalisation 3u.
            const long double bound = (13 + 2.5L * length(r)) * u;
            const quat<T> out = integrate(q, omega, dt, frame);
            const long double err = max_error(out, ref);
            worst = std::fmax(worst, err / bound);
            CHECK(err <= bound);
            CHECK(std::fabs(ld(length(cast<long double>(out))) - 1) <= 3 * u);
            // The round trip through angular_velocity, for |omega dt| < pi (the short way).
            if (length(r) < 3.1L && dt > T(0.01)) {
                const long double trip = (28 + 33 * length(r)) * u / ld(dt) + bound / ld(dt) * 2;
                CHECK(max_error(angular_velocity(q, out, dt, frame), omega) <= trip);
            }
        }
        MESSAGE(std::string(frame == velocity_frame::world ? "world" : "body")
                << ": worst error / bound = " << double(worst));
    }
    // A constant omega in 1000 steps is the one large step, to 1000 times the per-step rounding.
    const quat<T> q = g.unit_quat<T>();
    const vec3<T> omega{T(0.3), T(-1.2), T(2.1)};
    quat<T> stepped = q;
    for (int i = 0; i < 1000; ++i) stepped = integrate(stepped, omega, T(0.001));
    CHECK(rota_test::rotation_angle_between(stepped, integrate(q, omega, T(1))) <= 1000 * 16 * u);
    // The body-frame step is the world step of the rotated omega.
    const vec3<T> omega_b{T(0.5), T(0.25), T(-1)};
    CHECK(rota_test::rotation_angle_between(integrate(q, omega_b, T(0.5), velocity_frame::body),
                                            integrate(q, rotate(q, omega_b), T(0.5))) <= 64 * u);
}

TEST_CASE_TEMPLATE("kinematics: dt = 0, NaN, infinity, zero and non-unit quaternions, half turns", T, float, double) {
    const T inf = std::numeric_limits<T>::infinity(), nan = rota_test::nan_v<T>();
    const long double u = rota_test::unit_roundoff<T>;
    const quat<T> q0 = normalize(quat<T>{1, 2, 3, 4}), q1 = normalize(quat<T>{-2, 1, 0, 3});
    CHECK(all_nan(angular_velocity(q0, q1, T(0))));
    CHECK(all_nan(angular_velocity(q0, q1, inf)));
    CHECK(all_nan(angular_velocity(q0, q1, nan)));
    CHECK(all_nan(angular_velocity(quat<T>{nan, 0, 0, 1}, q1, T(1))));
    CHECK(all_nan(angular_velocity(q0, q1, T(0), velocity_frame::body)));
    CHECK(all_nan(angular_velocity(to_mat3(q0), to_mat3(q1), T(0))));
    // The zero quaternion is the identity; lengths do not matter.
    CHECK(angular_velocity(quat<T>{0, 0, 0, 0}, q1, T(0.5)) == angular_velocity(quat<T>{}, q1, T(0.5)));
    CHECK(max_error(angular_velocity(q0 * T(2), q1 * T(3), T(0.5)), angular_velocity(q0, q1, T(0.5))) <= 64 * u);
    // No motion: 0 without contraction. With it, the vector part of q0 q0* (unit q0) is 2 gamma_4 from
    // 0 (its a b - a b terms leave one product's rounding), the angle twice that, over dt = 0.5: k = 8
    // gamma_4, scale 1. (Not an exactness claim of angular_velocity's documentation.)
    CHECK(rota_test::same_unless_contracted(angular_velocity(q0, q0, T(0.5)), vec3<T>{}, 8 * rota_test::gamma<T>(4)));
    // Negative dt runs backward: the same path, the opposite velocity.
    CHECK(max_error(angular_velocity(q0, q1, T(-0.5)), -angular_velocity(q0, q1, T(0.5))) <= 8 * u);
    // A half turn: |omega dt| = pi.
    CHECK(std::fabs(ld(length(angular_velocity(quat<T>{}, quat<T>{0, 0, 1, 0}, T(1)))) - 3.14159265358979323846L) <=
          8 * u);
    // Matrices: the same as the quaternions; non-rotations trip the precondition.
    CHECK(max_error(angular_velocity(to_mat3(q0), to_mat3(q1), T(0.5)), angular_velocity(q0, q1, T(0.5))) <= 64 * u);
    vec3<T> w;
    CHECK(asserts_during([&] { w = angular_velocity(mat3<T>::diagonal({1, 1, -1}), to_mat3(q1), T(1)); }) >= 1);
    // integrate: NaN and infinity give NaN; the zero quaternion is the identity; omega dt = 0 keeps q.
    CHECK(all_nan(integrate(q0, vec3<T>{nan, 0, 0}, T(1))));
    CHECK(all_nan(integrate(q0, vec3<T>{1, 0, 0}, inf)));
    CHECK(all_nan(integrate(q0, vec3<T>{0, 0, 0}, inf)));
    CHECK(all_nan(integrate(quat<T>{nan, 0, 0, 1}, vec3<T>{1, 0, 0}, T(1))));
    CHECK(integrate(quat<T>{0, 0, 0, 0}, vec3<T>{1, 0, 0}, T(1)) == normalize(from_rotvec(vec3<T>{1, 0, 0})));
    CHECK(integrate(q0, vec3<T>{}, T(1)) == normalize(q0));
    CHECK(max_error(integrate(q0 * T(5), vec3<T>{1, 2, 3}, T(0.1)), integrate(q0, vec3<T>{1, 2, 3}, T(0.1))) <= 8 * u);
    // Huge omega dt: a rotation by that angle (mod 2 pi), never NaN.
    const T big = std::numeric_limits<T>::max() / T(4);
    CHECK(is_finite(integrate(q0, vec3<T>{big, big, big}, T(1))));
}
