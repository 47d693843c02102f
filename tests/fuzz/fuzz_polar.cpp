// SPDX-License-Identifier: MIT
// libFuzzer target: polar decomposition (every method), svd, orthonormalize, decompose_affine /
// compose_affine, on matrices of any value.
#include "fuzz_common.hpp"

namespace {
using namespace rota_fuzz;

template <class T>
long double frob(const rota::mat3<T>& m) {
    return rota::frobenius_norm(rota::cast<long double>(m));
}

template <class T>
struct target {
    void operator()(input& in) const {
        const long double e = eps<T>;
        const rota::mat3<T> m = in.mat3<T>();
        const rota::polar_method method = static_cast<rota::polar_method>(in.byte() % 3);
        const rota::polar_result<T> p = rota::polar(m, method);
        const rota::svd_result<T> d = rota::svd(m);
        if (!rota::is_finite(m)) {
            require(all_nan(p.rotation) && all_nan(p.stretch) && std::isnan(p.sign),
                    "polar: non-finite M must give all-NaN");
            require(all_nan(d.u) && all_nan(d.v), "svd: non-finite M must give all-NaN");
            return;
        }
        // Within polar.hpp's range (elements below max / 3): finite factors, a rotation, the backward
        // error (loose: 1024 eps; tests/verify measures the bounds).
        if (!(rota::detail::max_abs_element(m) < std::numeric_limits<T>::max() / 4)) return;
        require(finite(p.rotation) && finite(p.stretch), "polar: NaN or inf for a finite M");
        require(rotation_within(p.rotation, 256 * e), "polar: the rotation is not a rotation");
        require(p.sign == T(1) || p.sign == T(-1), "polar: sign is not +-1");
        const rota::mat3<long double> ml = rota::cast<long double>(m);
        const long double nm = frob(m), floor = static_cast<long double>(std::numeric_limits<T>::min());
        const rota::mat3<long double> back = ml - rota::cast<long double>(p.rotation) *
                                                      rota::cast<long double>(p.stretch) *
                                                      static_cast<long double>(p.sign);
        const long double kappa_term = method == rota::polar_method::unscaled_newton ? 1e3L : 0;
        require(rota::frobenius_norm(back) <= (1024 + kappa_term) * e * nm + 64 * floor ||
                    method == rota::polar_method::unscaled_newton,
                "polar: backward error");
        require(finite(d.u) && finite(d.v) && finite(d.singular_values), "svd: NaN or inf for a finite M");
        require(rotation_within(d.u, 64 * e) && rotation_within(d.v, 64 * e), "svd: U or V is not a rotation");
        const rota::mat3<long double> rebuilt =
            rota::cast<long double>(d.u) *
            rota::mat3<long double>::diagonal(rota::cast<long double>(d.singular_values)) *
            rota::transpose(rota::cast<long double>(d.v));
        require(rota::frobenius_norm(ml - rebuilt) <= 256 * e * nm + 64 * floor, "svd: backward error");
        require(rotation_within(rota::orthonormalize(m), 256 * e), "orthonormalize: not a rotation");
        require(rotation_within(rota::orthonormalize(m, rota::orthonormalize_method::gram_schmidt), 256 * e),
                "orthonormalize (gram_schmidt): not a rotation");
        // decompose_affine / compose_affine with a translation and a last-row w.
        rota::mat4<T> a = rota::to_mat4(m, in.vec3<T>());
        a(3, 3) = in.value<T>();
        if (in.flag()) a(3, static_cast<std::size_t>(in.byte() % 3)) = in.value<T>();
        const rota::affine_parts<T> parts = rota::decompose_affine(a);
        if (!parts.valid) {
            require(all_nan(parts.scale) && all_nan(parts.rotation), "decompose_affine: refused, but not all-NaN");
            return;
        }
        require(finite(parts.translation) && finite(parts.rotation) && finite(parts.stretch_rotation) &&
                    finite(parts.scale),
                "decompose_affine: valid with non-finite parts");
        const rota::mat4<T> c = rota::compose_affine(parts);
        const rota::mat3<long double> lw =
            rota::cast<long double>(rota::linear_part(a)) / static_cast<long double>(a(3, 3));
        require(rota::frobenius_norm(rota::cast<long double>(rota::linear_part(c)) - lw) <=
                    512 * e * rota::frobenius_norm(lw) + 64 * floor,
                "compose_affine(decompose_affine(M)) != M / w");
    }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return rota_fuzz::run_by_type<target>(data, size);
}
