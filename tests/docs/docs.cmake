# Checks of README.md and docs/*.md (python3; left out with a message without it):
#   docs.links     every relative link and header name resolves, and no tracked file names a file
#                  the repository does not have (check_links.py);
#   docs.snippets  every ```cpp block compiles: g++/clang++ -fsyntax-only, the warning flags as
#                  errors, GLM, Eigen and OpenMesh on the include path (check_snippets.py says how
#                  a block is marked as a body, a whole file or a fragment).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "rota: python3 not found: tests docs.links and docs.snippets are not added")
  return()
endif()
add_test(NAME docs.links COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/check_links.py" "${PROJECT_SOURCE_DIR}")

set(rota_snippet_includes "")
foreach(dependency glm::glm Eigen3::Eigen OpenMeshCore)
  if(TARGET ${dependency})
    get_target_property(dirs ${dependency} INTERFACE_INCLUDE_DIRECTORIES)
    foreach(dir IN LISTS dirs)
      # The packages' exported paths (Debian's glm, Eigen3 and OpenMesh have no generator
      # expressions there), less the compiler's own directories: -isystem /usr/include would break
      # the standard library's #include_next.
      if(dir AND NOT dir MATCHES "\\$<" AND NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
        list(APPEND rota_snippet_includes "--isystem=${dir}")
      endif()
    endforeach()
  endif()
endforeach()
list(REMOVE_DUPLICATES rota_snippet_includes)
add_test(NAME docs.snippets
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/check_snippets.py" --cxx "${CMAKE_CXX_COMPILER}"
    --out "${CMAKE_CURRENT_BINARY_DIR}/snippets" ${rota_snippet_includes})
