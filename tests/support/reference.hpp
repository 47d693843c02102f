// SPDX-License-Identifier: MIT
// long double reference computations for error bounds: determinants, the permanent of |M| (the
// scale of a determinant's rounding error) and cofactors, by Laplace expansion.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <rota/core/mat.hpp>

namespace rota_test {

template <std::size_t N>
using square_ld = std::array<std::array<long double, N>, N>;

template <class M>
square_ld<M::dimension> to_ld(const M& m) {
    square_ld<M::dimension> a{};
    for (std::size_t r = 0; r < M::dimension; ++r)
        for (std::size_t c = 0; c < M::dimension; ++c) a[r][c] = static_cast<long double>(m(r, c));
    return a;
}

// The matrix without row `skip_r` and column `skip_c`.
template <std::size_t N>
square_ld<N - 1> minor_of(const square_ld<N>& a, std::size_t skip_r, std::size_t skip_c) {
    square_ld<N - 1> m{};
    for (std::size_t r = 0, i = 0; r < N; ++r) {
        if (r == skip_r) continue;
        for (std::size_t c = 0, j = 0; c < N; ++c) {
            if (c == skip_c) continue;
            m[i][j++] = a[r][c];
        }
        ++i;
    }
    return m;
}

// det(a) if `absolute` is false; otherwise the permanent of |a|, i.e. the sum of |products| the
// determinant adds up, which scales the rounding error of any expansion of it.
template <std::size_t N>
long double expand(const square_ld<N>& a, bool absolute) {
    if constexpr (N == 1) {
        return absolute ? std::abs(a[0][0]) : a[0][0];
    } else {
        long double sum = 0;
        for (std::size_t c = 0; c < N; ++c) {
            const long double term = a[0][c] * expand(minor_of(a, 0, c), absolute);
            sum += absolute ? std::abs(term) : ((c % 2) ? -term : term);
        }
        return sum;
    }
}

template <std::size_t N>
long double determinant_ld(const square_ld<N>& a) {
    return expand(a, false);
}
template <std::size_t N>
long double permanent_abs(const square_ld<N>& a) {
    return expand(a, true);
}

// The exact inverse (in long double) and, per element, the scale of the adjugate's rounding
// error: perm |minor(j, i)|.
template <std::size_t N>
struct inverse_ld {
    square_ld<N> inverse{};
    square_ld<N> adjugate_scale{};
    long double det = 0, det_scale = 0;
};

template <std::size_t N>
inverse_ld<N> invert_ld(const square_ld<N>& a) {
    inverse_ld<N> r;
    r.det = determinant_ld(a);
    r.det_scale = permanent_abs(a);
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < N; ++j) {
            const square_ld<N - 1> m = minor_of(a, j, i);
            r.inverse[i][j] = (((i + j) % 2) ? -1 : 1) * determinant_ld(m) / r.det;
            r.adjugate_scale[i][j] = permanent_abs(m);
        }
    return r;
}

}  // namespace rota_test
