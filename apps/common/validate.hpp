// SPDX-License-Identifier: MIT
// A check of a mesh file's bytes before OpenMesh reads them. OpenMesh 9's readers accept some broken
// files silently: a truncated OFF repeats its last vertex, "nan" in an OFF or STL becomes
// uninitialised or zero coordinates, an OBJ vertex that does not parse is dropped (and shifts every
// later index), a binary PLY face with an index out of range is dropped, and a PLY header that claims
// 10^12 vertices makes it allocate for them. The tools refuse such files with a message naming the
// line or record instead. Checked: OFF, OBJ, ASCII and binary STL, ASCII and binary PLY (counts
// against the file's size before anything is allocated, finite coordinates, face indices in
// range), binary OFF (the same). OM is left to OpenMesh.
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace rota_apps {

namespace detail {

inline std::vector<std::string> tokens(std::string_view line) {
    std::istringstream in(std::string(line.substr(0, line.find('#'))));
    std::vector<std::string> out;
    for (std::string t; in >> t;) out.push_back(t);
    return out;
}

// A number that OpenMesh's text readers, which read 32-bit floats, take as written: finite and
// within FLT_MAX (a larger one is dropped with its vertex by the OBJ reader, or becomes inf).
inline bool finite_number(const std::string& t) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    return !t.empty() && end == t.c_str() + t.size() && std::fabs(v) <= static_cast<double>(FLT_MAX);
}

inline bool integer(const std::string& t, long long& value) {
    char* end = nullptr;
    value = std::strtoll(t.c_str(), &end, 10);
    return !t.empty() && end == t.c_str() + t.size();  // the whole token: no NUL byte inside it
}

inline std::string at_line(std::size_t n) {
    return "line " + std::to_string(n) + ": ";
}

// The lines of a text held in memory, with their numbers, skipping blank and comment-only ones.
struct line_reader {
    std::string_view text;
    std::size_t position = 0, number = 0;
    std::string_view line;  // the last line read, as it is

    line_reader() = default;
    explicit line_reader(std::string_view t) : text(t) {}

    bool next(std::vector<std::string>& out) {
        while (position < text.size()) {
            const std::size_t end = std::min(text.find('\n', position), text.size());
            line = text.substr(position, end - position);
            position = std::min(end + 1, text.size());
            ++number;
            out = tokens(line);
            if (!out.empty()) return true;
        }
        return false;
    }
};

// Text formats hold no control characters outside comments (UTF-8 names are fine): OpenMesh's
// readers misread them in their tokens (a NUL inside an OBJ number made it drop the vertex and then
// set the normal of a vertex that does not exist). Checks bytes[0, end); "#" starts a comment.
inline std::optional<std::string> check_text(std::string_view bytes, std::size_t end) {
    std::size_t line = 1;
    bool comment = false;
    for (std::size_t i = 0; i < end && i < bytes.size(); ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c == '\n') {
            ++line;
            comment = false;
        } else if (c == '#') {
            comment = true;
        } else if (!comment && (c < 0x20 || c == 0x7f) && c != '\t' && c != '\r') {
            return at_line(line) + "a byte that is not printable text (" + std::to_string(c) + ")";
        }
    }
    return std::nullopt;
}

// A little-endian unsigned integer of `n` bytes at `p`.
inline std::uint32_t little_endian(const char* p, int n) {
    std::uint32_t v = 0;
    for (int b = n - 1; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(p[b]);
    return v;
}

// Binary OFF as OpenMesh reads it (native, little-endian 32-bit values): the counts, then per vertex
// x y z [normal] [colour: 3 ints] [texture s t], per face n, n indices [colour: 3 ints].
inline std::optional<std::string> check_off_binary(std::string_view bytes, std::size_t at, const std::string& prefix) {
    const bool color = prefix.find('C') != std::string::npos;
    const unsigned long long vertex_size = 12 + (prefix.find('N') != std::string::npos ? 12 : 0) + (color ? 12 : 0) +
                                           (prefix.find("ST") != std::string::npos ? 8 : 0);
    if (bytes.size() < at + 12) return "the binary header has no vertex and face counts";
    const auto nv = static_cast<std::int32_t>(little_endian(bytes.data() + at, 4));
    const auto nf = static_cast<std::int32_t>(little_endian(bytes.data() + at + 4, 4));
    if (nv < 0 || nf < 0) return "negative vertex or face counts";
    at += 12;
    const unsigned long long left = bytes.size() - at, need = static_cast<unsigned long long>(nv) * vertex_size +
                                                              4ULL * static_cast<unsigned>(nf);
    if (need > left)
        return "the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
               " faces, which need at least " + std::to_string(need) + " bytes; the file has " + std::to_string(left);
    for (std::int32_t i = 0; i < nv; ++i, at += vertex_size)
        for (int k = 0; k < 3; ++k)
            if (((little_endian(bytes.data() + at + 4 * k, 4) >> 23) & 0xffu) == 0xffu)
                return "vertex " + std::to_string(i) + " needs three finite coordinates";
    for (std::int32_t i = 0; i < nf; ++i) {
        if (bytes.size() - at < 4) return "the file ends inside face " + std::to_string(i);
        const auto n = static_cast<std::int32_t>(little_endian(bytes.data() + at, 4));
        const unsigned long long record = 4 + 4ULL * static_cast<std::uint32_t>(n) + (color ? 12 : 0);
        if (n < 3 || record > bytes.size() - at)
            return "face " + std::to_string(i) + " is incomplete (a face needs three vertices)";
        for (std::int32_t k = 1; k <= n; ++k) {
            const auto index =
                static_cast<std::int32_t>(little_endian(bytes.data() + at + 4 * static_cast<unsigned>(k), 4));
            if (index < 0 || index >= nv)
                return "face " + std::to_string(i) + " refers to vertex '" + std::to_string(index) + "' (there are " +
                       std::to_string(nv) + ")";
        }
        at += record;
    }
    return std::nullopt;
}

inline std::optional<std::string> check_off_counts(line_reader& r, long long& nv, long long& nf) {
    std::vector<std::string> t;
    if (!r.next(t)) return "the file is empty";
    const std::string& key = t[0];
    if (key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0) return "it does not start with OFF";
    const std::string prefix = key.substr(0, key.size() - 3);
    nv = -1;  // nothing more to check here
    if (prefix.find_first_of("4n") != std::string::npos) return "4-D and n-D OFF files are not supported";
    if (t.size() > 1 && t[1] == "BINARY") return check_off_binary(r.text, r.position, prefix);
    // OpenMesh reads the counts from the line after the keyword, whatever follows the keyword on its
    // own line: counts there would be checked here and then ignored by the reader (found by
    // tests/fuzz/fuzz_mesh_read: "OFF 0 0" then "-1 ..." made it reserve gigabytes).
    if (t.size() > 1)
        return at_line(r.number) + "the vertex and face counts belong on the line after OFF (as OpenMesh reads them)";
    if (!r.next(t)) return "the header has no vertex and face counts";
    const std::size_t next_token = 0;
    if (t.size() < next_token + 2 || !integer(t[next_token], nv) || !integer(t[next_token + 1], nf) || nv < 0 || nf < 0)
        return at_line(r.number) + "expected the vertex and face counts";
    return std::nullopt;
}

inline std::optional<std::string> check_off_face(const std::vector<std::string>& t, long long i, long long nv,
                                                 std::size_t line) {
    long long n = 0;
    if (!integer(t[0], n) || n < 3 || n > static_cast<long long>(t.size()) - 1)
        return at_line(line) + "face " + std::to_string(i) + " is incomplete (a face needs three vertices)";
    for (long long k = 1; k <= n; ++k) {
        long long index = 0;
        const std::string& token = t[static_cast<std::size_t>(k)];
        if (!integer(token, index) || index < 0 || index >= nv)
            return at_line(line) + "face " + std::to_string(i) + " refers to vertex '" + token + "' (there are " +
                   std::to_string(nv) + ")";
    }
    return std::nullopt;
}

// Whether `line` (the first line of an OFF file) is exactly "[ST][C][N]OFF BINARY" (a "\r" and blanks
// may follow). OpenMesh reads any first line holding "BINARY" as binary, whatever surrounds it:
// a binary file must say so in the one form checked here (tests/fuzz/fuzz_mesh_read: with
// "\0OFF#BINARY" this check saw the comment, OpenMesh a binary header of 540 million vertices).
inline bool is_binary_off_header(std::string_view line) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    for (const std::string_view part : {"ST", "C", "N"})
        if (line.substr(0, part.size()) == part) line.remove_prefix(part.size());
    return line.size() == 10 && line.substr(0, 3) == "OFF" && (line[3] == ' ' || line[3] == '\t') &&
           line.substr(4) == "BINARY";
}

inline std::optional<std::string> check_off(std::string_view bytes) {
    const std::string_view first_line = bytes.substr(0, std::min(bytes.find('\n'), bytes.size()));
    const bool binary = first_line.find("BINARY") != std::string::npos;
    if (binary && !is_binary_off_header(first_line))
        return "line 1: a binary OFF file starts with the line \"[ST][C][N]OFF BINARY\" (OpenMesh reads any first "
               "line holding BINARY as binary)";
    if (auto problem = check_text(bytes, binary ? std::min(bytes.find('\n'), bytes.size()) : bytes.size()))
        return problem;
    line_reader r{bytes};
    long long nv = 0, nf = 0;
    if (auto problem = check_off_counts(r, nv, nf)) return problem;
    if (nv < 0) return std::nullopt;
    std::vector<std::string> t;
    for (long long i = 0; i < nv; ++i) {
        if (!r.next(t))
            return "the header announces " + std::to_string(nv) + " vertices, the file has " + std::to_string(i);
        if (t.size() < 3 || !finite_number(t[0]) || !finite_number(t[1]) || !finite_number(t[2]))
            return at_line(r.number) + "vertex " + std::to_string(i) + " needs three finite coordinates";
    }
    for (long long i = 0; i < nf; ++i) {
        if (!r.next(t))
            return "the header announces " + std::to_string(nf) + " faces, the file has " + std::to_string(i);
        if (auto problem = check_off_face(t, i, nv, r.number)) return problem;
    }
    return std::nullopt;
}

// Whether the k-th part ("v", "vt" or "vn" index) of an OBJ face corner refers to one of `count`
// values read so far (1-based, or negative from the end); an empty texture or normal part is allowed.
inline bool obj_index_in_range(const std::string& part, long long count, bool may_be_empty) {
    long long index = 0;
    if (part.empty()) return may_be_empty;
    return integer(part, index) && index != 0 && index <= count && index >= -count;
}

inline std::optional<std::string> check_obj_face(const std::vector<std::string>& t, const long long (&counts)[3],
                                                 std::size_t line) {
    if (t.size() < 4) return at_line(line) + "a face needs at least three vertices";
    static const char* const names[3] = {"vertex", "texture coordinate", "normal"};
    for (std::size_t k = 1; k < t.size(); ++k) {
        std::size_t start = 0;
        for (int part = 0; part < 3 && start <= t[k].size(); ++part) {
            const std::size_t slash = std::min(t[k].find('/', start), t[k].size());
            const std::string index = t[k].substr(start, slash - start);
            if (!obj_index_in_range(index, counts[part], part > 0))
                return at_line(line) + "the face refers to " + names[part] + " '" + index + "' (there are " +
                       std::to_string(counts[part]) + " so far)";
            start = slash + 1;
        }
    }
    return std::nullopt;
}

inline std::optional<std::string> check_obj(std::string_view bytes) {
    if (auto problem = check_text(bytes, bytes.size())) return problem;
    line_reader r{bytes};
    std::vector<std::string> t;
    long long counts[3] = {0, 0, 0};  // v, vt, vn
    while (r.next(t)) {
        if (t[0] == "v") {
            if (t.size() < 4 || !finite_number(t[1]) || !finite_number(t[2]) || !finite_number(t[3]))
                return at_line(r.number) + "vertex " + std::to_string(counts[0] + 1) +
                       " needs three finite coordinates";
            ++counts[0];
        } else if (t[0] == "vt" || t[0] == "vn") {
            for (std::size_t k = 1; k < t.size(); ++k)
                if (!finite_number(t[k])) return at_line(r.number) + "'" + t[0] + "' needs finite numbers";
            if (t[0] == "vn" && t.size() < 4) return at_line(r.number) + "a normal needs three numbers";
            ++counts[t[0] == "vt" ? 1 : 2];
        } else if (t[0] == "f") {
            // OpenMesh's OBJ reader knows comments only as whole lines: on a face line it reads a
            // "#..." token as a corner ("3//#FV 0//1" became vertex 0, the handle -1, whose normal it
            // then set: an assert, or a write out of bounds without asserts).
            if (r.line.find('#') != std::string_view::npos)
                return at_line(r.number) + "a '#' on a face line (OpenMesh reads the rest as corners)";
            if (auto problem = check_obj_face(t, counts, r.number)) return problem;
        }
    }
    return std::nullopt;
}

// A binary STL: an 80-byte header, a 4-byte facet count and 50 bytes per facet (12 floats, 2 bytes).
inline bool is_binary_stl(std::string_view bytes) {
    return bytes.size() >= 84 && bytes.size() == 84 + 50ULL * little_endian(bytes.data() + 80, 4);
}

inline std::optional<std::string> check_binary_stl(std::string_view bytes) {
    const std::uint32_t count = little_endian(bytes.data() + 80, 4);
    for (std::uint32_t f = 0; f < count; ++f)
        for (int k = 0; k < 12; ++k) {
            const std::uint32_t bits =
                little_endian(bytes.data() + 84 + 50ULL * f + 4ULL * static_cast<unsigned>(k), 4);
            // IEEE binary32: an exponent of all ones is an infinity or a NaN.
            if (((bits >> 23) & 0xffu) == 0xffu) return "facet " + std::to_string(f) + " has a non-finite number";
        }
    return std::nullopt;
}

inline std::optional<std::string> check_stl(std::string_view bytes) {
    if (is_binary_stl(bytes)) return check_binary_stl(bytes);
    if (auto problem = check_text(bytes, bytes.size())) return problem;
    line_reader r{bytes};
    std::vector<std::string> t;
    if (!r.next(t) || t[0] != "solid")
        return "neither a binary STL (its size does not match its facet count) nor an ASCII one";
    while (r.next(t))
        if (t[0] == "vertex" && (t.size() != 4 || !finite_number(t[1]) || !finite_number(t[2]) || !finite_number(t[3])))
            return at_line(r.number) + "a vertex needs three finite coordinates";
    return std::nullopt;
}

}  // namespace detail

}  // namespace rota_apps

#include "validate_ply.hpp"

namespace rota_apps {

// A description of what is wrong with the bytes of a mesh file, or nothing. `ext` is the lower-case
// extension (".off", ...).
inline std::optional<std::string> find_problem(std::string_view bytes, const std::string& ext) {
    if (ext == ".off") return detail::check_off(bytes);
    if (ext == ".obj") return detail::check_obj(bytes);
    if (ext == ".stl") return detail::check_stl(bytes);
    if (ext == ".ply") return detail::check_ply(bytes);
    return std::nullopt;
}

}  // namespace rota_apps
