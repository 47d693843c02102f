// SPDX-License-Identifier: MIT
// rota/detail/polar_newton.hpp: the branch-free core of rota::polar (polar.hpp), one 3x3 matrix
// at a time. Straight-line arithmetic with fixed trip counts and no data-dependent branch, so a
// batch kernel can run it per lane over structure-of-arrays blocks and the compiler vectorises it
// (batch.hpp runs each stage over blocks of lanes; g++ 12 and clang++ 14 vectorise those loops at
// -O2 -march=x86-64-v3 with the arithmetic square root newton_sqrt below: std::sqrt keeps a branch
// to the errno-setting libm call unless the consumer passes -fno-math-errno).
//
// 1. Scaled Newton (N. J. Higham, "Computing the polar decomposition -- with applications", SIAM
//    J. Sci. Stat. Comput. 7, 1986): X_{k+1} = (g/2) X_k + 1/(2 g det X_k) cof(X_k), where
//    cof(X) = det(X) X^-T (mat.hpp) and g = sqrt(|X^-1|_F / |X|_F) is the Frobenius scaling. It
//    keeps the singular vectors and maps each singular value s to (g s + 1/(g s)) / 2: the sign of
//    det X never changes and X tends to the orthogonal factor Q, det Q = sign(det M). It is the
//    lecture's R_{i+1} = (R_i + R_i^-T) / 2 plus the scaling g, which turns ~log2(kappa) linear
//    steps into a few quadratic ones. The iteration is invariant under X -> c X (c > 0: g absorbs
//    c), so rota drops the factor g/2 and runs Y_{k+1} = Y_k + sign(det M) sqrt(|Y_k|_F^2 /
//    |cof Y_k|_F^2) cof(Y_k), a positive multiple of Higham's iterate that needs no det and one
//    sqrt and one division per step instead of two and three.
// 2. The third scaled step uses the cheaper RMS scaling k = |Y|^2 / (3 det Y) and also scales Y to
//    unit RMS singular value (Z = Y sqrt(3 / |Y|^2), with |Y|^2 known before the step is taken);
//    then unscaled Newton steps Z <- (Z + Z^-T) / 2 -- the lecture's iteration, which maps s = 1 + e
//    to 1 + e^2 / 2 and so also fixes the remaining scale -- finish.
// Trip counts, from exact-arithmetic runs over kappa = s_max / s_min from 1 to 1e16 (s_mid scanned
// over [s_min, s_max] in 2000 steps): after the 3 scaled steps every singular value of Z is within
// 1.0e-2 of 1 whatever kappa (the first scaled step maps s_max and s_min to nearly the same value),
// then within 2.3e-5, 2.5e-10, 3e-20, 5e-40 after 1, 2, 3, 4 plain steps. Hence 2 plain steps for
// float (u = 6e-8), 3 for double (u = 1.1e-16), 4 for long double (5.4e-20 for 64 bits, 9.6e-35 for
// 113). The same accuracy with Frobenius-scaled steps only takes 5 / 6 / 7 of them at about twice
// the latency (two square roots and three divisions per step in Higham's form). A matrix that is
// already nearly orthogonal converges early and stays put.
//
// Accuracy of the first step. Computed naively, each 2x2 minor of cof(X) has an absolute error
// ~u |X|^2, a relative error ~u s1 / s2 of X^-T (s1 >= s2 >= s3 the singular values); the result is
// then backward stable only to ~0.1 u s1 / s2 (measured: 1.5e3 u at s2 = 1e-4 s1), the known
// failure of Newton with an inaccurate inverse (Nakatsukasa and Higham, "Backward stability of
// iterations for computing the polar decomposition", SIAM J. Matrix Anal. Appl. 33, 2012: the
// inverse must be accurate to ~u |X^-1|). So the first step forms every minor a d - b c with a
// relative error ~u (accurate_minor: Kahan's FMA algorithm where FMA is fast, else exact products
// in double for float and Dekker's exact product for double and long double), which keeps the backward error ~5 u for
// every kappa below the threshold next. After one step the largest two singular values are within
// a small factor of each other, so the later steps take the plain cofactor.
//
// Applicability (polar_newton_applies). With the accurate cofactor C, det X = x0 . C0 is off by at
// most ~5 u |X|_F |C|_F, and the error of C in its smallest direction (singular value
// s2 s3 = det X / s1) is ~2 u |C|_F. Requiring |det X| > 32 u |X|_F |C|_F (a Frobenius condition
// number |X|_F |X^-1|_F below 1 / (32 u): 2.8e14 for double, 5.2e5 for float) makes the sign of
// det M certain and both errors below 1/6 of what they perturb, which changes the scaling of the
// first step, not its limit. Inputs that fail -- singular and numerically singular, zero,
// non-finite, or so small that 1 / max|m_ij| overflows -- go to the SVD (polar.hpp); a batch
// kernel reruns those lanes through rota::polar_svd.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "../config.hpp"
#include "../core/mat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota::detail {

// Trip counts (see the header comment).
inline constexpr int polar_scaled_steps = 3;
template <class T>
inline constexpr int polar_plain_steps = std::numeric_limits<T>::digits <= 24   ? 2
                                         : std::numeric_limits<T>::digits <= 53 ? 3
                                                                                : 4;

// The sum of the squared elements, |m|_F^2.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr T squared_norm(const mat3<T>& m) noexcept {
    return dot(m.col[0], m.col[0]) + dot(m.col[1], m.col[1]) + dot(m.col[2], m.col[2]);
}

// max |m_ij|; NaN elements are skipped, except that a NaN m(0, 0) gives NaN (callers test what
// they compute from m itself).
template <class T>
[[nodiscard]] ROTA_KERNEL T max_abs_element(const mat3<T>& m) noexcept {
    // Written out, with no loop over the columns and no constant start (a start at 0 lets GCC fold
    // the first comparison into a branch it then cannot if-convert): loops over lanes of this
    // vectorise.
    const auto larger = [](T r, T x) ROTA_KERNEL_LAMBDA {
        const T a = std::fabs(x);
        return a > r ? a : r;
    };
    T r = std::fabs(m.col[0].x);
    r = larger(larger(r, m.col[0].y), m.col[0].z);
    r = larger(larger(larger(r, m.col[1].x), m.col[1].y), m.col[1].z);
    return larger(larger(larger(r, m.col[2].x), m.col[2].y), m.col[2].z);
}

// (A + A^T) / 2, exactly symmetric.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr mat3<T> symmetric_part(const mat3<T>& a) noexcept {
    const T s01 = T(0.5) * (a(0, 1) + a(1, 0)), s02 = T(0.5) * (a(0, 2) + a(2, 0)), s12 = T(0.5) * (a(1, 2) + a(2, 1));
    return mat3<T>::from_rows({a(0, 0), s01, s02}, {s01, a(1, 1), s12}, {s02, s12, a(2, 2)});
}

// ---- a d - b c to a few ulps -------------------------------------------------------------------

// Whether the translation unit's target has a fast FMA (FP_FAST_FMA[F|L], e.g. with
// -march=x86-64-v3). The batch kernels compiled for AVX2 or AVX-512 (simd.hpp) have one whatever
// this says, and pass Fma = true to the functions below: there the compiler may contract the plain
// arithmetic of Dekker's products into FMAs, which breaks them.
template <class T>
inline constexpr bool fast_fma = false;
#if defined(FP_FAST_FMAF)
template <>
inline constexpr bool fast_fma<float> = true;
#endif
#if defined(FP_FAST_FMA)
template <>
inline constexpr bool fast_fma<double> = true;
#endif
#if defined(FP_FAST_FMAL)
template <>
inline constexpr bool fast_fma<long double> = true;
#endif

// p + e = a * b exactly (Dekker, "A floating-point technique for extending the available
// precision", Numer. Math. 18, 1971: Veltkamp's split into half-width parts, whose products are
// exact). Valid without overflow, i.e. for the |a|, |b| <= 1 used here. It needs every product
// rounded on its own: a compiler that contracts ah * bh - p into an FMA (GNU mode on an FMA target)
// breaks it. accurate_minor uses it only where the target has no fast FMA, so nothing can be
// contracted there.
template <class T>
ROTA_KERNEL constexpr void two_product(T a, T b, T& p, T& e) noexcept {
    constexpr T split = T((1ULL << ((std::numeric_limits<T>::digits + 1) / 2)) + 1);
    p = a * b;
    const T ta = split * a, tb = split * b;
    const T ah = ta - (ta - a), bh = tb - (tb - b);
    const T al = a - ah, bl = b - bh;
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

// a * d - b * c with a relative error of a few u however much the two products cancel (the naive
// form has an absolute error ~u |a d|), three ways:
//   - Kahan's algorithm with fused multiply-adds (error <= 2u: Jeannerod, Louvet and Muller,
//     "Further analysis of Kahan's algorithm for the accurate computation of 2x2 determinants",
//     Math. Comp. 82, 2013); fast only with hardware FMA;
//   - Dekker's exact products and one compensated sum, plain arithmetic;
//   - for float without fast FMA, exact products in double and one rounding.
// Kahan's form is taken wherever the compiler reports a fast FMA (FP_FAST_FMA[F|L], e.g. with
// -march=x86-64-v3), for float too: it keeps the vector code in float lanes.
template <class T>
[[nodiscard]] ROTA_KERNEL T minor_kahan(T a, T d, T b, T c) noexcept {
    const T w = b * c;
    const T e = std::fma(-b, c, w);  // w - b c, exactly
    return std::fma(a, d, -w) + e;
}
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr T minor_dekker(T a, T d, T b, T c) noexcept {
    T p1{}, e1{}, p2{}, e2{};
    two_product(a, d, p1, e1);
    two_product(b, c, p2, e2);
    return (p1 - p2) + (e1 - e2);
}
template <class T, bool Fma = fast_fma<T>>
[[nodiscard]] ROTA_KERNEL T accurate_minor(T a, T d, T b, T c) noexcept {
    if constexpr (Fma) {
        return minor_kahan(a, d, b, c);
    } else if constexpr (std::numeric_limits<T>::digits * 2 <= std::numeric_limits<double>::digits) {
        return static_cast<T>(static_cast<double>(a) * static_cast<double>(d) -
                              static_cast<double>(b) * static_cast<double>(c));
    } else {
        return minor_dekker(a, d, b, c);
    }
}

// cof(X) (columns c1 x c2, c2 x c0, c0 x c1) with every element accurate to a few u.
template <class T, bool Fma = fast_fma<T>>
[[nodiscard]] ROTA_KERNEL mat3<T> accurate_cofactor(const mat3<T>& x) noexcept {
    const auto cross_acc = [](const vec3<T>& p, const vec3<T>& q) ROTA_KERNEL_LAMBDA {
        return vec3<T>{accurate_minor<T, Fma>(p.y, q.z, p.z, q.y), accurate_minor<T, Fma>(p.z, q.x, p.x, q.z),
                       accurate_minor<T, Fma>(p.x, q.y, p.y, q.x)};
    };
    return mat3<T>::from_cols(cross_acc(x.col[1], x.col[2]), cross_acc(x.col[2], x.col[0]),
                              cross_acc(x.col[0], x.col[1]));
}

// ---- square roots ---------------------------------------------------------------------------------
//
// The iterations take their square root as a policy. polar() uses std::sqrt (one instruction, the
// shortest latency). A loop over std::sqrt does not vectorise unless the consumer builds with
// -fno-math-errno (GCC and clang keep a branch to the libm call that sets errno for x < 0), so the
// batch kernels (batch.hpp) pass newton_sqrt instead: plain arithmetic that every compiler
// vectorises under strict IEEE flags. The square roots only set the scaling of the Newton steps
// (which changes how fast the iterates converge, not their limit), so the few-ulp difference
// between the two policies stays far inside the error bounds of polar.hpp.
struct std_sqrt {
    template <class T>
    [[nodiscard]] ROTA_FUNC T operator()(T x) const noexcept {
        return std::sqrt(x);
    }
};

// sqrt(x) for normal x >= 0 (and 0) with a relative error of a few u, by arithmetic only: the
// exponent-halving seed y0 ~ 1/sqrt(x) (relative error <= 3.5%; C. Lomont, "Fast inverse square
// root", 2003, constants 0x5f375a86 and 0x5fe6eb50c7b537a9), then Newton's y <- y (3 - x y^2) / 2,
// whose relative error goes e -> 1.5 e^2: 3.5e-2, 1.8e-3, 5e-6, 4e-11 (3 steps: float), 2e-21
// (4 steps: double), and sqrt(x) = x y. Zero gives 0, NaN gives NaN, infinity an infinity of
// either sign; subnormal x converges too slowly. Neither reaches the kernels' results: their
// arguments are >= ~1e-28 and finite on every lane that keeps its Newton result.
struct newton_sqrt {
    template <class T>
    [[nodiscard]] ROTA_KERNEL T operator()(T x) const noexcept {
        static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                      "rota::detail::newton_sqrt: float or double");
        using bits_type = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
        constexpr bits_type magic =
            std::is_same_v<T, float> ? bits_type(0x5f375a86u) : bits_type(0x5fe6eb50c7b537a9ull);
        bits_type bits;
        std::memcpy(&bits, &x, sizeof x);
        bits = magic - (bits >> 1);
        T y;
        std::memcpy(&y, &bits, sizeof y);
        const T half_x = T(0.5) * x;
        const auto step = [half_x](T r)
                              ROTA_KERNEL_LAMBDA { return r * (T(1.5) - half_x * r * r); };  // written out: no loop
        y = step(step(step(y)));
        if constexpr (std::is_same_v<T, double>) y = step(y);
        return x * y;
    }
};

// ---- the iterations ------------------------------------------------------------------------------

// True when the Newton start is reliable (|det X| > 32 u |X|_F |cof X|_F, see the header comment);
// false for NaN.
template <class T>
[[nodiscard]] ROTA_KERNEL constexpr bool polar_newton_applies(T det, T squared_norm_x, T squared_norm_cof) noexcept {
    constexpr T k = T(16) * epsilon<T>;  // 32 u
    return det * det > (k * k) * (squared_norm_x * squared_norm_cof);
}

// One rescaled Newton step Y + k C with k = sign sqrt(|Y|^2 / |C|^2), given C = cof(Y) (see the
// header comment). k is formed as sqrt(|Y|^2 |C|^2) * (1 / |C|^2): the square root and the
// division run side by side instead of one after the other.
template <class Sqrt, class T>
[[nodiscard]] ROTA_KERNEL T polar_newton_coefficient(T squared_norm_y, T squared_norm_c, T sign) noexcept {
    return Sqrt{}(squared_norm_y * squared_norm_c) * (sign / squared_norm_c);
}
template <class Sqrt = std_sqrt, class T>
[[nodiscard]] ROTA_KERNEL mat3<T> polar_newton_step(const mat3<T>& y, const mat3<T>& c, T sign) noexcept {
    const T k = polar_newton_coefficient<Sqrt>(squared_norm(y), squared_norm(c), sign);
    return mat3<T>::from_cols(y.col[0] + c.col[0] * k, y.col[1] + c.col[1] * k, y.col[2] + c.col[2] * k);
}
// The third step: the scaling k = |Y|^2 / (3 det Y) instead (the RMS scaling: the mean of s^2 over
// det, as good as Frobenius's once the singular values are within a small factor of each other,
// and cheaper: one division, no square root), and the result scaled to unit RMS singular value,
// f (Y + k C) with f = sqrt(3 / |Y + k C|^2) and |Y + k C|^2 = |Y|^2 + 6 k det Y + k^2 |C|^2
// (<Y, C> = trace(Y^T C) = 3 det Y), all known before the step is taken. k det Y > 0: no
// cancellation.
template <class Sqrt = std_sqrt, class T>
[[nodiscard]] ROTA_KERNEL mat3<T> polar_newton_step_normalized(const mat3<T>& y, const mat3<T>& c) noexcept {
    const T ny = squared_norm(y), nc = squared_norm(c);
    const T det = dot(y.col[0], c.col[0]);
    const T k = ny / (T(3) * det);
    const T f = Sqrt{}(T(3) / (ny + T(6) * (k * det) + (k * k) * nc));
    const T kf = k * f;
    return mat3<T>::from_cols(y.col[0] * f + c.col[0] * kf, y.col[1] * f + c.col[1] * kf, y.col[2] * f + c.col[2] * kf);
}

// One unscaled Newton step (the lecture's R <- (R + R^-T) / 2, with R^-T = cof(R) / det R): on
// a matrix whose singular values are near 1 it maps s = 1 + e to (s + 1/s) / 2 = 1 + e^2 / 2 and so
// also corrects a residual error of scale.
template <class T>
[[nodiscard]] ROTA_KERNEL mat3<T> polar_plain_step(const mat3<T>& z) noexcept {
    const mat3<T> c = cofactor(z);
    const T h = T(0.5) / dot(z.col[0], c.col[0]);
    return mat3<T>::from_cols(z.col[0] * T(0.5) + c.col[0] * h, z.col[1] * T(0.5) + c.col[1] * h,
                              z.col[2] * T(0.5) + c.col[2] * h);
}

// Step 0: x0 = M / max|m_ij| (entries in [-1, 1], so nothing below overflows), its accurate
// cofactor c0 and det x0 (whose sign is that of det M). Returns polar_newton_applies for x0: false
// for singular, numerically singular, zero and non-finite M, and when 1 / max|m_ij| would overflow.
template <class T, bool Fma = fast_fma<T>>
[[nodiscard]] ROTA_KERNEL bool polar_newton_prepare(const mat3<T>& m, mat3<T>& x0, mat3<T>& c0, T& det) noexcept {
    const T largest = max_abs_element(m);
    const bool representable = largest >= detail::min_normal<T>;
    // 1 / largest, or 1 / min (finite) when that would overflow (the result is then discarded).
    // The floor is written min + 0 * largest, not as a constant, and there is no bool-to-float
    // conversion: either lets compilers turn the division into a branch (or keeps them from
    // vectorising it), and a division that may trap under a branch stops loops over this kernel
    // from being if-converted.
    const T floor = detail::min_normal<T> + T(0) * largest;
    x0 = m * (T(1) / (largest > floor ? largest : floor));
    c0 = accurate_cofactor<T, Fma>(x0);
    det = dot(x0.col[0], c0.col[0]);
    return representable & polar_newton_applies(det, squared_norm(x0), squared_norm(c0));
}

// The orthogonal polar factor Q (det Q = sign) from step 0's output; sign = -1 if det < 0 else +1.
// Unspecified (possibly NaN) when polar_newton_prepare returned false.
//
// The iteration as numbered stages: stage 0 is the accurate first step from step 0's x0 and c0;
// stages 1 .. polar_scaled_steps - 2 are further scaled steps, stage polar_scaled_steps - 1 the
// normalised one, and the rest the plain steps. Stages are template arguments so that the batch
// kernel (batch.hpp) can run each one over all the lanes of a block in a branch-free loop.
template <class T>
inline constexpr int polar_newton_stage_count = polar_scaled_steps + polar_plain_steps<T>;

template <class Sqrt, int Stage, class T>
[[nodiscard]] ROTA_KERNEL mat3<T> polar_newton_stage(const mat3<T>& y, T sign) noexcept {
    static_assert(Stage >= 1 && Stage < polar_newton_stage_count<T>, "rota::detail::polar_newton_stage: 1 .. count-1");
    if constexpr (Stage < polar_scaled_steps - 1)
        return polar_newton_step<Sqrt>(y, cofactor(y), sign);
    else if constexpr (Stage == polar_scaled_steps - 1)
        return polar_newton_step_normalized<Sqrt>(y, cofactor(y));
    else
        return polar_plain_step(y);
}

// f(std::integral_constant<int, k>{}) for the stages k = 1, 2, ... in order.
template <class T, class F, int... K>
ROTA_KERNEL void polar_newton_for_stages(F&& f, std::integer_sequence<int, K...>) noexcept {
    (f(std::integral_constant<int, K + 1>{}), ...);
}
template <class T, class F>
ROTA_KERNEL void polar_newton_for_stages(F&& f) noexcept {
    polar_newton_for_stages<T>(f, std::make_integer_sequence<int, polar_newton_stage_count<T> - 1>{});
}

template <class Sqrt = std_sqrt, class T>
[[nodiscard]] ROTA_FUNC mat3<T> polar_newton_orthogonal(const mat3<T>& x0, const mat3<T>& c0, T sign) noexcept {
    mat3<T> y = polar_newton_step<Sqrt>(x0, c0, sign);  // stage 0, the accurate first step
    polar_newton_for_stages<T>(
        [&y, sign](auto stage) ROTA_KERNEL_LAMBDA { y = polar_newton_stage<Sqrt, decltype(stage)::value>(y, sign); });
    return y;
}

// The last step: rotation = sign Q is in SO(3) and stretch = sym(Q^T M) = sym(rotation^T (sign M))
// is the symmetric positive semi-definite factor.
template <class T>
ROTA_KERNEL void polar_newton_finish(const mat3<T>& m, const mat3<T>& q, T sign, mat3<T>& rotation,
                                     mat3<T>& stretch) noexcept {
    rotation = q * sign;
    // Q^T M, element (r, c) = q_r . m_c, written without transpose's loops.
    const auto column = [&q](const vec3<T>& mc) ROTA_KERNEL_LAMBDA {
        return vec3<T>{dot(q.col[0], mc), dot(q.col[1], mc), dot(q.col[2], mc)};
    };
    stretch = symmetric_part(mat3<T>::from_cols(column(m.col[0]), column(m.col[1]), column(m.col[2])));
}

// sign(det) as +-1 (+1 for 0 and NaN).
template <class T>
[[nodiscard]] ROTA_FUNC constexpr T sign_of(T det) noexcept {
    return det < T(0) ? T(-1) : T(1);
}

}  // namespace rota::detail
