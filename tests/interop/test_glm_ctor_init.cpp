// SPDX-License-Identifier: MIT
// Tests of rota's interop with GLM built with GLM_FORCE_CTOR_INIT (a separate program: the macro
// changes GLM's types): which of GLM's quaternion quirks the macro repairs (exp at a zero vector part,
// intermediate, squad), and that rota's results do not depend on it.
#define GLM_FORCE_CTOR_INIT
#include <cmath>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <rota/interop/glm.hpp>
#include <rota/rota.hpp>

#include "support/test.hpp"

using namespace rota;
using rota_test::rng;
using rota_test::rotation_angle_between;
using ldouble = long double;

namespace {
template <class T>
constexpr ldouble u = rota_test::unit_roundoff<T>;

template <class T>
quat<T> near(rng& g, const quat<T>& q, ldouble angle) {
    const vec3<ldouble> axis = g.unit_vec3<ldouble>();
    return cast<T>(cast<ldouble>(q) * quat<ldouble>::from_parts(std::sin(angle / 2) * axis, std::cos(angle / 2)));
}
template <class A, class B>
ldouble rotation_angle_between(const A& a, const B& b) {
    const quat<ldouble> d = conjugate(cast<ldouble>(a)) * cast<ldouble>(b);
    return 2 * std::atan2(length(vector_part(d)), std::fabs(d.w));
}
}  // namespace

TEST_CASE_TEMPLATE("squad_control and squad match glm::intermediate and glm::squad on same-side keys", T, float,
                   double) {
    rng g(0xa01);
    for (int n = 0; n < 10000; ++n) {
        const quat<T> q0 = g.unit_quat<T>();
        const quat<T> q1 = near(g, q0, g.uniform(0.05L, 1.0L)), q2 = near(g, q1, g.uniform(0.05L, 1.0L)),
                      q3 = near(g, q2, g.uniform(0.05L, 1.0L));
        if (dot(q0, q1) < 0 || dot(q1, q2) < 0 || dot(q2, q3) < 0) continue;  // GLM needs one side
        const quat<T> s1 = squad_control(q0, q1, q2), s2 = squad_control(q1, q2, q3);
        const quat<T> g1 = from_glm(glm::intermediate(to_glm(q0), to_glm(q1), to_glm(q2)));
        const quat<T> g2 = from_glm(glm::intermediate(to_glm(q1), to_glm(q2), to_glm(q3)));
        // The same logs and exp (GLM's world-frame form exp(...) q equals q exp(...) exactly in
        // exact arithmetic): a few dozen roundings apart.
        CHECK(rotation_angle_between(s1, g1) <= 256 * u<T>);
        const T t = g.uniform(T(0), T(1));
        const quat<T> mine = squad(q1, q2, s1, s2, t);
        const quat<T> theirs = from_glm(glm::squad(to_glm(q1), to_glm(q2), to_glm(g1), to_glm(g2), t));
        CHECK(rotation_angle_between(mine, theirs) <= 512 * u<T>);
    }
}

TEST_CASE_TEMPLATE("glm::intermediate ignores the hemisphere: a neighbour given as -q sends it the long way", T, float,
                   double) {
    const quat<T> q0 = quat<T>::identity(), q1 = from_axis_angle(vec3<T>{0, 0, 1}, T(0.5)),
                  q2 = from_axis_angle(vec3<T>{0, 0, 1}, T(1.0));
    const quat<T> right = squad_control(q0, q1, q2);
    // Keys evenly spaced on one axis: the control point is the key itself.
    CHECK(rotation_angle_between(right, q1) <= 64 * u<T>);
    CHECK(rotation_angle_between(squad_control(q0, q1, -q2), right) <= 64 * u<T>);
    const quat<T> glm_flipped = from_glm(glm::intermediate(to_glm(q0), to_glm(q1), to_glm(-q2)));
    CHECK(rotation_angle_between(glm_flipped, right) > T(0.5));
}

TEST_CASE("with GLM_FORCE_CTOR_INIT, glm::exp at a zero vector part is the identity whatever w is; rota's is e^w") {
    const glm::quat id = glm::exp(glm::log(glm::quat(1, 0, 0, 0)));
    CHECK(id == glm::quat(1, 0, 0, 0));  // the macro repairs this case
    CHECK(exp(log(quatf::identity())) == quatf::identity());
    // exp((0, 0, 0, 1)) = e and exp((0, 0, 0, -1)) = 1/e: GLM still returns 1 for both.
    CHECK(glm::exp(glm::dquat(1, 0, 0, 0)) == glm::dquat(1, 0, 0, 0));
    CHECK(glm::exp(glm::dquat(-1, 0, 0, 0)) == glm::dquat(1, 0, 0, 0));
    CHECK(std::abs(exp(quatd{0, 0, 0, 1}).w - std::exp(1.0)) <= 2 * epsilon<double>);
    CHECK(std::abs(exp(quatd{0, 0, 0, -1}).w - std::exp(-1.0)) <= epsilon<double>);
    // Below epsilon the vector part is dropped too: exp of (1e-9, 0, 0, 0) keeps sin(1e-9) ~ 1e-9 in rota.
    const glm::quat tiny = glm::exp(glm::quat(0, 1e-9f, 0, 0));
    CHECK(tiny.x == 0);
    CHECK(exp(quatf{1e-9f, 0, 0, 0}).x == 1e-9f);
    // A default-constructed glm::quat is the identity with the macro (and uninitialised without).
    const glm::quat d;
    CHECK(from_glm(d) == quatf::identity());
}
