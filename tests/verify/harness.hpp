// SPDX-License-Identifier: MIT
// tests/verify/harness.hpp: the property and differential harness (rota_verify). Each family runs
// one group of rota's public functions over seeded random inputs of the kinds where such code
// breaks (near gimbal lock, near half-turns, tiny angles, nearly (anti)parallel vectors,
// ill-conditioned and rank-deficient matrices, extreme scales, subnormals, t outside [0, 1],
// degenerate cameras and deformer parameters) and checks, case by case:
//   - invariants (R^T R = I, det R = +1, unit length, round trips, ranges);
//   - the error bound the header or docs state, against the independent long double reference
//     rota_ref (tests/reference), in the unit the docs use;
//   - "no NaN from finite input" wherever docs/design.md's bad-input policy promises a finite result.
// The first failing case of a family is printed with its input in full precision (hex float
// literals, pasteable into a regression test) and stops that family; every measured error is kept
// with its worst input for the accuracy table (docs/accuracy.md, written by scripts/verify).
#pragma once

// rota's precondition checks report to the harness (a failure of the current family) instead of
// aborting: the harness passes only inputs that meet the preconditions, to rounding.
namespace rota_verify {
void on_rota_assert(const char* expression, const char* message, const char* file, int line) noexcept;
}
#ifndef ROTA_ASSERT_HANDLER
#define ROTA_ASSERT_HANDLER(expression, message, file, line) \
    ::rota_verify::on_rota_assert(expression, message, file, line)
#endif

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <rota/rota.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "reference/reference.hpp"

namespace rota_verify {

// The reference precision: x87 long double (eps 1.1e-19) is 2^11 times finer than double's u and
// fast; where a family needs more it says so.
using R = long double;

template <class T>
inline constexpr long double u = static_cast<long double>(std::numeric_limits<T>::epsilon()) / 2;
template <class T>
inline constexpr long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());

template <class T>
const char* type_name() {
    if constexpr (std::is_same_v<T, float>)
        return "float";
    else if constexpr (std::is_same_v<T, double>)
        return "double";
    else
        return "long double";
}

// ---- literals: values printed as C++ source, exactly (hex floats) -----------------------------------

std::string lit(float x);
std::string lit(double x);
std::string lit(long double x);
inline std::string lit(int x) {
    return std::to_string(x);
}
inline std::string lit(std::size_t x) {
    return std::to_string(x);
}
inline std::string lit(bool x) {
    return x ? "true" : "false";
}
inline std::string lit(const char* s) {
    return s;
}
inline std::string lit(const std::string& s) {
    return s;
}
template <class T>
std::string lit(const rota::vec2<T>& v) {
    return std::string("rota::vec2<") + type_name<T>() + ">{" + lit(v.x) + ", " + lit(v.y) + "}";
}
template <class T>
std::string lit(const rota::vec3<T>& v) {
    return std::string("rota::vec3<") + type_name<T>() + ">{" + lit(v.x) + ", " + lit(v.y) + ", " + lit(v.z) + "}";
}
template <class T>
std::string lit(const rota::vec4<T>& v) {
    return std::string("rota::vec4<") + type_name<T>() + ">{" + lit(v.x) + ", " + lit(v.y) + ", " + lit(v.z) + ", " +
           lit(v.w) + "}";
}
template <class T>
std::string lit(const rota::quat<T>& q) {
    return std::string("rota::quat<") + type_name<T>() + ">{" + lit(q.x) + ", " + lit(q.y) + ", " + lit(q.z) + ", " +
           lit(q.w) + "}";
}
template <class T>
std::string lit(const rota::mat3<T>& m) {
    std::string s = std::string("rota::mat3<") + type_name<T>() + ">::from_rows(";
    for (std::size_t r = 0; r < 3; ++r)
        s += std::string(r ? ", " : "") + "{" + lit(m(r, 0)) + ", " + lit(m(r, 1)) + ", " + lit(m(r, 2)) + "}";
    return s + ")";
}
template <class T>
std::string lit(const rota::mat4<T>& m) {
    std::string s = std::string("rota::mat4<") + type_name<T>() + ">::from_rows(";
    for (std::size_t r = 0; r < 4; ++r)
        s += std::string(r ? ", " : "") + "{" + lit(m(r, 0)) + ", " + lit(m(r, 1)) + ", " + lit(m(r, 2)) + ", " +
             lit(m(r, 3)) + "}";
    return s + ")";
}
inline std::string lit(rota::euler_order o) {
    return std::string("rota::euler_order::") + std::string(rota::to_string(o));
}

// "f(a, b, c)" with every argument as a literal: the failing call, ready to paste.
template <class... A>
std::string call(const std::string& f, const A&... a) {
    std::string s = f + "(";
    bool first = true;
    ((s += (first ? "" : ", ") + lit(a), first = false), ...);
    return s + ")";
}

// ---- random numbers ---------------------------------------------------------------------------------

// xoshiro256** (D. Blackman and S. Vigna, "Scrambled linear pseudorandom number generators", ACM
// TOMS 47, 2021), seeded through splitmix64 (Vigna's recommendation): fixed seeds, the same
// sequence on every platform.
class rng {
public:
    explicit rng(std::uint64_t seed) noexcept;
    std::uint64_t next() noexcept;
    // Uniform in [0, 1) with 53 random bits.
    double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1p-53; }
    double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
    // 10^uniform(log10 lo, log10 hi): every decade equally likely (lo, hi > 0).
    double log_uniform(double lo, double hi) noexcept;
    // Uniform integer in [0, n).
    std::size_t below(std::size_t n) noexcept { return static_cast<std::size_t>(next() % n); }
    bool coin() noexcept { return (next() >> 63) != 0; }
    double sign() noexcept { return coin() ? 1.0 : -1.0; }
    // A standard normal variate (Box-Muller; Knuth, TAOCP vol. 2, 3.4.1).
    double normal() noexcept;

private:
    std::uint64_t s_[4];
};

// ---- generators (inputs are T values; the reference reads them exactly) ------------------------------

template <class T>
T to(double x) {
    return static_cast<T>(x);
}

template <class T>
rota::vec3<T> random_unit_vector(rng& g) {
    for (;;) {
        const rota_ref::v3<R> v{R(g.normal()), R(g.normal()), R(g.normal())};
        const R n = rota_ref::norm(v);
        if (n > R(1e-3)) return rota_ref::to_vec3<rota::vec3<T>>(v / n);
    }
}
template <class T>
rota::vec3<T> random_vector(rng& g, double scale) {
    return {to<T>(g.uniform(-scale, scale)), to<T>(g.uniform(-scale, scale)), to<T>(g.uniform(-scale, scale))};
}
// A unit quaternion of T, rounded from a uniformly distributed one (Shoemake, "Uniform random
// rotations", Graphics Gems III, 1992), renormalised in R so that it is unit to T's rounding.
template <class T>
rota::quat<T> random_unit_quat(rng& g) {
    for (;;) {
        const rota_ref::q4<R> q{R(g.normal()), R(g.normal()), R(g.normal()), R(g.normal())};
        const R n = rota_ref::norm(q);
        if (n > R(1e-3)) return rota_ref::to_quat<rota::quat<T>>((R(1) / n) * q);
    }
}
// The unit quaternion of the rotation by `angle` about `axis`, rounded to T.
template <class T>
rota::quat<T> quat_of(const rota::vec3<T>& axis, long double angle) {
    return rota_ref::to_quat<rota::quat<T>>(
        rota_ref::axis_angle_quat<R>(rota_ref::from_vec3<R>(axis), static_cast<R>(angle)));
}
// An angle in [lo, hi] spread over the decades (magnitude), with a random sign.
template <class T>
T small_angle(rng& g, double lo, double hi) {
    return to<T>(g.sign() * g.log_uniform(lo, hi));
}
// A scale factor 10^k with k uniform in [lo, hi] (both decades).
inline double decade(rng& g, double lo_exp, double hi_exp) {
    return std::pow(10.0, g.uniform(lo_exp, hi_exp));
}

// A matrix U diag(s) V^T with random rotations U, V and the given singular values, computed in R and
// rounded to T (condition numbers up to 1e20, ranks 1 and 2 with exact zeros where rounding allows).
template <class T>
rota::mat3<T> matrix_with_singular_values(rng& g, R s1, R s2, R s3) {
    const rota_ref::m3<R> uu = rota_ref::to_matrix(rota_ref::from_quat<R>(random_unit_quat<long double>(g)));
    const rota_ref::m3<R> vv = rota_ref::to_matrix(rota_ref::from_quat<R>(random_unit_quat<long double>(g)));
    const rota_ref::m3<R> m =
        rota_ref::mul(rota_ref::mul(uu, rota_ref::diagonal<R>({s1, s2, s3})), rota_ref::transpose(vv));
    return rota_ref::to_mat3<rota::mat3<T>>(m);
}

// The kinds of 3x3 matrices of the matrix families, with a label for the report.
enum class matrix_kind {
    random,         // entries uniform in [-1, 1]
    conditioned,    // U diag(1, s, s') V^T, kappa = 1 .. 1e20
    rank2,          // s3 = 0 (exactly, before rounding)
    rank1,          // outer(a, b), repeated rows and columns
    scaled,         // a random matrix times 10^(-30 .. 30)
    subnormal,      // entries in the subnormal range of T
    huge,           // entries near max / 4
    near_rotation,  // a rotation plus noise of 1e-9 .. 1e-3
    reflection,     // det < 0
    diagonal,       // diagonal, equal entries included
    count
};
const char* name_of(matrix_kind k);

template <class T>
rota::mat3<T> random_matrix(rng& g, matrix_kind kind) {
    using std::numeric_limits;
    switch (kind) {
        case matrix_kind::conditioned: {
            const R k = R(decade(g, 0, 20)), k2 = R(decade(g, 0, 20));
            const R s2 = g.coin() ? R(1) / R(std::sqrt(static_cast<double>(k))) : R(1) / k2;
            return matrix_with_singular_values<T>(g, R(1), s2 > R(1) / k ? s2 : R(1) / k, R(g.sign()) / k);
        }
        case matrix_kind::rank2:
            return matrix_with_singular_values<T>(g, R(1), R(decade(g, -8, 0)), R(0));
        case matrix_kind::rank1: {
            rota::vec3<T> a = random_vector<T>(g, 1), b = random_vector<T>(g, 1);
            if (g.coin()) a = {T(1), T(1), T(1)};
            if (g.below(4) == 0) b = {to<T>(1e13), T(1), to<T>(2e13)};
            return rota::outer(a, b);
        }
        case matrix_kind::scaled: {
            const T s = to<T>(decade(g, std::is_same_v<T, float> ? -30 : -150, std::is_same_v<T, float> ? 30 : 150));
            return random_matrix<T>(g, matrix_kind::random) * s;
        }
        case matrix_kind::subnormal: {
            rota::mat3<T> m = random_matrix<T>(g, matrix_kind::random);
            const T tiny = numeric_limits<T>::min() * to<T>(g.uniform(1e-6, 0.5));
            for (std::size_t c = 0; c < 3; ++c) m.col[c] = m.col[c] * tiny;
            return m;
        }
        case matrix_kind::huge:
            return random_matrix<T>(g, matrix_kind::random) * (numeric_limits<T>::max() / T(4));
        case matrix_kind::near_rotation: {
            rota::mat3<T> m = rota::to_mat3(random_unit_quat<T>(g));
            const double e = decade(g, -9, -3);
            for (std::size_t c = 0; c < 3; ++c) m.col[c] += random_vector<T>(g, e);
            return m;
        }
        case matrix_kind::reflection: {
            rota::mat3<T> m = random_matrix<T>(g, matrix_kind::random);
            return rota::determinant(m) < T(0) ? m : -m;
        }
        case matrix_kind::diagonal: {
            const T a = to<T>(g.uniform(-2, 2));
            const T b = g.coin() ? a : to<T>(g.uniform(-2, 2)), c = g.coin() ? a : to<T>(g.uniform(-2, 2));
            return rota::mat3<T>::diagonal({a, b, c});
        }
        case matrix_kind::random:
        default:
            return rota::mat3<T>::from_cols(random_vector<T>(g, 1), random_vector<T>(g, 1), random_vector<T>(g, 1));
    }
}

// ---- reference helpers (precision R) ------------------------------------------------------------------

template <class V>
auto ref(const V& v) {
    if constexpr (std::is_same_v<V, rota::vec3<typename V::value_type>>)
        return rota_ref::from_vec3<R>(v);
    else if constexpr (std::is_same_v<V, rota::vec4<typename V::value_type>>)
        return rota_ref::from_vec4<R>(v);
    else if constexpr (std::is_same_v<V, rota::quat<typename V::value_type>>)
        return rota_ref::from_quat<R>(v);
    else if constexpr (std::is_same_v<V, rota::mat3<typename V::value_type>>)
        return rota_ref::from_mat3<R>(v);
    else
        return rota_ref::from_mat4<R>(v);
}
inline R max_abs(const rota_ref::v3<R>& v) {
    return rota_ref::max(rota_ref::abs(v.x), rota_ref::max(rota_ref::abs(v.y), rota_ref::abs(v.z)));
}
inline R max_abs(const rota_ref::q4<R>& q) {
    return rota_ref::max(rota_ref::max(rota_ref::abs(q.x), rota_ref::abs(q.y)),
                         rota_ref::max(rota_ref::abs(q.z), rota_ref::abs(q.w)));
}
inline R max_abs(const rota_ref::v4<R>& q) {
    return rota_ref::max(rota_ref::max(rota_ref::abs(q.x), rota_ref::abs(q.y)),
                         rota_ref::max(rota_ref::abs(q.z), rota_ref::abs(q.w)));
}
template <std::size_t N>
R max_abs(const rota_ref::matn<R, N>& m) {
    return rota_ref::max_abs(m);
}
// The largest |a_i - b_i|.
template <class A>
R max_diff(const A& a, const A& b) {
    return max_abs(a - b);
}
inline rota_ref::q4<R> operator-(const rota_ref::q4<R>& a, const rota_ref::q4<R>& b) {
    return rota_ref::operator-(a, b);
}
// |R^T R - I| elementwise max and |det R - 1| of a rotation-to-be, in R.
template <class T>
R orthogonality_error(const rota::mat3<T>& m) {
    const rota_ref::m3<R> r = ref(m);
    return rota_ref::max_abs(rota_ref::mul(rota_ref::transpose(r), r) - rota_ref::identity3<R>());
}
template <class T>
R determinant_error(const rota::mat3<T>& m) {
    return rota_ref::abs(rota_ref::det(ref(m)) - R(1));
}
// | |v| - 1 |, in R.
// |x - exact| / max(|exact|, min_normal(T)): the relative error of the standard model with gradual
// underflow (Higham 2002, sec. 2.1: fl(x op y) = (x op y)(1 + d) + e, |e| <= denorm_min / 2).
template <class T>
R rel_err(T x, R exact) {
    const R floor = R(std::numeric_limits<T>::min());
    return rota_ref::abs(R(x) - exact) / rota_ref::max(rota_ref::abs(exact), floor);
}

// An absolute error in units of u * scale, the scale floored at the smallest normal T (below it the
// standard model's absolute term denorm_min / 2 = u min_normal takes over): "err <= c u |x|".
template <class T>
R in_u(R err, R scale) {
    return err / (R(u<T>) * rota_ref::max(scale, R(std::numeric_limits<T>::min())));
}

template <class V>
R unit_error(const V& v) {
    return rota_ref::abs(rota_ref::norm(ref(v)) - R(1));
}
// The angle between the rotations of two quaternions (any lengths), in R.
template <class T>
R rotation_angle_between(const rota::quat<T>& a, const rota_ref::q4<R>& b) {
    return rota_ref::angle_between(ref(a), b);
}

// Component i of a vector or quaternion.
template <class V>
auto component(const V& v, std::size_t i) {
    if constexpr (std::is_same_v<V, rota::quat<typename V::value_type>>)
        return i == 0 ? v.x : i == 1 ? v.y : i == 2 ? v.z : v.w;
    else
        return v[i];
}
template <class V>
bool all_nan(const V& v) {
    bool all = true;
    if constexpr (rota::detail::is_matrix<V>::value) {
        for (std::size_t c = 0; c < V::dimension; ++c) all = all && all_nan(v.col[c]);
    } else if constexpr (std::is_floating_point_v<V>) {
        all = std::isnan(v);
    } else {
        for (std::size_t i = 0; i < V::dimension; ++i) all = all && std::isnan(component(v, i));
    }
    return all;
}

template <class V>
bool all_finite(const V& v) {
    if constexpr (std::is_floating_point_v<V>)
        return std::isfinite(v);
    else
        return rota::is_finite(v);
}

// ---- families, cases and results ----------------------------------------------------------------------

class context;

// One registered family: a name, what it covers, and its runs per type (null: not run for that type).
struct family {
    std::string name;
    std::string covers;  // the functions, for --list
    void (*run_float)(context&) = nullptr;
    void (*run_double)(context&) = nullptr;
    void (*run_long_double)(context&) = nullptr;
};
std::vector<family>& registry();
struct registrar {
    registrar(const char* name, const char* covers, void (*f)(context&), void (*d)(context&),
              void (*ld)(context&) = nullptr) {
        registry().push_back({name, covers, f, d, ld});
    }
};

// One measured quantity: a function's error in a unit, against its documented bound.
struct measurement {
    std::string family, function, unit, type;
    long double bound = 0;        // the bound (the smallest one, when it depends on the input)
    long double bound_max = 0;    // the largest bound seen (= bound when it is constant)
    long double worst = 0;        // the largest error
    long double worst_ratio = 0;  // the largest error / bound
    std::uint64_t cases = 0;
    std::string worst_input;  // the input of the largest error
};

class context {
public:
    context(const std::string& family, const char* type, std::uint64_t cases, std::uint64_t seed);

    rng& random() noexcept { return rng_; }
    std::uint64_t cases() const noexcept { return cases_; }
    std::uint64_t cases_run() const noexcept { return run_; }
    bool failed() const noexcept { return failed_; }
    const char* type() const noexcept { return type_; }

    // Runs body(i) for i = 0 .. cases - 1, or until a check fails. A check failing inside a case
    // reports once; the rest of the family is skipped.
    template <class F>
    void loop(F&& body) {
        for (std::uint64_t i = 0; i < cases_ && !failed_; ++i) {
            case_ = i;
            body(i);
            ++run_;
            if (!pending_.empty()) fail(pending_, "(not recorded: the case made no check after the call)");
        }
    }
    // A precondition check fired in rota: reported with the input of the case's next check.
    void precondition_failed(const std::string& what) {
        if (pending_.empty()) pending_ = what;
    }
    // A measured error of `function` (in `unit`) that must not exceed `bound`; NaN is a failure.
    // `input` builds the pasteable input line (called only for a new worst case or a failure).
    template <class D>
    bool error(const char* function, const char* unit, long double err, long double bound, D&& input) {
        if (failed_) return false;
        if (!pending_.empty()) return fail(pending_, input()), false;
        measurement& m = slot(function, unit, bound);
        ++m.cases;
        if (bound < m.bound) m.bound = bound;
        if (bound > m.bound_max) m.bound_max = bound;
        if (!(err <= bound)) {
            m.worst = std::isnan(err) ? std::numeric_limits<long double>::infinity() : err;
            m.worst_ratio = std::numeric_limits<long double>::infinity();
            m.worst_input = input();
            fail(std::string(function) + ": error " + number(err) + " " + unit + " exceeds the bound " + number(bound) +
                     " " + unit,
                 m.worst_input);
            return false;
        }
        if (bound > 0 && err / bound > m.worst_ratio) m.worst_ratio = err / bound;
        if (err > m.worst || m.worst_input.empty()) {
            m.worst = err > m.worst ? err : m.worst;
            m.worst_input = input();
        }
        return true;
    }
    // A property that must hold.
    template <class D>
    bool check(bool ok, const std::string& what, D&& input) {
        if (failed_) return false;
        if (!pending_.empty()) return fail(pending_, input()), false;
        if (!ok) fail(what, input());
        return ok;
    }
    // "no NaN (or infinity) from finite input": every component of v is finite.
    template <class V, class D>
    bool finite(const V& v, const char* function, D&& input) {
        return check(all_finite(v),
                     std::string(function) + ": non-finite result " + lit(v) +
                         " for finite input (the docs promise a finite result)",
                     input);
    }
    template <class V, class D>
    bool nan_result(const V& v, const char* function, D&& input) {
        return check(all_nan(v), std::string(function) + ": result " + lit(v) + " is not all-NaN as documented", input);
    }

    // A count over the whole run (not a bound): recorded for the report, e.g. how many inputs took
    // a documented fallback.
    void tally(const char* function, const char* unit, long double value, const std::string& note) {
        measurement& m = slot(function, unit, std::numeric_limits<long double>::infinity());
        m.cases = run_;
        m.worst = value;
        m.worst_input = note;
    }

    void fail(const std::string& what, const std::string& input);
    static std::string number(long double x);

private:
    measurement& slot(const char* function, const char* unit, long double bound);
    std::string family_;
    const char* type_;
    std::uint64_t cases_, case_ = 0, run_ = 0;
    bool failed_ = false;
    std::string pending_;
    rng rng_;
    std::vector<std::size_t> slots_;  // indices into results() for this run
};

std::vector<measurement>& results();

}  // namespace rota_verify
