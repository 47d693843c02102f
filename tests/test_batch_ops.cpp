// SPDX-License-Identifier: MIT
// Tests of rota/batch.hpp's element-wise operations (rotate, transform_points, transform_normals,
// to_mat3, to_quat of Euler angles) at every batch level this CPU supports: against the scalar
// functions and against long double, with bounds derived below; n = 0, 1 and around the register
// width; pointers off any vector alignment; in place; NaN, infinite, zero and out-of-range lanes
// among good ones (those lanes give the scalar function's result, the others are unharmed); float,
// double and long double (which loops over the scalar functions). Also detail::sincos_lanes, the
// sine and cosine behind to_quat.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <rota/batch.hpp>
#include <vector>

#include "support/batch_levels.hpp"
#include "support/compare.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::for_each_level;
using rota_test::ld;
using rota_test::rng;
using L = long double;

namespace {

template <class T>
constexpr L u = rota_test::unit_roundoff<T>;

template <class T>
T nan_value() {
    return std::numeric_limits<T>::quiet_NaN();
}

// The sizes every operation is run at: empty, one, around the register widths (2 .. 16) and a
// longer random run.
const std::size_t sizes[] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 33, 1000};

// Copies of `in` one element into a buffer, so that the operation sees pointers off every vector
// alignment (the element's own alignment only).
template <class R>
struct shifted {
    std::vector<R> storage;
    explicit shifted(const std::vector<R>& in) : storage(in.size() + 1) {
        for (std::size_t i = 0; i < in.size(); ++i) storage[i + 1] = in[i];
    }
    R* data() { return storage.data() + 1; }
};

template <class V>
bool same_bits(const V& a, const V& b) {
    const auto fa = rota_test::flat(a), fb = rota_test::flat(b);
    for (std::size_t k = 0; k < fa.size(); ++k)
        if (!(fa[k] == fb[k] || (std::isnan(fa[k]) && std::isnan(fb[k])))) return false;
    return true;
}

// The scalar function's result: NaN where it has NaN, elsewhere within `tolerance` (bit-identical
// without FMA contraction; with it, the out-of-line scalar call and the test's own may contract
// differently).
template <class V>
bool like_scalar(const V& batch_value, const V& scalar_value, long double tolerance) {
    const auto fa = rota_test::flat(batch_value), fb = rota_test::flat(scalar_value);
    for (std::size_t k = 0; k < fa.size(); ++k) {
        if (std::isnan(fb[k]) != std::isnan(fa[k])) return false;
        if (!std::isnan(fb[k]) && !(fa[k] == fb[k] || std::fabs(fa[k] - fb[k]) <= tolerance)) return false;
    }
    return true;
}

template <class T>
std::vector<vec3<T>> random_vectors(rng& g, std::size_t n, T scale) {
    std::vector<vec3<T>> v(n);
    for (auto& x : v) x = g.vec3_in(-scale, scale);
    return v;
}

}  // namespace

// ---- the sine and cosine -----------------------------------------------------------------------

TEST_CASE_TEMPLATE("detail::sincos_lanes: within 2 u (absolute) of sin and cos up to sincos_limit", T, float, double) {
    // Reduction: r is off by < 5e-11 (float) / 1e-25 (double); the series' remainder < u/50; Horner
    // on |r| <= pi/4 rounds to < 1.5 u of 1 (the leading r or 1 is exact, each further term is
    // < 1/6 of the one before): <= 2 u absolute.
    rng g(801);
    L worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const T range = i % 2 ? T(4) : detail::sincos_limit<T>;
        const T x = g.uniform(-range, range);
        T s, c;
        detail::sincos_lanes(x, s, c);
        worst = std::fmax(worst, std::fmax(std::fabs(ld(s) - std::sin(ld(x))), std::fabs(ld(c) - std::cos(ld(x)))));
    }
    CHECK(worst <= 2 * u<T>);
    T s, c;
    detail::sincos_lanes(T(0), s, c);
    CHECK(s == T(0));
    CHECK(c == T(1));
#if ROTA_SIMD_VECTORS
    // the register form gives the scalar form's values
    detail::vlanes<T, 4> x, vs, vc;
    for (int k = 0; k < 4; ++k) x.v[k] = T(0.9) * T(k) - T(1.3);
    detail::sincos_lanes(x, vs, vc);
    for (int k = 0; k < 4; ++k) {
        T ss, cc;
        detail::sincos_lanes(x.v[k], ss, cc);
        CHECK(std::fabs(ld(vs.v[k]) - ld(ss)) <= u<T>);  // an FMA contraction apart at most
        CHECK(std::fabs(ld(vc.v[k]) - ld(cc)) <= u<T>);
    }
#endif
}

// ---- rotate ------------------------------------------------------------------------------------

// rotate's error for unit q: t = 2 s x v has components within 2u |s||v| (two products and a
// difference), w t and s x t add 2u |t| each, the sums 2u: <= 10 u |v| per component, against the
// exact rotation of v by q as given (|q| = 1 to u). Scalar and batch differ by at most twice that.
TEST_CASE_TEMPLATE("batch::rotate(q[i], v[i]) and rotate(q, v[i]): rotate within 10 u |v|, any n, unaligned, in place",
                   T, float, double, long double) {
    for_each_level([&] {
        rng g(802);
        for (const std::size_t n : sizes) {
            CAPTURE(n);
            std::vector<quat<T>> q(n);
            for (auto& x : q) x = g.unit_quat<T>();
            const std::vector<vec3<T>> v = random_vectors<T>(g, n, T(10));
            shifted<quat<T>> qs(q);
            shifted<vec3<T>> vs(v);
            std::vector<vec3<T>> out(n), one(n);
            batch::rotate(qs.data(), vs.data(), out.data(), n);
            const quat<T> q0 = n > 0 ? q[0] : quat<T>{};
            batch::rotate(q0, vs.data(), one.data(), n);
            L worst = 0, worst_one = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const L bound = 10 * u<T> * ld(length(v[i])) + ld(std::numeric_limits<T>::denorm_min());
                worst = std::fmax(worst, rota_test::max_error(out[i], rota_test::rotate_ld(q[i], v[i])) / bound);
                worst = std::fmax(worst, rota_test::max_error(out[i], rotate(q[i], v[i])) / (2 * bound));
                worst_one = std::fmax(worst_one, rota_test::max_error(one[i], rota_test::rotate_ld(q0, v[i])) / bound);
            }
            CHECK(worst <= 1);
            CHECK(worst_one <= 1);
            // in place
            std::vector<vec3<T>> in_place = v;
            batch::rotate(q.data(), in_place.data(), in_place.data(), n);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < n; ++i) differ += !same_bits(in_place[i], out[i]);
            CHECK(differ == 0);
        }
    });
}

TEST_CASE_TEMPLATE("batch::rotate: NaN and infinite elements give NaN where rotate does, the others are unharmed", T,
                   float, double) {
    for_each_level([&] {
        rng g(803);
        const std::size_t n = 37;
        std::vector<quat<T>> q(n);
        for (auto& x : q) x = g.unit_quat<T>();
        std::vector<vec3<T>> v = random_vectors<T>(g, n, T(1)), clean(n), dirty(n);
        batch::rotate(q.data(), v.data(), clean.data(), n);
        q[3].y = nan_value<T>();
        v[10].z = std::numeric_limits<T>::infinity();
        v[20].x = nan_value<T>();
        batch::rotate(q.data(), v.data(), dirty.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            if (i == 3 || i == 10 || i == 20)
                CHECK(like_scalar(dirty[i], rotate(q[i], v[i]), 40 * u<T>));  // NaN (or inf) as rotate gives
            else
                CHECK(same_bits(dirty[i], clean[i]));
        }
        CHECK(rota_test::all_nan(dirty[3]));
        CHECK(rota_test::all_nan(dirty[20]) == rota_test::all_nan(rotate(q[20], v[20])));
    });
}

// ---- transform_points and transform_normals ---------------------------------------------------------

// transform_point: three products and three sums per component: |error| <= 4 u (|L| |p| + |t|)
// (|L| the largest absolute row sum, |p| the largest component).
TEST_CASE_TEMPLATE("batch::transform_points: transform_point within 4 u (|L| |p| + |t|), any n, unaligned, in place", T,
                   float, double, long double) {
    for_each_level([&] {
        rng g(804);
        mat4<T> m = g.mat4_in(T(-3), T(3));
        m.col[0].w = m.col[1].w = m.col[2].w = T(0), m.col[3].w = T(1);
        const mat4<L> ml = cast<L>(m);
        L row_sum = 0, t = 0;
        for (std::size_t r = 0; r < 3; ++r) {
            row_sum = std::fmax(row_sum, std::fabs(ml(r, 0)) + std::fabs(ml(r, 1)) + std::fabs(ml(r, 2)));
            t = std::fmax(t, std::fabs(ml(r, 3)));
        }
        for (const std::size_t n : sizes) {
            CAPTURE(n);
            const std::vector<vec3<T>> p = random_vectors<T>(g, n, T(100));
            shifted<vec3<T>> ps(p);
            std::vector<vec3<T>> out(n);
            batch::transform_points(m, ps.data(), out.data(), n);
            L worst = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const vec3<L> pl = cast<L>(p[i]);
                const L size = std::fmax(std::fabs(pl.x), std::fmax(std::fabs(pl.y), std::fabs(pl.z)));
                worst = std::fmax(
                    worst, rota_test::max_error(out[i], transform_point(ml, pl)) / (4 * u<T> * (row_sum * size + t)));
            }
            CHECK(worst <= 1);
            std::vector<vec3<T>> in_place = p;
            batch::transform_points(m, in_place.data(), in_place.data(), n);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < n; ++i) differ += !same_bits(in_place[i], out[i]);
            CHECK(differ == 0);
        }
    });
}

// transform_normal: c = C n with C = cof(L) rounded to 2 u |C| per element and the product to
// 4 u |C| |n|, then the reciprocal square root to 3 u (simd_lanes.hpp) or the division (scalar):
// |out - exact| <= 8 u |C|_F |n| / |C n| + 4 u. Unit to 4 u.
TEST_CASE_TEMPLATE("batch::transform_normals: transform_normal to 8 u |C| |n| / |C n| + 4 u, unit, det < 0, singular",
                   T, float, double, long double) {
    for_each_level([&] {
        rng g(805);
        for (const int kind : {0, 1, 2}) {  // random, mirrored, singular of rank 2
            CAPTURE(kind);
            mat4<T> m = mat4<T>::identity();
            const mat3<T> a = g.mat3_in(T(-2), T(2));
            for (int c = 0; c < 3; ++c) m.col[c] = to_vec4(a.col[c], T(0));
            if (kind == 1) m.col[0] = -m.col[0];
            if (kind == 2) m.col[2] = m.col[0] * T(0.5) + m.col[1] * T(0.25);
            const mat3<L> cl = cofactor(linear_part(cast<L>(m)));
            for (const std::size_t n : sizes) {
                CAPTURE(n);
                const std::vector<vec3<T>> nrm = random_vectors<T>(g, n, T(1));
                shifted<vec3<T>> ns(nrm);
                std::vector<vec3<T>> out(n);
                batch::transform_normals(m, ns.data(), out.data(), n);
                L worst = 0, unit = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    const vec3<L> exact_c = cl * cast<L>(nrm[i]);
                    const L len = length(exact_c);
                    if (len < L(1e-3) * rota_test::frobenius_ld(cl) * ld(length(nrm[i]))) continue;  // near a collapse
                    const L bound = 8 * u<T> * rota_test::frobenius_ld(cl) * ld(length(nrm[i])) / len + 4 * u<T>;
                    worst = std::fmax(worst, rota_test::max_error(out[i], exact_c / len) / bound);
                    worst = std::fmax(worst, rota_test::max_error(out[i], transform_normal(m, nrm[i])) / (2 * bound));
                    unit = std::fmax(unit, std::fabs(ld(length(out[i])) - 1) / (4 * u<T>));
                }
                CHECK(worst <= 1);
                CHECK(unit <= 1);
            }
        }
        // zero normals and NaN among good ones, huge and tiny normals (the scalar path)
        const mat4<T> m = trs(vec3<T>{1, 2, 3}, g.unit_quat<T>(), vec3<T>{2, -1, T(0.5)});
        std::vector<vec3<T>> nrm = random_vectors<T>(g, 23, T(1)), out(23);
        nrm[2] = {};
        nrm[5].y = nan_value<T>();
        nrm[9] = {std::numeric_limits<T>::max() / 4, T(1), T(0)};
        nrm[13] = {T(8) * std::numeric_limits<T>::min(), T(0), T(0)};  // |C n|^2 underflows
        batch::transform_normals(m, nrm.data(), out.data(), 23);
        for (std::size_t i = 0; i < 23; ++i) {
            CAPTURE(i);
            const vec3<T> s = transform_normal(m, nrm[i]);
            if (i == 2 || i == 5 || i == 9 || i == 13)
                CHECK(like_scalar(out[i], s, 4 * u<T>));
            else
                CHECK(rota_test::max_error(out[i], s) <= 40 * u<T>);
        }
        CHECK(out[2] == vec3<T>{});
        CHECK(rota_test::all_nan(out[5]));
        CHECK(std::fabs(ld(length(out[9])) - 1) <= 4 * u<T>);
        CHECK(std::fabs(ld(length(out[13])) - 1) <= 4 * u<T>);
    });
}

// ---- to_mat3 -------------------------------------------------------------------------------------

// to_mat3(q) with s = 2 / |q|^2: |q|^2 to 2 u, s to 3 u, the products to 2 u more, 1 - (a + b) to
// 2 u of 1: every element within 8 u of the rotation of q / |q|.
TEST_CASE_TEMPLATE("batch::to_mat3: to_mat3 within 8 u, non-unit q, any n, unaligned; zero, tiny, huge, NaN lanes", T,
                   float, double, long double) {
    for_each_level([&] {
        rng g(806);
        for (const std::size_t n : sizes) {
            CAPTURE(n);
            std::vector<quat<T>> q(n);
            for (std::size_t i = 0; i < n; ++i) q[i] = g.unit_quat<T>() * g.uniform(T(0.5), T(3));
            shifted<quat<T>> qs(q);
            std::vector<mat3<T>> out(n);
            batch::to_mat3(qs.data(), out.data(), n);
            L worst = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const mat3<L> exact = to_mat3(normalize(cast<L>(q[i])));
                worst = std::fmax(worst, rota_test::max_error(out[i], exact) / (8 * u<T>));
                worst = std::fmax(worst, rota_test::max_error(out[i], to_mat3(q[i])) / (16 * u<T>));
            }
            CHECK(worst <= 1);
        }
        std::vector<quat<T>> q(19);
        for (auto& x : q) x = g.unit_quat<T>();
        q[1] = {};
        q[4] = q[4] * T(1e-30);
        q[7] = q[7] * (std::numeric_limits<T>::max() / 4);
        q[11].w = nan_value<T>();
        q[12].x = std::numeric_limits<T>::infinity();
        std::vector<mat3<T>> out(19);
        batch::to_mat3(q.data(), out.data(), 19);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < 19; ++i) {
            if (i == 1 || i == 4 || i == 7 || i == 11 || i == 12)
                mismatches += !like_scalar(out[i], to_mat3(q[i]), 4 * u<T>);
            else
                mismatches += !(rota_test::max_error(out[i], to_mat3(q[i])) <= 16 * u<T>);
        }
        CHECK(mismatches == 0);
        CHECK(out[1] == mat3<T>::identity());
        CHECK(rota_test::all_nan(out[11]));
    });
}

// ---- to_quat of Euler angles -------------------------------------------------------------------------

// to_quat(angles, order): six sines and cosines to 2 u (sincos_lanes) or 1 u (libm), products of
// three and a sum of two: each component within 10 u of the exact half-angle product.
TEST_CASE_TEMPLATE("batch::to_quat(angles, order): to_quat within 10 u for all 24 orders, large and non-finite angles",
                   T, float, double, long double) {
    for_each_level([&] {
        rng g(807);
        for (int o = 0; o < 24; ++o) {
            const euler_order order = static_cast<euler_order>(o);
            CAPTURE(o);
            for (const std::size_t n :
                 {std::size_t(0), std::size_t(1), std::size_t(5), std::size_t(17), std::size_t(100)}) {
                std::vector<vec3<T>> a = random_vectors<T>(g, n, T(7));
                shifted<vec3<T>> as(a);
                std::vector<quat<T>> out(n);
                batch::to_quat(as.data(), order, out.data(), n);
                L worst = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    worst = std::fmax(worst, rota_test::max_error(out[i], to_quat(cast<L>(a[i]), order)) / (10 * u<T>));
                    worst = std::fmax(worst, rota_test::max_error(out[i], to_quat(a[i], order)) / (20 * u<T>));
                }
                CHECK(worst <= 1);
            }
        }
        // angles beyond the reduction range, infinite and NaN among good ones: the scalar function
        const std::size_t n = 29;
        std::vector<vec3<T>> a = random_vectors<T>(g, n, T(3));
        a[2].x = T(1e5);
        a[6].y = -std::numeric_limits<T>::infinity();
        a[8].z = nan_value<T>();
        a[15] = {T(3e6), T(-2e7), T(1)};
        std::vector<quat<T>> out(n);
        batch::to_quat(a.data(), euler_order::intrinsic_zyx, out.data(), n);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const quat<T> s = to_quat(a[i], euler_order::intrinsic_zyx);
            if (i == 2 || i == 6 || i == 8 || i == 15)
                mismatches += !like_scalar(out[i], s, 4 * u<T>);
            else
                mismatches += !(rota_test::max_error(out[i], s) <= 20 * u<T>);
        }
        CHECK(mismatches == 0);
        CHECK(rota_test::all_nan(out[6]));
        CHECK(rota_test::all_nan(out[8]));
    });
}

// ---- deformers -----------------------------------------------------------------------------------------

namespace {

// The deformers of the batch kernels and a few that take the element-by-element path, each with a
// bounded region of space to sample.
template <class T>
struct deformer_cases {
    twist<T> tw{{T(0.2), T(0.7)}, deform_axis::z, {T(0.1), T(-0.2), T(0.3)}, T(-1.5), T(2)};
    twist<T> tw_x{{T(0), T(-1.3)}, deform_axis::x};
    taper<T> tp{{T(1), T(0.3)}, deform_axis::y, {}, T(-2), T(1)};
    bend<T> bd{T(0.6), deform_axis::z, deform_axis::x, {T(0.2), T(0), T(-0.1)}, T(-1), T(1.5)};
    bend<T> bd_y{T(-0.4), deform_axis::y, deform_axis::z};
    // toward the previous axis: the bend frame with the odd permutation (x_b = -e_x here)
    bend<T> bd_back{T(0.5), deform_axis::z, deform_axis::y, {T(-0.1), T(0.2), T(0)}, T(-1.5), T(1)};
    twist<T> tw_y{{T(0.1), T(0.9)}, deform_axis::y};
};

// p' within 16 u (|p - origin| + |origin| + |p|) of the long double deformer (the sine and cosine
// to 2 u, each coordinate a sum of a few products of them with coordinates); n' within
// 16 u |cof J| |n| / |cof J n| + 8 u (as transform_normals, with J's own rounding).
template <class D, class DL, class T>
void check_deformer(const D& d, const DL& dl, rng& g, T extent) {
    for (const std::size_t n : sizes) {
        CAPTURE(n);
        const std::vector<vec3<T>> p = random_vectors<T>(g, n, extent);
        std::vector<vec3<T>> nrm(n);
        for (auto& x : nrm) x = g.unit_vec3<T>();
        shifted<vec3<T>> ps(p), ns(nrm);
        std::vector<vec3<T>> out_p(n), out_n(n), only_p(n), only_n(n);
        batch::deform(d, ps.data(), ns.data(), out_p.data(), out_n.data(), n);
        batch::deform(d, ps.data(), only_p.data(), n);
        batch::deform_normals(d, ps.data(), ns.data(), only_n.data(), n);
        L worst_p = 0, worst_n = 0;
        std::size_t differ = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const vec3<L> pl = cast<L>(p[i]);
            const L scale = ld(length(p[i])) + L(2) * ld(extent);
            worst_p = std::fmax(worst_p, rota_test::max_error(out_p[i], dl.apply(pl)) / (16 * u<T> * scale));
            const mat3<L> c = cofactor(dl.jacobian(pl));
            const vec3<L> m = c * cast<L>(nrm[i]);
            const L bound = 16 * u<T> * rota_test::frobenius_ld(c) / length(m) + 8 * u<T>;
            if (length(m) > L(1e-3) * rota_test::frobenius_ld(c))
                worst_n = std::fmax(worst_n, rota_test::max_error(out_n[i], m / length(m)) / bound);
            // the three entry points: the same values up to FMA contraction (which g++ decides per
            // instantiation), within twice the bounds
            differ +=
                !like_scalar(only_p[i], out_p[i], 32 * u<T> * scale) + !like_scalar(only_n[i], out_n[i], 2 * bound);
        }
        CHECK(worst_p <= 1);
        CHECK(worst_n <= 1);
        CHECK(differ == 0);
        // in place
        std::vector<vec3<T>> ip = p, in = nrm;
        batch::deform(d, ip.data(), in.data(), ip.data(), in.data(), n);
        std::size_t differ_in_place = 0;
        for (std::size_t i = 0; i < n; ++i)
            differ_in_place += !same_bits(ip[i], out_p[i]) + !same_bits(in[i], out_n[i]);
        CHECK(differ_in_place == 0);
    }
}

template <class D>
auto to_long_double(const twist<D>& d) {
    return twist<L>{{L(d.angle.at_origin), L(d.angle.slope)}, d.axis, cast<L>(d.origin), L(d.lo), L(d.hi)};
}
template <class D>
auto to_long_double(const taper<D>& d) {
    return taper<L>{{L(d.scale.at_origin), L(d.scale.slope)}, d.axis, cast<L>(d.origin), L(d.lo), L(d.hi)};
}
template <class D>
auto to_long_double(const bend<D>& d) {
    return bend<L>{L(d.rate), d.axis, d.toward, cast<L>(d.origin), L(d.lo), L(d.hi)};
}

}  // namespace

TEST_CASE_TEMPLATE("batch::deform and deform_normals: twist, taper, bend within their bounds, any n, in place", T,
                   float, double, long double) {
    for_each_level([&] {
        rng g(808);
        const deformer_cases<T> c;
        check_deformer(c.tw, to_long_double(c.tw), g, T(3));
        check_deformer(c.tw_x, to_long_double(c.tw_x), g, T(2));
        check_deformer(c.tp, to_long_double(c.tp), g, T(3));
        check_deformer(c.bd, to_long_double(c.bd), g, T(2));
        check_deformer(c.bd_y, to_long_double(c.bd_y), g, T(2));
        check_deformer(c.bd_back, to_long_double(c.bd_back), g, T(2));
        check_deformer(c.tw_y, to_long_double(c.tw_y), g, T(2));
        // a composition (twist then bend) against the composed long double deformer
        check_deformer(then(c.tw, c.bd), then(to_long_double(c.tw), to_long_double(c.bd)), g, T(1.5));
    });
}

namespace {

// Exactly the same bits (NaN payloads included).
template <class T>
bool identical(const vec3<T>& a, const vec3<T>& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// A composition of deformers through the batch functions gives, bit for bit, what running its parts
// one after the other over the whole arrays gives (the composition works in blocks): points and
// normals, points only, normals only, out of place and in place. Inputs with NaN, infinite and huge
// coordinates and zero normals here and there, so that blocks that go to the scalar deformer sit
// on both sides of the composition's block boundaries.
template <class D1, class D2, class T>
void check_composition_by_parts(const D1& first, const D2& second, rng& g, std::size_t n) {
    CAPTURE(n);
    std::vector<vec3<T>> p = random_vectors<T>(g, n, T(2)), nrm(n);
    for (auto& x : nrm) x = g.unit_vec3<T>();
    for (std::size_t i = 5; i < n; i += 37) p[i].y = nan_value<T>();
    for (std::size_t i = 11; i < n; i += 53) p[i].z = std::numeric_limits<T>::infinity();
    for (std::size_t i = 23; i < n; i += 71) p[i].x = T(1e30);
    for (std::size_t i = 2; i < n; i += 61) nrm[i] = {};
    const auto both = then(first, second);
    // by parts
    // (normals only: the composition needs the first part's points, so it runs the first part with
    // both, and the second with normals only)
    std::vector<vec3<T>> p1(n), n1(n), p2(n), n2(n), only_p1(n), only_p2(n), only_n2(n);
    batch::deform(first, p.data(), nrm.data(), p1.data(), n1.data(), n);
    batch::deform(second, p1.data(), n1.data(), p2.data(), n2.data(), n);
    batch::deform(first, p.data(), only_p1.data(), n);
    batch::deform(second, only_p1.data(), only_p2.data(), n);
    batch::deform_normals(second, p1.data(), n1.data(), only_n2.data(), n);
    // the composition
    std::vector<vec3<T>> out_p(n), out_n(n), only_p(n), only_n(n), ip = p, in = nrm, ip_only = p;
    batch::deform(both, p.data(), nrm.data(), out_p.data(), out_n.data(), n);
    batch::deform(both, p.data(), only_p.data(), n);
    batch::deform_normals(both, p.data(), nrm.data(), only_n.data(), n);
    batch::deform(both, ip.data(), in.data(), ip.data(), in.data(), n);
    batch::deform(both, ip_only.data(), ip_only.data(), n);
    // Bit for bit unless contracted. Then the parts' formulas, inlined into other contexts, may fuse
    // other products (double's portable loops too): NaN where the parts have NaN, elsewhere within
    // k = 64 u of scale = 1 + the largest finite |component| (points and unit normals alike).
    const auto same = [](const vec3<T>& a, const vec3<T>& b) {
        if (identical(a, b)) return true;
        if constexpr (rota_test::may_contract<T>) {
            long double scale = 1;
            for (const long double x : rota_test::flat(b))
                if (std::isfinite(x)) scale = std::fmax(scale, 1 + std::fabs(x));
            return like_scalar(a, b, 64 * u<T> * scale);
        } else {
            return false;
        }
    };
    std::size_t differ = 0, differ_in_place = 0;
    for (std::size_t i = 0; i < n; ++i) {
        differ += !same(out_p[i], p2[i]) + !same(out_n[i], n2[i]) + !same(only_p[i], only_p2[i]) +
                  !same(only_n[i], only_n2[i]);
        differ_in_place += !same(ip[i], p2[i]) + !same(in[i], n2[i]) + !same(ip_only[i], only_p2[i]);
    }
    CHECK(differ == 0);
    CHECK(differ_in_place == 0);
}

}  // namespace

TEST_CASE_TEMPLATE("batch::deform of a composition: bit for bit its parts one after the other, any n, in place", T,
                   float, double) {
    for_each_level([&] {
        rng g(810);
        const deformer_cases<T> c;
        std::vector<std::size_t> ns;
        for (std::size_t n = 0; n <= 70; ++n) ns.push_back(n);
        for (const std::size_t n : {255u, 256u, 257u, 1023u, 1024u, 1025u, 2047u, 3u * 1024u + 13u, 5000u})
            ns.push_back(n);
        for (const std::size_t n : ns) {
            check_composition_by_parts<twist<T>, bend<T>, T>(c.tw, c.bd, g, n);
            check_composition_by_parts<bend<T>, taper<T>, T>(c.bd_back, c.tp, g, n);
            // nested (a composition as the first part) and a part without a register kernel
            const affine_deformer<T> affine{trs(vec3<T>{1, 2, 3}, g.unit_quat<T>(), vec3<T>{2, -1, 1})};
            check_composition_by_parts<composed<twist<T>, bend<T>>, affine_deformer<T>, T>(then(c.tw_x, c.bd_y), affine,
                                                                                           g, n);
        }
    });
}

TEST_CASE_TEMPLATE(
    "batch::deform: NaN, infinite and huge coordinates, NaN parameters, other deformers: the scalar deformer", T, float,
    double) {
    for_each_level([&] {
        rng g(809);
        const deformer_cases<T> c;
        const std::size_t n = 41;
        std::vector<vec3<T>> p = random_vectors<T>(g, n, T(2)), nrm(n);
        for (auto& x : nrm) x = g.unit_vec3<T>();
        p[3].x = nan_value<T>();
        p[8].z = std::numeric_limits<T>::infinity();
        p[17].z = T(1e30);  // the twist's angle beyond the sine's range (bounded by hi: it is not)
        nrm[25] = {};
        const auto check_against_scalar = [&](const auto& d, const char* name) {
            CAPTURE(name);
            std::vector<vec3<T>> out_p(n), out_n(n);
            batch::deform(d, p.data(), nrm.data(), out_p.data(), out_n.data(), n);
            std::size_t mismatches = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const vec3<T> sp = d.apply(p[i]), sn = deform_normal(d, p[i], nrm[i]);
                const T scale = T(16) * T(u<T>) * (T(1) + std::fmax(T(1), std::fabs(p[i].z)));
                mismatches +=
                    !like_scalar(out_p[i], sp, static_cast<long double>(scale)) + !like_scalar(out_n[i], sn, 64 * u<T>);
            }
            CHECK(mismatches == 0);
        };
        check_against_scalar(c.tw, "twist");
        check_against_scalar(twist<T>{{T(0), T(3000)}}, "twist beyond the sine's range");
        check_against_scalar(c.tp, "taper");
        check_against_scalar(c.bd, "bend");
        check_against_scalar(twist<T>{{T(0), T(1)}, deform_axis::z, {}, nan_value<T>(), T(1)}, "NaN bound");
        check_against_scalar(bend<T>{nan_value<T>()}, "NaN rate");
        check_against_scalar(taper<T>{{T(0), T(0)}}, "taper to scale 0 (collapsed normals)");
        // deformers without a register kernel: element by element
        const auto wave = make_profile([](T s) { return std::sin(s); }, [](T s) { return std::cos(s); });
        check_against_scalar(twist<T, decltype(wave)>{wave}, "function profile");
        check_against_scalar(affine_deformer<T>{trs(vec3<T>{1, 2, 3}, g.unit_quat<T>(), vec3<T>{2, -1, 1})}, "affine");
        check_against_scalar(local_translate<T>{{}, vec3<T>{T(0.5), T(0), T(0)}, T(1)}, "local");
    });
}
