// SPDX-License-Identifier: MIT
// rota/transform/basis.hpp: converting positions, directions, rotations and transforms between
// coordinate systems (Y-up <-> Z-up, right-handed <-> left-handed, meters <-> centimeters), with the
// conventions of glTF, Unity, Unreal, Blender and ROS as named presets (three.js#11540,
// UnityGLTF#257: assets that come in lying down, mirrored or facing backwards).
//
// A coordinate_system says which signed axis points to the right, up and forward, and how long a
// unit is. "Forward" is where the front of an object (a character's face, a vehicle's nose) points,
// "up" is its up, "right" its own right-hand side (for a character facing the viewer, the viewer's
// left); all three are directions in the world, the same in every system, so converting keeps an
// asset's front in front and its up up. The conversion from system A to system B is the change of
// basis C = [r_B u_B f_B] [r_A u_A f_A]^T (the columns are the systems' right, up and forward axes),
// a signed permutation, exact in floating point:
//   points and offsets     p_B = k C p_A, k = A's meters per unit / B's   (convert_point)
//   directions, normals    d_B = C d_A                                    (convert_direction)
//   rotations              R_B = C R_A C^T; for quaternions (det(C) C s, w) (convert_rotation)
//   transforms             M_B = S M_A S^-1, S = [k C 0; 0 1]             (convert_transform)
// C R C^T is a rotation also when C is a reflection (a change of handedness, det C = -1): a rotation
// vector (an axial vector) flips with the mirror, which is the det(C) in the quaternion formula
// (q' = c q c* for a proper C with quaternion c; a mirror is -I times a proper C). Triangle meshes
// converted between handednesses must also reverse their winding (swap two indices of each
// triangle), or every face turns inside out; normals follow convert_direction. Cameras: glTF's look
// down their local -Z and Unity's down +Z, so a converted camera also needs its local 180-degree
// turn about up; models need nothing more. Column vectors; quaternions {x, y, z, w}.
//
// The presets, each from its published source:
//   gltf     right -X, up +Y, forward +Z, right-handed, meters. glTF 2.0 specification, section
//            3.4 "Coordinate System and Units" ("+Y up, +Z forward, -X right; the front of a glTF
//            asset faces +Z"; "units for all linear distances are meters").
//   unity    right +X, up +Y, forward +Z, left-handed, meters. Unity Scripting API, Vector3.right,
//            Vector3.up, Vector3.forward; Unity Manual: "Unity uses a left-handed coordinate system".
//   unreal   forward +X, right +Y, up +Z, left-handed, 1 unit = 1 cm. Unreal Engine documentation,
//            "Coordinate System and Spaces" (left-handed, Z-up; FVector::ForwardVector (1, 0, 0),
//            RightVector (0, 1, 0), UpVector (0, 0, 1)); one Unreal unit is one centimeter.
//   blender  right -X, up +Z, forward -Y, right-handed, meters (the default unit scale). Blender
//            Manual: Z up; the Front view (numpad 1) looks along +Y at an object's front, which faces
//            -Y; a character's left side is +X (the .L side of mirrored rigs). Blender's glTF
//            exporter ("+Y Up") writes (x, y, z) as (x, z, -y): this preset's conversion to gltf.
//   ros      forward +X, left +Y (right -Y), up +Z, right-handed, meters. ROS REP 103, "Standard
//            Units of Measure and Coordinate Conventions" (x forward, y left, z up; meters).
#pragma once

#include <cstddef>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

/// One of the six signed coordinate axes.
enum class signed_axis { pos_x, neg_x, pos_y, neg_y, pos_z, neg_z };

/// The handedness of a coordinate system, or of a view space (the trailing argument of look_at, the
/// projections, screen_ray and frustum_planes in view/). With the object-right, up and forward of the
/// header comment: right x up = -forward (backward) in a right-handed system, right x up = forward in
/// a left-handed one.
enum class handedness { right, left };

/// A coordinate system: where its object-right, up and forward point, and its unit of length in
/// meters (see the header comment). Valid when the three axes are different axes (is_valid). The
/// default is rota's own camera convention (right +X, up +Y, forward -Z, look_rotation's), in meters.
struct coordinate_system {
    signed_axis right = signed_axis::pos_x;    ///< the axis an object's right points along (+X by default)
    signed_axis up = signed_axis::pos_y;       ///< the axis an object's up points along (+Y by default)
    signed_axis forward = signed_axis::neg_z;  ///< the axis an object's forward points along (-Z by default)
    double meters_per_unit = 1.0;              ///< the length of one unit, in meters
};

// The presets of the header comment, with their sources there.
namespace coordinate_systems {
ROTA_CONSTANT coordinate_system gltf{signed_axis::neg_x, signed_axis::pos_y, signed_axis::pos_z, 1.0};
ROTA_CONSTANT coordinate_system unity{signed_axis::pos_x, signed_axis::pos_y, signed_axis::pos_z, 1.0};
ROTA_CONSTANT coordinate_system unreal{signed_axis::pos_y, signed_axis::pos_z, signed_axis::pos_x, 0.01};
ROTA_CONSTANT coordinate_system blender{signed_axis::neg_x, signed_axis::pos_z, signed_axis::neg_y, 1.0};
ROTA_CONSTANT coordinate_system ros{signed_axis::neg_y, signed_axis::pos_z, signed_axis::pos_x, 1.0};
}  // namespace coordinate_systems

namespace detail {
[[nodiscard]] ROTA_FUNC constexpr int axis_index(signed_axis a) noexcept {
    return static_cast<int>(a) / 2;
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> axis_vector(signed_axis a) noexcept {
    const T s = static_cast<int>(a) % 2 == 0 ? T(1) : T(-1);
    const int i = axis_index(a);
    return {i == 0 ? s : T(0), i == 1 ? s : T(0), i == 2 ? s : T(0)};
}
/// The matrix with the system's right, up and forward axes as columns.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> semantic_axes(const coordinate_system& s) noexcept {
    return mat3<T>::from_cols(axis_vector<T>(s.right), axis_vector<T>(s.up), axis_vector<T>(s.forward));
}
/// The "orthogonal matrix" precondition of the basis overloads: C^T C = I to 2 sqrt(epsilon), or not
/// finite.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool orthogonal_or_not_finite(const mat3<T>& c) noexcept {
    return !is_finite(c) || approx_equal(transpose(c) * c, mat3<T>::identity(), T(2) * sqrt_epsilon<T>);
}
}  // namespace detail

/// True when the right, up and forward axes are three different axes (in any signs).
[[nodiscard]] ROTA_FUNC constexpr bool is_valid(const coordinate_system& s) noexcept {
    const int r = detail::axis_index(s.right), u = detail::axis_index(s.up), f = detail::axis_index(s.forward);
    return r != u && u != f && r != f && static_cast<int>(s.right) >= 0 && static_cast<int>(s.right) < 6 &&
           static_cast<int>(s.up) >= 0 && static_cast<int>(s.up) < 6 && static_cast<int>(s.forward) >= 0 &&
           static_cast<int>(s.forward) < 6;
}

/// Right-handed when right x up = -forward (det [r u f] = -1 with rota's object-right), left-handed
/// when right x up = forward. (An invalid system gives handedness::right; check is_valid.)
[[nodiscard]] ROTA_FUNC constexpr handedness handedness_of(const coordinate_system& s) noexcept {
    return determinant(detail::semantic_axes<double>(s)) > 0 ? handedness::left : handedness::right;
}

/// The change of basis C from `from` to `to`: d_to = C d_from for directions (a signed permutation
/// matrix, exact; det C = -1 when the handedness changes). An invalid system (is_valid false) has no
/// answer: all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> change_of_basis(const coordinate_system& from,
                                                          const coordinate_system& to) noexcept {
    if (!is_valid(from) || !is_valid(to)) return detail::all_nan<mat3<T>>();
    return detail::semantic_axes<T>(to) * transpose(detail::semantic_axes<T>(from));
}

/// The factor k that converts lengths from `from`'s units to `to`'s: from.meters_per_unit /
/// to.meters_per_unit (100 from Unity's meters to Unreal's centimeters). A unit that is not positive
/// and finite has no answer: NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T unit_scale(const coordinate_system& from, const coordinate_system& to) noexcept {
    const double a = from.meters_per_unit, b = to.meters_per_unit;
    if (!(a > 0 && b > 0 && detail::is_finite(a) && detail::is_finite(b))) return detail::nan<T>;
    return static_cast<T>(a / b);
}

// ---- with a basis matrix: any orthogonal C (a change of axes, a mirror, a rotation) ----------------

/// The rotation q expressed in the basis C (d' = C d): C R(q) C^T as a quaternion, (det(C) C s, w) for
/// q = (s, w) (see the header comment). Precondition: C orthogonal (ROTA_ASSERT, 2 sqrt(epsilon));
/// with assertions off another C gives the formula's value. NaN gives NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> convert_rotation(const mat3<T>& basis, const quat<T>& q) noexcept {
    ROTA_ASSERT(detail::orthogonal_or_not_finite(basis), "rota::convert_rotation: the basis is not orthogonal");
    if (!is_finite(q) || !is_finite(basis)) return detail::all_nan<quat<T>>();
    const vec3<T> s = basis * vector_part(q);
    return quat<T>::from_parts(determinant(basis) < T(0) ? -s : s, q.w);
}
/// The rotation (or any linear map) m expressed in the basis C: C m C^T. The same precondition.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> convert_rotation(const mat3<T>& basis, const mat3<T>& m) noexcept {
    ROTA_ASSERT(detail::orthogonal_or_not_finite(basis), "rota::convert_rotation: the basis is not orthogonal");
    return basis * m * transpose(basis);
}
/// The 4x4 transform m (acting on points of the old system) in the basis C with lengths scaled by k:
/// S m S^-1 with S = [k C 0; 0 1] (linear part C L C^T, translation k C t, for affine m). The same
/// precondition; k = 0 or non-finite has no answer: all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> convert_transform(const mat3<T>& basis, const mat4<T>& m,
                                                            T scale = T(1)) noexcept {
    ROTA_ASSERT(detail::orthogonal_or_not_finite(basis), "rota::convert_transform: the basis is not orthogonal");
    if (detail::exactly_equal(scale, T(0)) || !detail::is_finite(scale)) return detail::all_nan<mat4<T>>();
    const mat4<T> s = to_mat4(basis * scale), s_inverse = to_mat4(transpose(basis) / scale);
    return s * m * s_inverse;
}

// ---- between two coordinate systems ------------------------------------------------------------------

/// A point (or an offset, a velocity: anything with a length unit) of `from` in `to`: k C p.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> convert_point(const vec3<T>& p, const coordinate_system& from,
                                                        const coordinate_system& to) noexcept {
    return unit_scale<T>(from, to) * (change_of_basis<T>(from, to) * p);
}
/// A direction or a normal of `from` in `to`: C d (no unit scale).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> convert_direction(const vec3<T>& d, const coordinate_system& from,
                                                            const coordinate_system& to) noexcept {
    return change_of_basis<T>(from, to) * d;
}
/// A rotation of `from` in `to`: (det(C) C s, w), exact (C is a signed permutation).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr quat<T> convert_rotation(const quat<T>& q, const coordinate_system& from,
                                                           const coordinate_system& to) noexcept {
    return convert_rotation(change_of_basis<T>(from, to), q);
}
/// A rotation matrix of `from` in `to`: C r C^T with C = change_of_basis(from, to), exact (C is a
/// signed permutation).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat3<T> convert_rotation(const mat3<T>& r, const coordinate_system& from,
                                                           const coordinate_system& to) noexcept {
    return convert_rotation(change_of_basis<T>(from, to), r);
}
/// A transform of `from` (model, world or view matrix acting on `from`'s points) in `to`: S M S^-1.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> convert_transform(const mat4<T>& m, const coordinate_system& from,
                                                            const coordinate_system& to) noexcept {
    return convert_transform(change_of_basis<T>(from, to), m, unit_scale<T>(from, to));
}

}  // namespace rota
