// SPDX-License-Identifier: MIT
// rota/config.hpp: the only header of rota that defines macros.
//
//   ROTA_FUNC     placed on every function: `inline` plus, under CUDA or HIP, `__host__ __device__`.
//                 Define it yourself before including rota to add other annotations.
//   ROTA_KERNEL   ROTA_FUNC plus always_inline (g++, clang++), on the per-element kernels in
//                 rota/detail that batch.hpp runs per SIMD lane: a call left in a loop (GCC's -O2
//                 size limits keep large functions out of line) stops the loop from vectorising.
//   ROTA_SIMD_AVX2  1 when batch.hpp compiles its explicit AVX2 path (g++ or clang++ targeting
//                 AVX2 and FMA, e.g. -march=x86-64-v3), else 0. Define ROTA_NO_SIMD to keep the
//                 portable loops only (the results stay within the same bounds).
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

#if !defined(ROTA_NO_SIMD) && defined(__AVX2__) && defined(__FMA__) && defined(__GNUC__)
#define ROTA_SIMD_AVX2 1
#else
#define ROTA_SIMD_AVX2 0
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
