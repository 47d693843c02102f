// SPDX-License-Identifier: MIT
// The viewer's tests: runs rota-viewer (--screenshot) and checks the pictures with stb_image.
//
//   rota_viewer_check --viewer EXE --out DIR --data DIR SCENARIO [--update]
//
// Scenarios (each prints what it checked and exits 0, or names the failure and exits 1):
//   errors       bad options, unreadable meshes, an unwritable PNG, no display: one line on stderr,
//                the documented exit status, no picture (needs no display)
//   screenshots  the default bar, a twisted, tapered and bent one, the cylinder with a Gaussian drag
//                and a loaded OFF file: none of them blank
//   camera       two camera poses of the same scene give different pictures
//   up           a y-up OBJ column stands when its up axis is guessed, and lies with --up x
//   compare      the comparison shows the four trails, each in its own colour in its own column
//   reference    a known scene matches tests/data/viewer_reference.png within the tolerance below
//                (--update rewrites the reference instead)
//   no_gl33      a driver limited to OpenGL 3.0 (MESA_GL_VERSION_OVERRIDE) gives one line and status 3
// All but `errors` need a display: CMake runs them under xvfb-run.
#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string viewer, out_dir, data_dir;
int failures = 0;

void check(bool ok, const std::string& what) {
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << "\n";
    if (!ok) ++failures;
}

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct result {
    int status;
    std::string err;
};

// Runs the viewer with `args` (after `prefix`, e.g. an environment change), stderr captured.
result run(const std::vector<std::string>& args, const std::string& prefix = "") {
    const std::string err_file = out_dir + "/stderr.txt";
    std::string cmd = prefix + quote(viewer);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " >/dev/null 2>" + quote(err_file);
    const int raw = std::system(cmd.c_str());
    std::ifstream in(err_file);
    std::stringstream err;
    err << in.rdbuf();
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128, err.str()};
}

struct image {
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;
    [[nodiscard]] const unsigned char* at(int x, int y) const {
        return rgb.data() +
               (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
    }
};

image load(const std::string& path) {
    image im;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &im.w, &im.h, &channels, 3);
    if (!data) return {};
    im.rgb.assign(data, data + static_cast<std::size_t>(im.w) * static_cast<std::size_t>(im.h) * 3);
    stbi_image_free(data);
    return im;
}

int channel_diff(const unsigned char* a, const unsigned char* b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Renders one picture; true when the viewer succeeded and the PNG loads with the asked size.
image shot(const std::string& name, std::vector<std::string> args, int w, int h) {
    const std::string path = out_dir + "/" + name + ".png";
    fs::remove(path);
    args.insert(args.end(), {"--size", std::to_string(w) + "x" + std::to_string(h), "--screenshot", path});
    const result r = run(args);
    image im = load(path);
    check(r.status == 0 && im.w == w && im.h == h,
          name + ": rendered " + std::to_string(w) + "x" + std::to_string(h) +
              (r.status == 0 ? "" : " (status " + std::to_string(r.status) + ": " + r.err + ")"));
    return im;
}

// The fraction of pixels that differ from the top-left (background) pixel by more than 24 levels.
double coverage(const image& im) {
    if (im.rgb.empty()) return 0;
    std::size_t n = 0;
    for (int y = 0; y < im.h; ++y)
        for (int x = 0; x < im.w; ++x) n += channel_diff(im.at(x, y), im.at(0, 0)) > 24;
    return static_cast<double>(n) / (static_cast<double>(im.w) * im.h);
}

void scenario_errors() {
    const std::string png = out_dir + "/error.png";
    const std::string bad_off = out_dir + "/bad.off";
    std::ofstream(bad_off) << "OFF\n3 1 0\n0 0 0\n1 0 0\n";  // a vertex and the face are missing
    const std::string point_off = out_dir + "/point.off";
    std::ofstream(point_off) << "OFF\n3 1 0\n1 1 1\n1 1 1\n1 1 1\n3 0 1 2\n";  // no extent
    struct error_case {
        std::vector<std::string> args;
        int status;
        std::string needle, prefix;
    };
    const std::vector<error_case> cases = {
        {{"--frobnicate"}, 2, "unknown option '--frobnicate'", ""},
        {{"--twist", "abc"}, 2, "--twist: 'abc' is not a finite number", ""},
        {{"--size", "100"}, 2, "--size: expected WxH", ""},
        {{"--mode", "sideways"}, 2, "--mode: expected view or compare", ""},
        {{"--camera", "1"}, 2, "--camera: expected 2 or 3 comma-separated numbers", ""},
        {{"--up", "w"}, 2, "--up: expected x, y or z", ""},
        {{"--screenshot", out_dir + "/x.jpg"}, 2, "must end in .png", ""},
        {{"a.obj", "b.obj"}, 2, "unexpected argument 'b.obj'", ""},
        {{out_dir + "/missing.obj", "--screenshot", png}, 1, "missing.obj': no such file", ""},
        {{bad_off, "--screenshot", png}, 1, "bad.off': ", ""},
        {{point_off, "--screenshot", png}, 1, "point.off': all its vertices are at the same point", ""},
        {{"--screenshot", out_dir + "/no/such/dir/x.png"}, 1, "no such directory", ""},
        {{"--screenshot", png}, 3, "cannot open a window", "env -u DISPLAY -u WAYLAND_DISPLAY "},
    };
    for (const auto& c : cases) {
        fs::remove(png);
        const result r = run(c.args, c.prefix);
        const bool one_line = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
        std::string shown;
        for (const auto& a : c.args) shown += " " + a;
        check(r.status == c.status && one_line && r.err.rfind("rota-viewer: error: ", 0) == 0 &&
                  r.err.find(c.needle) != std::string::npos && !fs::exists(png),
              c.prefix + "rota-viewer" + shown + " -> status " + std::to_string(r.status) + ": " +
                  r.err.substr(0, r.err.size() ? r.err.size() - 1 : 0));
    }
}

void scenario_screenshots() {
    const std::string off = out_dir + "/tetra.off";
    std::ofstream(off) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const std::vector<std::pair<std::string, std::vector<std::string>>> scenes = {
        {"bar", {}},
        {"deformed", {"--twist", "120", "--taper", "0.5", "--bend", "60"}},
        {"cylinder", {"--shape", "cylinder", "--gaussian", "0.5,0,1:0.6,0,0:0.6", "--orbit", "--tilt", "40"}},
        {"tetra", {off}},
    };
    for (const auto& [name, args] : scenes) {
        const double c = coverage(shot(name, args, 160, 120));
        check(c > 0.05, name + ": not blank (" + std::to_string(100 * c) + " % of the pixels are not background)");
    }
}

// The box of the lit mesh's pixels (brighter than the background, 28..36, and the floor grid, at
// most 92): its width and height.
std::pair<int, int> content_size(const image& im) {
    int x0 = im.w, x1 = -1, y0 = im.h, y1 = -1;
    for (int y = 0; y < im.h; ++y)
        for (int x = 0; x < im.w; ++x)
            if (im.at(x, y)[0] > 110) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    return {x1 - x0 + 1, y1 - y0 + 1};
}

// A y-up column (an OBJ, 0.6 x 3 x 0.6): guessed y-up, it stands (taller than wide on screen, and
// framed: inside the picture); told --up x, it lies (seen from the side: theta = 90).
void scenario_up() {
    const std::string obj = out_dir + "/column.obj";
    std::ofstream(obj) << "v -0.3 0 -0.3\nv 0.3 0 -0.3\nv 0.3 0 0.3\nv -0.3 0 0.3\n"
                          "v -0.3 3 -0.3\nv 0.3 3 -0.3\nv 0.3 3 0.3\nv -0.3 3 0.3\n"
                          "f 1 2 3 4\nf 8 7 6 5\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n";
    const auto [sw, sh] = content_size(shot("up_guessed", {obj, "--no-text", "--camera", "0,80"}, 240, 160));
    check(sh > 2 * sw && sh < 150, "guessed y-up: the column stands (" + std::to_string(sw) + " x " +
                                       std::to_string(sh) + " pixels) and is framed");
    const auto [lw, lh] = content_size(shot("up_x", {obj, "--no-text", "--up", "x", "--camera", "90,80"}, 240, 160));
    check(lw > 2 * lh && lw < 230,
          "--up x: the column lies (" + std::to_string(lw) + " x " + std::to_string(lh) + " pixels)");
}

void scenario_camera() {
    const image a = shot("camera_a", {"--twist", "90", "--camera", "30,60,9"}, 160, 120);
    const image b = shot("camera_b", {"--twist", "90", "--camera", "150,100,9"}, 160, 120);
    std::size_t n = 0;
    if (a.w == b.w && a.h == b.h && !a.rgb.empty())
        for (int y = 0; y < a.h; ++y)
            for (int x = 0; x < a.w; ++x) n += channel_diff(a.at(x, y), b.at(x, y)) > 32;
    const double f = a.rgb.empty() ? 0 : static_cast<double>(n) / (a.w * a.h);
    check(f > 0.05, "the two camera poses differ in " + std::to_string(100 * f) + " % of the pixels (> 5 %)");
}

// The compare mode's colours (scene.hpp's method_color, lit): which method a pixel shows, or -1.
int method_of(const unsigned char* p) {
    const int r = p[0], g = p[1], b = p[2];
    if (r > 90 && r > 2 * g && r > 2 * b) return 0;                                           // red: matrix lerp
    if (g > 90 && 2 * g > 3 * r && 2 * g > 3 * b) return 1;                                   // green: Euler lerp
    if (b > 100 && 2 * b > 3 * r && 4 * b > 5 * g) return 2;                                  // blue: slerp
    if (r > 90 && 10 * g > 5 * r && 10 * g < 9 * r && 10 * b < 4 * r && g > 2 * b) return 3;  // gold: affine
    return -1;
}

void scenario_compare() {
    const image im = shot("compare", {"--mode", "compare", "--no-text"}, 480, 320);
    if (im.rgb.empty()) return;
    // The columns are at x = -6.3, -2.1, 2.1, 6.3 seen from the front: each in its quarter of the picture
    // (the perspective puts their centres at about 16, 39, 61 and 84 % of the width).
    const int bounds[5] = {0, im.w * 27 / 100, im.w / 2, im.w * 73 / 100, im.w};
    const char* names[4] = {"matrix lerp (red)", "Euler lerp (green)", "slerp (blue)", "interpolate_affine (gold)"};
    for (int k = 0; k < 4; ++k) {
        std::size_t count[4] = {};
        for (int y = 0; y < im.h; ++y)
            for (int x = bounds[k]; x < bounds[k + 1]; ++x) {
                const int m = method_of(im.at(x, y));
                if (m >= 0) ++count[m];
            }
        const double area = static_cast<double>(bounds[k + 1] - bounds[k]) * im.h;
        std::size_t others = 0;
        for (int m = 0; m < 4; ++m)
            if (m != k) others += count[m];
        check(static_cast<double>(count[k]) > 0.01 * area && others * 20 < count[k],
              std::string(names[k]) + ": " + std::to_string(count[k]) +
                  " pixels of its colour in its column (> 1 %), " + std::to_string(others) +
                  " of the others' (< 5 % of that)");
    }
}

// The tolerance: llvmpipe renders the same scene bit for bit on one machine, and rota's arithmetic is
// the same in every build (no FMA contraction on baseline x86-64), so the pictures normally match
// exactly. Another Mesa version or CPU (llvmpipe's SIMD width) may rasterise and antialias edge pixels
// differently and round the shading by a level: at most 1 % of the pixels may differ by more than 24
// levels (about the silhouette and grid lines of this scene, ~2 % of its pixels), and the mean
// difference must stay below 1 level per channel (a changed light, colour or camera moves it by far more).
void scenario_reference(bool update) {
    const std::string ref_path = data_dir + "/viewer_reference.png";
    const image im =
        shot("reference", {"--twist", "120", "--taper", "0.6", "--camera", "35,68,8.5", "--no-text"}, 240, 160);
    if (im.rgb.empty()) return;
    if (update) {
        check(stbi_write_png(ref_path.c_str(), im.w, im.h, 3, im.rgb.data(), im.w * 3) != 0, "wrote " + ref_path);
        return;
    }
    const image ref = load(ref_path);
    check(ref.w == im.w && ref.h == im.h, "the reference " + ref_path + " loads with the same size");
    if (ref.w != im.w || ref.h != im.h) return;
    std::size_t big = 0;
    double sum = 0;
    for (int y = 0; y < im.h; ++y)
        for (int x = 0; x < im.w; ++x) {
            const unsigned char *a = im.at(x, y), *b = ref.at(x, y);
            big += channel_diff(a, b) > 24;
            for (int c = 0; c < 3; ++c) sum += std::abs(a[c] - b[c]);
        }
    const double n = static_cast<double>(im.w) * im.h;
    check(static_cast<double>(big) <= 0.01 * n && sum / (3 * n) < 1.0,
          "matches the reference: " + std::to_string(big) +
              " pixels off by > 24 levels (<= " + std::to_string(static_cast<int>(0.01 * n)) + "), mean difference " +
              std::to_string(sum / (3 * n)) + " levels (< 1)");
}

void scenario_no_gl33() {
    const std::string png = out_dir + "/gl30.png";
    fs::remove(png);
    const result r = run({"--screenshot", png}, "env MESA_GL_VERSION_OVERRIDE=3.0 ");
    const bool one_line = !r.err.empty() && r.err.find('\n') == r.err.size() - 1;
    check(
        r.status == 3 && one_line && r.err.find("no OpenGL 3.3 core context") != std::string::npos && !fs::exists(png),
        "an OpenGL 3.0 driver -> status " + std::to_string(r.status) + ": " + r.err);
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenario;
    bool update = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--viewer" && i + 1 < argc)
            viewer = argv[++i];
        else if (a == "--out" && i + 1 < argc)
            out_dir = argv[++i];
        else if (a == "--data" && i + 1 < argc)
            data_dir = argv[++i];
        else if (a == "--update")
            update = true;
        else
            scenario = a;
    }
    if (viewer.empty() || out_dir.empty() || data_dir.empty() || scenario.empty()) {
        std::cerr << "usage: rota_viewer_check --viewer EXE --out DIR --data DIR SCENARIO [--update]\n";
        return 2;
    }
    out_dir += "/" + scenario;
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    std::cout << "rota_viewer_check " << scenario << " (pictures in " << out_dir << ")\n";
    if (scenario == "errors")
        scenario_errors();
    else if (scenario == "screenshots")
        scenario_screenshots();
    else if (scenario == "up")
        scenario_up();
    else if (scenario == "camera")
        scenario_camera();
    else if (scenario == "compare")
        scenario_compare();
    else if (scenario == "reference")
        scenario_reference(update);
    else if (scenario == "no_gl33")
        scenario_no_gl33();
    else {
        std::cerr << "rota_viewer_check: unknown scenario '" << scenario << "'\n";
        return 2;
    }
    std::cout << (failures ? "FAILED: " + std::to_string(failures) + " check(s)\n" : "all checks passed\n");
    return failures ? 1 : 0;
}
