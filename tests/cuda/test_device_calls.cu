// SPDX-License-Identifier: MIT
// tests/cuda/test_device_calls.cu: device_calls.hpp's groups as __global__ kernels, in float and
// double, compiled by nvcc with -Werror all-warnings (tests/cuda/CMakeLists.txt): the build itself
// is the check that every call is device code. Run, the program executes the kernels' bodies on the
// host (nvcc's host pass: rota without its SIMD paths, as device code sees it) and writes their
// results to the file named by its argument, for test_host_calls to compare with the ordinary
// build. Where a CUDA device is present it also launches the kernels and compares their results
// with the host's (see device_agrees).
//
// Also compiled here, and not run on a device: host code of this .cu file that gives rota host-only
// types (std::mt19937, a host lambda as a deformer profile), which must compile without a warning.
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>

#include <cuda_runtime.h>

#include "results.hpp"

namespace {

using rota_cuda::group_count;

template <class T, int G>
__global__ void group_kernel(const T* in, T* values, int* lines, std::size_t capacity, std::size_t* counts) {
    rota_cuda::sink<T> out{values, lines, capacity, 0, 0};
    rota_cuda::run_group<G>(in, out);
    counts[0] = out.count;
    counts[1] = out.calls;
}

template <class T, int... G>
constexpr auto kernel_table(std::integer_sequence<int, G...>) {
    using kernel = void (*)(const T*, T*, int*, std::size_t, std::size_t*);
    return std::array<kernel, sizeof...(G)>{&group_kernel<T, G>...};
}

// Host-only types through rota's templates, from host code of a .cu file (nvcc's device pass sees
// these instantiations too; ROTA_EXEC_CHECK_DISABLE keeps it from warning about them).
double host_only_uses() {
    std::mt19937 g(7);
    std::minstd_rand h(7);
    const rota::quatd q = rota::random_rotation<double>(g);
    const rota::vec3f v = rota::random_unit_vector<float>(h);
    const auto profile = rota::make_profile([](double s) { return 0.5 * s; }, [](double) { return 0.5; });
    const rota::twist<double, decltype(profile)> tw{profile};
    const rota::vec3d n = rota::deform_normal(tw, rota::vec3d{0.1, 0.2, 0.3}, rota::vec3d{0, 0, 1});
    return q.w + double(v.x) + n.z + tw.apply(rota::vec3d{1, 2, 3}).x;
}

// Every value the same on the device as on the host, up to the rounding differences of device
// code: the same number of calls and values from the same lines, NaN where the host has NaN, and
// (reported, not checked) the largest difference relative to max(1, |host value|). Device code
// contracts a * b + c into fused multiply-adds (nvcc's default --fmad=true) and its sin, cos,
// atan2, exp... differ from glibc's by a few ulps, which the conditioning of each function
// amplifies; scripts/gpu-check measures the errors that matter, against their documented bounds.
template <class T>
bool device_agrees(int g, const rota_cuda::group_result<T>& host, const T* device_in) {
    constexpr auto kernels = kernel_table<T>(std::make_integer_sequence<int, rota_cuda::device_group_count>{});
    const std::size_t capacity = rota_cuda::group_capacity;
    T* values = nullptr;
    int* lines = nullptr;
    std::size_t* counts = nullptr;
    bool ok = cudaMalloc(&values, capacity * sizeof(T)) == cudaSuccess &&
              cudaMalloc(&lines, capacity * sizeof(int)) == cudaSuccess &&
              cudaMalloc(&counts, 2 * sizeof(std::size_t)) == cudaSuccess;
    rota_cuda::group_result<T> device;
    std::size_t c[2] = {0, 0};
    if (ok) {
        kernels[g]<<<1, 1>>>(device_in, values, lines, capacity, counts);
        ok = cudaDeviceSynchronize() == cudaSuccess &&
             cudaMemcpy(c, counts, sizeof c, cudaMemcpyDeviceToHost) == cudaSuccess && c[0] <= capacity;
    }
    if (ok) {
        device.calls = c[1];
        device.values.resize(c[0]);
        device.lines.resize(c[0]);
        ok = cudaMemcpy(device.values.data(), values, c[0] * sizeof(T), cudaMemcpyDeviceToHost) == cudaSuccess &&
             cudaMemcpy(device.lines.data(), lines, c[0] * sizeof(int), cudaMemcpyDeviceToHost) == cudaSuccess;
    }
    cudaFree(values), cudaFree(lines), cudaFree(counts);
    if (!ok) {
        std::printf("  %-6s %-11s the kernel failed: %s\n", rota_cuda::type_name<T>(), rota_cuda::group_name(g),
                    cudaGetErrorString(cudaGetLastError()));
        return false;
    }
    ok = device.calls == host.calls && device.values.size() == host.values.size() && device.lines == host.lines;
    double largest = 0;
    std::size_t nan_mismatches = 0;
    for (std::size_t i = 0; ok && i < host.values.size(); ++i) {
        const double h = double(host.values[i]), d = double(device.values[i]);
        if (std::isnan(h) != std::isnan(d) || (std::isinf(h) && h != d)) ++nan_mismatches;
        if (std::isfinite(h) && std::isfinite(d))
            largest = std::fmax(largest, std::fabs(d - h) / std::fmax(1.0, std::fabs(h)));
    }
    ok = ok && nan_mismatches == 0;
    std::printf("  %-6s %-11s %5zu calls %6zu values on the device: %s, largest relative difference %.3g\n",
                rota_cuda::type_name<T>(), rota_cuda::group_name(g), device.calls, device.values.size(),
                ok ? "same shape" : "DIFFERENT", largest);
    return ok;
}

template <class T>
bool run_type(std::FILE* f, bool on_device) {
    T in[rota_cuda::input_count];
    rota_cuda::fill_inputs(in);
    T* device_in = nullptr;
    if (on_device && cudaMalloc(&device_in, sizeof in) == cudaSuccess)
        cudaMemcpy(device_in, in, sizeof in, cudaMemcpyHostToDevice);
    bool ok = true;
    for (int g = 0; g < group_count; ++g) {
        const rota_cuda::group_result<T> host = rota_cuda::run_on_host<T>(g);
        rota_cuda::write_result(f, g, host);
        if (on_device && g < rota_cuda::device_group_count) ok = device_agrees(g, host, device_in) && ok;
    }
    cudaFree(device_in);
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <results file>\n", argv[0]);
        return 2;
    }
    std::FILE* f = std::fopen(argv[1], "w");
    if (!f) {
        std::fprintf(stderr, "cannot write %s\n", argv[1]);
        return 2;
    }
    int devices = 0;
    const cudaError_t status = cudaGetDeviceCount(&devices);
    const bool on_device = status == cudaSuccess && devices > 0;
    if (on_device) {
        cudaDeviceSetLimit(cudaLimitStackSize, 64 * 1024);  // the groups' bodies are single large frames
        std::printf("CUDA device found: running the kernels there too\n");
    } else {
        std::printf("no CUDA device (%s): the kernels were compiled for the device, their bodies run on the host\n",
                    status == cudaSuccess ? "none present" : cudaGetErrorString(status));
    }
    const bool ok = run_type<float>(f, on_device) & run_type<double>(f, on_device);
    std::fclose(f);
    std::printf("host-only uses from a .cu file: %.17g\n", host_only_uses());
    std::printf("wrote the host results of %d groups in float and double to %s\n", group_count, argv[1]);
    return ok ? 0 : 1;
}
