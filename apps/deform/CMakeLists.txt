# rota-deform: the mesh deformer command-line tool; rota_mesh_svg: shaded SVG pictures of meshes
# drawn with rota's camera math (scripts/demo). OpenMesh reads and writes the meshes.
add_executable(rota-deform main.cpp mesh_io.hpp)
target_link_libraries(rota-deform PRIVATE rota_apps_common OpenMeshCore)
target_compile_options(rota-deform PRIVATE ${rota_openmesh_flags})

add_executable(rota_mesh_svg mesh_svg.cpp)
target_link_libraries(rota_mesh_svg PRIVATE rota_apps_common OpenMeshCore)
target_compile_options(rota_mesh_svg PRIVATE ${rota_openmesh_flags})

if(ROTA_INSTALL)
  install(TARGETS rota-deform rota_mesh_svg RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

if(ROTA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
