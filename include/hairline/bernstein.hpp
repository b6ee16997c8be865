// Polynomials in Bernstein form on a parameter interval, and certified real-root isolation.
//
// Everything the exact intersectors prove rests on two facts about the Bernstein basis:
//  * the graph of f on [a, b] lies in the convex hull of its control points (i/N, c_i), so
//    min_i c_i <= f <= max_i c_i there (a whole interval is proven empty by its coefficients);
//  * Descartes' rule for the basis: the number of roots in (a, b) is at most the number of sign
//    variations V of c_0..c_N (zeros skipped) and has its parity, so V == 0 means no root and
//    V == 1 exactly one.
// Roots are isolated by de Casteljau subdivision until V <= 1, then refined by Newton steps kept
// inside the sign bracket (bisection whenever Newton would leave it or stall).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

#include "hairline/vec.hpp"

namespace hairline {

namespace knobs {
// Newton-bisection: bisection alone reaches the 2^-53 resolution of [0, 1] in 53 halvings; Newton
// usually needs 4-6 steps. 64 bounds the loop for any input, NaN included.
inline constexpr int kMaxRootIterations = 64;
// Stop refining a root of a piece boundary once the step is below this (global u): the t error is
// |dt/du| times it, 1e-13 of the segment's length, far inside 1e-4 r for r down to 1e-8 L, and
// still a few hundred ulps above the noise where the steps would only wander.
inline constexpr double kRootTolerance = 1e-13;
// Extrema of t(u) are stationary: an error e in u costs O(e^2) in t, so 1e-9 is ample.
inline constexpr double kExtremumTolerance = 1e-9;
// A subinterval whose coefficients are all below noise_floor in magnitude is indistinguishable
// from zero and is reported as a cluster. The floor is this many ulps of the polynomial's largest
// coefficient (its construction by products and sums rounds each term to ~1 ulp; 64 leaves room
// for the sums of up to a few dozen such terms).
inline constexpr double kNoiseUlps = 64.0;
// Work bound for one isolation: at most this many subdivisions. Real polynomials of degree <= 10
// need a few dozen even near multiple roots; the bound only stops pathological noise from
// growing the search tree exponentially. What remains when it is hit is reported as clusters.
inline constexpr int kMaxSubdivisions = 256;
// Bezier clipping replaces an interval by the part where the control polygon's hull crosses zero
// when that part is at most this fraction of it; otherwise the interval is halved. 1/2 keeps
// every step at least as good as bisection.
inline constexpr double kClipShrink = 0.5;
}  // namespace knobs

namespace detail {
constexpr double binomial_slow(int n, int k) {
    if (k < 0 || k > n) return 0.0;
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
    return r;
}
inline constexpr int kMaxDegree = 20;
// Pascal's triangle up to the largest product degree used (10 + 10); exact in double.
inline constexpr auto kBinomial = [] {
    std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> t{};
    for (int n = 0; n <= kMaxDegree; ++n)
        for (int k = 0; k <= n; ++k) t[n][k] = binomial_slow(n, k);
    return t;
}();
}  // namespace detail

constexpr double binomial(int n, int k) {
    return (k < 0 || k > n || n > detail::kMaxDegree) ? detail::binomial_slow(n, k) : detail::kBinomial[n][k];
}

namespace detail {
// Row N of Pascal's triangle as its own constant, so that loops over a fixed degree use
// compile-time values (the hot loops of the solvers are all of fixed degree).
template <int N>
inline constexpr auto kRow = [] {
    std::array<double, N + 1> r{};
    for (int k = 0; k <= N; ++k) r[k] = binomial_slow(N, k);
    return r;
}();
// Weights of the product rule B_i^N B_j^M = w_ij B_{i+j}^{N+M}, w_ij = C(N,i) C(M,j) / C(N+M,i+j).
template <int N, int M>
inline constexpr auto kProductWeights = [] {
    std::array<std::array<double, M + 1>, N + 1> w{};
    for (int i = 0; i <= N; ++i)
        for (int j = 0; j <= M; ++j) w[i][j] = binomial_slow(N, i) * binomial_slow(M, j) / binomial_slow(N + M, i + j);
    return w;
}();
}  // namespace detail

template <int N>
struct Bernstein {
    static_assert(N >= 0 && N <= detail::kMaxDegree, "degree out of the supported range");
    static constexpr int degree = N;
    // Left uninitialised on purpose: solvers keep stacks of these, and zeroing them dominated the
    // cost of a root search. Every constructor path below writes all coefficients.
    std::array<double, N + 1> c;

    // O(N) evaluation: f(u) = (1-u)^N * sum C(N,i) c_i s^i with s = u/(1-u) for u <= 1/2, and the
    // mirrored form for u > 1/2, so that |s| <= 1 and Horner's rule is stable.
    double operator()(double u) const {
        if constexpr (N == 0) {
            return c[0];
        } else if (u <= 0.5) {
            const double v = 1.0 - u, s = u / v;
            double acc = c[N];
            double vn = v;
            for (int i = N - 1; i >= 0; --i) {
                acc = acc * s + detail::kRow<N>[i] * c[i];
                if (i > 0) vn *= v;
            }
            return acc * vn;
        } else {
            const double v = 1.0 - u, s = v / u;
            double acc = c[0];
            double un = u;
            for (int i = 1; i <= N; ++i) {
                acc = acc * s + detail::kRow<N>[i] * c[i];
                if (i < N) un *= u;
            }
            return acc * un;
        }
    }

    double min_coeff() const { return *std::min_element(c.begin(), c.end()); }
    double max_coeff() const { return *std::max_element(c.begin(), c.end()); }
    // NaN if any coefficient is NaN, so that a NaN polynomial is never taken for a small one.
    // On the bits: with the sign cleared, the IEEE order of |x| is the integer order of its bits,
    // infinity included, and every NaN lies above infinity; a branch-free integer maximum
    // (which the compiler vectorises, unlike a NaN-aware floating one) gives both at once.
    double max_abs_coeff() const {
        std::int64_t m = 0;
        for (double x : c) {
            std::int64_t b;
            std::memcpy(&b, &x, sizeof b);
            b &= 0x7fffffffffffffff;
            m = b > m ? b : m;
        }
        double out;
        std::memcpy(&out, &m, sizeof out);
        return out;
    }

    // Sign variations with zeros skipped (Descartes' rule for the Bernstein basis).
    int sign_variations() const {
        int v = 0;
        int last = 0;
        for (double x : c) {
            const int s = (x > 0) - (x < 0);
            if (s != 0) {
                if (last != 0 && s != last) ++v;
                last = s;
            }
        }
        return v;
    }

    // The most sign variations the coefficients could have if each one within `noise` of zero
    // (rounding can hide its true sign) took whichever sign (or zero) makes the most. Root
    // counts certified by Descartes' rule use this, so that a double root whose control
    // polygon only grazes zero is not declared absent on the strength of a rounding error.
    int max_sign_variations(double noise) const {
        // Usually no coefficient is in doubt, and the count is the strict one.
        bool clear = true;
        for (double x : c) clear = clear && std::fabs(x) > noise;
        if (clear) return sign_variations();
        constexpr int kNone = -1000;
        int none = 0, pos = kNone, neg = kNone;  // best count so far, by the last nonzero sign
        for (double x : c) {
            // An exact 0 is a true zero (an exact root at an end, or structure such as P0 == P1),
            // skipped as in the strict count; only non-zero values within the noise are in doubt.
            if (x == 0.0) continue;
            const bool may_pos = x > -noise, may_neg = x < noise, may_zero = !(std::fabs(x) > noise);
            const int from_pos = std::max(none, std::max(pos, neg + 1));
            const int from_neg = std::max(none, std::max(neg, pos + 1));
            const int np = may_pos ? from_pos : (may_zero ? pos : kNone);
            const int nn = may_neg ? from_neg : (may_zero ? neg : kNone);
            pos = may_zero ? std::max(np, pos) : np;
            neg = may_zero ? std::max(nn, neg) : nn;
            if (!may_zero) none = kNone;
        }
        return std::max(0, std::max(none, std::max(pos, neg)));
    }

    // de Casteljau subdivision at local parameter t: the two halves, each on its own [0, 1].
    void split(double t, Bernstein& left, Bernstein& right) const {
        std::array<double, N + 1> w = c;
        left.c[0] = w[0];
        right.c[N] = w[N];
        for (int k = 1; k <= N; ++k) {
            for (int i = 0; i <= N - k; ++i) w[i] = w[i] + t * (w[i + 1] - w[i]);
            left.c[k] = w[0];
            right.c[N - k] = w[N - k];
        }
    }

    // In-place one-sided de Casteljau: keep only the part on [0, t], or only the part on [t, 1].
    HAIRLINE_ALWAYS_INLINE void keep_left(double t) {
        for (int k = 1; k <= N; ++k)
            for (int i = N; i >= k; --i) c[i] = c[i - 1] + t * (c[i] - c[i - 1]);
    }
    HAIRLINE_ALWAYS_INLINE void keep_right(double t) {
        for (int k = 1; k <= N; ++k)
            for (int i = 0; i <= N - k; ++i) c[i] = c[i] + t * (c[i + 1] - c[i]);
    }

    // The same polynomial re-expressed on the sub-interval [a, b] of the current interval.
    HAIRLINE_ALWAYS_INLINE Bernstein restrict(double a, double b) const {
        if constexpr (N == 3) {
            // Cubics cut on both sides (the segment's x, y, z, r, restricted together wherever a
            // u-range is clipped) by the blossom instead of two de Casteljau passes: the part on
            // [a, b] has the control values P(a,a,a), P(a,a,b), P(a,b,b), P(b,b,b), each a fixed
            // combination of c with weights from a and b alone, which the compiler shares between
            // the four cubics (no division, no chain of twelve dependent steps: a fifth of a
            // solve). Taken as c0 plus differences for the first two and c3 plus differences for
            // the last two, so that a constant stays constant, as de Casteljau's did; the weights
            // are nonnegative for 0 <= a <= b <= 1 and sum to 1, so the error is a few ulps of the
            // largest |c_i - c_0| (or c_3), no more than before. A cut on one side (the halvings of
            // candidate_ranges, ranges from a segment's end) stays one de Casteljau pass, below:
            // cheaper still, and exact where the control values and the cut are dyadic, which
            // keeps a zero tangent at a cusp on the cut a zero tangent (the cusp variations' rules
            // test P2 == P3 of the part).
            if (a > 0.0 && b < 1.0) {
                const double A = 1.0 - a, B = 1.0 - b;
                const double d1 = c[1] - c[0], d2 = c[2] - c[0], d3 = c[3] - c[0];
                const double e0 = c[0] - c[3], e1 = c[1] - c[3], e2 = c[2] - c[3];
                Bernstein out;
                out.c[0] = c[0] + (3.0 * a * A * A) * d1 + (3.0 * a * a * A) * d2 + (a * a * a) * d3;
                out.c[1] = c[0] + (2.0 * a * A * B + A * A * b) * d1 + (a * a * B + 2.0 * a * A * b) * d2 + (a * a * b) * d3;
                out.c[2] = c[3] + (A * B * B) * e0 + (a * B * B + 2.0 * A * b * B) * e1 + (2.0 * a * b * B + A * b * b) * e2;
                out.c[3] = c[3] + (B * B * B) * e0 + (3.0 * b * B * B) * e1 + (3.0 * b * b * B) * e2;
                return out;
            }
        }
        Bernstein out = *this;
        if (a > 0.0) out.keep_right(a);
        if (b < 1.0) out.keep_left(a > 0.0 ? (b - a) / (1.0 - a) : b);
        return out;
    }

    // f, f' and f'' at u in one de Casteljau pass (N >= 2): the last three points of level N - 2
    // give all three, where evaluating f, f' and f'' apart would take three passes.
    struct Jet {
        double value, d1, d2;
    };
    Jet jet(double u) const {
        static_assert(N >= 2, "jet needs a degree of at least 2");
        std::array<double, N + 1> w = c;
        for (int k = 1; k <= N - 2; ++k)
            for (int i = 0; i <= N - k; ++i) w[i] = w[i] + u * (w[i + 1] - w[i]);
        const double a = w[0] + u * (w[1] - w[0]), b = w[1] + u * (w[2] - w[1]);
        return {a + u * (b - a), N * (b - a), N * (N - 1) * (w[2] - 2.0 * w[1] + w[0])};
    }

    Bernstein<(N > 0 ? N - 1 : 0)> derivative() const {
        Bernstein<(N > 0 ? N - 1 : 0)> d;
        if constexpr (N > 0)
            for (int i = 0; i < N; ++i) d.c[i] = N * (c[i + 1] - c[i]);
        else
            d.c[0] = 0.0;
        return d;
    }

    // Exact degree elevation to M >= N (the same polynomial in a larger basis).
    template <int M>
    Bernstein<M> elevate() const {
        static_assert(M >= N);
        Bernstein<M> out;
        for (int k = 0; k <= M; ++k) {
            double s = 0.0;
            for (int i = std::max(0, k - (M - N)); i <= std::min(N, k); ++i)
                s += binomial(N, i) * binomial(M - N, k - i) / binomial(M, k) * c[i];
            out.c[k] = s;
        }
        return out;
    }
};

template <int N, int M>
Bernstein<N + M> operator*(const Bernstein<N>& a, const Bernstein<M>& b) {
    // Product rule of the basis: B_i^N B_j^M = C(N,i) C(M,j) / C(N+M,i+j) B_{i+j}^{N+M}.
    constexpr auto& w = detail::kProductWeights<N, M>;
    Bernstein<N + M> out;
    out.c.fill(0.0);
    for (int i = 0; i <= N; ++i)
        for (int j = 0; j <= M; ++j) out.c[i + j] += w[i][j] * a.c[i] * b.c[j];
    return out;
}

// a * a with each cross term taken once (B_i B_j = B_j B_i, w_ij = w_ji): about half the
// products of operator*, for the squares that the solvers' polynomials are built from. Equal to
// a * a up to the order of the sums' roundings.
template <int N>
HAIRLINE_ALWAYS_INLINE Bernstein<2 * N> square(const Bernstein<N>& a) {
    constexpr auto& w = detail::kProductWeights<N, N>;
    Bernstein<2 * N> out;
    out.c.fill(0.0);
    for (int i = 0; i <= N; ++i) {
        out.c[2 * i] += w[i][i] * a.c[i] * a.c[i];
        for (int j = i + 1; j <= N; ++j) out.c[i + j] += (2.0 * w[i][j]) * a.c[i] * a.c[j];
    }
    return out;
}

template <int N>
Bernstein<N> operator+(Bernstein<N> a, const Bernstein<N>& b) {
    for (int i = 0; i <= N; ++i) a.c[i] += b.c[i];
    return a;
}
template <int N>
Bernstein<N> operator-(Bernstein<N> a, const Bernstein<N>& b) {
    for (int i = 0; i <= N; ++i) a.c[i] -= b.c[i];
    return a;
}
template <int N>
Bernstein<N> operator*(double s, Bernstein<N> a) {
    for (double& x : a.c) x *= s;
    return a;
}

// What root isolation reports, in increasing order of u: a simple root (lo == hi), or a cluster
// [lo, hi] narrower than the cluster width (or at the noise floor) that may hold several close
// roots, a multiple root, or none. Callers treat a cluster as "anything may happen in here".
struct RootSpan {
    double lo, hi;
    bool cluster;
};

// A vector with room for Cap elements inside itself, which does not construct its unused slots
// (the solvers create several per query; initialising every slot cost more than the work). Past
// Cap it moves to the heap rather than drop anything: a lost interval would be a missed hit, and
// the solvers' worst cases (several candidate ranges, each with re-solved noise clusters, chords
// and witnesses) have no small bound. full() says whether the inline room is used up, for the
// lists that prefer to coarsen (RootList) over growing.
template <class T, int Cap>
class SmallVec {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    static constexpr int capacity = Cap;
    SmallVec() {}
    SmallVec(const SmallVec& o) { append(o.data_, o.count_); }
    SmallVec(SmallVec&& o) noexcept { take(o); }
    SmallVec& operator=(const SmallVec& o) {
        if (this != &o) {
            count_ = 0;
            append(o.data_, o.count_);
        }
        return *this;
    }
    SmallVec& operator=(SmallVec&& o) noexcept {
        if (this != &o) {
            release();
            take(o);
        }
        return *this;
    }
    ~SmallVec() { release(); }

    bool full() const { return count_ >= Cap; }
    bool spilled() const { return data_ != items_; }
    void push_back(const T& x) {
        if (count_ == room_) grow(x);
        else data_[count_++] = x;
    }
    void clear() { count_ = 0; }
    // Keeps the first n elements (n <= size()).
    void truncate(int n) { count_ = n < count_ ? n : count_; }
    int size() const { return count_; }
    bool empty() const { return count_ == 0; }
    T& operator[](int i) { return data_[i]; }
    const T& operator[](int i) const { return data_[i]; }
    T& back() { return data_[count_ - 1]; }
    const T& back() const { return data_[count_ - 1]; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + count_; }
    T* begin() { return data_; }
    T* end() { return data_ + count_; }

private:
    void release() {
        if (spilled()) ::operator delete(data_);
        data_ = items_, room_ = Cap, count_ = 0;
    }
    void take(SmallVec& o) {
        if (o.spilled()) {
            data_ = o.data_, room_ = o.room_, count_ = o.count_;
            o.data_ = o.items_, o.room_ = Cap, o.count_ = 0;
        } else {
            std::memcpy(static_cast<void*>(items_), o.items_, sizeof(T) * static_cast<std::size_t>(o.count_));
            count_ = o.count_;
        }
    }
    void reserve(int n) {
        if (n <= room_) return;
        T* heap = static_cast<T*>(::operator new(sizeof(T) * static_cast<std::size_t>(n)));
        std::memcpy(static_cast<void*>(heap), data_, sizeof(T) * static_cast<std::size_t>(count_));
        if (spilled()) ::operator delete(data_);
        data_ = heap, room_ = n;
    }
    void append(const T* x, int n) {
        reserve(count_ + n);
        std::memcpy(static_cast<void*>(data_ + count_), x, sizeof(T) * static_cast<std::size_t>(n));
        count_ += n;
    }
    void grow(const T& x) {  // out of line from push_back's fast path; x may live in *this
        const T keep = x;
        reserve(2 * room_);
        data_[count_++] = keep;
    }

    union {
        T items_[Cap];
    };
    T* data_ = items_;
    int count_ = 0;
    int room_ = Cap;
};

template <int Cap>
struct RootList : SmallVec<RootSpan, Cap> {
    // Appends in order; when full, the last entry grows into a cluster covering the new one, so
    // that no root is ever dropped (only its position becomes less precise).
    void add(const RootSpan& r) {
        if (!this->empty()) {
            RootSpan& last = this->back();
            if (r.lo <= last.hi) {  // the same root reported by both neighbours of a split point
                last.hi = std::max(last.hi, r.hi);
                last.cluster = last.cluster || r.cluster || last.lo != last.hi;
                return;
            }
        }
        if (this->full()) {
            RootSpan& last = this->back();
            last.hi = r.hi;
            last.cluster = true;
            return;
        }
        this->push_back(r);
    }
};

// One refinement of the single root of a function in the bracket (lo, hi), given the sign of the
// function just inside lo (the sign just inside hi is the opposite), stepped by the caller with
// {f(x), f'(x)} at x until done: Newton steps from x0, bisection whenever a step would leave the
// bracket (or f' is 0 or NaN). x is the answer once done (and after kMaxRootIterations steps).
// refine_bracketed drives one; a caller with two independent roots steps both in one loop, so
// that their dependency chains overlap, and gets the same answers as from two calls.
struct BracketedNewton {
    double lo, hi, x, last_step, older_step;
    int sign_lo;
    bool done = false;
    BracketedNewton(double lo_, double hi_, int sign, double x0)
        : lo(lo_), hi(hi_), x((x0 > lo_ && x0 < hi_) ? x0 : 0.5 * (lo_ + hi_)),  // also rejects a NaN start
          last_step(hi_ - lo_), older_step(hi_ - lo_), sign_lo(sign) {}
    HAIRLINE_ALWAYS_INLINE void step(double fx, double dfx, double tol) {
        if (fx == 0.0) {
            done = true;
            return;
        }
        const int s = (fx > 0) - (fx < 0);
        if (s == sign_lo)
            lo = x;
        else
            hi = x;
        const double stp = fx / dfx;
        double xn = x - stp;
        // Converged: checked before the bracket test, since x - step may round back onto x (= a
        // bracket end) and must not be taken for a step out of the bracket. But only onto a point
        // of the closed bracket: a tiny step out of it is Newton heading for a root beyond the
        // bracket's end (E of round.hpp with a near-root just outside u = 0 and its bracketed
        // root at 0.7 went to the outside one: a missed entry), and bisection takes over.
        if (std::fabs(stp) <= tol && xn >= lo && xn <= hi) {
            x = xn;
            done = true;
            return;
        }
        // Bisect where Newton would leave the bracket (or divides by 0: inf/NaN, caught by the
        // negated comparison), or stops converging (a step not under half the one before the
        // last, as in Numerical Recipes' rtsafe).
        if (!(xn > lo && xn < hi) || std::fabs(stp) > 0.5 * older_step) xn = 0.5 * (lo + hi);
        older_step = last_step;
        last_step = std::fabs(xn - x);
        done = last_step <= tol || hi - lo <= tol;
        x = xn;
    }
};

// The single root in (lo, hi) by BracketedNewton. fn(x) returns {f(x), f'(x)}.
template <class Fn>
double refine_bracketed(Fn&& fn, double lo, double hi, int sign_lo, double x0, double tol) {
    BracketedNewton n(lo, hi, sign_lo, x0);
    for (int it = 0; it < knobs::kMaxRootIterations && !n.done; ++it) {
        const auto [fx, dfx] = fn(n.x);
        n.step(fx, dfx, tol);
    }
    return n.x;
}

// Two independent roots, each as refine_bracketed finds it (the same answers as two calls), with
// their steps taken in one loop so that the two chains of dependent arithmetic overlap.
template <class FnA, class FnB>
std::pair<double, double> refine_bracketed_pair(FnA&& fa, BracketedNewton a, double tol_a, FnB&& fb, BracketedNewton b,
                                                double tol_b) {
    int it = 0;
    for (; it < knobs::kMaxRootIterations && !a.done && !b.done; ++it) {
        const auto [fxa, dfxa] = fa(a.x);
        const auto [fxb, dfxb] = fb(b.x);
        a.step(fxa, dfxa, tol_a);
        b.step(fxb, dfxb, tol_b);
    }
    // The one left, alone, within its own kMaxRootIterations.
    for (int i = it; i < knobs::kMaxRootIterations && !a.done; ++i) {
        const auto [fx, dfx] = fa(a.x);
        a.step(fx, dfx, tol_a);
    }
    for (int i = it; i < knobs::kMaxRootIterations && !b.done; ++i) {
        const auto [fx, dfx] = fb(b.x);
        b.step(fx, dfx, tol_b);
    }
    return {a.x, b.x};
}

// Narrows [a, b] (either order) about a sign change of a function whose sign is only known where
// an exact or double-double evaluation places it: sign_at(x) returns +1 or -1, or 0 where the
// value lies within its rounding of 0. sa is the sign at a (the other sign is at b). Halves at
// most `halvings` times, keeping the sign at each end, and stops where the midpoint rounds onto
// an end or its sign is not placed. Returns that undecided midpoint (the crossing lies on
// either side of it, still inside [a, b]), or NaN where every midpoint's sign was placed.
template <class SignAt>
double halve_on_sign(double& a, double& b, int sa, int halvings, SignAt&& sign_at) {
    for (int k = 0; k < halvings; ++k) {
        const double m = 0.5 * (a + b);
        if (m == a || m == b) break;
        const int sm = sign_at(m);
        if (sm == 0) return m;
        (sm == sa ? a : b) = m;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

namespace detail {

// The single root of f in (0, 1) (local coordinates) given the sign sa of f just inside 0.
// Newton from the root of the chord of the control polygon's ends.
template <int N>
double refine_simple_root(const Bernstein<N>& f, int sa, double tol_local) {
    const Bernstein<(N > 0 ? N - 1 : 0)> df = f.derivative();
    const double c0 = f.c[0], cn = f.c[N];
    const double x0 = (c0 != 0.0 && cn != 0.0) ? c0 / (c0 - cn) : 0.5;
    return refine_bracketed([&](double x) { return std::pair{f(x), df(x)}; }, 0.0, 1.0, sa, x0, tol_local);
}

// The smallest t at which the control polygon's convex hull reaches v >= 0, for control values
// v_0..v_N at t_i = i/N (2.0 if it never does). The hull's upper boundary leaves point i along the
// steepest edge to a later point; walking those edges until one ends at v >= 0 finds where the
// boundary crosses zero. Usually one step of O(N).
template <int N>
double leftmost_nonnegative(const std::array<double, N + 1>& v) {
    if (v[0] >= 0.0) return 0.0;
    int i = 0;
    while (i < N) {
        int best = -1;
        double slope = -std::numeric_limits<double>::infinity();
        for (int j = i + 1; j <= N; ++j) {
            const double sj = (v[j] - v[i]) / double(j - i);
            if (sj >= slope) {  // ties: the farther point, so the walk never stalls on a collinear run
                slope = sj;
                best = j;
            }
        }
        if (best < 0 || !(slope > 0.0)) return 2.0;  // the upper hull only descends: never reaches 0
        if (v[best] >= 0.0) return (double(i) + (-v[i]) / slope) / N;
        i = best;
    }
    return 2.0;
}

// V == 2 with both end coefficients of one sign: if p has the other sign at the abscissa k/N of
// its most opposite coefficient, each side of it holds a sign change, and with at most 2 roots
// in all (Descartes) exactly one root each: both are refined at once, without subdividing. This
// is the usual shape of D and N on a clipped range (the ray enters and leaves one piece).
template <int N, class Out>
bool split_at_peak(const Bernstein<N>& p, double a, double b, double tolerance, Out& out) {
    const double c0 = p.c[0], cn = p.c[N];
    if (!((c0 > 0 && cn > 0) || (c0 < 0 && cn < 0))) return false;
    const int se = c0 > 0 ? 1 : -1;
    int k = 1;
    for (int i = 2; i < N; ++i)
        if (se * p.c[i] < se * p.c[k]) k = i;
    const double tk = double(k) / N;
    const double fk = p(tk);
    if (!(se * fk < 0.0)) return false;
    const Bernstein<(N > 0 ? N - 1 : 0)> dp = p.derivative();
    auto fn = [&](double x) { return std::pair{p(x), dp(x)}; };
    const double w = b - a, tol = tolerance / w;
    // Starting points: the roots of the parabola through (0, c0), (tk, fk), (1, cn), which has one
    // root on each side of tk as p does. On a narrow range p is close to that parabola, so Newton
    // starts a few digits in; a start outside the bracket falls back to its midpoint.
    double g1 = tk * c0 / (c0 - fk), g2 = tk + (1.0 - tk) * fk / (fk - cn);  // chords, if no parabola
    {
        const double A = (fk - c0 - tk * (cn - c0)) / (tk * (tk - 1.0)), B = cn - c0 - A, C = c0;
        const double disc = B * B - 4.0 * A * C;
        if (A != 0.0 && disc > 0.0) {
            // Stable quadratic formula: q = -(B + sign(B) sqrt(disc)) / 2, roots q / A and C / q.
            const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
            double r1 = q / A, r2 = C / q;
            if (r1 > r2) std::swap(r1, r2);
            if (r1 > 0.0 && r1 < tk) g1 = r1;
            if (r2 > tk && r2 < 1.0) g2 = r2;
        }
    }
    const double t1 = refine_bracketed(fn, 0.0, tk, se, g1, tol);
    const double t2 = refine_bracketed(fn, tk, 1.0, -se, g2, tol);
    out.add({a + w * t1, a + w * t1, false});
    out.add({a + w * t2, a + w * t2, false});
    return true;
}

}  // namespace detail

// The t-range (local, within [0, 1]) outside which f provably stays outside [lo_level, hi_level]:
// the hull of the control polygon meets the band only there. Empty (first > second) when it does
// nowhere. Bezier clipping (Sederberg and Nishita 1990).
template <int N>
std::pair<double, double> band_range(const Bernstein<N>& f, double lo_level, double hi_level) {
    if constexpr (N == 0) {
        return (f.c[0] >= lo_level && f.c[0] <= hi_level) ? std::pair{0.0, 1.0} : std::pair{1.0, 0.0};
    } else {
        // Four walks: {f >= lo} and {f <= hi}, each from the left and (mirrored) from the right;
        // a side that every coefficient satisfies needs none (the usual case for most bands).
        const double cmin = f.min_coeff(), cmax = f.max_coeff();
        double l0 = 0.0, l1 = 0.0, r0 = 0.0, r1 = 0.0;
        if (!(cmin >= lo_level)) {  // negated: NaN coefficients take the walks, which reject them
            std::array<double, N + 1> above, above_r;
            for (int i = 0; i <= N; ++i) above_r[N - i] = above[i] = f.c[i] - lo_level;
            l0 = detail::leftmost_nonnegative<N>(above);
            r0 = detail::leftmost_nonnegative<N>(above_r);
        }
        if (!(cmax <= hi_level)) {
            std::array<double, N + 1> below, below_r;
            for (int i = 0; i <= N; ++i) below_r[N - i] = below[i] = hi_level - f.c[i];
            l1 = detail::leftmost_nonnegative<N>(below);
            r1 = detail::leftmost_nonnegative<N>(below_r);
        }
        const double lo = std::max(l0, l1), hi = 1.0 - std::max(r0, r1);
        // Negated: NaN anywhere gives an empty range.
        if (!(lo <= 1.0 && hi >= 0.0)) return {1.0, 0.0};
        return {lo, hi};
    }
}

// Isolates the real roots of f (given in Bernstein form on the global interval [a, b]) and appends
// them to out in increasing order. noise_floor: coefficients below it in magnitude count as zero
// (pass 0 for none). cluster_width: a subinterval narrower than this that still shows V >= 2 is
// reported as a cluster. tolerance: refinement stops at this step size (in the units of a, b).
template <int N, int Cap>
void find_roots(const Bernstein<N>& f, double a, double b, double noise_floor, double cluster_width,
                RootList<Cap>& out, double tolerance = knobs::kRootTolerance) {
    struct Item {
        Bernstein<N> p;
        double lo, hi;
    };
    // Depth-first, left half first, so roots come out sorted. The stack holds at most one pending
    // right half per level; 64 levels exceed any cluster width a double can express.
    Item stack[66];
    int top = 0;
    if (!(b > a)) return;  // also rejects NaN ends
    // The usual case for the solvers' side polynomials: every coefficient clear of the noise on
    // one side of 0, so f has no root on [a, b] (and none at its ends).
    if (f.min_coeff() > noise_floor || f.max_coeff() < -noise_floor) return;
    if (f.c[0] == 0.0) out.add({a, a, false});
    stack[top++] = {f, a, b};
    int subdivisions = 0;
    while (top > 0) {
        const Item it = stack[--top];
        const Bernstein<N>& p = it.p;
        if (p.max_abs_coeff() <= noise_floor) {
            out.add({it.lo, it.hi, true});
            continue;
        }
        // Decide on the conservative count: a near-zero coefficient might hide two roots. Root
        // counts also need firm ends: the first and last non-zero coefficients (the signs just
        // inside the ends) clear of the noise, or a root at an end could be on either side.
        const int v = p.max_sign_variations(noise_floor);
        int first = 0, last = N;
        while (first < N && p.c[first] == 0.0) ++first;
        while (last > 0 && p.c[last] == 0.0) --last;
        const bool firm = std::fabs(p.c[first]) > noise_floor && std::fabs(p.c[last]) > noise_floor;
        const int sa = (p.c[first] > 0) - (p.c[first] < 0), sb = (p.c[last] > 0) - (p.c[last] < 0);
        if (v == 0) {
            // no root inside
        } else if (v == 1 && firm && sa == -sb) {
            const double w = it.hi - it.lo;
            const double t = detail::refine_simple_root(p, sa, tolerance / w);
            const double u = it.lo + w * t;
            out.add({u, u, false});
        } else if (v == 2 && firm && p.c[0] != 0.0 && p.c[N] != 0.0 &&
                   detail::split_at_peak(p, it.lo, it.hi, tolerance, out)) {
            // two simple roots, one each side of a control abscissa where p has the other sign
        } else {
            const double w = it.hi - it.lo;
            if (w <= cluster_width || top >= 64 || subdivisions >= knobs::kMaxSubdivisions) {
                out.add({it.lo, it.hi, true});
            } else {
                ++subdivisions;
                // Bezier clipping: the roots lie where the hull comes within the noise of zero.
                // When that range is small, continue on it alone; otherwise halve.
                const auto [t0, t1] = band_range(p, -noise_floor, noise_floor);
                if (t1 - t0 <= knobs::kClipShrink) {
                    if (t1 < t0) continue;  // the hull stays clear of zero: no roots
                    Item sub{p.restrict(t0, t1), it.lo + w * t0, t1 >= 1.0 ? it.hi : it.lo + w * t1};
                    stack[top++] = sub;
                    continue;
                }
                const double mid = it.lo + 0.5 * w;
                Item left{{}, it.lo, mid}, right{{}, mid, it.hi};
                p.split(0.5, left.p, right.p);
                stack[top++] = right;
                stack[top++] = left;
                continue;  // the end root at hi is reported by the right half
            }
        }
        if (p.c[N] == 0.0) out.add({it.hi, it.hi, false});
    }
}

// Spans of [a, b] on which f >= 0, from its roots: the gaps between consecutive roots (and the
// interiors of clusters) are classified by the sign of f at their midpoints, and neighbouring
// non-negative gaps are joined. f is in Bernstein form on [a, b].
struct Span {
    double lo, hi;
};

template <int N, int RootCap, int SpanCap>
void nonnegative_spans(const Bernstein<N>& f, const RootList<RootCap>& roots,
                       SmallVec<Span, SpanCap>& out) {
    // Breakpoints are in local coordinates [0, 1] of f.
    double prev = 0.0;
    bool open = false;
    double open_lo = 0.0;
    auto visit_gap = [&](double lo, double hi) {
        if (hi < lo) return;
        const bool nonneg = f(0.5 * (lo + hi)) >= 0.0;
        if (nonneg) {
            if (!open) {
                open = true;
                open_lo = lo;
            }
        } else if (open) {
            out.push_back({open_lo, lo});
            open = false;
        }
    };
    for (const RootSpan& r : roots) {
        if (r.lo > prev) visit_gap(prev, r.lo);
        if (r.cluster) visit_gap(r.lo, r.hi);
        prev = std::max(prev, r.hi);
    }
    if (prev < 1.0) visit_gap(prev, 1.0);
    if (open) out.push_back({open_lo, prev < 1.0 ? 1.0 : prev});
}

// The spans of both lists, in one list (for at_uncovered_clusters).
template <int A, int B>
SmallVec<Span, A + B> joined_spans(const SmallVec<Span, A>& a, const SmallVec<Span, B>& b) {
    SmallVec<Span, A + B> out;
    for (const Span& k : a) out.push_back(k);
    for (const Span& k : b) out.push_back(k);
    return out;
}

// Cuts the spans at the given stretches (sorted, disjoint, within [0, 1]): what remains of each
// span outside them, in order. inner[i] flags the ends of piece i that are a stretch's edge, not
// a root (bit 0: its lo, bit 1: its hi): its new ends, and the ends of a span that a stretch
// begins or ends at (a piece ending where a re-solved cluster begins: both sides then place that
// point alike). False, leaving the spans and flags as they were, where the parts would not fit in
// the list's inline room (never seen: a stretch is a wide cluster).
template <int P, int R>
bool cut_spans(SmallVec<Span, P>& spans, const SmallVec<Span, R>& stretches, std::uint8_t (&inner)[P]) {
    SmallVec<Span, P> cut;
    std::uint8_t flags_out[P] = {};
    for (const Span& k : spans) {
        double a = k.lo;
        std::uint8_t flags = 0, touch = 0;  // touch: a stretch ends at k.lo (bit 0), begins at k.hi (bit 1)
        for (const Span& c : stretches) {
            if (c.hi == k.lo) touch |= 1;
            if (c.lo == k.hi) touch |= 2;
        }
        for (const Span& c : stretches) {
            if (c.hi <= a || c.lo >= k.hi) continue;
            if (c.lo > a) {
                if (cut.full()) return false;
                flags_out[cut.size()] = flags | 2 | (a == k.lo ? (touch & 1) : 0);
                cut.push_back({a, c.lo});
            }
            a = c.hi;
            flags = 1;
        }
        if (a < k.hi || (a == k.hi && flags == 0)) {
            if (cut.full()) return false;
            flags_out[cut.size()] = flags | (touch & 2) | (a == k.lo ? (touch & 1) : 0);
            cut.push_back({a, k.hi});
        }
    }
    spans = cut;
    std::copy(std::begin(flags_out), std::end(flags_out), std::begin(inner));
    return true;
}

}  // namespace hairline
