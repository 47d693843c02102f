// SPDX-License-Identifier: MIT
// Tests of rota/deform/deformer.hpp: normals by Barr's cofactor rule against the normals of
// deformed mesh faces, affine deformers, chains, and the degenerate parameters and constexpr-ness of
// every deformer (tests/support/deform_cases.hpp has the finite-difference machinery).
#include <rota/rota.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "support/deform_cases.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;
using namespace rota_test::deform_cases;

TEST_CASE("the derivative maxima used in the error bounds") {
    long double m1 = 0, m2 = 0, m3 = 0, n2 = 0, n3 = 0;
    for (long double x = -6; x <= 6; x += 1e-5L) {
        const long double e = std::exp(-x * x);
        m1 = std::fmax(m1, std::fabs(-2 * x * e));
        m2 = std::fmax(m2, std::fabs((4 * x * x - 2) * e));
        m3 = std::fmax(m3, std::fabs((12 * x - 8 * x * x * x) * e));
    }
    for (long double a = 0.05L; a <= 1; a += 0.05L)  // (a - x^2)^3 on x^2 <= a, a = 1 - b^2/sigma^2
        for (long double x = 0; x * x <= a; x += 1e-5L) {
            n2 = std::fmax(n2, std::fabs(-6 * a * a + 36 * a * x * x - 30 * x * x * x * x));
            n3 = std::fmax(n3, std::fabs(72 * a * x - 120 * x * x * x));
        }
    CHECK(m1 <= g1_max + 1e-9L);
    CHECK(m2 <= g2_max);
    CHECK(m3 <= g3_max);
    CHECK(n2 <= s2_max);
    CHECK(n3 <= s3_max);
}

TEST_CASE_TEMPLATE("affine_deformer: J is the linear block; the central difference is exact to rounding", T, float,
                   double) {
    rng g(0xd5);
    fd_stats stats;
    for (int i = 0; i < 1000; ++i) {
        const affine_deformer<T> d{g.mat4_in(T(-1), T(1))};
        check_fd(
            d, g.vec3_in(T(-2), T(2)), vec3<T>{}, [](const vec3<T>&) { return 0.0L; }, stats);
    }
    report<T>("affine", stats);
}

// ---- normals: Barr's rule against the normals of deformed faces ------------------------------------------
//
// A flat rest triangle (a, b, c) with unit normal n and centroid g is deformed vertex by vertex.
// Taylor at g: F(x) = F(g) + J (x - g) + R(x), |R(x)| <= M2 |x - g|^2 / 2 with M2 a bound on the
// second directional derivative over the triangle. The deformed edges are J e_i + E_i with
// |E_i| <= M2 rho^2 + 2 eps_F (rho = max |x - g|), so the angle between the face's normal and
// deform_normal(J(g), n) = cof(J) n / |cof(J) n| is at most
//   asin((|J e1| |E2| + |E1| |J e2| + |E1| |E2|) / |cof(J) (e1 x e2)|),
// i.e. O(h) for a grid of spacing h. The test meshes are flat patches of 24 x 24 squares of side
// 1/48 (two triangles each) in random position and orientation, so the normals take every direction.
namespace {

struct face_stats {
    long double max_angle = 0, max_ratio = 0;
    long faces = 0;
};

template <class D, class M2>
void check_face_normals(const D& d, rng& g, M2 m2_at, face_stats& stats) {
    using T = typename D::value_type;
    constexpr int n = 24;
    const long double spacing = 1.0L / 48;
    const vec3<T> p0 = g.vec3_in(T(-1.5), T(1.5));
    const vec3<T> normal = g.unit_vec3<T>();
    const vec3<long double> nn = to_ld(normal);
    const vec3<long double> e1 = normalize(cross(nn, to_ld(any_perpendicular(normal))));
    const vec3<long double> e2 = cross(nn, e1);
    auto vertex = [&](int i, int j) { return cast<T>(to_ld(p0) + e1 * (spacing * i) + e2 * (spacing * j)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const vec3<T> quad[4] = {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)};
            const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
            for (const auto& tri : tris) {
                const vec3<T> a = quad[tri[0]], b = quad[tri[1]], c = quad[tri[2]];
                const vec3<long double> la = to_ld(a), lb = to_ld(b), lc = to_ld(c);
                const vec3<long double> rest_n = cross(lb - la, lc - la);  // exact normal of the rounded rest face
                const vec3<T> centroid = cast<T>((la + lb + lc) / 3.0L);
                const mat3<T> jac = d.jacobian(centroid);
                const vec3<long double> expected = to_ld(deform_normal(jac, cast<T>(normalize(rest_n))));
                const vec3<long double> fa = to_ld(d.apply(a)), fb = to_ld(d.apply(b)), fc = to_ld(d.apply(c));
                const vec3<long double> face = cross(fb - fa, fc - fa);
                const long double rho =
                    std::fmax(length(la - to_ld(centroid)),
                              std::fmax(length(lb - to_ld(centroid)), length(lc - to_ld(centroid))));
                const long double m2 = std::fmax(m2_at(a), std::fmax(m2_at(b), m2_at(c)));
                const long double scale = norm_ld(a) + norm_ld(d.apply(a)) + 4;
                const long double err_edge = m2 * rho * rho + 4 * gamma<T>(32) * scale;
                const mat3<long double> jl = cast<long double>(jac);
                const long double je1 = length(jl * (lb - la)), je2 = length(jl * (lc - la));
                const long double denom = length(cofactor(jl) * rest_n);
                const long double s = (je1 * err_edge + je2 * err_edge + err_edge * err_edge) / denom;
                // deform_normal itself is rounded: cof(J) n to gamma_6 * 9 max|J|^2, relative to |cof(J) n|.
                const long double cond = max_abs(jac) * max_abs(jac) * length(rest_n) / denom;
                const long double bound = (s >= 1 ? 2 : std::asin(s)) + gamma<T>(16) * (1 + 9 * cond);
                const long double angle = angle_ld(face, expected);
                stats.max_angle = std::fmax(stats.max_angle, angle);
                stats.max_ratio = std::fmax(stats.max_ratio, angle / bound);
                CHECK_MESSAGE(angle <= bound, "face at ", centroid, ": angle ", angle, " > ", bound);
                ++stats.faces;
            }
        }
}

template <class T>
void report_faces(const char* what, const face_stats& s) {
    const std::string label = std::string(what) + (sizeof(T) == 4 ? " <float>: " : " <double>: ");
    MESSAGE(label, s.faces, " faces, max angle = ", static_cast<double>(s.max_angle),
            " rad, max angle/bound = ", static_cast<double>(s.max_ratio));
}

}  // namespace

TEST_CASE_TEMPLATE("normals: deform_normal(J, n) against the normals of deformed faces of fine patches", T, float,
                   double) {
    rng g(0xd6);
    face_stats stw, sta, sbe, spb, str, sro, ssc, sch;
    for (int set = 0; set < 6; ++set) {
        const deform_axis a = axis_of(g.next());
        const vec3<T> o = g.vec3_in(T(-0.5), T(0.5));
        const T k = g.uniform(T(-1.5), T(1.5));
        // Unbounded (the bounds' kinks are covered by the Jacobian tests).
        const twist<T> tw{{T(0.2), k}, a, o};
        // Twist: second derivative along a unit e: k^2 e_s^2 R''(u, v) + 2 k e_s R'(e_u, e_v): k^2 rho + 2|k|.
        check_face_normals(
            tw, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l = cross_section(a, p - o);
                return ld(k) * ld(k) * std::hypot(l.x, l.y) + 2 * std::fabs(ld(k));
            },
            stw);
        const T r1 = g.uniform(T(-0.3), T(0.3));
        const taper<T> ta{{T(1), r1}, a, o};
        check_face_normals(
            ta, g, [&](const vec3<T>&) { return 2 * std::fabs(ld(r1)); }, sta);  // 2 r' e_s (e_u, e_v)
        const T kb = g.uniform(T(-0.3), T(0.3));
        const bend<T> be{kb, a, axis_of(g.next()), o};
        // Bend: |F_yy| = |k| |1 - k z|, |F_yz| = |k|, F_zz = 0: M2 = |k| (|1 - k z| + 1).
        check_face_normals(
            be, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l = bend_local(be.axis, be.toward, p - o);
                return std::fabs(ld(kb)) * (std::fabs(1 - ld(kb) * l.z) + 1);
            },
            sbe);
        const T kp = g.uniform(T(-0.6), T(0.6));
        const pivot_bend<T> pb{{T(0), kp}, a, axis_of(g.next()), o};
        // The lecture's bend, R(k y)(y, z): second derivative along a unit e: k^2 rho R'' + 2 |k| R' (1, 0).
        check_face_normals(
            pb, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l = bend_local(pb.axis, pb.toward, p - o);
                const long double kk = std::fabs(ld(kp));
                return kk * kk * std::hypot(l.y, l.z) + 2 * kk;
            },
            spb);
        const T sigma = g.uniform(T(0.6), T(1.2));
        const local_translate<T> tr{o, g.vec3_in(T(-0.6), T(0.6)), sigma};
        const long double s = ld(sigma);
        check_face_normals(
            tr, g, [&](const vec3<T>&) { return norm_ld(tr.translation) * g2_max / (s * s); }, str);
        const T angle = g.uniform(T(-1.5), T(1.5));
        const local_rotate<T> ro{o, g.unit_vec3<T>(), angle, sigma};
        // [R(phi) v]'' = R'' v + 2 R' e: (|phi'|^2 + |phi''|) |v| + 2 |phi'|.
        const long double q1 = std::fabs(ld(angle)) * g1_max / s, q2 = std::fabs(ld(angle)) * g2_max / (s * s);
        check_face_normals(
            ro, g, [&](const vec3<T>& p) { return (q1 * q1 + q2) * norm_ld(p - o) + 2 * q1; }, sro);
        const local_scale<T> sc{o, g.vec3_in(T(0.5), T(1.5)), sigma};
        const long double m1 = std::fmax(std::fabs(ld(sc.scale.x) - 1),
                                         std::fmax(std::fabs(ld(sc.scale.y) - 1), std::fabs(ld(sc.scale.z) - 1)));
        // ((s - 1) * v w)'' = (s - 1) * (w'' v + 2 w' e).
        check_face_normals(
            sc, g, [&](const vec3<T>& p) { return m1 * (g2_max * norm_ld(p - o) / (s * s) + 2 * g1_max / s); }, ssc);
        // A chain: (F2 o F1)'' = F2''(J1 e, J1 e) + J2 F1''(e, e): M2 <= M2_2 |J1|^2 + |J2| M2_1, with the
        // spectral norms bounded by 3 max|J|.
        const auto ch = then(tw, be);
        check_face_normals(
            ch, g,
            [&](const vec3<T>& p) {
                const vec3<long double> l1 = cross_section(a, p - o);
                const long double m2_1 = ld(k) * ld(k) * std::hypot(l1.x, l1.y) + 2 * std::fabs(ld(k));
                const vec3<long double> l2 = bend_local(be.axis, be.toward, tw.apply(p) - o);
                // + 0.1: |1 - k z| varies across a face's image by |k| x its diameter, << 0.1.
                const long double m2_2 = std::fabs(ld(kb)) * (std::fabs(1 - ld(kb) * l2.z) + 1 + 0.1L);
                const long double j1 = 3 * max_abs(tw.jacobian(p)), j2 = 3 * max_abs(be.jacobian(tw.apply(p)));
                return m2_2 * j1 * j1 + j2 * m2_1;
            },
            sch);
    }
    report_faces<T>("twist", stw);
    report_faces<T>("taper", sta);
    report_faces<T>("bend", sbe);
    report_faces<T>("pivot_bend", spb);
    report_faces<T>("local_translate", str);
    report_faces<T>("local_rotate", sro);
    report_faces<T>("local_scale", ssc);
    report_faces<T>("twist then bend", sch);
}

TEST_CASE_TEMPLATE("a published twist normal uses theta instead of theta' and is wrong away from z = 1; rota is not", T,
                   float, double) {
    // A published Eigen-based twistModelZ computes the normal's z as
    // n_x y theta - n_y x theta + n_z with theta = k z; the right factor is theta' = k (Barr 1984).
    rng g(0xe2);
    const T k = T(0.9);
    const twist<T> tw{{0, k}};
    long double ours_worst = 0, theirs_worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const vec3<T> p{g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1)), g.uniform(T(-2), T(2))};
        const vec3<T> n = g.unit_vec3<T>();
        // The reference: the normal of a small deformed triangle in the tangent plane (side h = 1e-3,
        // so its O(h) error is ~ 1e-3 rad; float rounding adds ~ u / h ~ 1e-4).
        const vec3<long double> e1 = to_ld(any_perpendicular(n)), e2 = cross(to_ld(n), e1);
        const long double h = 1e-3L;
        const vec3<long double> a = to_ld(tw.apply(p)), b = to_ld(tw.apply(cast<T>(to_ld(p) + e1 * h))),
                                c = to_ld(tw.apply(cast<T>(to_ld(p) + e2 * h)));
        const vec3<long double> face = cross(b - a, c - a);
        const long double ours = angle_ld(to_ld(deform_normal(tw.jacobian(p), n)), face);
        const T theta = k * p.z, cs = std::cos(theta), sn = std::sin(theta);
        const vec3<T> theirs{cs * n.x - sn * n.y, sn * n.x + cs * n.y, n.x * p.y * theta - n.y * p.x * theta + n.z};
        const long double wrong = angle_ld(to_ld(theirs), face);
        ours_worst = std::fmax(ours_worst, ours);
        theirs_worst = std::fmax(theirs_worst, wrong);
    }
    CHECK(ours_worst <= 0.01L);  // the triangle's own O(h) error: k^2 rho h + rounding
    // Its z is off by k |z - 1| |y n_x - x n_y|, up to 0.9 * 2.5 * 1.4: errors of a radian.
    CHECK(theirs_worst >= 0.3L);
    MESSAGE("twist normal vs deformed faces: rota's max angle ", static_cast<double>(ours_worst),
            " rad; with theta for theta' up to ", static_cast<double>(theirs_worst), " rad");
}

TEST_CASE_TEMPLATE("deform_normal is cof(J) n: tangents stay tangent, mirrors flip, rank 2 still works", T,
                   ROTA_TEST_SCALARS) {
    rng g(0xd7);
    for (int i = 0; i < 10000; ++i) {
        const mat3<T> j = g.mat3_in(T(-1), T(1));
        const vec3<T> n = g.unit_vec3<T>();
        const vec3<T> t1 = any_perpendicular(n), t2 = cross(n, t1);
        const vec3<T> m = deform_normal(j, n);
        // cof(J) (t1 x t2) = (J t1) x (J t2): the deformed normal is the normal of the deformed tangent plane.
        const vec3<long double> expected = normalize(cross(to_ld(j * t1), to_ld(j * t2)));
        const long double cond =
            max_abs(j) * max_abs(j) / std::fmax(length(cofactor(cast<long double>(j)) * to_ld(n)), 1e-30L);
        CHECK(length(to_ld(m) - expected) <= gamma<T>(16) * (1 + 4 * cond));
        // Against the inverse transpose: the same direction where det J > 0, the opposite where det J < 0.
        const long double det = rota_test::ld(determinant(j));
        if (std::fabs(det) > 0.05L) {
            const vec3<long double> it = normalize(transpose(inverse(cast<long double>(j))) * to_ld(n));
            CHECK(length(to_ld(m) - (det > 0 ? it : -it)) <= gamma<T>(16) * (1 + 4 * cond));
        }
    }
    // A mirror x -> -x: cof(diag(-1, 1, 1)) = diag(1, -1, -1) = -J^-T. The face winding is unchanged, so
    // the cofactor normal is the one recomputed from the mirrored faces; the inverse transpose is its opposite.
    const mat3<T> mirror = mat3<T>::diagonal({-1, 1, 1});
    CHECK(deform_normal(mirror, vec3<T>{1, 0, 0}) == vec3<T>{1, 0, 0});
    CHECK(deform_normal(mirror, vec3<T>{0, 1, 0}) == vec3<T>{0, -1, 0});
    // Rank 2 (det J = 0, a flattening along z): the normal of a plane z = const survives.
    const mat3<T> flat = mat3<T>::diagonal({2, 3, 0});
    CHECK(deform_normal(flat, vec3<T>{0, 0, 1}) == vec3<T>{0, 0, 1});
    CHECK(deform_normal(flat, vec3<T>{1, 0, 0}) == vec3<T>{});  // that plane collapses onto a line
    // Rank 1 and 0: no normal at all.
    CHECK(deform_normal(mat3<T>::diagonal({1, 0, 0}), vec3<T>{1, 2, 3}) == vec3<T>{});
    CHECK(deform_normal(mat3<T>::zero(), vec3<T>{1, 0, 0}) == vec3<T>{});
    // NaN propagates.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    CHECK(!is_finite(deform_normal(mat3<T>::diagonal({nan, 1, 1}), vec3<T>{0, 0, 1})));
    // The convenience overload evaluates J at p.
    const twist<T> tw{{0, 1}};
    CHECK(deform_normal(tw, vec3<T>{1, 2, 3}, vec3<T>{0, 0, 1}) ==
          deform_normal(tw.jacobian(vec3<T>{1, 2, 3}), vec3<T>{0, 0, 1}));
}

// ---- chains -------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("chains equal sequential application, and their Jacobians the product", T, ROTA_TEST_SCALARS) {
    rng g(0xdc);
    for (int i = 0; i < 2000; ++i) {
        const twist<T> tw{{0, g.uniform(T(-1), T(1))}, axis_of(g.next()), g.vec3_in(T(-1), T(1))};
        const taper<T> ta{{1, g.uniform(T(-0.2), T(0.2))}, axis_of(g.next())};
        const bend<T> be{g.uniform(T(-0.3), T(0.3)), axis_of(g.next()), axis_of(g.next())};
        const local_translate<T> tr = gaussian_translate(g.vec3_in(T(-1), T(1)), g.vec3_in(T(-1), T(1)), T(1));
        const vec3<T> p = g.vec3_in(T(-2), T(2));
        const auto c2 = then(tw, be);
        CHECK(c2.apply(p) == be.apply(tw.apply(p)));
        // The chain rule as the chain computes it, bit for bit unless contracted. Then tw.apply(p) may
        // round differently (a few u |p|), moving bend's angle and so its Jacobian's entries by a few u
        // (1 + |p|), times |J_tw| <= 1 + |p|, plus the product's gamma_3: k = 64, scale = (1 + |p|)^2.
        const long double jacobian_bound = 64 * rota_test::u<T> * (1 + ld(length(p))) * (1 + ld(length(p)));
        if (!rota_test::same_unless_contracted(c2.jacobian(p), be.jacobian(tw.apply(p)) * tw.jacobian(p),
                                               jacobian_bound)) {
            CHECK(c2.jacobian(p) == be.jacobian(tw.apply(p)) * tw.jacobian(p));  // the first failing case only
            break;
        }
        const auto c4 = chain(tw, ta, be, tr);
        const vec3<T> p1 = tw.apply(p), p2 = ta.apply(p1), p3 = be.apply(p2);
        CHECK(c4.apply(p) == tr.apply(p3));
        const mat3<T> j = tr.jacobian(p3) * (be.jacobian(p2) * (ta.jacobian(p1) * tw.jacobian(p)));
        const auto both = apply_with_jacobian(c4, p);
        CHECK(both.point == c4.apply(p));
        // The product is associated differently inside the chain: equal up to the rounding of 3x3 products.
        CHECK(approx_equal(both.jacobian, j, T(gamma<T>(12) * 4 * (1 + max_abs(j)) * (1 + max_abs(j)))));
        CHECK(approx_equal(c4.jacobian(p), j, T(gamma<T>(12) * 4 * (1 + max_abs(j)) * (1 + max_abs(j)))));
        // Normals through a chain: cof(J2 J1) = cof(J2) cof(J1), normalised once or at every step alike.
        const vec3<T> n = g.unit_vec3<T>();
        const vec3<T> stepwise = deform_normal(
            tr.jacobian(p3),
            deform_normal(be.jacobian(p2), deform_normal(ta.jacobian(p1), deform_normal(tw.jacobian(p), n))));
        // Each normalize(cof(J_i) x) is off by ~gamma_8 cond(J_i)^2 in direction, and the later steps amplify
        // an error by at most their condition numbers: gamma_8 * sum of products of cond(J_i)^2.
        auto cond2 = [](const mat3<T>& m) {
            const mat3<long double> c = cofactor(cast<long double>(m));
            return frobenius_norm(c) * frobenius_norm(inverse(c));
        };
        const long double k1 = cond2(tw.jacobian(p)), k2 = cond2(ta.jacobian(p1)), k3 = cond2(be.jacobian(p2)),
                          k4 = cond2(tr.jacobian(p3));
        const long double amplification = k4 * (1 + k3 * (1 + k2 * (1 + k1)));
        CHECK(approx_equal(deform_normal(both.jacobian, n), stepwise, T(gamma<T>(8) * 2 * amplification)));
        CHECK(chain(tw).apply(p) == tw.apply(p));
    }
}

// ---- degenerate parameters ----------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("degenerate parameters have their documented results", T, ROTA_TEST_SCALARS) {
    rng g(0xe0);
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (int i = 0; i < 500; ++i) {
        const vec3<T> p = g.vec3_in(T(-3), T(3)), o = g.vec3_in(T(-1), T(1));
        const deform_axis a = axis_of(g.next());
        const std::size_t s = static_cast<std::size_t>(a);
        // Rate 0 / constant profiles: exactly the identity.
        CHECK(twist<T>{{0, 0}, a, o, T(-1), T(1)}.apply(p) == p);
        CHECK(taper<T>{{1, 0}, a, o, T(-1), T(1)}.apply(p) == p);
        CHECK(twist<T>{}.jacobian(p) == mat3<T>::identity());
        CHECK(taper<T>{}.jacobian(p) == mat3<T>::identity());
        // lo > hi: swapped.
        const T k = g.uniform(T(-1), T(1));
        CHECK(twist<T>{{0, k}, a, o, T(1), T(-1)}.apply(p) == twist<T>{{0, k}, a, o, T(-1), T(1)}.apply(p));
        CHECK(bend<T>{k, a, a, o, T(1), T(-1)}.apply(p) == bend<T>{k, a, a, o, T(-1), T(1)}.apply(p));
        CHECK(taper<T>{{1, k}, a, o, T(1), T(-1)}.jacobian(p) == taper<T>{{1, k}, a, o, T(-1), T(1)}.jacobian(p));
        // Zero-length bounds: frozen at the value at lo everywhere -> a rigid rotation about the axis.
        const T at = g.uniform(T(-1), T(1));
        const twist<T> frozen{{T(0.5), k}, a, o, at, at};
        const mat3<T> jf = frozen.jacobian(p);
        CHECK(std::fabs(ld(determinant(jf)) - 1) <= gamma<T>(8));
        CHECK(jf == frozen.jacobian(p + vec3<T>{T(0.25), T(-0.5), T(1)}));  // the same everywhere
        const bend<T> frozen_bend{k, a, a, o, at, at};
        CHECK(frozen_bend.jacobian(p) == frozen_bend.jacobian(p + vec3<T>{T(0.5), T(0.5), T(0.5)}));
        CHECK(std::fabs(ld(determinant(frozen_bend.jacobian(p))) - 1) <= gamma<T>(8));
        // Zero taper scale: the cross-section collapses onto the axis; no normal there.
        const taper<T> collapse{{0, 0}, a, o};
        const vec3<T> q = collapse.apply(p);
        CHECK(q[s] == p[s]);
        CHECK(std::fabs(ld(q[(s + 1) % 3]) - ld(o[(s + 1) % 3])) <= 2 * rota_test::eps<T> * (norm_ld(p) + norm_ld(o)));
        CHECK(deform_normal(collapse.jacobian(p), g.unit_vec3<T>()) == vec3<T>{});
        // Negative scale: a mirror through the axis, which is a half turn: det J = r^2 > 0.
        const taper<T> flip{{-1, 0}, a, o};
        CHECK(std::fabs(ld(determinant(flip.jacobian(p))) - 1) <= gamma<T>(2));
        // NaN parameters and points: NaN results.
        CHECK(!is_finite(twist<T>{{0, nan}, a, o}.apply(p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o, nan, T(1)}.apply(p)));
        CHECK(!is_finite(taper<T>{{1, k}, a, o, T(-1), nan}.apply(p)));
        CHECK(!is_finite(bend<T>{nan, a, a, o}.apply(p)));
        CHECK(!is_finite(bend<T>{k, a, a, o, nan, nan}.apply(p)));
        CHECK(!is_finite(bend<T>{k, a, a, {nan, 0, 0}}.apply(p)));
        CHECK(!is_finite(inverse(bend<T>{T(0.5), a, a, o, nan, T(1)}).apply(p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o}.apply(vec3<T>{nan, 0, 0} + p)));
        CHECK(!is_finite(twist<T>{{0, k}, a, o}.jacobian(vec3<T>{nan, nan, nan})));
        CHECK(!is_finite(bend<T>{k, a, a, o}.jacobian(vec3<T>{nan, nan, nan})));
        // An infinite point gives a non-finite result, not a crash.
        CHECK(!is_finite(bend<T>{T(0.5), a, a, o}.apply(vec3<T>{inf, inf, inf})));
    }
    // Local deformers: sigma <= 0 is the identity; +inf a rigid motion; NaN is NaN; a zero axis is the identity.
    const vec3<T> p{T(0.3), T(-0.2), T(0.5)}, c{T(0.1), T(0.1), T(0.1)}, t{1, 2, 3};
    for (falloff f : {falloff::gaussian, falloff::smooth, falloff::linear, falloff::constant}) {
        for (T sigma : {T(0), T(-1), -inf}) {
            const local_translate<T> d{c, t, sigma, f};
            CHECK(d.apply(p) == p);
            CHECK(d.jacobian(p) == mat3<T>::identity());
            CHECK(d.weight(p) == T(0));
            CHECK(local_rotate<T>{c, {0, 0, 1}, T(1), sigma, f}.apply(p) == p);
            CHECK(local_scale<T>{c, {2, 2, 2}, sigma, f}.apply(p) == p);
        }
        const local_translate<T> rigid{c, t, inf, f};
        CHECK(rigid.apply(p) == p + t);
        CHECK(rigid.jacobian(p) == mat3<T>::identity());
        CHECK(!is_finite(local_translate<T>{c, t, nan, f}.apply(p)));
        CHECK(!is_finite(local_translate<T>{c, t, nan, f}.jacobian(p)));
        CHECK(!is_finite(local_translate<T>{c, t, T(1), f}.apply(vec3<T>{nan, 0, 0})));
        CHECK(std::isnan(local_translate<T>{c, t, T(1), f}.weight(vec3<T>{nan, 0, 0})));
        CHECK(local_rotate<T>{c, {0, 0, 0}, T(1), T(1), f}.apply(p) == p);
        CHECK(local_rotate<T>{c, {0, 0, 0}, T(1), T(1), f}.jacobian(p) == mat3<T>::identity());
    }
    // The falloffs at and beyond the radius, and the cone tip.
    CHECK(local_translate<T>{{}, t, T(1), falloff::smooth}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::constant}.weight(vec3<T>{1, 0, 0}) == T(0));
    CHECK(local_translate<T>{{}, t, T(1), falloff::constant}.weight(vec3<T>{T(0.999), 0, 0}) == T(1));
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.jacobian(vec3<T>{}) == mat3<T>::identity());
    CHECK(local_translate<T>{{}, t, T(1), falloff::linear}.weight(vec3<T>{}) == T(1));
    CHECK(local_translate<T>{{}, t, T(2), falloff::linear}.weight(vec3<T>{1, 0, 0}) == T(0.5));
    // An axis value outside x, y, z acts as z.
    const twist<T> bad_axis{{0, 1}, static_cast<deform_axis>(7)};
    CHECK(bad_axis.apply(p) == twist<T>{{0, 1}, deform_axis::z}.apply(p));
    // The rate helpers: an empty or unbounded range carries no rate; ramp over an empty range is constant.
    CHECK(rate_from_total(T(1), T(2), T(2)) == T(0));
    CHECK(rate_from_total(T(1), -inf, inf) == T(0));
    CHECK(rate_from_total(T(1), T(3), T(1)) == T(0.5));
    CHECK(ramp(T(1), T(5), T(1), T(7)).slope == T(0));
    CHECK(ramp(T(1), T(5), T(1), T(7))(T(10)) == T(5));
    CHECK(std::isnan(ramp(-inf, T(0), T(1), T(1)).at_origin));
}

TEST_CASE("constexpr where C++17 allows") {
    constexpr linear_profile<double> r = ramp(0.0, 1.0, 2.0, 3.0);
    static_assert(r(1.0) == 2.0);
    static_assert(r.derivative(5.0) == 1.0);
    static_assert(rate_from_total(3.0, -1.0, 2.0) == 1.0);
    static_assert(total_from_rate(1.0, -1.0, 2.0) == 3.0);
    constexpr affine_deformer<double> a{mat4<double>::diagonal({2, 2, 2, 1})};
    constexpr auto aa = then(a, a);
    static_assert(aa.apply(vec3<double>{1, 2, 3}) == vec3<double>{4, 8, 12});
    static_assert(aa.jacobian(vec3<double>{}) == mat3<double>::diagonal({4, 4, 4}));
    static_assert(chain(a, a, a).apply(vec3<double>{1, 0, 0}) == vec3<double>{8, 0, 0});
    static_assert(std::is_trivially_copyable_v<twist<float>> && std::is_trivially_copyable_v<bend<double>> &&
                  std::is_trivially_copyable_v<local_translate<float>>);
    static_assert(std::is_aggregate_v<bend_inverse<double>> && std::is_aggregate_v<local_rotate<float>>);
    CHECK(true);
}
