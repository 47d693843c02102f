// SPDX-License-Identifier: MIT
// The batch levels for the batch tests: run a check at every level this CPU supports, and the
// register width of the active one.
#pragma once

#include <cstddef>
#include <rota/batch.hpp>
#include <string>

#include <doctest/doctest.h>

namespace rota_test {

// The register width of T at the active level (0: the portable loops).
template <class T>
std::size_t level_width() {
    using rota::batch::level;
    switch (rota::batch::active_level()) {
        case level::avx512:
            return rota::detail::register_width<level::avx512, T>;
        case level::avx2:
            return rota::detail::register_width<level::avx2, T>;
        case level::sse2:
            return rota::detail::register_width<level::sse2, T>;
        case level::neon:
            return rota::detail::register_width<level::neon, T>;
        default:
            return 0;
    }
}

// Runs f at every level this CPU supports (batch::force_level), naming the level in failures.
template <class F>
void for_each_level(F f) {
    using rota::batch::level;
    for (const level l : {level::portable, level::sse2, level::neon, level::avx2, level::avx512}) {
        rota::batch::force_level(l);
        if (rota::batch::active_level() != l) continue;  // not supported here (lowered): done at a lower level
        const std::string name = rota::batch::level_name(l);
        CAPTURE(name);
        f();
    }
    rota::batch::reset_level();
}

}  // namespace rota_test
