# rota-viewer: the interactive viewer (GLFW window, OpenGL 3.3 core through libepoxy, OpenMesh meshes,
# PNG screenshots through stb_image_write). cmake/dependencies.cmake decides whether it is built.
# The parts: app.cpp (setting up, window, loop), options.cpp (command line), input.cpp (mouse and
# keys), render.cpp (drawing); scene.hpp with camera.hpp, mesh.hpp and compare.hpp is the scene
# without OpenGL, which tests/test_viewer_scene.cpp checks.
# GLFW must not include the system's GL header: libepoxy provides the GL declarations.
# input.cpp is compiled once, for the viewer and for tests/test_viewer_scene.cpp.
add_library(rota_viewer_input OBJECT input.cpp)
target_link_libraries(rota_viewer_input PUBLIC rota_apps_common OpenMeshCore glfw)
target_compile_definitions(rota_viewer_input PUBLIC GLFW_INCLUDE_NONE)
target_compile_options(rota_viewer_input PRIVATE ${rota_openmesh_flags})
add_executable(rota-viewer app.cpp options.cpp render.cpp)
target_link_libraries(rota-viewer PRIVATE rota_viewer_input PkgConfig::rota_epoxy PkgConfig::rota_stb)
target_compile_options(rota-viewer PRIVATE ${rota_openmesh_flags})

if(ROTA_INSTALL)
  install(TARGETS rota-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

if(ROTA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
