# Small programs a user copies from, each built and run as a ctest (example.*). scripts/demo runs
# them on their built-in defaults. The tools (rota-deform, rota-viewer) are in apps/.

# rota_add_example(<name> <source> [LIBS <targets...>] [ARGS <arguments...>])
function(rota_add_example name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBS;ARGS")
  add_executable(rota_${name} ${source})
  target_link_libraries(rota_${name} PRIVATE rota::rota rota_warnings ${arg_LIBS})
  if(ROTA_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND rota_${name} ${arg_ARGS})
  endif()
endfunction()

rota_add_example(tour tour.cpp)
rota_add_example(arcball arcball.cpp)
if(ROTA_WITH_OPENMESH)
  # OpenMesh's VectorT is uninitialised by design; g++ -O1 (the asan preset) warns inside it.
  rota_add_example(deform_mesh deform_mesh.cpp LIBS OpenMeshCore
    ARGS "${CMAKE_CURRENT_SOURCE_DIR}/data/bar.off" "${CMAKE_CURRENT_BINARY_DIR}/bar_twist_bend.obj")
  target_compile_options(rota_deform_mesh PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(CMAKE_CUDA_COMPILER)
  add_subdirectory(cuda)
endif()
