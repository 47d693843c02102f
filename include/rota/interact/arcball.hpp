// SPDX-License-Identifier: MIT
// rota/interact/arcball.hpp: a value-type arcball controller (Shoemake's Ball_* interface) with his
// constraint axes, on the pure functions of rota/view/trackball.hpp. Its rotations are camera-space
// rotations (see trackball.hpp for turning objects or cameras with them).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"
#include "../rotation/axis_angle.hpp"
#include "../rotation/matrix.hpp"
#include "../view/trackball.hpp"

namespace rota {

// ---- the arcball controller ---------------------------------------------------------------------------

/// Which projection and rotation rule the controller uses.
enum class arcball_style {
    trackball,  // the lecture's ArcBallProjection and arcball_rotation (rotation by the arc angle)
    shoemake,   // Shoemake's rim-clamped arcball_point and shoemake_rotation (twice the arc angle)
};

/// Shoemake's constraint sets: the drag turns about the axis of the set nearest to the press point.
enum class arcball_constraint {
    none,
    camera_axes,  // view x, y, z
    body_axes,    // the object's own axes in camera space: the columns of R(orientation)
    custom_axes,  // custom_axes[0 .. custom_axis_count)
};

/// A value-type arcball (Shoemake's Ball_*): begin(p) at the press, drag(p) at every mouse move,
/// end() at the release; p in ball coordinates (pixel_to_ball). The rotation is camera-space (see the
/// header comment for objects and cameras) and is current() = drag_rotation * orientation, where
/// orientation is the rotation committed by the previous end() (Shoemake's qDown) and drag_rotation
/// the rotation from the press point to the current point (qDrag).
///
/// Path independence: drag_rotation depends only on the press point and the current point, so a
/// closed mouse loop returns exactly to the orientation at the press. With incremental = true the
/// controller instead composes the rotations between successive mouse samples (the lecture's "works
/// in incrementing rotations", Bell's and three.js TrackballControls' way). With the trackball style
/// that is path dependent: a mouse loop (going out and back by different ways) leaves a net rotation
/// about the start point equal to the area the loop encloses on the ball (Gauss-Bonnet; a circle of
/// radius 0.5 leaves 0.85 rad), the lecture's "drift of twist". With the Shoemake style the steps
/// telescope (see shoemake_rotation) and only rounding accumulates. The mode is here to show the
/// effect (tests/test_arcball.cpp measures it); prefer the default.
///
/// Degenerate input: a NaN or infinite p is ignored (begin does nothing; drag returns current()
/// unchanged); drag or end without begin do nothing; press point == current point gives the identity
/// drag; a constraint axis parallel to the press point is handled by constrain_to_axis.
template <class T>
struct arcball {
    // settings
    /// The projection and rotation rule (trackball by default).
    arcball_style style{arcball_style::trackball};
    /// The ball radius, in ball coordinates (pixel_to_ball's unit).
    T radius{1};
    /// Compose the rotations between successive samples instead of press-to-current (path dependent).
    bool incremental{false};
    /// The constraint set the drag axis is chosen from at begin() (none by default).
    arcball_constraint constraint{arcball_constraint::none};
    /// The axes of arcball_constraint::custom_axes, in camera space (any length; zero ones are skipped).
    vec3<T> custom_axes[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
    /// How many of custom_axes are used (at most 3).
    std::size_t custom_axis_count{0};
    // state
    quat<T> orientation{};    ///< committed by the last end()
    quat<T> drag_rotation{};  ///< of the current drag; identity when not dragging
    /// \name Drag points
    ///@{

    /// The press point and the last sample, in ball coordinates.
    vec2<T> press{}, last{};
    ///@}
    vec3<T> axis{};  ///< the constraint axis of the current drag (zero: unconstrained)
    /// True between begin() and end().
    bool dragging{false};

    /// The ball point of p for this style (on the sphere of radius `radius` or its hyperbola).
    [[nodiscard]] ROTA_FUNC vec3<T> ball_point(const vec2<T>& p) const noexcept {
        return style == arcball_style::shoemake ? arcball_point(p, radius) : trackball_point(p, radius);
    }

    /// The rotation of this style from p1 to p2, constrained to `axis` when it is set.
    [[nodiscard]] ROTA_FUNC quat<T> rotation_from(const vec2<T>& p1, const vec2<T>& p2) const noexcept {
        vec3<T> a = ball_point(p1), b = ball_point(p2);
        if (axis != vec3<T>{}) {
            a = constrain_to_axis(a, axis);
            b = constrain_to_axis(b, axis);
        }
        // The same point: exactly the identity (the path independence above). Not left to the formulas:
        // with a * b + c contracted into fused multiply-adds, cross(a, a) is the rounding error of one
        // product, not 0.
        if (a == b) return quat<T>{};
        if (style == arcball_style::shoemake) {
            a = normalize(a);
            b = normalize(b);
            return normalize(quat<T>::from_parts(cross(a, b), dot(a, b)));
        }
        return rotation_between(a, b);
    }

    /// Starts a drag at p: resets drag_rotation and, with a constraint, picks the axis of the set whose
    /// constrained point is nearest to p's ball point. A non-finite p is ignored.
    ROTA_FUNC void begin(const vec2<T>& p) noexcept {
        if (!is_finite(p)) return;
        press = last = p;
        drag_rotation = quat<T>{};
        dragging = true;
        axis = {};
        if (constraint == arcball_constraint::none) return;
        // Shoemake's NearestConstraintAxis: the axis whose constrained point is nearest to the press.
        vec3<T> candidates[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};
        std::size_t count = 3;
        if (constraint == arcball_constraint::body_axes) {
            const mat3<T> r = to_mat3(orientation);
            for (std::size_t i = 0; i < 3; ++i) candidates[i] = r.col[i];
        } else if (constraint == arcball_constraint::custom_axes) {
            count = custom_axis_count < 3 ? custom_axis_count : 3;
            for (std::size_t i = 0; i < count; ++i) candidates[i] = custom_axes[i];
        }
        const vec3<T> v = normalize(ball_point(p));
        T best = -detail::infinity<T>;
        for (std::size_t i = 0; i < count; ++i) {
            if (normalize(candidates[i]) == vec3<T>{}) continue;
            const T closeness = dot(constrain_to_axis(v, candidates[i]), v);
            if (closeness > best) {
                best = closeness;
                axis = normalize(candidates[i]);
            }
        }
    }

    /// Moves the drag to p and returns current().
    ROTA_FUNC quat<T> drag(const vec2<T>& p) noexcept {
        if (!dragging || !is_finite(p)) return current();
        if (incremental) {
            drag_rotation = normalize(rotation_from(last, p) * drag_rotation);
            last = p;
        } else {
            drag_rotation = rotation_from(press, p);
        }
        return current();
    }

    /// Ends the drag: commits current() to orientation and resets drag_rotation (nothing without a drag).
    ROTA_FUNC void end() noexcept {
        if (!dragging) return;
        orientation = current();
        drag_rotation = quat<T>{};
        dragging = false;
    }

    /// The rotation to show now: drag_rotation * orientation (Shoemake's qNow = qDrag qDown).
    [[nodiscard]] ROTA_FUNC quat<T> current() const noexcept { return normalize(drag_rotation * orientation); }
};

}  // namespace rota
