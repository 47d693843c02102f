// SPDX-License-Identifier: MIT
// rota/detail/sym_eigen4.hpp: eigen-decomposition of a real symmetric 4x4 matrix by the cyclic
// Jacobi method (Golub & Van Loan, "Matrix Computations", 4th ed., Algorithms 8.5.2-8.5.3), for
// Markley's quaternion mean (interpolate.hpp). Jacobi is slow for large matrices but, at 4x4,
// short, branch-light and accurate: each eigenvector comes out with an error of about
// epsilon ||A|| / gap, gap being the distance to the nearest other eigenvalue.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "../core/scalar.hpp"

namespace rota::detail {

template <class T>
struct sym4_eigen {
    T values[4];      // eigenvalues, in no particular order
    T vectors[4][4];  // vectors[i] is the unit eigenvector of values[i]
};

// A = V diag(values) V^T. Sweeps until the off-diagonal part is below epsilon times the
// Frobenius norm (quadratic convergence: typically 3 to 5 sweeps), at most 32 sweeps, so NaN or
// infinite input terminates (with NaN in the result). `a` is read as symmetric (upper triangle).
template <class T>
[[nodiscard]] ROTA_FUNC sym4_eigen<T> symmetric_eigen4(const T (&a_in)[4][4]) noexcept {
    T a[4][4];
    sym4_eigen<T> r{};
    T norm2 = 0;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            a[i][j] = i <= j ? a_in[i][j] : a_in[j][i];
            r.vectors[i][j] = i == j ? T(1) : T(0);
            norm2 += a[i][j] * a[i][j];
        }
    const T tolerance2 = norm2 * epsilon<T> * epsilon<T>;
    for (int sweep = 0; sweep < 32; ++sweep) {
        T off2 = 0;
        for (std::size_t p = 0; p < 4; ++p)
            for (std::size_t q = p + 1; q < 4; ++q) off2 += T(2) * a[p][q] * a[p][q];
        if (!(off2 > tolerance2)) break;  // also stops on NaN
        for (std::size_t p = 0; p < 4; ++p) {
            for (std::size_t q = p + 1; q < 4; ++q) {
                if (exactly_equal(a[p][q], T(0))) continue;
                // The rotation that zeroes a[p][q] (Golub & Van Loan Algorithm 8.5.1): t = tan of
                // the smaller of the two solutions, computed without cancellation or overflow.
                const T theta = (a[q][q] - a[p][p]) / (T(2) * a[p][q]);
                const T abs_theta = theta < T(0) ? -theta : theta;
                T t = abs_theta > T(1) / std::sqrt(epsilon<T>)
                          ? T(0.5) / abs_theta
                          : T(1) / (abs_theta + std::sqrt(abs_theta * abs_theta + T(1)));
                if (theta < T(0)) t = -t;
                const T c = T(1) / std::sqrt(t * t + T(1)), s = t * c;
                const T app = a[p][p], aqq = a[q][q], apq = a[p][q];
                a[p][p] = app - t * apq;
                a[q][q] = aqq + t * apq;
                a[p][q] = a[q][p] = T(0);
                for (std::size_t k = 0; k < 4; ++k) {
                    if (k != p && k != q) {
                        const T akp = a[k][p], akq = a[k][q];
                        a[k][p] = a[p][k] = c * akp - s * akq;
                        a[k][q] = a[q][k] = s * akp + c * akq;
                    }
                    const T vkp = r.vectors[p][k], vkq = r.vectors[q][k];  // vectors stored by row
                    r.vectors[p][k] = c * vkp - s * vkq;
                    r.vectors[q][k] = s * vkp + c * vkq;
                }
            }
        }
    }
    for (std::size_t i = 0; i < 4; ++i) r.values[i] = a[i][i];
    return r;
}

}  // namespace rota::detail
