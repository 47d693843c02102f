// SPDX-License-Identifier: MIT
// rota/detail/batch_block.hpp: the block size of batch.hpp's portable loops, shared by
// batch_slerp.hpp and batch_polar.hpp.
#pragma once

#include <cstddef>
#include <type_traits>

namespace rota::detail {

// Lanes per block: 128 bytes of each component (32 floats, 16 doubles: four AVX2 registers), which
// measured faster than 64 and 32 bytes (more independent work per loop, fewer loop overheads).
template <class T>
inline constexpr std::size_t batch_lanes = 128 / sizeof(T);

template <class T>
inline constexpr bool batch_vectorised = std::is_same_v<T, float> || std::is_same_v<T, double>;

}  // namespace rota::detail
