// SPDX-License-Identifier: MIT
// Random cameras and lenses shared by the view tests (tests/view/): seeded, deterministic inputs.
#pragma once

#include <cmath>
#include <rota/core/vec.hpp>

#include "test.hpp"

namespace rota_test {

// A random look-at camera: eye in [-10, 10]^3, target 0.5 to 10 away, up a random direction.
template <class T>
struct camera_input {
    rota::vec3<T> eye, center, up;
};
template <class T>
camera_input<T> random_camera(rng& g) {
    const rota::vec3<T> eye = g.vec3_in(T(-10), T(10));
    const rota::vec3<T> center = eye + g.unit_vec3<T>() * g.uniform(T(0.5), T(10));
    return {eye, center, g.unit_vec3<T>() * g.uniform(T(0.1), T(3))};
}

// Random projection parameters: fovy in [0.2, 2.8] rad, aspect in [0.3, 3], near in [0.01, 1],
// far 2 to 10^4 times near.
template <class T>
struct lens {
    T fovy, aspect, n, f;
};
template <class T>
lens<T> random_lens(rng& g) {
    const T n = g.uniform(T(0.01), T(1));
    return {g.uniform(T(0.2), T(2.8)), g.uniform(T(0.3), T(3)), n, n * T(std::pow(10.0L, ld(g.uniform(T(0.3), T(4)))))};
}

// The absolute values of a matrix's elements, in long double (the scale of its rounding errors).
template <class T>
rota::mat4<long double> abs_ld(const rota::mat4<T>& m) {
    rota::mat4<long double> r = rota::cast<long double>(m);
    for (auto& c : r.col) c = rota::abs(c);
    return r;
}

}  // namespace rota_test
