// SPDX-License-Identifier: MIT
// rota/detail/slerp_kernel.hpp: the per-element SLERP kernels behind rota::slerp and
// rota::slerp_fast (interpolate.hpp), written as branch-free straight-line code without libm
// calls (not even std::sqrt, which sets errno and so stops compilers from vectorising a loop),
// so that a loop calling them vectorises and batch code can run them per SIMD lane.
//
// The exact kernel (lecture, "Interpolation of Quaternion - SLERP"):
//   q(t) = sin((1 - t) W) / sin W q1 + sin(t W) / sin W q2',  cos W = |q1 . q2|,
// q2' = +-q2 on q1's side (shortest path). sin(t W) / sin W = t S(t^2 W^2) / S(W^2) with
// S(z) = sin(sqrt z) / sqrt z, an even function: the kernel only needs W^2, never W or a square
// root (the idea behind Eberly's "A Fast and Accurate Algorithm for Computing SLERP", JGT 2011,
// evaluated here through W^2 instead of his series in 1 - cos W). W^2 comes from the chord
// k = |q1 - q2'|^2 = 4 sin^2(W/2), which keeps full relative accuracy for tiny angles, where
// 1 - cos W does not:
//   W < pi/3 (cos W > 1/2):  W^2 = k A(k/4)^2,            A(u) = asin(sqrt u) / sqrt u;
//   otherwise:               W   = pi/2 - c A(c^2),       c = cos W <= 1/2
// (asin(y) = y A(y^2) on y <= 1/2 in both cases, so one polynomial serves both halves). A and S
// are minimax polynomials (relative error 4.9e-9 and 6.1e-9 in float, 1.5e-17 and 2.8e-19 in
// double), fitted for rota with a Remez exchange (docs/interpolation.md). The same expression
// gives exactly q1 at t = 0 and exactly q2' at t = 1 (S(1 * W^2) / S(W^2) = 1), and the
// plain lerp weights when W = 0: no branch, no division by zero.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../quat.hpp"
#include "../scalar.hpp"

namespace rota::detail {

// Minimax coefficients: asin_ratio[i] for A(u) = 1 + u sum asin_ratio[i] u^i (u in [0, 1/4]) and
// sinc[i] for S(z) = 1 + z sum sinc[i] z^i (z in [0, pi^2/4]); *_fast are the shorter fits used by
// slerp_fast.
template <class T>
struct slerp_coefficients;

template <>
struct slerp_coefficients<float> {
    static constexpr float asin_ratio[5] = {1.66667525e-01f, 7.49529764e-02f, 4.54703759e-02f, 2.41795146e-02f,
                                            4.21663087e-02f};  // relative error 4.9e-9
    static constexpr float sinc[4] = {-1.66666596e-01f, 8.33306625e-03f, -1.98096029e-04f,
                                      2.60578064e-06f};  // relative error 6.1e-9
    static constexpr float asin_ratio_fast[4] = {1.66655800e-01f, 7.54053124e-02f, 4.00349809e-02f,
                                                 4.99531242e-02f};  // relative error 8.9e-8
    static constexpr float sinc_fast[4] = {-1.66666596e-01f, 8.33306625e-03f, -1.98096029e-04f,
                                           2.60578064e-06f};  // the same as sinc
};

template <>
struct slerp_coefficients<double> {
    static constexpr double asin_ratio[12] = {
        1.6666666666665408e-01, 7.5000000003370149e-02,  4.4642856828328852e-02,
        3.0381959136925020e-02, 2.2371758051867502e-02,  1.7359704735439116e-02,
        1.3885235806216015e-02, 1.2169208988169245e-02,  6.5279883231219946e-03,
        1.9528226050671279e-02, -1.6224187299094701e-02, 3.1912222882957642e-02};  // relative error 1.5e-17
    static constexpr double sinc[8] = {-1.6666666666666666e-01, 8.3333333333331944e-03,  -1.9841269841209218e-04,
                                       2.7557319211137292e-06,  -2.5052106872803497e-08, 1.6058939705952918e-10,
                                       -7.6429914906461443e-13, 2.7211749756226088e-15};  // relative error 2.8e-19
    static constexpr double asin_ratio_fast[10] = {
        1.6666666666442698e-01,  7.5000000427441135e-02, 4.4642828955558732e-02, 3.0382861766422697e-02,
        2.2355091962179319e-02,  1.7547659121567388e-02, 1.2559582861597614e-02, 1.7904172082629920e-02,
        -7.2879677900534214e-03, 3.1494934440621361e-02};  // relative error 3.7e-15
    static constexpr double sinc_fast[7] = {-1.6666666666666186e-01, 8.3333333332855416e-03,  -1.9841269825056259e-04,
                                            2.7557316600552772e-06,  -2.5051880273868903e-08, 1.6048095405076221e-10,
                                            -7.3733445338817894e-13};  // relative error 1.5e-16
};

// float and double have polynomial kernels; other types (long double) use the libm path.
template <class T, class = void>
struct has_slerp_kernel : std::false_type {};
template <class T>
struct has_slerp_kernel<T, std::void_t<decltype(slerp_coefficients<T>::sinc)>> : std::true_type {};

// x^P for P a power of two, by squaring.
template <std::size_t P, class T>
[[nodiscard]] ROTA_FUNC constexpr T power_of_two_power(T x) noexcept {
    if constexpr (P == 1)
        return x;
    else
        return power_of_two_power<P / 2>(x * x);
}

// The largest power of two below n (n >= 2).
[[nodiscard]] ROTA_FUNC constexpr std::size_t power_of_two_below(std::size_t n) noexcept {
    std::size_t p = 1;
    while (p * 2 < n) p *= 2;
    return p;
}

// c[B] + c[B+1] x + ... + c[B+N-1] x^(N-1) in Estrin's scheme: the two halves are independent,
// so the dependency chain is about log2(N) multiply-adds long instead of N (Horner).
template <std::size_t B, std::size_t N, class T, std::size_t M>
[[nodiscard]] ROTA_FUNC constexpr T estrin(const T (&c)[M], T x) noexcept {
    static_assert(N >= 1 && B + N <= M, "rota::detail::estrin: coefficient range out of bounds");
    if constexpr (N == 1) {
        return c[B];
    } else {
        constexpr std::size_t low = power_of_two_below(N);
        return estrin<B, low>(c, x) + power_of_two_power<low>(x) * estrin<B + low, N - low>(c, x);
    }
}
template <class T, std::size_t M>
[[nodiscard]] ROTA_FUNC constexpr T polynomial(const T (&c)[M], T x) noexcept {
    return estrin<0, M>(c, x);
}

// Pairwise a . b: a shorter dependency chain than the left-to-right sum.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T dot_pairwise(const quat<T>& a, const quat<T>& b) noexcept {
    return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}
// a < b ? a : b: one minss-style instruction, a lane-wise select when vectorised; if either
// argument is NaN the result is b.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T min_of(T a, T b) noexcept {
    return a < b ? a : b;
}

// The constant c, computed as c + 0 * x so that compilers cannot treat it as a constant: for
// finite x it is exactly c (and NaN for NaN x, which propagates anyway). A clamp against a true
// constant right before arithmetic lets GCC fold that arithmetic on the clamped branch, and then,
// under the default -ftrapping-math, it cannot if-convert the branch: a loop calling the kernel
// would not vectorise.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T opaque_constant(T c, T x) noexcept {
    return c + T(0) * x;
}

// W^2 from the chord and the cosine (see the file comment); NaN gives NaN. The callers clamp
// chord2 to at most 2 (its largest value on unit inputs): then u <= 1/2 and W^2 <= (pi/2)^2 to
// rounding whatever the cosine, so the polynomials stay (about) on their fitted ranges and finite
// inputs give finite results.
template <class T, std::size_t M>
[[nodiscard]] ROTA_FUNC T slerp_angle_squared(T chord2, T c, const T (&asin_ratio)[M]) noexcept {
    const T quarter_chord2 = chord2 * T(0.25), c2 = c * c;
    // For unit inputs quarter_chord2 = (1 - c) / 2 and the two halves meet at c = 1/2, where
    // (1 - c) / 2 = c^2 = 1/4: the smaller of the two is the argument of the right half.
    const T u = min_of(quarter_chord2, c2);
    const T a = T(1) + u * polynomial(asin_ratio, u);
    const T small = chord2 * (a * a);  // (2 asin(sqrt(chord2) / 2))^2
    const T large_angle = half_pi<T> - c * a;
    const T large = large_angle * large_angle;
    // 1 for the small-angle half, 0 for the other, without a branch (both values are finite).
    const T pick = T(0.5) + std::copysign(T(0.5), c2 - quarter_chord2);
    const T w2 = pick * small + (T(1) - pick) * large;
    return w2;
}

template <class T, std::size_t M>
[[nodiscard]] ROTA_FUNC T sinc_of_sqrt(T z, const T (&sinc)[M]) noexcept {
    return T(1) + z * polynomial(sinc, z);
}

// The weights (wa, wb) of slerp(a, b, t) = wa a + wb b for t in [0, 1], shortest path, unit a and
// b, from d = a . b and chord2 = min(|a - b|^2, |a + b|^2): the exact kernel. wa = 1, wb = 0 at
// t = 0 and wa = 0, wb = +-1 at t = 1 exactly. Scalars in, scalars out (through references), so
// that SoA batch code can call it per lane and compilers vectorise the loop (clang does not
// vectorise through aggregate-returning code).
template <class T>
ROTA_FUNC void slerp_weights(T d, T chord2, T t, T& wa, T& wb) noexcept {
    using k = slerp_coefficients<T>;
    // At most 2 = 4 sin^2(pi/4) for unit inputs; the clamp bounds W^2 by (pi/2)^2 for any input.
    const T w2 = slerp_angle_squared(min_of(chord2, opaque_constant(T(2), d)), std::fabs(d), k::asin_ratio);
    const T s = T(1) - t;
    const T sa = sinc_of_sqrt(s * s * w2, k::sinc), sb = sinc_of_sqrt(t * t * w2, k::sinc);
    const T sw = sinc_of_sqrt(w2, k::sinc);  // >= 2/pi: never zero
    wa = s * sa / sw;
    wb = std::copysign(t, d) * sb / sw;  // the sign of the dot product flips b: the short way
}

// slerp(a, b, t) for t in [0, 1] with the exact kernel: exactly a at t = 0 and exactly +-b at
// t = 1. Callers route t outside [0, 1] to slerp_arc.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_kernel(const quat<T>& a, const quat<T>& b, T t) noexcept {
    // Written on the components: pairwise sums, short dependency chains.
    const T d = (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
    const T mx = a.x - b.x, my = a.y - b.y, mz = a.z - b.z, mw = a.w - b.w;
    const T px = a.x + b.x, py = a.y + b.y, pz = a.z + b.z, pw = a.w + b.w;
    // The chord on the short side: |a - b| when a . b >= 0, |a + b| otherwise.
    const T chord2 = min_of((mx * mx + my * my) + (mz * mz + mw * mw), (px * px + py * py) + (pz * pz + pw * pw));
    T wa, wb;
    slerp_weights(d, chord2, t, wa, wb);
    return {wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z, wa * a.w + wb * b.w};
}

// slerp_fast's weights: the same formula with 1 - |a . b| in place of the chord (which does not
// change the result's accuracy: the ratio S(t^2 W^2) / S(W^2) depends on W^2 only to second
// order), one reciprocal instead of two divisions, and, in double, shorter polynomials.
// Endpoints are not exact (a few ulps off).
template <class T>
ROTA_FUNC void slerp_fast_weights(T d, T t, T& wa, T& wb) noexcept {
    using k = slerp_coefficients<T>;
    // |a . b| <= 1 (it exceeds 1 only for non-unit inputs), so that the chord is in [0, 2].
    const T c = min_of(std::fabs(d), opaque_constant(T(1), d));
    const T chord2 = T(2) - (c + c);
    const T w2 = slerp_angle_squared(chord2, c, k::asin_ratio_fast);
    const T s = T(1) - t;
    const T inv = T(1) / sinc_of_sqrt(w2, k::sinc_fast);
    wa = s * sinc_of_sqrt(s * s * w2, k::sinc_fast) * inv;
    wb = std::copysign(t, d) * sinc_of_sqrt(t * t * w2, k::sinc_fast) * inv;
}

template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_fast_kernel(const quat<T>& a, const quat<T>& b, T t) noexcept {
    T wa, wb;
    slerp_fast_weights((a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w), t, wa, wb);
    return {wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z, wa * a.w + wb * b.w};
}

// The great-circle arc from a to b exactly as given (no shortest-path flip), for every t
// (extrapolating outside [0, 1]), with libm: the path for long double, for t outside [0, 1] and
// for slerp_no_flip.
//   W = 2 atan2(|a - b|, |a + b|)   (accurate at every angle; acos(a . b) is not near 0 and pi)
//   q(t) = (1 - t) sinc((1 - t) W) / sinc(W) a + t sinc(t W) / sinc(W) b
// Exactly a at t = 0 and b at t = 1. When b = -a (up to rounding: |a + b| <= epsilon |a - b|)
// every great circle through a and b is a shortest one; rota takes the one through a * k, i.e.
// a turn about a's own z axis: q(t) = cos(pi t) a + sin(pi t) a k.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_arc(const quat<T>& a, const quat<T>& b, T t) noexcept {
    const T minus = norm(a - b), plus = norm(a + b);
    const T s = T(1) - t;
    if (plus <= epsilon<T> * minus) {
        if (t == T(1)) return b;
        const quat<T> a_k{a.y, -a.x, a.w, -a.z};  // a * (0, 0, 1, 0)
        return std::cos(pi<T> * t) * a + std::sin(pi<T> * t) * a_k;
    }
    const T w = T(2) * std::atan2(minus, plus);
    const T sw = sinc(w);
    return (s * sinc(s * w) / sw) * a + (t * sinc(t * w) / sw) * b;
}

}  // namespace rota::detail
