# Packaging tests: a tiny consumer project is configured, built and run against rota
#   - by add_subdirectory of this source tree,
#   - by FetchContent from this source tree (SOURCE_DIR: no network),
#   - by find_package on the build tree (the exported rotaTargets.cmake),
#   - by find_package on an install tree (cmake --install into a scratch prefix),
#   - by pkg-config on that install tree,
#   - and by the README's own commands and CMake lines (readme.cmake).
set(consumer_source "${CMAKE_CURRENT_LIST_DIR}/consumer")
set(package_binary "${CMAKE_BINARY_DIR}/package-tests")
set(consumer_options
  "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=Release"
  "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"
  "-DROTA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "-DROTA_EXPECTED_VERSION=${PROJECT_VERSION}")

function(rota_consumer_test mode)
  add_test(NAME package.${mode}
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${consumer_source}" "${package_binary}/${mode}"
      --build-generator "${CMAKE_GENERATOR}"
      --build-options ${consumer_options} "-DROTA_CONSUMER_MODE=${mode}" ${ARGN}
      --test-command "${package_binary}/${mode}/rota_consumer")
endfunction()

rota_consumer_test(add_subdirectory)
rota_consumer_test(fetchcontent)
rota_consumer_test(build_tree "-Drota_DIR=${PROJECT_BINARY_DIR}")
rota_consumer_test(install_tree "-DCMAKE_PREFIX_PATH=${package_binary}/prefix")

add_test(NAME package.install
  COMMAND "${CMAKE_COMMAND}" --install "${PROJECT_BINARY_DIR}" --prefix "${package_binary}/prefix")
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP rota_installed)
set_tests_properties(package.install_tree PROPERTIES FIXTURES_REQUIRED rota_installed)

add_test(NAME package.pkg_config
  COMMAND "${CMAKE_COMMAND}"
    "-DPREFIX=${package_binary}/prefix" "-DSOURCE=${consumer_source}/main.cpp"
    "-DOUTPUT=${package_binary}/pkg_config_consumer" "-DCXX=${CMAKE_CXX_COMPILER}"
    -P "${CMAKE_CURRENT_LIST_DIR}/pkg_config.cmake")
set_tests_properties(package.pkg_config PROPERTIES FIXTURES_REQUIRED rota_installed)

# The README's own lines: the header-only install, pkg-config, and the three CMake ways as printed.
add_test(NAME package.readme
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DWORK=${package_binary}/readme"
    "-DCXX=${CMAKE_CXX_COMPILER}" "-DMAIN=${consumer_source}/main.cpp" "-DGENERATOR=${CMAKE_GENERATOR}"
    -P "${CMAKE_CURRENT_LIST_DIR}/readme.cmake")
