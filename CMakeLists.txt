cmake_minimum_required(VERSION 3.25)

# The version is defined once, in include/rota/version.hpp.
file(STRINGS include/rota/version.hpp rota_version_lines REGEX "^#define ROTA_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "ROTA_VERSION_${part} ([0-9]+)" _ "${rota_version_lines}")
  set(rota_version_${part} "${CMAKE_MATCH_1}")
endforeach()

project(rota
  VERSION ${rota_version_MAJOR}.${rota_version_MINOR}.${rota_version_PATCH}
  DESCRIPTION "Header-only C++17 rotation and transform math"
  HOMEPAGE_URL "https://example.invalid/rota"
  LANGUAGES CXX)

option(ROTA_BUILD_TESTS "Build rota's tests" ${PROJECT_IS_TOP_LEVEL})
option(ROTA_BUILD_EXAMPLES "Build rota's small examples (examples/)" ${PROJECT_IS_TOP_LEVEL})
option(ROTA_BUILD_APPS "Build rota's tools: rota-deform, rota_mesh_svg, rota-viewer (apps/)" ${PROJECT_IS_TOP_LEVEL})
option(ROTA_BUILD_BENCHMARKS "Build rota's benchmarks" OFF)
option(ROTA_INSTALL "Generate rota's install rules" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)

# ---- the library: one INTERFACE target, nothing but include paths and C++17 ----------------------
add_library(rota INTERFACE)
add_library(rota::rota ALIAS rota)
# For consumers the include directory is a system one: rota's headers do not add to their warnings
# (imported targets, from find_package, are system anyway). rota's own tests, examples and tools
# (rota is the top-level project) see every warning of the headers.
if(PROJECT_IS_TOP_LEVEL)
  set(rota_system_include "")
else()
  set(rota_system_include SYSTEM)
endif()
target_include_directories(rota ${rota_system_include} INTERFACE
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(rota INTERFACE cxx_std_17)

if(ROTA_INSTALL)
  include(cmake/install.cmake)
endif()

if(ROTA_BUILD_TESTS OR ROTA_BUILD_EXAMPLES OR ROTA_BUILD_APPS OR ROTA_BUILD_BENCHMARKS)
  include(cmake/dependencies.cmake)
  include(cmake/warnings.cmake)
  include(cmake/cuda.cmake)
endif()

if(ROTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROTA_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ROTA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(ROTA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
