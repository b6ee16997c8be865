// The round solid: the union of the balls |x - p(u)| <= r(u), u in [0, 1] (SOLIDS.md).
//
// In the ray frame (ray = z axis) ball u meets the ray line iff D(u) = r^2 - x^2 - y^2 >= 0, in the
// chord [z - sqrt(D), z + sqrt(D)] =: [lo(u), hi(u)]. On each piece K of {D >= 0} the chords sweep
// the single interval [min_K lo, max_K hi]. lo' = z' - D'/(2 sqrt D) and hi' = z' + D'/(2 sqrt D)
// vanish only where 4 z'^2 D = D'^2, so the extrema are at the ends of K or at roots of
// E = 4 z'^2 D - D'^2 (degree 10). Roots of D and E are isolated with certified bounds
// (bernstein.hpp); nothing is sampled.
#pragma once

#include <cfloat>
#include <cmath>
#include <optional>

#include "hairline/bernstein.hpp"
#include "hairline/intervals.hpp"
#include "hairline/ray_frame.hpp"
#include "hairline/segment.hpp"

namespace hairline::round {

namespace knobs {
// A near-double root of D narrower than this (in u) is accepted as a touching point. The t error
// it can cause is |z'| * width: for 2^-40 that is 1e-12 of the segment's length, below 1e-5 of
// the radius for any radius down to 1e-7 of the length.
inline constexpr double kPieceClusterWidth = 0x1p-40;
// Roots of E only place the extrema of lo and hi, where lo and hi are stationary: an error w in u
// costs O(w^2) in t, so a coarser cluster (6e-8 in u) keeps t within 1e-5 r for r >= 1e-5 L.
inline constexpr double kExtremumClusterWidth = 0x1p-24;
// The fast path (detail::concave_piece) decides only where D's values are this many noise floors
// clear of 0: at the range's ends, at its peak and in the upper bound of its peak. 1024 noise
// floors (6.4e4 ulps of D's terms) leave the rounding of every value it compares (a few floors)
// far behind, and cost the fast path only rays that graze within ~1e-11 r of the surface.
inline constexpr double kFastClearFloors = 1024.0;
// ... and takes lo (or hi) for convex (concave) on the piece only where the second derivative's
// bound from D'' beats z'' by this factor, so that rounding in either bound cannot flip it.
inline constexpr double kFastConvexMargin = 2.0;
// A cluster of roots (D's here, N's in the disc solver, which uses these two knobs too) at least
// this wide in u is a stretch where the polynomial is within the noise floor of the whole range,
// not a near-double root: it is solved again on its own, where the restricted cubics give it a
// floor of their own. (A ray 8e-10 off a tip whose radius grows like u^2: D < 0 for u < 2.7e-4 but
// below the floor up to 2e-3, so the piece began at the tip itself, 5e-4 before the true entry.)
// 2^-30 stays far above the near-double roots (kPieceClusterWidth), which are touching points.
inline constexpr double kResolveClusterWidth = 0x1p-30;
// At most this many nested re-solves: each gains the digits the stretch's smaller magnitudes give
// back; what is left below the last one is treated as before (witnesses in the cluster). Here each
// is made only where the stretch's floor (its own, or what the restriction carries of the
// parent's magnitudes, kRestrictionUlps) is at least kResolveFloorGain times below the parent's.
inline constexpr int kMaxClusterResolves = 3;
inline constexpr double kResolveFloorGain = 16.0;
// A restriction's coefficients carry about 18 roundings of the parent's largest coefficient (two
// de Casteljau passes of three levels), so D on the stretch carries twice that times the
// stretch's own magnitudes: 64 covers it.
inline constexpr double kRestrictionUlps = 64.0;
// Newton on D' places D's peak only to bound it (D <= D(t*) + |D'(t*)| on a concave range): a
// last step of 1e-4 of the range leaves an error of about its square, so |D'(t*)| is ~1e-8 of
// D'' and the bound that much above the peak (a near miss 1e-3 r off the surface has a peak of
// -2e-3 r^2, D'' ~ -10 r^2), and it is a step sooner than 1e-7 (bench mix: 3.05 -> 2.3 steps).
inline constexpr double kFastPeakTolerance = 1e-4;
// The fast path's stationary points of lo and hi (in the range's own t): a last Newton step of
// 1e-5 leaves an error of about its square (1e-10), which costs its square again in s (lo and hi
// are stationary there), far below any rounding, and puts u within 1e-10 of the range's width
// for the hit's u, normal and v (a normal error of ~1e-10 L / r). A step sooner than
// ::hairline::knobs::kExtremumTolerance (1e-9; bench mix: 3.9 -> 2.9 steps for a first hit).
inline constexpr double kFastExtremumTolerance = 1e-5;
}  // namespace knobs

using Intervals = IntervalList<12>;

// D on a sub-range, in its local parameter.
struct Polys {
    Bernstein<6> D;
    double noise_D = 0.0;
};

inline Polys make_polys(const LocalSegment& l) {
    Polys p;
    const Bernstein<6> rr = square(l.r), xx = square(l.x), yy = square(l.y);
    p.D = rr - (xx + yy);
    p.noise_D = ::hairline::knobs::kNoiseUlps * DBL_EPSILON * (rr.max_abs_coeff() + xx.max_abs_coeff() + yy.max_abs_coeff());
    // ... and what x^2 + y^2 carry of the frame's absolute rounding of x and y (a few l.rounding
    // each, ::hairline::knobs::kFrameRoundingUlps): far below the relative floor where the hair
    // passes the ray at a fraction of its radius, but not where x and y are themselves that small
    // (a ray 2e-16 from a zero-radius tip along its tangent: the frame's x of 4e-15 is rounding,
    // and D rose above its relative floor in balls of radius 6e-16 that miss the line by 4e-15).
    p.noise_D = std::max(p.noise_D, 2.0 * ::hairline::knobs::kFrameRoundingUlps * l.rounding * (l.x.max_abs_coeff() + l.y.max_abs_coeff()));
    return p;
}

namespace detail {

// lo(t) = z - sqrt(D) is smallest, hi(t) = z + sqrt(D) largest, on the piece [k.lo, k.hi] (local t
// of the sub-range) at its ends or at roots of E. Calls consider(t) for every candidate.
// need_hi = false skips the root of hi' where it is solved for on its own: the interval's hi is
// then only a lower bound (first_hit uses that when every interval starts after smin).
template <class Consider>
void extremum_candidates(const LocalSegment& l, const Polys& p, const Span& k, bool need_hi, Consider&& consider) {
    consider(k.lo);
    consider(k.hi);
    if (!(k.hi > k.lo)) return;
    // E on the piece, from D and z restricted to it (tighter than restricting E itself).
    const Polys pk{p.D.restrict(k.lo, k.hi), p.noise_D};
    const Bernstein<2> zp = l.z.restrict(k.lo, k.hi).derivative();
    const Bernstein<5> Dp = pk.D.derivative();
    const Bernstein<4> zp2 = zp * zp;
    const Bernstein<10> E = 4.0 * (zp2 * pk.D) - Dp * Dp;
    const double w = k.hi - k.lo;
    auto to_range = [&](double t) { return k.lo + w * t; };
    // E's own rounding, from the magnitudes of its two products (length^4, as E is). The candidates
    // are judged on the computed D, so D's own floor has no place here; added in, its length^2
    // swamped E wherever the coordinates are small (test_exact.py's round_extremum_floor_of_a_tiny_
    // segment, a case scaled by 2^-51, r ~ 1e-16: E's floor above its coefficients, one cluster of
    // E's roots for the whole piece, and the entry 0.03 r late).
    const double noise_E = ::hairline::knobs::kNoiseUlps * DBL_EPSILON *
                           (4.0 * zp2.max_abs_coeff() * pk.D.max_abs_coeff() + Dp.max_abs_coeff() * Dp.max_abs_coeff());

    // The usual piece: D = 0 at both ends, rising at the first and falling at the last. There
    // lo' runs from -inf to +inf and hi' from +inf to -inf, so each has a root; if E (whose roots
    // are the roots of both) has only 2 sign variations, each has exactly one. Newton on lo' and
    // hi' themselves then finds them even when they are very close (a ray nearly perpendicular to
    // the hair), where isolating two close roots of E would take many subdivisions.
    if (E.max_sign_variations(noise_E) == 2 && pk.D.c[0] <= pk.noise_D && pk.D.c[6] <= pk.noise_D && Dp.c[0] > 0.0 &&
        Dp.c[5] < 0.0) {
        const Bernstein<4> Dpp = Dp.derivative();
        const Bernstein<1> zpp = zp.derivative();
        // Starting points from the model piece D = 4 Dm t (1 - t), z = z0 + z1 t (a straight tube
        // crossed by the ray): lo' = 0 at 1 - 2t = k / sqrt(4 + k^2), hi' = 0 at 1 - 2t = -k / sqrt(4 +
        // k^2), k = z1 / sqrt(Dm), with z1 = z(1) - z(0) (the mean of z''s coefficients) and Dm = D(1/2).
        double x_model = 0.0;
        if (const double dm = pk.D(0.5); dm > 0.0) {
            const double k = (zp.c[0] + zp.c[1] + zp.c[2]) / (3.0 * std::sqrt(dm));
            x_model = k / std::sqrt(4.0 + k * k);  // NaN (inf / inf) is caught below
        }
        auto newton = [&](double side) {  // lo' = z' - D'/(2 sqrt D), hi' = z' + D'/(2 sqrt D)
            return [&, side](double t) {
                const double d = pk.D(t), dp = Dp(t);
                if (!(d > 0.0)) return std::pair{side * dp, std::numeric_limits<double>::quiet_NaN()};
                const double sq = std::sqrt(d);
                const double f = zp(t) + side * dp / (2.0 * sq);
                const double df = zpp(t) + side * (Dpp(t) / (2.0 * sq) - dp * dp / (4.0 * d * sq));
                return std::pair{f, df};
            };
        };
        // side -1: (1 - x) / 2, side +1: (1 + x) / 2 (NaN: the bracket's middle)
        auto start = [&](double side) { return BracketedNewton(0.0, 1.0, side < 0 ? -1 : 1, 0.5 * (1.0 + side * x_model)); };
        const double tol = ::hairline::knobs::kExtremumTolerance / w;
        if (!need_hi) {
            consider(to_range(refine_bracketed(newton(-1.0), 0.0, 1.0, -1, start(-1.0).x, tol)));
            return;
        }
        // Both roots in one loop (the same answers as one at a time).
        const auto [t_lo, t_hi] = refine_bracketed_pair(newton(-1.0), start(-1.0), tol, newton(1.0), start(1.0), tol);
        consider(to_range(t_lo));
        consider(to_range(t_hi));
        return;
    }
    RootList<24> ext;
    find_roots(E, 0.0, 1.0, noise_E, knobs::kExtremumClusterWidth / w, ext, ::hairline::knobs::kExtremumTolerance / w);
    for (const RootSpan& r : ext) {
        consider(to_range(r.lo));
        if (r.cluster) {
            consider(to_range(0.5 * (r.lo + r.hi)));
            consider(to_range(r.hi));
        }
    }
}

// The usual range in one go: D concave on it and clearly negative at both ends, so {D >= 0} is
// one piece or none, with no root of D to isolate; and lo = z - sqrt D convex on that piece (hi
// concave), so each has a single stationary point, found by Newton without forming E. Appends
// that piece's interval (or, where D's bound says the balls all miss, nothing) and returns true;
// returns false, appending nothing, wherever a condition is not met with room to spare
// (knobs::kFastClearFloors, kFastConvexMargin), for the general solve to take over.
//
// Why it is exact: a concave D lies below its tangent at any t*, D(t) <= D(t*) + D'(t*) (t - t*),
// which bounds the peak from one evaluation. On the piece lo'' = z'' - D''/(2 sqrt D) +
// D'^2/(4 D^1.5) >= min z'' + min(-D'')/(2 sqrt(max D)), so a positive bound makes lo convex, and
// lo' runs from -inf at the piece's first end to +inf at its last: one root. Outside the piece
// the Newton function continues as -D' (hi: +D'), of the same sign there, so [0, 1] brackets it.
template <int Cap>
bool concave_piece(const SubRange& sr, const Polys& p, bool need_hi, IntervalList<Cap>& out) {
    const LocalSegment& l = sr.l;
    const Bernstein<6>& D = p.D;
    const double clear = knobs::kFastClearFloors * p.noise_D;
    if (!(D.c[0] < -clear && D.c[6] < -clear)) return false;  // negated: NaN falls through
    const Bernstein<5> Dp = D.derivative();
    const Bernstein<4> Dpp = Dp.derivative();
    // D'' coefficients are 6 * 5 second differences of D's, each off by at most 4 noise floors.
    const double dpp_max = Dpp.max_coeff();
    if (!(dpp_max < -6.0 * 5.0 * 4.0 * p.noise_D)) return false;
    // D's peak: D' falls from D'(0) to D'(1) (concave), so it is at 0, at 1 or at D''s root.
    double tp = 0.0;
    if (Dp.c[5] >= 0.0) {
        tp = 1.0;
    } else if (Dp.c[0] > 0.0) {
        // Started where D''s chord crosses 0: D' is nearly linear wherever D is nearly a parabola
        // (the usual piece), so a step or two converges.
        tp = refine_bracketed([&](double t) { return std::pair{Dp(t), Dpp(t)}; }, 0.0, 1.0, 1,
                              Dp.c[0] / (Dp.c[0] - Dp.c[5]), knobs::kFastPeakTolerance);
    }
    const double dm = D(tp), dpm = Dp(tp);
    const double bound = dm + std::fabs(dpm) * std::max(tp, 1.0 - tp);
    if (bound < -clear) return true;  // every ball misses the line (no tip: both ends are clear)
    if (!(dm > clear)) return false;  // a graze within the noise, or NaN: the general solve
    // Convexity of lo (concavity of hi) on the piece, from the bounds of z'' and D''.
    const Bernstein<1> zpp = l.z.derivative().derivative();
    const double pull = -dpp_max / (2.0 * std::sqrt(bound));
    // Both, whatever need_hi: the path taken (and so the entry's last bits) must not depend on the
    // query, or a scene's first hit and its all crossings could differ by an ulp.
    if (!(zpp.min_coeff() + pull > (1.0 - 1.0 / knobs::kFastConvexMargin) * pull)) return false;
    if (!(zpp.max_coeff() - pull < -(1.0 - 1.0 / knobs::kFastConvexMargin) * pull)) return false;
    const Bernstein<2> zp = l.z.derivative();
    // Starting points from the model piece (see extremum_candidates): D = Dm - h'' (t - t*)^2 / 2
    // about the peak, half-width w = sqrt(2 Dm / -D''), and z' constant.
    const double half = std::sqrt(2.0 * dm / -Dpp(tp));
    const double k = zp(tp) * 2.0 * half / std::sqrt(dm);
    const double x_model = k / std::sqrt(4.0 + k * k);
    Boundary lo{kInfinity, 0.0, BoundaryKind::ball}, hi{-kInfinity, 0.0, BoundaryKind::ball};
    auto newton = [&](double side) {  // lo' = z' - D'/(2 sqrt D), hi' = z' + D'/(2 sqrt D)
        return [&, side](double t) {
            const double d = D(t), dp = Dp(t);
            if (!(d > 0.0)) return std::pair{side * dp, std::numeric_limits<double>::quiet_NaN()};
            const double sq = std::sqrt(d);
            const double f = zp(t) + side * dp / (2.0 * sq);
            const double df = zpp(t) + side * (Dpp(t) / (2.0 * sq) - dp * dp / (4.0 * d * sq));
            return std::pair{f, df};
        };
    };
    auto start = [&](double side) { return BracketedNewton(0.0, 1.0, side < 0 ? -1 : 1, tp + side * half * x_model); };
    const double tol = knobs::kFastExtremumTolerance;
    // The two roots in one loop where both are wanted (the same answers as one at a time).
    const auto [t_lo, t_hi] = need_hi ? refine_bracketed_pair(newton(-1.0), start(-1.0), tol, newton(1.0), start(1.0), tol)
                                      : std::pair{refine_bracketed(newton(-1.0), 0.0, 1.0, -1, start(-1.0).x, tol), 0.0};
    for (const double side : {-1.0, 1.0}) {
        if (side > 0 && !need_hi) break;
        const double t = side < 0 ? t_lo : t_hi;
        const double d = D(t);
        if (!(d > 0.0)) {
            // Landed where D rounds to <= 0: the piece is a sliver within rounding of a point.
            // For lo, the general solve decides; hi keeps the chord end at lo's point (equal to
            // rounding), so that the path taken does not depend on need_hi.
            if (side < 0) return false;
            break;
        }
        const double sq = std::sqrt(d), z = l.z(t);
        if (side < 0) lo = {z - sq, sr.u_of(t), BoundaryKind::ball};
        hi = {z + sq, sr.u_of(t), BoundaryKind::ball};  // with need_hi false: a lower bound of the exit
    }
    out.push_back({lo, hi});
    return true;
}

}  // namespace detail

// D's floor on a stretch q restricted from l: its own, or what the restriction carries of l's
// magnitudes (kRestrictionUlps), whichever is larger.
inline Polys stretch_polys(const LocalSegment& q, const LocalSegment& l) {
    Polys p = make_polys(q);
    const double carried = knobs::kRestrictionUlps * DBL_EPSILON *
                           (q.x.max_abs_coeff() * l.x.max_abs_coeff() + q.y.max_abs_coeff() * l.y.max_abs_coeff() +
                            q.r.max_abs_coeff() * l.r.max_abs_coeff());
    p.noise_D = std::max(p.noise_D, carried);
    return p;
}

// Appends the unmerged intervals (local s) in which the ray line is inside the part of the solid
// over one sub-range. Not clipped to [smin, smax]: callers clip, so that the same intervals
// serve every query.
template <int Cap>
void range_intervals(const SubRange& sr, const Polys& p, IntervalList<Cap>& out, bool need_hi = true,
                     int depth = 0) {  // p: make_polys(sr.l), or stretch_polys for a re-solved stretch
    const LocalSegment& l = sr.l;
    // Every ball thinner than the frame's rounding: the world segment's witness decides, at a point.
    const bool thin = below_rounding(l);
    if (p.D.max_coeff() < 0.0 || thin) {  // every ball misses the line, unless by less than the rounding
        append_tip_point(sr, p.D.max_coeff(), thin, exact::ball_margin, BoundaryKind::ball, out);
        return;
    }
    if (detail::concave_piece(sr, p, need_hi, out)) return;
    const double width = sr.b - sr.a;
    RootList<24> roots;
    find_roots(p.D, 0.0, 1.0, p.noise_D, knobs::kPieceClusterWidth / width, roots);
    SmallVec<Span, 12> pieces;
    nonnegative_spans(p.D, roots, pieces);
    // Wide noise clusters (kResolveClusterWidth) solved again on their own; the pieces are cut at
    // them. A piece's new end at a stretch's edge keeps its candidate: D rises clear of the floor
    // just past it (the piece goes on there), so the chord there is the limit of the piece's own.
    SmallVec<Span, 12> resolved;
    SmallVec<SubRange, 12> stretches;
    SmallVec<Polys, 12> stretch_floors;
    if (depth < knobs::kMaxClusterResolves)
        for (const RootSpan& r : roots) {
            if (!(r.cluster && (r.hi - r.lo) * width >= knobs::kResolveClusterWidth) || stretches.full()) continue;
            const SubRange q{restrict(l, r.lo, r.hi), sr.u_of(r.lo), sr.u_of(r.hi)};
            const Polys qp = stretch_polys(q.l, l);
            if (!(qp.noise_D * knobs::kResolveFloorGain <= p.noise_D)) continue;  // no better there (NaN too)
            resolved.push_back({r.lo, r.hi});
            stretches.push_back(q);
            stretch_floors.push_back(qp);
        }
    std::uint8_t inner[12] = {};
    if (!resolved.empty() && !cut_spans(pieces, resolved, inner)) {
        resolved.clear();
        stretches.clear();
    }
    for (const Span& k : pieces) {
        Boundary lo{kInfinity, sr.u_of(k.lo), BoundaryKind::ball}, hi{-kInfinity, sr.u_of(k.lo), BoundaryKind::ball};
        detail::extremum_candidates(l, p, k, need_hi, [&](double t) {
            const double d = p.D(t);
            const double sq = d > 0.0 ? std::sqrt(d) : 0.0;
            const double z = l.z(t);
            if (z - sq < lo.s) lo = {z - sq, sr.u_of(t), BoundaryKind::ball};
            if (z + sq > hi.s) hi = {z + sq, sr.u_of(t), BoundaryKind::ball};
        });
        out.push_back({lo, hi});
    }
    for (int i = 0; i < stretches.size(); ++i) range_intervals(stretches[i], stretch_floors[i], out, need_hi, depth + 1);
    // A cluster of D's roots that no piece covers: D within its noise there, of either sign. Where
    // the radius is below what that noise resolves (next to a zero-radius tip, r ~ 1e-14) the
    // balls there can still meet the ray; a ball proven to by D evaluated at the point, from the
    // cubics' values (rounded only as the local coordinates are), gives its chord.
    auto witness = [&](double t0, double lo, double hi) {
        const double t = cluster_witness(sr, t0, lo, hi, exact::ball_margin);
        if (!(t == t)) return;  // NaN: no witness
        const double x = l.x(t), y = l.y(t), rr = l.r(t);
        const double d = rr * rr - x * x - y * y;
        // Where the frame decides (t == t0) it needs r > 0 and D >= 0; a double-double witness
        // stands, its chord in the frame being the point z where D rounds below 0.
        if (t == t0 && !(rr > 0.0 && d >= 0.0)) return;
        const double sq = d > 0.0 ? std::sqrt(d) : 0.0, z = l.z(t);
        out.push_back({{z - sq, sr.u_of(t), BoundaryKind::ball}, {z + sq, sr.u_of(t), BoundaryKind::ball}});
    };
    if (resolved.empty())
        at_uncovered_clusters(l, roots, pieces, witness);
    else  // the stretches' clusters are their own solves'
        at_uncovered_clusters(l, roots, joined_spans(pieces, resolved), witness);
}

template <int Cap>
void range_intervals(const SubRange& sr, IntervalList<Cap>& out, bool need_hi = true) {
    range_intervals(sr, make_polys(sr.l), out, need_hi);
}

inline Intervals intervals(const Ranges& ranges, bool need_hi = true) {
    Intervals out;
    for (const SubRange& r : ranges) range_intervals(r, out, need_hi);
    return out;
}

inline Hit make_hit(const LocalSegment& l, const RayFrame& f, const Boundary& b, bool entering) {
    Hit h;
    h.t = f.t_of(b.s);
    h.u = b.u;
    h.entering = entering;
    // p and p' at u: one de Casteljau pass per cubic.
    const auto jx = l.x.jet(b.u), jy = l.y.jet(b.u), jz = l.z.jet(b.u);
    const Vec3 w{-jx.value, -jy.value, b.s - jz.value};  // hit point minus ball centre, local
    const double wl = length(w);
    // A zero-radius tip has no sphere to take the normal from: face the ray.
    const Vec3 n = wl > 0.0 ? w / wl : Vec3{0, 0, entering ? -1.0 : 1.0};
    h.normal = f.to_world(n);
    const Vec3 T{jx.d1, jy.d1, jz.d1};
    const double tl = length(T);
    h.v = angle_around(w, tl > 0.0 ? T / tl : unit_tangent(l, b.u));  // unit_tangent where T = 0
    return h;
}


// For strands and scenes: appends the segment's unmerged intervals of the ray line, in ray t
// (not clipped to [tmin, tmax], except that parts wholly outside it may be left out), tagged
// with `tag`. Intervals of several segments of one strand merge into the strand's (merge_intervals).
// need_hi = false leaves the exits unsolved: each interval's hi is then only a lower bound of
// the true exit (at least its lo), which is all a first hit from outside the strand needs.
// t_limit: the caller needs no crossing after it (a first hit found there already); the
// candidate ranges wholly after it are not solved (range_after), and intervals that begin after
// it may be missing.
// frame: make_frame(ray), made once by a caller that solves many segments for the ray.
template <int Cap>
void append_intervals(const Segment& seg, const Ray& ray, const RayFrame& frame, std::int32_t tag,
                      IntervalList<Cap>& out, bool need_hi = true, double t_limit = kInfinity) {
    const Prepared p = prepare(seg, ray, frame);
    if (p.missed) return;
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    const int from = out.size();
    for (const SubRange& r : ranges)
        if (!range_after(r, p.f, t_limit)) range_intervals(r, out, need_hi);
    append_tip_touches(seg, ray, p.f, out, false);
    to_ray_t(out, from, p.f.s0, p.f.dlen, tag);
}
template <int Cap>
void append_intervals(const Segment& seg, const Ray& ray, std::int32_t tag, IntervalList<Cap>& out,
                      bool need_hi = true) {
    append_intervals(seg, ray, make_frame(ray), tag, out, need_hi);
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
inline std::optional<Hit> first_hit(const Segment& seg, const Ray& ray) {
    const Prepared p = prepare(seg, ray);
    if (p.missed) return std::nullopt;
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    // Where every interval starts at or after smin (the ray starts outside: primary and shadow
    // rays), the first crossing is the smallest entry and no exit needs solving for.
    {
        Intervals entries = intervals(ranges, false);
        append_tip_touches(seg, ray, p.f, entries, false);
        if (const FirstEntry e = first_from_entries(entries, p.f.smin, p.f.smax); e.decided) {
            if (!e.entry) return std::nullopt;
            return make_hit(p.l, p.f, *e.entry, true);
        }
    }
    Intervals iv = intervals(ranges);
    append_tip_touches(seg, ray, p.f, iv, false);
    merge_intervals(iv, seam_gap(p.l));
    const auto b = first_boundary(iv, p.f.smin, p.f.smax);
    if (!b) return std::nullopt;
    return make_hit(p.l, p.f, b->first, b->second);
}

// Every crossing in [tmin, tmax], in increasing t.
inline Crossings all_crossings(const Segment& seg, const Ray& ray) {
    const Prepared p = prepare(seg, ray);
    if (p.missed) return {};
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    Intervals iv = intervals(ranges);
    append_tip_touches(seg, ray, p.f, iv, false);
    merge_intervals(iv, seam_gap(p.l));
    return collect_crossings(iv, p.f.smin, p.f.smax,
                             [&](const Boundary& b, bool entering) { return make_hit(p.l, p.f, b, entering); });
}

// Whether some point x(t), t in [tmin, tmax], is inside the solid: the slides' "min G(u, t) < 0",
// decided by bounds and a witness instead of a sampled minimum.
inline bool any_hit(const Segment& seg, const Ray& ray, const RayFrame& frame) {  // frame: make_frame(ray)
    const Prepared p = prepare(seg, ray, frame);
    if (p.missed) return false;
    {
        // A witness near the closest approach ends the search before any polynomial is built:
        // D(u) >= 0 puts the ray point s = z(u) inside ball u.
        // A zero radius (or one within the coordinates' rounding, kWitnessRadiusUlps) is no
        // witness: whether such a point is on the ray is a question of rounding
        // (append_tip_touches answers it exactly for the end tips).
        const double u = closest_approach_guess(p.l);
        const double x = p.l.x(u), y = p.l.y(u), r = p.l.r(u), z = p.l.z(u);
        if (r > 0.0 && r * r - x * x - y * y >= 0.0 && z >= p.f.smin && z <= p.f.smax &&
            r > ::hairline::knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray))
            return true;
    }
    Ranges ranges;
    candidate_ranges(p.l, p.f, ranges);
    Intervals iv;
    for (const SubRange& r : ranges) {
        // A witness ends the search: if D(t) >= 0 the chord of ball t is centred at z(t), so z(t)
        // in [smin, smax] puts a point of the range inside ball t. Try the control abscissae,
        // where the coefficients say D is largest, before solving.
        const Polys polys = make_polys(r.l);
        if (polys.D.max_coeff() < 0.0) {  // every ball misses, unless below the rounding at a tip
            const double t = tip_witness(r, polys.D.max_coeff(), exact::ball_margin);
            if (t == t && r.l.z(t) >= p.f.smin && r.l.z(t) <= p.f.smax) return true;
            continue;
        }
        for (int k = 0; k <= 6; ++k) {
            if (polys.D.c[k] < 0.0) continue;
            const double t = k / 6.0;
            const double z = r.l.z(t);
            if (z >= p.f.smin && z <= p.f.smax && r.l.r(t) > 0.0 && polys.D(t) >= 0.0 &&
                r.l.r(t) > ::hairline::knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray))
                return true;
        }
        range_intervals(r, polys, iv);
    }
    append_tip_touches(seg, ray, p.f, iv, false);
    merge_intervals(iv, seam_gap(p.l));
    return blocks(iv, p.f.smin, p.f.smax, true);
}

inline bool any_hit(const Segment& seg, const Ray& ray) { return any_hit(seg, ray, make_frame(ray)); }

}  // namespace hairline::round
