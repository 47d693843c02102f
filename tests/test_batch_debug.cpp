// SPDX-License-Identifier: MIT
// Tests of rota/batch.hpp in a debug build (-O0, tests/CMakeLists.txt): every batch operation at
// every level this machine has, on a few sizes. At -O0 nothing is inlined unless it is forced, and
// a helper left out of line is compiled for the baseline target: a lambda that takes or returns an
// AVX register then crosses an ABI boundary (batch::slerp crashed so at the AVX2 and AVX-512 levels
// before its lambdas were marked ROTA_KERNEL_LAMBDA). The results are compared with the scalar
// functions loosely here; test_batch and test_batch_ops check the bounds.
#include <cstddef>
#include <rota/batch.hpp>
#include <vector>

#include "support/batch_levels.hpp"
#include "support/test.hpp"

using namespace rota;
using rota_test::for_each_level;
using rota_test::rng;

TEST_CASE_TEMPLATE("batch operations run at every level in a debug build", T, float, double) {
    const T tol = T(1e-4);
    for_each_level([&] {
        rng g(0xdeb);
        for (const std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(33)}) {
            CAPTURE(n);
            std::vector<quat<T>> a(n), b(n), q(n);
            std::vector<vec3<T>> v(n), r(n), nrm(n), out_n(n);
            std::vector<mat3<T>> m(n), mo(n);
            std::vector<polar_result<T>> p(n);
            std::vector<T> t(n);
            for (std::size_t i = 0; i < n; ++i) {
                a[i] = g.unit_quat<T>();
                b[i] = g.unit_quat<T>();
                t[i] = g.uniform(T(0), T(1));
                v[i] = g.vec3_in(T(-1), T(1));
                nrm[i] = normalize(g.vec3_in(T(-1), T(1)));
                m[i] = to_mat3(a[i]) * T(2);
            }
            batch::slerp(a.data(), b.data(), t.data(), q.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(q[i], slerp(a[i], b[i], t[i]), tol));
            batch::slerp(a.data(), b.data(), T(0.3), q.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(q[i], slerp(a[i], b[i], T(0.3)), tol));
            batch::polar(m.data(), p.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(p[i].rotation, to_mat3(a[i]), tol));
            batch::rotate(a.data(), v.data(), r.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(r[i], rotate(a[i], v[i]), tol));
            batch::rotate(a[0], v.data(), r.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(r[i], rotate(a[0], v[i]), tol));
            const mat4<T> h = trs(vec3<T>{1, 2, 3}, a[0], vec3<T>{1, 2, 0.5});
            batch::transform_points(h, v.data(), r.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(r[i], transform_point(h, v[i]), tol));
            batch::transform_normals(h, nrm.data(), r.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(r[i], transform_normal(h, nrm[i]), tol));
            batch::to_mat3(a.data(), mo.data(), n);
            for (std::size_t i = 0; i < n; ++i) REQUIRE(approx_equal(mo[i], to_mat3(a[i]), tol));
            batch::to_quat(v.data(), euler_order::intrinsic_zyx, q.data(), n);
            for (std::size_t i = 0; i < n; ++i)
                REQUIRE(approx_equal(q[i], to_quat(v[i], euler_order::intrinsic_zyx), tol));
            const auto d = then(twist<T>{{T(0), T(0.7)}}, then(taper<T>{{T(1), T(0.2)}}, bend<T>{T(0.3)}));
            batch::deform(d, v.data(), nrm.data(), r.data(), out_n.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                REQUIRE(approx_equal(r[i], d.apply(v[i]), tol));
                REQUIRE(approx_equal(out_n[i], deform_normal(d, v[i], nrm[i]), tol));
            }
        }
    });
}
