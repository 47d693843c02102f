# Google Benchmark micro-benchmarks: rota against GLM and Eigen on the same inputs, in one run.
# Every library is compiled with the same flags, ROTA_BENCH_FLAGS (the headline configuration is
# -O2 -march=x86-64-v3: AVX2 + FMA; -march=native additionally enables whatever this CPU has, e.g.
# AVX-512 on recent server parts). No -ffast-math: results hold under strict IEEE arithmetic.
set(ROTA_BENCH_FLAGS "-O2 -march=x86-64-v3" CACHE STRING "Compiler flags for the benchmarks")
separate_arguments(rota_bench_flags UNIX_COMMAND "${ROTA_BENCH_FLAGS}")

add_executable(rota_bench bench_core.cpp bench_memory.cpp)
target_link_libraries(rota_bench PRIVATE rota::rota rota_warnings glm::glm Eigen3::Eigen benchmark::benchmark_main)
target_compile_options(rota_bench PRIVATE ${rota_bench_flags})

if(ROTA_BUILD_TESTS)
  # Benchmarks are not tests: this only keeps the suite building and running (tiny repetition count).
  add_test(NAME bench.smoke COMMAND rota_bench --benchmark_min_time=0.0001 --benchmark_filter=-memory)
endif()
