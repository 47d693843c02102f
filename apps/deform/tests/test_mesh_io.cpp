// SPDX-License-Identifier: MIT
// rota-deform's mesh reading from memory (apps/deform/mesh_io.hpp), the entry point of a fuzzer:
// every format read back, and bad bytes (every truncation and a byte flipped at every position of
// small OFF, OBJ, PLY and STL files, ASCII and binary) answered with a message or a finite mesh,
// never a crash or a hang. OM files are not checked before OpenMesh reads them: a damaged one can
// trip OpenMesh's own assertions, so they are left out of that loop.
#include <doctest/doctest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/meshes.hpp"
#include "mesh_io.hpp"

namespace fs = std::filesystem;
using rota_deform::mesh_t;

namespace {

const char* const formats[] = {".off", ".obj", ".ply", ".stl", ".om"};

// A tetrahedron written by OpenMesh in the format `ext` (binary where the format has it).
std::string tetrahedron_bytes(const std::string& ext, bool binary) {
    mesh_t m;
    const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({0, 1, 0}),
               d = m.add_vertex({0, 0, 1});
    m.add_face(a, c, b);
    m.add_face(a, b, d);
    m.add_face(a, d, c);
    m.add_face(b, c, d);
    m.request_face_normals();
    m.request_vertex_normals();
    m.update_normals();
    const fs::path file = fs::temp_directory_path() / ("rota-test-mesh-io" + ext);
    OpenMesh::IO::Options opt = binary ? OpenMesh::IO::Options::Binary : OpenMesh::IO::Options::Default;
    REQUIRE(OpenMesh::IO::write_mesh(m, file.string(), opt));
    std::string bytes;
    REQUIRE_FALSE(rota_apps::read_file(file.string(), bytes));
    fs::remove(file);
    return bytes;
}

// The reader's promise: a message, or a mesh whose every vertex is finite.
bool answered(const std::string& bytes, const std::string& ext) {
    mesh_t m;
    const auto problem = rota_deform::read_mesh_from_memory(bytes, ext, m);
    if (problem) return !problem->empty();
    for (auto v : m.vertices())
        for (std::size_t k = 0; k < 3; ++k)
            if (!std::isfinite(m.point(v)[k])) return false;
    return m.n_vertices() > 0;
}

}  // namespace

TEST_CASE("every format reads back from memory, ASCII and binary") {
    omerr().disable();
    omlog().disable();
    for (const std::string ext : formats)
        for (const bool binary : {false, true}) {
            CAPTURE(ext);
            CAPTURE(binary);
            mesh_t m;
            const auto problem = rota_deform::read_mesh_from_memory(tetrahedron_bytes(ext, binary), ext, m);
            CHECK_MESSAGE(!problem, *problem);
            CHECK(m.n_vertices() == 4);
            CHECK(m.n_faces() == 4);
            CHECK(m.has_vertex_normals());
        }
    // UTF-8 in names and comments is text.
    mesh_t named;
    CHECK_FALSE(
        rota_deform::read_mesh_from_memory("# Wür\no Würfel\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ".obj", named));
    CHECK(named.n_faces() == 1);
    // The demo's bar, polygons and all, and triangulated on request.
    const mesh_t bar = rota_apps::make_bar<mesh_t>(2);
    mesh_t m;
    const fs::path file = fs::temp_directory_path() / "rota-test-mesh-io-bar.off";
    REQUIRE(OpenMesh::IO::write_mesh(bar, file.string()));
    CHECK_FALSE(rota_deform::read_mesh_file(file.string(), m, true));
    CHECK(m.n_faces() == 2 * bar.n_faces());
    fs::remove(file);
}

TEST_CASE("bad bytes give a message: empty, unknown formats, every truncation, every byte flipped") {
    mesh_t m;
    CHECK(*rota_deform::read_mesh_from_memory("", ".off", m) == "the file is empty");
    CHECK(rota_deform::read_mesh_from_memory("OFF\n3 1 0\n", ".xyz", m).has_value());
    CHECK(rota_deform::read_mesh_from_memory("OFF\n3 1 0\n0 0 0\n", "", m).has_value());
    // A header that ends the file without a newline: no data, and nothing read past the end (an
    // out-of-bounds read that AddressSanitizer found in the flipped-byte loop below).
    const auto no_data = rota_deform::read_mesh_from_memory(
        "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nend_header",
        ".ply", m);
    REQUIRE(no_data);
    CHECK(no_data->find("announces 1 vertex records, the file has 0 at most") != std::string::npos);
    CHECK(rota_deform::read_mesh_from_memory("OFF BINARY", ".off", m).has_value());
    for (const std::string ext : {".off", ".obj", ".ply", ".stl"})
        for (const bool binary : {false, true}) {
            const std::string good = tetrahedron_bytes(ext, binary);
            CAPTURE(ext);
            CAPTURE(binary);
            for (std::size_t n = 0; n < good.size(); ++n) {
                CAPTURE(n);
                REQUIRE(answered(good.substr(0, n), ext));
                std::string flipped = good;
                flipped[n] = static_cast<char>(flipped[n] ^ 0x5a);
                REQUIRE(answered(flipped, ext));
            }
        }
}

TEST_CASE("what a libFuzzer run of read_mesh_from_memory found (each crashed, hung or exhausted memory)") {
    mesh_t m;
    auto says = [&](const std::string& bytes, const std::string& ext, const std::string& what) {
        const auto problem = rota_deform::read_mesh_from_memory(bytes, ext, m);
        CHECK_MESSAGE(problem, bytes);
        if (problem) CHECK_MESSAGE(problem->find(what) != std::string::npos, *problem);
    };
    const std::string tri = "v 0 0 0\nvn 0 0 1\nv 1 0 0\nvn 0 0 1\nv 0 1 0\nvn 0 0 1\n";
    // "BINARY" behind a comment sign or a NUL on an OFF file's first line: OpenMesh read it as a binary
    // header and the text "0 0 " as 540 million vertices (it reserved 2 GB).
    says(std::string("\0OFF#BINARY\n0 0 ??\n", 19), ".off", "line 1: a binary OFF file starts with");
    says("OFF #BINARY\n0 0 0\n", ".off", "line 1: a binary OFF file starts with");
    says("OFF  BINARY\n", ".off", "line 1: a binary OFF file starts with");
    // A NUL inside an OBJ number: OpenMesh dropped the vertex, then set a normal past the end (assert).
    says(std::string("v 0.0") + '\0' + "00 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ".obj", "line 1: a byte that is not");
    // A normal index beyond the normals.
    says(tri + "f 1//1 2//2 3//9\n", ".obj", "refers to normal '9' (there are 3 so far)");
    says(tri + "f 1/7/1 2//2 3//3\n", ".obj", "refers to texture coordinate '7'");
    // A "#" inside a face line: OpenMesh read "3//#FV 0//1" as corners, vertex 0 among them (handle
    // -1), and set that vertex's normal (assert; scripts/verify's 60-s run of fuzz_mesh_read).
    says(tri + "f 1//1 2//1 3//#FV 0//1 3//1 3//1\n", ".obj", "line 7: a '#' on a face line");
    says(tri + "f 1 2 3 # a triangle\n", ".obj", "a '#' on a face line");
    // OFF: a vertex count near LLONG_MAX in a face (signed overflow), and faces of one vertex (OpenMesh
    // then ran out of memory).
    says("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n", ".off", "face 0 is incomplete");
    says("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1\n", ".off", "a face needs three vertices");
    // Counts on the keyword's line, which OpenMesh does not read there (tests/fuzz/fuzz_mesh_read).
    says("OFF 0 0\n-1 8 0\n", ".off", "the vertex and face counts belong on the line after OFF");
    says("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ".off", "belong on the line after OFF");
    // ASCII PLY: a value that is not a number, extra values, and "#" where PLY has no comments
    // ("end_header#" made OpenMesh read the binary data as header lines, forever).
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nz\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    says(header + "0 0 0 1\n1 0 0 0.-16497\n0 1 0 1\n3 0 1 2\n", ".ply",
         "line 12: vertex 1: '0.-16497' is not a nz value");
    says(header + "0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2 z\n", ".ply", "face 0 has more values than its properties");
    says(header + "0 0 0 1 # a comment\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", ".ply", "a '#' in a record");
    std::string hashed = header;
    hashed.replace(hashed.find("end_header"), 10, "end_header#");
    says(hashed + "0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", ".ply", "a '#' outside a comment line");
}
