# The instruction-count guard of issue 19 (docs/bench.md, "Instruction counts"): callgrind_ops runs
# every everyday operation over fixed arrays, compiled at -O2 -DNDEBUG whatever the build type, and
# perf.callgrind fails when an operation's instruction count grows by more than 10 % over the count
# recorded in callgrind_counts.json for this compiler, version and CMAKE_CXX_FLAGS. Skipped (ctest
# reports it) without valgrind or without a record for the configuration. Record one with
#   python3 tests/perf/callgrind_guard.py --record --binary <build>/tests/perf/callgrind_ops \
#     --counts tests/perf/callgrind_counts.json --config "<the key the test prints>"
add_executable(callgrind_ops callgrind_ops.cpp)
target_link_libraries(callgrind_ops PRIVATE rota::rota rota_warnings)
target_compile_options(callgrind_ops PRIVATE -O2 -g0 -UNDEBUG -DNDEBUG)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  string(STRIP "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS}" rota_callgrind_config)
  add_test(NAME perf.callgrind
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/callgrind_guard.py" --binary $<TARGET_FILE:callgrind_ops>
      --counts "${CMAKE_CURRENT_SOURCE_DIR}/callgrind_counts.json" --config "${rota_callgrind_config}")
  set_tests_properties(perf.callgrind PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
endif()
