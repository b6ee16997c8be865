"""``hairline demo``: a built-in curly strand seen through a few thousand rays.

Every method intersects the same orthographic rays with every segment of the strand; the demo
prints, per method, how many rays hit, how many hits it missed against the exact solver of the
same solid, the time per ray-segment query, and a small picture of what each one sees (the
sampling method's holes are the rays that enter and leave the hair between two samples).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import hairline


def builtin_strand(turns: float = 3.0, points: int = 25, length: float = 6.0, radius: float = 0.08):
    """A curly, tapered strand: a helix around the y axis through `points` Catmull-Rom vertices."""
    s = np.linspace(0.0, 1.0, points)
    angle = 2 * np.pi * turns * s
    helix = 0.6 * (1.0 - 0.5 * s)
    xyz = np.stack([helix * np.cos(angle), length * (s - 0.5), helix * np.sin(angle)], axis=1)
    radii = radius * (1.0 - 0.85 * s)
    seg = hairline.strands_to_segments(xyz, radii, np.array([0, points]), "catmull_rom")
    return seg.segments


def camera_rays(width: int, height: int, extent=(-1.0, 1.0, -3.3, 3.3), z: float = 5.0):
    """Orthographic rays towards -z over the rectangle extent = (xmin, xmax, ymin, ymax)."""
    xs = np.linspace(extent[0], extent[1], width)
    ys = np.linspace(extent[3], extent[2], height)
    gx, gy = np.meshgrid(xs, ys)
    n = gx.size
    return np.column_stack([gx.ravel(), gy.ravel(), np.full(n, z), np.zeros(n),
                            np.zeros(n), np.zeros(n), -np.ones(n), np.full(n, np.inf)])


def _trace(curves, rays, method):
    """Nearest t per ray over all segments, and the seconds spent in the library."""
    m, k = len(rays), len(curves)
    pairs_c = np.repeat(curves[None], m, axis=0).reshape(-1, 4, 4)
    pairs_r = np.repeat(rays, k, axis=0)
    t0 = time.perf_counter()
    if method[0] == "sampling":
        t = hairline.sampling_pairs(pairs_c, pairs_r, **method[2]).t
    else:
        t = hairline.intersect_pairs(pairs_c, pairs_r, solid=method[0], caps=method[1]).t
    seconds = time.perf_counter() - t0
    return t.reshape(m, k).min(axis=1), seconds, m * k


def _picture(hit, width, height, cols=2):
    rows = []
    img = hit.reshape(height, width)
    for y in range(0, height, cols):
        rows.append("".join("#" if img[y:y + cols, x].any() else "." for x in range(width)))
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="hairline demo", description=__doc__.split("\n\n")[0])
    ap.add_argument("--width", type=int, default=40, help="rays across (default 40)")
    ap.add_argument("--height", type=int, default=100, help="rays down (default 100)")
    ap.add_argument("--no-picture", action="store_true", help="print the table only")
    args = ap.parse_args(argv)
    if args.width < 1 or args.height < 1:
        ap.error("--width and --height must be >= 1")
    curves = builtin_strand()
    rays = camera_rays(args.width, args.height)
    methods = [
        ("round", "closed", None, "round first_hit"),
        ("disc", "closed", None, "disc first_hit"),
        ("disc", "open", None, "disc open first_hit"),
        ("sampling", None, dict(n=32, n1=8, levels=4, eps=0.0), "sampling N=32"),
        ("sampling", None, dict(n=8, n1=4, levels=2, eps=0.0), "sampling N=8"),
    ]
    print(f"hairline demo: a curly strand of {len(curves)} Bezier segments, {len(rays)} orthographic rays "
          f"({len(rays) * len(curves)} ray-segment queries per method)")
    results = {}
    for solid, caps, params, name in methods:
        t, seconds, queries = _trace(curves, rays, (solid, caps, params))
        results[name] = (np.isfinite(t), t, seconds / queries * 1e9)
    exact_disc = results["disc first_hit"][0]
    print(f"{'method':<22}{'rays hit':>10}{'missed':>8}{'ns/query':>10}")
    for name, (hit, t, ns) in results.items():
        truth = results["round first_hit"][0] if name.startswith("round") else exact_disc
        if "open" in name:
            truth = hit
        print(f"{name:<22}{int(hit.sum()):>10d}{int(np.sum(truth & ~hit)):>8d}{ns:>10.1f}")
    t_round, t_disc = results["round first_hit"][1], results["disc first_hit"][1]
    common = np.isfinite(t_round) & np.isfinite(t_disc)
    if common.any():
        print(f"round vs disc first t on rays both hit: max |dt| = {np.max(np.abs(t_round[common] - t_disc[common])):.3g} "
              f"(the solids differ where the strand bends)")
    if not args.no_picture:
        pics = [(name, _picture(results[name][0], args.width, args.height))
                for name in ("round first_hit", "disc first_hit", "sampling N=32", "sampling N=8")]
        print()
        print("   ".join(f"{name:<{args.width}}" for name, _ in pics))
        for row in zip(*(p for _, p in pics)):
            print("   ".join(row))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
