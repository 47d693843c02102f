// SPDX-License-Identifier: MIT
// tests/cuda/test_host_calls.cpp: device_calls.hpp's groups built by the ordinary C++ compiler,
// compared with the results that test_device_calls (nvcc's host pass: the kernels' bodies as nvcc
// compiles them, without SIMD paths) wrote to the file named by the argument: the same number of
// calls and values from the same lines, and the values
//   - bit for bit, built with ROTA_NO_SIMD (test_cuda_host_calls_nosimd: the same code as the
//     kernels' bodies, by another compiler driver);
//   - within simd_tolerance u, built as host programs use rota, with its SIMD paths
//     (test_cuda_host_calls: detail/simd_core.hpp and simd_packed.hpp's single calls may round
//     differently from the scalar code; the differences are listed).
// The batch group (host code only; batch.hpp's kernels are not always bit-identical to the scalar
// functions) is compared within batch_tolerance u.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "results.hpp"

namespace {

constexpr double batch_tolerance = 64;  // u, as tests/test_batch_ops.cpp compares the batch functions
#if ROTA_SIMD_VECTORS
constexpr double simd_tolerance = 4;  // u
#else
constexpr double simd_tolerance = 0;  // bit for bit
#endif
constexpr int listed_per_group = 12;

// |a - b| in units of epsilon * max(1, |a|, |b|) (u: ulps for values of magnitude >= 1, absolute
// error in epsilons below; the unit of docs/accuracy.md); NaN against NaN: 0; otherwise a large number.
template <class T>
double units_apart(T a, T b) noexcept {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : 1e30;
    if (a == b) return 0;
    if (!std::isfinite(a) || !std::isfinite(b)) return 1e30;
    const T scale = std::fmax(T(1), std::fmax(std::fabs(a), std::fabs(b)));
    return double(std::fabs(a - b) / (scale * std::numeric_limits<T>::epsilon()));
}

template <class T>
bool compare_type(const std::string& path, int& values_compared, int& groups_with_differences) {
    bool ok = true;
    for (int g = 0; g < rota_cuda::group_count; ++g) {
        rota_cuda::group_result<T> kernel_body;
        if (!rota_cuda::read_result(path, g, kernel_body)) {
            std::printf("  %-6s %-11s missing from %s\n", rota_cuda::type_name<T>(), rota_cuda::group_name(g),
                        path.c_str());
            ok = false;
            continue;
        }
        const rota_cuda::group_result<T> host = rota_cuda::run_on_host<T>(g);
        if (host.calls != kernel_body.calls || host.values.size() != kernel_body.values.size() ||
            host.lines != kernel_body.lines) {
            std::printf("  %-6s %-11s DIFFERENT SHAPE: %zu calls, %zu values here; %zu calls, %zu values there\n",
                        rota_cuda::type_name<T>(), rota_cuda::group_name(g), host.calls, host.values.size(),
                        kernel_body.calls, kernel_body.values.size());
            ok = false;
            continue;
        }
        const double tolerance = g < rota_cuda::device_group_count ? simd_tolerance : batch_tolerance;
        std::size_t same_bits = 0;
        int listed = 0;
        double largest = 0;
        for (std::size_t i = 0; i < host.values.size(); ++i) {
            const T h = host.values[i], k = kernel_body.values[i];
            if (rota_cuda::to_bits(h) == rota_cuda::to_bits(k) || (std::isnan(h) && std::isnan(k))) {
                ++same_bits;
                continue;
            }
            const double d = units_apart(h, k);
            largest = std::fmax(largest, d);
            const bool beyond = tolerance == 0 || d > tolerance;
            ok = ok && !beyond;
            if (beyond || (g < rota_cuda::device_group_count && listed < listed_per_group)) {
                ++listed;
                std::printf("    %-6s %-11s line %d: %.17g here, %.17g in the kernel body (%.3g u)%s\n",
                            rota_cuda::type_name<T>(), rota_cuda::group_name(g), host.lines[i], double(h), double(k), d,
                            beyond ? ": BEYOND THE TOLERANCE" : "");
            }
        }
        values_compared += static_cast<int>(host.values.size());
        if (same_bits != host.values.size()) ++groups_with_differences;
        std::printf("  %-6s %-11s %5zu calls %6zu values: %6zu bit-identical, largest difference %.3g u\n",
                    rota_cuda::type_name<T>(), rota_cuda::group_name(g), host.calls, host.values.size(), same_bits,
                    largest);
    }
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <results file of test_device_calls>\n", argv[0]);
        return 2;
    }
    std::printf("%s: every value %s\n",
                ROTA_SIMD_VECTORS ? "this build has rota's SIMD paths" : "this build has no SIMD path (ROTA_NO_SIMD)",
                ROTA_SIMD_VECTORS ? "within 4 u of the kernels' bodies (batch: 64 u)"
                                  : "the same bits as the kernels' bodies (batch: within 64 u)");
    int values = 0, differing = 0;
    const bool ok_float = compare_type<float>(argv[1], values, differing);
    const bool ok_double = compare_type<double>(argv[1], values, differing);
    std::printf("%d values compared, %d groups with differences: %s\n", values, differing,
                ok_float && ok_double ? "the kernels' bodies agree with the host build" : "FAILED");
    return ok_float && ok_double ? 0 : 1;
}
