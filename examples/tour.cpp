// SPDX-License-Identifier: MIT
// A guided tour of rota: one rotation in each of its representations, Euler angles at gimbal lock,
// interpolation, polar decomposition, a deformer and the traps rota removes. Run it with no
// arguments; it prints to stdout.
#include <cmath>
#include <iostream>
#include <rota/io.hpp>
#include <rota/rota.hpp>

namespace {
void section(const char* title) {
    std::cout << "\n== " << title << '\n';
}
}  // namespace

int main() {
    using namespace rota;
    std::cout << std::fixed;
    std::cout.precision(4);
    std::cout << "rota " << version.major << '.' << version.minor << '.' << version.patch << ": a guided tour\n";

    section("one rotation, four ways");
    const vec3d axis_n = normalize(vec3d{1, 1, 0});
    const double theta = radians(120.0);
    const quatd q = from_axis_angle(axis_n, theta);
    const mat3d r = to_mat3(q);
    std::cout << "axis-angle     axis " << axis_n << ", angle " << degrees(theta) << " deg\n"
              << "quaternion     " << q << "   {x, y, z, w}: (n sin(theta/2), cos(theta/2))\n"
              << "matrix         " << r << "   (rows; column-major in memory)\n"
              << "back from R    " << to_quat(r) << "   (Shepperd's method, w >= 0)\n"
              << "back to a-a    axis " << axis(q) << ", angle " << degrees(angle(q)) << " deg\n";

    section("applying it to v = (1, 0, 0)");
    const vec3d v{1, 0, 0};
    std::cout << "R v            " << r * v << '\n'
              << "rotate(q, v)   " << rotate(q, v) << "   (v + 2w (s x v) + 2 s x (s x v))\n"
              << "q v q*         " << vector_part(q * pure_quat(v) * conjugate(q))
              << "   (the definition, docs/lecture.md)\n";

    section("composition: q1 * q2 applies q2 first");
    const quatd about_z = from_axis_angle(vec3d{0, 0, 1}, radians(90.0));
    const quatd about_x = from_axis_angle(vec3d{1, 0, 0}, radians(90.0));
    std::cout << "(about_z * about_x) y = " << rotate(about_z * about_x, vec3d{0, 1, 0})
              << "   (x-turn takes y to z, z-turn keeps z)\n"
              << "(about_x * about_z) y = " << rotate(about_x * about_z, vec3d{0, 1, 0})
              << "   (z-turn takes y to -x, x-turn keeps -x)\n";

    section("gimbal lock (docs/lecture.md): Rx(a) Ry(pi/2) Rz(c) depends on a + c only");
    const mat3d first = to_mat3(rotation_x(0.3)) * to_mat3(rotation_y(half_pi<double>)) * to_mat3(rotation_z(0.5));
    const mat3d second = to_mat3(rotation_x(0.6)) * to_mat3(rotation_y(half_pi<double>)) * to_mat3(rotation_z(0.2));
    std::cout << "a = 0.3, c = 0.5   " << first << '\n'
              << "a = 0.6, c = 0.2   " << second << '\n'
              << "same rotation: " << (approx_equal(first, second, 1e-12) ? "yes" : "no")
              << " (one degree of freedom is lost at b = pi/2)\n";

    section("Euler angles: 24 named orders, exact at gimbal lock");
    const vec3d locked{0.3, half_pi<double>, 0.5};  // the rotation above, as intrinsic xyz angles
    const euler_result<double> back = to_euler(to_mat3(locked, euler_order::intrinsic_xyz), euler_order::intrinsic_xyz);
    std::cout << "to_euler(Rx(0.3) Ry(pi/2) Rz(0.5), intrinsic_xyz) = " << back.angles
              << (back.gimbal_lock ? "   gimbal_lock: a0 holds a + c, a2 = 0\n" : "\n") << "rebuilds the rotation: "
              << (approx_equal(to_mat3(back.angles, euler_order::intrinsic_xyz), first, 1e-15) ? "yes" : "no")
              << "; the same order is \"" << to_string(euler_order::intrinsic_xyz, euler_order_style::scipy)
              << "\" in scipy and glm::eulerAngleXYZ in GLM\n";

    section("interpolation: lerp of matrices shrinks, slerp does not");
    const quatd q_start{}, q_end = from_axis_angle(vec3d{0, 0, 1}, radians(170.0));
    const mat3d halfway_lerp = lerp(to_mat3(q_start), to_mat3(q_end), 0.5);
    const quatd halfway_slerp = slerp(q_start, q_end, 0.5);
    std::cout << "det lerp(R0, R1, 1/2) = " << determinant(halfway_lerp) << "   (a rotation has det 1)\n"
              << "slerp(q0, q1, 1/2)    = " << halfway_slerp << "   angle " << degrees(angle(halfway_slerp))
              << " deg, unit length " << length(halfway_slerp) << '\n';

    section("polar decomposition: M = sign R S");
    const mat3d m = to_mat3(q) * mat3d::diagonal({2, 1, 0.5}) * transpose(to_mat3(q_end));
    const polar_result<double> split = polar(m);
    std::cout
        << "M = R(q) diag(2, 1, 0.5) R(q1)^T gives R = R(q) R(q1)^T and S = R(q1) diag(2, 1, 0.5) R(q1)^T:\n  rotation "
        << split.rotation << "\n  stretch  " << split.stretch << "\n  |M - sign R S| = " << std::scientific
        << frobenius_norm(m - split.sign * (split.rotation * split.stretch)) << std::fixed << '\n';

    section("a deformer: Barr's twist, with the normal by the cofactor rule");
    const twist<double> turn_along_z{{0.0, radians(90.0)}};  // 90 degrees per unit of z
    const vec3d p_rest{1, 0, 1}, n_rest{0, 1, 0};            // on a bar face y = 0
    std::cout << "twist((1, 0, 1))      = " << turn_along_z.apply(p_rest) << "   (turned 90 deg at z = 1)\n"
              << "face normal (0, 1, 0) -> " << deform_normal(turn_along_z.jacobian(p_rest), n_rest)
              << "   (cof(J) n: tilted by the twist rate; turning it by 90 deg would give (-1, 0, 0))\n";

    section("rotation between two directions, even nearly opposite ones");
    const vec3d from{0, 0, 1}, to{0, 1e-9, -1};
    const quatd turn = rotation_between(from, to);
    std::cout << std::scientific << "rotation_between(z, (0, 1e-9, -1)) maps z to " << rotate(turn, from)
              << "\n  and pi - angle = " << pi<double> - angle(turn) << " rad, as it should\n"
              << std::fixed;

    section("defined results on degenerate input");
    std::cout << "normalize(vec3d{})        " << normalize(vec3d{}) << "   (no NaN)\n"
              << "normalize(quatd{0,0,0,0}) " << normalize(quatd{0, 0, 0, 0}) << "   (the identity)\n"
              << "inverse(singular) (0, 0)  " << inverse(mat3d::zero())(0, 0) << "   (all NaN, never a mix of inf)\n"
              << "rotation_between(0, v)    " << rotation_between(vec3d{}, v) << "   (the identity)\n";
    return 0;
}
