// A bounding volume hierarchy over primitives that know their bounds: binned SAH build of a binary
// tree (forked over TBB tasks for big nodes), collapsed into a wide tree whose nodes hold the boxes
// of up to kWidth children side by side (structure of arrays), so that one node's slab tests run
// as one batch of SIMD lanes; a stack-based front-to-back traversal with conservative slab tests.
//
// Boxes are rounded outward to float from the double bounds they are given, so a box always
// contains the exact one; a wide node stores its children's boxes quantised to 8 bits per plane on
// a grid of its own, rounded outward again and dequantised exactly (BvhNode), so a dequantised box
// is a float box that contains the child's float box. The wide traversal tests them in float
// when the error bound of the float test holds for the ray and the scene (RayBox::fits_float; see
// kFloatRange), and in double otherwise. Either way it treats a 0 direction component (infinite
// reciprocal) and the NaN that 0 * inf gives for an origin on a slab plane as "no constraint from
// this axis", and widens the resulting t-range (relatively, and in float also absolutely by the
// origin's rounding), so rounding can never cull a box that the ray touches.
//
// The tree's shape depends only on the input boxes, not on the number of threads that built it
// (bins are reduced in a fixed order, and the collapse into wide nodes walks the binary tree
// depth-first in child order afterwards, its small subtrees in tasks whose outputs are laid out
// in the order the walk met them).
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__AVX2__)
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
// A leaf never holds more than this many primitives: bounds the work wasted in a leaf that the
// ray only grazes. On straight.hair the SAH makes leaves of ~1.9 on average (8 is rarely reached);
// raising the node cost instead (kTraversalCost 1.5 / 2 / 3: leaves of ~2.8 / 3.6 / 5) saves
// nodes (BVH 45 / 35 / 24 bytes per segment before quantisation, against 64) but costs first-hit
// instructions (+4.7 / +9 / +17%): the primitive tests cost more than the node tests they save.
inline constexpr int kMaxLeafSize = 8;
// What a node's count byte holds: the most max_leaf_size may be.
inline constexpr int kMaxLeafCount = 255;
// Deepest tree the traversal stack supports. A balanced tree over 2^32 primitives is 32 deep; the
// SAH can go deeper on clustered data, so from kMedianDepth on nodes are halved by order instead,
// which reaches leaves of at most kMaxLeafSize within 32 more levels (n < 2^32): no leaf is ever
// larger, and no tree deeper than kMaxDepth.
inline constexpr int kMaxDepth = 64;
inline constexpr int kMedianDepth = kMaxDepth - 33;
// Nodes with at least this many primitives build their two subtrees as parallel tasks; below it
// a task costs more than it saves.
inline constexpr std::size_t kParallelBuildMin = 4096;
// Nodes with at least this many primitives bin them in parallel chunks of kBinChunk.
inline constexpr std::size_t kParallelBinMin = 65536;
inline constexpr std::size_t kBinChunk = 16384;
// Ranges of at least this many primitives are binned into two sets of bins (see bin_range).
inline constexpr std::uint32_t kTwoBinSetsMin = 256;
// The collapse into wide nodes hands binary subtrees of at most this many nodes to parallel tasks
// (the part above them is collapsed first, serially): a few hundred tasks on a big tree, each big
// enough that its buffer and the final copy cost little next to its work.
inline constexpr std::uint32_t kCollapseTaskNodes = 4096;
// Relative widening of a slab test's t-range: (b - o) * (1 / d) has at most three roundings, each
// a relative error of DBL_EPSILON / 2, so 4 DBL_EPSILON covers them with room to spare.
inline constexpr double kSlabSlack = 4.0 * DBL_EPSILON;
// Children per wide node: the binary SAH tree is collapsed until a node holds this many. A node's
// 4 children, quantised (8 bits per plane, a float origin and a power-of-two step per axis), take
// one 64-byte cache line; one axis's 8 planes are one AVX2 register (SSE2: two of 4). With 128-byte
// float nodes, 4 lanes cut instructions per ray from ~1830 to ~1000 against the binary tree on
// straight.hair (oracle-tmax traversal); 8 (one AVX register) saved ~12% more but took 82 bytes per
// segment for its half-empty nodes. The node layout is written for 4.
inline constexpr int kWidth = 4;
// Relative widening of a float slab test's t-range: the float t of a plane, (b - o_f) * inv_f,
// has three roundings of FLT_EPSILON / 2 each (the subtraction, inv rounded to float, the
// product); converting tmin / tmax to float and the widening's own arithmetic add three more.
// 2^-20 is 16 float ulps: over twice what is needed, and still far below anything the culling
// notices (a box's extent over its distance is rarely under 1e-4 in a scene).
inline constexpr float kFloatSlack = 0x1p-20f;
// The float test is used only while the world box, the ray origin and the finite reciprocals of
// the direction are all within [2^-60, 2^60] in magnitude (0 and +-inf reciprocals allowed): then
// a plane b (a dequantised one lies within a grid step, 1/254 of its node, of the world box) is
// below 2^60.1, b - o below 2^62 and t below 2^122, so nothing overflows the float range (2^128) and the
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

// The float one step from a finite f towards -inf / +inf, by its bits (the build rounds six
// planes per box: no libm call). For f != 0 the step moves the magnitude: its bits +-1 (from
// FLT_MAX up that gives +inf, as nextafter does); from +-0 it is the smallest subnormal.
inline float float_step(float f, bool up) {
    if (f == 0.0f) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
    const std::uint32_t b = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>(up == (f > 0.0f) ? b + 1 : b - 1);
}

// The nearest float at or below / at or above a double (conservative rounding).
inline float float_down(double x) {
    const float f = static_cast<float>(x);
    // f > x: f is finite (or +inf from x > FLT_MAX, stepped down to FLT_MAX, as nextafter does).
    return static_cast<double>(f) > x ? float_step(f, false) : f;
}
inline float float_up(double x) {
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? float_step(f, true) : f;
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

// Allocator whose value-less construct default-initialises (leaves a trivial type uninitialised),
// for arrays that are written in full before they are read: resize then costs no clearing.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) {}
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... A>
    void construct(U* p, A&&... a) {
        ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
};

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

// A wide node, 64 bytes (one cache line): the boxes of up to kWidth children, quantised to
// 8 bits per plane on a per-node, per-axis grid origin[k] + j scale(k), j = 0 .. 255
// (q[k][0][i] and q[k][1][i] are child i's lower and upper bound on axis k in grid steps, so one
// axis's 8 planes are 8 contiguous bytes: one AVX2 load and convert). Child i is an inner node
// nodes[child[i]] (count[i] == 0), a leaf with the primitive references
// refs[child[i] .. child[i] + count[i]) (count[i] > 0), or unused (bit i of lanes clear).
//
// The grid (see quantize_grid) is chosen so that every grid point is a float exactly, and each
// child's planes are rounded outward onto it: the dequantised child box (lane_box) is a float box
// that contains the child's exact float box, and origin + j * scale evaluates to that float with
// no rounding at all, in any order, fused or not, in float or double. The traversal's slab test
// therefore sees float planes exactly as the float nodes before did, and its error argument
// (RayBox, kFloatSlack) holds unchanged for the dequantised boxes; the boxes are only a little
// larger (under one grid step, 1/254 of the node's extent, per plane).
//
// An axis on which the node's box is not finite (or empty: every child empty) has origin NaN: all
// its planes dequantise to NaN, which the slab tests read as "no constraint from this axis"
// (conservative: such a node is entered whenever the other axes allow).
struct alignas(64) BvhNode {
    static constexpr int kWidth = bvh_knobs::kWidth;
    float origin[3];
    std::uint8_t lanes;       // bit i: lane i is used (read as the low byte of a 32-bit word)
    std::uint8_t pad_;
    std::uint16_t step[3];    // the grid step per axis, a power of two: the top 16 bits of its float
    std::uint8_t count[kWidth];
    std::uint8_t q[3][2][kWidth];
    std::uint32_t child[kWidth];

    float scale(int k) const { return std::bit_cast<float>(static_cast<std::uint32_t>(step[k]) << 16); }
    bool used(int i) const { return (lanes >> i) & 1u; }
    // The lanes mask as a 32-bit word whose bits above kWidth are not zero (the bytes after it):
    // only to be and-ed with a mask that has none there.
    std::uint32_t lanes_word() const {
        std::uint32_t w;
        std::memcpy(&w, &lanes, sizeof w);
        return w;
    }
    // Plane side (0: lo, 1: hi) of child i on axis k, exactly (NaN for a NaN axis).
    float plane(int k, int side, int i) const { return origin[k] + static_cast<float>(q[k][side][i]) * scale(k); }
    // Child i's dequantised box; +-inf on a NaN axis (it bounds nothing there).
    Box3f lane_box(int i) const {
        Box3f b;
        for (int k = 0; k < 3; ++k) {
            const bool nan = std::isnan(origin[k]);
            b.lo[k] = nan ? -std::numeric_limits<float>::infinity() : plane(k, 0, i);
            b.hi[k] = nan ? std::numeric_limits<float>::infinity() : plane(k, 1, i);
        }
        return b;
    }
};
static_assert(sizeof(BvhNode) == 64 && bvh_knobs::kWidth == 4, "the node layout is for 4 lanes in one cache line");
static_assert(std::is_trivially_copyable_v<BvhNode> && offsetof(BvhNode, q) == 24 && offsetof(BvhNode, child) == 48);

// The grid of one axis of a node whose box is [L, H] there: origin and step 2^e, the finest step
// for which
//   - every grid point origin + j step, j = 0 .. 255, is a float exactly (a multiple of the step
//     below 2^24 steps in magnitude; steps are normal floats, 2^-126 at the least), so that
//     dequantising rounds nowhere,
//   - origin <= L (origin = L rounded down to a multiple of the step) and origin + 255 step >= H,
//   - every grid point is within the float range (finite).
// False where [L, H] is empty or not finite, or no such grid stays within the float range (the
// axis then bounds nothing: origin NaN; only for boxes near FLT_MAX).
inline bool quantize_grid(float L, float H, float& origin, int& e_out) {
    if (!(L <= H) || !std::isfinite(L) || !std::isfinite(H)) return false;
    // 2^e and floor(log2 |x|) by the bits (the build quantises every node: no libm calls).
    const auto pow2 = [](int e) { return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52); };
    const auto log2_floor = [](double x) {  // x > 0, normal in double (every float is)
        return static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff) - 1023;
    };
    const double lo = L, hi = H;
    const double m = std::max(std::fabs(lo), std::fabs(hi));
    int e = -126;
    if (m > 0.0) e = std::max(e, log2_floor(m) - 23);  // the float spacing at m: exact grid points
    const double ext = hi - lo;                         // rounds at most by half a double ulp
    if (ext > 0.0) e = std::max(e, log2_floor(ext * (1.0 / 254.0)));  // a start: the loop checks
    for (; e <= 127; ++e) {
        const double s = pow2(e);
        // floor(lo / s) s, exact: lo / s and back are power-of-two scalings, and |lo / s| <= 2^24
        // here (e is at least the float spacing at m), so the truncation to an integer is exact.
        const double ls = lo / s;
        double fl = static_cast<double>(static_cast<std::int64_t>(ls));
        if (fl > ls) fl -= 1.0;
        const double o = fl * s;
        const double top = o + 255.0 * s;         // exact: both multiples of s, far below 2^53 s
        const double limit = pow2(e + 24);
        if (!(top >= hi)) continue;
        if (!(std::fabs(o) < limit && std::fabs(top) <= limit)) continue;
        // A coarser step would only move them further out.
        constexpr double kMax = std::numeric_limits<float>::max();
        if (!(std::fabs(o) <= kMax && std::fabs(top) <= kMax)) return false;
        origin = static_cast<float>(o);  // exact (a multiple of s below 2^24 s)
        e_out = e;
        return true;
    }
    return false;
}

// The grid steps j_lo <= j_hi (the tightest) whose planes contain [lo, hi], for lo and hi within
// the node's box [L, H] on this axis, on its grid (origin o, step 2^e); an empty [lo, hi] gives
// 255, 0 (inverted: conservative, the slab tests may or may not cull it).
inline void quantize_planes(float lo, float hi, float origin, int e, std::uint8_t& jlo, std::uint8_t& jhi) {
    if (!(lo <= hi)) {
        jlo = 255, jhi = 0;
        return;
    }
    const double s = std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52), o = origin;
    const double inv_s = std::bit_cast<double>(static_cast<std::uint64_t>(1023 - e) << 52);  // 1 / s
    // o <= L <= lo <= hi <= H <= o + 255 s, and rounding is monotone, so both quotients are in
    // [0, 255] (truncation is floor). The differences may round (lo and o are floats of different
    // magnitudes), by far less than a step: one correction each way, against the exact grid
    // points, makes them exact.
    const double fa = (static_cast<double>(lo) - o) * inv_s;
    const double fb = (static_cast<double>(hi) - o) * inv_s;
    int a = static_cast<int>(fa), b = static_cast<int>(fb);
    b += static_cast<double>(b) < fb;  // ceil
    if (a > 0 && o + a * s > lo) --a;
    if (a < 255 && o + (a + 1) * s <= lo) ++a;
    if (b < 255 && o + b * s < hi) ++b;
    if (b > 0 && o + (b - 1) * s >= hi) --b;
    jlo = static_cast<std::uint8_t>(a), jhi = static_cast<std::uint8_t>(b);
}

// Fills node's grid and lanes from the children's float boxes (n of them, n <= kWidth).
inline void quantize_node(BvhNode& nd, const Box3f* box, int n) {
    Box3f all;
    for (int i = 0; i < n; ++i) all.grow(box[i]);
    nd.lanes = static_cast<std::uint8_t>((1u << n) - 1u);
    nd.pad_ = 0;
    for (int k = 0; k < 3; ++k) {
        float o;
        int e;
        if (!quantize_grid(all.lo[k], all.hi[k], o, e)) {
            nd.origin[k] = std::numeric_limits<float>::quiet_NaN();
            nd.step[k] = static_cast<std::uint16_t>(127u << 7);  // step 1: the planes are NaN anyway
            for (int i = 0; i < BvhNode::kWidth; ++i) nd.q[k][0][i] = 0, nd.q[k][1][i] = 0;
            continue;
        }
        nd.origin[k] = o, nd.step[k] = static_cast<std::uint16_t>((e + 127) << 7);  // 2^e: e + 127 in 1 .. 254
        for (int i = 0; i < BvhNode::kWidth; ++i) {
            if (i < n)
                quantize_planes(box[i].lo[k], box[i].hi[k], o, e, nd.q[k][0][i], nd.q[k][1][i]);
            else
                nd.q[k][0][i] = 255, nd.q[k][1][i] = 0;
        }
    }
}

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
// reciprocal direction, which side of each axis is entered (near: 0 for lo, 1 for hi) and left
// (far), and the widening of t: relative (rel) and absolute (pad).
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
        L.near[k] = r.neg[k] ? 1 : 0, L.far[k] = r.neg[k] ? 0 : 1;
    }
    L.rel = bvh_knobs::kFloatSlack, L.pad = r.pad;
    return L;
}

inline SlabLanes<double> double_lanes(const RayBox& r) {
    SlabLanes<double> L;
    for (int k = 0; k < 3; ++k) {
        L.o[k] = r.o[k], L.inv[k] = r.inv[k];
        L.near[k] = r.neg[k] ? 1 : 0, L.far[k] = r.neg[k] ? 0 : 1;
    }
    // The origin is exact in double; the pad covers a product that underflows (as in float).
    L.rel = bvh_knobs::kSlabSlack, L.pad = std::numeric_limits<double>::min();
    return L;
}

// The slab tests of all children of a node: bit i of the result is set when the ray may meet
// child i's (dequantised) box for some t in [tmin, tmax], and tnear[i] is then a lower bound of
// where it enters. In float with AVX2 / SSE2 where the compiler targets them, otherwise, and in
// double, as plain loops over the lanes. Unused lanes are masked out (nd.lanes).
//
// The planes are dequantised exactly (see BvhNode), so each test is the float (or double) slab
// test of a float box, with the same roundings as before quantisation.
//
// NaN: with d_k = 0 (inv = +-inf) and the origin on a plane of the axis, (b - o) * inv is
// 0 * inf = NaN, and a NaN axis of the node (origin NaN) gives NaN planes. The running max / min
// are `x > t0 ? x : t0` (x86's maxps(x, t0) is exactly that), so a NaN x leaves them as they are:
// no constraint from that axis, right since the ray lies in the closed slab (or the axis bounds
// nothing). t0 and t1 start from tmin and tmax and so are never NaN themselves; the widening
// gives NaN only from inf - inf, i.e. t0 = +inf or t1 = -inf, which is an origin strictly outside
// a slab with d_k = 0: a miss, which the final `t0 <= t1` (false for NaN) reports.
template <class T>
HAIRLINE_ALWAYS_INLINE unsigned child_hits_scalar(const BvhNode& nd, const SlabLanes<T>& L, T tmin, T tmax, T* tnear) {
    unsigned mask = 0;
    T o[3], s[3];
    for (int k = 0; k < 3; ++k) o[k] = static_cast<T>(nd.origin[k]), s[k] = static_cast<T>(nd.scale(k));
    for (int i = 0; i < BvhNode::kWidth; ++i) {
        T t0 = tmin, t1 = tmax;
        for (int k = 0; k < 3; ++k) {
            // Exact in float and in double: grid points are floats (BvhNode).
            const T pn = o[k] + static_cast<T>(nd.q[k][L.near[k]][i]) * s[k];
            const T pf = o[k] + static_cast<T>(nd.q[k][L.far[k]][i]) * s[k];
            const T a = (pn - L.o[k]) * L.inv[k];
            const T b = (pf - L.o[k]) * L.inv[k];
            t0 = a > t0 ? a : t0;
            t1 = b < t1 ? b : t1;
        }
        t0 -= std::fabs(t0) * L.rel + L.pad;
        t1 += std::fabs(t1) * L.rel + L.pad;
        tnear[i] = t0;
        mask |= static_cast<unsigned>(t0 <= t1) << i;
    }
    return mask & nd.lanes;
}

inline unsigned child_hits(const BvhNode& nd, const SlabLanes<double>& L, double tmin, double tmax, double* tnear) {
    return child_hits_scalar(nd, L, tmin, tmax, tnear);
}

#if defined(__AVX2__) && defined(__FMA__)
// The float test's per-ray vectors for AVX2: one axis's 8 planes (lo of lanes 0-3, hi of lanes
// 0-3) are permuted so that the entered planes come first (perm), and the far half is negated
// (inv8 = [inv x4, -inv x4]): then max over the axes of (p - o) inv8 gives [t0 | -t1] in one
// register (max(-x, -y) = -min(x, y) exactly, and a NaN leaves the maximum as it is, as above).
struct FloatLanes8 {
    __m256i perm[3];
    __m256 o[3], inv8[3];
    __m256 tmin8;
    __m256 rel, pad;
    explicit FloatLanes8(const SlabLanes<float>& L, float tmin) {
        for (int k = 0; k < 3; ++k) {
            perm[k] = L.near[k] == 0 ? _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7) : _mm256_setr_epi32(4, 5, 6, 7, 0, 1, 2, 3);
            o[k] = _mm256_set1_ps(L.o[k]);
            inv8[k] = _mm256_setr_ps(L.inv[k], L.inv[k], L.inv[k], L.inv[k], -L.inv[k], -L.inv[k], -L.inv[k], -L.inv[k]);
        }
        tmin8 = _mm256_set1_ps(tmin);
        rel = _mm256_set1_ps(L.rel), pad = _mm256_set1_ps(L.pad);
    }
};

// A node's 8 planes on axis k, dequantised: lo of lanes 0-3, then hi of lanes 0-3.
HAIRLINE_ALWAYS_INLINE __m256 node_planes8(const BvhNode& nd, int k) {
    // The grid step: its top 16 bits broadcast to both halves of each 32-bit lane, the low half
    // shifted out.
    const __m256 s = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_set1_epi16(static_cast<short>(nd.step[k])), 16));
    const __m256i q = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(nd.q[k])));
    // Exact (a grid point): fused or not, the same float.
    return _mm256_fmadd_ps(_mm256_cvtepi32_ps(q), s, _mm256_broadcast_ss(nd.origin + k));
}

HAIRLINE_ALWAYS_INLINE unsigned child_hits8(const BvhNode& nd, const FloatLanes8& L, __m256 start, float* tnear) {
    __m256 acc = start;  // [t0 | -t1] starts from [tmin | -tmax]
    for (int k = 0; k < 3; ++k) {
        const __m256 p = _mm256_permutevar8x32_ps(node_planes8(nd, k), L.perm[k]);  // entered planes first
        acc = _mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(p, L.o[k]), L.inv8[k]), acc);  // NaN: acc
    }
    // Widened: t0 - (|t0| rel + pad), and -(t1 + (|t1| rel + pad)) the same way.
    const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
    acc = _mm256_sub_ps(acc, _mm256_fmadd_ps(_mm256_and_ps(acc, abs_mask), L.rel, L.pad));
    const __m128 t0 = _mm256_castps256_ps128(acc);
    const __m128 t1 = _mm_xor_ps(_mm256_extractf128_ps(acc, 1), _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u))));
    _mm_storeu_ps(tnear, t0);
    // Ordered compare: false for NaN (a miss, see above).
    return static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t0, t1))) & nd.lanes_word();
}
#endif

HAIRLINE_ALWAYS_INLINE unsigned child_hits(const BvhNode& nd, const SlabLanes<float>& L, float tmin, float tmax, float* tnear) {
#if defined(__SSE2__) || defined(_M_X64)
    // Planes of the 4 lanes, dequantised (exactly) 4 at a time, then the slab test as for float
    // boxes.
    const __m128i zero = _mm_setzero_si128();
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    __m128 t0 = _mm_set1_ps(tmin), t1 = _mm_set1_ps(tmax);
    for (int k = 0; k < 3; ++k) {
        const __m128i w = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(nd.q[k])), zero);
        const __m128 qlo = _mm_cvtepi32_ps(_mm_unpacklo_epi16(w, zero)), qhi = _mm_cvtepi32_ps(_mm_unpackhi_epi16(w, zero));
        const __m128 s = _mm_set1_ps(nd.scale(k)), org = _mm_set1_ps(nd.origin[k]);
        const __m128 plo = _mm_add_ps(_mm_mul_ps(qlo, s), org), phi = _mm_add_ps(_mm_mul_ps(qhi, s), org);
        const __m128 o = _mm_set1_ps(L.o[k]), inv = _mm_set1_ps(L.inv[k]);
        const __m128 a = _mm_mul_ps(_mm_sub_ps(L.near[k] == 0 ? plo : phi, o), inv);
        const __m128 b = _mm_mul_ps(_mm_sub_ps(L.near[k] == 0 ? phi : plo, o), inv);
        t0 = _mm_max_ps(a, t0);  // a > t0 ? a : t0 (NaN a: t0)
        t1 = _mm_min_ps(b, t1);  // b < t1 ? b : t1 (NaN b: t1)
    }
    const __m128 rel = _mm_set1_ps(L.rel), pad = _mm_set1_ps(L.pad);
    t0 = _mm_sub_ps(t0, _mm_add_ps(_mm_mul_ps(_mm_and_ps(t0, abs_mask), rel), pad));
    t1 = _mm_add_ps(t1, _mm_add_ps(_mm_mul_ps(_mm_and_ps(t1, abs_mask), rel), pad));
    _mm_storeu_ps(tnear, t0);
    // cmple is an ordered compare: false for NaN (a miss, see above).
    return static_cast<unsigned>(_mm_movemask_ps(_mm_cmple_ps(t0, t1))) & nd.lanes_word();
#else
    return child_hits_scalar(nd, L, tmin, tmax, tnear);
#endif
}

// Whether Bvh::traverse_packet tests several rays per SIMD register (AVX2 with FMA), or walks them
// one by one.
#if defined(__AVX2__) && defined(__FMA__)
inline constexpr bool kHasPackets = true;
#else
inline constexpr bool kHasPackets = false;
#endif

// A node's slab tests for one ray, in precision T, with what can be set up once per ray.
// set_tmax is called whenever tmax may have changed (at the start and after each leaf).
template <class T>
struct NodeTest {
    SlabLanes<T> L;
    T tmin, tmax = 0;
    NodeTest(const SlabLanes<T>& l, T t) : L(l), tmin(t) {}
    void set_tmax(T t) { tmax = t; }
    HAIRLINE_ALWAYS_INLINE unsigned operator()(const BvhNode& nd, T* tnear) const { return child_hits(nd, L, tmin, tmax, tnear); }
};

#if defined(__AVX2__) && defined(__FMA__)
template <>
struct NodeTest<float> {
    FloatLanes8 L8;
    __m256 start;  // [tmin x4 | -tmax x4]
    NodeTest(const SlabLanes<float>& l, float t) : L8(l, t), start(L8.tmin8) {}
    void set_tmax(float t) { start = _mm256_blend_ps(L8.tmin8, _mm256_set1_ps(-t), 0xF0); }
    HAIRLINE_ALWAYS_INLINE unsigned operator()(const BvhNode& nd, float* tnear) const { return child_hits8(nd, L8, start, tnear); }
};
#endif

struct BvhOptions {
    int bins = bvh_knobs::kBins;
    float traversal_cost = bvh_knobs::kTraversalCost;
    float primitive_cost = bvh_knobs::kPrimitiveCost;
    int max_leaf_size = bvh_knobs::kMaxLeafSize;
    // Depth from which nodes are halved by order (at most kMedianDepth; lower only for tests).
    int median_depth = bvh_knobs::kMedianDepth;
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
        opt.max_leaf_size = std::clamp(opt.max_leaf_size, 1, bvh_knobs::kMaxLeafCount);
        opt.median_depth = std::clamp(opt.median_depth, 0, bvh_knobs::kMedianDepth);
        Builder b{opt};
        b.prims.resize(n);
        parallel::for_chunks(n, 8192, threads, [&](std::size_t i0, std::size_t i1) {
            for (std::size_t i = i0; i < i1; ++i) {
                Prim& p = b.prims[i];
                std::copy(boxes[i].lo, boxes[i].lo + 3, p.lo);
                std::copy(boxes[i].hi, boxes[i].hi + 3, p.hi);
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
        // Every plane a node holds lies within a grid step of the world box (kFloatRange), or
        // is NaN (an axis without a grid).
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

    // As traverse_slots, in no particular order (the children of a node as they lie): for queries
    // that visit every leaf met (all crossings), where sorting the children by distance buys
    // nothing. (A closed any hit stays ordered: on camera rays the near occluder found first ends
    // it sooner, 1-2% faster in wall time though it costs a few more instructions.)
    template <class Visit>
    void traverse_slots_unordered(const RayBox& rb, double tmin, const double& tmax, Visit&& visit) const {
        if (nodes_.empty()) return;
        if (float_ok_ && rb.fits_float)
            walk<false>(float_lanes(rb), tmin, tmax, visit);
        else
            walk<false>(double_lanes(rb), tmin, tmax, visit);
    }

    // As traverse_slots, always with the double slab test (for tests: both must visit the same).
    template <class Visit>
    void traverse_slots_double(const RayBox& rb, double tmin, const double& tmax, Visit&& visit) const {
        if (!nodes_.empty()) walk(double_lanes(rb), tmin, tmax, visit);
    }

    // Whether traverse_packet can take this ray (it tests in float only).
    bool packet_ready(const RayBox& rb) const { return kHasPackets && float_ok_ && rb.fits_float; }

    // As traverse_slots for up to kPacket rays at once (lane j: ray j, where bit j of `lanes` is
    // set): every node is fetched and its children's boxes are tested once for all the rays in it
    // (one SIMD register of lanes per child), and a subtree is entered by the lanes whose rays meet
    // its box, nearest first (by the least entry of the lanes that meet it). visit(j, slot)
    // returns false to stop ray j; it may lower *tmax[j], which culls what is left behind it for
    // that ray. Each ray's slab tests are its single-ray float test's, lane by lane, so every leaf
    // whose box it meets before its tmax is visited for it, in an order that may differ from its
    // own walk's (and a leaf whose entry's lower bound lies within the tests' widening past tmax
    // may be visited by one walk and culled by the other). A ray that is not packet_ready (and
    // every ray without AVX2 and FMA: kHasPackets false) takes the single-ray walk.
    // Ordered = false enters a node's children as they lie, not nearest first: for walks that
    // visit every leaf met (all crossings), where the order buys nothing.
    static constexpr int kPacket = 8;
    template <bool Ordered = true, class Visit>
    void traverse_packet(const RayBox* const* rb, unsigned lanes, const double* tmin, const double* const* tmax,
                         Visit&& visit) const {
        if (nodes_.empty() || lanes == 0) return;
        unsigned ready = 0;
        for (int j = 0; j < kPacket; ++j)
            if (((lanes >> j) & 1u) && packet_ready(*rb[j])) ready |= 1u << j;
        // The rest (and every ray without AVX2) one by one, as traverse_slots.
        for (int j = 0; j < kPacket; ++j) {
            if (!((lanes & ~ready) >> j & 1u)) continue;
            traverse_slots(*rb[j], tmin[j], *tmax[j], [&](std::uint32_t k) { return visit(j, k); });
        }
#if defined(__AVX2__) && defined(__FMA__)
        if (ready != 0) walk_packet<Ordered>(rb, ready, tmin, tmax, visit);
#endif
    }

private:
    // Deepest wide tree (each wide level takes at least one binary level), and so the stack: each
    // node on the current path has at most kWidth - 1 children pending.
    static constexpr int kStackSize = bvh_knobs::kMaxDepth * (BvhNode::kWidth - 1) + 1;

    template <bool Ordered = true, class T, class Visit>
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
        NodeTest<T> test(L, static_cast<T>(tmin));
        test.set_tmax(static_cast<T>(tmax));
        for (;;) {
            if (count == 0) {
                const BvhNode& nd = nodes_[ref];
                T tn[W];
                unsigned m = test(nd, tn);
                if (m != 0) {
                    const int i = std::countr_zero(m);
                    m &= m - 1;
                    if (m == 0) {  // one child met: the common case, no sorting
                        ref = nd.child[i], count = nd.count[i];
                        continue;
                    }
                    if constexpr (!Ordered) {  // the first now, the others pushed as they lie
                        do {
                            const int j = std::countr_zero(m);
                            m &= m - 1;
                            stack[top++] = Entry{nd.child[j], nd.count[j], tn[j]};
                        } while (m != 0);
                        ref = nd.child[i], count = nd.count[i];
                        continue;
                    }
                    if ((m & (m - 1)) == 0) {  // two: the nearer now, the farther pushed
                        int j = std::countr_zero(m);
                        int a = i;
                        if (tn[j] < tn[a]) std::swap(a, j);  // ties: the lower lane first, as below
                        stack[top++] = Entry{nd.child[j], nd.count[j], tn[j]};
                        ref = nd.child[a], count = nd.count[a];
                        continue;
                    }
                    if (const unsigned rest = m & (m - 1); (rest & (rest - 1)) == 0) {
                        // three: sorted by three compare-exchanges of neighbours that swap only
                        // when strictly out of order (stable, as the insertion sort below)
                        int a = i, b = std::countr_zero(m), c = std::countr_zero(rest);
                        if (tn[b] < tn[a]) std::swap(a, b);
                        if (tn[c] < tn[b]) std::swap(b, c);
                        if (tn[b] < tn[a]) std::swap(a, b);
                        stack[top++] = Entry{nd.child[c], nd.count[c], tn[c]};
                        stack[top++] = Entry{nd.child[b], nd.count[b], tn[b]};
                        ref = nd.child[a], count = nd.count[a];
                        continue;
                    }
                    // Four: sorted by tnear (insertion sort), the farthest pushed first, so they
                    // pop nearest first; the nearest is visited now.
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
                test.set_tmax(static_cast<T>(tmax));  // the visits may have lowered it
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

#if defined(__AVX2__) && defined(__FMA__)
    // traverse_packet's walk of the rays in `lanes` (all packet_ready). Per child, lane j holds
    // ray j's float slab test with child_hits8's values for that ray alone: the entered plane by
    // the sign of its direction, a NaN entry or exit leaving the range as it is, the same
    // widening (fused) and the ordered compare; a node's result counts only for the lanes that
    // reached it, and a pending subtree keeps its lanes' entries, so that a ray whose tmax dropped
    // below its own entry leaves it when it is popped.
    template <bool Ordered, class Visit>
    void walk_packet(const RayBox* const* rb, unsigned lanes, const double* tmin, const double* const* tmax,
                     Visit& visit) const {
        constexpr int W = BvhNode::kWidth;
        alignas(32) float o[3][kPacket], inv[3][kPacket], pad[kPacket], t_lo[kPacket], t_hi[kPacket];
        for (int j = 0; j < kPacket; ++j) {
            const bool on = (lanes >> j) & 1u;
            // A 0 direction component as +inf whatever its sign (see below).
            for (int k = 0; k < 3; ++k) {
                const float iv = on ? rb[j]->invf[k] : 0.0f;
                o[k][j] = on ? rb[j]->of[k] : 0.0f;
                inv[k][j] = std::isinf(iv) ? std::numeric_limits<float>::infinity() : iv;
            }
            pad[j] = on ? rb[j]->pad : 0.0f;
            // Rounding tmin / tmax to float is covered by the relative widening (see kFloatSlack).
            t_lo[j] = on ? static_cast<float>(tmin[j]) : std::numeric_limits<float>::infinity();
            t_hi[j] = on ? static_cast<float>(*tmax[j]) : -std::numeric_limits<float>::infinity();
        }
        __m256 O[3], INV[3];
        for (int k = 0; k < 3; ++k) O[k] = _mm256_load_ps(o[k]), INV[k] = _mm256_load_ps(inv[k]);
        const __m256 PAD = _mm256_load_ps(pad), TMIN = _mm256_load_ps(t_lo);
        const __m256 REL = _mm256_set1_ps(bvh_knobs::kFloatSlack);
        const __m256 ABS = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
        const __m256 INF = _mm256_set1_ps(std::numeric_limits<float>::infinity());
        __m256 TMAX = _mm256_load_ps(t_hi);
        struct alignas(32) Entry {
            __m256 tnear;  // per lane: a lower bound of where that ray enters (inf where not met)
            std::uint32_t ref, count;
            unsigned mask;
        };
        Entry stack[kStackSize];
        int top = 0;
        std::uint32_t ref = 0, count = 0;
        unsigned mask = lanes, alive = lanes;
        for (;;) {
            if (count == 0) {
                const BvhNode& nd = nodes_[ref];
                // The node's planes, dequantised as child_hits8 does (node_planes8).
                alignas(32) float pl[3][2 * W];
                for (int k = 0; k < 3; ++k) _mm256_store_ps(pl[k], node_planes8(nd, k));
                // The lanes that reached this node, as a vector mask.
                const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
                const __m256 here = _mm256_castsi256_ps(
                    _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(mask)), bit), bit));
                __m256 tn[W];
                float key[W];
                unsigned hit[W];
                int idx[W], c = 0;
                for (int i = 0; i < W; ++i) {
                    if (!nd.used(i)) continue;
                    __m256 t0 = TMIN, t1 = TMAX;
                    for (int k = 0; k < 3; ++k) {
                        const __m256 a = _mm256_mul_ps(_mm256_sub_ps(_mm256_broadcast_ss(&pl[k][i]), O[k]), INV[k]);
                        const __m256 b = _mm256_mul_ps(_mm256_sub_ps(_mm256_broadcast_ss(&pl[k][W + i]), O[k]), INV[k]);
                        // Entry min(a, b), exit max(a, b) where inv is finite. With d_k = 0 (inv =
                        // +inf) a plane through the origin gives NaN, which must leave t0 and t1 as
                        // they are (the ray lies in the closed slab): min_ps / max_ps return their
                        // second operand where either is NaN, so the entry takes a's NaN (origin on
                        // lo; b = +inf then is no bound) and the exit b's (origin on hi; a = -inf),
                        // and max_ps(NaN, t0), min_ps(NaN, t1) keep t0, t1. (An inv of -inf would
                        // put the infinities the other way round: hence +inf for both signs.)
                        t0 = _mm256_max_ps(_mm256_min_ps(b, a), t0);
                        t1 = _mm256_min_ps(_mm256_max_ps(a, b), t1);
                    }
                    t0 = _mm256_sub_ps(t0, _mm256_fmadd_ps(_mm256_and_ps(t0, ABS), REL, PAD));
                    t1 = _mm256_add_ps(t1, _mm256_fmadd_ps(_mm256_and_ps(t1, ABS), REL, PAD));
                    // Ordered: false for NaN.
                    const __m256 met = _mm256_and_ps(_mm256_cmp_ps(t0, t1, _CMP_LE_OQ), here);
                    const unsigned m = static_cast<unsigned>(_mm256_movemask_ps(met));
                    if (m == 0) continue;
                    const __m256 e = _mm256_blendv_ps(INF, t0, met);  // the lanes' entries, kept per lane
                    if constexpr (!Ordered) {  // as they lie
                        hit[c] = m, idx[c] = i, tn[c] = e;
                        ++c;
                        continue;
                    }
                    // The children are ordered by the least entry of the lanes that met each (0-2%
                    // faster than the first such lane's entry, which costs fewer instructions).
                    __m128 h = _mm_min_ps(_mm256_castps256_ps128(e), _mm256_extractf128_ps(e, 1));
                    h = _mm_min_ps(h, _mm_movehl_ps(h, h));
                    h = _mm_min_ss(h, _mm_shuffle_ps(h, h, 1));
                    const float kv = _mm_cvtss_f32(h);
                    // Insertion by key, stable (ties keep the lower lane first).
                    int p = c++;
                    for (; p > 0 && kv < key[p - 1]; --p) key[p] = key[p - 1], hit[p] = hit[p - 1], idx[p] = idx[p - 1], tn[p] = tn[p - 1];
                    key[p] = kv, hit[p] = m, idx[p] = i, tn[p] = e;
                }
                if (c > 0) {
                    for (int q = c - 1; q > 0; --q) stack[top++] = Entry{tn[q], nd.child[idx[q]], nd.count[idx[q]], hit[q]};
                    ref = nd.child[idx[0]], count = nd.count[idx[0]], mask = hit[0];
                    continue;
                }
            } else {
                // Ray by ray over the leaf's slots (one ray's state stays at hand).
                for (unsigned m = mask; m != 0; m &= m - 1) {
                    const int j = std::countr_zero(m);
                    for (std::uint32_t k = ref, e = ref + count; k < e; ++k)
                        if (!visit(j, k)) {
                            alive &= ~(1u << j);
                            break;
                        }
                }
                alignas(32) float th[kPacket];
                for (int j = 0; j < kPacket; ++j)
                    th[j] = ((alive >> j) & 1u) ? static_cast<float>(*tmax[j]) : -std::numeric_limits<float>::infinity();
                TMAX = _mm256_load_ps(th);  // the visits may have lowered them
                if (alive == 0) return;
            }
            // Next pending subtree that some live lane's tmax has not culled since it was pushed.
            for (;;) {
                if (top == 0) return;
                --top;
                const unsigned keep = static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(stack[top].tnear, TMAX, _CMP_LE_OQ)));
                mask = stack[top].mask & alive & keep;
                if (mask != 0) break;
            }
            ref = stack[top].ref, count = stack[top].count;
        }
    }
#endif

private:
    // A bin: raw floats (no default member initialisers), so that the bins can be left
    // uninitialised and only those in use reset: clearing all of them for every node costs more
    // than binning the small nodes. Four lanes per corner (the fourth unused) so that a box grows
    // by one SIMD min and max; x = a < b ? a : b and its mirror are exactly what _mm_min_ps and
    // _mm_max_ps compute, NaN included, so both paths give the same bins.
    struct Bin {
        alignas(16) float lo[4];
        alignas(16) float hi[4];
        std::uint32_t count;
        void clear() {
            for (int k = 0; k < 4; ++k) {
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
        void grow(const Bin& o) {
#if defined(__SSE2__) || defined(_M_X64)
            _mm_store_ps(lo, _mm_min_ps(_mm_load_ps(o.lo), _mm_load_ps(lo)));
            _mm_store_ps(hi, _mm_max_ps(_mm_load_ps(o.hi), _mm_load_ps(hi)));
#else
            grow(o.lo, o.hi);
#endif
        }
        void merge(const Bin& o) {
            grow(o);
            count += o.count;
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
    // Raw floats (trivially constructible, like BinNode): the build's arrays are left
    // uninitialised until written, not cleared first.
    struct Prim {
        float lo[3], hi[3];  // box
        float c[3];          // centroid
        std::uint32_t id;
    };
    static_assert(std::is_trivially_default_constructible_v<Prim>);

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
        std::vector<Prim, DefaultInitAllocator<Prim>> prims;
        std::vector<BinNode, DefaultInitAllocator<BinNode>> nodes;
        std::atomic<std::uint32_t> next{0};
        int threads = 0;
        // A subtree built by one task takes its nodes from a block it reserves at its root: one
        // atomic add per task instead of one per node, so that tasks on different cores do not
        // pass the shared counter's cache line back and forth for every node. A binary tree over
        // m primitives has at most 2m - 1 nodes, so the block holds 2m - 2 below the root and the
        // total stays within the 2n - 1 reserved; a block's unused tail is marked kHole.
        struct Block {
            std::uint32_t next, end;
        };
        static constexpr std::uint32_t kHole = 0xFFFFFFFFu;  // BinNode::index of an unused node

        explicit Builder(BvhOptions o) : opt(o) {}

        // The bin of centroid coordinate c: clamped in float before truncation (the same in the
        // SIMD binning), so that a NaN (an infinite extent gives scale 0 and inf * 0) lands in 0.
        static int bin_of(float c, float lo, float scale, int nb) {
            float f = (c - lo) * scale;
            f = f > 0.0f ? f : 0.0f;
            const float top = static_cast<float>(nb - 1);
            f = f < top ? f : top;
            return static_cast<int>(f);
        }

        void make_leaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box3f& box) {
            BinNode& nd = nodes[node];
            std::copy(box.lo, box.lo + 3, nd.lo);
            std::copy(box.hi, box.hi + 3, nd.hi);
            nd.index = begin;
            nd.count = end - begin;
        }

        // Bins prims[begin, end) into `bins`. Two sets of bins take alternate primitives and are
        // merged at the end: neighbouring primitives often land in the same bin, and one set
        // would chain each update on the previous one's store.
        void bin_range(std::uint32_t begin, std::uint32_t end, const Box3f& cbox, const float* scale, int nb,
                       Bins& bins) const {
            // (Only for ranges big enough to repay resetting and merging a second set.)
            Bins second;
            const bool two = end - begin >= bvh_knobs::kTwoBinSetsMin;
            if (two) second.reset(nb);
            Bins* set[2] = {&bins, two ? &second : &bins};
#if defined(__SSE2__) || defined(_M_X64)
            const __m128 lo4 = _mm_setr_ps(cbox.lo[0], cbox.lo[1], cbox.lo[2], 0.0f);
            const __m128 sc4 = _mm_setr_ps(scale[0], scale[1], scale[2], 0.0f);
            const __m128 top4 = _mm_set1_ps(static_cast<float>(nb - 1)), zero = _mm_setzero_ps();
            for (std::uint32_t i = begin; i < end; ++i) {
                const Prim& p = prims[i];
                // Unaligned four-lane loads of the three-float fields: the fourth lane is the
                // next field of the same Prim (never past it), and unused.
                const __m128 f = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(p.c), lo4), sc4);
                alignas(16) std::int32_t idx[4];
                _mm_store_si128(reinterpret_cast<__m128i*>(idx), _mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(f, zero), top4)));
                const __m128 plo = _mm_loadu_ps(p.lo), phi = _mm_loadu_ps(p.hi);
                Bins& bs = *set[(i - begin) & 1];
                for (int k = 0; k < 3; ++k) {
                    Bin& b = bs[k][idx[k]];
                    _mm_store_ps(b.lo, _mm_min_ps(plo, _mm_load_ps(b.lo)));
                    _mm_store_ps(b.hi, _mm_max_ps(phi, _mm_load_ps(b.hi)));
                    ++b.count;
                }
            }
#else
            for (std::uint32_t i = begin; i < end; ++i) {
                const Prim& p = prims[i];
                Bins& bs = *set[(i - begin) & 1];
                for (int k = 0; k < 3; ++k) {
                    Bin& b = bs[k][bin_of(p.c[k], cbox.lo[k], scale[k], nb)];
                    b.grow(p.lo, p.hi);
                    ++b.count;
                }
            }
#endif
            if (two)
                for (int k = 0; k < 3; ++k)
                    for (int i = 0; i < nb; ++i) bins[k][i].merge(second[k][i]);
        }

        // Centroid bounds kept in registers while partitioning (through a pointer to one side or
        // the other they would go through memory for every primitive).
        struct CentroidBounds {
#if defined(__SSE2__) || defined(_M_X64)
            __m128 lo = _mm_set1_ps(std::numeric_limits<float>::infinity()), hi = _mm_set1_ps(-std::numeric_limits<float>::infinity());
            // The fourth lane is the Prim's id, never read back. min(c, lo) is Box3f::grow's
            // c < lo ? c : lo, exactly.
            void grow(const Prim& p) {
                const __m128 c = _mm_loadu_ps(p.c);
                lo = _mm_min_ps(c, lo);
                hi = _mm_max_ps(c, hi);
            }
            void store(Box3f& b) const {
                alignas(16) float l[4], h[4];
                _mm_store_ps(l, lo);
                _mm_store_ps(h, hi);
                std::copy(l, l + 3, b.lo);
                std::copy(h, h + 3, b.hi);
            }
#else
            Box3f box;
            void grow(const Prim& p) { box.grow(p.c); }
            void store(Box3f& b) const { b = box; }
#endif
        };

        // Partitions prims[begin, end) so that those with is_left come first (Hoare's scheme:
        // each primitive tested once, the misplaced pairs swapped), returning the first of the
        // rest and the two sides' centroid bounds.
        template <class IsLeft>
        const Prim* partition_prims(std::uint32_t begin, std::uint32_t end, IsLeft&& is_left, Box3f& lc, Box3f& rc) {
            Prim* l = prims.data() + begin;
            Prim* r = prims.data() + end;
            CentroidBounds L, R;
            for (;;) {
                while (l < r && is_left(*l)) L.grow(*l++);
                while (l < r && !is_left(r[-1])) R.grow(*--r);
                if (l == r) break;
                // *l belongs right and r[-1] left (so they are distinct).
                --r;
                std::swap(*l, *r);
                L.grow(*l++);
                R.grow(*r);
            }
            L.store(lc);
            R.store(rc);
            return l;
        }

        void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, const Box3f& box, const Box3f& cbox,
                   int depth, Block* block = nullptr) {
            const std::uint32_t n = end - begin;
            if (!block && n < bvh_knobs::kParallelBuildMin) {
                // This subtree is one task's: its nodes come from one block.
                Block own{0, 0};
                if (n > 1) own.next = next.fetch_add(2 * n - 2), own.end = own.next + 2 * n - 2;
                build(node, begin, end, box, cbox, depth, &own);
                for (std::uint32_t i = own.next; i < own.end; ++i) nodes[i].index = kHole, nodes[i].count = 0;
                return;
            }
            // Deep down (see kMedianDepth) the SAH gives way to halving by order, which ends
            // within 32 more levels with leaves of at most max_leaf_size.
            const bool deep = depth >= opt.median_depth;
            if (n == 1) {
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
            if (any_axis && !deep) {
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
                            for (int i = 0; i < nb; ++i) bins[k][i].merge(pb[k][i]);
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
                        acc.grow(bins[k][i]);
                        cnt += bins[k][i].count;
                        right_cost[i] = acc.half_area() * static_cast<float>(cnt);
                    }
                    acc.clear();
                    cnt = 0;
                    for (int i = 0; i < nb - 1; ++i) {
                        acc.grow(bins[k][i]);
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
                const Prim* m = partition_prims(begin, end, [&](const Prim& p) { return bin_of(p.c[k], lo, sc, nb) <= best_split; },
                                                lc, rc);
                mid = static_cast<std::uint32_t>(m - first) + begin;
                Bin l, r;
                l.clear();
                r.clear();
                for (int i = 0; i < nb; ++i) (i <= best_split ? l : r).grow(bins[k][i]);
                for (int a = 0; a < 3; ++a) {
                    lbox.lo[a] = l.lo[a], lbox.hi[a] = l.hi[a];
                    rbox.lo[a] = r.lo[a], rbox.hi[a] = r.hi[a];
                }
            } else {
                // Every centroid in one bin (identical or coincident primitives), or deep: halve
                // by order.
                mid = begin + n / 2;
                for (std::uint32_t i = begin; i < end; ++i) {
                    Box3f& side = i < mid ? lbox : rbox;
                    for (int a = 0; a < 3; ++a) {
                        side.lo[a] = std::min(side.lo[a], prims[i].lo[a]);
                        side.hi[a] = std::max(side.hi[a], prims[i].hi[a]);
                    }
                    (i < mid ? lc : rc).grow(prims[i].c);
                }
            }
            std::uint32_t child;
            if (block) child = block->next, block->next += 2;
            else child = next.fetch_add(2);
            BinNode& nd = nodes[node];
            std::copy(box.lo, box.lo + 3, nd.lo);
            std::copy(box.hi, box.hi + 3, nd.hi);
            nd.index = child;
            nd.count = 0;
            if (block) {
                build(child, begin, mid, lbox, lc, depth + 1, block);
                build(child + 1, mid, end, rbox, rc, depth + 1, block);
                return;
            }
            parallel::invoke(
                true, [&] { build(child, begin, mid, lbox, lc, depth + 1); },
                [&] { build(child + 1, mid, end, rbox, rc, depth + 1); });
        }
    };

    // The wide tree from the binary one. A wide node starts from the two children of a binary
    // inner node and repeatedly opens (replaces by its two children) the inner child with the
    // largest surface area, the one a ray is likeliest to enter, until it has kWidth children or
    // only leaves. Then, while two of its inner children have at most kWidth binary leaves
    // between them, they are packed into one child (whose wide node holds all those leaves: one
    // wide node instead of two, most of them otherwise half empty), and the lane that frees is
    // filled by opening again. Each inner child left becomes a wide node in turn. Depth-first,
    // children in the binary tree's order (an opened child's two take its place, a pack takes its
    // first member's), ties to the first: the result depends only on the binary tree's shape.
    //
    // Binary subtrees of at most kCollapseTaskNodes nodes met below bigger ones are collapsed by
    // parallel tasks into buffers of their own, then copied behind the top part with their child
    // indices moved: the layout is the top part depth-first, then each such subtree depth-first,
    // in the order the top part met them (which depends on the tree's shape only, not on threads).
    struct CollapseKid {  // a child of a wide node: one binary node, or (m > 1) a pack of inner ones
        std::uint32_t n[BvhNode::kWidth];
        int m;
    };
    struct CollapseItem {
        CollapseKid src;    // what the wide node stands for
        std::uint32_t dst;  // the wide node (index in the buffer being written)
    };

    // Collapses the binary subtree `root` stands for into out[root.dst] and nodes appended to out.
    // defer(kid) returns true for a kid to leave to a task: its wide node is appended blank, and
    // the caller gets {kid, index} through deferred.
    template <class Out, class Defer>
    static void collapse_into(const Builder& b, const std::vector<std::uint8_t>& leaves, CollapseItem root, Out& out,
                              Defer&& defer, std::vector<CollapseItem>* deferred) {
        constexpr int W = BvhNode::kWidth;
        using Kid = CollapseKid;
        const BvhNode blank{};
        auto box_of = [&](const Kid& k) {
            Box3f bx;
            for (int j = 0; j < k.m; ++j) {
                const BinNode& s = b.nodes[k.n[j]];
                for (int a = 0; a < 3; ++a) bx.lo[a] = std::min(bx.lo[a], s.lo[a]), bx.hi[a] = std::max(bx.hi[a], s.hi[a]);
            }
            return bx;
        };
        auto leaves_of = [&](const Kid& k) {
            int n = 0;
            for (int j = 0; j < k.m; ++j) n += leaves[k.n[j]];
            return n;
        };
        auto is_leaf = [&](const Kid& k) { return k.m == 1 && b.nodes[k.n[0]].count > 0; };
        std::vector<CollapseItem> stack;
        stack.push_back(root);
        while (!stack.empty()) {
            const CollapseItem it = stack.back();
            stack.pop_back();
            Kid kids[W];
            int c = 0;
            if (it.src.m == 1) {
                const std::uint32_t first = b.nodes[it.src.n[0]].index;
                kids[0] = Kid{{first}, 1}, kids[1] = Kid{{first + 1}, 1};
                c = 2;
            } else {
                for (int j = 0; j < it.src.m; ++j) kids[c++] = Kid{{it.src.n[j]}, 1};
            }
            for (;;) {
                while (c < W) {
                    int best = -1;
                    float best_area = -1.0f;
                    for (int j = 0; j < c; ++j) {
                        if (kids[j].m != 1) continue;
                        const BinNode& s = b.nodes[kids[j].n[0]];
                        const float area = s.half_area();
                        if (s.count == 0 && area > best_area) best = j, best_area = area;
                    }
                    if (best < 0) break;
                    const std::uint32_t first = b.nodes[kids[best].n[0]].index;
                    for (int j = c; j > best + 1; --j) kids[j] = kids[j - 1];
                    kids[best] = Kid{{first}, 1}, kids[best + 1] = Kid{{first + 1}, 1};
                    ++c;
                }
                if (c < W) break;
                // Pack the two inner children (with few enough leaves) whose union is smallest.
                int pi = -1, pj = -1;
                float best_area = std::numeric_limits<float>::infinity();
                for (int i = 0; i < c; ++i) {
                    if (is_leaf(kids[i]) || leaves_of(kids[i]) > W - 2) continue;
                    for (int j = i + 1; j < c; ++j) {
                        if (is_leaf(kids[j]) || leaves_of(kids[i]) + leaves_of(kids[j]) > W || kids[i].m + kids[j].m > W) continue;
                        Box3f u = box_of(kids[i]);
                        u.grow(box_of(kids[j]));
                        const float area = u.half_area();
                        if (area < best_area) best_area = area, pi = i, pj = j;
                    }
                }
                if (pi < 0) break;
                for (int j = 0; j < kids[pj].m; ++j) kids[pi].n[kids[pi].m++] = kids[pj].n[j];
                for (int j = pj; j + 1 < c; ++j) kids[j] = kids[j + 1];
                --c;
            }
            int made[W];
            int n_made = 0;
            Box3f boxes[W];
            for (int j = 0; j < c; ++j) {
                boxes[j] = box_of(kids[j]);
                if (is_leaf(kids[j])) {
                    const BinNode& s = b.nodes[kids[j].n[0]];
                    out[it.dst].child[j] = s.index, out[it.dst].count[j] = static_cast<std::uint8_t>(s.count);
                } else {
                    const auto idx = static_cast<std::uint32_t>(out.size());
                    out.push_back(blank);
                    out[it.dst].child[j] = idx, out[it.dst].count[j] = 0;
                    if (defer(kids[j]))
                        deferred->push_back({kids[j], idx});
                    else
                        made[n_made++] = j;
                }
            }
            quantize_node(out[it.dst], boxes, c);
            // Pushed last child first, so the first child's subtree is laid out next.
            for (int q = n_made - 1; q >= 0; --q) stack.push_back({kids[made[q]], out[it.dst].child[made[q]]});
        }
    }

    void collapse(const Builder& b) {
        constexpr int W = BvhNode::kWidth;
        static_assert(W >= 2 && W <= 8, "a node's lanes are the bits of a byte");
        const BvhNode blank{};
        const std::size_t nb = b.nodes.size();
        // Binary leaves below each node, up to W + 1, and binary nodes in each subtree (a child
        // has a larger index than its parent).
        std::vector<std::uint8_t> leaves(nb);
        std::vector<std::uint32_t> size(nb);
        for (std::size_t i = nb; i-- > 0;) {
            const BinNode& s = b.nodes[i];
            if (s.count == 0 && s.index == Builder::kHole) continue;  // no node (a block's unused tail)
            if (s.count > 0) {
                leaves[i] = 1, size[i] = 1;
            } else {
                leaves[i] = static_cast<std::uint8_t>(std::min(leaves[s.index] + leaves[s.index + 1], W + 1));
                size[i] = 1 + size[s.index] + size[s.index + 1];
            }
        }
        // Each wide node stands for a distinct binary inner node, of which there are fewer than
        // half the nodes: no reallocation while collapsing (shrunk to fit at the end).
        nodes_.reserve(nb / 2 + 1);
        nodes_.assign(1, blank);
        if (b.nodes[0].count > 0) {  // the root is a leaf: one lane
            Box3f bx;
            std::copy(b.nodes[0].lo, b.nodes[0].lo + 3, bx.lo);
            std::copy(b.nodes[0].hi, b.nodes[0].hi + 3, bx.hi);
            quantize_node(nodes_[0], &bx, 1);
            nodes_[0].child[0] = b.nodes[0].index, nodes_[0].count[0] = static_cast<std::uint8_t>(b.nodes[0].count);
            return;
        }
        std::vector<CollapseItem> tasks;
        collapse_into(
            b, leaves, CollapseItem{CollapseKid{{0}, 1}, 0}, nodes_,
            [&](const CollapseKid& k) { return k.m == 1 && size[k.n[0]] <= bvh_knobs::kCollapseTaskNodes; }, &tasks);
        std::vector<std::vector<BvhNode>> parts(tasks.size());
        parallel::for_chunks(tasks.size(), 1, b.threads, [&](std::size_t t0, std::size_t t1) {
            for (std::size_t t = t0; t < t1; ++t) {
                parts[t].assign(1, blank);
                collapse_into(b, leaves, CollapseItem{tasks[t].src, 0}, parts[t], [](const CollapseKid&) { return false; },
                              nullptr);
            }
        });
        // Each part's node 0 is its task's wide node, already in the top part; nodes 1.. go behind.
        std::vector<std::size_t> base(tasks.size() + 1, nodes_.size());
        for (std::size_t t = 0; t < tasks.size(); ++t) base[t + 1] = base[t] + parts[t].size() - 1;
        nodes_.resize(base.back());
        parallel::for_chunks(tasks.size(), 16, b.threads, [&](std::size_t t0, std::size_t t1) {
            for (std::size_t t = t0; t < t1; ++t) {
                const std::vector<BvhNode>& part = parts[t];
                for (std::size_t j = 0; j < part.size(); ++j) {
                    BvhNode nd = part[j];
                    for (int i = 0; i < W; ++i)
                        if (nd.used(i) && nd.count[i] == 0) nd.child[i] = static_cast<std::uint32_t>(base[t] + nd.child[i] - 1);
                    nodes_[j == 0 ? tasks[t].dst : base[t] + j - 1] = nd;
                }
            }
        });
        nodes_.shrink_to_fit();  // memory_bytes counts the capacity
    }

    std::vector<BvhNode, CacheLineAllocator<BvhNode>> nodes_;
    std::vector<std::uint32_t> refs_;
    Box3f bounds_;
    bool float_ok_ = false;  // the world box is within kFloatRange: the float test may be used
};

}  // namespace hairline
