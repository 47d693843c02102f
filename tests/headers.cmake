# Every public header compiles on its own, with the full warning set, and survives being included
# twice: one generated translation unit per header, all linked into one program.
file(GLOB_RECURSE rota_public_headers CONFIGURE_DEPENDS
  RELATIVE "${PROJECT_SOURCE_DIR}/include" "${PROJECT_SOURCE_DIR}/include/rota/*.hpp")

set(rota_header_sources "${CMAKE_CURRENT_SOURCE_DIR}/support/headers_main.cpp")
set(rota_header_libraries rota::rota rota_warnings)
foreach(header IN LISTS rota_public_headers)
  if(header MATCHES "^rota/detail/")
    continue()  # internal: included through the public headers
  endif()
  string(MAKE_C_IDENTIFIER "${header}" id)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND rota_header_sources "${source}")
endforeach()

list(APPEND rota_header_libraries glm::glm Eigen3::Eigen)
if(TARGET OpenMeshCore)
  list(APPEND rota_header_libraries OpenMeshCore)
elseif("rota/interop/openmesh.hpp" IN_LIST rota_public_headers)
  list(REMOVE_ITEM rota_header_sources "${CMAKE_CURRENT_BINARY_DIR}/headers/rota_interop_openmesh_hpp.cpp")
endif()

add_executable(header_check ${rota_header_sources})
target_link_libraries(header_check PRIVATE ${rota_header_libraries})
# Consumers may build with -Wfloat-equal: the headers compare floating-point values exactly only
# through detail::exactly_equal / equal_mask (templates are checked where the tests instantiate them
# and by package.readme's consumer builds).
target_compile_options(header_check PRIVATE -Wfloat-equal)
add_test(NAME headers COMMAND header_check)

# The layering rule (docs/design.md, "Layers"): a header includes only its own layer or lower ones.
add_test(NAME headers.layers
  COMMAND "${CMAKE_COMMAND}" "-DROTA_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/include" -P
    "${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.cmake")
