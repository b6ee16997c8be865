"""Property tests: the library against the exact reference (reference.py).

How a library answer is judged (SOLIDS.md, "What exact is judged by")
---------------------------------------------------------------------
For one segment and ray let I_e, I_s, I_g be the exact t-sets (unions of
closed intervals) of the solid with the radius scaled by 1, 1-1e-4 (shrunk)
and 1+1e-4 (grown), tol = 1e-4 * max(control radius) in space and
tol_t = tol / |d| in t.  A library may round its way to the answer of any
solid S_k with a radius scale k in [1-1e-4, 1+1e-4]; the checks below never
fail such a library, and they are as tight as that allows:

* The *shell* is I_g minus the interior of I_s.  Every crossing of every S_k
  lies in it (a crossing of S_k is in I_k ⊆ I_g and not inside I_s ⊆ I_k).
  So every reported t must lie within tol_t of the shell.
* A shell component C is *forced* when one side of it is outside I_g and the
  other inside I_s: each S_k then has a crossing in C (its t-set goes from
  out to in across C).  With open caps C must also be free of the end-plane
  t-values (an end-face crossing of S_k is removed, and it always sits at the
  end plane's t).  A forced component inside [tmin + tol_t, tmax - tol_t]:
    - "all" must report a crossing within tol_t of C, with the right
      `entering` when it reports exactly one there;
    - "first" must report a hit, no later than C's end + tol_t for the first
      such C (the first crossing of every S_k is at or before it);
    - "any" must be True.
  An exit and the next entry that lie within tol_t of each other (a gap of
  the t-set narrower than the t tolerance, as where a ray passes within 1e-17
  of a point shared by two end faces) are not forced: merging across such a
  gap is within the tolerance of every S_k's answer.
* Well-conditioned crossings: if an exact crossing c lies in a forced,
  in-range component C with both ends of C within tol of c (so every S_k's
  crossing there is within tol of c), the library must give |t - c| * |d|
  <= tol: "all" must report such a t; "first" must when C is the first shell
  component at or after tmin.  This is the strict t rule of SOLIDS.md.
* "any": True if I_s meets [tmin + tol_t, tmax - tol_t] (closed caps; with
  open caps "any" may mean "a crossing" or "a point inside", so only the
  forced-component rule applies); False if I_g does not meet
  [tmin - tol_t, tmax + tol_t] (no false hit).
* "first" with closed caps: `entering` must be True if tmin is outside I_g
  and False if tmin is strictly inside I_s.  u must be in [0, 1] and the
  normal of unit length for every reported hit.

The tmin/tmax margins of tol_t are the same tolerance as the radius margin,
applied to the ends of the ray: a crossing within tol_t of tmin may or may not
be counted.

Degenerate tangents: where p'(u) = 0 inside the segment, the disc solid is
judged against both readings of SOLIDS.md (limit plane or whole ball, see
reference.py) and passes if it matches either.

The number of examples per strategy is HAIRLINE_EXAMPLES (default 40);
HAIRLINE_NO_SHRINK=1 skips hypothesis' shrinking of failures (minutes each).
With CI set the examples are derandomized (fixed) unless HAIRLINE_RANDOM is set.
"""

from __future__ import annotations

import functools
import math
import os

import mpmath
import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, assume, given, settings
from hypothesis import strategies as st

import reference as R
import strategies as S

hairline = pytest.importorskip("hairline")

INF = math.inf
SHRINK = "0.9999"
GROW = "1.0001"
MODES = [("round", "closed"), ("disc", "closed"), ("disc", "open")]
EXAMPLES = int(os.environ.get("HAIRLINE_EXAMPLES", "40"))
SETTINGS = dict(
    max_examples=EXAMPLES,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                           HealthCheck.filter_too_much],
)
if os.environ.get("CI") and not os.environ.get("HAIRLINE_RANDOM"):
    # CI runs a fixed set of examples (a verdict that does not change from run
    # to run); developers' runs explore new ones (set HAIRLINE_RANDOM in CI to)
    SETTINGS["derandomize"] = True
if os.environ.get("HAIRLINE_NO_SHRINK"):
    # shrinking a failure takes minutes per strategy; skip it for a quick verdict
    SETTINGS["phases"] = [Phase.explicit, Phase.reuse, Phase.generate]


def literal(seg, ray):
    """The case as Python literals, exact (repr of float64 round-trips)."""
    def f(x):
        x = float(x)
        if math.isinf(x):
            return "math.inf" if x > 0 else "-math.inf"
        return repr(x)
    s = ",\n       ".join("[" + ", ".join(f(x) for x in row) + "]" for row in np.asarray(seg))
    return f"seg = [{s}]\nray = [{', '.join(f(x) for x in ray)}]"


# ---------------------------------------------------------------------------
# The judge.
# ---------------------------------------------------------------------------

class Comp:
    """A shell component [lo, hi]; each side is 'out' (outside I_g) or 'in' (inside I_s)."""
    __slots__ = ("lo", "hi", "left", "right")

    def __init__(self, lo, hi, left, right):
        self.lo, self.hi, self.left, self.right = lo, hi, left, right

    @property
    def forced(self):
        return self.left != self.right

    @property
    def entering(self):
        return self.left == "out"

    def __repr__(self):
        return f"[{float(self.lo)!r}, {float(self.hi)!r}]({self.left}->{self.right})"


def shell(grown, shrunk):
    comps = []
    for a, b in grown:
        cur, left = a, "out"
        for c, d in shrunk:
            if d <= c or d < a or c > b:      # point intervals have no interior
                continue
            comps.append(Comp(cur, max(cur, c), left, "in"))
            cur, left = max(cur, d), "in"
        comps.append(Comp(cur, max(cur, b), left, "out"))
    return comps


@functools.lru_cache(maxsize=64)
def _analyze(seg, ray, solid, scale, variant):
    # disc closed and disc open share the analysis (caps only filter crossings)
    return R.analyze(seg, ray, solid, scale, variant)


def analyses(seg, ray, solid, variant):
    key = (tuple(map(float, np.ravel(seg))), tuple(map(float, ray)))
    seg_t = tuple(key[0][i:i + 4] for i in range(0, 16, 4))
    return [_analyze(seg_t, key[1], solid, k, variant) for k in ("1", SHRINK, GROW)]


class Judge:
    def __init__(self, seg, ray, solid, caps, variant="limit"):
        self.caps = caps
        self.e, self.s, self.g = analyses(seg, ray, solid, variant)
        self.tmin, self.tmax, self.dn = self.e.tmin, self.e.tmax, self.e.dnorm
        self.tol = mpmath.mpf("1e-4") * self.e.max_radius
        self.tol_t = self.tol / self.dn
        self.comps = shell(self.g.intervals, self.s.intervals)
        self.cap_t = self.e.cap_t if caps == "open" else []
        gaps = self.sub_tolerance_gaps()
        self.forced = [c for c in self.comps
                       if c.forced and self.in_range(c) and self.cap_free(c) and id(c) not in gaps]

    def sub_tolerance_gaps(self):
        """The components of exit-entry pairs (in->out, then out->in) that span less than tol_t:
        a gap of the t-set that narrow is within the tolerance of no gap, so a library may report
        the pair or merge across it (ids of those components)."""
        out = set()
        for a, b in zip(self.comps, self.comps[1:]):
            if a.left == "in" and a.right == "out" and b.left == "out" and b.right == "in" \
                    and b.hi - a.lo <= self.tol_t:
                out.update((id(a), id(b)))
        return out

    def in_range(self, c):
        return c.lo >= self.tmin + self.tol_t and c.hi <= self.tmax - self.tol_t

    def cap_free(self, c):
        return not any(c.lo - self.tol_t <= t <= c.hi + self.tol_t for t in self.cap_t)

    def near(self, t):
        return [c for c in self.comps if c.lo - self.tol_t <= t <= c.hi + self.tol_t]

    def describe(self):
        return (f"exact={R_str(self.e.intervals)} shrunk={R_str(self.s.intervals)} "
                f"grown={R_str(self.g.intervals)} shell={self.comps} forced={self.forced} "
                f"tol_t={float(self.tol_t):.3g} tmin={float(self.tmin)!r} tmax={float(self.tmax)!r}")

    # -- per-hit checks -----------------------------------------------------
    def _hit_basics(self, t, u, n, what):
        errs = []
        if not (self.tmin - self.tol_t <= t <= self.tmax + self.tol_t):
            errs.append(f"{what}: t={t!r} outside [tmin, tmax]")
        if not self.near(t):
            errs.append(f"{what}: t={t!r} is not near a crossing of any solid between shrunk and grown")
        if not (0.0 <= u <= 1.0):
            errs.append(f"{what}: u={u!r} outside [0, 1]")
        nl = float(np.linalg.norm(n))
        if not (abs(nl - 1.0) <= 1e-6):
            errs.append(f"{what}: |normal|={nl!r}")
        return errs

    @staticmethod
    def _within(an, t, tol):
        """Some point of the t-set within tol of t."""
        return any(a <= t + tol and b >= t - tol for a, b in an.intervals)

    @staticmethod
    def _inside_by(an, t, tol):
        """t inside the t-set with a margin of tol on both sides."""
        return any(a < t - tol and t + tol < b for a, b in an.intervals)

    def check_first(self, t, u, n, entering):
        errs = []
        cstar = self.forced[0] if self.forced else None
        if not math.isfinite(t):
            if cstar is not None:
                errs.append(f"first: miss, but every solid between shrunk and grown crosses in {cstar}")
            return errs
        errs += self._hit_basics(t, u, n, "first")
        if cstar is not None and t > cstar.hi + self.tol_t:
            errs.append(f"first: t={t!r} is after {cstar}, which every solid crosses")
        if self.caps == "closed":
            # As for the ends of the ray everywhere here, a crossing within tol_t of tmin may or
            # may not be counted (double rounding cannot place the origin on a flat cap to better),
            # so tmin must be clear of the solids by tol_t for `entering` to be determined.
            if not self._within(self.g, self.tmin, self.tol_t) and not entering:
                errs.append(f"first: entering=False though tmin is outside the grown solid")
            if self._inside_by(self.s, self.tmin, self.tol_t) and entering:
                errs.append(f"first: entering=True though tmin is inside the shrunk solid")
        near = self.near(t)
        if len(near) == 1 and near[0] in self.forced and bool(entering) != near[0].entering:
            errs.append(f"first: entering={bool(entering)} but {near[0]} is crossed the other way")
        ce = self.e.first(self.caps)
        if ce is not None and cstar is not None and cstar.lo <= ce.t <= cstar.hi:
            before = [c for c in self.comps
                      if c is not cstar and c.hi >= self.tmin - self.tol_t and c.lo < cstar.lo]
            spread = max(ce.t - cstar.lo, cstar.hi - ce.t) * self.dn
            if not before and spread <= self.tol and abs(t - ce.t) * self.dn > self.tol:
                errs.append(f"first: t={t!r} but the well-conditioned exact first crossing is "
                            f"{float(ce.t)!r} (|dt|*|d|={float(abs(t - ce.t) * self.dn):.3g} > tol)")
        return errs

    def check_any(self, hit):
        errs = []
        lo, hi = self.tmin + self.tol_t, self.tmax - self.tol_t
        if self.caps == "closed":
            must = any(b >= lo and a <= hi for a, b in self.s.intervals) if lo <= hi else False
        else:
            must = bool(self.forced)
        lo, hi = self.tmin - self.tol_t, self.tmax + self.tol_t
        may = any(b >= lo and a <= hi for a, b in self.g.intervals)
        if must and not hit:
            errs.append("any: False, but the shrunk solid meets [tmin, tmax]")
        if hit and not may:
            errs.append("any: True, but the grown solid does not meet [tmin, tmax]")
        return errs

    def check_all(self, ts, us, ns, ents):
        errs = []
        if any(ts[i] > ts[i + 1] for i in range(len(ts) - 1)):
            errs.append(f"all: not sorted: {list(ts)}")
        for k, t in enumerate(ts):
            if not math.isfinite(t):
                errs.append(f"all: non-finite t={t!r}")
                continue
            errs += self._hit_basics(t, us[k], ns[k], f"all[{k}]")
        for c in self.forced:
            idx = [k for k, t in enumerate(ts) if c.lo - self.tol_t <= t <= c.hi + self.tol_t]
            if not idx:
                errs.append(f"all: no crossing reported in {c}, which every solid crosses")
            elif len(idx) == 1 and self.near(ts[idx[0]]) == [c] and bool(ents[idx[0]]) != c.entering:
                errs.append(f"all: t={ts[idx[0]]!r} entering={bool(ents[idx[0]])}, but {c} is crossed the other way")
        for ce in self.e.all(self.caps):
            for c in self.forced:
                if c.lo <= ce.t <= c.hi and max(ce.t - c.lo, c.hi - ce.t) * self.dn <= self.tol:
                    if not any(abs(t - ce.t) * self.dn <= self.tol for t in ts):
                        errs.append(f"all: well-conditioned exact crossing {float(ce.t)!r} not reported within tol")
        return errs


def R_str(iv):
    return "[" + ", ".join(f"({float(a)!r}, {float(b)!r})" for a, b in iv) + "]"


def variants(seg, solid):
    if solid == "disc":
        z = R.tangent_zeros(seg)
        if z:            # None (p' == 0 everywhere) gives the balls either way
            return ["limit", "ball"]
    return ["limit"]


def run_library(seg, ray, solid, caps):
    curves = np.asarray(seg, float)[None]
    rays = np.asarray(ray, float)[None]
    first = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query="first")
    anyh = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query="any")
    allc = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query="all")
    a, b = int(allc.offsets[0]), int(allc.offsets[1])
    return dict(
        first=(float(first.t[0]), float(first.u[0]), np.asarray(first.normal[0], float),
               bool(first.entering[0])),
        any=bool(np.asarray(anyh)[0]),
        all=([float(x) for x in allc.t[a:b]], [float(x) for x in allc.u[a:b]],
             [np.asarray(x, float) for x in allc.normal[a:b]], [bool(x) for x in allc.entering[a:b]]),
        offsets=list(np.asarray(allc.offsets)),
    )


def judge_case(seg, ray, modes=MODES):
    """All complaints about the library on this case (empty list: it passes)."""
    problems = []
    for solid, caps in modes:
        try:
            lib = run_library(seg, ray, solid, caps)
        except Exception as exc:           # a valid input must not raise
            problems.append(f"{solid}/{caps}: library raised {exc!r}")
            continue
        if len(lib["offsets"]) != 2 or lib["offsets"][0] != 0:
            problems.append(f"{solid}/{caps}: bad offsets {lib['offsets']}")
            continue
        per_variant = []
        for var in variants(seg, solid):
            j = Judge(seg, ray, solid, caps, var)
            errs = j.check_first(*lib["first"]) + j.check_any(lib["any"]) + j.check_all(*lib["all"])
            per_variant.append((var, errs, j))
            if not errs:
                break
        if per_variant[-1][1]:
            for var, errs, j in per_variant:
                problems.append(f"{solid}/{caps} [{var}]: " + "; ".join(errs)
                                + f"\n    library: first={lib['first'][:2]} entering={lib['first'][3]} "
                                  f"any={lib['any']} all={lib['all'][0]} entering={lib['all'][3]}"
                                  f"\n    {j.describe()}")
    return problems


def assert_passes(seg, ray, modes=MODES):
    problems = judge_case(seg, ray, modes)
    assert not problems, "\n" + literal(seg, ray) + "\n" + "\n".join(problems)


# ---------------------------------------------------------------------------
# Property tests, one per strategy.
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(S.STRATEGIES))
def test_library_matches_reference(name):
    @settings(**SETTINGS)
    @given(S.STRATEGIES[name])
    def check(case):
        seg, ray = case
        assert_passes(seg, ray)

    check()


def _scaled_by_power_of_two(seg, ray, k, j):
    """seg and ray with every length (points, radii, the origin) times 2^k and the direction
    times 2^j, tmin and tmax times 2^(k - j), as t's then are: exact."""
    s = np.ldexp(np.asarray(seg, float), k)
    r = np.asarray(ray, float).copy()
    r[[0, 1, 2]] = np.ldexp(r[[0, 1, 2]], k)
    r[[4, 5, 6]] = np.ldexp(r[[4, 5, 6]], j)
    r[[3, 7]] = np.ldexp(r[[3, 7]], k - j)
    return s, r


@pytest.mark.parametrize("name", list(S.STRATEGIES))
def test_scaling_by_a_power_of_two_scales_every_answer(name):
    """A metamorphic check that needs no reference: scaling a case's lengths by 2^k (and its
    direction by 2^j) is exact, and the solvers' floors and tolerances are relative to the
    coordinates' size (the direction is normalised exactly), so every crossing's t must come out
    times 2^(k - j), bit for bit, with u, v, the normal and entering unchanged, and the any-hit
    answer the same, for each solid, for lengths from 2^-100 times up to the 2^100 that
    validation accepts. (Beyond about 2^+-120 for unit-sized cases the solvers' products of
    lengths overflow or underflow, hence that limit.)"""
    @settings(**dict(SETTINGS, max_examples=3 * EXAMPLES))
    @given(S.STRATEGIES[name], st.integers(-100, 100), st.integers(-64, 64))
    def check(case, k, j):
        seg, ray = case
        seg0, ray0 = np.asarray(seg, float)[None], np.asarray(ray, float)[None]
        seg1, ray1 = _scaled_by_power_of_two(seg0[0], ray0[0], k, j)
        assume(max(np.abs(seg1).max(), np.abs(ray1[:3]).max()) <= 2.0 ** 100)  # else refused
        seg1, ray1 = seg1[None], ray1[None]
        for solid, caps in MODES:
            kw = dict(solid=solid, caps=caps)
            a, b = (hairline.intersect_pairs(s_, r_, query="all", **kw) for s_, r_ in ((seg0, ray0), (seg1, ray1)))
            where = f"{solid}/{caps}, k = {k}, j = {j}\n" + literal(seg, ray)
            np.testing.assert_array_equal(np.asarray(b.offsets), np.asarray(a.offsets), err_msg=where)
            np.testing.assert_array_equal(np.asarray(b.t), np.ldexp(np.asarray(a.t), k - j), err_msg=where)
            for field in ("u", "v", "normal", "entering"):
                np.testing.assert_array_equal(np.asarray(getattr(b, field)), np.asarray(getattr(a, field)),
                                              err_msg=f"{field}: {where}")
            fa, fb = (hairline.intersect_pairs(s_, r_, query="first", **kw) for s_, r_ in ((seg0, ray0), (seg1, ray1)))
            np.testing.assert_array_equal(np.asarray(fb.t), np.ldexp(np.asarray(fa.t), k - j), err_msg=where)
            for field in ("u", "v", "normal", "entering"):
                np.testing.assert_array_equal(np.asarray(getattr(fb, field)), np.asarray(getattr(fa, field)),
                                              err_msg=f"first {field}: {where}")
            assert (bool(hairline.intersect_pairs(seg0, ray0, query="any", **kw)[0])
                    == bool(hairline.intersect_pairs(seg1, ray1, query="any", **kw)[0])), where

    check()


@pytest.mark.parametrize("name", list(S.STRATEGIES))
def test_a_mirror_image_has_the_mirrored_answers(name):
    """Another metamorphic check: negating one coordinate of every point, the origin and the
    direction is exact, and the ray frame is built from the chord and the direction alike in
    the mirror, so t, u and entering must come out the same, bit for bit, and each normal
    mirrored, for each solid and query. (v is left out: its zero, where -d meets the normal
    plane, turns by pi when the ray runs along the tangent, as it may end-on.)"""
    @settings(**dict(SETTINGS, max_examples=3 * EXAMPLES))
    @given(S.STRATEGIES[name], st.integers(0, 2))
    def check(case, axis):
        seg, ray = case
        seg0, ray0 = np.asarray(seg, float)[None], np.asarray(ray, float)[None]
        seg1, ray1 = seg0.copy(), ray0.copy()
        seg1[0, :, axis] *= -1.0
        ray1[0, axis] *= -1.0
        ray1[0, 4 + axis] *= -1.0
        for solid, caps in MODES:
            kw = dict(solid=solid, caps=caps)
            where = f"{solid}/{caps}, axis {axis}\n" + literal(seg, ray)
            for query in ("all", "first"):
                a, b = (hairline.intersect_pairs(s_, r_, query=query, **kw) for s_, r_ in ((seg0, ray0), (seg1, ray1)))
                if query == "all":
                    np.testing.assert_array_equal(np.asarray(b.offsets), np.asarray(a.offsets), err_msg=where)
                for field in ("t", "u", "entering"):
                    np.testing.assert_array_equal(np.asarray(getattr(b, field)), np.asarray(getattr(a, field)),
                                                  err_msg=f"{query} {field}: {where}")
                mirrored = np.asarray(b.normal).copy()
                mirrored[:, axis] *= -1.0
                np.testing.assert_array_equal(mirrored, np.asarray(a.normal), err_msg=f"{query} normal: {where}")
            assert (bool(hairline.intersect_pairs(seg0, ray0, query="any", **kw)[0])
                    == bool(hairline.intersect_pairs(seg1, ray1, query="any", **kw)[0])), where

    check()


# ---------------------------------------------------------------------------
# Fixed cases (edge cases that random search finds rarely).
# ---------------------------------------------------------------------------

ARCH = [[-1.0, 0.0, 0.0, 0.2], [-0.5, 1.0, 0.0, 0.2], [0.5, 1.0, 0.0, 0.2], [1.0, 0.0, 0.0, 0.2]]
LINE = [[0.0, 0.0, 0.0, 0.5], [1.0, 0.0, 0.0, 0.5], [2.0, 0.0, 0.0, 0.5], [3.0, 0.0, 0.0, 0.5]]
FIXED = {
    "cylinder_perpendicular": (LINE, [1.5, 5.0, 0.0, 0.0, 0.0, -1.0, 0.0, INF]),
    "along_axis_caps": (LINE, [-2.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "along_axis_from_inside": (LINE, [1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "inside_no_crossing": (LINE, [1.5, 5.0, 0.0, 4.8, 0.0, -1.0, 0.0, 5.2]),
    # ray in the normal plane of u = 1/2 only: the disc solid is that chord
    "normal_plane_chord": (ARCH, [0.0, 5.0, 0.1, 0.0, 0.0, -1.0, 0.0, INF]),
    "ball": ([[0.5, -0.2, 0.3, 0.4]] * 4, [0.0, 0.0, 0.0, 0.0, 1.0, -0.4, 0.6, INF]),
    "cusp": ([[0.0, 0.0, 0.0, 0.1], [1.0, 1.0, 0.0, 0.1], [0.0, 1.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.1]],
             [0.5, 0.75, -3.0, 0.0, 0.0, 0.0, 1.0, INF]),
    "zero_end_tangent": ([[0.0, 0.0, 0.0, 0.2], [0.0, 0.0, 0.0, 0.2], [1.0, 1.0, 0.0, 0.2],
                          [2.0, 0.0, 0.0, 0.2]], [-2.0, 0.05, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "folded_line_axis": ([[0.0, 0.0, 0.0, 0.3], [4.0, 0.0, 0.0, 0.3], [-3.0, 0.0, 0.0, 0.3],
                          [1.0, 0.0, 0.0, 0.3]], [-5.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "zero_radius_tip_through": ([[0.0, 0.0, 0.0, 0.2], [1.0, 0.0, 0.0, 0.1], [2.0, 0.0, 0.0, 0.05],
                                 [3.0, 0.0, 0.0, 0.0]], [3.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # shrunk hypothesis failures kept as regression cases
    "disc_one_interval": ([[0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.447265625, 0.25], [0.0, 0.0, 0.0, 0.25],
                           [0.0, 0.328125, 0.0, 0.25]], [0.0, 0.0, -0.447265625, 0.0, 0.0, 0.0, 1.0, INF]),
    "end_plane_chord": ([[0.0, 0.0, 0.0, 1.5], [0.0, 0.0, 0.5, 1.5], [0.0, 0.0, 0.0, 1.5],
                         [0.5, 0.0, 0.0, 1.5]], [-3.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "ball_tapered_radius": ([[0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0],
                             [0.0, 0.0, 0.0, 0.0]], [-0.9, 1.5, -2.4, 0.0, 0.3, -0.5, 0.8, INF]),
    "ball_origin_inside": ([[0.0, 0.0, 0.0, 0.5], [0.0, 0.0, 0.0, 0.5], [0.0, 0.0, 0.0, 0.5],
                            [0.0, 0.0, 0.0, 0.25]], [-0.15, 0.25, -0.4, 0.0, 0.3, -0.5, 0.8, INF]),
    "far_thin": ([[1e4 + 0.0, 2e3, -5e3, 1e-3], [1e4 + 0.3, 2e3 + 0.1, -5e3, 1e-3],
                  [1e4 + 0.6, 2e3 - 0.1, -5e3, 1e-3], [1e4 + 1.0, 2e3, -5e3, 1e-3]],
                 [0.0, 0.0, 0.0, 0.0, 1e4 + 0.5, 2e3, -5e3, INF]),
}


@pytest.mark.parametrize("name", list(FIXED))
def test_fixed_cases(name):
    seg, ray = FIXED[name]
    assert_passes(np.array(seg, float), np.array(ray, float))


# Failures found by the strategies (reduced by hand), fixed since: kept as strict regression cases.
# Explore for new ones with HAIRLINE_RANDOM=1 HAIRLINE_NO_SHRINK=1 HAIRLINE_EXAMPLES=300 (or more).
REGRESSIONS = {
    # found by strategy "grazing" with HAIRLINE_RANDOM and 1000 examples in the fourth session (the
    # ray within 3e-6 of u of the normal plane at the candidate ranges' split u = 1/2): the two
    # ranges gave s at the split point 4.5e-12 and 1e-11 apart (W / z' from restrictions 1e-4
    # wide), and the library reported an exit and an entry at the chord's centre. Piece ends at
    # split points next to a normal plane now take s from the world segment (world_disc_offset).
    "split_point_next_to_normal_plane": (
        [[-0.8435590043445012, 0.23961204192484042, -0.4037611972750542, 0.18613302268445414],
         [-0.7128411819021179, 0.1, 0.9999999999999999, 0.2],
         [0.25542403863941554, 0.0, -0.40538770802065016, 0.17233714816346313],
         [0.15712168847933428, 0.40855342388036253, 0.24907828286615996, 0.24392548840096398]],
        [-0.9723124627012432, -0.6226343487126571, -1.7287847833214876, 0.0, 0.31203932801355694, 0.420183522870573,
         0.8521016752013355, INF]),
    # found by strategy "random" with HAIRLINE_RANDOM and 1000 examples (the ray nearly in the plane
    # of the end disc at u = 0, 4e-7 off P0): the library reports the entry 0.0012707 as a point,
    # the exit 0.0014228 is missing. The discs on the one side of u = 0 sweep half of disc 0's
    # chord (from W'/z'' on, to one chord end); the library has no treatment of that one-sided
    # sweep (the chord is added only for a ray exactly in the end plane). Open since the second
    # session; fixed in the fourth: the sweep that runs into the end disc within kSweepModelWidth is
    # taken whatever W0 (add_sweep), its end at the end disc's crossing in double-double.
    "one_sided_end_sweep": (
        [[0.6, 0.0, 0.18652749144589253, 0.15204625085077314],
         [0.5657358314980283, 0.0, 0.5, 0.04537791177665075],
         [0.0, 0.016244526872575937, 0.0, 0.07775825968023631],
         [-0.39318684466005205, -1.0, 0.6754007613261424, 0.020000000000000004]],
        [0.6000004383403547, 1.2707445743046344, 0.18652749144589253, 0.0, -0.0003449476500266027, -999.9999999999407, 0.0, INF]),
    # found by strategy "thin" with HAIRLINE_RANDOM and 1000 examples (the ray passes 2e-8 from P0,
    # nearly in end disc 0's plane, r = 1.1e-3): the library reports the entry as a point and no
    # exit; the exact interval [6.916811, 6.917956] is half of disc 0's chord, as in
    # one_sided_end_sweep. Open since the second session; fixed in the fourth by the sweep of the
    # discs next to an end whose z' root lies just beyond it (add_end_sweep).
    "thin_end_disc_half_chord": (
        [[0.0, 0.44445445921920057, -0.5162708993851476, 0.0011446234234176083],
         [0.0, 0.714829025948557, 0.0, 0.0016540620841492524],
         [0.8424142223673599, -0.6245238401016703, 0.06618869399995053, 0.0010862477071773644],
         [0.023475905395006214, 0.85, -0.04963334909861605, 0.0016054219996653127]],
        [-6.916810884142602, 0.44445445921920057, -0.5162709192758935, 0.0, 1.0, 0.0, 2.8757105241182577e-09, INF]),
    # found by strategy "random" with HAIRLINE_RANDOM and 1000 examples in the fourth session (|d| =
    # 1e-3; the ray passes through P0's axis 3e-12 below end disc 0's plane, parallel to it to
    # 1e-12): the library takes disc 0's whole chord [4359.82, 4695.90] and so merges over the gap
    # the exact solid has between 4527.99 and 4591.17 (only the part of the chord on one side of
    # W'/z'' is swept by the discs next to u = 0). Fixed: the root of z' 2e-13 inside u = 0 was
    # taken for the end's; now placed from the world segment and treated as interior (the discs
    # between it and the end sweep half the chord), the sweep's end taken from the end disc's
    # crossing in double-double (end_disc_offset).
    "end_plane_chord_over_a_gap": (
        [[0.0, 0.0, -0.6900895599646399, 0.16803811506236335], [0.0, 0.0, -0.9999999999999999, 0.16803811506236335],
         [0.0, -0.9999999999999999, 1e-12, 0.16803811506236335],
         [0.0, -0.6900895599646399, 0.6118095101669594, 0.16803811506236335]],
        [3.201682291820562, 3.201682291820562, -0.6900895599678417, 0.0, -0.0007071067811865475,
         -0.0007071067811865475, 7.071067811865476e-16, INF]),
    # found by strategy "random" with HAIRLINE_RANDOM and 1000 examples (P0 == P3: a closed loop;
    # the ray passes exactly through that shared end point): the library splits the interval
    # [0.73404, 1.20752] at 1.0307139694628 / ...4808, 2e-12 apart (an exit and an entry no solid
    # has). At the start of the third session it reported an exit at 1.32739 instead. Passes since
    # the fourth session's end-root and end-crossing changes (kept strict from then on).
    "closed_loop_end_seam": (
        [[0.15248164818003884, 0.0, -0.8879208340666902, 0.15248164818003884],
         [1.0, -0.8190839698503982, 0.2, 0.15],
         [0.0, 1e-12, -0.08545281925319315, 0.12428302044081076],
         [0.15248164818003884, 0.0, -0.8879208340666902, 0.29667226369810135]],
        [0.15248164818003884, 1.030713969464808, -0.8879208340666902, 0.0, 0.0, -1.0, 0.0, INF]),
    # found by strategy "clipping" with HAIRLINE_RANDOM and 1000 examples (radius 1.01 over a
    # segment of ~1, tmin = 2.36; P0, P1, P2 in the plane z = 0, so z' ~ u^2 at u = 0, and the ray
    # runs along z 1e-7 r off end disc 0's plane): the ray is inside at tmin (exact [1.38268,
    # 3.40750]: the discs at u* = 6e-8, where W = 0, sweep disc u*'s whole chord within 2e-15 of
    # u), and the library reported an entry at 2.37953 and an exit at 3.28829 (a KNOWN_FAILURE
    # since the second session). Fixed by the local in-plane rule (disc.hpp: chords at roots of W
    # where |z'| <= kInPlaneSlope |p'|, z' taken from the world segment).
    "in_plane_sliver_next_to_flat_end": (
        [[-0.46050182968304343, -0.29831021329168367, 0.0, 1.0124068800111747],
         [0.0, 0.0, 0.0, 1.0124068800111747],
         [0.38041095555916526, -0.016890411528252103, 0.0, 1.0124068800111747],
         [-0.33761539661639306, 0.20322139496022562, 0.48554342862110556, 1.0124068800111747]],
        [-0.46050170899473847, -0.29831021329168367, -2.3950907052228136, 2.364556619899134, 0.0, 0.0, 1.0, INF]),
    # found by strategy "thin" with HAIRLINE_RANDOM (the ray in the plane z = P0.z, through the end
    # ball at u = 0): E of the round solid (and the disc's stationarity polynomial) had a near-root
    # 3e-14 outside u = 0 and its one bracketed root at 0.7 of the piece; Newton from next to 0
    # stepped to the outside root by less than the tolerance and took it for convergence, and the
    # entry came out 4e-4 late (round and disc) or not at all (disc, open caps).
    "newton_left_the_bracket": (
        [[0.0, 0.0, 0.3519700518850273, 0.0009346217763911716], [0.0, -0.329534908427063, 0.0, 0.0009346217763911716],
         [0.3505132219616043, -0.12359962144692438, 0.0, 0.0009346217763911716],
         [0.3519700518850273, 0.0, -0.8270214730953676, 0.0009346217763911716]],
        [-0.7688836836556716, -0.8929730077652427, 0.3519700518850273, 0.0, 0.6529464284697584, 0.7574040939608041,
         0.0, INF]),
    # found by strategy "end_on" with HAIRLINE_RANDOM (P0 == P3, closed caps; the ray passes within
    # 1e-17 of that shared end point, leaving through one end face and entering through the other
    # 1e-17 later): the library merges the two touching intervals, which the judge now allows.
    "end_on_shared_end_point": (
        [[0.0, 0.0, 0.8542699667531797, 0.05], [-0.184801251638951, 0.0, 0.3625544724610432, 0.09538718387229331],
         [0.7613452882702156, 0.6898729379978992, 0.7148345543085202, 0.15],
         [0.0, 0.0, 0.8542699667531797, 0.15068093136077576]],
        [0.3941281292055575, 0.0, 1.902958252941704, 0.0, -0.3518041978750973, 0.0, -0.9360736116126015, INF]),
    # straight cylinder r = 0.5, ray 1e-8 from perpendicular: exact [4.5101, 5.4899]
    "cylinder_tilt_1e-8": (LINE, [1.3, 5.0, 0.1, 0.0, 1e-8, -1.0, 0.0, INF]),
    # same, 1e-10: the library misses although the shrunk solid is hit
    "cylinder_tilt_1e-10": (LINE, [1.3, 5.0, 0.1, 0.0, 1e-10, -1.0, 0.0, INF]),
    "arch_tilt_1e-10": (ARCH, [0.0, 5.0, 0.1, 0.0, 1e-10, -1.0, 0.0, INF]),
    # found by strategy "far" (grazing ray in the normal plane of u = 0.05, 1e3 from the origin)
    "far_grazing_in_plane": (
        [[675.4476841706091, 794.8870520662709, -1364.1494605239948, 0.24169904269506187],
         [676.2228047381226, 795.9141710909089, -1364.3893438660182, 0.17133702133131007],
         [675.6448128235379, 794.3621077347173, -1363.9552270222475, 0.09651586574612603],
         [675.2173310620149, 795.7027229002857, -1364.3893438660182, 0.2788048958117602]],
        [674.2906376803882, 796.7705953379821, -1361.030248647392, 0.0,
         0.37305224591014724, -0.4848467373429563, -0.7910471939835735, INF]),
    # found by strategy "secondary" (planar curve, ray 1.5e-6 from its plane's normal)
    "secondary_near_perpendicular": (
        [[-0.06904757414253726, 0.0, -0.4386353642807257, 0.8468137036807785],
         [-0.4096126316036317, 0.0, 0.0, 0.8468137036807785],
         [0.039856256899433284, 0.0, 5.96046448e-08, 0.8468137036807785],
         [0.4578388536283464, 0.0, 0.0, 0.8468137036807785]],
        [0.3658137764231226, 0.0, -0.7636946930561638, 8.674514852319781e-07,
         0.0, 0.9999999999988818, 1.4954902802420683e-06, INF]),
    # found by strategy "degenerate" (cusp; ray 2e-11 from the end plane y = 0 of u = 0,
    # inside the end disc): the library misses the chord [3.8285, 4.4479]
    "end_plane_2e-11": (
        [[-0.21875, -0.0, 0.0, 0.1145829326989986], [-0.21875, 0.671875, 0.0, 0.1145829326989986],
         [-0.0703125, 0.3359375, 0.3828125, 0.1145829326989986],
         [-0.3671875, 0.3359375, -0.3828125, 0.1145829326989986]],
        [1.3123741977482013, 2.0939073937216312e-11, 0.0, 0.0, -0.37, 0.0, 0.0, INF]),
    # found by strategy "grazing" (thin, P1 == P3; ray in the normal plane of u = 0.1635):
    # the library reports the chord [3.56916, 3.57071] as the point 3.56916 twice
    "grazing_in_plane_thin": (
        [[0.0038062432042258454, 0.2992741717591245, -0.7971662934983419, 0.02],
         [0.12444248457788043, -1.0, 0.5, 0.02],
         [0.0, 0.7641284278221008, 0.0, 0.02],
         [0.12444248457788043, -1.0, 0.5, 0.02]],
        [-3.517203359721899, -0.3081365933922977, -0.16194821255231417, 0.0,
         0.9980814859164793, 0.047606894212870426, -0.039584480470979996, INF]),
    # found by strategy "grazing" (near-cusp: p'(u) is tiny around u = 0.4, so the discs fan
    # through every orientation over a tiny u-range): the library misses [3.07626, 3.09689]
    "grazing_near_cusp": (
        [[0.0, -0.39250723161414036, 0.9043608408681867, 0.2722531577602524],
         [-0.6058828354498401, 0.0, 1.192092896e-07, 0.232936025968488],
         [-0.5, -6.103515625e-05, 0.540249413009319, 0.29400727549535516],
         [0.0, 0.0, 0.0, 0.11688547390705271]],
        [1.3279332687433987, -1.8543830032552162, -1.5537841662600558, 0.0,
         -0.5617424530526607, 0.4613894198211423, 0.68670606500561, INF]),
    # found by strategy "random" (P2 == P3, but the trouble is elsewhere): the exit is a rim point at
    # u = 0.33334 where the ray is nearly parallel to the normal planes and |ds/du| ~ 1e6; N's
    # rounded coefficients placed that root 8e-11 off in u, and z + W/z' there was 8.5e-5 early in
    # t (tolerance 3e-5). Fixed by taking rim points as ball-chord ends near the planes (s_at_rim).
    "random_near_plane_rim_exit": (
        [[0.0, 6.103515625e-05, 0.0, 0.296875], [0.0, 0.0, 1.0, 0.1875],
         [0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 0.25]],
        [-0.3, 0.5000149011611938, -0.36054687500000004, 0.0, 0.3, -0.5, 0.8, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM (r = 0 at P0, and the ray passes ~3e-17 from
    # P0 in exact arithmetic): in the ray frame P0 rounded onto the ray (D(0) = 0 exactly) and any
    # hit took that as a witness. Zero-radius points are no witnesses now; the exact predicate
    # exact::touches_zero_radius_tip decides (predicates.hpp).
    "near_zero_radius_tip": (
        [[0.0, 0.9968835837178536, 0.0, 0.0], [0.3789041794416692, 0.0, -0.9037682135577958, 0.0],
         [0.0, 0.9968835837178536, -0.32398931278530163, 0.08163928226809576],
         [-0.9999999999999999, 0.8938946911293675, 0.0, 0.12530692499724552]],
        [-2.6334429066987193, 0.04913041033347154, 1.0801584973965794, 0.0,
         0.8778143022329065, 0.31591772446146066, -0.36005283246552644, INF]),
    "touch_zero_radius_tip": (
        [[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.25]],
        [0.0, -2.1213203435596424, -2.1213203435596424, 0.0, 0.0, 0.7071067811865475, 0.7071067811865475, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM: a zero-radius P0 at the origin exactly on
    # the ray (t = 3), the same touch with a curved, tapered segment.
    "tapered_tip_on_ray": (
        [[0.0, 0.0, 0.0, 0.0], [0.35803648947468614, -0.28075466113304415, -0.40406521780133653, 0.0],
         [0.08458541046531676, -0.30508043640120064, 0.9852932690557576, 0.005519508495370852],
         [-0.6159852746404847, 0.8421245958155303, 0.0, 0.05]],
        [1.8040492835078559, 1.5782307706256335, 1.8040492835078559, 0.0,
         -0.6013497611692853, -0.5260769235418778, -0.6013497611692853, INF]),
    # found by strategy "degenerate" in the full suite's derandomized run (P0 of radius 0 at
    # (0, 0, 0.75); P1 = P2 = P3 of radius 0.25: a cone whose apex the ray passes within ~5e-17,
    # inside it for a t-length of ~5e-17): the shrunk solid meets the ray there, but the ray frame
    # rounds the apex by 1e-16 and D's coefficients cannot tell its sign; any hit found a witness,
    # first and all crossings reported nothing. Fixed by witnesses inside uncovered clusters of
    # roots (round::range_intervals, disc::range_intervals_clipped).
    "cone_apex_graze": (
        [[0.0, 0.0, 0.75, 0.0], [0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 0.25]],
        [-0.22499999999999998, 0.375, 0.1499999999999999, 0.0, 0.3, -0.5, 0.8, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM (r = 0 at P3; the ray passes within the
    # rounding of P3): the witness inside the uncovered cluster of D's roots at u = 1 - 2e-16,
    # where r(u) ~ 1e-17 is below the rounding of the local coordinates, said the ball there met
    # the ray, and every query reported a touch at t = 3 that no solid has. The other side of
    # cone_apex_graze; both are now decided on the world segment in double-double
    # (ray_frame.hpp cluster_witness).
    "witness_at_rounding_radius": (
        [[0.0, 0.55, 0.07261576226521194, 0.21877966208958444],
         [0.8253982474463295, 0.0, 0.6758032098856082, 0.1881070248021844],
         [-0.0973001765549435, 0.41474242466237166, 0.5500795939014895, 0.03741341773319536],
         [-0.23148737539357955, 0.8, 0.3116254605558766, 0.0]],
        [-0.23148737539357955, 3.599481242042179, -0.7667551658715359, 0.0,
         0.0, -0.9331604140140597, 0.3594602088091375, INF]),
    # found by strategy "thick" (radius twice the length, P0 ~ P1: the end discs fan through a
    # right angle within 1e-8 in u): the library entered at t = 3270.85 instead of 3395.05 (t in
    # units of |d| = 1e-3). N is within its noise of 0 at u = 0, so the piece reached u = 0, where
    # z' = 0 and W != 0: the ray is parallel to disc 0 and off its plane, and the true end of the
    # piece is the rim point just inside, on the chord end that W / z' has there (the sign of z''
    # inward, disc::detail::s_at), not the one the sign of a zero z' gave.
    "thick_fanned_end": (
        [[0.0, 3.0517578125e-05, 0.0, 1.2374477183176797],
         [0.0, 0.0003586075324353084, 0.0, 0.6242426303382674],
         [-0.3554986912065108, 0.0, 0.0, 1.359826822578189],
         [0.36823184674828613, 0.0, -0.3680560071457353, 0.9612520333021557]],
        [-4.498781120947559, 3.6253823812958504e-05, -0.15314079681098292, 0.0,
         0.001, 0.0, 0.0, INF]),
    # found by strategy "grazing" with HAIRLINE_RANDOM (P0, P2, P3 within 1e-6 of each other: the
    # curve runs out to P1 and back, and the ray is within 1e-7 rad of the normal planes): N lies
    # within its noise floor over stretches 1e-6 wide, whose clusters no piece covered, and the
    # library reported a point at 2.50959 instead of [2.41924, 2.59993]. Fixed by solving such
    # stretches again on their own (disc::range_intervals_clipped, kResolveClusterWidth).
    "noise_cluster_near_cusp": (
        [[5.960464477539063e-08, 1e-06, 0.0, 0.20479054876344013],
         [1.192092896e-07, -0.1266298263172343, -0.47752579118660055, 0.28927923933699434],
         [5.960464477539063e-08, 1e-06, 0.0, 0.1],
         [0.0, 1e-06, 0.0, 0.2]],
        [-0.7396525291807003, -2.379784965864718, 0.41643068426324, 0.0, 0.3712916929691688, 0.897495964761007, -0.23799889069026747, INF]),
    # found by strategy "thick" with HAIRLINE_RANDOM (P1 ~ P3, so p'(1) ~ 1e-10: the end discs fan):
    # N ~ |p'|^2 sinks below the whole range's noise floor next to u = 1, where the ray crosses
    # the fanned discs, and the library left at 0.32786 instead of 0.36359. Fixed by the same
    # re-solve of the cluster.
    "fanned_end_lost_piece": (
        [[0.425, 0.022146181160795142, -0.2486360775980731, 0.2691527088937123],
         [0.0, 4.5757170387893495e-11, 0.0, 0.5914616704543312],
         [0.0, 0.0, 0.0, 0.20243425612617655],
         [0.0, 4.5757170387893495e-11, 0.0, 0.5914616704543311]],
        [0.04904123676868527, -1.229267823708168, -0.028690401766410134, 0.0, 0.0, 5.0, 0.0, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM (r = 0 at P0; the ray passes within the
    # rounding of the tip, inside the thin cone next to it): every ball misses by D's coefficients,
    # by less than the frame's rounding, and the library missed the touch at t = 1.29719. Fixed by
    # a double-double search next to zero-radius tips (ray_frame.hpp tip_witness).
    "sub_rounding_tip_touch": (
        [[0.40862995375938804, -0.7244716114557868, 0.0, 0.0],
         [0.5705840109501135, 0.0, 0.0, 0.0766401311943914],
         [0.4081535045417628, 0.14032211099753344, 0.0, 0.20545338272658842],
         [-0.12895614692606805, 0.0, 0.15, 0.2937296216035041]],
        [1.1008776006298613, -1.821511538667197, -6.13949398350063e-05, 0.0, -0.5336514584713891, 0.8457045102346977, 4.7329159346127304e-05, INF]),
    # found by strategy "degenerate" with HAIRLINE_RANDOM (P3 - P2 = 6e-5: a fanned end inside a
    # piece of N): the piece's end candidate at u = 1 stood for the whole cluster there, and the
    # library reported [0.13233, 0.18279] instead of [0.12597, 0.24204]. Fixed by the re-solve.
    "fanned_end_cluster_in_piece": (
        [[0.0, 0.55, 0.0, 0.11182631378540665],
         [0.0, 0.55, 0.0, 0.1036534638091715],
         [-0.28408415738710946, 0.0, -6.103515625e-05, 0.2326004682497901],
         [-0.28408415738710946, 0.0, 0.0, 0.29017123457294935]],
        [0.6359266569459793, 8.358221841316094e-05, 0.00019636624266126146, 0.0, -4.999999884599927, 0.0, -0.001074244255693176, INF]),
    # found by strategy "secondary" with HAIRLINE_RANDOM (z' = 0 at u = 1: the ray is parallel to
    # the end disc and 4e-17 off its plane): the chord tolerance for rays next to a normal plane
    # took in disc 1's whole chord, though discs exist on one side of u = 1 only, and the library
    # reported one exit at 0.73231 instead of [0.02379, 0.60434]. Fixed by deciding the end plane
    # exactly (predicates.hpp ray_in_end_plane) and requiring discs on both sides elsewhere.
    "parallel_to_end_disc": (
        [[0.0, -0.1829022199076113, 0.0, 0.7405483446895437],
         [-0.012973079423955203, 0.0, 0.008735185922062905, 0.7405483446895437],
         [0.08205333728284281, -2.2991646427023777e-11, 0.0, 0.7405483446895437],
         [-0.37526276440366146, -0.2, 0.0, 0.7405483446895437]],
        [-0.4288653292745894, -0.07743341995005644, 0.003946824816153008, 7.405483446895437e-13, 0.0, 0.0, -1.0, INF]),
    # found by strategy "degenerate" with HAIRLINE_RANDOM (a planar segment; the ray lies exactly in
    # the plane x = 0.71875 of the end disc at u = 0, nearly perpendicular to the hair): the clip
    # by the disc planes narrowed [0, 0.125] five times towards u = 0, to a range 2e-10 wide whose
    # restricted W is rounding, proved it empty, and the library missed the end disc's chord
    # [1501.01, 1710.01] (t in units of |d| = 1e-3). Fixed by letting the unclipped range decide
    # there (disc::range_intervals, needs_unclipped).
    "end_disc_plane_clipped_away": (
        [[0.71875, -0.078125, 0.09375, 0.15803076062014773],
         [0.390625, -0.078125, 0.09375, 0.15687211792367042],
         [0.359375, -0.0625, 0.09375, 0.2],
         [0.75, -0.09375, 0.09375, 0.12488906752142731]],
        [0.71875, -1.5727560719716323, 0.6919167964282193, 0.0, 0.0, 0.0009532491008408457, -0.000302185624651669, INF]),
    # found by strategies "thin" and "end_on" with HAIRLINE_RANDOM (a hair in the plane x = 0 but
    # for 1e-12, the ray along x: perpendicular to the plane, so |z'| ~ 1e-11 |p'| everywhere): the
    # ray meets the discs only in sweeps of a chord within 1e-13 of the roots of W, where
    # N ~ -z'^2 D is far below the rounding of W^2, and the library found nothing. Fixed by taking
    # such a ray to lie in the normal planes (disc.hpp kInPlaneSlope).
    "perpendicular_to_planar_hair_thin": (
        [[0.0, -0.05193774490695824, -0.10511809041248088, 0.0009230569584106801],
         [1e-12, 0.99999, -0.0815179480166297, 0.0014016261631220554],
         [0.0, -0.43980229706936924, 0.0, 0.001795957972823717],
         [0.0, 0.99999, 0.0, 0.0013862271600668533]],
        [-5.974566422280584, 0.31093595901673393, -0.03137450600539948, 0.0, 1.0, 0.0, 5.995189222766923e-11, INF]),
    "perpendicular_to_planar_hair_end_on": (
        [[0.0, 0.0, 0.17251545333733653, 0.164314587073855],
         [-3.414721287734852e-12, 0.0, 0.17251545333733653, 0.164314587073855],
         [0.0, 0.0, -0.8896980014681435, 0.164314587073855],
         [0.0, -0.7979616236169571, 0.0, 0.164314587073855]],
        [2.30567072074743, 0.0, -0.0017303882755526634, 0.0, -1.0, 0.0, 0.0, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM (r = 0 at P0; the ray passes within the
    # rounding of the tip, inside the thin cone next to it): first and all crossings found the touch
    # at t = 2.40329 (tip_witness), any hit did not: it skipped every range whose balls all miss by
    # D's coefficients before solving it. Fixed by asking tip_witness there too.
    "sub_rounding_tip_touch_any_hit": (
        [[0.0, 0.0, 0.4963723992081561, 0.0],
         [0.35033454802488406, 0.0, -0.952095300944432, 0.007508052956334142],
         [0.0, 0.0, -0.7378789752884192, 0.1040319565466746],
         [-0.3165698192047345, 0.0, 0.0, 0.26288016448844875]],
        [-0.8299162872669195, 0.0, 2.7518148091527177, 0.0, 0.3453257071256237, 0.0, -0.9384829012817378, INF]),
    # found by strategy "degenerate" with HAIRLINE_RANDOM and 1000 examples (P3 - P2 along y; the ray
    # is parallel to the end disc 1 and 1.7e-16 off its plane y = 0.125): the exact answer is
    # [0.26530, 0.28223], the sweep of part of disc 1's chord by the discs on the one side of u = 1;
    # the library reported nothing, then a point at 0.26984. Fixed by the one-sided sweep
    # (disc::detail::add_sweep).
    "end_plane_one_ulp_off": (
        [[0.0, 0.0, -0.234375, 0.1645418481281492],
         [-0.296875, 0.734375, 0.453125, 0.07505853545680725],
         [-0.1484375, 0.609375, 0.109375, 0.05539499748151018],
         [-0.1484375, 0.125, 0.109375, 0.044868972194927095]],
        [1.2108119871100405, 0.12500000000000017, 0.27160035566103635, 0.0, -4.970912590226168, 0.0, -0.5385424963092227, INF]),
    # found by strategy "secondary" with HAIRLINE_RANDOM and 1000 examples (the ray starts 1.9e-12
    # inside, next to P3, nearly parallel to the end disc 1): the library reported an exit at
    # 0.00014048 that no solid has: the plane clip had narrowed the range to 4e-10 of u next to the
    # end, whose cubics put the end disc's crossing 1.4e-4 off. Fixed by taking that crossing from
    # the world segment's end tangent (disc::detail::s_at_end_disc).
    "secondary_near_end_exit": (
        [[0.4678756575401637, 0.6684712023465442, -0.8822942130107743, 0.02538959900124741],
         [0.8828114435513701, 0.3633810066173708, 0.0, 0.02538959900124741],
         [0.6562599293402682, 0.0, -0.8679386960905249, 0.02538959900124741],
         [0.0, 0.0, 0.9999999999999999, 0.02538959900124741]],
        [-0.0014692683491133174, 0.002791645557381983, 0.9994838042891937, 1.8822942130107744e-12, -2.3841857919999323e-07, 0.9999999999999716, 0.0, INF]),
    # found by strategy "thick" with HAIRLINE_RANDOM and 1000 examples (P0 ~ P1 to one ulp, radius
    # 1.2 over a segment of ~1): the ray starts inside (exact [-0.000391, 0.002453]) but the library
    # reported an entry at 4.95e-5 before the exit, once end-disc chords were decided by the end
    # plane exactly: that plane is oriented by an ulp-sized P1 - P0. Fixed by treating such an end
    # as fanned (kFannedEndTangent), as the chord rule did before.
    "thick_start_inside": (
        [[0.49999999999999994, 0.34836560155673646, -0.30966696360904294, 1.2029659724586692],
         [0.5, 0.34836560155673646, -0.30966696360904294, 1.2029659724586692],
         [-0.2778907068572098, 0.0, 0.125, 1.2029659724586692],
         [0.4425925901298824, 0.24426170243349488, 0.0, 1.2029659724586692]],
        [1.2603994202234543, 0.1830637971398722, -0.5636000657054029, 0.0, -911.983905303854, 0.0, 410.2259821936328, INF]),
    # found by strategy "secondary" with HAIRLINE_RANDOM and 1000 examples in the sixth session
    # (P0, P1, P2 in one plane normal to the ray, so z' = 1.25 u^2 has a double root at the end
    # u = 0, and the ray lies 2e-16 off end disc 0's plane, 0.097 from P0 with r0 = 1.02): the
    # discs within ~1e-16 of the end fan past the ray and sweep ball 0's chord [-0.93590, 1.09586];
    # the library reported [0.02873, 0.85692] (a fold and a rim point further in): the end's
    # one-sided sweep (disc::detail::add_sweep) modelled z' to first order only and gave up where
    # z'' = 0 too. Fixed by its second-order model (z' = z''' u^2 / 2, W0's sign from the world
    # segment). The reference had it 0.005 off too (its rim roots at u ~ 1e-16, where t(u) changes
    # by 1e32 per unit of u, were located to 2^-112 only); it now refines them until t settles.
    "end_disc_plane_double_root_of_slope": (
        [[0.0, 0.0, 0.0, 1.0205418875126162],
         [-5e-06, -0.45564242894383256, 0.0, 1.011556551108546],
         [-5e-06, -0.45564242894383256, 0.0, 0.4047930810760509],
         [0.20594124979416273, 0.0, 0.41688342003012857, 0.3382555900448478]],
        [-0.0974143345895846, 1.0689778693340202e-06, -0.0799814996164534, 1.0205418875126162e-09, 0.0, 0.0, 1.0, INF]),
    # found by strategy "thick" with HAIRLINE_RANDOM and 1000 examples (P0 == P2, so z''(1/2) = 0;
    # the ray passes within 1e-17 of p(1/2) in the normal plane of u = 1/2): the library takes disc
    # 1/2's chord [8.88442, 21.28433], which the reference put at [8.86842, 21.27152] (t in units of
    # |d| = 0.37) until the sixth session: its rim roots were located to 2^-112, and t(u) there is
    # steep enough to move by 0.016 over that. Refined until t settles, the reference agrees with
    # the library to 1e-15: the library was right.
    "chord_sweep_with_flat_z": (
        [[-0.2577692356653311, -0.4910745797830953, -0.42798529119530304, 2.293983672963644],
         [0.18684206459444164, -0.5, 0.0, 2.293983672963644],
         [-0.2577692356653311, -0.4910745797830953, -0.42798529119530304, 2.293983672963644],
         [-0.49239604126646475, 0.09198002381155368, 0.0, 2.293983672963644]],
        [-0.12036834876805802, -0.42153978691510346, -5.7952115449717745, 0.0, 0.0, 0.0, 0.37, INF]),
    # found by strategy "thick" with HAIRLINE_RANDOM and 1000 examples in the sixth session (the
    # ray passes 6e-12 from P0, tilted 2.6e-12 from end disc 0's plane, r0 = 0.505; z' = -3.3e-13
    # at u = 0 with its root just outside the segment): the exact solid is [1.62262, 2.74876]; the
    # library added the whole chord of disc 0, [1.80289, 2.81352], so its exit was 2.81352. N at
    # the end (5e-25) is far below its noise floor: the noise cluster is solved again on a stretch
    # of 3.7e-7 in u whose restricted z' (1e-19 at u = 0) is below its own rounding, and a fold
    # candidate there was clamped to the chord's far end on a random sign. Fixed by checking such
    # candidates on the world segment (disc::knobs::kFoldWorldSlack). Failed the same on the
    # session's starting code.
    "end_plane_noise_cluster_fold": (
        [[0.0, -3.0517578125e-05, -0.0035683751417955323, 0.5053173508441311],
         [0.0, -0.12644176132184132, -0.06779271140828047, 0.317694416576881],
         [-0.06779271140828047, -0.3160342338657194, 0.30266187410691847, 0.46558906231223096],
         [0.0, -0.11844778394724653, 0.0, 0.7449424996995696]],
        [-2.3082056819422827, -3.051758410744855e-05, -0.0035683751417955323, 0.0, 1.0, 2.59181779218284e-12, 0.0, INF]),
    # The thick symmetric family (P0 == P2 and P1 == P3: p' = 3 (P1 - P0) (1 - 2u)^2, a stop at
    # u = 1/2), found by strategy "thick" with HAIRLINE_RANDOM and 1000 examples in the fourth (the
    # first two) and sixth sessions, known failures until the seventh: N carries (1 - 2u)^4, so
    # around u = 1/2 it lies within its noise over ~2e-4 of u, and at that cluster's edges the rim
    # formula took the chord end of ball u (the ray within 14 degrees of the disc planes, judged
    # against the range's largest sideways slope, where p'(u) itself is ~1e-7 of it): a ball the
    # discs there do not reach: it entered before the ball of u = 1/2 (which the solid holds in the
    # ball reading), or exited after it. s_at_rim now judges the slope against p'(u) itself, and
    # W / z' (the ray's point in disc u, well inside it) stands.
    # Was: [2.03609, 8.15299], where the ball reading's chord is [2.03655, 8.15299].
    "symmetric_thick_wide_interval": (
        [[0.0, 0.0, 0.49999999999999994, 1.2089063888948064], [-0.2717910532681724, 0.0, 0.125, 0.6947046836119652],
         [0.0, 0.0, 0.49999999999999994, 1.3893954731302582], [-0.2717910532681724, 0.0, 0.125, 1.59782077230752]],
        [-0.1665066766766769, 1.4014074752593564, 1.5736450883126298, 0.0, 0.0, -0.27093362454851794,
         -0.2519820848572428, INF]),
    # Was: only an exit at 2.40967 (ball reading: the ray starts inside and leaves at 2.40940).
    "symmetric_thick_exit_only": (
        [[0.1777874996302452, -0.34808557366160287, -0.30332625954020237, 1.735767684532048],
         [0.3229967087397889, -0.4586573135783334, 0.275, 2.0142257736898146],
         [0.1777874996302452, -0.34808557366160287, -0.30332625954020237, 1.0378062549202125],
         [0.3229967087397889, -0.4586573135783334, 0.275, 1.352030246643446]],
        [-0.43978368689625214, 0.1843462416274606, -0.30332452456489367, 0.0, 0.7573839920298283, -0.6529697455602065, 0.0, INF]),
    # Was: an exit at 0.0022211, 2.5 tol after the ball reading's 0.0022204 (|d| = 1000).
    "thick_symmetric_fast_ray": (
        [[0.0, 0.5, 0.0, 2.9214413891558357],
         [-0.28105809199863935, -0.0963262265127306, -0.4732359773289032, 2.494072986946171],
         [0.0, 0.5, 0.0, 0.8115114969877323],
         [-0.28105809199863935, -0.0963262265127306, -0.4732359773289032, 0.834209367737926]],
        [-0.8295126383841317, 0.4099005716720247, 0.23297620123752344, 0.0, 680.5271338733633, -732.7026755494884, 5.441443257657373, INF]),
    # found by strategy "end_on" with HAIRLINE_RANDOM and 1000 examples in the fourth session, a
    # known failure until the seventh: the control points lie on the y axis but for x = 1.6e-12 at
    # three of them (a curve folded back on itself along a line) and the ray runs along y 1.5e-3
    # above it. Where y turns, p' nearly vanishes (~1e-12 |p''|) and the discs turn through a
    # half-turn within ~1e-12 of u, sweeping the balls about the two turning points, which N
    # cannot resolve; the library gave only the disc planes' [0.57326, 0.58146] where the exact
    # solid is [0.55067, 0.60556]. Near-cusps (kNearCuspRatio) now take that ball's chord.
    "near_planar_loop_along_its_plane": (
        [[1.567701704167636e-12, 0.07704703157779691, 0.0, 0.09934344091911004],
         [1.567701704167636e-12, 0.09189647311939345, 0.0, 0.09084553405012538],
         [0.0, 0.0, 0.0, 0.09189647311939345],
         [1.567701704167636e-12, 0.07704703157779691, 0.0, 0.09084553405012538]],
        [-0.014800510893646986, -2.247153996515112, 0.001514715920271943, 0.0, 0.0, 4.0, 0.0, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the fifth session (r = 0
    # at P3; the ray crosses the hair's axis 74 degrees from it within ~1e-16 of the tip, on the
    # side of the cone of balls next to it): the exact solid is touched over [3.0, 3.0 + 4e-16] and
    # the library reports nothing, for both solids. Fails the same on the fourth session's code:
    # the family of the case above (a touch below the frame's rounding next to a zero-radius tip).
    # A known failure until the eighth session: the balls that meet the line lie within 2e-16 of u =
    # 1, past the last cluster of roots (which ended at 1 - 2^-52) and between the doubles below 1;
    # the cluster witness now searches up to u = 1 (kTipGapUlps) on the reversed segment
    # (world_witness), where u' = 1 - u is dense.
    "sub_rounding_touch_at_tip_crossing": (
        [[0.0, -0.7110291908016233, 0.0, 0.1320702294426169],
         [-0.59283057065773, 0.0, -0.1685598926583307, 0.13207022944261687],
         [0.0, -0.5775348159493919, 0.0, 0.05446032521271573],
         [0.0, 0.5414635095034042, 0.0, 0.0]],
        [-2.1921602841175586e-32, -0.2973683510309495, 2.880340450320496, 0.0, 0.0, 0.2796106201781177, -0.9601134834401652, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the sixth session (r = 0
    # at P3, 1e-12 off the plane of the other points; the ray touches the exact solid at one point,
    # t = 3.0000000000000004, next to that tip): round and disc report nothing. Fails the same on the
    # session's starting code; the family of sub_rounding_touch_at_tip_crossing above.
    # A known failure until the eighth session: the witness next to P3 is searched on the reversed
    # segment (world_witness), where u' = 1 - u can place points within 1e-16 of the tip.
    "exact_touch_at_tip_off_plane": (
        [[0.0, 0.14889051242032125, -0.7993284039013631, 0.05218422300283944],
         [0.0, 0.0, -0.7843264326009667, 0.039537564332919654],
         [0.0, -0.7843264326009667, -0.7993284039013631, 0.037479689100360876],
         [0.006, 0.0, 1e-12, 0.0]],
        [-2.545311676339586, 1.51945921458014, 0.4266760192483864, 0.0, 0.8504372254465286, -0.5064864048600467, -0.14222533974912888, INF]),
    # found by strategy "degenerate" with HAIRLINE_RANDOM and 1000 examples in the seventh session
    # (r = 0 at P3; the ray passes 2.2e-16 from P3, which exact::on_ray_line rightly does not put on
    # the line, 61 degrees off the tip's axis): the exact solid is touched at the single point
    # t = 3.7594962624817585 and round and disc (closed) report nothing. Fails the same on the
    # session's starting code; the family of sub_rounding_touch_at_tip_crossing above.
    # A known failure until the eighth session: fixed as exact_touch_at_tip_off_plane above (the
    # reversed witness search next to P3).
    "sub_rounding_touch_through_tip_cone": (
        [[-0.9609131210321764, 0.0, -0.53875554248836, 0.10835526678971363],
         [0.887842398437376, 0.29765809866253723, 0.0, 0.02],
         [0.0, -0.37514283145043537, 0.0, 0.22355004976074488],
         [1.192092896e-07, 0.6392730861585276, 0.0, 0.0]],
        [1.192092896e-07, 2.478175987016303, 3.2790621020089215, 0.0, 0.0, -0.489135451259595, -0.8722078366542416, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the fourth session (r = 0
    # at P0; the ray passes 5e-13 from P0 and the curve crosses the ray's line at u = 1e-12, where
    # r = 3e-25): the exact solid touches the ray there (a piece 1e-24 wide in u) and the library
    # does not report the touch. The double-double witness search next to a zero-radius tip (a
    # golden-section search of 80 steps) cannot land in so narrow a piece; a Newton search for the
    # closest approach in double-double could. Round and disc alike.
    # A known failure until the eighth session: the line crosses the centre curve at u = 1e-12 (r =
    # 3e-25), which tip_crossing (ray_frame.hpp) proves from W(u) = (p(u) - o) x d in the power
    # basis about the tip, its constant term from an exact sum: the origin of W-space lies within r
    # |d| of the chord between two doubles bracketing the crossing.
    "sub_rounding_touch_next_to_tip": (
        [[0.0, -0.38273085814904995, -0.7934221341021588, 0.0],
         [0.0, 0.0, 0.0, 0.0],
         [0.0, 0.0, 5.960464477539063e-08, 0.0981624243114353],
         [-0.043763933131080845, 0.6408965677644467, 0.0, 0.20603476349290428]],
        [-4.376393313108084e-38, -2.7163395449758947, -3.906303338432637, 0.0, 0.0, 0.5998268915828875, 0.8001298020533987, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the fifth session (r0 = r1
    # = 0, so r ~ u^2 at P0; the ray passes within rounding of P0, 9 degrees off the end tangent):
    # the exact disc solid is touched at t = 3.0000000000000004 and the library's disc any hit says
    # no (first and all find nothing either). Fails the same on the fourth session's code: the
    # family above.
    # A known failure until the eighth session (disc): the crossing next to the cusp tip is proven
    # by tip_crossing, as sub_rounding_touch_next_to_tip above.
    "sub_rounding_touch_at_cusp_tip": (
        [[0.0, 0.0, 0.0, 0.0],
         [0.0, 0.38797849974450194, 0.8591318351193418, 0.0],
         [0.0, 0.0, 0.9935966897985327, 0.13138934830404295],
         [0.0, 0.0, 0.37287945749362694, 0.20644810007022557]],
        [0.0, -1.6342099198676872, -2.5158215234404144, 0.0, 0.0, 0.5447366399558957, 0.8386071744801382, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the fifth session (r0 = r1
    # = 0 again; a touch at t = 6.2016 next to the tip P0): round and disc any hit say no. Fails the
    # same on the fourth session's code; the family above.
    # A known failure until the eighth session: proven by tip_crossing, as
    # sub_rounding_touch_next_to_tip above.
    "sub_rounding_touch_at_cusp_tip_both_solids": (
        [[0.0, -0.6316298028505449, 0.949767274509767, 0.0],
         [0.0, -0.04321853496778405, 0.5, 0.0],
         [0.0, 0.0, -0.2905521576905875, 0.04819860193828886],
         [-0.3555596255797625, 0.4242008104369279, 0.0, 0.14859063478678552]],
        [0.0, -0.09757326898806551, -5.228791696318092, 0.0, 0.0, -0.08611596659166884, 0.9962851199822181, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the sixth session (r0 =
    # r1 = 0: a cusp-like zero-radius tip at P0; the ray touches the exact solid at one point,
    # t = 0.0061928, next to the tip): round and disc any hit say no; the family of
    # sub_rounding_touch_at_cusp_tip above. Fails the same on the session's starting code.
    # A known failure until the eighth session: the line crosses the centre curve at u = 7.3e-18,
    # where r = 1.2e-36 and no double u is a witness (the balls that meet the line span ~1e-36 of u,
    # the doubles there are 1.5e-33 apart); tip_crossing proves it.
    "exact_touch_at_cusp_tip": (
        [[-0.003995691160621151, -6.103515625e-05, 0.0, 0.0],
         [-0.003995691160621151, 0.3418304696980139, 0.0, 0.0],
         [-0.003995691160621151, -0.8969789315383387, 0.0, 0.007408035685512814],
         [0.0, 0.3418304696980139, 0.9968977702874633, 0.1431012026579543]],
        [6.188128522787612, 0.09452517126591665, 0.0, 0.0, -999.8833538775219, -15.273461907451692, 0.0, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the seventh session
    # (r0 = r1 = 0: a cusp-like zero-radius tip at P0; the ray touches the exact solid at the one
    # point t = 3.0 next to it, and first and all crossings may report nothing there (a touch),
    # but round and disc (closed) any hit say no though the shrunk solid is touched too). Fails
    # the same on the session's starting code; the family of exact_touch_at_cusp_tip above.
    # A known failure until the eighth session: the crossing at u = 3.8e-17 (r = 1.9e-34, the
    # doubles 6e-33 apart there) is proven by tip_crossing; C++ test
    # DoubleDouble.CrossingNextToACuspTip moves the ray 1e-35 (still inside) and 1e-33 (outside) off
    # it.
    "exact_touch_at_cusp_tip_any": (
        [[0.0, 0.03554986024165463, -0.8753759237210019, 0.0],
         [0.0, 0.4101595437164518, -0.08131762308321133, 0.0],
         [0.0, -0.8094772258345717, 0.6719421588344154, 0.04398675463589335],
         [-0.6200955364388577, 0.21899298582236137, 0.27186775523330386, 0.05]],
        [0.0, -2.9071735592926773, -0.2919559410977053, 0.0, 0.0, 0.980907806511444, -0.19447332754109886, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM and 1000 examples in the seventh session
    # (r0 = r1 = 0 at P0; a slow ray, |d| = 1e-3, touches the exact solid at the one point t =
    # 5390.599 next to that tip): round and disc (closed) any hit say no though the shrunk solid
    # is touched too. Fails the same on the session's starting code; the family above.
    # A known failure until the eighth session (disc; round since the 160-step witness search):
    # proven by tip_crossing.
    "exact_touch_at_cusp_tip_slow_ray": (
        [[0.08782368225204196, 0.0, 0.0, 0.0],
         [0.0, -0.9999999999999999, 0.0, 0.0],
         [-0.99999, 0.05, 0.0, 5.000000000000001e-07],
         [0.0, 0.04728610312092685, -0.30120862338250454, 0.05]],
        [-1.0709652562415526, -5.264576729215299, 0.0, 0.0, 0.00021496477318729988, 0.0009766218030990976, 0.0, INF]),
    # found by strategy "clipping" with HAIRLINE_RANDOM and 1000 examples in the eighth session
    # (the ray within 1e-9 rad of parallel to the plane of end disc 0, P1 - P0 = (0.676, 1e-12,
    # 0.713)): the exact disc solid is [0.68339, 0.71838], entered through the end disc and left
    # through the rim of disc u = 6.2e-11, the ray running along the thin wedge that the discs next
    # to the end sweep; the library reports only the entry, as a touch [0.68339, 0.68339] (both
    # caps). Failed the same on the seventh session's starting code. Fixed in the eighth: the frame's
    # z' over that sliver rounds to 0 (its in-plane case looked only at W's roots); the world
    # segment's z' gives the one-sided sweep from the end disc's crossing (add_in_plane_end_sweep).
    "ray_along_end_disc_wedge": (
        [[-0.6761271156406488, 0.0, 0.0, 0.1749392865569574],
         [0.0, 1e-12, 0.713069538565251, 0.10612799765397586],
         [0.0, 0.0, -0.45207367609916893, 0.25],
         [0.0, -0.8994600480571555, 0.0, 0.15]],
        [-0.6761271208443627, 3.4169666009701305, 0.0, 0.23028478563503826, 7.614522594559422e-09, -5.0, 0.0, INF]),
    # found by strategy "degenerate" with HAIRLINE_RANDOM and 1000 examples in the eighth session
    # (every control point in the plane z = 0, the ray 1.4e-7 above it and 2e-12 rad from end disc
    # 1's plane x = 0.375): the exact disc solid is [0.24387, 1.42215], left through end disc 1;
    # the library's all crossings gave the exit at 1.85484, the end ball's chord end (the frame's
    # z' rounds to 0 over [0.5, 1], and W's root, 1.3e-12 in u from the end, took the whole chord
    # although only the discs below u = 1 sweep it). Failed the same on the seventh session's
    # starting code. Fixed in the eighth: the chord only where the discs on both sides of the root
    # fit in the segment (in_plane_sliver_past_end), else the one-sided end sweep (up to the end
    # disc's crossing, add_in_plane_end_sweep).
    "in_plane_chord_past_end_disc": (
        [[0.0, 0.203125, 0.0, 0.17788094455684395],
         [0.0, 0.203125, 0.0, 0.14299779413814942],
         [0.296875, 0.203125, 0.0, 0.05],
         [0.375, 0.203125, 0.0, 0.29803042898469045]],
        [0.37499999999886313, -0.18513716024704696, 1.355280819325472e-07, 0.0, 7.993997855587593e-13, 0.3699999999999877, -9.529588054285206e-08, INF]),
    # found by strategy "clipping" with HAIRLINE_RANDOM and 1000 examples in the fourth session (P3 -
    # P2 = (0, 0, 1e-16), an exact but ulp-long end tangent): the library treats the end as fanned
    # (kFannedEndTangent: its discs oriented by rounding) and enters at 0.73808, the exact entry
    # is through end disc 1 (horizontal) at 0.77700. The discs within 1e-16 of u = 1 do fan from
    # that plane to the normal of P2 - P1; modelling that fan exactly (the world segment knows
    # both normals) would replace the heuristic.
    # A known failure until the eighth session: at a fanned end the general solve's candidate is
    # now the ray's part of the wedge that the fan sweeps (between the crossings of the end disc's
    # plane and of the plane normal to P2 - P1 through P3, fanned_end_wedge), the end disc's side
    # a cap crossing: the entry is the exact 0.77700.
    "exact_ulp_end_tangent": (
        [[-0.18445842730533335, 1.0, -0.6375856713179711, 0.19456595213061195],
         [-0.00812663217270937, 0.42351637700647804, 0.8792750852579743, 0.19456595213061195],
         [0.0, 0.0, 0.9999999999999999, 0.19456595213061195],
         [0.0, 0.0, 1.0, 0.19456595213061195]],
        [-3.8571790471428535, -0.4625632968325926, 1.035710300215109, 0.0, 4.964219850019656, 0.5953226106337516, -0.04595943797561532, INF]),
    # found by strategy "far" with HAIRLINE_RANDOM in the ninth session (both solids): the chord
    # 3202 units out lies within 1.7e-6 rad of the ray, and the frame's e1, made from the chord's
    # part across the ray by one Gram-Schmidt pass, kept 1e-10 of e3: x took 3e-7 of the distance
    # along the ray (a third of r = 8e-4) and every crossing moved by 9e-7 (11 tol). A second pass
    # where that part is small (kFrameSecondPass) gives the exact 0.9999991283653.
    "far_chord_along_ray_frame": (
        [[0.0, 3202.0750319894128, -0.00037670327239949135, 0.0008024361020402415],
         [0.0, 3202.0750319894128, -0.00037670327239949135, 0.0008024361020402415],
         [-0.2624115783473052, 3201.1981865402804, -0.00037660011724329514, 0.0008024361020402415],
         [0.0, 3202.145930779764, -0.00037660011724329514, 0.0008024361020402415]],
        [0.0, 0.0, 0.0, 0.0, -0.0033477812037999155, 3202.0638677686934, -0.0003767019420787858, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM in the ninth session (round): the ray passes
    # 8.2e-10 from a zero-radius tip whose radius grows like 0.0115 u^2, and D = r^2 - x^2 - y^2
    # stays below the whole range's noise floor up to u ~ 2e-3 while it is negative up to 2.7e-4;
    # the piece began at the tip, 5e-4 before the true entry (22 tol). The wide noise cluster is
    # now solved again on its own stretch (round's kResolveClusterWidth), where r and y are small
    # and so is the floor: the entry is the exact 2815.90746.
    "round_tip_noise_cluster": (
        [[0.0, 0.0, 0.0, 0.0],
         [0.6265053353427259, 0.0, 0.0, 0.0],
         [0.6265053353427259, 0.0, 0.0, 0.0038259340703679545],
         [0.22976916377559342, 0.0, -0.05711277142727078, 0.224102597994908]],
        [-2.815406227806344, 0.0, 8.19673903251897e-10, 0.0, 0.001, 0.0, 0.0, INF]),
    # found by strategy "random" with HAIRLINE_RANDOM in the ninth session (disc, both caps): the ray
    # passes through P0 (== P2) 6e-8 rad off the end disc's plane; the discs of u in [0, 8e-9] carry
    # its crossing across half the end ball's chord, where N is a noise cluster that the restricted
    # cubics cannot resolve (z' ~ 1e-7 |p'|). Only the entry was reported, as a point; the stretch's
    # end sweep (add_stretch_sweep) gives the exact [2.18091, 2.28480].
    "end_stretch_sweep_through_P0": (
        [[0.0, -1.192092896e-07, -0.10123107686800581, 0.038437846023056166],
         [5.960464477539063e-08, 0.31943341449963936, -0.1204786746303339, 0.22483615474433805],
         [0.0, -1.192092896e-07, -0.10123107686800581, 0.1381179829942184],
         [0.5452870593922232, -1.192092896e-07, -0.8456308915671036, 0.29999999999999993]],
        [-0.8069374124842232, -1.192092896e-07, -0.10123107686800581, 0.0, 0.37, 0.0, 0.0, INF]),
    # found by strategy "end_on" with HAIRLINE_RANDOM and 1000 examples in the fifth session (P0 ==
    # P3, P2 1e-6 from them: a closed loop whose last span is short; thick, r = 0.238), a known
    # failure until the ninth session: the exact disc solid is [9.13450, 12.05528]; the library
    # reported an exit at 11.10408. The exit is a rim point at u = 0.3333335 next to a root of z'
    # (the ray parallel to disc 1/3), inside a noise cluster of N 1.2e-7 wide whose restriction
    # from the range kept two digits of z' (|z| ~ 2 about it); the stretch is now made from the
    # world segment in double-double, z re-centred on it (disc's world_stretch), and solved again.
    "closed_loop_short_last_span": (
        [[0.0, 0.0, 0.0, 0.2378000705597033],
         [0.5, 0.988644150718847, 0.0, 0.2378000705597033],
         [0.0, 1e-06, 0.0, 0.2378000705597033],
         [0.0, 0.0, 0.0, 0.2378000705597033]],
        [-1.0306200041793634, -2.037832877491523, 0.0, 0.0, 0.11282722339120967, 0.22309194889513623, 0.0, INF]),
    # found by strategies "thick" and "clipping" with HAIRLINE_RANDOM in the ninth session (disc,
    # both caps): a false exit and re-entry inside the solid, 7.8e-6 and 3.9e-4 apart, where a piece
    # of N meets a re-solved noise cluster (the first next to an end whose last span is 3e-8 long):
    # the piece's new end and the stretch's end are one point, whose s both sides took from their
    # own W / z'. Both now take it from the world segment (world_disc_offset), as range splits do.
    "seam_at_resolved_stretch_near_fanned_end": (
        [[0.0, 0.1431823182581361, -0.49038403781218154, 0.6044543527885609],
         [0.17905955899117199, -0.3542732701206286, 0.0, 0.6044543527885609],
         [0.0, 0.0, -2.9802322387695312e-08, 0.6044543527885609],
         [0.0, 0.0, 0.0, 0.6044543527885609]],
        [-2.547996280666058, -0.12141866969140598, -1.070173366638682, 0.0, 0.9163653880235626, 0.0, 0.40034294752427646, INF]),
    "seam_at_resolved_stretch_ray_along_z": (
        [[0.37629933825132356, 0.0, 0.0, 0.6956357192360114],
         [-0.19849041452762134, 0.13754432563544594, 0.0, 1.0542862428300128],
         [-0.19849041452762134, 0.13754432563544594, 0.0, 0.4038055365383389],
         [0.0, 0.0, -0.21262317153796334, 1.0403320990664089]],
        [0.3762996147594619, 0.0, -3.0633452296853814, 0.0, -1.0934563596994993e-07, 0.0, 0.9999999999999941, INF]),
    # found by strategy "random" with HAIRLINE_RANDOM in the ninth session (disc, both caps): the
    # last span is 6e-8 long, so within ~1e-7 of u = 1 the discs fan; the exit is a rim point at u =
    # 0.99999979 inside a noise cluster of N 3e-8 wide (in u), 2e-7 from the end, where the discs
    # sweep the ray's crossing across 4.7e-3 of it (1.6e5 tol_t * |d|). The exit was the cluster's
    # lower edge. Even on the world stretch the hair's sideways x', y' are only ~20 ulps of its |x|
    # (the ray 0.15 off the centre line, the hair moving 5e-15 over the stretch), too few for
    # resolvable; the stretch is now the sweep of its discs' planes inside the first disc's ball
    # (add_stretch_sweep: the discs move 7e-14 over it), which ends at the exact exit.
    "fanned_end_exit_inside_cluster": (
        [[0.6464684985422959, 0.01977969342365138, 0.8180363927065639, 0.17986715755542879],
         [-0.9297693507462896, 0.5874970361682306, 0.0, 0.17677998944167547],
         [0.0, 0.6222474702982401, 5.960464477539063e-08, 0.2903979605520874],
         [0.0, 0.6222474702982401, 0.0, 0.2903979605520874]],
        [-1.4055714522239153, 1.6018180516575953, -1.1134076595427822, 0.0, 634.9630320691413, -489.53036826540716, 597.6470249666583, INF]),
    # found by strategy "tapered" with HAIRLINE_RANDOM in the ninth session (all solids): the ray
    # passes through the centre curve at u = 1e-5 of a tip with r = 0.086 u^3 (r = 9e-17 there,
    # below the frame's rounding of x and y, 4e-16); the clipping bands of that radius cut the range
    # away (a missed hit). The bands are now never narrower than the frame's rounding (band_floor),
    # and a range whose balls are all thinner than it is decided by the world segment's witness.
    "ray_through_centre_beside_thin_tip": (
        [[0.023588824717395207, 0.0, -0.9963597252612892, 0.0],
         [-0.4857149810753433, 0.7294040635481402, -0.5, 0.0],
         [0.0, 0.3333333333333333, 0.0, 0.0],
         [0.0, 0.8280943225530537, -0.8319563946584836, 0.08575548078159098]],
        [1.1334629960467104, 0.5974443749853442, -1.4596556560421388, 0.0, -4.132383962124132, -2.2243468745412915, 1.7250170350746232, INF]),
    # found by strategy "secondary" with HAIRLINE_RANDOM in the ninth session (disc, both caps): the
    # ray is parallel to end disc 0's plane and 1e-17 outside it; the one-sided sweep from the end
    # (add_sweep) took W0's sign from the frame (-3e-17, rounding) and reported the whole end ball's
    # chord, an invented hit. Within W's noise floor the sign is now the world segment's.
    "parallel_to_end_disc_outside_by_rounding": (
        [[0.3384214026035457, 0.1715662726052748, 0.0, 0.8724259934536661],
         [-0.05432799851901804, -0.1532484329493013, 0.0, 0.8724259934536661],
         [0.0, 0.0, 0.11653033871096607, 0.8724259934536661],
         [-0.2502676712675313, 0.39467021454037465, 2.9802322387695312e-08, 0.8724259934536661]],
        [0.5657197353795154, -0.10327129646814798, 0.1383211384355703, 8.72425993453666e-07, 0.0, 0.0, -1.0, INF]),
    # found by strategy "clipping" with HAIRLINE_RANDOM at the end of the ninth session (disc, both
    # caps): the ray runs within 4e-7 rad of end disc 0's plane (z' at u = 0 is 8e-15 of |p'|,
    # resolved by the world segment) and passes through P0; the discs next to the end sweep half the
    # end ball's chord (the exact [1.455963, 2.108879], beyond tmax = 0.868), but two in-plane rules
    # took the whole chord (an entry at 0.803 inside [tmin, tmax]: an invented hit): the whole-range
    # one for W within its noise (now the stretch sweep where the world resolves z') and the local
    # one for W's root placed 1.3e-13 inside by rounding (now the end sweep where its sliver and
    # W's noise reach the end).
    "near_end_plane_whole_chord": (
        [[-2.9802322387695312e-08, 0.0, 0.03202133918964545, 0.6529157332133241],
         [0.0, 0.0, 0.11116130304666128, 0.6529157332133241],
         [-0.41247196917805096, 0.0, -0.3372061084603244, 0.6529157332133241],
         [0.16666666666666666, 2.9802322387695312e-08, -0.49999999999999994, 0.6529157332133241]],
        [-1.545353133762172e-07, 1.4559632100922708, 0.03202133918964545, 0.0, 8.567042774426734e-08, -0.9999999999999963, 0.0, 0.8683353460224709]),
    # found by strategy "thin" with HAIRLINE_RANDOM in the ninth session (disc, both caps; fixed in
    # the tenth): P0 == P2, r = 0.002, the ray in the plane z = P0.z through P0's ball, 1.7e-9 rad
    # off the normal planes next to the double root of z' at u = 0: the discs sweep the chord of
    # disc u* = 9.2e-5 within 9e-13 of u (exact [4.715084, 4.722531]), N's roots were one cluster
    # 1e-10 wide and the library reported only a point of it; the local in-plane rule now reaches
    # slopes up to kLocalInPlaneSlope (1e-7).
    "thin_p0_equals_p2_point_for_chord": (
        [[0.0, -0.42478298269666215, 0.6724822773880641, 0.002049701252685651],
         [0.0, -0.9421317412313712, -0.9740793447047169, 0.002049701252685651],
         [0.0, -0.42478298269666215, 0.6724822773880641, 0.002049701252685651],
         [-0.3431961329532415, 0.0, 0.2269376121447435, 0.002049701252685651]],
        [1.7459588240432293, -0.4263737695261922, 0.6724822773880641, 0.0, -0.37, 0.0, 0.0, INF]),
    # found by strategy "end_on" with HAIRLINE_RANDOM in the ninth session's fifth run (disc, both
    # caps; fixed in the tenth): the ray grazes the rims of discs next to a root of z' (u ~ 0.4078,
    # the ray parallel to that disc); N has two roots 7.4e-10 apart in u, between which N is within
    # noise, so the piece ran on across them, and the exact exit, the rim point at the first
    # (1.7509813, u = 0.4077560719), was no candidate: the library's exit was a fold at 1.6389. A
    # piece's interior roots of N are its candidates now.
    "near_double_rim_root_next_to_parallel_disc": (
        [[6.103515625e-05, 0.0, 5.960464477539063e-08, 0.05],
         [0.8851884527996665, 0.0, 6.103515625e-05, 0.12216012607600532],
         [0.6864907701799434, 0.0, 0.0, 0.1554908166376348],
         [-0.6035795131439231, 0.0, 0.0, 0.05000000000000001]],
        [-1.0971660606613725, 0.0, -7.552728383033814e-05, 0.0, 0.9999999976271522, 0.0, 6.888900992682116e-05, INF]),
    # found by strategy "end_on" with HAIRLINE_RANDOM in the ninth session (disc, both caps; fixed
    # in the tenth): a segment folded back along the x axis (P0.y = -1.2e-7 the only offset) with
    # the ray running along it 0.057 off the axis inside the tube (r = 0.172). At the turn |p'| /
    # |p''| ~ 7e-9, above the near-cusp rule's 2^-36 (kNearCuspRatio): the discs flip through a
    # half-turn within ~1e-8 of u around a root of z', and the library's exit was 0.0077 along the
    # ray short of the exact 0.406364 (ball u0's far end). The near-cusp rule now also takes a
    # turn whose sweep is bounded within kNearCuspError of ball u0.
    "folded_axis_turn_above_near_cusp_ratio": (
        [[0.5624858412286122, -1.192092896e-07, 0.0, 0.17240785482721505],
         [0.0, 0.0, 0.0, 0.17240785482721505],
         [-0.4858213279909983, 0.0, 0.0, 0.17240785482721505],
         [0.026876612405879685, 0.0, 0.0, 0.17240785482721505]],
        [1.2730547875876495, -0.057469554744676375, 0.0, 0.0, -3.99999999999991, 8.477318422068289e-07, 0.0, INF]),
    # found by strategy "thin" with HAIRLINE_RANDOM in the tenth session (disc, both caps): the ray
    # runs within 1e-13 of end disc 0's plane, 1e-12 rad off it; N's roots next to the end are one
    # cluster 2e-11 of u wide, whose witness put its point from the frame's W / z' (z' ~ 1e-15
    # there) 2.5e-7 before the solid's entry (3 tol): the world segment places it now.
    "end_plane_cluster_witness_placed_by_frame": (
        [[-0.6945827251862249, 0.0, 0.0, 0.0008467435890030783],
         [1.0, 0.0, 0.0, 0.0008467435890030783],
         [0.0, -0.5, 0.9171078103265402, 0.0008467435890030783],
         [-0.9999999999999999, 0.0, 1.192092896e-07, 0.0008467435890030783]],
        [-0.6945827251951927, 7.953461329105145, 0.0, 0.0, 1.1275328744974197e-12, -1.0, 0.0, INF]),
    # found by this session's third exploration run (strategies degenerate, thin, far, curly; disc,
    # both caps), all one cause, which the witness placement fix above had made visible: a cluster
    # witness decided by the frame where W = 0 and z' ~ 1e-16 (noise, the ray nearly parallel to
    # disc u) is outside disc u by the world segment's offset; placed there it became a point past
    # the solid (0.68 along the ray in the first). The world offset now rejects such a witness.
    "witness_noise_decided_p0_equals_p1": (
        [[0.0, 0.0, 0.17253028199040332, 0.27759947551455416],
         [0.0, 0.0, 0.17253028199040332, 0.27759947551455416],
         [0.05, 0.9768643695707988, 0.5573923216472769, 0.27759947551455416],
         [0.7974696966843742, -0.32653138478611854, 0.0, 0.27759947551455416]],
        [-3.534350296223917, 0.2531070918048099, 0.2136713357259644, 0.0, 0.993264021960462, -0.09781512925501257, 0.06211910469213213, INF]),
    "witness_noise_decided_thin_planar_start": (
        [[0.0, 0.8452637930763389, 0.0, 0.0009673246477324978],
         [0.0, 0.7010515425833406, 0.0, 0.0009673246477324978],
         [-0.7910353033798581, -0.36810064187209945, 0.0, 0.0009673246477324978],
         [0.0, 0.26419960592719627, -0.7914394243746559, 0.0009673246477324978]],
        [0.48718199318781596, 0.8452637930763389, 1.1091623463002553, 0.0, -0.40215108052914883, 0.0, -0.9155733222572828, INF]),
    "witness_noise_decided_far": (
        [[329.32019780981983, -381.06916282345213, -124.85171733182423, 0.22462468684966333],
         [330.0277997377741, -381.25586944644846, -126.02534669313181, 0.22462468684966333],
         [330.0277997377741, -381.0691627638475, -124.91241976082712, 0.22462468684966333],
         [330.0277997377741, -381.25586944644846, -125.7384240144252, 0.22462468684966333]],
        [330.4244408476797, -377.5355927898765, -127.04126229864666, 0.0, -0.06082456491418067, -0.8946500542196373, 0.44260778663259037, INF]),
    "witness_noise_decided_planar_x": (
        [[0.90625, 0.5, 0.28125, 0.12453024584396492],
         [0.90625, 1.3125, 0.53125, 0.12453024584396492],
         [0.90625, 0.6015625, 0.109375, 0.12453024584396492],
         [0.90625, 1.2109375, 0.703125, 0.12453024584396492]],
        [4.116093764763235, -1.5411344158441773, 0.39740624999999996, 0.0, -0.8031428286996501, 0.5957865361925566, 0.0, INF]),
    # found by strategy "thick" in the tenth session's sixth exploration run (disc, both caps; it
    # fails on the ninth session's code too): end tangent P3 - P2 = 6e-8 (above kFannedEndTangent),
    # the ray parallel to end disc 1's plane 7e-7 off it; the cluster of N by u = 1 was solved
    # again on its stretch, whose end at u = 1 (N within noise of 0, z' below the stretch's
    # rounding) took the end ball's chord end: an entry 0.19 r early. Such an end is checked on the
    # world segment now, as a fold candidate is.
    "stretch_end_at_near_fanned_end_took_chord_end": (
        [[0.0, -0.034968825944253656, 0.0, 1.385377956701854],
         [0.0, -0.4575743205312024, -0.22429257179446543, 0.5156998010393422],
         [5.96046448e-08, 0.47505636007600205, -0.35948013838495285, 1.525482332797389],
         [0.0, 0.47505636007600205, -0.35948013838495285, 0.9904034602070124]],
        [-7.057822339579513e-07, 0.3600726909918927, -1.495522655653237, 0.0, 0.000631452655020969, 0.0, 999.9999999998006, INF]),
    # found by strategy "tapered" in the tenth session's seventh exploration run (disc, both caps;
    # it fails on the ninth session's code too): r = 0.2 u^3 with P0 == P1, the ray 2.6e-17 off the
    # zero-radius tip P0; the chord rule at an end without tangent took the end ball's chord, which
    # the frame's D (rounded to 0) made a point: a touch the exact tip test (append_tip_touches)
    # rejects. A zero-radius end is left to that test now.
    "tip_without_tangent_chord_point": (
        [[0.0, 0.20411823468746593, -5.7568787350278126e-08, 0.0],
         [0.0, 0.20411823468746593, -5.7568787350278126e-08, 0.0],
         [-0.5182555269239114, 0.0, 0.0, 0.0],
         [-0.9787595910908031, 0.0, 0.07434680173379982, 0.2]],
        [-2.357123702464452, -0.19029152165275534, -5.7568787350278126e-08, 0.0, 0.9862881539026944, 0.16503235280154963, 0.0, INF]),
    # found by strategy "thick" in the tenth session's ninth exploration run (disc, closed caps;
    # it failed on the ninth session's code too; fixed in the tenth): P0 == P2 and P1 == P3, so
    # p' = 3 (P1 - P0) (1 - 2u)^2, a straight segment that stalls at u = 1/2 without turning. The
    # judge's "ball" variant is [30.0564, 306.5991] (|d| = 0.001), ball u = 1/2's chord; the library
    # had its exit at 306.6332, 1.5 tol beyond, from a piece's end at the edge of N's noise cluster
    # about u = 1/2, taken for a rim point (the chord end of its ball), where the ray's point lies
    # in the middle of that disc. Cluster edges are not rim points now.
    "symmetric_stall_ball_exit": (
        [[-0.015484920796160817, -0.32228273818135533, -0.3591498905488737, 0.11590487062075003],
         [0.0, -0.38440024637180903, -0.3589043619328709, 0.05872767473293824],
         [-0.015484920796160817, -0.32228273818135533, -0.3591498905488737, 0.2175547512571279],
         [0.0, -0.38440024637180903, -0.3589043619328709, 0.1614417862904249]],
        [-0.17607021725888783, -0.35244860769382647, -0.3590306554989227, 0.0, 0.001, 0.0, 0.0, INF]),
    # found by strategy "secondary" in the tenth session's eighth exploration run (disc, both caps;
    # it failed on the ninth session's code too; fixed in the eleventh): an end tangent P1 - P0 of
    # 6e-8 (above kFannedEndTangent), the ray 6e-8 off disc 0's plane and parallel to the disc at
    # u0 = 5.9e-15, where z' has a root inside N's noise cluster [0, 1.9e-7]. The exact solid has a
    # gap [0.6612, 0.8634]. The chord rule's "discs on both sides" had taken disc u0's whole chord
    # (each side asked only to sweep half the chord, not to close it to kChordSweepGap r), and the
    # piece through the cluster had joined u = 0's candidates (s -0.37, -0.38) to the discs past
    # it; the cluster's sweep now splits at the root of z' and the pieces are cut at it.
    "near_fanned_end_parallel_disc_gap": (
        [[0.0, -5.96046448e-08, 0.0, 1.2919964344137438],
         [0.0, 0.0, 0.0, 1.2919964344137438],
         [-0.22807672944478358, 0.27245014311621296, 0.5, 1.2919964344137438],
         [0.0, 0.0, -0.38661532493261985, 1.2919964344137438]],
        [1.2327949452626212, 9.074412658501159e-17, -0.3866153249326196, 0.00012919964344137438, -0.4227865464948585, -1.0803095053655898e-07, 0.9062292955444219, INF]),
    # found by the eleventh session's near_fanned strategy in its first exploration run (disc, both
    # caps; it failed on the tenth session's code too): an end tangent P1 - P0 of 4.7e-7, the ray
    # through P0 nearly parallel to end disc 0 (z'(0) = 5.3e-17, z' = 0 at u = 1.35e-17). The stretch
    # [0, 1.9e-7] is re-solved; its piece begins with the noise cluster at u = 0, where the ray's
    # point in disc 0 lies 10 r out, and s_at took the chord end on that side (an exit 0.2 = r past
    # the exact 3.93793): past the root of z' inside the cluster W / z' comes in from the other side.
    "near_fanned_end_pole_in_cluster": (
        [[-0.7448687130295468, 6.103515625e-05, 0.0, 0.2],
         [-0.744868362409114, 6.134145959681592e-05, 0.0, 0.3333333333333333],
         [-0.6649829732372465, 0.284833288832232, -0.9829491616347563, 0.48305027601236206],
         [0.0, 0.5090749566858781, 0.0766675304756379, 0.3883367025454594]],
        [0.8548854219285305, -1.8311513662444063, -3.0975404991549462, 0.0, -0.4062421826303926, 0.4650187841359501, 0.7865906301580368, INF]),
    # found by the near_fanned strategy in the eleventh session's second run (disc, both caps; it
    # failed on the tenth session's code too): an end tangent of 6.3e-9 (5e-9 of the span), the ray
    # through P0 along -y, the radius falling from 0.0816 at r' = -0.095. The local in-plane rule's
    # sliver reached the whole range, and its end sweep, clipped to the end ball's chord, put the
    # exit at P0 + r0, 1.03 tol past the exact 2.44688 (the discs shrink away from the end). The
    # end sweep now reaches only as far as the discs stay the end ball (kStretchSweepDrift).
    "near_fanned_tapering_end_sweep": (
        [[0.6998635942512577, 0.0, 0.4948063864064294, 0.08158665402664364],
         [0.699863596230668, -6.013601306326637e-09, 0.4948063864064294, 0.05],
         [6.103515625e-05, 0.0, -0.6042861677586714, 0.3322698334667046],
         [0.0, 0.0, 0.8188199206475644, 0.08158665402664364]],
        [0.6998635942512577, 2.3653299141341164, 0.4948063864064294, 0.0, 0.0, -1.0, 0.0, INF]),
    # found by the near_fanned strategy in the eleventh session's third run (disc, both caps; it
    # failed on the tenth session's code too): an end tangent P3 - P2 of 1.3e-7 along z, the ray
    # horizontal, so parallel to end disc 1 exactly, and 3e-8 above it. The discs next to the end
    # cross the ray 2.3 r from their centres: no hit. add_sweep took W0's sign from a clipped range
    # 1.9e-4 wide, whose W carries ulps of |x| through x' (+1.2e-19 against the world's negative
    # sign), and swept the whole end chord: an invented hit. The world's sign is taken now.
    "near_fanned_parallel_end_disc_sweep_sign": (
        [[0.9843581807612733, 0.6926400059182278, 0.0, 0.3354937469446062],
         [-0.5821156181769361, -0.7769176243486586, -0.023464849848964908, 0.3354937469446062],
         [-0.26791320420735765, 0.0, -0.8863717137816901, 0.3354937469446062],
         [-0.26791320420735765, 0.0, -0.886371583645551, 0.3354937469446062]],
        [2.649264959658645, -0.009352175277564767, -0.8863715539052762, 0.0, -0.9965617952175903, 0.08285281113332166, 0.0, INF]),
    # found by the near_fanned strategy in the eleventh session's fifth run (disc, both caps; it
    # failed on the tenth session's code too): P0 == P2 and P1 4.7e-7 from them, so near u = 0
    # p' ~ 3 (T + u^2 (P3 - P0)), and the ray nearly parallel to disc 0: its crossings with the
    # discs there lie 1e7 away, no hit. The frame's z' had a root at u = 9.4e-8 that the world
    # segment does not have, and its one-sided sweep toward the end invented [2.3139, 2.4726].
    "near_fanned_spurious_slope_root": (
        [[0.0, 0.9979050093363946, -0.31622874308128146, 0.08354236450324382],
         [-4.6663648397269235e-07, 0.9979039070443557, -0.3162290646341394, 0.3333333333333333],
         [0.0, 0.9979050093363946, -0.31622874308128146, 0.46947492591039813],
         [0.8446088300972052, -0.9844332997482916, -0.9670290413960219, 0.4761768953177438]],
        [-0.1629586899923016, 0.4195048407252061, 2.0005021290291234, 0.0, 0.0694634765906487, 0.2521525703981466, -0.9651911244212455, INF]),
    # found by the near_fanned strategy in the eleventh session's fourth run (disc, both caps; it
    # failed on the tenth session's code too): P1 == P3 and P2 5.6e-13 from them (end 1 fanned,
    # the segment stalling at its far end). The entry came out 0.29 early (1.6984 against the
    # exact 1.98685) from a root of the frame's z' at the stalled end that the world segment's z'
    # does not have; closed by the same rule as near_fanned_spurious_slope_root.
    "stalled_end_spurious_slope_root": (
        [[0.11157354169857059, 0.0, 0.0, 0.30166115063946036],
         [0.40101457251282135, 0.0, -0.7248318100233124, 0.30166115063946036],
         [0.4010145725133801, 0.0, -0.7248318100243223, 0.30166115063946036],
         [0.40101457251282135, 0.0, -0.7248318100233124, 0.30166115063946036]],
        [-1.3498206321510617, 0.0007179422639996137, -1.6915886763795505, 0.0, 0.8750116533785869, 0.0, 0.4841018554515896, INF]),
    # found by the near_fanned strategy in the eleventh session's sixth and seventh runs (disc,
    # both caps; both failed on the tenth session's code too): a fanned end (tangent 3.7e-12 along
    # z; 5.5e-10 in y-z), the ray along -x exactly parallel to the end disc and 2.7e-9 (3e-11) off
    # its plane, over the end point. The fan's discs hold only the wedge's half of the end ball's
    # chord, up to x = 0 (exits 3.14474, 2.27439); the fanned end's chord rule had taken the whole
    # chord, an exit 1 r past. fanned_end_wedge decides a ray parallel to the end disc now.
    "fanned_end_parallel_ray_wedge_half": (
        [[-0.9212337834691056, -0.09380311031560118, 0.0, 0.3333333333333333],
         [0.17423175164679594, -5.960464477539063e-08, 0.8613034252322165, 0.5],
         [0.0, -0.46766943338239286, 0.05049624733079652, 0.3333333333333333],
         [0.0, -0.46766943338239286, 0.05049624733448632, 0.30730599228656086]],
        [3.144738843413715, -0.46766943338239286, 0.05049625002699202, 0.0, -1.0, 0.0, 0.0, INF]),
    "fanned_start_parallel_ray_wedge_half": (
        [[0.0, 0.006, -0.6805185873696522, 0.11986551034525873],
         [0.0, 0.006000000000007924, -0.6805185879225562, 0.11986551034525873],
         [0.1, 0.0, 0.056350759958594177, 0.11986551034525873],
         [0.14946540645618467, 0.550755828642973, 0.7, 0.11986551034525873]],
        [2.27439284171035, 0.005999999999983114, -0.6805185873383301, 0.0, -1.0, 0.0, 0.0, INF]),
    # found by the near_fanned strategy (twelfth session's first run): end tangent 1.4e-5 of the
    # span at u = 0, the ray exactly parallel to end disc 0 and 1.4e-7 r off its plane (just past
    # kChordPlaneOffset). The discs of u in (0, 1e-7) sweep the chord's far half, where N (~W0^2,
    # 1e-24 against a floor of 2.5e-15) is noise: all crossings ended at the fan's hinge, 0.68 r
    # short. add_sweep is taken wherever |W0| <= sqrt(noise_N) (kSweepNoiseReach).
    "near_fanned_parallel_end_disc_sweep_in_noise": (
        [[0.0, 1.0, 1.0, 0.5],
         [0.0, 1.0, 1.0000141421356237, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5]],
        [-1.5909902576697252, -0.23743686707646483, 1.000000068901836, 0.0, 0.7071067811865475, 0.7071067811865475, 0.0, INF]),
    # found by the near_fanned strategy (twelfth session's second run): P1 == P3, end tangent 1e-5
    # at u = 1, z' with a double root there (the ray normal to P1 - P0) and W' = 0 there too; the
    # ray parallel to end disc 1, 2.6e-8 r above it. The double root's sweep model lacked W''s
    # e^2 term: its finite end was the end point's own s, and the sweep took the end ball's chord
    # from its start to there, 0.26 r outside the solid (the discs sweep only past W'' / (2 a),
    # beyond the chord).
    "double_slope_root_sweep_keeps_w_curvature": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 1e-05, 0.25],
         [0.0, 0.0, 0.0, 0.5]],
        [-1.6793786053180502, -1.14904851942814, 1.2919094247258044e-08, 0.0, 0.7071067811865475, 0.7071067811865475, 0.0, INF]),
    # found by the near_fanned strategy (twelfth session's third run): P0 == P2 == P3, P1 1e-6
    # above them (every disc horizontal, a cusp at u = 1/3), the ray through P0 in end disc 0's
    # plane. z' = 0 throughout, and the in-plane rule's W(0) came out 5e-22 of the frame's rounding
    # against a floor of 2.6e-26 (noise_W counts |x x'|, here 1e-22): no root of W at u = 0, and
    # disc 0's chord [1.5, 2.5] was reported as the cusp disc's [1.509, 2.491]. The in-plane
    # rule's floor counts the frame's rounding of x and y.
    "in_plane_w_root_within_frame_rounding": (
        [[0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 1.0000000000000002e-06, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.25]],
        [-1.872658355138089, -0.7022468831767834, 0.0, 0.0, 0.9363291775690445, 0.3511234415883917, 0.0, INF]),
    # found by the near_fanned strategy (twelfth session's fourth run): a fanned end 0 whose
    # tangent (1e-11) points along the ray, P0 == P3, P2 one unit off. The fan's discs turn through
    # a plane parallel to the ray: they hold the end ball's chord but for [s_a, s_T] (0.84 r), where
    # a re-solved stretch's piece from u = 0 to a fold ran through it. fanned_end_wedge decides
    # that case too, in two pieces.
    "fanned_end_wedge_in_two_pieces": (
        [[0.0, 0.0, 0.0, 0.25],
         [2.9999999999999997e-12, -5e-12, 8e-12, 0.25],
         [-1.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [-0.5371106495481697, 1.1006229607229285, -1.5606941559676062, 0.0, 0.3, -0.5, 0.8, INF]),
    # found by the tapered strategy (twelfth session, general run): the ray passes 2e-16 from a
    # zero-radius tip (R0 = R1 = 0) along its tangent. The frame's x there (4e-15) is rounding, and
    # the round solver's D floor, relative to x^2, let a sliver of balls (u ~ 5e-8, r ~ 6e-16)
    # through: an invented interval 3.7e-9 long. The floors now count the frame's absolute
    # rounding of x and y (kFrameRoundingUlps).
    "round_tip_along_tangent_within_rounding": (
        [[0.0, -0.4716777429111517, 0.7196241785243367, 0.0],
         [0.0, 0.0, 0.0, 0.0],
         [0.0, 0.0, -0.9776781296226642, 0.07642822350389082],
         [0.0, 0.21041503043284648, 0.0, 0.263610398379243]],
        [0.0, 2.3418479575223805, -3.572885169988577, 0.0, 0.0, -2.740943715692615, 4.181773253944451, INF]),
    # found by the near_fanned strategy in the eleventh session's eighth run (KNOWN_FAILURES until
    # the twelfth): a fanned end 0 (tangent 3.5e-12), the exact solid has a gap [2.7682, 3.0000]
    # that a re-solved stretch's piece (fixed in the eleventh session) and the range's own chord at
    # the root of z' next to the end (u = 4e-18) covered. Fixed with the fan's sliver: the wedge
    # stands for the discs there, and the z'-root rule off a fanned end takes the wedge, not a chord.
    "fanned_end_gap_covered_by_stretch_piece": (
        [[0.7046053852800771, 0.0, 0.31235073095695287, 0.5],
         [0.7046053852767036, 0.0, 0.31235073095802646, 0.5],
         [0.0, 0.9742833980751651, -0.8394613049094719, 0.5],
         [0.0, 0.8, 0.8306280805696518, 0.5]],
        [1.2212600797239204, -2.469265209274784, 1.935864590760729, 0.0, -0.17221797328949356, 0.8230884030915948, -0.5411713687661125, INF]),
    # found by the near_fanned strategy (twelfth session's sixth run): a fanned end 0 (tangent
    # 1e-9 along x), the ray's direction turning the fan through one normal to it at u = 1.9e-10.
    # The wedge decided the fan's two pieces, but N's noise joined the piece from u = 0 across that
    # root of z', and its chord end from past the root covered the gap [1.99833, 2.0] (3.4e-3 r).
    # Candidates within the fan's sliver (kFanSliver |T| / |a|) are the wedge's.
    "fanned_end_sliver_candidates_are_the_wedges": (
        [[0.0, 0.0, -1.0, 0.5],
         [-1e-09, 0.0, -1.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5]],
        [-0.5995, 1.0, -2.6, 0.0, 0.3, -0.5, 0.8, INF]),
    # found by the near_fanned strategy (twelfth session's eighth run; the session's two-piece
    # wedge had broken it): P0 == P1, a fanned end 1 (tangent 1e-9), the ray along z through P3,
    # the fan's normals turning through z's plane. s_a = s_T (both planes hold the ray's point at
    # P3): the two pieces made the whole chord [1.5, 2.5], where the discs hold only its half
    # [2.0, 2.5]. The two pieces are decided only where s_a and s_T lie clearly apart.
    "fanned_end_wedge_ray_through_the_end_point": (
        [[0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [3e-10, 0.9999999995, 8.000000000000001e-10, 0.5],
         [0.0, 1.0, 0.0, 0.5]],
        [0.0, 1.0, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the twelfth session's seventh run (KNOWN_FAILURES until
    # the fifteenth; disc, closed caps): P0 == P2, so end 0's fan turns from T = P1 - P0 (4.9e-10)
    # towards b = P3 - P2, and the ray along z through P0 lies in the plane through P0 normal to b,
    # the fan's limit. The exact solid is the half chord [2.0, 2.5]; the library reported [2.0,
    # 2.0000116]. Fixed with the next case's rule.
    "fanned_end_ray_in_the_fans_limit_plane": (
        [[0.0, 0.0, 0.0, 0.5],
         [1.5e-10, -2.5e-10, 4.0000000000000007e-10, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.5, 0.0, 0.5]],
        [0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the fourteenth session's first run (KNOWN_FAILURES until
    # the fifteenth; disc, both caps): the same configuration with an end tangent of 1e-5 (P0 ==
    # P2, P1 - P0 = (0, 1e-5, 1e-10), the ray along z through P0 in the plane normal to P3 - P2).
    # The exact solid is the half chord [2.0, 2.5]; the library reported [2.0, 2.000003] (closed)
    # and only the exit at 2.000003 (open). Against the range's largest |x'| (3, from P3 - P2) the
    # ray lay in the normal planes (kInPlaneSlope), so only W's root at u = 0 placed a chord;
    # against end 0's own tangent it is tilted by 1e-5, and the discs over u in [0, 7.5e-3] sweep
    # the half chord. A range in-plane by its own measure but not by an end's tangent shorter than
    # kInPlaneEndTangentRatio of it is now halved towards that end, each part solved on its own.
    "near_fanned_end_ray_in_the_limit_plane": (
        [[0.0, 0.0, 0.0, 0.5],
         [0.0, 9.9999999995e-06, 9.999999999500002e-11, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 1.0, 0.0, 0.5]],
        [0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the twelfth session's fifth run (KNOWN_FAILURES until
    # the fifteenth; disc, both caps): P0 == P2 == P3, P1 1e-6 from them, so every disc is normal
    # to P1 (a cusp at u = 1/3); the ray through P0 is parallel to the discs but for a tilt of
    # 4.4e-17 rad (d.P1 = -4.4e-23 exactly). The discs next to each end sweep only the half chord
    # on one side of P0: the exact solid is [1.5, 2.0] (with the cusp's disc taken for its ball,
    # [1.5, 2.4907]). world_slope counted that z' as unresolved (kWorldSlopeUlps: below 8 ulps of
    # |d||p'|), and the in-plane rule took the ray for lying in disc 0's plane and reported its
    # whole chord [1.5, 2.5]. Now the world segment's z' coefficients in double-double place its
    # sign (world_slope_sign): W's root at the segment's end reaches past it, and the end sweep
    # runs where z' keeps one sign from the end to the far disc, not only where it is resolved.
    "near_point_segment_parallel_within_ulps": (
        [[0.0, 0.0, 0.0, 0.5],
         [3.0000000000000004e-07, -5.000000000000001e-07, 8.000000000000002e-07, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.25]],
        [0.0, -1.695996608010176, -1.0599978800063599, 0.0, 0.0, 0.847998304005088, 0.5299989400031799, INF]),
    # found by the near_fanned strategy in the fifteenth session's first run: the mirror image of
    # the case above (P0 == P1 == P3, P2 1e-6 from them, r0 = 0.25), the same ray. Fixed with it.
    "near_point_segment_parallel_within_ulps_reversed": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.5],
         [3.0000000000000004e-07, -5.000000000000001e-07, 8.000000000000002e-07, 0.5],
         [0.0, 0.0, 0.0, 0.5]],
        [0.0, -1.695996608010176, -1.0599978800063599, 0.0, 0.0, 0.847998304005088, 0.5299989400031799, INF]),
    # found by the tapered strategy in the fifteenth session's general exploration (round, both
    # solids' reference; fails on the fourteenth session's code too): a tip at P3 with r ~ (1 -
    # u)^3 (r0 = 0.25, r1 = r2 = r3 = 0), the curve and the ray in the plane x = 0, the ray along z
    # 3.3e-16 from the tip. It crosses the centre curve at 1 - u = 1.1e-16, inside a ball of radius
    # 3e-49: a touch at t = 3 that tip_crossing's chord bound (~1e-44) could not certify, and the
    # round solid's any hit said False. Now two components of W vanishing identically and the
    # third changing sign certify it. (The reference's disc solid had missed it too: the chord at
    # the irrational common root of P and Q is decided by D's exact sign there, _sign_at_root.)
    "line_through_a_cubic_tip_in_its_plane": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.0],
         [0.0, 0.0, 0.0, 0.0],
         [0.0, 1.0, 0.0, 0.0]],
        [0.0, 0.9999999999999997, -3.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the fifteenth session's fourth run (KNOWN_FAILURES until
    # the sixteenth; disc, both caps): a nearly fanned end 0 (P1 - P0 = (1.4e-6, 0, 8.6e-11)), P2 ==
    # P3, the ray along z 0.125 from P0. The exact solid's first interval ends at 1.8749999 (the
    # rim of a disc next to end 0); the library's ended at 1.8750518 (u = 2.3e-8), 2.1e-4 r too
    # late: a fold of s on the re-solved stretch [0, 5.6e-8] (its world_stretch cubics), where
    # the discs' plane crossings run to 1.87477. The stretch's y is -0.125 throughout but for
    # 9e-15, so its coefficients, stored as values about -0.125, kept y' to four digits and W / z'
    # (y y' / z' here) to three. The stretch now takes x', y', z' from its double-double control
    # points (OwnDerivatives), before they are rounded.
    "near_fanned_end_stretch_keeps_its_derivatives_digits": (
        [[0.0, 1.0, 1.0, 0.25],
         [1.4142135597389171e-06, 1.0, 1.0000000000863167, 0.25],
         [0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [0.0, 1.125, -1.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the sixteenth session's first run (disc, both caps; it
    # failed on the fifteenth session's code too): a fanned end 0 (P1 - P0 = (3.1e-10, -4e-16, 0),
    # its sliver u < 5.2e-7), the ray 3.5e-15 from P0 at t = 2.00001, parallel to end disc 0's
    # plane (e.T = 0). The exact solid is one interval [1.66050, 2.29630]; the library reported a
    # gap of 3.3e-13 (1.1e-12 r) in it at t = 2.00001: the piece of N from u = 0.384 ended at the
    # noise cluster [0, 4.2e-7] next to the end (t = 2.0000099999996692), whose re-solve left all
    # its candidates, inside the fan's sliver, to the wedge, the half chord from s_a
    # (2.0000099999999996); the piece's own s at the seam lay short of s_a by the drift of the
    # fan's centres from P0, just over seam_gap. A piece's new end at a re-solved stretch inside a
    # decided fan's sliver now runs on into the wedge, as one reaching the end itself does.
    "fanned_end_seam_inside_the_sliver_runs_on_into_the_wedge": (
        [[0.0, -5.960464477539063e-08, 0.0, 0.29628503444766724],
         [3.145690774300296e-10, -5.960464518288894e-08, 0.0, 0.08694632769826707],
         [4.382728720208175e-11, -0.2046872018914676, -0.5639661792988829, 0.456048798005528],
         [0.0, -0.5812210709299367, 1.0, 0.2829802988800621]],
        [-2.4250277115258483e-07, -0.18720052757068076, -1.9912297669764882, 0.0, 1.2125078108838342e-07, 0.09359976598418807, 0.9956099054387169, INF]),
    # found by the near_fanned strategy in the eleventh session's ninth run (KNOWN_FAILURES until
    # the sixteenth; disc, both caps; it failed on the tenth session's code too): a fanned end 0
    # (tangent 4.3e-11), a root of z' at u = 1.3e-10 inside the range, the ray 2.8e-11 off that
    # disc's plane. The exact solid has a gap [2.81532, 2.81538] (3.7e-4 r) that the chord rule's
    # chord, accepted because W(u0) is within the frame's noise (w_tol0) though one side is short,
    # covered. The root lies inside the fan's sliver (kFanSliver |T| / |a|), off the end by more
    # than the root tolerance: its discs are the fan's, whose part the wedge gives (as for a root
    # placed off the end), not a chord. Fixed with the next case.
    "fanned_end_noise_chord_hides_gap": (
        [[-0.42203592905251275, -6.103515625e-05, 0.0, 0.15],
         [-0.4220359290173464, -6.103515625e-05, 2.3661119335903696e-11, 0.15],
         [-0.5601656956752165, 0.0, -0.9086770139658369, 0.15],
         [0.0, 0.706322325363987, 0.4991987801904727, 0.15]],
        [-3.2374146599964426, -0.12705273690945798, -5.1108187351908455e-11, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the near_fanned strategy in the sixteenth session's second run (disc, both caps;
    # it failed on the session's starting code too): a fanned end 0 (P1 - P0 = (0, 1.25e-10, 0)),
    # the ray nearly along -T through x = P0.x. The exact solid has a gap [2.21008, 2.21164] (5e-3
    # r) between the wedge's two pieces; a root of z' at u = 1.2e-10, inside the fan's sliver
    # (2e-7) but off the end by more than the root tolerance, took the end ball's whole chord
    # [1.8917, 2.5249]. Such a root's discs are the fan's: the wedge's part where it decides.
    "fanned_end_slope_root_inside_the_sliver_takes_the_wedge": (
        [[0.35748428883921535, 0.6390204932289594, -0.01259814837337836, 0.32491881690505225],
         [0.35748428883921535, 0.6390204933543129, -0.01259814837337836, 0.20376637267799674],
         [6.103515625e-05, 0.11091535469500191, -1.192092896e-07, 0.5],
         [-0.9999999999999999, 0.8342488136928266, -0.5971436904765887, 0.3419646220435809]],
        [0.35748428883921535, 2.8484523030020443, -0.03219543346763831, 0.0, 0.0, -0.9997071400813607, -0.024199877486189385, INF]),
    # found by the near_fanned strategy in the sixteenth session's third run, against that
    # session's first version of the rule above (the session's starting code passed it): a
    # fanned end 0 (tangent 3.5e-10), the ray nearly along -y passing 0.366 from P0, outside the
    # end ball (r0 = 0.333). A root of z' inside the fan's sliver took the wedge, whose chord of a
    # ball the ray misses is a single point: a touch at t = 2.27288 that no solid has. The rule now
    # asks that the end ball meet the ray (D > 0 at the end), as does the seam rule before it.
    "fanned_end_slope_root_inside_the_sliver_off_the_end_ball": (
        [[-0.5694707821191533, -0.4261145469575055, -0.4261145469575055, 0.3333333333333333],
         [-0.5694707818678445, -0.4261145472037598, -0.4261145469575055, 0.05],
         [-0.5694707821191533, 0.0, -0.4261145469575055, 0.37535938161250276],
         [0.07528359839485721, 0.412790698406319, 0.0, 0.5]],
        [-0.5695772399868891, 1.846765419646738, -0.059701737778883456, 0.0, 2.0856529198568982e-07, -0.9999999999999728, 1.0428264594978902e-07, INF]),
    # found by the near_fanned strategy in the sixteenth session's fourth run (disc, both caps; it
    # failed on the session's starting code too): a nearly fanned end 1 (P3 - P2 = (3e-8, 0,
    # -6.6e-9), 3.1e-8 of P2 - P1), the ray through P3 (4.6e-17 off it) and 9.6e-10 rad off end
    # disc 1's plane. z' = 3 d.T + 6 (1 - u) d.a has its root 1.8e-17 of u from the end, where
    # 1 - 1.8e-17 rounds to 1: the root was dropped as off the segment, and the half chord
    # [2.8011, 2.8511] before P3 that the discs between it and the end sweep was missed (a whole
    # radius). Such a root now gives that sweep: from the end disc's crossing to the chord's end
    # on the side of W / z' (W's sign from the world segment).
    "near_fanned_end_root_of_slope_below_us_resolution": (
        [[0.0, -0.4150658128298853, 0.0, 0.05000000000000001],
         [-0.410109118815022, 0.37329997683913274, 0.526155028516849, 0.05000000000000001],
         [-0.500379181973379, -0.4610724125728608, 6.616795042242753e-09, 0.05000000000000001],
         [-0.5003791522648225, -0.4610724125728608, 0.0, 0.05000000000000001]],
        [-0.5003791549404091, -3.3121764445833115, 5.959161285230178e-10, 0.0, 9.384387753463409e-10, 1.0, -2.0901241127382107e-10, INF]),
    # found by the near_fanned strategy in the sixteenth session's fifth run (disc, both caps; it
    # failed on the session's starting code too): a fanned end 0 (tangent 4.4e-10), the curve in
    # the plane z = 0, the ray along x at z = 0.116 over P0. z' = p'_x has a root at u = 3.6e-5
    # (from P3's x, outside the fan's sliver, 6.2e-7), where |p'| is only 1.5e-4 and z'' 1e5 times
    # below z'''; the ray lies 2.7e-9 from that disc's plane. The one-sided sweep's first-order
    # model (add_sweep), used over 1e-4 of u (kSweepModelWidth), reached the ball's chord end
    # 2.74390 where the discs, their planes turning 1e4 times as fast as u moves, stop at 2.7435375
    # (a fold at u = 6.2e-5): an exit 7.3e-4 r late, inside a gap of the solid. The model's reach
    # is now also kept within kSweepModelWidth of z''s own scale, |z'' / z'''|.
    "fanned_end_sweep_model_in_the_slopes_own_scale": (
        [[0.0, 0.0, 0.0, 0.49999999999999994],
         [3.4262733072769253e-10, -2.6966569611332996e-10, 0.0, 0.49999999999999994],
         [0.0, 0.7070800700791744, 0.0, 0.49999999999999994],
         [-0.26952770435551254, 0.7580572456662815, 0.0, 0.49999999999999994]],
        [-2.7445682519878587, 0.0, 0.11647223172557901, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the secondary strategy in the sixteenth session's last general exploration (disc,
    # both caps; KNOWN until the seventeenth session): a ray along x from a point of end disc 1's
    # rim (0.125 from P3), parallel to that disc (d.T = 0 exactly: T = P3 - P2 = (0, 2.2, -0.05))
    # and within 1e-16 of its plane. The exact solid does not meet it: the discs next to the end
    # sweep the chord only on the other side of the plane. The library reported an exit at t =
    # 3.7e-9: in the in-plane case W's cluster reaching the end was taken for the ray lying in the
    # discs' planes, and the ball's chord stood. That part now takes the one-sided sweep
    # (add_sweep), which, the frame's W there being exactly 0, takes the limit W0 -> 0 with the
    # world's sign (world_w_sign). The two after it: the origin one ulp lower in y, on the other
    # side of the plane (inside the sweep: an exit at 0, and going -x an exit at 0.0889), which
    # the old chord got within the tolerance too (3.7e-9 and 2e-10 off): they guard the limit's
    # other sign, where a sweep to the wrong side would miss the ray's part.
    "end_disc_parallel_within_ulps_from_its_rim": (
        [[-1.0, 1.0, 0.0, 0.25],
         [-1.0, -1.2, 0.0, 0.25],
         [1.0, -1.2, 0.05, 0.25],
         [1.0, 1.0, 0.0, 0.125]],
        [1.044453431911512, 1.0026545071198236, 0.11679831327223601, 0.0, 1.0, 0.0, 0.0, INF]),
    "end_disc_parallel_within_ulps_from_its_rim_other_side": (
        [[-1.0, 1.0, 0.0, 0.25],
         [-1.0, -1.2, 0.0, 0.25],
         [1.0, -1.2, 0.05, 0.25],
         [1.0, 1.0, 0.0, 0.125]],
        [1.044453431911512, 1.0026545071198234, 0.11679831327223601, 0.0, 1.0, 0.0, 0.0, INF]),
    "end_disc_parallel_within_ulps_from_its_rim_other_side_backwards": (
        [[-1.0, 1.0, 0.0, 0.25],
         [-1.0, -1.2, 0.0, 0.25],
         [1.0, -1.2, 0.05, 0.25],
         [1.0, 1.0, 0.0, 0.125]],
        [1.044453431911512, 1.0026545071198234, 0.11679831327223601, 0.0, -1.0, 0.0, 0.0, INF]),
    # found by the thin strategy in the fifteenth session's third general exploration (disc, both
    # caps; KNOWN until the seventeenth session): end disc 0 (r = 1e-3) normal to P1 - P0 = (0, 1,
    # 1.1e-16), the ray along z through P0, so 1.1e-16 rad off that disc's plane; z' has a root at
    # u = 5.5e-17, and the discs before it sweep the half chord [1.0, 1.001] from P0 up. The
    # library reported disc 0's whole chord [0.999, 1.001]: the in-plane end sweep needs z' of one
    # sign out to the drift's limit, which the root breaks. It now sweeps both sides of that root
    # (add_in_plane_end_sweep_across_root). The one after it: the same segment reversed (the root
    # at 1 - 5.5e-17, which rounds to 1; the ray through P3, where W is 0), failing before too.
    "end_disc_parallel_within_ulps_root_of_slope_next_to_end": (
        [[0.0, 0.0, 0.9999999999999999, 0.0009999999999999998],
         [0.0, 1.0, 1.0, 0.0009999999999999998],
         [0.0, 0.0, 0.0, 0.0009999999999999998],
         [0.0, 0.0, 0.0, 0.0009999999999999998]],
        [0.0, 0.0, -1.1102230246251565e-16, 0.0, 0.0, 0.0, 1.0, INF]),
    "end_disc_parallel_within_ulps_root_of_slope_next_to_end_reversed": (
        [[0.0, 0.0, 0.0, 0.0009999999999999998],
         [0.0, 0.0, 0.0, 0.0009999999999999998],
         [0.0, 1.0, 1.0, 0.0009999999999999998],
         [0.0, 0.0, 0.9999999999999999, 0.0009999999999999998]],
        [0.0, 0.0, -1.1102230246251565e-16, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the near_fanned strategy in the seventeenth session (a developer's random run; disc,
    # both caps; fails on the sixteenth session's code too): a nearly fanned end 1 (P3 - P2 =
    # (-4.2e-10, 7.1e-10, -1.1e-9), just over kFannedEndTangent), the ray along y through P3. The
    # exact solid has a gap (2.0, 2.00041) (8e-4 r); z' has a root at 1 - u = 2.7e-5, too close to
    # the end for discs on both sides to sweep its chord, where the frame's W, -2.3e-13, lay within
    # its noise (3.6e-13), so the ray was taken for lying in that disc's plane and the chord
    # covered the gap. The world segment's W, of one sign across the root's uncertainty, now says
    # it is not. Of 150 variations of it (tests' reference), 38 failed before, 14 after (all among
    # the 38).
    "near_fanned_end_one_sided_root_of_slope_within_ws_noise": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [4.242640687119286e-10, -7.071067811865477e-10, 1.0000000011313708, 0.5],
         [0.0, 0.0, 1.0, 0.5]],
        [0.0, -2.0, 1.0, 0.0, 0.0, 1.0, 0.0, INF]),
    # found in the seventeenth session among 150 random variations of the case above (disc, both
    # caps; all three fail on the sixteenth session's code). The first: a piece of N ending where a
    # re-solved noise cluster begins took its s there from the frame's W / z' (z' = -6e-7, s off by
    # 1.4e-10) while the cluster's solve took the world segment's, and the two left a gap of 1.4e-10
    # that is not in the solid (two crossings reported): such an end now counts as a seam
    # (cut_spans flags it) and both sides place it alike. The other two: a piece of N in a
    # re-solved cluster next to the end runs across a root of the world's z' (1 - u ~ 5e-6) that
    # the frame's z' (~1e-17) does not show; s = z + W / z' runs off to opposite infinities on its
    # two sides, and the piece as one interval covered gaps of 1.4e-4 r and 1.8e-4 r. Such a piece
    # is now two, each out to that disc's chord end on its side, its candidates placed by the
    # world segment (detail::slope_root_in_piece).
    "near_fanned_end_piece_ends_at_resolved_cluster": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [1.702020253048307e-10, -4.959207057687411e-10, 1.0000000011313708, 0.5],
         [0.0, 0.0, 1.0, 0.5]],
        [0.0019724738539297917, -2.0, 0.9998740208100133, 0.0, 0.0, 1.0, 0.0, INF]),
    "near_fanned_end_piece_across_world_slope_root": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [1.808604012244431e-11, -1.950760618484028e-11, 1.0000000011313708, 0.5],
         [0.0, 0.0, 1.0, 0.5]],
        [-6.724727509386108e-10, -2.0, 1.0, 0.0, 0.0, 1.0, 0.0, INF]),
    "near_fanned_end_piece_across_world_slope_root_rim_past_it": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [1.720849793919613e-11, -3.158622639926793e-11, 1.0000000011313708, 0.5],
         [0.0, 0.0, 1.0, 0.5]],
        [0.0, -2.0, 1.0, 0.0, 0.0, 1.0, 0.0, INF]),
    # found by the near_fanned strategy in the sixteenth session's sixth run (disc, both caps;
    # KNOWN until the seventeenth session): a nearly fanned end 0 (P1 - P0 = (0, -9.1e-6, 4e-6)),
    # the ray 1e-4 rad off end disc 0's plane. The exact solid has a gap [2.71884, 2.82538] (0.44
    # r), which the library covered. (The sixteenth session's note put a root of z' at u ~ 3e-10
    # inside the piece: the world's z' has none there, its roots are at -1.9e-17 and 1.28.) The
    # re-solved cluster [0, 8.4e-8] has a root of N at u = 6.4e-12 that is N's noise (N ~ 1e-24
    # there; the true rim point is at u ~ 6e-16), where the frame's W (1e-20 against the world's,
    # of the other sign) put the rim point at the chord's far end. At a root of N whose z' is below
    # the range's rounding the side now comes from the world segment's offset where that lies
    # inside the disc.
    "near_fanned_end_piece_across_a_root_of_the_slope": (
        [[0.0646479425638653, 0.3860631845252891, 0.5, 0.24519337359958748],
         [0.0646479425638653, 0.386054041823343, 0.5000040118007592, 0.0759939909917369],
         [0.6898290169485723, 0.4567327946172337, 0.0, 0.3167763792560847],
         [1.0, -0.48961975390053813, 0.25, 0.2688668180121215]],
        [2.349243370615439, -0.30342284518336826, -1.0713056663868161, 0.0, -0.7558598148831427, 0.2630826303664449, 0.5995527248243426, INF]),
    # found in the seventeenth session among random variations of near_fanned cases (disc, both
    # caps; fails on the session's starting code): next to a nearly fanned end 0, z' has roots at
    # u = -2.1e-6 (just before the end) and 8.3e-6 (inside). add_end_sweep, for a root of z' just
    # beyond an end, swept from the end disc's crossing to its far disc's at u = 1e-4 as if s were
    # monotone there, across the inner root's pole, and covered a gap of 0.034 r; it now needs
    # the world's z' at the far disc of the end's sign. (Over five sets of 150 variations the
    # failures went 12, 10, 11, 4, 6 -> 1, 2, 1, 0, 1.)
    "near_fanned_end_sweep_across_an_inner_root_of_the_slope": (
        [[0.0, 0.0, 1.0, 0.5],
         [1.2648699651390365e-11, -1.7669580359550773e-11, 1.0000000011313708, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 1.0, 0.0, 0.5]],
        [0.0, -2.0, 1.0000000008987397, 0.0, 3.331816847010001e-07, 0.9999975424364098, 3.100042298914584e-06, INF]),
    # found in the seventeenth session among random variations of near_fanned cases (disc, both
    # caps; fails on the session's starting code): a fanned end 1 (tangent 3.2e-10), the ray along
    # y 1e-9 from P3, 1.7e-10 rad from parallel to the plane normal to a = P2 - P1. The fan's wedge
    # took its discs' last plane for that one; they keep ~1e-3 rad from it, which for so flat a ray
    # moves their crossings by far more than the wedge's picture allows, and the wedge's second
    # piece covered the gap (2.0000013, 2.0001949) (4e-4 r). A wedge now decides only for a ray at
    # least kFanPlaneAngle from that plane. (With it the five sets of 150 variations have no
    # failure left.)
    "fanned_end_wedge_ray_nearly_parallel_to_the_last_plane": (
        [[0.0, 1.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [1.0185997217405933e-10, -1.6976662029009892e-10, 1.0000000002716265, 0.5],
         [0.0, 0.0, 1.0, 0.5]],
        [-1.0498944700864375e-09, -2.0, 0.9999999999400826, 0.0, 0.0, 1.0, 0.0, INF]),
    # found by the secondary strategy in the seventeenth session's general exploration (disc,
    # both caps): a regression of that session's own first fix, passing on its starting code. A
    # planar segment (x = 0, P0 == P1) and a ray along x from inside it: every disc contains the
    # ray's direction (d.T = 0 at end 1 exactly), so the ray meets the discs where it lies in
    # their planes, at W's roots, in their balls' chords. The in-plane case's new rule for an end
    # disc exactly parallel to the ray sent W's cluster at end 1 to add_sweep, which adds nothing
    # for discs that are not tilted (z'' = z''' = 0), and the exit came out at 0.687 for 0.891; the
    # rule now asks the world's d.p'' or d.p''' at that end to be nonzero.
    "in_plane_end_parallel_untilted_discs_keep_their_chords": (
        [[0.0, 0.0, 0.0, 0.9021238207535377],
         [0.0, 0.0, 0.0, 0.9021238207535377],
         [0.0, 0.0, 0.3125, 0.9021238207535377],
         [0.0, 0.5, 0.0, 0.9021238207535377]],
        [0.0, 0.5732421874999999, 0.1171875, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the near_fanned strategy in the seventeenth session's second random run (disc, both
    # caps; fails on the session's starting code too): a fanned end 0 (tangent 8e-10), the ray
    # missing the end ball. A root of z' placed off the end took the fan's wedge, computed with
    # the end ball's D clamped to 0: the single point of a chord the ray does not have, a touch at
    # t = 3.39973 where the solid is missed. That rule now needs the end ball to meet the ray, as
    # the sliver rules do.
    "fanned_end_root_off_the_end_wedge_of_a_missed_ball": (
        [[-0.4328427388316193, -0.5477380330182972, 0.903124052437557, 0.05],
         [-0.4328427386837697, -0.547738032613225, 0.9031240530884752, 0.2643852410858735],
         [0.1, 0.0, -0.10850606138484742, 0.34484366287899226],
         [0.8069714055061787, -0.8043630786239597, -0.9196292668861314, 0.07430711329083489]],
        [1.0108018123805416, -3.2726243135793616, 2.3355914814171332, 0.0, -0.4216327229258381, 0.8097257587309353, -0.4081299334841229, INF]),
    # found by the near_fanned strategy in the seventeenth session's third random run (disc, both
    # caps; fails on the session's starting code too): a fanned end 0 (tangent 4.5e-11), the ray
    # through P0's neighbourhood, z' = 0 at u = 1.5e-9. In the in-plane case W's cluster [0,
    # 6.6e-9] has the world's z' resolved at both ends but of opposite signs, so it fell to the
    # balls' chords: the end ball's whole chord, an entry at 3.78245 for 4.0. Such a part now takes
    # add_stretch_sweep's two sides about the root where it can.
    "fanned_end_in_plane_cluster_across_a_root_of_the_slope": (
        [[0.7805434692219677, -0.31515483353818696, 0.12340981680248775, 0.3325295612506371],
         [0.7805434691973614, -0.31515483355787816, 0.12340981683294928, 0.3101835581928384],
         [0.8039040067856891, -0.5026791147371944, 0.0, 0.1706304644123785],
         [-0.29666092930331034, -1.192092896e-07, -0.3329436909807443, 0.4436473801817616]],
        [3.0261249354028155, 1.6930791455008103, -2.519998552034435, 0.0, -0.5613953665452119, -0.44925725651679943, 0.6949842875120027, INF]),
    # found by the end_on strategy in the seventeenth session's second general exploration (disc,
    # both caps): a regression of that session's rule for a one-sided root of z' (passing on its
    # starting code). A thick symmetric segment (P0 == P2, P1 == P3: p' = 0 to second order at u =
    # 1/2) and a ray in its plane: z'' vanishes with z' at u = 1/2, so the root's uncertainty
    # spanned the range, and W's world signs at the range's ends (alike) dropped the chord at the
    # stationary point: a gap of 1.3e-11 reported at t = 0.82313. The rule now applies only where
    # the root is placed to within kSweepModelWidth of u.
    "thick_symmetric_in_its_plane_keeps_the_stationary_chord": (
        [[0.0, 0.40946088594790175, 0.0, 0.25],
         [0.5, 0.0, 0.0, 0.25],
         [0.0, 0.40946088594790175, 0.0, 0.25],
         [0.5, 0.0, 0.0, 0.2421875]],
        [-0.3868383244723087, 0.7262512120619686, 0.0, 0.0, 0.7736766489446174, -0.6335806522281336, 0.0, INF]),
    # found by the degenerate strategy in the seventeenth session's second general exploration
    # (round; KNOWN_FAILURES until the eighteenth session): a zero-radius tip at P0 (r = 0.70 u,
    # |p'| = 3.08), the ray along x 4.5e-10 from it, nearly along the tip's cone. The balls that
    # meet the line (u in (1.475, 1.557) e-10, radius 1e-10) are far below the frame's rounding, and
    # tip_crossing tried only the ball of the closest approach (u = 1.416e-10), which misses it by
    # 0.9%: a touch-sized crossing at t = 1.99999999909 missed. It now tries, failing that, the
    # point where r most exceeds the distance. The same segment with r1 = 0.2265625 (a narrower
    # cone) misses the line: the second entry.
    "tip_crossing_past_the_closest_approach": (
        [[0.0, 0.0, 0.0, 0.0],
         [0.0, 1.0, 0.23046875, 0.234375],
         [0.0, 0.0, 0.0, 0.234375],
         [0.0, 1.0, 0.0, 0.234375]],
        [-1.9999999991055728, 4.47213595499958e-10, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    "tip_cone_narrower_than_the_line_misses": (
        [[0.0, 0.0, 0.0, 0.0],
         [0.0, 1.0, 0.23046875, 0.2265625],
         [0.0, 0.0, 0.0, 0.234375],
         [0.0, 1.0, 0.0, 0.234375]],
        [-1.9999999991055728, 4.47213595499958e-10, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the eighteenth session's variations of the case above (disc, both caps; failing on
    # its starting code too): a zero-radius tip 82 from the origin (r = 0.71 u), the ray 5.4e-14
    # from it and 5.6e-4 rad from its discs' planes. The candidate range next to the tip held no
    # piece the solver found, and tip_crossing's disc bound (the line's distance times 1 + 1 /
    # |cos phi|, 1800 here) failed every disc, while one holds a chord 1.2e-14 long at t = 2: it
    # now searches, failing that, the discs of the balls that meet the line for one that holds a
    # point of it, in double-double (world_witness). With r1 0.85 times as large the cone misses
    # the line: the second entry.
    "tip_crossing_disc_nearly_in_the_line": (
        [[49.10253907120765, -50.43838958403404, 81.96617764338222, 0.0],
         [50.01800626611767, -50.868950892536226, 82.13837700282072, 0.23741874341665187],
         [49.10253907120765, -50.43838958403404, 81.96617764338222, 0.24028201860820403],
         [50.030117393523625, -50.80866899637256, 81.91626158616884, 0.24482504686544368]],
        [49.84384660667225, -48.65586447259491, 82.48873612331754, 0.0, -0.3706537677322748, -0.8912625557195772, -0.26127923996765695, INF]),
    "tip_crossing_disc_nearly_in_the_line_narrower_cone_misses": (
        [[49.10253907120765, -50.43838958403404, 81.96617764338222, 0.0],
         [50.01800626611767, -50.868950892536226, 82.13837700282072, 0.20180593190415408],
         [49.10253907120765, -50.43838958403404, 81.96617764338222, 0.24028201860820403],
         [50.030117393523625, -50.80866899637256, 81.91626158616884, 0.24482504686544368]],
        [49.84384660667225, -48.65586447259491, 82.48873612331754, 0.0, -0.3706537677322748, -0.8912625557195772, -0.26127923996765695, INF]),
    # found by the degenerate strategy in the seventeenth session's general exploration (disc, both
    # caps; KNOWN_FAILURES until the eighteenth session): a straight segment along (2, 0, 1) whose
    # parameter turns back at u = 1/2 (P0 == P1, P2 = -P3: p' = 0 there, a cusp), the ray along y
    # through the cusp point, tilted 1.1e-9 rad towards z. The exact solid is the half chord [2.0,
    # 2.125] that the discs next to the cusp, folded to one side of its plane, hold (the limit
    # plane's reading), or the ball's chord [1.875, 2.125] (the literal one). The cusp lay at the
    # seam of two candidate ranges (their splits halve [0, 1]), where the in-plane halving towards
    # it from both sides found 1e-4 of the chord and neither range saw the turn; the cusp's ball now
    # stands for it there, as for a near-cusp inside a range (`near_cusp`).
    "cusp_fold_ray_through_the_cusp_tilted_1e9": (
        [[0.0, 0.0, 0.0, 0.125],
         [0.0, 0.0, 0.0, 0.125],
         [-0.5, 0.0, -0.25, 0.125],
         [0.5, 0.0, 0.25, 0.125]],
        [-0.125, -2.0, -0.06250000215049256, 0.0, 0.0, 1.0, 1.075246281495776e-09, INF]),
    # found by the eighteenth session's variations of the case above (disc, both caps; failing on
    # its starting code too): a straight segment folding back at u0 = 0.68675 (p' = 0), the ray
    # perpendicular to it (to rounding) in the plane of the discs next to the fold. W's cluster
    # about u0 spans 2.7e-5 of u, too long for the stretch sweep (kStretchSweepDrift), and the
    # world's d . p' there, 3.6e-13 of |p'| and of one sign, dropped the part: the whole chord
    # [1.70788, 2.29212] missed. Where the world's slope is within kInPlaneSlope, the balls' chords
    # now stand for such a part.
    "straight_fold_ray_perpendicular_in_the_folds_plane": (
        [[-0.2019858903871234, -0.08934100074299128, -0.04229696697256863, 0.3127575607147721],
         [-0.17317771522676575, -0.07659876813717455, -0.036264375136761395, 0.2904792880366478],
         [0.20001256470612716, 0.0884681729885667, 0.04188374161808844, 0.321678233085704],
         [-0.146435496990525, -0.06477033529597875, -0.030664406152078248, 0.250738184523205]],
        [0.8272055781844276, -1.2379918751595118, -1.3353303143643347, 0.0, -0.41360278909185333, 0.618995937580175, 0.6676651571818616, INF]),
    # found by the same variations (disc, both caps; failing on the session's starting code too):
    # the first case's segment shifted 30 units out, where P2 - P0 is no longer exact, so that p'
    # nearly vanishes at u = 1/2 (a near-cusp: its discs turn through a half-turn there and sweep
    # its ball), the ray in the fold's plane to within 1.6e-3 and 1e-12 rad. The near-cusp lay at
    # the seam of two candidate ranges, each halved towards it: a touch at t = 2.0093 reported for
    # the ball's chord [1.88884, 2.13415].
    "near_cusp_at_the_seam_of_two_ranges": (
        [[30.78793842684256, 38.21902508132332, -31.865279639401482, 0.11705120671138575],
         [30.78793842684256, 38.21902508132332, -31.865279639401482, 0.12734598372967462],
         [30.28793842684256, 38.21902508132332, -32.11527963940148, 0.1268653705799373],
         [31.28793842684256, 38.21902508132332, -31.615279639401482, 0.10358848500452122]],
        [31.49602137544897, 37.467804136574465, -33.597454058333895, 0.0, -0.4154937552779178, 0.36989822468018474, 0.8309875105580717, INF]),
    # found by the same variations (disc, both caps; failing on the session's starting code too):
    # the planar cubic cusp (0, 0), (1, 1), (0, 1), (1, 0) rotated and so rounded (|p'(1/2)| ~
    # 1e-16, against the frame's rounding of 8e-16), the ray near the cusp point nearly in the
    # plane across p''. The re-solved stretches about the cusp were the frame's restrictions, whose
    # rounding turned the discs about the fold the wrong way: an entry 6.5e-4 r early. A stretch
    # where p' comes within the frame's rounding of 0 is now taken from the world segment.
    "near_cusp_stretch_from_the_world_segment": (
        [[0.3475897860032843, -1.4453568064866562, 0.9417096667024065, 0.05867468765237732],
         [0.5360685998443322, -2.8066458979344056, 1.2754277307001947, 0.0506064663879507],
         [1.0229199830049995, -1.9559970492461214, 1.4738521922462486, 0.055435286473028235],
         [-0.13926159715738307, -2.2960056551749406, 0.7432852051563527, 0.047985662920640194]],
        [-0.7028065142364658, -2.429738091341465, 2.739535617801025, 0.0, 0.6567341282055585, 0.08803833921993262, -0.7489656438565665, INF]),
    # found by the secondary strategy in the eighteenth session's last general exploration (disc,
    # both caps; failing on the session's starting code too): a planar segment (y = 0), the ray
    # along y from 1.1e-16 off P3, 6e-17 outside end disc 1's plane and parallel to every disc.
    # It meets a disc only in that disc's plane, where W = 0 exactly, and the world gives W one
    # sign from the end inwards: no disc holds a point of it. The frame's W, within its noise at
    # the end, gave disc 1's chord (an exit at 0.25). The mirror image (the origin 1.1e-16 on the
    # other side, inside the plane of a disc 2e-17 of u from the end) exits at 0.25: the second.
    "untilted_end_disc_parallel_ray_just_outside": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25],
         [0.5, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.75, 0.25]],
        [-1.1102230246251565e-16, 0.0, 0.75, 0.0, 0.0, 1.0, 0.0, INF]),
    "untilted_end_disc_parallel_ray_just_inside": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25],
         [0.5, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.75, 0.25]],
        [1.1102230246251565e-16, 0.0, 0.75, 0.0, 0.0, 1.0, 0.0, INF]),
    # found by the secondary strategy in the eighteenth session's last general exploration (disc,
    # both caps; failing on the session's starting code too, fixed in the nineteenth): a thick
    # segment (r = 0.74 throughout, P0 = (0, 0.3125, 0)), the ray along x from inside the solid,
    # exactly parallel to end disc 0 (P1 - P0 has no x) and 1e-17 off its plane. The exact exit is
    # 0.52687: the discs next to end 0 meet the ray at 0.52687 - 6.9e-18 / u, running to -inf. N's
    # noise cluster [0, 1.0e-7] was solved again, where the restricted W at the end, +7.9e-18, is
    # the restriction's rounding with the wrong sign: W / z' ran the discs out to disc 0's rim, an
    # exit at 0.66154 (0.135 late). Such a cluster within the one-sided sweep's model width is now
    # the sweep's (add_sweep, whose sign of W comes from the world segment), not solved again.
    "secondary_thick_exit_late_next_to_end_0": (
        [[0.0, 0.3125, 0.0, 0.7410812976333803],
         [0.0, 0.0, 0.125, 0.7410812976333803],
         [0.25, 0.0, 0.0, 0.7410812976333803],
         [0.375, 0.0, 0.0, 0.7410812976333803]],
        [0.03372713414634146, 0.21722560975609756, -0.23818597560975607, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the near_fanned strategy in the seventeenth session's own random run (disc, both
    # caps; failing from then on, fixed in the nineteenth by the rule above): a nearly fanned end 0
    # (P1 - P0 = (0, 1.4e-8, 0), above kFannedEndTangent), the ray along -z, exactly parallel to end
    # disc 0, through its neighbourhood. The exact solid is [2.18102, 2.78011]; the library entered
    # at 2.11835 from a root of N at u = 1.4e-11 inside the re-solved cluster [0, 4.7e-7], N's
    # noise there (the world puts the ray's point inside disc u, 0.25 of its radius from the rim).
    "near_fanned_end_noise_root_of_N_inside_its_disc": (
        [[-0.563234971200702, 0.3929171220430725, 0.0, 0.4273657651771313],
         [-0.563234971200702, 0.39291713638415615, 0.0, 0.15035871428337366],
         [-0.34908117450533493, -0.9707414393090374, -0.22504063841596778, 0.3920050232369969],
         [1.0, 0.5345346903358594, 0.13172039336174657, 0.5]],
        [-0.29275361397867866, 0.3929150896909863, 2.4492330461657463, 0.0, 0.0, 0.0, -1.0, INF]),
    # The nineteenth session's variations of that case (scripts/variations.py parallel 1; disc,
    # both caps). The first failed on the session's starting code: the ray along x passes end disc
    # 0's rim, exactly parallel to it, and misses the solid; a touch was invented at u = 1.6e-17.
    # The second passed there and failed on a first version of the rule: the ray parallel to end
    # disc 1, whose noise cluster [1 - 3.3e-7, 1] the sweep stood for with its first-order end,
    # 1e-7 past the crossing where the piece beyond the cluster ends (a gap); the sweep now
    # reaches that disc's crossing (taken from the world segment, as the piece's end is).
    "parallel_end_ray_past_the_rim_no_touch": (
        [[0.0, 0.3125, 0.0, 0.2],
         [0.0, 0.0, 0.125, 0.2],
         [0.25, 0.0, 0.0, 0.2],
         [0.375, 0.0, 0.0, 0.2]],
        [-0.0754095717515328, 0.23822190366246768, -0.18569524084383085, 0.0, 1.0, 0.0, 0.0, INF]),
    "parallel_end_cluster_swept_to_the_piece_beyond": (
        [[0.31093075020999433, -0.029620762701006775, -0.004834082669670605, 0.9333716777220182],
         [0.3829033857097287, -0.09491290798297394, 0.05476908236074895, 0.4611179596883494],
         [0.0, 0.04642535154497454, 0.1329946831229466, 0.6279915045441948],
         [0.0, 0.3125, 0.0, 0.6789791383790373]],
        [-2.23777730270113, 0.5045407958528494, 0.3842047369542852, 0.0, 1.0, 0.0, 0.0, INF]),
    # ... and one failing on the starting code at end 1 (an exit 0.028 late, 380 tol).
    "parallel_end_1_thick_exit_late": (
        [[0.34815233823198577, 0.029055905209817656, 0.01822861980930379, 0.7410812976333803],
         [0.18484213841978195, 0.04526779333365589, 0.022318728618200567, 0.7410812976333803],
         [0.0, 0.08216181435011584, 0.15804370761833872, 0.7410812976333803],
         [0.0, 0.3125, 0.0, 0.7410812976333803]],
        [-1.8939669800852212, -0.05575222927474432, -0.5367031160614667, 0.0, 1.0, 0.0, 0.0, INF]),
    # ... the reversed base segment (scripts/variations.py parallel 6, case 51; failing on the
    # starting code): the ray along x exactly parallel to end disc 1, 1e-18 off its plane, whose
    # frame W and z' there are both 0. The exact solid is [2.52238, 3.00859]; the piece's fold
    # candidate at u = 1 took W / z' = 0 / 0 for the centre, an entry 0.098 early (and a gap of
    # 6.7e-8 where the piece met the end's sweep). s_at now takes the limit W' / z'' there.
    "parallel_end_1_zero_over_zero_takes_the_limit": (
        [[0.375, 0.0, 0.0, 0.7410812976333803],
         [0.25, 0.0, 0.0, 0.7410812976333803],
         [0.0, 0.0, 0.125, 0.7410812976333803],
         [0.0, 0.3125, 0.0, 0.7410812976333803]],
        [-2.424339684620226, 0.14318176771188665, -0.4232955807202834, 0.0, 1.0, 0.0, 0.0, INF]),
    # ... (parallel 4, case 28; failing on the starting code): the ray exactly parallel to end disc
    # 1 misses the solid, and any_hit said it hit: its closest-approach witness fell at u = 1 -
    # 1e-16, where z' = -1.5e-16 and W = -1.4e-17 are the frame's rounding. Witnesses in the frame
    # now hold only against their rounding (frame_point_in_disc).
    "parallel_end_1_miss_no_witness_from_rounding": (
        [[0.35985211220373875, 0.011693737920216834, 0.03433933267240183, 0.7410812976333803],
         [0.22508380703784153, 0.046018204347022834, 0.061423585011679084, 0.7410812976333803],
         [0.0, -0.21742207012083756, 0.011881380183961718, 0.7410812976333803],
         [0.0, 0.3125, 0.0, 0.7410812976333803]],
        [-1.1637836715998717, 0.2976625615376573, -0.6617653827683051, 0.0, 1.0, 0.0, 0.0, INF]),
    # ... (parallel 4, case 48, and parallel 6, case 0, the thin end-1 analogue; both failing on the
    # starting code): the ray along x past end disc 0's rim, exactly parallel to it and 1e-17 off
    # its plane, misses the solid. A candidate range 5.9e-8 wide at the end kept W there as
    # -1.6e-18 (rounding, a million times the world's and of the other sign), and the discs about
    # u = 1.28e-11 met the ray 1.25 early, inside their rims: a piece of N and a chord at W's root
    # there invented a touch. Within the one-sided sweep's model width of such an end both are
    # now the sweep's.
    "parallel_end_0_rim_no_piece_from_rounding": (
        [[0.0, 0.3125, 0.0, 0.18113680765674525],
         [0.0, -0.17528836619311272, 0.05353307342937565, 0.17826478545155605],
         [0.2844250723986461, -0.020412915599429513, 0.06404132122624519, 0.19679100933424032],
         [0.32062861756809913, -0.0218001966811533, -0.03905013896836816, 0.23752863555579606]],
        [-1.267857759836971, 0.3322604794260966, 0.1800556433055274, 0.0, 1.0, 0.0, 0.0, INF]),
    "parallel_end_1_thin_no_piece_from_rounding": (
        [[0.5057576768832411, 0.29942357051756757, 0.05799151827326961, 0.03],
         [0.22240698772431838, 0.20274388181065534, 0.2704283650763983, 0.03],
         [0.0, 0.1776491303816993, -0.13032918384570136, 0.03],
         [0.0, 0.3125, 0.0, 0.03]],
        [-1.1903866299785277, 0.29499401824155635, 0.01811334034319666, 0.0, 1.0, 0.0, 0.0, INF]),
    # ... (parallel 6, case 66; failing on the starting code): the ray from inside end disc 1's
    # neighbourhood, exactly parallel to it, misses the solid; an exit was invented at u = 1 -
    # 1.2e-12, by the same rounding.
    "parallel_end_1_origin_by_the_disc_no_exit": (
        [[0.000509536512460218, -0.08293800223867592, 0.10030580989011723, 0.19656009723756118],
         [0.1798769889662339, 0.10952252465704533, 0.2906406223795642, 0.17827414163874986],
         [0.0, -0.023103153368111445, 0.009617444677874287, 0.15717783139597402],
         [0.0, 0.3125, 0.0, 0.21345561561579435]],
        [0.037030997132721344, 0.31022720396662573, -0.07930978979455243, 0.0, 1.0, 0.0, 0.0, INF]),
    # The eighteenth session's untilted variations (scripts/variations.py untilted 1, cases 59 and
    # 32; failing on the session's starting code; fixed in the nineteenth): a planar segment
    # (y = 0), the ray tilted 9.5e-18 (9.4e-20) rad from normal to its plane, 1e-15 (1.1e-16)
    # from P3, misses the solid: the discs there cross it 1774 radii away or more. The ray's tilt
    # is below what world_slope resolves, so the in-plane part at the end fell to the balls'
    # chords (ball 1's, an interval of 0.5); the stretch sweep now takes z''s sign where the world
    # places it over the part, and its discs' crossings lie outside the chord.
    "untilted_tilted_1e-17_from_normal_misses": (
        [[0.0, 0.0, 0.75, 0.25],
         [0.5810270147407661, 0.0, 0.021852618490827865, 0.25],
         [-0.027232719561969085, 0.0, -0.03159642205021737, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [1.0095272491842563e-15, -1.0, -1e-16, 0.0, -9.527249184256126e-18, 1.0, 0.0, INF]),
    "untilted_tilted_1e-19_from_normal_misses": (
        [[0.0, 0.0, 0.0, 0.22912323525201922],
         [0.0, 0.0, 0.0, 0.2632590012424439],
         [0.5, 0.0, 0.0, 0.25114389090224654],
         [0.0, 0.0, 0.75, 0.23838304850275244]],
        [9.387661996193953e-20, -1.0, 0.7500000000000001, 0.0, -9.387661996193953e-20, 1.0, 0.0, INF]),
    # ... and its hit control (the first with the origin 1e-17 off the plane x = 0; failing on the
    # starting code, where the balls' chord [0.75, 1.25] stood): the discs next to P3 cross the
    # ray from t = 1.04962 on, to the chord's end, 1.25. The stretch sweep (add_stretch_sweep)
    # takes z''s sign where the world places it over the part (world_slope_sign), not only where
    # world_slope resolves it at both ends.
    "untilted_tilted_1e-17_part_of_the_chord": (
        [[0.0, 0.0, 0.75, 0.25],
         [0.5810270147407661, 0.0, 0.021852618490827865, 0.25],
         [-0.027232719561969085, 0.0, -0.03159642205021737, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [1e-17, -1.0, 0.0, 0.0, -9.527249184256126e-18, 1.0, 0.0, INF]),
    # found by the near_fanned strategy in the nineteenth session's first run (disc, both caps;
    # failing on the session's starting code): a fanned end 1 (P3 - P2 = (-2.5e-12, 0, 1.1e-11)),
    # a generic ray through end ball 1. The exact solid is [2.45587, 2.54874] and [2.64715,
    # 2.95431]; the library covered the gap (but for 2e-7): the re-solved stretch at the end holds
    # a root of the world's z' (the fan's normals turning through one normal to the ray) within
    # 1e-16 of u = 1, where u0 rounded to 1, and the end disc's crossing joined the part below u0
    # instead of the part above it (slope_root_in_piece; a candidate at u0 itself now goes by the
    # bracket's side).
    "fanned_end_slope_root_rounded_to_the_end": (
        [[-0.6855122814175538, 0.2216185960551751, 0.3563583712942415, 0.19127297918968],
         [-0.09022744117819825, 0.9550514074894525, -0.27939577993204245, 0.19127297918968],
         [0.00010000000249361422, -0.6262793770671831, -1.0947006062970562e-11, 0.19127297918968],
         [0.0001, -0.6262793770671831, 0.0, 0.19127297918968]],
        [-1.3174529039160556, -2.902539386730064, -0.30012485950528206, 0.0, 0.49772587773644605, 0.8598922349928595, 0.11337678259004048, INF]),
    # found by the near_fanned strategy in the nineteenth session's second run (disc, both caps;
    # failing on the session's starting code): P0 == P2 and P1 - P0 ~ 1.2e-12 (a fanned end 0 whose
    # discs turn on over ~1e-6 of u), a generic ray. The exact second interval enters at 3.467055
    # through end disc 0; the library entered at 3.466938 (23 tol early) from fold candidates of
    # S at u = 0 .. 1.1e-11 in the re-solved stretch, whose W / z' the frame's rounding moves by
    # 1e-4 there (x' and y' carry six times the rounding of x and y, against a tangent of 1e-12).
    # Such candidates now take the world's offset (frame_offset_error, kFrameOffsetPrecision).
    "fanned_end_fold_offset_below_the_frames_digits": (
        [[-0.08628188884759846, -1.0, 0.7180766603271347, 0.05],
         [-0.08628188884858967, -1.0000000000004754, 0.7180766603275658, 0.08308499026410843],
         [-0.08628188884759846, -1.0, 0.7180766603271347, 0.5],
         [0.2914582924670832, 0.0, 0.21630165373589016, 0.13588341252274527]],
        [2.990282258281672, -1.0237736843710334, -0.9036795577502278, 0.0, -0.8851534584601766, 0.0, 0.4652992101605038, INF]),
    # found by the near_fanned strategy in the nineteenth session's fourth run (disc, both caps;
    # failing on the session's starting code): a near-fanned end 1 (P3 - P2 ~ 9.8e-6), the ray
    # within 1.4e-17 of parallel to end disc 1, so that z' has its root 2.9e-18 of u before the end
    # (u0 rounds to 1). The exact solid is [3.393938, 3.643471] and [3.643693, 3.893004]: the discs
    # before the root sweep out to ball 1's near chord end, those after it from the end disc's
    # crossing to the far one. slope_root_in_piece split the piece only where both its ends' points
    # lie strictly inside their discs, and its lower end, a root of N, lay 2.8e-16 past its rim:
    # no split, an entry 0.0028 late and the gap covered. The ends now go by offset_in_disc.
    "near_fanned_end_slope_root_split_at_a_rim_end": (
        [[-0.6339378450937274, 0.9827062034147986, 0.8123084584800431, 0.31651879178095926],
         [0.0, -0.3333333333333333, 0.6316792306253358, 0.22433999797822224],
         [-0.08805052202740282, 0.9999912869944875, -4.460632533689731e-06, 0.14753468121579588],
         [-0.08805052202740282, 0.9999999999999999, 0.0, 0.24953324260590787]],
        [2.785563266119568, -0.020738334693283123, 1.9938200848788754, 0.0, -0.7887022370001407, 0.2801554653186457, -0.5472309353491147, INF]),
    # found by the near_fanned strategy in the eighteenth session's random run, on its final code
    # (disc, both caps; failing on that session's starting code too; fixed in the nineteenth by the
    # split rule above, its cause not traced further): a fanned end 1 (P3 -
    # P2 = (5.6e-10, 0, 6.4e-10)), the ray in the plane y = 0.5 through the end point P3. The exact
    # solid is one interval [2.51939, 2.70514]; the library has a gap of 1.6e-10 at t = 2.6122649,
    # between the fold of N's piece at u = 1 - 3.5e-6 (just outside the fan's sliver, 8.8e-7) and
    # the start of the sweep at u = 1 - 4e-8, which begins 4.1e-9 past end disc 1's plane, where the
    # plane normal to P2 - P1 is crossed. The fan's discs between those planes should carry the
    # interval across; not looked into further.
    "fanned_end_ray_through_the_end_point_gap_invented": (
        [[0.07022928405453244, 0.0, 0.3358451104553277, 0.25586575036187226],
         [0.0, -0.3828606212974107, 0.26369031733789394, 0.39496367790589526],
         [-0.5866373590450785, 0.5, -6.390035032989941e-10, 0.05],
         [-0.586637358488156, 0.5, 0.0, 0.09287364573654994]],
        [1.382657133679709, 0.5, -1.7163354423231898, 0.0, -0.7538647621773964, 0.0, 0.6570296190790927, INF]),
    # found by the near_fanned strategy in the nineteenth session's fifth run (disc, both caps;
    # failing on the session's starting code): a near-fanned end 0 (P1 - P0 ~ 2.2e-5), the ray
    # within 1e-12 of parallel to end disc 0. The exact exit is 3.915130 (the discs next to the end,
    # u = 5.4e-8); the library exited at 3.916318 (50 tol late) through the end disc's crossing as a
    # re-solved stretch computed it in double (s_at_end_disc's plane_offset, whose cancellation
    # grows as 1 / |e.T|), 1.2e-3 past the true 3.915071. Within kEndPlaneSlope of parallel it is
    # now computed in double-double.
    "near_fanned_end_disc_crossing_in_double_double": (
        [[-0.6189686810604339, 0.0, -0.6543490337299906, 0.23528488628623456],
         [-0.6189686810604339, 1.9325299450022652e-05, -0.6543594385976765, 0.23528488628623456],
         [0.0, 0.5856216437551542, 0.0, 0.23528488628623456],
         [0.8612559465318479, 0.946927243237536, 0.6607739840227844, 0.23528488628623456]],
        [2.246797237536715, 1.2645674064623051, 1.6943731742190975, 0.0, -0.7319721425451778, -0.32299501780456863, -0.5999091606328816, INF]),
    # found by the near_fanned strategy in the nineteenth session's sixth run (disc, both caps;
    # failing on the session's starting code): a fanned end 1 (P3 - P2 ~ 4e-11), the ray misses
    # the solid. Two roots of N 3.6e-13 of u apart inside the fan's sliver bounded a piece (a touch
    # of 0.107, 1.6 r) where the world has the ray cross those discs 20 radii out. A piece whose
    # middle the world puts outside its disc, where the frame's W / z' is not to be trusted there,
    # is now dropped as N's noise.
    "fanned_end_noise_piece_outside_its_discs": (
        [[-0.4825462791747118, -0.3220983831980687, 0.43017652913061855, 0.06764361176727601],
         [-0.6287468549356241, -0.6772935286631885, 0.8171453400129614, 0.06764361176727601],
         [0.4377191435864166, 0.7, 0.6338927248294998, 0.06764361176727601],
         [0.4377191436134995, 0.7, 0.6338927248003907, 0.06764361176727601]],
        [2.5073754846103045, -0.3295686111214031, 2.546541404238146, 0.0, -0.6842347302618312, 0.35574387821915937, -0.6366075141035574, INF]),
    # found by the end_on strategy in the nineteenth session's general run on b7fd8dc (disc, both
    # caps; passing on the session's starting code, failing from 64625d4 on): a straight tapered
    # segment and a ray along its axis, 0.077 off it, grazing end disc 1's rim. The exact solid is
    # [1.0, 3.136]; the end's candidate was dropped (a touch at 3.136 left) because the
    # frame-offset rule compared its error with the half chord, 0 at the rim; it is now compared
    # with the disc's radius.
    "end_on_axis_grazing_end_disc_keeps_its_candidate": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.6666666666666666, 0.0, 0.25, 0.25],
         [1.3333333333333333, 0.0, 0.5, 0.25],
         [2.0, 0.0, 0.75, 0.125]],
        [2.9016665358781246, -0.07667796495264041, 1.1935571527641775, 0.0, -0.9363291775690445, -0.0, -0.3511234415883917, INF]),
    # found by the thick strategy in the nineteenth session's general run on b7fd8dc (KNOWN until the
    # twentieth session): a straight segment along z folding back at u = 1/2 (P0 == P3 = 0,
    # P1 == P2 = (0, 0, 0.5)), r = 1, the ray along y tilted 1e-12 so that it crosses the plane
    # z = 0 (discs 0 and 1) at t = 1. The solid is [1.0, 2.0] by the limit planes at the fold and
    # [0.073, 2.0] by the ball there (SOLIDS.md's reading); the library reported [0.073, 1.927]: the
    # in-plane end sweep checked its discs' drift at disc 1 only, where the fold is back at P0,
    # and swept from disc 0 to disc 1 (1.2% of the chord). The drift is now bounded over the stretch
    # (world_drift); the fold's ball stays (the "ball" reading).
    "thick_fold_ray_tilted_1e-12_through_the_end_plane": (
        [[0.0, 0.0, 0.0, 1.0],
         [0.0, 0.0, 0.5, 1.0],
         [0.0, 0.0, 0.5, 1.0],
         [0.0, 0.0, 0.0, 1.0]],
        [0.0, -1.0, -1e-12, 0.0, 0.0, 1.0, 1e-12, INF]),
    # found by scripts/variations.py fold 2 (case 73; failing on the twentieth session's starting
    # code too): the same fold at x = -29.87, tapered, the ray across it parallel to every disc,
    # 1e-15 above the ends' plane from inside. The ray lies in the planes of the discs 7e-16 from
    # either end: exit 1.7646. The library gave only the fold's ball (exit 1.570): the third
    # derivative's d . p3 in double (3 P2 and 3 P1 rounded) called the end discs tilted, and the
    # ends' chords were dropped.
    "fold_ray_parallel_1e-15_off_the_ends_plane": (
        [[-29.870334240002837, 20.80022663817018, -0.5867826855933087, 0.704151963330989],
         [-29.870334240002837, 20.80022663817018, -0.10608893075284587, 1.0102615323704174],
         [-29.870334240002837, 20.80022663817018, -0.10608893075284587, 0.9941675356585249],
         [-29.870334240002837, 20.80022663817018, -0.5867826855933087, 1.089028993350488]],
        [-29.108400472885965, 20.53223822285794, -0.5867826855933077, 0.0, -0.9949212505431652, -0.1006563719673248, 0.0, INF]),
    # found by scripts/variations.py fold 6 (case 82; failing on the twentieth session's starting
    # code too): the fold at the origin, r = 0.05, the ray across it 1e-9 rad off its discs, through
    # the ends' plane at t = 0.0733 inside the discs. Exact [0.0733, 0.1183]; the library entered at
    # 0.0284: in a re-solved stretch of 4.6e-12 of u next to end 1 the local in-plane rule took the
    # chord of W's root, whose sliver it had from the frame's W', 1500 times the world's (what x and
    # y inherit of the frame's rounding, which noise_W does not count); the chord reached before the
    # ends' plane, where no disc lies. The rule now needs W' above that rounding.
    "fold_local_in_plane_chord_from_unresolved_slope": (
        [[0.0, 0.0, 0.0, 0.05],
         [0.0, 0.0, 1.0664417240439796, 0.05],
         [0.0, 0.0, 1.0664417240439796, 0.05],
         [0.0, 0.0, 0.0, 0.05]],
        [0.043648562355223124, -0.0628564977361181, -7.331616434117053e-11, 0.0, -0.7818326536450966, 0.6234883332463138, 1e-09, INF]),
    # found by the twentieth session's first near_fanned run (failing on its starting code and on
    # the nineteenth's too): a near-fanned end 1 (P3 - P2 ~ 4e-10), the ray along -z 1e-7 rad off
    # it. Exact [2.5344, 2.9035]; the library had a gap [2.781776, 2.781784] inside: the piece of
    # a re-solved stretch at the end ran into N's noise cluster at u = 1, whose end candidate the
    # world puts outside disc 1 (the ray crosses its plane far out), so the piece kept only its
    # other end, and the end's one-sided sweep stopped 8e-6 short of it. The piece's candidate is
    # now the cluster's inner edge (the world's point there, inside its disc).
    "near_fanned_end_1_piece_into_the_end_cluster_gap": (
        [[0.47988152329598166, 0.0, 0.9999999999999999, 0.45961413241227445],
         [-0.3246952959105939, 0.33524130907257743, 0.45961413241227445, 0.05376572513751572],
         [-0.2967480024210011, 0.3352413095032254, 0.47238751369649795, 0.31313628316822373],
         [-0.2967480024210011, 0.33524130907257743, 0.4723875136964979, 0.09495989537837174]],
        [-0.29674799925746903, 0.33524104149477446, 3.2541713239805037, 0.0, 0.0, 1.0068710136998267e-07, -0.999999999999995, INF]),
    # found by the twentieth session's fourth near_fanned run (failing on its starting code and on
    # the nineteenth's too): a segment in the plane x = 0 (to 1e-12) with a near-fanned end 1
    # (tangent 6.3e-9) and the ray along x, 2e-7 r off end disc 1's plane and parallel to it. The
    # fan's discs turn through the ray's plane 1.2e-9 of u from the end: the solid is that disc's
    # chord [1.6238, 2.3762]; the library reported nothing (any hit False). In the in-plane range
    # the end rule handed the part at the end to the one-sided sweep, which declined (the ray too
    # far off the end disc's plane for its model) and added nothing; a declined sweep now leaves the
    # part to the untilted rule (the balls' chords where the world's W changes sign over it).
    "near_fanned_end_1_in_plane_fan_chord_lost": (
        [[0.0, 0.0, 0.9553406569583562, 0.37614992988737794],
         [0.0, 0.0, 0.9553406569583562, 0.37614992988737794],
         [1e-12, 0.8801340481332409, 0.23937778576449742, 0.37614992988737794],
         [1e-12, 0.8801340460203835, 0.23937778576449742, 0.37614992988737794]],
        [-1.999999999999, 0.8801341195953456, 0.23937778576449742, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twentieth session's sixth near_fanned run (passing on the nineteenth session's
    # starting code, failing from 64625d4 on): a near-fanned end 1 (tangent 1e-7), the ray in end
    # disc 1's plane through P3's neighbourhood, within 6e-17 of parallel to it. The world's z' has
    # a root 1.2e-17 of u before the end, and disc 1's crossing lies 0.45 off its centre, outside
    # it: the piece below the root runs out to the chord's end, exit 2.4982. slope_root_in_piece
    # dropped the split because that end lies off its disc (and the frame-offset rule of 64625d4 had
    # dropped the end's own candidate, which had stood in for the chord end): exit 2.1938. An end
    # off its disc that lies within the root's final bracket now keeps the split.
    "near_fanned_end_1_slope_root_next_to_an_end_off_its_disc": (
        [[0.4298285233881851, 0.47490669775393735, 0.8434101350383836, 0.49999999999999994],
         [0.15624925885558416, -1.192092896e-07, -0.7618649826912365, 0.5],
         [3.126578754266701e-08, 0.9999999840667849, 0.1604041799116509, 0.3788353190304502],
         [0.0, 1.0, 0.1604041799116509, 0.3044486468832481]],
        [-0.9960793449170913, -0.9546089714171472, 0.1604041799116509, 0.0, 0.4540470722249453, 0.8909776968050073, 0.0, INF]),
    # found by the near_fanned strategy in the nineteenth session's third run (disc, both caps;
    # failing on the session's starting code too, not fixed): a near-fanned end 1 (P3 - P2 ~
    # 7e-12), the ray with d.z = 0. The exact solid is [2.48919, 3.40287]; the library exits at
    # 3.44231 (0.04 late): a root of N at u = 1 - 6.9e-13 inside the re-solved stretch [1 -
    # 7.2e-7, 1] is N's noise (the world puts the ray's point there inside disc u, whose discs
    # run on inside to the end disc's crossing), and as a rim point it took the chord end on the
    # side of the world's offset. Tried, both fixing this case: the world's point there with a
    # march (steps doubling) and bisection for the rim beyond it in the world (failed 4 of 150 of
    # scripts/variations.py fanned 2, none of fanned 1: the march crossed gaps where the discs
    # between leave the ray); the world's point with the end disc's, where the world puts that
    # inside too (58-72 of 150 of fanned 1..3 failed).
    # (KNOWN until the twentieth session's last fix: the root's point is the world's where the piece,
    # going on past the root, reaches an end disc the world has the ray cross inside it, the world's
    # z' of one sign on the way; passing on its final code.)
    "near_fanned_end_noise_rim_root_chord_end_late": (
        [[0.0, 0.0, 0.0, 0.16167851782010145],
         [0.9724414705400473, 0.4555986987424825, 0.0, 0.3333333333333333],
         [-0.6914512094464922, -0.12783520958711134, 0.7876262569691014, 0.34117221764892847],
         [-0.6914512094536982, -0.12783520958448613, 0.7876262569650851, 0.5]],
        [-2.249071252832977, 2.3959008889786895, 0.6451297890157955, 0.0, 0.5385871552734591, -0.8425698049268338, 0.0, INF]),
    # found by the twentieth session's fifth near_fanned run (failing on the nineteenth session's
    # starting code too), the same cause as the two above: a near-fanned end 0 (tangent 6e-12), the
    # ray crossing end disc 0 steeply; the exit is through end disc 0 at 3.402095. A root of N at
    # u = 1.5e-13 inside the re-solved stretch [0, 6.3e-7], whose point the world puts inside its
    # disc, took the chord end (exit 3.44385, 0.042 late): the piece runs on to the end disc.
    # (KNOWN until the twentieth session's last fix: the root's point is the world's where the piece,
    # going on past the root, reaches an end disc the world has the ray cross inside it, the world's
    # z' of one sign on the way; passing on its final code.)
    "near_fanned_end_0_noise_rim_root_chord_end_past_the_cap": (
        [[0.0, 0.3510059078376757, 0.7378786222028153, 0.05],
         [0.0, 0.3510059078376757, 0.7378786222007927, 0.42400935150254776],
         [-0.2618740455982803, -0.5254189323715422, -0.6145825637894226, 0.44299630161249853],
         [0.3840583775363353, -0.8143080737026103, -0.7538528673493752, 0.5]],
        [-1.501132366207427, 1.3008489593492145, -2.1547791703447614, 0.0, 0.44398784756986553, -0.2809337680428961, 0.8508531067014434, INF]),
    # found by the twentieth session's seventh near_fanned run (failing on the nineteenth session's
    # starting code too), the same cause again: a near-fanned end 1 (P3 - P2 ~ 7e-13), the ray
    # entering through end disc 1 at 3.003565. A root of N 1.6e-13 of u before the end, inside the
    # re-solved stretch [1 - 8e-7, 1], whose frame z' there is its rounding, took the chord end:
    # an entry 0.056 early.
    # (KNOWN until the twentieth session's last fix: the root's point is the world's where the piece,
    # going on past the root, reaches an end disc the world has the ray cross inside it, the world's
    # z' of one sign on the way; passing on its final code.)
    "near_fanned_end_1_noise_rim_root_chord_end_before_the_cap": (
        [[0.9545559705984492, 0.16264048216814397, -0.0036133167015897083, 0.05964725435160963],
         [0.5954176804604265, -0.9999999999999999, 0.0, 0.05964725435160963],
         [0.4356408913887293, -1.1750464430225454e-12, 1e-07, 0.05964725435160963],
         [0.43564089138802964, 0.0, 1e-07, 0.05964725435160963]],
        [-2.0835838360499057, -2.682806457776533e-05, -1.6412730497980197, 0.0, 0.8386924754135101, 5.620316540354791e-07, 0.5446052989867459, INF]),
    # found by the twentieth session's ninth near_fanned run (failing on the nineteenth session's
    # starting code too), the same cause: a near-fanned end 0 (P1 - P0 ~ 3e-11), the ray crossing
    # end disc 0 steeply, exit through it at 2.064998; a root of N 4.8e-12 of u from the end took
    # the chord end (exit 0.35 late). Fixed by the same rule.
    "near_fanned_end_0_noise_rim_root_runs_on_to_the_cap": (
        [[0.5872906956241581, 0.0, 0.1, 0.41553801035655574],
         [0.5872906955934266, -1.3733898299364611e-11, 0.09999999997809238, 0.41553801035655574],
         [-0.05984650622629695, -1.6214620913310223e-10, 0.0, 0.41553801035655574],
         [-0.052743497597749434, 0.0, -0.8065558290966743, 0.41553801035655574]],
        [0.5959277678172711, 1.4448499678045723, -1.2831059049914335, 0.0, 0.0, -0.7303095792414991, 0.68311632864989, INF]),
    # scripts/variations.py fanned 1, case 32, which the rule above broke until it asked for the
    # world's z' of one sign between the root and the end: the ray nearly in end disc 0's plane,
    # the fan's discs turning through the ray's direction between, so that the piece's crossings
    # run out to the rim (exit 2.5, the chord end) before the end disc's; the world's point there
    # gave an exit 0.013 early.
    "near_fanned_end_0_noise_rim_root_fan_sweeps_to_the_rim": (
        [[0.0, 0.0, 1.0, 0.5],
         [1.1415265398298387e-10, -1.9025442330497313e-10, 1.0000000003044072, 0.5],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 1.0, 0.0, 0.5]],
        [0.001139107947485225, 2.0, 0.9999999992482469, 0.0, -0.0, -1.0, -0.0, INF]),
    # found by the twentieth session's tenth near_fanned run (KNOWN until the twenty-first): a
    # near-fanned end 1 (P3 - P2 ~ 7e-12), the ray within 1e-18 of end disc 1's plane and 1.7e-3
    # rad off parallel to it. The world's z' vanishes 2.7e-17 of u inside the end (u = 1 in
    # double), and W changes sign between that root and the end; W's sign at the end, not at the
    # root, sent the discs' sweeps about the root up the end ball's chord (to 2.915705) where they
    # run down it: an exit 2.8e-3 late (58 tol). The exit is the rim's at u = 0.848, 2.912944.
    "near_fanned_end_1_slope_root_w_turns_before_the_end": (
        [[0.24505726829325325, -0.3046015258338025, -0.1, 0.3845068116250382],
         [-0.888121897115909, 0.0, 0.0, 0.37],
         [0.0, 0.926761557239313, -0.8627507328001351, 0.46017658383620286],
         [0.0, 0.9267615572438932, -0.8627507327949218, 0.4781263302756025]],
        [-0.39199130176341385, -1.1373477777337027, 0.9507096590926528, 0.0, -0.019137891995287096, 0.751109214831706, -0.659900514081384, INF]),
    # found by the near_fanned strategy in the seventeenth session's last random run (KNOWN until
    # the twenty-first): a fanned end 0 (P1 - P0 = (0, 0, -3.9e-12)), the ray along y through P0's
    # neighbourhood, 2.3e-13 rad off end disc 0's plane. The exact solid has a gap (2.01923,
    # 2.01929) (1.8e-4 r), which the chord of the ball at the world's root of z' (u = 1.2e-24)
    # covered: off a fanned end the chord rule asked the discs on both sides to reach only as far
    # as the frame's W(u0) (its rounding) needs for the half length. The world's W at the root asks
    # for more than the 1.2e-24 of u between the root and the end.
    "fanned_end_ray_nearly_in_end_plane_gap_covered": (
        [[-0.5783224504220751, -0.10287401459492362, -0.3218258064853846, 0.3],
         [-0.5783224504220751, -0.10287401459492362, -0.3218258064892726, 0.3],
         [-0.22386233932339805, -0.46686278259057257, 0.32706390225721305, 0.3],
         [-1.192092896e-07, 0.0, 0.0, 0.3]],
        [-0.5783224504220751, -2.12210845411313, -0.32182580648491543, 0.0, 0.0, 1.0, -2.323491959707986e-13, INF]),
    # found by the twentieth session's eighth near_fanned run (KNOWN until the twenty-first): a
    # near-fanned end 0 (P1 - P0 ~ 2e-10 along z), the ray 1.5e-13 rad off end disc 0's plane. The
    # solid has a gap [3.519269, 3.519407] between the discs before and after the world's root of
    # z' (u = 4.8e-23, W there 1.2e-26), which the chord at that root covered, as in the case above.
    "near_fanned_end_0_slope_root_chord_covers_a_gap": (
        [[-0.7165221396359884, -0.0852073314795947, -0.42325816333127475, 0.15040261662652715],
         [-0.7165221396359884, -0.0852073314795947, -0.42325816313308856, 0.15040261662652715],
         [0.0, 0.0, -0.5371403327554595, 0.15040261662652715],
         [0.41133035044229094, -0.9387122686115625, -0.3460845629048367, 0.15040261662652715]],
        [0.4222326967142225, 3.244730905340325, -0.42325816333180266, 0.0, -0.32357713401333094, -0.9462017957833936, 1.5e-13, INF]),
    # found by the twenty-first session's first near_fanned run (failing on its starting code too):
    # a near-fanned end 1 (P3 - P2 ~ 6.5e-13), the ray through P3 within 5e-17 and 2.5e-17 rad off
    # end disc 1's plane. e.T (1.6e-29) cancelled to its rounding in double, and the fan's wedge
    # was taken on the wrong side of s_T: the half chord past P3 (exit 3.7123, 1 r late) where the
    # fan's discs sweep the ray's part before it. The exit is P3 itself, 3.212257.
    "near_fanned_end_1_wedge_side_from_the_worlds_slope": (
        [[0.0, -0.47930647030864193, 0.0, 0.4810568304698606],
         [0.0, 0.0, -0.32213749705599104, 0.28267473994410197],
         [0.0, 1.626276075780307e-13, -6.277308076771852e-13, 0.20257357511981844],
         [0.0, 0.0, 0.0, 0.5]],
        [-2.7817505571489183, -1.555041232749086, -0.40286796868065655, 0.0, 0.8659802022054645, 0.48409621693545596, 0.12541587673401983, INF]),
    # found by the twenty-first session's second near_fanned run (failing on its starting code
    # too): a near-fanned end 0 (P1 - P0 ~ 1.8e-12), the ray 4e-17 rad off end disc 0's plane,
    # turning through the fan's normals. The wedge (two pieces, the gap between s_a and s_T in no
    # disc) declined to decide on the rounding of s_T in double (|P1 - P0| / |e.T| ~ 2.5e16),
    # though s_T now comes from double-double, and the end ball's chord covered the gap
    # (2.865316, 2.869300).
    "near_fanned_end_0_wedge_gap_with_s_t_in_double_double": (
        [[0.0, 0.0, 0.0, 0.0507888905997774],
         [0.0, -1.7788357658265277e-12, 1.6400675604354677e-13, 0.5],
         [0.3674047864687877, -0.38691928822069854, -0.911699498644563, 0.2504968641678363],
         [0.8960862138671097, 0.3417672560818692, -1.0, 0.25244133367992266]],
        [-2.860604769207034, 0.020493125712147585, 0.22227075182603082, 0.0, 0.9969694782998539, -0.007142203309559826, -0.0774651422925305, INF]),
    # found by the twenty-first session's third near_fanned run (failing on its starting code
    # too): a short end-0 tangent (1.3e-5), the radius tapering at 0.47 per unit u there, the ray
    # nearly parallel to a disc just beyond end 0. The end sweep (add_end_sweep, over 1e-4 of u)
    # was clipped to the end ball's chord, 4.7e-5 past the rim of the smaller discs it sweeps: an
    # exit at 2.333225 for 2.333178 (1.6 tol).
    "near_fanned_end_0_end_sweep_clipped_to_the_least_radius": (
        [[0.0, -0.2296784047800362, 0.004251296376798885, 0.25644317324226884],
         [7.102194835315507e-06, -0.22968523968119484, 0.004260048573448754, 0.1],
         [0.4470816683497343, -0.9999999999999999, -0.7411452161010761, 0.21769050714233962],
         [0.1911405268534121, 0.0, 0.0, 0.3007797831620749]],
        [-1.2301155972892535, 0.823169214259365, -1.343936364325593, 0.0, 0.5387908208490143, -0.5185132330313185, 0.663964214803972, INF]),
    # found by the twenty-first session's fourth near_fanned run (failing on its starting code
    # too): a near-fanned end 1 (P3 - P2 ~ 7.7e-8), the ray 2.5e-16 rad off end disc 1's plane;
    # the world's z' vanishes 1.2e-23 of u before the end, and the piece through it splits there
    # (slope_root_in_piece). Its part beyond the root holds only the end disc, whose crossing the
    # world puts 3.8e13 off its centre; the frame's clamp to the chord (the world's offset was
    # asked only where world_slope resolves z', not where its sign is placed) made it the chord,
    # and that part ran out to the chord's near end: an entry at 3.759039 for 3.848485.
    "near_fanned_end_1_split_part_past_the_root_holds_no_disc": (
        [[0.0, 0.7973450368234114, 0.006, 0.16185474724861626],
         [-0.5464409494338404, -0.3770230375917122, 0.9186370825160481, 0.16185474724861626],
         [0.0, -6.675997218382936e-08, -3.811908745582113e-08, 0.16185474724861626],
         [0.0, 0.0, 0.0, 0.16185474724861626]],
        [3.7770290244245763, 0.5092743428513569, -0.872779498628357, 0.0, -0.962009138126216, -0.13537558859249313, 0.23709042193832094, INF]),
    # found by the near_fanned strategy in the nineteenth session's seventh run (KNOWN until the
    # twenty-first): a near-fanned end 0 (P1 - P0 ~ 9.5e-11); the exit is 2.412108, where the discs
    # next to the end cross the ray. A root of N at u = 8.0e-11 inside the re-solved stretch [0,
    # 4.4e-7] (N's noise), whose point the world puts inside its disc, took the chord end on its
    # offset's side, an exit 0.0041 late; the chord end on the side where the world's crossing
    # leaves the discs on the way out (world_exit_side) is the exit.
    "near_fanned_end_0_noise_rim_root_chord_end_late": (
        [[0.2, 0.0, 0.16583599329542387, 0.06969224680326364],
         [0.2, 0.0, 0.16583599320019546, 0.3794505261619196],
         [0.0, -0.3502482099211023, 0.05341670667729059, 0.27434115613025484],
         [0.22373443896158363, 0.0, 0.6958151448142793, 0.2327991171858268]],
        [-0.002415657415664657, -2.374264731482525, 0.16797608430504551, 0.0, 0.05949902759242654, 0.9982280377081, -0.0008065041795461634, INF]),
    # found by the twenty-first session's fifth near_fanned run (failing on its starting code
    # too): a near-fanned end 0 (P1 - P0 = (3.2e-11, 0, 0)), the ray nearly along z. A root of N
    # (N's noise) at u = 1.4e-11 in the re-solved stretch [0, 2e-6], its point inside its disc:
    # going out towards the end the world's crossing runs up across the centre (towards a root of
    # z' at 8e-17 of u) and leaves the discs through the chord's far end, not the near end on its
    # offset's side (an entry 0.0049 early, 1.538148 for 1.543063).
    "near_fanned_end_0_noise_rim_root_leaves_across_the_centre": (
        [[0.20501958179216673, 0.7499492910110668, 0.0, 0.5],
         [0.2050195818241952, 0.7499492910110668, 0.0, 0.3116598538092431],
         [0.0, -0.8287608495814425, -0.6625192109683598, 0.45121296672223],
         [0.8508351366499647, -0.6, -0.7088416573388594, 0.05528138588895262]],
        [0.20501471930523793, 0.9415037278098464, -1.9999999999949027, 0.0, 3.3333333333148146e-06, 0.0, 0.9999999999944444, INF]),
    # found by the twenty-first session's sixth near_fanned run (failing on its starting code
    # too): a near-fanned end 0 (P1 - P0 ~ 1e-10), the ray along z 0.011 outside ball 0 (and every
    # other: the solid is missed). The end rule's fan wedge was asked with D clamped to 0, and
    # its chord of a ball the ray misses was a single point: a touch at 2.528964 invented.
    "near_fanned_end_0_wedge_of_a_missed_end_ball": (
        [[-0.9303537536518833, 0.0, 0.04191399180012545, 0.05],
         [-0.9303537535893339, -7.47919356146278e-11, 0.04191399180012545, 0.3507646886041458],
         [0.9335120391065006, -0.9605859048587564, 0.0, 0.3507646886041458],
         [0.7120148242209514, 0.55, 0.5562047348107391, 0.13231054529192698]],
        [-0.9664597117915957, -0.049394466157332804, -2.4870502708644784, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the twenty-first session's general run (strategy secondary, on 135fc02; failing on
    # the session's starting code too; KNOWN until the session's last commit): a thick planar
    # segment (x = 0, r = 1.23) and a ray along x, normal to its plane, so parallel to every disc.
    # P = (p - o).p' comes within 2.3e-17 of 0 at u = 0.8320253 but stays positive, so the ray lies
    # in no disc's plane and misses the solid; the frame's W there is a cluster within its noise,
    # which was taken for the round solid over it (a lone exit at 1.282249 after tmin = 0). The
    # world's W, minimised over the cluster (world_w_clear_over), stays clear of 0.
    "planar_thick_segment_ray_normal_to_its_plane_lone_exit": (
        [[0.0, 0.0, -0.25, 1.2310239953229094],
         [0.0, 0.0, 0.0, 1.2310239953229094],
         [0.0, -0.375, -0.25, 1.2310239953229094],
         [0.0, 0.0, 0.125, 1.2310239953229094]],
        [-0.1802041241387681, 0.3003402068979468, -0.355544331036715, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twenty-first session's ninth near_fanned run (failing on its starting code too;
    # the entry fixed in that session, the gap in the twenty-second): end 0's tangent 2.3e-5, the
    # ray 1.2e-22 of u from parallel to a disc inside end 0 (z' = -8e-22 there, which world_slope
    # does not resolve). The end's one-sided sweep missed the half chord that the discs between
    # the end and the root sweep (the entry 1 r late); with the root placed off the end by the
    # world's placed sign, the entry was right, but a piece of N in the re-solved stretch
    # [0, 3.7e-8] ran from end disc 0's crossing across the root unsplit and covered the gap
    # (1.9999931, 2.0000100), 1.03 tol wide: slope_root_in_piece took disc 0's crossing (1e-4 r
    # from its centre) for off its disc, its offset unresolved by world_slope's kWorldSlopeUlps;
    # it is taken where z''s sign is placed, as it is at both ends there.
    "near_fanned_end_0_root_within_1e_22_piece_across_it_split": (
        [[0.48753388522298713, -1e-05, 0.0, 0.16386740453806214],
         [0.48753388522298713, -3.304767645380182e-05, -9.741261592190613e-12, 0.16386740453806214],
         [-0.6238213209063969, -1.0, 0.6632906990784462, 0.16386740453806214],
         [0.6, 0.85, 0.0, 0.16386740453806214]],
        [2.463676318191472, -9.869796204118102e-06, -0.30806019658725936, 0.0, -0.9880662761528616, -6.510157243308717e-08, 0.15402932814698894, INF]),
    # found by the twenty-second session's first near_fanned run (failing on its starting code
    # too): P0 == P2, end 0's tangent 8.7e-6, the ray through P0 (t = 2). The discs of [0, 0.016447]
    # carry the ray's point from disc 0's centre up to their rim at the chord's far end (2.270117),
    # 3.3e-6 of u before a root of z'; that rim root, its world offset 6.4e-9 of the half chord
    # inside the rim, was taken for N's noise, and the search for where the crossing leaves the
    # discs (world_exit_side) landed past the root of z', on the other side: the exit 2.270117 and
    # the gap (1.999411, 2.0) were lost. A root whose point is on the rim (kRimPointPrecision) is one.
    "near_fanned_end_0_rim_root_before_a_root_of_the_slope_on_its_own_side": (
        [[0.028320703860306606, -0.8415172117018126, 0.03, 0.27606808045857584],
         [0.028329444046857645, -0.8415172117028652, 0.030000586215403243, 0.14887791204521317],
         [0.028320703860306606, -0.8415172117018126, 0.03, 0.42637984988416566],
         [0.0, 0.03349274943720437, -1e-05, 0.27075339524938574]],
        [-1.9671958620883219, -0.8415169713761892, -0.1038418283816207, 0.0, 0.9977582829743142, -1.20162811694109e-07, 0.06692091419081035, INF]),
    # found by the twenty-second session's third near_fanned run (failing on its starting code
    # too): end 1's tangent 3.3e-6, the ray in the plane y = P3.y, a root of z' 1.5e-11 of u before
    # the end. A piece of N ran from a rim root at u = 0.99977 across that root to end disc 1's
    # crossing, unsplit: its rim end's world offset lay 7.2e-8 of the half chord past the rim (the
    # root's placement, magnified next to the root of z'), counted as off its disc, and the gap
    # (3.143593, 3.144171), 14 tol, between end disc 1's crossing and the far part's trough was
    # covered. An isolated root of N is a rim point, in its disc.
    "near_fanned_end_1_rim_end_past_its_rim_by_placement_split_kept": (
        [[5.960464477539063e-08, -0.9999999999999999, 0.0, 0.11057899995797102],
         [0.0, -0.40239812237974293, 0.0, 0.4153908956652713],
         [-2.7323108361455148e-06, -0.041648278687235196, -1.909909797895999e-06, 0.1],
         [1e-07, -0.041648278687235196, 0.0, 0.3611325276667073]],
        [1.7577018110247296, -0.041648278687235196, -2.6065930487065394, 0.0, -0.559090695341705, 0.0, 0.829106503642523, INF]),
    # found by the twenty-second session's sixth near_fanned run (failing on its starting code
    # too): P2 and P3 1.7e-12 apart (a fanned end 1), the ray along -x 1e-12 rad off, through
    # P3's y and 1.2e-10 from its z. The chord rule at the root of z' 2.3e-10 of u before the end
    # took the frame's W there (4.6e-21, inside its tolerance of 1.2e-17) for the ray in disc u0's
    # plane and reported ball u0's whole chord: an exit 0.0092 late (233 tol). The world's W at the
    # root (world_w_at_slope_root) is clear of 0: no chord.
    "near_fanned_end_1_chord_at_a_root_of_the_slope_off_its_plane": (
        [[-0.25526672792394034, 0.3936944193876497, 0.75, 0.3053664727857558],
         [0.0, 0.539194629854002, -0.8056965263090023, 0.3770827883476974],
         [-2.879984743516787e-11, -0.38731674125503657, 0.19223329275150383, 0.05],
         [-2.879984743516787e-11, -0.38731674125503657, 0.19223329275319645, 0.39433201035650295]],
        [3.108020246735752, -0.38731674125503823, 0.1922332926324352, 0.0, -1.0, 1.3184687398665729e-17, 9.635762586011026e-13, INF]),
    # found by the twenty-second session's general run (strategy random, on 14e5c19; failing on
    # the twenty-first session's starting code too): P0 == P1 == P2, a straight segment along z, the
    # ray along y, exactly perpendicular to it and 1.1e-16 beyond end disc 0's plane (z = 0.875):
    # every disc is parallel to the ray, none contains it, and the exact (limit) solid is missed.
    # The frame's W is a cluster within its noise next to u = 0, taken for the round solid over it
    # (a chord of 0.25 invented). world_w_clear_over, which keeps such a part clear where the world's
    # W stays off 0, declined because W's numerator vanishes at u = 0 with p' (p'(0) = 0); it now
    # asks it of p' with that factor divided out (the limit reading's disc 0), and where its
    # convexity bound does not hold (the numerator is a + b u^3 here), of the numerator's
    # Bernstein coefficients on the part (world_numerator_clear).
    "straight_segment_zero_end_tangent_ray_past_its_end_plane": (
        [[0.0, 0.0, 0.875, 0.125],
         [0.0, 0.0, 0.875, 0.25],
         [0.0, 0.0, 0.875, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [0.0, -0.875, 0.8750000000000001, 0.0, 0.0, 1.0, 0.0, INF]),
    # found by the twenty-second session's seventh near_fanned run (failing on its starting code
    # too): end 0's tangent 1.1e-5, a root of z' 6.9e-22 of u inside it. The one-sided sweep of the
    # discs between the end and the root took end disc 0's crossing from the frame's W / z' (inside
    # the chord, 0.28 r out) because world_slope does not resolve z' at the end; double-double
    # places its sign, and the world's crossing lies 14 r out: the discs there cross the ray
    # outside their rims, and an interval (3.298088, 3.384622) had been invented.
    "near_fanned_end_0_sweep_to_the_end_takes_the_worlds_end_crossing": (
        [[0.0, 0.0, 0.0, 0.1207381346269382],
         [-4.3292656586550325e-06, 3.2141852850345077e-06, 9.8502277660065e-06, 0.1207381346269382],
         [0.9999999999999999, 0.0, 0.0, 0.1207381346269382],
         [0.0, -0.7697360999696827, -1.0, 0.1207381346269382]],
        [2.028800994959996, 2.5560877191831923, 0.05761074311680648, 0.0, -0.6215910774723745, -0.7831430107871737, -0.017650979064442955, INF]),
    # found by the twenty-second session's ninth near_fanned run, on a change tried and not kept
    # (dropping a root of the frame's z' inside a stretch solved apart): P1 == P3, P2 3.7e-7 off
    # them, the ray through P3. The discs about a root of z' 1.3e-13 of u from a root of (p - o).p'
    # sweep the ball's whole chord (the chord rule's), which also covers the fold of s at u =
    # 0.99925 (2.00000000006) past end disc 1's crossing (2.0), a fold that the general solve's
    # piece misses by 4e-9; without the chord a gap of 4e-9 was reported.
    "stalled_end_1_chord_at_a_root_of_the_slope_covers_a_missed_fold": (
        [[0.0, 0.0, 0.6148083536965974, 0.24170707759201887],
         [-0.9551329689442505, -0.7965905960281128, 0.45980638124139195, 0.34898673297494326],
         [-0.9551332609481928, -0.7965908395623662, 0.4598065218137315, 0.13833152242059335],
         [-0.9551329689442505, -0.7965905960281128, 0.45980638124139195, 0.34898673297494326]],
        [-0.9551329689442505, 0.5577051222072869, 1.931500339769884, 0.0, 0.0, -0.6771478591176998, -0.735846979264246, INF]),
    # found by the twenty-second session's tenth near_fanned run (failing on its starting code
    # too): an end 1 fanned to 2.3e-12, P1, P2, P3 in the plane y = 0, the ray along -y exactly
    # parallel to end disc 1 and to the plane normal to a = P2 - P1, 4e-3 off end disc 1's plane.
    # Every disc of the fan is parallel to the ray and none holds it ((P - o) . T and (P - o) . a
    # of one sign): the exact solid is missed, where the end ball's chord had been taken (the
    # fan's wedge declined, e . a being 0).
    "fanned_end_1_ray_parallel_to_the_whole_fan_misses_it": (
        [[0.0, -0.4368964303500297, 0.9739868981935835, 0.3155315251004738],
         [1.192092896e-07, 0.0, -0.6926800173430219, 0.3],
         [-0.7545221838266427, 0.0, -0.33333333333425885, 0.22367997244419074],
         [-0.7545221838245477, 0.0, -0.3333333333333333, 0.38880784032074067]],
        [-0.7540434212773006, 3.3081395068470414, -0.3240586816492653, 0.0, 0.0, -1.0, -0.0, INF]),
    # found by the twenty-second session's eleventh near_fanned run (failing on its starting code
    # too): an end 1 fanned to 1.3e-12, the ray 3.6e-17 rad off its disc's plane. The rim where the
    # ray enters lies 1.24e-12 of u before the end, inside a noise cluster of N the last 1.45e-12 of
    # u (too narrow to re-solve), and the piece's end at the cluster's edge was the entry, 1.6e-3
    # late (4.7e-3 on the starting code); the fan's wedge, which decides there, has it: the edge of
    # a cluster that runs on into a decided fan's sliver is taken as the wedge's seam.
    "fanned_end_1_cluster_edge_in_the_sliver_takes_the_wedge": (
        [[-0.3784632152873669, 0.0, 0.30234330311470603, 0.05000000000000001],
         [-0.8695923059755719, 0.22105015426044106, -0.7691528773416554, 0.05000000000000001],
         [-0.536924057064284, 0.9999999999991299, -0.8829655821158544, 0.05000000000000001],
         [-0.5369240570655774, 1.0, -0.882965582115848, 0.05000000000000001]],
        [0.09518860377922178, 1.933810402162994, -2.5349944588031854, 0.0, -0.31781476366666606, -0.47846049735339846, 0.8185776251937502, INF]),
    # found by the twenty-second session's third general run (strategy degenerate; failing on its
    # starting code too): P0 == P1 at the origin, P2 and P3 on the z axis either side of it (a
    # straight segment whose parameter turns back), the ray along z 0.104 off the axis, through the
    # discs end-on. The exact solid is [0.656295, 0.760200]; a touch at 0.760200 had been reported
    # alone: the piece's entry, a root of N = D z'^2 placed to N's noise, had D = -1.7e-15 (3.5
    # noise_D) and was dropped as off every ball (kRimRootBallSlack).
    "straight_folding_segment_end_on_ray_interval_missed": (
        [[0.0, 0.0, 0.0, 0.06920243277770133],
         [0.0, 0.0, 0.0, 0.047901709977770275],
         [0.0, 0.0, -0.375, 0.19140625],
         [0.0, 0.0, 0.375, 0.0390625]],
        [0.0, 0.10380364916655199, -0.75, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the twenty-second session's twelfth near_fanned run (on 1620bba; failing on its
    # starting code too): end 0 fanned to 6.7e-12. In the stretch re-solved next to it the frame's
    # N has a root 1.7e-12 of u from the end, where the world puts the ray's point 1.56 r outside
    # disc u (the world's rim lies at 8.9e-12); its chord end had been the exit, 2.721338 against
    # the exact 2.643474 (0.078 late). The piece now begins at the world's rim between that root
    # and its other end (world_rim_between).
    "fanned_end_0_exit_late_at_a_root_of_the_slope": (
        [[0.8813884822413436, 0.0, 0.0, 0.12720998840233022],
         [0.8813884822402177, -4.73473415711458e-12, 4.696847475485493e-12, 0.12720998840233022],
         [-0.2, -0.8410727748301641, 0.834342627922338, 0.12720998840233022],
         [0.8916736090573769, 0.24278290047589723, 0.0, 0.12720998840233022]],
        [-1.405014019004943, 1.2341346051032955, 0.6242005786568355, 0.0, 0.8392061350429466, -0.4703411740898095, -0.2729693075459204, INF]),
    # found by the near_fanned strategy in the fifteenth session's fifth run (disc, both caps;
    # failing from the fourteenth session's code to the twenty-third's start): a segment shrunk to
    # 1e-12 (P0 == P2 == P3, P1 = 1e-12 z) 1.7 from the ray's origin, the ray 45 degrees to its
    # discs' planes. The exact solid is a sliver 6e-13 long at t = 1.7623364621587 (and, with the
    # cusp's disc at u = 1/3 taken for its ball, that ball's chord); the first interval had run on
    # to 1.7624484 (u = 0.226): the frame keeps the segment's shape (differences of 1e-12 within
    # coordinates of 1.7) to four digits only, and its root of N there is its rounding's, where the
    # world puts the ray's point outside the disc. Since the twenty-third session the piece ends at
    # the world's rim between that root and its other end (world_rim_between), found for
    # fanned_end_0_exit_late_at_a_root_of_the_slope. (x', y', z' with digits of their own through
    # every restriction, LocalSegment::own, remain the general cure.)
    "near_point_segment_shape_below_the_frames_digits": (
        [[0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 1e-12, 0.125],
         [0.0, 0.0, 0.0, 0.5],
         [0.0, 0.0, 0.0, 0.25]],
        [0.07756315349925287, -1.5822670616214762, -1.2461600631247136, 0.0, 0.0, 0.7071067811865475, 0.7071067811865475, INF]),
    # found by the twenty-third session's first near_fanned run (on a2416dc; failing on its starting
    # code too): an end 1 fanned to 2.6e-12 (P3 - P2 along -x), the ray nearly along z through end
    # ball 1, off end disc 1's plane and off the plane normal to a = P2 - P1 on one side (T . (x - P)
    # and a . (x - P) of one sign all along the chord): it meets no disc of the fan, and the exact
    # solid is empty. A root of W 1.5e-13 of u from the end, inside the fan's sliver, had the local
    # in-plane rule take the end ball's chord (3.963652, 4.036348); the fan's wedge decides there.
    "fanned_end_1_local_in_plane_root_of_w_in_the_sliver_takes_the_wedge": (
        [[0.14258622787443875, -0.5164016012204108, 0.0, 0.26893544002883096],
         [0.2908152642335413, -0.1, 0.3489208278531264, 0.1484516263714742],
         [2.5692192150699845e-12, 1.0, 0.0, 0.20761745322242775],
         [0.0, 1.0, 0.0, 0.12154403832363606]],
        [-3.2361232123038086e-07, 1.1159818930247638, -3.999999999999987, 0.0, 7.270474082452766e-08, 0.0, 0.9999999999999973, INF]),
    # found by the twenty-third session's second general run (strategy end_on, on a2416dc; failing
    # on its starting code too): P1 == P2 2e-9 off P0 along y, P3 = 0.5 z (a nearly straight
    # segment whose end 0 tangent is along y), the ray nearly along -z through it. The exact solid is
    # [1.0, 1.625] (the exit the end of ball 0's chord, swept by the discs that turn from y to z
    # next to end 0); the exit had been 1.671875, the far end of ball 0.5's chord: the end rule
    # placed the root of the world's z' near end 0 by Newton's step z' / z'' from the end, which went
    # to u = 0.5 (z'' vanishes with z' there, and the root, at 4e-9, comes of the quadratic term),
    # and took a chord there. The root is now the quadratic's own (world_slope_root_near_end).
    "end_on_straight_segment_slope_root_by_newton_step_far_off": (
        [[0.0, 0.0, 0.0, 0.125],
         [0.0, 2.0203838189305387e-09, 0.0, 0.25],
         [0.0, 2.0203838189305387e-09, 0.0, 0.25],
         [0.0, 0.0, 0.5, 0.25]],
        [0.0, -4.040767637861077e-09, 1.5, 0.0, -0.0, 4.040767637861077e-09, -1.0, INF]),
    # found by the twenty-third session's second near_fanned run (on 89e378b; failing on its
    # starting code too): P1 1.8e-12 off P0 == P2 (end 0's tangent (0, 7.5e-13, 1.7e-12), so
    # a = P2 - P1 = -T), the ray along x at P0's y, parallel to T and a, 0.016 off end disc 0's
    # plane. The exact solid is [3.397086, 4.091163]; the exit had been 4.258825 (u = 0), 0.17 late:
    # no wedge decided the fan (its T + lambda a picture needs a far longer than T) and end disc 0's
    # whole chord stood for it. With a as short as T the discs' normals turn on through the curve's
    # next order, and the end is not treated as fanned there: the one-sided sweep holds it.
    "fanned_end_0_ray_along_x_exit_late": (
        [[-0.3494490423696405, -0.4932016417707511, 0.0, 0.43121443988469466],
         [-0.3494490423696405, -0.49320164177000303, 1.6720930190902151e-12, 0.28785600219925633],
         [-0.3494490423696405, -0.4932016417707511, 0.0, 0.05],
         [5.960464477539063e-08, 0.55, 0.6553801842633922, 0.28785600219925633]],
        [-4.177404548793876, -0.4932016417707511, 0.017248577595387785, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twenty-third session's fourth near_fanned run (on 8076040; failing on its
    # starting code too): end 1's tangent 6e-8 (P3 - P2), the ray 2e-6 off P3. The exact solid is
    # [1.700002, 2.000008] (its exit end disc 1's face) and [2.000221, 2.299998]; the gap of 2.1e-4
    # between them had been covered by a piece from end disc 1's crossing to the chord's far end:
    # its rim root, 2.1e-9 of u past a root of z' 3.2e-6 of u before the end, its point 5e-6 of the
    # half chord inside, took the side world_exit_side found by halving towards u = 0, across the
    # root of z', where the discs bring the crossing back from the far side. The halving now stops
    # at such a root.
    "near_fanned_end_1_sweep_at_a_root_of_the_slope_covers_a_gap": (
        [[0.0, 0.8282044400542485, -0.05428449805912172, 0.35372431994496734],
         [0.0, 0.8282044400542485, -0.05428449805912172, 0.5],
         [-6.020581811630991e-08, -1.0000004343350049, 0.0, 0.07610760273778447],
         [0.0, -1.0, 0.0, 0.3]],
        [-1.9712661154568007, -1.000001031697236, 0.33780237762396353, 0.0, 0.9856329887021331, 0.0, -0.16890118881198177, INF]),
    # found by the twenty-third session's third near_fanned run (on 1718540; failing on its
    # starting code too; KNOWN_FAILURES until the twenty-fourth session): P1 == P3 and P2 6e-12
    # from them (a segment that stalls at P3, end 1 fanned), the ray through the end ball. The
    # exact solid is [1.794148, 2.061161] and [2.069606, 2.437544]; the library reported one
    # interval, covering the gap of 0.0084. The world's z' = A - B (1 - u)^2 there, its root 4.7e-9
    # of u inside a noise stretch 6.2e-8 wide: add_stretch_sweep interpolated that root as if z'
    # were affine (at 3.5e-10), found W's sign there unplaced and took disc u0's whole chord. The
    # root is now bracketed by halving on z''s placed sign.
    "stalled_end_1_gap_covered": (
        [[-0.8100588139084723, 0.46396711074437724, 0.0, 0.2754580641858401],
         [-0.21955934716484582, 0.9, -0.33784762804973123, 0.2754580641858401],
         [-0.21955934717031986, 0.8999999999940321, -0.33784762805446883, 0.2754580641858401],
         [-0.21955934716484582, 0.9, -0.33784762804973123, 0.2754580641858401]],
        [-0.21955934102875269, 2.186780303120699, -1.9587933339165609, 0.0, -3.924113768729907e-14, -0.621751370228979, 0.7832146791387322, INF]),
    # found by the twenty-second session's eighth near_fanned run (on 28a74c1; failing on its
    # starting code too; KNOWN_FAILURES until the twenty-fourth session): P3 - P2 = 3.1e-13 along y
    # (a fanned end 1), the ray through P3 3.3e-13 rad off end disc 1's plane. The fan's discs,
    # within 4.3e-13 of u of the end, sweep the end ball's chord from P3 down to its near end
    # (2.057848); the entry came out as end disc 0's crossing (2.157070), 0.0992 late. The fan's
    # wedge (e.T e.a < 0) had declined because the ray passes through P3 (s_T = s_a); there the
    # next order runs the crossing off to infinity on both sides of the one normal to the ray
    # that the fan's normals turn through, and the wedge now takes the whole chord.
    "fanned_end_1_fan_sweep_below_the_resolve_width_entry_late": (
        [[-0.18488607362406184, 0.09273770558959504, 0.0, 0.44136813828901744],
         [0.0, 0.0, 0.0, 0.44136813828901744],
         [0.1, 9.996893775158885e-10, 0.08201201642534905, 0.44136813828901744],
         [0.1, 1e-09, 0.08201201642534905, 0.44136813828901744]],
        [-2.320746507426635, 1.000834548092636e-09, -0.5393294029997562, 0.0, 0.9686024963867713, -3.3392400377405253e-13, 0.24861456914934593, INF]),
    # found by the twenty-third session's seventh near_fanned run (on 6c8147f; failing on its
    # starting code too; KNOWN_FAILURES until the twenty-fourth session): an end 1 fanned to 4e-11,
    # the ray through P3 (at t = 2). The exact solid is [1.389136, 1.589881], [1.615704, 2.0] and
    # [2.0, 2.201275] (the end ball's far half, swept by the fan's discs); the library stopped at
    # P3, missing the last 0.20. Fixed with the case above (the wedge's whole chord).
    "fanned_end_1_ray_through_p3_far_half_missed": (
        [[0.0, 0.0, -0.1586013912559021, 0.20127490766082345],
         [0.0, 0.6, -0.5120180015993067, 0.20127490766082345],
         [-0.22806104428245774, -0.15860139129101758, 0.09711149509496031, 0.20127490766082345],
         [-0.22806104427918572, -0.1586013912559021, 0.09711149511524053, 0.20127490766082345]],
        [1.0314699308312907, 0.5286933332642106, -1.2961607985818944, 0.0, -0.6297654875552382, -0.3436473622600564, 0.6966361468485675, INF]),
    # found by the twenty-fourth session's first near_fanned run (on 19e9a0c; failing on its
    # starting code too): a planar segment (z = 0), the ray along z, end 0 fanned to 2.8e-11 with
    # T = P1 - P0 opposed to P2 - P1, so that p' vanishes 2.4e-10 of u inside the segment and the
    # discs turn about the ray there. W's noise cluster [0, 2.8e-7] next to end 0 has W of one sign
    # at both its ends, but W dips below 0 and back inside it (the ray in two discs' planes): the
    # exact solid is the end ball's chord [1.524093, 2.475907], which the in-plane rule dropped (the
    # ray missed). Where the part's other end is untilted too, the world's W must now stay clear of
    # 0 over the whole part (world_w_clear_over).
    "fanned_end_0_opposed_to_its_next_span_cusp_in_the_fan": (
        [[0.0, -0.9012429006687133, 0.0, 0.4788461408411933],
         [2.7520760656431065e-11, -0.9012429006687133, 0.0, 0.33834481619003004],
         [-0.05773885240096788, -0.9012429006687133, 0.0, 0.25161676306032754],
         [-0.6362786862984109, 0.11061828085021044, 0.0, 0.15833507854732956]],
        [-5.459131109772482e-09, -0.9542120375603238, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the twenty-fourth session's second near_fanned run (on 9e478a1; failing on its
    # starting code too): an end 1 fanned to 2.2e-10 (P2 2.9e-11 and 2.2e-10 off P3), the ray
    # 0.13 rad off the plane through P3 normal to a = P2 - P1. The exact exit is a fold 2.2e-5 of u
    # before the end (3.647610); the library's was 3.647722 (2.8 tol late): the fan's wedge ended
    # its piece at s_a, the crossing of the plane normal to a, which the fan's discs reach only to
    # first order (the sliver's last disc crossed 1.35e-3 short of it, and the discs beyond folded
    # back before reaching it). The wedge's pieces now end at the sliver's last disc's crossing.
    "fanned_end_1_wedge_past_the_last_discs_crossing_exit_late": (
        [[-0.9397309083815784, -0.6, 1e-05, 0.396356097010537],
         [0.9026392488628496, -0.7614260607141436, 0.4487160578950353, 0.396356097010537],
         [0.9026392488628784, -1.0000000000287228, 0.44871605767633077, 0.396356097010537],
         [0.9026392488628496, -0.9999999999999999, 0.4487160578950353, 0.396356097010537]],
        [0.9021642631809441, -0.5250143180943944, 4.416061157354871, 0.0, 0.00013021433218992595, -0.13021433218992598, -0.9914858600789823, INF]),
    # found by the twenty-fourth session's third near_fanned run (on 379ed1e; failing on its
    # starting code too): end 0 fanned to 6.6e-13 along -z, the ray along x, parallel to every
    # disc of the fan (d.T = d.a = 0) and 0.05 off end disc 0's plane, through the end ball. The
    # exact solid is empty; the library reported the end ball's chord [2.049098, 2.379667]: a range
    # 1.8e-6 wide next to the end, in-plane by its own measure, whose restricted cubics had lost
    # the end's tangent (W(0) came out 0), took that root for the ray lying in disc 0's plane. A
    # root of W at a segment end is now dropped where the world's W keeps one resolved sign over
    # its uncertainty.
    "fanned_end_0_parallel_fan_in_plane_root_of_rounding_invented": (
        [[0.0, -0.8187518171260693, 0.4942199862319454, 0.18991157460190983],
         [0.0, -0.8187518171260693, 0.49421998623128127, 0.18991157460190983],
         [0.0, 0.0893271215905338, -0.5121991635189244, 0.18991157460190983],
         [-0.08480794064673947, -0.8229186519040028, 0.0, 0.18991157460190983]],
        [-2.214382640561663, -0.8976357547849736, 0.5444676190102191, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twenty-fourth session's sixth near_fanned run (on 21f7a5d; failing on its
    # starting code too): P3 - P2 = 1.1e-5 (end 1 near-fanned), the ray all but parallel to end
    # disc 1, z' and W both vanishing within 1e-16 of u = 1. The exact solid is [2.951042,
    # 3.000265] (the discs past the root of z', out to end disc 1's face) and [3.001244, 3.374918];
    # the library reported one interval, covering the gap of 0.001 (43 tol): a re-solved stretch's
    # piece ending with the noise cluster at u = 1 took the chord end on the side of the frame's
    # W(1) for where W / z' runs off before the root of z', but W changes sign in that cluster
    # too. The side is now W's at the root, from the world segment (world_w_sign_at_slope_root).
    "near_fanned_end_1_pole_side_from_w_at_the_root": (
        [[-0.9175438162911118, 0.0, 0.2360421315880299, 0.23134632329292948],
         [-0.03328418035543712, 0.5076878790642767, 0.980095240933974, 0.05644626574604504],
         [-0.1827111132372139, 9.581706548675356e-06, -0.6128932717502104, 0.15],
         [-0.1827111132372139, 0.0, -0.6128874188066845, 0.05]],
        [-0.1022137471637543, -1.563301016361041, -3.1721281700626838, 0.0, -0.030215787784624845, 0.5210470234447723, 0.8529929692136373, INF]),
    # found by the twenty-fourth session's eighth near_fanned run (on f6a3c6f; failing on its
    # starting code too): end 1 tangent 6.7e-9 (P3 - P2 = (-5.9e-9, 3.1e-9, 0)), the ray within
    # 8e-18 of P3 and 7.7e-17 rad off parallel to end disc 1 (d . T = 5.2e-25), crossing that
    # disc's plane 0.75 r from P3 (t = 2.118071, the exact exit, a cap). The library's exit was
    # the end ball's chord end (2.142793, 0.025 late): a re-solved stretch's fold candidate at u = 1
    # kept the frame's W / z' (both noise there) because world_slope did not resolve z' at the end,
    # though double-double placed its sign. The world's offset is now taken wherever it is placed.
    "near_fanned_end_1_ray_through_p3_fold_candidate_takes_the_placed_offset": (
        [[-0.8417199779103948, 0.0, 1e-05, 0.09967041632663365],
         [-0.7118092392201802, 0.07047248869672917, 0.0, 0.09967041632663365],
         [5.923271675813369e-09, -3.118600628453405e-09, -0.6411340037195243, 0.09967041632663365],
         [0.0, 0.0, -0.6411340037195243, 0.09967041632663365]],
        [0.35885193561308, 0.6815805418091919, 1.251225213190623, 0.0, -0.1756389593460486, -0.33359746790653505, -0.9262093096952684, INF]),
    # found by the twenty-fourth session's tenth near_fanned run (on 3adaafa; failing on its
    # starting code too): P0 == P3, end 1 tangent 2.7e-6, the ray parallel to end disc 1 to 1e-16
    # and 8.2e-5 from P3, z' with its root within 1e-16 of u = 1. The exact solid is [2.985359,
    # 3.295139] (its entry the end ball's near chord end, where the discs just before that root
    # carry the ray's point) with [3.133989, 3.282619] inside it (the end sweep past the root);
    # the library's entry was P3's own crossing, 3.133989 (0.149 late): the piece reaching the end
    # ended at the frame's W / z', which cannot see the root. It now ends at the chord end on the
    # side the discs before the root run out to (pole_inside_end_side).
    "near_fanned_end_1_pole_inside_the_end_half_chord_missed": (
        [[0.0, 0.9658210792447197, 0.8783530990087973, 0.14863039814839196],
         [0.25139362538452237, -0.7575044997677369, 0.14863039814839196, 0.14863039814839196],
         [-2.6680696579759504e-06, 0.9658210792447197, 0.8783530990790197, 0.14863039814839196],
         [0.0, 0.9658210792447197, 0.8783530990087973, 0.14863039814839196]],
        [8.248516771155648e-05, 0.9658210792447197, 4.0123420797915355, 0.0, -2.6319546172235e-05, 0.0, -0.9999999996536407, INF]),
    # found by the twenty-fourth session's twelfth near_fanned run (on 545aaac; failing on its
    # starting code too), fixed in the twenty-fifth: a planar segment (x = 0), end 0 tangent
    # 1.1e-5, the ray all but along -x (1e-10 rad off) through P0. The exact solid is [3.988024,
    # 4.071614], its entry a fold of s at u = 3.4e-6. The range is in-plane by the frame's measure
    # (z' within 1e-9 of |x'|, |y'|), and its end sweep took the discs' crossings monotone from disc
    # 0's (t = 8614.6) to its far disc's, as d.p' keeps its sign there; P and Q both vanish about
    # the end and P / Q folds between: the entry was 4.042637 (0.0546 late). The end sweeps now
    # take the extremes of P / Q between their ends from the world segment (world_crossing_extent).
    "near_fanned_end_0_planar_ray_across_fold_entry_late": (
        [[0.0, 0.0, -0.9507106713119633, 0.47357924407465507],
         [0.0, 1.080967052029878e-05, -0.9507130891283953, 0.47357924407465507],
         [0.0, -0.1825948279947489, 0.0, 0.47357924407465507],
         [0.0, 0.0, 0.24690835570339265, 0.47357924407465507]],
        [3.5980346059794255, -3.428591768449839e-10, -0.9507106728448318, 0.0, -1.0, 9.529068349570634e-11, 4.260294034809503e-10, INF]),
    # found by the near_fanned strategy in the fifteenth session's sixth run (fails on the
    # fourteenth session's code too), fixed in the twenty-fifth: near_point_segment_parallel_within_ulps_reversed
    # shrunk a millionfold (P2 - P1 = (3e-13, -5e-13, 8e-13)), the same ray through P0 == P1 ==
    # P3, tilted 4.4e-17 rad from the discs. The exact solid is [1.5, 2.0] (the cusp's disc at u =
    # 2/3 taken for its ball: [1.5, 2.4907]); the library reported disc 1's whole chord [1.5, 2.5]:
    # the end sweep was cut by the discs' drift at 1 - u = 1e-6 by a linear estimate (the radii
    # drift as (1 - u)^3 there), its crossings short of the chord's end, and the end ball's chord
    # stood for the rest. The cut now goes as far as the drift allows (kSweepDriftBisections).
    "near_point_segment_parallel_within_ulps_shrunk": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.5],
         [3e-13, -5e-13, 8e-13, 0.5],
         [0.0, 0.0, 0.0, 0.5]],
        [0.0, -1.695996608010176, -1.0599978800063599, 0.0, 0.0, 0.847998304005088, 0.5299989400031799, INF]),
    # found by the twenty-fifth session's first near_fanned run (on 1b8b34c; failing on its
    # starting code too): a planar segment (y = 0), end 0 fanned to 1.2e-12 (P2 == P0), the ray
    # all but along z, 1.5e-7 rad off parallel to the discs next to the end (z' has a root at u ~
    # 4.5e-5) and 0.12 off their planes: it meets no disc. The in-plane range's noise cluster of W
    # over u in [0, 4.5e-5], where the world's z' changes sign and its discs drift (no sweep), was
    # taken for the ray lying in those planes: the balls' chords, an interval [2.368, 2.637]
    # invented. The world's offsets of the crossings bound clear of the chord now drop it
    # (world_discs_miss_over).
    "near_fanned_end_0_in_plane_cluster_crossing_far_off_the_discs": (
        [[1e-05, 0.0, 0.0, 0.19944787551814908],
         [1.0000001201402875e-05, 0.0, -2.539431291404497e-19, 0.29588649435759146],
         [1e-05, 0.0, 0.0, 0.3989272993439558],
         [0.10800999725784544, 0.0, -2.283030721418571e-08, 0.4072042234214675]],
        [-0.1172729542879487, 0.08891876989617148, -2.5024252193321823, 0.0, 2.1081440551750922e-07, -0.0, 0.9999999999999779, INF]),
    # found by the twenty-fifth session's third near_fanned run (on 2938380; failing on its
    # starting code too): end 0 tangent 1.7e-5 along -x, the ray in end disc 0's plane (its x is
    # P0's, tilted 1.1e-19 rad). The discs next to the end pivot about the ray's point at t =
    # 3.9715: their crossing jumps from disc 0's t = 0 to 3.9715 within 1e-13 of u and creeps on by
    # 3.2e-12 up to 6.6e-13, the edge of a narrow noise cluster of N in the stretch solved again
    # there. The local in-plane rule's sweep from the end reached 4.2e-13 and the piece beyond
    # began at the cluster's edge: a gap of 3.2e-12 between them, reported as an exit and an
    # entry. A narrow noise cluster at a segment end now adds its discs' sweep (add_stretch_sweep).
    "near_fanned_end_0_ray_in_end_plane_gap_at_a_narrow_end_cluster": (
        [[0.22030929435167423, 0.0, 0.8, 0.26522792357777053],
         [0.22029244869621717, 0.0, 0.8, 0.26522792357777053],
         [-0.043502704343817866, -0.5908788350615145, -0.06057494445901246, 0.26522792357777053],
         [-0.9804287846189013, -0.49952242346952314, -0.27073175536367156, 0.26522792357777053]],
        [0.22030929435167423, 1.491573341271344, 4.508785508477927, 0.0, -1.137672026043301e-19, -0.40220754279288135, -0.9155485200252975, INF]),
    # found by the twenty-first session's eighth near_fanned run (failing on its starting code
    # too), fixed in the twenty-fifth: P1 == P3 and P2 1.1e-7 from them (the segment stalls at P3
    # from u ~ 0.77 on, its end tangent 1.1e-7), the ray through P3 at t = 4 and 5e-10 rad off end
    # disc 1's plane. The exact exit is P3 (3.999999998). The twenty-second session fixed a piece
    # that reached past it; the sweeps at a root of the frame's z' at u = 1 - 1.2e-7, where the
    # world's z' is 6.4e-15 and its root lies 2.1e-13 inside the end, still ran from P3's
    # crossing out to the chord's ends, inventing (4.010529, 4.099114). add_sweep now makes no
    # sweep where the world places z''s sign over the discs it would stand for on both sides.
    "stalled_end_1_sweeps_past_the_end_point": (
        [[0.020441017294484665, 0.2783213397562563, 0.9818824600127538, 0.09911385001407474],
         [0.0, 0.0980195871751317, -0.1277898264646551, 0.09911385001407474],
         [1.4384343059269002e-16, 0.0980195871751317, -0.12778971381841162, 0.09911385001407474],
         [0.0, 0.0980195871751317, -0.1277898264646551, 0.09911385001407474]],
        [-1.7047471007317556, 3.716560359716831, -0.12778982428778116, 0.0, 0.4261867751829389, -0.9046351931354247, -5.442184836270967e-10, INF]),
    # found by the twenty-fifth session's fifth near_fanned run (on 42f40d5; failing on its
    # starting code too): end 1 fanned to 2e-12, the ray through P3 and parallel to disc u0 1.9e-6
    # of u before it (the fan has turned to P2 - P1's normal plane there). The discs before u0
    # cross the ray from the rim at 0.99988687 down to a fold at 0.99999716 (2.0001249) and out to
    # infinity at u0; those after it from minus infinity up to P3 (2.0): a gap of 1.25e-4 between.
    # The one-sided sweep's first-order model (W affine in u) put the first side's finite end at
    # 2.0000560, 4.4 tol early; W bends within 1e-6 of u0 there. The sweep's finite end is now the
    # world's extreme of the crossings over its far part (world_crossing_extent).
    "near_fanned_end_1_sweep_model_end_before_the_fold": (
        [[0.0, -0.008991442178326592, 0.0, 0.15329427033792303],
         [0.8658838156904838, -0.0755782926059656, 0.0, 0.1042925610523017],
         [1.2735240983366797e-12, -0.2, 1.6863801000953287e-12, 0.15499224895547614],
         [0.0, -0.2, 0.0, 0.0670773623702208]],
        [0.0, -0.20000715619133894, 1.9999999999871971, 0.0, 0.0, 3.5780956694586137e-06, -0.9999999999935986, INF]),
    # found by the twenty-fifth session's third general run (strategy degenerate, on 97bee04;
    # failing on its starting code too): a zero-radius tip at P3 that the ray passes 1e-16 off
    # (exactly, in rationals), the discs next to it crossing the ray 12.6 radii out. A plane-clipped
    # range 1.6e-12 of u wide at the tip took the fast path, whose convex trough of N (its
    # derivatives kept to four digits by the restriction) made a touch at t = 4.125. Ranges that
    # narrow now skip the fast path: the general solve checks its pieces on the world segment.
    "degenerate_tip_passed_1e_16_off_touch_invented_by_a_narrow_range": (
        [[0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 1.0, 0.25],
         [0.0, 0.0, -0.375, 0.25],
         [0.0, -0.375, 0.09375, 0.0]],
        [-1.0813861350851335, -2.943292070827192, -2.947648504926938, 0.0, 0.26215421456609295, 0.6226162595944708, 0.7373087284671365, INF]),
    # found by the twenty-fifth session's thirteenth near_fanned run (on 72a757a; failing on its
    # starting code too): end 1 fanned to 1.1e-12 (along x), the ray all but along y, parallel to
    # end disc 1's plane to 2.7e-7 rad and 1.2e-6 off it, through the end ball. The root of z'
    # lies 1.2e-18 of u inside the end, and the fan's discs before it (normals T + lambda a,
    # lambda past the root's) sweep the end ball's whole chord [2.4933, 3.0592]; the range's N saw
    # no piece, and the end rule swept only the discs past the root (crossing at t < -1.9): the
    # whole interval was missed. The end rule now adds the fan's wedge there where it decides.
    "fanned_end_1_pole_inside_the_end_fan_sweeps_the_chord_missed": (
        [[-0.7720303918372093, 0.0, -0.32000503840711747, 0.4197923770425504],
         [-0.44217866353413704, 0.0, 0.13861340580429382, 0.08369117272384873],
         [-0.6798990586036763, 0.12106127973893721, -0.73432068452342, 0.49999999999999994],
         [-0.6798990586026092, 0.12106127973893721, -0.73432068452342, 0.3656753262923333]],
        [-0.6798995673865527, -2.6551680204121433, -0.965973140100064, 0.0, -2.6661073599724735e-07, 0.9999999999999645, 0.0, INF]),
    # found by the twenty-fifth session's fourteenth near_fanned run (on 8546d84; failing on its
    # starting code too): end 1 tangent 1.3e-5, the radius tapering 0.5 -> 0.05 into it, the ray
    # entering through end disc 1 (2.00001) and grazing out at the rim of disc 1 - 6e-7
    # (2.0064523). A one-sided sweep at a root of z' 2e-5 of u before the end ran its infinite side
    # out to ball t0's chord end (2.0066488, 3.9 tol late), where the discs that carry the
    # crossing that far, nearer the end, are thinner: it is now clipped to the chord of the disc
    # the model puts there.
    "near_fanned_tapered_end_1_sweep_past_the_rim": (
        [[0.0, 0.42182918853759177, 0.0, 0.5],
         [0.0, -0.07385464526150964, -0.8408450958958862, 0.3413760325295429],
         [0.4500372954628167, -0.333345555162964, 0.36054076118902495, 0.5],
         [0.4500372954628167, -0.3333333333333333, 0.3605402319875155, 0.05]],
        [0.4604555295632582, 1.6669015094246045, 0.3224533055220828, 0.0, 0.0, -0.9990638842680593, 0.0432591626273315, INF]),
    # found by the twenty-fifth session's nineteenth near_fanned run (on 8d3309c; failing on its
    # starting code too): end 0 tangent 8.7e-7, the ray all but along x. The exact exit is the rim
    # of disc u = 2.6448e-4 (2.6012411), 2e-6 of u past a root of z', where the crossing comes in
    # from infinity through the chord's far end. The rim's side came from world_exit_side, whose
    # halving from the rim root to u = 0 (z' < 0 at both, > 0 between: two roots it did not see)
    # landed on the rim before the root of z', on the near side: an exit 0.15 early. It now
    # steps out from the root to the first point outside before halving (kExitSearchSteps).
    "near_fanned_end_0_exit_side_past_a_pair_of_slope_roots": (
        [[-3.944021600473783e-05, 0.0, 0.0, 0.15055054697127834],
         [-3.944021600473783e-05, -8.698112347847917e-07, 0.0, 0.20511140468280759],
         [0.0, 0.0, 0.0, 0.1795020643787955],
         [-0.3, -0.10975301656432479, 0.02, 0.23230039885550452]],
        [-2.450709439099709, -4.0946554067966445e-05, -0.0026154002524664773, 0.0, 0.999999999983852, 5.682960444262986e-06, 0.0, INF]),
    # found by the twenty-fifth session's twenty-second near_fanned run (on 294a71a; failing on
    # its starting code too; KNOWN_FAILURES until the twenty-sixth session): end 0 tangent 6e-9
    # along -y, the ray (along (-0.777, 0, 0.629), y within 1.5e-8 of P0's) exactly parallel to end
    # disc 0, and z' = d . p' = a u^2 exactly (P0, P1, P2 on one line along y). The exact solid is
    # [2.840082, 2.995985], its exit a fold of the discs' crossings at u = 5.2e-5. The end's
    # one-sided sweep (parallel_sweep_at -> add_sweep, the double root's model) took its finite end
    # from the model at 1e-4 of u, where the model's dropped cubic term of W had the crossings
    # still rising: an exit at 2.998955, 186 tol late. Its finite end is now the world's extent
    # (world_crossing_extent) over the model's far part, as for a simple root.
    "near_fanned_end_0_parallel_end_sweep_past_the_fold": (
        [[0.0, 1.0, 0.0, 0.15991817700587066],
         [0.0, 0.9999999940328264, 0.0, 0.15991817700587066],
         [0.0, -0.7886949096667726, 0.0, 0.15991817700587066],
         [0.8010735156117703, -0.9085300971190771, 0.19841009382145303, 0.15991817700587066]],
        [2.331253611888136, 1.0000000145290477, -1.8881887080105424, 0.0, -0.7770845372960453, 0.0, 0.6293962360035141, INF]),
    # found by the twenty-sixth session's first near_fanned run (on a431e44; failing on its
    # starting code too): end 1 fanned to 7e-12, the ray through P3's x. The discs' crossings fold
    # at u = 0.9999974 (the exit 1.974387), then run out of the chord before a root of z' 7.8e-13
    # of u before the end and come back in past it (the entry through end disc 1, 2.006166). A
    # re-solved stretch's piece ending at a seam inside the fan's sliver was split at that root
    # (slope_root_in_piece), and its part above the root took the fan's wedge's first piece too,
    # from the chord's start, out to the chord's end: the gap of 0.032 covered. The split is no
    # longer made at a root inside a decided fan's sliver, whose wedge stands for both sides.
    "near_fanned_end_1_split_at_a_slope_root_inside_the_fans_sliver": (
        [[0.35283704636655355, -0.9033378004979862, 0.0, 0.19602844998932745],
         [0.35283704636655355, -0.9033378004979862, 0.23099508673339275, 0.5],
         [0.8125003778792079, -0.6462138025083852, 0.831398804822709, 0.1777485216413735],
         [0.8125003778863262, -0.646213802509064, 0.831398804822709, 0.05]],
        [0.8125003778863262, -2.5718195919097435, 0.29057780367287755, 0.0, 0.0, 0.9598439147166781, 0.2805345956942966, INF]),
    # found by the twenty-sixth session's second near_fanned run (on a431e44; failing on its
    # starting code too): end 1 fanned to 2.6e-12, the ray along z within 1e-11 of P3 and 8e-13 rad
    # off end disc 1's plane, which holds its chord [1.818, 2.182] whole. The world's z' (a
    # quadratic) is > 0 at the end and at the in-plane end sweep's far disc, 1.25e-11 of u before
    # it, but < 0 between (roots at 4.6e-13 and 9e-12 of u): the sweep, taken as monotone from disc
    # 1's crossing to the far disc's (1.4e-5 of the chord), left a gap of 0.031 in the solid. The
    # sweep now looks for the quadratic's vertex between (world_slope_vertex_between) and sweeps
    # the two roots' sides (add_in_plane_end_sweep_across_two_roots).
    "near_fanned_end_1_in_plane_end_sweep_across_two_slope_roots": (
        [[-0.3856103215303167, -0.25826248532095775, -0.5141445277245403, 0.18193952899682303],
         [0.0, 0.5792329047414482, 0.0, 0.18193952899682303],
         [0.749916740996365, 0.821693013972673, 0.0, 0.18193952899682303],
         [0.7499167409938035, 0.821693013972673, 0.0, 0.18193952899682303]],
        [0.749916740995488, 0.8216930139869838, -2.0, 0.0, -8.42275479524341e-13, -7.1553808783044996e-12, 1.0, INF]),
    # found by the twenty-sixth session's fourth near_fanned run (on 66b67f5, whose rule against
    # splitting a piece at a root of z' inside a decided fan's sliver broke it; passing on
    # a431e44): end 0 fanned to 9e-12, the discs' crossings run from end disc 0's (2.286851) out of
    # the chord (2.737) to a root of z' 1.26e-11 of u after the end, come back in from the other
    # side (1.818249) and fold at u = 3.05e-6 (the exit 1.979358). A re-solved stretch's piece
    # beginning at a rim root inside the sliver needs its split at that root (no wedge joins it
    # there); without it the piece covered the gap of 0.31.
    "near_fanned_end_0_split_at_a_slope_root_inside_the_sliver_kept_at_a_rim": (
        [[-0.6803131507140181, -0.5180724888959815, 0.0, 0.4627375951230089],
         [-0.6803131507116946, -0.5180724889043798, -2.1200541111159737e-12, 0.36633045702878414],
         [0.27982400659555373, 0.0, -1.0, 0.4785081493593591],
         [-0.24897327492837484, -1.0, 0.41827897753932564, 0.28407311845790095]],
        [-1.9296114073625592, 1.189153540161949, -0.8459349496641106, 0.0, 0.5300138417768966, -0.7550848697981777, 0.38591730581403555, INF]),
    # found by the twenty-sixth session's fifth near_fanned run (on bc62fca; failing on its
    # starting code too): P0 == P3, end 0 tangent 2.4e-10, the ray in the plane z = P0's. A root of
    # z' at u = 2/3 - 1e-13: the discs before it carry the ray's point out through the chord's
    # start, those after it come in from its end (3.932610) and fold back over the rest. The
    # piece after it begins at a frame root of N 2.7e-9 of u past the root (N's noise: the world
    # puts that point inside its disc), whose side world_exit_side gave: its steps out passed over
    # the discs' outside stretch about the root (1.6e-10 wide) and it found the rim on the far side,
    # the chord's start. Between the fold (3.7956535) and the one-sided sweep's end (3.7956550) a
    # gap of 1.5e-6 was invented. The steps now stop at a change of z''s placed sign.
    "near_fanned_loop_exit_side_steps_past_a_slope_root": (
        [[-0.8775328203916399, 0.0, 0.0015231823298942349, 0.21541410152791385],
         [-0.8775328201555943, -1.0792855186700277e-10, 0.0015231823298942349, 0.1795476108603714],
         [-0.6939573004801836, -1e-05, 0.0, 0.1448064585114694],
         [-0.8775328203916399, 0.0, 0.0015231823298942349, 0.37]],
        [-2.374278899851549, -3.3620585135495373, 0.0015231823298942349, 0.0, 0.41582974689050467, 0.9094424784454369, 0.0, INF]),
    # found by the twenty-sixth session's ninth near_fanned run (on 4041de9; failing on its
    # starting code too): end 1 fanned to 1.7e-12, the ray 1e-3 rad off parallel to end disc 1,
    # whose plane it crosses at t = 151.98, 148 from P3 (r = 0.36). A re-solved stretch's piece
    # ran to the end with N's last coefficient < 0 by its noise (a cluster at the end), and took
    # end disc 1's crossing as its exit: 151.98 for 3.750665. A cap end is now a candidate only
    # where the world puts that crossing inside the end disc.
    "near_fanned_end_1_cap_candidate_off_its_disc": (
        [[-1e-05, 0.35223950855799635, 1.0, 0.3625755495997812],
         [0.0, -0.00021880688311144467, 0.0, 0.3625755495997812],
         [0.0, -0.2975215095413063, -0.600757238869553, 0.3625755495997812],
         [0.0, -0.2975215095401075, -0.600757238870797, 0.3625755495997812]],
        [3.388085818586434, -0.300864361940111, -0.6039835762539899, 0.0, -0.9999990598642433, 0.0009873559743008341, 0.000951524466108384, INF]),
    # found by the twenty-sixth session's first general run (strategy tapered, on 4041de9; failing
    # on its starting code too): P1 == P2 == P3, so p = (1 - u)^3 P0 is a straight cone from a
    # zero-radius tip at P0 to r = 0.25 at the stalled end P3; the ray starts inside and runs out
    # through the tip (t = 2.027027). The piece's candidate at the tip had the world's offset
    # -2.5e-33 (its rounding) against a half chord of 0 and was dropped as off its disc: the exit
    # came at the end ball's chord end, 0.585. offset_in_disc now allows the offset's own rounding
    # (kWorldOffsetFloor).
    "tapered_cone_tip_the_ray_leaves_through": (
        [[0.0, 0.125, 0.75, 0.0],
         [0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25],
         [0.0, 0.0, 0.0, 0.25]],
        [0.0, 0.125, 0.0, 0.0, 0.0, 0.0, 0.37, INF]),
    # found by the twenty-sixth session's fourteenth near_fanned run (on 845895b; failing on its
    # starting code too): end 1 tangent 1.9e-5, the ray through the centre curve next to the end
    # (within 1e-9 r) and parallel to end disc 1 to 1e-20 (z' = 0 within 1e-20 of u = 1). The
    # discs' crossings leave the centre for the chord's start 5.4e-15 of u before the end, where
    # the solid's entry is (3.0659366); the frame's root there had the world's point outside,
    # and the piece began at the world's rim between it and the piece's other end, whose offset
    # (the last point found inside) is 0.989 of the half chord: the offset jumps by 0.02 of it
    # from one ulp of u to the next, an entry 0.0056 late. It is now the chord end on that side.
    "near_fanned_end_1_world_rim_between_adjacent_ulps": (
        [[0.46347163357045607, 0.44063219499488837, 0.0, 0.49999999999999994],
         [0.0, -0.9897640012330484, 0.7918932835216941, 0.49999999999999994],
         [-0.10279073144567033, -0.4489571617942613, 0.0, 0.49999999999999994],
         [-0.10278654527945963, -0.4489388779541298, 0.0, 0.49999999999999994]],
        [-1.6697682604721884, -0.09017147146836912, -3.1830422348186853, 0.0, 0.4394306193293272, -0.1006095873378332, 0.8926244684813177, INF]),
    # found by the twenty-sixth session's third general run (strategy degenerate, on cfaffe3;
    # failing on its starting code too): a zero-radius tip P0 (r ~ 0.75 u), the ray in end disc
    # 0's plane and 2.8e-17 off P0 (0.7 and 0.8 are not doubles). The local in-plane rule, in a
    # range 1.6e-6 of u wide, placed W's root (exactly at the end) at u = 3.8e-16, where the
    # disc's radius has grown past the ray's distance, and took its chord: a touch at 0.875
    # invented. The root's placement now counts the range's W floor with the frame's rounding
    # (frame_w_floor), so that it reaches the end, whose in-plane sweep finds nothing.
    "degenerate_tip_in_plane_root_of_W_at_the_end": (
        [[0.0, 0.0, -0.3125, 0.0],
         [0.0, 0.0, -0.375, 0.25],
         [0.0, 0.5, 0.0, 0.25],
         [0.0, 0.875, 0.0, 0.25]],
        [-0.525, -0.7000000000000001, -0.3125, 0.0, 0.6, 0.8, 0.0, INF]),
    # found by the twenty-sixth session's twenty-fourth near_fanned run (on c17c007; failing on
    # its starting code too; KNOWN_FAILURES for an hour): end 0 tangent 4.5e-12 along z, the ray
    # along -x through P0's y and 1e-10 rad off end disc 0's plane (z' ~ 1e-21..1e-16 over the
    # first 1e-6 of u: the in-plane rule's ranges). The discs' crossings run monotonically from end
    # disc 0's (2.430866) to the rim of disc 1.163e-6 (2.877264), with |W| < |z'| sqrt D and no
    # root of W past 1e-7 of u; the in-plane rule, which looks only at W's roots, reported
    # [2.430866, 2.432853] and [2.433307, 2.434022]. Each in-plane range short enough for its
    # discs to be one ball now adds its stretch sweep (add_stretch_sweep).
    "near_fanned_end_0_in_plane_sweep_cut_short": (
        [[0.0, -0.9999999999999999, -0.5618196630754254, 0.4463969583885316],
         [0.0, -0.9999999999999999, -0.5618196630709006, 0.4463969583885316],
         [0.0, 0.7, -0.2935190365971637, 0.4463969583885316],
         [0.0, 0.9999999999999999, -0.4, 0.4463969583885316]],
        [2.430866724329233, -0.9999999999999999, -0.5618196633194547, 0.0, -1.0, 0.0, 1.0038776849809251e-10, INF]),
    # found by the twenty-sixth session's thirtieth near_fanned run (on 8d41f7f; failing on its
    # starting code too; KNOWN_FAILURES for a few minutes): end 0 fanned to 4.7e-12 along y, the
    # segment's first three points and the ray in the plane z = 0, the ray along x (exactly
    # parallel to end disc 0) 2.6e-8 (1e-7 r) off its plane. The fan's wedge does not decide (e.T
    # = 0), and the chord rule at the end took ball 0's whole chord, covering the gap [3.432026,
    # 3.542342]: with the ray off the end disc's plane (the world's W there not 0) the end's
    # one-sided sweep stands for the discs instead.
    "near_fanned_planar_end_0_gap_covered": (
        [[-6.103515625e-05, -0.3907397232263009, 0.0, 0.2579022452618484],
         [-6.103515625e-05, -0.3907397232215899, 0.0, 0.2516475517581835],
         [0.0, 0.6816121509095461, 0.0, 0.12685381439656018],
         [-0.17508260110905183, 0.0, 0.4879233825776723, 0.1]],
        [-3.5419500638531236, -0.3907397490165254, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twenty-sixth session's thirty-second near_fanned run (on cffb5ac; failing on
    # its starting code too; KNOWN_FAILURES until the twenty-seventh session): end 1 tangent 8e-8
    # along -x, the ray along z 2.6e-6 off P3's x. z' = 0 at 1 - 5.5e-8, where P and Q have all but
    # a common root, so the crossings beyond that pole are no Moebius curve: they run down from
    # +inf to a fold at 1 - 1e-7 (outside the discs, 3.2268) and back. The in-plane end sweep across
    # the root took its far side as monotone from disc 1 - 2.4e-7's crossing (3.2536) and missed
    # the discs' part down to the rim (3.239308). Each side of the root now takes its folds from
    # the world segment (sweep_folds).
    "near_fanned_end_1_sweep_across_root_folds_on_the_far_side": (
        [[0.0, -0.9576904004561992, 0.013802544535536088, 0.15],
         [-0.24420673819563965, 0.0, 0.0, 0.23128497951702381],
         [0.48603001933864287, 0.0, 0.0, 0.05656608827704333],
         [0.48602993928436633, 0.0, 0.0, 0.36456665327043974]],
        [0.4860274347438971, -0.34463586582887157, -3.358198553389784, 0.0, 7.915725468162668e-07, 0.0, 0.9999999999996867, INF]),
    # found by the twenty-sixth session's 26th near_fanned run (on 8d41f7f; failing on its starting
    # code too; KNOWN_FAILURES until the twenty-seventh session): end 0 tangent 7.1e-13 (P0 ==
    # P2), the ray entering through end disc 1 and leaving by the rim of disc 1.72e-6 (2.033153).
    # N's cluster at the end, 6.7e-4 of u wide, was solved again on its restricted cubics, whose
    # derivatives grow like u^2 from ~1e-16 of their coefficients at the discs that meet the ray
    # to 2e-10 at its far end, so the stretch passed as resolvable: N came out positive at 1.4
    # times its floor where the discs hold the ray, and the exit was disc 1.70e-6's crossing,
    # 0.012 early. A cluster is now always solved again on the world segment's stretch.
    "near_fanned_end_0_cluster_solved_again_on_the_world_stretch": (
        [[0.0, -0.3064365236596486, 0.0, 0.1960744473000266],
         [-7.116238069319e-13, -0.3064365236603861, 0.0, 0.1550184050161262],
         [0.0, -0.3064365236596486, 0.0, 0.11007783716600762],
         [0.2538620992655003, 0.010983452422377527, -0.00995509924811988, 0.30747563967225294]],
        [1.5136204189099853, 0.6090097434736916, -0.9530253480167095, 0.0, -0.7021861221854423, -0.4456275822933309, 0.5552933528411551, INF]),
    # found by the twenty-sixth session's 28th near_fanned run (on 8d41f7f; failing on its starting
    # code too; KNOWN_FAILURES until the twenty-seventh session): end 0 tangent 1.2e-8, the ray all
    # but along -z through P0's neighbourhood. The exact gap [2.930752, 2.935269] between two
    # intervals; the library's [2.935271, 2.945412] was in the wrong place (its exit end disc 0's
    # plane crossing), from N's cluster at the end solved again on the restricted cubics: fixed
    # with near_fanned_end_0_cluster_solved_again_on_the_world_stretch.
    "near_fanned_end_0_gap_placed_by_the_world_stretch": (
        [[0.5018418383546259, -0.16931751398250827, 0.0, 0.4556850259515918],
         [0.5018418272660127, -0.16931754034672614, 0.0, 0.4556850259515918],
         [-1e-05, 0.40272274606871883, 1e-09, 0.4556850259515918],
         [-0.8839197563196999, -0.1416432086396815, -0.6997287240848622, 0.4556850259515918]],
        [0.5018521899163597, -0.1692929021736849, 3.1660138612516437, 0.0, -3.526612394121765e-06, -8.384851703570558e-06, -0.9999999999586286, INF]),
    # found by the twenty-sixth session's 27th near_fanned run (on 8d41f7f; failing on its starting
    # code too; KNOWN_FAILURES until the twenty-seventh session): a loop, P0 == P3, end 1 tangent
    # 1.6e-9 (1.9e-9 of the span: not fanned by kFannedEndTangent), the ray through P3 within
    # 1e-16 and 1e-16 rad off end disc 1's plane; z' = 0 3.8e-25 of u past the end. The discs
    # within ~1e-24 of u of the end, between two doubles, carry the ray's point from P3 (2.297788)
    # out to the rim (2.407659); N's pieces see none of them and the library exited at P3, 0.11
    # early. With no pole inside, the end's discs now take their sweep (add_in_plane_end_sweep).
    "near_fanned_loop_end_1_sweep_below_the_resolution_of_u": (
        [[0.0, 0.0, 0.0, 0.17870094376589457],
         [-0.7681156867077799, 0.28055644546965364, -0.08752790521710696, 0.08654984425868589],
         [7.188108869454957e-10, -1.381998653411663e-09, 1.0832744833175809e-10, 0.35098368848297185],
         [0.0, 0.0, 0.0, 0.10987111992591946]],
        [-0.49158193788569277, -0.4283907505306699, -2.203328844767251, 0.0, 0.2139370341801282, 0.18643615555305795, 0.9588912896198436, INF]),
    # found by the twenty-seventh session's first near_fanned run (on ff80f7e; failing on the
    # twenty-sixth session's final solver too): end 0 tangent 3e-6 along y, the ray along x 6e-5
    # rad off end disc 0's plane, its crossing 0.42 r from P0; z' = 0 8e-6 of u before the end.
    # The exact interval runs from end disc 0's face (3.694898) to the rim of disc 5.3e-9; in a
    # candidate range 6.3e-9 wide the end's one-sided sweep (add_end_sweep) took its far disc's
    # crossing from the frame's W / z', 0.14 before the end disc's where the world has the discs'
    # crossings run on from it the other way, and entered at 3.550588. The far crossing is now the
    # world's.
    "near_fanned_end_0_end_sweep_far_crossing_from_the_world": (
        [[0.0, -0.18418988221962374, 0.04, 0.2876002139081886],
         [0.0, -0.18418685127189666, 0.04, 0.2876002139081886],
         [0.0, 0.0, 0.0, 0.2876002139081886],
         [0.0, 0.2974079427927145, 0.0, 0.2876002139081886]],
        [-3.6105809415155248, -0.18442255443210537, 0.12553458776137882, 0.0, 0.9999999980173131, 6.297121483596616e-05, 1.0803172449681854e-11, INF]),
    # found by the twenty-sixth session's twenty-second near_fanned run (on c17c007; failing on its
    # starting code too; KNOWN_FAILURES until the twenty-seventh session): end 1 fanned to 1.2e-12,
    # the ray along y, 3.5e-10 below P3's plane z = const and 0.059 off P3 in x, 6e-14 rad off the
    # fan's planes. The exact solid is [2.120033 cap1, 2.424904]: the fan's discs carry the ray's
    # point from end disc 1's face to the rim within 2e-13 of u. N over the range is a noise
    # cluster at the end, 4.6e-7 of u, not resolvable, whose discs' radii drift 1.1e-6 r, so its
    # stretch sweep declined, and the library reported a touch at the face. Such a cluster at a
    # segment end now takes the end's sweep as far as its discs stay the end ball.
    "near_fanned_end_1_unresolved_cluster_takes_the_end_sweep": (
        [[0.0, 0.9051047292438299, -0.5, 0.4805713435818119],
         [-0.32435545149917766, 0.0, 0.3297469297228244, 0.26447673135510236],
         [0.6031315320025826, 6.17712345989462e-14, 3.4497918298915864e-09, 0.07291721734724467],
         [0.6031315320027089, 0.0, 3.450980629562602e-09, 0.4289445470955613]],
        [0.661869041785486, -1.999999999987746, 3.215150009001206e-09, 0.0, 0.0, 1.0, 0.0, INF]),
    # found by the twenty-second session's second general run (strategy grazing, on 114036c;
    # failing on its starting code too; KNOWN_FAILURES until the twenty-seventh session): P = (p -
    # o) . p' and Q = d . p' have roots 1.1e-17 of u apart at u0 = 0.3619436586 (no common factor:
    # the ray lies all but in disc u0's plane), its crossings 1e-5 r inside the rims there. The
    # discs' crossings fold back 1.2e-8 of u on either side of u0 and leave a gap of 3.7e-9 (1e-4
    # tol) about the asymptote P' / Q' = 1.00097 between the exact solid's two intervals; the
    # shrunk solid has only the second, so every solid between shrunk and grown enters within
    # [1.0009701, 1.0009795]. The cluster of N about u0 is swept on either side of the root,
    # which leaves the gap; disc u0's chord, taken by the chord rule at both depths, covered it.
    # The chord rule now leaves a root that a two-sided stretch sweep decided to the sweep (whose
    # sides take their folds from the world segment).
    "grazing_common_root_of_slope_and_offset_sides_keep_the_gap": (
        [[-0.34375, 1.0, -0.4375, 0.26436176718292126],
         [0.8, 0.0, 0.22202468093895722, 0.21748231734897844],
         [-0.34375, 1.0, -0.4375, 0.1366502548189509],
         [0.0, -0.0625, 1.0, 0.16005396060202617]],
        [1.1940903299609191, 0.4535310963122835, 0.00975333456379852, 0.0, -0.973380212053934, 0.22874999923157657, 0.014296874951973532, INF]),
    # found by the twenty-seventh session's 25th near_fanned run (on dfc3831; failing on the
    # twenty-sixth session's final solver too): end 0 tangent 3.4e-8, r = 0.05 throughout, the ray
    # through P0 (at t = 2.5); z' = 0 1e-18 of u after the end. The piece of N from the end to the
    # rim of disc 0.135 is split at that root; above it the discs carry the ray's point from the
    # rim (2.430842) up to P0 by 1e-9 of u, where the crossings peak flat, but the frame's S there
    # is noise and the part was a touch at its rim: [2.430842, 2.45] of the solid missed. Each
    # part of a split piece now takes its extreme crossings from the world segment too.
    "near_fanned_end_0_split_parts_take_the_worlds_extremes": (
        [[0.0, -0.3999854614174624, -0.3583338397486918, 0.05],
         [-2.4703543710831665e-08, -0.39998545978763483, -0.35833381621028015, 0.05],
         [0.0, 0.49918580192885753, 0.00680415611911811, 0.05],
         [-0.3999854614174624, 0.026389223004471107, 0.38112031870402263, 0.05]],
        [1.5350930328726906, 0.852984002053058, 1.165987945189161, 0.0, -0.6140372131490762, -0.5011877853882082, -0.6097287139751412, INF]),
    # found by the twenty-seventh session's 28th near_fanned run (on dfc3831; failing on the
    # twenty-sixth session's final solver too): P0 == P2, end 0 tangent 7.8e-8, the ray all but
    # along -z within 2.6e-7 of P0; z' = 0 at u = 1.094e-3. The exact solid is [3.353951, 3.672067]
    # and [3.720817 cap0, 4.087684]; the solve of N's cluster at the end swept the two sides of
    # that root (the local in-plane rule's end sweep across it), but the range's own chord rule,
    # whose frame root lay 1.5e-5 of u off the world's, took disc u0's whole chord over the gap of
    # 0.049 between them. The chord rule leaves a root to a two-sided sweep of a stretch solved
    # again that holds it.
    "near_fanned_end_0_chord_rule_leaves_a_swept_root_to_the_stretch": (
        [[-0.44409783692648375, 0.3652030713594401, 0.0, 0.366866561141914],
         [-0.44409788345426027, 0.3652031337247528, 0.0, 0.366866561141914],
         [-0.44409783692648375, 0.3652030713594401, 0.0, 0.366866561141914],
         [-0.5672816743554233, 0.19259372093462823, 0.0, 0.366866561141914]],
        [-0.4440976411689841, 0.36520280896827073, 3.720817197158746, 0.0, -5.261142626974835e-08, 7.051976902771213e-08, -0.9999999999999962, INF]),
    # found by the twenty-seventh session's 31st near_fanned run (on dfc3831; failing on the
    # twenty-sixth session's final solver too): a straight segment folding back on itself (P1 = 0,
    # P0 == P3, P2 6e-13 from P0), end 1 fanned with T antiparallel to P2 - P1 up to rounding, the
    # ray across the line to 1e-16 rad and 0.02 beyond P3's plane. The fan turns through a half turn
    # there and holds the end ball's whole chord [1.889719, 2.806888]; the library reported
    # nothing (a complete miss): fanned_end_wedge decided only a ray exactly parallel to both
    # planes, and a decided wedge was pushed only through a piece of N, of which there was none.
    "fanned_end_1_antiparallel_fan_holds_the_whole_chord": (
        [[0.3421149530626899, -0.9030340504016365, -0.8559083871851096, 0.4590516660908377],
         [0.0, 0.0, 0.0, 0.4590516660908377],
         [0.3421149530629292, -0.9030340504022681, -0.8559083871857084, 0.4590516660908377],
         [0.3421149530626899, -0.9030340504016365, -0.8559083871851096, 0.4590516660908377]],
        [0.040547106638817776, -2.5787996532687862, 0.7614426353977064, 0.0, 0.12849109594907182, 0.707422390821929, -0.6950133806090301, INF]),
    # found by the twenty-seventh session's 37th near_fanned run (on d39d7ea; failing on the
    # twenty-sixth session's final solver too; KNOWN_FAILURES until the twenty-eighth session):
    # P0 == P3, P2 1.7e-6 off them (end 1 tangent 5.6e-6 of the span), so the curve turns back at
    # u = 1/3 with |p'| ~ 1e-5 |p''| there; r' = 0.21. The ray along z through x = P0.x exits at
    # the rim of disc 0.33333407283817 (3.2386772), where the crossing moves 1.7e6 per unit of u;
    # the frame's root of N lay 4.2e-11 of u past it, its point inside the disc by the frame's W /
    # z' and the world's alike, and s_at's disc point there was the exit, 1.6 tol early. Now the
    # world's rim within kRimRefineWidth past such a root is the piece's end.
    "near_cusp_exit_early_at_the_ball_of_the_turn": (
        [[-8.57881978928371e-05, 0.0, 0.0, 0.1864524518234777],
         [0.0, -0.31328429239752953, -0.027744363310408415, 0.25136523802553995],
         [-8.57881978928371e-05, -1.7396251728461104e-06, 0.0, 0.43785815559722857],
         [-8.57881978928371e-05, 0.0, 0.0, 0.05]],
        [-8.57881978928371e-05, -0.0508457034142771, -3.0000000000000284, 0.0, 0.0, -5.612339856156896e-13, 1.0, INF]),
    # found by the twenty-seventh session's 45th near_fanned run (on d39d7ea; failing on the
    # twenty-sixth session's final solver too; KNOWN_FAILURES until the twenty-eighth session): P0
    # == P3, P2 4.5e-7 off them, so the curve turns back at u = 1/3 as in
    # near_cusp_exit_early_at_the_ball_of_the_turn. The exact solid is one interval [3.301160,
    # 4.104091], the piece of N from the rim 1.3e-12 of u past the turn; the frame put that root
    # 5.9e-9 past it, where the world has the point 0.26 of the half chord from its disc's
    # centre, and its chord end (the ball's far one) left a gap of 6e-8 at 3.775708 between the
    # turn's one-sided sweep and the piece. Now the world's rim past such a root is the piece's end.
    "near_cusp_gap_between_the_ball_chord_and_the_piece": (
        [[0.0, 0.0, 0.6054417812497723, 0.3835220109387916],
         [-0.6, 1e-05, 0.0, 0.3835220109387916],
         [0.0, -4.4767942730967226e-07, 0.6054417812497723, 0.3835220109387916],
         [0.0, 0.0, 0.6054417812497723, 0.3835220109387916]],
        [-3.931523595648171, 0.0, 0.6363329241806264, 0.0, 0.9946556618779415, 0.0, -0.1032478294888277, INF]),
    # found by scripts/variations.py tip 9 (case 128) in the twenty-eighth session (failing on the
    # twenty-seventh's final solver too): a zero-radius tip P0 (r ~ 0.7 u), P0 == P2, the curve in
    # the plane x = 52.06, 178 from the origin, the ray along x (normal to that plane, so parallel
    # to every disc) 1.7e-14 from P0. It meets a disc only in its plane, at W's root u = 5.6e-15,
    # where it passes 0.2 % of r outside it: the disc solid is missed (the round one has a touch at
    # u = 5.9e-15). The frame's W was noise over [0, 1.4e-14], and the balls' chords over that
    # cluster held the touch: invented. Now the world confines W's roots there and decides by the
    # root's ball (untilted_part_chord).
    "untilted_tip_ray_normal_to_the_plane_outside_the_disc_at_ws_root": (
        [[52.058222117702634, 14.637787957644854, 177.9120280418168, 0.0],
         [52.058222117702634, 15.637787957644854, 178.1424967918168, 0.23599549457641897],
         [52.058222117702634, 14.637787957644854, 177.9120280418168, 0.22684143764408907],
         [52.058222117702634, 15.637787957644854, 177.9120280418168, 0.23261904874741635]],
        [50.05822211770264, 14.637787957644871, 177.9120280418168, 0.0, 1.0, 0.0, 0.0, INF]),
    # found by the twenty-seventh session's third general run (strategy tapered, on d39d7ea;
    # failing on the twenty-sixth session's final solver too; KNOWN_FAILURES until the
    # twenty-eighth session): a zero-radius tip P0 == P2, r = 0.25 u^3, the ray in the curve's
    # plane 1e-4 off the tip, crossing the centre curve at u* = 3.3e-5 where r = 9e-15: the exact
    # solid's first interval is that disc's chord, 1.8e-14 long at t = 3.0 + 2.8e-14. Tilted 1e-9
    # rad from the discs' planes, the ray meets disc u only for |u - u*| < 3e-24, below u's
    # spacing there: no double u witnessed it, and it was missed. Now the curve's crossing of the
    # line, coplanar exactly, is the witness (curve_through_line).
    "tapered_tip_disc_of_9e_15_crossed_in_its_plane": (
        [[0.0, 0.0, 0.0, 0.0],
         [0.0, 1.0, 0.0, 0.0],
         [0.0, 0.0, 0.0, 0.0],
         [0.0, 0.0, 1.0, 0.25]],
        [0.0, 0.0001, -3.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the twenty-seventh session's 42nd near_fanned run (on d39d7ea; failing on the
    # twenty-sixth session's final solver too; KNOWN_FAILURES until the twenty-eighth session):
    # end 0 tangent 7.5e-6 along x, the ray along y 9e-10 rad off end disc 0's plane (nearly
    # normal to the segment's plane y = 0: an in-plane range), through P0 to 2.6e-10. The exact
    # solid is the half chord from P0 (2.857372) to the rim of disc 1.7e-6 (2.907372); the library
    # reported end ball 0's whole chord from 2.807372, 0.05 early: the in-plane range's W cluster at
    # the end (4e-7 of u) took the balls' chords where its end sweep was cut short by the radii's
    # drift (r' = 0.21) at 2.4e-7. Now the sweep goes on past the cut in stretch sweeps until the
    # crossing leaves the chord (add_in_plane_end_chain).
    "near_fanned_end_0_whole_chord_for_the_half_next_to_p0": (
        [[0.3595189543117032, 0.0, 0.40534282561223045, 0.05],
         [0.3595264714457325, 0.0, 0.405342825687963, 0.12062519089442963],
         [0.9925895196380021, 0.0, 1e-05, 0.25892357234650504],
         [0.9925895196380021, 0.0, 1e-05, 0.43503054246014083]],
        [0.35951895174307574, -2.8573718609251175, 0.4053428256122046, 0.0, 8.989475581817596e-10, 1.0, 9.056589258665618e-15, INF]),
    # found by the twenty-eighth session's second near_fanned run (on 0a7ce49; failing on the
    # twenty-seventh session's final solver too): end 0 tangent 1.2e-9 along x against |P2 - P1| =
    # 0.032 (fanned by the span |P3 - P0| = 1.56, but with no sliver: |T| / |a| = 3.8e-8 is over
    # kFannedEndTangent), the ray along -y exactly parallel to end disc 0's plane, 0.12 off it. The
    # wedge for a ray parallel to the end disc took the chord from s_a, the crossing of the plane
    # through P0 normal to a, for the fan's part: an entry at 2.0000100, where the discs turn
    # through the ray's point only at u = 3.6e-5 (2.0003585, 8 tol later). Now that wedge needs the
    # sliver, as the two-piece wedge does.
    "fanned_end_0_parallel_wedge_without_a_sliver": (
        [[0.0, 0.011490801092769898, 0.0, 0.15],
         [-1.2096310031503294e-09, 0.011490801092769898, 0.0, 0.43263907790607053],
         [0.0, 0.0, 0.03, 0.3238330362798945],
         [-0.9348558713067345, 0.9467404168412386, -0.829571255167179, 0.05591563293518205]],
        [0.1189252279019214, 2.0115008010927697, 0.0, 0.0, 0.0, -1.0, 0.0, INF]),
    # made by the twenty-eighth session from fanned_end_0_parallel_wedge_without_a_sliver, the ray
    # tilted 1e-3 rad off end disc 0's plane (so e.T and e.a have one sign); failing on the
    # starting code too (as did 7 more of 32 such tilts and offsets): the one-signed wedge took
    # [s_T, s_a] for a fan with no sliver, an entry at 2.0000100 where the discs reach the ray's
    # point at 2.0003527. That wedge needs the sliver too now.
    "fanned_end_0_one_signed_wedge_without_a_sliver": (
        [[0.0, 0.011490801092769898, 0.0, 0.15],
         [-1.2096310031503294e-09, 0.011490801092769898, 0.0, 0.43263907790607053],
         [0.0, 0.0, 0.03, 0.3238330362798945],
         [-0.9348558713067345, 0.9467404168412386, -0.829571255167179, 0.05591563293518205]],
        [0.1189252279019214, 2.0115008010927697, 0.0, 0.0, -1e-3, -1.0, 0.0, INF]),
    # found by the twenty-eighth session's twentieth near_fanned run (on 4f30680; failing on the
    # twenty-seventh session's final solver too; KNOWN_FAILURES for an hour): P0 == P2, end 0
    # tangent 2.2e-7, the ray along -z 1.7e-10 rad off end disc 0's plane, 5.7e-10 from P0. The
    # exact solid is one interval [3.069147, 3.772901]: the piece of u in [1.86e-9, 1] reaches up
    # to its fold at u = 1.04e-3 (3.43956813154), past the start of the piece next to the end (end
    # disc 0's crossing, 3.43956813031). S's roots there were one noise cluster [4.0e-4, 5.5e-3],
    # whose ends and middle stood for the fold: the part's greatest crossing fell 1.6e-9 short, a
    # gap of 3.4e-10 reported. Now the world's extreme crossings over such a cluster are fold
    # candidates too (kFoldClusterExtentTolerance).
    "near_fanned_fold_of_the_long_piece_short_of_the_end_piece": (
        [[0.0, -0.16919228824474764, -0.6852015722794045, 0.3333333333333333],
         [-2.1807404039757224e-07, -0.16919228597052383, -0.6852015722794045, 0.3333333333333333],
         [0.0, -0.16919228824474764, -0.6852015722794045, 0.3333333333333333],
         [0.0, 0.0, -0.5753366198028446, 0.3333333333333333]],
        [0.0, -0.169192288818009, 2.7543665609351944, 0.0, 0.0, 1.6666666666666666e-10, -1.0, INF]),
    # found by the twenty-ninth session's scale test (test_scaling_by_a_power_of_two_scales_every_
    # answer; failing since the second session): a u_shaped case scaled by 2^-51, r ~ 1e-16. The
    # round solid's E = 4 z'^2 D - D'^2 took D's noise floor (length^2) into its own (length^4):
    # at this scale the floor was above E's coefficients, E's roots one cluster over the piece,
    # sampled at three points, and the first entry came 2.2e-18 (0.03 r) late: 1.4305e-16 for
    # 1.4088e-16. Every scale below about 2^-42 failed so. E's floor is its own rounding now.
    "round_extremum_floor_of_a_tiny_segment": (
        [[-4.667502965591921e-16, 4.212465494366715e-16, 0.0, 5.2637997971157154e-17],
         [-4.667502965591921e-16, -5.557497122334662e-16, 0.0, 1.0335161494997616e-16],
         [4.214281231409331e-16, -5.557497122334662e-16, 0.0, 7.189538140013932e-17],
         [4.214281231409331e-16, 4.212465494366715e-16, 0.0, 6.661338147750939e-17]],
        [-8.862715799616437e-16, 0.0, -5.823641817692264e-17, 0.0, 2.9935443002267386, 0.0, 0.19670414987998647, INF]),
    # found by the twenty-ninth session's second near_fanned run (on 9831b87; failing on the
    # session's starting code too): end 1 fanned to 3.2e-9 (P3 - P2 along z), the ray along +y
    # 2e-13 rad off end disc 1's plane, crossing it 4e-4 before its centre. The exact solid has a
    # gap [3.6500765, 3.6503061] (6.6 tol) between end disc 1's crossing and the fold of the
    # discs before the root of z' (4.3e-11 of u before the end); the library reported one
    # interval [3.3050, 3.9956]. A range 5e-4 wide put the frame's root of z' 3.4e-9 of u before
    # the world's, where the world's W could not be placed in one step: the chord rule took both
    # sides as sweeping the chord and added it. It now brackets the world's root (halving on the
    # world's z' sign), places W there and measures the sides from it.
    "near_fanned_end_1_gap_next_to_the_end_discs_centre": (
        [[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
         [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645237063809186, 0.3453274119382427]],
        [0.0, -3.6503057710794313, 0.6645237063801818, 0.0, 0.0, 1.0, 2.0187385456071554e-13, INF]),
    # found by the twenty-ninth session's third near_fanned run (on 9831b87; failing on the
    # session's starting code too), fixed by the same change: P0 == P2, end 0 fanned to 1.65e-12,
    # the ray in the plane y = P0.y at 45 degrees: the library's entry was 0.31 early (3.1728 for
    # 3.4832), disc u0's chord next to the fan, where the frame's root of z' lay off the world's.
    "near_fanned_end_0_chord_of_a_root_off_the_worlds": (
        [[0.0, -0.9999999999999999, 0.0, 0.31038150720134267],
         [-1.6540428879409118e-12, -0.9999999999999999, -1.6540428879409118e-12, 0.31038150720134267],
         [0.0, -0.9999999999999999, 0.0, 0.31038150720134267],
         [0.5278195894658748, 0.0, 0.0, 0.31038150720134267]],
        [-2.4630041474707927, -0.9999999999999999, 2.463004147470792, 0.0, 0.7071067811865477, 0.0, -0.7071067811865475, INF]),
    # found by the twenty-ninth session's fan_axis variations (seeds 12 and 13, cases 20 and 2;
    # failing on the session's starting code too): end 1 fanned to 5.3e-10 (4.8e-9 the other way),
    # the ray along the fan's axis through x = P3.x, 1.2e-15 (1.0e-15) rad off end disc 1's plane.
    # The world's z' is negative all the way to the end (-1.9e-24 there), but the frame's z' had a
    # root 3.4e-9 of u before it, whose one-sided chord [3.3047, 3.9953] stood for the solid
    # [3.6239, 3.9876] ([3.5804, 3.9876]). z' placed of one sign over the root's window by the
    # world's coefficients (halving the window where the whole does not place it: the second
    # case's quadratic straddles 0 in its Bernstein hull over the whole) leaves no root there.
    "fan_axis_frame_root_of_z_where_the_worlds_has_none": (
        [[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
         [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645237037101791, 0.3453274119382427]],
        [0.0, -3.65, 0.6645237037101835, 0.0, 0.0, 1.0, -1.2254600092008133e-15, INF]),
    "fan_axis_frame_root_of_z_where_the_worlds_has_none_halved": (
        [[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
         [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645236984138948, 0.3453274119382427]],
        [0.0, -3.65, 0.6645236984138911, 0.0, 0.0, 1.0, 1.0232665301963798e-15, INF]),
    # found by the twenty-ninth session's fan_axis variations (seed 10, case 57; failing on the
    # session's starting code too): end 1 of tangent 2e-8, the ray 1.4e-4 off the fan's axis and
    # 1.2e-15 rad off end disc 1's plane. A cluster of N at the end that no piece covers took its
    # witness point from the frame's W / z' (z' ~ 1e-15 of |d| |p'|, which world_slope does not
    # resolve), 5e-3 before the solid: a touch at 3.60124 invented before the entry 3.60642. The
    # witness takes the world's offset wherever double-double places z''s sign now.
    "fan_axis_cluster_witness_where_z_is_placed_not_resolved": (
        [[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
         [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645236827891994, 0.3453274119382427]],
        [-0.00013567145987961255, -3.65, 0.6645236827891949, 0.0, 0.0, 1.0, 1.2313856187090726e-15, INF]),
    # found by the twenty-ninth session's fan_axis variations (seed 7, case 49; failing on the
    # session's starting code too; KNOWN_FAILURES for an hour): end 1 fanned to 2e-10 (P3 - P2
    # along -z; the fan's discs turn about the y axis through P3 by 147 degrees, through the plane
    # x = P3.x about u = 1 - 8.7e-11), the ray along +y in that plane (x exactly P3's), 1e-11 rad
    # off end disc 1's plane. The exact entry is a fold of the discs at 1 - 1.74e-10, 3.6278113; the
    # library's first entry was a fold at 1 - 1.0e-9, 3.6439274 (0.016 late, 470 tol). The ray lies within ~2e-20 of that fan
    # disc's plane (the disc's centre moves off P3 by ~3 (1 - u)^2 |a|), so the fan's wedge (discs
    # about P3 itself) holds the whole chord [3.305, 3.996] and the true extent is decided by those
    # 1e-20 offsets, below the frame's rounding. A piece reaching a fanned end now takes the
    # world's extreme crossings over its part of the sliver as candidates (sweep_extent), whose
    # halving goes on where Q's sign is not placed on a piece (Q ~ -2e-21 at the end) instead of
    # giving up there.
    "fan_axis_in_plane_of_a_fan_disc_entry_late": (
        [[-0.14813300505624488, -0.5542168550585856, -0.9127678975553941, 0.17970010457283347],
         [1.1074022909854337, -0.9113334978457667, -1.3748293853426325, 0.058891504540964104],
         [0.3739021567442434, -0.9113334978457667, -0.2482441943728695, 0.11639759986744706],
         [0.3739021567442434, -0.9113334978457667, -0.24824419456910152, 0.3453274119382427]],
        [0.3739021567442434, -4.561333497845767, -0.24824419460800473, 0.0, 0.0, 1.0, 1.0385897740137593e-11, INF]),
    # the same cause and fix, found by the fan_axis variations (seed 14, case 71; failing on the
    # session's starting code too): end 1 of tangent 1e-10, the ray in the plane x = P3.x,
    # 6.7e-13 rad off end disc 1's plane. The exact entry is a fold at 1 - 9.3e-11, 3.6480323; the
    # library's was 3.6485059 (13 tol late).
    "fan_axis_in_plane_of_a_fan_disc_entry_late_2": (
        [[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
         [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645237030779848, 0.3453274119382427]],
        [0.0, -3.65, 0.6645237030754854, 0.0, 0.0, 1.0, 6.692833354492923e-13, INF]),
    # found by the twenty-ninth session's second-to-last near_fanned run (KNOWN until the thirtieth
    # session): P0 == P2, end 0 fanned to 9.3e-12, the ray along z through P0 itself, normal to the
    # segment's plane (z = 0). The exact disc solid is end ball 0's chord [1.95, 2.05] (r0 = 0.05);
    # the library reported [1.9495774, 2.0504226], 4.2e-4 (15 tol) wider at both ends: the world's
    # W is 0 at the end, so untilted_part_chord declined and the balls' chords over the part (to u =
    # 1.2e-3) stood. W's roots are now confined next to the end and walked back towards it; the
    # balls' chords stand only for the last 2.8e-7 of u (the exit 1.0e-7 past 2.05, 0.004 tol).
    "near_fanned_end_0_ray_through_p0_normal_to_the_plane_too_wide": (
        [[0.5198334646136353, 0.0, 0.0, 0.05],
         [0.519833464681461, -9.25795763955628e-12, 0.0, 0.17273930039269358],
         [0.5198334646136353, 0.0, 0.0, 0.27409432058713495],
         [-0.4686290102462779, -0.601812742542203, 0.0, 0.09596141803667463]],
        [0.5198334646136353, 0.0, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the thirtieth session's variation family through_fanned_end (seed 7, case 31;
    # failing on the session's starting code too): P0 == P2, end 0 fanned to 3.6e-8, the ray from
    # P0 itself along z, normal to the segment's plane. The world's W is 0 at the end and has two
    # more roots, at u = 2.7e-4 and 4.4e-4, whose discs are wider than the end's: the exact exit is
    # 0.10659223 (6 tol past end disc 0's rim). The walk back towards the end halves the piece that
    # holds both (same sign at its ends) and takes each root's chord.
    "through_fanned_end_0_two_roots_of_w_next_to_the_end": (
        [[-0.4648363705589389, 0.8784396628659144, 0.0, 0.10646326975468354],
         [-0.4648363512315376, 0.87843963238086, 0.0, 0.21073800709572543],
         [-0.4648363705589389, 0.8784396628659144, 0.0, 0.03643508328850937],
         [-0.5893729173655764, 1.4216398100473522, 0.0, 0.05641282312434854]],
        [-0.4648363705589389, 0.8784396628659144, 0.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 7, case 64; failing on the starting code too): P0 == P2, end 0 fanned to
    # 5.5e-7, the ray 1.4e-15 off P0 along z, from the plane. W has one sign at both ends of the part
    # next to the end (its root next to P0 lies before u = 0) and a pair of roots inside, whose disc
    # about u = 7.5e-4 is the solid's: exit 0.18736513, 6 tol inside end ball 0's chord, which stood
    # for the part. Such a part is halved for roots in pairs now.
    "through_fanned_end_0_pair_of_roots_of_w_one_sign_at_the_ends": (
        [[0.8045816636510172, -0.2816761457931656, 0.0, 0.18749589609335734],
         [0.804581294999449, -0.2816757324864315, 0.0, 0.129492037829835],
         [0.8045816636510172, -0.2816761457931656, 0.0, 0.2225554585618066],
         [1.5753506407759676, -0.915527636987865, 0.0, 0.0635857782511229]],
        [0.8045816636510186, -0.28167614579316563, 0.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the thirtieth session's variation family through_fanned_end (seed 7, case 5; failing
    # on the session's starting code too; KNOWN for an hour): a planar segment (z = 0) whose end 1
    # is fanned (P2 3.1e-9 from P3), the ray exactly along z from 9e-16 off P3, 0.01 below the
    # plane. Every disc contains the ray's direction and none its line (the world's W, -7.7e-24 at
    # the end, has no root next to it): the exact disc solid is empty. The library reported an exit
    # at 0.2674, end ball 1's chord's: W's Bernstein coefficients could not clear the pieces next to
    # the end (their rounding is the unrestricted control points'), and the balls' chords stood.
    # W's power basis about the end (world_w_clear_next_to_end), halved towards it, clears them.
    "through_fanned_end_1_ray_next_to_p3_invented_exit": (
        [[1.017984415197573, 0.37634812981286103, 0.0, 0.19393137873359853],
         [0.3648227892182645, -0.1612001138116132, 0.0, 0.16986298760112958],
         [0.31552146029937034, -0.14355950417870866, 0.0, 0.03035988488602652],
         [0.31552146007702886, -0.14355950722103739, 0.0, 0.2573597624491166]],
        [0.31552146007702914, -0.14355950722103825, -0.01, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the thirtieth session's variation family through_fanned_end (seed 7, case 20; failing
    # on the thirty-first session's starting code too): P0 == P2, end 0 fanned to 8.5e-8, the ray
    # along z from the plane 2.0e-12 off P0. The world's W has three roots in the part next to the
    # end (u = 7.4e-6, 2.8e-4, 4.7e-4) and opposite signs at its ends: the one root a halving placed
    # could not be confined, and the balls' chords over the part (to u = 1.1e-3) stood, the exit
    # 10 tol late. Such a part is halved now, each half's roots found on their own.
    "through_fanned_end_0_three_roots_of_w_in_a_part": (
        [[-0.6897394561243104, 0.028932675390492824, 0.0, 0.13206955804005072],
         [-0.6897394138176872, 0.02893260219270608, 0.0, 0.2677220054951145],
         [-0.6897394561243104, 0.028932675390492824, 0.0, 0.08139778608798355],
         [-1.0668139065254072, 1.0581119080883414, 0.0, 0.07802067230491339]],
        [-0.6897394561238466, 0.028932675388593763, 0.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 7, case 57; failing on the starting code too): end 1 fanned (P1 and P3
    # 8.9e-13 apart, P2 1.4e-10 off), the ray along z 2.1e-17 off P3, from 0.01 below the plane. W's roots
    # lie at u = 1 - 2.4e-5, 1 - 1.4e-5 and 1 - 1.8e-8: the walk towards the end halves the end piece
    # a dozen times, and each inner half it leaves gets a budget of halvings of its own
    # (UntiltedDepth), not what is left of the walk's.
    "through_fanned_end_1_three_roots_of_w_walked_to_the_end": (
        [[0.184187703001313, -0.19747125076363203, 0.0, 0.07677445652701942],
         [0.02398120397252316, 0.520371793724187, 0.0, 0.06534541311558988],
         [0.023981203920253696, 0.5203717938554304, 0.0, 0.2681966087610402],
         [0.02398120397327186, 0.5203717937246761, 0.0, 0.11594392140975014]],
        [0.023981203973271838, 0.5203717937246761, -0.01, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 7, case 95; failing on the starting code too): P0 == P2, end 0 fanned to
    # 1.3e-11, the ray along z 1.8e-15 off P0, from 2 before the plane. W's roots at u = 3.3e-6 and
    # 1.3e-5 hold the solid's discs: entry 1.94135139, 6 tol after end ball 0's chord's.
    "through_fanned_end_0_ray_from_before_the_plane_two_roots_of_w": (
        [[0.8475696905432577, -0.8676749538290927, 0.0, 0.05864727001584837],
         [0.8475696905468394, -0.8676749538411868, 0.0, 0.09238108306914568],
         [0.8475696905432577, -0.8676749538290927, 0.0, 0.21311961258935846],
         [1.4462388149254872, -0.327431534085563, 0.0, 0.05586688403476126]],
        [0.8475696905432587, -0.8676749538290912, -2.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 8, case 47; failing on the starting code too): end 1 fanned (P1 == P3,
    # P2 2.6e-13 off), the ray along z 1.8e-15 off P3, from the plane. W's one root
    # next to the end, at u = 1 - 5.5e-7, is walked to, but the inner halves the walk leaves there
    # (W ~1e-27) are cleared only by W's power basis about the end (WAboutEnd, over [e0, e1] now).
    "through_fanned_end_1_root_of_w_next_to_the_end_inner_halves_cleared": (
        [[-0.8983952409363366, 0.7852186508447525, 0.0, 0.1609898719549218],
         [0.1006064250211911, 0.18155119042093215, 0.0, 0.21466785416851797],
         [0.10060642502142442, 0.18155119042103904, 0.0, 0.221953777163623],
         [0.1006064250211911, 0.18155119042093215, 0.0, 0.13252490247604387]],
        [0.1006064250211929, 0.1815511904209326, 0.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # found by the thirtieth session's variation family through_fanned_end (seed 7, case 12;
    # KNOWN until the thirty-first session): P3 within 4e-16 of P1 and P2 3.2e-9 off (the segment
    # stalls at P1 and turns there), the ray 1.6e-18 rad off the plane's normal and 1.2e-12 from
    # P3: the exact disc solid is a short interval about t = 0.0630 (the chord of the disc at W's
    # root next to the end, which the ray crosses at a grazing angle); the library reported a miss.
    # The ray is nearly untilted (world_nearly_untilted): its discs' planes cross it far from them
    # but next to W's roots, whose chords are the solid's (untilted_margin).
    "through_fanned_end_1_stalled_tilted_ray_missed": (
        [[-0.7790524505507518, -1.6543087805387757, 0.0, 0.03619534454256121],
         [-0.08697990007628269, 0.3144878265392668, 0.0, 0.08600960493841812],
         [-0.08697989685350353, 0.31448782618381277, 0.0, 0.06411705082334497],
         [-0.08697990007626122, 0.31448782654146723, 0.0, 0.053031125734572346]],
        [-0.0869799000762141, 0.31448782654029467, -0.01, 0.0, 1.576266233984648e-18, 4.799924156205696e-19, 1.0, INF]),
    # made from the thirtieth session's variation family through_fanned_end (seed 7, case 21, with
    # the ray's 4.6e-18 rad of tilt taken out; failing on the thirty-first session's starting code
    # too): P1 == P3, P2 1.4e-6 off, the ray through P3 normal to the plane, from it. W vanishes at
    # end 1 and has roots at u = 1 - 1.5e-3 and 1 - 9.7e-4 besides, so no c confines the end's
    # roots; the balls' chords over the part had the exit 2.4 tol late. The part is halved now.
    "through_fanned_end_1_ray_through_p3_roots_of_w_farther_in": (
        [[0.2672411396388668, -1.1330090828338142, 0.0, 0.1096258882748435],
         [0.10339994730576607, 0.5383434037362658, 0.0, 0.03646524614517302],
         [0.1033993716473561, 0.5383447001947481, 0.0, 0.16142474537627252],
         [0.10339994730576607, 0.5383434037362658, 0.0, 0.10009678408946364]],
        [0.10339994730576607, 0.5383434037362658, 0.0, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 7, case 37; failing on the starting code too): end 0 fanned to 2.7e-11
    # (P2 2e-12 off P0), the ray 2.7e-17 rad off normal to the plane, 8e-13 off P0, from 0.01 below
    # it. The ray crosses each disc's plane far from the disc but next to W's root at u = 6.7e-5,
    # where it passes through that disc's chord: exit 0.14767360, which the library missed (no
    # stretch sweep, and the part dropped). Nearly untilted rays take the untilted rule now, W
    # cleared by the margin the tilt allows (world_nearly_untilted, untilted_margin).
    "through_fanned_end_0_nearly_untilted_ray_missed": (
        [[-0.2927762563899008, 0.964186236536396, 0.0, 0.13768190076657633],
         [-0.29277625638956156, 0.9641862365093349, 0.0, 0.0966030465675536],
         [-0.29277625638982113, 0.9641862365343938, 0.0, 0.0439055096013708],
         [0.04969923695165146, -0.5461704167494819, 0.0, 0.04132756027168357]],
        [-0.2927762563904406, 0.9641862365357835, -0.01, 0.0, 1.8455337106233177e-17, 1.9804950628846047e-17, 1.0, INF]),
    # the same family (seed 7, case 25; failing on the starting code too): P1 == P3, P2 8e-12 off, the
    # ray 3.9e-18 rad off normal to the plane, from it 9.6e-13 off P3: W's root at u = 1 - 8.2e-5
    # holds the solid (exit 0.03421595), missed before.
    "through_fanned_end_1_nearly_untilted_ray_from_the_plane_missed": (
        [[-1.1305799147399844, 0.2504055751411895, 0.0, 0.08362089816657024],
         [-0.0526559738632324, 0.53582140235703, 0.0, 0.1970385443439358],
         [-0.05265597385966171, 0.5358214023497928, 0.0, 0.16216136626217154],
         [-0.0526559738632324, 0.53582140235703, 0.0, 0.034184512432350773]],
        [-0.05265597386363406, 0.5358214023561598, 0.0, 0.0, -3.936567119009843e-18, -3.0903252586298e-19, 1.0, INF]),
    # the same family (seed 7, case 32; passing on the starting code, failing on the first version of
    # the nearly untilted rule): the ray from P3 itself in the plane, 6.9e-18 rad off its normal.
    # End disc 1's plane holds one point of the ray, the discs next to the end sweep one side of
    # its ball's chord, and the exact solid ends at the origin: the balls' chords next to the end,
    # which an untilted ray takes there, gave an exit at r3. Such a part is left to the general rules.
    "through_fanned_end_1_nearly_untilted_ray_from_p3_one_side": (
        [[0.5265473747253698, 0.3723855290919714, 0.0, 0.05699078227551122],
         [0.6280468096680207, -0.43272382457794806, 0.0, 0.16140926811456285],
         [0.7247125314087446, -0.41412019499542696, 0.0, 0.048068426194167964],
         [0.7247125314108958, -0.41412019500424857, 0.0, 0.155139236861973]],
        [0.7247125314108958, -0.41412019500424857, 0.0, 0.0, 4.931774968607472e-18, -4.754457164460954e-18, 1.0, INF]),
    # found by the thirtieth session's variation family through_fanned_end (seed 7, case 46; failing
    # on the thirty-first session's starting code too): P1 == P3, P2 9.4e-11 off, the ray from P3
    # itself in the plane, 2.2e-12 rad off its normal. The discs next to end 1 sweep one side of
    # the end ball's chord (the exact solid ends at the origin); the end chain's first stretch,
    # cut where the drift from its near ball reached the allowance, failed the stretch sweep's own
    # test (the drift read from its far ball), the chain stopped at 0.009 of the chord, and the
    # balls' chords gave an exit at r3. The chain measures the drift as the sweep does now.
    "through_fanned_end_1_end_chain_stopped_by_the_drifts_direction": (
        [[1.7874472526842486, -0.24391416123065815, 0.0, 0.05721436212539355],
         [0.7321526552181339, -0.19493816607492387, 0.0, 0.062212862525286856],
         [0.7321526553111054, -0.19493816605972614, 0.0, 0.23646640324017104],
         [0.7321526552181339, -0.19493816607492387, 0.0, 0.2218063037423192]],
        [0.7321526552181339, -0.19493816607492387, 0.0, 0.0, -5.216751757019829e-13, -2.1338839008450733e-12, 1.0, INF]),
    # the same family (seed 7, case 60; failing on the starting code too): end 0 fanned to 4.2e-11,
    # P2 8.7e-13 off P0, the ray 8.4e-13 rad off normal to the plane through P0, from 2 before it.
    # The radius falls at r' = -0.37 from 0.28, so the end chain's stretches are 7.6e-7 of u each,
    # and the crossing reaches the rim 6e-5 from the end: 80 of them, past kSweepChainSteps' 64 then,
    # and the end ball's whole chord gave an entry at 1.7215 for the discs' 2.0001.
    "through_fanned_end_0_end_chain_past_64_stretches": (
        [[0.8003380279188383, 0.7872628530001817, 0.0, 0.2785102742550411],
         [0.8003380278770809, 0.7872628529970258, 0.0, 0.155994724295007],
         [0.8003380279186909, 0.7872628529993266, 0.0, 0.21883494973835985],
         [0.2526021531052989, 1.014237616341635, 0.0, 0.2083643221947193]],
        [0.8003380279191866, 0.7872628529985316, -2.0, 0.0, -1.7413191507326233e-13, 8.250507793943487e-13, 1.0, INF]),
    # the same family (seed 7, case 9; failing on the starting code too): end 0 fanned to 9.4e-14, P2
    # == P0, the ray from P0 itself in the plane, 9.5e-13 rad off its normal: the exact solid ends
    # at the origin. The end chain ran the whole range (3e-5 of u) inside the chord, which it took
    # for a failure, and the balls' chords over W's cluster there gave an exit at r0.
    "through_fanned_end_0_end_chain_runs_the_range": (
        [[0.826709723062091, 0.6040731559945676, 0.0, 0.05317298337295013],
         [0.8267097230620838, 0.604073155994474, 0.0, 0.04619815047311462],
         [0.826709723062091, 0.6040731559945676, 0.0, 0.11070750751424764],
         [0.675266074890799, 0.6262947131890471, 0.0, 0.03281762104321564]],
        [0.826709723062091, 0.6040731559945676, 0.0, 0.0, 5.41883841603518e-13, 7.814430538854051e-13, 1.0, INF]),
    # the same family (seed 9, case 84; failing on the starting code too): end 0 fanned to 1.1e-13,
    # P2 1.8e-12 off P0, the ray along z 1e-17 off P0, from 0.01 below the plane. W's one root next
    # to the end, at u = 1.6e-6, is where its quintic term (5.2 v^5) overtakes the quadratic's
    # (-2.2e-17 v^2): W's power basis about the end could not clear the pieces beyond it while it
    # dropped the terms of W's own sign, and the balls' chords over the part gave the exit 14 tol
    # late. Those terms count now, at their least over the piece.
    "through_fanned_end_0_root_of_w_where_the_quintic_outweighs": (
        [[-0.8020859467066839, 0.025960329599808096, 0.0, 0.10412731751524641],
         [-0.8020859467067407, 0.02596032959989832, 0.0, 0.20853399973531378],
         [-0.8020859467061395, 0.025960329601554314, 0.0, 0.2505099589604425],
         [-1.9190905492889367, 0.7322507122243186, 0.0, 0.03975064713679987]],
        [-0.8020859467066839, 0.025960329599808107, -0.01, 0.0, 0.0, 0.0, 1.0, INF]),
    # the same family (seed 8, case 33; failing on the starting code too): end 0 fanned to 2e-13, P2
    # 1.8e-12 off P0, the ray through P0 1e-17 rad off normal to the plane, from 2 before it: the
    # chord of the disc at W's root u = 2.9e-6 (entry 1.79496830), missed before.
    "through_fanned_end_0_nearly_untilted_ray_through_p0_missed": (
        [[0.2726222501131432, 0.4551966681099826, 0.0, 0.20503304453499632],
         [0.27262225011298047, 0.4551966681101032, 0.0, 0.04630395900649372],
         [0.2726222501130252, 0.45519666811174553, 0.0, 0.03552441549521462],
         [-0.16685225484970206, -0.06903771740750542, 0.0, 0.055997967167932795]],
        [0.2726222501131432, 0.4551966681099826, -2.0, 0.0, -1.0049659359876279e-17, -2.0926385426595386e-18, 1.0, INF]),
    # the same family (seed 7, case 47; failing on the starting code too): end 0 fanned to 8.5e-13,
    # P2 == P0, the ray 1.5e-12 rad off normal to the plane 3e-12 off P0, from 2 before it. The frame
    # sees the ranges next to the end as in-plane (z' in its noise), but the world tilts their discs
    # from the ray: t = W / z' is finite over the fan, the crossings sweep the chord between W's
    # clusters as well, and the balls' chords over the clusters gave an entry at 1.8739 for the
    # discs' 1.99996. Such a range is swept stretch by stretch now (add_stretch_chain).
    "through_fanned_end_0_in_plane_ranges_swept_stretch_by_stretch": (
        [[0.02251089674226825, 0.008209005982792839, 0.0, 0.12614610629470197],
         [0.022510896743044958, 0.008209005982450236, 0.0, 0.16104653404871383],
         [0.02251089674226825, 0.008209005982792839, 0.0, 0.11302633284671991],
         [-0.16603897275371773, 1.1973061945343244, 0.0, 0.048660681961625644]],
        [0.02251089674040616, 0.008209005980408688, -2.0, 0.0, 9.310524308870369e-13, 1.192074192621773e-12, 1.0, INF]),
    # the same family (seed 9, case 20; failing on the starting code too): P1 == P3, P2 5.8e-13 off,
    # the ray 1.9e-12 rad off normal to the plane 1.1e-12 off P3, from the plane: the solid is
    # [0.06604589, 0.08305939] (the origin outside it); the library had an exit alone at 0.0831.
    "through_fanned_end_1_in_plane_range_entry_missed": (
        [[-0.5236093094901649, 0.93136401453503, 0.0, 0.12458885012372765],
         [0.4384442416409069, 0.28073645645899337, 0.0, 0.1469203868453731],
         [0.4384442416410471, 0.2807364564595584, 0.0, 0.10055748779650768],
         [0.4384442416409069, 0.28073645645899337, 0.0, 0.08305772479326569]],
        [0.4384442416404199, 0.2807364564580598, 0.0, 0.0, -1.6466565757931356e-12, 9.447460750281186e-13, 1.0, INF]),
    # the same family (seed 7, case 63; failing on the starting code too): P1 == P3, P2 6.4e-9 off,
    # the ray through P3 2.3e-17 rad off normal to the plane, from 0.01 below it. The end chain's
    # sweeps leave end ball 1's chord next to the end, but W's roots at u = 1 - 1.1e-4 and 1 -
    # 7.2e-5 farther in the part carry the ray back through their discs (exit 0.08766610), which
    # the chain's end had dropped; the part beyond the chain is solved on its own now.
    "through_fanned_end_1_end_chain_then_roots_of_w_farther_in": (
        [[0.2789929073669887, 0.9824415733228036, 0.0, 0.05731963466141175],
         [-0.6477161840928511, -0.08009266601258203, 0.0, 0.09343882087646552],
         [-0.6477161864283266, -0.08009267201473545, 0.0, 0.06962648505073804],
         [-0.6477161840928511, -0.08009266601258203, 0.0, 0.07766784300465752]],
        [-0.6477161840928511, -0.08009266601258203, -0.01, 0.0, -1.1348326696708736e-17, 2.0280348109104997e-17, 1.0, INF]),
}


# Failures still open, found by exploring the strategies (with CI set the examples are fixed and do
# not reach them). xfail without strict: an XPASS means it is fixed, and the case moves to
# REGRESSIONS.
KNOWN_FAILURES = {
    # found by the thirty-first session's general run (grazing, 1000 examples; failing on the
    # session's starting code too): P1 == P2, every radius 0.277, the ray exactly in the plane of
    # disc u = 1/2 (d.p'(1/2) and (o - p(1/2)).p'(1/2) both round to 0; the world's double-double
    # places W at that root of z' clear of 0 by a hair) and grazing its rim. The exact disc solid
    # enters at 3.50899 (disc 1/2's neighbours sweep the chord there); the library enters at 3.51594,
    # 250 tol late. The root of z' lies on the seam of two candidate ranges, [0.30, 1/2] and [1/2, 1]:
    # the first drops it (the world's z' of one sign over its window, which ends at the seam), the
    # second has discs on one side of it only, so neither the chord nor the two-sided sweep is
    # taken. A solve of a stretch about the seam, both sides at once, is the likely fix.
    "grazing_ray_in_the_plane_of_disc_one_half_at_the_range_seam_late": (
        [[-0.16436179965786013, 1.0, 0.5539759755082669, 0.27705089897060164],
         [-0.3965328108703646, -0.8659698040905885, 0.27705089897060164, 0.27705089897060164],
         [-0.3965328108703646, -0.8659698040905885, 0.27705089897060164, 0.27705089897060164],
         [0.14996371634012706, -0.007797228345955309, -0.23251519240818141, 0.27705089897060164]],
        [-3.2376405277722524, -2.216084955085042, 1.2399566937023452, 0.0, 0.7900819650893902, 0.5108468200120818,
         -0.33883036304916864, INF]),
    # found by the thirtieth session's degenerate run (1000 examples; failing on the session's
    # starting code too, not analysed further): a zero-radius tip at P0 (r1 = r2 = r3 = 0.163), the
    # ray (|d| = 1000) through P0 to the rounding. The exact disc solid is the single point t =
    # 0.0021025806 (the discs next to the tip, of radius ~1e-17, meet the line); the library
    # reports a miss (disc, both caps; the round solid passes).
    "degenerate_ray_through_a_zero_radius_tip_missed": (
        [[-0.5263150538023277, 0.4917530145197324, -0.1429888081002575, 0.0],
         [-0.5961720863493335, 0.4917530145197324, 0.1, 0.16349328939890567],
         [0.28061921887447716, 0.7523819206218638, 0.0, 0.16349328939890567],
         [0.7691267388102037, 0.7675528531877531, 0.0, 0.16349328939890567]],
        [-1.386043799736373, -0.7845995777909702, 1.2897134318527108, 0.0, 408.89217153350137, 607.0409830781373,
         -681.4018175218982, INF]),
    # found by the twenty-ninth session's last near_fanned run (on its code of cd0fa6a; failing on
    # the session's starting code too): P3 == P1 and P2 within 3e-13 of them, so the segment runs
    # straight from P0 to P1 and stalls there (p'(1) ~ 1e-12 |P1 - P0|); the ray is normal to the
    # line to 9e-17 (d . (P1 - P0) = 2.7e-17) and passes next to P1, so it is parallel to all the
    # body's discs and crosses the end's turning ones: the exact disc solid is [2.4361911,
    # 2.9604331], the discs about u = 1 - 1e-6. The library reports a miss (the frame's z' on the
    # ranges next to the end shows no root).
    "near_fanned_stalled_end_parallel_ray_missed": (
        [[0.0, 0.0, 0.0, 0.2207749496654664],
         [-0.038821879592763286, 0.29579618906703087, 0.05330710709213515, 0.1914308120310509],
         [-0.03882187959280211, 0.2957961890673267, 0.05330710709218846, 0.4521955524582698],
         [-0.038821879592763286, 0.29579618906703087, 0.05330710709213515, 0.2621204116845961]],
        [-2.694744728065952, 0.016822471218476964, -0.332873508268962, 0.0, 0.9842894472184771, 0.10339005364987441,
         0.1431250533646051, INF]),
    # found by the twenty-ninth session's fan_axis variations (seed 17, case 95; failing on the
    # session's starting code too): end 1 of tangent 1.1e-8, the ray 1.1e-4 off the fan's axis and
    # 6.9e-11 rad off end disc 1's plane. The exact solid has a gap [3.6927139, 3.6944534] (50 tol)
    # between end disc 1's crossing and the fold of the discs at 1 - 5.9e-4; the library reports one
    # interval. A stretch about the end took [1 - 2.8e-5, 1] for one piece of N, from the end
    # disc's crossing (3.69271) to the rim at 1 - 2.8e-5 (3.69544): the discs there cannot reach
    # the gap but by a pole of s or a part outside their discs, which the stretch's N (its noise)
    # does not show.
    "fan_axis_gap_between_the_end_discs_crossing_and_a_fold": (
        [[-0.48985032990725735, 0.32377223929826354, -0.054591066284942515, 0.17970010457283347],
         [0.827357922350778, 0.0019404792003799326, -0.5085710595538666, 0.058891504540964104],
         [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
         [0.0, 0.0, 0.6645237137945259, 0.3453274119382427]],
        [-0.00010681598934289225, -3.65, 0.6645237135405897, 0.0, 0.0, 1.0, 6.876682404104937e-11, INF]),
}


@pytest.mark.parametrize("name", list(REGRESSIONS))
def test_regressions(name):
    seg, ray = REGRESSIONS[name]
    assert_passes(np.array(seg, float), np.array(ray, float))


@pytest.mark.xfail(reason="library: a known open case (KNOWN_FAILURES)", strict=False)
@pytest.mark.parametrize("name", list(KNOWN_FAILURES))
def test_known_failures(name):
    seg, ray = KNOWN_FAILURES[name]
    assert_passes(np.array(seg, float), np.array(ray, float))


def test_batch_matches_single():
    """N pairs in one call give the same answers as one pair per call."""
    names = list(FIXED)
    curves = np.array([FIXED[n][0] for n in names], float)
    rays = np.array([FIXED[n][1] for n in names], float)
    for solid, caps in MODES:
        fb = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query="first")
        ab = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query="all")
        assert ab.offsets[0] == 0 and len(ab.offsets) == len(names) + 1
        for i in range(len(names)):
            one = run_library(curves[i], rays[i], solid, caps)
            assert (fb.t[i] == one["first"][0]) or (math.isinf(fb.t[i]) and math.isinf(one["first"][0]))
            assert list(ab.t[ab.offsets[i]:ab.offsets[i + 1]]) == one["all"][0]


def test_bad_input_raises():
    seg = np.array([LINE], float)
    ray = np.array([[1.5, 5.0, 0.0, 0.0, 0.0, -1.0, 0.0, INF]])
    with pytest.raises(ValueError):
        hairline.intersect_pairs(seg, ray, solid="cone")
    with pytest.raises(ValueError):
        hairline.intersect_pairs(seg, ray, query="some")
    with pytest.raises(ValueError):
        hairline.intersect_pairs(seg, ray, caps="half")
    with pytest.raises(ValueError):
        hairline.intersect_pairs(seg[:, :3], ray)
    with pytest.raises(ValueError):
        hairline.intersect_pairs(seg, ray[:, :7])


# ---------------------------------------------------------------------------
# The slides' sampling method.
# ---------------------------------------------------------------------------

def _t_of_u(seg, ray, u):
    """t(u) = P/Q of the disc solid, in float64 (for the window check)."""
    seg = np.asarray(seg, float)
    o, d = ray[:3], ray[4:7]
    p = np.array([S.bez(seg[:, :3], x) for x in u])
    dp = np.array([S.bez_d(seg[:, :3], x) for x in u])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.einsum("ij,ij->i", p - o, dp) / (dp @ d)


def sampling_complaints(seg, ray, t, n=32, u=None):
    """A sampled hit must be t(u) for some u within 1/n of a rim crossing.

    The method brackets a sign change of N between samples; whatever it
    refines and reports, it is t(u) (or between two such) for u in a bracket
    of width <= 1/n around a root of N, a point where the ray crosses a disc
    rim.  Rims of the shrunk and grown solids count too, for near-tangent
    sign changes that float rounding may create.  The window is sampled at
    257 points, plus the method's own u when given (t(u) can peak between
    samples where the ray is nearly in the normal planes)."""
    if not math.isfinite(t):
        return []
    ray = np.asarray(ray, float)
    js = [R.analyze(seg, ray, "disc", k) for k in (1, SHRINK, GROW)]
    tol_t = float(js[0].max_radius * mpmath.mpf("1e-4") / js[0].dnorm)
    if not (ray[3] - tol_t <= t <= ray[7] + tol_t):
        return [f"sampling: t={t!r} outside [tmin, tmax]"]
    h = 1.0 / n
    for a in js:
        for ustar, tstar in a.rim:
            us = np.clip(np.linspace(float(ustar) - h, float(ustar) + h, 257), 0.0, 1.0)
            if u is not None and abs(u - float(ustar)) <= h:
                us = np.append(us, u)
            tt = _t_of_u(seg, ray, us)
            tt = np.concatenate([tt[np.isfinite(tt)], [float(tstar)]])
            if tt.min() - tol_t <= t <= tt.max() + tol_t:
                return []
        if any(abs(t - float(c)) <= tol_t for c in a.cap_t):
            return []
    return [f"sampling: t={t!r} is not t(u) for any u near a disc-rim crossing "
            f"(rims: {[(float(u), float(x)) for u, x in js[0].rim]})"]


@pytest.mark.parametrize("name", ["random", "thick", "u_shaped", "curly", "thin"])
def test_sampling_reports_only_disc_crossings(name):
    @settings(**dict(SETTINGS, max_examples=max(EXAMPLES // 2, 5)))
    @given(S.STRATEGIES[name])
    def check(case):
        seg, ray = case
        res = hairline.sampling_pairs(np.asarray(seg, float)[None], np.asarray(ray, float)[None])
        t = float(res.t[0])
        errs = sampling_complaints(seg, ray, t, u=float(res.u[0]) if math.isfinite(t) else None)
        if math.isfinite(t):
            u = float(res.u[0])
            if not 0.0 <= u <= 1.0:
                errs.append(f"sampling: u={u!r} outside [0, 1]")
        assert not errs, "\n" + literal(seg, ray) + "\n" + "\n".join(errs)

    check()


def test_sampling_check_takes_the_methods_own_u():
    """Found by the sampling strategy "random" with HAIRLINE_RANDOM: a ray nearly in the normal
    planes, where t(u) peaks at 1868 within 2e-6 of u = 0, between the 257 window samples; the
    method's sampled hit is t(u) at its own u, which the window now includes."""
    seg = np.array([[-1.192092896e-07, 0.1, -0.10318847075600357, 0.20698887364615284],
                    [0.2320423483962462, 0.1, -0.10318847075600357, 0.2],
                    [0.0673584907540597, 0.479354480742207, 0.0, 0.20880749089235218],
                    [-0.6540206623665306, 0.16316619554050704, 0.5611925739039934, 0.2]])
    ray = np.array([4.90348183760842e-07, -0.7343240214357637, 0.93267475906907, 0.0,
                    -4.714201283905263e-10, 0.0006452502913892001, -0.0007639712438710832, INF])
    res = hairline.sampling_pairs(seg[None], ray[None])
    t, u = float(res.t[0]), float(res.u[0])
    assert math.isfinite(t)
    assert t == pytest.approx(float(_t_of_u(seg, ray, np.array([u]))[0]), rel=1e-9)
    assert sampling_complaints(seg, ray, t, u=u) == []


def grazing_between_samples():
    """Straight tube along x (u = x/3), radius 0.1; a steep ray passes inside
    it only for |u - 10.5/32| < 0.0015, between the samples i/32 (and i/31)."""
    u0 = 10.5 / 32
    x0 = 3.0 * u0
    seg = np.array([[0.0, 0.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.1], [2.0, 0.0, 0.0, 0.1],
                    [3.0, 0.0, 0.0, 0.1]])
    ray = np.array([x0 - 0.1, 0.05, 2.0, 0.0, 0.05, 0.0, -1.0, INF])   # z = 0 at t = 2, x = x0
    return seg, ray


def test_sampling_misses_grazing_case_exact_hits():
    seg, ray = grazing_between_samples()
    # the hit is robust: even the shrunk solid has it
    for k in (1, SHRINK):
        c = R.first_crossing(seg, ray, "disc", radius_scale=k)
        assert c is not None and c.entering
    t_exact = float(R.first_crossing(seg, ray, "disc").t)
    assert t_exact == pytest.approx(2.0 - math.sqrt(0.1 ** 2 - 0.05 ** 2), rel=1e-12)
    # the slides' method with 32 samples sees no sign change
    res = hairline.sampling_pairs(seg[None], ray[None], n=32)
    assert math.isinf(res.t[0])
    # the exact method hits, at the right place
    for solid in ("disc", "round"):
        hit = hairline.intersect_pairs(seg[None], ray[None], solid=solid, query="first")
        assert abs(hit.t[0] - t_exact) * np.linalg.norm(ray[4:7]) <= 1e-4 * 0.1
    assert_passes(seg, ray)
    # with enough samples the slides' method finds it too
    dense = hairline.sampling_pairs(seg[None], ray[None], n=1024)
    assert math.isfinite(dense.t[0]) and not sampling_complaints(seg, ray, float(dense.t[0]), n=1024)
