// The ray-centred frame every solver works in.
//
// The ray becomes the z axis: x(s) = (0, 0, s), s = distance along the unit direction. A segment
// far from the world origin is small in this frame near the ray (only its z is large, and that is
// removed by re-centring), so the polynomials of SOLIDS.md lose no digits to cancellation:
// D(u) = r^2 - x^2 - y^2 is computed from the perpendicular offsets directly instead of as b^2 - ac.
#pragma once

#include <algorithm>
#include <cmath>

#include "hairline/bernstein.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"

namespace hairline {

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

// The segment in the ray frame: four cubics x(u), y(u), z(u) (z re-centred) and r(u).
struct LocalSegment {
    Bernstein<3> x, y, z, r;
    double rmax = 0.0;  // max control radius: r(u) <= rmax on [0, 1] (convex combination)

    Vec3 point(double u) const { return {x(u), y(u), z(u)}; }
    Vec3 tangent(double u) const { return {x.derivative()(u), y.derivative()(u), z.derivative()(u)}; }
};

inline double scaled_length(const Vec3& d) {
    // |d| without overflow or underflow for any finite non-zero d.
    const double m = std::max(std::fabs(d.x), std::max(std::fabs(d.y), std::fabs(d.z)));
    return m * length(d / m);
}

inline RayFrame make_frame(const Ray& ray) {
    RayFrame f;
    f.o = ray.o;
    f.d = ray.d;
    f.dlen = scaled_length(ray.d);
    const double m = std::max(std::fabs(ray.d.x), std::max(std::fabs(ray.d.y), std::fabs(ray.d.z)));
    f.e3 = normalize(ray.d / m);
    orthonormal_basis(f.e3, f.e1, f.e2);
    return f;
}

// Transforms the segment into the frame and re-centres s on the segment's control points; sets
// the frame's local [smin, smax].
inline LocalSegment to_local(const Segment& seg, const Ray& ray, RayFrame& f) {
    LocalSegment l;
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
    f.smin = ray.tmin * f.dlen - f.s0;
    f.smax = ray.tmax * f.dlen - f.s0;  // +inf stays +inf
    return l;
}

// Conservative rejection by the control points' hull grown by the largest radius: every point of
// either solid lies within r(u) <= rmax of the hull of the control points.
inline bool hull_misses(const LocalSegment& l, const RayFrame& f) {
    const double rm = l.rmax;
    if (l.x.min_coeff() > rm || l.x.max_coeff() < -rm) return true;
    if (l.y.min_coeff() > rm || l.y.max_coeff() < -rm) return true;
    // Negated so that a NaN range rejects.
    if (!(l.z.max_coeff() + rm >= f.smin) || !(l.z.min_coeff() - rm <= f.smax)) return true;
    return false;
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
