// docs.snippets checks a CUDA kernel of the docs as host C++: the built-in index variables declared.
#pragma once
struct rota_snippet_uint3 {
    int x, y, z;
};
extern const rota_snippet_uint3 blockIdx, blockDim, threadIdx;
