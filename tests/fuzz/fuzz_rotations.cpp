// SPDX-License-Identifier: MIT
// libFuzzer target: conversions between rotation representations: Euler angles in every order (to and
// from matrices and quaternions), quaternion <-> matrix, rotation vectors, exp / log / pow.
#include "fuzz_common.hpp"

namespace {
using namespace rota_fuzz;

template <class T>
struct target {
    void operator()(input& in) const {
        const long double e = eps<T>;
        // Euler angles, every order.
        const rota::vec3<T> a = in.vec3<T>();
        const rota::euler_order order = static_cast<rota::euler_order>(in.byte() % 24);
        const rota::mat3<T> m = rota::to_mat3(a, order);
        const rota::quat<T> q = rota::to_quat(a, order);
        if (!rota::is_finite(a)) {
            require(all_nan(m) && all_nan(q), "to_mat3 / to_quat(angles): non-finite angles must give all-NaN");
        } else {
            require(finite(m) && finite(q), "to_mat3 / to_quat(angles): finite angles gave NaN");
            require(rotation_within(m, 64 * e), "to_mat3(angles): not a rotation");
            require(std::fabs(rota::length(q) - T(1)) <= T(64 * e), "to_quat(angles): not unit");
            for (int source = 0; source < 2; ++source) {
                const rota::euler_result<T> r = source == 0 ? rota::to_euler(m, order) : rota::to_euler(q, order);
                require(finite(r.angles), "to_euler: NaN angles for a rotation");
                const T pi = rota::pi<T>;
                require(std::fabs(r.angles.x) <= pi && std::fabs(r.angles.z) <= pi,
                        "to_euler: a0 or a2 outside [-pi, pi]");
                const rota::mat3<T> back = rota::to_mat3(r.angles, order);
                require(angle_of(back, m) <= 256 * e, "to_euler: the angles do not rebuild the rotation");
            }
        }
        // Quaternions of any value: the rotation matrix, back, rotation vectors.
        const rota::quat<T> p = in.quat<T>();
        const rota::mat3<T> pm = rota::to_mat3(p);
        if (!rota::is_finite(p)) {
            require(all_nan(pm), "to_mat3(q): non-finite q must give all-NaN");
            require(all_nan(rota::to_rotvec(p)), "to_rotvec(q): non-finite q must give all-NaN");
            return;
        }
        require(finite(pm) && rotation_within(pm, 128 * e), "to_mat3(q): not a rotation for a finite q");
        const rota::quat<T> pq = rota::to_quat(pm);
        require(finite(pq) && pq.w >= T(0), "to_quat(to_mat3(q)): not finite or not canonical");
        const rota::quat<T> n = rota::normalize(p);
        if (n != rota::detail::zero<rota::quat<T>>())
            require(rota::angle_between(rota::cast<long double>(pq), rota::cast<long double>(n)) <= 128 * e,
                    "to_quat(to_mat3(q)) is not q's rotation");
        const rota::vec3<T> r = rota::to_rotvec(p);
        require(finite(r) && rota::length(r) <= rota::pi<T> * T(1 + 64 * e),
                "to_rotvec(q): not finite or longer than pi");
        const rota::quat<T> fr = rota::from_rotvec(rota::vector_part(p));
        require(finite(fr) && std::fabs(rota::length(fr) - T(1)) <= T(64 * e),
                "from_rotvec(v): not a finite unit quaternion");
        // exp, log, pow: finite wherever the exact result is representable.
        const rota::quat<T> l = rota::log(p);
        if (p != rota::quat<T>{0, 0, 0, 0}) require(finite(l), "log(q): NaN or inf for a finite non-zero q");
        if (p.w < T(80) && p.w < std::log(std::numeric_limits<T>::max()) - T(1))
            require(finite(rota::exp(p)), "exp(q): not finite although e^w is representable");
        const T t = in.value<T>();
        if (std::isfinite(t) && n != rota::detail::zero<rota::quat<T>>()) {
            // ln |q|^t = t ln|q| with ln|q| from |q|^2 in long double (|q| rounded to T can be exactly 1
            // where t ln|q| is still huge)
            const rota::quat<long double> pl = rota::cast<long double>(p);
            const long double lt = static_cast<long double>(t) * 0.5L * std::log(rota::dot(pl, pl));
            if (lt < std::log(static_cast<long double>(std::numeric_limits<T>::max())) - 2 &&
                lt > std::log(static_cast<long double>(std::numeric_limits<T>::min())) + 2)
                require(finite(rota::pow(p, t)), "pow(q, t): not finite although |q|^t is representable");
        }
    }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return rota_fuzz::run_by_type<target>(data, size);
}
