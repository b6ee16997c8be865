"""``hairline bench segment``: ns per ray-segment query for every solid, query and the slides'
sampling method, on one thread, over a fixed mix of hitting and missing rays, with each method's
misses counted against the exact answer on the same rays.

A benchmark, not a test: the machine is shared, so only numbers printed side by side in one run
compare. Every figure it prints is measured when it runs.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys

import numpy as np

import hairline

# The mix, a quarter each (kinds 0..3). Ground truth by construction for the two hit kinds: the
# ray passes through a point of disc u (inside ball u as well), so every exact method must hit.
KINDS = ("transversal hit", "grazing hit", "near miss", "far miss")


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _bezier(c: np.ndarray, u: np.ndarray):
    """Points and tangents of Bezier segments c (N,4,4) at u (N,): (N,4) xyzr, (N,3)."""
    b = np.stack([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3], axis=-1)
    db = np.stack([-3 * (1 - u) ** 2, 3 * (1 - u) * (1 - 3 * u), 3 * u * (2 - 3 * u), 3 * u**2], axis=-1)
    return np.einsum("nk,nkj->nj", b, c), np.einsum("nk,nkj->nj", db, c[:, :, :3])


def hair_segments(n: int, rng: np.random.Generator) -> np.ndarray:
    """n curved, tapered hair-like segments: length ~1, radius 0.5%..3% of it, bend up to ~40 deg."""
    start = rng.uniform(-1, 1, (n, 3))
    direction = _unit(rng.normal(size=(n, 3)))
    pts = np.empty((n, 4, 4))
    for k in range(4):
        pts[:, k, :3] = start + (k / 3.0) * direction + 0.12 * rng.normal(size=(n, 3)) * (k in (1, 2))
    r0 = np.exp(rng.uniform(np.log(0.005), np.log(0.03), n))
    taper = rng.uniform(0.3, 1.0, n)
    pts[:, :, 3] = r0[:, None] * (1 - (1 - taper)[:, None] * np.arange(4) / 3)
    return pts


def segment_mix(n: int = 20000, seed: int = 1):
    """The fixed mix: curves (n,4,4), rays (n,8), kind (n,) in 0..3 (see KINDS)."""
    rng = np.random.default_rng(seed)
    curves = hair_segments(n, rng)
    kind = np.arange(n) % 4
    u = rng.uniform(0.05, 0.95, n)
    p, tangent = _bezier(curves, u)
    centre, radius = p[:, :3], p[:, 3]
    t_hat = _unit(tangent)
    # A unit normal n_hat (perpendicular to the tangent), and a direction d perpendicular to it.
    n_hat = _unit(np.cross(t_hat, rng.normal(size=(n, 3))))
    d = _unit(rng.normal(size=(n, 3)))
    d = _unit(d - np.sum(d * n_hat, axis=1, keepdims=True) * n_hat)
    rho = np.empty(n)
    rho[kind == 0] = rng.uniform(0.0, 0.9, np.sum(kind == 0))
    rho[kind == 1] = 1.0 - 10.0 ** -rng.uniform(3, 6, np.sum(kind == 1))  # grazing: r (1 - 1e-3..1e-6)
    rho[kind == 2] = 1.0 + 10.0 ** -rng.uniform(1, 3, np.sum(kind == 2))  # near miss (may still hit elsewhere)
    rho[kind == 3] = rng.uniform(3.0, 20.0, np.sum(kind == 3))
    through = centre + (rho * radius)[:, None] * n_hat
    origin = through - rng.uniform(2.0, 6.0, n)[:, None] * d
    rays = np.concatenate([origin, np.zeros((n, 1)), d, np.full((n, 1), np.inf)], axis=1)
    return curves, rays, kind


METHODS = (
    # name, solid, caps, query, sampling params
    ("round first_hit", "round", "closed", "first", None),
    ("round any_hit", "round", "closed", "any", None),
    ("round all_crossings", "round", "closed", "all", None),
    ("disc first_hit", "disc", "closed", "first", None),
    ("disc any_hit", "disc", "closed", "any", None),
    ("disc all_crossings", "disc", "closed", "all", None),
    ("disc open first_hit", "disc", "open", "first", None),
    ("sampling N=32", "sampling", "closed", "first", dict(n=32, n1=8, levels=4, eps=0.0)),
    ("sampling N=32 eps", "sampling", "closed", "first", dict(n=32, n1=8, levels=4, eps=1e-4)),
    ("sampling N=128", "sampling", "closed", "first", dict(n=128, n1=8, levels=4, eps=0.0)),
)


def _hits(curves, rays, solid, caps, query, params):
    if solid == "sampling":
        return np.isfinite(hairline.sampling_pairs(curves, rays, **params).t)
    out = hairline.intersect_pairs(curves, rays, solid=solid, caps=caps, query=query)
    if query == "any":
        return np.asarray(out)
    if query == "all":
        return np.diff(out.offsets) > 0
    return np.isfinite(out.t)


def run_segment(n: int = 20000, seed: int = 1, repeats: int = 5) -> list[dict]:
    curves, rays, kind = segment_mix(n, seed)
    exact = {
        "round": _hits(curves, rays, "round", "closed", "first", None),
        "disc": _hits(curves, rays, "disc", "closed", "first", None),
    }
    rows = []
    for name, solid, caps, query, params in METHODS:
        p = params or {}
        ns = hairline.time_pairs(curves, rays, solid=solid, caps=caps, query=query, repeats=repeats, **p)
        hit_mask = kind <= 1  # the rays that hit by construction
        ns_hits = hairline.time_pairs(curves[hit_mask], rays[hit_mask], solid=solid, caps=caps, query=query,
                                      repeats=repeats, **p)
        ns_miss = hairline.time_pairs(curves[~hit_mask], rays[~hit_mask], solid=solid, caps=caps, query=query,
                                      repeats=repeats, **p)
        found = _hits(curves, rays, solid, caps, query, params)
        # Against the exact answer of the solid the method computes (sampling probes the disc).
        truth = exact["round" if solid == "round" else "disc"]
        if caps == "open":
            truth = _hits(curves, rays, "disc", "open", "first", None)
        rows.append(dict(
            method=name,
            ns_per_query=ns,
            ns_hitting=ns_hits,
            ns_missing=ns_miss,
            hits=int(found.sum()),
            missed=int(np.sum(truth & ~found)),
            invented=int(np.sum(found & ~truth)),
            missed_grazing=int(np.sum(truth & ~found & (kind == 1))),
            missed_by_construction=int(np.sum(hit_mask & ~found)) if caps == "closed" else None,
        ))
    return rows


def _print_table(rows, n, out=sys.stdout):
    print(f"hairline bench segment: {n} ray-segment pairs, 1 thread, {platform.processor() or platform.machine()}",
          file=out)
    print("mix: " + ", ".join(f"1/4 {k}" for k in KINDS), file=out)
    print("missed/invented: against the exact answer for the same solid on the same rays", file=out)
    hdr = f"{'method':<22}{'ns/query':>10}{'ns hit':>10}{'ns miss':>10}{'hits':>8}{'missed':>8}{'invented':>9}{'grazing missed':>16}"
    print(hdr, file=out)
    n_grazing = n // 4
    for r in rows:
        print(f"{r['method']:<22}{r['ns_per_query']:>10.1f}{r['ns_hitting']:>10.1f}{r['ns_missing']:>10.1f}"
              f"{r['hits']:>8d}{r['missed']:>8d}{r['invented']:>9d}{r['missed_grazing']:>10d} / {n_grazing}", file=out)


def main_segment(argv: list[str]) -> int:
    # `hairline bench scene ...` has options of its own (hairline.bench_scene): hand it over
    # before parsing, so that `segment` keeps exactly its arguments.
    which = [a for a in argv if a in ("segment", "scene")]
    if which[:1] == ["scene"]:
        from . import bench_scene

        rest = list(argv)
        rest.remove("scene")
        return bench_scene.main(rest)
    ap = argparse.ArgumentParser(prog="hairline bench", description=__doc__.split("\n\n")[0],
                                 epilog="hairline bench scene --help: the whole-scene comparison with Embree 3")
    ap.add_argument("what", choices=["segment", "scene"], help="what to benchmark")
    ap.add_argument("--rays", type=int, default=20000, help="ray-segment pairs in the mix (default 20000)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=5, help="best of this many timed runs (default 5)")
    ap.add_argument("--json", metavar="PATH", help="also write the rows as JSON")
    args = ap.parse_args(argv)
    if args.rays < 4 or args.repeats < 1:
        ap.error("--rays must be >= 4 and --repeats >= 1")
    rows = run_segment(args.rays, args.seed, args.repeats)
    _print_table(rows, args.rays)
    if args.json:
        from .cli import _atomic_write

        _atomic_write(args.json, lambda f: f.write(json.dumps(rows, indent=1).encode()))
    return 0
