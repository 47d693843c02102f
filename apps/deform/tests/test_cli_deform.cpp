// SPDX-License-Identifier: MIT
// Tests of the rota-deform command line (apps/deform): the demo's bar converted to every
// format, each operation and a chain checked point by point and normal by normal against the
// closed-form formulas (computed here in long double, independently of rota's deformers), and every
// error path (a one-line message, the documented exit status, no output file, no temporary left).
#include <sys/wait.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <rota/rota.hpp>

#ifndef ROTA_DEFORM_EXE
#error "ROTA_DEFORM_EXE (the path of rota-deform) must be defined by the build"
#endif

namespace fs = std::filesystem;
using v3 = rota::vec3<long double>;

namespace {

template <class X>
constexpr long double ld(X x) {
    return static_cast<long double>(x);
}

// Higham's gamma_n = n u / (1 - n u) for T's unit roundoff u ("Accuracy and Stability of Numerical
// Algorithms", Lemma 3.1): the relative error bound of n operations in sequence.
template <class T>
constexpr long double gamma(int n) {
    const long double u = static_cast<long double>(std::numeric_limits<T>::epsilon()) / 2;
    return n * u / (1 - n * u);
}

struct traits : OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using mesh_t = OpenMesh::PolyMesh_ArrayKernelT<traits>;

const fs::path scratch = ROTA_CLI_SCRATCH;

struct result {
    int status = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs rota-deform with the arguments (each single-quoted for the shell).
result run(const std::vector<std::string>& args) {
    std::string command = std::string("'") + ROTA_DEFORM_EXE + "'";
    for (const std::string& a : args) command += " '" + a + "'";
    const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    command += " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int raw = std::system(command.c_str());
    result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::string path(const std::string& name) {
    return (scratch / name).string();
}

mesh_t read(const std::string& file) {
    mesh_t m;
    m.request_vertex_normals();
    m.request_face_normals();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    REQUIRE_MESSAGE(OpenMesh::IO::read_mesh(m, file, opt), "cannot read ", file);
    return m;
}

v3 point(const mesh_t& m, int i) {
    const auto p = m.point(m.vertex_handle(static_cast<unsigned>(i)));
    return {ld(p[0]), ld(p[1]), ld(p[2])};
}
v3 normal(const mesh_t& m, int i) {
    const auto n = m.normal(m.vertex_handle(static_cast<unsigned>(i)));
    return {ld(n[0]), ld(n[1]), ld(n[2])};
}

// ---- the formulas, in long double, written out independently of rota's deformers -------------------
//
// Axis a, cross-section (a+1, a+2) (right-handed), bounds [lo, hi] as absolute coordinates along a,
// origin o: the CLI's documented semantics.
struct global_op {
    enum kind_t { twist, taper, bend, pivot_bend } kind;
    long double amount;  // degrees or scale
    int axis;
    long double lo, hi;
    v3 origin;
};
struct gauss_op {
    v3 c, t;
    long double sigma;
};

struct point_and_jacobian {
    v3 q;
    rota::mat3<long double> j;
};

long double clamp_ld(long double s, long double lo, long double hi) {
    return s < lo ? lo : (s > hi ? hi : s);
}
long double& at(v3& v, int i) {
    return v[static_cast<std::size_t>(i)];
}
long double at(const v3& v, int i) {
    return v[static_cast<std::size_t>(i)];
}

point_and_jacobian apply(const global_op& op, const v3& p) {
    const int s = op.axis, u = (s + 1) % 3, w = (s + 2) % 3;
    const long double pi = 3.141592653589793238462643383279502884L;
    const long double z = at(p, s), zh = clamp_ld(z, op.lo, op.hi);
    const bool inside = op.lo <= z && z <= op.hi;
    const long double x = at(p, u) - at(op.origin, u), y = at(p, w) - at(op.origin, w);
    point_and_jacobian r{p, rota::mat3<long double>::identity()};
    auto set = [&](int row, int col, long double value) {
        r.j(static_cast<std::size_t>(row), static_cast<std::size_t>(col)) = value;
    };
    const long double len = op.hi - op.lo;
    if (op.kind == global_op::twist) {
        // theta from 0 at lo to amount at hi (Barr 1984; the Jacobian with theta').
        const long double rate = op.amount * pi / 180 / len, th = rate * (zh - op.lo), dth = inside ? rate : 0;
        const long double c = std::cos(th), sn = std::sin(th);
        at(r.q, u) = at(op.origin, u) + x * c - y * sn;
        at(r.q, w) = at(op.origin, w) + x * sn + y * c;
        set(u, u, c), set(u, w, -sn), set(u, s, -(x * sn + y * c) * dth);
        set(w, u, sn), set(w, w, c), set(w, s, (x * c - y * sn) * dth);
    } else if (op.kind == global_op::taper) {
        // r from 1 at lo to amount at hi (Barr's taper).
        const long double slope = (op.amount - 1) / len, rr = 1 + slope * (zh - op.lo), dr = inside ? slope : 0;
        at(r.q, u) = at(op.origin, u) + rr * x;
        at(r.q, w) = at(op.origin, w) + rr * y;
        set(u, u, rr), set(u, s, dr * x), set(w, w, rr), set(w, s, dr * y);
    } else if (op.kind == global_op::pivot_bend) {
        // The lecture's bend: (length, toward) turned about w through the origin by theta = k y^.
        const long double k = op.amount * pi / 180 / len;
        const long double yb = z - at(op.origin, s), zb = x;
        const long double yh = clamp_ld(yb, op.lo - at(op.origin, s), op.hi - at(op.origin, s));
        const long double th = k * yh, c = std::cos(th), sn = std::sin(th), kh = inside ? k : 0;
        const long double Y = c * yb - sn * zb, Z = sn * yb + c * zb;
        at(r.q, s) = at(op.origin, s) + Y;
        at(r.q, u) = at(op.origin, u) + Z;
        set(s, s, c - Z * kh), set(s, u, -sn), set(u, s, sn + Y * kh), set(u, u, c);
    } else {
        // Barr's bend along s toward u, about w, centre y0 = origin, rate = total / (hi - lo).
        const long double k = op.amount * pi / 180 / len;
        const long double yb = z - at(op.origin, s), zb = x;  // length and toward coordinates
        const long double yh = clamp_ld(yb, op.lo - at(op.origin, s), op.hi - at(op.origin, s));
        const long double th = k * yh, c = std::cos(th), sn = std::sin(th), kh = inside ? k : 0;
        at(r.q, s) = at(op.origin, s) + (-sn * (zb - 1 / k) + c * (yb - yh));
        at(r.q, u) = at(op.origin, u) + (c * (zb - 1 / k) + 1 / k + sn * (yb - yh));
        set(s, s, c * (1 - kh * zb)), set(s, u, -sn), set(u, s, sn * (1 - kh * zb)), set(u, u, c);
    }
    return r;
}

point_and_jacobian apply(const gauss_op& op, const v3& p) {
    const v3 d = p - op.c;
    const long double w = std::exp(-rota::dot(d, d) / (op.sigma * op.sigma));
    return {p + op.t * w,
            rota::mat3<long double>::identity() + rota::outer(op.t, d * (-2 * w / (op.sigma * op.sigma)))};
}

// |float(x) - x_ref| <= half an ulp of float at x, plus the double computation's own error.
long double float_tolerance(long double x, long double scale) {
    const long double ulp = std::ldexp(1.0L, std::ilogb(std::fmax(std::fabs(x), 1e-30L)) - 23);
    return ulp / 2 + gamma<double>(64) * scale;
}

// Checks every vertex (and vertex normal, unless the format has none) of `output` against the
// chain of formulas applied to `input`.
void check_against_formulas(const std::string& input, const std::string& output,
                            const std::vector<std::function<point_and_jacobian(const v3&)>>& chain, bool normals) {
    const mesh_t in = read(input), out = read(output);
    REQUIRE(in.n_vertices() == out.n_vertices());
    long double worst = 0;
    for (int i = 0; i < static_cast<int>(in.n_vertices()); ++i) {
        v3 q = point(in, i);
        const long double scale = rota::length(q) + 4;
        rota::mat3<long double> j = rota::mat3<long double>::identity();
        for (const auto& step : chain) {
            const point_and_jacobian r = step(q);
            q = r.q;
            j = r.j * j;
        }
        const v3 got = point(out, i);
        for (int c = 0; c < 3; ++c) {
            const long double err = std::fabs(at(got, c) - at(q, c)), tol = float_tolerance(at(q, c), scale);
            worst = std::fmax(worst, err / tol);
            CHECK_MESSAGE(err <= tol, output, " vertex ", i, " coordinate ", c, ": ", at(got, c), " vs ", at(q, c));
        }
        if (normals) {
            const v3 n = rota::normalize(rota::cofactor(j) * normal(in, i));
            const v3 gn = normal(out, i);
            for (int c = 0; c < 3; ++c)
                CHECK_MESSAGE(std::fabs(at(gn, c) - at(n, c)) <= float_tolerance(at(n, c), 64), output, " normal ", i);
        }
    }
    MESSAGE(output, ": max error / (half a float ulp) = ", static_cast<double>(worst));
}

// The bounding box of a mesh, as the CLI computes its defaults.
std::pair<v3, v3> box(const mesh_t& m) {
    v3 lo{1e30L, 1e30L, 1e30L}, hi{-1e30L, -1e30L, -1e30L};
    for (int i = 0; i < static_cast<int>(m.n_vertices()); ++i) {
        lo = rota::min(lo, point(m, i));
        hi = rota::max(hi, point(m, i));
    }
    return {lo, hi};
}

void fresh_scratch() {
    static bool done = false;
    if (done) return;
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    done = true;
    omerr().disable();
    omlog().disable();
    omout().disable();
}

// No leftovers of the temp-file-and-rename scheme.
bool has_temporaries(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".rota-deform-") != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("--demo writes the bar and one result per deformer; --help prints the usage") {
    fresh_scratch();
    const result r = run({"--demo", path("demo")});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    for (const char* name : {"bar", "twist", "taper", "bend", "pivot_bend", "gaussian", "twist_bend"}) {
        const std::string file = path(std::string("demo/") + name + ".obj");
        CHECK_MESSAGE(fs::exists(file), file);
        CHECK(r.out.find(file) != std::string::npos);
        CHECK(read(file).n_vertices() == read(path("demo/bar.obj")).n_vertices());
    }
    const result help = run({"--help"});
    CHECK(help.status == 0);
    CHECK(help.out.find("usage: rota-deform INPUT OUTPUT") != std::string::npos);
    CHECK(help.out.find("--gaussian CX,CY,CZ:TX,TY,TZ:SIGMA") != std::string::npos);
}

TEST_CASE("every operation in every format, exact against the formulas") {
    fresh_scratch();
    REQUIRE(run({"--demo", path("demo")}).status == 0);
    const std::string bar = path("demo/bar.obj");
    const mesh_t rest = read(bar);
    const auto [lo, hi] = box(rest);
    const v3 centre = (lo + hi) / 2.0L;
    for (const std::string ext : {"off", "obj", "ply", "stl", "om"}) {
        CAPTURE(ext);
        // The conversion alone (no operation) keeps every coordinate.
        const std::string input = path("bar." + ext);
        REQUIRE(run({bar, input}).status == 0);
        const bool normals = ext != "stl";  // STL has one normal per facet, none per vertex
        // (STL stores triangles: its vertices come back in the order of first use, not OBJ's order.)
        if (ext != "stl") check_against_formulas(bar, input, {}, normals);
        using F = std::function<point_and_jacobian(const v3&)>;
        const auto op = [](global_op g) -> F { return [g](const v3& p) { return apply(g, p); }; };
        const long double zlo = lo.z, zhi = hi.z;
        {
            const std::string output = path("twist." + ext);
            const result r = run({input, output, "--twist", "135"});
            REQUIRE_MESSAGE(r.status == 0, r.err);
            check_against_formulas(input, output, {op({global_op::twist, 135, 2, zlo, zhi, centre})}, normals);
        }
        {
            const std::string output = path("taper." + ext);
            REQUIRE(run({input, output, "--taper", "0.4"}).status == 0);
            check_against_formulas(input, output, {op({global_op::taper, 0.4L, 2, zlo, zhi, centre})}, normals);
        }
        {
            const std::string output = path("bend." + ext);
            REQUIRE(run({input, output, "--bend", "-75"}).status == 0);
            check_against_formulas(input, output, {op({global_op::bend, -75, 2, zlo, zhi, centre})}, normals);
        }
        {
            const std::string output = path("pivot_bend." + ext);
            REQUIRE(run({input, output, "--pivot-bend", "60"}).status == 0);
            check_against_formulas(input, output, {op({global_op::pivot_bend, 60, 2, zlo, zhi, centre})}, normals);
        }
        {
            const std::string output = path("gaussian." + ext);
            REQUIRE(run({input, output, "--gaussian", "0.5,0.1,1:0.4,-0.2,0.3:0.7"}).status == 0);
            const gauss_op g{{0.5L, 0.1L, 1}, {0.4L, -0.2L, 0.3L}, 0.7L};
            check_against_formulas(input, output, {[g](const v3& p) { return apply(g, p); }}, normals);
        }
        {
            // A chain with explicit settings, each for the next operation only: twist about x through
            // (0, 0.1, 0) on [-0.3, 0.4], then a bend with the defaults (axis z, the box of the twisted
            // mesh, which the explicit bounds below reproduce), then the Gaussian.
            const std::string output = path("chain." + ext);
            const result r =
                run({input, output, "--axis", "x", "--bounds", "-0.3,0.4", "--origin", "0,0.1,0", "--twist", "60",
                     "--bounds", "-2,2", "--origin", "0,0,0", "--bend", "45", "--gaussian", "0,0,0:0.1,0.2,0.3:1.5"});
            REQUIRE_MESSAGE(r.status == 0, r.err);
            check_against_formulas(input, output,
                                   {op({global_op::twist, 60, 0, -0.3L, 0.4L, {0, 0.1L, 0}}),
                                    op({global_op::bend, 45, 2, -2, 2, {0, 0, 0}}),
                                    [](const v3& p) {
                                        return apply(gauss_op{{0, 0, 0}, {0.1L, 0.2L, 0.3L}, 1.5L}, p);
                                    }},
                                   normals);
        }
        {
            // Across formats: read this format, write OFF (and the other way for STL's facets).
            const std::string output = path("from_" + ext + ".off");
            REQUIRE(run({input, output, "--axis", "y", "--taper", "1.5"}).status == 0);
            check_against_formulas(input, output, {op({global_op::taper, 1.5L, 1, lo.y, hi.y, centre})}, normals);
        }
    }
}

TEST_CASE("error paths: one line, the exit status, and no output written") {
    fresh_scratch();
    REQUIRE(run({"--demo", path("demo")}).status == 0);
    const std::string bar = path("demo/bar.obj");
    {
        std::ofstream(path("garbage.off")) << "this is not a mesh\n";
        std::ofstream(path("empty.off")) << "";
        std::ofstream(path("truncated.off")) << "OFF\n4 1 0\n0 0 0\n1 0 0\n";
        std::ofstream(path("nan.off")) << "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
        std::ofstream(path("flat.off")) << "OFF\n3 1 0\n0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n";
        std::ofstream(path("out_of_range.off")) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
        std::ofstream(path("huge.off")) << "OFF\n99999999999 1 0\n";
        std::ofstream(path("nan.obj")) << "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        std::ofstream(path("out_of_range.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n";
        std::ofstream(path("truncated.ply"))
            << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n";
        std::ofstream(path("nan.stl"))
            << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
               "endfacet\nendsolid\n";
        std::ofstream(path("short.stl")) << std::string(100, 'x');
        fs::create_directories(path("a_directory.off"));
    }
    struct error_case {
        std::vector<std::string> args;
        int status;
        std::string says;
    };
    const std::string out = path("out.off");
    const std::vector<error_case> cases = {
        {{}, 2, "missing INPUT"},
        {{path("missing.off"), out, "--twist", "10"}, 1, "no such file"},
        {{path("a_directory.off"), out}, 1, "directory"},
        {{path("garbage.off"), out}, 1, "does not start with OFF"},
        {{path("empty.off"), out}, 1, "the file is empty"},
        {{path("truncated.off"), out}, 1, "announces 4 vertices, the file has 2"},
        {{path("nan.off"), out}, 1, "line 3: vertex 0 needs three finite coordinates"},
        {{path("out_of_range.off"), out}, 1, "face 0 refers to vertex '7'"},
        {{path("huge.off"), out}, 1, "announces 99999999999 vertices"},
        {{path("nan.obj"), out}, 1, "line 1: vertex 1 needs three finite coordinates"},
        {{path("out_of_range.obj"), out}, 1, "refers to vertex '-9'"},
        {{path("truncated.ply"), out}, 1, "announces 3 vertex records, the file has 2"},
        {{path("nan.stl"), out}, 1, "line 4: a vertex needs three finite coordinates"},
        {{path("short.stl"), out}, 1, "neither a binary STL"},
        {{path("flat.off"), out, "--twist", "10"}, 2, "no extent along z"},
        {{bar, out, "--twist", "abc"}, 2, "'abc' is not a finite number"},
        {{bar, out, "--twist", "nan"}, 2, "not a finite number"},
        {{bar, out, "--taper", "1e999"}, 2, "not a finite number"},
        {{bar, out, "--bend", ""}, 2, "not a finite number"},
        {{bar, out, "--twist", "10x"}, 2, "not a finite number"},
        {{bar, out, "--twist"}, 2, "--twist needs a value"},
        {{bar, out, "--bounds", "1", "--twist", "3"}, 2, "expected 2 comma-separated numbers"},
        {{bar, out, "--bounds", "2,1", "--twist", "3"}, 2, "LO must be less than HI"},
        {{bar, out, "--origin", "1,2", "--twist", "3"}, 2, "expected 3 comma-separated numbers"},
        {{bar, out, "--axis", "w", "--twist", "3"}, 2, "expected x, y or z"},
        {{bar, out, "--gaussian", "0,0,0:1,0,0:0"}, 2, "sigma must be > 0"},
        {{bar, out, "--gaussian", "0,0,0:1,0,0:-1"}, 2, "sigma must be > 0"},
        {{bar, out, "--gaussian", "0,0,0:1,0,0"}, 2, "expected CX,CY,CZ:TX,TY,TZ:SIGMA"},
        {{bar, out, "--gaussian", "0,0:1,0,0:1"}, 2, "--gaussian centre"},
        {{bar, out, "--axis", "x", "--gaussian", "0,0,0:1,0,0:1"}, 2, "do not apply to --gaussian"},
        {{bar, out, "--twist", "10", "--axis", "x"}, 2, "after the last operation"},
        {{bar, out, "--frobnicate"}, 2, "unknown option '--frobnicate'"},
        {{"--frobnicate"}, 2, "unknown option"},
        {{bar}, 2, "missing OUTPUT"},
        {{bar, out, "stray"}, 2, "unexpected argument 'stray'"},
        {{bar, path("out.xyz")}, 2, "unsupported format '.xyz'"},
        {{path("in.abc"), out}, 2, "unsupported format '.abc'"},
        {{bar, path("no/such/dir/out.off")}, 1, "no such directory"},
        {{"--demo"}, 2, "--demo takes exactly one argument"},
    };
    for (const error_case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        CAPTURE(joined);
        const result r = run(c.args);
        CHECK(r.status == c.status);
        CHECK(r.out.empty());
        // Exactly one line, naming the problem.
        CHECK(r.err.rfind("rota-deform: error: ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_MESSAGE(r.err.find(c.says) != std::string::npos, r.err);
        CHECK_FALSE(fs::exists(out));
        CHECK_FALSE(fs::exists(path("out.xyz")));
        CHECK_FALSE(has_temporaries(scratch));
    }
    // A failed run leaves an existing OUTPUT as it was; a successful one replaces it whole.
    std::ofstream(path("keep.off")) << "keep";
    CHECK(run({bar, path("keep.off"), "--twist", "abc"}).status == 2);
    CHECK(slurp(path("keep.off")) == "keep");
    CHECK(run({path("garbage.off"), path("keep.off")}).status == 1);
    CHECK(slurp(path("keep.off")) == "keep");
    CHECK(run({bar, path("keep.off"), "--twist", "10"}).status == 0);
    CHECK(read(path("keep.off")).n_vertices() == read(bar).n_vertices());
    CHECK_FALSE(has_temporaries(scratch));
    // A fold-over is a warning (one line), not an error.
    const result fold = run({bar, out, "--gaussian", "0,0,0:2,0,0:1"});
    CHECK(fold.status == 0);
    CHECK(fold.err.rfind("rota-deform: warning: ", 0) == 0);
    CHECK(std::count(fold.err.begin(), fold.err.end(), '\n') == 1);
}

namespace {

// A binary little-endian PLY: `nv` vertices as declared in the header, the float coordinates
// `points` and the faces (lists of int indices) as given.
std::string binary_ply(long long nv, const std::vector<float>& points, const std::vector<std::vector<int>>& faces) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
    for (const float f : points) put(&f, sizeof f);
    for (const auto& face : faces) {
        const auto n = static_cast<unsigned char>(face.size());
        put(&n, 1);
        for (const int i : face) put(&i, sizeof i);
    }
    return s;
}

void write_bytes(const std::string& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
}

const std::vector<float> triangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

// The error a run must give: status, one line naming the problem, no output, no temporary.
void check_error(const std::vector<std::string>& args, int status, const std::string& says) {
    fs::remove(path("out.off"));
    const result r = run(args);
    CHECK(r.status == status);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("rota-deform: error: ", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_MESSAGE(r.err.find(says) != std::string::npos, r.err);
    CHECK_FALSE(fs::exists(path("out.off")));
    CHECK_FALSE(has_temporaries(scratch));
}

}  // namespace

TEST_CASE("a PLY header whose counts the file cannot hold is refused before anything is allocated") {
    fresh_scratch();
    // 10^12 vertices claimed by a file of about 200 bytes: refused at once (it once grew to 2.4 GB).
    std::string huge = binary_ply(1000000000000LL, triangle, {{0, 1, 2}});
    huge.resize(200, '\0');
    write_bytes(path("huge.ply"), huge);
    const auto start = std::chrono::steady_clock::now();
    check_error({path("huge.ply"), path("out.off")}, 1, "announces 1000000000000 vertex records, the file has");
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
    // The face count too, and in ASCII files.
    std::string many_faces = binary_ply(3, triangle, {{0, 1, 2}});
    many_faces.replace(many_faces.find("element face 1"), 14, "element face 99999999");
    write_bytes(path("faces.ply"), many_faces);
    check_error({path("faces.ply"), path("out.off")}, 1, "announces 99999999 face records, the file has 13 at most");
    write_bytes(path("huge_ascii.ply"),
                "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
                "property float z\nend_header\n0 0 0\n");
    check_error({path("huge_ascii.ply"), path("out.off")}, 1, "announces 1000000000000 vertex records");
}

TEST_CASE("binary PLY faces with indices out of range or negative are an error, not dropped") {
    fresh_scratch();
    write_bytes(path("good.ply"), binary_ply(3, triangle, {{0, 1, 2}}));
    REQUIRE(run({path("good.ply"), path("good.off")}).status == 0);
    CHECK(read(path("good.off")).n_faces() == 1);
    write_bytes(path("range.ply"), binary_ply(3, triangle, {{0, 1, 2}, {0, 1, 7}}));
    check_error({path("range.ply"), path("out.off")}, 1, "face 1 refers to vertex '7' (there are 3)");
    write_bytes(path("negative.ply"), binary_ply(3, triangle, {{0, -1, 2}}));
    check_error({path("negative.ply"), path("out.off")}, 1, "face 0 refers to vertex '-1' (there are 3)");
    write_bytes(path("short.ply"), binary_ply(3, triangle, {{0, 1, 2}}).substr(0, 190));
    check_error({path("short.ply"), path("out.off")}, 1, "the file");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    write_bytes(path("nan.ply"), binary_ply(3, {0, 0, 0, nan, 0, 0, 0, 1, 0}, {{0, 1, 2}}));
    check_error({path("nan.ply"), path("out.off")}, 1, "vertex 1 needs finite coordinates");
}

TEST_CASE("a result that is not finite is not written (exit status 3)") {
    fresh_scratch();
    REQUIRE(run({"--demo", path("demo")}).status == 0);
    const std::string bar = path("demo/bar.obj");
    // A taper to 1e308: coordinates up to 5e307, beyond the 32-bit floats the file holds (and normals
    // whose cofactors overflow).
    check_error({bar, path("out.off"), "--taper", "1e308"}, 3, "--taper 1e308 gives ");
    check_error({bar, path("out.off"), "--twist", "10", "--taper", "1e308"}, 3, "not a finite 32-bit float");
    check_error({bar, path("out.off"), "--gaussian", "0,0,0:1e39,0,0:1e40"}, 3, "--gaussian 0,0,0:1e39,0,0:1e40 gives");
    // A Gaussian narrower than the squares of doubles: written only when every value is finite (the
    // vertex (0.5, 0, 0) of the bar is its centre, where exp(-0/0) is the trap).
    const result tiny = run({bar, path("tiny.off"), "--gaussian", "0.5,0,0:1,0,0:1e-200"});
    if (tiny.status == 0) {
        const mesh_t m = read(path("tiny.off"));
        for (auto v : m.vertices())
            for (std::size_t c = 0; c < 3; ++c) {
                CHECK(std::isfinite(m.point(v)[c]));
                CHECK(std::isfinite(m.normal(v)[c]));
            }
    } else {
        CHECK(tiny.status == 3);
        CHECK(tiny.err.find("--gaussian 0.5,0,0:1,0,0:1e-200 gives ") != std::string::npos);
        CHECK_FALSE(fs::exists(path("tiny.off")));
    }
    // Text input beyond the floats OpenMesh reads is refused (its OBJ reader dropped such a vertex).
    std::ofstream(path("big.obj")) << "v 1e300 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    check_error({path("big.obj"), path("out.off")}, 1, "line 1: vertex 1 needs three finite coordinates");
}

TEST_CASE("OUTPUT may be INPUT: written through a temporary file and renamed") {
    fresh_scratch();
    REQUIRE(run({"--demo", path("demo")}).status == 0);
    const std::string bar = path("demo/bar.obj");
    REQUIRE(run({bar, path("apart.obj"), "--twist", "90"}).status == 0);
    fs::copy_file(bar, path("inplace.obj"));
    const result r = run({path("inplace.obj"), path("inplace.obj"), "--twist", "90"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(slurp(path("inplace.obj")) == slurp(path("apart.obj")));  // the same bytes as a separate OUTPUT
    CHECK_FALSE(has_temporaries(scratch));
    // A failed run in place leaves INPUT whole.
    const std::string before = slurp(path("inplace.obj"));
    CHECK(run({path("inplace.obj"), path("inplace.obj"), "--taper", "1e308"}).status == 3);
    CHECK(slurp(path("inplace.obj")) == before);
    // Through a symbolic link: the file it points to is replaced, the link stays.
    REQUIRE(run({path("apart.obj"), path("apart_back.obj"), "--twist", "-90"}).status == 0);
    fs::create_symlink(path("inplace.obj"), path("link.obj"));
    CHECK(run({path("link.obj"), path("link.obj"), "--twist", "-90"}).status == 0);
    CHECK(fs::is_symlink(path("link.obj")));
    CHECK(slurp(path("inplace.obj")) == slurp(path("apart_back.obj")));
    // --help says so.
    const result help = run({"--help"});
    CHECK(help.out.find("OUTPUT may be INPUT") != std::string::npos);
}
