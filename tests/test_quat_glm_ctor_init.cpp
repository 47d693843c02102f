// SPDX-License-Identifier: MIT
// glm::exp under GLM_FORCE_CTOR_INIT, next to rota's exp: with the macro, GLM's value-initialised
// result is the identity instead of zero, which repairs exp(log(identity)) but still drops e^w.
// This file is its own executable: the macro changes glm::qua's default constructor, and mixing
// it with the default in one program would break the ODR.
#define GLM_FORCE_CTOR_INIT
#include <cmath>
#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>
#include <rota/interop/glm.hpp>

#include "support/test.hpp"

using namespace rota;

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
