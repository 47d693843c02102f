// SPDX-License-Identifier: MIT
// rota/config.hpp: the only header of rota that defines macros.
//
//   ROTA_FUNC     placed on every function: `inline` plus, under CUDA or HIP, `__host__ __device__`.
//                 Define it yourself before including rota to add other annotations.
//   ROTA_KERNEL   ROTA_FUNC plus always_inline (g++, clang++), on the per-element kernels in
//                 rota/detail that batch.hpp runs per SIMD lane: a call left in a loop (GCC's -O2
//                 size limits keep large functions out of line) stops the loop from vectorising.
//   ROTA_SIMD_AVX2  1 when batch.hpp compiles its explicit AVX2 path (g++ or clang++ targeting
//                 AVX2 and FMA, e.g. -march=x86-64-v3), else 0.
//   ROTA_SIMD_PACKED4_FLOAT, ROTA_SIMD_PACKED4_DOUBLE
//                 1 when single calls may pack one quaternion into a 4-lane vector of the compilers'
//                 vector extensions (g++ or clang++; float where 16-byte vectors are native, SSE2 or
//                 NEON; double only with AVX's 32-byte vectors), else 0.
//   ROTA_DEVICE_PASS  1 while nvcc or hipcc compiles device code, else 0: no SIMD path exists there.
//                 Define ROTA_NO_SIMD to turn every SIMD path off (portable loops and plain scalar
//                 code everywhere; the results stay within the same bounds). Only rota/detail/simd.hpp
//                 reads these: it is the one door to ISA-specific code.
//   ROTA_UNROLL   before a loop in rota/detail: unroll it fully (fixed trip counts over register
//                 arrays, which GCC's -O2 would otherwise keep in memory).
//   ROTA_ASSERT   precondition checks, on by default unless NDEBUG is defined. Force them with
//                 ROTA_ENABLE_ASSERTS, remove them with ROTA_DISABLE_ASSERTS.
//                 A failed check calls ROTA_ASSERT_HANDLER(expression, message, file, line) when you
//                 define it (it may log and return: the function then goes on with its documented
//                 fallback result), otherwise rota prints the message to stderr and aborts.
//                 The handler must not throw: rota's functions are noexcept.
#pragma once

#ifndef ROTA_FUNC
#if defined(__CUDACC__) || defined(__HIPCC__)
#define ROTA_FUNC __host__ __device__ inline
#else
#define ROTA_FUNC inline
#endif
#endif

#ifndef ROTA_KERNEL
#if defined(__GNUC__)
#define ROTA_KERNEL ROTA_FUNC __attribute__((always_inline))
#else
#define ROTA_KERNEL ROTA_FUNC
#endif
#endif

#if defined(__CUDA_ARCH__) || defined(__HIP_DEVICE_COMPILE__)
#define ROTA_DEVICE_PASS 1
#else
#define ROTA_DEVICE_PASS 0
#endif

#if !defined(ROTA_NO_SIMD) && !ROTA_DEVICE_PASS && defined(__GNUC__) && defined(__AVX2__) && defined(__FMA__)
#define ROTA_SIMD_AVX2 1
#else
#define ROTA_SIMD_AVX2 0
#endif

#if !defined(ROTA_NO_SIMD) && !ROTA_DEVICE_PASS && defined(__GNUC__) && (defined(__SSE2__) || defined(__ARM_NEON))
#define ROTA_SIMD_PACKED4_FLOAT 1
#else
#define ROTA_SIMD_PACKED4_FLOAT 0
#endif
#if ROTA_SIMD_PACKED4_FLOAT && defined(__AVX__)
#define ROTA_SIMD_PACKED4_DOUBLE 1
#else
#define ROTA_SIMD_PACKED4_DOUBLE 0
#endif

#if defined(__GNUC__)
#define ROTA_UNROLL _Pragma("GCC unroll 16")
#else
#define ROTA_UNROLL
#endif

#if !defined(ROTA_DISABLE_ASSERTS) && (defined(ROTA_ENABLE_ASSERTS) || !defined(NDEBUG))
#define ROTA_ASSERTS_ENABLED 1
#else
#define ROTA_ASSERTS_ENABLED 0
#endif

#if ROTA_ASSERTS_ENABLED
#ifdef ROTA_ASSERT_HANDLER
#define ROTA_ASSERT(condition, message) \
    ((condition) ? void(0) : ROTA_ASSERT_HANDLER(#condition, message, __FILE__, __LINE__))
#else
#include <cstdio>
#include <cstdlib>
namespace rota::detail {
[[noreturn]] inline void assert_failed(const char* expression, const char* message, const char* file,
                                       int line) noexcept {
    std::fprintf(stderr, "%s:%d: %s (failed: %s)\n", file, line, message, expression);
    std::abort();
}
}  // namespace rota::detail
#define ROTA_ASSERT(condition, message) \
    ((condition) ? void(0) : ::rota::detail::assert_failed(#condition, message, __FILE__, __LINE__))
#endif
#else
#define ROTA_ASSERT(condition, message) void(0)
#endif
