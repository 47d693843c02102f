// SPDX-License-Identifier: MIT
// tests/cuda/device_calls.hpp: every public function of rota's pure-math headers (core, rotation,
// transform, interpolate, view, deform, interact), called once or more in float and double from
// code that is both host and device code (ROTA_FUNC): one function per header group, each writing
// every scalar of every result, in order, to a sink. And a group of batch:: calls, host code only
// (batch:: is not device code under CUDA: docs/cuda.md), run by the two host programs.
//
// Compiled three ways: by nvcc for the device (test_device_calls.cu: __global__ kernels that run
// these bodies; nvcc -Werror all-warnings, so a host-only call or a constexpr host function reached
// from here fails the build), by nvcc's host pass (the same file's main runs the bodies on the CPU:
// rota as device code sees it, without SIMD paths) and by the ordinary C++ compiler
// (test_host_calls.cpp). test_host_calls compares the last two: bit for bit (the batch group, whose
// SIMD paths g++ builds and nvcc's host pass does not, within a few u).
// tests/cuda/check_coverage.cmake checks that every public function name of those headers is
// called here (ctest cuda.coverage).
//
// Inputs: a few dozen numbers in (-1, 1) read at run time (so that no compiler folds a call into a
// constant with its own rounding), turned into unit quaternions, rotations, invertible matrices and
// so on by make_inputs. The values are generic: no call sits on a branch threshold (gimbal lock,
// antiparallel vectors, singular matrices), so rounding differences cannot flip a result's branch.
#pragma once

#include <cstddef>
#include <cstdint>

#include <rota/batch.hpp>
#include <rota/rota.hpp>

namespace rota_cuda {

using namespace rota;

// ---- the sink: every scalar of every result, with the line of the call that wrote it --------------

template <class T>
struct sink {
    T* values;
    int* lines;
    std::size_t capacity;
    std::size_t count;
    std::size_t calls;

    ROTA_FUNC void put(T x, int line) noexcept {
        if (count < capacity) {
            values[count] = x;
            lines[count] = line;
        }
        ++count;
    }
};

template <class T>
ROTA_FUNC void record(sink<T>& s, T x, int line) noexcept {
    s.put(x, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, bool x, int line) noexcept {
    s.put(x ? T(1) : T(0), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, int x, int line) noexcept {
    s.put(T(x), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, std::size_t x, int line) noexcept {
    s.put(T(x), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, euler_order x, int line) noexcept {
    s.put(T(static_cast<int>(x)), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, handedness x, int line) noexcept {
    s.put(T(static_cast<int>(x)), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const vec2<T>& v, int line) noexcept {
    s.put(v.x, line), s.put(v.y, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const vec3<T>& v, int line) noexcept {
    s.put(v.x, line), s.put(v.y, line), s.put(v.z, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const vec4<T>& v, int line) noexcept {
    s.put(v.x, line), s.put(v.y, line), s.put(v.z, line), s.put(v.w, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const quat<T>& q, int line) noexcept {
    s.put(q.x, line), s.put(q.y, line), s.put(q.z, line), s.put(q.w, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const mat2<T>& m, int line) noexcept {
    for (const auto& c : m.col) record(s, c, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const mat3<T>& m, int line) noexcept {
    for (const auto& c : m.col) record(s, c, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const mat4<T>& m, int line) noexcept {
    for (const auto& c : m.col) record(s, c, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const dual_quat<T>& q, int line) noexcept {
    record(s, q.real, line), record(s, q.dual, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const axis_angle<T>& a, int line) noexcept {
    record(s, a.axis, line), record(s, a.angle, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const swing_twist_result<T>& r, int line) noexcept {
    record(s, r.swing, line), record(s, r.twist, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const euler_result<T>& r, int line) noexcept {
    record(s, r.angles, line), record(s, r.gimbal_lock, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const polar_result<T>& r, int line) noexcept {
    record(s, r.rotation, line), record(s, r.stretch, line), record(s, r.sign, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const svd_result<T>& r, int line) noexcept {
    record(s, r.u, line), record(s, r.singular_values, line), record(s, r.v, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const affine_parts<T>& p, int line) noexcept {
    record(s, p.translation, line), record(s, p.rotation, line), record(s, p.stretch_rotation, line);
    record(s, p.scale, line), record(s, p.sign, line), record(s, p.valid, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const rigid_fit<T>& f, int line) noexcept {
    record(s, f.rotation, line), record(s, f.translation, line), record(s, f.scale, line), record(s, f.rms, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const rigid_pose<T>& p, int line) noexcept {
    record(s, p.position, line), record(s, p.orientation, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const ray<T>& r, int line) noexcept {
    record(s, r.origin, line), record(s, r.direction, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const plane<T>& h, int line) noexcept {
    record(s, h.normal, line), record(s, h.d, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const view_frustum<T>& f, int line) noexcept {
    for (const auto& h : f.planes) record(s, h, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const deformed_point<T>& d, int line) noexcept {
    record(s, d.point, line), record(s, d.jacobian, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const linear_profile<T>& p, int line) noexcept {
    record(s, p.at_origin, line), record(s, p.slope, line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const local_translate<T>& d, int line) noexcept {
    record(s, d.center, line), record(s, d.translation, line), record(s, d.sigma, line);
    record(s, static_cast<int>(d.shape), line);
}
template <class T>
ROTA_FUNC void record(sink<T>& s, const drag_deformer<T>& d, int line) noexcept {
    record(s, d.center, line), record(s, d.radius, line), record(s, d.view, line), record(s, d.projection, line);
    record(s, d.viewport, line), record(s, d.pressed, line), record(s, d.fold_free, line);
}
template <class V, class T>
ROTA_FUNC void record(sink<T>& s, const checked<V>& c, int line) noexcept {
    record(s, c.value, line), record(s, c.degenerate, line);
}
template <class V, class T>
ROTA_FUNC void record(sink<T>& s, const hermite_tangents<V>& h, int line) noexcept {
    record(s, h.in, line), record(s, h.out, line);
}

// One call: its result, all of it, to the sink. Each call is a function of its own (a lambda kept
// out of line): nvcc's optimiser then works on a thousand small functions instead of one kernel
// body holding every call inlined, which takes it a third less time.
// clang-format off
#define ROTA_CALL(out, ...) \
    ([&]() __attribute__((noinline)) { record(out, (__VA_ARGS__), __LINE__); }(), ++(out).calls)
// clang-format on

// ---- inputs -----------------------------------------------------------------------------------------

constexpr std::size_t input_count = 64;

template <class T>
struct inputs {
    T s[8];            // scalars in (-1, 1)
    T t[3];            // interpolation parameters in (0.1, 0.9)
    vec2<T> p[3];      // points in (-1, 1)^2
    vec3<T> v[4];      // vectors in (-1, 1)^3
    vec3<T> n[3];      // unit vectors
    vec4<T> h;         // a 4-vector
    quat<T> q[4];      // unit quaternions, q[0] and q[1] less than 90 degrees apart
    quat<T> g;         // a general (not unit) quaternion
    mat2<T> m2;        // an invertible 2x2 matrix
    mat3<T> m3;        // an invertible 3x3 matrix with det > 0
    mat3<T> r;         // a rotation
    mat4<T> m4;        // an invertible 4x4 matrix
    mat4<T> affine;    // an affine transform with rotation, scale and translation
    mat4<T> view;      // a rigid view matrix (look_at)
    mat4<T> proj;      // a perspective projection
    vec4<T> viewport;  // (x, y, width, height) in pixels
};

template <class T>
ROTA_FUNC vec3<T> vec3_at(const T* in, std::size_t i) noexcept {
    return {in[i], in[i + 1], in[i + 2]};
}

template <class T>
ROTA_FUNC inputs<T> make_inputs(const T* in) noexcept {
    inputs<T> x{};
    for (std::size_t i = 0; i < 8; ++i) x.s[i] = in[i];
    for (std::size_t i = 0; i < 3; ++i) x.t[i] = T(0.5) + T(0.4) * in[8 + i];
    for (std::size_t i = 0; i < 3; ++i) x.p[i] = {in[11 + 2 * i], in[12 + 2 * i]};
    for (std::size_t i = 0; i < 4; ++i) x.v[i] = vec3_at(in, 17 + 3 * i);
    for (std::size_t i = 0; i < 3; ++i) x.n[i] = normalize(x.v[i] + vec3<T>{T(0.1), T(0.2), T(0.3)} * T(i + 1));
    x.h = {in[29], in[30], in[31], in[32]};
    for (std::size_t i = 0; i < 4; ++i)
        x.q[i] = normalize(quat<T>{in[33 + 3 * i] * T(0.5), in[34 + 3 * i] * T(0.5), in[35 + 3 * i] * T(0.5), T(1)});
    x.g = quat<T>{in[45], in[46], in[47], in[48] + T(2)};
    x.m2 = mat2<T>::from_rows({T(2) + in[49], in[50]}, {in[51], T(2) + in[52]});
    x.m3 = mat3<T>::from_rows({T(2) + in[53], in[54], in[55]}, {in[56], T(2) + in[57], in[58]},
                              {in[59], in[60], T(2) + in[61]});
    x.r = to_mat3(x.q[2]);
    x.m4 = to_mat4(x.m3, x.v[3]);
    x.m4.col[0].w = in[62] * T(0.25);
    x.m4.col[2].w = in[63] * T(0.25);
    x.affine = trs(x.v[3], x.q[3], vec3<T>{T(1.5), T(0.75), T(1.25)});
    x.view = look_at(vec3<T>{T(1), T(2), T(5)} + x.v[0] * T(0.1), x.v[1] * T(0.1), vec3<T>{T(0), T(1), T(0)});
    x.proj = perspective(T(1) + T(0.1) * in[0], T(1.5), T(0.1), T(100));
    x.viewport = {T(0), T(0), T(640), T(480)};
    return x;
}

// A random bit generator that device code can run (xorshift32: 2^32 values, a power of two).
struct device_bits {
    using result_type = std::uint32_t;
    std::uint32_t state;
    [[nodiscard]] static ROTA_FUNC constexpr result_type min() noexcept { return 0; }
    [[nodiscard]] static ROTA_FUNC constexpr result_type max() noexcept { return 0xffffffffu; }
    ROTA_FUNC result_type operator()() noexcept {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return state;
    }
};
// One whose range is not a power of two (minstd_rand's: 1 ... 2^31 - 2), for the other branch.
struct device_minstd {
    using result_type = std::uint32_t;
    std::uint64_t state;
    [[nodiscard]] static ROTA_FUNC constexpr result_type min() noexcept { return 1; }
    [[nodiscard]] static ROTA_FUNC constexpr result_type max() noexcept { return 2147483646u; }
    ROTA_FUNC result_type operator()() noexcept {
        state = state * 48271u % 2147483647u;
        return static_cast<result_type>(state);
    }
};

// Profiles from callables (make_profile), as device code writes them.
template <class T>
struct square_profile {
    ROTA_FUNC T operator()(T s) const noexcept { return T(0.5) * s * s; }
};
template <class T>
struct square_profile_derivative {
    ROTA_FUNC T operator()(T s) const noexcept { return s; }
};

// ---- core: scalar.hpp, vec.hpp, mat.hpp, mat2.hpp, quat.hpp -------------------------------------------

template <class T>
ROTA_FUNC void calls_core(const inputs<T>& x, sink<T>& out) noexcept {
    const T a = x.s[0], b = x.s[1];
    const vec2<T> p = x.p[0], p1 = x.p[1];
    const vec3<T> u = x.v[0], v = x.v[1];
    const vec4<T> h = x.h, k = to_vec4(x.v[2], x.s[2]);
    const quat<T> q = x.q[0], r = x.q[1], g = x.g;
    const mat2<T> m2 = x.m2;
    const mat3<T> m3 = x.m3;
    const mat4<T> m4 = x.m4;
    // scalar.hpp
    ROTA_CALL(out, radians(a * T(180)));
    ROTA_CALL(out, degrees(a));
    ROTA_CALL(out, square(a));
    ROTA_CALL(out, clamp(a, T(-0.5), T(0.5)));
    ROTA_CALL(out, safe_acos(a));
    ROTA_CALL(out, safe_asin(b));
    ROTA_CALL(out, safe_sqrt(a));
    ROTA_CALL(out, sinc(a * T(3)));
    ROTA_CALL(out, sinc(a * T(1e-5)));
    ROTA_CALL(out, wrap_angle(a * T(20)));
    ROTA_CALL(out, pi<T> + half_pi<T> + two_pi<T> + sqrt2<T> + inv_sqrt2<T> + epsilon<T>);
    // vec.hpp: members, the vector-space and component-wise algebra, the helpers
    {
        vec2<T> p2 = p;
        vec3<T> u2 = u;
        vec4<T> h2 = h;
        p2[1] = a, u2[2] = b, h2[3] = a;
        ROTA_CALL(out, p2[0] + p2[1] + u2[0] + u2[2] + h2[1] + h2[3]);
        const vec2<T>& cp = p2;
        const vec3<T>& cu = u2;
        const vec4<T>& ch = h2;
        ROTA_CALL(out, cp[1] + cu[2] + ch[3]);
    }
    ROTA_CALL(out, u + v);
    ROTA_CALL(out, u - v);
    ROTA_CALL(out, -u);
    ROTA_CALL(out, u * a);
    ROTA_CALL(out, a * u);
    ROTA_CALL(out, u / T(3));
    ROTA_CALL(out, h + k);
    ROTA_CALL(out, p - p1);
    {
        vec3<T> w = u;
        w += v;
        w -= u * T(0.5);
        w *= T(3);
        w /= T(7);
        ROTA_CALL(out, w);
        w *= v;
        w /= vec3<T>{T(2), T(4), T(8)};
        ROTA_CALL(out, w);
    }
    ROTA_CALL(out, u == v);
    ROTA_CALL(out, u != v);
    ROTA_CALL(out, approx_equal(u, v, T(0.5)));
    ROTA_CALL(out, is_finite(u));
    ROTA_CALL(out, dot(u, v));
    ROTA_CALL(out, dot(h, k));
    ROTA_CALL(out, cast<float>(u) == vec3<float>{float(u.x), float(u.y), float(u.z)});
    ROTA_CALL(out, cast<double>(h).w == double(h.w));
    ROTA_CALL(out, lerp(u, v, x.t[0]));
    ROTA_CALL(out, u * v);
    ROTA_CALL(out, u / (v + vec3<T>{T(3), T(3), T(3)}));
    ROTA_CALL(out, abs(u));
    ROTA_CALL(out, min(u, v));
    ROTA_CALL(out, max(u, v));
    ROTA_CALL(out, length_squared(u));
    ROTA_CALL(out, length(u));
    ROTA_CALL(out, length(h));
    ROTA_CALL(out, distance(u, v));
    ROTA_CALL(out, distance(p, p1));
    ROTA_CALL(out, normalize(u));
    ROTA_CALL(out, normalize(u * T(1e-30)));
    ROTA_CALL(out, normalize(vec3<T>{}));
    ROTA_CALL(out, cross(u, v));
    ROTA_CALL(out, cross(p, p1));
    ROTA_CALL(out, any_perpendicular(u));
    ROTA_CALL(out, xy(u));
    ROTA_CALL(out, xyz(h));
    ROTA_CALL(out, to_vec4(u, a));
    // mat.hpp
    {
        mat3<T> w = m3;
        w(0, 2) = a;
        mat4<T> w4 = m4;
        w4(3, 1) = b;
        mat2<T> w2 = m2;
        w2(1, 0) = a;
        const mat3<T>& cw = w;
        const mat4<T>& cw4 = w4;
        const mat2<T>& cw2 = w2;
        ROTA_CALL(out, cw(0, 2) + cw4(3, 1) + cw2(1, 0) + w(1, 1) + w4(2, 2) + w2(0, 0));
    }
    ROTA_CALL(out, mat3<T>::identity());
    ROTA_CALL(out, mat3<T>::zero());
    ROTA_CALL(out, mat3<T>::diagonal(u));
    ROTA_CALL(out, mat3<T>::from_cols(u, v, x.v[2]));
    ROTA_CALL(out, mat3<T>::from_rows(u, v, x.v[2]));
    ROTA_CALL(out, mat4<T>::identity());
    ROTA_CALL(out, mat4<T>::zero());
    ROTA_CALL(out, mat4<T>::diagonal(h));
    ROTA_CALL(out, mat4<T>::from_cols(h, k, h * T(2), k * T(3)));
    ROTA_CALL(out, mat4<T>::from_rows(h, k, h * T(2), k * T(3)));
    ROTA_CALL(out, m3 + x.r);
    ROTA_CALL(out, m3 - x.r);
    ROTA_CALL(out, -m4);
    ROTA_CALL(out, m3 * a);
    ROTA_CALL(out, a * m4);
    ROTA_CALL(out, m4 / T(3));
    ROTA_CALL(out, m3 * u);
    ROTA_CALL(out, m4 * h);
    ROTA_CALL(out, m3 * x.r);
    ROTA_CALL(out, m4 * x.affine);
    {
        mat3<T> w = m3;
        w += x.r;
        w -= m3 * T(0.5);
        w *= T(3);
        w *= x.r;
        ROTA_CALL(out, w);
        mat4<T> w4 = m4;
        w4 += x.affine;
        w4 -= m4;
        w4 *= T(2);
        w4 *= x.affine;
        ROTA_CALL(out, w4);
    }
    ROTA_CALL(out, m3 == x.r);
    ROTA_CALL(out, m3 != x.r);
    ROTA_CALL(out, approx_equal(m3, x.r, T(3)));
    ROTA_CALL(out, is_finite(m4));
    ROTA_CALL(out, cast<double>(m3)(1, 2) == double(m3(1, 2)));
    ROTA_CALL(out, row(m4, 2));
    ROTA_CALL(out, transpose(m3));
    ROTA_CALL(out, transpose(m4));
    ROTA_CALL(out, trace(m3));
    ROTA_CALL(out, frobenius_norm(m4));
    ROTA_CALL(out, lerp(m3, x.r, x.t[1]));
    ROTA_CALL(out, determinant(m3));
    ROTA_CALL(out, cofactor(m3));
    ROTA_CALL(out, adjugate(m3));
    ROTA_CALL(out, inverse(m3));
    ROTA_CALL(out, outer(u, v));
    ROTA_CALL(out, determinant(m4));
    ROTA_CALL(out, inverse(m4));
    ROTA_CALL(out, linear_part(m4));
    ROTA_CALL(out, translation_part(m4));
    ROTA_CALL(out, to_mat4(m3, u));
    ROTA_CALL(out, transform_point(x.affine, u));
    ROTA_CALL(out, transform_vector(x.affine, u));
    ROTA_CALL(out, affine_inverse(x.affine));
    ROTA_CALL(out, is_rotation(x.r));
    ROTA_CALL(out, is_rotation(m3, T(0.1)));
    ROTA_CALL(out, rigid_inverse(x.view));
    // mat2.hpp
    ROTA_CALL(out, mat2<T>::identity());
    ROTA_CALL(out, mat2<T>::zero());
    ROTA_CALL(out, mat2<T>::diagonal(p));
    ROTA_CALL(out, mat2<T>::from_cols(p, p1));
    ROTA_CALL(out, mat2<T>::from_rows(p, p1));
    ROTA_CALL(out, m2 * p);
    ROTA_CALL(out, m2 * mat2<T>::from_rows(p, p1) + m2 - m2 * T(0.5));
    ROTA_CALL(out, determinant(m2));
    ROTA_CALL(out, adjugate(m2));
    ROTA_CALL(out, inverse(m2));
    ROTA_CALL(out, outer(p, p1));
    ROTA_CALL(out, transpose(m2));
    ROTA_CALL(out, to_mat3(m2, p));
    ROTA_CALL(out, linear_part(to_mat3(m2, p)));
    ROTA_CALL(out, translation_part(to_mat3(m2, p)));
    ROTA_CALL(out, transform_point(to_mat3(m2, p), p1));
    ROTA_CALL(out, transform_vector(to_mat3(m2, p), p1));
    // quat.hpp
    ROTA_CALL(out, quat<T>::identity());
    ROTA_CALL(out, quat<T>::from_wxyz(a, b, x.s[2], x.s[3]));
    ROTA_CALL(out, quat<T>::from_parts(u, a));
    ROTA_CALL(out, vector_part(q));
    ROTA_CALL(out, pure_quat(u));
    ROTA_CALL(out, q * r);
    {
        quat<T> w = q;
        w *= r;
        w += g;
        w -= r;
        w *= T(0.5);
        w /= T(3);
        ROTA_CALL(out, w);
    }
    ROTA_CALL(out, q + r - g * T(0.5) + T(2) * q / T(3));
    ROTA_CALL(out, -q);
    ROTA_CALL(out, q == r);
    ROTA_CALL(out, q != r);
    ROTA_CALL(out, approx_equal(q, r, T(0.1)));
    ROTA_CALL(out, is_finite(g));
    ROTA_CALL(out, dot(q, r));
    ROTA_CALL(out, lerp(q, r, x.t[0]));
    ROTA_CALL(out, length(g));
    ROTA_CALL(out, length_squared(g));
    ROTA_CALL(out, normalize(g));
    ROTA_CALL(out, cast<double>(q).w == double(q.w));
    ROTA_CALL(out, conjugate(g));
    ROTA_CALL(out, inverse(g));
    ROTA_CALL(out, inverse(quat<T>{0, 0, 0, 0}));
    ROTA_CALL(out, canonical(-q));
    ROTA_CALL(out, rotate(q, u));
    ROTA_CALL(out, angle(q));
    ROTA_CALL(out, axis(q));
    ROTA_CALL(out, angle_between(q, r));
    ROTA_CALL(out, exp(g));
    ROTA_CALL(out, exp(pure_quat(u * T(1e-6))));
    ROTA_CALL(out, log(g));
    ROTA_CALL(out, log(q));
    ROTA_CALL(out, log(quat<T>{0, 0, 0, 0}));
    ROTA_CALL(out, pow(q, x.t[1]));
    ROTA_CALL(out, pow(g, a * T(3)));
}

// ---- rotation: matrix, axis_angle, euler, euler_continuity, so3, kinematics, random, joint_limits,
// rotation2d ----------------------------------------------------------------------------------------

template <class T>
ROTA_FUNC void calls_rotation(const inputs<T>& x, sink<T>& out) noexcept {
    const T a = x.s[0];
    const vec3<T> u = x.v[0], n = x.n[0], n1 = x.n[1];
    const quat<T> q = x.q[0], r = x.q[1];
    const mat3<T> rm = x.r;
    // matrix.hpp
    ROTA_CALL(out, rotation_x(a));
    ROTA_CALL(out, rotation_y(a));
    ROTA_CALL(out, rotation_z(a));
    ROTA_CALL(out, to_mat3(q));
    ROTA_CALL(out, to_mat3(x.g));
    ROTA_CALL(out, to_mat3_unit(q));
    ROTA_CALL(out, to_mat4_unit(q, u));
    ROTA_CALL(out, to_mat4(q));
    ROTA_CALL(out, to_mat4(q, u));
    ROTA_CALL(out, to_quat(rm));
    ROTA_CALL(out, to_quat(to_mat3(r)));
    ROTA_CALL(out, angle_between(rm, to_mat3(r)));
    // axis_angle.hpp
    ROTA_CALL(out, from_axis_angle(n, a));
    ROTA_CALL(out, to_quat(axis_angle<T>{n, a}));
    ROTA_CALL(out, to_mat3(n, a));
    ROTA_CALL(out, to_mat3(axis_angle<T>{n1, a}));
    ROTA_CALL(out, rotate(n, a, u));
    ROTA_CALL(out, to_axis_angle(q));
    ROTA_CALL(out, to_axis_angle(rm));
    ROTA_CALL(out, rotation_between(u, x.v[1]));
    ROTA_CALL(out, rotation_between(n, -n));
    ROTA_CALL(out, rotation_between(n, n1, x.n[2], u));
    ROTA_CALL(out, look_rotation(n));
    ROTA_CALL(out, look_rotation(n, n1));
    ROTA_CALL(out, swing_twist(q, n));
    // euler.hpp (make_euler_order, to_string and parse_euler_order are host-only: std::optional and
    // std::string_view have no device code; docs/cuda.md)
    for (int i = 0; i < 24; ++i) {
        const euler_order order = static_cast<euler_order>(i);
        ROTA_CALL(out, is_intrinsic(order));
        ROTA_CALL(out, is_proper_euler(order));
        ROTA_CALL(out, is_tait_bryan(order));
        ROTA_CALL(out, euler_axis(order, 0) * 9 + euler_axis(order, 1) * 3 + euler_axis(order, 2));
        ROTA_CALL(out, reversed_order(order));
        const vec3<T> angles{a, x.s[1], x.s[2]};
        ROTA_CALL(out, to_mat3(angles, order));
        ROTA_CALL(out, to_quat(angles, order));
        ROTA_CALL(out, to_euler(rm, order));
        ROTA_CALL(out, to_euler(rm, order, T(1e-3)));
        ROTA_CALL(out, to_euler(q, order));
        ROTA_CALL(out, to_euler(q, order, T(1e-3)));
        // euler_continuity.hpp
        ROTA_CALL(out, make_compatible(angles, angles + vec3<T>{T(6), T(-6), T(6)}, order));
        ROTA_CALL(out, to_euler(rm, order, angles * T(3)));
        ROTA_CALL(out, to_euler(q, order, angles * T(3)));
        if (is_tait_bryan(order)) {
            ROTA_CALL(out, to_per_axis_angles(angles, order));
            ROTA_CALL(out, from_per_axis_angles(angles, order));
        }
    }
    ROTA_CALL(out, euler_lock_tolerance<T>);
    {
        const vec3<T> angles[3] = {x.v[0] * T(3), x.v[1] * T(3), x.v[2] * T(3)};
        const quat<T> rotations[3] = {x.q[0], x.q[1], x.q[2]};
        vec3<T> filtered[3];
        euler_filter(angles, 3, euler_order::intrinsic_zyx, filtered);
        for (const auto& f : filtered) ROTA_CALL(out, f);
        euler_filter(rotations, 3, euler_order::extrinsic_xyz, filtered);
        for (const auto& f : filtered) ROTA_CALL(out, f);
    }
    // so3.hpp
    ROTA_CALL(out, hat(u));
    ROTA_CALL(out, vee(hat(u)));
    ROTA_CALL(out, from_rotvec(u));
    ROTA_CALL(out, from_rotvec(u * T(1e-9)));
    ROTA_CALL(out, to_rotvec(q));
    ROTA_CALL(out, to_rotvec(rm));
    ROTA_CALL(out, right_jacobian(u));
    ROTA_CALL(out, right_jacobian_inverse(u));
    ROTA_CALL(out, left_jacobian(u));
    ROTA_CALL(out, left_jacobian_inverse(u * T(0.01)));
    // kinematics.hpp
    ROTA_CALL(out, angular_velocity(q, r, T(0.5)));
    ROTA_CALL(out, angular_velocity(q, r, T(0.5), velocity_frame::body));
    ROTA_CALL(out, angular_velocity(rm, to_mat3(r), T(0.5)));
    ROTA_CALL(out, angular_velocity(rm, to_mat3(r), T(0.5), velocity_frame::body));
    ROTA_CALL(out, derivative(q, u));
    ROTA_CALL(out, derivative(q, u, velocity_frame::body));
    ROTA_CALL(out, integrate(q, u, T(0.1)));
    ROTA_CALL(out, integrate(q, u, T(0.1), velocity_frame::body));
    // random.hpp
    {
        device_bits bits{0x9e3779b9u};
        ROTA_CALL(out, random_rotation<T>(bits));
        ROTA_CALL(out, random_unit_vector<T>(bits));
        device_minstd minstd{12345u};
        ROTA_CALL(out, random_rotation<T>(minstd));
        ROTA_CALL(out, random_unit_vector<T>(minstd));
    }
    // joint_limits.hpp
    ROTA_CALL(out, twist_angle(q, n));
    ROTA_CALL(out, swing_angle(q, n));
    ROTA_CALL(out, clamp_twist(q, n, T(-0.05), T(0.05)));
    ROTA_CALL(out, clamp_swing(q, n, T(0.1)));
    ROTA_CALL(out, clamp_swing(q, n, any_perpendicular(n), T(0.1), T(0.05)));
    // rotation2d.hpp
    ROTA_CALL(out, to_mat2(a));
    ROTA_CALL(out, angle(x.m2));
    ROTA_CALL(out, orthonormalize(x.m2));
    ROTA_CALL(out, rotate(a, x.p[0]));
    ROTA_CALL(out, is_rotation(to_mat2(a)));
    ROTA_CALL(out, is_rotation(x.m2, T(0.1)));
    ROTA_CALL(out, angle_between(to_mat2(a), to_mat2(x.s[1])));
}

// ---- transform: affine, polar, dual_quat, fit, basis ----------------------------------------------------

template <class T>
ROTA_FUNC void calls_transform(const inputs<T>& x, sink<T>& out) noexcept {
    const T a = x.s[0];
    const vec3<T> u = x.v[0], s{T(1.5), T(0.75), T(1.25)};
    const quat<T> q = x.q[0], r = x.q[1];
    const mat3<T> rm = x.r, m3 = x.m3;
    // affine.hpp
    ROTA_CALL(out, translation(u));
    ROTA_CALL(out, scaling(s));
    ROTA_CALL(out, scaling(a));
    ROTA_CALL(out, trs(u, rm, s));
    ROTA_CALL(out, trs(u, q, s));
    ROTA_CALL(out, trs(u, q, a));
    ROTA_CALL(out, trs_unit(u, q, s));
    ROTA_CALL(out, trs_unit(u, q, a));
    ROTA_CALL(out, trs_inverse(u, rm, s));
    ROTA_CALL(out, trs_inverse(u, q, s));
    ROTA_CALL(out, rotation_about(rm, u));
    ROTA_CALL(out, rotation_about(q, u));
    ROTA_CALL(out, transform_normal(m3, x.n[0]));
    ROTA_CALL(out, transform_normal(x.affine, x.n[0]));
    {
        const vec3<T> points[4] = {x.v[0], x.v[1], x.v[2], x.v[3]};
        vec3<T> moved[4];
        ROTA_CALL(out, barycenter(points, 4));
        transform_points(x.affine, points, moved, 4);
        for (const auto& p : moved) ROTA_CALL(out, p);
    }
    ROTA_CALL(out, decompose_affine(x.affine));
    ROTA_CALL(out, decompose_affine(x.m4 * x.affine));
    ROTA_CALL(out, compose_affine(decompose_affine(x.affine)));
    // polar.hpp
    ROTA_CALL(out, svd(m3));
    ROTA_CALL(out, polar(m3));
    ROTA_CALL(out, polar(-m3));
    ROTA_CALL(out, polar(m3, polar_method::newton));
    ROTA_CALL(out, polar(m3, polar_method::svd));
    ROTA_CALL(out, polar(m3, polar_method::unscaled_newton));
    ROTA_CALL(out, polar(outer(u, x.v[1])));
    ROTA_CALL(out, orthonormalize(m3));
    ROTA_CALL(out, orthonormalize(m3, orthonormalize_method::gram_schmidt));
    // dual_quat.hpp
    const dual_quat<T> d = to_dual_quat(q, u), e = to_dual_quat(r, x.v[1]);
    ROTA_CALL(out, dual_quat<T>::identity());
    ROTA_CALL(out, d);
    ROTA_CALL(out, to_dual_quat(q));
    ROTA_CALL(out, to_dual_quat(to_mat4(q, u)));
    ROTA_CALL(out, rotation_part(d));
    ROTA_CALL(out, translation_part(d));
    ROTA_CALL(out, to_mat4(d));
    ROTA_CALL(out, d * e);
    ROTA_CALL(out, d + e);
    ROTA_CALL(out, d - e);
    ROTA_CALL(out, -d);
    ROTA_CALL(out, d * a);
    ROTA_CALL(out, a * d);
    ROTA_CALL(out, d == e);
    ROTA_CALL(out, d != e);
    ROTA_CALL(out, approx_equal(d, e, T(0.5)));
    ROTA_CALL(out, is_finite(d));
    ROTA_CALL(out, conjugate(d));
    ROTA_CALL(out, dual_conjugate(d));
    ROTA_CALL(out, combined_conjugate(d));
    ROTA_CALL(out, inverse(d));
    ROTA_CALL(out, normalize(d * T(3)));
    ROTA_CALL(out, transform_point(d, x.v[2]));
    ROTA_CALL(out, transform_vector(d, x.v[2]));
    ROTA_CALL(out, sclerp(d, e, x.t[0]));
    ROTA_CALL(out, dlb(d, e, x.t[1]));
    {
        const dual_quat<T> blend[3] = {d, e, to_dual_quat(x.q[2], x.v[2])};
        const T weights[3] = {T(0.5), T(0.3), T(0.2)};
        ROTA_CALL(out, dlb(blend, weights, 3));
    }
    // fit.hpp
    {
        const vec3<T> src[4] = {x.v[0], x.v[1], x.v[2], x.v[3]};
        vec3<T> dst[4];
        for (std::size_t i = 0; i < 4; ++i) dst[i] = rotate(q, src[i]) * T(1.5) + u;
        const T w[4] = {T(1), T(2), T(0.5), T(1)};
        ROTA_CALL(out, align_vectors(src, dst, w, 4));
        ROTA_CALL(out, align_vectors(src, dst, static_cast<const T*>(nullptr), 4));
        ROTA_CALL(out, align_vectors_checked(src, dst, w, 4));
        ROTA_CALL(out, umeyama(src, dst, 4));
        ROTA_CALL(out, umeyama(src, dst, 4, true));
        ROTA_CALL(out, umeyama_checked(src, dst, 4, true));
    }
    // basis.hpp: the presets as device code reads them, and a system of the caller's
    const coordinate_system custom{signed_axis::pos_y, signed_axis::neg_x, signed_axis::pos_z, 0.5};
    using namespace coordinate_systems;
    ROTA_CALL(out, is_valid(gltf) && is_valid(unity) && is_valid(unreal) && is_valid(blender) && is_valid(ros));
    ROTA_CALL(out, is_valid(custom));
    ROTA_CALL(out, handedness_of(unity));
    ROTA_CALL(out, handedness_of(custom));
    ROTA_CALL(out, change_of_basis<T>(blender, gltf));
    ROTA_CALL(out, change_of_basis<T>(ros, unreal));
    ROTA_CALL(out, unit_scale<T>(unreal, ros));
    ROTA_CALL(out, convert_rotation(change_of_basis<T>(blender, unity), q));
    ROTA_CALL(out, convert_rotation(change_of_basis<T>(blender, unity), rm));
    ROTA_CALL(out, convert_transform(change_of_basis<T>(ros, custom), x.affine, T(2)));
    ROTA_CALL(out, convert_transform(change_of_basis<T>(ros, custom), x.affine));
    ROTA_CALL(out, convert_point(u, unreal, gltf));
    ROTA_CALL(out, convert_direction(u, unreal, gltf));
    ROTA_CALL(out, convert_rotation(q, ros, unity));
    ROTA_CALL(out, convert_rotation(rm, ros, unity));
    ROTA_CALL(out, convert_transform(x.affine, unreal, custom));
}

// ---- interpolate: rotation, rigid, direction, track (spline.hpp's rotation_spline allocates with
// std::vector: host-only, docs/cuda.md) ---------------------------------------------------------------

template <class T>
ROTA_FUNC void calls_interpolate(const inputs<T>& x, sink<T>& out) noexcept {
    const T t = x.t[0];
    const quat<T> q = x.q[0], r = x.q[1], q2 = x.q[2], q3 = x.q[3];
    // rotation.hpp
    ROTA_CALL(out, nlerp(q, r, t));
    ROTA_CALL(out, slerp(q, r, t));
    ROTA_CALL(out, slerp(q, -r, t));
    ROTA_CALL(out, slerp(q, r, T(0)));
    ROTA_CALL(out, slerp(q, r, T(1)));
    ROTA_CALL(out, slerp(q, r, T(1.25)));
    ROTA_CALL(out, slerp(q, q, t));
    ROTA_CALL(out, slerp_fast(q, r, t));
    ROTA_CALL(out, slerp_fast(q, -r, t));
    ROTA_CALL(out, slerp_no_flip(q, -r, t));
    {
        const quat<T> keys[4] = {q, r, q2, q3};
        const T weights[4] = {T(1), T(2), T(0.5), T(0.25)};
        ROTA_CALL(out, mean(keys, weights, 4));
        ROTA_CALL(out, mean(keys, 4));
    }
    ROTA_CALL(out, squad_control(q, r, q2));
    ROTA_CALL(out, squad(q, r, squad_control(q3, q, r), squad_control(q, r, q2), t));
    // rigid.hpp
    const rigid_pose<T> pa{x.v[0], q}, pb{x.v[1], r};
    ROTA_CALL(out, to_mat4(pa));
    ROTA_CALL(out, interpolate_rigid(x.v[0], q, x.v[1], r, t));
    ROTA_CALL(out, interpolate_rigid(pa, pb, t));
    ROTA_CALL(out, interpolate_affine(x.affine, x.m4, t));
    ROTA_CALL(out, interpolate_affine(x.affine, trs(x.v[1], r, T(2)), t));
    // direction.hpp
    ROTA_CALL(out, slerp(x.n[0], x.n[1], t));
    ROTA_CALL(out, slerp(x.n[0], -x.n[0], t));
    ROTA_CALL(out, rotate_towards(x.n[0], x.n[1], T(0.1)));
    ROTA_CALL(out, rotate_towards(x.n[0], x.n[1], T(10)));
    ROTA_CALL(out, rotate_towards(q, r, T(0.1)));
    ROTA_CALL(out, rotate_towards(q, r, T(10)));
    // track.hpp: caller-owned arrays, no allocation
    {
        const T times[4] = {T(0), T(0.5), T(1.25), T(2)};
        const T scalars[4] = {x.s[0], x.s[1], x.s[2], x.s[3]};
        const vec3<T> vectors[4] = {x.v[0], x.v[1], x.v[2], x.v[3]};
        const quat<T> rotations[4] = {q, r, q2, q3};
        const tcb_parameters<T> tcb{T(0.25), T(-0.5), T(0.125)};
        vec3<T> vector_keys[12];
        quat<T> rotation_keys[12];
        T scalar_keys[12];
        cubic_spline_keys(times, vectors, 4, vector_keys);
        cubic_spline_keys(times, rotations, 4, rotation_keys, tcb);
        cubic_spline_keys(times, scalars, 4, scalar_keys);
        for (const auto& k : vector_keys) ROTA_CALL(out, k);
        for (const auto& k : rotation_keys) ROTA_CALL(out, k);
        for (const auto& k : scalar_keys) ROTA_CALL(out, k);
        for (std::size_t k = 0; k < 4; ++k) {
            ROTA_CALL(out, kochanek_bartels_tangents(times, vectors, 4, k, tcb));
            ROTA_CALL(out, kochanek_bartels_tangents(times, rotations, 4, k, tcb));
            ROTA_CALL(out, kochanek_bartels_tangents(times, scalars, 4, k));
            ROTA_CALL(out, catmull_rom_tangents(times, vectors, 4, k));
            ROTA_CALL(out, catmull_rom_tangents(times, rotations, 4, k));
        }
        const track<vec3<T>> step{times, vectors, 4, track_interpolation::step};
        const track<vec3<T>> linear{times, vectors, 4, track_interpolation::linear};
        const track<vec3<T>> cubic{times, vector_keys, 4, track_interpolation::cubic_spline};
        const track<quat<T>> rotation_linear{times, rotations, 4, track_interpolation::linear};
        const track<quat<T>> rotation_cubic{times, rotation_keys, 4, track_interpolation::cubic_spline};
        const track<T> scalar_cubic{times, scalar_keys, 4, track_interpolation::cubic_spline};
        const T samples[5] = {T(-1), T(0.3), T(0.5), T(1.7), T(5)};
        for (const T at : samples) {
            ROTA_CALL(out, sample(step, at));
            ROTA_CALL(out, sample(linear, at));
            ROTA_CALL(out, sample(cubic, at));
            ROTA_CALL(out, sample(rotation_linear, at));
            ROTA_CALL(out, sample(rotation_cubic, at));
            ROTA_CALL(out, sample(scalar_cubic, at));
        }
    }
}

// ---- view: camera, projection, picking, trackball, frustum ----------------------------------------------

template <class T>
ROTA_FUNC void calls_view(const inputs<T>& x, sink<T>& out) noexcept {
    const vec3<T> eye{T(1), T(2), T(5)}, center = x.v[0] * T(0.1), up{T(0), T(1), T(0)};
    const mat4<T> view = x.view, proj = x.proj;
    const vec4<T> vp = x.viewport;
    const T fovy = T(1), aspect = T(1.5), zn = T(0.1), zf = T(100);
    // camera.hpp
    ROTA_CALL(out, look_at(eye, center, up));
    ROTA_CALL(out, look_at(eye, eye + up, up));
    ROTA_CALL(out, look_at_checked(eye, center, up));
    ROTA_CALL(out, look_at_checked(eye, eye + up, up));
    ROTA_CALL(out, look_at(eye, center, up, handedness::left));
    ROTA_CALL(out, look_at_checked(eye, center, up, handedness::left));
    ROTA_CALL(out, camera_to_world(view));
    ROTA_CALL(out, camera_position(view));
    ROTA_CALL(out, camera_right(view));
    ROTA_CALL(out, camera_up(view));
    ROTA_CALL(out, camera_back(view));
    ROTA_CALL(out, camera_forward(view));
    // projection.hpp
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf));
    ROTA_CALL(out, perspective(fovy, aspect, zn, detail::infinity<T>));
    ROTA_CALL(out, perspective(T(4), aspect, zn, zf));
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf, clip_depth::zero_to_one));
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf, clip_depth::one_to_zero));
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf, clip_depth::minus_one_to_one, handedness::left));
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf, clip_depth::zero_to_one, handedness::left));
    ROTA_CALL(out, perspective(fovy, aspect, zn, zf, clip_depth::one_to_zero, handedness::left));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn, clip_depth::zero_to_one));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn, clip_depth::one_to_zero));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn, clip_depth::minus_one_to_one, handedness::left));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn, clip_depth::zero_to_one, handedness::left));
    ROTA_CALL(out, infinite_perspective(fovy, aspect, zn, clip_depth::one_to_zero, handedness::left));
    const T l = T(-0.2), r = T(0.3), b = T(-0.1), t = T(0.25);
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf));
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf, clip_depth::zero_to_one));
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf, clip_depth::one_to_zero));
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf, clip_depth::minus_one_to_one, handedness::left));
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf, clip_depth::zero_to_one, handedness::left));
    ROTA_CALL(out, frustum(l, r, b, t, zn, zf, clip_depth::one_to_zero, handedness::left));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf));
    ROTA_CALL(out, ortho(l, r, b, t));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf, clip_depth::zero_to_one));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf, clip_depth::one_to_zero));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf, clip_depth::minus_one_to_one, handedness::left));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf, clip_depth::zero_to_one, handedness::left));
    ROTA_CALL(out, ortho(l, r, b, t, zn, zf, clip_depth::one_to_zero, handedness::left));
    ROTA_CALL(out, flip_clip_y(proj));
    // picking.hpp
    const vec3<T> obj = x.v[1];
    const vec3<T> win = project(obj, view, proj, vp);
    ROTA_CALL(out, win);
    ROTA_CALL(out, project(obj, view, perspective(fovy, aspect, zn, zf, clip_depth::zero_to_one), vp,
                           clip_depth::zero_to_one));
    ROTA_CALL(out, unproject(win, view, proj, vp));
    ROTA_CALL(out, unproject(win, view, perspective(fovy, aspect, zn, zf, clip_depth::zero_to_one), vp,
                             clip_depth::zero_to_one));
    ROTA_CALL(out, unproject(win, view, proj, vec4<T>{}));
    ROTA_CALL(out, pixel_to_ndc(vp, vec2<T>{T(100), T(200)}));
    ROTA_CALL(out, ndc_to_pixel(vp, x.p[0]));
    ROTA_CALL(out, screen_ray(view, proj, vp, vec2<T>{T(100), T(200)}));
    ROTA_CALL(out, screen_ray(view, ortho(l, r, b, t, zn, zf), vp, vec2<T>{T(100), T(200)}));
    ROTA_CALL(out, screen_ray(look_at(eye, center, up, handedness::left),
                              perspective(fovy, aspect, zn, zf, clip_depth::minus_one_to_one, handedness::left), vp,
                              vec2<T>{T(300), T(20)}, handedness::left));
    ROTA_CALL(out, drag_to_world(view, proj, vp, obj, vec2<T>{T(100), T(200)}, vec2<T>{T(110), T(190)}));
    // trackball.hpp
    ROTA_CALL(out, trackball_point(x.p[0]));
    ROTA_CALL(out, trackball_point(x.p[0] * T(3), T(2)));
    ROTA_CALL(out, arcball_point(x.p[0]));
    ROTA_CALL(out, arcball_point(x.p[0] * T(3), T(2)));
    ROTA_CALL(out, arcball_rotation(x.p[0], x.p[1]));
    ROTA_CALL(out, arcball_rotation(x.p[0], x.p[1], T(2)));
    ROTA_CALL(out, shoemake_rotation(x.p[0], x.p[1]));
    ROTA_CALL(out, shoemake_rotation(x.p[0], x.p[1], T(0.5)));
    ROTA_CALL(out, constrain_to_axis(x.v[0], x.n[1]));
    ROTA_CALL(out, pixel_to_ball(vp, vec2<T>{T(100), T(200)}));
    ROTA_CALL(out, view_rotation_to_world(x.q[0], view));
    ROTA_CALL(out, rotate_view_about(view, x.v[1], x.q[0]));
    // frustum.hpp
    const view_frustum<T> f = frustum_planes(proj * view);
    ROTA_CALL(out, f);
    ROTA_CALL(out, frustum_planes(perspective(fovy, aspect, zn, zf, clip_depth::zero_to_one) * view,
                                  clip_depth::zero_to_one));
    ROTA_CALL(out, frustum_planes(perspective(fovy, aspect, zn, zf, clip_depth::one_to_zero, handedness::left) *
                                      look_at(eye, center, up, handedness::left),
                                  clip_depth::one_to_zero, handedness::left));
    ROTA_CALL(out, signed_distance(f.planes[4], obj));
    ROTA_CALL(out, is_inside(f, obj));
    ROTA_CALL(out, is_inside(f, center));
    ROTA_CALL(out, is_inside(f, obj, T(0.5)));
    ROTA_CALL(out, is_outside(f, obj, T(0.5)));
    ROTA_CALL(out, is_inside(f, obj - vec3<T>{T(1), T(1), T(1)}, obj));
    ROTA_CALL(out, is_outside(f, obj - vec3<T>{T(1), T(1), T(1)}, obj));
}

// ---- deform: deformer, global, local ------------------------------------------------------------------

template <class T>
ROTA_FUNC void calls_deform(const inputs<T>& x, sink<T>& out) noexcept {
    const vec3<T> p = x.v[0], n = x.n[0];
    // global.hpp: profiles and the three deformers and the bend's inverse, every axis
    const linear_profile<T> lp{T(0.1), T(0.75)};
    ROTA_CALL(out, lp(x.s[1]));
    ROTA_CALL(out, lp.derivative(x.s[1]));
    ROTA_CALL(out, ramp(T(-1), T(0), T(1), T(1.5)));
    ROTA_CALL(out, rate_from_total(T(1.5), T(-1), T(2)));
    ROTA_CALL(out, total_from_rate(T(0.5), T(-1), T(2)));
    const auto sp = make_profile(square_profile<T>{}, square_profile_derivative<T>{});
    ROTA_CALL(out, sp(x.s[1]));
    ROTA_CALL(out, sp.derivative(x.s[1]));
    const deform_axis axes[3] = {deform_axis::x, deform_axis::y, deform_axis::z};  // no initializer_list:
    for (const deform_axis ax : axes) {                                            // host-only in CUDA
        const twist<T> tw{{T(0), T(0.8)}, ax, x.v[1] * T(0.1), T(-0.5), T(0.7)};
        const taper<T> ta{{T(1), T(0.4)}, ax, x.v[1] * T(0.1)};
        const bend<T> be{T(0.6),          ax,      ax == deform_axis::x ? deform_axis::y : deform_axis::x,
                         x.v[2] * T(0.1), T(-0.5), T(0.8)};
        const twist<T, decltype(sp)> tws{sp, ax};
        ROTA_CALL(out, tw.apply(p));
        ROTA_CALL(out, tw.jacobian(p));
        ROTA_CALL(out, ta.apply(p));
        ROTA_CALL(out, ta.jacobian(p));
        ROTA_CALL(out, be.apply(p));
        ROTA_CALL(out, be.jacobian(p));
        ROTA_CALL(out, tws.apply(p));
        ROTA_CALL(out, tws.jacobian(p));
        ROTA_CALL(out, bend_radius(be));
        const bend_inverse<T> bi = inverse(be);
        ROTA_CALL(out, bi.apply(be.apply(p)));
        ROTA_CALL(out, bi.jacobian(be.apply(p)));
        ROTA_CALL(out, inverse(bi).rate);
        // deformer.hpp: normals, composition
        ROTA_CALL(out, deform_normal(tw.jacobian(p), n));
        ROTA_CALL(out, deform_normal(be, p, n));
        const auto chained = chain(tw, ta, be);
        ROTA_CALL(out, chained.apply(p));
        ROTA_CALL(out, chained.jacobian(p));
        ROTA_CALL(out, apply_with_jacobian(chained, p));
        ROTA_CALL(out, apply_with_jacobian(tw, p));
        ROTA_CALL(out, deform_normal(chained, p, n));
        ROTA_CALL(out, then(tw, ta).apply(p));
        ROTA_CALL(out, chain(be).apply(p));
    }
    {
        const twist<T> plain{};
        ROTA_CALL(out, plain.apply(p));  // the default bounds: infinite
    }
    const affine_deformer<T> af{x.affine};
    ROTA_CALL(out, af.apply(p));
    ROTA_CALL(out, af.jacobian(p));
    // local.hpp, every falloff
    const falloff shapes[4] = {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant};
    for (const falloff shape : shapes) {
        const local_translate<T> lt{x.v[1] * T(0.1), x.v[2], T(0.8), shape};
        const local_rotate<T> lr{x.v[1] * T(0.1), x.n[1], T(0.7), T(0.9), shape};
        const local_scale<T> ls{x.v[1] * T(0.1), vec3<T>{T(1.5), T(0.5), T(1.2)}, T(1.1), shape};
        ROTA_CALL(out, lt.weight(p));
        ROTA_CALL(out, lt.apply(p));
        ROTA_CALL(out, lt.jacobian(p));
        ROTA_CALL(out, lr.weight(p));
        ROTA_CALL(out, lr.apply(p));
        ROTA_CALL(out, lr.jacobian(p));
        ROTA_CALL(out, ls.weight(p));
        ROTA_CALL(out, ls.apply(p));
        ROTA_CALL(out, ls.jacobian(p));
        ROTA_CALL(out, deform_normal(lr, p, n));
        ROTA_CALL(out, fold_free_limit(shape, T(0.8)));
        ROTA_CALL(out, fold_free_limit(lt));
        ROTA_CALL(out, is_fold_free(lt));
        ROTA_CALL(out, clamp_fold_free(lt));
        ROTA_CALL(out, clamp_fold_free(lt, T(0.5)));
    }
    ROTA_CALL(out, gaussian_translate(x.v[1], x.v[2], T(0.5)));
}

// ---- interact: arcball, cameras, drag ------------------------------------------------------------------

template <class T>
ROTA_FUNC void calls_interact(const inputs<T>& x, sink<T>& out) noexcept {
    // arcball.hpp: a drag in each style and constraint
    for (int style = 0; style < 2; ++style) {
        for (int c = 0; c < 4; ++c) {
            arcball<T> ball{};
            ball.style = style == 0 ? arcball_style::trackball : arcball_style::shoemake;
            ball.constraint = static_cast<arcball_constraint>(c);
            ball.custom_axis_count = 2;
            ball.incremental = c % 2 == 1;
            ball.orientation = x.q[0];
            ROTA_CALL(out, ball.ball_point(x.p[0]));
            ROTA_CALL(out, ball.rotation_from(x.p[0], x.p[1]));
            ball.begin(x.p[0] * T(0.5));
            ROTA_CALL(out, ball.axis);
            ROTA_CALL(out, ball.drag(x.p[1] * T(0.5)));
            ROTA_CALL(out, ball.drag(x.p[2] * T(0.5)));
            ROTA_CALL(out, ball.current());
            ball.end();
            ROTA_CALL(out, ball.orientation);
        }
    }
    // cameras.hpp
    orbit_camera<T> orbit{};
    orbit.target = x.v[0];
    orbit.distance = T(3);
    ROTA_CALL(out, orbit.clamped_phi());
    ROTA_CALL(out, orbit.clamped_distance());
    ROTA_CALL(out, orbit.up_frame());
    ROTA_CALL(out, orbit.frame());
    ROTA_CALL(out, orbit.eye());
    ROTA_CALL(out, orbit.view());
    orbit.rotate(T(0.3), T(-0.2));
    ROTA_CALL(out, orbit.view());
    orbit.rotate_pixels(vec2<T>{T(12), T(-7)}, T(480));
    ROTA_CALL(out, orbit.view());
    orbit.dolly(T(0.8));
    ROTA_CALL(out, orbit.distance);
    orbit.pan(x.proj, x.viewport, vec2<T>{T(100), T(200)}, vec2<T>{T(120), T(210)});
    ROTA_CALL(out, orbit.target);
    orbit.up = x.n[0];
    orbit.look_from(x.v[1] * T(4));
    ROTA_CALL(out, orbit.view());
    fly_camera<T> fly{};
    fly.position = x.v[0];
    fly.pitch = T(2);
    ROTA_CALL(out, fly.clamped_pitch());
    ROTA_CALL(out, fly.orientation());
    ROTA_CALL(out, fly.right());
    ROTA_CALL(out, fly.up());
    ROTA_CALL(out, fly.forward());
    fly.turn(T(0.2), T(-0.1), T(0.05));
    fly.move(x.v[1]);
    ROTA_CALL(out, fly.view());
    // drag.hpp
    drag_deformer<T> drag = begin_drag(x.v[1], T(0.5), x.view, x.proj, x.viewport, vec2<T>{T(300), T(200)});
    ROTA_CALL(out, drag);
    ROTA_CALL(out, begin_drag(x.v[1], T(0.5), x.view, x.proj, x.viewport, vec2<T>{T(300), T(200)}, falloff::smooth));
    ROTA_CALL(out, drag.displacement(vec2<T>{T(320), T(190)}));
    ROTA_CALL(out, drag.at(vec2<T>{T(320), T(190)}));
    drag.fold_free = true;
    ROTA_CALL(out, drag.at(vec2<T>{T(620), T(10)}));
    ROTA_CALL(out, drag_radius_from_pixels(x.view, x.proj, x.viewport, x.v[1], T(25)));
}

// ---- batch.hpp: host code only under CUDA (docs/cuda.md): this group runs in the host programs only
// (the nvcc host pass of test_device_calls.cu, where batch.hpp has no SIMD paths, and test_host_calls),
// never in a kernel. -------------------------------------------------------------------------------------

template <class T>
void calls_batch(const inputs<T>& x, sink<T>& out) noexcept {
    const quat<T> a[4] = {x.q[0], x.q[1], x.q[2], x.q[3]};
    const quat<T> b[4] = {x.q[1], -x.q[2], x.q[3], x.q[0]};
    const T t[4] = {x.t[0], T(0), T(1.5), x.t[2]};
    quat<T> q[4];
    batch::slerp(a, b, t, q, 4);
    for (const auto& r : q) ROTA_CALL(out, r);
    batch::slerp(a, b, x.t[1], q, 4);
    for (const auto& r : q) ROTA_CALL(out, r);
    const mat3<T> m[3] = {x.m3, x.r, outer(x.v[0], x.v[1])};
    polar_result<T> p[3];
    batch::polar(m, p, 3);
    for (const auto& r : p) ROTA_CALL(out, r);
}

// ---- the groups ----------------------------------------------------------------------------------------

// The first device_group_count groups are device code (one kernel each); batch is host code only.
enum class group { core, rotation, transform, interpolate, view, deform, interact, batch };
constexpr int device_group_count = 7;
constexpr int group_count = 8;
inline const char* group_name(int g) noexcept {
    const char* const names[group_count] = {"core", "rotation", "transform", "interpolate",
                                            "view", "deform",   "interact",  "batch"};
    return names[g];
}

// Runs device group G on inputs `in` (input_count numbers), writing to `out`: one kernel's body.
template <int G, class T>
ROTA_FUNC void run_group(const T* in, sink<T>& out) noexcept {
    static_assert(G >= 0 && G < device_group_count, "a device group");
    const inputs<T> x = make_inputs(in);
    if constexpr (G == int(group::core))
        calls_core(x, out);
    else if constexpr (G == int(group::rotation))
        calls_rotation(x, out);
    else if constexpr (G == int(group::transform))
        calls_transform(x, out);
    else if constexpr (G == int(group::interpolate))
        calls_interpolate(x, out);
    else if constexpr (G == int(group::view))
        calls_view(x, out);
    else if constexpr (G == int(group::deform))
        calls_deform(x, out);
    else
        calls_interact(x, out);
}

// Any group, chosen at run time (host code).
template <class T>
void run_group(int g, const T* in, sink<T>& out) noexcept {
    switch (static_cast<group>(g)) {
        case group::core:
            return run_group<0>(in, out);
        case group::rotation:
            return run_group<1>(in, out);
        case group::transform:
            return run_group<2>(in, out);
        case group::interpolate:
            return run_group<3>(in, out);
        case group::view:
            return run_group<4>(in, out);
        case group::deform:
            return run_group<5>(in, out);
        case group::interact:
            return run_group<6>(in, out);
        case group::batch:
            return calls_batch(make_inputs(in), out);
    }
}

// The inputs: a fixed sequence in (-1, 1) (a 64-bit LCG's top bits), the same in every build.
template <class T>
void fill_inputs(T* in) noexcept {
    std::uint64_t state = 0x2545f4914f6cdd1dull;
    for (std::size_t i = 0; i < input_count; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        in[i] = T(static_cast<double>(state >> 11) * 0x1p-52 - 1.0) * T(0.9);
    }
}

}  // namespace rota_cuda
