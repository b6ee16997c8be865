// The sampling method of the slides this project starts from, as they describe it: the baseline
// that every benchmark reports against, not a fallback.
//
// For samples u_i = i/N the ray point in the normal plane of p(u_i) is r(t_i), t_i solving
// (o + t d - p(u_i)) . p'(u_i) = 0. A sign change of g_i = |r(t_i) - p(u_i)|^2 - w(u_i)^2 between
// neighbours brackets a crossing of the disc solid; the bracket is re-sampled with N1 points, and
// so on for `levels` refinements ("we have to find all such couples"). The eps variant also
// re-samples around "suspicious points", 0 < g_i < eps. A ray that enters and leaves the hair
// between two samples is missed: that is the defect the exact solvers remove.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "hairline/ray_frame.hpp"
#include "hairline/segment.hpp"

namespace hairline::sampling {

struct Params {
    int n = 32;         // samples over [0, 1]
    int n1 = 8;         // sub-samples of each bracket at every refinement
    int levels = 4;     // refinement levels after the first pass
    double eps = 0.0;   // suspicious-point threshold on g (squared length units); 0 disables
};

namespace knobs {
// Parameters are clamped to these so that a bad argument cannot make the search unbounded:
// the work is at most n * n1^levels samples per suspicious chain.
inline constexpr int kMaxSamples = 1 << 16;
inline constexpr int kMaxLevels = 12;
}  // namespace knobs

namespace detail {

struct Sample {
    double u, t, g;
    bool valid;  // false where the ray is parallel to the normal plane (no t_i)
};

inline Sample sample(const Segment& seg, const Ray& ray, double u) {
    const Vec3 p = seg.point(u), dp = seg.tangent(u);
    const double q = dot(ray.d, dp);
    if (q == 0.0) return {u, 0.0, 0.0, false};
    const double t = dot(p - ray.o, dp) / q;
    const Vec3 x = ray.o + t * ray.d;
    const Vec3 e = x - p;
    const double r = seg.radius(u);
    return {u, t, dot(e, e) - r * r, std::isfinite(t)};
}

inline void search(const Segment& seg, const Ray& ray, const Params& prm, double ua, double ub, int count,
                   int level, Crossings& out) {
    Sample prev = sample(seg, ray, ua);
    Sample before = prev;
    for (int i = 1; i <= count; ++i) {
        const double u = i == count ? ub : ua + (ub - ua) * double(i) / count;
        const Sample cur = sample(seg, ray, u);
        const bool bracket = prev.valid && cur.valid && ((prev.g > 0.0) != (cur.g > 0.0));
        if (bracket) {
            if (level < prm.levels) {
                search(seg, ray, prm, prev.u, cur.u, prm.n1, level + 1, out);
            } else {
                // Last level: the secant root of g between the two samples.
                const double w = prev.g / (prev.g - cur.g);
                const double uc = prev.u + w * (cur.u - prev.u);
                const Sample c = sample(seg, ray, uc);
                Hit h;
                h.u = uc;
                h.t = c.valid ? c.t : prev.t + w * (cur.t - prev.t);
                h.entering = prev.g > 0.0;
                const Vec3 e = (ray.o + h.t * ray.d) - seg.point(uc);
                const double el = length(e);
                h.normal = el > 0.0 ? e / el : -normalize(ray.d);
                if (h.t >= ray.tmin && h.t <= ray.tmax) out.push_back(h);
            }
        } else if (prm.eps > 0.0 && level < prm.levels && prev.valid && prev.g > 0.0 && prev.g < prm.eps &&
                   before.valid && before.g > prev.g && cur.valid && cur.g > prev.g) {
            // A suspicious point: a local dip of g to just above zero. Re-sample its neighbourhood.
            search(seg, ray, prm, before.u, cur.u, prm.n1, level + 1, out);
        }
        before = prev;
        prev = cur;
    }
}

inline Params clamp(Params p) {
    p.n = std::clamp(p.n, 1, knobs::kMaxSamples);
    p.n1 = std::clamp(p.n1, 2, knobs::kMaxSamples);
    p.levels = std::clamp(p.levels, 0, knobs::kMaxLevels);
    if (!(p.eps >= 0.0)) p.eps = 0.0;
    return p;
}

}  // namespace detail

// Every crossing the method finds in [tmin, tmax], in increasing t (a crossing found twice by
// overlapping suspicious windows is kept once).
inline Crossings all_crossings(const Segment& seg, const Ray& ray, const Params& params = {}) {
    const Params prm = detail::clamp(params);
    Crossings out;
    detail::search(seg, ray, prm, 0.0, 1.0, prm.n, 0, out);
    std::sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
    int k = 0;
    for (int i = 0; i < out.size(); ++i)
        if (k == 0 || std::fabs(out[i].u - out[k - 1].u) > 1e-12) out[k++] = out[i];
    out.truncate(k);
    return out;
}

// The first crossing the method finds in [tmin, tmax].
inline std::optional<Hit> first_hit(const Segment& seg, const Ray& ray, const Params& params = {}) {
    const Crossings c = all_crossings(seg, ray, params);
    if (c.empty()) return std::nullopt;
    return c[0];
}

}  // namespace hairline::sampling
