# Third-party packages for rota's own tests, examples and benchmarks (the library needs none).
# Everything comes from Debian packages through find_package; a missing one stops the configure
# with the exact package to install.

# rota_require(<package> <debian-package> [extra find_package arguments...])
macro(rota_require package debian_package)
  if(NOT ${package}_FOUND)
    find_package(${package} ${ARGN} QUIET)
  endif()
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "rota: the ${package} package was not found; it is needed for ${rota_require_reason}.\n"
      "On Debian or Ubuntu install it with:  sudo apt-get install ${debian_package}\n"
      "(scripts/test and scripts/demo install it themselves), or turn the part off "
      "(-DROTA_BUILD_TESTS=OFF, -DROTA_BUILD_EXAMPLES=OFF, -DROTA_BUILD_APPS=OFF, -DROTA_BUILD_BENCHMARKS=OFF).")
  endif()
endmacro()

if(ROTA_BUILD_TESTS)
  set(rota_require_reason "the tests (ROTA_BUILD_TESTS)")
  rota_require(glm libglm-dev CONFIG)
  rota_require(doctest doctest-dev CONFIG)
  rota_require(Eigen3 libeigen3-dev 3.3 CONFIG)
endif()

if(ROTA_BUILD_BENCHMARKS)
  set(rota_require_reason "the benchmarks (ROTA_BUILD_BENCHMARKS)")
  rota_require(benchmark libbenchmark-dev CONFIG)
  rota_require(glm libglm-dev CONFIG)
  rota_require(Eigen3 libeigen3-dev 3.3 CONFIG)
endif()

if(ROTA_BUILD_EXAMPLES OR ROTA_BUILD_APPS)
  option(ROTA_WITH_OPENMESH "Build the examples and tools that read and write meshes with OpenMesh" ON)
  set(rota_require_reason "the mesh example and tools (ROTA_WITH_OPENMESH)")
  if(ROTA_WITH_OPENMESH)
    # Debian's OpenMesh 9.0 ships no version file: asking for a version would fail.
    rota_require(OpenMesh libopenmesh-dev CONFIG)
  endif()
endif()

if(ROTA_BUILD_APPS)
  option(ROTA_WITH_GLFW "Build the interactive viewer (GLFW + OpenGL)" ON)
  # The viewer is optional: when one of its packages is missing it is left out with a warning that
  # names the Debian packages, and everything else still builds.
  set(ROTA_BUILD_VIEWER OFF)
  if(ROTA_WITH_GLFW)
    set(rota_viewer_missing "")
    if(NOT ROTA_WITH_OPENMESH)
      set(rota_viewer_missing "OpenMesh (ROTA_WITH_OPENMESH is OFF)")
    endif()
    find_package(glfw3 3.3 CONFIG QUIET)
    if(NOT glfw3_FOUND)
      list(APPEND rota_viewer_missing libglfw3-dev)
    endif()
    find_package(PkgConfig QUIET)
    if(PkgConfig_FOUND)
      pkg_check_modules(rota_epoxy QUIET IMPORTED_TARGET epoxy)
      pkg_check_modules(rota_stb QUIET IMPORTED_TARGET stb)
    endif()
    if(NOT PkgConfig_FOUND)
      list(APPEND rota_viewer_missing pkg-config)
    endif()
    if(NOT rota_epoxy_FOUND)
      list(APPEND rota_viewer_missing libepoxy-dev)
    endif()
    if(NOT rota_stb_FOUND)
      list(APPEND rota_viewer_missing libstb-dev)
    endif()
    if(rota_viewer_missing)
      list(JOIN rota_viewer_missing " " rota_viewer_missing)
      message(WARNING "rota: the viewer (rota-viewer) is not built: missing ${rota_viewer_missing}.\n"
        "On Debian or Ubuntu:  sudo apt-get install libglfw3-dev libepoxy-dev libstb-dev pkg-config\n"
        "(scripts/setup installs them), or configure with -DROTA_WITH_GLFW=OFF to silence this.")
    else()
      set(ROTA_BUILD_VIEWER ON)
    endif()
  endif()
endif()
