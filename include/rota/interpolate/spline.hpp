// SPDX-License-Identifier: MIT
// rota/interpolate/spline.hpp: a C2 rotation spline through many keys at given times, with its
// angular velocity and acceleration (the construction of SciPy's RotationSpline: a cubic in each
// segment's rotation vector, on the SO(3) calculus of rotation/so3.hpp). Building one allocates
// (std::vector); evaluating does not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"
#include "../rotation/so3.hpp"

namespace rota {

/// A C2-continuous rotation spline through keys q_i at strictly increasing times t_i: between
/// consecutive keys the rotation is
///     R(t) = R_i exp(theta_i(t - t_i)),    theta_i a cubic polynomial of the rotation vector,
/// with theta_i(0) = 0 and theta_i(t_{i+1} - t_i) = log(R_i^-1 R_{i+1}) (the short rotation), and
/// the angular velocities at the keys solved for so that the angular velocity and the angular
/// acceleration are continuous everywhere (the construction of SciPy's RotationSpline: a cubic
/// spline in each segment's rotation vector, C2 on SO(3); the end conditions are "natural": zero
/// angular acceleration at the first and last key). So the spline
///   - interpolates its keys: at t = t_i it returns q_i exactly (up to the sign, chosen so that the
///     quaternion is continuous: +-q_i);
///   - is C2: rotation, angular velocity and angular acceleration are continuous, at the keys too;
///   - with two keys, or keys on one great circle at even steps, is slerp at constant speed;
///   - is invariant: rotating every key by the same rotation (left or right) rotates the spline;
///   - handles uneven times, and any angle below 180 degrees between neighbours (a pair exactly
///     180 degrees apart has no unique short rotation: one of the two is taken).
/// The angular-rate equations are a block-tridiagonal linear system with a term quadratic in the
/// rates; Newton's method solves it (each step a block Thomas solve), to full precision in a handful
/// of steps, at most 64 (see solve()).
/// Outside [t_0, t_{n-1}] the spline continues at the end's angular velocity (a constant-speed
/// rotation, which keeps it C2 there: the acceleration is zero at both ends). Clamp t to hold the
/// end keys instead. With one key it is that key; with none, the identity.
/// Bad input: keys are normalised (a zero key is the identity); times that are not finite and
/// strictly increasing make the spline invalid (valid() is false) and every evaluation NaN; NaN
/// keys give NaN. Building allocates (std::vector) and may throw std::bad_alloc; evaluating does
/// not allocate and is noexcept.
template <class T>
class rotation_spline {
public:
    rotation_spline() = default;

    /// The spline through the n keys at the n times (copied; strictly increasing for a valid spline).
    rotation_spline(const T* times, const quat<T>* keys, std::size_t n) {
        if (n == 0) return;
        times_.assign(times, times + n);
        keys_.resize(n);
        rates_.assign(n, vec3<T>{});
        for (std::size_t i = 0; i < n; ++i) {
            if (!detail::is_finite(times[i]) || (i > 0 && !(times[i] > times[i - 1]))) valid_ = false;
            keys_[i] = normalize(keys[i]);
            if (i > 0 && dot(keys_[i - 1], keys_[i]) < T(0)) keys_[i] = -keys_[i];
        }
        if (n < 2 || !valid_) return;
        solve();
    }

    /// True when the times are finite and strictly increasing (else every evaluation is NaN).
    [[nodiscard]] bool valid() const noexcept { return valid_; }
    /// True when the angular-rate equations were solved, so that the angular acceleration is
    /// continuous at the knots (C2). False when no solution was found, for extreme keys (turns near
    /// 180 degrees over gaps a hundred times shorter than their neighbours'): the spline is then C1,
    /// from the rates of smallest residual, and its acceleration jumps at some knots. True for 0, 1
    /// and 2 keys; false when not valid().
    [[nodiscard]] bool is_c2() const noexcept { return valid_ && c2_; }
    /// The number of keys.
    [[nodiscard]] std::size_t size() const noexcept { return keys_.size(); }
    /// The key times, as given.
    [[nodiscard]] const std::vector<T>& times() const noexcept { return times_; }
    /// The keys as the spline passes through them (normalised, signs made continuous).
    [[nodiscard]] const std::vector<quat<T>>& keys() const noexcept { return keys_; }

    /// The rotation at time t.
    [[nodiscard]] quat<T> operator()(T t) const noexcept {
        if (keys_.empty()) return valid_ ? quat<T>{} : nan_quat();
        const point p = locate(t);
        if (p.nan) return nan_quat();
        if (p.theta_is_zero) return keys_[p.key];
        return keys_[p.key] * from_rotvec(p.theta);
    }

    /// The angular velocity at time t, in the fixed (world) frame: dR/dt R^T = [omega]x.
    [[nodiscard]] vec3<T> angular_velocity(T t) const noexcept {
        if (keys_.empty()) return valid_ ? vec3<T>{} : nan_vec();
        const point p = locate(t);
        if (p.nan) return nan_vec();
        const detail::so3_jacobian_coefficients<T> k = detail::so3_coefficients(length(p.theta));
        return rotate((*this)(t), detail::right_jacobian_times(p.theta, k, p.rate));
    }

    /// The angular acceleration at time t, in the fixed frame (the derivative of angular_velocity).
    [[nodiscard]] vec3<T> angular_acceleration(T t) const noexcept {
        if (keys_.empty()) return valid_ ? vec3<T>{} : nan_vec();
        const point p = locate(t);
        if (p.nan) return nan_vec();
        const detail::so3_jacobian_coefficients<T> k = detail::so3_coefficients(length(p.theta));
        const vec3<T> body =
            detail::right_jacobian_times(p.theta, k, p.acceleration) + detail::jacobian_rate_term(p.theta, k, p.rate);
        return rotate((*this)(t), body);
    }

private:
    // theta(tau) = rates_[i] tau + c2 tau^2 + c3 tau^3 on segment i, or around its end, with
    // sigma = tau - D_i <= 0: theta_i + end_rate sigma + c2_end sigma^2 + c3 sigma^3 (the same
    // cubic). Each half of the segment is evaluated from its nearer end, so that the terms, which
    // cancel when the rates are large against theta_i / D_i, are small there: the keys, velocities
    // and accelerations at both ends come out to a few ulps.
    struct segment {
        vec3<T> c2, c3, c2_end, end_rate, end;
    };
    /// Where t falls: the key to start from and the rotation vector (and its derivatives) to apply.
    struct point {
        std::size_t key = 0;
        vec3<T> theta{}, rate{}, acceleration{};
        bool theta_is_zero = false, nan = false;
    };

    static quat<T> nan_quat() noexcept { return detail::all_nan<quat<T>>(); }
    static vec3<T> nan_vec() noexcept { return detail::all_nan<vec3<T>>(); }

    point locate(T t) const noexcept {
        point p;
        const std::size_t n = keys_.size();
        if (!valid_ || detail::is_nan(t)) {
            p.nan = true;
            return p;
        }
        if (n == 1) {
            p.theta_is_zero = true;
            return p;
        }
        if (t <= times_.front() || t >= times_.back()) {
            // Before the first or after the last key: constant angular velocity.
            p.key = t <= times_.front() ? 0 : n - 1;
            const T tau = t - times_[p.key];
            p.theta_is_zero = detail::exactly_equal(tau, T(0));
            p.rate = rates_[p.key];
            p.theta = p.rate * tau;
            return p;
        }
        // The segment [t_i, t_{i+1}) containing t.
        std::size_t lo = 0, hi = n - 1;
        while (hi - lo > 1) {
            const std::size_t mid = lo + (hi - lo) / 2;
            (times_[mid] <= t ? lo : hi) = mid;
        }
        const T tau = t - times_[lo], sigma = t - times_[lo + 1];
        const segment& s = segments_[lo];
        p.key = lo;
        if (tau <= -sigma) {  // the first half: from t_i
            const vec3<T>& c1 = rates_[lo];
            p.theta_is_zero = detail::exactly_equal(tau, T(0));
            p.theta = ((s.c3 * tau + s.c2) * tau + c1) * tau;
            p.rate = (T(3) * s.c3 * tau + T(2) * s.c2) * tau + c1;
            p.acceleration = T(6) * s.c3 * tau + T(2) * s.c2;
        } else {  // the second half: from t_{i+1}
            p.theta = s.end + ((s.c3 * sigma + s.c2_end) * sigma + s.end_rate) * sigma;
            p.rate = (T(3) * s.c3 * sigma + T(2) * s.c2_end) * sigma + s.end_rate;
            p.acceleration = T(6) * s.c3 * sigma + T(2) * s.c2_end;
        }
        return p;
    }

    /// Solves the knot rates w_i (body frame, the derivative of theta at the start of each segment)
    /// from the acceleration continuity at interior knots and zero acceleration at the ends. With
    /// D_i = t_{i+1} - t_i, theta_i the segment's rotation vector, J_i = J_r(theta_i), the cubic of
    /// segment i has theta(0) = 0, theta'(0) = w_i, theta(D_i) = theta_i, theta'(D_i) = J_i^-1 w_{i+1},
    /// and continuity of J_r(theta) theta'' + N(theta, theta') at knot i gives F_i(w) = 0 with
    ///   F_i = (2/D_{i-1}) J_{i-1} w_{i-1} + 4 (1/D_{i-1} + 1/D_i) w_i + (2/D_i) J_i^-1 w_{i+1}
    ///         + N(theta_{i-1}, J_{i-1}^-1 w_i) - 6 theta_{i-1} / D_{i-1}^2 - 6 theta_i / D_i^2
    /// (J theta = theta), the ends dropping the missing side. N is quadratic in w_i, so F is a linear
    /// block-tridiagonal part plus a term on the diagonal blocks only. Newton's method solves it:
    /// each step a block Thomas solve with the diagonal blocks 4 (1/D_{i-1} + 1/D_i) I + dN_i/dw_i,
    /// damped by halving until |F| decreases (Dennis and Schnabel, "Numerical Methods for
    /// Unconstrained Optimization and Nonlinear Equations", 1983, sec. 6.3), continued in N's weight
    /// where it stalls (below). It converges quadratically where the lagged iteration (N moved to the
    /// right-hand side, SciPy's) diverges, and stops when its correction falls below 16 epsilon of
    /// the rates' size.
    void solve() {
        const std::size_t n = keys_.size(), m = n - 1;
        std::vector<vec3<T>> theta(m);
        std::vector<detail::so3_jacobian_coefficients<T>> k(m);
        std::vector<mat3<T>> lower(n), upper(n), c_prime(n);
        std::vector<vec3<T>> f(n), d_prime(n), step(n), trial(n), best(n);
        std::vector<T> duration(m);
        for (std::size_t i = 0; i < m; ++i) {
            duration[i] = times_[i + 1] - times_[i];
            theta[i] = to_rotvec(conjugate(keys_[i]) * keys_[i + 1]);
            k[i] = detail::so3_coefficients(length(theta[i]));
        }
        for (std::size_t i = 0; i < n; ++i) {
            lower[i] =
                i > 0 ? (T(2) / duration[i - 1]) * detail::right_jacobian(theta[i - 1], k[i - 1]) : mat3<T>::zero();
            upper[i] = i < m ? (T(2) / duration[i]) * detail::right_jacobian_inverse(theta[i], k[i]) : mat3<T>::zero();
        }
        const auto diagonal = [&](std::size_t i) {
            return (i > 0 ? T(4) / duration[i - 1] : T(0)) + (i < m ? T(4) / duration[i] : T(0));
        };
        T homotopy = 1;  // the weight of N in F: 0 .. 1 (see below)
        // F(w) into out; returns sum |F_i|^2.
        const auto residual = [&](const std::vector<vec3<T>>& w, std::vector<vec3<T>>& out) {
            T sum = 0;
            for (std::size_t i = 0; i < n; ++i) {
                vec3<T> r = diagonal(i) * w[i];
                if (i > 0) {
                    const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i - 1], k[i - 1], w[i]);
                    r += lower[i] * w[i - 1] + homotopy * detail::jacobian_rate_term(theta[i - 1], k[i - 1], end_rate) -
                         (T(6) / (duration[i - 1] * duration[i - 1])) * theta[i - 1];
                }
                if (i < m) r += upper[i] * w[i + 1] - (T(6) / (duration[i] * duration[i])) * theta[i];
                out[i] = r;
                sum += length_squared(r);
            }
            return sum;
        };
        T scale = 0;  // the size of the rates, for the convergence test
        for (std::size_t i = 0; i < m; ++i) scale = std::fmax(scale, length(theta[i]) / duration[i]);
        // Damped Newton on F from rates_; true when the correction fell to the rounding level of the
        // rates. Leaves the converged iterate, or the one of smallest |F|, in rates_.
        const auto newton = [&](int max_steps) {
            T norm = residual(rates_, f), best_norm = norm;
            best = rates_;
            bool converged = false;
            for (int iteration = 0; iteration < max_steps; ++iteration) {
                for (std::size_t i = 0; i < n; ++i) {  // F'(w) step = F(w) by block Thomas
                    const T d = diagonal(i);
                    mat3<T> pivot = mat3<T>::diagonal({d, d, d});
                    vec3<T> r = f[i];
                    if (i > 0) {
                        pivot += homotopy * rate_term_derivative(theta[i - 1], k[i - 1], rates_[i]);
                        pivot -= lower[i] * c_prime[i - 1];
                        r -= lower[i] * d_prime[i - 1];
                    }
                    const mat3<T> pivot_inverse = inverse(pivot);
                    c_prime[i] = pivot_inverse * upper[i];
                    d_prime[i] = pivot_inverse * r;
                }
                T change = 0;
                for (std::size_t j = n; j-- > 0;) {
                    step[j] = j + 1 < n ? d_prime[j] - c_prime[j] * step[j + 1] : d_prime[j];
                    change = std::fmax(change, detail::max_abs_component(step[j], detail::indices<vec3<T>>{}));
                }
                if (!detail::is_finite(change)) break;  // a singular pivot (or NaN keys)
                // Converged: the Newton correction is at the rounding level of the rates (16 epsilon
                // of their own size or of the segments' average rates, whichever is larger); the
                // iterate is then within about that of the root (quadratic convergence).
                T size = scale;
                for (const vec3<T>& w : rates_)
                    size = std::fmax(size, detail::max_abs_component(w, detail::indices<vec3<T>>{}));
                if (!(change > T(16) * epsilon<T> * size)) {
                    for (std::size_t j = 0; j < n; ++j) rates_[j] -= step[j];
                    best = rates_;
                    converged = true;
                    break;
                }
                T lambda = 1, trial_norm = 0;  // the full step, or its first halving that decreases |F|
                for (int halving = 0; halving < 12; ++halving, lambda *= T(0.5)) {
                    for (std::size_t j = 0; j < n; ++j) trial[j] = rates_[j] - lambda * step[j];
                    trial_norm = residual(trial, f);
                    if (trial_norm < norm) break;
                }
                rates_.swap(trial);
                norm = trial_norm;
                if (norm < best_norm) {
                    best_norm = norm;
                    best = rates_;
                }
            }
            rates_ = best;
            return converged;
        };
        // Newton from w = 0 (its first step is the linear, N-free solution). Where it does not
        // converge (short segments next to long ones with large turns: |F| has a local minimum),
        // continuation in N's weight h: solve for h = 0, then step h toward 1 from the last
        // solution, halving a step that fails (Allgower and Georg, "Numerical Continuation
        // Methods", 1990, ch. 1). If h = 1 is not reached, the best iterate of Newton at h = 1 is kept
        // (C1, and C2 only to its residual; not met on the random splines of tests/verify).
        if (!newton(32)) {
            homotopy = 0;
            std::fill(rates_.begin(), rates_.end(), vec3<T>{});
            newton(8);  // linear: one step
            T reached = 0, increment = T(1) / T(8);
            while (reached < T(1) && increment >= T(1) / T(4096)) {
                const std::vector<vec3<T>> saved = rates_;
                homotopy = reached + increment < T(1) ? reached + increment : T(1);
                if (newton(32)) {
                    reached = homotopy;
                    increment = increment * T(2) < T(1) / T(4) ? increment * T(2) : T(1) / T(4);
                } else {
                    rates_ = saved;
                    increment *= T(0.5);
                }
            }
            if (reached < T(1)) {
                homotopy = 1;
                c2_ = newton(64);
            }
        }
        segments_.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const T d = duration[i];
            const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i], k[i], rates_[i + 1]);
            // The Hermite cubic's second derivative at each end, theta''(0) = (6 theta / D - 4 w - 2 e) / D
            // and theta''(D) = (-6 theta / D + 2 w + 4 e) / D, and its third, (-12 theta / D + 6 w + 6 e) / D^2.
            segments_[i].c2 = ((T(3) / d) * theta[i] - T(2) * rates_[i] - end_rate) / d;
            segments_[i].c2_end = ((T(-3) / d) * theta[i] + rates_[i] + T(2) * end_rate) / d;
            segments_[i].c3 = ((T(-2) / d) * theta[i] + rates_[i] + end_rate) / (d * d);
            segments_[i].end_rate = end_rate;
            segments_[i].end = theta[i];
        }
    }

    /// d/dw N(theta, J_r(theta)^-1 w) = (dN/dr) J_r^-1 for N of so3.hpp's jacobian_rate_term
    /// (quadratic in r): dN/dr delta = (theta . delta) (k1 theta x r + k2 theta x (theta x r))
    ///   + (theta . r) (k1 theta x delta + k2 theta x (theta x delta)) + beta (delta x (theta x r) + r x (theta x
    ///   delta)).
    static mat3<T> rate_term_derivative(const vec3<T>& theta, const detail::so3_jacobian_coefficients<T>& k,
                                        const vec3<T>& w) noexcept {
        const vec3<T> r = detail::right_jacobian_inverse_times(theta, k, w);
        const vec3<T> tr = cross(theta, r);
        const vec3<T> a = k.k1 * tr + k.k2 * cross(theta, tr);
        const T theta_r = dot(theta, r);
        mat3<T> d;
        for (std::size_t c = 0; c < 3; ++c) {
            vec3<T> e{};
            e[c] = T(1);
            const vec3<T> td = cross(theta, e);
            d.col[c] =
                theta[c] * a + theta_r * (k.k1 * td + k.k2 * cross(theta, td)) + k.beta * (cross(e, tr) + cross(r, td));
        }
        return d * detail::right_jacobian_inverse(theta, k);
    }

    std::vector<T> times_;
    std::vector<quat<T>> keys_;
    std::vector<vec3<T>> rates_;  // body-frame angular velocity at each key
    std::vector<segment> segments_;
    bool valid_ = true;
    bool c2_ = true;
};

}  // namespace rota
