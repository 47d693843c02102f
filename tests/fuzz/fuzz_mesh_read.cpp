// SPDX-License-Identifier: MIT
// libFuzzer target: rota-deform's mesh reader (apps/deform/mesh_io.hpp) on any bytes, in the formats
// it checks before OpenMesh reads them (the first byte picks .off, .obj, .ply or .stl; the rest is
// the file), then the tool's work on what it read: a twist and a bend through rota::deform (the batch
// path) and the barycenter. A read either fails with a message or gives a mesh whose faces name its
// vertices. Not .om: OpenMesh's binary reader trusts the indices in the file (this target's first
// run found an out-of-range vertex handle written through in read_binary_vertex_chunk), and rota
// does not parse OM itself; docs/deformers.md says that .om input must be trusted.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <rota/interop/openmesh.hpp>
#include <string>
#include <string_view>

#include "deform/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
    const std::string ext = extensions[data[0] % 4];
    const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    rota_deform::mesh_t mesh;
    if (const auto problem = rota_deform::read_mesh_from_memory(bytes, ext, mesh, (data[0] / 4) % 2 == 1)) {
        if (problem->empty()) {
            std::fprintf(stderr, "fuzz_mesh_read: a failed read without a message\n");
            std::abort();
        }
        return 0;
    }
    for (const auto f : mesh.faces())
        for (const auto v : f.vertices())
            if (!v.is_valid() || static_cast<std::size_t>(v.idx()) >= mesh.n_vertices()) {
                std::fprintf(stderr, "fuzz_mesh_read: a face names vertex %d of %zu\n", v.idx(), mesh.n_vertices());
                std::abort();
            }
    rota::deform(mesh, rota::chain(rota::twist<double>{{0.0, 0.5}}, rota::bend<double>{0.2}));
    (void)rota::barycenter(mesh);
    return 0;
}
