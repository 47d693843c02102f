// SPDX-License-Identifier: MIT
// rota-deform's mesh type and its reading of INPUT, callable without the command line: from the
// bytes of a file (a fuzzer's entry point) or from a path. The bytes are checked before OpenMesh
// sees them (counts against the size, finite coordinates, face indices; apps/common/validate.hpp);
// a bad file gives a message, never an abort.
//
//   rota_deform::mesh_t mesh;
//   if (auto problem = rota_deform::read_mesh_from_memory(bytes, ".ply", mesh)) report(*problem);
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <optional>
#include <string>
#include <string_view>

#include "common/mesh_io.hpp"

namespace rota_deform {

struct traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using mesh_t = OpenMesh::PolyMesh_ArrayKernelT<traits>;

// Reads a mesh in the format `ext` (".off", ".obj", ".ply", ".stl", ".om") from `bytes` into `mesh`,
// with vertex and face normals: the file's, or computed from the faces when it has none (STL has
// none per vertex). `triangulate` splits polygons into triangles (for STL output). Returns what is
// wrong, or nothing.
inline std::optional<std::string> read_mesh_from_memory(std::string_view bytes, const std::string& ext, mesh_t& mesh,
                                                        bool triangulate = false) {
    mesh.request_vertex_normals();
    mesh.request_face_normals();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceNormal;
    if (auto problem = rota_apps::read_mesh_from_memory(mesh, bytes, ext, opt)) return problem;
    if (triangulate && !mesh_t::is_triangles()) mesh.triangulate();
    if (!opt.check(OpenMesh::IO::Options::FaceNormal) || triangulate) mesh.update_face_normals();
    if (!opt.check(OpenMesh::IO::Options::VertexNormal) || ext == ".stl") mesh.update_vertex_normals();
    return std::nullopt;
}

// The same for the file at `path` (its extension gives the format).
inline std::optional<std::string> read_mesh_file(const std::string& path, mesh_t& mesh, bool triangulate = false) {
    std::string bytes;
    if (auto problem = rota_apps::read_file(path, bytes)) return problem;
    return read_mesh_from_memory(bytes, rota_apps::extension_of(path), mesh, triangulate);
}

}  // namespace rota_deform
