#include "hairline/disc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <iomanip>
#include <tuple>

#include "hairline/round.hpp"
#include "hairline/sampling.hpp"
#include "random_cases.hpp"

using namespace hairline;

namespace {
// Whether the crossings' t are `want`, in order, each within tol: the count is compared first, so
// that a missed or an invented crossing is named, then the first t out of tolerance.
testing::AssertionResult crossings_near(const Crossings& all, std::initializer_list<double> want, double tol) {
    if (static_cast<std::size_t>(all.size()) != want.size())
        return testing::AssertionFailure() << all.size() << " crossings, expected " << want.size();
    int i = 0;
    for (const double t : want) {
        if (!(std::fabs(all[i].t - t) <= tol))  // negated: a NaN t fails
            return testing::AssertionFailure() << std::setprecision(17) << "crossing " << i << ": t = " << all[i].t
                                               << ", expected " << t << " within " << tol;
        ++i;
    }
    return testing::AssertionSuccess();
}

// crossings_near, and the crossings alternate in and out, the first entering.
testing::AssertionResult alternating_crossings_near(const Crossings& all, std::initializer_list<double> want, double tol) {
    if (testing::AssertionResult near = crossings_near(all, want, tol); !near) return near;
    for (int i = 0; i < all.size(); ++i)
        if (all[i].entering != (i % 2 == 0)) return testing::AssertionFailure() << "crossing " << i << " the wrong way";
    return testing::AssertionSuccess();
}

Segment straight(double r) {
    return {{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {r, r, r, r}};
}
}  // namespace

TEST(Disc, ObliqueHitOnStraightSegment) {
    const Segment s = straight(0.1);
    // 45 degrees in the x-z plane through the axis at x = 0.2: enters the tube at z = 0.1.
    const Ray ray{{0.2 - 5, 0, 5}, {1, 0, -1}};
    const auto h = disc::first_hit(s, ray);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.9, 1e-12);
    EXPECT_NEAR(h->normal.z, 1.0, 1e-9);
    EXPECT_TRUE(h->entering);
    const Crossings all = disc::all_crossings(s, ray);
    ASSERT_EQ(all.size(), 2);
    EXPECT_NEAR(all[1].t, 5.1, 1e-12);
}

TEST(Disc, PerpendicularRayLiesInANormalPlane) {
    const Segment s = straight(0.1);
    const Ray ray{{0.2, 0, 5}, {0, 0, -1}};
    const auto h = disc::first_hit(s, ray);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.9, 1e-12);
    EXPECT_NEAR(h->u, 0.6, 1e-12);
}

// Rays tilted by a from the normal planes of a straight tube, through the axis at x = 0.2: the
// plane clip applies below 14 degrees, the extra unclipped solve only within 0.06 degrees
// (needs_unclipped); the entry and exit are exact either way.
TEST(Disc, NearPerpendicularRaysWithAndWithoutTheUnclippedSolve) {
    const Segment s = straight(0.1);
    for (const double a : {0.0, 1e-9, 1e-6, 1e-4, 1e-3, 0.01, 0.1, 0.2, 0.5}) {
        const Vec3 d{std::sin(a), 0, -std::cos(a)};
        const Ray ray{Vec3{0.2, 0, 0} - 5.0 * d, d};
        const Crossings all = disc::all_crossings(s, ray);
        SCOPED_TRACE(testing::Message() << "a=" << a);
        ASSERT_TRUE(crossings_near(all, {5.0 - 0.1 / std::cos(a), 5.0 + 0.1 / std::cos(a)}, 1e-9));
        const Prepared p = prepare(s, ray);
        const bool near_plane = std::tan(a) < disc::knobs::kUnclippedSlopeMargin;
        EXPECT_EQ(disc::needs_unclipped(SubRange{p.l, 0.0, 1.0}), near_plane) << "a=" << a;
    }
}

// A ray nearly parallel to the normal planes around u = 0.3333, whose exit is the rim of disc
// u = 0.33334203435671 where |ds/du| ~ 1e6: N's rounded coefficients put that root 8e-11 off in u,
// and s = z + W/z' there was 8.5e-5 early; the ball-chord form of the rim point (s_at_rim) is
// exact (the value is the exact rational reference's, test_exact.py random_near_plane_rim_exit).
TEST(Disc, RimPointsWhereTheDiscsSweepFastAreExact) {
    const Segment s{{Vec3{0.0, 6.103515625e-05, 0.0}, Vec3{0, 0, 1.0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}},
                    {0.296875, 0.1875, 0.25, 0.25}};
    const Ray ray{{-0.3, 0.5000149011611938, -0.36054687500000004}, {0.3, -0.5, 0.8}};
    const Crossings all = disc::all_crossings(s, ray);
    ASSERT_EQ(all.size(), 2);
    EXPECT_NEAR(all[0].t, 0.4979253076229163, 1e-12);
    EXPECT_NEAR(all[1].t, 1.2425620949147338, 1e-9);
    EXPECT_NEAR(all[1].u, 0.3333420343567126, 1e-9);
}

// The ray runs along a segment that lies on it (P0 = P1 and P3 within 1e-5 of the ray): it
// passes within 1e-5 of the plane of disc 2/3, parallel to it, and N has a near-double root
// there; the exit is that disc's chord end, t = 1 + 0.44444 + 0.25 (reference: 1.6944444444268862).
TEST(Disc, RayAlongTheSegmentLeavesAtTheTurningDisc) {
    const Segment s{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1e-5}}, {0.25, 0.25, 0.25, 0.25}};
    const Ray ray{{-1, 0, 0}, {1, 0, 0}};
    const Crossings all = disc::all_crossings(s, ray);
    ASSERT_EQ(all.size(), 2);
    EXPECT_NEAR(all[1].t, 1.6944444444268862, 1e-9);
}

TEST(Disc, OpenCapsLetTheRayIntoTheTube) {
    const Segment s = straight(0.1);
    // Through the cap at u = 0 (t = 4), then across the wall where 0.05^2 + z^2 = 0.1^2.
    const Ray along{{-5, 0.05, -0.4}, {1, 0, 0.1}};
    const auto closed = disc::first_hit(s, along, Caps::closed);
    ASSERT_TRUE(closed);
    EXPECT_NEAR(closed->t, 4.0, 1e-9);
    const auto open = disc::first_hit(s, along, Caps::open);
    ASSERT_TRUE(open);
    EXPECT_NEAR(open->t, 4.0 + std::sqrt(0.1 * 0.1 - 0.05 * 0.05) / 0.1, 1e-9);
    EXPECT_FALSE(open->entering);
    // Along the axis through both open ends: no wall is crossed.
    EXPECT_FALSE(disc::first_hit(s, Ray{{-5, 0.01, 0}, {1, 0, 0}}, Caps::open));
    EXPECT_TRUE(disc::first_hit(s, Ray{{-5, 0.01, 0}, {1, 0, 0}}, Caps::closed));
}

TEST(Sampling, FindsTheTransversalHit) {
    const Segment s = straight(0.1);
    const Ray ray{{0.2 - 5, 0, 5}, {1, 0, -1}};
    const auto h = sampling::first_hit(s, ray);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.9, 1e-6);
}

// The world-segment helpers of the near-plane rules, against closed forms. Straight segment
// p(u) = c + (0, 0, 3u), ray o = c + (-4, 0, 1.5 + h), d = (1, 0, k): at u = 1/2 the ray crosses the
// disc plane z = c.z + 1.5 at t = -h / k, its foot on the ray is at (4 - h k) / (1 + k^2), so the
// offset along the ray is (-h - 4k) / (k sqrt(1 + k^2)); d . p' = 3k.
TEST(DiscWorld, DiscOffsetAndSlopeMatchClosedForms) {
    for (const double cx : {0.0, 1e4}) {
        for (const double k : {0x1p-30, 0.25}) {
            const double h = 0x1p-40;
            Segment s;
            for (int i = 0; i < 4; ++i) s.p[i] = {cx, 0.0, double(i)}, s.r[i] = 0.1;
            const Ray ray{{cx - 4.0, 0.0, 1.5 + h}, {1.0, 0.0, k}, 0.0, kInfinity};
            const Prepared p = prepare(s, ray);
            const double want = (-h - 4.0 * k) / (k * std::sqrt(1.0 + k * k));
            EXPECT_NEAR(disc::detail::world_disc_offset(p.l, 0.5), want, 1e-14 * std::fabs(want)) << cx << " " << k;
            const disc::detail::WorldSlope ws = disc::detail::world_slope(p.l, 0.5);
            EXPECT_TRUE(ws.resolved);
            EXPECT_NEAR(ws.zp(), 3.0 * k, 1e-15 * k);
        }
    }
    // Parallel to the discs (k = 0) or within rounding of it: no crossing, not resolved.
    Segment s;
    for (int i = 0; i < 4; ++i) s.p[i] = {0.0, 0.0, double(i)}, s.r[i] = 0.1;
    for (const double k : {0.0, 1e-17}) {
        const Ray ray{{-4.0, 0.0, 1.5}, {1.0, 0.0, k}, 0.0, kInfinity};  // named: p.l points at it
        const Prepared p = prepare(s, ray);
        EXPECT_TRUE(std::isnan(disc::detail::world_disc_offset(p.l, 0.5))) << k;
        EXPECT_FALSE(disc::detail::world_slope(p.l, 0.5).resolved) << k;
    }
}

// The fast path's interval against the dense sweep of the ray's crossings with the disc planes:
// every sampled u with N(u) <= 0 puts s(u) = z + W / z' in the interval, and its ends lie within
// one sample step (in s) of the extreme samples. An extreme at an end of the segment where N < 0
// is that end disc's crossing (a cap, reportable as the caps say); elsewhere a rim point.
namespace {
void check_convex_piece_against_sweep(std::uint64_t seed, int n_cases, bool at_ends, int min_taken, int min_misses,
                                      int min_caps) {
    int taken = 0, misses = 0, caps_seen = 0;
    test::for_each_candidate_range(seed, n_cases, [&](int i, const SubRange& sr) {
        const disc::Polys polys = disc::make_polys(sr.l);
        disc::Intervals out;
        const Caps caps = i % 2 == 0 ? Caps::closed : Caps::open;
        if (!disc::detail::convex_piece(sr, polys, caps, out)) return;
        ++taken;
        const Bernstein<2> xp = sr.l.x.derivative(), yp = sr.l.y.derivative(), zp = sr.l.z.derivative();
        double lo = kInfinity, hi = -kInfinity, step = 0.0, last = kInfinity, t_lo = 0.0, t_hi = 0.0;
        const int n = 200000;
        for (int k = 0; k <= n; ++k) {
            const double t = double(k) / n;
            const double x = sr.l.x(t), y = sr.l.y(t), r = sr.l.r(t), q = zp(t);
            const double w = x * xp(t) + y * yp(t), d = r * r - x * x - y * y;
            if (!(w * w - q * q * d <= 0.0)) {
                last = kInfinity;
                continue;
            }
            const double sv = sr.l.z(t) + w / q;
            if (last != kInfinity) step = std::max(step, std::fabs(sv - last));
            last = sv;
            if (sv < lo) lo = sv, t_lo = t;
            if (sv > hi) hi = sv, t_hi = t;
        }
        if (lo == kInfinity) {
            EXPECT_TRUE(out.empty()) << "case " << i;
            ++misses;
            return;
        }
        ASSERT_EQ(out.size(), 1) << "case " << i;
        const double tol = 2.0 * step + 1e-12;
        EXPECT_LE(out[0].lo.s, lo + 1e-12) << "case " << i;
        EXPECT_NEAR(out[0].lo.s, lo, tol) << "case " << i;
        EXPECT_GE(out[0].hi.s, hi - 1e-12) << "case " << i;
        EXPECT_NEAR(out[0].hi.s, hi, tol) << "case " << i;
        // The kind of each end: a cap where the extreme sample is an end of the segment.
        auto expected_kind = [&](double t) {
            if (t == 0.0 && sr.a == 0.0) return BoundaryKind::cap0;
            if (t == 1.0 && sr.b == 1.0) return BoundaryKind::cap1;
            return BoundaryKind::rim;
        };
        for (const auto& [b, t] : {std::pair{out[0].lo, t_lo}, std::pair{out[0].hi, t_hi}}) {
            EXPECT_EQ(b.kind, expected_kind(t)) << "case " << i;
            EXPECT_EQ(b.reportable, b.kind == BoundaryKind::rim || caps == Caps::closed) << "case " << i;
            caps_seen += b.kind != BoundaryKind::rim;
        }
        // Entries only: the same entry, and a hi no later than the exit; an exit through an end
        // face is computed all the same (a scene asks whether the ray crosses an open one).
        disc::Intervals entry;
        ASSERT_TRUE(disc::detail::convex_piece(sr, polys, caps, entry, false));
        ASSERT_EQ(entry.size(), 1);
        EXPECT_EQ(entry[0].lo.s, out[0].lo.s) << "case " << i;
        EXPECT_EQ(entry[0].lo.kind, out[0].lo.kind) << "case " << i;
        EXPECT_GE(entry[0].hi.s, entry[0].lo.s);
        EXPECT_LE(entry[0].hi.s, out[0].hi.s);
        if (out[0].hi.kind != BoundaryKind::rim) {
            EXPECT_EQ(entry[0].hi.s, out[0].hi.s) << "case " << i;
            EXPECT_EQ(entry[0].hi.reportable, out[0].hi.reportable) << "case " << i;
        }
    }, at_ends);
    EXPECT_GT(taken, min_taken);
    EXPECT_GT(misses, min_misses);
    EXPECT_GE(caps_seen, min_caps);
}
}  // namespace

TEST(DiscFastPath, ConvexPieceMatchesTheDenseSweepAndDeclinesTheRest) {
    check_convex_piece_against_sweep(5, 300, false, 150, 20, 0);
    // A ray in a normal plane (z' = 0): the general solve.
    const Segment s = straight(0.1);
    const Ray ray{{0.2, 0.05, 5}, {0, 0, -1}};
    const Prepared p = prepare(s, ray);
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    EXPECT_FALSE(ranges.empty());
    for (const SubRange& sr : ranges) {
        disc::Intervals out;
        EXPECT_FALSE(disc::detail::convex_piece(sr, disc::make_polys(sr.l), Caps::closed, out));
    }
}

// Rays through the end discs: the pieces that reach an end of the segment, with N < 0 there (the
// ray crosses that end face) or N > 0 (it passes beside it).
TEST(DiscFastPath, ConvexPieceAtTheSegmentEndsMatchesTheDenseSweep) {
    check_convex_piece_against_sweep(9, 300, true, 150, 2, 100);
}

// P0, P1, P2 in the plane z = 0, so z' = 1.25 u^2 for a ray along z: a double root of z' at the end
// u = 0, and the ray 2e-16 off end disc 0's plane (its frame W0 is rounding). The discs within
// ~1e-16 of the end fan past the ray and sweep ball 0's chord, z(0) -+ sqrt(r0^2 - rho^2); the
// one-sided sweep's first-order model (z' = z'' u) gave up there (z'' = 0) and the chord was lost.
TEST(DiscSweep, DoubleRootOfTheSlopeAtAnEndSweepsTheEndChord) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{-5e-06, -0.45564242894383256, 0.0}, Vec3{-5e-06, -0.45564242894383256, 0.0},
                     Vec3{0.20594124979416273, 0.0, 0.41688342003012857}},
                    {1.0205418875126162, 1.011556551108546, 0.4047930810760509, 0.3382555900448478}};
    const Ray ray{{-0.0974143345895846, 1.0689778693340202e-06, -0.0799814996164534}, {0, 0, 1}, -kInfinity, kInfinity};
    const double rho2 = ray.o.x * ray.o.x + ray.o.y * ray.o.y;
    const double half = std::sqrt(s.r[0] * s.r[0] - rho2), z0 = -ray.o.z;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(all, {z0 - half, z0 + half}, 1e-9));
        EXPECT_TRUE(all[0].entering);
        EXPECT_TRUE(disc::any_hit(s, ray, caps));
    }
    // Starting inside (a secondary ray), the first crossing is the chord's far end.
    Ray inside = ray;
    inside.tmin = 1e-9;
    const auto h = disc::first_hit(s, inside);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, z0 + half, 1e-9);
    EXPECT_FALSE(h->entering);
}

// A ray 6e-12 from P0, tilted 2.6e-12 from end disc 0's plane: N at the end is far below its noise
// floor, the cluster is solved again on a stretch whose restricted z' is below its rounding, and a
// fold candidate there once took disc 0's far chord end on a random sign (exit 2.81352). The exact
// disc solid is [1.6226179, 2.7487592] (tests/python/reference.py, exact rationals).
TEST(DiscSweep, FoldCandidatesBelowTheSlopeRoundingAreCheckedOnTheWorldSegment) {
    const Segment s{{Vec3{0.0, -3.0517578125e-05, -0.0035683751417955323}, Vec3{0.0, -0.12644176132184132, -0.06779271140828047},
                     Vec3{-0.06779271140828047, -0.3160342338657194, 0.30266187410691847}, Vec3{0.0, -0.11844778394724653, 0.0}},
                    {0.5053173508441311, 0.317694416576881, 0.46558906231223096, 0.7449424996995696}};
    const Ray ray{{-2.3082056819422827, -3.051758410744855e-05, -0.0035683751417955323}, {1.0, 2.59181779218284e-12, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(all, {1.6226179137432344, 2.7487592034428636}, 1e-6));
        EXPECT_FALSE(all[1].entering);
    }
}

// P0 == P2 and P1 == P3: p' = 3 (P1 - P0) (1 - 2u)^2 vanishes to second order at u = 1/2 (the
// curve stops there and goes on the same way). The disc of u = 1/2 has no tangent and is read as
// the whole ball, which holds the nearly equal discs next to it; along these rays the solid is that
// ball's chord (the reference's ball reading). N carries (1 - 2u)^4, so next to u = 1/2 it lies
// within its noise: the edges of that cluster once took the chord ends of the balls there (rim
// points of discs the ray does not reach) and entered 1.7 tol before the ball.
TEST(DiscStationaryPoint, TheRayMeetsTheBallOfTheStationaryPointNotTheBallsBesideIt) {
    struct Case {
        Segment s;
        Ray ray;
    };
    const Case cases[] = {
        {{{Vec3{0.0, 0.0, 0.49999999999999994}, Vec3{-0.2717910532681724, 0.0, 0.125}, Vec3{0.0, 0.0, 0.49999999999999994},
           Vec3{-0.2717910532681724, 0.0, 0.125}},
          {1.2089063888948064, 0.6947046836119652, 1.3893954731302582, 1.59782077230752}},
         Ray{{-0.1665066766766769, 1.4014074752593564, 1.5736450883126298}, {0.0, -0.27093362454851794, -0.2519820848572428}}},
        {{{Vec3{0.1777874996302452, -0.34808557366160287, -0.30332625954020237},
           Vec3{0.3229967087397889, -0.4586573135783334, 0.275},
           Vec3{0.1777874996302452, -0.34808557366160287, -0.30332625954020237},
           Vec3{0.3229967087397889, -0.4586573135783334, 0.275}},
          {1.735767684532048, 2.0142257736898146, 1.0378062549202125, 1.352030246643446}},
         Ray{{-0.43978368689625214, 0.1843462416274606, -0.30332452456489367}, {0.7573839920298283, -0.6529697455602065, 0.0}}},
    };
    for (const Case& k : cases) {
        // Ball u = 1/2: centre (P0 + P1) / 2, radius (r0 + 3 r1 + 3 r2 + r3) / 8; its chord on the ray.
        const Vec3 c = 0.5 * (k.s.p[0] + k.s.p[1]);
        const double r = (k.s.r[0] + 3.0 * k.s.r[1] + 3.0 * k.s.r[2] + k.s.r[3]) / 8.0;
        const Vec3 q = k.ray.o - c;
        const double a = dot(k.ray.d, k.ray.d), b = dot(q, k.ray.d), cc = dot(q, q) - r * r;
        const double h = std::sqrt(b * b - a * cc);
        const double t0 = (-b - h) / a, t1 = (-b + h) / a;
        for (const Caps caps : {Caps::closed, Caps::open}) {
            const Crossings all = disc::all_crossings(k.s, k.ray, caps);
            const auto hit = disc::first_hit(k.s, k.ray, caps);
            ASSERT_TRUE(hit);
            if (t0 >= 0.0) {  // the ray starts outside the ball: in and out through it
                SCOPED_TRACE(static_cast<int>(caps));
                ASSERT_TRUE(crossings_near(all, {t0, t1}, 1e-9));
                EXPECT_NEAR(hit->t, t0, 1e-9);
                EXPECT_TRUE(hit->entering);
            } else {  // it starts inside: the far end only
                ASSERT_EQ(all.size(), 1) << static_cast<int>(caps);
                EXPECT_NEAR(all[0].t, t1, 1e-9);
                EXPECT_NEAR(hit->t, t1, 1e-9);
                EXPECT_FALSE(hit->entering);
            }
        }
    }
}

// A curve folded back on itself along a line: all control points on the y axis but for x = 1.6e-12
// at three of them, so p' nearly vanishes where y turns (|p'| ~ 1e-12 |p''|) and the discs there
// turn through a half-turn within ~1e-12 of u, sweeping the ball about the turning point. A ray
// along y beside the line passes through both turning points' balls: the solid along it is the
// union of their chords (N cannot see the fan's pieces; the disc planes y = const alone give only
// the curve's own y range, which is what the library reported before near-cusps took the ball).
TEST(DiscNearCusp, TheDiscsAboutATurnBackSweepItsBall) {
    const double e = 1.567701704167636e-12;
    const Segment s{{Vec3{e, 0.07704703157779691, 0.0}, Vec3{e, 0.09189647311939345, 0.0}, Vec3{0.0, 0.0, 0.0},
                     Vec3{e, 0.07704703157779691, 0.0}},
                    {0.09934344091911004, 0.09084553405012538, 0.09189647311939345, 0.09084553405012538}};
    const Ray ray{{-0.014800510893646986, -2.247153996515112, 0.001514715920271943}, {0.0, 4.0, 0.0}};
    // y(u) = sum y_i B_i(u); y'(u) = 3 [a (1-u)^2 + 2 b u (1-u) + c u^2] with a, b, c the control
    // differences: its two roots are the turning points.
    const double y[4] = {s.p[0].y, s.p[1].y, s.p[2].y, s.p[3].y};
    const double a = y[1] - y[0], b = y[2] - y[1], c = y[3] - y[2];
    const double qa = a - 2.0 * b + c, qb = 2.0 * (b - a), qc = a;  // a (1-u)^2 + 2b u(1-u) + c u^2 in powers of u
    const double disc = std::sqrt(qb * qb - 4.0 * qa * qc);
    double t_lo = kInfinity, t_hi = -kInfinity;
    for (const double u : {(-qb - disc) / (2.0 * qa), (-qb + disc) / (2.0 * qa)}) {
        ASSERT_TRUE(u > 0.0 && u < 1.0);
        const double B[4] = {(1 - u) * (1 - u) * (1 - u), 3 * u * (1 - u) * (1 - u), 3 * u * u * (1 - u), u * u * u};
        Vec3 ctr{0, 0, 0};
        double r = 0.0;
        for (int k = 0; k < 4; ++k) ctr = ctr + B[k] * s.p[k], r += B[k] * s.r[k];
        const Vec3 q = ray.o - ctr;
        const double A = dot(ray.d, ray.d), Bh = dot(q, ray.d), C = dot(q, q) - r * r;
        const double h = std::sqrt(Bh * Bh - A * C);
        t_lo = std::min(t_lo, (-Bh - h) / A);
        t_hi = std::max(t_hi, (-Bh + h) / A);
    }
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(all, {t_lo, t_hi}, 1e-9));
        EXPECT_TRUE(all[0].entering);
    }
}

// A ray within 1e-9 rad of end disc 0's plane, crossing it 1e-17 from its centre
// (test_exact.py's REGRESSIONS ray_along_end_disc_wedge): the discs of u in [0, 6e-11] carry its
// point in their planes across half the end disc's chord, so the solid along it runs from the end
// disc's crossing to the end ball's chord end (the exact exit is at disc u = 6.2e-11, 1e-10 of r
// from it). The frame's z' over that sliver rounds to 0; before the in-plane end sweep only the
// entry was found, as a touch.
TEST(DiscEndSweep, ARayAlongAnEndDiscCrossesHalfItsChord) {
    const Segment s{{Vec3{-0.6761271156406488, 0.0, 0.0}, Vec3{0.0, 1e-12, 0.713069538565251},
                     Vec3{0.0, 0.0, -0.45207367609916893}, Vec3{0.0, -0.8994600480571555, 0.0}},
                    {0.1749392865569574, 0.10612799765397586, 0.25, 0.15}};
    Ray ray{{-0.6761271208443627, 3.4169666009701305, 0.0}, {7.614522594559422e-09, -5.0, 0.0}};
    ray.tmin = 0.23028478563503826;
    const Vec3 T0 = s.p[1] - s.p[0], q = ray.o - s.p[0];
    const double t_plane = -dot(q, T0) / dot(ray.d, T0);
    const double A = dot(ray.d, ray.d), Bh = dot(q, ray.d), C = dot(q, q) - s.r[0] * s.r[0];
    const double t_chord_end = (-Bh + std::sqrt(Bh * Bh - A * C)) / A;
    const Crossings closed = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(closed.size(), 2);
    EXPECT_TRUE(closed[0].entering);
    EXPECT_NEAR(closed[0].t, t_plane, 1e-9);
    EXPECT_NEAR(closed[1].t, t_chord_end, 1e-8);
    const Crossings open = disc::all_crossings(s, ray, Caps::open);  // the entry is through the open end
    ASSERT_EQ(open.size(), 1);
    EXPECT_FALSE(open[0].entering);
    EXPECT_NEAR(open[0].t, t_chord_end, 1e-8);
}

// W's root 1.3e-12 in u from end 1, the ray 2e-12 rad from end disc 1's plane
// (test_exact.py's REGRESSIONS in_plane_chord_past_end_disc): only the discs below u = 1 sweep
// the end ball's chord, up to the end disc's crossing; the whole chord (the two-sided rule) ran
// 0.43 past it.
TEST(DiscEndSweep, TheChordStopsAtTheEndDiscsCrossing) {
    const Segment s{{Vec3{0.0, 0.203125, 0.0}, Vec3{0.0, 0.203125, 0.0}, Vec3{0.296875, 0.203125, 0.0},
                     Vec3{0.375, 0.203125, 0.0}},
                    {0.17788094455684395, 0.14299779413814942, 0.05, 0.29803042898469045}};
    const Ray ray{{0.37499999999886313, -0.18513716024704696, 1.355280819325472e-07},
                  {7.993997855587593e-13, 0.3699999999999877, -9.529588054285206e-08}};
    const Vec3 q = ray.o - s.p[3];
    const double A = dot(ray.d, ray.d), Bh = dot(q, ray.d), C = dot(q, q) - s.r[3] * s.r[3];
    const double t_chord_start = (-Bh - std::sqrt(Bh * Bh - A * C)) / A;
    const double t_plane = (s.p[3].x - ray.o.x) / ray.d.x;  // end disc 1's plane: x = P3.x
    const Crossings closed = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(closed.size(), 2);
    EXPECT_NEAR(closed[0].t, t_chord_start, 1e-8);
    EXPECT_NEAR(closed[1].t, t_plane, 1e-9);
    EXPECT_FALSE(closed[1].entering);
    const Crossings open = disc::all_crossings(s, ray, Caps::open);  // the exit is through the open end
    ASSERT_EQ(open.size(), 1);
    EXPECT_TRUE(open[0].entering);
}

// A ray through P0 (== P2), 6e-8 rad off end disc 0's plane (test_exact.py's REGRESSIONS
// end_stretch_sweep_through_P0): the discs of u in [0, 8e-9] carry its crossing with their planes
// from P0 across the far half of the end ball's chord, where N is a noise cluster the restricted
// cubics cannot resolve. The stretch's end sweep gives that half chord: in through the end disc at
// P0, out at the chord's end (the 50-digit reference: 2.1809119256330356, 2.2847980072361556).
TEST(DiscEndSweep, AnUnresolvedClusterAtAnEndIsTheEndsSweep) {
    const Segment s{{Vec3{0.0, -1.192092896e-07, -0.10123107686800581}, Vec3{5.960464477539063e-08, 0.31943341449963936, -0.1204786746303339},
                     Vec3{0.0, -1.192092896e-07, -0.10123107686800581}, Vec3{0.5452870593922232, -1.192092896e-07, -0.8456308915671036}},
                    {0.038437846023056166, 0.22483615474433805, 0.1381179829942184, 0.29999999999999993}};
    const Ray ray{{-0.8069374124842232, -1.192092896e-07, -0.10123107686800581}, {0.37, 0.0, 0.0}};
    const double t_plane = (s.p[0].x - ray.o.x) / ray.d.x;             // P0 lies on the ray
    const double t_chord_end = (s.p[0].x + s.r[0] - ray.o.x) / ray.d.x;  // and so ball 0's chord
    const Crossings closed = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(closed.size(), 4);
    EXPECT_TRUE(closed[0].entering);
    EXPECT_NEAR(closed[0].t, t_plane, 1e-9);
    EXPECT_FALSE(closed[1].entering);
    EXPECT_NEAR(closed[1].t, t_chord_end, 1e-7);  // the discs drift 1e-8 from the end's
    const Crossings open = disc::all_crossings(s, ray, Caps::open);  // the entry is through the open end
    ASSERT_EQ(open.size(), 3);
    EXPECT_FALSE(open[0].entering);
    EXPECT_NEAR(open[0].t, t_chord_end, 1e-7);
}

// A fanned end: P3 - P2 = (0, 0, 1.1e-16), so end disc 1 lies in the plane z = 1 and the discs
// within a sliver of u below the end turn from it towards the plane normal to P2 - P1, sweeping a
// wedge of the end ball (test_exact.py's REGRESSIONS exact_ulp_end_tangent). The ray enters
// through end disc 1 (the exact entry, 0.77700); the frame's W / z' at u = 1 had put the entry at
// the end ball's chord start (0.73808).
TEST(DiscFannedEnd, TheRayEntersThroughTheEndDiscNotTheWholeBall) {
    const Segment s{{Vec3{-0.18445842730533335, 1.0, -0.6375856713179711}, Vec3{-0.00812663217270937, 0.42351637700647804, 0.8792750852579743},
                     Vec3{0.0, 0.0, 0.9999999999999999}, Vec3{0.0, 0.0, 1.0}},
                    {0.19456595213061195, 0.19456595213061195, 0.19456595213061195, 0.19456595213061195}};
    const Ray ray{{-3.8571790471428535, -0.4625632968325926, 1.035710300215109}, {4.964219850019656, 0.5953226106337516, -0.04595943797561532}};
    const double t_end_disc = (1.0 - ray.o.z) / ray.d.z;
    const Crossings closed = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(closed.size(), 2);
    EXPECT_TRUE(closed[0].entering);
    EXPECT_NEAR(closed[0].t, t_end_disc, 1e-9);
    EXPECT_NEAR(closed[1].t, 0.81604394751211349, 1e-6);  // the exact exit (the tests' reference), through a rim
    const Crossings open = disc::all_crossings(s, ray, Caps::open);
    ASSERT_EQ(open.size(), 1);
    EXPECT_FALSE(open[0].entering);
}

// world_stretch: the same cubic as the range's restriction, but with z re-centred on the stretch
// and each coefficient to its own size's ulps. Against the points and tangents of the world
// segment (along the ray, z), at both ends of a stretch 1.2e-7 long.
TEST(DiscWorldStretch, TheStretchIsTheSegmentsArcReCentred) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.5, 0.988644150718847, 0.0}, Vec3{0.0, 1e-06, 0.0}, Vec3{0.0, 0.0, 0.0}},
                    {0.2378000705597033, 0.2378000705597033, 0.2378000705597033, 0.2378000705597033}};
    const Ray ray{{-1.0306200041793634, -2.037832877491523, 0.0}, {0.11282722339120967, 0.22309194889513623, 0.0}};
    const Prepared p = prepare(s, ray);
    const SubRange whole{p.l, 0.0, 1.0};
    const double ta = 0.33333327, tb = 0.33333339;
    double shift = 0.0;
    const SubRange q = disc::detail::world_stretch(whole, ta, tb, shift);
    EXPECT_EQ(q.a, ta);
    EXPECT_EQ(q.b, tb);
    EXPECT_EQ(q.l.z.c[0], 0.0);
    EXPECT_NEAR(shift, p.l.z(ta), 1e-15);
    const Vec3 e = ray.d / length(ray.d);
    for (const double t : {0.0, 1.0}) {
        const double u = t == 0.0 ? ta : tb;
        // z along the ray from Q0, and z' per unit of the stretch's t: (b - a) (e . p'(u)).
        EXPECT_NEAR(q.l.z(t), dot(s.point(u) - s.point(ta), e), 1e-16);
        EXPECT_NEAR(q.l.z.derivative()(t), (tb - ta) * dot(s.tangent(u), e), 1e-20);
    }
    // The range's own restriction keeps z' only to the ulps of |z| ~ 2 (4e-16 against ~1e-13).
    EXPECT_GT(q.l.z.derivative().max_abs_coeff(), 0.0);
}

// test_exact.py's REGRESSIONS closed_loop_short_last_span: the exit is a rim point at u =
// 0.3333335 next to a root of z', in a noise cluster of N that the range's restriction could not
// resolve; solved again on the world's stretch it is the exact 12.05528 (50-digit reference:
// [9.1344976256825866, 12.05527852011159]).
TEST(DiscWorldStretch, TheExitNextToAParallelDiscIsFound) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.5, 0.988644150718847, 0.0}, Vec3{0.0, 1e-06, 0.0}, Vec3{0.0, 0.0, 0.0}},
                    {0.2378000705597033, 0.2378000705597033, 0.2378000705597033, 0.2378000705597033}};
    const Ray ray{{-1.0306200041793634, -2.037832877491523, 0.0}, {0.11282722339120967, 0.22309194889513623, 0.0}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(all.size(), 2);
    EXPECT_NEAR(all[0].t, 9.1344976256825866, 1e-9);
    EXPECT_NEAR(all[1].t, 12.05527852011159, 1e-6);
    EXPECT_FALSE(all[1].entering);
}

// test_exact.py's REGRESSIONS seam_at_resolved_stretch_near_fanned_end: a piece of N meets a
// re-solved noise cluster next to an end whose last span is 3e-8 long; the two sides computed s
// at their common point from their own W / z', 7.8e-6 apart, and a false exit and re-entry
// appeared inside the solid. One interval (50-digit reference: [2.172510486878725,
// 3.3957322907233986]).
TEST(DiscSeam, APieceAndAReSolvedStretchMeetWithoutAGap) {
    const Segment s{{Vec3{0.0, 0.1431823182581361, -0.49038403781218154}, Vec3{0.17905955899117199, -0.3542732701206286, 0.0},
                     Vec3{0.0, 0.0, -2.9802322387695312e-08}, Vec3{0.0, 0.0, 0.0}},
                    {0.6044543527885609, 0.6044543527885609, 0.6044543527885609, 0.6044543527885609}};
    const Ray ray{{-2.547996280666058, -0.12141866969140598, -1.070173366638682}, {0.9163653880235626, 0.0, 0.40034294752427646}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(all, {2.172510486878725, 3.3957322907233986}, 1e-9));
    }
}

// test_exact.py's REGRESSIONS fanned_end_exit_inside_cluster: the last span is 6e-8 long, and the
// exit is a rim point 2e-7 from u = 1 inside a noise cluster of N that neither the range nor the
// world segment resolves sideways; its discs move 7e-14 over it, so the stretch is the sweep of
// their planes inside the first one's ball, which ends at the exact exit (50-digit reference:
// [0.0017025303707780819, 0.0022836666223832311], [0.0025613144765180878, 0.0032317471208981565]).
TEST(DiscStretchSweep, AnExitInsideAnUnresolvedClusterIsWhereTheSweepLeavesTheBall) {
    const Segment s{{Vec3{0.6464684985422959, 0.01977969342365138, 0.8180363927065639}, Vec3{-0.9297693507462896, 0.5874970361682306, 0.0},
                     Vec3{0.0, 0.6222474702982401, 5.960464477539063e-08}, Vec3{0.0, 0.6222474702982401, 0.0}},
                    {0.17986715755542879, 0.17677998944167547, 0.2903979605520874, 0.2903979605520874}};
    const Ray ray{{-1.4055714522239153, 1.6018180516575953, -1.1134076595427822}, {634.9630320691413, -489.53036826540716, 597.6470249666583}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(all.size(), 4);
    const double exact[4] = {0.0017025303707780819, 0.0022836666223832311, 0.0025613144765180878, 0.0032317471208981565};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(all[i].t, exact[i], 1e-12) << i;  // 1e-12 in t is 1e-9 along the ray
}

// test_exact.py's REGRESSIONS parallel_to_end_disc_outside_by_rounding: the ray is parallel to end
// disc 0's plane and 1e-17 outside it (the exact reference: no crossing at all); the end's
// one-sided sweep took W0's sign from the frame's rounding and reported the end ball's chord.
TEST(DiscEndSweep, ARayJustOutsideAnEndDiscParallelToItMisses) {
    const Segment s{{Vec3{0.3384214026035457, 0.1715662726052748, 0.0}, Vec3{-0.05432799851901804, -0.1532484329493013, 0.0},
                     Vec3{0.0, 0.0, 0.11653033871096607}, Vec3{-0.2502676712675313, 0.39467021454037465, 2.9802322387695312e-08}},
                    {0.8724259934536661, 0.8724259934536661, 0.8724259934536661, 0.8724259934536661}};
    Ray ray{{0.5657197353795154, -0.10327129646814798, 0.1383211384355703}, {0.0, 0.0, -1.0}};
    ray.tmin = 8.72425993453666e-07;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty()) << static_cast<int>(caps);
        EXPECT_FALSE(disc::first_hit(s, ray, caps)) << static_cast<int>(caps);
        EXPECT_FALSE(disc::any_hit(s, ray, caps)) << static_cast<int>(caps);
    }
}

// test_exact.py's REGRESSIONS near_end_plane_whole_chord: the ray passes through P0 within 4e-7 rad
// of end disc 0's plane; only the discs on the segment's side of the end disc exist, and they
// sweep the far half of the end ball's chord (the 50-digit reference: [1.4559632100922764,
// 2.1088789433056]), so nothing lies in [0, 0.868]. The in-plane rules had taken the whole chord.
TEST(DiscEndSweep, ARayThroughP0NearlyInTheEndPlaneMeetsHalfTheChord) {
    const Segment s{{Vec3{-2.9802322387695312e-08, 0.0, 0.03202133918964545}, Vec3{0.0, 0.0, 0.11116130304666128},
                     Vec3{-0.41247196917805096, 0.0, -0.3372061084603244}, Vec3{0.16666666666666666, 2.9802322387695312e-08, -0.49999999999999994}},
                    {0.6529157332133241, 0.6529157332133241, 0.6529157332133241, 0.6529157332133241}};
    Ray ray{{-1.545353133762172e-07, 1.4559632100922708, 0.03202133918964545}, {8.567042774426734e-08, -0.9999999999999963, 0.0}};
    ray.tmax = 0.8683353460224709;
    EXPECT_FALSE(disc::first_hit(s, ray, Caps::closed));
    EXPECT_FALSE(disc::any_hit(s, ray, Caps::closed));
    ray.tmax = kInfinity;
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_TRUE(crossings_near(all, {1.4559632100922764, 2.1088789433056}, 1e-9));
}

// test_exact.py's REGRESSIONS thin_p0_equals_p2_point_for_chord: P0 == P2, the ray 1.7e-9 rad off
// the normal planes next to z''s double root at u = 0; the discs of u within 9e-13 of u* = 9.2e-5
// sweep disc u*'s chord (the 50-digit reference: [4.7150841263080142, 4.7225311387919726]), which
// N cannot resolve (its roots are one cluster 1e-10 wide): only a point had been reported.
TEST(DiscInPlane, ASweepTooNarrowForNIsTheChordOfItsDisc) {
    const Segment s{{Vec3{0.0, -0.42478298269666215, 0.6724822773880641}, Vec3{0.0, -0.9421317412313712, -0.9740793447047169},
                     Vec3{0.0, -0.42478298269666215, 0.6724822773880641}, Vec3{-0.3431961329532415, 0.0, 0.2269376121447435}},
                    {0.002049701252685651, 0.002049701252685651, 0.002049701252685651, 0.002049701252685651}};
    const Ray ray{{1.7459588240432293, -0.4263737695261922, 0.6724822773880641}, {-0.37, 0.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        ASSERT_EQ(all.size(), 2) << static_cast<int>(caps);
        // 1e-4 r along the ray is 5.5e-7 in t (|d| = 0.37).
        EXPECT_NEAR(all[0].t, 4.7150841263080142, 1e-8);
        EXPECT_NEAR(all[1].t, 4.7225311387919726, 1e-8);
        const auto first = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(first);
        EXPECT_NEAR(first->t, 4.7150841263080142, 1e-8);
    }
}

// test_exact.py's REGRESSIONS near_double_rim_root_next_to_parallel_disc: the ray grazes the rims
// of discs next to one parallel to it; N's two roots there are 7.4e-10 of u apart with N within
// noise between them, so one piece runs across both, and its exit is the rim point at the first
// (the 50-digit reference: [0.49358654868865511, 1.7509813005057206], entering by end disc 1). The
// piece's candidates had been its ends and S's one fold (1.6389).
TEST(DiscPieces, ARootOfNInsideAPieceIsACandidate) {
    const Segment s{{Vec3{6.103515625e-05, 0.0, 5.960464477539063e-08}, Vec3{0.8851884527996665, 0.0, 6.103515625e-05},
                     Vec3{0.6864907701799434, 0.0, 0.0}, Vec3{-0.6035795131439231, 0.0, 0.0}},
                    {0.05, 0.12216012607600532, 0.1554908166376348, 0.05000000000000001}};
    const Ray ray{{-1.0971660606613725, 0.0, -7.552728383033814e-05}, {0.9999999976271522, 0.0, 6.888900992682116e-05}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_TRUE(crossings_near(all, {0.49358654868865511, 1.7509813005057206}, 1e-9));
}

// test_exact.py's REGRESSIONS folded_axis_turn_above_near_cusp_ratio: a segment folded back along
// the x axis, |p'| / |p''| ~ 7e-9 at the turn (u0 = 0.7024), the ray along it inside the tube:
// the discs turn through a half-turn within ~1e-8 of u and sweep ball u0, whose far end is the
// exit (the 50-digit reference: [0.17764223963467223, 0.40636405946865659], entering by end disc
// 0). Above kNearCuspRatio; the bounded sweep (kNearCuspError) takes it.
TEST(DiscNearCusp, ATurnWhoseSweepIsBoundedIsItsBall) {
    const Segment s{{Vec3{0.5624858412286122, -1.192092896e-07, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{-0.4858213279909983, 0.0, 0.0},
                     Vec3{0.026876612405879685, 0.0, 0.0}},
                    {0.17240785482721505, 0.17240785482721505, 0.17240785482721505, 0.17240785482721505}};
    const Ray ray{{1.2730547875876495, -0.057469554744676375, 0.0}, {-3.99999999999991, 8.477318422068289e-07, 0.0}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(all.size(), 2);
    // 1e-4 r along the ray is 4.3e-6 in t (|d| = 4).
    EXPECT_NEAR(all[0].t, 0.17764223963467223, 1e-9);
    EXPECT_NEAR(all[1].t, 0.40636405946865659, 1e-9);
    const Crossings open = disc::all_crossings(s, ray, Caps::open);
    ASSERT_EQ(open.size(), 1);
    EXPECT_NEAR(open[0].t, 0.40636405946865659, 1e-9);
    // The bound is what decides it: kNearCuspRatio alone does not.
    EXPECT_GT(7e-9, disc::knobs::kNearCuspRatio);
}

// test_exact.py's REGRESSIONS end_plane_cluster_witness_placed_by_frame: the ray runs within 1e-13
// of end disc 0's plane; N's roots by the end are one noise cluster, whose witness point the frame
// placed at W / z' with z' ~ 1e-15 there: 2.5e-7 before the solid (the 50-digit reference:
// [7.953494469424647, 7.954308072694148]; 1e-4 r is 8.5e-8 of t).
TEST(DiscClusterWitness, AWitnessNextToAnEndPlaneIsPlacedByTheWorldSegment) {
    const Segment s{{Vec3{-0.6945827251862249, 0.0, 0.0}, Vec3{1.0, 0.0, 0.0}, Vec3{0.0, -0.5, 0.9171078103265402},
                     Vec3{-0.9999999999999999, 0.0, 1.192092896e-07}},
                    {0.0008467435890030783, 0.0008467435890030783, 0.0008467435890030783, 0.0008467435890030783}};
    const Ray ray{{-0.6945827251951927, 7.953461329105145, 0.0}, {1.1275328744974197e-12, -1.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const auto first = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(first) << static_cast<int>(caps);
        const double entry = 7.953494469424647, exit = 7.954308072694148;
        EXPECT_NEAR(first->t, caps == Caps::closed ? entry : exit, 1e-8) << static_cast<int>(caps);
        for (const Hit& c : disc::all_crossings(s, ray, caps))
            EXPECT_TRUE(std::fabs(c.t - entry) <= 1e-8 || std::fabs(c.t - exit) <= 1e-8) << c.t;
    }
}

// test_exact.py's REGRESSIONS witness_noise_decided_p0_equals_p1: a cluster witness that the frame
// decided on noise (W = 0, z' ~ 1e-16 at u = 0.05) lies, by the world segment's offset, 0.68 past
// disc u's centre, outside it: no witness (the 50-digit reference: [3.5280920280850006,
// 3.537288159215529] only). Placed by the world offset it had been a point at 4.2118.
TEST(DiscClusterWitness, AWitnessTheWorldSegmentPutsOutsideItsDiscIsNone) {
    const Segment s{{Vec3{0.0, 0.0, 0.17253028199040332}, Vec3{0.0, 0.0, 0.17253028199040332}, Vec3{0.05, 0.9768643695707988, 0.5573923216472769},
                     Vec3{0.7974696966843742, -0.32653138478611854, 0.0}},
                    {0.27759947551455416, 0.27759947551455416, 0.27759947551455416, 0.27759947551455416}};
    const Ray ray{{-3.534350296223917, 0.2531070918048099, 0.2136713357259644}, {0.993264021960462, -0.09781512925501257, 0.06211910469213213}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(all, {3.5280920280850006, 3.537288159215529}, 1e-9));
    }
}

// test_exact.py's REGRESSIONS stretch_end_at_near_fanned_end_took_chord_end: an end tangent of
// 6e-8, the ray parallel to end disc 1's plane 7e-7 off it; the re-solved stretch by u = 1 ended
// there with N within noise of 0 and z' below its rounding, and took the end ball's chord end (the
// 50-digit reference: [0.0003427948911674817, 0.0021209322255885403]; the entry had been
// 0.00015234, 0.19 r early).
TEST(DiscEndSweep, AStretchEndAtANearlyFannedEndIsCheckedOnTheWorldSegment) {
    const Segment s{{Vec3{0.0, -0.034968825944253656, 0.0}, Vec3{0.0, -0.4575743205312024, -0.22429257179446543},
                     Vec3{5.96046448e-08, 0.47505636007600205, -0.35948013838495285}, Vec3{0.0, 0.47505636007600205, -0.35948013838495285}},
                    {1.385377956701854, 0.5156998010393422, 1.525482332797389, 0.9904034602070124}};
    const Ray ray{{-7.057822339579513e-07, 0.3600726909918927, -1.495522655653237}, {0.000631452655020969, 0.0, 999.9999999998006}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        ASSERT_EQ(all.size(), 2) << static_cast<int>(caps);
        // 1e-4 r along the ray is 1.5e-7 in t (|d| = 1000, r = 1.5).
        EXPECT_NEAR(all[0].t, 0.0003427948911674817, 1e-10);
        EXPECT_NEAR(all[1].t, 0.0021209322255885403, 1e-10);
    }
}

// test_exact.py's REGRESSIONS tip_without_tangent_chord_point: r = 0.2 u^3 and P0 == P1, the ray
// 2.6e-17 off the zero-radius tip: no touch there (the 50-digit reference: [1.3853568660697393,
// 1.7970055071722726] only); the chord rule at the tangent-less end had made the end ball's
// chord, a point where the frame's D rounds to 0, a touch at 2.3899.
TEST(DiscEndChord, AZeroRadiusEndIsLeftToTheExactTipTest) {
    const Segment s{{Vec3{0.0, 0.20411823468746593, -5.7568787350278126e-08}, Vec3{0.0, 0.20411823468746593, -5.7568787350278126e-08},
                     Vec3{-0.5182555269239114, 0.0, 0.0}, Vec3{-0.9787595910908031, 0.0, 0.07434680173379982}},
                    {0.0, 0.0, 0.0, 0.2}};
    const Ray ray{{-2.357123702464452, -0.19029152165275534, -5.7568787350278126e-08}, {0.9862881539026944, 0.16503235280154963, 0.0}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_TRUE(crossings_near(all, {1.3853568660697393, 1.7970055071722726}, 1e-9));
}

// test_exact.py's REGRESSIONS symmetric_stall_ball_exit: P0 == P2 and P1 == P3 (straight, stalling
// at u = 1/2); the ball variant's solid is ball 1/2's chord [30.056397907944498, 306.59911581367034]
// (50 digits), and the exit had come from a piece's end at the edge of N's noise cluster about
// u = 1/2, taken for a rim point: 306.6332, 1.5 tol beyond (1e-4 r is 0.0218 of t here).
TEST(DiscPieces, AClusterEdgeIsNoRimPoint) {
    const Segment s{{Vec3{-0.015484920796160817, -0.32228273818135533, -0.3591498905488737}, Vec3{0.0, -0.38440024637180903, -0.3589043619328709},
                     Vec3{-0.015484920796160817, -0.32228273818135533, -0.3591498905488737}, Vec3{0.0, -0.38440024637180903, -0.3589043619328709}},
                    {0.11590487062075003, 0.05872767473293824, 0.2175547512571279, 0.1614417862904249}};
    const Ray ray{{-0.17607021725888783, -0.35244860769382647, -0.3590306554989227}, {0.001, 0.0, 0.0}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_TRUE(crossings_near(all, {30.056397907944498, 306.59911581367034}, 1e-6));
}

// test_exact.py's REGRESSIONS near_fanned_end_parallel_disc_gap: an end tangent P1 - P0 of 6e-8,
// the ray 6e-8 off end disc 0's plane and parallel to disc u0 = 5.9e-15 (a root of z' inside N's
// noise cluster [0, 1.9e-7] at the end). The discs on the two sides of u0 sweep the two ends of
// ball u0's chord and leave a gap that another part of the segment only half fills: the solid
// has the gap [0.66119, 0.86341] (the tests' reference). The chord rule had taken u0's side
// toward the end, 5.9e-15 long, for long enough to sweep the whole chord, and the piece running
// through the cluster from u = 0 had joined the end disc's crossing to the discs past the cluster.
TEST(DiscStretchSweep, ARootOfTheSlopeInsideAnUnresolvedClusterSplitsItsSweep) {
    const Segment s{{Vec3{0.0, -5.96046448e-08, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{-0.22807672944478358, 0.27245014311621296, 0.5},
                     Vec3{0.0, 0.0, -0.38661532493261985}},
                    {1.2919964344137438, 1.2919964344137438, 1.2919964344137438, 1.2919964344137438}};
    const Ray ray{{1.2327949452626212, 9.074412658501159e-17, -0.3866153249326196},
                  {-0.4227865464948585, -1.0803095053655898e-07, 0.9062292955444219}, 0.00012919964344137438};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        const Crossings all = disc::all_crossings(s, ray, caps);
        // 1e-4 r is 1.3e-4 of t here; the ray starts inside (tmin = 1e-4 r past the surface).
        ASSERT_TRUE(crossings_near(all, {0.6611865475238766, 0.863408375064874, 1.8784136121558375}, 1e-6));
        EXPECT_FALSE(all[0].entering);
        EXPECT_TRUE(all[1].entering);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_pole_in_cluster: an end tangent P1 - P0 of 4.7e-7,
// the ray through P0 nearly parallel to end disc 0 (z' = 0 at u = 1.35e-17). A piece that begins
// with the noise cluster at u = 0, where the ray's point in disc 0 lies 10 r out on one side, had
// its start there at that side's end of the chord: the exit came out 0.2 (= r) past the exact
// 3.93793 (the tests' reference). Past the root of z' in the cluster the piece starts from the
// other end.
TEST(DiscPieces, APieceBeginningWithAClusterAcrossARootOfTheSlopeStartsFromItsOtherSide) {
    const Segment s{{Vec3{-0.7448687130295468, 6.103515625e-05, 0.0}, Vec3{-0.744868362409114, 6.134145959681592e-05, 0.0},
                     Vec3{-0.6649829732372465, 0.284833288832232, -0.9829491616347563}, Vec3{0.0, 0.5090749566858781, 0.0766675304756379}},
                    {0.2, 0.3333333333333333, 0.48305027601236206, 0.3883367025454594}};
    const Ray ray{{0.8548854219285305, -1.8311513662444063, -3.0975404991549462}, {-0.4062421826303926, 0.4650187841359501, 0.7865906301580368}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        // 1e-4 r is 2e-5 of t here (|d| = 1).
        ASSERT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {3.501091403758343, 3.937932108960987}, 1e-6));
    }
}

// test_exact.py's REGRESSIONS near_fanned_tapering_end_sweep: an end tangent of 6.3e-9, the ray
// through P0 along -y, the radius falling fast (r' = -0.095, r0 = 0.0816). The local in-plane
// rule's end sweep ran over the whole range, clipped to the end ball's chord: the exit came out at
// P0 + r0 (2.4469166), 1.03 tol past the exact 2.4468822 (the tests' reference), where the
// shrinking discs end. With open caps the ray starts on the open end disc: only the exit.
TEST(DiscEndSweep, AnEndSweepReachesOnlyAsFarAsTheDiscsStayTheEndBall) {
    const Segment s{{Vec3{0.6998635942512577, 0.0, 0.4948063864064294}, Vec3{0.699863596230668, -6.013601306326637e-09, 0.4948063864064294},
                     Vec3{6.103515625e-05, 0.0, -0.6042861677586714}, Vec3{0.0, 0.0, 0.8188199206475644}},
                    {0.08158665402664364, 0.05, 0.3322698334667046, 0.08158665402664364}};
    const Ray ray{{0.6998635942512577, 2.3653299141341164, 0.4948063864064294}, {0.0, -1.0, 0.0}};
    // 1e-4 r is 8e-6 of t here: the old exit was 3.4e-5 out.
    ASSERT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.3653299141341164, 2.4468822264904126}, 2e-6));
    ASSERT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.4468822264904126}, 2e-6));
}

// test_exact.py's REGRESSIONS near_fanned_parallel_end_disc_sweep_sign: an end tangent P3 - P2 of
// 1.3e-7 along z, the ray horizontal (parallel to end disc 1) and 3e-8 above it; the discs next to
// the end meet the ray 2.3 r from their centres, so it misses (the tests' reference). The
// one-sided sweep from the end took W0's sign from a narrow clipped range whose W carries ulps of
// |x| through x', and swept the whole end chord.
TEST(DiscSweep, TheSweepsSideIsTheWorldSegmentsSignOfW) {
    const Segment s{{Vec3{0.9843581807612733, 0.6926400059182278, 0.0}, Vec3{-0.5821156181769361, -0.7769176243486586, -0.023464849848964908},
                     Vec3{-0.26791320420735765, 0.0, -0.8863717137816901}, Vec3{-0.26791320420735765, 0.0, -0.886371583645551}},
                    {0.3354937469446062, 0.3354937469446062, 0.3354937469446062, 0.3354937469446062}};
    const Ray ray{{2.649264959658645, -0.009352175277564767, -0.8863715539052762}, {-0.9965617952175903, 0.08285281113332166, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {}, 0.0));
        EXPECT_FALSE(disc::first_hit(s, ray, caps));
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
    }
}

// test_exact.py's REGRESSIONS near_fanned_spurious_slope_root: P0 == P2, P1 4.7e-7 from them, the
// ray nearly parallel to disc 0, whose neighbours it crosses 1e7 away: no hit (the tests'
// reference). The frame's z' had a root at u = 9.4e-8 that the world segment's z' does not have,
// and the sweep from it toward the end had invented a hit.
TEST(DiscSweep, ARootOfTheFramesSlopeThatTheWorldSegmentLacksHasNoSweep) {
    const Segment s{{Vec3{0.0, 0.9979050093363946, -0.31622874308128146}, Vec3{-4.6663648397269235e-07, 0.9979039070443557, -0.3162290646341394},
                     Vec3{0.0, 0.9979050093363946, -0.31622874308128146}, Vec3{0.8446088300972052, -0.9844332997482916, -0.9670290413960219}},
                    {0.08354236450324382, 0.3333333333333333, 0.46947492591039813, 0.4761768953177438}};
    const Ray ray{{-0.1629586899923016, 0.4195048407252061, 2.0005021290291234}, {0.0694634765906487, 0.2521525703981466, -0.9651911244212455}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {}, 0.0));
        EXPECT_FALSE(disc::first_hit(s, ray, caps));
    }
}

// test_exact.py's REGRESSIONS near_fanned_parallel_end_disc_sweep_in_noise: end tangent 1.4e-5 of
// the span at u = 0 (P1 - P0 along z), the ray along (1, 1, 0) exactly parallel to end disc 0 and
// 1.4e-7 r above its plane. The discs of u in (0, 1e-7) turn from that plane and sweep the chord
// from the fan's hinge (x = y - 1.354, y = 1) to the ball's far end, where N, about W0^2 = 1e-24,
// lies in its noise (2.5e-15): the one-sided sweep from the end stands for them. The exit is the
// chord's end (2.4330127018922196, the tests' reference), not the hinge at 1.7505.
TEST(DiscSweep, AnEndDiscParallelToTheRayWithinNsNoiseIsSwept) {
    const Segment s{{Vec3{0.0, 1.0, 1.0}, Vec3{0.0, 1.0, 1.0000141421356237}, Vec3{0, 0, 0}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{-1.5909902576697252, -0.23743686707646483, 1.000000068901836}, {0.7071067811865475, 0.7071067811865475, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {1.5562862391685606, 2.4330127018922196}, 1e-6));
    }
}

// test_exact.py's REGRESSIONS double_slope_root_sweep_keeps_w_curvature: P1 == P3, P2 1e-5 above
// them, so z' = -2.12 (1 - u)^2 (a double root at u = 1) and W' = 0 there; the ray along (1, 1, 0)
// parallel to end disc 1 (the plane z = 0) and 1.3e-8 above it. The discs next to u = 1 meet the
// ray only where y < 0, before end ball 1's chord: the solid's entry is the body's, 1.8007359302217938
// (the tests' reference), not the chord's start at 1.6693 that the sweep without W'' took.
TEST(DiscSweep, ADoubleRootOfTheSlopeSweepsFromWsCurvatureLimit) {
    const Segment s{{Vec3{0.0, 1.0, 0.0}, Vec3{0, 0, 0}, Vec3{0.0, 0.0, 1e-05}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.25, 0.5}};
    const Ray ray{{-1.6793786053180502, -1.14904851942814, 1.2919094247258044e-08}, {0.7071067811865475, 0.7071067811865475, 0.0}};
    const auto hit = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 1.8007359302217938, 1e-6);
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.8007359302217938, 3.0392135623730954}, 1e-6));
}

// test_exact.py's REGRESSIONS in_plane_w_root_within_frame_rounding: P0 == P2 == P3 and P1 1e-6
// above them, so every disc is horizontal; the ray passes through P0 in the plane z = 0, end disc
// 0's own. It meets that disc in its chord [1.5, 2.5] (r = 0.5, the tests' reference), the widest
// of the in-plane chords, which W's root at u = 0 places: the frame's W(0) is rounding there.
TEST(DiscInPlane, ARootOfWWithinTheFramesRoundingGivesItsChord) {
    const Segment s{{Vec3{0, 0, 0}, Vec3{0.0, 0.0, 1.0000000000000002e-06}, Vec3{0, 0, 0}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.5, 0.25}};
    const Ray ray{{-1.872658355138089, -0.7022468831767834, 0.0}, {0.9363291775690445, 0.3511234415883917, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {1.5, 2.5}, 1e-6));
    }
}

// test_exact.py's REGRESSIONS fanned_end_wedge_in_two_pieces: a fanned end 0 (P1 - P0 = 1e-11 along
// the ray), P0 == P3 and P2 = (-1, 0, 0). The fan's normals T + lambda a turn through one normal to
// the ray, so its discs hold the end ball's chord but for the stretch between the planes through
// P0 normal to a and to T: two intervals (the tests' reference), the gap 0.84 r wide.
TEST(DiscFannedEnd, AFanThatTurnsThroughTheRayLeavesAGapInTheChord) {
    const Segment s{{Vec3{0, 0, 0}, Vec3{2.9999999999999997e-12, -5e-12, 8e-12}, Vec3{-1.0, 0.0, 0.0}, Vec3{0, 0, 0}}, {0.25, 0.25, 0.25, 0.25}};
    const Ray ray{{-0.5371106495481697, 1.1006229607229285, -1.5606941559676062}, {0.3, -0.5, 0.8}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {1.7812782087025651, 1.7903688318272324, 2.0, 2.2187044413199266}, 1e-6));
    // Open: the crossing at s_T is end disc 0's face, not reported; nor is the exit at s_a, which
    // is end disc 1's face (P3 == P0, that disc's plane the one normal to a): the fan's discs and
    // those beyond it reach only a fold 9.3e-8 short of it (the reference's pieces). (Until the
    // wedge's piece ended at the sliver's last disc, it ended at s_a as a rim, and this asked for it.)
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {1.7812782087025651, 2.2187044413199266}, 1e-6));
}

// test_exact.py's REGRESSIONS fanned_end_gap_covered_by_stretch_piece, whole: the root of z' next to
// the fanned end (u = 4e-18, moved off the end by the world's z') is where the fan's normals turn
// through one normal to the ray; the wedge gives the fan's part there, not a chord, and the gap
// [2.7682, 3.0000] stays open (the tests' reference).
TEST(DiscFannedEnd, ARootOfTheSlopeOffAFannedEndTakesTheWedgeNotAChord) {
    const Segment s{{Vec3{0.7046053852800771, 0.0, 0.31235073095695287}, Vec3{0.7046053852767036, 0.0, 0.31235073095802646},
                     Vec3{0.0, 0.9742833980751651, -0.8394613049094719}, Vec3{0.0, 0.8, 0.8306280805696518}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{1.2212600797239204, -2.469265209274784, 1.935864590760729}, {-0.17221797328949356, 0.8230884030915948, -0.5411713687661125}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {2.5000000000006604, 2.7681579288065574, 3.000000169313632, 4.15902570609496}, 1e-6));
}

// test_exact.py's REGRESSIONS fanned_end_sliver_candidates_are_the_wedges: a fanned end 0 (tangent
// 1e-9 along -x), whose fan turns through one normal to the ray at u = 1.9e-10. N's noise joins
// the piece from u = 0 across that root, and its chord end from past the root had covered the
// wedge's gap between the planes x = 0 (s_T, t = 1.99833) and z = -1 (s_a, t = 2.0): candidates in
// the fan's sliver are the wedge's. Crossings as the tests' reference gives them (the second
// entry, 2.0000000135, to the wedge's s_a, within 2e-8).
TEST(DiscFannedEnd, CandidatesInTheFansSliverAreTheWedges) {
    const Segment s{{Vec3{0.0, 0.0, -1.0}, Vec3{-1e-09, 0.0, -1.0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{-0.5995, 1.0, -2.6}, {0.3, -0.5, 0.8}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {1.4947708958453152, 1.9983333333333335, 2.000000013520121, 2.85705143375543}, 2e-8));
}

// test_exact.py's REGRESSIONS fanned_end_wedge_ray_through_the_end_point: a fanned end 1 (tangent
// 1e-9), the ray along z through P3, so the planes through P3 normal to T and to a both hold the
// ray's point at P3 (s_a = s_T) and the first-order wedge says nothing: the discs hold the half
// chord [2.0, 2.5] (the tests' reference), not the whole chord from 1.5.
TEST(DiscFannedEnd, ARayThroughTheFannedEndPointIsNotSplitIntoTwoPieces) {
    const Segment s{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{3e-10, 0.9999999995, 8.000000000000001e-10}, Vec3{0.0, 1.0, 0.0}}, {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{0.0, 1.0, -2.0}, {0.0, 0.0, 1.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.0, 2.500000000000729}, 1e-6));
}

// test_exact.py's REGRESSIONS fanned_end_parallel_ray_wedge_half: a fanned end (P3 - P2 = 3.7e-12
// along z), the ray along -x exactly parallel to end disc 1, 2.7e-9 above its plane, passing over
// P3. The discs of the fan turn from that plane to the one normal to P2 - P1 and hold only the
// wedge's half of the end ball's chord: the exit is over P3, at x = 0 (3.1447388559431575, the
// tests' reference), not the chord's end r = 0.307 further.
TEST(DiscFannedEnd, ARayParallelToTheEndDiscMeetsTheWedgesHalfOfTheChord) {
    const Segment s{{Vec3{-0.9212337834691056, -0.09380311031560118, 0.0}, Vec3{0.17423175164679594, -5.960464477539063e-08, 0.8613034252322165},
                     Vec3{0.0, -0.46766943338239286, 0.05049624733079652}, Vec3{0.0, -0.46766943338239286, 0.05049624733448632}},
                    {0.3333333333333333, 0.5, 0.3333333333333333, 0.30730599228656086}};
    const Ray ray{{3.144738843413715, -0.46766943338239286, 0.05049625002699202}, {-1.0, 0.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        SCOPED_TRACE(static_cast<int>(caps));
        ASSERT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {2.8197219814345087, 3.1447388559431575}, 1e-6));
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_ray_in_the_limit_plane and
// fanned_end_ray_in_the_fans_limit_plane: P0 == P2, an end tangent P1 - P0 of 1e-5 (and of
// 4.9e-10), the ray along z through P0 in the plane normal to P3 - P2. Against the range's largest
// |x'| (from P3 - P2) the ray lies in the normal planes (kInPlaneSlope); against end 0's own
// tangent it is tilted by 1e-5 (2e-1), and the discs next to that end sweep the half chord
// [2.0, 2.5] (the tests' reference), where the in-plane rule had found [2.0, 2.000003]. Such a
// range is halved towards that end (kInPlaneEndTangentRatio), each part solved on its own.
TEST(DiscInPlane, AnEndTangentFarShorterThanTheRangesIsMeasuredOnItsOwn) {
    struct Case {
        Vec3 p1, p3;
        double exit;
    };
    const Case cases[] = {{{0.0, 9.9999999995e-06, 9.999999999500002e-11}, {0.0, 1.0, 0.0}, 2.5000000000018069},
                          {{1.5e-10, -2.5e-10, 4.0000000000000007e-10}, {0.0, 0.5, 0.0}, 2.5000000000146166}};
    const Ray ray{{0.0, 0.0, -2.0}, {0.0, 0.0, 1.0}};
    for (const Case& c : cases) {
        const Segment s{{Vec3{0, 0, 0}, c.p1, Vec3{0, 0, 0}, c.p3}, {0.5, 0.5, 0.5, 0.5}};
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.0, c.exit}, 1e-6));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {c.exit}, 1e-6));
        const auto h = disc::first_hit(s, ray, Caps::open);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, c.exit, 1e-6);
        EXPECT_FALSE(h->entering);
    }
}

// test_exact.py's REGRESSIONS near_point_segment_parallel_within_ulps and its mirror image: a
// segment shrunk to 1e-6 (P0 == P2 == P3), all its discs normal to P1, the ray through P0 tilted
// 4.4e-17 rad from their planes. The discs next to the ends sweep only the half chord before P0
// ([1.5, 2.0]; the cusp's disc at u = 1/3 taken for its ball, as the near-cusp rule does, reaches
// 2.4907: the tests' reference admits both), not disc 0's whole chord [1.5, 2.5].
TEST(DiscInPlane, ARayTiltedBelowTheFramesRoundingSweepsOnlyTheHalfChordBeforeTheEnd) {
    const Vec3 q{3.0000000000000004e-07, -5.000000000000001e-07, 8.000000000000002e-07};
    const Ray ray{{0.0, -1.695996608010176, -1.0599978800063599}, {0.0, 0.847998304005088, 0.5299989400031799}};
    const Segment a{{Vec3{0, 0, 0}, q, Vec3{0, 0, 0}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.5, 0.25}};
    const Segment b{{Vec3{0, 0, 0}, Vec3{0, 0, 0}, q, Vec3{0, 0, 0}}, {0.25, 0.5, 0.5, 0.5}};
    for (const Segment* s : {&a, &b})
        for (const Caps caps : {Caps::closed, Caps::open}) {
            const Crossings all = disc::all_crossings(*s, ray, caps);
            ASSERT_FALSE(all.empty());
            EXPECT_NEAR(all[0].t, 1.5, 1e-9);
            const double exit = all[all.size() - 1].t;
            EXPECT_TRUE(std::fabs(exit - 2.0) < 1e-6 || std::fabs(exit - 2.4907407407405433) < 1e-6) << exit;
        }
}

// world_slope_sign: the sign of d . p'(u) over [ua, ub] from the world segment in double-double,
// placed for slopes far below what world_slope resolves, and 0 across a root of z' or at a zero.
TEST(DiscWorldSlope, TheSignOfTheSlopeIsPlacedFromTheControlPointsInDoubleDouble) {
    const Vec3 q{3.0000000000000004e-07, -5.000000000000001e-07, 8.000000000000002e-07};
    const Ray ray{{0.0, -1.695996608010176, -1.0599978800063599}, {0.0, 0.847998304005088, 0.5299989400031799}};
    const Segment s{{Vec3{0, 0, 0}, q, Vec3{0, 0, 0}, Vec3{0, 0, 0}}, {0.5, 0.5, 0.5, 0.25}};
    const Prepared p = prepare(s, ray);
    // z' = 3 (1 - u)(1 - 3u) d.q, d.q < 0: negative below u = 1/3, positive above, 0 at 1/3 and 1.
    ASSERT_LT(dot(ray.d, q), 0.0);
    EXPECT_FALSE(disc::detail::world_slope(p.l, 0.0).resolved);
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.0, 0.0), -1);
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.0, 0.3), -1);
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.4, 0.9), 1);
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.2, 0.5), 0);   // across the root at 1/3
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.5, 1.0), 0);   // 0 at u = 1
    EXPECT_EQ(disc::detail::world_slope_sign(p.l, 0.6, 0.5), 0);   // not an interval
    LocalSegment unknown = p.l;
    unknown.world = nullptr;
    EXPECT_EQ(disc::detail::world_slope_sign(unknown, 0.0, 0.3), 0);
}

// test_exact.py's REGRESSIONS fanned_end_gap_covered_by_stretch_piece, its first part: next to a
// fanned end 0 (tangent 3.5e-12) the noise cluster [0, 2.8e-8] is solved again on its own stretch,
// where z' has a root at u = 4e-18. The stretch's piece begins at u = 0 with the end disc's
// crossing, across that root from the rest of the piece: it had run from there (s -0.7433 of the
// range's frame) to the stretch's end (s -0.5115), exactly the solid's gap [2.7682, 3.0000] (the
// tests' reference). Now no part of the stretch's answer lies inside the gap. (Its second part,
// the range's own chord at that root, is the next test's.)
TEST(DiscStretchSweep, AStretchsPieceAcrossARootOfTheSlopeLeavesTheGap) {
    const Segment s{{Vec3{0.7046053852800771, 0.0, 0.31235073095695287}, Vec3{0.7046053852767036, 0.0, 0.31235073095802646},
                     Vec3{0.0, 0.9742833980751651, -0.8394613049094719}, Vec3{0.0, 0.8, 0.8306280805696518}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{1.2212600797239204, -2.469265209274784, 1.935864590760729}, {-0.17221797328949356, 0.8230884030915948, -0.5411713687661125}};
    const Prepared p = prepare(s, ray);
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    ASSERT_FALSE(ranges.empty());
    const SubRange& r = ranges[0];
    ASSERT_EQ(r.a, 0.0);
    const disc::Polys polys = disc::make_polys(r.l);
    RootList<24> roots;
    find_roots(polys.N, 0.0, 1.0, polys.noise_N, disc::knobs::kPieceClusterWidth / (r.b - r.a), roots);
    ASSERT_FALSE(roots.empty());
    ASSERT_TRUE(roots[0].cluster && roots[0].lo == 0.0);
    double shift = 0.0;
    const SubRange st = disc::detail::world_stretch(r, roots[0].lo, roots[0].hi, shift);
    ASSERT_TRUE(disc::detail::resolvable(st.l));
    IntervalList<24> out;
    disc::range_intervals_clipped(st, Caps::closed, out, 1);
    // The gap in the frame's s: t - the frame's offset (t = 2.5000000000006604 is s = -1.01148...).
    const double to_s = -1.0114835862288267 - 2.5000000000006604;
    const double gap_lo = 2.7681579288065574 + to_s, gap_hi = 3.000000169313632 + to_s;
    ASSERT_FALSE(out.empty());
    for (const Interval& iv : out) {
        const double lo = iv.lo.s + shift, hi = iv.hi.s + shift;
        EXPECT_FALSE(lo < gap_hi - 1e-6 && hi > gap_lo + 1e-6) << "[" << lo << ", " << hi << "] inside the gap";
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_stretch_keeps_its_derivatives_digits: a nearly fanned
// end 0 (P1 - P0 = (1.4e-6, 0, 8.6e-11)), P2 == P3, the ray along z 0.125 from P0. The noise
// cluster next to end 0 is solved again on its world stretch, whose y stays within 9e-15 of
// -0.125: its rounded cubic keeps y' to four digits (off by 1.2e-4 of itself), W / z' (here
// y y' / z') was off by 2e-3, and a fold of s there put the first interval's exit 2.1e-4 r past
// the solid's (1.8749999, the tests' reference). The stretch's own derivatives, taken from its
// double-double control points, keep their digits.
TEST(DiscWorldStretch, ItsDerivativesKeepTheDigitsItsRoundedCubicsLose) {
    const Segment s{{Vec3{0.0, 1.0, 1.0}, Vec3{1.4142135597389171e-06, 1.0, 1.0000000000863167}, Vec3{0, 0, 0}, Vec3{0, 0, 0}},
                    {0.25, 0.25, 0.25, 0.25}};
    const Ray ray{{0.0, 1.125, -1.0}, {0.0, 0.0, 1.0}};
    const Prepared p = prepare(s, ray);
    const SubRange whole{p.l, 0.0, 1.0};
    const double tb = 5.6e-8;
    double shift = 0.0;
    OwnDerivatives own;
    const SubRange st = disc::detail::world_stretch(whole, 0.0, tb, shift, &own);
    ASSERT_EQ(st.l.own, &own);
    // x', y', z' at the stretch's end, in its own t: tb e . p'(tb) (p' in double-double). y' is
    // 1e-20 there (y within 9e-15 of -0.125 over the stretch).
    const RayFrame f = make_frame(ray);
    const exact::DDPoint end = exact::dd_eval(s, tb, ray);
    auto along = [&](const Vec3& e) {
        const exact::DD v = exact::dd(e.x) * end.dp[0] + exact::dd(e.y) * end.dp[1] + exact::dd(e.z) * end.dp[2];
        return tb * (v.hi + v.lo);
    };
    const double want[3] = {along(f.e1), along(f.e2), along(f.e3)};
    const double mine[3] = {own.x.c[2], own.y.c[2], own.z.c[2]};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mine[k], want[k], 1e-9 * std::fabs(want[k])) << "axis " << k;
    ASSERT_NE(want[1], 0.0);
    // The cause, kept in view: the rounded cubic's y' is off by 1.2e-4 of itself.
    EXPECT_GT(std::fabs(st.l.y.derivative().c[2] - want[1]), 1e-5 * std::fabs(want[1]));
    // make_polys takes them: W = x x' + y y' with the own derivatives.
    const disc::Polys polys = disc::make_polys(st.l);
    EXPECT_NEAR(polys.zp.c[0], own.z.c[0], 0.0);
    // ... and the first interval ends where the solid's does.
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_GE(c.size(), 2);
    EXPECT_FALSE(c[1].entering);
    EXPECT_NEAR(c[1].t, 1.8749998943814523, 1e-4 * 0.25);
}

// test_exact.py's REGRESSIONS fanned_end_seam_inside_the_sliver_runs_on_into_the_wedge: a fanned
// end 0 (P1 - P0 = (3.1e-10, -4e-16, 0)), the ray parallel to end disc 0's plane and 3.5e-15
// from P0. The noise cluster [0, 4.2e-7] next to the end lies inside the fan's sliver and is
// solved again, leaving its candidates to the wedge (the half chord from s_a, t 2.00001 to
// 2.29630); the piece of N that ends at the cluster had its own s there 3.3e-13 short of s_a, a
// gap in the solid. The solid is one interval (the tests' reference: [1.6605013, 2.2962950]).
TEST(DiscFannedEnd, APieceEndingAtAStretchInsideTheSliverRunsOnIntoTheWedge) {
    const Segment s{{Vec3{0.0, -5.960464477539063e-08, 0.0}, Vec3{3.145690774300296e-10, -5.960464518288894e-08, 0.0},
                     Vec3{4.382728720208175e-11, -0.2046872018914676, -0.5639661792988829}, Vec3{0.0, -0.5812210709299367, 1.0}},
                    {0.29628503444766724, 0.08694632769826707, 0.456048798005528, 0.2829802988800621}};
    const Ray ray{{-2.4250277115258483e-07, -0.18720052757068076, -1.9912297669764882},
                  {1.2125078108838342e-07, 0.09359976598418807, 0.9956099054387169}};
    ASSERT_GT(disc::detail::fan_sliver(s, 0), 4.2e-7);
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings c = disc::all_crossings(s, ray, caps);
        ASSERT_EQ(c.size(), 2) << (caps == Caps::closed ? "closed" : "open");
        EXPECT_TRUE(c[0].entering);
        EXPECT_NEAR(c[0].t, 1.6605012958471876, 1e-4 * 0.29);
        EXPECT_FALSE(c[1].entering);
        EXPECT_NEAR(c[1].t, 2.296295034447667, 1e-4 * 0.29);
        EXPECT_EQ(c[1].u, 0.0);  // on the fan's discs: the end's u
    }
}

namespace {
// Four crossings, in, out at exit_t, in again at entry_t, out: a ray across a gap of the solid,
// its two sides checked against the tests' reference to tol. (ASSERT inside: callers that check
// more wrap the call in ASSERT_NO_FATAL_FAILURE.)
void expect_gap(const Crossings& c, double exit_t, double entry_t, double tol) {
    ASSERT_EQ(c.size(), 4);
    EXPECT_NEAR(c[1].t, exit_t, tol);
    EXPECT_FALSE(c[1].entering);
    EXPECT_NEAR(c[2].t, entry_t, tol);
    EXPECT_TRUE(c[2].entering);
}
}  // namespace

// test_exact.py's REGRESSIONS fanned_end_slope_root_inside_the_sliver_takes_the_wedge (and
// fanned_end_noise_chord_hides_gap, the same rule): a fanned end 0 (P1 - P0 = (0, 1.25e-10, 0)),
// the ray nearly along -T. z' has a root at u = 1.2e-10, inside the fan's sliver but off the end
// by more than the root tolerance; its chord (the end ball's, [1.8917, 2.5249]) covered the
// solid's gap [2.21008, 2.21164] between the wedge's two pieces (the tests' reference).
TEST(DiscFannedEnd, ARootOfTheSlopeInsideTheSliverTakesTheWedgeNotAChord) {
    const Segment s{{Vec3{0.35748428883921535, 0.6390204932289594, -0.01259814837337836},
                     Vec3{0.35748428883921535, 0.6390204933543129, -0.01259814837337836},
                     Vec3{6.103515625e-05, 0.11091535469500191, -1.192092896e-07},
                     Vec3{-0.9999999999999999, 0.8342488136928266, -0.5971436904765887}},
                    {0.32491881690505225, 0.20376637267799674, 0.5, 0.3419646220435809}};
    const Ray ray{{0.35748428883921535, 2.8484523030020443, -0.03219543346763831}, {0.0, -0.9997071400813607, -0.024199877486189385}};
    const double gap_lo = 2.210079053344834, gap_hi = 2.2116440341093497;
    ASSERT_GT(disc::detail::fan_sliver(s, 0), 1.2e-10);
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_NO_FATAL_FAILURE(expect_gap(c, gap_lo, gap_hi, 1e-4 * 0.32));
    // Nothing reported inside the gap by any query.
    const std::optional<Hit> h = disc::first_hit(s, Ray{ray.o + 0.5 * (gap_lo + gap_hi) * ray.d, ray.d}, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_TRUE(h->entering);  // from inside the gap the first crossing enters the solid
}

// test_exact.py's REGRESSIONS near_fanned_end_root_of_slope_below_us_resolution: a nearly fanned
// end 1 (tangent 3e-8), the ray through P3 and 9.6e-10 rad off end disc 1's plane. z' has its
// root 1.8e-17 of u inside the end, where 1 - 1.8e-17 rounds to 1; the discs between it and the
// end sweep the half chord before P3 ([2.8011040, 2.8511040], the tests' reference), which was
// missed when the root was dropped as off the segment.
TEST(DiscEndSweep, ARootOfTheSlopeInsideTheEndBelowUsResolutionSweepsFromTheEndDisc) {
    const Segment s{{Vec3{0.0, -0.4150658128298853, 0.0}, Vec3{-0.410109118815022, 0.37329997683913274, 0.526155028516849},
                     Vec3{-0.500379181973379, -0.4610724125728608, 6.616795042242753e-09},
                     Vec3{-0.5003791522648225, -0.4610724125728608, 0.0}},
                    {0.05, 0.05, 0.05, 0.05}};
    const Ray ray{{-0.5003791549404091, -3.3121764445833115, 5.959161285230178e-10}, {9.384387753463409e-10, 1.0, -2.0901241127382107e-10}};
    const Prepared p = prepare(s, ray);
    const double du = disc::detail::world_slope(p.l, 1.0).zp() / disc::detail::world_curvature_slope(p.l, 1);
    ASSERT_GT(du, 0.0);          // the root inside the segment ...
    ASSERT_EQ(1.0 - du, 1.0);    // ... by less than u's resolution at 1
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const std::optional<Hit> h = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, 2.8011040320104508, 1e-4 * 0.05);
        EXPECT_TRUE(h->entering);
    }
}

// test_exact.py's REGRESSIONS fanned_end_sweep_model_in_the_slopes_own_scale: a fanned end 0
// (tangent 4.4e-10), the curve in z = 0, the ray along x at z = 0.116 over P0. z' = p'_x has a root
// at u = 3.6e-5 where z'' is 1e5 times below z'''; the one-sided sweep's first-order model, used
// over 1e-4 of u, reached the ball's chord end 2.74390 where the discs stop at 2.7435375 (the
// tests' reference), 7.3e-4 r before it, inside a gap of the solid [2.7435375, 2.7445683].
TEST(DiscSweep, TheFirstOrderModelReachesOnlyAsFarAsTheSlopeStaysLinearInItsOwnScale) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{3.4262733072769253e-10, -2.6966569611332996e-10, 0.0},
                     Vec3{0.0, 0.7070800700791744, 0.0}, Vec3{-0.26952770435551254, 0.7580572456662815, 0.0}},
                    {0.49999999999999994, 0.49999999999999994, 0.49999999999999994, 0.49999999999999994}};
    const Ray ray{{-2.7445682519878587, 0.0, 0.11647223172557901}, {1.0, 0.0, 0.0}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    expect_gap(c, 2.7435375206865182, 2.7445682519878587, 1e-4 * 0.5);
}

// test_exact.py's REGRESSIONS end_disc_parallel_within_ulps_from_its_rim: a ray along x from a
// point of end disc 1's rim, parallel to that disc exactly (d.T = 0) and ~1e-16 off its plane.
// The solid does not meet it (the tests' reference); the in-plane rule had taken the ray for lying
// in the discs' planes next to the end and reported the ball's chord, an exit at t = 3.7e-9. One
// ulp lower in y the origin is on the plane's other side, where the discs next to the end sweep
// it: the ray starts on the surface and leaves at once (the frame's W at the end is 0 for both:
// add_sweep takes the world's sign).
TEST(DiscInPlane, ARayParallelToTheEndDiscJustOffItsPlaneTakesTheOneSidedSweep) {
    const Segment s{{Vec3{-1.0, 1.0, 0.0}, Vec3{-1.0, -1.2, 0.0}, Vec3{1.0, -1.2, 0.05}, Vec3{1.0, 1.0, 0.0}}, {0.25, 0.25, 0.25, 0.125}};
    const Ray ray{{1.044453431911512, 1.0026545071198236, 0.11679831327223601}, {1.0, 0.0, 0.0}};
    ASSERT_EQ(dot(ray.d, s.p[3] - s.p[2]), 0.0);
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_EQ(disc::all_crossings(s, ray, caps).size(), 0);
    }
    const Ray other{{1.044453431911512, 1.0026545071198234, 0.11679831327223601}, {1.0, 0.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const auto h = disc::first_hit(s, other, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_FALSE(h->entering);
        EXPECT_NEAR(h->t, 0.0, 1e-4 * 0.125);
    }
}

// test_exact.py's REGRESSIONS end_disc_parallel_within_ulps_root_of_slope_next_to_end (and its
// reversed twin): end disc 0 (r = 1e-3) 1.1e-16 rad off the direction of a ray through P0, z' = 0
// at u = 5.5e-17. The discs before that root sweep the half chord from P0 on, [1.0, 1.001] (the
// tests' reference); the whole chord [0.999, 1.001] had been reported. Reversed, the root lies at
// 1 - 5.5e-17 (rounds to 1) and W is 0 at the end itself: the same half.
TEST(DiscInPlane, AnEndSweepAcrossARootOfTheSlopeNextToTheEndTakesOneHalfOfTheChord) {
    const double r = 0.0009999999999999998;
    const Segment fwd{{Vec3{0.0, 0.0, 0.9999999999999999}, Vec3{0.0, 1.0, 1.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}}, {r, r, r, r}};
    const Segment rev{{fwd.p[3], fwd.p[2], fwd.p[1], fwd.p[0]}, {r, r, r, r}};
    const Ray ray{{0.0, 0.0, -1.1102230246251565e-16}, {0.0, 0.0, 1.0}};
    for (const Segment& s : {fwd, rev}) {
        const Crossings c = disc::all_crossings(s, ray, Caps::closed);
        ASSERT_EQ(c.size(), 3);  // the exit near the origin (the hair's far end), then the half chord
        EXPECT_TRUE(c[1].entering);
        EXPECT_NEAR(c[1].t, 1.0, 1e-4 * r);
        EXPECT_FALSE(c[2].entering);
        EXPECT_NEAR(c[2].t, 1.001, 1e-4 * r);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_one_sided_root_of_slope_within_ws_noise: next to a
// nearly fanned end 1 (tangent 1.4e-9) a root of z' 2.7e-5 of u from the end, where the frame's W
// lies within its noise; the ray along y through P3 leaves the solid at P3 (t = 2) and re-enters
// at t = 2.00041 (the tests' reference). The root's chord, one-sided, had covered that gap.
TEST(DiscChord, AOneSidedRootOfTheSlopeTakesNoChordWhereTheWorldPutsTheRayOffItsPlane) {
    const Segment s{{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{4.242640687119286e-10, -7.071067811865477e-10, 1.0000000011313708}, Vec3{0.0, 0.0, 1.0}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{0.0, -2.0, 1.0}, {0.0, 1.0, 0.0}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_NO_FATAL_FAILURE(expect_gap(c, 2.0, 2.0004144348755313, 1e-4 * 0.5));  // out through end disc 1's face
    EXPECT_NEAR(c[0].t, 1.5, 1e-4 * 0.5);
    EXPECT_NEAR(c[3].t, 2.5002155484341615, 1e-4 * 0.5);
    // Open, the face's crossing is not reported; the re-entry is.
    const Crossings o = disc::all_crossings(s, ray, Caps::open);
    ASSERT_EQ(o.size(), 3);
    EXPECT_NEAR(o[1].t, 2.0004144348755313, 1e-4 * 0.5);
    EXPECT_TRUE(o[1].entering);
}

// test_exact.py's REGRESSIONS near_fanned_end_piece_across_world_slope_root: next to a nearly
// fanned end 1 the world's z' has a root at 1 - u ~ 5e-6 that the frame's z' (~1e-17) does not
// show; the ray through P3's neighbourhood along y leaves at t = 2 - 6e-10 and re-enters at
// 2.0000688 (the tests' reference). A piece of N across that root had covered the gap.
TEST(DiscPieces, APieceAcrossARootOfTheWorldsSlopeIsTwo) {
    const Segment s{{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{1.808604012244431e-11, -1.950760618484028e-11, 1.0000000011313708}, Vec3{0.0, 0.0, 1.0}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{-6.724727509386108e-10, -2.0, 1.0}, {0.0, 1.0, 0.0}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    expect_gap(c, 1.999999999376532, 2.0000688332951997, 1e-4 * 0.5);
}

// cut_spans flags a span's end where a stretch begins or ends at it, as well as its new ends.
TEST(CutSpans, FlagsEndsThatTouchAStretch) {
    SmallVec<Span, 8> spans;
    spans.push_back({0.0, 0.25});
    spans.push_back({0.5, 0.9});
    SmallVec<Span, 4> stretches;
    stretches.push_back({0.25, 0.5});
    stretches.push_back({0.6, 0.7});
    std::uint8_t inner[8] = {};
    ASSERT_TRUE(cut_spans(spans, stretches, inner));
    ASSERT_EQ(spans.size(), 3);
    EXPECT_EQ(inner[0], 2);  // [0, 0.25]: its hi is where the first stretch begins
    EXPECT_EQ(spans[1].lo, 0.5);
    EXPECT_EQ(spans[1].hi, 0.6);
    EXPECT_EQ(inner[1], 3);  // [0.5, 0.6]: its lo touches the first stretch, its hi is cut by the second
    EXPECT_EQ(spans[2].lo, 0.7);
    EXPECT_EQ(inner[2], 1);  // [0.7, 0.9]: cut at its lo
}

// test_exact.py's REGRESSIONS near_fanned_end_piece_across_a_root_of_the_slope: next to a nearly
// fanned end 0 a root of N in a re-solved cluster is N's noise, and the frame's W there (1e-20, of
// the wrong sign) put its rim point at the chord's far end, covering the gap [2.71884, 2.82538] of
// the exact solid (the tests' reference).
TEST(DiscPieces, ANoiseRootOfNTakesItsRimSideFromTheWorldSegment) {
    const Segment s{{Vec3{0.0646479425638653, 0.3860631845252891, 0.5}, Vec3{0.0646479425638653, 0.386054041823343, 0.5000040118007592},
                     Vec3{0.6898290169485723, 0.4567327946172337, 0.0}, Vec3{1.0, -0.48961975390053813, 0.25}},
                    {0.24519337359958748, 0.0759939909917369, 0.3167763792560847, 0.2688668180121215}};
    const Ray ray{{2.349243370615439, -0.30342284518336826, -1.0713056663868161}, {-0.7558598148831427, 0.2630826303664449, 0.5995527248243426}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    const double tol = 1e-4 * 0.0759939909917369;  // the segment's smallest radius
    expect_gap(c, 2.71884, 2.82538, 1e-5 + tol);
}

// test_exact.py's REGRESSIONS near_fanned_end_sweep_across_an_inner_root_of_the_slope: z' = 0 at
// u = -2.1e-6 and at 8.3e-6 next to a nearly fanned end 0; the end sweep for the first root ran
// across the second's pole and covered the gap (2.00040, 2.01730) of the exact solid (the tests'
// reference).
TEST(DiscEndSweep, StopsShortOfAnInnerRootOfTheSlope) {
    const Segment s{{Vec3{0.0, 0.0, 1.0}, Vec3{1.2648699651390365e-11, -1.7669580359550773e-11, 1.0000000011313708}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray ray{{0.0, -2.0, 1.0000000008987397}, {3.331816847010001e-07, 0.9999975424364098, 3.100042298914584e-06}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    expect_gap(c, 2.0004025177150844, 2.017298590273132, 1e-4 * 0.5);
}

// test_exact.py's REGRESSIONS fanned_end_wedge_ray_nearly_parallel_to_the_last_plane: a fanned
// end 1 whose wedge, for a ray 1.7e-10 rad from parallel to the plane normal to P2 - P1, covered
// the exact solid's gap (2.0000013, 2.0001949) (the tests' reference).
TEST(DiscFannedEnd, NoWedgeForARayNearlyParallelToTheFansLastPlane) {
    const Segment s{{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{1.0185997217405933e-10, -1.6976662029009892e-10, 1.0000000002716265}, Vec3{0.0, 0.0, 1.0}},
                    {0.5, 0.5, 0.5, 0.5}};
    ASSERT_TRUE(disc::detail::fanned_end(s, 1));
    const Ray ray{{-1.0498944700864375e-09, -2.0, 0.9999999999400826}, {0.0, 1.0, 0.0}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    expect_gap(c, 2.000001264564797, 2.000194903127923, 1e-4 * 0.5);
}

// test_exact.py's REGRESSIONS in_plane_end_parallel_untilted_discs_keep_their_chords: a planar
// segment and a ray normal to its plane from inside the solid; its exit is at t = 0.8915 (the
// tests' reference), which the rule for an end disc exactly parallel to the ray (add_sweep for
// tilted discs) had moved to 0.687 by dropping end 1's ball chords.
TEST(DiscInPlane, UntiltedDiscsAtAnExactlyParallelEndKeepTheirChords) {
    const double r = 0.9021238207535377;
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.3125}, Vec3{0.0, 0.5, 0.0}}, {r, r, r, r}};
    const Ray ray{{0.0, 0.5732421874999999, 0.1171875}, {1.0, 0.0, 0.0}};
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_FALSE(h->entering);
    EXPECT_NEAR(h->t, 0.8914763371985405, 1e-4 * r);
}

// test_exact.py's REGRESSIONS fanned_end_root_off_the_end_wedge_of_a_missed_ball: next to a
// fanned end 0 whose ball the ray misses, the wedge of that ball had been reported as a touch.
TEST(DiscFannedEnd, NoWedgeOfAnEndBallTheRayMisses) {
    const Segment s{{Vec3{-0.4328427388316193, -0.5477380330182972, 0.903124052437557}, Vec3{-0.4328427386837697, -0.547738032613225, 0.9031240530884752},
                     Vec3{0.1, 0.0, -0.10850606138484742}, Vec3{0.8069714055061787, -0.8043630786239597, -0.9196292668861314}},
                    {0.05, 0.2643852410858735, 0.34484366287899226, 0.07430711329083489}};
    ASSERT_TRUE(disc::detail::fanned_end(s, 0));
    const Ray ray{{1.0108018123805416, -3.2726243135793616, 2.3355914814171332}, {-0.4216327229258381, 0.8097257587309353, -0.4081299334841229}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_EQ(disc::all_crossings(s, ray, caps).size(), 0);
    }
}

// test_exact.py's REGRESSIONS fanned_end_in_plane_cluster_across_a_root_of_the_slope: next to a
// fanned end 0 the discs before a root of z' at u = 1.5e-9 sweep half the end ball's chord, from
// t = 4.0 (the tests' reference); the whole chord, from 3.78245, had been reported.
TEST(DiscInPlane, AClusterAcrossARootOfTheSlopeSweepsEachSide) {
    const Segment s{{Vec3{0.7805434692219677, -0.31515483353818696, 0.12340981680248775}, Vec3{0.7805434691973614, -0.31515483355787816, 0.12340981683294928},
                     Vec3{0.8039040067856891, -0.5026791147371944, 0.0}, Vec3{-0.29666092930331034, -1.192092896e-07, -0.3329436909807443}},
                    {0.3325295612506371, 0.3101835581928384, 0.1706304644123785, 0.4436473801817616}};
    const Ray ray{{3.0261249354028155, 1.6930791455008103, -2.519998552034435}, {-0.5613953665452119, -0.44925725651679943, 0.6949842875120027}};
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_TRUE(h->entering);
    EXPECT_NEAR(h->t, 4.000000025629107, 1e-4 * 0.3101835581928384);
}

// test_exact.py's REGRESSIONS thick_symmetric_in_its_plane_keeps_the_stationary_chord: a ray in the
// plane of a thick symmetric segment (p' = 0 to second order at u = 1/2) crosses the solid once
// in, once out (the tests' reference); a rule for one-sided roots of z' had dropped the chord at
// the stationary point and left a gap of 1.3e-11 there.
TEST(DiscChord, TheStationaryPointsChordStandsWhereItsRootSpansTheRange) {
    const Segment s{{Vec3{0.0, 0.40946088594790175, 0.0}, Vec3{0.5, 0.0, 0.0}, Vec3{0.0, 0.40946088594790175, 0.0}, Vec3{0.5, 0.0, 0.0}},
                    {0.25, 0.25, 0.25, 0.2421875}};
    const Ray ray{{-0.3868383244723087, 0.7262512120619686, 0.0}, {0.7736766489446174, -0.6335806522281336, 0.0}};
    EXPECT_EQ(disc::all_crossings(s, ray, Caps::closed).size(), 2);
}

// test_exact.py's REGRESSIONS cusp_fold_ray_through_the_cusp_tilted_1e9: a straight segment whose
// parameter turns back at u = 1/2 (p' = 0 there), the ray through the cusp point 1.1e-9 rad off
// the discs' planes. The cusp lies at the seam of two candidate ranges (their splits halve [0, 1]),
// where neither range saw the turn: 1e-4 of the half chord [2.0, 2.125] had been found. The
// cusp's disc is now its ball, as for a near-cusp inside a range: [1.875, 2.125] (SOLIDS.md's
// literal reading at p' = 0, which the tests accept as they accept the limit plane's [2.0, 2.125]);
// and so for the same segment with its fold rounded (shifted 30 units out: P2 - P0 no longer
// exact), whose discs turn through a half-turn about u = 1/2 and sweep that ball.
TEST(DiscInPlane, ACuspAtTheSeamOfTwoRangesHoldsItsBall) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{-0.5, 0.0, -0.25}, Vec3{0.5, 0.0, 0.25}}, {0.125, 0.125, 0.125, 0.125}};
    const Ray ray{{-0.125, -2.0, -0.06250000215049256}, {0.0, 1.0, 1.075246281495776e-09}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(c.size(), 2);
    EXPECT_TRUE(c[0].entering);
    EXPECT_NEAR(c[0].t, 1.875, 1e-4 * 0.125);
    EXPECT_FALSE(c[1].entering);
    EXPECT_NEAR(c[1].t, 2.125, 1e-4 * 0.125);
    // test_exact.py's REGRESSIONS near_cusp_at_the_seam_of_two_ranges (the reference's chord).
    const Segment r{{Vec3{30.78793842684256, 38.21902508132332, -31.865279639401482}, Vec3{30.78793842684256, 38.21902508132332, -31.865279639401482},
                     Vec3{30.28793842684256, 38.21902508132332, -32.11527963940148}, Vec3{31.28793842684256, 38.21902508132332, -31.615279639401482}},
                    {0.11705120671138575, 0.12734598372967462, 0.1268653705799373, 0.10358848500452122}};
    const Ray by{{31.49602137544897, 37.467804136574465, -33.597454058333895}, {-0.4154937552779178, 0.36989822468018474, 0.8309875105580717}};
    const Crossings d = disc::all_crossings(r, by, Caps::closed);
    ASSERT_EQ(d.size(), 2);
    EXPECT_NEAR(d[0].t, 1.8888381641823746, 1e-4 * 0.12);
    EXPECT_NEAR(d[1].t, 2.1341511266392088, 1e-4 * 0.12);
}

// test_exact.py's REGRESSIONS straight_fold_ray_perpendicular_in_the_folds_plane: a straight
// segment folding back at u0 = 0.68675 (p' = 0), the ray perpendicular to it in the plane of the
// discs next to the fold. The in-plane cluster of W about u0 (2.7e-5 of u) is too long for the
// stretch sweep, and the world's d . p' there (3.6e-13 of |p'|) of one sign had dropped it: the
// whole chord [1.70788, 2.29212] (the tests' reference) was missed.
TEST(DiscInPlane, AFoldsClusterTooLongToSweepKeepsTheBallsChords) {
    const Segment s{{Vec3{-0.2019858903871234, -0.08934100074299128, -0.04229696697256863}, Vec3{-0.17317771522676575, -0.07659876813717455, -0.036264375136761395},
                     Vec3{0.20001256470612716, 0.0884681729885667, 0.04188374161808844}, Vec3{-0.146435496990525, -0.06477033529597875, -0.030664406152078248}},
                    {0.3127575607147721, 0.2904792880366478, 0.321678233085704, 0.250738184523205}};
    const Ray ray{{0.8272055781844276, -1.2379918751595118, -1.3353303143643347}, {-0.41360278909185333, 0.618995937580175, 0.6676651571818616}};
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(c.size(), 2);
    EXPECT_NEAR(c[0].t, 1.707879690291553, 1e-4 * 0.25);
    EXPECT_NEAR(c[1].t, 2.292120200886809, 1e-4 * 0.25);
    EXPECT_TRUE(disc::any_hit(s, ray, Caps::closed));
}

// test_exact.py's REGRESSIONS near_cusp_stretch_from_the_world_segment: a planar cubic cusp rotated
// (|p'(1/2)| ~ 1e-16, below the frame's rounding), the ray near the cusp point nearly in the plane
// across p''. Solved from the frame's restrictions, the stretches about the cusp had their discs
// turned the wrong way by the rounding: the entry came 3.8e-5 (6.5e-4 r) before the reference's.
TEST(DiscNearCusp, AStretchWhoseTangentIsWithinRoundingComesFromTheWorldSegment) {
    const Segment s{{Vec3{0.3475897860032843, -1.4453568064866562, 0.9417096667024065}, Vec3{0.5360685998443322, -2.8066458979344056, 1.2754277307001947},
                     Vec3{1.0229199830049995, -1.9559970492461214, 1.4738521922462486}, Vec3{-0.13926159715738307, -2.2960056551749406, 0.7432852051563527}},
                    {0.05867468765237732, 0.0506064663879507, 0.055435286473028235, 0.047985662920640194}};
    const Ray ray{{-0.7028065142364658, -2.429738091341465, 2.739535617801025}, {0.6567341282055585, 0.08803833921993262, -0.7489656438565665}};
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_TRUE(h->entering);
    EXPECT_NEAR(h->t, 1.9469398228001347, 1e-4 * 0.05867468765237732);
}

// test_exact.py's REGRESSIONS untilted_end_disc_parallel_ray_just_outside and _just_inside: a
// planar segment and a ray normal to its plane (parallel to every disc) from 1.1e-16 off P3, on
// either side of end disc 1's plane. Outside, W has one sign from the end inwards and no disc
// holds a point of the ray (disc 1's chord had given an exit at 0.25); inside, the ray lies in
// the plane of a disc 2e-17 of u from the end and leaves it at 0.25 (the tests' reference).
TEST(DiscInPlane, AnUntiltedEndDiscsChordNeedsARootOfWInTheWorld) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.5, 0.0, 0.0}, Vec3{0.0, 0.0, 0.75}}, {0.25, 0.25, 0.25, 0.25}};
    const Ray outside{{-1.1102230246251565e-16, 0.0, 0.75}, {0.0, 1.0, 0.0}};
    EXPECT_FALSE(disc::first_hit(s, outside, Caps::closed).has_value());
    EXPECT_FALSE(disc::any_hit(s, outside, Caps::closed));
    const Ray inside{{1.1102230246251565e-16, 0.0, 0.75}, {0.0, 1.0, 0.0}};
    const auto h = disc::first_hit(s, inside, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_FALSE(h->entering);
    EXPECT_NEAR(h->t, 0.25, 1e-4 * 0.25);
}

// test_exact.py's REGRESSIONS secondary_thick_exit_late_next_to_end_0 and
// parallel_end_ray_past_the_rim_no_touch: a segment whose end disc 0 the ray (along x) is exactly
// parallel to, 1e-17 off its plane. From inside the thick segment it exits at 0.52687 (the tests'
// reference), where the discs next to end 0 run to -inf: a re-solve of N's noise cluster there ran
// them out to disc 0's rim instead (0.135 late). Past the rim of a thinner one it misses (a touch
// was invented at u = 1.6e-17).
TEST(DiscParallelEnd, AClusterAtAnExactlyParallelEndDiscIsTheSweeps) {
    const Segment thick{{Vec3{0.0, 0.3125, 0.0}, Vec3{0.0, 0.0, 0.125}, Vec3{0.25, 0.0, 0.0}, Vec3{0.375, 0.0, 0.0}},
                        {0.7410812976333803, 0.7410812976333803, 0.7410812976333803, 0.7410812976333803}};
    const Ray inside{{0.03372713414634146, 0.21722560975609756, -0.23818597560975607}, {1.0, 0.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        const auto h = disc::first_hit(thick, inside, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_FALSE(h->entering);
        EXPECT_NEAR(h->t, 0.5268673710183895, 1e-4 * 0.7410812976333803);
        EXPECT_TRUE(crossings_near(disc::all_crossings(thick, inside, caps), {0.5268673710183895}, 1e-4 * 0.7410812976333803));
    }
    const Segment thin{{Vec3{0.0, 0.3125, 0.0}, Vec3{0.0, 0.0, 0.125}, Vec3{0.25, 0.0, 0.0}, Vec3{0.375, 0.0, 0.0}},
                       {0.2, 0.2, 0.2, 0.2}};
    const Ray past{{-0.0754095717515328, 0.23822190366246768, -0.18569524084383085}, {1.0, 0.0, 0.0}};
    EXPECT_FALSE(disc::first_hit(thin, past, Caps::closed).has_value());
    EXPECT_FALSE(disc::any_hit(thin, past, Caps::closed));
    EXPECT_TRUE(disc::all_crossings(thin, past, Caps::closed).empty());
}

// test_exact.py's REGRESSIONS parallel_end_1_zero_over_zero_takes_the_limit: the same segment
// reversed, the ray exactly parallel to end disc 1 and 1e-18 off its plane, where the frame's W
// and z' are both 0. The solid is [2.52238, 3.00859] (the tests' reference): W / z' = 0 / 0 at the
// end had been read as the disc's centre, an entry 0.098 early.
TEST(DiscParallelEnd, ZeroOverZeroAtTheEndTakesTheLimit) {
    const Segment s{{Vec3{0.375, 0.0, 0.0}, Vec3{0.25, 0.0, 0.0}, Vec3{0.0, 0.0, 0.125}, Vec3{0.0, 0.3125, 0.0}},
                    {0.7410812976333803, 0.7410812976333803, 0.7410812976333803, 0.7410812976333803}};
    const Ray ray{{-2.424339684620226, 0.14318176771188665, -0.4232955807202834}, {1.0, 0.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        ASSERT_TRUE(crossings_near(all, {2.5223757294046933, 3.008594489700579}, 1e-4 * 0.7410812976333803));
        EXPECT_TRUE(all[0].entering);
    }
}

// test_exact.py's REGRESSIONS parallel_end_1_miss_no_witness_from_rounding: the ray exactly
// parallel to end disc 1 misses the solid; any_hit's closest-approach witness at u = 1 - 1e-16
// (z' and W there the frame's rounding) had said it hit. The helper itself: a witness needs its
// point clear of the rim by more than the values' rounding.
TEST(DiscParallelEnd, AWitnessHoldsOnlyAgainstTheFramesRounding) {
    const Segment s{{Vec3{0.35985211220373875, 0.011693737920216834, 0.03433933267240183},
                     Vec3{0.22508380703784153, 0.046018204347022834, 0.061423585011679084},
                     Vec3{0.0, -0.21742207012083756, 0.011881380183961718}, Vec3{0.0, 0.3125, 0.0}},
                    {0.7410812976333803, 0.7410812976333803, 0.7410812976333803, 0.7410812976333803}};
    const Ray ray{{-1.1637836715998717, 0.2976625615376573, -0.6617653827683051}, {1.0, 0.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
    }
    LocalSegment l{};
    l.rounding = 1e-16;
    // z' of 1e-16 against |p'| ~ 1: rounding, whatever W says.
    EXPECT_FALSE(disc::detail::frame_point_in_disc(l, 0.3, 0.1, 0.74, 1.0, 0.5, -1.5e-16, -1.4e-17, 0.44));
    // x = 0.3, y = 0.1, x' = 1, y' = 0.5: W = 0.35, D = 0.74^2 - 0.1 = 0.4476. With z' = 1 the
    // point W / z' lies well inside the disc (sqrt D = 0.669): a witness.
    const double w = 0.35, d = 0.4476;
    EXPECT_TRUE(disc::detail::frame_point_in_disc(l, 0.3, 0.1, 0.74, 1.0, 0.5, 1.0, w, d));
    // With z' = W / sqrt D the point is on the rim, within the values' rounding of it: none.
    EXPECT_FALSE(disc::detail::frame_point_in_disc(l, 0.3, 0.1, 0.74, 1.0, 0.5, w / std::sqrt(d), w, d));
}

// test_exact.py's REGRESSIONS parallel_end_0_rim_no_piece_from_rounding: the ray past end disc
// 0's rim, exactly parallel to it and 1e-17 off its plane, misses the solid (the tests'
// reference). A candidate range 5.9e-8 wide at the end kept W there as rounding of the other sign,
// and a piece of N and a chord at W's root about u = 1.28e-11 had invented a touch.
TEST(DiscParallelEnd, NoPieceOrChordFromRoundingWithinTheEndsSweep) {
    const Segment s{{Vec3{0.0, 0.3125, 0.0}, Vec3{0.0, -0.17528836619311272, 0.05353307342937565},
                     Vec3{0.2844250723986461, -0.020412915599429513, 0.06404132122624519},
                     Vec3{0.32062861756809913, -0.0218001966811533, -0.03905013896836816}},
                    {0.18113680765674525, 0.17826478545155605, 0.19679100933424032, 0.23752863555579606}};
    const Ray ray{{-1.267857759836971, 0.3322604794260966, 0.1800556433055274}, {1.0, 0.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
    }
}

// test_exact.py's REGRESSIONS untilted_tilted_1e-17_from_normal_misses and _part_of_the_chord: a
// planar segment, the ray tilted 9.5e-18 rad from normal to its plane (below what world_slope
// resolves, but of a sign world_slope_sign places), next to P3. From 1e-15 off the plane x = 0
// the discs there cross the ray 1774 radii away: a miss (ball 1's chord had stood); from 1e-17
// off it they sweep the chord from t = 1.04962 to its end, 1.25 (the tests' reference).
TEST(DiscInPlane, ATiltBelowResolutionButPlacedIsSwept) {
    const Segment s{{Vec3{0.0, 0.0, 0.75}, Vec3{0.5810270147407661, 0.0, 0.021852618490827865},
                     Vec3{-0.027232719561969085, 0.0, -0.03159642205021737}, Vec3{0.0, 0.0, 0.0}},
                    {0.25, 0.25, 0.25, 0.25}};
    const Ray miss{{1.0095272491842563e-15, -1.0, -1e-16}, {-9.527249184256126e-18, 1.0, 0.0}};
    EXPECT_FALSE(disc::first_hit(s, miss, Caps::closed).has_value());
    EXPECT_FALSE(disc::any_hit(s, miss, Caps::closed));
    const Ray part{{1e-17, -1.0, 0.0}, {-9.527249184256126e-18, 1.0, 0.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, part, Caps::closed), {1.049620914347984, 1.25}, 1e-4 * 0.25));
}

// test_exact.py's REGRESSIONS fanned_end_slope_root_rounded_to_the_end: a fanned end 1 (tangent
// 1.1e-11) and a generic ray through its ball. The solid is [2.45587, 2.54874] and [2.64715,
// 2.95431] (the tests' reference): the root of the world's z' lies within 1e-16 of u = 1, u0
// rounded to 1, and the end disc's crossing had joined the part below it, covering the gap.
TEST(DiscFannedEnd, ASlopeRootRoundedToTheEndKeepsTheEndsSide) {
    const Segment s{{Vec3{-0.6855122814175538, 0.2216185960551751, 0.3563583712942415},
                     Vec3{-0.09022744117819825, 0.9550514074894525, -0.27939577993204245},
                     Vec3{0.00010000000249361422, -0.6262793770671831, -1.0947006062970562e-11},
                     Vec3{0.0001, -0.6262793770671831, 0.0}},
                    {0.19127297918968, 0.19127297918968, 0.19127297918968, 0.19127297918968}};
    const Ray ray{{-1.3174529039160556, -2.902539386730064, -0.30012485950528206},
                  {0.49772587773644605, 0.8598922349928595, 0.11337678259004048}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {2.4558726944560214, 2.548743987732998, 2.647145673649705, 2.954305800712427},
                               1e-4 * 0.19127297918968));
}

// test_exact.py's REGRESSIONS fanned_end_fold_offset_below_the_frames_digits: P0 == P2, P1 - P0
// ~ 1.2e-12, a generic ray. The second interval enters at 3.467055 through end disc 0 (the tests'
// reference); fold candidates at u = 0 .. 1.1e-11, whose W / z' the frame's rounding moves by
// 1e-4, had entered 23 tol early. frame_offset_error bounds that rounding.
TEST(DiscFannedEnd, AFoldBelowTheFramesDigitsTakesTheWorldsOffset) {
    const Segment s{{Vec3{-0.08628188884759846, -1.0, 0.7180766603271347},
                     Vec3{-0.08628188884858967, -1.0000000000004754, 0.7180766603275658},
                     Vec3{-0.08628188884759846, -1.0, 0.7180766603271347}, Vec3{0.2914582924670832, 0.0, 0.21630165373589016}},
                    {0.05, 0.08308499026410843, 0.5, 0.13588341252274527}};
    const Ray ray{{2.990282258281672, -1.0237736843710334, -0.9036795577502278}, {-0.8851534584601766, 0.0, 0.4652992101605038}};
    const Crossings all = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_EQ(all.size(), 4u);
    EXPECT_NEAR(all[2].t, 3.4670547331344626, 1e-4 * 0.05);
    EXPECT_TRUE(all[2].entering);
    // The bound itself: a frame whose rounding is 1e-16 and a z' of 1e-12 at W / z' ~ 1 carries
    // ~1e-3 of error; a z' of 1 next to nothing.
    LocalSegment l{};
    l.rounding = 1e-16;
    l.x = Bernstein<3>{{0.1, 0.1, 0.1, 0.1}};
    l.y = Bernstein<3>{{0.0, 0.0, 0.0, 0.0}};
    disc::Polys p{};
    p.zp = Bernstein<2>{{1e-12, 1e-12, 1e-12}};
    p.W = Bernstein<5>{{1e-12, 1e-12, 1e-12, 1e-12, 1e-12, 1e-12}};
    EXPECT_GT(disc::detail::frame_offset_error(l, p, 0.5), 1e-4);
    p.zp = Bernstein<2>{{1.0, 1.0, 1.0}};
    EXPECT_LT(disc::detail::frame_offset_error(l, p, 0.5), 1e-14);
}

// test_exact.py's REGRESSIONS near_fanned_end_slope_root_split_at_a_rim_end: a near-fanned end 1,
// the ray within 1.4e-17 of parallel to end disc 1, z''s root 2.9e-18 of u before the end. The
// solid is [3.393938, 3.643471] and [3.643693, 3.893004] (the tests' reference): the piece of N
// reaching the end splits at that root although its other end, a root of N, lies 2.8e-16 past its
// rim in the world.
TEST(DiscFannedEnd, APieceSplitsAtASlopeRootThoughItsEndIsARimPoint) {
    const Segment s{{Vec3{-0.6339378450937274, 0.9827062034147986, 0.8123084584800431},
                     Vec3{0.0, -0.3333333333333333, 0.6316792306253358},
                     Vec3{-0.08805052202740282, 0.9999912869944875, -4.460632533689731e-06},
                     Vec3{-0.08805052202740282, 0.9999999999999999, 0.0}},
                    {0.31651879178095926, 0.22433999797822224, 0.14753468121579588, 0.24953324260590787}};
    const Ray ray{{2.785563266119568, -0.020738334693283123, 1.9938200848788754},
                  {-0.7887022370001407, 0.2801554653186457, -0.5472309353491147}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {3.393937833470751, 3.643471075894068, 3.6436931488416056, 3.8930043186825665},
                               1e-4 * 0.14753468121579588));
}

// test_exact.py's REGRESSIONS near_fanned_end_disc_crossing_in_double_double: a near-fanned end 0,
// the ray within 1e-12 of parallel to end disc 0. The exit is 3.915130 (the tests' reference), at
// the discs next to the end; the end disc's crossing computed in double had put it 1.2e-3 late.
TEST(DiscEndDisc, ACrossingNearlyParallelToTheEndDiscIsComputedInDoubleDouble) {
    const Segment s{{Vec3{-0.6189686810604339, 0.0, -0.6543490337299906},
                     Vec3{-0.6189686810604339, 1.9325299450022652e-05, -0.6543594385976765},
                     Vec3{0.0, 0.5856216437551542, 0.0}, Vec3{0.8612559465318479, 0.946927243237536, 0.6607739840227844}},
                    {0.23528488628623456, 0.23528488628623456, 0.23528488628623456, 0.23528488628623456}};
    const Ray ray{{2.246797237536715, 1.2645674064623051, 1.6943731742190975},
                  {-0.7319721425451778, -0.32299501780456863, -0.5999091606328816}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.5458869125257126, 3.91512975906604},
                               1e-4 * 0.23528488628623456));
}

// test_exact.py's REGRESSIONS fanned_end_noise_piece_outside_its_discs: a fanned end 1 (tangent
// 4e-11) and a ray that misses the solid (the tests' reference); two roots of N inside the fan's
// sliver had bounded a piece whose discs the world has the ray cross 20 radii out.
TEST(DiscFannedEnd, APieceOfNoiseOutsideItsDiscsIsDropped) {
    const Segment s{{Vec3{-0.4825462791747118, -0.3220983831980687, 0.43017652913061855},
                     Vec3{-0.6287468549356241, -0.6772935286631885, 0.8171453400129614},
                     Vec3{0.4377191435864166, 0.7, 0.6338927248294998}, Vec3{0.4377191436134995, 0.7, 0.6338927248003907}},
                    {0.06764361176727601, 0.06764361176727601, 0.06764361176727601, 0.06764361176727601}};
    const Ray ray{{2.5073754846103045, -0.3295686111214031, 2.546541404238146},
                  {-0.6842347302618312, 0.35574387821915937, -0.6366075141035574}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
    }
}

// test_exact.py's REGRESSIONS end_on_axis_grazing_end_disc_keeps_its_candidate: a straight tapered
// segment, the ray along its axis grazing end disc 1's rim: the solid is [1.0, 3.136] (the tests'
// reference). The frame-offset rule must not drop the end's candidate where the half chord is 0.
TEST(DiscEndDisc, ARayAlongTheAxisGrazingAnEndDiscKeepsThatEnd) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.6666666666666666, 0.0, 0.25}, Vec3{1.3333333333333333, 0.0, 0.5},
                     Vec3{2.0, 0.0, 0.75}},
                    {0.25, 0.25, 0.25, 0.125}};
    const Ray ray{{2.9016665358781246, -0.07667796495264041, 1.1935571527641775}, {-0.9363291775690445, -0.0, -0.3511234415883917}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.0, 3.1360009363293826}, 1e-4 * 0.125));
}

// test_exact.py's REGRESSIONS thick_fold_ray_tilted_1e-12_through_the_end_plane: a straight
// segment folding back at u = 1/2 (P0 == P3, P1 == P2, r = 1), the ray across it tilted 1e-12
// through the ends' plane at its centre. The discs next to the ends carry the ray's crossing out
// to the rim at t = 2; the ball at the fold (zero tangent, SOLIDS.md's "ball formula at that u")
// adds [0.073, 1.927]. The end sweep had stopped at 1.2% of the chord: its drift was checked at
// disc 1 only, where the fold has come back to P0.
TEST(DiscFold, TheEndSweepOfAFoldedSegmentReachesTheRim) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.5}, Vec3{0.0, 0.0, 0.5}, Vec3{0.0, 0.0, 0.0}}, {1.0, 1.0, 1.0, 1.0}};
    const Ray ray{{0.0, -1.0, -1e-12}, {0.0, 1.0, 1e-12}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.0 - std::sqrt(1.0 - 0.375 * 0.375), 2.0}, 1e-4));
    // world_drift bounds the discs' motion over the stretch, not at its far end alone.
    EXPECT_GE(disc::detail::world_drift(s, 0.0, 1.0), 0.375);
    EXPECT_GE(disc::detail::world_drift(s, 1.0, 0.0), 0.375);
    EXPECT_NEAR(disc::detail::world_drift(s, 0.0, 1e-6), 1.5e-6, 1e-8);
}

// test_exact.py's REGRESSIONS fold_ray_parallel_1e-15_off_the_ends_plane: the same fold moved to
// x = -29.87, the ray across it parallel to the discs, 1e-15 above the ends' plane from inside.
// The ray lies in the plane of the discs 7e-16 from either end: their chord's exit is 1.7646 (the
// tests' reference). d . p''' in double was rounding (3 P2 and 3 P1 rounded), which called the
// discs tilted and dropped the ends' chords: only the fold's ball was left (exit 1.570).
TEST(DiscFold, DiscsOfAStraightFoldAreUntiltedForARayAcrossIt) {
    const double x = -29.870334240002837, y = 20.80022663817018, z0 = -0.5867826855933087, z1 = -0.10608893075284587;
    const Segment s{{Vec3{x, y, z0}, Vec3{x, y, z1}, Vec3{x, y, z1}, Vec3{x, y, z0}},
                    {0.704151963330989, 1.0102615323704174, 0.9941675356585249, 1.089028993350488}};
    const Ray ray{{-29.108400472885965, 20.53223822285794, -0.5867826855933077}, {-0.9949212505431652, -0.1006563719673248, 0.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.7645858167352166}, 1e-4 * 1.089028993350488));
    Prepared p = prepare(s, ray);
    EXPECT_FALSE(disc::detail::discs_tilted_next_to_end(p.l, 0));
    EXPECT_FALSE(disc::detail::discs_tilted_next_to_end(p.l, 1));
}

// test_exact.py's REGRESSIONS fold_local_in_plane_chord_from_unresolved_slope: the fold at the
// origin, r = 0.05, the ray 1e-9 rad off its discs through the ends' plane at t = 0.0733. Exact
// [0.0733, 0.1183] (the tests' reference); the local in-plane rule had taken a chord at W's root in
// a stretch next to end 1 whose W' was the frame's rounding, an entry at 0.0284.
TEST(DiscFold, TheLocalInPlaneChordNeedsItsSlopeResolved) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0664417240439796}, Vec3{0.0, 0.0, 1.0664417240439796}, Vec3{0.0, 0.0, 0.0}},
                    {0.05, 0.05, 0.05, 0.05}};
    const Ray ray{{0.043648562355223124, -0.0628564977361181, -7.331616434117053e-11}, {-0.7818326536450966, 0.6234883332463138, 1e-09}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {0.07331616434117053, 0.11825082413039231}, 1e-4 * 0.05));
    const auto h = disc::first_hit(s, ray, Caps::open);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 0.11825082413039231, 1e-4 * 0.05);  // open caps: the entry is a cap's, the rim's exit is first
}

// test_exact.py's REGRESSIONS near_fanned_end_1_piece_into_the_end_cluster_gap: a near-fanned end
// 1 (P3 - P2 ~ 4e-10), the ray along -z 1e-7 rad off it. The solid is one interval [2.5344, 2.9035]
// (the tests' reference); a piece running into N's noise cluster at u = 1, whose end point the
// world puts outside disc 1, had kept only its other end, leaving a gap of 8e-6 before the sweep.
TEST(DiscFannedEnd, APieceIntoTheEndsNoiseClusterReachesItsInnerEdge) {
    const Segment s{{Vec3{0.47988152329598166, 0.0, 0.9999999999999999}, Vec3{-0.3246952959105939, 0.33524130907257743, 0.45961413241227445},
                     Vec3{-0.2967480024210011, 0.3352413095032254, 0.47238751369649795},
                     Vec3{-0.2967480024210011, 0.33524130907257743, 0.4723875136964979}},
                    {0.45961413241227445, 0.05376572513751572, 0.31313628316822373, 0.09495989537837174}};
    const Ray ray{{-0.29674799925746903, 0.33524104149477446, 3.2541713239805037}, {0.0, 1.0068710136998267e-07, -0.999999999999995}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.5343927912040374, 2.903485910170175}, 1e-4 * 0.0949));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_in_plane_fan_chord_lost: a segment in the plane
// x = 0 (to 1e-12), near-fanned end 1 (tangent 6.3e-9), the ray along x 2e-7 r off end disc 1's
// plane. The fan's discs turn through the ray's plane next to the end: the solid is that disc's
// chord [1.6238, 2.3762] (the tests' reference). The one-sided sweep declined it and nothing was
// left: every query missed.
TEST(DiscFannedEnd, ADeclinedEndSweepInAnInPlaneRangeLeavesThePartToTheChords) {
    const Segment s{{Vec3{0.0, 0.0, 0.9553406569583562}, Vec3{0.0, 0.0, 0.9553406569583562},
                     Vec3{1e-12, 0.8801340481332409, 0.23937778576449742}, Vec3{1e-12, 0.8801340460203835, 0.23937778576449742}},
                    {0.37614992988737794, 0.37614992988737794, 0.37614992988737794, 0.37614992988737794}};
    const Ray ray{{-1.999999999999, 0.8801341195953456, 0.23937778576449742}, {1.0, 0.0, 0.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.62385, 2.37615}, 1e-4 * 0.37614992988737794));
    EXPECT_TRUE(disc::any_hit(s, ray, Caps::closed));
    EXPECT_TRUE(disc::first_hit(s, ray, Caps::open).has_value());
}

// test_exact.py's REGRESSIONS near_fanned_end_1_slope_root_next_to_an_end_off_its_disc: a
// near-fanned end 1 (tangent 1e-7), the ray in end disc 1's plane within 6e-17 of parallel to it;
// the world's z' has a root 1.2e-17 of u before the end, where disc 1's crossing lies outside it.
// The piece below the root runs out to the chord's end: exit 2.4982 (the tests' reference), not
// the piece's other end (2.1938).
TEST(DiscFannedEnd, ASlopeRootNextToAnEndOffItsDiscStillSplitsThePiece) {
    const Segment s{{Vec3{0.4298285233881851, 0.47490669775393735, 0.8434101350383836}, Vec3{0.15624925885558416, -1.192092896e-07, -0.7618649826912365},
                     Vec3{3.126578754266701e-08, 0.9999999840667849, 0.1604041799116509}, Vec3{0.0, 1.0, 0.1604041799116509}},
                    {0.49999999999999994, 0.5, 0.3788353190304502, 0.3044486468832481}};
    const Ray ray{{-0.9960793449170913, -0.9546089714171472, 0.1604041799116509}, {0.4540470722249453, 0.8909776968050073, 0.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.6852754460655295, 2.4982285566542486}, 1e-4 * 0.3));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_noise_rim_root_runs_on_to_the_cap and
// near_fanned_end_0_noise_rim_root_fan_sweeps_to_the_rim: a root of N (N's noise) in a re-solved
// stretch next to a near-fanned end 0, whose point the world puts inside its disc. Where the piece
// runs on to end disc 0, crossed inside it, the world's z' of one sign on the way, the exit is that
// disc's crossing (2.064998), not the chord end (2.4148); where the fan's discs turn through the
// ray's direction on the way, the crossings run out to the rim first: the chord end (2.5).
TEST(DiscFannedEnd, ANoiseRootOfNRunsOnToTheEndDiscUnlessTheFanTurnsThroughTheRay) {
    const Segment a{{Vec3{0.5872906956241581, 0.0, 0.1}, Vec3{0.5872906955934266, -1.3733898299364611e-11, 0.09999999997809238},
                     Vec3{-0.05984650622629695, -1.6214620913310223e-10, 0.0}, Vec3{-0.052743497597749434, 0.0, -0.8065558290966743}},
                    {0.41553801035655574, 0.41553801035655574, 0.41553801035655574, 0.41553801035655574}};
    const Ray ra{{0.5959277678172711, 1.4448499678045723, -1.2831059049914335}, {0.0, -0.7303095792414991, 0.68311632864989}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(a, ra, Caps::closed), {1.5797594668946646, 2.0649979518930404}, 1e-4 * 0.4155));
    const Segment b{{Vec3{0.0, 0.0, 1.0}, Vec3{1.1415265398298387e-10, -1.9025442330497313e-10, 1.0000000003044072}, Vec3{0.0, 0.0, 0.0},
                     Vec3{0.0, 1.0, 0.0}},
                    {0.5, 0.5, 0.5, 0.5}};
    const Ray rb{{0.001139107947485225, 2.0, 0.9999999992482469}, {-0.0, -1.0, -0.0}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(b, rb, Caps::closed), {1.4997857509297587, 2.4999987024314057}, 1e-4 * 0.5));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_slope_root_w_turns_before_the_end: a near-fanned
// end 1 (P3 - P2 ~ 7e-12), the ray within 1e-18 of end disc 1's plane and 1.7e-3 rad off parallel
// to it. The world's z' has a root 2.7e-17 of u inside the end (u rounds it to 1), and W changes
// sign between that root and the end: the discs between them carry the ray's point from disc 1's
// crossing (2.7481) down the chord, not up it, and the exit is the rim's at u = 0.848 (2.912944),
// not the end ball's chord end (2.915705). (W's sign at the end, not at the root, had sent both
// the end rule's and the stretch sweep's half chords the wrong way.)
TEST(DiscFannedEnd, TheSweepAboutASlopeRootWithinAnUlpOfTheEndTakesWsSignAtTheRoot) {
    const Segment s{{Vec3{0.24505726829325325, -0.3046015258338025, -0.1}, Vec3{-0.888121897115909, 0.0, 0.0},
                     Vec3{0.0, 0.926761557239313, -0.8627507328001351}, Vec3{0.0, 0.9267615572438932, -0.8627507327949218}},
                    {0.3845068116250382, 0.37, 0.46017658383620286, 0.4781263302756025}};
    const Ray ray{{-0.39199130176341385, -1.1373477777337027, 0.9507096590926528}, {-0.019137891995287096, 0.751109214831706, -0.659900514081384}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.2129554896369399, 2.912943753201908}, 1e-4 * 0.37));
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 1.2129554896369399, 1e-4 * 0.37);
}

// test_exact.py's REGRESSIONS fanned_end_ray_nearly_in_end_plane_gap_covered and
// near_fanned_end_0_slope_root_chord_covers_a_gap: a fanned and a near-fanned end 0, the ray
// within 1e-13 rad of end disc 0's plane, the world's z' vanishing 1.2e-24 and 4.8e-23 of u inside
// the end. The discs between that root and the end, and those past it, leave a gap in the chord
// (2.01923 to 2.01929, 3.519269 to 3.519407) that the chord at the root covered: the chord rule
// asked the discs on both sides to reach as far as the frame's W at the root needs, its rounding,
// and the world's W there asks for more than the end leaves.
TEST(DiscFannedEnd, TheChordAtASlopeRootNextToAFannedEndLeavesTheGapTheWorldsWOpens) {
    const Segment a{{Vec3{-0.5783224504220751, -0.10287401459492362, -0.3218258064853846}, Vec3{-0.5783224504220751, -0.10287401459492362, -0.3218258064892726},
                     Vec3{-0.22386233932339805, -0.46686278259057257, 0.32706390225721305}, Vec3{-1.192092896e-07, 0.0, 0.0}},
                    {0.3, 0.3, 0.3, 0.3}};
    const Ray ra{{-0.5783224504220751, -2.12210845411313, -0.32182580648491543}, {0.0, 1.0, -2.323491959707986e-13}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(a, ra, Caps::closed), {1.691691667, 2.01923444, 2.019289321, 2.31923444}, 1e-4 * 0.3));
    const Segment b{{Vec3{-0.7165221396359884, -0.0852073314795947, -0.42325816333127475}, Vec3{-0.7165221396359884, -0.0852073314795947, -0.42325816313308856},
                     Vec3{0.0, 0.0, -0.5371403327554595}, Vec3{0.41133035044229094, -0.9387122686115625, -0.3460845629048367}},
                    {0.15040261662652715, 0.15040261662652715, 0.15040261662652715, 0.15040261662652715}};
    const Ray rb{{0.4222326967142225, 3.244730905340325, -0.42325816333180266}, {-0.32357713401333094, -0.9462017957833936, 1.5e-13}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(b, rb, Caps::closed), {3.358378033, 3.519268566, 3.519406988, 3.669671182}, 1e-4 * 0.15));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_wedge_side_from_the_worlds_slope: a near-fanned
// end 1 (P3 - P2 ~ 6.5e-13), the ray through P3 within 5e-17 and 2.5e-17 rad off end disc 1's
// plane. e.T is 1.6e-29, which double rounds away; from the world segment in double-double the
// fan's wedge is the chord's part before P3, and the exit is P3 (3.212257), not the end ball's
// chord end (3.712257).
TEST(DiscFannedEnd, TheWedgesSideComesFromTheWorldsSlopeAtTheEnd) {
    const Segment s{{Vec3{0.0, -0.47930647030864193, 0.0}, Vec3{0.0, 0.0, -0.32213749705599104},
                     Vec3{0.0, 1.626276075780307e-13, -6.277308076771852e-13}, Vec3{0.0, 0.0, 0.0}},
                    {0.4810568304698606, 0.28267473994410197, 0.20257357511981844, 0.5}};
    const Ray ray{{-2.7817505571489183, -1.555041232749086, -0.40286796868065655}, {0.8659802022054645, 0.48409621693545596, 0.12541587673401983}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.7981737700729057, 3.212256527417602}, 1e-4 * 0.2));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_wedge_gap_with_s_t_in_double_double: a near-fanned
// end 0 (P1 - P0 ~ 1.8e-12), the ray 4e-17 rad off end disc 0's plane and turning through the
// fan's normals: the wedge's two pieces leave the gap between s_a and s_T (2.865316 to 2.869300),
// which the end ball's chord had covered where the wedge counted s_T's rounding as double's.
TEST(DiscFannedEnd, TheWedgeDecidesWithItsEndDiscCrossingInDoubleDouble) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, -1.7788357658265277e-12, 1.6400675604354677e-13},
                     Vec3{0.3674047864687877, -0.38691928822069854, -0.911699498644563}, Vec3{0.8960862138671097, 0.3417672560818692, -1.0}},
                    {0.0507888905997774, 0.5, 0.2504968641678363, 0.25244133367992266}};
    const Ray ray{{-2.860604769207034, 0.020493125712147585, 0.22227075182603082}, {0.9969694782998539, -0.007142203309559826, -0.0774651422925305}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed),
                               {2.818511355266589, 2.8653157791127497, 2.8693002458663663, 3.1648879555603555}, 1e-4 * 0.05));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_end_sweep_clipped_to_the_least_radius: the end
// sweep next to a tapering end 0 (r' = -0.47 per unit u) fills the chord of its discs' least
// radius, not the end ball's: exit 2.333178, not 2.333225.
TEST(DiscEndSweep, IsClippedToTheLeastRadiusOfTheDiscsItSweeps) {
    const Segment s{{Vec3{0.0, -0.2296784047800362, 0.004251296376798885}, Vec3{7.102194835315507e-06, -0.22968523968119484, 0.004260048573448754},
                     Vec3{0.4470816683497343, -0.9999999999999999, -0.7411452161010761}, Vec3{0.1911405268534121, 0.0, 0.0}},
                    {0.25644317324226884, 0.1, 0.21769050714233962, 0.3007797831620749}};
    const Ray ray{{-1.2301155972892535, 0.823169214259365, -1.343936364325593}, {0.5387908208490143, -0.5185132330313185, 0.663964214803972}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.103838776786751, 2.3331783665587293}, 1e-4 * 0.1));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_split_part_past_the_root_holds_no_disc: the
// world's z' vanishes 1.2e-23 of u before a near-fanned end 1; the piece through that root splits
// there, and its part beyond the root holds only end disc 1, which the ray crosses 3.8e13 off its
// centre: no point of the solid (entry 3.848485, not the chord's near end 3.759039).
TEST(DiscFannedEnd, ASplitPartPastTheSlopeRootWhoseDiscMissesTheRayIsNoPiece) {
    const Segment s{{Vec3{0.0, 0.7973450368234114, 0.006}, Vec3{-0.5464409494338404, -0.3770230375917122, 0.9186370825160481},
                     Vec3{0.0, -6.675997218382936e-08, -3.811908745582113e-08}, Vec3{0.0, 0.0, 0.0}},
                    {0.16185474724861626, 0.16185474724861626, 0.16185474724861626, 0.16185474724861626}};
    const Ray ray{{3.7770290244245763, 0.5092743428513569, -0.872779498628357}, {-0.962009138126216, -0.13537558859249313, 0.23709042193832094}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {3.848484938188033, 4.197407653748017}, 1e-4 * 0.16));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_noise_rim_root_leaves_across_the_centre and
// near_fanned_end_0_noise_rim_root_chord_end_late: a root of N (its noise) in a re-solved stretch
// next to a near-fanned end 0, whose point the world puts inside its disc, the piece not running
// on to end disc 0. Its rim is the chord end on the side where the world's crossing leaves the
// discs going out: across the centre in the first (entry 1.543063, not 1.538148), the exit
// 2.412108 in the second (not the chord end 0.0041 past it).
TEST(DiscFannedEnd, ANoiseRootOfNTakesTheSideWhereTheWorldsCrossingLeavesTheDiscs) {
    const Segment a{{Vec3{0.20501958179216673, 0.7499492910110668, 0.0}, Vec3{0.2050195818241952, 0.7499492910110668, 0.0},
                     Vec3{0.0, -0.8287608495814425, -0.6625192109683598}, Vec3{0.8508351366499647, -0.6, -0.7088416573388594}},
                    {0.5, 0.3116598538092431, 0.45121296672223, 0.05528138588895262}};
    const Ray ra{{0.20501471930523793, 0.9415037278098464, -1.9999999999949027}, {3.3333333333148146e-06, 0.0, 0.9999999999944444}};
    EXPECT_TRUE(crossings_near(disc::all_crossings(a, ra, Caps::closed), {1.5430627174014664, 2.461851597095265}, 1e-4 * 0.05));
    const Segment b{{Vec3{0.2, 0.0, 0.16583599329542387}, Vec3{0.2, 0.0, 0.16583599320019546},
                     Vec3{0.0, -0.3502482099211023, 0.05341670667729059}, Vec3{0.22373443896158363, 0.0, 0.6958151448142793}},
                    {0.06969224680326364, 0.3794505261619196, 0.27434115613025484, 0.2327991171858268}};
    const Ray rb{{-0.002415657415664657, -2.374264731482525, 0.16797608430504551}, {0.05949902759242654, 0.9982280377081, -0.0008065041795461634}};
    const Crossings c = disc::all_crossings(b, rb, Caps::closed);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_NEAR(c[1].t, 2.412108, 1e-4 * 0.07);
}

// test_exact.py's REGRESSIONS near_fanned_end_0_wedge_of_a_missed_end_ball: the ray passes 0.011
// outside end ball 0 of a near-fanned end (and misses the solid), the root of z' at the end
// itself: the end rule's wedge of that ball is no touch either.
TEST(DiscFannedEnd, TheEndRuleMakesNoWedgeOfAnEndBallTheRayMisses) {
    const Segment s{{Vec3{-0.9303537536518833, 0.0, 0.04191399180012545}, Vec3{-0.9303537535893339, -7.47919356146278e-11, 0.04191399180012545},
                     Vec3{0.9335120391065006, -0.9605859048587564, 0.0}, Vec3{0.7120148242209514, 0.55, 0.5562047348107391}},
                    {0.05, 0.3507646886041458, 0.3507646886041458, 0.13231054529192698}};
    const Ray ray{{-0.9664597117915957, -0.049394466157332804, -2.4870502708644784}, {0.0, 0.0, 1.0}};
    EXPECT_TRUE(disc::all_crossings(s, ray, Caps::closed).empty());
    EXPECT_FALSE(disc::any_hit(s, ray, Caps::closed));
    EXPECT_FALSE(disc::first_hit(s, ray, Caps::open).has_value());
}

// test_exact.py's REGRESSIONS near_fanned_end_0_root_within_1e_22_piece_across_it_split: the root
// of the world's z' 1.2e-22 of u inside end 0, which world_slope does not resolve but double-double
// places, is taken off the end, and the discs between it and the end sweep the chord's near half:
// the entry is 1.836143 (the end's one-sided sweep alone missed that half: 1.999991). Past the
// root the discs run back from the chord's far end to 2.0000100, leaving a gap (1.9999931,
// 2.0000100) in no disc, 1.03 tol wide, which a piece across the root had covered.
TEST(DiscEndRoot, ARootOfZpWithinResolutionOfAnEndIsPlacedOffItByThePlacedSign) {
    const Segment s{{Vec3{0.48753388522298713, -1e-05, 0.0}, Vec3{0.48753388522298713, -3.304767645380182e-05, -9.741261592190613e-12},
                     Vec3{-0.6238213209063969, -1.0, 0.6632906990784462}, Vec3{0.6, 0.85, 0.0}},
                    {0.16386740453806214, 0.16386740453806214, 0.16386740453806214, 0.16386740453806214}};
    const Ray ray{{2.463676318191472, -9.869796204118102e-06, -0.30806019658725936}, {-0.9880662761528616, -6.510157243308717e-08, 0.15402932814698894}};
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 1.836142595461938, 1e-4 * 0.16);
    EXPECT_TRUE(h->entering);
    const double tol = 1e-4 * 0.16386740453806214;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.836142595461938, 1.9999931237782582, 2.0000100006638517, 2.2493171068910724}, tol));
    // Open caps: the exit at 1.9999931 is through end disc 0's face, no surface, and not reported.
    const Crossings o = disc::all_crossings(s, ray, Caps::open);
    ASSERT_TRUE(crossings_near(o, {1.836142595461938, 2.0000100006638517, 2.2493171068910724}, tol));
    EXPECT_TRUE(o[1].entering);
    EXPECT_FALSE(o[2].entering);
}

// test_exact.py's REGRESSIONS planar_thick_segment_ray_normal_to_its_plane_lone_exit: a planar
// segment, the ray normal to its plane (parallel to every disc); (p - o).p' comes within 2.3e-17
// of 0 without reaching it, so the ray lies in no disc's plane: no crossing, though the frame's W
// has a cluster there.
TEST(DiscInPlane, AClusterOfWThatTheWorldKeepsClearOfZeroHoldsNoChord) {
    const Segment s{{Vec3{0.0, 0.0, -0.25}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, -0.375, -0.25}, Vec3{0.0, 0.0, 0.125}},
                    {1.2310239953229094, 1.2310239953229094, 1.2310239953229094, 1.2310239953229094}};
    const Ray ray{{-0.1802041241387681, 0.3003402068979468, -0.355544331036715}, {1.0, 0.0, 0.0}};
    EXPECT_TRUE(disc::all_crossings(s, ray, Caps::closed).empty());
    EXPECT_FALSE(disc::any_hit(s, ray, Caps::closed));
    EXPECT_FALSE(disc::first_hit(s, ray, Caps::closed).has_value());
}

// test_exact.py's REGRESSIONS near_fanned_end_0_rim_root_before_a_root_of_the_slope_on_its_own_side:
// P0 == P2, end 0's tangent 8.7e-6, the ray through P0. The discs next to end 0 carry the ray's
// point from disc 0's centre up to their rim at the chord's far end, just before a root of z'; that
// rim root is a rim point (its world offset on the rim to 6.4e-9 of the half chord), not N's noise.
TEST(DiscFannedEnd, ARimRootWhosePointIsOnTheRimKeepsItsOwnSide) {
    const Segment s{{Vec3{0.028320703860306606, -0.8415172117018126, 0.03}, Vec3{0.028329444046857645, -0.8415172117028652, 0.030000586215403243},
                     Vec3{0.028320703860306606, -0.8415172117018126, 0.03}, Vec3{0.0, 0.03349274943720437, -1e-05}},
                    {0.27606808045857584, 0.14887791204521317, 0.42637984988416566, 0.27075339524938574}};
    const Ray ray{{-1.9671958620883219, -0.8415169713761892, -0.1038418283816207}, {0.9977582829743142, -1.20162811694109e-07, 0.06692091419081035}};
    const double tol = 1e-4 * 0.14887791204521317;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.7298855673022535, 1.999411401231062, 2.0, 2.2701172718840272}, tol));
}

// test_exact.py's REGRESSIONS stalled_end_1_sweeps_past_the_end_point (the twenty-second session's
// part of it): P1 == P3, P2 1.1e-7 off them, the ray through P3.
namespace {
const Segment kStalledAtP3{{Vec3{0.020441017294484665, 0.2783213397562563, 0.9818824600127538}, Vec3{0.0, 0.0980195871751317, -0.1277898264646551},
                            Vec3{1.4384343059269002e-16, 0.0980195871751317, -0.12778971381841162}, Vec3{0.0, 0.0980195871751317, -0.1277898264646551}},
                           {0.09911385001407474, 0.09911385001407474, 0.09911385001407474, 0.09911385001407474}};
const Ray kThroughP3{{-1.7047471007317556, 3.716560359716831, -0.12778982428778116}, {0.4261867751829389, -0.9046351931354247, -5.442184836270967e-10}};
}  // namespace

// The edge of a noise cluster of N in a twice re-solved stretch, 1.6e-10 of u before end 1, takes
// the world's point (0.017 r before P3, inside its disc), not the frame's W / z' there, 0.46 r off
// past P3: the first interval ends at P3. (The second interval that the sweep at the frame's root
// of z' added is gone since the twenty-fifth session: NoSweepAtARootOfTheFramesSlopeThatTheWorldPlacesAway.)
TEST(DiscStalledEnd, AClusterEdgeInAReSolvedStretchTakesTheWorldsPoint) {
    const Segment& s = kStalledAtP3;
    const Ray& ray = kThroughP3;
    const double tol = 1e-4 * 0.09911385001407474;
    const Crossings c = disc::all_crossings(s, ray, Caps::closed);
    ASSERT_GE(c.size(), 2u);
    EXPECT_NEAR(c[0].t, 3.899938350135121, tol);
    EXPECT_TRUE(c[0].entering);
    EXPECT_NEAR(c[1].t, 3.999999998085596, tol);
    EXPECT_FALSE(c[1].entering);
}

// test_exact.py's REGRESSIONS near_fanned_end_1_rim_end_past_its_rim_by_placement_split_kept: a
// piece of N from a rim root across a root of z' 1.5e-11 of u before a fanned end 1 (tangent
// 3.3e-6) is split there, though the rim end's world offset lies 7.2e-8 of the half chord past the
// rim: the gap between end disc 1's crossing and the far part's trough stays open.
TEST(DiscFannedEnd, ARimEndOfAPieceIsInItsDiscForTheSplitAtARootOfZp) {
    const Segment s{{Vec3{5.960464477539063e-08, -0.9999999999999999, 0.0}, Vec3{0.0, -0.40239812237974293, 0.0},
                     Vec3{-2.7323108361455148e-06, -0.041648278687235196, -1.909909797895999e-06}, Vec3{1e-07, -0.041648278687235196, 0.0}},
                    {0.11057899995797102, 0.4153908956652713, 0.1, 0.3611325276667073}};
    const Ray ray{{1.7577018110247296, -0.041648278687235196, -2.6065930487065394}, {-0.559090695341705, 0.0, 0.829106503642523}};
    const double tol = 1e-4 * 0.1;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.782725393197343, 3.143592814729386, 3.144171165800853, 3.504990448506826}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_chord_at_a_root_of_the_slope_off_its_plane: a
// root of z' 2.3e-10 of u before a fanned end 1 (tangent 1.7e-12), the ray 1e-12 rad off the end's
// tangent: the frame's W at the root is within its tolerance of 0, the world's is not, so the ray
// lies off disc u0's plane and ball u0's chord is no part of the solid.
TEST(DiscFannedEnd, NoChordAtARootOfZpWhereTheWorldsWIsClearOfZero) {
    const Segment s{{Vec3{-0.25526672792394034, 0.3936944193876497, 0.75}, Vec3{0.0, 0.539194629854002, -0.8056965263090023},
                     Vec3{-2.879984743516787e-11, -0.38731674125503657, 0.19223329275150383},
                     Vec3{-2.879984743516787e-11, -0.38731674125503657, 0.19223329275319645}},
                    {0.3053664727857558, 0.3770827883476974, 0.05, 0.39433201035650295}};
    const Ray ray{{3.108020246735752, -0.38731674125503823, 0.1922332926324352}, {-1.0, 1.3184687398665729e-17, 9.635762586011026e-13}};
    const double tol = 1e-4 * 0.05;
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {2.713688239061782, 3.4931838854384667}, tol));
    }
}

// test_exact.py's REGRESSIONS straight_segment_zero_end_tangent_ray_past_its_end_plane: P0 == P1 ==
// P2, a straight segment along z, the ray along y 1.1e-16 beyond end disc 0's plane. Every disc is
// parallel to the ray and none contains it: no crossing (the frame's W cluster next to u = 0 had
// been taken for the round solid there).
TEST(DiscInPlane, AStraightSegmentWithAZeroEndTangentIsMissedPastItsEndPlane) {
    const Segment s{{Vec3{0.0, 0.0, 0.875}, Vec3{0.0, 0.0, 0.875}, Vec3{0.0, 0.0, 0.875}, Vec3{0.0, 0.0, 0.0}}, {0.125, 0.25, 0.25, 0.25}};
    const Ray ray{{0.0, -0.875, 0.8750000000000001}, {0.0, 1.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
    }
}

// world_numerator_clear on a straight segment from (0, 0, 1) to the origin (P0 == P1 == P2: R = 3
// (P3 - P2), reduced twice at u = 0) and a ray along y at height h: the numerator is 3 (h - (1 -
// u^3)), of one sign on [ua, ub] exactly where 1 - u^3 stays on one side of h there.
TEST(DiscInPlane, WorldNumeratorClearCertifiesTheSignOfThePlaneOffset) {
    const Segment s{{Vec3{0.0, 0.0, 1.0}, Vec3{0.0, 0.0, 1.0}, Vec3{0.0, 0.0, 1.0}, Vec3{0.0, 0.0, 0.0}}, {0.1, 0.1, 0.1, 0.1}};
    const Ray above{{0.0, -1.0, 1.0 + 1e-15}, {0.0, 1.0, 0.0}}, middle{{0.0, -1.0, 0.5}, {0.0, 1.0, 0.0}};
    EXPECT_TRUE(disc::detail::world_numerator_clear(s, above, 0.0, 1.0, 2, 0, +1));
    EXPECT_FALSE(disc::detail::world_numerator_clear(s, above, 0.0, 1.0, 2, 0, -1));
    EXPECT_FALSE(disc::detail::world_numerator_clear(s, middle, 0.0, 1.0, 2, 0, +1));  // a root at 0.5^(1/3)
    EXPECT_FALSE(disc::detail::world_numerator_clear(s, middle, 0.0, 1.0, 2, 0, -1));
    EXPECT_TRUE(disc::detail::world_numerator_clear(s, middle, 0.0, 0.75, 2, 0, -1));  // 1 - 0.75^3 > 0.5
    EXPECT_TRUE(disc::detail::world_numerator_clear(s, middle, 0.85, 1.0, 2, 0, +1));  // 1 - 0.85^3 < 0.5
    // Unreduced (k0 = k1 = 0) on a part away from the end, where p' = 3 u^2 (P3 - P2) is not 0.
    EXPECT_TRUE(disc::detail::world_numerator_clear(s, middle, 0.1, 0.75, 0, 0, -1));
    EXPECT_FALSE(disc::detail::world_numerator_clear(s, middle, 0.1, 0.9, 0, 0, -1));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_sweep_to_the_end_takes_the_worlds_end_crossing:
// a root of z' 6.9e-22 of u inside a near-fanned end 0 (tangent 1.1e-5). The discs between the end
// and the root cross the ray outside their rims (end disc 0's crossing 14 r out, where
// double-double places z''s sign though world_slope does not resolve it): their one-sided sweep
// adds nothing, and the solid is one interval.
TEST(DiscFannedEnd, TheSweepToTheEndTakesTheWorldsEndCrossingWhereZpsSignIsPlaced) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{-4.3292656586550325e-06, 3.2141852850345077e-06, 9.8502277660065e-06},
                     Vec3{0.9999999999999999, 0.0, 0.0}, Vec3{0.0, -0.7697360999696827, -1.0}},
                    {0.1207381346269382, 0.1207381346269382, 0.1207381346269382, 0.1207381346269382}};
    const Ray ray{{2.028800994959996, 2.5560877191831923, 0.05761074311680648}, {-0.6215910774723745, -0.7831430107871737, -0.017650979064442955}};
    const double tol = 1e-4 * 0.1207381346269382;
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {3.116566416930076, 3.2638837144386805}, tol));
    }
}

// test_exact.py's REGRESSIONS fanned_end_1_ray_parallel_to_the_whole_fan_misses_it: the ray exactly
// parallel to end disc 1 (fanned to 2.3e-12) and to the plane normal to P2 - P1, off both planes on
// the same side: no disc of the fan holds it, and the solid is missed.
TEST(DiscFannedEnd, ARayParallelToTheWholeFanOffItsPlanesMissesIt) {
    const Segment s{{Vec3{0.0, -0.4368964303500297, 0.9739868981935835}, Vec3{1.192092896e-07, 0.0, -0.6926800173430219},
                     Vec3{-0.7545221838266427, 0.0, -0.33333333333425885}, Vec3{-0.7545221838245477, 0.0, -0.3333333333333333}},
                    {0.3155315251004738, 0.3, 0.22367997244419074, 0.38880784032074067}};
    const Ray ray{{-0.7540434212773006, 3.3081395068470414, -0.3240586816492653}, {0.0, -1.0, -0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
    }
}

// test_exact.py's REGRESSIONS fanned_end_1_cluster_edge_in_the_sliver_takes_the_wedge: next to an
// end 1 fanned to 1.3e-12 the entry's rim lies inside a noise cluster of N at the end, too narrow to
// re-solve; the fan's wedge gives it (the cluster's edge had been the entry, 1.6e-3 late).
TEST(DiscFannedEnd, AClusterEdgeInsideTheFansSliverTakesTheWedge) {
    const Segment s{{Vec3{-0.3784632152873669, 0.0, 0.30234330311470603}, Vec3{-0.8695923059755719, 0.22105015426044106, -0.7691528773416554},
                     Vec3{-0.536924057064284, 0.9999999999991299, -0.8829655821158544}, Vec3{-0.5369240570655774, 1.0, -0.882965582115848}},
                    {0.05000000000000001, 0.05000000000000001, 0.05000000000000001, 0.05000000000000001}};
    const Ray ray{{0.09518860377922178, 1.933810402162994, -2.5349944588031854}, {-0.31781476366666606, -0.47846049735339846, 0.8185776251937502}};
    const double tol = 1e-4 * 0.05;
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {1.9583790028583052, 2.102908951897037}, tol));
    }
}

// test_exact.py's REGRESSIONS straight_folding_segment_end_on_ray_interval_missed: a straight
// segment whose parameter turns back (P0 == P1, P2 and P3 on the z axis either side), met end-on
// off the axis. x and y are constant, N = D z'^2, and the entry's root of N, placed to N's noise,
// has D a little below -noise_D: the rim root is kept (kRimRootBallSlack), not dropped as off
// every ball (the interval had been reported as a touch at its exit).
TEST(DiscRimRoot, ARootOfNPlacedToItsNoiseKeepsItsCandidate) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, -0.375}, Vec3{0.0, 0.0, 0.375}},
                    {0.06920243277770133, 0.047901709977770275, 0.19140625, 0.0390625}};
    const Ray ray{{0.0, 0.10380364916655199, -0.75}, {0.0, 0.0, 1.0}};
    const double tol = 1e-4 * 0.0390625;
    for (Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {0.6562954303542675, 0.7601997737332751}, tol));
}

// test_exact.py's REGRESSIONS fanned_end_0_exit_late_at_a_root_of_the_slope: next to an end 0
// fanned to 6.7e-12 the re-solved stretch's N has a root where the world puts the ray's point
// outside its disc; the piece begins at the world's rim instead (world_rim_between), not at that
// root's chord end (an exit 0.078 late).
TEST(DiscFannedEnd, AFrameRimRootOffItsDiscTakesTheWorldsRim) {
    const Segment s{{Vec3{0.8813884822413436, 0.0, 0.0}, Vec3{0.8813884822402177, -4.73473415711458e-12, 4.696847475485493e-12},
                     Vec3{-0.2, -0.8410727748301641, 0.834342627922338}, Vec3{0.8916736090573769, 0.24278290047589723, 0.0}},
                    {0.12720998840233022, 0.12720998840233022, 0.12720998840233022, 0.12720998840233022}};
    const Ray ray{{-1.405014019004943, 1.2341346051032955, 0.6242005786568355}, {0.8392061350429466, -0.4703411740898095, -0.2729693075459204}};
    const double tol = 1e-4 * 0.12720998840233022;
    for (Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {2.6164027204425526, 2.643473931903953}, tol));
}

// test_exact.py's REGRESSIONS near_point_segment_shape_below_the_frames_digits: a segment shrunk to
// 1e-12, whose shape the frame keeps to four digits; the frame's root of N where the first piece
// ends is its rounding's, and the piece ends at the world's rim (world_rim_between): the exact
// sliver of 6e-13, not an interval 1.1e-4 long. Then the chord of the cusp's ball at u = 1/3 (the
// ball reading of its disc; the limit reading has no more).
TEST(DiscShrunkSegment, AFrameRimRootOffItsDiscTakesTheWorldsRim) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1e-12}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}}, {0.5, 0.125, 0.5, 0.25}};
    const Ray ray{{0.07756315349925287, -1.5822670616214762, -1.2461600631247136}, {0.0, 0.7071067811865475, 0.7071067811865475}};
    const double tol = 1e-4 * 0.125;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.7623364621586823, 1.7623364621592563, 1.793786505080322, 2.206213494920307}, tol));
    // Open caps: the sliver is entered through end disc 0's face, which is no surface then.
    const Crossings open = disc::all_crossings(s, ray, Caps::open);
    EXPECT_TRUE(crossings_near(open, {1.7623364621592563, 1.793786505080322, 2.206213494920307}, tol));
    if (open.size() == 3) {
        EXPECT_FALSE(open[0].entering);
    }
}

// test_exact.py's REGRESSIONS fanned_end_1_local_in_plane_root_of_w_in_the_sliver_takes_the_wedge:
// next to an end 1 fanned to 2.6e-12 the ray passes through end ball 1 off the end disc's plane and
// off the plane normal to P2 - P1, on one side of both: no disc of the fan holds a point of it. A
// root of W inside the fan's sliver is the wedge's to decide (empty), not the local in-plane rule's
// (the end ball's chord had been reported).
TEST(DiscFannedEnd, ARootOfWInsideTheSliverIsTheWedges) {
    const Segment s{{Vec3{0.14258622787443875, -0.5164016012204108, 0.0}, Vec3{0.2908152642335413, -0.1, 0.3489208278531264},
                     Vec3{2.5692192150699845e-12, 1.0, 0.0}, Vec3{0.0, 1.0, 0.0}},
                    {0.26893544002883096, 0.1484516263714742, 0.20761745322242775, 0.12154403832363606}};
    const Ray ray{{-3.2361232123038086e-07, 1.1159818930247638, -3.999999999999987}, {7.270474082452766e-08, 0.0, 0.9999999999999973}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_EQ(disc::all_crossings(s, ray, caps).size(), 0);
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
    }
}

// test_exact.py's REGRESSIONS end_on_straight_segment_slope_root_by_newton_step_far_off: the root
// of the world's z' next to end 0 is where the quadratic z' vanishes (4e-9), not where Newton's
// step from the end lands (u = 0.5, z'' vanishing with z' there), whose ball's chord end had been
// the exit.
TEST(DiscEndSlopeRoot, TheRootNearAnEndIsTheQuadraticsNotNewtonsStep) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 2.0203838189305387e-09, 0.0}, Vec3{0.0, 2.0203838189305387e-09, 0.0}, Vec3{0.0, 0.0, 0.5}},
                    {0.125, 0.25, 0.25, 0.25}};
    const Ray ray{{0.0, -4.040767637861077e-09, 1.5}, {-0.0, 4.040767637861077e-09, -1.0}};
    const double tol = 1e-4 * 0.125;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.0, 1.6250000033882865}, tol));
    // The helper itself: d . p' / 3 = 2.4e-17 (1 - 2u) - 1.5 u^2 vanishes at u = +-4.04e-9: the
    // root inside is the nearest to either end (at v = 1 - 4.04e-9 from end 1; the other, at
    // -4.04e-9, lies past end 0).
    RayFrame f = make_frame(ray);
    const LocalSegment l = to_local(s, ray, f);
    EXPECT_NEAR(disc::detail::world_slope_root_near_end(l, 0), 4.0407676e-9, 1e-15);
    EXPECT_NEAR(disc::detail::world_slope_root_near_end(l, 1), 1.0 - 4.0407676e-9, 1e-15);
}

// test_exact.py's REGRESSIONS fanned_end_0_ray_along_x_exit_late: an end 0 tangent of 1.8e-12 with
// P0 == P2 (so P2 - P1 = -T): the discs' normals turn on through the curve's next order, not the
// fan's T + lambda a, and the end takes the one-sided sweep, not end disc 0's whole chord (an
// exit 0.17 late).
TEST(DiscFannedEnd, AnEndWhoseNextSpanIsAsShortIsNoFan) {
    const Segment s{{Vec3{-0.3494490423696405, -0.4932016417707511, 0.0}, Vec3{-0.3494490423696405, -0.49320164177000303, 1.6720930190902151e-12},
                     Vec3{-0.3494490423696405, -0.4932016417707511, 0.0}, Vec3{5.960464477539063e-08, 0.55, 0.6553801842633922}},
                    {0.43121443988469466, 0.28785600219925633, 0.05, 0.28785600219925633}};
    const Ray ray{{-4.177404548793876, -0.4932016417707511, 0.017248577595387785}, {1.0, 0.0, 0.0}};
    const double tol = 1e-4 * 0.28785600219925633;
    for (Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.3970863720668287, 4.091162725647311}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_sweep_at_a_root_of_the_slope_covers_a_gap: a rim root
// just past a root of the world's z' next to a near-fanned end 1 takes the side where the world's
// crossing leaves the discs before that root (world_exit_side stops at it), not the far side the
// discs beyond it bring the crossing back from (a gap of 2.1e-4 had been covered).
TEST(DiscFannedEnd, TheExitSideSearchStopsAtARootOfZp) {
    const Segment s{{Vec3{0.0, 0.8282044400542485, -0.05428449805912172}, Vec3{0.0, 0.8282044400542485, -0.05428449805912172},
                     Vec3{-6.020581811630991e-08, -1.0000004343350049, 0.0}, Vec3{0.0, -1.0, 0.0}},
                    {0.35372431994496734, 0.5, 0.07610760273778447, 0.3}};
    const Ray ray{{-1.9712661154568007, -1.000001031697236, 0.33780237762396353}, {0.9856329887021331, 0.0, -0.16890118881198177}};
    const double tol = 1e-4 * 0.3;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.7000023081760598, 2.0000076913940954, 2.000220894832724, 2.2999979610920818}, tol));
}

// test_exact.py's REGRESSIONS stalled_end_1_gap_covered: P1 == P3 and P2 6e-12 off, so the world's
// z' = A - B (1 - u)^2 next to end 1, its root 4.7e-9 of u inside a noise stretch of N 6.2e-8 wide.
// add_stretch_sweep brackets that root (it had interpolated it as if z' were affine, at 3.5e-10,
// found W's sign there unplaced, and taken disc u0's whole chord over a gap of 0.0084).
TEST(DiscStalledEnd, TheStretchSweepBracketsARootOfZpThatIsNotAffine) {
    const Segment s{{Vec3{-0.8100588139084723, 0.46396711074437724, 0.0}, Vec3{-0.21955934716484582, 0.9, -0.33784762804973123},
                     Vec3{-0.21955934717031986, 0.8999999999940321, -0.33784762805446883},
                     Vec3{-0.21955934716484582, 0.9, -0.33784762804973123}},
                    {0.2754580641858401, 0.2754580641858401, 0.2754580641858401, 0.2754580641858401}};
    const Ray ray{{-0.21955934102875269, 2.186780303120699, -1.9587933339165609}, {-3.924113768729907e-14, -0.621751370228979, 0.7832146791387322}};
    const double tol = 1e-4 * 0.2754580641858401;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.79414782338491, 2.0611609433724905, 2.0696058964422948, 2.437544367147749}, tol));
}

// test_exact.py's REGRESSIONS fanned_end_1_ray_through_p3_far_half_missed and
// fanned_end_1_fan_sweep_below_the_resolve_width_entry_late: the ray through P3 of a fanned end 1
// (s_T = s_a), with e.T e.a < 0: the fan's normals turn through the one normal to the ray within
// the sliver, and the fan's discs sweep the end ball's whole chord, which the wedge now decides
// (the far half, 0.20, had been missed; the near half's entry had come 0.0992 late).
TEST(DiscFannedEnd, TheRayThroughTheEndPointMeetsTheWholeChordWhereTheFanTurnsThroughIt) {
    {
        const Segment s{{Vec3{0.0, 0.0, -0.1586013912559021}, Vec3{0.0, 0.6, -0.5120180015993067},
                         Vec3{-0.22806104428245774, -0.15860139129101758, 0.09711149509496031},
                         Vec3{-0.22806104427918572, -0.1586013912559021, 0.09711149511524053}},
                        {0.20127490766082345, 0.20127490766082345, 0.20127490766082345, 0.20127490766082345}};
        const Ray ray{{1.0314699308312907, 0.5286933332642106, -1.2961607985818944}, {-0.6297654875552382, -0.3436473622600564, 0.6966361468485675}};
        const double tol = 1e-4 * 0.20127490766082345;
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                               {1.3891356289512946, 1.5898814675479018, 1.6157039699509343, 2.2012749076608236}, tol));
    }
    {
        const Segment s{{Vec3{-0.18488607362406184, 0.09273770558959504, 0.0}, Vec3{0.0, 0.0, 0.0},
                         Vec3{0.1, 9.996893775158885e-10, 0.08201201642534905}, Vec3{0.1, 1e-09, 0.08201201642534905}},
                        {0.44136813828901744, 0.44136813828901744, 0.44136813828901744, 0.44136813828901744}};
        const Ray ray{{-2.320746507426635, 1.000834548092636e-09, -0.5393294029997562}, {0.9686024963867713, -3.3392400377405253e-13, 0.24861456914934593}};
        const double tol = 1e-4 * 0.44136813828901744;
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.057847501208994, 2.940583777787029}, tol));
    }
}

// test_exact.py's REGRESSIONS fanned_end_0_opposed_to_its_next_span_cusp_in_the_fan: a planar
// segment, the ray normal to its plane, end 0 fanned to 2.8e-11 with T opposed to P2 - P1, so p'
// vanishes 2.4e-10 of u inside and the discs turn about the ray there: W, of one sign at both ends
// of its noise cluster next to end 0, dips below 0 and back within it, and the end ball's chord is
// the solid (it had been dropped: the ray missed).
TEST(DiscFannedEnd, AnUntiltedClusterAtTheEndKeepsItsChordUnlessWStaysClear) {
    const Segment s{{Vec3{0.0, -0.9012429006687133, 0.0}, Vec3{2.7520760656431065e-11, -0.9012429006687133, 0.0},
                     Vec3{-0.05773885240096788, -0.9012429006687133, 0.0}, Vec3{-0.6362786862984109, 0.11061828085021044, 0.0}},
                    {0.4788461408411933, 0.33834481619003004, 0.25161676306032754, 0.15833507854732956}};
    const Ray ray{{-5.459131109772482e-09, -0.9542120375603238, -2.0}, {0.0, 0.0, 1.0}};
    const double tol = 1e-4 * 0.4788461408411933;
    for (Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {1.5240925541271435, 2.4759074458728567}, tol));
}

// test_exact.py's REGRESSIONS fanned_end_1_wedge_past_the_last_discs_crossing_exit_late: an end 1
// fanned to 2.2e-10, the ray 0.13 rad off the plane normal to P2 - P1. The fan's discs reach s_a
// (that plane's crossing) only to first order: the wedge's piece ends at the crossing of the
// sliver's last disc (it had ended at s_a, past the fold where the discs beyond turn back: an exit
// 2.8 tol late).
TEST(DiscFannedEnd, TheWedgeEndsAtTheSliversLastDiscNotAtTheLimitPlane) {
    const Segment s{{Vec3{-0.9397309083815784, -0.6, 1e-05}, Vec3{0.9026392488628496, -0.7614260607141436, 0.4487160578950353},
                     Vec3{0.9026392488628784, -1.0000000000287228, 0.44871605767633077},
                     Vec3{0.9026392488628496, -0.9999999999999999, 0.4487160578950353}},
                    {0.396356097010537, 0.396356097010537, 0.396356097010537, 0.396356097010537}};
    const Ray ray{{0.9021642631809441, -0.5250143180943944, 4.416061157354871}, {0.00013021433218992595, -0.13021433218992598, -0.9914858600789823}};
    const double tol = 1e-4 * 0.396356097010537;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {3.6016988038603874, 3.6476101218497208, 3.995416595214227, 4.389133462406728}, tol));
}

// test_exact.py's REGRESSIONS fanned_end_0_parallel_fan_in_plane_root_of_rounding_invented: end 0
// fanned to 6.6e-13, the ray parallel to every disc of the fan and 0.05 off end disc 0's plane. A
// narrow in-plane range next to the end lost the end's tangent to its restriction (W(0) = 0 in the
// frame); the world's W, of one sign there, drops that root (the end ball's chord was invented).
TEST(DiscFannedEnd, AnInPlaneRootAtTheEndThatTheWorldLacksIsDropped) {
    const Segment s{{Vec3{0.0, -0.8187518171260693, 0.4942199862319454}, Vec3{0.0, -0.8187518171260693, 0.49421998623128127},
                     Vec3{0.0, 0.0893271215905338, -0.5121991635189244}, Vec3{-0.08480794064673947, -0.8229186519040028, 0.0}},
                    {0.18991157460190983, 0.18991157460190983, 0.18991157460190983, 0.18991157460190983}};
    const Ray ray{{-2.214382640561663, -0.8976357547849736, 0.5444676190102191}, {1.0, 0.0, 0.0}};
    for (Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_1_pole_side_from_w_at_the_root: z' and W vanish
// within 1e-16 of u = 1 (end 1 tangent 1.1e-5, the ray all but parallel to end disc 1). A piece
// ending with the noise cluster there runs off before the root of z' on the side of W at that root
// (the world segment's), not of the frame's W(1), whose sign is the other: the chord's far end had
// covered the gap of 0.001 between the two intervals.
TEST(DiscNearFannedEnd, APieceEndingAtAPoleTakesTheSideOfWAtTheRoot) {
    const Segment s{{Vec3{-0.9175438162911118, 0.0, 0.2360421315880299}, Vec3{-0.03328418035543712, 0.5076878790642767, 0.980095240933974},
                     Vec3{-0.1827111132372139, 9.581706548675356e-06, -0.6128932717502104}, Vec3{-0.1827111132372139, 0.0, -0.6128874188066845}},
                    {0.23134632329292948, 0.05644626574604504, 0.15, 0.05}};
    const Ray ray{{-0.1022137471637543, -1.563301016361041, -3.1721281700626838}, {-0.030215787784624845, 0.5210470234447723, 0.8529929692136373}};
    const double tol = 1e-4 * 0.05;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {2.9510420240369624, 3.0002651032402574, 3.001244427048256, 3.374917896132134}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_ray_through_p3_fold_candidate_takes_the_placed_offset:
// the ray within rounding of P3 and all but parallel to end disc 1 (end tangent 6.7e-9). A fold
// candidate at u = 1, where the frame's W and z' are noise, takes the world's crossing of end disc 1
// wherever double-double places z''s sign (it had kept the chord's end: an exit 0.025 late).
TEST(DiscNearFannedEnd, AFoldCandidateAtTheEndTakesTheWorldsPlacedOffset) {
    const Segment s{{Vec3{-0.8417199779103948, 0.0, 1e-05}, Vec3{-0.7118092392201802, 0.07047248869672917, 0.0},
                     Vec3{5.923271675813369e-09, -3.118600628453405e-09, -0.6411340037195243}, Vec3{0.0, 0.0, -0.6411340037195243}},
                    {0.09967041632663365, 0.09967041632663365, 0.09967041632663365, 0.09967041632663365}};
    const Ray ray{{0.35885193561308, 0.6815805418091919, 1.251225213190623}, {-0.1756389593460486, -0.33359746790653505, -0.9262093096952684}};
    const double tol = 1e-4 * 0.09967041632663365;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.927475093810251, 2.118070958850243}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_pole_inside_the_end_half_chord_missed: the world's
// z' has its root within 1e-16 inside end 1 (P0 == P3, end tangent 2.7e-6, the ray parallel to end
// disc 1 and 8.2e-5 from P3). The piece reaching the end ends at the chord end that the discs
// before that root run out to (it had ended at P3's own crossing: the half chord before it missed).
TEST(DiscNearFannedEnd, APieceReachingAPoleInsideTheEndEndsAtItsChordEnd) {
    const Segment s{{Vec3{0.0, 0.9658210792447197, 0.8783530990087973}, Vec3{0.25139362538452237, -0.7575044997677369, 0.14863039814839196},
                     Vec3{-2.6680696579759504e-06, 0.9658210792447197, 0.8783530990790197}, Vec3{0.0, 0.9658210792447197, 0.8783530990087973}},
                    {0.14863039814839196, 0.14863039814839196, 0.14863039814839196, 0.14863039814839196}};
    const Ray ray{{8.248516771155648e-05, 0.9658210792447197, 4.0123420797915355}, {-2.6319546172235e-05, 0.0, -0.9999999996536407}};
    const double tol = 1e-4 * 0.14863039814839196;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.985358583719832, 3.2951389618948843}, tol));
}

// The fold case below: a planar segment (x = 0), end 0 tangent 1.1e-5, the ray all but along -x
// (1e-10 rad off) through P0.
namespace {
const Segment kPlanarNearFannedEnd0{{Vec3{0.0, 0.0, -0.9507106713119633}, Vec3{0.0, 1.080967052029878e-05, -0.9507130891283953},
                                     Vec3{0.0, -0.1825948279947489, 0.0}, Vec3{0.0, 0.0, 0.24690835570339265}},
                                    {0.47357924407465507, 0.47357924407465507, 0.47357924407465507, 0.47357924407465507}};
const Ray kAllButNormalThroughP0{{3.5980346059794255, -3.428591768449839e-10, -0.9507106728448318},
                                 {-1.0, 9.529068349570634e-11, 4.260294034809503e-10}};
}  // namespace

// world_crossing_extent on its own: t(u) = P / Q falls from 8614.6 at u = 0 to a fold at u =
// 3.4191856e-6 (t = 3.98802411287, the reference's, tests/python) and rises again; over [0, 1.75e-5]
// the least crossing is the fold's (to the tolerance asked), the greatest the end's. Where t is
// monotone (beyond the fold) the extremes are the range's ends; where Q changes sign (the ray
// parallel to a disc inside the range) there is no extent.
TEST(DiscSweepExtent, FindsTheFoldOfTheCrossingsBetweenTheEnds) {
    const Segment& s = kPlanarNearFannedEnd0;
    const Ray& ray = kAllButNormalThroughP0;
    const double tol_t = 1e-7 * 0.47357924407465507;
    const disc::detail::CrossingExtent e = disc::detail::world_crossing_extent(s, ray, 0.0, 1.75e-5, tol_t);
    ASSERT_TRUE(e.ok);
    EXPECT_NEAR(e.u_lo, 3.4191856e-6, 2e-9);
    EXPECT_EQ(e.u_hi, 0.0);
    auto t_of = [&](double u) {
        const Vec3 p = s.point(u), T = s.tangent(u);
        return dot(p - ray.o, T) / dot(ray.d, T);
    };
    EXPECT_NEAR(t_of(e.u_lo), 3.98802411287, tol_t);  // (t_of in double: good to ~1e-8 here, Q ~ 1e-14)
    const disc::detail::CrossingExtent m = disc::detail::world_crossing_extent(s, ray, 1e-5, 1e-4, tol_t);
    ASSERT_TRUE(m.ok);
    EXPECT_EQ(m.u_lo, 1e-5);
    EXPECT_EQ(m.u_hi, 1e-4);
    // Along y through the segment's plane: d.p' = p'_y changes sign where the curve turns in y.
    const Ray across{{0.0, 5.0, -0.5}, {0.0, -1.0, 0.0}};
    EXPECT_FALSE(disc::detail::world_crossing_extent(s, across, 0.0, 1.0, tol_t).ok);
}

// test_exact.py's REGRESSIONS near_fanned_end_0_planar_ray_across_fold_entry_late: the in-plane
// range's end sweep from disc 0's crossing (8614.6) to its far disc's took t monotone between them,
// as Q = d.p' keeps its sign there; P and Q both vanish about the end and P / Q folds at u = 3.4e-6:
// the entry is that fold (it was the cluster's far edge, 0.0546 late).
TEST(DiscNearFannedEnd, AnEndSweepTakesTheFoldOfItsCrossingsBetweenItsEnds) {
    const double tol = 1e-4 * 0.47357924407465507;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(kPlanarNearFannedEnd0, kAllButNormalThroughP0, caps),
                                               {3.98802411287, 4.07161385005}, tol));
}

// test_exact.py's REGRESSIONS near_point_segment_parallel_within_ulps_shrunk: P0 == P1 == P3 and
// P2 1e-12 off, the ray through them tilted 4.4e-17 rad from the discs. The discs next to end 1
// sweep the ray's crossing from P3 (t = 2) out to the chord's end (1.5) by 1 - u = 7.7e-6; their
// radii drift as (1 - u)^3, and the sweep, cut by a linear estimate of the drift at 1e-6, stopped
// short of it: the end ball's whole chord stood for the rest (an exit at 2.5). Exact: [1.5, 2.0],
// or [1.5, 2.4907] with the cusp's disc at u = 2/3 taken for its ball, as here.
TEST(DiscNearPoint, AnEndSweepRunsAsFarAsTheDriftAllows) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{3e-13, -5e-13, 8e-13}, Vec3{0.0, 0.0, 0.0}}, {0.25, 0.5, 0.5, 0.5}};
    const Ray ray{{0.0, -1.695996608010176, -1.0599978800063599}, {0.0, 0.847998304005088, 0.5299989400031799}};
    const double tol = 1e-4 * 0.5;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings all = disc::all_crossings(s, ray, caps);
        ASSERT_EQ(all.size(), 2);
        EXPECT_NEAR(all[0].t, 1.5, tol);
        EXPECT_TRUE(all[0].entering);
        EXPECT_FALSE(all[1].entering);
        EXPECT_TRUE(std::fabs(all[1].t - 2.0) <= tol || std::fabs(all[1].t - 2.490740740740741) <= tol) << all[1].t;
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_0_in_plane_cluster_crossing_far_off_the_discs: end 0
// fanned to 1.2e-12, the ray 1.5e-7 rad off parallel to the discs next to it and 0.12 off their
// planes. A noise cluster of the frame's W there, where the world's z' changes sign and the discs
// drift, was taken for the ray lying in those planes (the balls' chords: [2.368, 2.637]); the
// world's crossings lie 2e8 radii out. world_discs_miss_over on its own too: true over the
// cluster, false over a part whose discs the ray does cross (the same discs, a ray through P0
// tilted across them).
TEST(DiscNearFannedEnd, AnInPlaneClusterWhoseDiscsTheRayCrossesFarOutIsDropped) {
    const Segment s{{Vec3{1e-05, 0.0, 0.0}, Vec3{1.0000001201402875e-05, 0.0, -2.539431291404497e-19}, Vec3{1e-05, 0.0, 0.0},
                     Vec3{0.10800999725784544, 0.0, -2.283030721418571e-08}},
                    {0.19944787551814908, 0.29588649435759146, 0.3989272993439558, 0.4072042234214675}};
    const Ray ray{{-0.1172729542879487, 0.08891876989617148, -2.5024252193321823}, {2.1081440551750922e-07, -0.0, 0.9999999999999779}};
    for (const Caps caps : {Caps::closed, Caps::open}) EXPECT_EQ(disc::all_crossings(s, ray, caps).size(), 0);
    EXPECT_FALSE(disc::any_hit(s, ray));
    RayFrame f = make_frame(ray);
    const LocalSegment l = to_local(s, ray, f);
    EXPECT_TRUE(disc::detail::world_discs_miss_over(l, 0.0, 4.5e-5, 0.0182));
    const Ray through{{1e-05 - 1.0, 0.0, -0.3}, {1.0, 0.0, 0.3}};  // through P0 at t = 1, across disc 0's plane
    RayFrame g = make_frame(through);
    const LocalSegment m = to_local(s, through, g);
    EXPECT_FALSE(disc::detail::world_discs_miss_over(m, 0.0, 4.5e-5, 0.0397));  // D = r(0)^2 there
}

// test_exact.py's REGRESSIONS near_fanned_end_0_ray_in_end_plane_gap_at_a_narrow_end_cluster: end 0
// tangent 1.7e-5, the ray in end disc 0's plane. The discs next to the end cross the ray at t(u)
// that jumps from 0 (disc 0) to 3.9715 within 1e-13 of u and creeps on by 3.2e-12 to u = 6.6e-13,
// the edge of a narrow noise cluster of N at the end; nothing covered the discs between the local
// in-plane sweep's reach (4.2e-13) and that edge, and the solid came out as two intervals 3.2e-12
// apart. One interval now.
TEST(DiscNearFannedEnd, ANarrowNoiseClusterAtTheEndAddsItsDiscsSweep) {
    const Segment s{{Vec3{0.22030929435167423, 0.0, 0.8}, Vec3{0.22029244869621717, 0.0, 0.8},
                     Vec3{-0.043502704343817866, -0.5908788350615145, -0.06057494445901246},
                     Vec3{-0.9804287846189013, -0.49952242346952314, -0.27073175536367156}},
                    {0.26522792357777053, 0.26522792357777053, 0.26522792357777053, 0.26522792357777053}};
    const Ray ray{{0.22030929435167423, 1.491573341271344, 4.508785508477927}, {-1.137672026043301e-19, -0.40220754279288135, -0.9155485200252975}};
    const double tol = 1e-4 * 0.26522792357777053;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.76215799396, 4.62051039932}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_sweep_model_end_before_the_fold: end 1 fanned to
// 2e-12, the ray through P3 and parallel to disc u0 = 1 - 1.9e-6. The one-sided sweep before u0
// ends where the discs' crossings fold (2.0001249, 9.4e-7 of u before u0), not at the first-order
// model's end (2.0000560, inside the gap between the two intervals).
TEST(DiscNearFannedEnd, AOneSidedSweepEndsAtTheFoldOfItsCrossings) {
    const Segment s{{Vec3{0.0, -0.008991442178326592, 0.0}, Vec3{0.8658838156904838, -0.0755782926059656, 0.0},
                     Vec3{1.2735240983366797e-12, -0.2, 1.6863801000953287e-12}, Vec3{0.0, -0.2, 0.0}},
                    {0.15329427033792303, 0.1042925610523017, 0.15499224895547614, 0.0670773623702208}};
    const Ray ray{{0.0, -0.20000715619133894, 1.9999999999871971}, {0.0, 3.5780956694586137e-06, -0.9999999999935986}};
    const double tol = 1e-4 * 0.15499224895547614;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.93292213824, 2.0, 2.00012485816, 2.06710719452}, tol));
    // Open: end disc 1's face at 2.0 is no surface.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {1.93292213824, 2.00012485816, 2.06710719452}, tol));
}

// test_exact.py's REGRESSIONS stalled_end_1_sweeps_past_the_end_point: the curve stalls at P3 (P1 ==
// P3, P2 1.1e-7 off), the ray through P3 (t = 4). The frame's z' has a root 1.2e-7 of u before the
// end that the world's lacks (its root lies 2.1e-13 inside the end): no sweep at it (they had run
// from P3's crossing out to the chord's ends, an interval invented past the exact exit).
TEST(DiscStalledEnd, NoSweepAtARootOfTheFramesSlopeThatTheWorldPlacesAway) {
    const Segment& s = kStalledAtP3;
    const Ray& ray = kThroughP3;
    const double tol = 1e-4 * 0.09911385001407474;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.89993835014, 3.99999999809}, tol));
}

// test_exact.py's REGRESSIONS degenerate_tip_passed_1e_16_off_touch_invented_by_a_narrow_range: a
// zero-radius tip at P3 that the ray passes 1e-16 off; the discs next to the tip cross the ray 12.6
// radii out, so only the solid's interval away from the tip is met. A plane-clipped range 1.6e-12 of
// u wide at the tip took the fast path and made a touch at t = 4.125 (P3).
TEST(DiscTip, ANarrowClippedRangeAtATipTheRayPassesInventsNoTouch) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0}, Vec3{0.0, 0.0, -0.375}, Vec3{0.0, -0.375, 0.09375}}, {0.25, 0.25, 0.25, 0.0}};
    const Ray ray{{-1.0813861350851335, -2.943292070827192, -2.947648504926938}, {0.26215421456609295, 0.6226162595944708, 0.7373087284671365}};
    const double tol = 1e-4 * 0.25;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {4.31688031378, 4.74966959191}, tol));
    const auto h = disc::first_hit(s, ray);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 4.31688031378, tol);
}

// test_exact.py's REGRESSIONS fanned_end_1_pole_inside_the_end_fan_sweeps_the_chord_missed: end 1
// fanned to 1.1e-12, the ray parallel to end disc 1 to 2.7e-7 rad and 1.2e-6 off its plane, the
// root of z' 1.2e-18 of u inside the end. The fan's discs before the root sweep the end ball's
// whole chord; N saw no piece there, and the end rule had swept only the discs past the root.
TEST(DiscFannedEnd, APoleInsideTheEndTakesTheFansWedgeForTheDiscsBeforeIt) {
    const Segment s{{Vec3{-0.7720303918372093, 0.0, -0.32000503840711747}, Vec3{-0.44217866353413704, 0.0, 0.13861340580429382},
                     Vec3{-0.6798990586036763, 0.12106127973893721, -0.73432068452342},
                     Vec3{-0.6798990586026092, 0.12106127973893721, -0.73432068452342}},
                    {0.4197923770425504, 0.08369117272384873, 0.49999999999999994, 0.3656753262923333}};
    const Ray ray{{-0.6798995673865527, -2.6551680204121433, -0.965973140100064}, {-2.6661073599724735e-07, 0.9999999999999645, 0.0}};
    const double tol = 1e-4 * 0.5;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {2.49328834503, 3.05917025527}, tol));
    EXPECT_TRUE(disc::any_hit(s, ray));
}

// test_exact.py's REGRESSIONS near_fanned_tapered_end_1_sweep_past_the_rim: the radius tapers 0.5
// -> 0.05 into end 1 (tangent 1.3e-5), the ray enters through end disc 1 and grazes out at the rim
// of disc 1 - 6e-7. The one-sided sweep at a root of z' 2e-5 of u before the end is clipped to the
// chord of the discs that carry its crossing out (it was ball t0's, an exit 3.9 tol late).
TEST(DiscNearFannedEnd, AOneSidedSweepEndsAtTheChordOfTheDiscsThatCarryItThere) {
    const Segment s{{Vec3{0.0, 0.42182918853759177, 0.0}, Vec3{0.0, -0.07385464526150964, -0.8408450958958862},
                     Vec3{0.4500372954628167, -0.333345555162964, 0.36054076118902495}, Vec3{0.4500372954628167, -0.3333333333333333, 0.3605402319875155}},
                    {0.5, 0.3413760325295429, 0.5, 0.05}};
    const Ray ray{{0.4604555295632582, 1.6669015094246045, 0.3224533055220828}, {0.0, -0.9990638842680593, 0.0432591626273315}};
    const double tol = 1e-4 * 0.5;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.00001, 2.00645228502}, tol));
    // Open: the entry is end disc 1's face, no surface.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.00645228502}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_exit_side_past_a_pair_of_slope_roots: end 0 tangent
// 8.7e-7; the exit is the rim of disc 2.6448e-4, 2e-6 of u past a root of z', through the chord's
// far end. world_exit_side's halving towards u = 0, across two roots of z' that its ends' signs do
// not show, had taken the near side (an exit 0.15 early).
TEST(DiscNearFannedEnd, TheExitSideIsTheNearestExitsNotOnePastAPairOfSlopeRoots) {
    const Segment s{{Vec3{-3.944021600473783e-05, 0.0, 0.0}, Vec3{-3.944021600473783e-05, -8.698112347847917e-07, 0.0}, Vec3{0.0, 0.0, 0.0},
                     Vec3{-0.3, -0.10975301656432479, 0.02}},
                    {0.15055054697127834, 0.20511140468280759, 0.1795020643787955, 0.23230039885550452}};
    const Ray ray{{-2.450709439099709, -4.0946554067966445e-05, -0.0026154002524664773}, {0.999999999983852, 5.682960444262986e-06, 0.0}};
    const double tol = 1e-4 * 0.23230039885550452;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.10905992544, 2.60124110448}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.60124110448}, tol));  // the entry is end disc 1's face
}

// test_exact.py's REGRESSIONS near_fanned_end_0_parallel_end_sweep_past_the_fold: end 0 tangent
// 6e-9, z' = a u^2 exactly there (P0, P1, P2 on a line along y), the ray exactly parallel to end
// disc 0 and 1.5e-8 off its plane. The discs' crossings fold back at u = 5.2e-5 (the exit); the
// double root's one-sided sweep took its finite end from the model at 1e-4 of u (an exit 186 tol
// late), and now from the world's extent over the model's far part.
TEST(DiscNearFannedEnd, TheDoubleRootsSweepEndsAtTheFoldOfTheDiscsCrossings) {
    const Segment s{{Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.9999999940328264, 0.0}, Vec3{0.0, -0.7886949096667726, 0.0},
                     Vec3{0.8010735156117703, -0.9085300971190771, 0.19841009382145303}},
                    {0.15991817700587066, 0.15991817700587066, 0.15991817700587066, 0.15991817700587066}};
    const Ray ray{{2.331253611888136, 1.0000000145290477, -1.8881887080105424}, {-0.7770845372960453, 0.0, 0.6293962360035141}};
    const double tol = 1e-4 * 0.15991817700587066;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {2.840081814, 2.99598540602}, tol));
    EXPECT_TRUE(disc::any_hit(s, ray));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_split_at_a_slope_root_inside_the_fans_sliver: end
// 1 fanned to 7e-12; the discs' crossings fold at u = 0.9999974 (the exit), leave the chord before
// a root of z' 7.8e-13 of u before the end and come back in past it through end disc 1. A piece
// ending at a seam inside the fan's sliver was split at that root, and its upper part took the
// wedge's first piece as well: the gap of 0.032 between the two intervals was covered.
TEST(DiscFannedEnd, NoSplitAtASlopeRootInsideTheSliverOfADecidedWedge) {
    const Segment s{{Vec3{0.35283704636655355, -0.9033378004979862, 0.0}, Vec3{0.35283704636655355, -0.9033378004979862, 0.23099508673339275},
                     Vec3{0.8125003778792079, -0.6462138025083852, 0.831398804822709}, Vec3{0.8125003778863262, -0.646213802509064, 0.831398804822709}},
                    {0.19602844998932745, 0.5, 0.1777485216413735, 0.05}};
    const Ray ray{{0.8125003778863262, -2.5718195919097435, 0.29057780367287755}, {0.0, 0.9598439147166781, 0.2805345956942966}};
    const double tol = 1e-4 * 0.5;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.86725914288, 1.97438679207, 2.00616554408, 2.04533198145}, tol));
    // Open: the second entry is end disc 1's face, no surface.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {1.86725914288, 1.97438679207, 2.04533198145}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_in_plane_end_sweep_across_two_slope_roots: end 1
// fanned to 2.6e-12, the ray all but in end disc 1's plane, whose chord the solid holds whole. The
// world's z' has one sign at the end and at the in-plane end sweep's far disc but the other
// between (two roots): the sweep, taken as monotone between the two crossings, left a gap of 0.031.
TEST(DiscFannedEnd, TheInPlaneEndSweepSeesTwoSlopeRootsBetweenItsEnds) {
    const Segment s{{Vec3{-0.3856103215303167, -0.25826248532095775, -0.5141445277245403}, Vec3{0.0, 0.5792329047414482, 0.0},
                     Vec3{0.749916740996365, 0.821693013972673, 0.0}, Vec3{0.7499167409938035, 0.821693013972673, 0.0}},
                    {0.18193952899682303, 0.18193952899682303, 0.18193952899682303, 0.18193952899682303}};
    const Ray ray{{0.749916740995488, 0.8216930139869838, -2.0}, {-8.42275479524341e-13, -7.1553808783044996e-12, 1.0}};
    const double tol = 1e-4 * 0.18193952899682303;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {1.81805830836, 2.181939529}, tol));
    EXPECT_TRUE(disc::any_hit(s, ray));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_split_at_a_slope_root_inside_the_sliver_kept_at_a_rim:
// end 0 fanned to 9e-12, a root of z' 1.26e-11 of u after the end, inside the fan's sliver. The
// re-solved stretch's piece that begins at a rim root there keeps its split at the root of z'
// (no wedge joins it at that end): without it the piece covered the gap of 0.31 between the
// discs' fold (1.979358) and end disc 0's crossing (2.286851).
TEST(DiscFannedEnd, ASplitAtASlopeRootInsideTheSliverStaysWhereThePieceEndsAtARim) {
    const Segment s{{Vec3{-0.6803131507140181, -0.5180724888959815, 0.0}, Vec3{-0.6803131507116946, -0.5180724889043798, -2.1200541111159737e-12},
                     Vec3{0.27982400659555373, 0.0, -1.0}, Vec3{-0.24897327492837484, -1.0, 0.41827897753932564}},
                    {0.4627375951230089, 0.36633045702878414, 0.4785081493593591, 0.28407311845790095}};
    const Ray ray{{-1.9296114073625592, 1.189153540161949, -0.8459349496641106}, {0.5300138417768966, -0.7550848697981777, 0.38591730581403555}};
    const double tol = 1e-4 * 0.4785081493593591;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {1.81824870647, 1.97935795201, 2.28685122056, 3.0263996791}, tol));
    // Open: the second interval runs from end disc 0's face to end disc 1's.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {1.81824870647, 1.97935795201}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_loop_exit_side_steps_past_a_slope_root: P0 == P3, end 0
// tangent 2.4e-10, a root of z' at u = 2/3 - 1e-13. world_exit_side's steps out from a rim root
// 2.7e-9 of u past it passed over the discs' outside stretch about the root and took the rim on
// its far side: a gap of 1.5e-6 invented inside the solid. They now stop where z''s sign changes.
TEST(DiscNearFannedEnd, TheExitSidesStepsStopAtARootOfTheSlope) {
    const Segment s{{Vec3{-0.8775328203916399, 0.0, 0.0015231823298942349}, Vec3{-0.8775328201555943, -1.0792855186700277e-10, 0.0015231823298942349},
                     Vec3{-0.6939573004801836, -1e-05, 0.0}, Vec3{-0.8775328203916399, 0.0, 0.0015231823298942349}},
                    {0.21541410152791385, 0.1795476108603714, 0.1448064585114694, 0.37}};
    const Ray ray{{-2.374278899851549, -3.3620585135495373, 0.0015231823298942349}, {0.41582974689050467, 0.9094424784454369, 0.0}};
    const double tol = 1e-4 * 0.37;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.46774973342, 3.93260963296}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_cap_candidate_off_its_disc: end 1 fanned to
// 1.7e-12, the ray 1e-3 rad off parallel to end disc 1, crossing its plane 148 from P3 (r = 0.36).
// A piece reaching the end with N < 0 there only by its noise took that crossing as its exit
// (151.98); a cap end is a candidate only where the world puts the crossing inside the end disc.
TEST(DiscNearFannedEnd, AnEndDiscsCrossingOffItsDiscIsNoCandidate) {
    const Segment s{{Vec3{-1e-05, 0.35223950855799635, 1.0}, Vec3{0.0, -0.00021880688311144467, 0.0}, Vec3{0.0, -0.2975215095413063, -0.600757238869553},
                     Vec3{0.0, -0.2975215095401075, -0.600757238870797}},
                    {0.3625755495997812, 0.3625755495997812, 0.3625755495997812, 0.3625755495997812}};
    const Ray ray{{3.388085818586434, -0.300864361940111, -0.6039835762539899}, {-0.9999990598642433, 0.0009873559743008341, 0.000951524466108384}};
    const double tol = 1e-4 * 0.3625755495997812;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.38899261016, 3.75066485378}, tol));
}

// test_exact.py's REGRESSIONS tapered_cone_tip_the_ray_leaves_through: P1 == P2 == P3, a straight
// cone from a zero-radius tip P0 to r = 0.25 at the stalled end; the ray starts inside and leaves
// through the tip. The tip's world offset is its rounding (-2.5e-33) against a half chord of 0:
// offset_in_disc counts it in (kWorldOffsetFloor), where the exit had been the end ball's chord end.
TEST(DiscTip, ARayLeavingThroughAZeroRadiusTipExitsThere) {
    const Segment s{{Vec3{0.0, 0.125, 0.75}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}}, {0.0, 0.25, 0.25, 0.25}};
    const Ray ray{{0.0, 0.125, 0.0}, {0.0, 0.0, 0.37}};
    const double tol = 1e-4 * 0.25;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, caps), {0.75 / 0.37}, tol));
        const auto h = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, 0.75 / 0.37, tol);
        EXPECT_FALSE(h->entering);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_1_world_rim_between_adjacent_ulps: end 1 tangent
// 1.9e-5, the ray through the centre curve next to the end and parallel to end disc 1 to 1e-20.
// The entry is the chord's start, reached 5.4e-15 of u before the end, where the world's offset
// jumps by 0.02 of the half chord per ulp of u: the world's rim between two points is taken as
// the chord end on its side, not the last inside point's offset (an entry 0.0056 late).
TEST(DiscNearFannedEnd, TheWorldsRimBetweenTwoPointsIsTheChordEndOnItsSide) {
    const Segment s{{Vec3{0.46347163357045607, 0.44063219499488837, 0.0}, Vec3{0.0, -0.9897640012330484, 0.7918932835216941},
                     Vec3{-0.10279073144567033, -0.4489571617942613, 0.0}, Vec3{-0.10278654527945963, -0.4489388779541298, 0.0}},
                    {0.49999999999999994, 0.49999999999999994, 0.49999999999999994, 0.49999999999999994}};
    const Ray ray{{-1.6697682604721884, -0.09017147146836912, -3.1830422348186853}, {0.4394306193293272, -0.1006095873378332, 0.8926244684813177}};
    const double tol = 1e-4 * 0.5;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.06593656931, 4.46609593218}, tol));
}

// test_exact.py's REGRESSIONS degenerate_tip_in_plane_root_of_W_at_the_end: a zero-radius tip P0,
// the ray in end disc 0's plane and 2.8e-17 off P0. The local in-plane rule placed W's root (at
// the end exactly) at u = 3.8e-16, where the disc has grown past the ray, and invented a touch at
// 0.875; the root's placement counts the range's floor with the frame's rounding (frame_w_floor).
TEST(DiscTip, NoTouchAtAZeroRadiusTipTheRayPassesInItsPlane) {
    const Segment s{{Vec3{0.0, 0.0, -0.3125}, Vec3{0.0, 0.0, -0.375}, Vec3{0.0, 0.5, 0.0}, Vec3{0.0, 0.875, 0.0}}, {0.0, 0.25, 0.25, 0.25}};
    const Ray ray{{-0.525, -0.7000000000000001, -0.3125}, {0.6, 0.8, 0.0}};
    const double tol = 1e-4 * 0.25;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {0.882866052698, 1.1610991599}, tol));
        const auto h = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, 0.882866052698, tol);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_0_in_plane_sweep_cut_short: end 0 tangent 4.5e-12,
// the ray 1e-10 rad off its disc's plane and within 1e-6 r of the centre curve there. The discs'
// crossings run from end disc 0's to the rim of disc 1.163e-6 with |W| < |z'| sqrt D and no root
// of W past 1e-7: each short in-plane range adds its stretch sweep (0.44 of the chord was missed).
TEST(DiscNearFannedEnd, AnInPlaneRangeSweepsItsDiscsWithoutARootOfW) {
    const Segment s{{Vec3{0.0, -0.9999999999999999, -0.5618196630754254}, Vec3{0.0, -0.9999999999999999, -0.5618196630709006},
                     Vec3{0.0, 0.7, -0.2935190365971637}, Vec3{0.0, 0.9999999999999999, -0.4}},
                    {0.4463969583885316, 0.4463969583885316, 0.4463969583885316, 0.4463969583885316}};
    const Ray ray{{2.430866724329233, -0.9999999999999999, -0.5618196633194547}, {-1.0, 0.0, 1.0038776849809251e-10}};
    const double tol = 1e-4 * 0.4463969583885316;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.43086627893, 2.87726368272}, tol));
    // Open: the entry is end disc 0's face.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.87726368272}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_planar_end_0_gap_covered: end 0 fanned to 4.7e-12, the
// ray exactly parallel to end disc 0 and 1e-7 r off its plane. The fan's wedge does not decide (e.T
// = 0), and the end's chord rule took ball 0's whole chord over a gap of 0.11: with the ray off the
// plane the one-sided sweep stands for the discs next to the end.
TEST(DiscFannedEnd, AnUndecidedWedgeOffTheEndPlaneTakesTheOneSidedSweep) {
    const Segment s{{Vec3{-6.103515625e-05, -0.3907397232263009, 0.0}, Vec3{-6.103515625e-05, -0.3907397232215899, 0.0},
                     Vec3{0.0, 0.6816121509095461, 0.0}, Vec3{-0.17508260110905183, 0.0, 0.4879233825776723}},
                    {0.2579022452618484, 0.2516475517581835, 0.12685381439656018, 0.1}};
    const Ray ray{{-3.5419500638531236, -0.3907397490165254, 0.0}, {1.0, 0.0, 0.0}};
    const double tol = 1e-4 * 0.2579022452618484;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps),
                                               {3.28400190764, 3.43202587047, 3.54234219876, 3.79979127396}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_sweep_across_root_folds_on_the_far_side: end 1
// tangent 8e-8, the ray along z 2.6e-6 off P3's x. Beyond the root of z' at 1 - 5.5e-8 the
// crossings fold (P and Q all but share that root): the in-plane end sweep's far side takes its
// fold from the world segment, and the entry is the discs' rim, not disc 1 - 2.4e-7's crossing
// (0.0038 late).
TEST(DiscNearFannedEnd, TheSweepAcrossARootOfTheSlopeTakesItsFarSidesFold) {
    const Segment s{{Vec3{0.0, -0.9576904004561992, 0.013802544535536088}, Vec3{-0.24420673819563965, 0.0, 0.0},
                     Vec3{0.48603001933864287, 0.0, 0.0}, Vec3{0.48602993928436633, 0.0, 0.0}},
                    {0.15, 0.23128497951702381, 0.05656608827704333, 0.36456665327043974}};
    const Ray ray{{0.4860274347438971, -0.34463586582887157, -3.358198553389784}, {7.915725468162668e-07, 0.0, 0.9999999999996867}};
    const double tol = 1e-4 * 0.36456665327043974;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.2393082153, 3.47708894688}, tol));
        const auto h = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, 3.2393082153, tol);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_0_cluster_solved_again_on_the_world_stretch: end 0
// tangent 7.1e-13 (P0 == P2). N's cluster at the end is solved again on the world segment's
// stretch: on the restricted cubics, whose derivatives next to the discs that meet the ray are
// ~1e-16 of their coefficients, N was positive where those discs hold the ray (exit 0.012 early).
TEST(DiscNearFannedEnd, AClusterIsSolvedAgainOnTheWorldSegmentsStretch) {
    const Segment s{{Vec3{0.0, -0.3064365236596486, 0.0}, Vec3{-7.116238069319e-13, -0.3064365236603861, 0.0},
                     Vec3{0.0, -0.3064365236596486, 0.0}, Vec3{0.2538620992655003, 0.010983452422377527, -0.00995509924811988}},
                    {0.1960744473000266, 0.1550184050161262, 0.11007783716600762, 0.30747563967225294}};
    const Ray ray{{1.5136204189099853, 0.6090097434736916, -0.9530253480167095}, {-0.7021861221854423, -0.4456275822933309, 0.5552933528411551}};
    const double tol = 1e-4 * 0.30747563967225294;
    // Closed: in through end disc 1's face, out by the rim of disc 1.72e-6. Open: the face is not
    // reported.
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.59581437158, 2.03315345168}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.03315345168}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_gap_placed_by_the_world_stretch: end 0 tangent
// 1.2e-8, the ray all but along -z through P0's neighbourhood. The gap between the two intervals
// is [2.930752, 2.935269]; solved again on the restricted cubics, N's cluster at the end put it at
// [2.935271, 2.945412].
TEST(DiscNearFannedEnd, TheWorldStretchPlacesTheGapNextToTheEnd) {
    const Segment s{{Vec3{0.5018418383546259, -0.16931751398250827, 0.0}, Vec3{0.5018418272660127, -0.16931754034672614, 0.0},
                     Vec3{-1e-05, 0.40272274606871883, 1e-09}, Vec3{-0.8839197563196999, -0.1416432086396815, -0.6997287240848622}},
                    {0.4556850259515918, 0.4556850259515918, 0.4556850259515918, 0.4556850259515918}};
    const Ray ray{{0.5018521899163597, -0.1692929021736849, 3.1660138612516437}, {-3.526612394121765e-06, -8.384851703570558e-06, -0.9999999999586286}};
    const double tol = 1e-4 * 0.4556850259515918;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps),
                                               {2.71032883542, 2.93075210059, 2.93526930432, 3.62189595057}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_loop_end_1_sweep_below_the_resolution_of_u: a loop
// (P0 == P3), end 1 tangent 1.6e-9, the ray through P3 and 1e-16 rad off end disc 1's plane, z' =
// 0 just past the end. The discs within ~1e-24 of u of the end carry the ray's point from P3 out
// to the rim; no double u lies among them, and the exit was P3 (0.11 early) until the end's
// discs took their sweep.
TEST(DiscNearFannedEnd, TheDiscsBetweenTheEndAndItsNeighbourDoubleAreSwept) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{-0.7681156867077799, 0.28055644546965364, -0.08752790521710696},
                     Vec3{7.188108869454957e-10, -1.381998653411663e-09, 1.0832744833175809e-10}, Vec3{0.0, 0.0, 0.0}},
                    {0.17870094376589457, 0.08654984425868589, 0.35098368848297185, 0.10987111992591946}};
    const Ray ray{{-0.49158193788569277, -0.4283907505306699, -2.203328844767251}, {0.2139370341801282, 0.18643615555305795, 0.9588912896198436}};
    const double tol = 1e-4 * 0.35098368848297185;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {2.10596261299, 2.40765906379}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_end_sweep_far_crossing_from_the_world: end 0
// tangent 3e-6, the ray 6e-5 rad off end disc 0's plane, z' = 0 just before the end. In a
// candidate range 6.3e-9 wide the one-sided end sweep took its far disc's crossing from the
// frame's W / z' (0.14 before the end disc's, the wrong way): it is the world segment's now.
TEST(DiscNearFannedEnd, TheEndSweepsFarCrossingIsTheWorldSegments) {
    const Segment s{{Vec3{0.0, -0.18418988221962374, 0.04}, Vec3{0.0, -0.18418685127189666, 0.04}, Vec3{0.0, 0.0, 0.0},
                     Vec3{0.0, 0.2974079427927145, 0.0}},
                    {0.2876002139081886, 0.2876002139081886, 0.2876002139081886, 0.2876002139081886}};
    const Ray ray{{-3.6105809415155248, -0.18442255443210537, 0.12553458776137882}, {0.9999999980173131, 6.297121483596616e-05, 1.0803172449681854e-11}};
    const double tol = 1e-4 * 0.2876002139081886;
    // Closed: in through end disc 0's face. Open: the face is not reported.
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {3.69489794802, 3.88516739678}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.88516739678}, tol));
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 3.69489794802, tol);
}

// test_exact.py's REGRESSIONS near_fanned_end_1_unresolved_cluster_takes_the_end_sweep: end 1
// fanned to 1.2e-12, the ray 6e-14 rad off the fan's planes. N's cluster at the end cannot be
// resolved and drifts too far for one sweep; the end's sweep, cut where its discs stop being the
// end ball, carries the ray's point from end disc 1's face to the rim (a touch at the face before).
TEST(DiscFannedEnd, AnUnresolvedClusterAtTheEndTakesTheEndsSweep) {
    const Segment s{{Vec3{0.0, 0.9051047292438299, -0.5}, Vec3{-0.32435545149917766, 0.0, 0.3297469297228244},
                     Vec3{0.6031315320025826, 6.17712345989462e-14, 3.4497918298915864e-09}, Vec3{0.6031315320027089, 0.0, 3.450980629562602e-09}},
                    {0.4805713435818119, 0.26447673135510236, 0.07291721734724467, 0.4289445470955613}};
    const Ray ray{{0.661869041785486, -1.999999999987746, 3.215150009001206e-09}, {0.0, 1.0, 0.0}};
    const double tol = 1e-4 * 0.4805713435818119;
    // Closed: in through end disc 1's face. Open: the face is not reported.
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.120033, 2.424904}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.424904}, tol));
}

// test_exact.py's REGRESSIONS grazing_common_root_of_slope_and_offset_sides_keep_the_gap: P's and
// Q's roots 1.1e-17 of u apart, the ray all but in disc u0's plane and 1e-5 r inside the rims
// there. The discs' crossings fold back on either side of u0 and leave a gap of 3.7e-9 about P' /
// Q'; the two-sided stretch sweep keeps it, and the chord rule leaves that root to the sweep
// (disc u0's chord had covered the gap).
TEST(DiscNearPlane, AGapBetweenTheFoldsAboutANearCommonRootIsKept) {
    const Segment s{{Vec3{-0.34375, 1.0, -0.4375}, Vec3{0.8, 0.0, 0.22202468093895722}, Vec3{-0.34375, 1.0, -0.4375},
                     Vec3{0.0, -0.0625, 1.0}},
                    {0.26436176718292126, 0.21748231734897844, 0.1366502548189509, 0.16005396060202617}};
    const Ray ray{{1.1940903299609191, 0.4535310963122835, 0.00975333456379852}, {-0.973380212053934, 0.22874999923157657, 0.014296874951973532}};
    const double tol = 1e-4 * 0.26436176718292126;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings c = disc::all_crossings(s, ray, caps);
        EXPECT_TRUE(alternating_crossings_near(c, {0.998645240213, 1.00097011758, 1.0009701213, 1.17355226012}, tol));
        // The gap's two ends in order, the exit first: every solid between the shrunk and the
        // grown one enters within [1.0009701, 1.0009795].
        ASSERT_EQ(c.size(), 4u);
        EXPECT_LE(c[1].t, c[2].t);
        EXPECT_GE(c[2].t, 1.0009701);
        EXPECT_LE(c[2].t, 1.0009795);
    }
}

// test_exact.py's REGRESSIONS near_fanned_end_0_split_parts_take_the_worlds_extremes: end 0
// tangent 3.4e-8, the ray through P0, z' = 0 just after the end. Above the root the discs carry
// the ray's point from the rim of disc 0.135 up to P0, peaking flat where the frame's S is noise:
// the split piece's parts take their extreme crossings from the world segment (the upper part had
// been a touch at its rim).
TEST(DiscNearFannedEnd, TheSplitPiecesPartsTakeTheWorldsExtremes) {
    const Segment s{{Vec3{0.0, -0.3999854614174624, -0.3583338397486918}, Vec3{-2.4703543710831665e-08, -0.39998545978763483, -0.35833381621028015},
                     Vec3{0.0, 0.49918580192885753, 0.00680415611911811}, Vec3{-0.3999854614174624, 0.026389223004471107, 0.38112031870402263}},
                    {0.05, 0.05, 0.05, 0.05}};
    const Ray ray{{1.5350930328726906, 0.852984002053058, 1.165987945189161}, {-0.6140372131490762, -0.5011877853882082, -0.6097287139751412}};
    const double tol = 1e-4 * 0.05;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps),
                                               {2.430841734948522, 2.4999999999999964, 2.5000020547710577, 2.55}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_chord_rule_leaves_a_swept_root_to_the_stretch:
// P0 == P2, end 0 tangent 7.8e-8, the ray all but along -z next to P0, a root of z' at u =
// 1.094e-3. The stretch solved again about the end sweeps both sides of that root; the range's own
// chord rule, its frame root 1.5e-5 of u off, leaves the root to it (disc u0's chord had covered
// the gap [3.672067, 3.720817]).
TEST(DiscNearFannedEnd, TheChordRuleLeavesARootSweptInAStretchToIt) {
    const Segment s{{Vec3{-0.44409783692648375, 0.3652030713594401, 0.0}, Vec3{-0.44409788345426027, 0.3652031337247528, 0.0},
                     Vec3{-0.44409783692648375, 0.3652030713594401, 0.0}, Vec3{-0.5672816743554233, 0.19259372093462823, 0.0}},
                    {0.366866561141914, 0.366866561141914, 0.366866561141914, 0.366866561141914}};
    const Ray ray{{-0.4440976411689841, 0.36520280896827073, 3.720817197158746}, {-5.261142626974835e-08, 7.051976902771213e-08, -0.9999999999999962}};
    const double tol = 1e-4 * 0.366866561141914;
    // Closed: the second interval entered through end disc 0's face, which open caps do not report.
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {3.353950636016846, 3.672067190220319, 3.720817197405788, 4.087683758300674}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.353950636016846, 3.672067190220319, 4.087683758300674}, tol));
}

// test_exact.py's REGRESSIONS fanned_end_1_antiparallel_fan_holds_the_whole_chord: a straight
// segment folding back on itself, end 1 fanned with T antiparallel to P2 - P1, the ray across the
// line to 1e-16 rad just beyond P3's plane. The fan's half turn holds the end ball's whole chord
// (fanned_end_wedge decides it for a ray tilted from both planes by that little), pushed though no
// piece of N reaches the end: the library had reported nothing.
TEST(DiscFannedEnd, AnAntiparallelFanHoldsTheEndBallsWholeChord) {
    const Segment s{{Vec3{0.3421149530626899, -0.9030340504016365, -0.8559083871851096}, Vec3{0.0, 0.0, 0.0},
                     Vec3{0.3421149530629292, -0.9030340504022681, -0.8559083871857084}, Vec3{0.3421149530626899, -0.9030340504016365, -0.8559083871851096}},
                    {0.4590516660908377, 0.4590516660908377, 0.4590516660908377, 0.4590516660908377}};
    const Ray ray{{0.040547106638817776, -2.5787996532687862, 0.7614426353977064}, {0.12849109594907182, 0.707422390821929, -0.6950133806090301}};
    const double tol = 1e-4 * 0.4590516660908377;
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {1.889718844567846, 2.8068881437605326}, tol));
        EXPECT_TRUE(disc::any_hit(s, ray, caps));
    }
}

// test_exact.py's REGRESSIONS near_cusp_exit_early_at_the_ball_of_the_turn: P0 == P3, P2 1.7e-6
// off them, so the curve turns back at u = 1/3 with |p'| ~ 1e-5 |p''|. The ray leaves through
// the rim of disc 0.33333407283817, where the crossing moves 1.7e6 per unit of u; the frame's root
// of N, 4.2e-11 of u past it, had put the exit 1.6 tol early (the world's rim past it is the end).
TEST(DiscNearCusp, ARimRootInsideItsDiscEndsAtTheWorldsRim) {
    const Segment s{{Vec3{-8.57881978928371e-05, 0.0, 0.0}, Vec3{0.0, -0.31328429239752953, -0.027744363310408415},
                     Vec3{-8.57881978928371e-05, -1.7396251728461104e-06, 0.0}, Vec3{-8.57881978928371e-05, 0.0, 0.0}},
                    {0.1864524518234777, 0.25136523802553995, 0.43785815559722857, 0.05}};
    const Ray ray{{-8.57881978928371e-05, -0.0508457034142771, -3.0000000000000284}, {0.0, -5.612339856156896e-13, 1.0}};
    const double tol = 1e-4 * 0.266;  // r(1/3)
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {2.7181427067127221, 3.238677171740474}, tol));
    // The search past the frame's root reaches the world's rim, 4.2e-11 of u away.
    EXPECT_GT(disc::knobs::kRimRefineWidth, 4.2e-11);
}

// test_exact.py's REGRESSIONS near_cusp_gap_between_the_ball_chord_and_the_piece: P0 == P3, P2
// 4.5e-7 off them, the curve turning back at u = 1/3. The solid is one interval, the piece of N
// from the rim 1.3e-12 of u past the turn; the frame's root 5.9e-9 past it took the ball's far
// chord end, and a gap of 6e-8 opened between the turn's one-sided sweep and the piece.
TEST(DiscNearCusp, ARimRootDeepInItsDiscTakesTheWorldsRimNotTheChordEnd) {
    const Segment s{{Vec3{0.0, 0.0, 0.6054417812497723}, Vec3{-0.6, 1e-05, 0.0}, Vec3{0.0, -4.4767942730967226e-07, 0.6054417812497723},
                     Vec3{0.0, 0.0, 0.6054417812497723}},
                    {0.3835220109387916, 0.3835220109387916, 0.3835220109387916, 0.3835220109387916}};
    const Ray ray{{-3.931523595648171, 0.0, 0.6363329241806264}, {0.9946556618779415, 0.0, -0.1032478294888277}};
    const double tol = 1e-4 * 0.3835220109387916;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.3011603714247459, 4.1040909026532312}, tol));
}

// test_exact.py's REGRESSIONS untilted_tip_ray_normal_to_the_plane_outside_the_disc_at_ws_root: a
// zero-radius tip, the curve in the plane x = 52.06 far from the origin, the ray along x 1.7e-14
// from P0. Parallel to every disc, it meets one only at W's root (u = 5.6e-15), 0.2 % of r outside
// it: no hit, where the balls' chords over the frame's cluster of W had a touch at u = 5.9e-15.
TEST(DiscUntilted, ATipsClusterOfWIsDecidedByTheBallAtTheWorldsRoot) {
    const Segment s{{Vec3{52.058222117702634, 14.637787957644854, 177.9120280418168}, Vec3{52.058222117702634, 15.637787957644854, 178.1424967918168},
                     Vec3{52.058222117702634, 14.637787957644854, 177.9120280418168}, Vec3{52.058222117702634, 15.637787957644854, 177.9120280418168}},
                    {0.0, 0.23599549457641897, 0.22684143764408907, 0.23261904874741635}};
    const Ray ray{{50.05822211770264, 14.637787957644871, 177.9120280418168}, {1.0, 0.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
        EXPECT_FALSE(disc::first_hit(s, ray, caps).has_value());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
    }
    // The round solid has its touch there (ball u = 5.9e-15 holds the ray's point).
    EXPECT_FALSE(round::all_crossings(s, ray).empty());
}

// test_exact.py's REGRESSIONS tapered_tip_disc_of_9e_15_crossed_in_its_plane: a tip with r =
// 0.25 u^3, the ray 1e-4 from it in the curve's plane, crossing the centre curve at u = 3.3e-5
// where r = 9e-15. Tilted 1e-9 rad from the discs' planes it meets disc u only within 3e-24 of
// that u, below the doubles' spacing: the curve's crossing of the line is the witness (a touch
// at t = 3 within the tolerance, before the interval from 3.431284).
TEST(DiscTip, ACurveCrossingTheLineInItsPlaneWitnessesADiscBelowTheSpacingOfU) {
    const Segment s{{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 1.0}}, {0.0, 0.0, 0.0, 0.25}};
    const Ray ray{{0.0, 0.0001, -3.0}, {0.0, 0.0, 1.0}};
    const double tol = 1e-4 * 0.25;
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::closed), {3.000000000000028, 3.000000000000046, 3.431284267310882, 4.0}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.000000000000028, 3.000000000000046, 3.431284267310882}, tol));
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const auto h = disc::first_hit(s, ray, caps);
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(h->t, 3.0, tol);
        EXPECT_TRUE(disc::any_hit(s, ray, caps));
    }
    // any_hit over a stretch that ends before the second interval: the touch alone.
    Ray near = ray;
    near.tmax = 3.2;
    EXPECT_TRUE(disc::any_hit(s, near, Caps::closed));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_whole_chord_for_the_half_next_to_p0: end 0 tangent
// 7.5e-6, r' = 0.21, the ray 9e-10 rad off end disc 0's plane through P0 (an in-plane range). The
// discs of u in [0, 1.7e-6] carry its point from P0 to the rim: the end sweep, cut by the radii's
// drift at 2.4e-7, goes on in stretch sweeps (the cluster of W had taken the end ball's whole chord).
TEST(DiscNearFannedEnd, TheInPlaneEndSweepGoesOnPastItsDriftCut) {
    const Segment s{{Vec3{0.3595189543117032, 0.0, 0.40534282561223045}, Vec3{0.3595264714457325, 0.0, 0.405342825687963},
                     Vec3{0.9925895196380021, 0.0, 1e-05}, Vec3{0.9925895196380021, 0.0, 1e-05}},
                    {0.05, 0.12062519089442963, 0.25892357234650504, 0.43503054246014083}};
    const Ray ray{{0.35951895174307574, -2.8573718609251175, 0.4053428256122046}, {8.989475581817596e-10, 1.0, 9.056589258665618e-15}};
    const double tol = 1e-4 * 0.43503054246014083;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.857371883382436, 2.9073722255174976}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {2.9073722255174976}, tol));
    // The chain's seven stretches (the radii's drift of 3.6e-7 to the rim in steps of 5e-8) fit
    // its allowance.
    EXPECT_GE(disc::knobs::kSweepChainSteps * disc::knobs::kStretchSweepDrift * 0.05, 3.6e-7);
    const auto h = disc::first_hit(s, ray, Caps::closed);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 2.857371883382436, tol);
}

// test_exact.py's REGRESSIONS fanned_end_0_parallel_wedge_without_a_sliver: end 0 tangent 1.2e-9
// against |P2 - P1| = 0.032 (fanned by the span, with no sliver), the ray exactly parallel to end
// disc 0's plane 0.12 off it. The parallel ray's wedge took the chord from s_a (an entry 8 tol
// early); without a sliver it does not decide, and the discs' own piece enters at u = 3.6e-5.
TEST(DiscFannedEnd, AWedgeWithoutASliverDecidesNothing) {
    const Segment s{{Vec3{0.0, 0.011490801092769898, 0.0}, Vec3{-1.2096310031503294e-09, 0.011490801092769898, 0.0}, Vec3{0.0, 0.0, 0.03},
                     Vec3{-0.9348558713067345, 0.9467404168412386, -0.829571255167179}},
                    {0.15, 0.43263907790607053, 0.3238330362798945, 0.05591563293518205}};
    const Ray ray{{0.1189252279019214, 2.0115008010927697, 0.0}, {0.0, -1.0, 0.0}};
    const double tol = 1e-4 * 0.43263907790607053;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps),
                                               {1.6857484567903993, 1.8571043523535626, 2.0003585385665406, 2.106319591603314}, tol));
    // REGRESSIONS fanned_end_0_one_signed_wedge_without_a_sliver: tilted 1e-3 rad off end disc 0's
    // plane, e.T and e.a of one sign, the one-signed wedge [s_T, s_a] needs the sliver too.
    const Ray tilted{{0.1189252279019214, 2.0115008010927697, 0.0}, {-1e-3, -1.0, 0.0}};
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, tilted, caps),
                                               {1.6845122176327048, 1.8592216512700115, 2.0003526760647734, 2.1089335503607964}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_fold_of_the_long_piece_short_of_the_end_piece: P0 == P2,
// end 0 tangent 2.2e-7, the ray 1.7e-10 rad off end disc 0's plane. S's roots in the long piece are
// one noise cluster [4.0e-4, 5.5e-3] holding the fold at 1.04e-3; its ends and middle fell 1.6e-9
// short of it, and a gap of 3.4e-10 opened between that piece and the end's. The world's extreme
// crossings over the cluster close it: one interval.
TEST(DiscNearFannedEnd, ACurvesFoldInsideANoiseClusterOfSIsTheWorlds) {
    const Segment s{{Vec3{0.0, -0.16919228824474764, -0.6852015722794045}, Vec3{-2.1807404039757224e-07, -0.16919228597052383, -0.6852015722794045},
                     Vec3{0.0, -0.16919228824474764, -0.6852015722794045}, Vec3{0.0, 0.0, -0.5753366198028446}},
                    {0.3333333333333333, 0.3333333333333333, 0.3333333333333333, 0.3333333333333333}};
    const Ray ray{{0.0, -0.169192288818009, 2.7543665609351944}, {0.0, 1.6666666666666666e-10, -1.0}};
    const double tol = 1e-4 * 0.3333333333333333;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {3.0691466541419286, 3.7729014665479323}, tol));
    // Open caps: the entry is end disc 1's face.
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.7729014665479323}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_1_gap_next_to_the_end_discs_centre: end 1 fanned to
// 3.2e-9, the ray along the fan's axis 2e-13 rad off end disc 1's plane, parallel to disc u0 at
// 4.3e-11 of u before the end. The discs after u0 reach end disc 1's crossing, those before it
// fold back 2.3e-4 past it: a gap. A range whose frame put u0 3.4e-9 of u off the world's took
// both sides for sweeping the chord; measured from the world's root, one side is too short, and
// disc u0's chord is no part of the solid. (Open caps: the exit through end disc 1 is no crossing.)
TEST(DiscNearFannedEnd, TheChordRuleMeasuresTheSidesFromTheWorldsRoot) {
    const Segment s{{Vec3{-0.5220351618004883, 0.357116642787181, 0.0}, Vec3{0.7335001342411904, 0.0, -0.4620614877872383},
                     Vec3{0.0, 0.0, 0.6645237031825246}, Vec3{0.0, 0.0, 0.6645237063809186}},
                    {0.17970010457283347, 0.058891504540964104, 0.11639759986744706, 0.3453274119382427}};
    const Ray ray{{0.0, -3.6503057710794313, 0.6645237063801818}, {0.0, 1.0, 2.0187385456071554e-13}};
    const double tol = 1e-4 * 0.3453274119382427;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed),
                                           {3.304978359170822, 3.6500765443208993, 3.650306102871569, 3.9956331829880205}, tol));
    const Crossings open = disc::all_crossings(s, ray, Caps::open);
    EXPECT_TRUE(crossings_near(open, {3.304978359170822, 3.650306102871569, 3.9956331829880205}, tol));
    EXPECT_TRUE(open.size() == 3 && open[0].entering && open[1].entering && !open[2].entering);
    // REGRESSIONS near_fanned_end_0_chord_of_a_root_off_the_worlds: P0 == P2, end 0 fanned to
    // 1.65e-12, the ray in the plane y = P0.y: disc u0's chord had made the entry 0.31 early.
    const Segment s0{{Vec3{0.0, -0.9999999999999999, 0.0}, Vec3{-1.6540428879409118e-12, -0.9999999999999999, -1.6540428879409118e-12},
                      Vec3{0.0, -0.9999999999999999, 0.0}, Vec3{0.5278195894658748, 0.0, 0.0}},
                     {0.31038150720134267, 0.31038150720134267, 0.31038150720134267, 0.31038150720134267}};
    const Ray ray0{{-2.4630041474707927, -0.9999999999999999, 2.463004147470792}, {0.7071067811865477, 0.0, -0.7071067811865475}};
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s0, ray0, caps), {3.483213869534377, 3.812022839019486}, 1e-4 * 0.31038150720134267));
}

// test_exact.py's REGRESSIONS fan_axis_frame_root_of_z_where_the_worlds_has_none(_halved): end 1
// fanned to 5.3e-10 (4.8e-9 the other way), the ray along the fan's axis 1e-15 rad off end disc
// 1's plane. The world's z' has no root near the end, but the frame's had one, whose one-sided
// chord stood for the solid; the world's coefficients of z' over the root's window, halved where
// the whole does not place them (the second), leave no root there. And world_slope_sign_over on
// its own: z' < 0 over [1 - 3e-8, 1], placed by halving.
TEST(DiscNearFannedEnd, AFrameRootOfZpWhereTheWorldsHasNoneTakesNoChord) {
    const double tol = 1e-4 * 0.3453274119382427;
    for (const auto& [p3z, oz, tilt, entry] :
         {std::tuple{0.6645237037101791, 0.6645237037101835, -1.2254600092008133e-15, 3.623857217010912},
          std::tuple{0.6645236984138948, 0.6645236984138911, 1.0232665301963798e-15, 3.5804317576574034}}) {
        const Segment s{{Vec3{-0.5220351618004883, 0.357116642787181, 0.0}, Vec3{0.7335001342411904, 0.0, -0.4620614877872383},
                         Vec3{0.0, 0.0, 0.6645237031825246}, Vec3{0.0, 0.0, p3z}},
                        {0.17970010457283347, 0.058891504540964104, 0.11639759986744706, 0.3453274119382427}};
        const Ray ray{{0.0, -3.65, oz}, {0.0, 1.0, tilt}};
        // The entry is through end disc 1's face: open caps report only the exit.
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {entry, 3.98755216}, tol));
        EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.98755216}, tol));
        LocalSegment l;
        RayFrame f = make_frame(ray);
        to_local(s, ray, f, l);
        EXPECT_EQ(disc::detail::world_slope_sign_over(l, 1.0 - 3e-8, 1.0), -1);
        if (tilt > 0.0) {
            EXPECT_EQ(disc::detail::world_slope_sign(l, 1.0 - 3e-8, 1.0), 0);  // the whole window's hull straddles 0
        }
    }
}

// test_exact.py's REGRESSIONS fan_axis_cluster_witness_where_z_is_placed_not_resolved: end 1 of
// tangent 2e-8, the ray 1.2e-15 rad off its disc's plane. A cluster of N at the end, which no piece
// covers, witnessed a point 5e-3 before the solid from the frame's W / z'; the world's offset,
// placed by double-double, puts it at the entry. One interval, no touch before it.
TEST(DiscNearFannedEnd, AClusterWitnessTakesTheWorldsOffsetWherePlaced) {
    const Segment s{{Vec3{-0.5220351618004883, 0.357116642787181, 0.0}, Vec3{0.7335001342411904, 0.0, -0.4620614877872383},
                     Vec3{0.0, 0.0, 0.6645237031825246}, Vec3{0.0, 0.0, 0.6645236827891994}},
                    {0.17970010457283347, 0.058891504540964104, 0.11639759986744706, 0.3453274119382427}};
    const Ray ray{{-0.00013567145987961255, -3.65, 0.6645236827891949}, {0.0, 1.0, 1.2313856187090726e-15}};
    const double tol = 1e-4 * 0.3453274119382427;
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {3.6064186807348384, 3.995327385287092}, tol));
    EXPECT_TRUE(crossings_near(disc::all_crossings(s, ray, Caps::open), {3.995327385287092}, tol));  // the entry is end disc 1's face
}

// test_exact.py's REGRESSIONS fan_axis_in_plane_of_a_fan_disc_entry_late(_2): end 1 fanned to
// 2e-10 (1e-10), the ray in the plane x = P3.x of one of the fan's discs. The discs carry the
// crossing down to a fold at 1 - 1.7e-10 (1 - 9.3e-11), which only the world's crossing extent
// over the sliver finds (its halving going on where Q's sign is not placed on a piece).
TEST(DiscNearFannedEnd, ARayInAFanDiscsPlaneTakesTheWorldsFoldOverTheSliver) {
    const Segment s{{Vec3{-0.14813300505624488, -0.5542168550585856, -0.9127678975553941}, Vec3{1.1074022909854337, -0.9113334978457667, -1.3748293853426325},
                     Vec3{0.3739021567442434, -0.9113334978457667, -0.2482441943728695}, Vec3{0.3739021567442434, -0.9113334978457667, -0.24824419456910152}},
                    {0.17970010457283347, 0.058891504540964104, 0.11639759986744706, 0.3453274119382427}};
    const Ray ray{{0.3739021567442434, -4.561333497845767, -0.24824419460800473}, {0.0, 1.0, 1.0385897740137593e-11}};
    const double tol = 1e-4 * 0.3453274119382427;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {3.6278112506363684, 3.9875521653285295}, tol));
    const Segment s2{{Vec3{-0.5220351618004883, 0.357116642787181, 0.0}, Vec3{0.7335001342411904, 0.0, -0.4620614877872383},
                      Vec3{0.0, 0.0, 0.6645237031825246}, Vec3{0.0, 0.0, 0.6645237030779848}},
                     {0.17970010457283347, 0.058891504540964104, 0.11639759986744706, 0.3453274119382427}};
    const Ray ray2{{0.0, -3.65, 0.6645237030754854}, {0.0, 1.0, 6.692833354492923e-13}};
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s2, ray2, caps), {3.6480323477515242, 3.9875521653573391}, tol));
}

// test_exact.py's REGRESSIONS near_fanned_end_0_ray_through_p0_normal_to_the_plane_too_wide: P0 ==
// P2, end 0 fanned to 9e-12, the ray through P0 normal to the segment's plane. The world's W is 0
// at the end (the ray lies in end disc 0's plane): W's roots confined next to the end, the end
// ball's chord is the solid's; the balls' chords over the part (to u = 1.2e-3) were 15 tol wider.
// And through_fanned_end_0_two_roots_of_w_next_to_the_end: fanned to 3.6e-8, the ray from P0, W's
// two roots at u = 2.7e-4 and 4.4e-4 hold discs 6 tol wider than the end's (one piece of the walk
// back to the end holds both, and is halved).
TEST(DiscNearFannedEnd, AnUntiltedPartTakesTheEndAsWsRootWhereWVanishesThere) {
    const Segment s{{Vec3{0.5198334646136353, 0.0, 0.0}, Vec3{0.519833464681461, -9.25795763955628e-12, 0.0},
                     Vec3{0.5198334646136353, 0.0, 0.0}, Vec3{-0.4686290102462779, -0.601812742542203, 0.0}},
                    {0.05, 0.17273930039269358, 0.27409432058713495, 0.09596141803667463}};
    const Ray ray{{0.5198334646136353, 0.0, -2.0}, {0.0, 0.0, 1.0}};
    const double tol = 1e-4 * 0.27409432058713495;
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, caps), {1.95, 2.05}, tol));
    const Segment s2{{Vec3{-0.4648363705589389, 0.8784396628659144, 0.0}, Vec3{-0.4648363512315376, 0.87843963238086, 0.0},
                      Vec3{-0.4648363705589389, 0.8784396628659144, 0.0}, Vec3{-0.5893729173655764, 1.4216398100473522, 0.0}},
                     {0.10646326975468354, 0.21073800709572543, 0.03643508328850937, 0.05641282312434854}};
    const Ray ray2{{-0.4648363705589389, 0.8784396628659144, 0.0}, {0.0, 0.0, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings c = disc::all_crossings(s2, ray2, caps);  // from inside: the exit alone
        EXPECT_TRUE(crossings_near(c, {0.10659222554420415}, 1e-4 * 0.21073800709572543));
        if (c.size() == 1) {
            EXPECT_FALSE(c[0].entering);
        }
    }
}

// test_exact.py's REGRESSIONS through_fanned_end_0_pair_of_roots_of_w_one_sign_at_the_ends: P0 ==
// P2, end 0 fanned to 5.5e-7, the ray 1.4e-15 off P0 normal to the plane. W has one sign at both
// ends of the part next to the end and a pair of roots inside; the disc at u = 7.5e-4 is the
// solid's, 6 tol inside end ball 0's chord.
TEST(DiscNearFannedEnd, AnUntiltedPartWithOneSignOfWAtItsEndsIsHalvedForRootsInPairs) {
    const Segment s{{Vec3{0.8045816636510172, -0.2816761457931656, 0.0}, Vec3{0.804581294999449, -0.2816757324864315, 0.0},
                     Vec3{0.8045816636510172, -0.2816761457931656, 0.0}, Vec3{1.5753506407759676, -0.915527636987865, 0.0}},
                    {0.18749589609335734, 0.129492037829835, 0.2225554585618066, 0.0635857782511229}};
    const Ray ray{{0.8045816636510186, -0.28167614579316563, 0.0}, {0.0, 0.0, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings c = disc::all_crossings(s, ray, caps);  // from inside: the exit alone
        EXPECT_TRUE(crossings_near(c, {0.1873651326640138}, 1e-4 * 0.2225554585618066));
        if (c.size() == 1) {
            EXPECT_FALSE(c[0].entering);
        }
    }
}

// test_exact.py's REGRESSIONS through_fanned_end_1_ray_next_to_p3_invented_exit: end 1 fanned to
// 3.1e-9, the ray along the plane's normal 9e-16 off P3, from inside end ball 1. W (-7.7e-24 at the
// end) keeps its sign next to the end, which only its power basis about the end resolves: no disc
// meets the line, and the disc solid is empty (end ball 1's chord was reported).
TEST(DiscNearFannedEnd, WsPowerBasisAboutAnEndClearsItWhereItsBernsteinCoefficientsCannot) {
    const Segment s{{Vec3{1.017984415197573, 0.37634812981286103, 0.0}, Vec3{0.3648227892182645, -0.1612001138116132, 0.0},
                     Vec3{0.31552146029937034, -0.14355950417870866, 0.0}, Vec3{0.31552146007702886, -0.14355950722103739, 0.0}},
                    {0.19393137873359853, 0.16986298760112958, 0.03035988488602652, 0.2573597624491166}};
    const Ray ray{{0.31552146007702914, -0.14355950722103825, -0.01}, {0.0, 0.0, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        EXPECT_TRUE(disc::all_crossings(s, ray, caps).empty());
        EXPECT_FALSE(disc::any_hit(s, ray, caps));
    }
    // The test alone: W's sign at end 1 is placed (negative) and holds over 1e-8 of u there.
    EXPECT_TRUE(disc::detail::world_w_clear_next_to_end(s, ray, 1, 1e-8, -1));
    EXPECT_FALSE(disc::detail::world_w_clear_next_to_end(s, ray, 1, 1e-8, 1));
}

// test_exact.py's REGRESSIONS through_fanned_end_0_three_roots_of_w_in_a_part (end 0 fanned to
// 8.5e-8, the ray normal to the plane 2e-12 off P0: three roots of W in the part next to the end,
// so the one a halving places is not confined, and the part is halved), _1_three_roots_of_w_walked_
// to_the_end (the walk towards end 1 halves a dozen times; the inner halves it leaves get halvings
// of their own), _0_ray_from_before_the_plane_two_roots_of_w and _1_root_of_w_next_to_the_end_
// inner_halves_cleared (inner halves next to end 1 cleared by W's power basis about the end).
TEST(DiscNearFannedEnd, AnUntiltedPartIsHalvedUntilEachRootOfWIsConfined) {
    // One crossing: from inside, the exit; two: in, then out.
    auto check = [](const Segment& s, const Ray& ray, std::initializer_list<double> want) {
        const double tol = 1e-4 * std::max({s.r[0], s.r[1], s.r[2], s.r[3]});
        for (const Caps caps : {Caps::closed, Caps::open}) {
            const Crossings x = disc::all_crossings(s, ray, caps);
            EXPECT_TRUE(crossings_near(x, want, tol));
            if (static_cast<std::size_t>(x.size()) == want.size()) {
                EXPECT_EQ(x[0].entering, want.size() == 2);
            }
        }
    };
    check({{Vec3{-0.6897394561243104, 0.028932675390492824, 0.0}, Vec3{-0.6897394138176872, 0.02893260219270608, 0.0},
            Vec3{-0.6897394561243104, 0.028932675390492824, 0.0}, Vec3{-1.0668139065254072, 1.0581119080883414, 0.0}},
           {0.13206955804005072, 0.2677220054951145, 0.08139778608798355, 0.07802067230491339}},
          {{-0.6897394561238466, 0.028932675388593763, 0.0}, {0.0, 0.0, 1.0}}, {0.13226034476588164});
    check({{Vec3{0.184187703001313, -0.19747125076363203, 0.0}, Vec3{0.02398120397252316, 0.520371793724187, 0.0},
            Vec3{0.023981203920253696, 0.5203717938554304, 0.0}, Vec3{0.02398120397327186, 0.5203717937246761, 0.0}},
           {0.07677445652701942, 0.06534541311558988, 0.2681966087610402, 0.11594392140975014}},
          {{0.023981203973271838, 0.5203717937246761, -0.01}, {0.0, 0.0, 1.0}}, {0.12595472320114914});
    check({{Vec3{0.8475696905432577, -0.8676749538290927, 0.0}, Vec3{0.8475696905468394, -0.8676749538411868, 0.0},
            Vec3{0.8475696905432577, -0.8676749538290927, 0.0}, Vec3{1.4462388149254872, -0.327431534085563, 0.0}},
           {0.05864727001584837, 0.09238108306914568, 0.21311961258935846, 0.05586688403476126}},
          {{0.8475696905432587, -0.8676749538290912, -2.0}, {0.0, 0.0, 1.0}}, {1.9413513946422887, 2.0586486053577113});
    const Segment s{{Vec3{-0.8983952409363366, 0.7852186508447525, 0.0}, Vec3{0.1006064250211911, 0.18155119042093215, 0.0},
                     Vec3{0.10060642502142442, 0.18155119042103904, 0.0}, Vec3{0.1006064250211911, 0.18155119042093215, 0.0}},
                    {0.1609898719549218, 0.21466785416851797, 0.221953777163623, 0.13252490247604387}};
    const Ray ray{{0.1006064250211929, 0.1815511904209326, 0.0}, {0.0, 0.0, 1.0}};
    check(s, ray, {0.13252505086156097});
    // The test alone, over [e0, e1] away from the end: W's root next to end 1 of the last case lies
    // 5.5e-7 from it (the reference's), so W keeps one sign on each side and not across it.
    const disc::detail::WAboutEnd w = disc::detail::world_w_about_end(s, ray, 1);
    const int near = w.clear(0.0, 4e-7, 1) ? 1 : (w.clear(0.0, 4e-7, -1) ? -1 : 0);
    EXPECT_NE(near, 0);
    EXPECT_TRUE(w.clear(7e-7, 1e-5, -near));
    EXPECT_FALSE(w.clear(7e-7, 1e-5, near));
    EXPECT_FALSE(w.clear(4e-7, 7e-7, 1));
    EXPECT_FALSE(w.clear(4e-7, 7e-7, -1));
}

// test_exact.py's REGRESSIONS through_fanned_end_0_nearly_untilted_ray_missed and _1_nearly_
// untilted_ray_from_the_plane_missed (the ray 2.7e-17 and 3.9e-18 rad off normal to a planar
// segment: it crosses its discs' planes far from them but next to W's roots, whose chords are the
// solid's, once W is cleared by the margin the tilt allows), _1_nearly_untilted_ray_from_p3_one_
// side (from P3 itself in the plane: the solid ends at the origin, no exit at r3) and _1_ray_
// through_p3_roots_of_w_farther_in (untilted, W's roots at end 1 and farther in: the part halved).
TEST(DiscNearFannedEnd, ANearlyUntiltedRayMeetsTheChordsAtWsRoots) {
    auto exits = [](const Segment& s, const Ray& ray, std::initializer_list<double> want) {
        const double tol = 1e-4 * std::max({s.r[0], s.r[1], s.r[2], s.r[3]});
        for (const Caps caps : {Caps::closed, Caps::open}) {
            const Crossings x = disc::all_crossings(s, ray, caps);
            // past the tolerance about the origin (the last case's solid ends there)
            Crossings past;
            for (const Hit& h : x)
                if (h.t > tol) past.push_back(h);
            EXPECT_TRUE(crossings_near(past, want, tol));
            for (const Hit& h : past) EXPECT_FALSE(h.entering);
        }
    };
    exits({{Vec3{-0.2927762563899008, 0.964186236536396, 0.0}, Vec3{-0.29277625638956156, 0.9641862365093349, 0.0},
            Vec3{-0.29277625638982113, 0.9641862365343938, 0.0}, Vec3{0.04969923695165146, -0.5461704167494819, 0.0}},
           {0.13768190076657633, 0.0966030465675536, 0.0439055096013708, 0.04132756027168357}},
          {{-0.2927762563904406, 0.9641862365357835, -0.01}, {1.8455337106233177e-17, 1.9804950628846047e-17, 1.0}}, {0.1476736004549653});
    exits({{Vec3{-1.1305799147399844, 0.2504055751411895, 0.0}, Vec3{-0.0526559738632324, 0.53582140235703, 0.0},
            Vec3{-0.05265597385966171, 0.5358214023497928, 0.0}, Vec3{-0.0526559738632324, 0.53582140235703, 0.0}},
           {0.08362089816657024, 0.1970385443439358, 0.16216136626217154, 0.034184512432350773}},
          {{-0.05265597386363406, 0.5358214023561598, 0.0}, {-3.936567119009843e-18, -3.0903252586298e-19, 1.0}}, {0.034215948052944166});
    exits({{Vec3{0.5265473747253698, 0.3723855290919714, 0.0}, Vec3{0.6280468096680207, -0.43272382457794806, 0.0},
            Vec3{0.7247125314087446, -0.41412019499542696, 0.0}, Vec3{0.7247125314108958, -0.41412019500424857, 0.0}},
           {0.05699078227551122, 0.16140926811456285, 0.048068426194167964, 0.155139236861973}},
          {{0.7247125314108958, -0.41412019500424857, 0.0}, {4.931774968607472e-18, -4.754457164460954e-18, 1.0}}, {});
    exits({{Vec3{0.2672411396388668, -1.1330090828338142, 0.0}, Vec3{0.10339994730576607, 0.5383434037362658, 0.0},
            Vec3{0.1033993716473561, 0.5383447001947481, 0.0}, Vec3{0.10339994730576607, 0.5383434037362658, 0.0}},
           {0.1096258882748435, 0.03646524614517302, 0.16142474537627252, 0.10009678408946364}},
          {{0.10339994730576607, 0.5383434037362658, 0.0}, {0.0, 0.0, 1.0}}, {0.10037173678344674});
    // _1_end_chain_then_roots_of_w_farther_in: the end chain leaves the chord next to end 1, W's
    // roots farther in the part carry the ray back through their discs.
    exits({{Vec3{0.2789929073669887, 0.9824415733228036, 0.0}, Vec3{-0.6477161840928511, -0.08009266601258203, 0.0},
            Vec3{-0.6477161864283266, -0.08009267201473545, 0.0}, Vec3{-0.6477161840928511, -0.08009266601258203, 0.0}},
           {0.05731963466141175, 0.09343882087646552, 0.06962648505073804, 0.07766784300465752}},
          {{-0.6477161840928511, -0.08009266601258203, -0.01}, {-1.1348326696708736e-17, 2.0280348109104997e-17, 1.0}},
          {0.08766609768383181});
}

// test_exact.py's REGRESSIONS through_fanned_end_1_end_chain_stopped_by_the_drifts_direction,
// _0_end_chain_past_64_stretches and _0_end_chain_runs_the_range: rays 8e-13..2e-12 rad off normal
// to a planar segment through a fanned end's centre, whose discs next to the end sweep one side of
// the end ball's chord; the in-plane end chain of stretch sweeps carries the sweep to the rim (or
// through the range), where the end ball's whole chord stood before.
TEST(DiscNearFannedEnd, TheEndChainSweepsOneSideOfTheEndBallsChord) {
    auto past = [](const Crossings& x, double tol) {
        Crossings out;
        for (const Hit& h : x)
            if (h.t > tol) out.push_back(h);
        return out;
    };
    {  // from P3 itself, in the plane: nothing past the origin
        const Segment s{{Vec3{1.7874472526842486, -0.24391416123065815, 0.0}, Vec3{0.7321526552181339, -0.19493816607492387, 0.0},
                         Vec3{0.7321526553111054, -0.19493816605972614, 0.0}, Vec3{0.7321526552181339, -0.19493816607492387, 0.0}},
                        {0.05721436212539355, 0.062212862525286856, 0.23646640324017104, 0.2218063037423192}};
        const Ray ray{{0.7321526552181339, -0.19493816607492387, 0.0}, {-5.216751757019829e-13, -2.1338839008450733e-12, 1.0}};
        const double tol = 1e-4 * 0.23646640324017104;
        for (const Caps caps : {Caps::closed, Caps::open}) EXPECT_TRUE(past(disc::all_crossings(s, ray, caps), tol).empty());
    }
    {  // from P0 itself, in the plane: nothing past the origin
        const Segment s{{Vec3{0.826709723062091, 0.6040731559945676, 0.0}, Vec3{0.8267097230620838, 0.604073155994474, 0.0},
                         Vec3{0.826709723062091, 0.6040731559945676, 0.0}, Vec3{0.675266074890799, 0.6262947131890471, 0.0}},
                        {0.05317298337295013, 0.04619815047311462, 0.11070750751424764, 0.03281762104321564}};
        const Ray ray{{0.826709723062091, 0.6040731559945676, 0.0}, {5.41883841603518e-13, 7.814430538854051e-13, 1.0}};
        const double tol = 1e-4 * 0.11070750751424764;
        for (const Caps caps : {Caps::closed, Caps::open}) EXPECT_TRUE(past(disc::all_crossings(s, ray, caps), tol).empty());
    }
    {  // from 2 before the plane: in at end disc 0 (a cap), out at the rim 6e-5 of u on
        const Segment s{{Vec3{0.8003380279188383, 0.7872628530001817, 0.0}, Vec3{0.8003380278770809, 0.7872628529970258, 0.0},
                         Vec3{0.8003380279186909, 0.7872628529993266, 0.0}, Vec3{0.2526021531052989, 1.014237616341635, 0.0}},
                        {0.2785102742550411, 0.155994724295007, 0.21883494973835985, 0.2083643221947193}};
        const Ray ray{{0.8003380279191866, 0.7872628529985316, -2.0}, {-1.7413191507326233e-13, 8.250507793943487e-13, 1.0}};
        const double tol = 1e-4 * 0.2785102742550411;
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {2.0001019911468227, 2.2784884399851495}, tol));
        const Crossings open = disc::all_crossings(s, ray, Caps::open);  // the cap's entry is not reported
        EXPECT_TRUE(crossings_near(open, {2.2784884399851495}, tol));
    }
}

// test_exact.py's REGRESSIONS through_fanned_end_0_root_of_w_where_the_quintic_outweighs (untilted:
// W's root next to end 0 at u = 1.6e-6, where its quintic overtakes its quadratic; W's power basis
// about the end clears the pieces beyond only counting the terms of W's own sign) and _0_nearly_
// untilted_ray_through_p0_missed (the ray 1e-17 rad off normal, through P0 from 2 before).
TEST(DiscNearFannedEnd, WsPowerBasisCountsTheTermsOfItsOwnSign) {
    const Segment s{{Vec3{-0.8020859467066839, 0.025960329599808096, 0.0}, Vec3{-0.8020859467067407, 0.02596032959989832, 0.0},
                     Vec3{-0.8020859467061395, 0.025960329601554314, 0.0}, Vec3{-1.9190905492889367, 0.7322507122243186, 0.0}},
                    {0.10412731751524641, 0.20853399973531378, 0.2505099589604425, 0.03975064713679987}};
    const Ray ray{{-0.8020859467066839, 0.025960329599808107, -0.01}, {0.0, 0.0, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open}) {
        const Crossings c = disc::all_crossings(s, ray, caps);  // from inside: the exit alone
        EXPECT_TRUE(crossings_near(c, {0.11412781269136087}, 1e-4 * 0.2505099589604425));
        if (c.size() == 1) {
            EXPECT_FALSE(c[0].entering);
        }
    }
    // The test alone: one sign short of the root (u = 1.58e-6), the other beyond it, neither across.
    const disc::detail::WAboutEnd w = disc::detail::world_w_about_end(s, ray, 0);
    const int near = w.clear(0.0, 1.5e-6, 1) ? 1 : (w.clear(0.0, 1.5e-6, -1) ? -1 : 0);
    EXPECT_NE(near, 0);
    EXPECT_TRUE(w.clear(1.7e-6, 3.2e-6, -near));
    EXPECT_FALSE(w.clear(1.5e-6, 1.7e-6, 1));
    EXPECT_FALSE(w.clear(1.5e-6, 1.7e-6, -1));

    const Segment s2{{Vec3{0.2726222501131432, 0.4551966681099826, 0.0}, Vec3{0.27262225011298047, 0.4551966681101032, 0.0},
                      Vec3{0.2726222501130252, 0.45519666811174553, 0.0}, Vec3{-0.16685225484970206, -0.06903771740750542, 0.0}},
                     {0.20503304453499632, 0.04630395900649372, 0.03552441549521462, 0.055997967167932795}};
    const Ray ray2{{0.2726222501131432, 0.4551966681099826, -2.0}, {-1.0049659359876279e-17, -2.0926385426595386e-18, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s2, ray2, caps), {1.7949682804267832, 2.2050316263698515},
                                               1e-4 * 0.20503304453499632));
}

// test_exact.py's REGRESSIONS through_fanned_end_0_in_plane_ranges_swept_stretch_by_stretch and
// _1_in_plane_range_entry_missed: rays 1.5e-12..1.9e-12 rad off normal to a planar segment next to
// a fanned end, whose ranges the frame sees as in-plane while the world tilts their discs from the
// ray: the ranges are swept stretch by stretch (add_stretch_chain).
TEST(DiscNearFannedEnd, AnInPlaneRangeTheWorldTiltsIsSweptStretchByStretch) {
    const Segment s{{Vec3{0.02251089674226825, 0.008209005982792839, 0.0}, Vec3{0.022510896743044958, 0.008209005982450236, 0.0},
                     Vec3{0.02251089674226825, 0.008209005982792839, 0.0}, Vec3{-0.16603897275371773, 1.1973061945343244, 0.0}},
                    {0.12614610629470197, 0.16104653404871383, 0.11302633284671991, 0.048660681961625644}};
    const Ray ray{{0.02251089674040616, 0.008209005980408688, -2.0}, {9.310524308870369e-13, 1.192074192621773e-12, 1.0}};
    EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s, ray, Caps::closed), {1.9999622303706184, 2.126151094408658},
                                           1e-4 * 0.16104653404871383));
    const Segment s2{{Vec3{-0.5236093094901649, 0.93136401453503, 0.0}, Vec3{0.4384442416409069, 0.28073645645899337, 0.0},
                      Vec3{0.4384442416410471, 0.2807364564595584, 0.0}, Vec3{0.4384442416409069, 0.28073645645899337, 0.0}},
                     {0.12458885012372765, 0.1469203868453731, 0.10055748779650768, 0.08305772479326569}};
    const Ray ray2{{0.4384442416404199, 0.2807364564580598, 0.0}, {-1.6466565757931356e-12, 9.447460750281186e-13, 1.0}};
    for (const Caps caps : {Caps::closed, Caps::open})
        EXPECT_TRUE(alternating_crossings_near(disc::all_crossings(s2, ray2, caps), {0.06604588864593157, 0.08305939134499402},
                                               1e-4 * 0.1469203868453731));
}
