# rota in CUDA device code (docs/cuda.md): ctest cuda.*.
#   cuda.device_calls  test_device_calls.cu, compiled by nvcc -std=c++17 -Werror all-warnings (no other
#                      flag: the build is the check that every public function of the pure-math headers
#                      is device code, in float and double, asserts on); run, it executes the kernels'
#                      bodies on the host (and on the GPU where there is one) and writes their results.
#   cuda.host_calls_nosimd  test_host_calls.cpp: the same bodies built by the ordinary C++ compiler
#                      with ROTA_NO_SIMD, compared with those results bit for bit.
#   cuda.host_calls    the same with rota's SIMD paths (as host programs build it): within 4 u, the
#                      differences listed.
#   The same .cu file with asserts off (NDEBUG, ROTA_DISABLE_ASSERTS) is compiled for the device only
#   (PTX, target test_cuda_device_calls_ndebug), as part of the build.
#   cuda.coverage      check_coverage.cmake: every public function name of those headers is called.
#   cuda.batch_in_kernel_refused  nvcc on batch_in_kernel.cu (a kernel calling batch::slerp) fails
#                      with its diagnostic naming rota::batch::slerp: batch:: is host code.
# Without a CUDA compiler: cuda.skipped, which reports the skip (ctest counts it as skipped). With
# ROTA_WITH_CUDA=OFF (cmake/cuda.cmake; the asan and ci-* presets, which would only compile the same
# nvcc code again): no cuda test.
if(NOT ROTA_WITH_CUDA)
  return()
endif()

# cuda.coverage: every public function name of the pure-math headers is called in device_calls.hpp
# (needs no nvcc).
add_test(NAME cuda.coverage
         COMMAND "${CMAKE_COMMAND}" "-DROTA_INCLUDE=${PROJECT_SOURCE_DIR}/include"
                 "-DCALLS=${CMAKE_CURRENT_SOURCE_DIR}/device_calls.hpp" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_coverage.cmake")

if(NOT CMAKE_CUDA_COMPILER)
  add_test(NAME cuda.skipped
           COMMAND sh -c "echo 'rota: no CUDA compiler (nvcc) was found at configure time: the CUDA tests are skipped'; exit 77")
  set_tests_properties(cuda.skipped PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()

# nvcc's own warnings (execution-space calls, constexpr host functions from device code, unknown
# pragmas, long double in device code) are errors; nothing else is passed.
set(rota_cuda_flags -Werror all-warnings)

add_executable(test_cuda_device_calls test_device_calls.cu)
target_link_libraries(test_cuda_device_calls PRIVATE rota::rota)
target_compile_options(test_cuda_device_calls PRIVATE ${rota_cuda_flags})
set_target_properties(test_cuda_device_calls PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON
                      CUDA_EXTENSIONS OFF CUDA_ARCHITECTURES "${ROTA_CUDA_ARCHITECTURES}")

add_library(test_cuda_device_calls_ndebug OBJECT test_device_calls.cu)
target_link_libraries(test_cuda_device_calls_ndebug PRIVATE rota::rota)
target_compile_options(test_cuda_device_calls_ndebug PRIVATE ${rota_cuda_flags})
target_compile_definitions(test_cuda_device_calls_ndebug PRIVATE NDEBUG ROTA_DISABLE_ASSERTS)
set_target_properties(test_cuda_device_calls_ndebug PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON
                      CUDA_EXTENSIONS OFF CUDA_ARCHITECTURES "${ROTA_CUDA_ARCHITECTURES}" CUDA_PTX_COMPILATION ON)

# Optimised, as the batch tests are (the batch group's AVX-512 entry points are built for -O2 use).
add_executable(test_cuda_host_calls test_host_calls.cpp)
target_link_libraries(test_cuda_host_calls PRIVATE rota::rota rota_warnings)
target_compile_options(test_cuda_host_calls PRIVATE -O2)
add_executable(test_cuda_host_calls_nosimd test_host_calls.cpp)
target_link_libraries(test_cuda_host_calls_nosimd PRIVATE rota::rota rota_warnings)
target_compile_options(test_cuda_host_calls_nosimd PRIVATE -O2)
target_compile_definitions(test_cuda_host_calls_nosimd PRIVATE ROTA_NO_SIMD)

set(rota_cuda_results "${CMAKE_CURRENT_BINARY_DIR}/kernel_bodies.txt")
add_test(NAME cuda.device_calls COMMAND test_cuda_device_calls "${rota_cuda_results}")
add_test(NAME cuda.host_calls COMMAND test_cuda_host_calls "${rota_cuda_results}")
add_test(NAME cuda.host_calls_nosimd COMMAND test_cuda_host_calls_nosimd "${rota_cuda_results}")
set_tests_properties(cuda.device_calls PROPERTIES FIXTURES_SETUP rota_cuda_results)
set_tests_properties(cuda.host_calls cuda.host_calls_nosimd PROPERTIES FIXTURES_REQUIRED rota_cuda_results)

add_test(NAME cuda.batch_in_kernel_refused
         COMMAND "${CMAKE_CUDA_COMPILER}" -std=c++17 "-I${PROJECT_SOURCE_DIR}/include" --generate-code=arch=compute_75,code=[compute_75]
                 -ptx "${CMAKE_CURRENT_SOURCE_DIR}/batch_in_kernel.cu" -o "${CMAKE_CURRENT_BINARY_DIR}/batch_in_kernel.ptx")
set_tests_properties(cuda.batch_in_kernel_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "calling a __host__ function\\(\"void rota::batch::slerp<float>")
