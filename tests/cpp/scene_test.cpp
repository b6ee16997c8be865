// Scene storage: segments whose values are all floats are held in float, losslessly; anything
// else stays in double. The quick-reject capsules hold both solids. (Traversal against brute
// force is tested in bvh_test.cpp.)
#include "hairline/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace hairline;

namespace {

// Curly tapered strands of 4 segments each, every value rounded to float (as a hair file gives
// them), side by side along x.
std::vector<Segment> float_strands(std::mt19937_64& rng, int n_strands, std::vector<std::int32_t>& ids) {
    std::uniform_real_distribution<double> U(-1, 1);
    // Multiples of 2^-18 below 32 in magnitude: 23 significant bits at most, so floats exactly
    // (built without a float cast, which GCC 12 -O2 was seen to drop in this loop).
    auto f = [](double v) { return std::ldexp(std::round(std::ldexp(v, 18)), -18); };
    std::vector<Segment> segs;
    for (int s = 0; s < n_strands; ++s) {
        Vec3 p{0.3 * s + 0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng)};
        for (int k = 0; k < 4; ++k) {
            Segment g;
            for (int i = 0; i < 4; ++i) {
                g.p[i] = {f(p.x + 0.1 * U(rng)), f(p.y + 0.1 * U(rng)), f(p.z + 0.25 * i)};
                g.r[i] = f(0.02 * (1.0 - 0.05 * (4 * k + i)));
            }
            if (!segs.empty() && ids.back() == s) {  // joined to the previous segment
                g.p[0] = segs.back().p[3];
                g.r[0] = segs.back().r[3];
            }
            p.z += 1.0;
            segs.push_back(g);
            ids.push_back(s);
        }
    }
    return segs;
}

}  // namespace

TEST(SceneStorage, FloatValuesAreKeptInFloatExactly) {
    std::mt19937_64 rng(7);
    std::vector<std::int32_t> ids;
    const std::vector<Segment> segs = float_strands(rng, 20, ids);
    const Scene sc(segs, ids, Solid::disc, Caps::open);
    EXPECT_TRUE(sc.segments_in_float());
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const Segment g = sc.segment(i);
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(g.p[k].x, segs[i].p[k].x);
            EXPECT_EQ(g.p[k].y, segs[i].p[k].y);
            EXPECT_EQ(g.p[k].z, segs[i].p[k].z);
            EXPECT_EQ(g.r[k], segs[i].r[k]);
        }
    }
    // One value that is not a float keeps the whole scene in double, and costs 64 bytes more per
    // segment; the answers are the same either way.
    std::vector<Segment> nudged = segs;
    nudged[5].p[2].x += 1e-12;
    const Scene sd(nudged, ids, Solid::disc, Caps::open);
    EXPECT_FALSE(sd.segments_in_float());
    EXPECT_EQ(sd.segment(5).p[2].x, nudged[5].p[2].x);
    EXPECT_EQ(sd.memory_bytes() - sc.memory_bytes(), segs.size() * (sizeof(Segment) - 64));

    std::uniform_real_distribution<double> U(-1, 1);
    int hits = 0;
    for (int r = 0; r < 400; ++r) {
        const Vec3 target{0.3 * 20 * 0.5 * (U(rng) + 1), 0.1 * U(rng), 2.0 + 2.0 * U(rng)};
        const Vec3 o{target.x + 0.2 * U(rng), 5.0, target.z + 0.2 * U(rng)};
        const Ray ray{o, target - o};
        const auto a = sc.first_hit(ray), b = sc.first_hit_reference(ray);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
        if (a) {
            ++hits;
            EXPECT_EQ(a->t, b->t);
            EXPECT_EQ(a->segment, b->segment);
        }
        EXPECT_EQ(sc.any_hit(ray), a.has_value());
    }
    EXPECT_GT(hits, 20);
}

// The segment-to-strand index against the runs it was built from: runs of 1 to 150 segments (so
// words with no start, one, and many), ending on and off a word boundary.
TEST(SceneStorage, StrandIndexMatchesTheRuns) {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 40; ++trial) {
        std::uniform_int_distribution<int> len(1, trial % 2 ? 3 : 150);
        std::vector<std::uint32_t> begins, expected;
        const std::size_t n = 64 * (1 + trial % 5) + (trial % 3 == 0 ? 0 : 1 + trial);
        while (expected.size() < n) {
            begins.push_back(static_cast<std::uint32_t>(expected.size()));
            for (int k = len(rng); k > 0 && expected.size() < n; --k)
                expected.push_back(static_cast<std::uint32_t>(begins.size() - 1));
        }
        StrandIndex index;
        index.build(begins, n);
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(index(static_cast<std::uint32_t>(i)), expected[i]) << "trial " << trial << " segment " << i;
        EXPECT_EQ(index.memory_bytes(), (n + 63) / 64 * 16);
    }
    // Through the scene: strand ids as given, per segment.
    std::vector<std::int32_t> ids;
    const std::vector<Segment> segs = float_strands(rng, 40, ids);  // 160 segments, 4 per strand
    const Scene sc(segs, ids, Solid::disc, Caps::open);
    for (std::size_t i = 0; i < segs.size(); ++i) EXPECT_EQ(sc.strand_id(i), ids[i]) << "segment " << i;
}

TEST(SceneStorage, WhatCountsAsAFloat) {
    EXPECT_TRUE(SegmentStore::fits(0.0));
    EXPECT_TRUE(SegmentStore::fits(-0.0));
    EXPECT_TRUE(SegmentStore::fits(1.0));
    EXPECT_TRUE(SegmentStore::fits(static_cast<double>(0.1f)));
    EXPECT_TRUE(SegmentStore::fits(FLT_MAX));
    EXPECT_TRUE(SegmentStore::fits(-FLT_MIN));
    EXPECT_TRUE(SegmentStore::fits(16777215.0));    // 2^24 - 1: 24 bits
    EXPECT_FALSE(SegmentStore::fits(16777217.0));   // 2^24 + 1: 25 bits
    EXPECT_FALSE(SegmentStore::fits(0.1));
    EXPECT_FALSE(SegmentStore::fits(1.0 + 0x1p-30));
    EXPECT_FALSE(SegmentStore::fits(1e39));
    EXPECT_FALSE(SegmentStore::fits(1e-39));  // a float subnormal: kept in double (lossless too)
    EXPECT_FALSE(SegmentStore::fits(std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(SegmentStore::fits(std::nan("")));
}

TEST(SceneStorage, NonFiniteValuesAreStillRejected) {
    std::mt19937_64 rng(8);
    std::vector<std::int32_t> ids;
    std::vector<Segment> segs = float_strands(rng, 2, ids);
    segs[3].r[1] = std::numeric_limits<double>::infinity();  // a float too: must not slip through
    EXPECT_THROW(Scene(segs, ids, Solid::round, Caps::closed), std::invalid_argument);
}

// Every ball of a segment (centre p(u), radius r(u): it holds the disc of u too) lies inside its
// capsule: the centre's distance from the capsule's chord plus r(u) is at most the reach. Over
// straight, bent (to one side: the moved chord; S-shaped), tapered, thick, tiny, far and
// degenerate (P0 == P1, a single point, zero radius) segments, at 4097 values of u each.
TEST(SceneCapsule, HoldsEveryBallOfTheSegment) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    auto dist_to_chord = [](const Vec3& p, const Vec3& a, const Vec3& b) {
        const Vec3 ab = b - a;
        const double l2 = dot(ab, ab);
        const double u = l2 > 0.0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
        return length(p - (a + u * ab));
    };
    int moved = 0, cases = 0;
    for (int n = 0; n < 600; ++n) {
        const int kind = n % 6;
        const double scale = kind == 4 ? 1e-4 : 1.0;
        const Vec3 origin = kind == 5 ? Vec3{1e4, -3e3, 2e4} : Vec3{U(rng), U(rng), U(rng)};
        Segment s;
        const Vec3 dir{U(rng), U(rng), U(rng)};
        const Vec3 side{U(rng), U(rng), U(rng)};
        for (int i = 0; i < 4; ++i) {
            const double t = i / 3.0;
            Vec3 bend{0, 0, 0};
            if (kind == 1 || kind == 4 || kind == 5) bend = (i == 1 || i == 2 ? 0.6 : 0.0) * side;  // to one side
            if (kind == 2) bend = (i == 1 ? 0.5 : (i == 2 ? -0.5 : 0.0)) * side;                   // S-shaped
            if (kind == 3) bend = 0.3 * Vec3{U(rng), U(rng), U(rng)};                                // anywhere
            s.p[i] = origin + scale * (t * dir + bend);
            s.r[i] = scale * (n % 3 == 0 ? 0.05 : 0.3 * (1.0 - 0.3 * i));  // thick, tapered
        }
        if (n % 50 == 7) s.p[1] = s.p[0];                             // zero tangent at an end
        if (n % 50 == 17) s.p = {s.p[0], s.p[0], s.p[0], s.p[0]};     // a single point
        if (n % 50 == 27) s.r = {0.1 * scale, 0.0, 0.0, 0.0};          // a tip
        const Scene::CapsuleView c = Scene::capsule(s);
        const Vec3 chord = s.p[3] - s.p[0];
        moved += length((c.p0 - s.p[0])) > 1e-6 * (length(chord) + scale);
        ++cases;
        for (int k = 0; k <= 4096; ++k) {
            const double u = k / 4096.0;
            const double need = dist_to_chord(s.point(u), c.p0, c.p3) + std::max(0.0, s.radius(u));
            ASSERT_LE(need, c.reach) << "case " << n << " u = " << u;
        }
    }
    // The moved chord is taken for the bent-to-one-side kinds (most of three in six).
    EXPECT_GT(moved, cases / 4);
}
