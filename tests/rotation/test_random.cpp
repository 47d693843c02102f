// SPDX-License-Identifier: MIT
// Tests of rota/rotation/random.hpp: Kolmogorov-Smirnov tests of the rotation angle of
// random_rotation (CDF (theta - sin theta) / pi, the Haar measure), of its axis and of its
// left-invariance, the mean rotation matrix (0 for the Haar measure), the naive methods of drake#10319
// failing the same test (so the test has power), random_unit_vector's z and azimuth, unit lengths,
// and uniform_unit_interval for generators of every kind of range (2^32, 2^64, 2^31 - 2, 2^8, 3).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <rota/rotation/euler.hpp>
#include <rota/rotation/random.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::ld;

namespace {

constexpr long double pi_ld = 3.141592653589793238462643383279502884L;

// The Kolmogorov-Smirnov statistic D_n = sup |F_n(x) - F(x)| of the samples against the CDF F.
long double ks_statistic(std::vector<long double> x, const std::function<long double(long double)>& cdf) {
    std::sort(x.begin(), x.end());
    const long double n = static_cast<long double>(x.size());
    long double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const long double f = cdf(x[i]);
        d = std::fmax(d, std::fmax(std::fabs(static_cast<long double>(i + 1) / n - f),
                                   std::fabs(f - static_cast<long double>(i) / n)));
    }
    return d;
}
// The critical value of D_n at the 0.1% level: 1.9495 / sqrt(n) (the Kolmogorov distribution's
// quantile, accurate for n in the thousands). With fixed seeds the tests are deterministic; a correct
// sampler would fail one in a thousand seeds.
long double ks_critical(std::size_t n) {
    return 1.9495L / std::sqrt(static_cast<long double>(n));
}

// The CDF of the rotation angle of a Haar-random rotation: (theta - sin theta) / pi on [0, pi].
long double angle_cdf(long double theta) {
    return (theta - std::sin(theta)) / pi_ld;
}

template <class T>
long double angle_of(const quat<T>& q) {
    const quat<long double> a = cast<long double>(q);
    return 2 * std::atan2(length(vector_part(a)), std::fabs(a.w));
}

constexpr std::size_t samples = 20000;

// A generator with the range [0, 255] (a power of two, 8 bits per draw), and one with [0, 2] (three
// values: the digit path), both from splitmix64.
struct byte_generator {
    using result_type = std::uint8_t;
    rota_test::rng source{0x77};
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return 255; }
    result_type operator()() { return static_cast<result_type>(source.next() >> 56); }
};
struct ternary_generator {
    using result_type = unsigned;
    rota_test::rng source{0x78};
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return 2; }
    result_type operator()() { return static_cast<result_type>(source.next() % 3); }
};
struct constant_generator {
    using result_type = std::uint32_t;
    result_type value;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return 0xffffffffu; }
    result_type operator()() { return value; }
};

}  // namespace

TEST_CASE_TEMPLATE("random_rotation: the angle passes Kolmogorov-Smirnov against (theta - sin theta) / pi", T, float,
                   double) {
    std::mt19937 g(2024);
    std::vector<long double> angles, axis_z, from_fixed;
    double mean[9] = {};
    const quat<T> fixed = normalize(quat<T>{T(0.3), T(-0.5), T(0.1), T(0.8)});
    const long double u = rota_test::unit_roundoff<T>;
    for (std::size_t i = 0; i < samples; ++i) {
        const quat<T> q = random_rotation<T>(g);
        CHECK(std::fabs(ld(length(cast<long double>(q))) - 1) <= 4 * u);
        angles.push_back(angle_of(q));
        const vec3<long double> v = vector_part(cast<long double>(q));
        if (length(v) > 0) axis_z.push_back(v.z / length(v) * (q.w < 0 ? -1 : 1));
        from_fixed.push_back(angle_of(conjugate(fixed) * q));
        const mat3<T> r = to_mat3(q);
        for (std::size_t k = 0; k < 9; ++k) mean[k] += double(r(k / 3, k % 3)) / double(samples);
    }
    const long double d_angle = ks_statistic(angles, angle_cdf);
    const long double d_axis = ks_statistic(axis_z, [](long double z) { return (z + 1) / 2; });
    const long double d_fixed = ks_statistic(from_fixed, angle_cdf);
    MESSAGE("KS D_n (critical " << double(ks_critical(samples)) << "): angle " << double(d_angle) << ", axis z "
                                << double(d_axis) << ", angle from a fixed rotation " << double(d_fixed));
    CHECK(d_angle < ks_critical(samples));
    CHECK(d_axis < ks_critical(axis_z.size()));
    CHECK(d_fixed < ks_critical(samples));
    // E[R] = 0 under the Haar measure; each element has variance 1/3: the mean is within 5 sigma of 0.
    for (const double m : mean) CHECK(std::fabs(m) <= 5 * std::sqrt(1.0 / (3.0 * double(samples))));
}

TEST_CASE("the naive samplers of drake#10319 fail the same Kolmogorov-Smirnov test (the test has power)") {
    std::mt19937 g(2025);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<long double> euler, axis_angle, box;
    for (std::size_t i = 0; i < samples; ++i) {
        // Three uniform Euler angles.
        const vec3d e{(2 * unit(g) - 1) * pi<double>, (unit(g) - 0.5) * pi<double>, (2 * unit(g) - 1) * pi<double>};
        euler.push_back(angle_of(to_quat(e, euler_order::intrinsic_zyx)));
        // A uniform axis with a uniform angle.
        axis_angle.push_back(ld(unit(g) * pi<double>));
        // A box-uniform 4-vector, normalised.
        quatd q{2 * unit(g) - 1, 2 * unit(g) - 1, 2 * unit(g) - 1, 2 * unit(g) - 1};
        box.push_back(angle_of(normalize(q)));
    }
    const long double d_euler = ks_statistic(euler, angle_cdf), d_axis = ks_statistic(axis_angle, angle_cdf),
                      d_box = ks_statistic(box, angle_cdf);
    MESSAGE("naive KS D_n: Euler " << double(d_euler) << ", axis-angle " << double(d_axis) << ", box " << double(d_box)
                                   << " (critical " << double(ks_critical(samples)) << ")");
    CHECK(d_euler > ks_critical(samples));
    CHECK(d_axis > ks_critical(samples));
    CHECK(d_box > ks_critical(samples));
}

TEST_CASE_TEMPLATE("random_unit_vector: unit, z uniform on [-1, 1] and azimuth uniform (Kolmogorov-Smirnov)", T, float,
                   double) {
    std::mt19937_64 g(7);
    std::vector<long double> z, azimuth, dot_fixed;
    const long double u = rota_test::unit_roundoff<T>;
    const vec3<long double> fixed = normalize(vec3<long double>{1, 2, 3});
    for (std::size_t i = 0; i < samples; ++i) {
        const vec3<T> v = random_unit_vector<T>(g);
        const vec3<long double> w = cast<long double>(v);
        CHECK(std::fabs(length(w) - 1) <= 4 * u);
        z.push_back(w.z);
        azimuth.push_back(std::atan2(w.y, w.x));
        dot_fixed.push_back(dot(w, fixed));  // rotation invariance: uniform on [-1, 1] about any axis
    }
    const auto uniform_pm1 = [](long double x) { return (x + 1) / 2; };
    const long double dz = ks_statistic(z, uniform_pm1),
                      dphi = ks_statistic(azimuth, [](long double a) { return (a + pi_ld) / (2 * pi_ld); });
    const long double dfixed = ks_statistic(dot_fixed, uniform_pm1);
    MESSAGE("KS D_n: z " << double(dz) << ", azimuth " << double(dphi) << ", along (1, 2, 3) " << double(dfixed));
    CHECK(dz < ks_critical(samples));
    CHECK(dphi < ks_critical(samples));
    CHECK(dfixed < ks_critical(samples));
}

TEST_CASE_TEMPLATE("uniform_unit_interval: [0, 1) on multiples of 2^-d for every kind of generator", T, float, double,
                   long double) {
    const auto check_generator = [](auto generator, const char* name) {
        std::vector<long double> x;
        const long double step = std::ldexp(1.0L, -std::min(std::numeric_limits<T>::digits, 64));
        for (std::size_t i = 0; i < samples; ++i) {
            const T v = detail::uniform_unit_interval<T>(generator);
            CHECK(v >= T(0));
            CHECK(v < T(1));
            CHECK(std::fmod(ld(v), step) == 0);
            x.push_back(ld(v));
        }
        const long double d = ks_statistic(x, [](long double t) { return t; });
        MESSAGE(std::string(name) << ": KS D_n = " << double(d));
        CHECK(d < ks_critical(samples));
        const quat<T> q = random_rotation<T>(generator);
        CHECK(std::fabs(ld(length(cast<long double>(q))) - 1) <= 4 * rota_test::unit_roundoff<T>);
    };
    check_generator(std::mt19937(1), "mt19937");
    check_generator(std::mt19937_64(2), "mt19937_64");
    check_generator(std::minstd_rand(3), "minstd_rand (range 2^31 - 2)");
    check_generator(byte_generator{}, "8-bit generator");
    check_generator(ternary_generator{}, "3-valued generator");
    // The extremes: all-zero bits give 0, all-one bits the largest value below 1.
    constant_generator lo{0}, hi{0xffffffffu};
    CHECK(detail::uniform_unit_interval<T>(lo) == T(0));
    const T top = detail::uniform_unit_interval<T>(hi);
    CHECK(top < T(1));
    CHECK(ld(top) == 1 - std::ldexp(1.0L, -std::min(std::numeric_limits<T>::digits, 64)));
    // Reproducible: mt19937's first two draws, the low 53 bits of their concatenation, over 2^53.
    if constexpr (std::is_same_v<T, double>) {
        std::mt19937 a(42), b(42);
        const unsigned long long first = a(), second = a();
        const unsigned long long bits = ((first << 32) | second) & ((1ull << 53) - 1);
        CHECK(detail::uniform_unit_interval<double>(b) == static_cast<double>(bits) / 0x1p53);
    }
}
