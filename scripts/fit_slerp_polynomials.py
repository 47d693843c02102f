#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Refit the minimax polynomials of rota/detail/slerp_kernel.hpp (not part of the build).

    V(y) = acos(1 - y)^2 / (2 y)          on y in [0, 1]          W^2 = k V(k / 2)
    S(z) = 1 + z P(z),  P ~ (sin(sqrt z) / sqrt z - 1) / z   on z in [0, (pi/2)^2]

Each fit minimises the maximum relative error of the function it stands for (V itself; sin(x)
for S) by a Remez exchange in 60-digit arithmetic. Needs mpmath (Debian: python3-mpmath).
Prints each table with its error. The header's tables came from this method; a rerun can differ
in the trailing digits (the exchange stops at a relative tolerance of 1e-4 on the levelled
error), with the same error.
"""
import mpmath as mp

mp.mp.dps = 60


def remez(f, weight, a, b, degree, iterations=80):
    """Coefficients c_0..c_degree minimising max |weight(x) (f(x) - sum c_i x^i)| on [a, b]."""
    m = degree + 2
    xs = [(a + b) / 2 - (b - a) / 2 * mp.cos(mp.pi * i / (m - 1)) for i in range(m)]
    grid = [a + (b - a) * mp.mpf(i) / 4000 for i in range(4001)]
    for _ in range(iterations):
        matrix = mp.matrix(m, m)
        rhs = mp.matrix(m, 1)
        for i, x in enumerate(xs):
            for j in range(degree + 1):
                matrix[i, j] = x**j
            matrix[i, degree + 1] = (-1) ** i / weight(x)
            rhs[i] = f(x)
        solution = mp.lu_solve(matrix, rhs)
        c = [solution[j] for j in range(degree + 1)]
        level = abs(solution[degree + 1])
        error = lambda x: weight(x) * (f(x) - mp.polyval(c[::-1], x))
        values = [error(x) for x in grid]
        extrema = [0] + [i for i in range(1, len(grid) - 1)
                         if (values[i] - values[i - 1]) * (values[i + 1] - values[i]) <= 0] + [len(grid) - 1]
        alternating = []
        for i in extrema:
            if alternating and mp.sign(values[i]) == mp.sign(values[alternating[-1]]):
                if abs(values[i]) > abs(values[alternating[-1]]):
                    alternating[-1] = i
            else:
                alternating.append(i)
        while len(alternating) > m:
            alternating.pop(0 if abs(values[alternating[0]]) < abs(values[alternating[-1]]) else -1)
        if len(alternating) < m:
            break
        xs = [grid[i] for i in alternating]
        worst = max(abs(error(x)) for x in grid)
        if worst - level < level * mp.mpf('1e-4'):
            break
    return c, max(abs(error(x)) for x in grid)


def v(y):
    return mp.mpf(1) if y == 0 else mp.acos(1 - y) ** 2 / (2 * y)


def p_of_sinc(z):
    if z == 0:
        return -mp.mpf(1) / 6
    r = mp.sqrt(z)
    return (mp.sin(r) / r - 1) / z


def sinc_weight(z):
    # relative error of sin(x) = x (1 + z P(z)): |z (P - P*)| / (sin x / x)
    if z == 0:
        return mp.mpf('1e-30')
    r = mp.sqrt(z)
    return z / (mp.sin(r) / r)


def show(name, coefficients, error, digits):
    print(f"{name}: relative error {mp.nstr(error, 3)}")
    print("    {" + ", ".join(f"{float(c):.{digits}e}" for c in coefficients) + "}")


if __name__ == "__main__":
    quarter_pi_squared = (mp.pi / 2) ** 2
    for name, degree, digits in [("float angle", 8, 9), ("float angle_fast", 7, 9), ("double angle", 18, 17),
                                 ("double angle_fast", 16, 17)]:
        show(name, *remez(v, lambda y: 1 / v(y), mp.mpf(0), mp.mpf(1), degree), digits)
    for name, degree, digits in [("float sinc", 3, 8), ("double sinc", 7, 16), ("double sinc_fast", 6, 16)]:
        show(name, *remez(p_of_sinc, sinc_weight, mp.mpf(0), quarter_pi_squared, degree), digits)
