// SPDX-License-Identifier: MIT
// libFuzzer target: the global deformers (twist, taper, bend, bend_inverse) and the local ones (every
// falloff; translate, rotate, scale), with parameters and points of any value.
#include "fuzz_common.hpp"

namespace {
using namespace rota_fuzz;

template <class T>
bool moderate(T x, T limit) {
    return std::isfinite(x) && std::fabs(x) <= limit;
}
template <class T>
bool moderate(const rota::vec3<T>& v, T limit) {
    return moderate(v.x, limit) && moderate(v.y, limit) && moderate(v.z, limit);
}

template <class T>
struct target {
    void operator()(input& in) const {
        const T rate = in.value<T>(), lo = in.value<T>(), hi = in.value<T>();
        const rota::deform_axis axis = static_cast<rota::deform_axis>(in.byte() % 3),
                                toward = static_cast<rota::deform_axis>(in.byte() % 3);
        const rota::vec3<T> origin = in.vec3<T>(), p = in.vec3<T>();
        const rota::twist<T> tw{{T(0), rate}, axis, origin, lo, hi};
        const rota::taper<T> tp{{T(1), rate}, axis, origin, lo, hi};
        const rota::bend<T> bd{rate, axis, toward, origin, lo, hi};
        const rota::vec3<T> a = tw.apply(p), b = tp.apply(p), c = bd.apply(p);
        const rota::mat3<T> ja = tw.jacobian(p), jb = tp.jacobian(p), jc = bd.jacobian(p);
        const rota::vec3<T> ib = rota::inverse(bd).apply(c);
        (void)ib;
        // NaN anywhere: all-NaN (the bad-input policy, never a partial result).
        if (std::isnan(rate) || !rota::is_finite(origin) || !rota::is_finite(p))
            require(all_nan(a) && all_nan(b) && all_nan(c) && all_nan(ja.col[2]),
                    "global deformer: NaN input, not all-NaN");
        // Moderate finite input: finite results.
        // (bounds finite, or the unbounded default; a span at +-infinity has no finite profile value)
        const bool bounds = (moderate(lo, T(1e6)) && moderate(hi, T(1e6))) || (lo == -hi && std::isinf(lo));
        if (moderate(rate, T(1e3)) && moderate(origin, T(1e6)) && moderate(p, T(1e6)) && bounds) {
            require(finite(a) && finite(ja), "twist: not finite");
            require(finite(b) && finite(jb), "taper: not finite");
            require(finite(c) && finite(jc), "bend: not finite");
        }
        // Local deformers: any sigma; finite input gives a finite weight in [0, 1] and finite points.
        const T sigma = in.value<T>(), angle = in.value<T>();
        const rota::falloff shape = static_cast<rota::falloff>(in.byte() % 4);
        const rota::vec3<T> center = in.vec3<T>(), t = in.vec3<T>(), s = in.vec3<T>();
        const rota::local_translate<T> lt{center, t, sigma, shape};
        const rota::local_rotate<T> lr{center, t, angle, sigma, shape};
        const rota::local_scale<T> ls{center, s, sigma, shape};
        const T w = lt.weight(p);
        if (!std::isnan(sigma) && rota::is_finite(center) && rota::is_finite(p) && rota::is_finite(p - center)) {
            require(std::isfinite(w) && w >= T(0) && w <= T(1), "local weight: not in [0, 1]");
            if (moderate(t, T(1e6)) && moderate(p, T(1e6)) && moderate(center, T(1e6))) {
                require(finite(lt.apply(p)), "local_translate: not finite");
                if (moderate(angle, T(1e3))) require(finite(lr.apply(p)), "local_rotate: not finite");
                if (moderate(s, T(1e3))) require(finite(ls.apply(p)), "local_scale: not finite");
                if (sigma >= T(1e-6) || !(sigma > T(0)))
                    require(finite(lt.jacobian(p)), "local_translate: Jacobian not finite");
            }
        }
        const rota::local_translate<T> clamped = rota::clamp_fold_free(lt);
        if (moderate(t, std::numeric_limits<T>::max() / 4) && std::isfinite(sigma) && sigma > T(0))
            require(finite(clamped.translation), "clamp_fold_free: not finite");
    }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return rota_fuzz::run_by_type<target>(data, size);
}
