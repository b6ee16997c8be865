// A hair scene: strands of Bezier segments in a BVH, and the three ray queries on the union of the
// strands' solids, single rays and multi-threaded batches.
//
// A strand is a run of consecutive segments; its solid is the union of its segments' solids
// (SOLIDS.md). For the disc solid the caps apply at strand ends only: an inner joint is handed to
// the per-segment solver as closed (a kinked strand has real flat faces in the wedge between two
// end discs), and merging the neighbours' intervals removes the crossings where the two sides of
// a smooth joint meet. Those two sides are computed in different ray frames, so they meet only up
// to rounding: intervals closer than a tiny gap (scene_knobs) merge.
//
// Every reported crossing is an end of a strand's merged intervals, exactly as if every segment of
// the strand had been solved and merged (the *_reference queries do that, without the BVH); the
// BVH only skips segments whose conservative bounds the ray misses. Per-segment solves take the
// ray as given (never a shortened tmax), so a segment's intervals do not depend on when it is
// met, and the answers match the reference bit for bit (up to intervals a gap away from the
// range's ends), in any traversal order and for any number of threads.
//
// A ray that starts on a surface (a secondary ray from a hit point, tmin = 0) must not find the
// crossing it starts on again, which rounding puts a hair before or after tmin: for each strand,
// crossings less than gap(tmin) (scene_knobs) after tmin count as at the origin and are skipped,
// and the ray is inside there if the strand's merged intervals say so. So such a ray sent into
// the strand reports the strand's exit, and one sent away from it reports nothing of it (and is
// not occluded by it).
//
// Storage: the segments exactly as given: in float (64 bytes each) when every value is a float
// exactly, as in hair files, else in double (128 bytes; the solvers work in double, and rounding
// control points to float would move a strand of radius 0.05 at 60 units by ~1e-4 of its radius,
// the whole exactness budget), a quarter of a byte per segment for its strand (StrandIndex), 48
// bytes per strand (with open caps they hold the reaches of the balls about its end points, whose
// centres are read from the segments), and the BVH (bvh.hpp: 64-byte 4-wide nodes with quantised
// child boxes) over one or two references per segment (its halves, when that tightens the boxes),
// each reference a 32-byte capsule in leaf order (float chord ends, reach, segment index) that
// rejects most segments before the solver. straight.hair: 155 bytes per segment, the fur ball and
// the head 168, with either solid and either caps.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hairline/bvh.hpp"
#include "hairline/disc.hpp"
#include "hairline/intervals.hpp"
#include "hairline/parallel.hpp"
#include "hairline/ray_frame.hpp"
#include "hairline/round.hpp"
#include "hairline/segment.hpp"

namespace hairline {

namespace scene_knobs {
// Two intervals of one strand closer than gap(t) = max(kJointGapRadius * rmax / |d|,
// kJointGapUlps * DBL_EPSILON * (|t| + |o|max / |d|)) merge (rmax: the strand's largest control
// radius, |o|max the largest origin coordinate), and the strand's crossings in
// [tmin, tmin + gap(tmin)) count as at the ray origin. The two sides of a joint are solved in
// frames re-centred on different segments; each side's t carries a few ulps of the coordinates
// (P - o rounds to ulps of max(|P|, |o|) <= |o| + |t d|) over |d|, far below the second term; a
// hit point used as a new origin carries the same. A real gap of 1e-9 r between two pieces of one
// strand is invisible at any resolution a renderer uses.
inline constexpr double kJointGapRadius = 1e-9;
inline constexpr double kJointGapUlps = 64.0;
// Strands remembered per first-hit ray (whether each needs the full merge or not). A primary ray
// meets a handful before its first hit; an overflow only costs a repeated classification.
inline constexpr int kStrandCache = 16;
// Rays per parallel task: a few tens of microseconds of work, well above the task overhead, and
// small enough for the work stealing to balance a picture whose cost is uneven.
inline constexpr std::size_t kRayGrain = 64;
// Segments per parallel task while computing bounds at build time.
inline constexpr std::size_t kBuildGrain = 4096;
// A segment gets two BVH references (its halves) when their boxes' areas add up to less than this
// fraction of its own box's: a long diagonal segment's box is mostly empty, and the halves cut
// the boxes (and capsules) a ray wrongly enters. 0 never splits, above 1 always. On straight.hair
// 0.7 splits most segments and saves a fifth of the instructions of a first-hit picture, for 50
// more bytes per segment; 0.85 and always splitting gain nothing more.
inline constexpr float kSplitAreaRatio = 0.7f;
// Segments remembered per ray so that both references of one are solved once: the two halves'
// leaves are usually met close together.
inline constexpr int kRecentSegments = 16;
// An open strand end is crossed only through its face, the disc of radius r at the end point
// (whatever plane the solver gives it: a fanned or tangent-less end still has its discs within r
// of the point), so a ray that misses the ball about the end point cannot cross it. The ball is
// grown by this fraction of the end segment's size (largest radius plus extent): ~1e7 times the
// solver's rounding in placing a crossing on the face or beside it, and 10 times the 1e-4 r
// within which a crossing is judged. A ray through the rest of the end segment (its capsule,
// most of a short strand) then keeps the strand simple.
inline constexpr double kOpenEndFaceMargin = 0x1p-10;
}  // namespace scene_knobs

enum class Solid : std::uint8_t { round, disc };

// One crossing of a ray with a strand's surface. On a miss (first_hits): t = inf, segment =
// strand = -1, u = v = normal = NaN, entering = false.
struct SceneHit {
    double t = kInfinity;
    std::int32_t segment = -1;  // index into the segments the scene was built from
    std::int32_t strand = -1;   // the strand id given for that segment
    double u = std::numeric_limits<double>::quiet_NaN();
    double v = std::numeric_limits<double>::quiet_NaN();
    Vec3 normal{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                std::numeric_limits<double>::quiet_NaN()};
    bool entering = false;
};

// The segments as the scene keeps them: in float when every coordinate and radius given is a
// float exactly (hair files store float32, and so do most renderers: then nothing is lost and the
// segments take 64 bytes instead of 128), otherwise in double as given. The solvers always get
// the double values back, exactly.
class SegmentStore {
public:
    SegmentStore() = default;
    // threads: for the check and the conversion (0 = all).
    explicit SegmentStore(std::vector<Segment> segs, int threads = 1) {
        const std::size_t n = segs.size();
        std::atomic<bool> all_float{true};
        parallel::for_chunks(n, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t i = a; i < b && all_float.load(std::memory_order_relaxed); ++i)
                for (int k = 0; k < 4; ++k)
                    if (!(fits(segs[i].p[k].x) && fits(segs[i].p[k].y) && fits(segs[i].p[k].z) && fits(segs[i].r[k]))) {
                        all_float.store(false, std::memory_order_relaxed);
                        break;
                    }
        });
        if (!all_float.load()) {
            d_ = std::move(segs);
            return;
        }
        f_.resize(n);
        parallel::for_chunks(n, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t i = a; i < b; ++i)
                for (int k = 0; k < 4; ++k) {
                    f_[i].v[k][0] = static_cast<float>(segs[i].p[k].x);
                    f_[i].v[k][1] = static_cast<float>(segs[i].p[k].y);
                    f_[i].v[k][2] = static_cast<float>(segs[i].p[k].z);
                    f_[i].v[k][3] = static_cast<float>(segs[i].r[k]);
                }
        });
    }
    // Whether v is 0 or a normal float exactly: biased double exponent within the floats' normal
    // range and no mantissa bit below the float's 23. Read from the bits, not by comparing v with
    // (double)(float)v: GCC 12's SLP vectoriser was seen to fold that round trip away at -O2
    // (the check would always pass), and libm's frexp costs a tenth of the build.
    static bool fits(double v) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        const std::uint64_t magnitude = bits & ~(std::uint64_t{1} << 63);
        if (magnitude == 0) return true;
        const int exponent = static_cast<int>(magnitude >> 52) - 1023;
        // NaN and inf have exponent 1024: out of range, so rejected here too.
        return exponent >= -126 && exponent <= 127 && (magnitude & ((std::uint64_t{1} << 29) - 1)) == 0;
    }

    std::size_t size() const { return d_.empty() ? f_.size() : d_.size(); }
    bool is_float() const { return d_.empty(); }
    Segment operator[](std::size_t i) const {
        if (!d_.empty()) return d_[i];
        Segment s;
        const FloatSegment& f = f_[i];
        for (int k = 0; k < 4; ++k) {
            s.p[k] = {f.v[k][0], f.v[k][1], f.v[k][2]};
            s.r[k] = f.v[k][3];
        }
        return s;
    }
    // Control point k of segment i rounded to float (exact when the store is in float).
    std::array<float, 3> point_in_float(std::size_t i, int k) const {
        if (!d_.empty()) {
            const Vec3& p = d_[i].p[k];
            return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
        }
        const float* v = f_[i].v[k];
        return {v[0], v[1], v[2]};
    }
    std::size_t memory_bytes() const { return d_.capacity() * sizeof(Segment) + f_.capacity() * sizeof(FloatSegment); }

private:
    struct FloatSegment {
        float v[4][4];  // control point k: x, y, z, r
    };
    std::vector<Segment> d_;
    std::vector<FloatSegment> f_;
};

// Which strand each segment belongs to, in a quarter of a byte per segment instead of four: the
// strands are consecutive runs of segments, so strand_of(i) is the number of strand starts at or
// before i, less one. One bit per segment marks the starts, and each word of 64 carries the count
// of starts before it (a rank directory): a lookup is one 16-byte load, a mask and a popcount.
class StrandIndex {
public:
    // begins: each strand's first segment, increasing, the first 0; n: the number of segments.
    void build(const std::vector<std::uint32_t>& begins, std::size_t n) {
        words_.assign((n + 63) / 64, Word{});
        for (const std::uint32_t b : begins) words_[b >> 6].starts |= std::uint64_t{1} << (b & 63);
        std::uint32_t before = 0;
        for (Word& w : words_) {
            w.before = before;
            before += static_cast<std::uint32_t>(std::popcount(w.starts));
        }
    }
    std::uint32_t operator()(std::uint32_t i) const {
        const Word& w = words_[i >> 6];
        // The starts at bits 0 .. i & 63 of the word (segment 0 always starts one).
        const std::uint64_t upto = w.starts & (~std::uint64_t{0} >> (63 - (i & 63)));
        return w.before + static_cast<std::uint32_t>(std::popcount(upto)) - 1;
    }
    std::size_t memory_bytes() const { return words_.capacity() * sizeof(Word); }

private:
    struct Word {
        std::uint32_t before = 0;  // strand starts in the words before this one
        std::uint32_t unused = 0;
        std::uint64_t starts = 0;  // bit k: segment 64 w + k begins a strand
    };
    std::vector<Word> words_;
};

class Scene {
public:
    // segments: cubic Bezier segments (r a RADIUS); strand_of_segment: the strand id of each
    // (the segments of one strand consecutive and in order along it; empty = every segment its
    // own strand). caps: for the disc solid, which strand ends are closed; the round solid is
    // always closed and requires Caps::closed. threads: for the build (0 = all).
    // Throws std::invalid_argument naming the first bad segment or strand id.
    Scene(std::vector<Segment> segments, std::vector<std::int32_t> strand_of_segment, Solid solid, Caps caps,
          int threads = 0)
        : segs_(std::move(segments), threads), solid_(solid), caps_(caps) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::size_t n = segs_.size();
        if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
            throw std::invalid_argument("a scene holds at most 2^31 - 1 segments");
        if (solid_ == Solid::round && caps_ != Caps::closed)
            throw std::invalid_argument("the round solid is closed by its end balls: caps must be closed");
        if (!strand_of_segment.empty() && strand_of_segment.size() != n)
            throw std::invalid_argument("strand_of_segment has " + std::to_string(strand_of_segment.size()) +
                                        " entries but there are " + std::to_string(n) + " segments");
        {
            // The first bad segment, checked in parallel: a chunk stops at a bad one or once a
            // smaller bad index is known, so the smallest of all is what remains.
            std::atomic<std::size_t> first_bad{n};
            parallel::for_chunks(n, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
                for (std::size_t i = a; i < b && i < first_bad.load(std::memory_order_relaxed); ++i) {
                    if (check_segment(segs_[i]) == InputError::none) continue;
                    std::size_t cur = first_bad.load();
                    while (i < cur && !first_bad.compare_exchange_weak(cur, i)) {
                    }
                    break;
                }
            });
            if (const std::size_t i = first_bad.load(); i < n)
                throw std::invalid_argument("segment " + std::to_string(i) + ": " + describe(check_segment(segs_[i])));
        }
        make_strands(strand_of_segment);

        // BVH references: a segment whose two halves (u in [0, 1/2], [1/2, 1]) have much smaller
        // boxes than itself (long, diagonal or curved) gets one reference per half; the solver
        // still runs on the whole segment, once per ray.
        std::vector<Box3f> boxes(n), half_boxes(2 * n);  // the halves' boxes, kept for the references
        std::vector<Capsule> seg_caps(2 * n);              // per segment: its capsule, or its halves'
        std::vector<std::uint32_t> first_ref(n + 1, 0);
        parallel::for_chunks(n, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t i = a; i < b; ++i) {
                const Segment seg = segs_[i];
                const auto index = static_cast<std::uint32_t>(i);
                boxes[i] = segment_box(seg);
                const auto [h0, h1] = halves(seg);
                half_boxes[2 * i] = segment_box(h0);
                half_boxes[2 * i + 1] = segment_box(h1);
                const float whole = boxes[i].half_area(),
                            parts = half_boxes[2 * i].half_area() + half_boxes[2 * i + 1].half_area();
                const bool split = parts < scene_knobs::kSplitAreaRatio * whole;
                first_ref[i + 1] = split ? 2 : 1;
                if (split) {
                    seg_caps[2 * i] = capsule_of(h0, index);
                    seg_caps[2 * i + 1] = capsule_of(h1, index);
                } else {
                    seg_caps[2 * i] = capsule_of(seg, index);
                }
            }
        });
        for (std::size_t i = 0; i < n; ++i) first_ref[i + 1] += first_ref[i];
        const std::size_t n_refs = first_ref[n];
        std::vector<Box3f> ref_boxes(n_refs);
        std::vector<Capsule> ref_caps(n_refs);
        parallel::for_chunks(n, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t i = a; i < b; ++i) {
                const std::uint32_t k = first_ref[i];
                ref_caps[k] = seg_caps[2 * i];
                if (first_ref[i + 1] - k == 1) {
                    ref_boxes[k] = boxes[i];
                } else {
                    ref_boxes[k] = half_boxes[2 * i];
                    ref_boxes[k + 1] = half_boxes[2 * i + 1];
                    ref_caps[k + 1] = seg_caps[2 * i + 1];
                }
            }
        });
        // Only an open strand end asks for the ball about its end point (classify, witness_safe).
        const bool open_ends = !all_closed();
        parallel::for_chunks(strands_.size(), 256, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t s = a; s < b; ++s) {
                Strand& st = strands_[s];
                double rmax = 0.0;
                for (std::uint32_t i = st.begin; i < st.end; ++i) {
                    st.box.grow(boxes[i]);
                    rmax = std::max(rmax, segs_[i].max_radius());
                }
                st.rmax = float_up(rmax);
                if (open_ends) {
                    st.end_reach[0] = end_face_reach(segs_[st.begin], 0);
                    st.end_reach[1] = end_face_reach(segs_[st.end - 1], 1);
                }
            }
        });
        for (const Strand& st : strands_) rmax_all_ = std::max(rmax_all_, static_cast<double>(st.rmax));
        bvh_.build(ref_boxes, threads);
        // The quick-reject capsules in leaf order; they replace the BVH's references.
        slots_.resize(n_refs);
        parallel::for_chunks(n_refs, scene_knobs::kBuildGrain, threads, [&](std::size_t a, std::size_t b) {
            for (std::size_t k = a; k < b; ++k) slots_[k] = ref_caps[bvh_.refs()[k]];
        });
        bvh_.drop_refs();
        build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }

    // ---- single rays ------------------------------------------------------------------------

    // The closest crossing at or after tmin (the exit of the strand when the ray starts inside
    // one, e.g. a secondary ray leaving a surface with tmin = 0), if any in [tmin, tmax].
    std::optional<SceneHit> first_hit(const Ray& ray) const {
        const Ctx c(ray);
        const Best b = first_impl(ray, c, scratch(), false);
        if (!b.found) return std::nullopt;
        return hit_of(ray, c, b);
    }

    // Closed solids: whether some point x(t), t in [tmin, tmax], is inside a strand (a shadow
    // ray's occlusion). With an open cap: whether first_hit would find a crossing.
    bool any_hit(const Ray& ray) const {
        if (!all_closed()) return first_impl(ray, Ctx(ray), scratch(), true).found;
        const Ctx c(ray);
        bool found = false;
        RecentSegments seen;
        bvh_.traverse_slots(c.rb, ray.tmin, ray.tmax, [&](std::uint32_t k) { return closed_any_visit(k, ray, c, seen, found); });
        return found;
    }

    // Every crossing in [tmin, tmax]: per strand, the ends of its merged intervals (a ray running
    // along a strand sees one entry and one exit, not one per segment); all strands' crossings
    // sorted by t (equal t: in strand order). Replaces the contents of out.
    void all_crossings(const Ray& ray, std::vector<SceneHit>& out) const {
        Scratch& s = scratch();
        s.ids.clear();
        const Ctx c(ray);
        bvh_.traverse_slots_unordered(c.rb, ray.tmin, ray.tmax, [&](std::uint32_t k) {
            if (slot_may_hit(k, c, ray.tmin, ray.tmax)) s.ids.push_back(slots_[k].segment);
            return true;
        });
        gathered_crossings(ray, c, s, out);
    }

    // ---- the same answers without the BVH: every segment of every strand is solved ----------

    std::optional<SceneHit> first_hit_reference(const Ray& ray) const {
        Scratch& s = scratch();
        Best best;
        const Ctx c(ray);
        for (std::uint32_t st = 0; st < strands_.size(); ++st) {
            gather_all(st, ray, c, s);
            const Gap g = gap_of(st, c);
            merge_with_gap(s.iv, g);
            if (const auto b = first_boundary_of(s.iv, start_of(ray, g), ray.tmax)) consider(best, b->first, b->second);
        }
        if (!best.found) return std::nullopt;
        return make_hit(ray, best.boundary, best.entering);
    }

    bool any_hit_reference(const Ray& ray) const {
        if (!all_closed()) return first_hit_reference(ray).has_value();
        const Ctx c(ray);
        for (std::uint32_t i = 0; i < segs_.size(); ++i)
            if (segment_any_hit(i, ray, c)) return true;
        return false;
    }

    void all_crossings_reference(const Ray& ray, std::vector<SceneHit>& out) const {
        Scratch& s = scratch();
        s.ids.resize(segs_.size());
        for (std::uint32_t i = 0; i < segs_.size(); ++i) s.ids[i] = i;
        crossings_of_ids(ray, Ctx(ray), s, out);
    }

    // ---- batches over all cores (threads = 0) or `threads` threads ---------------------------
    // Rays are not validated here (check_ray is the caller's job); an invalid ray gets no hit.
    // The results do not depend on the number of threads.

    void first_hits(const Ray* rays, std::size_t n, SceneHit* out, int threads) const {
        first_hits(rays, n, out, threads, false);
    }
    void first_hits(const Ray* rays, std::size_t n, SceneHit* out, int threads, bool reference) const {
        parallel::for_chunks(n, scene_knobs::kRayGrain, threads, [&](std::size_t a, std::size_t b) {
            if (reference) {
                for (std::size_t i = a; i < b; ++i) {
                    const std::optional<SceneHit> h = first_hit_reference(rays[i]);
                    out[i] = h ? *h : SceneHit{};
                }
                return;
            }
            // Consecutive rays in packets (first_packet): the same answers as first_hit's.
            for (std::size_t i = a; i < b; i += Bvh::kPacket) {
                const int m = static_cast<int>(std::min<std::size_t>(Bvh::kPacket, b - i));
                first_packet(rays + i, m, false, [&](int j, const Ctx& c, const Best& best) {
                    out[i + j] = best.found ? hit_of(rays[i + j], c, best) : SceneHit{};
                });
            }
        });
    }

    void any_hits(const Ray* rays, std::size_t n, bool* out, int threads) const { any_hits(rays, n, out, threads, false); }
    void any_hits(const Ray* rays, std::size_t n, bool* out, int threads, bool reference) const {
        parallel::for_chunks(n, scene_knobs::kRayGrain, threads, [&](std::size_t a, std::size_t b) {
            if (reference) {
                for (std::size_t i = a; i < b; ++i) out[i] = any_hit_reference(rays[i]);
                return;
            }
            // In packets, as first_hits; the same answers as any_hit's.
            for (std::size_t i = a; i < b; i += Bvh::kPacket) {
                const int m = static_cast<int>(std::min<std::size_t>(Bvh::kPacket, b - i));
                if (all_closed()) closed_any_packet(rays + i, m, out + i);
                else first_packet(rays + i, m, true, [&](int j, const Ctx&, const Best& best) { out[i + j] = best.found; });
            }
        });
    }

    // out[i] = the crossings of ray i (resized to n); returns the total number of crossings.
    std::size_t all_crossings(const Ray* rays, std::size_t n, std::vector<std::vector<SceneHit>>& out, int threads) const {
        return all_crossings(rays, n, out, threads, false);
    }
    std::size_t all_crossings(const Ray* rays, std::size_t n, std::vector<std::vector<SceneHit>>& out, int threads,
                              bool reference) const {
        out.resize(n);
        parallel::for_chunks(n, scene_knobs::kRayGrain, threads, [&](std::size_t a, std::size_t b) {
            if (reference) {
                for (std::size_t i = a; i < b; ++i) all_crossings_reference(rays[i], out[i]);
                return;
            }
            // In packets (all_packet): the same answers as all_crossings'.
            for (std::size_t i = a; i < b; i += Bvh::kPacket)
                all_packet(rays + i, static_cast<int>(std::min<std::size_t>(Bvh::kPacket, b - i)), out.data() + i);
        });
        std::size_t total = 0;
        for (const auto& v : out) total += v.size();
        return total;
    }

    // ---- properties --------------------------------------------------------------------------

    std::size_t n_segments() const { return segs_.size(); }
    std::size_t n_strands() const { return strands_.size(); }
    Solid solid() const { return solid_; }
    Caps caps() const { return caps_; }
    double build_ms() const { return build_ms_; }
    // Segment i as given (exactly: the scene may store it in float only when that loses nothing).
    Segment segment(std::size_t i) const { return segs_[i]; }
    // Whether the segments are held in float (every value given was a float exactly).
    bool segments_in_float() const { return segs_.is_float(); }
    std::int32_t strand_id(std::size_t segment) const { return strands_[strand_of(static_cast<std::uint32_t>(segment))].id; }
    // World bounds of everything (float, rounded outward); empty for an empty scene.
    Box3f bounds() const { return bvh_.bounds(); }
    const Bvh& bvh() const { return bvh_; }
    // Bytes held: segments, capsules (in leaf order, with the segment index: the BVH's
    // references), the segment-to-strand index, strands, BVH nodes.
    std::size_t memory_bytes() const {
        return segs_.memory_bytes() + slots_.capacity() * sizeof(Capsule) + strand_of_.memory_bytes() +
               strands_.capacity() * sizeof(Strand) + bvh_.memory_bytes();
    }

    // The quick-reject capsule the scene keeps for a segment (or for each half of one it splits):
    // every point of either solid lies within `reach` of the segment between the float ends p0
    // and p3. For tests and tools.
    struct CapsuleView {
        Vec3 p0, p3;
        double reach;
    };
    static CapsuleView capsule(const Segment& s) {
        const Capsule c = capsule_of(s, 0);
        return {{c.p0[0], c.p0[1], c.p0[2]}, {c.p3[0], c.p3[1], c.p3[2]}, c.reach};
    }

private:
    // A segment's quick-reject capsule: its chord P0 P3, or that chord moved towards its bend, in
    // float, and a reach that holds both solids around it (capsule_of, grown by the float rounding
    // of the ends).
    struct Capsule {
        float p0[3];
        float reach;
        float p3[3];
        std::uint32_t segment;
    };
    static_assert(sizeof(Capsule) == 32);
    struct Strand {
        std::uint32_t begin = 0, end = 0;  // its segments [begin, end)
        std::int32_t id = 0;               // as given
        float rmax = 0.0f;                 // largest control radius, rounded up (for the merge gap)
        // With open caps: the reach of the ball about each end point (end_face_reach); its centre
        // is that control point, read from the segments.
        float end_reach[2] = {0.0f, 0.0f};
        Box3f box;  // union of its segments' boxes
    };
    static_assert(sizeof(Strand) == 48);


    using SegIntervals = IntervalList<24>;  // one segment: round gives <= 12, disc <= 12 (see the solvers)

    // Per-thread buffers, reused from ray to ray (no allocation once warm).
    struct Scratch {
        std::vector<Interval> iv;
        std::vector<std::uint32_t> ids;
        std::vector<std::pair<std::uint32_t, SegIntervals>> computed;  // classify's solves, reused by resolve
        std::vector<std::pair<Boundary, bool>> reports;                 // crossings_of_ids: ends to report
        std::vector<std::uint32_t> order;                               // ... grouped by segment
        std::vector<std::uint32_t> lane_ids[Bvh::kPacket];              // all_packet: each ray's ids
    };
    static Scratch& scratch() {
        static thread_local Scratch s;
        return s;
    }

    struct Ctx {
        RayBox rb;
        RayFrame frame;      // make_frame(ray), for every segment's solve
        Vec3 o, e;           // origin, unit direction
        double dlen;         // |d|
        double inv_dlen;     // 1 / |d|
        double gap_origin;   // the origin's term of the joint gap (Gap::origin)
        double capsule_slack;  // the origin's part of capsule_may_hit's rounding slack
        explicit Ctx(const Ray& r) : rb(r), frame(make_frame(r)), o(r.o) {
            dlen = frame.dlen;  // scaled_length(d)
            e = frame.e3;       // unit_direction(d)
            inv_dlen = 1.0 / dlen;
            const double omax = std::max({std::fabs(r.o.x), std::fabs(r.o.y), std::fabs(r.o.z)});
            gap_origin = scene_knobs::kJointGapUlps * DBL_EPSILON * omax * inv_dlen;
            capsule_slack = kCapsuleSlackUlps * DBL_EPSILON * omax;
        }
    };

    struct Best {
        bool found = false;
        Boundary boundary{kInfinity, 0.0, BoundaryKind::ball};
        bool entering = false;
    };

    // Smaller t wins; at equal t the lower segment index, so the answer does not depend on the
    // order in which the segments were met.
    static bool consider(Best& best, const Boundary& b, bool entering) {
        if (best.found && !(b.s < best.boundary.s || (b.s == best.boundary.s && b.tag < best.boundary.tag))) return false;
        best.found = true;
        best.boundary = b;
        best.entering = entering;
        return true;
    }

    void make_strands(const std::vector<std::int32_t>& ids) {
        const std::size_t n = segs_.size();
        std::vector<std::uint32_t> begins;
        for (std::size_t i = 0; i < n; ++i) {
            const std::int32_t id = ids.empty() ? static_cast<std::int32_t>(i) : ids[i];
            if (strands_.empty() || strands_.back().id != id) {
                Strand s;
                s.begin = static_cast<std::uint32_t>(i);
                s.id = id;
                strands_.push_back(s);
                begins.push_back(s.begin);
            }
            strands_.back().end = static_cast<std::uint32_t>(i + 1);
        }
        strands_.shrink_to_fit();
        // A strand's segments must be consecutive: no id may begin two runs. Increasing ids (the
        // usual numbering) cannot repeat; otherwise sorted (id, run) pairs find the repeats, and
        // the error names the first segment, in order, at which an id that ended begins again.
        bool increasing = true;
        for (std::size_t s = 1; s < strands_.size() && increasing; ++s) increasing = strands_[s - 1].id < strands_[s].id;
        if (!increasing) {
            std::vector<std::pair<std::int32_t, std::uint32_t>> runs(strands_.size());
            for (std::size_t s = 0; s < strands_.size(); ++s) runs[s] = {strands_[s].id, static_cast<std::uint32_t>(s)};
            std::sort(runs.begin(), runs.end());
            std::size_t first = n;
            for (std::size_t k = 1; k < runs.size(); ++k)
                if (runs[k].first == runs[k - 1].first) first = std::min<std::size_t>(first, strands_[runs[k].second].begin);
            if (first < n)
                throw std::invalid_argument("strand_of_segment[" + std::to_string(first) + "] = " + std::to_string(ids[first]) +
                                            ": that strand's segments are not consecutive (it ended before)");
        }
        strand_of_.build(begins, n);
    }

    // The two halves of a segment (de Casteljau at u = 1/2), points and radii.
    static std::pair<Segment, Segment> halves(const Segment& s) {
        Segment a, b;
        auto split = [](const auto& q, auto& lo, auto& hi) {
            const auto q01 = 0.5 * (q[0] + q[1]), q12 = 0.5 * (q[1] + q[2]), q23 = 0.5 * (q[2] + q[3]);
            const auto q012 = 0.5 * (q01 + q12), q123 = 0.5 * (q12 + q23);
            const auto m = 0.5 * (q012 + q123);
            lo = {q[0], q01, q012, m};
            hi = {m, q123, q23, q[3]};
        };
        split(s.p, a.p, b.p);
        split(s.r, a.r, b.r);
        return {a, b};
    }

    // capsule_may_hit's distances carry a few roundings of the largest |P - o| component; this
    // many ulps of it cover them (the test's slack, as it was when computed per test).
    static constexpr double kCapsuleSlackUlps = 16.0;
    // The float reach of a capsule or end ball that holds radius r about its float ends, for a
    // segment whose largest |coordinate| is mag: r grown by the float rounding of the ends (2^-24
    // mag each), the double rounding of the sum, and the capsule's part of capsule_may_hit's slack
    // (the ends' coordinates are within 2^-24 of mag; the origin's part is Ctx::capsule_slack).
    static float reach_holding(double r, double mag) {
        return float_up(r * (1.0 + 16.0 * DBL_EPSILON) +
                        (2.0 * 0x1p-24 + 16.0 * DBL_EPSILON + kCapsuleSlackUlps * DBL_EPSILON * (1.0 + 0x1p-20)) * mag);
    }
    // The largest |coordinate| of a segment's control points.
    static double coordinate_magnitude(const Segment& s) {
        double mag = 0.0;
        for (const Vec3& p : s.p) mag = std::max({mag, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        return mag;
    }
    // capsule_of bounds a cubic by its Bernstein coefficients on 2^this equal parts of [0, 1]:
    // the bound converges on the cubic's maximum quadratically with the parts' width; 4 parts
    // leave it within 6% of it on the capsule's cubics (3u (1 - u)^2: 0.469 for 4/9), 8 within 1%
    // (0.449) for 5% more build instructions and no fewer traced ones.
    static constexpr int kCapsuleBoundDepth = 2;
    // That bound for the cubic with Bernstein coefficients c0..c3 (de Casteljau at the
    // midpoints: halving and adding values >= 0 rounds by ulps, which reach_holding's relative
    // slack covers). Written out rather than through Bernstein::split(0.5), whose general-t steps
    // cost the scene's build 1.8% more instructions (the head, callgrind).
    template <int Depth = kCapsuleBoundDepth>
    static double cubic_bound(double c0, double c1, double c2, double c3) {
        if constexpr (Depth == 0) {
            return std::max(std::max(c0, c1), std::max(c2, c3));
        } else {
            const double q01 = 0.5 * (c0 + c1), q12 = 0.5 * (c1 + c2), q23 = 0.5 * (c2 + c3);
            const double q012 = 0.5 * (q01 + q12), q123 = 0.5 * (q12 + q23), m = 0.5 * (q012 + q123);
            return std::max(cubic_bound<Depth - 1>(c0, q01, q012, m), cubic_bound<Depth - 1>(m, q123, q23, c3));
        }
    }

    // A capsule that holds both solids of a segment, about its chord P0 P3 or the chord moved by a
    // vector m. With P1', P2' the points of the chord nearest to P1, P2 and D1 = P1 - P1', D2 =
    // P2 - P2', c(u) = B0 P0 + B1 P1' + B2 P2' + B3 P3 lies on the chord (Bernstein weights B_i,
    // which sum to 1), and p(u) - (c(u) + m) = B0 (-m) + B1 (D1 - m) + B2 (D2 - m) + B3 (-m);
    // with r(u) = sum B_i r_i every point of either solid lies within h(u) = sum B_i (|E_i| +
    // max(r_i, 0)) of the moved chord (E_i those four offsets), a cubic that cubic_bound bounds.
    // m = 0, or m = (D1 + D2) / 4 where P1 and P2 lie to one side: an arc (curly hair, D1 ~ D2) is
    // held by half its offset about the chord moved halfway towards it, where the chord itself
    // needs 3/4 of it. The ends are stored rounded to float: every point of the true (moved) chord
    // is within the rounding (sqrt(3) 2^-24 of the largest coordinate) of the stored one, which
    // reach_holding adds, rounding the whole up with room for the rounding of its computation.
    // (Against the chord with the largest radius added whole, the moved and tapered bounds cut
    // first-hit instructions by 0.8% on straight.hair, 1.7% on the fur ball, 4.2% on the curly
    // head, callgrind; the build's by +3.6%.)
    static Capsule capsule_of(const Segment& s, std::uint32_t index) {
        const Vec3 a = s.p[0], ab = s.p[3] - s.p[0];
        const double l2 = dot(ab, ab);
        const double inv_l2 = l2 > 0.0 ? 1.0 / l2 : 0.0;
        // p less a point of the chord, the nearest up to rounding (any chord point will do).
        auto offset = [&](const Vec3& p) { return p - (a + std::clamp(dot(p - a, ab) * inv_l2, 0.0, 1.0) * ab); };
        const Vec3 D1 = offset(s.p[1]), D2 = offset(s.p[2]);
        const double r0 = std::max(s.r[0], 0.0), r1 = std::max(s.r[1], 0.0), r2 = std::max(s.r[2], 0.0),
                     r3 = std::max(s.r[3], 0.0);
        double reach = cubic_bound(r0, length(D1) + r1, length(D2) + r2, r3);
        Vec3 m{0, 0, 0};
        if (dot(D1, D2) > 0.0) {
            const Vec3 c = 0.25 * (D1 + D2);
            const double lc = length(c);
            if (const double g = cubic_bound(lc + r0, length(D1 - c) + r1, length(D2 - c) + r2, lc + r3); g < reach)
                reach = g, m = c;
        }
        Capsule c;
        double mag = coordinate_magnitude(s);
        for (int k = 0; k < 3; ++k) {
            const double e0 = s.p[0][k] + m[k], e3 = s.p[3][k] + m[k];
            c.p0[k] = static_cast<float>(e0);
            c.p3[k] = static_cast<float>(e3);
            mag = std::max({mag, std::fabs(e0), std::fabs(e3)});  // the moved ends' rounding
        }
        c.reach = reach_holding(reach, mag);
        c.segment = index;
        return c;
    }

    // The reach of the ball about end point e of a segment (0: P0, 1: P3), centred on that point
    // rounded to float, that holds that end's face with the margin of kOpenEndFaceMargin, grown as
    // a capsule's (reach_holding).
    static float end_face_reach(const Segment& s, int e) {
        const Vec3 c = s.p[e == 0 ? 0 : 3];
        double extent = 0.0;
        for (const Vec3& p : s.p) extent = std::max(extent, length(p - c));
        const double rmax = std::max(0.0, s.max_radius());
        const double r = std::max(0.0, s.r[e == 0 ? 0 : 3]) + scene_knobs::kOpenEndFaceMargin * (rmax + extent);
        return reach_holding(r, coordinate_magnitude(s));
    }
    // Whether the ray may meet strand st's open end e (its face) for t in [t0, t1]: the end ball
    // as a capsule of zero length.
    bool open_end_may_hit(std::uint32_t st, int e, const Ctx& c, double t0, double t1) const {
        const Strand& S = strands_[st];
        const std::array<float, 3> f = e == 0 ? segs_.point_in_float(S.begin, 0) : segs_.point_in_float(S.end - 1, 3);
        const Capsule cap{{f[0], f[1], f[2]}, S.end_reach[e], {f[0], f[1], f[2]}, 0};
        return capsule_may_hit(cap, c, t0, t1);
    }

    // Quick reject: the ray's line stays farther than the reach from the chord, or the capsule
    // lies wholly before t0 or after t1 along the ray. In the plane normal to the ray the line is
    // a point and the chord a segment; the distance is exact up to a few ulps of |P - o|, which
    // the slack covers.
    bool may_hit(std::uint32_t i, const Ctx& c) const {
        return capsule_may_hit(capsule_of(segs_[i], i), c, -kInfinity, kInfinity);
    }
    bool slot_may_hit(std::uint32_t k, const Ctx& c, double t0, double t1) const {
        return capsule_may_hit(slots_[k], c, t0, t1);
    }
    static bool capsule_may_hit(const Capsule& s, const Ctx& c, double t0, double t1) {
        double near;
        return capsule_may_hit(s, c, t0, t1, near);
    }
    // near: where along the unit direction (s = t |d|) the capsule begins, min(ae, be) - lim: no
    // point of it lies before (capsule_after).
    HAIRLINE_ALWAYS_INLINE static bool capsule_may_hit(const Capsule& s, const Ctx& c, double t0, double t1, double& near) {
        const Vec3 a = Vec3{s.p0[0], s.p0[1], s.p0[2]} - c.o, b = Vec3{s.p3[0], s.p3[1], s.p3[2]} - c.o;
        const double ae = dot(a, c.e), be = dot(b, c.e);
        const Vec3 ap = a - ae * c.e, bp = b - be * c.e;
        const Vec3 ab = bp - ap;
        const double l2 = dot(ab, ab);
        const double u = l2 > 0.0 ? std::clamp(-dot(ap, ab) / l2, 0.0, 1.0) : 0.0;
        const Vec3 q = ap + u * ab;
        // The slack: kCapsuleSlackUlps ulps of the largest |P - o| component, which is at most the
        // capsule's own coordinates' (in its reach, reach_holding) plus the origin's (per ray).
        const double lim = static_cast<double>(s.reach) + c.capsule_slack;
        const double s0 = t0 * c.dlen;
        near = std::min(ae, be) - lim;
        // Negated: a NaN (invalid ray) does not reject, the solver then finds nothing.
        return !(dot(q, q) > lim * lim) && !(std::max(ae, be) + lim < s0 - 4.0 * DBL_EPSILON * std::fabs(s0)) &&
               !capsule_after(near, c, t1);
    }
    // Whether a capsule that begins at near (capsule_may_hit) lies wholly after ray t t1.
    static bool capsule_after(double near, const Ctx& c, double t1) {
        const double s1 = t1 * c.dlen;
        return near > s1 + 4.0 * DBL_EPSILON * std::fabs(s1);
    }

    bool box_meets(std::uint32_t i, const Ctx& c, double t0, double t1) const {
        double tn;
        return slab_hit(segment_box(segs_[i]), c.rb, t0, t1, tn);
    }

    bool all_closed() const { return solid_ == Solid::round || caps_ == Caps::closed; }

    std::uint32_t strand_of(std::uint32_t i) const { return strand_of_(i); }

    // The solver's caps for segment i: the strand's caps at strand ends, closed at inner joints.
    Caps segment_caps(std::uint32_t i) const {
        const Strand& st = strands_[strand_of(i)];
        const bool start = i == st.begin ? has_cap(caps_, 0) : true;
        const bool end = i + 1 == st.end ? has_cap(caps_, 1) : true;
        return static_cast<Caps>((start ? 1u : 0u) | (end ? 2u : 0u));
    }

    // need_hi = false: the exits may be left unsolved, each interval's hi then only a lower bound
    // (>= its lo).
    // t_limit: intervals that begin after it may be left out (the solvers' append_intervals).
    void seg_intervals(std::uint32_t i, const Ray& ray, const Ctx& c, SegIntervals& out, bool need_hi = true,
                       double t_limit = kInfinity) const {
        out.clear();
        const Segment seg = segs_[i];
        const std::int32_t tag = static_cast<std::int32_t>(i);
        if (solid_ == Solid::round) round::append_intervals(seg, ray, c.frame, tag, out, need_hi, t_limit);
        else disc::append_intervals(seg, ray, c.frame, segment_caps(i), tag, out, need_hi, t_limit);
    }

    // Only for all-closed scenes (inner joints and strand ends all closed): whether some point
    // of [start, tmax] is inside segment i, start skipping the strand's surface at the origin.
    bool segment_any_hit(std::uint32_t i, Ray ray, const Ctx& c) const {
        ray.tmin = start_of(ray, gap_of(strand_of(i), c));
        if (!(ray.tmin <= ray.tmax)) return false;
        const Segment seg = segs_[i];
        return solid_ == Solid::round ? round::any_hit(seg, ray, c.frame) : disc::any_hit(seg, ray, c.frame, Caps::closed);
    }

    // gap(t) of scene_knobs for one strand and ray.
    struct Gap {
        double base;    // kJointGapRadius * rmax / |d|
        double origin;  // kJointGapUlps * DBL_EPSILON * |o|max / |d|
        double operator()(double t) const {
            if (!std::isfinite(t)) return base;
            return std::max(base, scene_knobs::kJointGapUlps * DBL_EPSILON * std::fabs(t) + origin);
        }
    };
    static Gap gap_for(double rmax, const Ctx& c) { return {scene_knobs::kJointGapRadius * rmax * c.inv_dlen, c.gap_origin}; }
    Gap gap_of(std::uint32_t strand, const Ctx& c) const { return gap_for(strands_[strand].rmax, c); }

    // Where a strand's crossings start to count: a gap after tmin (crossings before it are the
    // surface the ray starts on).
    static double start_of(const Ray& ray, const Gap& gap) { return ray.tmin + gap(ray.tmin); }

    // Stable sort by entry, then join intervals that overlap or are less than gap apart. Stable:
    // with the segments appended in index order, equal entries resolve as in the reference.
    static void merge_with_gap(std::vector<Interval>& v, const Gap& gap) {
        const std::size_t n = v.size();
        if (n > 48) {
            std::stable_sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return a.lo.s < b.lo.s; });
        } else {
            for (std::size_t i = 1; i < n; ++i) {
                const Interval x = v[i];
                std::size_t j = i;
                while (j > 0 && v[j - 1].lo.s > x.lo.s) {
                    v[j] = v[j - 1];
                    --j;
                }
                v[j] = x;
            }
        }
        std::size_t out = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (out > 0 && v[i].lo.s <= v[out - 1].hi.s + gap(v[out - 1].hi.s)) {
                if (v[i].hi.s > v[out - 1].hi.s) v[out - 1].hi = v[i].hi;
            } else {
                v[out++] = v[i];
            }
        }
        v.resize(out);
    }

    // As intervals.hpp's first_boundary, on a vector.
    static std::optional<std::pair<Boundary, bool>> first_boundary_of(const std::vector<Interval>& merged, double smin,
                                                                      double smax) {
        for (const Interval& iv : merged) {
            if (iv.lo.s > smax) break;
            if (iv.lo.s >= smin && iv.lo.reportable) return std::pair{iv.lo, true};
            if (iv.hi.s >= smin && iv.hi.s <= smax && iv.hi.reportable) return std::pair{iv.hi, false};
        }
        return std::nullopt;
    }

    // All segments of a strand, solved and appended in index order (the reference's way).
    void gather_all(std::uint32_t strand, const Ray& ray, const Ctx& c, Scratch& s) const {
        s.iv.clear();
        SegIntervals sv;
        for (std::uint32_t j = strands_[strand].begin; j < strands_[strand].end; ++j) {
            seg_intervals(j, ray, c, sv);
            s.iv.insert(s.iv.end(), sv.begin(), sv.end());
        }
    }

    SceneHit make_hit(const Ray& ray, const Boundary& b, bool entering) const {
        const Segment seg = segs_[static_cast<std::uint32_t>(b.tag)];
        return make_hit(prepare(seg, ray), b, entering);
    }
    // p: prepare(segment b.tag, ray), which may serve several ends of that segment.
    SceneHit make_hit(const Prepared& p, const Boundary& b, bool entering) const {
        const std::uint32_t i = static_cast<std::uint32_t>(b.tag);
        const Hit h = solid_ == Solid::round ? round::hit_at(p, b, entering) : disc::hit_at(p, b, entering);
        SceneHit out;
        out.t = h.t;
        out.segment = b.tag;
        out.strand = strands_[strand_of(i)].id;
        out.u = h.u;
        out.v = h.v;
        out.normal = h.normal;
        out.entering = h.entering;
        return out;
    }

    // crossings_of_ids for the segment ids a walk gathered: in leaf order, a segment twice where
    // both its halves' references were met.
    void gathered_crossings(const Ray& ray, const Ctx& c, Scratch& s, std::vector<SceneHit>& out) const {
        std::sort(s.ids.begin(), s.ids.end());
        s.ids.erase(std::unique(s.ids.begin(), s.ids.end()), s.ids.end());
        crossings_of_ids(ray, c, s, out);
    }

    // Crossings of the strands of the sorted segment ids (every segment of those strands that the
    // ray can meet must be among them).
    void crossings_of_ids(const Ray& ray, const Ctx& c, Scratch& s, std::vector<SceneHit>& out) const {
        out.clear();
        s.reports.clear();
        SegIntervals sv;
        std::size_t k = 0;
        while (k < s.ids.size()) {
            const std::uint32_t st = strand_of(s.ids[k]);
            s.iv.clear();
            for (; k < s.ids.size() && strand_of(s.ids[k]) == st; ++k) {
                seg_intervals(s.ids[k], ray, c, sv);
                s.iv.insert(s.iv.end(), sv.begin(), sv.end());
            }
            if (s.iv.empty()) continue;
            const Gap g = gap_of(st, c);
            merge_with_gap(s.iv, g);
            const double t0 = start_of(ray, g);
            for (const Interval& iv : s.iv) {
                if (iv.lo.s > ray.tmax) break;
                if (iv.lo.s >= t0 && iv.lo.reportable) s.reports.emplace_back(iv.lo, true);
                if (iv.hi.s >= t0 && iv.hi.s <= ray.tmax && iv.hi.reportable) s.reports.emplace_back(iv.hi, false);
            }
        }
        // The hits, one frame per segment: a ray through a segment usually reports its entry and
        // its exit there.
        const std::size_t n = s.reports.size();
        out.resize(n);
        s.order.resize(n);
        for (std::size_t i = 0; i < n; ++i) s.order[i] = static_cast<std::uint32_t>(i);
        std::sort(s.order.begin(), s.order.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return s.reports[a].first.tag < s.reports[b].first.tag; });
        for (std::size_t i = 0; i < n;) {
            const std::int32_t tag = s.reports[s.order[i]].first.tag;
            const Segment seg = segs_[static_cast<std::uint32_t>(tag)];
            const Prepared p = prepare(seg, ray, c.frame);
            for (; i < n && s.reports[s.order[i]].first.tag == tag; ++i) {
                const auto& [b, entering] = s.reports[s.order[i]];
                out[s.order[i]] = make_hit(p, b, entering);
            }
        }
        // By t, equal t in the order found (strand order). Insertion sort for the usual handful.
        auto by_t = [](const SceneHit& a, const SceneHit& b) { return a.t < b.t; };
        if (n > 32) {
            std::stable_sort(out.begin(), out.end(), by_t);
        } else {
            for (std::size_t i = 1; i < n; ++i) {
                const SceneHit x = out[i];
                std::size_t j = i;
                for (; j > 0 && by_t(x, out[j - 1]); --j) out[j] = out[j - 1];
                out[j] = x;
            }
        }
    }

    // ---- first hit ---------------------------------------------------------------------------
    //
    // Let t0 = start_of(ray) for a strand S. S needs no merge when the ray is not inside S at t0
    // (no interval of S comes within a few gaps of t0) and every crossing in range is reportable
    // (closed caps, or the ray misses the balls about S's open ends): then S's first crossing is
    // the smallest entry >= t0 over its segments, which no other interval of S can cover (a covering
    // interval would enter earlier, at or after t0, or hold t0). Such a strand contributes each
    // segment's entries as they are met. Any other strand is merged in full the first time it is
    // met ("resolved"), over the segments whose boxes the ray meets in range.

    // simple: the strand's first crossing is its segments' smallest entry (classify); resolved:
    // its merged intervals were needed and are done; witness (any hit with open caps): the ray
    // cannot reach an open end and does not start in the strand, so a point proven inside any
    // of its segments (closed inner joints) implies a crossing of its surface (witness_safe).
    enum class StrandState : std::uint8_t { simple, resolved, witness };

    // The segments solved lately for this ray, so that a segment met through both of its
    // references is solved once. Forgetting one only costs a second (identical) solve.
    struct RecentSegments {
        std::uint32_t id[scene_knobs::kRecentSegments];
        int count = 0, next = 0;
        bool insert(std::uint32_t s) {  // false if s is there already
            for (int k = 0; k < count; ++k)
                if (id[k] == s) return false;
            id[count < scene_knobs::kRecentSegments ? count++ : (next++ % scene_knobs::kRecentSegments)] = s;
            return true;
        }
    };

    struct StrandCache {
        std::uint32_t strand[scene_knobs::kStrandCache];
        StrandState state[scene_knobs::kStrandCache];
        int count = 0, next = 0;
        StrandState* find(std::uint32_t s) {
            for (int k = 0; k < count; ++k)
                if (strand[k] == s) return &state[k];
            return nullptr;
        }
        StrandState* insert(std::uint32_t s, StrandState st) {
            const int k = count < scene_knobs::kStrandCache ? count++ : (next++ % scene_knobs::kStrandCache);
            strand[k] = s;
            state[k] = st;
            return &state[k];
        }
    };

    // Per strand and ray: where crossings start to count, and how close to it an interval must
    // come to make the strand need a merge (4 gaps: the merge measures its gap at an interval's
    // end, a hair away from t0, and start_of added one).
    struct StartWindow {
        double t0, w;
    };
    StartWindow start_window(std::uint32_t st, const Ray& ray, const Ctx& c) const {
        const Gap g = gap_of(st, c);
        return {start_of(ray, g), 4.0 * g(ray.tmin)};
    }

    const SegIntervals* computed_of(const Scratch& s, std::uint32_t j) const {
        for (const auto& [id, sv] : s.computed)
            if (id == j) return &sv;
        return nullptr;
    }

    StrandState classify(std::uint32_t st, std::uint32_t i, const SegIntervals& sv, const Ray& ray, const Ctx& c,
                         double tmax, Scratch& s) const {
        const Strand& S = strands_[st];
        const StartWindow sw = start_window(st, ray, c);
        s.computed.clear();  // what resolve may reuse: this strand's solves for this ray only
        if (!all_closed()) {
            const double t1 = tmax + 4.0 * gap_of(st, c)(tmax);
            for (int end = 0; end < 2; ++end) {
                if (has_cap(caps_, end)) continue;
                const std::uint32_t j = end == 0 ? S.begin : S.end - 1;
                if (j == i) {
                    // Segment i's own intervals say whether the ray crosses this open end's face
                    // (they hold every crossing of i on the ray; the solver marks a face's
                    // crossing not reportable, and where its fast path leaves an exit unsolved
                    // that exit is a rim point, never a face's crossing).
                    for (const Interval& iv : sv)
                        if (!iv.lo.reportable || !iv.hi.reportable) return StrandState::resolved;
                    continue;
                }
                if (open_end_may_hit(st, end, c, sw.t0 - sw.w, t1)) return StrandState::resolved;
            }
        }
        for (const Interval& iv : sv)
            if (!iv.lo.reportable) return StrandState::resolved;
        const double a = sw.t0 - sw.w, b = sw.t0 + sw.w;
        double tn;
        if (!slab_hit(S.box, c.rb, a, b, tn)) return StrandState::simple;
        auto holds_start = [&](const SegIntervals& v) {
            for (const Interval& iv : v)
                if (iv.lo.s <= b && iv.hi.s >= a) return true;
            return false;
        };
        for (std::uint32_t j = S.begin; j < S.end; ++j) {
            if (j == i) {
                if (holds_start(sv)) return StrandState::resolved;
                continue;
            }
            if (!box_meets(j, c, a, b) || !may_hit(j, c)) continue;  // the cheaper test first
            s.computed.emplace_back(j, SegIntervals{});
            seg_intervals(j, ray, c, s.computed.back().second);
            if (holds_start(s.computed.back().second)) return StrandState::resolved;
        }
        return StrandState::simple;
    }

    // For an any-hit ray with open caps: whether strand st can be decided by witnesses. The ray
    // starts outside the strand (its box misses the start window) and cannot come near an open
    // strand end's face within [start, tmax] (the balls about the end points miss it; this holds
    // for the end segments themselves too), so it can only get into the strand through the wall:
    // any point of [start, tmax] inside a segment's solid (closed at inner joints) was reached by
    // crossing the surface at or after start, and without such a point no segment of the strand
    // is met at all.
    bool witness_safe(std::uint32_t st, const Ray& ray, const Ctx& c, double tmax) const {
        const Strand& S = strands_[st];
        const StartWindow sw = start_window(st, ray, c);
        const double t1 = tmax + 4.0 * gap_of(st, c)(tmax);
        for (int end = 0; end < 2; ++end)
            if (!has_cap(caps_, end) && open_end_may_hit(st, end, c, sw.t0 - sw.w, t1)) return false;
        double tn;
        return !slab_hit(S.box, c.rb, sw.t0 - sw.w, sw.t0 + sw.w, tn);
    }

    // The strand's first crossing in [t0, tmax] from its merged intervals.
    std::optional<std::pair<Boundary, bool>> resolve(std::uint32_t st, std::uint32_t i, const SegIntervals& sv,
                                                     const Ray& ray, const Ctx& c, double tmax, Scratch& s) const {
        const Strand& S = strands_[st];
        const Gap g = gap_of(st, c);
        const StartWindow sw = start_window(st, ray, c);
        const double t0 = sw.t0 - sw.w, t1 = tmax + 4.0 * g(tmax);
        s.iv.clear();
        SegIntervals tmp;
        for (std::uint32_t j = S.begin; j < S.end; ++j) {
            const SegIntervals* v = nullptr;
            if (j == i) {
                v = &sv;
            } else if (const SegIntervals* done = computed_of(s, j)) {
                v = done;
            } else {
                if (!box_meets(j, c, t0, t1) || !may_hit(j, c)) continue;  // the cheaper test first
                seg_intervals(j, ray, c, tmp);
                v = &tmp;
            }
            s.iv.insert(s.iv.end(), v->begin(), v->end());
        }
        merge_with_gap(s.iv, g);
        return first_boundary_of(s.iv, sw.t0, tmax);
    }

    // The hit record of a first-hit walk's answer, in the frame its segment was solved in.
    SceneHit hit_of(const Ray& ray, const Ctx& c, const Best& b) const {
        const Segment seg = segs_[static_cast<std::uint32_t>(b.boundary.tag)];
        return make_hit(prepare(seg, ray, c.frame), b.boundary, b.entering);
    }

    // One slot of a closed scene's any-hit walk: false once a segment holds a point of the ray.
    bool closed_any_visit(std::uint32_t k, const Ray& ray, const Ctx& c, RecentSegments& seen, bool& found) const {
        if (!slot_may_hit(k, c, ray.tmin, ray.tmax) || !seen.insert(slots_[k].segment)) return true;
        found = segment_any_hit(slots_[k].segment, ray, c);
        return !found;
    }

    // any_hit of a closed scene for n <= Bvh::kPacket rays at once, in one packet walk.
    void closed_any_packet(const Ray* rays, int n, bool* out) const {
        constexpr int P = Bvh::kPacket;
        InPlace<Ctx, P> ctx;
        RecentSegments seen[P];
        bool found[P] = {};
        const RayBox* rb[P];
        double tmin[P];
        const double* tmax[P];
        for (int j = 0; j < n; ++j) {
            rb[j] = &ctx.make(rays[j]).rb;
            tmin[j] = rays[j].tmin;
            tmax[j] = &rays[j].tmax;
        }
        bvh_.traverse_packet(rb, (1u << n) - 1u, tmin, tmax,
                             [&](int j, std::uint32_t k) { return closed_any_visit(k, rays[j], ctx[j], seen[j], found[j]); });
        for (int j = 0; j < n; ++j) out[j] = found[j];
    }

    // Uninitialised room for up to N objects of T made in place, in order (a packet's per-ray
    // state), destroyed with it: an array of std::optional would be zeroed whole first (14 KB per
    // packet, a quarter of a packet's instructions on straight.hair).
    template <class T, int N>
    struct InPlace {
        alignas(T) unsigned char raw[N][sizeof(T)];
        int made = 0;
        InPlace() = default;
        InPlace(const InPlace&) = delete;
        InPlace& operator=(const InPlace&) = delete;
        ~InPlace() {
            for (int i = 0; i < made; ++i) (*this)[i].~T();
        }
        template <class... A>
        T& make(A&&... a) {  // the next one
            T* t = ::new (static_cast<void*>(raw[made])) T(std::forward<A>(a)...);
            ++made;
            return *t;
        }
        T& operator[](int i) { return *std::launder(reinterpret_cast<T*>(raw[i])); }
    };

    // One ray's first-hit walk (any hit with open caps: stop_at_any), the state its leaf visits
    // share: the closest crossing so far and the tmax it culls with, which strands are known
    // simple or resolved, the segments solved already.
    struct FirstWalk {
        const Ray& ray;
        const Ctx& c;  // Ctx(ray)
        bool stop_at_any;
        double t_back;  // the capsule test's reach back from tmin (first_impl)
        double tmax;
        Best best;
        StrandCache cache;
        RecentSegments seen;
        SegIntervals sv;
        FirstWalk(const Scene& sc, const Ray& r, const Ctx& ctx, bool stop)
            : ray(r), c(ctx), stop_at_any(stop),
              // The window reaches back from tmin by the start window (see classify); the capsule
              // test takes the widest strand's (rmax_all_), so that it rejects most slots before
              // their strand is looked up (a random access of its own).
              t_back(r.tmin - 4.0 * gap_for(sc.rmax_all_, ctx)(r.tmin)), tmax(r.tmax) {}
    };

    // stop_at_any: return as soon as any crossing in range is known (any_hit with open caps).
    Best first_impl(const Ray& ray, const Ctx& c, Scratch& s, bool stop_at_any) const {  // c: Ctx(ray)
        FirstWalk w(*this, ray, c, stop_at_any);
        bvh_.traverse_slots(c.rb, ray.tmin, w.tmax, [&](std::uint32_t k) { return first_visit(w, k, s); });
        return w.best;
    }

    // first_impl for n <= Bvh::kPacket rays at once, through one packet walk of the BVH: done(j,
    // Ctx(ray j), answer j) gets ray j's answer, the same as first_impl's: every segment whose
    // references' boxes the ray meets before its tmax is met by it, as in its own walk, and the
    // answer depends neither on the order nor on which other segments are solved besides (the
    // solves take the ray as given; consider picks the least t, ties by segment index). The
    // rays' leaf visits interleave, but each visit runs to its end before the next, so they can
    // share the thread's Scratch (it holds nothing from one visit to the next).
    template <class Done>
    void first_packet(const Ray* rays, int n, bool stop_at_any, Done&& done) const {
        constexpr int P = Bvh::kPacket;
        InPlace<Ctx, P> ctx;
        InPlace<FirstWalk, P> w;
        const RayBox* rb[P];
        double tmin[P];
        const double* tmax[P];
        for (int j = 0; j < n; ++j) {
            const Ctx& c = ctx.make(rays[j]);
            tmax[j] = &w.make(*this, rays[j], c, stop_at_any).tmax;
            rb[j] = &c.rb;
            tmin[j] = rays[j].tmin;
        }
        Scratch& s = scratch();
        bvh_.traverse_packet(rb, (1u << n) - 1u, tmin, tmax, [&](int j, std::uint32_t k) { return first_visit(w[j], k, s); });
        for (int j = 0; j < n; ++j) done(j, ctx[j], w[j].best);
    }

    // all_crossings for n <= kPacket consecutive rays, their BVH walks in one packet (unordered,
    // as all_crossings' own walk), then each ray on alone, as all_crossings. Each lane visits the
    // leaves its own walk visits (traverse_packet: lane by lane the single-ray test, and no tmax
    // is lowered here) but for leaves whose boxes begin past tmax, inside the float tests'
    // widening (2^-20 of t): their segments lie wholly beyond tmax, and farther beyond it than the
    // joint gap (64 ulps of t, or 1e-9 r) wherever tmax exceeds a thousandth of a hair's radius, so
    // that they merge with no interval that ends before it and every crossing comes out the same.
    void all_packet(const Ray* rays, int n, std::vector<SceneHit>* out) const {
        constexpr int P = Bvh::kPacket;
        InPlace<Ctx, P> ctx;
        const RayBox* rb[P];
        double tmin[P];
        const double* tmax[P];
        Scratch& s = scratch();
        for (int j = 0; j < n; ++j) {
            rb[j] = &ctx.make(rays[j]).rb;
            tmin[j] = rays[j].tmin;
            tmax[j] = &rays[j].tmax;
            s.lane_ids[j].clear();
        }
        bvh_.traverse_packet<false>(rb, (1u << n) - 1u, tmin, tmax, [&](int j, std::uint32_t k) {
            if (slot_may_hit(k, ctx[j], rays[j].tmin, rays[j].tmax)) s.lane_ids[j].push_back(slots_[k].segment);
            return true;
        });
        for (int j = 0; j < n; ++j) {
            std::swap(s.ids, s.lane_ids[j]);
            gathered_crossings(rays[j], ctx[j], s, out[j]);
        }
    }

    // One slot of a first-hit walk: false once the walk may stop (an any hit found).
    bool first_visit(FirstWalk& w, std::uint32_t k, Scratch& s) const {
        const Ray& ray = w.ray;
        const Ctx& c = w.c;
        double near;
        if (!capsule_may_hit(slots_[k], c, w.t_back, w.tmax, near)) return true;
        const std::uint32_t i = slots_[k].segment;
        const std::uint32_t st = strand_of(i);
        StrandState* state = w.cache.find(st);
        if (state && *state == StrandState::resolved) return true;
        if (!w.seen.insert(i)) return true;  // solved already through its other half
        if (w.stop_at_any) {
            if (!state && witness_safe(st, ray, c, w.tmax)) state = w.cache.insert(st, StrandState::witness);
            if (state && *state == StrandState::witness) {
                w.best.found = segment_any_hit(i, ray, c);
                return !w.best.found;
            }
        }
        // Entries first: where every interval starts after the start window (a ray from
        // outside the strand), the exits decide nothing here, and the solvers' fast paths need
        // not solve for them; otherwise, and before any merge, the segment is solved in full.
        // A segment whose capsule begins before the start window's end may hold the ray's
        // start (a secondary ray leaving this strand's surface): it is solved in full at once
        // (the answers are the same either way: no solver decision depends on need_hi).
        // Nothing after tmax and the merge's reach beyond it (resolve's t1) can matter, so the
        // solvers skip the parts of the segment wholly after that (behind a hit found already).
        const StartWindow sw = start_window(st, ray, c);
        const double t_limit = w.tmax + 4.0 * gap_of(st, c)(w.tmax);
        bool exact_hi = !capsule_after(near, c, sw.t0 + sw.w);
        seg_intervals(i, ray, c, w.sv, exact_hi, t_limit);
        auto full = [&] {
            if (exact_hi) return;
            seg_intervals(i, ray, c, w.sv, true, t_limit);
            exact_hi = true;
        };
        for (const Interval& iv : w.sv)
            if (!(iv.lo.s >= sw.t0 - sw.w)) {  // negated: NaN takes the full solve
                full();
                break;
            }
        bool relevant = false;
        for (const Interval& iv : w.sv) relevant = relevant || (iv.hi.s >= sw.t0 - sw.w && iv.lo.s <= w.tmax);
        if (!relevant) return true;
        if (!state) state = w.cache.insert(st, classify(st, i, w.sv, ray, c, w.tmax, s));
        bool simple = *state == StrandState::simple;
        // Guard: an entry through an open cap (not expected once classified simple) needs the merge.
        for (const Interval& iv : w.sv) simple = simple && iv.lo.reportable;
        if (simple) {
            for (const Interval& iv : w.sv)
                if (iv.lo.s >= sw.t0 && iv.lo.s <= w.tmax && consider(w.best, iv.lo, true)) w.tmax = iv.lo.s;
        } else {
            if (*state == StrandState::simple) s.computed.clear();
            full();  // the merge needs the exits
            const auto b = resolve(st, i, w.sv, ray, c, w.tmax, s);
            if (b && consider(w.best, b->first, b->second)) w.tmax = b->first.s;
            *state = StrandState::resolved;
        }
        return !(w.stop_at_any && w.best.found);

    }

    SegmentStore segs_;
    std::vector<Capsule> slots_;  // one per BVH reference, in leaf order
    StrandIndex strand_of_;
    std::vector<Strand> strands_;
    Bvh bvh_;
    Solid solid_;
    Caps caps_;
    double rmax_all_ = 0.0;  // the largest strand rmax (a bound of every strand's joint gap)
    double build_ms_ = 0.0;
};

}  // namespace hairline
