// SPDX-License-Identifier: MIT
// rota/view/camera.hpp: the view matrix (look-at) and the camera frame it encodes (lecture, "View matrix",
// "Camera in shader").
//
// View space is right-handed: x right, y up, the camera looks down -z (+z points at the viewer), as
// GLM and OpenGL; the handedness::left option gives a left-handed view space that looks down +z
// (Direct3D, Unity). View matrices are rigid (rotation + translation, as look_at builds them):
// camera_position and camera_to_world rely on it. look_at returns a finite rigid view for every
// finite input; look_at_checked also reports whether it had to use a fallback (docs/design.md,
// bad-input policy).
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../transform/basis.hpp"

namespace rota {

// ---- look-at and the camera frame -------------------------------------------------------------

namespace detail {

/// look_at for both handedness (right: GLM's lookAtRH, left: lookAtLH), plus the fallbacks.
template <class T>
[[nodiscard]] ROTA_FUNC checked<mat4<T>> look_at_frame(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up,
                                                       handedness hand) noexcept {
    bool degenerate = false;
    if (!is_finite(eye) || !is_finite(center) || !is_finite(up) ||
        !(hand == handedness::right || hand == handedness::left))
        return {all_nan<mat4<T>>(), true};
    const bool lh = hand == handedness::left;
    vec3<T> to_center = center - eye;
    if (!is_finite(to_center)) to_center = center / T(2) - eye / T(2);  // overflowed: same direction, halved
    vec3<T> f = normalize(to_center);
    if (f == vec3<T>{}) {  // eye == center: no direction; look down -z (RH) / +z (LH), the identity's view
        f = {T(0), T(0), lh ? T(1) : T(-1)};
        degenerate = true;
    }
    vec3<T> up_unit = normalize(up);
    if (up_unit == vec3<T>{}) {  // no up: world +y
        up_unit = {T(0), T(1), T(0)};
        degenerate = true;
    }
    // Right axis s = f x up (RH) or up x f (LH), |s| = sin(angle(f, up)) (GLM, gluLookAt).
    vec3<T> s = lh ? cross(up_unit, f) : cross(f, up_unit);
    // Below ~8 epsilon the cross product is rounding noise: up is parallel to f (either direction).
    // Fallback: right = the world axis least aligned with up (x, then y on ties), made perpendicular
    // to f. With up = +y that is world +x: the top view of modelling tools (looking down, screen up
    // is -z; looking up, +z), which is also the limit of GLM's matrix as the camera comes over the
    // pole from the front.
    if (!(length_squared(s) > square(T(8) * epsilon<T>))) {
        const vec3<T> a = rota::abs(up_unit);
        const vec3<T> axis = (a.x <= a.y && a.x <= a.z)
                                 ? vec3<T>{T(1), T(0), T(0)}
                                 : (a.y <= a.z ? vec3<T>{T(0), T(1), T(0)} : vec3<T>{T(0), T(0), T(1)});
        s = axis - dot(axis, f) * f;
        degenerate = true;
    }
    // Re-orthogonalise against f: when up is nearly parallel to f, normalize(f x up) is off
    // perpendicular by ~epsilon / sin(angle); this keeps the view rigid to a few ulps at any angle.
    s = normalize(s - dot(s, f) * f);
    const vec3<T> u = lh ? cross(f, s) : cross(s, f);
    const vec3<T> back = lh ? f : -f;  // row 2 of the view: the lecture's "back" (RH), forward (LH)
    return {mat4<T>::from_rows(to_vec4(s, -dot(s, eye)), to_vec4(u, -dot(u, eye)), to_vec4(back, -dot(back, eye)),
                               {T(0), T(0), T(0), T(1)}),
            degenerate};
}

}  // namespace detail

/// The view matrix of a camera at `eye` looking at `center`, with `up` giving the roll: the same matrix
/// as glm::lookAt (lookAtRH; right-handed view space, the camera looks down -z). Rows: right s, up u,
/// back -f, with f = normalize(center - eye), s = normalize(f x up), u = s x f; translation
/// (-s.eye, -u.eye, f.eye) (lecture, "View matrix": View = [O^T, -O^T eye]). `up` need not be unit
/// nor perpendicular to f.
/// handedness::left is glm::lookAtLH (Direct3D, Unity): the camera looks down +z of view space; rows
/// s = normalize(up x f), u = f x s, f; translation (-s.eye, -u.eye, -f.eye).
/// Degenerate input (GLM returns NaN for the first two; look_at_checked reports them):
///   - up parallel to f (either direction, to working precision ~8 epsilon) or up = 0: right = the
///     world axis least aligned with up (x, then y), made perpendicular to f; for up = +y that is
///     world +x, so looking straight down gives screen-up = -z, looking straight up +z (up = 0 is
///     taken as +y first);
///   - eye == center: the camera looks down world -z (right-handed) or +z (left-handed), the identity
///     orientation, roll from `up`;
///   - a NaN or infinite component, or a handedness value outside the enum: the all-NaN matrix.
/// For every finite input the result is rigid (orthonormal rotation to a few ulps) and looks at
/// center whenever eye != center.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up,
                                        handedness hand = handedness::right) noexcept {
    return detail::look_at_frame(eye, center, up, hand).value;
}
/// look_at and whether it used a fallback: `degenerate` is true when up is parallel to the view
/// direction or zero, when eye == center, or for non-finite input or handedness (then `value` is
/// all-NaN).
template <class T>
[[nodiscard]] ROTA_FUNC checked<mat4<T>> look_at_checked(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up,
                                                         handedness hand = handedness::right) noexcept {
    return detail::look_at_frame(eye, center, up, hand);
}

/// The lecture's Cam = View^-1 (columns right, up, back, eye), by the rigid inverse [R^T, -R^T t]:
/// no division, no general 4x4 inversion. `view` must be rigid.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> camera_to_world(const mat4<T>& view) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(linear_part(view)), "rota::camera_to_world: the view is not rigid");
    return rigid_inverse(view);
}

/// The eye position in world space from a rigid view [R t; 0 1]: -R^T t (the lecture's "Camera in
/// shader" question; in GLSL: -transpose(mat3(V)) * V[3].xyz). For a view with scale or shear use
/// the last column of inverse(view).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_position(const mat4<T>& view) noexcept {
    ROTA_ASSERT(detail::rotation_or_not_finite(linear_part(view)), "rota::camera_position: the view is not rigid");
    const vec3<T> t = xyz(view.col[3]);
    return -vec3<T>{dot(xyz(view.col[0]), t), dot(xyz(view.col[1]), t), dot(xyz(view.col[2]), t)};
}

/// \name Camera axes
///@{

/// The camera's axes in world space: rows 0, 1, 2 of the view's rotation. camera_forward is the
/// viewing direction of a right-handed view (-row 2); camera_back is row 2 (the lecture's "back"),
/// which is the viewing direction of a left-handed view (look_at(..., handedness::left)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_right(const mat4<T>& view) noexcept {
    return {view(0, 0), view(0, 1), view(0, 2)};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_up(const mat4<T>& view) noexcept {
    return {view(1, 0), view(1, 1), view(1, 2)};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_back(const mat4<T>& view) noexcept {
    return {view(2, 0), view(2, 1), view(2, 2)};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_forward(const mat4<T>& view) noexcept {
    return -camera_back(view);
}
///@}

}  // namespace rota
