// SPDX-License-Identifier: MIT
// Command-line parsing shared by the tools: finite numbers, comma-separated lists, 3-vectors, axes
// and the Gaussian local translation "CX,CY,CZ:TX,TY,TZ:SIGMA" (docs/lecture.md). A bad value
// throws usage_failure with a one-line message naming the option; the programs print it and exit
// with status 2. run_reporting_errors turns every failure into that one line and an exit status.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <rota/core/vec.hpp>
#include <rota/rota.hpp>

namespace rota_apps {

struct usage_failure {
    std::string message;
};
[[noreturn]] inline void usage_error(const std::string& message) {
    throw usage_failure{message};
}

// Any other failure to report: one line, and the exit status.
struct failure {
    int status;
    std::string message;
};

// The programs' main: runs run(), and reports what it throws as "PROGRAM: error: ..." on stderr with
// its exit status (2 for a bad command line, 1 for files and memory unless the failure says otherwise).
template <class Run>
int run_reporting_errors(const char* program, Run&& run) {
    try {
        return run();
    } catch (const usage_failure& f) {
        std::cerr << program << ": error: " << f.message << "\n";
        return 2;
    } catch (const failure& f) {
        std::cerr << program << ": error: " << f.message << "\n";
        return f.status;
    } catch (const std::bad_alloc&) {
        std::cerr << program << ": error: out of memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return 1;
    }
}

inline double parse_number(const std::string& text, const std::string& what) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if (text.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        usage_error(what + ": '" + text + "' is not a finite number");
    return value;
}

// `min_count` to `max_count` comma-separated finite numbers.
inline std::vector<double> parse_list(const std::string& text, std::size_t min_count, std::size_t max_count,
                                      const std::string& what) {
    std::vector<double> values;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        values.push_back(parse_number(text.substr(start, comma - start), what));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() < min_count || values.size() > max_count) {
        const std::string count =
            std::to_string(min_count) + (max_count > min_count ? " or " + std::to_string(max_count) : std::string());
        usage_error(what + ": expected " + count + " comma-separated numbers, got '" + text + "'");
    }
    return values;
}

inline std::vector<double> parse_list(const std::string& text, std::size_t count, const std::string& what) {
    return parse_list(text, count, count, what);
}

inline rota::vec3d parse_vec3(const std::string& text, const std::string& what) {
    const std::vector<double> v = parse_list(text, 3, what);
    return {v[0], v[1], v[2]};
}

inline rota::deform_axis parse_axis(const std::string& v, const std::string& what) {
    if (v == "x" || v == "X") return rota::deform_axis::x;
    if (v == "y" || v == "Y") return rota::deform_axis::y;
    if (v == "z" || v == "Z") return rota::deform_axis::z;
    usage_error(what + ": expected x, y or z, got '" + v + "'");
}

// "CX,CY,CZ:TX,TY,TZ:SIGMA" (sigma > 0): the centre c, translation t and sigma of
// q = p + exp(-|p - c|^2 / sigma^2) t.
inline rota::local_translate<double> parse_gaussian(const std::string& text, const std::string& what) {
    const std::size_t a = text.find(':');
    const std::size_t b = a == std::string::npos ? a : text.find(':', a + 1);
    if (b == std::string::npos || text.find(':', b + 1) != std::string::npos)
        usage_error(what + ": expected CX,CY,CZ:TX,TY,TZ:SIGMA, got '" + text + "'");
    rota::local_translate<double> d;
    d.center = parse_vec3(text.substr(0, a), what + " centre");
    d.translation = parse_vec3(text.substr(a + 1, b - a - 1), what + " translation");
    d.sigma = parse_number(text.substr(b + 1), what + " sigma");
    if (!(d.sigma > 0)) usage_error(what + ": sigma must be > 0, got " + text.substr(b + 1));
    return d;
}

}  // namespace rota_apps
