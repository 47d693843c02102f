// SPDX-License-Identifier: MIT
// tests/reference/camera.hpp: view and projection matrices in precision R, each derived from what
// it must do (which view-space point lands where in NDC), independent of rota.
//
// Conventions (rota's and GLM's): column vectors, clip = P * view * p; right-handed view space looks
// down -z (clip w = -z_view); left-handed (handedness::left) looks down +z (w = +z_view). NDC x, y in
// [-1, 1], y up. Depth conventions (depth_range):
//   minus_one_to_one  near -> -1, far -> +1   (OpenGL, glm::perspective / _NO)
//   zero_to_one       near ->  0, far -> +1   (Vulkan, Direct3D, _ZO)
//   reverse_z         near ->  1, far ->  0   (reverse-Z)
// A far distance of +infinity gives the infinite-far limit of the same family. Windows (project /
// unproject) follow glViewport: viewport (x, y, width, height), window y up from the bottom edge,
// window depth in [0, 1] ((ndc + 1) / 2 for minus_one_to_one, ndc itself otherwise).
#pragma once

#include "linalg.hpp"

namespace rota_ref {

enum class depth_range { minus_one_to_one, zero_to_one, reverse_z };
enum class handedness { right, left };

// The NDC depth of the near and of the far plane.
template <class R>
inline R near_depth(depth_range d) {
    return d == depth_range::minus_one_to_one ? R(-1) : (d == depth_range::zero_to_one ? R(0) : R(1));
}
template <class R>
inline R far_depth(depth_range d) {
    return d == depth_range::reverse_z ? R(0) : R(1);
}
// The view-space z of a plane at distance dist in front of the camera: -dist (right), +dist (left).
template <class R>
inline R view_z(R dist, handedness h) {
    return h == handedness::right ? -dist : dist;
}
// The sign of z_view in clip w = s * z_view for a perspective projection.
template <class R>
inline R w_sign(handedness h) {
    return h == handedness::right ? R(-1) : R(1);
}

// ---- look-at --------------------------------------------------------------------------------------

// The view matrix [O^T, -O^T eye] for the camera frame O = (s, u, -f), f = normalize(center - eye),
// s = normalize(f x up), u = s x f (gluLookAt(3G) man page; glm::lookAtRH): rows s, u, -f,
// translation (-s.eye, -u.eye, f.eye). up parallel to f is not handled (NaN).
template <class R>
inline m4<R> look_at(const v3<R>& eye, const v3<R>& center, const v3<R>& up) {
    const v3<R> f = normalize(center - eye);
    const v3<R> s = normalize(cross(f, up));
    const v3<R> u = cross(s, f);
    return {{{{s.x, s.y, s.z, -dot(s, eye)},
              {u.x, u.y, u.z, -dot(u, eye)},
              {-f.x, -f.y, -f.z, dot(f, eye)},
              {R(0), R(0), R(0), R(1)}}}};
}
// Left-handed: the camera looks down +z of view space; rows s = normalize(up x f), u = f x s, f;
// translation (-s.eye, -u.eye, -f.eye) (glm::lookAtLH; D3DXMatrixLookAtLH documentation).
template <class R>
inline m4<R> look_at_lh(const v3<R>& eye, const v3<R>& center, const v3<R>& up) {
    const v3<R> f = normalize(center - eye);
    const v3<R> s = normalize(cross(up, f));
    const v3<R> u = cross(f, s);
    return {{{{s.x, s.y, s.z, -dot(s, eye)},
              {u.x, u.y, u.z, -dot(u, eye)},
              {f.x, f.y, f.z, -dot(f, eye)},
              {R(0), R(0), R(0), R(1)}}}};
}

// ---- depth rows -----------------------------------------------------------------------------------

// Row 2 (A, B) of a perspective projection: NDC depth (A z + B) / w with w = s z. It is the solution
// of the two conditions "z = z_near -> near_depth" and "z = z_far -> far_depth", i.e.
// A z_n + B = d_n w_n, A z_f + B = d_f w_f (Ahn, "OpenGL Projection Matrix", songho.ca, 2008, sec.
// "perspective", generalised to the three depth targets); for z_far -> infinity, A = s d_f and
// B = d_n w_n - A z_n (the limit of the same conditions, Lengyel, "Mathematics for 3D Game
// Programming and Computer Graphics", 3rd ed., 2012, ch. 5).
template <class R>
inline v4<R> perspective_depth_row(R z_near, R z_far, depth_range d, handedness h) {
    const R s = w_sign<R>(h), dn = near_depth<R>(d), df = far_depth<R>(d);
    const R zn = view_z(z_near, h), wn = s * zn;
    R a;
    if (isinf(z_far)) {
        a = s * df;
    } else {
        const R zf = view_z(z_far, h), wf = s * zf;
        a = (dn * wn - df * wf) / (zn - zf);
    }
    return {R(0), R(0), a, dn * wn - a * zn};
}
// Row 2 of an orthographic projection (w = 1): A z_n + B = d_n, A z_f + B = d_f (Ahn 2008, sec.
// "orthographic", with the three depth targets).
template <class R>
inline v4<R> ortho_depth_row(R z_near, R z_far, depth_range d, handedness h) {
    const R dn = near_depth<R>(d), df = far_depth<R>(d);
    const R zn = view_z(z_near, h), zf = view_z(z_far, h);
    const R a = (dn - df) / (zn - zf);
    return {R(0), R(0), a, dn - a * zn};
}

// ---- projections ----------------------------------------------------------------------------------

// The symmetric perspective: x_clip = x / (aspect tan(fovy/2)), y_clip = y / tan(fovy/2), the depth
// row above, w = -z (right) or +z (left) (gluPerspective(3G) man page; Ahn 2008). fovy is the full
// vertical angle in radians, aspect = width / height; z_far = +infinity for the infinite far plane.
template <class R>
inline m4<R> perspective(R fovy, R aspect, R z_near, R z_far, depth_range d = depth_range::minus_one_to_one,
                         handedness h = handedness::right) {
    const R f = R(1) / tan(fovy / R(2));
    const v4<R> z = perspective_depth_row(z_near, z_far, d, h);
    return {{{{f / aspect, R(0), R(0), R(0)},
              {R(0), f, R(0), R(0)},
              {z.x, z.y, z.z, z.w},
              {R(0), R(0), w_sign<R>(h), R(0)}}}};
}
template <class R>
inline m4<R> infinite_perspective(R fovy, R aspect, R z_near, depth_range d = depth_range::minus_one_to_one,
                                  handedness h = handedness::right) {
    return perspective(fovy, aspect, z_near, infinity<R>(), d, h);
}

// The general frustum with the near-plane rectangle [l, r] x [b, t]: x_ndc = (a x + c z) / w with
// a = 2n / (r - l) and c from "x = l on the near plane -> -1": c = -n (r + l) / ((r - l) z_n), i.e.
// (r + l) / (r - l) right-handed and its negative left-handed; y alike (glFrustum(3G) man page;
// Ahn 2008, sec. "perspective"). z_far = +infinity for the infinite far plane.
template <class R>
inline m4<R> frustum(R l, R r, R b, R t, R z_near, R z_far, depth_range d = depth_range::minus_one_to_one,
                     handedness h = handedness::right) {
    const R zn = view_z(z_near, h);
    const R cx = -z_near * (r + l) / ((r - l) * zn), cy = -z_near * (t + b) / ((t - b) * zn);
    const v4<R> z = perspective_depth_row(z_near, z_far, d, h);
    return {{{{R(2) * z_near / (r - l), R(0), cx, R(0)},
              {R(0), R(2) * z_near / (t - b), cy, R(0)},
              {z.x, z.y, z.z, z.w},
              {R(0), R(0), w_sign<R>(h), R(0)}}}};
}

// The orthographic box [l, r] x [b, t] x (depths z_near .. z_far in front of the camera):
// x_ndc = (2 x - (r + l)) / (r - l), y alike, the depth row above, w = 1 (glOrtho(3G) man page;
// Ahn 2008, sec. "orthographic").
template <class R>
inline m4<R> ortho(R l, R r, R b, R t, R z_near, R z_far, depth_range d = depth_range::minus_one_to_one,
                   handedness h = handedness::right) {
    const v4<R> z = ortho_depth_row(z_near, z_far, d, h);
    return {{{{R(2) / (r - l), R(0), R(0), -(r + l) / (r - l)},
              {R(0), R(2) / (t - b), R(0), -(t + b) / (t - b)},
              {z.x, z.y, z.z, z.w},
              {R(0), R(0), R(0), R(1)}}}};
}

// ---- window coordinates ---------------------------------------------------------------------------

// The NDC point of p: (P M (p, 1)).xyz / w (the homogeneous divide).
template <class R>
inline v3<R> to_ndc(const m4<R>& pm, const v3<R>& p) {
    const v4<R> c = mul(pm, v4<R>{p.x, p.y, p.z, R(1)});
    return {c.x / c.w, c.y / c.w, c.z / c.w};
}

// Object -> window: NDC of proj * model * (obj, 1), then x = vx + (ndc.x + 1) vw / 2,
// y = vy + (ndc.y + 1) vh / 2, depth (ndc.z + 1) / 2 for minus_one_to_one, ndc.z otherwise
// (gluProject(3G) man page; glm::projectNO / projectZO). viewport = (x, y, width, height).
template <class R>
inline v3<R> project(const v3<R>& obj, const m4<R>& model, const m4<R>& proj, const v4<R>& viewport,
                     depth_range d = depth_range::minus_one_to_one) {
    const v3<R> n = to_ndc(mul(proj, model), obj);
    const R depth = d == depth_range::minus_one_to_one ? (n.z + R(1)) / R(2) : n.z;
    return {viewport.x + (n.x + R(1)) * viewport.z / R(2), viewport.y + (n.y + R(1)) * viewport.w / R(2), depth};
}
// Window -> object: the inverse of project through inverse(proj * model) by cofactors
// (gluUnProject(3G) man page; glm::unProjectNO / unProjectZO).
template <class R>
inline v3<R> unproject(const v3<R>& win, const m4<R>& model, const m4<R>& proj, const v4<R>& viewport,
                       depth_range d = depth_range::minus_one_to_one) {
    const R nx = R(2) * (win.x - viewport.x) / viewport.z - R(1);
    const R ny = R(2) * (win.y - viewport.y) / viewport.w - R(1);
    const R nz = d == depth_range::minus_one_to_one ? R(2) * win.z - R(1) : win.z;
    const v4<R> o = mul(inverse(mul(proj, model)), v4<R>{nx, ny, nz, R(1)});
    return {o.x / o.w, o.y / o.w, o.z / o.w};
}

// A point transformed by a 4x4 matrix with the homogeneous divide.
template <class R>
inline v3<R> transform_point(const m4<R>& m, const v3<R>& p) {
    return to_ndc(m, p);
}

}  // namespace rota_ref
