// SPDX-License-Identifier: MIT
// Tests of rota/rotation/euler_continuity.hpp against brute force: for every one of the 24 orders,
// the triple make_compatible / to_euler(R, order, previous) return is the nearest to the previous
// frame among all 2 pi shifts (k in -3..3 for each angle) of both branches, and at gimbal lock among
// a fine sampling of the whole lock family; every result rebuilds the rotation (rota_ref's
// independent Euler matrices); a continuous rotation path gives a continuous curve through
// euler_filter where to_euler jumps; in-place filtering, NaN frames and bad input.
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/rotation/euler_continuity.hpp>
#include <vector>

#include "reference/reference.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::ld;
using rota_test::rng;

namespace {
using vld = vec3<long double>;
constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

// rota_ref's Euler matrix (independent of rota) of the angles in long double.
template <class T>
mat3<long double> euler_matrix_ld(const vec3<T>& a, euler_order order) {
    const rota_ref::m3<long double> m = rota_ref::euler_matrix<long double>(
        {ld(a.x), ld(a.y), ld(a.z)}, static_cast<rota_ref::order>(static_cast<int>(order)));
    mat3<long double> r;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}

long double distance2(const vld& a, const vld& b) {
    return length_squared(a - b);
}

// The nearest triple to p among (a0 + 2 pi k0, a1 + 2 pi k1, a2 + 2 pi k2) and the alternate branch,
// k in -3..3: 686 candidates.
long double brute_force_distance(const vld& a, const vld& p, euler_order order) {
    const vld alternate{a.x + pi_ld, is_proper_euler(order) ? -a.y : pi_ld - a.y, a.z + pi_ld};
    long double best = std::numeric_limits<long double>::infinity();
    for (const vld& base : {a, alternate})
        for (int k0 = -3; k0 <= 3; ++k0)
            for (int k1 = -3; k1 <= 3; ++k1)
                for (int k2 = -3; k2 <= 3; ++k2) {
                    const vld c{base.x + 2 * pi_ld * k0, base.y + 2 * pi_ld * k1, base.z + 2 * pi_ld * k2};
                    best = std::fmin(best, distance2(c, p));
                }
    return best;
}

constexpr euler_order all_orders[24] = {
    euler_order::extrinsic_xyz, euler_order::extrinsic_xzy, euler_order::extrinsic_yxz, euler_order::extrinsic_yzx,
    euler_order::extrinsic_zxy, euler_order::extrinsic_zyx, euler_order::extrinsic_xyx, euler_order::extrinsic_xzx,
    euler_order::extrinsic_yxy, euler_order::extrinsic_yzy, euler_order::extrinsic_zxz, euler_order::extrinsic_zyz,
    euler_order::intrinsic_xyz, euler_order::intrinsic_xzy, euler_order::intrinsic_yxz, euler_order::intrinsic_yzx,
    euler_order::intrinsic_zxy, euler_order::intrinsic_zyx, euler_order::intrinsic_xyx, euler_order::intrinsic_xzx,
    euler_order::intrinsic_yxy, euler_order::intrinsic_yzy, euler_order::intrinsic_zxz, euler_order::intrinsic_zyz};
}  // namespace

TEST_CASE_TEMPLATE("to_euler(R, order, previous) is the nearest of 686 candidate triples; 24 orders x 500 rotations", T,
                   float, double) {
    rng g(0xe101);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_rebuild = 0;
    for (const euler_order order : all_orders) {
        for (int i = 0; i < 500; ++i) {
            const quat<T> q = g.unit_quat<T>();
            // The previous frame: any triple, up to 3 turns away in each angle.
            const vec3<T> previous = g.vec3_in(T(-20), T(20));
            const euler_result<T> e = to_euler(q, order, previous);
            if (e.gimbal_lock) continue;  // random rotations are never locked; the lock has its own test
            const euler_result<T> plain = to_euler(q, order);
            const vld a = cast<long double>(plain.angles), p = cast<long double>(previous);
            const long double best = brute_force_distance(a, p, order);
            const long double got = distance2(cast<long double>(e.angles), p);
            // The result is one of the candidates, up to the rounding of a + 2 pi k (|angles| <= 24):
            // its distance is the least to that rounding (sqrt form: within 8u * 24 per angle).
            CHECK(std::sqrt(got) <= std::sqrt(best) + 3 * 8 * u * 24);
            // It rebuilds the rotation (to_euler's accuracy; 2 pi k adds u * 24 per angle).
            const long double rebuild =
                rota_test::max_error(euler_matrix_ld(e.angles, order), to_mat3(cast<long double>(q)));
            worst_rebuild = std::fmax(worst_rebuild, rebuild / (64 * 24 * u));
            CHECK(rebuild <= 64 * 24 * u);
            CHECK(make_compatible(plain.angles, previous, order) == e.angles);
            // Already compatible: unchanged, bit for bit.
            CHECK(make_compatible(e.angles, e.angles, order) == e.angles);
        }
    }
    MESSAGE("worst rebuild error / bound = " << double(worst_rebuild));
}

TEST_CASE_TEMPLATE("at gimbal lock: the nearest member of the lock family (brute force over 20001 splits); 24 orders",
                   T, float, double) {
    rng g(0xe102);
    const long double u = rota_test::unit_roundoff<T>;
    for (const euler_order order : all_orders) {
        for (int i = 0; i < 40; ++i) {
            // A rotation exactly at a lock: a1 = +-pi/2 (Tait-Bryan) or 0, pi (proper Euler).
            const bool high = g.uniform(0.0, 1.0) < 0.5;
            const T a1 = is_proper_euler(order) ? (high ? pi<T> : T(0)) : (high ? half_pi<T> : -half_pi<T>);
            const vec3<T> angles{g.uniform(T(-3), T(3)), a1, g.uniform(T(-3), T(3))};
            const mat3<T> r = to_mat3(angles, order);
            const vec3<T> previous = g.vec3_in(T(-8), T(8));
            const euler_result<T> e = to_euler(r, order, previous);
            REQUIRE(e.gimbal_lock);
            // It rebuilds R (to_euler's lock bound: 2 x 8 epsilon, plus the rounding of the split).
            CHECK(rota_test::max_error(euler_matrix_ld(e.angles, order), cast<long double>(r)) <= 64 * 16 * u);
            // Brute force over the family: every split (x, c - s x) of the lock combination c, where
            // c is read off the rebuilt matrix by trying a0 = x, a2 = 0 in both signs of s.
            const vld p = cast<long double>(previous);
            const long double a1l = ld(e.angles.y);
            long double best = std::numeric_limits<long double>::infinity();
            const euler_result<T> plain = to_euler(r, order);
            const long double c0 = ld(plain.angles.x);  // the free angle, with a2 = 0
            for (const long double s : {-1.0L, 1.0L}) {
                // Keep the sign whose family rebuilds R: test with a0 = c0 - s, a2 = 1.
                const vec3<T> probe = cast<T>(vld{c0 - s, ld(plain.angles.y), 1});
                if (rota_test::max_error(euler_matrix_ld(probe, order), cast<long double>(r)) > 1e-3L) continue;
                for (int k = -10000; k <= 10000; ++k) {
                    const long double a2 = p.z + 4 * pi_ld * k / 10000;
                    long double a0 = c0 - s * a2;
                    a0 += 2 * pi_ld * std::nearbyint((p.x - a0) / (2 * pi_ld));
                    best = std::fmin(best, (a0 - p.x) * (a0 - p.x) + (a2 - p.z) * (a2 - p.z));
                }
            }
            const long double got =
                (ld(e.angles.x) - p.x) * (ld(e.angles.x) - p.x) + (ld(e.angles.z) - p.z) * (ld(e.angles.z) - p.z);
            // The grid's best is at or above the true minimum, which rota attains up to the rounding
            // of a0 = p0 + e / 2 and a2 = p2 + s e / 2 in T: each within u (|p| + pi), so the squared
            // distance within 2 sqrt(best) * 2u (|p0| + |p2| + 2 pi).
            CHECK(got <= best + 4 * std::sqrt(best) * u * (std::fabs(p.x) + std::fabs(p.z) + 2 * pi_ld) + 1e-30L);
            CHECK(std::fabs(std::remainder(a1l - p.y, 2 * pi_ld)) == doctest::Approx(double(std::fabs(a1l - p.y))));
        }
    }
}

TEST_CASE_TEMPLATE("euler_filter: a continuous rotation path gives a continuous curve; to_euler alone jumps", T, float,
                   double) {
    const long double u = rota_test::unit_roundoff<T>;
    for (const euler_order order : {euler_order::intrinsic_zyx, euler_order::extrinsic_xyz, euler_order::intrinsic_zxz,
                                    euler_order::extrinsic_yxy}) {
        // A tumbling rotation: 2000 frames of a constant world-frame spin, 0.02 rad per frame.
        const std::size_t n = 2000;
        std::vector<quat<T>> frames(n);
        const vec3<long double> spin = normalize(vld{0.3L, 1.0L, -0.6L}) * 0.02L;
        quat<long double> q = normalize(quat<long double>{0.2L, -0.1L, 0.3L, 0.9L});
        for (std::size_t i = 0; i < n; ++i) {
            frames[i] = cast<T>(q);
            const long double a = length(spin);
            q = quat<long double>::from_parts(spin / a * std::sin(a / 2), std::cos(a / 2)) * q;
        }
        std::vector<vec3<T>> curve(n), plain(n);
        euler_filter(frames.data(), n, order, curve.data());
        long double largest_jump = 0, largest_plain_jump = 0;
        for (std::size_t i = 0; i < n; ++i) {
            plain[i] = to_euler(frames[i], order).angles;
            CHECK(rota_test::max_error(euler_matrix_ld(curve[i], order), to_mat3(cast<long double>(frames[i]))) <=
                  1e4L * u);
            if (i == 0) continue;
            largest_jump = std::fmax(largest_jump, rota_test::max_error(curve[i], curve[i - 1]));
            largest_plain_jump = std::fmax(largest_plain_jump, rota_test::max_error(plain[i], plain[i - 1]));
        }
        // Each angle moves by a few times the 0.02 rad per frame, faster where the path passes near
        // the lock (0.68 rad per frame there for the Tait-Bryan orders: a0 and a2 turn fast, as they
        // must), never by the ~2 pi of to_euler's wrap at +-pi.
        MESSAGE(to_string(order) << ": largest step " << double(largest_jump) << " (to_euler alone "
                                 << double(largest_plain_jump) << ")");
        CHECK(largest_jump < 1.0L);
        CHECK(largest_plain_jump > 3);
        // The filter over the angles gives the same curve as the filter over the rotations.
        std::vector<vec3<T>> refiltered = plain;
        euler_filter(refiltered.data(), n, order, refiltered.data());  // in place
        for (std::size_t i = 0; i < n; ++i)
            CHECK(rota_test::max_error(refiltered[i], curve[i]) <= 64 * u * (1 + length(cast<long double>(curve[i]))));
    }
}

TEST_CASE_TEMPLATE("Euler continuity: NaN frames, bad input, exact passthrough", T, float, double) {
    const T nan = rota_test::nan_v<T>();
    const vec3<T> a{T(3.1), T(0.2), T(-3.1)};
    // Across the +-pi seam: the nearer shift, not the jump.
    const vec3<T> c = make_compatible(vec3<T>{T(-3.1), T(0.2), T(3.1)}, a, euler_order::intrinsic_xyz);
    CHECK(std::fabs(ld(c.x) - (-3.1L + 2 * pi_ld)) <= 1e-5L);
    CHECK(std::fabs(ld(c.z) - (3.1L - 2 * pi_ld)) <= 1e-5L);
    CHECK(all_nan(make_compatible(vec3<T>{nan, 0, 0}, a, euler_order::intrinsic_xyz)));
    CHECK(all_nan(make_compatible(a, vec3<T>{0, nan, 0}, euler_order::intrinsic_xyz)));
    const euler_result<T> e = to_euler(quat<T>{nan, 0, 0, 1}, euler_order::intrinsic_xyz, a);
    CHECK(all_nan(e.angles));
    CHECK_FALSE(e.gimbal_lock);
    CHECK(all_nan(to_euler(mat3<T>::identity(), euler_order::intrinsic_xyz, vec3<T>{nan, 0, 0}).angles));
    // A NaN frame in a sequence is NaN in the output; the frames after it continue the last good one.
    std::vector<vec3<T>> frames = {{T(3.0), 0, 0}, {nan, 0, 0}, {T(-3.0), 0, 0}};
    std::vector<vec3<T>> out(3);
    euler_filter(frames.data(), 3, euler_order::intrinsic_xyz, out.data());
    CHECK(out[0] == frames[0]);
    CHECK(all_nan(out[1]));
    CHECK(std::fabs(ld(out[2].x) - (-3.0L + 2 * pi_ld)) <= 1e-5L);
    // n = 0 writes nothing; null arrays trip the precondition.
    euler_filter(static_cast<const vec3<T>*>(nullptr), 0, euler_order::intrinsic_xyz, out.data());
    CHECK(rota_test::asserts_during([&] {
              euler_filter(static_cast<const quat<T>*>(nullptr), 2, euler_order::intrinsic_xyz, out.data());
          }) == 1);
}
