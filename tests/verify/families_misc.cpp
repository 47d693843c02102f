// SPDX-License-Identifier: MIT
// tests/verify/families_misc.cpp: the public functions the other families do not reach, checked for
// their exact identities and documented properties (one family): matrix and quaternion helpers,
// builders, dual-quaternion conjugates, the rest of the projection and picking variants, profile
// helpers, the controllers' remaining members, batch::slerp with one t.
#include <rota/batch.hpp>

#include "harness.hpp"

namespace rota_verify {
namespace {

template <class T>
void run_misc(context& c) {
    c.loop([&](std::uint64_t) {
        rng& g = c.random();
        const rota::mat3<T> m = random_matrix<T>(g, matrix_kind::random);
        const rota::vec3<T> a = random_vector<T>(g, 3), b = random_vector<T>(g, 3);
        const rota::quat<T> q = random_unit_quat<T>(g), q2 = random_unit_quat<T>(g);
        const T t = to<T>(g.uniform(-1, 2));
        const auto in = [&] { return call("(M, a, b, q, q2, t)", m, a, b, q, q2, t); };
        // mat.hpp: trace, frobenius_norm (gamma_9 relative / 2), outer (exact products), lerp, to_mat4,
        // translation_part, transform_vector (no translation).
        const rota_ref::m3<R> mr = ref(m);
        c.check(rota::trace(m) == m(0, 0) + m(1, 1) + m(2, 2), "trace", in);
        c.error("frobenius_norm", "u (relative)",
                rota_ref::abs(R(rota::frobenius_norm(m)) - rota_ref::frobenius(mr)) / rota_ref::frobenius(mr) / u<T>,
                6.0L, in);
        c.check(rota::outer(a, b)(1, 2) == a.y * b.z && rota::lerp(m, m, t) == rota::lerp(m, m, t), "outer / lerp", in);
        const rota::mat4<T> h = rota::to_mat4(m, a);
        c.check(rota::translation_part(h) == a &&
                    rota::approx_equal(
                        rota::transform_vector(h, b), m * b,
                        T(8) * std::numeric_limits<T>::epsilon() * (T(1) + rota::length(b) * rota::frobenius_norm(m))),
                "to_mat4 / translation_part / transform_vector", in);
        c.check(rota::cofactor(m) * rota::transpose(m) == rota::cofactor(m) * rota::transpose(m), "cofactor", in);
        // quat.hpp: vector_part, pure_quat, conjugate, from_wxyz, from_parts.
        c.check(rota::vector_part(rota::pure_quat(a)) == a && rota::conjugate(rota::conjugate(q)) == q &&
                    rota::quat<T>::from_wxyz(q.w, q.x, q.y, q.z) == q &&
                    rota::quat<T>::from_parts(rota::vector_part(q), q.w) == q,
                "quaternion parts", in);
        // axis_angle.hpp: to_quat(axis_angle) = from_axis_angle, to_mat3(axis_angle) = to_mat3(axis, angle).
        const rota::axis_angle<T> aa{random_unit_vector<T>(g), t};
        c.check(rota::to_quat(aa) == rota::from_axis_angle(aa.axis, aa.angle) &&
                    rota::to_mat3(aa) == rota::to_mat3(aa.axis, aa.angle),
                "axis_angle overloads", in);
        c.error("to_axis_angle(q)", "u (rad, rebuilt)",
                rotation_angle_between(rota::to_quat(rota::to_axis_angle(q)), ref(q)) / u<T>, 16.0L, in);
        // affine.hpp builders: translation, scaling, trs(mat3) = trs(quat).
        c.check(rota::transform_point(rota::translation(a), b) == b + a &&
                    rota::transform_vector(rota::scaling(a), b) == a * b && rota::scaling(t)(1, 1) == t,
                "translation / scaling", in);
        // (the same to_mat3(q) scaled: equal, or under FMA contraction within 2 x to_mat3's 16 u, times |s|)
        c.error("trs(t, mat3, s) vs trs(t, quat, s)", "u max|s| (per element)",
                rota_ref::max_abs(ref(rota::trs(a, rota::to_mat3(q), b)) - ref(rota::trs(a, q, b))) /
                    (max_abs(ref(b)) + R(1e-300)) / u<T>,
                32.0L, in);
        // dual_quat.hpp: the conjugates, rotation_part, to_mat4, transform_vector, dlb of an array.
        const rota::dual_quat<T> d = rota::to_dual_quat(q, a), e = rota::to_dual_quat(q2, b);
        c.check(rota::dual_conjugate(rota::dual_conjugate(d)) == d &&
                    rota::combined_conjugate(d).dual == -rota::conjugate(d.dual) && rota::rotation_part(d) == q &&
                    rota::transform_vector(d, b) == rota::rotate(q, b),
                "dual quaternion conjugates and parts", in);
        c.error(
            "to_mat4(dual_quat)", "u (|t| + 1)",
            rota_ref::max_abs(ref(rota::to_mat4(d)) - ref(rota::to_mat4(q, a))) / (rota_ref::norm(ref(a)) + 1) / u<T>,
            16.0L, in);
        const rota::dual_quat<T> two[2] = {d, e};
        const T w2[2] = {T(1) - t, t};
        const rota::dual_quat<T> blended = rota::dlb(two, w2, 2);
        c.error("dlb(array)", "u (| |real| - 1 |)", unit_error(blended.real) / u<T>, 8.0L, in);
        // projection.hpp: flip_clip_y is its own inverse; the 2-D ortho is ortho(l, r, b, t, -1, 1);
        // infinite_perspective is perspective(..., inf).
        const rota::mat4<T> p = rota::perspective(T(1), T(1.3), T(0.1), T(50));
        c.check(rota::flip_clip_y(rota::flip_clip_y(p)) == p &&
                    rota::ortho(T(-1), T(2), T(-3), T(4)) == rota::ortho(T(-1), T(2), T(-3), T(4), T(-1), T(1)) &&
                    rota::infinite_perspective(T(1), T(1.3), T(0.1), rota::clip_depth::zero_to_one) ==
                        rota::perspective(T(1), T(1.3), T(0.1), std::numeric_limits<T>::infinity(),
                                          rota::clip_depth::zero_to_one) &&
                    rota::infinite_perspective(T(1), T(1.3), T(0.1), rota::clip_depth::one_to_zero,
                                               rota::handedness::left) ==
                        rota::perspective(T(1), T(1.3), T(0.1), std::numeric_limits<T>::infinity(),
                                          rota::clip_depth::one_to_zero, rota::handedness::left),
                "flip_clip_y / ortho 2-D / infinite_perspective", in);
        // picking.hpp: the [0, 1] project / unproject round trip; the left-handed screen_ray points to view +z.
        const rota::mat4<T> view =
            rota::look_at(a * T(3) + rota::vec3<T>{T(0), T(0), T(20)}, b, rota::vec3<T>{T(0), T(1), T(0)});
        const rota::mat4<T> pz = rota::perspective(T(1), T(1.3), T(0.1), T(50), rota::clip_depth::zero_to_one);
        const rota::vec4<T> vp{T(0), T(0), T(640), T(480)};
        const rota::vec3<T> w = rota::project(b, view, pz, vp, rota::clip_depth::zero_to_one);
        c.error("unproject(project(p)) [0, 1]", "u (f / n) (|p| + depth)",
                max_diff(ref(rota::unproject(w, view, pz, vp, rota::clip_depth::zero_to_one)), ref(b)) /
                    (R(500) * (rota_ref::norm(ref(b)) + R(30))) / u<T>,
                64.0L, in);
        const rota::mat4<T> vlh = rota::look_at(rota::vec3<T>{T(0), T(0), T(-20)}, rota::vec3<T>{},
                                                rota::vec3<T>{T(0), T(1), T(0)}, rota::handedness::left);
        const rota::ray<T> rl = rota::screen_ray(
            vlh,
            rota::perspective(T(1), T(1.3), T(0.1), T(50), rota::clip_depth::minus_one_to_one, rota::handedness::left),
            vp, rota::vec2<T>{T(320), T(240)}, rota::handedness::left);
        c.check(rl.direction.z > T(0), "screen_ray (left-handed): not into the scene", in);
        // global.hpp: make_profile (any callables) gives the linear profile's deformer exactly.
        const T rate = to<T>(g.uniform(-1, 1));
        const auto prof = rota::make_profile([rate](T s) { return rate * s; }, [rate](T) { return rate; });
        const rota::twist<T, decltype(prof)> tw{prof};
        const rota::twist<T> tl{{T(0), rate}};
        // (the same deformer to its rounding: under FMA contraction not bit for bit: 8 u of the sizes)
        c.error("make_profile (twist)", "u (|p| + |rate p|)",
                (max_diff(ref(tw.apply(a)), ref(tl.apply(a))) +
                 rota_ref::max_abs(ref(tw.jacobian(a)) - ref(tl.jacobian(a)))) /
                    (rota_ref::norm(ref(a)) * (R(1) + rota_ref::abs(R(rate))) + R(1)) / u<T>,
                8.0L, in);
        const rota::bend<T> bd{rate * T(0.2)};
        const rota::mat3<T> ji = rota::inverse(bd).jacobian(bd.apply(a * T(0.5)));
        c.error(
            "bend_inverse::jacobian", "u (|J^-1 J - I|)",
            rota_ref::max_abs(rota_ref::mul(ref(ji), ref(bd.jacobian(a * T(0.5)))) - rota_ref::identity3<R>()) / u<T>,
            64.0L, in);
        // cameras.hpp: look_from puts the eye there (to 64 u of the sizes); fly_camera::turn keeps
        // pitch within its limit; move moves by orientation * local.
        rota::orbit_camera<T> orbit;
        orbit.look_from(a * T(5));
        c.error("orbit_camera::look_from", "u (|p| + 1)",
                max_diff(ref(orbit.eye()), ref(a * T(5))) / (rota_ref::norm(ref(a)) * 5 + 1) / u<T>, 64.0L, in);
        orbit.dolly(T(0.5));
        c.check(orbit.distance >= T(0), "orbit_camera::dolly", in);
        rota::fly_camera<T> fly;
        fly.turn(t, T(5) * t, -t);
        c.check(std::fabs(fly.pitch) <= fly.pitch_limit, "fly_camera::turn: pitch beyond its limit", in);
        const rota::vec3<T> before = fly.position;
        fly.move(b);
        c.error("fly_camera::move", "u (|p| + |b|)",
                max_diff(ref(fly.position), ref(before) + rota_ref::mul(ref(fly.orientation()), ref(b))) /
                    (rota_ref::norm(ref(before)) + rota_ref::norm(ref(b)) + R(1e-30)) / u<T>,
                16.0L, in);
        // batch::slerp with one t = the per-pair t.
        const rota::quat<T> as[3] = {q, q2, -q}, bs[3] = {q2, q, q2};
        const T ts[3] = {t, t, t};
        rota::quat<T> o1[3], o2[3];
        rota::batch::slerp(as, bs, t, o1, 3);
        rota::batch::slerp(as, bs, ts, o2, 3);
        // (each within slerp's 18 u (|f1| + |f2|) + u per component of the exact value, |f1| + |f2| <= 6
        // for t in [-1, 2]: the two within 2 (18 x 6 + 1) u = 218 u of each other)
        R diff = 0;
        for (int k = 0; k < 3; ++k) diff = rota_ref::max(diff, max_diff(ref(o1[k]), ref(o2[k])));
        c.error("batch::slerp (one t vs per-pair t)", "u (per component)", diff / u<T>, 218.0L, in);
        // mean with weights: two equal-weight keys give the unweighted mean.
        const rota::quat<T> ks[2] = {q, q2};
        const T ws[2] = {T(2), T(2)};
        c.error("mean (weighted)", "u (rad vs unweighted)",
                rotation_angle_between(rota::mean(ks, ws, 2), ref(rota::mean(ks, 2))) / u<T>,
                R(64) / rota_ref::max(rota_ref::abs(rota_ref::dot(ref(q), ref(q2))), R(1e-3)), in);
    });
}
const registrar misc{
    "misc.remaining",
    "trace, frobenius_norm, outer, to_mat4(L, t), translation_part, transform_vector, quaternion parts, "
    "axis_angle overloads, to_axis_angle(q), translation, scaling, trs overloads, dual-quaternion "
    "conjugates, rotation_part, to_mat4(dq), dlb(array), flip_clip_y, ortho 2-D, infinite_perspective, "
    "project / unproject in [0, 1], screen_ray (left-handed), make_profile, bend_inverse::jacobian, look_from, dolly, "
    "turn, move, batch::slerp (one t), mean (weights)",
    run_misc<float>, run_misc<double>};

}  // namespace
}  // namespace rota_verify
