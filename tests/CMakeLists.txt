# rota's test suite: one doctest executable per header (GLM and Eigen as references), a
# self-containment check per public header, and packaging tests that consume rota the three
# supported ways.

add_library(rota_test_main STATIC support/main.cpp)
target_link_libraries(rota_test_main PUBLIC rota::rota doctest::doctest rota_warnings)
target_include_directories(rota_test_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# rota's precondition checks report to the runner (support/asserts.hpp), in every test program.
target_compile_options(rota_test_main PUBLIC -include "${CMAKE_CURRENT_SOURCE_DIR}/support/asserts.hpp")

# rota_add_test(<name> [LIBS <targets...>]) builds test_<name>.cpp into its own executable.
function(rota_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE rota_test_main ${arg_LIBS})
  add_test(NAME ${name} COMMAND test_${name})
endfunction()

rota_add_test(scalar)
rota_add_test(config)
rota_add_test(vec LIBS glm::glm)
rota_add_test(mat LIBS glm::glm)
rota_add_test(quat LIBS glm::glm)
rota_add_test(quat_glm_ctor_init LIBS glm::glm)
rota_add_test(io)
rota_add_test(rotation LIBS glm::glm)
rota_add_test(axis_angle LIBS glm::glm Eigen3::Eigen)
rota_add_test(polar LIBS glm::glm Eigen3::Eigen)
rota_add_test(affine LIBS glm::glm Eigen3::Eigen)
rota_add_test(euler LIBS glm::glm Eigen3::Eigen)
rota_add_test(camera LIBS glm::glm)
rota_add_test(arcball LIBS glm::glm)
rota_add_test(interop_glm LIBS glm::glm)
rota_add_test(interop_glm_wxyz LIBS glm::glm)
rota_add_test(interop_eigen LIBS Eigen3::Eigen)
rota_add_test(interpolate LIBS glm::glm Eigen3::Eigen)
rota_add_test(dual_quat LIBS glm::glm)
rota_add_test(interpolate_glm_init LIBS glm::glm)
rota_add_test(deform)
rota_add_test(batch)
# batch.hpp's explicit AVX2 path is compiled only for AVX2 + FMA targets (the presets build for the
# baseline x86-64): build its tests a second time for x86-64-v3 when this machine can run them.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" ROTA_CXX_HAS_AVX2_FLAGS)
if(ROTA_CXX_HAS_AVX2_FLAGS AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
  try_run(rota_avx2_runs rota_avx2_compiles SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/support/has_avx2.cpp"
          COMPILE_OUTPUT_VARIABLE rota_avx2_compile_output)
  if(rota_avx2_compiles AND rota_avx2_runs EQUAL 0)
    add_executable(test_batch_avx2 test_batch.cpp)
    target_link_libraries(test_batch_avx2 PRIVATE rota_test_main)
    target_compile_options(test_batch_avx2 PRIVATE -mavx2 -mfma)
    target_compile_definitions(test_batch_avx2 PRIVATE ROTA_TEST_EXPECT_AVX2)
    add_test(NAME batch_avx2 COMMAND test_batch_avx2)
  else()
    message(STATUS "rota: this CPU lacks AVX2 or FMA: test batch_avx2 is not built")
  endif()
endif()
# OpenMesh is required by the examples; the tests use it whenever it is there.
if(NOT TARGET OpenMeshCore)
  find_package(OpenMesh CONFIG QUIET)
endif()
if(TARGET OpenMeshCore)
  rota_add_test(openmesh LIBS OpenMeshCore)
  # OpenMesh's VectorT is uninitialised by design; g++ -O1 warns inside its property containers.
  target_compile_options(test_openmesh PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

include(headers.cmake)
include(package/package.cmake)
