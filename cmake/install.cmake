# Install rules, the CMake package (install tree and build tree) and the pkg-config file.
# Everything is architecture independent: a header-only library installs under share/.
include(CMakePackageConfigHelpers)

set(ROTA_CMAKE_DIR "${CMAKE_INSTALL_DATADIR}/cmake/rota" CACHE STRING "Where rotaConfig.cmake is installed")

install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.hpp")
install(TARGETS rota EXPORT rotaTargets)
install(EXPORT rotaTargets NAMESPACE rota:: DESTINATION "${ROTA_CMAKE_DIR}")

configure_package_config_file(cmake/rotaConfig.cmake.in "${PROJECT_BINARY_DIR}/rotaConfig.cmake"
  INSTALL_DESTINATION "${ROTA_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/rotaConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/rotaConfig.cmake" "${PROJECT_BINARY_DIR}/rotaConfigVersion.cmake"
  DESTINATION "${ROTA_CMAKE_DIR}")

# The build tree is a usable package too: find_package(rota) with rota_DIR = this build directory.
export(EXPORT rotaTargets NAMESPACE rota:: FILE "${PROJECT_BINARY_DIR}/rotaTargets.cmake")

configure_file(cmake/rota.pc.in "${PROJECT_BINARY_DIR}/rota.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/rota.pc" DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig")
# pkg-config searches <prefix>/share/pkgconfig by itself only for the prefixes /usr and /usr/local:
# say what any other prefix needs.
install(CODE "
  set(rota_pc_dir \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/pkgconfig\")
  if(NOT CMAKE_INSTALL_PREFIX MATCHES \"^/usr(/local)?/?$\")
    message(STATUS \"rota: for pkg-config, export PKG_CONFIG_PATH=\${rota_pc_dir}\")
  endif()")
