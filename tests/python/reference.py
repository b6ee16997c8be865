"""Independent exact reference for the hair solids of SOLIDS.md (shared/SOLIDS.md).

Everything here is written from SOLIDS.md alone and shares no code with the
library: the tests judge the library against it, so it must not inherit the
library's mistakes.

Method
------
The float64 inputs are taken as exact rationals (fractions.Fraction).  All
polynomials (D, the extremum polynomial, N, P'Q-PQ', ...) are formed exactly in
the power basis.  Their real roots in [0, 1] are isolated exactly with
Descartes' rule of signs and bisection on integer polynomials (Vincent /
Collins-Akritas), after removing repeated factors with an exact gcd, and then
refined by exact bisection to an interval of width 2**-ROOT_BITS.  Signs that
decide the combinatorics (where D >= 0 or N <= 0) are evaluated exactly at
rational points, so the piece structure is exact.  Only the final t-values
involve rounding: lo/hi/t are evaluated exactly at the dyadic root
approximations and converted to mpmath numbers with WORK_DPS digits, so a
t-value is within ~1e-30 (relative to the scene) of the exact one.

Public functions
----------------
analyze(seg, ray, solid, radius_scale=1, tangent_zero="limit") -> Analysis
crossings(seg, ray, solid, caps="closed", radius_scale=1) -> [(t_in, t_out), ...]
crossing_list(...)  -> [Crossing, ...]   (caps filter applied, unclipped)
first_crossing(...) -> Crossing or None  (first crossing in [tmin, tmax])
any_hit(...)        -> bool              (some t in [tmin, tmax] inside the solid)
all_crossings(...)  -> [Crossing, ...]   (crossings with tmin <= t <= tmax)

seg is a (4, 4) array-like of Bezier control points (x, y, z, radius);
ray is (ox, oy, oz, tmin, dx, dy, dz, tmax); tmax (or tmin) may be +-inf.

Degenerate tangents (disc solid only)
-------------------------------------
Where p'(u) = 0 the normal plane is undefined.  SOLIDS.md says "where P and Q
vanish together ... meets that disc in a chord (the ball formula at that u)";
read literally at a zero of p' that is the whole ball at u.  The natural
alternative is the limit plane (normal to the limit direction of p'), got by
dividing p' by the gcd of its three components.  tangent_zero="limit" (the
default) does the latter, tangent_zero="ball" the literal reading; the tests
accept a library that matches either.  If p' is identically zero (all four
points equal) both give the union of balls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath
from mpmath import mp

ROOT_BITS = 112          # roots refined to 2**-112 (about 1e-34) in u
WORK_DPS = 60            # digits for the final t evaluation
_SAME_U = Fraction(1, 2 ** 100)   # two roots closer than this are the same root

__all__ = [
    "Analysis", "Crossing", "analyze", "crossings", "crossing_list",
    "first_crossing", "any_hit", "all_crossings", "to_fraction",
]


# ---------------------------------------------------------------------------
# Polynomials: lists of coefficients, lowest degree first, no trailing zeros.
# ---------------------------------------------------------------------------

def _trim(p):
    while p and p[-1] == 0:
        p.pop()
    return p


def _add(p, q):
    n = max(len(p), len(q))
    return _trim([(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0)
                  for i in range(n)])


def _sub(p, q):
    n = max(len(p), len(q))
    return _trim([(p[i] if i < len(p) else 0) - (q[i] if i < len(q) else 0)
                  for i in range(n)])


def _mul(p, q):
    if not p or not q:
        return []
    out = [0] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        if x == 0:
            continue
        for j, y in enumerate(q):
            out[i + j] += x * y
    return _trim(out)


def _scale(p, s):
    return _trim([s * x for x in p])


def _deriv(p):
    return _trim([i * p[i] for i in range(1, len(p))])


def _dot(u, v):
    out = []
    for a, b in zip(u, v):
        out = _add(out, _mul(a, b))
    return out


def _eval(p, x):
    """Exact Horner evaluation (Fractions or ints)."""
    v = 0
    for c in reversed(p):
        v = v * x + c
    return v


def _bernstein(c0, c1, c2, c3):
    """Power-basis coefficients of the cubic Bernstein polynomial."""
    return _trim([c0, 3 * (c1 - c0), 3 * (c0 - 2 * c1 + c2),
                  c3 - 3 * c2 + 3 * c1 - c0])


def _to_int(p):
    """Primitive integer polynomial with the same roots (p has Fraction/int coefficients)."""
    if not p:
        return []
    den = 1
    for c in p:
        c = Fraction(c)
        den = den * c.denominator // math.gcd(den, c.denominator)
    q = [int(Fraction(c) * den) for c in p]
    g = 0
    for c in q:
        g = math.gcd(g, c)
    q = [c // g for c in q]
    if q[-1] < 0:
        q = [-c for c in q]
    return q


def _prem(a, b):
    """Pseudo-remainder of integer polynomials."""
    a = list(a)
    db = len(b) - 1
    lb = b[-1]
    while a and len(a) - 1 >= db:
        da = len(a) - 1
        la = a[-1]
        a = [lb * x for x in a]
        off = da - db
        for i in range(db + 1):
            a[i + off] -= la * b[i]
        _trim(a)
    return a


_PRIMES = (2 ** 61 - 1, 2 ** 31 - 1, 1000000007, 998244353)


def _gcd_degree_mod(a, b, m):
    """Degree of gcd(a, b) mod the prime m (a, b integer, non-zero mod m)."""
    a = [x % m for x in a]
    b = [x % m for x in b]
    _trim(a)
    _trim(b)
    while b:
        inv = pow(b[-1], m - 2, m)
        while len(a) >= len(b):
            f = a[-1] * inv % m
            off = len(a) - len(b)
            for i, y in enumerate(b):
                a[i + off] = (a[i + off] - f * y) % m
            _trim(a)
            if not a:
                break
        a, b = b, a
    return len(a) - 1


def _coprime(a, b):
    """True when a and b (integer) certainly have no common factor: the gcd
    modulo a prime not dividing either leading coefficient bounds the degree
    of the gcd over Q from above.  False means 'unknown' (do the exact gcd)."""
    for m in _PRIMES:
        if a[-1] % m and b[-1] % m:
            return _gcd_degree_mod(a, b, m) == 0
    return False


def _int_gcd(a, b):
    """gcd of integer polynomials (primitive PRS); [] only if both are zero."""
    a = _to_int(a)
    b = _to_int(b)
    if a and b and _coprime(a, b):
        return [1]
    if len(a) < len(b):
        a, b = b, a
    while b:
        r = _prem(a, b)
        a, b = b, _to_int(r)
    return _to_int(a)


def _exact_div(p, q):
    """p / q over Q, q dividing p exactly."""
    p = [Fraction(c) for c in p]
    q = [Fraction(c) for c in q]
    out = [Fraction(0)] * (len(p) - len(q) + 1)
    for k in range(len(out) - 1, -1, -1):
        out[k] = p[k + len(q) - 1] / q[-1]
        for j, c in enumerate(q):
            p[k + j] -= out[k] * c
    assert not any(p), "inexact polynomial division"
    return _trim(out)


def _squarefree(p):
    """Squarefree integer polynomial with the same distinct roots as p (p != 0)."""
    p = _to_int(p)
    if len(p) <= 2:
        return p
    g = _int_gcd(p, _deriv(p))
    if len(g) <= 1:
        return p
    return _to_int(_exact_div(p, g))


# ---------------------------------------------------------------------------
# Exact real-root isolation in [0, 1].
# ---------------------------------------------------------------------------

def _taylor1(a):
    """Coefficients of a(x + 1)."""
    a = list(a)
    n = len(a) - 1
    for i in range(n):
        for j in range(n - 1, i - 1, -1):
            a[j] += a[j + 1]
    return a


def _variations(a):
    s = 0
    last = 0
    for c in a:
        if c:
            sg = 1 if c > 0 else -1
            if last and sg != last:
                s += 1
            last = sg
    return s


def _sign_at(p, m, k):
    """Sign of the integer polynomial p at m / 2**k, exactly."""
    n = len(p) - 1
    v = 0
    for i in range(n, -1, -1):
        v = v * m + (p[i] << (k * (n - i)))
    return (v > 0) - (v < 0)


@dataclass
class _Root:
    lo: Fraction     # isolating bracket (lo == hi for an exact dyadic root)
    hi: Fraction

    @property
    def u(self):
        return (self.lo + self.hi) / 2


def _roots01(p):
    """Distinct real roots of p (Fraction/int coefficients, not identically 0) in [0, 1]."""
    q = _squarefree(p)
    if len(q) <= 1:
        return []
    roots = []
    # Deflate exact roots at the ends so that every isolating bracket below
    # has non-zero signs at both ends (q is squarefree: each is simple).
    if q[0] == 0:
        roots.append(_Root(Fraction(0), Fraction(0)))
        q = q[1:]
    if sum(q) == 0:
        roots.append(_Root(Fraction(1), Fraction(1)))
        q = _to_int(_exact_div(q, [-1, 1]))
    if len(q) <= 1:
        return roots
    n = len(q) - 1
    found = []                       # (c, k, exact): interval [c/2^k, (c+1)/2^k] or point
    stack = [(q, 0, 0)]
    while stack:
        f, c, k = stack.pop()
        v = _variations(_taylor1(list(reversed(f))))
        if v == 0:
            continue
        if v == 1:
            found.append((c, k, False))
            continue
        if k > 400:
            raise RuntimeError("root isolation did not terminate")
        left = [f[i] << (n - i) for i in range(n + 1)]    # 2^n f(x/2)
        if sum(left) == 0:                               # f(1/2) == 0
            found.append((2 * c + 1, k + 1, True))
        right = _taylor1(left)                           # 2^n f((x+1)/2)
        stack.append((left, 2 * c, k + 1))
        stack.append((right, 2 * c + 1, k + 1))
    for c, k, exact in found:
        if exact:
            x = Fraction(c, 2 ** k)
            roots.append(_Root(x, x))
            continue
        # bisection on the original polynomial with exact signs
        lo, hi = c, c + 1
        slo = _sign_at(q, lo, k)
        if slo == 0:
            # lo is an exact root found as an earlier midpoint; the sign just
            # right of a simple root is the sign of the derivative there
            slo = _sign_at(_deriv(q), lo, k)
        while k < ROOT_BITS:
            lo, hi, k = 2 * lo, 2 * hi, k + 1
            mid = lo + 1
            sm = _sign_at(q, mid, k)
            if sm == 0:
                lo = hi = mid
                break
            if sm == slo:
                lo = mid
            else:
                hi = mid
        roots.append(_Root(Fraction(lo, 2 ** k), Fraction(hi, 2 ** k)))
    roots.sort(key=lambda r: r.lo)
    return roots


def _pieces(f, want, brackets=False):
    """Closed pieces of {u in [0,1] : sign(f(u)) in want} (want = {0,1} or {0,-1}).

    Returns a list of (u_lo, u_hi, lo_is_root, hi_is_root), with brackets=True
    also the ends' isolating brackets (_Root; lo == hi at 0, 1 and exact roots).
    A root of f that is isolated in the set gives a point piece.  Exact: signs
    are evaluated at rational points strictly between the isolating brackets.
    """
    if not f:
        whole = (Fraction(0), Fraction(1), True, True)
        return [whole + (_Root(Fraction(0), Fraction(0)), _Root(Fraction(1), Fraction(1)))] if brackets else [whole]
    roots = _roots01(f)
    # nodes: 0, roots..., 1 with their brackets
    nodes = []
    if not roots or roots[0].hi > 0:
        nodes.append((_Root(Fraction(0), Fraction(0)), False))
    nodes += [(r, True) for r in roots]
    if roots == [] or roots[-1].lo < 1:
        nodes.append((_Root(Fraction(1), Fraction(1)), False))

    def sgn(x):
        v = _eval(f, x)
        return (v > 0) - (v < 0)

    node_in = []
    for r, is_root in nodes:
        node_in.append(True if is_root else (sgn(r.lo) in want))
    gap_in = []
    for i in range(len(nodes) - 1):
        x = (nodes[i][0].hi + nodes[i + 1][0].lo) / 2
        gap_in.append(sgn(x) in want)
    pieces = []
    i = 0
    while i < len(nodes):
        if not node_in[i]:
            i += 1
            continue
        j = i
        while j < len(gap_in) and gap_in[j]:
            j += 1
        piece = (nodes[i][0].u, nodes[j][0].u, nodes[i][1], nodes[j][1])
        pieces.append(piece + (nodes[i][0], nodes[j][0]) if brackets else piece)
        i = j + 1
    return pieces


def _t_at_root(f, root, PE, QE):
    """t = P/Q at a root of f (N), its isolating bracket halved by exact bisection until t at
    both ends agrees to 10^-(WORK_DPS // 2) relative: next to a ray that lies within rounding of
    a disc's plane, t(u) can change by 1e32 per unit of u, so the root's 2^-ROOT_BITS (about
    1e-34) alone would leave t wrong in its second digit.  None where Q vanishes at either end."""
    lo, hi = root.lo, root.hi
    tol = mpmath.mpf(10) ** (-(WORK_DPS // 2))
    slo = _sign_frac(f, lo)
    for _ in range(400):
        qa, qb = QE(lo), QE(hi)
        if qa == 0 or qb == 0:
            return None
        ta, tb = _mpf(PE(lo) / qa), _mpf(PE(hi) / qb)
        if abs(ta - tb) <= tol * (1 + abs(ta)) or lo == hi:
            break
        mid = (lo + hi) / 2
        sm = _sign_frac(f, mid)
        if sm == 0:
            lo = hi = mid
        elif sm == slo:
            lo = mid
        else:
            hi = mid
    q = QE((lo + hi) / 2)
    return None if q == 0 else _mpf(PE((lo + hi) / 2) / q)


def _sign_frac(f, x):
    v = _eval(f, x)
    return (v > 0) - (v < 0)


def _signs_on(f, lo, hi):
    """The set of signs of f's Bernstein coefficients on [lo, hi] (exact): {1} or {-1} proves f
    of that sign throughout."""
    w = hi - lo
    # f(lo + w s) in the power basis of s (Taylor shift), then to Bernstein coefficients.
    n = len(f) - 1
    a = [Fraction(0)] * (n + 1)
    for i, c in enumerate(f):
        for j in range(i + 1):
            a[j] += c * math.comb(i, j) * lo ** (i - j) * w ** j
    signs = set()
    for k in range(n + 1):
        b = sum(Fraction(math.comb(k, i), math.comb(n, i)) * a[i] for i in range(k + 1))
        signs.add((b > 0) - (b < 0))
    return signs


def _sign_at_root(f, g, root, max_halvings=4000):
    """The exact sign of f at the root of g that root isolates (g's squarefree part changes sign
    across the bracket, or lo == hi): the bracket is halved until f's Bernstein coefficients on it
    share one sign. 0 where f vanishes there too (f and g share the root). A root approximated to
    2**-ROOT_BITS does not settle it where f's sign changes within that of the root: a ball of
    radius 3e-49 about the curve's point on the line (D > 0 only within 1e-49 of the root)."""
    lo, hi = root.lo, root.hi
    if lo == hi:
        return _sign_frac(f, lo)
    h = _int_gcd(f, g)
    if len(h) > 1:
        sh_lo, sh_hi = _sign_frac(h, lo), _sign_frac(h, hi)
        if sh_lo == 0 or sh_hi == 0 or sh_lo != sh_hi:
            return 0  # a common root of f and g in the bracket (g's is the only one there)
    q = _squarefree(g)
    slo = _sign_frac(q, lo)
    for _ in range(max_halvings):
        signs = _signs_on(f, lo, hi)
        if len(signs) == 1 and 0 not in signs:
            return signs.pop()
        mid = (lo + hi) / 2
        sm = _sign_frac(q, mid)
        if sm == 0:
            return _sign_frac(f, mid)
        if sm == slo:
            lo = mid
        else:
            hi = mid
    raise ArithmeticError("the sign at the root did not settle")


# ---------------------------------------------------------------------------
# Input handling.
# ---------------------------------------------------------------------------

def to_fraction(x):
    """Exact rational value of a float (or int/Fraction/str)."""
    if isinstance(x, Fraction):
        return x
    if isinstance(x, str):
        return Fraction(x)
    if isinstance(x, int):
        return Fraction(x)
    x = float(x)
    if not math.isfinite(x):
        raise ValueError("non-finite value where a finite one is needed")
    return Fraction(x)


def _scale_fraction(s):
    # A float radius scale such as 0.9999 is meant as the decimal it prints as.
    if isinstance(s, float):
        return Fraction(repr(s))
    return to_fraction(s)


def _mpf(x):
    if isinstance(x, Fraction):
        return mpmath.mpf(x.numerator) / x.denominator
    return mpmath.mpf(x)


@dataclass
class Crossing:
    t: object          # mpmath mpf
    entering: bool
    u: object          # u of the piece end that produced it (mpf)
    tag: str = ""      # "" or "cap0"/"cap1" (disc end face) or "chord"

    def __float__(self):
        return float(self.t)


@dataclass
class Analysis:
    """Exact crossings of one ray line with one solid (unclipped)."""
    intervals: list                # [(t_in, t_out)] merged, sorted (mpf)
    ends: list                     # [((t,u,tag), (t,u,tag))] per interval
    tmin: object                   # mpf (may be -inf)
    tmax: object                   # mpf (may be inf)
    dnorm: object                  # |d| (mpf)
    max_radius: object             # max control radius after scaling (mpf)
    cap_t: list = field(default_factory=list)   # t of the end planes (disc), mpf
    rim: list = field(default_factory=list)     # [(u, t)] where the ray meets a disc rim (disc)

    def crossing_list(self, caps="closed"):
        out = []
        for (a, b) in self.ends:
            for (t, u, tag), ent in ((a, True), (b, False)):
                if caps == "open" and tag in ("cap0", "cap1"):
                    continue
                out.append(Crossing(t, ent, u, tag))
        out.sort(key=lambda c: (c.t, not c.entering))
        return out

    def first(self, caps="closed"):
        for c in self.crossing_list(caps):
            if c.t >= self.tmin:
                return c if c.t <= self.tmax else None
        return None

    def any(self):
        return any(b >= self.tmin and a <= self.tmax for a, b in self.intervals)

    def all(self, caps="closed"):
        return [c for c in self.crossing_list(caps) if self.tmin <= c.t <= self.tmax]

    def inside(self, t, strict=False):
        """Is ray parameter t inside the solid (interior if strict)?"""
        for a, b in self.intervals:
            if (a < t < b) if strict else (a <= t <= b):
                return True
        return False


def _parse(seg, ray, radius_scale):
    seg = [[to_fraction(x) for x in row] for row in seg]
    if len(seg) != 4 or any(len(r) != 4 for r in seg):
        raise ValueError("segment must be 4 control points of (x, y, z, radius)")
    ray = list(ray)
    if len(ray) != 8:
        raise ValueError("ray must be (ox, oy, oz, tmin, dx, dy, dz, tmax)")
    o = [to_fraction(ray[i]) for i in range(3)]
    d = [to_fraction(ray[i]) for i in (4, 5, 6)]
    if not any(d):
        raise ValueError("ray direction is zero")
    tmin = float(ray[3])
    tmax = float(ray[7])
    if math.isnan(tmin) or math.isnan(tmax):
        raise ValueError("NaN tmin/tmax")
    s = _scale_fraction(radius_scale)
    P = [_bernstein(*[seg[i][k] for i in range(4)]) for k in range(3)]
    R = _bernstein(*[s * seg[i][3] for i in range(4)])
    maxR = max(s * seg[i][3] for i in range(4))
    return P, R, o, d, tmin, tmax, maxR


class _Ev:
    """Evaluate a rational polynomial exactly at a Fraction."""
    __slots__ = ("p",)

    def __init__(self, p):
        self.p = [Fraction(c) for c in p]

    def __call__(self, x):
        return _eval(self.p, x)


def _merge(raw):
    """raw: [((t_in,u,tag), (t_out,u,tag))] -> merged, sorted."""
    raw = sorted(raw, key=lambda e: e[0][0])
    out = []
    for a, b in raw:
        if out and a[0] <= out[-1][1][0]:
            if b[0] > out[-1][1][0]:
                out[-1] = (out[-1][0], b)
        else:
            out.append((a, b))
    return out


def _better(new, old, smaller):
    """Pick the extreme candidate; on a (near-)tie prefer a non-cap end so that
    open caps only remove crossings that are on the end face alone."""
    if old is None:
        return True
    tol = mpmath.mpf(10) ** (-(WORK_DPS // 2)) * (1 + abs(old[0]))
    if abs(new[0] - old[0]) <= tol:
        return old[2].startswith("cap") and not new[2].startswith("cap")
    return new[0] < old[0] if smaller else new[0] > old[0]


def _ball_chord(b, D, a, u, tag=""):
    """Chord of ball u: D clamped at 0 (D is exact; tiny negatives only at roots)."""
    Dm = _mpf(D) if D > 0 else mpmath.mpf(0)
    sq = mpmath.sqrt(Dm)
    bm = _mpf(b)
    am = _mpf(a)
    um = _mpf(u)
    return ((bm - sq) / am, um, tag), ((bm + sq) / am, um, tag)


def _round(P, R, o, d):
    a = sum(x * x for x in d)
    w = [_sub(P[k], [o[k]]) for k in range(3)]
    b = _dot([[x] for x in d], w)
    c = _sub(_dot(w, w), _mul(R, R))
    D = _sub(_mul(b, b), _scale(c, a))
    db = _deriv(b)
    dD = _deriv(D)
    E = _sub(_scale(_mul(_mul(db, db), D), 4), _mul(dD, dD))
    if E:
        cands = [r.u for r in _roots01(E)]
    elif db:
        # E == 0: on each region lo or hi is constant, the other is 2b/a - const
        cands = [r.u for r in _roots01(db)]
    else:
        cands = []
    bE, DE = _Ev(b), _Ev(D)
    raw = []
    for (u0, u1, r0, r1) in _pieces(D, {0, 1}):
        best_lo = best_hi = None
        pts = [(u0, r0), (u1, r1)] + [(u, False) for u in cands
                                      if u0 - _SAME_U <= u <= u1 + _SAME_U]
        for u, is_root in pts:
            Dv = 0 if is_root else DE(u)
            lo, hi = _ball_chord(bE(u), Dv, a, u)
            if _better(lo, best_lo, True):
                best_lo = lo
            if _better(hi, best_hi, False):
                best_hi = hi
        raw.append((best_lo, best_hi))
    return raw, [], []


def _disc(P, R, o, d, tangent_zero):
    dp = [_deriv(x) for x in P]
    if not any(dp):
        # all four points equal: no normal plane anywhere; every u is the
        # "P and Q vanish together" case, i.e. the ball chord: the round solid
        return _round(P, R, o, d)
    if tangent_zero == "limit":
        g = []
        for comp in dp:
            g = _int_gcd(g, comp) if (g or comp) else []
        if len(g) > 1:
            dp = [_exact_div(comp, g) if comp else [] for comp in dp]
    elif tangent_zero != "ball":
        raise ValueError("tangent_zero must be 'limit' or 'ball'")
    a = sum(x * x for x in d)
    w = [_sub(P[k], [o[k]]) for k in range(3)]
    Pp = _dot(w, dp)                       # P(u) = (p - o).p'
    Qp = _dot([[x] for x in d], dp)        # Q(u) = d.p'
    # N = |P d - Q (p - o)|^2 - r^2 Q^2
    vec = [_sub(_scale(Pp, d[k]), _mul(Qp, w[k])) for k in range(3)]
    N = _sub(_dot(vec, vec), _mul(_mul(R, R), _mul(Qp, Qp)))
    W = _sub(_mul(_deriv(Pp), Qp), _mul(Pp, _deriv(Qp)))
    b = _dot([[x] for x in d], w)
    c = _sub(_dot(w, w), _mul(R, R))
    D = _sub(_mul(b, b), _scale(c, a))
    PE, QE, NE, bE, DE = _Ev(Pp), _Ev(Qp), _Ev(N), _Ev(b), _Ev(D)
    G = _int_gcd(Pp, Qp)
    common_roots = _roots01(G) if len(G) > 1 else []
    common = [r.u for r in common_roots]
    wroots = [r.u for r in _roots01(W)] if W else []

    def near_common(u):
        return any(abs(u - x) <= _SAME_U for x in common)

    raw = []
    for (u0, u1, r0, r1, b0, b1) in _pieces(N, {0, -1}, brackets=True):
        best_lo = best_hi = None
        pts = [(u0, "end", b0 if r0 else None), (u1, "end", b1 if r1 else None)]
        pts += [(u, "w", None) for u in wroots if u0 - _SAME_U <= u <= u1 + _SAME_U]
        point_piece = (u1 - u0) <= _SAME_U
        for u, kind, bracket in pts:
            if point_piece and near_common(u):
                continue          # t = P/Q has no meaning in an isolated chord
            q = QE(u)
            if q == 0:
                continue          # exactly a common root: covered by the chord
            t = _mpf(PE(u) / q)
            if bracket is not None and bracket.lo != bracket.hi:
                tr = _t_at_root(N, bracket, PE, QE)
                if tr is not None:
                    t = tr
            tag = ""
            if kind == "end" and u in (0, 1) and NE(u) < 0:
                tag = "cap0" if u == 0 else "cap1"
            cand = (t, _mpf(u), tag)
            if _better(cand, best_lo, True):
                best_lo = cand
            if _better(cand, best_hi, False):
                best_hi = cand
        for root in common_roots:
            u = root.u
            if u0 - _SAME_U <= u <= u1 + _SAME_U:
                Dv = DE(u)
                if Dv < 0 and not point_piece:
                    Dv = 0
                if Dv < 0 and _sign_at_root(D, G, root) >= 0:
                    Dv = 0  # the chord at the exact root is a point here, or shorter than its bracket
                if Dv < 0:
                    continue
                lo, hi = _ball_chord(bE(u), Dv, a, u, "chord")
                if _better(lo, best_lo, True):
                    best_lo = lo
                if _better(hi, best_hi, False):
                    best_hi = hi
        if best_lo is not None:
            raw.append((best_lo, best_hi))
    # end planes (for the open-caps judging) and rim crossings (for sampling)
    cap_t = []
    for u in (Fraction(0), Fraction(1)):
        q = QE(u)
        if q != 0:
            cap_t.append(_mpf(PE(u) / q))
    rim = []
    if N:
        for r in _roots01(N):
            q = QE(r.u)
            if q != 0 and not near_common(r.u):
                rim.append((_mpf(r.u), _mpf(PE(r.u) / q)))
    return raw, cap_t, rim


def analyze(seg, ray, solid="round", radius_scale=1, tangent_zero="limit"):
    """Exact crossing structure of ray line and solid ("round" or "disc")."""
    P, R, o, d, tmin, tmax, maxR = _parse(seg, ray, radius_scale)
    with mp.workdps(WORK_DPS):
        if solid == "round":
            raw, cap_t, rim = _round(P, R, o, d)
        elif solid == "disc":
            raw, cap_t, rim = _disc(P, R, o, d, tangent_zero)
        else:
            raise ValueError("solid must be 'round' or 'disc'")
        ends = _merge(raw)
        dn = mpmath.sqrt(_mpf(sum(x * x for x in d)))
        return Analysis(
            intervals=[(a[0], b[0]) for a, b in ends],
            ends=ends,
            tmin=mpmath.mpf(tmin),
            tmax=mpmath.mpf(tmax),
            dnorm=dn,
            max_radius=_mpf(maxR),
            cap_t=cap_t,
            rim=rim,
        )


def _check_caps(solid, caps):
    if caps not in ("closed", "open"):
        raise ValueError("caps must be 'closed' or 'open'")
    return caps if solid == "disc" else "closed"


def crossings(seg, ray, solid="round", caps="closed", radius_scale=1, tangent_zero="limit"):
    """Sorted merged t-intervals [(t_in, t_out), ...] of the ray line with the solid.

    Not clipped to [tmin, tmax]; caps do not change the intervals."""
    _check_caps(solid, caps)
    return analyze(seg, ray, solid, radius_scale, tangent_zero).intervals


def crossing_list(seg, ray, solid="round", caps="closed", radius_scale=1, tangent_zero="limit"):
    caps = _check_caps(solid, caps)
    return analyze(seg, ray, solid, radius_scale, tangent_zero).crossing_list(caps)


def first_crossing(seg, ray, solid="round", caps="closed", radius_scale=1, tangent_zero="limit"):
    """First crossing at or after tmin (the exit if tmin is inside), None if none <= tmax."""
    caps = _check_caps(solid, caps)
    return analyze(seg, ray, solid, radius_scale, tangent_zero).first(caps)


def any_hit(seg, ray, solid="round", caps="closed", radius_scale=1, tangent_zero="limit"):
    """Does some t in [tmin, tmax] lie inside the solid?"""
    _check_caps(solid, caps)
    return analyze(seg, ray, solid, radius_scale, tangent_zero).any()


def all_crossings(seg, ray, solid="round", caps="closed", radius_scale=1, tangent_zero="limit"):
    """Crossings with tmin <= t <= tmax, sorted (open caps: end-face crossings removed)."""
    caps = _check_caps(solid, caps)
    return analyze(seg, ray, solid, radius_scale, tangent_zero).all(caps)


def tangent_zeros(seg):
    """u in [0, 1] where p'(u) = 0 (sorted floats); None if p' is identically 0.

    Only there do the two readings of a degenerate normal plane (tangent_zero
    = "limit" / "ball") differ."""
    s = [[to_fraction(x) for x in row] for row in seg]
    dp = [_deriv(_bernstein(*[s[i][k] for i in range(4)])) for k in range(3)]
    if not any(dp):
        return None
    g = []
    for comp in dp:
        g = _int_gcd(g, comp) if (g or comp) else []
    if len(g) <= 1:
        return []
    return [float(r.u) for r in _roots01(g)]
