// SPDX-License-Identifier: MIT
// rota-deform: Barr's twist, taper and bend and the Gaussian local translation (docs/lecture.md)
// applied to a mesh file, with normals carried by the Jacobian (rota/deform/, rota/interop/openmesh.hpp).
//
//   rota-deform INPUT OUTPUT [operation...]     read, deform (operations in the order given), write
//   rota-deform --demo OUTDIR                    a subdivided bar, and one result per deformer
//   rota-deform --help
//
// Formats: OFF, OBJ, PLY, STL and OM (OpenMesh's own), chosen by the file extension. docs/deformers.md
// explains every option. Errors print one line to stderr and exit with 2 (bad command line), 1 (a
// file could not be read or written) or 3 (the result has a coordinate or normal that the output
// cannot hold: NaN, or beyond the 32-bit floats OpenMesh writes). OUTPUT is written to a temporary
// file in its directory and renamed only when complete, so a failed run never leaves a partial
// OUTPUT behind, and OUTPUT may be INPUT (it is read whole first).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <rota/interop/openmesh.hpp>
#include <rota/rota.hpp>

#include "common/cli.hpp"
#include "common/meshes.hpp"
#include "mesh_io.hpp"

namespace {

namespace fs = std::filesystem;

using rota_deform::mesh_t;
using vec3 = rota::vec3d;

constexpr const char* usage_text =
    "usage: rota-deform INPUT OUTPUT [operation...]\n"
    "       rota-deform --demo OUTDIR\n"
    "\n"
    "Reads INPUT, applies the operations in the order given and writes OUTPUT with vertex normals\n"
    "carried through the deformation by its Jacobian. Formats by extension: .off .obj .ply .stl .om\n"
    "(STL keeps one normal per triangle; polygons are triangulated for it).\n"
    "\n"
    "operations (angles in degrees):\n"
    "  --twist DEG    twist about the axis: 0 at the lower bound, DEG at the upper one\n"
    "  --taper S      scale the cross-section: 1 at the lower bound, S at the upper one\n"
    "  --bend DEG     bend by DEG in total over the bounds, about the origin, toward the next\n"
    "                 axis (z bends toward x, x toward y, y toward z; a negative DEG the other way)\n"
    "  --pivot-bend DEG the lecture's bend: every point turns about the line through the origin\n"
    "                 perpendicular to the axis and the bend direction, by an angle growing from 0\n"
    "                 at the origin to DEG over the bounds (the same angles as --bend; not Barr's bend)\n"
    "  --gaussian CX,CY,CZ:TX,TY,TZ:SIGMA\n"
    "                 q = p + exp(-|p - c|^2 / sigma^2) t, sigma > 0\n"
    "  (outside the bounds, twist, taper and both bends continue rigidly)\n"
    "settings for the next operation only (before it):\n"
    "  --axis x|y|z     the deformation axis (default z)\n"
    "  --bounds LO,HI   where along the axis it acts, LO < HI (default: the mesh's extent)\n"
    "  --origin X,Y,Z   the axis passes through it; the bend's centre (default: the centre of the\n"
    "                   mesh's bounding box at that point)\n"
    "\n"
    "OUTPUT is written to a temporary file in its directory, then renamed over OUTPUT: a failed run\n"
    "leaves OUTPUT as it was, and OUTPUT may be INPUT (INPUT is read whole first; a link is followed).\n"
    "Nothing is written when a coordinate or normal of the result is NaN or beyond what the output's\n"
    "32-bit floats hold.\n"
    "\n"
    "--demo OUTDIR writes a subdivided 1 x 1 x 4 bar and its twist, taper, bend, pivot bend,\n"
    "Gaussian and twist-then-bend deformations as OBJ files into OUTDIR.\n"
    "exit status: 0 success, 1 a file could not be read or written, 2 a bad command line,\n"
    "3 the result is not finite (nothing written)\n";

using rota_apps::failure;
using rota_apps::usage_error;
[[noreturn]] void file_error(const std::string& message) {
    throw failure{1, message};
}

// ---- parsing ------------------------------------------------------------------------------------------

using rota_apps::parse_list;
using rota_apps::parse_number;
using rota_apps::parse_vec3;

enum class op_kind { twist, taper, bend, pivot_bend, gaussian };

struct operation {
    op_kind kind = op_kind::twist;
    double amount = 0;  // degrees (twist, bends) or the scale (taper)
    rota::deform_axis axis = rota::deform_axis::z;
    std::optional<std::pair<double, double>> bounds{};
    std::optional<vec3> origin{};
    vec3 center{}, translation{};  // gaussian
    double sigma = 1;
    std::string text;  // the option as given ("--taper 0.5"), for messages

    static operation of(op_kind kind, double amount = 0) {
        operation op;
        op.kind = kind;
        op.amount = amount;
        return op;
    }
};

struct settings {
    std::optional<rota::deform_axis> axis;
    std::optional<std::pair<double, double>> bounds;
    std::optional<vec3> origin;
    [[nodiscard]] bool any() const { return axis || bounds || origin; }
};

operation parse_gaussian(const std::string& text) {
    const rota::local_translate<double> d = rota_apps::parse_gaussian(text, "--gaussian");
    operation op = operation::of(op_kind::gaussian);
    op.center = d.center;
    op.translation = d.translation;
    op.sigma = d.sigma;
    return op;
}

std::vector<operation> parse_operations(const std::vector<std::string>& args, std::size_t first) {
    std::vector<operation> ops;
    settings pending;
    for (std::size_t i = first; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) usage_error(arg + " needs a value");
            return args[++i];
        };
        if (arg == "--axis") {
            pending.axis = rota_apps::parse_axis(value(), "--axis");
        } else if (arg == "--bounds") {
            const std::vector<double> b = parse_list(value(), 2, "--bounds");
            if (!(b[0] < b[1])) usage_error("--bounds: LO must be less than HI, got " + args[i]);
            pending.bounds = std::make_pair(b[0], b[1]);
        } else if (arg == "--origin") {
            pending.origin = parse_vec3(value(), "--origin");
        } else if (arg == "--twist" || arg == "--taper" || arg == "--bend" || arg == "--pivot-bend") {
            operation op = operation::of(arg == "--twist"        ? op_kind::twist
                                         : arg == "--taper"      ? op_kind::taper
                                         : arg == "--pivot-bend" ? op_kind::pivot_bend
                                                                 : op_kind::bend);
            op.amount = parse_number(value(), arg);
            op.text = arg + " " + args[i];
            op.axis = pending.axis.value_or(rota::deform_axis::z);
            op.bounds = pending.bounds;
            op.origin = pending.origin;
            pending = {};
            ops.push_back(op);
        } else if (arg == "--gaussian") {
            if (pending.any()) usage_error("--axis, --bounds and --origin do not apply to --gaussian");
            ops.push_back(parse_gaussian(value()));
            ops.back().text = arg + " " + args[i];
        } else if (arg.size() > 1 && arg[0] == '-') {
            usage_error("unknown option '" + arg + "' (rota-deform --help lists the options)");
        } else {
            usage_error("unexpected argument '" + arg + "' (INPUT and OUTPUT come first)");
        }
    }
    if (pending.any()) usage_error("--axis, --bounds or --origin given after the last operation");
    return ops;
}

// ---- files ------------------------------------------------------------------------------------------------

using rota_apps::extension_of;

void check_format(const std::string& path, const char* role) {
    const std::string ext = extension_of(path);
    if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".om")
        usage_error(std::string(role) + " '" + path + "': unsupported format '" + ext +
                    "' (use .off, .obj, .ply, .stl or .om)");
}

using rota_apps::quiet_openmesh;

mesh_t read_input(const std::string& path, bool triangulate) {
    mesh_t m;
    if (const auto problem = rota_deform::read_mesh_file(path, m, triangulate))
        file_error("cannot read '" + path + "': " + *problem);
    return m;
}

// Where OUTPUT's bytes go: the file a symbolic link points to (the link stays), else OUTPUT.
fs::path output_target(const std::string& path) {
    std::error_code ec;
    const fs::path target(path);
    if (fs::is_symlink(target, ec) && fs::exists(target, ec)) {
        const fs::path resolved = fs::canonical(target, ec);
        if (!ec) return resolved;
    }
    return target;
}

// Writes `m` to `temp` as OpenMesh writes the format of `ext`; false when that fails.
bool write_mesh_file(const mesh_t& m, const fs::path& temp, const std::string& ext) {
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (ext == ".stl") opt = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::FaceNormal;
    if (ext == ".om") opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::FaceNormal;
    bool ok = false;
    {
        quiet_openmesh quiet;
        ok = OpenMesh::IO::write_mesh(m, temp.string(), opt, 17);
    }
    std::error_code ec;
    const auto size = fs::file_size(temp, ec);
    return ok && !ec && size > 0;
}

// Writes to a temporary file in OUTPUT's directory, then renames it over OUTPUT: OUTPUT is complete
// or untouched (and keeps its permissions). OUTPUT may be INPUT, which was read whole before.
void write_output(const mesh_t& m, const std::string& path) {
    const fs::path target = output_target(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) file_error("cannot write '" + path + "': no such directory '" + dir.string() + "'");
    if (fs::is_directory(target, ec)) file_error("cannot write '" + path + "': it is a directory");
    const std::string ext = extension_of(path);
    const fs::path temp =
        dir / ("." + target.stem().string() + ".rota-deform-" + std::to_string(std::random_device{}()) + ext);
    if (!write_mesh_file(m, temp, ext)) {
        fs::remove(temp, ec);
        file_error("cannot write '" + path + "'");
    }
    if (fs::exists(target, ec)) fs::permissions(temp, fs::status(target, ec).permissions(), ec);
    fs::rename(temp, target, ec);
    if (ec) {
        fs::remove(temp, ec);
        file_error("cannot write '" + path + "': " + ec.message());
    }
}

// ---- finite output ------------------------------------------------------------------------------------------

// OpenMesh writes 32-bit floats: a value that is NaN or beyond FLT_MAX would be written as nan or inf.
bool writable(const OpenMesh::Vec3d& v) {
    for (std::size_t c = 0; c < 3; ++c)
        if (!(std::fabs(v[c]) <= static_cast<double>(FLT_MAX))) return false;
    return true;
}

std::string shown(const OpenMesh::Vec3d& v) {
    std::ostringstream s;
    s.precision(6);
    s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
    return s.str();
}

// What the first value of `m` that the output cannot hold is, or nothing.
std::optional<std::string> unwritable_value(const mesh_t& m) {
    for (auto v : m.vertices()) {
        if (!writable(m.point(v))) return "vertex " + std::to_string(v.idx()) + " at " + shown(m.point(v));
        if (m.has_vertex_normals() && !writable(m.normal(v)))
            return "the normal " + shown(m.normal(v)) + " of vertex " + std::to_string(v.idx());
    }
    if (m.has_face_normals())
        for (auto f : m.faces())
            if (!writable(m.normal(f)))
                return "the normal " + shown(m.normal(f)) + " of face " + std::to_string(f.idx());
    return std::nullopt;
}

// ---- the deformations ---------------------------------------------------------------------------------------

std::pair<vec3, vec3> bounding_box(const mesh_t& m) {
    vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (auto v : m.vertices()) {
        const vec3 p = rota::from_openmesh(m.point(v));
        lo = rota::min(lo, p);
        hi = rota::max(hi, p);
    }
    return {lo, hi};
}

const char* axis_name(rota::deform_axis a) {
    return a == rota::deform_axis::x ? "x" : (a == rota::deform_axis::y ? "y" : "z");
}

void apply(mesh_t& m, const operation& op) {
    if (op.kind == op_kind::gaussian) {
        const rota::local_translate<double> d = rota::gaussian_translate(op.center, op.translation, op.sigma);
        if (!rota::is_fold_free(d))
            std::cerr << "rota-deform: warning: --gaussian folds the surface over: |t| = "
                      << rota::length(d.translation) << " >= sigma sqrt(e/2) = " << rota::fold_free_limit(d) << "\n";
        rota::deform(m, d);
        return;
    }
    const auto [box_lo, box_hi] = bounding_box(m);
    const std::size_t s = static_cast<std::size_t>(op.axis);
    const vec3 origin = op.origin.value_or((box_lo + box_hi) * 0.5);
    const double lo = op.bounds ? op.bounds->first : box_lo[s];
    const double hi = op.bounds ? op.bounds->second : box_hi[s];
    if (!(lo < hi))
        usage_error(std::string("the mesh has no extent along ") + axis_name(op.axis) + " (" + std::to_string(lo) +
                    "); give --bounds LO,HI");
    // The library's bounds and profiles are relative to the origin along the axis.
    const double lo_rel = lo - origin[s], hi_rel = hi - origin[s];
    switch (op.kind) {
        case op_kind::twist:
            rota::deform(m, rota::twist<double>{rota::ramp(lo_rel, 0.0, hi_rel, rota::radians(op.amount)), op.axis,
                                                origin, lo_rel, hi_rel});
            break;
        case op_kind::taper:
            rota::deform(
                m, rota::taper<double>{rota::ramp(lo_rel, 1.0, hi_rel, op.amount), op.axis, origin, lo_rel, hi_rel});
            break;
        case op_kind::pivot_bend: {
            // The same angle profile as --bend: 0 at the origin, rate * s, DEG in total over the bounds.
            const double rate = rota::rate_from_total(rota::radians(op.amount), lo_rel, hi_rel);
            rota::deform(m, rota::pivot_bend<double>{{0.0, rate}, op.axis, op.axis, origin, lo_rel, hi_rel});
            break;
        }
        default: {
            const rota::bend<double> b{rota::rate_from_total(rota::radians(op.amount), lo_rel, hi_rel),
                                       op.axis,
                                       op.axis,
                                       origin,
                                       lo_rel,
                                       hi_rel};
            rota::deform(m, b);
            break;
        }
    }
}

// Applies the operations in order, and refuses (status 3) a result that the output cannot hold,
// naming the first operation that produced it.
void apply_all(mesh_t& m, const std::vector<operation>& ops, const std::string& input) {
    auto check = [&](const std::string& what) {
        if (const auto bad = unwritable_value(m))
            throw failure{3, what + " gives " + *bad + ": not a finite 32-bit float; nothing written"};
    };
    check("INPUT '" + input + "'");
    for (const operation& op : ops) {
        apply(m, op);
        check(op.text);
    }
}

// ---- the demo -------------------------------------------------------------------------------------------------

void run_demo(const std::string& outdir) {
    std::error_code ec;
    fs::create_directories(outdir, ec);
    if (!fs::is_directory(outdir, ec)) file_error("cannot create the directory '" + outdir + "'");
    const mesh_t bar = rota_apps::make_bar<mesh_t>(8);
    auto twist_op = [](double deg) { return operation::of(op_kind::twist, deg); };
    const operation taper_op = operation::of(op_kind::taper, 0.35);
    const operation bend_op = operation::of(op_kind::bend, 90);
    const operation pivot_bend_op = operation::of(op_kind::pivot_bend, 90);
    operation gauss_op = operation::of(op_kind::gaussian);
    gauss_op.center = {0.5, 0, 1};
    gauss_op.translation = {0.5, 0, 0};
    gauss_op.sigma = 0.6;
    const std::vector<std::pair<std::string, std::vector<operation>>> results = {
        {"bar", {}},
        {"twist", {twist_op(180)}},
        {"taper", {taper_op}},
        {"bend", {bend_op}},
        {"pivot_bend", {pivot_bend_op}},
        {"gaussian", {gauss_op}},
        {"twist_bend", {twist_op(90), bend_op}},
    };
    for (const auto& [name, ops] : results) {
        mesh_t m = bar;
        for (const operation& op : ops) apply(m, op);
        const std::string path = (fs::path(outdir) / (name + ".obj")).string();
        write_output(m, path);
        std::cout << "rota-deform: wrote " << path << " (" << m.n_vertices() << " vertices, " << m.n_faces()
                  << " faces)\n";
    }
}

int run(const std::vector<std::string>& args) {
    if (args.empty()) usage_error("missing INPUT and OUTPUT (rota-deform --help shows the usage)");
    if (args[0] == "--help" || args[0] == "-h") {
        std::cout << usage_text;
        return 0;
    }
    if (args[0] == "--demo") {
        if (args.size() != 2) usage_error("--demo takes exactly one argument, the output directory");
        run_demo(args[1]);
        return 0;
    }
    if (args[0].size() > 1 && args[0][0] == '-')
        usage_error("unknown option '" + args[0] + "' (rota-deform --help lists the options)");
    if (args.size() < 2) usage_error("missing OUTPUT (rota-deform --help shows the usage)");
    if (args[1].size() > 1 && args[1][0] == '-') usage_error("missing OUTPUT before '" + args[1] + "'");
    check_format(args[0], "INPUT");
    check_format(args[1], "OUTPUT");
    const std::vector<operation> ops = parse_operations(args, 2);
    mesh_t m = read_input(args[0], extension_of(args[1]) == ".stl");
    apply_all(m, ops, args[0]);
    write_output(m, args[1]);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    omerr().disable();
    omout().disable();
    omlog().disable();
    return rota_apps::run_reporting_errors("rota-deform",
                                           [&] { return run(std::vector<std::string>(argv + 1, argv + argc)); });
}
