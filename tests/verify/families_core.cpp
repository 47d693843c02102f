// SPDX-License-Identifier: MIT
// tests/verify/families_core.cpp: rota/core (scalar.hpp, vec.hpp, mat.hpp, quat.hpp) against the
// reference. Bounds are the headers' where they state one; otherwise derived here from the
// standard model fl(a op b) = (a op b)(1 + d), |d| <= u (Higham, "Accuracy and Stability of
// Numerical Algorithms", 2nd ed., 2002, ch. 2-3: gamma_n = n u / (1 - n u) for n roundings in a
// row), and glibc's libm accuracy (sin, cos, exp, log, atan2, sqrt within 1 ulp = 2u, the table in
// the glibc manual, "Errors in Math Functions").
#include <cstring>

#include "harness.hpp"

namespace rota_verify {
namespace {

template <class T>
long double gamma(int n) {
    return n * u<T> / (1 - n * u<T>);
}

// ---- scalar.hpp ---------------------------------------------------------------------------------------

// A float of any class: random bits, with the exponent field often all ones (infinities, NaNs of
// every payload) or all zeros (zeros, subnormals).
template <class T>
T random_bits(rng& g) {
    if constexpr (std::is_same_v<T, float>) {
        std::uint32_t b = static_cast<std::uint32_t>(g.next());
        const std::size_t k = g.below(4);
        if (k == 0) b |= 0x7f800000u;
        if (k == 1) b &= ~0x7f800000u;
        if (k == 2 && g.coin()) b &= 0xff800000u;
        T x;
        std::memcpy(&x, &b, sizeof x);
        return x;
    } else if constexpr (std::is_same_v<T, double>) {
        std::uint64_t b = g.next();
        const std::size_t k = g.below(4);
        if (k == 0) b |= 0x7ff0000000000000ull;
        if (k == 1) b &= ~0x7ff0000000000000ull;
        if (k == 2 && g.coin()) b &= 0xfff0000000000000ull;
        T x;
        std::memcpy(&x, &b, sizeof x);
        return x;
    } else {
        // x87: random significand (the integer bit set, or not: pseudo-denormals and unnormals)
        // and exponent.
        const std::uint64_t m = g.next();
        std::uint16_t se = static_cast<std::uint16_t>(g.next());
        const std::size_t k = g.below(4);
        if (k == 0) se |= 0x7fff;
        if (k == 1) se &= 0x8000;
        unsigned char bytes[sizeof(T)] = {};
        std::memcpy(bytes, &m, 8);
        std::memcpy(bytes + 8, &se, 2);
        T x;
        std::memcpy(&x, bytes, sizeof x);
        return x;
    }
}

template <class T>
void run_classify(context& c) {
    c.loop([&](std::uint64_t) {
        const T x = random_bits<T>(c.random());
        const auto in = [&] { return call("rota::detail::is_nan", x); };
        c.check(rota::detail::is_nan(x) == static_cast<bool>(std::isnan(x)), "detail::is_nan disagrees with std::isnan",
                in);
        c.check(rota::detail::is_finite(x) == static_cast<bool>(std::isfinite(x)),
                "detail::is_finite disagrees with std::isfinite", in);
    });
}
const registrar classify{"scalar.classify", "detail::is_nan, detail::is_finite on random bit patterns of every class",
                         run_classify<float>, run_classify<double>, run_classify<long double>};

template <class T>
void run_scalar(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        // Angles over every decade, both signs; a tenth of them beyond 1e3 rad.
        const T x = i % 10 == 0 ? to<T>(g.sign() * decade(g, 3, std::is_same_v<T, float> ? 30 : 200))
                                : small_angle<T>(g, 1e-30, 1e3);
        const R xr = R(x);
        const auto in = [&] { return lit(x); };
        // sinc: sin(x)/x (libm sin within 2u, the division u) or 1 - x^2/6 (x^2 < eps: the
        // dropped x^4/120 < eps^2/120): 3u relative, plus the sin of |x| < 1e3 only.
        if (rota_ref::abs(xr) < R(1e3)) {
            const R s = rota_ref::sin(xr) / xr;
            c.error("sinc", "u (relative)", rota_ref::abs(R(rota::sinc(x)) - s) / rota_ref::abs(s) / u<T>, 3.5L,
                    [&] { return call("rota::sinc", x); });
        }
        // radians / degrees: one multiplication by a rounded constant: 1.5 u + u = 2.5 u relative.
        c.error("radians", "u (relative)",
                rota_ref::abs(R(rota::radians(x)) - xr * rota_ref::pi<R>() / R(180)) /
                    rota_ref::abs(xr * rota_ref::pi<R>() / R(180)) / u<T>,
                2.5L, in);
        if (rota_ref::abs(xr) < R(std::numeric_limits<T>::max()) / R(60))
            c.error("degrees", "u (relative)",
                    rota_ref::abs(R(rota::degrees(x)) - xr * R(180) / rota_ref::pi<R>()) /
                        rota_ref::abs(xr * R(180) / rota_ref::pi<R>()) / u<T>,
                    2.5L, in);
        // wrap_angle: remainder by the rounded two_pi<T> is exact, so the result differs from the
        // exact reduction by k (2 pi - two_pi<T>) with |k| <= |x| / 2 pi + 1, plus u pi for the
        // final correction: (|x| + 2 pi + pi) u absolute; in (-pi, pi].
        const T w = rota::wrap_angle(x);
        const R two_pi = R(2) * rota_ref::pi<R>();
        R exact = rota_ref::fmod(xr, two_pi);
        if (exact > rota_ref::pi<R>()) exact -= two_pi;
        if (exact <= -rota_ref::pi<R>()) exact += two_pi;
        R d = rota_ref::abs(R(w) - exact);
        d = rota_ref::min(d, rota_ref::abs(d - two_pi));  // +-pi are the same angle
        c.error("wrap_angle", "u (absolute)", d / u<T>, (rota_ref::abs(xr) + R(3) * rota_ref::pi<R>()) * R(1.01), in);
        c.check(w > -rota::pi<T> && w <= rota::pi<T>, "wrap_angle: result outside (-pi, pi]", in);
        // safe_acos / safe_asin / safe_sqrt: never NaN for finite input; clamped outside [-1, 1].
        const T y = to<T>(g.uniform(-1.5, 1.5));
        c.finite(rota::safe_acos(y), "safe_acos", [&] { return call("rota::safe_acos", y); });
        c.finite(rota::safe_asin(y), "safe_asin", [&] { return call("rota::safe_asin", y); });
        c.finite(rota::safe_sqrt(y), "safe_sqrt", [&] { return call("rota::safe_sqrt", y); });
        c.check(rota::clamp(y, T(-1), T(1)) >= T(-1) && rota::clamp(y, T(-1), T(1)) <= T(1), "clamp outside its range",
                [&] { return call("rota::clamp", y, T(-1), T(1)); });
    });
}
const registrar scalar{"scalar.functions", "sinc, radians, degrees, wrap_angle, safe_acos, safe_asin, safe_sqrt, clamp",
                       run_scalar<float>, run_scalar<double>};

// ---- vec.hpp -------------------------------------------------------------------------------------------

// A vector component of any magnitude T can hold: over all decades, subnormal, near max, zero.
template <class T>
T any_magnitude(rng& g) {
    const int lo = std::numeric_limits<T>::min_exponent10 - (std::is_same_v<T, float> ? 7 : 15);
    const int hi = std::numeric_limits<T>::max_exponent10;
    switch (g.below(8)) {
        case 0:
            return T(0);
        case 1:
            return to<T>(g.sign()) * std::numeric_limits<T>::max() * to<T>(g.uniform(0.5, 1));
        case 2:
            return to<T>(g.sign()) * std::numeric_limits<T>::denorm_min() *
                   to<T>(static_cast<double>(1 + g.below(1000)));
        default:
            return to<T>(g.sign() * decade(g, lo, hi));
    }
}
// A vector whose components share one random decade (so every size is exercised as a whole).
template <class T>
rota::vec3<T> vector_at_scale(rng& g) {
    const T s = any_magnitude<T>(g);
    rota::vec3<T> v{to<T>(g.uniform(-1, 1)) * s, to<T>(g.uniform(-1, 1)) * s, to<T>(g.uniform(-1, 1)) * s};
    if (g.below(4) == 0) v[g.below(3)] = any_magnitude<T>(g);  // mixed scales
    return v;
}

template <class T>
void run_normalize(context& c) {
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        const rota::vec3<T> v = vector_at_scale<T>(g);
        const rota::quat<T> q{any_magnitude<T>(g), any_magnitude<T>(g), any_magnitude<T>(g), any_magnitude<T>(g)};
        const auto in = [&] { return call("rota::normalize", v); };
        const auto qin = [&] { return call("rota::normalize", q); };
        const rota_ref::v3<R> vr = ref(v);
        const R n = rota_ref::norm(vr);
        // normalize: |v|^2 with relative error gamma_3 (halved by the square root), a division
        // per component, one more division when rescaled: (n/2 + 3) u per component of the
        // unit result (n = 3 for vec3, 4 for quat).
        const rota::vec3<T> nv = rota::normalize(v);
        if (n == R(0)) {
            c.check(nv == rota::vec3<T>{}, "normalize(0) is not 0", in);
        } else {
            c.finite(nv, "normalize", in);
            c.error("normalize", "u", max_diff(ref(nv), vr / n) / u<T>, 4.5L, in);
        }
        // length_robust: (n/2 + 2) u relative (the scaled form: one more rounding).
        const T lr = rota::detail::length_robust(v);
        if (n <= R(std::numeric_limits<T>::max())) {
            c.finite(lr, "detail::length_robust", in);
            c.error("detail::length_robust", "u (relative)", rel_err(lr, n) / u<T>, 3.5L,
                    [&] { return call("rota::detail::length_robust", v); });
        }
        // length: sqrt(dot) where the squares neither under- nor overflow.
        const R n2 = n * n;
        if (n2 >= R(std::numeric_limits<T>::min()) && n2 <= R(std::numeric_limits<T>::max()) / 2)
            c.error("length", "u (relative)", rota_ref::abs(R(rota::length(v)) - n) / n / u<T>, 2.5L,
                    [&] { return call("rota::length", v); });
        const rota_ref::q4<R> qr = ref(q);
        const R qn = rota_ref::norm(qr);
        const rota::quat<T> nq = rota::normalize(q);
        if (qn == R(0)) {
            c.check(nq == rota::detail::zero<rota::quat<T>>(), "normalize(quat 0) is not 0", qin);
        } else {
            c.finite(nq, "normalize(quat)", qin);
            c.error("normalize(quat)", "u", max_diff(ref(nq), (R(1) / qn) * qr) / u<T>, 5.0L, qin);
        }
        // any_perpendicular: cross(v, e) is exact (e a basis vector), so only normalize rounds:
        // |p . v| <= 4.5 u |v|, | |p| - 1 | <= 4.5 u.
        if (n > R(0)) {
            const rota::vec3<T> p = rota::any_perpendicular(v);
            const auto pin = [&] { return call("rota::any_perpendicular", v); };
            c.finite(p, "any_perpendicular", pin);
            c.error("any_perpendicular", "u", rota_ref::abs(rota_ref::dot(ref(p), vr)) / n / u<T>, 4.5L, pin);
            c.error("any_perpendicular", "u (| |p| - 1 |)", unit_error(p) / u<T>, 4.5L, pin);
        }
    });
}
const registrar normalize{"vec.normalize",
                          "normalize (vec3, quat), length, detail::length_robust, any_perpendicular at every scale",
                          run_normalize<float>, run_normalize<double>};

// Component-wise algebra: exact or one rounding per operation (gamma bounds on the magnitudes).
template <class T>
void run_vec_algebra(context& c) {
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        const double s = decade(g, -10, 10);
        const rota::vec3<T> a = random_vector<T>(g, s), b = random_vector<T>(g, s);
        const T t = to<T>(g.uniform(-2, 3));
        const auto in = [&] { return call("(a, b, t)", a, b, t); };
        const rota_ref::v3<R> ar = ref(a), br = ref(b);
        const R scale = rota_ref::norm(ar) * rota_ref::norm(br);
        // dot: gamma_3 sum |a_i b_i| <= gamma_3 |a| |b|; cross: gamma_2 |a| |b| per component.
        c.error("dot", "u |a| |b|", rota_ref::abs(R(rota::dot(a, b)) - rota_ref::dot(ar, br)) / scale / u<T>,
                gamma<T>(3) / u<T>, in);
        c.error("cross", "u |a| |b|", max_diff(ref(rota::cross(a, b)), rota_ref::cross(ar, br)) / scale / u<T>,
                gamma<T>(2) / u<T>, in);
        // lerp (1 - t) a + t b: 1 - t rounds (u), two products, one sum: gamma_3 (|1-t||a| + |t||b|).
        const R lscale = rota_ref::abs(R(1) - R(t)) * max_abs(ar) + rota_ref::abs(R(t)) * max_abs(br);
        c.error("lerp", "u (|1-t| |a| + |t| |b|)",
                max_diff(ref(rota::lerp(a, b, t)), (R(1) - R(t)) * ar + R(t) * br) / lscale / u<T>, gamma<T>(3) / u<T>,
                in);
        // distance: |a - b| with the subtraction rounding too.
        const R dist = rota_ref::norm(ar - br);
        if (dist > R(0))
            c.error("distance", "u (relative to |a| + |b|)",
                    rota_ref::abs(R(rota::distance(a, b)) - dist) / (rota_ref::norm(ar) + rota_ref::norm(br)) / u<T>,
                    3.5L, in);
        // Exact ones: +, -, abs, min, max, component-wise * and /, approx_equal, ==.
        const rota::vec3<T> sum = a + b, prod = a * b, mn = rota::min(a, b), mx = rota::max(a, b);
        bool exact = true;
        for (std::size_t k = 0; k < 3; ++k) {
            exact = exact && sum[k] == a[k] + b[k] && prod[k] == a[k] * b[k] && mn[k] == (a[k] < b[k] ? a[k] : b[k]) &&
                    mx[k] == (a[k] > b[k] ? a[k] : b[k]) && rota::abs(a)[k] == std::fabs(a[k]);
        }
        c.check(exact && rota::approx_equal(a, a, T(0)) && (a == a) && !(a != a), "component-wise operations", in);
        c.check(
            rota::xy(a).x == a.x && rota::xyz(rota::to_vec4(a, t)).z == a.z && rota::cast<double>(a).y == double(a.y),
            "swizzles and cast", in);
    });
}
const registrar vec_algebra{"vec.algebra", "dot, cross, lerp, distance, +, -, *, /, abs, min, max, swizzles, cast",
                            run_vec_algebra<float>, run_vec_algebra<double>};

// ---- mat.hpp -------------------------------------------------------------------------------------------

template <class T>
void run_mat(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const matrix_kind kind = static_cast<matrix_kind>(i % static_cast<std::uint64_t>(matrix_kind::count));
        const rota::mat3<T> m = random_matrix<T>(g, kind);
        const rota::mat3<T> b = random_matrix<T>(g, matrix_kind::random);
        const auto in = [&] { return std::string(name_of(kind)) + ": " + call("M, B", m, b); };
        const rota_ref::m3<R> mr = ref(m), br = ref(b);
        const R nm = rota_ref::frobenius(mr), nb = rota_ref::frobenius(br);
        if (!(nm > R(0)) || !rota::is_finite(m)) return;
        // Products: gamma_3 |A| |B| (Frobenius, Higham Lemma 3.5); determinant: the triple
        // product, gamma_4 |c0| |c1| |c2| <= gamma_4 |M|^3 / 3^1.5.
        if (nm < R(std::numeric_limits<T>::max()) / R(4) / (nb + 1) &&
            nm * nb > R(std::numeric_limits<T>::min()) * 1e3L)
            c.error("operator*(mat3, mat3)", "u |A| |B|",
                    rota_ref::frobenius(ref(m * b) - rota_ref::mul(mr, br)) / (nm * nb) / u<T>, gamma<T>(3) / u<T>, in);
        const R cube = rota_ref::norm(rota_ref::column(mr, 0)) * rota_ref::norm(rota_ref::column(mr, 1)) *
                       rota_ref::norm(rota_ref::column(mr, 2));
        if (cube < R(std::numeric_limits<T>::max()) && cube > R(std::numeric_limits<T>::min()) / u<T>)
            c.error("determinant(mat3)", "u |c0| |c1| |c2|",
                    rota_ref::abs(R(rota::determinant(m)) - rota_ref::det(mr)) / cube / u<T>, gamma<T>(5) / u<T>, in);
        // inverse: the adjugate's elements (2x2 minors, gamma_2 |M|^2 each) over det (gamma_5
        // relative to |c0||c1||c2|): |X - M^-1| <= (gamma_2 |M|^2 + gamma_5 cube |M^-1|) / |det|
        // elementwise (first order; Higham sec. 14.6 for the same analysis of Cramer's rule).
        const R det = rota_ref::det(mr);
        const rota::mat3<T> x = rota::inverse(m);
        if (det != R(0) && cube < R(std::numeric_limits<T>::max()) && cube > R(std::numeric_limits<T>::min()) / u<T>) {
            const rota_ref::m3<R> xr = rota_ref::inverse(mr);
            const R mx = rota_ref::max_abs(mr);
            const R bound =
                (gamma<T>(3) * 2 * mx * mx + gamma<T>(6) * cube * rota_ref::max_abs(xr)) / rota_ref::abs(det);
            if (bound < R(0.1) * rota_ref::max_abs(xr) && rota_ref::max_abs(xr) < R(std::numeric_limits<T>::max()) / 8)
                c.error("inverse(mat3)", "first-order bound", rota_ref::max_abs(ref(x) - xr) / bound, 1.0L, in);
        }
        if (rota::determinant(m) == T(0)) c.nan_result(x, "inverse(mat3)", in);
        // Exact ones: transpose, trace's sums, cofactor / adjugate agree with each other, outer.
        c.check(rota::transpose(rota::transpose(m)) == m, "transpose", in);
        // adjugate = transpose(cofactor): the same cross products (to their rounding, 2 gamma_2 |M|^2:
        // FMA contraction may round the two differently)
        const R mx2 = rota_ref::max_abs(mr) * rota_ref::max_abs(mr);
        if (mx2 > R(0) && mx2 < R(std::numeric_limits<T>::max()) / 8)  // (no product overflows either way)
            c.error("adjugate / cofactor", "u max|M|^2",
                    rota_ref::max_abs(ref(rota::adjugate(m)) - rota_ref::transpose(ref(rota::cofactor(m)))) /
                        (mx2 * R(u<T>)),
                    8.0L, in);
        c.check(rota::row(m, 1).z == m(1, 2) && rota::linear_part(rota::to_mat4(m)) == m, "row / linear_part", in);
        // is_rotation: true for rota's rotations, false for anything visibly scaled or sheared.
        const rota::mat3<T> rot = rota::to_mat3(random_unit_quat<T>(g));
        c.check(rota::is_rotation(rot), "is_rotation(to_mat3(q)) is false",
                [&] { return call("rota::is_rotation", rot); });
        c.check(!rota::is_rotation(rot * T(1.01)), "is_rotation of 1.01 R is true",
                [&] { return call("rota::is_rotation", rot * T(1.01)); });
    });
}
const registrar mat{"mat.algebra",
                    "mat3 product, determinant, inverse, transpose, cofactor, adjugate, row, is_rotation over 10 kinds",
                    run_mat<float>, run_mat<double>};

template <class T>
void run_mat4(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        // A random affine or projective 4x4 matrix.
        rota::mat4<T> m;
        for (std::size_t col = 0; col < 4; ++col)
            for (std::size_t r = 0; r < 4; ++r) m(r, col) = to<T>(g.uniform(-1, 1));
        if (i % 2 == 0) m.col[0].w = m.col[1].w = m.col[2].w = T(0), m.col[3].w = T(1);
        const auto in = [&] { return call("M", m); };
        const rota_ref::m4<R> mr = ref(m);
        const R det = rota_ref::det(mr);
        // determinant by 2x2 minors: each minor gamma_2, then six products and five sums: gamma_8
        // times sum |s_i c_j| <= 6 |M|_max^4 (the permanent of |M| is at most 24 |M|_max^4).
        const R mx = rota_ref::max_abs(mr);
        c.error("determinant(mat4)", "u |M|max^4",
                rota_ref::abs(R(rota::determinant(m)) - det) / (mx * mx * mx * mx) / u<T>, 24 * gamma<T>(8) / u<T>, in);
        const rota_ref::m4<R> xr = rota_ref::inverse(mr);
        const R kappa = rota_ref::frobenius(mr) * rota_ref::frobenius(xr);
        if (kappa < R(1) / (1e3L * u<T>)) {
            // inverse: relative to the condition number kappa_F: |X - M^-1| <= c u kappa |M^-1|,
            // with c = 64 (the adjugate's 3x3 minors, 24 terms of 3 products each, and det).
            c.error("inverse(mat4)", "u kappa |M^-1|",
                    rota_ref::frobenius(ref(rota::inverse(m)) - xr) / (kappa * rota_ref::frobenius(xr)) / u<T>, 64.0L,
                    in);
            if (i % 2 == 0)
                c.error(
                    "affine_inverse", "u kappa |M^-1|",
                    rota_ref::frobenius(ref(rota::affine_inverse(m)) - xr) / (kappa * rota_ref::frobenius(xr)) / u<T>,
                    64.0L, in);
        }
        const rota::vec3<T> p = random_vector<T>(g, 10);
        const auto pin = [&] { return call("rota::transform_point", m, p); };
        if (i % 2 == 0) {
            const rota_ref::v3<R> pr = ref(p);
            const rota_ref::v4<R> hp = rota_ref::mul(mr, rota_ref::v4<R>{pr.x, pr.y, pr.z, R(1)});
            const R ps = rota_ref::max_abs(mr) * (rota_ref::abs(pr.x) + rota_ref::abs(pr.y) + rota_ref::abs(pr.z) + 1);
            c.error("transform_point", "u |M| |p|",
                    max_diff(ref(rota::transform_point(m, p)), {hp.x, hp.y, hp.z}) / ps / u<T>, gamma<T>(4) / u<T>,
                    pin);
        }
        // rigid_inverse of a rigid transform is its inverse: R^T (exact) and -R^T t (gamma_3).
        const rota::mat4<T> rigid = rota::to_mat4(random_unit_quat<T>(g), p);
        const rota_ref::m4<R> ri = rota_ref::inverse(ref(rigid));
        c.error("rigid_inverse", "u (|t| + 1)",
                rota_ref::max_abs(ref(rota::rigid_inverse(rigid)) - ri) / (rota_ref::norm(ref(p)) + 1) / u<T>, 16.0L,
                [&] { return call("rota::rigid_inverse", rigid); });
    });
}
const registrar mat4{"mat.mat4", "determinant(mat4), inverse(mat4), affine_inverse, rigid_inverse, transform_point",
                     run_mat4<float>, run_mat4<double>};

// ---- quat.hpp: algebra ----------------------------------------------------------------------------------

template <class T>
void run_quat_algebra(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::quat<T> a = random_unit_quat<T>(g);
        rota::quat<T> b = random_unit_quat<T>(g);
        if (i % 4 == 1) b = a * quat_of(random_unit_vector<T>(g), small_angle<T>(g, 1e-12, 1e-3));   // nearby
        if (i % 4 == 2) b = -a * quat_of(random_unit_vector<T>(g), small_angle<T>(g, 1e-12, 1e-3));  // other sign
        if (i % 4 == 3) b = a * quat_of(random_unit_vector<T>(g), rota::pi<T> - small_angle<T>(g, 1e-12, 1e-3));
        const rota::vec3<T> v = random_vector<T>(g, decade(g, -5, 5));
        const auto in = [&] { return call("(a, b, v)", a, b, v); };
        const rota_ref::q4<R> ar = ref(a), br = ref(b);
        // Hamilton product: each component a sum of 4 products: gamma_4 |a| |b|.
        c.error("operator*(quat, quat)", "u |a| |b|", max_diff(ref(a * b), ar * br) / u<T>, gamma<T>(4) / u<T> * 1.01L,
                in);
        // rotate(q, v): t = 2 s x v (gamma_2 2 |s||v|), v + w t + s x t: about 12 u |v| in all
        // (the three cross-product roundings and the two sums, each on a term <= 2 |v|).
        const rota_ref::v3<R> vr = ref(v);
        const R nv = rota_ref::norm(vr);
        if (nv > R(0))
            c.error("rotate(q, v)", "u |v|", max_diff(ref(rota::rotate(a, v)), rota_ref::rotate(ar, vr)) / nv / u<T>,
                    12.0L, [&] { return call("rota::rotate", a, v); });
        // angle(q): 2 atan2(|s|, |w|): |s| relative gamma_2, atan2 2u; absolute <= 4 u (x2 for the
        // factor 2) plus |s| relative error times d angle / d|s| <= 2: 8 u absolute.
        c.error("angle(q)", "u (absolute)", rota_ref::abs(R(rota::angle(a)) - rota_ref::quat_angle(ar)) / u<T>, 8.0L,
                [&] { return call("rota::angle", a); });
        // angle_between(q1, q2): 4 atan2(min, max) of |q1 -+ q2|: the lengths have relative error
        // ~ 3 u (the subtraction's rounding is relative to the inputs, so absolute 2u): absolute
        // 4 (2u + 2u |q|/|q1 -+ q2| ...); near 0 the chord's absolute error u dominates: 16 u.
        const R ab_ref = rota_ref::angle_between(ar, br);
        c.error("angle_between(q1, q2)", "u (absolute)", rota_ref::abs(R(rota::angle_between(a, b)) - ab_ref) / u<T>,
                16.0L, [&] { return call("rota::angle_between", a, b); });
        // inverse: exact conjugate over |q|^2: 3 roundings relative.
        c.error("inverse(quat)", "u", max_diff(ref(rota::inverse(b)), rota_ref::inverse(br)) / u<T>, 5.0L,
                [&] { return call("rota::inverse", b); });
        // axis(q): unit, the axis of canonical(q) (at tiny angles relative to nothing: skip).
        const R phi = rota_ref::quat_angle(ar);
        if (phi > R(1e-3)) {
            const R axis_err = max_diff(ref(rota::axis(a)), rota_ref::quat_axis(ar));
            c.error("axis(q)", "u / sin(angle / 2)", axis_err * rota_ref::sin(phi / 2) / u<T>, 8.0L,
                    [&] { return call("rota::axis", a); });
        }
        // canonical: w >= 0 and the same rotation, exactly.
        const rota::quat<T> cb = rota::canonical(b);
        c.check(cb.w >= T(0) && (cb == b || cb == -b), "canonical", [&] { return call("rota::canonical", b); });
    });
}
const registrar quat_algebra{"quat.algebra",
                             "quat product, rotate(q, v), angle, axis, angle_between, inverse, canonical",
                             run_quat_algebra<float>, run_quat_algebra<double>};

// ---- quat.hpp: exp, log, pow -----------------------------------------------------------------------------

// A quaternion for exp/log/pow: angles over decades, near half-turns, lengths from tiny to huge.
template <class T>
rota::quat<T> random_quat_for_log(rng& g, std::uint64_t i) {
    const rota::vec3<T> n = random_unit_vector<T>(g);
    R angle;
    switch (i % 5) {
        case 0:
            angle = R(g.log_uniform(1e-12, 1e-3));
            break;
        case 1:
            angle = rota_ref::pi<R>() - R(g.log_uniform(1e-12, 1e-3));
            break;
        case 2:
            angle = rota_ref::pi<R>() + R(g.log_uniform(1e-12, 1e-3));  // w < 0
            break;
        default:
            angle = R(g.uniform(0, 2 * 3.141592653589793));
    }
    const R len = i % 7 == 0 ? R(decade(g, std::is_same_v<T, float> ? -35 : -300, std::is_same_v<T, float> ? 35 : 300))
                             : R(g.uniform(0.25, 4));
    const rota_ref::q4<R> q = rota_ref::axis_angle_quat<R>(ref(n), angle);
    return rota_ref::to_quat<rota::quat<T>>(len * q);
}

template <class T>
void run_exp(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        // exp's inputs: a vector part over every size (1e-30 .. 1e3, and some beyond max / 2), w in
        // [-5, 5] (and a few large ones).
        rota::vec3<T> v = random_unit_vector<T>(g) * to<T>(decade(g, -30, 3));
        if (i % 50 == 0) {
            const T big = std::numeric_limits<T>::max() * to<T>(g.uniform(0.3, 1));
            v = {to<T>(g.sign()) * big, to<T>(g.sign()) * big, g.coin() ? T(0) : to<T>(g.sign()) * big};
        }
        const T w = i % 10 == 0 ? to<T>(g.uniform(-80, 80)) : to<T>(g.uniform(-5, 5));
        const rota::quat<T> q = rota::quat<T>::from_parts(v, w);
        const auto in = [&] { return call("rota::exp", q); };
        const rota::quat<T> e = rota::exp(q);
        const rota_ref::q4<R> er = rota_ref::exp(ref(q));
        const R ew = rota_ref::exp(R(w));
        if (ew < R(std::numeric_limits<T>::max()) / 4) {
            c.finite(e, "exp(quat)", in);
            // The header's bound: (6 + 3 |v|) u e^w per component.
            const R nv = rota_ref::norm(ref(v));
            c.error("exp(quat)", "u e^w", max_diff(ref(e), er) / ew / u<T>, R(6) + R(3) * nv, in);
        }
        // from_rotvec(r) = exp((r/2, 0)): the docs' (6 + 1.5 |r|) u per component; no NaN for finite r.
        const rota::vec3<T> r = v;
        const rota::quat<T> fr = rota::from_rotvec(r);
        const auto rin = [&] { return call("rota::from_rotvec", r); };
        c.finite(fr, "from_rotvec", rin);
        const R nr = rota_ref::norm(ref(r));
        c.error("from_rotvec", "u", max_diff(ref(fr), rota_ref::rotvec_quat(ref(r))) / u<T>, R(6) + R(1.5) * nr, rin);
    });
}
const registrar exp_family{"quat.exp",
                           "exp(quat), from_rotvec: vector parts 1e-30 .. 1e3 and near max, w over [-80, 80]",
                           run_exp<float>, run_exp<double>};

template <class T>
void run_log_pow(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::quat<T> q = random_quat_for_log<T>(g, i);
        const auto in = [&] { return call("rota::log", q); };
        const rota::quat<T> l = rota::log(q);
        const rota_ref::q4<R> qr = ref(q), lr = rota_ref::log(qr);
        c.finite(l, "log(quat)", in);
        // The header's bounds: each vector component within 16 u phi, the real part within
        // (3 + 2 |ln |q||) u.
        const R phi = rota_ref::norm(rota_ref::vec(lr));
        const R vec_err = max_diff(rota_ref::vec(ref(l)), rota_ref::vec(lr));
        if (phi > R(0)) c.error("log(quat) vector part", "u phi", vec_err / phi / u<T>, 16.0L, in);
        c.error("log(quat) real part", "u", rota_ref::abs(R(l.w) - lr.w) / u<T>, R(3) + R(2) * rota_ref::abs(lr.w), in);
        // to_rotvec(q) = 2 vector_part(log(canonical(q) / |q|)): the docs' 16 u per component
        // relative to |r|; no NaN.
        const rota::vec3<T> rv = rota::to_rotvec(q);
        const rota_ref::v3<R> rvr = rota_ref::quat_rotvec(qr);
        const R nrv = rota_ref::norm(rvr);
        const auto rin = [&] { return call("rota::to_rotvec", q); };
        c.finite(rv, "to_rotvec(q)", rin);
        // At exactly pi both r and -r are right: compare with the nearer.
        R rv_err = max_diff(ref(rv), rvr);
        rv_err = rota_ref::min(rv_err, max_diff(ref(rv), -rvr));
        if (nrv > R(0)) c.error("to_rotvec(q)", "u |r|", rv_err / nrv / u<T>, 16.0L, rin);
        // pow(q, t): the header's (6 + |t| (33 phi + 4 + 3 |ln|q||)) u |q|^t per component, t in
        // [-3, 3] (a few beyond), results that do not overflow.
        const T t = i % 9 == 0 ? to<T>(g.uniform(-50, 50)) : to<T>(g.uniform(-3, 3));
        const R qn = rota_ref::norm(qr), qt = rota_ref::exp(R(t) * rota_ref::log(qn));
        if (qt < R(std::numeric_limits<T>::max()) / 8 && qt > R(std::numeric_limits<T>::min()) / u<T>) {
            const auto pin = [&] { return call("rota::pow", q, t); };
            const rota::quat<T> p = rota::pow(q, t);
            c.finite(p, "pow(quat, t)", pin);
            const R bound = R(6) + rota_ref::abs(R(t)) * (R(33) * phi + R(4) + R(3) * rota_ref::abs(rota_ref::log(qn)));
            c.error("pow(quat, t)", "u |q|^t", max_diff(ref(p), rota_ref::pow(qr, R(t))) / qt / u<T>, bound, pin);
        }
        // exp(log(q)) = q for every q (principal log, |v| <= pi).
        const rota::quat<T> back = rota::exp(l);
        if (qn < R(std::numeric_limits<T>::max()) / 8)
            c.error("exp(log(q))", "u |q|", max_diff(ref(back), qr) / qn / u<T>, R(64) + R(64) * rota_ref::abs(lr.w),
                    in);
    });
}
const registrar log_pow{"quat.log_pow",
                        "log(quat), pow(quat, t), to_rotvec(q), exp(log(q)): tiny angles, near and past half-turns, "
                        "lengths 1e-300 .. 1e300",
                        run_log_pow<float>, run_log_pow<double>};

}  // namespace
}  // namespace rota_verify
