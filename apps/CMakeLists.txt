# rota's tools (ROTA_BUILD_APPS): rota-deform and rota_mesh_svg (apps/deform), rota-viewer
# (apps/viewer), and the code they share (apps/common). Each tool's tests live next to it.

# OpenMesh's VectorT leaves its elements uninitialised by design; g++ -O1 (the asan preset) then warns
# inside OpenMesh's property containers (PropertyT::push_back). Not rota's code: silenced for the
# targets that use OpenMesh.
set(rota_openmesh_flags $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# The shared code: header-only, found as "common/....hpp".
add_library(rota_apps_common INTERFACE)
target_include_directories(rota_apps_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rota_apps_common INTERFACE rota::rota rota_warnings)

if(ROTA_BUILD_TESTS)
  # The tools' doctest programs share one runner (independent of tests/: they test the tools, not
  # the library).
  add_library(rota_apps_test_main STATIC common/test_main.cpp)
  target_link_libraries(rota_apps_test_main PUBLIC rota_apps_common doctest::doctest)
endif()

if(ROTA_WITH_OPENMESH)
  add_subdirectory(deform)
endif()
if(ROTA_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
