// SPDX-License-Identifier: MIT
// Micro-benchmarks of the core algebra: quaternion product and 4x4 inverse, rota vs GLM vs Eigen,
// on the same pre-generated inputs (fixed seed), a per-call loop over an in-cache array.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>
#include <vector>

#include "common.hpp"

namespace {

constexpr std::size_t count = 1024;

struct inputs {
    std::vector<rota::quatf> a, b;
    std::vector<rota::mat4f> m;
    inputs() {
        rota_bench::rng g(42);
        const auto u = [&g] { return static_cast<float>(g.uniform(-1, 1)); };
        for (std::size_t i = 0; i < count; ++i) {
            a.push_back(rota::normalize(rota::quatf{u(), u(), u(), u()}));
            b.push_back(rota::normalize(rota::quatf{u(), u(), u(), u()}));
            m.push_back(rota::mat4f::from_cols({u(), u(), u(), u()}, {u(), u(), u(), u()}, {u(), u(), u(), u()},
                                               {u(), u(), u(), u()}));
        }
    }
};
const inputs& data() {
    static const inputs d;
    return d;
}

// out[i] = op(x[i], y[i]) over the arrays converted to the library's own types.
template <class Convert, class Op>
void binary_loop(benchmark::State& state, const std::vector<rota::quatf>& xs, const std::vector<rota::quatf>& ys,
                 Convert convert, Op op) {
    using Q = decltype(convert(xs[0]));
    std::vector<Q> x, y, out(count);
    for (std::size_t i = 0; i < count; ++i) x.push_back(convert(xs[i])), y.push_back(convert(ys[i]));
    for (auto _ : state) {
        for (std::size_t i = 0; i < count; ++i) out[i] = op(x[i], y[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

template <class Convert, class Op>
void unary_loop(benchmark::State& state, const std::vector<rota::mat4f>& xs, Convert convert, Op op) {
    using M = decltype(convert(xs[0]));
    std::vector<M> x, out(count);
    for (std::size_t i = 0; i < count; ++i) x.push_back(convert(xs[i]));
    for (auto _ : state) {
        for (std::size_t i = 0; i < count; ++i) out[i] = op(x[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
}

const auto same = [](const auto& x) { return x; };
const auto as_glm = [](const auto& x) { return rota::to_glm(x); };
const auto as_eigen = [](const auto& x) { return rota::to_eigen(x); };
const auto product = [](const auto& p, const auto& q) { return p * q; };

const bool registered = [] {
    using rota_bench::add;
    using rota_bench::bench_name;
    const auto& d = data();
    add(bench_name("quat_product", "float", count, "rota"),
        [&d](benchmark::State& s) { binary_loop(s, d.a, d.b, same, product); });
    add(bench_name("quat_product", "float", count, "glm"),
        [&d](benchmark::State& s) { binary_loop(s, d.a, d.b, as_glm, product); });
    add(bench_name("quat_product", "float", count, "eigen"),
        [&d](benchmark::State& s) { binary_loop(s, d.a, d.b, as_eigen, product); });
    add(bench_name("mat4_inverse", "float", count, "rota"),
        [&d](benchmark::State& s) { unary_loop(s, d.m, same, [](const rota::mat4f& m) { return rota::inverse(m); }); });
    add(bench_name("mat4_inverse", "float", count, "glm"),
        [&d](benchmark::State& s) { unary_loop(s, d.m, as_glm, [](const glm::mat4& m) { return glm::inverse(m); }); });
    add(bench_name("mat4_inverse", "float", count, "eigen"), [&d](benchmark::State& s) {
        unary_loop(s, d.m, as_eigen, [](const Eigen::Matrix4f& m) -> Eigen::Matrix4f { return m.inverse(); });
    });
    return true;
}();

}  // namespace
