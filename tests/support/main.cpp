// SPDX-License-Identifier: MIT
// The doctest runner shared by every test program, and the handler of rota's precondition checks
// (support/asserts.hpp).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <string>

void rota_test::on_rota_assert(const char* expression, const char* message, const char* file, int line) noexcept {
    if (expected_asserts::depth() > 0) {
        ++expected_asserts::seen();
        return;
    }
    ADD_FAIL_CHECK_AT(
        file, line,
        "unexpected rota assertion: " << std::string(message) << " (failed: " << std::string(expression) << ")");
}
