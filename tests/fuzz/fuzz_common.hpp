// SPDX-License-Identifier: MIT
// tests/fuzz/fuzz_common.hpp: what rota's libFuzzer targets share: reading values from the fuzzer's
// bytes, and the checks (a failed check prints what failed and aborts, which libFuzzer reports with
// the input that caused it; the input then goes into tests/verify/test_regressions.cpp).
//
// The bytes are read as a stream of values. A mode byte picks, per value, either the raw bits of a
// float or double (every NaN payload, infinity, subnormal, huge value) or one of the "interesting"
// values where rotation code breaks (0, -0, +-1, +-pi, +-pi/2, tiny, huge, the type's limits), so
// that the fuzzer reaches the degenerate cases quickly. Running out of bytes reads zeros.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <rota/rota.hpp>

namespace rota_fuzz {

class input {
public:
    input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    bool flag() { return (byte() & 1) != 0; }

    // With ROTA_FUZZ_TRACE set in the environment, every value read is printed (hex floats): the
    // input of a crash, ready for a regression test.
    template <class T>
    T value() {
        const T x = read<T>();
        if (std::getenv("ROTA_FUZZ_TRACE")) std::fprintf(stderr, "value %La\n", static_cast<long double>(x));
        return x;
    }
    template <class T>
    T read() {
        const std::uint8_t mode = byte();
        if (mode < 128) {  // raw bits
            T x;
            unsigned char bits[sizeof(T)];
            for (unsigned char& b : bits) b = byte();
            std::memcpy(&x, bits, sizeof x);
            return x;
        }
        // An interesting value, times a small random-ish factor for some modes.
        const T m = static_cast<T>(1 + (byte() % 16)) / T(8);
        switch (mode % 16) {
            case 0:
                return T(0);
            case 1:
                return -T(0);
            case 2:
                return T(1);
            case 3:
                return T(-1);
            case 4:
                return rota::pi<T> * m;
            case 5:
                return rota::half_pi<T> * (flag() ? T(1) : T(-1));
            case 6:
                return std::numeric_limits<T>::epsilon() * m;
            case 7:
                return std::numeric_limits<T>::min() * m;
            case 8:
                return std::numeric_limits<T>::denorm_min() * static_cast<T>(byte());
            case 9:
                return std::numeric_limits<T>::max() * m / T(2);
            case 10:
                return std::numeric_limits<T>::infinity();
            case 11:
                return std::numeric_limits<T>::quiet_NaN();
            case 12:
                return T(1) + std::numeric_limits<T>::epsilon() * static_cast<T>(static_cast<int>(byte()) - 128);
            case 13:
                return rota::pi<T> + std::numeric_limits<T>::epsilon() * static_cast<T>(static_cast<int>(byte()) - 128);
            default:
                return m * static_cast<T>(static_cast<int>(byte()) - 128);
        }
    }
    template <class T>
    rota::vec2<T> vec2() {
        const T x = value<T>();
        return {x, value<T>()};
    }
    template <class T>
    rota::vec3<T> vec3() {
        const T x = value<T>(), y = value<T>();
        return {x, y, value<T>()};
    }
    template <class T>
    rota::vec4<T> vec4() {
        const T x = value<T>(), y = value<T>(), z = value<T>();
        return {x, y, z, value<T>()};
    }
    template <class T>
    rota::quat<T> quat() {
        const rota::vec4<T> v = vec4<T>();
        return {v.x, v.y, v.z, v.w};
    }
    template <class T>
    rota::mat3<T> mat3() {
        const rota::vec3<T> a = vec3<T>(), b = vec3<T>();
        return rota::mat3<T>::from_cols(a, b, vec3<T>());
    }
    template <class T>
    rota::mat4<T> mat4() {
        const rota::vec4<T> a = vec4<T>(), b = vec4<T>(), c = vec4<T>();
        return rota::mat4<T>::from_cols(a, b, c, vec4<T>());
    }

private:
    const std::uint8_t* data_;
    std::size_t size_, pos_ = 0;
};

// A failed check: the message, then abort() (libFuzzer saves the input as crash-*).
[[noreturn]] inline void fail(const char* what, const char* file, int line) {
    std::fprintf(stderr, "rota fuzz check failed: %s (%s:%d)\n", what, file, line);
    std::abort();
}
inline void require(bool ok, const char* what, const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
    if (!ok) fail(what, file, line);
}

template <class V>
bool finite(const V& v) {
    return rota::is_finite(v);
}
template <class V>
bool all_nan(const V& v) {
    for (std::size_t i = 0; i < V::dimension; ++i)
        if (!std::isnan(v[i])) return false;
    return true;
}
template <class T>
bool all_nan(const rota::quat<T>& q) {
    return std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) && std::isnan(q.w);
}
template <class T>
bool all_nan(const rota::mat3<T>& m) {
    return all_nan(m.col[0]) && all_nan(m.col[1]) && all_nan(m.col[2]);
}
template <class T>
bool all_nan(const rota::mat4<T>& m) {
    return all_nan(m.col[0]) && all_nan(m.col[1]) && all_nan(m.col[2]) && all_nan(m.col[3]);
}

// |R^T R - I| and |det R - 1| within tol (a looser test than the harness's bounds: the fuzzer
// looks for gross failures, NaN and crashes; the harness measures the bounds).
template <class T>
bool rotation_within(const rota::mat3<T>& r, long double tol) {
    const rota::mat3<long double> l = rota::cast<long double>(r);
    const rota::mat3<long double> e = rota::transpose(l) * l - rota::mat3<long double>::identity();
    for (std::size_t c = 0; c < 3; ++c)
        for (std::size_t k = 0; k < 3; ++k)
            if (!(std::fabs(e(k, c)) <= tol)) return false;
    return std::fabs(rota::determinant(l) - 1) <= tol;
}

template <class T>
constexpr long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());

// The angle of the rotation A^T B in long double: atan2(|skew part|, trace - 1) (Murray, Li and
// Sastry, "A Mathematical Introduction to Robotic Manipulation", 1994, ch. 2), without rota's
// precondition check (A and B are rotations only to T's rounding, not to long double's).
template <class T>
long double angle_of(const rota::mat3<T>& a, const rota::mat3<T>& b) {
    const rota::mat3<long double> m = rota::transpose(rota::cast<long double>(a)) * rota::cast<long double>(b);
    const long double x = m(2, 1) - m(1, 2), y = m(0, 2) - m(2, 0), z = m(1, 0) - m(0, 1);
    return std::atan2(std::sqrt(x * x + y * y + z * z), m(0, 0) + m(1, 1) + m(2, 2) - 1);
}

// Runs f<float> or f<double> on the input, by its first byte.
template <template <class> class F>
int run_by_type(const std::uint8_t* data, std::size_t size) {
    input in(data, size);
    if (in.flag())
        F<double>{}(in);
    else
        F<float>{}(in);
    return 0;
}

}  // namespace rota_fuzz
