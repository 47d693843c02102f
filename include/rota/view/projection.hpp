// SPDX-License-Identifier: MIT
// rota/view/projection.hpp: perspective, orthographic and frustum projections in every clip-space
// convention (lecture, "Camera et OpenGL": p_clip = Projection * View * Model * p0).
//
// Clip space: NDC x, y in [-1, 1] with y up. Each builder takes the convention as two trailing
// arguments (docs/design.md, naming rule 6: options are arguments, not names):
//   clip_depth::minus_one_to_one   NDC z in [-1, 1] (OpenGL, GLM's default; the default)
//   clip_depth::zero_to_one        NDC z in [0, 1] (Vulkan, Direct3D, Metal, WebGPU)
//   clip_depth::one_to_zero        NDC z in [0, 1] with the near plane at 1, the far plane at 0
//                                  (reverse-Z)
//   handedness::right              right-handed view space, the camera looks down -z (the default)
//   handedness::left               left-handed view space, the camera looks down +z
// so that perspective(fovy, aspect, n, f) is glm::perspective and perspective(fovy, aspect, n, f,
// clip_depth::zero_to_one, handedness::left) is glm::perspectiveLH_ZO. Vulkan's NDC y points down:
// use flip_clip_y(P). docs/camera.md has the table of which API wants which. A projection with
// invalid parameters (fovy outside (0, pi), aspect <= 0, near <= 0, near == far, zero-size box, NaN,
// a clip_depth or handedness value outside the enum) is the all-NaN matrix, which draws nothing and
// is caught by is_finite(P).
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../transform/basis.hpp"

namespace rota {

/// The depth range of clip space (see the header comment); also the argument of project, unproject
/// (view/picking.hpp) and frustum_planes (view/frustum.hpp).
enum class clip_depth { minus_one_to_one, zero_to_one, one_to_zero };

// ---- projections ----------------------------------------------------------------------------------

namespace detail {

/// True for the declared values of the options (a value cast from another integer has no answer).
[[nodiscard]] ROTA_FUNC constexpr bool is_valid(clip_depth depth) noexcept {
    return depth == clip_depth::minus_one_to_one || depth == clip_depth::zero_to_one ||
           depth == clip_depth::one_to_zero;
}
[[nodiscard]] ROTA_FUNC constexpr bool is_valid(handedness hand) noexcept {
    return hand == handedness::right || hand == handedness::left;
}

template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> finite_or_nan(const mat4<T>& m) noexcept {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!is_finite(m.col[c][static_cast<std::size_t>(r)])) return all_nan<mat4<T>>();
    return m;
}

/// Row 2 (A, B) of a perspective projection for near n > 0 and far f > 0 (f != n; f = +inf for an
/// infinite far plane), right-handed (w = -z); left-handed negates A (w = +z). GLM's
/// matrix_clip_space.inl (perspectiveRH_NO / _ZO, infinitePerspectiveRH_NO / _ZO):
///   [-1, 1]   A = -(f + n) / (f - n)   B = -2 f n / (f - n)     infinite: A = -1, B = -2n
///   [0, 1]    A = f / (n - f)          B = -f n / (f - n)       infinite: A = -1, B = -n
///   [1, 0]    A = n / (f - n)          B = f n / (f - n)        infinite: A =  0, B =  n
/// (f < n is accepted: it is the near/far swap that turns one mapping into its reverse.)
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> perspective_depth(T n, T f, clip_depth range, bool lh) noexcept {
    const bool infinite = f > detail::max_finite<T>;
    vec2<T> ab{};
    if (range == clip_depth::minus_one_to_one)
        ab = infinite ? vec2<T>{T(-1), T(-2) * n} : vec2<T>{-(f + n) / (f - n), -(T(2) * f * n) / (f - n)};
    else if (range == clip_depth::zero_to_one)
        ab = infinite ? vec2<T>{T(-1), -n} : vec2<T>{f / (n - f), -(f * n) / (f - n)};
    else
        ab = infinite ? vec2<T>{T(0), n} : vec2<T>{n / (f - n), (f * n) / (f - n)};
    if (lh) ab.x = -ab.x;
    return ab;
}

template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool valid_depth(T n, T f) noexcept {
    return n > T(0) && is_finite(n) && f > T(0) && !exactly_equal(f, n) && !is_nan(f);  // f may be +inf
}

/// The frustum projection (l, r, b, t on the near plane n), glFrustum / glm::frustumRH: rows
/// (2n/(r-l), 0, (r+l)/(r-l), 0), (0, 2n/(t-b), (t+b)/(t-b), 0), (0, 0, A, B), (0, 0, -1, 0).
/// Left-handed: w = +z, and the off-centre terms change sign (the view-space z of the near plane is
/// +n): x = l on the near plane must map to -1 for either handedness.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum_matrix(T l, T r, T b, T t, T n, T f, clip_depth range,
                                                         handedness hand) noexcept {
    if (!(is_valid(range) && is_valid(hand) && valid_depth(n, f) && is_finite(l) && is_finite(r) && is_finite(b) &&
          is_finite(t) && !exactly_equal(l, r) && !exactly_equal(b, t)))
        return all_nan<mat4<T>>();
    const bool lh = hand == handedness::left;
    const vec2<T> ab = perspective_depth(n, f, range, lh);
    const T sign = lh ? T(-1) : T(1);
    const T xz = (r + l) / (r - l), yz = (t + b) / (t - b);
    return finite_or_nan(mat4<T>::from_rows({(T(2) * n) / (r - l), T(0), lh ? -xz : xz, T(0)},
                                            {T(0), (T(2) * n) / (t - b), lh ? -yz : yz, T(0)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), -sign, T(0)}));
}

/// The symmetric perspective projection (gluPerspective / glm::perspectiveRH_NO and friends):
/// rows (1/(aspect tan(fovy/2)), 0, 0, 0), (0, 1/tan(fovy/2), 0, 0), (0, 0, A, B), (0, 0, -1, 0).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective_matrix(T fovy, T aspect, T n, T f, clip_depth range,
                                                   handedness hand) noexcept {
    if (!(is_valid(range) && is_valid(hand) && fovy > T(0) && fovy < pi<T> && aspect > T(0) && is_finite(aspect) &&
          valid_depth(n, f)))
        return all_nan<mat4<T>>();
    const bool lh = hand == handedness::left;
    const T tan_half = std::tan(fovy / T(2));
    if (!(tan_half > T(0) && is_finite(tan_half))) return all_nan<mat4<T>>();
    const vec2<T> ab = perspective_depth(n, f, range, lh);
    return finite_or_nan(mat4<T>::from_rows({T(1) / (aspect * tan_half), T(0), T(0), T(0)},
                                            {T(0), T(1) / tan_half, T(0), T(0)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), lh ? T(1) : T(-1), T(0)}));
}

/// The orthographic projection (glOrtho / glm::orthoRH_NO and friends): rows
/// (2/(r-l), 0, 0, -(r+l)/(r-l)), (0, 2/(t-b), 0, -(t+b)/(t-b)), (0, 0, A, B), (0, 0, 0, 1) with
/// (GLM's matrix_clip_space.inl, orthoRH_NO / _ZO; LH negates A)
///   [-1, 1]  A = -2 / (f - n)   B = -(f + n) / (f - n)
///   [0, 1]   A = -1 / (f - n)   B = -n / (f - n)
///   [1, 0]   A =  1 / (f - n)   B =  f / (f - n)
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho_matrix(T l, T r, T b, T t, T n, T f, clip_depth range,
                                                       handedness hand) noexcept {
    if (!(is_valid(range) && is_valid(hand) && is_finite(l) && is_finite(r) && is_finite(b) && is_finite(t) &&
          is_finite(n) && is_finite(f) && !exactly_equal(l, r) && !exactly_equal(b, t) && !exactly_equal(n, f)))
        return all_nan<mat4<T>>();
    const bool lh = hand == handedness::left;
    vec2<T> ab{};
    if (range == clip_depth::minus_one_to_one)
        ab = {-T(2) / (f - n), -(f + n) / (f - n)};
    else if (range == clip_depth::zero_to_one)
        ab = {-T(1) / (f - n), -n / (f - n)};
    else
        ab = {T(1) / (f - n), f / (f - n)};
    if (lh) ab.x = -ab.x;
    return finite_or_nan(mat4<T>::from_rows({T(2) / (r - l), T(0), T(0), -(r + l) / (r - l)},
                                            {T(0), T(2) / (t - b), T(0), -(t + b) / (t - b)}, {T(0), T(0), ab.x, ab.y},
                                            {T(0), T(0), T(0), T(1)}));
}

}  // namespace detail

/// Perspective projections. fovy is the full vertical field of view in radians, aspect = width /
/// height. Valid input: 0 < fovy < pi, aspect > 0, z_near > 0, z_far > 0, z_far != z_near; anything
/// else (including NaN) gives the all-NaN matrix. z_far = +infinity gives the infinite-far matrix of
/// the same convention. z_far < z_near is accepted and reverses the depth mapping (the near/far swap
/// that GLM and DirectXMath users use for reverse-Z; clip_depth::one_to_zero says it by name).
///   depth, hand                       GLM
///   minus_one_to_one, right (default) glm::perspective = perspectiveRH_NO (OpenGL; docs/design.md's
///                                     fixed meaning of perspective(fovy, aspect, n, f))
///   zero_to_one, right                glm::perspectiveRH_ZO (Vulkan, Direct3D, Metal, WebGPU)
///   one_to_zero, right                reverse-Z: depth 1 at the near plane, 0 at the far plane; use it
///                                     with a floating-point depth buffer, depth test GREATER, depth
///                                     cleared to 0 (and in OpenGL glClipControl(GL_LOWER_LEFT,
///                                     GL_ZERO_TO_ONE)). Equals the zero_to_one matrix of (z_far,
///                                     z_near), bit for bit.
///   minus_one_to_one / zero_to_one,   glm::perspectiveLH_NO / perspectiveLH_ZO (the camera looks down
///   left                              +z; w = +z), and the left-handed reverse-Z.
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> perspective(T fovy, T aspect, T z_near, T z_far,
                                            clip_depth depth = clip_depth::minus_one_to_one,
                                            handedness hand = handedness::right) noexcept {
    return detail::perspective_matrix(fovy, aspect, z_near, z_far, depth, hand);
}

/// Infinite far plane (the depth of a point at infinity is the far end of the range): perspective
/// with z_far = +infinity. Valid input as for perspective, without z_far. The default is
/// glm::infinitePerspective (RH, [-1, 1]); handedness::left is glm::infinitePerspectiveLH;
/// clip_depth::one_to_zero puts the near plane at 1 and infinity at 0 (the best-precision combination
/// with a float depth buffer: depth = z_near / view depth).
template <class T>
[[nodiscard]] ROTA_FUNC mat4<T> infinite_perspective(T fovy, T aspect, T z_near,
                                                     clip_depth depth = clip_depth::minus_one_to_one,
                                                     handedness hand = handedness::right) noexcept {
    return perspective(fovy, aspect, z_near, detail::infinity<T>, depth, hand);
}

/// General (possibly off-centre) perspective frustum: left, right, bottom, top are view-space x, y on
/// the near plane. glFrustum / glm::frustum (the default), glm::frustumRH_ZO, frustumLH_NO,
/// frustumLH_ZO for the other options. Valid input: finite l != r, b != t, z_near > 0, z_far > 0 (or
/// +infinity), z_far != z_near; otherwise the all-NaN matrix. handedness::left maps x = left on the
/// near plane to -1 for off-centre frusta too (glm::frustumLH_NO/_ZO before GLM 1.0 keep the
/// right-handed sign of the off-centre terms and do not, g-truc/glm#982).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> frustum(T left, T right, T bottom, T top, T z_near, T z_far,
                                                  clip_depth depth = clip_depth::minus_one_to_one,
                                                  handedness hand = handedness::right) noexcept {
    return detail::frustum_matrix(left, right, bottom, top, z_near, z_far, depth, hand);
}

/// Orthographic projections of the box [left, right] x [bottom, top] x [-z_near, -z_far] (view space;
/// handedness::left: [z_near, z_far]): glOrtho / glm::ortho (the default), glm::orthoRH_ZO,
/// orthoLH_NO, orthoLH_ZO; clip_depth::one_to_zero maps the near plane to 1 and the far plane to 0
/// (three.js's reversedDepth). z_near may be zero or negative (a box around the camera) and z_far <
/// z_near reverses the depth. Valid input: finite values with l != r, b != t, z_near != z_far;
/// otherwise the all-NaN matrix.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho(T left, T right, T bottom, T top, T z_near, T z_far,
                                                clip_depth depth = clip_depth::minus_one_to_one,
                                                handedness hand = handedness::right) noexcept {
    return detail::ortho_matrix(left, right, bottom, top, z_near, z_far, depth, hand);
}
/// glm::ortho(left, right, bottom, top): the 2-D form, depth range [-1, 1] in view z (= ortho(l, r, b,
/// t, -1, 1)).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> ortho(T left, T right, T bottom, T top) noexcept {
    return ortho(left, right, bottom, top, T(-1), T(1));
}

/// The projection followed by y -> -y in clip space: Vulkan's NDC y points down, so a projection
/// written for y up needs its row 1 negated (KDAB, "Projection Matrices with Vulkan"). The flip
/// reverses the winding of triangles on screen: swap the front-face setting too. The pixel functions
/// below assume NDC y up: give them the projection before the flip (flip_clip_y is its own inverse).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr mat4<T> flip_clip_y(const mat4<T>& proj) noexcept {
    mat4<T> m = proj;
    for (int c = 0; c < 4; ++c) m.col[c].y = -m.col[c].y;
    return m;
}

}  // namespace rota
