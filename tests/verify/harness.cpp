// SPDX-License-Identifier: MIT
// tests/verify/harness.cpp: rota_verify's runner: options, the families' runs, the report.
//
//   rota_verify [--cases N] [--seed S] [--type float|double|long-double|all] [--family NAME]...
//               [--report FILE] [--list] [--quiet]
// Runs every registered family (or those whose name contains one of the --family strings) with N
// cases each (default 10^4) per type (default float and double), prints one line per family and
// type, a summary table and "N failed"; exit status 0 when nothing failed. --report writes every
// measurement as tab-separated values (scripts/verify turns them into docs/accuracy.md).
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "harness.hpp"

namespace rota_verify {

namespace {
template <class T>
std::string hex_literal(T x, const char* suffix, const char* type) {
    if (std::isnan(x))
        return std::string(std::signbit(x) ? "-" : "") + "std::numeric_limits<" + type + ">::quiet_NaN()";
    if (std::isinf(x)) return std::string(x < 0 ? "-" : "") + "std::numeric_limits<" + type + ">::infinity()";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%La%s", static_cast<long double>(x), suffix);
    // %La of a float or double value prints its exact value; the suffix rounds nothing.
    return buffer;
}
}  // namespace

std::string lit(float x) {
    return hex_literal(x, "f", "float");
}
std::string lit(double x) {
    return hex_literal(x, "", "double");
}
std::string lit(long double x) {
    return hex_literal(x, "L", "long double");
}

const char* name_of(matrix_kind k) {
    static const char* const names[] = {"random",    "conditioned", "rank2",         "rank1",      "scaled",
                                        "subnormal", "huge",        "near_rotation", "reflection", "diagonal"};
    return names[static_cast<int>(k)];
}

// ---- rng ----------------------------------------------------------------------------------------------

rng::rng(std::uint64_t seed) noexcept {
    for (auto& s : s_) {  // splitmix64 (Vigna)
        std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        s = z ^ (z >> 31);
    }
}
std::uint64_t rng::next() noexcept {
    const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}
double rng::log_uniform(double lo, double hi) noexcept {
    return std::exp(uniform(std::log(lo), std::log(hi)));
}
double rng::normal() noexcept {
    double a = uniform();
    while (a == 0) a = uniform();
    return std::sqrt(-2 * std::log(a)) * std::cos(6.283185307179586 * uniform());
}

// ---- context --------------------------------------------------------------------------------------------

std::vector<family>& registry() {
    static std::vector<family> families;
    return families;
}
std::vector<measurement>& results() {
    static std::vector<measurement> all;
    return all;
}

context* current_context = nullptr;
void on_rota_assert(const char* expression, const char* message, const char* file, int line) noexcept {
    const std::string what = std::string("rota precondition check failed: ") + message + " (" + expression + ", " +
                             file + ":" + std::to_string(line) + ")";
    if (current_context)
        current_context->precondition_failed(what);
    else
        std::cout << what << "\n";
}

context::context(const std::string& family, const char* type, std::uint64_t cases, std::uint64_t seed)
    : family_(family), type_(type), cases_(cases), rng_(seed) {}

measurement& context::slot(const char* function, const char* unit, long double bound) {
    std::vector<measurement>& all = results();
    for (const std::size_t i : slots_)
        if (all[i].function == function && all[i].unit == unit) return all[i];
    all.push_back({family_, function, unit, type_, bound, bound, 0, 0, 0, ""});
    slots_.push_back(all.size() - 1);
    return all.back();
}

std::string context::number(long double x) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.3Lg", x);
    return buffer;
}

void context::fail(const std::string& what, const std::string& input) {
    if (failed_) return;
    failed_ = true;
    std::cout << "FAILED " << family_ << " <" << type_ << "> case " << case_ << ": " << what << "\n  input: " << input
              << "\n";
}

}  // namespace rota_verify

// ---- main -------------------------------------------------------------------------------------------------

namespace {

struct options {
    std::uint64_t cases = 10000;
    std::uint64_t seed = 0x726f7461ull;  // "rota"
    bool floats = true, doubles = true, long_doubles = false;
    std::vector<std::string> filters;
    std::string report;
    bool list = false, quiet = false;
};

[[noreturn]] void usage(const char* problem) {
    std::cerr << "rota_verify: " << problem
              << "\nusage: rota_verify [--cases N] [--seed S] [--type float|double|long-double|all] "
                 "[--family NAME]... [--report FILE] [--list] [--quiet]\n";
    std::exit(2);
}

options parse(int argc, char** argv) {
    options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(("missing value after " + a).c_str());
            return argv[++i];
        };
        if (a == "--cases") {
            const std::string v = value();
            char* end = nullptr;
            const double n = std::strtod(v.c_str(), &end);
            if (*end != '\0' || !(n >= 1) || n > 1e12) usage("--cases takes a number >= 1 (1e6 is fine)");
            o.cases = static_cast<std::uint64_t>(n);
        } else if (a == "--seed") {
            o.seed = std::strtoull(value().c_str(), nullptr, 0);
        } else if (a == "--type") {
            const std::string v = value();
            o.floats = v == "float" || v == "all";
            o.doubles = v == "double" || v == "all";
            o.long_doubles = v == "long-double" || v == "all";
            if (!o.floats && !o.doubles && !o.long_doubles) usage("--type is float, double, long-double or all");
        } else if (a == "--family") {
            o.filters.push_back(value());
        } else if (a == "--report") {
            o.report = value();
        } else if (a == "--list") {
            o.list = true;
        } else if (a == "--quiet") {
            o.quiet = true;
        } else {
            usage(("unknown argument " + a).c_str());
        }
    }
    return o;
}

bool selected(const options& o, const std::string& name) {
    if (o.filters.empty()) return true;
    return std::any_of(o.filters.begin(), o.filters.end(),
                       [&](const std::string& f) { return name.find(f) != std::string::npos; });
}

// A seed per family and type, so that adding a family does not change the others' inputs.
std::uint64_t seed_of(std::uint64_t seed, const std::string& family, const char* type) {
    std::uint64_t h = 1469598103934665603ull ^ seed;  // FNV-1a
    for (const char c : family + "/" + type) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h;
}

struct run_summary {
    std::string family, type;
    std::uint64_t cases;
    bool failed;
    double seconds;
};

}  // namespace

int main(int argc, char** argv) {
    using namespace rota_verify;
    const options o = parse(argc, argv);
    std::vector<family> families = registry();
    std::sort(families.begin(), families.end(), [](const family& a, const family& b) { return a.name < b.name; });
    if (o.list) {
        for (const family& f : families) std::cout << f.name << ": " << f.covers << "\n";
        return 0;
    }
    std::vector<run_summary> runs;
    const auto start = std::chrono::steady_clock::now();
    for (const family& f : families) {
        if (!selected(o, f.name)) continue;
        const std::pair<void (*)(context&), const char*> by_type[] = {
            {o.floats ? f.run_float : nullptr, "float"},
            {o.doubles ? f.run_double : nullptr, "double"},
            {o.long_doubles ? f.run_long_double : nullptr, "long double"}};
        for (const auto& [run, type] : by_type) {
            if (!run) continue;
            const std::uint64_t n =
                std::string(type) == "long double" ? std::max<std::uint64_t>(o.cases / 100, 100) : o.cases;
            context c(f.name, type, n, seed_of(o.seed, f.name, type));
            const auto t0 = std::chrono::steady_clock::now();
            current_context = &c;
            run(c);
            current_context = nullptr;
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            runs.push_back({f.name, type, c.cases_run(), c.failed(), s});
            if (!o.quiet)
                std::printf("%-24s %-11s %10" PRIu64 " cases %s %7.2f s\n", f.name.c_str(), type, c.cases_run(),
                            c.failed() ? "FAILED" : "ok    ", s);
            std::fflush(stdout);
        }
    }
    if (runs.empty()) usage("no family matches");

    // The summary: per family and type, the measurement closest to its bound.
    std::printf("\n%-24s %-11s %10s %8s  %s\n", "family", "type", "cases", "failures",
                "worst error relative to its bound (function: error / bound unit)");
    std::size_t failed = 0;
    std::uint64_t total = 0;
    for (const run_summary& r : runs) {
        const measurement* worst = nullptr;
        long double worst_ratio = -1;
        for (const measurement& m : results()) {
            if (m.family != r.family || m.type != r.type || m.cases == 0) continue;
            const long double ratio = m.worst_ratio;
            if (ratio > worst_ratio) worst_ratio = ratio, worst = &m;
        }
        std::string note = "(properties only)";
        if (worst)
            note = worst->function + ": " + context::number(worst->worst_ratio * 100) + "% of its bound (max " +
                   context::number(worst->worst) + " " + worst->unit + ")";
        std::printf("%-24s %-11s %10" PRIu64 " %8d  %s\n", r.family.c_str(), r.type.c_str(), r.cases, r.failed ? 1 : 0,
                    note.c_str());
        failed += r.failed ? 1 : 0;
        total += r.cases;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.report.empty()) {
        std::ofstream out(o.report);
        out << "family\tfunction\tunit\ttype\tcases\tbound\tbound_max\tworst\tworst_ratio\tworst_input\n";
        for (const measurement& m : results())
            out << m.family << "\t" << m.function << "\t" << m.unit << "\t" << m.type << "\t" << m.cases << "\t"
                << context::number(m.bound) << "\t" << context::number(m.bound_max) << "\t" << context::number(m.worst)
                << "\t" << context::number(m.worst_ratio) << "\t" << m.worst_input << "\n";
        if (!out) std::cerr << "rota_verify: cannot write " << o.report << "\n";
    }
    std::printf("\nrota_verify: %zu families x types, %" PRIu64 " cases in %.1f s: %zu failed\n", runs.size(), total,
                seconds, failed);
    return failed == 0 ? 0 : 1;
}
