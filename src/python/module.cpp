// hairline._core: numpy bindings of the segment-level intersectors and of scenes.
//
// Every batch is validated row by row before any solver runs (the solvers themselves do not
// check), and the loops run without the GIL. The Python package (python/hairline/__init__.py)
// converts and shape-checks arguments before they reach this module.
//
// Layouts: curves (N, 4, 4): control point k of segment i is curves[i, k] = (x, y, z, r), r a
// RADIUS. rays (N, 8): (ox, oy, oz, tmin, dx, dy, dz, tmax); t is in units of |d|.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hairline/basis.hpp"
#include "hairline/disc.hpp"
#include "hairline/round.hpp"
#include "hairline/sampling.hpp"
#include "hairline/scene.hpp"
#include "hairline/segment.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace {

using hairline::Caps;
using hairline::Hit;
using hairline::InputError;
using hairline::Ray;
using hairline::Segment;
using hairline::Vec3;

using CurvesIn = nb::ndarray<const double, nb::shape<-1, 4, 4>, nb::c_contig, nb::device::cpu>;
using RaysIn = nb::ndarray<const double, nb::shape<-1, 8>, nb::c_contig, nb::device::cpu>;
using Points3In = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using VecIn = nb::ndarray<const double, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
using OffsetsIn = nb::ndarray<const std::int64_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
using Rows4In = nb::ndarray<const double, nb::shape<-1, 4>, nb::c_contig, nb::device::cpu>;
using StrandIdsIn = nb::ndarray<const std::int32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Segment segment_at(const double* c, std::size_t i) {
    const double* q = c + 16 * i;
    Segment s;
    for (int k = 0; k < 4; ++k) {
        s.p[k] = {q[4 * k], q[4 * k + 1], q[4 * k + 2]};
        s.r[k] = q[4 * k + 3];
    }
    return s;
}

Ray ray_at(const double* r, std::size_t i) {
    const double* q = r + 8 * i;
    return Ray{{q[0], q[1], q[2]}, {q[4], q[5], q[6]}, q[3], q[7]};
}

// A numpy array that owns a heap buffer.
template <class T>
class Buffer {
public:
    explicit Buffer(std::size_t n) : data_(new T[n > 0 ? n : 1]()) {}
    T* get() { return data_.get(); }
    T& operator[](std::size_t i) { return data_[i]; }
    nb::ndarray<nb::numpy, T> release(std::initializer_list<std::size_t> shape) {
        T* raw = data_.release();
        nb::capsule owner(raw, [](void* p) noexcept { delete[] static_cast<T*>(p); });
        return nb::ndarray<nb::numpy, T>(raw, shape, owner);
    }

private:
    std::unique_ptr<T[]> data_;
};

// Validation with the GIL released; the message is built afterwards.
struct BadRow {
    const char* what = nullptr;  // "curves" or "rays"
    std::size_t row = 0;
    InputError error = InputError::none;
};

std::optional<BadRow> find_bad_row(const double* curves, const double* rays, std::size_t n) {
    for (std::size_t i = 0; curves && i < n; ++i)
        if (const InputError e = hairline::check_segment(segment_at(curves, i)); e != InputError::none)
            return BadRow{"curves", i, e};
    for (std::size_t i = 0; rays && i < n; ++i)
        if (const InputError e = hairline::check_ray(ray_at(rays, i)); e != InputError::none)
            return BadRow{"rays", i, e};
    return std::nullopt;
}

void validate(const double* curves, const double* rays, std::size_t n) {
    std::optional<BadRow> bad;
    {
        nb::gil_scoped_release release;
        bad = find_bad_row(curves, rays, n);
    }
    if (bad)
        throw nb::value_error(
            (std::string(bad->what) + "[" + std::to_string(bad->row) + "]: " + hairline::describe(bad->error)).c_str());
}

void check_same_count(const CurvesIn& curves, const RaysIn& rays) {
    if (curves.shape(0) != rays.shape(0))
        throw nb::value_error(("curves has " + std::to_string(curves.shape(0)) + " rows but rays has " +
                               std::to_string(rays.shape(0)) + "; ray i is intersected with segment i")
                                  .c_str());
}

enum class Solid { round, disc, sampling };
enum class Query { first, any, all };

Solid parse_solid(const std::string& s, bool allow_sampling) {
    if (s == "round") return Solid::round;
    if (s == "disc") return Solid::disc;
    if (allow_sampling && s == "sampling") return Solid::sampling;
    throw nb::value_error(("solid must be 'round' or 'disc'" + std::string(allow_sampling ? " or 'sampling'" : "") +
                           ", got '" + s + "'")
                              .c_str());
}

Caps parse_caps(const std::string& s, Solid solid) {
    Caps c;
    if (s == "closed") c = Caps::closed;
    else if (s == "open") c = Caps::open;
    else if (s == "start") c = Caps::start;
    else if (s == "end") c = Caps::end;
    else throw nb::value_error(("caps must be 'closed', 'open', 'start' or 'end', got '" + s + "'").c_str());
    // Round solids are always closed by their end balls; silently ignoring an open cap would
    // answer a different question than the one asked.
    if (solid == Solid::round && c != Caps::closed)
        throw nb::value_error(("caps='" + s + "' applies to the disc solid only; the round solid is closed by its end balls")
                                  .c_str());
    return c;
}

Query parse_query(const std::string& s) {
    if (s == "first") return Query::first;
    if (s == "any") return Query::any;
    if (s == "all") return Query::all;
    throw nb::value_error(("query must be 'first', 'any' or 'all', got '" + s + "'").c_str());
}

hairline::sampling::Params make_params(int n, int n1, int levels, double eps) {
    using hairline::sampling::knobs::kMaxLevels;
    using hairline::sampling::knobs::kMaxSamples;
    auto fail = [](const std::string& m) { throw nb::value_error(m.c_str()); };
    if (n < 1 || n > kMaxSamples) fail("n must be in [1, " + std::to_string(kMaxSamples) + "], got " + std::to_string(n));
    if (n1 < 2 || n1 > kMaxSamples)
        fail("n1 must be in [2, " + std::to_string(kMaxSamples) + "], got " + std::to_string(n1));
    if (levels < 0 || levels > kMaxLevels)
        fail("levels must be in [0, " + std::to_string(kMaxLevels) + "], got " + std::to_string(levels));
    if (!(eps >= 0.0) || !std::isfinite(eps)) fail("eps must be finite and >= 0, got " + std::to_string(eps));
    return {n, n1, levels, eps};
}

std::optional<Hit> first_of(Solid solid, Caps caps, const hairline::sampling::Params& prm, const Segment& s,
                            const Ray& r) {
    switch (solid) {
        case Solid::round: return hairline::round::first_hit(s, r);
        case Solid::disc: return hairline::disc::first_hit(s, r, caps);
        case Solid::sampling: return hairline::sampling::first_hit(s, r, prm);
    }
    return std::nullopt;
}

hairline::Crossings all_of(Solid solid, Caps caps, const hairline::sampling::Params& prm, const Segment& s,
                           const Ray& r) {
    switch (solid) {
        case Solid::round: return hairline::round::all_crossings(s, r);
        case Solid::disc: return hairline::disc::all_crossings(s, r, caps);
        case Solid::sampling: return hairline::sampling::all_crossings(s, r, prm);
    }
    return {};
}

bool any_of(Solid solid, Caps caps, const hairline::sampling::Params& prm, const Segment& s, const Ray& r) {
    switch (solid) {
        case Solid::round: return hairline::round::any_hit(s, r);
        case Solid::disc: return hairline::disc::any_hit(s, r, caps);
        // The slides' method has no separate test: a hit is whatever its search finds.
        case Solid::sampling: return hairline::sampling::first_hit(s, r, prm).has_value();
    }
    return false;
}

// Per-hit output columns, filled for N rows (first) or for a flat list (all).
struct HitColumns {
    Buffer<double> t, u, v, normal;
    Buffer<bool> entering;
    explicit HitColumns(std::size_t n) : t(n), u(n), v(n), normal(3 * n), entering(n) {}
    void set(std::size_t i, const Hit& h) {
        t[i] = h.t;
        u[i] = h.u;
        v[i] = h.v;
        normal[3 * i] = h.normal.x;
        normal[3 * i + 1] = h.normal.y;
        normal[3 * i + 2] = h.normal.z;
        entering[i] = h.entering;
    }
    void set_miss(std::size_t i) {
        t[i] = hairline::kInfinity;
        u[i] = v[i] = kNaN;
        normal[3 * i] = normal[3 * i + 1] = normal[3 * i + 2] = kNaN;
        entering[i] = false;
    }
    nb::tuple release(std::size_t n) {
        return nb::make_tuple(t.release({n}), u.release({n}), v.release({n}), normal.release({n, 3}),
                              entering.release({n}));
    }
};

nb::object run_pairs(const CurvesIn& curves, const RaysIn& rays, Solid solid, Caps caps, Query query,
                     const hairline::sampling::Params& prm) {
    check_same_count(curves, rays);
    const std::size_t n = curves.shape(0);
    const double* c = curves.data();
    const double* r = rays.data();
    validate(c, r, n);

    if (query == Query::any) {
        Buffer<bool> out(n);
        {
            nb::gil_scoped_release release;
            for (std::size_t i = 0; i < n; ++i) out[i] = any_of(solid, caps, prm, segment_at(c, i), ray_at(r, i));
        }
        return nb::cast(out.release({n}));
    }
    if (query == Query::first) {
        HitColumns cols(n);
        {
            nb::gil_scoped_release release;
            for (std::size_t i = 0; i < n; ++i) {
                const std::optional<Hit> h = first_of(solid, caps, prm, segment_at(c, i), ray_at(r, i));
                if (h) cols.set(i, *h);
                else cols.set_miss(i);
            }
        }
        return cols.release(n);
    }
    // all: the total is only known afterwards, so collect first and copy once.
    Buffer<std::int64_t> offsets(n + 1);
    std::vector<Hit> hits;
    {
        nb::gil_scoped_release release;
        offsets[0] = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const hairline::Crossings cr = all_of(solid, caps, prm, segment_at(c, i), ray_at(r, i));
            hits.insert(hits.end(), cr.begin(), cr.end());
            offsets[i + 1] = static_cast<std::int64_t>(hits.size());
        }
    }
    const std::size_t m = hits.size();
    HitColumns cols(m);
    for (std::size_t k = 0; k < m; ++k) cols.set(k, hits[k]);
    nb::tuple flat = cols.release(m);
    return nb::make_tuple(offsets.release({n + 1}), flat[0], flat[1], flat[2], flat[3], flat[4]);
}

nb::object intersect_pairs(const CurvesIn& curves, const RaysIn& rays, const std::string& solid_name,
                           const std::string& caps_name, const std::string& query_name) {
    const Solid solid = parse_solid(solid_name, false);
    const Caps caps = parse_caps(caps_name, solid);
    const Query query = parse_query(query_name);
    return run_pairs(curves, rays, solid, caps, query, {});
}

nb::object sampling_pairs(const CurvesIn& curves, const RaysIn& rays, int n, int n1, int levels, double eps,
                          const std::string& query_name) {
    const hairline::sampling::Params prm = make_params(n, n1, levels, eps);
    const Query query = parse_query(query_name);
    return run_pairs(curves, rays, Solid::sampling, Caps::closed, query, prm);
}

double time_pairs(const CurvesIn& curves, const RaysIn& rays, const std::string& solid_name,
                  const std::string& caps_name, const std::string& query_name, int repeats, int n, int n1, int levels,
                  double eps) {
    const Solid solid = parse_solid(solid_name, true);
    const Caps caps = parse_caps(caps_name, solid);
    const Query query = parse_query(query_name);
    const hairline::sampling::Params prm = solid == Solid::sampling ? make_params(n, n1, levels, eps)
                                                                     : hairline::sampling::Params{};
    if (repeats < 1) throw nb::value_error(("repeats must be >= 1, got " + std::to_string(repeats)).c_str());
    check_same_count(curves, rays);
    const std::size_t count = curves.shape(0);
    if (count == 0) throw nb::value_error("time_pairs needs at least one pair");
    const double* c = curves.data();
    const double* r = rays.data();
    validate(c, r, count);

    // The inputs are unpacked up front so that only the queries are timed.
    std::vector<Segment> segs(count);
    std::vector<Ray> rs(count);
    for (std::size_t i = 0; i < count; ++i) {
        segs[i] = segment_at(c, i);
        rs[i] = ray_at(r, i);
    }
    // Every result feeds this, so the compiler cannot drop the work.
    volatile double sink = 0.0;
    double best = std::numeric_limits<double>::infinity();
    {
        nb::gil_scoped_release release;
        for (int rep = 0; rep < repeats; ++rep) {
            double acc = 0.0;
            const auto t0 = std::chrono::steady_clock::now();
            for (std::size_t i = 0; i < count; ++i) {
                switch (query) {
                    case Query::first: {
                        const std::optional<Hit> h = first_of(solid, caps, prm, segs[i], rs[i]);
                        acc += h ? h->t : 1.0;
                        break;
                    }
                    case Query::any: acc += any_of(solid, caps, prm, segs[i], rs[i]) ? 1.0 : 0.0; break;
                    case Query::all: {
                        const hairline::Crossings cr = all_of(solid, caps, prm, segs[i], rs[i]);
                        acc += cr.size() > 0 ? cr[0].t + cr.size() : 0.0;
                        break;
                    }
                }
            }
            const auto t1 = std::chrono::steady_clock::now();
            sink = sink + acc;
            best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count());
        }
    }
    (void)sink;
    return best / static_cast<double>(count);
}

nb::tuple strands_to_segments(const Points3In& points, const VecIn& radii, const OffsetsIn& offsets,
                              const std::string& basis_name) {
    const std::optional<hairline::Basis> basis = hairline::parse_basis(basis_name);
    if (!basis)
        throw nb::value_error(
            ("unknown basis '" + basis_name + "'; expected one of bezier, bspline, catmull_rom, linear").c_str());
    const std::size_t np = points.shape(0);
    if (radii.shape(0) != np)
        throw nb::value_error(("radii has " + std::to_string(radii.shape(0)) + " entries but points has " +
                               std::to_string(np) + " rows")
                                  .c_str());
    const std::size_t no = offsets.shape(0);
    if (no < 1) throw nb::value_error("offsets must have at least one entry (offsets[0] = 0)");
    const std::int64_t* off = offsets.data();
    const double* pts = points.data();
    const double* rad = radii.data();
    const std::size_t ns = no - 1;

    // Structure first: every later index is then in bounds.
    if (off[0] != 0) throw nb::value_error(("offsets[0] must be 0, got " + std::to_string(off[0])).c_str());
    for (std::size_t s = 0; s < ns; ++s)
        if (off[s + 1] < off[s])
            throw nb::value_error(("offsets must be non-decreasing: offsets[" + std::to_string(s + 1) + "] = " +
                                   std::to_string(off[s + 1]) + " < offsets[" + std::to_string(s) +
                                   "] = " + std::to_string(off[s]))
                                      .c_str());
    if (off[ns] != static_cast<std::int64_t>(np))
        throw nb::value_error(("offsets[-1] must equal the number of points " + std::to_string(np) + ", got " +
                               std::to_string(off[ns]))
                                  .c_str());

    std::size_t total = 0;
    for (std::size_t s = 0; s < ns; ++s) {
        const std::int64_t nv = off[s + 1] - off[s];
        const int cnt = nv > (1 << 30) ? 0 : hairline::segment_count(*basis, static_cast<int>(nv));
        if (cnt == 0) {
            const std::string need = *basis == hairline::Basis::bezier ? "3k+1 vertices (k >= 1)"
                                     : *basis == hairline::Basis::bspline ? "at least 4 vertices"
                                                                          : "at least 2 vertices";
            throw nb::value_error(
                ("strand " + std::to_string(s) + ": a " + basis_name + " strand needs " + need + ", got " + std::to_string(nv))
                    .c_str());
        }
        total += static_cast<std::size_t>(cnt);
    }

    Buffer<double> seg_out(16 * total);
    Buffer<std::int64_t> strand_of(total), index_in(total);
    std::string error;
    {
        nb::gil_scoped_release release;
        std::vector<Vec3> v;
        std::size_t m = 0;
        for (std::size_t s = 0; s < ns && error.empty(); ++s) {
            const std::size_t a = static_cast<std::size_t>(off[s]), b = static_cast<std::size_t>(off[s + 1]);
            v.resize(b - a);
            for (std::size_t j = a; j < b; ++j) {
                v[j - a] = {pts[3 * j], pts[3 * j + 1], pts[3 * j + 2]};
                if (!hairline::isfinite(v[j - a]) || !std::isfinite(rad[j])) {
                    error = "strand " + std::to_string(s) + ", vertex " + std::to_string(j - a) + " (points[" +
                            std::to_string(j) + "]): " + (std::isfinite(rad[j]) ? "the point" : "the radius") +
                            " is NaN or infinite";
                    break;
                }
            }
            if (!error.empty()) break;
            const int nv = static_cast<int>(b - a);
            const int cnt = hairline::segment_count(*basis, nv);
            for (int k = 0; k < cnt; ++k, ++m) {
                const Segment seg = hairline::strand_segment(*basis, v.data(), rad + a, nv, k);
                if (const InputError e = hairline::check_segment(seg); e != InputError::none) {
                    error = "strand " + std::to_string(s) + ", segment " + std::to_string(k) + ": " +
                            hairline::describe(e);
                    break;
                }
                double* q = seg_out.get() + 16 * m;
                for (int i = 0; i < 4; ++i) {
                    q[4 * i] = seg.p[i].x;
                    q[4 * i + 1] = seg.p[i].y;
                    q[4 * i + 2] = seg.p[i].z;
                    q[4 * i + 3] = seg.r[i];
                }
                strand_of[m] = static_cast<std::int64_t>(s);
                index_in[m] = k;
            }
        }
    }
    if (!error.empty()) throw nb::value_error(error.c_str());
    return nb::make_tuple(seg_out.release({total, 4, 4}), strand_of.release({total}), index_in.release({total}));
}

nb::ndarray<nb::numpy, double> slides_width_to_radii(const Rows4In& w) {
    const std::size_t n = w.shape(0);
    Buffer<double> out(4 * n);
    const double* in = w.data();
    for (std::size_t i = 0; i < n; ++i) {
        const std::array<double, 4> r = hairline::slides_width_to_radii({in[4 * i], in[4 * i + 1], in[4 * i + 2], in[4 * i + 3]});
        for (int k = 0; k < 4; ++k) out[4 * i + k] = r[k];
    }
    return out.release({n, 4});
}

void check_segments(const CurvesIn& curves) { validate(curves.data(), nullptr, curves.shape(0)); }
void check_rays(const RaysIn& rays) { validate(nullptr, rays.data(), rays.shape(0)); }

// --------------------------------------------------------------------------------------------
// Scenes
// --------------------------------------------------------------------------------------------

hairline::Solid parse_scene_solid(const std::string& s) {
    if (s == "round") return hairline::Solid::round;
    if (s == "disc") return hairline::Solid::disc;
    throw nb::value_error(("solid must be 'round' or 'disc', got '" + s + "'").c_str());
}

int check_threads(int threads) {
    if (threads < 0) throw nb::value_error(("threads must be >= 0 (0 = all cores), got " + std::to_string(threads)).c_str());
    return threads;
}

std::vector<Ray> rays_of(const RaysIn& rays) {
    const std::size_t n = rays.shape(0);
    validate(nullptr, rays.data(), n);
    std::vector<Ray> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = ray_at(rays.data(), i);
    return out;
}

// Scene hit columns: HitColumns plus segment and strand.
struct SceneColumns {
    HitColumns hits;
    Buffer<std::int32_t> segment, strand;
    explicit SceneColumns(std::size_t n) : hits(n), segment(n), strand(n) {}
    void set(std::size_t i, const hairline::SceneHit& h) {
        hits.t[i] = h.t;
        hits.u[i] = h.u;
        hits.v[i] = h.v;
        hits.normal[3 * i] = h.normal.x;
        hits.normal[3 * i + 1] = h.normal.y;
        hits.normal[3 * i + 2] = h.normal.z;
        hits.entering[i] = h.entering;
        segment[i] = h.segment;
        strand[i] = h.strand;
    }
    // (t, segment, strand, u, v, normal, entering)
    nb::tuple release(std::size_t n) {
        nb::tuple h = hits.release(n);
        return nb::make_tuple(h[0], segment.release({n}), strand.release({n}), h[1], h[2], h[3], h[4]);
    }
};

void scene_init(hairline::Scene* self, const CurvesIn& curves, const std::string& solid_name,
                const std::string& caps_name, std::optional<StrandIdsIn> strand, int threads) {
    const hairline::Solid solid = parse_scene_solid(solid_name);
    const Caps caps = parse_caps(caps_name, solid == hairline::Solid::round ? Solid::round : Solid::disc);
    check_threads(threads);
    const std::size_t n = curves.shape(0);
    if (strand && strand->shape(0) != n)
        throw nb::value_error(("strand has " + std::to_string(strand->shape(0)) + " entries but curves has " +
                               std::to_string(n) + " rows")
                                  .c_str());
    validate(curves.data(), nullptr, n);
    std::vector<Segment> segs(n);
    std::vector<std::int32_t> ids;
    for (std::size_t i = 0; i < n; ++i) segs[i] = segment_at(curves.data(), i);
    if (strand) ids.assign(strand->data(), strand->data() + n);
    std::string error;
    {
        nb::gil_scoped_release release;
        try {
            new (self) hairline::Scene(std::move(segs), std::move(ids), solid, caps, threads);
        } catch (const std::invalid_argument& e) {
            error = e.what();
        }
    }
    if (!error.empty()) {
        // "strand_of_segment[i]" is the C++ name; the Python argument is called strand.
        if (error.rfind("strand_of_segment", 0) == 0) error = "strand" + error.substr(17);
        throw nb::value_error(error.c_str());
    }
}

nb::object scene_intersect(const hairline::Scene& sc, const RaysIn& rays, int threads, bool reference) {
    check_threads(threads);
    const std::vector<Ray> rs = rays_of(rays);
    const std::size_t n = rs.size();
    SceneColumns cols(n);
    {
        nb::gil_scoped_release release;
        std::vector<hairline::SceneHit> hits(n);
        sc.first_hits(rs.data(), n, hits.data(), threads, reference);
        for (std::size_t i = 0; i < n; ++i) cols.set(i, hits[i]);
    }
    return cols.release(n);
}

nb::object scene_occluded(const hairline::Scene& sc, const RaysIn& rays, int threads, bool reference) {
    check_threads(threads);
    const std::vector<Ray> rs = rays_of(rays);
    const std::size_t n = rs.size();
    Buffer<bool> out(n);
    {
        nb::gil_scoped_release release;
        sc.any_hits(rs.data(), n, out.get(), threads, reference);
    }
    return nb::cast(out.release({n}));
}

nb::object scene_intersect_all(const hairline::Scene& sc, const RaysIn& rays, int threads, bool reference) {
    check_threads(threads);
    const std::vector<Ray> rs = rays_of(rays);
    const std::size_t n = rs.size();
    std::vector<std::vector<hairline::SceneHit>> per_ray;
    std::size_t total = 0;
    Buffer<std::int64_t> offsets(n + 1);
    {
        nb::gil_scoped_release release;
        total = sc.all_crossings(rs.data(), n, per_ray, threads, reference);
    }
    SceneColumns cols(total);
    {
        nb::gil_scoped_release release;
        std::size_t k = 0;
        offsets[0] = 0;
        for (std::size_t i = 0; i < n; ++i) {
            for (const hairline::SceneHit& h : per_ray[i]) cols.set(k++, h);
            offsets[i + 1] = static_cast<std::int64_t>(k);
        }
    }
    nb::tuple flat = cols.release(total);
    return nb::make_tuple(offsets.release({n + 1}), flat[0], flat[1], flat[2], flat[3], flat[4], flat[5], flat[6]);
}

nb::object scene_bounds(const hairline::Scene& sc) {
    const hairline::Box3f b = sc.bounds();
    Buffer<double> out(6);
    for (int k = 0; k < 3; ++k) {
        out[k] = b.empty() ? kNaN : static_cast<double>(b.lo[k]);
        out[3 + k] = b.empty() ? kNaN : static_cast<double>(b.hi[k]);
    }
    return nb::cast(out.release({2, 3}));
}

// The segments as (N, 4, 4) rows (x, y, z, r): a copy of what the scene holds.
nb::object scene_curves(const hairline::Scene& sc) {
    const std::size_t n = sc.n_segments();
    Buffer<double> out(16 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Segment seg = sc.segment(i);
        for (int k = 0; k < 4; ++k) {
            double* q = out.get() + 16 * i + 4 * k;
            q[0] = seg.p[k].x;
            q[1] = seg.p[k].y;
            q[2] = seg.p[k].z;
            q[3] = seg.r[k];
        }
    }
    return nb::cast(out.release({n, 4, 4}));
}

std::string caps_name(Caps c) {
    switch (c) {
        case Caps::open: return "open";
        case Caps::start: return "start";
        case Caps::end: return "end";
        case Caps::closed: return "closed";
    }
    return "closed";
}

// libgcc's CPU model checks the CPUID bits and, for AVX, that the OS saves the YMM registers.
bool cpu_has_avx2_fma() {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
    return false;
#endif
}

}  // namespace

// The module's name and instruction set, set per build by CMake (hairline_python_module): _core,
// portable, and _core_avx2, the same source for AVX2 + FMA.
#ifndef HAIRLINE_MODULE_NAME
#define HAIRLINE_MODULE_NAME _core
#endif
#ifndef HAIRLINE_MODULE_ISA
#define HAIRLINE_MODULE_ISA "portable"
#endif
// NB_MODULE pastes its first argument into PyInit_<name>: expanded here first.
#define HAIRLINE_NB_MODULE(name, variable) NB_MODULE(name, variable)

HAIRLINE_NB_MODULE(HAIRLINE_MODULE_NAME, m) {
    m.doc() = "Exact ray / hair-segment intersection (compiled core; use the hairline package).";
    m.attr("isa") = HAIRLINE_MODULE_ISA;
    m.def("cpu_has_avx2_fma", &cpu_has_avx2_fma,
          "Whether this CPU (and OS) runs AVX2 and FMA code: where the package may import _core_avx2.");

    m.def("intersect_pairs", &intersect_pairs, "curves"_a, "rays"_a, "solid"_a = "round", "caps"_a = "closed",
          "query"_a = "first",
          "Ray i against segment i. first -> (t, u, v, normal, entering); any -> bool (N,); "
          "all -> (offsets, t, u, v, normal, entering).");
    m.def("sampling_pairs", &sampling_pairs, "curves"_a, "rays"_a, "n"_a = 32, "n1"_a = 8, "levels"_a = 4,
          "eps"_a = 0.0, "query"_a = "first", "The slides' sampling method, ray i against segment i.");
    m.def("time_pairs", &time_pairs, "curves"_a, "rays"_a, "solid"_a = "round", "caps"_a = "closed",
          "query"_a = "first", "repeats"_a = 5, "n"_a = 32, "n1"_a = 8, "levels"_a = 4, "eps"_a = 0.0,
          "Best-of-repeats nanoseconds per query over all pairs, on one thread.");
    m.def("strands_to_segments", &strands_to_segments, "points"_a, "radii"_a, "offsets"_a, "basis"_a,
          "Strands (points, radii, offsets) in a basis -> (segments (M,4,4), strand_of_segment, segment_index_in_strand).");
    m.def("slides_width_to_radii", &slides_width_to_radii, "w"_a,
          "The slides' width coefficients (M,4) -> Bernstein radii (w0, w1/3, w2/3, w3).");
    m.def("check_segments", &check_segments, "curves"_a, "Raise ValueError naming the first invalid segment.");
    m.def("check_rays", &check_rays, "rays"_a, "Raise ValueError naming the first invalid ray.");

    nb::class_<hairline::Scene>(m, "Scene",
                                "Strands of segments in a BVH; use hairline.Scene, which converts and checks arguments.")
        .def("__init__", &scene_init, "curves"_a, "solid"_a = "round", "caps"_a = "closed", "strand"_a = nb::none(),
             "threads"_a = 0)
        .def("intersect", &scene_intersect, "rays"_a, "threads"_a = 0, "reference"_a = false,
             "First crossings -> (t, segment, strand, u, v, normal, entering).")
        .def("occluded", &scene_occluded, "rays"_a, "threads"_a = 0, "reference"_a = false, "Occlusion -> bool (M,).")
        .def("intersect_all", &scene_intersect_all, "rays"_a, "threads"_a = 0, "reference"_a = false,
             "All crossings -> (offsets, t, segment, strand, u, v, normal, entering).")
        .def_prop_ro("n_segments", &hairline::Scene::n_segments)
        .def_prop_ro("n_strands", &hairline::Scene::n_strands)
        .def_prop_ro("memory_bytes", &hairline::Scene::memory_bytes)
        .def_prop_ro("build_ms", &hairline::Scene::build_ms)
        .def_prop_ro("node_count", [](const hairline::Scene& sc) { return sc.bvh().node_count(); })
        .def_prop_ro("bounds", &scene_bounds)
        .def("curves", &scene_curves, "The segments, (N, 4, 4) rows (x, y, z, r) (a copy).")
        .def_prop_ro("solid", [](const hairline::Scene& sc) {
            return std::string(sc.solid() == hairline::Solid::round ? "round" : "disc");
        })
        .def_prop_ro("caps", [](const hairline::Scene& sc) { return caps_name(sc.caps()); });
}
