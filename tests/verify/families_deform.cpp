// SPDX-License-Identifier: MIT
// tests/verify/families_deform.cpp: rota/deform (global.hpp, local.hpp, deformer.hpp) and
// rota/interact/drag.hpp against the reference deformers (rota_ref's deform.hpp: Barr 1984) and,
// for the falloffs rota_ref lacks, against their formulas (docs/lecture.md, local.hpp) in R. Parameters:
// zero, tiny, normal, huge and infinite rates and sizes; points near and far.
#include "harness.hpp"

namespace rota_verify {
namespace {

template <class T>
long double gamma(int n) {
    return n * u<T> / (1 - n * u<T>);
}

// A rate for a global deformer: zero, tiny, normal, large, huge or infinite.
template <class T>
T random_rate(rng& g, std::uint64_t i) {
    switch (i % 8) {
        case 0:
            return T(0);
        case 1:
            return to<T>(g.sign() * decade(g, -30, -8));
        case 2:
            return to<T>(g.sign() * decade(g, 1, 6));
        default:
            return to<T>(g.uniform(-2, 2));
    }
}

template <class D>
auto axis_index(D a) {
    return static_cast<std::size_t>(a);
}

// ---- global.hpp ---------------------------------------------------------------------------------------

// Barr's bend in R without rota_ref's 1/k form (whose absolute error eps_R / |k| swamps small
// rates): with S / k = y^ sin(theta) / theta and (1 - C) / k = y^ sin(theta/2)^2 / (theta/2), the
// same point C + (1/k - z)(sin theta, -cos theta) + e (cos theta, sin theta) (rota_ref's bend_local).
rota_ref::v3<R> bend_reference(const rota_ref::bend_def<R>& d, const rota_ref::v3<R>& p) {
    const rota_ref::m3<R> b = rota_ref::detail::bend_basis(d);
    const rota_ref::v3<R> l = rota_ref::mul(rota_ref::transpose(b), p - d.origin);
    const R yc = rota_ref::clamp(l.y, d.lo, d.hi), e = l.y - yc;
    const R th = d.rate * yc, c = rota_ref::cos(th), s = rota_ref::sin(th);
    const R sk = th == R(0) ? yc : yc * s / th;
    const R h = rota_ref::sin(th / 2);
    const R vk = th == R(0) ? R(0) : yc * h * h / (th / 2);
    return d.origin + rota_ref::mul(b, rota_ref::v3<R>{l.x, sk - s * l.z + c * e, c * l.z + vk + s * e});
}

template <class T>
void run_global(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const T rate = random_rate<T>(g, i);
        const rota::deform_axis axis = static_cast<rota::deform_axis>(g.below(3));
        const rota::deform_axis toward = static_cast<rota::deform_axis>(g.below(3));
        const rota::vec3<T> origin = random_vector<T>(g, g.coin() ? 0 : 3);
        T lo = -std::numeric_limits<T>::infinity(), hi = std::numeric_limits<T>::infinity();
        if (i % 3 == 1) lo = to<T>(g.uniform(-3, 1)), hi = to<T>(g.uniform(-1, 3));  // either order
        if (i % 17 == 0) hi = lo = to<T>(g.uniform(-1, 1));
        const rota::vec3<T> p = random_vector<T>(g, i % 11 == 0 ? 1e6 : 4);
        const rota_ref::v3<R> pr = ref(p), orr = ref(origin);
        const R rr = R(rate), lor = R(lo < hi ? lo : hi), hir = R(lo < hi ? hi : lo);
        const R scale = rota_ref::norm(pr) + rota_ref::norm(orr) + rota_ref::norm(pr - orr);

        // twist: the angle theta = rate s carries u |theta| of rounding into every coordinate of
        // the cross-section; sin, cos (2 u each), cos - 1 as -2 sin^2(theta/2), the products and
        // sums: (8 + 2 |theta|) u |p - origin| plus u |p| for the final sum.
        const rota::twist<T> tw{{T(0), rate}, axis, origin, lo, hi};
        const rota_ref::twist_def<R> twr{rr, axis_index(axis), orr, lor, hir};
        const R s_axis = rota_ref::get(pr - orr, axis_index(axis));
        const R theta = rota_ref::abs(rr * rota_ref::clamp(s_axis, lor, hir));
        const auto tin = [&] {
            return "twist{{0, " + lit(rate) + "}, axis " + lit(int(axis)) + ", " + lit(origin) + ", " + lit(lo) + ", " +
                   lit(hi) + "}.apply(" + lit(p) + ")";
        };
        const R bound = (R(8) + R(2) * theta) * R(1.01);
        c.error("twist::apply", "u (|p| + |o| + |p - o|)",
                max_diff(ref(tw.apply(p)), rota_ref::apply(twr, pr)) / scale / u<T>, bound, tin);
        const R jscale = R(1) + rota_ref::abs(rr) * scale;
        c.error("twist::jacobian", "u (1 + |rate| |p - o|)",
                rota_ref::max_abs(ref(tw.jacobian(p)) - rota_ref::jacobian(twr, pr)) / jscale / u<T>, bound, tin);
        // taper: r = 1 + rate s (gamma_2 |rate s| + ...), r - 1 and two products: 4 u (1 + |rate s|) |p - o|.
        const rota::taper<T> tp{{T(1), rate}, axis, origin, lo, hi};
        const rota_ref::taper_def<R> tpr{rr, axis_index(axis), orr, lor, hir};
        const auto pin = [&] {
            return "taper{{1, " + lit(rate) + "}, axis " + lit(int(axis)) + ", " + lit(origin) + ", " + lit(lo) + ", " +
                   lit(hi) + "}.apply(" + lit(p) + ")";
        };
        const R tscale = scale * (R(1) + theta);
        c.error("taper::apply", "u (1 + |rate s|) (|p| + |o| + |p - o|)",
                max_diff(ref(tp.apply(p)), rota_ref::apply(tpr, pr)) / tscale / u<T>, 6.0L, pin);
        c.error("taper::jacobian", "u (1 + |rate| |p - o|)",
                rota_ref::max_abs(ref(tp.jacobian(p)) - rota_ref::jacobian(tpr, pr)) / jscale / u<T>, 6.0L, pin);
        // bend: theta = rate y^ (u |theta|), sinc, sin, cos, the products: (12 + 4 |theta|) u times
        // the size of the coordinates (|p - o| and, for the rigid continuation, |e|).
        const rota::bend<T> bd{rate, axis, toward, origin, lo, hi};
        const rota_ref::bend_def<R> bdr{rr, axis_index(axis), axis_index(toward), orr, lor, hir};
        const R btheta = rota_ref::abs(rr * rota_ref::clamp(rota_ref::get(pr - orr, axis_index(axis)), lor, hir));
        const auto bin = [&] {
            return "bend{" + lit(rate) + ", axis " + lit(int(axis)) + ", toward " + lit(int(toward)) + ", " +
                   lit(origin) + ", " + lit(lo) + ", " + lit(hi) + "}.apply(" + lit(p) + ")";
        };
        c.error("bend::apply", "u (|p| + |o| + |p - o|)",
                max_diff(ref(bd.apply(p)), bend_reference(bdr, pr)) / scale / u<T>, (R(12) + R(4) * btheta) * R(1.01),
                bin);
        c.error("bend::jacobian", "u (1 + |rate| |p - o|)",
                rota_ref::max_abs(ref(bd.jacobian(p)) - rota_ref::jacobian(bdr, pr)) / jscale / u<T>,
                (R(12) + R(4) * btheta) * R(1.01), bin);
        // bend_inverse undoes the bend on its fold-free, one-to-one part (|rate| |p - o| < 1/2,
        // bend angles within (-pi/2, pi/2)): (64 + 16 |theta|) u of the coordinates.
        const R kz = rota_ref::abs(rr) * rota_ref::norm(pr - orr);
        const R kspan = rota_ref::abs(rr) * rota_ref::max(rota_ref::abs(lor), rota_ref::abs(hir));
        if (kz < R(0.5) && kspan < R(1.5)) {
            const rota::vec3<T> q = bd.apply(p);
            const rota::vec3<T> back = rota::inverse(bd).apply(q);
            c.error("bend_inverse::apply", "u (|p| + |o| + |p - o|)", max_diff(ref(back), pr) / scale / u<T>,
                    R(64) + R(16) * btheta, bin);
        }
        // Degenerate parameters: rate 0 is exactly the identity.
        if (rate == T(0)) {
            c.check(tw.apply(p) == p && bd.apply(p) == p && tp.apply(p) == p, "rate 0 is not exactly the identity",
                    tin);
        }
        // NaN parameters give NaN points (every component, docs/design.md's bad-input policy).
        if (i % 23 == 0) {
            const rota::twist<T> tn{{T(0), rota::detail::nan<T>}, axis, origin, lo, hi};
            const rota::bend<T> bn{rota::detail::nan<T>, axis, toward, origin, lo, hi};
            const rota::taper<T> pn{{T(1), rota::detail::nan<T>}, axis, origin, lo, hi};
            c.nan_result(tn.apply(p), "twist::apply (NaN rate)", tin);
            c.nan_result(pn.apply(p), "taper::apply (NaN rate)", pin);
            c.nan_result(bn.apply(p), "bend::apply (NaN rate)", bin);
        }
        // Finite parameters and points: finite results (the rates here keep every value far from
        // overflow).
        c.finite(tw.apply(p), "twist::apply", tin);
        c.finite(tp.jacobian(p), "taper::jacobian", pin);
        c.finite(bd.apply(p), "bend::apply", bin);
        c.finite(bd.jacobian(p), "bend::jacobian", bin);
    });
}
const registrar global{"deform.global",
                       "twist, taper, bend (apply, jacobian), bend_inverse: rates 0, 1e-30 .. 1e6, bounds, every axis",
                       run_global<float>, run_global<double>};

// The profile helpers: ramp, rate_from_total, total_from_rate, bend_radius.
template <class T>
void run_profiles(context& c) {
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        const T s0 = to<T>(g.uniform(-5, 5)), s1 = to<T>(g.uniform(-5, 5)), v0 = to<T>(g.uniform(-5, 5)),
                v1 = to<T>(g.uniform(-5, 5));
        const auto in = [&] { return call("rota::ramp", s0, v0, s1, v1); };
        const rota::linear_profile<T> r = rota::ramp(s0, v0, s1, v1);
        if (s0 != s1) {
            // The line through (s0, v0), (s1, v1): slope (3 roundings), at_origin (2 more), value at
            // s (2 more), relative to the sizes |v| + |slope| |s|.
            const R slope = (R(v1) - R(v0)) / (R(s1) - R(s0));
            const R size = rota_ref::abs(R(v0)) + rota_ref::abs(R(v1)) +
                           rota_ref::abs(slope) * (rota_ref::abs(R(s0)) + rota_ref::abs(R(s1)));
            c.error("ramp", "u (|v| + |slope| |s|)",
                    rota_ref::max(rota_ref::abs(R(r(s0)) - R(v0)), rota_ref::abs(R(r(s1)) - R(v1))) / size / u<T>,
                    gamma<T>(7) / u<T>, in);
        } else {
            c.check(r.slope == T(0) && r(s0) == v0, "ramp with s0 == s1 is not the constant v0", in);
        }
        const T total = to<T>(g.uniform(-10, 10));
        const T rate = rota::rate_from_total(total, s0, s1);
        c.check(s0 == s1 ? rate == T(0)
                         : std::fabs(rota::total_from_rate(rate, s0, s1) - total) <=
                               T(4) * std::fabs(total) * std::numeric_limits<T>::epsilon(),
                "rate_from_total / total_from_rate are not inverses",
                [&] { return call("rota::rate_from_total", total, s0, s1); });
        const rota::bend<T> b{rate};
        c.check(rate == T(0) ? std::isinf(rota::bend_radius(b)) : rota::bend_radius(b) == T(1) / rate, "bend_radius",
                [&] { return call("rota::bend_radius", rate); });
    });
}
const registrar profiles{"deform.profiles", "ramp, rate_from_total, total_from_rate, bend_radius", run_profiles<float>,
                         run_profiles<double>};

// ---- local.hpp ------------------------------------------------------------------------------------------

// The falloffs in R, from their formulas (local.hpp's table; the Gaussian of docs/lecture.md).
struct weight_r {
    R w;
    rota_ref::v3<R> grad;
};
weight_r falloff_r(rota::falloff shape, R sigma, const rota_ref::v3<R>& v) {
    const R d = rota_ref::norm(v);
    if (sigma <= R(0)) return {R(0), {R(0), R(0), R(0)}};
    const R x = d / sigma;
    switch (shape) {
        case rota::falloff::smooth: {
            if (!(x < R(1))) return {R(0), {R(0), R(0), R(0)}};
            const R a = R(1) - x * x;
            return {a * a * a, (R(-6) * a * a / (sigma * sigma)) * v};
        }
        case rota::falloff::linear:
            if (!(x < R(1))) return {R(0), {R(0), R(0), R(0)}};
            return {R(1) - x, d > R(0) ? (R(-1) / (d * sigma)) * v : rota_ref::v3<R>{R(0), R(0), R(0)}};
        case rota::falloff::constant:
            return {x < R(1) ? R(1) : R(0), {R(0), R(0), R(0)}};
        default: {
            const R w = rota_ref::exp(-x * x);
            return {w, (R(-2) * w / (sigma * sigma)) * v};
        }
    }
}

template <class T>
T random_sigma(rng& g, std::uint64_t i) {
    const double lo = std::is_same_v<T, float> ? -44 : -320, hi = std::is_same_v<T, float> ? 37 : 300;
    switch (i % 6) {
        case 0:
            return to<T>(decade(g, lo, hi));  // every size, subnormal ones included
        case 1:
            return to<T>(decade(g, -3, 3));
        default:
            return to<T>(g.uniform(0.1, 3));
    }
}

template <class T>
void run_local(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::falloff shape = static_cast<rota::falloff>(g.below(4));
        const T sigma = random_sigma<T>(g, i);
        const rota::vec3<T> center = random_vector<T>(g, 1) * sigma;
        // Points at the centre, within a few sigma, or far away.
        rota::vec3<T> p = center + random_vector<T>(g, g.uniform(0, 3)) * sigma;
        if (i % 7 == 0) p = center;
        if (i % 13 == 0) p = center + random_vector<T>(g, 1e6) * sigma;
        rota::vec3<T> t = random_vector<T>(g, 2) * sigma;
        if (i % 5 == 0) t.y = T(0);
        const rota_ref::v3<R> pr = ref(p), cr = ref(center), tr = ref(t), v = pr - cr;
        if (!rota::is_finite(p) || !rota::is_finite(t)) return;
        const rota::local_translate<T> d{center, t, sigma, shape};
        const auto in = [&] {
            return "rota::local_translate<" + std::string(type_name<T>()) + ">{" + lit(center) + ", " + lit(t) + ", " +
                   lit(sigma) + ", rota::falloff(" + lit(int(shape)) + ")}.apply(" + lit(p) + ")";
        };
        const weight_r wr = falloff_r(shape, R(sigma), v);
        // The weight: |p - c|^2 / sigma^2 to 5 u relative, exp (2 u), (1 - x^2)^3 (4 u + 3 x 5 u x^2 /
        // (1 - x^2) near the radius: absolute 15 u), 1 - d / sigma: absolute 4 u: 16 u absolute in
        // all (the constant falloff's step at d = sigma is excluded: its weight jumps).
        const R x = rota_ref::norm(v) / R(sigma);
        const bool at_step = rota_ref::abs(x - R(1)) < R(64) * u<T>;
        const T w = d.weight(p);
        c.finite(w, "local_translate::weight", in);
        if (!at_step) c.error("local_translate::weight", "u (absolute)", rota_ref::abs(R(w) - wr.w) / u<T>, 16.0L, in);
        // apply: p + w t: u |p| + |t| (16 u + u).
        const R ascale = rota_ref::norm(pr) + rota_ref::norm(tr);
        const rota::vec3<T> q = d.apply(p);
        c.finite(q, "local_translate::apply", in);
        if (!at_step)
            c.error("local_translate::apply", "u (|p| + |t|)", in_u<T>(max_diff(ref(q), pr + wr.w * tr), ascale), 18.0L,
                    in);
        // jacobian: I + t grad^T; grad = -2 w v / sigma^2 (Gaussian) etc.: 16 u relative to the
        // largest |grad| of the falloff, sqrt(2/e) / sigma (Gaussian; smooth 96 / (25 sqrt 5) /
        // sigma, linear 1 / sigma), times |t|; no NaN where the exact Jacobian is finite.
        const R gmax = R(1.75) / R(sigma);
        const R jexact = R(1) + rota_ref::norm(tr) * gmax;
        if (jexact < R(std::numeric_limits<T>::max()) / 16) {
            const rota::mat3<T> j = d.jacobian(p);
            c.finite(j, "local_translate::jacobian", in);
            const rota_ref::m3<R> jr = rota_ref::identity3<R>() + rota_ref::outer(tr, wr.grad);
            if (!at_step && shape != rota::falloff::linear)
                c.error("local_translate::jacobian", "u (1 + |t| max|grad w|)",
                        rota_ref::max_abs(ref(j) - jr) / jexact / u<T>, 16.0L, in);
        }
        // The fold-free limit: det J > 0 everywhere for |t| below it (checked at this point).
        const rota::local_translate<T> safe = rota::clamp_fold_free(d);
        const auto sin_ = [&] {
            return call("rota::clamp_fold_free", t, sigma) + " (falloff " + lit(int(shape)) + ")";
        };
        c.finite(safe.translation, "clamp_fold_free", sin_);
        // (to the rounding of t's rescaling: 4 eps relative, and subnormal steps of denorm_min)
        c.check(R(rota::detail::length_robust(safe.translation)) <=
                    R(rota::fold_free_limit(safe)) * (R(1) + R(4) * R(eps<T>)) +
                        R(4) * R(std::numeric_limits<T>::denorm_min()),
                "clamp_fold_free: |t| above the limit", sin_);
        if (shape != rota::falloff::constant && jexact < R(std::numeric_limits<T>::max()) / 16) {
            const R det = rota_ref::det(ref(safe.jacobian(p)));
            c.check(det > R(0), "a fold-free local translation has det J <= 0", sin_);
        }
        // local_rotate and local_scale: no NaN from finite input; the identity outside the support.
        const rota::local_rotate<T> lr{center, random_unit_vector<T>(g), to<T>(g.uniform(-3, 3)), sigma, shape};
        const rota::local_scale<T> ls{
            center, {to<T>(g.uniform(0, 2)), to<T>(g.uniform(0, 2)), to<T>(g.uniform(0, 2))}, sigma, shape};
        const auto rin = [&] {
            return "rota::local_rotate<" + std::string(type_name<T>()) + ">{" + lit(lr.center) + ", " + lit(lr.axis) +
                   ", " + lit(lr.angle) + ", " + lit(sigma) + ", rota::falloff(" + lit(int(shape)) + ")}.apply(" +
                   lit(p) + ")";
        };
        c.finite(lr.apply(p), "local_rotate::apply", rin);
        c.finite(ls.apply(p), "local_scale::apply", rin);
        const R vscale = rota_ref::norm(v) + rota_ref::norm(pr);
        // |q - p| = |(R(phi) - I) v| with phi = angle w: the weight's 16 u times |angle| |v|, and the
        // rotation's own ~10 u |v| (axis_angle.hpp's Rodrigues bound), plus u |p|.
        const rota_ref::v3<R> rot_r = cr + rota_ref::rotate(ref(lr.axis), R(lr.angle) * wr.w, v);
        if (!at_step)
            c.error("local_rotate::apply", "u (|p - c| (1 + |angle|) + |p|)",
                    in_u<T>(max_diff(ref(lr.apply(p)), rot_r), vscale * (R(1) + rota_ref::abs(R(lr.angle)))), 32.0L,
                    rin);
        if (jexact * 8 < R(std::numeric_limits<T>::max()) / 16) {
            c.finite(lr.jacobian(p), "local_rotate::jacobian", rin);
            c.finite(ls.jacobian(p), "local_scale::jacobian", rin);
        }
    });
}
const registrar local{"deform.local",
                      "local_translate (weight, apply, jacobian), clamp_fold_free, fold_free_limit, local_rotate, "
                      "local_scale: every falloff, sigma 1e-320 .. 1e300, the centre, near and far",
                      run_local<float>, run_local<double>};

// ---- deformer.hpp ------------------------------------------------------------------------------------------

template <class T>
void run_deformer(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::twist<T> a{{T(0), to<T>(g.uniform(-1, 1))}, rota::deform_axis::z};
        const rota::bend<T> b{to<T>(g.uniform(-0.3, 0.3)), rota::deform_axis::y, rota::deform_axis::z};
        const rota::vec3<T> p = random_vector<T>(g, 1), n = random_unit_vector<T>(g);
        const auto in = [&] { return call("then(twist, bend) at", p, n); };
        const auto ab = rota::then(a, b);
        // chain rule: J = J_b(a(p)) J_a(p), exactly the product rota computes: compare the chain's
        // pieces with the reference's (the deformers' own bounds, 8 + 12 u, plus the product).
        const rota_ref::twist_def<R> ar{R(a.angle.slope), 2};
        const rota_ref::bend_def<R> br{R(b.rate), 1, 2};
        const rota_ref::m3<R> jr =
            rota_ref::mul(rota_ref::jacobian(br, rota_ref::apply(ar, ref(p))), rota_ref::jacobian(ar, ref(p)));
        const auto pj = rota::apply_with_jacobian(ab, p);
        c.error("then / apply_with_jacobian", "u", rota_ref::max_abs(ref(pj.jacobian) - jr) / u<T>, 64.0L, in);
        c.check(pj.point == ab.apply(p) && pj.jacobian == ab.jacobian(p),
                "apply_with_jacobian differs from apply, jacobian", in);
        const auto abc =
            rota::chain(a, b, rota::affine_deformer<T>{rota::translation(rota::vec3<T>{T(1), T(2), T(3)})});
        c.check(abc.apply(p) == ab.apply(p) + rota::vec3<T>{T(1), T(2), T(3)}, "chain with a translation", in);
        // deform_normal: cof(J) n normalised: unit, and perpendicular to J's image of the tangent
        // plane (J t1 . n' = 0 for t1 perpendicular to n): 32 u.
        const rota::vec3<T> nn = rota::deform_normal(ab, p, n);
        c.finite(nn, "deform_normal", in);
        const rota::vec3<T> t1 = rota::any_perpendicular(n);
        const rota_ref::v3<R> jt = rota_ref::mul(jr, ref(t1));
        if (i % 2 == 0)
            c.error("deform_normal", "u (|J t . n'| / |J t|)",
                    rota_ref::abs(rota_ref::dot(jt, ref(nn))) / rota_ref::norm(jt) / u<T>, 32.0L, in);
        // Rank < 2: the zero vector.
        c.check(rota::deform_normal(rota::mat3<T>::diagonal({T(1), T(0), T(0)}), n) == rota::vec3<T>{},
                "deform_normal of a rank-1 Jacobian is not 0", in);
    });
}
const registrar deformer{"deform.deformer", "then, chain, apply_with_jacobian, affine_deformer, deform_normal",
                         run_deformer<float>, run_deformer<double>};

}  // namespace
}  // namespace rota_verify
