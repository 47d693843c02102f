// SPDX-License-Identifier: MIT
// The slerp tests' shared reference (tests/interpolate/, tests/test_batch.cpp): the exact slerp of
// the rounded inputs in long double with its weights, and the kernel's per-component error estimate.
#pragma once

#include <cmath>
#include <rota/rota.hpp>

#include "test.hpp"

namespace rota_test::slerp_cases {

using namespace rota;
using ldouble = long double;
using rota_test::ld;
using rota_test::rng;
template <class T>
constexpr ldouble u = rota_test::unit_roundoff<T>;

template <class Q>
ldouble max_abs(const Q& q) {
    return std::fmax(std::fmax(std::fabs(ld(q.x)), std::fabs(ld(q.y))),
                     std::fmax(std::fabs(ld(q.z)), std::fabs(ld(q.w))));
}

// The exact slerp of the given (rounded) inputs, in long double, with its weights:
// q = f1 a + f2 b' (b' = b, or -b on the short side), W = 2 atan2(|a - b'|, |a + b'|).
struct slerp_reference {
    quat<ldouble> q, a, b;  // result and the inputs actually combined (b possibly negated)
    ldouble f1 = 0, f2 = 0, w = 0;
};
template <class T>
slerp_reference reference_slerp(const quat<T>& a_in, const quat<T>& b_in, ldouble t, bool shortest = true) {
    slerp_reference r;
    r.a = cast<ldouble>(a_in);
    r.b = cast<ldouble>(b_in);
    if (shortest && dot(r.a, r.b) < 0) r.b = -r.b;
    const ldouble w = 2 * std::atan2(length(r.a - r.b), length(r.a + r.b));
    r.w = w;
    if (w == 0) {
        r.f1 = 1 - t;
        r.f2 = t;
    } else {
        r.f1 = std::sin((1 - t) * w) / std::sin(w);
        r.f2 = std::sin(t * w) / std::sin(w);
    }
    r.q = r.f1 * r.a + r.f2 * r.b;
    return r;
}

// Error estimate for rota's slerp kernel, per component i (first order in the unit roundoff u):
//   - the combination f1 a_i + f2 b_i rounds both products and the sum: 2u (|f1 a_i| + |f2 b_i|);
//   - each weight f = s S(s^2 W^2) (1 / S(W^2)) carries the rounding of two S values, a
//     reciprocal and two products; S = 1 + z P(z) with |z P(z)| / S <= 0.6 on the fitted range,
//     so each S is within (1 + 0.6 * 5) u = 4u (z = s^2 W^2 and the sum of P contribute about 5u
//     before the damping), and f within 4u + 4u + 3u = 11u;
//   - W^2's own error (chord, A polynomial: about 10u relative) moves f by
//     |d ln f / d W^2| <= 0.2 times it (S'/S <= 0.2 on the range), i.e. 2u W^2 <= 5u;
//   - inputs off unit length by delta move the result by about delta.
// Hence |q_i - q_ref,i| <= (2 + 11 + 5) u (|f1 a_i| + |f2 b_i|) + u + delta: about 13 eps in the
// worst component of the worst case; the measured maximum is 2.5 eps (docs/interpolation.md).
template <class T>
ldouble slerp_tolerance(const slerp_reference& r, ldouble component_a, ldouble component_b, ldouble drift) {
    return 18 * u<T> * (std::fabs(r.f1 * component_a) + std::fabs(r.f2 * component_b)) + u<T> + drift;
}
template <class T>
ldouble input_drift(const quat<T>& a, const quat<T>& b) {
    return std::fmax(std::fabs(length(cast<ldouble>(a)) - 1), std::fabs(length(cast<ldouble>(b)) - 1));
}

// Largest componentwise |q - r.q| / tolerance: <= 1 passes.
template <class T>
ldouble worst_ratio(const quat<T>& q, const slerp_reference& r, ldouble drift, ldouble scale = 1) {
    const quat<ldouble> e = cast<ldouble>(q) - r.q;
    const ldouble ea[4] = {e.x, e.y, e.z, e.w}, aa[4] = {r.a.x, r.a.y, r.a.z, r.a.w},
                  ba[4] = {r.b.x, r.b.y, r.b.z, r.b.w};
    ldouble worst = 0;
    for (int i = 0; i < 4; ++i)
        worst = std::fmax(worst, std::fabs(ea[i]) / (scale * slerp_tolerance<T>(r, aa[i], ba[i], drift)));
    return worst;
}
// A unit quaternion at rotation angle `angle` from q (about a random axis), with a random sign.
template <class T>
quat<T> near_quat(rng& g, const quat<T>& q, ldouble angle) {
    const vec3<ldouble> axis = g.unit_vec3<ldouble>();
    const quat<ldouble> r = quat<ldouble>::from_parts(std::sin(angle / 2) * axis, std::cos(angle / 2));
    const quat<ldouble> p = cast<ldouble>(q) * r;
    return cast<T>(g.uniform(0.0L, 1.0L) < 0.5L ? -p : p);
}

// The world angular velocity of a curve from its rotations: to_rotvec(q(t + h) q(t - h)^*) / 2h,
// computed in long double from values in T. Central difference: truncation h^2 |omega''| / 6,
// rounding (a few u in each quaternion) 4u / 2h.
template <class T, class F>
vec3<ldouble> angular_velocity_fd(F curve, ldouble t, ldouble h) {
    const quat<ldouble> a = cast<ldouble>(curve(static_cast<T>(t - h))),
                        b = cast<ldouble>(curve(static_cast<T>(t + h)));
    const quat<ldouble> d = b * conjugate(a);
    return to_rotvec(d) / (ld(static_cast<T>(t + h)) - ld(static_cast<T>(t - h)));  // the steps actually taken
}

}  // namespace rota_test::slerp_cases
