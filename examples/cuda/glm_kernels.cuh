// SPDX-License-Identifier: MIT
// examples/cuda/glm_kernels.cuh: the same work as cuda_batch.cu's kernels written plainly with GLM
// (its functions are __host__ __device__ under nvcc), for scripts/gpu-check's timing table. Included
// by cuda_batch.cu when ROTA_EXAMPLE_GLM is defined; reads and writes rota's types by named fields.
//   glm_slerp_kernel  glm::slerp (GLM's shortest-path slerp, a linear blend near t's ends)
//   glm_polar_kernel  Higham's scaled Newton iteration X <- (g X + X^-T / g) / 2,
//                     g = sqrt(|X^-1|_F / |X|_F), until the update is below 1e-6 (at most 20
//                     steps; N. J. Higham, "Computing the Polar Decomposition -- with Applications",
//                     1986), stretch = R^T M, with glm::inverse and glm::transpose
//   glm_twist_kernel  Barr's twist about z by hand (the same profile as rota::twist): the point,
//                     the Jacobian J, and the normal normalize(J^-T n) with glm::inverse
#pragma once

#include <cuda.h>  // CUDA_VERSION, which GLM's compiler detection reads (its functions are then __host__ __device__)
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace {

__device__ inline glm::quat to_glm(const rota::quatf& q) {
    return glm::quat(q.w, q.x, q.y, q.z);
}
__device__ inline rota::quatf from_glm(const glm::quat& q) {
    return rota::quatf{q.x, q.y, q.z, q.w};
}
__device__ inline glm::mat3 to_glm(const rota::mat3f& m) {
    glm::mat3 g;
    for (int c = 0; c < 3; ++c) g[c] = glm::vec3(m.col[c].x, m.col[c].y, m.col[c].z);
    return g;
}
__device__ inline rota::mat3f from_glm(const glm::mat3& g) {
    rota::mat3f m;
    for (int c = 0; c < 3; ++c) m.col[c] = rota::vec3f{g[c].x, g[c].y, g[c].z};
    return m;
}

__global__ void glm_slerp_kernel(const rota::quatf* a, const rota::quatf* b, const float* t, rota::quatf* out, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i < n) out[i] = from_glm(glm::slerp(to_glm(a[i]), to_glm(b[i]), t[i]));
}

__global__ void glm_polar_kernel(const rota::mat3f* m, rota::polar_result<float>* out, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    const glm::mat3 mg = to_glm(m[i]);
    const float sign = glm::determinant(mg) < 0 ? -1.0f : 1.0f;
    glm::mat3 x = mg * sign;
    for (int k = 0; k < 20; ++k) {
        const glm::mat3 inv_t = glm::transpose(glm::inverse(x));
        float fx = 0, fi = 0;
        for (int c = 0; c < 3; ++c) fx += glm::dot(x[c], x[c]), fi += glm::dot(inv_t[c], inv_t[c]);
        const float g = sqrtf(sqrtf(fi / fx));
        const glm::mat3 next = (x * g + inv_t * (1.0f / g)) * 0.5f;
        float change = 0;
        for (int c = 0; c < 3; ++c) change = fmaxf(change, glm::length(next[c] - x[c]));
        x = next;
        if (change < 1e-6f) break;
    }
    out[i].rotation = from_glm(x);
    out[i].stretch = from_glm(glm::transpose(x) * mg * sign);
    out[i].sign = sign;
}

__global__ void glm_twist_kernel(float at_origin, float slope, rota::vec3f origin, const rota::vec3f* p,
                                 const rota::vec3f* normal, rota::vec3f* out_p, rota::vec3f* out_n, int n) {
    const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    const glm::vec3 o(origin.x, origin.y, origin.z);
    const glm::vec3 l = glm::vec3(p[i].x, p[i].y, p[i].z) - o;
    const float theta = at_origin + slope * l.z;
    const float c = cosf(theta), s = sinf(theta);
    const glm::vec3 q = o + glm::vec3(c * l.x - s * l.y, s * l.x + c * l.y, l.z);
    // Columns: d/dx, d/dy, d/dz of q.
    const glm::mat3 j(glm::vec3(c, s, 0), glm::vec3(-s, c, 0),
                      glm::vec3(-slope * (s * l.x + c * l.y), slope * (c * l.x - s * l.y), 1));
    const glm::vec3 m =
        glm::normalize(glm::transpose(glm::inverse(j)) * glm::vec3(normal[i].x, normal[i].y, normal[i].z));
    out_p[i] = rota::vec3f{q.x, q.y, q.z};
    out_n[i] = rota::vec3f{m.x, m.y, m.z};
}

}  // namespace
