// SPDX-License-Identifier: MIT
// tests/cuda/batch_in_kernel.cu: must NOT compile. batch:: is host code under CUDA (docs/cuda.md): a
// kernel that calls it is refused by nvcc with a diagnostic that names the function (ctest
// cuda.batch_in_kernel_refused checks the message). Host code of a .cu file may call it.
#include <rota/batch.hpp>

__global__ void blend(const rota::quatf* a, const rota::quatf* b, const float* t, rota::quatf* out) {
    rota::batch::slerp(a, b, t, out, 4);
}

void host_blend(const rota::quatf* a, const rota::quatf* b, const float* t, rota::quatf* out) {
    rota::batch::slerp(a, b, t, out, 4);
}
