// SPDX-License-Identifier: MIT
// examples/cuda/cuda_batch.cu: rota in CUDA kernels (docs/cuda.md). Three kernels over device arrays,
// one element per thread, each calling rota's ordinary functions:
//   slerp_kernel    out[i] = slerp(a[i], b[i], t[i])
//   polar_kernel    out[i] = polar(m[i])  (rotation, stretch, sign)
//   deform_kernel   out_points[i] = d.apply(p[i]), out_normals[i] = deform_normal(d, p[i], n[i])
//                   for a twist about z (Barr's twist, deform/global.hpp)
// and the same loops on the CPU, compared: the largest difference per kernel in u, the float
// epsilon (2^-23) times max(1, |CPU value|), per component. Device code rounds differently from the
// CPU (fused multiply-adds, CUDA's own sin, cos, atan2, sqrt within their documented ulps), so the
// results agree to a few u, not bit for bit; the program fails if any is beyond `tolerance`.
//
//   rota_cuda_batch [n] [repeats]   n elements (default 1000000), each kernel timed over `repeats`
//                                   launches (default 20), the median reported
//
// Needs only the CUDA runtime: nvcc -std=c++17 -O2 -I include examples/cuda/cuda_batch.cu.
// Exit status: 0 if every kernel agrees with the CPU, 1 if one does not, 3 if there is no CUDA device.
// scripts/gpu-check builds it with -DROTA_EXAMPLE_GLM (and GLM's headers): it then also times plain
// GLM kernels doing the same work (glm_kernels.cuh), for its table.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <cuda_runtime.h>

#include <rota/deform/deformer.hpp>
#include <rota/deform/global.hpp>
#include <rota/interpolate/rotation.hpp>
#include <rota/transform/polar.hpp>

namespace {

using rota::mat3f;
using rota::quatf;
using rota::vec3f;
using polar_f = rota::polar_result<float>;
using twist_f = rota::twist<float>;

constexpr double tolerance = 64;  // u

// ---- the kernels: rota's functions, one element per thread -------------------------------------------

__global__ void slerp_kernel(const quatf* a, const quatf* b, const float* t, quatf* out, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i < n) out[i] = rota::slerp(a[i], b[i], t[i]);
}

__global__ void polar_kernel(const mat3f* m, polar_f* out, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i < n) out[i] = rota::polar(m[i]);
}

__global__ void deform_kernel(twist_f d, const vec3f* p, const vec3f* normal, vec3f* out_p, vec3f* out_n, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i < n) {
        out_p[i] = d.apply(p[i]);
        out_n[i] = rota::deform_normal(d, p[i], normal[i]);
    }
}

}  // namespace

#if defined(ROTA_EXAMPLE_GLM)
#include "glm_kernels.cuh"
#endif

namespace {

// ---- inputs ------------------------------------------------------------------------------------------

struct random_numbers {  // a 64-bit LCG's top bits: the same inputs on every machine
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    float operator()() {  // in [-1, 1)
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<float>(static_cast<double>(state >> 11) * 0x1p-52 - 1.0);
    }
};

struct inputs {
    std::vector<quatf> a, b;
    std::vector<float> t;
    std::vector<mat3f> m;
    std::vector<vec3f> p, normal;
    twist_f d{{0.1f, 1.25f}, rota::deform_axis::z, vec3f{0.0f, 0.0f, -0.5f}};
};

inputs make_inputs(int n) {
    random_numbers r;
    inputs x;
    x.a.resize(n), x.b.resize(n), x.t.resize(n), x.m.resize(n), x.p.resize(n), x.normal.resize(n);
    for (int i = 0; i < n; ++i) {
        x.a[i] = rota::normalize(quatf{r(), r(), r(), r() + 0.01f});
        x.b[i] = rota::normalize(quatf{r(), r(), r(), r() + 0.01f});
        x.t[i] = 0.5f + 0.5f * r();
        // Strictly diagonally dominant (diagonal in [2, 4), each row's other two entries below 1 in
        // sum): well conditioned, so that the comparison measures rounding, not conditioning.
        const float h = 0.5f;
        x.m[i] =
            mat3f::from_rows({3 + r(), h * r(), h * r()}, {h * r(), 3 + r(), h * r()}, {h * r(), h * r(), 3 + r()});
        x.p[i] = vec3f{r(), r(), r()};
        x.normal[i] = rota::normalize(vec3f{r(), r(), r() + 0.01f});
    }
    return x;
}

// ---- device arrays, timing, comparison ---------------------------------------------------------------

bool check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) std::fprintf(stderr, "rota_cuda_batch: %s: %s\n", what, cudaGetErrorString(e));
    return e == cudaSuccess;
}

template <class T>
struct device_array {
    T* data = nullptr;
    std::size_t size = 0;
    explicit device_array(std::size_t n) : size(n) {
        if (!check(cudaMalloc(&data, n * sizeof(T)), "cudaMalloc")) std::exit(1);
    }
    explicit device_array(const std::vector<T>& host) : device_array(host.size()) {
        if (!check(cudaMemcpy(data, host.data(), size * sizeof(T), cudaMemcpyHostToDevice), "cudaMemcpy")) std::exit(1);
    }
    device_array(const device_array&) = delete;
    device_array& operator=(const device_array&) = delete;
    ~device_array() { cudaFree(data); }
    std::vector<T> to_host() const {
        std::vector<T> host(size);
        if (!check(cudaMemcpy(host.data(), data, size * sizeof(T), cudaMemcpyDeviceToHost), "cudaMemcpy")) std::exit(1);
        return host;
    }
};

// The median time of `repeats` runs of launch(), in milliseconds.
template <class F>
double time_kernel(F launch, int repeats) {
    cudaEvent_t start, stop;
    cudaEventCreate(&start), cudaEventCreate(&stop);
    launch();  // warm-up (and the driver's compilation of the PTX, where the build carried no machine code)
    if (!check(cudaDeviceSynchronize(), "kernel")) std::exit(1);
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
        cudaEventRecord(start);
        launch();
        cudaEventRecord(stop);
        cudaEventSynchronize(stop);
        float ms = 0;
        cudaEventElapsedTime(&ms, start, stop);
        times.push_back(ms);
    }
    if (!check(cudaGetLastError(), "kernel")) std::exit(1);
    cudaEventDestroy(start), cudaEventDestroy(stop);
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

double units(float gpu, float cpu) {  // |gpu - cpu| in u; NaN against NaN is 0, NaN against a number huge
    if (std::isnan(gpu) || std::isnan(cpu)) return std::isnan(gpu) && std::isnan(cpu) ? 0 : 1e30;
    return std::fabs(double(gpu) - double(cpu)) / (0x1p-23 * std::fmax(1.0, std::fabs(double(cpu))));
}
double largest(const quatf& g, const quatf& c) {
    return std::fmax(std::fmax(units(g.x, c.x), units(g.y, c.y)), std::fmax(units(g.z, c.z), units(g.w, c.w)));
}
double largest(const vec3f& g, const vec3f& c) {
    return std::fmax(units(g.x, c.x), std::fmax(units(g.y, c.y), units(g.z, c.z)));
}
double largest(const mat3f& g, const mat3f& c) {
    double e = 0;
    for (int k = 0; k < 3; ++k) e = std::fmax(e, largest(g.col[k], c.col[k]));
    return e;
}
double largest(const polar_f& g, const polar_f& c) {
    return std::fmax(std::fmax(largest(g.rotation, c.rotation), largest(g.stretch, c.stretch)), units(g.sign, c.sign));
}

template <class T>
double largest(const std::vector<T>& gpu, const std::vector<T>& cpu) {
    double e = 0;
    for (std::size_t i = 0; i < cpu.size(); ++i) e = std::fmax(e, largest(gpu[i], cpu[i]));
    return e;
}

struct row {
    const char* kernel;
    double ms;
    double error;      // u, against the CPU
    double glm_ms;     // < 0: not measured
    double glm_error;  // u, GLM's kernel against rota's CPU results
};

void print_row(const row& r, int n) {
    std::printf("| %-17s | %9.3f | %10.1f | %6.2f |", r.kernel, r.ms, double(n) / (r.ms * 1e3), r.error);
    if (r.glm_ms >= 0)
        std::printf(" %9.3f | %8.2f | %9.3g |\n", r.glm_ms, r.glm_ms / r.ms, r.glm_error);
    else
        std::printf(" %9s | %8s | %9s |\n", "-", "-", "-");
}

}  // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 1000000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 20;
    if (n <= 0 || repeats <= 0) {
        std::fprintf(stderr, "usage: %s [elements > 0] [repeats > 0]\n", argv[0]);
        return 2;
    }
    int devices = 0;
    const cudaError_t found = cudaGetDeviceCount(&devices);
    if (found != cudaSuccess || devices == 0) {
        std::printf("rota_cuda_batch: no CUDA device (%s): nothing to run\n",
                    found == cudaSuccess ? "none present" : cudaGetErrorString(found));
        return 3;
    }
    cudaDeviceProp prop{};
    cudaGetDeviceProperties(&prop, 0);
    std::printf("rota_cuda_batch: %s (compute capability %d.%d), %d elements, float, median of %d launches\n",
                prop.name, prop.major, prop.minor, n, repeats);

    const inputs x = make_inputs(n);
    // The CPU: rota's same functions, element by element.
    std::vector<quatf> slerp_cpu(n);
    std::vector<polar_f> polar_cpu(n);
    std::vector<vec3f> points_cpu(n), normals_cpu(n);
    for (int i = 0; i < n; ++i) {
        slerp_cpu[i] = rota::slerp(x.a[i], x.b[i], x.t[i]);
        polar_cpu[i] = rota::polar(x.m[i]);
        points_cpu[i] = x.d.apply(x.p[i]);
        normals_cpu[i] = rota::deform_normal(x.d, x.p[i], x.normal[i]);
    }

    const device_array<quatf> a(x.a), b(x.b), slerp_out(n);
    const device_array<float> t(x.t);
    const device_array<mat3f> m(x.m);
    const device_array<polar_f> polar_out(n);
    const device_array<vec3f> p(x.p), normal(x.normal), p_out(n), n_out(n);
    const int block = 256, grid = (n + block - 1) / block;

    row rows[3] = {{"slerp", 0, 0, -1, 0}, {"polar", 0, 0, -1, 0}, {"deform + normal", 0, 0, -1, 0}};
    rows[0].ms =
        time_kernel([&] { slerp_kernel<<<grid, block>>>(a.data, b.data, t.data, slerp_out.data, n); }, repeats);
    rows[0].error = largest(slerp_out.to_host(), slerp_cpu);
    rows[1].ms = time_kernel([&] { polar_kernel<<<grid, block>>>(m.data, polar_out.data, n); }, repeats);
    rows[1].error = largest(polar_out.to_host(), polar_cpu);
    rows[2].ms = time_kernel(
        [&] { deform_kernel<<<grid, block>>>(x.d, p.data, normal.data, p_out.data, n_out.data, n); }, repeats);
    rows[2].error = std::fmax(largest(p_out.to_host(), points_cpu), largest(n_out.to_host(), normals_cpu));

#if defined(ROTA_EXAMPLE_GLM)
    rows[0].glm_ms =
        time_kernel([&] { glm_slerp_kernel<<<grid, block>>>(a.data, b.data, t.data, slerp_out.data, n); }, repeats);
    rows[0].glm_error = largest(slerp_out.to_host(), slerp_cpu);
    rows[1].glm_ms = time_kernel([&] { glm_polar_kernel<<<grid, block>>>(m.data, polar_out.data, n); }, repeats);
    rows[1].glm_error = largest(polar_out.to_host(), polar_cpu);
    rows[2].glm_ms = time_kernel(
        [&] {
            glm_twist_kernel<<<grid, block>>>(x.d.angle.at_origin, x.d.angle.slope, x.d.origin, p.data, normal.data,
                                              p_out.data, n_out.data, n);
        },
        repeats);
    rows[2].glm_error = std::fmax(largest(p_out.to_host(), points_cpu), largest(n_out.to_host(), normals_cpu));
#endif

    std::printf(
        "\n| kernel            | rota (ms) | M elem / s | GPU vs CPU (u) | GLM (ms) | GLM / rota | GLM vs CPU (u) |\n");
    std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
    bool ok = true;
    for (const row& r : rows) {
        print_row(r, n);
        ok = ok && r.error <= tolerance;
    }
#if !defined(ROTA_EXAMPLE_GLM)
    std::printf("(no GLM columns: built without ROTA_EXAMPLE_GLM)\n");
#endif
    std::printf(
        "\nu: float epsilon (2^-23) times max(1, |CPU value|), the largest over every component; "
        "rota's GPU results %s %.0f u of its CPU results\n",
        ok ? "are within" : "are NOT all within", tolerance);
    return ok ? 0 : 1;
}
