// SPDX-License-Identifier: MIT
// rota/interpolate/spline.hpp: a C2 rotation spline through many keys at given times, with its
// angular velocity and acceleration (the construction of SciPy's RotationSpline: a cubic in each
// segment's rotation vector, on the SO(3) calculus of rotation/so3.hpp). Building one allocates
// (std::vector); evaluating does not.
#pragma once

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

// A C2-continuous rotation spline through keys q_i at strictly increasing times t_i: between
// consecutive keys the rotation is
//     R(t) = R_i exp(theta_i(t - t_i)),    theta_i a cubic polynomial of the rotation vector,
// with theta_i(0) = 0 and theta_i(t_{i+1} - t_i) = log(R_i^-1 R_{i+1}) (the short rotation), and
// the angular velocities at the keys solved for so that the angular velocity and the angular
// acceleration are continuous everywhere (the construction of SciPy's RotationSpline: a cubic
// spline in each segment's rotation vector, C2 on SO(3); the end conditions are "natural": zero
// angular acceleration at the first and last key). So the spline
//   - interpolates its keys: at t = t_i it returns q_i exactly (up to the sign, chosen so that the
//     quaternion is continuous: +-q_i);
//   - is C2: rotation, angular velocity and angular acceleration are continuous, at the keys too;
//   - with two keys, or keys on one great circle at even steps, is slerp at constant speed;
//   - is invariant: rotating every key by the same rotation (left or right) rotates the spline;
//   - handles uneven times, and any angle below 180 degrees between neighbours (a pair exactly
//     180 degrees apart has no unique short rotation: one of the two is taken).
// The angular-rate equations are a block-tridiagonal linear system with a term quadratic in the
// rates; it is solved by fixed-point iteration on that term (each step a block Thomas solve,
// diagonally dominant since |J_r| <= 1 and |J_r^-1| <= pi/2), to full precision in a handful of
// steps, at most 64.
// Outside [t_0, t_{n-1}] the spline continues at the end's angular velocity (a constant-speed
// rotation, which keeps it C2 there: the acceleration is zero at both ends). Clamp t to hold the
// end keys instead. With one key it is that key; with none, the identity.
// Bad input: keys are normalised (a zero key is the identity); times that are not finite and
// strictly increasing make the spline invalid (valid() is false) and every evaluation NaN; NaN
// keys give NaN. Building allocates (std::vector) and may throw std::bad_alloc; evaluating does
// not allocate and is noexcept.
template <class T>
class rotation_spline {
public:
    rotation_spline() = default;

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

    [[nodiscard]] bool valid() const noexcept { return valid_; }
    [[nodiscard]] std::size_t size() const noexcept { return keys_.size(); }
    [[nodiscard]] const std::vector<T>& times() const noexcept { return times_; }
    // The keys as the spline passes through them (normalised, signs made continuous).
    [[nodiscard]] const std::vector<quat<T>>& keys() const noexcept { return keys_; }

    // The rotation at time t.
    [[nodiscard]] quat<T> operator()(T t) const noexcept {
        if (keys_.empty()) return valid_ ? quat<T>{} : nan_quat();
        const point p = locate(t);
        if (p.nan) return nan_quat();
        if (p.theta_is_zero) return keys_[p.key];
        return keys_[p.key] * from_rotvec(p.theta);
    }

    // The angular velocity at time t, in the fixed (world) frame: dR/dt R^T = [omega]x.
    [[nodiscard]] vec3<T> angular_velocity(T t) const noexcept {
        if (keys_.empty()) return valid_ ? vec3<T>{} : nan_vec();
        const point p = locate(t);
        if (p.nan) return nan_vec();
        const detail::so3_jacobian_coefficients<T> k = detail::so3_coefficients(length(p.theta));
        return rotate((*this)(t), detail::right_jacobian_times(p.theta, k, p.rate));
    }

    // The angular acceleration at time t, in the fixed frame (the derivative of angular_velocity).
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
    // theta(tau) = rates_[i] tau + c2 tau^2 + c3 tau^3 on segment i.
    struct segment {
        vec3<T> c2, c3;
    };
    // Where t falls: the key to start from and the rotation vector (and its derivatives) to apply.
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
        if (!valid_ || t != t) {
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
            p.theta_is_zero = tau == T(0);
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
        const T tau = t - times_[lo];
        const segment& s = segments_[lo];
        const vec3<T>& c1 = rates_[lo];
        p.key = lo;
        p.theta_is_zero = tau == T(0);
        p.theta = ((s.c3 * tau + s.c2) * tau + c1) * tau;
        p.rate = (T(3) * s.c3 * tau + T(2) * s.c2) * tau + c1;
        p.acceleration = T(6) * s.c3 * tau + T(2) * s.c2;
        return p;
    }

    // Solves the knot rates w_i (body frame, the derivative of theta at the start of each segment)
    // from the acceleration continuity at interior knots and zero acceleration at the ends. With
    // D_i = t_{i+1} - t_i, theta_i the segment's rotation vector, J_i = J_r(theta_i), the cubic of
    // segment i has theta(0) = 0, theta'(0) = w_i, theta(D_i) = theta_i, theta'(D_i) = J_i^-1 w_{i+1},
    // and continuity of J_r(theta) theta'' + N(theta, theta') at knot i gives
    //   (2/D_{i-1}) J_{i-1} w_{i-1} + 4 (1/D_{i-1} + 1/D_i) w_i + (2/D_i) J_i^-1 w_{i+1}
    //       = 6 theta_{i-1} / D_{i-1}^2 + 6 theta_i / D_i^2 - N(theta_{i-1}, J_{i-1}^-1 w_i),
    // (J theta = theta), the ends dropping the missing side. N is lagged by one iteration.
    void solve() {
        const std::size_t n = keys_.size(), m = n - 1;
        std::vector<vec3<T>> theta(m);
        std::vector<detail::so3_jacobian_coefficients<T>> k(m);
        std::vector<mat3<T>> lower(n), upper(n), c_prime(n);
        std::vector<vec3<T>> rhs(n), d_prime(n);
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
        T scale = 0;  // the size of the rates, for the convergence test
        for (std::size_t i = 0; i < m; ++i) scale = std::fmax(scale, length(theta[i]) / duration[i]);
        for (int iteration = 0; iteration < 64; ++iteration) {
            for (std::size_t i = 0; i < n; ++i) {
                vec3<T> r{};
                if (i > 0) {
                    const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i - 1], k[i - 1], rates_[i]);
                    r += (T(6) / (duration[i - 1] * duration[i - 1])) * theta[i - 1] -
                         detail::jacobian_rate_term(theta[i - 1], k[i - 1], end_rate);
                }
                if (i < m) r += (T(6) / (duration[i] * duration[i])) * theta[i];
                rhs[i] = r;
            }
            // Block Thomas: the diagonal blocks are multiples of the identity.
            for (std::size_t i = 0; i < n; ++i) {
                const T diagonal = (i > 0 ? T(4) / duration[i - 1] : T(0)) + (i < m ? T(4) / duration[i] : T(0));
                mat3<T> pivot = mat3<T>::diagonal({diagonal, diagonal, diagonal});
                vec3<T> r = rhs[i];
                if (i > 0) {
                    pivot -= lower[i] * c_prime[i - 1];
                    r -= lower[i] * d_prime[i - 1];
                }
                const mat3<T> pivot_inverse = inverse(pivot);
                c_prime[i] = pivot_inverse * upper[i];
                d_prime[i] = pivot_inverse * r;
            }
            T change = 0;
            for (std::size_t j = n; j-- > 0;) {
                const vec3<T> w = j + 1 < n ? d_prime[j] - c_prime[j] * rates_[j + 1] : d_prime[j];
                change = std::fmax(change, detail::max_abs_component(w - rates_[j], detail::indices<vec3<T>>{}));
                rates_[j] = w;
            }
            if (!(change > T(4) * epsilon<T> * scale)) break;  // converged (or NaN: stop)
        }
        segments_.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const T d = duration[i];
            const vec3<T> end_rate = detail::right_jacobian_inverse_times(theta[i], k[i], rates_[i + 1]);
            segments_[i].c2 = ((T(3) / d) * theta[i] - T(2) * rates_[i] - end_rate) / d;
            segments_[i].c3 = ((T(-2) / d) * theta[i] + rates_[i] + end_rate) / (d * d);
        }
    }

    std::vector<T> times_;
    std::vector<quat<T>> keys_;
    std::vector<vec3<T>> rates_;  // body-frame angular velocity at each key
    std::vector<segment> segments_;
    bool valid_ = true;
};

}  // namespace rota
