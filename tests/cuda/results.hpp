// SPDX-License-Identifier: MIT
// tests/cuda/results.hpp: running device_calls.hpp's groups on the host, and the results as a text
// file (host code only). One block per scalar type and group:
//   <type> <group> <calls> <values>
//   <line> <bits in hex>          (one line per value, in order)
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "device_calls.hpp"

namespace rota_cuda {

constexpr std::size_t group_capacity = 16384;

template <class T>
struct group_result {
    std::size_t calls = 0;
    std::vector<T> values;
    std::vector<int> lines;
};

template <class T>
const char* type_name() noexcept {
    return sizeof(T) == sizeof(float) ? "float" : "double";
}

template <class T>
using bits_of = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <class T>
bits_of<T> to_bits(T x) noexcept {
    bits_of<T> b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

// Runs group g of device_calls.hpp on the host: the kernel's body, as this compiler builds it.
template <class T>
group_result<T> run_on_host(int g) {
    T in[input_count];
    fill_inputs(in);
    group_result<T> r;
    r.values.resize(group_capacity);
    r.lines.resize(group_capacity);
    sink<T> out{r.values.data(), r.lines.data(), group_capacity, 0, 0};
    run_group(g, in, out);
    if (out.count > group_capacity) {
        std::fprintf(stderr, "rota cuda test: group %s wrote %zu values, more than %zu\n", group_name(g), out.count,
                     group_capacity);
        out.count = group_capacity;
    }
    r.calls = out.calls;
    r.values.resize(out.count);
    r.lines.resize(out.count);
    return r;
}

template <class T>
void write_result(std::FILE* f, int g, const group_result<T>& r) {
    std::fprintf(f, "%s %s %zu %zu\n", type_name<T>(), group_name(g), r.calls, r.values.size());
    for (std::size_t i = 0; i < r.values.size(); ++i)
        std::fprintf(f, "%d %llx\n", r.lines[i], static_cast<unsigned long long>(to_bits(r.values[i])));
}

// Reads the block of type T and group g from a file written by write_result; false if it is not there.
template <class T>
bool read_result(const std::string& path, int g, group_result<T>& r) {
    std::FILE* f = std::fopen(path.c_str(), "r");
    if (!f) return false;
    char type[32], name[32];
    std::size_t calls = 0, count = 0;
    bool found = false;
    while (!found && std::fscanf(f, "%31s %31s %zu %zu", type, name, &calls, &count) == 4) {
        const bool match = std::strcmp(type, type_name<T>()) == 0 && std::strcmp(name, group_name(g)) == 0;
        r.calls = calls;
        r.values.assign(count, T(0));
        r.lines.assign(count, 0);
        for (std::size_t i = 0; i < count; ++i) {
            int line = 0;
            unsigned long long bits = 0;
            if (std::fscanf(f, "%d %llx", &line, &bits) != 2) {
                std::fclose(f);
                return false;
            }
            const bits_of<T> b = static_cast<bits_of<T>>(bits);
            std::memcpy(&r.values[i], &b, sizeof b);
            r.lines[i] = line;
        }
        found = match;
    }
    std::fclose(f);
    return found;
}

}  // namespace rota_cuda
