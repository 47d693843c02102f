// SPDX-License-Identifier: MIT
// The everyday operations of issue 19 (bench/bench_core.cpp's list), each called over one fixed
// array of 256 float elements in its own out-of-line function run_<operation>(), for
// tests/perf/callgrind_guard.py: valgrind's callgrind counts the instructions of each run_ function
// (inclusive), a number that does not depend on the load of the machine. No timing here; the
// inputs come from a fixed integer generator, so every run executes the same instructions.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <rota/rota.hpp>

namespace {

constexpr std::size_t count = 256;

std::uint32_t state = 12345u;
float uniform(float lo, float hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<float>(state >> 8) * (1.0f / 16777216.0f);
}

struct inputs {
    rota::quatf a[count], b[count], raw[count];
    rota::mat3f r[count], r2[count], m3[count];
    rota::mat4f m4[count], m4b[count], m4i[count], affine[count];
    rota::vec3f v[count], s[count];
    rota::vec4f v4[count];
    float t[count];
};
inputs in;

// Outputs the compiler must produce (the runs store into them; main prints a checksum).
rota::mat3f out_m3[count];
rota::mat4f out_m4[count];
rota::vec3f out_v3[count];
rota::vec4f out_v4[count];
rota::quatf out_q[count];

rota::quatf random_unit() {
    for (;;) {
        const rota::quatf q{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        const float n2 = rota::length_squared(q);
        if (n2 > 1e-2f && n2 <= 1) return rota::normalize(q);
    }
}
rota::mat4f random_mat4() {
    rota::mat4f m;
    for (std::size_t c = 0; c < 4; ++c) m.col[c] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    return m;
}

void fill() {
    for (std::size_t i = 0; i < count; ++i) {
        in.a[i] = random_unit();
        in.b[i] = random_unit();
        in.raw[i] = random_unit() * uniform(0.5f, 2.0f);
        in.r[i] = rota::to_mat3(in.a[i]);
        in.r2[i] = rota::to_mat3(in.b[i]);
        in.m3[i] = rota::mat3f::from_cols({uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)},
                                          {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)},
                                          {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}) +
                   rota::mat3f::diagonal({3, 3, 3});
        in.m4[i] = random_mat4();
        in.m4b[i] = random_mat4();
        in.m4i[i] = random_mat4() + rota::mat4f::diagonal({4, 4, 4, 4});
        in.v[i] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        in.s[i] = {uniform(0.5f, 2), uniform(0.5f, 2), uniform(0.5f, 2)};
        in.v4[i] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
        in.t[i] = uniform(0, 1);
        in.affine[i] = rota::trs(rota::vec3f{uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)}, in.b[i], in.s[i]);
    }
}

#define ROTA_PERF_RUN(name, out, expression)                           \
    __attribute__((noinline)) void run_##name() {                      \
        for (std::size_t i = 0; i < count; ++i) out[i] = (expression); \
        __asm__ volatile("" : : "r"(out) : "memory");                  \
    }

ROTA_PERF_RUN(mat3_product, out_m3, in.r[i] * in.r2[i])
ROTA_PERF_RUN(mat4_product, out_m4, in.m4[i] * in.m4b[i])
ROTA_PERF_RUN(mat3_vec3, out_v3, in.r[i] * in.v[i])
ROTA_PERF_RUN(mat4_vec4, out_v4, in.m4[i] * in.v4[i])
ROTA_PERF_RUN(transform_point, out_v3, rota::transform_point(in.affine[i], in.v[i]))
ROTA_PERF_RUN(quat_product, out_q, in.a[i] * in.b[i])
ROTA_PERF_RUN(rotate, out_v3, rota::rotate(in.a[i], in.v[i]))
ROTA_PERF_RUN(quat_to_mat3, out_m3, rota::to_mat3(in.a[i]))
ROTA_PERF_RUN(mat3_to_quat, out_q, rota::to_quat(in.r[i]))
ROTA_PERF_RUN(quat_to_mat4, out_m4, rota::to_mat4(in.a[i]))
ROTA_PERF_RUN(trs, out_m4, rota::trs(in.v[i], in.a[i], in.s[i]))
ROTA_PERF_RUN(normalize, out_q, rota::normalize(in.raw[i]))
ROTA_PERF_RUN(nlerp, out_q, rota::nlerp(in.a[i], in.b[i], in.t[i]))
ROTA_PERF_RUN(mat3_inverse, out_m3, rota::inverse(in.m3[i]))
ROTA_PERF_RUN(mat4_inverse, out_m4, rota::inverse(in.m4i[i]))
ROTA_PERF_RUN(quat_inverse, out_q, rota::inverse(in.raw[i]))
ROTA_PERF_RUN(affine_inverse, out_m4, rota::affine_inverse(in.affine[i]))

}  // namespace

int main() {
    fill();
    run_mat3_product();
    run_mat4_product();
    run_mat3_vec3();
    run_mat4_vec4();
    run_transform_point();
    run_quat_product();
    run_rotate();
    run_quat_to_mat3();
    run_mat3_to_quat();
    run_quat_to_mat4();
    run_trs();
    run_normalize();
    run_nlerp();
    run_mat3_inverse();
    run_mat4_inverse();
    run_quat_inverse();
    run_affine_inverse();
    float sum = 0;
    for (std::size_t i = 0; i < count; ++i)
        sum += out_m3[i](0, 0) + out_m4[i](1, 1) + out_v3[i].x + out_v4[i].y + out_q[i].w;
    std::printf("checksum %g\n", static_cast<double>(sum));
    return 0;
}
