// SPDX-License-Identifier: MIT
// rota/view/picking.hpp: window and pixel coordinates: project / unproject, picking rays and mouse
// drags in the plane of a point.
//
//   window   project / unproject take GLM's viewport (x, y, w, h) and window coordinates with y up
//            from the viewport's bottom edge (glViewport), depth in [0, 1].
//   pixels   pixel_to_ndc, ndc_to_pixel, screen_ray and drag_to_world take mouse coordinates: y
//            points DOWN from the top edge, and the viewport (x, y, w, h) has its top-left corner at
//            (x, y) (the convention of window systems and of Vulkan, Direct3D and WebGPU viewports).
//            Coordinates are continuous: pixel (i, j) covers [i, i + 1) x [j, j + 1), its centre is
//            (i + 0.5, j + 0.5).
// Views must be rigid (look_at). An empty viewport (a zero width or height, or a NaN or infinite
// value) has no coordinates: every function here returns all-NaN for it (docs/design.md, bad-input policy); a
// negative size is a mirrored viewport and works.
#pragma once

#include <cmath>
#include <limits>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../transform/basis.hpp"
#include "camera.hpp"
#include "projection.hpp"

namespace rota {

namespace detail {
/// A viewport (x, y, w, h) with a zero width or height, or a NaN or infinite value: no point maps
/// into it or out of it.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_empty_viewport(const vec4<T>& viewport) noexcept {
    return !is_finite(viewport) || detail::exactly_equal(viewport.z, T(0)) || detail::exactly_equal(viewport.w, T(0));
}
}  // namespace detail

// ---- window coordinates (GLM's project / unProject) ---------------------------------------------------

/// The window coordinates of `obj`: clip = proj * model * (obj, 1), NDC = clip / w, window
/// x = vx + (ndc.x + 1) w / 2, y = vy + (ndc.y + 1) h / 2 (y up from the viewport's bottom), and the
/// window depth in [0, 1] for the clip_depth `depth` that `proj` was built with:
/// z = (ndc.z + 1) / 2 for minus_one_to_one (glm::projectNO, the default), z = ndc.z for zero_to_one
/// and one_to_zero (glm::projectZO). `model` is the model-view matrix. A point with clip w <= 0
/// (behind the eye, or in its plane) has no window position: the result is what the division gives
/// (mirrored for w < 0, infinite/NaN for w = 0), as with GLM. An empty viewport, or a depth value
/// outside the enum, gives all-NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> project(const vec3<T>& obj, const mat4<T>& model, const mat4<T>& proj,
                                                  const vec4<T>& viewport,
                                                  clip_depth depth = clip_depth::minus_one_to_one) noexcept {
    if (detail::is_empty_viewport(viewport) || !detail::is_valid(depth)) return detail::all_nan<vec3<T>>();
    vec4<T> c = proj * (model * to_vec4(obj, T(1)));
    c = c / c.w;
    const T x = c.x * T(0.5) + T(0.5), y = c.y * T(0.5) + T(0.5);
    const T z = depth == clip_depth::minus_one_to_one ? c.z * T(0.5) + T(0.5) : c.z;
    return {x * viewport.z + viewport.x, y * viewport.w + viewport.y, z};
}

/// The world point whose window coordinates are `win`: the inverse of project for the same `depth`
/// (glm::unProjectNO, the default; glm::unProjectZO for zero_to_one and one_to_zero), by
/// inverse(proj * model). A zero-size (or NaN) viewport, a depth value outside the enum and a singular
/// proj * model give all-NaN; a window depth at infinity (z = 1 with an infinite far plane) gives the
/// division by w = 0 (infinite or NaN components): use screen_ray for directions. Near the far plane
/// the result is only as good as the depth: a relative error e in win.z moves the point by about
/// e z_view^2 / z_near.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> unproject(const vec3<T>& win, const mat4<T>& model, const mat4<T>& proj,
                                                    const vec4<T>& viewport,
                                                    clip_depth depth = clip_depth::minus_one_to_one) noexcept {
    if (detail::is_empty_viewport(viewport) || !detail::is_valid(depth)) return detail::all_nan<vec3<T>>();
    const T x = (win.x - viewport.x) / viewport.z, y = (win.y - viewport.y) / viewport.w;
    const T z = depth == clip_depth::minus_one_to_one ? win.z * T(2) - T(1) : win.z;
    const vec4<T> obj = inverse(proj * model) * vec4<T>{x * T(2) - T(1), y * T(2) - T(1), z, T(1)};
    return xyz(obj) / obj.w;
}

// ---- pixel coordinates (y down): mouse picking and dragging -------------------------------------------

/// NDC (x, y) of a pixel position, window y pointing DOWN: the viewport's top-left corner (x, y) maps
/// to (-1, +1), its bottom-right corner (x + w, y + h) to (+1, -1). A zero-size (or NaN) viewport gives
/// NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> pixel_to_ndc(const vec4<T>& viewport, const vec2<T>& pixel) noexcept {
    if (detail::is_empty_viewport(viewport)) return detail::all_nan<vec2<T>>();
    return {T(2) * (pixel.x - viewport.x) / viewport.z - T(1), T(1) - T(2) * (pixel.y - viewport.y) / viewport.w};
}
/// The pixel position (y down) of NDC (x, y): the inverse of pixel_to_ndc. An empty viewport gives
/// NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec2<T> ndc_to_pixel(const vec4<T>& viewport, const vec2<T>& ndc) noexcept {
    if (detail::is_empty_viewport(viewport)) return detail::all_nan<vec2<T>>();
    return {viewport.x + (ndc.x + T(1)) * viewport.z / T(2), viewport.y + (T(1) - ndc.y) * viewport.w / T(2)};
}

/// A half-line origin + s direction (s >= 0), direction unit.
template <class T>
struct ray {
    vec3<T> origin{};                      ///< the start point
    vec3<T> direction{T(0), T(0), T(-1)};  ///< the unit direction (-z by default)
};

namespace detail {
/// The pixel's line in view space. With Pinv = proj^-1, a = Pinv (ndc, 0, 1) is a point of the line and
/// b = Pinv (0, 0, 1, 0) its other homogeneous generator: the centre of projection for a perspective
/// (b.w != 0), the direction for a parallel projection (b.w = 0). The line's direction is the Plücker
/// vector a.w b.xyz - b.w a.xyz, for every depth convention (reversed, infinite) alike.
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
    if (!detail::exactly_equal(b.w, T(0))) {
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

/// The picking ray through a pixel (y down, see pixel_to_ndc), in world space: for a perspective
/// projection it starts at the eye; for an orthographic one at the pixel's point in the camera's plane
/// (view z = 0); the direction is unit and points into the scene (view -z, or view +z for
/// handedness::left: the handedness the view and the projection were built with). It contains the
/// pixel's points at every depth: unproject at the near plane and at the far plane lie on it. Works for
/// every projection here (every clip_depth, infinite, off-centre); `view` must be rigid. A zero-size
/// viewport, a singular proj, NaN input or a handedness value outside the enum gives NaN components.
template <class T>
[[nodiscard]] ROTA_FUNC ray<T> screen_ray(const mat4<T>& view, const mat4<T>& proj, const vec4<T>& viewport,
                                          const vec2<T>& pixel, handedness hand = handedness::right) noexcept {
    if (!detail::is_valid(hand)) return {detail::all_nan<vec3<T>>(), detail::all_nan<vec3<T>>()};
    return detail::screen_ray_impl(view, proj, viewport, pixel, hand == handedness::left ? T(1) : T(-1));
}

/// The world displacement t that moves `anchor` with the mouse from pixel_from to pixel_to (y down):
/// t lies in the plane through anchor parallel to the screen (view z constant), and anchor + t
/// projects exactly pixel_to - pixel_from away from anchor's projection (the drag plane through the anchor;
/// the input of the lecture's interactive Gaussian deformer, and of panning).
/// For the usual projections (perspective, frustum, ortho, any depth convention or handedness) clip w
/// does not depend on view x, y, so the plane maps to the screen affinely and t solves the 2x2 system
/// P_xy t_xy = w (2 dx / vw, -2 dy / vh) with P_xy the upper-left block of proj and w the anchor's clip
/// w: in closed form for a perspective, |t| = 2 d tan(fovy/2) |delta| / vh at view depth d, exactly
/// OrbitControls' pan. Any other projective proj goes through the plane's homography.
/// Degenerate input: pixel_from == pixel_to gives 0; an anchor in the eye's plane (w = 0) gives 0; an
/// anchor behind the camera (w < 0) gives the mirrored motion of the formula; a zero-size viewport, a
/// singular proj or NaN gives NaN. `view` must be rigid.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> drag_to_world(const mat4<T>& view, const mat4<T>& proj,
                                                        const vec4<T>& viewport, const vec3<T>& anchor,
                                                        const vec2<T>& pixel_from, const vec2<T>& pixel_to) noexcept {
    if (detail::is_empty_viewport(viewport)) return detail::all_nan<vec3<T>>();
    const vec3<T> a = transform_point(view, anchor);  // view space
    const vec4<T> clip = proj * to_vec4(a, T(1));
    // The NDC displacement of the mouse (y flipped: window y points down, NDC y up).
    const T dx = T(2) * (pixel_to.x - pixel_from.x) / viewport.z;
    const T dy = -(T(2) * (pixel_to.y - pixel_from.y) / viewport.w);
    vec3<T> t{};
    if (detail::exactly_equal(proj(3, 0), T(0)) && detail::exactly_equal(proj(3, 1), T(0))) {
        // Cramer's rule on [P00 P01; P10 P11] (tx, ty) = w (dx, dy).
        const T det = proj(0, 0) * proj(1, 1) - proj(0, 1) * proj(1, 0);
        if (detail::exactly_equal(det, T(0))) return detail::all_nan<vec3<T>>();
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
