// SPDX-License-Identifier: MIT
// tests/verify/families_transform.cpp: rota/transform (polar.hpp, affine.hpp, dual_quat.hpp) against
// the reference's one-sided Jacobi SVD and polar decomposition (rota_ref's svd.hpp, long double),
// over random, ill-conditioned (kappa up to 1e20), rank-2, rank-1, scaled (1e-30 .. 1e30 and
// beyond), subnormal, huge, nearly orthogonal, mirrored and diagonal matrices.
#include "harness.hpp"

namespace rota_verify {
namespace {

template <class T>
R frob(const rota::mat3<T>& m) {
    return rota_ref::frobenius(ref(m));
}
R frob(const rota_ref::m3<R>& m) {
    return rota_ref::frobenius(m);
}

// M's polar factors' documented bound b (polar.hpp): 16 on the Newton path, |det M| > 32 u |M| |cof M|
// (taken here with a factor 2 of margin, since rota decides on its own rounded values), else 64.
template <class T>
R polar_bound(const rota_ref::m3<R>& m) {
    const R mx = rota_ref::max_abs(m);
    if (mx == R(0)) return 64;
    const rota_ref::m3<R> x = (R(1) / mx) * m;
    const R det = rota_ref::abs(rota_ref::det(x));
    return det > R(64) * R(u<T>) * frob(x) * frob(rota_ref::cofactor(x)) ? 16 : 64;
}

// The polar factors from the reference's signed SVD M = U diag(s) V^T (det U = det V = +1, s3 < 0
// iff det M < 0): sign = sign(s3), R = U diag(sign, sign, 1) V^T, S = V diag(s1, s2, |s3|) V^T
// (Shoemake and Duff 1992). rota_ref::polar decides the sign from det M in R, whose rounding
// (~eps_R |M|^3) swamps the determinant of numerically singular T matrices; the SVD's s3 does not.
rota_ref::polar_result<R> reference_polar(const rota_ref::m3<R>& m) {
    const rota_ref::svd_result<R> d = rota_ref::svd(m);
    const R sign = d.sigma.z < R(0) ? R(-1) : R(1);
    const rota_ref::m3<R> r =
        rota_ref::mul(rota_ref::mul(d.u, rota_ref::diagonal<R>({sign, sign, R(1)})), rota_ref::transpose(d.v));
    const rota_ref::m3<R> st =
        rota_ref::mul(rota_ref::mul(d.v, rota_ref::diagonal<R>({d.sigma.x, d.sigma.y, rota_ref::abs(d.sigma.z)})),
                      rota_ref::transpose(d.v));
    return {r, R(0.5) * (st + rota_ref::transpose(st)), sign};
}

template <class T>
void run_polar(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const matrix_kind kind = static_cast<matrix_kind>(i % static_cast<std::uint64_t>(matrix_kind::count));
        rota::mat3<T> m = random_matrix<T>(g, kind);
        if (kind == matrix_kind::huge) m = m * T(0.5);  // the header: elements beyond ~max / 3 may overflow
        const rota::polar_method method = static_cast<rota::polar_method>((i / 10) % 3);
        const auto in = [&] {
            return std::string(name_of(kind)) + ": " + call("rota::polar", m) + ", rota::polar_method(" +
                   lit(int(method)) + ")";
        };
        const rota_ref::m3<R> mr = ref(m);
        const R nm = frob(mr);
        const rota::polar_result<T> p = rota::polar(m, method);
        c.finite(p.rotation, "polar: rotation", in);
        c.finite(p.stretch, "polar: stretch", in);
        const R b = method == rota::polar_method::svd ? R(64) : polar_bound<T>(mr);
        const char* name = method == rota::polar_method::newton ? "polar (newton)"
                           : method == rota::polar_method::svd  ? "polar (svd)"
                                                                : "polar (unscaled_newton)";
        // The header's bounds: |R^T R - I| <= b u, |det R - 1| <= b u (Frobenius).
        const rota_ref::m3<R> rr = ref(p.rotation);
        c.error(name, "u (|R^T R - I|_F)",
                frob(rota_ref::mul(rota_ref::transpose(rr), rr) - rota_ref::identity3<R>()) / u<T>, b, in);
        c.error(name, "u (|det R - 1|)", determinant_error(p.rotation) / u<T>, b, in);
        c.check(p.sign == T(1) || p.sign == T(-1), "polar: sign is not +-1", in);
        const rota_ref::m3<R> sr = ref(p.stretch);
        c.check(p.stretch == rota::transpose(p.stretch), "polar: stretch is not exactly symmetric", in);
        // Backward error |M - sign R S| <= b u |M| (unscaled_newton: (b + kappa) u |M|).
        const rota_ref::v3<R> sv = rota_ref::singular_values(mr);
        const R kappa = sv.z > R(0) ? sv.x / sv.z : std::numeric_limits<R>::infinity();
        const R bb = method == rota::polar_method::unscaled_newton ? b + kappa : b;
        if (nm > R(0)) {
            c.error(name, "u |M| (backward)", in_u<T>(frob(mr - R(p.sign) * rota_ref::mul(rr, sr)), nm), bb, in);
            // Stretch eigenvalues >= -b u |M|: for a symmetric S = U diag(s) V^T the eigenvalues are
            // s_i (u_i . v_i), so the smallest is s3 sign(u3 . v3) (det S, at rounding level of
            // R for such matrices, would not say its sign).
            const rota_ref::svd_result<R> ss = rota_ref::svd(sr);
            const R along = rota_ref::dot(rota_ref::column(ss.u, 2), rota_ref::column(ss.v, 2));
            const R smallest = along < R(0) ? -rota_ref::abs(ss.sigma.z) : rota_ref::abs(ss.sigma.z);
            c.error(name, "u |M| (-lambda_min(S))", in_u<T>(rota_ref::max(-smallest, R(0)), nm), bb, in);
        }
        // Forward errors against the reference: |S - S_ref| <= b u |M|, |R - R_ref| <= b u kappa_R
        // (kappa_R = 2 s1 / (s2 + s3)), where the factors are unique (s2 + s3 > 0).
        const rota_ref::polar_result<R> pr = reference_polar(mr);
        if (nm > R(0) && method != rota::polar_method::unscaled_newton) {
            c.error(name, "u |M| (|S - S_ref|)", in_u<T>(frob(sr - pr.stretch), nm), b, in);
            const R kappa_r = R(2) * sv.x / (sv.y + sv.z);
            if (kappa_r * R(u<T>) < R(1e-2) && R(p.sign) == pr.sign)
                c.error(name, "u kappa_R (|R - R_ref|)", frob(rr - pr.rotation) / (kappa_r * R(u<T>)), b, in);
        }
    });
}
const registrar polar{
    "transform.polar",
    "polar(M, newton | svd | unscaled_newton): orthogonality, det, backward and forward errors over 10 "
    "matrix kinds (kappa to 1e20, ranks 1 and 2, 1e-300 .. 1e300, subnormal, huge)",
    run_polar<float>, run_polar<double>};

template <class T>
void run_svd(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const matrix_kind kind = static_cast<matrix_kind>(i % static_cast<std::uint64_t>(matrix_kind::count));
        const rota::mat3<T> m = random_matrix<T>(g, kind);
        const auto in = [&] { return std::string(name_of(kind)) + ": " + call("rota::svd", m); };
        const rota::svd_result<T> d = rota::svd(m);
        c.finite(d.u, "svd: u", in);
        c.finite(d.v, "svd: v", in);
        c.finite(d.singular_values, "svd: singular_values", in);
        const rota_ref::m3<R> mr = ref(m), ur = ref(d.u), vr = ref(d.v);
        const R nm = frob(mr);
        // The header's bounds (derived there): |M - U diag(s) V^T| <= 24 u |M|, |U^T U - I|,
        // |V^T V - I| <= 12 u (Frobenius); det U = det V = +1; s1 >= s2 >= |s3|.
        const rota_ref::m3<R> rebuilt =
            rota_ref::mul(rota_ref::mul(ur, rota_ref::diagonal(ref(d.singular_values))), rota_ref::transpose(vr));
        if (nm > R(0)) c.error("svd", "u |M| (backward)", in_u<T>(frob(mr - rebuilt), nm), 24.0L, in);
        c.error("svd", "u (|U^T U - I|_F)",
                frob(rota_ref::mul(rota_ref::transpose(ur), ur) - rota_ref::identity3<R>()) / u<T>, 12.0L, in);
        c.error("svd", "u (|V^T V - I|_F)",
                frob(rota_ref::mul(rota_ref::transpose(vr), vr) - rota_ref::identity3<R>()) / u<T>, 12.0L, in);
        c.check(rota_ref::det(ur) > R(0) && rota_ref::det(vr) > R(0), "svd: det U or det V is not +1", in);
        const rota::vec3<T> s = d.singular_values;
        c.check(s.x >= s.y && s.y >= std::fabs(s.z), "svd: singular values out of order", in);
        // Each singular value within 24 u |M| of the reference's (Weyl: the backward error bounds it).
        const rota_ref::v3<R> sr = rota_ref::svd(mr).sigma;
        if (nm > R(0))
            c.error("svd", "u |M| (|s - s_ref|)",
                    in_u<T>(rota_ref::max(rota_ref::abs(R(s.x) - sr.x),
                                          rota_ref::max(rota_ref::abs(R(s.y) - sr.y), rota_ref::abs(R(s.z) - sr.z))),
                            nm),
                    24.0L, in);
    });
}
const registrar svd{"transform.svd", "svd: backward error, orthogonality, order, singular values over 10 matrix kinds",
                    run_svd<float>, run_svd<double>};

template <class T>
void run_orthonormalize(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const matrix_kind kind = static_cast<matrix_kind>(i % static_cast<std::uint64_t>(matrix_kind::count));
        const rota::mat3<T> m = random_matrix<T>(g, kind);
        const auto in = [&] { return std::string(name_of(kind)) + ": " + call("rota::orthonormalize", m); };
        const rota_ref::m3<R> mr = ref(m);
        // nearest: a rotation (polar's bound on the SVD path, 64 u) and, where unique (s2 + s3 > 0,
        // signed s3), the reference's nearest rotation to 64 u kappa (kappa = 2 s1 / (s2 + s3)).
        const rota::mat3<T> n = rota::orthonormalize(m);
        c.finite(n, "orthonormalize", in);
        c.error("orthonormalize", "u (|R^T R - I|)", orthogonality_error(n) / u<T>, 64.0L, in);
        c.error("orthonormalize", "u (|det R - 1|)", determinant_error(n) / u<T>, 64.0L, in);
        const rota_ref::svd_result<R> sr = rota_ref::svd(mr);
        const R gap = sr.sigma.y + sr.sigma.z;
        if (gap > R(0)) {
            const R kappa = R(2) * sr.sigma.x / gap;
            if (kappa * R(u<T>) < R(1e-2))
                c.error("orthonormalize", "u kappa (|R - R_ref|)",
                        frob(ref(n) - rota_ref::nearest_rotation(mr)) / (kappa * R(u<T>)), 64.0L, in);
        }
        // gram_schmidt: a rotation, column 0's direction kept.
        const rota::mat3<T> gs = rota::orthonormalize(m, rota::orthonormalize_method::gram_schmidt);
        const auto gin = [&] { return call("rota::orthonormalize", m) + ", gram_schmidt"; };
        c.finite(gs, "orthonormalize (gram_schmidt)", gin);
        // Two normalisations (4.5 u each), the double projection (gamma_6) and a cross product: 16 u.
        c.error("orthonormalize (gram_schmidt)", "u (|R^T R - I|)", orthogonality_error(gs) / u<T>, 16.0L, gin);
        c.error("orthonormalize (gram_schmidt)", "u (|det R - 1|)", determinant_error(gs) / u<T>, 16.0L, gin);
        const rota_ref::v3<R> c0 = rota_ref::column(mr, 0);
        if (rota_ref::norm(c0) > R(0))
            c.error("orthonormalize (gram_schmidt)", "u (column 0's direction)",
                    max_diff(ref(gs.col[0]), rota_ref::normalize(c0)) / u<T>, 4.5L, gin);
    });
}
const registrar orthonormalize{"transform.orthonormalize",
                               "orthonormalize (nearest, gram_schmidt) over 10 matrix kinds", run_orthonormalize<float>,
                               run_orthonormalize<double>};

// ---- affine.hpp ----------------------------------------------------------------------------------------

template <class T>
void run_affine(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const matrix_kind kind = static_cast<matrix_kind>(i % static_cast<std::uint64_t>(matrix_kind::count));
        rota::mat3<T> l = random_matrix<T>(g, kind);
        if (kind == matrix_kind::huge) l = l * T(0.125);
        rota::vec3<T> t = random_vector<T>(g, 10);
        T w = T(1);
        if (i % 7 == 3) w = to<T>(g.uniform(0.1, 10));
        if (i % 7 == 5) w = std::numeric_limits<T>::min() * to<T>(g.uniform(1e-6, 1));  // subnormal w (the issue's #9)
        if (kind == matrix_kind::subnormal) t = t * std::numeric_limits<T>::min();
        rota::mat4<T> m = rota::to_mat4(l, t);
        m(3, 3) = w;
        const auto in = [&] { return std::string(name_of(kind)) + ": " + call("rota::decompose_affine", m); };
        const rota::affine_parts<T> parts = rota::decompose_affine(m);
        // The exact affine map M / w: refused (valid = false, all NaN) exactly when it has no finite
        // representation in T (1 / w or L / w overflows); otherwise every part finite.
        const rota_ref::m4<R> mw = (R(1) / R(w)) * ref(m);
        const bool representable = rota_ref::max_abs(mw) < R(std::numeric_limits<T>::max()) / 4;
        if (!representable) {
            c.check(!parts.valid || (rota::is_finite(parts.rotation) && rota::is_finite(parts.scale)),
                    "decompose_affine: valid with non-finite parts", in);
            return;
        }
        c.check(parts.valid, "decompose_affine refused a representable affine matrix", in);
        c.finite(parts.translation, "decompose_affine: translation", in);
        c.finite(parts.rotation, "decompose_affine: rotation", in);
        c.finite(parts.stretch_rotation, "decompose_affine: stretch_rotation", in);
        c.finite(parts.scale, "decompose_affine: scale", in);
        c.check(parts.rotation.w >= T(0) && parts.stretch_rotation.w >= T(0) && parts.scale.x >= T(0) &&
                    parts.scale.y >= T(0) && parts.scale.z >= T(0) && (parts.sign == T(1) || parts.sign == T(-1)),
                "decompose_affine: w >= 0, scale >= 0, sign = +-1 violated", in);
        // The header's round trip: compose_affine(decompose_affine(M)) = M / w, the linear part within
        // 128 u |L|_F, the translation exact (to the one rounding of t / w).
        const rota::mat4<T> back = rota::compose_affine(parts);
        const rota_ref::m3<R> lw = rota_ref::upper3(mw);
        const R nl = frob(lw);
        if (nl > R(0))
            c.error("compose_affine(decompose_affine(M))", "u |L|_F",
                    in_u<T>(frob(rota_ref::upper3(ref(back)) - lw), nl), 128.0L, in);
        const rota_ref::v3<R> tw{mw(0, 3), mw(1, 3), mw(2, 3)};
        c.error("decompose_affine: translation", "u (relative)",
                in_u<T>(max_diff(ref(parts.translation), tw), max_abs(tw)), 1.0L, in);
        // trs / trs_inverse: the inverse of a TRS matrix (scale factors away from 0: 0.1 .. 10).
        const rota::quat<T> q = random_unit_quat<T>(g);
        const rota::vec3<T> s{to<T>(g.uniform(0.1, 10)), to<T>(g.uniform(0.1, 10)), to<T>(g.uniform(0.1, 10))};
        const rota::mat4<T> f = rota::trs(t, q, s), fi = rota::trs_inverse(t, q, s);
        const auto tin = [&] { return call("rota::trs_inverse", t, q, s); };
        const rota_ref::m4<R> fr = ref(f), product = rota_ref::mul(ref(fi), fr);
        // trs_inverse * trs = I: each factor within a few u (to_mat3(q) 8 u, the scalings 1 u, the
        // translation's gamma_3 (|t| + 1)), times the condition max s / min s of the scale <= 100.
        const R cond =
            rota_ref::max(R(s.x), rota_ref::max(R(s.y), R(s.z))) / rota_ref::min(R(s.x), rota_ref::min(R(s.y), R(s.z)));
        c.error("trs_inverse", "u cond(s) (|t| + 1)",
                rota_ref::max_abs(product - rota_ref::identity4<R>()) / (cond * (rota_ref::norm(ref(t)) + 1)) / u<T>,
                32.0L, tin);
        // A zero or subnormal scale factor has no inverse: all-NaN linear part and translation.
        const rota::vec3<T> s0{s.x, i % 2 ? T(0) : std::numeric_limits<T>::denorm_min(), s.z};
        const rota::mat4<T> f0 = rota::trs_inverse(t, q, s0);
        c.nan_result(rota::linear_part(f0), "trs_inverse (singular scale)", tin);
        // rotation_about: the pivot is fixed (to gamma_3 |p0| of the product's rounding, 8 u).
        const rota::vec3<T> p0 = random_vector<T>(g, 100);
        const rota::mat4<T> ra = rota::rotation_about(q, p0);
        c.error("rotation_about", "u |p0|",
                max_diff(ref(rota::transform_point(ra, p0)), ref(p0)) / (rota_ref::norm(ref(p0)) + 1) / u<T>, 16.0L,
                [&] { return call("rota::rotation_about", q, p0); });
        // barycenter: the points' mean, relative to the spread (the sum relative to the first point).
        const rota::vec3<T> base = random_vector<T>(g, 1e6);
        rota::vec3<T> pts[5];
        rota_ref::v3<R> mean{R(0), R(0), R(0)};
        for (auto& pt : pts) pt = base + random_vector<T>(g, 1), mean = mean + (R(1) / R(5)) * ref(pt);
        c.error("barycenter", "u (|p0| + spread)",
                max_diff(ref(rota::barycenter(pts, 5)), mean) / (rota_ref::norm(ref(base)) + 2) / u<T>, 8.0L,
                [&] { return call("rota::barycenter of 5 points from", pts[0]); });
        rota::vec3<T> moved[5];
        rota::transform_points(ra, pts, moved, 5);
        // (the same expression in a loop: to its rounding, gamma_4 (|M| |p| + |t|))
        c.error("transform_points", "u (|p| + |t|)",
                max_diff(ref(moved[3]), ref(rota::transform_point(ra, pts[3]))) /
                    (rota_ref::norm(ref(pts[3])) + rota_ref::norm(ref(rota::translation_part(ra))) + R(1e-300)) / u<T>,
                8.0L, [&] { return call("rota::transform_points", ra, pts[3]); });
    });
}
const registrar affine{"transform.affine",
                       "decompose_affine / compose_affine (w = 1, any w, subnormal w; 10 kinds of linear part), trs, "
                       "trs_inverse, rotation_about, barycenter, transform_points",
                       run_affine<float>, run_affine<double>};

// ---- dual_quat.hpp ---------------------------------------------------------------------------------------

template <class T>
void run_dual_quat(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::quat<T> r1 = random_unit_quat<T>(g);
        rota::quat<T> r2 = random_unit_quat<T>(g);
        if (i % 3 == 0) r2 = r1 * quat_of(random_unit_vector<T>(g), small_angle<T>(g, 1e-12, 1e-3));
        if (i % 5 == 0) r2 = r1;  // a pure translation between them
        const rota::vec3<T> t1 = random_vector<T>(g, 10), t2 = random_vector<T>(g, 10);
        const rota::dual_quat<T> a = rota::to_dual_quat(r1, t1), b = rota::to_dual_quat(r2, t2);
        const T t = to<T>(g.uniform(-0.5, 1.5));
        const auto in = [&] { return call("rota::sclerp", r1, t1) + " .. " + call("", r2, t2) + " at " + lit(t); };
        const R scale = rota_ref::norm(ref(t1)) + rota_ref::norm(ref(t2)) + 1;
        // Round trips: translation_part(to_dual_quat(q, t)) = t (the products' rounding: 8 u (|t| + 1)),
        // to_mat4 = to_mat4(q, t), transform_point = R p + t.
        c.error("translation_part(to_dual_quat)", "u (|t| + 1)",
                max_diff(ref(rota::translation_part(a)), ref(t1)) / (rota_ref::norm(ref(t1)) + 1) / u<T>, 16.0L, in);
        const rota::vec3<T> p = random_vector<T>(g, 10);
        const rota_ref::v3<R> pr = rota_ref::rotate(ref(r1), ref(p)) + ref(t1);
        c.error("transform_point(dual_quat)", "u (|p| + |t|)",
                max_diff(ref(rota::transform_point(a, p)), pr) / (rota_ref::norm(ref(p)) + scale) / u<T>, 24.0L, in);
        // sclerp: a unit dual quaternion whose rotation is slerp's (within slerp's error plus the
        // screw's rounding: 64 u rad), exact ends.
        const rota::dual_quat<T> s = rota::sclerp(a, b, t);
        c.finite(s.real, "sclerp", in);
        c.finite(s.dual, "sclerp", in);
        c.error("sclerp", "u (rotation, rad)",
                rotation_angle_between(s.real, rota_ref::slerp(ref(r1), ref(r2), R(t))) / u<T>, 64.0L, in);
        c.error("sclerp", "u (| |real| - 1 |)", unit_error(s.real) / u<T>, 16.0L, in);
        c.error("sclerp", "u (|real . dual| / |t|)",
                rota_ref::abs(rota_ref::dot(ref(s.real), ref(s.dual))) / scale / u<T>, 32.0L, in);
        c.check(
            rota::sclerp(a, b, T(0)) == a ||
                rota::approx_equal(rota::sclerp(a, b, T(0)), a, T(64) * std::numeric_limits<T>::epsilon() * T(scale)),
            "sclerp(a, b, 0) != a", in);
        // dlb: unit and rigid (real . dual = 0 to rounding).
        const rota::dual_quat<T> l = rota::dlb(a, b, t);
        c.error("dlb", "u (| |real| - 1 |)", unit_error(l.real) / u<T>, 8.0L, in);
        c.error("dlb", "u (|real . dual| / |t|)", rota_ref::abs(rota_ref::dot(ref(l.real), ref(l.dual))) / scale / u<T>,
                16.0L, in);
        // normalize, inverse: q^-1 q = identity.
        const rota::dual_quat<T> id = rota::inverse(a) * a;
        c.error("inverse(dual_quat)", "u (|t| + 1)",
                (max_diff(ref(id.real), {R(0), R(0), R(0), R(1)}) + max_abs(ref(id.dual))) / scale / u<T>, 32.0L, in);
        const rota::dual_quat<T> big = a * to<T>(decade(g, -20, 20));
        const rota::dual_quat<T> nb = rota::normalize(big);
        c.error("normalize(dual_quat)", "u (| |real| - 1 |)", unit_error(nb.real) / u<T>, 8.0L,
                [&] { return call("rota::normalize(dual_quat)", big.real, big.dual); });
    });
}
const registrar dual_quat{"transform.dual_quat",
                          "to_dual_quat, translation_part, transform_point, sclerp, dlb, inverse, normalize",
                          run_dual_quat<float>, run_dual_quat<double>};

}  // namespace
}  // namespace rota_verify
