// The exact predicates on their own, against cases built to sit exactly on, or one rounding off,
// the ray line, and the zero-radius tip decisions of the any-hit queries that use them.
#include "hairline/predicates.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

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

// dd_sum keeps what cancels away in a double sum: the exact expansion first, then its parts.
TEST(DoubleDouble, SumOfCancellingTerms) {
    const exact::DD s = exact::dd_sum(std::array<double, 4>{1e16, 1.0, -1e16, 1e-20});
    EXPECT_EQ(s.hi, 1.0);
    EXPECT_EQ(s.lo, 1e-20);
    const exact::DD z = exact::dd_sum(std::array<double, 3>{0.1, -0.1, 0.0});
    EXPECT_EQ(z.hi, 0.0);
    // (p - o) x d where p - o is 3 long and the line passes 2^-60 from p: the cross product keeps
    // that 2^-60 (times |d|) to double-double precision of itself, where the doubles' product
    // rounds it away.
    const Ray ray{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    const Vec3 p{3.0, 0x1p-60, 0.0};
    const std::array<exact::DD, 3> c = exact::offset_cross(p, ray);  // (p - o) x d = (0, 0, -2^-60)
    EXPECT_EQ(c[0].hi, 0.0);
    EXPECT_EQ(c[1].hi, 0.0);
    EXPECT_EQ(c[2].hi, -0x1p-60);
    // p - o itself not a double: 3 - 1e-16 is kept as 3 and -1e-16.
    const Ray off{{1e-16, 0.0, 0.0}, {0.0, 1.0, 0.0}};
    const std::array<exact::DD, 3> w = exact::offset_cross(Vec3{3.0, 0.0, 0.0}, off);  // z: (p - o)_x d_y
    EXPECT_EQ(w[2].hi, 3.0);
    EXPECT_EQ(w[2].lo, -1e-16);
}

TEST(DoubleDouble, CarriesWhatADoubleDrops) {
    // (1 + 2^-60) - 1 and (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60, both lost in double.
    const exact::DD a = exact::dd(1.0) + exact::dd(0x1p-60);
    const exact::DD b = a - exact::dd(1.0);
    EXPECT_EQ(b.hi, 0x1p-60);
    EXPECT_EQ(b.lo, 0.0);
    const exact::DD c = exact::dd(1.0 + 0x1p-30) * exact::dd(1.0 + 0x1p-30);
    EXPECT_EQ(c.hi, 1.0 + 0x1p-29);
    EXPECT_EQ(c.lo, 0x1p-60);
    EXPECT_TRUE(exact::dd_less(c, exact::dd(1.0 + 0x1p-29) + exact::dd(0x1p-59)));
    EXPECT_FALSE(exact::dd_nonnegative(exact::dd(std::nan(""))));
}

// A point segment (a ball of radius r) one ulp of 1 off the line x = y, z = 0: at distance
// 2^-52 / sqrt 2 from it. The margin's sign must follow r across that distance by a millionth.
TEST(DoubleDouble, BallMarginAtTheRoundingOfUnitCoordinates) {
    const double delta = 0x1p-52, dist = delta / std::sqrt(2.0);
    const Ray ray{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
    for (const double f : {1.0 + 1e-6, 1.0 - 1e-6}) {
        Segment s;
        for (int k = 0; k < 4; ++k) s.p[k] = {1.0, 1.0 + delta, 0.0}, s.r[k] = f * dist;
        EXPECT_EQ(exact::dd_nonnegative(exact::ball_margin(s, 0.3, ray)), f > 1.0) << f;
    }
}

// A straight segment along z (disc u in the plane z = u) one ulp off the diagonal ray, which meets
// the plane z = 1 at (1, 1, 1), 2^-52 from p(1) = (1, 1 + 2^-52, 1).
TEST(DoubleDouble, DiscMarginAtTheRoundingOfUnitCoordinates) {
    const double delta = 0x1p-52;
    const Ray ray{{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}};
    for (const double f : {1.0 + 1e-6, 1.0 - 1e-6}) {
        Segment s;
        for (int k = 0; k < 4; ++k) s.p[k] = {1.0, 1.0 + delta, k / 3.0}, s.r[k] = f * delta;
        s.p[3].z = 1.0;
        EXPECT_EQ(exact::dd_nonnegative(exact::disc_margin(s, 1.0, ray)), f > 1.0) << f;
    }
    // A ray parallel to the discs' planes is the chord case: no margin.
    Segment s;
    for (int k = 0; k < 4; ++k) s.p[k] = {1.0, 1.0, k / 3.0}, s.r[k] = 1.0;
    EXPECT_FALSE(exact::dd_nonnegative(exact::disc_margin(s, 0.5, Ray{{0.0, 0.0, 0.5}, {1.0, 1.0, 0.0}})));
}

TEST(DoubleDouble, WitnessSearchFindsTheLargestMargin) {
    const auto peak = [](double c) {
        return [c](double u) { return exact::dd(-(u - c) * (u - c)); };
    };
    EXPECT_NEAR(exact::witness_in(peak(0.3), 0.0, 1.0), 0.3, 1e-12);
    EXPECT_EQ(exact::witness_in(peak(2.0), 0.0, 1.0), 1.0);  // the range's end
    // A cluster 1e-13 wide next to u = 0, as near a tip.
    EXPECT_NEAR(exact::witness_in(peak(3e-14), 0.0, 1e-13), 3e-14, 1e-24);
    EXPECT_EQ(exact::witness_in(peak(0.5), 0.25, 0.25), 0.25);
}

// Both sides of a witness below the frame's rounding, against the tests' exact reference
// (tests/python/test_exact.py: cone_apex_graze and witness_at_rounding_radius): the ray through a
// cone's zero-radius apex within 1e-16 crosses the round solid there; the ray within 1e-16 of a
// tapered tip passes it by.
TEST(DoubleDouble, ClusterWitnessesBelowTheRounding) {
    Segment cone;
    const double C[4][4] = {{0.0, 0.0, 0.75, 0.0}, {0.0, 0.0, 0.0, 0.25}, {0.0, 0.0, 0.0, 0.25}, {0.0, 0.0, 0.0, 0.25}};
    for (int k = 0; k < 4; ++k) cone.p[k] = {C[k][0], C[k][1], C[k][2]}, cone.r[k] = C[k][3];
    const Ray through{{-0.22499999999999998, 0.375, 0.1499999999999999}, {0.3, -0.5, 0.8}};
    const auto h = round::first_hit(cone, through);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 0.75, 1e-12);
    EXPECT_TRUE(round::any_hit(cone, through));

    Segment tip;
    const double T[4][4] = {{0.0, 0.55, 0.07261576226521194, 0.21877966208958444},
                            {0.8253982474463295, 0.0, 0.6758032098856082, 0.1881070248021844},
                            {-0.0973001765549435, 0.41474242466237166, 0.5500795939014895, 0.03741341773319536},
                            {-0.23148737539357955, 0.8, 0.3116254605558766, 0.0}};
    for (int k = 0; k < 4; ++k) tip.p[k] = {T[k][0], T[k][1], T[k][2]}, tip.r[k] = T[k][3];
    const Ray by{{-0.23148737539357955, 3.599481242042179, -0.7667551658715359}, {0.0, -0.9331604140140597, 0.3594602088091375}};
    EXPECT_FALSE(round::first_hit(tip, by).has_value());
    EXPECT_FALSE(round::any_hit(tip, by));
    EXPECT_FALSE(disc::first_hit(tip, by).has_value());
}

// Witnesses next to a zero-radius tip at P3, against the tests' exact reference (test_exact.py's
// REGRESSIONS sub_rounding_touch_at_tip_crossing and sub_rounding_touch_through_tip_cone): the
// balls and discs that meet the line lie within 2e-16 of u = 1, between the last doubles below 1,
// so they are found only on the reversed segment (u' = 1 - u, world_witness), the first also
// only once its cluster is searched up to u = 1 (kTipGapUlps).
TEST(DoubleDouble, WitnessesNextToATipAtTheSegmentsEnd) {
    const double A[4][4] = {{0.0, -0.7110291908016233, 0.0, 0.1320702294426169},
                            {-0.59283057065773, 0.0, -0.1685598926583307, 0.13207022944261687},
                            {0.0, -0.5775348159493919, 0.0, 0.05446032521271573},
                            {0.0, 0.5414635095034042, 0.0, 0.0}};
    const double B[4][4] = {{-0.9609131210321764, 0.0, -0.53875554248836, 0.10835526678971363},
                            {0.887842398437376, 0.29765809866253723, 0.0, 0.02},
                            {0.0, -0.37514283145043537, 0.0, 0.22355004976074488},
                            {1.192092896e-07, 0.6392730861585276, 0.0, 0.0}};
    const Ray ra{{-2.1921602841175586e-32, -0.2973683510309495, 2.880340450320496}, {0.0, 0.2796106201781177, -0.9601134834401652}};
    const Ray rb{{1.192092896e-07, 2.478175987016303, 3.2790621020089215}, {0.0, -0.489135451259595, -0.8722078366542416}};
    const std::pair<const double(*)[4], Ray> cases[] = {{A, ra}, {B, rb}};
    const double t_touch[] = {3.0, 3.7594962624817585};
    for (int c = 0; c < 2; ++c) {
        Segment seg;
        for (int k = 0; k < 4; ++k) seg.p[k] = {cases[c].first[k][0], cases[c].first[k][1], cases[c].first[k][2]}, seg.r[k] = cases[c].first[k][3];
        const Ray& ray = cases[c].second;
        EXPECT_TRUE(round::any_hit(seg, ray)) << "case " << c;
        EXPECT_TRUE(disc::any_hit(seg, ray, Caps::closed)) << "case " << c;
        const auto h = round::first_hit(seg, ray);
        ASSERT_TRUE(h.has_value()) << "case " << c;
        EXPECT_NEAR(h->t, t_touch[c], 1e-12) << "case " << c;
    }
}

// A ray crossing the centre curve 3.8e-17 in u from a cusp-like tip (r0 = r1 = 0: r ~ 1.9e-34
// there), where no double u is a witness; test_exact.py's REGRESSIONS exact_touch_at_cusp_tip_any.
// Moving the ray 1e-35 off the curve's plane keeps it inside (the reference, at 90 digits: the
// line's least distance from p(u) less r(u) is -1.8e-34), 1e-33 takes it out (+8.1e-34).
TEST(DoubleDouble, CrossingNextToACuspTip) {
    const double C[4][4] = {{0.0, 0.03554986024165463, -0.8753759237210019, 0.0},
                            {0.0, 0.4101595437164518, -0.08131762308321133, 0.0},
                            {0.0, -0.8094772258345717, 0.6719421588344154, 0.04398675463589335},
                            {-0.6200955364388577, 0.21899298582236137, 0.27186775523330386, 0.05}};
    Segment seg;
    for (int k = 0; k < 4; ++k) seg.p[k] = {C[k][0], C[k][1], C[k][2]}, seg.r[k] = C[k][3];
    const Vec3 d{0.0, 0.980907806511444, -0.19447332754109886};
    for (const double off : {0.0, 1e-35, -1e-35, 1e-33, -1e-33}) {
        const Ray ray{{off, -2.9071735592926773, -0.2919559410977053}, d};
        const bool inside = std::fabs(off) < 1e-34;
        EXPECT_EQ(round::any_hit(seg, ray), inside) << "offset " << off;
        EXPECT_EQ(disc::any_hit(seg, ray, Caps::closed), inside) << "offset " << off;
        const auto h = round::first_hit(seg, ray);
        EXPECT_EQ(h.has_value(), inside) << "offset " << off;
        if (h) {
            EXPECT_NEAR(h->t, 3.0, 1e-12);
        }
        // The certificate on its own (the tip at P0).
        const double u = tip_crossing(seg, ray, false);
        EXPECT_EQ(u == u, inside) << "offset " << off;
        if (inside) {
            EXPECT_NEAR(u, 3.8208834e-17, 1e-23);  // the reference's closest approach
        }
    }
}

// test_exact.py's REGRESSIONS round_tip_ray_4e10_from_zero_radius_end: a tip with r = 0.70 u,
// |p'| = 3.08, the ray 4.5e-10 from it nearly along its cone. The ball of the closest approach
// (u = 1.416e-10) misses the line (distance 1.0044e-10, radius 0.9953e-10); those a little
// further out (u = 1.493e-10) meet it, and tip_crossing proves that point instead. With r1 a
// little smaller (r = 0.68 u) the cone no longer reaches the line: no crossing (the reference
// agrees), and none proven.
TEST(DoubleDouble, CrossingPastTheClosestApproachNextToALinearTip) {
    const Ray ray{{-1.9999999991055728, 4.47213595499958e-10, 0.0}, {1.0, 0.0, 0.0}};
    for (const double r1 : {0.234375, 0.2265625}) {
        const Segment seg{{Vec3{0, 0, 0}, Vec3{0, 1, 0.23046875}, Vec3{0, 0, 0}, Vec3{0, 1, 0}}, {0.0, r1, 0.234375, 0.234375}};
        const bool inside = r1 == 0.234375;
        EXPECT_EQ(round::any_hit(seg, ray), inside) << "r1 " << r1;
        const auto h = round::first_hit(seg, ray);
        EXPECT_EQ(h.has_value(), inside) << "r1 " << r1;
        if (h) {
            EXPECT_NEAR(h->t, 1.99999999909, 1e-10);
        }
        const double u = tip_crossing(seg, ray, false);
        EXPECT_EQ(u == u, inside) << "r1 " << r1;
        if (inside) {
            // Where the balls meet the line: |A0 + u B1|^2 < (rho1 u)^2 for u in (0.32971, 0.34817)
            // times the offset (the linear parts; the rest is 1e-10 smaller).
            EXPECT_GT(u, 1.4746e-10);
            EXPECT_LT(u, 1.5570e-10);
        }
    }
}

// test_exact.py's REGRESSIONS tip_crossing_disc_nearly_in_the_line: a tip 82 from the origin
// (r = 0.71 u), the ray 5.4e-14 from it and 5.6e-4 rad from its discs' planes. The bound
// dist (1 + 1 / |cos phi|) fails every disc, and one disc holds a chord 1.2e-14 long at t = 2
// (the reference: [1.9999999999999948, 2.0000000000000069]), found by the disc search. With r1
// 0.85 times as large neither solid meets the line (the reference agrees).
TEST(DoubleDouble, DiscCrossingNextToATipForALineNearlyInItsDiscs) {
    const Ray ray{{49.84384660667225, -48.65586447259491, 82.48873612331754}, {-0.3706537677322748, -0.8912625557195772, -0.26127923996765695}};
    for (const double r1 : {0.23741874341665187, 0.20180593190415408}) {
        const Segment seg{{Vec3{49.10253907120765, -50.43838958403404, 81.96617764338222}, Vec3{50.01800626611767, -50.868950892536226, 82.13837700282072},
                           Vec3{49.10253907120765, -50.43838958403404, 81.96617764338222}, Vec3{50.030117393523625, -50.80866899637256, 81.91626158616884}},
                          {0.0, r1, 0.24028201860820403, 0.24482504686544368}};
        const bool inside = r1 > 0.21;
        EXPECT_EQ(disc::any_hit(seg, ray, Caps::closed), inside) << "r1 " << r1;
        EXPECT_EQ(round::any_hit(seg, ray), inside) << "r1 " << r1;
        const auto h = disc::first_hit(seg, ray, Caps::closed);
        EXPECT_EQ(h.has_value(), inside) << "r1 " << r1;
        if (h) {
            EXPECT_NEAR(h->t, 2.0, 1e-12);
        }
        const double u = tip_crossing(seg, ray, true);
        EXPECT_EQ(u == u, inside) << "r1 " << r1;
    }
}

// test_exact.py's REGRESSIONS line_through_a_cubic_tip_in_its_plane: a tip at P3 with r ~ (1 - u)^3,
// the curve and the ray in the plane x = 0, the ray 3.3e-16 from the tip. It crosses the centre
// curve at 1 - u = 1.1e-16, inside a ball (and disc) of radius 3e-49, far below what the chord
// bound of tip_crossing resolves (~1e-44): W's y and z components vanish identically and its x
// component changes sign over the bracket, which certifies the crossing exactly.
TEST(DoubleDouble, ALineThroughTheCurveInItsPlaneCrossesItNextToACubicTip) {
    const Segment seg{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 1, 0}}, {0.25, 0, 0, 0}};
    const Ray ray{{0.0, 0.9999999999999997, -3.0}, {0.0, 0.0, 1.0}};
    EXPECT_TRUE(round::any_hit(seg, ray));
    EXPECT_TRUE(disc::any_hit(seg, ray, Caps::closed));
    const auto h = round::first_hit(seg, ray);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 3.0, 1e-12);
    // The certificate on its own, the tip at P0 of the reversed segment.
    Segment flipped = seg;
    std::swap(flipped.p[0], flipped.p[3]);
    std::swap(flipped.r[0], flipped.r[3]);
    const double u = tip_crossing(flipped, ray, false);
    ASSERT_TRUE(u == u);
    EXPECT_NEAR(u, 1.1102230246251565e-16, 1e-20);
}

TEST(Exact, RayInEndPlane) {
    Segment s;
    s.p[0] = {0.0, 0.0, 0.0}, s.p[1] = {0.0, 0.0, 0.0}, s.p[2] = {1.0, 0.0, 0.0}, s.p[3] = {1.0, 1.0, 0.0};
    // End 1: the plane through (1, 1, 0) normal to P3 - P2 = (0, 1, 0) is y = 1.
    EXPECT_TRUE(exact::ray_in_end_plane(s, 1, Ray{{0.0, 1.0, 0.0}, {1.0, 0.0, 3.0}}));
    EXPECT_FALSE(exact::ray_in_end_plane(s, 1, Ray{{0.0, 1.0 + 0x1p-52, 0.0}, {1.0, 0.0, 3.0}}));  // one ulp off
    EXPECT_FALSE(exact::ray_in_end_plane(s, 1, Ray{{0.0, 1.0, 0.0}, {1.0, 1e-300, 0.0}}));         // not parallel
    // Coordinates whose products round (0.1 * 0.1, 7 * 0.1): their exact sums still cancel.
    s.p[2] = {0.1, 0.0, 0.0}, s.p[3] = {0.1, 0.3, 0.0};
    EXPECT_TRUE(exact::ray_in_end_plane(s, 1, Ray{{7.0, 0.3, -2.0}, {1.0, 0.0, 1.0}}));
    // End 0 has no tangent direction (P0 == P1): no plane.
    EXPECT_FALSE(exact::ray_in_end_plane(s, 0, Ray{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}));
}
