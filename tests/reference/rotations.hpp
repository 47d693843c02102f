// SPDX-License-Identifier: MIT
// tests/reference/rotations.hpp: rotations in precision R, written from the textbook formulas and
// independent of rota: elementary rotations, the 24 Euler conventions, axis-angle / Rodrigues /
// rotation vectors, quaternions (product, exp, log, pow, conversions, distances) and their
// interpolation (lerp, nlerp, slerp with and without the shortest-path flip).
//
// Conventions (rota's): active rotations of column vectors in a right-handed frame, radians;
// Rz(a) takes x toward y. Quaternions q = x i + y j + z k + w with the Hamilton product (ij = k), so
// R(q1 q2) = R(q1) R(q2). q and -q are the same rotation; canonical(q) has w >= 0.
// Euler angles (a0, a1, a2) are applied in sequence order:
//   extrinsic_abc:  R = R_c(a2) R_b(a1) R_a(a0)   (about the fixed axes, a first)
//   intrinsic_abc:  R = R_a(a0) R_b(a1) R_c(a2)   (about the moving axes, a first)
#pragma once

#include <array>
#include <cstddef>

#include "linalg.hpp"

namespace rota_ref {

// ---- elementary rotations ------------------------------------------------------------------------

// Active rotation about x by a (Murray, Li & Sastry, "A Mathematical Introduction to Robotic
// Manipulation", 1994, ch. 2): y goes toward z.
template <class R>
inline m3<R> rot_x(R a) {
    const R c = cos(a), s = sin(a);
    return from_rows<R>({R(1), R(0), R(0)}, {R(0), c, -s}, {R(0), s, c});
}
// Active rotation about y by a (Murray, Li & Sastry 1994, ch. 2): z goes toward x.
template <class R>
inline m3<R> rot_y(R a) {
    const R c = cos(a), s = sin(a);
    return from_rows<R>({c, R(0), s}, {R(0), R(1), R(0)}, {-s, R(0), c});
}
// Active rotation about z by a (Murray, Li & Sastry 1994, ch. 2): x goes toward y.
template <class R>
inline m3<R> rot_z(R a) {
    const R c = cos(a), s = sin(a);
    return from_rows<R>({c, -s, R(0)}, {s, c, R(0)}, {R(0), R(0), R(1)});
}
// The rotation about world axis i (0 = x, 1 = y, 2 = z).
template <class R>
inline m3<R> rot_axis(std::size_t i, R a) {
    return i == 0 ? rot_x(a) : (i == 1 ? rot_y(a) : rot_z(a));
}

// ---- quaternion algebra --------------------------------------------------------------------------

template <class R>
inline q4<R> identity_quat() {
    return {R(0), R(0), R(0), R(1)};
}
template <class R>
inline v3<R> vec(const q4<R>& q) {
    return {q.x, q.y, q.z};
}
template <class R>
inline q4<R> make_quat(const v3<R>& v, R w) {
    return {v.x, v.y, v.z, w};
}
template <class R>
inline q4<R> operator+(const q4<R>& a, const q4<R>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
template <class R>
inline q4<R> operator-(const q4<R>& a, const q4<R>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
template <class R>
inline q4<R> operator-(const q4<R>& a) {
    return {-a.x, -a.y, -a.z, -a.w};
}
template <class R>
inline q4<R> operator*(R s, const q4<R>& a) {
    return {s * a.x, s * a.y, s * a.z, s * a.w};
}
// Hamilton product (v1, w1)(v2, w2) = (w1 v2 + w2 v1 + v1 x v2, w1 w2 - v1.v2) (Kuipers,
// "Quaternions and Rotation Sequences", 1999, ch. 5).
template <class R>
inline q4<R> operator*(const q4<R>& a, const q4<R>& b) {
    const v3<R> va = vec(a), vb = vec(b);
    return make_quat(a.w * vb + b.w * va + cross(va, vb), a.w * b.w - dot(va, vb));
}
template <class R>
inline R dot(const q4<R>& a, const q4<R>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
template <class R>
inline q4<R> conjugate(const q4<R>& q) {
    return {-q.x, -q.y, -q.z, q.w};
}
// |q| = sqrt(x^2 + y^2 + z^2 + w^2), without overflow.
template <class R>
inline R norm(const q4<R>& q) {
    return hypot(hypot(q.x, q.y), hypot(q.z, q.w));
}
template <class R>
inline q4<R> normalize(const q4<R>& q) {
    return (R(1) / norm(q)) * q;
}
// q^-1 = q* / |q|^2 (Kuipers 1999, ch. 5).
template <class R>
inline q4<R> inverse(const q4<R>& q) {
    return (R(1) / dot(q, q)) * conjugate(q);
}
// The representative with w >= 0 of {q, -q}.
template <class R>
inline q4<R> canonical(const q4<R>& q) {
    return q.w < R(0) ? -q : q;
}
// Rotates v by q: q (v, 0) q^-1, which is q v q* for unit q (Kuipers 1999, ch. 5).
template <class R>
inline v3<R> rotate(const q4<R>& q, const v3<R>& v) {
    return vec(q * make_quat(v, R(0)) * inverse(q));
}

// The rotation matrix of q in the homogeneous form, divided by |q|^2 so any q != 0 gives a rotation
// (Shoemake, "Animating Rotation with Quaternion Curves", SIGGRAPH 1985; Kuipers 1999, ch. 5).
template <class R>
inline m3<R> to_matrix(const q4<R>& q) {
    const R x = q.x, y = q.y, z = q.z, w = q.w;
    const R n = dot(q, q);
    const R two = R(2);
    return (R(1) / n) * from_rows<R>({w * w + x * x - y * y - z * z, two * (x * y - w * z), two * (x * z + w * y)},
                                     {two * (x * y + w * z), w * w - x * x + y * y - z * z, two * (y * z - w * x)},
                                     {two * (x * z - w * y), two * (y * z + w * x), w * w - x * x - y * y + z * z});
}

// The quaternion (canonical, unit) of a rotation matrix by Shepperd's method: take the largest of
// 4w^2 = 1 + tr, 4x^2 = 1 + 2 m00 - tr, ... and the other components from sums and differences of
// off-diagonal pairs (S. W. Shepperd, "Quaternion from Rotation Matrix", J. Guidance and Control
// 1(3), 1978).
template <class R>
inline q4<R> from_matrix(const m3<R>& m) {
    const R tr = trace(m);
    const R cand[4] = {R(1) + tr, R(1) + R(2) * m(0, 0) - tr, R(1) + R(2) * m(1, 1) - tr, R(1) + R(2) * m(2, 2) - tr};
    std::size_t k = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (cand[i] > cand[k]) k = i;
    const R big = sqrt(cand[k]) / R(2);  // |the largest component|
    const R f = R(1) / (R(4) * big);
    q4<R> q{};
    if (k == 0) {
        q = {(m(2, 1) - m(1, 2)) * f, (m(0, 2) - m(2, 0)) * f, (m(1, 0) - m(0, 1)) * f, big};
    } else if (k == 1) {
        q = {big, (m(0, 1) + m(1, 0)) * f, (m(0, 2) + m(2, 0)) * f, (m(2, 1) - m(1, 2)) * f};
    } else if (k == 2) {
        q = {(m(0, 1) + m(1, 0)) * f, big, (m(1, 2) + m(2, 1)) * f, (m(0, 2) - m(2, 0)) * f};
    } else {
        q = {(m(0, 2) + m(2, 0)) * f, (m(1, 2) + m(2, 1)) * f, big, (m(1, 0) - m(0, 1)) * f};
    }
    return canonical(normalize(q));
}

// exp(v, w) = e^w (v / |v| sin|v|, cos|v|) (Dam, Koch & Lillholm,
// "Quaternions, Interpolation and Animation", DIKU TR-98/5, 1998).
template <class R>
inline q4<R> exp(const q4<R>& q) {
    const v3<R> v = vec(q);
    const R a = norm(v);
    const R e = exp(q.w);
    if (a == R(0)) return {R(0), R(0), R(0), e};
    return make_quat((e * sin(a) / a) * v, e * cos(a));
}
// log q = (v / |v| atan2(|v|, w), log|q|) (Dam, Koch & Lillholm 1998), the principal
// branch: the vector part has length in [0, pi]. A negative real q has no unique axis: x is used.
template <class R>
inline q4<R> log(const q4<R>& q) {
    const v3<R> v = vec(q);
    const R s = norm(v);
    const R lr = log(norm(q));
    if (s == R(0)) return q.w < R(0) ? q4<R>{pi<R>(), R(0), R(0), lr} : q4<R>{R(0), R(0), R(0), lr};
    return make_quat((atan2(s, q.w) / s) * v, lr);
}
// q^t = exp(t log q) (Dam, Koch & Lillholm 1998; Shoemake 1985).
template <class R>
inline q4<R> pow(const q4<R>& q, R t) {
    return exp(t * log(q));
}

// ---- axis-angle, rotation vectors ----------------------------------------------------------------

// Rodrigues' rotation formula v cos a + (n x v) sin a + n (n . v)(1 - cos a), with
// 1 - cos a = 2 sin^2(a/2) (Murray, Li & Sastry 1994, ch. 2). n is normalised first.
template <class R>
inline v3<R> rotate(const v3<R>& axis, R angle, const v3<R>& v) {
    const v3<R> n = normalize(axis);
    const R h = sin(angle / R(2));
    return cos(angle) * v + sin(angle) * cross(n, v) + (R(2) * h * h * dot(n, v)) * n;
}
// The matrix I + sin(a) K + (1 - cos a) K^2, K = [n]x (Murray, Li & Sastry 1994, ch. 2).
template <class R>
inline m3<R> axis_angle_matrix(const v3<R>& axis, R angle) {
    const m3<R> k = skew(normalize(axis));
    const R h = sin(angle / R(2));
    return identity3<R>() + sin(angle) * k + (R(2) * h * h) * mul(k, k);
}
// The unit quaternion (n sin(a/2), cos(a/2)) (Kuipers 1999, ch. 5). n is normalised first.
template <class R>
inline q4<R> axis_angle_quat(const v3<R>& axis, R angle) {
    return make_quat(sin(angle / R(2)) * normalize(axis), cos(angle / R(2)));
}
// The quaternion of the rotation about world axis i (0, 1, 2) by a.
template <class R>
inline q4<R> axis_quat(std::size_t i, R a) {
    return axis_angle_quat(basis<R>(i), a);
}
// The rotation vector r = angle * axis to a unit quaternion (the exponential map, Grassia,
// "Practical Parameterization of Rotations Using the Exponential Map", JGT 3(3), 1998).
template <class R>
inline q4<R> rotvec_quat(const v3<R>& r) {
    const R a = norm(r);
    if (a == R(0)) return identity_quat<R>();
    return make_quat((sin(a / R(2)) / a) * r, cos(a / R(2)));
}
// The rotation angle of q in [0, pi]: 2 atan2(|v|, |w|) (double-cover aware; any q != 0).
template <class R>
inline R quat_angle(const q4<R>& q) {
    return R(2) * atan2(norm(vec(q)), abs(q.w));
}
// The unit rotation axis of canonical(q) (the zero vector for the identity rotation).
template <class R>
inline v3<R> quat_axis(const q4<R>& q) {
    const q4<R> c = canonical(q);
    const R s = norm(vec(c));
    if (s == R(0)) return {R(0), R(0), R(0)};
    return vec(c) / s;
}
// The rotation vector of q: quat_angle(q) * quat_axis(q), |r| in [0, pi] (Grassia 1998).
template <class R>
inline v3<R> quat_rotvec(const q4<R>& q) {
    return quat_angle(q) * quat_axis(q);
}

// ---- distances between rotations -----------------------------------------------------------------

// The angle in [0, pi] of the rotation taking q1 to q2: the 4-D angle phi between the unit
// quaternions (after the flip that makes q1 . q2 >= 0) is 2 atan2(|u1 - u2|, |u1 + u2|), and the
// rotation angle is 2 phi (Huynh, "Metrics for 3D Rotations", J. Math. Imaging Vis. 35, 2009, Phi_3;
// the half-angle atan2 form from Kahan, "How Futile are Mindless Assessments of Roundoff", 2006).
template <class R>
inline R angle_between(const q4<R>& q1, const q4<R>& q2) {
    const q4<R> u1 = normalize(q1);
    q4<R> u2 = normalize(q2);
    if (dot(u1, u2) < R(0)) u2 = -u2;
    return R(4) * atan2(norm(u1 - u2), norm(u1 + u2));
}
// The angle in [0, pi] of A^T B: atan2(|vee(D - D^T)| / 2, (tr D - 1) / 2) (Murray, Li & Sastry 1994,
// ch. 2, with sin from the skew part so both ends of [0, pi] are well conditioned).
template <class R>
inline R angle_between(const m3<R>& a, const m3<R>& b) {
    const m3<R> d = mul(transpose(a), b);
    const v3<R> s{d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)};
    return atan2(norm(s) / R(2), (trace(d) - R(1)) / R(2));
}

// ---- interpolation -------------------------------------------------------------------------------

// (1 - t) q1 + t q2, component-wise (not unit, not shortest).
template <class R>
inline q4<R> lerp(const q4<R>& q1, const q4<R>& q2, R t) {
    return (R(1) - t) * q1 + t * q2;
}
// q2 or -q2, whichever is on q1's side (q1 . q2' >= 0) (Shoemake 1985).
template <class R>
inline q4<R> short_side(const q4<R>& q1, const q4<R>& q2) {
    return dot(q1, q2) < R(0) ? -q2 : q2;
}
// normalize((1 - t) q1 + t q2'), q2' = short_side(q1, q2), any real t (Dam, Koch & Lillholm 1998;
// Shoemake 1985's shortest-path choice).
template <class R>
inline q4<R> nlerp(const q4<R>& q1, const q4<R>& q2, R t) {
    return normalize(lerp(q1, short_side(q1, q2), t));
}
// The great-arc interpolation sin((1 - t) W) / sin W q1 + sin(t W) / sin W q2 as given, W the 4-D
// angle between q1 and q2 (Shoemake 1985), W from the half-angle atan2 form (Kahan 2006);
// W = 0 gives lerp (the limit of the weights), q2 = -q1 exactly gives NaN (no unique arc). Any real t.
template <class R>
inline q4<R> slerp_no_flip(const q4<R>& q1, const q4<R>& q2, R t) {
    const q4<R> u1 = normalize(q1), u2 = normalize(q2);
    const R chord = norm(u1 - u2), sum = norm(u1 + u2);
    if (chord == R(0)) return lerp(q1, q2, t);
    if (sum == R(0)) return {quiet_nan<R>(), quiet_nan<R>(), quiet_nan<R>(), quiet_nan<R>()};
    const R w = R(2) * atan2(chord, sum);
    const R s = sin(w);
    return (sin((R(1) - t) * w) / s) * q1 + (sin(t * w) / s) * q2;
}
// slerp on the shortest path: slerp_no_flip(q1, short_side(q1, q2), t) (Shoemake 1985).
template <class R>
inline q4<R> slerp(const q4<R>& q1, const q4<R>& q2, R t) {
    return slerp_no_flip(q1, short_side(q1, q2), t);
}
// The same curve from the group form q1 (q1^-1 q2')^t (Shoemake 1985), for cross-checks.
template <class R>
inline q4<R> slerp_pow(const q4<R>& q1, const q4<R>& q2, R t) {
    return q1 * pow(inverse(q1) * short_side(q1, q2), t);
}

// ---- Euler angles --------------------------------------------------------------------------------

// The 24 conventions, in the declaration order of rota::euler_order (numeric values 0 ... 23).
enum class order {
    extrinsic_xyz,
    extrinsic_xzy,
    extrinsic_yxz,
    extrinsic_yzx,
    extrinsic_zxy,
    extrinsic_zyx,
    extrinsic_xyx,
    extrinsic_xzx,
    extrinsic_yxy,
    extrinsic_yzy,
    extrinsic_zxz,
    extrinsic_zyz,
    intrinsic_xyz,
    intrinsic_xzy,
    intrinsic_yxz,
    intrinsic_yzx,
    intrinsic_zxy,
    intrinsic_zyx,
    intrinsic_xyx,
    intrinsic_xzx,
    intrinsic_yxy,
    intrinsic_yzy,
    intrinsic_zxz,
    intrinsic_zyz,
};

inline constexpr std::size_t order_count = 24;

// The order with numeric value i (0 ... 23), e.g. to loop over all of them or to convert from
// rota::euler_order by static_cast<int>.
inline order order_from_index(std::size_t i) {
    return static_cast<order>(i);
}
inline std::size_t index_of(order o) {
    return static_cast<std::size_t>(o);
}

// The axis sequence (a, b, c) of the order, 0 = x, 1 = y, 2 = z, in application order.
inline std::array<std::size_t, 3> axes(order o) {
    static constexpr std::size_t table[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                                 {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    const std::size_t i = index_of(o) % 12;
    return {table[i][0], table[i][1], table[i][2]};
}
inline bool is_intrinsic(order o) {
    return index_of(o) >= 12;
}
// Proper Euler (the first axis repeats: zxz, ...) rather than Tait-Bryan (xyz, ...).
inline bool is_proper_euler(order o) {
    return index_of(o) % 12 >= 6;
}
// intrinsic_abc (a0, a1, a2) is extrinsic_cba (a2, a1, a0) and vice versa.
inline order reversed(order o) {
    const std::size_t i = index_of(o);
    const std::array<std::size_t, 3> s = axes(o);
    for (std::size_t j = 0; j < 12; ++j) {
        const std::array<std::size_t, 3> t = axes(order_from_index(j));
        if (t[0] == s[2] && t[1] == s[1] && t[2] == s[0]) return order_from_index(i >= 12 ? j : j + 12);
    }
    return o;
}

// The rotation matrix of Euler angles: the explicit product of the three elementary rotations
// (Shoemake, "Euler Angle Conversion", Graphics Gems IV, 1994; Diebel, "Representing Attitude",
// 2006): extrinsic_abc R_c(a2) R_b(a1) R_a(a0), intrinsic_abc R_a(a0) R_b(a1) R_c(a2).
template <class R>
inline m3<R> euler_matrix(const v3<R>& angles, order o) {
    const std::array<std::size_t, 3> s = axes(o);
    const m3<R> ma = rot_axis(s[0], angles.x), mb = rot_axis(s[1], angles.y), mc = rot_axis(s[2], angles.z);
    return is_intrinsic(o) ? mul(mul(ma, mb), mc) : mul(mul(mc, mb), ma);
}
// The same rotation as the product of the three axis quaternions (Diebel 2006), canonical.
template <class R>
inline q4<R> euler_quat(const v3<R>& angles, order o) {
    const std::array<std::size_t, 3> s = axes(o);
    const q4<R> qa = axis_quat(s[0], angles.x), qb = axis_quat(s[1], angles.y), qc = axis_quat(s[2], angles.z);
    return canonical(is_intrinsic(o) ? qa * qb * qc : qc * qb * qa);
}

// |x - k p| minimised over integers k (p > 0).
template <class R>
inline R distance_to_multiple(R x, R p) {
    const R r = fmod(abs(x), p);
    return min(r, p - r);
}
// The distance in radians of the middle angle a1 to gimbal lock: to the nearest pi/2 + k pi for
// Tait-Bryan orders, to the nearest k pi for proper Euler orders (Diebel 2006:
// the singularities of the 1-2-3 and 3-1-3 sequences).
template <class R>
inline R lock_distance(const v3<R>& angles, order o) {
    const R p = pi<R>();
    return is_proper_euler(o) ? distance_to_multiple(angles.y, p) : distance_to_multiple(angles.y - p / R(2), p);
}
template <class R>
inline bool is_gimbal_lock(const v3<R>& angles, order o, R tolerance) {
    return lock_distance(angles, o) <= tolerance;
}
// The same distance read from a rotation matrix: for extrinsic_abc, e_c . R e_a = e_c . R_b(a1) e_a
// depends on a1 only (R_c fixes e_c, R_a fixes e_a), and is +-sin a1 (Tait-Bryan) or cos a1 (proper);
// the distance is atan2(|R e_a minus its e_c part|, |e_c . R e_a|). For intrinsic_abc, the roles of
// e_a and e_c swap. (Derived from the product form above, as in Shoemake 1994.)
template <class R>
inline R lock_distance(const m3<R>& m, order o) {
    const std::array<std::size_t, 3> s = axes(o);
    const std::size_t first = is_intrinsic(o) ? s[2] : s[0], last = is_intrinsic(o) ? s[0] : s[2];
    const v3<R> r = column(m, first);
    const R along = get(r, last);
    const R across = hypot(get(r, (last + 1) % 3), get(r, (last + 2) % 3));
    return atan2(across, abs(along));
}

}  // namespace rota_ref
