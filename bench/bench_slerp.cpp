// SPDX-License-Identifier: MIT
// SLERP: rota's slerp, slerp_fast, nlerp and batch::slerp against glm::slerp and Eigen's
// Quaternion::slerp, float and double, on the same pre-generated pairs (fixed seed, unit
// quaternions, t uniform in [0, 1]): a per-call loop over 1024 pairs (in cache) and over 16 Mi
// pairs (streaming from memory). Accuracy beside each speed: max and mean rotation angle (rad)
// between the result and a long double slerp of the same inputs (rota::slerp<long double>, the
// libm path), measured on the benchmark's own outputs (the first 2^16 of them out of cache).
// Out-of-cache rows also count bytes (2 quaternions + t read, 1 quaternion written per slerp).
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <memory>
#include <rota/batch.hpp>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>
#include <vector>

#include "common.hpp"

namespace {

using L = long double;

constexpr std::size_t in_cache = 1024;
constexpr std::size_t out_of_cache = std::size_t(1) << 24;  // 16 Mi pairs
constexpr std::size_t accuracy_sample = std::size_t(1) << 16;

template <class T>
struct pairs {
    std::vector<rota::quat<T>> a, b;
    std::vector<T> t;
    std::vector<rota::quat<L>> reference;  // of the first accuracy_sample pairs
};

// Unit quaternions uniform on the sphere (normalised Gaussian-free: rejection from the 4-cube, in
// double), rounded to T; the same seed for every size and type.
template <class T>
const pairs<T>& data(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<pairs<T>>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<pairs<T>>();
        rota_bench::rng g(20240607);
        const auto unit = [&g] {
            for (;;) {
                const rota::quatd q{g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
                const double n2 = rota::length_squared(q);
                if (n2 > 1e-4 && n2 <= 1) return rota::cast<T>(q / std::sqrt(n2));
            }
        };
        slot->a.reserve(n);
        slot->b.reserve(n);
        slot->t.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            slot->a.push_back(unit());
            slot->b.push_back(unit());
            slot->t.push_back(static_cast<T>(g.uniform()));
        }
        const std::size_t m = n < accuracy_sample ? n : accuracy_sample;
        for (std::size_t i = 0; i < m; ++i)
            slot->reference.push_back(
                rota::slerp(rota::cast<L>(slot->a[i]), rota::cast<L>(slot->b[i]), static_cast<L>(slot->t[i])));
    }
    return *slot;
}

// Max and mean rotation angle between out[i] and the reference, and the largest distance of |out[i]|
// from 1: the angle is that between the rotations the two quaternions stand for (both normalised
// in long double, then rota::angular_distance: 4 atan2 of the chords, accurate at every angle);
// the length is reported on its own (a slerp that is off unit length by e is not turned by it,
// but an angle measured on the raw quaternions would count about 2e).
template <class T>
void report_accuracy(benchmark::State& state, const pairs<T>& d, const std::vector<rota::quat<T>>& out) {
    double worst = 0, sum = 0, worst_norm = 0;
    for (std::size_t i = 0; i < d.reference.size(); ++i) {
        const rota::quat<L> q = rota::cast<L>(out[i]), r = d.reference[i];
        const L q_norm = rota::length(q);
        const double e = static_cast<double>(rota::angle_between(q / q_norm, r / rota::length(r)));
        worst = e > worst ? e : worst;
        sum += e;
        const double n = static_cast<double>(std::fabs(q_norm - 1));
        worst_norm = n > worst_norm ? n : worst_norm;
    }
    rota_bench::report_error(state, worst, sum / static_cast<double>(d.reference.size()));
    state.counters["norm_err"] = benchmark::Counter(worst_norm);
}

template <class T>
void count_items(benchmark::State& state, std::size_t n) {
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
    if (n == out_of_cache)
        state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n) *
                                static_cast<std::int64_t>(3 * sizeof(rota::quat<T>) + sizeof(T)));
}

// out[i] = f(a[i], b[i], t[i]) with the inputs converted once (outside the timing) to the library's
// types by `to` and the outputs back by `from` (after it) for the accuracy.
template <class T, class To, class From, class F>
void per_call(benchmark::State& state, std::size_t n, To to, From from, F f) {
    const pairs<T>& d = data<T>(n);
    using Q = decltype(to(d.a[0]));
    std::vector<Q> a, b, out(n);
    a.reserve(n);
    b.reserve(n);
    for (std::size_t i = 0; i < n; ++i) a.push_back(to(d.a[i])), b.push_back(to(d.b[i]));
    const T* t = d.t.data();
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) out[i] = f(a[i], b[i], t[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    count_items<T>(state, n);
    std::vector<rota::quat<T>> back;
    for (std::size_t i = 0; i < d.reference.size(); ++i) back.push_back(from(out[i]));
    report_accuracy(state, d, back);
}

template <class T>
void batch_call(benchmark::State& state, std::size_t n) {
    const pairs<T>& d = data<T>(n);
    std::vector<rota::quat<T>> out(n);
    for (auto _ : state) {
        rota::batch::slerp(d.a.data(), d.b.data(), d.t.data(), out.data(), n);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    count_items<T>(state, n);
    report_accuracy(state, d, out);
}

template <class T>
void register_slerp() {
    using rota_bench::add;
    using rota_bench::bench_name;
    using Q = rota::quat<T>;
    const char* s = rota_bench::scalar_name<T>();
    const auto same = [](const Q& q) { return q; };
    const auto as_glm = [](const Q& q) { return rota::to_glm(q); };
    const auto from_glm = [](const glm::qua<T>& q) { return rota::from_glm(q); };
    const auto as_eigen = [](const Q& q) { return rota::to_eigen(q); };
    const auto from_eigen = [](const Eigen::Quaternion<T>& q) { return rota::from_eigen(q); };
    for (const std::size_t n : {in_cache, out_of_cache}) {
        add(bench_name("slerp", s, n, "rota"), [=](benchmark::State& st) {
            per_call<T>(st, n, same, same, [](const Q& a, const Q& b, T t) { return rota::slerp(a, b, t); });
        });
        add(bench_name("slerp", s, n, "rota_slerp_fast"), [=](benchmark::State& st) {
            per_call<T>(st, n, same, same, [](const Q& a, const Q& b, T t) { return rota::slerp_fast(a, b, t); });
        });
        add(bench_name("slerp", s, n, "rota_nlerp"), [=](benchmark::State& st) {
            per_call<T>(st, n, same, same, [](const Q& a, const Q& b, T t) { return rota::nlerp(a, b, t); });
        });
        add(bench_name("slerp", s, n, "rota_batch"), [=](benchmark::State& st) { batch_call<T>(st, n); });
        add(bench_name("slerp", s, n, "glm"), [=](benchmark::State& st) {
            per_call<T>(st, n, as_glm, from_glm,
                        [](const glm::qua<T>& a, const glm::qua<T>& b, T t) { return glm::slerp(a, b, t); });
        });
        add(bench_name("slerp", s, n, "eigen"), [=](benchmark::State& st) {
            per_call<T>(st, n, as_eigen, from_eigen,
                        [](const Eigen::Quaternion<T>& a, const Eigen::Quaternion<T>& b, T t) -> Eigen::Quaternion<T> {
                            return a.slerp(t, b);
                        });
        });
    }
}

const bool registered = [] {
    register_slerp<float>();
    register_slerp<double>();
    return true;
}();

}  // namespace
