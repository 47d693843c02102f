# CUDA for rota's device-code test (tests/cuda) and example (examples/cuda); docs/cuda.md. The
# library itself needs nothing: a .cu file includes rota's headers with plain nvcc -std=c++17.
# Enabled when CMake finds a CUDA compiler (check_language); without one the test is reported as
# skipped and the example is not built.
option(ROTA_WITH_CUDA "Build the CUDA test and example when CMake finds a CUDA compiler" ON)
# Compute capability 7.5 as PTX only by default: nvcc's device front end and optimiser check every
# call (the point of the test) and the build skips ptxas, whose machine code for the test's large
# kernels takes minutes; a GPU's driver compiles the PTX at the first launch. scripts/gpu-check
# passes "native" (the machine code of the GPU it runs on).
set(ROTA_CUDA_ARCHITECTURES "75-virtual" CACHE STRING "CUDA_ARCHITECTURES of rota's CUDA test and example")
if(ROTA_WITH_CUDA AND (ROTA_BUILD_TESTS OR ROTA_BUILD_EXAMPLES))
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    enable_language(CUDA)
  else()
    message(STATUS "rota: no CUDA compiler found: the CUDA test is skipped, examples/cuda is not built")
  endif()
endif()
