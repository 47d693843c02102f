// SPDX-License-Identifier: MIT
// Tests of rota/interact/drag.hpp: the drag deformer follows the cursor without drift, its radius
// from pixels, the fold-free clamp and degenerate cameras.
#include <rota/rota.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "support/deform_cases.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using namespace rota_test::deform_cases;

// ---- the interactive drag deformer ------------------------------------------------------------------------

TEST_CASE_TEMPLATE("drag deformer: t from drag_to_world, the picked point follows the cursor, no drift", T, float,
                   double) {
    rng g(0xe1);
    const vec4<T> viewport{0, 0, 800, 600};
    for (int i = 0; i < 500; ++i) {
        const vec3<T> eye = g.vec3_in(T(-5), T(5)) + vec3<T>{0, 0, 8};
        const mat4<T> view = look_at(eye, vec3<T>{}, vec3<T>{0, 1, 0});
        const mat4<T> proj = perspective(radians(T(50)), T(800) / T(600), T(0.1), T(100));
        // A picked surface point and the pixel under it (y down): where the button went down.
        const vec3<T> c = g.vec3_in(T(-1), T(1));
        const vec3<T> win = project(c, view, proj, vec4<T>{0, 0, 800, 600});
        const vec2<T> pressed{win.x, T(600) - win.y};
        const drag_deformer<T> drag = begin_drag(c, T(0.8), view, proj, viewport, pressed);
        // No motion: exactly the identity.
        CHECK(drag.at(pressed).translation == vec3<T>{});
        CHECK(drag.at(pressed).apply(c) == c);
        const vec2<T> mouse = pressed + vec2<T>{g.uniform(T(-200), T(200)), g.uniform(T(-200), T(200))};
        const local_translate<T> d = drag.at(mouse);
        CHECK(d.translation == drag_to_world(view, proj, viewport, c, pressed, mouse));
        CHECK(d.center == c);
        CHECK(d.sigma == T(0.8));
        // w(c) = 1: c moves by t exactly, and lands under the cursor. The projection of c + t: the pixel
        // scale is ~800 px per 2 tan(25deg) d world units; each step is a few ulps of the coordinates.
        const vec3<T> moved = d.apply(c);
        CHECK(moved == c + d.translation);
        const vec3<T> w2 = project(moved, view, proj, vec4<T>{0, 0, 800, 600});
        const long double tol = gamma<T>(64) * 2000;  // pixels: gamma_64 of coordinates up to ~1000 px
        CHECK(std::fabs(ld(w2.x) - ld(mouse.x)) <= tol);
        CHECK(std::fabs(ld(T(600) - w2.y) - ld(mouse.y)) <= tol);
        // The plane through c parallel to the screen: t has no component along the view direction.
        const vec3<T> forward = normalize(vec3<T>{} - eye);
        CHECK(std::fabs(ld(dot(d.translation, forward))) <= gamma<T>(64) * (1 + norm_ld(d.translation)) * 8);
        // From the rest state, whatever the path: at(m2) does not depend on an intermediate m1. Applying
        // increments instead (the drift the lecture's note warns about) gives another shape.
        const vec2<T> m1 = pressed + vec2<T>{40, -30};
        const vec3<T> p = c + g.vec3_in(T(-0.5), T(0.5));
        const vec3<T> direct = drag.at(mouse).apply(p);
        const local_translate<T> first = drag.at(m1);
        const local_translate<T> second{c, drag.at(mouse).translation - first.translation, T(0.8)};
        const vec3<T> incremental = second.apply(first.apply(p));
        // The same calls again, bit for bit unless contracted. Then each drag_to_world is within
        // gamma_64 8 (1 + |t|) of the exact translation (the bound above) and apply adds a few u (|p| +
        // |t|): k = 8 gamma_64, scale = 2 (1 + |t| + |p|).
        const long double again_bound = 16 * gamma<T>(64) * (1 + norm_ld(d.translation) + norm_ld(p));
        if (!rota_test::same_unless_contracted(direct, drag.at(mouse).apply(p), again_bound)) {
            CHECK(direct == drag.at(mouse).apply(p));  // the first failing case only
            break;
        }
        if (norm_ld(first.translation) > 0.05L && norm_ld(p - c) > 0.1L)
            CHECK(norm_ld(incremental - direct) > gamma<T>(64) * 100);
    }
}

TEST_CASE_TEMPLATE("drag deformer: radius from pixels, fold-free clamp, degenerate cameras", T, float, double) {
    const vec4<T> viewport{0, 0, 640, 480};
    const T fovy = radians(T(60));
    const mat4<T> view = look_at(vec3<T>{0, 0, 10}, vec3<T>{}, vec3<T>{0, 1, 0});
    const mat4<T> proj = perspective(fovy, T(640) / T(480), T(0.5), T(50));
    // The closed form 2 d tan(fovy/2) px / h at view depth d = 10 - 2 = 8.
    const T r = drag_radius_from_pixels(view, proj, viewport, vec3<T>{0, 0, 2}, T(48));
    CHECK(std::fabs(ld(r) - 2 * 8 * std::tan(ld(fovy) / 2) * 48 / 480) <= gamma<T>(32) * 8);
    // fold_free: |t| limited to 0.99 of sigma sqrt(e/2), the direction kept.
    drag_deformer<T> drag = begin_drag(vec3<T>{}, T(0.2), view, proj, viewport, vec2<T>{320, 240});
    const vec2<T> far_away{600, 240};
    CHECK(!is_fold_free(drag.at(far_away)));
    drag.fold_free = true;
    const local_translate<T> clamped = drag.at(far_away);
    CHECK(is_fold_free(clamped));
    CHECK(std::fabs(ld(length(clamped.translation)) - 0.99L * ld(fold_free_limit(clamped))) <= gamma<T>(8));
    CHECK(length(cross(normalize(clamped.translation), normalize(drag.displacement(far_away)))) <= 8 * epsilon<T>);
    // clamp_fold_free leaves a fold-free deformer alone; a NaN stays NaN.
    const local_translate<T> small{{}, {T(0.1), 0, 0}, T(1)};
    CHECK(clamp_fold_free(small).translation == small.translation);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(clamp_fold_free(local_translate<T>{{}, {nan, 0, 0}, T(1)}).translation));
    // A zero-size viewport or a singular projection: displacement() is NaN, at() the identity.
    const drag_deformer<T> broken = begin_drag(vec3<T>{}, T(1), view, proj, vec4<T>{0, 0, 0, 0}, vec2<T>{1, 1});
    CHECK(!is_finite(broken.displacement(vec2<T>{5, 5})));
    CHECK(broken.at(vec2<T>{5, 5}).translation == vec3<T>{});
    CHECK(broken.at(vec2<T>{5, 5}).apply(vec3<T>{1, 2, 3}) == vec3<T>{1, 2, 3});
    const drag_deformer<T> singular = begin_drag(vec3<T>{}, T(1), view, mat4<T>::zero(), viewport, vec2<T>{1, 1});
    CHECK(singular.at(vec2<T>{5, 5}).translation == vec3<T>{});
    CHECK(std::isnan(drag_radius_from_pixels(view, proj, vec4<T>{0, 0, 0, 0}, vec3<T>{}, T(10))));
    // radius <= 0: the identity, like every local deformer.
    const drag_deformer<T> none = begin_drag(vec3<T>{}, T(0), view, proj, viewport, vec2<T>{320, 240});
    CHECK(none.at(vec2<T>{400, 200}).apply(vec3<T>{0, 0, 0}) == vec3<T>{});
}
