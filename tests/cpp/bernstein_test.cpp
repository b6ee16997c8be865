// The maths helpers on their own: Bernstein arithmetic, bounds, clipping and root isolation,
// checked against power-basis evaluation and polynomials with known roots.
#include "hairline/bernstein.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

using namespace hairline;

namespace {

// Power-basis coefficients -> Bernstein coefficients on [0, 1]:
// c_k = sum_{i<=k} C(k,i)/C(N,i) a_i (independent of the library's own conversions).
template <int N>
Bernstein<N> from_power(const std::array<double, N + 1>& a) {
    Bernstein<N> b;
    for (int k = 0; k <= N; ++k) {
        double s = 0.0;
        for (int i = 0; i <= k; ++i) s += binomial(k, i) / binomial(N, i) * a[i];
        b.c[k] = s;
    }
    return b;
}

template <int N>
double eval_power(const std::array<double, N + 1>& a, double u) {
    double s = 0.0;
    for (int i = N; i >= 0; --i) s = s * u + a[i];
    return s;
}

// prod (u - r_i) in power form.
template <int N>
std::array<double, N + 1> from_roots(const std::array<double, N>& r, double scale = 1.0) {
    std::array<double, N + 1> a{};
    a[0] = scale;
    int deg = 0;
    for (double ri : r) {
        for (int i = deg + 1; i >= 1; --i) a[i] = a[i - 1] - ri * a[i];
        a[0] = -ri * a[0];
        ++deg;
    }
    return a;
}

template <int Cap>
std::vector<double> simple_roots(const RootList<Cap>& l) {
    std::vector<double> v;
    for (const RootSpan& r : l) v.push_back(0.5 * (r.lo + r.hi));
    return v;
}

}  // namespace

TEST(Bernstein, EvaluationMatchesPowerBasis) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> U(-2, 2);
    for (int rep = 0; rep < 100; ++rep) {
        std::array<double, 7> a;
        for (double& x : a) x = U(rng);
        const Bernstein<6> b = from_power<6>(a);
        for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) EXPECT_NEAR(b(u), eval_power<6>(a, u), 1e-12);
    }
}

TEST(Bernstein, ProductDerivativeElevate) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> U(-1, 1);
    const Bernstein<3> p{{U(rng), U(rng), U(rng), U(rng)}};
    const Bernstein<2> q{{U(rng), U(rng), U(rng)}};
    const Bernstein<5> pq = p * q;
    const Bernstein<2> dp = p.derivative();
    const Bernstein<7> e = p.elevate<7>();
    for (double u = 0.0; u <= 1.0; u += 0.125) {
        EXPECT_NEAR(pq(u), p(u) * q(u), 1e-14);
        EXPECT_NEAR(e(u), p(u), 1e-14);
        if (u > 0.0 && u < 1.0) {
            const double h = 1e-5;  // central difference: error O(h^2)
            EXPECT_NEAR(dp(u), (p(u + h) - p(u - h)) / (2 * h), 1e-8);
        }
    }
}

TEST(Bernstein, SplitAndRestrictReparametrise) {
    const Bernstein<4> p{{0.3, -1.2, 2.0, 0.4, -0.7}};
    Bernstein<4> l, r;
    p.split(0.3, l, r);
    const Bernstein<4> m = p.restrict(0.2, 0.65);
    for (double t = 0.0; t <= 1.0; t += 0.1) {
        EXPECT_NEAR(l(t), p(0.3 * t), 1e-14);
        EXPECT_NEAR(r(t), p(0.3 + 0.7 * t), 1e-14);
        EXPECT_NEAR(m(t), p(0.2 + 0.45 * t), 1e-14);
    }
    // The convex hull bounds the polynomial.
    for (double u = 0.0; u <= 1.0; u += 0.01) {
        EXPECT_LE(p(u), p.max_coeff() + 1e-15);
        EXPECT_GE(p(u), p.min_coeff() - 1e-15);
    }
}

// Cubics cut on both sides restrict by the blossom (not de Casteljau): the same polynomial, ends at 0
// and 1 kept bit for bit, constants kept constant, and errors of a few ulps against two de
// Casteljau passes; a cut on one side is de Casteljau's pass itself, bit for bit.
TEST(Bernstein, CubicRestrictionByTheBlossom) {
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> coeff(-1000.0, 1000.0), at(0.0, 1.0);
    double worst = 0.0;
    for (int it = 0; it < 20000; ++it) {
        Bernstein<3> p;
        for (double& c : p.c) c = coeff(g);
        double a = at(g), b = at(g);
        if (a > b) std::swap(a, b);
        if (it % 5 == 0) a = 0.0;
        if (it % 7 == 0) b = 1.0;
        Bernstein<3> ref = p;  // two one-sided de Casteljau passes
        if (a > 0.0) ref.keep_right(a);
        if (b < 1.0) ref.keep_left(a > 0.0 ? (b - a) / (1.0 - a) : b);
        const Bernstein<3> m = p.restrict(a, b);
        for (int i = 0; i < 4; ++i) worst = std::max(worst, std::fabs(m.c[i] - ref.c[i]) / p.max_abs_coeff());
        if (a == 0.0) ASSERT_EQ(m.c[0], p.c[0]);
        if (b == 1.0) ASSERT_EQ(m.c[3], p.c[3]);
        if (a == 0.0 || b == 1.0)
            for (int i = 0; i < 4; ++i) ASSERT_EQ(m.c[i], ref.c[i]);
    }
    EXPECT_LT(worst, 16.0 * DBL_EPSILON);
    const Bernstein<3> k{{0.3, 0.3, 0.3, 0.3}};
    const Bernstein<3> kr = k.restrict(0.123, 0.77);
    for (double c : kr.c) EXPECT_EQ(c, 0.3);
}

TEST(Bernstein, SignVariations) {
    EXPECT_EQ((Bernstein<4>{{1, -1, 0, -2, 3}}.sign_variations()), 2);
    EXPECT_EQ((Bernstein<3>{{0, 0, 1, 2}}.sign_variations()), 0);
    // A coefficient within the noise may take either sign: up to 2 more variations.
    EXPECT_EQ((Bernstein<4>{{-1, -1, 1e-18, -1, -1}}.sign_variations()), 2);
    EXPECT_EQ((Bernstein<4>{{-1, -1, -1e-18, -1, -1}}.sign_variations()), 0);
    EXPECT_EQ((Bernstein<4>{{-1, -1, -1e-18, -1, -1}}.max_sign_variations(1e-15)), 2);
    EXPECT_EQ((Bernstein<4>{{-1, -1, -1e-18, -1, -1}}.max_sign_variations(0.0)), 0);
    EXPECT_EQ((Bernstein<2>{{1e-20, 1, 1e-20}}.max_sign_variations(1e-15)), 2);
    // Every coefficient clear of the noise: the strict count (the fast path), exact zeros and NaN
    // noise falling back to the full rule.
    EXPECT_EQ((Bernstein<4>{{1, -1, 2, -2, 3}}.max_sign_variations(1e-3)), 4);
    EXPECT_EQ((Bernstein<4>{{1, 1, 2, 2, 3}}.max_sign_variations(1e-3)), 0);
    EXPECT_EQ((Bernstein<4>{{1, 0, 1, 2, 3}}.max_sign_variations(1e-3)), 0);
    EXPECT_EQ((Bernstein<3>{{1, 1, 1, 1}}.max_sign_variations(std::nan(""))), 0);
}

TEST(Bernstein, BandRangeIsConservative) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int rep = 0; rep < 2000; ++rep) {
        const Bernstein<3> p{{U(rng), U(rng), U(rng), U(rng)}};
        const double lo = U(rng) * 0.5, hi = lo + std::fabs(U(rng)) * 0.5;
        const auto [t0, t1] = band_range(p, lo, hi);
        for (int i = 0; i <= 400; ++i) {
            const double u = i / 400.0, v = p(u);
            if (v >= lo && v <= hi) {
                // Every u where p is in the band lies in the range.
                ASSERT_GE(u, t0 - 1e-12) << rep;
                ASSERT_LE(u, t1 + 1e-12) << rep;
            }
        }
    }
}

TEST(Bernstein, BandRangeClipsToTheCrossing) {
    // A line from -1 to 1 meets [-0.1, 0.1] on [0.45, 0.55] exactly.
    const Bernstein<3> p{{-1, -1.0 / 3, 1.0 / 3, 1}};
    const auto [t0, t1] = band_range(p, -0.1, 0.1);
    EXPECT_NEAR(t0, 0.45, 1e-14);
    EXPECT_NEAR(t1, 0.55, 1e-14);
    const auto [e0, e1] = band_range(p, 2.0, 3.0);
    EXPECT_GT(e0, e1);  // empty
}

TEST(FindRoots, KnownSimpleRoots) {
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> U(0.02, 0.98);
    for (int rep = 0; rep < 20000; ++rep) {
        std::array<double, 6> r;
        for (double& x : r) x = U(rng);
        std::sort(r.begin(), r.end());
        // Well separated, so that the rounding of the test's own power-to-Bernstein conversion
        // moves the roots by well under the tolerance (closer roots are tested below).
        bool separated = true;
        for (int i = 1; i < 6; ++i) separated = separated && r[i] - r[i - 1] > 0.05;
        if (!separated) continue;
        const Bernstein<6> p = from_power<6>(from_roots<6>(r, 10.0));
        RootList<16> out;
        find_roots(p, 0.0, 1.0, 0.0, 0x1p-40, out);
        const auto found = simple_roots(out);
        ASSERT_EQ(found.size(), 6u) << rep;
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(found[i], r[i], 1e-10) << rep;
    }
}

TEST(FindRoots, RootsOutsideAreNotReported) {
    const Bernstein<3> p = from_power<3>(from_roots<3>({-0.5, 1.5, 2.0}));
    RootList<8> out;
    find_roots(p, 0.0, 1.0, 0.0, 0x1p-40, out);
    EXPECT_TRUE(out.empty());
}

TEST(FindRoots, CloseRootsAreSeparatedAndDoubleRootsClustered) {
    // Two roots 1e-5 apart (as close as double coefficients can pin them to 1e-10): isolated
    // and each reported.
    {
        const Bernstein<4> p = from_power<4>(from_roots<4>({0.3, 0.6, 0.6 + 1e-5, 0.9}));
        RootList<8> out;
        find_roots(p, 0.0, 1.0, 0.0, 0x1p-40, out);
        ASSERT_EQ(out.size(), 4);
        EXPECT_FALSE(out[1].cluster);
        EXPECT_NEAR(out[1].lo, 0.6, 1e-9);
        EXPECT_NEAR(out[2].lo, 0.6 + 1e-5, 1e-9);
    }
    // A double root (tangency): no sign change, but it must not be declared absent.
    {
        const Bernstein<4> p = from_power<4>(from_roots<4>({0.2, 0.55, 0.55, 0.8}));
        RootList<8> out;
        find_roots(p, 0.0, 1.0, 64 * 2.2e-16, 0x1p-30, out);
        bool near = false;
        for (const RootSpan& r : out) near = near || (r.lo <= 0.55 + 1e-8 && r.hi >= 0.55 - 1e-8);
        EXPECT_TRUE(near);
    }
}

TEST(FindRoots, TerminatesOnNoiseAndNaN) {
    Bernstein<10> noise;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1e-30, 1e-30);
    for (double& c : noise.c) c = U(rng);
    RootList<24> out;
    find_roots(noise, 0.0, 1.0, 1e-20, 0x1p-40, out);  // below the floor: one cluster
    ASSERT_EQ(out.size(), 1);
    EXPECT_TRUE(out[0].cluster);
    out.clear();
    find_roots(noise, 0.0, 1.0, 0.0, 0x1p-40, out);  // no floor: bounded work, terminates
    SUCCEED();
    Bernstein<6> nan;
    nan.c.fill(std::numeric_limits<double>::quiet_NaN());
    RootList<8> none;
    find_roots(nan, 0.0, 1.0, 0.0, 0x1p-40, none);
    EXPECT_TRUE(none.empty());
}

TEST(FindRoots, NonNegativeSpans) {
    // -(u - 0.2)(u - 0.4)(u - 0.7)(u - 0.9) >= 0 on [0.2, 0.4] and [0.7, 0.9].
    const Bernstein<4> p = from_power<4>(from_roots<4>({0.2, 0.4, 0.7, 0.9}, -1.0));
    RootList<8> roots;
    find_roots(p, 0.0, 1.0, 0.0, 0x1p-40, roots);
    SmallVec<Span, 8> spans;
    nonnegative_spans(p, roots, spans);
    ASSERT_EQ(spans.size(), 2);
    EXPECT_NEAR(spans[0].lo, 0.2, 1e-12);
    EXPECT_NEAR(spans[0].hi, 0.4, 1e-12);
    EXPECT_NEAR(spans[1].lo, 0.7, 1e-12);
    EXPECT_NEAR(spans[1].hi, 0.9, 1e-12);
}

TEST(RefineBracketed, ConvergesAndStaysInBracket) {
    auto f = [](double x) { return std::pair{std::cos(x) - x, -std::sin(x) - 1.0}; };
    const double r = refine_bracketed(f, 0.0, 1.0, 1, 0.5, 1e-15);
    EXPECT_NEAR(r, 0.7390851332151607, 1e-14);
    // A zero derivative start falls back to bisection and still converges.
    auto g = [](double x) { return std::pair{x * x * x - 0.001, 0.0 * x}; };
    const double s = refine_bracketed(g, 0.0, 1.0, -1, 0.5, 1e-13);
    EXPECT_NEAR(s, 0.1, 1e-12);
}

// f = (x + 3e-14) (0.7 - x) has one root in the bracket (0, 1) and one 3e-14 outside it; Newton
// from next to 0 takes a step far below the tolerance towards the outside root. That root must
// not be returned: the refinement stays in the bracket and finds 0.7 (found as a missed entry of
// the round solid, whose stationarity polynomial E had just this shape).
TEST(RefineBracketed, TinyStepOutOfTheBracketIsNotConvergence) {
    auto f = [](double x) { return std::pair{(x + 3e-14) * (0.7 - x), 0.7 - 3e-14 - 2.0 * x}; };
    const double r = refine_bracketed(f, 0.0, 1.0, 1, 6e-14, 1e-6);
    EXPECT_GE(r, 0.0);
    EXPECT_NEAR(r, 0.7, 1e-6);
}

// refine_bracketed_pair steps two roots in one loop; each must come out bit for bit as from its own
// refine_bracketed call (the solvers' answers may not depend on which they use), whichever of the
// two converges first, through bisection (a zero derivative), an exact zero, a NaN start and the
// iteration cap (a derivative of the wrong sign sends every Newton step out of the bracket, and a
// negative tolerance never stops the bisection).
TEST(RefineBracketed, PairsGiveTheSameAnswersAsSingleCalls) {
    auto cosx = [](double x) { return std::pair{std::cos(x) - x, -std::sin(x) - 1.0}; };
    auto cube = [](double x) { return std::pair{x * x * x - 0.001, 0.0 * x}; };
    auto lin = [](double x) { return std::pair{x - 0.25, 1.0}; };
    auto wrong = [](double x) { return std::pair{x - 0.3, -1e-300}; };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case {
        std::function<std::pair<double, double>(double)> f;
        int sign;
        double x0, tol;
    };
    const Case cases[] = {{cosx, 1, 0.5, 1e-15}, {cube, -1, 0.5, 1e-13}, {lin, -1, 0.25, 1e-12},
                          {lin, -1, nan, 1e-12}, {wrong, -1, 0.9, -1.0}, {cosx, 1, 0.99, 1e-4}};
    for (const Case& a : cases)
        for (const Case& b : cases) {
            const double ra = refine_bracketed(a.f, 0.0, 1.0, a.sign, a.x0, a.tol);
            const double rb = refine_bracketed(b.f, 0.0, 1.0, b.sign, b.x0, b.tol);
            const auto [pa, pb] =
                refine_bracketed_pair(a.f, BracketedNewton(0.0, 1.0, a.sign, a.x0), a.tol, b.f, BracketedNewton(0.0, 1.0, b.sign, b.x0), b.tol);
            EXPECT_EQ(std::bit_cast<std::uint64_t>(pa), std::bit_cast<std::uint64_t>(ra));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(pb), std::bit_cast<std::uint64_t>(rb));
        }
    EXPECT_NEAR(refine_bracketed(wrong, 0.0, 1.0, -1, 0.9, -1.0), 0.3, 1e-12);  // bisection to the cap
}

// halve_on_sign keeps the crossing between a and b (either order, either sign at a), narrows it to
// neighbouring doubles when every sign is placed, stops at the first undecided midpoint (returned,
// the bracket as it was before it) and within its halving count.
TEST(HalveOnSign, NarrowsToNeighbouringDoublesAndStopsWhereTheSignIsUnplaced) {
    const double root = 1.0 / 3.0;
    auto sign = [&](double x) { return x < root ? -1 : 1; };  // the crossing just below the double root
    for (const int sa : {-1, 1}) {
        double a = sa < 0 ? 0.0 : 1.0, b = sa < 0 ? 1.0 : 0.0;
        const double m = halve_on_sign(a, b, sa, 200, sign);  // sa = +1: a = 1, where the sign is +1
        EXPECT_FALSE(m == m);  // every sign placed
        const double lo = std::min(a, b), hi = std::max(a, b);
        EXPECT_LT(lo, root);
        EXPECT_EQ(hi, root);
        EXPECT_EQ(std::nextafter(lo, 1.0), hi);
    }
    // A band of undecided signs about the root: stops at its first midpoint inside it.
    auto fuzzy = [&](double x) { return std::fabs(x - root) < 1e-3 ? 0 : (x < root ? -1 : 1); };
    double a = 0.0, b = 1.0;
    const double m = halve_on_sign(a, b, -1, 200, fuzzy);
    EXPECT_LT(std::fabs(m - root), 1e-3);
    EXPECT_EQ(m, 0.5 * (a + b));
    EXPECT_LT(a, root);
    EXPECT_GT(b, root);
    // The halving count bounds the work: 3 halvings leave a bracket of 1/8.
    a = 0.0, b = 1.0;
    int calls = 0;
    halve_on_sign(a, b, -1, 3, [&](double x) { ++calls; return sign(x); });
    EXPECT_EQ(calls, 3);
    EXPECT_EQ(b - a, 0.125);
    EXPECT_LT(a, root);
    EXPECT_GT(b, root);
}

// SmallVec keeps every element past its inline room (a dropped interval would be a missed hit),
// through copies, moves and a push of one of its own elements at the moment it spills.
TEST(SmallVec, SpillsToTheHeapAndKeepsEverything) {
    SmallVec<int, 4> v;
    for (int i = 0; i < 4; ++i) v.push_back(i);
    EXPECT_TRUE(v.full());
    EXPECT_FALSE(v.spilled());
    v.push_back(v[0]);  // the element pushed lives in the inline room being left
    for (int i = 5; i < 100; ++i) v.push_back(i);
    EXPECT_TRUE(v.spilled());
    ASSERT_EQ(v.size(), 100);
    EXPECT_EQ(v[4], 0);
    for (int i = 5; i < 100; ++i) EXPECT_EQ(v[i], i);

    SmallVec<int, 4> copy(v);
    ASSERT_EQ(copy.size(), 100);
    EXPECT_TRUE(std::equal(copy.begin(), copy.end(), v.begin()));
    SmallVec<int, 4> moved(std::move(copy));
    ASSERT_EQ(moved.size(), 100);
    EXPECT_EQ(moved[99], 99);
    EXPECT_TRUE(copy.empty());  // NOLINT(bugprone-use-after-move): a moved-from SmallVec is empty
    copy.push_back(7);          // and usable
    EXPECT_EQ(copy[0], 7);

    SmallVec<int, 4> small;
    small.push_back(1);
    small = v;  // inline <- spilled
    ASSERT_EQ(small.size(), 100);
    v = SmallVec<int, 4>{};  // spilled <- empty: back to the inline room
    EXPECT_TRUE(v.empty());
    EXPECT_FALSE(v.spilled());
    small.truncate(3);
    ASSERT_EQ(small.size(), 3);
    EXPECT_EQ(small[2], 2);
    small = small;  // NOLINT: self-assignment keeps the contents
    EXPECT_EQ(small.size(), 3);
}

// A root list does not spill: past its room the last root coarsens into a cluster that covers
// every later one, so no root is lost either.
TEST(SmallVec, RootListCoarsensInsteadOfGrowing) {
    RootList<3> r;
    for (int i = 0; i < 10; ++i) r.add({0.1 * i, 0.1 * i, false});
    ASSERT_EQ(r.size(), 3);
    EXPECT_FALSE(r.spilled());
    EXPECT_TRUE(r[2].cluster);
    EXPECT_DOUBLE_EQ(r[2].lo, 0.2);
    EXPECT_DOUBLE_EQ(r[2].hi, 0.9);
}

// max_abs_coeff works on the bits of |c_i|: the largest magnitude, infinity as the largest
// number, NaN (anywhere) above all.
TEST(Bernstein, MaxAbsCoeff) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ((Bernstein<3>{{-0.0, 0.0, -0.0, 0.0}}.max_abs_coeff()), 0.0);
    EXPECT_EQ((Bernstein<3>{{1.0, -3.5, 2.0, 1e-300}}.max_abs_coeff()), 3.5);
    EXPECT_EQ((Bernstein<3>{{5e-324, -5e-324, 0.0, 0.0}}.max_abs_coeff()), 5e-324);
    EXPECT_EQ((Bernstein<3>{{1.0, -inf, 2.0, 0.0}}.max_abs_coeff()), inf);
    EXPECT_TRUE(std::isnan(Bernstein<3>{{1.0, -inf, nan, 0.0}}.max_abs_coeff()));
    EXPECT_TRUE(std::isnan(Bernstein<3>{{-nan, 1.0, 2.0, 3.0}}.max_abs_coeff()));
    EXPECT_TRUE(std::isnan(Bernstein<3>{{0.0, 1.0, 2.0, nan}}.max_abs_coeff()));
}

TEST(Bernstein, JetMatchesTheDerivatives) {
    const Bernstein<3> f{{0.3, -1.2, 2.5, 0.7}};
    const Bernstein<6> g{{1.0, -2.0, 0.5, 3.0, -1.5, 0.25, 2.0}};
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
        const auto jf = f.jet(u);
        EXPECT_NEAR(jf.value, f(u), 1e-14);
        EXPECT_NEAR(jf.d1, f.derivative()(u), 1e-13);
        EXPECT_NEAR(jf.d2, f.derivative().derivative()(u), 1e-12);
        const auto jg = g.jet(u);
        EXPECT_NEAR(jg.value, g(u), 1e-14);
        EXPECT_NEAR(jg.d1, g.derivative()(u), 1e-12);
        EXPECT_NEAR(jg.d2, g.derivative().derivative()(u), 1e-11);
    }
}
