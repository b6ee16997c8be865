// Exact geometric predicates on double inputs, for the few decisions that rounding cannot be
// allowed to make: whether a zero-radius tip lies on the ray line (the solid then touches the ray
// in that one point; a ray 1e-17 off it misses, and no radius gives either answer slack). And, in
// double-double, whether the ball or disc of a given u meets the ray line where r(u) is below the
// rounding of the ray frame's coordinates (the solvers' witnesses next to zero-radius tips), and
// (p - o) x d to double-double precision of its own size, from its exact sum (tip_crossing).
//
// Exactness rests on error-free transformations: a + b = s + e (TwoSum) and a * b = p + e (one
// fma), so every quantity below is an exact sum of doubles, and a sum of doubles is zero exactly
// when its nonoverlapping expansion (Shewchuk 1997) has no non-zero component. This holds as long
// as nothing overflows and no product's error term underflows (coordinates between about 1e-150
// and 1e150 in magnitude, or exactly 0); outside that the answer is still a rounded one.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "hairline/segment.hpp"  // Ray
#include "hairline/vec.hpp"

namespace hairline::exact {

// s + e == a + b exactly, s = fl(a + b) (Knuth's TwoSum: no ordering of |a|, |b| needed).
inline void two_sum(double a, double b, double& s, double& e) {
    s = a + b;
    const double bv = s - a, av = s - bv;
    e = (a - av) + (b - bv);
}

// p + e == a * b exactly, p = fl(a * b).
inline void two_product(double a, double b, double& p, double& e) {
    p = a * b;
    e = std::fma(a, b, -p);
}

// The nonoverlapping expansion of the sum of the doubles in x (Shewchuk's Grow-Expansion, term
// by term, each step exact): its n components, smallest magnitude first, add up to the sum exactly.
template <std::size_t N>
std::size_t expansion_of(const std::array<double, N>& x, std::array<double, N>& e) {
    std::size_t n = 0;
    for (double v : x) {
        double q = v;
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i) {
            double s, err;
            two_sum(q, e[i], s, err);
            if (err != 0.0) e[m++] = err;
            q = s;
        }
        e[m++] = q;
        n = m;
    }
    return n;
}

// Whether the sum of the n doubles in x is exactly zero: whether its expansion has no non-zero
// component.
template <std::size_t N>
bool sum_is_zero(const std::array<double, N>& x) {
    std::array<double, N> e{};
    const std::size_t n = expansion_of(x, e);
    for (std::size_t i = 0; i < n; ++i)
        if (e[i] != 0.0) return false;
    return true;
}

// Component k of (p - o) x d as eight doubles that add up to it exactly: p - o is exact as
// hi + lo (TwoSum), and each product of a half with a direction component splits into two.
inline std::array<double, 8> offset_cross_terms(const Vec3& p, const Ray& ray, int k) {
    double q[3][2];  // p - o, exactly, as hi + lo
    two_sum(p.x, -ray.o.x, q[0][0], q[0][1]);
    two_sum(p.y, -ray.o.y, q[1][0], q[1][1]);
    two_sum(p.z, -ray.o.z, q[2][0], q[2][1]);
    const double d[3] = {ray.d.x, ray.d.y, ray.d.z};
    const int a = (k + 1) % 3, b = (k + 2) % 3;  // component k of q x d = q_a d_b - q_b d_a
    std::array<double, 8> terms;
    int n = 0;
    for (int h = 0; h < 2; ++h) {
        two_product(q[a][h], d[b], terms[n], terms[n + 1]);
        n += 2;
        two_product(-q[b][h], d[a], terms[n], terms[n + 1]);
        n += 2;
    }
    return terms;
}

// Whether p lies exactly on the line o + t d: (p - o) x d == 0, each component an exact sum
// (offset_cross_terms). d must not be zero (a validated ray).
inline bool on_ray_line(const Vec3& p, const Ray& ray) {
    for (int k = 0; k < 3; ++k)
        if (!sum_is_zero(offset_cross_terms(p, ray, k))) return false;
    return true;
}

// Whether the ray's line lies exactly in the plane of the end disc of the segment at `end` (0 or
// 1): the plane through P0 normal to P1 - P0, or through P3 normal to P3 - P2 (the end tangent's
// direction; false where it vanishes, P1 == P0 or P3 == P2). Both d . T and (P - o) . T are exact
// sums of products of the coordinates, split by two_product.
inline bool ray_in_end_plane(const Segment& seg, int end, const Ray& ray) {
    const Vec3 P = end == 0 ? seg.p[0] : seg.p[3], Q = end == 0 ? seg.p[1] : seg.p[2];  // T ~ P - Q up to sign
    if (P == Q) return false;
    const double p[3] = {P.x, P.y, P.z}, q[3] = {Q.x, Q.y, Q.z};
    const double d[3] = {ray.d.x, ray.d.y, ray.d.z}, o[3] = {ray.o.x, ray.o.y, ray.o.z};
    std::array<double, 12> dt;  // d . (P - Q) = sum d_k P_k - d_k Q_k
    std::array<double, 24> wt;  // (P - o) . (P - Q) = sum P_k P_k - P_k Q_k - o_k P_k + o_k Q_k
    int nd = 0, nw = 0;
    for (int k = 0; k < 3; ++k) {
        two_product(d[k], p[k], dt[nd], dt[nd + 1]);
        two_product(-d[k], q[k], dt[nd + 2], dt[nd + 3]);
        nd += 4;
        two_product(p[k], p[k], wt[nw], wt[nw + 1]);
        two_product(-p[k], q[k], wt[nw + 2], wt[nw + 3]);
        two_product(-o[k], p[k], wt[nw + 4], wt[nw + 5]);
        two_product(o[k], q[k], wt[nw + 6], wt[nw + 7]);
        nw += 8;
    }
    return sum_is_zero(dt) && sum_is_zero(wt);
}

// Double-double numbers (hi + lo, |lo| <= ulp(hi) / 2): about 106 bits, for the witnesses below.
// Not exact, but its errors are some 1e-31 of the inputs' magnitudes, fifteen orders below the
// double rounding that the ray frame leaves in a radius near a zero-radius tip.
struct DD {
    double hi = 0.0, lo = 0.0;
};
inline DD dd_normalised(double s, double e) {  // |e| small next to s, or s = fl(s + e)
    const double h = s + e;
    return {h, e - (h - s)};
}
inline DD operator+(DD a, DD b) {
    double s, e;
    two_sum(a.hi, b.hi, s, e);
    return dd_normalised(s, e + (a.lo + b.lo));
}
inline DD operator-(DD a) { return {-a.hi, -a.lo}; }
inline DD operator-(DD a, DD b) { return a + (-b); }
inline DD operator*(DD a, DD b) {
    double p, e;
    two_product(a.hi, b.hi, p, e);
    return dd_normalised(p, e + (a.hi * b.lo + a.lo * b.hi));
}
inline DD dd(double x) { return {x, 0.0}; }

// The sum of the doubles in x to double-double precision (relative error ~2^-104 of the sum, not
// of the terms): its exact expansion (expansion_of), added up smallest component first.
template <std::size_t N>
DD dd_sum(const std::array<double, N>& x) {
    std::array<double, N> e{};
    const std::size_t n = expansion_of(x, e);
    DD s;
    for (std::size_t i = 0; i < n; ++i) s = s + dd(e[i]);
    return s;
}

// (p - o) x d to double-double precision of the result itself, however much of p - o the cross
// product cancels (a ray passing 1e-16 from p at distance 3 keeps ~30 digits of its 1e-16).
inline std::array<DD, 3> offset_cross(const Vec3& p, const Ray& ray) {
    return {dd_sum(offset_cross_terms(p, ray, 0)), dd_sum(offset_cross_terms(p, ray, 1)),
            dd_sum(offset_cross_terms(p, ray, 2))};
}

// The cubic Bezier point of a segment at u less the ray's origin (w = p - o), its derivative and
// radius, and the ray's direction, in double-double: what both margins below start from.
struct DDPoint {
    DD w[3], dp[3], r, d[3];
};
inline DDPoint dd_eval(const Segment& seg, double u, const Ray& ray) {
    double oh, ol;
    two_sum(1.0, -u, oh, ol);
    const DD om{oh, ol}, uu = dd(u);
    const DD b0 = om * om * om, b1 = dd(3.0) * om * om * uu, b2 = dd(3.0) * om * uu * uu, b3 = uu * uu * uu;
    const DD q0 = om * om, q1 = dd(2.0) * om * uu, q2 = uu * uu;  // derivative weights (times 3)
    DDPoint out;
    for (int k = 0; k < 3; ++k) {
        const double c0 = seg.p[0][k], c1 = seg.p[1][k], c2 = seg.p[2][k], c3 = seg.p[3][k];
        out.w[k] = b0 * dd(c0) + b1 * dd(c1) + b2 * dd(c2) + b3 * dd(c3) - dd(ray.o[k]);
        out.d[k] = dd(ray.d[k]);
        out.dp[k] = dd(3.0) * (q0 * (dd(c1) - dd(c0)) + q1 * (dd(c2) - dd(c1)) + q2 * (dd(c3) - dd(c2)));
    }
    out.r = b0 * dd(seg.r[0]) + b1 * dd(seg.r[1]) + b2 * dd(seg.r[2]) + b3 * dd(seg.r[3]);
    return out;
}

// How far inside ball u (centre p(u), radius r(u)) the ray's line passes, as a margin of the same
// sign: r^2 |d|^2 - |(p - o) x d|^2 (>= 0: the ball meets the line). NaN for a NaN radius.
inline DD ball_margin(const Segment& seg, double u, const Ray& ray) {
    const DDPoint e = dd_eval(seg, u, ray);
    const DD *w = e.w, *d = e.d;
    DD c2, d2;
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        const DD c = w[a] * d[b] - w[b] * d[a];
        c2 = c2 + c * c;
        d2 = d2 + d[k] * d[k];
    }
    return e.r * e.r * d2 - c2;
}

// The same for disc u (in the plane through p(u) normal to T = p'(u), radius r(u)): with
// w = p - o, a = w.T, b = d.T the line meets the plane at o + (a / b) d, |a d - b w| / |b| from p,
// so the margin is r^2 b^2 - |a d - b w|^2. A line parallel to the plane (b = 0) gets -1: that is
// the chord case, which the solvers treat on their own.
inline DD disc_margin(const Segment& seg, double u, const Ray& ray) {
    const DDPoint e = dd_eval(seg, u, ray);
    const DD *w = e.w, *d = e.d;
    DD a, b;
    for (int k = 0; k < 3; ++k) {
        a = a + w[k] * e.dp[k];
        b = b + d[k] * e.dp[k];
    }
    if (b.hi == 0.0) return dd(-1.0);
    DD v2;
    for (int k = 0; k < 3; ++k) {
        const DD v = a * d[k] - b * w[k];
        v2 = v2 + v * v;
    }
    return e.r * e.r * b * b - v2;
}

inline bool dd_nonnegative(DD x) { return x.hi > 0.0 || (x.hi == 0.0 && x.lo >= 0.0); }  // NaN: false
inline bool dd_less(DD x, DD y) { return !dd_nonnegative(x - y); }

namespace knobs {
// Golden-section steps of witness_in: each keeps 0.618 of the u-range, so 160 take a range of
// width w (tip_witness searches a whole sub-range) down to 1e-33 w. Next to a
// cusp-like tip (r0 = r1 = 0, r ~ u^2) passed at 1e-16 the balls that meet the line lie within
// a sliver of u far below 1e-23: 80 steps (down to 1e-17 of a sub-range) missed one that 160
// find (test_exact's exact_touch_at_cusp_tip_slow_ray). Only the rare witness searches pay.
inline constexpr int kWitnessSearchSteps = 160;
}  // namespace knobs

// A u in [lo, hi] where margin(u) (ball_margin or disc_margin, bound to a segment and ray) is
// largest, by golden-section search (the margin is close to a quadratic over the tiny ranges it is
// used on; where it is not, the u found is still a point where it was evaluated, and the caller
// trusts only its sign there). Returns the best u evaluated.
template <class Margin>
double witness_in(Margin&& margin, double lo, double hi) {
    constexpr double g = 0.6180339887498949;  // (sqrt 5 - 1) / 2
    double best_u = 0.5 * (lo + hi);
    DD best = margin(best_u);
    auto consider = [&](double u, DD m) {
        if (dd_less(best, m)) best = m, best_u = u;
    };
    consider(lo, margin(lo));
    consider(hi, margin(hi));
    double a = lo, b = hi;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    DD f1 = margin(x1), f2 = margin(x2);
    for (int it = 0; it < knobs::kWitnessSearchSteps && x1 < x2; ++it) {
        consider(x1, f1);
        consider(x2, f2);
        if (dd_less(f1, f2)) {  // the larger margin lies right of x1
            a = x1;
            x1 = x2, f1 = f2;
            x2 = a + g * (b - a);
            f2 = margin(x2);
        } else {
            b = x2;
            x2 = x1, f2 = f1;
            x1 = b - g * (b - a);
            f1 = margin(x1);
        }
    }
    return best_u;
}

}  // namespace hairline::exact
