// SPDX-License-Identifier: MIT
// Tests of rota/euler.hpp: the 24 conventions against products of elementary rotations, round trips
// from matrices and quaternions, exact and near gimbal lock, GLM's and Eigen's Euler functions (the
// rows of docs/euler.md), bad input, order names, per-axis storage and the naive interpolation.
//
// Error bounds. rebuild_bound<T>() bounds the distance (max entry) between the rotation rebuilt in
// long double from the returned angles and the exact input rotation:
//   input rounding (u per matrix entry; a quaternion's u per component doubles in the rotation: 2u)
//   + 3 angles x (gamma_4: each atan2 argument is a sum, product or norm of <= 4 rounded operations,
//     and atan2 turns relative argument errors e into an angle error <= e
//     + 4u: the rounding of atan2 and of the returned angle, half an ulp of pi each)
// since moving any one angle by d moves R by at most d. Far from the lock the angles themselves are
// within rebuild_bound / s, where s = |cos a1| (Tait-Bryan) or |sin a1| (proper Euler) is the sine
// of the distance to the lock (the condition number of a0 and a2); a1 is within rebuild_bound.
#define GLM_FORCE_CTOR_INIT
#define GLM_ENABLE_EXPERIMENTAL
#include <Eigen/Geometry>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <optional>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rotation/euler.hpp>
#include <string>
#include <string_view>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using rota_test::unit_roundoff;

namespace {

constexpr int order_count = 24;
euler_order order_at(int i) {
    return static_cast<euler_order>(i);
}
std::string name_of(euler_order o) {
    return std::string(to_string(o));
}

constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

// ---- references: the definitions, in long double ---------------------------------------------------

template <class T>
mat3<T> elementary(int axis, T angle) {
    return axis == 0 ? rota_test::rx(angle) : (axis == 1 ? rota_test::ry(angle) : rota_test::rz(angle));
}
template <class T>
quat<T> elementary_quat(int axis, T angle) {
    vec3<T> n{};
    n[static_cast<std::size_t>(axis)] = T(1);
    return from_axis_angle(n, angle);
}
// docs/euler.md: extrinsic abc -> R = Rc(a2) Rb(a1) Ra(a0); intrinsic abc -> R = Ra(a0) Rb(a1) Rc(a2).
template <class T>
mat3<T> product_matrix(const vec3<T>& a, euler_order o) {
    const mat3<T> r0 = elementary(euler_axis(o, 0), a.x), r1 = elementary(euler_axis(o, 1), a.y);
    const mat3<T> r2 = elementary(euler_axis(o, 2), a.z);
    return is_intrinsic(o) ? r0 * r1 * r2 : r2 * r1 * r0;
}
template <class T>
quat<T> product_quat(const vec3<T>& a, euler_order o) {
    const quat<T> q0 = elementary_quat(euler_axis(o, 0), a.x), q1 = elementary_quat(euler_axis(o, 1), a.y);
    const quat<T> q2 = elementary_quat(euler_axis(o, 2), a.z);
    return is_intrinsic(o) ? q0 * q1 * q2 : q2 * q1 * q0;
}

template <class A, class B>
long double max_abs_diff(const mat3<A>& a, const mat3<B>& b) {
    long double e = 0;
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r) e = std::fmax(e, rota_test::abs_diff(a(r, c), b(r, c)));
    return e;
}
template <class A, class B>
long double max_abs_diff(const quat<A>& a, const quat<B>& b) {
    return std::fmax(std::fmax(rota_test::abs_diff(a.x, b.x), rota_test::abs_diff(a.y, b.y)),
                     std::fmax(rota_test::abs_diff(a.z, b.z), rota_test::abs_diff(a.w, b.w)));
}
// |a - b| modulo 2 pi.
long double angle_diff(long double a, long double b) {
    return std::fabs(std::remainder(a - b, 2 * pi_ld));
}

// The distance between the rotation of `angles`, rebuilt in long double, and `reference`. The
// rebuild uses the closed form, which the first tests hold to the definition within ~1e-19.
template <class T>
long double rebuild_error(const vec3<T>& angles, euler_order o, const mat3<long double>& reference) {
    return max_abs_diff(to_mat3(cast<long double>(angles), o), reference);
}

// See the file comment: 2u + 3 (gamma_4 + 4u) = 26u.
template <class T>
long double rebuild_bound() {
    return 2 * unit_roundoff<T> + 3 * (gamma<T>(4) + 4 * unit_roundoff<T>);
}
// The error of a closed-form entry: <= 2 terms of <= 3 sin/cos factors (each within an ulp, 2u) and
// one addition, sum of |terms| <= sqrt 2: sqrt2 (gamma_4 + 6u).
template <class T>
long double closed_form_bound() {
    return 1.4142135623730950488L * (gamma<T>(4) + 6 * unit_roundoff<T>);
}

// The sine of the distance of a1 to the lock: |cos a1| or |sin a1|.
long double lock_sine(long double a1, euler_order o) {
    return is_tait_bryan(o) ? std::fabs(std::cos(a1)) : std::fabs(std::sin(a1));
}

template <class T>
bool in_range(const vec3<T>& a, euler_order o) {
    const bool outer = a.x >= -pi<T> && a.x <= pi<T> && a.z >= -pi<T> && a.z <= pi<T>;
    return outer && (is_tait_bryan(o) ? (a.y >= -half_pi<T> && a.y <= half_pi<T>) : (a.y >= T(0) && a.y <= pi<T>));
}

// Angles uniformly in the canonical ranges, with the sine of the distance to the lock >= min_sine.
template <class T>
vec3<T> random_angles(rng& g, euler_order o, long double min_sine = 0) {
    for (;;) {
        const T a1 = is_tait_bryan(o) ? g.uniform(-half_pi<T>, half_pi<T>) : g.uniform(T(0), pi<T>);
        if (lock_sine(ld(a1), o) < min_sine) continue;
        return {g.uniform(-pi<T>, pi<T>), a1, g.uniform(-pi<T>, pi<T>)};
    }
}

// The largest error seen, with the case that produced it.
struct worst {
    long double error = 0;
    vec3<long double> input{};
    void add(long double e, const vec3<long double>& in) {
        if (!(e <= error)) error = e, input = in;  // NaN is kept, so that it fails the check
    }
};

// The distance of a1 to the nearest lock value.
long double lock_distance(long double a1, euler_order o) {
    return is_tait_bryan(o) ? pi_ld / 2 - std::fabs(a1) : std::fmin(a1, pi_ld - a1);
}

// The outcome of many to_euler calls on known angles: counts of broken promises and the worst errors.
struct tally {
    worst rebuild, angles;
    int out_of_range = 0, wrong_flag = 0, bad_a2 = 0;

    // e against known angles `exact` (in long double) and the exact rotation `reference`.
    template <class T>
    void add(const euler_result<T>& e, const vec3<long double>& exact, euler_order o,
             const mat3<long double>& reference) {
        out_of_range += in_range(e.angles, o) ? 0 : 1;
        const long double d = lock_distance(exact.y, o), tau = ld(euler_lock_tolerance<T>), slack = rebuild_bound<T>();
        // The flag follows the tolerance, up to the rounding of the distance as computed.
        if ((d < tau - slack && !e.gimbal_lock) || (d > tau + slack && e.gimbal_lock)) ++wrong_flag;
        if (e.gimbal_lock) {
            bad_a2 += (e.angles.z == T(0) && !std::signbit(e.angles.z)) ? 0 : 1;
            // Forcing a2 = 0 moves the rotation by <= 2 x the distance to the lock (measured sup: 2.0 d).
            rebuild.add(rebuild_error(e.angles, o, reference) - 2 * d, exact);
            angles.add(rota_test::abs_diff(e.angles.y, exact.y), exact);
            return;
        }
        rebuild.add(rebuild_error(e.angles, o, reference), exact);
        // a1 within the bound; a0 and a2 within bound / s, so scaled by s.
        const long double s = lock_sine(exact.y, o);
        const long double scaled =
            std::fmax(angle_diff(ld(e.angles.x), exact.x), angle_diff(ld(e.angles.z), exact.z)) * s;
        angles.add(std::fmax(scaled, rota_test::abs_diff(e.angles.y, exact.y)), exact);
    }

    void check(long double bound) const {
        INFO("worst rebuild at ", rebuild.input, ", worst angles at ", angles.input);
        CHECK(out_of_range == 0);
        CHECK(wrong_flag == 0);
        CHECK(bad_a2 == 0);
        CHECK(rebuild.error <= bound);
        CHECK(angles.error <= bound);
    }
};

}  // namespace

// ---- the conventions ---------------------------------------------------------------------------------------

TEST_CASE("euler_order has the 24 conventions in the documented order, and its names spell its axes") {
    static_assert(static_cast<int>(euler_order::extrinsic_xyz) == 0);
    static_assert(static_cast<int>(euler_order::extrinsic_zyz) == 11);
    static_assert(static_cast<int>(euler_order::intrinsic_xyz) == 12);
    static_assert(static_cast<int>(euler_order::intrinsic_zyz) == 23);
    static_assert(euler_axis(euler_order::intrinsic_zyx, 0) == 2 && euler_axis(euler_order::intrinsic_zyx, 2) == 0);
    static_assert(euler_axis(euler_order::extrinsic_xzx, 2) == 0 && euler_axis(euler_order::extrinsic_xzx, 3) == -1);
    static_assert(is_intrinsic(euler_order::intrinsic_yxy) && !is_intrinsic(euler_order::extrinsic_zyx));
    static_assert(is_proper_euler(euler_order::extrinsic_zxz) && is_tait_bryan(euler_order::intrinsic_yzx));
    const char* const sequences[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                       "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const std::string expected = std::string(i < 12 ? "extrinsic_" : "intrinsic_") + sequences[i % 12];
        CHECK(name_of(o) == expected);
        CHECK(is_intrinsic(o) == (i >= 12));
        CHECK(is_proper_euler(o) == (expected[10] == expected[12]));
        for (int n = 0; n < 3; ++n) CHECK(euler_axis(o, n) == expected[static_cast<std::size_t>(10 + n)] - 'x');
        CHECK(make_euler_order(euler_axis(o, 0), euler_axis(o, 1), euler_axis(o, 2), is_intrinsic(o)) == o);
    }
    // A value outside the 24 (only a cast makes one) has no name.
    CHECK(to_string(static_cast<euler_order>(24)).empty());
    CHECK(to_string(static_cast<euler_order>(-1), euler_order_style::scipy).empty());
    CHECK_FALSE(make_euler_order(0, 0, 1, true).has_value());
    CHECK_FALSE(make_euler_order(0, 1, 1, false).has_value());
    CHECK_FALSE(make_euler_order(0, 1, 3, false).has_value());
    CHECK_FALSE(make_euler_order(-1, 1, 2, false).has_value());
}

TEST_CASE_TEMPLATE(
    "to_mat3(angles, order) is the product of elementary rotations: extrinsic Rc Rb Ra, intrinsic Ra Rb Rc", T,
    ROTA_TEST_SCALARS) {
    rng g(0xe001);
    // The closed form against the definition computed in long double; for T = long double the
    // reference has the same precision, hence the closed-form bound once more for it.
    const long double bound = closed_form_bound<T>() + closed_form_bound<long double>();
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        worst w;
        for (int k = 0; k < 3000; ++k) {
            const vec3<T> a{g.uniform(-two_pi<T>, two_pi<T>), g.uniform(-two_pi<T>, two_pi<T>),
                            g.uniform(-two_pi<T>, two_pi<T>)};
            w.add(max_abs_diff(to_mat3(a, o), product_matrix(cast<long double>(a), o)), cast<long double>(a));
        }
        INFO(name_of(o), " worst at ", w.input);
        CHECK(w.error <= bound);
    }
}

TEST_CASE_TEMPLATE("docs/euler.md's convention: extrinsic about fixed axes, intrinsic about moving axes", T, float,
                   double) {
    rng g(0xe002);
    const T tol = T(4 * closed_form_bound<T>());  // two closed forms, each within closed_form_bound
    for (int k = 0; k < 1000; ++k) {
        const vec3<T> a = g.vec3_in(-pi<T>, pi<T>);
        CHECK(approx_equal(to_mat3(a, euler_order::extrinsic_xyz),
                           rota_test::rz(a.z) * rota_test::ry(a.y) * rota_test::rx(a.x), tol));
        CHECK(approx_equal(to_mat3(a, euler_order::intrinsic_xyz),
                           rota_test::rx(a.x) * rota_test::ry(a.y) * rota_test::rz(a.z), tol));
        // Intrinsic: about x, then about the moved y axis, then about the twice-moved z axis.
        const mat3<T> r0 = rota_test::rx(a.x);
        const vec3<T> y1 = r0 * vec3<T>{0, 1, 0};
        const mat3<T> r1 = to_mat3(from_axis_angle(y1, a.y)) * r0;
        const vec3<T> z2 = r1 * vec3<T>{0, 0, 1};
        const mat3<T> moving = to_mat3(from_axis_angle(z2, a.z)) * r1;
        CHECK(approx_equal(to_mat3(a, euler_order::intrinsic_xyz), moving, T(64) * epsilon<T>));  // ~6 conversions
    }
}

TEST_CASE_TEMPLATE("to_quat(angles, order) is the product of the elementary quaternions, from half angles", T, float,
                   double, long double) {
    rng g(0xe003);
    // Each component: <= 2 terms of 3 half-angle sin/cos (2u each) and one addition, sum of
    // |terms| <= 1: gamma_4 + 6u; for long double the reference adds as much again.
    const long double bound = gamma<T>(4) + 6 * unit_roundoff<T> + gamma<long double>(16);
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        worst w;
        for (int k = 0; k < 3000; ++k) {
            const vec3<T> a{g.uniform(-two_pi<T>, two_pi<T>), g.uniform(-two_pi<T>, two_pi<T>),
                            g.uniform(-two_pi<T>, two_pi<T>)};
            w.add(max_abs_diff(to_quat(a, o), product_quat(cast<long double>(a), o)), cast<long double>(a));
        }
        INFO(name_of(o), " worst at ", w.input);
        CHECK(w.error <= bound);
    }
}

TEST_CASE_TEMPLATE("reversed_order: intrinsic abc with (a0, a1, a2) is extrinsic cba with (a2, a1, a0)", T, float,
                   double) {
    static_assert(reversed_order(euler_order::intrinsic_xyz) == euler_order::extrinsic_zyx);
    static_assert(reversed_order(euler_order::extrinsic_zxz) == euler_order::intrinsic_zxz);
    rng g(0xe004);
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        CHECK(reversed_order(reversed_order(o)) == o);
        for (int k = 0; k < 100; ++k) {
            const vec3<T> a = g.vec3_in(-pi<T>, pi<T>), r{a.z, a.y, a.x};
            // Both reduce to the same product R_i(alpha) R_j(beta) R_k(gamma): the same operations.
            CHECK(to_mat3(a, o) == to_mat3(r, reversed_order(o)));
            CHECK(to_quat(a, o) == to_quat(r, reversed_order(o)));
        }
    }
}

// ---- round trips ----------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("round trip of 10^4 uniformly random rotations per order, from matrices and from quaternions", T,
                   float, double) {
    rng g(0xe005);
    const long double bound = rebuild_bound<T>();
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        worst from_matrix, from_quat;
        int out_of_range = 0;
        for (int k = 0; k < 10000; ++k) {
            const quat<long double> q = g.unit_quat<long double>();
            const mat3<long double> r = to_mat3(q);
            const euler_result<T> em = to_euler(cast<T>(r), o), eq = to_euler(cast<T>(q), o);
            out_of_range += (in_range(em.angles, o) ? 0 : 1) + (in_range(eq.angles, o) ? 0 : 1);
            const vec3<long double> tag{q.x, q.y, q.z};
            // A lock (a measure-zero event) costs up to 2 x the tolerance (see tally::add).
            from_matrix.add(rebuild_error(em.angles, o, r) - (em.gimbal_lock ? 2 * ld(euler_lock_tolerance<T>) : 0),
                            tag);
            from_quat.add(rebuild_error(eq.angles, o, r) - (eq.gimbal_lock ? 2 * ld(euler_lock_tolerance<T>) : 0), tag);
        }
        INFO(name_of(o), " worst from a matrix at q.xyz = ", from_matrix.input, ", from a quaternion at ",
             from_quat.input);
        CHECK(out_of_range == 0);
        CHECK(from_matrix.error <= bound);
        CHECK(from_quat.error <= bound);
    }
}

TEST_CASE_TEMPLATE("to_euler recovers 10^4 angle triples per order drawn in the canonical ranges", T, float, double) {
    rng g(0xe006);
    const long double bound = rebuild_bound<T>();
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        tally from_matrix, from_quat;
        for (int k = 0; k < 10000; ++k) {
            const vec3<long double> a = cast<long double>(random_angles<T>(g, o));
            const mat3<long double> r = product_matrix(a, o);
            from_matrix.add(to_euler(cast<T>(r), o), a, o, r);
            from_quat.add(to_euler(cast<T>(product_quat(a, o)), o), a, o, r);
        }
        INFO(name_of(o));
        from_matrix.check(bound);
        from_quat.check(bound);
    }
}

// ---- gimbal lock ----------------------------------------------------------------------------------------------

TEST_CASE("the lecture's gimbal-lock slide: Rx(a) Ry(pi/2) Rz(c) depends on a + c only") {
    rng g(0xe007);
    for (int k = 0; k < 1000; ++k) {
        const double a = g.uniform(-pi<double>, pi<double>), c = g.uniform(-pi<double>, pi<double>);
        const mat3d r = rota_test::rx(a) * rota_test::ry(half_pi<double>) * rota_test::rz(c);
        const euler_result<double> e = to_euler(r, euler_order::intrinsic_xyz);
        CHECK(e.gimbal_lock);
        CHECK(e.angles.z == 0.0);
        // The product's entries are within 2 closed_form_bound; a0 is one atan2 of two of them.
        CHECK(angle_diff(ld(e.angles.x), ld(a) + ld(c)) <= 2 * closed_form_bound<double>() + rebuild_bound<double>());
        CHECK(rota_test::abs_diff(e.angles.y, pi_ld / 2) <= rebuild_bound<double>());
    }
}

TEST_CASE_TEMPLATE("exactly at gimbal lock, every order: gimbal_lock, a2 = +0, the free angle in a0, exact rebuild", T,
                   float, double) {
    rng g(0xe008);
    const long double tau = ld(euler_lock_tolerance<T>);
    // Inputs built in T carry their own error (closed forms <= closed_form_bound; a quaternion's
    // component error doubles in the matrix, plus the conversion): <= 3 closed_form_bound.
    const long double built_bound = rebuild_bound<T>() + 2 * tau + 3 * closed_form_bound<T>();
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const T locks[2] = {is_tait_bryan(o) ? half_pi<T> : T(0), is_tait_bryan(o) ? -half_pi<T> : pi<T>};
        worst exact_input, built;
        int flagged = 0, cases = 0, out_of_range = 0, bad_a2 = 0, bad_a1 = 0;
        for (const T lock : locks) {
            for (int k = 0; k < 500; ++k) {
                const vec3<T> a{g.uniform(-pi<T>, pi<T>), lock, g.uniform(-pi<T>, pi<T>)};
                const vec3<long double> a_ld = cast<long double>(a);
                const mat3<long double> r = product_matrix(a_ld, o);
                // The first two: exactly locked input, rounded once (T's lock angle is within u pi/2
                // of the true one); the others are built in T, as a user would.
                const euler_result<T> results[8] = {to_euler(cast<T>(r), o),
                                                    to_euler(cast<T>(product_quat(a_ld, o)), o),
                                                    to_euler(to_mat3(a, o), o),
                                                    to_euler(to_quat(a, o), o),
                                                    to_euler(product_matrix(a, o), o),
                                                    to_euler(product_quat(a, o), o),
                                                    to_euler(to_mat3(to_quat(a, o)), o),
                                                    to_euler(to_quat(product_matrix(a, o)), o)};
                for (int n = 0; n < 8; ++n) {
                    const euler_result<T>& e = results[n];
                    ++cases;
                    flagged += e.gimbal_lock ? 1 : 0;
                    out_of_range += in_range(e.angles, o) ? 0 : 1;
                    bad_a2 += (e.angles.z == T(0) && !std::signbit(e.angles.z)) ? 0 : 1;
                    bad_a1 += rota_test::abs_diff(e.angles.y, a.y) <= rebuild_bound<T>() ? 0 : 1;
                    if (n < 2)
                        exact_input.add(rebuild_error(e.angles, o, r) - 2 * ld(epsilon<T>), a_ld);
                    else
                        built.add(rebuild_error(e.angles, o, r), a_ld);
                }
            }
        }
        INFO(name_of(o), " worst exact input at ", exact_input.input, ", worst built input at ", built.input);
        CHECK(flagged == cases);
        CHECK(out_of_range == 0);
        CHECK(bad_a2 == 0);
        CHECK(bad_a1 == 0);
        CHECK(exact_input.error <= rebuild_bound<T>());
        CHECK(built.error <= built_bound);
    }
}

TEST_CASE_TEMPLATE("near gimbal lock: 1e-7 and 1e-4 rad, and just inside (tau/2) and outside (2 tau) the tolerance", T,
                   float, double) {
    rng g(0xe009);
    const long double tau = ld(euler_lock_tolerance<T>), bound = rebuild_bound<T>();
    const long double distances[4] = {tau / 2, 2 * tau, 1e-7L, 1e-4L};
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        for (const long double d : distances) {
            // 1e-7 is inside the float tolerance (9.5e-7) and outside the double one (1.8e-15).
            const bool expect_lock = d <= tau;
            tally from_matrix, from_quat;
            worst built;  // inputs composed in T, whose small entries carry absolute errors ~ epsilon
            int right_flag = 0, cases = 0;
            for (int side = 0; side < 2; ++side) {
                // a1 moved from each lock value toward the inside of its range.
                const long double a1 =
                    is_tait_bryan(o) ? (side ? -pi_ld / 2 + d : pi_ld / 2 - d) : (side ? pi_ld - d : d);
                for (int k = 0; k < 250; ++k) {
                    const vec3<long double> a{ld(g.uniform(-pi<T>, pi<T>)), a1, ld(g.uniform(-pi<T>, pi<T>))};
                    const mat3<long double> r = product_matrix(a, o);
                    const euler_result<T> em = to_euler(cast<T>(r), o), eq = to_euler(cast<T>(product_quat(a, o)), o);
                    cases += 2;
                    right_flag += (em.gimbal_lock == expect_lock ? 1 : 0) + (eq.gimbal_lock == expect_lock ? 1 : 0);
                    from_matrix.add(em, a, o, r);
                    from_quat.add(eq, a, o, r);
                    // Composed and converted in T, so that the small entries carry absolute errors
                    // of ~epsilon: a0 and a2 are then individually off by ~epsilon / d, but the angles
                    // must still rebuild the input (the second free angle is solved from the matrix
                    // with the first undone). The inputs' own error: <= 4 closed_form_bound (two
                    // products with a rotation P and its transpose, or conversions).
                    const vec3<T> a_t = cast<T>(a);
                    const mat3<long double> r_t = product_matrix(cast<long double>(a_t), o);
                    const quat<T> p = g.unit_quat<T>();
                    const mat3<T> pm = to_mat3(p);
                    const long double input_error = 4 * closed_form_bound<T>();
                    const euler_result<T> composed[4] = {to_euler(product_matrix(a_t, o) * pm * transpose(pm), o),
                                                         to_euler(product_quat(a_t, o) * p * conjugate(p), o),
                                                         to_euler(to_mat3(product_quat(a_t, o)), o),
                                                         to_euler(to_quat(product_matrix(a_t, o)), o)};
                    for (const euler_result<T>& e : composed)
                        built.add(rebuild_error(e.angles, o, r_t) - input_error -
                                      (e.gimbal_lock ? 2 * lock_distance(ld(a_t.y), o) : 0),
                                  a);
                }
            }
            INFO(name_of(o), " at ", d, " rad from the lock");
            // Exactly at tau / 2 and 2 tau too (the tally's own flag check leaves a band of rounding).
            CHECK(right_flag == cases);
            // Inside: a2 = +0, a1 within the bound, the rebuild within the bound plus 2 d; outside:
            // the rebuild within the bound, a1 too, a0 and a2 within bound / sin(d).
            from_matrix.check(bound);
            from_quat.check(bound);
            INFO("worst composed input at ", built.input);
            CHECK(built.error <= bound);
        }
    }
}

TEST_CASE("the lock tolerance can be chosen: 0 flags only an exact lock, 1e-3 flags 1e-4 at a cost <= 2e-4") {
    rng g(0xe00a);
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const long double lock = is_tait_bryan(o) ? pi_ld / 2 : 0;
        for (int k = 0; k < 100; ++k) {
            const vec3<long double> a{ld(g.uniform(-3.0, 3.0)), lock - 1e-4L, ld(g.uniform(-3.0, 3.0))};
            const mat3<long double> r = product_matrix(a, o);
            const euler_result<double> e = to_euler(cast<double>(r), o, 1e-3);
            CHECK(e.gimbal_lock);
            CHECK(e.angles.z == 0.0);
            CHECK(rebuild_error(e.angles, o, r) <= 2e-4L + rebuild_bound<double>());
            const euler_result<double> eq = to_euler(cast<double>(product_quat(a, o)), o, 1e-3);
            CHECK(eq.gimbal_lock);
            CHECK(rebuild_error(eq.angles, o, r) <= 2e-4L + rebuild_bound<double>());
            CHECK_FALSE(to_euler(cast<double>(r), o, 0.0).gimbal_lock);
        }
        // Tolerance 0 flags an exact lock only: R_j(pi/2) with exact zeros (T(pi/2) has a cosine of
        // 6e-17, so build it by rounding), or the identity for a proper Euler order.
        mat3d exact = elementary(euler_axis(o, 1), is_tait_bryan(o) ? half_pi<double> : 0.0);
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t r2 = 0; r2 < 3; ++r2) exact(r2, c) = std::round(exact(r2, c));
        CHECK(to_euler(exact, o, 0.0).gimbal_lock);
        CHECK_FALSE(
            to_euler(elementary(euler_axis(o, 1), is_tait_bryan(o) ? half_pi<double> : 1e-100), o, 0.0).gimbal_lock);
    }
}

// ---- GLM and Eigen: the rows of docs/euler.md ------------------------------------------------------------------

namespace {
template <class T>
using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;
template <class T>
struct glm_row {
    const char* name;
    glm_mat4<T> (*build)(T const&, T const&, T const&);
    void (*extract)(glm_mat4<T> const&, T&, T&, T&);
};
template <class T>
const glm_row<T>* glm_rows() {
    static const glm_row<T> rows[12] = {
        {"XYZ", glm::eulerAngleXYZ<T>, glm::extractEulerAngleXYZ<T>},
        {"XZY", glm::eulerAngleXZY<T>, glm::extractEulerAngleXZY<T>},
        {"YXZ", glm::eulerAngleYXZ<T>, glm::extractEulerAngleYXZ<T>},
        {"YZX", glm::eulerAngleYZX<T>, glm::extractEulerAngleYZX<T>},
        {"ZXY", glm::eulerAngleZXY<T>, glm::extractEulerAngleZXY<T>},
        {"ZYX", glm::eulerAngleZYX<T>, glm::extractEulerAngleZYX<T>},
        {"XYX", glm::eulerAngleXYX<T>, glm::extractEulerAngleXYX<T>},
        {"XZX", glm::eulerAngleXZX<T>, glm::extractEulerAngleXZX<T>},
        {"YXY", glm::eulerAngleYXY<T>, glm::extractEulerAngleYXY<T>},
        {"YZY", glm::eulerAngleYZY<T>, glm::extractEulerAngleYZY<T>},
        {"ZXZ", glm::eulerAngleZXZ<T>, glm::extractEulerAngleZXZ<T>},
        {"ZYZ", glm::eulerAngleZYZ<T>, glm::extractEulerAngleZYZ<T>},
    };
    return rows;
}
}  // namespace

TEST_CASE_TEMPLATE("glm::eulerAngleXYZ ... eulerAngleZYZ(t1, t2, t3) = to_mat3({t1, t2, t3}, intrinsic_xyz ... zyz)", T,
                   float, double) {
    rng g(0xe00b);
    const T tol = T(2 * closed_form_bound<T>());  // two closed forms of the same product
    for (int n = 0; n < 12; ++n) {
        const glm_row<T>& row = glm_rows<T>()[n];
        // The uppercase name parses as the intrinsic order, which is what GLM builds.
        const euler_order o = *parse_euler_order(row.name);
        REQUIRE(is_intrinsic(o));
        for (int k = 0; k < 1000; ++k) {
            const vec3<T> a = g.vec3_in(-pi<T>, pi<T>);
            INFO("glm::eulerAngle", row.name, " at ", a);
            CHECK(approx_equal(linear_part(from_glm(row.build(a.x, a.y, a.z))), to_mat3(a, o), tol));
        }
    }
    for (int k = 0; k < 1000; ++k) {
        const vec3<T> a = g.vec3_in(-pi<T>, pi<T>);
        // yawPitchRoll(yaw, pitch, roll) = Ry(yaw) Rx(pitch) Rz(roll); orientate4(v) = yawPitchRoll(v.z, v.x, v.y).
        CHECK(approx_equal(linear_part(from_glm(glm::yawPitchRoll(a.x, a.y, a.z))),
                           to_mat3(a, euler_order::intrinsic_yxz), tol));
        CHECK(approx_equal(linear_part(from_glm(glm::orientate4(to_glm(a)))),
                           to_mat3(vec3<T>{a.z, a.x, a.y}, euler_order::intrinsic_yxz), tol));
    }
}

TEST_CASE_TEMPLATE(
    "glm::extractEulerAngle* = to_euler(m, intrinsic_*) away from the lock; at the lock only rota sets a2 = 0", T,
    float, double) {
    rng g(0xe00c);
    // Both are within rebuild_bound / s of the exact angles, s >= 0.1 here.
    const long double bound = 2 * rebuild_bound<T>() / 0.1L;
    for (int n = 0; n < 12; ++n) {
        const glm_row<T>& row = glm_rows<T>()[n];
        const euler_order o = *parse_euler_order(row.name);
        worst w;
        for (int k = 0; k < 1000; ++k) {
            const vec3<T> a = random_angles<T>(g, o, 0.1L);
            const mat3<T> r = to_mat3(a, o);
            T t1 = 0, t2 = 0, t3 = 0;
            row.extract(to_glm(to_mat4(r)), t1, t2, t3);
            const euler_result<T> e = to_euler(r, o);
            w.add(std::fmax(std::fmax(angle_diff(ld(t1), ld(e.angles.x)), angle_diff(ld(t2), ld(e.angles.y))),
                            angle_diff(ld(t3), ld(e.angles.z))),
                  cast<long double>(a));
        }
        INFO("glm::extractEulerAngle", row.name, " worst at ", w.input);
        CHECK(w.error <= bound);
        // At the lock (a user-built exact lock), both rebuild the rotation, but GLM's t3 is whatever
        // the rounding of the near-zero entries makes it, while rota returns a2 = 0.
        int glm_t3_nonzero = 0;
        for (int k = 0; k < 100; ++k) {
            const vec3<T> a{g.uniform(T(0.1), T(3)), is_tait_bryan(o) ? half_pi<T> : T(0), g.uniform(T(0.1), T(3))};
            const mat3<T> r = to_mat3(a, o);
            T t1 = 0, t2 = 0, t3 = 0;
            row.extract(to_glm(to_mat4(r)), t1, t2, t3);
            const euler_result<T> e = to_euler(r, o);
            CHECK(e.gimbal_lock);
            CHECK(e.angles.z == T(0));
            glm_t3_nonzero += t3 != T(0) ? 1 : 0;
            const mat3<long double> exact = product_matrix(cast<long double>(a), o);
            CHECK(rebuild_error(vec3<T>{t1, t2, t3}, o, exact) <= rebuild_bound<T>() + 2 * closed_form_bound<T>());
            CHECK(rebuild_error(e.angles, o, exact) <=
                  rebuild_bound<T>() + 2 * ld(euler_lock_tolerance<T>) + 2 * closed_form_bound<T>());
        }
        CHECK(glm_t3_nonzero > 50);
    }
}

TEST_CASE_TEMPLATE(
    "glm::quat(vec3) = to_quat(v, extrinsic_xyz); glm::eulerAngles(q) = to_euler(q, extrinsic_xyz) off the lock", T,
    float, double) {
    rng g(0xe00d);
    const T quat_tol = T(2 * (gamma<T>(4) + 6 * unit_roundoff<T>));  // two closed forms of the same product
    const long double bound = 2 * rebuild_bound<T>() / 0.1L;         // asin's and atan2's conditioning <= 10
    for (int k = 0; k < 10000; ++k) {
        const vec3<T> a = random_angles<T>(g, euler_order::extrinsic_xyz, 0.1L);
        const quat<T> q = to_quat(a, euler_order::extrinsic_xyz);
        CHECK(approx_equal(from_glm(glm::qua<T>(to_glm(a))), q, quat_tol));
        const vec3<T> pyr = from_glm(glm::eulerAngles(to_glm(q)));  // (pitch, yaw, roll)
        const euler_result<T> e = to_euler(q, euler_order::extrinsic_xyz);
        INFO("angles ", a, ": glm ", pyr, ", rota ", e.angles);
        CHECK(angle_diff(ld(pyr.x), ld(e.angles.x)) <= bound);
        CHECK(rota_test::abs_diff(pyr.y, e.angles.y) <= bound);
        CHECK(angle_diff(ld(pyr.z), ld(e.angles.z)) <= bound);
    }
}

TEST_CASE_TEMPLATE(
    "known GLM failure: glm::eulerAngles at gimbal lock rebuilds a wrong rotation; rota's angles are exact", T, float,
    double) {
    // peers-features-and-bugs.md: "GLM's eulerAngles returns a wrong rotation at lock". Its yaw is
    // asin(clamp(...)), and at the lock its pitch falls back to 2 atan(x, w) while roll is still
    // computed, so the free angle is counted twice.
    const euler_order o = euler_order::extrinsic_xyz;
    rng g(0xe00e);
    int glm_wrong = 0;
    for (int k = 0; k < 100; ++k) {
        const vec3<T> a{g.uniform(T(0.2), T(3)), (k % 2) ? half_pi<T> : -half_pi<T>, g.uniform(T(-3), T(-0.2))};
        const quat<T> q = to_quat(a, o);
        const mat3<long double> exact = product_matrix(cast<long double>(a), o);
        const vec3<T> pyr = from_glm(glm::eulerAngles(to_glm(q)));
        const euler_result<T> e = to_euler(q, o);
        CHECK(e.gimbal_lock);
        CHECK(e.angles.z == T(0));
        // rota: the rebuild bound, plus 2 x the input's distance to the lock, plus its own rounding.
        CHECK(rebuild_error(e.angles, o, exact) <=
              rebuild_bound<T>() + 2 * ld(euler_lock_tolerance<T>) + 2 * closed_form_bound<T>());
        glm_wrong += rebuild_error(pyr, o, exact) > 1e-4L ? 1 : 0;
    }
    // Measured: in double 96 of these 100 cases rebuild 1e-4 to 2 away (e.g. (0.3, pi/2, -0.7): 0.35),
    // in float 68 (3e-4 to 2; its pitch even leaves [-pi, pi]). rota: none.
    CHECK(glm_wrong >= (std::is_same_v<T, float> ? 50 : 90));
    // Near the lock, asin loses half the digits: 1e-7 rad away GLM rebuilds ~1e-9 away in double.
    if (std::is_same_v<T, double>) {
        const vec3<long double> a{0.3L, pi_ld / 2 - 1e-7L, -0.7L};
        const quat<long double> q = product_quat(a, o);
        const mat3<long double> exact = product_matrix(a, o);
        const vec3<T> pyr = from_glm(glm::eulerAngles(to_glm(cast<T>(q))));
        const euler_result<T> e = to_euler(cast<T>(q), o);
        CHECK_FALSE(e.gimbal_lock);
        CHECK(rebuild_error(e.angles, o, exact) <= rebuild_bound<T>());
        CHECK(rebuild_error(pyr, o, exact) > 1e-10L);
    }
}

TEST_CASE("GLM #737 is the range, not a bug: eulerAngles(quat(vec3(0, 100 deg, 0))) = (180, 80, 180) deg, as rota's") {
    const quatd q = from_glm(glm::dquat(glm::dvec3(0, glm::radians(100.0), 0)));
    const vec3d pyr = from_glm(glm::eulerAngles(to_glm(q)));
    const euler_result<double> e = to_euler(q, euler_order::extrinsic_xyz);
    // a1 in [-90, 90] deg: 100 deg of yaw is the same rotation as (180, 80, 180) deg.
    for (const vec3d& v : {pyr, e.angles}) {
        CHECK(std::fabs(std::fabs(v.x) - pi<double>) <= 1e-12);
        CHECK(std::fabs(v.y - radians(80.0)) <= 1e-12);
        CHECK(std::fabs(std::fabs(v.z) - pi<double>) <= 1e-12);
    }
    CHECK(rebuild_error(e.angles, euler_order::extrinsic_xyz, cast<long double>(to_mat3(q))) <= 1e-15L);
}

TEST_CASE_TEMPLATE(
    "Eigen's m.eulerAngles(a0, a1, a2) is intrinsic; its first angle in [0, pi] makes round trips surprising", T, float,
    double) {
    // drake#3533 / pinocchio PR #1158: ZYX(-0.2, 0.1, 0.05) comes back as (2.94, 3.04, -3.09).
    {
        const vec3<T> a{T(-0.2), T(0.1), T(0.05)};
        const mat3<T> r = to_mat3(a, euler_order::intrinsic_zyx);
        const vec3<T> eigen = from_eigen(Eigen::Matrix<T, 3, 1>(to_eigen(r).eulerAngles(2, 1, 0)));
        const T tol = T(2 * rebuild_bound<T>());
        CHECK(approx_equal(eigen, vec3<T>{pi<T> - T(0.2), pi<T> - T(0.1), T(0.05) - pi<T>}, tol));
        CHECK(approx_equal(to_euler(r, euler_order::intrinsic_zyx).angles, a, tol));
    }
    rng g(0xe00f);
    const long double bound = 2 * rebuild_bound<T>() / 0.1L;
    for (int i = 12; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const Eigen::Index e0 = euler_axis(o, 0), e1 = euler_axis(o, 1), e2 = euler_axis(o, 2);
        worst rebuild, agree;
        int same = 0;
        for (int k = 0; k < 2000; ++k) {
            const vec3<T> a = random_angles<T>(g, o, 0.1L);
            const mat3<T> r = to_mat3(a, o);
            const vec3<T> eigen = from_eigen(Eigen::Matrix<T, 3, 1>(to_eigen(r).eulerAngles(e0, e1, e2)));
            const mat3<long double> exact = product_matrix(cast<long double>(a), o);
            CHECK(eigen.x >= T(0));
            CHECK(eigen.x <= pi<T>);
            rebuild.add(rebuild_error(eigen, o, exact), cast<long double>(a));
            // Eigen returns rota's triple when its a0 is in (0, pi), else the twin solution
            // (a0 + pi, pi - a1 or -a1, a2 + pi) of the same rotation (mod 2 pi).
            const euler_result<T> e = to_euler(r, o);
            if (std::fabs(e.angles.x) < T(1e-3) || std::fabs(e.angles.x) > pi<T> - T(1e-3)) continue;
            const bool rota_in_eigen_range = e.angles.x > T(0);
            same += rota_in_eigen_range ? 1 : 0;
            const vec3<long double> expected =
                rota_in_eigen_range
                    ? cast<long double>(e.angles)
                    : vec3<long double>{ld(e.angles.x) + pi_ld, (is_tait_bryan(o) ? pi_ld : 0) - ld(e.angles.y),
                                        ld(e.angles.z) + pi_ld};
            agree.add(std::fmax(std::fmax(angle_diff(ld(eigen.x), expected.x), angle_diff(ld(eigen.y), expected.y)),
                                angle_diff(ld(eigen.z), expected.z)),
                      cast<long double>(a));
        }
        INFO(name_of(o), " worst rebuild at ", rebuild.input, ", worst agreement at ", agree.input);
        CHECK(rebuild.error <= 2 * rebuild_bound<T>() + closed_form_bound<T>());
        CHECK(agree.error <= bound);
        CHECK(same > 800);   // about half of the cases agree ...
        CHECK(same < 1200);  // ... and about half come back as the other solution
    }
}

// ---- bad input -----------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("non-finite angles give all-NaN matrices and quaternions", T, float, double) {
    const T bad[3] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()};
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        for (const T b : bad)
            for (std::size_t n = 0; n < 3; ++n) {
                vec3<T> a{T(0.1), T(0.2), T(0.3)};
                a[n] = b;
                const mat3<T> m = to_mat3(a, o);
                for (std::size_t c = 0; c < 3; ++c)
                    for (std::size_t r = 0; r < 3; ++r) CHECK(std::isnan(m(r, c)));
                const quat<T> q = to_quat(a, o);
                CHECK((std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w)));
            }
    }
}

TEST_CASE_TEMPLATE("non-finite matrices and quaternions give NaN angles and gimbal_lock = false", T, float, double) {
    const T bad[3] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()};
    const auto all_nan = [](const euler_result<T>& e) {
        return std::isnan(e.angles.x) && std::isnan(e.angles.y) && std::isnan(e.angles.z) && !e.gimbal_lock;
    };
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        for (const T b : bad) {
            for (std::size_t c = 0; c < 3; ++c)
                for (std::size_t r = 0; r < 3; ++r) {
                    mat3<T> m = mat3<T>::identity();
                    m(r, c) = b;
                    CHECK(all_nan(to_euler(m, o)));
                }
            for (std::size_t n = 0; n < 4; ++n) {
                quat<T> q{T(0.5), T(0.5), T(0.5), T(0.5)};
                (n == 0 ? q.x : n == 1 ? q.y : n == 2 ? q.z : q.w) = b;
                CHECK(all_nan(to_euler(q, o)));
            }
        }
    }
}

TEST_CASE_TEMPLATE("the zero quaternion is the identity; scaled quaternions and matrices give the same angles", T,
                   float, double) {
    rng g(0xe010);
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const euler_result<T> zero = to_euler(quat<T>{0, 0, 0, 0}, o);
        CHECK(zero.angles == vec3<T>{});
        CHECK(zero.gimbal_lock == is_proper_euler(o));                // the identity is a proper-Euler lock (a1 = 0)
        const euler_result<T> zero_m = to_euler(mat3<T>::zero(), o);  // no rotation: documented (0, 0, 0)
        CHECK(zero_m.angles == vec3<T>{});
        CHECK(zero_m.gimbal_lock);
        for (int k = 0; k < 100; ++k) {
            const quat<T> q = g.unit_quat<T>();
            const euler_result<T> e = to_euler(q, o);
            const mat3<T> r = to_mat3(q);
            const euler_result<T> em = to_euler(r, o);
            // Every formula is a ratio; the tiny and huge quaternions go through the rescaling branch.
            for (const T s :
                 {T(4), T(-4), T(1e-3), std::numeric_limits<T>::min(), std::numeric_limits<T>::max() / T(4)}) {
                const euler_result<T> es = to_euler(q * s, o);
                CHECK(rebuild_error(es.angles, o, cast<long double>(r)) <=
                      rebuild_bound<T>() + 2 * closed_form_bound<T>());
            }
            for (const T s : {T(8), T(1e-3), T(1e3)}) {
                const euler_result<T> es = to_euler(r * s, o);
                CHECK(rebuild_error(es.angles, o, cast<long double>(r)) <=
                      rebuild_bound<T>() + 2 * closed_form_bound<T>());
                CHECK(es.gimbal_lock == em.gimbal_lock);
            }
            CHECK(to_euler(-q, o).gimbal_lock == e.gimbal_lock);
        }
    }
}

// ---- names ----------------------------------------------------------------------------------------------------

TEST_CASE("order names parse and format in every style; bad names give nullopt") {
    static_assert(parse_euler_order("rxyz") == euler_order::intrinsic_xyz);
    static_assert(parse_euler_order("sxyz") == euler_order::extrinsic_xyz);
    static_assert(parse_euler_order("XYZ") == euler_order::intrinsic_xyz);
    static_assert(parse_euler_order("zyz") == euler_order::extrinsic_zyz);
    static_assert(parse_euler_order("intrinsic_zyz") == euler_order::intrinsic_zyz);
    static_assert(parse_euler_order("XYZ", euler_order_style::blender) == euler_order::extrinsic_xyz);
    static_assert(!parse_euler_order("xyzw").has_value());
    static_assert(to_string(euler_order::extrinsic_zyz, euler_order_style::shoemake) == "szyz");
    static_assert(to_string(euler_order::intrinsic_zyx, euler_order_style::scipy) == "ZYX");
    static_assert(to_string(euler_order::extrinsic_yxz) == "extrinsic_yxz");
    const euler_order_style all_styles[3] = {euler_order_style::named, euler_order_style::scipy,
                                             euler_order_style::shoemake};
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        for (const euler_order_style s : all_styles) {
            const std::string_view name = to_string(o, s);
            INFO(name);
            CHECK_FALSE(name.empty());
            CHECK(parse_euler_order(name) == o);
            CHECK(parse_euler_order(name, s) == o);
            // Every name is unique across the three styles.
            for (int j = 0; j < order_count; ++j)
                for (const euler_order_style t : all_styles)
                    if (j != i || t != s) CHECK(to_string(order_at(j), t) != name);
        }
        // scipy: lowercase extrinsic, uppercase intrinsic; Shoemake: s = static, r = rotating.
        const std::string_view scipy = to_string(o, euler_order_style::scipy);
        CHECK((scipy[0] >= 'X' && scipy[0] <= 'Z') == is_intrinsic(o));
        CHECK(to_string(o, euler_order_style::shoemake)[0] == (is_intrinsic(o) ? 'r' : 's'));
        CHECK(to_string(o, euler_order_style::shoemake).substr(1) == name_of(o).substr(10));
        // three.js: the 6 intrinsic Tait-Bryan orders; Blender: the 6 extrinsic ones, both uppercase.
        const bool threejs = is_intrinsic(o) && is_tait_bryan(o), blender = !is_intrinsic(o) && is_tait_bryan(o);
        CHECK(to_string(o, euler_order_style::threejs).empty() == !threejs);
        CHECK(to_string(o, euler_order_style::blender).empty() == !blender);
        if (threejs)
            CHECK(parse_euler_order(to_string(o, euler_order_style::threejs), euler_order_style::threejs) == o);
        if (blender) {
            const std::string_view b = to_string(o, euler_order_style::blender);
            CHECK(parse_euler_order(b, euler_order_style::blender) == o);
            // Without the style, "XYZ" is scipy's and three.js's: the intrinsic order of the same letters.
            CHECK(parse_euler_order(b) == make_euler_order(euler_axis(o, 0), euler_axis(o, 1), euler_axis(o, 2), true));
        }
    }
    CHECK(parse_euler_order("XYX", euler_order_style::threejs) == std::nullopt);
    CHECK(parse_euler_order("xyz", euler_order_style::threejs) == std::nullopt);
    CHECK(parse_euler_order("ZXZ", euler_order_style::blender) == std::nullopt);
    for (const char* bad : {"", "x", "xy", "xyzz", "xxy", "xyy", "xYz", "Xyz", "EXTRINSIC_XYZ", "extrinsic_xxy",
                            "extrinsic-xyz", "intrinsic_", "sXYZ", "rxy", "qxyz", " xyz", "xyz ", "xyz\n", "abc"}) {
        INFO('"', bad, '"');
        CHECK(parse_euler_order(bad) == std::nullopt);
        CHECK(parse_euler_order(bad, euler_order_style::blender) == std::nullopt);
    }
    // A string_view that is not null-terminated and one with an embedded null.
    const char buffer[] = {'x', 'y', 'z', 'w'};
    CHECK(parse_euler_order(std::string_view(buffer, 3)) == euler_order::extrinsic_xyz);
    CHECK(parse_euler_order(std::string_view("xy\0", 3)) == std::nullopt);
}

// ---- per-axis storage and the peers that use it ------------------------------------------------------------------

TEST_CASE_TEMPLATE("per-axis angles (three.js, Blender, Unity): regroup by axis, and back", T, float, double) {
    static_assert(to_per_axis_angles(vec3<double>{1, 2, 3}, euler_order::intrinsic_zyx) == vec3<double>{3, 2, 1});
    static_assert(from_per_axis_angles(vec3<double>{1, 2, 3}, euler_order::extrinsic_yzx) == vec3<double>{2, 3, 1});
    rng g(0xe011);
    for (int i = 0; i < order_count; ++i) {
        const euler_order o = order_at(i);
        const vec3<T> a = g.vec3_in(-pi<T>, pi<T>);
        if (is_proper_euler(o)) {
            const vec3<T> p = to_per_axis_angles(a, o), s = from_per_axis_angles(a, o);
            CHECK((std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z)));
            CHECK((std::isnan(s.x) && std::isnan(s.y) && std::isnan(s.z)));
            continue;
        }
        CHECK(from_per_axis_angles(to_per_axis_angles(a, o), o) == a);
        // The angle about each axis is the one applied about it, whatever its position.
        const vec3<T> per_axis = to_per_axis_angles(a, o);
        for (int n = 0; n < 3; ++n)
            CHECK(per_axis[static_cast<std::size_t>(euler_axis(o, n))] == a[static_cast<std::size_t>(n)]);
    }
    // THREE.Euler(x, y, z, 'ZYX') is Rz(z) Ry(y) Rx(x): reading its (x, y, z) as rota's (a0, a1, a2)
    // is the import trap.
    const vec3<T> xyz{T(0.1), T(0.2), T(0.3)};
    const euler_order zyx = *parse_euler_order("ZYX", euler_order_style::threejs);
    const T tol = T(4 * closed_form_bound<T>());
    CHECK(approx_equal(to_mat3(from_per_axis_angles(xyz, zyx), zyx),
                       rota_test::rz(xyz.z) * rota_test::ry(xyz.y) * rota_test::rx(xyz.x), tol));
    CHECK_FALSE(
        approx_equal(to_mat3(xyz, zyx), rota_test::rz(xyz.z) * rota_test::ry(xyz.y) * rota_test::rx(xyz.x), T(0.01)));
    // Unity's Quaternion.Euler(x, y, z): z about z, then x about x, then y about y, about fixed axes:
    // extrinsic_zxy of the per-axis angles, i.e. intrinsic_yxz of (y, x, z) (numerically: Unity is
    // left-handed, see docs/euler.md).
    const euler_order unity = euler_order::extrinsic_zxy;
    CHECK(to_quat(from_per_axis_angles(xyz, unity), unity) ==
          to_quat(vec3<T>{xyz.y, xyz.x, xyz.z}, euler_order::intrinsic_yxz));
    // Blender's XYZ Euler is Rz Ry Rx (extrinsic), and Blender's (90, 90, 0) deg is
    // ((0, 1, 0), (0, 0, -1), (-1, 0, 0)) (the devtalk thread cited in docs/euler.md).
    const euler_order blender_xyz = *parse_euler_order("XYZ", euler_order_style::blender);
    const mat3<T> b = to_mat3(from_per_axis_angles(vec3<T>{half_pi<T>, half_pi<T>, 0}, blender_xyz), blender_xyz);
    CHECK(approx_equal(b, mat3<T>::from_rows({0, 1, 0}, {0, 0, -1}, {-1, 0, 0}), T(4) * epsilon<T>));
}

// ---- the naive interpolation --------------------------------------------------------------------------------------

TEST_CASE("lerp_euler_angles_naive interpolates angles, not rotations: not the geodesic, the long way across +-pi") {
    static_assert(lerp(vec3<double>{1, 2, 3}, vec3<double>{3, 2, 1}, 0.5) == vec3<double>{2, 2, 2});
    static_assert(lerp(vec3<double>{1, 2, 3}, vec3<double>{5, 6, 7}, 1.0) == vec3<double>{5, 6, 7});
    const euler_order o = euler_order::intrinsic_xyz;
    // slerp(q1, q2, 1/2) = normalize(q1 + q2) when dot(q1, q2) >= 0: the geodesic midpoint.
    const auto geodesic_mid = [](quatd q1, quatd q2) { return normalize(dot(q1, q2) >= 0 ? q1 + q2 : q1 - q2); };
    {
        // A quarter turn about x to a quarter turn about z: the angle-wise midpoint is off the geodesic.
        const vec3d a{half_pi<double>, 0, 0}, b{0, 0, half_pi<double>};
        const quatd mid = to_quat(lerp(a, b, 0.5), o);
        CHECK(angle_between(mid, geodesic_mid(to_quat(a, o), to_quat(b, o))) > 0.1);
    }
    {
        // 170 deg to -170 deg about x: 20 deg apart, but the angles sweep 340 deg through 0.
        const vec3d a{radians(170.0), 0, 0}, b{radians(-170.0), 0, 0};
        const quatd mid = to_quat(lerp(a, b, 0.5), o);
        CHECK(std::fabs(angle_between(mid, to_quat(a, o)) - radians(170.0)) < 1e-12);
        CHECK(std::fabs(angle_between(geodesic_mid(to_quat(a, o), to_quat(b, o)), to_quat(a, o)) - radians(10.0)) <
              1e-12);
    }
}

// ---- noexcept and constexpr ----------------------------------------------------------------------------------------

TEST_CASE("every function is noexcept; the order helpers, names, per-axis and naive lerp are constexpr") {
    const mat3d m{};
    const quatd q{};
    const vec3d a{};
    const euler_order o = euler_order::intrinsic_xyz;
    static_assert(noexcept(to_mat3(a, o))&& noexcept(to_quat(a, o)));
    static_assert(noexcept(to_euler(m, o))&& noexcept(to_euler(q, o)));
    static_assert(noexcept(to_euler(m, o, 1e-9))&& noexcept(to_euler(q, o, 1e-9)));
    static_assert(noexcept(parse_euler_order("xyz"))&& noexcept(to_string(o)));
    static_assert(noexcept(lerp(a, a, 0.5))&& noexcept(to_per_axis_angles(a, o)));
    static_assert(std::is_same_v<decltype(to_euler(mat3f{}, o)), euler_result<float>>);
    static_assert(std::is_trivially_copyable_v<euler_result<double>>);
    constexpr euler_result<double> defaulted{};
    static_assert(defaulted.angles == vec3<double>{} && !defaulted.gimbal_lock);
    constexpr std::optional<euler_order> eigen_zyx = make_euler_order(2, 1, 0, true);
    static_assert(eigen_zyx == euler_order::intrinsic_zyx);
    static_assert(euler_lock_tolerance<double> == 8 * epsilon<double>);
    CHECK(to_euler(m, o).angles == a);  // the identity: (0, 0, 0), not at a Tait-Bryan lock
}
