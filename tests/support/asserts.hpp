// SPDX-License-Identifier: MIT
// Included before everything else in every doctest program (tests/CMakeLists.txt: -include): rota's
// precondition checks (ROTA_ASSERT) report to the test runner instead of aborting. A failed check
// inside rota_test::asserts_during(f) is counted (the test then CHECKs the count and rota's
// documented fallback result); anywhere else it fails the current test case with rota's message
// and the place of the check, and rota goes on with its fallback.
#pragma once

namespace rota_test {
void on_rota_assert(const char* expression, const char* message, const char* file, int line) noexcept;

// The failed checks expected while f runs, and how many there were.
struct expected_asserts {
    static int& depth() noexcept {
        static int d = 0;
        return d;
    }
    static int& seen() noexcept {
        static int s = 0;
        return s;
    }
};
template <class F>
int asserts_during(F f) {
    ++expected_asserts::depth();
    const int before = expected_asserts::seen();
    f();
    --expected_asserts::depth();
    return expected_asserts::seen() - before;
}
}  // namespace rota_test

#ifndef ROTA_DISABLE_ASSERTS
#define ROTA_ENABLE_ASSERTS
#endif
#define ROTA_ASSERT_HANDLER(expression, message, file, line) \
    ::rota_test::on_rota_assert(expression, message, file, line)
