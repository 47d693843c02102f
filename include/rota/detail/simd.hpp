// SPDX-License-Identifier: MIT
// rota/detail/simd.hpp: the one door to ISA-specific code. Every kernel that can run on SIMD
// registers includes this header and nothing ISA-specific itself; which implementations exist is
// decided here, from config.hpp's ROTA_SIMD_* macros (the only place that reads the compiler's
// target macros, and where ROTA_NO_SIMD and the CUDA/HIP device pass turn everything off):
//   packed4<T>        one quaternion in one vector register, for single calls (simd_packed.hpp):
//                     float with SSE2 or NEON, double with AVX; has_packed4<T> says where.
//   simd4::           one quaternion or one matrix column per 16-byte register for the single
//                     calls of core/ (simd_core.hpp: products, conversions, normalize, inverses),
//                     where ROTA_SIMD_PACKED4_FLOAT; the core headers include it themselves (the
//                     rest of this door needs core), through nothing but config.hpp and scalar.hpp.
//   vlanes<T, N>      N lanes in one vector register of the compilers' vector extensions
//                     (simd_lanes.hpp), and vector_path<T, N>, the loads and stores of batch.hpp's
//                     register paths.
//   batch_level       the instruction sets batch.hpp has kernels for, register_width<L, T> the
//                     lanes of T per register at each, compiled_level the best level the
//                     translation unit targets, and cpu_level() the best level of the running CPU
//                     (x86-64: a cached check of CPUID and the OS's saved register state).
// Without vector extensions every kernel runs on plain scalars (quat<T>), which is also how the
// portable batch loops run them (compilers vectorise those loops themselves). Not public API.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "../config.hpp"

namespace rota::detail {

template <class T>
struct has_packed4 : std::false_type {};
template <class T>
struct packed4;
// Defined by simd_lanes.hpp where the build has vector extensions; declared everywhere, so that
// kernels can name them in branches that only those builds take.
template <class T, std::size_t N>
struct vector_path;
template <class T, std::size_t N>
struct vlanes;
template <std::size_t K, class T, std::size_t N>
void load_fields(const T* records, vlanes<T, N>* fields) noexcept;
template <std::size_t K, class T, std::size_t N>
void store_fields(const vlanes<T, N>* fields, T* records) noexcept;
template <std::size_t Fields>
void load_records(const float* records, float* const (&rows)[Fields]) noexcept;
template <std::size_t Fields>
void store_records(const float* const (&rows)[Fields], float* records) noexcept;

// The instruction sets of batch.hpp's kernels, in increasing order. `portable` is the plain C++
// loops, vectorised by the compiler for whatever the translation unit targets (SSE2 on baseline
// x86-64, NEON on aarch64); the other levels run on explicit registers.
enum class batch_level : int { portable = 0, sse2 = 1, neon = 2, avx2 = 3, avx512 = 4 };

// Whether code compiled for level L has hardware FMA, whatever the translation unit's flags.
template <batch_level L>
inline constexpr bool level_has_fma = L == batch_level::avx2 || L == batch_level::avx512;

// Lanes of T per register at level L (0: that level runs the portable loops for T).
template <batch_level L, class T>
inline constexpr std::size_t register_width = !(std::is_same_v<T, float> || std::is_same_v<T, double>) ? 0
                                              : L == batch_level::avx512                               ? 64 / sizeof(T)
                                              : L == batch_level::avx2                                 ? 32 / sizeof(T)
                                              : (L == batch_level::sse2 || L == batch_level::neon)     ? 16 / sizeof(T)
                                                                                                       : 0;

// The best level the translation unit's own flags give.
inline constexpr batch_level compiled_level = ROTA_SIMD_AVX512 ? batch_level::avx512
                                              : ROTA_SIMD_AVX2 ? batch_level::avx2
                                              : ROTA_SIMD_SSE2 ? batch_level::sse2
                                              : ROTA_SIMD_NEON ? batch_level::neon
                                                               : batch_level::portable;

}  // namespace rota::detail

#if ROTA_SIMD_PACKED4_FLOAT
#include "simd_core.hpp"
#include "simd_packed.hpp"
#endif
#if ROTA_SIMD_VECTORS
#include "simd_lanes.hpp"
#endif

namespace rota::detail {

// The best level the running CPU and OS support (compiled_level where there is no run-time
// dispatch). On x86-64: AVX-512 F, DQ, VL and BW; AVX2 with FMA; SSE2 (baseline). The compilers'
// __builtin_cpu_supports also checks that the OS saves the wide registers (XGETBV).
inline batch_level cpu_level() noexcept {
#if ROTA_SIMD_DISPATCH
    static const batch_level level = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
            __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
            __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
            return batch_level::avx512;
        if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return batch_level::avx2;
        return batch_level::sse2;
    }();
    return level > compiled_level ? level : compiled_level;
#else
    return compiled_level;
#endif
}

// Whether this build has kernels for `level` on this architecture (x86-64: portable, sse2, avx2,
// avx512; aarch64: portable, neon), and the best such level that is at most `wanted` and that the
// CPU supports: what a request for `wanted` runs at (neon on x86-64 runs sse2, avx2 on ARM neon).
inline bool batch_level_built(batch_level level) noexcept {
    switch (level) {
        case batch_level::portable:
            return true;
        case batch_level::sse2:
            return ROTA_SIMD_SSE2 != 0;
        case batch_level::neon:
            return ROTA_SIMD_NEON != 0;
        case batch_level::avx2:
            return ROTA_SIMD_DISPATCH || ROTA_SIMD_AVX2;
        case batch_level::avx512:
            return ROTA_SIMD_DISPATCH || ROTA_SIMD_AVX512;
    }
    return false;
}
inline batch_level usable_batch_level(batch_level wanted) noexcept {
    const int best = static_cast<int>(cpu_level());
    for (int l = static_cast<int>(wanted) < best ? static_cast<int>(wanted) : best; l > 0; --l)
        if (batch_level_built(static_cast<batch_level>(l))) return static_cast<batch_level>(l);
    return batch_level::portable;
}

// The level named `name` ("portable", "sse2", "neon", "avx2", "avx512"), or -1.
inline int batch_level_from_name(const char* name) noexcept {
    const char* const names[] = {"portable", "sse2", "neon", "avx2", "avx512"};
    for (int i = 0; i < 5; ++i)
        if (std::strcmp(name, names[i]) == 0) return i;
    return -1;
}
inline const char* batch_level_name(batch_level level) noexcept {
    const char* const names[] = {"portable", "sse2", "neon", "avx2", "avx512"};
    return names[static_cast<int>(level)];
}

// The level the batch functions run at: the CPU's best, lowered by the environment variable
// ROTA_BATCH_LEVEL (read once) or by batch::force_level. The one piece of global state in rota:
// a cached CPU check and a setting that only lowers it.
inline std::atomic<int>& forced_batch_level() noexcept {
    static std::atomic<int> forced{-1};
    return forced;
}
inline batch_level default_batch_level() noexcept {
    static const batch_level level = [] {
        const batch_level best = cpu_level();
        const char* env = std::getenv("ROTA_BATCH_LEVEL");
        const int wanted = env ? batch_level_from_name(env) : -1;
        return wanted >= 0 ? usable_batch_level(static_cast<batch_level>(wanted)) : best;
    }();
    return level;
}
inline batch_level active_batch_level() noexcept {
    const int forced = forced_batch_level().load(std::memory_order_relaxed);
    return forced >= 0 ? static_cast<batch_level>(forced) : default_batch_level();
}

// Runs f(level_constant<L>{}) for the best level L <= `level` that this build has kernels for,
// through an entry point compiled for L's instruction set (ROTA_TARGET_*: target and flatten, so
// that everything f calls is compiled for it too), whatever the translation unit targets.
template <batch_level L>
struct level_constant {
    static constexpr batch_level value = L;
};
template <class F>
ROTA_TARGET_AVX512 inline void run_at_avx512(const F& f) noexcept {
    f(level_constant<batch_level::avx512>{});
}
template <class F>
ROTA_TARGET_AVX2 inline void run_at_avx2(const F& f) noexcept {
    f(level_constant<batch_level::avx2>{});
}
template <class F>
inline void run_at_level(const F& f, batch_level level = active_batch_level()) noexcept {
    if constexpr (ROTA_SIMD_DISPATCH || ROTA_SIMD_AVX512) {
        if (level >= batch_level::avx512) return run_at_avx512(f);
    }
    if constexpr (ROTA_SIMD_DISPATCH || ROTA_SIMD_AVX2) {
        if (level >= batch_level::avx2) return run_at_avx2(f);
    }
    if constexpr (ROTA_SIMD_NEON) {
        if (level >= batch_level::neon) return f(level_constant<batch_level::neon>{});
    }
    if constexpr (ROTA_SIMD_SSE2) {
        if (level >= batch_level::sse2) return f(level_constant<batch_level::sse2>{});
    }
    f(level_constant<batch_level::portable>{});
}

}  // namespace rota::detail
