# tests/fuzz: libFuzzer targets (clang++ -fsanitize=fuzzer,address,undefined), each with a checked-in
# seed corpus in corpus/<name>/, and a ctest per target that fuzzes it for ROTA_FUZZ_SECONDS (20 s by
# default; scripts/verify runs them longer). A failed check, sanitizer report or crash fails the test;
# libFuzzer saves the input in the build tree's fuzz/artifacts/, and running the target on that file
# with ROTA_FUZZ_TRACE=1 prints every value it read (hex floats) for a regression test.
#
# Other parts of the project add their own targets with
#   rota_add_fuzz_target(<name> <source> [LIBS <targets...>] [CORPUS <dir>])
# (defined below, only where libFuzzer is available: guard with if(COMMAND rota_add_fuzz_target)).
# fuzz_mesh_read covers rota-deform's mesh reader (apps/deform/mesh_io.hpp, read from memory) where
# OpenMesh is found.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "rota: the fuzz targets need clang++ with libFuzzer (the clang preset): not built with ${CMAKE_CXX_COMPILER_ID}")
  return()
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] ROTA_HAS_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT ROTA_HAS_LIBFUZZER)
  message(STATUS "rota: clang++ links no libFuzzer (Debian: libclang-rt-<version>-dev): the fuzz targets are not built")
  return()
endif()

set(ROTA_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz test runs for")
set(rota_fuzz_dir "${CMAKE_CURRENT_SOURCE_DIR}")

function(rota_add_fuzz_target name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "CORPUS" "LIBS")
  if(NOT arg_CORPUS)
    set(arg_CORPUS "${rota_fuzz_dir}/corpus/${name}")
  endif()
  add_executable(fuzz_${name} "${source}")
  target_link_libraries(fuzz_${name} PRIVATE rota::rota rota_warnings ${arg_LIBS})
  target_include_directories(fuzz_${name} PRIVATE "${rota_fuzz_dir}")
  # Assertions on: a precondition check failing on the inputs the targets pass is a finding too.
  target_compile_definitions(fuzz_${name} PRIVATE ROTA_ENABLE_ASSERTS)
  target_compile_options(fuzz_${name} PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  # New inputs go to a scratch corpus in the build tree (the first directory), the seeds are read only.
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
  set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}/")
  file(MAKE_DIRECTORY "${scratch}" "${artifacts}")
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -max_total_time=${ROTA_FUZZ_SECONDS} -timeout=10 -print_final_stats=1
                   -artifact_prefix=${artifacts} "${scratch}" "${arg_CORPUS}")
  math(EXPR limit "${ROTA_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT ${limit} LABELS fuzz
                       ENVIRONMENT "ASAN_OPTIONS=abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

rota_add_fuzz_target(rotations fuzz_rotations.cpp)
rota_add_fuzz_target(polar fuzz_polar.cpp)
rota_add_fuzz_target(view fuzz_view.cpp)
rota_add_fuzz_target(deform fuzz_deform.cpp)
if(TARGET OpenMeshCore)
  rota_add_fuzz_target(mesh_read fuzz_mesh_read.cpp LIBS OpenMeshCore)
  target_include_directories(fuzz_mesh_read PRIVATE "${PROJECT_SOURCE_DIR}/apps")
endif()
