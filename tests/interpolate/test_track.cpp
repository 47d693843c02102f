// SPDX-License-Identifier: MIT
// Tests of rota/interpolate/track.hpp against glTF's own interpolation formulas, written here from the
// glTF 2.0 specification's appendix C in long double (STEP, LINEAR with glTF's reference slerp,
// CUBICSPLINE's Hermite with normalised quaternions), for scalar, vec3 and quaternion tracks with
// uneven times, t at and between keys and outside the range (held); Catmull-Rom tangents against
// closed forms (the central difference, exact derivatives of quadratics, a constant angular velocity
// giving 1/2 w q exactly); Kochanek-Bartels tangents against the published formulas; hemisphere
// alignment; degenerate and bad input.
#include <cmath>
#include <cstddef>
#include <limits>
#include <rota/interpolate/track.hpp>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::all_nan;
using rota_test::ld;
using rota_test::max_error;
using rota_test::rng;

namespace {
// The vector tangents are constexpr: (5 - 0) / (3 - 0) at the middle key.
constexpr double cx_times[3] = {0, 1, 3}, cx_values[3] = {0, 1, 5};
static_assert(kochanek_bartels_tangents(cx_times, cx_values, 3, 1).in > 1.666 &&
              kochanek_bartels_tangents(cx_times, cx_values, 3, 1).in < 1.667);

using vld = vec3<long double>;
using qld = quat<long double>;

template <class T>
std::vector<T> random_times(rng& g, std::size_t n) {
    std::vector<T> times(n);
    T t = g.uniform(T(-2), T(2));
    for (std::size_t k = 0; k < n; ++k) {
        times[k] = t;
        t += g.uniform(T(0.05), T(1.5));  // uneven
    }
    return times;
}

// glTF 2.0, appendix C: the key index and the interpolation factor for time t, with the ends held.
struct where {
    std::size_t k;
    long double s, td;
    int end;  // -1 before the first key, +1 after the last, 0 inside
};
template <class T>
where locate(const std::vector<T>& times, long double t) {
    const std::size_t n = times.size();
    if (t <= ld(times[0])) return {0, 0, 0, -1};
    if (t >= ld(times[n - 1])) return {n - 1, 0, 0, 1};
    std::size_t k = 0;
    while (ld(times[k + 1]) <= t) ++k;
    const long double td = ld(times[k + 1]) - ld(times[k]);
    return {k, (t - ld(times[k])) / td, td, 0};
}

// glTF's reference slerp (appendix C): the short way, nlerp above a dot of 0.9995 -- in long double
// the acos form is accurate enough everywhere the test uses it.
qld gltf_slerp(qld a, qld b, long double t) {
    long double d = dot(a, b);
    if (d < 0) {
        d = -d;
        b = -b;
    }
    if (d > 1 - 1e-15L) return normalize(a * (1 - t) + b * t);
    const long double theta = std::acos(d), s = std::sin(theta);
    return a * (std::sin((1 - t) * theta) / s) + b * (std::sin(t * theta) / s);
}

// The Hermite segment of appendix C in long double: v_k, b_k, a_{k+1}, v_{k+1}.
template <class V>
V hermite(const V& v0, const V& b0, const V& a1, const V& v1, long double s, long double td) {
    const long double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * v0 + (td * (s3 - 2 * s2 + s)) * b0 + (-2 * s3 + 3 * s2) * v1 + (td * (s3 - s2)) * a1;
}
}  // namespace

TEST_CASE_TEMPLATE("sample: glTF's STEP, LINEAR and CUBICSPLINE formulas for vec3 and scalar tracks; held ends", T,
                   float, double) {
    rng g(0x7a01);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst = 0;
    for (int i = 0; i < 200; ++i) {
        const std::size_t n = 2 + std::size_t(i % 9);
        const std::vector<T> times = random_times<T>(g, n);
        std::vector<vec3<T>> keys(n), cubic(3 * n);
        std::vector<T> scalar_keys(n);
        for (std::size_t k = 0; k < n; ++k) {
            keys[k] = g.vec3_in(T(-5), T(5));
            scalar_keys[k] = g.uniform(T(-5), T(5));
        }
        for (auto& v : cubic) v = g.vec3_in(T(-5), T(5));
        const track<vec3<T>> step{times.data(), keys.data(), n, track_interpolation::step};
        const track<vec3<T>> linear{times.data(), keys.data(), n, track_interpolation::linear};
        const track<vec3<T>> spline{times.data(), cubic.data(), n, track_interpolation::cubic_spline};
        const track<T> scalar{times.data(), scalar_keys.data(), n, track_interpolation::linear};
        for (int j = 0; j < 50; ++j) {
            T t = g.uniform(times[0] - T(1), times[n - 1] + T(1));
            if (j < 5) t = times[std::size_t(j) % n];  // exactly at keys
            const where w = locate(times, ld(t));
            const vld k0 = cast<long double>(keys[w.k]);
            // STEP: the key at or before t, exactly.
            CHECK(sample(step, t) == keys[w.k]);
            // LINEAR: (1 - s) v_k + s v_{k+1}: s within 3u, two products and a sum: 4u |v| + 3u |dv|.
            const vld lin = w.end ? k0 : k0 + w.s * (cast<long double>(keys[w.k + 1]) - k0);
            const long double lin_bound = w.end ? 0 : 8 * u * (length(k0) + length(cast<long double>(keys[w.k + 1])));
            CHECK(max_error(sample(linear, t), lin) <= lin_bound);
            const long double sl =
                w.end ? ld(scalar_keys[w.k]) : (1 - w.s) * ld(scalar_keys[w.k]) + w.s * ld(scalar_keys[w.k + 1]);
            CHECK(std::fabs(ld(sample(scalar, t)) - sl) <= (w.end ? 0 : 8 * u * 10));
            // CUBICSPLINE: the four terms (basis values within 8u each, s within 3u, t_d within u).
            const vld ref =
                w.end
                    ? cast<long double>(cubic[3 * w.k + 1])
                    : hermite(cast<long double>(cubic[3 * w.k + 1]), cast<long double>(cubic[3 * w.k + 2]),
                              cast<long double>(cubic[3 * w.k + 3]), cast<long double>(cubic[3 * w.k + 4]), w.s, w.td);
            const long double terms = w.end ? 0
                                            : length(cast<long double>(cubic[3 * w.k + 1])) +
                                                  w.td * length(cast<long double>(cubic[3 * w.k + 2])) +
                                                  length(cast<long double>(cubic[3 * w.k + 4])) +
                                                  w.td * length(cast<long double>(cubic[3 * w.k + 3]));
            const long double bound = 24 * u * terms;
            const long double err = max_error(sample(spline, t), ref);
            worst = std::fmax(worst, bound == 0 ? 0 : err / bound);
            CHECK(err <= bound);
        }
    }
    MESSAGE("cubic vec3 tracks: worst error / bound = " << double(worst));
}

TEST_CASE_TEMPLATE("sample: quaternion tracks: glTF's slerp for LINEAR, normalised Hermite for CUBICSPLINE", T, float,
                   double) {
    rng g(0x7a02);
    const long double u = rota_test::unit_roundoff<T>;
    long double worst_linear = 0, worst_cubic = 0;
    for (int i = 0; i < 200; ++i) {
        const std::size_t n = 2 + std::size_t(i % 7);
        const std::vector<T> times = random_times<T>(g, n);
        std::vector<quat<T>> keys(n), cubic(3 * n);
        for (std::size_t k = 0; k < n; ++k) keys[k] = g.unit_quat<T>();
        for (std::size_t k = 0; k < n; ++k) {
            cubic[3 * k] = g.quat_in(T(-1), T(1));
            cubic[3 * k + 1] = g.unit_quat<T>();
            cubic[3 * k + 2] = g.quat_in(T(-1), T(1));
        }
        const track<quat<T>> linear{times.data(), keys.data(), n, track_interpolation::linear};
        const track<quat<T>> spline{times.data(), cubic.data(), n, track_interpolation::cubic_spline};
        for (int j = 0; j < 50; ++j) {
            const T t = g.uniform(times[0] - T(1), times[n - 1] + T(1));
            const where w = locate(times, ld(t));
            const qld lin = w.end ? cast<long double>(keys[w.k])
                                  : gltf_slerp(cast<long double>(keys[w.k]), cast<long double>(keys[w.k + 1]), w.s);
            // slerp's error (float 3e-7 rad, double 5e-16: within 40u) plus s's 3u times the arc (<= pi).
            const long double el = rota_test::rotation_angle_between(sample(linear, t), lin);
            worst_linear = std::fmax(worst_linear, el / (50 * u));
            CHECK(el <= 50 * u);
            if (w.end) continue;
            const qld raw =
                hermite(cast<long double>(cubic[3 * w.k + 1]), cast<long double>(cubic[3 * w.k + 2]),
                        cast<long double>(cubic[3 * w.k + 3]), cast<long double>(cubic[3 * w.k + 4]), w.s, w.td);
            if (length(raw) < 0.1L) continue;  // near a zero of the raw Hermite: the direction is ill-conditioned
            // The raw Hermite within 24u times the size of its terms, then normalised (relative to |raw|).
            const long double terms = 2 + w.td * (length(cast<long double>(cubic[3 * w.k + 2])) +
                                                  length(cast<long double>(cubic[3 * w.k + 3])));
            const long double bound = 24 * u * terms / length(raw) + 4 * u;
            const long double ec = max_error(sample(spline, t), normalize(raw));
            worst_cubic = std::fmax(worst_cubic, ec / bound);
            CHECK(ec <= bound);
        }
    }
    MESSAGE("quaternion tracks: linear worst / 50u = " << double(worst_linear)
                                                       << ", cubic worst / bound = " << double(worst_cubic));
}

TEST_CASE_TEMPLATE("Catmull-Rom and Kochanek-Bartels tangents: closed forms and the published formulas", T, float,
                   double) {
    rng g(0x7a03);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 500; ++i) {
        const std::size_t n = 3 + std::size_t(i % 6);
        const std::vector<T> times = random_times<T>(g, n);
        std::vector<vec3<T>> v(n);
        for (auto& x : v) x = g.vec3_in(T(-5), T(5));
        const tcb_parameters<T> p{g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1))};
        for (std::size_t k = 0; k < n; ++k) {
            // The published formulas (Kochanek and Bartels 1984, with their uneven-spacing factor),
            // written out in long double; the end keys repeat their one chord.
            const std::size_t a = k > 0 ? k - 1 : 0, b = k + 1 < n ? k + 1 : n - 1;
            const vld d0 = k > 0 ? cast<long double>(v[k]) - cast<long double>(v[k - 1])
                                 : cast<long double>(v[1]) - cast<long double>(v[0]);
            const vld d1 = k + 1 < n ? cast<long double>(v[k + 1]) - cast<long double>(v[k]) : d0;
            const long double h0 = k > 0 ? ld(times[k]) - ld(times[k - 1]) : ld(times[1]) - ld(times[0]);
            const long double h1 = k + 1 < n ? ld(times[k + 1]) - ld(times[k]) : h0;
            const long double te = ld(p.tension), c = ld(p.continuity), bi = ld(p.bias);
            const long double f = 2 / (h0 + h1);
            const vld in = f * ((1 - te) * (1 + bi) * (1 - c) / 2 * d0 + (1 - te) * (1 - bi) * (1 + c) / 2 * d1);
            const vld out = f * ((1 - te) * (1 + bi) * (1 + c) / 2 * d0 + (1 - te) * (1 - bi) * (1 - c) / 2 * d1);
            const hermite_tangents<vec3<T>> h = kochanek_bartels_tangents(times.data(), v.data(), n, k, p);
            // The differences (u each), the intervals (u relative each, amplified by h / (h0 + h1) <= 1),
            // the coefficients (8u): 16u f (|d0| + |d1|) * 4 (the largest coefficient).
            const long double bound = 16 * u * f * 4 * (length(d0) + length(d1)) * 2;
            CHECK(max_error(h.in, in) <= bound);
            CHECK(max_error(h.out, out) <= bound);
            // Catmull-Rom is the central difference over the two intervals.
            const hermite_tangents<vec3<T>> cr = catmull_rom_tangents(times.data(), v.data(), n, k);
            const vld central = (cast<long double>(v[b]) - cast<long double>(v[a])) / (ld(times[b]) - ld(times[a]));
            if (k > 0 && k + 1 < n) {
                CHECK(max_error(cr.in, central) <= bound);
                CHECK(cr.in == cr.out);
            }
        }
    }
    // Tension 1: zero tangents. Continuity -1: each tangent along its own chord (a corner).
    const T times[3] = {0, 1, 3};
    const vec3<T> keys[3] = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}};
    const hermite_tangents<vec3<T>> tight = kochanek_bartels_tangents(times, keys, 3, 1, tcb_parameters<T>{1, 0, 0});
    CHECK(tight.in == vec3<T>{});
    CHECK(tight.out == vec3<T>{});
    const hermite_tangents<vec3<T>> corner = kochanek_bartels_tangents(times, keys, 3, 1, tcb_parameters<T>{0, -1, 0});
    CHECK(max_error(corner.in, vec3<T>{T(2) / T(3), 0, 0}) <= 8 * u);   // 2 / (h0 + h1) d0
    CHECK(max_error(corner.out, vec3<T>{0, T(4) / T(3), 0}) <= 8 * u);  // 2 / (h0 + h1) d1
    // A quadratic p(t) at even times: interior Catmull-Rom tangents are p'(t_k), and the cubic track
    // reproduces p between interior keys (Hermite with exact derivatives is exact for cubics).
    const std::size_t n = 6;
    std::vector<T> ts(n);
    std::vector<vec3<T>> ps(n), spline(3 * n);
    const auto p = [](long double t) { return vld{1 + 2 * t - 0.5L * t * t, -t + 0.25L * t * t, 3.0L}; };
    const auto dp = [](long double t) { return vld{2 - t, -1 + 0.5L * t, 0}; };
    for (std::size_t k = 0; k < n; ++k) {
        ts[k] = T(0.5) * T(k);
        ps[k] = cast<T>(p(ld(ts[k])));
    }
    cubic_spline_keys(ts.data(), ps.data(), n, spline.data());
    for (std::size_t k = 1; k + 1 < n; ++k) CHECK(max_error(spline[3 * k + 2], dp(ld(ts[k]))) <= 64 * u);
    const track<vec3<T>> curve{ts.data(), spline.data(), n, track_interpolation::cubic_spline};
    for (int j = 0; j <= 100; ++j) {
        const T t = T(0.5) + T(1.5) * T(j) / T(100);  // between keys 1 and 4
        CHECK(max_error(sample(curve, t), p(ld(t))) <= 256 * u);
    }
}

TEST_CASE_TEMPLATE("quaternion tangents: a constant angular velocity gives 1/2 w q; the cubic track follows it", T,
                   float, double) {
    rng g(0x7a04);
    const long double u = rota_test::unit_roundoff<T>;
    for (int i = 0; i < 200; ++i) {
        const std::size_t n = 3 + std::size_t(i % 6);
        const std::vector<T> times = random_times<T>(g, n);
        const vld w = cast<long double>(g.unit_vec3<T>()) * g.uniform(0.1L, 1.5L);
        const qld q0 = normalize(cast<long double>(g.unit_quat<T>()));
        const auto exact = [&](long double t) {
            const vld r = w * t;
            const long double a = length(r);
            return qld::from_parts(r / a * std::sin(a / 2), std::cos(a / 2)) * q0;
        };
        std::vector<quat<T>> keys(n), spline(3 * n);
        for (std::size_t k = 0; k < n; ++k) keys[k] = cast<T>(exact(ld(times[k])));
        // Flip every other key: the same rotations, which the builder makes hemisphere-consistent.
        for (std::size_t k = 1; k < n; k += 2) keys[k] = -keys[k];
        cubic_spline_keys(times.data(), keys.data(), n, spline.data());
        for (std::size_t k = 0; k < n; ++k) {
            const quat<T> v = spline[3 * k + 1];
            CHECK((v == keys[k] || v == -keys[k]));
            if (k > 0) CHECK(ld(dot(v, spline[3 * k - 2])) > 0);
            // Each interval's rotation vector is w h exactly, up to to_rotvec's rounding of the keys'
            // rounded relative rotation (24u + 40u |w h| absolute): the tangent is 1/2 w v.
            const long double h = ld(times[std::min(k + 1, n - 1)]) - ld(times[k > 0 ? k - 1 : 0]);
            const qld expected = qld::from_parts(w * 0.5L, 0) * cast<long double>(v);
            const long double bound = (24 + 40 * 1.5L * 1.5L) * u / (h / 2) + 8 * u * length(w);
            CHECK(max_error(spline[3 * k], expected) <= bound);
            CHECK(max_error(spline[3 * k + 2], expected) <= bound);
        }
        // The cubic track stays on the rotation as closely as glTF's formula does in long double with
        // the exact tangents (its own approximation error), plus rounding.
        const track<quat<T>> curve{times.data(), spline.data(), n, track_interpolation::cubic_spline};
        for (int j = 0; j < 40; ++j) {
            const T t = g.uniform(times[0], times[n - 1]);
            const where at = locate(times, ld(t));
            const qld v0 = cast<long double>(spline[3 * at.k + 1]), v1 = cast<long double>(spline[3 * at.k + 4]);
            const qld ideal = normalize(
                hermite(v0, qld::from_parts(w * 0.5L, 0) * v0, qld::from_parts(w * 0.5L, 0) * v1, v1, at.s, at.td));
            const long double model = rota_test::rotation_angle_between(ideal, exact(ld(t)));
            CHECK(rota_test::rotation_angle_between(sample(curve, t), exact(ld(t))) <=
                  model + 4 * (8 + at.td) * 64 * u * (1 + length(w)));
        }
    }
}

TEST_CASE_TEMPLATE("tracks: empty, one key, jumps, NaN, null arrays", T, float, double) {
    const T nan = rota_test::nan_v<T>();
    const T times[4] = {0, 1, 1, 2};
    const vec3<T> keys[4] = {{0, 0, 0}, {1, 0, 0}, {5, 0, 0}, {6, 0, 0}};
    const track<vec3<T>> jump{times, keys, 4, track_interpolation::linear};
    CHECK(sample(jump, T(1)) == keys[2]);  // the later key from the jump's time on
    CHECK(sample(jump, T(0.5)) == vec3<T>{T(0.5), 0, 0});
    CHECK(sample(jump, T(-1)) == keys[0]);  // held
    CHECK(sample(jump, T(9)) == keys[3]);
    CHECK(all_nan(sample(jump, nan)));
    const track<vec3<T>> one{times, keys, 1, track_interpolation::cubic_spline};
    CHECK(sample(one, T(0.3)) == keys[1]);  // a cubic track's single value is values[1]
    CHECK(all_nan(sample(track<vec3<T>>{times, keys, 0, track_interpolation::linear}, T(0))));
    const T scalars[2] = {1, 3};
    CHECK(sample(track<T>{times, scalars, 2, track_interpolation::step}, T(0.5)) == T(1));
    CHECK(std::isnan(sample(track<T>{times, scalars, 0, track_interpolation::step}, T(0.5))));
    // A zero-length cubic quaternion value is the identity.
    const quat<T> zeros[3] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    CHECK(sample(track<quat<T>>{times, zeros, 1, track_interpolation::cubic_spline}, T(0)) == quat<T>{});
    // Null arrays and tangents of a single key.
    vec3<T> r;
    CHECK(rota_test::asserts_during([&] {
              r = sample(track<vec3<T>>{nullptr, keys, 2, track_interpolation::linear}, T(0));
          }) == 1);
    CHECK(all_nan(r));
    const hermite_tangents<vec3<T>> single = catmull_rom_tangents(times, keys, 1, 0);
    CHECK(single.in == vec3<T>{});
    const hermite_tangents<quat<T>> qsingle = catmull_rom_tangents(times, zeros, 1, 0);
    CHECK(qsingle.in == quat<T>{0, 0, 0, 0});
    const T same[2] = {1, 1};
    CHECK(catmull_rom_tangents(same, keys, 2, 0).out == vec3<T>{});  // no time between the keys
}
