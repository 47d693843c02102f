// SPDX-License-Identifier: MIT
// rota/rotation/kinematics.hpp: angular velocity between two orientations, the time derivative of
// a quaternion, and integrating an orientation over a time step by the exponential map, each in
// the world (fixed) frame or in the body (moving) frame.
//
// Conventions. An orientation q (unit quaternion, {x, y, z, w}, Hamilton product, active: it takes
// body coordinates to world coordinates, v_world = rotate(q, v_body)) turns with the angular
// velocity omega, in radians per second, right-handed about omega's direction. omega is
//   world   expressed in the fixed axes (what a tracking camera measures):
//           q(t + dt) = exp(omega dt) q(t),  dq/dt = 1/2 (omega, 0) q;
//   body    expressed in the moving axes of q (what a gyroscope strapped to the body reads):
//           q(t + dt) = q(t) exp(omega dt),  dq/dt = 1/2 q (omega, 0);
// with exp(r) = from_rotvec(r) (rotation/so3.hpp), and omega_world = rotate(q, omega_body). Both are
// exact for an omega that is constant over the step (J. Sola, "Quaternion kinematics for the
// error-state Kalman filter", arXiv:1711.02508, 2017, the sections on time derivatives and on
// the integration of rotation rates, whose "global" and "local" are rota's world and body). The
// factor 1/2 belongs to the quaternion derivative only: the rotation vector of the step is
// omega dt, not omega dt / 2. Matrices: dR/dt = hat(omega_world) R = R hat(omega_body).
#pragma once

#include <cmath>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "matrix.hpp"
#include "so3.hpp"

namespace rota {

/// The frame in which an angular velocity is expressed (see the header comment).
enum class velocity_frame {
    world,  // fixed axes: q(t + dt) = exp(omega dt) q(t)
    body,   // the moving axes of q: q(t + dt) = q(t) exp(omega dt)
};

namespace detail {
/// A quaternion read as a rotation: the zero quaternion is the identity (docs/design.md, bad-input
/// policy); any other is used as given (the formulas below are ratios or are normalised after).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> zero_as_identity(const quat<T>& q) noexcept {
    return q == quat<T>{0, 0, 0, 0} ? quat<T>{} : q;
}
}  // namespace detail

/// The constant angular velocity that turns q0 into q1 in the time dt, along the short way: the
/// omega with q1 = exp(omega dt) q0 (world, the default) or q1 = q0 exp(omega dt) (body), |omega dt|
/// <= pi. That is to_rotvec(q1 q0*) / dt (world) and to_rotvec(q0* q1) / dt (body): the logarithm of
/// the relative rotation (Sola 2017; to_rotvec is accurate for tiny and near half-turn angles, so
/// 60 Hz frames 1e-6 rad apart keep their digits, where 2 acos(w) / dt would keep none in float).
///   - q and -q are the same orientation: the result does not depend on the signs of q0 and q1;
///   - q0 and q1 need not be unit (the relative rotation is normalised); the zero quaternion is the
///     identity;
///   - relative rotations of exactly pi have two short ways: the one to_rotvec returns (its
///     canonical tie-break) is taken;
///   - dt < 0 is allowed (the velocity that runs backward from q0 to q1); dt = 0 has no answer and
///     gives all-NaN, as do NaN or infinite components or dt.
/// Accuracy: the angle of the relative rotation to a few ulps (absolute), divided by dt.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> angular_velocity(const quat<T>& q0, const quat<T>& q1, T dt,
                                                 velocity_frame frame) noexcept {
    if (detail::exactly_equal(dt, T(0)) || !detail::is_finite(dt)) return detail::all_nan<vec3<T>>();
    const quat<T> a = detail::zero_as_identity(q0), b = detail::zero_as_identity(q1);
    const quat<T> relative = frame == velocity_frame::body ? conjugate(a) * b : b * conjugate(a);
    return to_rotvec(relative) / dt;
}
/// angular_velocity(q0, q1, dt, velocity_frame::world).
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> angular_velocity(const quat<T>& q0, const quat<T>& q1, T dt) noexcept {
    return angular_velocity(q0, q1, dt, velocity_frame::world);
}

/// The same for rotation matrices: to_rotvec(R1 R0^T) / dt (world) or to_rotvec(R0^T R1) / dt (body).
/// Precondition: R0 and R1 are rotations (to_quat's check, ROTA_ASSERT); dt as above.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> angular_velocity(const mat3<T>& r0, const mat3<T>& r1, T dt,
                                                 velocity_frame frame = velocity_frame::world) noexcept {
    if (detail::exactly_equal(dt, T(0)) || !detail::is_finite(dt)) return detail::all_nan<vec3<T>>();
    return angular_velocity(to_quat(r0), to_quat(r1), dt, frame);
}

/// The time derivative of the orientation q turning with angular velocity omega:
/// dq/dt = 1/2 (omega, 0) q (world) or 1/2 q (omega, 0) (body) (Sola 2017). It is orthogonal to q
/// (dot(q, dq/dt) = 0) for any q, and the angular velocity comes back as 2 vector_part(dq/dt q*)
/// (world) or 2 vector_part(q* dq/dt) (body) for unit q. q is used as given (the derivative of the
/// path q(t) scales with |q|); NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> derivative(const quat<T>& q, const vec3<T>& omega,
                                                     velocity_frame frame = velocity_frame::world) noexcept {
    const quat<T> w = pure_quat(omega * T(0.5));
    return frame == velocity_frame::body ? q * w : w * q;
}

/// The orientation after turning from q with the constant angular velocity omega for the time dt:
/// exp(omega dt) q (world, the default) or q exp(omega dt) (body), normalised, the exponential-map
/// step of Sola 2017 (exact for constant omega at any |omega dt|, unlike q + dq/dt dt, which is not
/// a rotation; several small steps of a constant omega equal one large step to rounding).
///   - the result is unit (it is normalised, so a loop of steps does not drift off the unit sphere);
///     q need not be unit, and the zero quaternion is the identity;
///   - omega dt = 0 gives normalize(q); dt < 0 steps backward;
///   - |omega dt| beyond pi is a rotation by that angle (it goes around); from_rotvec takes lengths
///     that overflow their square;
///   - NaN or infinite components of q, omega or dt (or an omega dt that overflows) give all-NaN.
/// Accuracy: within a few ulps of the exact rotation (from_rotvec's (6 + 1.5 |omega dt|) u, one
/// product and the normalisation).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> integrate(const quat<T>& q, const vec3<T>& omega, T dt, velocity_frame frame) noexcept {
    const quat<T> a = detail::zero_as_identity(q);
    const quat<T> step = from_rotvec(omega * dt);
    return normalize(frame == velocity_frame::body ? a * step : step * a);
}
/// integrate(q, omega, dt, velocity_frame::world).
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> integrate(const quat<T>& q, const vec3<T>& omega, T dt) noexcept {
    return integrate(q, omega, dt, velocity_frame::world);
}

}  // namespace rota
