// SPDX-License-Identifier: MIT
// rota_mesh_svg: a shaded picture of meshes as SVG, drawn with rota's camera math only (look_at,
// perspective, project; rota/camera.hpp) and a few lines of SVG. scripts/demo uses it to show the
// results of rota-deform --demo.
//
//   rota_mesh_svg MESH...     writes MESH with the extension .svg next to each, and prints the paths
//
// All meshes of one call share one camera (framing their common bounding sphere, looking from the
// front-right and above, z up), so the pictures compare. Faces are flat-shaded by the mesh's vertex
// normals (for rota-deform's output, the normals carried by the Jacobian), painted back to front;
// faces turned away from the camera are culled. Errors print one line and exit with 1.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <rota/interop/openmesh.hpp>
#include <rota/rota.hpp>
#include <string>
#include <vector>

namespace {

struct traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using mesh_t = OpenMesh::PolyMesh_ArrayKernelT<traits>;
using rota::vec3d;

constexpr double width = 640, height = 640;

struct camera {
    rota::mat4d view, projection;
    rota::vec4d viewport{0, 0, width, height};
};

// One camera for meshes whose points lie in the sphere (centre, radius).
camera frame(const vec3d& centre, double radius) {
    const double fovy = rota::radians(30.0);
    const double azimuth = rota::radians(-55.0), elevation = rota::radians(20.0);
    const double distance = 1.15 * radius / std::sin(fovy / 2);
    const vec3d direction{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                          std::sin(elevation)};
    camera c;
    c.view = rota::look_at(centre + direction * distance, centre, vec3d{0, 0, 1});
    c.projection = rota::perspective(fovy, width / height, 0.1 * distance, distance + 2 * radius);
    return c;
}

struct face_picture {
    double depth;  // view-space z of the centroid: more negative is farther
    std::vector<rota::vec2d> points;
    double shade;
};

// The shaded faces of `m` seen by `cam`, back to front.
std::vector<face_picture> draw(const mesh_t& m, const camera& cam) {
    // A light from the upper left, slightly in front of the camera (view space).
    const vec3d light = rota::normalize(vec3d{-0.5, 0.7, 0.6});
    const rota::mat3d view_rotation = rota::linear_part(cam.view);
    std::vector<face_picture> faces;
    for (auto f : m.faces()) {
        face_picture pic{0, {}, 0};
        vec3d centroid{}, normal{};
        double count = 0;
        for (auto v : f.vertices()) {
            const vec3d p = rota::from_openmesh(m.point(v));
            const vec3d win = rota::project(p, cam.view, cam.projection, cam.viewport);
            pic.points.push_back({win.x, height - win.y});  // SVG's y points down
            centroid += p;
            normal += rota::from_openmesh(m.normal(v));
            count += 1;
        }
        // Back-face culling by the winding on screen (counter-clockwise in y-up window coordinates
        // faces the camera; in SVG's y-down coordinates the sign flips).
        double area = 0;
        for (std::size_t i = 0; i < pic.points.size(); ++i) {
            const rota::vec2d a = pic.points[i], b = pic.points[(i + 1) % pic.points.size()];
            area += a.x * b.y - b.x * a.y;
        }
        if (area >= 0) continue;
        const vec3d n = rota::normalize(view_rotation * normal);
        pic.depth = rota::transform_point(cam.view, centroid / count).z;
        pic.shade = 0.22 + 0.78 * std::max(0.0, rota::dot(n, light));
        faces.push_back(pic);
    }
    std::sort(faces.begin(), faces.end(),
              [](const face_picture& a, const face_picture& b) { return a.depth < b.depth; });
    return faces;
}

bool write_svg(const std::string& path, const std::string& title, const std::vector<face_picture>& faces) {
    std::ofstream out(path);
    if (!out) return false;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"#f7f7f4\"/>\n"
        << "<g stroke-width=\"0.35\" stroke-linejoin=\"round\">\n";
    char buffer[64];
    for (const face_picture& f : faces) {
        const int r = static_cast<int>(std::lround(70 + 150 * f.shade)),
                  g = static_cast<int>(std::lround(95 + 140 * f.shade)),
                  b = static_cast<int>(std::lround(140 + 110 * f.shade));
        out << "<polygon fill=\"rgb(" << r << ',' << g << ',' << b << ")\" stroke=\"rgb(" << r / 2 << ',' << g / 2
            << ',' << b / 2 << ")\" points=\"";
        for (const rota::vec2d& p : f.points) {
            std::snprintf(buffer, sizeof buffer, "%.2f,%.2f ", p.x, p.y);
            out << buffer;
        }
        out << "\"/>\n";
    }
    out << "</g>\n<text x=\"16\" y=\"30\" font-family=\"sans-serif\" font-size=\"18\" fill=\"#333\">" << title
        << "</text>\n<text x=\"16\" y=\"" << height - 14
        << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#777\">rota: look_at, perspective, project; normals "
           "carried by the Jacobian</text>\n</svg>\n";
    return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
    omerr().disable();
    omout().disable();
    omlog().disable();
    if (argc < 2) {
        std::cerr << "rota_mesh_svg: error: usage: rota_mesh_svg MESH...\n";
        return 1;
    }
    std::vector<mesh_t> meshes;
    vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int i = 1; i < argc; ++i) {
        mesh_t m;
        m.request_vertex_normals();
        m.request_face_normals();
        OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
        if (!OpenMesh::IO::read_mesh(m, argv[i], opt) || m.n_vertices() == 0) {
            std::cerr << "rota_mesh_svg: error: cannot read '" << argv[i] << "'\n";
            return 1;
        }
        if (!opt.check(OpenMesh::IO::Options::VertexNormal)) m.update_normals();
        for (auto v : m.vertices()) {
            lo = rota::min(lo, rota::from_openmesh(m.point(v)));
            hi = rota::max(hi, rota::from_openmesh(m.point(v)));
        }
        meshes.push_back(std::move(m));
    }
    const vec3d centre = (lo + hi) * 0.5;
    const camera cam = frame(centre, std::max(rota::length(hi - lo) * 0.5, 1e-6));
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path svg = std::filesystem::path(argv[i]).replace_extension(".svg");
        const std::string title = std::filesystem::path(argv[i]).stem().string();
        if (!write_svg(svg.string(), title, draw(meshes[static_cast<std::size_t>(i - 1)], cam))) {
            std::cerr << "rota_mesh_svg: error: cannot write '" << svg.string() << "'\n";
            return 1;
        }
        std::cout << "rota_mesh_svg: wrote " << svg.string() << "\n";
    }
    return 0;
}
