// A bounding volume hierarchy over primitives that know their bounds: binned SAH build (forked
// over TBB tasks for big nodes), 32-byte nodes with the two children of a node side by side in one
// 64-byte line, and a stack-based front-to-back traversal with conservative ray-box slab tests.
//
// Boxes are stored as float, rounded outward (std::nextafter) from the double bounds they are
// given, so a stored box always contains the exact one. The slab test computes in double, treats
// a 0 direction component (infinite reciprocal) and the NaN that 0 * inf gives for an origin on a
// slab plane as "no constraint from this axis", and widens the resulting t-range by a few ulps,
// so rounding can never cull a box that the ray touches.
//
// The tree's shape depends only on the input boxes, not on the number of threads that built it
// (bins are reduced in a fixed order, and the nodes are laid out depth-first afterwards).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "hairline/parallel.hpp"
#include "hairline/segment.hpp"
#include "hairline/vec.hpp"

namespace hairline {

namespace bvh_knobs {
// Centroid bins per axis for the SAH sweep. 16 is where binned SAH is known to lose only a few
// percent against a full sweep; more bins cost build time for little traversal gain.
inline constexpr int kBins = 16;
// SAH cost of visiting an inner node, and of testing one primitive, in the same unit. The scene
// tests a primitive first with a capsule that costs about as much as a node test and rejects
// most; on straight.hair primitive costs from 1 to 12 trace within 2% of the same instructions,
// and 1 (with leaves of up to 8) keeps the tree less than half the size it is at 12.
inline constexpr float kTraversalCost = 1.0f;
inline constexpr float kPrimitiveCost = 1.0f;
// A leaf never holds more than this many primitives (except at the depth limit): bounds the work
// wasted in a leaf that the ray only grazes.
inline constexpr int kMaxLeafSize = 8;
// Deepest tree the traversal stack supports. A balanced tree over 2^32 primitives is 32 deep; the
// SAH can go deeper on clustered data, and a node at this depth becomes a leaf whatever its size.
inline constexpr int kMaxDepth = 64;
// Nodes with at least this many primitives build their two subtrees as parallel tasks; below it
// a task costs more than it saves.
inline constexpr std::size_t kParallelBuildMin = 4096;
// Nodes with at least this many primitives bin them in parallel chunks of kBinChunk.
inline constexpr std::size_t kParallelBinMin = 65536;
inline constexpr std::size_t kBinChunk = 16384;
// Relative widening of a slab test's t-range: (b - o) * (1 / d) has at most three roundings, each
// a relative error of DBL_EPSILON / 2, so 4 DBL_EPSILON covers them with room to spare.
inline constexpr double kSlabSlack = 4.0 * DBL_EPSILON;
}  // namespace bvh_knobs

// An axis-aligned box in float. Empty boxes have lo = +inf, hi = -inf.
struct Box3f {
    float lo[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                   std::numeric_limits<float>::infinity()};
    float hi[3] = {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                   -std::numeric_limits<float>::infinity()};

    bool empty() const { return !(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2]); }
    void grow(const Box3f& b) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b.lo[k]);
            hi[k] = std::max(hi[k], b.hi[k]);
        }
    }
    void grow(const float* p) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    }
    // Half the surface area (the SAH only compares ratios); 0 for an empty box.
    float half_area() const {
        if (empty()) return 0.0f;
        const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
        return x * y + y * z + z * x;
    }
};

// The nearest float at or below / at or above a double (conservative rounding).
inline float float_down(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
inline float float_up(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

// The float box that contains the double box [lo, hi].
inline Box3f outward_box(const Vec3& lo, const Vec3& hi) {
    Box3f b;
    for (int k = 0; k < 3; ++k) {
        b.lo[k] = float_down(lo[k]);
        b.hi[k] = float_up(hi[k]);
    }
    return b;
}

// Conservative bounds of both solids of a segment: the control-point hull's box grown by the
// largest control radius (r(u) <= max r_i since the Bernstein basis is a partition of unity, and
// both solids lie within r(u) of p(u), which lies in the hull). In double; round with outward_box.
inline std::pair<Vec3, Vec3> segment_bounds(const Segment& s) {
    Vec3 lo = s.p[0], hi = s.p[0];
    for (int i = 1; i < 4; ++i) {
        lo = {std::min(lo.x, s.p[i].x), std::min(lo.y, s.p[i].y), std::min(lo.z, s.p[i].z)};
        hi = {std::max(hi.x, s.p[i].x), std::max(hi.y, s.p[i].y), std::max(hi.z, s.p[i].z)};
    }
    const double r = std::max(0.0, s.max_radius());
    // The additions round to nearest; the outward float rounding afterwards moves by a float ulp,
    // far more than that half double ulp.
    return {lo - Vec3{r, r, r}, hi + Vec3{r, r, r}};
}

inline Box3f segment_box(const Segment& s) {
    const auto [lo, hi] = segment_bounds(s);
    return outward_box(lo, hi);
}

// Allocator with 64-byte alignment, so that a pair of 32-byte sibling nodes at an even index
// shares one cache line.
template <class T>
struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t kAlign{64};
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
    template <class U>
    bool operator==(const CacheLineAllocator<U>&) const { return true; }
};

// A node: its box, and either two children (count == 0; children at index and index + 1) or a
// leaf's primitive references refs[index .. index + count).
struct alignas(32) BvhNode {
    float lo[3];
    std::uint32_t index;
    float hi[3];
    std::uint32_t count;
};
static_assert(sizeof(BvhNode) == 32);

// Per-ray values of the slab test.
struct RayBox {
    double o[3];
    double inv[3];   // 1 / d: +-inf for a 0 component
    bool neg[3];     // sign bit of d (so of inv): the slab is entered at hi, left at lo

    explicit RayBox(const Ray& r) {
        const double d[3] = {r.d.x, r.d.y, r.d.z};
        o[0] = r.o.x, o[1] = r.o.y, o[2] = r.o.z;
        for (int k = 0; k < 3; ++k) {
            inv[k] = 1.0 / d[k];
            neg[k] = std::signbit(d[k]);
        }
    }
};

// Whether the ray meets box [lo, hi] for some t in [tmin, tmax]; tnear is where it enters (or
// tmin). NaN-safe: a NaN entry or exit (origin on a slab plane with that direction component 0)
// leaves the range as it is, which is right, since the ray then lies in the closed slab.
#if defined(__GNUC__)
#define HAIRLINE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define HAIRLINE_ALWAYS_INLINE inline
#endif

HAIRLINE_ALWAYS_INLINE bool slab_hit(const float* lo, const float* hi, const RayBox& r, double tmin, double tmax,
                                     double& tnear) {
    double t0 = tmin, t1 = tmax;
    for (int k = 0; k < 3; ++k) {
        const double a = (static_cast<double>(lo[k]) - r.o[k]) * r.inv[k];
        const double b = (static_cast<double>(hi[k]) - r.o[k]) * r.inv[k];
        const double entry = r.neg[k] ? b : a, exit = r.neg[k] ? a : b;
        if (entry > t0) t0 = entry;
        if (exit < t1) t1 = exit;
    }
    // An infinite end gives NaN here (inf - inf), which fails the test below: it is a miss anyway
    // (t0 = +inf or t1 = -inf), and a NaN ray never gets here with t0 > t1 decided otherwise.
    t0 -= std::fabs(t0) * bvh_knobs::kSlabSlack;
    t1 += std::fabs(t1) * bvh_knobs::kSlabSlack;
    tnear = t0;
    return t0 <= t1;
}

inline bool slab_hit(const Box3f& b, const RayBox& r, double tmin, double tmax, double& tnear) {
    return slab_hit(b.lo, b.hi, r, tmin, tmax, tnear);
}

struct BvhOptions {
    int bins = bvh_knobs::kBins;
    float traversal_cost = bvh_knobs::kTraversalCost;
    float primitive_cost = bvh_knobs::kPrimitiveCost;
    int max_leaf_size = bvh_knobs::kMaxLeafSize;
};

class Bvh {
public:
    static constexpr int kMaxBins = 32;

    Bvh() = default;

    // Builds over boxes[0 .. n); primitive i is reported to the traversal's visitor as i.
    void build(const std::vector<Box3f>& boxes, int threads = 0, BvhOptions opt = {}) {
        nodes_.clear();
        refs_.clear();
        const std::size_t n = boxes.size();
        if (n == 0) return;
        opt.bins = std::clamp(opt.bins, 2, kMaxBins);
        opt.max_leaf_size = std::max(1, opt.max_leaf_size);
        Builder b{opt};
        b.prims.resize(n);
        parallel::for_chunks(n, 8192, threads, [&](std::size_t i0, std::size_t i1) {
            for (std::size_t i = i0; i < i1; ++i) {
                Prim& p = b.prims[i];
                p.box = boxes[i];
                p.id = static_cast<std::uint32_t>(i);
                for (int k = 0; k < 3; ++k) {
                    // The centre; an empty or infinite box bins at 0 (it has to go somewhere).
                    const float c = 0.5f * boxes[i].lo[k] + 0.5f * boxes[i].hi[k];
                    p.c[k] = std::isfinite(c) ? c : 0.0f;
                }
            }
        });
        Box3f box, cbox;
        for (std::size_t i = 0; i < n; ++i) {
            box.grow(boxes[i]);
            cbox.grow(b.prims[i].c);
        }
        b.threads = threads;
        b.nodes.resize(2 * n);  // a binary tree with n leaves has at most 2n - 1 nodes
        b.next.store(1);        // node 0 is the root
        parallel::with_threads(threads, [&] { b.build(0, 0, static_cast<std::uint32_t>(n), box, cbox, 0); });
        b.nodes.resize(b.next.load());
        layout(b);
        refs_.resize(n);
        for (std::size_t i = 0; i < n; ++i) refs_[i] = b.prims[i].id;
    }

    bool empty() const { return nodes_.empty(); }
    std::size_t node_count() const { return nodes_.size(); }
    std::size_t memory_bytes() const { return nodes_.size() * sizeof(BvhNode) + refs_.capacity() * sizeof(std::uint32_t); }
    // Frees the references, for an owner that keeps its own per-slot copy (traverse_slots only).
    void drop_refs() { std::vector<std::uint32_t>().swap(refs_); }
    Box3f bounds() const {
        Box3f b;
        if (!nodes_.empty()) {
            std::copy(nodes_[0].lo, nodes_[0].lo + 3, b.lo);
            std::copy(nodes_[0].hi, nodes_[0].hi + 3, b.hi);
        }
        return b;
    }
    const BvhNode& node(std::size_t i) const { return nodes_[i]; }
    const std::vector<std::uint32_t>& refs() const { return refs_; }

    // Visits the primitives of every leaf whose box the ray meets in [tmin, tmax], nearest box
    // first. visit(prim) returns false to stop; it may lower tmax (captured by reference), which
    // culls what is left behind it.
    template <class Visit>
    void traverse(const RayBox& rb, double tmin, const double& tmax, Visit&& visit) const {
        traverse_slots(rb, tmin, tmax, [&](std::uint32_t slot) { return visit(refs_[slot]); });
    }

    // As traverse, but visit gets the slot k of the reference (primitive refs()[k]): an owner that
    // keeps its own per-slot data, in leaf order, reads it contiguously.
    template <class Visit>
    void traverse_slots(const RayBox& rb, double tmin, const double& tmax, Visit&& visit) const {
        if (nodes_.empty()) return;
        double tn;
        if (!slab_hit(nodes_[0].lo, nodes_[0].hi, rb, tmin, tmax, tn)) return;
        struct Entry {
            std::uint32_t node;
            double tnear;
        };
        Entry stack[bvh_knobs::kMaxDepth + 2];
        int top = 0;
        std::uint32_t cur = 0;
        for (;;) {
            const BvhNode& nd = nodes_[cur];
            if (nd.count > 0) {
                for (std::uint32_t k = nd.index, e = nd.index + nd.count; k < e; ++k)
                    if (!visit(k)) return;
            } else {
                const BvhNode& a = nodes_[nd.index];
                const BvhNode& b = nodes_[nd.index + 1];
                double ta, tb;
                const bool ha = slab_hit(a.lo, a.hi, rb, tmin, tmax, ta);
                const bool hb = slab_hit(b.lo, b.hi, rb, tmin, tmax, tb);
                if (ha && hb) {
                    const bool b_first = tb < ta;
                    stack[top++] = b_first ? Entry{nd.index, ta} : Entry{nd.index + 1, tb};
                    cur = b_first ? nd.index + 1 : nd.index;
                    continue;
                }
                if (ha || hb) {
                    cur = ha ? nd.index : nd.index + 1;
                    continue;
                }
            }
            // Next pending subtree that tmax has not culled since it was pushed.
            for (;;) {
                if (top == 0) return;
                --top;
                if (stack[top].tnear <= tmax) break;
            }
            cur = stack[top].node;
        }
    }

private:
    // A bin: raw floats (no default member initialisers), so that the bins can be left
    // uninitialised and only those in use reset: clearing all of them for every node costs more
    // than binning the small nodes.
    struct Bin {
        float lo[3], hi[3];
        std::uint32_t count;
        void clear() {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::numeric_limits<float>::infinity();
                hi[k] = -std::numeric_limits<float>::infinity();
            }
            count = 0;
        }
        void grow(const float* blo, const float* bhi) {
            for (int k = 0; k < 3; ++k) {
                lo[k] = blo[k] < lo[k] ? blo[k] : lo[k];
                hi[k] = bhi[k] > hi[k] ? bhi[k] : hi[k];
            }
        }
        float half_area() const {
            if (!(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2])) return 0.0f;
            const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
            return x * y + y * z + z * x;
        }
    };
    static_assert(std::is_trivially_default_constructible_v<Bin>);
    struct Bins {
        Bin b[3][kMaxBins];
        void reset(int used) {
            for (auto& axis : b)
                for (int i = 0; i < used; ++i) axis[i].clear();
        }
        Bin* operator[](int k) { return b[k]; }
        const Bin* operator[](int k) const { return b[k]; }
    };

    // The tree while it is built: nodes in allocation order (which depends on task scheduling),
    // laid out depth-first afterwards.
    // A primitive while building: partitioned in place, so each node's primitives are contiguous.
    struct Prim {
        Box3f box;
        float c[3];  // centroid
        std::uint32_t id;
    };

    struct Builder {
        BvhOptions opt;
        std::vector<Prim> prims;
        std::vector<BvhNode> nodes;
        std::atomic<std::uint32_t> next{0};
        int threads = 0;

        explicit Builder(BvhOptions o) : opt(o) {}

        static int bin_of(float c, float lo, float scale, int nb) {
            const int i = static_cast<int>((c - lo) * scale);
            return std::clamp(i, 0, nb - 1);
        }

        void make_leaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box3f& box) {
            BvhNode& nd = nodes[node];
            std::copy(box.lo, box.lo + 3, nd.lo);
            std::copy(box.hi, box.hi + 3, nd.hi);
            nd.index = begin;
            nd.count = end - begin;
        }

        void bin_range(std::uint32_t begin, std::uint32_t end, const Box3f& cbox, const float* scale, int nb,
                       Bins& bins) const {
            for (std::uint32_t i = begin; i < end; ++i) {
                const Prim& p = prims[i];
                const float* c = p.c;
                for (int k = 0; k < 3; ++k) {
                    Bin& b = bins[k][bin_of(c[k], cbox.lo[k], scale[k], nb)];
                    b.grow(p.box.lo, p.box.hi);
                    ++b.count;
                }
            }
        }

        void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box3f& box, const Box3f& cbox,
                   int depth) {
            const std::uint32_t n = end - begin;
            if (n == 1 || depth >= bvh_knobs::kMaxDepth - 1) {
                make_leaf(node, begin, end, box);
                return;
            }
            // A small node has few primitives to separate: fewer bins, less to reset and sweep.
            const int nb = static_cast<int>(std::min<std::uint32_t>(static_cast<std::uint32_t>(opt.bins), std::max<std::uint32_t>(n, 2)));
            float scale[3];
            bool any_axis = false;
            for (int k = 0; k < 3; ++k) {
                const float ext = cbox.hi[k] - cbox.lo[k];
                scale[k] = ext > 0.0f && std::isfinite(ext) ? static_cast<float>(nb) / ext : 0.0f;
                any_axis = any_axis || scale[k] > 0.0f;
            }
            int best_axis = -1, best_split = -1;
            float best_cost = std::numeric_limits<float>::infinity();
            Bins bins;
            bins.reset(nb);
            if (any_axis) {
                if (n >= bvh_knobs::kParallelBinMin) {
                    // Fixed chunks reduced in order: the result does not depend on the threads.
                    const std::size_t chunks = (n + bvh_knobs::kBinChunk - 1) / bvh_knobs::kBinChunk;
                    std::vector<Bins> part(chunks);
                    parallel::for_chunks(chunks, 1, threads, [&](std::size_t c0, std::size_t c1) {
                        for (std::size_t c = c0; c < c1; ++c) {
                            part[c].reset(nb);
                            const std::uint32_t b0 = begin + static_cast<std::uint32_t>(c * bvh_knobs::kBinChunk);
                            const std::uint32_t b1 = std::min<std::uint32_t>(end, b0 + static_cast<std::uint32_t>(bvh_knobs::kBinChunk));
                            bin_range(b0, b1, cbox, scale, nb, part[c]);
                        }
                    });
                    for (const Bins& pb : part)
                        for (int k = 0; k < 3; ++k)
                            for (int i = 0; i < nb; ++i) {
                                bins[k][i].grow(pb[k][i].lo, pb[k][i].hi);
                                bins[k][i].count += pb[k][i].count;
                            }
                } else {
                    bin_range(begin, end, cbox, scale, nb, bins);
                }
                const float inv_area = 1.0f / std::max(box.half_area(), std::numeric_limits<float>::min());
                for (int k = 0; k < 3; ++k) {
                    if (scale[k] == 0.0f) continue;
                    // Right-to-left sweep stores the right side's cost of each split.
                    float right_cost[kMaxBins];
                    Bin acc;
                    acc.clear();
                    std::uint32_t cnt = 0;
                    for (int i = nb - 1; i > 0; --i) {
                        acc.grow(bins[k][i].lo, bins[k][i].hi);
                        cnt += bins[k][i].count;
                        right_cost[i] = acc.half_area() * static_cast<float>(cnt);
                    }
                    acc.clear();
                    cnt = 0;
                    for (int i = 0; i < nb - 1; ++i) {
                        acc.grow(bins[k][i].lo, bins[k][i].hi);
                        cnt += bins[k][i].count;
                        if (cnt == 0 || cnt == n) continue;
                        const float cost = opt.traversal_cost +
                                           opt.primitive_cost * inv_area * (acc.half_area() * static_cast<float>(cnt) + right_cost[i + 1]);
                        if (cost < best_cost) {  // strict: the first of equal splits wins, for determinism
                            best_cost = cost;
                            best_axis = k;
                            best_split = i;
                        }
                    }
                }
            }
            const float leaf_cost = opt.primitive_cost * static_cast<float>(n);
            if (n <= static_cast<std::uint32_t>(opt.max_leaf_size) && !(best_cost < leaf_cost)) {
                make_leaf(node, begin, end, box);
                return;
            }
            std::uint32_t mid;
            Box3f lbox, rbox, lc, rc;
            if (best_axis >= 0) {
                const int k = best_axis;
                const float lo = cbox.lo[k], sc = scale[k];
                const Prim* first = prims.data() + begin;
                // The children's centroid bounds come with the partition (cheaper than per bin).
                Prim* m = std::partition(prims.data() + begin, prims.data() + end, [&](const Prim& p) {
                    const bool left = bin_of(p.c[k], lo, sc, nb) <= best_split;
                    (left ? lc : rc).grow(p.c);
                    return left;
                });
                mid = static_cast<std::uint32_t>(m - first) + begin;
                Bin l, r;
                l.clear();
                r.clear();
                for (int i = 0; i < nb; ++i) (i <= best_split ? l : r).grow(bins[k][i].lo, bins[k][i].hi);
                for (int a = 0; a < 3; ++a) {
                    lbox.lo[a] = l.lo[a], lbox.hi[a] = l.hi[a];
                    rbox.lo[a] = r.lo[a], rbox.hi[a] = r.hi[a];
                }
            } else {
                // Every centroid in one bin (identical or coincident primitives): halve by order.
                mid = begin + n / 2;
                for (std::uint32_t i = begin; i < end; ++i) {
                    (i < mid ? lbox : rbox).grow(prims[i].box);
                    (i < mid ? lc : rc).grow(prims[i].c);
                }
            }
            const std::uint32_t child = next.fetch_add(2);
            BvhNode& nd = nodes[node];
            std::copy(box.lo, box.lo + 3, nd.lo);
            std::copy(box.hi, box.hi + 3, nd.hi);
            nd.index = child;
            nd.count = 0;
            parallel::invoke(
                n >= bvh_knobs::kParallelBuildMin, [&] { build(child, begin, mid, lbox, lc, depth + 1); },
                [&] { build(child + 1, mid, end, rbox, rc, depth + 1); });
        }
    };

    // Depth-first copy: each node's two children side by side, the left subtree right after them,
    // so the first steps of a traversal stay in nearby lines. Node 1 is left unused, so every pair
    // of children starts at an even index: one 64-byte line (CacheLineAllocator).
    void layout(const Builder& b) {
        nodes_.assign(b.nodes.size() + 1, BvhNode{});
        nodes_[0] = b.nodes[0];
        std::size_t out = 2;
        struct Item {
            std::uint32_t src, dst;
        };
        std::vector<Item> stack;
        stack.push_back({0, 0});
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            const BvhNode& s = b.nodes[it.src];
            if (s.count > 0) continue;
            const std::uint32_t dst = static_cast<std::uint32_t>(out);
            out += 2;
            nodes_[dst] = b.nodes[s.index];
            nodes_[dst + 1] = b.nodes[s.index + 1];
            nodes_[it.dst].index = dst;
            // Right pushed first so the left subtree is laid out next.
            stack.push_back({s.index + 1, dst + 1});
            stack.push_back({s.index, dst});
        }
        nodes_.resize(out);
        nodes_[1] = BvhNode{};
    }

    std::vector<BvhNode, CacheLineAllocator<BvhNode>> nodes_;
    std::vector<std::uint32_t> refs_;
};

}  // namespace hairline
