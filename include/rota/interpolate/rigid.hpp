// SPDX-License-Identifier: MIT
// rota/interpolate/rigid.hpp: interpolating rigid motions and general affine transforms (lecture,
// "Interpolating rigid motion" and "Handling affine transformation"): a pose's position and
// orientation interpolated separately, and the lecture's 7-step interpolation of two affine
// matrices through their polar decompositions (K. Shoemake and T. Duff, "Matrix Animation and
// Polar Decomposition", Graphics Interface 92). Screw-motion interpolation of rigid motions is
// sclerp (rota/transform/dual_quat.hpp).
#pragma once

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"
#include "../rotation/matrix.hpp"
#include "../transform/polar.hpp"
#include "rotation.hpp"

namespace rota {

// ---- rigid motion ---------------------------------------------------------------------------------

/// A position and an orientation (lecture, "Interpolating rigid motion": "3D objects have
/// orientation r and position p"); to_mat4(pose) is the transform T(position) R(orientation),
/// which rotates about the object's origin first, then moves it.
template <class T>
struct rigid_pose {
    vec3<T> position{};     ///< the object's origin, in world coordinates
    quat<T> orientation{};  ///< the rotation about that origin (unit; identity by default)
};

/// \name Rigid pose aliases
///@{

/// rigid_pose of float (f) and double (d).
using rigid_posef = rigid_pose<float>;
using rigid_posed = rigid_pose<double>;
///@}

/// The transform T(position) R(orientation) of a pose: to_mat4(pose.orientation, pose.position).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> to_mat4(const rigid_pose<T>& pose) noexcept {
    return to_mat4(pose.orientation, pose.position);
}

/// The lecture's in-between of two key poses: p(t) = (1 - t) p1 + t p2 and q(t) = slerp(q1, q2, t),
/// handled separately. The origin of the object moves on a straight line while it turns at
/// constant speed; dual_quat.hpp's sclerp instead moves every point along the screw motion.
/// Endpoints exact; t outside [0, 1] extrapolates both parts.
template <class T>
[[nodiscard]] ROTA_FUNC rigid_pose<T> interpolate_rigid(const vec3<T>& p1, const quat<T>& q1, const vec3<T>& p2,
                                                        const quat<T>& q2, T t) noexcept {
    return {lerp(p1, p2, t), slerp(q1, q2, t)};
}
/// The same for two poses: interpolate_rigid(a.position, a.orientation, b.position, b.orientation, t).
template <class T>
[[nodiscard]] ROTA_FUNC rigid_pose<T> interpolate_rigid(const rigid_pose<T>& a, const rigid_pose<T>& b, T t) noexcept {
    return interpolate_rigid(a.position, a.orientation, b.position, b.orientation, t);
}

// ---- interpolating affine transforms -------------------------------------------------------------

/// The in-between of two affine transforms by the lecture's algorithm ("Handling affine
/// transformation", after Shoemake and Duff, "Matrix Animation and Polar Decomposition", GI 92):
///   1. the translations p1, p2 (last columns);
///   2. the polar decompositions of the linear parts, L_i = R_i D_i (polar.hpp), D_i = sign_i S_i;
///   3. p(t) = (1 - t) p1 + t p2 and D(t) = (1 - t) D1 + t D2 (component-wise);
///   4.-6. q_i = to_quat(R_i), q(t) = slerp(q1, q2, t) (the short way), R(t) = to_mat3(q(t));
///   7. M(t) = [R(t) D(t), p(t); 0 0 0 1].
/// So a rotation turns at constant speed instead of shrinking (lerp of the matrices), a scale or
/// shear changes linearly, and TRS inputs without shear give trs(lerp(t), slerp(q), lerp(s)).
///   - Exact at the ends: t = 0 gives M1 and t = 1 gives M2 (their last row read as (0, 0, 0, 1)).
///   - The last rows are not read: the inputs are taken as affine.
///   - Reflections: the sign of a mirrored linear part (det < 0) is folded into its stretch,
///     D = -S, so M = R D with R always a rotation. Two mirrored inputs stay mirrored at every t
///     (D(t) = -S(t)); between a mirrored and a proper input the determinant has to cross zero on
///     any continuous path, and this one does so where D(t) becomes singular.
///   - Singular linear parts (rank 2, 1, 0) are decomposed as polar() defines (the stretch carries
///     the zero directions) and interpolate continuously; NaN gives NaN.
///   - t outside [0, 1] extrapolates all three parts (slerp at constant speed, the others
///     linearly).
/// The lecture lerps the stretch; for large scale changes a geometric blend of the scale factors
/// (decompose_affine, then exp(lerp(log s))) keeps a constant rate of growth, at the cost of
/// handling shear and zero scales separately.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> interpolate_affine(const mat4<T>& m1, const mat4<T>& m2, T t) noexcept {
    if (detail::exactly_equal(t, T(0))) return to_mat4(linear_part(m1), translation_part(m1));
    if (detail::exactly_equal(t, T(1))) return to_mat4(linear_part(m2), translation_part(m2));
    const polar_result<T> a = polar(linear_part(m1)), b = polar(linear_part(m2));
    const mat3<T> stretch = lerp(a.sign * a.stretch, b.sign * b.stretch, t);
    const quat<T> q = slerp(to_quat(a.rotation), to_quat(b.rotation), t);
    return to_mat4(to_mat3(q) * stretch, lerp(translation_part(m1), translation_part(m2), t));
}

}  // namespace rota
