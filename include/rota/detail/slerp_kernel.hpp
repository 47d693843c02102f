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
//   W^2 = k V(k/2),  V(y) = acos^2(1 - y) / (2y) on y in [0, 1] (analytic there: its nearest
//   singularity is y = 2), one polynomial of 8 (float) or 19 (double) terms.
// (A split form, W^2 = k A(k/4)^2 for W < pi/3 and W = pi/2 - c A(c^2) otherwise, with
// A(u) = asin(sqrt u) / sqrt u, needs fewer terms but a longer dependency chain: it measured
// 10-25% slower.)
// V and S are minimax polynomials fitted for rota with a Remez exchange in 60-digit arithmetic,
// for relative error (scripts/fit_slerp_polynomials.py; the tables below; docs/interpolation.md).
// The kernels are written once over a lane type (lanes.hpp): scalars, the single call's packed
// quaternion and the SIMD registers of batch.hpp's explicit paths, all behind simd.hpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "lanes.hpp"
#include "simd.hpp"

namespace rota::detail {

// A polynomial's coefficients, c[0] first.
template <class S, std::size_t M>
struct coefficient_table {
    S c[M];
};

// Minimax coefficients: angle()[i] for V(y) = sum angle[i] y^i (y in [0, 1]) and sinc()[i] for
// S(z) = 1 + z sum sinc[i] z^i (z in [0, pi^2/4]); *_fast are the shorter fits of slerp_fast.
// Functions that return the tables, not static data members: device code (CUDA, HIP) cannot read a
// class's static arrays. The kernels keep each table in a static constexpr local (one copy in
// read-only data on the host; constants folded into the instructions on the device).
template <class T>
struct slerp_coefficients;

template <>
struct slerp_coefficients<float> {
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<float, 8> angle() noexcept {
        return {{9.999999595e-01f, 1.666716353e-01f, 4.434507407e-02f, 1.503428104e-02f, 2.360772809e-03f,
                 7.115996258e-03f, -4.391842196e-03f, 2.564623365e-03f}};  // 4.1e-8
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<float, 4> sinc() noexcept {
        return {{-1.66666596e-01f, 8.33306625e-03f, -1.98096029e-04f, 2.60578064e-06f}};  // relative error 6.1e-9
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<float, 8> angle_fast() noexcept {
        return angle();  // the same fit
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<float, 4> sinc_fast() noexcept { return sinc(); }
};

template <>
struct slerp_coefficients<double> {
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<double, 19> angle() noexcept {
        return {{1.00000000000000000e+00, 1.66666666666634933e-01, 4.44444444481741849e-02, 1.42857141120077379e-02,
                 5.07936934565573952e-03, 1.92393815108313064e-03, 7.61775077302492766e-04, 3.06427199318438340e-04,
                 1.51973647614778905e-04, -2.65649302124230822e-05, 2.54947323149038124e-04, -4.84437158451149225e-04,
                 8.12686405527186556e-04, -9.96618391136966245e-04, 9.21163488320490289e-04, -6.13539750600010066e-04,
                 2.81476239434417077e-04, -7.95815528208411834e-05, 1.07098151685378061e-05}};  // 4.5e-17
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<double, 17> angle_fast() noexcept {
        return {{1.00000000000000178e+00, 1.66666666665655133e-01, 4.44444445393567464e-02, 1.42857107665962102e-02,
                 5.07943360454216758e-03, 1.92319462089748797e-03, 7.67393198891847764e-04, 2.77318516584742461e-04,
                 2.58333708093272895e-04, -3.03616111297953426e-04, 7.64620005337539798e-04, -1.11618029999596452e-03,
                 1.25556607054521925e-03, -9.86361444693808521e-04, 5.29999664876787922e-04, -1.72935398449877974e-04,
                 2.69620292262734539e-05}};  // 1.8e-15
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<double, 8> sinc() noexcept {
        return {{-1.6666666666666666e-01, 8.3333333333331944e-03, -1.9841269841209218e-04, 2.7557319211137292e-06,
                 -2.5052106872803497e-08, 1.6058939705952918e-10, -7.6429914906461443e-13,
                 2.7211749756226088e-15}};  // relative error 2.8e-19
    }
    [[nodiscard]] static ROTA_FUNC constexpr coefficient_table<double, 7> sinc_fast() noexcept {
        return {{-1.6666666666666186e-01, 8.3333333332855416e-03, -1.9841269825056259e-04, 2.7557316600552772e-06,
                 -2.5051880273868903e-08, 1.6048095405076221e-10, -7.3733445338817894e-13}};  // relative error 1.5e-16
    }
};

// float and double have polynomial kernels; other types (long double) use the libm path.
template <class T, class = void>
struct has_slerp_kernel : std::false_type {};
template <class T>
struct has_slerp_kernel<T, std::void_t<decltype(slerp_coefficients<T>::sinc())>> : std::true_type {};

// ---- polynomials --------------------------------------------------------------------------------
// ROTA_KERNEL (always_inline): the batch kernels run them on SIMD registers inside their AVX2 and
// AVX-512 entry points, and an out-of-line copy is compiled for the baseline instruction set (g++
// once left polynomial_horner on 16-float registers out of line, as SSE2 code, in a large
// translation unit, tests/cuda/test_host_calls.cpp, and that code crashed).

// x^P for P a power of two, by squaring.
template <std::size_t P, class T>
[[nodiscard]] ROTA_KERNEL constexpr T power_of_two_power(const T& x) noexcept {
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
template <std::size_t B, std::size_t N, class S, class T, std::size_t M>
[[nodiscard]] ROTA_KERNEL constexpr T estrin(const S (&c)[M], const T& x) noexcept {
    static_assert(N >= 1 && B + N <= M, "rota::detail::estrin: coefficient range out of bounds");
    if constexpr (N == 1) {
        return T(c[B]);
    } else {
        constexpr std::size_t low = power_of_two_below(N);
        return mul_add(power_of_two_power<low>(x), estrin<B + low, N - low>(c, x), estrin<B, low>(c, x));
    }
}
template <class S, class T, std::size_t M>
[[nodiscard]] ROTA_KERNEL constexpr T polynomial(const S (&c)[M], const T& x) noexcept {
    return estrin<0, M>(c, x);
}
// The same polynomial by Horner's rule: fewer operations (no powers of x), a longer chain.
template <std::size_t B, class S, class T, std::size_t M>
[[nodiscard]] ROTA_KERNEL constexpr T horner(const S (&c)[M], const T& x) noexcept {
    if constexpr (B + 1 == M)
        return T(c[B]);
    else
        return mul_add(horner<B + 1>(c, x), x, T(c[B]));
}
template <class S, class T, std::size_t M>
[[nodiscard]] ROTA_KERNEL constexpr T polynomial_horner(const S (&c)[M], const T& x) noexcept {
    return horner<0>(c, x);
}

// c[i] 2^-i: the coefficients of p(x / 2) as a polynomial in x (exact: powers of two).
template <class S, std::size_t M>
[[nodiscard]] ROTA_FUNC constexpr coefficient_table<S, M> halved_argument(const coefficient_table<S, M>& p) noexcept {
    coefficient_table<S, M> h{};
    S scale = 1;
    for (std::size_t i = 0; i < M; ++i, scale *= S(0.5)) h.c[i] = p.c[i] * scale;
    return h;
}
// V(chord2 / 2) as a polynomial in chord2 (the kernels then need no multiplication by 1/2).
template <class S>
[[nodiscard]] ROTA_FUNC constexpr auto angle_of_chord() noexcept {
    return halved_argument(slerp_coefficients<S>::angle());
}

// t clamped to [0, 1] without a branch the compiler could specialise (see opaque_constant);
// NaN and infinite t give NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T clamp_unit_interval(T t) noexcept {
    const T upper = min_of(opaque_constant(T(1), t), t);
    const T lower = opaque_constant(T(0), t);
    return lower > upper ? lower : upper;
}

// ---- the exact kernel ---------------------------------------------------------------------------

// W^2 for the exact kernel from chord2 = |a - b'|^2, clamped to [0, 2] (its range for unit
// inputs; the clamp bounds W^2 by (pi/2)^2 for any input, so that V is evaluated on its fitted
// range and finite inputs give finite results). NaN chord2 gives 2 (NaN inputs propagate through
// the final combination anyway). `like` is any finite or NaN value of the lane (see
// opaque_constant).
template <class T>
[[nodiscard]] ROTA_KERNEL T slerp_angle_squared(const T& chord2, const T& like) noexcept {
    using S = typename lane_scalar<T>::type;
    static constexpr auto angle = angle_of_chord<S>();
    const T c = min_of(chord2, opaque_constant(T(S(2)), like));
    // Estrin's short chain for single calls (scalars: latency-bound); Horner's fewer operations
    // for SIMD registers, which batch.hpp keeps many of in flight (throughput-bound: 7% faster).
    if constexpr (std::is_same_v<T, S>)
        return c * polynomial(angle.c, c);
    else
        return c * polynomial_horner(angle.c, c);
}

// S(z) = sin(sqrt z) / sqrt z = 1 + z P(z) on z in [0, (pi/2)^2].
template <class T, class S, std::size_t M>
[[nodiscard]] ROTA_KERNEL T sinc_of_sqrt(const T& z, const S (&sinc)[M]) noexcept {
    return mul_add(z, polynomial_horner(sinc, z), T(S(1)));
}

// The weights of q = wa a + wb b' for t in [0, 1] from W^2, W the angle between the unit a and
// b' (b' = +-b on a's side, W <= pi/2):
//   wa = sin((1 - t) W) / sin W = s S(s^2 W^2) / S(W^2),   s = 1 - t,
//   wb = sin(t W) / sin W       = t S(t^2 W^2) / S(W^2).
// One reciprocal of S(W^2) serves both weights: its rounding scales the result's length, not its
// direction (two divisions round independently and turn it: 15% more angle error in float). At
// t = 0 and t = 1 the zero weight is exact (the factor t or s) and the other is within an ulp of
// 1; callers that promise exact ends set it (slerp_exact_ends, or a branch). W = 0 gives the plain
// lerp weights: no branch, no division by zero.
template <class T>
ROTA_KERNEL void slerp_weights(const T& w2, const T& t, T& wa, T& wb) noexcept {
    using S = typename lane_scalar<T>::type;
    static constexpr auto sinc = slerp_coefficients<S>::sinc();
    const T one = T(S(1));
    const T s = one - t;
    const T inv = one / sinc_of_sqrt(w2, sinc.c);  // S(W^2) >= 2/pi: never zero
    wa = s * sinc_of_sqrt(s * s * w2, sinc.c) * inv;
    wb = t * sinc_of_sqrt(t * t * w2, sinc.c) * inv;
}
// wa = 1 exactly at t = 0 and wb = 1 exactly at t = 1, without a branch (for loops over lanes).
template <class T>
ROTA_KERNEL void slerp_exact_ends(const T& t, T& wa, T& wb) noexcept {
    using S = typename lane_scalar<T>::type;
    wa = snap_where(exactly_equal(t, T(S(0))), T(S(1)), wa);
    wb = snap_where(exactly_equal(t, T(S(1))), T(S(1)), wb);
}

// The exact kernel for quaternions of lanes Q (quat<T>, lanes4<L>, packed4<T>) with lane type L,
// t in [0, 1] and d = dot4(a, b): b turned onto a's side (the shortest path), the angle from the
// chord |a - b'|^2, the weights, and wa a + wb b'. With ExactEnds the ends are set without a
// branch (for loops over lanes; the scalar slerp branches instead). Every path that gives slerp's
// results, scalar or SIMD, runs these same steps: slerp(), batch::slerp's portable blocks and its
// SIMD passes (which call the steps one by one, to overlap many registers).
template <bool ExactEnds, class Q, class L>
[[nodiscard]] ROTA_KERNEL Q slerp_lanes(const Q& a, const Q& b, const L& d, const L& t) noexcept {
    const Q near = flip4(b, d);
    L wa, wb;
    slerp_weights(slerp_angle_squared(chord4(a, near), d), t, wa, wb);
    if constexpr (ExactEnds) slerp_exact_ends(t, wa, wb);
    return combine4(wa, a, wb, near);
}

// One call's exact kernel: on one quaternion packed into one vector register where the target has
// native 4-lane vectors (packed4, simd.hpp: about half the instructions of the scalar form), else
// on quat<T> itself; the same steps either way.
template <class T>
[[nodiscard]] ROTA_KERNEL quat<T> slerp_single(const quat<T>& a, const quat<T>& b, T d, T t) noexcept {
    if constexpr (has_packed4<T>::value) {
        return slerp_lanes<false>(packed4<T>(a), packed4<T>(b), d, t).to_quat();
    } else {
        return slerp_lanes<false>(a, b, d, t);
    }
}

// slerp(a, b, t) for t in [0, 1] with the exact kernel, given d = dot4(a, b): exactly a at t = 0
// and exactly b' (+-b, on a's side) at t = 1 (two branches that a loop over a curve predicts; as
// arithmetic they cost 15% of the call). Callers route t outside [0, 1] to slerp_arc.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_kernel(const quat<T>& a, const quat<T>& b, T d, T t) noexcept {
    if (exactly_equal(t, T(0))) return a;
    if (exactly_equal(t, T(1))) return flip4(b, d);
    return slerp_single(a, b, d, t);
}

// ---- slerp_fast ---------------------------------------------------------------------------------

// slerp_fast's W^2 from c = |a . b| clamped to [0, 1]: y = 1 - c is half the chord squared for
// unit inputs.
template <class T>
[[nodiscard]] ROTA_FUNC T slerp_angle_squared_fast(T c) noexcept {
    static constexpr auto angle = slerp_coefficients<T>::angle_fast();
    const T y = T(1) - c;
    return (y + y) * polynomial(angle.c, y);
}

// slerp_fast's weights: the same formula with 1 - |a . b| in place of the chord (which does not
// change the result's accuracy: the ratio S(t^2 W^2) / S(W^2) depends on W^2 only to second
// order), one reciprocal, shorter polynomials, and no correction of s or of the ends (which are
// a few ulps off).
template <class T>
ROTA_KERNEL void slerp_fast_weights(T d, T t, T& wa, T& wb) noexcept {
    static constexpr auto sinc = slerp_coefficients<T>::sinc_fast();
    // |a . b| <= 1 (it exceeds 1 only for non-unit inputs), so that 1 - c is in [0, 1].
    const T w2 = slerp_angle_squared_fast(min_of(std::fabs(d), opaque_constant(T(1), d)));
    const T s = T(1) - t;
    const T inv = T(1) / sinc_of_sqrt(w2, sinc.c);
    wa = s * sinc_of_sqrt(s * s * w2, sinc.c) * inv;
    wb = std::copysign(t, d) * sinc_of_sqrt(t * t * w2, sinc.c) * inv;
}

template <class T>
[[nodiscard]] ROTA_FUNC quat<T> slerp_fast_kernel(const quat<T>& a, const quat<T>& b, T t) noexcept {
    T wa, wb;
    slerp_fast_weights(dot4(a, b), t, wa, wb);
    return combine4(wa, a, wb, b);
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
    const T minus = length(a - b), plus = length(a + b);
    const T s = T(1) - t;
    if (plus <= epsilon<T> * minus) {
        if (exactly_equal(t, T(1))) return b;
        const quat<T> a_k{a.y, -a.x, a.w, -a.z};  // a * (0, 0, 1, 0)
        return std::cos(pi<T> * t) * a + std::sin(pi<T> * t) * a_k;
    }
    const T w = T(2) * std::atan2(minus, plus);
    const T sw = sinc(w);
    return (s * sinc(s * w) / sw) * a + (t * sinc(t * w) / sw) * b;
}

}  // namespace rota::detail
