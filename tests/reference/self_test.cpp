// SPDX-License-Identifier: MIT
// tests/reference/self_test.cpp: checks rota_ref against itself at high precision (identities,
// round trips, two formulas for one quantity, analytic against finite-difference Jacobians), for
// R = long double and R = rota_ref::hp. A standalone program: exit status 0 when every check passes.
//
//   g++ -std=gnu++17 -O1 -Wall -Wextra -Itests tests/reference/self_test.cpp -lquadmath -o /tmp/ref_self_test
//   /tmp/ref_self_test
//
// Each check records its largest residual; the table printed at the end gives it in absolute terms
// and in units of the precision's epsilon, with the tolerance it was held to.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

#include "reference/reference.hpp"

// The checks live in a namespace nested in rota_ref, so unqualified abs, sin, ... find rota_ref's
// overloads before the global C ones (with `using namespace rota_ref` at global scope, abs(long
// double) would be ambiguous between ::abs and rota_ref::abs).
namespace rota_ref::self_test {
namespace {

// ---- bookkeeping ------------------------------------------------------------------------------------

struct record {
    long double worst = 0;
    long double tol = 0;
    long double eps = 0;
    long count = 0;
    long failed = 0;
};

struct checker {
    std::string precision;
    std::map<std::string, record> rows;
    long failures = 0;

    explicit checker(std::string name) : precision(std::move(name)) {}

    template <class R>
    void check(const std::string& name, R residual, R tol) {
        record& r = rows[name];
        r.tol = static_cast<long double>(tol);
        r.eps = static_cast<long double>(epsilon<R>());
        ++r.count;
        const bool ok = !(residual > tol) && !isnan(residual);
        if (isnan(residual) || static_cast<long double>(residual) > r.worst)
            r.worst = static_cast<long double>(residual);
        if (!ok) {
            ++r.failed;
            ++failures;
            if (r.failed <= 3)
                std::printf("FAIL [%s] %s: residual %.3Lg > tol %.3Lg\n", precision.c_str(), name.c_str(),
                            static_cast<long double>(residual), static_cast<long double>(tol));
        }
    }
    template <class R>
    void require(const std::string& name, bool ok) {
        check<R>(name, ok ? R(0) : R(1), R(0.5));
    }
    void print() const {
        std::printf("\n== %s ==\n%-52s %8s %12s %10s %12s\n", precision.c_str(), "check", "cases", "worst", "worst/eps",
                    "tol");
        for (const auto& [name, r] : rows)
            std::printf("%-52s %8ld %12.3Lg %10.3Lg %12.3Lg%s\n", name.c_str(), r.count, r.worst, r.worst / r.eps,
                        r.tol, r.failed ? "  FAILED" : "");
    }
};

// splitmix64 (Steele, Lea & Flood, "Fast Splittable Pseudorandom Number Generators", OOPSLA 2014).
struct rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [lo, hi) with 128 random bits (enough for binary128's 113).
    template <class R>
    R uniform(R lo, R hi) {
        const R two64 = R(18446744073709551616.0L);
        const R u = (R(next()) + R(next()) / two64) / two64;
        return lo + (hi - lo) * u;
    }
    template <class R>
    v3<R> vec(R lo, R hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    template <class R>
    v3<R> unit() {
        for (;;) {
            const v3<R> v = vec(R(-1), R(1));
            const R n = norm(v);
            if (n > R(0.1) && n < R(1)) return v / n;
        }
    }
    template <class R>
    q4<R> unit_quat() {
        for (;;) {
            const q4<R> q{uniform(R(-1), R(1)), uniform(R(-1), R(1)), uniform(R(-1), R(1)), uniform(R(-1), R(1))};
            const R n = norm(q);
            if (n > R(0.1) && n < R(1)) return (R(1) / n) * q;
        }
    }
    template <class R>
    m3<R> matrix(R lo, R hi) {
        return from_rows(vec(lo, hi), vec(lo, hi), vec(lo, hi));
    }
    template <class R>
    m3<R> rotation() {
        return to_matrix(unit_quat<R>());
    }
};

template <class R>
R dist(const v3<R>& a, const v3<R>& b) {
    return norm(a - b);
}
template <class R>
R dist(const q4<R>& a, const q4<R>& b) {
    return norm(a - b);
}
// Distance between quaternions up to sign.
template <class R>
R dist_pm(const q4<R>& a, const q4<R>& b) {
    return min(norm(a - b), norm(a + b));
}
template <class R, std::size_t N>
R dist(const matn<R, N>& a, const matn<R, N>& b) {
    return frobenius(a - b);
}
template <class R>
R orthonormality(const m3<R>& m) {
    return frobenius(mul(transpose(m), m) - identity3<R>());
}

// ---- Euler angles -----------------------------------------------------------------------------------

template <class R>
void test_euler(checker& c, rng& g) {
    const R eps = epsilon<R>(), p = pi<R>();
    // Active elementary rotations: Rz takes x to y, Rx takes y to z, Ry takes z to x.
    c.check("elementary: Rz(pi/2) x = y, Rx y = z, Ry z = x",
            max(dist(mul(rot_z(p / R(2)), basis<R>(0)), basis<R>(1)),
                max(dist(mul(rot_x(p / R(2)), basis<R>(1)), basis<R>(2)),
                    dist(mul(rot_y(p / R(2)), basis<R>(2)), basis<R>(0)))),
            R(4) * eps);
    for (std::size_t oi = 0; oi < order_count; ++oi) {
        const order o = order_from_index(oi);
        for (int k = 0; k < 100; ++k) {
            const v3<R> a = g.vec(-p, p);
            const m3<R> m = euler_matrix(a, o);
            c.check("euler: |R^T R - I| (24 orders)", orthonormality(m), R(16) * eps);
            c.check("euler: |det R - 1| (24 orders)", abs(det(m) - R(1)), R(16) * eps);
            c.check("euler: euler_quat == euler_matrix", dist(to_matrix(euler_quat(a, o)), m), R(32) * eps);
            c.check("euler: intrinsic abc == extrinsic cba reversed",
                    dist(euler_matrix(v3<R>{a.z, a.y, a.x}, reversed(o)), m), R(16) * eps);
            c.check("euler: lock distance from angles == from matrix", abs(lock_distance(a, o) - lock_distance(m, o)),
                    R(64) * eps);
        }
        // At the lock the matrix depends on a0 + a2 or a0 - a2 only, and both distances are ~0.
        for (int k = 0; k < 20; ++k) {
            v3<R> a = g.vec(-p, p);
            const R lock_value = is_proper_euler(o) ? (k % 2 ? p : R(0)) : (k % 2 ? p / R(2) : -p / R(2));
            a.y = lock_value;
            const m3<R> m = euler_matrix(a, o);
            const R d = g.uniform(R(-1), R(1));
            const R plus = dist(euler_matrix(v3<R>{a.x + d, a.y, a.z + d}, o), m);
            const R minus = dist(euler_matrix(v3<R>{a.x + d, a.y, a.z - d}, o), m);
            c.check("euler lock: one combination of a0, a2 is free", min(plus, minus), R(32) * eps);
            c.check("euler lock: distance from angles", lock_distance(a, o), R(4) * eps);
            c.check("euler lock: distance from matrix", lock_distance(m, o), R(16) * eps);
            c.require<R>("euler lock: is_gimbal_lock", is_gimbal_lock(a, o, R(8) * eps));
        }
    }
    // Closed forms (written out by hand): extrinsic xyz = Rz(c) Ry(b) Rx(a), intrinsic xyz =
    // Rx(a) Ry(b) Rz(c), entries written out by hand.
    for (int k = 0; k < 100; ++k) {
        const v3<R> a = g.vec(-p, p);
        const R sa = sin(a.x), ca = cos(a.x), sb = sin(a.y), cb = cos(a.y), sc = sin(a.z), cc = cos(a.z);
        const m3<R> e = euler_matrix(a, order::extrinsic_xyz);
        const R ext = max(max(abs(e(2, 0) + sb), abs(e(0, 0) - cb * cc)),
                          max(abs(e(1, 0) - cb * sc), max(abs(e(2, 1) - cb * sa), abs(e(2, 2) - cb * ca))));
        c.check("euler: extrinsic_xyz closed-form entries", ext, R(8) * eps);
        const m3<R> i = euler_matrix(a, order::intrinsic_xyz);
        const R in = max(max(abs(i(0, 2) - sb), abs(i(0, 0) - cb * cc)),
                         max(abs(i(0, 1) + cb * sc), max(abs(i(1, 2) + cb * sa), abs(i(2, 2) - cb * ca))));
        c.check("euler: intrinsic_xyz closed-form entries", in, R(8) * eps);
        const m3<R> z = euler_matrix(a, order::extrinsic_zxz);  // Rz(c) Rx(b) Rz(a): (2,2) = cos b
        c.check("euler: extrinsic_zxz (2,2) = cos a1, (2,0) = sin a1 sin a0",
                max(abs(z(2, 2) - cb), abs(z(2, 0) - sb * sa)), R(8) * eps);
    }
}

// ---- axis-angle, quaternions -------------------------------------------------------------------------

template <class R>
void test_axis_angle(checker& c, rng& g) {
    const R eps = epsilon<R>(), p = pi<R>();
    for (int k = 0; k < 1000; ++k) {
        const v3<R> n = g.template unit<R>();
        const R a = g.uniform(R(-2) * p, R(2) * p);
        const v3<R> v = g.vec(R(-1), R(1));
        const m3<R> m = axis_angle_matrix(n, a);
        const q4<R> q = axis_angle_quat(n, a);
        c.check("axis-angle: Rodrigues == matrix * v", dist(rotate(n, a, v), mul(m, v)), R(16) * eps);
        c.check("axis-angle: Rodrigues == q v q*", dist(rotate(n, a, v), rotate(q, v)), R(16) * eps);
        c.check("axis-angle: to_matrix(quat) == matrix", dist(to_matrix(q), m), R(16) * eps);
        c.check("axis-angle: |R^T R - I|, axis fixed", max(orthonormality(m), dist(mul(m, n), n)), R(32) * eps);
        c.check("axis-angle: exp of (a/2) n == quat", dist(exp(make_quat((a / R(2)) * n, R(0))), q), R(16) * eps);
        const R b = g.uniform(R(-1), R(1)) * p;  // in (-pi, pi)
        const q4<R> qb = axis_angle_quat(n, b);
        c.check("axis-angle: quat_angle == |angle|", abs(quat_angle(qb) - abs(b)), R(16) * eps);
        c.check("axis-angle: quat_axis == sign(angle) n", dist(quat_axis(qb), (b < R(0) ? R(-1) : R(1)) * n),
                R(16) * eps / abs(sin(b / R(2))));
        const v3<R> r = b * n;
        c.check("rotvec: quat_rotvec(rotvec_quat(r)) == r", dist(quat_rotvec(rotvec_quat(r)), r), R(32) * eps);
        c.check("rotvec: rotvec_quat == axis_angle_quat", dist(rotvec_quat(r), qb), R(8) * eps);
    }
    // Tiny rotation vectors keep their relative accuracy.
    const v3<R> tiny = R(1e-30L) * g.template unit<R>();
    c.check("rotvec: tiny r (1e-30) relative round trip", dist(quat_rotvec(rotvec_quat(tiny)), tiny) / norm(tiny),
            R(16) * eps);
    c.require<R>("rotvec: zero", norm(quat_rotvec(rotvec_quat(v3<R>{R(0), R(0), R(0)}))) == R(0));
}

template <class R>
void test_quaternions(checker& c, rng& g) {
    const R eps = epsilon<R>(), p = pi<R>();
    const q4<R> i{R(1), R(0), R(0), R(0)}, j{R(0), R(1), R(0), R(0)}, k{R(0), R(0), R(1), R(0)};
    const q4<R> minus_one{R(0), R(0), R(0), R(-1)};
    c.check("quat: Hamilton ij = k, jk = i, ki = j, i^2 = j^2 = k^2 = ijk = -1",
            max(max(dist(i * j, k), dist(j * k, i)),
                max(max(dist(k * i, j), dist(i * i, minus_one)),
                    max(dist(j * j, minus_one), max(dist(k * k, minus_one), dist(i * j * k, minus_one))))),
            R(0));
    for (int n = 0; n < 1000; ++n) {
        const q4<R> q1 = g.template unit_quat<R>(), q2 = g.template unit_quat<R>();
        const R s1 = g.uniform(R(0.1), R(10)), s2 = g.uniform(R(0.1), R(10));
        const q4<R> n1 = s1 * q1, n2 = s2 * q2;  // not unit
        const v3<R> v = g.vec(R(-1), R(1));
        c.check("quat: to_matrix(q1 q2) == to_matrix(q1) to_matrix(q2) (non-unit)",
                dist(to_matrix(n1 * n2), mul(to_matrix(n1), to_matrix(n2))), R(32) * eps);
        c.check("quat: rotate(q, v) == to_matrix(q) v (non-unit)", dist(rotate(n1, v), mul(to_matrix(n1), v)),
                R(32) * eps);
        c.check("quat: |to_matrix^T to_matrix - I| (non-unit)", orthonormality(to_matrix(n1)), R(16) * eps);
        c.check("quat: from_matrix(to_matrix(q)) == +-q", dist_pm(from_matrix(to_matrix(q1)), q1), R(16) * eps);
        c.require<R>("quat: from_matrix is canonical", from_matrix(to_matrix(q1)).w >= R(0));
        c.check("quat: exp(log q) == q (non-unit)", dist(exp(log(n1)), n1) / norm(n1), R(32) * eps);
        const q4<R> pure{g.uniform(R(-1), R(1)), g.uniform(R(-1), R(1)), g.uniform(R(-1), R(1)),
                         g.uniform(R(-2), R(2))};
        c.check("quat: log(exp p) == p (|vec p| < pi)", dist(log(exp(pure)), pure), R(32) * eps);
        const q4<R> h = pow(q1, R(0.5));
        c.check("quat: pow(q, 1/2)^2 == q, pow(q, 1) == q", max(dist(h * h, q1), dist(pow(q1, R(1)), q1)), R(32) * eps);
        c.check("quat: pow(q, t) pow(q, u) == pow(q, t + u)",
                dist(pow(q1, R(3) / R(10)) * pow(q1, R(-17) / R(10)), pow(q1, R(-14) / R(10))), R(32) * eps);
        const R ang = angle_between(q1, q2);
        c.check("quat: angle_between == quat_angle(q1* q2)", abs(ang - quat_angle(conjugate(q1) * q2)), R(64) * eps);
        c.check("quat: angle_between(q) == angle_between(matrices)",
                abs(ang - angle_between(to_matrix(q1), to_matrix(q2))), R(64) * eps);
        c.check("quat: angle_between(q1, -q2) == angle_between(q1, q2); (q, -q) = 0",
                max(abs(angle_between(q1, -q2) - ang), angle_between(q1, -q1)), R(16) * eps);
        c.check("quat: angle_between scale-invariant", abs(angle_between(n1, n2) - ang), R(64) * eps);
    }
    // Shepperd's four branches (w, x, y, z largest), including half-turns (w = 0).
    for (std::size_t axis = 0; axis < 3; ++axis)
        for (int n = 0; n < 50; ++n) {
            v3<R> ax = R(0.05) * g.vec(R(-1), R(1));
            set(ax, axis, R(1));
            const R angle = p - g.uniform(R(0), R(1e-3L)) * R(n % 2);  // pi exactly or just below
            const q4<R> q = axis_angle_quat(ax, angle);
            c.check("quat: from_matrix near/at half-turns (x, y, z branches)", dist_pm(from_matrix(to_matrix(q)), q),
                    R(16) * eps);
        }
    c.check("quat: from_matrix(I) == identity", dist(from_matrix(identity3<R>()), identity_quat<R>()), R(0));
    // Small angles keep their relative accuracy.
    const q4<R> q1 = g.template unit_quat<R>();
    const R small = R(1e-20L);
    const q4<R> q2 = q1 * axis_angle_quat(g.template unit<R>(), small);
    c.check("quat: angle_between at 1e-20 rad (absolute)", abs(angle_between(q1, q2) - small), R(16) * eps);
    c.check("quat: angle_between(matrices) at 1e-20 rad (absolute)",
            abs(angle_between(to_matrix(q1), to_matrix(q2)) - small), R(16) * eps);
}

// ---- interpolation ----------------------------------------------------------------------------------

template <class R>
void test_interpolation(checker& c, rng& g) {
    const R eps = epsilon<R>();
    for (int n = 0; n < 500; ++n) {
        const q4<R> q1 = g.template unit_quat<R>(), q2 = g.template unit_quat<R>();
        const q4<R> q2s = short_side(q1, q2);
        c.check("slerp: t = 0 gives q1, t = 1 gives q2'",
                max(dist(slerp(q1, q2, R(0)), q1), dist(slerp(q1, q2, R(1)), q2s)), R(4) * eps);
        const R total = angle_between(q1, q2);
        for (int s = 0; s < 10; ++s) {
            const R t0 = R(s) / R(10), t1 = R(s + 1) / R(10);
            const R step = angle_between(slerp(q1, q2, t0), slerp(q1, q2, t1));
            c.check("slerp: constant angular speed (10 steps)", abs(step - total / R(10)), R(64) * eps);
        }
        const R t = g.uniform(R(-1), R(2));
        const q4<R> s = slerp(q1, q2, t);
        c.check("slerp: unit length (t in [-1, 2])", abs(norm(s) - R(1)), R(8) * eps);
        c.check("slerp: == q1 (q1^-1 q2')^t (t in [-1, 2])", dist(s, slerp_pow(q1, q2, t)), R(64) * eps);
        c.check("slerp: extrapolated angle == |t| * total",
                abs(angle_between(q1, s) - min(abs(t) * total, R(2) * pi<R>() - abs(t) * total)), R(64) * eps);
        // slerp_no_flip follows the arc to q2 as given: q1 (q1^-1 q2)^t with the principal log.
        const q4<R> nf = slerp_no_flip(q1, q2, t);
        c.check("slerp_no_flip: == q1 (q1^-1 q2)^t", dist(nf, q1 * pow(inverse(q1) * q2, t)), R(64) * eps);
        c.check("slerp_no_flip: t = 1 gives q2 as given", dist(slerp_no_flip(q1, q2, R(1)), q2), R(4) * eps);
        // nlerp: unit, on the same great arc as slerp, same endpoints.
        const R tn = g.uniform(R(0), R(1));
        const q4<R> nl = nlerp(q1, q2, tn);
        c.check("nlerp: unit length", abs(norm(nl) - R(1)), R(4) * eps);
        c.check("nlerp: endpoints q1, q2'", max(dist(nlerp(q1, q2, R(0)), q1), dist(nlerp(q1, q2, R(1)), q2s)),
                R(4) * eps);
        if (total > R(1e-3L)) {
            const R along = angle_between(q1, nl) / total;
            c.check("nlerp: on slerp's arc", dist(nl, slerp(q1, q2, along)), R(256) * eps);
        }
        c.check("lerp: (1 - t) q1 + t q2", dist(lerp(q1, q2, R(0.25)), R(0.75) * q1 + R(0.25) * q2), R(2) * eps);
    }
    const q4<R> q = g.template unit_quat<R>();
    c.check("slerp: q to q (W = 0) is q", max(dist(slerp(q, q, R(0.3)), q), dist(slerp(q, -q, R(0.7)), q)), R(2) * eps);
    c.require<R>("slerp_no_flip: q to -q is NaN (no unique arc)", isnan(slerp_no_flip(q, -q, R(0.5)).w));
    // A tiny angle keeps its relative accuracy.
    const R small = R(1e-25L);
    const q4<R> q2 = q * axis_angle_quat(g.template unit<R>(), small);
    c.check("slerp: tiny angle 1e-25, midpoint angle (absolute)",
            abs(angle_between(q, slerp(q, q2, R(0.5))) - small / R(2)), R(16) * eps);
}

// ---- SVD, polar ------------------------------------------------------------------------------------

template <class R>
void check_svd(checker& c, const std::string& kind, const m3<R>& m, int& max_sweeps) {
    const R eps = epsilon<R>();
    const svd_result<R> s = svd(m);
    max_sweeps = s.sweeps > max_sweeps ? s.sweeps : max_sweeps;
    const R scale = max(frobenius(m), min_normal<R>());
    c.check("svd " + kind + ": |M - U S V^T| / |M|", dist(reconstruct(s), m) / scale, R(32) * eps);
    c.check("svd " + kind + ": |U^T U - I|, |V^T V - I|", max(orthonormality(s.u), orthonormality(s.v)), R(32) * eps);
    c.check("svd " + kind + ": det U = det V = 1", max(abs(det(s.u) - R(1)), abs(det(s.v) - R(1))), R(32) * eps);
    c.require<R>("svd " + kind + ": sorted, s0 >= s1 >= |s2|",
                 s.sigma.x >= s.sigma.y && s.sigma.y >= abs(s.sigma.z) && s.sigma.y >= R(0));
    const R d = det(m);
    if (abs(d) > R(1e3) * eps * scale * scale * scale)
        c.require<R>("svd " + kind + ": sign s2 == sign det M", (s.sigma.z < R(0)) == (d < R(0)));
}

template <class R>
void test_svd(checker& c, rng& g, bool hp_run) {
    const R eps = epsilon<R>();
    int sweeps = 0;
    for (int n = 0; n < 1000; ++n) check_svd(c, "random", g.matrix(R(-1), R(1)), sweeps);
    for (int n = 0; n < 300; ++n) {
        const v3<R> a = g.vec(R(-1), R(1)), b = g.vec(R(-1), R(1));
        const m3<R> m = outer(a, b);
        check_svd(c, "rank-1", m, sweeps);
        const v3<R> s = svd(m).sigma;
        c.check("svd rank-1: s0 == |a||b|, s1, s2 ~ 0", max(abs(s.x - norm(a) * norm(b)), abs(s.y) + abs(s.z)) / s.x,
                R(32) * eps);
        const m3<R> m2 = outer(a, b) + outer(g.vec(R(-1), R(1)), g.vec(R(-1), R(1)));
        check_svd(c, "rank-2", m2, sweeps);
        const v3<R> s2 = svd(m2).sigma;
        c.check("svd rank-2: s2 ~ 0", abs(s2.z) / s2.x, R(32) * eps);
    }
    // Condition number 1e20 (1e12 for long double, whose eps is 1e-19): M = Q1 diag(1, 1e-k/2, 1e-k) Q2^T.
    const R kappa = hp_run ? R(1e20L) : R(1e12L);
    for (int n = 0; n < 300; ++n) {
        const v3<R> sig{R(1), R(1) / sqrt(kappa), R(1) / kappa};
        const m3<R> q1 = g.template rotation<R>(), q2 = g.template rotation<R>();
        const m3<R> m = mul(mul(q1, diagonal(sig)), transpose(q2));
        check_svd(c, "kappa", m, sweeps);
        const v3<R> s = svd(m).sigma;
        c.check("svd kappa: |s_i - exact| (absolute, s0 = 1)",
                max(abs(s.x - sig.x), max(abs(s.y - sig.y), abs(s.z - sig.z))), R(32) * eps);
        const m3<R> u = svd(m).u;
        c.check("svd kappa: u0 == +-q1 e0", min(dist(column(u, 0), column(q1, 0)), dist(column(u, 0), -column(q1, 0))),
                R(64) * eps);
    }
    // Special matrices.
    check_svd(c, "special", zero_matrix<R, 3>(), sweeps);
    check_svd(c, "special", identity3<R>(), sweeps);
    check_svd(c, "special", diagonal(v3<R>{R(3), R(-2), R(1)}), sweeps);
    check_svd(c, "special", diagonal(v3<R>{R(-1), R(-1), R(-1)}), sweeps);
    check_svd(c, "special", g.template rotation<R>(), sweeps);
    check_svd(c, "special", from_columns(g.vec(R(-1), R(1)), v3<R>{R(0), R(0), R(0)}, g.vec(R(-1), R(1))), sweeps);
    check_svd(c, "special", R(1e-300L) * g.matrix(R(-1), R(1)), sweeps);
    c.check("svd special: diag(3, -2, 1) has sigma (3, 2, -1)",
            dist(svd(diagonal(v3<R>{R(3), R(-2), R(1)})).sigma, v3<R>{R(3), R(2), R(-1)}), R(8) * eps);
    c.check("svd special: rotation has sigma (1, 1, 1)",
            dist(svd(g.template rotation<R>()).sigma, v3<R>{R(1), R(1), R(1)}), R(16) * eps);
    c.check("svd: most sweeps used (of 100)", R(sweeps), R(20));
}

template <class R>
void test_polar(checker& c, rng& g) {
    const R eps = epsilon<R>();
    for (int n = 0; n < 1000; ++n) {
        m3<R> m = g.matrix(R(-1), R(1));
        if (n % 5 == 0)
            m = mul(g.template rotation<R>(), mul(diagonal(v3<R>{R(1), R(1e-6L), R(1e-9L)}), g.template rotation<R>()));
        const polar_result<R> pr = polar(m);
        const R scale = frobenius(m);
        c.check("polar: |M - sign R S| / |M|", dist(pr.sign * mul(pr.rotation, pr.stretch), m) / scale, R(32) * eps);
        c.check("polar: R in SO(3)", max(orthonormality(pr.rotation), abs(det(pr.rotation) - R(1))), R(32) * eps);
        c.check("polar: S symmetric (exact)", dist(pr.stretch, transpose(pr.stretch)), R(0));
        // Symmetric S is PSD iff its eigenvalues are >= 0 iff trace S = sum of its singular values.
        const v3<R> ss = singular_values(pr.stretch);
        c.check("polar: S PSD (trace S - sum sigma(S)) / |M|", abs(trace(pr.stretch) - (ss.x + ss.y + ss.z)) / scale,
                R(32) * eps);
        c.require<R>("polar: sign == -1 iff det M < 0", (pr.sign < R(0)) == (det(m) < R(0)));
        const v3<R> sv = singular_values(m);
        const R kappa_r = R(2) * sv.x / (sv.y + sv.z);  // condition of the polar factor (Higham 2008, ch. 8)
        c.check("polar: R == Newton's R (/ kappa_R)", dist(pr.rotation, polar_rotation_newton(m)) / kappa_r,
                R(64) * eps);
        const m3<R> nr = nearest_rotation(m);
        c.check("nearest rotation: in SO(3)", max(orthonormality(nr), abs(det(nr) - R(1))), R(32) * eps);
        if (det(m) > R(0))
            c.check("nearest rotation: == polar R for det > 0", dist(nr, pr.rotation), R(64) * kappa_r * eps);
        // Local optimality of trace(R^T M): every small rotation away from it lowers the trace.
        const R best = trace(mul(transpose(nr), m));
        const m3<R> away = mul(nr, axis_angle_matrix(g.template unit<R>(), R(1e-4L)));
        c.require<R>("nearest rotation: trace(R^T M) locally maximal",
                     trace(mul(transpose(away), m)) <= best + R(8) * eps * scale);
    }
    const m3<R> q = g.template rotation<R>();
    const polar_result<R> pq = polar(q);
    c.check("polar: of a rotation is (Q, I, +1)", max(dist(pq.rotation, q), dist(pq.stretch, identity3<R>())),
            R(32) * eps);
    const polar_result<R> pm = polar(R(-2) * q);
    c.check("polar: of -2 Q is (Q, 2 I, -1)",
            max(dist(pm.rotation, q), max(dist(pm.stretch, R(2) * identity3<R>()), abs(pm.sign + R(1)))), R(64) * eps);
}

// ---- camera -----------------------------------------------------------------------------------------

template <class R>
void test_camera(checker& c, rng& g) {
    const R eps = epsilon<R>();
    const depth_range ranges[3] = {depth_range::minus_one_to_one, depth_range::zero_to_one, depth_range::reverse_z};
    const handedness hands[2] = {handedness::right, handedness::left};
    for (int n = 0; n < 100; ++n) {
        const R fovy = g.uniform(R(0.2), R(2.5)), aspect = g.uniform(R(0.5), R(2)), zn = g.uniform(R(0.01), R(1)),
                zf = g.uniform(R(10), R(1000));
        const R th = tan(fovy / R(2));
        for (const depth_range d : ranges)
            for (const handedness h : hands) {
                const m4<R> pm = perspective(fovy, aspect, zn, zf, d, h);
                const R dn = near_depth<R>(d), df = far_depth<R>(d);
                // Near-plane top-right corner -> (1, 1, dn); far-plane bottom-left -> (-1, -1, df).
                const v3<R> a = to_ndc(pm, v3<R>{aspect * zn * th, zn * th, view_z(zn, h)});
                const v3<R> b = to_ndc(pm, v3<R>{-aspect * zf * th, -zf * th, view_z(zf, h)});
                c.check("perspective: near corner -> (1, 1, near depth), 6 conventions", dist(a, v3<R>{R(1), R(1), dn}),
                        R(16) * eps);
                c.check("perspective: far corner -> (-1, -1, far depth), 6 conventions",
                        dist(b, v3<R>{R(-1), R(-1), df}), R(16) * eps * zf / zn);
                // Depth increases monotonically in the convention's direction between the planes.
                const R mid = to_ndc(pm, v3<R>{R(0), R(0), view_z(sqrt(zn * zf), h)}).z;
                c.require<R>("perspective: depth between near and far", (mid - dn) * (df - mid) > R(0));
                // Infinite far plane: the limit of the finite matrices, and a point far away has far depth.
                const m4<R> pi_ = infinite_perspective(fovy, aspect, zn, d, h);
                const R huge = R(1e40L);
                c.check("infinite perspective: == perspective(far = 1e40) to zn / far",
                        dist(pi_, perspective(fovy, aspect, zn, huge, d, h)), R(16) * eps + R(8) * zn / huge);
                c.check("infinite perspective: near -> near depth; 1e40 -> far depth",
                        max(abs(to_ndc(pi_, v3<R>{R(0), R(0), view_z(zn, h)}).z - dn),
                            abs(to_ndc(pi_, v3<R>{R(0), R(0), view_z(huge, h)}).z - df)),
                        R(16) * eps);
                // The symmetric frustum is the perspective.
                const m4<R> fr = frustum(-aspect * zn * th, aspect * zn * th, -zn * th, zn * th, zn, zf, d, h);
                c.check("frustum: symmetric == perspective", dist(fr, pm), R(16) * eps * zf / zn);
                // Off-centre frustum corners.
                const R l = g.uniform(R(-2), R(-0.1)), r = g.uniform(R(0.2), R(3)), bo = g.uniform(R(-1), R(0.5)),
                        t = bo + g.uniform(R(0.1), R(2));
                const m4<R> fo = frustum(l, r, bo, t, zn, zf, d, h);
                const R k = zf / zn;
                c.check("frustum: off-centre corners (l, b, near) -> (-1, -1, dn), (r, t, far) -> (1, 1, df)",
                        max(dist(to_ndc(fo, v3<R>{l, bo, view_z(zn, h)}), v3<R>{R(-1), R(-1), dn}),
                            dist(to_ndc(fo, v3<R>{k * r, k * t, view_z(zf, h)}), v3<R>{R(1), R(1), df})),
                        R(16) * eps * k);
                const m4<R> fi = frustum(l, r, bo, t, zn, infinity<R>(), d, h);
                c.check("frustum: infinite far == far 1e40", dist(fi, frustum(l, r, bo, t, zn, huge, d, h)),
                        R(16) * eps + R(8) * zn / huge);
                // Orthographic box corners (near may be <= 0 for ortho).
                const R on = g.uniform(R(-1), R(1)), of = on + g.uniform(R(1), R(100));
                const m4<R> o = ortho(l, r, bo, t, on, of, d, h);
                c.check("ortho: box corners -> (-1, -1, dn), (1, 1, df)",
                        max(dist(to_ndc(o, v3<R>{l, bo, view_z(on, h)}), v3<R>{R(-1), R(-1), dn}),
                            dist(to_ndc(o, v3<R>{r, t, view_z(of, h)}), v3<R>{R(1), R(1), df})),
                        R(64) * eps * of);
                // project / unproject round trip; the near-plane centre lands at the viewport centre with the
                // window depth of the near plane (0 for -1..1 and 0..1, 1 for reverse-z).
                const v3<R> eye = g.vec(R(-5), R(5));
                const m4<R> view = (h == handedness::right ? look_at<R> : look_at_lh<R>)(eye, g.vec(R(-1), R(1)),
                                                                                         v3<R>{R(0), R(1), R(0)});
                const v4<R> vp{g.uniform(R(0), R(100)), g.uniform(R(0), R(100)), g.uniform(R(100), R(2000)),
                               g.uniform(R(100), R(2000))};
                const v3<R> obj = g.vec(R(-1), R(1));
                const v3<R> w = project(obj, view, pm, vp, d);
                c.check("project/unproject: round trip (6 conventions)", dist(unproject(w, view, pm, vp, d), obj),
                        R(1e3) * eps * zf / zn);
                const v3<R> centre_world = transform_point(inverse(view), v3<R>{R(0), R(0), view_z(zn, h)});
                const v3<R> wc = project(centre_world, view, pm, vp, d);
                const R win_near = d == depth_range::reverse_z ? R(1) : R(0);
                // (The world point carries rounding ~eps |eye|, seen at depth zn.)
                c.check("project: near centre -> viewport centre, window depth of near",
                        dist(wc, v3<R>{vp.x + vp.z / R(2), vp.y + vp.w / R(2), win_near}) / vp.z,
                        R(64) * eps * (R(1) + norm(eye)) / zn);
            }
        // The textbook closed forms (Ahn 2008; Lengyel 2012) against the generic two-condition solve.
        const m4<R> gl = perspective(fovy, aspect, zn, zf);
        const m4<R> zo = perspective(fovy, aspect, zn, zf, depth_range::zero_to_one);
        const m4<R> rz = perspective(fovy, aspect, zn, zf, depth_range::reverse_z);
        const m4<R> gl_lh = perspective(fovy, aspect, zn, zf, depth_range::minus_one_to_one, handedness::left);
        const R rel = R(8) * eps * zf / zn;
        c.check("perspective: GL rows A = -(f+n)/(f-n), B = -2fn/(f-n), w = -z",
                max(max(abs(gl(2, 2) + (zf + zn) / (zf - zn)), abs(gl(2, 3) + R(2) * zf * zn / (zf - zn)) / zn),
                    abs(gl(3, 2) + R(1))),
                rel);
        c.check("perspective: ZO A = f/(n-f), B = -fn/(f-n); reverse A = n/(f-n), B = fn/(f-n)",
                max(max(abs(zo(2, 2) - zf / (zn - zf)), abs(zo(2, 3) + zf * zn / (zf - zn)) / zn),
                    max(abs(rz(2, 2) - zn / (zf - zn)), abs(rz(2, 3) - zf * zn / (zf - zn)) / zn)),
                rel);
        c.check("perspective: LH negates A and w", max(abs(gl_lh(2, 2) + gl(2, 2)), abs(gl_lh(3, 2) - R(1))), rel);
        c.check("perspective: x, y scales 1/(aspect tan), 1/tan",
                max(abs(gl(0, 0) * aspect * th - R(1)), abs(gl(1, 1) * th - R(1))), R(8) * eps);
        // look_at: eye to the origin, center straight ahead, up in the view's y-z plane with y > 0.
        const v3<R> eye = g.vec(R(-10), R(10)), center = g.vec(R(-1), R(1)), up = g.vec(R(-1), R(1));
        const R dc = norm(center - eye);
        const m4<R> v_rh = look_at(eye, center, up), v_lh = look_at_lh(eye, center, up);
        c.check("look_at: eye -> 0, center -> (0, 0, -d) RH, (0, 0, +d) LH",
                max(max(norm(transform_point(v_rh, eye)), norm(transform_point(v_lh, eye))),
                    max(dist(transform_point(v_rh, center), v3<R>{R(0), R(0), -dc}),
                        dist(transform_point(v_lh, center), v3<R>{R(0), R(0), dc}))),
                R(64) * eps);
        c.check("look_at: rotation part in SO(3) (RH, LH)",
                max(max(orthonormality(upper3(v_rh)), abs(det(upper3(v_rh)) - R(1))),
                    max(orthonormality(upper3(v_lh)), abs(det(upper3(v_lh)) - R(1)))),
                R(32) * eps);
        const v3<R> up_rh = mul(upper3(v_rh), up), up_lh = mul(upper3(v_lh), up);
        c.check("look_at: up maps into the view y-z plane", max(abs(up_rh.x), abs(up_lh.x)), R(32) * eps);
        c.require<R>("look_at: up maps to view +y", up_rh.y > R(0) && up_lh.y > R(0));
        m4<R> flip = identity4<R>();  // up x f = -(f x up): the LH view is RH with x and z negated
        flip(0, 0) = R(-1);
        flip(2, 2) = R(-1);
        c.check("look_at: LH == diag(-1, 1, -1, 1) RH", dist(v_lh, mul(flip, v_rh)), R(32) * eps);
    }
}

// ---- deformers --------------------------------------------------------------------------------------

template <class R>
R fd_tol() {
    return R(1e4) * exp(log(epsilon<R>()) * R(0.8));  // eps^(4/5) with room for the O(h^4) constant
}

template <class R>
v3<R> away_from_bounds(rng& g, std::size_t axis, const v3<R>& origin, R lo, R hi, R margin) {
    for (;;) {
        const v3<R> p = g.vec(R(-2), R(2));
        const R s = get(p - origin, axis);
        if (abs(s - lo) > margin && abs(s - hi) > margin) return p;
    }
}

template <class R>
void test_deformers(checker& c, rng& g) {
    const R eps = epsilon<R>();
    const R tol = fd_tol<R>();
    for (int n = 0; n < 300; ++n) {
        const std::size_t axis = static_cast<std::size_t>(n % 3);
        const v3<R> origin = R(0.3) * g.vec(R(-1), R(1));
        const R lo = g.uniform(R(-1.5), R(-0.2)), hi = g.uniform(R(0.2), R(1.5));
        const bool bounded = n % 2 == 1;
        const R blo = bounded ? lo : -infinity<R>(), bhi = bounded ? hi : infinity<R>();
        const v3<R> p = away_from_bounds(g, axis, origin, lo, hi, R(1e-2L));

        const twist_def<R> tw{g.uniform(R(-3), R(3)), axis, origin, blo, bhi};
        const m3<R> jt = jacobian(tw, p);
        c.check("twist: J analytic == finite differences", dist(jt, jacobian_fd_of(tw, p)), tol);
        c.check("twist: det J = 1", abs(det(jt) - R(1)), R(16) * eps);
        const v3<R> l0 = p - origin, l1 = apply(tw, p) - origin;
        const R r0 = hypot(get(l0, (axis + 1) % 3), get(l0, (axis + 2) % 3));
        const R r1 = hypot(get(l1, (axis + 1) % 3), get(l1, (axis + 2) % 3));
        c.check("twist: keeps s and the distance to the axis", max(abs(get(l0, axis) - get(l1, axis)), abs(r0 - r1)),
                R(16) * eps);

        const taper_def<R> tp{g.uniform(R(-0.5), R(0.5)), axis, origin, blo, bhi};
        const m3<R> jp = jacobian(tp, p);
        const R rr = R(1) + tp.rate * clamp(get(p - origin, axis), blo, bhi);
        c.check("taper: J analytic == finite differences", dist(jp, jacobian_fd_of(tp, p)), tol);
        c.check("taper: det J = r^2", abs(det(jp) - rr * rr), R(16) * eps);

        const std::size_t toward = (axis + 1 + static_cast<std::size_t>(n / 3) % 2) % 3;
        const bend_def<R> bd{g.uniform(R(0.1), R(1.5)) * (n % 4 < 2 ? R(1) : R(-1)), axis, toward, origin, blo, bhi};
        const m3<R> jb = jacobian(bd, p);
        c.check("bend: J analytic == finite differences", dist(jb, jacobian_fd_of(bd, p)), tol);
        const R s = get(p - origin, axis), zb = get(p - origin, toward);
        const R expect_det = detail::inside(s, blo, bhi) ? R(1) - bd.rate * zb : R(1);
        c.check("bend: det J = 1 - k z_b inside, 1 outside", abs(det(jb) - expect_det), R(32) * eps);
        if (detail::inside(s, blo, bhi)) {
            // Points keep their distance 1/k - z_b to the centre of curvature; x_b is unchanged.
            const v3<R> q = apply(bd, p);
            const v3<R> xb = column(detail::bend_basis(bd), 0);
            const v3<R> to_centre = q - bend_center(bd);
            c.check("bend: distance to the centre of curvature == |1/k - z_b| (inside)",
                    abs(norm(to_centre - dot(to_centre, xb) * xb) - abs(R(1) / bd.rate - zb)),
                    R(64) * eps / abs(bd.rate));
            c.check("bend: x_b unchanged", abs(dot(q - p, xb)), R(16) * eps);
            // The neutral line: arc length s along the circle of radius 1/k.
            v3<R> on = origin + s * basis<R>(axis);
            const v3<R> qn = apply(bd, on);
            const R chord = norm(qn - origin), expect = R(2) * abs(sin(bd.rate * s / R(2)) / bd.rate);
            c.check("bend: neutral line -> circle, chord 2 sin(k s / 2) / k", abs(chord - expect),
                    R(64) * eps / abs(bd.rate));
        }
        if (bounded) {
            // The rigid continuation is continuous at the bounds.
            v3<R> at = p, past = p;
            const R tiny = R(1e-12L);
            set(at, axis, get(origin, axis) + hi);
            set(past, axis, get(origin, axis) + hi + tiny);
            c.check("bend/twist/taper: continuous at hi (1e-12 step)",
                    max(dist(apply(bd, at), apply(bd, past)),
                        max(dist(apply(tw, at), apply(tw, past)), dist(apply(tp, at), apply(tp, past)))) /
                        tiny,
                    R(20));
        }

        const gaussian_translate_def<R> gt{R(0.5) * g.vec(R(-1), R(1)), g.vec(R(-1), R(1)), g.uniform(R(0.3), R(2))};
        c.check("gaussian: J analytic == finite differences", dist(jacobian(gt, p), jacobian_fd_of(gt, p)), tol);
        c.check("gaussian: weight 1 at the centre", abs(weight(gt, gt.center) - R(1)), R(0));

        // Barr's normal rule: cof(J) n stays perpendicular to the deformed tangents J t.
        const v3<R> nrm = g.template unit<R>();
        const v3<R> tan1 = normalize(cross(nrm, g.template unit<R>()));
        const v3<R> nb = deform_normal(jb, nrm);
        c.check("deform_normal: cof(J) n perpendicular to J t", abs(dot(nb, mul(jb, tan1))) / norm(mul(jb, tan1)),
                R(64) * eps);
    }
    // The conventions on hand-computed points: twist about z turns x toward y; taper scales the
    // cross-section by 1 + rate s; bend turns the length axis toward `toward` about the centre at 1/rate.
    const R hp_ = pi<R>() / R(2);
    c.check("conventions: twist z, rate pi/2: (1, 0, 1) -> (0, 1, 1)",
            dist(apply(twist_def<R>{hp_}, v3<R>{R(1), R(0), R(1)}), v3<R>{R(0), R(1), R(1)}), R(4) * eps);
    c.check("conventions: twist x, rate pi/2: (1, 1, 0) -> (1, 0, 1) (y toward z)",
            dist(apply(twist_def<R>{hp_, 0}, v3<R>{R(1), R(1), R(0)}), v3<R>{R(1), R(0), R(1)}), R(4) * eps);
    c.check("conventions: taper z, rate 1/2: (1, 1, 2) -> (2, 2, 2)",
            dist(apply(taper_def<R>{R(0.5)}, v3<R>{R(1), R(1), R(2)}), v3<R>{R(2), R(2), R(2)}), R(0));
    c.check("conventions: bend y toward z, rate 1: (0, pi/2, 0) -> (0, 1, 1)",
            dist(apply(bend_def<R>{R(1)}, v3<R>{R(0), hp_, R(0)}), v3<R>{R(0), R(1), R(1)}), R(4) * eps);
    c.check("conventions: bend z toward x, rate 1: (0, 0, pi/2) -> (1, 0, 1)",
            dist(apply(bend_def<R>{R(1), 2, 0}, v3<R>{R(0), R(0), hp_}), v3<R>{R(1), R(0), R(1)}), R(4) * eps);
    c.check("conventions: bend y toward z, rate 1, hi = pi/2: (0, pi/2 + 1, 0) -> (0, 1, 2) (rigid past hi)",
            dist(apply(bend_def<R>{R(1), 1, 2, v3<R>{R(0), R(0), R(0)}, -infinity<R>(), hp_},
                       v3<R>{R(0), hp_ + R(1), R(0)}),
                 v3<R>{R(0), R(1), R(2)}),
            R(8) * eps);
    // rate 0 is the identity; tiny rates approach it.
    const v3<R> p = g.vec(R(-1), R(1));
    c.check("bend: rate 0 is the identity", dist(apply(bend_def<R>{R(0)}, p), p), R(0));
    const R k = R(1e-9L);
    c.check("bend: rate 1e-9 moves points by O(k |p|^2)", dist(apply(bend_def<R>{k}, p), p) / (k * R(4)), R(1));
}

// ---- converters -------------------------------------------------------------------------------------

struct foreign_vec {
    double x{0}, y{0}, z{0};
};
struct foreign_quat {
    double x{0}, y{0}, z{0}, w{1};
};
struct foreign_vec4 {
    double x{0}, y{0}, z{0}, w{0};
};
struct foreign_mat4 {
    double col[4][4]{};
    double& operator()(std::size_t r, std::size_t c) { return col[c][r]; }
    const double& operator()(std::size_t r, std::size_t c) const { return col[c][r]; }
};
struct foreign_mat3 {
    double col[3][3]{};  // column-major, as rota's
    double& operator()(std::size_t r, std::size_t c) { return col[c][r]; }
    const double& operator()(std::size_t r, std::size_t c) const { return col[c][r]; }
};

template <class R>
void test_converters(checker& c) {
    foreign_mat3 fm{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t k = 0; k < 3; ++k) fm(r, k) = double(10 * r + k);
    const m3<R> m = from_mat3<R>(fm);
    c.require<R>("converters: from_mat3 reads m(r, c) as row r, column c", m(1, 2) == R(12) && m(2, 0) == R(20));
    const foreign_mat3 back = to_mat3<foreign_mat3>(m);
    c.require<R>("converters: to_mat3 round trip", back(1, 2) == 12.0 && back.col[0][2] == 20.0);
    const foreign_vec fv = to_vec3<foreign_vec>(from_vec3<R>(foreign_vec{1, 2, 3}));
    const foreign_quat fq = to_quat<foreign_quat>(from_quat<R>(foreign_quat{1, 2, 3, 4}));
    c.require<R>("converters: vec3 and quat round trips", fv.z == 3.0 && fq.w == 4.0 && fq.x == 1.0);
    const foreign_vec4 f4 = to_vec4<foreign_vec4>(from_vec4<R>(foreign_vec4{1, 2, 3, 4}));
    foreign_mat4 fm4{};
    fm4(3, 1) = 7.0;
    const foreign_mat4 back4 = to_mat4<foreign_mat4>(from_mat4<R>(fm4));
    c.require<R>("converters: vec4 and mat4 round trips",
                 f4.w == 4.0 && back4(3, 1) == 7.0 && from_mat4<R>(fm4)(3, 1) == R(7));
}

// ---- the two precisions against each other (catches a wrong wrapper or constant) ---------------------

template <class R>
void test_cross_precision(checker& c, rng& g) {
    using L = long double;
    const L tol = L(64) * epsilon<L>();
    const R p = pi<R>();
    c.check("constants: |sin(pi_R)| (= |pi - pi_R| <= ulp(pi) / 2)", abs(sin(p)), R(2) * epsilon<R>());
    c.check("constants: |pi_R - pi_long_double|", abs(R(pi<L>()) - p), R(2) * R(epsilon<L>()));
    c.check("constants: eps_R == 2^-112 / 2^-63, 1 + eps > 1, 1 + eps/2 == 1",
            (R(1) + epsilon<R>() > R(1) && R(1) + epsilon<R>() / R(2) == R(1)) ? R(0) : R(1), R(0));
    for (int n = 0; n < 200; ++n) {
        const v3<L> a = g.vec(-pi<L>(), pi<L>());
        const order o = order_from_index(static_cast<std::size_t>(n) % order_count);
        c.check("cross-precision: euler_matrix", dist(convert<L>(euler_matrix(convert<R>(a), o)), euler_matrix(a, o)),
                tol);
        const q4<L> q1 = g.template unit_quat<L>(), q2 = g.template unit_quat<L>();
        const L t = g.uniform(L(-1), L(2));
        c.check("cross-precision: slerp, exp(log), angle_between",
                max(dist(convert<L>(slerp(convert<R>(q1), convert<R>(q2), R(t))), slerp(q1, q2, t)),
                    max(dist(convert<L>(exp(log(R(3) * convert<R>(q1)))), exp(log(L(3) * q1))),
                        abs(L(angle_between(convert<R>(q1), convert<R>(q2))) - angle_between(q1, q2)))),
                tol);
        const m3<L> m = g.matrix(L(-1), L(1));
        c.check("cross-precision: singular values, polar rotation (/ kappa_R)",
                max(dist(convert<L>(singular_values(convert<R>(m))), singular_values(m)),
                    dist(convert<L>(polar(convert<R>(m)).rotation), polar(m).rotation) /
                        (L(2) * singular_values(m).x / (singular_values(m).y + singular_values(m).z))),
                tol);
        const L fovy = g.uniform(L(0.2), L(2.5)), zn = g.uniform(L(0.01), L(1)), zf = g.uniform(L(10), L(1000));
        c.check("cross-precision: perspective (reverse-z, LH)",
                dist(convert<L>(perspective(R(fovy), R(1.5), R(zn), R(zf), depth_range::reverse_z, handedness::left)),
                     perspective(fovy, L(1.5), zn, zf, depth_range::reverse_z, handedness::left)),
                tol * zf / zn);
        const v3<L> x = g.vec(L(-2), L(2));
        const bend_def<L> bl{g.uniform(L(0.1), L(1.5)), 2, 0, v3<L>{L(0), L(0), L(0)}, L(-1), L(1)};
        const bend_def<R> br{R(bl.rate), 2, 0, v3<R>{R(0), R(0), R(0)}, R(-1), R(1)};
        c.check("cross-precision: bend apply and jacobian",
                max(dist(convert<L>(apply(br, convert<R>(x))), apply(bl, x)),
                    dist(convert<L>(jacobian(br, convert<R>(x))), jacobian(bl, x))),
                tol / bl.rate);
    }
}

template <class R>
void run_all(checker& c) {
    rng g{0x5EEDull};
    test_euler<R>(c, g);
    test_axis_angle<R>(c, g);
    test_quaternions<R>(c, g);
    test_interpolation<R>(c, g);
    test_svd<R>(c, g, ROTA_REF_HAS_FLOAT128 && !std::is_same<R, long double>::value);
    test_polar<R>(c, g);
    test_camera<R>(c, g);
    test_deformers<R>(c, g);
    test_converters<R>(c);
    if (!std::is_same<R, long double>::value) test_cross_precision<R>(c, g);
}

}  // namespace
}  // namespace rota_ref::self_test

int main() {
    using rota_ref::self_test::checker;
    using rota_ref::self_test::run_all;
    long failures = 0;
    {
        checker c{"long double"};
        run_all<long double>(c);
        c.print();
        failures += c.failures;
    }
#if ROTA_REF_HAS_FLOAT128
    {
        checker c{"__float128 (rota_ref::hp)"};
        run_all<rota_ref::hp>(c);
        c.print();
        failures += c.failures;
    }
#else
    std::printf("\n(rota_ref::hp is long double in this build: ROTA_REF_HAS_FLOAT128 = 0)\n");
#endif
    std::printf("\n%s: %ld failure(s)\n", failures ? "FAILED" : "passed", failures);
    return failures ? 1 : 0;
}
