// The t-intervals in which a ray is inside a solid, and the three queries built on them.
//
// Every solid here is a union of closed pieces, so the ray meets it in a finite union of closed
// intervals; its crossings are the ends of the merged intervals (SOLIDS.md). A solver produces
// unmerged intervals in the ray frame's local s; this header merges them and answers first hit,
// all crossings and any hit. Scenes use the same merge to join the segments of a strand.
#pragma once

#include <algorithm>
#include <optional>

#include "hairline/bernstein.hpp"
#include "hairline/segment.hpp"

namespace hairline {

// How an interval end was produced; it decides the normal, and whether an open cap hides it.
enum class BoundaryKind : std::uint8_t {
    ball,   // round solid: on the sphere of radius r(u) about p(u)
    rim,    // disc solid: on the circle of disc u (the swept tube)
    fold,   // disc solid: inside disc u where the disc family folds (t(u) stationary)
    cap0,   // disc solid: through the flat disc at u = 0
    cap1,   // disc solid: through the flat disc at u = 1
};

struct Boundary {
    double s;  // ray coordinate: local s of a RayFrame inside a solver; ray t in append_intervals
    double u;
    BoundaryKind kind;
    bool reportable = true;  // false for a crossing of an open cap: it bounds the interval but is no surface
    std::int32_t tag = 0;    // which segment (the caller's index) it came from
};

struct Interval {
    Boundary lo, hi;
};

// 4 intervals for round, 6 + 2 chords for disc; a strand merges several segments' worth.
template <int Cap>
using IntervalList = SmallVec<Interval, Cap>;

// Converts the local s of intervals appended since `from` to ray t, and tags them.
template <int Cap>
void to_ray_t(IntervalList<Cap>& v, int from, double s0, double dlen, std::int32_t tag) {
    for (int i = from; i < v.size(); ++i)
        for (Boundary* b : {&v[i].lo, &v[i].hi}) {
            b->s = (b->s + s0) / dlen;
            b->tag = tag;
        }
}

// Sorts by entry and joins overlapping or touching intervals, in place. Intervals closer than
// `gap` are joined too: the two sides of a seam (a split point of the u-range, a strand joint) are
// the same point computed twice, and may differ by rounding.
template <int Cap>
void merge_intervals(IntervalList<Cap>& v, double gap = 0.0) {
    // Insertion sort: a handful of entries, usually already in order.
    for (int i = 1; i < v.size(); ++i) {
        const Interval x = v[i];
        int j = i - 1;
        while (j >= 0 && v[j].lo.s > x.lo.s) {
            v[j + 1] = v[j];
            --j;
        }
        v[j + 1] = x;
    }
    int out = 0;
    for (int i = 0; i < v.size(); ++i) {
        if (out > 0 && v[i].lo.s <= v[out - 1].hi.s + gap) {
            if (v[i].hi.s > v[out - 1].hi.s) v[out - 1].hi = v[i].hi;
        } else {
            v[out++] = v[i];
        }
    }
    v.truncate(out);
}

// The first reportable interval end in [smin, smax] of merged intervals, with whether it enters.
template <int Cap>
std::optional<std::pair<Boundary, bool>> first_boundary(const IntervalList<Cap>& merged, double smin,
                                                        double smax) {
    for (const Interval& iv : merged) {
        if (iv.lo.s > smax) break;
        if (iv.lo.s >= smin && iv.lo.reportable) return std::pair{iv.lo, true};
        if (iv.hi.s >= smin && iv.hi.s <= smax && iv.hi.reportable) return std::pair{iv.hi, false};
    }
    return std::nullopt;
}

// A first hit read from entries alone (one segment's unmerged intervals, whose hi may be only a
// lower bound of the exit): where every entry is a reportable crossing and the smallest lies at
// or after smin (the ray starts outside the solid, and no open cap hides the first entry), that
// entry is the first crossing, or there is none in [smin, smax]. Otherwise (decided = false) the
// exits matter, and the merge of the full intervals decides.
struct FirstEntry {
    bool decided;
    const Boundary* entry;  // the first crossing, null for none (when decided)
};
template <int Cap>
FirstEntry first_from_entries(const IntervalList<Cap>& entries, double smin, double smax) {
    if (entries.empty()) return {true, nullptr};
    const Interval* first = &entries[0];
    bool plain = true;
    for (const Interval& iv : entries) {
        plain = plain && iv.lo.reportable;
        if (iv.lo.s < first->lo.s) first = &iv;
    }
    if (!(plain && first->lo.s >= smin)) return {false, nullptr};  // negated: NaN is undecided
    return {true, first->lo.s <= smax ? &first->lo : nullptr};
}

// Whether the ray is blocked on [smin, smax]. A closed solid blocks where some point of the range
// is inside it (the slides' "min G < 0"); a surface with open caps blocks only where a reportable
// crossing lies in the range, as first_boundary would find one.
template <int Cap>
bool blocks(const IntervalList<Cap>& merged, double smin, double smax, bool closed) {
    for (const Interval& iv : merged) {
        if (iv.lo.s > smax) break;
        if (iv.hi.s < smin) continue;
        if (closed) return true;
        if ((iv.lo.reportable && iv.lo.s >= smin) || (iv.hi.reportable && iv.hi.s <= smax)) return true;
    }
    return false;
}

// Every reportable interval end in [smin, smax], in order, converted by to_hit(boundary, entering).
template <int Cap, class ToHit>
Crossings collect_crossings(const IntervalList<Cap>& merged, double smin, double smax, ToHit&& to_hit) {
    Crossings out;
    for (const Interval& iv : merged) {
        if (iv.lo.s > smax) break;
        if (iv.lo.s >= smin && iv.lo.reportable) out.push_back(to_hit(iv.lo, true));
        if (iv.hi.s >= smin && iv.hi.s <= smax && iv.hi.reportable) out.push_back(to_hit(iv.hi, false));
    }
    return out;
}

}  // namespace hairline
