// SPDX-License-Identifier: MIT
// Tests of rota/config.hpp: a user assertion handler sees rota's precondition messages, and rota
// goes on with its documented fallback.
#include <string>

static std::string last_assert_message;
static int assert_count = 0;
static void record_assert(const char* /*expression*/, const char* message) noexcept {
    last_assert_message = message;
    ++assert_count;
}

// This program's own handler replaces the test runner's (support/asserts.hpp, included first).
#undef ROTA_ASSERT_HANDLER
#define ROTA_ASSERT_HANDLER(expression, message, file, line) record_assert(expression, message)
#include "support/test.hpp"

TEST_CASE("ROTA_ASSERT calls the user handler with the function's name in the message") {
    assert_count = 0;
    rota::vec3f v{1, 2, 3};
    const std::size_t out_of_range = 3;
    CHECK(v[out_of_range] == 3.0f);  // the documented fallback: the last component
    CHECK(assert_count == 1);
    CHECK(last_assert_message == "rota::vec3::operator[]: index out of range");
    CHECK(v[2] == 3.0f);
    CHECK(assert_count == 1);  // a valid index does not report
}

TEST_CASE("ROTA_ASSERTS_ENABLED follows ROTA_ENABLE_ASSERTS") {
    CHECK(ROTA_ASSERTS_ENABLED == 1);
}
