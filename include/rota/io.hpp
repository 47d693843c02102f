// SPDX-License-Identifier: MIT
// rota/io.hpp: operator<< for rota's value types (opt-in: it pulls in <ostream>).
//
//   vectors and quaternions print as their aggregate initialiser:  {1, 2, 3}   {0, 0, 0, 1}
//   matrices print row by row, as written on paper:                [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
// The stream's precision and flags apply to every number.
#pragma once

#include <cstddef>
#include <ostream>

#include "core/mat.hpp"
#include "core/quat.hpp"
#include "core/vec.hpp"

namespace rota {

namespace detail {
template <class V>
std::ostream& print_components(std::ostream& out, const V& v, char open, char close) {
    out << open;
    for (std::size_t i = 0; i < V::dimension; ++i) out << (i ? ", " : "") << v[i];
    return out << close;
}
}  // namespace detail

/// \name Stream output
///@{

/// Writes a vector as {x, y, ...}, a quaternion as {x, y, z, w} and a matrix row by row as
/// [[m00, m01, ...], [m10, ...], ...], with the stream's formatting for each number.
template <class V, detail::enable_if_vector<V> = 0>
std::ostream& operator<<(std::ostream& out, const V& v) {
    return detail::print_components(out, v, '{', '}');
}

template <class T>
std::ostream& operator<<(std::ostream& out, const quat<T>& q) {
    return out << '{' << q.x << ", " << q.y << ", " << q.z << ", " << q.w << '}';
}

template <class M, detail::enable_if_matrix<M> = 0>
std::ostream& operator<<(std::ostream& out, const M& m) {
    out << '[';
    for (std::size_t r = 0; r < M::dimension; ++r)
        detail::print_components(out << (r ? ", " : ""), row(m, r), '[', ']');
    return out << ']';
}
///@}

}  // namespace rota
