# rota-viewer's tests. viewer_check.cpp runs the viewer and checks its pictures (stb_image): the
# errors need no display; the pictures run under xvfb-run (Mesa's llvmpipe), or are skipped with a
# message. test_viewer_scene.cpp checks the scene without OpenGL.
add_executable(rota_viewer_check viewer_check.cpp)
target_link_libraries(rota_viewer_check PRIVATE PkgConfig::rota_stb rota_warnings)
target_compile_features(rota_viewer_check PRIVATE cxx_std_17)
add_dependencies(rota_viewer_check rota-viewer)
set(rota_viewer_check_command $<TARGET_FILE:rota_viewer_check> --viewer $<TARGET_FILE:rota-viewer>
  --out "${CMAKE_CURRENT_BINARY_DIR}/check" --data "${CMAKE_CURRENT_SOURCE_DIR}/data")
add_test(NAME viewer.errors COMMAND ${rota_viewer_check_command} errors)
set(rota_viewer_tests viewer.errors)
find_program(ROTA_XVFB_RUN xvfb-run)
foreach(scenario screenshots camera up compare reference no_gl33)
  if(ROTA_XVFB_RUN)
    add_test(NAME viewer.${scenario} COMMAND "${ROTA_XVFB_RUN}" -a ${rota_viewer_check_command} ${scenario})
    # Two xvfb-run -a started at the same moment can pick the same display number.
    set_tests_properties(viewer.${scenario} PROPERTIES RESOURCE_LOCK rota_xvfb)
  else()
    add_test(NAME viewer.${scenario} COMMAND "${CMAKE_COMMAND}" -E echo
      "SKIP: viewer.${scenario} needs xvfb-run (sudo apt-get install xvfb xauth libgl1-mesa-dri)")
    set_tests_properties(viewer.${scenario} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
  endif()
  list(APPEND rota_viewer_tests viewer.${scenario})
endforeach()
# Under the asan preset LeakSanitizer reports 112 bytes in two calloc'd objects of the OpenGL driver
# (Mesa, loaded by libGLX and unloaded at exit, so its frames cannot even be symbolised and a
# suppression file has nothing to match): not rota's. Leak checking is off for these processes only;
# every other AddressSanitizer and UBSan check stays on.
set_tests_properties(${rota_viewer_tests} PROPERTIES TIMEOUT 60
  ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")

# The scene without OpenGL: camera modes and framing, deformers from the rest mesh, picking, the
# comparison, the up axis, and the input functions (input.cpp; GLFW's codes, no window).
add_executable(test_viewer_scene test_viewer_scene.cpp)
target_link_libraries(test_viewer_scene PRIVATE rota_apps_test_main rota_viewer_input)
target_compile_options(test_viewer_scene PRIVATE ${rota_openmesh_flags})
add_test(NAME viewer.scene COMMAND test_viewer_scene)

# --help prints the usage (no display needed).
add_test(NAME viewer.help COMMAND rota-viewer --help)
set_tests_properties(viewer.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: rota-viewer \\[MESH\\].*--up x\\|y\\|z")
