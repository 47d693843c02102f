// SPDX-License-Identifier: MIT
// Tests of rota/interop/openmesh.hpp: conversions, deform / deformed / deform_from on TriMesh and
// PolyMesh with float and double points, vertex / halfedge / face normals by the Jacobian rule and
// against the normals OpenMesh recomputes from the deformed faces (bound from the mesh resolution),
// transform with a mirror, rotate_about_barycenter.
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cmath>
#include <limits>
#include <rota/interop/openmesh.hpp>
#include <string>
#include <vector>

#include "support/test.hpp"

using namespace rota;
using rota_test::gamma;
using rota_test::ld;
using rota_test::rng;

namespace {

struct double_traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using tri_f = OpenMesh::TriMesh_ArrayKernelT<>;
using tri_d = OpenMesh::TriMesh_ArrayKernelT<double_traits>;
using poly_f = OpenMesh::PolyMesh_ArrayKernelT<>;
using poly_d = OpenMesh::PolyMesh_ArrayKernelT<double_traits>;

template <class Mesh>
using scalar_of = typename Mesh::Point::value_type;

// deform() runs batch::deform, whose twist and bend use the vectorised sine and cosine: within a few
// u of double of the scalar apply / deform_normal (64 u with the chain's scale of 2 is ample), then
// rounded to S (half an ulp of S, which a double difference may move by one ulp).
template <class S>
bool close_to(S value, double exact) {
    const double tol = 2.0 * double(std::numeric_limits<S>::epsilon()) * std::fabs(exact) +
                       64.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::fabs(exact));
    return std::fabs(double(value) - exact) <= tol;
}

template <class Mesh>
vec3<long double> point_ld(const Mesh& m, typename Mesh::VertexHandle v) {
    const auto p = m.point(v);
    return {ld(p[0]), ld(p[1]), ld(p[2])};
}
template <class V>
vec3<long double> vec_ld(const V& n) {
    return {ld(n[0]), ld(n[1]), ld(n[2])};
}
long double angle_ld(const vec3<long double>& a, const vec3<long double>& b) {
    return std::atan2(length(cross(a, b)), dot(a, b));
}

// The six sides of the box [-0.5, 0.5]^2 x [-2, 2], each a separate grid of squares of side 1/n
// (two triangles each for a TriMesh, one quad for a PolyMesh). Every rest normal (vertex, face,
// halfedge) is the side's outward normal exactly, so the deformed normals can be compared with
// the ones OpenMesh recomputes from the deformed faces without any sharp-edge averaging.
template <class Mesh>
Mesh make_sides(int n) {
    Mesh m;
    m.request_vertex_normals();
    m.request_face_normals();
    using P = typename Mesh::Point;
    using N = typename Mesh::Normal;
    struct side {
        vec3<long double> origin, du, dv;
        int nu, nv;
    };
    const long double h = 1.0L / n;
    const side sides[6] = {
        {{0.5L, -0.5L, -2}, {0, h, 0}, {0, 0, h}, n, 4 * n}, {{-0.5L, -0.5L, -2}, {0, 0, h}, {0, h, 0}, 4 * n, n},
        {{-0.5L, 0.5L, -2}, {0, 0, h}, {h, 0, 0}, 4 * n, n}, {{-0.5L, -0.5L, -2}, {h, 0, 0}, {0, 0, h}, n, 4 * n},
        {{-0.5L, -0.5L, 2}, {h, 0, 0}, {0, h, 0}, n, n},     {{-0.5L, -0.5L, -2}, {0, h, 0}, {h, 0, 0}, n, n}};
    for (const side& s : sides) {
        const vec3<long double> nrm = normalize(cross(s.du, s.dv));
        const N normal(static_cast<typename N::value_type>(nrm.x), static_cast<typename N::value_type>(nrm.y),
                       static_cast<typename N::value_type>(nrm.z));
        std::vector<typename Mesh::VertexHandle> grid;
        for (int j = 0; j <= s.nv; ++j)
            for (int i = 0; i <= s.nu; ++i) {
                const vec3<long double> p = s.origin + s.du * ld(i) + s.dv * ld(j);
                using S = typename P::value_type;
                grid.push_back(m.add_vertex(P(static_cast<S>(p.x), static_cast<S>(p.y), static_cast<S>(p.z))));
                m.set_normal(grid.back(), normal);
            }
        auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j * (s.nu + 1) + i)]; };
        for (int j = 0; j < s.nv; ++j)
            for (int i = 0; i < s.nu; ++i) {
                if constexpr (std::is_same_v<Mesh, tri_f> || std::is_same_v<Mesh, tri_d>) {
                    m.set_normal(m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1)), normal);
                    m.set_normal(m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1)), normal);
                } else {
                    m.set_normal(m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)), normal);
                }
            }
    }
    return m;
}

}  // namespace

TEST_CASE_TEMPLATE("to_openmesh / from_openmesh convert by coordinates", T, float, double) {
    const vec3<T> v{T(1.5), T(-2.25), T(3)};
    const OpenMesh::VectorT<T, 3> o = to_openmesh(v);
    CHECK(o[0] == v.x);
    CHECK(o[1] == v.y);
    CHECK(o[2] == v.z);
    CHECK(from_openmesh(o) == v);
}

TEST_CASE_TEMPLATE("deform moves points by apply and normals by cof(J), on every mesh kind", Mesh, tri_f, tri_d, poly_f,
                   poly_d) {
    using S = scalar_of<Mesh>;
    const Mesh rest = make_sides<Mesh>(4);
    // A chain in double on a mesh in S: the coordinates are converted one by one.
    const auto d = chain(twist<double>{{0, 0.7}, deform_axis::z, {0.1, 0, 0}, -1.5, 1.5},
                         bend<double>{0.3, deform_axis::z, deform_axis::x},
                         gaussian_translate<double>({0.5, 0, 1}, {0.2, 0.1, 0}, 0.7));
    Mesh m = rest;
    deform(m, d);
    for (auto v : rest.vertices()) {
        const vec3<double> p = detail::openmesh_to<double>(rest.point(v));
        const auto pj = apply_with_jacobian(d, p);
        const auto q = m.point(v);
        CHECK(close_to<S>(q[0], pj.point.x));
        CHECK(close_to<S>(q[1], pj.point.y));
        CHECK(close_to<S>(q[2], pj.point.z));
        const vec3<double> n = deform_normal(pj.jacobian, detail::openmesh_to<double>(rest.normal(v)));
        CHECK(close_to<S>(m.normal(v)[0], n.x));
        CHECK(close_to<S>(m.normal(v)[1], n.y));
        CHECK(close_to<S>(m.normal(v)[2], n.z));
    }
    for (auto f : rest.faces()) {
        vec3<double> c{};
        double count = 0;
        for (auto v : f.vertices()) {
            c += detail::openmesh_to<double>(rest.point(v));
            count += 1;
        }
        const vec3<double> n = deform_normal(d.jacobian(c / count), detail::openmesh_to<double>(rest.normal(f)));
        CHECK(close_to<S>(m.normal(f)[0], n.x));
        CHECK(close_to<S>(m.normal(f)[2], n.z));
    }
    // deformed() gives the same on a copy and leaves its argument alone; deform_from writes into a mesh
    // with the same connectivity from the rest shape every time.
    const Mesh copy = deformed(rest, d);
    Mesh target = rest;
    CHECK(deform_from(rest, target, d));
    CHECK(deform_from(rest, target, d));  // twice: still from the rest shape, not compounded
    for (auto v : rest.vertices()) {
        CHECK(copy.point(v) == m.point(v));
        CHECK(target.point(v) == m.point(v));
        CHECK(target.normal(v) == m.normal(v));
        CHECK(rest.point(v) == make_sides<Mesh>(4).point(v));
    }
    Mesh other = make_sides<Mesh>(3);
    const auto before = other.point(other.vertex_handle(5));
    CHECK_FALSE(deform_from(rest, other, d));
    CHECK(other.point(other.vertex_handle(5)) == before);
}

TEST_CASE("halfedge normals use J at their target vertex; meshes without normals only move points") {
    tri_d m = make_sides<tri_d>(2);
    m.request_halfedge_normals();
    for (auto h : m.halfedges()) m.set_normal(h, h.face().is_valid() ? m.normal(h.face()) : OpenMesh::Vec3d(0, 0, 1));
    const tri_d rest = m;
    const twist<double> tw{{0, 1.1}, deform_axis::y};
    deform(m, tw);
    for (auto h : rest.halfedges()) {
        const vec3<double> expected =
            deform_normal(tw.jacobian(from_openmesh(rest.point(h.to()))), from_openmesh(rest.normal(h)));
        CHECK(approx_equal(from_openmesh(m.normal(h)), expected, 64 * std::numeric_limits<double>::epsilon()));
    }
    tri_f bare;
    const auto v0 = bare.add_vertex(tri_f::Point(1, 2, 3));
    deform(bare, twist<float>{{0, 1}});
    CHECK(approx_equal(from_openmesh(bare.point(v0)), twist<float>{{0, 1}}.apply({1, 2, 3}),
                       32 * std::numeric_limits<float>::epsilon()));
    // An empty mesh: nothing to do; its barycenter is the origin.
    tri_d empty;
    deform(empty, tw);
    CHECK(barycenter(empty) == vec3<double>{});
    // Deleted vertices are skipped.
    tri_d del = make_sides<tri_d>(2);
    del.request_vertex_status();
    del.request_face_status();
    del.request_edge_status();
    del.request_halfedge_status();
    const auto gone = del.vertex_handle(0);
    const auto kept = del.point(gone);
    del.delete_vertex(gone, false);
    deform(del, tw);
    CHECK(del.point(gone) == kept);
}

// ---- normals against the normals OpenMesh recomputes from the deformed faces -------------------------
//
// A flat rest face with unit normal n, centroid g and edge vectors e1, e2 (two edges of a triangle,
// the two diagonals of a quad: Newell's normal of a quad is half their cross product) is deformed
// vertex by vertex. Taylor at g: F(x) = F(g) + J (x - g) + R(x), |R(x)| <= M2 |x - g|^2 / 2, M2 a bound
// on the second directional derivative over the face, so the deformed e_i are J e_i + E_i with
// |E_i| <= M2 rho^2 + 2 eps_F (rho = max |x - g|), and the angle between the recomputed face normal and
// ours (deform_normal(J(g), n)) is at most asin((|J e1| |E2| + |E1| |J e2| + |E1| |E2|) / |cof(J)(e1 x e2)|)
// plus the rounding of ours: O(h) for a grid of spacing h. A vertex normal recomputed by OpenMesh (the
// normalised sum of the adjacent face normals) lies in the cone around our vertex normal whose
// half-angle is the largest (face bound + angle between our face normal and our vertex normal) over
// the adjacent faces.
namespace {

struct recomputed_stats {
    long double face_angle = 0, face_ratio = 0, vertex_angle = 0, vertex_ratio = 0;
};

template <class Mesh, class D, class M2>
void check_recomputed(const D& d, M2 m2_at, int n, recomputed_stats& st) {
    using S = scalar_of<Mesh>;
    const Mesh rest = make_sides<Mesh>(n);
    const Mesh ours = deformed(rest, d);
    Mesh recomputed = ours;
    recomputed.update_face_normals();
    recomputed.update_vertex_normals();
    std::vector<long double> face_bound(rest.n_faces());
    for (auto f : rest.faces()) {
        std::vector<vec3<long double>> xs;
        for (auto v : f.vertices()) xs.push_back(point_ld(rest, v));
        vec3<long double> g{};
        for (const auto& x : xs) g += x;
        g = g / ld(xs.size());
        long double rho = 0, m2 = 0, scale = 0;
        for (const auto& x : xs) {
            rho = std::fmax(rho, length(x - g));
            m2 = std::fmax(m2, m2_at(x));
            scale = std::fmax(scale, length(x) + ld(length(d.apply(cast<double>(x)))) + 4);
        }
        const vec3<long double> e1 = xs.size() == 3 ? xs[1] - xs[0] : xs[2] - xs[0];
        const vec3<long double> e2 = xs.size() == 3 ? xs[2] - xs[0] : xs[3] - xs[1];
        const mat3<long double> j = cast<long double>(d.jacobian(cast<double>(g)));
        // Points are stored in S: eps_F = gamma_32 (of S) times the size of the coordinates.
        const long double err = m2 * rho * rho + 4 * gamma<S>(32) * scale;
        const long double je1 = length(j * e1), je2 = length(j * e2);
        const long double denom = length(cofactor(j) * cross(e1, e2));
        const long double s = (je1 * err + je2 * err + err * err) / denom;
        const long double cond = 9 * std::pow(frobenius_norm(j), 2.0L) * length(cross(e1, e2)) / denom;
        const long double bound = (s >= 1 ? 2 : std::asin(s)) + gamma<S>(16) * (1 + cond);
        face_bound[static_cast<std::size_t>(f.idx())] = bound;
        const long double angle = angle_ld(vec_ld(recomputed.normal(f)), vec_ld(ours.normal(f)));
        st.face_angle = std::fmax(st.face_angle, angle);
        st.face_ratio = std::fmax(st.face_ratio, angle / bound);
        CHECK_MESSAGE(angle <= bound, "face ", f.idx(), ": ", angle, " > ", bound);
    }
    for (auto v : rest.vertices()) {
        long double cone = 0;
        for (auto f : ours.vf_range(v))
            cone = std::fmax(cone, face_bound[static_cast<std::size_t>(f.idx())] +
                                       angle_ld(vec_ld(ours.normal(f)), vec_ld(ours.normal(v))));
        const long double angle = angle_ld(vec_ld(recomputed.normal(v)), vec_ld(ours.normal(v)));
        st.vertex_angle = std::fmax(st.vertex_angle, angle);
        st.vertex_ratio = std::fmax(st.vertex_ratio, angle / cone);
        CHECK_MESSAGE(angle <= cone, "vertex ", v.idx(), ": ", angle, " > ", cone);
    }
}

template <class Mesh>
void report(const char* what, const recomputed_stats& s) {
    const std::string label = std::string(what) + (std::is_same_v<scalar_of<Mesh>, float> ? " <float" : " <double") +
                              (Mesh::is_triangles() ? ", triangles>" : ", quads>");
    MESSAGE(label, ": faces max angle ", static_cast<double>(s.face_angle), " rad (", static_cast<double>(s.face_ratio),
            " of the bound), vertices ", static_cast<double>(s.vertex_angle), " rad (",
            static_cast<double>(s.vertex_ratio), ")");
}

}  // namespace

TEST_CASE_TEMPLATE("normals by the Jacobian rule agree with the normals recomputed from the deformed faces", Mesh,
                   tri_d, tri_f, poly_d) {
    const int n = 16;  // squares of side 1/16 on a 1 x 1 x 4 box
    {
        const double k = 0.8;
        const twist<double> d{{0, k}, deform_axis::z, {0.05, -0.05, 0}, -1.5, 1.5};
        recomputed_stats st;
        // Twist: |F''(e, e)| <= k^2 rho + 2 |k| (rho the distance to the axis); bounded: the kinks at the
        // bounds make F'' a jump, which the Taylor bound on each side still covers.
        check_recomputed<Mesh>(
            d,
            [&](const vec3<long double>& p) {
                return ld(k) * ld(k) * std::hypot(p.x - 0.05L, p.y + 0.05L) + 2 * ld(k);
            },
            n, st);
        report<Mesh>("twist", st);
    }
    {
        // A linear taper maps the box's sides to planes (exactly flat: no test); a sine profile curves them.
        const auto prof = make_profile([](double z) { return 1 + 0.3 * std::sin(1.5 * z); },
                                       [](double z) { return 0.45 * std::cos(1.5 * z); });
        const taper<double, decltype(prof)> d{prof, deform_axis::z};
        recomputed_stats st;
        // |F''(e, e)| <= 2 |r'| |e_s| |e_uv| + |r''| rho <= |r'| + |r''| rho, |r'| <= 0.45, |r''| <= 0.675.
        check_recomputed<Mesh>(
            d, [&](const vec3<long double>& p) { return 0.45L + 0.675L * std::hypot(p.x, p.y); }, n, st);
        report<Mesh>("taper (sine profile)", st);
    }
    {
        const double k = 0.35;
        const bend<double> d{k, deform_axis::z, deform_axis::x};
        recomputed_stats st;
        // Bend toward x along z: |F''| <= |k| (|1 - k x| + 1).
        check_recomputed<Mesh>(
            d, [&](const vec3<long double>& p) { return ld(k) * (std::fabs(1 - ld(k) * p.x) + 1); }, n, st);
        report<Mesh>("bend", st);
    }
    {
        const double sigma = 0.8;
        const local_translate<double> d = gaussian_translate<double>({0.5, 0.2, 0.5}, {0.4, 0.1, -0.2}, sigma);
        recomputed_stats st;
        // |t| |w''| <= |t| 2 / sigma^2.
        const long double t = length(cast<long double>(d.translation));
        check_recomputed<Mesh>(
            d, [&](const vec3<long double>&) { return t * 2 / (ld(sigma) * ld(sigma)); }, n, st);
        report<Mesh>("gaussian", st);
    }
}

// ---- transforms ------------------------------------------------------------------------------------------

TEST_CASE_TEMPLATE("transform: points by M, normals by cof(M); a mirror agrees with OpenMesh's recomputed normals",
                   Mesh, tri_d, poly_d, tri_f) {
    using S = scalar_of<Mesh>;
    const Mesh rest = make_sides<Mesh>(2);
    const mat4<double> mirror = to_mat4(mat3<double>::from_rows({-1, 0, 0}, {0, 2, 0.5}, {0, 0, 1}), {1, 2, 3});
    Mesh m = rest;
    transform(m, mirror);
    Mesh recomputed = m;
    recomputed.update_normals();
    for (auto v : rest.vertices()) {
        const vec3<double> p = detail::openmesh_to<double>(rest.point(v));
        CHECK(m.point(v)[0] == static_cast<S>(transform_point(mirror, p).x));
        CHECK(m.point(v)[1] == static_cast<S>(transform_point(mirror, p).y));
        const vec3<double> n = deform_normal(linear_part(mirror), detail::openmesh_to<double>(rest.normal(v)));
        // transform's own deform_normal, bit for bit unless contracted. Then the two doubles (unit,
        // cofactors of products) differ by 2 gamma_16 and may round to neighbouring values of S, one
        // ulp = 2 u_S apart: k = 2 (of S) plus 2 gamma_16 (of double), scale 1.
        const long double normal_bound = 2 * rota_test::eps<S> + 2 * gamma<double>(16);
        if (!rota_test::same_unless_contracted(detail::openmesh_to<double>(m.normal(v)), cast<double>(cast<S>(n)),
                                               normal_bound)) {
            CHECK(detail::openmesh_to<double>(m.normal(v)) == cast<double>(cast<S>(n)));  // the first failing case only
            break;
        }
        // Flat sides stay flat: the recomputed normals agree up to rounding, with the cofactor's sign.
        CHECK(angle_ld(vec_ld(recomputed.normal(v)), vec_ld(m.normal(v))) <= gamma<S>(64) * 16);
    }
    for (auto f : rest.faces()) CHECK(angle_ld(vec_ld(recomputed.normal(f)), vec_ld(m.normal(f))) <= gamma<S>(64) * 16);
}

TEST_CASE_TEMPLATE("rotate_about_barycenter keeps the barycenter and the shape, rotates the normals", Mesh, tri_d,
                   poly_f) {
    using S = scalar_of<Mesh>;
    rng g(0x0e);
    const Mesh rest = make_sides<Mesh>(3);
    for (int i = 0; i < 20; ++i) {
        const quat<double> q = g.unit_quat<double>();
        Mesh a = rest, b = rest;
        const vec3<double> c = rotate_about_barycenter(a, to_mat3(q));
        const vec3<double> c2 = rotate_about_barycenter(b, q);
        CHECK(c == c2);
        CHECK(length(c - barycenter(rest)) == 0);
        // The barycenter is kept (to the rounding of the sum and the rotation) ...
        CHECK(length(barycenter(a) - c) <= gamma<S>(16) * 4);
        // ... distances to it too, and normals are rotated by R (cof(R) = R).
        for (auto v : rest.vertices()) {
            const vec3<long double> p = point_ld(rest, v), r = point_ld(a, v);
            CHECK(std::fabs(length(r - cast<long double>(c)) - length(p - cast<long double>(c))) <= gamma<S>(16) * 4);
            const vec3<double> n = rotate(q, detail::openmesh_to<double>(rest.normal(v)));
            CHECK(angle_ld(vec_ld(a.normal(v)), cast<long double>(n)) <= gamma<S>(32));
            CHECK(a.point(v) == b.point(v));
        }
    }
}
