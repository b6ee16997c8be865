// hairline_bench_scene: one scene of Bezier hair segments, built and traced with hairline::Scene
// (disc solid with open caps, and the round solid) and with Embree 3's round Bezier curves, in
// the same process, on the same rays; timings side by side, and every ray the two disagree on
// judged against a brute-force exact answer.
//
// Driven by python/hairline/bench_scene.py (`hairline bench scene`), which writes the inputs:
//   --segments S.npy   (N, 4, 4) float64: control point k of segment i is (x, y, z, RADIUS)
//   --strands  I.npy   (N,) int32 or int64: the strand of each segment
//   --rays LABEL=R.npy (M, 8) float64 rows (ox, oy, oz, tmin, dx, dy, dz, tmax), repeatable
// The values are expected to be float32-representable (the Python side rounds them) so that
// Embree, which stores floats, and hairline, which computes in double, see the same numbers.
//
// Exit status: 0 success, 2 bad input or usage, 3 an Embree error.

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "hairline/disc.hpp"
#include "hairline/round.hpp"
#include "hairline/scene.hpp"
#include "hairline/segment.hpp"

#if HAIRLINE_BENCH_EMBREE
#include <embree3/rtcore.h>
#endif

namespace {

using hairline::Caps;
using hairline::kInfinity;
using hairline::Ray;
using hairline::Segment;
using hairline::Solid;
using hairline::Vec3;

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// --------------------------------------------------------------------------------------------
// .npy files: version 1-3 headers, C order, little-endian float64 / int32 / int64 only.

struct Npy {
    std::string descr;
    std::vector<std::size_t> shape;
    std::vector<char> data;
    std::size_t count() const {
        return std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
    }
};

Npy read_npy(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw UsageError(path + ": cannot open");
    std::vector<char> all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    auto fail = [&](const std::string& why) { return UsageError(path + ": not a supported .npy file (" + why + ")"); };
    if (all.size() < 10 || std::memcmp(all.data(), "\x93NUMPY", 6) != 0) throw fail("bad magic");
    const int major = static_cast<unsigned char>(all[6]);
    std::size_t hlen = 0, pos = 0;
    if (major == 1) {
        hlen = static_cast<unsigned char>(all[8]) | (static_cast<unsigned char>(all[9]) << 8);
        pos = 10;
    } else if (major == 2 || major == 3) {
        if (all.size() < 12) throw fail("truncated header");
        for (int i = 0; i < 4; ++i) hlen |= std::size_t(static_cast<unsigned char>(all[8 + i])) << (8 * i);
        pos = 12;
    } else {
        throw fail("version " + std::to_string(major));
    }
    if (pos + hlen > all.size()) throw fail("truncated header");
    const std::string h(all.data() + pos, hlen);
    auto value_of = [&](const std::string& key) {
        const auto k = h.find("'" + key + "'");
        if (k == std::string::npos) throw fail("no " + key);
        const auto colon = h.find(':', k);
        if (colon == std::string::npos) throw fail("no value for " + key);
        return colon + 1;
    };
    Npy out;
    {
        auto q = h.find('\'', value_of("descr"));
        auto e = h.find('\'', q + 1);
        if (q == std::string::npos || e == std::string::npos) throw fail("descr");
        out.descr = h.substr(q + 1, e - q - 1);
    }
    {
        const auto v = h.find_first_not_of(' ', value_of("fortran_order"));
        if (h.compare(v, 5, "False") != 0) throw fail("Fortran order");
    }
    {
        auto a = h.find('(', value_of("shape"));
        auto b = h.find(')', a);
        if (a == std::string::npos || b == std::string::npos) throw fail("shape");
        std::stringstream ss(h.substr(a + 1, b - a - 1));
        std::string item;
        while (std::getline(ss, item, ',')) {
            if (item.find_first_not_of(' ') == std::string::npos) continue;
            out.shape.push_back(std::stoull(item));
        }
    }
    std::size_t item = 0;
    if (out.descr == "<f8" || out.descr == "<i8") item = 8;
    else if (out.descr == "<i4") item = 4;
    else throw fail("dtype " + out.descr + "; expected <f8, <i4 or <i8");
    const std::size_t body = pos + hlen;
    if (all.size() - body != out.count() * item)
        throw fail("body has " + std::to_string(all.size() - body) + " bytes, shape needs " +
                   std::to_string(out.count() * item));
    out.data.assign(all.begin() + static_cast<std::ptrdiff_t>(body), all.end());
    return out;
}

std::vector<double> as_f8(const Npy& a, const std::string& what) {
    if (a.descr != "<f8") throw UsageError(what + ": expected float64, got " + a.descr);
    std::vector<double> v(a.count());
    std::memcpy(v.data(), a.data.data(), v.size() * 8);
    return v;
}

void write_npy_f8(const std::string& path, const std::vector<double>& v, std::size_t rows, std::size_t cols) {
    std::string h = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                    std::to_string(cols) + "), }";
    while ((10 + h.size() + 1) % 64 != 0) h += ' ';
    h += '\n';
    std::ofstream f(path, std::ios::binary);
    const char magic[] = "\x93NUMPY\x01\x00";
    f.write(magic, 8);
    const std::uint16_t hl = static_cast<std::uint16_t>(h.size());
    const char len[2] = {static_cast<char>(hl & 0xff), static_cast<char>(hl >> 8)};
    f.write(len, 2);
    f.write(h.data(), static_cast<std::streamsize>(h.size()));
    f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 8));
    if (!f) throw UsageError(path + ": write failed");
}

// --------------------------------------------------------------------------------------------
// Inputs

struct RaySet {
    std::string label;
    std::vector<Ray> rays;
};

struct Input {
    std::string name = "scene";
    std::vector<Segment> segments;
    std::vector<std::int32_t> strand_of;
    std::vector<RaySet> sets;
};

std::vector<Segment> load_segments(const std::string& path) {
    const Npy a = read_npy(path);
    if (a.shape.size() != 3 || a.shape[1] != 4 || a.shape[2] != 4)
        throw UsageError(path + ": segments must have shape (N, 4, 4)");
    const auto v = as_f8(a, path);
    std::vector<Segment> s(a.shape[0]);
    for (std::size_t i = 0; i < s.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            const double* c = &v[(i * 4 + k) * 4];
            s[i].p[k] = {c[0], c[1], c[2]};
            s[i].r[k] = c[3];
        }
        const auto e = hairline::check_segment(s[i]);
        if (e != hairline::InputError::none)
            throw UsageError(path + ": segment " + std::to_string(i) + ": " + hairline::describe(e));
    }
    return s;
}

std::vector<std::int32_t> load_strands(const std::string& path, std::size_t n) {
    const Npy a = read_npy(path);
    if (a.shape.size() != 1 || a.shape[0] != n)
        throw UsageError(path + ": strand ids must have shape (" + std::to_string(n) + ",)");
    std::vector<std::int32_t> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::int64_t x;
        if (a.descr == "<i4") {
            std::int32_t y;
            std::memcpy(&y, &a.data[i * 4], 4);
            x = y;
        } else if (a.descr == "<i8") {
            std::memcpy(&x, &a.data[i * 8], 8);
        } else {
            throw UsageError(path + ": strand ids must be int32 or int64");
        }
        if (x < 0 || x > INT32_MAX) throw UsageError(path + ": strand id out of range at row " + std::to_string(i));
        out[i] = static_cast<std::int32_t>(x);
    }
    return out;
}

std::vector<Ray> load_rays(const std::string& path) {
    const Npy a = read_npy(path);
    if (a.shape.size() != 2 || a.shape[1] != 8) throw UsageError(path + ": rays must have shape (M, 8)");
    const auto v = as_f8(a, path);
    std::vector<Ray> r(a.shape[0]);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double* c = &v[i * 8];
        r[i] = Ray{{c[0], c[1], c[2]}, {c[4], c[5], c[6]}, c[3], c[7]};
        const auto e = hairline::check_ray(r[i]);
        if (e != hairline::InputError::none)
            throw UsageError(path + ": ray " + std::to_string(i) + ": " + hairline::describe(e));
        // Embree takes tnear >= 0 only.
        if (r[i].tmin < 0) throw UsageError(path + ": ray " + std::to_string(i) + ": tmin < 0");
    }
    return r;
}

// --------------------------------------------------------------------------------------------
// Timing and threads

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Best of several passes (the machine is shared: the minimum is the least disturbed), at least
// one pass and at least min_total seconds in all, at most max_passes.
template <class F>
double best_seconds(F&& pass, double min_total, int max_passes) {
    double best = kInfinity, total = 0;
    for (int i = 0; i < max_passes && (i == 0 || total < min_total); ++i) {
        const auto t0 = Clock::now();
        pass();
        const double s = seconds_since(t0);
        best = std::min(best, s);
        total += s;
    }
    return best;
}

// Dynamic chunks over [0, n) on `threads` threads (the calling thread is one of them).
template <class F>
void parallel_chunks(std::size_t n, int threads, std::size_t chunk, F&& f) {
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (;;) {
            const std::size_t b = next.fetch_add(chunk);
            if (b >= n) return;
            f(b, std::min(n, b + chunk));
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
}

// --------------------------------------------------------------------------------------------
// What every engine answers, in one form for the comparison.

struct First {
    double t = kInfinity;
    std::int32_t segment = -1;
};

struct Answers {
    std::vector<First> first;
    std::vector<std::uint8_t> any;
    std::vector<std::uint32_t> crossings;  // per ray
    std::size_t total_crossings = 0;
};

struct QueryTimes {  // best seconds per pass, by thread count index
    std::vector<double> first, any, all;
    std::vector<std::string> first_mode, any_mode, all_mode;
};

struct Options {
    std::vector<int> threads{1, 2};
    double min_time = 0.3;
    int max_passes = 3;
    std::size_t max_classify = 4000;
    std::size_t spot_checks = 300;
    std::size_t dump = 0;
    std::size_t all_rays = 65536;           // all crossings trace at most about this many rays per set
    std::size_t max_classify_round = 500;   // round vs Embree: different solids, mostly "neither"  // print this many disagreeing rays of each kind on stderr
    bool round = true;
    bool embree = true;
    bool embree_robust = false;
    std::string embree_quality = "medium";
    std::string json;
    std::string hits_out, hits_set;
};

// --------------------------------------------------------------------------------------------
// hairline

struct HairlineEngine {
    Solid solid;
    std::unique_ptr<hairline::Scene> scene;
    std::vector<double> build_ms;  // wall clock, best of max_passes, by thread count index
    std::size_t bytes = 0;
    std::vector<hairline::SceneHit> first_buf;
    std::unique_ptr<bool[]> any_buf;
    std::vector<std::vector<hairline::SceneHit>> all_buf;

    // Open caps for the disc solid, as Embree; the round solid is always closed by its end balls.
    Caps caps() const { return solid == Solid::disc ? Caps::open : Caps::closed; }

    void build(const Input& in, const Options& opt) {
        for (int th : opt.threads) {
            scene.reset();
            // A throwaway scene first: any thread pool the library starts lazily starts here.
            hairline::Scene warm(std::vector<Segment>(in.segments.begin(), in.segments.begin() + 1),
                                 std::vector<std::int32_t>{in.strand_of[0]}, solid, caps(), th);
            // The copies are made before the clock starts: the scene takes its vectors by value.
            // The best of max_passes builds counts, as for the traced passes (and for Embree).
            double best = kInfinity;
            for (int pass = 0; pass < std::max(1, opt.max_passes); ++pass) {
                scene.reset();
                std::vector<Segment> s = in.segments;
                std::vector<std::int32_t> st = in.strand_of;
                const auto t0 = Clock::now();
                scene = std::make_unique<hairline::Scene>(std::move(s), std::move(st), solid, caps(), th);
                best = std::min(best, 1e3 * seconds_since(t0));
            }
            build_ms.push_back(best);
        }
        bytes = scene->memory_bytes();
    }

    void time(const RaySet& rs, const RaySet& sub, const Options& opt, QueryTimes& qt, Answers& ans) {
        const std::size_t n = rs.rays.size(), ns = sub.rays.size();
        first_buf.resize(n);
        any_buf.reset(new bool[n]);
        for (int th : opt.threads) {
            qt.first.push_back(best_seconds([&] { scene->first_hits(rs.rays.data(), n, first_buf.data(), th); },
                                            opt.min_time, opt.max_passes));
            qt.any.push_back(best_seconds([&] { scene->any_hits(rs.rays.data(), n, any_buf.get(), th); },
                                          opt.min_time, opt.max_passes));
            qt.all.push_back(best_seconds([&] { ans.total_crossings = scene->all_crossings(sub.rays.data(), ns, all_buf, th); },
                                          opt.min_time, opt.max_passes));
            qt.first_mode.push_back("first_hits");
            qt.any_mode.push_back("any_hits");
            qt.all_mode.push_back("all_crossings");
        }
        ans.first.resize(n);
        ans.any.resize(n);
        ans.crossings.resize(ns);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& h = first_buf[i];
            ans.first[i] = std::isfinite(h.t) ? First{h.t, h.segment} : First{};
            ans.any[i] = any_buf[i];
        }
        for (std::size_t i = 0; i < ns; ++i) ans.crossings[i] = static_cast<std::uint32_t>(all_buf[i].size());
    }
};

// --------------------------------------------------------------------------------------------
// Embree 3

#if HAIRLINE_BENCH_EMBREE

std::atomic<bool> g_embree_failed{false};

void embree_error(void*, RTCError code, const char* str) {
    std::fprintf(stderr, "embree error %d: %s\n", static_cast<int>(code), str ? str : "");
    g_embree_failed = true;
}

// Sums Embree's own allocations (it reports frees as negative byte counts).
bool embree_memory(void* user, ssize_t bytes, bool) {
    static_cast<std::atomic<std::int64_t>*>(user)->fetch_add(bytes);
    return true;
}

// The all-crossings query: a context filter that records each hit and rejects it, so that
// Embree goes on to the next. Hits reported twice (same primitive, same t) are kept once.
struct RecordContext {
    RTCIntersectContext ctx;
    std::vector<std::vector<std::pair<float, unsigned>>>* hits;
};

void record_and_reject(const RTCFilterFunctionNArguments* args) {
    auto* rc = reinterpret_cast<RecordContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const float t = RTCRayN_tfar(args->ray, args->N, i);
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        auto& list = (*rc->hits)[RTCRayN_id(args->ray, args->N, i)];
        bool seen = false;
        for (const auto& h : list) seen |= (h.first == t && h.second == prim);
        if (!seen) list.emplace_back(t, prim);
        args->valid[i] = 0;
    }
}

struct FRay {  // the rays in float, converted once, outside the timed passes
    float o[3], d[3], tnear, tfar;
};

template <int K> struct Packet;
template <> struct Packet<4> {
    using Hit = RTCRayHit4;
    using R = RTCRay4;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, Hit* h) { rtcIntersect4(v, s, c, h); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, R* r) { rtcOccluded4(v, s, c, r); }
};
template <> struct Packet<8> {
    using Hit = RTCRayHit8;
    using R = RTCRay8;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, Hit* h) { rtcIntersect8(v, s, c, h); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, R* r) { rtcOccluded8(v, s, c, r); }
};
template <> struct Packet<16> {
    using Hit = RTCRayHit16;
    using R = RTCRay16;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, Hit* h) { rtcIntersect16(v, s, c, h); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, R* r) { rtcOccluded16(v, s, c, r); }
};

template <class R>
void fill_ray(R& r, int j, const FRay& f, unsigned id) {
    r.org_x[j] = f.o[0];
    r.org_y[j] = f.o[1];
    r.org_z[j] = f.o[2];
    r.dir_x[j] = f.d[0];
    r.dir_y[j] = f.d[1];
    r.dir_z[j] = f.d[2];
    r.tnear[j] = f.tnear;
    r.tfar[j] = f.tfar;
    r.time[j] = 0.f;
    r.mask[j] = ~0u;
    r.id[j] = id;
    r.flags[j] = 0;
}

RTCRay single_ray(const FRay& f, unsigned id) {
    RTCRay r;
    r.org_x = f.o[0];
    r.org_y = f.o[1];
    r.org_z = f.o[2];
    r.dir_x = f.d[0];
    r.dir_y = f.d[1];
    r.dir_z = f.d[2];
    r.tnear = f.tnear;
    r.tfar = f.tfar;
    r.time = 0.f;
    r.mask = ~0u;
    r.id = id;
    r.flags = 0;
    return r;
}

struct EmbreeScene {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::atomic<std::int64_t> bytes{0};
    ~EmbreeScene() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

struct EmbreeEngine {
    std::vector<std::unique_ptr<EmbreeScene>> scenes;  // one device + scene per thread count
    std::vector<double> build_ms;
    std::size_t bytes = 0;
    int packet = 0;  // widest native packet size, 0 = none
    std::vector<float> vertices;
    std::vector<unsigned> indices;
    std::vector<FRay> frays, sfrays;  // the ray set, and the subset that all crossings trace
    std::vector<std::vector<std::pair<float, unsigned>>> all_buf;
    std::string version;

    static std::string name() { return "embree round bezier"; }

    void build(const Input& in, const Options& opt) {
        // Float4 (x, y, z, radius) vertices, consecutive segments of a strand sharing their joint
        // vertex when it is the same point and radius: Embree's own compact layout.
        const auto& segs = in.segments;
        for (std::size_t i = 0; i < segs.size(); ++i) {
            auto put = [&](int k) {
                vertices.insert(vertices.end(), {static_cast<float>(segs[i].p[k].x), static_cast<float>(segs[i].p[k].y),
                                                 static_cast<float>(segs[i].p[k].z), static_cast<float>(segs[i].r[k])});
            };
            const bool shared = i > 0 && in.strand_of[i] == in.strand_of[i - 1] && segs[i].p[0] == segs[i - 1].p[3] &&
                                segs[i].r[0] == segs[i - 1].r[3];
            if (shared) {
                indices.push_back(static_cast<unsigned>(vertices.size() / 4 - 1));
            } else {
                indices.push_back(static_cast<unsigned>(vertices.size() / 4));
                put(0);
            }
            put(1);
            put(2);
            put(3);
        }
        const RTCBuildQuality q = opt.embree_quality == "high"  ? RTC_BUILD_QUALITY_HIGH
                                  : opt.embree_quality == "low" ? RTC_BUILD_QUALITY_LOW
                                                                : RTC_BUILD_QUALITY_MEDIUM;
        for (int th : opt.threads) {
            auto es = std::make_unique<EmbreeScene>();
            const std::string cfg = "threads=" + std::to_string(th);
            es->device = rtcNewDevice(cfg.c_str());
            if (!es->device) throw std::runtime_error("rtcNewDevice failed");
            rtcSetDeviceErrorFunction(es->device, embree_error, nullptr);
            rtcSetDeviceMemoryMonitorFunction(es->device, embree_memory, &es->bytes);
            if (version.empty()) {
                const auto v = rtcGetDeviceProperty(es->device, RTC_DEVICE_PROPERTY_VERSION);
                version = std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
                if (rtcGetDeviceProperty(es->device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) packet = 16;
                else if (rtcGetDeviceProperty(es->device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) packet = 8;
                else if (rtcGetDeviceProperty(es->device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) packet = 4;
            }
            {
                // Starts the device's task scheduler outside the timed build.
                RTCScene warm = rtcNewScene(es->device);
                rtcCommitScene(warm);
                rtcReleaseScene(warm);
            }
            // The best of max_passes builds counts (as for hairline); each pass builds a new scene
            // on the same device after releasing the previous one.
            double best = kInfinity;
            for (int pass = 0; pass < std::max(1, opt.max_passes); ++pass) {
                if (es->scene) {
                    rtcReleaseScene(es->scene);
                    es->scene = nullptr;
                }
                const std::int64_t before = es->bytes.load();
                const auto t0 = Clock::now();
                es->scene = rtcNewScene(es->device);
                rtcSetSceneFlags(es->scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION |
                                                                       (opt.embree_robust ? RTC_SCENE_FLAG_ROBUST : 0)));
                rtcSetSceneBuildQuality(es->scene, q);
                RTCGeometry g = rtcNewGeometry(es->device, RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE);
                rtcSetGeometryBuildQuality(g, q);
                void* vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 16, vertices.size() / 4);
                void* ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, 4, indices.size());
                if (!vb || !ib) throw std::runtime_error("embree buffer allocation failed");
                std::memcpy(vb, vertices.data(), vertices.size() * 4);
                std::memcpy(ib, indices.data(), indices.size() * 4);
                rtcCommitGeometry(g);
                rtcAttachGeometry(es->scene, g);
                rtcReleaseGeometry(g);
                rtcCommitScene(es->scene);
                best = std::min(best, 1e3 * seconds_since(t0));
                bytes = static_cast<std::size_t>(es->bytes.load() - before);
            }
            build_ms.push_back(best);
            if (g_embree_failed) throw std::runtime_error("embree reported an error while building");
            scenes.push_back(std::move(es));
        }
    }

    void first_single(RTCScene s, std::size_t n, int th, std::vector<First>& out) {
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            for (std::size_t i = b; i < e; ++i) {
                RTCRayHit rh;
                rh.ray = single_ray(frays[i], static_cast<unsigned>(i));
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(s, &ctx, &rh);
                out[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? First{} : First{rh.ray.tfar, static_cast<std::int32_t>(rh.hit.primID)};
            }
        });
    }

    // A chunk of coherent rays (tile order from the Python side) as one stream call.
    void first_stream(RTCScene s, std::size_t n, int th, std::vector<First>& out) {
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            RTCRayHit rh[64];
            for (std::size_t i = b; i < e; ++i) {
                rh[i - b].ray = single_ray(frays[i], static_cast<unsigned>(i));
                rh[i - b].hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh[i - b].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect1M(s, &ctx, rh, static_cast<unsigned>(e - b), sizeof(RTCRayHit));
            for (std::size_t i = b; i < e; ++i) {
                const auto& h = rh[i - b];
                out[i] = h.hit.geomID == RTC_INVALID_GEOMETRY_ID ? First{} : First{h.ray.tfar, static_cast<std::int32_t>(h.hit.primID)};
            }
        });
    }

    template <int K>
    void first_packet(RTCScene s, std::size_t n, int th, std::vector<First>& out) {
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            for (std::size_t p = b; p < e; p += K) {
                typename Packet<K>::Hit rh;
                alignas(64) int valid[K];
                for (int j = 0; j < K; ++j) {
                    const std::size_t i = p + j;
                    valid[j] = i < e ? -1 : 0;
                    fill_ray(rh.ray, j, frays[i < e ? i : b], static_cast<unsigned>(i));
                    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
                }
                Packet<K>::intersect(valid, s, &ctx, &rh);
                for (int j = 0; j < K && p + j < e; ++j)
                    out[p + j] = rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID
                                     ? First{}
                                     : First{rh.ray.tfar[j], static_cast<std::int32_t>(rh.hit.primID[j])};
            }
        });
    }

    void any_single(RTCScene s, std::size_t n, int th, std::vector<std::uint8_t>& out) {
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            for (std::size_t i = b; i < e; ++i) {
                RTCRay r = single_ray(frays[i], static_cast<unsigned>(i));
                rtcOccluded1(s, &ctx, &r);
                out[i] = r.tfar == -kInfinity;  // Embree marks an occluded ray with tfar = -inf
            }
        });
    }

    template <int K>
    void any_packet(RTCScene s, std::size_t n, int th, std::vector<std::uint8_t>& out) {
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            for (std::size_t p = b; p < e; p += K) {
                typename Packet<K>::R r;
                alignas(64) int valid[K];
                for (int j = 0; j < K; ++j) {
                    const std::size_t i = p + j;
                    valid[j] = i < e ? -1 : 0;
                    fill_ray(r, j, frays[i < e ? i : b], static_cast<unsigned>(i));
                }
                Packet<K>::occluded(valid, s, &ctx, &r);
                for (int j = 0; j < K && p + j < e; ++j) out[p + j] = r.tfar[j] == -kInfinity;
            }
        });
    }

    std::size_t all_single(RTCScene s, std::size_t n, int th) {
        all_buf.resize(n);
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RecordContext rc;
            rtcInitIntersectContext(&rc.ctx);
            rc.ctx.filter = record_and_reject;
            rc.hits = &all_buf;
            for (std::size_t i = b; i < e; ++i) {
                all_buf[i].clear();
                RTCRayHit rh;
                rh.ray = single_ray(sfrays[i], static_cast<unsigned>(i));
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(s, &rc.ctx, &rh);
            }
        });
        std::size_t total = 0;
        for (const auto& l : all_buf) total += l.size();
        return total;
    }

    template <int K>
    std::size_t all_packet(RTCScene s, std::size_t n, int th) {
        all_buf.resize(n);
        parallel_chunks(n, th, 64, [&](std::size_t b, std::size_t e) {
            RecordContext rc;
            rtcInitIntersectContext(&rc.ctx);
            rc.ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            rc.ctx.filter = record_and_reject;
            rc.hits = &all_buf;
            for (std::size_t p = b; p < e; p += K) {
                typename Packet<K>::Hit rh;
                alignas(64) int valid[K];
                for (int j = 0; j < K; ++j) {
                    const std::size_t i = p + j;
                    valid[j] = i < e ? -1 : 0;
                    if (i < e) all_buf[i].clear();
                    fill_ray(rh.ray, j, sfrays[i < e ? i : b], static_cast<unsigned>(i < e ? i : b));
                    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
                }
                Packet<K>::intersect(valid, s, &rc.ctx, &rh);
            }
        });
        std::size_t total = 0;
        for (const auto& l : all_buf) total += l.size();
        return total;
    }

    // Each query is timed with single rays, with streams (first hit only) and with the widest
    // native packets; the fastest counts (its name is printed), so Embree is not handicapped by
    // a call style that suits it less.
    void time(const RaySet& rs, const RaySet& sub, const Options& opt, QueryTimes& qt, Answers& ans) {
        const std::size_t n = rs.rays.size(), ns = sub.rays.size();
        auto to_float = [](const std::vector<Ray>& in, std::vector<FRay>& out) {
            out.resize(in.size());
            for (std::size_t i = 0; i < in.size(); ++i) {
                const Ray& r = in[i];
                out[i] = FRay{{float(r.o.x), float(r.o.y), float(r.o.z)},
                              {float(r.d.x), float(r.d.y), float(r.d.z)},
                              float(r.tmin),
                              std::isinf(r.tmax) ? std::numeric_limits<float>::infinity() : float(r.tmax)};
            }
        };
        to_float(rs.rays, frays);
        to_float(sub.rays, sfrays);
        ans.first.assign(n, First{});
        ans.any.assign(n, 0);
        std::vector<First> tmp_first(n);
        std::vector<std::uint8_t> tmp_any(n);
        for (std::size_t ti = 0; ti < opt.threads.size(); ++ti) {
            const int th = opt.threads[ti];
            RTCScene s = scenes[ti]->scene;
            auto pick = [&](std::vector<std::pair<std::string, std::function<void()>>> modes, std::vector<double>& times,
                            std::vector<std::string>& names) {
                double best = kInfinity;
                std::string which;
                for (auto& [nm, fn] : modes) {
                    const double t = best_seconds(fn, opt.min_time, opt.max_passes);
                    if (t < best) best = t, which = nm;
                }
                times.push_back(best);
                names.push_back(which);
            };
            std::vector<std::pair<std::string, std::function<void()>>> fm{
                {"rtcIntersect1", [&] { first_single(s, n, th, tmp_first); }},
                {"rtcIntersect1M", [&] { first_stream(s, n, th, tmp_first); }}};
            std::vector<std::pair<std::string, std::function<void()>>> am{
                {"rtcOccluded1", [&] { any_single(s, n, th, tmp_any); }}};
            std::vector<std::pair<std::string, std::function<void()>>> xm{
                {"rtcIntersect1+filter", [&] { ans.total_crossings = all_single(s, ns, th); }}};
            if (packet == 16) {
                fm.emplace_back("rtcIntersect16", [&] { first_packet<16>(s, n, th, tmp_first); });
                am.emplace_back("rtcOccluded16", [&] { any_packet<16>(s, n, th, tmp_any); });
                xm.emplace_back("rtcIntersect16+filter", [&] { ans.total_crossings = all_packet<16>(s, ns, th); });
            } else if (packet == 8) {
                fm.emplace_back("rtcIntersect8", [&] { first_packet<8>(s, n, th, tmp_first); });
                am.emplace_back("rtcOccluded8", [&] { any_packet<8>(s, n, th, tmp_any); });
                xm.emplace_back("rtcIntersect8+filter", [&] { ans.total_crossings = all_packet<8>(s, ns, th); });
            } else if (packet == 4) {
                fm.emplace_back("rtcIntersect4", [&] { first_packet<4>(s, n, th, tmp_first); });
                am.emplace_back("rtcOccluded4", [&] { any_packet<4>(s, n, th, tmp_any); });
                xm.emplace_back("rtcIntersect4+filter", [&] { ans.total_crossings = all_packet<4>(s, ns, th); });
            }
            pick(fm, qt.first, qt.first_mode);
            pick(am, qt.any, qt.any_mode);
            pick(xm, qt.all, qt.all_mode);
            if (g_embree_failed) throw std::runtime_error("embree reported an error while tracing");
        }
        // The answers compared are rtcIntersect1's and rtcOccluded1's (the call styles must agree;
        // checked here, since a disagreement would be an Embree bug worth seeing).
        first_single(scenes.back()->scene, n, opt.threads.back(), ans.first);
        any_single(scenes.back()->scene, n, opt.threads.back(), ans.any);
        std::size_t style_diff = 0;
        if (packet) {
            if (packet == 16) first_packet<16>(scenes.back()->scene, n, opt.threads.back(), tmp_first);
            if (packet == 8) first_packet<8>(scenes.back()->scene, n, opt.threads.back(), tmp_first);
            if (packet == 4) first_packet<4>(scenes.back()->scene, n, opt.threads.back(), tmp_first);
            for (std::size_t i = 0; i < n; ++i)
                style_diff += tmp_first[i].segment != ans.first[i].segment ||
                              (std::isfinite(ans.first[i].t) && tmp_first[i].t != ans.first[i].t);
        }
        packet_vs_single_diff = style_diff;
        ans.total_crossings = all_single(scenes.back()->scene, ns, opt.threads.back());
        ans.crossings.resize(ns);
        for (std::size_t i = 0; i < ns; ++i) ans.crossings[i] = static_cast<std::uint32_t>(all_buf[i].size());
    }
    std::size_t packet_vs_single_diff = 0;
};

#endif  // HAIRLINE_BENCH_EMBREE

// --------------------------------------------------------------------------------------------
// The judge: a brute-force exact answer over every segment whose (conservative) box the ray
// meets, with the per-segment exact solvers, for the radius as given, shrunk by 1e-4 and grown
// by 1e-4 (the tolerance band of /work/shared/SOLIDS.md's "what exact is judged by").

constexpr double kRel = 1e-4;

struct Verdict {
    double te = kInfinity, tg = kInfinity, ts = kInfinity;  // exact, grown, shrunk first crossings
    double slack = 0;  // absolute radius slack added to the grown/shrunk solids (and to t's tolerance)
    bool inside_e = false, inside_g = false, inside_s = false;  // tmin inside a strand
    bool joint_e = false;  // te is on the flat face of an inner joint (a kink's wedge: see strand_first)
    std::int32_t seg = -1;                                  // the segment of te
};

class Judge {
  public:
    Judge(const std::vector<Segment>& segs, const std::vector<std::int32_t>& strand_of, double max_slack)
        : segs_(segs), strand_(strand_of), max_slack_(max_slack) {
        const std::size_t n = segs.size();
        stride_ = n;
        nblocks_ = (n + kBlock - 1) / kBlock;
        lo_.assign(3 * n, kInfinity);
        hi_.assign(3 * n, -kInfinity);
        blo_.assign(3 * n, kInfinity);
        bhi_.assign(3 * n, -kInfinity);
        rmax_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Segment& s = segs[i];
            double lo[3] = {kInfinity, kInfinity, kInfinity}, hi[3] = {-kInfinity, -kInfinity, -kInfinity};
            for (const Vec3& p : s.p)
                for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
            // r(u) <= max control radius and p(u) is in the control hull: the box holds every
            // ball and disc, grown by 1e-4 and then a margin for rounding.
            const double r = std::max(0.0, s.max_radius());
            rmax_[i] = r;
            double scale = 0;
            for (int a = 0; a < 3; ++a) scale = std::max({scale, std::abs(lo[a]), std::abs(hi[a])});
            const double m = r * (1 + 2 * kRel) + 2 * max_slack + 1e-12 * scale;
            for (int a = 0; a < 3; ++a) {
                lo_[a * n + i] = lo[a] - m;
                hi_[a * n + i] = hi[a] + m;
                const std::size_t b = i / kBlock;
                blo_[a * n + b] = std::min(blo_[a * n + b], lo[a] - m);
                bhi_[a * n + b] = std::max(bhi_[a * n + b], hi[a] + m);
            }
        }
    }

    double rmax(std::int32_t s) const { return s >= 0 ? rmax_[static_cast<std::size_t>(s)] : 0.0; }
    double max_slack() const { return max_slack_; }
    const Segment& segment(std::int32_t s) const { return segs_[static_cast<std::size_t>(s)]; }

    // The exact first crossing of the union of each strand's solid, for the radius scaled by 1,
    // 1 + 1e-4 and 1 - 1e-4: every candidate segment's crossings (inner joints closed, strand
    // ends as the scene's caps: open for the disc), paired into intervals by their entering
    // flags, merged per strand, and the first merged end at or after tmin.
    // slack (at most max_slack()) widens the band by an absolute radius: r (1 +- 1e-4) +- slack.
    Verdict judge(const Ray& ray, Solid solid, std::vector<std::uint32_t>& cand, double slack = 0) const {
        thread_local std::vector<double> tnear;
        thread_local std::vector<std::array<double, 3>> groups;  // strand's min tnear, first, end (in cand)
        candidates(ray, cand, tnear);
        groups.clear();
        for (std::size_t a = 0; a < cand.size();) {
            std::size_t b = a + 1;
            double tn = tnear[a];
            while (b < cand.size() && strand_[cand[b]] == strand_[cand[a]]) tn = std::min(tn, tnear[b++]);
            groups.push_back({tn, double(a), double(b)});
            a = b;
        }
        // Nearest strands first; a strand whose boxes all start beyond the best crossing so far
        // cannot hold an earlier one (merging only ever removes crossings).
        std::sort(groups.begin(), groups.end(), [](const auto& p, const auto& q) { return p[0] < q[0]; });
        Verdict v;
        v.slack = slack;
        const double dlen = hairline::length(ray.d);
        for (int which = 0; which < 3; ++which) {
            const double scale = which == 0 ? 1.0 : which == 1 ? 1 + kRel : 1 - kRel;
            const double add = which == 0 ? 0.0 : which == 1 ? slack : -slack;
            double best = kInfinity;
            std::int32_t best_seg = -1;
            bool inside = false, joint = false;
            for (const auto& g : groups) {
                if (g[0] > best) break;
                const auto a = static_cast<std::size_t>(g[1]), b = static_cast<std::size_t>(g[2]);
                strand_first(ray, solid, scale, add, dlen, cand.data() + a, b - a, best, best_seg, inside, joint);
            }
            (which == 0 ? v.te : which == 1 ? v.tg : v.ts) = best;
            (which == 0 ? v.inside_e : which == 1 ? v.inside_g : v.inside_s) = inside;
            if (which == 0) v.seg = best_seg, v.joint_e = joint;
        }
        return v;
    }

  private:
    struct Iv {
        double lo, hi;
        std::int32_t seg_lo, seg_hi;
        bool joint_lo, joint_hi;
    };

    // The first crossing at or after tmin of one strand (its candidate segments seg[0..n), in
    // index order), folded into best; inside is set where tmin lies inside the strand (a closed
    // solid's any hit without a crossing).
    void strand_first(const Ray& ray, Solid solid, double scale, double add, double dlen, const std::uint32_t* seg, std::size_t n,
                      double& best, std::int32_t& best_seg, bool& inside, bool& joint) const {
        thread_local std::vector<Iv> ivs;
        ivs.clear();
        double rmax = 0;
        for (std::size_t q = 0; q < n; ++q) {
            const std::uint32_t k = seg[q];
            Segment x = segs_[k];
            for (double& r : x.r) r = std::max(0.0, r * scale + add);
            rmax = std::max(rmax, x.max_radius());
            const bool prev = k > 0 && strand_[k - 1] == strand_[k];
            const bool next = k + 1 < segs_.size() && strand_[k + 1] == strand_[k];
            const auto caps = static_cast<Caps>((prev ? 1 : 0) | (next ? 2 : 0));
            const hairline::Crossings cr =
                solid == Solid::disc ? hairline::disc::all_crossings(x, ray, caps) : hairline::round::all_crossings(x, ray);
            // A crossing of an inner joint's face (u at the end that has a neighbour): where the
            // strand kinks (float32 control points make every smooth joint kink by ~1e-6 rad)
            // the two end discs leave a thin wedge outside both segments, and its faces are
            // real crossings of the union.
            auto at_joint = [&](const hairline::Hit& h) { return (prev && h.u <= 1e-12) || (next && h.u >= 1 - 1e-12); };
            double lo = -kInfinity;
            bool open = false, lo_joint = false;
            for (const auto& h : cr) {
                if (h.entering) {
                    lo = h.t, open = true, lo_joint = at_joint(h);
                } else {
                    ivs.push_back({open ? lo : -kInfinity, h.t, open ? std::int32_t(k) : -1, std::int32_t(k),
                                   open && lo_joint, at_joint(h)});
                    open = false;
                }
            }
            if (open) ivs.push_back({lo, kInfinity, std::int32_t(k), -1, lo_joint, false});
        }
        if (ivs.empty()) return;
        std::sort(ivs.begin(), ivs.end(), [](const Iv& p, const Iv& q) { return p.lo < q.lo; });
        // Where two sides of a joint meet, both are crossings of the segments but not of the
        // strand; they agree up to the rounding of two different solves, far below 1e-9 R.
        const double gap = 1e-9 * rmax / dlen;
        std::vector<Iv> merged;
        for (const Iv& iv : ivs) {
            if (!merged.empty() && iv.lo <= merged.back().hi + gap) {
                if (iv.hi > merged.back().hi)
                    merged.back().hi = iv.hi, merged.back().seg_hi = iv.seg_hi, merged.back().joint_hi = iv.joint_hi;
            } else {
                merged.push_back(iv);
            }
        }
        for (const Iv& iv : merged) {
            if (iv.lo == -kInfinity) inside = true;
            if (std::isfinite(iv.lo) && iv.lo >= ray.tmin && iv.lo < best) best = iv.lo, best_seg = iv.seg_lo, joint = iv.joint_lo;
            if (std::isfinite(iv.hi) && iv.hi >= ray.tmin && iv.hi <= ray.tmax && iv.hi < best)
                best = iv.hi, best_seg = iv.seg_hi, joint = iv.joint_hi;
        }
    }

    // Slab test in double over flat arrays (vectorises); a zero direction component gets a huge
    // finite inverse so that 0 * inv stays 0 instead of NaN.
    void candidates(const Ray& r, std::vector<std::uint32_t>& out, std::vector<double>& tnear) const {
        out.clear();
        tnear.clear();
        auto inv = [](double d) { return d != 0 ? 1.0 / d : 1e300; };
        const double ix = inv(r.d.x), iy = inv(r.d.y), iz = inv(r.d.z);
        const double t0 = r.tmin - 1e-9 * std::abs(r.tmin), t1 = r.tmax + 1e-9 * std::abs(r.tmax);
        double tn = 0;
        auto meets = [&](const double* L, const double* H, std::size_t i) {
            const double ax = (L[0 * stride_ + i] - r.o.x) * ix, bx = (H[0 * stride_ + i] - r.o.x) * ix;
            const double ay = (L[1 * stride_ + i] - r.o.y) * iy, by = (H[1 * stride_ + i] - r.o.y) * iy;
            const double az = (L[2 * stride_ + i] - r.o.z) * iz, bz = (H[2 * stride_ + i] - r.o.z) * iz;
            tn = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::max(std::min(az, bz), t0));
            const double tf = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::min(std::max(az, bz), t1));
            const double slack = 1e-12 * (std::abs(tn) + std::abs(tf));
            tn -= slack;
            return tn <= tf + 2 * slack;
        };
        const std::size_t n = segs_.size();
        for (std::size_t blk = 0; blk < nblocks_; ++blk) {
            if (!meets(blo_.data(), bhi_.data(), blk)) continue;
            for (std::size_t i = blk * kBlock, e = std::min(n, i + kBlock); i < e; ++i)
                if (meets(lo_.data(), hi_.data(), i)) out.push_back(static_cast<std::uint32_t>(i)), tnear.push_back(tn);
        }
    }

    // Boxes per segment, and per block of kBlock consecutive segments (consecutive segments are
    // neighbours along a strand, so a block's box stays small): a ray tests the blocks first.
    static constexpr std::size_t kBlock = 32;
    std::size_t stride_ = 0, nblocks_ = 0;
    std::vector<double> lo_, hi_;    // [axis * stride_ + segment]
    std::vector<double> blo_, bhi_;  // [axis * stride_ + block]
    const std::vector<Segment>& segs_;
    const std::vector<std::int32_t>& strand_;
    double max_slack_;
    std::vector<double> rmax_;
};

// Independent of every solver, for the dumps: how far the point x lies off the disc surface of
// segment s, as (|x - p(u)| - r(u)) / r(u) at the u whose normal plane holds x (closest such u).
double surface_residual(const Segment& s, const Vec3& x, double* u_out = nullptr) {
    auto f = [&](double u) { return hairline::dot(x - s.point(u), s.tangent(u)); };
    double best = kInfinity;
    constexpr int M = 4096;
    double fa = f(0.0);
    for (int k = 1; k <= M; ++k) {
        double a = (k - 1) / double(M), b = k / double(M);
        const double fb = f(b);
        if ((fa <= 0) != (fb <= 0)) {
            double lo = a, hi = b, flo = fa;
            for (int it = 0; it < 60; ++it) {
                const double m = 0.5 * (lo + hi), fm = f(m);
                if ((fm <= 0) == (flo <= 0)) lo = m, flo = fm;
                else hi = m;
            }
            const double u = 0.5 * (lo + hi), r = s.radius(u);
            const double res = (hairline::length(x - s.point(u)) - r) / r;
            if (std::abs(res) < std::abs(best)) {
                best = res;
                if (u_out) *u_out = u;
            }
        }
        fa = fb;
    }
    return best;
}

// Whether an answer is acceptable for the ray: whether it is, up to 1e-4 R in t, the exact answer
// for some radius scale in [1 - 1e-4, 1 + 1e-4], as far as the three scales 1 - 1e-4, 1 and
// 1 + 1e-4 tell. A miss is acceptable iff one of the three misses; a hit iff one of them hits and
// t lies in the band their first crossings span, widened by 1e-4 R (R the larger max radius of
// the reported and the exact segment). For closed solids this is SOLIDS.md's rule (meeting the
// shrunk solid forces a hit, missing the grown one a miss); with open caps a crossing can
// appear on shrinking (a ray leaving through an open end meets the shrunk tube's wall), hence
// "one of the three".
bool accept_first(const Verdict& v, const First& a, double dlen, const Judge& j) {
    const bool all_hit = std::isfinite(v.te) && std::isfinite(v.tg) && std::isfinite(v.ts);
    if (!std::isfinite(a.t)) return !all_hit;
    double lo = kInfinity, hi = -kInfinity;
    for (double t : {v.te, v.tg, v.ts})
        if (std::isfinite(t)) lo = std::min(lo, t), hi = std::max(hi, t);
    if (!std::isfinite(lo)) return false;
    const double tol = (kRel * std::max(j.rmax(a.segment), j.rmax(v.seg)) + v.slack) / dlen;
    return a.t >= lo - tol && a.t <= hi + tol;
}

// Any hit: a crossing in [tmin, tmax], or (closed solids) tmin inside the solid.
bool accept_any(const Verdict& v, bool hit, bool closed) {
    const int n = (std::isfinite(v.te) || (closed && v.inside_e)) + (std::isfinite(v.tg) || (closed && v.inside_g)) +
                  (std::isfinite(v.ts) || (closed && v.inside_s));
    return hit ? n > 0 : n < 3;
}

// Two first-hit answers disagree on hit vs miss, or on t by more than 1e-4 R.
enum class Diff { none, hit_miss, t };

Diff first_diff(const First& a, const First& b, double dlen, const Judge& j) {
    const bool ha = std::isfinite(a.t), hb = std::isfinite(b.t);
    if (ha != hb) return Diff::hit_miss;
    if (!ha) return Diff::none;
    const double tol = kRel * std::max(j.rmax(a.segment), j.rmax(b.segment)) / dlen;
    return std::abs(a.t - b.t) > tol ? Diff::t : Diff::none;
}

struct Tally {
    std::size_t rays = 0, checked = 0, hl_wrong = 0, em_wrong = 0, both = 0, neither = 0;
    std::size_t em_beyond_float = 0;  // of em_wrong + both: still wrong with the float slack
    std::size_t em_joint = 0;         // of em_wrong + both: the exact crossing is a joint face
    std::string cell() const {
        char buf[160];
        if (rays == 0) return "0";
        std::string chk = checked < rays ? " [" + std::to_string(checked) + " checked]" : "";
        std::snprintf(buf, sizeof buf, "%zu%s (hl %zu, em %zu, both %zu, neither %zu; em beyond float %zu, at joints %zu)",
                      rays, chk.c_str(), hl_wrong, em_wrong, both, neither, em_beyond_float, em_joint);
        return buf;
    }
    std::string json() const {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "{\"rays\": %zu, \"checked\": %zu, \"hairline_wrong\": %zu, \"embree_wrong\": %zu, "
                      "\"both_wrong\": %zu, \"neither_wrong\": %zu, \"embree_wrong_beyond_float\": %zu, "
                      "\"embree_wrong_at_joint\": %zu}",
                      rays, checked, hl_wrong, em_wrong, both, neither, em_beyond_float, em_joint);
        return buf;
    }
};

struct Comparison {
    Tally first_hit_miss, first_t, any, spot;
    std::size_t crossing_count_diff = 0;
    double t_err_median = 0, t_err_p99 = 0, t_err_max = 0;  // |t_hl - t_em| |d| / R on rays both hit alike
    // Hit points' distance off the disc surface / r(u), measured without any solver, on a sample
    // of rays both hit (disc comparison only); hits on a segment's end plane are left out.
    std::size_t resid_n = 0, resid_ends = 0;
    double resid_hl_max = 0, resid_em_median = 0, resid_em_max = 0;
};

// Classifies the rays in `idx` (a sample of at most max_classify of them), judging the hairline
// answer against `hl_solid` and the Embree answer against the disc solid with open caps.
// Returns the rays judged wrong (ray index, bit 1 hairline wrong, bit 2 Embree wrong).
template <class AcceptHl, class AcceptEm>
std::vector<std::pair<std::size_t, int>> classify(const std::vector<std::size_t>& idx, std::size_t max_classify,
                                                  Tally& tally, Solid hl_solid, const Judge& judge, const RaySet& rs,
                                                  int threads, AcceptHl&& ok_hl, AcceptEm&& ok_em) {
    tally.rays = idx.size();
    std::vector<std::size_t> pick = idx;
    if (pick.size() > max_classify) {
        std::mt19937_64 rng(12345);
        std::shuffle(pick.begin(), pick.end(), rng);
        pick.resize(max_classify);
    }
    tally.checked = pick.size();
    std::vector<std::uint8_t> verdict(pick.size());
    parallel_chunks(pick.size(), threads, 4, [&](std::size_t b, std::size_t e) {
        std::vector<std::uint32_t> cand;
        for (std::size_t k = b; k < e; ++k) {
            const std::size_t i = pick[k];
            const Ray& r = rs.rays[i];
            const Verdict vh = judge.judge(r, hl_solid, cand);
            const Verdict ve = hl_solid == Solid::disc ? vh : judge.judge(r, Solid::disc, cand);
            verdict[k] = static_cast<std::uint8_t>((ok_hl(i, vh) ? 0 : 1) | (ok_em(i, ve) ? 0 : 2));
            // Embree stores and computes in float: is it wrong beyond what that allows?
            if ((verdict[k] & 2) && !ok_em(i, judge.judge(r, Solid::disc, cand, judge.max_slack()))) verdict[k] |= 4;
            if ((verdict[k] & 2) && ve.joint_e) verdict[k] |= 8;
        }
    });
    std::vector<std::pair<std::size_t, int>> wrong;
    for (std::size_t k = 0; k < pick.size(); ++k) {
        tally.em_beyond_float += (verdict[k] & 4) != 0;
        tally.em_joint += (verdict[k] & 8) != 0;
        const auto v = verdict[k] & 3;
        if (v == 0) ++tally.neither;
        else if (v == 1) ++tally.hl_wrong;
        else if (v == 2) ++tally.em_wrong;
        else ++tally.both;
        if (v) wrong.emplace_back(pick[k], verdict[k]);
    }
    std::sort(wrong.begin(), wrong.end());
    return wrong;
}

Comparison compare(const Answers& hl, const Answers& em, Solid hl_solid, const Judge& judge, const RaySet& rs,
                   const Options& opt) {
    Comparison c;
    const std::size_t n = rs.rays.size();
    std::vector<double> dlen(n);
    for (std::size_t i = 0; i < n; ++i) dlen[i] = hairline::length(rs.rays[i].d);
    std::vector<std::size_t> hm, tt, an, agree;
    std::vector<double> terr;
    for (std::size_t i = 0; i < n; ++i) {
        const Diff d = first_diff(hl.first[i], em.first[i], dlen[i], judge);
        if (d == Diff::hit_miss) hm.push_back(i);
        else if (d == Diff::t) tt.push_back(i);
        else agree.push_back(i);
        if (hl.any[i] != em.any[i]) an.push_back(i);
        if (std::isfinite(hl.first[i].t) && std::isfinite(em.first[i].t)) {
            const double R = std::max(judge.rmax(hl.first[i].segment), judge.rmax(em.first[i].segment));
            if (R > 0) terr.push_back(std::abs(hl.first[i].t - em.first[i].t) * dlen[i] / R);
        }
    }
    for (std::size_t i = 0; i < std::min(hl.crossings.size(), em.crossings.size()); ++i)
        c.crossing_count_diff += hl.crossings[i] != em.crossings[i];
    if (!terr.empty()) {
        std::sort(terr.begin(), terr.end());
        c.t_err_median = terr[terr.size() / 2];
        c.t_err_p99 = terr[std::min(terr.size() - 1, terr.size() * 99 / 100)];
        c.t_err_max = terr.back();
    }
    const int th = opt.threads.empty() ? 1 : *std::max_element(opt.threads.begin(), opt.threads.end());
    auto ok_first_hl = [&](std::size_t i, const Verdict& v) { return accept_first(v, hl.first[i], dlen[i], judge); };
    auto ok_first_em = [&](std::size_t i, const Verdict& v) { return accept_first(v, em.first[i], dlen[i], judge); };
    const std::size_t cap = hl_solid == Solid::disc ? opt.max_classify : opt.max_classify_round;
    const auto w_hm = classify(hm, cap, c.first_hit_miss, hl_solid, judge, rs, th, ok_first_hl, ok_first_em);
    const auto w_t = classify(tt, cap, c.first_t, hl_solid, judge, rs, th, ok_first_hl, ok_first_em);
    const auto w_any = classify(an, cap, c.any, hl_solid, judge, rs, th,
                                [&](std::size_t i, const Verdict& v) { return accept_any(v, hl.any[i], hl_solid == Solid::round); },
                                [&](std::size_t i, const Verdict& v) { return accept_any(v, em.any[i], false); });
    // A random sample of the rays on which they agree: agreement alone proves nothing.
    const auto w_spot = classify(agree, opt.spot_checks, c.spot, hl_solid, judge, rs, th, ok_first_hl, ok_first_em);
    if (hl_solid == Solid::disc) {
        std::vector<std::size_t> both;
        for (std::size_t i = 0; i < n; ++i)
            if (std::isfinite(hl.first[i].t) && std::isfinite(em.first[i].t)) both.push_back(i);
        const std::size_t want = std::min(both.size(), opt.spot_checks);
        std::vector<double> em_res;
        for (std::size_t k = 0; k < want; ++k) {
            const std::size_t i = both[k * both.size() / want];
            const Ray& r = rs.rays[i];
            double uh = 0.5, ue = 0.5;
            const double rh = surface_residual(judge.segment(hl.first[i].segment), r.o + hl.first[i].t * r.d, &uh);
            const double re = surface_residual(judge.segment(em.first[i].segment), r.o + em.first[i].t * r.d, &ue);
            auto at_end = [](double res, double u) { return !std::isfinite(res) || u < 1e-9 || u > 1 - 1e-9; };
            if (at_end(rh, uh) || at_end(re, ue)) {
                ++c.resid_ends;
                continue;
            }
            ++c.resid_n;
            c.resid_hl_max = std::max(c.resid_hl_max, std::abs(rh));
            em_res.push_back(std::abs(re));
        }
        if (!em_res.empty()) {
            std::sort(em_res.begin(), em_res.end());
            c.resid_em_median = em_res[em_res.size() / 2];
            c.resid_em_max = em_res.back();
        }
    }
    if (opt.dump) {
        // The wrong answers in detail, with the hit points' distance to the surface measured
        // independently of every solver.
        std::vector<std::uint32_t> cand;
        auto show = [&](const char* kind, const std::vector<std::pair<std::size_t, int>>& wrong) {
            for (std::size_t k = 0; k < std::min(opt.dump, wrong.size()); ++k) {
                const std::size_t i = wrong[k].first;
                const int who = wrong[k].second & 3;
                const Ray& r = rs.rays[i];
                const Verdict v = judge.judge(r, hl_solid, cand);
                const Verdict vd = judge.judge(r, Solid::disc, cand);
                std::fprintf(stderr,
                             "%s %s: %s wrong%s: ray %zu o=(%.9g %.9g %.9g) d=(%.9g %.9g %.9g) t=[%.9g, %.9g]\n"
                             "  hairline t=%.12g seg=%d any=%d | embree t=%.12g seg=%d any=%d\n"
                             "  exact(%s) t=%.12g seg=%d grown %.12g shrunk %.12g | exact(disc) t=%.12g seg=%d "
                             "grown %.12g shrunk %.12g | R=%.6g\n",
                             rs.label.c_str(), kind, who == 1 ? "hairline" : who == 2 ? "embree" : "both",
                             (wrong[k].second & 4) ? " (embree beyond float slack)" : (wrong[k].second & 8) ? " (joint face)" : "", i, r.o.x,
                             r.o.y, r.o.z, r.d.x, r.d.y, r.d.z, r.tmin, r.tmax, hl.first[i].t, hl.first[i].segment,
                             hl.any[i], em.first[i].t, em.first[i].segment, em.any[i],
                             hl_solid == Solid::disc ? "disc" : "round", v.te, v.seg, v.tg, v.ts, vd.te, vd.seg, vd.tg,
                             vd.ts, std::max(judge.rmax(hl.first[i].segment), judge.rmax(em.first[i].segment)));
                for (const auto* a : {&hl.first[i], &em.first[i]})
                    if (std::isfinite(a->t)) {
                        double u = std::numeric_limits<double>::quiet_NaN();
                        const Segment& sg = judge.segment(a->segment);
                        const double res = surface_residual(sg, r.o + a->t * r.d, &u);
                        std::fprintf(stderr, "  %s hit point off segment %d's disc surface by %.3g r(u) at u=%.4f, r(u)=%.3g\n",
                                     a == &hl.first[i] ? "hairline" : "embree", a->segment, res, u,
                                     std::isfinite(u) ? sg.radius(u) : u);
                    }
            }
        };
        show("first hit/miss", w_hm);
        show("first t", w_t);
        show("any", w_any);
        show("agreeing (spot check)", w_spot);
    }
    return c;
}

// --------------------------------------------------------------------------------------------
// Output: one Markdown table per scene, and the same numbers as JSON.

std::string fmt(double x, int prec = 2) {
    if (!std::isfinite(x)) return "-";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", prec, x);
    return b;
}

std::string ratio(double a, double b) { return (b > 0 && std::isfinite(a) && std::isfinite(b)) ? fmt(a / b, 2) : "-"; }

struct Row {
    std::string label, hl, em, r1, hr, r2;
};

void print_table(const std::vector<Row>& rows, bool have_round, bool have_em) {
    std::vector<std::string> head{"", "hairline disc open"};
    if (have_em) head.insert(head.end(), {"embree round bezier", "disc/embree"});
    if (have_round) {
        head.push_back("hairline round");
        if (have_em) head.push_back("round/embree");
    }
    auto line = [&](const std::vector<std::string>& cells) {
        std::string s = "|";
        for (const auto& c : cells) s += " " + c + " |";
        std::puts(s.c_str());
    };
    line(head);
    std::vector<std::string> sep{"---"};
    for (std::size_t i = 1; i < head.size(); ++i) sep.push_back("---:");
    line(sep);
    for (const Row& r : rows) {
        std::vector<std::string> cells{r.label, r.hl};
        if (have_em) cells.insert(cells.end(), {r.em, r.r1});
        if (have_round) {
            cells.push_back(r.hr);
            if (have_em) cells.push_back(r.r2);
        }
        line(cells);
    }
}

std::string json_str(const std::string& s) {
    std::string o = "\"";
    for (char ch : s) {
        if (ch == '"' || ch == '\\') o += '\\';
        o += ch;
    }
    return o + "\"";
}

std::string json_vec(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + (std::isfinite(v[i]) ? fmt(v[i], 6) : std::string("null"));
    return s + "]";
}

std::string json_strs(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_str(v[i]);
    return s + "]";
}

// --------------------------------------------------------------------------------------------

std::vector<int> parse_threads(const std::string& s) {
    std::vector<int> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const int t = std::atoi(item.c_str());
        if (t < 1 || t > 256) throw UsageError("--threads: bad thread count '" + item + "'");
        out.push_back(t);
    }
    if (out.empty()) throw UsageError("--threads: empty list");
    return out;
}

const char* kUsage =
    "usage: hairline_bench_scene --segments S.npy --strands I.npy --rays LABEL=R.npy [--rays ...]\n"
    "       [--name NAME] [--threads 1,2] [--min-time S] [--max-passes N] [--no-round] [--no-embree]\n"
    "       [--embree-robust] [--embree-quality low|medium|high] [--max-classify N] [--spot-checks N]\n"
    "       [--all-rays N] [--max-classify-round N] [--json OUT.json] [--dump N]\n"
    "   or: hairline_bench_scene --segments S.npy --strands I.npy --rays LABEL=R.npy\n"
    "       --hits-out H.npy [--threads N]   (hairline disc/open first hits only: (M, 2) t, segment)\n"
    "   or: hairline_bench_scene --features\n";

int run(int argc, char** argv) {
    Options opt;
    Input in;
    std::string seg_path, strand_path;
    std::vector<std::pair<std::string, std::string>> ray_paths;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(a + " needs a value");
            return argv[++i];
        };
        if (a == "--features") {
#if HAIRLINE_BENCH_EMBREE
            std::printf("embree %d.%d.%d\n", RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
#else
            std::printf("embree none\n");
#endif
            std::printf("flags %s\n", HAIRLINE_BENCH_FLAGS);
            return 0;
        } else if (a == "--segments") seg_path = next();
        else if (a == "--strands") strand_path = next();
        else if (a == "--rays") {
            const std::string v = next();
            const auto eq = v.find('=');
            if (eq == std::string::npos || eq == 0) throw UsageError("--rays wants LABEL=PATH, got '" + v + "'");
            ray_paths.emplace_back(v.substr(0, eq), v.substr(eq + 1));
        } else if (a == "--name") in.name = next();
        else if (a == "--threads") opt.threads = parse_threads(next());
        else if (a == "--min-time") opt.min_time = std::atof(next().c_str());
        else if (a == "--max-passes") opt.max_passes = std::max(1, std::atoi(next().c_str()));
        else if (a == "--max-classify") opt.max_classify = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--spot-checks") opt.spot_checks = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--all-rays") opt.all_rays = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--max-classify-round") opt.max_classify_round = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--dump") opt.dump = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--no-round") opt.round = false;
        else if (a == "--no-embree") opt.embree = false;
        else if (a == "--embree-robust") opt.embree_robust = true;
        else if (a == "--embree-quality") {
            opt.embree_quality = next();
            if (opt.embree_quality != "low" && opt.embree_quality != "medium" && opt.embree_quality != "high")
                throw UsageError("--embree-quality: low, medium or high");
        } else if (a == "--json") opt.json = next();
        else if (a == "--hits-out") opt.hits_out = next();
        else if (a == "-h" || a == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        } else throw UsageError("unknown argument '" + a + "'");
    }
    if (seg_path.empty() || strand_path.empty() || ray_paths.empty()) throw UsageError("need --segments, --strands and --rays");
    in.segments = load_segments(seg_path);
    in.strand_of = load_strands(strand_path, in.segments.size());
    for (auto& [label, path] : ray_paths) in.sets.push_back(RaySet{label, load_rays(path)});
    if (in.segments.empty()) throw UsageError(seg_path + ": no segments");

    if (!opt.hits_out.empty()) {
        // The Python side derives shadow rays from these (exact) primary hit points.
        if (in.sets.size() != 1) throw UsageError("--hits-out takes exactly one --rays set");
        hairline::Scene sc(in.segments, in.strand_of, Solid::disc, Caps::open, opt.threads.back());
        const auto& rays = in.sets[0].rays;
        std::vector<hairline::SceneHit> h(rays.size());
        sc.first_hits(rays.data(), rays.size(), h.data(), opt.threads.back());
        std::vector<double> out(rays.size() * 2);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            out[2 * i] = std::isfinite(h[i].t) ? h[i].t : kInfinity;
            out[2 * i + 1] = std::isfinite(h[i].t) ? h[i].segment : -1;
        }
        write_npy_f8(opt.hits_out, out, rays.size(), 2);
        return 0;
    }

#if HAIRLINE_BENCH_EMBREE
    const bool have_em = opt.embree;
#else
    const bool have_em = false;
    if (opt.embree)
        std::printf("NOTE: this build has no Embree 3 (install libembree-dev and rebuild): hairline's own numbers only.\n\n");
#endif
    const bool have_round = opt.round;
    std::size_t n_strands = 0;
    {
        std::vector<std::int32_t> s = in.strand_of;
        std::sort(s.begin(), s.end());
        n_strands = static_cast<std::size_t>(std::unique(s.begin(), s.end()) - s.begin());
    }

    HairlineEngine hd{Solid::disc, {}, {}, 0, {}, {}, {}};
    HairlineEngine hr{Solid::round, {}, {}, 0, {}, {}, {}};
    hd.build(in, opt);
    if (have_round) hr.build(in, opt);
#if HAIRLINE_BENCH_EMBREE
    EmbreeEngine em;
    if (have_em) em.build(in, opt);
#endif
    const double nseg = static_cast<double>(in.segments.size());
    std::vector<Row> rows;
    auto thr = [](int t) { return t == 1 ? std::string("1 thread") : std::to_string(t) + " threads"; };
    std::vector<double> em_build;
    double em_bps = kInfinity;
#if HAIRLINE_BENCH_EMBREE
    if (have_em) em_build = em.build_ms, em_bps = em.bytes / nseg;
#endif
    for (std::size_t ti = 0; ti < opt.threads.size(); ++ti) {
        const double e = have_em ? em_build[ti] : kInfinity;
        const double r = have_round ? hr.build_ms[ti] : kInfinity;
        rows.push_back({"build ms, " + thr(opt.threads[ti]), fmt(hd.build_ms[ti], 1), fmt(e, 1), ratio(hd.build_ms[ti], e),
                        fmt(r, 1), ratio(r, e)});
    }
    const double hd_bps = hd.bytes / nseg, hr_bps = have_round ? hr.bytes / nseg : kInfinity;
    rows.push_back({"bytes per segment", fmt(hd_bps, 1), fmt(em_bps, 1), ratio(hd_bps, em_bps), fmt(hr_bps, 1),
                    ratio(hr_bps, em_bps)});

    std::string json = "{\"scene\": " + json_str(in.name) + ", \"segments\": " + std::to_string(in.segments.size()) +
                       ", \"strands\": " + std::to_string(n_strands) + ", \"threads\": [";
    for (std::size_t i = 0; i < opt.threads.size(); ++i) json += (i ? ", " : "") + std::to_string(opt.threads[i]);
    json += "], \"embree\": " + std::string(have_em ? "true" : "false");
    json += ", \"build_ms\": {\"hairline_disc\": " + json_vec(hd.build_ms) +
            ", \"hairline_round\": " + json_vec(have_round ? hr.build_ms : std::vector<double>{}) +
            ", \"embree\": " + json_vec(em_build) + "}";
    json += ", \"bytes_per_segment\": {\"hairline_disc\": " + fmt(hd_bps, 3) +
            ", \"hairline_round\": " + (have_round ? fmt(hr_bps, 3) : "null") +
            ", \"embree\": " + (have_em ? fmt(em_bps, 3) : "null") + "}, \"ray_sets\": [";

    std::vector<std::string> notes;
    // Float slack: 8 float ulps at the largest coordinate of the scene and the ray origins.
    double mag = 0;
    for (const Segment& sg : in.segments)
        for (const Vec3& p : sg.p) mag = std::max({mag, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    for (const RaySet& rs : in.sets)
        for (const Ray& r : rs.rays) mag = std::max({mag, std::abs(r.o.x), std::abs(r.o.y), std::abs(r.o.z)});
    const double float_slack = 8 * std::ldexp(1.0, std::ilogb(std::max(mag, 1e-30)) - 23);
    Judge judge(in.segments, in.strand_of, float_slack);
    for (std::size_t si = 0; si < in.sets.size(); ++si) {
        const RaySet& rs = in.sets[si];
        const double n = static_cast<double>(rs.rays.size());
        // All crossings cost several first hits: they trace an evenly spread subset of whole
        // 64-ray blocks (tiles stay coherent) when the set is larger than --all-rays.
        RaySet sub{rs.label, {}};
        {
            const std::size_t blocks = (rs.rays.size() + 63) / 64;
            const std::size_t want = std::max<std::size_t>(1, (opt.all_rays + 63) / 64);
            const double step = blocks > want ? double(blocks) / double(want) : 1.0;
            for (double b = 0; static_cast<std::size_t>(b) < blocks; b += step)
                for (std::size_t i = static_cast<std::size_t>(b) * 64, e = std::min(rs.rays.size(), i + 64); i < e; ++i)
                    sub.rays.push_back(rs.rays[i]);
        }
        QueryTimes td, tr, te;
        Answers ad, ar, ae;
        hd.time(rs, sub, opt, td, ad);
        if (have_round) hr.time(rs, sub, opt, tr, ar);
#if HAIRLINE_BENCH_EMBREE
        if (have_em) em.time(rs, sub, opt, te, ae);
#endif
        const std::string L = rs.label + ": ";
        auto timing_rows = [&](const char* what, const std::vector<double>& a, const std::vector<double>& e,
                               const std::vector<double>& r, double nr) {
            auto mrays = [&](const std::vector<double>& t, std::size_t i) { return i < t.size() ? nr / t[i] / 1e6 : kInfinity; };
            for (std::size_t ti = 0; ti < opt.threads.size(); ++ti) {
                const double x = mrays(a, ti), y = mrays(e, ti), z = mrays(r, ti);
                rows.push_back({L + what + " Mrays/s, " + thr(opt.threads[ti]), fmt(x, 3), fmt(y, 3), ratio(x, y), fmt(z, 3),
                                ratio(z, y)});
            }
        };
        timing_rows("first hit", td.first, te.first, tr.first, n);
        timing_rows("any hit", td.any, te.any, tr.any, n);
        timing_rows("all crossings", td.all, te.all, tr.all, static_cast<double>(sub.rays.size()));
        auto count_hits = [](const Answers& a) {
            std::size_t k = 0;
            for (const auto& f : a.first) k += std::isfinite(f.t);
            return k;
        };
        const std::string hits_e = have_em ? std::to_string(count_hits(ae)) : "-";
        const std::string hits_r = have_round ? std::to_string(count_hits(ar)) : "-";
        rows.push_back({L + "rays hit", std::to_string(count_hits(ad)), hits_e, "",
                        hits_r, ""});
        rows.push_back({L + "all crossings: rays traced", std::to_string(sub.rays.size()), "", "", "", ""});
        rows.push_back({L + "crossings found", std::to_string(ad.total_crossings),
                        have_em ? std::to_string(ae.total_crossings) : "-", "",
                        have_round ? std::to_string(ar.total_crossings) : "-", ""});
        Comparison cd, cr;
        if (have_em) {
            cd = compare(ad, ae, Solid::disc, judge, rs, opt);
            if (have_round) cr = compare(ar, ae, Solid::round, judge, rs, opt);
            rows.push_back({L + "first hit: hit/miss disagreements", cd.first_hit_miss.cell(), "", "",
                            have_round ? cr.first_hit_miss.cell() : "-", ""});
            rows.push_back({L + "first hit: t disagreements (> 1e-4 r)", cd.first_t.cell(), "", "",
                            have_round ? cr.first_t.cell() : "-", ""});
            rows.push_back({L + "any hit: disagreements", cd.any.cell(), "", "", have_round ? cr.any.cell() : "-", ""});
            rows.push_back({L + "agreeing rays spot-checked", cd.spot.cell(), "", "", have_round ? cr.spot.cell() : "-", ""});
            rows.push_back({L + "first hit t gap to embree / r: median, p99, max",
                            fmt(cd.t_err_median, 6) + ", " + fmt(cd.t_err_p99, 4) + ", " + fmt(cd.t_err_max, 3), "", "",
                            have_round ? fmt(cr.t_err_median, 6) + ", " + fmt(cr.t_err_p99, 4) + ", " + fmt(cr.t_err_max, 3) : "-",
                            ""});
            {
                char b[200];
                std::snprintf(b, sizeof b, "hl max %.1e; em median %.1e, max %.1e (%zu hits, %zu at segment ends skipped)",
                              cd.resid_hl_max, cd.resid_em_median, cd.resid_em_max, cd.resid_n, cd.resid_ends);
                rows.push_back({L + "hit points off the disc surface / r(u)", b, "", "", "", ""});
            }
            rows.push_back({L + "rays with different crossing counts", std::to_string(cd.crossing_count_diff), "", "",
                            have_round ? std::to_string(cr.crossing_count_diff) : "-", ""});
#if HAIRLINE_BENCH_EMBREE
            std::string modes = rs.label + ": embree calls timed fastest:";
            for (std::size_t ti = 0; ti < opt.threads.size(); ++ti)
                modes += " " + thr(opt.threads[ti]) + ": " + te.first_mode[ti] + ", " + te.any_mode[ti] + ", " + te.all_mode[ti] + ";";
            if (em.packet_vs_single_diff)
                modes += " (rtcIntersect" + std::to_string(em.packet) + " and rtcIntersect1 differ on " +
                         std::to_string(em.packet_vs_single_diff) + " rays)";
            notes.push_back(modes);
#endif
        }
        auto cmp_json = [&](const Comparison& c) {
            return "{\"first_hit_miss\": " + c.first_hit_miss.json() + ", \"first_t\": " + c.first_t.json() +
                   ", \"any\": " + c.any.json() + ", \"spot_check\": " + c.spot.json() +
                   ", \"crossing_count_diff\": " + std::to_string(c.crossing_count_diff) +
                   ", \"surface_residual\": {\"hits\": " + std::to_string(c.resid_n) + ", \"hairline_max\": " +
                   fmt(c.resid_hl_max, 17) + ", \"embree_median\": " + fmt(c.resid_em_median, 17) +
                   ", \"embree_max\": " + fmt(c.resid_em_max, 17) + "}" +
                   ", \"t_err_over_r\": [" + fmt(c.t_err_median, 9) + ", " + fmt(c.t_err_p99, 9) + ", " + fmt(c.t_err_max, 9) +
                   "]}";
        };
        auto eng_json = [&](const QueryTimes& t, const Answers& a) {
            return "{\"first_s\": " + json_vec(t.first) + ", \"any_s\": " + json_vec(t.any) + ", \"all_s\": " + json_vec(t.all) +
                   ", \"first_mode\": " + json_strs(t.first_mode) + ", \"any_mode\": " + json_strs(t.any_mode) +
                   ", \"all_mode\": " + json_strs(t.all_mode) + ", \"hits\": " + std::to_string(count_hits(a)) +
                   ", \"crossings\": " + std::to_string(a.total_crossings) + "}";
        };
        json += std::string(si ? ", " : "") + "{\"label\": " + json_str(rs.label) + ", \"rays\": " +
                std::to_string(rs.rays.size()) + ", \"hairline_disc\": " + eng_json(td, ad);
        if (have_round) json += ", \"hairline_round\": " + eng_json(tr, ar);
        if (have_em) {
            json += ", \"embree\": " + eng_json(te, ae) + ", \"disc_vs_embree\": " + cmp_json(cd);
            if (have_round) json += ", \"round_vs_embree\": " + cmp_json(cr);
        }
        json += "}";
    }
    json += "]}\n";

    std::string title = "### " + in.name + ": " + std::to_string(in.segments.size()) + " segments, " +
                        std::to_string(n_strands) + " strands";
    for (const auto& rs : in.sets) title += "; " + rs.label + " " + std::to_string(rs.rays.size()) + " rays";
#if HAIRLINE_BENCH_EMBREE
    if (have_em) title += "; Embree " + em.version;
#endif
    std::puts(title.c_str());
    std::puts("");
    print_table(rows, have_round, have_em);
    std::puts("");
    for (const auto& s : notes) std::puts(s.c_str());
    std::fflush(stdout);
    if (!opt.json.empty()) {
        std::ofstream f(opt.json);
        f << json;
        if (!f) throw UsageError(opt.json + ": write failed");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "hairline_bench_scene: %s\n%s", e.what(), kUsage);
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hairline_bench_scene: %s\n", e.what());
        return 3;
    }
}
