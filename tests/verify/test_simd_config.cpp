// SPDX-License-Identifier: MIT
// ROTA_NO_SIMD turns off every SIMD path of rota, the single-call packed slerp as well as batch.hpp's
// AVX2 path (config.hpp); without it, the capability macros follow the target. Compiled in every
// configuration (the checks are static_asserts), and run: the packed and scalar single calls give the
// same slerp to the kernel's bound either way.
#include <doctest/doctest.h>

#include <rota/batch.hpp>
#include <rota/rota.hpp>

#if defined(ROTA_NO_SIMD)
static_assert(ROTA_SIMD_PACKED4_FLOAT == 0 && ROTA_SIMD_PACKED4_DOUBLE == 0 && ROTA_SIMD_MAT3_INVERSE == 0 &&
                  ROTA_SIMD_MAT4_INVERSE == 0 && ROTA_SIMD_AVX2 == 0,
              "ROTA_NO_SIMD leaves a SIMD capability macro on");
static_assert(!rota::detail::has_packed4<float>::value && !rota::detail::has_packed4<double>::value,
              "ROTA_NO_SIMD leaves the packed single-call slerp on");
#else
#if defined(__SSE2__) || defined(__ARM_NEON)
static_assert(ROTA_SIMD_PACKED4_FLOAT == 1 && rota::detail::has_packed4<float>::value,
              "the packed single-call slerp is off on a target with 4-lane float vectors");
#endif
#if defined(__AVX2__) && defined(__FMA__)
static_assert(ROTA_SIMD_AVX2 == 1, "ROTA_SIMD_AVX2 is off on an AVX2 + FMA target");
#endif
#endif

TEST_CASE("the single-call slerp in this configuration (packed or scalar) is within its bound of the long double one") {
    const rota::quatf a = rota::normalize(rota::quatf{0.3f, -0.2f, 0.5f, 0.8f}),
                      b = rota::normalize(rota::quatf{-0.1f, 0.7f, 0.2f, 0.6f});
    const rota::quat<long double> e =
        rota::slerp(rota::normalize(rota::cast<long double>(a)), rota::normalize(rota::cast<long double>(b)), 0.3L);
    const rota::quatf s = rota::slerp(a, b, 0.3f);
    // docs/interpolation.md's per-component bound, 18 u (|f1 a_i| + |f2 b_i|) + u <= 37 u here.
    CHECK(static_cast<long double>(rota::angle_between(rota::cast<long double>(s), e)) <= 74 * 6e-8L);
}
