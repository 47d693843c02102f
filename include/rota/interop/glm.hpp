// SPDX-License-Identifier: MIT
// rota/interop/glm.hpp: conversions between rota and GLM (opt-in; needs GLM on the include path).
//
//   glm::vec3 g = rota::to_glm(v);      rota::vec3f v = rota::from_glm(g);
// Every value is copied by its named field (x, y, z, w; m[c][r]), never by memcpy or a pointer
// cast, so the conversions stay right under GLM_FORCE_QUAT_DATA_WXYZ, GLM_FORCE_QUAT_DATA_XYZW,
// GLM_FORCE_CTOR_INIT and GLM's precision qualifiers. This header defines no GLM_FORCE_* macro.
// Both libraries are column-major with column vectors and the same Hamilton product, so a
// converted matrix or quaternion means the same transform.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "../core/mat.hpp"
#include "../core/quat.hpp"
#include "../core/vec.hpp"

namespace rota {

/// \name rota to GLM
///@{

/// The same value as a GLM type (glm::vec, glm::qua, glm::mat with qualifier Q, defaultp unless given),
/// copied field by field: quaternion x, y, z, w by name, matrices column by column.
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::vec<2, T, Q> to_glm(const vec2<T>& v) noexcept {
    return glm::vec<2, T, Q>(v.x, v.y);
}
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::vec<3, T, Q> to_glm(const vec3<T>& v) noexcept {
    return glm::vec<3, T, Q>(v.x, v.y, v.z);
}
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::vec<4, T, Q> to_glm(const vec4<T>& v) noexcept {
    return glm::vec<4, T, Q>(v.x, v.y, v.z, v.w);
}
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::qua<T, Q> to_glm(const quat<T>& q) noexcept {
    glm::qua<T, Q> g;  // fields set by name: GLM's constructor order depends on its macros
    g.x = q.x;
    g.y = q.y;
    g.z = q.z;
    g.w = q.w;
    return g;
}
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::mat<3, 3, T, Q> to_glm(const mat3<T>& m) noexcept {
    glm::mat<3, 3, T, Q> g;
    for (glm::length_t c = 0; c < 3; ++c) g[c] = to_glm<Q>(m.col[c]);
    return g;
}
template <glm::qualifier Q = glm::defaultp, class T>
[[nodiscard]] ROTA_FUNC glm::mat<4, 4, T, Q> to_glm(const mat4<T>& m) noexcept {
    glm::mat<4, 4, T, Q> g;
    for (glm::length_t c = 0; c < 4; ++c) g[c] = to_glm<Q>(m.col[c]);
    return g;
}
///@}

/// \name GLM to rota
///@{

/// The same value as a rota type (vec2/3/4, quat, mat3, mat4 of the same scalar), copied field by
/// field: quaternion x, y, z, w by name, matrices column by column.
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC vec2<T> from_glm(const glm::vec<2, T, Q>& v) noexcept {
    return {v.x, v.y};
}
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept {
    return {v.x, v.y, v.z};
}
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC vec4<T> from_glm(const glm::vec<4, T, Q>& v) noexcept {
    return {v.x, v.y, v.z, v.w};
}
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC quat<T> from_glm(const glm::qua<T, Q>& q) noexcept {
    return {q.x, q.y, q.z, q.w};
}
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC mat3<T> from_glm(const glm::mat<3, 3, T, Q>& g) noexcept {
    return mat3<T>::from_cols(from_glm(g[0]), from_glm(g[1]), from_glm(g[2]));
}
template <class T, glm::qualifier Q>
[[nodiscard]] ROTA_FUNC mat4<T> from_glm(const glm::mat<4, 4, T, Q>& g) noexcept {
    return mat4<T>::from_cols(from_glm(g[0]), from_glm(g[1]), from_glm(g[2]), from_glm(g[3]));
}
///@}

}  // namespace rota
