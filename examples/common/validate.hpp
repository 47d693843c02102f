// SPDX-License-Identifier: MIT
// A light check of mesh files before OpenMesh reads them. OpenMesh 9's readers accept some broken
// files silently: a truncated OFF repeats its last vertex, "nan" in an OFF or STL becomes
// uninitialised or zero coordinates, an OBJ vertex that does not parse is dropped (and shifts every
// later index). rota-deform and rota-viewer refuse such files with a message naming the line, instead of
// deforming garbage. Checked: OFF, OBJ, ASCII and binary STL, ASCII PLY (counts, finite
// coordinates, face indices in range). Binary PLY, binary OFF and OM are left to OpenMesh.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace rota_examples {

namespace detail {

inline std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line.substr(0, line.find('#')));
    std::vector<std::string> out;
    for (std::string t; in >> t;) out.push_back(t);
    return out;
}

inline bool finite_number(const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    return end != t.c_str() && *end == '\0' && std::isfinite(v);
}

inline bool integer(const std::string& t, long long& value) {
    char* end = nullptr;
    value = std::strtoll(t.c_str(), &end, 10);
    return end != t.c_str() && *end == '\0';
}

inline std::string at_line(std::size_t n) {
    return "line " + std::to_string(n) + ": ";
}

// The lines of a text file, with their numbers, skipping blank and comment-only ones.
struct line_reader {
    std::ifstream in;
    std::size_t number = 0;
    bool next(std::vector<std::string>& out) {
        for (std::string line; std::getline(in, line);) {
            ++number;
            out = tokens(line);
            if (!out.empty()) return true;
        }
        return false;
    }
};

inline std::optional<std::string> check_off(const std::string& path) {
    line_reader r{std::ifstream(path)};
    std::vector<std::string> t;
    if (!r.next(t)) return "the file is empty";
    const std::string& key = t[0];
    if (key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0) return "it does not start with OFF";
    const std::string prefix = key.substr(0, key.size() - 3);
    if (prefix.find_first_of("4n") != std::string::npos) return std::nullopt;  // other dimensions: OpenMesh's call
    std::size_t next_token = 1;
    if (t.size() > 1 && t[1] == "BINARY") return std::nullopt;
    if (t.size() == 1) {
        if (!r.next(t)) return "the header has no vertex and face counts";
        next_token = 0;
    }
    long long nv = 0, nf = 0;
    if (t.size() < next_token + 2 || !integer(t[next_token], nv) || !integer(t[next_token + 1], nf) || nv < 0 || nf < 0)
        return at_line(r.number) + "expected the vertex and face counts";
    for (long long i = 0; i < nv; ++i) {
        if (!r.next(t))
            return "the header announces " + std::to_string(nv) + " vertices, the file has " + std::to_string(i);
        if (t.size() < 3 || !finite_number(t[0]) || !finite_number(t[1]) || !finite_number(t[2]))
            return at_line(r.number) + "vertex " + std::to_string(i) + " needs three finite coordinates";
    }
    for (long long i = 0; i < nf; ++i) {
        if (!r.next(t))
            return "the header announces " + std::to_string(nf) + " faces, the file has " + std::to_string(i);
        long long n = 0;
        if (!integer(t[0], n) || n < 1 || static_cast<long long>(t.size()) < n + 1)
            return at_line(r.number) + "face " + std::to_string(i) + " is incomplete";
        for (long long k = 1; k <= n; ++k) {
            long long index = 0;
            if (!integer(t[static_cast<std::size_t>(k)], index) || index < 0 || index >= nv)
                return at_line(r.number) + "face " + std::to_string(i) + " refers to vertex '" +
                       t[static_cast<std::size_t>(k)] + "' (there are " + std::to_string(nv) + ")";
        }
    }
    return std::nullopt;
}

inline std::optional<std::string> check_obj(const std::string& path) {
    line_reader r{std::ifstream(path)};
    std::vector<std::string> t;
    long long vertices = 0;
    while (r.next(t)) {
        if (t[0] == "v") {
            if (t.size() < 4 || !finite_number(t[1]) || !finite_number(t[2]) || !finite_number(t[3]))
                return at_line(r.number) + "vertex " + std::to_string(vertices + 1) + " needs three finite coordinates";
            ++vertices;
        } else if (t[0] == "f") {
            if (t.size() < 4) return at_line(r.number) + "a face needs at least three vertices";
            for (std::size_t k = 1; k < t.size(); ++k) {
                long long index = 0;
                const std::string first = t[k].substr(0, t[k].find('/'));
                if (!integer(first, index) || index == 0 || index > vertices || index < -vertices)
                    return at_line(r.number) + "the face refers to vertex '" + first + "' (there are " +
                           std::to_string(vertices) + " so far)";
            }
        }
    }
    return std::nullopt;
}

inline std::optional<std::string> check_stl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    const auto size = static_cast<long long>(in.tellg());
    in.seekg(0);
    if (size >= 84) {
        char header[84];
        in.read(header, 84);
        std::uint32_t count = 0;
        for (int b = 3; b >= 0; --b)
            count = (count << 8) | static_cast<unsigned char>(header[80 + b]);  // little endian
        if (size == 84 + 50LL * count) {                                        // binary
            for (std::uint32_t f = 0; f < count; ++f) {
                char facet[50];
                in.read(facet, 50);
                for (int k = 0; k < 12; ++k) {
                    std::uint32_t bits = 0;
                    for (int b = 3; b >= 0; --b) bits = (bits << 8) | static_cast<unsigned char>(facet[4 * k + b]);
                    // IEEE binary32: an exponent of all ones is an infinity or a NaN.
                    if (((bits >> 23) & 0xffu) == 0xffu)
                        return "facet " + std::to_string(f) + " has a non-finite number";
                }
            }
            return std::nullopt;
        }
    }
    line_reader r{std::ifstream(path)};
    std::vector<std::string> t;
    if (!r.next(t) || t[0] != "solid")
        return "neither a binary STL (its size does not match its facet count) nor an ASCII one";
    while (r.next(t))
        if (t[0] == "vertex" && (t.size() != 4 || !finite_number(t[1]) || !finite_number(t[2]) || !finite_number(t[3])))
            return at_line(r.number) + "a vertex needs three finite coordinates";
    return std::nullopt;
}

inline std::optional<std::string> check_ply(const std::string& path) {
    line_reader r{std::ifstream(path)};
    std::vector<std::string> t;
    if (!r.next(t) || t[0] != "ply") return "it does not start with ply";
    struct element {
        std::string name;
        long long count = 0;
        std::vector<std::string> properties;  // names; a list property is "list:<name>"
    };
    std::vector<element> elements;
    bool ascii = false;
    for (;;) {
        if (!r.next(t)) return "the header has no end_header";
        if (t[0] == "end_header") break;
        if (t[0] == "format") ascii = t.size() > 1 && t[1] == "ascii";
        if (t[0] == "element") {
            element e;
            if (t.size() < 3 || !integer(t[2], e.count) || e.count < 0) return at_line(r.number) + "bad element line";
            e.name = t[1];
            elements.push_back(e);
        }
        if (t[0] == "property" && !elements.empty())
            elements.back().properties.push_back(t.size() > 1 && t[1] == "list" ? "list:" + t.back() : t.back());
    }
    if (!ascii) return std::nullopt;  // binary PLY: OpenMesh checks it
    long long nv = 0;
    for (const element& e : elements) {
        if (e.name == "vertex") nv = e.count;
        for (long long i = 0; i < e.count; ++i) {
            if (!r.next(t))
                return "the header announces " + std::to_string(e.count) + " " + e.name + " records, the file has " +
                       std::to_string(i);
            std::size_t at = 0;
            for (const std::string& p : e.properties) {
                if (at >= t.size()) return at_line(r.number) + e.name + " " + std::to_string(i) + " is incomplete";
                if (p.rfind("list:", 0) == 0) {
                    long long n = 0;
                    if (!integer(t[at], n) || n < 0 || at + 1 + static_cast<std::size_t>(n) > t.size())
                        return at_line(r.number) + e.name + " " + std::to_string(i) + " is incomplete";
                    if (e.name == "face")
                        for (long long k = 1; k <= n; ++k) {
                            long long index = 0;
                            if (!integer(t[at + static_cast<std::size_t>(k)], index) || index < 0 || index >= nv)
                                return at_line(r.number) + "face " + std::to_string(i) + " refers to vertex '" +
                                       t[at + static_cast<std::size_t>(k)] + "'";
                        }
                    at += 1 + static_cast<std::size_t>(n);
                } else {
                    if (e.name == "vertex" && (p == "x" || p == "y" || p == "z") && !finite_number(t[at]))
                        return at_line(r.number) + "vertex " + std::to_string(i) + " needs finite coordinates";
                    ++at;
                }
            }
        }
    }
    return std::nullopt;
}

}  // namespace detail

// A description of what is wrong with the file, or nothing. `ext` is the lower-case extension.
inline std::optional<std::string> find_problem(const std::string& path, const std::string& ext) {
    if (ext == ".off") return detail::check_off(path);
    if (ext == ".obj") return detail::check_obj(path);
    if (ext == ".stl") return detail::check_stl(path);
    if (ext == ".ply") return detail::check_ply(path);
    return std::nullopt;
}

}  // namespace rota_examples
