// SPDX-License-Identifier: MIT
// Tests of rota/transform/fit.hpp against independent references: umeyama against Eigen::umeyama run
// in long double on the same (rounded) points; align_vectors against Davenport's q-method (the
// dominant eigenvector of the 4x4 K matrix, Eigen's SelfAdjointEigenSolver in long double), against
// exactly rotated data, scipy's "rotates b to a" convention, an exact primary pair whose twist is
// checked by brute force, mirrored data (never a reflection), degenerate sets and bad input.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/transform/fit.hpp>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::asserts_during;
using rota_test::ld;
using rota_test::rng;
using rota_test::rotation_angle_between;

namespace {
using vld = vec3<long double>;
using qld = quat<long double>;
using mat3ld = Eigen::Matrix<long double, 3, 3>;
using mat4ld = Eigen::Matrix<long double, 4, 4>;

// The singular values of a long double matrix (Eigen's JacobiSVD), largest first, the last signed by
// the determinant.
vld signed_singular_values(const mat3ld& m) {
    const Eigen::JacobiSVD<mat3ld> svd(m);
    const auto s = svd.singularValues();
    return {s(0), s(1), m.determinant() < 0 ? -s(2) : s(2)};
}

// Davenport's q-method for max sum w a . R(q) b with rota's Hamilton, active R(q): the objective is
// q^T K q with K = [[S - sigma I, z], [z^T, sigma]], B = sum w a b^T, S = B + B^T, sigma = trace B,
// z = sum w b x a (derived in rota's convention; Davenport 1968, Markley 1988 for the JPL form).
template <class T>
qld davenport(const std::vector<vec3<T>>& a, const std::vector<vec3<T>>& b, const std::vector<T>& w) {
    mat3ld bm = mat3ld::Zero();
    Eigen::Matrix<long double, 3, 1> z = Eigen::Matrix<long double, 3, 1>::Zero();
    for (std::size_t i = 0; i < a.size(); ++i) {
        const vld ai = cast<long double>(a[i]), bi = cast<long double>(b[i]);
        const long double wi = w.empty() ? 1 : ld(w[i]);
        Eigen::Matrix<long double, 3, 1> ae(ai.x, ai.y, ai.z), be(bi.x, bi.y, bi.z);
        bm += wi * ae * be.transpose();
        const vld c = cross(bi, ai);
        z += wi * Eigen::Matrix<long double, 3, 1>(c.x, c.y, c.z);
    }
    mat4ld k = mat4ld::Zero();
    const long double sigma = bm.trace();
    k.block<3, 3>(0, 0) = bm + bm.transpose() - sigma * mat3ld::Identity();
    k.block<3, 1>(0, 3) = z;
    k.block<1, 3>(3, 0) = z.transpose();
    k(3, 3) = sigma;
    const Eigen::SelfAdjointEigenSolver<mat4ld> solver(k);
    const auto v = solver.eigenvectors().col(3);  // the largest eigenvalue comes last
    return normalize(qld{v(0), v(1), v(2), v(3)});
}

template <class T>
mat3ld covariance_of(const std::vector<vec3<T>>& a, const std::vector<vec3<T>>& b, const std::vector<T>& w) {
    mat3ld bm = mat3ld::Zero();
    for (std::size_t i = 0; i < a.size(); ++i) {
        const vld ai = cast<long double>(a[i]), bi = cast<long double>(b[i]);
        const long double wi = w.empty() ? 1 : ld(w[i]);
        bm += wi * Eigen::Matrix<long double, 3, 1>(ai.x, ai.y, ai.z) *
              Eigen::Matrix<long double, 3, 1>(bi.x, bi.y, bi.z).transpose();
    }
    return bm;
}

// sum w |a - R b|^2 in long double.
template <class T>
long double loss(const std::vector<vec3<T>>& a, const std::vector<vec3<T>>& b, const std::vector<T>& w, const qld& r) {
    long double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (w.empty() ? 1 : ld(w[i])) *
             length_squared(cast<long double>(a[i]) - rotate(normalize(r), cast<long double>(b[i])));
    return s;
}
}  // namespace

TEST_CASE_TEMPLATE("align_vectors: exactly rotated sets, scipy's convention (R maps b onto a)", T, float, double) {
    rng g(0xf101);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 2000; ++i) {
        const qld r = normalize(cast<long double>(g.unit_quat<T>()));
        const auto n = static_cast<std::size_t>(2 + i % 20);
        std::vector<vec3<T>> a(n), b(n);
        for (std::size_t k = 0; k < n; ++k) {
            b[k] = g.vec3_in(T(-1), T(1));
            a[k] = cast<T>(rotate(r, cast<long double>(b[k])));
        }
        // a rounded: H off by ~u |a||b| per pair, so the rotation within ~(n + 8) u s1 / (s2 + s3)
        // (rounding of the sum) plus 2 u / (s2 + s3) s1 (a's own rounding) and polar's 16u.
        const vld s = signed_singular_values(covariance_of(a, b, std::vector<T>{}));
        const long double bound = 6 * (ld(n) + 10) * u * s.x / (s.y + s.z) + 16 * u;
        const checked<rigid_fit<T>> fit = align_vectors_checked(a.data(), b.data(), static_cast<const T*>(nullptr), n);
        CHECK_MESSAGE(rotation_angle_between(fit.value.rotation, r) <= bound, "n ", n, " s ", s.x, " ", s.y, " ", s.z,
                      " degenerate ", fit.degenerate);
        CHECK(fit.value.scale == 1);
        CHECK(fit.value.translation == vec3<T>{});
        CHECK(ld(fit.value.rms) <= 16 * u * std::sqrt(ld(n)));
        if (s.y + s.z > 1e-3L * s.x) CHECK_FALSE(fit.degenerate);
    }
    // scipy: align_vectors([[0, 1, 0], [-1, 0, 0]], [[1, 0, 0], [0, 1, 0]]) is the quarter turn about +z.
    const vec3<T> a[2] = {{0, 1, 0}, {-1, 0, 0}}, b[2] = {{1, 0, 0}, {0, 1, 0}};
    CHECK(rotation_angle_between(align_vectors(a, b, static_cast<const T*>(nullptr), 2), rotation_z(half_pi<T>)) <=
          16 * u);
}

TEST_CASE_TEMPLATE("align_vectors: noisy weighted sets against Davenport's q-method in long double; 2000 sets", T,
                   float, double) {
    rng g(0xf102);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        const qld r = normalize(cast<long double>(g.unit_quat<T>()));
        const auto n = static_cast<std::size_t>(3 + i % 40);
        std::vector<vec3<T>> a(n), b(n);
        std::vector<T> w(n);
        const bool mirrored = i % 10 == 0;  // some sets with a reflection in them: never returned
        for (std::size_t k = 0; k < n; ++k) {
            b[k] = g.vec3_in(T(-2), T(2));
            vld target = rotate(r, cast<long double>(b[k]));
            if (mirrored) target.x = -target.x;
            a[k] = cast<T>(target + cast<long double>(g.vec3_in(T(-0.3), T(0.3))));
            w[k] = g.uniform(T(0), T(3));
        }
        const qld ref = davenport(a, b, w);
        const vld s = signed_singular_values(covariance_of(a, b, w));
        if (!(s.y + s.z > 1e-2L * s.x)) continue;  // ill-conditioned: checked through the loss below
        // The rounding of H (n + 2 products and sums per element, weighted: (n + 8) u sum w |a||b|),
        // through the polar factor's condition 2 / (s2 + s3) (R.-C. Li, "New perturbation bounds for
        // the unitary polar factor", SIAM J. Matrix Anal. Appl. 16(1), 1995), plus polar's 16 u.
        long double scale = 0;
        for (std::size_t k = 0; k < n; ++k)
            scale += ld(w[k]) * length(cast<long double>(a[k])) * length(cast<long double>(b[k]));
        const long double bound = 2 * 3 * (ld(n) + 8) * u * scale / (s.y + s.z) + 16 * u;
        const checked<rigid_fit<T>> fit = align_vectors_checked(a.data(), b.data(), w.data(), n);
        const long double err = rotation_angle_between(fit.value.rotation, ref);
        worst = std::fmax(worst, err / bound);
        CHECK(err <= bound);
        CHECK(std::fabs(ld(length(cast<long double>(fit.value.rotation))) - 1) <= 4 * u);
        // The weighted RMSD, recomputed in long double.
        long double total = 0;
        for (const T wk : w) total += ld(wk);
        const long double rms = std::sqrt(loss(a, b, w, cast<long double>(fit.value.rotation)) / total);
        CHECK(std::fabs(ld(fit.value.rms) - rms) <= 8 * (ld(n) + 4) * u * (rms + 1));
    }
    MESSAGE("align_vectors vs Davenport: worst error / bound = " << double(worst));
}

TEST_CASE_TEMPLATE("align_vectors: an infinite weight aligns its pair exactly; the twist minimises the rest", T, float,
                   double) {
    rng g(0xf103);
    const long double u = rota_test::unit_roundoff<T>;
    const T inf = std::numeric_limits<T>::infinity();
    for (int i = 0; i < 500; ++i) {
        const auto n = static_cast<std::size_t>(4 + i % 8);
        std::vector<vec3<T>> a(n), b(n);
        std::vector<T> w(n, T(1));
        for (std::size_t k = 0; k < n; ++k) {
            a[k] = g.vec3_in(T(-1), T(1));
            b[k] = g.vec3_in(T(-1), T(1));
        }
        const std::size_t p = std::size_t(i) % n;
        w[p] = inf;
        const checked<rigid_fit<T>> fit = align_vectors_checked(a.data(), b.data(), w.data(), n);
        const qld r = cast<long double>(fit.value.rotation);
        // The primary pair: rotation_between's accuracy (a few ulps), then a twist about a_p (exact
        // on a_p up to its rounding): within 16u of a_p's direction.
        const vld mapped = normalize(rotate(normalize(r), cast<long double>(b[p])));
        CHECK(length(mapped - normalize(cast<long double>(a[p]))) <= 16 * u);
        // The twist that minimises the rest, in closed form: the loss sum w |a - R b|^2 is affine in R,
        // and R(phi) = twist(phi) R0 is affine in (cos phi, sin phi) (Rodrigues), so
        // L(phi) = c0 + c1 cos phi + c2 sin phi, whose minimum is c0 - hypot(c1, c2); three
        // evaluations in long double give c0, c1, c2, and a fourth at the minimiser checks the model.
        const vld ap = normalize(cast<long double>(a[p]));
        std::vector<T> w_rest = w;
        w_rest[p] = 0;
        const auto twisted = [&](long double phi) {
            return qld::from_parts(ap * std::sin(phi / 2), std::cos(phi / 2)) * normalize(r);
        };
        const long double half_turn = 3.14159265358979323846264338327950288L;
        const long double l0 = loss(a, b, w_rest, twisted(0)), l90 = loss(a, b, w_rest, twisted(half_turn / 2)),
                          l180 = loss(a, b, w_rest, twisted(half_turn));
        const long double c0 = (l0 + l180) / 2, c1 = (l0 - l180) / 2, c2 = l90 - c0;
        const long double brute = c0 - std::hypot(c1, c2);
        const long double u_ld = std::numeric_limits<long double>::epsilon() / 2;
        CHECK(std::fabs(loss(a, b, w_rest, twisted(std::atan2(-c2, -c1))) - brute) <=
              64 * (ld(n) + 8) * u_ld * (l0 + l90 + l180));
        // The loss is quadratic in the twist error: the result is within the rounding (relative
        // (n + 8) u) of the minimum.
        CHECK(loss(a, b, w_rest, r) <= brute * (1 + 64 * (ld(n) + 8) * u) + 64 * u);
        CHECK_FALSE(fit.degenerate);
    }
    // Only the primary: the minimal rotation, flagged (no twist is defined).
    const vec3<T> a1[1] = {{0, 0, 2}}, b1[1] = {{1, 0, 0}};
    const T w1[1] = {inf};
    const checked<rigid_fit<T>> only = align_vectors_checked(a1, b1, w1, 1);
    CHECK(only.degenerate);
    CHECK(rotation_angle_between(only.value.rotation, rotation_between(b1[0], a1[0])) <= 16 * u);
    // Two infinite weights: no answer.
    const vec3<T> a2[2] = {{0, 0, 1}, {0, 1, 0}}, b2[2] = {{1, 0, 0}, {0, 1, 0}};
    const T w2[2] = {inf, inf};
    CHECK(all_nan(align_vectors(a2, b2, w2, 2)));
}

TEST_CASE_TEMPLATE("align_vectors: degenerate sets (one pair, parallel vectors, no weight) and bad input", T, float,
                   double) {
    const long double u = rota_test::unit_roundoff<T>;
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    // One pair: the minimal rotation, as scipy gives for a single vector, flagged.
    const checked<rigid_fit<T>> one = align_vectors_checked(&y, &x, static_cast<const T*>(nullptr), 1);
    CHECK(one.degenerate);
    CHECK(rotation_angle_between(one.value.rotation, rotation_between(x, y)) <= 16 * u);
    // Parallel vectors (rank 1): the same.
    const vec3<T> a[3] = {y, y * T(2), -y}, b[3] = {x, x * T(3), -x};
    const checked<rigid_fit<T>> parallel = align_vectors_checked(a, b, static_cast<const T*>(nullptr), 3);
    CHECK(parallel.degenerate);
    CHECK(rotation_angle_between(parallel.value.rotation, rotation_between(x, y)) <= 16 * u);
    // Two independent pairs: unique.
    const vec3<T> a2[2] = {y, z}, b2[2] = {x, y};
    CHECK_FALSE(align_vectors_checked(a2, b2, static_cast<const T*>(nullptr), 2).degenerate);
    // No data: the identity, flagged.
    const T zero_w[2] = {0, 0};
    const checked<rigid_fit<T>> none = align_vectors_checked(a2, b2, zero_w, 2);
    CHECK(none.degenerate);
    CHECK(none.value.rotation == quat<T>{});
    CHECK(none.value.rms == 0);
    CHECK(align_vectors_checked(a2, b2, zero_w, 0).degenerate);
    // Bad input.
    const T negative[2] = {1, -1}, with_nan[2] = {1, rota_test::nan_v<T>()};
    CHECK(all_nan(align_vectors(a2, b2, negative, 2)));
    CHECK(all_nan(align_vectors(a2, b2, with_nan, 2)));
    const vec3<T> bad[2] = {y, {rota_test::nan_v<T>(), 0, 0}};
    CHECK(all_nan(align_vectors(bad, b2, static_cast<const T*>(nullptr), 2)));
    quat<T> r;
    CHECK(asserts_during([&] {
              r = align_vectors(static_cast<const vec3<T>*>(nullptr), b2, static_cast<const T*>(nullptr), 2);
          }) == 1);
    CHECK(all_nan(r));
}

TEST_CASE_TEMPLATE("umeyama: Eigen::umeyama in long double on the same points; rigid and similarity; 2000 sets", T,
                   float, double) {
    rng g(0xf104);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_r = 0, worst_t = 0, worst_c = 0;
    for (int i = 0; i < 2000; ++i) {
        const bool with_scale = i % 2 == 0;
        const auto n = static_cast<std::size_t>(3 + i % 60);
        const qld r = normalize(cast<long double>(g.unit_quat<T>()));
        const long double c = with_scale ? g.uniform(0.2L, 5.0L) : 1;
        const vld t = cast<long double>(g.vec3_in(T(-10), T(10)));
        const vld center = cast<long double>(g.vec3_in(T(-5), T(5)));
        std::vector<vec3<T>> src(n), dst(n);
        Eigen::Matrix<long double, 3, Eigen::Dynamic> es(3, n), ed(3, n);
        for (std::size_t k = 0; k < n; ++k) {
            src[k] = cast<T>(center + cast<long double>(g.vec3_in(T(-1), T(1))));
            const vld y =
                c * rotate(r, cast<long double>(src[k])) + t + cast<long double>(g.vec3_in(T(-0.05), T(0.05)));
            dst[k] = cast<T>(y);
            const vld sl = cast<long double>(src[k]), dl = cast<long double>(dst[k]);
            es.col(Eigen::Index(k)) << sl.x, sl.y, sl.z;
            ed.col(Eigen::Index(k)) << dl.x, dl.y, dl.z;
        }
        const mat4ld e = Eigen::umeyama(es, ed, with_scale);
        const mat3ld linear = e.block<3, 3>(0, 0);
        const long double ce = with_scale ? std::cbrt(linear.determinant()) : 1.0L;
        const mat3ld re = linear / ce;
        const Eigen::Quaternion<long double> qe(re);
        const qld ref{qe.x(), qe.y(), qe.z(), qe.w()};
        const vld te{e(0, 3), e(1, 3), e(2, 3)};
        // Error estimate: the centred covariance is a sum of n outer products, within (n + 6) u M per
        // element, M = mean |x_i - mean x| |y_i - mean y| (the means' own rounding shifts every point
        // alike and cancels from it); the rotation moves by 2 * 3 (n + 6) u M / (s2 + s3) (Li 1995) plus
        // polar's 16 u.
        mat3ld sigma = mat3ld::Zero();
        Eigen::Matrix<long double, 3, 1> ms = es.rowwise().mean(), md = ed.rowwise().mean();
        long double m = 0, mean_src = ms.norm(), mean_dst = md.norm();
        for (std::size_t k = 0; k < n; ++k) {
            const auto xs = es.col(Eigen::Index(k)) - ms, ys = ed.col(Eigen::Index(k)) - md;
            sigma += ys * xs.transpose() / ld(n);
            m += xs.norm() * ys.norm() / ld(n);
        }
        const vld s = signed_singular_values(sigma);
        const long double rotation_bound = 6 * (ld(n) + 6) * u * m / (s.y + s.z) + 16 * u;
        const checked<rigid_fit<T>> fit = umeyama_checked(src.data(), dst.data(), n, with_scale);
        const long double er = rotation_angle_between(fit.value.rotation, ref);
        worst_r = std::fmax(worst_r, er / rotation_bound);
        CHECK(er <= rotation_bound);
        // The scale c = trace(R^T Sigma) / var is stationary in R (first order): the rounding of the
        // trace and of the variance, (n + 8) u relative each, scaled by M / trace and 1.
        const long double scale_bound = with_scale ? ce * 2 * (ld(n) + 8) * u * (1 + 3 * m / (s.x + s.y + s.z)) : 0;
        const long double ec = std::fabs(ld(fit.value.scale) - ce);
        if (with_scale) worst_c = std::fmax(worst_c, ec / scale_bound);
        CHECK(ec <= scale_bound);
        // t = mean dst - c R mean src: the means within n u |mean|, and R and c's errors times |mean src|.
        const long double translation_bound =
            (ld(n) + 4) * u * (mean_dst + ce * mean_src) + ce * mean_src * (rotation_bound + scale_bound / ce) + 8 * u;
        const long double et = rota_test::max_error(fit.value.translation, te);
        worst_t = std::fmax(worst_t, et / translation_bound);
        CHECK(et <= translation_bound);
        // rms, recomputed in long double from rota's own transform.
        long double sum = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const vld y = ld(fit.value.scale) *
                              rotate(normalize(cast<long double>(fit.value.rotation)), cast<long double>(src[k])) +
                          cast<long double>(fit.value.translation);
            sum += length_squared(cast<long double>(dst[k]) - y);
        }
        CHECK(std::fabs(ld(fit.value.rms) - std::sqrt(sum / ld(n))) <=
              8 * (ld(n) + 8) * u * (mean_dst + ce * mean_src + 1));
        CHECK_FALSE(fit.degenerate);
    }
    MESSAGE("umeyama vs Eigen: worst error / bound: rotation " << double(worst_r) << ", translation " << double(worst_t)
                                                               << ", scale " << double(worst_c));
}

TEST_CASE_TEMPLATE("umeyama: mirrored sets give rotations; degenerate and bad input", T, float, double) {
    const long double u = rota_test::unit_roundoff<T>;
    // A mirrored copy (x -> -x): the best proper rotation, as Eigen's (Umeyama's S correction).
    rng g(0xf105);
    std::vector<vec3<T>> src(30), dst(30);
    Eigen::Matrix<long double, 3, Eigen::Dynamic> es(3, 30), ed(3, 30);
    for (std::size_t k = 0; k < 30; ++k) {
        src[k] = g.vec3_in(T(-1), T(1));
        dst[k] = {-src[k].x, src[k].y, src[k].z};
        es.col(Eigen::Index(k)) << ld(src[k].x), ld(src[k].y), ld(src[k].z);
        ed.col(Eigen::Index(k)) << ld(dst[k].x), ld(dst[k].y), ld(dst[k].z);
    }
    const rigid_fit<T> fit = umeyama(src.data(), dst.data(), 30);
    CHECK(determinant(to_mat3(fit.rotation)) > T(0));
    const mat4ld e = Eigen::umeyama(es, ed, false);
    const Eigen::Quaternion<long double> qe(mat3ld(e.block<3, 3>(0, 0)));
    CHECK(rotation_angle_between(fit.rotation, qld{qe.x(), qe.y(), qe.z(), qe.w()}) <= 1e3L * u);
    // n = 0: the identity; n = 1: the translation; collinear points: flagged.
    const checked<rigid_fit<T>> none = umeyama_checked(src.data(), dst.data(), 0, true);
    CHECK(none.degenerate);
    CHECK(none.value.rotation == quat<T>{});
    CHECK(none.value.scale == 1);
    const checked<rigid_fit<T>> one = umeyama_checked(src.data(), dst.data(), 1, true);
    CHECK(one.degenerate);
    CHECK(one.value.rotation == quat<T>{});
    CHECK(one.value.scale == 1);
    CHECK(rota_test::max_error(one.value.translation, dst[0] - src[0]) <= 4 * u);
    const vec3<T> line_src[3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, line_dst[3] = {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}};
    const checked<rigid_fit<T>> line = umeyama_checked(line_src, line_dst, 3);
    CHECK(line.degenerate);
    CHECK(rotation_angle_between(line.value.rotation, rotation_z(half_pi<T>)) <= 64 * u);
    CHECK(ld(line.value.rms) <= 64 * u);
    // Bad input.
    const vec3<T> bad[3] = {{0, 0, 0}, {rota_test::nan_v<T>(), 0, 0}, {2, 0, 0}};
    const checked<rigid_fit<T>> nan_fit = umeyama_checked(bad, line_dst, 3, true);
    CHECK(all_nan(nan_fit.value.rotation));
    CHECK(all_nan(nan_fit.value.translation));
    CHECK(std::isnan(nan_fit.value.scale));
    CHECK(std::isnan(nan_fit.value.rms));
    CHECK_FALSE(nan_fit.degenerate);
    rigid_fit<T> r;
    CHECK(asserts_during([&] { r = umeyama(static_cast<const vec3<T>*>(nullptr), line_dst, 3); }) == 1);
    CHECK(all_nan(r.rotation));
}
