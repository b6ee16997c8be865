// Value types shared by every solid: a hair segment, a ray, a hit, and input validation.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "hairline/bernstein.hpp"
#include "hairline/vec.hpp"

namespace hairline {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

namespace knobs {
// The largest magnitude of a control point coordinate, control radius or ray origin coordinate
// that check_segment and check_ray accept. The solvers' polynomials are products of up to eight
// lengths (their noise floors and Newton steps, of those products), which overflow long before
// the doubles do: the tests' cases scaled by powers of two came out wrong from coordinates of
// 2.6e47 (2^157) on. 2^100 (1.3e30) leaves a factor 2^57 below that, is far beyond any scene in
// any unit, and lies within float's range, which the scenes' boxes use. (At the other end a
// case whose extent, max |P_i - o| and r_i, is below about 1e-30 is not rejected, since no one
// input decides it, but the same products underflow there: from 4e-37 on in those tests.)
inline constexpr double kMaxMagnitude = 0x1p100;
}  // namespace knobs

// One cubic Bezier segment of a hair: centre p(u) = sum B_i^3(u) p[i], RADIUS (not diameter)
// r(u) = sum B_i^3(u) r[i], u in [0, 1]. A control radius may be negative as long as r(u) >= 0
// on [0, 1] (conversions from other bases can produce that); see check_segment.
struct Segment {
    std::array<Vec3, 4> p;
    std::array<double, 4> r;

    Vec3 point(double u) const {
        return {Bernstein<3>{{p[0].x, p[1].x, p[2].x, p[3].x}}(u), Bernstein<3>{{p[0].y, p[1].y, p[2].y, p[3].y}}(u),
                Bernstein<3>{{p[0].z, p[1].z, p[2].z, p[3].z}}(u)};
    }
    Vec3 tangent(double u) const {  // p'(u), not normalised
        const Bernstein<3> bx{{p[0].x, p[1].x, p[2].x, p[3].x}}, by{{p[0].y, p[1].y, p[2].y, p[3].y}},
            bz{{p[0].z, p[1].z, p[2].z, p[3].z}};
        return {bx.derivative()(u), by.derivative()(u), bz.derivative()(u)};
    }
    double radius(double u) const { return Bernstein<3>{{r[0], r[1], r[2], r[3]}}(u); }
    double max_radius() const { return std::max(std::max(r[0], r[1]), std::max(r[2], r[3])); }
    // The same segment run backwards (P3 .. P0, u' = 1 - u).
    Segment reversed() const { return {{p[3], p[2], p[1], p[0]}, {r[3], r[2], r[1], r[0]}}; }
};

// x(t) = o + t d for t in [tmin, tmax]; d need not be unit length (t is in units of |d|).
struct Ray {
    Vec3 o;
    Vec3 d;
    double tmin = 0.0;
    double tmax = kInfinity;
};

// A crossing of the ray with a solid's boundary.
struct Hit {
    double t = kInfinity;  // ray parameter
    double u = 0.0;        // curve parameter of the piece of the solid that is crossed
    // Angle in (-pi, pi] of the hit point around the curve's tangent, measured from the direction
    // that faces the ray (-d projected into the normal plane) and growing towards t x (-d):
    // v = 0 faces the viewer, +-pi/2 are the silhouettes, sin(v) is the usual hair-shading offset h.
    double v = 0.0;
    Vec3 normal;            // outward unit normal of the solid at the hit
    bool entering = false;  // the ray goes from outside to inside here
};

// End caps of the disc solid: a bit per end (u = 0, u = 1) that closes it with a flat disc.
// Round solids are always closed by their end balls.
enum class Caps : std::uint8_t { open = 0, start = 1, end = 2, closed = 3 };
constexpr bool has_cap(Caps c, int end) { return (static_cast<std::uint8_t>(c) >> end) & 1u; }

// All crossings of one ray with one segment, in increasing t. A segment's round solid has at most
// 4 separate intervals (D has degree 6); its disc solid at most 6 (N has degree 10) plus 2 chords
// where the ray lies in a normal plane: 16 crossings fit inline (SmallVec spills beyond that, so
// noise clusters solved again or a sampling run with many brackets lose nothing).
using Crossings = SmallVec<Hit, 16>;

// Why an input is rejected. The intersectors themselves do not check (that is the caller's job,
// done once per batch by the bindings); on bad input they return no hit and stay in bounds.
enum class InputError : std::uint8_t {
    none = 0,
    nonfinite_point,   // a control point coordinate is NaN or infinite
    nonfinite_radius,  // a control radius is NaN or infinite
    negative_radius,   // r(u) < 0 somewhere on [0, 1]
    nonfinite_origin,  // the ray origin is NaN or infinite
    bad_direction,     // the direction is NaN, infinite or zero
    bad_range,         // tmin is NaN or infinite, tmax is NaN or -inf, or tmin > tmax
    huge_point,        // a control point coordinate beyond knobs::kMaxMagnitude
    huge_radius,       // a control radius beyond knobs::kMaxMagnitude
    huge_origin,       // a ray origin coordinate beyond knobs::kMaxMagnitude
};

inline const char* describe(InputError e) {
    switch (e) {
        case InputError::none: return "valid";
        case InputError::nonfinite_point: return "a control point is NaN or infinite";
        case InputError::nonfinite_radius: return "a control radius is NaN or infinite";
        case InputError::negative_radius: return "the radius r(u) is negative somewhere on [0, 1]";
        case InputError::nonfinite_origin: return "the ray origin is NaN or infinite";
        case InputError::bad_direction: return "the ray direction is zero, NaN or infinite";
        case InputError::bad_range: return "tmin must be finite and tmin <= tmax (tmax may be +inf)";
        case InputError::huge_point: return "a control point coordinate exceeds 2^100 (1.3e30) in magnitude";
        case InputError::huge_radius: return "a control radius exceeds 2^100 (1.3e30)";
        case InputError::huge_origin: return "a ray origin coordinate exceeds 2^100 (1.3e30) in magnitude";
    }
    return "unknown";
}

// Minimum of the cubic r(u) on [0, 1]: at the ends or where r'(u) = 0 (a quadratic).
inline double min_radius(const std::array<double, 4>& r) {
    const Bernstein<3> b{{r[0], r[1], r[2], r[3]}};
    double m = std::min(r[0], r[3]);
    // r'(u)/3 in power form: A u^2 + B u + C.
    const double d0 = r[1] - r[0], d1 = r[2] - r[1], d2 = r[3] - r[2];
    const double A = d0 - 2 * d1 + d2, B = 2 * (d1 - d0), C = d0;
    auto consider = [&](double u) {
        if (u > 0.0 && u < 1.0) m = std::min(m, b(u));
    };
    if (A == 0.0) {
        if (B != 0.0) consider(-C / B);
    } else {
        const double disc = B * B - 4 * A * C;
        if (disc >= 0.0) {
            // The cancellation-free pair of quadratic roots.
            const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
            consider(q / A);
            if (q != 0.0) consider(C / q);
        }
    }
    return m;
}

inline InputError check_segment(const Segment& s) {
    for (const Vec3& p : s.p)
        if (!isfinite(p)) return InputError::nonfinite_point;
    for (double r : s.r)
        if (!std::isfinite(r)) return InputError::nonfinite_radius;
    for (const Vec3& p : s.p)
        if (std::fabs(p.x) > knobs::kMaxMagnitude || std::fabs(p.y) > knobs::kMaxMagnitude || std::fabs(p.z) > knobs::kMaxMagnitude)
            return InputError::huge_point;
    for (double r : s.r)
        if (std::fabs(r) > knobs::kMaxMagnitude) return InputError::huge_radius;
    if (min_radius(s.r) < 0.0) return InputError::negative_radius;
    return InputError::none;
}

inline InputError check_ray(const Ray& r) {
    if (!isfinite(r.o)) return InputError::nonfinite_origin;
    if (std::fabs(r.o.x) > knobs::kMaxMagnitude || std::fabs(r.o.y) > knobs::kMaxMagnitude || std::fabs(r.o.z) > knobs::kMaxMagnitude)
        return InputError::huge_origin;
    if (!isfinite(r.d) || (r.d.x == 0.0 && r.d.y == 0.0 && r.d.z == 0.0)) return InputError::bad_direction;
    // Negated comparisons reject NaN as well.
    if (!std::isfinite(r.tmin) || !(r.tmax >= r.tmin)) return InputError::bad_range;
    return InputError::none;
}

}  // namespace hairline
