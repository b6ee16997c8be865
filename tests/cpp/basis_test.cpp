// Basis conversions against the source curves evaluated directly, and input validation.
#include "hairline/basis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

using namespace hairline;

namespace {

constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kUs[] = {0.0, 0.1, 0.25, 0.5, 0.7, 0.9, 1.0};

struct Controls {
    std::array<Vec3, 4> q;
    std::array<double, 4> r;
};

Controls random_controls(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-2.0, 2.0), rad(0.05, 0.2);
    Controls c;
    for (int i = 0; i < 4; ++i) {
        c.q[i] = {pos(rng), pos(rng), pos(rng)};
        c.r[i] = rad(rng);
    }
    return c;
}

template <class T>
T combine(const std::array<double, 4>& w, const std::array<T, 4>& v) {
    T s{};
    for (int i = 0; i < 4; ++i) s = s + w[i] * v[i];
    return s;
}

// The uniform cubic B-spline basis on the span between knots 1 and 2, in power form.
std::array<double, 4> bspline_weights(double u) {
    const double u2 = u * u, u3 = u2 * u;
    return {(1 - u) * (1 - u) * (1 - u) / 6, (3 * u3 - 6 * u2 + 4) / 6, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6, u3 / 6};
}

// The uniform Catmull-Rom basis (tension 1/2) on the span from Q1 to Q2.
std::array<double, 4> catmull_rom_weights(double u) {
    const double u2 = u * u, u3 = u2 * u;
    return {0.5 * (-u + 2 * u2 - u3), 0.5 * (2 - 5 * u2 + 3 * u3), 0.5 * (u + 4 * u2 - 3 * u3), 0.5 * (-u2 + u3)};
}

void expect_near(const Vec3& a, const Vec3& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

Segment straight(double r) {
    return {{Vec3{-1, 0, 0}, Vec3{-1.0 / 3, 0, 0}, Vec3{1.0 / 3, 0, 0}, Vec3{1, 0, 0}}, {r, r, r, r}};
}

}  // namespace

TEST(Basis, ParseBasis) {
    EXPECT_EQ(parse_basis("bezier"), Basis::bezier);
    EXPECT_EQ(parse_basis("bspline"), Basis::bspline);
    EXPECT_EQ(parse_basis("catmull_rom"), Basis::catmull_rom);
    EXPECT_EQ(parse_basis("linear"), Basis::linear);
    EXPECT_FALSE(parse_basis("nurbs"));
    EXPECT_FALSE(parse_basis(""));
}

TEST(Basis, BsplineConversionReproducesTheCurve) {
    for (unsigned seed = 0; seed < 8; ++seed) {
        const Controls c = random_controls(seed);
        const Segment s = convert(kBsplineToBezier, c.q, c.r);
        for (double u : kUs) {
            const auto w = bspline_weights(u);
            expect_near(s.point(u), combine(w, c.q), kTol);
            EXPECT_NEAR(s.radius(u), combine(w, c.r), kTol);
        }
    }
}

TEST(Basis, CatmullRomConversionReproducesTheCurve) {
    for (unsigned seed = 0; seed < 8; ++seed) {
        const Controls c = random_controls(seed);
        const Segment s = convert(kCatmullRomToBezier, c.q, c.r);
        for (double u : kUs) {
            const auto w = catmull_rom_weights(u);
            expect_near(s.point(u), combine(w, c.q), kTol);
            EXPECT_NEAR(s.radius(u), combine(w, c.r), kTol);
        }
        // Interpolating: the span runs from Q1 to Q2.
        expect_near(s.p[0], c.q[1], kTol);
        expect_near(s.p[3], c.q[2], kTol);
    }
}

TEST(Basis, LinearConversionIsTheStraightPiece) {
    const Vec3 a{1, 2, 3}, b{-2, 0.5, 4};
    const Segment s = linear_to_bezier(a, 0.1, b, 0.3);
    for (double u : kUs) {
        expect_near(s.point(u), (1 - u) * a + u * b, kTol);
        EXPECT_NEAR(s.radius(u), (1 - u) * 0.1 + u * 0.3, kTol);
        // Uniform speed: p'(u) = b - a everywhere.
        expect_near(s.tangent(u), b - a, 1e-12);
    }
}

TEST(Basis, SegmentCounts) {
    EXPECT_EQ(segment_count(Basis::bezier, 4), 1);
    EXPECT_EQ(segment_count(Basis::bezier, 7), 2);
    EXPECT_EQ(segment_count(Basis::bezier, 5), 0);
    EXPECT_EQ(segment_count(Basis::bezier, 1), 0);
    EXPECT_EQ(segment_count(Basis::bspline, 4), 1);
    EXPECT_EQ(segment_count(Basis::bspline, 10), 7);
    EXPECT_EQ(segment_count(Basis::bspline, 3), 0);
    EXPECT_EQ(segment_count(Basis::catmull_rom, 2), 1);
    EXPECT_EQ(segment_count(Basis::catmull_rom, 6), 5);
    EXPECT_EQ(segment_count(Basis::catmull_rom, 1), 0);
    EXPECT_EQ(segment_count(Basis::linear, 2), 1);
    EXPECT_EQ(segment_count(Basis::linear, 0), 0);
}

TEST(Basis, StrandSegmentsChainAndMatchTheirBasis) {
    constexpr int n = 7;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> pos(-1.0, 1.0), rad(0.05, 0.1);
    std::array<Vec3, n> v;
    std::array<double, n> r;
    for (int i = 0; i < n; ++i) {
        v[i] = {pos(rng), pos(rng), pos(rng)};
        r[i] = rad(rng);
    }
    for (Basis b : {Basis::bezier, Basis::bspline, Basis::catmull_rom, Basis::linear}) {
        const int m = segment_count(b, n);
        ASSERT_GT(m, 0);
        for (int k = 0; k + 1 < m; ++k) {
            // Consecutive segments join (C0) in every basis.
            const Segment s0 = strand_segment(b, v.data(), r.data(), n, k);
            const Segment s1 = strand_segment(b, v.data(), r.data(), n, k + 1);
            expect_near(s0.p[3], s1.p[0], kTol);
            EXPECT_NEAR(s0.r[3], s1.r[0], kTol);
        }
    }
    // B-spline segment k is the span of vertices k..k+3.
    for (int k = 0; k < segment_count(Basis::bspline, n); ++k) {
        const Segment s = strand_segment(Basis::bspline, v.data(), r.data(), n, k);
        for (double u : kUs) {
            const auto w = bspline_weights(u);
            expect_near(s.point(u), combine<Vec3>(w, {v[k], v[k + 1], v[k + 2], v[k + 3]}), kTol);
            EXPECT_NEAR(s.radius(u), combine<double>(w, {r[k], r[k + 1], r[k + 2], r[k + 3]}), kTol);
        }
    }
    // Catmull-Rom interior segments are the span with their true neighbours; every segment
    // passes through its two vertices.
    for (int k = 0; k < segment_count(Basis::catmull_rom, n); ++k) {
        const Segment s = strand_segment(Basis::catmull_rom, v.data(), r.data(), n, k);
        expect_near(s.point(0.0), v[k], kTol);
        expect_near(s.point(1.0), v[k + 1], kTol);
        EXPECT_NEAR(s.radius(0.0), r[k], kTol);
        EXPECT_NEAR(s.radius(1.0), r[k + 1], kTol);
        if (k >= 1 && k + 2 < n) {
            for (double u : kUs) {
                const auto w = catmull_rom_weights(u);
                expect_near(s.point(u), combine<Vec3>(w, {v[k - 1], v[k], v[k + 1], v[k + 2]}), kTol);
            }
        }
    }
    // Mirrored end neighbours: the end tangents follow the first and last edges.
    const Segment first = strand_segment(Basis::catmull_rom, v.data(), r.data(), n, 0);
    expect_near(first.tangent(0.0), v[1] - v[0], 1e-12);
    const Segment last = strand_segment(Basis::catmull_rom, v.data(), r.data(), n, n - 2);
    expect_near(last.tangent(1.0), v[n - 1] - v[n - 2], 1e-12);
    // Linear: straight pieces between vertices.
    for (int k = 0; k < n - 1; ++k) {
        const Segment s = strand_segment(Basis::linear, v.data(), r.data(), n, k);
        expect_near(s.point(0.5), 0.5 * (v[k] + v[k + 1]), kTol);
        EXPECT_NEAR(s.radius(0.5), 0.5 * (r[k] + r[k + 1]), kTol);
    }
    // Bezier: the vertices are the control points, ends shared.
    const Segment bz = strand_segment(Basis::bezier, v.data(), r.data(), n, 1);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(bz.p[i], v[3 + i]);
        EXPECT_EQ(bz.r[i], r[3 + i]);
    }
}

TEST(Basis, TwoVertexCatmullRomIsStraight) {
    const std::array<Vec3, 2> v{Vec3{0, 0, 0}, Vec3{3, 0, 0}};
    const std::array<double, 2> r{0.1, 0.2};
    const Segment s = strand_segment(Basis::catmull_rom, v.data(), r.data(), 2, 0);
    for (double u : kUs) {
        expect_near(s.point(u), Vec3{3 * u, 0, 0}, kTol);
        EXPECT_NEAR(s.radius(u), 0.1 + 0.1 * u, kTol);
    }
}

TEST(Basis, SlidesWidthToRadii) {
    const std::array<double, 4> w{0.2, 0.5, 0.1, 0.4};
    const std::array<double, 4> r = slides_width_to_radii(w);
    EXPECT_EQ(r[0], 0.2);
    EXPECT_DOUBLE_EQ(r[1], 0.5 / 3);
    EXPECT_DOUBLE_EQ(r[2], 0.1 / 3);
    EXPECT_EQ(r[3], 0.4);
    const Bernstein<3> b{{r[0], r[1], r[2], r[3]}};
    for (double u : kUs) {
        const double slides = w[3] * u * u * u + w[2] * u * u * (1 - u) + w[1] * u * (1 - u) * (1 - u) +
                              w[0] * (1 - u) * (1 - u) * (1 - u);
        EXPECT_NEAR(b(u), slides, 1e-15);
    }
    // Equal w's taken literally are half as thick in the middle (SOLIDS.md).
    const auto eq = slides_width_to_radii({1, 1, 1, 1});
    EXPECT_NEAR((Bernstein<3>{{eq[0], eq[1], eq[2], eq[3]}}(0.5)), 0.5, 1e-15);
}

TEST(Validation, MinRadiusMatchesDenseSampling) {
    const std::array<std::array<double, 4>, 6> cases{{{0.1, 0.1, 0.1, 0.1},
                                                      {0.1, -0.5, -0.5, 0.1},
                                                      {0.3, 0.0, 0.2, 0.05},
                                                      {0.0, 1.0, -1.0, 0.0},
                                                      {0.2, 0.1, 0.0, -0.1},
                                                      {0.1, -0.01, -0.01, 0.1}}};
    for (const auto& r : cases) {
        const Bernstein<3> b{{r[0], r[1], r[2], r[3]}};
        double brute = kInf;
        for (int i = 0; i <= 100000; ++i) brute = std::min(brute, b(i / 100000.0));
        const double m = min_radius(r);
        EXPECT_LE(m, brute + 1e-15);
        EXPECT_NEAR(m, brute, 1e-9);
    }
}

TEST(Validation, CheckSegment) {
    EXPECT_EQ(check_segment(straight(0.1)), InputError::none);
    EXPECT_EQ(check_segment(straight(0.0)), InputError::none);  // a zero radius is a line: allowed
    Segment s = straight(0.1);
    s.r = {0.1, -0.01, -0.01, 0.1};  // negative controls, r(u) >= 0
    EXPECT_EQ(check_segment(s), InputError::none);
    s.r = {0.1, -0.5, -0.5, 0.1};  // positive ends, negative middle
    EXPECT_EQ(check_segment(s), InputError::negative_radius);
    s = straight(0.1);
    s.r[3] = -1e-300;
    EXPECT_EQ(check_segment(s), InputError::negative_radius);
    s = straight(0.1);
    s.p[2].y = kNaN;
    EXPECT_EQ(check_segment(s), InputError::nonfinite_point);
    s = straight(0.1);
    s.p[0].z = -kInf;
    EXPECT_EQ(check_segment(s), InputError::nonfinite_point);
    s = straight(0.1);
    s.r[1] = kInf;
    EXPECT_EQ(check_segment(s), InputError::nonfinite_radius);
    s = straight(0.1);
    s.r[0] = kNaN;
    EXPECT_EQ(check_segment(s), InputError::nonfinite_radius);
    // Magnitudes up to knobs::kMaxMagnitude (2^100) are taken, beyond it refused.
    s = straight(0.1);
    s.p[1].x = -knobs::kMaxMagnitude;
    s.r[2] = knobs::kMaxMagnitude;
    EXPECT_EQ(check_segment(s), InputError::none);
    s.p[1].x = -std::nextafter(knobs::kMaxMagnitude, kInf);
    EXPECT_EQ(check_segment(s), InputError::huge_point);
    s = straight(0.1);
    s.r = {0.1, 1e31, 1e31, 0.1};
    EXPECT_EQ(check_segment(s), InputError::huge_radius);
    s.r = {0.1, -1e31, -1e31, 0.1};  // huge, whatever its sign
    EXPECT_EQ(check_segment(s), InputError::huge_radius);
}

TEST(Validation, CheckRay) {
    const Ray good{{0, 0, 5}, {0, 0, -1}};
    EXPECT_EQ(check_ray(good), InputError::none);
    Ray r = good;
    r.tmin = r.tmax = 2.0;  // a single point is a valid range
    EXPECT_EQ(check_ray(r), InputError::none);
    r = good;
    r.tmin = -1.0;
    EXPECT_EQ(check_ray(r), InputError::none);
    r = good;
    r.o.x = kNaN;
    EXPECT_EQ(check_ray(r), InputError::nonfinite_origin);
    r = good;
    r.o.z = kInf;
    EXPECT_EQ(check_ray(r), InputError::nonfinite_origin);
    r = good;
    r.o.y = 2e30;
    EXPECT_EQ(check_ray(r), InputError::huge_origin);
    r = good;
    r.o.y = -knobs::kMaxMagnitude;
    r.d = {1e300, 0, 0};  // any finite non-zero direction: t is in its units
    EXPECT_EQ(check_ray(r), InputError::none);
    r = good;
    r.d = {0, 0, 0};
    EXPECT_EQ(check_ray(r), InputError::bad_direction);
    r = good;
    r.d.y = kNaN;
    EXPECT_EQ(check_ray(r), InputError::bad_direction);
    r = good;
    r.d.x = -kInf;
    EXPECT_EQ(check_ray(r), InputError::bad_direction);
    r = good;
    r.tmin = 2.0;
    r.tmax = 1.0;
    EXPECT_EQ(check_ray(r), InputError::bad_range);
    r = good;
    r.tmin = kNaN;
    EXPECT_EQ(check_ray(r), InputError::bad_range);
    r = good;
    r.tmax = kNaN;
    EXPECT_EQ(check_ray(r), InputError::bad_range);
    r = good;
    r.tmin = -kInf;
    EXPECT_EQ(check_ray(r), InputError::bad_range);
    r = good;
    r.tmax = -kInf;
    EXPECT_EQ(check_ray(r), InputError::bad_range);
}

TEST(Validation, EveryErrorIsDescribed) {
    for (InputError e : {InputError::none, InputError::nonfinite_point, InputError::nonfinite_radius,
                         InputError::negative_radius, InputError::nonfinite_origin, InputError::bad_direction,
                         InputError::bad_range}) {
        const std::string d = describe(e);
        EXPECT_FALSE(d.empty());
        EXPECT_NE(d, "unknown");
    }
}
