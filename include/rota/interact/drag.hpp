// SPDX-License-Identifier: MIT
// rota/interact/drag.hpp: the lecture's interactive drag deformer: a mouse drag turned into a local
// translation (rota/deform/local.hpp) through the camera (rota/view/picking.hpp's drag_to_world).
#pragma once

#include "../core/mat.hpp"
#include "../core/vec.hpp"
#include "../deform/local.hpp"
#include "../view/picking.hpp"

namespace rota {

// ---- the interactive drag deformer ---------------------------------------------------------------------

/// The lecture's interactive deformer ("Deformers example cases": c a selected surface position,
/// t_2D the mouse displacement while dragging, r the circle radius; for all positions p of the
/// surface, q = p + w(p) t). It holds the rest state of one drag: the picked point, the radius, the
/// camera and the pixel where the button went down. Every mouse move recomputes
///   t = drag_to_world(view, projection, viewport, center, pressed, mouse)
/// (camera.hpp: the displacement in the plane through c parallel to the screen that keeps c under the
/// cursor) and the deformer to apply to the REST positions, so the shape depends only on the current
/// mouse position, never on the path the mouse took (applying increments would drift):
///   const auto drag = begin_drag(c, r, view, proj, viewport, mouse_down);
///   on every move:  deform_from(rest_mesh, mesh, drag.at(mouse));   // interop/openmesh.hpp
/// radius is sigma of the falloff, in world units (drag_radius_from_pixels converts a circle drawn on
/// the screen); fold_free limits |t| with clamp_fold_free. A degenerate camera (zero-size viewport,
/// singular projection, NaN) makes drag_to_world NaN: displacement() returns it, and at() returns the
/// identity (t = 0) instead, so one bad frame never destroys a mesh.
template <class T>
struct drag_deformer {
    /// The scalar type T.
    using value_type = T;
    /// The picked surface point c, in world coordinates: the centre of the falloff.
    vec3<T> center{};
    /// The falloff's sigma, in world units.
    T radius{1};
    /// The falloff shape.
    falloff shape = falloff::gaussian;
    /// The view matrix (world to camera) at the press.
    mat4<T> view{};
    /// The projection matrix at the press.
    mat4<T> projection{};
    vec4<T> viewport{T(0), T(0), T(1), T(1)};  ///< (x, y, w, h), pixels, y down (camera.hpp)
    /// The mouse position at the press, in pixels (y down).
    vec2<T> pressed{};
    /// Limit |t| with clamp_fold_free, so the drag never folds the surface over (false by default).
    bool fold_free = false;

    /// The world displacement for the mouse at `mouse` (y down).
    [[nodiscard]] ROTA_FUNC vec3<T> displacement(const vec2<T>& mouse) const noexcept {
        return drag_to_world(view, projection, viewport, center, pressed, mouse);
    }
    /// The deformer for the mouse at `mouse`, to be applied to the rest positions.
    [[nodiscard]] ROTA_FUNC local_translate<T> at(const vec2<T>& mouse) const noexcept {
        const vec3<T> t = displacement(mouse);
        const local_translate<T> d{center, is_finite(t) ? t : vec3<T>{}, radius, shape};
        return fold_free ? clamp_fold_free(d) : d;
    }
};

/// The drag_deformer of a press at pixel `pressed` on the surface point `center`, with the falloff
/// radius (sigma, world units) and shape, and the camera at the press; fold_free is false.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr drag_deformer<T> begin_drag(const vec3<T>& center, T radius, const mat4<T>& view,
                                                              const mat4<T>& projection, const vec4<T>& viewport,
                                                              const vec2<T>& pressed,
                                                              falloff shape = falloff::gaussian) noexcept {
    return {center, radius, shape, view, projection, viewport, pressed, false};
}

/// The world length at `anchor`'s depth of `pixels` pixels on the screen (for a radius drawn as a
/// circle around the picked point): |drag_to_world| of a horizontal drag of that many pixels. For a
/// perspective it is 2 d tan(fovy/2) pixels / viewport height at view depth d. NaN for a degenerate
/// camera.
template <class T>
[[nodiscard]] ROTA_FUNC T drag_radius_from_pixels(const mat4<T>& view, const mat4<T>& projection,
                                                  const vec4<T>& viewport, const vec3<T>& anchor, T pixels) noexcept {
    return length(drag_to_world(view, projection, viewport, anchor, vec2<T>{}, vec2<T>{pixels, T(0)}));
}

}  // namespace rota
