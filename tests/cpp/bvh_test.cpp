// Scenes and their BVH, against brute force over every segment.
//
// The brute force here is written from the definitions (SOLIDS.md and scene.hpp's header): per
// strand, every segment's intervals (inner joints closed, the strand's caps at its ends) merged
// with the joint gap, crossings counted from tmin + gap(tmin); it shares no code with the scene
// beyond the per-segment solvers and the two gap constants.
#include "hairline/scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "hairline/basis.hpp"

using namespace hairline;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kScale = 4;  // the sanitizer build is ~10x slower: fewer rays, same coverage
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kScale = 4;
#else
constexpr int kScale = 1;
#endif
#else
constexpr int kScale = 1;
#endif

struct Strands {
    std::vector<Segment> segs;
    std::vector<std::int32_t> ids;
};

// Random-walk strands converted to Bezier segments in the given basis. Radii taper linearly
// (a linear radius converts exactly, so r(u) stays >= 0).
Strands random_strands(std::mt19937_64& rng, int n_strands, Basis basis, double spread = 2.0) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::normal_distribution<double> N(0.0, 1.0);
    Strands out;
    for (int s = 0; s < n_strands; ++s) {
        const int nv = basis == Basis::bezier ? 3 * (2 + static_cast<int>(rng() % 3)) + 1 : 4 + static_cast<int>(rng() % 6);
        std::vector<Vec3> v(nv);
        std::vector<double> r(nv);
        Vec3 p{spread * U(rng), spread * U(rng), spread * U(rng)};
        Vec3 dir = normalize(Vec3{N(rng), N(rng), N(rng)});
        const double r0 = 0.03 + 0.07 * (0.5 + 0.5 * U(rng));
        for (int k = 0; k < nv; ++k) {
            v[k] = p;
            r[k] = r0 * (1.0 - 0.6 * k / (nv - 1));
            dir = normalize(dir + 0.5 * Vec3{N(rng), N(rng), N(rng)});
            p += (0.3 + 0.2 * (0.5 + 0.5 * U(rng))) * dir;
        }
        const int cnt = segment_count(basis, nv);
        for (int k = 0; k < cnt; ++k) {
            out.segs.push_back(strand_segment(basis, v.data(), r.data(), nv, k));
            out.ids.push_back(1000 + 7 * s);  // ids as given are reported, not strand indices
        }
    }
    return out;
}

// A minimal HAIR reader (format in /work/shared/data/README.md): strands of float points,
// thickness (a diameter) per point or the header default.
bool load_hair(const std::string& path, std::vector<std::vector<Vec3>>& pts, std::vector<std::vector<double>>& rad) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    std::vector<char> d((std::istreambuf_iterator<char>(f)), {});
    if (d.size() < 128 || std::memcmp(d.data(), "HAIR", 4) != 0) return false;
    auto u32 = [&](std::size_t off) {
        std::uint32_t x;
        std::memcpy(&x, d.data() + off, 4);
        return x;
    };
    auto f32 = [&](std::size_t off) {
        float x;
        std::memcpy(&x, d.data() + off, 4);
        return x;
    };
    const std::uint32_t hc = u32(4), pc = u32(8), flags = u32(12), dseg = u32(16);
    const float dthick = f32(20);
    std::size_t off = 128;
    std::vector<std::uint32_t> segs(hc, dseg);
    if (flags & 1) {
        for (std::uint32_t i = 0; i < hc; ++i) {
            std::uint16_t s;
            std::memcpy(&s, d.data() + off + 2 * i, 2);
            segs[i] = s;
        }
        off += 2 * hc;
    }
    if (!(flags & 2)) return false;
    const std::size_t p_off = off;
    off += 12 * static_cast<std::size_t>(pc);
    const bool has_thick = flags & 4;
    std::size_t k = 0;
    for (std::uint32_t i = 0; i < hc; ++i) {
        pts.emplace_back();
        rad.emplace_back();
        for (std::uint32_t j = 0; j <= segs[i]; ++j, ++k) {
            pts.back().push_back({f32(p_off + 12 * k), f32(p_off + 12 * k + 4), f32(p_off + 12 * k + 8)});
            rad.back().push_back(0.5 * (has_thick ? f32(off + 4 * k) : dthick));
        }
    }
    return k == pc;
}

// ---- brute force from the definitions ------------------------------------------------------

struct Brute {
    const Strands& st;
    Solid solid;
    Caps caps;
    std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end) per strand

    Brute(const Strands& s, Solid so, Caps c) : st(s), solid(so), caps(c) {
        for (std::size_t i = 0; i < s.segs.size(); ++i) {
            if (runs.empty() || (s.ids.empty() ? true : s.ids[i] != s.ids[runs.back().first])) runs.push_back({i, i});
            runs.back().second = i + 1;
        }
    }

    double rmax(std::size_t run) const {
        double m = 0.0;
        for (std::size_t j = runs[run].first; j < runs[run].second; ++j) m = std::max(m, st.segs[j].max_radius());
        return m;
    }
    // max(kJointGapRadius rmax / |d|, kJointGapUlps eps (|t| + |o|max / |d|)), as documented.
    double gap(std::size_t run, const Ray& ray, double t) const {
        const double dl = scaled_length(ray.d);
        const double g = scene_knobs::kJointGapRadius * rmax(run) / dl;
        const double omax = std::max({std::fabs(ray.o.x), std::fabs(ray.o.y), std::fabs(ray.o.z)});
        return std::isfinite(t) ? std::max(g, scene_knobs::kJointGapUlps * DBL_EPSILON * (std::fabs(t) + omax / dl)) : g;
    }
    Caps seg_caps(std::size_t run, std::size_t j) const {
        const bool start = j == runs[run].first ? has_cap(caps, 0) : true;
        const bool end = j + 1 == runs[run].second ? has_cap(caps, 1) : true;
        return static_cast<Caps>((start ? 1 : 0) | (end ? 2 : 0));
    }
    // The strand's merged intervals, in ray t.
    std::vector<Interval> merged(std::size_t run, const Ray& ray) const {
        std::vector<Interval> v;
        for (std::size_t j = runs[run].first; j < runs[run].second; ++j) {
            IntervalList<32> l;
            if (solid == Solid::round) round::append_intervals(st.segs[j], ray, static_cast<std::int32_t>(j), l);
            else disc::append_intervals(st.segs[j], ray, seg_caps(run, j), static_cast<std::int32_t>(j), l);
            v.insert(v.end(), l.begin(), l.end());
        }
        std::stable_sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return a.lo.s < b.lo.s; });
        std::vector<Interval> out;
        for (const Interval& iv : v) {
            if (!out.empty() && iv.lo.s <= out.back().hi.s + gap(run, ray, out.back().hi.s)) {
                if (iv.hi.s > out.back().hi.s) out.back().hi = iv.hi;
            } else {
                out.push_back(iv);
            }
        }
        return out;
    }
    double start(std::size_t run, const Ray& ray) const { return ray.tmin + gap(run, ray, ray.tmin); }

    // Every crossing in range, per strand: (t, segment, entering).
    struct X {
        double t;
        std::int32_t seg;
        bool entering;
    };
    std::vector<X> crossings(std::size_t run, const Ray& ray) const {
        std::vector<X> out;
        const double t0 = start(run, ray);
        for (const Interval& iv : merged(run, ray)) {
            if (iv.lo.reportable && iv.lo.s >= t0 && iv.lo.s <= ray.tmax) out.push_back({iv.lo.s, iv.lo.tag, true});
            if (iv.hi.reportable && iv.hi.s >= t0 && iv.hi.s <= ray.tmax) out.push_back({iv.hi.s, iv.hi.tag, false});
        }
        return out;
    }
    // First crossing of each strand that has one.
    std::vector<X> firsts(const Ray& ray) const {
        std::vector<X> out;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const auto c = crossings(r, ray);
            if (!c.empty()) out.push_back(c.front());
        }
        return out;
    }
    bool any(const Ray& ray) const {
        const bool closed = solid == Solid::round || caps == Caps::closed;
        if (!closed) return !firsts(ray).empty();
        for (std::size_t r = 0; r < runs.size(); ++r) {
            Ray rr = ray;
            rr.tmin = start(r, ray);
            if (!(rr.tmin <= rr.tmax)) continue;
            for (std::size_t j = runs[r].first; j < runs[r].second; ++j)
                if (solid == Solid::round ? round::any_hit(st.segs[j], rr) : disc::any_hit(st.segs[j], rr, Caps::closed))
                    return true;
        }
        return false;
    }
    std::vector<X> all(const Ray& ray) const {
        std::vector<X> out;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            const auto c = crossings(r, ray);
            out.insert(out.end(), c.begin(), c.end());
        }
        std::stable_sort(out.begin(), out.end(), [](const X& a, const X& b) { return a.t < b.t; });
        return out;
    }
};

bool close_t(double a, double b) { return a == b || std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b)); }

// ---- rays ---------------------------------------------------------------------------------

Vec3 random_dir(std::mt19937_64& rng, bool axis_snap) {
    std::normal_distribution<double> N(0.0, 1.0);
    if (axis_snap) {
        Vec3 d{};
        const int k = static_cast<int>(rng() % 3);
        (k == 0 ? d.x : k == 1 ? d.y : d.z) = (rng() & 1) ? 1.0 : -1.0;
        if (rng() & 1) (k == 0 ? d.y : d.x) = 0.3;  // two zero components or one
        return d;
    }
    return normalize(Vec3{N(rng), N(rng), N(rng)});
}

// A mix: aimed at the solids (hits and near misses), random, from inside a strand, secondary
// rays from hit points (into the strand and away from it), and clipped [tmin, tmax].
std::vector<Ray> ray_mix(std::mt19937_64& rng, const Strands& s, const Scene& sc, int n) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Box3f b = sc.bounds();
    const Vec3 lo{b.lo[0], b.lo[1], b.lo[2]}, hi{b.hi[0], b.hi[1], b.hi[2]};
    const double diag = length(hi - lo);
    std::vector<Ray> rays;
    auto aimed = [&](double spread) {
        const Segment& g = s.segs[rng() % s.segs.size()];
        const double u = U(rng);
        const Vec3 target = g.point(u) + spread * g.radius(u) * random_dir(rng, false) * U(rng);
        const Vec3 d = random_dir(rng, U(rng) < 0.1) * (0.5 + 2.0 * U(rng));  // |d| != 1 too
        return Ray{target - (diag / length(d)) * d, d};
    };
    while (static_cast<int>(rays.size()) < n) {
        const double k = U(rng);
        if (k < 0.35) {
            rays.push_back(aimed(1.5));
        } else if (k < 0.5) {
            const Vec3 o = lo + Vec3{U(rng) * (hi.x - lo.x), U(rng) * (hi.y - lo.y), U(rng) * (hi.z - lo.z)};
            rays.push_back({o, random_dir(rng, U(rng) < 0.2)});
        } else if (k < 0.65) {
            const Segment& g = s.segs[rng() % s.segs.size()];
            const double u = U(rng);
            rays.push_back({g.point(u) + 0.5 * g.radius(u) * U(rng) * random_dir(rng, false), random_dir(rng, false)});
        } else if (k < 0.85) {
            const Ray a = aimed(0.9);
            const auto h = sc.first_hit(a);
            if (!h) continue;
            const Vec3 p = a.o + h->t * a.d;
            // Into the strand (on along the ray) or away from it (mirrored about the normal).
            const Vec3 d = (rng() & 1) ? a.d : a.d - 2.0 * dot(a.d, h->normal) * h->normal;
            rays.push_back({p, d, 0.0});
        } else {
            Ray a = aimed(1.2);
            const double t_mid = diag / length(a.d);
            a.tmin = t_mid * (0.5 + U(rng));
            a.tmax = a.tmin + t_mid * U(rng);
            rays.push_back(a);
        }
    }
    return rays;
}

struct Config {
    Solid solid;
    Caps caps;
    const char* name;
};
const Config kConfigs[] = {{Solid::round, Caps::closed, "round"},
                           {Solid::disc, Caps::closed, "disc closed"},
                           {Solid::disc, Caps::open, "disc open"}};

// Every query of the scene against the brute force, on n rays. Returns the number of first hits.
int compare_all(const Strands& s, const Config& cfg, int n, std::uint64_t seed) {
    SCOPED_TRACE(cfg.name);
    std::mt19937_64 rng(seed);
    const Scene sc(s.segs, s.ids, cfg.solid, cfg.caps, 0);
    const Brute br(s, cfg.solid, cfg.caps);
    const std::vector<Ray> rays = ray_mix(rng, s, sc, n);
    int hits = 0, bad_first = 0, bad_any = 0, bad_all = 0;
    std::vector<SceneHit> all;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& r = rays[i];
        // first
        const auto h = sc.first_hit(r);
        const auto f = br.firsts(r);
        double best = kInfinity;
        for (const auto& x : f) best = std::min(best, x.t);
        if (h) {
            ++hits;
            bool ok = !f.empty() && close_t(h->t, best);
            // The reported segment must give a first crossing of its strand at that t (ties).
            bool seg_ok = false;
            for (const auto& x : f) seg_ok = seg_ok || (x.seg == h->segment && close_t(x.t, h->t));
            ok = ok && seg_ok && h->strand == s.ids[h->segment];
            if (!ok && ++bad_first <= 5)
                ADD_FAILURE() << "first_hit ray " << i << ": scene t " << h->t << " seg " << h->segment << ", brute t "
                              << best;
        } else if (!f.empty() && ++bad_first <= 5) {
            ADD_FAILURE() << "first_hit ray " << i << ": scene misses, brute t " << best;
        }
        // any
        const bool a = sc.any_hit(r);
        if (a != br.any(r) && ++bad_any <= 5) ADD_FAILURE() << "any_hit ray " << i << ": scene " << a;
        // A first hit implies occlusion.
        if (h && !a && ++bad_any <= 5) ADD_FAILURE() << "ray " << i << " has a first hit but any_hit is false";
        // all
        sc.all_crossings(r, all);
        const auto x = br.all(r);
        bool same = all.size() == x.size();
        for (std::size_t k = 0; same && k < x.size(); ++k)
            same = close_t(all[k].t, x[k].t) && all[k].entering == x[k].entering &&
                   (all[k].segment == x[k].seg || (k + 1 < x.size() && close_t(x[k].t, x[k + 1].t)) ||
                    (k > 0 && close_t(x[k].t, x[k - 1].t)));
        if (!same && ++bad_all <= 5)
            ADD_FAILURE() << "all_crossings ray " << i << ": scene " << all.size() << " crossings, brute " << x.size();
        // The first of all crossings is the first hit.
        if (h && (all.empty() || all[0].t != h->t) && ++bad_all <= 5)
            ADD_FAILURE() << "ray " << i << ": all_crossings does not start at first_hit";
        // The scene's own reference (no BVH) agrees exactly.
        const auto ref = sc.first_hit_reference(r);
        if (h.has_value() != ref.has_value() || (h && (h->t != ref->t || h->segment != ref->segment))) {
            if (++bad_first <= 5) ADD_FAILURE() << "ray " << i << ": first_hit differs from first_hit_reference";
        }
    }
    EXPECT_EQ(bad_first, 0);
    EXPECT_EQ(bad_any, 0);
    EXPECT_EQ(bad_all, 0);
    return hits;
}

Segment straight_piece(double x0, double x1, double r) {
    return {{Vec3{x0, 0, 0}, Vec3{x0 + (x1 - x0) / 3, 0, 0}, Vec3{x0 + 2 * (x1 - x0) / 3, 0, 0}, Vec3{x1, 0, 0}}, {r, r, r, r}};
}

// A straight strand along x from 0 to n, one unit piece per segment, radius r.
std::vector<Segment> straight_strand(int n, double r) {
    std::vector<Segment> segs;
    for (int k = 0; k < n; ++k) segs.push_back(straight_piece(k, k + 1, r));
    return segs;
}

}  // namespace

// ---- BVH ----------------------------------------------------------------------------------

TEST(Bvh, OutwardRoundingContainsTheDoubleBox) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> U(-1e4, 1e4);
    for (int i = 0; i < 10000; ++i) {
        const double x = U(rng) * std::pow(10.0, static_cast<int>(rng() % 12) - 6);
        EXPECT_LE(static_cast<double>(float_down(x)), x);
        EXPECT_GE(static_cast<double>(float_up(x)), x);
    }
    EXPECT_EQ(float_up(1e300), std::numeric_limits<float>::infinity());
    EXPECT_EQ(float_down(-1e300), -std::numeric_limits<float>::infinity());
    // The bit stepping is nextafter's: around 0, subnormals, powers of two, FLT_MAX and beyond.
    auto ref_down = [](double x) {
        float f = static_cast<float>(x);
        return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
    };
    auto ref_up = [](double x) {
        float f = static_cast<float>(x);
        return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
    };
    const double fmax = std::numeric_limits<float>::max(), dmin = std::numeric_limits<float>::denorm_min();
    std::vector<double> xs = {0.0, -0.0, 1e-50, -1e-50, dmin, -dmin, 0.5 * dmin, -1.5 * dmin, 1.0, -1.0, 1.0 + 1e-12,
                              -(1.0 + 1e-12), 1.0 - 1e-12, fmax, -fmax, fmax * (1 + 1e-12), -fmax * (1 + 1e-12), 1e39, -1e39};
    for (int i = 0; i < 10000; ++i) xs.push_back(U(rng) * std::pow(2.0, static_cast<int>(rng() % 300) - 160));
    for (const double x : xs) {
        EXPECT_EQ(std::bit_cast<std::uint32_t>(float_down(x)), std::bit_cast<std::uint32_t>(ref_down(x))) << x;
        EXPECT_EQ(std::bit_cast<std::uint32_t>(float_up(x)), std::bit_cast<std::uint32_t>(ref_up(x))) << x;
    }
}

TEST(Bvh, SlabTestHandlesZeroDirectionsAndOriginsOnPlanes) {
    Box3f b;
    for (int k = 0; k < 3; ++k) b.lo[k] = 0.0f, b.hi[k] = 1.0f;
    double tn;
    // Ray in the plane x = 0 (a face), d.x = 0: 0 * inf = NaN must not cull it.
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{0, 0.5, -1}, {0, 0, 1}}), 0.0, kInfinity, tn));
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{1, 0.5, -1}, {0, 0, 1}}), 0.0, kInfinity, tn));    // plane x = 1
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{1, 1, -1}, {-0.0, 0, 1}}), 0.0, kInfinity, tn));   // an edge, -0
    EXPECT_FALSE(slab_hit(b, RayBox(Ray{{1.0001, 0.5, -1}, {0, 0, 1}}), 0.0, kInfinity, tn));
    EXPECT_FALSE(slab_hit(b, RayBox(Ray{{0.5, 0.5, -1}, {0, 0, -1}}), 0.0, kInfinity, tn));  // points away
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{0.5, 0.5, 0.5}, {0, 0, -1}}), 0.0, kInfinity, tn));  // starts inside
    EXPECT_FALSE(slab_hit(b, RayBox(Ray{{0.5, 0.5, -1}, {0, 0, 1}}), 0.0, 0.99, tn));         // tmax short
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{0.5, 0.5, -1}, {0, 0, 1}}), 0.0, 1.0, tn));           // touches at tmax
    // Grazing along a face diagonal: the entry and exit coincide.
    EXPECT_TRUE(slab_hit(b, RayBox(Ray{{-1, 2, 0.5}, {1, -1, 0}}), 0.0, kInfinity, tn));
}

TEST(Bvh, TraversalFindsEveryBoxTheRayMeets) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> boxes(3000);
    for (Box3f& b : boxes) {
        const Vec3 c{10 * U(rng), 10 * U(rng), 10 * U(rng)};
        const Vec3 e{0.5 + U(rng) * 0.5, 0.5 + U(rng) * 0.5, std::fabs(U(rng)) * 0.1};
        b = outward_box(c - e, c + e);
    }
    boxes[7] = boxes[8];  // duplicates and a flat box
    boxes[9].hi[2] = boxes[9].lo[2];
    Bvh bvh;
    bvh.build(boxes, 0);
    for (int i = 0; i < 500 * 4 / kScale; ++i) {
        Ray r{{12 * U(rng), 12 * U(rng), 12 * U(rng)}, random_dir(rng, i % 5 == 0)};
        r.tmax = i % 3 == 0 ? 5.0 : kInfinity;
        const RayBox rb(r);
        std::vector<std::uint32_t> seen;
        bvh.traverse(rb, r.tmin, r.tmax, [&](std::uint32_t p) {
            seen.push_back(p);
            return true;
        });
        std::sort(seen.begin(), seen.end());
        EXPECT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << "a primitive visited twice";
        for (std::uint32_t p = 0; p < boxes.size(); ++p) {
            double tn;
            if (slab_hit(boxes[p], rb, r.tmin, r.tmax, tn)) {
                EXPECT_TRUE(std::binary_search(seen.begin(), seen.end(), p)) << "ray " << i << " missed box " << p;
            }
        }
    }
}

// Builds the tree over boxes once per thread count and expects them identical, byte for byte
// (nodes, references, memory); returns them in that order.
static std::vector<Bvh> expect_same_trees(const std::vector<Box3f>& boxes, std::initializer_list<int> threads) {
    std::vector<Bvh> trees;
    for (const int t : threads) {
        trees.emplace_back();
        trees.back().build(boxes, t);
    }
    const Bvh& a = trees.front();
    for (const Bvh& b : trees) {
        EXPECT_EQ(a.node_count(), b.node_count());
        if (a.node_count() == b.node_count()) {
            EXPECT_EQ(std::memcmp(&a.node(0), &b.node(0), a.node_count() * sizeof(BvhNode)), 0);
        }
        EXPECT_EQ(a.refs(), b.refs());
        EXPECT_EQ(a.memory_bytes(), b.memory_bytes());
    }
    return trees;
}

TEST(Bvh, ShapeDoesNotDependOnThreads) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> boxes(70000);  // above the parallel binning threshold
    for (Box3f& b : boxes) {
        const Vec3 c{100 * U(rng), 100 * U(rng), U(rng)};
        b = outward_box(c - Vec3{0.1, 0.1, 0.1}, c + Vec3{0.1, 0.2, 0.3});
    }
    expect_same_trees(boxes, {1, 0, 3});
}

TEST(Bvh, DegenerateInputs) {
    Bvh empty;
    empty.build({}, 0);
    int visits = 0;
    empty.traverse(RayBox(Ray{{0, 0, 0}, {1, 0, 0}}), 0.0, kInfinity, [&](std::uint32_t) { return ++visits, true; });
    EXPECT_EQ(visits, 0);
    // Identical boxes cannot be binned apart: they are halved by order, with small leaves.
    std::vector<Box3f> same(1000, outward_box({0, 0, 0}, {1, 1, 1}));
    Bvh b;
    b.build(same, 0);
    std::vector<int> count(1000);
    b.traverse(RayBox(Ray{{0.5, 0.5, -1}, {0, 0, 1}}), 0.0, kInfinity, [&](std::uint32_t p) { return ++count[p], true; });
    for (int c : count) EXPECT_EQ(c, 1);
    for (std::size_t i = 0; i < b.node_count(); ++i)
        for (int j = 0; j < BvhNode::kWidth; ++j) EXPECT_LE(b.node(i).count[j], static_cast<std::uint32_t>(bvh_knobs::kMaxLeafSize));
    // Fewer boxes than one leaf holds: the root is a leaf, the wide root has one lane.
    Bvh small;
    small.build(std::vector<Box3f>(3, outward_box({0, 0, 0}, {1, 1, 1})), 0);
    EXPECT_EQ(small.node_count(), 1u);
    std::vector<int> small_count(3);
    small.traverse(RayBox(Ray{{0.5, 0.5, -1}, {0, 0, 1}}), 0.0, kInfinity, [&](std::uint32_t p) { return ++small_count[p], true; });
    for (int c : small_count) EXPECT_EQ(c, 1);
    small.traverse(RayBox(Ray{{0.5, 0.5, -1}, {0, 0, -1}}), 0.0, kInfinity, [&](std::uint32_t) { return ++visits, true; });
    EXPECT_EQ(visits, 0);
}

namespace {

// A box that, per axis, is a random float interval near c of size up to ext, some of them flat.
Box3f random_box(std::mt19937_64& rng, const Vec3& c, double ext) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Vec3 lo = c, hi = c;
    for (int k = 0; k < 3; ++k) {
        const double a = ext * U(rng), b = U(rng) < 0.05 ? 0.0 : ext * U(rng);
        (k == 0 ? lo.x : k == 1 ? lo.y : lo.z) -= a;
        (k == 0 ? hi.x : k == 1 ? hi.y : hi.z) += b;
    }
    return outward_box(lo, hi);
}

double box_coord(const Box3f& b, int k, bool hi) { return static_cast<double>(hi ? b.hi[k] : b.lo[k]); }

// Rays that stress the slab test around the boxes: aimed at a box's corner or a point on a face
// (grazing hits), with 0 direction components and the origin exactly on one of the box's planes,
// starting inside a box, with tmin > 0 and finite tmax.
Ray stress_ray(std::mt19937_64& rng, const std::vector<Box3f>& boxes, double reach) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const Box3f& b = boxes[rng() % boxes.size()];
    double target[3];
    const int kind = static_cast<int>(rng() % 4);
    for (int k = 0; k < 3; ++k) {
        const double lo = box_coord(b, k, false), hi = box_coord(b, k, true);
        // 0: a corner; 1: a point on a face; 2: inside; 3: just outside (a near miss)
        const bool side = rng() & 1;
        if (kind == 0 || (kind == 1 && k == 0))
            target[k] = side ? hi : lo;
        else if (kind == 3 && k == 0)
            target[k] = side ? std::nextafter(hi, kInfinity) : std::nextafter(lo, -kInfinity);
        else
            target[k] = lo + (hi - lo) * U(rng);
    }
    Vec3 d = random_dir(rng, U(rng) < 0.3) * (0.25 + 4.0 * U(rng));
    const double dist = reach * U(rng);
    Ray r{{target[0] - dist * d.x, target[1] - dist * d.y, target[2] - dist * d.z}, d};
    // With a 0 component the origin keeps the target's coordinate: often exactly on a plane.
    if (U(rng) < 0.2) {
        const int k = static_cast<int>(rng() % 3);
        (k == 0 ? r.d.x : k == 1 ? r.d.y : r.d.z) = U(rng) < 0.5 ? 0.0 : -0.0;
        (k == 0 ? r.o.x : k == 1 ? r.o.y : r.o.z) = box_coord(b, k, rng() & 1);
        if (length(r.d) == 0.0) r.d.x = 1.0;
    }
    const double len = dist;  // t of the target
    switch (rng() % 4) {
        case 0: break;
        case 1: r.tmin = len * U(rng); break;                      // tmin > 0, before the target
        case 2: r.tmax = len * (0.5 + U(rng)); break;               // may end before it
        default: r.tmin = len * U(rng) * 0.5, r.tmax = len; break;  // ends at it exactly
    }
    return r;
}

// Whether the ray meets the box for some t in [tmin, tmax], in long double without widening: on
// x86 its 64-bit significand errs far less than the few double ulps the traversal's double test
// widens by, so it stands for the exact answer. (The double slab_hit cannot be the reference: it
// widens too, so a box that the ray misses by less than that passes it, and a node's box around
// that box, rounded differently, may not.)
bool meets(const Box3f& b, const Ray& r, double tmax) {
    long double t0 = r.tmin, t1 = tmax;
    const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
    for (int k = 0; k < 3; ++k) {
        const long double lo = b.lo[k], hi = b.hi[k];
        if (d[k] == 0.0) {
            if (o[k] < lo || o[k] > hi) return false;
            continue;
        }
        long double a = (lo - o[k]) / d[k], c = (hi - o[k]) / d[k];
        if (d[k] < 0) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
    }
    return t0 <= t1;
}

// The traversal, float (where the ray allows) and double, against the exact per-box test; every
// visit at most once. Returns how many boxes the ray meets.
long check_traversal(const Bvh& bvh, const std::vector<Box3f>& boxes, const Ray& r, int ray_id) {
    const RayBox rb(r);
    long met = 0;
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::uint32_t> seen;
        auto visit = [&](std::uint32_t slot) {
            seen.push_back(bvh.refs()[slot]);
            return true;
        };
        if (pass == 0)
            bvh.traverse_slots(rb, r.tmin, r.tmax, visit);
        else
            bvh.traverse_slots_double(rb, r.tmin, r.tmax, visit);
        std::sort(seen.begin(), seen.end());
        EXPECT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << "a primitive visited twice";
        for (std::uint32_t p = 0; p < boxes.size(); ++p) {
            if (meets(boxes[p], r, r.tmax)) {
                met += pass == 0;
                EXPECT_TRUE(std::binary_search(seen.begin(), seen.end(), p))
                    << (pass ? "double" : "float") << " traversal: ray " << ray_id << " missed box " << p << " o=("
                    << r.o.x << "," << r.o.y << "," << r.o.z << ") d=(" << r.d.x << "," << r.d.y << "," << r.d.z
                    << ") t in [" << r.tmin << "," << r.tmax << "]";
            }
        }
    }
    return met;
}

// n random boxes of size up to `size` with centres in [-spread, spread]^3.
std::vector<Box3f> scattered_boxes(std::mt19937_64& rng, std::size_t n, double spread, double size) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> boxes(n);
    for (Box3f& b : boxes) b = random_box(rng, Vec3{spread * U(rng), spread * U(rng), spread * U(rng)}, size);
    return boxes;
}

// 3000 boxes of size up to 1e-4 with centres within 0.05 of c0 (a few float ulps wide far out).
std::vector<Box3f> tiny_boxes_near(std::mt19937_64& rng, const Vec3& c0) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> boxes(3000);
    for (Box3f& b : boxes) b = random_box(rng, c0 + Vec3{0.05 * U(rng), 0.05 * U(rng), 0.05 * U(rng)}, 1e-4);
    return boxes;
}

}  // namespace

TEST(Bvh, WideTraversalFindsGrazedBoxesZeroDirectionsAndPlaneOrigins) {
    std::mt19937_64 rng(17);
    const std::vector<Box3f> boxes = scattered_boxes(rng, 4000, 10.0, 0.5);
    Bvh bvh;
    bvh.build(boxes, 0);
    long met = 0;
    for (int i = 0; i < 3000 / kScale; ++i) met += check_traversal(bvh, boxes, stress_ray(rng, boxes, 30.0), i);
    EXPECT_GT(met, 3000 / kScale);  // the rays do meet boxes
}

TEST(Bvh, WideTraversalFarFromTheOriginWithTinyBoxes) {
    // Boxes of 1e-4 at 1e4 are a few float ulps (6e-4 there) wide: the origin's rounding to float
    // moves the ray by as much as the boxes are wide, which the per-ray pad has to absorb.
    for (const double far : {1e4, -3e4, 2e5}) {
        std::mt19937_64 rng(23);
        const std::vector<Box3f> boxes = tiny_boxes_near(rng, Vec3{far, -0.7 * far, 0.3 * far});
        Bvh bvh;
        bvh.build(boxes, 0);
        long met = 0;
        for (int i = 0; i < 2000 / kScale; ++i) met += check_traversal(bvh, boxes, stress_ray(rng, boxes, 0.1), i);
        EXPECT_GT(met, 500 / kScale);
    }
}

TEST(Bvh, WideTraversalOutsideTheFloatRangeFallsBackToDouble) {
    std::mt19937_64 rng(29);
    std::vector<Box3f> boxes = scattered_boxes(rng, 2000, 10.0, 0.5);
    Bvh bvh;
    bvh.build(boxes, 0);
    // Rays the float test cannot bound: a tiny (not 0) direction component (|1/d| > 2^60), a huge
    // one, an origin beyond 2^60.
    for (int i = 0; i < 600 / kScale; ++i) {
        Ray r = stress_ray(rng, boxes, 20.0);
        const int k = static_cast<int>(rng() % 3);
        double& dk = k == 0 ? r.d.x : k == 1 ? r.d.y : r.d.z;
        if (i % 3 == 0) dk = 1e-30 * (dk < 0 ? -1 : 1);
        if (i % 3 == 1) r.d = r.d * 1e25, r.tmin *= 1e-25, r.tmax *= 1e-25;
        EXPECT_FALSE(RayBox(r).fits_float && i % 3 != 2);
        check_traversal(bvh, boxes, r, i);
    }
    Ray far{{1e30, 0, 0}, {-1, 0.001, 0}};
    EXPECT_FALSE(RayBox(far).fits_float);
    check_traversal(bvh, boxes, far, -1);
    // A scene beyond it: every ray takes the double test.
    boxes[5] = outward_box({1e25, 0, 0}, {1e25 + 1e20, 1, 1});
    Bvh wide;
    wide.build(boxes, 0);
    for (int i = 0; i < 300 / kScale; ++i) check_traversal(wide, boxes, stress_ray(rng, boxes, 20.0), i);
    Ray to_far{{0, 0.5, 0.5}, {1, 0, 0}};
    check_traversal(wide, boxes, to_far, -2);
}

TEST(Bvh, WideTraversalWithAShrinkingTmaxVisitsEveryBoxBeforeIt) {
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::uniform_real_distribution<double> S(-1.0, 1.0);
    std::vector<Box3f> boxes(5000);
    for (Box3f& b : boxes) b = random_box(rng, Vec3{10 * S(rng), 10 * S(rng), 10 * S(rng)}, 0.6);
    Bvh bvh;
    bvh.build(boxes, 0);
    long culled = 0;
    for (int i = 0; i < 3000 / kScale; ++i) {
        const Ray r = stress_ray(rng, boxes, 30.0);
        const RayBox rb(r);
        double tmax = r.tmax;
        std::vector<std::uint32_t> seen;
        bvh.traverse_slots(rb, r.tmin, tmax, [&](std::uint32_t slot) {
            const std::uint32_t p = bvh.refs()[slot];
            seen.push_back(p);
            double tn;
            // As a first-hit query does: a "hit" inside the box lowers tmax to somewhere in it
            // (now and then exactly at its entry).
            if (slab_hit(boxes[p], rb, r.tmin, tmax, tn) && U(rng) < 0.3) {
                const double t_hit = U(rng) < 0.2 ? tn : tn + (tmax - tn) * U(rng) * 0.1;
                if (t_hit < tmax && std::isfinite(t_hit)) tmax = std::max(r.tmin, t_hit);
            }
            return true;
        });
        std::sort(seen.begin(), seen.end());
        for (std::uint32_t p = 0; p < boxes.size(); ++p) {
            double tn;
            const bool before = meets(boxes[p], r, tmax);
            const bool was_seen = std::binary_search(seen.begin(), seen.end(), p);
            if (before) {
                EXPECT_TRUE(was_seen) << "ray " << i << " culled box " << p << " that it meets before tmax " << tmax;
            }
            culled += !was_seen && slab_hit(boxes[p], rb, r.tmin, r.tmax, tn);
        }
    }
    EXPECT_GT(culled, 0);  // the lowered tmax did cull
}

// Packets of up to 8 rays, some of them rays the float test cannot take (they go one by one), each
// lane's visits against its own walk's: with tmax kept, every box the ray meets (exactly), and
// nearly the slots of its own walk (the lanes' slab tests are the single-ray float test's, lane by
// lane; but a walk enters its nearest child without asking its entry's lower bound against tmax,
// and culls the others on it when it pops them, so where a box's bound lies within the widening
// past tmax the two walks' nearest children decide whether it is visited); with tmax lowered on random "hits" and some lanes
// stopped, every box the ray meets before its final tmax seen, and nothing after a lane stops.
namespace {
void check_packets(const Bvh& bvh, const std::vector<Box3f>& boxes, std::mt19937_64& rng, double reach, int packets,
                   bool unfit) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    constexpr int P = Bvh::kPacket;
    long culled = 0, met = 0, differ = 0, differ_unordered = 0, total = 0;
    for (int n = 0; n < packets; ++n) {
        const int lanes = 1 + static_cast<int>(rng() % P);
        Ray rays[P];
        // Coherent packets (one origin, nearby directions) and scattered ones.
        const bool coherent = rng() & 1;
        for (int j = 0; j < lanes; ++j) {
            rays[j] = stress_ray(rng, boxes, reach);
            if (coherent && j > 0) {
                rays[j].o = rays[0].o;
                rays[j].d = rays[0].d + 0.01 * random_dir(rng, false) * length(rays[0].d);
                if (U(rng) < 0.2) rays[j].d.y = 0.0;
            }
            if (unfit && U(rng) < 0.15) rays[j].d.x = 1e-30;  // |1/d| beyond kFloatRange: walked alone
        }
        RayBox rb[P] = {RayBox(rays[0]), RayBox(rays[1 % lanes]), RayBox(rays[2 % lanes]), RayBox(rays[3 % lanes]),
                        RayBox(rays[4 % lanes]), RayBox(rays[5 % lanes]), RayBox(rays[6 % lanes]), RayBox(rays[7 % lanes])};
        const RayBox* rbp[P];
        double tmin[P], tmax[P];
        const double* tmaxp[P];
        for (int j = 0; j < P; ++j) rbp[j] = &rb[j], tmin[j] = rays[j % lanes].tmin, tmax[j] = rays[j % lanes].tmax, tmaxp[j] = &tmax[j];
        const unsigned mask = (1u << lanes) - 1u;
        // Kept tmax: the same slots as alone.
        std::vector<std::uint32_t> seen[P];
        bvh.traverse_packet(rbp, mask, tmin, tmaxp, [&](int j, std::uint32_t slot) {
            EXPECT_TRUE(j >= 0 && j < lanes);
            seen[j].push_back(slot);
            return true;
        });
        // Unordered (the all-crossings walk): the same slots, children as they lie.
        std::vector<std::uint32_t> seen_unordered[P];
        bvh.traverse_packet<false>(rbp, mask, tmin, tmaxp, [&](int j, std::uint32_t slot) {
            seen_unordered[j].push_back(slot);
            return true;
        });
        for (int j = 0; j < lanes; ++j) {
            std::vector<std::uint32_t> alone;
            bvh.traverse_slots(rb[j], rays[j].tmin, rays[j].tmax, [&](std::uint32_t slot) {
                alone.push_back(slot);
                return true;
            });
            std::sort(alone.begin(), alone.end());
            std::sort(seen[j].begin(), seen[j].end());
            EXPECT_TRUE(std::adjacent_find(seen[j].begin(), seen[j].end()) == seen[j].end()) << "a slot visited twice";
            // The unordered walk visits the same slots but where a box begins past tmax, inside
            // the tests' widening (a pending child's cull on pop depends on which were pushed).
            std::sort(seen_unordered[j].begin(), seen_unordered[j].end());
            EXPECT_TRUE(std::adjacent_find(seen_unordered[j].begin(), seen_unordered[j].end()) == seen_unordered[j].end());
            std::vector<std::uint32_t> reordered;
            std::set_symmetric_difference(seen[j].begin(), seen[j].end(), seen_unordered[j].begin(), seen_unordered[j].end(),
                                          std::back_inserter(reordered));
            for (std::uint32_t slot : reordered)
                EXPECT_FALSE(meets(boxes[bvh.refs()[slot]], rays[j], rays[j].tmax)) << "packet " << n << " lane " << j;
            differ_unordered += static_cast<long>(reordered.size());
            // Slots visited by one walk and not the other differ only by the cull on an entry's
            // lower bound (see above): a handful.
            std::vector<std::uint32_t> only;
            std::set_symmetric_difference(alone.begin(), alone.end(), seen[j].begin(), seen[j].end(), std::back_inserter(only));
            differ += static_cast<long>(only.size()), total += static_cast<long>(alone.size());
            for (std::uint32_t p = 0; p < boxes.size(); ++p) {
                if (!meets(boxes[p], rays[j], rays[j].tmax)) continue;
                ++met;
                const auto& refs = bvh.refs();
                bool found = false;
                for (std::uint32_t slot : seen[j]) found = found || refs[slot] == p;
                EXPECT_TRUE(found) << "packet " << n << " lane " << j << " missed box " << p;
            }
        }
        // Lowered tmax and stopped lanes.
        for (auto& v : seen) v.clear();
        bool stopped[P] = {};
        bvh.traverse_packet(rbp, mask, tmin, tmaxp, [&](int j, std::uint32_t slot) {
            EXPECT_FALSE(stopped[j]) << "a stopped lane was visited again";
            const std::uint32_t p = bvh.refs()[slot];
            seen[j].push_back(p);
            double tn;
            if (slab_hit(boxes[p], rb[j], tmin[j], tmax[j], tn) && U(rng) < 0.3) {
                const double t_hit = U(rng) < 0.2 ? tn : tn + (tmax[j] - tn) * U(rng) * 0.1;
                if (t_hit < tmax[j] && std::isfinite(t_hit)) tmax[j] = std::max(tmin[j], t_hit);
            }
            if (U(rng) < 0.01) stopped[j] = true;
            return !stopped[j];
        });
        for (int j = 0; j < lanes; ++j) {
            if (stopped[j]) continue;
            std::sort(seen[j].begin(), seen[j].end());
            for (std::uint32_t p = 0; p < boxes.size(); ++p) {
                double tn;
                const bool was_seen = std::binary_search(seen[j].begin(), seen[j].end(), p);
                if (meets(boxes[p], rays[j], tmax[j])) {
                    EXPECT_TRUE(was_seen) << "packet " << n << " lane " << j << " culled box " << p << " before tmax " << tmax[j];
                }
                culled += !was_seen && slab_hit(boxes[p], rb[j], rays[j].tmin, rays[j].tmax, tn);
            }
        }
    }
    EXPECT_GT(met, packets);         // the rays do meet boxes
    EXPECT_GT(culled, 0);            // the lowered tmax did cull
    EXPECT_LT(differ, total / 20);   // the packet walk is the rays' own walks, but for that cull
    EXPECT_LT(differ_unordered, total / 20);  // ... and so is the unordered one
}
}  // namespace

TEST(Bvh, PacketTraversalVisitsWhatEachRayVisitsAlone) {
    std::mt19937_64 rng(41);
    const std::vector<Box3f> boxes = scattered_boxes(rng, 4000, 10.0, 0.5);
    Bvh bvh;
    bvh.build(boxes, 0);
    check_packets(bvh, boxes, rng, 30.0, 600 / kScale, true);
}

TEST(Bvh, PacketTraversalFarFromTheOriginWithTinyBoxes) {
    std::mt19937_64 rng(43);
    const std::vector<Box3f> boxes = tiny_boxes_near(rng, Vec3{2e4, -1.4e4, 0.6e4});
    Bvh bvh;
    bvh.build(boxes, 0);
    check_packets(bvh, boxes, rng, 0.1, 400 / kScale, false);
}

TEST(Bvh, WideTreeAndVisitsDoNotDependOnThreads) {
    std::mt19937_64 rng(37);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> boxes(80000);  // above the parallel build and binning thresholds
    for (Box3f& b : boxes) b = random_box(rng, Vec3{50 * U(rng), 50 * U(rng), 5 * U(rng)}, 0.3);
    const std::vector<Bvh> trees = expect_same_trees(boxes, {1, 2, 4});
    const Bvh &a = trees[0], &c = trees[2];
    for (int i = 0; i < 200; ++i) {
        const Ray r = stress_ray(rng, boxes, 60.0);
        const RayBox rb(r);
        std::vector<std::uint32_t> va, vc;
        a.traverse(rb, r.tmin, r.tmax, [&](std::uint32_t p) { return va.push_back(p), true; });
        c.traverse(rb, r.tmin, r.tmax, [&](std::uint32_t p) { return vc.push_back(p), true; });
        EXPECT_EQ(va, vc);
    }
    // Every slot in exactly one leaf lane, leaves contiguous.
    std::vector<int> covered(boxes.size());
    for (std::size_t i = 0; i < a.node_count(); ++i)
        for (int j = 0; j < BvhNode::kWidth; ++j)
            if (a.node(i).count[j] > 0)
                for (std::uint32_t k = a.node(i).child[j]; k < a.node(i).child[j] + a.node(i).count[j]; ++k) ++covered[k];
    for (int n : covered) EXPECT_EQ(n, 1);
}

namespace {

// Every used lane's dequantised box contains every primitive box below it (so the exact child
// box, their union), and every plane is the float that double arithmetic gives (no rounding).
void check_lane_boxes(const Bvh& bvh, const std::vector<Box3f>& boxes, std::uint32_t node, std::vector<Box3f>& path) {
    const BvhNode& nd = bvh.node(node);
    for (int i = 0; i < BvhNode::kWidth; ++i) {
        if (!nd.used(i)) continue;
        const Box3f lb = nd.lane_box(i);
        for (int k = 0; k < 3; ++k) {
            if (std::isnan(nd.origin[k])) continue;
            for (int side = 0; side < 2; ++side) {
                ASSERT_EQ(static_cast<double>(nd.plane(k, side, i)),
                          static_cast<double>(nd.origin[k]) + nd.q[k][side][i] * static_cast<double>(nd.scale(k)));
            }
        }
        path.push_back(lb);
        if (nd.count[i] > 0) {
            for (std::uint32_t s = nd.child[i]; s < nd.child[i] + nd.count[i]; ++s) {
                const Box3f& b = boxes[bvh.refs()[s]];
                if (b.empty()) continue;
                for (const Box3f& e : path)
                    for (int k = 0; k < 3; ++k) {
                        ASSERT_LE(e.lo[k], b.lo[k]) << "node " << node << " lane " << i << " axis " << k;
                        ASSERT_GE(e.hi[k], b.hi[k]) << "node " << node << " lane " << i << " axis " << k;
                    }
            }
        } else {
            check_lane_boxes(bvh, boxes, nd.child[i], path);
        }
        path.pop_back();
    }
}

void check_lane_boxes(const Bvh& bvh, const std::vector<Box3f>& boxes) {
    std::vector<Box3f> path;
    if (!bvh.empty()) check_lane_boxes(bvh, boxes, 0, path);
}

// One quantised node over the given children: each lane contains its box, within one grid step
// per plane (the grid is as fine as the float spacing allows), and planes are exact floats.
void check_quantized(const std::vector<Box3f>& kids, bool expect_finite = true) {
    BvhNode nd{};
    quantize_node(nd, kids.data(), static_cast<int>(kids.size()));
    for (int i = 0; i < static_cast<int>(kids.size()); ++i) {
        ASSERT_TRUE(nd.used(i));
        const Box3f lb = nd.lane_box(i);
        for (int k = 0; k < 3; ++k) {
            if (kids[i].empty()) continue;
            EXPECT_LE(lb.lo[k], kids[i].lo[k]) << "lane " << i << " axis " << k;
            EXPECT_GE(lb.hi[k], kids[i].hi[k]) << "lane " << i << " axis " << k;
            if (std::isnan(nd.origin[k])) {
                EXPECT_FALSE(expect_finite) << "axis " << k << " has no grid";
                continue;
            }
            const double s = nd.scale(k), lo = nd.plane(k, 0, i), hi = nd.plane(k, 1, i);
            EXPECT_EQ(lo, static_cast<double>(nd.origin[k]) + nd.q[k][0][i] * s);
            EXPECT_EQ(hi, static_cast<double>(nd.origin[k]) + nd.q[k][1][i] * s);
            EXPECT_GT(lo + s, static_cast<double>(kids[i].lo[k])) << "lane " << i << " axis " << k << " not tight";
            EXPECT_LT(hi - s, static_cast<double>(kids[i].hi[k])) << "lane " << i << " axis " << k << " not tight";
        }
    }
    for (int i = static_cast<int>(kids.size()); i < BvhNode::kWidth; ++i) EXPECT_FALSE(nd.used(i));
}

Box3f box_of(double x0, double y0, double z0, double x1, double y1, double z1) { return outward_box({x0, y0, z0}, {x1, y1, z1}); }

}  // namespace

TEST(Bvh, QuantisedBoxesContainTheExactBoxes) {
    const float fmax = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
    // Ordinary, flat (lo == hi) and point boxes, a box at 0.
    check_quantized({box_of(0, 0, 0, 1, 1, 1), box_of(0.25, 0.5, 0.5, 0.25, 0.75, 0.5), box_of(-3, 0, 0, -3, 0, 0)});
    check_quantized({box_of(0, 0, 0, 0, 0, 0)});
    check_quantized({box_of(0, 0, 0, 0, 0, 0), box_of(0, 0, 0, 0, 0, 0)});
    // Tiny boxes far from the origin: the grid is as coarse as the float spacing there.
    check_quantized({box_of(1e4, -3e4, 2e5, 1e4 + 1e-4, -3e4 + 1e-4, 2e5 + 1e-4), box_of(1e4, -3e4, 2e5, 1e4, -3e4, 2e5)});
    check_quantized({box_of(1e20, 1e20, -1e20, 1e20 * (1 + 1e-7), 1e20, -1e20), box_of(1e20, 1e20, -1e20, 1e20, 1e20, -1e20)});
    // A tiny box next to 0 inside a big node, subnormals, a child of one float ulp.
    check_quantized({box_of(-1, -1, -1, 1, 1, 1), box_of(1e-30, 1e-38, -1e-42, 2e-30, 1e-38, 1e-42)});
    Box3f sub;
    for (int k = 0; k < 3; ++k) sub.lo[k] = tiny, sub.hi[k] = 3 * tiny;
    check_quantized({sub, box_of(0, 0, 0, 0, 0, 0)});
    Box3f ulp = box_of(1, 1, 1, 1, 1, 1);
    for (int k = 0; k < 3; ++k) ulp.hi[k] = std::nextafter(1.0f, 2.0f);
    check_quantized({ulp, box_of(1, 1, 1, 1, 1, 1)});
    // At the float extremes: huge boxes, boxes next to +-FLT_MAX (those may have no grid: the
    // axis then bounds nothing, which still contains them).
    check_quantized({box_of(-1e38, -1e38, 0, 1e38, 1e38, 1e38), box_of(3e37, -2e38, 1e30, 3e37, 1e37, 1e30)});
    Box3f edge;
    for (int k = 0; k < 3; ++k) edge.lo[k] = -fmax, edge.hi[k] = fmax;
    check_quantized({edge, box_of(0, 0, 0, 1, 1, 1)}, false);
    Box3f top;
    for (int k = 0; k < 3; ++k) top.lo[k] = std::nextafter(fmax, 0.0f), top.hi[k] = fmax;
    check_quantized({top}, false);
    // Non-finite and empty children: no grid (NaN axis) or an inverted lane, never a culled box.
    Box3f inf = box_of(0, 0, 0, 1, 1, 1);
    inf.hi[1] = std::numeric_limits<float>::infinity();
    check_quantized({inf, box_of(0, 0, 0, 1, 1, 1)}, false);
    check_quantized({Box3f{}, box_of(0, 0, 0, 1, 1, 1)});
    // Random boxes of every scale, position and flatness.
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int t = 0; t < 20000; ++t) {
        const double scale = std::pow(10.0, static_cast<int>(rng() % 70) - 35);
        const double far = std::pow(10.0, static_cast<int>(rng() % 76) - 38) * U(rng);
        std::vector<Box3f> kids(1 + rng() % 4);
        for (Box3f& b : kids) {
            Vec3 lo, hi;
            for (int k = 0; k < 3; ++k) {
                const double c = far + scale * U(rng), e = rng() % 4 == 0 ? 0.0 : scale * std::fabs(U(rng)) * 0.1;
                (k == 0 ? lo.x : k == 1 ? lo.y : lo.z) = c;
                (k == 0 ? hi.x : k == 1 ? hi.y : hi.z) = c + e;
            }
            b = outward_box(lo, hi);
        }
        check_quantized(kids);
        if (::testing::Test::HasFailure()) break;
    }
}

TEST(Bvh, TreeLaneBoxesContainEveryPrimitiveBelow) {
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (const double far : {0.0, 1e4, -3e4, 2e5, 1e25}) {
        for (const double ext : {0.5, 1e-4, 1e-30}) {
            std::vector<Box3f> boxes(3000);
            const Vec3 c0{far, -0.7 * far, 0.3 * far};
            for (Box3f& b : boxes) b = random_box(rng, c0 + Vec3{ext * 100 * U(rng), ext * 100 * U(rng), ext * 100 * U(rng)}, ext);
            boxes[3] = Box3f{};  // an empty one
            Bvh bvh;
            bvh.build(boxes, 0);
            check_lane_boxes(bvh, boxes);
        }
    }
}

TEST(Bvh, DeepTreesKeepSmallLeaves) {
    // Boxes of size x at x = 16^-i (down into the subnormals): the SAH peels one per level, so
    // the tree passes kMedianDepth; and a tree halved by order from depth 2 on (median_depth).
    // Either way no leaf (a count byte) holds more than kMaxLeafSize, and every box is found.
    std::vector<Box3f> deep;
    for (int i = 0; i < 37; ++i) {
        const double x = std::pow(16.0, -i);
        for (int j = 0; j < 40; ++j) deep.push_back(outward_box({x, x, x}, {x * 1.01, x * 1.01, x * 1.01}));
    }
    std::mt19937_64 rng(53);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Box3f> many(5000);
    for (Box3f& b : many) b = random_box(rng, Vec3{10 * U(rng), 10 * U(rng), 10 * U(rng)}, 0.5);
    for (int pass = 0; pass < 2; ++pass) {
        const std::vector<Box3f>& boxes = pass == 0 ? deep : many;
        BvhOptions opt;
        if (pass == 1) opt.median_depth = 2;
        Bvh bvh;
        bvh.build(boxes, 0, opt);
        check_lane_boxes(bvh, boxes);
        for (std::size_t i = 0; i < bvh.node_count(); ++i)
            for (int j = 0; j < BvhNode::kWidth; ++j) EXPECT_LE(bvh.node(i).count[j], bvh_knobs::kMaxLeafSize);
        std::vector<int> seen(boxes.size());
        bvh.traverse(RayBox(Ray{{-1e-40, -1e-40, -1e-40}, {1, 1, 1}}), 0.0, kInfinity, [&](std::uint32_t p) { return ++seen[p], true; });
        if (pass == 0) {
            for (int c : seen) EXPECT_EQ(c, 1);
        }
        for (int i = 0; i < 500 / kScale; ++i) check_traversal(bvh, boxes, stress_ray(rng, boxes, pass == 0 ? 1e-3 : 30.0), i);
    }
}

TEST(Bvh, WideTraversalWithSubnormalAndHugeBoxes) {
    // Boxes a few subnormals wide next to 0 (grid steps of 2^-126, far coarser than the boxes),
    // tiny ones, and boxes at 1e30 (no float test: the double walk over the same dequantised
    // planes).
    for (const double scale : {1e-40, 1e-36, 1e30}) {
        std::mt19937_64 rng(47);
        std::uniform_real_distribution<double> U(-1.0, 1.0);
        std::vector<Box3f> boxes(2000);
        for (Box3f& b : boxes) b = random_box(rng, Vec3{scale * 10 * U(rng), scale * 10 * U(rng), scale * 10 * U(rng)}, scale);
        Bvh bvh;
        bvh.build(boxes, 0);
        check_lane_boxes(bvh, boxes);
        long met = 0;
        for (int i = 0; i < 1500 / kScale; ++i) met += check_traversal(bvh, boxes, stress_ray(rng, boxes, 30.0 * scale), i);
        EXPECT_GT(met, 300 / kScale);
        // From far away: the widening of t is then wider than whole nodes, and only the lane
        // mask keeps the unused lanes (inverted boxes) out.
        for (int i = 0; i < 300 / kScale; ++i) check_traversal(bvh, boxes, stress_ray(rng, boxes, 1e7 * scale), i);
    }
}

// ---- scenes against brute force -----------------------------------------------------------

TEST(Scene, RandomCatmullRomScenesAgreeWithBruteForce) {
    std::mt19937_64 rng(20240611);
    const Strands s = random_strands(rng, 45, Basis::catmull_rom);
    for (const Config& cfg : kConfigs) EXPECT_GT(compare_all(s, cfg, 4000 / kScale, 7), 600 / kScale);
}

TEST(Scene, RandomKinkedAndBezierScenesAgreeWithBruteForce) {
    // Linear strands are kinked at every joint (real end faces between the discs) and Bezier
    // strands need not be smooth.
    std::mt19937_64 rng(99);
    Strands s = random_strands(rng, 25, Basis::linear);
    const Strands z = random_strands(rng, 15, Basis::bezier);
    s.segs.insert(s.segs.end(), z.segs.begin(), z.segs.end());
    for (std::int32_t id : z.ids) s.ids.push_back(id + 1);  // distinct from the linear strands' ids
    for (const Config& cfg : kConfigs) EXPECT_GT(compare_all(s, cfg, 2500 / kScale, 8), 300 / kScale);
}

TEST(Scene, FarFromTheOriginWithThinHair) {
    // SOLIDS.md: exact at any distance from the origin. 10^4 away with radii of ~1e-3: float boxes
    // and capsules are then ~1e-3 loose, the joint gap is set by the coordinates' ulps.
    std::mt19937_64 rng(31);
    Strands s = random_strands(rng, 30, Basis::catmull_rom);
    const Vec3 far{1.0e4, -2.5e4, 7.0e3};
    for (Segment& g : s.segs) {
        for (Vec3& p : g.p) p = far + p;
        for (double& r : g.r) r *= 0.03;
    }
    for (const Config& cfg : kConfigs) EXPECT_GT(compare_all(s, cfg, 2000 / kScale, 12), 150 / kScale);
}

TEST(Scene, EverySegmentItsOwnStrandByDefault) {
    std::mt19937_64 rng(4);
    Strands s = random_strands(rng, 12, Basis::bspline);
    const Scene sc(s.segs, {}, Solid::round, Caps::closed);
    EXPECT_EQ(sc.n_strands(), s.segs.size());
    for (std::size_t i = 0; i < s.segs.size(); ++i) s.ids[i] = static_cast<std::int32_t>(i);
    compare_all(s, kConfigs[0], 300 / kScale, 9);
}

TEST(Scene, RealHairFileAgreesWithBruteForce) {
    std::vector<std::vector<Vec3>> pts;
    std::vector<std::vector<double>> rad;
    if (!load_hair("/work/shared/data/bangs_100.hair", pts, rad)) GTEST_SKIP() << "bangs_100.hair not available";
    Strands s;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const int nv = static_cast<int>(pts[i].size());
        for (int k = 0; k < segment_count(Basis::catmull_rom, nv); ++k) {
            s.segs.push_back(strand_segment(Basis::catmull_rom, pts[i].data(), rad[i].data(), nv, k));
            s.ids.push_back(static_cast<std::int32_t>(i));
        }
    }
    ASSERT_EQ(s.segs.size(), 1065u);
    for (const Config& cfg : kConfigs) EXPECT_GT(compare_all(s, cfg, 2500 / kScale, 10), 300 / kScale);
}

// ---- known answers ------------------------------------------------------------------------

TEST(Scene, RayAlongAStraightStrandHasOneEntryAndOneExit) {
    const std::vector<Segment> segs = straight_strand(6, 0.1);
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const Scene sc(segs, std::vector<std::int32_t>(6, 3), cfg.solid, cfg.caps);
        for (const double y : {0.0, 0.03, -0.07}) {
            std::vector<SceneHit> all;
            sc.all_crossings(Ray{{-2, y, 0}, {1, 0, 0}}, all);
            if (cfg.caps == Caps::open) {
                // Along the axis of an open tube: it never crosses the wall.
                EXPECT_TRUE(all.empty());
                EXPECT_FALSE(sc.first_hit(Ray{{-2, y, 0}, {1, 0, 0}}));
                EXPECT_FALSE(sc.any_hit(Ray{{-2, y, 0}, {1, 0, 0}}));
                continue;
            }
            ASSERT_EQ(all.size(), 2u) << "y = " << y;
            EXPECT_TRUE(all[0].entering);
            EXPECT_FALSE(all[1].entering);
            EXPECT_EQ(all[0].strand, 3);
            EXPECT_EQ(all[0].segment, 0);
            EXPECT_EQ(all[1].segment, 5);
            const double cap = cfg.solid == Solid::round ? std::sqrt(0.01 - y * y) : 0.0;
            EXPECT_NEAR(all[0].t, 2.0 - cap, 1e-9);
            EXPECT_NEAR(all[1].t, 8.0 + cap, 1e-9);
        }
        // Across the strand at every joint and between: one entry and one exit each.
        for (double x = 0.5; x < 6; x += 0.5) {
            std::vector<SceneHit> all;
            sc.all_crossings(Ray{{x, 0.02, 5}, {0, 0, -1}}, all);
            ASSERT_EQ(all.size(), 2u) << "x = " << x;
            EXPECT_NEAR(all[0].t, 5 - std::sqrt(0.01 - 0.0004), 1e-9);
        }
    }
}

TEST(Scene, SecondaryRayFromTheSurfaceGetsTheExit) {
    const std::vector<Segment> segs = straight_strand(4, 0.1);
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const Scene sc(segs, std::vector<std::int32_t>(4, 0), cfg.solid, cfg.caps);
        for (const double x : {0.4, 1.0, 2.0, 2.75}) {  // 1.0, 2.0: at joints
            const Ray primary{{x, 0.05, 3}, {0.1, -0.02, -1}};
            const auto h = sc.first_hit(primary);
            ASSERT_TRUE(h);
            EXPECT_TRUE(h->entering);
            const Vec3 p = primary.o + h->t * primary.d;
            // On into the strand: the exit, on the far side.
            const auto e = sc.first_hit(Ray{p, primary.d, 0.0});
            ASSERT_TRUE(e) << "x = " << x;
            EXPECT_FALSE(e->entering);
            const auto all = [&] {
                std::vector<SceneHit> v;
                sc.all_crossings(primary, v);
                return v;
            }();
            ASSERT_EQ(all.size(), 2u);
            EXPECT_NEAR(e->t, all[1].t - h->t, 1e-9);
            // Away from it (mirrored): nothing, and no self-occlusion.
            const Vec3 m = primary.d - 2.0 * dot(primary.d, h->normal) * h->normal;
            EXPECT_FALSE(sc.first_hit(Ray{p, m, 0.0})) << "x = " << x;
            EXPECT_FALSE(sc.any_hit(Ray{p, m, 0.0})) << "x = " << x;
            // From the exit point onwards: nothing either.
            const Vec3 q = primary.o + all[1].t * primary.d;
            EXPECT_FALSE(sc.first_hit(Ray{q, primary.d, 0.0}));
        }
    }
}

TEST(Scene, SecondaryRayFarFromTheOrigin) {
    std::vector<Segment> segs;
    const Vec3 far{3.0e4, 1.0e4, -2.0e4};
    for (int k = 0; k < 4; ++k) {
        Segment g = straight_piece(k, k + 1, 1e-3);
        for (Vec3& p : g.p) p = far + p;
        segs.push_back(g);
    }
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const Scene sc(segs, std::vector<std::int32_t>(4, 0), cfg.solid, cfg.caps);
        for (const double x : {0.3, 1.0, 2.0, 3.1}) {
            const Ray primary{far + Vec3{x, 0.0005, 3}, {0.001, -0.0002, -1}};
            const auto h = sc.first_hit(primary);
            ASSERT_TRUE(h);
            const Vec3 p = primary.o + h->t * primary.d;
            const auto e = sc.first_hit(Ray{p, primary.d, 0.0});
            ASSERT_TRUE(e) << "x = " << x;
            EXPECT_FALSE(e->entering);
            std::vector<SceneHit> all;
            sc.all_crossings(primary, all);
            ASSERT_EQ(all.size(), 2u);
            EXPECT_NEAR(e->t, all[1].t - h->t, 1e-9);
            EXPECT_GT(e->t, 1e-3);  // the far side of a strand of radius 1e-3
            const Vec3 m = primary.d - 2.0 * dot(primary.d, h->normal) * h->normal;
            EXPECT_FALSE(sc.first_hit(Ray{p, m, 0.0}));
            EXPECT_FALSE(sc.any_hit(Ray{p, m, 0.0}));
        }
    }
}

TEST(Scene, BatchesAreIdenticalForAnyThreadCount) {
    std::mt19937_64 rng(77);
    const Strands s = random_strands(rng, 60, Basis::catmull_rom);
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const Scene sc(s.segs, s.ids, cfg.solid, cfg.caps, 2);
        std::vector<Ray> rays = ray_mix(rng, s, sc, 3000 / kScale);
        // And a picture's rays, which the batches trace in packets of neighbours (the mix's are
        // packets of unrelated rays), the last packet short.
        {
            const Box3f bb = sc.bounds();
            const Vec3 lo{bb.lo[0], bb.lo[1], bb.lo[2]}, hi{bb.hi[0], bb.hi[1], bb.hi[2]};
            const Vec3 mid = 0.5 * (lo + hi), eye = mid + Vec3{0.3, 0.2, 2.0} * length(hi - lo);
            const int w = 37;
            for (int y = 0; y < w; ++y)
                for (int x = 0; x < w; ++x) {
                    const Vec3 target = mid + Vec3{(x - w / 2) * (hi.x - lo.x) / w, (y - w / 2) * (hi.y - lo.y) / w, 0.0};
                    rays.push_back({eye, target - eye});
                }
            // Invalid rays (no hit, whatever walk they take) inside a packet of valid ones.
            const double nan = std::numeric_limits<double>::quiet_NaN();
            rays[rays.size() - 5] = Ray{{nan, mid.y, mid.z}, {1, 0, 0}};
            rays[rays.size() - 3] = Ray{mid, {0, 0, 0}};
            rays[rays.size() - 2] = Ray{eye, mid - eye, 2.0, 1.0};  // tmin > tmax
        }
        std::vector<SceneHit> a(rays.size()), b(rays.size()), c(rays.size());
        sc.first_hits(rays.data(), rays.size(), a.data(), 1);
        sc.first_hits(rays.data(), rays.size(), b.data(), 0);
        sc.first_hits(rays.data(), rays.size(), c.data(), 3);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            const auto h = sc.first_hit(rays[i]);
            ASSERT_EQ(h.has_value(), std::isfinite(a[i].t));
            for (const auto* x : {&b[i], &c[i]}) {
                EXPECT_TRUE(x->t == a[i].t || (std::isinf(x->t) && std::isinf(a[i].t)));
                EXPECT_EQ(x->segment, a[i].segment);
                EXPECT_EQ(x->strand, a[i].strand);
                EXPECT_EQ(x->entering, a[i].entering);
                EXPECT_TRUE(x->u == a[i].u || (std::isnan(x->u) && std::isnan(a[i].u)));
            }
            if (h) {  // the batch's packets give first_hit's answer, every field of it
                EXPECT_EQ(h->t, a[i].t);
                EXPECT_EQ(h->segment, a[i].segment);
                EXPECT_EQ(h->strand, a[i].strand);
                EXPECT_EQ(h->u, a[i].u);
                EXPECT_EQ(h->v, a[i].v);
                EXPECT_EQ(h->normal.x, a[i].normal.x);
                EXPECT_EQ(h->normal.y, a[i].normal.y);
                EXPECT_EQ(h->normal.z, a[i].normal.z);
                EXPECT_EQ(h->entering, a[i].entering);
            }
        }
        std::unique_ptr<bool[]> o1(new bool[rays.size()]), o2(new bool[rays.size()]);
        sc.any_hits(rays.data(), rays.size(), o1.get(), 1);
        sc.any_hits(rays.data(), rays.size(), o2.get(), 0);
        EXPECT_TRUE(std::equal(o1.get(), o1.get() + rays.size(), o2.get()));
        long occluded = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            EXPECT_EQ(o1[i], sc.any_hit(rays[i])) << "ray " << i;
            occluded += o1[i];
        }
        EXPECT_GT(occluded, static_cast<long>(rays.size()) / 10);
        std::vector<std::vector<SceneHit>> x1, x2;
        const std::size_t n1 = sc.all_crossings(rays.data(), rays.size(), x1, 1);
        const std::size_t n2 = sc.all_crossings(rays.data(), rays.size(), x2, 0);
        EXPECT_EQ(n1, n2);
        ASSERT_EQ(x1.size(), rays.size());
        std::size_t crossings = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            ASSERT_EQ(x1[i].size(), x2[i].size());
            for (std::size_t k = 0; k < x1[i].size(); ++k) {
                EXPECT_EQ(x1[i][k].t, x2[i][k].t);
                EXPECT_EQ(x1[i][k].segment, x2[i][k].segment);
            }
            // The batch's packets give all_crossings' answer, every field of every crossing.
            std::vector<SceneHit> one;
            sc.all_crossings(rays[i], one);
            ASSERT_EQ(one.size(), x1[i].size()) << "ray " << i;
            crossings += one.size();
            for (std::size_t k = 0; k < one.size(); ++k) {
                EXPECT_EQ(one[k].t, x1[i][k].t);
                EXPECT_EQ(one[k].segment, x1[i][k].segment);
                EXPECT_EQ(one[k].strand, x1[i][k].strand);
                EXPECT_EQ(one[k].u, x1[i][k].u);
                EXPECT_EQ(one[k].v, x1[i][k].v);
                EXPECT_EQ(one[k].normal.x, x1[i][k].normal.x);
                EXPECT_EQ(one[k].normal.y, x1[i][k].normal.y);
                EXPECT_EQ(one[k].normal.z, x1[i][k].normal.z);
                EXPECT_EQ(one[k].entering, x1[i][k].entering);
            }
        }
        EXPECT_GT(crossings, rays.size() / 2);  // a test with crossings to compare
        // A miss is reported as documented.
        std::vector<SceneHit> miss(1);
        const Ray away{{100, 100, 100}, {1, 0, 0}};
        sc.first_hits(&away, 1, miss.data(), 0);
        EXPECT_TRUE(std::isinf(miss[0].t));
        EXPECT_EQ(miss[0].segment, -1);
        EXPECT_EQ(miss[0].strand, -1);
    }
}

TEST(Scene, OpenCapsLetTheRayIntoTheTube) {
    std::vector<Segment> segs{straight_piece(0, 1, 0.1), straight_piece(1, 2, 0.1)};
    const Scene open(segs, {0, 0}, Solid::disc, Caps::open);
    const Scene closed(segs, {0, 0}, Solid::disc, Caps::closed);
    // Slanted into the open end: the first crossing is the wall, from inside.
    const Ray r{{-1, 0, 0}, {1, 0.04, 0}};
    const auto h = open.first_hit(r);
    ASSERT_TRUE(h);
    EXPECT_FALSE(h->entering);
    EXPECT_NEAR(h->t, 0.1 / 0.04, 1e-9);
    EXPECT_EQ(h->segment, 1);
    const auto c = closed.first_hit(r);
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->entering);
    EXPECT_NEAR(c->t, 1.0, 1e-9);
    // A closed solid blocks a shadow ray that ends inside; an open one only at a crossing.
    const Ray shadow{{-1, 0, 0}, {1, 0.04, 0}, 0.0, 1.5};
    EXPECT_TRUE(closed.any_hit(shadow));
    EXPECT_FALSE(open.any_hit(shadow));
}

TEST(Scene, ConstructorRejectsBadInput) {
    std::vector<Segment> segs{straight_piece(0, 1, 0.1), straight_piece(1, 2, 0.1), straight_piece(2, 3, 0.1)};
    EXPECT_THROW(Scene(segs, {0, 1, 0}, Solid::round, Caps::closed), std::invalid_argument);  // not consecutive
    EXPECT_THROW(Scene(segs, {0, 1}, Solid::round, Caps::closed), std::invalid_argument);     // wrong length
    {
        // The error names the first segment, in order, at which an ended strand begins again: id 5
        // at segment 4 (id 3 begins again only at segment 5), whatever order the ids sort in.
        std::vector<Segment> six;
        for (int i = 0; i < 6; ++i) six.push_back(straight_piece(i, i + 1, 0.1));
        try {
            Scene(six, {5, 5, 3, 3, 5, 3}, Solid::round, Caps::closed);
            FAIL() << "a strand in two runs accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("strand_of_segment[4] = 5"), std::string::npos) << e.what();
        }
        EXPECT_NO_THROW(Scene(six, {5, 5, 3, 3, 7, 6}, Solid::round, Caps::closed));  // decreasing is fine
    }
    EXPECT_THROW(Scene(segs, {}, Solid::round, Caps::open), std::invalid_argument);           // round is closed
    segs[1].r[2] = -1.0;
    try {
        Scene(segs, {}, Solid::round, Caps::closed);
        FAIL() << "negative radius accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("segment 1"), std::string::npos) << e.what();
    }
    segs[1].r[2] = 0.1;
    segs[2].p[1].y = std::nan("");
    EXPECT_THROW(Scene(segs, {}, Solid::disc, Caps::closed), std::invalid_argument);
}

TEST(Scene, PropertiesAndEmptyScene) {
    std::mt19937_64 rng(1);
    const Strands s = random_strands(rng, 10, Basis::catmull_rom);
    const Scene sc(s.segs, s.ids, Solid::disc, Caps::open);
    EXPECT_EQ(sc.n_segments(), s.segs.size());
    EXPECT_EQ(sc.n_strands(), 10u);
    EXPECT_GT(sc.memory_bytes(), s.segs.size() * sizeof(Segment));
    EXPECT_GE(sc.build_ms(), 0.0);
    const Box3f b = sc.bounds();
    for (const Segment& g : s.segs)
        for (const Vec3& p : g.p)
            for (int k = 0; k < 3; ++k) {
                EXPECT_LE(b.lo[k], p[k]);
                EXPECT_GE(b.hi[k], p[k]);
            }
    const Scene empty({}, {}, Solid::round, Caps::closed);
    EXPECT_EQ(empty.n_segments(), 0u);
    EXPECT_FALSE(empty.first_hit(Ray{{0, 0, 0}, {1, 0, 0}}));
    EXPECT_FALSE(empty.any_hit(Ray{{0, 0, 0}, {1, 0, 0}}));
    std::vector<SceneHit> all(3);
    empty.all_crossings(Ray{{0, 0, 0}, {1, 0, 0}}, all);
    EXPECT_TRUE(all.empty());
}
