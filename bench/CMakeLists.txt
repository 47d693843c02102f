# Google Benchmark micro-benchmarks: rota against GLM and Eigen on the same inputs, in one run.
# Every library is compiled with the same flags, ROTA_BENCH_FLAGS (the headline configuration is
# -O2 -march=x86-64-v3: AVX2 + FMA; -march=native additionally enables whatever this CPU has, e.g.
# AVX-512 on recent server parts). No -ffast-math: results hold under strict IEEE arithmetic.
set(ROTA_BENCH_FLAGS "-O2 -march=x86-64-v3" CACHE STRING "Compiler flags for the benchmarks")
separate_arguments(rota_bench_flags UNIX_COMMAND "${ROTA_BENCH_FLAGS}")

add_executable(rota_bench bench_core.cpp bench_memory.cpp bench_slerp.cpp bench_polar.cpp bench_batch.cpp)
target_link_libraries(rota_bench PRIVATE rota::rota rota_warnings glm::glm Eigen3::Eigen benchmark::benchmark_main)
target_compile_options(rota_bench PRIVATE ${rota_bench_flags})

# The everyday operations alone (bench_core.cpp): scripts/bench builds it four times, g++ and
# clang++ at -O2 and at -O2 -march=x86-64-v3, each in its own build folder (build/bench-*).
add_executable(rota_bench_core bench_core.cpp)
target_link_libraries(rota_bench_core PRIVATE rota::rota rota_warnings glm::glm Eigen3::Eigen benchmark::benchmark_main)
target_compile_options(rota_bench_core PRIVATE ${rota_bench_flags})

if(ROTA_BUILD_TESTS)
  # Benchmarks are not tests: this only keeps the suite building and running (tiny repetition count).
  # The out-of-cache (16 Mi) cases and the memory yardstick are left out: they need ~1 GB and seconds.
  add_test(NAME bench.smoke COMMAND rota_bench --benchmark_min_time=0.0001 "--benchmark_filter=-memory|16777216")
endif()
