// SPDX-License-Identifier: MIT
// rota-viewer's command line (options.hpp).
#include "options.hpp"

#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "common/cli.hpp"
#include "common/mesh_io.hpp"

namespace rota_viewer {

const char* const usage_text =
    "usage: rota-viewer [MESH] [options]\n"
    "\n"
    "Shows MESH (.off .obj .ply .stl .om; default: the built-in bar) with rota's cameras and\n"
    "deformers, or the comparison of interpolations (--mode compare). Press H in the window for\n"
    "the keys.\n"
    "\n"
    "options:\n"
    "  --shape bar|cylinder     the built-in mesh when no MESH is given (default bar)\n"
    "  --mode view|compare      what to show (default view)\n"
    "  --up x|y|z               the mesh's up axis (default: guessed from its bounding box: the\n"
    "                           smallest extent of a flat mesh, the largest of a long one, else z\n"
    "                           for STL and y for the other formats; the built-in meshes are z-up)\n"
    "  --camera THETA,PHI[,DIST]  orbit angles in degrees about the up axis (theta = 0 looks at the\n"
    "                           front, phi = 0 from above) and the distance to the mesh's centre\n"
    "                           (default: the whole mesh in view)\n"
    "  --orbit                  start with the orbit (spherical) camera instead of the arcball\n"
    "  --tilt DEG               turn the model by DEG about (1, 1, 0): a badly oriented shape\n"
    "  --twist DEG, --taper S, --bend DEG   the deformers, as rota-deform's (0 at the lower bound,\n"
    "                           DEG or S at the upper one)\n"
    "  --axis x|y|z             their axis, in the mesh's coordinates (default z)\n"
    "  --bounds LO,HI           where along the axis they act (default: the mesh's extent)\n"
    "  --gaussian CX,CY,CZ:TX,TY,TZ:SIGMA   a Gaussian drag q = p + exp(-|p-c|^2/sigma^2) t\n"
    "  --size WxH               window or picture size in pixels (default 960x640)\n"
    "  --no-text                no labels or help on screen\n"
    "  --screenshot FILE.png    render one frame to FILE.png and exit\n"
    "  --help                   this text\n"
    "exit status: 0 success, 1 a file could not be read or written, 2 a bad command line,\n"
    "3 no display or no OpenGL 3.3\n";

const char* const help_text =
    "left drag: rotate   right drag or shift+left: pan   wheel: zoom   Home: reset camera\n"
    "A: trackball / Shoemake arcball   C: constraint axes (none, camera, body)   I: incremental\n"
    "O: orbit camera (theta, phi; no roll)   K: tilt the model (a badly oriented shape)\n"
    "ctrl+left drag on the surface: Gaussian drag   ctrl+wheel: its radius   L: fold-free drags\n"
    "T / shift+T: twist +-15   P / shift+P: taper -+0.1   B / shift+B: bend +-15   X: axis\n"
    "[ ]: move the lower bound   shift+[ ]: the upper bound   R: reset the deformers\n"
    "M: view / compare mode   space: animate the comparison   S: save a PNG   H: this help   Esc: quit";

namespace {

using rota_apps::usage_error;

camera_pose parse_camera(const std::string& value) {
    const std::vector<double> c = rota_apps::parse_list(value, 2, 3, "--camera");
    camera_pose pose{c[0], c[1], {}};
    if (c.size() == 3) {
        if (!(c[2] > 0)) usage_error("--camera: the distance must be > 0, got " + value);
        pose.distance = c[2];
    }
    return pose;
}

std::pair<int, int> parse_size(const std::string& v) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream in(v);
    if (!(in >> w >> x >> h) || x != 'x' || in >> extra || w < 16 || h < 16 || w > 8192 || h > 8192)
        usage_error("--size: expected WxH with 16 <= W, H <= 8192, got '" + v + "'");
    return {w, h};
}

using setter = std::function<void(options&, const std::string& value, const std::string& name)>;

// The options that take a value, by name.
const std::map<std::string, setter>& value_options() {
    using rota_apps::parse_number;
    static const std::map<std::string, setter> table = {
        {"--shape",
         [](options& o, const std::string& v, const std::string&) {
             if (v != "bar" && v != "cylinder") usage_error("--shape: expected bar or cylinder, got '" + v + "'");
             o.shape = v;
         }},
        {"--mode",
         [](options& o, const std::string& v, const std::string&) {
             if (v != "view" && v != "compare") usage_error("--mode: expected view or compare, got '" + v + "'");
             o.mode = v == "view" ? view_mode::view : view_mode::compare;
         }},
        {"--camera", [](options& o, const std::string& v, const std::string&) { o.camera = parse_camera(v); }},
        {"--up", [](options& o, const std::string& v, const std::string& n) { o.up = rota_apps::parse_axis(v, n); }},
        {"--tilt", [](options& o, const std::string& v, const std::string& n) { o.tilt_deg = parse_number(v, n); }},
        {"--twist",
         [](options& o, const std::string& v, const std::string& n) { o.deform.twist_deg = parse_number(v, n); }},
        {"--taper",
         [](options& o, const std::string& v, const std::string& n) { o.deform.taper = parse_number(v, n); }},
        {"--bend",
         [](options& o, const std::string& v, const std::string& n) { o.deform.bend_deg = parse_number(v, n); }},
        {"--axis",
         [](options& o, const std::string& v, const std::string& n) { o.deform.axis = rota_apps::parse_axis(v, n); }},
        {"--bounds",
         [](options& o, const std::string& v, const std::string& n) {
             const std::vector<double> b = rota_apps::parse_list(v, 2, n);
             if (!(b[0] < b[1])) usage_error("--bounds: LO must be less than HI, got " + v);
             o.bounds = std::make_pair(b[0], b[1]);
         }},
        {"--gaussian", [](options& o, const std::string& v,
                          const std::string& n) { o.deform.drags.push_back(rota_apps::parse_gaussian(v, n)); }},
        {"--size",
         [](options& o, const std::string& v, const std::string&) { std::tie(o.width, o.height) = parse_size(v); }},
        {"--screenshot",
         [](options& o, const std::string& v, const std::string&) {
             if (rota_apps::extension_of(v) != ".png")
                 usage_error("--screenshot: the file must end in .png, got '" + v + "'");
             o.screenshot = v;
         }},
    };
    return table;
}

// A flag or a MESH; false when `arg` is neither.
bool parse_flag_or_mesh(options& o, const std::string& arg) {
    if (arg == "--help" || arg == "-h") {
        std::cout << usage_text;
        std::exit(0);
    }
    if (arg == "--orbit") {
        o.orbit = true;
    } else if (arg == "--no-text") {
        o.text = false;
    } else if (arg.size() > 1 && arg[0] == '-') {
        return false;
    } else if (o.mesh_path.empty()) {
        o.mesh_path = arg;
    } else {
        usage_error("unexpected argument '" + arg + "' (only one MESH)");
    }
    return true;
}

}  // namespace

options parse_options(const std::vector<std::string>& args) {
    options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const auto option = value_options().find(arg);
        if (option != value_options().end()) {
            if (i + 1 >= args.size()) usage_error(arg + " needs a value");
            option->second(o, args[++i], arg);
        } else if (!parse_flag_or_mesh(o, arg)) {
            usage_error("unknown option '" + arg + "' (rota-viewer --help lists the options)");
        }
    }
    return o;
}

}  // namespace rota_viewer
