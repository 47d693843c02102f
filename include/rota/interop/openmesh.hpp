// SPDX-License-Identifier: MIT
// rota/interop/openmesh.hpp: rota's deformers and transforms applied to OpenMesh meshes, and
// conversions between rota::vec3 and OpenMesh::VectorT<S, 3>. Opt-in: include it yourself and link
// OpenMeshCore (the CMake target of OpenMesh's package; rota itself needs no OpenMesh).
//
// Works with every OpenMesh mesh whose points and normals are 3-vectors (TriMesh, PolyMesh, float or
// double, any traits): the deformer's scalar type and the mesh's may differ (coordinates are
// converted one by one, by name: no memcpy, no pointer casts).
//
// Normals follow the deformation by Barr's rule n' = cof(J) n (rota/deform/deformer.hpp;
// docs/lecture.md, "Shape deformation"), not by recomputing them from the faces, so a mesh keeps its
// own normals (smoothing groups, hard edges, normals read from a file). The points and normals are
// copied into arrays and deformed by rota/batch.hpp (vectorised for twist, taper and bend):
//   - vertex normals use J at the vertex;
//   - halfedge (per-corner) normals use J at the halfedge's target vertex;
//   - face normals use J at the face's centroid (the mean of its vertices, before the deformation).
// Only the normal properties the mesh has are written; deleted elements are skipped. A normal that
// cannot be transformed (J of rank < 2, e.g. a taper of scale 0) becomes the zero vector.
//
// transform(mesh, M) moves points by the affine M (its last row is ignored) and normals by
// cof(M3) = det(M3) M3^-T, which is the inverse transpose for det > 0 and its opposite for a mirror:
// the face winding does not change under M, and cof(M3) n is what the mirrored faces' winding gives
// (OpenMesh's update_normals() agrees with it).
#pragma once

#include <OpenMesh/Core/Geometry/VectorT.hh>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "../batch.hpp"
#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"
#include "../deform/deformer.hpp"
#include "../rotation/matrix.hpp"

namespace rota {

// ---- conversions --------------------------------------------------------------------------------------

/// The same vector as an OpenMesh::VectorT<T, 3> (OpenMesh::Vec3f, Vec3d).
template <class T>
[[nodiscard]] ROTA_FUNC OpenMesh::VectorT<T, 3> to_openmesh(const vec3<T>& v) noexcept {
    return OpenMesh::VectorT<T, 3>(v.x, v.y, v.z);
}
/// The same vector as a rota vec3<T>.
template <class T>
[[nodiscard]] ROTA_FUNC vec3<T> from_openmesh(const OpenMesh::VectorT<T, 3>& v) noexcept {
    return {v[0], v[1], v[2]};
}

namespace detail {

/// A 3-vector of OpenMesh (point or normal type V) as vec3<T>, and back, coordinate by coordinate.
template <class T, class V>
[[nodiscard]] ROTA_FUNC vec3<T> openmesh_to(const V& v) noexcept {
    return {static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2])};
}
template <class V, class T>
[[nodiscard]] ROTA_FUNC V openmesh_from(const vec3<T>& v) noexcept {
    using S = typename V::value_type;
    return V(static_cast<S>(v.x), static_cast<S>(v.y), static_cast<S>(v.z));
}

/// Deforms the points and normals of `source` into `target` (the same object, or a mesh with the same
/// connectivity). Everything is read before anything is written. The arrays go through
/// batch::deform and batch::deform_normals (rota/batch.hpp: register kernels for twist, taper and
/// bend, the deformer's own functions for the others).
template <class Mesh, class D>
void deform_mesh(const Mesh& source, Mesh& target, const D& d) {
    using T = typename D::value_type;
    using Point = typename Mesh::Point;
    using Normal = typename Mesh::Normal;
    const std::size_t nv = source.n_vertices();
    std::vector<vec3<T>> points(nv);
    for (auto v : source.vertices()) points[static_cast<std::size_t>(v.idx())] = openmesh_to<T>(source.point(v));

    if (source.has_face_normals() && target.has_face_normals()) {
        std::vector<vec3<T>> centroids(source.n_faces()), normals(source.n_faces());
        for (auto f : source.faces()) {
            vec3<T> sum{};
            T count = 0;
            for (auto v : f.vertices()) {
                sum += points[static_cast<std::size_t>(v.idx())];
                count += T(1);
            }
            const std::size_t i = static_cast<std::size_t>(f.idx());
            centroids[i] = count > T(0) ? sum / count : sum;
            normals[i] = openmesh_to<T>(source.normal(f));
        }
        batch::deform_normals(d, centroids.data(), normals.data(), normals.data(), normals.size());
        for (auto f : target.faces())
            target.set_normal(f, openmesh_from<Normal>(normals[static_cast<std::size_t>(f.idx())]));
    }
    if (source.has_halfedge_normals() && target.has_halfedge_normals()) {
        std::vector<vec3<T>> at(source.n_halfedges()), normals(source.n_halfedges());
        for (auto h : source.halfedges()) {
            const std::size_t i = static_cast<std::size_t>(h.idx());
            at[i] = points[static_cast<std::size_t>(h.to().idx())];
            normals[i] = openmesh_to<T>(source.normal(h));
        }
        batch::deform_normals(d, at.data(), normals.data(), normals.data(), normals.size());
        for (auto h : target.halfedges())
            target.set_normal(h, openmesh_from<Normal>(normals[static_cast<std::size_t>(h.idx())]));
    }
    const bool vertex_normals = source.has_vertex_normals() && target.has_vertex_normals();
    std::vector<vec3<T>> normals(vertex_normals ? nv : 0);
    if (vertex_normals) {
        for (auto v : source.vertices()) normals[static_cast<std::size_t>(v.idx())] = openmesh_to<T>(source.normal(v));
        batch::deform(d, points.data(), normals.data(), points.data(), normals.data(), nv);
    } else {
        batch::deform(d, points.data(), points.data(), nv);
    }
    for (auto v : target.vertices()) {
        const std::size_t i = static_cast<std::size_t>(v.idx());
        target.set_point(v, openmesh_from<Point>(points[i]));
        if (vertex_normals) target.set_normal(v, openmesh_from<Normal>(normals[i]));
    }
}

}  // namespace detail

// ---- deformation ----------------------------------------------------------------------------------------

/// Deforms the mesh in place: every point p becomes d.apply(p), normals follow cof(J).
template <class Mesh, class D>
void deform(Mesh& mesh, const D& d) {
    detail::deform_mesh(mesh, mesh, d);
}

/// A deformed copy; `mesh` is not changed.
template <class Mesh, class D>
[[nodiscard]] Mesh deformed(const Mesh& mesh, const D& d) {
    Mesh copy = mesh;
    detail::deform_mesh(mesh, copy, d);
    return copy;
}

/// Writes the deformation of `rest` into `target`, which must have the same connectivity (a copy of
/// `rest`, deformed before): the interactive way, where every drag update restarts from the rest
/// shape. Returns false and changes nothing when the vertex, halfedge or face counts differ.
template <class Mesh, class D>
bool deform_from(const Mesh& rest, Mesh& target, const D& d) {
    if (rest.n_vertices() != target.n_vertices() || rest.n_faces() != target.n_faces() ||
        rest.n_halfedges() != target.n_halfedges())
        return false;
    detail::deform_mesh(rest, target, d);
    return true;
}

// ---- rigid and affine transforms ---------------------------------------------------------------------------

/// The mean of the vertex positions (accumulated in at least double precision); (0, 0, 0) for a mesh
/// without vertices.
template <class T = double, class Mesh>
[[nodiscard]] vec3<T> barycenter(const Mesh& mesh) {
    using A = std::common_type_t<T, double>;
    vec3<A> sum{};
    std::size_t count = 0;
    for (auto v : mesh.vertices()) {
        sum += detail::openmesh_to<A>(mesh.point(v));
        ++count;
    }
    return count == 0 ? vec3<T>{} : cast<T>(sum / static_cast<A>(count));
}

/// Moves points by the affine M (p -> M (p, 1), last row ignored) and normals by cof of its 3x3 block.
template <class Mesh, class T>
void transform(Mesh& mesh, const mat4<T>& m) {
    deform(mesh, affine_deformer<T>{m});
}

/// Rotates the mesh about its barycenter c: p -> c + R (p - c); normals by cof(R) (= R for a rotation).
/// R is used as given (no orthonormalisation). Returns c.
template <class Mesh, class T>
vec3<T> rotate_about_barycenter(Mesh& mesh, const mat3<T>& r) {
    const vec3<T> c = barycenter<T>(mesh);
    transform(mesh, to_mat4(r, c - r * c));
    return c;
}
/// The same with a unit quaternion.
template <class Mesh, class T>
vec3<T> rotate_about_barycenter(Mesh& mesh, const quat<T>& q) {
    return rotate_about_barycenter(mesh, to_mat3(q));
}

}  // namespace rota
