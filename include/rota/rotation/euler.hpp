// SPDX-License-Identifier: MIT
// rota/rotation/euler.hpp: Euler angles in all 24 conventions (12 axis sequences x {extrinsic, intrinsic}),
// to and from matrices and quaternions, with robust extraction at and near gimbal lock.
//
// Conventions (docs/lecture.md, "Euler angles"; docs/euler.md).
// The angles (a0, a1, a2) are applied in sequence order, with the active rotations rotation_x/y/z
// of rotation.hpp (column vectors, right-handed):
//   extrinsic_xyz   R = Rz(a2) Ry(a1) Rx(a0)   about the fixed (static, world) axes: x first
//   intrinsic_xyz   R = Rx(a0) Ry(a1) Rz(a2)   about the moving (rotating, body) axes: x first
// the same as scipy's 'xyz' / 'XYZ' and Shoemake's static / rotating frames. intrinsic_abc with
// (a0, a1, a2) is the same rotation as extrinsic_cba with (a2, a1, a0) (see reversed_order()).
// Tait-Bryan orders have three different axes (xyz, ...), proper Euler orders repeat the first
// (zxz, ...). The lecture's "three consecutive rotations along fixed axis (x, y, z)" is
// extrinsic_xyz; its gimbal-lock example R_x(a) R_y(pi/2) R_z(c) is intrinsic_xyz.
//
// Extraction (to_euler) returns angles in these ranges, the same as scipy's:
//   a0, a2 in [-pi, pi];  a1 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
// Gimbal lock is a1 = +-pi/2 (Tait-Bryan) or a1 in {0, pi} (proper Euler): then only a0 + a2 or
// a0 - a2 is defined. to_euler reports gimbal_lock = true when a1 is within the lock tolerance
// (default euler_lock_tolerance<T> = 8 epsilon, in radians) of a lock value; it then sets a2 = 0 and
// puts the free angle in a0. Outside the tolerance no angle is forced, and the angles rebuild the
// rotation to a few ulps however close to the lock; inside, forcing a2 = 0 moves the rebuilt
// rotation by at most 2 x the distance to the lock, i.e. 16 epsilon. Why 8 epsilon: a matrix or
// quaternion exactly at the lock, once rounded and passed through a few products or conversions,
// carries errors of a few epsilon in the entries that measure the distance to the lock (measured:
// <= 3.1 epsilon for matrices and quaternions built from angles, from products of elementary
// rotations and through quaternion <-> matrix conversions), so 8 epsilon flags every numerically
// locked input, while a0 and a2 are individually determined only to ~epsilon / distance: below
// 8 epsilon they carry no information of their own. A larger tolerance (the three-argument
// to_euler) trades rebuild accuracy (2 x tolerance) for a coarser lock flag, like scipy's 1e-7.
//
// Algorithms, derived in rota's notation (docs/euler.md):
//   to_mat3 / to_quat: closed forms of R_i(alpha) R_j(beta) R_k(gamma) from the half or full angles.
//   to_euler(mat3): atan2 of entries (Shoemake, "Euler Angle Conversion", Graphics Gems IV), the
//     second free angle from the matrix with the first one undone (M. Day, "Extracting Euler Angles
//     from a Rotation Matrix", Insomniac Games, 2014), so the angles rebuild R accurately at every
//     distance from the lock.
//   to_euler(quat): directly from the quaternion with atan2 only, never acos/asin of a clamped value
//     (Bernardes & Viollet, "Quaternion to Euler angles conversion: a direct, general and
//     computationally efficient method", PLoS ONE 17(11), 2022).
// Every order reduces to two canonical products, Rx Ry Rz and Rx Ry Rx, by relabelling the axes:
// an odd permutation (i, j, k) of (x, y, z) is turned right-handed by using (e_i, e_j, -e_k).
//
// Degenerate input: non-finite angles give an all-NaN matrix or quaternion; a non-finite matrix or
// quaternion gives NaN angles with gimbal_lock = false; the zero quaternion is the identity (as in
// to_mat3(q)). The matrix must be a rotation (a uniform positive scale is harmless, every formula is
// a ratio); for any other matrix take the rotation of polar() first. Order names parse and format
// for import / export (parse_euler_order, to_string). The lecture's angle-wise interpolation of
// Euler angles is lerp(a, b, t) of the angle vectors (core/vec.hpp): a rotation, but not the
// shortest path (slerp of to_quat(a, order), to_quat(b, order) is).
#pragma once

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/scalar.hpp"
#include "../core/vec.hpp"

namespace rota {

/// The 24 conventions. The numeric values are the declaration order (0 ... 23) and stay stable.
enum class euler_order {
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

/// The result of to_euler: the angles (a0, a1, a2) in the ranges above, and whether the rotation is
/// at gimbal lock (then a2 = 0 and a0 holds the free angle).
template <class T>
struct euler_result {
    vec3<T> angles{};         ///< (a0, a1, a2) in radians, the angles about the order's first, second and third axis
    bool gimbal_lock{false};  ///< true when a1 is within the lock tolerance of a lock value (then a2 = 0)
};

/// The default gimbal-lock tolerance of to_euler, in radians of a1 from the lock (see the header
/// comment for the choice).
template <class T>
inline constexpr T euler_lock_tolerance = T(8) * epsilon<T>;

// ---- the order as data ---------------------------------------------------------------------------

namespace detail {
ROTA_FUNC constexpr bool is_valid(euler_order order) noexcept {
    return static_cast<int>(order) >= 0 && static_cast<int>(order) < 24;
}
/// 0 ... 23. A value outside the 24 (only a cast makes one) is a precondition violation: to_string
/// gives "", the conversions assert and, with assertions off, act as extrinsic_xyz (never UB).
ROTA_FUNC constexpr int euler_index(euler_order order) noexcept {
    return is_valid(order) ? static_cast<int>(order) : 0;
}
/// The two axes other than `axis`, in increasing order.
ROTA_FUNC constexpr int euler_other_axis(int axis, int which) noexcept {
    return which == 0 ? (axis == 0 ? 1 : 0) : (axis == 2 ? 1 : 2);
}
}  // namespace detail

/// True for the intrinsic (rotating, body-axes) orders, false for the extrinsic (static) ones.
[[nodiscard]] ROTA_FUNC constexpr bool is_intrinsic(euler_order order) noexcept {
    return detail::euler_index(order) >= 12;
}
/// True for the proper Euler orders (first axis repeated: xyx, ..., zyz).
[[nodiscard]] ROTA_FUNC constexpr bool is_proper_euler(euler_order order) noexcept {
    return detail::euler_index(order) % 12 >= 6;
}
/// True for the Tait-Bryan orders (three different axes: xyz, ..., zyx).
[[nodiscard]] ROTA_FUNC constexpr bool is_tait_bryan(euler_order order) noexcept {
    return !is_proper_euler(order);
}

/// The axis (0 = x, 1 = y, 2 = z) of the rotation applied n-th (n = 0, 1, 2) by `order`, i.e. the
/// letters of its name: euler_axis(intrinsic_zyx, 0) = 2. n outside 0..2 gives -1.
[[nodiscard]] ROTA_FUNC constexpr int euler_axis(euler_order order, int n) noexcept {
    const int sequence = detail::euler_index(order) % 12;
    const int first = (sequence % 6) / 2;
    const int second = detail::euler_other_axis(first, sequence % 2);
    switch (n) {
        case 0:
            return first;
        case 1:
            return second;
        case 2:
            return sequence >= 6 ? first : 3 - first - second;
        default:
            return -1;
    }
}

namespace detail {
/// The order of a valid axis sequence (each axis in 0..2, no two equal neighbours).
ROTA_FUNC constexpr euler_order euler_order_of(int axis0, int axis1, int axis2, bool intrinsic) noexcept {
    const int sequence = 2 * axis0 + (axis1 == euler_other_axis(axis0, 0) ? 0 : 1) + (axis0 == axis2 ? 6 : 0);
    return static_cast<euler_order>(sequence + (intrinsic ? 12 : 0));
}
}  // namespace detail

/// The order with axis sequence (axis0, axis1, axis2) (0 = x, 1 = y, 2 = z) and the given frame, or
/// nullopt when the sequence is not one of the 12 (an axis outside 0..2, or two equal neighbours).
/// Eigen's m.eulerAngles(a0, a1, a2) is make_euler_order(a0, a1, a2, true).
/// Host code only under CUDA and HIP (std::optional has no device code; docs/cuda.md).
[[nodiscard]] constexpr std::optional<euler_order> make_euler_order(int axis0, int axis1, int axis2,
                                                                    bool intrinsic) noexcept {
    const auto valid = [](int a) { return a >= 0 && a <= 2; };
    if (!valid(axis0) || !valid(axis1) || !valid(axis2) || axis0 == axis1 || axis1 == axis2) return std::nullopt;
    return detail::euler_order_of(axis0, axis1, axis2, intrinsic);
}

/// The order of the other frame with the reversed sequence: to_mat3({a0, a1, a2}, order) equals
/// to_mat3({a2, a1, a0}, reversed_order(order)) (intrinsic_xyz <-> extrinsic_zyx). The two give
/// different angles at gimbal lock, where each puts the free angle in its own a0.
[[nodiscard]] ROTA_FUNC constexpr euler_order reversed_order(euler_order order) noexcept {
    return detail::euler_order_of(euler_axis(order, 2), euler_axis(order, 1), euler_axis(order, 0),
                                  !is_intrinsic(order));
}

// ---- names for import / export ----------------------------------------------------------------------

/// How an order is spelled.
///   named      "extrinsic_xyz", "intrinsic_zyz": the enumerator names (all 24).
///   scipy      "xyz" extrinsic, "XYZ" intrinsic: scipy's Rotation.from_euler / as_euler (all 24).
///   shoemake   "sxyz" static = extrinsic, "rxyz" rotating = intrinsic: the names of Gohlke's
///              transformations.py after Shoemake's EulOrdXYZs / EulOrdXYZr (all 24). Read by name:
///              rotating xyz is Rx(a0) Ry(a1) Rz(a2), although Shoemake's C code builds
///              EulOrdXYZr from the bits of static zyx (do not port the bit pattern).
///   threejs    "XYZ" ... "ZYX": THREE.Euler's order, intrinsic Tait-Bryan only (6 orders).
///   blender    "XYZ" ... "ZYX": Blender's rotation_mode, EXTRINSIC Tait-Bryan only (6 orders):
///              Blender's XYZ Euler is R = Rz Ry Rx, rota's extrinsic_xyz.
/// threejs and blender store one angle per axis, not per position: see to_per_axis_angles.
enum class euler_order_style { named, scipy, shoemake, threejs, blender };

namespace detail {
constexpr std::string_view euler_name_in(euler_order order, euler_order_style style) noexcept {
    constexpr std::string_view named[24] = {
        "extrinsic_xyz", "extrinsic_xzy", "extrinsic_yxz", "extrinsic_yzx", "extrinsic_zxy", "extrinsic_zyx",
        "extrinsic_xyx", "extrinsic_xzx", "extrinsic_yxy", "extrinsic_yzy", "extrinsic_zxz", "extrinsic_zyz",
        "intrinsic_xyz", "intrinsic_xzy", "intrinsic_yxz", "intrinsic_yzx", "intrinsic_zxy", "intrinsic_zyx",
        "intrinsic_xyx", "intrinsic_xzx", "intrinsic_yxy", "intrinsic_yzy", "intrinsic_zxz", "intrinsic_zyz"};
    constexpr std::string_view scipy[24] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx",
                                            "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",
                                            "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
    constexpr std::string_view shoemake[24] = {"sxyz", "sxzy", "syxz", "syzx", "szxy", "szyx", "sxyx", "sxzx",
                                               "syxy", "syzy", "szxz", "szyz", "rxyz", "rxzy", "ryxz", "ryzx",
                                               "rzxy", "rzyx", "rxyx", "rxzx", "ryxy", "ryzy", "rzxz", "rzyz"};
    if (!is_valid(order)) return {};
    const int index = euler_index(order);
    switch (style) {
        case euler_order_style::named:
            return named[index];
        case euler_order_style::scipy:
            return scipy[index];
        case euler_order_style::shoemake:
            return shoemake[index];
        case euler_order_style::threejs:
            return is_intrinsic(order) && is_tait_bryan(order) ? scipy[index] : std::string_view{};
        case euler_order_style::blender:
            return !is_intrinsic(order) && is_tait_bryan(order) ? scipy[index + 12] : std::string_view{};
    }
    return {};
}
}  // namespace detail

/// The name of `order` in `style`, e.g. to_string(euler_order::intrinsic_zyx, euler_order_style::scipy)
/// = "ZYX". An order the style cannot express (a proper Euler or extrinsic order for threejs, ...)
/// gives the empty string. The view points to static storage. Host code only under CUDA and HIP
/// (std::string_view has no device code; docs/cuda.md), as the two parse_euler_order.
[[nodiscard]] constexpr std::string_view to_string(euler_order order,
                                                   euler_order_style style = euler_order_style::named) noexcept {
    return detail::euler_name_in(order, style);
}

/// The order named `name` in `style` (case-sensitive, exact), or nullopt for any other string.
[[nodiscard]] constexpr std::optional<euler_order> parse_euler_order(std::string_view name,
                                                                     euler_order_style style) noexcept {
    for (int i = 0; i < 24; ++i) {
        const std::string_view candidate = detail::euler_name_in(static_cast<euler_order>(i), style);
        if (!candidate.empty() && candidate == name) return static_cast<euler_order>(i);
    }
    return std::nullopt;
}

/// The order named `name` in the named, scipy or shoemake style ("intrinsic_xyz", "XYZ", "rxyz" all
/// give intrinsic_xyz; "xyz" and "sxyz" give extrinsic_xyz), or nullopt. An uppercase name is
/// intrinsic, as in scipy and three.js; a Blender rotation_mode ("XYZ", extrinsic) needs
/// parse_euler_order(name, euler_order_style::blender).
[[nodiscard]] constexpr std::optional<euler_order> parse_euler_order(std::string_view name) noexcept {
    for (const euler_order_style style :
         {euler_order_style::named, euler_order_style::scipy, euler_order_style::shoemake}) {
        if (const std::optional<euler_order> order = parse_euler_order(name, style)) return order;
    }
    return std::nullopt;
}

// ---- per-axis storage (three.js, Blender, Unity) ------------------------------------------------------

/// The angles of a Tait-Bryan order regrouped by axis: (angle about x, about y, about z), the way
/// THREE.Euler(x, y, z, order), Blender's Euler and Unity's Quaternion.Euler(x, y, z) store them.
/// For intrinsic_zyx, angles (a0, a1, a2) about (z, y, x) become (a2, a1, a0). A proper Euler order
/// has two angles about one axis and none about another: the result is all NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> to_per_axis_angles(const vec3<T>& angles, euler_order order) noexcept {
    if (is_proper_euler(order)) return detail::all_nan<vec3<T>>();
    vec3<T> per_axis{};
    for (int n = 0; n < 3; ++n)
        per_axis[static_cast<std::size_t>(euler_axis(order, n))] = angles[static_cast<std::size_t>(n)];
    return per_axis;
}

/// The inverse of to_per_axis_angles: the sequence angles (a0, a1, a2) of `order` from angles stored
/// per axis. THREE.Euler(x, y, z, 'ZYX') is to_mat3(from_per_axis_angles({x, y, z}, intrinsic_zyx),
/// intrinsic_zyx). A proper Euler order gives all NaN.
template <class T>
[[nodiscard]] ROTA_FUNC constexpr vec3<T> from_per_axis_angles(const vec3<T>& per_axis, euler_order order) noexcept {
    if (is_proper_euler(order)) return detail::all_nan<vec3<T>>();
    vec3<T> angles{};
    for (int n = 0; n < 3; ++n)
        angles[static_cast<std::size_t>(n)] = per_axis[static_cast<std::size_t>(euler_axis(order, n))];
    return angles;
}

// ---- conversions ------------------------------------------------------------------------------------------

namespace detail {
/// An order as the product R = R_i(alpha) R_j(beta) R_k(gamma) (leftmost factor first; k = i for
/// proper Euler orders), in the right-handed frame (e_i, e_j, s e_k) with s = -1 when (i, j, k) is
/// an odd permutation. In that frame R_i, R_j keep their angles and R_k(gamma) becomes R_z(s gamma),
/// so every order is one of the canonical products Rx Ry Rz and Rx Ry Rx.
struct euler_frame {
    int axis[3];     // i, j, and the third axis k' = 3 - i - j (also for proper orders)
    bool odd;        // s = -1
    bool proper;     // R_i R_j R_i
    bool intrinsic;  // (alpha, beta, gamma) = (a0, a1, a2); extrinsic: (a2, a1, a0)
};

ROTA_FUNC constexpr euler_frame euler_frame_of(euler_order order) noexcept {
    ROTA_ASSERT(is_valid(order), "rota: euler_order value outside the 24 orders");
    const bool intrinsic = is_intrinsic(order);
    const int i = euler_axis(order, intrinsic ? 0 : 2), j = euler_axis(order, 1);
    return {{i, j, 3 - i - j}, j != (i + 1) % 3, is_proper_euler(order), intrinsic};
}

/// Whether s_r s_c = -1, the sign between entry (r, c) in the canonical frame and m(axis_r, axis_c).
ROTA_FUNC constexpr bool euler_sign(const euler_frame& f, int r, int c) noexcept {
    return f.odd && ((r == 2) != (c == 2));
}

/// Entry (r, c) of the rotation in the canonical frame: s_r s_c m(axis_r, axis_c).
template <class T>
ROTA_FUNC constexpr T canonical_entry(const mat3<T>& m, const euler_frame& f, int r, int c) noexcept {
    const T v = m(static_cast<std::size_t>(f.axis[r]), static_cast<std::size_t>(f.axis[c]));
    return euler_sign(f, r, c) ? -v : v;
}

template <class T>
ROTA_FUNC T wrap_pi(T a) noexcept {
    // a in [-2 pi, 2 pi] (a sum of two atan2 values); subtracting 2 pi from a in (pi, 2 pi] is exact
    // (Sterbenz), so the result is in [-pi, pi] with no new rounding.
    if (a > pi<T>) return a - two_pi<T>;
    if (a < -pi<T>) return a + two_pi<T>;
    return a;
}

template <class T>
ROTA_FUNC euler_result<T> euler_nan() noexcept {
    return {all_nan<vec3<T>>(), false};
}

/// (a0, a1, a2) -> (alpha, beta, gamma) of the product form, times `scale` (batch to_quat: 1/2,
/// the half angles); a Tait-Bryan gamma becomes s gamma (R_k(gamma) = R_z(s gamma) in the frame; a
/// proper order's last factor is R_i, unchanged). Over a scalar or a register of lanes.
template <class S>
ROTA_KERNEL void euler_to_product(const euler_frame& f, const S& a0, const S& a1, const S& a2, const S& scale, S& alpha,
                                  S& beta, S& gamma) noexcept {
    alpha = (f.intrinsic ? a0 : a2) * scale, beta = a1 * scale;
    gamma = (f.intrinsic ? a2 : a0) * (f.odd && !f.proper ? -scale : scale);
}

/// q_i(alpha) q_j(beta) q_k(gamma) from the half angles' cosines and sines: w and the components v
/// along (e_i, e_j, e_k). Over a scalar or a register of lanes (batch to_quat).
template <class S>
ROTA_KERNEL void euler_product_quat(const euler_frame& f, const S& ca, const S& sa, const S& cb, const S& sb,
                                    const S& cc, const S& sc, S (&v)[3], S& w) noexcept {
    if (f.proper) {
        // (ca + sa i)(cb + sb j)(cc + sc i) = cb cos((a+g)/2) + cb sin((a+g)/2) i
        //                                   + sb cos((a-g)/2) j + sb sin((a-g)/2) k.
        w = cb * (ca * cc - sa * sc);
        v[0] = cb * (ca * sc + sa * cc);
        v[1] = sb * (ca * cc + sa * sc);
        v[2] = sb * (sa * cc - ca * sc);
    } else {
        // (ca + sa i)(cb + sb j)(cc + sc k).
        w = ca * cb * cc - sa * sb * sc;
        v[0] = sa * cb * cc + ca * sb * sc;
        v[1] = ca * sb * cc - sa * cb * sc;
        v[2] = ca * cb * sc + sa * sb * cc;
    }
    if (f.odd) v[2] = -v[2];  // the component along e_k = -(the one along s e_k)
}

/// The frame of `order` and the angles (alpha, beta, gamma) of its product form (euler_to_product),
/// for to_mat3 and to_quat. Always inline: as a call, g++ -march=x86-64-v3 fused other products of
/// to_mat3 into FMAs (other last bits). Their sines and cosines stay in each function for the same
/// reason.
template <class T>
struct euler_product {
    euler_frame f;
    T alpha, beta, gamma;
};
template <class T>
ROTA_KERNEL euler_product<T> euler_product_of(const vec3<T>& angles, euler_order order) noexcept {
    euler_product<T> p{euler_frame_of(order), T(0), T(0), T(0)};
    euler_to_product(p.f, angles.x, angles.y, angles.z, T(1), p.alpha, p.beta, p.gamma);
    return p;
}

/// (alpha, beta, gamma) of the product form -> (a0, a1, a2).
template <class T>
ROTA_FUNC euler_result<T> euler_from_product(const euler_frame& f, T alpha, T beta, T gamma, bool lock) noexcept {
    // At the lock the angle that is a2 is exactly +0 (never -0 from a sign flip).
    if (lock) (f.intrinsic ? gamma : alpha) = T(0);
    return f.intrinsic ? euler_result<T>{{alpha, beta, gamma}, lock} : euler_result<T>{{gamma, beta, alpha}, lock};
}
}  // namespace detail

/// The rotation matrix of Euler angles (a0, a1, a2) in `order`: the product of the three elementary
/// rotations (see the header comment), in closed form. Any non-finite angle gives an all-NaN matrix.
template <class T>
[[nodiscard]] ROTA_FUNC mat3<T> to_mat3(const vec3<T>& angles, euler_order order) noexcept {
    if (!is_finite(angles)) return detail::all_nan<mat3<T>>();
    const auto [f, alpha, beta, gamma] = detail::euler_product_of(angles, order);
    const T ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
    const T cc = std::cos(gamma), sc = std::sin(gamma);
    mat3<T> n;
    if (f.proper) {
        // Rx(alpha) Ry(beta) Rx(gamma), multiplied out.
        n = mat3<T>::from_rows({cb, sb * sc, sb * cc},                                      //
                               {sa * sb, ca * cc - sa * cb * sc, -ca * sc - sa * cb * cc},  //
                               {-ca * sb, sa * cc + ca * cb * sc, ca * cb * cc - sa * sc});
    } else {
        // Rx(alpha) Ry(beta) Rz(gamma), multiplied out.
        n = mat3<T>::from_rows({cb * cc, -cb * sc, sb},                                     //
                               {ca * sc + sa * sb * cc, ca * cc - sa * sb * sc, -sa * cb},  //
                               {sa * sc - ca * sb * cc, sa * cc + ca * sb * sc, ca * cb});
    }
    mat3<T> m;  // m(axis_r, axis_c) = s_r s_c n(r, c)
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(static_cast<std::size_t>(f.axis[r]), static_cast<std::size_t>(f.axis[c])) =
                detail::euler_sign(f, r, c) ? -n(static_cast<std::size_t>(r), static_cast<std::size_t>(c))
                                            : n(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
    return m;
}

/// The unit quaternion of Euler angles (a0, a1, a2) in `order`: q_i(alpha) q_j(beta) q_k(gamma) in
/// closed form from the half angles, not through the matrix. It is that product as it comes (w may
/// be negative; canonical() gives w >= 0), so it equals the product of from_axis_angle quaternions
/// of the three elementary rotations. Any non-finite angle gives an all-NaN quaternion.
template <class T>
[[nodiscard]] ROTA_FUNC quat<T> to_quat(const vec3<T>& angles, euler_order order) noexcept {
    if (!is_finite(angles)) return detail::all_nan<quat<T>>();
    const auto [f, alpha, beta, gamma] = detail::euler_product_of(angles, order);
    const T ca = std::cos(alpha / 2), sa = std::sin(alpha / 2), cb = std::cos(beta / 2), sb = std::sin(beta / 2);
    const T cc = std::cos(gamma / 2), sc = std::sin(gamma / 2);
    T v[3], w;
    detail::euler_product_quat(f, ca, sa, cb, sb, cc, sc, v, w);
    quat<T> q;
    q.w = w;
    for (int n = 0; n < 3; ++n) {
        T& component = f.axis[n] == 0 ? q.x : (f.axis[n] == 1 ? q.y : q.z);
        component = v[n];
    }
    return q;
}

/// The Euler angles of the rotation matrix `r` in `order`, in the ranges of the header comment,
/// with gimbal_lock set when a1 is within `lock_tolerance` radians of a lock value (then a2 = 0).
/// Tolerance 0 flags only an exact lock. r must be a rotation (a uniform positive scale does not
/// matter). A non-finite entry gives NaN angles and gimbal_lock = false.
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const mat3<T>& r, euler_order order, T lock_tolerance) noexcept {
    ROTA_ASSERT(detail::scaled_rotation_or_not_finite(r), "rota::to_euler(R): R is not a rotation");
    if (!is_finite(r)) return detail::euler_nan<T>();
    const detail::euler_frame f = detail::euler_frame_of(order);
    const auto n = [&](int row, int col) { return detail::canonical_entry(r, f, row, col); };
    T alpha, beta, gamma;
    bool lock;
    if (f.proper) {
        // N = Rx(alpha) Ry(beta) Rx(gamma): N00 = cos beta, (N01, N02) = sin beta (sin gamma, cos gamma),
        // (N10, N20) = sin beta (sin alpha, -cos alpha).
        const T sb = std::sqrt(n(0, 1) * n(0, 1) + n(0, 2) * n(0, 2)), cb = n(0, 0);
        beta = std::atan2(sb, cb);
        lock = sb <= lock_tolerance * std::abs(cb);  // tan(distance to the lock) <= tolerance
        if (!lock) {
            alpha = std::atan2(n(1, 0), -n(2, 0));
            // Rx(-alpha) N = Ry(beta) Rx(gamma), whose row 1 is (0, cos gamma, -sin gamma) (Day).
            const T ca = std::cos(alpha), sa = std::sin(alpha);
            gamma = std::atan2(-(ca * n(1, 2) + sa * n(2, 2)), ca * n(1, 1) + sa * n(2, 1));
        } else if (f.intrinsic) {
            alpha = std::atan2(n(2, 1), n(1, 1));  // N = Rx(alpha) Ry(beta): column 1 = (0, cos alpha, sin alpha)
            gamma = T(0);
        } else {
            alpha = T(0);
            gamma = std::atan2(-n(1, 2), n(1, 1));  // N = Ry(beta) Rx(gamma): row 1 = (0, cos gamma, -sin gamma)
        }
    } else {
        // N = Rx(alpha) Ry(beta) Rz(gamma): N02 = sin beta, (N00, N01) = cos beta (cos gamma, -sin gamma),
        // (N12, N22) = cos beta (-sin alpha, cos alpha).
        const T cb = std::sqrt(n(0, 0) * n(0, 0) + n(0, 1) * n(0, 1)), sb = n(0, 2);
        beta = std::atan2(sb, cb);
        lock = cb <= lock_tolerance * std::abs(sb);
        if (!lock) {
            alpha = std::atan2(-n(1, 2), n(2, 2));
            // Rx(-alpha) N = Ry(beta) Rz(gamma), whose row 1 is (sin gamma, cos gamma, 0) (Day).
            const T ca = std::cos(alpha), sa = std::sin(alpha);
            gamma = std::atan2(ca * n(1, 0) + sa * n(2, 0), ca * n(1, 1) + sa * n(2, 1));
        } else if (f.intrinsic) {
            alpha = std::atan2(n(2, 1), n(1, 1));  // N = Rx(alpha) Ry(beta): column 1 = (0, cos alpha, sin alpha)
            gamma = T(0);
        } else {
            alpha = T(0);
            gamma = std::atan2(n(1, 0), n(1, 1));  // N = Ry(beta) Rz(gamma): row 1 = (sin gamma, cos gamma, 0)
        }
        if (f.odd) gamma = T(0) - gamma;  // (0 - x rather than -x: no -0 for x = 0)
    }
    return detail::euler_from_product(f, alpha, beta, gamma, lock);
}

/// to_euler(r, order, euler_lock_tolerance<T>).
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const mat3<T>& r, euler_order order) noexcept {
    return to_euler(r, order, euler_lock_tolerance<T>);
}

/// The Euler angles of the rotation of q in `order`, computed from q directly with atan2 only
/// (Bernardes & Viollet 2022), in the ranges of the header comment, with gimbal_lock set when a1 is
/// within `lock_tolerance` radians of a lock value (then a2 = 0). q need not be unit (every formula
/// is a ratio); q and -q give the same angles; the zero quaternion gives the identity's angles; a
/// non-finite component gives NaN angles and gimbal_lock = false.
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const quat<T>& q_in, euler_order order, T lock_tolerance) noexcept {
    quat<T> q = q_in;
    const T n2 = dot(q, q);
    // Rescale when |q|^2 is so small or large that the squares below could underflow or overflow.
    if (!(n2 >= detail::min_normal<T> / epsilon<T> && n2 <= detail::max_finite<T> / 16)) {
        if (!is_finite(q)) return detail::euler_nan<T>();
        q = normalize(q);                                           // tiny or huge: rescaled
        if (q == detail::zero<quat<T>>()) q = quat<T>::identity();  // zero: the identity, as in to_mat3(q)
    }
    const detail::euler_frame f = detail::euler_frame_of(order);
    const T component[3] = {q.x, q.y, q.z};
    // The components in the canonical frame (e_i, e_j, s e_k).
    T w = q.w, x = component[f.axis[0]], y = component[f.axis[1]], z = component[f.axis[2]];
    if (f.odd) z = -z;
    if (!f.proper) {
        // Rx(a) Ry(b) Rz(g) Ry(pi/2) = Rx(a) Ry(b + pi/2) Rx(-g), because Ry(pi/2) takes -z to x: so
        // q (1 + j) (the quarter turn about y, unnormalised) has the proper-Euler angles
        // (a, b + pi/2, -g).
        const T w2 = w - y, x2 = x - z, y2 = y + w, z2 = z + x;
        w = w2, x = x2, y = y2, z = z2;
    }
    // Rx(a) Ry(b) Rx(g) = cos(b/2) (cos((a+g)/2) + sin((a+g)/2) i) + sin(b/2) (cos((a-g)/2) j + sin((a-g)/2) k).
    const T na = std::sqrt(w * w + x * x), nb = std::sqrt(y * y + z * z);
    T beta = T(2) * std::atan2(nb, na);
    // sin(distance to the lock) = sin(beta) = 2 na nb / (na^2 + nb^2) <= tolerance.
    const bool lock = T(2) * na * nb <= lock_tolerance * (na * na + nb * nb);
    const T half_sum = std::atan2(x, w), half_difference = std::atan2(z, y);  // (a+g)/2, (a-g)/2
    T alpha, gamma;
    if (!lock) {
        alpha = detail::wrap_pi(half_sum + half_difference);
        gamma = detail::wrap_pi(half_sum - half_difference);
    } else {
        // beta ~ 0: only a + g = 2 half_sum is defined; beta ~ pi: only a - g = 2 half_difference.
        const bool near_zero = nb <= na;
        const T free = detail::wrap_pi(T(2) * (near_zero ? half_sum : half_difference));
        if (f.intrinsic) {
            alpha = free;
            gamma = T(0);
        } else {
            alpha = T(0);
            gamma = near_zero ? free : -free;
        }
    }
    if (!f.proper) {
        beta -= half_pi<T>;
        gamma = -gamma;
        if (f.odd) gamma = T(0) - gamma;  // (0 - x rather than -x: no -0 for x = 0)
    }
    return detail::euler_from_product(f, alpha, beta, gamma, lock);
}

/// to_euler(q, order, euler_lock_tolerance<T>).
template <class T>
[[nodiscard]] ROTA_FUNC euler_result<T> to_euler(const quat<T>& q, euler_order order) noexcept {
    return to_euler(q, order, euler_lock_tolerance<T>);
}

}  // namespace rota
