"""hairline.Scene and `hairline trace`: the BVH against brute force, known answers, validation.

Brute force comes in two kinds: the scene's own reference mode (every segment of every strand
solved and merged, no BVH), and, for closed solids, an independent one built here from
intersect_pairs on every (ray, segment) pair, merged per strand in numpy.
"""

import os
import subprocess
import sys

import numpy as np
import pytest

import hairline
from hairline.cli import main as cli_main

BANGS = "/work/shared/data/bangs_100.hair"
CONFIGS = [("round", "closed"), ("disc", "closed"), ("disc", "open")]
GAP_RADIUS = 1e-9  # scene.hpp scene_knobs::kJointGapRadius
GAP_ULPS = 64.0  # scene_knobs::kJointGapUlps


# --------------------------------------------------------------------------- #
# helpers
# --------------------------------------------------------------------------- #


def ray(o, d, tmin=0.0, tmax=np.inf):
    return np.array([o[0], o[1], o[2], tmin, d[0], d[1], d[2], tmax], dtype=np.float64)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def bezier(c, u):
    """Points (x, y, z, r) of segments c (N, 4, 4) at u (N,)."""
    b = np.stack([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3], axis=-1)
    return np.einsum("nk,nkj->nj", b, c)


def random_strands(rng, n_strands, basis="catmull_rom", spread=2.0):
    """Random-walk strands (points, radii, offsets), radii tapering linearly."""
    pts, rad, offsets = [], [], [0]
    for _ in range(n_strands):
        nv = int(rng.integers(4, 10)) if basis != "bezier" else 3 * int(rng.integers(2, 5)) + 1
        p = rng.uniform(-spread, spread, 3)
        d = unit(rng.normal(size=3))
        r0 = rng.uniform(0.03, 0.1)
        for k in range(nv):
            pts.append(p.copy())
            rad.append(r0 * (1 - 0.6 * k / (nv - 1)))
            d = unit(d + 0.5 * rng.normal(size=3))
            p = p + rng.uniform(0.3, 0.5) * d
        offsets.append(len(pts))
    return np.array(pts), np.array(rad), np.array(offsets)


def ray_mix(rng, scene, n):
    """Aimed at the solids (hits and near misses), random, from inside a strand, secondary rays
    from hit points (into the strand and away from it), and clipped [tmin, tmax] ranges."""
    c = scene.curves
    lo, hi = scene.bounds
    diag = float(np.linalg.norm(hi - lo))
    k = n // 6

    def aimed(m, spread):
        i = rng.integers(0, len(c), m)
        q = bezier(c[i], rng.random(m))
        target = q[:, :3] + spread * q[:, 3:] * unit(rng.normal(size=(m, 3))) * rng.random((m, 1))
        d = unit(rng.normal(size=(m, 3))) * rng.uniform(0.5, 2.5, (m, 1))
        snap = rng.random(m) < 0.1  # axis-aligned directions: zero components in the slab tests
        d[snap] = np.eye(3)[rng.integers(0, 3, snap.sum())] * rng.choice([-1.0, 1.0], (snap.sum(), 1))
        o = target - diag * d / np.linalg.norm(d, axis=1, keepdims=True)
        return np.concatenate([o, np.zeros((m, 1)), d, np.full((m, 1), np.inf)], axis=1)

    parts = [aimed(2 * k, 1.5)]
    o = lo + (hi - lo) * rng.random((k, 3))
    parts.append(np.concatenate([o, np.zeros((k, 1)), rng.normal(size=(k, 3)), np.full((k, 1), np.inf)], axis=1))
    i = rng.integers(0, len(c), k)
    q = bezier(c[i], rng.random(k))
    o = q[:, :3] + 0.5 * q[:, 3:] * rng.random((k, 1)) * unit(rng.normal(size=(k, 3)))
    parts.append(np.concatenate([o, np.zeros((k, 1)), rng.normal(size=(k, 3)), np.full((k, 1), np.inf)], axis=1))
    a = aimed(2 * k, 0.9)
    h = scene.intersect(a)
    a, h_t, h_n = a[h.hit], h.t[h.hit], h.normal[h.hit]
    p = a[:, :3] + h_t[:, None] * a[:, 4:7]
    d = a[:, 4:7].copy()
    away = rng.random(len(d)) < 0.5
    d[away] -= 2 * np.sum(d[away] * h_n[away], axis=1, keepdims=True) * h_n[away]
    parts.append(np.concatenate([p, np.zeros((len(p), 1)), d, np.full((len(p), 1), np.inf)], axis=1))
    a = aimed(n - sum(len(x) for x in parts), 1.2)
    t_mid = diag / np.linalg.norm(a[:, 4:7], axis=1)
    a[:, 3] = t_mid * rng.uniform(0.5, 1.5, len(a))
    a[:, 7] = a[:, 3] + t_mid * rng.random(len(a))
    parts.append(a)
    return np.concatenate(parts)


def close(a, b, rel=1e-12):
    a, b = np.asarray(a), np.asarray(b)
    both_inf = np.isinf(a) & np.isinf(b) & (np.sign(a) == np.sign(b))
    with np.errstate(invalid="ignore"):
        return both_inf | (np.abs(a - b) <= rel * np.maximum(np.abs(a), np.abs(b)))


def check_against_reference(scene, rays):
    """Every query of the scene (BVH) equals its reference mode (no BVH), ray by ray."""
    h = scene.intersect(rays)
    r = scene.intersect(rays, reference=True)
    assert close(h.t, r.t).all(), np.flatnonzero(~close(h.t, r.t))[:10]
    # The same segment unless two crossings tie (a shared joint ball).
    diff = np.flatnonzero(h.segment != r.segment)
    for i in diff:
        assert h.t[i] == r.t[i], (i, h.t[i], r.t[i])
        assert h.strand[i] == r.strand[i]
    assert len(diff) <= max(2, len(rays) // 200)
    assert np.array_equal(h.entering, r.entering)
    assert np.array_equal(scene.occluded(rays), scene.occluded(rays, reference=True))
    a = scene.intersect_all(rays)
    b = scene.intersect_all(rays, reference=True)
    assert np.array_equal(a.offsets, b.offsets)
    assert close(a.t, b.t).all()
    assert np.array_equal(a.entering, b.entering)
    assert np.array_equal(a.strand, b.strand)
    # Consistency between the queries: all crossings start with the first hit; a hit occludes.
    first_of_all = np.full(len(rays), np.inf)
    has = a.counts > 0
    first_of_all[has] = a.t[a.offsets[:-1][has]]
    assert np.array_equal(first_of_all, h.t)
    assert scene.occluded(rays)[h.hit].all()
    # Crossings alternate per strand (with closed caps: entries and exits).
    return h


# --------------------------------------------------------------------------- #
# BVH against brute force
# --------------------------------------------------------------------------- #


@pytest.fixture(scope="module")
def random_scene_data():
    rng = np.random.default_rng(2024)
    return random_strands(rng, 40)


@pytest.mark.parametrize("solid,caps", CONFIGS)
def test_random_scene_matches_reference(random_scene_data, solid, caps):
    pts, rad, off = random_scene_data
    sc = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid=solid, caps=caps)
    rays = ray_mix(np.random.default_rng(1), sc, 5000)
    h = check_against_reference(sc, rays)
    assert 1000 < h.hit.sum() < 4500


def open_end_rays(rng, c, strand, n):
    """Rays through the end faces of short strands: aimed at a strand's first or last point from
    near its end tangent (into the tube through the open face, or out through it), some starting
    inside next to the end, some clipped to end inside."""
    first = np.flatnonzero(np.r_[True, strand[1:] != strand[:-1]])
    last = np.r_[first[1:], len(strand)] - 1
    pick = rng.integers(0, len(first), n)
    at_start = rng.random(n) < 0.5
    seg = np.where(at_start, first[pick], last[pick])
    cs = c[seg]
    end = np.where(at_start[:, None], cs[:, 0, :3], cs[:, 3, :3])
    tangent = np.where(at_start[:, None], cs[:, 1, :3] - cs[:, 0, :3], cs[:, 3, :3] - cs[:, 2, :3])
    outward = unit(np.where(at_start[:, None], -tangent, tangent))
    r = np.where(at_start, cs[:, 0, 3], cs[:, 3, 3])[:, None]
    # Through the face at up to 1.3 r from its centre, within ~35 degrees of the axis.
    target = end + 1.3 * r * rng.random((n, 1)) * unit(rng.normal(size=(n, 3)))
    d = unit(-outward + 0.6 * rng.normal(size=(n, 3)) * rng.random((n, 1)))
    flip = rng.random(n) < 0.3  # from inside the tube out through the face
    d[flip] = -d[flip]
    back = np.where(flip[:, None], 0.5 * r, 4.0 * r + 1.0)
    o = target - back * d
    tmin = np.zeros(n)
    tmax = np.where(rng.random(n) < 0.2, (back[:, 0] + 2.0 * r[:, 0]), np.inf)
    return np.concatenate([o, tmin[:, None], d, tmax[:, None]], axis=1)


@pytest.mark.parametrize("segments_per_strand", [1, 2, 3])
def test_open_strand_ends_match_reference(segments_per_strand):
    """Short strands (every segment next to an open end) and rays through those ends: a ray that
    enters through an open face is inside the strand without crossing its surface there, so the
    scene must merge such a strand rather than take the first entry of its segments."""
    rng = np.random.default_rng(11 + segments_per_strand)
    pts, rad, off = random_strands(rng, 60, "bezier")
    keep = 3 * segments_per_strand + 1
    pts = np.concatenate([pts[a:a + keep] for a in off[:-1]])
    rad = np.concatenate([rad[a:a + keep] for a in off[:-1]])
    off = np.arange(0, len(pts) + 1, keep)
    sc = hairline.Scene.from_strands(pts, rad, off, "bezier", solid="disc", caps="open")
    strand = hairline.strands_to_segments(pts, rad, off, "bezier").strand_of_segment
    rays = np.concatenate([open_end_rays(rng, sc.curves, strand, 3000), ray_mix(rng, sc, 600)])
    h = check_against_reference(sc, rays)
    # The rays do meet the open faces: some enter the tube there and are first seen leaving it.
    assert h.hit.sum() > 1000 and (h.hit & ~h.entering).sum() > 100


@pytest.mark.parametrize("basis", ["linear", "bezier", "bspline"])
def test_other_bases_match_reference(basis):
    rng = np.random.default_rng(7)
    pts, rad, off = random_strands(rng, 25, basis)
    for solid, caps in CONFIGS:
        sc = hairline.Scene.from_strands(pts, rad, off, basis, solid=solid, caps=caps)
        check_against_reference(sc, ray_mix(rng, sc, 1500))


@pytest.mark.parametrize("solid,caps", CONFIGS)
def test_real_file_matches_reference(solid, caps):
    if not os.path.exists(BANGS):
        pytest.skip("bangs_100.hair not available")
    sc = hairline.Scene.load(BANGS, solid=solid, caps=caps)  # HAIR: catmull_rom by default
    assert sc.n_segments == 1065 and sc.n_strands == 100
    rays = ray_mix(np.random.default_rng(3), sc, 4000)
    h = check_against_reference(sc, rays)
    assert h.hit.sum() > 1000


def independent_crossings(curves, strand, rays, solid):
    """Per ray, the sorted strand crossings of a closed scene, from intersect_pairs on every
    (ray, segment) pair: each segment's crossings in [tmin, tmax] -> intervals (open-ended where
    the ray starts or ends inside) -> merged per strand with the joint gap -> the ends at or after
    tmin + gap(tmin)."""
    m, n = len(rays), len(curves)
    res = hairline.intersect_pairs(np.repeat(curves[None], m, 0).reshape(-1, 4, 4), np.repeat(rays, n, 0),
                                   solid=solid, query="all")
    dlen = np.linalg.norm(rays[:, 4:7], axis=1)
    runs = np.flatnonzero(np.r_[True, strand[1:] != strand[:-1], True])
    out = []
    for i in range(m):
        tmin = rays[i, 3]
        xs = []
        for a, b in zip(runs[:-1], runs[1:]):
            rd = curves[a:b, :, 3].max() / dlen[i]
            od = np.abs(rays[i, :3]).max() / dlen[i]
            eps = np.finfo(float).eps

            def gap(t, rd=rd, od=od):
                return max(GAP_RADIUS * rd, GAP_ULPS * eps * (abs(t) + od)) if np.isfinite(t) else GAP_RADIUS * rd

            iv = []
            for j in range(a, b):
                h = res.crossings_of(i * n + j)
                t, e = list(h.t), list(h.entering)
                if t and not e[0]:
                    t.insert(0, -np.inf)
                    e.insert(0, True)
                if t and e[-1]:
                    t.append(np.inf)
                iv += list(zip(t[0::2], t[1::2]))
            iv.sort(key=lambda x: x[0])
            merged = []
            for lo_, hi_ in iv:
                if merged and lo_ <= merged[-1][1] + gap(merged[-1][1]):
                    merged[-1][1] = max(merged[-1][1], hi_)
                else:
                    merged.append([lo_, hi_])
            t0 = tmin + gap(tmin)
            xs += [t for pair in merged for t in pair if np.isfinite(t) and t >= t0]
        out.append(sorted(xs))
    return out


@pytest.mark.parametrize("solid,far", [("round", False), ("disc", False), ("round", True), ("disc", True)])
def test_closed_scene_matches_independent_brute_force(solid, far):
    rng = np.random.default_rng(11)
    pts, rad, off = random_strands(rng, 12, spread=1.0)
    if far:  # thin hair 10^4 from the origin: exact there too (SOLIDS.md)
        pts = pts + np.array([1.0e4, -3.0e4, 2.0e4])
        rad = rad * 0.02
    sc = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid=solid)
    seg = hairline.strands_to_segments(pts, rad, off, "catmull_rom")
    rays = ray_mix(rng, sc, 600)
    want = independent_crossings(seg.segments, seg.strand_of_segment, rays, solid)
    h = sc.intersect(rays)
    a = sc.intersect_all(rays)
    occ = sc.occluded(rays)
    for i, w in enumerate(want):
        got = a.t[a.offsets[i]:a.offsets[i + 1]]
        assert len(got) == len(w), (i, got, w)
        assert close(got, w).all(), (i, got, w)
        assert close(h.t[i], w[0] if w else np.inf), (i, h.t[i], w)
        if w:
            assert occ[i]
    assert sum(1 for w in want if w) > 100


# --------------------------------------------------------------------------- #
# known answers
# --------------------------------------------------------------------------- #


def straight_strand(n=5, r=0.1):
    """A straight strand along x from 0 to n, one segment per unit, constant radius."""
    c = np.zeros((n, 4, 4))
    for k in range(n):
        c[k, :, 0] = k + np.arange(4) / 3.0
        c[k, :, 3] = r
    return c


@pytest.mark.parametrize("solid", ["round", "disc"])
def test_ray_along_a_straight_strand_has_one_entry_and_one_exit(solid):
    c = straight_strand()
    sc = hairline.Scene(c, solid=solid, strand=np.zeros(5, dtype=int))
    rays = np.stack([ray((-1, y, 0), (1, 0, 0)) for y in (0.0, 0.04, -0.08)] + [ray((6, 0.02, 0), (-2, 0, 0))])
    a = sc.intersect_all(rays)
    assert a.counts.tolist() == [2, 2, 2, 2]
    assert a.entering.tolist() == [True, False] * 4
    assert a.segment.tolist() == [0, 4] * 3 + [4, 0]
    assert (a.strand == 0).all()
    for i, y in enumerate((0.0, 0.04, -0.08)):
        cap = np.sqrt(0.01 - y * y) if solid == "round" else 0.0
        assert a.t[2 * i] == pytest.approx(1 - cap, abs=1e-9)
        assert a.t[2 * i + 1] == pytest.approx(6 + cap, abs=1e-9)
    # Without merging, the segments would give 2 crossings each.
    per_segment = hairline.Scene(c, solid=solid).intersect_all(rays)
    assert per_segment.counts.tolist() == [10, 10, 10, 10]


@pytest.mark.parametrize("solid,caps", CONFIGS)
def test_secondary_ray_from_the_surface_gets_the_exit(solid, caps):
    sc = hairline.Scene(straight_strand(4), solid=solid, caps=caps, strand=[7, 7, 7, 7])
    xs = np.array([0.4, 1.0, 2.0, 2.75])  # 1.0 and 2.0: at joints
    primary = np.stack([ray((x, 0.05, 3), (0.1, -0.02, -1)) for x in xs])
    h = sc.intersect(primary)
    assert h.hit.all() and h.entering.all() and (h.strand == 7).all()
    p = primary[:, :3] + h.t[:, None] * primary[:, 4:7]
    into = primary.copy()
    into[:, :3] = p
    e = sc.intersect(into)
    assert e.hit.all() and not e.entering.any()
    full = sc.intersect_all(primary)
    assert full.counts.tolist() == [2, 2, 2, 2]
    assert e.t == pytest.approx(full.t[1::2] - h.t, abs=1e-9)
    away = into.copy()
    d = primary[:, 4:7]
    away[:, 4:7] = d - 2 * np.sum(d * h.normal, axis=1, keepdims=True) * h.normal
    assert not sc.intersect(away).hit.any()
    assert not sc.occluded(away).any()
    assert (sc.intersect_all(away).counts == 0).all()


def test_each_segment_its_own_strand_by_default_matches_pairs():
    rng = np.random.default_rng(5)
    pts, rad, off = random_strands(rng, 8)
    seg = hairline.strands_to_segments(pts, rad, off, "catmull_rom").segments
    sc = hairline.Scene(seg)
    assert sc.n_strands == sc.n_segments == len(seg)
    rays = ray_mix(rng, sc, 300)
    rays = rays[np.isinf(rays[:, 7]) & (rays[:, 3] == 0)]
    h = sc.intersect(rays)
    m, n = len(rays), len(seg)
    pairs = hairline.intersect_pairs(np.repeat(seg[None], m, 0).reshape(-1, 4, 4), np.repeat(rays, n, 0))
    t = pairs.t.reshape(m, n)
    # Rays starting on a surface skip it in the scene (and may exit instead); compare the others.
    outside = np.min(np.where(pairs.entering.reshape(m, n), t, np.inf), axis=1) <= np.min(t, axis=1)
    outside &= t.min(axis=1) > 1e-6
    assert outside.sum() > 50
    assert close(h.t[outside], t.min(axis=1)[outside]).all()
    hit = outside & np.isfinite(h.t)
    assert (h.segment[hit] == np.argmin(t, axis=1)[hit]).all()
    assert (h.strand[hit] == h.segment[hit]).all()


def test_results_do_not_depend_on_threads(random_scene_data):
    pts, rad, off = random_scene_data
    for solid, caps in CONFIGS:
        sc = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid=solid, caps=caps, threads=1)
        rays = ray_mix(np.random.default_rng(8), sc, 3000)
        ref = sc.intersect(rays, threads=1)
        for th in (None, 0, 2, 3):
            h = sc.intersect(rays, threads=th)
            for f in ("t", "u", "v", "normal", "segment", "strand", "entering"):
                assert np.array_equal(getattr(h, f), getattr(ref, f), equal_nan=f in ("u", "v", "normal")), (th, f)
        assert np.array_equal(sc.occluded(rays, threads=1), sc.occluded(rays, threads=3))
        a, b = sc.intersect_all(rays, threads=1), sc.intersect_all(rays, threads=0)
        for f in ("offsets", "t", "segment", "strand", "entering", "normal"):
            assert np.array_equal(getattr(a, f), getattr(b, f)), f
        # A scene built on one thread is the same as one built on all of them.
        sc2 = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid=solid, caps=caps)
        assert sc2.memory_bytes == sc.memory_bytes
        assert np.array_equal(sc2.intersect(rays).t, ref.t)


@pytest.mark.parametrize("k", [-40, -9, 7, 40])
def test_a_scene_scaled_by_a_power_of_two_gives_the_scaled_hits(random_scene_data, k):
    # Scaling points, radii, origins and ranges by 2^k is exact, and so must be every answer of the
    # scene's (the strands' conversion, the float boxes and the walk as well as the solvers): the
    # same hits bit for bit, t times 2^k (test_exact.py checks the solvers alone on every strategy).
    pts, rad, off = random_scene_data
    for solid, caps in CONFIGS:
        sc = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid=solid, caps=caps)
        big = hairline.Scene.from_strands(np.ldexp(pts, k), np.ldexp(rad, k), off, "catmull_rom", solid=solid, caps=caps)
        rays = ray_mix(np.random.default_rng(9), sc, 2000)
        scaled = rays.copy()
        scaled[:, [0, 1, 2, 3, 7]] = np.ldexp(scaled[:, [0, 1, 2, 3, 7]], k)
        h, hk = sc.intersect(rays), big.intersect(scaled)
        assert 200 < np.isfinite(h.t).sum()
        assert np.array_equal(np.ldexp(h.t, k), hk.t), (solid, caps)
        for f in ("u", "v", "normal", "segment", "strand", "entering"):
            assert np.array_equal(getattr(h, f), getattr(hk, f), equal_nan=f in ("u", "v", "normal")), (solid, caps, f)
        assert np.array_equal(sc.occluded(rays), big.occluded(scaled))
        a, b = sc.intersect_all(rays[::4]), big.intersect_all(scaled[::4])
        assert np.array_equal(np.ldexp(a.t, k), b.t)
        for f in ("offsets", "segment", "entering", "normal"):
            assert np.array_equal(getattr(a, f), getattr(b, f)), f


def _same(a, b):
    """Tuples of arrays (what the compiled cores return), equal bit for bit, NaN where NaN."""
    a = a if isinstance(a, tuple) else (a,)
    b = b if isinstance(b, tuple) else (b,)
    assert len(a) == len(b)
    for x, y in zip(a, b):
        x, y = np.asarray(x), np.asarray(y)
        assert x.dtype == y.dtype and x.shape == y.shape
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64 if x.itemsize == 8 else np.uint32),
                                  y.view(np.uint64 if y.itemsize == 8 else np.uint32))
        else:
            assert np.array_equal(x, y)


def test_the_avx2_core_answers_as_the_portable_one(random_scene_data):
    """hairline imports _core_avx2 where the CPU has AVX2 and FMA (its scene batches trace ray
    packets); it must give the portable core's answers, bit for bit."""
    import importlib

    portable = importlib.import_module("hairline._core")
    if not portable.cpu_has_avx2_fma():
        pytest.skip("this CPU does not run AVX2 and FMA code")
    avx2 = pytest.importorskip("hairline._core_avx2", reason="built without the AVX2 module")
    assert (portable.isa, avx2.isa) == ("portable", "avx2")
    assert hairline.ISA == ("portable" if os.environ.get("HAIRLINE_ISA") == "portable" else "avx2")
    pts, rad, off = random_scene_data
    seg = hairline.strands_to_segments(pts, rad, off, "catmull_rom")
    curves = np.ascontiguousarray(seg.segments, dtype=np.float64)
    ids = np.ascontiguousarray(seg.strand_of_segment, dtype=np.int32)
    from hairline import camera

    picture, _ = camera.framing_rays(curves, (0.3, -1.0, 0.4), 48, 40)  # neighbours: full packets
    for solid, caps in CONFIGS:
        a, b = portable.Scene(curves, solid, caps, ids, 0), avx2.Scene(curves, solid, caps, ids, 0)
        assert a.memory_bytes == b.memory_bytes and a.node_count == b.node_count
        rays = np.ascontiguousarray(np.concatenate([ray_mix(np.random.default_rng(9), hairline.Scene(curves, solid, caps, ids), 3000), picture]))
        hits = a.intersect(rays, 0, False)
        assert np.isfinite(hits[0]).sum() > len(rays) // 10
        _same(hits, b.intersect(rays, 0, False))
        _same(a.occluded(rays, 0, False), b.occluded(rays, 0, False))
        _same(a.intersect_all(rays, 0, False), b.intersect_all(rays, 0, False))
        for query in ("first", "any", "all"):
            pair_rays = rays[: len(curves)]
            _same(portable.intersect_pairs(curves, pair_rays, solid, caps, query),
                  avx2.intersect_pairs(curves, pair_rays, solid, caps, query))


def test_isa_can_be_forced_and_is_checked():
    code = "import hairline; print(hairline.ISA)"
    env = dict(os.environ, HAIRLINE_ISA="portable")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "portable"
    env["HAIRLINE_ISA"] = "sse9"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode != 0 and "HAIRLINE_ISA='sse9': expected auto, portable or avx2" in out.stderr


def test_miss_values_and_result_types():
    sc = hairline.Scene(straight_strand(2))
    h = sc.intersect(np.stack([ray((0.5, 0, 5), (0, 0, -1)), ray((5, 5, 5), (0, 0, -1))]))
    assert isinstance(h, hairline.SceneHits) and len(h) == 2
    assert h.t[0] == pytest.approx(4.9, abs=1e-12) and h.u[0] == pytest.approx(0.5, abs=1e-6)
    assert h.normal[0] == pytest.approx([0, 0, 1], abs=1e-6)
    assert h.t[1] == np.inf and h.segment[1] == -1 and h.strand[1] == -1 and not h.entering[1]
    assert np.isnan(h.u[1]) and np.isnan(h.v[1]) and np.isnan(h.normal[1]).all()
    assert h.segment.dtype == np.int32 and h.strand.dtype == np.int32 and h.t.dtype == np.float64
    a = sc.intersect_all(np.stack([ray((0.5, 0, 5), (0, 0, -1))] * 3))
    assert isinstance(a, hairline.SceneCrossings) and len(a) == 3 and a.counts.tolist() == [2, 2, 2]
    x = a.crossings_of(-1)
    assert isinstance(x, hairline.SceneHits) and x.t == pytest.approx([4.9, 5.1], abs=1e-12)
    with pytest.raises(IndexError):
        a.crossings_of(3)
    o = sc.occluded(np.stack([ray((0.5, 0, 5), (0, 0, -1)), ray((0.5, 0, 5), (0, 0, -1), tmax=4.0)]))
    assert o.dtype == bool and o.tolist() == [True, False]
    empty = sc.intersect(np.zeros((0, 8)))
    assert len(empty) == 0


def test_properties():
    rng = np.random.default_rng(9)
    pts, rad, off = random_strands(rng, 10)
    sc = hairline.Scene.from_strands(pts, rad, off, "catmull_rom", solid="disc", caps="open")
    seg = hairline.strands_to_segments(pts, rad, off, "catmull_rom").segments
    assert sc.n_segments == len(seg) and sc.n_strands == 10
    assert sc.solid == "disc" and sc.caps == "open"
    assert 128 < sc.bytes_per_segment < 1000
    assert sc.memory_bytes == pytest.approx(sc.bytes_per_segment * sc.n_segments)
    assert sc.build_ms >= 0
    b = sc.bounds
    assert b.shape == (2, 3)
    r = seg[:, :, 3].max(axis=1, keepdims=True)
    assert (b[0] <= (seg[:, :, :3].min(axis=1) - r).min(axis=0)).all()
    assert (b[1] >= (seg[:, :, :3].max(axis=1) + r).max(axis=0)).all()
    assert np.array_equal(sc.curves, seg)
    assert "Scene(" in repr(sc) and "bytes/segment" in repr(sc)
    assert np.isnan(hairline.Scene(np.zeros((0, 4, 4))).bounds).all()


def test_load_and_basis(tmp_path):
    rng = np.random.default_rng(2)
    pts, rad, off = random_strands(rng, 6)
    s = hairline.io.Strands(pts, rad, off, "bspline")
    path = tmp_path / "s.npz"
    hairline.io.save_npz(path, s)
    a = hairline.Scene.load(path, solid="disc")
    b = hairline.Scene.from_strands(s, solid="disc")
    assert a.n_segments == b.n_segments == sum(np.diff(off) - 3)
    assert np.array_equal(a.curves, b.curves)
    with pytest.raises(ValueError, match="stores its own basis"):
        hairline.Scene.load(path, basis="linear")
    if os.path.exists(BANGS):
        lin = hairline.Scene.load(BANGS, basis="linear")
        cr = hairline.Scene.load(BANGS)
        assert lin.n_segments == cr.n_segments == 1065
        assert not np.array_equal(lin.curves, cr.curves)
    with pytest.raises(ValueError, match="basis"):
        hairline.Scene.load(BANGS, basis="nurbs")
    with pytest.raises(ValueError, match="extension"):
        hairline.Scene.load(tmp_path / "x.obj")


# --------------------------------------------------------------------------- #
# validation
# --------------------------------------------------------------------------- #


def test_bad_rays_raise_naming_the_row():
    sc = hairline.Scene(straight_strand(2))
    good = np.stack([ray((0.5, 0, 5), (0, 0, -1))] * 5)
    cases = [
        (3, lambda r: r.__setitem__((3, 3), np.nan), r"rays\[3\]: tmin"),
        (1, lambda r: r[1, 4:7].__setitem__(slice(None), 0.0), r"rays\[1\]: the ray direction"),
        (4, lambda r: r.__setitem__((4, 0), np.inf), r"rays\[4\]: the ray origin"),
        (2, lambda r: r.__setitem__((2, 7), 1.0) or r.__setitem__((2, 3), 2.0), r"rays\[2\]: tmin"),
    ]
    for _, mutate, pattern in cases:
        r = good.copy()
        mutate(r)
        for fn in (sc.intersect, sc.occluded, sc.intersect_all):
            with pytest.raises(ValueError, match=pattern):
                fn(r)
    with pytest.raises(ValueError, match=r"rays must have shape \(N, 8\)"):
        sc.intersect(np.zeros((3, 7)))
    with pytest.raises(ValueError, match="real numbers"):
        sc.intersect(np.array([["a"] * 8]))
    with pytest.raises(ValueError, match="threads"):
        sc.intersect(good, threads=-1)
    with pytest.raises(ValueError, match="threads"):
        sc.intersect(good, threads=1.5)


def test_bad_scene_arguments():
    c = straight_strand(3)
    bad = c.copy()
    bad[1, 2, 1] = np.nan
    with pytest.raises(ValueError, match=r"curves\[1\]"):
        hairline.Scene(bad)
    bad = c.copy()
    bad[2, :, 3] = -0.1
    with pytest.raises(ValueError, match=r"curves\[2\]: the radius"):
        hairline.Scene(bad)
    with pytest.raises(ValueError, match=r"strand\[2\] = 0.*not consecutive"):
        hairline.Scene(c, strand=[0, 1, 0])
    with pytest.raises(ValueError, match=r"strand must have shape \(3,\)"):
        hairline.Scene(c, strand=[0, 1])
    with pytest.raises(ValueError, match="int32"):
        hairline.Scene(c, strand=[0, 1, 2**40])
    with pytest.raises(ValueError, match="disc solid only"):
        hairline.Scene(c, solid="round", caps="open")
    with pytest.raises(ValueError, match="solid"):
        hairline.Scene(c, solid="tube")
    with pytest.raises(ValueError, match="caps"):
        hairline.Scene(c, solid="disc", caps="half")
    with pytest.raises(ValueError, match=r"\(N, 4, 4\)"):
        hairline.Scene(c.reshape(3, 16))
    with pytest.raises(ValueError, match="strand 1"):  # strands_to_segments names the strand
        hairline.Scene.from_strands(np.zeros((5, 3)), np.ones(5), [0, 4, 5], "catmull_rom")


# --------------------------------------------------------------------------- #
# command line
# --------------------------------------------------------------------------- #


@pytest.fixture
def trace_files(tmp_path):
    rng = np.random.default_rng(4)
    pts, rad, off = random_strands(rng, 10)
    s = hairline.io.Strands(pts, rad, off, "catmull_rom")
    hairline.io.save_npz(tmp_path / "scene.npz", s)
    sc = hairline.Scene.from_strands(s, solid="disc")
    rays = ray_mix(rng, sc, 240)
    np.save(tmp_path / "rays.npy", rays)
    return tmp_path, sc, rays


def trace(*args):
    return cli_main(["trace", *map(str, args)])


def test_cli_trace_round_trip(trace_files, capsys):
    d, sc, rays = trace_files
    out = d / "hits.npy"
    assert trace(d / "scene.npz", d / "rays.npy", "-o", out, "--solid", "disc", "--threads", 2) == 0
    h = np.load(out)
    want = sc.intersect(rays)
    assert h.shape == (len(rays), 5) and h.dtype == np.float64
    assert np.array_equal(h[:, 0], want.t)
    assert np.array_equal(h[:, 1], want.u, equal_nan=True)
    assert np.array_equal(h[:, 2], want.segment) and np.array_equal(h[:, 3], want.strand)
    assert np.array_equal(h[:, 4], want.hit)
    assert ((h[:, 4] == 0) == (h[:, 2] == -1)).all() and (h[h[:, 4] == 0, 3] == -1).all()

    out = d / "any.npy"
    assert trace(d / "scene.npz", d / "rays.npy", "-o", out, "--solid", "disc", "--caps", "open", "--query", "any") == 0
    open_sc = hairline.Scene.from_strands(hairline.io.load(d / "scene.npz"), solid="disc", caps="open")
    assert np.array_equal(np.load(out), open_sc.occluded(rays))

    out = d / "all.npz"
    assert trace(d / "scene.npz", d / "rays.npy", "-o", out, "--solid", "disc", "--query", "all") == 0
    a = sc.intersect_all(rays)
    with np.load(out) as z:
        assert set(z.files) == {"offsets", "t", "u", "v", "segment", "strand", "normal", "entering"}
        for f in ("offsets", "t", "segment", "strand", "entering"):
            assert np.array_equal(z[f], getattr(a, f)), f
    assert not [f for f in os.listdir(d) if f.endswith(".tmp")]


def test_cli_trace_hair_file_and_basis(tmp_path):
    if not os.path.exists(BANGS):
        pytest.skip("bangs_100.hair not available")
    sc = hairline.Scene.load(BANGS, basis="linear")
    rays = ray_mix(np.random.default_rng(6), sc, 120)
    np.save(tmp_path / "rays.npy", rays)
    assert trace(BANGS, tmp_path / "rays.npy", "-o", tmp_path / "h.npy", "--basis", "linear") == 0
    assert np.array_equal(np.load(tmp_path / "h.npy")[:, 0], sc.intersect(rays).t)


@pytest.mark.parametrize(
    "case", ["missing_scene", "bad_scene", "missing_rays", "bad_row", "wrong_shape", "round_open", "threads", "no_dir"]
)
def test_cli_trace_errors(trace_files, capsys, case):
    d, _, rays = trace_files
    scene, rays_path, out = d / "scene.npz", d / "rays.npy", d / "hits.npy"
    out.write_bytes(b"keep me")  # an existing output survives a failed run untouched
    extra = []
    if case == "missing_scene":
        scene, expect = d / "nope.hair", "nope.hair"
    elif case == "bad_scene":
        (d / "bad.hair").write_bytes(b"HAIR\x00\x00")
        scene, expect = d / "bad.hair", "bad.hair"
    elif case == "missing_rays":
        rays_path, expect = d / "none.npy", "none.npy"
    elif case == "bad_row":
        r = rays.copy()
        r[5, 4:7] = 0.0
        np.save(d / "bad_rays.npy", r)
        rays_path, expect = d / "bad_rays.npy", "rays[5]"
    elif case == "wrong_shape":
        np.save(d / "flat.npy", rays[:, :7])
        rays_path, expect = d / "flat.npy", "(N, 8)"
    elif case == "round_open":
        extra, expect = ["--caps", "open"], "disc"
    elif case == "threads":
        extra, expect = ["--threads", "-2"], "threads"
    else:
        out, expect = d / "missing_dir" / "hits.npy", "missing_dir"
    assert trace(scene, rays_path, "-o", out, *extra) == 2
    err = capsys.readouterr().err
    assert err.startswith("hairline trace: error:") and expect in err, err
    assert "Traceback" not in err
    if case == "bad_row":
        assert "bad_rays.npy" in err
    if case != "no_dir":
        assert out.read_bytes() == b"keep me"
    assert not [f for f in os.listdir(d) if f.endswith(".tmp")]


def test_cli_trace_usage_and_help(capsys):
    assert trace("--help") == 0
    text = capsys.readouterr().out
    for words in ("t, u, segment, strand, hit", "offsets", ".npz", "--basis", "every strand"):
        assert words in text
    assert trace("only_one_arg") == 2
    assert "usage" in capsys.readouterr().err


def test_cli_trace_as_a_subprocess(trace_files):
    d, sc, rays = trace_files
    p = subprocess.run(
        [sys.executable, "-m", "hairline.cli", "trace", str(d / "scene.npz"), str(d / "rays.npy"), "-o",
         str(d / "s.npy")],
        capture_output=True, text=True, timeout=120,
    )
    assert p.returncode == 0, p.stderr
    assert np.array_equal(np.load(d / "s.npy")[:, 0], hairline.Scene.load(d / "scene.npz").intersect(rays).t)
