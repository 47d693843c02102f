// SPDX-License-Identifier: MIT
// Tests of rota/interop/glm.hpp with GLM's default configuration: exact round trips, and a
// converted value means the same transform in both libraries.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <rota/interop/glm.hpp>
#include <type_traits>

#include "support/test.hpp"

using namespace rota;
using rota_test::rng;

static_assert(std::is_same_v<decltype(to_glm(vec3f{})), glm::vec3>);
static_assert(std::is_same_v<decltype(to_glm(quatd{})), glm::dquat>);
static_assert(std::is_same_v<decltype(to_glm(mat4f{})), glm::mat4>);
static_assert(std::is_same_v<decltype(from_glm(glm::dmat3{})), mat3d>);
static_assert(std::is_same_v<decltype(to_glm<glm::highp>(vec2f{})), glm::highp_vec2>);

TEST_CASE_TEMPLATE("to_glm and from_glm round-trip every type exactly", T, float, double) {
    rng g(0x617);
    for (int n = 0; n < 1000; ++n) {
        const vec2<T> v2{g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1))};
        const vec3<T> v3 = g.vec3_in(T(-1), T(1));
        const vec4<T> v4 = g.vec4_in(T(-1), T(1));
        const quat<T> q = g.quat_in(T(-1), T(1));
        const mat3<T> m3 = g.mat3_in(T(-1), T(1));
        const mat4<T> m4 = g.mat4_in(T(-1), T(1));
        CHECK(from_glm(to_glm(v2)) == v2);
        CHECK(from_glm(to_glm(v3)) == v3);
        CHECK(from_glm(to_glm(v4)) == v4);
        CHECK(from_glm(to_glm(q)) == q);
        CHECK(from_glm(to_glm(m3)) == m3);
        CHECK(from_glm(to_glm(m4)) == m4);
    }
}

TEST_CASE("quaternion fields and storage: x, y, z, w in memory, GLM's constructor takes w first") {
    const quatf q{0.1f, 0.2f, 0.3f, 0.9f};
    const glm::quat g = to_glm(q);
    CHECK(g.x == 0.1f);
    CHECK(g.y == 0.2f);
    CHECK(g.z == 0.3f);
    CHECK(g.w == 0.9f);
    // GLM's default storage is x, y, z, w like rota's (despite what GLM's manual says).
    const float* stored = glm::value_ptr(g);
    CHECK(stored[0] == 0.1f);
    CHECK(stored[3] == 0.9f);
    // The trap: glm::quat(1, 0, 0, 0) is the identity (w first); rota's quatf{1, 0, 0, 0} is not.
    CHECK(from_glm(glm::quat(1, 0, 0, 0)) == quatf::identity());
    CHECK(from_glm(glm::quat(1, 0, 0, 0)) == quatf::from_wxyz(1, 0, 0, 0));
    CHECK(from_glm(glm::quat(1, 0, 0, 0)) != quatf{1, 0, 0, 0});
}

TEST_CASE_TEMPLATE("converted products mean the same in both libraries", T, float, double) {
    rng g(0x618);
    for (int n = 0; n < 1000; ++n) {
        const quat<T> a = g.unit_quat<T>(), b = g.unit_quat<T>();
        CHECK(approx_equal(from_glm(to_glm(a) * to_glm(b)), a * b, 8 * epsilon<T>));
        const mat4<T> m = g.mat4_in(T(-1), T(1)), k = g.mat4_in(T(-1), T(1));
        CHECK(approx_equal(from_glm(to_glm(m) * to_glm(k)), m * k, 16 * epsilon<T>));
        const vec4<T> v = g.vec4_in(T(-1), T(1));
        CHECK(approx_equal(from_glm(to_glm(m) * to_glm(v)), m * v, 16 * epsilon<T>));
    }
    // A GLM translation matrix converts to rota's column-major translation layout.
    const mat4<T> t = from_glm(glm::translate(glm::mat<4, 4, T>(1), glm::vec<3, T>(1, 2, 3)));
    CHECK(t.col[3] == vec4<T>{1, 2, 3, 1});
    CHECK(transform_point(t, vec3<T>{1, 1, 1}) == vec3<T>{2, 3, 4});
}
