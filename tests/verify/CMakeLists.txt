# tests/verify: the property / differential harness (rota_verify) and the regression tests of the bugs
# it found (test_regressions). See harness.hpp; scripts/verify runs the long version.

# The harness runs ~10^4 cases per family in CI: optimised even in Debug builds (its own code and
# rota's; the reference is long double, never __float128, so no libquadmath is needed).
add_executable(rota_verify
  harness.cpp
  families_core.cpp
  families_view.cpp
  families_deform.cpp
  families_transform.cpp
  families_interpolate.cpp
  families_rotation.cpp
  families_interact.cpp
  families_misc.cpp
)
target_link_libraries(rota_verify PRIVATE rota::rota rota_warnings)
target_include_directories(rota_verify PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/.." "${CMAKE_CURRENT_SOURCE_DIR}")
# (-O1 without debug information in Debug builds: a fraction of -O2's compile time; Release builds
# keep their -O2, which scripts/verify uses for its long runs)
target_compile_options(rota_verify PRIVATE $<$<CONFIG:Debug>:-O1 -g0> -DROTA_REF_NO_FLOAT128)
set(ROTA_VERIFY_CASES 10000 CACHE STRING "Cases per family and type of the 'verify' test")
add_test(NAME verify.harness COMMAND rota_verify --cases ${ROTA_VERIFY_CASES} --quiet)
# Under the sanitizers the fuzz targets (tests/fuzz) cover rota's code; the harness's 10^4 cases per
# family would add minutes to the asan workflow for no new coverage: not built there. ROTA_BUILD_HARNESS
# OFF leaves it out too (the ci-dev preset: the ci-nosimd and ci-ndebug stages run it).
option(ROTA_BUILD_HARNESS "Build and run the verify harness (rota_verify) in the test suite" ON)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize" OR NOT ROTA_BUILD_HARNESS)
  set_target_properties(rota_verify PROPERTIES EXCLUDE_FROM_ALL ON)
  set_tests_properties(verify.harness PROPERTIES DISABLED ON)
endif()

# The regression tests of the bugs the harness found (issue 13 and beyond), with the failing inputs.
add_executable(test_verify_regressions test_regressions.cpp)
target_link_libraries(test_verify_regressions PRIVATE rota_test_main)
add_test(NAME verify.regressions COMMAND test_verify_regressions)
# The same with FMA contraction on (x86-64-v3, GNU mode): the issue's slerp_no_flip case needs it.
if(rota_avx2_runs EQUAL 0 AND rota_avx2_compiles)
  add_executable(test_verify_regressions_v3 test_regressions.cpp)
  target_link_libraries(test_verify_regressions_v3 PRIVATE rota_test_main)
  target_compile_options(test_verify_regressions_v3 PRIVATE -march=x86-64-v3)
  add_test(NAME verify.regressions_v3 COMMAND test_verify_regressions_v3)
endif()

# The documented NaN-in / NaN-out results under -ffast-math (rota's class tests read bits; see
# docs/design.md, "-ffast-math").
add_executable(test_verify_fast_math test_fast_math.cpp)
target_link_libraries(test_verify_fast_math PRIVATE rota_test_main)
target_compile_options(test_verify_fast_math PRIVATE -O2 -ffast-math)
add_test(NAME verify.fast_math COMMAND test_verify_fast_math)

# ROTA_NO_SIMD and the capability macros (static_asserts), and the single-call slerp either way.
add_executable(test_verify_simd_config test_simd_config.cpp)
target_link_libraries(test_verify_simd_config PRIVATE rota_test_main)
add_test(NAME verify.simd_config COMMAND test_verify_simd_config)
