// SPDX-License-Identifier: MIT
// rota/rotation/euler_continuity.hpp: Euler angles that do not jump from frame to frame, for
// exporters and editors writing animation curves: among all the angle triples of a rotation, the one
// nearest to the previous frame's (Blender's make_compatible; Maya's and Blender's Euler filters).
//
// The angle triples of one rotation in one order (rotation/euler.hpp's conventions) are
//   (a0 + 2 pi k0, a1 + 2 pi k1, a2 + 2 pi k2)             for any integers k,
//   (a0 + pi + 2 pi k0, pi - a1 + 2 pi k1, a2 + pi + 2 pi k2)   (Tait-Bryan), or
//   (a0 + pi + 2 pi k0, -a1 + 2 pi k1, a2 + pi + 2 pi k2)       (proper Euler), the alternate branch
// (R_i(a + pi) R_j(-b) = R_i(a) R_j(b) R_i(pi) with the pi moved through the middle factor; Shoemake,
// "Euler Angle Conversion", Graphics Gems IV, 1994, and Blender's compatible_eul), and at gimbal lock
// the whole family a0 + s a2 = c (+ 2 pi k), in which only that combination is defined: s = +1 or -1
// by the order and the lock (Tait-Bryan a1 = +pi/2 or proper a1 = 0: the angles of the outer factors
// add in the canonical frame; a1 = -pi/2 or pi: they subtract; the odd axis orders and the extrinsic
// orders flip the sign of the canonical frame's last angle, as in euler.hpp).
// "Nearest" is the Euclidean distance between the triples, |a - previous|^2 summed over the three
// angles: each angle's 2 pi shift is chosen on its own (the distance is a sum), then the nearer
// branch; at lock the family member nearest the previous (a0, a2) splits the change of c evenly:
// a0 = p0 + e / 2, a2 = p2 + s e / 2, e = c - (p0 + s p2) wrapped to (-pi, pi].
// The angles are no longer in euler.hpp's ranges (that is the point: they continue the previous
// frame's), and they still rebuild the rotation. An angle already nearest to the previous one is
// returned bit for bit.
#pragma once

#include <cmath>
#include <cstddef>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "euler.hpp"

namespace rota {

namespace detail {

/// x + 2 pi k nearest to p (x itself, bit for bit, when it is within pi of p).
template <class T>
[[nodiscard]] ROTA_FUNC T nearest_turn(T x, T p) noexcept {
    const T k = std::nearbyint((p - x) / two_pi<T>);
    return detail::exactly_equal(k, T(0)) ? x : x + k * two_pi<T>;
}

template <class T>
[[nodiscard]] ROTA_FUNC T squared_distance(const vec3<T>& a, const vec3<T>& b) noexcept {
    return length_squared(a - b);
}

/// Whether a1 is at gimbal lock within euler_lock_tolerance (the distance to the lock as tan).
template <class T>
[[nodiscard]] ROTA_FUNC bool euler_at_lock(T a1, euler_order order) noexcept {
    const T c = std::cos(a1), s = std::sin(a1);
    return is_proper_euler(order) ? detail::abs(s) <= euler_lock_tolerance<T> * detail::abs(c)
                                  : detail::abs(c) <= euler_lock_tolerance<T> * detail::abs(s);
}

/// The sign s of the combination a0 + s a2 that a rotation at lock depends on (see the header comment):
/// sigma = +1 at Tait-Bryan a1 = pi/2 and proper a1 = 0 (the canonical product's outer angles add),
/// -1 at -pi/2 and pi; times -1 for the Tait-Bryan orders whose canonical frame is odd (euler.hpp's
/// euler_frame: axes (i, j) with j != i + 1 mod 3, i the first axis of the canonical product, which is
/// the order's last axis for extrinsic orders).
template <class T>
[[nodiscard]] ROTA_FUNC T lock_sign(T a1, euler_order order) noexcept {
    const bool proper = is_proper_euler(order);
    const T sigma = proper ? (std::cos(a1) > T(0) ? T(1) : T(-1)) : (std::sin(a1) > T(0) ? T(1) : T(-1));
    const int i = euler_axis(order, is_intrinsic(order) ? 0 : 2), j = euler_axis(order, 1);
    const bool odd = j != (i + 1) % 3;
    return odd && !proper ? -sigma : sigma;
}

template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> compatible(const vec3<T>& angles, const vec3<T>& previous, euler_order order,
                                           bool lock) noexcept {
    if (!is_finite(angles) || !is_finite(previous)) return all_nan<vec3<T>>();
    if (lock) {
        const T s = lock_sign(angles.y, order);
        const T e = wrap_angle((angles.x + s * angles.z) - (previous.x + s * previous.z));
        return {previous.x + e / T(2), nearest_turn(angles.y, previous.y), previous.z + s * (e / T(2))};
    }
    const vec3<T> first{nearest_turn(angles.x, previous.x), nearest_turn(angles.y, previous.y),
                        nearest_turn(angles.z, previous.z)};
    const T middle = is_proper_euler(order) ? -angles.y : pi<T> - angles.y;
    const vec3<T> second{nearest_turn(angles.x + pi<T>, previous.x), nearest_turn(middle, previous.y),
                         nearest_turn(angles.z + pi<T>, previous.z)};
    return squared_distance(second, previous) < squared_distance(first, previous) ? second : first;
}

/// to_euler(r, order) (r a matrix or quaternion) continued from `previous`, with the lock that
/// to_euler decided.
template <class R, class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler_continued(const R& r, euler_order order,
                                                           const vec3<T>& previous) noexcept {
    euler_result<T> e = rota::to_euler(r, order);
    e.angles = compatible(e.angles, previous, order, e.gimbal_lock);
    if (!is_finite(e.angles)) e.gimbal_lock = false;
    return e;
}

}  // namespace detail

/// The angle triple of the same rotation as `angles` (in `order`) nearest to `previous`: the 2 pi
/// shifts of each angle and the alternate branch, and, when a1 is at gimbal lock (within
/// euler_lock_tolerance), the member of the lock family nearest to previous (see the header comment).
/// Blender's make_compatible, exact where Blender's is heuristic (its 180-degree flip test). NaN or
/// infinite components in either triple give all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> make_compatible(const vec3<T>& angles, const vec3<T>& previous,
                                                euler_order order) noexcept {
    return detail::compatible(angles, previous, order, detail::euler_at_lock(angles.y, order));
}

/// The Euler angles of the rotation matrix r in `order`, continuing `previous` (the last frame's
/// angles): make_compatible(to_euler(r, order).angles, previous, order), with the lock decided by
/// to_euler (gimbal_lock says whether the frame was at lock, as there). The same precondition as
/// to_euler(r, order) (a rotation, ROTA_ASSERT). NaN in r or previous gives NaN angles and
/// gimbal_lock = false.
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const mat3<T>& r, euler_order order,
                                                 const vec3<T>& previous) noexcept {
    return detail::to_euler_continued(r, order, previous);
}

/// The same for a quaternion (q need not be unit; q and -q give the same angles).
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const quat<T>& q, euler_order order,
                                                 const vec3<T>& previous) noexcept {
    return detail::to_euler_continued(q, order, previous);
}

/// An Euler filter over a sequence of n frames of angles in `order` (an exported animation curve):
/// out[0] = angles[0], and each later frame is make_compatible(angles[i], out[previous], order), the
/// previous being the last frame with a finite result, so one NaN frame (NaN in its output) does not
/// poison the rest. `out` may be `angles` (in place). No allocation. Precondition: both pointers are
/// non-null when n > 0 (ROTA_ASSERT; with assertions off nothing is written).
template <class T>
ROTA_FUNC void euler_filter(const vec3<T>* angles, std::size_t n, euler_order order, vec3<T>* out) noexcept {
    ROTA_ASSERT(n == 0 || (angles != nullptr && out != nullptr), "rota::euler_filter: null array");
    if (n == 0 || angles == nullptr || out == nullptr) return;
    vec3<T> previous = angles[0];
    bool have = is_finite(previous);
    out[0] = angles[0];
    for (std::size_t i = 1; i < n; ++i) {
        const vec3<T> a = angles[i];
        out[i] = have ? make_compatible(a, previous, order) : (is_finite(a) ? a : detail::all_nan<vec3<T>>());
        if (is_finite(out[i])) {
            previous = out[i];
            have = true;
        }
    }
}

/// The continuous Euler curve of a sequence of n rotations: out[0] = to_euler(rotations[0],
/// order).angles (in euler.hpp's ranges), each later frame to_euler(rotations[i], order, previous)
/// with the previous as in euler_filter. `out` holds n angle triples. No allocation. Precondition:
/// both pointers non-null when n > 0 (ROTA_ASSERT; with assertions off nothing is written).
template <class T>
ROTA_FUNC void euler_filter(const quat<T>* rotations, std::size_t n, euler_order order, vec3<T>* out) noexcept {
    ROTA_ASSERT(n == 0 || (rotations != nullptr && out != nullptr), "rota::euler_filter: null array");
    if (n == 0 || rotations == nullptr || out == nullptr) return;
    vec3<T> previous{};
    bool have = false;
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = have ? to_euler(rotations[i], order, previous).angles : to_euler(rotations[i], order).angles;
        if (is_finite(out[i])) {
            previous = out[i];
            have = true;
        }
    }
}

}  // namespace rota
