// SPDX-License-Identifier: MIT
// The element-wise batch operations (batch.hpp) against a GLM loop and an Eigen loop doing the same
// work on the same inputs, float and double, 1024 elements (in cache) and 16 Mi (streaming from
// memory; these rows also count bytes read plus written, to compare with memory/copy):
//   rotate          batch::rotate(q[i], v[i])       glm: q[i] * v[i]              eigen: q[i] * v[i]
//   rotate_one      batch::rotate(q, v[i])          glm: q * v[i]                 eigen: q * v[i]
//   transform_points batch::transform_points(m, p)  glm: vec3(m * vec4(p, 1))     eigen: Affine3 * p
//   transform_normals batch::transform_normals     glm: normalize(N * n), N = transpose(inverse(mat3(m)))
//                                                   eigen: (N * n).normalized()
//   to_mat3         batch::to_mat3(q)               glm: mat3_cast(q)             eigen: toRotationMatrix()
//   to_quat_euler   batch::to_quat(angles, zyx)     glm: quat(vec3 angles) (its own x-y-z order)
//                                                   eigen: AngleAxis z * y * x
//   deform_mesh     batch::deform(twist, then bend) of points and normals, 1 Mi vertices (2^20, out
//                   of cache), against rota's scalar deformer loop (GLM and Eigen have no
//                   deformers); bytes: points and normals read and written.
// Accuracy beside each speed: the max error (absolute, per component) against the same operation in
// long double (rota's scalar functions), over the first 2^16 outputs. The benchmark context names
// the batch level the dispatch took (rota_batch_level).
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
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
constexpr std::size_t out_of_cache = std::size_t(1) << 24;
constexpr std::size_t accuracy_sample = std::size_t(1) << 16;

template <class T>
struct inputs {
    std::vector<rota::quat<T>> q;
    std::vector<rota::vec3<T>> v;  // vectors, points, unit normals, angles in [-pi, pi]
    rota::mat4<T> m;               // a trs with non-uniform scale
};

template <class T>
const inputs<T>& data(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<inputs<T>>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<inputs<T>>();
        rota_bench::rng g(20261222);
        const auto unit = [&g] {
            for (;;) {
                const rota::quatd q{g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
                const double n2 = rota::length_squared(q);
                if (n2 > 1e-4 && n2 <= 1) return rota::cast<T>(q / std::sqrt(n2));
            }
        };
        slot->q.reserve(n);
        slot->v.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            slot->q.push_back(unit());
            slot->v.push_back(rota::cast<T>(rota::vec3d{g.uniform(-3, 3), g.uniform(-3, 3), g.uniform(-3, 3)}));
        }
        slot->m = rota::trs(rota::vec3<T>{1, -2, 3}, unit(), rota::vec3<T>{T(1.5), T(0.5), T(2)});
    }
    return *slot;
}

template <class R>
std::int64_t bytes_of(std::size_t n) {
    return static_cast<std::int64_t>(n * sizeof(R));
}

// The values of a vector, quaternion or matrix in long double.
template <class X>
std::array<L, 3> flat(const rota::vec3<X>& v) {
    return {L(v.x), L(v.y), L(v.z)};
}
template <class X>
std::array<L, 4> flat(const rota::quat<X>& q) {
    return {L(q.x), L(q.y), L(q.z), L(q.w)};
}
template <class X>
std::array<L, 9> flat(const rota::mat3<X>& m) {
    std::array<L, 9> r{};
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 3; ++k) r[3 * c + k] = L(m(k, c));
    return r;
}

// Items, bytes (out of cache) and the max error of out[i] (converted back to rota by `from`)
// against reference(i) over the first accuracy_sample elements.
template <class T, class Out, class From, class Reference>
void finish(benchmark::State& state, std::size_t n, std::int64_t bytes_per_element, const std::vector<Out>& out,
            From from, Reference reference) {
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
    if (n == out_of_cache)
        state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n) *
                                bytes_per_element);
    double worst = 0, sum = 0;
    const std::size_t m = n < accuracy_sample ? n : accuracy_sample;
    for (std::size_t i = 0; i < m; ++i) {
        const auto a = flat(from(out[i]));
        const auto b = flat(reference(i));
        double e = 0;
        for (std::size_t k = 0; k < a.size(); ++k) e = std::fmax(e, static_cast<double>(std::fabs(a[k] - b[k])));
        worst = std::fmax(worst, e);
        sum += e;
    }
    rota_bench::report_error(state, worst, m > 0 ? sum / static_cast<double>(m) : 0);
}

template <class T>
void register_batch() {
    using rota_bench::add;
    using rota_bench::bench_name;
    using Q = rota::quat<T>;
    using V = rota::vec3<T>;
    using GV = glm::vec<3, T>;
    using GQ = glm::qua<T>;
    using EV = Eigen::Matrix<T, 3, 1>;
    using EQ = Eigen::Quaternion<T>;
    const char* s = rota_bench::scalar_name<T>();
    const auto same_v = [](const V& v) { return v; };
    const auto from_glm_v = [](const GV& v) { return rota::from_glm(v); };
    const auto from_eigen_v = [](const EV& v) { return rota::from_eigen(v); };
    for (const std::size_t n : {in_cache, out_of_cache}) {
        const auto ref_rotate = [n](std::size_t i) {
            const inputs<T>& d = data<T>(n);
            return rota::rotate(rota::cast<L>(d.q[i]), rota::cast<L>(d.v[i]));
        };
        const auto ref_rotate_one = [n](std::size_t i) {
            const inputs<T>& d = data<T>(n);
            return rota::rotate(rota::cast<L>(d.q[0]), rota::cast<L>(d.v[i]));
        };
        // ---- rotate
        add(bench_name("rotate", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<V> out(n);
            for (auto _ : st) {
                rota::batch::rotate(d.q.data(), d.v.data(), out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, bytes_of<Q>(1) + 2 * bytes_of<V>(1), out, same_v, ref_rotate);
        });
        add(bench_name("rotate", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<GQ> q;
            std::vector<GV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) q.push_back(rota::to_glm(d.q[i])), v.push_back(rota::to_glm(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = q[i] * v[i];
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, bytes_of<Q>(1) + 2 * bytes_of<V>(1), out, from_glm_v, ref_rotate);
        });
        add(bench_name("rotate", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<EQ> q;
            std::vector<EV> v, out(n);
            for (std::size_t i = 0; i < n; ++i)
                q.push_back(rota::to_eigen(d.q[i])), v.push_back(rota::to_eigen(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = q[i] * v[i];
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, bytes_of<Q>(1) + 2 * bytes_of<V>(1), out, from_eigen_v, ref_rotate);
        });
        // ---- rotate_one
        add(bench_name("rotate_one", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<V> out(n);
            for (auto _ : st) {
                rota::batch::rotate(d.q[0], d.v.data(), out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, same_v, ref_rotate_one);
        });
        add(bench_name("rotate_one", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            const GQ q = rota::to_glm(d.q[0]);
            std::vector<GV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_glm(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = q * v[i];
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_glm_v, ref_rotate_one);
        });
        add(bench_name("rotate_one", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            const EQ q = rota::to_eigen(d.q[0]);
            std::vector<EV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_eigen(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = q * v[i];
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_eigen_v, ref_rotate_one);
        });
        // ---- transform_points
        const auto ref_point = [n](std::size_t i) {
            const inputs<T>& d = data<T>(n);
            return rota::transform_point(rota::cast<L>(d.m), rota::cast<L>(d.v[i]));
        };
        add(bench_name("transform_points", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<V> out(n);
            for (auto _ : st) {
                rota::batch::transform_points(d.m, d.v.data(), out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, same_v, ref_point);
        });
        add(bench_name("transform_points", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            const glm::mat<4, 4, T> m = rota::to_glm(d.m);
            std::vector<GV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_glm(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = GV(m * glm::vec<4, T>(v[i], T(1)));
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_glm_v, ref_point);
        });
        add(bench_name("transform_points", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            Eigen::Transform<T, 3, Eigen::Affine> m;
            m.matrix() = rota::to_eigen(d.m);
            std::vector<EV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_eigen(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = m * v[i];
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_eigen_v, ref_point);
        });
        // ---- transform_normals
        const auto ref_normal = [n](std::size_t i) {
            const inputs<T>& d = data<T>(n);
            return rota::transform_normal(rota::cast<L>(d.m), rota::cast<L>(d.v[i]));
        };
        add(bench_name("transform_normals", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<V> out(n);
            for (auto _ : st) {
                rota::batch::transform_normals(d.m, d.v.data(), out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, same_v, ref_normal);
        });
        add(bench_name("transform_normals", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            const glm::mat<3, 3, T> nm = glm::transpose(glm::inverse(glm::mat<3, 3, T>(rota::to_glm(d.m))));
            std::vector<GV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_glm(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = glm::normalize(nm * v[i]);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_glm_v, ref_normal);  // det > 0: the same normals
        });
        add(bench_name("transform_normals", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            const Eigen::Matrix<T, 3, 3> nm = rota::to_eigen(rota::linear_part(d.m)).inverse().transpose();
            std::vector<EV> v, out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_eigen(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = (nm * v[i]).normalized();
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, 2 * bytes_of<V>(1), out, from_eigen_v, ref_normal);
        });
        // ---- to_mat3
        const auto ref_mat3 = [n](std::size_t i) { return rota::to_mat3(rota::cast<L>(data<T>(n).q[i])); };
        add(bench_name("to_mat3", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<rota::mat3<T>> out(n);
            for (auto _ : st) {
                rota::batch::to_mat3(d.q.data(), out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(
                st, n, bytes_of<Q>(1) + bytes_of<rota::mat3<T>>(1), out, [](const rota::mat3<T>& m) { return m; },
                ref_mat3);
        });
        add(bench_name("to_mat3", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<GQ> q;
            std::vector<glm::mat<3, 3, T>> out(n);
            for (std::size_t i = 0; i < n; ++i) q.push_back(rota::to_glm(d.q[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = glm::mat3_cast(q[i]);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(
                st, n, bytes_of<Q>(1) + bytes_of<rota::mat3<T>>(1), out,
                [](const glm::mat<3, 3, T>& m) { return rota::from_glm(m); }, ref_mat3);
        });
        add(bench_name("to_mat3", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<EQ> q;
            std::vector<Eigen::Matrix<T, 3, 3>> out(n);
            for (std::size_t i = 0; i < n; ++i) q.push_back(rota::to_eigen(d.q[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = q[i].toRotationMatrix();
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(
                st, n, bytes_of<Q>(1) + bytes_of<rota::mat3<T>>(1), out,
                [](const Eigen::Matrix<T, 3, 3>& m) { return rota::from_eigen(m); }, ref_mat3);
        });
        // ---- to_quat of Euler angles (each library its own convention: the cost is the same)
        const auto ref_euler = [n](std::size_t i) {
            return rota::to_quat(rota::cast<L>(data<T>(n).v[i]), rota::euler_order::intrinsic_zyx);
        };
        const auto canonical_error_free = [](const Q& q) { return q; };
        add(bench_name("to_quat_euler", s, n, "rota_batch"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<Q> out(n);
            for (auto _ : st) {
                rota::batch::to_quat(d.v.data(), rota::euler_order::intrinsic_zyx, out.data(), n);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(st, n, bytes_of<V>(1) + bytes_of<Q>(1), out, canonical_error_free, ref_euler);
        });
        add(bench_name("to_quat_euler", s, n, "glm"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<GV> v;
            std::vector<GQ> out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_glm(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i) out[i] = GQ(v[i]);
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            // GLM's order is extrinsic x-y-z: its reference is that order's quaternion.
            const auto ref_glm = [n](std::size_t i) {
                return rota::to_quat(rota::cast<L>(data<T>(n).v[i]), rota::euler_order::extrinsic_xyz);
            };
            finish<T>(
                st, n, bytes_of<V>(1) + bytes_of<Q>(1), out, [](const GQ& q) { return rota::from_glm(q); }, ref_glm);
        });
        add(bench_name("to_quat_euler", s, n, "eigen"), [=](benchmark::State& st) {
            const inputs<T>& d = data<T>(n);
            std::vector<EV> v;
            std::vector<EQ> out(n);
            for (std::size_t i = 0; i < n; ++i) v.push_back(rota::to_eigen(d.v[i]));
            for (auto _ : st) {
                for (std::size_t i = 0; i < n; ++i)
                    out[i] = Eigen::AngleAxis<T>(v[i].x(), EV::UnitZ()) * Eigen::AngleAxis<T>(v[i].y(), EV::UnitY()) *
                             Eigen::AngleAxis<T>(v[i].z(), EV::UnitX());
                benchmark::DoNotOptimize(out.data());
                benchmark::ClobberMemory();
            }
            finish<T>(
                st, n, bytes_of<V>(1) + bytes_of<Q>(1), out, [](const EQ& q) { return rota::from_eigen(q); },
                ref_euler);
        });
    }
}

// Twist then bend, points and normals, in place as a mesh would be (restored from a copy outside
// the timing: the same input every iteration).
template <class T>
void register_deform() {
    using V = rota::vec3<T>;
    const char* s = rota_bench::scalar_name<T>();
    constexpr std::size_t n = std::size_t(1) << 20;
    const auto deformer = rota::then(rota::twist<T>{{T(0), T(0.8)}, rota::deform_axis::z},
                                     rota::bend<T>{T(0.3), rota::deform_axis::z, rota::deform_axis::x});
    const auto ref = [n, deformer](std::size_t i) {
        const auto dl = rota::then(rota::twist<L>{{L(0), L(T(0.8))}, rota::deform_axis::z},
                                   rota::bend<L>{L(T(0.3)), rota::deform_axis::z, rota::deform_axis::x});
        (void)deformer;
        return dl.apply(rota::cast<L>(data<T>(n).v[i]));
    };
    const auto run = [=](benchmark::State& st, bool batch) {
        const inputs<T>& d = data<T>(n);
        std::vector<V> normals(n);
        for (std::size_t i = 0; i < n; ++i)
            normals[i] = rota::normalize(d.q[i].x == T(0) ? V{0, 0, 1} : rota::vector_part(d.q[i]));
        std::vector<V> points = d.v, out_n = normals;
        for (auto _ : st) {
            if (batch) {
                rota::batch::deform(deformer, points.data(), normals.data(), points.data(), out_n.data(), n);
            } else {
                for (std::size_t i = 0; i < n; ++i) {
                    const V p = points[i];
                    out_n[i] = rota::deform_normal(deformer, p, normals[i]);
                    points[i] = deformer.apply(p);
                }
            }
            benchmark::DoNotOptimize(points.data());
            benchmark::ClobberMemory();
            st.PauseTiming();
            points = d.v;
            st.ResumeTiming();
        }
        std::vector<V> once = d.v, once_n = normals;
        rota::batch::deform(deformer, once.data(), normals.data(), once.data(), once_n.data(), n);
        if (!batch)
            for (std::size_t i = 0; i < n; ++i) once[i] = deformer.apply(d.v[i]);
        finish<T>(
            st, n, 4 * bytes_of<V>(1), once, [](const V& v) { return v; }, ref);
        st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(n) * 4 *
                             bytes_of<V>(1));
    };
    rota_bench::add(rota_bench::bench_name("deform_mesh", s, n, "rota_batch"), [=](benchmark::State& st) {
        run(st, true);
    })->Unit(benchmark::kMillisecond);
    rota_bench::add(rota_bench::bench_name("deform_mesh", s, n, "rota_scalar"), [=](benchmark::State& st) {
        run(st, false);
    })->Unit(benchmark::kMillisecond);
}

const bool registered = [] {
    benchmark::AddCustomContext("rota_batch_level", rota::batch::level_name(rota::batch::active_level()));
    register_batch<float>();
    register_batch<double>();
    register_deform<float>();
    register_deform<double>();
    return true;
}();

}  // namespace
