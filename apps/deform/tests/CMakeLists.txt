# rota-deform's and rota_mesh_svg's tests: the command line on generated meshes in every format,
# exact against the formulas, and its errors (cli.deform); the in-memory reader that a fuzzer calls
# (cli.deform_mesh_io); the demo and the SVG pictures of its meshes.
add_executable(test_cli_deform test_cli_deform.cpp)
target_link_libraries(test_cli_deform PRIVATE rota_apps_test_main OpenMeshCore)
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

# The reader a fuzzer calls (mesh_io.hpp): every format from memory, and bad bytes of every kind.
add_executable(test_deform_mesh_io test_mesh_io.cpp)
target_link_libraries(test_deform_mesh_io PRIVATE rota_apps_test_main OpenMeshCore)
target_include_directories(test_deform_mesh_io PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_compile_options(test_deform_mesh_io PRIVATE ${rota_openmesh_flags})
add_test(NAME cli.deform_mesh_io COMMAND test_deform_mesh_io)

# rota_mesh_svg's command line: --help, and a bad --up (one line, status 2).
add_test(NAME cli.mesh_svg_help COMMAND rota_mesh_svg --help)
set_tests_properties(cli.mesh_svg_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: rota_mesh_svg \\[--up x\\|y\\|z\\] MESH")
add_test(NAME cli.mesh_svg_bad_up COMMAND rota_mesh_svg --up w "${CMAKE_CURRENT_BINARY_DIR}/demo/bar.obj")
set_tests_properties(cli.mesh_svg_bad_up PROPERTIES WILL_FAIL ON)
