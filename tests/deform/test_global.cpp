// SPDX-License-Identifier: MIT
// Tests of rota/deform/global.hpp: the Jacobians of twist, taper and bend against central finite
// differences (float and double), their invariants, the bend as rate -> 0 and its inverse, the
// lecture's bend (pivot_bend) beside Barr's, and
// Blender's and Maya's formulas.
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

TEST_CASE_TEMPLATE("Blender's Simple Deform formulas: twist, taper and bend with limits", T, float, double) {
    // Blender's source/blender/modifiers/intern/MOD_simpledeform.cc, in the modifier space (origin 0), limits [lo, hi],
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

// ---- the lecture's bend (pivot_bend) ---------------------------------------------------------------

// pivot_bend in long double from its definition: (y, z) turned by theta(clamp(y)) about x_b.
template <class T>
vec3<long double> pivot_bend_ld(const pivot_bend<T>& b, const vec3<T>& p) {
    const vec3<long double> l = bend_local(b.axis, b.toward, p - b.origin);
    const long double y_hat = std::fmin(std::fmax(l.y, ld(b.lo)), ld(b.hi));
    const long double th = ld(b.angle.at_origin) + ld(b.angle.slope) * y_hat, c = std::cos(th), s = std::sin(th);
    return {l.x, c * l.y - s * l.z, s * l.y + c * l.z};
}

TEST_CASE_TEMPLATE("pivot_bend: Jacobian against central differences (linear rate and a sine profile)", T, float,
                   double) {
    rng g(0xdb);
    const T h = fd_step<T>;
    fd_stats linear, profiled;
    for (int set = 0; set < 36; ++set) {
        const deform_axis a = axis_of(g.next());
        const deform_axis toward = axis_of(g.next());  // sometimes equal to the axis: the next axis
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T lo = g.uniform(T(-1.5), T(-0.2)), hi = g.uniform(T(0.2), T(1.5));
        const T k = g.uniform(T(-1), T(1));
        const pivot_bend<T> b{{T(0), k}, a, toward, o, lo, hi};
        const T amp = g.uniform(T(-1), T(1)), freq = g.uniform(T(-2), T(2));
        const auto prof = make_profile([amp, freq](T s) { return amp * std::sin(freq * s); },
                                       [amp, freq](T s) { return amp * freq * std::cos(freq * s); });
        const pivot_bend<T, decltype(prof)> bp{prof, a, toward, o, lo, hi};
        for (int i = 0; i < 100; ++i) {
            const vec3<T> p = g.vec3_in(T(-2), T(2));
            const vec3<long double> l = bend_local(a, toward, p - o);
            if (near_bounds(T(l.y), lo, hi, 2 * h)) continue;  // the profile has a kink at the bounds
            const long double rho = std::hypot(l.y, l.z) + 3 * ld(h);
            // F = R(theta(y)) (y, z): d^3/dy^3 = (R o theta)''' (y, z) + 3 (R o theta)'' (1, 0); linear in
            // z, constant in x. Linear theta = k y: |k|^3 rho + 3 k^2.
            const long double kk = std::fabs(ld(k));
            check_fd(
                b, p, o, [&](const vec3<T>&) { return kk * kk * kk * rho + 3 * kk * kk; }, linear);
            const long double d1 = std::fabs(ld(amp) * ld(freq)), d2 = d1 * std::fabs(ld(freq)),
                              d3 = d2 * std::fabs(ld(freq));
            check_fd(
                bp, p, o, [&](const vec3<T>&) { return rho * (d1 * d1 * d1 + 3 * d1 * d2 + d3) + 3 * (d1 * d1 + d2); },
                profiled);
        }
    }
    CHECK(linear.points >= 1000);
    CHECK(profiled.points >= 1000);
    report<T>("pivot_bend (linear)", linear);
    report<T>("pivot_bend (sine profile)", profiled);
}

TEST_CASE_TEMPLATE(
    "pivot_bend: the lecture's formula in long double, det J = 1 - k z_b, normals by the "
    "inverse transpose, the identity at rate 0",
    T, ROTA_TEST_SCALARS) {
    rng g(0xdc);
    for (int i = 0; i < 10000; ++i) {
        const deform_axis a = axis_of(g.next()), toward = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-1), T(1));
        const T k = g.uniform(T(-1), T(1)), lo = g.uniform(T(-2), T(0)), hi = g.uniform(T(0), T(2));
        const pivot_bend<T> b{{T(0), k}, a, toward, o, lo, hi};
        const vec3<T> p = g.vec3_in(T(-3), T(3));
        // The point: its x_b kept exactly, (y_b, z_b) turned, to a few ulps of |p - o| (+ o's rounding).
        const vec3<T> q = b.apply(p);
        const vec3<long double> lq = bend_local(a, toward, q - o), expected = pivot_bend_ld(b, p);
        const long double scale = norm_ld(p - o) + norm_ld(o);
        CHECK(std::fabs(lq.x - expected.x) <= gamma<T>(4) * scale);
        CHECK(std::fabs(lq.y - expected.y) <= gamma<T>(16) * scale);
        CHECK(std::fabs(lq.z - expected.z) <= gamma<T>(16) * scale);
        // It turns about x_b: the distance to that axis is kept (inside and outside the bounds).
        const vec3<long double> lp = bend_local(a, toward, p - o);
        CHECK(std::fabs(std::hypot(lq.y, lq.z) - std::hypot(lp.y, lp.z)) <= gamma<T>(16) * scale);
        // det J = 1 - k z_b inside the bounds, 1 outside.
        const mat3<T> j = b.jacobian(p);
        const bool inside = lp.y > ld(lo) && lp.y < ld(hi);
        const long double det = inside ? 1 - ld(k) * lp.z : 1;
        CHECK(std::fabs(ld(determinant(j)) - det) <= gamma<T>(32) * (1 + std::fabs(ld(k)) * scale));
        // The normal, cof(J) n, against det(J) J^-T n from the long double Jacobian.
        const pivot_bend<long double> bl{{0, ld(k)}, a, toward, to_ld(o), ld(lo), ld(hi)};
        const mat3<long double> jl = bl.jacobian(to_ld(p));
        const vec3<T> n = g.unit_vec3<T>();
        const vec3<long double> by_inverse = determinant(jl) * (transpose(inverse(jl)) * to_ld(n));
        if (std::fabs(determinant(jl)) > 0.1L) {
            CHECK(angle_ld(to_ld(deform_normal(j, n)), by_inverse) <= gamma<T>(64) * (1 + max_abs(jl)));
        }
    }
    // Exactly the identity at rate 0 and -0, and the Jacobian exactly I.
    for (int i = 0; i < 1000; ++i) {
        const vec3<T> o = g.vec3_in(T(-1), T(1)), r = g.vec3_in(T(-3), T(3));
        const pivot_bend<T> zero{{T(0), T(0)},           axis_of(g.next()),    axis_of(g.next()), o,
                                 g.uniform(T(-1), T(0)), g.uniform(T(0), T(1))};
        const pivot_bend<T> minus_zero{{T(0), -T(0)}, zero.axis, zero.toward, o};
        CHECK(zero.apply(r) == r);
        CHECK(minus_zero.apply(r) == r);
        CHECK(zero.jacobian(r) == mat3<T>::identity());
    }
    // Bad input: NaN in, NaN out.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(pivot_bend<T>{{T(0), nan}}.apply(vec3<T>{1, 2, 3})));
    CHECK(!is_finite(pivot_bend<T>{{T(0), T(0.5)}}.apply(vec3<T>{nan, 0, 0})));
    CHECK(!is_finite(pivot_bend<T>{{T(0), T(0.5)}}.jacobian(vec3<T>{0, 0, nan})));
}

TEST_CASE("pivot_bend and Barr's bend with the same angles: the neutral line a spiral, not a circle") {
    // rota-deform's demo bar (1 x 1 x 4 about the origin, z from -2 to 2) bent by 90 degrees in total
    // over its length toward x, about its centre, both ways; the lecture's pivot_bend and Barr's bend
    // agree at the origin only.
    const double k = radians(90.0) / 4;
    const bend<double> barr{k, deform_axis::z, deform_axis::x, {}, -2, 2};
    const pivot_bend<double> lecture{{0, k}, deform_axis::z, deform_axis::x, {}, -2, 2};
    double worst = 0, worst_axis = 0;
    for (int i = 0; i <= 40; ++i)
        for (int u = -1; u <= 1; u += 2)
            for (int v = -1; v <= 1; v += 2) {
                const vec3d corner{0.5 * u, 0.5 * v, -2 + 0.1 * i};
                worst = std::fmax(worst, length(barr.apply(corner) - lecture.apply(corner)));
                const vec3d on_axis{0, 0, corner.z};
                worst_axis = std::fmax(worst_axis, length(barr.apply(on_axis) - lecture.apply(on_axis)));
            }
    CHECK(barr.apply(vec3d{0.3, 0.2, 0}) == lecture.apply(vec3d{0.3, 0.2, 0}));
    // Barr keeps the neutral line's length (an arc of radius 1/k); the pivot bend moves z = 2 to
    // (2 sin(pi/4), 0, 2 cos(pi/4)): the same distance from the centre, a different point.
    CHECK(worst_axis > 0.3);
    MESSAGE("demo bar, 90 degrees in total: the bends differ by up to ", worst, " (", worst_axis, " on the axis)");
}
