// Random ray-segment cases for the solvers' tests, shaped like the segment benchmark's.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "hairline/ray_frame.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"

namespace hairline::test {

struct Case {
    Segment seg;
    Ray ray;
};

// A curved, tapered segment (length ~1, radius 0.5%-3% of it) and a ray through the point at
// rho r(u) from p(u) on a random normal, perpendicular to that normal (so the ray meets disc u
// for rho < 1), starting 3 units before it.
inline Case random_case(std::mt19937_64& g, double rho) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto unit = [&](Vec3 v) { return v / length(v); };
    Case c;
    const Vec3 start{U(g), U(g), U(g)}, dir = unit({U(g), U(g), U(g)});
    for (int k = 0; k < 4; ++k) {
        const double bend = (k == 1 || k == 2) ? 0.15 : 0.0;
        c.seg.p[k] = start + (k / 3.0) * dir + bend * Vec3{U(g), U(g), U(g)};
    }
    const double r0 = 0.005 + 0.025 * (0.5 + 0.5 * U(g)), taper = 0.3 + 0.35 * (1.0 + U(g));
    for (int k = 0; k < 4; ++k) c.seg.r[k] = r0 * (1.0 - (1.0 - taper) * k / 3.0);
    const double u = 0.5 + 0.4 * U(g);
    const Vec3 p = c.seg.point(u), t = unit(c.seg.tangent(u));
    const Vec3 n = unit(cross(t, Vec3{U(g), U(g), U(g)}));
    Vec3 d = unit({U(g), U(g), U(g)});
    d = unit(d - dot(d, n) * n);
    const Vec3 through = p + rho * c.seg.radius(u) * n;
    c.ray = Ray{through - 3.0 * d, d};
    return c;
}

// The same segments, and a ray through the plane of an end disc (u = 0 or 1, at random) at rho
// r from its centre, 15 to 75 degrees off the end tangent: through the end face for rho < 1;
// half of them start 3 units before that point, half 0.05 r before it.
inline Case random_end_case(std::mt19937_64& g, double rho) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto unit = [&](Vec3 v) { return v / length(v); };
    Case c = random_case(g, 0.5);
    const double u = U(g) < 0.0 ? 0.0 : 1.0;
    const Vec3 p = c.seg.point(u), t = unit(c.seg.tangent(u));
    const Vec3 n = unit(cross(t, Vec3{U(g), U(g), U(g)}));
    const double angle = (45.0 + 30.0 * U(g)) * 3.14159265358979 / 180.0;
    const Vec3 m = unit(cross(t, Vec3{U(g), U(g), U(g)}));
    const Vec3 d = std::cos(angle) * t + std::sin(angle) * m;
    const Vec3 through = p + rho * c.seg.radius(u) * n;
    const double back = U(g) < 0.0 ? 3.0 : 0.05 * c.seg.radius(u);
    c.ray = Ray{through - back * d, d};
    return c;
}

// Calls fn(i, sr) for every candidate range of n random cases (a third each passing at 0.3 r,
// grazing at 0.99 r and missing at 1.02 r), the ranges the solvers' fast paths see; at_ends:
// through the end discs (random_end_case) instead.
template <class Fn>
void for_each_candidate_range(std::uint64_t seed, int n, Fn&& fn, bool at_ends = false) {
    std::mt19937_64 g(seed);
    for (int i = 0; i < n; ++i) {
        const double rho = i % 3 == 0 ? 0.3 : (i % 3 == 1 ? 0.99 : 1.02);
        const Case c = at_ends ? random_end_case(g, rho) : random_case(g, rho);
        const Prepared p = prepare(c.seg, c.ray);
        if (p.missed) continue;
        Ranges ranges;
        candidate_ranges(p.l, p.f, ranges);
        for (const SubRange& sr : ranges) fn(i, sr);
    }
}

}  // namespace hairline::test
