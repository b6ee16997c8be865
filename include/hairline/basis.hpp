// Curve bases and their exact conversion to the cubic Bezier segments the solvers take.
//
// Every basis here is a cubic (or linear) polynomial per segment, so a change of basis is a fixed
// 4x4 matrix applied to the control points and, with the same matrix, to the control radii. The
// converted radii can dip below zero at a control point while r(u) stays >= 0; only r(u) < 0
// somewhere is invalid (check_segment).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "hairline/segment.hpp"

namespace hairline {

enum class Basis : std::uint8_t { bezier, bspline, catmull_rom, linear };

inline std::optional<Basis> parse_basis(std::string_view s) {
    if (s == "bezier") return Basis::bezier;
    if (s == "bspline") return Basis::bspline;
    if (s == "catmull_rom") return Basis::catmull_rom;
    if (s == "linear") return Basis::linear;
    return std::nullopt;
}

// Rows: Bezier control point i as a combination of the basis' four control values.
using BasisMatrix = std::array<std::array<double, 4>, 4>;

// Uniform cubic B-spline: the Bezier points of the span between knots 1 and 2.
inline constexpr BasisMatrix kBsplineToBezier{{{1. / 6, 4. / 6, 1. / 6, 0},
                                               {0, 4. / 6, 2. / 6, 0},
                                               {0, 2. / 6, 4. / 6, 0},
                                               {0, 1. / 6, 4. / 6, 1. / 6}}};
// Uniform Catmull-Rom (tangents (Q2 - Q0)/2 at Q1, (Q3 - Q1)/2 at Q2), the span from Q1 to Q2.
inline constexpr BasisMatrix kCatmullRomToBezier{{{0, 1, 0, 0},
                                                  {-1. / 6, 1, 1. / 6, 0},
                                                  {0, 1. / 6, 1, -1. / 6},
                                                  {0, 0, 1, 0}}};

// A straight piece from a to b as a cubic: control points at thirds.
inline Segment linear_to_bezier(const Vec3& a, double ra, const Vec3& b, double rb) {
    return {{a, (2.0 * a + b) / 3.0, (a + 2.0 * b) / 3.0, b},
            {ra, (2.0 * ra + rb) / 3.0, (ra + 2.0 * rb) / 3.0, rb}};
}

inline Segment convert(const BasisMatrix& m, const std::array<Vec3, 4>& q, const std::array<double, 4>& r) {
    Segment s;
    for (int i = 0; i < 4; ++i) {
        Vec3 p;
        double rad = 0.0;
        for (int j = 0; j < 4; ++j) {
            p += m[i][j] * q[j];
            rad += m[i][j] * r[j];
        }
        s.p[i] = p;
        s.r[i] = rad;
    }
    return s;
}

// The slides' width polynomial w3 u^3 + w2 u^2 (1-u) + w1 u (1-u)^2 + w0 (1-u)^3 has no binomial
// 3s: as Bernstein radii it is (w0, w1/3, w2/3, w3).
inline std::array<double, 4> slides_width_to_radii(const std::array<double, 4>& w) {
    return {w[0], w[1] / 3.0, w[2] / 3.0, w[3]};
}

// Number of Bezier segments a strand of n vertices gives in a basis (0 if too short).
inline int segment_count(Basis b, int n) {
    switch (b) {
        case Basis::bezier: return (n >= 4 && (n - 1) % 3 == 0) ? (n - 1) / 3 : 0;
        case Basis::bspline: return n >= 4 ? n - 3 : 0;
        case Basis::catmull_rom:
        case Basis::linear: return n >= 2 ? n - 1 : 0;
    }
    return 0;
}

// Segment k of a strand with n vertices. Catmull-Rom strands pass through every vertex: the
// missing neighbours at the ends are mirrored (Q_-1 = 2 V0 - V1), so the end tangents follow the
// first and last edges.
inline Segment strand_segment(Basis b, const Vec3* v, const double* r, int n, int k) {
    switch (b) {
        case Basis::bezier:
            return {{v[3 * k], v[3 * k + 1], v[3 * k + 2], v[3 * k + 3]}, {r[3 * k], r[3 * k + 1], r[3 * k + 2], r[3 * k + 3]}};
        case Basis::bspline:
            return convert(kBsplineToBezier, {v[k], v[k + 1], v[k + 2], v[k + 3]}, {r[k], r[k + 1], r[k + 2], r[k + 3]});
        case Basis::linear: return linear_to_bezier(v[k], r[k], v[k + 1], r[k + 1]);
        case Basis::catmull_rom: {
            const Vec3 q0 = k > 0 ? v[k - 1] : 2.0 * v[0] - v[1];
            const double r0 = k > 0 ? r[k - 1] : 2.0 * r[0] - r[1];
            const Vec3 q3 = k + 2 < n ? v[k + 2] : 2.0 * v[n - 1] - v[n - 2];
            const double r3 = k + 2 < n ? r[k + 2] : 2.0 * r[n - 1] - r[n - 2];
            return convert(kCatmullRomToBezier, {q0, v[k], v[k + 1], q3}, {r0, r[k], r[k + 1], r3});
        }
    }
    return {};
}

}  // namespace hairline
