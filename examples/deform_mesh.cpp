// SPDX-License-Identifier: MIT
// Deforming one mesh: OpenMesh reads it, rota twists it and then bends it (Barr's deformers, along
// z through the centre of its bounding box), rota's interop header carries the normals through the
// deformation by its Jacobian, and OpenMesh writes the result.
//
//   rota_deform_mesh IN OUT      e.g. rota_deform_mesh examples/data/bar.off twisted.obj
//
// (examples/data/bar.off is Barr's test bar [-0.5, 0.5]^2 x [-2, 2] in 2 x 2 x 8 squares.) The tool
// rota-deform (apps/deform) does the same with options, checks its input and refuses bad output.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <iostream>
#include <rota/interop/openmesh.hpp>
#include <rota/rota.hpp>

// Points and normals in double precision (OpenMesh's default is float).
struct traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using mesh = OpenMesh::PolyMesh_ArrayKernelT<traits>;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: rota_deform_mesh IN OUT\n";
        return 2;
    }
    mesh m;
    m.request_vertex_normals();
    m.request_face_normals();
    if (!OpenMesh::IO::read_mesh(m, argv[1]) || m.n_vertices() == 0) {
        std::cerr << "rota_deform_mesh: cannot read " << argv[1] << "\n";
        return 1;
    }
    m.update_normals();  // the rest shape's normals, which the deformation then carries

    // The extent along z: the deformers act between lo and hi, measured from the origin below.
    rota::vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (auto v : m.vertices()) {
        lo = rota::min(lo, rota::from_openmesh(m.point(v)));
        hi = rota::max(hi, rota::from_openmesh(m.point(v)));
    }
    const rota::vec3d origin = (lo + hi) * 0.5;
    const double z0 = lo.z - origin.z, z1 = hi.z - origin.z;
    const auto z = rota::deform_axis::z;

    // A twist from 0 at the bottom to 90 degrees at the top, then a bend of 60 degrees in total
    // toward x. chain(a, b) applies a first; deform() moves the points and the normals (cof(J) n).
    const rota::twist<double> twist{rota::ramp(z0, 0.0, z1, rota::radians(90.0)), z, origin, z0, z1};
    const rota::bend<double> bend{rota::rate_from_total(rota::radians(60.0), z0, z1), z, z, origin, z0, z1};
    rota::deform(m, rota::chain(twist, bend));

    if (!OpenMesh::IO::write_mesh(m, argv[2], OpenMesh::IO::Options::VertexNormal)) {
        std::cerr << "rota_deform_mesh: cannot write " << argv[2] << "\n";
        return 1;
    }
    std::cout << "rota_deform_mesh: " << m.n_vertices() << " vertices twisted and bent into " << argv[2] << "\n";
    return 0;
}
