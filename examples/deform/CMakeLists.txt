# rota-deform: the mesh deformer command-line tool (OpenMesh for reading and writing meshes).
add_executable(rota-deform main.cpp)
target_link_libraries(rota-deform PRIVATE rota::rota OpenMeshCore rota_warnings)
target_compile_options(rota-deform PRIVATE ${rota_openmesh_flags})

# rota_mesh_svg: shaded SVG pictures of meshes with rota's camera math (scripts/demo).
add_executable(rota_mesh_svg mesh_svg.cpp)
target_link_libraries(rota_mesh_svg PRIVATE rota::rota OpenMeshCore rota_warnings)
target_compile_options(rota_mesh_svg PRIVATE ${rota_openmesh_flags})

if(ROTA_INSTALL)
  install(TARGETS rota-deform RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

if(ROTA_BUILD_TESTS)
  # The command line on generated meshes in every format, exact against the formulas, and its errors.
  add_executable(test_cli_deform "${PROJECT_SOURCE_DIR}/tests/test_cli_deform.cpp")
  target_link_libraries(test_cli_deform PRIVATE rota_test_main OpenMeshCore)
  target_compile_options(test_cli_deform PRIVATE ${rota_openmesh_flags})
  target_compile_definitions(test_cli_deform PRIVATE "ROTA_DEFORM_EXE=\"$<TARGET_FILE:rota-deform>\""
    "ROTA_CLI_SCRATCH=\"${CMAKE_CURRENT_BINARY_DIR}/cli-scratch\"")
  add_dependencies(test_cli_deform rota-deform)
  add_test(NAME cli.deform COMMAND test_cli_deform)
  add_test(NAME cli.deform_demo COMMAND rota-deform --demo "${CMAKE_CURRENT_BINARY_DIR}/demo")
  add_test(NAME cli.mesh_svg COMMAND rota_mesh_svg "${CMAKE_CURRENT_BINARY_DIR}/demo/bar.obj"
    "${CMAKE_CURRENT_BINARY_DIR}/demo/twist.obj")
  set_tests_properties(cli.deform_demo PROPERTIES FIXTURES_SETUP rota_deform_demo)
  set_tests_properties(cli.mesh_svg PROPERTIES FIXTURES_REQUIRED rota_deform_demo)
endif()
