// The ray-centred frame every solver works in.
//
// The ray becomes the z axis: x(s) = (0, 0, s), s = distance along the unit direction. A segment
// far from the world origin is small in this frame near the ray (only its z is large, and that is
// removed by re-centring), so the polynomials of SOLIDS.md lose no digits to cancellation:
// D(u) = r^2 - x^2 - y^2 is computed from the perpendicular offsets directly instead of as b^2 - ac.
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hairline/bernstein.hpp"
#include "hairline/intervals.hpp"
#include "hairline/predicates.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"

namespace hairline {

namespace knobs {
// Range clipping stops once a pass removes less than this fraction of the remaining u-range;
// the range is then split (if the hull still pokes out of the band) or handed to the solver.
inline constexpr double kRangeClipProgress = 0.3;
// At most this many halvings of the u-range before the solver takes what is left; each level
// can separate two passes of the ray near the curve (a U-shaped segment seen end-on).
inline constexpr int kMaxRangeSplits = 3;
// Clipping passes per range: a handful shrinks a transversal crossing to ~r/L of the segment.
inline constexpr int kMaxClipPasses = 8;
// to_local re-orthogonalises the frame's e1 where the chord's part across the ray is below this
// fraction of the chord. Above it one Gram-Schmidt pass leaves e1 . e3 within a few ulps divided
// by this fraction (x then carries a few times 8 ulps of |P - o|, about what the coordinates' own
// rounding gives it), and the second pass is skipped.
inline constexpr double kFrameSecondPass = 0.125;
// The narrowest u-range handed to a solver (see candidate_ranges): 2^-36 keeps p'(u) to a dozen
// digits after restriction and is still far below any piece that matters (t error |dt/du| 2^-36).
inline constexpr double kMinRangeWidth = 0x1p-36;
// The monotone front of candidate_ranges (monotone_range) cuts u to where |x| <= (1 + this) max r
// instead of max r: the ends of the range are then clear of every ball and disc by at least
// 1 - 1/1.125^2 (20%) of r^2, which the solvers' fast paths need to certify their shape from
// the ends (round.hpp, disc.hpp), at 12.5% more range width.
inline constexpr double kMonotoneBandMargin = 0.125;
// ... and places those two crossings only to this step in u (they are moved outward past what is
// left, so only the range's width depends on it): Newton's last step of 1e-4 leaves an error of
// its square, and one step fewer than at kRootTolerance is 1-2% of a solve.
inline constexpr double kMonotoneCrossingTolerance = 1e-4;
// What each of the frame's x and y carries of absolute rounding, in units of LocalSegment::rounding
// (a 3-term dot product of rounded offsets, e1 itself a few ulps off: kWitnessRadiusUlps counts a
// few of them too): the solvers' noise floors add it where x and y are small enough for it to
// matter (a ray within rounding of the centre curve).
inline constexpr double kFrameRoundingUlps = 4.0;
// Newton steps of closest_approach_guess: two bring a gently curved segment's guess to within
// a fraction of r/L of the closest approach, which is what a witness needs; more cost more than
// the full solve they might save.
inline constexpr int kWitnessSteps = 2;
// Newton steps of closest_approach_in inside a cluster (a u-range narrower than 2^-40 of the
// segment): the distance is nearly quadratic there, so a handful converge to rounding.
inline constexpr int kClusterWitnessSteps = 6;
// seam_gap in ulps of the frame's extent: the s of a seam is computed from two restrictions of the
// cubics (a handful of roundings each) and a root refined to ~1e-13 in u, which moves s by far
// less than 1e-13 of the extent unless the chord is nearly tangent there; 1024 ulps (2e-13 of
// the extent) covers that and stays 1e9 times below the 1e-4 r tolerance for r >= 1e-5 extent.
inline constexpr double kSeamUlps = 1024.0;
// A witness inside a cluster of roots (at_uncovered_clusters) is decided in the frame only where
// r(u) exceeds this many times coordinate_rounding: x and y carry a few of those in error (a
// 3-term dot product of rounded offsets), so below it the frame's "touch" may be the rounding's
// (a ray passing within the rounding of a zero-radius tip), and the ball or disc is sought and
// checked on the world segment in double-double instead (cluster_witness). 16 keeps a factor 3
// over the error.
inline constexpr double kWitnessRadiusUlps = 16.0;
// A cluster witness's u-range that ends within this many ulps of u = 1 is searched up to 1: root
// isolation leaves the last gap or two below 1 (2.2e-16 each) outside its clusters, and there the
// balls next to a zero-radius tip at P3 can be all that meets the line. Any wider reach only
// searches more of the segment (a witness is a point proven inside wherever it is found).
inline constexpr double kTipGapUlps = 8.0;
// curve_through_line halves its bracket of the centre curve's crossing with the line at most this
// many times: down to neighbouring doubles from any bracket inside [0, 1] (doubles next to u ~ 1e-5
// are 2^-69 of it apart, and a bracket's sign is no longer placed well before 2^-128).
inline constexpr int kLineCrossingHalvings = 128;
// tip_crossing is tried where the ray's line passes a zero-radius tip within this many
// coordinate_rounding (~2e-10 for unit coordinates): there the balls next to a tip with r ~ u^2
// can be far below the frame's rounding (r(u0) ~ u0^2 ~ 1e-20 at that distance) and the solvers
// see no sign of them. A wider gate only costs its test (one exact cross product per tip).
inline constexpr double kTipCrossingGate = 0x1p20;
// ... and looks for the crossing within this much u of the tip; beyond it r is above the
// rounding and the solvers' own roots and witnesses decide.
inline constexpr double kTipCrossingReach = 1e-6;
// The bracket about the closest approach that tip_crossing proves a crossing in: this many ulps of
// u0 either side, well over what u0 carries from its double-double Newton steps (an ulp or two),
// and still so narrow that the chord bound ((u_b - u_a)^2 / 8 |W''|, ~1e-30 u0^2 |W''|) stays far
// below a radius that grows like u0 or u0^2 from the tip.
inline constexpr double kTipCrossingBracketUlps = 4.0;
// The disc search of tip_crossing runs over the u's whose balls meet the line by the linear parts
// of W and r about the tip, grown by this fraction of their width either side: the cubic terms
// move that range by ~u of itself (u <= kTipCrossingReach), far less than the pad. A wider range
// only slows the golden-section search a little (a witness is proven wherever it is found).
inline constexpr double kTipCrossingBallRangePad = 0.01;
}  // namespace knobs

struct RayFrame {
    Vec3 o;               // ray origin (world)
    Vec3 e1, e2, e3;      // orthonormal, e3 = d / |d|
    Vec3 d;               // ray direction as given
    double dlen = 1.0;    // |d|
    double s0 = 0.0;      // re-centring shift: local s = distance along e3 from o, minus s0
    double smin = 0.0;    // [tmin, tmax] in local s
    double smax = kInfinity;

    double t_of(double s) const { return (s + s0) / dlen; }
    Vec3 to_world(const Vec3& v) const { return v.x * e1 + v.y * e2 + v.z * e3; }
};

// Derivatives x', y', z' of a LocalSegment's cubics with digits of their own, where the cubics'
// coefficients are rounded values so much larger than their differences that the derivatives of
// the stored cubics keep only a few digits (disc::detail::world_stretch).
struct OwnDerivatives {
    Bernstein<2> x, y, z;
};

// The segment in the ray frame: four cubics x(u), y(u), z(u) (z re-centred) and r(u).
struct LocalSegment {
    Bernstein<3> x, y, z, r;
    // Where set, x', y', z' with their own digits (see OwnDerivatives), for this u-range only:
    // restrict drops it. Null: the cubics' own derivatives.
    const OwnDerivatives* own = nullptr;
    double rmax = 0.0;  // max control radius: r(u) <= rmax on [0, 1] (convex combination)
    // A bound of what x, y, z lose to the frame: DBL_EPSILON times sqrt(3) times the largest
    // control value of |x|, |y|, |z + s0| (>= coordinate_rounding, as |P - o| is at most sqrt(3)
    // times that). Set by hull_misses (prepare); restrict keeps it; 0 where unknown.
    double rounding = 0.0;
    // The segment and ray it was made from (to_local; restrict keeps them), for the witnesses
    // that the frame cannot decide (kWitnessRadiusUlps): valid while the solve that made it runs,
    // null when unknown (the frame's answer then stands alone).
    const Segment* world = nullptr;
    const Ray* ray = nullptr;

    Vec3 point(double u) const { return {x(u), y(u), z(u)}; }
    Vec3 tangent(double u) const { return {x.derivative()(u), y.derivative()(u), z.derivative()(u)}; }
};

// |d| and d / |d|, both from d scaled by its largest component first (no overflow or underflow for
// any finite non-zero d): the frames' dlen and e3 and the scene's ray direction, bit for bit alike.
struct ScaledDirection {
    double length;
    Vec3 unit;
};
inline ScaledDirection scaled_direction(const Vec3& d) {
    const double m = std::max(std::fabs(d.x), std::max(std::fabs(d.y), std::fabs(d.z)));
    const Vec3 dm = d / m;
    const double l = length(dm);
    return {m * l, dm / l};
}
inline double scaled_length(const Vec3& d) { return scaled_direction(d).length; }
inline Vec3 unit_direction(const Vec3& d) { return scaled_direction(d).unit; }

inline RayFrame make_frame(const Ray& ray) {
    RayFrame f;
    f.o = ray.o;
    f.d = ray.d;
    const ScaledDirection sd = scaled_direction(ray.d);
    f.dlen = sd.length;
    f.e3 = sd.unit;
    orthonormal_basis(f.e3, f.e1, f.e2);
    return f;
}

// Transforms the segment into the frame and re-centres s on the segment's control points; sets
// the frame's local [smin, smax]. Written into l (prepare's own, so that it is not copied there).
inline void to_local(const Segment& seg, const Ray& ray, RayFrame& f, LocalSegment& l) {
    // Turn the frame about the ray so that e1 follows the segment's chord as seen along the ray:
    // then y is the distance across the hair, whose control values span only the bend, so the
    // clipping band on y rejects a near miss at once and the band on x cuts u down to where the
    // hair passes the ray. (Any e1 perpendicular to e3 is valid; this one makes the bounds tight.)
    const Vec3 chord = seg.p[3] - seg.p[0];
    // One Gram-Schmidt pass leaves a part along e3 of a few ulps of |chord|, a large fraction of
    // `across` where the chord is nearly along the ray; e1 must be orthogonal to e3 to far better
    // than that, since x = e1 . (P - o) takes that fraction of the distance along the ray (1e-10
    // of 3200 units is 3e-7, a third of a 1e-3 radius). A second pass, where |across| is below
    // kFrameSecondPass of |chord|, leaves a few ulps of |across| itself.
    Vec3 across = chord - dot(chord, f.e3) * f.e3;
    if (dot(across, across) < knobs::kFrameSecondPass * knobs::kFrameSecondPass * dot(chord, chord))
        across = across - dot(across, f.e3) * f.e3;
    const double al = length(across);
    if (al > 1e-9 * length(chord)) {  // not seen end-on (nor a single point)
        f.e1 = across / al;
        f.e2 = cross(f.e3, f.e1);
    }
    l = LocalSegment{};
    double zsum = 0.0;
    for (int i = 0; i < 4; ++i) {
        const Vec3 q = seg.p[i] - f.o;
        l.x.c[i] = dot(f.e1, q);
        l.y.c[i] = dot(f.e2, q);
        l.z.c[i] = dot(f.e3, q);
        l.r.c[i] = seg.r[i];
        zsum += l.z.c[i];
    }
    f.s0 = 0.25 * zsum;
    for (double& z : l.z.c) z -= f.s0;
    l.rmax = seg.max_radius();
    l.world = &seg;
    l.ray = &ray;
    f.smin = ray.tmin * f.dlen - f.s0;
    f.smax = ray.tmax * f.dlen - f.s0;  // +inf stays +inf
}
inline LocalSegment to_local(const Segment& seg, const Ray& ray, RayFrame& f) {
    LocalSegment l;
    to_local(seg, ray, f, l);
    return l;
}
LocalSegment to_local(Segment&&, const Ray&, RayFrame&) = delete;  // as prepare: no temporaries
LocalSegment to_local(const Segment&, Ray&&, RayFrame&) = delete;
LocalSegment to_local(Segment&&, Ray&&, RayFrame&) = delete;
void to_local(Segment&&, const Ray&, RayFrame&, LocalSegment&) = delete;
void to_local(const Segment&, Ray&&, RayFrame&, LocalSegment&) = delete;
void to_local(Segment&&, Ray&&, RayFrame&, LocalSegment&) = delete;

// DBL_EPSILON times the largest |P_i - o| component: the scale of what the frame's x, y, z lose to
// rounding (to_local subtracts the origin and takes dot products). Only the rare witness paths
// need it (kWitnessRadiusUlps), so it is computed there, not kept.
inline double coordinate_rounding(const Segment& seg, const Ray& ray) {
    double m = 0.0;
    for (const Vec3& p : seg.p) {
        const Vec3 q = p - ray.o;
        m = std::max(m, std::max(std::fabs(q.x), std::max(std::fabs(q.y), std::fabs(q.z))));
    }
    return DBL_EPSILON * m;
}

// The narrowest band the cheap rejections (hull_misses, candidate_ranges) use about the ray: the
// frame's x and y carry a few coordinate_rounding of error (kWitnessRadiusUlps), so a band of a
// radius below that could cut away the balls that the line passes through (a ray through the
// centre curve at u = 1e-5 of a tip with r = 0.086 u^3, r = 9e-17 there: the range was dropped).
inline double band_floor(const LocalSegment& l) { return knobs::kWitnessRadiusUlps * l.rounding; }

// Conservative rejection by the control points' hull grown by the largest radius: every point of
// either solid lies within r(u) <= rmax of the hull of the control points. Sets l.rounding from the
// same hull (to_local's segment, before any restriction).
inline bool hull_misses(LocalSegment& l, const RayFrame& f) {
    const double x0 = l.x.min_coeff(), x1 = l.x.max_coeff(), y0 = l.y.min_coeff(), y1 = l.y.max_coeff();
    const double z0 = l.z.min_coeff(), z1 = l.z.max_coeff();
    const double m = std::max(std::max(std::max(-x0, x1), std::max(-y0, y1)), std::max(std::fabs(z0 + f.s0), std::fabs(z1 + f.s0)));
    l.rounding = 1.7320508075688774 * DBL_EPSILON * m;
    const double rm = l.rmax >= 0.0 ? std::max(l.rmax, band_floor(l)) : l.rmax;
    if (x0 > rm || x1 < -rm) return true;
    if (y0 > rm || y1 < -rm) return true;
    // Negated so that a NaN range rejects.
    if (!(z1 + rm >= f.smin) || !(z0 - rm <= f.smax)) return true;
    return false;
}


// A part [a, b] of the segment's u-range with the cubics re-expressed on it (local t in [0, 1],
// u = a + (b - a) t).
struct SubRange {
    LocalSegment l;
    double a = 0.0, b = 1.0;
    double u_of(double t) const { return t >= 1.0 ? b : a + (b - a) * t; }
};

inline LocalSegment restrict(const LocalSegment& l, double t0, double t1) {
    LocalSegment o;
    o.x = l.x.restrict(t0, t1);
    o.y = l.y.restrict(t0, t1);
    o.z = l.z.restrict(t0, t1);
    o.r = l.r.restrict(t0, t1);
    o.rmax = o.r.max_coeff();
    o.rounding = l.rounding;
    o.world = l.world;
    o.ray = l.ray;
    return o;
}

namespace detail {

// The smallest u in [0, 1] with X(u) >= level for an increasing cubic X whose derivative's
// coefficients are at least xp_min > 0, moved down past the root's rounding so that X < level
// below it for certain (X and level as given; level strictly between X(0) and X(1)).
// X - level and its derivative at v by de Casteljau (no division): the last level's two points
// give the value and, times 3, the slope.
inline std::pair<double, double> crossing_value(const Bernstein<3>& X, double level, double v) {
    const double a0 = X.c[0] - level, a1 = X.c[1] - level, a2 = X.c[2] - level, a3 = X.c[3] - level;
    const double b0 = a0 + v * (a1 - a0), b1 = a1 + v * (a2 - a1), b2 = a2 + v * (a3 - a2);
    const double c0 = b0 + v * (b1 - b0), c1 = b1 + v * (b2 - b1);
    return {c0 + v * (c1 - c0), 3.0 * (c1 - c0)};
}
inline BracketedNewton crossing_start(const Bernstein<3>& X, double level) {
    return BracketedNewton(0.0, 1.0, -1, (level - X.c[0]) / (X.c[3] - X.c[0]));
}
// X(v) - level is evaluated with an error below 16 ulps of the largest of |X| and |level| (the
// subtraction and three rounds of interpolation, each a few roundings); X' >= xp_min turns the
// value's distance to the level, plus that error, into a distance in u.
inline double crossing_below(const Bernstein<3>& X, double level, double xp_min, double u) {
    const double err = 16.0 * DBL_EPSILON * (X.max_abs_coeff() + std::fabs(level));
    return u - (std::fabs(crossing_value(X, level, u).first) + err) / xp_min;
}
inline double monotone_crossing(const Bernstein<3>& X, double level, double xp_min) {
    const double u = refine_bracketed([&](double v) { return crossing_value(X, level, v); }, 0.0, 1.0, -1,
                                      crossing_start(X, level).x, knobs::kMonotoneCrossingTolerance);
    return crossing_below(X, level, xp_min, u);
}
// Two such crossings at once (monotone_range's two ends): the same answers as two calls of
// monotone_crossing, their Newton steps taken in one loop so that the two chains overlap.
inline std::pair<double, double> monotone_crossings(const Bernstein<3>& X, const Bernstein<3>& Y, double level, double xp_min) {
    const double tol = knobs::kMonotoneCrossingTolerance;
    const auto [ua, ub] = refine_bracketed_pair([&](double v) { return crossing_value(X, level, v); }, crossing_start(X, level), tol,
                                                [&](double v) { return crossing_value(Y, level, v); }, crossing_start(Y, level), tol);
    return {crossing_below(X, level, xp_min, ua), crossing_below(Y, level, xp_min, ub)};
}

}  // namespace detail

// What monotone_range made of a range.
enum class MonotoneClip : std::uint8_t {
    not_monotone,  // x is not strictly monotone on it (or the result is too narrow): clip instead
    empty,         // no ball or disc there meets the ray
    done,          // cut to where |x| <= max r, and max r did not shrink much: hand it to a solver
    shrunk,        // cut, but max r shrank by more than kRangeClipProgress: cut again with it
};

// The usual case of candidate_ranges in one step: where x (the offset along the segment's chord as
// seen along the ray) is strictly monotone on the range sr, {|x| <= max r} is one interval of it,
// found by Newton on x = -+(1 + kMonotoneBandMargin) max r (moved outward past rounding) instead of
// by clipping passes. Cuts sr to it in place unless the bands on y or z reject it. Where the
// radius shrinks along the range (a tip), the cut range's max r is smaller: `shrunk` asks for
// another cut with it, as the clipping passes would make.
// floor: band_floor of the whole segment, the least radius a band is given (0: none).
inline MonotoneClip monotone_range(SubRange& sr, const RayFrame& f, double floor = 0.0) {
    const Bernstein<2> xp = sr.l.x.derivative();
    const double xmin = xp.min_coeff(), xmax = xp.max_coeff();
    const double sign = xmin > 0.0 ? 1.0 : (xmax < 0.0 ? -1.0 : 0.0);  // NaN: 0, the passes reject it
    const double r_max = sr.l.r.max_coeff();
    if (sign == 0.0 || !(r_max > 0.0)) return MonotoneClip::not_monotone;
    const double rm = std::max(r_max, floor);
    Bernstein<3> X = sr.l.x;
    if (sign < 0.0)
        for (double& c : X.c) c = -c;
    const double xp_min = sign > 0.0 ? xmin : -xmax;
    const double band = (1.0 + knobs::kMonotoneBandMargin) * rm;
    if (X.c[0] > band || X.c[3] < -band) return MonotoneClip::empty;  // |x| > max r throughout
    double t0 = 0.0, t1 = 1.0;
    // The band's far end by the mirror image: the largest t with X(t) <= band.
    auto mirror = [&] {
        Bernstein<3> M;
        for (int i = 0; i < 4; ++i) M.c[i] = -X.c[3 - i];
        return M;
    };
    if (X.c[0] < -band && X.c[3] > band) {
        const auto [c0, c1] = detail::monotone_crossings(X, mirror(), -band, xp_min);
        t0 = std::max(0.0, c0);
        t1 = std::min(1.0, 1.0 - c1);
    } else if (X.c[0] < -band) {
        t0 = std::max(0.0, detail::monotone_crossing(X, -band, xp_min));
    } else if (X.c[3] > band) {
        t1 = std::min(1.0, 1.0 - detail::monotone_crossing(mirror(), -band, xp_min));
    }
    const double w = sr.b - sr.a;
    const double a = sr.a + w * t0, b = t1 >= 1.0 ? sr.b : sr.a + w * t1;
    if (!(b - a >= knobs::kMinRangeWidth)) return MonotoneClip::not_monotone;
    // The bands on y and z from y, z and r restricted alone first (most near misses end here).
    const Bernstein<3> y = sr.l.y.restrict(t0, t1), rad = sr.l.r.restrict(t0, t1);
    const double rad_max = rad.max_coeff(), rr = std::max(rad_max, floor);
    // Negated: NaN coefficients reject.
    if (!(y.min_coeff() <= rr && y.max_coeff() >= -rr)) return MonotoneClip::empty;
    const Bernstein<3> z = sr.l.z.restrict(t0, t1);
    if (!(z.max_coeff() + rr >= f.smin && z.min_coeff() - rr <= f.smax)) return MonotoneClip::empty;
    sr.l.x = sr.l.x.restrict(t0, t1);
    sr.l.y = y;
    sr.l.z = z;
    sr.l.r = rad;
    sr.l.rmax = rad_max;
    sr.a = a;
    sr.b = b;
    return rr < (1.0 - knobs::kRangeClipProgress) * rm ? MonotoneClip::shrunk : MonotoneClip::done;
}

// The parts of [0, 1] where the ray can come within r(u) of p(u) for s in [smin, smax]: u-ranges
// outside which |x|, |y| > max r or z is farther than max r from the range are cut away, by
// monotone_range's cut where x is monotone and else by Bezier clipping on the cubics; both are
// cheap and conservative (a solid point needs
// |x(u)|, |y(u)| <= r(u) and z(u) within r(u) of the ray point). Both solids lie in the balls.
template <int Cap>
void candidate_ranges(const LocalSegment& whole, const RayFrame& f, SmallVec<SubRange, Cap>& out) {
    struct Item {
        SubRange r;
        int depth;
    };
    Item stack[knobs::kMaxRangeSplits + 2];
    int top = 0;
    stack[top++] = {{whole, 0.0, 1.0}, 0};
    const double floor = band_floor(whole);
    while (top > 0) {
        // Worked on where it lies (a SubRange is ~180 bytes); popped when done with.
        Item& it = stack[top - 1];
        SubRange& r = it.r;
        bool empty = false, stalled_at_once = false;
        for (int pass = 0; pass < knobs::kMaxClipPasses; ++pass) {
            const MonotoneClip m = monotone_range(r, f, floor);
            if (m == MonotoneClip::empty) {
                empty = true;
                break;
            }
            if (m == MonotoneClip::done) break;
            if (m == MonotoneClip::shrunk) continue;
            const double r_max = r.l.r.max_coeff();
            if (!(r_max >= 0.0)) {  // r < 0 throughout: no solid here (invalid input lands here too)
                empty = true;
                break;
            }
            const double rm = std::max(r_max, floor);
            auto [t0, t1] = band_range(r.l.x, -rm, rm);
            const auto [y0, y1] = band_range(r.l.y, -rm, rm);
            const auto [z0, z1] = band_range(r.l.z, f.smin - rm, f.smax + rm);
            t0 = std::max(t0, std::max(y0, z0));
            t1 = std::min(t1, std::min(y1, z1));
            if (!(t1 >= t0)) {  // negated: NaN coefficients count as empty too
                empty = true;
                break;
            }
            t0 = std::max(t0, 0.0);
            t1 = std::min(t1, 1.0);
            if (t1 - t0 > 1.0 - knobs::kRangeClipProgress) {
                // No progress. If none was made at all and the hull pokes out of the bands, the ray
                // may pass the curve at two places (the clip keeps everything between them):
                // splitting separates them. Otherwise the range is as tight as clipping gets.
                stalled_at_once = pass == 0 && !(r.l.x.min_coeff() >= -rm && r.l.x.max_coeff() <= rm &&
                                                 r.l.y.min_coeff() >= -rm && r.l.y.max_coeff() <= rm);
                break;
            }
            const double a = r.a, w = r.b - r.a;
            r.l = restrict(r.l, t0, t1);
            r.b = t1 >= 1.0 ? r.b : a + w * t1;
            r.a = a + w * t0;
            if (!(r.b > r.a)) break;
        }
        if (empty) {
            --top;
            continue;
        }
        if (r.b - r.a < knobs::kMinRangeWidth) {
            // A range clipped to (almost) a point keeps a little width around it: restricted to a
            // point the cubics lose their derivatives, which the solvers need (the disc of u is
            // oriented by p'(u)). Growing a range is always safe.
            const double c = 0.5 * (r.a + r.b);
            const double a = std::max(0.0, c - 0.5 * knobs::kMinRangeWidth), b = std::min(1.0, c + 0.5 * knobs::kMinRangeWidth);
            r = {restrict(whole, a, b), a, b};
        }
        // (top - 1: the stack once this item is popped.)
        if (stalled_at_once && it.depth < knobs::kMaxRangeSplits && top - 1 + 2 <= knobs::kMaxRangeSplits + 2 && !out.full()) {
            const double mid = 0.5 * (r.a + r.b);
            Item L{{restrict(r.l, 0.0, 0.5), r.a, mid}, it.depth + 1};
            Item R{{restrict(r.l, 0.5, 1.0), mid, r.b}, it.depth + 1};
            stack[top - 1] = R;  // in this item's place
            stack[top++] = L;
            continue;
        }
        if (out.full()) {
            // Cannot happen with Cap >= 2^kMaxRangeSplits; kept so that no range is ever dropped.
            SubRange& last = out.back();
            last.l = restrict(whole, last.a, r.b);
            last.b = r.b;
            --top;
            continue;
        }
        out.push_back(r);
        --top;
    }
}

// The u-ranges a solver works on (candidate_ranges): at most one per leaf of the splits.
using Ranges = SmallVec<SubRange, (1 << knobs::kMaxRangeSplits)>;

// Where a caller needs no crossing after ray t t_limit (a first hit that has found one there):
// whether candidate range r lies wholly after it. Every point of either solid over r lies within
// r(u) <= max r of p(u), so at local s >= min z - max r; the solvers' s carry a few roundings of
// the frame's magnitudes, which the slack (64 ulps of them) covers. t_limit = inf (or NaN) keeps
// every range.
inline bool range_after(const SubRange& r, const RayFrame& f, double t_limit) {
    if (!(t_limit < kInfinity)) return false;  // no limit (all crossings, merges): nothing to test
    const double s_lim = t_limit * f.dlen - f.s0;
    const double zmin = r.l.z.min_coeff(), rmax = r.l.r.max_coeff();
    const double slack = 64.0 * DBL_EPSILON * (std::fabs(t_limit * f.dlen) + std::fabs(f.s0) + r.l.z.max_abs_coeff() + std::fabs(rmax));
    return zmin - rmax > s_lim + slack;  // false for NaN and for t_limit = inf
}

// One ray-segment pair made ready for a solver: the frame, the segment in it, the quick hull test.
struct Prepared {
    RayFrame f;
    LocalSegment l;
    bool missed;
};
// frame: make_frame(ray), which a caller solving many segments for one ray (a scene) makes once;
// the answers are the same bit for bit.
inline Prepared prepare(const Segment& seg, const Ray& ray, const RayFrame& frame) {
    Prepared p;
    p.f = frame;
    to_local(seg, ray, p.f, p.l);
    p.missed = hull_misses(p.l, p.f);
    return p;
}
inline Prepared prepare(const Segment& seg, const Ray& ray) { return prepare(seg, ray, make_frame(ray)); }
// The local segment keeps pointers to seg and ray (LocalSegment::world, ray): from temporaries
// they would dangle, so those calls do not compile.
Prepared prepare(Segment&&, const Ray&, const RayFrame&) = delete;
Prepared prepare(const Segment&, Ray&&, const RayFrame&) = delete;
Prepared prepare(Segment&&, Ray&&, const RayFrame&) = delete;
Prepared prepare(Segment&&, const Ray&) = delete;
Prepared prepare(const Segment&, Ray&&) = delete;
Prepared prepare(Segment&&, Ray&&) = delete;

// The u in [ua, ub] where the world segment's margin (exact::ball_margin or disc_margin) is
// largest, if the ray's line meets the ball or disc there (double-double); NaN otherwise.
// A range nearer u = 1 is searched on the reversed segment (P3 .. P0, u' = 1 - u): doubles are
// spaced 1.1e-16 just below 1 but densely above 0, and next to a zero-radius tip at P3 the balls
// or discs that meet the line may all lie within 1e-16 of it in u (a cone's apex passed at 1e-16).
// The witness is proven at the u' evaluated; the u returned (1 - u', rounded) only places it.
template <class Margin>
double world_witness(const Segment& seg, const Ray& ray, double ua, double ub, Margin&& margin) {
    if (ua + ub > 1.0) {
        const Segment rev = seg.reversed();
        const double v = exact::witness_in([&](double w) { return margin(rev, w, ray); }, 1.0 - ub, 1.0 - ua);
        return exact::dd_nonnegative(margin(rev, v, ray)) ? 1.0 - v : std::numeric_limits<double>::quiet_NaN();
    }
    const double u = exact::witness_in([&](double v) { return margin(seg, v, ray); }, ua, ub);
    return exact::dd_nonnegative(margin(seg, u, ray)) ? u : std::numeric_limits<double>::quiet_NaN();
}

// The certificate of a crossing next to a zero-radius tip that no point witness can give. A ray
// passing ~1e-16 from a tip where r ~ u^2 (r0 = r1 = 0) may still cross the centre curve at some
// u0 ~ 1e-17, inside balls and discs of radius ~1e-34: the u's whose ball meets the line span
// ~1e-34, thirty times less than the doubles' spacing there, so no double u is a witness, and the
// frame's roundings (~1e-16) hide it altogether. Instead: W(u) = (p(u) - o) x d, whose length is
// |d| times the line's distance from p(u), is taken in the power basis about the tip, W = A0 +
// u B1 + u^2 B2 + u^3 B3, with A0 = (P0 - o) x d from its exact sum (offset_cross) and the rest in
// double-double: at u ~ 1e-17 that resolves W to ~1e-48. Two doubles u_a < u_b a few ulps either
// side of the linear part's closest approach bracket it if the origin of W-space projects inside
// the chord W_a W_b; the curve stays within (u_b - u_a)^2 / 8 max|W''| of that chord, so some u in
// [u_a, u_b] has |W(u)| <= dist(0, chord) + that, and if this is below r's least value on the
// bracket times |d| the line meets ball u (round), or, allowing for the angle phi between the line
// and the tangent, disc u (its plane is crossed within dist (1 + 1 / |cos phi|) of p(u)). Every
// bound is rounded outward with room (2^-96 of each term's size for the double-double errors,
// 2^-40 relative on the comparisons). Where the ball (disc) of the closest approach is too small for
// that, the u where r most exceeds the line's distance is tried as a point witness (|W(u)| itself
// bounds the distance there). seg has its tip at P0 (r0 = 0; the caller reverses a segment
// whose tip is P3). Returns the crossing's u (to a few ulps) where it is proven, NaN where it is not
// or cannot be decided: no crossing in reach, a tangent that vanishes at the tip (B1 = 0), values
// near underflow.
inline double tip_crossing(const Segment& seg, const Ray& ray, bool discs) {
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    using exact::DD;
    using exact::dd;
    auto norm = [](const DD* x) { return std::sqrt(x[0].hi * x[0].hi + x[1].hi * x[1].hi + x[2].hi * x[2].hi); };
    const std::array<DD, 3> A0 = exact::offset_cross(seg.p[0], ray);
    const double dlen = length(ray.d), a0 = norm(A0.data());
    // Negated: NaN does not pass.
    if (!(a0 <= knobs::kTipCrossingGate * coordinate_rounding(seg, ray) * dlen)) return kNone;
    // Power-basis coefficients of p(u) - P0 (c1 = 3 (P1 - P0), c2 = 3 (P2 - 2 P1 + P0), c3 = P3 -
    // 3 P2 + 3 P1 - P0) and of r(u) (r0 = 0), in double-double, and B_k = c_k x d.
    DD c[4][3], rho[4];
    for (int k = 0; k < 3; ++k) {
        const DD q0 = dd(seg.p[0][k]), q1 = dd(seg.p[1][k]), q2 = dd(seg.p[2][k]), q3 = dd(seg.p[3][k]);
        c[1][k] = dd(3.0) * (q1 - q0);
        c[2][k] = dd(3.0) * (q2 - dd(2.0) * q1 + q0);
        c[3][k] = q3 - dd(3.0) * q2 + dd(3.0) * q1 - q0;
    }
    {
        const DD s0 = dd(seg.r[0]), s1 = dd(seg.r[1]), s2 = dd(seg.r[2]), s3 = dd(seg.r[3]);
        rho[1] = dd(3.0) * (s1 - s0);
        rho[2] = dd(3.0) * (s2 - dd(2.0) * s1 + s0);
        rho[3] = s3 - dd(3.0) * s2 + dd(3.0) * s1 - s0;
    }
    const DD dv[3] = {dd(ray.d.x), dd(ray.d.y), dd(ray.d.z)};
    DD B[4][3];
    double cn[4] = {0.0, 0.0, 0.0, 0.0};  // |c_k|
    for (int j = 1; j <= 3; ++j) {
        for (int k = 0; k < 3; ++k) {
            const int a = (k + 1) % 3, b = (k + 2) % 3;
            B[j][k] = c[j][a] * dv[b] - c[j][b] * dv[a];
        }
        cn[j] = norm(c[j]);
    }
    const double b1 = norm(B[1]);
    const double a0b1 = A0[0].hi * B[1][0].hi + A0[1].hi * B[1][1].hi + A0[2].hi * B[1][2].hi;  // A0 . B1, of the linear parts
    auto W = [&](double u, DD* out) {
        const DD uu = dd(u), u2 = uu * uu, u3 = u2 * uu;
        for (int k = 0; k < 3; ++k) out[k] = A0[k] + uu * B[1][k] + u2 * B[2][k] + u3 * B[3][k];
    };
    auto r_at = [&](double u) {
        const DD uu = dd(u);
        return uu * rho[1] + uu * uu * rho[2] + uu * uu * uu * rho[3];
    };
    auto ddot = [](const DD* x, const DD* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
    auto r_prime = [&](double u) {
        const DD uu = dd(u);
        return rho[1] + dd(2.0) * uu * rho[2] + dd(3.0) * uu * uu * rho[3];
    };
    // Where to try the certificate (certify_at, below). First the closest approach of the curve to
    // the line: W's linear part's, then Newton steps on W . W' = 0 for the rest. Failing that, the
    // u where r most exceeds the distance as the certificate weighs it (k = 1 round, k ~ 1 +
    // 1 / |cos phi| discs): the root of W . W' - kappa^2 |d|^2 r r' (kappa = 1 / k), from the
    // linear parts' -(A0 . B1) / (|B1|^2 - kappa^2 |d|^2 rho1^2), then Newton steps. Where r grows
    // nearly as fast as the distance from the line (a ray nearly along the tip's cone) that point
    // lies well past the closest approach, where the ball is widest for its distance: a ray 4.5e-10
    // from a tip with r = 0.70 u and |p'| = 3.08 misses the ball of the closest approach (distance
    // 0.2246 of the offset, r 0.2226) and crosses those at 1.055 times its u. Each candidate is only
    // a place to try: the certificate proves or declines on its own.
    auto closest_approach = [&](double kappa2) {
        const double dl2 = kappa2 * dlen * dlen;
        double u = -a0b1 / (b1 * b1 - dl2 * rho[1].hi * rho[1].hi);
        for (int it = 0; it < 3 && u > 0.0 && u <= knobs::kTipCrossingReach; ++it) {
            DD w[3], wp[3];
            W(u, w);
            const DD uu = dd(u);
            for (int k = 0; k < 3; ++k) wp[k] = B[1][k] + dd(2.0) * uu * B[2][k] + dd(3.0) * uu * uu * B[3][k];
            DD f = ddot(w, wp), fp = ddot(wp, wp);
            if (kappa2 > 0.0) {
                const DD ru = r_at(u), rp = r_prime(u), rpp = dd(2.0) * rho[2] + dd(6.0) * uu * rho[3];
                f = f - dd(dl2) * ru * rp;
                fp = fp - dd(dl2) * (rp * rp + ru * rpp);
            }
            u -= f.hi / fp.hi;
        }
        return u;
    };
    // point = false: the chord bracket about the closest approach below; true: u0 alone, a point
    // witness (|W(u0)| itself bounds the distance: away from the closest approach, where the
    // bracket would not hold the origin's projection).
    auto certify_at = [&](const double u0, const bool point) -> double {
        // Negated: NaN (B1 = 0) does not pass. Below 1e-140 the products below could underflow.
        if (!(u0 > 1e-140 && u0 <= knobs::kTipCrossingReach)) return kNone;
        const double h = point ? 0.0 : knobs::kTipCrossingBracketUlps * (std::nextafter(u0, 1.0) - u0);
        const double ua = u0 - h, ub = u0 + h;
        DD Wa[3], Wb[3], g[3];
        W(ua, Wa);
        W(ub, Wb);
        for (int k = 0; k < 3; ++k) g[k] = Wb[k] - Wa[k];
        const double na = norm(Wa), nb = norm(Wb), ng = norm(g);
        const double w = ub - ua;
        // r's least value on the bracket: the smaller end less the same chord bound for r, and its
        // double-double error.
        const double rn2 = std::fabs(rho[2].hi), rn3 = std::fabs(rho[3].hi);
        const double r_min = std::min(r_at(ua).hi, r_at(ub).hi) - w * w / 8.0 * (2.0 * rn2 + 6.0 * ub * rn3) -
                             0x1p-96 * (ub * std::fabs(rho[1].hi) + ub * ub * rn2 + ub * ub * ub * rn3);
        if (!(r_min > 0.0)) return kNone;
        // The line through the curve itself: where two components of W vanish identically (each of
        // their terms an exact 0: the curve and the line in one coordinate plane, a tip on an axis)
        // and the third changes sign over the bracket beyond its own error, W is exactly 0 at some u
        // of the bracket, whose ball and disc (of radius >= r_min > 0) hold that point of the line.
        // (A tip with r ~ (1 - u)^3, the ray 3.3e-16 from it in the curve's plane: it crosses the
        // curve inside a ball of radius 3e-49, far below what the chord bound resolves, ~1e-44.)
        // W_k is identically 0 where A0_k (an exact sum) is 0 and each product in B_jk = c_j[a] d[b] -
        // c_j[b] d[a] has a 0 factor: d's component, or c_j's, which is exactly 0 for every j where
        // all four control points share that coordinate (read from the input, not from c_j's rounding).
        if (!point) {
            bool flat[3];
            for (int k = 0; k < 3; ++k)
                flat[k] = seg.p[0][k] == seg.p[1][k] && seg.p[0][k] == seg.p[2][k] && seg.p[0][k] == seg.p[3][k];
            int zero_axes = 0, axis = -1;
            double e_axis = 0.0;
            for (int k = 0; k < 3; ++k) {
                const int a = (k + 1) % 3, b = (k + 2) % 3;
                double m = std::fabs(A0[k].hi);
                const bool zero = A0[k].hi == 0.0 && A0[k].lo == 0.0 && (flat[a] || dv[b].hi == 0.0) && (flat[b] || dv[a].hi == 0.0);
                for (int j = 1; j <= 3; ++j) {
                    const double term = std::fabs(c[j][a].hi) * std::fabs(dv[b].hi) + std::fabs(c[j][b].hi) * std::fabs(dv[a].hi);
                    m += (j == 1 ? ub : (j == 2 ? ub * ub : ub * ub * ub)) * term;
                }
                if (zero) {
                    ++zero_axes;
                } else {
                    axis = k;
                    e_axis = 0x1p-96 * m;
                }
            }
            if (zero_axes == 2 && ((Wa[axis].hi < -e_axis && Wb[axis].hi > e_axis) || (Wa[axis].hi > e_axis && Wb[axis].hi < -e_axis)))
                return u0;
        }
        // What W carries in error at u <= ub: 2^-96 of each term's size (A0 from its exact sum, the
        // other terms through a few double-double products, whose errors scale with |c_k| |d| even
        // where c_k x d cancels).
        const double errW = 0x1p-96 * (a0 + (ub * cn[1] + ub * ub * cn[2] + ub * ub * ub * cn[3]) * dlen);
        double reach_W;  // some u in [ua, ub] has |W(u)| <= reach_W
        if (point) {
            // |W(u0)| from its double-double value: the norm of the high parts, within a few ulps.
            if (!(na > 1e-140)) return kNone;
            reach_W = na * (1.0 + 0x1p-40) + errW;
        } else {
            if (!(ng > 8.0 * errW && na > 1e-140 && nb > 1e-140)) return kNone;
            // The origin's projection on the chord lies between W_a and W_b.
            const double ea = 4.0 * errW * ng + 0x1p-96 * (na + nb) * ng;
            if (!(ddot(Wa, g).hi < -ea && ddot(Wb, g).hi > ea)) return kNone;
            // Its distance from the chord, |W_a x W_b| / |g|, rounded up, and the chord's distance from
            // the curve, (u_b - u_a)^2 / 8 max|W''| with |W''| <= |p''| |d| <= (2 |c2| + 6 u |c3|) |d|.
            DD X[3];
            for (int k = 0; k < 3; ++k) {
                const int a = (k + 1) % 3, b = (k + 2) % 3;
                X[k] = Wa[a] * Wb[b] - Wa[b] * Wb[a];
            }
            const double beta = (norm(X) + errW * (na + nb) + 0x1p-96 * na * nb) / (ng - 2.0 * errW) * (1.0 + 0x1p-40);
            const double chord = w * w / 8.0 * (2.0 * cn[2] + 6.0 * ub * cn[3]) * dlen * (1.0 + 0x1p-40);
            reach_W = beta + chord + errW;
        }
        double dist = reach_W / dlen;  // how far from the line the curve's point passes, at most
        if (discs) {
            // |cos phi| = |d . T| / (|d| |T|) at u0, T = p'(u0); over the bracket T moves by at most
            // w |p''|, which the lower bound allows for.
            const Vec3 T = seg.tangent(u0);
            const double tn = length(T);
            const double cos_lo = std::fabs(dot(ray.d, T)) / (dlen * tn) * (1.0 - 0x1p-30) - w * (2.0 * cn[2] + 6.0 * cn[3]) / tn;
            if (!(cos_lo > 0x1p-20)) return kNone;
            dist *= 1.0 + 1.0 / cos_lo;
        }
        return dist * (1.0 + 0x1p-40) <= r_min * (1.0 - 0x1p-40) ? u0 : kNone;
    };
    const double at_closest = certify_at(closest_approach(0.0), false);
    if (at_closest == at_closest) return at_closest;
    // The widest point: only where r grows linearly from the tip (else there is no better point)
    // and, for discs, where the tip's tangent is not nearly normal to the line (certify_at's own
    // test, 2^-20, would fail).
    double k = 1.0;
    bool widest = rho[1].hi > 0.0;
    if (discs) {
        const Vec3 T = seg.tangent(0.0);
        const double c = std::fabs(dot(ray.d, T)) / (dlen * length(T));
        widest = widest && c > 0x1p-20;  // false for NaN
        k = 1.0 + 1.0 / c;
    }
    if (widest) {
        const double at_widest = certify_at(closest_approach(1.0 / (k * k)), true);
        if (at_widest == at_widest) return at_widest;
    }
    if (!discs) return kNone;
    // Discs, last: the bound dist (1 + 1 / |cos phi|) is loose for a line nearly in the discs'
    // planes (it assumes the worst side of the offset), where a disc may still hold a point of
    // the line (a tip passed at 5e-14, cos phi = 5.6e-4: every disc fails that bound and one holds a
    // chord 1.2e-14 long). Search the balls that meet the line by the linear parts, |A0 + u B1|^2 <
    // (rho1 u |d|)^2, for the disc of largest margin in double-double (world_witness).
    const double qa = b1 * b1 - rho[1].hi * rho[1].hi * dlen * dlen;
    const double discriminant = a0b1 * a0b1 - qa * a0 * a0;
    if (!(qa > 0.0 && discriminant > 0.0)) return kNone;  // negated: NaN too
    const double sq = std::sqrt(discriminant);
    double lo = (-a0b1 - sq) / qa, hi = (-a0b1 + sq) / qa;
    const double pad = knobs::kTipCrossingBallRangePad * (hi - lo);
    lo = std::max(lo - pad, 0.0);
    hi = std::min(hi + pad, knobs::kTipCrossingReach);
    if (!(hi > lo && lo > 1e-140)) return kNone;
    return world_witness(seg, ray, lo, hi, exact::disc_margin);
}

// Both solids touch the ray in a zero-radius end tip that lies exactly on its line (ball and disc
// of radius 0 are that point): appended as point intervals in the frame's local s, decided by the
// exact predicate, since in the frame the tip is only within rounding of the ray (and a ray that
// misses it by 1e-17 must not touch it). The solvers' own roots never report such a touch: a
// zero radius gives D <= 0 around it, with equality at most in the rounding. A ray that passes
// the tip within kTipCrossingGate roundings and crosses the centre curve next to it inside balls
// (discs: `discs`) far thinner than that (tip_crossing) gets a point interval at the crossing.
template <int Cap>
void append_tip_touches(const Segment& seg, const Ray& ray, const RayFrame& f, IntervalList<Cap>& out, bool discs) {
    for (const int k : {0, 3}) {
        if (seg.r[k] != 0.0) continue;
        double u = k == 0 ? 0.0 : 1.0;
        Vec3 at = seg.p[k];
        if (!exact::on_ray_line(seg.p[k], ray)) {
            const Segment tip_first = k == 0 ? seg : seg.reversed();  // the tip at P0
            const double v = tip_crossing(tip_first, ray, discs);
            if (!(v == v)) continue;  // NaN: not proven
            u = k == 0 ? v : 1.0 - v;
            at = tip_first.point(v);
        }
        const double s = dot(at - f.o, f.e3) - f.s0;
        out.push_back({{s, u, BoundaryKind::ball}, {s, u, BoundaryKind::ball}});
    }
}

// The Hit at an interval end b (b.s in ray t, as append_intervals gives it) on this segment, made
// by the solid's make_hit in the segment's own frame p (prepare(seg, ray)), which may serve
// several interval ends of one segment.
template <class MakeHit>
Hit hit_in_ray_t(const Prepared& p, Boundary b, bool entering, MakeHit&& make_hit) {
    const double t = b.s;
    b.s = t * p.f.dlen - p.f.s0;
    Hit h = make_hit(p.l, p.f, b, entering);
    h.t = t;  // exactly the t that was merged and compared
    return h;
}

// How far apart (in local s) two interval ends of one segment may lie and still be the same
// point computed twice (on both sides of a split of the u-range): a few dozen ulps of the frame's
// coordinates, which bound every s the solvers compute.
inline double seam_gap(const LocalSegment& l) {
    const double extent = std::max(std::fabs(l.z.min_coeff()), std::fabs(l.z.max_coeff())) + std::fabs(l.rmax);
    return knobs::kSeamUlps * std::numeric_limits<double>::epsilon() * extent;
}

// A guess at the u where the hair passes closest to the ray as seen along it: where x (the
// offset along the chord) crosses 0, then Newton steps on W = x x' + y y' = 0 (the projected
// distance is stationary there). Only a guess: the solvers use it to look for a witness of a
// hit (a point proven inside), never to prove a miss.
inline double closest_approach_guess(const LocalSegment& l) {
    const double x0 = l.x.c[0], x3 = l.x.c[3];
    double u = (x0 != x3) ? x0 / (x0 - x3) : 0.5;
    if (!(u >= 0.0 && u <= 1.0)) u = std::clamp(u, 0.0, 1.0);  // negated: NaN becomes 0
    const Bernstein<2> xp = l.x.derivative(), yp = l.y.derivative();
    const Bernstein<1> xpp = xp.derivative(), ypp = yp.derivative();
    for (int it = 0; it < knobs::kWitnessSteps; ++it) {
        const double x = l.x(u), y = l.y(u), dx = xp(u), dy = yp(u);
        const double w = x * dx + y * dy, dw = dx * dx + dy * dy + x * xpp(u) + y * ypp(u);
        const double un = u - w / dw;
        if (!(un >= 0.0 && un <= 1.0)) break;  // also NaN (dw = 0)
        u = un;
    }
    return u;
}

// The t in [a, b] (a sub-range's own parameter) where the hair passes nearest the ray as seen along
// it: Newton steps on W = x x' + y y' from the middle, kept in [a, b]. For witnesses inside a
// cluster of roots, where the polynomials' coefficients cannot tell the sign (see
// round::range_intervals): only a guess, its use is checked by a pointwise evaluation.
inline double closest_approach_in(const LocalSegment& l, double a, double b) {
    const Bernstein<2> xp = l.x.derivative(), yp = l.y.derivative();
    const Bernstein<1> xpp = xp.derivative(), ypp = yp.derivative();
    double u = 0.5 * (a + b);
    for (int it = 0; it < knobs::kClusterWitnessSteps; ++it) {
        const double x = l.x(u), y = l.y(u), dx = xp(u), dy = yp(u);
        const double w = x * dx + y * dy, dw = dx * dx + dy * dy + x * xpp(u) + y * ypp(u);
        const double un = std::clamp(u - w / dw, a, b);
        if (!(un == un) || un == u) break;  // NaN (dw = 0) or converged
        u = un;
    }
    return u;
}

// Where a cluster witness may be taken, in the sub-range's own t: `t` (the frame's closest
// approach) where r there is clear of the coordinates' rounding (or the world segment is unknown),
// and the frame decides as before; else the u in the cluster [lo, hi] where the world segment's
// ball or disc (margin: exact::ball_margin or disc_margin) comes nearest to holding a point of the
// line, in double-double, if it holds one there, and no witness (NaN) if not.
template <class Margin>
double cluster_witness(const SubRange& sr, double t, double lo, double hi, Margin&& margin) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return t;
    const Segment& seg = *l.world;
    const Ray& ray = *l.ray;
    if (l.r(t) > knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray)) return t;
    // A cluster that ends a few ulps short of u = 1 (where doubles are 1.1e-16 apart) reaches the
    // end: the balls that meet the line next to a zero-radius tip there may all lie in that last
    // gap, which only the reversed search (world_witness) can place points in.
    double ub = sr.u_of(hi);
    if (ub >= 1.0 - knobs::kTipGapUlps * std::numeric_limits<double>::epsilon()) ub = 1.0;
    const double u = world_witness(seg, ray, sr.u_of(lo), ub, margin);
    if (!(u == u)) return u;  // NaN: no witness
    const double w = sr.b - sr.a;
    return w > 0.0 ? std::clamp((u - sr.a) / w, lo, hi) : lo;
}

// Whether every ball of the range is thinner than the frame's error in x and y (a few
// coordinate_rounding, kWitnessRadiusUlps): there D's coefficients, whose noise floor follows
// their own small size, say nothing, and only the world segment can tell whether the line meets
// a ball (a range that the clipping cut down to beside a tip, not touching it: a ray through the
// centre curve at u = 1e-5 of a tip with r = 0.086 u^3, r = 9e-17 there, where the frame's D was
// negative throughout). False without the world segment.
inline bool below_rounding(const LocalSegment& l) {
    return l.world != nullptr && l.ray != nullptr && l.rmax >= 0.0 && l.rmax <= band_floor(l);
}

// Where the centre curve runs through the ray's line inside [ua, ub], both lying in one coordinate
// plane exactly: two components of (p(u) - o) x d vanish identically (each term has an exact 0
// factor: d's component, or p - o's where all four control points share the origin's coordinate),
// and the third, in double-double, changes sign between ua and ub clear of its rounding, so it is
// 0 at some u* between, where p(u*) lies on the line. Halving on that sign (kLineCrossingHalvings)
// narrows u* to two neighbouring doubles, and where r is positive at both (by more than r' can
// take off between them) ball u* and disc u* hold p(u*), their centre: returns their midpoint, NaN
// where this does not hold. It witnesses what no double u can: next to a tip with r = 0.25 u^3,
// the ray 1e-4 from it in the curve's plane crosses the centre curve at u* = 3.3e-5, r = 9e-15, and
// tilted 1e-9 rad from the discs' planes it meets disc u only for |u - u*| < 3e-24, 2e-4 ulps of u*.
inline double curve_through_line(const Segment& seg, const Ray& ray, double ua, double ub) {
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    if (!(ua < ub)) return kNone;
    bool flat[3];
    for (int k = 0; k < 3; ++k)
        flat[k] = seg.p[0][k] == ray.o[k] && seg.p[1][k] == ray.o[k] && seg.p[2][k] == ray.o[k] && seg.p[3][k] == ray.o[k];
    int zero_axes = 0, axis = -1;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        if ((flat[a] || ray.d[b] == 0.0) && (flat[b] || ray.d[a] == 0.0)) ++zero_axes;
        else axis = k;
    }
    if (zero_axes != 2) return kNone;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    double mag = std::fabs(ray.o[a]) + std::fabs(ray.o[b]);
    for (int i = 0; i < 4; ++i) mag += std::fabs(seg.p[i][a]) + std::fabs(seg.p[i][b]);
    const double err = 0x1p-96 * mag * (std::fabs(ray.d[a]) + std::fabs(ray.d[b]));
    const auto sign_at = [&](double u) {
        const exact::DDPoint e = exact::dd_eval(seg, u, ray);
        const exact::DD v = e.w[a] * exact::dd(ray.d[b]) - e.w[b] * exact::dd(ray.d[a]);
        const double x = v.hi + v.lo;
        return x > err ? 1 : (x < -err ? -1 : 0);  // NaN: 0
    };
    const int sa = sign_at(ua), sb = sign_at(ub);
    if (sa == 0 || sb == 0 || sa == sb) return kNone;
    double lo = ua, hi = ub;
    halve_on_sign(lo, hi, sa, knobs::kLineCrossingHalvings, sign_at);  // an undecided midpoint: u* in [lo, hi] still
    double slope = 0.0;  // |r'| <= 3 max |R_i+1 - R_i|
    for (int i = 0; i < 3; ++i) slope = std::max(slope, 3.0 * std::fabs(seg.r[i + 1] - seg.r[i]));
    const double r_least = std::min(seg.radius(lo), seg.radius(hi)) - slope * (hi - lo);
    return r_least > 0.0 ? 0.5 * (lo + hi) : kNone;  // false for NaN
}

// The touch below the frame's rounding next to a zero-radius tip: a range that reaches an end of
// the segment with radius 0, where every ball misses the line by D's coefficients (dmax, their
// largest, is < 0) but by less than the frame's error in D (x and y are off by a few
// coordinate_rounding, see kWitnessRadiusUlps), may still hold a point of the line in the balls
// or discs thinner than that rounding next to the tip. Returns the range's t where the world
// segment's margin (exact::ball_margin or disc_margin) is largest, in double-double, if the line
// meets the ball or disc there; NaN otherwise (and wherever the frame's answer stands).
template <class Margin>
double tip_witness(const SubRange& sr, double dmax, Margin&& margin) {
    const LocalSegment& l = sr.l;
    if (l.world == nullptr || l.ray == nullptr) return std::numeric_limits<double>::quiet_NaN();
    const Segment& seg = *l.world;
    const Ray& ray = *l.ray;
    const bool tip = (sr.a == 0.0 && seg.r[0] == 0.0) || (sr.b == 1.0 && seg.r[3] == 0.0) || below_rounding(l);
    if (!tip) return std::numeric_limits<double>::quiet_NaN();
    const double reach = std::max(l.x.max_abs_coeff(), l.y.max_abs_coeff()) + std::max(l.rmax, 0.0);
    const double err = 2.0 * knobs::kWitnessRadiusUlps * coordinate_rounding(seg, ray) * reach;
    if (!(dmax >= -err)) return std::numeric_limits<double>::quiet_NaN();  // negated: NaN too
    double u = world_witness(seg, ray, sr.a, sr.b, margin);
    if (!(u == u)) u = curve_through_line(seg, ray, sr.a, sr.b);  // no double u holds a point of the line
    if (!(u == u)) return u;  // NaN: no witness
    const double w = sr.b - sr.a;
    return w > 0.0 ? std::clamp((u - sr.a) / w, 0.0, 1.0) : 0.0;
}

// The solvers' answer for a range where every ball (or disc) misses the line by D's coefficients
// (dmax, their largest, < 0) or is thinner than the rounding (thin: below_rounding, where dmax says
// nothing and 0 stands for it): the tip witness's point as a one-point interval of boundary kind
// `kind`, if there is one.
template <int Cap, class Margin>
void append_tip_point(const SubRange& sr, double dmax, bool thin, Margin&& margin, BoundaryKind kind, IntervalList<Cap>& out) {
    const double t = tip_witness(sr, thin ? 0.0 : dmax, margin);
    if (!(t == t)) return;  // NaN: no witness
    const Boundary b{sr.l.z(t), sr.u_of(t), kind};
    out.push_back({b, b});
}

// Calls witness(t, lo, hi) for every cluster [lo, hi] of roots that none of the spans covers, t
// the closest approach inside it (the solvers' witnesses where coefficients cannot tell the sign;
// see round.hpp).
template <int RootCap, int SpanCap, class Witness>
void at_uncovered_clusters(const LocalSegment& l, const RootList<RootCap>& roots, const SmallVec<Span, SpanCap>& spans,
                           Witness&& witness) {
    for (const RootSpan& r : roots) {
        if (!r.cluster) continue;
        bool covered = false;
        for (const Span& k : spans) covered = covered || (k.lo <= r.hi && k.hi >= r.lo);
        if (!covered) witness(closest_approach_in(l, r.lo, r.hi), r.lo, r.hi);
    }
}

// A usable unit tangent at u: p'(u), or where it vanishes (a cusp, or P0 == P1 at an end) p''(u),
// or as a last resort the chord; (0, 0, 0) only for a segment that is a single point.
inline Vec3 unit_tangent(const LocalSegment& l, double u) {
    Vec3 t = l.tangent(u);
    double n = length(t);
    if (!(n > 0.0)) {
        const Bernstein<1> xx = l.x.derivative().derivative(), yy = l.y.derivative().derivative(),
                           zz = l.z.derivative().derivative();
        t = {xx(u), yy(u), zz(u)};
        n = length(t);
        if (u > 0.5) t = -t;  // p' ~ p''(u) (u - u0): approaching u = 1 from below it points backwards
    }
    if (!(n > 0.0)) {
        t = l.point(1.0) - l.point(0.0);
        n = length(t);
    }
    return n > 0.0 ? t / n : Vec3{0, 0, 0};
}

// The angle v of Hit: w is the hit point minus p(u) and th the unit tangent, both in the local
// frame (ray along +z). Measured from -z projected into the normal plane, towards th x (-z).
inline double angle_around(const Vec3& w, const Vec3& th) {
    Vec3 face = Vec3{0, 0, -1} + th.z * th;  // -z minus its component along th
    double fl = length(face);
    Vec3 e1, e2;
    if (!(fl > 1e-12)) {  // the ray runs along the curve: any fixed perpendicular will do
        orthonormal_basis(th, e1, e2);
        face = e1;
    } else {
        face = face / fl;
    }
    const Vec3 side = cross(th, face);
    const Vec3 wp = w - dot(w, th) * th;
    return std::atan2(dot(wp, side), dot(wp, face));
}

}  // namespace hairline
