// SPDX-License-Identifier: MIT
// The PLY part of validate.hpp: the header, the element counts against the bytes that follow it
// (checked before anything is read or allocated), then every record of an ASCII or binary file:
// finite vertex coordinates, face indices in [0, number of vertices).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rota_apps::detail {

enum class ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline std::optional<ply_type> ply_type_named(const std::string& name) {
    struct entry {
        const char* name;
        ply_type type;
    };
    static const entry table[] = {
        {"char", ply_type::int8},      {"int8", ply_type::int8},       {"uchar", ply_type::uint8},
        {"uint8", ply_type::uint8},    {"short", ply_type::int16},     {"int16", ply_type::int16},
        {"ushort", ply_type::uint16},  {"uint16", ply_type::uint16},   {"int", ply_type::int32},
        {"int32", ply_type::int32},    {"uint", ply_type::uint32},     {"uint32", ply_type::uint32},
        {"float", ply_type::float32},  {"float32", ply_type::float32}, {"double", ply_type::float64},
        {"float64", ply_type::float64}};
    for (const entry& e : table)
        if (name == e.name) return e.type;
    return std::nullopt;
}

inline std::size_t ply_size(ply_type t) {
    switch (t) {
        case ply_type::int8:
        case ply_type::uint8:
            return 1;
        case ply_type::int16:
        case ply_type::uint16:
            return 2;
        case ply_type::float64:
            return 8;
        default:
            return 4;
    }
}

struct ply_property {
    std::string name;
    bool list = false;
    ply_type count_type = ply_type::uint8, type = ply_type::float32;
};

struct ply_element {
    std::string name;
    long long count = 0;
    std::vector<ply_property> properties;

    // Face indices are the list OpenMesh reads as such.
    [[nodiscard]] static bool is_index_list(const ply_property& p) {
        return p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
    }
};

enum class ply_format { ascii, binary_little_endian, binary_big_endian };

struct ply_header {
    ply_format format = ply_format::ascii;
    std::vector<ply_element> elements;
    std::size_t data_offset = 0;  // the first byte after "end_header\n"
    line_reader lines;            // positioned after the header (the ASCII records)
};

inline std::optional<std::string> parse_ply_property(const std::vector<std::string>& t, std::size_t line,
                                                     ply_element& e) {
    ply_property p;
    p.list = t.size() > 1 && t[1] == "list";
    const std::size_t need = p.list ? 5 : 3;
    if (t.size() != need) return at_line(line) + "bad property line";
    const auto count_type = p.list && t.size() >= need ? ply_type_named(t[2]) : std::optional<ply_type>{};
    const auto type = t.size() >= need ? ply_type_named(t[need - 2]) : std::optional<ply_type>{};
    const bool integral_count = count_type && *count_type != ply_type::float32 && *count_type != ply_type::float64;
    if (!type || (p.list && !integral_count)) return at_line(line) + "bad property line";
    p.type = *type;
    if (count_type) p.count_type = *count_type;
    p.name = t.back();
    e.properties.push_back(p);
    return std::nullopt;
}

inline std::optional<std::string> parse_ply_format(const std::vector<std::string>& t, std::size_t line,
                                                   ply_format& format) {
    const std::string name = t.size() > 1 ? t[1] : "";
    if (t.size() != 3 || t[2] != "1.0")
        return at_line(line) + "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'";
    if (name == "ascii")
        format = ply_format::ascii;
    else if (name == "binary_little_endian")
        format = ply_format::binary_little_endian;
    else if (name == "binary_big_endian")
        format = ply_format::binary_big_endian;
    else
        return at_line(line) + "unknown format '" + name + "'";
    return std::nullopt;
}

inline std::optional<std::string> parse_ply_header(std::string_view bytes, ply_header& h) {
    h.lines = line_reader{bytes};
    std::vector<std::string> t;
    if (!h.lines.next(t) || t[0] != "ply") return "it does not start with ply";
    for (;;) {
        if (!h.lines.next(t)) return "the header has no end_header";
        const std::size_t line = h.lines.number;
        // PLY has no "#" comments (OpenMesh reads "end_header#" as another header line, forever).
        if (h.lines.line.find('#') != std::string_view::npos && t[0] != "comment" && t[0] != "obj_info")
            return at_line(line) + "a '#' outside a comment line";
        std::optional<std::string> problem;
        if (t[0] == "end_header") break;
        if (t[0] == "format") {
            problem = parse_ply_format(t, line, h.format);
        } else if (t[0] == "element") {
            ply_element e;
            if (t.size() != 3 || !integer(t[2], e.count) || e.count < 0) return at_line(line) + "bad element line";
            e.name = t[1];
            h.elements.push_back(e);
        } else if (t[0] == "property") {
            if (h.elements.empty()) return at_line(line) + "a property before any element";
            problem = parse_ply_property(t, line, h.elements.back());
        } else if (t[0] != "comment" && t[0] != "obj_info") {
            return at_line(line) + "unknown header line '" + t[0] + "'";
        }
        if (problem) return problem;
    }
    h.data_offset = h.lines.position;
    return std::nullopt;
}

// The fewest bytes a record can take: binary, its scalars and list counts (lists may be empty);
// ASCII, one character and one separator per value.
inline std::size_t min_record_size(const ply_element& e, ply_format format) {
    std::size_t n = 0;
    for (const ply_property& p : e.properties)
        n += format == ply_format::ascii ? 2 : ply_size(p.list ? p.count_type : p.type);
    return n > 0 ? n : 1;
}

// Before anything is read: every element count must fit in the bytes after the header.
inline std::optional<std::string> check_ply_counts(std::string_view bytes, const ply_header& h) {
    unsigned long long left = bytes.size() - h.data_offset;
    for (const ply_element& e : h.elements) {
        const unsigned long long size = min_record_size(e, h.format), fit = left / size;
        if (static_cast<unsigned long long>(e.count) > fit)
            return "the header announces " + std::to_string(e.count) + " " + e.name + " records, the file has " +
                   std::to_string(fit) + " at most (" + std::to_string(left) + " bytes left for them, at least " +
                   std::to_string(size) + " per record)";
        left -= static_cast<unsigned long long>(e.count) * size;
    }
    for (const ply_element& e : h.elements) {
        if (e.name != "vertex") continue;
        int xyz = 0;
        for (const ply_property& p : e.properties) xyz += !p.list && (p.name == "x" || p.name == "y" || p.name == "z");
        if (xyz != 3) return "the vertex element needs the properties x, y and z";
    }
    return std::nullopt;
}

inline long long ply_vertex_count(const ply_header& h) {
    for (const ply_element& e : h.elements)
        if (e.name == "vertex") return e.count;
    return 0;
}

inline bool is_coordinate(const ply_element& e, const ply_property& p) {
    return e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z");
}

// A binary index as text: an integer when it is one.
inline std::string shown_index(double value) {
    if (std::fabs(value) < 1e18 && value == std::floor(value)) return std::to_string(static_cast<long long>(value));
    return std::to_string(value);
}

// What is wrong with face i's index `value` (text or number), or nothing.
inline std::optional<std::string> check_ply_index(double value, const std::string& shown, long long i, long long nv) {
    if (value >= 0 && value < static_cast<double>(nv) && value == std::floor(value)) return std::nullopt;
    return "face " + std::to_string(i) + " refers to vertex '" + shown + "' (there are " + std::to_string(nv) + ")";
}

// Whether an ASCII value parses as the property's type: an integer for the integer types, a finite
// number for float and double (OpenMesh's stream reads stop at the first bad one).
inline bool ascii_value(const std::string& token, ply_type type) {
    long long n = 0;
    return type == ply_type::float32 || type == ply_type::float64 ? finite_number(token) : integer(token, n);
}

inline std::optional<std::string> check_ply_ascii_list(const ply_element& e, const ply_property& p,
                                                       const std::vector<std::string>& t, std::size_t& at, long long i,
                                                       long long nv) {
    long long n = 0;
    if (!integer(t[at], n) || n < 0 || n >= static_cast<long long>(t.size() - at))
        return e.name + " " + std::to_string(i) + " is incomplete";
    const bool indices = e.name == "face" && ply_element::is_index_list(p);
    for (std::size_t k = at + 1; k <= at + static_cast<std::size_t>(n); ++k) {
        long long index = 0;
        if (indices && !integer(t[k], index)) return "face " + std::to_string(i) + " refers to vertex '" + t[k] + "'";
        if (indices) {
            if (auto problem = check_ply_index(static_cast<double>(index), t[k], i, nv)) return problem;
        } else if (!ascii_value(t[k], p.type)) {
            return e.name + " " + std::to_string(i) + ": '" + t[k] + "' is not a " + p.name + " value";
        }
    }
    at += 1 + static_cast<std::size_t>(n);
    return std::nullopt;
}

inline std::optional<std::string> check_ply_ascii_record(const ply_element& e, const std::vector<std::string>& t,
                                                         long long i, long long nv) {
    std::size_t at = 0;
    for (const ply_property& p : e.properties) {
        if (at >= t.size()) return e.name + " " + std::to_string(i) + " is incomplete";
        if (p.list) {
            if (auto problem = check_ply_ascii_list(e, p, t, at, i, nv)) return problem;
            continue;
        }
        if (is_coordinate(e, p) && !finite_number(t[at]))
            return "vertex " + std::to_string(i) + " needs finite coordinates";
        if (!ascii_value(t[at], p.type))
            return e.name + " " + std::to_string(i) + ": '" + t[at] + "' is not a " + p.name + " value";
        ++at;
    }
    if (at != t.size()) return e.name + " " + std::to_string(i) + " has more values than its properties";
    return std::nullopt;
}

inline std::optional<std::string> check_ply_ascii(ply_header& h) {
    const long long nv = ply_vertex_count(h);
    std::vector<std::string> t;
    for (const ply_element& e : h.elements)
        for (long long i = 0; i < e.count; ++i) {
            if (!h.lines.next(t))
                return "the header announces " + std::to_string(e.count) + " " + e.name + " records, the file has " +
                       std::to_string(i);
            if (h.lines.line.find('#') != std::string_view::npos)
                return at_line(h.lines.number) + "a '#' in a record (PLY has no comments there)";
            if (auto problem = check_ply_ascii_record(e, t, i, nv)) return at_line(h.lines.number) + *problem;
        }
    return std::nullopt;
}

// Reads binary PLY values one after the other; false at the end of the bytes.
struct ply_cursor {
    std::string_view bytes;
    std::size_t at = 0;
    bool big_endian = false;

    bool skip(unsigned long long n) {
        if (n > bytes.size() - at) return false;
        at += static_cast<std::size_t>(n);
        return true;
    }
    bool read(ply_type t, double& value) {
        const std::size_t n = ply_size(t);
        if (n > bytes.size() - at) return false;
        unsigned char raw[8];
        for (std::size_t k = 0; k < n; ++k)
            raw[big_endian ? n - 1 - k : k] = static_cast<unsigned char>(bytes[at + k]);  // little endian now
        at += n;
        value = decode(t, raw);
        return true;
    }
    static double decode(ply_type t, const unsigned char* raw) {
        std::uint64_t u = 0;
        for (std::size_t k = ply_size(t); k-- > 0;) u = (u << 8) | raw[k];
        switch (t) {
            case ply_type::int8:
                return static_cast<double>(static_cast<std::int8_t>(u));
            case ply_type::int16:
                return static_cast<double>(static_cast<std::int16_t>(u));
            case ply_type::int32:
                return static_cast<double>(static_cast<std::int32_t>(u));
            case ply_type::float32: {
                const auto bits = static_cast<std::uint32_t>(u);
                float f = 0;
                std::memcpy(&f, &bits, sizeof f);
                return static_cast<double>(f);
            }
            case ply_type::float64: {
                double d = 0;
                std::memcpy(&d, &u, sizeof d);
                return d;
            }
            default:
                return static_cast<double>(u);
        }
    }
};

inline std::optional<std::string> check_ply_binary_list(ply_cursor& c, const ply_element& e, const ply_property& p,
                                                        long long i, long long nv) {
    double n = 0;
    if (!c.read(p.count_type, n)) return std::string("the file ends inside ") + e.name + " " + std::to_string(i);
    if (n < 0) return e.name + " " + std::to_string(i) + " has a list of negative length";
    const auto count = static_cast<unsigned long long>(n);
    if (!(e.name == "face" && ply_element::is_index_list(p))) {
        if (!c.skip(count * ply_size(p.type))) return "the file ends inside " + e.name + " " + std::to_string(i);
        return std::nullopt;
    }
    for (unsigned long long k = 0; k < count; ++k) {
        double index = 0;
        if (!c.read(p.type, index)) return "the file ends inside face " + std::to_string(i);
        if (auto problem = check_ply_index(index, shown_index(index), i, nv)) return problem;
    }
    return std::nullopt;
}

inline std::optional<std::string> check_ply_binary(std::string_view bytes, const ply_header& h) {
    const long long nv = ply_vertex_count(h);
    ply_cursor c{bytes, h.data_offset, h.format == ply_format::binary_big_endian};
    for (const ply_element& e : h.elements)
        for (long long i = 0; i < e.count; ++i)
            for (const ply_property& p : e.properties) {
                if (p.list) {
                    if (auto problem = check_ply_binary_list(c, e, p, i, nv)) return problem;
                    continue;
                }
                double value = 0;
                if (!c.read(p.type, value)) return "the file ends inside " + e.name + " " + std::to_string(i);
                if (is_coordinate(e, p) && !std::isfinite(value))
                    return "vertex " + std::to_string(i) + " needs finite coordinates";
            }
    return std::nullopt;
}

inline std::optional<std::string> check_ply(std::string_view bytes) {
    ply_header h;
    if (auto problem = parse_ply_header(bytes, h)) return problem;
    if (auto problem = check_text(bytes, h.format == ply_format::ascii ? bytes.size() : h.data_offset)) return problem;
    if (auto problem = check_ply_counts(bytes, h)) return problem;
    return h.format == ply_format::ascii ? check_ply_ascii(h) : check_ply_binary(bytes, h);
}

}  // namespace rota_apps::detail
