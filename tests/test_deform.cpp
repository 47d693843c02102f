// SPDX-License-Identifier: MIT
// Tests of rota/deform.hpp: every Jacobian against central finite differences (float and double),
// normals against the normals of deformed mesh faces, the invariants of twist and taper, the bend
// as rate -> 0 and its inverse, chains, the fold-over bound of the local translation, Blender's and
// the lecture's formulas, and every degenerate parameter.
#include <rota/rota.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;

namespace {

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

}  // namespace

TEST_CASE("the derivative maxima used in the error bounds") {
    long double m1 = 0, m2 = 0, m3 = 0, n2 = 0, n3 = 0;
    for (long double x = -6; x <= 6; x += 1e-5L) {
        const long double e = std::exp(-x * x);
        m1 = std::fmax(m1, std::fabs(-2 * x * e));
        m2 = std::fmax(m2, std::fabs((4 * x * x - 2) * e));
        m3 = std::fmax(m3, std::fabs((12 * x - 8 * x * x * x) * e));
    }
    for (long double a = 0.05L; a <= 1; a += 0.05L)  // (a - x^2)^3 on x^2 <= a, a = 1 - b^2/sigma^2
        for (long double x = 0; x * x <= a; x += 1e-5L) {
            n2 = std::fmax(n2, std::fabs(-6 * a * a + 36 * a * x * x - 30 * x * x * x * x));
            n3 = std::fmax(n3, std::fabs(72 * a * x - 120 * x * x * x));
        }
    CHECK(m1 <= g1_max + 1e-9L);
    CHECK(m2 <= g2_max);
    CHECK(m3 <= g3_max);
    CHECK(n2 <= s2_max);
    CHECK(n3 <= s3_max);
}

TEST_CASE_TEMPLATE("twist: Jacobian against central differences (linear rate and a sine profile)", T, float, double) {
    rng g(0xd1);
    const T h = fd_step<T>;
    fd_stats linear, profiled;
    for (int set = 0; set < 30; ++set) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T lo = g.uniform(T(-1.5), T(-0.2)), hi = g.uniform(T(0.2), T(1.5));
        const T k = g.uniform(T(-2), T(2));
        const twist<T> tw{{g.uniform(T(-1), T(1)), k}, a, o, lo, hi};
        // theta(s) = A sin(B s): |theta^(n)| <= |A| |B|^n.
        const T amp = g.uniform(T(-1), T(1)), freq = g.uniform(T(-2), T(2));
        const auto prof = make_profile([amp, freq](T s) { return amp * std::sin(freq * s); },
                                       [amp, freq](T s) { return amp * freq * std::cos(freq * s); });
        const twist<T, decltype(prof)> tp{prof, a, o, lo, hi};
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const vec3<long double> l = cross_section(a, p - o);
            if (near_bounds(T(l.z), lo, hi, 2 * h)) continue;  // the profile has a kink at the bounds
            const long double rho = std::hypot(l.x, l.y) + 2 * ld(h);
            // d^3/ds^3 R(k s)(u, v) = k^3 R'''(u, v); F is linear in u and v.
            check_fd(
                tw, p, o, [&](const vec3<T>&) { return std::pow(std::fabs(ld(k)), 3.0L) * rho; }, linear);
            const long double d1 = std::fabs(ld(amp) * ld(freq)), d2 = d1 * std::fabs(ld(freq)),
                              d3 = d2 * std::fabs(ld(freq));
            // [R(theta(s))]''' = R''' theta'^3 + 3 R'' theta' theta'' + R' theta''' (each |R^(n)| = 1).
            check_fd(
                tp, p, o, [&](const vec3<T>&) { return rho * (d1 * d1 * d1 + 3 * d1 * d2 + d3); }, profiled);
        }
    }
    CHECK(linear.points >= 1000);
    CHECK(profiled.points >= 1000);
    report<T>("twist (linear)", linear);
    report<T>("twist (sine profile)", profiled);
}

TEST_CASE_TEMPLATE("taper: Jacobian against central differences (linear and a sine profile)", T, float, double) {
    rng g(0xd2);
    const T h = fd_step<T>;
    fd_stats linear, profiled;
    for (int set = 0; set < 30; ++set) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T lo = g.uniform(T(-1.5), T(-0.2)), hi = g.uniform(T(0.2), T(1.5));
        const taper<T> tl{{g.uniform(T(0.5), T(1.5)), g.uniform(T(-0.4), T(0.4))}, a, o, lo, hi};
        const T amp = g.uniform(T(-0.5), T(0.5)), freq = g.uniform(T(-2), T(2));
        const auto prof = make_profile([amp, freq](T s) { return 1 + amp * std::sin(freq * s); },
                                       [amp, freq](T s) { return amp * freq * std::cos(freq * s); });
        const taper<T, decltype(prof)> tp{prof, a, o, lo, hi};
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const vec3<long double> l = cross_section(a, p - o);
            if (near_bounds(T(l.z), lo, hi, 2 * h)) continue;
            const long double rho = std::hypot(l.x, l.y) + 2 * ld(h);
            // F = (r(s) u, r(s) v, s): quadratic (linear r), so M3 = 0; a sine r adds r''' (u, v).
            check_fd(
                tl, p, o, [](const vec3<T>&) { return 0.0L; }, linear);
            const long double d3 = std::fabs(ld(amp)) * std::pow(std::fabs(ld(freq)), 3.0L);
            check_fd(
                tp, p, o, [&](const vec3<T>&) { return rho * d3; }, profiled);
        }
    }
    CHECK(linear.points >= 1000);
    CHECK(profiled.points >= 1000);
    report<T>("taper (linear)", linear);
    report<T>("taper (sine profile)", profiled);
}

namespace {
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
}  // namespace

TEST_CASE_TEMPLATE("bend and its inverse: Jacobians against central differences", T, float, double) {
    rng g(0xd3);
    const T h = fd_step<T>;
    fd_stats forward, backward;
    for (int set = 0; set < 36; ++set) {
        const deform_axis a = axis_of(g.next());
        const deform_axis toward = axis_of(g.next());  // sometimes equal to the axis: the next axis
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T lo = g.uniform(T(-1.5), T(-0.2)), hi = g.uniform(T(0.2), T(1.5));
        const T k = g.uniform(T(-0.4), T(0.4));
        const bend<T> b{k, a, toward, o, lo, hi};
        const bend_inverse<T> inv = inverse(b);
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const vec3<long double> l = bend_local(a, toward, p - o);
            if (near_bounds(T(l.y), lo, hi, 2 * h)) continue;
            // Inside: (Y, Z) = ((1/k - z) sin ky, 1/k - (1/k - z) cos ky): |d^3/dy^3| = k^2 |1 - k z|;
            // F is linear in z and x.
            const long double kk = std::fabs(ld(k));
            check_fd(
                b, p, o, [&](const vec3<T>&) { return kk * kk * (1 + kk * (std::fabs(l.z) + 2 * ld(h))); }, forward);
            // The inverse at q = b(p), for fold-free p: y = atan2(a, b)/k, z = (1 - r)/k in the scaled
            // polar coordinates (a, b) = (k Y, 1 - k Z) of radius r = 1 - k z: |d^3 angle| <= 2 / r^3 and
            // |d^3 r| <= 3 / r^2 per unit of (a, b), so |d^3 F^-1| <= k^2 (2 / r^3 + 3 / r^2).
            const long double f = 1 - ld(k) * l.z;
            if (f < 0.25L) continue;
            const long double r = f - 2 * kk * ld(h);
            const vec3<T> q = b.apply(p);
            const vec3<long double> lq = bend_local(a, toward, q - o);
            if (near_bounds(T(l.y), lo, hi, 4 * h) || std::fabs(lq.y) > 2.5L) continue;
            check_fd(
                inv, q, o, [&](const vec3<T>&) { return kk * kk * (2 / (r * r * r) + 3 / (r * r)); }, backward);
        }
    }
    CHECK(forward.points >= 1000);
    CHECK(backward.points >= 1000);
    report<T>("bend", forward);
    report<T>("bend inverse", backward);
}

TEST_CASE_TEMPLATE("local deformers: Jacobians against central differences, every falloff", T, float, double) {
    rng g(0xd4);
    const T h = fd_step<T>;
    fd_stats stats[4], rotation, scaling;
    const falloff shapes[4] = {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant};
    for (int set = 0; set < 48; ++set) {
        const vec3<T> c = g.vec3_in(T(-0.5), T(0.5));
        const T sigma = g.uniform(T(0.5), T(1.5));
        const vec3<T> t = g.vec3_in(T(-1), T(1));
        const falloff shape = shapes[set % 4];
        const local_translate<T> tr{c, t, sigma, shape};
        const long double tn = norm_ld(t), s = ld(sigma);
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const long double dist = norm_ld(p - c);
            if (shape == falloff::linear && (dist < 4 * ld(h) || std::fabs(dist - s) < 2 * ld(h))) continue;
            if (shape == falloff::constant && std::fabs(dist - s) < 2 * ld(h)) continue;
            // F''' = t d^3 w: Gaussian G3 / sigma^3; smooth 48 / sigma^3 (it is C^2 at d = sigma, so the
            // bound holds across it); linear 1 - d/sigma: |d^3 d / d tau^3| <= 3 / d^2 on the segment;
            // constant: 0 away from the sphere.
            check_fd(
                tr, p, c,
                [&](const vec3<T>&) {
                    switch (shape) {
                        case falloff::gaussian:
                            return tn * g3_max / (s * s * s);
                        case falloff::smooth:
                            return tn * s3_max / (s * s * s);
                        case falloff::linear:
                            return tn * 3 / (s * (dist - ld(h)) * (dist - ld(h)));
                        default:
                            return 0.0L;
                    }
                },
                stats[set % 4]);
        }
        // Gaussian rotation and scale. With phi = angle w: d^3/dtau^3 [R(phi) v] = R''' v + 3 R'' e, and
        // |R'''| <= |phi'|^3 + 3 |phi'| |phi''| + |phi'''|, |R''| <= |phi'|^2 + |phi''|.
        const T angle = g.uniform(T(-2), T(2));
        const local_rotate<T> rot{c, g.vec3_in(T(-1), T(1)), angle, sigma};
        const long double p1 = std::fabs(ld(angle)) * g1_max / s, p2 = std::fabs(ld(angle)) * g2_max / (s * s),
                          p3 = std::fabs(ld(angle)) * g3_max / (s * s * s);
        const local_scale<T> sc{c, g.vec3_in(T(0.3), T(2)), sigma};
        const long double s1 = std::fmax(std::fabs(ld(sc.scale.x) - 1),
                                         std::fmax(std::fabs(ld(sc.scale.y) - 1), std::fabs(ld(sc.scale.z) - 1)));
        for (int i = 0; i < 50; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const long double v = norm_ld(p - c) + ld(h);
            check_fd(
                rot, p, c, [&](const vec3<T>&) { return v * (p1 * p1 * p1 + 3 * p1 * p2 + p3) + 3 * (p1 * p1 + p2); },
                rotation);
            // ((s - 1) * v w)''' = (s - 1) * (w''' v + 3 w'' e).
            check_fd(
                sc, p, c, [&](const vec3<T>&) { return s1 * (g3_max * v / (s * s * s) + 3 * g2_max / (s * s)); },
                scaling);
        }
    }
    const char* names[4] = {"local_translate gaussian", "local_translate smooth", "local_translate linear",
                            "local_translate constant"};
    for (int i = 0; i < 4; ++i) {
        CHECK(stats[i].points >= 1000);
        report<T>(names[i], stats[i]);
    }
    CHECK(rotation.points >= 1000);
    CHECK(scaling.points >= 1000);
    report<T>("local_rotate", rotation);
    report<T>("local_scale", scaling);
}

TEST_CASE_TEMPLATE("affine_deformer: J is the linear block; the central difference is exact to rounding", T, float,
                   double) {
    rng g(0xd5);
    fd_stats stats;
    for (int i = 0; i < 1000; ++i) {
        const affine_deformer<T> d{g.mat4_in(T(-1), T(1))};
        check_fd(
            d, g.vec3_in(T(-2), T(2)), vec3<T>{}, [](const vec3<T>&) { return 0.0L; }, stats);
    }
    report<T>("affine", stats);
}

// ---- normals: Barr's rule against the normals of deformed faces ------------------------------------------
//
// A flat rest triangle (a, b, c) with unit normal n and centroid g is deformed vertex by vertex.
// Taylor at g: F(x) = F(g) + J (x - g) + R(x), |R(x)| <= M2 |x - g|^2 / 2 with M2 a bound on the
// second directional derivative over the triangle. The deformed edges are J e_i + E_i with
// |E_i| <= M2 rho^2 + 2 eps_F (rho = max |x - g|), so the angle between the face's normal and
// deform_normal(J(g), n) = cof(J) n / |cof(J) n| is at most
//   asin((|J e1| |E2| + |E1| |J e2| + |E1| |E2|) / |cof(J) (e1 x e2)|),
// i.e. O(h) for a grid of spacing h. The test meshes are flat patches of 24 x 24 squares of side
// 1/48 (two triangles each) in random position and orientation, so the normals take every direction.
namespace {

struct face_stats {
    long double max_angle = 0, max_ratio = 0;
    long faces = 0;
};

template <class D, class M2>
void check_face_normals(const D& d, rng& g, M2 m2_at, face_stats& stats) {
    using T = typename D::value_type;
    constexpr int n = 24;
    const long double spacing = 1.0L / 48;
    const vec3<T> p0 = g.vec3_in(T(-1.5), T(1.5));
    const vec3<T> normal = g.unit_vec3<T>();
    const vec3<long double> nn = to_ld(normal);
    const vec3<long double> e1 = normalize(cross(nn, to_ld(any_perpendicular(normal))));
    const vec3<long double> e2 = cross(nn, e1);
    auto vertex = [&](int i, int j) { return cast<T>(to_ld(p0) + e1 * (spacing * i) + e2 * (spacing * j)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const vec3<T> quad[4] = {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)};
            const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (const auto& tri : tris) {
                const vec3<T> a = quad[tri[0]], b = quad[tri[1]], c = quad[tri[2]];
                const vec3<long double> la = to_ld(a), lb = to_ld(b), lc = to_ld(c);
                const vec3<long double> rest_n = cross(lb - la, lc - la);  // exact normal of the rounded rest face
                const vec3<T> centroid = cast<T>((la + lb + lc) / 3.0L);
                const mat3<T> jac = d.jacobian(centroid);
                const vec3<long double> expected = to_ld(deform_normal(jac, cast<T>(normalize(rest_n))));
                const vec3<long double> fa = to_ld(d.apply(a)), fb = to_ld(d.apply(b)), fc = to_ld(d.apply(c));
                const vec3<long double> face = cross(fb - fa, fc - fa);
                const long double rho =
                    std::fmax(length(la - to_ld(centroid)),
                              std::fmax(length(lb - to_ld(centroid)), length(lc - to_ld(centroid))));
                const long double m2 = std::fmax(m2_at(a), std::fmax(m2_at(b), m2_at(c)));
                const long double scale = norm_ld(a) + norm_ld(d.apply(a)) + 4;
                const long double err_edge = m2 * rho * rho + 4 * gamma<T>(32) * scale;
                const mat3<long double> jl = cast<long double>(jac);
                const long double je1 = length(jl * (lb - la)), je2 = length(jl * (lc - la));
                const long double denom = length(cofactor(jl) * rest_n);
                const long double s = (je1 * err_edge + je2 * err_edge + err_edge * err_edge) / denom;
                // deform_normal itself is rounded: cof(J) n to gamma_6 * 9 max|J|^2, relative to |cof(J) n|.
                const long double cond = max_abs(jac) * max_abs(jac) * length(rest_n) / denom;
                const long double bound = (s >= 1 ? 2 : std::asin(s)) + gamma<T>(16) * (1 + 9 * cond);
                const long double angle = angle_ld(face, expected);
                stats.max_angle = std::fmax(stats.max_angle, angle);
                stats.max_ratio = std::fmax(stats.max_ratio, angle / bound);
                CHECK_MESSAGE(angle <= bound, "face at ", centroid, ": angle ", angle, " > ", bound);
                ++stats.faces;
            }
        }
}

template <class T>
void report_faces(const char* what, const face_stats& s) {
    const std::string label = std::string(what) + (sizeof(T) == 4 ? " <float>: " : " <double>: ");
    MESSAGE(label, s.faces, " faces, max angle = ", static_cast<double>(s.max_angle),
            " rad, max angle/bound = ", static_cast<double>(s.max_ratio));
}

}  // namespace

TEST_CASE_TEMPLATE("normals: deform_normal(J, n) against the normals of deformed faces of fine patches", T, float,
                   double) {
    rng g(0xd6);
    face_stats stw, sta, sbe, str, sro, ssc, sch;
    for (int set = 0; set < 6; ++set) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T k = g.uniform(T(-1.5), T(1.5));
        // Unbounded (the bounds' kinks are covered by the Jacobian tests).
        const twist<T> tw{{T(0.2), k}, a, o};
        // Twist: second derivative along a unit e: k^2 e_s^2 R''(u, v) + 2 k e_s R'(e_u, e_v): k^2 rho + 2|k|.
        check_face_normals(
            tw, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l = cross_section(a, p - o);
                return ld(k) * ld(k) * std::hypot(l.x, l.y) + 2 * std::fabs(ld(k));
            },
            stw);
        const T r1 = g.uniform(T(-0.3), T(0.3));
        const taper<T> ta{{T(1), r1}, a, o};
        check_face_normals(
            ta, g, [&](const vec3<T>&) { return 2 * std::fabs(ld(r1)); }, sta);  // 2 r' e_s (e_u, e_v)
        const T kb = g.uniform(T(-0.3), T(0.3));
        const bend<T> be{kb, a, axis_of(g.next()), o};
        // Bend: |F_yy| = |k| |1 - k z|, |F_yz| = |k|, F_zz = 0: M2 = |k| (|1 - k z| + 1).
        check_face_normals(
            be, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l = bend_local(be.axis, be.toward, p - o);
                return std::fabs(ld(kb)) * (std::fabs(1 - ld(kb) * l.z) + 1);
            },
            sbe);
        const T sigma = g.uniform(T(0.6), T(1.2));
        const local_translate<T> tr{o, g.vec3_in(T(-0.6), T(0.6)), sigma};
        const long double s = ld(sigma);
        check_face_normals(
            tr, g, [&](const vec3<T>&) { return norm_ld(tr.translation) * g2_max / (s * s); }, str);
        const T angle = g.uniform(T(-1.5), T(1.5));
        const local_rotate<T> ro{o, g.unit_vec3<T>(), angle, sigma};
        // [R(phi) v]'' = R'' v + 2 R' e: (|phi'|^2 + |phi''|) |v| + 2 |phi'|.
        const long double q1 = std::fabs(ld(angle)) * g1_max / s, q2 = std::fabs(ld(angle)) * g2_max / (s * s);
        check_face_normals(
            ro, g, [&](const vec3<T>& p) { return (q1 * q1 + q2) * norm_ld(p - o) + 2 * q1; }, sro);
        const local_scale<T> sc{o, g.vec3_in(T(0.5), T(1.5)), sigma};
        const long double m1 = std::fmax(std::fabs(ld(sc.scale.x) - 1),
                                         std::fmax(std::fabs(ld(sc.scale.y) - 1), std::fabs(ld(sc.scale.z) - 1)));
        // ((s - 1) * v w)'' = (s - 1) * (w'' v + 2 w' e).
        check_face_normals(
            sc, g, [&](const vec3<T>& p) { return m1 * (g2_max * norm_ld(p - o) / (s * s) + 2 * g1_max / s); }, ssc);
        // A chain: (F2 o F1)'' = F2''(J1 e, J1 e) + J2 F1''(e, e): M2 <= M2_2 |J1|^2 + |J2| M2_1, with the
        // spectral norms bounded by 3 max|J|.
        const auto ch = then(tw, be);
        check_face_normals(
            ch, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l1 = cross_section(a, p - o);
                const long double m2_1 = ld(k) * ld(k) * std::hypot(l1.x, l1.y) + 2 * std::fabs(ld(k));
                const vec3<long double> l2 = bend_local(be.axis, be.toward, tw.apply(p) - o);
                // + 0.1: |1 - k z| varies across a face's image by |k| x its diameter, << 0.1.
                const long double m2_2 = std::fabs(ld(kb)) * (std::fabs(1 - ld(kb) * l2.z) + 1 + 0.1L);
                const long double j1 = 3 * max_abs(tw.jacobian(p)), j2 = 3 * max_abs(be.jacobian(tw.apply(p)));
                return m2_2 * j1 * j1 + j2 * m2_1;
            },
            sch);
    }
    report_faces<T>("twist", stw);
    report_faces<T>("taper", sta);
    report_faces<T>("bend", sbe);
    report_faces<T>("local_translate", str);
    report_faces<T>("local_rotate", sro);
    report_faces<T>("local_scale", ssc);
    report_faces<T>("twist then bend", sch);
}

TEST_CASE_TEMPLATE("a published twist normal uses theta instead of theta' and is wrong away from z = 1; rota is not", T,
                   float, double) {
    // geometry-formulas.md 1.2: an Eigen-based twistModelZ computes the normal's z as
    // n_x y theta - n_y x theta + n_z with theta = k z; the right factor is theta' = k (Barr 1984).
    rng g(0xe2);
    const T k = T(0.9);
    const twist<T> tw{{0, k}};
    long double ours_worst = 0, theirs_worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> p{g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1)), g.uniform(T(-2), T(2))};
        const vec3<T> n = g.unit_vec3<T>();
        // The reference: the normal of a small deformed triangle in the tangent plane (side h = 1e-3,
        // so its O(h) error is ~ 1e-3 rad; float rounding adds ~ u / h ~ 1e-4).
        const vec3<long double> e1 = to_ld(any_perpendicular(n)), e2 = cross(to_ld(n), e1);
        const long double h = 1e-3L;
        const vec3<long double> a = to_ld(tw.apply(p)), b = to_ld(tw.apply(cast<T>(to_ld(p) + e1 * h))),
                                c = to_ld(tw.apply(cast<T>(to_ld(p) + e2 * h)));
        const vec3<long double> face = cross(b - a, c - a);
        const long double ours = angle_ld(to_ld(deform_normal(tw.jacobian(p), n)), face);
        const T theta = k * p.z, cs = std::cos(theta), sn = std::sin(theta);
        const vec3<T> theirs{cs * n.x - sn * n.y, sn * n.x + cs * n.y, n.x * p.y * theta - n.y * p.x * theta + n.z};
        const long double wrong = angle_ld(to_ld(theirs), face);
        ours_worst = std::fmax(ours_worst, ours);
        theirs_worst = std::fmax(theirs_worst, wrong);
    }
    CHECK(ours_worst <= 0.01L);  // the triangle's own O(h) error: k^2 rho h + rounding
    // Its z is off by k |z - 1| |y n_x - x n_y|, up to 0.9 * 2.5 * 1.4: errors of a radian.
    CHECK(theirs_worst >= 0.3L);
    MESSAGE("twist normal vs deformed faces: rota's max angle ", static_cast<double>(ours_worst),
            " rad; with theta for theta' up to ", static_cast<double>(theirs_worst), " rad");
}

TEST_CASE_TEMPLATE("deform_normal is cof(J) n: tangents stay tangent, mirrors flip, rank 2 still works", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xd7);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> j = g.mat3_in(T(-1), T(1));
        const vec3<T> n = g.unit_vec3<T>();
        const vec3<T> t1 = any_perpendicular(n), t2 = cross(n, t1);
        const vec3<T> m = deform_normal(j, n);
        // cof(J) (t1 x t2) = (J t1) x (J t2): the deformed normal is the normal of the deformed tangent plane.
        const vec3<long double> expected = normalize(cross(to_ld(j * t1), to_ld(j * t2)));
        const long double cond =
            max_abs(j) * max_abs(j) / std::fmax(length(cofactor(cast<long double>(j)) * to_ld(n)), 1e-30L);
        CHECK(length(to_ld(m) - expected) <= gamma<T>(16) * (1 + 4 * cond));
        // Against the inverse transpose: the same direction where det J > 0, the opposite where det J < 0.
        const long double det = rota_test::ld(determinant(j));
        if (std::fabs(det) > 0.05L) {
            const vec3<long double> it = normalize(transpose(inverse(cast<long double>(j))) * to_ld(n));
            CHECK(length(to_ld(m) - (det > 0 ? it : -it)) <= gamma<T>(16) * (1 + 4 * cond));
        }
    }
    // A mirror x -> -x: cof(diag(-1, 1, 1)) = diag(1, -1, -1) = -J^-T. The face winding is unchanged, so
    // the cofactor normal is the one recomputed from the mirrored faces; the inverse transpose is its opposite.
    const mat3<T> mirror = mat3<T>::diagonal({-1, 1, 1});
    CHECK(deform_normal(mirror, vec3<T>{1, 0, 0}) == vec3<T>{1, 0, 0});
    CHECK(deform_normal(mirror, vec3<T>{0, 1, 0}) == vec3<T>{0, -1, 0});
    // Rank 2 (det J = 0, a flattening along z): the normal of a plane z = const survives.
    const mat3<T> flat = mat3<T>::diagonal({2, 3, 0});
    CHECK(deform_normal(flat, vec3<T>{0, 0, 1}) == vec3<T>{0, 0, 1});
    CHECK(deform_normal(flat, vec3<T>{1, 0, 0}) == vec3<T>{});  // that plane collapses onto a line
    // Rank 1 and 0: no normal at all.
    CHECK(deform_normal(mat3<T>::diagonal({1, 0, 0}), vec3<T>{1, 2, 3}) == vec3<T>{});
    CHECK(deform_normal(mat3<T>::zero(), vec3<T>{1, 0, 0}) == vec3<T>{});
    // NaN propagates.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(deform_normal(mat3<T>::diagonal({nan, 1, 1}), vec3<T>{0, 0, 1})));
    // The convenience overload evaluates J at p.
    const twist<T> tw{{0, 1}};
    CHECK(deform_normal(tw, vec3<T>{1, 2, 3}, vec3<T>{0, 0, 1}) ==
          deform_normal(tw.jacobian(vec3<T>{1, 2, 3}), vec3<T>{0, 0, 1}));
}

// ---- invariants -------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("twist keeps the axis coordinate exactly and the distance to the axis", T, ROTA_TEST_SCALARS) {
    rng g(0xd8);
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-1), T(1));
        const twist<T> tw{
            {g.uniform(T(-3), T(3)), g.uniform(T(-3), T(3))}, a, o, g.uniform(T(-2), T(0)), g.uniform(T(0), T(2))};
        const vec3<T> p = g.vec3_in(T(-3), T(3));
        const vec3<T> q = tw.apply(p);
        const std::size_t s = static_cast<std::size_t>(a);
        CHECK(q[s] == p[s]);
        const vec3<long double> lp = cross_section(a, p - o), lq = cross_section(a, q - o);
        // l = p - o, the displacement (~6 ops on |l|) and q = p + delta: a few ulps of |p| + |o| + |l|.
        const long double err = std::fabs(std::hypot(lq.x, lq.y) - std::hypot(lp.x, lp.y));
        const long double bound = gamma<T>(12) * (norm_ld(p) + norm_ld(o) + std::hypot(lp.x, lp.y));
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
    }
    MESSAGE("twist distance to axis: max error/bound = ", static_cast<double>(worst));
}

TEST_CASE_TEMPLATE("taper keeps the axis coordinate exactly and the angle around the axis", T, ROTA_TEST_SCALARS) {
    rng g(0xd9);
    for (int i = 0; i < 10000; ++i) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-1), T(1));
        const taper<T> ta{
            {g.uniform(T(0.2), T(2)), g.uniform(T(-0.2), T(0.2))}, a, o, g.uniform(T(-2), T(0)), g.uniform(T(0), T(2))};
        const vec3<T> p = g.vec3_in(T(-3), T(3));
        const vec3<T> q = ta.apply(p);
        const std::size_t s = static_cast<std::size_t>(a);
        CHECK(q[s] == p[s]);
        const vec3<long double> lp = cross_section(a, p - o), lq = cross_section(a, q - o);
        const long double rho = std::hypot(lp.x, lp.y);
        if (rho < 0.05L) continue;
        // The scale is r > 0 (>= 0.2 - 0.2*3 ... kept positive by the ranges): the angle moves only by the
        // rounding of the cross-section coordinates, gamma_8 (|p| + |o|) per unit of distance to the axis.
        const T r = ta.scale(T(std::fmax(std::fmin(lp.z, ld(ta.hi)), ld(ta.lo))));
        if (!(r > T(0.05))) continue;
        const long double dtheta = std::fabs(wrap_angle(std::atan2(lq.y, lq.x) - std::atan2(lp.y, lp.x)));
        CHECK(dtheta <= gamma<T>(8) * (norm_ld(p) + norm_ld(o)) * (1 + 1 / ld(r)) / rho);
    }
}

TEST_CASE_TEMPLATE("bend: Barr's formula, rate -> 0 tends to the identity without loss, exactly the identity at 0", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xda);
    // Barr's (1/k) form in long double, for moderate k where it is accurate to ~|z| / k ulps of long double.
    for (int i = 0; i < 10000; ++i) {
        const T k = g.uniform(T(0.05), T(1)) * (g.next() % 2 ? T(1) : T(-1));
        const T lo = g.uniform(T(-2), T(0)), hi = g.uniform(T(0), T(2));
        const bend<T> b{k, deform_axis::y, deform_axis::z, vec3<T>{}, lo, hi};  // exactly Barr's setting
        const vec3<T> p = g.vec3_in(T(-3), T(3));
        const long double K = ld(k), y = ld(p.y), z = ld(p.z);
        const long double yh = std::fmin(std::fmax(y, ld(lo)), ld(hi));
        const long double th = K * yh, C = std::cos(th), S = std::sin(th);
        const long double Y = -S * (z - 1 / K) + C * (y - yh);
        const long double Z = C * (z - 1 / K) + 1 / K + S * (y - yh);
        const vec3<T> q = b.apply(p);
        CHECK(q.x == p.x);
        // rota's sinc form: ~24 operations on |p|; the reference's own 1/K cancellation: a few ulps of 1/K.
        const long double bound = gamma<T>(24) * (norm_ld(p) + 1) + 8 * rota_test::eps<long double> / std::fabs(K);
        CHECK(std::fabs(ld(q.y) - Y) <= bound);
        CHECK(std::fabs(ld(q.z) - Z) <= bound);
    }
    // As k -> 0 the sinc form stays within a few ulps of the exact result (bend<long double>, the same
    // closed form 16 bits wider), and the displacement shrinks like k; Barr's form in T does not.
    const vec3<T> p{T(0.3), T(0.9), T(-0.4)};
    long double barr_worst = 0;
    for (int e = 1; e <= 30; ++e) {
        const T k = T(std::pow(10.0L, -e));
        const bend<T> b{k, deform_axis::y, deform_axis::z};
        const bend<long double> exact{ld(k), deform_axis::y, deform_axis::z};
        const vec3<T> q = b.apply(p);
        const vec3<long double> qe = exact.apply(to_ld(p));
        CHECK(norm_ld(q - p) <= 2 * ld(k) * (norm_ld(p) * norm_ld(p)) + gamma<T>(4) * norm_ld(p));
        CHECK(length(to_ld(q) - qe) <= gamma<T>(8) * norm_ld(p));
        // Barr's form, evaluated in T: -S (z - 1/k), C (z - 1/k) + 1/k.
        const T th = k * p.y;
        const T barr_z = std::cos(th) * (p.z - 1 / k) + 1 / k;
        barr_worst = std::fmax(barr_worst, std::fabs(ld(barr_z) - qe.z));
    }
    MESSAGE("bend, k = 1e-1 .. 1e-30: Barr's 1/k form in T is off by up to ", static_cast<double>(barr_worst),
            "; the sinc form stays within gamma_8 |p|");
    // Exactly the identity at k = 0 and k = -0, bounded or not, inside and outside, and for tiny k no NaN.
    for (int i = 0; i < 1000; ++i) {
        const vec3<T> o = g.vec3_in(T(-1), T(1)), r = g.vec3_in(T(-3), T(3));
        const bend<T> zero{T(0), axis_of(g.next()),      axis_of(g.next()),
                           o,    g.uniform(T(-1), T(0)), g.uniform(T(0), T(1))};
        const bend<T> minus_zero{-T(0), zero.axis, zero.toward, o};
        CHECK(zero.apply(r) == r);
        CHECK(minus_zero.apply(r) == r);
        CHECK(zero.jacobian(r) == mat3<T>::identity());
        CHECK(inverse(zero).apply(r) == r);
        CHECK(inverse(zero).jacobian(r) == mat3<T>::identity());
        const bend<T> tiny{std::numeric_limits<T>::denorm_min(), zero.axis, zero.toward, o};
        CHECK(is_finite(tiny.apply(r)));
        CHECK(approx_equal(tiny.apply(r), r, 4 * epsilon<T> * T(4)));
    }
}

TEST_CASE_TEMPLATE("bend inverse: inverse(b)(b(p)) = p and J^-1 J = I where the bend is one-to-one", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xdb);
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const deform_axis a = axis_of(g.next()), toward = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-1), T(1));
        const T lo = g.uniform(T(-2), T(-0.1)), hi = g.uniform(T(0.1), T(2));
        // Bend angles within +-pi/2 at both ends: the straight continuations never reach back.
        const T kmax = T(1.5) / std::fmax(-lo, hi);
        const T k = g.uniform(-kmax, kmax);
        const bend<T> b{k, a, toward, o, lo, hi};
        const vec3<T> p = o + g.vec3_in(T(-3), T(3));
        const vec3<long double> l = bend_local(a, toward, p - o);
        const long double f = 1 - ld(k) * l.z;
        if (f < 0.1L) continue;  // at or beyond the centre of curvature: not one-to-one
        const vec3<T> q = b.apply(p);
        const vec3<T> back = inverse(b).apply(q);
        // Forward and back each cost a few dozen operations on quantities up to |p| + |o|; the inverse
        // amplifies errors across the bend by up to 1 / f.
        const long double bound = gamma<T>(48) * (norm_ld(p) + norm_ld(o) + 1) / f;
        const long double err = norm_ld(back - p);
        worst = std::fmax(worst, err / bound);
        CHECK_MESSAGE(err <= bound, "p = ", p, " k = ", k, " lo/hi ", lo, " ", hi);
        // J^-1 is evaluated at the computed preimage p + delta (delta = back - p): the product deviates from I
        // by f k delta_y and k delta_z / f (the mismatch of angle and stretch there) plus the rounding of
        // entries of size up to f and 1 / f.
        const mat3<T> prod = inverse(b).jacobian(q) * b.jacobian(p);
        const mat3<long double> dev = cast<long double>(prod) - mat3<long double>::identity();
        const long double jbound = std::fabs(ld(k)) * err * (f + 1 / f) + gamma<T>(8) * (f + 1 / f);
        CHECK_MESSAGE(max_abs(dev) <= jbound, max_abs(dev), " > ", jbound, " f = ", f, ", k = ", k);
    }
    MESSAGE("bend inverse round trip: max error/bound = ", static_cast<double>(worst));
    // inverse(inverse(b)) is b.
    const bend<T> b{T(0.3), deform_axis::x, deform_axis::z, vec3<T>{1, 2, 3}, T(-1), T(2)};
    const bend<T> bb = inverse(inverse(b));
    CHECK(bb.rate == b.rate);
    CHECK(bb.origin == b.origin);
    CHECK(bend_radius(b) == T(1) / T(0.3));
    CHECK(bend_radius(bend<T>{}) == std::numeric_limits<T>::infinity());
}

// ---- chains -------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("chains equal sequential application, and their Jacobians the product", T, ROTA_TEST_SCALARS) {
    rng g(0xdc);
    for (int i = 0; i < 2000; ++i) {
        const twist<T> tw{{0, g.uniform(T(-1), T(1))}, axis_of(g.next()), g.vec3_in(T(-1), T(1))};
        const taper<T> ta{{1, g.uniform(T(-0.2), T(0.2))}, axis_of(g.next())};
        const bend<T> be{g.uniform(T(-0.3), T(0.3)), axis_of(g.next()), axis_of(g.next())};
        const local_translate<T> tr = gaussian_translate(g.vec3_in(T(-1), T(1)), g.vec3_in(T(-1), T(1)), T(1));
        const vec3<T> p = g.vec3_in(T(-2), T(2));
        const auto c2 = then(tw, be);
        CHECK(c2.apply(p) == be.apply(tw.apply(p)));
        CHECK(c2.jacobian(p) == be.jacobian(tw.apply(p)) * tw.jacobian(p));
        const auto c4 = chain(tw, ta, be, tr);
        const vec3<T> p1 = tw.apply(p), p2 = ta.apply(p1), p3 = be.apply(p2);
        CHECK(c4.apply(p) == tr.apply(p3));
        const mat3<T> j = tr.jacobian(p3) * (be.jacobian(p2) * (ta.jacobian(p1) * tw.jacobian(p)));
        const auto both = apply_with_jacobian(c4, p);
        CHECK(both.point == c4.apply(p));
        // The product is associated differently inside the chain: equal up to the rounding of 3x3 products.
        CHECK(approx_equal(both.jacobian, j, T(gamma<T>(12) * 4 * (1 + max_abs(j)) * (1 + max_abs(j)))));
        CHECK(approx_equal(c4.jacobian(p), j, T(gamma<T>(12) * 4 * (1 + max_abs(j)) * (1 + max_abs(j)))));
        // Normals through a chain: cof(J2 J1) = cof(J2) cof(J1), normalised once or at every step alike.
        const vec3<T> n = g.unit_vec3<T>();
        const vec3<T> stepwise = deform_normal(
            tr.jacobian(p3),
            deform_normal(be.jacobian(p2), deform_normal(ta.jacobian(p1), deform_normal(tw.jacobian(p), n))));
        // Each normalize(cof(J_i) x) is off by ~gamma_8 cond(J_i)^2 in direction, and the later steps amplify
        // an error by at most their condition numbers: gamma_8 * sum of products of cond(J_i)^2.
        auto cond2 = [](const mat3<T>& m) {
            const mat3<long double> c = cofactor(cast<long double>(m));
            return frobenius_norm(c) * frobenius_norm(inverse(c));
        };
        const long double k1 = cond2(tw.jacobian(p)), k2 = cond2(ta.jacobian(p1)), k3 = cond2(be.jacobian(p2)),
                          k4 = cond2(tr.jacobian(p3));
        const long double amplification = k4 * (1 + k3 * (1 + k2 * (1 + k1)));
        CHECK(approx_equal(deform_normal(both.jacobian, n), stepwise, T(gamma<T>(8) * 2 * amplification)));
        CHECK(chain(tw).apply(p) == tw.apply(p));
    }
}

// ---- the local translation's fold-over bound -------------------------------------------------------------

TEST_CASE_TEMPLATE("fold-over bound of the local translation is tight: det J crosses 0 exactly there", T, float, double,
                   long double) {
    rng g(0xdd);
    struct shape_case {
        falloff shape;
        long double worst_distance;  // where |grad w| is largest, in units of sigma
    };
    const shape_case cases[] = {
        {falloff::gaussian, 1 / std::sqrt(2.0L)}, {falloff::smooth, 1 / std::sqrt(5.0L)}, {falloff::linear, 0.5L}};
    CHECK(std::fabs(ld(fold_free_limit(falloff::gaussian, T(1))) - std::sqrt(std::exp(1.0L) / 2)) <=
          4 * rota_test::eps<T>);
    CHECK(std::fabs(ld(fold_free_limit(falloff::smooth, T(1))) - 25 * std::sqrt(5.0L) / 96) <= 4 * rota_test::eps<T>);
    CHECK(fold_free_limit(falloff::linear, T(2)) == T(2));
    for (const auto& sc : cases)
        for (int i = 0; i < 200; ++i) {
            const vec3<T> c = g.vec3_in(T(-1), T(1));
            const T sigma = g.uniform(T(0.2), T(3));
            const vec3<T> dir = g.unit_vec3<T>();
            const T limit = fold_free_limit(sc.shape, sigma);
            const vec3<T> worst = cast<T>(to_ld(c) + to_ld(dir) * (sc.worst_distance * ld(sigma)));
            // det J = 1 + grad w . t; at the worst point, grad w = -|grad w|max dir. At |t| = limit it is 0
            // up to rounding: |t| has ~3 ulps, w and grad w ~8, the sum 1 + ... one more.
            const long double tol = gamma<T>(16);
            auto det_at = [&](long double scale_t) {
                const local_translate<T> d{c, cast<T>(to_ld(dir) * (ld(limit) * scale_t)), sigma, sc.shape};
                return ld(determinant(d.jacobian(worst)));
            };
            CHECK(std::fabs(det_at(1)) <= tol * 8);
            const long double eta = 1e3L * ld(epsilon<T>) + 1e-6L;
            CHECK(det_at(1 - eta) > 0);
            CHECK(det_at(1 + eta) < 0);
            // is_fold_free agrees, and below the limit no sampled point has det J <= 0.
            const local_translate<T> below{c, cast<T>(to_ld(dir) * (ld(limit) * (1 - eta))), sigma, sc.shape};
            const local_translate<T> above{c, cast<T>(to_ld(dir) * (ld(limit) * (1 + eta))), sigma, sc.shape};
            CHECK(is_fold_free(below));
            CHECK(!is_fold_free(above));
            for (int j = 0; j < 50; ++j) {
                const vec3<T> p = c + g.vec3_in(-2 * sigma, 2 * sigma);
                CHECK(determinant(below.jacobian(p)) > T(0));
            }
        }
    // The constant falloff never folds (det J = 1) but tears; sigma <= 0 is the identity; NaN is NaN.
    CHECK(fold_free_limit(falloff::constant, T(1)) == std::numeric_limits<T>::infinity());
    CHECK(fold_free_limit(falloff::gaussian, T(0)) == std::numeric_limits<T>::infinity());
    CHECK(fold_free_limit(falloff::smooth, T(-1)) == std::numeric_limits<T>::infinity());
    CHECK(std::isnan(fold_free_limit(falloff::gaussian, std::numeric_limits<T>::quiet_NaN())));
    CHECK(!is_fold_free(local_translate<T>{{}, {std::numeric_limits<T>::quiet_NaN(), 0, 0}, T(1)}));
}

// ---- the formulas users know -------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("the lecture's local translation q = p + exp(-|p - c|^2 / sigma^2) t, bit for bit", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xde);
    for (int i = 0; i < 10000; ++i) {
        const vec3<T> c = g.vec3_in(T(-1), T(1)), t = g.vec3_in(T(-1), T(1)), p = g.vec3_in(T(-3), T(3));
        const T sigma = g.uniform(T(0.1), T(2));
        const vec3<T> d = p - c;
        const vec3<T> lecture = p + t * std::exp(-(dot(d, d) / (sigma * sigma)));
        CHECK(gaussian_translate(c, t, sigma).apply(p) == lecture);
        CHECK(gaussian_translate(c, t, sigma).weight(p) == std::exp(-(dot(d, d) / (sigma * sigma))));
    }
}

TEST_CASE_TEMPLATE("Blender's Simple Deform formulas: twist, taper and bend with limits", T, float, double) {
    // MOD_simpledeform.cc (geometry-formulas.md 1.5), in the modifier space (origin 0), limits [lo, hi],
    // f = factor / (hi - lo), the cut dcut = co - clamp(co) added back along the end tangent.
    rng g(0xdf);
    for (int i = 0; i < 10000; ++i) {
        const T lo = g.uniform(T(-2), T(-0.1)), hi = g.uniform(T(0.1), T(2));
        const T factor = g.uniform(T(-3), T(3));
        const T f = rate_from_total(factor, lo, hi);
        const vec3<T> p = g.vec3_in(T(-3), T(3));
        const long double F = ld(f), x = ld(p.x), y = ld(p.y), z = ld(p.z);
        const long double tol = gamma<T>(24) * (norm_ld(p) + 1) * (1 + std::fabs(F) * 3);
        auto clamp_ld = [&](long double s) { return std::fmin(std::fmax(s, ld(lo)), ld(hi)); };
        {  // Twist about Z: theta = z f, (x, y) rotated, + dcut (along z only).
            const long double th = clamp_ld(z) * F;
            const vec3<T> q = twist<T>{{0, f}, deform_axis::z, {}, lo, hi}.apply(p);
            CHECK(std::fabs(ld(q.x) - (x * std::cos(th) - y * std::sin(th))) <= tol);
            CHECK(std::fabs(ld(q.y) - (x * std::sin(th) + y * std::cos(th))) <= tol);
            CHECK(q.z == p.z);
        }
        {  // Taper along Z: s = z f, x += x s, y += y s.
            const long double s = clamp_ld(z) * F;
            const vec3<T> q = taper<T>{{1, f}, deform_axis::z, {}, lo, hi}.apply(p);
            CHECK(std::fabs(ld(q.x) - (x + x * s)) <= tol);
            CHECK(std::fabs(ld(q.y) - (y + y * s)) <= tol);
        }
        if (std::fabs(F) > 1e-3L) {  // Bend about Z (Blender skips |f| < 1e-6): length x, toward +y.
            const long double xc = clamp_ld(x), dcut = x - xc, th = xc * F;
            const long double bx = -(y - 1 / F) * std::sin(th) + std::cos(th) * dcut;
            const long double by = y * std::cos(th) + (1 - std::cos(th)) / F + std::sin(th) * dcut;
            const vec3<T> q = bend<T>{f, deform_axis::x, deform_axis::y, {}, lo, hi}.apply(p);
            const long double btol = tol + gamma<T>(8) / std::fabs(F);  // Blender's own 1/f cancellation
            CHECK(std::fabs(ld(q.x) - bx) <= btol);
            CHECK(std::fabs(ld(q.y) - by) <= btol);
            CHECK(q.z == p.z);
        }
        if (std::fabs(F) > 1e-3L) {  // Bend about X: length z, toward +y (rota: axis z, toward y).
            const long double zc = clamp_ld(z), dcut = z - zc, th = zc * F;
            const long double by = y * std::cos(th) + (1 - std::cos(th)) / F + std::sin(th) * dcut;
            const long double bz = -(y - 1 / F) * std::sin(th) + std::cos(th) * dcut;
            const vec3<T> q = bend<T>{f, deform_axis::z, deform_axis::y, {}, lo, hi}.apply(p);
            const long double btol = tol + gamma<T>(8) / std::fabs(F);
            CHECK(q.x == p.x);
            CHECK(std::fabs(ld(q.y) - by) <= btol);
            CHECK(std::fabs(ld(q.z) - bz) <= btol);
        }
    }
}

TEST_CASE_TEMPLATE("Maya-style twist: ramp from startAngle at the low bound to endAngle at the high bound", T,
                   ROTA_TEST_SCALARS) {
    const T lo = -1, hi = 3;
    const linear_profile<T> r = ramp(lo, radians(T(10)), hi, radians(T(90)));
    CHECK(std::fabs(ld(r(lo)) - ld(radians(T(10)))) <= 4 * rota_test::eps<T>);
    CHECK(std::fabs(ld(r(hi)) - ld(radians(T(90)))) <= 4 * rota_test::eps<T>);
    const twist<T> tw{r, deform_axis::y, {}, lo, hi};
    // Beyond the high bound the angle stays at endAngle: (1, 5, 0) turns by 90 degrees about y (z -> x).
    CHECK(approx_equal(tw.apply(vec3<T>{0, 5, 1}), vec3<T>{1, 5, 0}, 8 * epsilon<T>));
    CHECK(total_from_rate(r.slope, lo, hi) == r.slope * T(4));
    CHECK(std::fabs(ld(rate_from_total(radians(T(80)), lo, hi)) - ld(r.slope)) <= 4 * rota_test::eps<T>);
}

// ---- degenerate parameters ----------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("degenerate parameters have their documented results", T, ROTA_TEST_SCALARS) {
    rng g(0xe0);
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (int i = 0; i < 500; ++i) {
        const vec3<T> p = g.vec3_in(T(-3), T(3)), o = g.vec3_in(T(-1), T(1));
        const deform_axis a = axis_of(g.next());
        const std::size_t s = static_cast<std::size_t>(a);
        // Rate 0 / constant profiles: exactly the identity.
        CHECK(twist<T>{{0, 0}, a, o, T(-1), T(1)}.apply(p) == p);
        CHECK(taper<T>{{1, 0}, a, o, T(-1), T(1)}.apply(p) == p);
        CHECK(twist<T>{}.jacobian(p) == mat3<T>::identity());
        CHECK(taper<T>{}.jacobian(p) == mat3<T>::identity());
        // lo > hi: swapped.
        const T k = g.uniform(T(-1), T(1));
        CHECK(twist<T>{{0, k}, a, o, T(1), T(-1)}.apply(p) == twist<T>{{0, k}, a, o, T(-1), T(1)}.apply(p));
        CHECK(bend<T>{k, a, a, o, T(1), T(-1)}.apply(p) == bend<T>{k, a, a, o, T(-1), T(1)}.apply(p));
        CHECK(taper<T>{{1, k}, a, o, T(1), T(-1)}.jacobian(p) == taper<T>{{1, k}, a, o, T(-1), T(1)}.jacobian(p));
        // Zero-length bounds: frozen at the value at lo everywhere -> a rigid rotation about the axis.
        const T at = g.uniform(T(-1), T(1));
        const twist<T> frozen{{T(0.5), k}, a, o, at, at};
        const mat3<T> jf = frozen.jacobian(p);
        CHECK(std::fabs(ld(determinant(jf)) - 1) <= gamma<T>(8));
        CHECK(jf == frozen.jacobian(p + vec3<T>{T(0.25), T(-0.5), T(1)}));  // the same everywhere
        const bend<T> frozen_bend{k, a, a, o, at, at};
        CHECK(frozen_bend.jacobian(p) == frozen_bend.jacobian(p + vec3<T>{T(0.5), T(0.5), T(0.5)}));
        CHECK(std::fabs(ld(determinant(frozen_bend.jacobian(p))) - 1) <= gamma<T>(8));
        // Zero taper scale: the cross-section collapses onto the axis; no normal there.
        const taper<T> collapse{{0, 0}, a, o};
        const vec3<T> q = collapse.apply(p);
        CHECK(q[s] == p[s]);
        CHECK(std::fabs(ld(q[(s + 1) % 3]) - ld(o[(s + 1) % 3])) <= 2 * rota_test::eps<T> * (norm_ld(p) + norm_ld(o)));
        CHECK(deform_normal(collapse.jacobian(p), g.unit_vec3<T>()) == vec3<T>{});
        // Negative scale: a mirror through the axis, which is a half turn: det J = r^2 > 0.
        const taper<T> flip{{-1, 0}, a, o};
        CHECK(std::fabs(ld(determinant(flip.jacobian(p))) - 1) <= gamma<T>(2));
        // NaN parameters and points: NaN results.
        CHECK(!is_finite(twist<T>{{0, nan}, a, o}.apply(p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o, nan, T(1)}.apply(p)));
        CHECK(!is_finite(taper<T>{{1, k}, a, o, T(-1), nan}.apply(p)));
        CHECK(!is_finite(bend<T>{nan, a, a, o}.apply(p)));
        CHECK(!is_finite(bend<T>{k, a, a, o, nan, nan}.apply(p)));
        CHECK(!is_finite(bend<T>{k, a, a, {nan, 0, 0}}.apply(p)));
        CHECK(!is_finite(inverse(bend<T>{T(0.5), a, a, o, nan, T(1)}).apply(p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o}.apply(vec3<T>{nan, 0, 0} + p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o}.jacobian(vec3<T>{nan, nan, nan})));
        CHECK(!is_finite(bend<T>{k, a, a, o}.jacobian(vec3<T>{nan, nan, nan})));
        // An infinite point gives a non-finite result, not a crash.
        CHECK(!is_finite(bend<T>{T(0.5), a, a, o}.apply(vec3<T>{inf, inf, inf})));
    }
    // Local deformers: sigma <= 0 is the identity; +inf a rigid motion; NaN is NaN; a zero axis is the identity.
    const vec3<T> p{T(0.3), T(-0.2), T(0.5)}, c{T(0.1), T(0.1), T(0.1)}, t{1, 2, 3};
    for (falloff f : {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant}) {
        for (T sigma : {T(0), T(-1), -inf}) {
            const local_translate<T> d{c, t, sigma, f};
            CHECK(d.apply(p) == p);
            CHECK(d.jacobian(p) == mat3<T>::identity());
            CHECK(d.weight(p) == T(0));
            CHECK(local_rotate<T>{c, {0, 0, 1}, T(1), sigma, f}.apply(p) == p);
            CHECK(local_scale<T>{c, {2, 2, 2}, sigma, f}.apply(p) == p);
        }
        const local_translate<T> rigid{c, t, inf, f};
        CHECK(rigid.apply(p) == p + t);
        CHECK(rigid.jacobian(p) == mat3<T>::identity());
        CHECK(!is_finite(local_translate<T>{c, t, nan, f}.apply(p)));
        CHECK(!is_finite(local_translate<T>{c, t, nan, f}.jacobian(p)));
        CHECK(!is_finite(local_translate<T>{c, t, T(1), f}.apply(vec3<T>{nan, 0, 0})));
        CHECK(std::isnan(local_translate<T>{c, t, T(1), f}.weight(vec3<T>{nan, 0, 0})));
        CHECK(local_rotate<T>{c, {0, 0, 0}, T(1), T(1), f}.apply(p) == p);
        CHECK(local_rotate<T>{c, {0, 0, 0}, T(1), T(1), f}.jacobian(p) == mat3<T>::identity());
    }
    // The falloffs at and beyond the radius, and the cone tip.
    CHECK(local_translate<T>{{}, t, T(1), falloff::smooth}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::constant}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::constant}.weight(vec3<T>{T(0.999), 0, 0}) == T(1));
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.jacobian(vec3<T>{}) == mat3<T>::identity());
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.weight(vec3<T>{}) == T(1));
    CHECK(local_translate<T>{{}, t, T(2), falloff::linear}.weight(vec3<T>{1, 0, 0}) == T(0.5));
    // An axis value outside x, y, z acts as z.
    const twist<T> bad_axis{{0, 1}, static_cast<deform_axis>(7)};
    CHECK(bad_axis.apply(p) == twist<T>{{0, 1}, deform_axis::z}.apply(p));
    // The rate helpers: an empty or unbounded range carries no rate; ramp over an empty range is constant.
    CHECK(rate_from_total(T(1), T(2), T(2)) == T(0));
    CHECK(rate_from_total(T(1), -inf, inf) == T(0));
    CHECK(rate_from_total(T(1), T(3), T(1)) == T(0.5));
    CHECK(ramp(T(1), T(5), T(1), T(7)).slope == T(0));
    CHECK(ramp(T(1), T(5), T(1), T(7))(T(10)) == T(5));
    CHECK(std::isnan(ramp(-inf, T(0), T(1), T(1)).at_origin));
}

TEST_CASE("constexpr where C++17 allows") {
    constexpr linear_profile<double> r = ramp(0.0, 1.0, 2.0, 3.0);
    static_assert(r(1.0) == 2.0);
    static_assert(r.derivative(5.0) == 1.0);
    static_assert(rate_from_total(3.0, -1.0, 2.0) == 1.0);
    static_assert(total_from_rate(1.0, -1.0, 2.0) == 3.0);
    constexpr affine_deformer<double> a{mat4<double>::diagonal({2, 2, 2, 1})};
    constexpr auto aa = then(a, a);
    static_assert(aa.apply(vec3<double>{1, 2, 3}) == vec3<double>{4, 8, 12});
    static_assert(aa.jacobian(vec3<double>{}) == mat3<double>::diagonal({4, 4, 4}));
    static_assert(chain(a, a, a).apply(vec3<double>{1, 0, 0}) == vec3<double>{8, 0, 0});
    static_assert(std::is_trivially_copyable_v<twist<float>> && std::is_trivially_copyable_v<bend<double>> &&
                  std::is_trivially_copyable_v<local_translate<float>>);
    static_assert(std::is_aggregate_v<bend_inverse<double>> && std::is_aggregate_v<local_rotate<float>>);
    CHECK(true);
}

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
        CHECK(direct == drag.at(mouse).apply(p));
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
