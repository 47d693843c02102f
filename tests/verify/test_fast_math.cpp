// SPDX-License-Identifier: MIT
// Built with -ffast-math (tests/verify/CMakeLists.txt): the documented NaN-in / NaN-out behaviour
// (docs/design.md, bad-input policy) where -ffinite-math-only lets the compiler assume that no value
// is NaN or infinite. rota's own tests of a value's class go through detail::is_nan and
// detail::is_finite, which read the bits (core/scalar.hpp), so these results hold; docs/design.md
// ("-ffast-math") lists what the flag still changes. The checks here read bits too: std::isnan may
// be folded to false under the flag.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <rota/rota.hpp>
#include <vector>

using namespace rota;

namespace {
// NaN by its bits (not by a comparison the flag may fold).
bool bits_nan(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7fffffffffffffffull) > 0x7ff0000000000000ull;
}
bool bits_nan(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7fffffffu) > 0x7f800000u;
}
template <class V>
bool all_nan(const V& v) {
    for (std::size_t i = 0; i < V::dimension; ++i)
        if (!bits_nan(v[i])) return false;
    return true;
}
template <class T>
bool all_nan(const quat<T>& q) {
    return bits_nan(q.x) && bits_nan(q.y) && bits_nan(q.z) && bits_nan(q.w);
}
template <class T>
bool all_nan(const mat3<T>& m) {
    return all_nan(m.col[0]) && all_nan(m.col[1]) && all_nan(m.col[2]);
}
template <class T>
bool all_nan(const mat4<T>& m) {
    return all_nan(m.col[0]) && all_nan(m.col[1]) && all_nan(m.col[2]) && all_nan(m.col[3]);
}
// A NaN the compiler cannot see as a constant.
template <class T>
T runtime_nan() {
    volatile T zero = T(0);
    return zero / zero;
}
template <class T>
T runtime_inf() {
    volatile T zero = T(0);
    return T(1) / zero;
}
}  // namespace

#ifndef __FAST_MATH__
#error "tests/verify/test_fast_math.cpp is built with -ffast-math"
#endif

static_assert(detail::is_nan(std::numeric_limits<double>::quiet_NaN()),
              "is_nan is constexpr and right under -ffast-math");
static_assert(!detail::is_finite(std::numeric_limits<float>::infinity()), "is_finite is constexpr and right");

TEST_CASE_TEMPLATE("-ffast-math: the class tests and the bad-input policy's NaN results", T, float, double) {
    const T nan = runtime_nan<T>(), inf = runtime_inf<T>();
    CHECK(detail::is_nan(nan));
    CHECK(!detail::is_finite(nan));
    CHECK(!detail::is_finite(inf));
    CHECK(!detail::is_nan(inf));
    CHECK(detail::is_finite(T(1)));
    CHECK(!is_finite(vec3<T>{T(1), nan, T(2)}));
    CHECK(!is_finite(mat3<T>::diagonal({T(1), T(1), inf})));

    // core
    CHECK(all_nan(normalize(vec3<T>{nan, T(1), T(2)})));
    CHECK(all_nan(normalize(quat<T>{inf, T(0), T(0), T(1)})));
    CHECK(all_nan(inverse(mat3<T>::diagonal({T(1), T(0), T(1)}))));
    CHECK(all_nan(inverse(mat4<T>::zero())));
    CHECK(all_nan(exp(quat<T>{T(0), T(0), T(0), nan})));
    CHECK(all_nan(log(quat<T>{T(1), inf, T(0), T(0)})));
    CHECK(all_nan(pow(quat<T>{T(0), T(0), T(0), T(1)}, nan)));
    CHECK(bits_nan(canonical(quat<T>{T(1), T(0), T(0), nan}).w));

    // rotation
    CHECK(all_nan(to_mat3(vec3<T>{nan, T(0), T(0)}, euler_order::intrinsic_zyx)));
    const euler_result<T> e = to_euler(mat3<T>::diagonal({nan, T(1), T(1)}), euler_order::extrinsic_xyz);
    CHECK(all_nan(e.angles));
    CHECK(!e.gimbal_lock);
    CHECK(all_nan(to_rotvec(quat<T>{nan, T(0), T(0), T(1)})));
    CHECK(all_nan(from_axis_angle(vec3<T>{nan, T(0), T(0)}, T(1))));
    CHECK(all_nan(rotation_between(vec3<T>{T(1), T(0), T(0)}, vec3<T>{T(0), T(1), T(0)}, vec3<T>{nan, T(0), T(0)},
                                   vec3<T>{T(0), T(0), T(1)})));

    // transform
    const polar_result<T> p = polar(mat3<T>::diagonal({T(1), nan, T(1)}));
    CHECK(all_nan(p.rotation));
    CHECK(bits_nan(p.sign));
    const svd_result<T> d = svd(mat3<T>::diagonal({inf, T(1), T(1)}));
    CHECK(all_nan(d.u));
    mat4<T> m = mat4<T>::identity();
    m(0, 3) = nan;
    const affine_parts<T> parts = decompose_affine(m);
    CHECK(!parts.valid);
    CHECK(all_nan(parts.scale));
    CHECK(all_nan(compose_affine(parts)));
    CHECK(all_nan(linear_part(trs_inverse(vec3<T>{}, quat<T>{}, vec3<T>{T(1), T(0), T(1)}))));

    // interpolate
    const quat<T> q1{}, q2 = rotation_x(T(1));
    CHECK(all_nan(slerp(q1, q2, nan)));
    // (slerp_fast's NaN t: not checked here; its branch-free clamp does not propagate NaN under
    // -ffast-math, see docs/design.md)
    CHECK(all_nan(slerp_no_flip(q1, quat<T>{nan, T(0), T(0), T(1)}, T(0.5))));
    const T times[] = {T(0), nan, T(2)};
    const quat<T> keys[] = {q1, q2, q1};
    const rotation_spline<T> s(times, keys, 3);
    CHECK(!s.valid());
    CHECK(all_nan(s(T(1))));
    const rotation_spline<T> ok(std::vector<T>{T(0), T(1), T(2)}.data(), keys, 3);
    CHECK(all_nan(ok(nan)));

    // view
    CHECK(all_nan(look_at(vec3<T>{nan, T(0), T(0)}, vec3<T>{}, vec3<T>{T(0), T(1), T(0)})));
    CHECK(all_nan(perspective(nan, T(1), T(0.1), T(10))));
    CHECK(all_nan(perspective(T(1), T(1), T(0.1), nan)));
    CHECK(all_nan(ortho(T(0), T(0), T(0), T(1), T(0), T(1))));
    CHECK(all_nan(project(vec3<T>{}, mat4<T>{}, mat4<T>{}, vec4<T>{T(0), T(0), nan, T(1)})));
    CHECK(all_nan(pixel_to_ndc(vec4<T>{T(0), T(0), T(0), T(1)}, vec2<T>{})));
    CHECK(all_nan(trackball_point(vec2<T>{nan, T(0)})));
    CHECK(all_nan(arcball_point(vec2<T>{T(0), T(0)}, inf)));
    CHECK(all_nan(constrain_to_axis(vec3<T>{nan, T(0), T(0)}, vec3<T>{T(0), T(0), T(1)})));

    // deform
    CHECK(all_nan(twist<T>{{T(0), nan}}.apply(vec3<T>{T(1), T(2), T(3)})));
    CHECK(all_nan(taper<T>{{T(1), T(1)}}.apply(vec3<T>{T(1), T(2), inf})));
    CHECK(all_nan(bend<T>{T(0.5)}.apply(vec3<T>{nan, T(2), T(3)})));
    CHECK(bits_nan(local_translate<T>{vec3<T>{}, vec3<T>{T(1), T(0), T(0)}, nan}.weight(vec3<T>{})));
    CHECK(bits_nan(fold_free_limit(falloff::gaussian, nan)));
}
