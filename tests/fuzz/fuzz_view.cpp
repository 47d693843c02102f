// SPDX-License-Identifier: MIT
// libFuzzer target: cameras and projections: look_at (both handednesses), every projection, project /
// unproject / screen_ray / drag_to_world, and the trackball maps, on inputs of any value.
#include "fuzz_common.hpp"

namespace {
using namespace rota_fuzz;

template <class T>
rota::mat4<T> projection(input& in) {
    const T a = in.value<T>(), b = in.value<T>(), c = in.value<T>(), d = in.value<T>(), n = in.value<T>(),
            f = in.value<T>();
    switch (in.byte() % 12) {
        case 0:
            return rota::perspective(a, b, n, f);
        case 1:
            return rota::perspective(a, b, n, f, rota::clip_depth::zero_to_one);
        case 2:
            return rota::perspective(a, b, n, f, rota::clip_depth::one_to_zero);
        case 3:
            return rota::perspective(a, b, n, f, rota::clip_depth::minus_one_to_one, rota::handedness::left);
        case 4:
            return rota::infinite_perspective(a, b, n);
        case 5:
            return rota::infinite_perspective(a, b, n, rota::clip_depth::zero_to_one, rota::handedness::left);
        case 6:
            return rota::frustum(a, b, c, d, n, f);
        case 7:
            return rota::frustum(a, b, c, d, n, f, rota::clip_depth::one_to_zero, rota::handedness::left);
        case 8:
            return rota::ortho(a, b, c, d, n, f);
        case 9:
            return rota::ortho(a, b, c, d, n, f, rota::clip_depth::zero_to_one, rota::handedness::left);
        case 10:
            return rota::ortho(a, b, c, d, n, f, rota::clip_depth::one_to_zero);
        default:
            return rota::ortho(a, b, c, d);
    }
}

template <class T>
struct target {
    void operator()(input& in) const {
        const long double e = eps<T>;
        const rota::vec3<T> eye = in.vec3<T>(), center = in.vec3<T>(), up = in.vec3<T>();
        const bool lh = in.flag();
        const rota::checked<rota::mat4<T>> v =
            rota::look_at_checked(eye, center, up, lh ? rota::handedness::left : rota::handedness::right);
        if (rota::is_finite(eye) && rota::is_finite(center) && rota::is_finite(up)) {
            // (the translation -R eye has the size of |eye|: finite where |eye| < max / 2)
            if (rota::detail::length_robust(eye) < std::numeric_limits<T>::max() / 2)
                require(finite(v.value), "look_at: not finite for finite input");
            require(rotation_within(rota::linear_part(v.value), 64 * e) || !finite(v.value), "look_at: not rigid");
        } else {
            require(all_nan(v.value) && v.degenerate, "look_at: non-finite input must give all-NaN");
        }
        // A projection is all finite or all NaN, never a mix.
        const rota::mat4<T> p = projection<T>(in);
        require(finite(p) || all_nan(p), "projection: neither finite nor all-NaN");
        // Window coordinates: no crash; an empty viewport gives all-NaN.
        const rota::vec4<T> viewport = in.vec4<T>();
        const rota::vec3<T> obj = in.vec3<T>();
        const rota::vec2<T> from = in.vec2<T>(), to = in.vec2<T>();
        const bool empty = !rota::is_finite(viewport) || viewport.z == T(0) || viewport.w == T(0);
        const rota::vec3<T> w = rota::project(obj, v.value, p, viewport);
        const rota::vec3<T> back = rota::unproject(obj, v.value, p, viewport);
        const rota::vec2<T> ndc = rota::pixel_to_ndc(viewport, from);
        const rota::vec3<T> t = rota::drag_to_world(v.value, p, viewport, obj, from, to);
        if (empty) require(all_nan(w) && all_nan(back) && all_nan(ndc) && all_nan(t), "empty viewport: not all-NaN");
        if (rota::is_finite(v.value) && rotation_within(rota::linear_part(v.value), 64 * e)) {
            const rota::ray<T> r = rota::screen_ray(v.value, p, viewport, from);
            (void)r;
        }
        // The trackball maps: finite for finite p and positive finite radii; arcball on the sphere.
        const rota::vec2<T> q = in.vec2<T>();
        const T radius = in.value<T>();
        const rota::vec3<T> tb = rota::trackball_point(q, radius), ab = rota::arcball_point(q, radius);
        if (rota::is_finite(q) && radius > T(0) && std::isfinite(radius)) {
            require(finite(tb) && tb.z >= T(0), "trackball_point: not finite (or z < 0) for finite input");
            require(finite(ab), "arcball_point: not finite for finite input");
            const long double len = rota::length(rota::cast<long double>(ab)), rr = static_cast<long double>(radius);
            require(
                std::fabs(len - rr) <= 16 * e * rr + 4 * static_cast<long double>(std::numeric_limits<T>::denorm_min()),
                "arcball_point: not on the sphere");
            require(finite(rota::arcball_rotation(q, from, radius)) || !rota::is_finite(from),
                    "arcball_rotation: NaN for finite input");
        } else {
            require(all_nan(tb) && all_nan(ab), "trackball maps: invalid input must give all-NaN");
        }
        const rota::vec3<T> axis = in.vec3<T>(), pt = in.vec3<T>();
        const rota::vec3<T> c = rota::constrain_to_axis(pt, axis);
        if (rota::is_finite(axis) && rota::is_finite(pt) && rota::normalize(axis) != rota::vec3<T>{} &&
            rota::normalize(pt) != rota::vec3<T>{}) {
            require(finite(c), "constrain_to_axis: not finite for finite input");
            require(std::fabs(rota::dot(rota::cast<long double>(c), rota::cast<long double>(rota::normalize(axis)))) <=
                        64 * e,
                    "constrain_to_axis: not perpendicular to the axis");
        }
    }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return rota_fuzz::run_by_type<target>(data, size);
}
