// SPDX-License-Identifier: MIT
// rota/interop/glm.hpp under GLM_FORCE_QUAT_DATA_WXYZ (GLM stores w first): conversions go by
// field name, so they stay right. This file is its own executable: the macro changes glm::qua's
// layout, and mixing it with the default layout in one program would break the ODR.
#define GLM_FORCE_QUAT_DATA_WXYZ
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <rota/interop/glm.hpp>

#include "support/test.hpp"

using namespace rota;

TEST_CASE("with GLM_FORCE_QUAT_DATA_WXYZ, GLM stores w first and the conversion still matches fields") {
    const quatf q{0.1f, 0.2f, 0.3f, 0.9f};
    const glm::quat g = to_glm(q);
    CHECK(glm::value_ptr(g)[0] == 0.9f);  // the layout really changed
    CHECK(glm::value_ptr(g)[1] == 0.1f);
    CHECK(g.x == 0.1f);
    CHECK(g.w == 0.9f);
    CHECK(from_glm(g) == q);
    CHECK(from_glm(glm::quat(1, 0, 0, 0)) == quatf::identity());
}

TEST_CASE("with GLM_FORCE_QUAT_DATA_WXYZ, products still agree") {
    rota_test::rng g(0x619);
    for (int n = 0; n < 1000; ++n) {
        const quatd a = g.unit_quat<double>(), b = g.unit_quat<double>();
        CHECK(approx_equal(from_glm(to_glm(a) * to_glm(b)), a * b, 8 * epsilon<double>));
    }
}
