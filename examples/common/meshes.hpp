// SPDX-License-Identifier: MIT
// What rota-deform and rota-viewer share about meshes: reading a file with one clear message when it
// cannot be read (validate.hpp checks it first, OpenMesh's own chatter is silenced), and the built-in
// test shapes of the deformers (Barr's subdivided bar, and a capped cylinder), for any OpenMesh mesh
// type (a TriMesh splits the quads into triangles as they are added).
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <streambuf>
#include <string>
#include <tuple>
#include <vector>

#include "validate.hpp"

namespace rota_examples {

// The lower-case extension of `path`, with its dot (".obj"), or "".
inline std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// OpenMesh reports problems on its own streams and, in places, on std::cerr; the programs report
// them themselves, in one line. This silences both while OpenMesh reads or writes.
class quiet_openmesh {
public:
    quiet_openmesh() : cerr_(std::cerr.rdbuf(&null_)), clog_(std::clog.rdbuf(&null_)) {}
    ~quiet_openmesh() {
        std::cerr.rdbuf(cerr_);
        std::clog.rdbuf(clog_);
    }
    quiet_openmesh(const quiet_openmesh&) = delete;
    quiet_openmesh& operator=(const quiet_openmesh&) = delete;

private:
    struct null_buffer : std::streambuf {
        int overflow(int c) override { return c; }
    } null_;
    std::streambuf* cerr_;
    std::streambuf* clog_;
};

// Reads `path` into `mesh` (whose properties and `options` say what to read, as for
// OpenMesh::IO::read_mesh; `options` then says what the file had). Returns what is wrong ("no such
// file", "not a valid obj mesh", "line 7: ...", ...) or nothing on success; every vertex is finite.
template <class Mesh>
std::optional<std::string> read_mesh(Mesh& mesh, const std::string& path, OpenMesh::IO::Options& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) return "no such file";
    if (fs::is_directory(path, ec)) return "it is a directory";
    if (!std::ifstream(path, std::ios::binary)) return "permission denied";
    const std::string ext = extension_of(path);
    if (auto problem = find_problem(path, ext)) return problem;
    bool ok = false;
    {
        quiet_openmesh quiet;
        ok = OpenMesh::IO::read_mesh(mesh, path, options);
    }
    if (!ok) return "not a valid " + (ext.empty() ? std::string("mesh file") : ext.substr(1) + " mesh");
    if (mesh.n_vertices() == 0) return "the mesh has no vertices";
    for (auto v : mesh.vertices()) {
        const auto p = mesh.point(v);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            return "vertex " + std::to_string(v.idx()) + " is not finite";
    }
    return std::nullopt;
}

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

}  // namespace rota_examples
