// SPDX-License-Identifier: MIT
// rota/detail/simd.hpp: the one door to ISA-specific code. Every kernel that can run on SIMD
// registers includes this header and nothing ISA-specific itself; which implementations exist is
// decided here, from config.hpp's ROTA_SIMD_* macros (the only place that reads the compiler's
// target macros, and where ROTA_NO_SIMD and the CUDA/HIP device pass turn everything off):
//   packed4<T>   one quaternion in one vector register, for single calls (simd_packed.hpp):
//                float with SSE2 or NEON, double with AVX; has_packed4<T> says where.
//   simd_of<T>   the register type of batch.hpp's explicit x86-64-v3 path (simd_avx2.hpp: 8 floats
//                or 4 doubles), defined only where simd_avx2 is true.
// Without them the kernels run on plain scalars (quat<T>), which is also how the portable batch
// loops run them (compilers vectorise those loops themselves). Not public API.
#pragma once

#include <type_traits>

#include "../config.hpp"

namespace rota::detail {
template <class T>
struct has_packed4 : std::false_type {};
template <class T>
struct packed4;
template <class T>
struct simd_of;
inline constexpr bool simd_avx2 = ROTA_SIMD_AVX2 != 0;
}  // namespace rota::detail

#if ROTA_SIMD_PACKED4_FLOAT
#include "simd_packed.hpp"
#endif
#if ROTA_SIMD_AVX2
#include "simd_avx2.hpp"
#endif
