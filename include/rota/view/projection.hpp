// SPDX-License-Identifier: MIT
// rota/view/projection.hpp: perspective, orthographic and frustum projections in every clip-space
// convention (lecture, "Camera et OpenGL": p_clip = Projection * View * Model * p0).
//
// Clip space: NDC x, y in [-1, 1] with y up. Depth: NDC z in [-1, 1] by default (OpenGL, GLM's
// default); `_zo` gives [0, 1] (Vulkan, Direct3D, Metal, WebGPU); `_reverse_z` gives [0, 1] with the
// near plane at 1 and the far plane at 0. `_lh`: left-handed view space (the camera looks down +z).
// Vulkan's NDC y points down: use flip_clip_y(P). docs/camera.md has the table of which API wants
// which. A projection with invalid parameters (fovy outside (0, pi), aspect <= 0, near <= 0,
// near == far, zero-size box, NaN) is the all-NaN matrix, which draws nothing and is caught by
// is_finite(P).
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

// ---- projections ----------------------------------------------------------------------------------

namespace detail {

enum class depth_range { minus_one_to_one, zero_to_one, one_to_zero };

template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> finite_or_nan(const mat4<T>& m) noexcept {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!is_finite(m.col[c][static_cast<std::size_t>(r)])) return all_nan<mat4<T>>();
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
    const bool infinite = f > detail::max_finite<T>;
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
    return n > T(0) && is_finite(n) && f > T(0) && f != n && !is_nan(f);  // f may be +inf
}

// The frustum projection (l, r, b, t on the near plane n), glFrustum / glm::frustumRH: rows
// (2n/(r-l), 0, (r+l)/(r-l), 0), (0, 2n/(t-b), (t+b)/(t-b), 0), (0, 0, A, B), (0, 0, -1, 0).
// Left-handed: w = +z, and the off-centre terms change sign (the view-space z of the near plane is
// +n): x = l on the near plane must map to -1 for either handedness.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_matrix(T l, T r, T b, T t, T n, T f, depth_range range,
                                                         bool lh) noexcept {
    if (!(valid_depth(n, f) && is_finite(l) && is_finite(r) && is_finite(b) && is_finite(t) && l != r && b != t))
        return all_nan<mat4<T>>();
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
    if (!(fovy > T(0) && fovy < pi<T> && aspect > T(0) && is_finite(aspect) && valid_depth(n, f)))
        return all_nan<mat4<T>>();
    const T tan_half = std::tan(fovy / T(2));
    if (!(tan_half > T(0) && is_finite(tan_half))) return all_nan<mat4<T>>();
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
    if (!(is_finite(l) && is_finite(r) && is_finite(b) && is_finite(t) && is_finite(n) && is_finite(f) && l != r &&
          b != t && n != f))
        return all_nan<mat4<T>>();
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
    return perspective(fovy, aspect, z_near, detail::infinity<T>);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_zo(T fovy, T aspect, T z_near) noexcept {
    return perspective_zo(fovy, aspect, z_near, detail::infinity<T>);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_reverse_z(T fovy, T aspect, T z_near) noexcept {
    return perspective_reverse_z(fovy, aspect, z_near, detail::infinity<T>);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh(fovy, aspect, z_near, detail::infinity<T>);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh_zo(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh_zo(fovy, aspect, z_near, detail::infinity<T>);
}
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective_lh_reverse_z(T fovy, T aspect, T z_near) noexcept {
    return perspective_lh_reverse_z(fovy, aspect, z_near, detail::infinity<T>);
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

}  // namespace rota
