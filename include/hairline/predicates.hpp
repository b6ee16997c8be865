// Exact geometric predicates on double inputs, for the few decisions that rounding cannot be
// allowed to make: whether a zero-radius tip lies on the ray line (the solid then touches the ray
// in that one point; a ray 1e-17 off it misses, and no radius gives either answer slack).
//
// Exactness rests on error-free transformations: a + b = s + e (TwoSum) and a * b = p + e (one
// fma), so every quantity below is an exact sum of doubles, and a sum of doubles is zero exactly
// when its nonoverlapping expansion (Shewchuk 1997) has no non-zero component. This holds as long
// as nothing overflows and no product's error term underflows (coordinates between about 1e-150
// and 1e150 in magnitude, or exactly 0); outside that the answer is still a rounded one.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "hairline/segment.hpp"  // Ray
#include "hairline/vec.hpp"

namespace hairline::exact {

// s + e == a + b exactly, s = fl(a + b) (Knuth's TwoSum: no ordering of |a|, |b| needed).
inline void two_sum(double a, double b, double& s, double& e) {
    s = a + b;
    const double bv = s - a, av = s - bv;
    e = (a - av) + (b - bv);
}

// p + e == a * b exactly, p = fl(a * b).
inline void two_product(double a, double b, double& p, double& e) {
    p = a * b;
    e = std::fma(a, b, -p);
}

// Whether the sum of the n doubles in x is exactly zero: grows a nonoverlapping expansion term by
// term (each step exact) and looks at its components.
template <std::size_t N>
bool sum_is_zero(const std::array<double, N>& x) {
    std::array<double, N> e{};  // the expansion, n components used
    std::size_t n = 0;
    for (double v : x) {
        double q = v;
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i) {
            double s, err;
            two_sum(q, e[i], s, err);
            if (err != 0.0) e[m++] = err;
            q = s;
        }
        e[m++] = q;
        n = m;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (e[i] != 0.0) return false;
    return true;
}

// Whether p lies exactly on the line o + t d: (p - o) x d == 0, each component an exact sum of
// eight products' halves. d must not be zero (a validated ray).
inline bool on_ray_line(const Vec3& p, const Ray& ray) {
    double q[3][2];  // p - o, exactly, as hi + lo
    two_sum(p.x, -ray.o.x, q[0][0], q[0][1]);
    two_sum(p.y, -ray.o.y, q[1][0], q[1][1]);
    two_sum(p.z, -ray.o.z, q[2][0], q[2][1]);
    const double d[3] = {ray.d.x, ray.d.y, ray.d.z};
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;  // component k of q x d = q_a d_b - q_b d_a
        std::array<double, 8> terms;
        int n = 0;
        for (int h = 0; h < 2; ++h) {
            two_product(q[a][h], d[b], terms[n], terms[n + 1]);
            n += 2;
            two_product(-q[b][h], d[a], terms[n], terms[n + 1]);
            n += 2;
        }
        if (!sum_is_zero(terms)) return false;
    }
    return true;
}

}  // namespace hairline::exact
