// SPDX-License-Identifier: MIT
// The memory-bandwidth yardstick for the out-of-cache benchmarks: a plain copy loop over arrays
// far larger than the last-level cache, in the same binary and run as everything else.
// "bytes_per_second" counts bytes read plus bytes written.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "common.hpp"

namespace {

void copy_bandwidth(benchmark::State& state) {
    const std::size_t bytes = std::size_t(1) << 28;  // 256 MiB each way, well beyond any L3 here
    std::vector<std::uint8_t> from(bytes, 1), to(bytes, 0);
    for (auto _ : state) {
        std::memcpy(to.data(), from.data(), bytes);
        benchmark::DoNotOptimize(to.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(2 * bytes));
}

const bool registered = [] {
    rota_bench::add("memory/copy/268435456/memcpy", copy_bandwidth)->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
