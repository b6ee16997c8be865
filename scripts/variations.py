#!/usr/bin/env python3
"""Variation sets: random perturbations of the hard configurations the explorations found, each
judged by the tests' exact reference (tests/python/test_exact.py's assert_passes).

A fix for one degenerate case is kept only where the variation sets around it fail no case that
passed before: run a family on the code before and after a change and compare the failing
indices (same seed, same cases). It is a development tool, not a test (a set of 100-150 cases
takes one to three minutes); the fixed cases themselves are test_exact.py's REGRESSIONS.

    python3 scripts/variations.py FAMILY SEED [N]       FAMILY: tip, cusp, fanned, fan_axis, untilted, parallel, fold, sliverless,
                                                       through_fanned_end
    PYTHONPATH=/path/to/other/build python3 scripts/variations.py cusp 1   (another build)

Prints each failing case (segment and ray literals, ready for REGRESSIONS or KNOWN_FAILURES)
and, last, the failing indices.
"""
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "python"))
import test_exact as te  # noqa: E402


def bezier(P, u):
    return np.array([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3]) @ P


def second_derivative(P, u):
    return 6 * ((1 - u) * (P[2] - 2 * P[1] + P[0]) + u * (P[3] - 2 * P[2] + P[1]))


def rotate_and_shift(rng, seg, o, d, p_rotate, shifts):
    """The same configuration in a random orthonormal frame (with probability p_rotate: rounded
    coordinates) and moved off the origin."""
    Q = np.linalg.qr(rng.normal(size=(3, 3)))[0] if rng.random() < p_rotate else np.eye(3)
    sh = rng.normal(size=3) * rng.choice(shifts)
    seg = seg.copy()
    seg[:, :3] = seg[:, :3] @ Q.T + sh
    return seg, o @ Q.T + sh, d @ Q.T


def tip(rng):
    """A zero-radius tip (r = 0.70 u, |p'| = 3.08) passed at 1e-14 .. 3e-9 by a ray nearly along
    its cone (test_exact's tip_crossing_past_the_closest_approach and its kin)."""
    P = np.array([[0, 0, 0], [0, 1, 0.23046875], [0, 0, 0], [0, 1, 0]], float)
    P[1:] += rng.normal(size=(3, 3)) * rng.choice([0, 0.01, 0.3])
    r = np.array([0, 0.234375, 0.234375, 0.234375]) * (1 + rng.normal() * 0.03)
    r[1:] *= 1 + rng.normal(size=3) * 0.02
    eps = 10 ** rng.uniform(-14, -8.5)
    d = np.array([1.0, 0, 0]) + rng.normal(size=3) * rng.choice([0, 1e-3, 0.05])
    d /= np.linalg.norm(d)
    o = np.array([0, eps, 0]) + rng.normal(size=3) * eps * 0.1 - 2 * d
    return rotate_and_shift(rng, np.concatenate([P, r[:, None]], 1), o, d, 0.6, [0, 1, 100])


def cusp(rng):
    """A cusp (p' = 0 inside the segment: straight and folding back, or a planar cubic cusp), the
    ray through or near the cusp point, nearly in its disc's plane (test_exact's
    cusp_fold_ray_through_the_cusp_tilted_1e9 and its kin)."""
    kind = rng.integers(3)
    if kind == 0:  # straight, the parameter turning back at u = 1/2
        v = np.array([0.5, 0, 0.25])
        P, u0 = np.array([[0, 0, 0], [0, 0, 0], -v, v], float), 0.5
    elif kind == 1:  # planar cubic cusp at u = 1/2
        P, u0 = np.array([[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0]], float), 0.5
    else:  # straight, along v, turning back at u0: g(u) = (u - u0)^2 (u - c) in Bernstein form
        u0, c = rng.uniform(0.2, 0.8), rng.uniform(-1, 2)
        p0, p1, p2 = -u0 * u0 * c, u0 * u0 + 2 * u0 * c, -(2 * u0 + c)
        a = [p0, p0 + p1 / 3, p0 + 2 * p1 / 3 + p2 / 3, p0 + p1 + p2 + 1.0]
        v = rng.normal(size=3)
        P = np.array([ai * v for ai in a])
    if rng.random() < 0.5 and kind != 2:
        P = np.round(P * 64) / 64
    r = np.full(4, rng.choice([0.125, 0.05, 0.3])) * (1 + rng.normal(size=4) * rng.choice([0, 0.1]))
    q, T = bezier(P, u0), second_derivative(P, u0)
    T /= np.linalg.norm(T)  # the cusp's limit tangent
    a = rng.normal(size=3)
    a -= np.dot(a, T) * T
    a /= np.linalg.norm(a)
    tilt = rng.choice([0.0, 1e-12, 1e-10, 1e-9, 2e-9, 1e-8, 1e-6, 1e-3]) * rng.choice([-1, 1])
    d = a + tilt * T
    d /= np.linalg.norm(d)
    o = q + rng.normal(size=3) * rng.choice([0, 1e-12, 1e-6, 1e-2, 0.1]) - 2 * d
    return rotate_and_shift(rng, np.concatenate([P, r[:, None]], 1), o, d, 0.4, [0, 0, 1, 30])


def fanned(rng):
    """A nearly fanned end (P2 - P3 ~ 1e-9) and a ray through P3's neighbourhood, along y, with
    its origin, direction and the end's span perturbed (the seventeenth session's sets)."""
    base = np.array([[0.0, 1.0, 0.0, 0.5], [0.0, 0.0, 0.0, 0.5],
                     [4.242640687119286e-10, -7.071067811865477e-10, 1.0000000011313708, 0.5], [0.0, 0.0, 1.0, 0.5]])
    seg, ray = base.copy(), np.array([0.0, -2.0, 1.0, 0.0, 0.0, 1.0, 0.0, np.inf])
    sc = 10 ** rng.uniform(-2, 1)
    if rng.random() < 0.5:
        seg[2][:3] = seg[3][:3] + (seg[2][:3] - seg[3][:3]) * np.array([sc * rng.uniform(0.5, 2), sc * rng.uniform(0.5, 2), 1.0])
    else:
        seg[2][:3] = seg[2][:3] + (seg[2][:3] - seg[3][:3]) * (sc - 1)
    ray[0] = rng.choice([0.0, rng.normal() * 1e-9, rng.normal() * 1e-3])
    ray[2] = 1.0 + rng.choice([0.0, rng.normal() * 1e-9, rng.normal() * 1e-3])
    if rng.random() < 0.3:
        ray[4:7] = ray[4:7] + rng.normal(size=3) * 1e-6
    if rng.random() < 0.3:
        seg = seg[::-1].copy()
    if rng.random() < 0.3:
        ray[0:3] = ray[0:3] + 4 * ray[4:7]
        ray[4:7] = -ray[4:7]
    return seg, ray[0:3], ray[4:7]


def sliverless(rng):
    """An end fanned by the span |P3 - P0| but with no sliver (|T| from 1e-9 to 1e-7 of |P2 -
    P1|), the ray passing end ball 0 parallel or nearly parallel to end disc 0's plane, offset
    across it, with the curve's far control point moved (the twenty-eighth session's
    fanned_end_0_parallel_wedge_without_a_sliver and its tilted twin)."""
    seg = np.array([[0.0, 0.011490801092769898, 0.0, 0.15],
                    [-1.2096310031503294e-09, 0.011490801092769898, 0.0, 0.43263907790607053],
                    [0.0, 0.0, 0.03, 0.3238330362798945],
                    [-0.9348558713067345, 0.9467404168412386, -0.829571255167179, 0.05591563293518205]])
    seg[1][0] = -(10 ** rng.uniform(-9, -7)) * np.linalg.norm(seg[2][:3] - seg[1][:3])
    seg[3][:3] = seg[3][:3] + rng.normal(size=3) * rng.choice([0.0, 0.1, 0.5])
    tilt = rng.choice([0.0, 0.0, 1.0]) * rng.choice([-1, 1]) * 10 ** rng.uniform(-8, -1)
    d = np.array([-tilt, -1.0, rng.choice([0.0, rng.normal() * 1e-3])])
    o = np.array([rng.uniform(-0.14, 0.14), 2.0115008010927697, rng.normal() * 0.02])
    return rotate_and_shift(rng, seg, o, d, 0.3, [0, 1])


def fan_axis(rng):
    """A nearly fanned end 1 (P3 - P2 from 1e-10 to 1e-7 along z) whose discs turn about the y
    axis, and a ray along that axis (+y), 1e-15 .. 1e-9 rad off end disc 1's plane, crossing it
    within a fraction of the radius of its centre; the body's control points moved (the
    twenty-ninth session's near_fanned_end_1_gap_next_to_the_end_discs_centre)."""
    seg = np.array([[-0.5220351618004883, 0.357116642787181, 0.0, 0.17970010457283347],
                    [0.7335001342411904, 0.0, -0.4620614877872383, 0.058891504540964104],
                    [0.0, 0.0, 0.6645237031825246, 0.11639759986744706],
                    [0.0, 0.0, 0.6645237063809186, 0.3453274119382427]])
    seg[:2, :3] += rng.normal(size=(2, 3)) * rng.choice([0.0, 0.05, 0.3])
    seg[3][2] = seg[2][2] + rng.choice([-1, 1]) * 10 ** rng.uniform(-10, -7)
    tilt = rng.choice([-1, 1]) * 10 ** rng.uniform(-15, -9)
    d = np.array([0.0, 1.0, tilt])
    cross = rng.uniform(-0.3, 0.3) * seg[3][3]  # y of the end plane's crossing, from P3
    o = np.array([rng.choice([0.0, rng.normal() * 1e-3]), -3.65, seg[3][2] - tilt * (3.65 + cross)])
    return rotate_and_shift(rng, seg, o, d, 0.3, [0, 1])


def untilted(rng):
    """A planar segment (y = 0) and a ray normal to its plane, so parallel to every disc, from next
    to an end point, 0 to 1e-12 off it on either side of the end disc's plane, some tilted by
    1e-17 (test_exact's untilted_end_disc_parallel_ray_just_outside and _inside)."""
    P = np.array([[0, 0, 0], [0, 0, 0], [0.5, 0, 0], [0, 0, 0.75]], float)
    if rng.random() < 0.7:
        P[1:3, [0, 2]] += rng.normal(size=(2, 2)) * rng.choice([0.1, 0.5])
    if rng.random() < 0.5:
        P = P[::-1].copy()
    r = np.full(4, 0.25) * (1 + rng.normal(size=4) * rng.choice([0, 0.2]))
    end = P[0] if rng.random() < 0.5 else P[3]
    off = np.array([rng.choice([1, -1]) * rng.choice([1e-17, 1.1102230246251565e-16, 2.220446049250313e-16, 1e-15, 1e-12, 0.0]), 0,
                    rng.choice([0, 1e-16, -1e-16])])
    d = np.array([0, 1.0, 0])
    if rng.random() < 0.3:
        d = d + np.array([rng.normal() * 1e-17, 0, 0])
    return np.concatenate([P, r[:, None]], 1), end + off - rng.choice([0, 0, 1.0]) * d, d


def parallel(rng):
    """A curved segment whose end tangent has no component along the ray (d along x, P1 - P0 in
    the y-z plane: the ray exactly parallel to end disc 0, or 1 reversed), the ray in that disc's
    plane to its rounding or 1e-17 .. 1e-9 off it, through the disc or by its rim, starting in
    the solid or before it, radii thick to thin, moved off the origin some of the time (test_exact's
    secondary_thick_exit_late_next_to_end_0)."""
    P = np.array([[0.0, 0.3125, 0.0], [0.0, 0.0, 0.125], [0.25, 0.0, 0.0], [0.375, 0.0, 0.0]])
    if rng.random() < 0.7:
        P[1, 1:] += rng.normal(size=2) * 0.1
        P[2:] += rng.normal(size=(2, 3)) * rng.choice([0.05, 0.2])
    r = np.full(4, rng.choice([0.7410812976333803, 0.2, 0.03])) * (1 + rng.normal(size=4) * rng.choice([0, 0.2]))
    t = P[1] - P[0]
    n = np.cross(t, [1.0, 0.0, 0.0])
    n /= np.linalg.norm(n)
    a = rng.uniform(-1.2, 1.2) * r[0] if rng.random() < 0.7 else rng.choice([-1, 1]) * r[0] * (1 + rng.normal() * 1e-6)
    b = rng.uniform(-1, 1) * r[0]
    off = rng.choice([0.0, 1e-17, 1e-15, 1e-12, 1e-9]) * rng.choice([1, -1])
    o = P[0] + a * n + off * t / np.linalg.norm(t) + np.array([b, 0.0, 0.0])
    d = np.array([1.0, 0.0, 0.0])
    if rng.random() < 0.5:
        o = o - rng.uniform(1, 2) * d
    if rng.random() < 0.5:
        P, r = P[::-1].copy(), r[::-1].copy()
    seg = np.concatenate([P, r[:, None]], 1)
    # moved off the origin (a shift keeps P1 - P0's x exactly 0), some of the time
    seg, o, d = rotate_and_shift(rng, seg, o, d, 0.0, [0.0, 0.0, 3.0, 100.0])
    return seg, o, d


def fold(rng):
    """A straight segment folding back onto itself (P1 == P2, P3 at or next to P0: the parameter
    turns at u = 1/2), thick, and a ray across its axis near the ends' plane: in it, tilted
    1e-15 .. 1e-3 through it, or offset from it (test_exact's thick_fold_ray_tilted_1e-12_through_
    the_end_plane)."""
    h = rng.choice([0.5, 0.25, 1.0]) * (1 + rng.normal() * rng.choice([0, 0.1]))
    P = np.array([[0, 0, 0], [0, 0, h], [0, 0, h], [0, 0, 0]], float)
    if rng.random() < 0.3:  # P3 next to P0, along the axis or across it
        P[3] += rng.normal(size=3) * rng.choice([1e-15, 1e-9, 1e-4]) * np.array([rng.choice([0, 1]), rng.choice([0, 1]), 1.0])
    if rng.random() < 0.3:  # P1 and P2 apart along the axis: the fold off u = 1/2
        P[2, 2] *= rng.choice([0.5, 0.9, 1.2])
    r = np.full(4, rng.choice([1.0, 0.3, 0.05])) * (1 + rng.normal(size=4) * rng.choice([0, 0.2]))
    tilt = rng.choice([0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3]) * rng.choice([-1, 1])
    ang = rng.uniform(0, 2 * np.pi)
    a = np.array([np.cos(ang), np.sin(ang), 0.0])
    d = a + tilt * np.array([0, 0, 1.0])
    d /= np.linalg.norm(d)
    # The ray passes through c: on the axis or across it, in the ends' plane or off it.
    across = (0.0 if rng.random() < 0.4 else rng.uniform(-1.2, 1.2)) * r[0] * np.array([-a[1], a[0], 0.0])
    dz = rng.choice([0.0, 0.0, 1e-15, 1e-9, 0.3 * h, h * 0.75]) * rng.choice([1, -1])
    c = across + np.array([0, 0, dz])
    o = c - rng.choice([rng.uniform(1, 2), rng.uniform(0, 0.5)]) * r[0] * d
    return rotate_and_shift(rng, np.concatenate([P, r[:, None]], 1), o, d, 0.4, [0, 0, 1, 30])


def through_fanned_end(rng):
    """A planar segment (z = 0) with end 0 fanned or nearly (P1 within 1e-13 .. 1e-6 of P0, P2 on P0
    or 1e-12 .. 0.5 off it; half of the cases reversed, the fan at end 1) and a ray normal to the
    plane (or 1e-17 .. 1e-12 rad off it) through the fanned end's centre itself or 1e-17 .. 1e-12
    off it, from 2 before the plane, from the plane or from 0.01 before it: the ray lies in that
    end disc's plane, or nearly, and every disc contains its direction (test_exact's
    near_fanned_end_0_ray_through_p0_normal_to_the_plane_too_wide)."""
    P0 = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0])
    a = rng.normal(size=3) * 10 ** rng.uniform(-13, -6)
    a[2] = 0.0
    P2 = P0.copy() if rng.random() < 0.5 else P0 + np.append(rng.normal(size=2) * rng.choice([1e-12, 0.1, 0.5]), 0.0)
    P3 = P0 + np.append(rng.normal(size=2), 0.0)
    P = np.array([P0, P0 + a, P2, P3])
    r = np.exp(rng.uniform(np.log(0.03), np.log(0.3), 4))
    off = np.append(rng.normal(size=2) * rng.choice([0.0, 0.0, 1e-17, 1e-15, 1e-12]), 0.0)
    d = np.array([0, 0, 1.0])
    if rng.random() < 0.3:
        d = d + np.append(rng.normal(size=2) * rng.choice([1e-17, 1e-12]), 0.0)
    if rng.random() < 0.5:  # the same at end 1
        P = P[::-1].copy()
        r = r[::-1].copy()
    return np.concatenate([P, r[:, None]], 1), P0 + off - rng.choice([2.0, 0.0, 0.01]) * d, d


FAMILIES = {"tip": (tip, 150), "cusp": (cusp, 100), "fanned": (fanned, 150), "fan_axis": (fan_axis, 100), "untilted": (untilted, 80),
            "parallel": (parallel, 100), "fold": (fold, 100), "sliverless": (sliverless, 100),
            "through_fanned_end": (through_fanned_end, 100)}


def main(argv):
    if len(argv) < 3 or argv[1] not in FAMILIES:
        sys.exit(f"usage: {argv[0]} {{{','.join(FAMILIES)}}} SEED [N]")
    make, default_n = FAMILIES[argv[1]]
    seed = int(argv[2])
    n = int(argv[3]) if len(argv) > 3 else default_n
    rng = np.random.default_rng(seed)
    fails = []
    for i in range(n):
        seg, o, d = make(rng)
        ray = np.array([o[0], o[1], o[2], 0.0, d[0], d[1], d[2], np.inf])
        try:
            te.assert_passes(seg, ray)
        except AssertionError:
            fails.append(i)
            print("FAIL", i, repr(seg.tolist()), repr(ray.tolist()).replace("inf", "INF"), flush=True)
    print(f"{argv[1]} seed {seed}: {len(fails)} of {n} fail", fails)


if __name__ == "__main__":
    main(sys.argv)
