// SPDX-License-Identifier: MIT
// rota/camera.hpp: view and projection matrices, look-at, project / unproject, picking rays and
// mouse drags (lecture, "Camera et OpenGL", "View matrix", "Camera in shader").
//
// p_clip = Projection * View * Model * p0 (lecture). Conventions:
//   view space    right-handed: x right, y up, the camera looks down -z (+z points at the viewer),
//                 as GLM and OpenGL. The `_lh` variants use a left-handed view space that looks
//                 down +z (Direct3D, Unity).
//   clip space    NDC x, y in [-1, 1] with y up. Depth: NDC z in [-1, 1] by default (OpenGL, GLM's
//                 default); `_zo` gives [0, 1] (Vulkan, Direct3D, Metal, WebGPU); `_reverse_z` gives
//                 [0, 1] with the near plane at 1 and the far plane at 0. Vulkan's NDC y points down:
//                 use flip_clip_y(P). docs/camera.md has the table of which API wants which.
//   window        project / unproject take GLM's viewport (x, y, w, h) and window coordinates with y
//                 up from the viewport's bottom edge (glViewport), depth in [0, 1].
//   pixels        pixel_to_ndc, ndc_to_pixel, screen_ray and drag_to_world take mouse coordinates:
//                 y points DOWN from the top edge, and the viewport (x, y, w, h) has its top-left
//                 corner at (x, y) (the convention of window systems and of Vulkan, Direct3D and
//                 WebGPU viewports). Coordinates are continuous: pixel (i, j) covers
//                 [i, i + 1) x [j, j + 1), its centre is (i + 0.5, j + 0.5).
//   view matrices are rigid (rotation + translation, as look_at builds them): camera_position,
//                 camera_to_world, screen_ray and drag_to_world rely on it.
//
// Degenerate input never gives UB: look_at always returns a finite rigid view for finite input (and
// can report that it used its fallback); a projection with invalid parameters (fovy outside
// (0, pi), aspect <= 0, near <= 0, near == far, zero-size box, NaN) is the all-NaN matrix, which
// draws nothing and is caught by is_finite(P); a zero-size viewport gives NaN where a division by
// its size would be needed. Each function's comment says what it returns.
#pragma once

#include <cmath>
#include <limits>

#include "mat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace rota {

// ---- look-at and the camera frame -------------------------------------------------------------

namespace detail {

// look_at for both handedness (lh = false: GLM's lookAtRH, true: lookAtLH), plus the fallbacks.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at_frame(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up, bool lh,
                                              bool& degenerate) noexcept {
    degenerate = false;
    if (!is_finite(eye) || !is_finite(center) || !is_finite(up)) {
        degenerate = true;
        return nan_matrix<mat4<T>>();
    }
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
    return mat4<T>::from_rows(to_vec4(s, -dot(s, eye)), to_vec4(u, -dot(u, eye)), to_vec4(back, -dot(back, eye)),
                              {T(0), T(0), T(0), T(1)});
}

}  // namespace detail

// The view matrix of a camera at `eye` looking at `center`, with `up` giving the roll: the same matrix
// as glm::lookAt (lookAtRH; right-handed view space, the camera looks down -z). Rows: right s, up u,
// back -f, with f = normalize(center - eye), s = normalize(f x up), u = s x f; translation
// (-s.eye, -u.eye, f.eye) (lecture, "View matrix": View = [O^T, -O^T eye]). `up` need not be unit
// nor perpendicular to f.
// Degenerate input (GLM returns NaN for the first two; see the overload below to detect them):
//   - up parallel to f (either direction, to working precision ~8 epsilon) or up = 0: right = the
//     world axis least aligned with up (x, then y), made perpendicular to f; for up = +y that is
//     world +x, so looking straight down gives screen-up = -z, looking straight up +z (up = 0 is
//     taken as +y first);
//   - eye == center: the camera looks down world -z (the identity orientation), roll from `up`;
//   - a NaN or infinite component: the all-NaN matrix.
// For every finite input the result is rigid (orthonormal rotation to a few ulps) and looks at
// center whenever eye != center.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up) noexcept {
    bool degenerate = false;
    return detail::look_at_frame(eye, center, up, false, degenerate);
}
// look_at that also reports whether a fallback was used: `degenerate` is set to true when up is
// parallel to the view direction or zero, when eye == center, or for non-finite input.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up,
                                        bool& degenerate) noexcept {
    return detail::look_at_frame(eye, center, up, false, degenerate);
}

// Left-handed look-at (glm::lookAtLH; Direct3D, Unity): the camera looks down +z of view space.
// Rows s = normalize(up x f), u = f x s, f; translation (-s.eye, -u.eye, -f.eye). The same
// fallbacks as look_at (right = world x for up = +y; eye == center looks down world +z).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at_lh(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up) noexcept {
    bool degenerate = false;
    return detail::look_at_frame(eye, center, up, true, degenerate);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> look_at_lh(const vec3<T>& eye, const vec3<T>& center, const vec3<T>& up,
                                           bool& degenerate) noexcept {
    return detail::look_at_frame(eye, center, up, true, degenerate);
}

// The lecture's Cam = View^-1 (columns right, up, back, eye), by the rigid inverse [R^T, -R^T t]:
// no division, no general 4x4 inversion. `view` must be rigid.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> camera_to_world(const mat4<T>& view) noexcept {
    return rigid_inverse(view);
}

// The eye position in world space from a rigid view [R t; 0 1]: -R^T t (the lecture's "Camera in
// shader" question; in GLSL: -transpose(mat3(V)) * V[3].xyz). For a view with scale or shear use
// the last column of inverse(view).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> camera_position(const mat4<T>& view) noexcept {
    const vec3<T> t = xyz(view.col[3]);
    return -vec3<T>{dot(xyz(view.col[0]), t), dot(xyz(view.col[1]), t), dot(xyz(view.col[2]), t)};
}

// The camera's axes in world space: rows 0, 1, 2 of the view's rotation. camera_forward is the
// viewing direction of a right-handed view (-row 2); camera_back is row 2 (the lecture's "back"),
// which is the viewing direction of a left-handed (_lh) view.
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

// ---- projections ----------------------------------------------------------------------------------

namespace detail {

enum class depth_range { minus_one_to_one, zero_to_one, one_to_zero };

template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> finite_or_nan(const mat4<T>& m) noexcept {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!finite(m.col[c][static_cast<std::size_t>(r)])) return nan_matrix<mat4<T>>();
    return m;
}

// Row 2 (A, B) of a perspective projection for near n > 0 and far f > 0 (f != n; f = +inf for an
// infinite far plane), right-handed (w = -z); left-handed negates A (w = +z). geometry-formulas.md
// §3.3, GLM matrix_clip_space.inl:
//   [-1, 1]   A = -(f + n) / (f - n)   B = -2 f n / (f - n)     infinite: A = -1, B = -2n
//   [0, 1]    A = f / (n - f)          B = -f n / (f - n)       infinite: A = -1, B = -n
//   [1, 0]    A = n / (f - n)          B = f n / (f - n)        infinite: A =  0, B =  n
// (f < n is accepted: it is the near/far swap that turns one mapping into its reverse.)
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> perspective_depth(T n, T f, depth_range range, bool lh) noexcept {
    const bool infinite = f > std::numeric_limits<T>::max();
    vec2<T> ab{};
    if (range == depth_range::minus_one_to_one)
        ab = infinite ? vec2<T>{T(-1), T(-2) * n} : vec2<T>{-(f + n) / (f - n), -(T(2) * f * n) / (f - n)};
    else if (range == depth_range::zero_to_one)
        ab = infinite ? vec2<T>{T(-1), -n} : vec2<T>{f / (n - f), -(f * n) / (f - n)};
    else
        ab = infinite ? vec2<T>{T(0), n} : vec2<T>{n / (f - n), (f * n) / (f - n)};
    if (lh) ab.x = -ab.x;
    return ab;
}

template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool valid_depth(T n, T f) noexcept {
    return n > T(0) && finite(n) && f > T(0) && f != n && f == f;  // f may be +inf
}

// The frustum projection (l, r, b, t on the near plane n), glFrustum / glm::frustumRH: rows
// (2n/(r-l), 0, (r+l)/(r-l), 0), (0, 2n/(t-b), (t+b)/(t-b), 0), (0, 0, A, B), (0, 0, -1, 0).
// Left-handed: w = +z, and the off-centre terms change sign (the view-space z of the near plane is
// +n): x = l on the near plane must map to -1 for either handedness.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_matrix(T l, T r, T b, T t, T n, T f, depth_range range,
                                                         bool lh) noexcept {
    if (!(valid_depth(n, f) && finite(l) && finite(r) && finite(b) && finite(t) && l != r && b != t))
        return nan_matrix<mat4<T>>();
    const vec2<T> ab = perspective_depth(n, f, range, lh);
    const T sign = lh ? T(-1) : T(1);
    const T xz = (r + l) / (r - l), yz = (t + b) / (t - b);
    return finite_or_nan(mat4<T>::from_rows({(T(2) * n) / (r - l), T(0), lh ? -xz : xz, T(0)},
                                            {T(0), (T(2) * n) / (t - b), lh ? -yz : yz, T(0)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), -sign, T(0)}));
}

// The symmetric perspective projection (gluPerspective / glm::perspectiveRH_NO and friends):
// rows (1/(aspect tan(fovy/2)), 0, 0, 0), (0, 1/tan(fovy/2), 0, 0), (0, 0, A, B), (0, 0, -1, 0).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_matrix(T fovy, T aspect, T n, T f, depth_range range, bool lh) noexcept {
    if (!(fovy > T(0) && fovy < pi<T> && aspect > T(0) && finite(aspect) && valid_depth(n, f)))
        return nan_matrix<mat4<T>>();
    const T tan_half = std::tan(fovy / T(2));
    if (!(tan_half > T(0) && finite(tan_half))) return nan_matrix<mat4<T>>();
    const vec2<T> ab = perspective_depth(n, f, range, lh);
    return finite_or_nan(mat4<T>::from_rows({T(1) / (aspect * tan_half), T(0), T(0), T(0)},
                                            {T(0), T(1) / tan_half, T(0), T(0)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), lh ? T(1) : T(-1), T(0)}));
}

// The orthographic projection (glOrtho / glm::orthoRH_NO and friends): rows
// (2/(r-l), 0, 0, -(r+l)/(r-l)), (0, 2/(t-b), 0, -(t+b)/(t-b)), (0, 0, A, B), (0, 0, 0, 1) with
// (geometry-formulas.md §3.4; LH negates A)
//   [-1, 1]  A = -2 / (f - n)   B = -(f + n) / (f - n)
//   [0, 1]   A = -1 / (f - n)   B = -n / (f - n)
//   [1, 0]   A =  1 / (f - n)   B =  f / (f - n)
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_matrix(T l, T r, T b, T t, T n, T f, depth_range range,
                                                       bool lh) noexcept {
    if (!(finite(l) && finite(r) && finite(b) && finite(t) && finite(n) && finite(f) && l != r && b != t && n != f))
        return nan_matrix<mat4<T>>();
    vec2<T> ab{};
    if (range == depth_range::minus_one_to_one)
        ab = {-T(2) / (f - n), -(f + n) / (f - n)};
    else if (range == depth_range::zero_to_one)
        ab = {-T(1) / (f - n), -n / (f - n)};
    else
        ab = {T(1) / (f - n), f / (f - n)};
    if (lh) ab.x = -ab.x;
    return finite_or_nan(mat4<T>::from_rows({T(2) / (r - l), T(0), T(0), -(r + l) / (r - l)},
                                            {T(0), T(2) / (t - b), T(0), -(t + b) / (t - b)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), T(0), T(1)}));
}

}  // namespace detail

// Perspective projections. fovy is the full vertical field of view in radians, aspect = width /
// height. Valid input: 0 < fovy < pi, aspect > 0, z_near > 0, z_far > 0, z_far != z_near; anything
// else (including NaN) gives the all-NaN matrix. z_far = +infinity gives the infinite-far matrix of
// the same family. z_far < z_near is accepted and reverses the depth mapping (the near/far swap that
// GLM and DirectXMath users use for reverse-Z; perspective_reverse_z says it by name).
//
// OpenGL clip space, NDC z in [-1, 1]: glm::perspective (= perspectiveRH_NO). DESIGN.md's fixed name.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::minus_one_to_one, false);
}
// Depth in [0, 1] (Vulkan, Direct3D, Metal, WebGPU): glm::perspectiveRH_ZO.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_zo(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::zero_to_one, false);
}
// Reverse-Z: depth 1 at the near plane, 0 at the far plane, in [0, 1] clip space. Use it with a
// floating-point depth buffer, depth test GREATER, depth cleared to 0 (and in OpenGL
// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)). Equals perspective_zo(fovy, aspect, z_far, z_near).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_reverse_z(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::one_to_zero, false);
}
// Left-handed view space (the camera looks down +z; w = +z): glm::perspectiveLH_NO, _LH_ZO, and the
// left-handed reverse-Z.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_lh(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::minus_one_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_lh_zo(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::zero_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_lh_reverse_z(T fovy, T aspect, T z_near, T z_far) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, detail::depth_range::one_to_zero, true);
}

// Infinite far plane (the depth of a point at infinity is the far end of the range). Valid input as
// for perspective, without z_far. infinite_perspective = glm::infinitePerspective (RH, [-1, 1]);
// _zo: [0, 1]; _reverse_z: near at 1, infinity at 0 (the best-precision combination with a float
// depth buffer: depth = z_near / view depth).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective(T fovy, T aspect, T z_near) noexcept {
    return perspective(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_zo(T fovy, T aspect, T z_near) noexcept {
    return perspective_zo(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_reverse_z(T fovy, T aspect, T z_near) noexcept {
    return perspective_reverse_z(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh_zo(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh_zo(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh_reverse_z(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh_reverse_z(fovy, aspect, z_near, std::numeric_limits<T>::infinity());
}

// General (possibly off-centre) perspective frustum: left, right, bottom, top are view-space x, y on
// the near plane. glFrustum / glm::frustum. Valid input: finite l != r, b != t, z_near > 0,
// z_far > 0 (or +infinity), z_far != z_near; otherwise the all-NaN matrix. The _lh variants map
// x = left on the near plane to -1 for off-centre frusta too (glm::frustumLH_NO/_ZO before GLM 1.0
// keep the right-handed sign of the off-centre terms and do not, g-truc/glm#982).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::minus_one_to_one,
                                  false);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_zo(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::zero_to_one, false);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_reverse_z(T left, T right, T bottom, T top, T z_near,
                                                            T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::one_to_zero, false);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_lh(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::minus_one_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_lh_zo(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::zero_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_lh_reverse_z(T left, T right, T bottom, T top, T z_near,
                                                               T z_far) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::one_to_zero, true);
}

// Orthographic projections of the box [left, right] x [bottom, top] x [-z_near, -z_far] (view space;
// _lh: [z_near, z_far]): glOrtho / glm::ortho (RH, [-1, 1]), _zo ([0, 1]), _reverse_z (near at 1, far
// at 0, three.js's reversedDepth). z_near may be zero or negative (a box around the camera) and
// z_far < z_near reverses the depth. Valid input: finite values with l != r, b != t, z_near != z_far;
// otherwise the all-NaN matrix.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::minus_one_to_one, false);
}
// glm::ortho(left, right, bottom, top): the 2-D form, depth range [-1, 1] in view z (= ortho(l, r, b,
// t, -1, 1)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho(T left, T right, T bottom, T top) noexcept {
    return ortho(left, right, bottom, top, T(-1), T(1));
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_zo(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::zero_to_one, false);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_reverse_z(T left, T right, T bottom, T top, T z_near,
                                                          T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::one_to_zero, false);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_lh(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::minus_one_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_lh_zo(T left, T right, T bottom, T top, T z_near, T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::zero_to_one, true);
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_lh_reverse_z(T left, T right, T bottom, T top, T z_near,
                                                             T z_far) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, detail::depth_range::one_to_zero, true);
}

// The projection followed by y -> -y in clip space: Vulkan's NDC y points down, so a projection
// written for y up needs its row 1 negated (KDAB, "Projection Matrices with Vulkan"). The flip
// reverses the winding of triangles on screen: swap the front-face setting too. The pixel functions
// below assume NDC y up: give them the projection before the flip (flip_clip_y is its own inverse).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> flip_clip_y(const mat4<T>& proj) noexcept {
    mat4<T> m = proj;
    for (int c = 0; c < 4; ++c) m.col[c].y = -m.col[c].y;
    return m;
}

// ---- window coordinates (GLM's project / unProject) ---------------------------------------------------

// The window coordinates of `obj` (glm::projectNO): clip = proj * model * (obj, 1), NDC = clip / w,
// window x = vx + (ndc.x + 1) w / 2, y = vy + (ndc.y + 1) h / 2 (y up from the viewport's bottom),
// z = (ndc.z + 1) / 2 in [0, 1], for `proj` with NDC depth in [-1, 1]. `model` is the model-view
// matrix. A point with clip w <= 0 (behind the eye, or in its plane) has no window position: the
// result is what the division gives (mirrored for w < 0, infinite/NaN for w = 0), as with GLM.
// A zero-size viewport maps every point to its corner.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> project(const vec3<T>& obj, const mat4<T>& model, const mat4<T>& proj,
                                                  const vec4<T>& viewport) noexcept {
    vec4<T> c = proj * (model * to_vec4(obj, T(1)));
    c = c / c.w;
    c = c * T(0.5) + vec4<T>{T(0.5), T(0.5), T(0.5), T(0.5)};
    return {c.x * viewport.z + viewport.x, c.y * viewport.w + viewport.y, c.z};
}
// The same for `proj` with NDC depth in [0, 1] (glm::projectZO): window z = NDC z.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> project_zo(const vec3<T>& obj, const mat4<T>& model, const mat4<T>& proj,
                                                     const vec4<T>& viewport) noexcept {
    vec4<T> c = proj * (model * to_vec4(obj, T(1)));
    c = c / c.w;
    const T x = c.x * T(0.5) + T(0.5), y = c.y * T(0.5) + T(0.5);
    return {x * viewport.z + viewport.x, y * viewport.w + viewport.y, c.z};
}

namespace detail {
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> unproject_ndc(const vec4<T>& ndc, const mat4<T>& model,
                                                        const mat4<T>& proj) noexcept {
    const vec4<T> obj = inverse(proj * model) * ndc;
    return xyz(obj) / obj.w;
}
}  // namespace detail

// The world point whose window coordinates are `win` (glm::unProjectNO): the inverse of project, by
// inverse(proj * model). A zero-size (or NaN) viewport and a singular proj * model give all-NaN; a
// window depth at infinity (z = 1 with an infinite far plane) gives the division by w = 0 (infinite
// or NaN components): use screen_ray for directions. Near the far plane the result is only as good as
// the depth: a relative error e in win.z moves the point by about e z_view^2 / z_near.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> unproject(const vec3<T>& win, const mat4<T>& model, const mat4<T>& proj,
                                                    const vec4<T>& viewport) noexcept {
    if (!(viewport.z != T(0) && viewport.w != T(0))) return detail::nan_vec3<T>();
    const T x = (win.x - viewport.x) / viewport.z, y = (win.y - viewport.y) / viewport.w;
    return detail::unproject_ndc(vec4<T>{x * T(2) - T(1), y * T(2) - T(1), win.z * T(2) - T(1), T(1)}, model, proj);
}
// The same for `proj` with NDC depth in [0, 1] (glm::unProjectZO): NDC z = window z.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> unproject_zo(const vec3<T>& win, const mat4<T>& model, const mat4<T>& proj,
                                                       const vec4<T>& viewport) noexcept {
    if (!(viewport.z != T(0) && viewport.w != T(0))) return detail::nan_vec3<T>();
    const T x = (win.x - viewport.x) / viewport.z, y = (win.y - viewport.y) / viewport.w;
    return detail::unproject_ndc(vec4<T>{x * T(2) - T(1), y * T(2) - T(1), win.z, T(1)}, model, proj);
}

// ---- pixel coordinates (y down): mouse picking and dragging -------------------------------------------

// NDC (x, y) of a pixel position, window y pointing DOWN: the viewport's top-left corner (x, y) maps
// to (-1, +1), its bottom-right corner (x + w, y + h) to (+1, -1). A zero-size (or NaN) viewport gives
// NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> pixel_to_ndc(const vec4<T>& viewport, const vec2<T>& pixel) noexcept {
    if (!(viewport.z != T(0) && viewport.w != T(0))) {
        constexpr T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan};
    }
    return {T(2) * (pixel.x - viewport.x) / viewport.z - T(1), T(1) - T(2) * (pixel.y - viewport.y) / viewport.w};
}
// The pixel position (y down) of NDC (x, y): the inverse of pixel_to_ndc. A zero-size viewport
// maps everything to its corner.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> ndc_to_pixel(const vec4<T>& viewport, const vec2<T>& ndc) noexcept {
    return {viewport.x + (ndc.x + T(1)) * viewport.z / T(2), viewport.y + (T(1) - ndc.y) * viewport.w / T(2)};
}

// A half-line origin + s direction (s >= 0), direction unit.
template <class T>
struct ray {
    vec3<T> origin{};
    vec3<T> direction{T(0), T(0), T(-1)};
};

namespace detail {
// The pixel's line in view space. With Pinv = proj^-1, a = Pinv (ndc, 0, 1) is a point of the line and
// b = Pinv (0, 0, 1, 0) its other homogeneous generator: the centre of projection for a perspective
// (b.w != 0), the direction for a parallel projection (b.w = 0). The line's direction is the Plücker
// vector a.w b.xyz - b.w a.xyz, for every depth convention (reversed, infinite) alike.
template <class T>
[[nodiscard]] ROTA_FUNC ray<T> screen_ray_impl(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& viewport,
                                               const vec2<T>& pixel, T forward_z) noexcept {
    const vec2<T> ndc = pixel_to_ndc(viewport, pixel);
    const mat4<T> inv = inverse(proj);
    const vec4<T> a = inv * vec4<T>{ndc.x, ndc.y, T(0), T(1)};
    const vec4<T> b = inv.col[2];
    vec3<T> d = a.w * xyz(b) - b.w * xyz(a);
    if (d.z * forward_z < T(0)) d = -d;  // into the scene: toward the view direction
    vec3<T> origin{};
    if (b.w != T(0)) {
        origin = xyz(b) / b.w;  // the centre of projection (the eye, 0, for the standard matrices)
    } else {
        const vec3<T> p = xyz(a) / a.w;
        const T s = p.z / d.z;  // parallel rays start in the camera's plane z = 0
        origin = {p.x - d.x * s, p.y - d.y * s, T(0)};
    }
    const mat4<T> cam = camera_to_world(view);
    return {transform_point(cam, origin), normalize(transform_vector(cam, d))};
}
}  // namespace detail

// The picking ray through a pixel (y down, see pixel_to_ndc), in world space: for a perspective
// projection it starts at the eye; for an orthographic one at the pixel's point in the camera's plane
// (view z = 0); the direction is unit and points into the scene (view -z). It contains the pixel's
// points at every depth: unproject at the near plane and at the far plane lie on it. Works for every
// projection here (depth [-1, 1], [0, 1], reversed, infinite, off-centre); `view` must be rigid and
// right-handed (screen_ray_lh for _lh cameras). A zero-size viewport, a singular proj or NaN input
// gives NaN components.
template <class T>
[[nodiscard]] ROTA_FUNC ray<T> screen_ray(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& viewport,
                                          const vec2<T>& pixel) noexcept {
    return detail::screen_ray_impl(view, proj, viewport, pixel, T(-1));
}
// screen_ray for left-handed cameras (look_at_lh, *_lh projections): the direction points to view +z.
template <class T>
[[nodiscard]] ROTA_FUNC ray<T> screen_ray_lh(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& viewport,
                                             const vec2<T>& pixel) noexcept {
    return detail::screen_ray_impl(view, proj, viewport, pixel, T(1));
}

// The world displacement t that moves `anchor` with the mouse from pixel_from to pixel_to (y down):
// t lies in the plane through anchor parallel to the screen (view z constant), and anchor + t
// projects exactly pixel_to - pixel_from away from anchor's projection (geometry-formulas.md §2.2;
// the input of the lecture's interactive Gaussian deformer, and of panning).
// For the usual projections (perspective, frustum, ortho, any depth convention or handedness) clip w
// does not depend on view x, y, so the plane maps to the screen affinely and t solves the 2x2 system
// P_xy t_xy = w (2 dx / vw, -2 dy / vh) with P_xy the upper-left block of proj and w the anchor's clip
// w: in closed form for a perspective, |t| = 2 d tan(fovy/2) |delta| / vh at view depth d, exactly
// OrbitControls' pan. Any other projective proj goes through the plane's homography.
// Degenerate input: pixel_from == pixel_to gives 0; an anchor in the eye's plane (w = 0) gives 0; an
// anchor behind the camera (w < 0) gives the mirrored motion of the formula; a zero-size viewport, a
// singular proj or NaN gives NaN. `view` must be rigid.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> drag_to_world(const mat4<T>& view, const mat4<T>& proj,
                                                        const vec4<T>& viewport, const vec3<T>& anchor,
                                                        const vec2<T>& pixel_from, const vec2<T>& pixel_to) noexcept {
    if (!(viewport.z != T(0) && viewport.w != T(0))) return detail::nan_vec3<T>();
    const vec3<T> a = transform_point(view, anchor);  // view space
    const vec4<T> clip = proj * to_vec4(a, T(1));
    // The NDC displacement of the mouse (y flipped: window y points down, NDC y up).
    const T dx = T(2) * (pixel_to.x - pixel_from.x) / viewport.z;
    const T dy = -(T(2) * (pixel_to.y - pixel_from.y) / viewport.w);
    vec3<T> t{};
    if (proj(3, 0) == T(0) && proj(3, 1) == T(0)) {
        // Cramer's rule on [P00 P01; P10 P11] (tx, ty) = w (dx, dy).
        const T det = proj(0, 0) * proj(1, 1) - proj(0, 1) * proj(1, 0);
        if (!(det != T(0))) return detail::nan_vec3<T>();
        const T rx = clip.w * dx, ry = clip.w * dy;
        t = {(proj(1, 1) * rx - proj(0, 1) * ry) / det, (proj(0, 0) * ry - proj(1, 0) * rx) / det, T(0)};
    } else {
        // The plane z = a.z maps to NDC by the homography H (x, y, 1) -> (clip x, clip y, clip w).
        const mat3<T> h = mat3<T>::from_rows({proj(0, 0), proj(0, 1), proj(0, 2) * a.z + proj(0, 3)},
                                             {proj(1, 0), proj(1, 1), proj(1, 2) * a.z + proj(1, 3)},
                                             {proj(3, 0), proj(3, 1), proj(3, 2) * a.z + proj(3, 3)});
        const vec3<T> q = inverse(h) * vec3<T>{clip.x / clip.w + dx, clip.y / clip.w + dy, T(1)};
        t = {q.x / q.z - a.x, q.y / q.z - a.y, T(0)};
    }
    return transform_vector(camera_to_world(view), t);
}

}  // namespace rota
