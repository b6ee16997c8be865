#include "hairline/round.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hairline/disc.hpp"
#include "random_cases.hpp"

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


// Every u whose ball can meet the ray line (|x|, |y| <= r in the frame) lies in a candidate
// range, whether the monotone front or the clipping passes made it; dense sampling checks it.
TEST(CandidateRanges, CoverEveryBallThatCanMeetTheLine) {
    std::mt19937_64 g(7);
    int monotone = 0;
    for (int i = 0; i < 400; ++i) {
        const test::Case c = test::random_case(g, i % 4 == 0 ? 0.5 : (i % 4 == 1 ? 0.999 : (i % 4 == 2 ? 1.01 : 4.0)));
        const Prepared p = prepare(c.seg, c.ray);
        if (p.missed) continue;
        SubRange whole{p.l, 0.0, 1.0};
        monotone += monotone_range(whole, p.f) != MonotoneClip::not_monotone;
        Ranges ranges;
        candidate_ranges(p.l, p.f, ranges);
        for (int k = 0; k <= 20000; ++k) {
            const double u = k / 20000.0;
            const double x = p.l.x(u), y = p.l.y(u), r = p.l.r(u);
            if (!(std::fabs(x) <= r && std::fabs(y) <= r)) continue;
            bool covered = false;
            for (const SubRange& sr : ranges) covered = covered || (u >= sr.a && u <= sr.b);
            ASSERT_TRUE(covered) << "case " << i << " u " << u;
        }
    }
    EXPECT_GT(monotone, 200);  // the front takes most of them
}

// range_after: a range it drops for t_limit has no crossing at or before t_limit, for both
// solids; and just above a range's first entry it keeps the range. The limits are taken at the
// range's own entry and a relative 1e-15 either side of it, where rounding would show.
TEST(CandidateRanges, RangeAfterDropsOnlyRangesWhollyAfterTheLimit) {
    std::mt19937_64 g(17);
    int kept_at_entry = 0;
    for (int i = 0; i < 400; ++i) {
        test::Case c = test::random_case(g, i % 3 == 0 ? 0.3 : (i % 3 == 1 ? 0.99 : 1.02));
        if (i % 2 == 1) {  // far from the origin: the frame's re-centring carries the magnitudes
            for (Vec3& q : c.seg.p) q = q + Vec3{3e3, -2e3, 1e3};
            c.ray.o = c.ray.o + Vec3{3e3, -2e3, 1e3};
        }
        const Prepared p = prepare(c.seg, c.ray);
        if (p.missed) continue;
        Ranges ranges;
        candidate_ranges(p.l, p.f, ranges);
        for (const SubRange& sr : ranges) {
            for (int solid = 0; solid < 2; ++solid) {
                IntervalList<24> out;
                if (solid == 0) round::range_intervals(sr, out);
                else disc::range_intervals(sr, Caps::closed, out);
                if (out.empty()) continue;
                double first = kInfinity;  // in ray t
                for (const Interval& iv : out) first = std::min(first, p.f.t_of(iv.lo.s));
                for (const double t : {first * (1.0 - 1e-15), first, first * (1.0 + 1e-15), first + 1.0}) {
                    const bool drop = range_after(sr, p.f, t);
                    if (t >= first) {
                        EXPECT_FALSE(drop) << "case " << i << " solid " << solid << " t " << t;
                        kept_at_entry += !drop;
                    }
                }
                EXPECT_TRUE(range_after(sr, p.f, first - 1.0)) << "case " << i;  // ranges are ~r long
                EXPECT_FALSE(range_after(sr, p.f, kInfinity));
                EXPECT_FALSE(range_after(sr, p.f, std::nan("")));
            }
        }
    }
    EXPECT_GT(kept_at_entry, 500);
}

TEST(CandidateRanges, MonotoneFrontCutsToTheBandAndAgainWhereTheRadiusShrinks) {
    // A straight segment along x, r = 0.1: the ray at x = -0.5 crosses it.
    const Segment s{{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {0.1, 0.1, 0.1, 0.1}};
    const Ray ray{{-0.5, 0.02, 5}, {0, 0, -1}};
    const Prepared p = prepare(s, ray);
    SubRange sr{p.l, 0.0, 1.0};
    ASSERT_EQ(monotone_range(sr, p.f), MonotoneClip::done);
    const double band = (1.0 + knobs::kMonotoneBandMargin) * 0.1;  // x(u) = 2u - 1 + 0.5 in the frame
    EXPECT_NEAR(sr.a, (0.5 - band) / 2.0, 1e-6);
    EXPECT_NEAR(sr.b, (0.5 + band) / 2.0, 1e-6);
    EXPECT_LE(sr.a, (0.5 - band) / 2.0);  // moved outward, never inward
    EXPECT_GE(sr.b, (0.5 + band) / 2.0);
    // Tapered to a tip at u = 1 next to the ray: the first cut leaves max r much smaller.
    const Segment tip{{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {0.5, 0.3, 0.1, 0.0}};
    const Ray near_tip{{0.999, 0.0, 5}, {0, 0, -1}};
    const Prepared q = prepare(tip, near_tip);
    SubRange sq{q.l, 0.0, 1.0};
    EXPECT_EQ(monotone_range(sq, q.f), MonotoneClip::shrunk);
    // A U-shaped segment (x not monotone) is left to the clipping passes.
    const Segment u{{Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}}, {0.1, 0.1, 0.1, 0.1}};
    const Ray along{{0, 0.5, 5}, {0, 0, -1}};
    const Prepared pu = prepare(u, along);
    SubRange su{pu.l, 0.0, 1.0};
    EXPECT_EQ(monotone_range(su, pu.f), MonotoneClip::not_monotone);
}

// The fast path's interval against a dense minimum (maximum) of z -+ sqrt(D) over the range.
TEST(RoundFastPath, ConcavePieceMatchesTheDenseExtremaAndDeclinesGrazes) {
    int taken = 0;
    test::for_each_candidate_range(11, 300, [&](int i, const SubRange& sr) {
        const round::Polys polys = round::make_polys(sr.l);
        round::Intervals out;
        if (!round::detail::concave_piece(sr, polys, true, out)) return;
        ++taken;
        double lo = kInfinity, hi = -kInfinity, tlo = 0.0, thi = 0.0;
        const int n = 200000;
        for (int k = 0; k <= n; ++k) {
            const double t = double(k) / n, d = polys.D(t);
            if (!(d >= 0.0)) continue;
            const double z = sr.l.z(t), sq = std::sqrt(d);
            if (z - sq < lo) lo = z - sq, tlo = t;
            if (z + sq > hi) hi = z + sq, thi = t;
        }
        if (lo == kInfinity) {
            EXPECT_TRUE(out.empty()) << "case " << i;
            return;
        }
        ASSERT_EQ(out.size(), 1) << "case " << i;
        // Sampling only overestimates the minimum, by O(step^2) at a smooth one.
        const double tol = 1e-7 * std::max(1.0, std::fabs(lo));
        EXPECT_LE(out[0].lo.s, lo + 1e-12) << "case " << i;
        EXPECT_NEAR(out[0].lo.s, lo, tol) << "case " << i << " t " << tlo;
        EXPECT_GE(out[0].hi.s, hi - 1e-12) << "case " << i;
        EXPECT_NEAR(out[0].hi.s, hi, tol) << "case " << i << " t " << thi;
    });
    EXPECT_GT(taken, 150);
    // A ray grazing within the noise floor of D is declined (the general solve decides it).
    const Segment s = straight(0.1);
    const Ray graze{{0.2, 0.1 * (1.0 - 1e-14), 5}, {0, 0, -1}};
    const Prepared p = prepare(s, graze);
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    ASSERT_EQ(ranges.size(), 1);
    round::Intervals out;
    EXPECT_FALSE(round::detail::concave_piece(ranges[0], round::make_polys(ranges[0].l), true, out));
    EXPECT_TRUE(out.empty());
}

// The frame's e1 follows the chord's part across the ray; where the chord lies nearly along the
// ray that part is a small difference, and one Gram-Schmidt pass leaves e1 . e3 at a few ulps of
// |chord| / |across| (1e-10 at 1.7e-6 rad), which x = e1 . (P - o) turns into 3e-7 of error 3200
// units out. to_local's second pass (kFrameSecondPass) keeps it at a few ulps.
TEST(RayFrame, EOneStaysOrthogonalToTheRayForAChordAlongIt) {
    for (const double angle : {1e-2, 1e-4, 1.7e-6, 1e-8}) {
        const Vec3 d{0.3, 3202.0, -0.2};
        const Vec3 e = d / length(d);
        Vec3 n1, n2;
        orthonormal_basis(e, n1, n2);
        const Vec3 p0{0.1, 3202.0, -0.2}, chord = 0.07 * (e + angle * n1);
        const Segment s{{p0, p0 + chord / 3.0, p0 + 2.0 * chord / 3.0, p0 + chord}, {8e-4, 8e-4, 8e-4, 8e-4}};
        const Ray ray{{0, 0, 0}, d};
        RayFrame f = make_frame(ray);
        (void)to_local(s, ray, f);
        EXPECT_LE(std::fabs(dot(f.e1, f.e3)), 8.0 * DBL_EPSILON) << angle;
        EXPECT_LE(std::fabs(dot(f.e2, f.e3)), 8.0 * DBL_EPSILON) << angle;
        EXPECT_NEAR(length(f.e1), 1.0, 8.0 * DBL_EPSILON) << angle;
    }
}

// test_exact.py's REGRESSIONS round_tip_noise_cluster: the ray passes 8.2e-10 from a zero-radius
// tip whose radius grows like 0.0115 u^2; over u < 2e-3 D is below the floor of the whole range
// (set by r = 0.224 at the far end), while the balls miss the ray up to u = 2.7e-4. That wide noise
// cluster is solved again on its own stretch, where the floor is its own: the entry is the exact
// one (the 50-digit reference: t = 2815.9074588412177, u = 2.6675e-4), not the tip, 5e-4 before it.
TEST(RoundNoiseCluster, AWideClusterNextToATipIsSolvedOnItsOwnStretch) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.6265053353427259, 0.0, 0.0}, Vec3{0.6265053353427259, 0.0, 0.0},
                     Vec3{0.22976916377559342, 0.0, -0.05711277142727078}},
                    {0.0, 0.0, 0.0038259340703679545, 0.224102597994908}};
    const Ray ray{{-2.815406227806344, 0.0, 8.19673903251897e-10}, {0.001, 0.0, 0.0}};
    const auto h = round::first_hit(s, ray);
    ASSERT_TRUE(h);
    // 1e-4 of the largest radius over |d|, the judge's tolerance, is 0.0224 in t; the entry is far
    // closer than that.
    EXPECT_NEAR(h->t, 2815.9074588412177, 1e-6);
    EXPECT_NEAR(h->u, 2.6675e-4, 1e-7);
    EXPECT_TRUE(h->entering);
}

// test_exact.py's REGRESSIONS ray_through_centre_beside_thin_tip: the ray passes through the centre
// curve at u = 1e-5 of a tip with r = 0.086 u^3, where r = 9e-17 is below the frame's rounding of x
// and y (~4e-16). The clipping bands (band_floor) keep the range, and the world segment's witness
// gives the touch (the 50-digit reference: a point at t = 0.26858333115165760, u = 1e-5); before,
// a band of that radius cut the range away and the hit was missed.
TEST(RoundThinRange, ARayThroughTheCentreOfASubRoundingBallIsAHit) {
    const Segment s{{Vec3{0.023588824717395207, 0.0, -0.9963597252612892}, Vec3{-0.4857149810753433, 0.7294040635481402, -0.5},
                     Vec3{0.0, 0.3333333333333333, 0.0}, Vec3{0.0, 0.8280943225530537, -0.8319563946584836}},
                    {0.0, 0.0, 0.0, 0.08575548078159098}};
    const Ray ray{{1.1334629960467104, 0.5974443749853442, -1.4596556560421388}, {-4.132383962124132, -2.2243468745412915, 1.7250170350746232}};
    EXPECT_TRUE(round::any_hit(s, ray));
    const auto h = round::first_hit(s, ray);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 0.26858333115165760, 1e-12);
    EXPECT_NEAR(h->u, 1e-5, 1e-9);
    EXPECT_TRUE(disc::any_hit(s, ray, Caps::closed));
}

// test_exact.py's REGRESSIONS round_tip_along_tangent_within_rounding: the ray passes 2e-16 from a
// zero-radius tip P0 (R0 = R1 = 0), running along the tangent P1 - P0 there. The balls next to
// the tip (r ~ 0.23 u^2) miss the line by ~1.6 u^2 (D ~ -2.5 u^4 in 50 digits), but the frame's x
// there, 4e-15, is its rounding: D rose above a floor relative to x^2 for u in [4.7e-8, 5.4e-8]
// and a sliver was reported. Only the solid's interval [0.7527, 0.8706] (the tests' reference).
TEST(RoundNoiseFloor, ARayAlongATipsTangentWithinRoundingMeetsNoBallThere) {
    const Segment s{{Vec3{0.0, -0.4716777429111517, 0.7196241785243367}, Vec3{0, 0, 0}, Vec3{0.0, 0.0, -0.9776781296226642},
                     Vec3{0.0, 0.21041503043284648, 0.0}},
                    {0.0, 0.0, 0.07642822350389082, 0.263610398379243}};
    const Ray ray{{0.0, 2.3418479575223805, -3.572885169988577}, {0.0, -2.740943715692615, 4.181773253944451}};
    const Crossings all = round::all_crossings(s, ray);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[0].t, 0.7526664150048602, 1e-9);
    EXPECT_NEAR(all[1].t, 0.8705788285232581, 1e-9);
}

// Scaling a segment and its ray's origin and range by a power of two is exact, and so is every
// answer's scaling: the solvers' floors and tolerances are relative to the coordinates' size, so
// the crossings come out scaled, bit for bit, and u, v, the normal and the kinds unchanged. (E's
// floor in round.hpp once took D's, of a lower power of length: below a scale of about 2^-42
// the first entry of test_exact.py's round_extremum_floor_of_a_tiny_segment, the case below at
// k = 0, came 0.03 r late.)
TEST(ScaleEquivariance, APowerOfTwoScaleScalesEveryCrossingExactly) {
    std::vector<test::Case> cases;
    cases.push_back({{{Vec3{-1.0510282308295231, 0.9485629015370505, 0.0}, Vec3{-1.0510282308295231, -1.2514370984629495, 0.0},
                       Vec3{0.9489717691704769, -1.2514370984629495, 0.0}, Vec3{0.9489717691704769, 0.9485629015370505, 0.0}},
                      {0.11853023402421614, 0.2327271472884258, 0.16189400644166357, 0.15}},
                     Ray{{-1.9957061786321597, 0.0, -0.1311367556004906}, {2.9935443002267386, 0.0, 0.19670414987998647}}});
    std::mt19937_64 g(29);
    for (int i = 0; i < 60; ++i) cases.push_back(test::random_case(g, i % 3 == 0 ? 0.5 : (i % 3 == 1 ? 1.0 - 1e-5 : 1.05)));
    const auto scaled = [](const test::Case& c, int k) {
        test::Case s = c;
        for (Vec3& p : s.seg.p) p = {std::ldexp(p.x, k), std::ldexp(p.y, k), std::ldexp(p.z, k)};
        for (double& r : s.seg.r) r = std::ldexp(r, k);
        s.ray.o = {std::ldexp(c.ray.o.x, k), std::ldexp(c.ray.o.y, k), std::ldexp(c.ray.o.z, k)};
        s.ray.tmin = std::ldexp(c.ray.tmin, k);
        s.ray.tmax = std::ldexp(c.ray.tmax, k);
        return s;
    };
    const auto same = [](const Crossings& a, const Crossings& b, int k) {
        if (a.size() != b.size()) return false;
        for (int i = 0; i < a.size(); ++i)
            if (!(std::ldexp(a[i].t, k) == b[i].t && a[i].u == b[i].u && a[i].v == b[i].v && a[i].entering == b[i].entering &&
                  a[i].normal.x == b[i].normal.x && a[i].normal.y == b[i].normal.y && a[i].normal.z == b[i].normal.z))
                return false;
        return true;
    };
    int hits = 0;
    for (const test::Case& c : cases) {
        const Crossings round0 = round::all_crossings(c.seg, c.ray), disc0 = disc::all_crossings(c.seg, c.ray);
        hits += !round0.empty();
        for (const int k : {-60, -43, -20, -1, 1, 20, 43, 60}) {
            const test::Case s = scaled(c, k);
            EXPECT_TRUE(same(round0, round::all_crossings(s.seg, s.ray), k)) << "round, k = " << k;
            EXPECT_TRUE(same(disc0, disc::all_crossings(s.seg, s.ray), k)) << "disc, k = " << k;
            EXPECT_EQ(round::any_hit(c.seg, c.ray), round::any_hit(s.seg, s.ray));
            EXPECT_EQ(disc::any_hit(c.seg, c.ray), disc::any_hit(s.seg, s.ray));
            const auto f0 = round::first_hit(c.seg, c.ray), f1 = round::first_hit(s.seg, s.ray);
            ASSERT_EQ(f0.has_value(), f1.has_value());
            if (f0) {
                EXPECT_EQ(std::ldexp(f0->t, k), f1->t);
            }
        }
    }
    EXPECT_GT(hits, 30);  // the cases hit as built (rho < 1 hits, 1.05 mostly misses)
}
