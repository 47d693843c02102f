// SPDX-License-Identifier: MIT
// The deformer tests' shared machinery (tests/deform/): Jacobians against central differences with
// their error bound, and small helpers on long double vectors.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <rota/rota.hpp>
#include <string>

#include "test.hpp"

namespace rota_test::deform_cases {

using namespace rota;
using rota_test::gamma;
using rota_test::ld;

// Maxima of the derivatives of g(x) = exp(-x^2) (checked below on a fine grid): |g'| <= sqrt(2/e),
// |g''| <= 2 (at 0), |g'''| <= 3.9036 (at x = 0.5246). Along any line, a Gaussian weight of size
// sigma is exp(-b^2/sigma^2) g((a + tau)/sigma), so its n-th derivative is at most G_n / sigma^n.
constexpr long double g1_max = 0.8577638850L, g2_max = 2.0L, g3_max = 3.9036L;
// The same for (1 - x^2)^3 on |x| <= 1 (the smooth falloff along any line): 6 and 48.
constexpr long double s2_max = 6.0L, s3_max = 48.0L;

template <class T>
long double norm_ld(const vec3<T>& v) {
    return std::sqrt(ld(v.x) * ld(v.x) + ld(v.y) * ld(v.y) + ld(v.z) * ld(v.z));
}
template <class T>
vec3<long double> to_ld(const vec3<T>& v) {
    return cast<long double>(v);
}
template <class T>
long double max_abs(const mat3<T>& m) {
    long double e = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) e = std::fmax(e, std::fabs(ld(m(r, c))));
    return e;
}
long double angle_ld(const vec3<long double>& a, const vec3<long double>& b) {
    return std::atan2(length(cross(a, b)), dot(a, b));
}

deform_axis axis_of(std::uint64_t i) {
    return static_cast<deform_axis>(i % 3);
}

// ---- Jacobians against central differences --------------------------------------------------------
//
// D_j = (F(p + h e_j) - F(p - h e_j)) / step, with step the exact distance between the two rounded
// arguments. Taylor: D_j - dF/dp_j = (step/2)^2 / 6 F'''(xi) (one xi per component), so
//   |D_j - J_ij| <= step^2 M3 / 24 + 2 eps_F / step + eps_J
// where M3 bounds |d^3 F / dp_j^3| on the segment (given per deformer below), eps_F bounds the
// rounding error of one F evaluation (~20 operations and libm calls of <= 1 ulp on quantities up to
// S = |p| + |origin| + |q| + |q - p|: gamma_32 S) and eps_J that of the Jacobian (gamma_32 (1 + max|J|)
// (1 + S)). h = 2^-6 (float) and 2^-17 (double) balance truncation (h^2) against rounding (u / h).
template <class T>
constexpr T fd_step = std::is_same_v<T, float> ? T(0x1p-6) : T(0x1p-17);

struct fd_stats {
    long double max_error = 0, max_ratio = 0;
    long points = 0;
};

template <class T, class D, class M3>
void check_fd(const D& d, const vec3<T>& p, const vec3<T>& origin, M3 m3, fd_stats& stats) {
    const T h = fd_step<T>;
    const mat3<T> j = d.jacobian(p);
    const vec3<T> q = d.apply(p);
    const long double scale = norm_ld(p) + norm_ld(origin) + norm_ld(q) + norm_ld(q - p);
    const long double eps_f = gamma<T>(32) * scale;
    const long double eps_j = gamma<T>(32) * (1 + max_abs(j)) * (1 + scale);
    const long double third = m3(p);
    for (std::size_t c = 0; c < 3; ++c) {
        vec3<T> pp = p, pm = p;
        pp[c] = p[c] + h;
        pm[c] = p[c] - h;
        const long double step = ld(pp[c]) - ld(pm[c]);
        const vec3<T> fp = d.apply(pp), fm = d.apply(pm);
        const long double bound = step * step * third / 24 + 2 * eps_f / step + eps_j;
        for (std::size_t r = 0; r < 3; ++r) {
            const long double fd = (ld(fp[r]) - ld(fm[r])) / step;
            const long double error = std::fabs(fd - ld(j(r, c)));
            stats.max_error = std::fmax(stats.max_error, error);
            stats.max_ratio = std::fmax(stats.max_ratio, error / bound);
            CHECK_MESSAGE(error <= bound, "J(", r, ",", c, ") at ", p, ": ", ld(j(r, c)), " vs ", fd);
        }
    }
    ++stats.points;
}

template <class T>
void report(const char* what, const fd_stats& s) {
    const std::string label = std::string(what) + (sizeof(T) == 4 ? " <float>: " : " <double>: ");
    MESSAGE(label, s.points, " points, max |J - D| = ", static_cast<double>(s.max_error),
            ", max error/bound = ", static_cast<double>(s.max_ratio));
}

// The local coordinates of d = p - origin for a global deformer: (u, v, s) with s along the axis.
template <class T>
vec3<long double> cross_section(deform_axis a, const vec3<T>& d) {
    const std::size_t s = static_cast<std::size_t>(a);
    return {ld(d[(s + 1) % 3]), ld(d[(s + 2) % 3]), ld(d[s])};
}
template <class T>
bool near_bounds(T s, T lo, T hi, T margin) {
    return std::fabs(ld(s) - ld(lo)) <= ld(margin) || std::fabs(ld(s) - ld(hi)) <= ld(margin);
}

// Barr's bend coordinates (x_b, y_b, z_b) of d: x_b = length x toward (with its sign), y_b along
// the axis, z_b toward.
template <class T>
vec3<long double> bend_local(deform_axis axis, deform_axis toward, const vec3<T>& d) {
    const std::size_t l = static_cast<std::size_t>(axis);
    std::size_t b = static_cast<std::size_t>(toward);
    if (b == l) b = (l + 1) % 3;
    const vec3<long double> el = {l == 0 ? 1.0L : 0.0L, l == 1 ? 1.0L : 0.0L, l == 2 ? 1.0L : 0.0L};
    const vec3<long double> eb = {b == 0 ? 1.0L : 0.0L, b == 1 ? 1.0L : 0.0L, b == 2 ? 1.0L : 0.0L};
    const vec3<long double> dd = to_ld(d);
    return {dot(cross(el, eb), dd), dot(el, dd), dot(eb, dd)};
}

}  // namespace rota_test::deform_cases
