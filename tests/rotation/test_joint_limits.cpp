// SPDX-License-Identifier: MIT
// Tests of rota/rotation/joint_limits.hpp against rotations built in long double from known swing and
// twist parameters (q = swing(theta, toward d) * twist(phi) about a): twist_angle and swing_angle give
// phi and theta back; clamp_twist against the brute-force nearer end of the range around the circle;
// clamp_swing against the same tilt direction at the cone angle (circular) and against the nearest
// point of the ellipse found by a root of the orthogonality condition (elliptical); unchanged inputs
// inside the limits; the clamps commute; degenerate and bad input.
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/rotation/joint_limits.hpp>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::ld;
using rota_test::rng;
using rota_test::rotation_angle_between;

namespace {
using vld = vec3<long double>;
using qld = quat<long double>;
constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

long double wrap_ld(long double a) {
    return std::remainder(a, 2 * pi_ld);
}

qld about(const vld& n, long double angle) {
    return qld::from_parts(n * std::sin(angle / 2), std::cos(angle / 2));
}

// A joint: unit twist axis a, a unit tilt direction d perpendicular to a, a swing theta toward d and
// a twist phi: q = swing * twist, built in long double.
struct joint {
    vld a, d;
    long double theta, phi;
    qld swing() const { return about(normalize(cross(a, d)), theta); }
    qld twist() const { return about(a, phi); }
    qld q() const { return swing() * twist(); }
};
template <class T>
joint random_joint(rng& g, long double max_theta) {
    joint j;
    j.a = cast<long double>(g.unit_vec3<T>());
    j.d = normalize(cross(j.a, cast<long double>(g.unit_vec3<T>())));
    j.theta = g.uniform(0.0L, max_theta);
    j.phi = g.uniform(-pi_ld, pi_ld);
    return j;
}

// The tilt coordinates of a unit q about a in the frame (e1, e2): a' = q a, the tilt angle from a to
// a' times the tilt direction, independently of swing_twist.
vec2<long double> tilt_of(const qld& q, const vld& a, const vld& e1, const vld& e2) {
    const vld moved = rotate(normalize(q), a);
    const vld perpendicular = moved - dot(moved, a) * a;
    const long double theta = std::atan2(length(perpendicular), dot(moved, a));
    if (length(perpendicular) == 0) return {0, 0};
    const vld d = normalize(perpendicular);
    return {theta * dot(d, e1), theta * dot(d, e2)};
}

// The point of the ellipse (L1 cos t, L2 sin t) nearest to y, for y outside: the grid point of least
// distance, then bisection on the orthogonality condition (P(t) - y) . P'(t) = 0 around it.
vec2<long double> nearest_on_ellipse_ld(long double l1, long double l2, vec2<long double> y) {
    // The nearest point of an axis-aligned ellipse lies in y's quadrant (reflecting a point of
    // another quadrant across the axis brings it nearer), so the scan covers that quadrant only.
    const long double sx = y.x < 0 ? -1 : 1, sy = y.y < 0 ? -1 : 1;
    const vec2<long double> yq{std::fabs(y.x), std::fabs(y.y)};
    const auto point = [&](long double t) { return vec2<long double>{l1 * std::cos(t), l2 * std::sin(t)}; };
    const auto g = [&](long double t) {
        const vec2<long double> p = point(t);
        return (p.x - yq.x) * (-l1 * std::sin(t)) + (p.y - yq.y) * (l2 * std::cos(t));
    };
    const int n = 1024;
    const long double step = pi_ld / 2 / n;
    long double best = 0, best_d = std::numeric_limits<long double>::infinity();
    for (int i = 0; i <= n; ++i) {
        const long double t = step * i;
        const vec2<long double> p = point(t);
        const long double dist = std::hypot(p.x - yq.x, p.y - yq.y);
        if (dist < best_d) best_d = dist, best = t;
    }
    long double lo = std::fmax(best - step, 0.0L), hi = std::fmin(best + step, pi_ld / 2);
    if (g(lo) > 0) std::swap(lo, hi);  // g < 0 at lo, > 0 at hi around the minimum
    for (int i = 0; i < 80; ++i) {     // 80 halvings of a 2^-9 bracket: below long double's ulp
        const long double mid = (lo + hi) / 2;
        (g(mid) < 0 ? lo : hi) = mid;
    }
    const vec2<long double> p = point((lo + hi) / 2);
    return {sx * p.x, sy * p.y};
}
}  // namespace

TEST_CASE_TEMPLATE("twist_angle and swing_angle give the twist and swing a rotation was built from; 10^4 joints", T,
                   float, double) {
    rng g(0x3a01);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_twist = 0, worst_swing = 0;
    for (int i = 0; i < 10000; ++i) {
        const joint j = random_joint<T>(g, pi_ld - 0.05L);
        const quat<T> q = cast<T>(j.q());
        const vec3<T> a = cast<T>(j.a);
        // q and a rounded and normalised: |dq| <= 4u, |da| <= 2u; p = s . a within 9u, w within 4u;
        // 2 atan2(p, w) moves by 2 |d(p, w)| / |(p, w)| with |(p, w)| = cos(theta / 2): 26u / cos + 2u.
        const long double twist_bound = (26 / std::cos(j.theta / 2) + 2) * u;
        const long double te = std::fabs(wrap_ld(ld(twist_angle(q, a)) - j.phi));
        worst_twist = std::fmax(worst_twist, te / twist_bound);
        CHECK(te <= twist_bound);
        // |s - p a| within 18u and |(p, w)| within 13u: the angle within 2 * 18u + 2u.
        const long double se = std::fabs(ld(swing_angle(q, a)) - j.theta);
        worst_swing = std::fmax(worst_swing, se / (38 * u));
        CHECK(se <= 38 * u);
        // The same twist as swing_twist's, and invariant under the sign and length of q and axis.
        const swing_twist_result<T> st = swing_twist(q, a);
        CHECK(std::fabs(wrap_ld(ld(twist_angle(q, a)) - 2 * std::atan2(ld(dot(vector_part(st.twist), normalize(a))),
                                                                       ld(st.twist.w)))) <= twist_bound);
        CHECK(twist_angle(-q, a) == twist_angle(q, a));
        CHECK(std::fabs(ld(twist_angle(q * T(3), a * T(2))) - ld(twist_angle(q, a))) <= twist_bound);
        const T ta = twist_angle(q, a);
        CHECK(ta > -pi<T>);
        CHECK(ta <= pi<T>);
    }
    MESSAGE("twist_angle: worst error / bound = " << double(worst_twist)
                                                  << "; swing_angle: worst error / bound = " << double(worst_swing));
}

TEST_CASE_TEMPLATE("clamp_twist: the nearer end of the range around the circle, the swing kept; 10^4 joints", T, float,
                   double) {
    rng g(0x3a02);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    int clamped = 0;
    for (int i = 0; i < 10000; ++i) {
        const joint j = random_joint<T>(g, pi_ld - 0.05L);
        const quat<T> q = cast<T>(j.q());
        const vec3<T> a = cast<T>(j.a);
        const T lo = g.uniform(T(-4), T(3)), hi = lo + g.uniform(T(0), T(6.2));
        const long double bound = (26 / std::cos(j.theta / 2) + 2) * u;
        // Brute force: inside (modulo 2 pi) keeps phi; else the end at the smaller circular distance.
        const long double offset = std::fmod(std::fmod(j.phi - ld(lo), 2 * pi_ld) + 2 * pi_ld, 2 * pi_ld);
        const long double width = ld(hi) - ld(lo);
        if (std::fabs(offset - width) <= bound || offset <= bound || 2 * pi_ld - offset <= bound) continue;
        long double target = j.phi;
        if (offset > width) {
            const long double to_lo = std::fabs(wrap_ld(j.phi - ld(lo))), to_hi = std::fabs(wrap_ld(j.phi - ld(hi)));
            if (std::fabs(to_lo - to_hi) <= bound) continue;  // a tie up to rounding
            target = to_lo < to_hi ? ld(lo) : ld(hi);
            ++clamped;
        }
        const quat<T> r = clamp_twist(q, a, lo, hi);
        joint expected = j;
        expected.phi = target;
        const long double err = rotation_angle_between(r, expected.q());
        const long double rb = bound + 16 * u;  // the rebuilt swing * twist: one product, one normalisation
        worst = std::fmax(worst, err / rb);
        CHECK(err <= rb);
        if (target == j.phi) CHECK(r == normalize(q));  // inside: unchanged
        CHECK(std::fabs(ld(swing_angle(r, a)) - j.theta) <= 38 * u + rb);
    }
    MESSAGE(clamped << " clamped; worst error / bound = " << double(worst));
    CHECK(clamped > 2000);
}

TEST_CASE_TEMPLATE("clamp_swing (circular cone): the same tilt direction at the cone angle, the twist kept", T, float,
                   double) {
    rng g(0x3a03);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 10000; ++i) {
        const joint j = random_joint<T>(g, pi_ld - 0.05L);
        const quat<T> q = cast<T>(j.q());
        const vec3<T> a = cast<T>(j.a);
        const T limit = g.uniform(T(0), T(3));
        if (std::fabs(j.theta - ld(limit)) <= 64 * u) continue;
        const quat<T> r = clamp_swing(q, a, limit);
        joint expected = j;
        expected.theta = std::fmin(j.theta, ld(limit));
        // The twist as above (26u / cos), the swing's axis from its vector part, the rebuilt product.
        const long double bound = (26 / std::cos(j.theta / 2) + 32) * u;
        const long double err = rotation_angle_between(r, expected.q());
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        if (j.theta < ld(limit)) CHECK(r == normalize(q));
        CHECK(ld(swing_angle(r, a)) <= ld(limit) + 38 * u + bound);
    }
    MESSAGE("circular clamp_swing: worst error / bound = " << double(worst));
    // A limit of pi or more admits every swing; the limit 0 leaves the twist only.
    const quat<T> q = rotation_x(T(2.5)) * rotation_z(T(0.7));
    const vec3<T> z{0, 0, 1};
    CHECK(clamp_swing(q, z, pi<T>) == normalize(q));
    CHECK(rotation_angle_between(clamp_swing(q, z, T(0)), rotation_z(T(0.7))) <= 64 * u);
}

TEST_CASE_TEMPLATE("clamp_swing (elliptical cone): the nearest point of the ellipse in tilt coordinates", T, float,
                   double) {
    rng g(0x3a04);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    int clamped = 0;
    for (int i = 0; i < 5000; ++i) {
        const joint j = random_joint<T>(g, pi_ld - 0.1L);
        const quat<T> q = cast<T>(j.q());
        const vec3<T> a = cast<T>(j.a);
        const vec3<T> reference = g.unit_vec3<T>();
        const T l1 = g.uniform(T(0.05), T(2.5)), l2 = g.uniform(T(0.05), T(2.5));
        const vld al = normalize(cast<long double>(a));
        const vld ref = cast<long double>(reference);
        const vld e1 = normalize(ref - dot(ref, al) * al), e2 = cross(al, e1);
        const vec2<long double> x = tilt_of(j.q(), al, e1, e2);
        const long double level = std::hypot(x.x / ld(l1), x.y / ld(l2));
        if (std::fabs(level - 1) <= 1e-4L) continue;  // on the boundary up to rounding: either answer
        const quat<T> r = clamp_swing(q, a, reference, l1, l2);
        // The swing's rotation vector within 26u / cos(theta / 2) + 16u theta; the nearest point is a
        // projection onto a convex set (1-Lipschitz); Eberly's root to the last bit (a few u |x|); the
        // rebuilt rotation and the measurement through rotate(r, a): 16u.
        const long double bound = (26 / std::cos(j.theta / 2) + 16 * j.theta + 8 * (ld(l1) + ld(l2)) + 16) * u;
        const vec2<long double> y = tilt_of(cast<long double>(r), al, e1, e2);
        if (level < 1) {
            CHECK(r == normalize(q));
            continue;
        }
        ++clamped;
        const vec2<long double> expected = nearest_on_ellipse_ld(ld(l1), ld(l2), x);
        const long double err = std::hypot(y.x - expected.x, y.y - expected.y);
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        // The twist is kept.
        CHECK(std::fabs(wrap_ld(ld(twist_angle(r, a)) - j.phi)) <= 2 * (26 / std::cos(j.theta / 2) + 2) * u + bound);
    }
    MESSAGE(clamped << " clamped; worst error / bound = " << double(worst));
    CHECK(clamped > 1000);
    // Equal limits: the circular cone. A zero limit: the axis may tilt only toward the other direction.
    const quat<T> q = rotation_x(T(1.2)) * rotation_y(T(0.9)) * rotation_z(T(0.4));
    const vec3<T> z{0, 0, 1}, x{1, 0, 0};
    CHECK(rotation_angle_between(clamp_swing(q, z, x, T(0.5), T(0.5)), clamp_swing(q, z, T(0.5))) <= 64 * u);
    const quat<T> flat = clamp_swing(q, z, x, T(0), T(1));
    const vld tilted = rotate(normalize(cast<long double>(flat)), vld{0, 0, 1});
    CHECK(std::fabs(tilted.x) <= 64 * u);  // no tilt toward e1 = x
}

TEST_CASE_TEMPLATE("joint limits: the clamps commute; zero axis, zero and NaN quaternions, bad limits", T, float,
                   double) {
    rng g(0x3a05);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 2000; ++i) {
        const joint j = random_joint<T>(g, pi_ld - 0.1L);
        const quat<T> q = cast<T>(j.q());
        const vec3<T> a = cast<T>(j.a);
        const quat<T> ts = clamp_swing(clamp_twist(q, a, T(-0.5), T(0.5)), a, T(0.8));
        const quat<T> st = clamp_twist(clamp_swing(q, a, T(0.8)), a, T(-0.5), T(0.5));
        CHECK(rotation_angle_between(ts, st) <= 4 * (26 / std::cos(j.theta / 2) + 32) * u);
    }
    const T nan = rota_test::nan_v<T>(), inf = std::numeric_limits<T>::infinity();
    const quat<T> q = normalize(quat<T>{1, 2, 3, 4});
    const vec3<T> z{0, 0, 1}, zero{};
    CHECK(twist_angle(q, zero) == 0);
    CHECK(swing_angle(q, zero) == angle(q));
    CHECK(clamp_twist(q, zero, T(-0.1), T(0.1)) == normalize(q));
    CHECK(clamp_swing(q, zero, T(0.1)) == normalize(q));
    CHECK(clamp_swing(q, zero, vec3<T>{1, 0, 0}, T(0.1), T(0.2)) == normalize(q));
    CHECK(twist_angle(quat<T>{0, 0, 0, 0}, z) == 0);
    CHECK(clamp_twist(quat<T>{0, 0, 0, 0}, z, T(-1), T(1)) == quat<T>{});
    CHECK(clamp_twist(q, z, -inf, T(0)) == normalize(q));  // an infinite end admits every twist
    CHECK(clamp_twist(q, z, T(-4), T(4)) == normalize(q));
    CHECK(std::isnan(twist_angle(quat<T>{nan, 0, 0, 1}, z)));
    CHECK(std::isnan(swing_angle(q, vec3<T>{nan, 0, 0})));
    CHECK(all_nan(clamp_twist(q, z, T(1), T(-1))));
    CHECK(all_nan(clamp_twist(q, z, nan, T(1))));
    CHECK(all_nan(clamp_twist(quat<T>{nan, 0, 0, 1}, z, T(-1), T(1))));
    CHECK(all_nan(clamp_swing(q, z, T(-0.1))));
    CHECK(all_nan(clamp_swing(q, z, nan)));
    CHECK(all_nan(clamp_swing(quat<T>{nan, 0, 0, 1}, z, T(1))));
    CHECK(all_nan(clamp_swing(q, z, vec3<T>{1, 0, 0}, T(-1), T(1))));
    CHECK(all_nan(clamp_swing(q, z, vec3<T>{nan, 0, 0}, T(1), T(1))));
    // A reference along the axis: e1 = any_perpendicular(axis).
    CHECK(clamp_swing(q, z, z, T(0.3), T(0.6)) == clamp_swing(q, z, any_perpendicular(z), T(0.3), T(0.6)));
    // A swing of exactly pi: no unique twist (0), the clamps still give unit rotations.
    const quat<T> half = rotation_x(pi<T>) * rotation_z(T(0.3));
    CHECK(std::fabs(ld(swing_angle(half, z)) - pi_ld) <= 64 * u);
    CHECK(std::fabs(ld(length(cast<long double>(clamp_twist(half, z, T(0.5), T(1))))) - 1) <= 4 * u);
    CHECK(std::fabs(ld(length(cast<long double>(clamp_swing(half, z, T(1))))) - 1) <= 4 * u);
}
