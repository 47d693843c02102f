// SPDX-License-Identifier: MIT
// The doctest runner shared by every test program, and the handler of rota's precondition checks
// (support/asserts.hpp).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <string>

namespace {

// doctest's console output, except that a test case prints only its first few failed checks: a
// check inside a loop over thousands of cases would otherwise print one line per failing case.
// The others still count as failures; the test case ends with a line saying how many were not
// printed. Every test program uses it unless --reporters names another.
struct first_failures_reporter : doctest::ConsoleReporter {
    static constexpr int printed = 3;
    int failed_in_test_case = 0;

    using doctest::ConsoleReporter::ConsoleReporter;

    void test_case_start(const doctest::TestCaseData& data) override {
        failed_in_test_case = 0;
        doctest::ConsoleReporter::test_case_start(data);
    }
    void log_assert(const doctest::AssertData& data) override {
        if (data.m_failed && ++failed_in_test_case > printed) return;
        doctest::ConsoleReporter::log_assert(data);
    }
    void test_case_end(const doctest::CurrentTestCaseStats& stats) override {
        if (failed_in_test_case > printed)
            s << "... and " << failed_in_test_case - printed
              << " more failed checks in this test case, not printed (the first " << printed << " are above)\n";
        doctest::ConsoleReporter::test_case_end(stats);
    }
};
DOCTEST_REGISTER_REPORTER("rota", 1, first_failures_reporter);

}  // namespace

int main(int argc, char** argv) {
    doctest::Context context;
    // doctest adds the reporters of the command line to those set here, so "rota" only by default.
    bool reporters_named = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        reporters_named = reporters_named || arg.find("reporters") != std::string::npos || arg.rfind("-r=", 0) == 0 ||
                          arg.rfind("--dt-r=", 0) == 0;
    }
    if (!reporters_named) context.setOption("reporters", "rota");
    context.applyCommandLine(argc, argv);
    return context.run();
}

void rota_test::on_rota_assert(const char* expression, const char* message, const char* file, int line) noexcept {
    if (expected_asserts::depth() > 0) {
        ++expected_asserts::seen();
        return;
    }
    ADD_FAIL_CHECK_AT(
        file, line,
        "unexpected rota assertion: " << std::string(message) << " (failed: " << std::string(expression) << ")");
}
