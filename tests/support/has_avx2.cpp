// SPDX-License-Identifier: MIT
// Exit status 0 when this CPU runs AVX2 and FMA code (tests/CMakeLists.txt: test batch_avx2).
int main() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
}
