# examples/cuda: rota in CUDA kernels (docs/cuda.md), built when CMake finds a CUDA compiler. The
# ctest example.cuda_batch runs it on 10^5 elements where there is a GPU and reports itself skipped
# where there is none (the program's exit status 3). scripts/gpu-check builds it on its own, for the
# GPU it runs on and with GLM's kernels beside rota's.
add_executable(rota_cuda_batch cuda_batch.cu)
target_link_libraries(rota_cuda_batch PRIVATE rota::rota)
target_compile_options(rota_cuda_batch PRIVATE -Werror all-warnings)
set_target_properties(rota_cuda_batch PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON CUDA_EXTENSIONS OFF
                      CUDA_ARCHITECTURES "${ROTA_CUDA_ARCHITECTURES}")
if(ROTA_BUILD_TESTS)
  add_test(NAME example.cuda_batch COMMAND rota_cuda_batch 100000 5)
  set_tests_properties(example.cuda_batch PROPERTIES SKIP_RETURN_CODE 3)
endif()
