// SPDX-License-Identifier: MIT
// rota_mesh_svg: a shaded picture of meshes as SVG, drawn with rota's camera math only (look_at,
// perspective, project; rota/view/) and a few lines of SVG. scripts/demo uses it to show the results
// of rota-deform --demo.
//
//   rota_mesh_svg [--up x|y|z] MESH...   writes MESH with the extension .svg next to each, prints the paths
//   rota_mesh_svg --help
//
// All meshes of one call share one camera (framing their common bounding sphere, looking from the
// front-right and above the up axis), so the pictures compare. Faces are flat-shaded by the mesh's
// vertex normals (for rota-deform's output, the normals carried by the Jacobian) with a key light,
// a fill light and a sky-and-ground ambient term, painted back to front; faces turned away from the
// camera are culled. Errors print one line and exit with 1 (a file) or 2 (the command line).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <rota/interop/openmesh.hpp>
#include <rota/rota.hpp>

#include "common/cli.hpp"
#include "common/mesh_io.hpp"
#include "common/up_axis.hpp"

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

// One camera for meshes whose points lie in the sphere (centre, radius): from the front-right and
// above, in the frame where the mesh's up axis is z (`up` turns the mesh's coordinates into it), so
// the camera's direction and up vector are that frame's, turned back.
camera frame(const vec3d& centre, double radius, const rota::quatd& up) {
    const double fovy = rota::radians(30.0);
    const double azimuth = rota::radians(-55.0), elevation = rota::radians(20.0);
    const double distance = 1.15 * radius / std::sin(fovy / 2);
    const vec3d direction{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                          std::sin(elevation)};
    const rota::quatd down = rota::conjugate(up);
    camera c;
    c.view =
        rota::look_at(centre + rota::rotate(down, direction) * distance, centre, rota::rotate(down, vec3d{0, 0, 1}));
    c.projection = rota::perspective(fovy, width / height, 0.1 * distance, distance + 2 * radius);
    return c;
}

// The shade of a face with view-space unit normal n, in [0, 1]: a key light from the upper left in
// front of the camera, a fill light from the right, and an ambient term brighter for faces turned up
// on screen, so that the sides the key light grazes stay readable.
double shade(const vec3d& n) {
    const vec3d key = rota::normalize(vec3d{-0.5, 0.7, 0.6}), fill = rota::normalize(vec3d{0.8, -0.1, 0.45});
    const double ambient = 0.2 + 0.12 * (0.5 + 0.5 * n.y);
    return std::min(1.0, ambient + 0.6 * std::max(0.0, rota::dot(n, key)) + 0.28 * std::max(0.0, rota::dot(n, fill)));
}

struct face_picture {
    double depth;  // view-space z of the centroid: more negative is farther
    std::vector<rota::vec2d> points;
    double shade;
};

// The shaded faces of `m` seen by `cam`, back to front.
std::vector<face_picture> draw(const mesh_t& m, const camera& cam) {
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
        pic.shade = shade(n);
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

constexpr const char* usage_text =
    "usage: rota_mesh_svg [--up x|y|z] MESH...\n"
    "\n"
    "Writes a shaded SVG picture of each MESH (.off .obj .ply .stl .om) next to it (the extension\n"
    "replaced by .svg), all seen by one camera that frames them together, and prints the paths.\n"
    "\n"
    "  --up x|y|z   the meshes' up axis (default: guessed from their common bounding box: the smallest\n"
    "               extent of a flat mesh, the largest if it is y or z and clearly the longest, else z\n"
    "               for STL and y for the other formats)\n"
    "  --help       this text\n"
    "exit status: 0 success, 1 a file could not be read or written, 2 a bad command line\n";

struct options {
    std::optional<rota::deform_axis> up;
    std::vector<std::string> meshes;
};

options parse_options(const std::vector<std::string>& args) {
    options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--help" || args[i] == "-h") {
            std::cout << usage_text;
            std::exit(0);
        } else if (args[i] == "--up") {
            if (i + 1 >= args.size()) rota_apps::usage_error("--up needs a value");
            o.up = rota_apps::parse_axis(args[++i], "--up");
        } else if (args[i].size() > 1 && args[i][0] == '-') {
            rota_apps::usage_error("unknown option '" + args[i] + "' (rota_mesh_svg --help lists the options)");
        } else {
            o.meshes.push_back(args[i]);
        }
    }
    if (o.meshes.empty()) rota_apps::usage_error("no MESH given (rota_mesh_svg --help shows the usage)");
    return o;
}

mesh_t read(const std::string& path) {
    mesh_t m;
    m.request_vertex_normals();
    m.request_face_normals();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (const auto problem = rota_apps::read_mesh(m, path, opt))
        throw rota_apps::failure{1, "cannot read '" + path + "': " + *problem};
    if (!opt.check(OpenMesh::IO::Options::VertexNormal)) m.update_normals();
    return m;
}

// --up, or the guess from the meshes' common box, said on stdout.
rota::deform_axis up_axis(const options& o, const vec3d& extent) {
    if (o.up) return *o.up;
    const rota_apps::up_guess g = rota_apps::guess_up(extent, rota_apps::extension_of(o.meshes[0]));
    std::cout << "rota_mesh_svg: up axis " << rota_apps::axis_name(g.axis) << " (a guess, " << g.reason
              << "; --up x|y|z sets it)\n";
    return g.axis;
}

int run(const std::vector<std::string>& args) {
    const options o = parse_options(args);
    std::vector<mesh_t> meshes;
    vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const std::string& path : o.meshes) {
        meshes.push_back(read(path));
        for (auto v : meshes.back().vertices()) {
            lo = rota::min(lo, rota::from_openmesh(meshes.back().point(v)));
            hi = rota::max(hi, rota::from_openmesh(meshes.back().point(v)));
        }
    }
    const rota::quatd up = rota_apps::to_z_up(up_axis(o, hi - lo));
    const camera cam = frame((lo + hi) * 0.5, std::max(rota::length(hi - lo) * 0.5, 1e-6), up);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const std::filesystem::path svg = std::filesystem::path(o.meshes[i]).replace_extension(".svg");
        const std::string title = std::filesystem::path(o.meshes[i]).stem().string();
        if (!write_svg(svg.string(), title, draw(meshes[i], cam)))
            throw rota_apps::failure{1, "cannot write '" + svg.string() + "'"};
        std::cout << "rota_mesh_svg: wrote " << svg.string() << "\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    omerr().disable();
    omout().disable();
    omlog().disable();
    return rota_apps::run_reporting_errors("rota_mesh_svg",
                                           [&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
}
