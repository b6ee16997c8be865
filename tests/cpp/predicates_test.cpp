// The exact predicates on their own, against cases built to sit exactly on, or one rounding off,
// the ray line, and the zero-radius tip decisions of the any-hit queries that use them.
#include "hairline/predicates.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "hairline/disc.hpp"
#include "hairline/round.hpp"

using namespace hairline;

TEST(Exact, SumIsZero) {
    EXPECT_TRUE((exact::sum_is_zero(std::array<double, 4>{1.0, -1.0, 1e-300, -1e-300})));
    // fl(0.1 + 0.2) = 0.30000000000000004 rounds: the exact sum of the three is not 0.
    EXPECT_FALSE((exact::sum_is_zero(std::array<double, 3>{0.1, 0.2, -0.30000000000000004})));
    EXPECT_FALSE((exact::sum_is_zero(std::array<double, 3>{1.0, 1e-30, -1.0})));
    EXPECT_TRUE((exact::sum_is_zero(std::array<double, 2>{0.0, -0.0})));
    // 2^60 + 1 - 2^60 - 1: every partial sum rounds, the exact sum is 0.
    EXPECT_TRUE((exact::sum_is_zero(std::array<double, 4>{0x1p60, 1.0, -0x1p60, -1.0})));
    EXPECT_FALSE((exact::sum_is_zero(std::array<double, 4>{0x1p60, 1.0, -0x1p60, -0.5})));
}

TEST(Exact, OnRayLine) {
    const Ray ray{{0.0, -2.1213203435596424, -2.1213203435596424}, {0.0, 0.7071067811865475, 0.7071067811865475}};
    EXPECT_TRUE(exact::on_ray_line({0, 0, 0}, ray));                             // o + 3 d, exactly
    EXPECT_FALSE(exact::on_ray_line({0, std::nextafter(0.0, 1.0), 0}, ray));     // one denormal off
    EXPECT_FALSE(exact::on_ray_line({0, 0, 1e-17}, ray));
    EXPECT_TRUE(exact::on_ray_line(ray.o, ray));
    // A line whose points are not all representable: o + d is, o + d/3 is not.
    const Ray r2{{1.0, 2.0, 3.0}, {3.0, -3.0, 6.0}};
    EXPECT_TRUE(exact::on_ray_line({4.0, -1.0, 9.0}, r2));
    EXPECT_FALSE(exact::on_ray_line({2.0, 1.0, 5.0 + 0x1p-50}, r2));
    EXPECT_TRUE(exact::on_ray_line({2.0, 1.0, 5.0}, r2));
}

// The two zero-radius tip cases of tests/python/test_exact.py: the ray through the tip exactly
// (every solid touches it: any hit), and one 3e-17 off it (no solid does).
TEST(Exact, ZeroRadiusTipsDecideAnyHit) {
    const Segment through{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 1.0}}, {0, 0, 0, 0.25}};
    const Ray ray{{0.0, -2.1213203435596424, -2.1213203435596424}, {0.0, 0.7071067811865475, 0.7071067811865475}};
    EXPECT_TRUE(round::any_hit(through, ray));
    EXPECT_TRUE(disc::any_hit(through, ray, Caps::closed));
    Ray before = ray;
    before.tmax = 2.9;  // the touch is at t = 3
    EXPECT_FALSE(round::any_hit(through, before));

    const Segment off{{Vec3{0.0, 0.7042602192768865, 6.220049984662844e-09}, Vec3{-0.6051252136710005, 0.0, 0.0},
                       Vec3{0.22544344719261633, 0.0, -0.3}, Vec3{-0.6051252136710005, 0.0, 0.0}},
                      {0.0, 0.053797797988323966, 0.09857786553411989, 0.15719994762921774}};
    const Ray near{{-0.4634748896644349, 0.7042602192768865, -0.9537779143570486}, {437.0652012799169, 0.0, 899.429824850247}};
    EXPECT_FALSE(round::any_hit(off, near));
    EXPECT_FALSE(disc::any_hit(off, near, Caps::closed));
}
