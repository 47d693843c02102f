// SPDX-License-Identifier: MIT
// tests/verify/families_interpolate.cpp: rota/interpolate (rotation.hpp, rigid.hpp, spline.hpp) and
// batch.hpp against the reference's lerp / nlerp / slerp (rota_ref's rotations.hpp: Shoemake 1985,
// the sin((1 - t) W) / sin W form) over random pairs, nearby (1e-12 .. 1e-3 rad), nearly opposite
// and nearly perpendicular (q1 . q2 ~ 0) quaternions, t in [0, 1] and beyond, and random splines.
#include <rota/batch.hpp>
#include <vector>

#include "harness.hpp"

namespace rota_verify {
namespace {

// A pair of unit quaternions of one of the slerp families.
template <class T>
void random_pair(rng& g, std::uint64_t i, rota::quat<T>& a, rota::quat<T>& b, const char*& kind) {
    a = random_unit_quat<T>(g);
    const rota::vec3<T> axis = random_unit_vector<T>(g);
    switch (i % 6) {
        case 0:
            kind = "nearby";
            b = a * quat_of(axis, small_angle<T>(g, 1e-12, 1e-3));
            break;
        case 1:
            kind = "nearly opposite (same rotation)";
            b = -(a * quat_of(axis, small_angle<T>(g, 1e-12, 1e-3)));
            break;
        case 2:
            kind = "nearly 180 degrees apart (q1 . q2 ~ 0)";
            b = a * quat_of(axis, R(g.sign()) * (rota_ref::pi<R>() + R(g.sign() * g.log_uniform(1e-12, 1e-3))));
            break;
        case 3:
            kind = "q1 . q2 ~ 0 exactly";
            b = a * quat_of(axis, rota_ref::pi<R>());
            break;
        default:
            kind = "random";
            b = random_unit_quat<T>(g);
    }
}

template <class T>
T random_t(rng& g, std::uint64_t i) {
    switch ((i / 6) % 6) {
        case 0:
            return to<T>(g.uniform(-2, 3));  // extrapolation too
        case 1:
            return g.coin() ? T(0) : T(1);
        case 2:
            return to<T>(g.sign() * g.log_uniform(1e-12, 1e-3) + (g.coin() ? 0.0 : 1.0));
        default:
            return to<T>(g.uniform(0, 1));
    }
}

// ---- nlerp, slerp, slerp_fast, slerp_no_flip -------------------------------------------------------------

// The rounding bound of the arc a -> b as given at t by the libm formula (detail::slerp_arc, the path
// of slerp_no_flip and of slerp for t outside [0, 1]), per component: the weights g1, g2 (for
// a . b < 0 they exceed 1, up to 1 / sin W) with the kernel's 18 u each, plus u; the angle's
// rounding (W = 2 atan2(|a - b|, |a + b|) within ~4 u), which moves the result by 4 u |g1' a + g2' b|
// (g' = d g / d W: up to 1 / sin^2 W near b = -a, the conditioning of the arc itself); and the
// rounding of the sines' arguments (libm's sin(x) is within 1 ulp of sin of the rounded x, whose
// absolute error u |x| becomes u |x cos x| / |sin W| in the weights; sin W enters both):
// 2 u W (|cos W| (|g1| + |g2|) + |t cos tW| + |(1 - t) cos (1 - t)W|) / sin W.
template <class T>
R arc_bound(const rota_ref::q4<R>& ar, const rota_ref::q4<R>& br, R t) {
    const R plus = rota_ref::norm(ar + br);
    const R wn = R(2) * rota_ref::atan2(rota_ref::norm(ar - br), plus);
    const R sn = rota_ref::sin(wn), cn = rota_ref::cos(wn), t1 = R(1) - t;
    R g1 = t1, g2 = t, d1 = 0, d2 = 0, args = 0;
    if (wn > R(0) && sn > R(0)) {
        g1 = rota_ref::sin(t1 * wn) / sn, g2 = rota_ref::sin(t * wn) / sn;
        d1 = (t1 * rota_ref::cos(t1 * wn) * sn - rota_ref::sin(t1 * wn) * cn) / (sn * sn);
        d2 = (t * rota_ref::cos(t * wn) * sn - rota_ref::sin(t * wn) * cn) / (sn * sn);
        args = wn *
               (rota_ref::abs(cn) * (rota_ref::abs(g1) + rota_ref::abs(g2)) + rota_ref::abs(t * rota_ref::cos(t * wn)) +
                rota_ref::abs(t1 * rota_ref::cos(t1 * wn))) /
               sn;
    }
    return (R(18) * (rota_ref::abs(g1) + rota_ref::abs(g2)) + R(1) + R(4) * max_abs(d1 * ar + d2 * br) + R(2) * args) *
           R(u<T>);
}

template <class T>
void run_slerp(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        rota::quat<T> a, b;
        const char* kind = "";
        random_pair(g, i, a, b, kind);
        const T t = random_t<T>(g, i);
        const auto in = [&] { return std::string(kind) + ": " + call("rota::slerp", a, b, t); };
        const rota_ref::q4<R> ar = ref(a), br = ref(b);
        // Where q1 . q2 is within its rounding (gamma_4) of 0 the two arcs are equally short and
        // either side is right: compare with the side rota's rounded dot product chose.
        const R d_exact = rota_ref::dot(ar, br);
        const bool ambiguous = rota_ref::abs(d_exact) <= R(5) * R(u<T>);
        const rota_ref::q4<R> chosen = ambiguous && rota::dot(a, b) < T(0) ? -br : (ambiguous ? br : br);
        const rota_ref::q4<R> exact =
            ambiguous ? rota_ref::slerp_no_flip(ar, rota::detail::dot4(a, b) < T(0) ? -br : br, R(t))
                      : rota_ref::slerp(ar, br, R(t));
        (void)chosen;
        const rota::quat<T> s = rota::slerp(a, b, t);
        c.finite(s, "slerp", in);
        // The docs' bound per component (docs/interpolation.md, "Accuracy"): 18 u (|f1 a_i| + |f2 b_i|) + u,
        // f1, f2 the exact weights; and the angle between the rotations, quoted as <= 2.7e-7 rad
        // (float) and 1e-15 rad (double) for t in [0, 1].
        const rota_ref::q4<R> b2 =
            ambiguous ? (rota::detail::dot4(a, b) < T(0) ? -br : br) : rota_ref::short_side(ar, br);
        const R chord = rota_ref::norm(ar - b2), sum = rota_ref::norm(ar + b2);
        const R w = R(2) * rota_ref::atan2(chord, sum);
        const R sw = rota_ref::sin(w);
        R f1 = R(1) - R(t), f2 = R(t);
        if (w > R(0)) f1 = rota_ref::sin((R(1) - R(t)) * w) / sw, f2 = rota_ref::sin(R(t) * w) / sw;
        R worst = 0;
        const R ai[4] = {ar.x, ar.y, ar.z, ar.w}, bi[4] = {b2.x, b2.y, b2.z, b2.w},
                ei[4] = {exact.x, exact.y, exact.z, exact.w};
        const R si[4] = {R(s.x), R(s.y), R(s.z), R(s.w)};
        for (int k = 0; k < 4; ++k) {
            const R scale = R(18) * (rota_ref::abs(f1 * ai[k]) + rota_ref::abs(f2 * bi[k])) + R(1);
            worst = rota_ref::max(worst, rota_ref::abs(si[k] - ei[k]) / (scale * R(u<T>)));
        }
        if (t >= T(0) && t <= T(1))
            c.error("slerp", "of 18 u (|f1 a_i| + |f2 b_i|) + u", worst, 1.0L, in);
        else  // the libm arc (extrapolation)
            c.error("slerp", "of the arc's rounding bound (t outside [0, 1])",
                    max_diff(ref(s), exact) / arc_bound<T>(ar, b2, R(t)), 1.0L, in);
        // The angle between the rotations: twice the part of the error perpendicular to the exact
        // unit result, so at most 2 (18 u (|f1| + |f2|) + 2 u) <= 55 u for t in [0, 1] (|f1| + |f2|
        // <= sqrt 2 there); the docs quote the measured maximum (docs/accuracy.md).
        const R angle = rotation_angle_between(s, exact);
        if (t >= T(0) && t <= T(1)) c.error("slerp", "rad (t in [0, 1])", angle, R(55) * R(u<T>), in);
        if (t == T(0)) c.check(s == a, "slerp(q1, q2, 0) != q1 exactly", in);
        if (t == T(1)) c.check(s == b || s == -b, "slerp(q1, q2, 1) != +-q2 exactly", in);
        // batch::slerp gives slerp's results (within slerp's bound: its kernel may contract or use
        // Horner's rule; the same per-component bound).
        rota::quat<T> out;
        rota::batch::slerp(&a, &b, &t, &out, 1);
        // (where q1 . q2 is at rounding level the batch kernel's own dot product picks the side)
        const R bangle = ambiguous ? rota_ref::min(rotation_angle_between(out, rota_ref::slerp_no_flip(ar, br, R(t))),
                                                   rotation_angle_between(out, rota_ref::slerp_no_flip(ar, -br, R(t))))
                                   : rotation_angle_between(out, exact);
        if (t >= T(0) && t <= T(1)) c.error("batch::slerp", "rad (t in [0, 1])", bangle, R(55) * R(u<T>), in);

        // slerp_fast: t clamped; the header's 5e-7 (float) / 2e-15 (double) per component.
        const T tc = t < T(0) ? T(0) : (t > T(1) ? T(1) : t);
        const rota::quat<T> f = rota::slerp_fast(a, b, t);
        const auto fin = [&] { return std::string(kind) + ": " + call("rota::slerp_fast", a, b, t); };
        c.finite(f, "slerp_fast", fin);
        const rota_ref::q4<R> fast_exact =
            ambiguous ? rota_ref::slerp_no_flip(ar, rota::detail::dot4(a, b) < T(0) ? -br : br, R(tc))
                      : rota_ref::slerp(ar, br, R(tc));
        c.error("slerp_fast", "per component", max_diff(ref(f), fast_exact), std::is_same_v<T, float> ? 5e-7L : 2e-15L,
                fin);

        // nlerp: normalize((1 - t) q1 + t q2'), any t: the lerp's gamma_3 (|1 - t| + |t|) and
        // normalize's 5 u, relative to the lerp's length.
        const rota_ref::q4<R> l = rota_ref::lerp(ar, b2, R(t));
        const R ln = rota_ref::norm(l);
        const auto nin = [&] { return std::string(kind) + ": " + call("rota::nlerp", a, b, t); };
        const rota::quat<T> n = rota::nlerp(a, b, t);
        c.finite(n, "nlerp", nin);
        if (ln > R(1e-3) && !ambiguous)
            c.error("nlerp", "u (per component)", max_diff(ref(n), rota_ref::nlerp(ar, br, R(t))) / u<T>,
                    R(5) + R(3.5) * (rota_ref::abs(R(1) - R(t)) + rota_ref::abs(R(t))) / ln, nin);

        // slerp_no_flip: the arc from q1 to q2 as given. Where q2 = -q1 to within rounding the arc
        // is not unique (the reference has none): only unit length is checked there.
        const rota::quat<T> nf = rota::slerp_no_flip(a, b, t);
        const auto fin2 = [&] { return std::string(kind) + ": " + call("rota::slerp_no_flip", a, b, t); };
        c.finite(nf, "slerp_no_flip", fin2);
        // The arc as given, to its rounding bound (arc_bound).
        const R plus = rota_ref::norm(ar + br);
        const R bound = arc_bound<T>(ar, br, R(t));
        if (plus > R(1e-3)) {
            const rota_ref::q4<R> e2 = rota_ref::slerp_no_flip(ar, br, R(t));
            c.error("slerp_no_flip", "of the arc's rounding bound (per component)", max_diff(ref(nf), e2) / bound, 1.0L,
                    fin2);
        }
        // Unit to the same rounding (where q2 = -q1 to rounding the z-axis arc of slerp_arc is
        // exact: cos and sin, 8 u).
        if (plus > R(2) * R(eps<T>))
            c.error("slerp_no_flip", "of the bound above (| |q| - 1 |)", unit_error(nf) / (R(2) * bound), 1.0L, fin2);
        else
            c.error("slerp_no_flip", "u (| |q| - 1 |, q2 = -q1)", unit_error(nf) / u<T>, 8.0L, fin2);
    });
}
const registrar slerp{"interpolate.slerp",
                      "slerp, batch::slerp, slerp_fast, nlerp, slerp_no_flip: random, nearby, nearly opposite, nearly "
                      "perpendicular pairs; t in [0, 1], at the ends, near them and in [-2, 3]",
                      run_slerp<float>, run_slerp<double>};

// ---- squad, squad_control, mean -------------------------------------------------------------------------

template <class T>
void run_squad(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        rota::quat<T> k[4];
        k[0] = random_unit_quat<T>(g);
        for (int j = 1; j < 4; ++j) {
            k[j] = k[j - 1] * quat_of(random_unit_vector<T>(g), R(g.uniform(0, 3.0)));
            if (g.coin()) k[j] = -k[j];
        }
        const T t = to<T>(g.uniform(-0.5, 1.5));
        const rota::quat<T> s1 = rota::squad_control(k[0], k[1], k[2]), s2 = rota::squad_control(k[1], k[2], k[3]);
        const auto in = [&] { return call("rota::squad_control", k[0], k[1], k[2]); };
        c.finite(s1, "squad_control", in);
        c.error("squad_control", "u (| |s| - 1 |)", unit_error(s1) / u<T>, 16.0L, in);
        c.check(rota::dot(s1, k[1]) >= T(0), "squad_control: not on q's side", in);
        // Shoemake's s = q exp(-(log(q^-1 n) + log(q^-1 p)) / 4) in R: log's 16 u phi per component
        // (phi <= pi / 2), twice, exp's (6 + 3 |v|) u and the product's gamma_4: 32 u.
        const rota_ref::q4<R> q = ref(k[1]);
        rota_ref::q4<R> p = ref(k[0]), n = ref(k[2]);
        if (rota_ref::dot(q, p) < R(0)) p = -p;
        if (rota_ref::dot(q, n) < R(0)) n = -n;
        const rota_ref::q4<R> qi = rota_ref::conjugate(q);
        const rota_ref::v3<R> tangent = rota_ref::vec(rota_ref::log(qi * n)) + rota_ref::vec(rota_ref::log(qi * p));
        const rota_ref::q4<R> control = q * rota_ref::exp(rota_ref::make_quat(R(-0.25) * tangent, R(0)));
        c.error("squad_control", "u (per component)", max_diff(ref(s1), control) / u<T>, 32.0L, in);
        // squad: exactly q1 at t = 0, +-q2 at t = 1; unit; the formula's value (three slerp_no_flip of
        // the docs' 18 u each, the inner ones carried through the outer with weights <= 1.5: 72 u).
        const auto sin_ = [&] { return call("rota::squad", k[1], k[2], s1, s2, t); };
        const rota::quat<T> sq = rota::squad(k[1], k[2], s1, s2, t);
        c.finite(sq, "squad", sin_);
        c.check(rota::squad(k[1], k[2], s1, s2, T(0)) == k[1], "squad(t = 0) != q1", sin_);
        const rota::quat<T> end = rota::squad(k[1], k[2], s1, s2, T(1));
        c.check(end == k[2] || end == -k[2], "squad(t = 1) != +-q2", sin_);
        if (t >= T(0) && t <= T(1)) {
            const bool flip = rota_ref::dot(ref(k[1]), ref(k[2])) < R(0);
            const rota_ref::q4<R> bq = flip ? -ref(k[2]) : ref(k[2]), sb = flip ? -ref(s2) : ref(s2);
            const rota_ref::q4<R> e =
                rota_ref::slerp_no_flip(rota_ref::slerp_no_flip(ref(k[1]), bq, R(t)),
                                        rota_ref::slerp_no_flip(ref(s1), sb, R(t)), R(2) * R(t) * (R(1) - R(t)));
            c.error("squad", "u (per component)", max_diff(ref(sq), e) / u<T>, 72.0L, sin_);
        }
        // mean: unit, canonical, invariant to the inputs' signs (bit for bit); the mean of two equal
        // weights is the midpoint slerp(q1, q2, 1/2) (the chordal mean of two rotations), to
        // 32 u / (q1 . q2) (the eigenvector's eps |M| / gap, gap = 2 |q1 . q2|).
        const rota::quat<T> m = rota::mean(k, 4);
        const auto min_ = [&] { return call("rota::mean of", k[0], k[1], k[2], k[3]); };
        c.error("mean", "u (| |m| - 1 |)", unit_error(m) / u<T>, 8.0L, min_);
        c.check(m.w >= T(0), "mean: not canonical", min_);
        rota::quat<T> flipped[4] = {-k[0], k[1], -k[2], k[3]};
        c.check(rota::mean(flipped, 4) == m, "mean: depends on the inputs' signs", min_);
        const rota::quat<T> m2 = rota::mean(k, 2);
        const R d = rota_ref::abs(rota_ref::dot(ref(k[0]), ref(k[1])));
        if (d > R(1e-3))
            c.error("mean", "u / |q1 . q2| (rad, two keys)",
                    rotation_angle_between(m2, rota_ref::slerp(ref(k[0]), ref(k[1]), R(0.5))) * d / u<T>, 32.0L, min_);
        (void)i;
    });
}
const registrar squad{"interpolate.squad", "squad_control, squad, mean", run_squad<float>, run_squad<double>};

// ---- interpolate_rigid, interpolate_affine ------------------------------------------------------------------

template <class T>
void run_rigid(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::quat<T> q1 = random_unit_quat<T>(g), q2 = random_unit_quat<T>(g);
        const rota::vec3<T> p1 = random_vector<T>(g, 10), p2 = random_vector<T>(g, 10);
        const T t = random_t<T>(g, i);
        const rota::rigid_pose<T> r = rota::interpolate_rigid(p1, q1, p2, q2, t);
        const auto in = [&] { return call("rota::interpolate_rigid", p1, q1, p2, q2, t); };
        // (lerp, slerp), to their rounding: with FMA contraction the same expression inlined twice
        // need not round the same way (lerp's gamma_3 (|1 - t| |p1| + |t| |p2|), slerp's 55 u rad).
        const R lscale = rota_ref::abs(R(1) - R(t)) * max_abs(ref(p1)) + rota_ref::abs(R(t)) * max_abs(ref(p2));
        c.error("interpolate_rigid (position)", "u (|1-t| |p1| + |t| |p2|)",
                max_diff(ref(r.position), ref(p1) + R(t) * (ref(p2) - ref(p1))) / lscale / u<T>, 3.5L, in);
        if (t >= T(0) && t <= T(1))
            c.error("interpolate_rigid (orientation)", "u (rad vs slerp)",
                    rotation_angle_between(r.orientation, ref(rota::slerp(q1, q2, t))) / u<T>, 110.0L, in);
        // interpolate_affine: exact ends; a rotation and a scale interpolate as slerp and lerp (TRS
        // inputs without shear give trs(lerp t, slerp q, lerp s)): to_mat3's 8 u plus slerp's error,
        // times the scale: 32 u (|s| + |t|).
        const rota::vec3<T> s1{to<T>(g.uniform(0.5, 2)), to<T>(g.uniform(0.5, 2)), to<T>(g.uniform(0.5, 2))};
        const rota::vec3<T> s2{to<T>(g.uniform(0.5, 2)), to<T>(g.uniform(0.5, 2)), to<T>(g.uniform(0.5, 2))};
        const rota::mat4<T> m1 = rota::trs(p1, q1, s1), m2 = rota::trs(p2, q1 * rota::quat<T>{}, s2);
        const rota::mat4<T> mi = rota::interpolate_affine(m1, m2, t);
        const auto ain = [&] { return call("rota::interpolate_affine", m1, m2, t); };
        c.finite(mi, "interpolate_affine", ain);
        if (t == T(0)) c.check(mi == m1, "interpolate_affine(t = 0) != M1", ain);
        if (t == T(1)) c.check(mi == m2, "interpolate_affine(t = 1) != M2", ain);
        // Same rotation: M(t) = trs(lerp(p), q1, lerp(s)).
        const rota::mat4<T> expect = rota::trs(rota::lerp(p1, p2, t), q1, rota::lerp(s1, s2, t));
        const R scale = R(4) + rota_ref::norm(ref(p1)) + rota_ref::norm(ref(p2)) + R(4) * rota_ref::abs(R(t));
        c.error("interpolate_affine", "u (|s| + |t|), same rotation",
                rota_ref::max_abs(ref(mi) - ref(expect)) / scale / u<T>, 64.0L * (1 + rota_ref::abs(R(t))), ain);
    });
}
const registrar rigid{"interpolate.rigid", "interpolate_rigid, interpolate_affine", run_rigid<float>,
                      run_rigid<double>};

// ---- rotation_spline -----------------------------------------------------------------------------------------

template <class T>
void run_spline(context& c) {
    std::uint64_t not_c2 = 0;
    std::string first_not_c2;
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        // The random splines: 2 .. 11 keys, gaps 0.01 .. 10, steps up to 3.1 rad.
        const std::size_t n = 2 + g.below(10);
        std::vector<T> times(n);
        std::vector<rota::quat<T>> keys(n);
        times[0] = to<T>(g.uniform(-5, 5));
        keys[0] = random_unit_quat<T>(g);
        for (std::size_t j = 1; j < n; ++j) {
            times[j] = times[j - 1] + to<T>(g.log_uniform(0.01, 10));
            keys[j] = keys[j - 1] * quat_of(random_unit_vector<T>(g), R(g.uniform(0, 3.1)));
        }
        const rota::rotation_spline<T> s(times.data(), keys.data(), n);
        const auto in = [&] {
            std::string text = "rotation_spline<" + std::string(type_name<T>()) + "> times {";
            for (std::size_t j = 0; j < n; ++j) text += (j ? ", " : "") + lit(times[j]);
            text += "}, keys {";
            for (std::size_t j = 0; j < n; ++j) text += (j ? ", " : "") + lit(keys[j]);
            return text + "}";
        };
        c.check(s.valid(), "rotation_spline: not valid for valid keys and times", in);
        // How many random splines have no C2 solution (is_c2() false), and the first of them.
        if (!s.is_c2() && not_c2++ == 0) first_not_c2 = in();
        // Keys: exactly +-q_i at t_i (normalised: 8 u).
        for (std::size_t j = 0; j < n; ++j) {
            const rota::quat<T> q = s(times[j]);
            c.error("rotation_spline", "u (rad, at the keys)", rotation_angle_between(q, ref(keys[j])) / u<T>, 8.0L,
                    in);
        }
        // No NaN anywhere between, at and beyond the keys; unit.
        for (int k = 0; k < 8; ++k) {
            const T t = to<T>(g.uniform(double(times[0]) - 1, double(times[n - 1]) + 1));
            const rota::quat<T> q = s(t);
            c.finite(q, "rotation_spline::operator()", in);
            c.finite(s.angular_velocity(t), "rotation_spline::angular_velocity", in);
            c.finite(s.angular_acceleration(t), "rotation_spline::angular_acceleration", in);
            c.error("rotation_spline", "u (| |q| - 1 |)", unit_error(q) / u<T>, 16.0L, in);
        }
        // C1 and C2 at the interior knots: the velocity and acceleration one ulp before t_i (the
        // previous segment, at its end) and at t_i (the next one, at its start). Their difference is
        // the jump plus the motion over that ulp, |alpha| dt and |jerk| dt (the jerk estimated from
        // the acceleration over a thousandth of the shortest gap). The jump itself comes from the
        // solve's stopping rule (rates to 4 eps scale, scale = max |theta_i| / D_i) and from the
        // cubics' rounding at the segment's end, where theta' = 3 c3 D^2 + 2 c2 D + c1 cancels terms of
        // size up to 12 scale + 13 W (W = max |w_i|) with ~5 roundings each, followed by J_r and
        // rotate (15 u W): (64 scale + 96 W) u for the velocity; theta'' = 6 c3 D + 2 c2 cancels
        // (18 scale + 18 W) / D, plus the rate term N (quadratic: 16 u theta_max W^2):
        // (128 scale + 128 W) u / D_min + 16 u theta_max W^2 for the acceleration.
        R scale = 0, theta_max = 0, wmax = 0;
        T dmin = times[1] - times[0];
        for (std::size_t j = 0; j + 1 < n; ++j) {
            const R th = rota_ref::norm(rota_ref::quat_rotvec(rota_ref::conjugate(ref(keys[j])) * ref(keys[j + 1])));
            scale = rota_ref::max(scale, th / R(times[j + 1] - times[j]));
            theta_max = rota_ref::max(theta_max, th);
            dmin = std::min(dmin, times[j + 1] - times[j]);
        }
        for (std::size_t j = 0; j < n; ++j)
            wmax = rota_ref::max(wmax, rota_ref::norm(ref(s.angular_velocity(times[j]))));
        const R vbound = (R(64) * scale + R(96) * wmax) * R(u<T>);
        const R abound =
            (R(128) * scale + R(128) * wmax) * R(u<T>) / R(dmin) + R(16) * R(u<T>) * theta_max * wmax * wmax;
        for (std::size_t j = 1; j + 1 < n; ++j) {
            const T before = std::nextafter(times[j], times[j - 1]);
            const R dt = R(times[j]) - R(before);
            const T h = dmin / T(1000);
            const rota_ref::v3<R> a0 = ref(s.angular_acceleration(before)), a1 = ref(s.angular_acceleration(times[j]));
            const R jerk = rota_ref::max(rota_ref::norm(a0 - ref(s.angular_acceleration(before - h))),
                                         rota_ref::norm(ref(s.angular_acceleration(times[j] + h)) - a1)) /
                           R(h);
            const R alpha = rota_ref::max(rota_ref::norm(a0), rota_ref::norm(a1));
            const R dv = max_diff(ref(s.angular_velocity(before)), ref(s.angular_velocity(times[j])));
            const R da = max_diff(a0, a1);
            c.error("rotation_spline C1", "of its rounding bound + 2 |alpha| dt (velocity jump)",
                    dv / (vbound + R(2) * alpha * dt + R(1e-300)), 1.0L, in);
            if (s.is_c2())
                c.error("rotation_spline C2", "of its rounding bound + 2 |jerk| dt (acceleration jump)",
                        da / (abound + R(2) * jerk * dt + R(1e-300)), 1.0L, in);
        }
    });
    c.tally("rotation_spline::is_c2() false", "splines", R(not_c2), first_not_c2);
}
const registrar spline{
    "interpolate.spline",
    "rotation_spline: keys, no NaN, unit, C1 and C2 at the knots (2 .. 11 keys, gaps 0.01 .. 10, steps "
    "<= 3.1 rad)",
    run_spline<float>, run_spline<double>};

// ---- batch::polar ----------------------------------------------------------------------------------------------

template <class T>
void run_batch_polar(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        rota::mat3<T> m[9];
        for (std::size_t k = 0; k < 9; ++k)
            m[k] =
                random_matrix<T>(g, static_cast<matrix_kind>((i + k) % static_cast<std::uint64_t>(matrix_kind::count)));
        for (auto& x : m)
            if (!rota::is_finite(x * T(2))) x = x * T(0.25);  // polar's range
        rota::polar_result<T> out[9];
        rota::batch::polar(m, out, 9);
        for (std::size_t k = 0; k < 9; ++k) {
            const auto in = [&] { return call("rota::batch::polar of", m[k]); };
            // The same factors as polar() within polar's bounds (b = 64: either path).
            const rota::polar_result<T> p = rota::polar(m[k]);
            const R nm = rota_ref::frobenius(ref(m[k]));
            c.error("batch::polar", "u (|R^T R - I|)", orthogonality_error(out[k].rotation) / u<T>, 64.0L, in);
            if (nm > R(0))
                c.error("batch::polar", "u |M| (backward)",
                        in_u<T>(rota_ref::frobenius(ref(m[k]) - R(out[k].sign) * rota_ref::mul(ref(out[k].rotation),
                                                                                               ref(out[k].stretch))),
                                nm),
                        64.0L, in);
            c.check(out[k].sign == p.sign || rota_ref::abs(rota_ref::det(ref(m[k]))) < R(64) * R(u<T>) * nm * nm * nm,
                    "batch::polar's sign differs from polar's", in);
        }
    });
}
const registrar batch_polar{"batch.polar", "batch::polar against polar over 10 matrix kinds", run_batch_polar<float>,
                            run_batch_polar<double>};

}  // namespace
}  // namespace rota_verify
