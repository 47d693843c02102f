// SPDX-License-Identifier: MIT
// Polar decomposition M = R S: rota's polar (the default scaled Newton), polar_svd, polar_newton_plain
// and batch::polar against a polar built from Eigen's JacobiSVD (R = U V^T, S = V Sigma V^T, the
// textbook recipe), float and double, 1024 matrices in cache, three input families (the same
// pre-generated matrices for every library):
//   random         entries uniform in [-1, 1] (about half with det < 0);
//   stretch        Q V diag(1, s2, 1/kappa) V^T, kappa log-uniform in [1, 1e3], s2 in [1/kappa, 1];
//   near_rotation  a random rotation plus entries uniform in [-1e-3, 1e-3].
// glm::decompose (gtx/matrix_decompose) is listed as a reference only: it is a Gram-Schmidt (QR)
// split, not a polar decomposition, so its rotation is not the polar factor for sheared M.
// Accuracy beside each speed, max over the matrices (Frobenius norms): orth_err = |Q^T Q - I|,
// back_err = |M - Q S| / |M|, dist_err = |Q - Q_ref| where Q is the orthogonal polar factor
// (sign * rotation for rota, U V^T for Eigen, sign(det M) * R for glm) and Q_ref that of
// rota::polar_svd<long double>.
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <rota/batch.hpp>
#include <rota/interop/eigen.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>
#include <string>
#include <vector>

#include "common.hpp"

namespace {

using L = long double;
constexpr std::size_t count = 1024;

enum class family { random, stretch, near_rotation };
const char* family_name(family f) {
    switch (f) {
        case family::random:
            return "polar_random";
        case family::stretch:
            return "polar_stretch";
        default:
            return "polar_near_rotation";
    }
}

template <class T>
struct matrices {
    std::vector<rota::mat3<T>> m;
    std::vector<rota::mat3<L>> q_ref;  // orthogonal polar factors, polar_svd<long double>
};

template <class T>
const matrices<T>& data(family f) {
    static std::map<family, std::unique_ptr<matrices<T>>> cache;
    auto& slot = cache[f];
    if (!slot) {
        slot = std::make_unique<matrices<T>>();
        rota_bench::rng g(777 + static_cast<std::uint64_t>(f));
        const auto rotation = [&g] {
            for (;;) {
                const rota::quat<L> q{static_cast<L>(g.uniform(-1, 1)), static_cast<L>(g.uniform(-1, 1)),
                                      static_cast<L>(g.uniform(-1, 1)), static_cast<L>(g.uniform(-1, 1))};
                const L n2 = rota::length_squared(q);
                if (n2 > 1e-4L && n2 <= 1) return rota::to_mat3(q / std::sqrt(n2));
            }
        };
        for (std::size_t i = 0; i < count; ++i) {
            rota::mat3<L> m;
            if (f == family::random) {
                for (std::size_t c = 0; c < 3; ++c)
                    for (std::size_t r = 0; r < 3; ++r) m(r, c) = static_cast<L>(g.uniform(-1, 1));
            } else if (f == family::stretch) {
                const L kappa = std::pow(L(1e3), static_cast<L>(g.uniform()));
                const L s2 = std::pow(kappa, -static_cast<L>(g.uniform()));
                const rota::mat3<L> v = rotation();
                m = rotation() * v * rota::mat3<L>::diagonal({1, s2, 1 / kappa}) * rota::transpose(v);
            } else {
                m = rotation();
                for (std::size_t c = 0; c < 3; ++c)
                    for (std::size_t r = 0; r < 3; ++r) m(r, c) += static_cast<L>(g.uniform(-1e-3, 1e-3));
            }
            const rota::mat3<T> mt = rota::cast<T>(m);
            const rota::polar_result<L> p = rota::polar(rota::cast<L>(mt), rota::polar_method::svd);
            slot->m.push_back(mt);
            slot->q_ref.push_back(p.rotation * p.sign);
        }
    }
    return *slot;
}

// What every variant hands to the accuracy counters.
template <class T>
struct factors {
    rota::mat3<T> q;        // the orthogonal polar factor (det = sign det M)
    rota::mat3<T> stretch;  // S, with M = Q S
    bool has_stretch = true;
};

template <class T>
void report_accuracy(benchmark::State& state, const matrices<T>& d, const std::vector<factors<T>>& out) {
    double orth = 0, back = 0, dist = 0;
    const auto keep = [](double& slot, L v) { slot = static_cast<double>(v) > slot ? static_cast<double>(v) : slot; };
    bool any_stretch = false;
    for (std::size_t i = 0; i < count; ++i) {
        const rota::mat3<L> q = rota::cast<L>(out[i].q), m = rota::cast<L>(d.m[i]);
        keep(orth, rota::frobenius_norm(rota::transpose(q) * q - rota::mat3<L>::identity()));
        keep(dist, rota::frobenius_norm(q - d.q_ref[i]));
        if (out[i].has_stretch) {
            any_stretch = true;
            keep(back, rota::frobenius_norm(m - q * rota::cast<L>(out[i].stretch)) / rota::frobenius_norm(m));
        }
    }
    state.counters["orth_err"] = benchmark::Counter(orth);
    state.counters["dist_err"] = benchmark::Counter(dist);
    if (any_stretch) state.counters["back_err"] = benchmark::Counter(back);
}

// out[i] = f(x[i]) over the matrices converted once (outside the timing) by `to`; `factor` turns
// each result into factors afterwards, for the accuracy.
template <class T, class To, class F, class Factor>
void per_call(benchmark::State& state, family fam, To to, F f, Factor factor) {
    const matrices<T>& d = data<T>(fam);
    using M = decltype(to(d.m[0]));
    using R = decltype(f(to(d.m[0])));
    std::vector<M> x;
    for (const auto& m : d.m) x.push_back(to(m));
    std::vector<R> out(count);
    for (auto _ : state) {
        for (std::size_t i = 0; i < count; ++i) out[i] = f(x[i]);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(count));
    std::vector<factors<T>> fs;
    for (std::size_t i = 0; i < count; ++i) fs.push_back(factor(out[i], d.m[i]));
    report_accuracy(state, d, fs);
}

template <class T>
factors<T> from_rota(const rota::polar_result<T>& p, const rota::mat3<T>&) {
    return {p.rotation * p.sign, p.stretch};
}

// Eigen: the textbook polar from the SVD, R = U V^T and S = V Sigma V^T (R is orthogonal; det R =
// sign det M, as rota's sign * rotation).
template <class T>
struct eigen_polar {
    Eigen::Matrix<T, 3, 3> r, s;
};
template <class T>
eigen_polar<T> eigen_svd_polar(const Eigen::Matrix<T, 3, 3>& m) {
    const Eigen::JacobiSVD<Eigen::Matrix<T, 3, 3>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix<T, 3, 3> v = svd.matrixV();
    return {svd.matrixU() * v.transpose(), v * svd.singularValues().asDiagonal() * v.transpose()};
}

// glm::decompose on the 4x4 affine matrix: scale, orientation (a rotation), translation, skew,
// perspective. Its rotation is not the polar factor for sheared input (no S to compare).
template <class T>
struct glm_parts {
    glm::qua<T> orientation{};
    bool ok = false;
};
template <class T>
glm_parts<T> glm_decompose(const glm::mat<4, 4, T>& m) {
    glm::vec<3, T> scale, translation, skew;
    glm::vec<4, T> perspective;
    glm_parts<T> r;
    r.ok = glm::decompose(m, scale, r.orientation, translation, skew, perspective);
    return r;
}

template <class T>
void register_polar() {
    using rota_bench::add;
    using rota_bench::bench_name;
    using M = rota::mat3<T>;
    const char* s = rota_bench::scalar_name<T>();
    const auto same = [](const M& m) { return m; };
    for (const family f : {family::random, family::stretch, family::near_rotation}) {
        const char* op = family_name(f);
        add(bench_name(op, s, count, "rota"), [=](benchmark::State& st) {
            per_call<T>(
                st, f, same, [](const M& m) { return rota::polar(m); }, from_rota<T>);
        });
        add(bench_name(op, s, count, "rota_polar_svd"), [=](benchmark::State& st) {
            per_call<T>(
                st, f, same, [](const M& m) { return rota::polar(m, rota::polar_method::svd); }, from_rota<T>);
        });
        add(bench_name(op, s, count, "rota_newton_plain"), [=](benchmark::State& st) {
            per_call<T>(
                st, f, same, [](const M& m) { return rota::polar(m, rota::polar_method::unscaled_newton); },
                from_rota<T>);
        });
        add(bench_name(op, s, count, "rota_batch"), [=](benchmark::State& st) {
            const matrices<T>& d = data<T>(f);
            std::vector<rota::polar_result<T>> out(count);
            for (auto _ : st) {
                rota::batch::polar(d.m.data(), out.data(), count);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(count));
            std::vector<factors<T>> fs;
            for (std::size_t i = 0; i < count; ++i) fs.push_back(from_rota(out[i], d.m[i]));
            report_accuracy(st, d, fs);
        });
        add(bench_name(op, s, count, "eigen"), [=](benchmark::State& st) {
            per_call<T>(
                st, f, [](const M& m) { return rota::to_eigen(m); },
                [](const Eigen::Matrix<T, 3, 3>& m) { return eigen_svd_polar<T>(m); },
                [](const eigen_polar<T>& p, const M&) {
                    return factors<T>{rota::from_eigen(p.r), rota::from_eigen(p.s)};
                });
        });
        add(bench_name(op, s, count, "glm_decompose"), [=](benchmark::State& st) {
            per_call<T>(
                st, f, [](const M& m) { return rota::to_glm(rota::to_mat4(m, rota::vec3<T>{})); },
                [](const glm::mat<4, 4, T>& m) { return glm_decompose<T>(m); },
                [](const glm_parts<T>& p, const M& m) {
                    const T sign = rota::determinant(m) < T(0) ? T(-1) : T(1);
                    return factors<T>{rota::to_mat3(rota::from_glm(p.orientation)) * sign, M{}, false};
                });
        });
    }
}

const bool registered = [] {
    register_polar<float>();
    register_polar<double>();
    return true;
}();

}  // namespace
