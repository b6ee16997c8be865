"""Hypothesis strategies for hard segment/ray pairs.

Every strategy yields (seg, ray): seg is a (4, 4) float64 array of Bezier
control points (x, y, z, radius), ray a (8,) float64 array
(ox, oy, oz, tmin, dx, dy, dz, tmax).  The geometry is built in float64 and
whatever float64 values come out *are* the case: the reference takes them as
exact rationals, so no construction here needs to be exact.

Parameters are drawn as plain floats/ints (not seeds) so that hypothesis can
shrink a failure to a simple case.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st

INF = math.inf

__all__ = ["STRATEGIES", "bez", "bez_d", "radius_at"]


# ---------------------------------------------------------------------------
# Float geometry helpers (only used to *construct* cases).
# ---------------------------------------------------------------------------

def bez(P, u):
    """Point of the cubic Bezier with control points P (4, k) at u."""
    P = np.asarray(P, float)
    s = 1.0 - u
    return s ** 3 * P[0] + 3 * u * s * s * P[1] + 3 * u * u * s * P[2] + u ** 3 * P[3]


def bez_d(P, u):
    P = np.asarray(P, float)
    s = 1.0 - u
    return 3 * (s * s * (P[1] - P[0]) + 2 * u * s * (P[2] - P[1]) + u * u * (P[3] - P[2]))


def bez_dd(P, u):
    P = np.asarray(P, float)
    return 6 * ((1 - u) * (P[2] - 2 * P[1] + P[0]) + u * (P[3] - 2 * P[2] + P[1]))


def radius_at(seg, u):
    return float(bez(np.asarray(seg)[:, 3], u))


def _unit(v, fallback=(0.0, 0.0, 1.0)):
    v = np.asarray(v, float)
    n = np.linalg.norm(v)
    if not np.isfinite(n) or n < 1e-12:
        return np.asarray(fallback, float)
    return v / n


def _perp(t, v):
    """Unit vector perpendicular to t, as close to v as possible."""
    t = _unit(t, (1.0, 0.0, 0.0))
    w = np.asarray(v, float) - np.dot(v, t) * t
    if np.linalg.norm(w) < 1e-9:
        w = np.cross(t, [1.0, 0.0, 0.0])
        if np.linalg.norm(w) < 1e-6:
            w = np.cross(t, [0.0, 1.0, 0.0])
    return _unit(w)


def _dyadic(x, bits=6):
    """Round to a multiple of 2**-bits, so that sums and halvings stay exact."""
    return np.round(np.asarray(x, float) * 2 ** bits) / 2 ** bits


def _seg(P, R):
    seg = np.zeros((4, 4))
    seg[:, :3] = np.asarray(P, float)
    seg[:, 3] = np.asarray(R, float)
    return seg


def _ray(o, d, tmin=0.0, tmax=INF):
    return np.array([o[0], o[1], o[2], tmin, d[0], d[1], d[2], tmax], float)


# ---------------------------------------------------------------------------
# Drawn building blocks.
# ---------------------------------------------------------------------------

def _tiny_to_zero(x):
    # Hypothesis likes values such as 1e-300; as exact rationals they only make
    # the reference slow without making the geometry any harder.
    return 0.0 if abs(x) < 1e-12 else x


def _f(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False).map(_tiny_to_zero)


_vec = st.tuples(_f(-1, 1), _f(-1, 1), _f(-1, 1))


@st.composite
def _direction(draw):
    v = np.array(draw(_vec))
    return _unit(v, (0.3, -0.5, 0.8))


@st.composite
def _polygon(draw, spread=1.0):
    return np.array([draw(_vec) for _ in range(4)]) * spread


@st.composite
def _radii(draw, lo=0.02, hi=0.3):
    if draw(st.booleans()):
        r = draw(_f(lo, hi))
        return np.array([r] * 4)
    return np.array([draw(_f(lo, hi)) for _ in range(4)])


@st.composite
def _aimed_ray(draw, seg, miss_scale=1.5, dist=(1.0, 5.0)):
    """A ray aimed at a point near p(u) for a random u (hits are common)."""
    u = draw(_f(0.0, 1.0))
    c = bez(seg[:, :3], u)
    r = max(radius_at(seg, u), 1e-9)
    off = draw(_direction()) * draw(_f(0.0, miss_scale)) * r
    target = c + off
    d = draw(_direction())
    scale = max(np.ptp(seg[:, :3], axis=0).max(), r, 1e-6)
    o = target - d * draw(_f(*dist)) * scale
    dlen = draw(st.sampled_from([1.0, 1.0, 0.37, 5.0, 1e-3, 1e3]))
    return _ray(o, d * dlen)


# ---------------------------------------------------------------------------
# The strategies.
# ---------------------------------------------------------------------------

@st.composite
def random_case(draw):
    seg = _seg(draw(_polygon()), draw(_radii()))
    return seg, draw(_aimed_ray(seg))


@st.composite
def grazing_case(draw):
    """Ray tangent to the tube at u0, at r(u0)(1 +- eps) from p(u0)."""
    seg = _seg(draw(_polygon()), draw(_radii()))
    u0 = draw(_f(0.05, 0.95))
    c = bez(seg[:, :3], u0)
    tng = bez_d(seg[:, :3], u0)
    n = _perp(tng, draw(_direction()))
    t_hat = _unit(tng, (1.0, 0.0, 0.0))
    d = _unit(np.cross(t_hat, n), (0.0, 1.0, 0.0))
    # tilt toward the tangent: still tangent to a tube, but no longer (nearly)
    # inside the normal plane of u0, a separate and harder disc case (tilt 0)
    tilt = draw(st.sampled_from([0.0, 0.0, 1e-3, 0.1, 0.5, 1.0]))
    d = _unit(d + tilt * t_hat, d)
    k = draw(_f(3.0, 6.0))
    eps = draw(st.sampled_from([1.0, -1.0])) * 10.0 ** (-k)
    p = c + radius_at(seg, u0) * (1.0 + eps) * n
    o = p - d * draw(_f(1.0, 4.0))
    return seg, _ray(o, d)


@st.composite
def thin_case(draw):
    """Radius 1e-3 of the segment's length."""
    P = draw(_polygon())
    L = max(np.linalg.norm(P[3] - P[0]), np.linalg.norm(np.diff(P, axis=0), axis=1).sum() / 3, 1e-3)
    rr = draw(_radii(0.5, 1.5)) * 1e-3 * L
    seg = _seg(P, rr)
    return seg, draw(_aimed_ray(seg, miss_scale=2.0))


@st.composite
def far_case(draw):
    """The whole configuration translated 1e2..1e4 from the origin."""
    seg, ray = draw(st.one_of(random_case(), grazing_case(), thin_case()))
    T = draw(_direction()) * 10.0 ** draw(_f(2.0, 4.0))
    seg = seg.copy()
    seg[:, :3] += T
    ray = ray.copy()
    if draw(st.booleans()):
        ray[:3] += T                         # origin travels with the scene
    else:
        # origin stays at 0, aimed at a point of the original ray: the middle
        # of its first interval (so it still hits) or its closest approach
        import reference
        seg0 = seg.copy()
        seg0[:, :3] -= T
        iv = reference.crossings(seg0, ray, "round")
        if iv:
            t = float((iv[0][0] + iv[0][1]) / 2)
        else:
            c = bez(seg0[:, :3], 0.5)
            t = float(np.dot(c - ray[:3], ray[4:7]) / np.dot(ray[4:7], ray[4:7]))
        target = ray[:3] + ray[4:7] * t + T
        ray[:3] = 0.0
        ray[4:7] = target
    return seg, ray


@st.composite
def curly_case(draw):
    """Control polygon that makes a loop; radius near the curvature radius."""
    base = np.array([[-0.3, 0.0, 0.0], [1.3, 1.0, 0.0], [-1.3, 1.0, 0.0], [0.3, 0.0, 0.0]])
    jitter = np.array([draw(_vec) for _ in range(4)]) * 0.15
    P = base + jitter
    u = draw(_f(0.3, 0.7))
    d1, d2 = bez_d(P, u), bez_dd(P, u)
    k = np.linalg.norm(np.cross(d1, d2)) / max(np.linalg.norm(d1) ** 3, 1e-12)
    rho = 1.0 / max(k, 1e-3)
    rr = draw(_radii(0.6, 1.4)) * min(rho, 1.0)
    seg = _seg(P, rr)
    return seg, draw(_aimed_ray(seg))


@st.composite
def thick_case(draw):
    """Radius comparable to the length."""
    P = draw(_polygon(0.5))
    L = max(np.linalg.norm(np.diff(P, axis=0), axis=1).sum(), 1e-3)
    rr = draw(_radii(0.3, 1.2)) * L
    seg = _seg(P, rr)
    return seg, draw(_aimed_ray(seg, miss_scale=1.2))


@st.composite
def end_on_case(draw):
    """Ray along the end tangent, through the end caps."""
    straight = draw(st.booleans())
    if straight:
        a, b = np.array(draw(_vec)), np.array(draw(_vec)) + np.array([2.0, 0.0, 0.0])
        P = np.array([a + (b - a) * s for s in (0, 1 / 3, 2 / 3, 1)])
        P[1:3] += np.array([draw(_vec) for _ in range(2)]) * draw(st.sampled_from([0.0, 0.1]))
    else:
        P = draw(_polygon())
    seg = _seg(P, draw(_radii(0.05, 0.3)))
    end = draw(st.sampled_from([0, 1]))
    u = float(end)
    tng = _unit(bez_d(P, u), _unit(P[3] - P[0], (1.0, 0.0, 0.0)))
    inward = tng if end == 0 else -tng
    side = _perp(tng, draw(_direction()))
    frac = draw(_f(0.0, 1.2))
    start = bez(P, u) + side * frac * radius_at(seg, u)
    o = start - inward * draw(_f(0.5, 3.0))
    return seg, _ray(o, inward * draw(st.sampled_from([1.0, 0.25, 4.0])))


@st.composite
def tapered_case(draw):
    """Radius going to 0 at one end."""
    P = draw(_polygon())
    r = draw(_f(0.05, 0.3))
    a, b = draw(_f(0.0, 1.0)), draw(_f(0.0, 1.0))
    R = np.array([r, r * max(a, b), r * min(a, b), 0.0])
    if draw(st.booleans()):
        R = R[::-1].copy()
        u_bias = _f(0.0, 0.3)
    else:
        u_bias = _f(0.7, 1.0)
    seg = _seg(P, R)
    if draw(st.booleans()):
        return seg, draw(_aimed_ray(seg))
    # aim at the thin end
    u = draw(u_bias)
    c = bez(P, u)
    d = draw(_direction())
    off = _perp(d, draw(_direction())) * draw(_f(0.0, 1.5)) * max(radius_at(seg, u), 1e-4)
    o = c + off - d * 3.0
    return seg, _ray(o, d)


@st.composite
def degenerate_case(draw):
    kind = draw(st.sampled_from(["ball", "collinear", "cusp", "p0p1", "p2p3", "zero_tip"]))
    if kind == "ball":
        c = np.array(draw(_vec))
        P = np.array([c] * 4)
        R = draw(_radii(0.1, 0.5))
    elif kind == "collinear":
        # exactly collinear (dyadic values, so no rounding): a segment that is
        # only nearly straight and folds back has p' ~ 1e-17 at the fold, where
        # its normal discs fan out into a ball, a different (and absurdly
        # ill-conditioned) case
        a = _dyadic(np.array(draw(_vec)))
        e = np.array(draw(st.sampled_from([(1, 0, 0), (0, 1, 0), (0.5, -0.25, 0.75), (0.75, 0.5, 0.5)])), float)
        s = [float(_dyadic(draw(_f(-1, 2)))) for _ in range(4)]
        if draw(st.booleans()):
            s = sorted(s)
        P = np.array([a + e * x for x in s])
        R = draw(_radii(0.05, 0.3))
    elif kind == "cusp":
        # exact cusp (dyadic values): p'(1/2) = 0 exactly, see "collinear"
        A, C = _dyadic(np.array(draw(_vec))), _dyadic(np.array(draw(_vec)))
        B = -(A + C) / 2.0                       # p'(1/2) = 0
        P0 = _dyadic(np.array(draw(_vec)))
        P = np.array([P0, P0 + A, P0 + A + B, P0 + A + B + C])
        R = draw(_radii(0.02, 0.2))
    elif kind in ("p0p1", "p2p3"):
        P = draw(_polygon())
        if kind == "p0p1":
            P[1] = P[0]
        else:
            P[2] = P[3]
        R = draw(_radii(0.02, 0.3))
    else:
        P = draw(_polygon())
        R = draw(_radii(0.02, 0.3)).copy()
        if draw(st.booleans()):
            R[0] = 0.0
        else:
            R[3] = 0.0
    seg = _seg(P, R)
    return seg, draw(_aimed_ray(seg))


@st.composite
def u_shaped_case(draw):
    """A U: one ray crosses both arms (several intervals)."""
    base = np.array([[-1.0, 1.0, 0.0], [-1.0, -1.2, 0.0], [1.0, -1.2, 0.0], [1.0, 1.0, 0.0]])
    P = base + np.array([draw(_vec) for _ in range(4)]) * 0.1
    seg = _seg(P, draw(_radii(0.05, 0.25)))
    y = draw(_f(-0.6, 0.9))
    z = draw(_f(-0.2, 0.2))
    d = _unit(np.array([1.0, draw(_f(-0.1, 0.1)), draw(_f(-0.1, 0.1))]))
    if draw(st.booleans()):
        d = -d
    o = np.array([0.0, y, z]) - d * draw(_f(2.0, 4.0))
    return seg, _ray(o, d * draw(st.sampled_from([1.0, 3.0])))


@st.composite
def secondary_case(draw):
    """Origin on/near the surface, tmin small positive (a bounce ray)."""
    seg, ray = draw(st.one_of(random_case(), thick_case(), u_shaped_case()))
    how = draw(st.sampled_from(["hit", "hit", "rim"]))
    o = None
    if how == "hit":
        # origin = a previous hit point (exact hit, rounded to float64)
        import reference
        solid = draw(st.sampled_from(["round", "disc"]))
        c = reference.first_crossing(seg, ray, solid)
        if c is not None:
            o = ray[:3] + float(c.t) * ray[4:7]
    if o is None:
        u = draw(_f(0.0, 1.0))
        tng = bez_d(seg[:, :3], u)
        n = _perp(tng, draw(_direction()))
        o = bez(seg[:, :3], u) + n * radius_at(seg, u)
    d = draw(_direction())
    scale = max(np.ptp(seg[:, :3], axis=0).max(), seg[:, 3].max(), 1e-6)
    tmin = draw(st.sampled_from([0.0, 1e-12, 1e-9, 1e-6, 1e-4])) * scale
    return seg, _ray(o, d, tmin=tmin)


@st.composite
def clipping_case(draw):
    """tmin > 0 and/or finite tmax cutting through the crossings."""
    seg, ray = draw(st.one_of(random_case(), u_shaped_case(), thick_case()))
    dl = np.linalg.norm(ray[4:7])
    L = np.linalg.norm(ray[:3] - seg[0, :3]) / dl
    tmin = draw(_f(-0.5, 1.5)) * L
    tmax = tmin + draw(_f(0.0, 2.0)) * L if draw(st.booleans()) else INF
    ray = ray.copy()
    ray[3], ray[7] = tmin, tmax
    return seg, ray


@st.composite
def near_fanned_case(draw):
    """An end tangent 1e-12..1e-5 of the segment's span (a near-fanned end: the discs next to it
    turn through a large angle within a sliver of u), the ray through or near the end ball, most
    often nearly in the end disc's plane and close to the end point."""
    P = draw(_polygon())
    end = draw(st.sampled_from([0, 3]))
    span = max(np.linalg.norm(P[2] - P[1]), np.linalg.norm(P[3] - P[0]), 0.1)
    T = draw(_direction())
    P[1 if end == 0 else 2] = P[end] + T * (10.0 ** draw(_f(-12.0, -5.0)) * span)
    R = draw(_radii(0.05, 0.5))
    seg = _seg(P, R)
    r = float(R[end])
    if draw(st.booleans()):
        tilt = draw(st.sampled_from([0.0, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3])) * draw(_f(-1.0, 1.0))
        d = _unit(_perp(T, draw(_direction())) + tilt * T)
    else:
        d = draw(_direction())
    lift = draw(st.sampled_from([0.0, 1e-9, 1e-7, 1e-5, 1e-3])) * draw(_f(-1.0, 1.0))
    off = _perp(d, draw(_direction())) * draw(_f(0.0, 1.3)) * r + _unit(T) * lift * r
    o = P[end] + off - d * draw(_f(2.0, 4.0))
    return seg, _ray(o, d)


STRATEGIES = {
    "random": random_case(),
    "grazing": grazing_case(),
    "thin": thin_case(),
    "far": far_case(),
    "curly": curly_case(),
    "thick": thick_case(),
    "end_on": end_on_case(),
    "tapered": tapered_case(),
    "degenerate": degenerate_case(),
    "u_shaped": u_shaped_case(),
    "secondary": secondary_case(),
    "clipping": clipping_case(),
    "near_fanned": near_fanned_case(),
}
