# Small programs a user copies from, each built and run as a ctest (example.*). scripts/demo runs
# them on their built-in defaults. The tools (rota-deform, rota-viewer) are in apps/.

# rota_add_example(<name> <source> [LIBS <targets...>] [ARGS <arguments...>])
function(rota_add_example name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBS;ARGS")
  add_executable(rota_${name} ${source})
  target_link_libraries(rota_${name} PRIVATE rota::rota rota_warnings ${arg_LIBS})
  if(ROTA_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND rota_${name} ${arg_ARGS})
  endif()
endfunction()

rota_add_example(tour tour.cpp)
