// SPDX-License-Identifier: MIT
// Tests of rota/batch.hpp: batch::slerp (per-pair t and shared t) and batch::polar against the
// scalar functions and a long double reference, with the scalar functions' documented bounds:
// n = 0, 1, around the block, the SIMD register and the SIMD group sizes, large random n; pointers
// off any vector alignment;
// in place; NaN, infinite and out-of-range lanes among good ones; float, double, long double.
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/batch.hpp>
#include <string>
#include <vector>

#include "support/batch_levels.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::for_each_level;
using rota_test::frobenius_ld;
using rota_test::ld;
using rota_test::level_width;
using rota_test::rng;
using L = long double;

namespace {

template <class T>
constexpr L u = rota_test::unit_roundoff<T>;

template <class T>
constexpr std::size_t block = detail::batch_vectorised<T> ? detail::batch_lanes<T> : 8;

// The slerp register path's width (1 where the level runs T on the portable loops) and its largest
// group of registers (block at the portable level), whose edges the sizes below straddle.
template <class T>
std::size_t simd_width() {
    return level_width<T>() >= 2 ? level_width<T>() : 1;
}
template <class T>
std::size_t simd_group() {
    const std::size_t w = simd_width<T>();
    return w >= 2 ? w * detail::batch_simd_registers : block<T>;
}

#ifdef ROTA_TEST_EXPECT_AVX2
static_assert(ROTA_SIMD_AVX2 == 1, "this build of the tests must be compiled for AVX2 (-mavx2 -mfma)");
#endif

template <class T>
T nan_v() {
    return std::numeric_limits<T>::quiet_NaN();
}

template <class T>
bool same_bits(const T& a, const T& b) {  // equal, or both NaN
    return (a == b) || (std::isnan(a) && std::isnan(b));
}
template <class T>
bool same(const quat<T>& a, const quat<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && same_bits(a.w, b.w);
}
template <class T>
bool same(const mat3<T>& a, const mat3<T>& b) {
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t r = 0; r < 3; ++r)
            if (!same_bits(a(r, c), b(r, c))) return false;
    return true;
}
template <class T>
bool same(const polar_result<T>& a, const polar_result<T>& b) {
    return same(a.rotation, b.rotation) && same(a.stretch, b.stretch) && same_bits(a.sign, b.sign);
}

// ---- slerp ---------------------------------------------------------------------------------------

// The largest |q_i - exact_i| / bound_i over the components, where exact = f1 a + f2 b' is the
// slerp of the rounded inputs in long double (b' = +-b on the short side, W = 2 atan2(|a - b'|,
// |a + b'|)) and bound_i = 18 u (|f1 a_i| + |f2 b'_i|) + u + drift is the error estimate of the
// scalar kernel (derived in tests/test_interpolate.cpp, slerp_tolerance; drift = the inputs'
// distance from unit length, which moves the result by as much). <= 1 passes.
template <class T>
L slerp_error_ratio(const quat<T>& q, const quat<T>& a_in, const quat<T>& b_in, T t) {
    const quat<L> a = cast<L>(a_in);
    quat<L> b = cast<L>(b_in);
    if (dot(a, b) < 0) b = -b;
    const L w = 2 * std::atan2(length(a - b), length(a + b));
    const L f1 = w == 0 ? 1 - ld(t) : std::sin((1 - ld(t)) * w) / std::sin(w);
    const L f2 = w == 0 ? ld(t) : std::sin(ld(t) * w) / std::sin(w);
    const L drift = std::fmax(std::fabs(length(a) - 1), std::fabs(length(b) - 1));
    const quat<L> e = cast<L>(q) - (f1 * a + f2 * b);
    const L ea[4] = {e.x, e.y, e.z, e.w}, aa[4] = {a.x, a.y, a.z, a.w}, ba[4] = {b.x, b.y, b.z, b.w};
    L worst = 0;
    for (int i = 0; i < 4; ++i) {
        const L bound = 18 * u<T> * (std::fabs(f1 * aa[i]) + std::fabs(f2 * ba[i])) + u<T> + drift;
        worst = std::fmax(worst, std::fabs(ea[i]) / bound);
    }
    return worst;
}

template <class T>
struct slerp_case {
    std::vector<quat<T>> a, b;
    std::vector<T> t;
};

// n random pairs: uniform unit quaternions, a fifth of them close pairs (b = a turned by < 1e-3 rad),
// t uniform in [0, 1].
template <class T>
slerp_case<T> random_pairs(rng& g, std::size_t n) {
    slerp_case<T> c;
    for (std::size_t i = 0; i < n; ++i) {
        const quat<T> a = g.unit_quat<T>();
        quat<T> b = g.unit_quat<T>();
        if (i % 5 == 0) {
            const vec3<L> axis = g.unit_vec3<L>();
            b = cast<T>(cast<L>(a) * from_axis_angle(axis, g.uniform(L(0), L(1e-3))));
        }
        c.a.push_back(a);
        c.b.push_back(b);
        c.t.push_back(g.uniform(T(0), T(1)));
    }
    return c;
}

// Checks out[i] against the scalar slerp and the long double reference, for every i < n.
template <class T>
void check_slerp(const quat<T>* a, const quat<T>* b, const T* t, const quat<T>* out, std::size_t n) {
    L worst = 0;
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const quat<T> scalar = slerp(a[i], b[i], t[i]);
        if (!detail::batch_vectorised<T> || !(t[i] >= T(0) && t[i] <= T(1)) || !is_finite(a[i]) || !is_finite(b[i])) {
            // lanes redone by the scalar function (or NaN in, NaN out): the same values exactly
            if (!same(out[i], scalar)) ++mismatches;
            continue;
        }
        worst = std::fmax(worst, slerp_error_ratio(out[i], a[i], b[i], t[i]));
    }
    CHECK(mismatches == 0);
    CHECK(worst <= 1);
}

TEST_CASE_TEMPLATE("batch::slerp equals slerp within its bound for every n around the block size", T,
                   ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(701);
        const std::size_t k = block<T>, w = simd_width<T>(), r = simd_group<T>();
        for (const std::size_t n : {std::size_t(0), std::size_t(1), w - 1 + (w == 1), w, w + 1, k - 1, k, k + 1,
                                    2 * k + 3, r - 1, r, r + 1, r + w, 2 * r + w + 1, std::size_t(1000)}) {
            CAPTURE(n);
            const slerp_case<T> c = random_pairs<T>(g, n);
            std::vector<quat<T>> out(n, quat<T>{nan_v<T>(), nan_v<T>(), nan_v<T>(), nan_v<T>()});
            batch::slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n);
            check_slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n);
        }
        // n = 0 touches nothing: null pointers are fine
        const quat<T>* none = nullptr;
        quat<T>* none_out = nullptr;
        batch::slerp(none, none, static_cast<const T*>(nullptr), none_out, 0);
        batch::slerp(none, none, T(0.5), none_out, 0);
    });
}

TEST_CASE_TEMPLATE("batch::slerp on 10^5 random pairs: the scalar bound, and the ends exact", T, float, double) {
    for_each_level([&] {
        rng g(702);
        const std::size_t n = 100003;  // not a multiple of the block
        slerp_case<T> c = random_pairs<T>(g, n);
        for (std::size_t i = 0; i < n; i += 97) c.t[i] = T(i % 2);  // t = 0 and t = 1 exactly
        std::vector<quat<T>> out(n);
        batch::slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n);
        check_slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n);
        // the kernel's ends are exact, as the scalar slerp's: a at t = 0, +-b at t = 1
        std::size_t inexact_ends = 0;
        for (std::size_t i = 0; i < n; i += 97) {
            const quat<T> want = c.t[i] == T(0) ? c.a[i] : (dot(c.a[i], c.b[i]) < T(0) ? -c.b[i] : c.b[i]);
            if (!(out[i] == want)) ++inexact_ends;
        }
        CHECK(inexact_ends == 0);
    });
}

TEST_CASE_TEMPLATE("batch::slerp: any alignment and in place (out == a, out == b)", T, ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(703);
        // a short array, and one long enough for the SIMD path's alignment peel (n >= 4096)
        for (const std::size_t n : {3 * block<T> + 5, std::size_t(4096) + 2 * block<T> + 3}) {
            CAPTURE(n);
            const slerp_case<T> c = random_pairs<T>(g, n + 3);
            std::vector<quat<T>> reference(n);
            batch::slerp(c.a.data(), c.b.data(), c.t.data(), reference.data(), n);
            // every pointer shifted by 1, 2, 3 elements (4-byte steps for t): none on a 32-byte boundary
            // in common with the others
            for (std::size_t shift = 1; shift <= 3; ++shift) {
                CAPTURE(shift);
                std::vector<quat<T>> a(c.a.begin(), c.a.end()), b(c.b.begin(), c.b.end()), out(n + 3);
                std::vector<T> t(c.t.begin(), c.t.end());
                for (std::size_t i = n; i-- > 0;) {  // move the data up by shift
                    a[i + shift] = c.a[i];
                    b[i + (shift + 1) % 4] = c.b[i];
                    t[i + 4 - shift] = c.t[i];
                }
                batch::slerp(a.data() + shift, b.data() + (shift + 1) % 4, t.data() + 4 - shift, out.data() + 4 - shift,
                             n);
                std::size_t mismatches = 0;
                for (std::size_t i = 0; i < n; ++i)
                    if (!same(out[i + 4 - shift], reference[i])) ++mismatches;
                CHECK(mismatches == 0);  // the same code on the same values: alignment changes nothing
            }
            // in place: the results equal the out-of-place ones
            std::vector<quat<T>> a = c.a, b = c.b;
            batch::slerp(a.data(), c.b.data(), c.t.data(), a.data(), n);
            batch::slerp(c.a.data(), b.data(), c.t.data(), b.data(), n);
            std::size_t mismatches = 0;
            for (std::size_t i = 0; i < n; ++i) mismatches += !same(a[i], reference[i]) + !same(b[i], reference[i]);
            CHECK(mismatches == 0);
        }
    });
}

TEST_CASE_TEMPLATE("batch::slerp: NaN, infinite and out-of-range lanes go the scalar way, the others are unharmed", T,
                   ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(704);
        const std::size_t n = 4 * block<T> + 3 * simd_group<T>() + 7;
        slerp_case<T> c = random_pairs<T>(g, n);
        const T inf = std::numeric_limits<T>::infinity();
        c.t[n - simd_group<T>() - 2] = T(1) + std::numeric_limits<T>::epsilon();  // just outside
        c.t[1] = T(-0.5);                                                         // extrapolation on the libm path
        c.t[2] = T(1.5);
        c.t[3] = nan_v<T>();
        c.t[block<T>] = inf;
        c.t[block<T> + 1] = -inf;
        c.a[5].y = nan_v<T>();
        c.b[block<T> + 2].w = nan_v<T>();
        c.a[n - 1] = {0, 0, 0, 0};  // not unit: finite in, finite out, as the scalar kernel gives
        std::vector<quat<T>> out(n);
        batch::slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n - 1);
        check_slerp(c.a.data(), c.b.data(), c.t.data(), out.data(), n - 1);
        CHECK(std::isnan(out[3].x));
        CHECK(std::isnan(out[5].w));
        CHECK(std::isnan(out[block<T> + 2].x));
        batch::slerp(c.a.data() + n - 1, c.b.data() + n - 1, c.t.data() + n - 1, out.data() + n - 1, 1);
        CHECK(is_finite(out[n - 1]));
        // The same formula as the scalar kernel's, up to rounding (the SIMD path evaluates V by Horner's
        // rule, the scalar one by Estrin's). With a = 0 both are wb b for the unit b: each within the
        // kernel's estimate 18u |wb b_i| + u per component of the exact value (|wb| <= 1), so their
        // difference has a norm below 2 (18u + 2u) = 40u.
        quat<T> scalar;
        // (one precondition report where asserts are on; none in the ci-ndebug build)
        CHECK(rota_test::asserts_during([&] { scalar = slerp(c.a[n - 1], c.b[n - 1], c.t[n - 1]); }) ==
              (ROTA_ASSERTS_ENABLED ? 1 : 0));
        CHECK(ld(length(out[n - 1] - scalar)) <= 40 * u<T>);
    });
}

TEST_CASE_TEMPLATE("batch::slerp with one t for every pair", T, ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(705);
        const std::size_t n = 2 * block<T> + 1;
        const slerp_case<T> c = random_pairs<T>(g, n);
        for (const T t : {T(0), T(0.25), T(0.5), T(1), T(-0.5), T(2), nan_v<T>()}) {
            CAPTURE(t);
            std::vector<quat<T>> out(n), in_place = c.a;
            const std::vector<T> ts(n, t);
            batch::slerp(c.a.data(), c.b.data(), t, out.data(), n);
            check_slerp(c.a.data(), c.b.data(), ts.data(), out.data(), n);
            batch::slerp(in_place.data(), c.b.data(), t, in_place.data(), n);
            std::size_t mismatches = 0;
            for (std::size_t i = 0; i < n; ++i) mismatches += !same(in_place[i], out[i]);
            CHECK(mismatches == 0);
        }
    });
}

// ---- polar ---------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("detail::newton_sqrt: a few ulps for normal x, 0 -> 0, NaN -> NaN, infinity -> not finite", T, float,
                   double) {
    // Error: the seed's 3.5% shrinks to 4e-11 (float, 3 steps) or 2e-21 (double, 4 steps) in exact
    // arithmetic; the last step rounds 4 times (~4u of y relative, damped by nothing) and x y once:
    // <= 5u relative, plus the truncated Newton error.
    rng g(720);
    const L floor_exp = std::log(ld(std::numeric_limits<T>::min())) + 1,
            ceil_exp = std::log(ld(std::numeric_limits<T>::max())) - 1;
    L worst = 0;
    for (int i = 0; i < 100000; ++i) {
        const T x = static_cast<T>(std::exp(g.uniform(floor_exp, ceil_exp)));
        const L exact = std::sqrt(ld(x));
        worst =
            std::fmax(worst, rota_test::abs_diff(detail::newton_sqrt{}(x), exact) / ((5 * u<T> + L(1e-10)) * exact));
    }
    CHECK(worst <= 1);
    CHECK(detail::newton_sqrt{}(T(0)) == T(0));
    CHECK(detail::newton_sqrt{}(T(1)) == doctest::Approx(1).epsilon(4 * static_cast<double>(u<T>)));
    CHECK(std::isnan(detail::newton_sqrt{}(nan_v<T>())));
    CHECK(!std::isfinite(detail::newton_sqrt{}(std::numeric_limits<T>::infinity())));
}

// The worst ratios to the documented bounds of polar.hpp (b = 16 on the Newton path, u the unit
// roundoff, kappa_R = 2 s1 / (s2 + |s3|)): |R^T R - I| <= b u; |M - sign R S| <= b u |M|; and, as
// both the batch and the scalar result are within b u kappa_R (R) and b u |M| (S) of the exact
// factors, |R - R_scalar| <= 2 b u kappa_R and |S - S_scalar| <= 2 b u |M|. sign and the exact
// symmetry of S are compared exactly.
struct polar_worst {
    L orthogonality = 0, backward = 0, rotation = 0, stretch = 0;
    std::size_t sign_or_symmetry = 0, fallback_mismatches = 0, lanes_fast = 0;
};

template <class T>
void check_polar_lane(const mat3<T>& m, const polar_result<T>& p, polar_worst& w) {
    const polar_result<T> s = polar(m);
    mat3<T> x0, c0;
    T det;
    // The active level decides as the batch does: with Kahan's minors where it has FMA.
    const batch::level l = batch::active_level();
    const bool newton = l == batch::level::avx2 || l == batch::level::avx512
                            ? detail::polar_newton_prepare<T, true>(m, x0, c0, det)
                            : detail::polar_newton_prepare(m, x0, c0, det);
    if (!detail::batch_vectorised<T> || !newton) {
        // the scalar path exactly (polar_svd, as polar() does)
        w.fallback_mismatches += !same(p, s);
        return;
    }
    ++w.lanes_fast;
    const L b = 16 * u<T>;
    const mat3<L> M = cast<L>(m), R = cast<L>(p.rotation), S = cast<L>(p.stretch);
    const svd_result<L> d = svd(M);
    const L s1 = d.singular_values.x, s2 = d.singular_values.y, s3 = std::fabs(d.singular_values.z);
    const L kappa_r = 2 * s1 / (s2 + s3);
    w.orthogonality = std::fmax(w.orthogonality, frobenius_ld(transpose(R) * R - mat3<L>::identity()) / b);
    w.backward = std::fmax(w.backward, frobenius_ld(M - R * S * ld(p.sign)) / (b * frobenius_ld(M)));
    w.rotation = std::fmax(w.rotation, frobenius_ld(R - cast<L>(s.rotation)) / (2 * b * kappa_r));
    w.stretch = std::fmax(w.stretch, frobenius_ld(S - cast<L>(s.stretch)) / (2 * b * frobenius_ld(M)));
    w.sign_or_symmetry += !(p.sign == s.sign) + !(p.stretch == transpose(p.stretch));
}

template <class T>
void check_polar(const std::vector<mat3<T>>& m, const std::vector<polar_result<T>>& out, std::size_t n,
                 bool expect_fast = true) {
    polar_worst w;
    for (std::size_t i = 0; i < n; ++i) check_polar_lane(m[i], out[i], w);
    CHECK(w.orthogonality <= 1);
    CHECK(w.backward <= 1);
    CHECK(w.rotation <= 1);
    CHECK(w.stretch <= 1);
    CHECK(w.sign_or_symmetry == 0);
    CHECK(w.fallback_mismatches == 0);
    if (expect_fast && detail::batch_vectorised<T>) CHECK(w.lanes_fast == n);
}

// M = Q V diag(s) V^T, built in long double and rounded once.
template <class T>
mat3<T> rotation_times_stretch(rng& g, const vec3<L>& s) {
    const mat3<L> q = to_mat3(g.unit_quat<L>()), v = to_mat3(g.unit_quat<L>());
    return cast<T>(q * v * mat3<L>::diagonal(s) * transpose(v));
}

// The benchmark's families (bench/bench_polar.cpp): random entries (half of them det < 0),
// rotation x stretch with kappa log-uniform up to 1e3 (negated half the time), near-rotations.
template <class T>
std::vector<mat3<T>> polar_inputs(rng& g, std::size_t n) {
    std::vector<mat3<T>> m;
    for (std::size_t i = 0; i < n; ++i) {
        switch (i % 3) {
            case 0:
                m.push_back(g.mat3_in(T(-1), T(1)));
                break;
            case 1: {
                const L kappa = std::pow(L(1e3), g.uniform(L(0), L(1)));
                const mat3<T> a = rotation_times_stretch<T>(g, {1, std::pow(kappa, -g.uniform(L(0), L(1))), 1 / kappa});
                m.push_back(i % 2 ? a : -a);
                break;
            }
            default:
                m.push_back(to_mat3(g.unit_quat<T>()) + g.mat3_in(T(-1e-3), T(1e-3)));
        }
    }
    return m;
}

TEST_CASE_TEMPLATE("batch::polar equals polar within its bounds for every n around the block size", T,
                   ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(711);
        const std::size_t k = block<T>;
        for (const std::size_t n : {std::size_t(0), std::size_t(1), k - 1, k, k + 1, 2 * k + 3, std::size_t(500)}) {
            CAPTURE(n);
            const std::vector<mat3<T>> m = polar_inputs<T>(g, n);
            std::vector<polar_result<T>> out(n);
            batch::polar(m.data(), out.data(), n);
            check_polar(m, out, n);
        }
        batch::polar(static_cast<const mat3<T>*>(nullptr), static_cast<polar_result<T>*>(nullptr), 0);
    });
}

TEST_CASE_TEMPLATE("batch::polar on 3 10^4 matrices (random, kappa <= 1e3, near-rotations), any alignment", T, float,
                   double) {
    for_each_level([&] {
        rng g(712);
        const std::size_t n = 30001;
        const std::vector<mat3<T>> m = polar_inputs<T>(g, n + 1);
        std::vector<polar_result<T>> out(n + 1);
        batch::polar(m.data() + 1, out.data(), n);  // m + 1: 36 or 72 bytes off m's start
        const std::vector<mat3<T>> shifted(m.begin() + 1, m.end());
        check_polar(shifted, out, n);
        std::vector<polar_result<T>> again(n + 1);
        batch::polar(m.data() + 1, again.data() + 1, n);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < n; ++i) mismatches += !same(again[i + 1], out[i]);
        CHECK(mismatches == 0);
    });
}

TEST_CASE_TEMPLATE("batch::polar: singular, numerically singular, zero and non-finite lanes take polar's SVD path", T,
                   ROTA_TEST_SCALARS) {
    for_each_level([&] {
        rng g(713);
        const std::size_t n = 3 * block<T> + 2;
        std::vector<mat3<T>> m = polar_inputs<T>(g, n);
        const T inf = std::numeric_limits<T>::infinity();
        m[0] = mat3<T>::zero();
        m[2].col[2] = m[2].col[0] * T(2);  // rank 2, exactly
        m[3](1, 1) = nan_v<T>();
        m[block<T>](0, 0) = nan_v<T>();  // NaN in m(0, 0), the start of the max search
        m[block<T> + 1](2, 0) = inf;
        m[block<T> + 2] = rotation_times_stretch<T>(g, {1, 0.5L, rota_test::eps<T> * 10});  // numerically singular
        m[n - 1] = outer(g.vec3_in(T(-1), T(1)), g.vec3_in(T(-1), T(1)));                   // rank 1
        std::vector<polar_result<T>> out(n);
        batch::polar(m.data(), out.data(), n);
        check_polar(m, out, n, false);
        CHECK(std::isnan(out[3].rotation(0, 0)));
        CHECK(std::isnan(out[block<T>].stretch(2, 2)));
        CHECK(std::isnan(out[block<T> + 1].sign));
        CHECK(out[0].sign == T(1));
    });
}

}  // namespace
