// Configure-time probe (tests/cpp/CMakeLists.txt): exits 0 where this CPU has AVX2 and FMA, so that
// hairline_tests_avx2 is built only where it can run (its static initialisers may already use them).
int main() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
}
