// SPDX-License-Identifier: MIT
// tests/verify/families_rotation.cpp: rota/rotation (matrix.hpp, euler.hpp, axis_angle.hpp, so3.hpp)
// against the reference (rota_ref's rotations.hpp: the 24 Euler products, Rodrigues, Shepperd,
// rotation vectors), near gimbal lock (1e-9 .. 1e-3 from it), near half-turns, at tiny angles
// (1e-12 .. 1e-3), for nearly parallel and antiparallel directions (1e-16 .. 1e-6 off).
#include "harness.hpp"

namespace rota_verify {
namespace {

// ---- matrix.hpp ----------------------------------------------------------------------------------------

template <class T>
rota::quat<T> random_rotation(rng& g, std::uint64_t i) {
    const rota::vec3<T> axis = random_unit_vector<T>(g);
    switch (i % 4) {
        case 0:
            return quat_of(axis, small_angle<T>(g, 1e-12, 1e-3));
        case 1:
            return quat_of(axis, rota_ref::pi<R>() - R(g.log_uniform(1e-12, 1e-3)));  // near a half-turn
        case 2:
            return quat_of(axis, rota_ref::pi<R>());
        default:
            return random_unit_quat<T>(g);
    }
}

template <class T>
void run_matrix(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::quat<T> q = random_rotation<T>(g, i);
        const auto in = [&] { return call("rota::to_mat3", q); };
        const rota_ref::q4<R> qr = ref(q);
        // to_mat3(q): s = 2 / |q|^2 within 3 u, each product term (y (y s)) within 5 u of its value,
        // sums of terms of total size <= 2 (12 u), and 1 - x (u): 16 u per element; R^T R - I is
        // R^T E + E^T R to first order, 2 sqrt 3 x 16 u = 56 u.
        const rota::mat3<T> m = rota::to_mat3(q);
        c.error("to_mat3(q)", "u (per element)", rota_ref::max_abs(ref(m) - rota_ref::to_matrix(qr)) / u<T>, 16.0L, in);
        c.error("to_mat3(q)", "u (|R^T R - I|)", orthogonality_error(m) / u<T>, 56.0L, in);
        c.error("to_mat3_unit(q)", "u (per element)",
                rota_ref::max_abs(ref(rota::to_mat3_unit(q)) - rota_ref::to_matrix(qr)) / u<T>, 16.0L, in);
        // Scaled quaternions (any non-zero length) give the same rotation: where |q|^2 under- or
        // overflows, q is normalised first (5 u per component, entering each product twice): 16 u +
        // 2 x 5 u, 32 u.
        const T s = to<T>(decade(g, std::is_same_v<T, float> ? -30 : -300, std::is_same_v<T, float> ? 30 : 300));
        const rota::quat<T> qs = q * s;
        const auto sin_ = [&] { return call("rota::to_mat3", qs); };
        c.finite(rota::to_mat3(qs), "to_mat3(s q)", sin_);
        c.error("to_mat3(s q)", "u (per element)",
                rota_ref::max_abs(ref(rota::to_mat3(qs)) - rota_ref::to_matrix(qr)) / u<T>, 32.0L, sin_);
        // to_quat(R): Shepperd, canonical; the rotation of R (exact R from q in R, rounded): the
        // rounded R is 0.5 u per element from a rotation; Shepperd's sums and sqrt: 8 u (rad).
        const rota::mat3<T> rr = rota_ref::to_mat3<rota::mat3<T>>(rota_ref::to_matrix(qr));
        const auto rin = [&] { return call("rota::to_quat", rr); };
        const rota::quat<T> back = rota::to_quat(rr);
        c.finite(back, "to_quat(R)", rin);
        c.check(back.w >= T(0), "to_quat(R): w < 0", rin);
        c.error("to_quat(R)", "u (rad)", rotation_angle_between(back, qr) / u<T>, 8.0L, rin);
        c.error("to_quat(R)", "u (| |q| - 1 |)", unit_error(back) / u<T>, 5.0L, rin);
        // angle_between(R1, R2): the docs' "a few epsilon, absolute": atan2 of the skew part and the
        // trace of R1^T R2 (gamma_3 per element): 16 u (rad).
        const rota::quat<T> q2 = random_rotation<T>(g, i + 1);
        const rota::mat3<T> r2 = rota_ref::to_mat3<rota::mat3<T>>(rota_ref::to_matrix(ref(q2)));
        const R exact = rota_ref::angle_between(rota_ref::to_matrix(qr), rota_ref::to_matrix(ref(q2)));
        c.error("angle_between(R1, R2)", "u (rad)", rota_ref::abs(R(rota::angle_between(rr, r2)) - exact) / u<T>, 16.0L,
                [&] { return call("rota::angle_between", rr, r2); });
        // rotation_x/y/z: (sin(a/2), 0, 0, cos(a/2)): libm's 1 ulp (2 u) per component.
        const T a = to<T>(g.uniform(-10, 10));
        const auto ain = [&] { return call("rota::rotation_x", a); };
        c.error("rotation_x/y/z", "u (per component)",
                max_diff(ref(rota::rotation_y(a)), rota_ref::axis_quat<R>(1, R(a))) / u<T>, 2.0L, ain);
        c.check(rota::rotation_x(a).y == T(0) && rota::rotation_z(a).z == rota::rotation_y(a).y,
                "rotation_x/z components", ain);
    });
}
const registrar matrix{"rotation.matrix",
                       "to_mat3(q), to_mat3_unit, to_mat3(s q) at every scale, to_quat(R), angle_between(R1, R2), "
                       "rotation_x/y/z: tiny angles, near and at half-turns",
                       run_matrix<float>, run_matrix<double>};

// ---- euler.hpp ------------------------------------------------------------------------------------------

template <class T>
rota::vec3<T> random_euler_angles(rng& g, std::uint64_t i, rota::euler_order order) {
    rota::vec3<T> a{to<T>(g.uniform(-3.14159, 3.14159)), to<T>(g.uniform(-3.14159, 3.14159)),
                    to<T>(g.uniform(-3.14159, 3.14159))};
    const bool proper = rota::is_proper_euler(order);
    switch (i % 4) {
        case 0: {  // near gimbal lock: 1e-9 .. 1e-3 from it
            const double lock = proper ? (g.coin() ? 0.0 : 3.141592653589793) : g.sign() * 1.5707963267948966;
            a.y = to<T>(lock + g.sign() * g.log_uniform(1e-9, 1e-3));
            break;
        }
        case 1:  // at the lock
            a.y = proper ? (g.coin() ? T(0) : rota::pi<T>) : to<T>(g.sign()) * rota::half_pi<T>;
            break;
        case 2:  // small angles
            a = {small_angle<T>(g, 1e-12, 1e-3), small_angle<T>(g, 1e-12, 1e-3), small_angle<T>(g, 1e-12, 1e-3)};
            break;
        default:
            break;
    }
    return a;
}

template <class T>
void run_euler(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::euler_order order = static_cast<rota::euler_order>(g.below(24));
        const rota_ref::order ro = rota_ref::order_from_index(static_cast<std::size_t>(order));
        const rota::vec3<T> a = random_euler_angles<T>(g, i, order);
        const auto in = [&] { return call("rota::to_mat3", a, order); };
        const rota_ref::v3<R> ar = ref(a);
        // to_mat3(angles, order): products of up to three sines and cosines (2 u each), two roundings
        // of products and one sum: 16 u per element.
        const rota_ref::m3<R> exact = rota_ref::euler_matrix(ar, ro);
        const rota::mat3<T> m = rota::to_mat3(a, order);
        c.error("to_mat3(angles, order)", "u (per element)", rota_ref::max_abs(ref(m) - exact) / u<T>, 16.0L, in);
        // to_quat(angles, order): the half-angle products, the same count: 16 u per component (up to
        // the sign: rota's is the product as it comes, the reference's canonical).
        const rota::quat<T> q = rota::to_quat(a, order);
        const rota_ref::q4<R> qe = rota_ref::euler_quat(ar, ro);
        const R qerr = rota_ref::min(max_diff(ref(q), qe), max_diff(ref(q), -qe));
        c.error("to_quat(angles, order)", "u (per component)", qerr / u<T>, 16.0L,
                [&] { return call("rota::to_quat", a, order); });
        // to_euler(R) and to_euler(q): the ranges; the angles rebuild the input rotation (the docs: to a
        // few ulps outside the lock tolerance, 2 x the tolerance + that inside: the rebuilt rotation's
        // 16 u, the input's own rounding (8 u), the angles' few u: 32 u, plus 16 eps at the lock);
        // gimbal_lock exactly where the distance to the lock is within the tolerance (8 eps), up to
        // the rounding of that distance (4 eps either way).
        const rota::mat3<T> r = rota_ref::to_mat3<rota::mat3<T>>(exact);
        const auto rin = [&] { return call("rota::to_euler", r, order); };
        const R lock = rota_ref::lock_distance(exact, ro);
        const R tol = R(rota::euler_lock_tolerance<T>);
        for (int source = 0; source < 2; ++source) {
            const rota::euler_result<T> e = source == 0 ? rota::to_euler(r, order) : rota::to_euler(q, order);
            const char* name = source == 0 ? "to_euler(R, order)" : "to_euler(q, order)";
            const auto ein = [&] { return source == 0 ? rin() : call("rota::to_euler", q, order); };
            c.finite(e.angles, name, ein);
            const bool proper = rota::is_proper_euler(order);
            const T pi = rota::pi<T>;
            c.check(std::fabs(e.angles.x) <= pi && std::fabs(e.angles.z) <= pi &&
                        (proper ? (e.angles.y >= T(0) && e.angles.y <= pi) : std::fabs(e.angles.y) <= rota::half_pi<T>),
                    std::string(name) + ": angles outside their ranges", ein);
            if (lock > tol + R(4) * R(eps<T>))
                c.check(!e.gimbal_lock, std::string(name) + ": gimbal_lock away from the lock", ein);
            if (lock < tol - R(4) * R(eps<T>))
                c.check(e.gimbal_lock, std::string(name) + ": no gimbal_lock at the lock", ein);
            if (e.gimbal_lock) c.check(e.angles.z == T(0), std::string(name) + ": a2 != 0 at the lock", ein);
            const R rebuilt = rota_ref::angle_between(rota_ref::euler_matrix(ref(e.angles), ro), exact);
            c.error(name, "u (rad, rebuilding the rotation)", rebuilt / u<T>, e.gimbal_lock ? R(32) + R(32) : R(32),
                    ein);
        }
        // The order helpers: reversed_order gives the same rotation with the angles reversed.
        const rota::mat3<T> rev = rota::to_mat3(rota::vec3<T>{a.z, a.y, a.x}, rota::reversed_order(order));
        c.error("reversed_order", "u (per element)", rota_ref::max_abs(ref(rev) - exact) / u<T>, 16.0L, in);
        c.check(rota::parse_euler_order(rota::to_string(order)) == order &&
                    rota::parse_euler_order(rota::to_string(order, rota::euler_order_style::scipy)) == order &&
                    rota::make_euler_order(rota::euler_axis(order, 0), rota::euler_axis(order, 1),
                                           rota::euler_axis(order, 2), rota::is_intrinsic(order)) == order,
                "to_string / parse_euler_order / make_euler_order round trip", in);
        if (rota::is_tait_bryan(order)) {
            c.check(rota::from_per_axis_angles(rota::to_per_axis_angles(a, order), order) == a,
                    "to_per_axis_angles / from_per_axis_angles round trip", in);
        }
    });
}
const registrar euler{"rotation.euler",
                      "to_mat3 / to_quat (angles, order), to_euler (R and q) for all 24 orders: near gimbal lock "
                      "(1e-9 .. 1e-3), at it, small angles; ranges, lock flag, rebuild; order names",
                      run_euler<float>, run_euler<double>};

// ---- axis_angle.hpp -------------------------------------------------------------------------------------

template <class T>
void run_axis_angle(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::vec3<T> n = random_unit_vector<T>(g);
        const T angle = i % 3 == 0   ? small_angle<T>(g, 1e-12, 1e-3)
                        : i % 3 == 1 ? to<T>(g.sign() * (3.141592653589793 - g.log_uniform(1e-12, 1e-3)))
                                     : to<T>(g.uniform(-10, 10));
        const rota::vec3<T> v = random_vector<T>(g, decade(g, -5, 5));
        const auto in = [&] { return call("(axis, angle, v)", n, angle, v); };
        const rota_ref::v3<R> nr = ref(n), vr = ref(v);
        // from_axis_angle: n sin(a/2) (libm's 2 u and the product's u), cos(a/2): 3 u per component;
        // the axis's own rounding (|n| - 1 up to 2 u) comes along.
        c.error("from_axis_angle", "u (per component)",
                max_diff(ref(rota::from_axis_angle(n, angle)), rota_ref::axis_angle_quat(nr, R(angle))) / u<T>, 5.0L,
                in);
        // to_mat3(axis, angle) and rotate(axis, angle, v): the header's 10 epsilon (20 u), per element
        // and times |v|.
        c.error("to_mat3(axis, angle)", "u (per element)",
                rota_ref::max_abs(ref(rota::to_mat3(n, angle)) - rota_ref::axis_angle_matrix(nr, R(angle))) / u<T>,
                20.0L, in);
        const R nv = rota_ref::norm(vr);
        if (nv > R(0))
            c.error("rotate(axis, angle, v)", "u |v|",
                    max_diff(ref(rota::rotate(n, angle, v)), rota_ref::rotate(nr, R(angle), vr)) / nv / u<T>, 20.0L,
                    in);
        // to_axis_angle(R): the docs' angle <= 8 eps min(theta, 1) and axis <= 8 eps (of the exact
        // rotation's axis and angle; the rounded R carries 0.5 u per element of its own, which moves
        // the axis by u / sin(theta) near pi).
        const rota_ref::m3<R> exact = rota_ref::axis_angle_matrix(nr, R(angle));
        const rota::mat3<T> r = rota_ref::to_mat3<rota::mat3<T>>(exact);
        const rota_ref::q4<R> qe = rota_ref::from_matrix(ref(r));
        const R theta = rota_ref::quat_angle(qe);
        const rota::axis_angle<T> aa = rota::to_axis_angle(r);
        const auto rin = [&] { return call("rota::to_axis_angle", r); };
        c.error("to_axis_angle(R)", "eps min(theta, 1) (angle)",
                rota_ref::abs(R(aa.angle) - theta) / (R(eps<T>) * rota_ref::min(theta, R(1))), 8.0L, rin);
        if (theta > R(1e-3) && theta < rota_ref::pi<R>() - R(1e-3)) {
            const R axis_err = max_diff(ref(aa.axis), rota_ref::quat_axis(qe));
            c.error("to_axis_angle(R)", "eps (axis)", axis_err / R(eps<T>), 8.0L, rin);
        }
    });
}
const registrar axis_angle{
    "rotation.axis_angle",
    "from_axis_angle, to_mat3(axis, angle), rotate(axis, angle, v), to_axis_angle(R): tiny angles, "
    "near half-turns",
    run_axis_angle<float>, run_axis_angle<double>};

template <class T>
void run_rotation_between(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const rota::vec3<T> u1 = random_unit_vector<T>(g) * to<T>(decade(g, -10, 10));
        rota::vec3<T> v1 = random_unit_vector<T>(g);
        const rota::vec3<T> a = rota::normalize(u1), p = rota::any_perpendicular(a);
        const double off = g.log_uniform(1e-16, 1e-6);
        if (i % 4 == 0) v1 = rota::normalize(a + p * to<T>(off));   // nearly parallel
        if (i % 4 == 1) v1 = rota::normalize(-a + p * to<T>(off));  // nearly antiparallel
        if (i % 8 == 2) v1 = -a;                                    // exactly antiparallel
        v1 = v1 * to<T>(decade(g, -10, 10));
        const auto in = [&] { return call("rota::rotation_between", u1, v1); };
        const rota::quat<T> q = rota::rotation_between(u1, v1);
        c.finite(q, "rotation_between", in);
        // The docs: maps dir(u) onto dir(v) to a few ulps, even 1e-9 rad from antiparallel: the
        // normalisations (4.5 u each), the half-angle lengths and the products: 16 u.
        const rota_ref::v3<R> ar = rota_ref::normalize(ref(u1)), br = rota_ref::normalize(ref(v1));
        c.error("rotation_between", "u (|R a - b|)", max_diff(rota_ref::rotate(ref(q), ar), br) / u<T>, 16.0L, in);
        c.error("rotation_between", "u (| |q| - 1 |)", unit_error(q) / u<T>, 8.0L, in);
        // Minimal: the angle is the angle between the directions (16 u, absolute).
        const R between = R(2) * rota_ref::atan2(rota_ref::norm(ar - br), rota_ref::norm(ar + br));
        c.error("rotation_between", "u (angle - angle(u, v))",
                rota_ref::abs(rota_ref::quat_angle(ref(q)) - between) / u<T>, 16.0L, in);
        // The four-argument form and look_rotation: u1 onto v1 (16 u), and the twist puts u2's
        // perpendicular part along v2's (where both are well defined: 1e-3 away from v1).
        const rota::vec3<T> u2 = random_unit_vector<T>(g), v2 = random_unit_vector<T>(g);
        const rota::quat<T> q4 = rota::rotation_between(u1, v1, u2, v2);
        const auto in4 = [&] { return call("rota::rotation_between", u1, v1, u2, v2); };
        c.finite(q4, "rotation_between (4 arguments)", in4);
        c.error("rotation_between (4 arguments)", "u (|R a - b|)", max_diff(rota_ref::rotate(ref(q4), ar), br) / u<T>,
                32.0L, in4);
        const rota_ref::v3<R> pu = rota_ref::cross(br, rota_ref::rotate(ref(q4), ref(u2))),
                              pv = rota_ref::cross(br, ref(v2));
        if (rota_ref::norm(pu) > R(1e-3) && rota_ref::norm(pv) > R(1e-3))
            c.error(
                "rotation_between (4 arguments)", "u / 1e-3 (secondary direction, rad)",
                rota_ref::atan2(rota_ref::norm(rota_ref::cross(pu, pv)), rota_ref::dot(pu, pv)) / (R(u<T>) / R(1e-3)),
                64.0L, in4);
        const rota::quat<T> look = rota::look_rotation(v1, v2);
        c.error("look_rotation", "u (|R (-z) - dir(forward)|)",
                max_diff(rota_ref::rotate(ref(look), {R(0), R(0), R(-1)}), br) / u<T>, 32.0L,
                [&] { return call("rota::look_rotation", v1, v2); });
        // swing_twist: swing * twist = q to gamma_4 |q|, the twist about the axis, the swing about a
        // perpendicular axis (both to 16 u of |q|).
        const rota::quat<T> qq = random_unit_quat<T>(g) * to<T>(g.uniform(0.5, 2));
        const rota::swing_twist_result<T> st = rota::swing_twist(qq, u1);
        const auto sin_ = [&] { return call("rota::swing_twist", qq, u1); };
        const R nq = rota_ref::norm(ref(qq));
        c.error("swing_twist", "u |q| (|swing twist - q|)", max_diff(ref(st.swing * st.twist), ref(qq)) / nq / u<T>,
                16.0L, sin_);
        c.error("swing_twist", "u (twist off the axis)",
                rota_ref::norm(rota_ref::cross(rota_ref::vec(ref(st.twist)), ar)) / u<T>, 16.0L, sin_);
        c.error("swing_twist", "u |q| (swing axis . axis)",
                rota_ref::abs(rota_ref::dot(rota_ref::vec(ref(st.swing)), ar)) / nq / u<T>, 16.0L, sin_);
    });
}
const registrar rotation_between{
    "rotation.between",
    "rotation_between (2 and 4 arguments), look_rotation, swing_twist: nearly parallel and "
    "antiparallel directions (1e-16 .. 1e-6 off), lengths 1e-10 .. 1e10",
    run_rotation_between<float>, run_rotation_between<double>};

// ---- so3.hpp ------------------------------------------------------------------------------------------------

// J_r(theta) = I - (1 - cos phi) / phi^2 [theta]x + (phi - sin phi) / phi^3 [theta]x^2 and its inverse
// I + 1/2 [theta]x + (1 / phi^2 - cot(phi / 2) / (2 phi)) [theta]x^2 (Sola, Deray and
// Atchuthan, "A micro Lie theory for state estimation in robotics", 2018, eqs. 143-146), in R, with
// the Taylor series below phi = 1e-3 (terms to phi^8: the dropped ones are below R's eps).
rota_ref::m3<R> right_jacobian_r(const rota_ref::v3<R>& theta, bool inverse) {
    const R phi = rota_ref::norm(theta), p2 = phi * phi;
    const rota_ref::m3<R> x = rota_ref::skew(theta), x2 = rota_ref::mul(x, x);
    R a, b;
    if (!inverse) {
        a = phi < R(1e-3) ? R(1) / 2 - p2 / 24 + p2 * p2 / 720 - p2 * p2 * p2 / 40320
                          : (R(1) - rota_ref::cos(phi)) / p2;
        b = phi < R(1e-3) ? R(1) / 6 - p2 / 120 + p2 * p2 / 5040 - p2 * p2 * p2 / 362880
                          : (phi - rota_ref::sin(phi)) / (p2 * phi);
        return rota_ref::identity3<R>() - a * x + b * x2;
    }
    // ((1 + cos phi) / sin phi = cot(phi / 2): no 0 / 0 near phi = pi)
    b = phi < R(1e-3) ? R(1) / 12 + p2 / 720 + p2 * p2 / 30240 + p2 * p2 * p2 / 1209600
                      : R(1) / p2 - rota_ref::cos(phi / 2) / (R(2) * phi * rota_ref::sin(phi / 2));
    return rota_ref::identity3<R>() + R(0.5) * x + b * x2;
}

template <class T>
void run_so3(context& c) {
    c.loop([&](std::uint64_t i) {
        rng& g = c.random();
        const R phi = i % 3 == 0 ? R(g.log_uniform(1e-12, 0.2)) : R(g.uniform(0, 6.0));
        const rota::vec3<T> theta = random_unit_vector<T>(g) * to<T>(static_cast<double>(phi));
        const auto in = [&] { return call("rota::right_jacobian", theta); };
        const rota_ref::v3<R> tr = ref(theta);
        // hat and vee: exact.
        c.check(rota::vee(rota::hat(theta)) == theta, "vee(hat(v)) != v", in);
        // hat(v) u = v x u to the products' rounding (gamma_2 |v| |u|; not bit for bit under FMA
        // contraction)
        const rota::vec3<T> w = random_unit_vector<T>(g);
        c.error(
            "hat", "u |v| |u| (hat(v) u - v x u)",
            max_diff(ref(rota::hat(theta) * w), rota_ref::cross(tr, ref(w))) / (rota_ref::norm(tr) + R(1e-300)) / u<T>,
            4.0L, in);
        // J_r, J_l and their inverses: the coefficients' rounding (relative u, the series' truncation
        // below 1e-20) on terms of size phi and phi^2, and the matrix products: 16 u of the largest
        // element. |J^-1| grows like 1 / (2 pi - phi), so the rounding of phi = |theta| (1.5 u) is
        // amplified by d ln gamma / d ln phi ~ 2 pi / (2 pi - phi): (16 + 8 pi / (2 pi - phi)) u.
        const rota_ref::m3<R> j = right_jacobian_r(tr, false), ji = right_jacobian_r(tr, true);
        c.error("right_jacobian", "u max|J|",
                rota_ref::max_abs(ref(rota::right_jacobian(theta)) - j) / rota_ref::max_abs(j) / u<T>, 16.0L, in);
        c.error(
            "left_jacobian", "u max|J|",
            rota_ref::max_abs(ref(rota::left_jacobian(theta)) - rota_ref::transpose(j)) / rota_ref::max_abs(j) / u<T>,
            16.0L, in);
        const R ibound = R(16) + R(8) * rota_ref::pi<R>() / (R(2) * rota_ref::pi<R>() - phi);
        c.error("right_jacobian_inverse", "u max|J^-1|",
                rota_ref::max_abs(ref(rota::right_jacobian_inverse(theta)) - ji) / rota_ref::max_abs(ji) / u<T>, ibound,
                in);
        c.error("left_jacobian_inverse", "u max|J^-1|",
                rota_ref::max_abs(ref(rota::left_jacobian_inverse(theta)) - rota_ref::transpose(ji)) /
                    rota_ref::max_abs(ji) / u<T>,
                ibound, in);
        // to_rotvec(R) (to_rotvec(to_quat(R)): the docs' 16 u per component relative to |r|, plus the
        // rounded R's own 0.5 u per element, which moves r by u / sin(|r|) near pi).
        const rota_ref::q4<R> qe = rota_ref::rotvec_quat(tr);
        const rota::mat3<T> r = rota_ref::to_mat3<rota::mat3<T>>(rota_ref::to_matrix(qe));
        const rota_ref::v3<R> rv = rota_ref::quat_rotvec(rota_ref::from_matrix(ref(r)));
        const R nrv = rota_ref::norm(rv);
        const rota::vec3<T> got = rota::to_rotvec(r);
        const auto rin = [&] { return call("rota::to_rotvec", r); };
        c.finite(got, "to_rotvec(R)", rin);
        if (nrv > R(0) && nrv < rota_ref::pi<R>() - R(1e-3))
            c.error("to_rotvec(R)", "u |r|",
                    rota_ref::min(max_diff(ref(got), rv), max_diff(ref(got), -rv)) / nrv / u<T>, 16.0L, rin);
    });
}
const registrar so3{"rotation.so3", "hat, vee, right/left_jacobian and their inverses (phi 1e-12 .. 6), to_rotvec(R)",
                    run_so3<float>, run_so3<double>};

}  // namespace
}  // namespace rota_verify
