#include "hairline/round.hpp"

#include <gtest/gtest.h>

using namespace hairline;

namespace {
Segment straight(double r) {
    return {{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {r, r, r, r}};
}
}  // namespace

TEST(Round, PerpendicularHitOnStraightSegment) {
    const Segment s = straight(0.1);
    const Ray ray{{0.2, 0, 5}, {0, 0, -1}};
    const auto h = round::first_hit(s, ray);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.9, 1e-12);
    EXPECT_NEAR(h->u, 0.6, 1e-9);
    EXPECT_TRUE(h->entering);
    EXPECT_NEAR(h->normal.z, 1.0, 1e-9);
    const Crossings all = round::all_crossings(s, ray);
    ASSERT_EQ(all.size(), 2);
    EXPECT_NEAR(all[1].t, 5.1, 1e-12);
    EXPECT_FALSE(all[1].entering);
    EXPECT_TRUE(round::any_hit(s, ray));
}
