// main of hairline_tests_avx2 (bvh_test.cpp built with -mavx2 -mfma): runs the tests only on a CPU
// that has both, and checks that the build really took the AVX2 paths.
#include <cstdio>

#include <gtest/gtest.h>

#include "hairline/bvh.hpp"

static_assert(hairline::kHasPackets, "hairline_tests_avx2 must be built with AVX2 and FMA");

int main(int argc, char** argv) {
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        std::printf("hairline_tests_avx2: this CPU lacks AVX2 or FMA; skipped (hairline_tests covers the portable paths)\n");
        return 0;
    }
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
