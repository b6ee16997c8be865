// The disc solid: the union of the normal-plane discs (x - p(u)).p'(u) = 0, |x - p(u)| <= r(u),
// closed at the strand ends by flat discs or left open (SOLIDS.md). Its surface is the one that
// Embree's round curves render and that the slides' sampling method probes.
//
// In the ray frame (ray = z axis) write W = x x' + y y'. The ray meets the plane of disc u at
// s(u) = z + W / z' and is inside the disc iff N(u) = W^2 - z'^2 D <= 0 (D = r^2 - x^2 - y^2;
// this is SOLIDS.md's N with P = W + z z', Q = z', free of the large z). On each piece of
// {N <= 0} the t-interval is [min s, max s]; s' = 0 where S = z'^3 + W' z' - W z'' = 0 (degree 6).
// Where z' and W vanish together the ray lies in the normal plane of u and meets that disc in the
// chord [z - sqrt D, z + sqrt D].
#pragma once

#include <cfloat>
#include <cmath>
#include <limits>
#include <optional>

#include "hairline/bernstein.hpp"
#include "hairline/intervals.hpp"
#include "hairline/predicates.hpp"
#include "hairline/ray_frame.hpp"
#include "hairline/round.hpp"
#include "hairline/segment.hpp"

namespace hairline::disc {

namespace knobs {
// A near-double root of N narrower than this (in u) is accepted as a touching point; the t error
// is |s'| * width, as for the round solid's D (see round.hpp).
inline constexpr double kPieceClusterWidth = 0x1p-40;
// Roots of S place stationary points of s(u): an error w in u costs O(w^2) in t.
inline constexpr double kExtremumClusterWidth = 0x1p-24;
// Clip the u-range by the disc planes (range_intervals) when the ray's slope along the hair,
// |z'|, is below this fraction of the hair's sideways |x'|, |y'|: about 14 degrees from the
// normal planes. Steeper rays gain nothing from it (their pieces are as wide as the ball's).
inline constexpr double kPlaneClipSlope = 0.25;
// A root of N whose world offset lies within this fraction of its half chord of the rim is a rim
// point (range_intervals_clipped's world rule: no search for where the crossing leaves the discs):
// its chord end is then within 1e-6 sq of the point, far inside the 1e-4 r tolerance. The noise
// roots that need the search have had their points 1.2e-2 and 0.13 of sq inside the rim.
inline constexpr double kRimPointPrecision = 1e-6;
// A root of N whose point both the frame's W / z' and the world's offset put inside its disc (by
// more than kRimPointPrecision) is the frame's rounding of the rim: the world's rim is looked for
// within this much of u past it. The frame's roots next to a near-cusp were 4.2e-11 of u off; the
// window is wide enough for far worse and narrow enough that the search stays within the piece.
inline constexpr double kRimRefineWidth = 0x1p-26;
// A ray parallel to a normal plane (z' = 0 at u0) and this close to it, relative to r(u0), is taken
// to lie in it: the discs next to u0 sweep the chord to within far less than the 1e-4 r tolerance,
// while N there is too small to resolve those narrow pieces from rounding.
inline constexpr double kChordPlaneOffset = 1e-7;
// The chord rule's discs on both sides of u0 must sweep the chord but for a gap of at most this
// fraction of r(u0) (a hundredth of the 1e-4 r tolerance): see the rule for the width it asks.
inline constexpr double kChordSweepGap = 1e-6;
// An end tangent (P1 - P0 or P3 - P2) shorter than this fraction of the segment's other spans is
// taken for a fanned end, whose disc's own plane (oriented by a few ulps) decides nothing.
inline constexpr double kFannedEndTangent = 1e-9;
// A fanned end's discs turn from the end disc's plane to within 1e-3 rad of the plane normal to
// a = P2 - P1 within this many |T| / |a| of u (the tangent there is ~ T + 2 u a): the fan's sliver,
// where its wedge (fanned_end_wedge) stands for the discs. Their centres move by ~|a| u^2 there,
// 1e6 |T|^2 / |a| <= 1e-12 of the segment: far inside the 1e-4 r tolerance.
inline constexpr double kFanSliver = 1e3;
// ... and the wedge's picture, the fan's last discs in the plane normal to a, holds only for a ray
// clearly off parallel to that plane: at least this angle (rad) from it, ten times the 1e-3 rad
// the fan's last normals keep from a (a ray 1.7e-10 rad from it met those discs nowhere near
// where it crosses the plane, and the wedge covered a gap of 4e-4 r). Nearer, no wedge decides.
inline constexpr double kFanPlaneAngle = 10.0 / kFanSliver;
// A near-cusp: where |p'(u0)| <= this times |p''(u0)| (in u), the curve turns back within a sliver
// of u: p' ~ p'(u0) + p''(u0) (u - u0) reverses over |u - u0| ~ this, so over w = sqrt(this)
// (2^-18) either side the discs turn through a half-turn but for 2 * 2^-18 rad, while their
// centres move by |p''| w^2 / 2 and their radii by |r'| w (< 1.2e-5 of the largest radius): they
// sweep ball u0 to far within the 1e-4 r tolerance, as the tangent-less disc of an exact cusp is
// that ball. (A curve folded back on itself within 1e-12 of u: N cannot see the fan's pieces.)
inline constexpr double kNearCuspRatio = 0x1p-36;
// ... or, where |p'| <= kNearCuspMaxRatio |p''| only, wherever the sweep of the discs about u0 is
// bounded (near_cusp: the angle by which the discs fall short of a half-turn, the motion of their
// centres and radii) to within kNearCuspError r(u0) of ball u0's chord: 2.5 times below the 1e-4 r
// within which a crossing is judged (the bound is an upper one; the first case needed 3.3e-5). (A
// segment folded back along a line with |p'| / |p''| ~ 7e-9 at the turn: its discs turn within
// ~1e-8 of u, and N's pieces left out 0.0077 of the ball's chord.)
// kNearCuspMaxRatio only keeps the bound from being computed where it cannot hold: at 1e-3 the
// turn alone spans ~1e-3 of u, over which the centres move by |p''| 1e-6 / 2.
inline constexpr double kNearCuspMaxRatio = 1e-3;
inline constexpr double kNearCuspError = 4e-5;
// The first-order model of a one-sided sweep (detail::add_sweep) is used over at most this much of
// u on its side: W and z' stay linear there to about this relative error.
inline constexpr double kSweepModelWidth = 1e-4;
// ... and is taken, whatever kChordPlaneOffset says, where |W0| is below this many square roots of
// N's noise floor: N next to t0 is about W0^2 there, within its own noise, so N cannot see the
// pieces and the sweep must stand for them (a near-fanned end, tangent 1.4e-5 of the span, the
// ray parallel to end disc 0 and 1.4e-7 r off its plane: N's cluster at the end held the discs
// that sweep 0.88 r of the chord). Not above 1: where N resolves the pieces, their rims are exact,
// and the sweep, clipped to ball t0's chord, would only blur them (by the drift of the discs
// between t0 and the rim: 5.7e-8 r, at W0 = 1.85 sqrt(noise_N), in a C++ test).
inline constexpr double kSweepNoiseReach = 1.0;
// The world segment's z' (world_slope, in double-double) counts as resolved from 0 beyond this many
// ulps of |d| |p'|: below it the frame's W, which the solver divides by z', is rounded more than
// z' is large, and the ray is treated as parallel to the disc (the chord rules' case).
inline constexpr double kWorldSlopeUlps = 8.0;
// The local in-plane rule needs z' to keep its value across the sliver the discs sweep the chord
// in: |z''| times this many slivers at most |z'(u*)| (twice the sliver, a quarter of z').
inline constexpr double kInPlaneSliverMargin = 8.0;
// A ray whose slope along the hair, |z'|, stays below this fraction of the hair's sideways |x'|,
// |y'| over a whole range is taken to lie in the normal planes there (z' == 0): it can meet a disc
// only within |z'| sqrt D / |W'| of a root u0 of W, where the discs sweep disc u0's chord as W / z'
// runs through it, and the sweep differs from that chord by about (|z'| + |r'|) r |z'| / |p'|^2:
// below 1e-8 r for |r'| up to 10 |p'|. N cannot see those pieces (N ~ -z'^2 D there, far below
// the rounding of W^2): a ray perpendicular to a planar hair, tilted by 1e-12, found nothing.
inline constexpr double kInPlaneSlope = 1e-9;
// The in-plane rule measures z' against the range's largest |x'|, |y'|; next to an end whose own
// tangent is shorter than this fraction of that (P1 close to P0), the discs there are tilted to
// the ray far more than the range's measure says, and they sweep a chord the rule does not see
// (P0 == P2, P1 - P0 = 1e-5 y, a ray along z through P0: the discs over u in [0, 7.5e-3] sweep
// t in [2, 2.5], the rule saw [2, 2.000003]). Such a range is halved towards that end until the
// end's tangent is within this fraction of its part's, each part solved on its own.
inline constexpr double kInPlaneEndTangentRatio = 1e-3;
// ... at most this many times (each halving quarters a quadratically growing tangent's range).
inline constexpr int kInPlaneEndSplits = 24;
// The local form of that rule (about a root of W inside a range that is not in-plane as a whole)
// applies up to this slope: the chord it gives differs from the discs' sweep by the same (|z'| +
// |r'|) r |z'| / |p'|^2, 1.1e-6 r at |r'| = 10 |p'|, and N cannot resolve the sweep's pieces well
// above 1e-9 (it sees z'^2 D against W^2's rounding: a ray 1.7e-9 rad off the planes next to a
// root of z' at u = 0, through discs of radius 0.002, swept 0.0074 of t within 9e-13 of u, where
// N's roots were one cluster 1e-10 wide and only a point of it was reported).
inline constexpr double kLocalInPlaneSlope = 1e-7;
// A plane-clipped range narrower than this (in u) is also solved unclipped: restricted to it the
// cubics keep only -log2 of it fewer digits of their derivatives (2^-24: half of them).
inline constexpr double kUnclippedBelowWidth = 0x1p-24;
// ... and so is one where |z'| comes within this fraction of the hair's |p'| of zero: the ray is
// within about 0.06 degrees of a normal plane there, where the clipped solve may miss a chord.
inline constexpr double kUnclippedSlopeMargin = 1e-3;
// Wide noise clusters of N are solved again on the stretch alone (range_intervals_clipped) as the
// round solver does D's, with its knobs: where the hair's tangent nearly vanishes (an end with P2
// ~ P3, a near-cusp) N scales with |p'|^2 and sinks below the floor of the whole range, while the
// discs there fan through every orientation and the ray may cross many of them.
using round::knobs::kResolveClusterWidth;
using round::knobs::kMaxClusterResolves;
// A wide noise cluster that neither the range's restriction nor the world segment resolves (see
// kResolveMinSlopeRatio) is the sweep of its discs' planes across the ray (detail::add_stretch_sweep)
// where its discs stay within this fraction of their radius of the first one (centre and radius):
// the sweep clipped to that ball's chord then differs from the stretch's solid by that much, 100
// times below the 1e-4 r within which a crossing is judged.
inline constexpr double kStretchSweepDrift = 1e-6;
// add_in_plane_end_sweep shortens a sweep whose far disc drifts beyond kStretchSweepDrift of the
// end ball by a linear estimate, then by at most this many halvings (the drift of a cubic is
// linear in u this close to the end, so one or two do).
inline constexpr int kSweepDriftHalvings = 8;
// ... and lengthens it again by at most this many bisections between that and the first disc
// beyond the allowance (the cut then within 2^-24 of the range's width of the furthest allowed).
inline constexpr int kSweepDriftBisections = 24;
// add_in_plane_end_chain carries the in-plane end sweep on past its drift cut by at most this many
// stretch sweeps, each as long as its discs drift kStretchSweepDrift of the radius (a radius
// growing like r' = 0.21 from 0.05 takes 7 to the rim of disc 1.7e-6 next to a near-fanned end;
// one of 0.28 changing at r' = -0.37, with the ray's crossing reaching the rim 6e-5 of u from an
// end 0 fanned to 4.2e-11, 80; 64 had stopped it short, and the end ball's whole chord stood).
// Each step is a stretch sweep (a few world evaluations), and only in-plane ranges at a fanned end
// come here.
inline constexpr int kSweepChainSteps = 512;
// ... each cut where the drift reaches its allowance by at most this many bisections between the
// stretch's first disc and the range's far end (to 2^-64 of the range: the cut's own doubles).
inline constexpr int kSweepChainBisections = 64;
// The end sweeps take the least and greatest crossing of their discs' planes with the ray from
// the world segment (detail::world_crossing_extent), to within this fraction of the segment's
// largest control radius (1e-3 of the 1e-4 r a crossing is judged by), halving the sweep's u-range at most this many
// times about a fold of t(u) (each halving quarters t's variation about a simple fold: 48 reach
// 2^-96 of it, far below any radius that the frame resolves).
inline constexpr double kSweepExtentTolerance = 1e-7;
inline constexpr int kSweepExtentDepth = 48;
// A cluster of S's roots (its noise) inside a piece also takes the world's extreme crossings
// over it as fold candidates, to this fraction of the largest control radius (in t): the gaps
// such a fold closes can be far below the sweeps' kSweepExtentTolerance (3.4e-10 next to a
// near-fanned end), and the extent's halving stops at kSweepExtentDepth either way.
inline constexpr double kFoldClusterExtentTolerance = 1e-12;
// ... visiting at most this many pieces (a simple fold needs about two per halving; t monotone
// but for its rounding needs one).
inline constexpr int kSweepExtentPieces = 8 * kSweepExtentDepth;
// ... and where the world's z' changes sign between the end and the sweep's far disc, brackets its
// root by at most this many halvings, each placing z''s sign at the midpoint (world_slope_sign):
// they stop once that sign is no longer placed (the root within ~2^-96 of the slope's scale), which
// any range inside [0, 1] reaches in well under 128.
inline constexpr int kSlopeRootHalvings = 128;
// world_slope_sign_over halves a window at most this deep (2^12 pieces at most, each a few dozen
// double-double products) to place the world's z' of one sign on every piece: a quadratic whose
// Bernstein hull on the whole window straddles 0 (its slope large against its value at one end)
// is placed once the pieces there are a few times shorter than |z' / z''| at that end, which a
// window of the root tolerance reaches within a handful of levels.
inline constexpr int kSlopeSignDepth = 12;
// world_exit_side looks for the nearest exit from its inside point in this many doubling steps,
// from 2^-60 of its stretch (a rim within 1e-9 of u of a root of N is then found before any
// root of z' beyond it).
inline constexpr int kExitSearchSteps = 60;
// untilted_part_chord confines the roots of W in a cluster part to [a - e, b + e] about the root
// it halved to, e doubling from b - a at most this many times (from one ulp of u to 2^80 of it:
// any cluster part, which the frame's noise keeps far below that).
inline constexpr int kUntiltedRootSteps = 80;
// ... and halves a part (or a piece of one next to an end where W vanishes) whose ends have W's
// one sign, but where W is not clear of 0, at most this many times, for roots that come in pairs:
// 6 gives 64 parts at most, each with its own W-clear test (double-double, a few microseconds), and
// only untilted parts that the cheaper rules leave come here.
inline constexpr int kUntiltedHalvings = 6;
// ... and a piece that reaches an end of the segment this many times (down to 2^-40 of it): next
// to an end where the world's W is ~1e-23 its power-basis terms balance within 1e-7 of u (a ray
// 9e-16 off a fanned end's centre; world_w_clear_next_to_end), and each halving there costs two
// clear tests, the end piece's and its inner half's.
inline constexpr int kUntiltedEndHalvings = 40;
// A ray within this much (relative, per control difference of the world segment) of normal to a
// planar segment is solved as an untilted one (untilted_part_chord) where the frame sees its
// discs' planes as containing it, with the world's W cleared by the margin the tilt allows
// (untilted_margin): 2^-50 (9e-16 rad) leaves the frame's own rounding of z' (~1e-16 of |p'|) far
// above it, so that only rays the frame cannot tell from untilted come here.
inline constexpr double kNearlyUntiltedSlope = 0x1p-50;
// ... and only where the restricted cubics still tell z' (and x', y') from their rounding: their
// derivatives are differences of control points about 8 ulps of the largest coordinate apart at
// worst, and a stretch whose largest |z'| is below this many times that (or |x'|, |y'| below
// kResolveMinSideRatio times) is left to the witnesses, as a re-solve there would work on noise
// (a ray within 1e-11 of the normal planes next to a fanned end: its "W" changes sign at random).
inline constexpr double kResolveMinSlopeRatio = 32.0;
inline constexpr double kResolveMinSideRatio = 1024.0;
// The fast path (detail::convex_piece) decides only where N's values are this many noise floors
// clear of 0 (at the range's ends, at its trough and in the lower bound of its trough), as the
// round solid's does (round::knobs::kFastClearFloors, which says why 1024).
inline constexpr double kFastClearFloors = 1024.0;
// Newton on N' places N's trough only to bound it (N >= N(t*) - |N'(t*)| on a convex range) and to
// split the range between N's two roots (any point where N < 0 does): a last step of 1e-4 leaves
// an error of about its square, so the bound is ~1e-8 N'' below the trough, as the round solid's
// peak (round::knobs::kFastPeakTolerance); a step sooner than 1e-7.
inline constexpr double kFastTroughTolerance = 1e-4;
// A fold candidate whose z' is below its rounding is checked on the world segment: its ray point
// must lie in disc u to this relative slack (the world offset is good to ~1e-30 of |P - o|; the
// slack only keeps a candidate on the rim itself).
inline constexpr double kFoldWorldSlack = 1e-9;
// ... and, besides, to this much of |p(u) - o| absolute (offset_in_disc): the world offset's own
// rounding (~1e-30 of it, above), with a factor 2^10 for a ray up to 1e-3 rad off the disc's plane
// (the offset divides by d.T), so that a disc of zero radius the ray passes through holds its
// point; far below any tolerance (1e-4 r).
inline constexpr double kWorldOffsetFloor = 0x1p-90;
// ... and so is a fold candidate (or a piece's end that is no root of N) whose W / z' the frame's
// rounding may move by more than this fraction of its disc's radius (frame_offset_error; of the
// radius, not of the half chord, which vanishes where the ray grazes the disc's rim: a ray along
// a straight segment's axis grazing end disc 1 lost that end's candidate, and the whole solid): x
// and y carry kFrameRoundingUlps of l.rounding each, x' and y' six times that, which next to a
// tangent of 1e-12 is 1e-4 of W / z' (an entry 23 tol early). 1e-6 keeps it 100 times below the
// 1e-4 r within which a crossing is judged; it costs a double-double evaluation only there.
inline constexpr double kFrameOffsetPrecision = 1e-6;
// s_at_end_disc computes an end disc's crossing in double where the ray is at least this far
// (rad) from parallel to that disc, in double-double within it: the double's error is ~1e-16 |q|
// / sin, so 1e-3 keeps it near 1e-13 of |q|, and the usual crossing (the fast path's, z' clear of
// 0) never pays for double-double.
inline constexpr double kEndPlaneSlope = 1e-3;
// A candidate at an isolated root of N whose D is negative by no more than N's noise over z'^2
// allows is kept (its point lies outside ball u by the root's placement alone), up to this
// fraction of r^2: 5e-9 r in distance, 2e4 times below the 1e-4 r a crossing is judged by, and
// far above what a placed root lacks where z' is clear of its rounding (1.6e-13 of r^2 in the
// case that needed it).
inline constexpr double kRimRootBallSlack = 1e-8;
}  // namespace knobs

using Intervals = IntervalList<12>;

struct Polys {
    Bernstein<2> zp;   // z'
    Bernstein<5> W;    // x x' + y y'
    Bernstein<6> D;    // r^2 - x^2 - y^2
    Bernstein<10> N;   // W^2 - z'^2 D
    double noise_zp = 0.0, noise_W = 0.0, noise_D = 0.0, noise_N = 0.0;
};

inline Polys make_polys(const LocalSegment& l) {
    constexpr double ulp = ::hairline::knobs::kNoiseUlps * DBL_EPSILON;
    Polys p;
    const Bernstein<2> xp = l.own ? l.own->x : l.x.derivative(), yp = l.own ? l.own->y : l.y.derivative();
    p.zp = l.own ? l.own->z : l.z.derivative();
    const Bernstein<5> xxp = l.x * xp, yyp = l.y * yp;
    p.W = xxp + yyp;
    const Bernstein<6> rr = square(l.r), xx = square(l.x), yy = square(l.y);
    p.D = rr - (xx + yy);
    const Bernstein<4> zp2 = square(p.zp);
    const Bernstein<10> W2 = square(p.W), zp2D = zp2 * p.D;
    p.N = W2 - zp2D;
    // Noise floors from the magnitudes of the terms that were summed (their rounding errors).
    const double scale_len = std::max(std::max(xp.max_abs_coeff(), yp.max_abs_coeff()), p.zp.max_abs_coeff());
    p.noise_zp = ulp * scale_len;
    p.noise_W = ulp * (xxp.max_abs_coeff() + yyp.max_abs_coeff());
    p.noise_D = ulp * (rr.max_abs_coeff() + xx.max_abs_coeff() + yy.max_abs_coeff());
    p.noise_N = ulp * (W2.max_abs_coeff() + zp2.max_abs_coeff() * (rr.max_abs_coeff() + xx.max_abs_coeff() + yy.max_abs_coeff()));
    return p;
}

// S = z'^3 + W' z' - W z'', whose sign is that of s' (s = z + W / z', s' = S / z'^2): the folds
// of the ray's crossings with the disc planes are its roots. Built as A z' - W z'' with
// A = z'^2 + W'; the noise floor from the magnitudes of the terms.
struct FoldParts {
    Bernstein<4> A;     // z'^2 + W'
    Bernstein<1> zpp;   // z''
    double noise = 0.0;
};
inline FoldParts fold_parts(const Polys& p) {
    FoldParts f;
    f.zpp = p.zp.derivative();
    const Bernstein<4> Wp = p.W.derivative();
    f.A = square(p.zp) + Wp;
    const double zpm = p.zp.max_abs_coeff();
    f.noise = ::hairline::knobs::kNoiseUlps * DBL_EPSILON *
              (zpm * zpm * zpm + Wp.max_abs_coeff() * zpm + p.W.max_abs_coeff() * f.zpp.max_abs_coeff());
    return f;
}
inline Bernstein<6> fold_poly(const Polys& p, const FoldParts& f) { return f.A * p.zp - p.W * f.zpp; }

namespace detail {

// What the frame's W / z' at local t may carry of the frame's rounding (x and y off by
// kFrameRoundingUlps l.rounding, x', y' and z' by six times that; where the range has derivatives
// of its own, LocalSegment::own, their rounding is their own and only x and y count): the bound
// (dW + |W / z'| dz') / |z'|. Infinite where z' is within its error of 0.
inline double frame_offset_error(const LocalSegment& l, const Polys& p, double t) {
    const double xy = ::hairline::knobs::kFrameRoundingUlps * l.rounding;
    const double x = std::fabs(l.x(t)), y = std::fabs(l.y(t));
    const double xp = std::fabs(l.own ? l.own->x(t) : l.x.derivative()(t)), yp = std::fabs(l.own ? l.own->y(t) : l.y.derivative()(t));
    const double zp = std::fabs(p.zp(t)), w = std::fabs(p.W(t));
    const double dd = l.own ? 0.0 : 6.0 * xy;
    const double dw = xy * (xp + yp) + dd * (x + y), dz = dd;
    if (!(zp > dz)) return kInfinity;  // negated: NaN too
    return (dw + (w / zp) * dz) / (zp - dz);
}

// Whether the frame's values at one u (x, y, r, x', y', z', W = x x' + y y', D = r^2 - x^2 - y^2)
// prove the ray's point z + W / z' to lie in disc u against their rounding, for a witness: x and y
// carry kFrameRoundingUlps l.rounding each (x', y', z' six times that), their products a few ulps
// more; |W| plus its error must stay within (|z'| less its error) times sqrt(D less its error).
// (A ray exactly parallel to end disc 1, 1e-17 off its plane, whose closest approach fell at u = 1
// - 1e-16: z' = -1.5e-16 and W = -1.4e-17 there are rounding, and "N <= 0" was a hit invented.)
inline bool frame_point_in_disc(const LocalSegment& l, double x, double y, double r, double xp, double yp, double zp,
                                double w, double d) {
    constexpr double ulp = ::hairline::knobs::kNoiseUlps * DBL_EPSILON;
    const double xy = ::hairline::knobs::kFrameRoundingUlps * l.rounding;
    const double ax = std::fabs(x), ay = std::fabs(y), axp = std::fabs(xp), ayp = std::fabs(yp);
    const double werr = ulp * (ax * axp + ay * ayp) + xy * (axp + ayp + 6.0 * (ax + ay));
    const double za = std::fabs(zp) - (ulp * (axp + ayp + std::fabs(zp)) + 6.0 * xy);
    const double da = d - (ulp * (r * r + x * x + y * y) + 2.0 * xy * (ax + ay));
    const double wa = std::fabs(w) + werr;
    return za > 0.0 && da > 0.0 && wa * wa <= za * za * da;  // false for NaN
}

// s(u) = z + W/z', kept inside the ball chord [z - sqrt D, z + sqrt D] that contains disc u's
// chord (it is exact there; the clamp only absorbs rounding where z' is tiny). inward: for the end
// of a piece of {N <= 0} that is no root of N (the edge of a cluster where N is only within noise
// of 0), the side the piece lies on (+1: u above, -1: below; 0 otherwise). There |W / z'| may
// still exceed sqrt D, and the piece's true end, the rim point where the two are equal, lies just
// inside, at the chord end on the side of W / z' there: where z' vanishes at u itself (a ray
// parallel to disc u), its sign inside is that of inward z'' (u is a root of z' but not of W).
// zp_beyond: z' past a noise cluster that the piece begins (or ends) with at u, NaN if none. Where
// it and z'(u) are of opposite signs, both resolved, z' has a root inside the cluster, across which
// W / z' runs off to infinity and comes back from the other side: the rim point that begins the
// piece is then the chord end on the side of W zp_beyond. (Next to a near-fanned end, tangent
// 4.7e-7, z' = 0 at u = 1.35e-17: the ray's point in disc 0 lies 10 r out on one side, and the
// piece from the cluster at u = 0 had taken that side's chord end, 0.2 past the solid's exit.)
// chord_end_past_pole gives that chord end (s_at, and a piece's cap end in range_intervals_clipped),
// NaN where zp_beyond says no root of z' lies between.
// w_pole: W's sign at that root of z' where the world segment places it
// (world_w_sign_at_slope_root), 0 if not: W may change sign inside the cluster too, and W / z' runs
// off on the side of W at the root, not of W at u. (P1 == P3 and P2 1.1e-5 off, the ray all but
// parallel to end disc 1: z' and W both vanish within 1e-16 of u = 1, and the frame's W(1) took the
// piece to the chord's far end, covering a gap of 43 tol.)
inline double chord_end_past_pole(const LocalSegment& l, const Polys& p, double u, double d, double zp_beyond, int w_pole = 0) {
    const double zp = p.zp(u), w = w_pole != 0 ? static_cast<double>(w_pole) : p.W(u);
    // Negated: a NaN zp_beyond (none) is no pole.
    if (!(w != 0.0 && std::fabs(zp) > p.noise_zp && std::fabs(zp_beyond) > p.noise_zp && (zp > 0.0) != (zp_beyond > 0.0)))
        return std::numeric_limits<double>::quiet_NaN();
    const double sq = d > 0.0 ? std::sqrt(d) : 0.0;
    return l.z(u) + ((w > 0.0) == (zp_beyond > 0.0) ? sq : -sq);
}
inline double s_at(const LocalSegment& l, const Polys& p, double u, double d, int inward = 0,
                   double zp_beyond = std::numeric_limits<double>::quiet_NaN(), int w_pole = 0) {  // d = D(u)
    const double z = l.z(u), zp = p.zp(u), w = p.W(u);
    const double sq = d > 0.0 ? std::sqrt(d) : 0.0;
    const double off = w / zp;
    if (std::fabs(off) <= sq) return z + off;
    if (const double past = chord_end_past_pole(l, p, u, d, zp_beyond, w_pole); past == past) return past;
    // 0 / 0: the ray in disc u's plane and parallel to it, to the frame's digits (an end disc the
    // ray is exactly parallel to). The discs about u meet the ray about the limit W' / z''
    // (l'Hopital, from either side; the one-sided sweep's finite end in the limit W -> 0,
    // add_sweep), not at the centre (a thick segment, the ray along end disc 1, 1e-18 off its
    // plane: the piece's fold candidate at the end took the centre, an entry 0.098 early).
    if (w == 0.0 && zp == 0.0) {
        const double lim = p.W.derivative()(u) / p.zp.derivative()(u);
        if (std::fabs(lim) <= sq) return z + lim;  // false for NaN
    }
    double zp_in = zp;
    if (inward != 0 && !(std::fabs(zp) > p.noise_zp)) {
        const double zpp = p.zp.derivative()(u);
        if (zpp != 0.0) zp_in = inward * zpp;
    }
    // Negated comparison: a NaN (0/0 where the ray lies in the plane) becomes the centre.
    if (!(w != 0.0 && zp_in != 0.0)) return z + (off > sq ? sq : (off < -sq ? -sq : 0.0));
    return z + ((w > 0.0) == (zp_in > 0.0) ? sq : -sq);
}

// s at a rim point (a root of N: the ray meets disc u on its rim, |W / z'| = sqrt D): there the
// disc's point is also the end z +- sqrt D of ball u's chord, on the side of W / z'. Near the
// normal planes (|z'| below kPlaneClipSlope of the hair's sideways |p'|) W / z' sweeps fast, and a
// root located to noise_N / |N'| in u gives it badly (and at a near-double root of N, where the
// ray grazes the rim of discs that turn past it, hopelessly), while the chord end moves only at
// the hair's own rate: that form is used there.
// inward: as for s_at, where z' vanishes at u.
inline double s_at_rim(const LocalSegment& l, const Polys& p, double u, double d, double across, int inward) {
    const double zp = p.zp(u), w = p.W(u);
    if (!(std::fabs(zp) < knobs::kPlaneClipSlope * across) || zp == 0.0 || w == 0.0 || !(d > 0.0))
        return s_at(l, p, u, d, inward);  // negated: NaN takes the disc's formula
    // ... where the ray is near the plane of disc u itself: |z'| small against p'(u)'s own
    // sideways part, not only against the range's largest. Next to a stationary point of p (p' =
    // 0 to second order, P0 == P2 and P1 == P3), z' and W vanish together and N with their
    // squares, so N's roots there are a noise cluster whose edge is no rim point; W / z' is then
    // the ray's point in disc u, well inside it, and the chord end a point of ball u that the
    // disc does not reach (an entry invented 1.7 tol early).
    const double xp = l.x.derivative()(u), yp = l.y.derivative()(u);
    if (!(zp * zp < knobs::kPlaneClipSlope * knobs::kPlaneClipSlope * (xp * xp + yp * yp))) return s_at(l, p, u, d, inward);
    const double sq = std::sqrt(d);
    return l.z(u) + ((w > 0.0) == (zp > 0.0) ? sq : -sq);
}

// Whether local t0 of the sub-range is a near-cusp of the segment (kNearCuspRatio): |p'| against
// |p''| in u (p' in local t is (b - a) times p' in u, p'' (b - a)^2 times), and the sweep's width
// sqrt(kNearCuspRatio) clear of the segment's ends on both sides (an end cuts the turn short).
// Failing that, the bound of kNearCuspError: over u0 +- h the tangent p' = p1 + p2 d + p3 d^2 / 2
// (in u) runs from -e to +e (e = p2 / |p2|) but for an angle of tan g <= (|p1| + |p3 x e| h^2 / 2)
// / (|p2| h - |p1| - |p3 . e| h^2 / 2) at each end, so by continuity a disc holds every point of
// ball u0 outside a wedge about the plane across e, of half-width g r plus the centres' motion
// (at most c = |p1| h + |p2| h^2 / 2 + |p3| h^3 / 6), which the ray (along z in the frame) crosses
// within 2 (g r + c) / |e_z| of its chord ends; and the discs stay within c plus the radii's
// motion (|r'| h + |r''| h^2 / 2 + |r'''| h^3 / 6) of ball u0. h is tried about where the angle's
// and the centres' terms balance.
inline bool near_cusp(const SubRange& sr, double t0) {
    const LocalSegment& l = sr.l;
    const double w = sr.b - sr.a, u0 = sr.u_of(t0);
    const double half = std::sqrt(knobs::kNearCuspRatio);
    if (!(u0 >= half && u0 <= 1.0 - half)) return false;
    const auto jx = l.x.jet(t0), jy = l.y.jet(t0), jz = l.z.jet(t0);
    const double d1 = length(Vec3{jx.d1, jy.d1, jz.d1}), d2 = length(Vec3{jx.d2, jy.d2, jz.d2});
    // Both comparisons are false for NaN: no cusp.
    if (d1 * w <= knobs::kNearCuspRatio * d2 && d2 > 0.0) return true;
    if (!(d1 * w <= knobs::kNearCuspMaxRatio * d2)) return false;  // the usual case: no turn at all
    // In u from here on. The frame's rounding of the control values (l.rounding) reaches p1 through
    // their differences, 3 (c_i+1 - c_i): a few roundings each.
    const double p1 = (d1 + 16.0 * l.rounding) / w, p2 = d2 / (w * w);
    const auto third = [&](const Bernstein<3>& f) { return 6.0 * (f.c[3] - 3.0 * f.c[2] + 3.0 * f.c[1] - f.c[0]) / (w * w * w); };
    const Vec3 e = Vec3{jx.d2, jy.d2, jz.d2} * (1.0 / d2), p3v{third(l.x), third(l.y), third(l.z)};
    const double p3 = length(p3v), p3e = std::fabs(dot(p3v, e)), p3x = length(cross(p3v, e));
    const auto jr = l.r.jet(t0);
    const double r1 = std::fabs(jr.d1) / w, r2 = std::fabs(jr.d2) / (w * w), r3 = std::fabs(third(l.r));
    const double r0 = l.r(t0), ez = std::fabs(e.z);
    if (!(r0 > 0.0 && ez > 0.0)) return false;
    const double h0 = std::cbrt(l.rmax * p1 / (ez * p2 * p2));
    for (int k = -4; k <= 4; ++k) {
        const double h = h0 * std::exp2(0.25 * k);
        if (!(u0 - h >= 0.0 && u0 + h <= 1.0)) continue;
        const double along = p2 * h - p1 - 0.5 * p3e * h * h;
        if (!(along > 0.0)) continue;
        const double g = (p1 + 0.5 * p3x * h * h) / along;
        const double centres = p1 * h + 0.5 * p2 * h * h + p3 * h * h * h / 6.0;
        const double radii = r1 * h + 0.5 * r2 * h * h + r3 * h * h * h / 6.0;
        // Both false for NaN.
        if (2.0 * (l.rmax * g + centres) / ez <= knobs::kNearCuspError * r0 && centres + radii <= knobs::kNearCuspError * r0)
            return true;
    }
    return false;
}

// Adds the chord of disc t0 (local t of the sub-range) when the ray lies in its plane (z' = W = 0
// there) and meets it. w_tol: how far from 0 W(t0) may be and still count as 0 (t0 is a computed
// root).
template <int Cap>
bool add_chord(const SubRange& sr, const Polys& p, double t0, double w_tol, IntervalList<Cap>& out) {
    if (!(std::fabs(p.W(t0)) <= w_tol)) return false;
    const double d = p.D(t0);
    if (!(d >= 0.0)) return false;
    const double z = sr.l.z(t0), sq = std::sqrt(d);
    out.push_back({{z - sq, sr.u_of(t0), BoundaryKind::rim}, {z + sq, sr.u_of(t0), BoundaryKind::rim}});
    return true;
}

// Where, along the unit direction e from the ray's origin, the ray crosses the plane through a
// point q (relative to the origin) normal to X, less q's own position along e: ((q.X) - (q.e)(e.X))
// / (e.X). Not finite where the plane is parallel to the ray (e.X = 0).
inline double plane_offset(const Vec3& q, const Vec3& e, const Vec3& X) {
    const double zp = dot(e, X);
    return (dot(q, X) - dot(q, e) * zp) / zp;
}
// Whether a world disc offset `off` (world_disc_offset) puts the ray's point inside disc u, whose
// ball's half chord is sq, within kFoldWorldSlack of the larger, or within the offset's own
// rounding, kWorldOffsetFloor of reach = |p(u) - o| (world_offset_reach), of it (NaN: not inside).
// The floor is for a disc of no size: a zero-radius tip the ray passes through has sq = 0 and an
// offset of its rounding, never 0 (a cone whose tip P0 the ray runs into from inside: the offset
// -2.5e-33 put the tip off its disc, the piece ended at its other end, and the ray's last 1.4 of
// the solid were missed).
inline bool offset_in_disc(double off, double sq, double reach = 0.0) {
    return std::fabs(off) <= sq + knobs::kFoldWorldSlack * std::max(sq, std::fabs(off)) + knobs::kWorldOffsetFloor * reach;
}
inline double world_offset_reach(const LocalSegment& l, double u) {
    return l.world != nullptr && l.ray != nullptr ? length(l.world->point(u) - l.ray->o) : 0.0;
}

// Whether end `end` of the world segment is fanned: its tangent (P1 - P0 or P3 - P2) is not zero
// but shorter than kFannedEndTangent of the segment's other spans, so that its disc's plane and
// the planes of the discs next to it differ by up to a right angle within a sliver of u.
inline bool fanned_end(const Segment& seg, int end) {
    const Vec3 T = end == 0 ? seg.p[1] - seg.p[0] : seg.p[3] - seg.p[2];
    const double span = std::max(length(seg.p[2] - seg.p[1]), length(seg.p[3] - seg.p[0]));
    return !(T == Vec3{0, 0, 0}) && length(T) <= knobs::kFannedEndTangent * span;
}

// The part of a fanned end's fan that the ray meets, in the frame's s. Next to end e the tangent
// is p'/3 ~ T + lambda a (lambda = 2u or ~2(1 - u), a = P2 - P1), so within ~1e3 |T| / |a| of u
// (where the discs' centres and radii move by far less than the 1e-4 r tolerance) the discs turn
// from the end disc's plane (normal T) to within 1e-3 rad of the plane normal to a, about the end
// point: they sweep the wedge of the end ball where (x - P).T and (x - P).a have opposite signs.
// Along the ray (x - P).X = (s - s_X) (e.X), with s_X where the ray crosses the plane through P
// normal to X, so where (e.T)(e.a) > 0 the ray's part of the wedge is the chord's part between
// s_T and s_a: its ends are returned, the s_T side a cap crossing (the end disc's face). Where
// (e.T)(e.a) < 0 the discs' normal T + lambda a turns through one normal to the ray on the way
// (e.(T + lambda a) = 0 at lambda = -(e.T) / (e.a) > 0): the ray's crossing runs from s_T away
// from s_a, off to infinity, and back from the chord's other end to s_a, where the discs beyond
// the fan take over. The ray's part is then the chord but for the stretch between s_a and s_T,
// in two pieces: [lo, hi] the one that ends at s_a (it goes on into the segment's next discs, so
// a caller merges it into the piece of N it starts), `other` the one from s_T (its own interval,
// the s_T side the cap). (A fanned end 0 with T along the ray: the chord's 0.84 r between s_a and
// s_T, in no disc, was covered by a re-solved stretch's piece.) Where a product is 0 (a plane
// parallel to the ray) or NaN nothing is decided (decided = false) and the caller keeps its own
// candidate. d: D at the end, in the frame (the end ball's chord is z +- sqrt d).
// d . (P_i+1 - P_i) of segment w in double-double (the difference exact, the products and their
// sum to 2^-104 of their terms), adding sum |d_k| |P_i+1 - P_i|_k to mag: the three of them are the
// Bernstein coefficients of d . p' / 3.
inline exact::DD control_slope(const Segment& w, const Vec3& d, int i, double& mag) {
    exact::DD v;
    for (int k = 0; k < 3; ++k) {
        const exact::DD diff = exact::dd(w.p[i + 1][k]) - exact::dd(w.p[i][k]);  // exact
        v = v + exact::dd(d[k]) * diff;
        mag += std::fabs(d[k]) * std::fabs(diff.hi);
    }
    return v;
}
inline int world_w_sign(const LocalSegment& l, double u);  // below
inline double world_unit_end_slope(const LocalSegment& l, int end);
inline double world_disc_offset(const LocalSegment& l, double u, bool sign_placed);
struct FanWedge {
    bool decided = false, empty = true;
    double lo = 0.0, hi = 0.0;
    bool lo_is_cap = false, hi_is_cap = false;
    bool has_other = false;  // the piece from s_T, where there are two
    double other_lo = 0.0, other_hi = 0.0;
    bool other_lo_is_cap = false, other_hi_is_cap = false;
};
// How far in u from fanned end `end` its fan reaches (kFanSliver |T| / |a|): beyond it the discs'
// normals are within 1e-3 rad of a's (see fanned_end_wedge). 0 where a is not at least
// 1 / kFannedEndTangent times T: the discs then turn on over far more of the segment, and no
// sliver is the wedge's.
inline double fan_sliver(const Segment& seg, int end) {
    const double t = length(end == 0 ? seg.p[1] - seg.p[0] : seg.p[3] - seg.p[2]), a = length(seg.p[2] - seg.p[1]);
    return t <= knobs::kFannedEndTangent * a ? knobs::kFanSliver * t / a : 0.0;
}
// The end (0 or 1) of the segment whose fan's sliver (fan_sliver) holds u, for a range that
// reaches that end, where the end ball meets the ray (D > 0 there: the fan's discs lie in that ball
// but for their centres' drift, and a wedge of a ball the ray misses is its chord's single point);
// -1 otherwise. A fan's sliver is a fanned end's (fanned_end) by construction.
inline int sliver_end(const SubRange& sr, const Polys& p, double u) {
    if (sr.l.world == nullptr) return -1;
    if (sr.a == 0.0 && u < fan_sliver(*sr.l.world, 0) && p.D(0.0) > 0.0) return 0;
    if (sr.b == 1.0 && u > 1.0 - fan_sliver(*sr.l.world, 1) && p.D(1.0) > 0.0) return 1;
    return -1;
}
inline FanWedge fanned_end_wedge(const LocalSegment& l, int end, double d) {
    FanWedge w;
    if (l.world == nullptr || l.ray == nullptr || !(d >= 0.0)) return w;
    const Segment& seg = *l.world;
    const Vec3 P = end == 0 ? seg.p[0] : seg.p[3];
    const Vec3 T = end == 0 ? seg.p[1] - seg.p[0] : seg.p[3] - seg.p[2];
    const Vec3 a = seg.p[2] - seg.p[1];
    const Vec3 e = unit_direction(l.ray->d), q = P - l.ray->o;
    // e.T from the world segment in double-double: in double it cancels to its rounding where the
    // ray is within ~1e-16 rad of the end disc's plane, and its sign (the side of s_T the fan's
    // wedge takes) is then the rounding's (a ray through P3 within 5e-17, 2.5e-17 rad off end disc
    // 1's plane: e.T = 1.6e-29, the wedge taken past P3 where the fan's discs sweep the chord
    // before it, an exit 1 r late). 0 where double-double does not place it either. s_T likewise
    // (the end disc's crossing: world_disc_offset).
    const double eT = world_unit_end_slope(l, end), ea = dot(e, a);
    bool t_in_dd = false;
    auto offset_T = [&] {
        const double off = world_disc_offset(l, end == 0 ? 0.0 : 1.0, true);
        t_in_dd = off == off;
        return t_in_dd ? off : plane_offset(q, e, T);
    };
    // The ray parallel to the end disc and to the plane normal to a (d . T and d . a exactly 0 in
    // double-double): parallel to every disc of the fan (normals T + lambda a, lambda >= 0), it
    // meets one only in its plane, where (P - o) . (T + lambda a) = 0: nowhere where (P - o) . T and
    // (P - o) . a have one sign and the ray keeps clear of both planes by far more than the fan's
    // centres drift (as below). (Next to an end 1 fanned to 2.3e-12, the ray along -y, exactly
    // parallel to both, 4e-3 off end disc 1's plane: the end ball's chord had been taken, a hit
    // of 2 r invented.)
    if (!(std::fabs(ea) >= knobs::kFanPlaneAngle * length(a))) {
        double mag = 0.0;
        const exact::DD dT = control_slope(seg, l.ray->d, end == 0 ? 0 : 2, mag), da = control_slope(seg, l.ray->d, 1, mag);
        const bool untilted = dT.hi == 0.0 && dT.lo == 0.0 && da.hi == 0.0 && da.lo == 0.0;
        exact::DD qT, qa;
        double mq = 0.0;
        const int i = end == 0 ? 0 : 2;
        for (int k = 0; k < 3; ++k) {
            const exact::DD qk = exact::dd(P[k]) - exact::dd(l.ray->o[k]);  // exact
            qT = qT + qk * (exact::dd(seg.p[i + 1][k]) - exact::dd(seg.p[i][k]));
            qa = qa + qk * (exact::dd(seg.p[2][k]) - exact::dd(seg.p[1][k]));
            mq = std::max(mq, std::fabs(qk.hi));
        }
        const double lt = length(T), la = length(a);
        const double drift = 3.0 * knobs::kFanSliver * knobs::kFanSliver * lt * lt / la;
        const double vT = qT.hi + qT.lo, va = qa.hi + qa.lo;
        const double clear = 1024.0 * drift + 0x1p-90 * mq;  // the drift, and the sums' rounding
        if (untilted) {
            if (std::fabs(vT) > clear * lt && std::fabs(va) > clear * la && (vT > 0.0) == (va > 0.0)) {
                w.decided = true;  // empty: no disc of the fan holds a point of the ray
            }
            return w;
        }
        // Tilted from both planes by so little that over the end ball's chord (x - P) . T and (x -
        // P) . a keep the signs of their values at the chord's middle (x - P = t_c e - q, t_c = q . e,
        // moving by |d . X| / |d| per unit of the chord): the chord is in the fan's wedge whole
        // (opposite signs: the discs turning from T to a hold every point of it, at lambda = -(x - P)
        // . T / (x - P) . a, within the sliver) or not at all (one sign). (A straight segment folding
        // back on itself, P0 == P3, end 1 fanned to 6e-13 with T antiparallel to a up to rounding,
        // the ray across the line to 1e-16 rad, 0.02 beyond P3's plane: the fan turns through a
        // half turn there and holds the end ball's whole chord, which no piece of N found.)
        const double dl = length(l.ray->d);
        const double eT_u = (dT.hi + dT.lo) / dl, ea_u = (da.hi + da.lo) / dl;  // e . (P_i+1 - P_i)
        const double tc = dot(q, e), sq = std::sqrt(d);
        const double mT = -vT + tc * eT_u, ma = -va + tc * ea_u;  // (x - P) . T, . a at the chord's middle
        const double reach_T = std::fabs(eT_u) * sq + clear * lt, reach_a = std::fabs(ea_u) * sq + clear * la;
        if (!(std::fabs(mT) > reach_T && std::fabs(ma) > reach_a)) return w;  // negated: NaN decides nothing
        w.decided = true;
        if ((mT > 0.0) == (ma > 0.0)) return w;  // empty
        // lambda within the sliver (fan_sliver's 2 v_s), with room for the chord's motion.
        const double vs = fan_sliver(seg, end);
        if (!(std::fabs(mT) + reach_T <= 2.0 * vs * (std::fabs(ma) - reach_a))) {
            w.decided = false;
            return w;
        }
        const double z = l.z(end == 0 ? 0.0 : 1.0);
        w.empty = false;
        w.lo = z - sq, w.hi = z + sq;
        return w;
    }
    const double z = l.z(end == 0 ? 0.0 : 1.0), sq = std::sqrt(d);
    // The fan's last disc, at its sliver's edge u_s (fan_sliver), crosses the ray at s_a only to
    // first order: its normal T + 2 v_s a is still 1/2000 rad off a's (and the curve's own turn adds
    // to that), which moves the crossing off s_a by up to a twentieth of s_T - s_a (at
    // kFanPlaneAngle), and the discs beyond the sliver need not carry it on to s_a: next to an end 1
    // fanned to 2.2e-10, the ray 0.13 rad off the plane normal to a, the last disc crossed 1.35e-3
    // short of s_a and the discs beyond folded back 1.1e-4 short of it (an exit 2.8 tol late). The
    // pieces that end at s_a end at that disc's crossing instead, from the world segment
    // (world_disc_offset there, plus its centre's drift along the ray); at s_a where that is not
    // resolved or there is no sliver.
    auto edge_crossing = [&](double sa) {
        const double vs = fan_sliver(seg, end);
        if (!(vs > 0.0)) return sa;
        const double us = end == 0 ? vs : 1.0 - vs;
        const double off = world_disc_offset(l, us, false);
        if (!(off == off)) return sa;  // NaN: unresolved
        const double v = 1.0 - us;
        const double bern[4] = {v * v * v, 3.0 * us * v * v, 3.0 * us * us * v, us * us * us};
        Vec3 drift_to{0.0, 0.0, 0.0};  // p(u_s) - P, from the control points' differences to P
        for (int i = 0; i < 4; ++i) drift_to = drift_to + bern[i] * (seg.p[i] - P);
        const double s_edge = z + dot(e, drift_to) + off;
        return std::isfinite(s_edge) ? s_edge : sa;
    };
    // Only where the fan turns to a's plane within its sliver (fan_sliver: a at least 1 /
    // kFannedEndTangent times T), as for the two pieces below: with a shorter a the discs turn on
    // over far more of u, their centres move off P meanwhile, and s_a bounds nothing. (End 0 of
    // tangent 1.2e-9 against |a| = 0.032, fanned by the span |P3 - P0| but with no sliver, the ray
    // exactly parallel to end disc 0's plane 0.12 off it: the wedge from s_a took an entry 3.5e-4
    // early, where the discs turn through the ray's point at u = 3.6e-5.)
    if (eT == 0.0 && ea != 0.0 && ea == ea && fan_sliver(seg, end) > 0.0) {
        // The ray parallel to the end disc's plane: (x - P).T is the same all along it, -(q.T),
        // whose sign the world segment gives in double-double (world_w_sign: with d.T = 0 the
        // offset's numerator is (q.T)(d.d)). 0: the ray lies in the end disc's plane and that disc
        // holds its chord. Otherwise the wedge's part is the chord on the side of s_a where
        // (x - P).a has the other sign. (A ray along x 2.7e-9 above a fanned end's disc, z-up:
        // the end ball's whole chord had been taken, an exit 1 r past the solid.)
        const int qT = world_w_sign(l, end == 0 ? 0.0 : 1.0);  // the sign of q.T, q = P - o
        const double sa = z + plane_offset(q, e, a);
        if (!std::isfinite(sa)) return w;
        w.decided = true;
        double lo = z - sq, hi = z + sq;
        if (qT != 0) {
            // (x - P).a = (s - sa)(e.a) must have the sign of q.T (the other of (x - P).T).
            const double s_edge = edge_crossing(sa);
            if ((qT > 0) == (ea > 0.0)) lo = std::max(lo, s_edge);
            else hi = std::min(hi, s_edge);
        }
        if (!(lo <= hi)) return w;
        w.empty = false;
        w.lo = lo, w.hi = hi;
        return w;
    }
    // The two pieces only where the fan turns to the plane normal to a within its sliver: a at
    // least 1 / kFannedEndTangent times T (with P1 ~ P2 too, a as short as T, the discs turn on
    // over the whole segment: a ray past P1 == P3 met none of the fan's second piece).
    // And only where s_a and s_T lie clearly apart: the pieces are the first-order picture about
    // P, which the fan's discs, their centres moving by up to ~3 kFanSliver^2 |T|^2 / |a| within
    // the sliver, can depart from by that much, and which says nothing where the ray passes
    // through P itself (s_a = s_T; a ray along z through P3 with the fan's normals turning through
    // z's plane: its half chord, decided by the next order, came out whole). The rounding of the
    // two plane offsets counts too.
    if (eT * ea < 0.0 && length(T) <= knobs::kFannedEndTangent * length(a)) {
        const double sT = z + offset_T(), sa = z + plane_offset(q, e, a);
        if (!std::isfinite(sT) || !std::isfinite(sa)) return w;
        const double lt = length(T), la = length(a);
        const double drift = 3.0 * knobs::kFanSliver * knobs::kFanSliver * lt * lt / la;
        // (s_T's part: in double-double, 2^-96 of what double's division by e.T would leave.)
        const double t_part = (t_in_dd ? 0x1p-96 / (64.0 * DBL_EPSILON) : 1.0) * lt / std::fabs(eT);
        const double rounding = 64.0 * DBL_EPSILON * (std::fabs(z) + length(q) * (t_part + la / std::fabs(ea)));
        const double close = 1024.0 * (drift + rounding);
        if (!(std::fabs(sT - sa) > close)) {
            // The ray through the line the fan's planes share (through P, normal to T and a), to
            // first order: every plane of the fan holds the ray's point there, and the next order
            // (the centres' drift, or the ray's offset from that line, over e.(T + lambda a)) runs
            // the crossing from s_T off to infinity as the normals turn to the one normal to the
            // ray (at lambda0 = -(e.T) / (e.a)), and back from the chord's other end to s_a beyond
            // it: the whole chord but for what lies between s_T and s_a, which `close` bounds, so
            // the chord where that is far below the 1e-4 r tolerance (kChordPlaneOffset r). (The
            // ray through P3 of an end fanned to 4e-11, 2e-7 rad off its disc's plane: the fan
            // sweeps the end ball's far half, 0.20, which was missed.) Only where lambda0 lies well
            // inside the sliver (kFanPlaneAngle already keeps it within a twentieth of it): where
            // the fan's normals stay off the ray's normal plane the discs hold only s_T, and the
            // rest of the segment takes the ray's part.
            const double r_end = seg.r[end == 0 ? 0 : 3];
            const bool pole_in_fan = std::fabs(eT) <= knobs::kFanSliver * lt * std::fabs(ea) / la;  // lambda0 / 2 in its first half
            if (!(close <= knobs::kChordPlaneOffset * r_end) || !pole_in_fan) return w;  // negated: NaN decides nothing
            w.decided = true;
            w.empty = false;
            w.lo = z - sq, w.hi = z + sq;
            return w;
        }
        w.decided = true;
        // The piece that ends at s_a runs from the chord's end on s_a's side of s_T; the other
        // from s_T to the chord's far end.
        const bool a_below = sa < sT;
        const double s_edge = edge_crossing(sa);
        const double lo = a_below ? z - sq : std::max(s_edge, z - sq), hi = a_below ? std::min(s_edge, z + sq) : z + sq;
        if (lo <= hi) w.empty = false, w.lo = lo, w.hi = hi;
        const double olo = a_below ? std::max(sT, z - sq) : z - sq, ohi = a_below ? z + sq : std::min(sT, z + sq);
        if (olo <= ohi) {
            w.has_other = true;
            w.other_lo = olo, w.other_hi = ohi;
            w.other_lo_is_cap = a_below && olo == sT;
            w.other_hi_is_cap = !a_below && ohi == sT;
        }
        return w;
    }
    // (And here too only with a sliver, as above.)
    if (!(eT * ea > 0.0) || !(fan_sliver(seg, end) > 0.0)) return w;  // negated: NaN decides nothing
    const double sT = z + offset_T(), sa = z + plane_offset(q, e, a);
    if (!std::isfinite(sT) || !std::isfinite(sa)) return w;
    w.decided = true;
    const double se = edge_crossing(sa);  // between s_T and s_a to first order
    const double lo = std::max(std::min(sT, se), z - sq), hi = std::min(std::max(sT, se), z + sq);
    if (!(lo <= hi)) return w;
    w.empty = false;
    w.lo = lo, w.hi = hi;
    w.lo_is_cap = sT <= se && lo == sT;
    w.hi_is_cap = sT > se && hi == sT;
    return w;
}

// d . p'(u) of the world segment (the ray's direction as given, per unit of world u), in
// double-double, and whether it is resolved from 0 (kWorldSlopeUlps): the z' that the
// frame's restricted cubics may have rounded away next to a normal plane. NaN (unresolved) where
// the world segment is unknown.
struct WorldSlope {
    exact::DD dt;    // d . p'(u)
    double dlen;     // |d|
    bool resolved;
    double zp() const { return dt.hi; }
};
inline WorldSlope slope_of(const exact::DDPoint& e) {
    WorldSlope ws{};
    double dp2 = 0.0, d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        ws.dt = ws.dt + e.d[k] * e.dp[k];
        dp2 += e.dp[k].hi * e.dp[k].hi;
        d2 += e.d[k].hi * e.d[k].hi;
    }
    ws.dlen = std::sqrt(d2);
    // Negated: NaN is not resolved.
    ws.resolved = std::fabs(ws.dt.hi) > knobs::kWorldSlopeUlps * DBL_EPSILON * std::sqrt(dp2 * d2);
    return ws;
}
inline WorldSlope world_slope(const LocalSegment& l, double u) {
    if (l.world == nullptr || l.ray == nullptr) return {{std::numeric_limits<double>::quiet_NaN(), 0.0}, 1.0, false};
    return slope_of(exact::dd_eval(*l.world, u, *l.ray));
}
// e . T at end `end` of the world segment (T = P1 - P0 or P3 - P2, e the ray's unit direction),
// from T's exact differences and their products with d in double-double: 0 where that does not
// place its sign (within 2^-96 of |d| |T|, the sums' rounding), NaN where the world segment is
// unknown.
inline double world_unit_end_slope(const LocalSegment& l, int end) {
    if (l.world == nullptr || l.ray == nullptr) return std::numeric_limits<double>::quiet_NaN();
    double mag = 0.0;
    const exact::DD v = control_slope(*l.world, l.ray->d, end == 0 ? 0 : 2, mag);
    const Vec3& d = l.ray->d;
    const double dt = v.hi + v.lo;
    if (!(std::fabs(dt) > 0x1p-96 * mag)) return dt == dt ? 0.0 : dt;  // NaN stays NaN
    return dt / length(d);
}
// Whether the world's slope ws at u (world_slope(l, u)) is within kInPlaneSlope of the hair's
// |p'(u)| |d|: the ray as good as in disc u's plane (false where the world segment is unknown).
inline bool world_slope_in_plane(const LocalSegment& l, double u, const WorldSlope& ws) {
    if (l.world == nullptr) return false;
    // Negated: NaN is not in plane.
    return !(std::fabs(ws.zp()) > knobs::kInPlaneSlope * length(l.world->tangent(u)) * ws.dlen);
}

// The sign of the world segment's z' = d . p'(u) throughout [ua, ub] (0 <= ua <= ub <= 1): +1 or
// -1 where double-double places it, 0 where it does not (or the world segment is unknown). z' / 3
// is the quadratic with Bernstein coefficients d . (P1 - P0), d . (P2 - P1), d . (P3 - P2), whose
// coefficients on [ua, ub] are its blossom at (ua, ua), (ua, ub), (ub, ub); all of one sign and
// clear of their rounding (below 2^-96 of the terms' magnitudes, some 30 double-double roundings
// with room to spare) certify the sign. Unlike world_slope's resolution (kWorldSlopeUlps, for the
// frame's W divided by z'), any slope counts whose sign this places: for the end sweep, whose
// offsets come from the world segment too. (A segment shrunk to 1e-6, P0 == P1 == P3, the ray
// 4.4e-17 rad off its discs' planes: z' = 1.3e-22 at u = 1, of one sign there, where 8 ulps of
// |d| |p'| are 5e-21.)
// d . (P_i+1 - P_i)'s quadratic (d . p' / 3) restricted to [ua, ub]: its Bernstein coefficients c
// there in double-double, and the size of the control slopes' terms (mag) for their rounding.
inline void slope_coefficients(const Segment& w, const Vec3& d, double ua, double ub, exact::DD (&c)[3], double& mag) {
    mag = 0.0;
    exact::DD g[3];
    for (int i = 0; i < 3; ++i) g[i] = control_slope(w, d, i, mag);
    auto one_minus = [](double u) {
        double h, e;
        exact::two_sum(1.0, -u, h, e);
        return exact::DD{h, e};
    };
    const exact::DD a = exact::dd(ua), b = exact::dd(ub), a1 = one_minus(ua), b1 = one_minus(ub);
    auto blossom = [&](const exact::DD& s, const exact::DD& s1, const exact::DD& t, const exact::DD& t1) {
        return s1 * t1 * g[0] + (s1 * t + s * t1) * g[1] + s * t * g[2];
    };
    c[0] = blossom(a, a1, a, a1), c[1] = blossom(a, a1, b, b1), c[2] = blossom(b, b1, b, b1);
}
inline int world_slope_sign(const LocalSegment& l, double ua, double ub) {
    if (l.world == nullptr || l.ray == nullptr || !(0.0 <= ua && ua <= ub && ub <= 1.0)) return 0;
    double mag = 0.0;
    exact::DD c[3];
    slope_coefficients(*l.world, l.ray->d, ua, ub, c, mag);
    const double err = 0x1p-96 * mag;
    int sign = 0;
    for (const exact::DD& v : c) {
        const int sv = v.hi > err ? 1 : (v.hi < -err ? -1 : 0);  // NaN: 0
        if (sv == 0 || (sign != 0 && sv != sign)) return 0;
        sign = sv;
    }
    return sign;
}

// world_slope_sign over [ua, ub] with the window halved where its coefficients do not place one
// sign (down to kSlopeSignDepth levels): the sign every piece places, or 0 where some piece places
// none or two pieces differ.
inline int world_slope_sign_over(const LocalSegment& l, double ua, double ub) {
    if (!(0.0 <= ua && ua <= ub && ub <= 1.0)) return 0;
    struct Piece {
        double a, b;
        int depth;
    };
    Piece stack[knobs::kSlopeSignDepth + 2];
    int top = 0, sign = 0;
    stack[top++] = {ua, ub, 0};
    while (top > 0) {
        const Piece q = stack[--top];
        const int s = world_slope_sign(l, q.a, q.b);
        if (s != 0) {
            if (sign != 0 && s != sign) return 0;
            sign = s;
            continue;
        }
        const double m = 0.5 * (q.a + q.b);
        if (q.depth >= knobs::kSlopeSignDepth || m == q.a || m == q.b) return 0;
        stack[top++] = {m, q.b, q.depth + 1};  // depth-first: at most one pending piece per level
        stack[top++] = {q.a, m, q.depth + 1};
    }
    return sign;
}

// Where the world's z' has one sign at ua and ub (ua < ub) but the other at its quadratic's
// vertex between them, that vertex's u (two roots of z' inside, which the signs at the ends do not
// show); NaN otherwise. The vertex from the Bernstein coefficients on [ua, ub] (in double-double,
// rounded to a u between them; any point where z''s placed sign is the other will do).
inline double world_slope_vertex_between(const LocalSegment& l, double ua, double ub, int s_ends) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (l.world == nullptr || l.ray == nullptr || !(0.0 <= ua && ua < ub && ub <= 1.0) || s_ends == 0) return nan;
    double mag = 0.0;
    exact::DD c[3];
    slope_coefficients(*l.world, l.ray->d, ua, ub, c, mag);
    // q(v) = c0 (1 - v)^2 + 2 c1 v (1 - v) + c2 v^2 turns where v = (c0 - c1) / (c0 - 2 c1 + c2).
    const exact::DD num = c[0] - c[1], den = num - (c[1] - c[2]);
    const double v = (num.hi + num.lo) / (den.hi + den.lo);
    if (!(v > 0.0 && v < 1.0)) return nan;  // negated: NaN too
    const double uv = ua + v * (ub - ua);
    if (!(uv > ua && uv < ub) || world_slope_sign(l, uv, uv) != -s_ends) return nan;
    return uv;
}

// d . p''(end) of the world segment at end 0 or 1 (per unit of world u squared).
inline double world_curvature_slope(const LocalSegment& l, int end) {
    const Segment& w = *l.world;
    const Vec3 pp = end == 0 ? 6.0 * (w.p[0] - 2.0 * w.p[1] + w.p[2]) : 6.0 * (w.p[1] - 2.0 * w.p[2] + w.p[3]);
    return dot(l.ray->d, pp);
}

// The root of the world's z' nearest end `end`, as its offset v from that end into the segment (u
// = v at end 0, 1 - v at end 1; negative: outside), NaN where z' has no real root: z' is a
// quadratic in u whose Bernstein coefficients are d . (P_{i+1} - P_i) (control_slope, exact
// differences, products in double-double); about the end it is c0 + c1 v + c2 v^2, and the root of
// least magnitude is 2 c0 / (-c1 -+ sqrt(c1^2 - 4 c0 c2)) (the sign that adds, no cancellation).
// Newton's step from the end, -c0 / c1, is its first order, which is far off where c1 (z'') nearly
// vanishes with c0 (a nearly straight segment whose end tangent is 2e-9 long across the ray: the
// step went to u = 0.5, where the root is at 4e-9, and the ball there had its chord taken).
inline double world_slope_root_near_end(const LocalSegment& l, int end) {
    if (l.world == nullptr || l.ray == nullptr) return std::numeric_limits<double>::quiet_NaN();
    double mag = 0.0;
    const exact::DD g0 = control_slope(*l.world, l.ray->d, 0, mag), g1 = control_slope(*l.world, l.ray->d, 1, mag),
                    g2 = control_slope(*l.world, l.ray->d, 2, mag);
    const exact::DD& ge = end == 0 ? g0 : g2;
    const exact::DD two = exact::dd(2.0), c1dd = two * (g1 - ge), c2dd = g0 - two * g1 + g2;
    // The discriminant in double-double: c2 can hold a part far below c0 c1's (a root 4e-9 from
    // end 0 seen from end 1: c1^2 = 4 c0 c2 in double).
    const exact::DD disc = c1dd * c1dd - exact::dd(4.0) * ge * c2dd;
    const double c0 = ge.hi + ge.lo, c1 = c1dd.hi + c1dd.lo;
    const double root = std::sqrt(disc.hi + disc.lo);  // NaN: no real root
    const double q = c1 >= 0.0 ? -c1 - root : -c1 + root;
    return q == 0.0 ? std::numeric_limits<double>::quiet_NaN() : 2.0 * c0 / q;
}

inline int world_w_sign_at_slope_root(const LocalSegment& l, double u);  // below
// Where the world's z' has a root inside end `end` of the segment by less than u's resolution there
// (1 - u0 rounds to 1; gated as the end rule of range_intervals_clipped, which sweeps the discs
// between that root and the end from the end disc's crossing towards sign(W(u0) z'(end))
// infinity): the side (+1, -1) of the ball's chord that the discs before the root carry the ray's
// point out to, z' of the other sign there; 0 where no such root is placed or W's sign at it is
// not. A piece of N reaching that end ends there at that chord end, not at the frame's W / z', which
// cannot see the root.
inline int pole_inside_end_side(const LocalSegment& l, int end) {
    if (l.world == nullptr || l.ray == nullptr) return 0;
    const double te = end == 0 ? 0.0 : 1.0;
    // The root first (three control slopes, cheap): it almost never lies so close to the end.
    const double v0 = world_slope_root_near_end(l, end);
    const double du = end == 0 ? -v0 : v0;
    const bool inside = end == 0 ? du < 0.0 : du > 0.0;  // false for NaN
    if (!(inside && te - du == te)) return 0;
    const WorldSlope ws = world_slope(l, te);
    if (!(ws.resolved || (ws.dt.hi != 0.0 && world_curvature_slope(l, end) != 0.0 && world_slope_sign(l, te, te) != 0))) return 0;
    const int w0 = world_w_sign_at_slope_root(l, te);
    if (w0 == 0) return 0;
    return (w0 > 0) == (ws.zp() > 0.0) ? -1 : 1;
}

// Whether the discs next to end `end` turn against the ray's direction at all: the world's
// d . p''(end) or d . p''' not 0 (false where the world segment is unknown). Both 0: a planar
// segment and a ray normal to its plane, every disc containing the ray's direction.
// From the control points' differences in double-double (exact) and their dot products with d
// (to 2^-104 of their terms): in double, P3 - 3 P2 + 3 P1 - P0 rounds 3 P2 and 3 P1, and a
// straight segment along z folding back (P1 == P2, P3 == P0 at x = -29.87) had d . p''' of
// rounding for a ray across it, "tilted" discs, and its ends' chords were dropped.
inline bool discs_tilted_next_to_end(const LocalSegment& l, int end) {
    if (l.world == nullptr || l.ray == nullptr) return false;
    const Segment& w = *l.world;
    const Vec3& d = l.ray->d;
    exact::DD second = exact::dd(0.0), third = exact::dd(0.0);
    double mag = 0.0;
    for (int k = 0; k < 3; ++k) {
        const auto c = [&](int i) { return exact::dd(k == 0 ? w.p[i].x : k == 1 ? w.p[i].y : w.p[i].z); };
        const exact::DD b01 = c(1) - c(0), b12 = c(2) - c(1), b23 = c(3) - c(2);  // exact
        const exact::DD dk = exact::dd(k == 0 ? d.x : k == 1 ? d.y : d.z);
        second = second + dk * (end == 0 ? b12 - b01 : b23 - b12);
        third = third + dk * ((b23 - b12) - (b12 - b01));
        mag += std::fabs(dk.hi) * (std::fabs(b01.hi) + std::fabs(b12.hi) + std::fabs(b23.hi));
    }
    const double tiny = 0x1p-104 * mag;  // the double-double rounding of the sums
    return !(std::fabs(second.hi) <= tiny) || !(std::fabs(third.hi) <= tiny);  // NaN: tilted, as before
}

// Where the ray crosses the plane of disc u (of the segment), as the offset s - z of the crossing
// from p(u) along the ray, from the world segment in double-double: with q = p(u) - o, T = p'(u)
// and d the ray's direction as given, the offset is ((q.T)(d.d) - (q.d)(d.T)) / ((d.T) |d|), free
// of the frame's rounding of W and of what a narrow restriction loses of z' and W. NaN where the
// world segment is unknown or d.T is not resolved from 0 (the ray parallel to the disc).
// (q.T)(d.d) - (q.d)(d.T) at the point e of the world segment, in double-double; dt = d.T.
inline exact::DD plane_offset_numerator(const exact::DDPoint& e, const exact::DD& dt) {
    exact::DD qt, qd, dd2;
    for (int k = 0; k < 3; ++k) {
        qt = qt + e.w[k] * e.dp[k];
        qd = qd + e.w[k] * e.d[k];
        dd2 = dd2 + e.d[k] * e.d[k];
    }
    return qt * dd2 - qd * dt;
}
// sign_placed: world_slope_sign has placed d.T's sign at u (then any d.T != 0 will do).
inline double world_disc_offset(const LocalSegment& l, double u, bool sign_placed = false) {
    if (l.world == nullptr || l.ray == nullptr) return std::numeric_limits<double>::quiet_NaN();
    const exact::DDPoint e = exact::dd_eval(*l.world, u, *l.ray);
    const WorldSlope ws = slope_of(e);
    if (!ws.resolved && !(sign_placed && ws.dt.hi != 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const exact::DD num = plane_offset_numerator(e, ws.dt);
    return (num.hi + num.lo) / (ws.zp() * ws.dlen);
}
// The offset wherever double-double places z''s sign at u (world_slope_sign), not only where
// world_slope resolves it.
inline double world_disc_offset_placed(const LocalSegment& l, double u) {
    return world_disc_offset(l, u, world_slope_sign(l, u, u) != 0);
}
// The same for end disc `end` (0: u = 0, 1: u = 1).
// Wherever double-double places z''s sign there (world_slope_sign), not only where world_slope
// resolves it: the offset is the world's either way. (Next to a near-fanned end 0, tangent 1.1e-5,
// a root of z' 6.9e-22 of u inside it: end disc 0's crossing, 14 r out, unresolved, left the
// one-sided sweep of the discs between the end and the root to the frame's W / z' there, which
// put it inside the chord: an interval of 0.7 r invented.)
inline double end_disc_offset(const LocalSegment& l, int end) { return world_disc_offset_placed(l, end == 0 ? 0.0 : 1.0); }
// Whether the world segment has the ray cross the plane of disc t (local t of the range) inside
// that disc (offset_in_disc against the frame's D there): false where the offset is unresolved
// (NaN) or the ray misses ball t. sign_placed: as world_disc_offset's (world_slope_sign has
// placed z''s sign there); off: the offset, where wanted.
inline bool world_point_in_disc(const SubRange& sr, const Polys& p, double t, bool sign_placed = false,
                                double* off = nullptr) {
    const double d = p.D(t), o = world_disc_offset(sr.l, sr.u_of(t), sign_placed);
    if (off) *off = o;
    return d > 0.0 && o == o && offset_in_disc(o, std::sqrt(d), world_offset_reach(sr.l, sr.u_of(t)));
}

// The same wherever double-double places z''s sign at t (world_slope_sign), not only where
// world_slope resolves it.
inline bool world_point_in_disc_placed(const SubRange& sr, const Polys& p, double t, double* off = nullptr) {
    const double u = sr.u_of(t);
    return world_point_in_disc(sr, p, t, world_slope_sign(sr.l, u, u) != 0, off);
}

// The world's rim between local t_in, whose point the world puts inside its disc, and t_out,
// whose point it puts outside: the last point found inside by halving between them (at most
// kSlopeRootHalvings; the offsets wherever double-double places z''s sign), and its offset. False
// where t_in's point is not inside (nothing is bracketed).
inline bool world_rim_between(const SubRange& sr, const Polys& p, double t_in, double t_out, double& t_rim, double& off_rim) {
    double off_in = 0.0, off = 0.0;
    if (!world_point_in_disc_placed(sr, p, t_in, &off_in)) return false;
    double a = t_in, b = t_out;
    halve_on_sign(a, b, 1, knobs::kSlopeRootHalvings, [&](double m) {
        if (!world_point_in_disc_placed(sr, p, m, &off)) return -1;
        off_in = off;
        return 1;
    });
    t_rim = a, off_rim = off_in;
    return true;
}

// Narrows [a, b] (either order) about a root of the world's z', whose sign is sa at a and the
// other at b, by halving (kSlopeRootHalvings) while world_slope_sign places the midpoint's sign.
// a and b may be in a range's local t, which to_u maps to the segment's u (the halving is then in
// t, as its caller's other searches are).
template <class ToU>
void bracket_slope_root(const LocalSegment& l, int sa, double& a, double& b, ToU to_u) {
    halve_on_sign(a, b, sa, knobs::kSlopeRootHalvings, [&](double m) {
        const double um = to_u(m);
        return world_slope_sign(l, um, um);
    });
}
inline void bracket_slope_root(const LocalSegment& l, int sa, double& a, double& b) {
    bracket_slope_root(l, sa, a, b, [](double u) { return u; });
}

// The side of the discs' centres (+1: s above the centre, -1: below; 0 undecided) on which the
// world's crossing of the discs leaves them, going from local t_in of the range, whose point the
// world puts inside its disc, towards t_out, whose point it puts outside: the offset at the world's
// rim between them (world_rim_between). Where the crossing runs across the centre on the way (the
// discs turning through the ray's direction), that side is not the one t_in's offset lies on.
// Only as far as a root of the world's z' between them (placed signs of z' differing at t_in and
// t_out: bracketed by halving, kSlopeRootHalvings): there the offset runs off to infinity, and
// beyond it the discs bring the crossing back from the other side, where a halving over the whole
// stretch can land (a rim root 2.1e-9 of u past a root of z' next to a near-fanned end 1, its
// point 5e-6 of the half chord inside, had the far side: a gap of 2.1e-4 covered).
inline int world_exit_side(const SubRange& sr, const Polys& p, double t_in, double t_out, double* t_rim_out = nullptr) {
    const double u_in = sr.u_of(t_in);
    const auto to_u = [&](double t) { return sr.u_of(t); };
    const int s_in = world_slope_sign(sr.l, u_in, u_in);
    if (const int s_out = world_slope_sign(sr.l, sr.u_of(t_out), sr.u_of(t_out)); s_in != 0 && s_out != 0 && s_in != s_out) {
        double a = t_in, b = t_out;
        bracket_slope_root(sr.l, s_in, a, b, to_u);
        t_out = a;  // the last point found on t_in's side of the root
    }
    auto inside = [&](double t) { return world_point_in_disc_placed(sr, p, t); };
    if (inside(t_out)) return 0;
    // The nearest exit from t_in: out from it by doubling steps (kExitSearchSteps, from 2^-60 of
    // the stretch) to the first point outside, then the halving between. The ends' placed signs of
    // z' above miss a pair of its roots between them (z' < 0 at both, > 0 between), and a halving
    // over the whole stretch can land on a rim beyond them (next to an end 0 of tangent 8.7e-7, a
    // rim root 2e-6 of u past a root of z', where the crossing leaves the discs through the
    // chord's far end: the halving landed on the rim before that root, on the near end's side, an
    // exit 0.15 early). The crossing runs off to infinity before a root of z', outside every disc:
    // the first point outside lies on t_in's side of it.
    // So does a step whose placed sign of z' is not t_in's (where t_out's is t_in's again: two
    // roots between): the first point outside lies before the root the step passed, where the
    // crossing runs off to infinity (P0 == P3, end 0 tangent 2.4e-10, a root of z' at u = 2/3 -
    // 1e-13: the steps from a rim root 2.7e-9 of u past it passed over the discs' outside stretch
    // about the root, 1.6e-10 wide, and the rim found on its other side, at the entry next to
    // u = 0, had the chord's other end: a gap of 1.5e-6 invented between two of the pieces).
    double t_last_in = t_in, t_first_out = t_out;
    for (int k = 0; k < knobs::kExitSearchSteps; ++k) {
        const double t = t_in + (t_out - t_in) * std::ldexp(1.0, k - knobs::kExitSearchSteps);
        if (const int st = s_in != 0 ? world_slope_sign(sr.l, sr.u_of(t), sr.u_of(t)) : 0; st != 0 && st != s_in) {
            double a = t_last_in, b = t;
            bracket_slope_root(sr.l, s_in, a, b, to_u);
            t_first_out = a;
            break;
        }
        if (!inside(t)) {
            t_first_out = t;
            break;
        }
        t_last_in = t;
    }
    double t_rim = 0.0, off_in = 0.0;
    if (!world_rim_between(sr, p, t_last_in, t_first_out, t_rim, off_in)) return 0;
    if (t_rim_out) *t_rim_out = t_rim;
    return off_in > 0.0 ? 1 : (off_in < 0.0 ? -1 : 0);
}

// s where the ray crosses the plane of an end disc (a piece that reaches u = 0 or 1 with N < 0
// there): z + W / z' at the end, with W and z' from the world segment's end tangent (P1 - P0 or
// P3 - P2) rather than from the sub-range's cubics, whose derivatives a narrow restriction has
// rounded away (a ray nearly parallel to the end disc, clipped to 4e-10 of u next to it, put the
// crossing 1.4e-4 off). Falls back to s_frame where the world segment is unknown or the tangent
// is not resolved. In double (plane_offset) where the ray is clearly off parallel to the end disc
// (kEndPlaneSlope), in double-double (end_disc_offset) within it, where the double's
// cancellation in e.T and in its numerator grows as 1 / |e.T| (next to a near-fanned end 0, the
// ray within 1e-12 of parallel to its disc: 1.2e-3 off, an exit 50 tol late).
inline double s_at_end_disc(const LocalSegment& l, int end, double s_frame) {
    if (l.world == nullptr || l.ray == nullptr) return s_frame;
    const Segment& seg = *l.world;
    const Ray& ray = *l.ray;
    const Vec3 T = end == 0 ? seg.p[1] - seg.p[0] : seg.p[3] - seg.p[2];
    const Vec3 q = (end == 0 ? seg.p[0] : seg.p[3]) - ray.o;
    const Vec3 e = unit_direction(ray.d);
    double off = plane_offset(q, e, T);
    if (!(std::fabs(dot(e, T)) > knobs::kEndPlaneSlope * length(T))) {  // negated: NaN too
        const double dd = end_disc_offset(l, end);
        if (dd == dd) off = dd;
    }
    // The frame's s stands where the world's is no better: a tangent too short to tell (T ~ 0,
    // e.T = 0 gives no finite offset) or a NaN.
    if (!std::isfinite(off)) return s_frame;
    return l.z(end == 0 ? 0.0 : 1.0) + off;
}

// The sign of W at u (the side of disc u's plane the ray line passes, as the frame's W counts
// it) from the world segment in double-double: the numerator of world_disc_offset, which has W's
// sign whatever d.T (the frame scales W by |d|^2 and the range's width, both positive). 0 where
// the world segment is unknown or the numerator is 0.
inline int world_w_sign(const LocalSegment& l, double u) {
    if (l.world == nullptr || l.ray == nullptr) return 0;
    const exact::DDPoint e = exact::dd_eval(*l.world, u, *l.ray);
    const exact::DD num = plane_offset_numerator(e, slope_of(e).dt);
    const double v = num.hi + num.lo;
    return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

// The sign of W at the root of the world's z' = d . p'(u) next to u, a double within a small step
// of that root (which u's resolution may not hold: a root 2.7e-17 inside end 1 rounds to u = 1):
// W and z' at u from the world segment (world_w_sign's numerator and d . p'(u), in
// double-double), moved to the root by Newton's step on z' to first order, W(u0) = W(u) - du W'(u)
// with du = z'(u) / z''(u). Where W has a root of its own between u and that of z' (the ray in
// an end disc's plane to 1e-18 and parallel to a disc 1e-17 of u inside the end), W(u)'s sign is
// the other one: the sweeps about the root of z' ran towards the wrong end of the chord (an exit
// 2.8e-3 late next to a near-fanned end 1). 0 where the step's remainder and roundings leave the
// sign open; world_w_sign's where z'' is 0 or not finite (no step to make).
// world_w_at_slope_root gives the value behind that sign: W's world numerator at the root, (q.T)(d.d)
// - (q.d)(d.T) (|d|^2 times the frame's W per unit of world u), and what it may be off by (err;
// infinite where the world segment is unknown); world_w_sign_at_slope_root, below it, the sign.
struct RootW {
    double v, err;
};
// p(u) - o, p'(u) (from a double-double evaluation e at u, rounded), p''(u) and p''' of the world
// segment w, in double: for the bounds on W's numerator's derivatives below.
struct WorldJet {
    Vec3 q, T, Tp, Tpp;
};
inline WorldJet world_jet(const Segment& w, const exact::DDPoint& e, double u) {
    const Vec3 a = w.p[2] - 2.0 * w.p[1] + w.p[0], b = w.p[3] - 2.0 * w.p[2] + w.p[1];
    return {{e.w[0].hi, e.w[1].hi, e.w[2].hi}, {e.dp[0].hi, e.dp[1].hi, e.dp[2].hi}, 6.0 * ((1.0 - u) * a + u * b), 6.0 * (b - a)};
}
inline RootW world_w_at_slope_root(const LocalSegment& l, double u) {
    if (l.world == nullptr || l.ray == nullptr) return {0.0, kInfinity};
    const Segment& w = *l.world;
    const Vec3& d = l.ray->d;
    const exact::DDPoint e = exact::dd_eval(w, u, *l.ray);
    const exact::DD dt = slope_of(e).dt;
    const exact::DD num = plane_offset_numerator(e, dt);
    const auto [q, T, Tp, Tpp] = world_jet(w, e, u);
    const double zp = dt.hi + dt.lo, zpp = dot(d, Tp), dd2 = dot(d, d);
    if (!(std::isfinite(zpp) && zpp != 0.0)) return {num.hi + num.lo, 0.0};  // world_w_sign's
    const double du = zp / zpp;
    // W's numerator (q.T)(d.d) - (q.d)(d.T) and its derivative in u.
    const double num_p = (dot(T, T) + dot(q, Tp)) * dd2 - zp * zp - dot(q, d) * zpp;
    const double v = (num.hi + num.lo) - du * num_p;
    // What v may be off by: the numerator's second derivative over the step (|num''| <= (6 |T|
    // |T'| + 2 |q| |T''|) |d|^2, doubled for T and q moving by the step), the root's own
    // second-order place (du^2 |z'''| / |z''| of u, times |num'|), the double-double numerator's
    // rounding, and the step's (du off by a few ulps of |d| |T'| / |z''| relative, the product
    // rounded).
    const double nq = length(q), nT = length(T), nTp = length(Tp), nTpp = length(Tpp), nd = std::sqrt(dd2);
    const double rem = du * du * ((6.0 * nT * nTp + 2.0 * nq * nTpp) * dd2 + std::fabs(num_p) * nd * nTpp / std::fabs(zpp));
    const double rounding = 0x1p-96 * 4.0 * nq * nT * dd2 +
                            16.0 * DBL_EPSILON * std::fabs(du) *
                                (((nT * nT + nq * nTp) * dd2 + zp * zp + nq * nd * std::fabs(zpp)) + std::fabs(num_p) * nd * nTp / std::fabs(zpp));
    return {v, rem + rounding};
}
inline int world_w_sign_at_slope_root(const LocalSegment& l, double u) {
    const RootW w = world_w_at_slope_root(l, u);
    return w.v > w.err ? 1 : (w.v < -w.err ? -1 : 0);  // NaN: 0
}

// Whether the world segment keeps W clear of 0, of one sign, over [ua, ub] where the ray's direction
// lies in every disc's plane there (the world's d . p' exactly 0 at both ends: a planar segment and a
// ray normal to its plane), so that the ray lies in none of those discs' planes: W's least size,
// found by golden-section search on its double-double value (the part is a cluster of the frame's
// W, within its noise), less what W can dip below that over the part where it is certainly convex
// there (its slope at the least point times the part's width), and the rounding. False where the
// world segment is unknown or W's ends differ in sign or are 0. (A planar segment, r = 1.23, the ray along its normal: (p - o).p'
// comes within 2.3e-17 of 0 at u = 0.832 without reaching it, and the cluster's ball chord was
// reported, a lone exit where the solid is missed.)
// Whether (p - o) . M, M = R |d|^2 - d (d . R), R = p' / (u^k0 (1 - u)^k1) (world_w_clear_over's
// numerator), has all its Bernstein coefficients on [ua, ub] of sign `sign` and clear of their
// rounding (2^-96 of their terms, some dozens of double-double roundings with room): then it has
// that sign throughout. From the blossoms of p - o and of M at ua and ub, in double-double.
// The blossom of a vector Bernstein polynomial of degree n <= 3 (control points c) at the n
// arguments args, in double-double (de Casteljau with one argument per level).
inline void dd_blossom(const exact::DD (*c)[3], int n, const double* args, exact::DD* out) {
    exact::DD v[4][3];
    for (int i = 0; i <= n; ++i)
        for (int k = 0; k < 3; ++k) v[i][k] = c[i][k];
    for (int level = 0; level < n; ++level) {
        double oh, ol;
        exact::two_sum(1.0, -args[level], oh, ol);
        const exact::DD om{oh, ol}, t = exact::dd(args[level]);
        for (int i = 0; i < n - level; ++i)
            for (int k = 0; k < 3; ++k) v[i][k] = om * v[i][k] + t * v[i + 1][k];
    }
    for (int k = 0; k < 3; ++k) out[k] = v[0][k];
}
// R = p' / (u^k0 (1 - u)^k1) of segment w (k0 + k1 <= 2): p' = 3 (a (1 - u)^2 + 2 b u (1 - u) +
// c u^2) with a = P1 - P0, b = P2 - P1, c = P3 - P2, where a = 0 for k0 > 0 and c = 0 for k1 > 0;
// its Bernstein control points (degree 2 - k0 - k1) in double-double from the exact differences.
struct ReducedSlope {
    exact::DD c[3][3];
    int degree;
};
inline ReducedSlope reduced_slope(const Segment& w, int k0, int k1) {
    using exact::DD;
    ReducedSlope R{};
    R.degree = 2 - k0 - k1;
    const DD three = exact::dd(3.0), six = exact::dd(6.0);
    for (int k = 0; k < 3; ++k) {
        const DD a = exact::dd(w.p[1][k]) - exact::dd(w.p[0][k]), b = exact::dd(w.p[2][k]) - exact::dd(w.p[1][k]),
                 c = exact::dd(w.p[3][k]) - exact::dd(w.p[2][k]);
        if (k0 == 0 && k1 == 0) R.c[0][k] = three * a, R.c[1][k] = three * b, R.c[2][k] = three * c;
        else if (k0 == 1 && k1 == 0) R.c[0][k] = six * b, R.c[1][k] = three * c;
        else if (k0 == 0 && k1 == 1) R.c[0][k] = three * a, R.c[1][k] = six * b;
        else if (k0 == 2) R.c[0][k] = three * c;
        else if (k1 == 2) R.c[0][k] = three * a;
        else R.c[0][k] = six * b;
    }
    return R;
}
inline bool world_numerator_clear(const Segment& w, const Ray& ray, double ua, double ub, int k0, int k1, int sign,
                                  double margin = 0.0) {
    using exact::DD;
    const Vec3& d = ray.d;
    DD P[4][3];  // p - o's control points
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) P[i][k] = exact::dd(w.p[i][k]) - exact::dd(ray.o[k]);
    const ReducedSlope R = reduced_slope(w, k0, k1);
    const auto& Rc = R.c;
    const int m = R.degree;
    DD Q[4][3], M[3][3];
    for (int i = 0; i <= 3; ++i) {
        const double args[3] = {i >= 3 ? ub : ua, i >= 2 ? ub : ua, i >= 1 ? ub : ua};
        dd_blossom(P, 3, args, Q[i]);
    }
    DD dd2;
    for (int k = 0; k < 3; ++k) dd2 = dd2 + exact::dd(d[k]) * exact::dd(d[k]);
    double mag_m = 0.0;
    for (int j = 0; j <= m; ++j) {
        const double args[2] = {j >= 2 ? ub : ua, j >= 1 ? ub : ua};
        DD Rj[3];
        dd_blossom(Rc, m, args, Rj);
        DD dR;
        for (int k = 0; k < 3; ++k) dR = dR + exact::dd(d[k]) * Rj[k];
        for (int k = 0; k < 3; ++k) {
            M[j][k] = Rj[k] * dd2 - exact::dd(d[k]) * dR;
            mag_m = std::max(mag_m, std::fabs(Rj[k].hi) * 2.0 * dd2.hi);
        }
    }
    // The blossoms' rounding is that of the unrestricted control points' sizes.
    double mag_q = 0.0;
    for (int i = 0; i <= 3; ++i)
        for (int k = 0; k < 3; ++k) mag_q = std::max(mag_q, std::max(std::fabs(Q[i][k].hi), std::fabs(P[i][k].hi)));
    for (int j = 0; j <= m; ++j)
        for (int k = 0; k < 3; ++k) mag_m = std::max(mag_m, std::fabs(Rc[j][k].hi) * 2.0 * dd2.hi);
    const double err = 0x1p-96 * 64.0 * mag_q * mag_m;
    static constexpr double kBinom[6][6] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}, {1, 5, 10, 10, 5, 1}};
    for (int l = 0; l <= 3 + m; ++l) {
        DD c;
        for (int i = std::max(0, l - m); i <= std::min(3, l); ++i) {
            const int j = l - i;
            DD qm;
            for (int k = 0; k < 3; ++k) qm = qm + Q[i][k] * M[j][k];
            const double weight = kBinom[3][i] * kBinom[m][j];  // over C(3 + m, l), below
            c = c + exact::dd(weight) * qm;
        }
        const double cl = (c.hi + c.lo) / kBinom[3 + m][l];
        if (!(sign * cl > err + margin)) return false;  // NaN: false
    }
    return true;
}
inline bool world_w_clear_over(const LocalSegment& l, double ua, double ub) {
    if (l.world == nullptr || l.ray == nullptr || !(ua < ub)) return false;
    const Segment& w = *l.world;
    const Vec3& d = l.ray->d;
    // Where the part begins at end 0 with P1 == P0 (or ends at end 1 with P2 == P3), p' vanishes
    // there with W's numerator, and the discs' planes are those of p' with that factor divided out
    // (the limit reading: disc 0's plane is normal to the first nonzero difference): the search
    // and its bound are made on R = p' / (u^k0 (1 - u)^k1) instead, whose numerator keeps its size
    // at the end. (A straight segment, P0 == P1 == P2, the ray along its discs 1.1e-16 past end
    // disc 0's plane: the numerator's 0 at u = 0 declined the part, and a chord of 0.25 was
    // invented.) R = 3 (a (1 - u)^2 + 2 b u (1 - u) + c u^2) with the factors divided out of it.
    int k0 = 0, k1 = 0;
    if (ua == 0.0 && w.p[1] == w.p[0]) k0 = w.p[2] == w.p[1] ? 2 : 1;
    if (ub == 1.0 && w.p[3] == w.p[2]) k1 = w.p[2] == w.p[1] ? 2 : 1;
    if (k0 + k1 > 2) return false;  // all four points one: no plane at all
    const bool reduced = k0 + k1 > 0;
    const ReducedSlope Rs = reduced_slope(w, k0, k1);  // R's control points (reduced_slope)
    auto num_at = [&](double u, exact::DDPoint* out = nullptr) {
        exact::DDPoint e = exact::dd_eval(w, u, *l.ray);
        if (reduced) {  // R(u): its blossom at (u, ..., u)
            const double args[2] = {u, u};
            dd_blossom(Rs.c, Rs.degree, args, e.dp);
        }
        if (out) *out = e;
        const exact::DD n = plane_offset_numerator(e, slope_of(e).dt);
        return n.hi + n.lo;
    };
    exact::DDPoint ea, eb;
    const double fa = num_at(ua, &ea), fb = num_at(ub, &eb);
    const WorldSlope wa = slope_of(ea), wb = slope_of(eb);
    if (!(wa.dt.hi == 0.0 && wa.dt.lo == 0.0 && wb.dt.hi == 0.0 && wb.dt.lo == 0.0)) return false;
    const int sign = fa > 0.0 ? 1 : (fa < 0.0 ? -1 : 0);
    if (sign == 0 || !(sign * fb > 0.0)) return false;  // NaN: false
    constexpr double kGolden = 0.6180339887498949;
    double a = ua, b = ub, least = std::min(sign * fa, sign * fb), u_least = sign * fa <= sign * fb ? ua : ub;
    double c = b - kGolden * (b - a), e = a + kGolden * (b - a), fc = sign * num_at(c), fe = sign * num_at(e);
    for (int k = 0; k < 80 && c < e; ++k) {
        if (fc < least) least = fc, u_least = c;
        if (fe < least) least = fe, u_least = e;
        if (fc <= fe) b = e, e = c, fe = fc, c = b - kGolden * (b - a), fc = sign * num_at(c);
        else a = c, c = e, fc = fe, e = a + kGolden * (b - a), fe = sign * num_at(e);
    }
    if (fc < least) least = fc, u_least = c;
    if (fe < least) least = fe, u_least = e;
    // Below the least value found, W can dip only by its slope there times the part's width where
    // it is convex over the part (then it lies above its tangent). With q = p - o, T = p' and R
    // the planes' normal (R = T unless reduced): num = (q.R) |d|^2 - (q.d)(d.R), num' = (T.R +
    // q.R') |d|^2 - (d.T)(d.R) - (q.d)(d.R'), num'' = (T'.R + 2 T.R' + q.R'') |d|^2 - (d.T')(d.R)
    // - 2 (d.T)(d.R') - (q.d)(d.R''), and the third derivative at most 2 (|T''| |R| + 3 |T'| |R'|
    // + 3 |T| |R''|) |d|^2 (p is cubic, R at most quadratic), doubled for T and R moving over the
    // part; in double, with a few ulps of their terms for their rounding, plus the double-double
    // rounding of the values.
    exact::DDPoint ep;
    num_at(u_least, &ep);
    const auto [q, T, Tp, Tpp] = world_jet(w, reduced ? exact::dd_eval(w, u_least, *l.ray) : ep, u_least);
    Vec3 R = T, Rp = Tp, Rpp = Tpp;
    if (reduced) {  // R is linear or constant: R' its control points' difference, R'' = 0
        R = Vec3{ep.dp[0].hi, ep.dp[1].hi, ep.dp[2].hi};
        Rp = Rs.degree == 1 ? Vec3{Rs.c[1][0].hi - Rs.c[0][0].hi, Rs.c[1][1].hi - Rs.c[0][1].hi, Rs.c[1][2].hi - Rs.c[0][2].hi}
                            : Vec3{0, 0, 0};
        Rpp = Vec3{0, 0, 0};
    }
    const double dd2 = dot(d, d), dT = dot(d, T), dR = dot(d, R), nq = length(q), nT = length(T), nTp = length(Tp),
                 nTpp = length(Tpp), nR = length(R), nRp = length(Rp), nRpp = length(Rpp);
    const double slope = std::fabs((dot(T, R) + dot(q, Rp)) * dd2 - dT * dR - dot(q, d) * dot(d, Rp)) +
                         16.0 * DBL_EPSILON * (nT * nR + nq * nRp) * dd2;
    const double curv = sign * ((dot(Tp, R) + 2.0 * dot(T, Rp) + dot(q, Rpp)) * dd2 - dot(d, Tp) * dR - 2.0 * dT * dot(d, Rp) -
                                dot(q, d) * dot(d, Rpp));
    const double curv_err = 32.0 * DBL_EPSILON * (nTp * nR + 2.0 * nT * nRp + nq * nRpp) * dd2;
    const double width = ub - ua;
    const double third = 4.0 * (nTpp * nR + 3.0 * nTp * nRp + 3.0 * nT * nRpp) * dd2;
    const double dip = slope * width + 0x1p-90 * nq * nR * dd2;
    if (curv - curv_err - third * width > 0.0 && least > dip) return true;  // false for NaN
    // Not certainly convex there (the numerator monotone up from an end, say: a straight segment's
    // is a + b u^3 next to its zero tangent), or not clear by that bound: the numerator's own
    // Bernstein coefficients on the part, q . M with M = R |d|^2 - d (d . R) (degree 3 + that of
    // R), all of its sign and clear of their rounding.
    return world_numerator_clear(w, *l.ray, ua, ub, k0, k1, sign);
}

// The world's W numerator, (p - o) . (p' |d|^2 - d (d . p')), in its power basis about end `end`
// of the segment in double-double: W = w0 + w1 v + ... + w5 v^5 (v the distance in u from the
// end), each w_k from exact differences of the control points and the ray's origin, so that it is
// resolved to its own size (2^-96 of its terms' magnitudes, err), not to the unrestricted control
// points' as the Bernstein coefficients of world_numerator_clear are: next to an end where W is
// ~1e-23 (the ray 1e-15 off the end's centre, the end's tangent 1e-8) those are all noise.
// clear(e0, e1, sign): whether W has that sign on the whole of v in [e0, e1] (u = v at end 0, u =
// 1 - v at end 1), by a quadratic lower bound of sign * W there (each higher term and every error
// folded into its v^2 coefficient at their least over the interval; see clear) staying above 0
// (or a margin). Built once per end, tested for as many pieces as a halving needs (pieces
// reaching the end, e0 = 0, and the inner halves it leaves next to them).
struct WAboutEnd {
    double w[6], err[6];  // about the end, in the reversed segment's u for end 1 (W's sign flipped)
    int flip = 1;         // 1 at end 0, -1 at end 1
    bool clear(double e0, double e1, int sign, double margin = 0.0) const;  // sign * W > margin there
    bool clear(double e, int sign) const { return clear(0.0, e, sign); }
};
inline WAboutEnd world_w_about_end(const Segment& seg, const Ray& ray, int end) {
    using exact::DD;
    WAboutEnd out;
    const Segment w = end == 0 ? seg : seg.reversed();
    out.flip = end == 0 ? 1 : -1;  // reversed, p' and so W change sign
    DD X[4][3];  // p(v) - o = X0 + X1 v + X2 v^2 + X3 v^3
    for (int k = 0; k < 3; ++k) {
        const DD d10 = exact::dd(w.p[1][k]) - exact::dd(w.p[0][k]), d21 = exact::dd(w.p[2][k]) - exact::dd(w.p[1][k]),
                 d32 = exact::dd(w.p[3][k]) - exact::dd(w.p[2][k]);  // exact
        X[0][k] = exact::dd(w.p[0][k]) - exact::dd(ray.o[k]);        // exact
        X[1][k] = exact::dd(3.0) * d10;
        X[2][k] = exact::dd(3.0) * (d21 - d10);
        X[3][k] = d32 - exact::dd(2.0) * d21 + d10;
    }
    DD dd2;
    for (int k = 0; k < 3; ++k) dd2 = dd2 + exact::dd(ray.d[k]) * exact::dd(ray.d[k]);
    DD G[3][3];  // p'(v) |d|^2 - d (d . p'(v)) = G0 + G1 v + G2 v^2, from p' = X1 + 2 X2 v + 3 X3 v^2
    double gmag[3] = {};
    for (int j = 0; j < 3; ++j) {
        DD C[3], dC;
        for (int k = 0; k < 3; ++k) {
            C[k] = exact::dd(double(j + 1)) * X[j + 1][k];
            dC = dC + exact::dd(ray.d[k]) * C[k];
        }
        for (int k = 0; k < 3; ++k) {
            G[j][k] = C[k] * dd2 - exact::dd(ray.d[k]) * dC;
            gmag[j] = std::max(gmag[j], 2.0 * std::fabs(C[k].hi) * dd2.hi + std::fabs(G[j][k].hi));
        }
    }
    for (int k = 0; k <= 5; ++k) {
        DD wk;
        double mag = 0.0;
        for (int i = std::max(0, k - 2); i <= std::min(3, k); ++i)
            for (int c = 0; c < 3; ++c) {
                wk = wk + X[i][c] * G[k - i][c];
                mag += std::fabs(X[i][c].hi) * gmag[k - i];
            }
        out.w[k] = wk.hi + wk.lo;
        out.err[k] = 0x1p-96 * mag;
    }
    return out;
}
inline bool WAboutEnd::clear(double e0, double e1, int sign, double margin) const {
    if (!(e0 >= 0.0 && e1 > e0)) return false;
    const int s = flip * sign;
    double wv[6];  // s * w_k
    for (int k = 0; k <= 5; ++k) wv[k] = s * w[k];
    if (e0 == 0.0 && !(wv[0] - err[0] > margin)) return false;  // W's sign at the end itself (NaN: not clear)
    // s W(v) >= q(v) = (w0 - err0) + (w1 - err1) v + c v^2 on [e0, e1] (w_k here s w_k), where c
    // is w2 less its error, plus what each higher term gives at least, less its error, as a
    // multiple of v^2: (w_k - err_k) v^k >= (w_k - err_k) e^(k-2) v^2 with e = e0 where that is
    // positive and e1 where not. So W clears where q's least over [e0, e1] (at e0, at e1, or at
    // its vertex) beats the rounding of q itself. (Bounding each term by its size at e1 instead
    // held back a piece [7e-7, 1e-5] of u next to end 1 whose W rises from 9e-28 at e0: the
    // cubic's 2e-12 e1^3 was 2e-27; and dropping the terms of W's own sign, one [1.8e-6, 3.2e-6]
    // next to end 0 where the quintic's 5.2 v^5 outweighs the quadratic's -2.2e-17 v^2.)
    const double a = wv[0] - err[0], b = wv[1] - err[1];
    double c = wv[2] - err[2], size = std::fabs(wv[2]) + err[2], ek0 = 1.0, ek1 = 1.0;
    for (int k = 3; k <= 5; ++k) {
        ek0 *= e0, ek1 *= e1;  // e0^(k-2), e1^(k-2)
        const double net = wv[k] - err[k];
        c += net * (net > 0.0 ? ek0 : ek1);
        size += (std::fabs(wv[k]) + err[k]) * ek1;
    }
    auto q = [&](double v) { return a + v * (b + v * c); };
    double least = std::min(q(e0), q(e1));
    if (c > 0.0) {
        const double vx = -b / (2.0 * c);
        if (vx > e0 && vx < e1) least = std::min(least, q(vx));
    }
    const double rounding = 16.0 * DBL_EPSILON * (std::fabs(wv[0]) + err[0] + e1 * (std::fabs(wv[1]) + err[1] + e1 * size));
    return least - (1.0 + 0x1p-50) * rounding > margin;  // false for NaN
}
// world_w_about_end(seg, ray, end).clear(e, sign), for one test.
inline bool world_w_clear_next_to_end(const Segment& seg, const Ray& ray, int end, double e, int sign) {
    return world_w_about_end(seg, ray, end).clear(e, sign);
}

// Whether the stretch [t0, t1] of the range reaches end `end` (0 or 1) of the segment.
inline bool reaches_end(const SubRange& sr, double t0, double t1, int end) {
    return end == 0 ? t0 == 0.0 && sr.a == 0.0 : t1 == 1.0 && sr.b == 1.0;
}
// The end of the segment (0 or 1) that the stretch [t0, t1] of the range reaches (end 0 first), -1
// where it reaches neither.
inline int segment_end_of(const SubRange& sr, double t0, double t1) {
    return reaches_end(sr, t0, t1, 0) ? 0 : (reaches_end(sr, t0, t1, 1) ? 1 : -1);
}

// Whether the ray's direction lies in every disc's plane of the world segment: d . (P_i+1 - P_i)
// within its double-double rounding of 0 for i = 0, 1, 2 (control_slope, as
// discs_tilted_next_to_end's test), so that d . p'(u) = 0 for every u (a planar segment, the ray
// normal to its plane). The ray then meets disc u only in its plane, at a root of W.
inline bool world_untilted(const LocalSegment& l) {
    if (l.world == nullptr || l.ray == nullptr) return false;
    for (int i = 0; i < 3; ++i) {
        double mag = 0.0;
        const exact::DD v = control_slope(*l.world, l.ray->d, i, mag);
        if (!(std::fabs(v.hi) <= 0x1p-104 * mag)) return false;  // NaN: tilted
    }
    return true;
}

// Whether the ray is within knobs::kNearlyUntiltedSlope of normal to every control difference of
// the world segment (world_untilted's test, with that slack, relative to |d| |P_i+1 - P_i|): it
// crosses disc u's plane then at t(u) = (p - o).p' / d.p', far from the disc but next to a root
// of W (see untilted_margin).
inline bool world_nearly_untilted(const LocalSegment& l) {
    if (l.world == nullptr || l.ray == nullptr) return false;
    const Segment& w = *l.world;
    const double nd = length(l.ray->d);
    for (int i = 0; i < 3; ++i) {
        double mag = 0.0;
        const exact::DD v = control_slope(w, l.ray->d, i, mag);
        if (!(std::fabs(v.hi) <= knobs::kNearlyUntiltedSlope * nd * length(w.p[i + 1] - w.p[i]))) return false;  // NaN: tilted
    }
    return true;
}
// By how much the world's W numerator N = (p - o) . (p' |d|^2 - d (d . p')) must clear 0 on [u0,
// u1] for the discs there to miss the ray: the ray meets disc u's plane at t* with t* - t_c = N /
// (|d|^2 d.p') (t_c the foot of p(u) on the ray), inside the ball's chord (half-length h / |d|,
// h <= r) only where |N| <= |d| h |d.p'|. So |N| > |d| max r_i max |d.p'| clears it, with |d.p'|
// on [u0, u1] bounded by the Bernstein coefficients there of the quadratic whose control values
// are |3 d.(P_i+1 - P_i)| (control_slope, with their rounding): next to a fanned end d.p' is as
// small as the end's tangent, and so is the margin. 0 for an untilted ray (world_untilted).
// Across a piece [c1, c2] whose ends both clear with opposite signs, W(u, t) changes sign for
// every t in all its balls' chords, so the ray's points there lie in its discs: the part's solid
// is the chord at its root to within the chords' change over the piece, as it is exactly at the
// root of an untilted ray.
struct UntiltedMargin {
    double q[3] = {0.0, 0.0, 0.0};  // |3 d.(P_i+1 - P_i)| rounded up; all 0 where untilted
    double scale = 0.0;             // |d| max r_i, rounded up; 0 where untilted
    double over(double u0, double u1) const {
        auto blossom = [&](double x, double y) { return (1.0 - x) * (1.0 - y) * q[0] + ((1.0 - x) * y + x * (1.0 - y)) * q[1] + x * y * q[2]; };
        return (1.0 + 0x1p-40) * scale * std::max({blossom(u0, u0), blossom(u0, u1), blossom(u1, u1)});
    }
};
inline UntiltedMargin untilted_margin(const LocalSegment& l) {
    UntiltedMargin m;
    if (l.world == nullptr || l.ray == nullptr || world_untilted(l)) return m;
    const Segment& w = *l.world;
    for (int i = 0; i < 3; ++i) {
        double mag = 0.0;
        const exact::DD v = control_slope(w, l.ray->d, i, mag);
        m.q[i] = (1.0 + 0x1p-50) * 3.0 * (std::fabs(v.hi) + std::fabs(v.lo) + 0x1p-100 * mag);
    }
    m.scale = (1.0 + 0x1p-50) * length(l.ray->d) * std::max({w.r[0], w.r[1], w.r[2], w.r[3]});
    return m;
}

// How deep untilted_part_chord's halvings have gone: those of pieces that reach an end of the
// segment (knobs::kUntiltedEndHalvings at most) and those of pieces inside it (kUntiltedHalvings,
// counted afresh for the inner half of each end piece halved: the walk towards an end leaves one
// such half per step, and each has its roots, up to the pairs a halving separates, of its own).
struct UntiltedDepth {
    int end = 0, inner = 0;
};

// For a part [t_lo, t_hi] of an untilted segment (world_untilted) that is a cluster of the frame's
// W (its noise): the disc the ray meets there, if any. The world's W has opposite signs at the
// part's ends (world_w_sign); halving places its root between two doubles a < b, and the world's
// W clear of 0 with those signs on [ua, c1] and [c2, ub] (world_numerator_clear: its Bernstein
// coefficients, for c1 = a - e, c2 = b + e, e doubling from b - a, kUntiltedRootSteps times at
// most) leaves every root of W in the part within [c1, c2]. The ray meets the discs there only
// in their planes, in their balls' chords: where the world's ball margin has one sign at c1, at
// the root and at c2, that sign decides, and the root's ball chord is the part's (from the
// frame's z and D there). Returns false where this cannot decide (the caller then takes the
// balls' chords over the part, as before): W's sign unplaced at an end (but at an end of the
// segment), the roots not confined, the margins of both signs, an end of the segment where p'
// vanishes (its disc's plane is the limit's), one sign at both ends and W not clear between
// where halving the part does not decide. (A zero-radius tip P0, r ~ 0.7 u, the ray normal to
// the segment's plane 1.7e-14 from P0, 178 from the origin: the frame's W was noise over [0,
// 1.4e-14], and the balls' chords there held a touch at u = 5.9e-15, where the ray lies in no
// disc's plane; at W's root, u = 5.6e-15, it passes 0.2 % of r outside the disc.)
// Parts whose ends have W's one sign, and parts from an end of the segment where W vanishes, are
// solved below by halving into parts with a sign change; depth counts the nesting of those
// halvings and calls (UntiltedDepth). A nearly untilted ray (world_nearly_untilted) takes the same
// rule, W cleared by the margin its tilt allows (untilted_margin), but for a part from an end
// where W vanishes.
template <int Cap>
bool untilted_part_chord(const SubRange& sr, const Polys& p, double t_lo, double t_hi, IntervalList<Cap>& out, UntiltedDepth depth = {}) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return false;
    const Segment& w = *l.world;
    const double ua = sr.u_of(t_lo), ub = sr.u_of(t_hi);
    if ((ua == 0.0 && w.p[1] == w.p[0]) || (ub == 1.0 && w.p[3] == w.p[2]) || !(ua < ub)) return false;
    const int sa = world_w_sign(l, ua), sb = world_w_sign(l, ub);
    auto t_of = [&](double u) { return std::clamp((u - sr.a) / (sr.b - sr.a), t_lo, t_hi); };
    // W of sign s throughout [u0, u1]: its Bernstein coefficients there, or next to an end of the
    // segment its power basis about that end (WAboutEnd: resolved where W is as small as its
    // rounding there; built at the first piece that asks).
    std::optional<WAboutEnd> about[2];
    auto about_end = [&](int end) -> const WAboutEnd& {
        if (!about[end]) about[end] = world_w_about_end(w, *l.ray, end);
        return *about[end];
    };
    // Inside the segment, a piece in the half next to an end is tried by the power basis about
    // that end too: the inner halves a walk towards the end leaves lie where W is as small.
    // Nearly untilted, W must clear 0 by what the tilt allows (untilted_margin).
    const UntiltedMargin tilt = untilted_margin(l);
    auto clear = [&](double u0, double u1, int sign) {
        const double margin = tilt.over(u0, u1);
        if (world_numerator_clear(w, *l.ray, u0, u1, 0, 0, sign, margin)) return true;
        if ((u0 == 0.0 || u1 <= 0.5) && about_end(0).clear(u0, u1, sign, margin)) return true;
        // 1 - u1 exact (u1 = 1 or u1 >= u0 >= 0.5), 1 - u0 rounded up
        return (u1 == 1.0 || u0 >= 0.5) && about_end(1).clear(1.0 - u1, std::nextafter(1.0 - u0, 2.0), sign, margin);
    };
    // The depth of [u0, u1]'s halves, or false where [u0, u1] may not be halved again. A piece next
    // to an end of the segment goes on halving towards it (its other half is an inner piece,
    // cleared or not by its own test), where W's terms balance ever closer.
    auto deeper = [&](double u0, double u1, UntiltedDepth d) -> std::optional<UntiltedDepth> {
        if (u0 == 0.0 || u1 == 1.0) {
            if (d.end >= knobs::kUntiltedEndHalvings) return std::nullopt;
            return UntiltedDepth{d.end + 1, 0};
        }
        if (d.inner >= knobs::kUntiltedHalvings) return std::nullopt;
        return UntiltedDepth{d.end, d.inner + 1};
    };
    // W's roots on [u0, u1] (u0 < u1 inside the part, W's signs s0, s1 there, both placed): none
    // where the world's W is clear of 0, a part's chord (below) where s0 and s1 differ, and where
    // they agree without W being clear, the halves' roots (halving kUntiltedHalvings deep, for
    // roots in pairs). True where solved; false, appending nothing, where not.
    // [u0, u1] (W's signs s0, s1 at its ends) halved at its midpoint, W's sign placed there, each
    // half solved by solve(lo, hi, s_lo, s_hi, depth); false, appending nothing, where it may not
    // be halved again (deeper) or a half is not solved.
    auto halve = [&](double u0, double u1, int s0, int s1, UntiltedDepth d, auto&& solve) -> bool {
        const std::optional<UntiltedDepth> next = deeper(u0, u1, d);
        if (!next) return false;
        const double m = 0.5 * (u0 + u1);
        const int sm = world_w_sign(l, m);
        if (sm == 0 || !(m > u0 && m < u1)) return false;
        const int from = out.size();
        if (solve(u0, m, s0, sm, *next) && solve(m, u1, sm, s1, *next)) return true;
        out.truncate(from);
        return false;
    };
    auto roots = [&](auto&& self, double u0, double u1, int s0, int s1, UntiltedDepth d) -> bool {
        if (s0 == s1 && clear(u0, u1, s0)) return true;
        if (s0 != s1) {
            const std::optional<UntiltedDepth> next = deeper(u0, u1, d);
            return next && untilted_part_chord(sr, p, t_of(u0), t_of(u1), out, *next);
        }
        return halve(u0, u1, s0, s1, d, [&](double a, double b, int sa_, int sb_, UntiltedDepth n) { return self(self, a, b, sa_, sb_, n); });
    };
    auto pieces = [&](double a, double b, int sa_, int sb_, UntiltedDepth n) { return roots(roots, a, b, sa_, sb_, n); };
    // W of one sign at both ends but not clear of 0 between: roots in pairs, or none. (P0 == P2,
    // end 0 fanned to 5.5e-7, the ray 1.4e-15 off P0 normal to the segment's plane: W's root next to
    // P0 lies before u = 0, and the solid is the disc of its pair about u = 7.5e-4, 6 tol inside
    // end ball 0's chord, which stood for the part.)
    if (sa != 0 && sa == sb) return pieces(ua, ub, sa, sb, depth);
    // A part from an end of the segment where the world's W is within its rounding of 0 (the ray
    // through the end's centre, in its disc's plane, or within the rounding of it). Its roots are
    // confined to [0, c] (or [c, 1]) by the world's W clear of 0 with the far end's sign beyond c,
    // c moving out from the end by doubling; then [0, c] is walked back towards the end in halves
    // (pieces half as far from the end each), W's roots on each found as on any part: none where W
    // is clear, a part's chord where the ends' signs differ, and where they agree without W being
    // clear the piece halved for roots in pairs (roots, above). A piece that cannot be
    // decided, and what is left next to the end once W is too small for its sign to be placed,
    // take the balls' chords over them (a superset of their discs'). (P0 == P2, end 0 fanned to
    // 9e-12, the ray through P0 normal to the segment's plane: the end ball's chord is the solid's,
    // and the balls' chords over the whole part, out to u = 1.2e-3, were 15 tol wider; fanned to
    // 3.6e-8, W has two roots at 2.7e-4 and 4.4e-4, whose discs are 6 tol wider than the end's.)
    if (const bool at0 = ua == 0.0 && sa == 0 && sb != 0, at1 = ub == 1.0 && sb == 0 && sa != 0; at0 || at1) {
        // Not for a nearly untilted ray: its end disc's plane holds only one point of the ray (the
        // discs next to the end sweep one side of the end ball's chord at most), so the balls'
        // chords next to the end would invent the other side (a ray from P3 itself in the plane,
        // 6.9e-18 rad off its normal: the exact solid ends at the origin, the end ball's chord
        // gave an exit at r3). The general rules take such a part.
        if (tilt.scale > 0.0) return false;
        auto at = [&](double e) { return at0 ? ua + e : ub - e; };  // u at distance e from the end
        auto inside = [&](double u) { return u > ua && u < ub; };
        auto balls = [&](double u0, double u1) {  // the balls' chords over [u0, u1]
            const double t0 = t_of(u0), t1 = t_of(u1);
            round::range_intervals(SubRange{restrict(l, t0, t1), sr.u_of(t0), sr.u_of(t1)}, out);
        };
        const double width = ub - ua;
        double e = width * std::ldexp(1.0, -knobs::kUntiltedRootSteps);
        bool confined = false;
        for (int k = 0; k < knobs::kUntiltedRootSteps && !confined; ++k, e *= 2.0) {
            const double c = at(e);
            confined = inside(c) && (at0 ? clear(c, ub, sb) : clear(ua, c, sa));
        }
        if (!confined) {
            // Roots of W farther in besides the end's: the part halved, the half at the end solved
            // as this part, the other as any piece (roots). (A planar segment with P1 == P3, the
            // ray through P3 normal to the plane: W's roots at u = 1 - 1.5e-3, 1 - 9.7e-4 and 1
            // itself, and no c past the first two with W clear beyond; the balls' chords over the
            // part had the exit 2.4 tol late.)
            return halve(ua, ub, sa, sb, depth, [&](double a, double b, int sa_, int sb_, UntiltedDepth n) {
                return (at0 ? a == ua : b == ub) ? untilted_part_chord(sr, p, t_of(a), t_of(b), out, n) : pieces(a, b, sa_, sb_, n);
            });
        }
        e *= 0.5;  // undo the loop's last doubling: at(e) is c
        int s = at0 ? sb : sa;  // W's sign at at(e)
        for (int k = 0; k < knobs::kUntiltedRootSteps; ++k) {
            const double e_lo = 0.5 * e;
            if (!inside(at(e_lo))) break;
            const int s_lo = world_w_sign(l, at(e_lo));
            if (s_lo == 0) break;  // W too small for its sign: the rest is the end's
            const double u0 = std::min(at(e_lo), at(e)), u1 = std::max(at(e_lo), at(e));
            if (!(at0 ? pieces(u0, u1, s_lo, s, depth) : pieces(u0, u1, s, s_lo, depth))) balls(u0, u1);
            s = s_lo;
            e = e_lo;
        }
        balls(std::min(at(e), at(0.0)), std::max(at(e), at(0.0)));
        return true;
    }
    if (sa == 0 || sb == 0 || sa == sb) return false;
    double a = ua, b = ub;
    // A midpoint whose W is within its rounding of 0 is taken for the root itself.
    if (const double m = halve_on_sign(a, b, sa, knobs::kSlopeRootHalvings, [&](double u) { return world_w_sign(l, u); }); m == m)
        a = b = m;
    double e = std::max(b - a, std::max(std::fabs(a), std::fabs(b)) * DBL_EPSILON);
    double c1 = a, c2 = b;
    bool confined = false;
    for (int k = 0; k < knobs::kUntiltedRootSteps; ++k, e *= 2.0) {
        c1 = a - e, c2 = b + e;
        if (!(c1 > ua && c2 < ub)) break;
        if (clear(ua, c1, sa) && clear(c2, ub, sb)) {
            confined = true;
            break;
        }
    }
    if (!confined) {
        // More roots than the one halving placed (an odd count: the ends' signs differ): the part
        // halved, each half's roots found as any part's (roots, above). (P0 == P2, end 0 fanned to
        // 8.5e-8, the ray normal to the plane 2e-12 off P0: W has roots at u = 7.4e-6, 2.8e-4 and
        // 4.7e-4, and the balls' chords over the part, out to 1.1e-3, were 10 tol too long.)
        return halve(ua, ub, sa, sb, depth, pieces);
    }
    const double u0 = 0.5 * (a + b);
    const bool m1 = exact::dd_nonnegative(exact::ball_margin(w, c1, *l.ray)), m0 = exact::dd_nonnegative(exact::ball_margin(w, u0, *l.ray)),
               m2 = exact::dd_nonnegative(exact::ball_margin(w, c2, *l.ray));
    if (m1 != m0 || m0 != m2) return false;
    if (m0) {
        const double t0 = std::clamp((u0 - sr.a) / (sr.b - sr.a), t_lo, t_hi);
        const double z = l.z(t0), sq = std::sqrt(std::max(p.D(t0), 0.0));
        out.push_back({{z - sq, u0, BoundaryKind::rim}, {z + sq, u0, BoundaryKind::rim}});
    }
    return true;
}

// Where over [ua, ub] the ray's crossing with the discs' planes, t(u) = P / Q (SOLIDS.md: P = (p -
// o).p', Q = d.p'), is least and greatest, for a sweep that takes the part of the ray those
// discs' planes cross (the end sweeps): they assumed t monotone wherever Q keeps one sign, but
// next to a near-fanned end P and Q both vanish about the end and P / Q folds (tangent 1.1e-5 at
// end 0, the ray through P0 and 1e-10 rad off normal to a planar segment: t runs from 8614 at the
// end down to a fold at u = 3.4e-6 and up again, the fold 0.054 r before the sweep's far end).
// From the world segment in double-double: on a piece of [ua, ub], t' = (P'Q - PQ') / Q^2, and
// the Bernstein coefficients of P'Q - PQ' (degree 6) all of one sign and clear of their rounding
// make t monotone there, its extremes at the piece's ends; a piece that is not is halved (at most
// kSweepExtentDepth times, kSweepExtentPieces pieces in all), or taken whole where its
// coefficients bound t's variation over it (|P'Q - PQ'| / Q^2) within tol_t; a piece on which Q's
// sign is not placed is halved too. ok false where the halving runs out (about a root of Q, say:
// the caller keeps the ends' values then).
struct CrossingExtent {
    bool ok = false;
    double u_lo = 0.0, u_hi = 0.0;  // where t is least and greatest (to tol_t)
};
inline CrossingExtent world_crossing_extent(const Segment& w, const Ray& ray, double ua, double ub, double tol_t) {
    using exact::DD;
    CrossingExtent out;
    if (!(ua < ub)) return out;
    DD q[4][3];  // p - o's control points
    double aq[4][3], at[3][3];  // their sizes, and p''s, for the bounds on the rounding
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) q[i][k] = exact::dd(w.p[i][k]) - exact::dd(ray.o[k]), aq[i][k] = std::fabs(q[i][k].hi);
    const ReducedSlope T = reduced_slope(w, 0, 0);  // p' = 3 (P_i+1 - P_i), exact differences
    for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) at[j][k] = std::fabs(T.c[j][k].hi);
    // A blossom's size: the same de Casteljau on the control points' sizes (weights >= 0).
    auto size_blossom = [](const double (*c)[3], int n, const double* args, double* m) {
        double v[4][3];
        for (int i = 0; i <= n; ++i)
            for (int k = 0; k < 3; ++k) v[i][k] = c[i][k];
        for (int level = 0; level < n; ++level)
            for (int i = 0; i < n - level; ++i)
                for (int k = 0; k < 3; ++k) v[i][k] = (1.0 - args[level]) * v[i][k] + args[level] * v[i + 1][k];
        for (int k = 0; k < 3; ++k) m[k] = v[0][k];
    };
    static constexpr double kBinom[7][7] = {{1},          {1, 1},          {1, 2, 1},           {1, 3, 3, 1},
                                            {1, 4, 6, 4, 1}, {1, 5, 10, 10, 5, 1}, {1, 6, 15, 20, 15, 6, 1}};
    // The products' weights C(n, i) C(m, j) / C(n + m, i + j) in double-double (0.3 is no double).
    auto weight = [](double num, double den) {
        const double hi = num / den;
        return DD{hi, std::fma(-hi, den, num) / den};
    };
    bool first = true;
    double t_lo = 0.0, t_hi = 0.0;
    auto consider = [&](double u, double t) {
        if (first || t < t_lo) t_lo = t, out.u_lo = u;
        if (first || t > t_hi) t_hi = t, out.u_hi = u;
        first = false;
    };
    struct Piece {
        double a, b;
        int depth;
    };
    Piece stack[2 * knobs::kSweepExtentDepth + 2];
    int n = 0;
    stack[n++] = {ua, ub, 0};
    for (int visits = 0; n > 0; ++visits) {
        if (visits >= knobs::kSweepExtentPieces) return CrossingExtent{};
        const Piece pc = stack[--n];
        DD Q3[4][3], T2[3][3];
        double mQ3[4][3], mT2[3][3];
        for (int i = 0; i <= 3; ++i) {
            const double args[3] = {i >= 3 ? pc.b : pc.a, i >= 2 ? pc.b : pc.a, i >= 1 ? pc.b : pc.a};
            dd_blossom(q, 3, args, Q3[i]);
            size_blossom(aq, 3, args, mQ3[i]);
        }
        for (int j = 0; j <= 2; ++j) {
            const double args[2] = {j >= 2 ? pc.b : pc.a, j >= 1 ? pc.b : pc.a};
            dd_blossom(T.c, 2, args, T2[j]);
            size_blossom(at, 2, args, mT2[j]);
        }
        // P (degree 5) and Q (degree 2) on the piece, in its own parameter, with the sizes of
        // the terms each sums (m*): every value below is good to a few hundred 2^-106 of its size.
        DD P[6], Qd[3];
        double mP[6], mQ[3];
        for (int l = 0; l <= 5; ++l) {
            DD c;
            double m = 0.0;
            for (int i = std::max(0, l - 2); i <= std::min(3, l); ++i) {
                const int j = l - i;
                const DD wgt = weight(kBinom[3][i] * kBinom[2][j], kBinom[5][l]);
                DD qt;
                for (int k = 0; k < 3; ++k) qt = qt + Q3[i][k] * T2[j][k], m += wgt.hi * mQ3[i][k] * mT2[j][k];
                c = c + wgt * qt;
            }
            P[l] = c, mP[l] = m;
        }
        for (int j = 0; j <= 2; ++j) {
            DD c;
            double m = 0.0;
            for (int k = 0; k < 3; ++k) c = c + exact::dd(ray.d[k]) * T2[j][k], m += std::fabs(ray.d[k]) * mT2[j][k];
            Qd[j] = c, mQ[j] = m;
        }
        double qv[3];
        for (int j = 0; j <= 2; ++j) qv[j] = Qd[j].hi + Qd[j].lo;
        const int sq = qv[0] > 0.0 ? 1 : -1;
        double q_least = kInfinity;
        bool q_placed = true;
        for (int j = 0; j <= 2; ++j) {
            const double err_q = 0x1p-94 * mQ[j];
            if (!(sq * qv[j] > err_q)) q_placed = false;  // NaN too
            q_least = std::min(q_least, sq * qv[j] - err_q);
        }
        // Q's sign not placed by the piece's coefficients: halved, as where t is not yet bounded
        // (a Q of one sign whose hull straddles 0 over the piece, its slope large against its
        // value at one end, is placed on shorter pieces; about a root of Q the halving runs out,
        // and so does the extent). (Next to an end 1 fanned to 2e-10, Q ~ -2e-21 at the end.)
        if (!q_placed) {
            const double mid = 0.5 * (pc.a + pc.b);
            if (pc.depth >= knobs::kSweepExtentDepth || !(mid > pc.a && mid < pc.b)) return CrossingExtent{};
            stack[n++] = {mid, pc.b, pc.depth + 1};
            stack[n++] = {pc.a, mid, pc.depth + 1};
            continue;
        }
        // F = P_t Q - P Q_t (degree 6), P_t = 5 (P_l+1 - P_l), Q_t = 2 (Q_j+1 - Q_j).
        DD Pt[5], Qt[2];
        double mPt[5], mQt[2];
        for (int l = 0; l < 5; ++l) Pt[l] = exact::dd(5.0) * (P[l + 1] - P[l]), mPt[l] = 5.0 * (mP[l + 1] + mP[l]);
        for (int j = 0; j < 2; ++j) Qt[j] = exact::dd(2.0) * (Qd[j + 1] - Qd[j]), mQt[j] = 2.0 * (mQ[j + 1] + mQ[j]);
        int sf = 0;
        bool monotone = true;
        double f_most = 0.0;
        for (int m = 0; m <= 6; ++m) {
            DD c;
            double mf = 0.0;
            for (int i = std::max(0, m - 2); i <= std::min(4, m); ++i) {
                const DD wgt = weight(kBinom[4][i] * kBinom[2][m - i], kBinom[6][m]);
                c = c + wgt * (Pt[i] * Qd[m - i]);
                mf += wgt.hi * mPt[i] * mQ[m - i];
            }
            for (int i = std::max(0, m - 1); i <= std::min(5, m); ++i) {
                const DD wgt = weight(kBinom[5][i] * kBinom[1][m - i], kBinom[6][m]);
                c = c - wgt * (P[i] * Qt[m - i]);
                mf += wgt.hi * mP[i] * mQt[m - i];
            }
            const double v = c.hi + c.lo, err_f = 0x1p-92 * mf;
            const int sv = v > err_f ? 1 : (v < -err_f ? -1 : 0);  // NaN: 0
            if (sv == 0 || (sf != 0 && sv != sf)) monotone = false;
            if (sv != 0) sf = sv;
            f_most = std::max(f_most, std::fabs(v) + err_f);
        }
        consider(pc.a, (P[0].hi + P[0].lo) / qv[0]);
        consider(pc.b, (P[5].hi + P[5].lo) / qv[2]);
        // Negated: NaN goes on halving (and fails at the depth).
        if (monotone || f_most / (q_least * q_least) <= tol_t) continue;
        const double mid = 0.5 * (pc.a + pc.b);
        if (pc.depth >= knobs::kSweepExtentDepth || !(mid > pc.a && mid < pc.b)) return CrossingExtent{};
        stack[n++] = {mid, pc.b, pc.depth + 1};
        stack[n++] = {pc.a, mid, pc.depth + 1};
    }
    out.ok = !first && t_lo == t_lo && t_hi == t_hi;
    return out;
}
// The sweeps' extent: to kSweepExtentTolerance of the segment's largest control radius (in t).
// tolerance: the fraction of that radius wanted (kFoldClusterExtentTolerance for a cluster of S).
inline CrossingExtent sweep_extent(const LocalSegment& l, double ua, double ub, double tolerance = knobs::kSweepExtentTolerance) {
    if (l.world == nullptr || l.ray == nullptr) return {};
    const Segment& w = *l.world;
    return world_crossing_extent(w, *l.ray, ua, ub, tolerance * w.max_radius() / length(l.ray->d));
}

// Whether every disc of the world segment over [ua, ub] has the ray cross its plane outside its
// ball (so the ray meets none of them): the ray's offset from p(u) where it crosses disc u's
// plane is W's numerator n = (q.T) |d|^2 - (q.d)(d.T) over (d.T) |d| (world_disc_offset), so
// where n's Bernstein coefficients on [ua, ub] are all of one sign and clear of |d| max|d.T| sq
// (d.T's bound from its own coefficients there, sq the half chord of the largest D over the
// part, d_max, with the frame's rounding of it) the offset is beyond sq everywhere, whatever sign
// d.T takes (a root of it runs the crossing off to infinity). For a noise cluster of the frame's W that the world resolves: next
// to an end 0 fanned to 1.2e-12, the ray 1.5e-7 rad off parallel to the discs there (z' has a root
// inside the cluster) and 0.12 off their planes; the cluster was taken for the ray lying in those
// planes (the balls' chords), an interval of 0.27 invented where the ray meets no disc.
inline bool world_discs_miss_over(const LocalSegment& l, double ua, double ub, double d_max) {
    if (l.world == nullptr || l.ray == nullptr || !(0.0 <= ua && ua < ub && ub <= 1.0) || !(d_max >= 0.0)) return false;
    const Segment& w = *l.world;
    const exact::DDPoint ea = exact::dd_eval(w, ua, *l.ray);
    const exact::DD na = plane_offset_numerator(ea, slope_of(ea).dt);
    const double fa = na.hi + na.lo;
    const int sign = fa > 0.0 ? 1 : (fa < 0.0 ? -1 : 0);
    if (sign == 0) return false;  // NaN too
    exact::DD c[3];
    double mag = 0.0;
    slope_coefficients(w, l.ray->d, ua, ub, c, mag);
    double dt_most = 0.0;  // |d.T| <= 3 max |c_j| on the part, plus their rounding
    for (const exact::DD& v : c) dt_most = std::max(dt_most, std::fabs(v.hi));
    dt_most = 3.0 * (dt_most + 0x1p-96 * mag);
    // d_max is the frame's: x and y carry kFrameRoundingUlps of l.rounding each, so x^2 + y^2 up
    // to 2 (|x| + |y|) that (and its square) less than the world's.
    const double xy = ::hairline::knobs::kFrameRoundingUlps * l.rounding;
    const double d_up = d_max + 2.0 * xy * (l.x.max_abs_coeff() + l.y.max_abs_coeff()) + 2.0 * xy * xy;
    const double sq = std::sqrt(d_up) * (1.0 + knobs::kFoldWorldSlack);
    return world_numerator_clear(w, *l.ray, ua, ub, 0, 0, sign, length(l.ray->d) * dt_most * sq);
}

// Whether the range reaches segment end `end` (0 or 1) where the ray is exactly parallel to the
// end disc (the world's d.T is 0), off its plane (W's world sign there is not 0), with the discs
// next to it tilted: where the one-sided sweep (add_sweep) stands for the discs next to the end
// (false where the world segment is unknown). The frame's z' there within its noise first, so
// that the world is asked only where the ray is as good as parallel.
inline bool parallel_sweep_at(const SubRange& sr, const Polys& p, int end) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr || !(end == 0 ? sr.a == 0.0 : sr.b == 1.0)) return false;
    const double te = end == 0 ? 0.0 : 1.0;
    if (std::fabs(p.zp(te)) > p.noise_zp) return false;
    const WorldSlope we = world_slope(l, te);
    if (!(we.dt.hi == 0.0 && we.dt.lo == 0.0) || !discs_tilted_next_to_end(l, end)) return false;
    return world_w_sign(l, te) != 0;
}

// How far (in the range's t, at most to_end) the one-sided sweep's first-order model holds from a
// root t0 of z': kSweepModelWidth of u, and z' linear to that relative error in its own scale,
// |z'''| L / |z''| at most kSweepModelWidth. (Next to a fanned end z'' may be 1e5 times below
// z''': a root of z' at u = 3.6e-5 where |p'| is 1.5e-4, its discs turning 1e4 times as fast as u
// moves, and the model's sweep over 1e-4 of u reached the chord's end where the discs stop 7e-4 r
// short of it.)
inline double sweep_reach(const SubRange& sr, const Polys& p, double t0, double to_end) {
    const double zpp = p.zp.derivative()(t0), zppp = p.zp.derivative().derivative().c[0];
    double L = std::min(to_end, knobs::kSweepModelWidth / (sr.b - sr.a));
    if (zpp != 0.0 && zppp != 0.0) L = std::min(L, knobs::kSweepModelWidth * std::fabs(zpp / zppp));
    return L;
}

// One side's sweep of the chord of disc t0, a root of z' where the ray is parallel to disc t0's
// plane but not in it (W(t0) = W0 != 0). For the discs at t0 + side * e, 0 < e <= L, to first
// order z' = z'' side e and W = W0 + W' side e, so the ray meets disc t0 + side e at
// s - z = c + W0 / (z'' side e), c = W' / z'': as e runs up to L the ray points fill
// z + c + (W0 / (z'' side L), +-inf) on the side of W0 z'' side, of which the chord's part lies
// in the solid. Taken where N cannot see it (|W0| within kChordPlaneOffset of the plane, as for
// the chord, or below kSweepNoiseReach sqrt(noise_N)) and the first-order model holds (L at most
// kSweepModelWidth in u; beyond it the pieces of N are resolved). Rays within 1e-7 r of an end
// disc's plane meet half its chord so.
// Also taken, whatever W0, where the sweep runs into the segment's end disc within
// kSweepModelWidth: there the model's one finite end is that disc's crossing, computed from the
// world segment, the other the limit e -> 0 where the model is exact, and N next to a root of z'
// so close to the end sinks into its noise (a ray 4e-7 off P0, parallel to a disc 1e-6 inside
// the end: N saw only the entry, as a point).
//
// Where z'' vanishes at t0 too (a double root of z' at an end: P0, P1, P2 in one plane normal to
// the ray), z' = a e^2 with a = z'''/2 (exactly: z' is a quadratic), and the ray meets disc
// t0 + side e at s - z = f(e) = (W0 + side W' e + W'' e^2 / 2) / (a e^2), to the same order as the
// simple root's model: f runs in from sign(W0 / a) inf as e -> 0 and, where side W' has the other
// sign, turns at e* = -2 W0 / (side W'), f(e*) = W'' / (2 a) - W'^2 / (4 a W0), huge for a tiny
// W0 (the whole chord is swept). W0's sign decides which, and the ray is then within rounding of
// the plane, so where the frame's W0 is below its noise floor the sign is taken from the world
// segment (world_w_sign). (A ray 1e-16 off end disc 0's plane with z' = 1.25 u^2 there: the whole
// chord, r = 1, was missed. Without the W'' term the sweep's finite end is the end point's own
// s: where W' vanishes at t0 too, P1 == P3 with a near-fanned end 1, the ray parallel to end disc
// 1 and 2.6e-8 r off it, the sweep ran in from the chord's start to the end point, 0.26 r of the
// chord outside the solid, where f's limit W'' / (2 a) lies beyond the chord.)
// Sweeps at most max_width of the range's t (the discs of a cluster of N's roots, whose far edge
// a piece's end holds); returns the width L of the discs the model stood for, 0 where it was not
// made.
template <int Cap>
double add_sweep(const SubRange& sr, const Polys& p, double t0, int side, const Vec3& tg, Caps caps, IntervalList<Cap>& out,
                 double max_width = kInfinity) {
    double w0 = p.W(t0);
    const double zpp = p.zp.derivative()(t0), d = p.D(t0);
    const double zppp = p.zp.derivative().derivative().c[0];
    const double to_end = side > 0 ? 1.0 - t0 : t0;
    const bool into_end = (side > 0 ? sr.b == 1.0 : sr.a == 0.0) && to_end * (sr.b - sr.a) <= knobs::kSweepModelWidth;
    const bool near_plane = into_end || std::fabs(w0) <= knobs::kChordPlaneOffset * std::max(sr.l.r(t0), 0.0) * length(tg);
    // W0's sign says which side of the sweep's finite end is swept: the world segment's, in
    // double-double, wherever it has one (a ray parallel to end disc 0's plane, 1e-17 outside it:
    // the frame's W0, -3e-17, put it inside, and the whole end ball's chord was reported). Not
    // only below noise_W: in a narrow range restricted from one far wider, x' carries the
    // rounding of x itself, ulps of |x| (not of |x'|), which noise_W does not count (next to a
    // near-fanned end, the ray parallel to end disc 1 and 3e-8 off it, a clipped range 1.9e-4 wide
    // had W0 = +1.2e-19 against the world's negative sign, and swept the whole end chord). Where
    // the frame's W0 is 0 and the world's sign is not, the sweep is the limit W0 -> 0 with that
    // sign (a ray 8e-17 off end disc 1's plane, exactly parallel to it, whose frame W there is 0).
    const int world_sign = world_w_sign(sr.l, sr.u_of(t0));
    const int w0_sign = world_sign != 0 ? world_sign : (w0 > 0.0 ? 1 : (w0 < 0.0 ? -1 : 0));
    if (!(near_plane || std::fabs(w0) <= knobs::kSweepNoiseReach * std::sqrt(p.noise_N)) || w0_sign == 0 ||
        (zpp == 0.0 && zppp == 0.0) || !(d > 0.0))
        return 0.0;  // negated: NaN adds nothing
    w0 = w0_sign * std::fabs(w0);
    double L = std::min(sweep_reach(sr, p, t0, to_end), max_width);
    // The model stands for discs about a root of z'; where the world segment places z''s sign over
    // the discs it would stand for on both sides of t0 (world_slope_sign), z' has no root there and
    // the frame's is its rounding: no sweep. (A curve stalling at P3, P1 == P3: the frame's z' fell
    // into its noise 1.2e-7 of u before the end, where the world's root lies 2.1e-13 inside it, and
    // the two sides' sweeps ran from P3's crossing out to both ends of the chord: 0.1 r invented.)
    // (world_slope_sign is 0 where the world segment is unknown.)
    if (const double ua = sr.u_of(std::max(0.0, t0 - L)), ub = sr.u_of(std::min(1.0, t0 + L));
        world_slope_sign(sr.l, std::min(ua, ub), std::max(ua, ub)) != 0)
        return 0.0;
    if (!near_plane) {
        // Only as far as N cannot see: N ~ e^2 (W'^2 - z''^2 D) off t0, clear of kFastClearFloors
        // noise floors from e_r on; the model's error grows with e, and past 4 e_r the pieces of
        // N hold the rest (where W'^2 ~ z''^2 D, e_r is large and L stays kSweepModelWidth).
        const double wp = p.W.derivative()(t0);
        const double e_r = std::sqrt(knobs::kFastClearFloors * p.noise_N / std::fabs(zpp * zpp * d - wp * wp));
        if (e_r == e_r) L = std::min(L, 4.0 * e_r);
    }
    if (!(L > 0.0)) return 0.0;
    const double sq = std::sqrt(d), z = sr.l.z(t0), wp = p.W.derivative()(t0);
    // The finite end of the swept part: where the last disc of the sweep meets the ray, c + v_end
    // to first order (c = W' / z'', v_end = W0 / (z'' side L)); for a double root of z', the
    // extreme of f over (0, L].
    double last, e_far;  // e_far: see the world's extent below
    bool last_is_lo, at_last_disc = true;
    if (zpp != 0.0) {
        const double v_end = w0 / (zpp * side * L);  // 0 in the limit W0 -> 0
        last = wp / zpp + v_end;
        last_is_lo = (w0_sign > 0) == (zpp * side > 0.0);  // v_end's sign, by signs (W0 may be 0)
        e_far = std::fabs(w0) / (4.0 * std::fabs(zpp) * (sq + std::fabs(wp / zpp)));
    } else {
        const double a = 0.5 * zppp, w1 = side * wp, c2 = 0.5 * p.W.derivative().derivative()(t0) / a;
        auto f = [&](double e) { return (w0 + w1 * e) / (a * e * e) + c2; };
        last_is_lo = (w0_sign > 0) == (a > 0.0);  // f comes in from +inf: the swept part is [last, inf)
        last = f(L);
        // |f - c2| >= |W0| / (2 |a| e^2) while |W1| e <= |W0| / 2: beyond 4 (sq + |c2|) up to e_far.
        e_far = std::sqrt(std::fabs(w0) / (8.0 * std::fabs(a) * (sq + std::fabs(c2))));
        if (w1 != 0.0) e_far = std::min(e_far, 0.5 * std::fabs(w0 / w1));
        const double es = -2.0 * w0 / w1;
        if (w0 == 0.0) {
            // The limit W0 -> 0: f turns at e* -> 0+ where side W' has the other sign than W0,
            // f(e*) -> -sign(a W0) inf: the whole chord is swept.
            if (w1 != 0.0 && (w1 > 0.0) != (w0_sign > 0)) last = last_is_lo ? -kInfinity : kInfinity, at_last_disc = false;
        } else if (es > 0.0 && es < L) {  // false for NaN
            const double fe = f(es);
            if (last_is_lo ? fe < last : fe > last) last = fe, at_last_disc = false;
        }
        if (!(last == last)) return 0.0;  // negated: a NaN end adds nothing
    }
    // The model's finite end is first order in e: where W bends within the sweep (next to a fanned
    // end's pole W and z' are both small, and W'' e^2 / 2 outgrows W' e within a few e of the
    // root), the discs' crossings fold back before the model's end. (End 1 fanned to 2e-12, the
    // ray through P3 and parallel to disc u0 1.9e-6 of u before it: the model's end lay 6.9e-5
    // before the fold at 9.4e-7 of u from u0, an entry 4.4 tol early across a gap.) Where the world
    // segment gives the discs' crossings over the model's far part, from where the model puts
    // them beyond the chord (4 (sq + |c|) off, e_far = |W0| / (4 |z''| (sq + |c|))) out to L, their
    // extreme on the swept side (world_crossing_extent) is the finite end instead: nearer u0 the
    // model's 1 / e term, exact in the limit, runs them out to infinity. The same for a double
    // root, whose model f drops W's cubic term, O(e) in f (the ray exactly parallel to end disc 0
    // of a near-fanned end, z' = a u^2 there: f rose to the model's end at 1e-4 of u where the
    // discs' crossings fold back at 5.2e-5, an exit 186 tol late; e_far from f's 1 / e^2 term).
    double u_fold = std::numeric_limits<double>::quiet_NaN();  // where the world's extreme is
    if (sr.l.world != nullptr && sr.l.ray != nullptr) {
        if (e_far > 0.0 && e_far < L) {  // false for NaN
            const double ua = sr.u_of(t0 + side * e_far), ub = sr.u_of(t0 + side * L);
            const CrossingExtent ext = sweep_extent(sr.l, std::min(ua, ub), std::max(ua, ub));
            if (ext.ok) {
                const double ue = last_is_lo ? ext.u_lo : ext.u_hi, te = std::clamp((ue - sr.a) / (sr.b - sr.a), 0.0, 1.0);
                const double off = world_disc_offset_placed(sr.l, ue);
                if (std::isfinite(off)) last = sr.l.z(te) + off - z, u_fold = ue;
            }
        }
    }
    // Cut at a cluster's far edge (max_width), the sweep's finite end reaches that edge disc's
    // crossing, where the piece beyond the cluster ends: the model drops the O(e) drift of W / z',
    // and the discs between them meet the ray at every s between (a thick segment, the cluster
    // 3.3e-7 of u wide: the model's end lay 1e-7 past the piece's, a gap). The crossing as the
    // piece's end at a seam takes it (from the world segment), so that the two meet; only where it
    // lies in that disc (outside it no piece ends there, and the bridge would invent a touch).
    if (L == max_width) {
        const double te = t0 + side * L, de = p.D(te);
        const double off = world_disc_offset(sr.l, sr.u_of(te));
        if (de > 0.0 && off == off && offset_in_disc(off, std::sqrt(de), world_offset_reach(sr.l, sr.u_of(te)))) {
            const double edge = sr.l.z(te) + off - z;
            last = last_is_lo ? std::min(last, edge) : std::max(last, edge);
        }
    }
    BoundaryKind last_kind = BoundaryKind::rim;
    // Where the last disc is the segment's end disc its crossing is taken from the world segment
    // instead (end_disc_offset): W there can be as small as the frame's rounding.
    // (Not where the world's extreme lies inside the sweep: the discs fold back before the end.)
    const bool fold_inside = u_fold == u_fold && u_fold != (side > 0 ? sr.b : sr.a);
    if (at_last_disc && !fold_inside && L == to_end && (side > 0 ? sr.b == 1.0 : sr.a == 0.0)) {
        const double te = side > 0 ? 1.0 : 0.0;
        const double off = end_disc_offset(sr.l, side > 0 ? 1 : 0);
        if (off == off) {
            last = sr.l.z(te) + off - z;
            last_kind = side > 0 ? BoundaryKind::cap1 : BoundaryKind::cap0;  // through the end face
        }
    }
    double lo = last_is_lo ? last : -kInfinity, hi = last_is_lo ? kInfinity : last;
    Boundary blo{0.0, sr.u_of(t0), BoundaryKind::rim}, bhi{0.0, sr.u_of(t0), BoundaryKind::rim};
    // The infinite side ends where the discs next to the root carry the crossing to their chord's
    // end: to first order at e_c = |W0| / (|z''| (sq - |c|)) from t0, whose ball's chord (centre
    // and D there) it is clipped to, not ball t0's: a segment tapering 0.5 -> 0.05 next to end 1,
    // the ray grazing, the root 2e-5 of u from the end: ball t0's chord ran 3.9 tol past the rim
    // of the discs that carry the crossing there. (e_c -> 0: ball t0's.)
    double inf_end = sq;  // |the infinite side's end - z|, on its side
    if (zpp != 0.0) {
        const double c = std::fabs(wp / zpp), room = sq - c;
        const double e_c = room > 0.0 ? std::min(std::fabs(w0) / (std::fabs(zpp) * room), L) : L;
        const double tc = t0 + side * e_c, dc = p.D(tc);
        if (e_c > 0.0 && dc > 0.0) {  // false for NaN
            const double zc = sr.l.z(tc) - z, sqc = std::sqrt(dc);
            inf_end = last_is_lo ? zc + sqc : sqc - zc;
        }
    }
    if (lo < -sq) lo = -sq;
    else if (last_is_lo) blo.kind = last_kind;
    if (hi > sq) hi = sq;
    else if (!last_is_lo) bhi.kind = last_kind;
    if (last_is_lo) hi = std::min(hi, inf_end);
    else lo = std::max(lo, -inf_end);
    if (!(lo <= hi)) return L;  // the swept part misses the chord
    blo.s = z + lo, bhi.s = z + hi;
    for (Boundary* b : {&blo, &bhi})
        if (b->kind != BoundaryKind::rim) {
            b->u = b->kind == BoundaryKind::cap0 ? 0.0 : 1.0;
            b->reportable = has_cap(caps, b->kind == BoundaryKind::cap0 ? 0 : 1);
        }
    out.push_back({blo, bhi});
    return L;
}

// W's floor in a range counting what its x and y inherit of the frame's rounding
// (kFrameRoundingUlps of l.rounding each, six times that in x' and y'), which noise_W (the
// rounding of the products alone) does not: far above it where the ray passes within a fraction
// of the radius of the centre curve in a narrow range restricted from a far wider one.
inline double frame_w_floor(const LocalSegment& l, const Polys& p) {
    const double xy_rounding = ::hairline::knobs::kFrameRoundingUlps * l.rounding;
    return std::max(p.noise_W, xy_rounding * (l.x.derivative().max_abs_coeff() + l.y.derivative().max_abs_coeff() +
                                              6.0 * (l.x.max_abs_coeff() + l.y.max_abs_coeff())));
}

// How far the world segment's discs over [ua, ub] move from disc ua: a bound of |p(u) - p(ua)| +
// |r(u) - r(ua)| over the whole stretch, by the hull of the differences' restriction to it (the
// differences from disc ua first, so that the restriction rounds relative to them, not to |P|;
// disc ua itself is exact at a segment end, and elsewhere rounded as the ends' formula had it
// rounded). The two ends alone do not bound it: a segment folding back onto itself (P0 == P3,
// P1 == P2) has p(1) = p(0) while its discs run half its length away and back (the end sweep from
// disc 0 to disc 1 then spanned 1.2% of the chord where the discs next to the end carry the ray's
// crossing across all of it).
inline double world_drift(const Segment& w, double ua, double ub) {
    if (!(ua >= 0.0 && ua <= 1.0 && ub >= 0.0 && ub <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
    // Read from ua towards ub: the segment reversed where ub < ua.
    const Segment s = ub >= ua ? w : w.reversed();
    const double a = ub >= ua ? ua : 1.0 - ua, b = ub >= ua ? ub : 1.0 - ub;
    const Vec3 q = s.point(a);
    const double rq = s.radius(a);
    double m = 0.0, mr = 0.0;
    Bernstein<3> c[4];
    for (int i = 0; i < 4; ++i) c[3].c[i] = s.r[i] - rq;
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) c[k].c[i] = (k == 0 ? s.p[i].x - q.x : k == 1 ? s.p[i].y - q.y : s.p[i].z - q.z);
    Bernstein<3> part[4];
    for (int k = 0; k < 4; ++k) part[k] = c[k].restrict(a, b);
    for (int i = 0; i < 4; ++i) {
        m = std::max(m, length(Vec3{part[0].c[i], part[1].c[i], part[2].c[i]}));
        mr = std::max(mr, std::fabs(part[3].c[i]));
    }
    // The restriction's rounding: a few ulps of the differences it combined.
    double scale = 0.0, rscale = 0.0;
    for (int i = 0; i < 4; ++i) {
        scale = std::max(scale, length(Vec3{c[0].c[i], c[1].c[i], c[2].c[i]}));
        rscale = std::max(rscale, std::fabs(c[3].c[i]));
    }
    return (m + mr) + 32.0 * DBL_EPSILON * (scale + rscale);
}

// The sweep of the discs next to an end whose z' vanishes just beyond it (the ray parallel, to a
// hair, to a disc at u = -du or 1 + du, 0 < du <= kSweepModelWidth): no root of z' inside, so
// neither the chord rules nor add_sweep see it, and N, tiny there, sinks into its noise (a ray
// 2e-8 from P0, tilted 3e-9 from end disc 0's plane, r = 1e-3: half the chord was missed). Over
// u in [0, L] (L = kSweepModelWidth) s = z + W / z' runs (z' has no root there) from the end
// disc's crossing (end_disc_offset, exact) to its value at L, through any fold between (from the
// world segment: sweep_folds), of which the end disc's chord part is in the solid; beyond L the
// pieces of N resolve the rest.
// add_end_sweep's first test, on the frame's values: |z'| at end `end` of the segment and the
// bound it must stay within for z' to vanish within kSweepModelWidth beyond that end (twice
// kSweepModelWidth of |z''|, in the range's local t, plus the rounding).
struct EndSlope {
    double zp, bound;
};
inline EndSlope end_slope(const SubRange& sr, const Polys& p, int end) {
    const double te = end == 0 ? 0.0 : 1.0, width = sr.b - sr.a;
    const double zpp = p.zp.derivative()(te);
    return {std::fabs(p.zp(te)), 2.0 * knobs::kSweepModelWidth / width * std::fabs(zpp) + p.noise_zp};
}

// The interval [lo, hi] at end `end` of the segment (at its u): a side flagged as crossing the end
// disc's face is that cap (reportable where the end is capped), the other a rim point.
inline Interval end_interval(double lo, double hi, bool lo_is_cap, bool hi_is_cap, double u, int end, Caps caps) {
    const BoundaryKind cap = end == 0 ? BoundaryKind::cap0 : BoundaryKind::cap1;
    Boundary b0{lo, u, lo_is_cap ? cap : BoundaryKind::rim}, b1{hi, u, hi_is_cap ? cap : BoundaryKind::rim};
    b0.reportable = !lo_is_cap || has_cap(caps, end);
    b1.reportable = !hi_is_cap || has_cap(caps, end);
    return {b0, b1};
}

// A decided wedge's intervals at end `end` (at its u): the piece [lo, hi] unless `other_only` (a
// caller that merges it into its own piece), and the piece from s_T where there are two.
template <int Cap>
void push_wedge(const FanWedge& fw, double u, int end, Caps caps, IntervalList<Cap>& out, bool other_only = false) {
    if (!other_only && !fw.empty) out.push_back(end_interval(fw.lo, fw.hi, fw.lo_is_cap, fw.hi_is_cap, u, end, caps));
    if (fw.has_other) out.push_back(end_interval(fw.other_lo, fw.other_hi, fw.other_lo_is_cap, fw.other_hi_is_cap, u, end, caps));
}

// Where local t0 of the range lies inside a fanned end's sliver (sliver_end; that end's radius not
// 0) and the fan's wedge decides, the discs there are the fan's: pushes the wedge's part and
// returns true, for a chord rule to stand aside. False otherwise (nothing pushed).
template <int Cap>
bool push_sliver_wedge(const SubRange& sr, const Polys& p, double t0, Caps caps, IntervalList<Cap>& out) {
    const int fe = sliver_end(sr, p, sr.u_of(t0));
    if (fe < 0 || sr.l.world->r[fe == 0 ? 0 : 3] == 0.0) return false;
    const double te = fe == 0 ? 0.0 : 1.0;
    const FanWedge fw = fanned_end_wedge(sr.l, fe, p.D(te));
    if (!fw.decided) return false;
    push_wedge(fw, sr.u_of(te), fe, caps, out);
    return true;
}

// The sweep's interval: from the end disc's crossing s_end to s_far, clipped to the end ball's
// chord (or to the chord of D = d_end where given: a ball about the end point that the swept discs
// hold), the end's side a cap crossing (reported where that end is capped).
// folds: the sweep's least and greatest crossings between its ends, where t(u) folds there
// (sweep_folds), widening it.
struct SweepFolds {
    double s_lo = std::numeric_limits<double>::quiet_NaN(), u_lo = 0.0;
    double s_hi = std::numeric_limits<double>::quiet_NaN(), u_hi = 0.0;
};
template <int Cap>
void push_end_sweep(const SubRange& sr, const Polys& p, int end, double s_end, double s_far, Caps caps, IntervalList<Cap>& out,
                    double d_end = std::numeric_limits<double>::quiet_NaN(), const SweepFolds& folds = {}) {
    const double te = end == 0 ? 0.0 : 1.0;
    const double d0 = d_end == d_end ? d_end : p.D(te);
    if (!(d0 > 0.0)) return;  // negated: NaN adds nothing
    const double z0 = sr.l.z(te), sq = std::sqrt(d0);
    double lo = std::min(s_end, s_far), hi = std::max(s_end, s_far);
    bool lo_is_cap = s_end <= s_far, hi_is_cap = !lo_is_cap;
    bool lo_fold = false, hi_fold = false;
    if (folds.s_lo < lo) lo = folds.s_lo, lo_is_cap = false, lo_fold = true;  // false for NaN
    if (folds.s_hi > hi) hi = folds.s_hi, hi_is_cap = false, hi_fold = true;
    if (lo < z0 - sq) lo = z0 - sq, lo_is_cap = false, lo_fold = false;
    if (hi > z0 + sq) hi = z0 + sq, hi_is_cap = false, hi_fold = false;
    if (!(lo <= hi)) return;
    Interval iv = end_interval(lo, hi, lo_is_cap, hi_is_cap, sr.u_of(te), end, caps);
    if (lo_fold) iv.lo = Boundary{lo, folds.u_lo, BoundaryKind::fold};
    if (hi_fold) iv.hi = Boundary{hi, folds.u_hi, BoundaryKind::fold};
    out.push_back(iv);
}

// The least and greatest crossings of a sweep from segment end ue to uf (inside the range) that
// lie between them, in the range's local s, where the world segment places them there
// (world_crossing_extent, to kSweepExtentTolerance of the segment's largest control radius);
// NaN (none) where they are the sweep's ends or the extent is not found. sign_placed: as
// world_disc_offset's.
inline SweepFolds sweep_folds(const SubRange& sr, double ue, double uf, bool sign_placed) {
    SweepFolds f;
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return f;
    const double ua = std::min(ue, uf), ub = std::max(ue, uf);
    const CrossingExtent ext = sweep_extent(l, ua, ub);
    if (!ext.ok) return f;
    auto s_of = [&](double u) {
        const double t = std::clamp((u - sr.a) / (sr.b - sr.a), 0.0, 1.0);
        return l.z(t) + world_disc_offset(l, u, sign_placed);
    };
    if (ext.u_lo > ua && ext.u_lo < ub) f.s_lo = s_of(ext.u_lo), f.u_lo = ext.u_lo;
    if (ext.u_hi > ua && ext.u_hi < ub) f.s_hi = s_of(ext.u_hi), f.u_hi = ext.u_hi;
    return f;
}

template <int Cap>
void add_end_sweep(const SubRange& sr, const Polys& p, int end, Caps caps, IntervalList<Cap>& out) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr || !(end == 0 ? sr.a == 0.0 : sr.b == 1.0)) return;
    // First the frame's own values, which the usual ray fails by far (end_slope).
    if (const EndSlope es = end_slope(sr, p, end); !(es.zp <= es.bound)) return;
    const WorldSlope ws = world_slope(l, end == 0 ? 0.0 : 1.0);
    if (!ws.resolved) return;  // parallel to the end disc: the chord rules' case
    const double du = -ws.zp() / world_curvature_slope(l, end);  // z' = 0 at u = end + du (first order)
    if (!(end == 0 ? (du < 0.0 && du >= -knobs::kSweepModelWidth) : (du > 0.0 && du <= knobs::kSweepModelWidth)))
        return;  // negated: NaN adds nothing
    const double width = sr.b - sr.a;
    const double te = end == 0 ? 0.0 : 1.0;
    const double tl = end == 0 ? std::min(1.0, knobs::kSweepModelWidth / width) : std::max(0.0, 1.0 - knobs::kSweepModelWidth / width);
    // The model has z' of one sign over [end, tl]: the quadratic's other root not between (the
    // world's z' at tl of the end's sign). (z' = 0 at u = -2.1e-6 and at 8.3e-6, next to a nearly
    // fanned end 0: the sweep from the end disc's crossing to tl's crossing ran across the second
    // root's pole and covered a gap of 0.034 r.)
    if (const WorldSlope wl = world_slope(l, sr.u_of(tl)); wl.resolved && (wl.zp() > 0.0) != (ws.zp() > 0.0)) return;
    const double zp_l = p.zp(tl);
    const double off = end_disc_offset(l, end);
    if (!(off == off) || zp_l == 0.0) return;
    // The far disc's crossing from the world segment too where it places it (world_disc_offset),
    // the frame's W / z' otherwise: over a range that is itself the sweep's width the frame's z'
    // there is the restriction's rounding. (Next to a near-fanned end 0, tangent 3e-6, in a range
    // 6.3e-9 wide: the frame put disc 6.3e-9's crossing 0.14 before the end disc's, where the
    // world has the discs' crossings run on from it the other way, and 0.14 was invented.)
    const double off_l = world_disc_offset(l, sr.u_of(tl));
    const double s_end = l.z(te) + off, s_far = l.z(tl) + (off_l == off_l ? off_l : p.W(tl) / zp_l);
    // The swept points lie in their discs' planes; a disc holds its point where it lies within the
    // disc's radius, so the chord they fill is that of the least radius over [end, tl] (the
    // restricted cubic's least coefficient), not the end disc's. (A tapering end, r' = -0.47 r
    // per unit u: the end ball's chord ran 4.7e-5 past the discs' rim, 1.6 tol.) The discs'
    // centres move along their normals to first order, which moves no crossing off its disc; their
    // second-order part (u^2 |p''| / 2, 5e-9 |p''| over the sweep) is not counted.
    const Bernstein<3> radii = l.r.restrict(std::min(te, tl), std::max(te, tl));
    const double r_end = l.r(te), r_least = std::max(radii.min_coeff(), 0.0);
    const double d_end = r_least < r_end ? p.D(te) - (r_end - r_least) * (r_end + r_least) : p.D(te);
    push_end_sweep(sr, p, end, s_end, s_far, caps, out, d_end, sweep_folds(sr, sr.u_of(te), sr.u_of(tl), false));
}

// z' at local t0 of the range from the world segment, in the range's local t (as p.zp); NaN where
// the world segment does not resolve it.
inline double world_zp_local(const SubRange& sr, double t0) {
    const WorldSlope ws = world_slope(sr.l, sr.u_of(t0));
    return ws.resolved ? ws.zp() / ws.dlen * (sr.b - sr.a) : std::numeric_limits<double>::quiet_NaN();
}
// How far (local t) either side of a root t0 of W the discs sweep its chord for a ray within a
// hair of the normal planes: W / z' runs through the chord's half length sqrt D as W moves by
// |z'| sqrt D, so |z'| sqrt D / |W'|.
inline double in_plane_sliver(const Polys& p, double t0, double zp0) {
    return std::fabs(zp0) * std::sqrt(std::max(p.D(t0), 0.0)) / std::fabs(p.W.derivative()(t0));
}

// Whether the discs that sweep the chord about a root t0 of W in an in-plane range (within
// |z'| sqrt D / |W'| of it, z' from the world segment) would reach past an end of the segment:
// then only one side's discs exist, which sweep the chord's part on the solid's side of the end
// disc's crossing (add_in_plane_end_sweep), not the whole chord. (W's root 1.3e-12 from u = 1,
// the ray 2e-12 rad from end disc 1's plane: the whole chord reached 0.43 past the end disc.)
// False where the world segment does not resolve z' there (the ray in the plane: both sides
// sweep the chord).
inline bool in_plane_sliver_past_end(const SubRange& sr, const Polys& p, double t0) {
    if (!(sr.a == 0.0 || sr.b == 1.0)) return false;
    const double need = in_plane_sliver(p, t0, world_zp_local(sr, t0));
    if (!(need == need)) return false;  // NaN (z' unresolved, or W' = 0): the chord stands
    return (sr.a == 0.0 && t0 - need < 0.0) || (sr.b == 1.0 && t0 + need > 1.0);
}

// The end of the segment (0 or 1) that a root t0 of W lies at exactly, where the world segment
// places the sign of the ray's slope to that end's disc (world_slope_sign) though world_slope does
// not resolve it; -1 otherwise. The discs there sweep the chord's part on one side of the end
// disc's crossing for any slope, however small (add_in_plane_end_sweep), not the whole chord.
inline int end_with_placed_slope(const SubRange& sr, double t0) {
    const int end = (sr.a == 0.0 && t0 == 0.0) ? 0 : ((sr.b == 1.0 && t0 == 1.0) ? 1 : -1);
    if (end < 0) return -1;
    const double u = end == 0 ? 0.0 : 1.0;
    return world_slope_sign(sr.l, u, u) != 0 ? end : -1;
}

// add_in_plane_end_sweep's sweep where the world's z' has opposite signs at the end (ue) and at
// the far disc (uf, local tf), each placed by world_slope_sign: its root u0 lies between, and as in
// add_stretch_sweep each side's discs carry the ray's point from their far disc's crossing off
// towards sign(W(u0) z') infinity, clipped to the end ball's chord (the discs are that ball to the
// drift, as there): the end's side from the end disc's crossing (a cap), the far side from disc
// uf's as rim points. u0 is bracketed (kSlopeRootHalvings) by points a and b where z''s sign is
// placed, one sign from the end to a and the other from b to uf, and W's sign (world_w_sign) must
// be one and the same at a and b (or a the end, and W 0 there). (End disc 0 1.1e-16 rad off the
// ray's direction, the ray through P0, z' = 0 at u = 5.5e-17: the end's discs sweep half the
// chord, from P0 on; disc 0's whole chord was reported.) Returns false, adding nothing, where a
// condition fails.
template <int Cap>
void push_clipped_rims(double s_a, double u_a, double s_b, double u_b, double z, double sq, IntervalList<Cap>& out,
                       const SweepFolds& folds = {});  // below
// The root of the world's z' between ua and ub (either order) where its placed signs there are
// opposite (sa at ua): bracketed by halving (bracket_slope_root) to [a, b], with z''s sign placed
// throughout [ua, a] and [b, ub]. False where the signs or that placement fail.
inline bool placed_slope_root_between(const LocalSegment& l, double ua, double ub, int& sa, double& a, double& b) {
    sa = world_slope_sign(l, ua, ua);
    const int sb = world_slope_sign(l, ub, ub);
    if (sa == 0 || sb != -sa) return false;
    a = ua, b = ub;
    bracket_slope_root(l, sa, a, b);
    return world_slope_sign(l, std::min(ua, a), std::max(ua, a)) == sa && world_slope_sign(l, std::min(b, ub), std::max(b, ub)) == sb;
}
template <int Cap>
bool add_in_plane_end_sweep_across_root(const SubRange& sr, const Polys& p, int end, double tf, bool cut, Caps caps,
                                        IntervalList<Cap>& out, bool* short_of_chord, Span* swept_root = nullptr) {
    const LocalSegment& l = sr.l;
    const double te = end == 0 ? 0.0 : 1.0, ue = te, uf = sr.u_of(tf);
    int se = 0;
    double a = 0.0, b = 0.0;  // z' has se's sign from the end to a, the other from b to uf
    if (!placed_slope_root_between(l, ue, uf, se, a, b)) return false;
    // W(u0)'s sign, one at a and b; or b's where a is still the end itself, whose W is 0 (the ray
    // through the end point): u0 lies within an ulp of u of the end there, where W is linear.
    const int wb = world_w_sign(l, b);
    int w0 = world_w_sign(l, a);
    if (w0 == 0 && a == ue) w0 = wb;
    if (w0 == 0 || wb != w0) return false;
    const double off_e = world_disc_offset(l, ue, true), off_f = world_disc_offset(l, uf, true), d0 = p.D(te);
    if (!(off_e == off_e) || !(off_f == off_f) || !(d0 > 0.0)) return false;  // NaN: unresolved
    const double z = l.z(te), sq = std::sqrt(d0), s_far = l.z(tf) + off_f;
    const double far_e = (w0 > 0) == (se > 0) ? kInfinity : -kInfinity;
    push_end_sweep(sr, p, end, z + off_e, far_e, caps, out, std::numeric_limits<double>::quiet_NaN(), sweep_folds(sr, ue, a, true));
    push_clipped_rims(s_far, uf, -far_e, 0.5 * (a + b), z, sq, out, sweep_folds(sr, b, uf, true));
    if (short_of_chord && cut) *short_of_chord = std::fabs(s_far - z) < sq;  // as add_in_plane_end_sweep
    if (swept_root) *swept_root = {std::min(a, b), std::max(a, b)};
    return true;
}

// add_in_plane_end_sweep's sweep where the world's z' has one sign at the end (ue) and at the far
// disc (uf) but the other at its vertex uv between them (world_slope_vertex_between): two roots,
// one on either side of uv. The end's half [ue, uv] is add_in_plane_end_sweep_across_root's sweep;
// in the far half each side of its root carries the ray's point from its own far disc's crossing
// (disc uv's, disc uf's) off towards sign(W z') infinity, clipped to the end ball's chord (the
// discs are that ball to the drift). (End 1 fanned to 2.6e-12, the ray along its disc's plane to
// 8e-13 rad: z' = 0 at 4.6e-13 and 9e-12 of u before the end, both inside the sweep's 1.25e-11;
// the sweep from disc 1's crossing to disc uf's, 1.4e-5 of the chord, left a gap of 0.031 in it.)
// Returns false, adding nothing, where a condition fails.
template <int Cap>
bool add_in_plane_end_sweep_across_two_roots(const SubRange& sr, const Polys& p, int end, double tf, double uv, bool cut, Caps caps,
                                             IntervalList<Cap>& out, bool* short_of_chord) {
    const LocalSegment& l = sr.l;
    const double te = end == 0 ? 0.0 : 1.0, uf = sr.u_of(tf);
    const double tv = std::clamp((uv - sr.a) / (sr.b - sr.a), 0.0, 1.0);
    int sv = 0;
    double a = 0.0, b = 0.0;  // z' has sv's sign from uv to a, the other from b to uf
    if (!placed_slope_root_between(l, uv, uf, sv, a, b)) return false;
    const int w0 = world_w_sign(l, a);
    if (w0 == 0 || world_w_sign(l, b) != w0) return false;
    const double off_v = world_disc_offset(l, uv, true), off_f = world_disc_offset(l, uf, true), d0 = p.D(te);
    if (!(off_v == off_v) || !(off_f == off_f) || !(d0 > 0.0)) return false;  // NaN: unresolved
    // The end's half first: it adds nothing where it declines.
    if (!add_in_plane_end_sweep_across_root(sr, p, end, tv, false, caps, out, nullptr)) return false;
    const double z = l.z(te), sq = std::sqrt(d0), s_far = l.z(tf) + off_f;
    const double far_v = (w0 > 0) == (sv > 0) ? kInfinity : -kInfinity;  // disc uv's side runs to sign(W z') inf
    push_clipped_rims(l.z(tv) + off_v, uv, far_v, 0.5 * (a + b), z, sq, out, sweep_folds(sr, uv, a, true));
    push_clipped_rims(s_far, uf, -far_v, 0.5 * (a + b), z, sq, out, sweep_folds(sr, b, uf, true));
    if (short_of_chord && cut) *short_of_chord = std::fabs(s_far - z) < sq;  // as add_in_plane_end_sweep
    return true;
}

// A root u0 of the world's z' inside a piece [t0, t1] of N (local t of the range) that the
// frame's z' cannot show (its coefficients on the piece not clear of their rounding, zp_rounding
// plus noise_zp): the world's z' placed (world_slope_sign) of opposite signs at the piece's two
// ends, u0 bracketed by halving (kSlopeRootHalvings), and W's world sign one and the same, not 0,
// on both sides of it. Then s = z + W / z' runs off to sign(W z') infinity as u nears u0 from
// either side, with the two signs on the two sides: the piece is two, which N's noise had joined
// across u0 (next to a nearly fanned end, tangent 1.3e-9, the ray through P3: a piece from a
// re-solved cluster's edge to the end was one interval across a gap of 1.4e-4 r). far: the sign
// of the infinity the part below u0 runs to; z and sq: disc u0's centre and chord half length.
struct SlopeRoot {
    bool found = false;
    double u = 0.0, z = 0.0, sq = 0.0;
    double a = 0.0;  // the end of the root's bracket on the piece's lower side
    double b = 0.0;  // ... and on its upper side
    int far = 0;
};
inline SlopeRoot slope_root_in_piece(const SubRange& sr, const Polys& p, double t0, double t1, double zp_rounding,
                                     const bool (&rim_end)[2]) {
    const LocalSegment& l = sr.l;
    SlopeRoot out;
    if (l.world == nullptr || l.ray == nullptr || !(t1 > t0)) return out;
    const Bernstein<2> zk = p.zp.restrict(t0, t1);
    const double floor = zp_rounding + p.noise_zp;
    if (zk.min_coeff() > floor || zk.max_coeff() < -floor) return out;  // the frame's z' has one sign: no root
    const double ua = sr.u_of(t0), ub = sr.u_of(t1);
    const int sa = world_slope_sign(l, ua, ua), sb = world_slope_sign(l, ub, ub);
    if (sa == 0 || sb != -sa) return out;
    // Both ends' discs hold the ray's point (the world's offsets inside their chords, to
    // offset_in_disc's slack: a piece's end at a root of N is a rim point, whose offset is its half
    // chord to rounding; next to a fanned end 1, the root of z' 2.9e-18 of u before it, such an end
    // 2.8e-16 past its rim had the split dropped, and with it the sweep out to the chord's end, an
    // entry 0.0028 late): each part then runs from a point of the solid out to the chord's end.
    // (Where an end's point lies off its disc, that part may hold no point at all: the piece is
    // left to the rules that know it. Unless that end lies within the root's final bracket, where
    // its part is the root's own neighbourhood, no stretch of its own: the other part still runs
    // from its end out to the chord's, and that end, off its disc, is no candidate of the piece.
    // (Next to a near-fanned end 1, the root of z' 1.2e-17 of u before it, disc 1's crossing 0.45
    // off its centre, outside it: the split was dropped, and the exit was the piece's other end,
    // 0.30 early.)) The offsets are taken where z''s sign is placed, as it is at both ends here
    // (next to a near-fanned end 0, tangent 6.9e-5, the root of z' 1.2e-22 of u after it, z'(0)
    // was -8.3e-22: placed in double-double to 1e-19 of itself, but below kWorldSlopeUlps of
    // |d| |p'|; disc 0's crossing, 1e-4 r from its centre, counted as off its disc, and the piece
    // ran across the root unsplit, covering a gap of 1.03 tol).
    // An end that is an isolated root of N (rim_end) is a rim point, in its disc whatever its
    // offset says: that is the half chord only to the root's placement, which W / z' magnifies next
    // to the root of z' (7.2e-8 of it past the rim next to a fanned end 1, tangent 3.3e-6, the root
    // of z' 1.5e-11 of u before the end: the split was dropped, and the piece covered a gap of 14 tol
    // between end disc 1's crossing and the far part's trough).
    bool off_disc[2];
    for (int i = 0; i < 2; ++i) off_disc[i] = !rim_end[i] && !world_point_in_disc(sr, p, i == 0 ? t0 : t1, true);
    if (off_disc[0] && off_disc[1]) return out;
    double a = ua, b = ub;  // z' has sa's sign at a, sb's at b
    bracket_slope_root(l, sa, a, b);
    if ((off_disc[0] && a != ua) || (off_disc[1] && b != ub)) return out;
    const int w0 = world_w_sign(l, a);
    if (w0 == 0 || world_w_sign(l, b) != w0) return out;
    const double u0 = 0.5 * (a + b), tm = std::clamp((u0 - sr.a) / (sr.b - sr.a), t0, t1);
    const double d = p.D(tm);
    if (!(d > 0.0)) return out;  // the ray misses ball u0 (NaN too): left as it was
    out.found = true;
    out.u = u0;
    out.a = a;
    out.b = b;
    out.z = l.z(tm);
    out.sq = std::sqrt(d);
    out.far = (w0 > 0) == (sa > 0) ? 1 : -1;
    return out;
}

// The same sweep in a range whose z' the frame cannot tell from 0 (range_intervals_clipped's
// in-plane case, which otherwise looks only at W's roots), at an end of the segment: the world
// segment still resolves z' at both ends of the range, of one sign (no root of z' between, so s =
// z + W / z' runs from the end disc's crossing to the range's far end's, through the folds between
// that sweep_folds finds). The ray
// within 1e-9 rad of end disc 0's plane, through its centre: the discs of u in [0, 6e-11] carry
// its point across half the chord (W's root at the end itself, so the chord rule's two-sided
// sliver does not fit), and the frame, whose z' over that range rounds to 0, saw only the entry.
// tf: the local t of the sweep's far end (the range's other end unless given).
template <int Cap>
// swept_root, where given, gets the world u bracket of the root of z' that the sweep ran across
// (add_in_plane_end_sweep_across_root's; untouched otherwise).
bool add_in_plane_end_sweep(const SubRange& sr, const Polys& p, int end, Caps caps, IntervalList<Cap>& out,
                            double tf = -1.0, bool* short_of_chord = nullptr, Span* swept_root = nullptr, double* t_far = nullptr) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr || !(end == 0 ? sr.a == 0.0 : sr.b == 1.0)) return false;
    const double te = end == 0 ? 0.0 : 1.0;
    if (!(tf >= 0.0)) tf = 1.0 - te;
    const double ue = end == 0 ? 0.0 : 1.0;  // the segment's end
    double uf = sr.u_of(tf);                  // the sweep's other
    // The sweep is clipped to the end ball's chord: it reaches only as far from the end as the
    // discs stay that ball to kStretchSweepDrift (centre and radius), and the pieces of N decide
    // beyond. (The local in-plane rule's sliver can run the whole range where W hardly moves: a ray
    // along a near-fanned end's tangent, through P0, of a hair that tapers fast, had the end ball's
    // chord end, 1 tol past the shrinking discs.)
    const Segment& w = *l.world;
    bool cut = false;  // the drift cut the sweep short of the range's far end
    const double allowed = knobs::kStretchSweepDrift * w.radius(ue);
    auto drift = [&](double u) { return world_drift(w, ue, u); };
    if (const double d0 = drift(uf); !(d0 <= allowed)) {
        const double u_over = uf;
        uf = ue + (uf - ue) * (0.5 * allowed / d0);  // the drift grows about linearly this close
        for (int k = 0; k < knobs::kSweepDriftHalvings && !(drift(uf) <= allowed); ++k) uf = ue + 0.5 * (uf - ue);
        if (!(drift(uf) <= allowed) || uf == ue) return false;  // negated: NaN too
        // Then as far out as the drift allows (kSweepDriftBisections between the two): the linear
        // estimate falls far short where the discs drift with a higher power of u - ue (radii
        // r(1) - 0.25 (1 - u)^3 next to end 1: cut at 1e-6 of u, where the crossings had run 0.13
        // of the way to the chord's end they reach at 7.7e-6, and the end ball's whole chord stood
        // for the rest).
        double bad = u_over;
        halve_on_sign(uf, bad, 1, knobs::kSweepDriftBisections, [&](double u) { return drift(u) <= allowed ? 1 : -1; });
        tf = std::clamp((uf - sr.a) / (sr.b - sr.a), 0.0, 1.0);
        cut = true;
    }
    const WorldSlope we = world_slope(l, ue), wf = world_slope(l, uf);
    // z' of one sign from the end to the far disc: resolved at both and of one sign there, or
    // (however small) placed throughout by the world segment's coefficients (world_slope_sign).
    const bool placed = world_slope_sign(l, std::min(ue, uf), std::max(ue, uf)) != 0;
    if (!placed && (!we.resolved || !wf.resolved || (we.zp() > 0.0) != (wf.zp() > 0.0)))
        return add_in_plane_end_sweep_across_root(sr, p, end, tf, cut, caps, out, short_of_chord, swept_root);
    // One sign at both, not placed between: two roots where the quadratic turns back between them.
    if (const double uv = placed ? std::numeric_limits<double>::quiet_NaN()
                                 : world_slope_vertex_between(l, std::min(ue, uf), std::max(ue, uf), we.zp() > 0.0 ? 1 : -1);
        uv == uv)
        return add_in_plane_end_sweep_across_two_roots(sr, p, end, tf, uv, cut, caps, out, short_of_chord);
    const double off_e = world_disc_offset(l, ue, placed), off_f = world_disc_offset(l, uf, placed);
    if (!(off_e == off_e) || !(off_f == off_f)) return false;  // NaN: unresolved
    if (short_of_chord && cut) {
        // Cut short with its far crossing still inside the end ball's chord: the discs beyond the
        // cut carry it on (short_of_chord tells the caller; t_far, where the cut is).
        const double d0 = p.D(te), sq = d0 > 0.0 ? std::sqrt(d0) : 0.0, s_far = l.z(tf) + off_f;
        *short_of_chord = std::fabs(s_far - l.z(te)) < sq;
        if (t_far) *t_far = tf;
    }
    push_end_sweep(sr, p, end, l.z(te) + off_e, l.z(tf) + off_f, caps, out, std::numeric_limits<double>::quiet_NaN(),
                   sweep_folds(sr, ue, uf, placed));
    return true;
}

// The ray's part between s_a (reached by disc u_a) and s_b (by disc u_b), in either order, inside
// the chord z +- sq, as rim points (a clipped end keeps the u of the disc it was reached by);
// widened to the sweep's folds between them where given (sweep_folds).
template <int Cap>
void push_clipped_rims(double s_a, double u_a, double s_b, double u_b, double z, double sq, IntervalList<Cap>& out,
                       const SweepFolds& folds) {
    const bool a_lo = s_a <= s_b;
    Boundary lo{std::min(s_a, s_b), a_lo ? u_a : u_b, BoundaryKind::rim};
    Boundary hi{std::max(s_a, s_b), a_lo ? u_b : u_a, BoundaryKind::rim};
    if (folds.s_lo < lo.s) lo = {folds.s_lo, folds.u_lo, BoundaryKind::fold};  // false for NaN
    if (folds.s_hi > hi.s) hi = {folds.s_hi, folds.u_hi, BoundaryKind::fold};
    if (lo.s < z - sq) lo.s = z - sq, lo.kind = BoundaryKind::rim;
    if (hi.s > z + sq) hi.s = z + sq, hi.kind = BoundaryKind::rim;
    if (lo.s <= hi.s) out.push_back({lo, hi});
}

// A wide noise cluster of N whose stretch [t0, t1] (local t of the range) neither the range's
// restriction nor the world segment resolves (kResolveMinSlopeRatio: the ray within a hair of the
// normal planes there, or the hair's sideways motion below its rounding next to a fanned end):
// over so short a stretch its discs are the first one to kStretchSweepDrift (checked on the world
// segment), so their part of the ray is where the ray's crossing with their planes sweeps (from
// the first disc's to the last's, the world's z' of one sign at both: no root between) inside
// that disc's ball. At an end of the segment the end's side is the end disc's crossing (a cap,
// as add_in_plane_end_sweep makes over a whole in-plane range). (A ray through P0, 6e-8 rad off
// the end disc's plane, r = 0.038: the discs of u in [0, 8e-9] carry its crossing across half the
// chord, where N saw a point.)
// Where the world's z' has opposite signs at the two ends, its root u0 lies inside: over the
// stretch W is affine in u (its next terms are below the drift) and z' monotone on either side of
// u0 (affine, or A - B (u - 1)^2 next to a stalled end), so s - z = W / z' is monotone on either
// side of its pole u0, where it runs off to sign(W(u0) z') infinity: each side sweeps from its far
// disc's crossing to that end of the chord (and where W(u0) is 0 the ray lies in disc u0's plane:
// its whole chord). (A near-fanned end, tangent 6e-8, z' = 0 at u0 = 5.9e-15 inside the cluster
// [0, 1.9e-7]: the two sides leave a gap of 0.16 r in the chord, which the piece running through
// the cluster from u = 0 had covered.)
// Returns whether the stretch's part was decided (then the pieces of N are cut at it).
template <int Cap>
bool add_stretch_sweep(const SubRange& sr, const Polys& p, double t0, double t1, Caps caps, IntervalList<Cap>& out,
                       Span* swept_root = nullptr) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return false;
    const Segment& w = *l.world;
    const double ua = sr.u_of(t0), ub = sr.u_of(t1);
    const double drift = world_drift(w, ua, ub);
    // Negated: NaN adds nothing.
    if (!(drift <= knobs::kStretchSweepDrift * std::min(w.radius(ua), w.radius(ub)))) return false;
    const int end = segment_end_of(sr, t0, t1);
    const WorldSlope wa = world_slope(l, ua), wb = world_slope(l, ub);
    // z''s sign placed over the whole stretch (world_slope_sign) will do for the one-sided case, as
    // for add_in_plane_end_sweep: the offsets come from the world segment too.
    const bool placed = world_slope_sign(l, ua, ub) != 0;
    if (!placed && (!wa.resolved || !wb.resolved)) return false;
    if (!placed && (wa.zp() > 0.0) != (wb.zp() > 0.0)) {
        const double d = p.D(t0), z = l.z(t0);
        const double off_a = world_disc_offset(l, ua), off_b = world_disc_offset(l, ub);
        if (!(d > 0.0) || !(off_a == off_a) || !(off_b == off_b)) return false;  // NaN: unresolved
        const double sq = std::sqrt(d);
        // u0 bracketed by halving on z''s placed sign (bracket_slope_root), not interpolated
        // between wa and wb: next to a stalled end z' is no affine function over the stretch (P1
        // == P3, P2 6e-12 off: z' = A - B (1 - u)^2 with its root 4.7e-9 of u inside a stretch
        // 6.2e-8 wide, where the interpolation put u0 at 3.5e-10; W's sign there was not placed,
        // and disc u0's whole chord covered a gap of 0.0084 in the solid).
        double a = ua, b = ub;
        bracket_slope_root(l, wa.zp() > 0.0 ? 1 : -1, a, b);
        const double u0 = 0.5 * (a + b);
        const int w0 = world_w_sign_at_slope_root(l, u0);
        if (w0 == 0) {
            const Boundary lo{z - sq, u0, BoundaryKind::rim}, hi{z + sq, u0, BoundaryKind::rim};
            out.push_back({lo, hi});
            return true;
        }
        // Side a runs from disc ua's crossing toward sign(W(u0) z'(ua)) infinity, side b likewise.
        const double s_a = l.z(t0) + off_a, s_b = l.z(t1) + off_b;
        const double far_a = (w0 > 0) == (wa.zp() > 0.0) ? kInfinity : -kInfinity;
        const double far_b = (w0 > 0) == (wb.zp() > 0.0) ? kInfinity : -kInfinity;
        // Each side with its folds from the world segment (sweep_folds): where P and Q all but
        // share the root, a side's crossings are no Moebius curve and fold back before the pole.
        auto side = [&](double s_near, double far, double u, double u_root, bool at_end) {
            const SweepFolds folds = sweep_folds(sr, u, u_root, true);
            if (at_end) {
                push_end_sweep(sr, p, end, s_near, far, caps, out, std::numeric_limits<double>::quiet_NaN(), folds);
                return;
            }
            // The chord's end is reached by the discs next to u0, the near end by disc u.
            push_clipped_rims(s_near, u, far, u0, z, sq, out, folds);
        };
        side(s_a, far_a, ua, a, end == 0);
        side(s_b, far_b, ub, b, end == 1);
        if (swept_root) *swept_root = {std::min(a, b), std::max(a, b)};
        return true;
    }
    if (end >= 0) return add_in_plane_end_sweep(sr, p, end, caps, out, end == 0 ? t1 : t0);
    const double off_a = world_disc_offset(l, ua, placed), off_b = world_disc_offset(l, ub, placed), d = p.D(t0);
    if (!(off_a == off_a) || !(off_b == off_b) || !(d > 0.0)) return false;  // NaN: unresolved
    push_clipped_rims(l.z(t0) + off_a, ua, l.z(t1) + off_b, ub, l.z(t0), std::sqrt(d), out, sweep_folds(sr, ua, ub, placed));
    return true;
}

// How far from t towards t_lim (local t of the range) one stretch sweep reaches: as far as its
// discs drift kStretchSweepDrift of the radius, read from either end of the stretch against the
// smaller radius, so that add_stretch_sweep (which reads it from the lower end in u) and, at an
// end of the segment, add_in_plane_end_sweep (from that end) take the stretch whole. (Read from
// ball t alone, a stretch cut at the bisection's limit failed the sweep's own test next to a
// fanned end 1, the chain stopped after the end sweep's 0.009 of the chord, and the end ball's
// whole chord stood; and one reaching end 1 from below was cut short inside the end sweep, a gap
// of 0.13 in the solid.) t itself where not even a bisection's step fits.
inline double stretch_reach(const SubRange& sr, double t, double t_lim) {
    const Segment& w = *sr.l.world;
    auto fits = [&](double m) {
        const double ua = sr.u_of(std::min(t, m)), ub = sr.u_of(std::max(t, m));
        const double allowed = knobs::kStretchSweepDrift * std::min(w.radius(ua), w.radius(ub));
        return world_drift(w, ua, ub) <= allowed && world_drift(w, ub, ua) <= allowed;
    };
    if (fits(t_lim)) return t_lim;
    double good = t, bad = t_lim;  // as add_in_plane_end_sweep's cut, in t
    halve_on_sign(good, bad, 1, knobs::kSweepChainBisections, [&](double m) { return fits(m) ? 1 : -1; });
    return good;
}

// The in-plane end sweep (add_in_plane_end_sweep) carried on past its drift cut, in an in-plane
// range, where no piece of N stands for the discs beyond: stretch sweeps (add_stretch_sweep) one
// after another, each as long as its discs stay its first ball to kStretchSweepDrift, until the
// ray's crossing leaves that ball's chord (the discs' part of the ray ends there) within at most
// kSweepChainSteps of them and inside the range. Returns whether the chain ended so, or at the
// range's far end (its sweeps then stand for the discs from the end to there, t_end); false
// otherwise, the sweeps it made added (points of the solid to the drift, as every sweep's). (End 0 tangent 7.5e-6, r' = 0.21, the ray
// 9e-10 rad off end disc 0's plane through P0: the discs of u in [0, 1.7e-6] carry its point from
// P0 to the rim, 0.05 along it; the end sweep, cut at 2.4e-7 by the radii's drift, reached
// 2.8679 of the 2.9074, and the cluster of W there took the end ball's whole chord from 2.8074.)
template <int Cap>
bool add_in_plane_end_chain(const SubRange& sr, const Polys& p, int end, Caps caps, IntervalList<Cap>& out, double* t_end = nullptr) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return false;
    bool short_of_chord = false;
    double t = -1.0;
    if (!add_in_plane_end_sweep(sr, p, end, caps, out, -1.0, &short_of_chord, nullptr, &t)) return false;
    const double t_lim = end == 0 ? 1.0 : 0.0;
    if (!short_of_chord) {  // the end sweep reached the chord's end (at its cut), or the range's
        if (t_end) *t_end = t > 0.0 && t < 1.0 ? t : t_lim;
        return true;
    }
    if (!(t > 0.0 && t < 1.0)) return false;
    for (int k = 0; k < knobs::kSweepChainSteps; ++k) {
        const double good = stretch_reach(sr, t, t_lim);  // the next stretch: [t, good]
        if (good == t) return false;
        const double ta = std::min(t, good), tb = std::max(t, good);
        if (!add_stretch_sweep(sr, p, ta, tb, caps, out)) return false;
        // Where the crossing at the stretch's far disc lies outside ball t's chord, the discs' part
        // of the ray has ended inside the stretch (clipped there); else it goes on.
        const double d = p.D(t), off = world_disc_offset_placed(l, sr.u_of(good));
        if (!(d > 0.0) || !(off == off)) return false;
        if (std::fabs(l.z(good) + off - l.z(t)) >= std::sqrt(d)) {
            if (t_end) *t_end = good;
            return true;
        }
        // At the range's far end, still inside the chord: the sweeps stand for every disc of
        // the range (those beyond are the next range's, solved there). (A planar segment, end 0
        // fanned to 9.4e-14 with P2 == P0, the ray from P0 itself in the plane, 9.5e-13 rad off
        // its normal: the chain ran the range, 3e-5 of u, and the balls' chords over its cluster
        // of W gave an exit at r0, where the discs sweep the other side of the chord only.)
        if (good == t_lim) {
            if (t_end) *t_end = t_lim;
            return true;
        }
        t = good;
    }
    return false;
}

// Stretch sweeps (add_stretch_sweep) one after another over [t0, t1] (local t of an in-plane
// range whose discs the world segment still tilts from the ray), each as long as the drift allows
// (stretch_reach), at most kSweepChainSteps; they decide every disc there, between W's roots as
// at them. True where every one was made (then they stand for those discs); false otherwise,
// appending nothing (and at once where the drift over [t0, t1] needs more steps than that). (A
// planar segment, end 0 fanned to 8.5e-13, the ray 1.5e-12 rad off its normal 3e-12 off P0, from
// 2 before: t = W / z' is finite over the fan, the ray's crossings sweep through the chord between
// W's clusters as well, and the balls' chords over the clusters gave an entry 0.13 before the
// discs' 1.99996.)
template <int Cap>
bool add_stretch_chain(const SubRange& sr, const Polys& p, double t0, double t1, Caps caps, IntervalList<Cap>& out) {
    if (sr.l.world == nullptr || sr.l.ray == nullptr || !(t0 < t1)) return false;
    const Segment& w = *sr.l.world;
    const double u0 = sr.u_of(t0), u1 = sr.u_of(t1);
    if (!(world_drift(w, u0, u1) <= knobs::kSweepChainSteps * knobs::kStretchSweepDrift * std::min(w.radius(u0), w.radius(u1))))
        return false;  // negated: NaN too
    const int from = out.size();
    double t = t0;
    for (int k = 0; k < knobs::kSweepChainSteps; ++k) {
        const double good = stretch_reach(sr, t, t1);
        if (good == t || !add_stretch_sweep(sr, p, t, good, caps, out)) break;
        if (good == t1) return true;
        t = good;
    }
    out.truncate(from);
    return false;
}

// The usual range in one go: z' clear of 0 throughout (kUnclippedSlopeMargin: s = z + W / z' is
// smooth there and no chord or in-plane rule applies) and not about to vanish just beyond an end
// of the segment (add_end_sweep's case), N convex, clearly positive at the range's ends inside the
// segment and clearly positive or clearly negative at an end of the segment: then {N <= 0} is one
// piece or none, its ends inside the range are N's only roots, refined by Newton without
// isolating them, and an end of the piece at an end of the segment with N < 0 there is that end
// disc's crossing (a cap, as the general solve takes it: s_at_end_disc). And S (s' = S / z'^2) of
// one sign on the piece, so s is monotone there and the piece's interval runs between its two
// ends (no fold). Appends that interval (or, where N's bound says no disc holds a point of the
// line, nothing) and returns true; returns false, appending nothing, where a condition is not met
// with room to spare, for the general solve.
// need_hi = false: where S has one sign on the whole range, the exit is computed only where it is
// an end disc's crossing (no root to refine); a rim exit is left as a lower bound, the entry's s
// (kind rim), as round::range_intervals does.
// Why it is exact: a convex N lies above its tangent at any t*, N(t) >= N(t*) + N'(t*) (t - t*),
// which bounds the trough from one evaluation; N'' >= 0 leaves at most two roots, one on each
// side of any point where N < 0, and none between two points where N < 0 (N lies below its
// chord there).
template <int Cap>
bool convex_piece(const SubRange& sr, const Polys& p, Caps caps, IntervalList<Cap>& out, bool need_hi = true) {
    const LocalSegment& l = sr.l;
    const double across = std::max(l.x.derivative().max_abs_coeff(), l.y.derivative().max_abs_coeff());
    const double margin = knobs::kUnclippedSlopeMargin * std::max(across, p.zp.max_abs_coeff());
    if (!(p.zp.min_coeff() > margin || p.zp.max_coeff() < -margin)) return false;  // NaN: general
    const Bernstein<10>& N = p.N;
    const double clear = knobs::kFastClearFloors * p.noise_N;
    const bool seg_end[2] = {sr.a == 0.0, sr.b == 1.0};
    const double n_end[2] = {N.c[0], N.c[10]};
    for (int e = 0; e < 2; ++e) {
        if (!(n_end[e] > clear || (seg_end[e] && n_end[e] < -clear))) return false;  // NaN: general
        // z' vanishing within kSweepModelWidth beyond the segment's end (add_end_sweep's test)
        // declines to the general solve that runs it.
        if (seg_end[e]) {
            const EndSlope es = end_slope(sr, p, e);
            if (!(es.zp > es.bound)) return false;
        }
    }
    const bool cut[2] = {n_end[0] < 0.0, n_end[1] < 0.0};  // the ray crosses end disc e's plane inside it
    const Bernstein<9> Np = N.derivative();
    const Bernstein<8> Npp = Np.derivative();
    // N'' coefficients are 10 * 9 second differences of N's, each off by at most 4 noise floors.
    if (!(Npp.min_coeff() > 10.0 * 9.0 * 4.0 * p.noise_N)) return false;
    // A point inside the piece: an end where N < 0, else the middle (on a monotone range, where
    // the hair passes the ray), else N's trough, where N' (rising: N is convex) vanishes, or the
    // end where it is least.
    double tm = cut[0] ? 0.0 : (cut[1] ? 1.0 : 0.5), nm = cut[0] ? n_end[0] : (cut[1] ? n_end[1] : N(tm));
    if (!(nm < -clear)) {
        tm = 0.0;
        if (Np.c[9] <= 0.0) {
            tm = 1.0;
        } else if (Np.c[0] < 0.0) {
            // Started where N''s chord crosses 0 (N' is nearly linear where N is nearly a parabola).
            tm = refine_bracketed([&](double t) { return std::pair{Np(t), Npp(t)}; }, 0.0, 1.0, -1,
                                  Np.c[0] / (Np.c[0] - Np.c[9]), knobs::kFastTroughTolerance);
        }
        nm = N(tm);
        const double bound = nm - std::fabs(Np(tm)) * std::max(tm, 1.0 - tm);
        if (bound > clear) return true;  // no disc holds a point of the line here
        if (!(nm < -clear)) return false;
    }
    // s monotone on the piece: S of one sign on the range (checked on the piece itself below
    // where it is not). S = A z' - W z'' with A = z'^2 + W' (fold_poly): where A's least value
    // times z''s least size outweighs |W| |z''| at their largest, S has the sign of z' (one sign
    // here) without its coefficients; they are built only where that bound does not decide.
    const FoldParts fp = fold_parts(p);
    const double zp_least = p.zp.min_coeff() > 0.0 ? p.zp.min_coeff() : -p.zp.max_coeff();
    const int zp_sign = p.zp.min_coeff() > 0.0 ? 1 : -1;
    const bool hull_decides = fp.A.min_coeff() * zp_least - p.W.max_abs_coeff() * fp.zpp.max_abs_coeff() > fp.noise;
    Bernstein<6> S;
    if (!hull_decides) S = fold_poly(p, fp);
    auto sign_of = [&](const Bernstein<6>& f) { return f.min_coeff() > fp.noise ? 1 : (f.max_coeff() < -fp.noise ? -1 : 0); };
    const int s_sign = hull_decides ? zp_sign : sign_of(S);
    // The piece's ends: an end of the range where N < 0 there, else the root of N on that side of
    // tm, started from N's parabola about tm.
    const double g1 = Np(tm), g2 = Npp(tm);
    const double disc_root = std::sqrt(std::max(g1 * g1 - 2.0 * g2 * nm, 0.0));
    auto fn = [&](double t) { return std::pair{N(t), Np(t)}; };
    const double tol = ::hairline::knobs::kRootTolerance;
    auto start = [&](int side) {  // side -1: the root below tm, +1: above
        const double guess = tm + (-g1 + side * disc_root) / g2;
        return side < 0 ? BracketedNewton(0.0, tm, 1, guess) : BracketedNewton(tm, 1.0, -1, guess);
    };
    auto root = [&](int side) {
        const BracketedNewton b = start(side);
        return refine_bracketed(fn, b.lo, b.hi, b.sign_lo, b.x, tol);
    };
    // The piece's end on one side (-1: its lo in t, +1: its hi): end disc e's crossing where the
    // piece reaches it, else the rim point at the root k of N on that side (D there is
    // W^2 / z'^2 >= 0 up to rounding, which s_at_rim absorbs).
    auto piece_end = [&](int side) { return cut[side < 0 ? 0 : 1] ? (side < 0 ? 0.0 : 1.0) : root(side); };
    // Both (lo, hi), the two roots in one loop where both are roots (the same answers).
    auto piece_ends = [&]() -> std::pair<double, double> {
        if (cut[0] || cut[1]) return {piece_end(-1), piece_end(1)};
        return refine_bracketed_pair(fn, start(-1), tol, fn, start(1), tol);
    };
    auto end_of = [&](int side, double k) {
        const int e = side < 0 ? 0 : 1;
        if (cut[e]) {
            const BoundaryKind kind = e == 0 ? BoundaryKind::cap0 : BoundaryKind::cap1;
            Boundary b{s_at_end_disc(l, e, s_at(l, p, k, p.D(k), -side)), sr.u_of(k), kind};
            b.reportable = has_cap(caps, e);
            return b;
        }
        return Boundary{s_at_rim(l, p, k, p.D(k), across, -side), sr.u_of(k), BoundaryKind::rim};
    };
    // Every decision above is the same whatever need_hi, so that the entry's last bits do not
    // depend on the query (a scene's first hit is the first of its all crossings, exactly).
    if (s_sign != 0) {
        // s rises with t (S > 0): the entry is the piece's first end, the exit its last; falls:
        // the other way round.
        const int entry_side = s_sign > 0 ? -1 : 1;
        if (need_hi) {
            const auto [k0, k1] = piece_ends();
            const Boundary entry = end_of(entry_side, entry_side < 0 ? k0 : k1);
            Boundary exit = end_of(-entry_side, entry_side < 0 ? k1 : k0);
            exit.s = std::max(exit.s, entry.s);  // a sliver of a piece: rounding may swap them
            out.push_back({entry, exit});
            return true;
        }
        const Boundary entry = end_of(entry_side, piece_end(entry_side));
        Boundary exit{entry.s, entry.u, BoundaryKind::rim};
        if (cut[entry_side < 0 ? 1 : 0]) {
            exit = end_of(-entry_side, piece_end(-entry_side));
            exit.s = std::max(exit.s, entry.s);
        }
        out.push_back({entry, exit});
        return true;
    }
    const auto [k0, k1] = piece_ends();
    if (sign_of(S.restrict(k0, k1)) == 0) return false;  // a fold on the piece: the general solve
    // (s_sign == 0 here, so S was built)
    const Boundary b0 = end_of(-1, k0), b1 = end_of(1, k1);
    out.push_back(b0.s <= b1.s ? Interval{b0, b1} : Interval{b1, b0});
    return true;
}

// The stretch [ta, tb] of the range (local t) made from the world segment instead of the range's
// cubics: its control points from p and p' at both ends (a cubic's Hermite form: Q1 = Q0 + h/3
// p'(ua), Q2 = Q3 - h/3 p'(ub), h = ub - ua) in double-double, in a frame about the same ray
// direction, z re-centred on Q0. Its cubics then keep the digits of their own size, where the
// range's restriction keeps those of the range's (|z| ~ 1 about a stretch 1e-7 long: z' kept
// two digits). The stretch's s plus `shift` (the range's z at ta) is the range's s. r is the
// range's, restricted (its size is the stretch's own). Only with the world segment. own, where
// given, gets x', y', z' from the double-double control points and the stretch points at it
// (l.own): a coordinate that barely changes over the stretch keeps its size's digits in the
// rounded cubic, not its changes' (the caller keeps *own alive while the stretch is solved).
inline SubRange world_stretch(const SubRange& sr, double ta, double tb, double& shift, OwnDerivatives* own = nullptr) {
    const LocalSegment& l = sr.l;
    const double ua = sr.u_of(ta), ub = sr.u_of(tb);
    const exact::DDPoint A = exact::dd_eval(*l.world, ua, *l.ray), B = exact::dd_eval(*l.world, ub, *l.ray);
    double hh, hl;
    exact::two_sum(ub, -ua, hh, hl);
    const double third = 1.0 / 3.0;
    const exact::DD h3 = exact::DD{hh, hl} * exact::DD{third, std::fma(-3.0, third, 1.0) / 3.0};
    exact::DD q[4][3];  // Q_i - o
    for (int k = 0; k < 3; ++k) {
        q[0][k] = A.w[k];
        q[1][k] = A.w[k] + h3 * A.dp[k];
        q[2][k] = B.w[k] - h3 * B.dp[k];
        q[3][k] = B.w[k];
    }
    const RayFrame f = make_frame(*l.ray);
    auto along = [](const Vec3& e, const exact::DD* v) {
        return exact::dd(e.x) * v[0] + exact::dd(e.y) * v[1] + exact::dd(e.z) * v[2];
    };
    SubRange out;
    out.a = ua, out.b = ub;
    const exact::DD z0 = along(f.e3, q[0]);
    exact::DD xs[4], ys[4], zs[4];
    for (int i = 0; i < 4; ++i) {
        xs[i] = along(f.e1, q[i]), ys[i] = along(f.e2, q[i]), zs[i] = along(f.e3, q[i]) - z0;
        out.l.x.c[i] = xs[i].hi + xs[i].lo;
        out.l.y.c[i] = ys[i].hi + ys[i].lo;
        out.l.z.c[i] = zs[i].hi + zs[i].lo;
    }
    if (own != nullptr) {
        // 3 (c_i+1 - c_i) from the double-double values, before they were rounded: a stretch 5.6e-8
        // long whose y stays within 9e-15 of -0.125 keeps y' to four digits in its rounded cubic,
        // and W / z' (y y' / z') to three.
        for (int i = 0; i < 3; ++i) {
            const exact::DD dx = exact::dd(3.0) * (xs[i + 1] - xs[i]), dy = exact::dd(3.0) * (ys[i + 1] - ys[i]),
                            dz = exact::dd(3.0) * (zs[i + 1] - zs[i]);
            own->x.c[i] = dx.hi + dx.lo;
            own->y.c[i] = dy.hi + dy.lo;
            own->z.c[i] = dz.hi + dz.lo;
        }
        out.l.own = own;
    }
    out.l.r = l.r.restrict(ta, tb);
    out.l.rmax = out.l.r.max_coeff();
    out.l.rounding = l.rounding;
    out.l.world = l.world;
    out.l.ray = l.ray;
    shift = l.z(ta);
    return out;
}

// Whether a stretch's restricted cubics tell its derivatives from their rounding (see
// kResolveMinSlopeRatio).
inline bool resolvable(const LocalSegment& q) {
    const double m = std::max(q.x.max_abs_coeff(), std::max(q.y.max_abs_coeff(), q.z.max_abs_coeff()));
    const double err = 8.0 * DBL_EPSILON * m;
    const double side = std::max(q.x.derivative().max_abs_coeff(), q.y.derivative().max_abs_coeff());
    // Negated: NaN is not resolvable.
    return q.z.derivative().max_abs_coeff() >= knobs::kResolveMinSlopeRatio * err &&
           side >= knobs::kResolveMinSideRatio * err && m == m;
}

}  // namespace detail

// Appends the unmerged intervals (local s) of the ray line inside the part of the solid over one
// sub-range; ends that lie on an open cap are marked not reportable. Not clipped to [smin, smax].
// Polynomials are in the sub-range's local t; boundaries carry the segment's u.
namespace detail {
// The end (0 or 1) of the segment that a root t0 (local t of the range) of W or z' lies at, to
// twice the root tolerance; -1 otherwise.
inline int root_end(const SubRange& sr, double t0) {
    const double end_tol = 2.0 * ::hairline::knobs::kRootTolerance / (sr.b - sr.a);
    return (sr.a == 0.0 && t0 <= end_tol) ? 0 : (sr.b == 1.0 && t0 >= 1.0 - end_tol) ? 1 : -1;
}
// Whether the world segment gives W one resolved sign (world_w_sign) at end `end` of the segment,
// at the far end of the uncertainty of the frame's root t0 of W next to it (the root tolerance, or
// w_floor / |W'(t0)|) and midway, that uncertainty within kSweepModelWidth of u: W is taken as
// affine over so short a stretch, so no root of it lies there and the ray is in no disc's plane (a
// pair of roots closer than that, W touching 0 between the three points, is not told apart).
inline bool world_w_clear_at_end(const SubRange& sr, const Polys& p, int end, double t0, double w_floor) {
    const double width = sr.b - sr.a;
    const double dt = std::max(2.0 * ::hairline::knobs::kRootTolerance / width, w_floor / std::fabs(p.W.derivative()(t0)));
    if (!(dt * width <= knobs::kSweepModelWidth)) return false;  // negated: NaN (W' = 0) decides nothing
    const double te = end == 0 ? 0.0 : 1.0, tf = end == 0 ? std::min(1.0, t0 + dt) : std::max(0.0, t0 - dt);
    const int we = world_w_sign(sr.l, sr.u_of(te));
    return we != 0 && world_w_sign(sr.l, sr.u_of(tf)) == we && world_w_sign(sr.l, sr.u_of(0.5 * (te + tf))) == we;
}
}  // namespace detail

// swept_roots: where a caller solving this range as a stretch of its own keeps the roots of z'
// that a two-sided stretch sweep decided (their world u brackets, add_stretch_sweep), in this
// solve or the stretches it solves again in turn: the chord rule leaves those roots to the sweep.
template <int Cap>
void range_intervals_clipped(const SubRange& sr, Caps caps, IntervalList<Cap>& out, int depth = 0, bool try_fast = true,
                             SmallVec<Span, 8>* swept_roots = nullptr) {
    SmallVec<Span, 8> own_swept_roots;
    SmallVec<Span, 8>& decided_roots = swept_roots != nullptr ? *swept_roots : own_swept_roots;
    const LocalSegment& l = sr.l;
    const Polys p = make_polys(l);
    const bool thin = below_rounding(l);  // every disc thinner than the frame's rounding
    if (p.D.max_coeff() < 0.0 || thin) {  // the discs lie inside the balls: nothing to meet, unless
        // the balls miss by less than the rounding next to a zero-radius tip (tip_witness)
        append_tip_point(sr, p.D.max_coeff(), thin, exact::disc_margin, BoundaryKind::rim, out);
        return;
    }
    // Not on a plane-clipped range narrower than kUnclippedBelowWidth: its restricted cubics keep
    // only a few digits of their derivatives, which N's noise floor does not count, and the fast
    // path has no world check of its piece (a range 1.6e-12 wide at a zero-radius tip P3 that the
    // ray passes 1e-16 off: N's convex trough made a touch, where the discs there cross the ray
    // 12.6 radii out). The general solve checks its pieces on the world segment.
    if (depth == 0 && try_fast && !(sr.b - sr.a < knobs::kUnclippedBelowWidth) && detail::convex_piece(sr, p, caps, out)) return;
    const double width = sr.b - sr.a;

    const double across = std::max(l.x.derivative().max_abs_coeff(), l.y.derivative().max_abs_coeff());
    if (p.zp.max_abs_coeff() <= std::max(p.noise_zp, knobs::kInPlaneSlope * across)) {
        // z' == 0 (or as good as, kInPlaneSlope): every normal plane contains the ray direction,
        // so the ray meets a disc only by lying in its plane, where W = 0.
        // W's floor here also counts what x and y carry of the frame's rounding (kFrameRoundingUlps
        // of l.rounding each, and 6 times that in x', y'): noise_W scales with |x x'|, which is
        // far below it where the ray passes within rounding of the centre curve, and W's root
        // there is all that places the chord. (P0 == P2 == P3, P1 - P0 = 1e-6 z, the ray through
        // P0 in end disc 0's plane: W(0) came out 5e-22 of rounding against a floor of 2.6e-26,
        // and disc 0's chord, the solid's widest, was not found.)
        // Unless the world tilts the discs from the ray over the whole range, stretch by stretch:
        // then their crossings sweep (add_stretch_chain). Not for a nearly untilted ray, whose
        // crossings lie far off but next to W's roots (the untilted rule below takes those).
        // (Both tests once per range: the parts below ask them again.)
        const bool untilted = detail::world_untilted(l), nearly_untilted = detail::world_nearly_untilted(l);
        if (!nearly_untilted && detail::add_stretch_chain(sr, p, 0.0, 1.0, caps, out)) return;
        const double w_floor = detail::frame_w_floor(l, p);
        RootList<8> wr;
        find_roots(p.W, 0.0, 1.0, w_floor, knobs::kPieceClusterWidth / width, wr);
        // Besides W's roots: over a range so short that its discs are one ball to the drift, with
        // z''s sign placed by the world, the discs' crossings sweep s = z + W / z' from the first
        // disc's to the last's (add_stretch_sweep), which holds the ray's point wherever |W| <=
        // |z'| sqrt D, W vanishing or not. (Next to an end 0 of tangent 4.5e-12, the ray 1e-10 rad
        // off its disc's plane and within 1e-6 r of the centre curve at the end: |W| < |z'| sqrt D
        // for 1.2e-6 of u, 0.44 of the chord, where W has no root past 1e-7.)
        detail::add_stretch_sweep(sr, p, 0.0, 1.0, caps, out);
        for (const RootSpan& r : wr) {
            if (!r.cluster) {
                if (detail::in_plane_sliver_past_end(sr, p, r.lo)) continue;
                // A root at an end of the segment that the world segment does not have: W in
                // double-double of one sign, resolved, at the end, at the far end of the root's
                // uncertainty (the root tolerance, or w_floor / |W'|, within kSweepModelWidth of
                // u) and between, says the ray lies in none of those discs' planes. (A range
                // 1.8e-6 wide next to an end 0 fanned to 6.6e-13, the ray parallel to every disc
                // of the fan and 0.05 off end disc 0's plane: the restricted cubics had lost the
                // end's tangent, W(0) came out 0, and the end ball's chord was invented.)
                if (const int end = detail::root_end(sr, r.lo); end >= 0 && detail::world_w_clear_at_end(sr, p, end, r.lo, w_floor))
                    continue;
                // At the segment's end itself with the slope placed but not resolved: the end's
                // sweep (made below as well) stands for the chord where it can be made, the chord
                // where it cannot, or where the discs' drift cut it short inside the chord (the
                // discs beyond carry it on, and no piece of N is solved here: a segment shrunk to
                // 1e-12, its sweep cut to 1e-6 of u, reached 0.065 of the half chord's 0.5).
                if (const int end = detail::end_with_placed_slope(sr, r.lo); end >= 0) {
                    bool short_of_chord = false;
                    if (detail::add_in_plane_end_sweep(sr, p, end, caps, out, -1.0, &short_of_chord) && !short_of_chord) continue;
                }
                detail::add_chord(sr, p, r.lo, kInfinity, out);
                continue;
            }
            // W = 0 over a whole u-range (a segment that is a single point, or an arc about the
            // ray): the ray lies in every normal plane there and meets each disc in its ball's
            // chord, so that part of the solid is the round solid over the range. Unless the
            // world segment says the ray is not in those planes (its z' resolved, of one sign, at
            // both ends of the part): then W is only within the frame's noise there, and the part
            // is the sweep of its discs' planes (add_stretch_sweep; a ray through P0, 4e-7 rad off
            // end disc 0's plane, had the end ball's whole chord).
            // Nearly untilted (within kNearlyUntiltedSlope of normal to a planar segment), the ray
            // crosses its discs' planes far from them but next to W's roots, where it passes
            // through their chords as an untilted ray would (untilted_margin): the roots' chords.
            // (A planar segment, end 0 fanned to 2.7e-11, the ray 2.7e-17 rad off normal to it,
            // 8e-13 off P0, from 0.01 below: the stretch sweep was not made, and the part, which
            // holds the chord of the disc at W's root u = 6.7e-5, the solid's only interval, was
            // dropped.)
            if (!untilted && nearly_untilted && detail::untilted_part_chord(sr, p, r.lo, r.hi, out))
                continue;
            {
                const detail::WorldSlope wa = detail::world_slope(l, sr.u_of(r.lo)), wb = detail::world_slope(l, sr.u_of(r.hi));
                // Of opposite signs there, z' has a root inside the part, on either side of which
                // the discs sweep out to one end of the chord (add_stretch_sweep's two sides),
                // where the sweep can be made; the balls' chords otherwise. (Next to a fanned
                // end 0, z' = 0 at u = 1.5e-9 and the ray through P0: the discs before the root
                // sweep half the chord; the ball's whole chord was reported.)
                // Where the sweep cannot be made (its discs drift) and the world's z' is of one
                // sign but within kInPlaneSlope of |p'| at both ends, the in-plane picture holds
                // after all: the balls' chords, below. (A straight segment whose parameter turns
                // back at u0, the ray perpendicular to it through the fold's plane: W's cluster
                // about u0 spans 2.7e-5 of u, d . p' = 1.2e-17 there, 3.6e-13 of |p'|; the part
                // was dropped, and with it the whole chord.)
                // (Also where the world places z''s sign over the part without resolving it at
                // the ends: the ray tilted from the discs by less than world_slope resolves; a
                // planar segment, the ray tilted 9.5e-18 rad from normal to its plane, 1e-15 from
                // P3, had ball 1's chord, where the discs there cross the ray 1774 radii away.)
                if ((wa.resolved && wb.resolved) || detail::world_slope_sign(l, sr.u_of(r.lo), sr.u_of(r.hi)) != 0) {
                    const bool swept = detail::add_stretch_sweep(sr, p, r.lo, r.hi, caps, out);
                    if (swept) continue;
                    if ((wa.zp() > 0.0) == (wb.zp() > 0.0) &&
                        !(detail::world_slope_in_plane(l, sr.u_of(r.lo), wa) && detail::world_slope_in_plane(l, sr.u_of(r.hi), wb)))
                        continue;
                }
            }
            // The part reaching a segment end whose disc the ray is parallel to exactly (the
            // world's d.T is 0) but not in (W's world sign there is not 0): the discs next to the
            // end, tilted by z'', cross the ray on one side only, the one-sided sweep's (add_sweep),
            // not the balls' chords. (A ray leaving end disc 1's rim, 8e-17 off its plane: the
            // ball's chord gave an exit where the solid is missed.) Only where they are tilted: the
            // world's d.p'' or d.p''' not 0 (a planar segment and a ray normal to its plane: every
            // disc contains the ray's direction, and the balls' chords at W's roots stand).
            if (const int end = detail::segment_end_of(sr, r.lo, r.hi); end >= 0) {
                const double te = end == 0 ? 0.0 : 1.0;
                const detail::WorldSlope we = detail::world_slope(l, te);
                if (we.dt.hi == 0.0 && we.dt.lo == 0.0) {
                    const int w_end = detail::world_w_sign(l, te);
                    // Where the sweep declines (returns 0: the ray too far off the end disc's
                    // plane for its model, which leaves such a ray to N's pieces, and an in-plane
                    // range has none), the part is taken as untilted, below. (A near-fanned end 1,
                    // tangent 6e-9, the ray across the segment's plane 2e-7 r off disc 1's: the
                    // fan's discs turn through the ray's plane 1.2e-9 of u from the end, and the
                    // whole chord, the solid's only interval, was lost.)
                    if (detail::discs_tilted_next_to_end(l, end) && w_end != 0 &&
                        detail::add_sweep(sr, p, te, end == 0 ? +1 : -1, l.tangent(te), caps, out) > 0.0)
                        continue;
                    // Untilted (every disc there contains the ray's direction), the ray meets a
                    // disc only in its plane, at an exact root of W: where the world gives W one
                    // nonzero sign at the end and at the part's other end, the part (a cluster of
                    // W's roots within its noise, over which W is as good as affine) holds none,
                    // and no chord. (A planar segment, the ray normal to its plane from 1.1e-16 off
                    // P3, 6e-17 off end disc 1's plane: disc 1's chord gave an exit at 0.25.)
                    // Where the part's other end is untilted too, W's one sign there and at the end
                    // is not enough: the part need not be affine (next to an end 0 fanned to
                    // 2.8e-11, with T and P2 - P1 opposed, p' vanishes 2.4e-10 of u inside, where
                    // the discs turn about the ray, and W dips below 0 and back within the part:
                    // the end ball's chord, the solid's only interval, was dropped). The world's W
                    // must stay clear of 0 over it (world_w_clear_over), as inside the segment.
                    const double uo = sr.u_of(end == 0 ? r.hi : r.lo);
                    const detail::WorldSlope wo = detail::world_slope(l, uo);
                    const bool untilted_part = wo.dt.hi == 0.0 && wo.dt.lo == 0.0;
                    if (w_end != 0 && detail::world_w_sign(l, uo) == w_end &&
                        (!untilted_part || detail::world_w_clear_over(l, sr.u_of(r.lo), sr.u_of(r.hi))))
                        continue;
                }
            }
            // Inside the segment the same: untilted over the part (the world's d.p' exactly 0 at
            // both its ends), the ray meets a disc only at an exact root of W, and where the world's
            // W stays clear of 0 over the part (world_w_clear_over) it holds none.
            if (detail::world_w_clear_over(l, sr.u_of(r.lo), sr.u_of(r.hi))) continue;
            // Tilted or not, where the world has the ray cross every disc's plane of the part
            // outside its ball, it meets none of them (world_discs_miss_over).
            if (detail::world_discs_miss_over(l, sr.u_of(r.lo), sr.u_of(r.hi), p.D.restrict(r.lo, r.hi).max_coeff())) continue;
            // Untilted throughout, the ray meets a disc only at an exact root of W: where the
            // world confines the part's roots to a sliver about one, that root's ball decides
            // (untilted_part_chord), not the balls' chords over the whole part.
            if (untilted && detail::untilted_part_chord(sr, p, r.lo, r.hi, out)) continue;
            // At a segment end whose disc the ray crosses (tilted, however little), the discs of
            // the part sweep from the end disc's crossing, and on past the part where its end sweep
            // was cut short (add_in_plane_end_chain), not the balls' whole chords.
            // The chain stands for the discs from the end to where it ended (t_end); the part's
            // discs beyond, where it ended inside the part, are solved on their own: more roots of W
            // there carry the ray's crossing back into the chord (P1 == P3 and P2 1.1e-8 off, the ray
            // 1.8e-12 rad off normal to the planar segment: the chain left the chord 2e-6 of u from
            // the end, and W's roots at 1 - 1.9e-4, 1 - 9.7e-5 and 1 - 2.4e-5 hold the solid's exit).
            if (const int end = detail::segment_end_of(sr, r.lo, r.hi); end >= 0) {
                double t_end = -1.0;
                if (detail::add_in_plane_end_chain(sr, p, end, caps, out, &t_end)) {
                    const double lo = end == 0 ? std::max(r.lo, t_end) : r.lo, hi = end == 0 ? r.hi : std::min(r.hi, t_end);
                    // By stretch sweeps, or for an untilted or nearly untilted ray (the latter's
                    // test holds both) W's roots' chords, or else the balls' chords over them.
                    if (lo < hi && !detail::add_stretch_chain(sr, p, lo, hi, caps, out) &&
                        !(nearly_untilted && detail::untilted_part_chord(sr, p, lo, hi, out)))
                        round::range_intervals(SubRange{restrict(sr.l, lo, hi), sr.u_of(lo), sr.u_of(hi)}, out);
                    continue;
                }
            }
            const SubRange part{restrict(sr.l, r.lo, r.hi), sr.u_of(r.lo), sr.u_of(r.hi)};
            round::range_intervals(part, out);
        }
        detail::add_in_plane_end_sweep(sr, p, 0, caps, out);
        detail::add_in_plane_end_sweep(sr, p, 1, caps, out);
        return;
    }

    // At an end disc the ray is exactly parallel to (parallel_sweep_at), the discs within the
    // one-sided sweep's model width are the sweep's (add_sweep, its side from the world's W): N
    // and W there are W's rounding over a z' that vanishes at the end, and a piece of N or a root
    // of W wholly inside that width is dropped. (A ray along x past end disc 0's rim, 1e-17 off
    // its plane: the restricted range's W at the end, -1.6e-18 against the world's positive sign,
    // and the discs about u = 1.28e-11 met the ray 1.25 early, a touch invented where they cross
    // it outside their rims, by N's piece there and by the chord at W's root.)
    double swept_to[2] = {-1.0, 2.0};  // within [0, swept_to[0]] or [swept_to[1], 1]
    bool parallel_at[2] = {false, false};  // parallel_sweep_at, once per end (the cluster rule too)
    for (int e = 0; e < 2; ++e) {
        parallel_at[e] = detail::parallel_sweep_at(sr, p, e);
        if (parallel_at[e]) {
            const double te = e == 0 ? 0.0 : 1.0;
            const double L = detail::add_sweep(sr, p, te, e == 0 ? +1 : -1, l.tangent(te), caps, out);
            if (L > 0.0) swept_to[e] = e == 0 ? L : 1.0 - L;
        }
    }

    SmallVec<Span, 12> solved_stretches;  // the clusters of N solved again or swept below (local t)
    if (p.N.min_coeff() <= 0.0) {
        RootList<24> roots;
        find_roots(p.N, 0.0, 1.0, p.noise_N, knobs::kPieceClusterWidth / width, roots);
        SmallVec<Span, 24> pieces;
        nonnegative_spans(-1.0 * p.N, roots, pieces);
        // Wide noise clusters (kResolveClusterWidth) are solved again on their own; the pieces are
        // cut at them, their new ends being interior points like the ends of the range (flagged
        // in `inner`, bit 0: lo, bit 1: hi).
        SmallVec<Span, 12> resolved;
        SmallVec<SubRange, 12> stretches;  // the same, made again (world_stretch, or restricted), then solved
        SmallVec<double, 12> shifts;        // ... their s's offset from the range's (world_stretch)
        OwnDerivatives own[12];             // ... a world stretch's derivatives (by stretch slot)
        if (depth < knobs::kMaxClusterResolves)
            for (const RootSpan& r : roots) {
                if (!(r.cluster && (r.hi - r.lo) * width >= knobs::kResolveClusterWidth)) {
                    // A narrower noise cluster at a segment end is not solved again, and the piece
                    // through it takes its candidate at the cluster's edge; but next to a fanned
                    // end's pole the discs inside it may carry the ray's crossing a long way (end 0
                    // fanned to 1.7e-5 with P2 == P0's x, the ray through the pole: t jumps from
                    // end disc 0's 0 to 3.97 within 1e-13 of u, and creeps 3.2e-12 on to the
                    // cluster's edge at 6.6e-13, a gap between the pieces on either side). Their
                    // sweep (add_stretch_sweep, exact to kStretchSweepDrift) is added.
                    if (r.cluster && detail::segment_end_of(sr, r.lo, r.hi) >= 0 && l.world != nullptr &&
                        l.ray != nullptr)
                        detail::add_stretch_sweep(sr, p, r.lo, r.hi, caps, out);
                    continue;
                }
                // A cluster at an end disc the ray is exactly parallel to (parallel_sweep_at) and
                // within the one-sided sweep's model width there: the sweep (add_sweep) over the
                // cluster's discs stands for them, and it is not solved again. Re-solved, the
                // restricted W at the end is the restriction's rounding (ulps of |x| against an
                // |x'| scaled by the stretch's width), whose sign may be the other side's (a thick
                // segment, the ray exactly parallel to end disc 0 and 1e-17 off its plane: W / z'
                // ran the discs next to the end out to that disc's rim, an exit 0.135 late, where
                // they run to -inf). The sweep ends at the cluster's far edge, where the piece
                // beyond takes over (the sweep's model width, 1e-4 of u, put its first-order end
                // 1e-7 past that piece's: a gap). A wider cluster is solved again whole.
                if (const int end = detail::segment_end_of(sr, r.lo, r.hi);
                    end >= 0 && parallel_at[end]) {
                    const double te = end == 0 ? 0.0 : 1.0;
                    const double L = detail::add_sweep(sr, p, te, end == 0 ? +1 : -1, l.tangent(te), caps, out, r.hi - r.lo);
                    if (r.hi - r.lo <= L) {  // the pieces are cut at the cluster, no solve (shift NaN)
                        resolved.push_back({r.lo, r.hi});
                        stretches.push_back(sr);
                        shifts.push_back(std::numeric_limits<double>::quiet_NaN());
                        continue;
                    }
                }
                // The stretch from the world segment (world_stretch: its cubics and their own
                // derivatives in double-double) wherever it is known, not only where the restricted
                // cubics' derivatives fall below their rounding as a whole (resolvable): they may
                // do so in part of the stretch only. (Next to an end 0 of tangent 7.1e-13, P0 ==
                // P2, a cluster 6.7e-4 wide whose derivatives grow like u^2 from ~1e-16 of its
                // coefficients at the discs that meet the ray to 2e-10 at its far end: N there
                // came out positive at 1.4 times its floor where the discs hold the ray, and the
                // exit was 0.012 early.)
                double shift = 0.0;
                SubRange q = l.world != nullptr && l.ray != nullptr
                                 ? detail::world_stretch(sr, r.lo, r.hi, shift, stretches.size() < 12 ? &own[stretches.size()] : nullptr)
                                 : SubRange{restrict(l, r.lo, r.hi), sr.u_of(r.lo), sr.u_of(r.hi)};
                if (!detail::resolvable(q.l)) {
                    // Swept: the pieces are cut at the stretch (no solve of it; shift NaN), whose
                    // part the sweep is.
                    Span root_bracket{-1.0, -1.0};  // (none)
                    bool swept = detail::add_stretch_sweep(sr, p, r.lo, r.hi, caps, out, &root_bracket);
                    if (swept && root_bracket.lo >= 0.0 && !decided_roots.full()) decided_roots.push_back(root_bracket);
                    // At a segment end, where the stretch's discs drift too far for one sweep of
                    // them all: the end's sweep as far as they stay the end ball
                    // (add_in_plane_end_sweep cuts it there), deciding the stretch where its far
                    // crossing has left the chord by then. (End 1 fanned to 1.2e-12, the ray 6e-14
                    // rad off the fan's planes: a cluster 4.6e-7 wide whose radii drift 1.1e-6 r,
                    // the fan's discs carrying the ray's point from end disc 1's face to the rim
                    // within 2e-13 of u; a touch at the face was all that was found.)
                    if (!swept) {
                        const int end = detail::segment_end_of(sr, r.lo, r.hi);
                        bool short_of_chord = false;
                        swept = end >= 0 && detail::add_in_plane_end_sweep(sr, p, end, caps, out, end == 0 ? r.hi : r.lo, &short_of_chord) &&
                                !short_of_chord;
                    }
                    if (swept) {
                        resolved.push_back({r.lo, r.hi});
                        stretches.push_back(q);
                        shifts.push_back(std::numeric_limits<double>::quiet_NaN());
                    }
                    continue;
                }
                resolved.push_back({r.lo, r.hi});
                stretches.push_back(q);
                shifts.push_back(shift);
            }
        for (const Span& k : resolved) solved_stretches.push_back(k);
        std::uint8_t inner[24] = {};
        if (!resolved.empty() && !cut_spans(pieces, resolved, inner)) {
            // more parts than slots (never seen): no re-solve, the pieces as found
            resolved.clear();
            stretches.clear();
        }
        if (!pieces.empty()) {
            const FoldParts fp = fold_parts(p);
            const Bernstein<6> S = fold_poly(p, fp);
            const double noise_S = fp.noise;
            // What the range's z' coefficients, 3 (c_i+1 - c_i) of z's, carry of z's rounding.
            const double zp_rounding = 8.0 * 3.0 * DBL_EPSILON * l.z.max_abs_coeff();
            // The wedges of the fanned segment ends this range reaches, once for all its pieces
            // (their end candidates and the sliver rule below ask them).
            bool fan_at[2] = {false, false};
            detail::FanWedge fan_wedge[2];
            if (l.world != nullptr && l.ray != nullptr)
                for (int e = 0; e < 2; ++e)
                    if ((e == 0 ? sr.a == 0.0 : sr.b == 1.0) && detail::fanned_end(*l.world, e)) {
                        fan_at[e] = true;
                        fan_wedge[e] = detail::fanned_end_wedge(l, e, std::max(p.D(e == 0 ? 0.0 : 1.0), 0.0));
                    }
            for (int ki = 0; ki < pieces.size(); ++ki) {
                const Span& k = pieces[ki];
                if (k.hi <= swept_to[0] || k.lo >= swept_to[1]) continue;  // the sweep's
                // A piece whose middle the world segment puts outside its disc, where the frame's W
                // / z' there is not to be trusted (frame_offset_error beyond kFrameOffsetPrecision
                // of the half chord): every disc of a piece holds the ray's point, so this one is
                // N's noise. (Inside a fanned end 1's sliver, tangent 4e-11, two roots of N 3.6e-13
                // of u apart bounded a piece where the world has the ray cross those discs 20 radii
                // out: a touch of 1.6 r invented.)
                if (l.world != nullptr && l.ray != nullptr) {
                    const double tm = 0.5 * (k.lo + k.hi), dm = p.D(tm), sqm = std::sqrt(std::max(dm, 0.0));
                    if (detail::frame_offset_error(l, p, tm) > knobs::kFrameOffsetPrecision * std::max(l.r(tm), 0.0)) {
                        const double off = detail::world_disc_offset(l, sr.u_of(tm));
                        if (off == off && !detail::offset_in_disc(off, sqm, detail::world_offset_reach(l, sr.u_of(tm)))) continue;
                    }
                }
                Boundary lo{kInfinity, sr.u_of(k.lo), BoundaryKind::rim}, hi{-kInfinity, sr.u_of(k.lo), BoundaryKind::rim};
                Boundary &lo_ = lo, &hi_ = hi;  // the candidates' part below a root of z' (see split)
                // A piece that reaches a fanned end whose wedge decides: the wedge stands for the
                // fan's discs (its sliver, fan_sliver, from the end), so the piece's other
                // candidates there add nothing (N's noise joins the fan's pieces across the
                // root of z' where its normals turn through one normal to the ray: a chord end
                // from past that root covered the gap between s_a and s_T).
                double fan_lo = -1.0, fan_hi = 2.0;  // candidates at u in (0, fan_lo) or (fan_hi, 1) are the fan's
                if (fan_at[0] && fan_wedge[0].decided && k.lo == 0.0) fan_lo = detail::fan_sliver(*l.world, 0);
                if (fan_at[1] && fan_wedge[1].decided && k.hi == 1.0) fan_hi = 1.0 - detail::fan_sliver(*l.world, 1);
                // A root of the world's z' inside the piece, which the frame's z' (within its
                // rounding there) does not show: s = z + W / z' runs off to sign(W z') infinity
                // on either side of it, so the piece is two, each reaching out to the end of disc
                // u0's chord on its side (detail::slope_root_in_piece). Candidates above u0 go to
                // the second (lo2, hi2).
                // (Not where a decided fan's wedge stands for the discs at an end of the piece.)
                const bool fan_decides = fan_lo >= 0.0 || fan_hi <= 1.0;
                // Which of the piece's ends are isolated roots of N inside the range (rim points;
                // not a cluster's edge, nor a re-solved stretch's seam).
                bool rim_end[2] = {false, false};
                for (const RootSpan& r : roots)
                    if (!r.cluster) {
                        rim_end[0] = rim_end[0] || (r.hi == k.lo && k.lo > 0.0 && !(inner[ki] & 1));
                        rim_end[1] = rim_end[1] || (r.lo == k.hi && k.hi < 1.0 && !(inner[ki] & 2));
                    }
                detail::SlopeRoot split =
                    fan_decides ? detail::SlopeRoot{} : detail::slope_root_in_piece(sr, p, k.lo, k.hi, zp_rounding, rim_end);
                Boundary lo2 = lo, hi2 = hi;
                bool off_disc = false;  // set where the world puts a candidate's point outside its disc
                // What D may lack of 0 at an isolated root of N from the root's placement alone: N
                // = D z'^2 - W^2 is within its noise there, so D >= -(noise_N + |N|) / z'^2 where z'
                // is clear of its rounding (kRimRootBallSlack caps it; elsewhere 0: such a root
                // says nothing of D). (A straight segment met end-on, x and y constant: N = D z'^2,
                // its root placed to noise_N / |N'| had D = -1.7e-15, 3.5 noise_D, and the piece's
                // entry was dropped: an interval of 0.10 reported as a touch at its exit.)
                auto rim_root_d_slack = [&](double t) {
                    const double zp = p.zp(t);
                    if (!(std::fabs(zp) > zp_rounding + p.noise_zp)) return 0.0;
                    const double slack = (p.noise_N + std::fabs(p.N(t))) / (zp * zp);
                    const double r = l.r(t);
                    return slack <= knobs::kRimRootBallSlack * r * r ? slack : 0.0;
                };
                // seam: t is a piece's new end at a re-solved stretch's edge (see below).
                auto consider = [&](double t, BoundaryKind kind, bool rim_root, int inward = 0, bool seam = false,
                                    double zp_beyond = std::numeric_limits<double>::quiet_NaN()) {
                    // Above u0, or at it where u0 rounds to the bracket's upper end (a root of z'
                    // within 1e-16 of a fanned end 1: u0 rounded to 1, and the end disc's
                    // crossing joined the lower part, covering a gap of 0.5 r between the two).
                    const double ut = sr.u_of(t);
                    const bool upper = split.found && (ut > split.u || (ut == split.u && ut >= split.b));
                    Boundary& lo = upper ? lo2 : lo_;
                    Boundary& hi = upper ? hi2 : hi_;
                    if (const double u = sr.u_of(t); (u > 0.0 && u < fan_lo) || (u < 1.0 && u > fan_hi)) return;
                    // Every point of a piece has D >= W^2/z'^2 >= 0 (disc u lies in ball u). A
                    // candidate with D clearly negative is an artefact of a cluster where N is
                    // near 0 only because z' and W both are (the ray near a normal plane that
                    // it does not meet): it bounds nothing.
                    const double d = p.D(t);
                    if (d < -p.noise_D && !(rim_root && d >= -rim_root_d_slack(t))) return;
                    // At a fanned end of the segment the discs within a sliver of u sweep a
                    // wedge of the end ball, which the frame's W / z' there (its z' rounding)
                    // cannot see: the wedge's part of the ray stands for the end's candidate. So
                    // it does for a piece's new end at a re-solved stretch inside the sliver: the
                    // stretch's discs are the fan's, whose candidates its own solve leaves to the
                    // wedge, and the piece runs on into it. (Its own s there lay 3.3e-13 short of
                    // the wedge's, the drift of the fan's centres from the end point: a gap.)
                    const int at_end = detail::segment_end_of(sr, t, t);
                    int fe = at_end;
                    if (fe < 0 && seam) fe = detail::sliver_end(sr, p, sr.u_of(t));
                    if (fe >= 0 && fan_at[fe]) {
                        const detail::FanWedge& fw = fan_wedge[fe];  // D there is d
                        if (fw.decided) {
                            // The fan's piece from the end disc's face on its own; the other is this
                            // piece's. (At the segment's end u, also for a seam inside the sliver.)
                            const double ue = fe == 0 ? 0.0 : 1.0;
                            detail::push_wedge(fw, ue, fe, caps, out, true);
                            if (fw.empty) return;
                            const Interval w = detail::end_interval(fw.lo, fw.hi, fw.lo_is_cap, fw.hi_is_cap, ue, fe, caps);
                            if (w.lo.s < lo.s) lo = w.lo;
                            if (w.hi.s > hi.s) hi = w.hi;
                            return;
                        }
                    }
                    // W's sign at a root of z' inside the cluster past t (z' of the other sign
                    // beyond it), from the world segment.
                    const int w_pole = (zp_beyond == zp_beyond && (p.zp(t) > 0.0) != (zp_beyond > 0.0))
                                           ? detail::world_w_sign_at_slope_root(l, sr.u_of(t))
                                           : 0;
                    // A piece reaching a segment end just past which (by less than u's resolution)
                    // the world's z' has its root: the discs before that root carry the ray's point
                    // out to a chord end (pole_inside_end_side), where the piece ends; the end
                    // disc's crossing lies past the root, the end rule's sweep. (P0 == P3, end 1
                    // tangent 2.7e-6, the ray parallel to end disc 1 to 1e-16 and 8e-5 from P3:
                    // the piece ended at the frame's W / z' there, P3's own crossing, and the half
                    // chord before it, 0.149, was missed.)
                    if (at_end >= 0 && !rim_root && d > 0.0 && !split.found) {  // (split: the piece is cut at that root already)
                        if (const int side = detail::pole_inside_end_side(l, at_end); side != 0) {
                            const double s_end = l.z(t) + side * std::sqrt(d);
                            if (s_end < lo.s) lo = {s_end, sr.u_of(t), BoundaryKind::rim};
                            if (s_end > hi.s) hi = {s_end, sr.u_of(t), BoundaryKind::rim};
                            return;
                        }
                    }
                    double s = rim_root ? detail::s_at_rim(l, p, t, d, across, inward) : detail::s_at(l, p, t, d, inward, zp_beyond, w_pole);
                    const bool cap_end = kind == BoundaryKind::cap0 || kind == BoundaryKind::cap1;
                    const double past_pole =
                        cap_end ? detail::chord_end_past_pole(l, p, t, d, zp_beyond, w_pole) : std::numeric_limits<double>::quiet_NaN();
                    if (past_pole == past_pole) {
                        // The end disc's crossing lies on the far side of a root of z' in the
                        // cluster the piece begins with: not joined to the piece, whose start is
                        // the chord end W / z' comes in from past the root (the end's own point is
                        // the one-sided sweep's there).
                        s = past_pole;
                        kind = BoundaryKind::rim;
                    } else if (cap_end) {
                        // The end disc's crossing, where the world puts it inside that disc: where
                        // N's last coefficient is < 0 only by its noise (a cluster at the end), the
                        // ray may cross the end disc's plane far out, and that point is no candidate
                        // (off_disc: the cluster's inner edge stands for it, at_inner_edge). (End 1
                        // fanned to 1.7e-12, the ray 1e-3 rad off parallel to its disc: the crossing
                        // 148 off its centre, r = 0.36, was the piece's exit, 148 late.)
                        const int e = kind == BoundaryKind::cap0 ? 0 : 1;
                        const double off_e = detail::end_disc_offset(l, e);
                        if (off_e == off_e && !detail::offset_in_disc(off_e, std::sqrt(std::max(d, 0.0)), detail::world_offset_reach(l, e))) {
                            off_disc = true;
                            return;
                        }
                        s = detail::s_at_end_disc(l, e, s);
                    } else if ((seam || (!rim_root && ((t == 0.0 && sr.a > 0.0) || (t == 1.0 && sr.b < 1.0)))) &&
                               d > 0.0) {
                        // A piece running on into the next range: both ranges give s at this
                        // split point, from restrictions that keep fewer digits of z' and W the
                        // narrower they are; next to a normal plane W / z' magnifies that (a
                        // grazing ray's chord split 4.5e-12 apart there). Both take it from the
                        // world segment instead, by the same computation, so that the two sides
                        // meet and merge. The same where a piece meets a re-solved stretch: the
                        // piece's new end (seam) and the stretch's end (a range end of its own
                        // solve) are one point, whose s next to a fanned end W / z' gave 7.8e-6
                        // apart on the two sides (a gap inside the solid).
                        const double off = detail::world_disc_offset(l, sr.u_of(t));
                        const double sq = std::sqrt(d);
                        if (off == off) s = l.z(t) + std::clamp(off, -sq, sq);
                    } else if ((kind == BoundaryKind::fold || (kind == BoundaryKind::rim && (rim_root || t == 0.0 || t == 1.0))) &&
                               (!(std::fabs(p.zp(t)) > zp_rounding) ||
                                (l.world != nullptr &&
                                 detail::frame_offset_error(l, p, t) > knobs::kFrameOffsetPrecision * std::max(l.r(t), 0.0)))) {
                        // A fold candidate, or a piece's end at an end of the segment that is no
                        // root of N, where the range's z' is below its own rounding (a re-solved
                        // stretch next to an end disc's plane: its restricted z keeps |z|'s ulps,
                        // not z''s): W / z' there says nothing, and its clamp to the chord picked
                        // an end at random. The world segment says where the ray meets disc u's
                        // plane, and whether that point lies in the disc at all (if not, this is
                        // no candidate). (A ray 6e-12 from P0, 3e-12 off end disc 0's plane: disc
                        // 0's whole chord was reported, where the discs sweep half of it; a ray
                        // parallel to end disc 1, 7e-7 off it, next to an end tangent of 6e-8: a
                        // stretch's end at u = 1, where N is within noise of 0, took the end ball's
                        // chord end, 0.19 r before the solid.) So for the side of a root of N
                        // there: the frame's W / z' took the wrong one (a re-solved stretch next to
                        // a nearly fanned end whose W, 1e-20, had the wrong sign: a gap of 0.44 r
                        // covered). Wherever double-double places z''s sign there, not only where
                        // it resolves it (world_disc_offset_placed): next to an end 1 tangent 6.7e-9,
                        // the ray within rounding of P3 and all but parallel to end disc 1, a fold
                        // candidate at u = 1 kept the frame's W / z', the chord's end, for the
                        // world's crossing 0.75 r from P3 inside that disc (an exit 0.025 late).
                        const double off = detail::world_disc_offset_placed(l, sr.u_of(t));
                        const double sq = std::sqrt(std::max(d, 0.0));
                        if (rim_root) {
                            // A root of N is a rim point, the chord end on the side of W / z'
                            // (s_at_rim): the world's offset gives only that side (W / z' at a
                            // root placed to N's noise moves fast; the chord end does not).
                            // Only where that offset lies inside the disc: the frame's root is
                            // then N's noise, and the rim its piece ends at lies on that side.
                            // Except where the piece, going on past the root (away from its inside,
                            // `inward`), reaches an end of the segment whose end disc the world has
                            // the ray cross inside it: N there is < 0 as at the root's point, and
                            // the piece runs on to that end disc (whose crossing the end's own
                            // candidates give); the root's point is then the world's, not a chord end.
                            // (Next to near-fanned ends, roots of N in re-solved stretches 1e-13 of
                            // u from the end: an exit 0.042 late past end disc 0's crossing, an
                            // entry 0.056 early before end disc 1's, an exit 0.35 late.)
                            if (off != 0.0 && std::fabs(off) < sq) {
                                const int toward = inward > 0 ? 0 : (inward < 0 ? 1 : -1);
                                bool on_to_end = false;
                                if (toward >= 0 && (toward == 0 ? sr.a == 0.0 : sr.b == 1.0)) {
                                    const double te = toward == 0 ? 0.0 : 1.0;
                                    on_to_end = detail::world_point_in_disc(sr, p, te) &&
                                                detail::world_slope_sign(l, std::min(sr.u_of(t), sr.u_of(te)), std::max(sr.u_of(t), sr.u_of(te))) != 0;
                                }
                                // Not on to an end disc: the rim the piece ends at is where the
                                // world's crossing leaves the discs on the way out, on the side it
                                // leaves them (world_exit_side), not necessarily the side of the
                                // root's own offset (next to a near-fanned end 0, the root 1.4e-11
                                // of u from it, the crossing ran up across the centre towards a root
                                // of z' at 8e-17 of u and left through the chord's far end: the
                                // near end, off's side, was an entry 0.0049 early).
                                // (Not where off puts the point on the rim itself, to
                                // kRimPointPrecision of the half chord: the crossing leaves the
                                // disc there, on off's side, and the halving, which assumes one
                                // way out, can land past a root of z' beyond it; next to a fanned
                                // end 0, tangent 8.7e-6, the ray through P0: a rim root 3.3e-6 of
                                // u before a root of z', its point 6.4e-9 of sq inside, took the
                                // other chord end, and an interval of 0.27 was lost.)
                                const bool on_rim = std::fabs(off) >= (1.0 - knobs::kRimPointPrecision) * sq;
                                int side = off > 0.0 ? 1 : -1;
                                if (!on_to_end && !on_rim && toward >= 0)
                                    if (const int ws = detail::world_exit_side(sr, p, t, toward == 0 ? 0.0 : 1.0); ws != 0) side = ws;
                                s = on_to_end ? l.z(t) + off : l.z(t) + side * sq;
                            } else if (off == off && off != 0.0 && inward != 0 && !split.found) {
                                // The world puts the root's point outside its disc: the frame's
                                // root is its rounding's (a re-solved stretch's x and y keep the
                                // frame's), not the rim. Where the world has the ray's point
                                // inside the disc at the piece's other end, the piece begins at
                                // the world's rim between the two (world_rim_between), and its
                                // point there is the candidate. (Next to an end 0 fanned to
                                // 6.7e-12, a root of N 1.7e-12 of u from the end, where the world
                                // has the point 1.56 r out and its rim lies at 8.9e-12, took the
                                // chord's far end: an exit 0.078 late.) Not across a root of the
                                // world's z' in the piece (split's): the offset runs through
                                // infinity there, and the halving can land in the other part,
                                // whose rim it is not (next to an end 1 fanned to 2e-10, a gap of
                                // 1.9e-4 was covered).
                                const double other = inward > 0 ? k.hi : k.lo;
                                double t_rim = t, off_rim = off;
                                // Its point there is the chord end on its offset's side: the
                                // rim, where |offset| = sq, lies between the last point found inside
                                // and the next outside, and next to a pole of W / z' the offset
                                // jumps between adjacent doubles of u (end 1 tangent 1.9e-5, z' = 0
                                // within 1e-20 of u = 1, the rim 48 ulps of u before it: from 0.989
                                // to 1.009 of the half chord from one ulp to the next, and the last
                                // inside point's offset put the entry 0.0056 late).
                                if (detail::world_rim_between(sr, p, other, t, t_rim, off_rim)) {
                                    t = t_rim;
                                    const double sq_rim = std::sqrt(std::max(p.D(t), 0.0));
                                    s = l.z(t) + std::copysign(sq_rim, off_rim);
                                }
                            }
                        } else if (off == off) {
                            if (!detail::offset_in_disc(off, sq, detail::world_offset_reach(l, sr.u_of(t)))) {
                                off_disc = true;
                                return;
                            }
                            s = l.z(t) + std::clamp(off, -sq, sq);
                        }
                    } else if (kind == BoundaryKind::rim && !rim_root && d > 0.0 && l.world != nullptr &&
                               detail::frame_offset_error(l, p, t) > knobs::kFrameOffsetPrecision * std::max(l.r(t), 0.0)) {
                        // A piece's end at the edge of a noise cluster of N inside the range, where
                        // the frame's W / z' is not to be trusted either: the world's point, where
                        // it lies in its disc (a point of the solid, the candidate the frame's
                        // stands for); otherwise the frame's, as before. (A segment stalling at P3,
                        // end tangent 1.1e-7, the ray through P3 and a root of the world's z' 2.1e-13
                        // of u inside end 1: in a twice re-solved stretch, whose x and y inherit the
                        // frame's rounding, the edge 1.6e-10 of u before the end had W / z' 0.46 r
                        // off, past P3 where the world's point lies 0.017 r before it: an exit late.)
                        const double ut = sr.u_of(t);
                        const double off = detail::world_disc_offset_placed(l, ut);
                        const double sq = std::sqrt(d);
                        if (off == off && detail::offset_in_disc(off, sq, detail::world_offset_reach(l, ut))) s = l.z(t) + std::clamp(off, -sq, sq);
                    } else if (rim_root && kind == BoundaryKind::rim && inward != 0 && d > 0.0 && l.world != nullptr && !split.found &&
                               std::fabs(p.W(t) / p.zp(t)) < (1.0 - knobs::kRimPointPrecision) * std::sqrt(d)) {  // false for NaN
                        // A root of N whose point the frame's own W / z' puts inside its disc (by
                        // more than kRimPointPrecision): the root is placed only to the frame's
                        // rounding of W and z', and where the discs turn fast (next to a near-cusp)
                        // the crossing sweeps across the disc within that error. Where the world
                        // puts the point inside its disc too, the rim lies on past it, away from the
                        // piece's inside: the world's rim within kRimRefineWidth of u there
                        // (world_exit_side's search) is the piece's end, whichever form s took above
                        // (s_at's disc point or s_at_rim's chord end). Every point the search passes
                        // is the world's crossing inside its disc, a point of the solid: the piece
                        // only grows by it. (P0 == P3, the curve turning back at u = 1/3 with |p'| ~
                        // 1e-5 |p''|: a frame's root 4.2e-11 of u off the world's, where the crossing
                        // moves 1.7e6 per unit of u, put the exit 1.6 tol early; P2 4.5e-7 off P0 ==
                        // P3, a frame's root 5.9e-9 of u past the turn, the world's rim 1.3e-12 of u
                        // past the turn: the chord end there, the ball's far one, left a gap of 6e-8
                        // between the turn's one-sided sweep and the piece.)
                        const double sq = std::sqrt(d);
                        const double off = detail::world_disc_offset_placed(l, sr.u_of(t));
                        if (off == off && std::fabs(off) < (1.0 - knobs::kRimPointPrecision) * sq) {
                            const double reach = knobs::kRimRefineWidth / (sr.b - sr.a);
                            const double t_end = inward > 0 ? std::max(0.0, t - reach) : std::min(1.0, t + reach);
                            double t_rim = t;
                            if (const int ws = detail::world_exit_side(sr, p, t, t_end, &t_rim); ws != 0) {
                                t = t_rim;
                                s = l.z(t) + ws * std::sqrt(std::max(p.D(t), 0.0));
                            }
                        }
                    }
                    if (split.found && kind != BoundaryKind::cap0 && kind != BoundaryKind::cap1) {
                        // About a root of z' that the frame's z' cannot show, its W / z' says
                        // nothing: the world segment's offset places the candidate (a rim root
                        // 1e-15 of u past that root had the chord's far end, where the world
                        // puts the point 0.2 r inside it).
                        // Except where that point lies outside its disc, off a root of N (whose
                        // point is the rim, to the root's placement): then the candidate is no point
                        // of the solid, and clamped to the chord it invented one (next to a
                        // near-fanned end 1, the root of z' 1.2e-23 of u before it, the end's
                        // crossing 3.8e13 off its centre stood as the chord's near end: an entry
                        // 0.09 early).
                        // (The offset wherever double-double places z''s sign: here, next to the
                        // root, z' is below world_slope's resolution as a rule.)
                        const double ut = sr.u_of(t);
                        const double off = detail::world_disc_offset_placed(l, ut);
                        const double sq = std::sqrt(std::max(d, 0.0));
                        if (off == off && !rim_root && !detail::offset_in_disc(off, sq, detail::world_offset_reach(l, ut))) {
                            off_disc = true;
                            return;
                        }
                        if (off == off) s = l.z(t) + std::clamp(off, -sq, sq);
                    }
                    if (s < lo.s) lo = {s, sr.u_of(t), kind};
                    if (s > hi.s) hi = {s, sr.u_of(t), kind};
                };
                // A piece that reaches an end of the segment with N < 0 there crosses the end disc.
                auto end_kind = [&](double t) {
                    if (detail::reaches_end(sr, t, t, 0) && p.N.c[0] < 0.0) return BoundaryKind::cap0;
                    if (detail::reaches_end(sr, t, t, 1) && p.N.c[10] < 0.0) return BoundaryKind::cap1;
                    return BoundaryKind::rim;
                };
                // Piece ends inside the range are roots of N (or edges of a cluster where N ~ 0):
                // rim points. At the range's ends the piece may go on: there s is the disc's.
                // An end at the edge of a noise cluster of N is no rim point either: s there is the
                // disc's (s_at, inward), not the chord end of s_at_rim (next to a stall of the hair,
                // p' ~ (1 - 2u)^2, the ray's point lay in the middle of disc u at the cluster's
                // edge, and the chord end of its ball was an exit 1.5 tol past the solid).
                // A piece that begins (or ends) with a noise cluster: z' past it, for s_at's end.
                bool edge_lo = false, edge_hi = false;
                double beyond_lo = std::numeric_limits<double>::quiet_NaN(), beyond_hi = beyond_lo;
                double inner_lo = beyond_lo, inner_hi = beyond_lo;  // those clusters' inner edges
                // An end at the edge of a noise cluster that runs on to a fanned segment end whose
                // wedge decides, inside its sliver: the cluster's discs are the fan's, and the end
                // is taken as a seam there (the wedge stands for it, as for a re-solved stretch's
                // end inside the sliver). (Next to an end 1 fanned to 1.3e-12, a cluster of N the
                // last 1.45e-12 of u held the rim where the ray enters: the entry was the
                // cluster's edge, 1.6e-3 late, where the wedge has it.)
                bool fan_edge_lo = false, fan_edge_hi = false;
                for (const RootSpan& r : roots) {
                    edge_lo = edge_lo || (r.cluster && r.hi == k.lo);
                    edge_hi = edge_hi || (r.cluster && r.lo == k.hi);
                    fan_edge_lo = fan_edge_lo || (r.cluster && r.hi == k.lo && detail::reaches_end(sr, r.lo, r.hi, 0) && fan_at[0] &&
                                                  fan_wedge[0].decided && detail::sliver_end(sr, p, sr.u_of(k.lo)) == 0);
                    fan_edge_hi = fan_edge_hi || (r.cluster && r.lo == k.hi && detail::reaches_end(sr, r.lo, r.hi, 1) && fan_at[1] &&
                                                  fan_wedge[1].decided && detail::sliver_end(sr, p, sr.u_of(k.hi)) == 1);
                    if (r.cluster && r.lo == k.lo && r.hi < k.hi) beyond_lo = p.zp(r.hi), inner_lo = r.hi;
                    if (r.cluster && r.hi == k.hi && r.lo > k.lo) beyond_hi = p.zp(r.lo), inner_hi = r.lo;
                }
                // No split (above) at a root inside a decided fan's sliver where the piece's end on
                // that side is a seam inside the sliver: consider() merges the fan's wedge into the
                // piece there, and the wedge's two pieces (one from the end disc's face) stand for
                // the discs on both sides of the root. (End 1 fanned to 7e-12, the root of z'
                // 7.8e-13 of u before it: the part above the root took the wedge's first piece
                // too, from the chord's start, out to the chord's end, covering a gap of 0.032.)
                // A piece whose end there is a rim root keeps its split: no wedge joins it (end 0
                // fanned to 9e-12, the root of z' 1.3e-11 of u after it, inside the sliver).
                if (const int se = split.found ? detail::sliver_end(sr, p, split.u) : -1; se >= 0 && fan_at[se] && fan_wedge[se].decided) {
                    const double tk = se == 0 ? k.lo : k.hi;
                    const bool seam = se == 0 ? ((inner[ki] & 1) != 0 || fan_edge_lo) : ((inner[ki] & 2) != 0 || fan_edge_hi);
                    if (seam && detail::sliver_end(sr, p, sr.u_of(tk)) == se) split = detail::SlopeRoot{};
                }
                // A piece that ends (or begins) with a noise cluster of N at an end of the segment,
                // where the world puts that end's point outside its disc (the ray nearly parallel to
                // the end disc, crossing its plane far out): the end is no candidate, but the piece's
                // discs run on through the cluster towards it, carrying the ray's point on from
                // the cluster's inner edge, whose point (the world's) is the piece's candidate
                // there where it lies in its disc. Beyond it the end's one-sided sweep holds the
                // discs (a near-fanned end 1, the ray 1e-7 rad off its tangent: the piece was left
                // with its other end alone, and a gap of 8e-6 opened between it and the sweep).
                auto at_inner_edge = [&](double te) {
                    if (detail::world_point_in_disc(sr, p, te)) consider(te, BoundaryKind::rim, false, 0, true);
                };
                off_disc = false;
                consider(k.lo, end_kind(k.lo), k.lo > 0.0 && k.lo < 1.0 && !(inner[ki] & 1) && !edge_lo, +1,
                         (inner[ki] & 1) != 0 || fan_edge_lo, beyond_lo);
                if (off_disc && detail::reaches_end(sr, k.lo, k.hi, 0) && inner_lo == inner_lo) at_inner_edge(inner_lo);
                off_disc = false;
                consider(k.hi, end_kind(k.hi), k.hi > 0.0 && k.hi < 1.0 && !(inner[ki] & 2) && !edge_hi, -1,
                         (inner[ki] & 2) != 0 || fan_edge_hi, beyond_hi);
                if (off_disc && detail::reaches_end(sr, k.lo, k.hi, 1) && inner_hi == inner_hi) at_inner_edge(inner_hi);
                // A root of N inside the piece (N between it and the next one is within noise of
                // 0, so nonnegative_spans kept the piece whole) is a rim point on the piece's path:
                // a point of the solid, and maybe its extreme. (A ray grazing the rims of discs
                // 7.4e-10 of u apart, next to a disc parallel to it: the exit was that rim point,
                // and S had placed no fold between the two roots.)
                for (const RootSpan& r : roots)
                    if (!r.cluster && r.lo > k.lo && r.lo < k.hi) consider(r.lo, BoundaryKind::rim, true);
                // The world's extreme crossings over [ua, ub] (sweep_extent, to `tolerance`) as
                // candidates like the folds, where they lie inside it.
                auto world_extremes = [&](double ua, double ub, double tolerance) {
                    const detail::CrossingExtent ce = detail::sweep_extent(l, ua, ub, tolerance);
                    if (!ce.ok) return;
                    for (const double u : {ce.u_lo, ce.u_hi})
                        if (u > ua && u < ub) consider(std::clamp((u - sr.a) / width, k.lo, k.hi), BoundaryKind::fold, false);
                };
                if (k.hi > k.lo) {
                    RootList<16> ext;
                    find_roots(S.restrict(k.lo, k.hi), k.lo, k.hi, noise_S, knobs::kExtremumClusterWidth / width, ext,
                               ::hairline::knobs::kExtremumTolerance / width);
                    for (const RootSpan& r : ext) {
                        consider(r.lo, BoundaryKind::fold, false);
                        if (r.cluster) {
                            consider(0.5 * (r.lo + r.hi), BoundaryKind::fold, false);
                            consider(r.hi, BoundaryKind::fold, false);
                            // A cluster of S (its noise) holds a fold that neither its ends nor its
                            // middle need be: the world's extreme crossings over it
                            // (world_extremes, to kFoldClusterExtentTolerance), candidates like
                            // the folds. (Next to an end 0 of tangent 2.2e-7, P0 == P2, the ray
                            // 1.7e-10 rad off end disc 0's plane: S's cluster [4.0e-4, 5.5e-3] held
                            // the fold at 1.04e-3, 1.6e-9 past its end's crossing, and a gap of
                            // 3.4e-10 was reported between that piece and the end's.)
                            world_extremes(sr.u_of(r.lo), sr.u_of(r.hi), knobs::kFoldClusterExtentTolerance);
                        }
                    }
                }
                // A piece that reaches a fanned end: within the fan's sliver its discs turn through
                // the angle between T and a about the end point, and where the ray lies all but in
                // one fan disc's plane its crossings there turn on the discs' offsets from the end
                // point (~3 (1 - u)^2 |a|, 1e-20), below the frame's digits; the world's extreme
                // crossings over the piece's part of the sliver are candidates like the folds.
                // (End 1 fanned to 2e-10, the ray in the plane x = P3.x of the fan's disc at
                // 1 - 8.7e-11, 1e-11 rad off end disc 1's plane: the discs carry the crossing
                // down to 3.6278 at 1 - 1.7e-10, and the least candidate was a fold of the frame's
                // S at 1 - 1e-9, 3.6439, an entry 470 tol late.)
                if (l.world != nullptr && l.ray != nullptr)
                    for (int e = 0; e < 2; ++e) {
                        if (!detail::reaches_end(sr, k.lo, k.hi, e)) continue;
                        const double sliver = detail::fan_sliver(*l.world, e);
                        if (!(sliver > 0.0)) continue;
                        if (e == 0) world_extremes(0.0, std::min(sr.u_of(k.hi), sliver), knobs::kSweepExtentTolerance);
                        else world_extremes(std::max(sr.u_of(k.lo), 1.0 - sliver), 1.0, knobs::kSweepExtentTolerance);
                    }
                // About the root the split cuts at, the frame's z' is its rounding and S is noise:
                // each part's extreme crossings also from the world segment (sweep_extent, between
                // the part's end and the root's bracket), candidates like the folds. (Next to a
                // near-fanned end 0, the ray through P0 and z' = 0 1e-18 of u after it: the discs
                // above the root carry the ray's point up to P0 by 1e-9 of u, where the crossings
                // peak flat, and the part was a touch at its rim: 0.019 of the solid missed.)
                if (split.found) {
                    world_extremes(sr.u_of(k.lo), split.a, knobs::kSweepExtentTolerance);
                    world_extremes(split.b, sr.u_of(k.hi), knobs::kSweepExtentTolerance);
                }
                auto push_piece = [&](Boundary plo, Boundary phi) {
                    if (!(plo.s <= phi.s)) return;  // no candidate survived: not a piece of the solid
                    plo.reportable = !(plo.kind == BoundaryKind::cap0 && !has_cap(caps, 0)) &&
                                     !(plo.kind == BoundaryKind::cap1 && !has_cap(caps, 1));
                    phi.reportable = !(phi.kind == BoundaryKind::cap0 && !has_cap(caps, 0)) &&
                                     !(phi.kind == BoundaryKind::cap1 && !has_cap(caps, 1));
                    out.push_back({plo, phi});
                };
                if (split.found) {
                    // Each part runs out to disc u0's chord end on its side (its discs' crossings
                    // leave the discs there): below u0 towards split.far, above it the other way.
                    const Boundary chord_lo{split.z - split.sq, split.u, BoundaryKind::rim};
                    const Boundary chord_hi{split.z + split.sq, split.u, BoundaryKind::rim};
                    if (lo.s <= hi.s) {
                        if (split.far > 0 && chord_hi.s > hi.s) hi = chord_hi;
                        if (split.far < 0 && chord_lo.s < lo.s) lo = chord_lo;
                    }
                    if (lo2.s <= hi2.s) {
                        if (split.far < 0 && chord_hi.s > hi2.s) hi2 = chord_hi;
                        if (split.far > 0 && chord_lo.s < lo2.s) lo2 = chord_lo;
                    }
                    push_piece(lo2, hi2);
                }
                push_piece(lo, hi);
            }
        }
        // A fanned end that no piece of N reaches (its sliver a noise cluster of N, say) where
        // the wedge decides a part of the ray: that part, which only a piece's end
        // candidate asks for otherwise. Only where the end ball meets the ray, as for the sliver
        // rules (a wedge of a ball the ray misses is its chord's single point). (The straight
        // segment folding back with its end 1 fanned antiparallel, the ray across the line to
        // 1e-16 rad: the fan's half turn holds the end ball's whole chord, 0.92 of the ray, and no
        // piece was found.)
        if (l.world != nullptr && l.ray != nullptr)
            for (int e = 0; e < 2; ++e) {
                const double te = e == 0 ? 0.0 : 1.0;
                if (!(e == 0 ? sr.a == 0.0 : sr.b == 1.0) || !detail::fanned_end(*l.world, e) || !(p.D(te) > 0.0)) continue;
                bool reached = false;
                for (const Span& k : pieces) reached = reached || (e == 0 ? k.lo == 0.0 : k.hi == 1.0);
                if (reached) continue;
                const detail::FanWedge fw = detail::fanned_end_wedge(l, e, p.D(te));
                if (fw.decided && !fw.empty) detail::push_wedge(fw, sr.u_of(te), e, caps, out);
            }
        for (int i = 0; i < stretches.size(); ++i) {
            if (!(shifts[i] == shifts[i])) continue;  // swept, not solved
            const int from = out.size();
            range_intervals_clipped(stretches[i], caps, out, depth + 1, true, &decided_roots);
            for (int j = from; j < out.size(); ++j) out[j].lo.s += shifts[i], out[j].hi.s += shifts[i];
        }
        // Clusters of N's roots that no piece covers and that were not solved again (see
        // round::range_intervals): a disc proven to hold the ray's point in its plane by N
        // evaluated at the point gives that point.
        auto witness = [&](double t0, double lo, double hi) {
            const double t = cluster_witness(sr, t0, lo, hi, exact::disc_margin);
            if (!(t == t)) return;  // NaN: no witness
            const double x = l.x(t), y = l.y(t), rr = l.r(t), zp = p.zp(t);
            const double w = x * l.x.derivative()(t) + y * l.y.derivative()(t), d = rr * rr - x * x - y * y;
            // Where the frame decides (t == t0): negated, so that NaN is no witness either.
            if (zp == 0.0 || (t == t0 && !(rr > 0.0 && d >= 0.0 && w * w - zp * zp * d <= 0.0))) return;
            // Where the point lies: W / z' in the frame, or better from the world segment, whose
            // offset keeps the digits that a tiny z' magnifies W's rounding by (a cluster at an end
            // where z' ~ 1e-15: the frame put the point 2.5e-7 before the solid, 3 tol). Where the
            // world puts it outside disc u, a decision of the frame's (t == t0) was noise (W = 0
            // and z' ~ 1e-16: a point 0.68 past the solid), and there is no witness. The world's
            // offset wherever double-double places z''s sign (world_disc_offset_placed): at an end
            // 1 of tangent 2e-8, the ray 1.2e-15 rad off its disc's plane, z' there (1e-15 of |d|
            // |p'|) is not resolved in world_slope's measure, and the frame's W / z' had put the
            // point 5e-3 before the solid (a touch invented).
            const double off = detail::world_disc_offset_placed(l, sr.u_of(t));
            if (const double sq = std::sqrt(std::max(d, 0.0));
                t == t0 && off == off && !detail::offset_in_disc(off, sq, detail::world_offset_reach(l, sr.u_of(t))))
                return;
            const Boundary b{l.z(t) + (off == off ? off : w / zp), sr.u_of(t), BoundaryKind::rim};
            out.push_back({b, b});
        };
        if (resolved.empty())
            at_uncovered_clusters(l, roots, pieces, witness);
        else
            at_uncovered_clusters(l, roots, joined_spans(pieces, resolved), witness);
    }

    // The local form of the kInPlaneSlope rule: where |z'| <= kLocalInPlaneSlope |p'| on part of the
    // range (about a root of z', or next to an end where z' has a double root), the ray is as good
    // as in the normal planes there and meets those discs only about a root u* of W, where W / z'
    // sweeps through the whole chord of disc u* within |z'| sqrt D / |W'| of u* (a sliver N cannot
    // resolve: a thick segment whose z' ~ u^2 at u = 0, the ray 1e-7 r off the end disc's plane,
    // met the discs at u* = 1e-7 over 1e-14 of u). That chord stands for the sweep as in the
    // in-plane case, where discs lie on both sides of u* within the sliver and z' keeps its value
    // across it (|z''| times twice the sliver at most a quarter of |z'(u*)|: next to a root of z',
    // as at an end disc parallel to the ray, W / z' sweeps only part of the chord).
    // z'(u*) is taken from the world segment in double-double (the frame's z' carries the
    // rounding of |P - o|, the world's only that of the control points' differences): the rule
    // needs it resolved from 0, and without the world segment it is not applied.
    if (l.world != nullptr && l.ray != nullptr) {
        const double lim = knobs::kLocalInPlaneSlope * across;
        const auto [b0, b1] = band_range(p.zp, -lim, lim);
        if (b1 > b0) {
            RootList<8> wr;
            find_roots(p.W.restrict(b0, b1), b0, b1, p.noise_W, knobs::kPieceClusterWidth / width, wr);
            const double w_floor = detail::frame_w_floor(l, p);  // for the W' check below, once per range
            for (const RootSpan& r : wr) {
                if (r.hi <= swept_to[0] || r.lo >= swept_to[1]) continue;  // the end's sweep
                const double t0 = 0.5 * (r.lo + r.hi);
                const double zp0 = detail::world_zp_local(sr, t0);  // NaN where unresolved
                const double d0 = p.D(t0);
                if (!(std::fabs(zp0) <= lim && d0 > 0.0)) continue;  // negated: NaN adds nothing
                // The sliver needs W' resolved: a narrow range's W carries what its x and y inherit
                // of the frame's rounding (frame_w_floor, as the in-plane case's floor counts it),
                // and its derivative (degree 5: differences of coefficients, times 5) 10 times that.
                // (A straight segment folding back, the ray 1e-9 rad off its discs: in a stretch of
                // 4.6e-12 of u next to end 1 the frame's W' was 1500 times the world's, the sliver
                // came out 1e-3 of the range where it runs past the end, and the chord reached 0.045
                // before the end discs' plane, where no disc lies.)
                if (!(std::fabs(p.W.derivative()(t0)) > 10.0 * w_floor)) continue;  // negated: NaN adds nothing
                const double need = detail::in_plane_sliver(p, t0, zp0);
                // W's root is placed only to its floor (w_floor / |W'|: noise_W, and in a narrow
                // range what x and y inherit of the frame's rounding): where the sliver and that
                // reach past an end of the segment, the root may be the end itself (a ray through
                // P0, 4e-7 rad off end disc 0's plane: the frame put W's root at u = 1.3e-13), and
                // only the discs on the segment's side exist, which sweep from the end disc's
                // crossing (add_in_plane_end_sweep), not the whole chord. (A cone's zero-radius tip
                // P0, the ray in end disc 0's plane and 2.8e-17 off P0: in a range 1.6e-6 wide the
                // root of W, at the end exactly, came at u = 3.8e-16, where the disc's radius has
                // grown past the ray's distance, and its chord was a touch invented.)
                const double slack = w_floor / std::fabs(p.W.derivative()(t0));
                const bool past0 = sr.a == 0.0 && !(t0 - need - slack > 0.0);
                const bool past1 = sr.b == 1.0 && !(t0 + need + slack < 1.0);
                if (past0 != past1) {  // one end (both: a sliver of a range, left to the pieces)
                    const double reach = 2.0 * need + slack;
                    Span root_bracket{-1.0, -1.0};  // (none)
                    if (detail::add_in_plane_end_sweep(sr, p, past0 ? 0 : 1, caps, out,
                                                       past0 ? std::min(1.0, t0 + reach) : std::max(0.0, t0 - reach), nullptr, &root_bracket) &&
                        root_bracket.lo >= 0.0 && !decided_roots.full())
                        decided_roots.push_back(root_bracket);  // (the chord rule leaves it to the sweep)
                    continue;
                }
                if (!(t0 - need >= 0.0 && t0 + need <= 1.0)) continue;  // false for NaN too
                const Bernstein<1> zpp = p.zp.derivative();  // linear: largest at an end of the sliver
                const double zpp_max = std::max(std::fabs(zpp(t0 - 2.0 * need)), std::fabs(zpp(t0 + 2.0 * need)));
                if (!(knobs::kInPlaneSliverMargin * need * zpp_max <= std::fabs(zp0))) continue;
                // Inside a fanned end's sliver the discs are the fan's, whose part the wedge gives
                // where it decides (as for a root of z' there, below). (An end 1 fanned to 2.6e-12,
                // a root of W 1.5e-13 of u from it: the end ball's chord was taken where the ray, off
                // both the end disc's plane and the plane normal to P2 - P1 on one side, meets no
                // disc of the fan.)
                if (detail::push_sliver_wedge(sr, p, t0, caps, out)) continue;
                detail::add_chord(sr, p, t0, kInfinity, out);
            }
        }
    }

    // Chords where the ray lies in a normal plane: z' (a quadratic) vanishes with W.
    RootList<4> zr;
    find_roots(p.zp, 0.0, 1.0, p.noise_zp, knobs::kPieceClusterWidth / width, zr);
    // u0 is within the root tolerance of z''s root, so W(u0) is within that times |W'| of W there.
    // Also accepted: a ray parallel to the plane of disc u0 within kChordPlaneOffset of it, whose
    // neighbouring discs sweep (to that accuracy) the same chord; P = W there, and the distance
    // to the plane is |P| / |p'(u0)|.
    const double w_tol0 = p.noise_W + 2.0 * ::hairline::knobs::kRootTolerance * p.W.derivative().max_abs_coeff();
    for (const RootSpan& r : zr) {
        double t0 = 0.5 * (r.lo + r.hi);
        // A root a two-sided sweep decided (a stretch's, or an in-plane end sweep's across the
        // root, here or in a stretch solved again): its sides, with their folds, are the discs
        // about it, and disc u0's chord would cover what they leave out. (P's and Q's roots 1.1e-17
        // of u apart, the ray all but in disc u0's plane and its crossings 1e-5 r inside the rims
        // there: the sides fold back 1.2e-8 of u either side of u0 and leave a gap of 3.7e-9 about
        // t = P' / Q', which the chord, taken at both depths, covered.) The root's span in u,
        // widened by the root tolerance, against the sweep's bracket of the world's root; or the
        // root inside a stretch solved again that holds such a bracket, where the frame's root
        // may lie far from the world's (z' ~ 1e-14 of |p'| next to a near-fanned end 0, P0 == P2:
        // the frame's root 1.5e-5 of u off the swept one, whose chord covered a gap of 0.049).
        {
            const double ulo = sr.u_of(r.lo) - 2.0 * ::hairline::knobs::kRootTolerance,
                         uhi = sr.u_of(r.hi) + 2.0 * ::hairline::knobs::kRootTolerance;
            bool decided = false;
            for (const Span& k : decided_roots) {
                decided = decided || (k.lo <= uhi && k.hi >= ulo);
                for (const Span& st : solved_stretches)
                    decided = decided || (t0 > st.lo && t0 < st.hi && k.lo >= sr.u_of(st.lo) && k.hi <= sr.u_of(st.hi));
            }
            if (decided) continue;
        }
        const Vec3 tg = l.tangent(t0);
        // At an end of the segment itself (z' = 0 there to the root tolerance) the chord is decided
        // exactly: the ray lies in the end disc's plane or it does not (the discs on the one side
        // there pass it by to one side, as the pieces of N say). An end whose tangent vanishes
        // (P0 == P1, P3 == P2) has no plane: its disc is the whole ball, which meets the ray in
        // the ball's chord, as where p' = 0 inside the segment.
        const double end_tol = 2.0 * ::hairline::knobs::kRootTolerance / width;
        int end = detail::root_end(sr, t0);  // to end_tol
        bool moved_off_end = false, off_fanned_end = false;
        if (end >= 0 && l.world != nullptr && l.ray != nullptr) {
            // The root taken for the end's may lie a hair inside (or outside) the segment: z' at
            // the end, from the world segment in double-double, resolved from 0 (the ray not
            // parallel to the end disc, only within 2e-13 of u of it, a ray 1e-12 off parallel:
            // the one-sided sweep from the end then took in the whole chord where the discs on
            // the far side of the root sweep half of it). The root is then placed by a Newton
            // step on the world's z' and treated as an interior one, or dropped if outside.
            // Also where world_slope does not resolve z' there but double-double places its sign
            // (world_slope_sign) and z'' is not 0 (a step to make): the step to the root is then as
            // good (a ray 1.2e-22 of u from parallel to a disc inside end 0, z' = -8e-22 at the
            // end: the discs between the end and the root sweep the chord's other half, which the
            // end's one-sided sweep missed).
            const double te_root = end == 0 ? 0.0 : 1.0;
            if (const detail::WorldSlope ws = detail::world_slope(l, te_root);
                ws.resolved || (ws.dt.hi != 0.0 && detail::world_curvature_slope(l, end) != 0.0 &&
                                detail::world_slope_sign(l, te_root, te_root) != 0)) {
                // (du: u0's offset from the end in u, as Newton's step z' / z'' from it gives it to
                // first order.)
                const double v0 = detail::world_slope_root_near_end(l, end);
                const double du = end == 0 ? -v0 : v0;
                const double u0 = (end == 0 ? 0.0 : 1.0) - du;
                if (!(u0 > 0.0 && u0 < 1.0)) {
                    // No root of z' on the segment (NaN too), or one inside it by less than u's
                    // resolution at the end (end 1: 1 - du rounds to 1). The discs between that
                    // root and the end, parallel to the ray at the root, carry its point from the
                    // end disc's crossing out to the chord's end on the side of W / z' (W's sign
                    // from the world segment, z''s the end's); the discs beyond the root are the
                    // pieces of N. (A nearly fanned end 1, tangent 3e-8, the ray through P3 and
                    // 9.6e-10 rad off its disc, the root 1.8e-17 of u inside: the half chord
                    // before P3, a whole radius, was missed.) pole_inside_end_side places such a
                    // root (the same gate and the same u0) and gives the side the discs before it
                    // run out to, where the pieces of N reaching the end end; those past it run to
                    // the other side.
                    const double te = end == 0 ? 0.0 : 1.0;
                    if (p.D(te) > 0.0) {
                        const int before = detail::pole_inside_end_side(l, end);
                        const double off = detail::end_disc_offset(l, end);
                        if (before != 0 && std::isfinite(off)) {
                            const double s_far = before > 0 ? -kInfinity : kInfinity;
                            detail::push_end_sweep(sr, p, end, l.z(te) + off, s_far, caps, out);
                        } else if (before == 0) {
                            // No pole inside: the discs next to the end carry the ray's point from
                            // the end disc's crossing inwards, monotone (z''s sign placed), and
                            // where the end disc is the ray's plane to within u's resolution N's
                            // pieces see none of them: their sweep (add_in_plane_end_sweep, as far
                            // as they stay the end ball to kStretchSweepDrift) stands for them.
                            // (A loop P0 == P3, end 1 tangent 1.6e-9 of the span, the ray through
                            // P3 and 1e-16 rad off end disc 1's plane, z' = 0 3.8e-25 of u past
                            // the end: the discs within 1e-24 of the end carry the point from P3
                            // to the rim, and the exit was P3, 0.11 early.)
                            detail::add_in_plane_end_sweep(sr, p, end, caps, out);
                        }
                        // At a fanned end the discs before the root are the fan's, within its
                        // sliver, where N (their pieces) may see nothing at all: the fan's wedge
                        // stands for them where it decides. (End 1 fanned to 1.1e-12, the ray
                        // 1.2e-6 off end disc 1's plane and parallel to it, the root of z' 1.2e-18
                        // of u inside the end: the fan's discs beyond it sweep the end ball's whole
                        // chord, and no piece of N was found.)
                        if (detail::fanned_end(*l.world, end) && l.world->r[end == 0 ? 0 : 3] != 0.0) {
                            const detail::FanWedge fw = detail::fanned_end_wedge(l, end, p.D(te));
                            if (fw.decided) detail::push_wedge(fw, sr.u_of(te), end, caps, out);
                        }
                    }
                    continue;
                }
                t0 = (u0 - sr.a) / (sr.b - sr.a);
                if (!(t0 > 0.0 && t0 < 1.0)) continue;
                off_fanned_end = detail::fanned_end(*l.world, end);
                // Off a fanned end the root is where the fan's normals turn through one normal to
                // the ray: its discs are the fan's, whose part the wedge gives where it decides
                // (two pieces, the gap between s_a and s_T in no disc), not a chord at the root.
                // (Tangent 1e-9 at end 0, the root at u = 1.9e-10: the chord covered a gap of
                // 3.4e-3 r.) Only where the end ball meets the ray, as for the sliver rules: a
                // wedge of a ball the ray misses is its chord's single point (next to a fanned
                // end 0, tangent 8e-10, a touch was invented where the ray misses the solid).
                if (off_fanned_end && l.world->r[end == 0 ? 0 : 3] != 0.0 && p.D(end == 0 ? 0.0 : 1.0) > 0.0) {
                    const double te = end == 0 ? 0.0 : 1.0;
                    const detail::FanWedge fw = detail::fanned_end_wedge(l, end, std::max(p.D(te), 0.0));
                    if (fw.decided) {
                        detail::push_wedge(fw, sr.u_of(te), end, caps, out);
                        continue;
                    }
                }
                end = -1;
                moved_off_end = true;
            }
        }
        if (end >= 0 && l.world != nullptr && l.ray != nullptr) {
            const Segment& seg = *l.world;
            const double te = end == 0 ? 0.0 : 1.0;
            const bool no_tangent = end == 0 ? seg.p[0] == seg.p[1] : seg.p[3] == seg.p[2];
            // An end tangent far shorter than the segment (P1 ~ P0 to a few ulps) orients its
            // disc by rounding: the discs next to it fan through every orientation within a
            // sliver of u, as on both sides of an interior root, and the near-plane chord rule
            // below stands for them.
            // Not where P2 - P1 is as short as the tangent (P0 == P2, say): the discs' normals are
            // then T (1 - u)(1 - 3u) + u^2 (P3 - P2) near end 0, turning on through the curve's next
            // order, not the fan's T + lambda a, and the one-sided sweep below holds them (an end 0
            // fanned to 1.8e-12 with P0 == P2, the ray along x parallel to T and a = -T, 0.016 off
            // the end disc's plane: no wedge decided it, and end disc 0's whole chord was taken,
            // an exit 0.17 late).
            const bool fanned = detail::fanned_end(seg, end) && detail::fan_sliver(seg, end) > 0.0;
            // A zero radius there makes the end's disc (or ball) the end point itself, whose touch
            // append_tip_touches decides exactly: no chord of it here, where the frame's chord is
            // a point wherever D rounds to 0 (a ray 2.6e-17 off a tip with P0 == P1 got a touch).
            // The one-sided sweep of the discs beyond the end stays (their radii are not 0).
            const bool point_end = seg.r[end == 0 ? 0 : 3] == 0.0;
            if (no_tangent || (!fanned && exact::ray_in_end_plane(seg, end, *l.ray))) {
                if (!point_end) detail::add_chord(sr, p, te, kInfinity, out);
            } else if (fanned) {
                // Where the fan's wedge decides the ray's part (fanned_end_wedge: the ray parallel
                // to the end disc, off its plane, meets only the wedge's side of it), that part;
                // otherwise the chord.
                // Only where the end ball meets the ray, as for the sliver rules: a wedge of a ball
                // the ray misses is its chord's single point (next to a near-fanned end 0, tangent
                // 1e-10, the ray 0.011 outside ball 0: a touch was invented).
                const detail::FanWedge fw =
                    (point_end || !(p.D(te) > 0.0)) ? detail::FanWedge{} : detail::fanned_end_wedge(l, end, p.D(te));
                if (fw.decided) {
                    detail::push_wedge(fw, sr.u_of(te), end, caps, out);
                } else if (!point_end && detail::world_w_sign(l, te) != 0) {
                    // Undecided with the ray off the end disc's plane (the world's W there not 0):
                    // the discs on the segment's side carry its point in from infinity on one side
                    // only, the one-sided sweep's, not the whole chord (end 0 fanned to 4.7e-12,
                    // the ray parallel to end disc 0 and 1e-7 r off its plane, e.T = 0 exactly: the
                    // chord covered a gap of 0.11).
                    detail::add_sweep(sr, p, te, end == 0 ? +1 : -1, tg, caps, out);
                } else if (!point_end) {
                    detail::add_chord(sr, p, te, std::max(w_tol0, knobs::kChordPlaneOffset * std::max(l.r(te), 0.0) * length(tg)), out);
                }
            } else
                detail::add_sweep(sr, p, te, end == 0 ? +1 : -1, tg, caps, out);
            continue;
        }
        // A root inside a fanned end's sliver, off the end by more than the root tolerance: its
        // discs are the fan's too, whose part the wedge gives where it decides, as for a root
        // placed off the end above. (Tangent 1.3e-10 at end 0, the ray nearly along it and a
        // root at u = 1.2e-10: the end ball's whole chord covered a gap of 5e-3 r.)
        if (end < 0 && !moved_off_end && l.world != nullptr && l.ray != nullptr && detail::push_sliver_wedge(sr, p, t0, caps, out))
            continue;
        // u0's uncertainty in t (u0 placed for good now): the root tolerance, or z''s noise over
        // its slope there; and that window about u0 in u.
        const double root_dt = std::max(end_tol, p.noise_zp / std::fabs(p.zp.derivative()(t0)));  // NaN: end_tol
        const double u_win_lo = sr.u_of(std::max(0.0, t0 - root_dt)), u_win_hi = sr.u_of(std::min(1.0, t0 + root_dt));
        // A root of the frame's z' that the world segment does not have: z' in double-double at
        // u0 and at the ends of the root's uncertainty (the root tolerance, or noise_zp / |z''|),
        // resolved and of one sign, says the ray is nowhere parallel to the discs here, and no
        // chord or sweep belongs to it. (Next to a near-fanned end with P0 == P2, where
        // p' ~ 3 (T + u^2 (P3 - P0)) and the ray is nearly parallel to disc 0, the frame's z' had a
        // root at u = 9.4e-8, whose sweep toward the end invented a hit: the discs there cross the
        // ray 1e7 away.)
        if (end < 0 && !moved_off_end && l.world != nullptr && l.ray != nullptr) {
            // The two ends first: a genuine root (the usual case) has them of opposite signs, and
            // u0 itself is not evaluated.
            auto one_sign = [&] {
                // Or the world's coefficients of z' over the window (double-double Bernstein form,
                // on halves where the whole does not place it) of one sign: no root there, however
                // small z' gets. (A near-fanned end 1, tangent 5.3e-10, the ray 1.2e-15 rad off end
                // disc 1's plane: the world's z' at the end, -1.9e-24, is not resolved on its own,
                // but is negative from u0's window to the end; the frame's root there took disc
                // u0's chord, 0.32 of the ray outside the solid.)
                if (detail::world_slope_sign_over(l, u_win_lo, u_win_hi) != 0)
                    return true;
                const detail::WorldSlope wa = detail::world_slope(l, u_win_lo);
                if (!wa.resolved) return false;
                const detail::WorldSlope wb = detail::world_slope(l, u_win_hi);
                if (!wb.resolved || (wa.zp() > 0.0) != (wb.zp() > 0.0)) return false;
                const detail::WorldSlope wm = detail::world_slope(l, sr.u_of(t0));
                return wm.resolved && (wm.zp() > 0.0) == (wa.zp() > 0.0);
            };
            if (one_sign()) continue;
        }
        // A near-cusp (kNearCuspRatio) well inside the segment: the discs about u0 sweep its
        // ball, whose chord stands for them.
        if (detail::near_cusp(sr, t0)) {
            detail::add_chord(sr, p, t0, kInfinity, out);
            continue;
        }
        // Elsewhere the discs next to u0 sweep the chord only where there are discs on both sides
        // of it within the range: off u0 by d, the ray meets disc u0 + d at s - z = c + W(u0) /
        // (z'' d) (c = W' / z''), with the two signs on the two sides, so the discs within d of u0
        // leave out only |s - z - c| < |W(u0)| / (|z''| d): kChordSweepGap r of it at
        // d = |W(u0)| / (|z''| kChordSweepGap r). Where one side is shorter than that (u0 next to
        // an end of the segment, or of the part that can meet the ray) the ray must lie in disc
        // u0's plane itself. (The sweep reaching only the chord's half length, d = |W(u0)| /
        // (|z''| sqrt D), took a root of z' 5.9e-15 of u from a near-fanned end, tangent 6e-8, for
        // two-sided: the chord hid a gap of 0.16 r in the solid.) Next to a fanned end the frame's
        // W(u0) is its rounding, as the tangent is, and the discs there fan through every
        // orientation within the sliver: the half length is asked for there.
        const double gap = off_fanned_end ? std::sqrt(std::max(p.D(t0), 0.0)) : knobs::kChordSweepGap * std::max(l.r(t0), 0.0);
        double need = std::fabs(p.W(t0)) / (std::fabs(p.zp.derivative()(t0)) * gap);
        // Where the world segment places W at the root of z' (world_w_at_slope_root, clear of its
        // error) the frame's W(u0) may still be its rounding (near a fanned end above all), but
        // the world's is not: the discs must reach far enough on both sides for the world's W to
        // leave at most kChordSweepGap r (next to a near-fanned end 0, tangent 2e-10, the root of
        // z' 4.8e-23 of u inside it, the world's W there 1.2e-26: the discs between the root and
        // the end leave a gap of 1.4e-4 in the chord, which the half length's measure hid).
        detail::RootW rw{0.0, kInfinity};  // none unless the world segment is known
        double t_sides = t0;  // where the sides' discs are measured from: the world's root where placed below
        if (l.world != nullptr && l.ray != nullptr) {
            rw = detail::world_w_at_slope_root(l, sr.u_of(t0));
            // Where u0 lies too far from the world's root for world_w_at_slope_root's one step to
            // place W there, the world's root itself, bracketed by halving on the world's z' sign
            // between the ends of u0's uncertainty (as one_sign's) where those signs differ. (Next
            // to a near-fanned end 1, tangent 3.2e-9, the ray along the fan's axis 2e-13 rad off
            // end disc 1's plane: a range 5e-4 wide put z''s root 3.4e-9 of u before the world's,
            // 4e-11 before the end; the frame's W there was its rounding, the discs were taken to
            // sweep both sides, and the chord covered the gap of 6.6 tol between the end disc's
            // crossing and the other side's fold.) The sides are measured from that root then.
            if (!(std::fabs(rw.v) > rw.err)) {
                double ua = u_win_lo, ub = u_win_hi;
                const int sa = detail::world_slope_sign(l, ua, ua), sb = detail::world_slope_sign(l, ub, ub);
                if (sa != 0 && sb != 0 && sa != sb) {
                    detail::bracket_slope_root(l, sa, ua, ub);
                    const double u_root = 0.5 * (ua + ub);
                    if (const detail::RootW at_root = detail::world_w_at_slope_root(l, u_root); std::fabs(at_root.v) > at_root.err) {
                        rw = at_root;
                        t_sides = std::clamp((u_root - sr.a) / width, 0.0, 1.0);
                    }
                }
            }
            if (std::fabs(rw.v) > rw.err) {  // false for NaN
                const double w_local = std::fabs(rw.v) / dot(l.ray->d, l.ray->d) * width;  // the frame's W at u0
                const double need_world = w_local / (std::fabs(p.zp.derivative()(t0)) * knobs::kChordSweepGap * std::max(l.r(t0), 0.0));
                if (need_world > need || !(need == need)) need = need_world;
            }
        }
        const bool both_sides = t_sides - need >= 0.0 && t_sides + need <= 1.0;  // false for NaN
        const double w_tol =
            both_sides ? std::max(w_tol0, knobs::kChordPlaneOffset * std::max(l.r(t0), 0.0) * length(tg)) : w_tol0;
        // One-sided, the chord needs the ray in disc u0's plane, which the frame's W(u0) within
        // its noise does not prove: where the world segment gives W one sign, not 0, at both ends
        // of u0's uncertainty (as one_sign's), the ray is in none of those planes and the chord
        // is no part of the solid. (Next to a nearly fanned end 1, tangent 1.4e-9, a root of z' at
        // 1 - u = 2.7e-5, W(u0) = -2.3e-13 against a noise of 3.6e-13: the chord covered a gap of
        // 8e-4 r.)
        // Only where u0 is placed to within kSweepModelWidth of u: where z'' vanishes with z' (p' = 0
        // to second order at u = 1/2 of a thick symmetric segment) its uncertainty is the whole
        // range, and W's signs at the range's ends say nothing of W at u0 (a ray in the plane of
        // such a segment lost that chord, a gap of 1e-11 reported).
        // Nor where the world places W at the root itself clear of 0 (world_w_at_slope_root, as for
        // `need` above): the ray then lies off disc u0's plane, whatever the frame's W within its
        // tolerance says. (Next to a fanned end 1, tangent 1.7e-12, the ray 1e-12 rad off its
        // tangent, the root 2.3e-10 of u before the end: the frame's W there, 4.6e-21 against a
        // tolerance of 1.2e-17, took the ball's whole chord, an exit 0.0092 late.)
        bool in_plane = true;
        if (!both_sides && l.world != nullptr && l.ray != nullptr) {
            if (root_dt * width <= knobs::kSweepModelWidth) {
                const int wa = detail::world_w_sign(l, u_win_lo);
                in_plane = wa == 0 || detail::world_w_sign(l, u_win_hi) != wa;
            }
            if (std::fabs(rw.v) > rw.err) in_plane = false;  // false for NaN
        }
        // A root moved off the end is placed far inside the root tolerance that w_tol0 allows
        // for: its chord only where the discs on both sides sweep it.
        if ((both_sides || !moved_off_end) && in_plane && detail::add_chord(sr, p, t0, w_tol, out)) continue;
        // Not the chord: each side's own sweep (add_sweep) where N cannot resolve it.
        detail::add_sweep(sr, p, t0, -1, tg, caps, out);
        detail::add_sweep(sr, p, t0, +1, tg, caps, out);
    }
    detail::add_end_sweep(sr, p, 0, caps, out);
    detail::add_end_sweep(sr, p, 1, caps, out);
}

// Whether a plane-clipped range needs the unclipped answer as well (range_intervals): only where
// the clipped cubics may have lost what places a root of W or z', that is where the range is
// narrow or z' may vanish in it (the ray parallel to a normal plane there). Elsewhere z' is clear
// of 0 throughout, s = z + W/z' is smooth, and the clipped solve alone is exact.
inline bool needs_unclipped(const SubRange& sr) {
    if (sr.b - sr.a < knobs::kUnclippedBelowWidth) return true;
    const Bernstein<2> zp = sr.l.z.derivative();
    const Bernstein<2> xp = sr.l.x.derivative(), yp = sr.l.y.derivative();
    const double scale = std::max(std::max(xp.max_abs_coeff(), yp.max_abs_coeff()), zp.max_abs_coeff());
    const double margin = knobs::kUnclippedSlopeMargin * scale;
    return !(zp.min_coeff() > margin || zp.max_coeff() < -margin);  // negated: NaN takes the union
}

// The same, after clipping the range to where the ray can lie in a disc's plane within the disc:
// N <= 0 needs W^2 <= z'^2 D <= (max |z'| max r)^2. For a ray nearly in the normal planes (z'
// small: a ray almost perpendicular to the hair) N's pieces are far narrower than the ball's,
// around the roots of W, and N on the wide range is a small difference of large terms whose
// rounding would swamp them; on the clipped range every term is small and N is accurate.
// need_hi = false lets the fast path leave the exit unsolved (the interval's hi is then only a
// lower bound of it, at least its lo); the general solve always finds both ends.
// whole_polys: make_polys(whole.l).
template <int Cap>
void range_intervals(const SubRange& whole, const Polys& whole_polys, Caps caps, IntervalList<Cap>& out,
                     bool need_hi = true, int split = knobs::kInPlaneEndSplits) {
    // Every disc thinner than the frame's rounding (below_rounding): the polynomials' signs say
    // nothing there, and the world segment's witness decides (range_intervals_clipped).
    if (below_rounding(whole.l)) {
        range_intervals_clipped(whole, caps, out, 0, false);
        return;
    }
    // The fast path first, on the whole range: where its bounds decide (N clear of its noise
    // floor), clipping by the disc planes has nothing to add.
    if (detail::convex_piece(whole, whole_polys, caps, out, need_hi)) return;
    if (split > 0) {
        // In-plane by the range's measure but not by an end's own tangent (kInPlaneEndTangentRatio):
        // the two halves on their own.
        const Bernstein<2> xp = whole.l.x.derivative(), yp = whole.l.y.derivative();
        const double across = std::max(xp.max_abs_coeff(), yp.max_abs_coeff());
        const double zmax = whole.l.z.derivative().max_abs_coeff();
        if (zmax <= knobs::kInPlaneSlope * across) {
            bool small_end = false;
            for (const int i : {0, 2}) {
                const double local = std::max(std::fabs(xp.c[i]), std::fabs(yp.c[i]));
                const bool small = zmax > knobs::kInPlaneSlope * local && local < knobs::kInPlaneEndTangentRatio * across;
                // A small end inside the segment may be a near-cusp at the seam of two candidate
                // ranges (their splits halve [0, 1]: a cusp at u = 1/2), where neither range sees
                // the turn: its ball's chord stands for the discs about it, as for a near-cusp
                // inside a range. (A straight segment folding back at u = 1/2 up to its
                // coordinates' rounding, the ray near the fold's plane: the halving towards the
                // cusp from both sides made a touch of the ball's chord [1.889, 2.134].)
                if (small && split == knobs::kInPlaneEndSplits && detail::near_cusp(whole, 0.5 * i))
                    detail::add_chord(whole, whole_polys, 0.5 * i, kInfinity, out);
                small_end = small_end || small;
            }
            if (small_end) {
                const double mid = 0.5 * (whole.a + whole.b);
                for (const auto& [t0, t1, a, b] : {std::array<double, 4>{0.0, 0.5, whole.a, mid}, std::array<double, 4>{0.5, 1.0, mid, whole.b}}) {
                    const SubRange part{restrict(whole.l, t0, t1), a, b};
                    range_intervals(part, make_polys(part.l), caps, out, need_hi, split - 1);
                }
                return;
            }
        }
    }
    SubRange sr = whole;
    bool clipped = false;
    for (int pass = 0; pass < ::hairline::knobs::kMaxClipPasses; ++pass) {
        const Bernstein<2> xp = sr.l.x.derivative(), yp = sr.l.y.derivative(), zp = sr.l.z.derivative();
        const double zmax = zp.max_abs_coeff();
        const double across = std::max(xp.max_abs_coeff(), yp.max_abs_coeff());
        // Worth it only where the ray is close to the normal planes (elsewhere the ball's clip
        // already bounds N's pieces), and not where it is in them (z' = 0: the roots of W are
        // found directly, and clipping to them would only shrink the range to nothing).
        if (!(zmax < knobs::kPlaneClipSlope * across) ||
            zmax <= std::max(::hairline::knobs::kNoiseUlps * DBL_EPSILON, knobs::kInPlaneSlope) * across)
            break;
        const Bernstein<5> xxp = sr.l.x * xp, yyp = sr.l.y * yp;
        const Bernstein<5> W = xxp + yyp;
        const double noise = ::hairline::knobs::kNoiseUlps * DBL_EPSILON * (xxp.max_abs_coeff() + yyp.max_abs_coeff());
        const double bound = zmax * std::max(sr.l.r.max_coeff(), 0.0) + noise;
        auto [t0, t1] = band_range(W, -bound, bound);
        if (!(t1 >= t0)) {  // no disc plane through the ray within its disc ...
            // ... unless the range is already clipped so narrow that W is lost in the rounding
            // of the restricted cubics (see needs_unclipped): the unclipped range decides then.
            if (clipped && needs_unclipped(sr)) range_intervals_clipped(whole, caps, out, 0, false);
            return;
        }
        t0 = std::max(t0, 0.0);
        t1 = std::min(t1, 1.0);
        if (t1 - t0 > 1.0 - ::hairline::knobs::kRangeClipProgress) break;
        if ((sr.b - sr.a) * (t1 - t0) < knobs::kPieceClusterWidth) break;  // as narrow as a root gets
        const double a = sr.a, b = sr.b;
        sr.l = restrict(sr.l, t0, t1);
        sr.a = t0 > 0.0 ? a + (b - a) * t0 : a;
        sr.b = t1 < 1.0 ? a + (b - a) * t1 : b;
        clipped = true;
        if (!(sr.b > sr.a)) break;
    }
    range_intervals_clipped(sr, caps, out, 0, clipped);  // unclipped: the fast path was tried
    // Clipped to a very narrow range, the restricted cubics can lose the digits that place a root
    // of W or z' (a ray exactly in a normal plane through the axis's side); the unclipped range
    // keeps them but resolves thin near-plane pieces poorly. Both are conservative in different
    // regimes, so near the normal planes the solid is taken as the union of the two answers.
    // (Known to be imperfect: see the disc cases in tests/python/test_exact.py KNOWN_FAILURES.)
    if (clipped && needs_unclipped(sr)) range_intervals_clipped(whole, caps, out, 0, false);
}

template <int Cap>
void range_intervals(const SubRange& whole, Caps caps, IntervalList<Cap>& out, bool need_hi = true) {
    range_intervals(whole, make_polys(whole.l), caps, out, need_hi);
}

inline Intervals intervals(const Ranges& ranges, Caps caps, bool need_hi = true) {
    Intervals out;
    for (const SubRange& r : ranges) range_intervals(r, caps, out, need_hi);
    return out;
}

inline Hit make_hit(const LocalSegment& l, const RayFrame& f, const Boundary& b, bool entering) {
    Hit h;
    h.t = f.t_of(b.s);
    h.u = b.u;
    h.entering = entering;
    // p, p', p'', r and r' at u: one de Casteljau pass per cubic.
    const auto jx = l.x.jet(b.u), jy = l.y.jet(b.u), jz = l.z.jet(b.u), jr = l.r.jet(b.u);
    const Vec3 w{-jx.value, -jy.value, b.s - jz.value};  // hit point minus disc centre, local
    const Vec3 T{jx.d1, jy.d1, jz.d1};
    const double tl = length(T);
    const Vec3 th = tl > 0.0 ? T / tl : unit_tangent(l, b.u);  // unit_tangent: T / |T| where |T| > 0
    Vec3 n;
    bool orient = true;
    if (b.kind == BoundaryKind::cap0) {
        n = -th;
        orient = false;
    } else if (b.kind == BoundaryKind::cap1) {
        n = th;
        orient = false;
    } else if (b.kind == BoundaryKind::fold || !(tl > 0.0)) {
        // A fold is where the disc planes envelope: the surface is tangent to disc u's plane. A
        // disc with no tangent (p' = 0) is a whole ball, whose normal is radial.
        n = b.kind == BoundaryKind::fold ? th : w;
    } else {
        // Swept circle S(u, v) = p + r (cos v n1 + sin v n2) with a rotation-minimising frame:
        // S_u x S_v is parallel to alpha w^ - r' t^, alpha = |p'| - r (w^ . p'') / |p'|.
        const Vec3 wp = w - dot(w, th) * th;
        const double wl = length(wp);
        const Vec3 wh = wl > 0.0 ? wp / wl : Vec3{0, 0, entering ? -1.0 : 1.0};
        const Vec3 pp{jx.d2, jy.d2, jz.d2};
        const double alpha = tl - jr.value * dot(wh, pp) / tl;
        n = alpha * wh - jr.d1 * th;
        orient = !(alpha > 0.0);  // only a folded rim can face inwards
    }
    const double nl = length(n);
    n = nl > 0.0 ? n / nl : Vec3{0, 0, entering ? -1.0 : 1.0};
    // Outward means against the ray where it enters, along it where it leaves.
    if (orient && ((entering && n.z > 0.0) || (!entering && n.z < 0.0))) n = -n;
    h.normal = f.to_world(n);
    h.v = angle_around(w, th);
    return h;
}


// For strands and scenes: appends the segment's unmerged intervals of the ray line, in ray t
// (not clipped to [tmin, tmax], except that parts wholly outside it may be left out), tagged with
// `tag`. caps: which ends of this segment are strand ends closed by a cap; an end that is open
// there (or an inner joint) gives non-reportable crossings, and merging with the neighbouring
// segment's intervals removes joint crossings.
// frame: make_frame(ray), made once by a caller that solves many segments for the ray.
// need_hi = false may leave exits unsolved, and t_limit leave out intervals that begin after
// it, as round::append_intervals says.
template <int Cap>
void append_intervals(const Segment& seg, const Ray& ray, const RayFrame& frame, Caps caps, std::int32_t tag,
                      IntervalList<Cap>& out, bool need_hi = true, double t_limit = kInfinity) {
    const Prepared p = prepare(seg, ray, frame);
    if (p.missed) return;
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    const int from = out.size();
    for (const SubRange& r : ranges)
        if (!range_after(r, p.f, t_limit)) range_intervals(r, caps, out, need_hi);
    append_tip_touches(seg, ray, p.f, out, true);
    to_ray_t(out, from, p.f.s0, p.f.dlen, tag);
}
template <int Cap>
void append_intervals(const Segment& seg, const Ray& ray, Caps caps, std::int32_t tag, IntervalList<Cap>& out) {
    append_intervals(seg, ray, make_frame(ray), caps, tag, out);
}

// The Hit at an interval end b of append_intervals (b.s in ray t) on this segment; the second
// form takes the segment's frame, prepare(seg, ray), made once for several ends.
inline Hit hit_at(const Prepared& p, const Boundary& b, bool entering) {
    return hit_in_ray_t(p, b, entering, [](const LocalSegment& l, const RayFrame& f, const Boundary& lb, bool e) {
        return make_hit(l, f, lb, e);
    });
}
inline Hit hit_at(const Segment& seg, const Ray& ray, const Boundary& b, bool entering) {
    return hit_at(prepare(seg, ray), b, entering);
}

// The first crossing at or after tmin (the exit when the ray starts inside), if any in [tmin, tmax].
// With open caps a crossing of an end face is not a crossing: the ray goes on into the tube.
inline std::optional<Hit> first_hit(const Segment& seg, const Ray& ray, Caps caps = Caps::closed) {
    const Prepared p = prepare(seg, ray);
    if (p.missed) return std::nullopt;
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    // Entries first (first_from_entries): the fast path then need not solve for exits.
    {
        Intervals entries = intervals(ranges, caps, false);
        append_tip_touches(seg, ray, p.f, entries, true);
        if (const FirstEntry e = first_from_entries(entries, p.f.smin, p.f.smax); e.decided) {
            if (!e.entry) return std::nullopt;
            return make_hit(p.l, p.f, *e.entry, true);
        }
    }
    Intervals iv = intervals(ranges, caps);
    append_tip_touches(seg, ray, p.f, iv, true);
    merge_intervals(iv, seam_gap(p.l));
    const auto b = first_boundary(iv, p.f.smin, p.f.smax);
    if (!b) return std::nullopt;
    return make_hit(p.l, p.f, b->first, b->second);
}

// Every crossing in [tmin, tmax], in increasing t.
inline Crossings all_crossings(const Segment& seg, const Ray& ray, Caps caps = Caps::closed) {
    const Prepared p = prepare(seg, ray);
    if (p.missed) return {};
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    Intervals iv = intervals(ranges, caps);
    append_tip_touches(seg, ray, p.f, iv, true);
    merge_intervals(iv, seam_gap(p.l));
    return collect_crossings(iv, p.f.smin, p.f.smax,
                             [&](const Boundary& b, bool entering) { return make_hit(p.l, p.f, b, entering); });
}

// Closed caps: whether some x(t), t in [tmin, tmax], is inside the solid. Open caps: whether the
// surface is crossed in [tmin, tmax] (what first_hit would find).
inline bool any_hit(const Segment& seg, const Ray& ray, const RayFrame& frame, Caps caps) {  // frame: make_frame(ray)
    const Prepared p = prepare(seg, ray, frame);
    if (p.missed) return false;
    if (caps == Caps::closed) {
        // A witness near the closest approach ends the search before any polynomial is built:
        // N(u) <= 0 puts the ray point s(u) = z + W/z' inside disc u.
        const double u = closest_approach_guess(p.l);
        const double x = p.l.x(u), y = p.l.y(u), r = p.l.r(u), z = p.l.z(u);
        const double xp = p.l.x.derivative()(u), yp = p.l.y.derivative()(u), zp = p.l.z.derivative()(u);
        const double w = x * xp + y * yp, d = r * r - x * x - y * y;
        if (zp != 0.0 && r > 0.0 && w * w - zp * zp * d <= 0.0 &&
            r > ::hairline::knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray) &&  // see round::any_hit
            detail::frame_point_in_disc(p.l, x, y, r, xp, yp, zp, w, d)) {
            const double s = z + w / zp;
            if (s >= p.f.smin && s <= p.f.smax) return true;
        }
    }
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    Intervals iv;
    for (const SubRange& r : ranges) {
        const Polys polys = make_polys(r.l);
        if (caps == Caps::closed) {
            // A witness ends the search: N(t) <= 0 with s(t) in range puts a point of the range
            // inside disc t. Try the control abscissae where N's coefficients are <= 0.
            if (polys.D.max_coeff() < 0.0) {  // every ball misses, unless below the rounding at a tip
                const double t = tip_witness(r, polys.D.max_coeff(), exact::disc_margin);
                if (t == t && r.l.z(t) >= p.f.smin && r.l.z(t) <= p.f.smax) return true;
                continue;
            }
            for (int k = 0; k <= 10; ++k) {
                if (polys.N.c[k] > 0.0) continue;
                const double t = k / 10.0;
                if (polys.N(t) <= 0.0 && std::fabs(polys.zp(t)) > polys.noise_zp && r.l.r(t) > 0.0 &&
                    r.l.r(t) > ::hairline::knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray) &&
                    detail::frame_point_in_disc(r.l, r.l.x(t), r.l.y(t), r.l.r(t), r.l.x.derivative()(t), r.l.y.derivative()(t),
                                                polys.zp(t), polys.W(t), polys.D(t))) {
                    const double s = detail::s_at(r.l, polys, t, polys.D(t));
                    if (s >= p.f.smin && s <= p.f.smax) return true;
                }
            }
        }
        range_intervals(r, polys, caps, iv);
    }
    append_tip_touches(seg, ray, p.f, iv, true);
    merge_intervals(iv, seam_gap(p.l));
    return blocks(iv, p.f.smin, p.f.smax, caps == Caps::closed);
}

inline bool any_hit(const Segment& seg, const Ray& ray, Caps caps = Caps::closed) {
    return any_hit(seg, ray, make_frame(ray), caps);
}

}  // namespace hairline::disc
