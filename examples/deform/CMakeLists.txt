# rota-deform: the mesh deformer command-line tool (OpenMesh for reading and writing meshes).
add_executable(rota-deform main.cpp)
target_link_libraries(rota-deform PRIVATE rota::rota OpenMeshCore rota_warnings)

if(ROTA_INSTALL)
  install(TARGETS rota-deform RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

if(ROTA_BUILD_TESTS)
  # The command line on generated meshes in every format, exact against the formulas, and its errors.
  add_executable(test_cli_deform "${PROJECT_SOURCE_DIR}/tests/test_cli_deform.cpp")
  target_link_libraries(test_cli_deform PRIVATE rota_test_main OpenMeshCore)
  target_compile_definitions(test_cli_deform PRIVATE "ROTA_DEFORM_EXE=\"$<TARGET_FILE:rota-deform>\""
    "ROTA_CLI_SCRATCH=\"${CMAKE_CURRENT_BINARY_DIR}/cli-scratch\"")
  add_dependencies(test_cli_deform rota-deform)
  add_test(NAME cli.deform COMMAND test_cli_deform)
  add_test(NAME cli.deform_demo COMMAND rota-deform --demo "${CMAKE_CURRENT_BINARY_DIR}/demo")
endif()
