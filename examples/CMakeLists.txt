# Small programs a user copies from. scripts/demo runs them on their built-in defaults.
add_executable(rota_tour tour.cpp)
target_link_libraries(rota_tour PRIVATE rota::rota rota_warnings)

if(ROTA_BUILD_TESTS)
  add_test(NAME example.tour COMMAND rota_tour)
endif()

# OpenMesh's VectorT leaves its elements uninitialised by design; g++ -O1 (the asan preset) then warns
# inside OpenMesh's property containers (PropertyT::push_back). Not rota's code: silenced for the
# targets that use OpenMesh.
set(rota_openmesh_flags $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

if(ROTA_WITH_OPENMESH)
  add_subdirectory(deform)
endif()

if(ROTA_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
