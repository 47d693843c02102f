// SPDX-License-Identifier: MIT
// rota/view/frustum.hpp: the six planes of a view frustum read off a (model-)view-projection matrix,
// for every clip-space convention rota's projections build, and the culling tests of points, spheres
// and axis-aligned boxes against them.
//
// Clip space (view/projection.hpp): a point p is visible when its clip coordinates (x, y, z, w) =
// M (p, 1) satisfy -w <= x <= w, -w <= y <= w and the depth condition of the convention:
//   clip_depth::minus_one_to_one   -w <= z <= w   (OpenGL, glm::perspective; the default)
//   clip_depth::zero_to_one         0 <= z <= w   (Vulkan, Direct3D, Metal, WebGPU)
//   clip_depth::one_to_zero         0 <= z <= w with the near plane at z = w, the far plane at z = 0
//                                                 (reverse-Z)
// (the clip_depth argument the projection was built with).
// Each inequality is linear in p: with r_i the rows of M, left is (r3 + r0) . (p, 1) >= 0, right
// r3 - r0, bottom r3 + r1, top r3 - r1, and near / far r3 + r2 / r3 - r2 ([-1, 1]), r2 / r3 - r2
// ([0, 1]), r3 - r2 / r2 (reverse-Z) (G. Gribb and K. Hartmann, "Fast Extraction of Viewing Frustum
// Planes from the World-View-Projection Matrix", 2001; their [0, 1] form for Direct3D). Reading the
// near and far planes with the wrong convention is the classic bug (glm#716): [-1, 1]'s r3 + r2 on a
// [0, 1] matrix puts the near plane behind the camera. Handedness does not change clip space (a
// left-handed projection has w = +z_view instead of -z_view, and the same inequalities): the
// handedness argument is there so that a call states the whole convention, and gives the same
// planes either way. Infinite far planes (infinite_perspective) give a far plane with a zero normal
// and d > 0, which every point passes. Orthographic and off-centre projections work the same way.
// With M = projection * view the planes are in world space; with projection * view * model, in the
// model's space; with the projection alone, in view space.
//
// Planes are normalised, |normal| = 1, so that dot(normal, p) + d is the signed Euclidean distance
// (positive inside); a zero normal (the infinite far plane) is stored as {0, 0, 0} with d = +-1 or 0.
// Tests (the standard plane tests: exact for points; for spheres and boxes "outside" is never
// wrong, while an object near an edge or a corner of the frustum outside all six planes' half-spaces
// only together may still be called not outside, a conservative cull):
//   is_inside(f, p)            p in all six closed half-spaces;
//   is_inside(f, c, r)         the ball of radius r about c entirely inside;
//   is_outside(f, c, r)        entirely outside one plane (cull it);
//   is_inside(f, lo, hi)       the box [lo, hi] entirely inside (its eight corners are);
//   is_outside(f, lo, hi)      entirely outside one plane (the box's extent along the plane normal,
//                              T. Akenine-Moller et al., "Real-Time Rendering", 4th ed., 2018, the
//                              plane/box intersection test).
// NaN anywhere (matrix, point, radius, box) makes every predicate false; a negative radius or a box
// with lo > hi in some coordinate has no answer: false too.
#pragma once

#include <cmath>

#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../transform/basis.hpp"
#include "projection.hpp"

namespace rota {

/// The half-space dot(normal, p) + d >= 0 (inside), with |normal| = 1 (or 0: see the header comment).
template <class T>
struct plane {
    vec3<T> normal{0, 0, 1};  ///< the unit normal, pointing inside (zero for a degenerate plane)
    T d{0};                   ///< the offset: dot(normal, p) + d is the signed distance of p
};

/// The six planes of a frustum, in the order left, right, bottom, top, near, far.
template <class T>
struct view_frustum {
    plane<T> planes[6]{};  ///< left, right, bottom, top, near, far
};

/// The signed distance dot(normal, p) + d of p from a normalised plane (positive inside).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T signed_distance(const plane<T>& h, const vec3<T>& p) noexcept {
    return dot(h.normal, p) + h.d;
}

namespace detail {
/// The plane (a, b, c) . p + d >= 0, normalised by |(a, b, c)| (rescaled when its square would under-
/// or overflow); a zero normal keeps d's sign only.
template <class T>
[[nodiscard]] ROTA_FUNC plane<T> normalized_plane(const vec4<T>& k) noexcept {
    const vec3<T> n = xyz(k);
    const T length = length_robust(n);
    if (detail::exactly_equal(length, T(0))) return {vec3<T>{0, 0, 0}, k.w > T(0) ? T(1) : (k.w < T(0) ? T(-1) : T(0))};
    return {n / length, k.w / length};
}
}  // namespace detail

/// The six planes of the frustum of view_projection (see the header comment), for the clip-space depth
/// convention `depth` (the one the projection was built with) and the view space's handedness (no
/// effect on the result: clip space is the same for both). Normalised planes in the space the matrix
/// maps from. NaN elements give NaN planes (every predicate false); the rows are combined as they
/// are, so a far plane of a projection with far / near ~ 1 / epsilon comes out with few digits in the
/// [-1, 1] and [0, 1] conventions (r3 - r2 cancels), but fully in reverse-Z (r2 does not).
template <class T>
[[nodiscard]] ROTA_FUNC view_frustum<T> frustum_planes(const mat4<T>& view_projection,
                                                       clip_depth depth = clip_depth::minus_one_to_one,
                                                       handedness hand = handedness::right) noexcept {
    static_cast<void>(hand);
    const vec4<T> r0 = row(view_projection, 0), r1 = row(view_projection, 1), r2 = row(view_projection, 2),
                  r3 = row(view_projection, 3);
    vec4<T> near_plane, far_plane;
    switch (depth) {
        case clip_depth::zero_to_one:
            near_plane = r2;
            far_plane = r3 - r2;
            break;
        case clip_depth::one_to_zero:
            near_plane = r3 - r2;
            far_plane = r2;
            break;
        case clip_depth::minus_one_to_one:
        default:
            near_plane = r3 + r2;
            far_plane = r3 - r2;
            break;
    }
    view_frustum<T> f;
    f.planes[0] = detail::normalized_plane(r3 + r0);
    f.planes[1] = detail::normalized_plane(r3 - r0);
    f.planes[2] = detail::normalized_plane(r3 + r1);
    f.planes[3] = detail::normalized_plane(r3 - r1);
    f.planes[4] = detail::normalized_plane(near_plane);
    f.planes[5] = detail::normalized_plane(far_plane);
    return f;
}

/// True when p is inside all six planes (closed: a point on a plane is inside). NaN gives false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_inside(const view_frustum<T>& f, const vec3<T>& p) noexcept {
    for (const plane<T>& h : f.planes)
        if (!(signed_distance(h, p) >= T(0))) return false;
    return true;
}

/// True when the ball |x - center| <= radius is entirely inside (every plane at least radius away).
/// radius < 0 or NaN gives false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_inside(const view_frustum<T>& f, const vec3<T>& center, T radius) noexcept {
    if (!(radius >= T(0))) return false;
    for (const plane<T>& h : f.planes)
        if (!(signed_distance(h, center) >= radius)) return false;
    return true;
}

/// True when the ball is entirely outside one of the planes (farther than radius on its outer side):
/// it cannot be visible (the conservative cull: false near edges and corners for some balls that are
/// outside nonetheless). radius < 0 or NaN gives false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_outside(const view_frustum<T>& f, const vec3<T>& center, T radius) noexcept {
    if (!(radius >= T(0)) || !is_finite(center)) return false;
    for (const plane<T>& h : f.planes)
        if (signed_distance(h, center) < -radius) return true;
    return false;
}

namespace detail {
/// The box's signed distance from the plane at its centre, and its extent along the normal.
template <class T>
struct box_extent {
    T center, extent;
};
template <class T>
[[nodiscard]] ROTA_FUNC constexpr box_extent<T> box_against(const plane<T>& h, const vec3<T>& lo,
                                                            const vec3<T>& hi) noexcept {
    const vec3<T> c = (lo + hi) * T(0.5), e = (hi - lo) * T(0.5);
    return {signed_distance(h, c), abs(h.normal.x) * e.x + abs(h.normal.y) * e.y + abs(h.normal.z) * e.z};
}
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool valid_box(const vec3<T>& lo, const vec3<T>& hi) noexcept {
    return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z && is_finite(lo) && is_finite(hi);
}
/// is_inside (outside = false) and is_outside (outside = true) of a box: one plane that decides the
/// question ends the loop (a plane the box is not entirely inside of, or entirely outside of).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool box_test(const view_frustum<T>& f, const vec3<T>& lo, const vec3<T>& hi,
                                                bool outside) noexcept {
    if (!valid_box(lo, hi)) return false;
    for (const plane<T>& h : f.planes) {
        const box_extent<T> b = box_against(h, lo, hi);
        if (outside ? b.center + b.extent < T(0) : !(b.center - b.extent >= T(0))) return outside;
    }
    return !outside;
}
}  // namespace detail

/// True when the axis-aligned box [lo, hi] is entirely inside (its eight corners are). lo > hi in a
/// coordinate, or NaN, gives false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_inside(const view_frustum<T>& f, const vec3<T>& lo,
                                                 const vec3<T>& hi) noexcept {
    return detail::box_test(f, lo, hi, false);
}

/// True when the box [lo, hi] is entirely outside one of the planes (all eight corners on its outer
/// side): the conservative cull. lo > hi in a coordinate, or NaN, gives false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr bool is_outside(const view_frustum<T>& f, const vec3<T>& lo,
                                                  const vec3<T>& hi) noexcept {
    return detail::box_test(f, lo, hi, true);
}

}  // namespace rota
