// SPDX-License-Identifier: MIT
// Shared pieces of rota's benchmarks: deterministic inputs (every library sees the same data),
// registration with a uniform naming scheme, and accuracy counters.
//
// Benchmark names are "<operation>/<scalar>/<count>/<variant>", e.g. "slerp/float/1024/glm".
// scripts/bench_report.py groups by everything but the variant and computes each variant's speed
// ratio to the "glm" and "eigen" variants of the same group, from the same run.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace rota_bench {

// splitmix64 (Steele, Lea, Flood 2014): the same sequence on every platform.
class rng {
public:
    explicit rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    std::uint64_t state_;
};

template <class T>
const char* scalar_name();
template <>
inline const char* scalar_name<float>() {
    return "float";
}
template <>
inline const char* scalar_name<double>() {
    return "double";
}

inline std::string bench_name(const char* operation, const char* scalar, std::size_t count, const char* variant) {
    return std::string(operation) + "/" + scalar + "/" + std::to_string(count) + "/" + variant;
}

// Registers `run(state)` under the uniform name; every benchmark reports items per second.
// Rates are per CPU second of the benchmark thread, not per wall-clock second: the build machines
// are shared (2 cores, other jobs running), and a benchmark preempted for a while would otherwise
// look slower than it is. Every benchmark here is single-threaded.
template <class Run>
benchmark::internal::Benchmark* add(const std::string& name, Run run) {
    return benchmark::RegisterBenchmark(name.c_str(), std::move(run));
}

// Accuracy measured on the benchmark's own inputs, shown beside its speed.
inline void report_error(benchmark::State& state, double max_error, double mean_error) {
    state.counters["max_err"] = benchmark::Counter(max_error);
    state.counters["mean_err"] = benchmark::Counter(mean_error);
}

}  // namespace rota_bench
