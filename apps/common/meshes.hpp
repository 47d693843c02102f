// SPDX-License-Identifier: MIT
// The built-in test shapes of the deformers that rota-deform and rota-viewer share (Barr's subdivided
// bar, and a capped cylinder), for any OpenMesh mesh type (a TriMesh splits the quads into triangles
// as they are added). Reading files is mesh_io.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

namespace rota_apps {

// The bar [-0.5, 0.5]^2 x [-2, 2], watertight, subdivided into n x n x 4n squares (Barr's test
// shape), with face and vertex normals when the mesh type has them.
template <class Mesh>
Mesh make_bar(int n) {
    Mesh m;
    m.request_vertex_normals();
    m.request_face_normals();
    const int nx = n, ny = n, nz = 4 * n;
    using index = std::tuple<int, int, int>;
    std::map<index, typename Mesh::VertexHandle> lattice;
    auto vertex = [&](int i, int j, int k) -> typename Mesh::VertexHandle {
        const auto key = std::make_tuple(i, j, k);
        auto it = lattice.find(key);
        if (it != lattice.end()) return it->second;
        const double h = 1.0 / n;
        const auto v = m.add_vertex(typename Mesh::Point(-0.5 + h * i, -0.5 + h * j, -2 + h * k));
        lattice.emplace(key, v);
        return v;
    };
    auto quad = [&](index a, index b, index c, index d) {
        m.add_face(std::vector<typename Mesh::VertexHandle>{std::apply(vertex, a), std::apply(vertex, b),
                                                            std::apply(vertex, c), std::apply(vertex, d)});
    };
    for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k) {
            quad(index{nx, j, k}, index{nx, j + 1, k}, index{nx, j + 1, k + 1}, index{nx, j, k + 1});
            quad(index{0, j, k}, index{0, j, k + 1}, index{0, j + 1, k + 1}, index{0, j + 1, k});
        }
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k) {
            quad(index{i, ny, k}, index{i, ny, k + 1}, index{i + 1, ny, k + 1}, index{i + 1, ny, k});
            quad(index{i, 0, k}, index{i + 1, 0, k}, index{i + 1, 0, k + 1}, index{i, 0, k + 1});
        }
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            quad(index{i, j, nz}, index{i + 1, j, nz}, index{i + 1, j + 1, nz}, index{i, j + 1, nz});
            quad(index{i, j, 0}, index{i, j + 1, 0}, index{i + 1, j + 1, 0}, index{i + 1, j, 0});
        }
    m.update_normals();
    return m;
}

// The cylinder of radius 0.5 around the z axis from z = -2 to 2, `segments` quads around and 4 n
// rings along it (n = segments / 8, at least 1), closed by two fans; the same extent as make_bar.
template <class Mesh>
Mesh make_cylinder(int segments) {
    Mesh m;
    m.request_vertex_normals();
    m.request_face_normals();
    const int rings = 4 * std::max(1, segments / 8);
    const double two_pi = 6.283185307179586;
    std::vector<typename Mesh::VertexHandle> v(static_cast<std::size_t>((rings + 1) * segments));
    auto at = [&](int k, int i) ->
        typename Mesh::VertexHandle& { return v[static_cast<std::size_t>(k * segments + (i % segments))]; };
    for (int k = 0; k <= rings; ++k)
        for (int i = 0; i < segments; ++i) {
            const double a = two_pi * i / segments;
            at(k, i) = m.add_vertex(typename Mesh::Point(0.5 * std::cos(a), 0.5 * std::sin(a), -2 + 4.0 * k / rings));
        }
    for (int k = 0; k < rings; ++k)
        for (int i = 0; i < segments; ++i)
            m.add_face(
                std::vector<typename Mesh::VertexHandle>{at(k, i), at(k, i + 1), at(k + 1, i + 1), at(k + 1, i)});
    const auto bottom = m.add_vertex(typename Mesh::Point(0, 0, -2)), top = m.add_vertex(typename Mesh::Point(0, 0, 2));
    for (int i = 0; i < segments; ++i) {
        m.add_face(bottom, at(0, i + 1), at(0, i));
        m.add_face(top, at(rings, i), at(rings, i + 1));
    }
    m.update_normals();
    return m;
}

}  // namespace rota_apps
