// SPDX-License-Identifier: MIT
// Reading mesh files for the tools, from a path or from bytes in memory (the path is read into memory
// first: one code path, which a fuzzer can call directly). The bytes are checked first
// (validate.hpp), then OpenMesh reads them; every failure is one message, never an abort, and
// OpenMesh's own chatter is silenced.
#pragma once

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>

#include <unistd.h>

#include "validate.hpp"

namespace rota_apps {

// The lower-case extension of `path`, with its dot (".obj"), or "".
inline std::string extension_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// OpenMesh reports problems on its own streams and, in places, on std::cerr; the tools report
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

namespace detail {

// OpenMesh 9's OFF stream reader decides ASCII or binary, and which per-vertex values to read, from
// state that only its file reader sets (a stream read sees what the previous file read left). OFF
// bytes are therefore read through a private temporary file; the other formats from a stream.
template <class Mesh>
bool read_off_bytes(Mesh& mesh, std::string_view bytes, OpenMesh::IO::Options& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::string name = (fs::temp_directory_path(ec) / "rota-mesh-XXXXXX.off").string();
    const int fd = ::mkstemps(name.data(), 4);
    if (fd < 0) return false;
    ::close(fd);
    const bool written = static_cast<bool>(
        std::ofstream(name, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size())));
    const bool ok = written && OpenMesh::IO::read_mesh(mesh, name, options);
    fs::remove(name, ec);
    return ok;
}

template <class Mesh>
bool openmesh_read(Mesh& mesh, std::string_view bytes, const std::string& ext, OpenMesh::IO::Options& options) {
    quiet_openmesh quiet;
    if (ext == ".off") return read_off_bytes(mesh, bytes, options);
    // The STL stream reader does not tell binary from ASCII itself.
    if (ext == ".stl" && is_binary_stl(bytes)) options += OpenMesh::IO::Options::Binary;
    std::istringstream in(std::string(bytes), std::ios::in | std::ios::binary);
    return OpenMesh::IO::read_mesh(mesh, in, ext.empty() ? ext : ext.substr(1), options);
}

}  // namespace detail

// Reads a mesh in the format `ext` (".off", ".obj", ".ply", ".stl", ".om"; lower case) from `bytes`
// into `mesh`, whose properties and `options` say what to read, as for OpenMesh::IO::read_mesh
// (`options` then says what the file had). Returns what is wrong ("line 7: ...", "not a valid obj
// mesh", ...) or nothing on success; then every vertex is finite. Never aborts or throws for bad
// bytes of OFF, OBJ, PLY or STL (only std::bad_alloc when memory runs out; tests/fuzz/fuzz_mesh_read).
// OM files go to OpenMesh's binary reader unchecked, and it trusts the indices they hold: read only
// .om files you trust.
template <class Mesh>
std::optional<std::string> read_mesh_from_memory(Mesh& mesh, std::string_view bytes, const std::string& ext,
                                                 OpenMesh::IO::Options& options) {
    if (auto problem = find_problem(bytes, ext)) return problem;
    if (!detail::openmesh_read(mesh, bytes, ext, options))
        return "not a valid " + (ext.empty() ? std::string("mesh file") : ext.substr(1) + " mesh");
    if (mesh.n_vertices() == 0) return "the mesh has no vertices";
    for (auto v : mesh.vertices()) {
        const auto p = mesh.point(v);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            return "vertex " + std::to_string(v.idx()) + " is not finite";
    }
    return std::nullopt;
}

// The bytes of the file at `path`, or what stops reading it ("no such file", ...).
inline std::optional<std::string> read_file(const std::string& path, std::string& bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) return "no such file";
    if (fs::is_directory(path, ec)) return "it is a directory";
    std::ifstream in(path, std::ios::binary);
    if (!in) return "permission denied";
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) return "read error";
    return std::nullopt;
}

// read_mesh_from_memory of the file at `path` (its extension gives the format).
template <class Mesh>
std::optional<std::string> read_mesh(Mesh& mesh, const std::string& path, OpenMesh::IO::Options& options) {
    std::string bytes;
    if (auto problem = read_file(path, bytes)) return problem;
    return read_mesh_from_memory(mesh, bytes, extension_of(path), options);
}

}  // namespace rota_apps
