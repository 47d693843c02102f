# tests/cuda/check_coverage.cmake (ctest cuda.coverage, cmake -P): every public function name of the
# pure-math headers (a name declared after ROTA_FUNC in include/rota/{core,rotation,transform,
# interpolate,view,deform,interact}, outside namespace detail) is called in device_calls.hpp, so a new
# function is compiled as device code by cuda.device_calls from the day it is added. Operators are
# called as operators (u + v), not by name, and are not listed. Arguments: -DROTA_INCLUDE=<dir>
# -DCALLS=<device_calls.hpp>.
cmake_minimum_required(VERSION 3.25)
set(private_helpers unbend)  # bend_inverse's private step, run by its apply and jacobian

file(READ "${CALLS}" calls)
set(missing "")
set(count 0)
foreach(layer core rotation transform interpolate view deform interact)
  file(GLOB headers "${ROTA_INCLUDE}/rota/${layer}/*.hpp")
  foreach(header IN LISTS headers)
    # The lines that open or close namespace detail, and the declarations.
    file(STRINGS "${header}" lines REGEX "namespace detail {|}  // namespace (rota::)?detail|ROTA_FUNC")
    set(in_detail FALSE)
    foreach(line IN LISTS lines)
      if(line MATCHES "namespace detail {")
        set(in_detail TRUE)
      elseif(line MATCHES "}  // namespace (rota::)?detail")
        set(in_detail FALSE)
      elseif(NOT in_detail AND line MATCHES "ROTA_FUNC[^{(=]*[ *&]([a-z_][a-z_0-9]*)[ ]*\\(")
        set(name "${CMAKE_MATCH_1}")
        if(name STREQUAL "operator" OR name IN_LIST private_helpers)
          continue()
        endif()
        math(EXPR count "${count} + 1")
        string(REGEX MATCH "[^a-z_0-9]${name}[ ]*[(<]" used "${calls}")
        if(NOT used)
          get_filename_component(file "${header}" NAME)
          list(APPEND missing "${layer}/${file}: ${name}")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES missing)
if(missing)
  list(JOIN missing "\n  " listing)
  message(FATAL_ERROR "tests/cuda/device_calls.hpp does not call:\n  ${listing}")
endif()
message(STATUS "every one of the ${count} ROTA_FUNC declarations of the pure-math headers is called by name in device_calls.hpp")
