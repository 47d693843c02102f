// SPDX-License-Identifier: MIT
// rota/config.hpp: the only header of rota that defines macros.
//
//   ROTA_FUNC     placed on every function: `inline` plus, under CUDA or HIP, `__host__ __device__`.
//                 Define it yourself before including rota to add other annotations. The few
//                 functions without it are host-only under CUDA (docs/cuda.md lists them).
//   ROTA_CONSTANT before the constants of class type that device code reads (the coordinate-system
//                 presets): `inline constexpr`, under nvcc `__device__ constexpr`.
//   ROTA_EXEC_CHECK_DISABLE  before the templates that call a type of the caller's (a random bit
//                 generator, a profile's callables, a deformer): nvcc's execution-space check is
//                 then made where the template is used, so a host-only std::mt19937 or lambda
//                 works from host code in a .cu file and is still refused in device code.
//   ROTA_KERNEL   ROTA_FUNC plus always_inline (g++, clang++), on the per-element kernels in
//                 rota/detail that batch.hpp runs per SIMD lane: a call left in a loop (GCC's -O2
//                 size limits keep large functions out of line) stops the loop from vectorising.
//   ROTA_SIMD_VECTORS  1 when the compilers' vector extensions are there (g++ >= 12 or clang++, not
//                 nvcc or hipcc): every SIMD path of rota is written with them, no intrinsics.
//   ROTA_SIMD_SSE2, ROTA_SIMD_NEON  1 when the translation unit targets SSE2 (every x86-64) or
//                 NEON (aarch64) and has vector extensions, else 0.
//   ROTA_SIMD_AVX2, ROTA_SIMD_AVX512  1 when the translation unit itself targets AVX2 + FMA
//                 (-march=x86-64-v3) or AVX-512 F/DQ/VL/BW (-march=x86-64-v4), else 0: batch.hpp
//                 then needs no run-time check for those levels.
//   ROTA_SIMD_DISPATCH  1 on x86-64 with vector extensions: batch.hpp also compiles its kernels
//                 for AVX2 and AVX-512 (ROTA_TARGET_AVX2, ROTA_TARGET_AVX512: the target and flatten
//                 attributes of those entry points) and picks one at run time (docs/bench.md).
//   ROTA_SIMD_PACKED4_FLOAT, ROTA_SIMD_PACKED4_DOUBLE
//                 1 when single calls may pack one quaternion into a 4-lane vector of the compilers'
//                 vector extensions (g++ or clang++; float where 16-byte vectors are native, SSE2 or
//                 NEON; double only with AVX's 32-byte vectors), else 0.
//   ROTA_SIMD_MAT3_INVERSE  1 where inverse(mat3f) uses registers: ROTA_SIMD_PACKED4_FLOAT with
//                 clang++ (g++ runs the scalar form faster), else 0.
//   ROTA_SIMD_MAT4_INVERSE  1 where inverse(mat4f) uses registers: ROTA_SIMD_PACKED4_FLOAT, else 0.
//   ROTA_DEVICE_PASS  1 while nvcc or hipcc compiles device code, else 0: no SIMD path exists there.
//                 Define ROTA_NO_SIMD to turn every SIMD path off (portable loops and plain scalar
//                 code everywhere; the results stay within the same bounds). Only rota/detail/simd.hpp
//                 reads these: it is the one door to ISA-specific code.
//   ROTA_HAS_BIT_CAST  1 when the compiler has __builtin_bit_cast in constant expressions (g++ >= 11,
//                 clang++ >= 9; not nvcc or its device pass), else 0: core/scalar.hpp then classifies
//                 NaN and infinity by their bits, which -ffast-math cannot fold away.
//   ROTA_UNROLL   before a loop in rota/detail: unroll it fully (fixed trip counts over register
//                 arrays, which GCC's -O2 would otherwise keep in memory); `#pragma unroll` in
//                 device code, nothing in the host pass of nvcc and hipcc (their front ends reject
//                 GCC's pragma).
//   ROTA_ASSERT   precondition checks, on by default unless NDEBUG is defined. Force them with
//                 ROTA_ENABLE_ASSERTS, remove them with ROTA_DISABLE_ASSERTS.
//                 A failed check calls ROTA_ASSERT_HANDLER(expression, message, file, line) when you
//                 define it (it may log and return: the function then goes on with its documented
//                 fallback result), otherwise rota prints the message to stderr and aborts.
//                 The handler must not throw: rota's functions are noexcept. In device code (the
//                 CUDA or HIP device pass) a failed check prints the same line with the device's
//                 printf and traps: the kernel stops and the host's next synchronising call returns
//                 an error (CUDA: cudaErrorLaunchFailure). ROTA_ASSERT_HANDLER, a host function, is
//                 not called there.
#pragma once

#ifndef ROTA_FUNC
#if defined(__CUDACC__) || defined(__HIPCC__)
#define ROTA_FUNC __host__ __device__ inline
#else
#define ROTA_FUNC inline
#endif
#endif

// Namespace-scope constants of class type (transform/basis.hpp's presets). Device code cannot read
// an ordinary constexpr object through a reference; nvcc lets both passes read a __device__ constexpr
// one (which has internal linkage: one copy per translation unit).
#if defined(__CUDACC__) && !defined(__clang__)
#define ROTA_CONSTANT __device__ constexpr
#else
#define ROTA_CONSTANT inline constexpr
#endif

// nvcc checks the execution space of every call in a __host__ __device__ template where the template
// is instantiated, also for host-only uses; this pragma moves the check to device code that uses it.
#if defined(__CUDACC__) && !defined(__clang__)
#define ROTA_EXEC_CHECK_DISABLE _Pragma("nv_exec_check_disable")
#else
#define ROTA_EXEC_CHECK_DISABLE
#endif

// Out of line even where the caller is flattened: the batch kernels' scalar fallbacks, which must
// give the scalar functions' bits and not be recompiled (with FMA contraction) inside an AVX2 or
// AVX-512 caller.
#if defined(__GNUC__)
#define ROTA_NOINLINE ROTA_FUNC __attribute__((noinline))
#else
#define ROTA_NOINLINE ROTA_FUNC
#endif

// The same for a lambda ([&](auto x) ROTA_KERNEL_LAMBDA { ... }): clang's flatten inlines only the
// calls written in the flattened function itself, so the batch kernels' chains are always_inline
// all the way down.
#if defined(__GNUC__)
#define ROTA_KERNEL_LAMBDA __attribute__((always_inline))
#else
#define ROTA_KERNEL_LAMBDA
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

// The widest floating-point type of this compilation pass: long double, except in device code, where
// nvcc and hipcc treat long double as double (and warn where it is spelled).
namespace rota::detail {
#if ROTA_DEVICE_PASS
using widest_float = double;
#else
using widest_float = long double;
#endif
}  // namespace rota::detail

// The compilers' vector extensions with __builtin_shufflevector (g++ >= 12, clang++), host code only
// (nvcc's front end is kept out of them in both of its passes).
#if !defined(ROTA_NO_SIMD) && !ROTA_DEVICE_PASS && !defined(__CUDACC__) && !defined(__HIPCC__) && defined(__GNUC__) && \
    defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define ROTA_SIMD_VECTORS 1
#endif
#endif
#ifndef ROTA_SIMD_VECTORS
#define ROTA_SIMD_VECTORS 0
#endif

#if ROTA_SIMD_VECTORS && defined(__SSE2__)
#define ROTA_SIMD_SSE2 1
#else
#define ROTA_SIMD_SSE2 0
#endif
#if ROTA_SIMD_VECTORS && defined(__ARM_NEON)
#define ROTA_SIMD_NEON 1
#else
#define ROTA_SIMD_NEON 0
#endif
#if ROTA_SIMD_VECTORS && defined(__AVX2__) && defined(__FMA__)
#define ROTA_SIMD_AVX2 1
#else
#define ROTA_SIMD_AVX2 0
#endif
#if ROTA_SIMD_AVX2 && defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#define ROTA_SIMD_AVX512 1
#else
#define ROTA_SIMD_AVX512 0
#endif

// Run-time dispatch of the batch kernels (x86-64): functions compiled for AVX2 and AVX-512 by
// target attributes, whatever the flags of the translation unit, chosen by a cached CPU check.
// Optimised builds only: at -O0 the compilers leave helpers of the kernels out of line, compiled
// for the translation unit's target, and a baseline function cannot exchange AVX registers with an
// AVX2 one (different calling conventions: wrong results and crashes). Unoptimised builds run the
// batch functions at the level their flags target.
#if ROTA_SIMD_VECTORS && (defined(__x86_64__) || defined(_M_X64)) && defined(__OPTIMIZE__)
#define ROTA_SIMD_DISPATCH 1
#if defined(__clang__)
#define ROTA_TARGET_AVX2 __attribute__((target("avx2,fma"), flatten))
#define ROTA_TARGET_AVX512 \
    __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma"), flatten, min_vector_width(512)))
#else
#define ROTA_TARGET_AVX2 __attribute__((target("avx2,fma"), flatten))
#define ROTA_TARGET_AVX512 \
    __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,prefer-vector-width=512"), flatten))
#endif
#else
#define ROTA_SIMD_DISPATCH 0
#define ROTA_TARGET_AVX2
#define ROTA_TARGET_AVX512
#endif

#if ROTA_SIMD_SSE2 || ROTA_SIMD_NEON
#define ROTA_SIMD_PACKED4_FLOAT 1
#else
#define ROTA_SIMD_PACKED4_FLOAT 0
#endif
#if ROTA_SIMD_PACKED4_FLOAT && defined(__AVX__)
#define ROTA_SIMD_PACKED4_DOUBLE 1
#else
#define ROTA_SIMD_PACKED4_DOUBLE 0
#endif
// inverse(mat3f) in registers for clang++ only: there it is as fast as the scalar code at -O2 and
// 25 % faster with AVX; g++ 12 schedules the register form 20-35 % slower than its scalar code
// (docs/bench.md, "The everyday operations"), so g++ keeps the scalar code.
#if ROTA_SIMD_PACKED4_FLOAT && defined(__clang__)
#define ROTA_SIMD_MAT3_INVERSE 1
#else
#define ROTA_SIMD_MAT3_INVERSE 0
#endif

// inverse(mat4f) in registers (the cofactor form of GLM's SSE path) wherever 16-byte float vectors are.
#if ROTA_SIMD_PACKED4_FLOAT
#define ROTA_SIMD_MAT4_INVERSE 1
#else
#define ROTA_SIMD_MAT4_INVERSE 0
#endif

#ifndef ROTA_HAS_BIT_CAST
#if defined(__has_builtin) && !ROTA_DEVICE_PASS && (!defined(__CUDACC__) || defined(__clang__))
#if __has_builtin(__builtin_bit_cast)
#define ROTA_HAS_BIT_CAST 1
#endif
#endif
#endif
#ifndef ROTA_HAS_BIT_CAST
#define ROTA_HAS_BIT_CAST 0
#endif

#if ROTA_DEVICE_PASS
#define ROTA_UNROLL _Pragma("unroll 16")
#elif defined(__GNUC__) && !defined(__CUDACC__) && !defined(__HIPCC__)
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
#if ROTA_DEVICE_PASS
// Device code: the message through the device printf (declared by the CUDA and HIP runtimes' own
// headers, which nvcc and hipcc include first), then a trap that ends the kernel.
namespace rota::detail {
__device__ inline void device_assert_failed(const char* expression, const char* message, const char* file,
                                            int line) noexcept {
    printf("%s:%d: %s (failed: %s)\n", file, line, message, expression);
#if defined(__CUDA_ARCH__)
    __trap();
#else
    __builtin_trap();
#endif
}
}  // namespace rota::detail
#define ROTA_ASSERT(condition, message) \
    ((condition) ? void(0) : ::rota::detail::device_assert_failed(#condition, message, __FILE__, __LINE__))
#elif defined(ROTA_ASSERT_HANDLER)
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
