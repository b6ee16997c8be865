// A bounding volume hierarchy over primitives that know their bounds: binned SAH build of a binary
// tree (forked over TBB tasks for big nodes), collapsed into a wide tree whose nodes hold the boxes
// of up to kWidth children side by side (structure of arrays), so that one node's slab tests run
// as one batch of SIMD lanes; a stack-based front-to-back traversal with conservative slab tests.
//
// Boxes are stored as float, rounded outward (std::nextafter) from the double bounds they are
// given, so a stored box always contains the exact one. The wide traversal tests them in float
// when the error bound of the float test holds for the ray and the scene (RayBox::fits_float; see
// kFloatRange), and in double otherwise. Either way it treats a 0 direction component (infinite
// reciprocal) and the NaN that 0 * inf gives for an origin on a slab plane as "no constraint from
// this axis", and widens the resulting t-range (relatively, and in float also absolutely by the
// origin's rounding), so rounding can never cull a box that the ray touches.
//
// The tree's shape depends only on the input boxes, not on the number of threads that built it
// (bins are reduced in a fixed order, and the collapse into wide nodes walks the binary tree
// depth-first in child order afterwards).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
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

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#endif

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
// Children per wide node: the binary SAH tree is collapsed until a node holds this many. 4 lanes
// of float are one SSE register (x86-64's baseline), and a node is 128 bytes, two cache lines.
// On straight.hair (leaves of up to 8), in oracle-tmax traversal, 4 cuts instructions per ray
// from ~1830 to ~1000 against the binary tree, with fewer bytes (64 against 65 per segment);
// 8 (one AVX register) saves only ~12% more, but its half-empty 256-byte nodes take 82 bytes per
// segment.
inline constexpr int kWidth = 4;
// Relative widening of a float slab test's t-range: the float t of a plane, (b - o_f) * inv_f,
// has three roundings of FLT_EPSILON / 2 each (the subtraction, inv rounded to float, the
// product); converting tmin / tmax to float and the widening's own arithmetic add three more.
// 2^-20 is 16 float ulps: over twice what is needed, and still far below anything the culling
// notices (a box's extent over its distance is rarely under 1e-4 in a scene).
inline constexpr float kFloatSlack = 0x1p-20f;
// The float test is used only while the world box, the ray origin and the finite reciprocals of
// the direction are all within [2^-60, 2^60] in magnitude (0 and +-inf reciprocals allowed): then
// b - o is below 2^61 and t below 2^121, so nothing overflows the float range (2^128) and the
// only underflow (a product below 2^-126) errs absolutely by under FLT_MIN, which the absolute
// pad covers. Rays or scenes outside it take the double test (same tree, same answers, slower).
inline constexpr double kFloatRange = 0x1p60;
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

// Allocator with 64-byte alignment, so that every wide node starts a cache line.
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

// A wide node: the boxes of up to kWidth children, plane by plane (box[2k][i] is child i's lower
// bound on axis k, box[2k + 1][i] its upper bound), so each plane of all children is one run of
// lanes. Child i is an inner node nodes[child[i]] (count[i] == 0), a leaf with the primitive
// references refs[child[i] .. child[i] + count[i]) (count[i] > 0), or an unused lane: an empty
// box (lo = +inf, hi = -inf), which no ray meets (see child_hits), and count 0.
struct alignas(64) BvhNode {
    static constexpr int kWidth = bvh_knobs::kWidth;
    float box[6][kWidth];
    std::uint32_t child[kWidth];
    std::uint32_t count[kWidth];
};
static_assert(sizeof(BvhNode) % 64 == 0 && sizeof(BvhNode) == 32 * bvh_knobs::kWidth);

// Per-ray values of the slab test.
struct RayBox {
    double o[3];
    double inv[3];   // 1 / d: +-inf for a 0 component
    bool neg[3];     // sign bit of d (so of inv): the slab is entered at hi, left at lo
    // The float test's values: o and inv rounded to nearest (inv stays +-inf for d = 0), and the
    // absolute widening of its t (at least FLT_MIN) that covers the origin's rounding: the plane
    // b is reached at (b - o) inv = (b - o_f) inv + (o_f - o) inv, and |o_f - o| |inv| <= pad.
    // For d = 0 the rounding needs no pad: b is a float and rounding is monotone, so o_f lies in
    // the closed slab [lo, hi] exactly when o does.
    float of[3];
    float invf[3];
    float pad;
    bool fits_float;  // within kFloatRange (see there); otherwise the traversal tests in double

    explicit RayBox(const Ray& r) {
        const double d[3] = {r.d.x, r.d.y, r.d.z};
        o[0] = r.o.x, o[1] = r.o.y, o[2] = r.o.z;
        double e = 0.0;
        fits_float = true;
        for (int k = 0; k < 3; ++k) {
            inv[k] = 1.0 / d[k];
            neg[k] = std::signbit(d[k]);
            const double ai = std::fabs(inv[k]);
            // Written so that NaN fails them (a NaN ray goes to the double test, as before).
            const bool o_ok = std::fabs(o[k]) <= bvh_knobs::kFloatRange;
            const bool inv_ok = ai == std::numeric_limits<double>::infinity() ||
                                (ai <= bvh_knobs::kFloatRange && ai >= 1.0 / bvh_knobs::kFloatRange);
            fits_float = fits_float && o_ok && inv_ok;
            of[k] = o_ok ? static_cast<float>(o[k]) : 0.0f;
            invf[k] = inv_ok ? static_cast<float>(inv[k]) : 0.0f;
            // o - o_f is exact (Sterbenz); the product rounds by DBL_EPSILON / 2, which the
            // factor below covers before the upward rounding to float.
            if (o_ok && inv_ok && ai < std::numeric_limits<double>::infinity())
                e = std::max(e, std::fabs(o[k] - static_cast<double>(of[k])) * ai);
        }
        pad = std::max(float_up(e * (1.0 + 0x1p-40)), std::numeric_limits<float>::min());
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

// One ray's slab-test values in the precision T of a wide node's test: the origin, the
// reciprocal direction, which plane of each axis is entered (near) and left (far), and the
// widening of t: relative (rel) and absolute (pad).
template <class T>
struct SlabLanes {
    T o[3], inv[3];
    T rel, pad;
    int near[3], far[3];
};

inline SlabLanes<float> float_lanes(const RayBox& r) {
    SlabLanes<float> L;
    for (int k = 0; k < 3; ++k) {
        L.o[k] = r.of[k], L.inv[k] = r.invf[k];
        L.near[k] = 2 * k + (r.neg[k] ? 1 : 0), L.far[k] = 2 * k + (r.neg[k] ? 0 : 1);
    }
    L.rel = bvh_knobs::kFloatSlack, L.pad = r.pad;
    return L;
}

inline SlabLanes<double> double_lanes(const RayBox& r) {
    SlabLanes<double> L;
    for (int k = 0; k < 3; ++k) {
        L.o[k] = r.o[k], L.inv[k] = r.inv[k];
        L.near[k] = 2 * k + (r.neg[k] ? 1 : 0), L.far[k] = 2 * k + (r.neg[k] ? 0 : 1);
    }
    // The origin is exact in double; the pad covers a product that underflows (as in float).
    L.rel = bvh_knobs::kSlabSlack, L.pad = std::numeric_limits<double>::min();
    return L;
}

// The slab tests of all children of a node: bit i of the result is set when the ray may meet
// child i's box for some t in [tmin, tmax], and tnear[i] is then a lower bound of where it
// enters. In float with SSE / AVX where the compiler targets them (one vector op per plane of
// all lanes), otherwise, and in double, as plain loops over the lanes.
//
// NaN: with d_k = 0 (inv = +-inf) and the origin on a plane of the axis, (b - o) * inv is
// 0 * inf = NaN. The running max / min are `x > t0 ? x : t0` (x86's maxps(x, t0) is exactly
// that), so a NaN x leaves them as they are: no constraint from that axis, right since the ray
// lies in the closed slab. t0 and t1 start from tmin and tmax and so are never NaN themselves;
// the widening gives NaN only from inf - inf, i.e. t0 = +inf or t1 = -inf, which is an origin
// strictly outside a slab with d_k = 0, or an unused lane's empty box: a miss either way, which
// the final `t0 <= t1` (false for NaN) reports.
template <class T>
HAIRLINE_ALWAYS_INLINE unsigned child_hits_scalar(const BvhNode& nd, const SlabLanes<T>& L, T tmin, T tmax, T* tnear) {
    unsigned mask = 0;
    for (int i = 0; i < BvhNode::kWidth; ++i) {
        T t0 = tmin, t1 = tmax;
        for (int k = 0; k < 3; ++k) {
            const T a = (static_cast<T>(nd.box[L.near[k]][i]) - L.o[k]) * L.inv[k];
            const T b = (static_cast<T>(nd.box[L.far[k]][i]) - L.o[k]) * L.inv[k];
            t0 = a > t0 ? a : t0;
            t1 = b < t1 ? b : t1;
        }
        t0 -= std::fabs(t0) * L.rel + L.pad;
        t1 += std::fabs(t1) * L.rel + L.pad;
        tnear[i] = t0;
        mask |= static_cast<unsigned>(t0 <= t1) << i;
    }
    return mask;
}

inline unsigned child_hits(const BvhNode& nd, const SlabLanes<double>& L, double tmin, double tmax, double* tnear) {
    return child_hits_scalar(nd, L, tmin, tmax, tnear);
}

HAIRLINE_ALWAYS_INLINE unsigned child_hits(const BvhNode& nd, const SlabLanes<float>& L, float tmin, float tmax, float* tnear) {
    constexpr int W = BvhNode::kWidth;
#if defined(__AVX__)
    if constexpr (W % 8 == 0) {
        const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
        const __m256 rel = _mm256_set1_ps(L.rel), pad = _mm256_set1_ps(L.pad);
        unsigned mask = 0;
        for (int g = 0; g < W; g += 8) {
            __m256 t0 = _mm256_set1_ps(tmin), t1 = _mm256_set1_ps(tmax);
            for (int k = 0; k < 3; ++k) {
                const __m256 o = _mm256_set1_ps(L.o[k]), inv = _mm256_set1_ps(L.inv[k]);
                const __m256 a = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(nd.box[L.near[k]] + g), o), inv);
                const __m256 b = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(nd.box[L.far[k]] + g), o), inv);
                t0 = _mm256_max_ps(a, t0);  // a > t0 ? a : t0 (NaN a: t0)
                t1 = _mm256_min_ps(b, t1);  // b < t1 ? b : t1 (NaN b: t1)
            }
            t0 = _mm256_sub_ps(t0, _mm256_add_ps(_mm256_mul_ps(_mm256_and_ps(t0, abs_mask), rel), pad));
            t1 = _mm256_add_ps(t1, _mm256_add_ps(_mm256_mul_ps(_mm256_and_ps(t1, abs_mask), rel), pad));
            _mm256_storeu_ps(tnear + g, t0);
            // Ordered compare: false for NaN (a miss, see above).
            mask |= static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(t0, t1, _CMP_LE_OQ))) << g;
        }
        return mask;
    } else
#endif
#if defined(__SSE2__) || defined(_M_X64)
    if constexpr (W % 4 == 0) {
        const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
        const __m128 rel = _mm_set1_ps(L.rel), pad = _mm_set1_ps(L.pad);
        unsigned mask = 0;
        for (int g = 0; g < W; g += 4) {
            __m128 t0 = _mm_set1_ps(tmin), t1 = _mm_set1_ps(tmax);
            for (int k = 0; k < 3; ++k) {
                const __m128 o = _mm_set1_ps(L.o[k]), inv = _mm_set1_ps(L.inv[k]);
                const __m128 a = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(nd.box[L.near[k]] + g), o), inv);
                const __m128 b = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(nd.box[L.far[k]] + g), o), inv);
                t0 = _mm_max_ps(a, t0);  // a > t0 ? a : t0 (NaN a: t0)
                t1 = _mm_min_ps(b, t1);  // b < t1 ? b : t1 (NaN b: t1)
            }
            t0 = _mm_sub_ps(t0, _mm_add_ps(_mm_mul_ps(_mm_and_ps(t0, abs_mask), rel), pad));
            t1 = _mm_add_ps(t1, _mm_add_ps(_mm_mul_ps(_mm_and_ps(t1, abs_mask), rel), pad));
            _mm_storeu_ps(tnear + g, t0);
            // cmple is an ordered compare: false for NaN (a miss, see above).
            mask |= static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t0, t1))) << g;
        }
        return mask;
    } else
#endif
    {
        return child_hits_scalar(nd, L, tmin, tmax, tnear);
    }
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
        bounds_ = Box3f{};
        float_ok_ = false;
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
        bounds_ = box;
        // Every plane a node holds lies in the world box (or is an unused lane's +-inf).
        float_ok_ = true;
        for (int k = 0; k < 3; ++k)
            float_ok_ = float_ok_ && std::fabs(box.lo[k]) <= bvh_knobs::kFloatRange &&
                        std::fabs(box.hi[k]) <= bvh_knobs::kFloatRange;
        b.threads = threads;
        b.nodes.resize(2 * n);  // a binary tree with n leaves has at most 2n - 1 nodes
        b.next.store(1);        // node 0 is the root
        parallel::with_threads(threads, [&] { b.build(0, 0, static_cast<std::uint32_t>(n), box, cbox, 0); });
        b.nodes.resize(b.next.load());
        collapse(b);
        refs_.resize(n);
        for (std::size_t i = 0; i < n; ++i) refs_[i] = b.prims[i].id;
    }

    bool empty() const { return nodes_.empty(); }
    std::size_t node_count() const { return nodes_.size(); }
    std::size_t memory_bytes() const { return nodes_.capacity() * sizeof(BvhNode) + refs_.capacity() * sizeof(std::uint32_t); }
    // Frees the references, for an owner that keeps its own per-slot copy (traverse_slots only).
    void drop_refs() { std::vector<std::uint32_t>().swap(refs_); }
    Box3f bounds() const { return bounds_; }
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
        if (float_ok_ && rb.fits_float)
            walk(float_lanes(rb), tmin, tmax, visit);
        else
            walk(double_lanes(rb), tmin, tmax, visit);
    }

    // As traverse_slots, always with the double slab test (for tests: both must visit the same).
    template <class Visit>
    void traverse_slots_double(const RayBox& rb, double tmin, const double& tmax, Visit&& visit) const {
        if (!nodes_.empty()) walk(double_lanes(rb), tmin, tmax, visit);
    }

private:
    // Deepest wide tree (each wide level takes at least one binary level), and so the stack: each
    // node on the current path has at most kWidth - 1 children pending.
    static constexpr int kStackSize = bvh_knobs::kMaxDepth * (BvhNode::kWidth - 1) + 1;

    template <class T, class Visit>
    void walk(const SlabLanes<T>& L, double tmin, const double& tmax, Visit& visit) const {
        constexpr int W = BvhNode::kWidth;
        struct Entry {
            std::uint32_t ref, count;  // a node (count 0) or a leaf's slots
            T tnear;
        };
        Entry stack[kStackSize];
        int top = 0;
        std::uint32_t ref = 0, count = 0;  // the root
        // Rounding tmin / tmax to T is covered by the relative widening (see kFloatSlack).
        const T t_min = static_cast<T>(tmin);
        for (;;) {
            if (count == 0) {
                const BvhNode& nd = nodes_[ref];
                T tn[W];
                unsigned m = child_hits(nd, L, t_min, static_cast<T>(tmax), tn);
                if (m != 0) {
                    const int i = std::countr_zero(m);
                    m &= m - 1;
                    if (m == 0) {  // one child met: the common case, no sorting
                        ref = nd.child[i], count = nd.count[i];
                        continue;
                    }
                    // Two or more: sorted by tnear (insertion sort of at most W), the farthest
                    // pushed first, so they pop nearest first; the nearest is visited now.
                    int idx[W];
                    T tv[W];
                    idx[0] = i, tv[0] = tn[i];
                    int c = 1;
                    do {
                        const int j = std::countr_zero(m);
                        m &= m - 1;
                        int p = c++;
                        for (; p > 0 && tn[j] < tv[p - 1]; --p) idx[p] = idx[p - 1], tv[p] = tv[p - 1];
                        idx[p] = j, tv[p] = tn[j];
                    } while (m != 0);
                    for (int q = c - 1; q > 0; --q) stack[top++] = Entry{nd.child[idx[q]], nd.count[idx[q]], tv[q]};
                    ref = nd.child[idx[0]], count = nd.count[idx[0]];
                    continue;
                }
            } else {
                for (std::uint32_t k = ref, e = ref + count; k < e; ++k)
                    if (!visit(k)) return;
            }
            // Next pending subtree that tmax has not culled since it was pushed (tnear is a lower
            // bound of where the ray enters it; never NaN, since its test passed).
            for (;;) {
                if (top == 0) return;
                --top;
                if (static_cast<double>(stack[top].tnear) <= tmax) break;
            }
            ref = stack[top].ref, count = stack[top].count;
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

    // A node of the binary tree: its box, and either two children (count == 0; children at index
    // and index + 1) or a leaf's primitives prims[index .. index + count).
    struct BinNode {
        float lo[3];
        std::uint32_t index;
        float hi[3];
        std::uint32_t count;
        float half_area() const {
            const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
            return x * y + y * z + z * x;
        }
    };

    struct Builder {
        BvhOptions opt;
        std::vector<Prim> prims;
        std::vector<BinNode> nodes;
        std::atomic<std::uint32_t> next{0};
        int threads = 0;

        explicit Builder(BvhOptions o) : opt(o) {}

        static int bin_of(float c, float lo, float scale, int nb) {
            const int i = static_cast<int>((c - lo) * scale);
            return std::clamp(i, 0, nb - 1);
        }

        void make_leaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box3f& box) {
            BinNode& nd = nodes[node];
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
            BinNode& nd = nodes[node];
            std::copy(box.lo, box.lo + 3, nd.lo);
            std::copy(box.hi, box.hi + 3, nd.hi);
            nd.index = child;
            nd.count = 0;
            parallel::invoke(
                n >= bvh_knobs::kParallelBuildMin, [&] { build(child, begin, mid, lbox, lc, depth + 1); },
                [&] { build(child + 1, mid, end, rbox, rc, depth + 1); });
        }
    };

    // The wide tree from the binary one. A wide node starts from the two children of a binary
    // inner node and repeatedly opens (replaces by its two children) the inner child with the
    // largest surface area, the one a ray is likeliest to enter, until it has kWidth children or
    // only leaves; each inner child left becomes a wide node in turn. Depth-first, children in
    // the binary tree's order (an opened child's two take its place), ties to the first: the
    // result depends only on the binary tree's shape.
    void collapse(const Builder& b) {
        constexpr int W = BvhNode::kWidth;
        static_assert(W >= 2 && W <= 32, "a node's lanes are the bits of an unsigned mask");
        BvhNode blank;
        for (int p = 0; p < 6; ++p)
            for (int i = 0; i < W; ++i) blank.box[p][i] = (p % 2 == 0 ? 1.0f : -1.0f) * std::numeric_limits<float>::infinity();
        for (int i = 0; i < W; ++i) blank.child[i] = 0, blank.count[i] = 0;
        // Each wide node stands for a distinct binary inner node, of which there are fewer than
        // half the nodes: no reallocation while collapsing (shrunk to fit at the end).
        nodes_.reserve(b.nodes.size() / 2 + 1);
        nodes_.assign(1, blank);
        auto set_lane = [&](std::uint32_t dst, int lane, const BinNode& s) {
            for (int k = 0; k < 3; ++k) {
                nodes_[dst].box[2 * k][lane] = s.lo[k];
                nodes_[dst].box[2 * k + 1][lane] = s.hi[k];
            }
        };
        if (b.nodes[0].count > 0) {  // the root is a leaf: one lane
            set_lane(0, 0, b.nodes[0]);
            nodes_[0].child[0] = b.nodes[0].index, nodes_[0].count[0] = b.nodes[0].count;
            return;
        }
        struct Item {
            std::uint32_t src, dst;  // a binary inner node and the wide node it becomes
        };
        std::vector<Item> stack;
        stack.push_back({0, 0});
        while (!stack.empty()) {
            const Item it = stack.back();
            stack.pop_back();
            std::uint32_t kids[W];
            int c = 2;
            kids[0] = b.nodes[it.src].index, kids[1] = b.nodes[it.src].index + 1;
            while (c < W) {
                int best = -1;
                float best_area = -1.0f;
                for (int j = 0; j < c; ++j) {
                    const BinNode& s = b.nodes[kids[j]];
                    const float area = s.half_area();
                    if (s.count == 0 && area > best_area) best = j, best_area = area;
                }
                if (best < 0) break;
                const std::uint32_t opened = kids[best];
                for (int j = c; j > best + 1; --j) kids[j] = kids[j - 1];
                kids[best] = b.nodes[opened].index, kids[best + 1] = b.nodes[opened].index + 1;
                ++c;
            }
            std::uint32_t made[W];
            int n_made = 0;
            for (int j = 0; j < c; ++j) {
                const BinNode& s = b.nodes[kids[j]];
                set_lane(it.dst, j, s);
                if (s.count > 0) {
                    nodes_[it.dst].child[j] = s.index, nodes_[it.dst].count[j] = s.count;
                } else {
                    const auto idx = static_cast<std::uint32_t>(nodes_.size());
                    nodes_.push_back(blank);
                    nodes_[it.dst].child[j] = idx, nodes_[it.dst].count[j] = 0;
                    made[n_made++] = static_cast<std::uint32_t>(j);
                }
            }
            // Pushed last child first, so the first child's subtree is laid out next.
            for (int q = n_made - 1; q >= 0; --q) stack.push_back({kids[made[q]], nodes_[it.dst].child[made[q]]});
        }
        nodes_.shrink_to_fit();  // memory_bytes counts the capacity
    }

    std::vector<BvhNode, CacheLineAllocator<BvhNode>> nodes_;
    std::vector<std::uint32_t> refs_;
    Box3f bounds_;
    bool float_ok_ = false;  // the world box is within kFloatRange: the float test may be used
};

}  // namespace hairline
