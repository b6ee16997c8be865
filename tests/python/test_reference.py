"""Tests of the exact reference (reference.py) itself.

The reference is what test_exact.py judges the library by, so it is checked
two independent ways: hand cases with known closed-form answers, and dense
sampling (20000 values of u, each ball chord / disc point computed in float64
and unioned), which gives an inner approximation of the same t-set.
"""

import math
import time

import numpy as np
import pytest

import reference as R

INF = math.inf


def close(a, b, tol=1e-12):
    return abs(float(a) - float(b)) <= tol * max(1.0, abs(float(b)))


def ivals(x):
    return [(float(a), float(b)) for a, b in x]


def fl(x):
    """Flat list of interval ends (pytest.approx takes no nesting)."""
    return [float(v) for ab in x for v in ab]


def line_seg(x0, x1, r, y=0.0, z=0.0):
    """Straight segment along x with evenly spaced control points (uniform speed)."""
    xs = [x0 + (x1 - x0) * k / 3 for k in range(4)]
    rr = r if isinstance(r, (list, tuple)) else [r] * 4
    return [[xs[k], y, z, rr[k]] for k in range(4)]


# ---------------------------------------------------------------------------
# Hand cases.
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("solid", ["round", "disc"])
@pytest.mark.parametrize("r,dist,dlen", [(0.5, 5.0, 1.0), (0.25, 3.0, 2.0), (1e-3, 7.0, 0.5)])
def test_cylinder_perpendicular(solid, r, dist, dlen):
    seg = line_seg(0.0, 3.0, r)
    ray = [1.5, dist, 0.0, 0.0, 0.0, -dlen, 0.0, INF]
    iv = R.crossings(seg, ray, solid)
    assert len(iv) == 1
    assert close(iv[0][0], (dist - r) / dlen) and close(iv[0][1], (dist + r) / dlen)
    c = R.first_crossing(seg, ray, solid)
    assert c.entering and close(c.t, (dist - r) / dlen) and close(c.u, 0.5)


@pytest.mark.parametrize("solid", ["round", "disc"])
def test_ball(solid):
    # all four points equal: a ball (the disc solid has no normal planes and
    # falls back to the ball chords); off-centre ray, non-unit direction
    c, r = (1.0, 2.0, 3.0), 0.7
    seg = [[*c, r]] * 4
    o = np.array([0.1, -0.2, 0.05])
    d = np.array([1.0, 2.0, 3.0]) * 0.5
    w = np.array(c) - o
    a, b, cc = d @ d, d @ w, w @ w - r * r
    disc = math.sqrt(b * b - a * cc)
    iv = R.crossings(seg, [*o, 0.0, *d, INF], solid)
    assert len(iv) == 1
    assert close(iv[0][0], (b - disc) / a, 1e-13) and close(iv[0][1], (b + disc) / a, 1e-13)
    # varying control radii: the ball radius is max r(u)
    seg2 = [[*c, 0.2], [*c, 0.9], [*c, 0.9], [*c, 0.2]]
    rmax = 0.2 * 0.25 + 0.9 * 0.75   # r(1/2)
    iv2 = R.crossings(seg2, [c[0], c[1], c[2] - 5, 0, 0, 0, 1, INF], solid)
    assert close(iv2[0][0], 5 - rmax) and close(iv2[0][1], 5 + rmax)


def test_along_axis_through_caps():
    r, h = 0.5, 0.1
    seg = line_seg(0.0, 3.0, r)
    ray = [-2.0, h, 0.0, 0.0, 1.0, 0.0, 0.0, INF]
    s = math.sqrt(r * r - h * h)
    assert fl(R.crossings(seg, ray, "round")) == pytest.approx([2 - s, 5 + s], rel=1e-14)
    assert fl(R.crossings(seg, ray, "disc")) == pytest.approx([2.0, 5.0], rel=1e-14)
    # open caps: the crossings are on the end faces and are removed, the interval stays
    assert fl(R.crossings(seg, ray, "disc", caps="open")) == pytest.approx([2.0, 5.0])
    assert R.crossing_list(seg, ray, "disc", caps="open") == []
    assert R.first_crossing(seg, ray, "disc", caps="open") is None
    assert R.any_hit(seg, ray, "disc", caps="open")
    cl = R.crossing_list(seg, ray, "disc")
    assert [c.tag for c in cl] == ["cap0", "cap1"] and cl[0].entering and not cl[1].entering
    # outside the radius: nothing
    assert R.crossings(seg, [-2.0, 0.51, 0.0, 0.0, 1.0, 0.0, 0.0, INF], "disc") == []
    # grazing the rim of the end disc exactly (N = 0, not < 0): the crossing is kept
    rim = R.crossing_list(seg, [-2.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, INF], "disc", caps="open")
    assert len(rim) == 2


def test_open_caps_keep_side_crossings():
    # ray enters through the end face and leaves through the side
    seg = line_seg(0.0, 3.0, 0.5)
    ray = [-1.0, 0.0, 0.0, 0.0, 1.0, 0.2, 0.0, INF]   # at x = 0: y = 0.2 (inside the cap)
    cl = R.crossing_list(seg, ray, "disc", caps="open")
    assert len(cl) == 1 and not cl[0].entering
    assert close(cl[0].t, 1.0 + 0.3 / 0.2)           # y = 0.5 at x = 1.5
    assert R.first_crossing(seg, ray, "disc", caps="open").t == cl[0].t


def test_tapered_cone_round():
    # balls of radius r0 + k x centred on the x axis; a ray perpendicular to
    # the axis at x = X first meets the envelope, found by maximising
    # (r0 + k c)^2 - (X - c)^2 over the centre c
    r0, k, X, dist = 0.2, 0.1, 1.5, 5.0
    seg = line_seg(0.0, 3.0, [r0 + k * i for i in range(4)])
    c = (X + k * r0) / (1 - k * k)
    ymax = math.sqrt((r0 + k * c) ** 2 - (X - c) ** 2)
    iv = R.crossings(seg, [X, dist, 0.0, 0.0, 0.0, -1.0, 0.0, INF], "round")
    assert close(iv[0][0], dist - ymax) and close(iv[0][1], dist + ymax)
    # the disc solid is the frustum: the chord of the disc at x = X
    ivd = R.crossings(seg, [X, dist, 0.0, 0.0, 0.0, -1.0, 0.0, INF], "disc")
    rX = r0 + k * X
    assert close(ivd[0][0], dist - rX) and close(ivd[0][1], dist + rX)


def test_folded_collinear_tangent_zero_modes():
    # straight segment that runs forward, back and forward again: p' = 0 at
    # two interior u, where x(u) reaches its max and min (beyond x(0), x(1))
    xs = [0.0, 4.0, -3.0, 1.0]
    r, h = 0.3, 0.1
    seg = [[x, 0.0, 0.0, r] for x in xs]
    zs = sorted(R.tangent_zeros(seg))
    assert zs == pytest.approx([(22 - math.sqrt(132)) / 44, (22 + math.sqrt(132)) / 44])

    def x(u):
        return 3 * u * (1 - u) ** 2 * 4 + 3 * u * u * (1 - u) * (-3) + u ** 3

    xmax, xmin = x(zs[0]), x(zs[1])
    assert xmax > 1 and xmin < 0
    ray = [-5.0, h, 0.0, 0.0, 1.0, 0.0, 0.0, INF]
    s = math.sqrt(r * r - h * h)
    assert fl(R.crossings(seg, ray, "round")) == pytest.approx([5 + xmin - s, 5 + xmax + s])
    # limit planes: all normal planes are x = const, so a cylinder between xmin, xmax
    assert fl(R.crossings(seg, ray, "disc")) == pytest.approx([5 + xmin, 5 + xmax])
    # literal reading: whole balls at the two turning points
    assert fl(R.crossings(seg, ray, "disc", tangent_zero="ball")) == \
        pytest.approx([5 + xmin - s, 5 + xmax + s])
    # perpendicular ray at x = 0.5: three discs contain it (chords), same chord
    perp = [0.5, 4.0, 0.0, 0.0, 0.0, -1.0, 0.0, INF]
    assert fl(R.crossings(seg, perp, "disc")) == pytest.approx([4 - r, 4 + r])


def test_clipping_semantics():
    seg = line_seg(0.0, 3.0, 0.5)
    ray = [1.5, 5.0, 0.0, 0.0, 0.0, -1.0, 0.0, INF]          # interval [4.5, 5.5]
    for solid in ("round", "disc"):
        inside = list(ray)
        inside[3] = 5.0                                      # tmin inside: first is the exit
        c = R.first_crossing(seg, inside, solid)
        assert close(c.t, 5.5) and not c.entering
        assert R.any_hit(seg, inside, solid)
        assert [float(c.t) for c in R.all_crossings(seg, inside, solid)] == [5.5]
        short = list(ray)
        short[7] = 4.4                                       # tmax before the entry
        assert R.first_crossing(seg, short, solid) is None
        assert not R.any_hit(seg, short, solid)
        within = list(ray)
        within[3], within[7] = 4.8, 5.2                      # [tmin,tmax] inside, no crossing
        assert R.first_crossing(seg, within, solid) is None
        assert R.any_hit(seg, within, solid)
        assert R.all_crossings(seg, within, solid) == []
        at = list(ray)
        at[3] = 4.5                                          # tmin exactly at the entry
        c = R.first_crossing(seg, at, solid)
        assert c.t == 4.5 and c.entering


def test_radius_scale_nesting():
    rng = np.random.default_rng(7)
    for _ in range(10):
        seg, ray = _random_case(rng)
        for solid in ("round", "disc"):
            e = R.crossings(seg, ray, solid)
            s = R.crossings(seg, ray, solid, radius_scale=1 - 1e-4)
            g = R.crossings(seg, ray, solid, radius_scale=1 + 1e-4)
            for inner, outer in ((s, e), (e, g)):
                for a, b in inner:
                    assert any(c <= a and b <= d for c, d in outer)


def test_bad_input():
    seg = line_seg(0.0, 3.0, 0.5)
    with pytest.raises(ValueError):
        R.crossings(seg, [0, 0, 0, 0, 0, 0, 0, INF], "round")
    with pytest.raises(ValueError):
        R.crossings(seg, [0, 0, 0, 0, 1, 0, 0, INF], "cone")
    with pytest.raises(ValueError):
        R.crossings(seg, [0, 0, 0, 0, 1, 0, 0, INF], "disc", caps="half")
    with pytest.raises(ValueError):
        R.crossings(seg[:3], [0, 0, 0, 0, 1, 0, 0, INF], "round")


def test_disc_chord_at_an_irrational_common_root_below_its_bracket():
    # A tip at P3 with r ~ (1 - u)^3, the curve and the ray in the plane x = 0, the ray along z
    # 3.3e-16 from the tip: it lies in the plane of disc u0 (u0^3 = 1 - 3.3e-16, irrational) and
    # passes through its centre, inside its radius of 3e-49. At the root's dyadic approximation
    # (2^-112) the ball misses the line; the exact sign of D at the root says the chord is there.
    seg = [[0.0, 0.0, 0.0, 0.25], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
    ray = [0.0, 0.9999999999999997, -3.0, 0.0, 0.0, 0.0, 1.0, INF]
    for solid in ("round", "disc"):
        assert fl(R.crossings(seg, ray, solid)) == pytest.approx([3.0, 3.0], rel=1e-15)
        assert R.any_hit(seg, ray, solid)
    # 1e-20 off that plane the line passes the curve 1e-20 away, where the balls are 3e-49 thin.
    off = [1e-20, 0.9999999999999997, -3.0, 0.0, 0.0, 0.0, 1.0, INF]
    for solid in ("round", "disc"):
        assert R.crossings(seg, off, solid) == []
        assert not R.any_hit(seg, off, solid)


def test_root_isolation_dyadic_roots():
    from fractions import Fraction as F
    # exact roots at bisection midpoints, next to roots in the brackets they bound
    for rs in ([F(1, 2), F(7, 8) - F(1, 100)], [F(1, 4), F(1, 2), F(3, 10), F(9, 10)],
               [F(1, 2), F(1, 2) + F(1, 2 ** 60)], [F(3, 4), F(3, 4) - F(1, 10 ** 9), F(1, 8)]):
        p = [F(1)]
        for r in rs:
            p = R._mul(p, [-r, 1])
        p = R._mul(p, [-F(1, 2), 1])          # and a double root at 1/2
        got = [r.u for r in R._roots01(p)]
        want = sorted(set(rs) | {F(1, 2)})
        assert len(got) == len(want), (got, want)
        assert all(abs(a - b) < F(1, 2 ** 100) for a, b in zip(got, want))


def test_root_isolation_clusters():
    from fractions import Fraction as F
    # close simple roots and a double root: the squarefree step and bisection
    p = [F(1)]
    for r in (F(1, 3), F(1, 3) + F(1, 10 ** 12), F(1, 2), F(1, 2), F(0), F(1)):
        p = R._mul(p, [-r, 1])
    roots = [r.u for r in R._roots01(p)]
    expect = [F(0), F(1, 3), F(1, 3) + F(1, 10 ** 12), F(1, 2), F(1)]
    assert len(roots) == len(expect)
    assert all(abs(a - b) < F(1, 2 ** 100) for a, b in zip(roots, expect))


def test_disc_rim_t_next_to_a_plane_the_ray_nearly_lies_in():
    """P0, P1, P2 in the plane z = 0 (so d.p' = 1.25 u^2 for d = e_z: a double root at u = 0) and
    the ray within 1e-16 of end disc 0's plane, 0.0974 from P0: the discs within ~1e-16 of u = 0
    fan past the ray and sweep ball 0's chord, z(0) -+ sqrt(r0^2 - rho^2), computed here in closed
    form. The rim roots of N lie at u ~ 1e-16 where t(u) = P/Q changes by ~1e32 per unit of u:
    located to 2^-112 alone they put t 0.005 off; the reference refines them until t settles."""
    seg = [[0.0, 0.0, 0.0, 1.0205418875126162],
           [-5e-06, -0.45564242894383256, 0.0, 1.011556551108546],
           [-5e-06, -0.45564242894383256, 0.0, 0.4047930810760509],
           [0.20594124979416273, 0.0, 0.41688342003012857, 0.3382555900448478]]
    ray = [-0.0974143345895846, 1.0689778693340202e-06, -0.0799814996164534, 0.0, 0.0, 0.0, 1.0, INF]
    import mpmath
    with mpmath.workdps(50):
        r0 = mpmath.mpf(seg[0][3])
        rho2 = mpmath.mpf(ray[0]) ** 2 + mpmath.mpf(ray[1]) ** 2
        half = mpmath.sqrt(r0 ** 2 - rho2)
        z0 = -mpmath.mpf(ray[2])
        want = [(z0 - half, z0 + half)]
    got = R.analyze(seg, ray, "disc").intervals
    assert len(got) == 1
    # The chord of ball 0 up to the discs' own tilt within the sweep (u ~ 1e-16): 1e-12.
    assert fl(got) == pytest.approx(fl(want), abs=1e-12)


# ---------------------------------------------------------------------------
# Dense sampling cross-check.
# ---------------------------------------------------------------------------

def _bez(P, u):
    s = (1 - u)[:, None]
    u = u[:, None]
    return s ** 3 * P[0] + 3 * u * s * s * P[1] + 3 * u * u * s * P[2] + u ** 3 * P[3]


def _bez_d(P, u):
    s = (1 - u)[:, None]
    u = u[:, None]
    return 3 * (s * s * (P[1] - P[0]) + 2 * u * s * (P[2] - P[1]) + u * u * (P[3] - P[2]))


def _merge(iv):
    out = []
    for a, b in sorted(iv):
        if out and a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return out


def sampled(seg, ray, solid, n=20000):
    """Inner approximation of the t-set and the largest step between samples."""
    seg = np.asarray(seg, float)
    o, d = np.asarray(ray[:3], float), np.asarray(ray[4:7], float)
    u = np.linspace(0.0, 1.0, n)
    p = _bez(seg[:, :3], u)
    r = _bez(seg[:, 3:4], u)[:, 0]
    w = p - o
    a = d @ d
    if solid == "round":
        b = w @ d
        D = b * b - a * (np.einsum("ij,ij->i", w, w) - r * r)
        ok = D >= 0
        sq = np.sqrt(np.where(ok, D, 0.0))
        lo, hi = (b - sq) / a, (b + sq) / a
        iv = [(lo[i], hi[i]) for i in np.nonzero(ok)[0]]
        both = ok[1:] & ok[:-1]
        step = max(np.abs(np.diff(lo))[both].max(initial=0.0),
                   np.abs(np.diff(hi))[both].max(initial=0.0))
        return _merge(iv), step
    dp = _bez_d(seg[:, :3], u)
    P = np.einsum("ij,ij->i", w, dp)
    Q = dp @ d
    with np.errstate(divide="ignore", invalid="ignore"):
        t = P / Q
        x = o + t[:, None] * d
        ok = (np.einsum("ij,ij->i", x - p, x - p) <= r * r) & np.isfinite(t)
    iv = []
    i = 0
    while i < n:           # a run of consecutive inside samples covers [min t, max t]
        if not ok[i]:
            i += 1
            continue
        j = i
        while j + 1 < n and ok[j + 1]:
            j += 1
        iv.append((t[i:j + 1].min(), t[i:j + 1].max()))
        i = j + 1
    both = ok[1:] & ok[:-1]
    step = np.abs(np.diff(t))[both].max(initial=0.0)
    return _merge(iv), step


def compare_sampled(seg, ray, solid):
    exact = ivals(R.crossings(seg, ray, solid))
    samp, step = sampled(seg, ray, solid)
    scale = (np.abs(np.asarray(seg)[:, :3]).max() + np.abs(ray[:3]).max() + 1) / np.linalg.norm(ray[4:7])
    tin = 1e-9 * scale                # float error of the sampled values
    tol = 3 * step + 1e-7 * scale     # how far samples may fall short of the exact ends
    for a, b in samp:                 # sampled set lies inside the exact one
        assert any(c - tin <= a and b <= e + tin for c, e in exact), (a, b, exact)
    for c, e in exact:                # each exact interval is filled by samples
        if e - c <= tol:
            continue
        inside = [(a, b) for a, b in samp if c - tin <= a and b <= e + tin]
        assert inside, ("unsampled exact interval", (c, e), samp)
        assert inside[0][0] - c <= tol and e - inside[-1][1] <= tol, ((c, e), inside, tol)
        for (a0, b0), (a1, b1) in zip(inside, inside[1:]):
            assert a1 - b0 <= tol, ("gap", (c, e), inside, tol)
    return exact, samp


def _random_case(rng, kind="random"):
    P = rng.uniform(-1, 1, (4, 3))
    if kind == "loop":
        P = np.array([[-0.3, 0, 0], [1.3, 1, 0], [-1.3, 1, 0], [0.3, 0, 0]]) + rng.normal(0, 0.1, (4, 3))
    if kind == "u":
        P = np.array([[-1, 1, 0], [-1, -1.2, 0], [1, -1.2, 0], [1, 1, 0]]) + rng.normal(0, 0.05, (4, 3))
    r = rng.uniform(0.03, 0.3, 4) if rng.uniform() < 0.6 else np.full(4, rng.uniform(0.03, 0.3))
    if kind == "thick":
        r = r * 4
    seg = np.column_stack([P, r])
    u = rng.uniform()
    target = _bez(P, np.array([u]))[0] + rng.normal(size=3) * 0.2
    if kind == "u":
        target = np.array([0.0, rng.uniform(-0.5, 0.8), 0.0])
        d = np.array([1.0, rng.normal() * 0.05, rng.normal() * 0.05])
        o = target - 3 * d
    else:
        o = target + rng.normal(size=3) * 3
        d = (target - o) * rng.choice([1.0, 0.3, 3.0])
    return seg, np.array([*o, 0.0, *d, INF])


FIXED = {
    # symmetric arch; the ray lies in the normal plane at u = 1/2 (chord case)
    "arch_chord": ([[-1, 0, 0, 0.2], [-0.5, 1, 0, 0.2], [0.5, 1, 0, 0.2], [1, 0, 0, 0.2]],
                   [0.0, 5.0, 0.1, 0.0, 0.0, -1.0, 0.0, INF]),
    "arch_oblique": ([[-1, 0, 0, 0.2], [-0.5, 1, 0, 0.2], [0.5, 1, 0, 0.2], [1, 0, 0, 0.2]],
                     [-2.0, 0.6, 0.05, 0.0, 1.0, 0.1, 0.0, INF]),
    "loop": ([[-0.3, 0, 0, 0.3], [1.3, 1, 0, 0.3], [-1.3, 1, 0, 0.3], [0.3, 0, 0, 0.3]],
             [0.0, 3.0, 0.2, 0.0, 0.05, -1.0, 0.0, INF]),
    "u_two_arms": ([[-1, 1, 0, 0.15], [-1, -1.2, 0, 0.15], [1, -1.2, 0, 0.15], [1, 1, 0, 0.15]],
                   [-3.0, 0.4, 0.02, 0.0, 1.0, 0.0, 0.0, INF]),
    "tapered_tip": ([[0, 0, 0, 0.3], [1, 0.2, 0, 0.2], [2, -0.2, 0, 0.1], [3, 0, 0, 0.0]],
                    [2.7, 2.0, 0.0, 0.0, 0.0, -1.0, 0.05, INF]),
    "thick_bent": ([[0, 0, 0, 0.8], [1, 1, 0, 0.9], [2, 1, 0, 0.7], [3, 0, 0, 0.8]],
                   [1.5, 4.0, 0.3, 0.0, 0.1, -1.0, 0.05, INF]),
    "end_on_curved": ([[0, 0, 0, 0.2], [1, 0, 0, 0.2], [2, 1, 0, 0.2], [2, 2, 0, 0.2]],
                      [-2.0, 0.05, 0.0, 0.0, 1.0, 0.0, 0.0, INF]),
    # loops where an interior extremum of t(u) (a root of P'Q - PQ') bounds
    # a disc interval: found by searching, kept because random cases rarely do it
    "fan_1": ([[-0.17, 0.21, 0.09, 0.39], [1.35, 0.68, -0.01, 0.59], [-1.53, 1.09, 0.08, 0.31],
               [0.33, -0.01, -0.06, 0.62]], [-3.74, 6.57, -0.11, 0.0, 0.96, -1.55, 0.03, INF]),
    "fan_2": ([[-0.48, 0.03, -0.02, 0.26], [1.3, 1.11, 0.03, 0.56], [-1.29, 0.86, 0.05, 0.55],
               [0.19, -0.05, 0.1, 0.75]], [4.61, -3.03, -0.32, 0.0, -1.29, 1.0, 0.1, INF]),
    "fan_3": ([[-0.24, -0.08, 0.02, 0.2], [1.43, 1.08, -0.05, 0.21], [-1.3, 1.19, 0.05, 0.38],
               [0.08, -0.0, -0.04, 0.49]], [3.55, -4.93, 0.2, 0.0, -1.39, 2.13, -0.04, INF]),
    "inner_bend": ([[0, 0, 0, 0.4], [1, 1.5, 0, 0.4], [2, 1.5, 0, 0.4], [3, 0, 0, 0.4]],
                   [1.3, 3.0, 0.0, 0.0, 0.05, -1.0, 0.0, INF]),
}


@pytest.mark.parametrize("name", sorted(FIXED))
@pytest.mark.parametrize("solid", ["round", "disc"])
def test_fixed_against_sampling(name, solid):
    seg, ray = FIXED[name]
    if name == "arch_chord" and solid == "disc":
        # the ray lies in the normal plane of u = 1/2 only, and the nearby
        # discs miss it: the t-set is that single chord, invisible to sampling
        s = math.sqrt(0.2 ** 2 - 0.1 ** 2)
        assert fl(R.crossings(seg, ray, solid)) == pytest.approx([4.25 - s, 4.25 + s], rel=1e-14)
        assert [c.tag for c in R.crossing_list(seg, ray, solid)] == ["chord", "chord"]
        return
    exact, _ = compare_sampled(seg, np.array(ray, float), solid)
    if name == "u_two_arms":
        assert len(exact) == 2


@pytest.mark.parametrize("kind", ["random", "loop", "u", "thick"])
@pytest.mark.parametrize("solid", ["round", "disc"])
def test_random_against_sampling(kind, solid):
    rng = np.random.default_rng({"random": 1, "loop": 2, "u": 3, "thick": 4}[kind] + 10 * (solid == "disc"))
    hits = 0
    for _ in range(8):
        seg, ray = _random_case(rng, kind)
        exact, _ = compare_sampled(seg, ray, solid)
        hits += bool(exact)
    assert hits >= 3          # the cases must exercise something


def test_speed():
    """Well under 0.5 s per segment/ray/solid (the exact judge runs it often)."""
    rng = np.random.default_rng(11)
    cases = [_random_case(rng, k) for k in ("random", "loop", "u", "thick") for _ in range(3)]
    t0 = time.perf_counter()
    for seg, ray in cases:
        for solid in ("round", "disc"):
            R.analyze(seg, ray, solid)
    per = (time.perf_counter() - t0) / (2 * len(cases))
    print(f"reference: {per * 1000:.1f} ms per analyze")
    assert per < 0.5
